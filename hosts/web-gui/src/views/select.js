// The selection view (thesis §4.2): pose the object and the TCP, run POST /select with a chosen cascade, and see the
// best candidate, the ranking with each stage's cost, what each stage discarded and why, and the robot (URDF) at the
// best candidate's IK solution.
import * as THREE from 'three';
import URDFLoader from 'urdf-loader';
import { call, text } from '../api.js';
import { colour } from '../colours.js';
import { el, say, parsePose, poseText } from '../dom.js';
import { poseMatrix } from '../grippers.js';
import { UrdfGripper } from '../urdf_gripper.js';

function table(headings, rows) {
  return el('table', {}, el('tr', {}, ...headings.map((h) => el('th', { text: h }))), ...rows);
}

// A robot drawn as its kinematic skeleton (a rod per link between joint origins): the shipped URDFs name meshes of
// packages that are not here, and the joints are what an IK solution is about.
async function loadRobot(url) {
  const loader = new URDFLoader();
  loader.parseVisual = false;
  loader.loadMeshCb = (path, manager, material, done) => done(new THREE.Object3D());
  return loader.parse(await text(url));
}

function skeleton(robot) {
  robot.updateMatrixWorld(true);
  const group = new THREE.Group();
  const material = new THREE.MeshStandardMaterial({ color: 0x57606a });
  const a = new THREE.Vector3();
  const b = new THREE.Vector3();
  for (const joint of Object.values(robot.joints)) {
    const parent = joint.parent;
    if (!parent) continue;
    a.setFromMatrixPosition(parent.matrixWorld);
    b.setFromMatrixPosition(joint.matrixWorld);
    const length = a.distanceTo(b);
    if (length < 1e-4) continue;
    const rod = new THREE.Mesh(new THREE.CylinderGeometry(0.02, 0.02, length, 12), material);
    rod.position.copy(a).add(b).multiplyScalar(0.5);
    rod.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), b.clone().sub(a).normalize());
    group.add(rod);
    const ball = new THREE.Mesh(new THREE.SphereGeometry(0.03, 12, 8), material);
    ball.position.copy(b);
    group.add(ball);
  }
  return group;
}

