// The manual feeder (thesis §4.1.2.1): a person places the gripper around the object with a gizmo, sets its opening,
// snaps it onto the surface along the approach if asked, and saves it as a candidate (method type manual) through
// POST /grasps/manual; undo removes the last one (POST /grasps/delete-last).
import * as THREE from 'three';
import { call } from '../api.js';
import { colour } from '../colours.js';
import { el, say, poseText } from '../dom.js';
import { parametersFor, taughtCandidates } from '../candidates.js';
import { drawingOf, partsFor } from '../grippers.js';

// The scene's gripper, else the registry's parallel_two_finger: the one the feeder places.
function gripperType(app) {
  return app.scene.gripper ? app.scene.gripper.gripper_type : 1;
}

// The candidate the gizmo's gripper stands for, opened at `width`, in its type's parameter layout.
function asCandidate(type, width, scene) {
  const widths = { pre_grasp_width: width, grasp_width: width, release_width: width };
  return { gripper: type, parameters: parametersFor(type, widths, scene) };
}

export const feederView = {
  async enter(app) {
    const type = gripperType(app);
    const { stroke_m: stroke } = drawingOf(type, app.scene);
    const tcp = new THREE.Group();
    tcp.name = 'manual gripper';
    const material = new THREE.MeshStandardMaterial({ color: 0xf58518, transparent: true, opacity: 0.85 });
    const width = el('input', { type: 'range', id: 'feeder-width', min: String(stroke[0]), max: String(stroke[1]),
      step: '0.001', value: String((stroke[0] + stroke[1]) / 2) });
    const widthText = el('span', { id: 'feeder-width-text' });
    const pose = el('input', { type: 'text', id: 'feeder-pose', readonly: true });
    const message = el('div', { id: 'feeder-message' });
    const rebuild = () => {
      tcp.clear();
      const candidate = asCandidate(type, Number(width.value), app.scene);
      for (const part of partsFor(type, app.scene)) {
        const mesh = new THREE.Mesh(part.geometry, material);
        part.local(candidate).decompose(mesh.position, mesh.quaternion, mesh.scale);
        tcp.add(mesh);
      }
      tcp.add(new THREE.AxesHelper(0.04));
      widthText.textContent = `${(Number(width.value) * 1000).toFixed(1)} mm`;
    };
    const showPose = () => { pose.value = poseText(this.pose()); };
    this.pose = () => ({ position: tcp.position.toArray(), orientation: tcp.quaternion.toArray() });
    // Above the middle of the object, approaching straight down.
    const bounds = new THREE.Box3().setFromObject(app.viewer.objectFrame);
    const centre = bounds.isEmpty() ? new THREE.Vector3() : bounds.getCenter(new THREE.Vector3());
    tcp.position.set(centre.x, centre.y, (bounds.isEmpty() ? 0 : bounds.max.z) + 0.03);
    tcp.quaternion.setFromAxisAngle(new THREE.Vector3(1, 0, 0), Math.PI);
    rebuild();
    this.tcp = tcp;
    this.gizmo = app.viewer.attachGizmo(tcp);
    this.gizmo.addEventListener('objectChange', showPose);
    showPose();
    const drawSaved = () => {
      const candidates = taughtCandidates(app.grasps);
      app.viewer.setCandidates(candidates, colour(candidates, 'method').colours, { scene: app.scene });
    };
    const act = (label, id, run) => el('button', { id, text: label, onclick: () => run().catch((e) => say(message, e.message, false)) });
    app.panel.append(
      el('h2', { text: 'Manual feeder' }),
      el('p', { class: 'note', text: 'Drag the gizmo to place the gripper; z (blue) is the approach, x (red) closes the fingers.' }),
      el('div', {},
        act('Move', 'feeder-translate', async () => this.gizmo.setMode('translate')),
        act('Rotate', 'feeder-rotate', async () => this.gizmo.setMode('rotate'))),
      el('label', {}, 'Opening ', widthText, width),
      el('label', {}, 'TCP in the object frame (x y z qx qy qz qw) ', pose),
      el('div', {},
        act('Snap to surface', 'feeder-snap', async () => {
          const approach = new THREE.Vector3(0, 0, 1).applyQuaternion(tcp.quaternion);
          const hit = app.viewer.surfaceHit(tcp.position, approach);
          if (!hit) throw new Error('nothing of the object lies ahead along the approach (z)');
          tcp.position.copy(hit);
          showPose();
          say(message, 'moved along the approach onto the surface');
        }),
        act('Save candidate', 'feeder-save', async () => {
          const r = await call('POST', '/grasps/manual', { pose: this.pose(), dofs: [Number(width.value)] });
          say(message, `saved as grasp ${r.added} (${r.grasps} in the dataset)`);
        }),
        act('Undo last', 'feeder-undo', async () => {
          const r = await call('POST', '/grasps/delete-last');
          say(message, `removed grasp ${r.removed} (${r.grasps} left)`);
        })),
      message,
    );
    width.addEventListener('input', rebuild);
    app.on((kind) => { if (kind === 'grasps') drawSaved(); });
    drawSaved();
    app.viewer.frameAll();
  },
  leave(app) {
    app.viewer.detachGizmo(this.gizmo, this.tcp);
  },
};
