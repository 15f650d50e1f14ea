// The GUI on the real demo (grasp demo --serve): the firmware in simavr, tracker-sim, graspd, the scripted operator.
// A person's path through every window, in a real browser: the teaching session seen live, export, a refused
// localiser configuration, the firmware window's output test, a manual candidate that `grasp dataset validate`
// accepts, the selection view agreeing with `grasp select`, and the dataset viewer's picking.
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { config, launch, open, paintedShare, requireBrowser, run, screenshot, start } from './harness.mjs';

requireBrowser();
const folder = mkdtempSync(path.join(os.tmpdir(), 'grasp-gui-'));
const grasp = path.join(config.bin, 'grasp');
// The browser first: the demo starts teaching seconds after it prints the GUI's address.
const browser = await launch();
const demo = start(grasp, ['demo', '--keep', folder, '--serve']);
let page;
let url;

const grasps = async () => Number(await page.getAttribute('#session-summary', 'data-grasps'));
const until = async (what, test, timeoutMs = 120000) => {
  const end = Date.now() + timeoutMs;
  while (!(await test())) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await page.waitForTimeout(200);
  }
};
const tab = async (name) => {
  await page.click(`#tabs button[data-view="${name}"]`);
  await page.waitForSelector(`#tabs button.active[data-view="${name}"]`);
};