export const selectView = {
  async enter(app) {
    const cascades = app.status.cascades || [];
    const datasets = app.status.datasets || [];
    const cascade = el('select', { id: 'select-cascade' }, ...cascades.map((n) => el('option', { value: n, text: n })));
    const dataset = el('select', { id: 'select-dataset' }, ...datasets.map((n) => el('option', { value: n, text: n })));
    const firstObject = app.grasps.length ? app.grasps[0].object_in_world : { position: [0.5, 0, 0.02], orientation: [0, 0, 0, 1] };
    const objectPose = el('input', { type: 'text', id: 'select-object-pose', value: poseText(firstObject) });
    const tcpPose = el('input', { type: 'text', id: 'select-tcp-pose', value: '0.4 0.1 0.4 0.70710678 0.70710678 0 0' });
    const topK = el('input', { type: 'number', id: 'select-top-k', value: '5', min: '1' });
    const message = el('div', { id: 'select-message' });
    const results = el('div', { id: 'select-results' });
    app.panel.append(
      el('h2', { text: 'Selection' }),
      el('label', {}, 'Cascade ', cascade),
      el('label', {}, 'Dataset (pre-loaded) ', dataset),
      el('label', {}, 'Object in the world (x y z qx qy qz qw) ', objectPose),
      el('label', {}, 'TCP in the world ', tcpPose),
      el('label', {}, 'Rank the best ', topK),
      el('button', { id: 'select-run', text: 'Select', onclick: () => run().catch((e) => say(message, e.message, false)) }),
      message, results,
    );
    if (datasets.length === 0) say(message, 'graspd has no pre-loaded dataset (selection/datasets, or POST /datasets)', false);
    const run = async () => {
      const object = parsePose(objectPose.value, 'object pose');
      const tcp = parsePose(tcpPose.value, 'TCP pose');
      const answer = await call('POST', '/select', {
        cascade: cascade.value, dataset: dataset.value, object_pose: object, tcp_pose: tcp, top_k: Number(topK.value),
      });
      // Each ranking entry carries its candidate: nothing else to download after a selection.
      app.costs = new Map(answer.ranking.map((r) => [r.id, r.cost]));
      const ranked = answer.ranking.map((r) => r.candidate);
      app.viewer.setObjectPose(object);
      app.viewer.setCandidates(ranked, colour(ranked, 'cost', app.costs).colours, { scene: app.scene });
      if (ranked.length) app.viewer.highlight(0);
      await this.placeGripper(app, ranked[0]);
      this.placeTcp(app, tcp);
      await this.placeRobot(app, answer.best);
      app.viewer.frameAll();
      const stageNames = answer.stages.map((s) => s.stage);
      results.replaceChildren(
        answer.feasible
          ? el('p', { id: 'best-id', 'data-id': answer.best.id, text: `Best: ${answer.best.id}, cost ${answer.best.cost.toFixed(4)} (${answer.server_ms.toFixed(1)} ms in graspd)` })
          : el('p', { id: 'best-id', 'data-id': '', text: 'No candidate is feasible.' }),
        el('h3', { text: 'Ranking' }),
        table(['id', 'cost', ...stageNames], answer.ranking.map((r, i) => el('tr', { class: i === 0 ? 'best' : '' },
          el('td', { text: r.id }), el('td', { text: r.cost.toFixed(4) }),
          ...stageNames.map((s) => el('td', { text: r.terms && s in r.terms ? r.terms[s].toFixed(4) : '' }))))),
        el('h3', { text: 'Stages' }),
        table(['stage', 'evaluated', 'discarded', 'why', 'ms'], answer.stages.map((s) => el('tr', {},
          el('td', { text: `${s.stage} (${s.heuristic})` }), el('td', { text: s.evaluated }), el('td', { text: s.discarded }),
          el('td', { text: Object.entries(s.reasons).map(([why, n]) => `${n}× ${why}`).join('; ') }),
          el('td', { text: (s.seconds * 1000).toFixed(2) })))),
      );
      say(message, `${answer.candidates} candidates, ${answer.feasible ? 'feasible' : 'none feasible'}`);
    };
  },

  placeTcp(app, tcp) {
    if (this.tcpMarker) app.viewer.extras.remove(this.tcpMarker);
    this.tcpMarker = new THREE.AxesHelper(0.08);
    poseMatrix(tcp).decompose(this.tcpMarker.position, this.tcpMarker.quaternion, this.tcpMarker.scale);
    app.viewer.extras.add(this.tcpMarker);
  },

  // The gripper's own URDF at the best candidate, when the scene has one.
  async placeGripper(app, best) {
    if (!app.scene.gripper_urdf) return;
    if (!this.gripper) this.gripper = await UrdfGripper.load(app.scene.gripper_urdf, app.scene.dof_joints);
    app.viewer.objectFrame.remove(this.gripper.robot);
    if (!best) return;
    this.gripper.place(best);
    app.viewer.objectFrame.add(this.gripper.robot);
  },

  async placeRobot(app, best) {
    if (this.robotDrawing) app.viewer.extras.remove(this.robotDrawing);
    this.robotDrawing = null;
    if (!app.scene.robot || !best || !best.details.joints) return;
    if (!this.robot) this.robot = await loadRobot(app.scene.robot.url);
    const movable = Object.values(this.robot.joints).filter((j) => j.jointType !== 'fixed');
    best.details.joints.forEach((value, i) => movable[i] && movable[i].setJointValue(value));
    this.robotDrawing = skeleton(this.robot);
    this.robotDrawing.name = 'robot at the IK solution';
    app.viewer.extras.add(this.robotDrawing);
  },

  leave(app) {
    for (const drawn of [this.tcpMarker, this.robotDrawing]) if (drawn) app.viewer.extras.remove(drawn);
    if (this.gripper) app.viewer.objectFrame.remove(this.gripper.robot);
    this.tcpMarker = this.robotDrawing = null;
  },
};
