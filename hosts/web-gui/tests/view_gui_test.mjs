// `grasp view` in a real browser: a synthesised dataset with its mesh, a gripper at each candidate, coloured by
// quality and by an evaluation's outcome, filtered, and a candidate's fields on a click.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { config, launch, open, paintedShare, requireBrowser, run, screenshot, start } from './harness.mjs';

requireBrowser();
const folder = mkdtempSync(path.join(os.tmpdir(), 'grasp-view-'));
const grasp = path.join(config.bin, 'grasp');
const configs = path.join(config.bin, '..', 'share', 'grasp', 'configs');
const dataset = path.join(folder, 'rod.yaml');
execFileSync(grasp, ['synth', path.join(configs, 'synthesis', 'rod_2f85_antipodal.yaml'), '-o', dataset]);
writeFileSync(path.join(folder, 'report.json'), JSON.stringify({
  datasets: [{ candidates: [{ id: 'candidate_0', trials: 4, successes: 4, outcomes: { SUCCESS: 4 } },
    { id: 'candidate_1', trials: 4, successes: 2, outcomes: { SUCCESS: 2, SLIPPED_ON_LIFT: 2 } }] }],
}));
const view = start(grasp, ['view', dataset, '--mesh', path.join(configs, 'meshes', 'cylinder.stl'), '--mesh-scale',
  '0.012', '--gripper', path.join(configs, 'grippers', 'robotiq_2f_85.yaml'), '--evaluation',
  path.join(folder, 'report.json')]);
const browser = await launch();
let page;

const shown = async () => Number(await page.getAttribute('#dataset-count', 'data-shown'));

await run([
  ['grasp view prints its address, and the viewer loads without console errors', async () => {
    const url = (await view.waitFor(/^grasp view: .* at http:/, 30000)).match(/http:\S+/)[0];
    page = await open(browser, url);
    await page.waitForSelector('#dataset-count[data-shown]');
    assert.equal(await shown(), 300);
    const tabs = await page.$$eval('#tabs button', (b) => b.filter((x) => !x.hidden).map((x) => x.dataset.view));
    assert.deepEqual(tabs, ['dataset'], 'without a daemon only the viewer is offered');
    assert.ok(await page.isHidden('#tool-indicator'));
    const share = await paintedShare(page);
    assert.ok(share > 0.01, `only ${(share * 100).toFixed(2)} % of the canvas is painted`);
    // The boxes drawn at each candidate are the ones GET /scene gives: physics' geoms (core/physics's jaw_model_test).
    const scene = await (await fetch(new URL('/scene', url))).json();
    const drawn = await page.evaluate(() => window.grasp.viewer.candidateGroup.children.filter((m) => m.isInstancedMesh)
      .map((m) => [m.geometry.parameters.width, m.geometry.parameters.height, m.geometry.parameters.depth]));
    assert.deepEqual(drawn, scene.grippers['1'].boxes.map((b) => b.size));
    assert.deepEqual(scene.grippers['1'].boxes.find((b) => b.part === 'palm').size, [0.085, 0.075, 0.02]);
  }],
  ['colour by quality spans the synthesis\' qualities; a range filter keeps only those inside it', async () => {
    await page.selectOption('#colour-by', 'quality');
    assert.match(await page.textContent('#legend'), /quality 0\.0364 … 0\.0505/);
    await page.fill('#value-min', '0.049');
    await page.dispatchEvent('#value-min', 'change');
    const kept = await shown();
    assert.ok(kept > 0 && kept < 300, `${kept} kept`);
    await screenshot(page, 'viewer-quality');
    await page.fill('#value-min', '');
    await page.dispatchEvent('#value-min', 'change');
  }],
  ['colour by evaluation shows the report\'s success rates, grey where it has none', async () => {
    await page.selectOption('#colour-by', 'evaluation');
    assert.match(await page.textContent('#legend'), /evaluation 0\.500 … 1\.00/);
  }],
  ['a click on a gripper shows all its fields', async () => {
    await page.selectOption('#colour-by', 'method');
    const point = await page.evaluate(() => window.grasp.viewer.screenPointOfCandidate(7));
    await page.mouse.click(point.x, point.y);
    await page.waitForSelector('#candidate-details pre');
    const fields = JSON.parse(await page.textContent('#candidate-details pre'));
    for (const key of ['id', 'method', 'gripper', 'parameters', 'dofs', 'position', 'orientation', 'extras']) {
      assert.ok(key in fields, `no ${key}`);
    }
    assert.equal(page.errors.length, 0, page.errors.join('\n'));
    assert.deepEqual(page.failures, []);
    await screenshot(page, 'viewer');
  }],
  ['the VIEWER step of a pipeline writes a page that shows its dataset from a file, with nothing fetched', async () => {
    mkdirSync(path.join(folder, 'rod'));
    execFileSync('cp', [dataset, path.join(folder, 'rod', 'file_0.yaml')]);
    const pipeline = path.join(folder, 'pipeline.yaml');
    writeFileSync(pipeline, [
      'output_file_path: out.yaml', 'output_log_path: out.log', 'apm_mode: false', "ros_verbosity_level: 'INFO'",
      'pipeline:', "  0_LOAD_CANDIDATES: {model_file_name: rod, ns_filename_of_candidate: 'file_', number_of_files: 1}",
      '  1_GRASPIT_VIEWER:',
      `    path: {gripper_models_file_path: '${path.join(configs, 'grippers')}', object_models_file_path: '${path.join(configs, 'meshes')}'}`,
      "    gripper_file_name: 'robotiq_2f_85.yaml'", "    object_file_name: 'cylinder.stl'", '    object_scale: 0.012',
      "    output_file: 'rod_viewer.html'", ''].join('\n'));
    execFileSync(grasp, ['postprocess', pipeline]);
    const offline = await open(browser, `file://${path.join(folder, 'rod_viewer.html')}`);
    await offline.waitForSelector('#dataset-count[data-shown]');
    assert.equal(Number(await offline.getAttribute('#dataset-count', 'data-shown')), 300);
    const share = await paintedShare(offline);
    assert.ok(share > 0.01, `only ${(share * 100).toFixed(2)} % of the canvas is painted`);
    assert.equal(offline.errors.length, 0, offline.errors.join('\n'));
    assert.deepEqual(offline.failures, []);
    const elsewhere = offline.requested.filter((u) => !u.startsWith('file:') && !u.startsWith('data:'));
    assert.deepEqual(elsewhere, [], 'fetched from elsewhere');
    await screenshot(offline, 'viewer-step');
  }],
], async (failed) => {
  await browser.close();
  view.child.kill('SIGINT');
  const { code } = await view.ended;
  assert.equal(code, 0, `grasp view ended with ${code}`);
  if (!failed) rmSync(folder, { recursive: true, force: true });
});