await run([
  ['the demo prints the GUI\'s address', async () => {
    url = (await demo.waitFor(/^GUI\s+http:/, 60000)).match(/http:\S+/)[0];
  }],
  ['the main window loads without console errors and draws the object', async () => {
    page = await open(browser, url);
    const share = await paintedShare(page);
    assert.ok(share > 0.01, `only ${(share * 100).toFixed(2)} % of the canvas is painted`);
    // The demo teaches once the page subscribes to the event stream, so the page knew of none at first.
    assert.equal(await page.evaluate(() => window.grasp.initialGrasps), 0, 'the demo teaches afresh');
  }],
  ['a grasp the operator teaches appears live, with its log line', async () => {
    await until('the first taught grasp', async () => (await grasps()) >= 1);
    await page.waitForSelector('#log >> text=/grasp 1 stored/', { timeout: 10000 });
    const frames = await page.evaluate(() => window.grasp.viewer.candidates.length);
    assert.ok(frames >= 1, 'no frame drawn');
    const led = await page.getAttribute('#tool-led', 'data-state');
    assert.ok(led, 'the tool indicator shows no state');
    await screenshot(page, 'teach-live');
  }],
  ['the demo finishes teaching, and export writes the dataset', async () => {
    await demo.waitFor(/The GUI stays at/, 300000);
    await until('the grasps of the demo', async () => (await grasps()) >= 4, 10000);
    await page.click('#session-export');
    await page.waitForSelector('#session-message .ok', { timeout: 10000 });
    const text = await page.textContent('#session-message');
    assert.match(text, /exported \d+ grasps to .*file_0\.yaml/);
    assert.equal(page.errors.length, 0, page.errors.join('\n'));
    assert.deepEqual(page.failures, []);
    await screenshot(page, 'teach');
  }],
  ['the teach view keeps the part and its grasps in sight, and Fit frames them again', async () => {
    const outOfView = () => page.evaluate(() => window.grasp.viewer.cornersOutOfView());
    assert.equal(await outOfView(), 0, 'grasps taught after the view opened are framed as they come');
    await page.evaluate(() => {
      const { camera, controls } = window.grasp.viewer;
      camera.position.copy(controls.target).add({ x: 0.002, y: -0.003, z: 0.002 });
      controls.update();
    });
    assert.ok(await outOfView() > 0, 'the camera is inside the grippers');
    await page.click('#view-fit');
    assert.equal(await outOfView(), 0, 'Fit shows the part and every grasp');
  }],
  ['a bad localiser configuration is refused with the field named', async () => {
    await tab('localisation');
    const before = readFileSync(path.join(folder, 'tracker.yaml'), 'utf8');
    await page.fill('[data-field="config/port"]', '99999999');
    await page.click('#tool-save');
    await page.waitForSelector('#tool-message .bad');
    assert.match(await page.textContent('#tool-message'), /config\/port/);
    assert.equal(await page.getAttribute('[data-field="config/port"]', 'class'), 'invalid');
    assert.equal(readFileSync(path.join(folder, 'tracker.yaml'), 'utf8'), before, 'nothing may be written');
    await screenshot(page, 'localisation');
  }],
  ['the firmware window shows the tool and tests its outputs', async () => {
    await tab('firmware');
    assert.match(await page.textContent('#firmware-info'), /firmware\s*\d+\.\d+\.\d+/);
    await page.selectOption('#test-led', '5');
    await page.click('#test-outputs');
    await page.waitForSelector('#firmware-message .message');
    assert.match(await page.textContent('#firmware-message'), /magenta/, await page.textContent('#firmware-message'));
    await screenshot(page, 'firmware');
  }],
  ['the manual feeder saves a candidate that grasp dataset validate accepts, and undoes it', async () => {
    await tab('feeder');
    const before = (await (await fetch(new URL('/status', url))).json()).grasps;
    await page.click('#feeder-snap');
    await page.click('#feeder-save');
    await page.waitForSelector('#feeder-message >> text=/saved as grasp/');
    const dataset = path.join(folder, 'taught', 'file_0.yaml');
    execFileSync(grasp, ['dataset', 'validate', dataset]);
    assert.match(readFileSync(dataset, 'utf8'), /method:\s+type: 0\n/, 'no manual candidate in the dataset');
    await screenshot(page, 'feeder');
    await page.click('#feeder-undo');
    await page.waitForSelector('#feeder-message >> text=/removed grasp/');
    const after = (await (await fetch(new URL('/status', url))).json()).grasps;
    assert.equal(after, before);
  }],
  ['the selection view shows the same best candidate as grasp select', async () => {
    await tab('select');
    await page.selectOption('#select-cascade', 'snippet_4_11');
    await page.selectOption('#select-dataset', 'bracket');
    await page.click('#select-run');
    await page.waitForSelector('#best-id');
    const shown = await page.getAttribute('#best-id', 'data-id');
    const objectPose = await page.inputValue('#select-object-pose');
    const tcpPose = await page.inputValue('#select-tcp-pose');
    const answer = JSON.parse(execFileSync(grasp, ['select', '--cascade', path.join(folder, 'cascade.yaml'),
      '--dataset', path.join(folder, 'postprocessed.yaml'), '--object-pose', objectPose, '--tcp-pose', tcpPose,
      '--json'], { encoding: 'utf8' }));
    assert.ok(answer.feasible, 'grasp select finds none feasible');
    assert.equal(shown, answer.best.id);
    assert.ok(await page.evaluate(() => window.grasp.viewer.extras.children.some((c) => c.name === 'robot at the IK solution')));
    await screenshot(page, 'selection');
  }],
  ['the dataset viewer shows a pre-loaded dataset, and a click shows a candidate\'s fields', async () => {
    await tab('dataset');
    await page.selectOption('#dataset-name', 'bracket');
    const preloaded = JSON.parse(await (await fetch(new URL('/datasets/bracket', url))).text()).candidates.length;
    await until('the bracket\'s candidates', async () => Number(await page.getAttribute('#dataset-count', 'data-shown')) === preloaded, 10000);
    await page.waitForTimeout(500);
    assert.equal(Number(await page.getAttribute('#dataset-count', 'data-shown')), preloaded, 'a slower load overwrote it');
    const point = await page.evaluate(() => window.grasp.viewer.screenPointOfCandidate(0));
    await page.mouse.click(point.x, point.y);
    await page.waitForSelector('#candidate-details pre');
    const fields = JSON.parse(await page.textContent('#candidate-details pre'));
    assert.ok('position' in fields);
    // The gripper's URDF is drawn there too, its finger joint at the candidate's DOF (the registry's dof_joints).
    assert.deepEqual(fields.urdf_joints, { finger_joint: fields.dofs[0] });
    assert.ok(await page.evaluate(() => !!window.grasp.viewer.objectFrame.getObjectByName('gripper URDF')));
    assert.equal(page.errors.length, 0, page.errors.join('\n'));
    assert.deepEqual(page.failures, ['PUT /localisation/tool 400'], 'only the refusal the test asked for');
    await screenshot(page, 'dataset');
  }],
], async (failed) => {
  await browser.close();
  demo.child.kill('SIGINT');
  const { code } = await demo.ended;
  if (code !== 0) console.log(`grasp demo ended with ${code}:\n${demo.lines.slice(-20).join('\n')}`);
  if (failed) console.log(`the demo's files are kept in ${folder}`);
  else rmSync(folder, { recursive: true, force: true });
});
