// The dataset viewer's frame rate at 10^3 and 10^4 candidates, in headless Chromium (WebGL through SwiftShader, so
// on the CPU: a real GPU is far faster). The camera orbits for five seconds per run; frames are counted by the
// viewer's own render loop. Three ways to draw: as the viewer shows them (on a software rasteriser, beyond 300
// candidates, frames and approach sticks: its level of detail), a gripper at every candidate (one instanced mesh per part), and the reference in the
// same browser, the simple method: one mesh per gripper part and candidate. Run: cmake --build build --target viewer_fps
import { writeFileSync, mkdtempSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { config, launch, open, requireBrowser, start } from '../hosts/web-gui/tests/harness.mjs';

requireBrowser();
const folder = mkdtempSync(path.join(os.tmpdir(), 'grasp-fps-'));
const configs = path.join(config.bin, '..', 'share', 'grasp', 'configs');
const seconds = Number(process.env.FPS_SECONDS || 5);

// N grasps of a 2F-85 on a sphere of 6 cm around the object, approaching its centre, from a fixed seed.
function dataset(n) {
  let seed = 1;
  const random = () => ((seed = (seed * 16807) % 2147483647) / 2147483647);
  const lines = [];
  for (let i = 0; i < n; i += 1) {
    const z = 2 * random() - 1;
    const a = 2 * Math.PI * random();
    const r = Math.sqrt(1 - z * z);
    const d = [r * Math.cos(a), r * Math.sin(a), z];
    // The rotation taking +z to -d (the approach towards the centre), as a quaternion.
    const axis = [d[1], -d[0], 0];
    const norm = Math.hypot(...axis) || 1;
    const half = Math.acos(Math.max(-1, Math.min(1, -d[2]))) / 2;
    const q = [...axis.map((v) => (v / norm) * Math.sin(half)), Math.cos(half)];
    lines.push(`candidate_${i}:`, '  method: {type: 3}',
      `  gripper: {type: 1, parameters: [125, 0.085, 0.03, ${(0.01 + 0.03 * random()).toFixed(4)}, 0.03, 3]}`,
      '  parent_frame_id: ""',
      `  position: {x: ${(0.06 * d[0]).toFixed(5)}, y: ${(0.06 * d[1]).toFixed(5)}, z: ${(0.06 * d[2]).toFixed(5)}}`,
      `  orientation: {x: ${q[0].toFixed(6)}, y: ${q[1].toFixed(6)}, z: ${q[2].toFixed(6)}, w: ${q[3].toFixed(6)}}`,
      `  quality: ${random().toFixed(4)}`);
  }
  const file = path.join(folder, `candidates_${n}.yaml`);
  writeFileSync(file, `${lines.join('\n')}\n`);
  return file;
}

async function framesPerSecond(browser, url, everyGripper = false) {
  const page = await open(browser, url);
  await page.waitForSelector('#dataset-count[data-shown]', { state: 'attached', timeout: 120000 });
  if (everyGripper) await page.check('#all-grippers', { timeout: 120000 });
  await page.evaluate(() => { window.grasp.viewer.autoRotate = true; });
  await page.waitForTimeout(1000); // shaders compiled, buffers uploaded
  const counted = await page.evaluate(async (ms) => {
    const viewer = window.grasp.viewer;
    const first = viewer.frames;
    const began = performance.now();
    await new Promise((resolve) => setTimeout(resolve, ms));
    return { frames: viewer.frames - first, ms: performance.now() - began };
  }, seconds * 1000);
  if (page.errors.length) throw new Error(page.errors.join('\n'));
  await page.close();
  return (counted.frames * 1000) / counted.ms;
}

const browser = await launch();
console.log(`viewer frame rate, 1280 x 800, ${seconds} s orbit per run, headless Chromium + SwiftShader`);
console.log('candidates  as shown (fps)  instanced grippers (fps)  one mesh each (fps)  shown/reference  instanced/reference');
try {
  for (const n of (process.env.FPS_COUNTS || '1000,10000').split(',').map(Number)) {
    const view = start(path.join(config.bin, 'grasp'), ['view', dataset(n), '--mesh',
      path.join(configs, 'meshes', 'cylinder.stl'), '--mesh-scale', '0.012', '--gripper',
      path.join(configs, 'grippers', 'robotiq_2f_85.yaml')]);
    const url = (await view.waitFor(/^grasp view: .* at http:/, 60000)).match(/http:\S+/)[0];
    const shown = await framesPerSecond(browser, url); // frames beyond 300 candidates here: the level of detail
    const instanced = await framesPerSecond(browser, url, true);
    const naive = await framesPerSecond(browser, `${url}&render=naive`);
    const cells = [shown.toFixed(1).padStart(14), instanced.toFixed(1).padStart(24), naive.toFixed(1).padStart(19),
      `${(shown / naive).toFixed(1)}x`.padStart(15), `${(instanced / naive).toFixed(1)}x`.padStart(19)];
    console.log(`${String(n).padStart(10)}  ${cells.join('  ')}`);
    view.child.kill('SIGINT');
    await view.ended;
  }
} finally {
  await browser.close();
  rmSync(folder, { recursive: true, force: true });
}
