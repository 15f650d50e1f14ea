// The GUI's readers (src/candidates.js) against the C++ writer, with no browser: `grasp view` serves a dataset
// written here with known numbers, and what GET /datasets/NAME and GET /scene answer (core/dataset's to_json, core/web's
// layouts) must read back, through the functions the viewer draws with, as the numbers written. A change of the wire
// form on either side fails here, not as a gripper drawn at the origin.
import assert from 'node:assert/strict';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';

import { parameterOf, poseOf, qualityOf, taughtCandidates } from '../src/candidates.js';
import { config, run, start } from './harness.mjs';

const folder = mkdtempSync(path.join(tmpdir(), 'grasp-reader-'));
const dataset = path.join(folder, 'known.yaml');
// Two layouts (parallel_two_finger's six parameters, suction_cup's two) and a rotation whose w is not first.
const written = [
  { id: 'candidate_0', gripper: 1, parameters: [125, 0.1, 0.081, 0.042, 0.08, 1], dofs: [0.37],
    position: [0.011, -0.022, 0.233], orientation: [0.5, -0.5, 0.5, 0.5], grasp_width: 0.042, pre_grasp_width: 0.081,
    extra: 'quality: 0.625' },
  { id: 'candidate_7', gripper: 3, parameters: [0.012, 0.05], dofs: [],
    position: [-0.1, 0.2, 0.3], orientation: [0, 0, 0.6, 0.8], cup_radius: 0.012 },
];
writeFileSync(dataset, written.map((c) => `${c.id}:
  method: {type: 1}
  gripper: {type: ${c.gripper}, parameters: [${c.parameters.join(', ')}], DOFs: [${c.dofs.join(', ')}]}
  position: {x: ${c.position[0]}, y: ${c.position[1]}, z: ${c.position[2]}}
  orientation: {x: ${c.orientation[0]}, y: ${c.orientation[1]}, z: ${c.orientation[2]}, w: ${c.orientation[3]}}
  ${c.extra || 'note: kept'}
`).join(''));

const view = start(path.join(config.bin, 'grasp'), ['view', dataset]);
let base;
const get = async (target) => {
  const reply = await fetch(base + target);
  assert.equal(reply.status, 200, `${target}: ${reply.status}`);
  return reply.json();
};

await run([
  ['grasp view serves the dataset', async () => {
    const line = await view.waitFor(/at http:\/\/127\.0\.0\.1:\d+\//);
    base = line.match(/http:\/\/127\.0\.0\.1:\d+/)[0];
  }],
  ['each candidate reads back as written', async () => {
    const scene = await get('/scene');
    const { candidates } = await get('/datasets/known');
    assert.equal(candidates.length, written.length);
    for (const [i, c] of candidates.entries()) {
      const w = written[i];
      assert.equal(c.id, w.id);
      assert.equal(c.gripper, w.gripper);
      assert.deepEqual(c.dofs, w.dofs);
      const pose = poseOf(c);
      assert.deepEqual(pose.position, w.position, `${w.id}'s position`);
      assert.deepEqual(pose.orientation, w.orientation, `${w.id}'s orientation, [x, y, z, w]`);
      assert.equal(qualityOf(c), w.extra ? 0.625 : undefined, `${w.id}'s quality, as quality_of reads it`);
      for (const name of ['grasp_width', 'pre_grasp_width', 'cup_radius']) {
        assert.equal(parameterOf(c, name, scene), w[name], `${w.id}'s ${name}, by the registry's layout`);
      }
    }
  }],
  ['a taught grasp is drawn as its candidate, named by its sequence', async () => {
    const { candidates } = await get('/datasets/known');
    const [drawn] = taughtCandidates([{ sequence: 4, candidate: candidates[0] }]);
    assert.equal(drawn.id, 'grasp 4');
    assert.deepEqual(poseOf(drawn), poseOf(candidates[0]));
  }],
  ['another wire form is refused, not drawn at the origin', async () => {
    assert.throws(() => poseOf({ position: { x: 0, y: 0, z: 0 }, orientation: [0, 0, 0, 1] }), /position/);
  }],
], async () => {
  view.child.kill('SIGTERM');
  await view.ended;
  rmSync(folder, { recursive: true, force: true });
});
