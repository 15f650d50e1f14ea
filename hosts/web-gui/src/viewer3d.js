// The 3-D view every window shares: the object's model in its frame, candidates drawn as grippers (one instanced
// mesh per gripper part, so 10^4 candidates are a handful of draw calls), their TCP frames, a gizmo for the manual
// feeder and picking. z is up, metres throughout.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { TransformControls } from 'three/examples/jsm/controls/TransformControls.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { PLYLoader } from 'three/examples/jsm/loaders/PLYLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { partsFor, poseMatrix } from './grippers.js';
import { bytes } from './api.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);

const AXIS_COLOURS = [new THREE.Color(0xe5534b), new THREE.Color(0x57ab5a), new THREE.Color(0x539bf5)];

export class Viewer3D {
  constructor(container) {
    this.container = container;
    // preserveDrawingBuffer: tests and screenshots read the canvas back. A software rasteriser (SwiftShader,
    // llvmpipe: a cell PC without a GPU, or headless Chromium) gets no multisampling, and while the camera moves it
    // draws at half resolution: fill rate is all it lacks.
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.software = isSoftwareRenderer(this.renderer);
    if (this.software) {
      this.renderer.dispose();
      this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    }
    this.fullPixelRatio = window.devicePixelRatio;
    this.renderer.setPixelRatio(this.fullPixelRatio);
    this.renderer.setClearColor(0xe9edf1);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.001, 50);
    this.camera.position.set(0.35, -0.45, 0.35);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('start', () => { this.moving = true; this.cameraTaken = true; });
    this.controls.addEventListener('end', () => { this.moving = false; this.wake(); });
    this.controls.addEventListener('change', () => this.wake());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8893a0, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -1, 2);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(1, 20, 0x9aa4ae, 0xc6ccd2);
    grid.rotation.x = Math.PI / 2;
    this.scene.add(grid);
    this.scene.add(new THREE.AxesHelper(0.05));
    this.objectFrame = new THREE.Group(); // the object's frame in the world: where candidates live
    this.scene.add(this.objectFrame);
    this.candidateGroup = new THREE.Group();
    this.objectFrame.add(this.candidateGroup);
    this.extras = new THREE.Group();
    this.scene.add(this.extras);
    this.picking = [];
    this.onPick = () => {};
    this.frames = 0;
    this.frameWaiters = []; // resolved once a frame is drawn after nextFrame() was called
    this.autoRotate = false;
    this.cameraTaken = false; // the user has moved the camera since it was last framed
    const fit = document.createElement('button');
    Object.assign(fit, { id: 'view-fit', className: 'view-fit', textContent: 'Fit', title: 'frame the part and its grasps' });
    fit.addEventListener('click', () => this.frameAll());
    container.appendChild(fit);
    this.pickOnClick();
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
    this.renderer.setAnimationLoop(() => this.render());
  }

  resize() {
    this.wake();
    const { clientWidth: w, clientHeight: h } = this.container;
    if (w === 0 || h === 0) return;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  // Something changed or the camera moves: draw at the full frame rate for a second.
  wake() {
    this.awakeUntil = performance.now() + 1000;
  }

  // Resolves with the frame's number once a frame has been drawn that shows the scene as it is now: the renderer's
  // own word that the canvas holds what was set, for screenshots and for tests that read pixels (never a delay).
  nextFrame() {
    this.wake();
    return new Promise((resolve) => this.frameWaiters.push(resolve));
  }

  render() {
    // An idle view is redrawn twice a second, not at the display's rate: on a CPU rasteriser (a cell PC without a
    // GPU) a still view would otherwise keep a core busy.
    const now = performance.now();
    if (!this.moving && !this.autoRotate && now > (this.awakeUntil || 0) && now - (this.lastRender || 0) < 500) return;
    this.lastRender = now;
    const ratio = this.software && (this.moving || this.autoRotate) ? this.fullPixelRatio / 2 : this.fullPixelRatio;
    if (ratio !== this.renderer.getPixelRatio()) {
      this.renderer.setPixelRatio(ratio);
      this.resize();
    }
    if (this.autoRotate) {
      const angle = 0.01;
      this.camera.position.applyAxisAngle(new THREE.Vector3(0, 0, 1), angle);
      this.camera.lookAt(this.controls.target);
    }
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
    this.frames += 1;
    const waiters = this.frameWaiters;
    this.frameWaiters = [];
    for (const resolve of waiters) resolve(this.frames);
  }

  // model: {url, format, scale} from GET /scene, or null.
  async setObjectModel(model) {
    if (this.objectMesh) this.objectFrame.remove(this.objectMesh);
    this.objectMesh = null;
    if (!model) return;
    const data = await bytes(model.url);
    let object;
    if (model.format === 'stl') {
      object = new THREE.Mesh(new STLLoader().parse(data), objectMaterial());
    } else if (model.format === 'ply') {
      const geometry = new PLYLoader().parse(data);
      geometry.computeVertexNormals();
      object = new THREE.Mesh(geometry, objectMaterial());
    } else if (model.format === 'obj') {
      object = new OBJLoader().parse(new TextDecoder().decode(data));
      object.traverse((child) => {
        if (child.isMesh) child.material = objectMaterial();
      });
    } else {
      throw new Error(`the viewer reads STL, PLY and OBJ models, not '${model.format}'`);
    }
    object.scale.setScalar(model.scale || 1);
    object.name = 'object model';
    this.objectMesh = object;
    this.objectFrame.add(object);
  }

  setObjectPose(pose) {
    const m = pose ? poseMatrix(pose) : new THREE.Matrix4();
    m.decompose(this.objectFrame.position, this.objectFrame.quaternion, this.objectFrame.scale);
  }

  // candidates: [{position, orientation, gripper, parameters, ...}] in the object frame; colours: a THREE.Color each.
  // detail 'grippers' draws the gripper at each; 'frames' (the level of detail for thousands) a stick back along each
  // approach in the candidate's colour and a tick along its closing axis: a software rasteriser fills every gripper's pixels,
  // and 10^4 overlapping grippers are unreadable anyway. `naive` draws one mesh per part and candidate: the simple
  // reference the frame-rate benchmark compares against.
  setCandidates(candidates, colours, { scene = {}, naive = false, axisLength = 0.015, detail = 'grippers' } = {}) {
    this.wake();
    this.clearCandidates();
    this.candidates = candidates;
    if (candidates.length === 0) return;
    if (detail === 'frames') {
      const frames = framesFor(candidates, colours, axisLength);
      this.candidateGroup.add(frames);
      this.picking.push(frames);
      return;
    }
    const byType = new Map();
    candidates.forEach((c, index) => {
      if (!byType.has(c.gripper)) byType.set(c.gripper, []);
      byType.get(c.gripper).push(index);
    });
    const material = new THREE.MeshStandardMaterial({ roughness: 0.6, metalness: 0.1 });
    const instance = new THREE.Matrix4();
    for (const [type, indices] of byType) {
      for (const part of partsFor(type, scene)) {
        if (naive) {
          for (const index of indices) {
            const mesh = new THREE.Mesh(part.geometry, new THREE.MeshStandardMaterial({ color: colours[index] }));
            poseMatrix(candidates[index]).multiply(part.local(candidates[index])).decompose(
              mesh.position, mesh.quaternion, mesh.scale);
            mesh.userData.index = index;
            this.candidateGroup.add(mesh);
            this.picking.push(mesh);
          }
          continue;
        }
        const mesh = new THREE.InstancedMesh(part.geometry, material, indices.length);
        indices.forEach((index, i) => {
          instance.copy(poseMatrix(candidates[index])).multiply(part.local(candidates[index]));
          mesh.setMatrixAt(i, instance);
          mesh.setColorAt(i, colours[index]);
        });
        mesh.userData.indices = indices;
        mesh.computeBoundingSphere();
        this.candidateGroup.add(mesh);
        this.picking.push(mesh);
      }
    }
    this.candidateGroup.add(axesFor(candidates, axisLength));
  }

  clearCandidates() {
    for (const child of [...this.candidateGroup.children]) {
      this.candidateGroup.remove(child);
      if (child.dispose) child.dispose();
    }
    this.picking = [];
    this.candidates = [];
    this.highlight(-1);
  }

  // A larger frame at candidate `index` (-1: none).
  highlight(index) {
    if (this.marker) this.objectFrame.remove(this.marker);
    this.marker = null;
    if (index < 0 || !this.candidates || !this.candidates[index]) return;
    this.marker = new THREE.AxesHelper(0.05);
    poseMatrix(this.candidates[index]).decompose(this.marker.position, this.marker.quaternion, this.marker.scale);
    this.objectFrame.add(this.marker);
  }

  pickOnClick() {
    const raycaster = new THREE.Raycaster();
    let down = null;
    this.renderer.domElement.addEventListener('pointerdown', (e) => { down = [e.clientX, e.clientY]; });
    this.renderer.domElement.addEventListener('pointerup', (e) => {
      if (!down || Math.hypot(e.clientX - down[0], e.clientY - down[1]) > 4) return; // a drag, not a click
      const rect = this.renderer.domElement.getBoundingClientRect();
      const pointer = new THREE.Vector2(((e.clientX - rect.left) / rect.width) * 2 - 1,
        -((e.clientY - rect.top) / rect.height) * 2 + 1);
      raycaster.setFromCamera(pointer, this.camera);
      raycaster.params.Line.threshold = 0.002;
      const hit = raycaster.intersectObjects(this.picking, false)[0];
      if (!hit) return;
      let index = hit.object.userData.index;
      if (hit.object.isInstancedMesh) index = hit.object.userData.indices[hit.instanceId];
      else if (hit.object.isLineSegments) index = Math.floor(hit.index / hit.object.userData.verticesPerCandidate);
      this.highlight(index);
      this.onPick(index);
    });
  }

  // Where candidate `index`'s first part (or its approach stick's middle) is on the page, in client pixels (for tests
  // that click it).
  screenPointOfCandidate(index) {
    const owns = (m) => (m.isInstancedMesh ? m.userData.indices.includes(index) : m.isLineSegments || m.userData.index === index);
    const mesh = this.picking.find(owns);
    if (!mesh) return null;
    const matrix = new THREE.Matrix4();
    if (mesh.isInstancedMesh) mesh.getMatrixAt(mesh.userData.indices.indexOf(index), matrix);
    if (mesh.isLineSegments) {
      const at = mesh.geometry.attributes.position;
      const first = index * mesh.userData.verticesPerCandidate + STICK_VERTEX;
      matrix.makeTranslation((at.getX(first) + at.getX(first + 1)) / 2, (at.getY(first) + at.getY(first + 1)) / 2,
        (at.getZ(first) + at.getZ(first + 1)) / 2);
    }
    mesh.updateMatrixWorld(true);
    const point = new THREE.Vector3().setFromMatrixPosition(matrix.premultiply(mesh.matrixWorld)).project(this.camera);
    const rect = this.renderer.domElement.getBoundingClientRect();
    return { x: rect.left + ((point.x + 1) / 2) * rect.width, y: rect.top + ((1 - point.y) / 2) * rect.height };
  }

  // Points the camera at the object, the candidates and what a view added (a robot, a TCP), from the direction it
  // looks now, near enough that their bounding sphere just fits the narrower of the two fields of view.
  frameAll() {
    const bounds = this.framedBounds();
    if (bounds.isEmpty()) return;
    const sphere = bounds.getBoundingSphere(new THREE.Sphere());
    const radius = Math.max(sphere.radius, 0.025);
    const vertical = THREE.MathUtils.degToRad(this.camera.fov);
    const horizontal = 2 * Math.atan(Math.tan(vertical / 2) * this.camera.aspect);
    const distance = (1.1 * radius) / Math.sin(Math.min(vertical, horizontal) / 2);
    const direction = this.camera.position.clone().sub(this.controls.target);
    if (direction.lengthSq() < 1e-12) direction.set(0.8, -1.1, 0.8);
    this.controls.target.copy(sphere.center);
    this.camera.position.copy(sphere.center).add(direction.normalize().multiplyScalar(distance));
    this.camera.lookAt(sphere.center);
    this.controls.update();
    this.cameraTaken = false;
    this.wake();
  }

  // How many corners of the box frameAll frames lie outside the camera's view (for tests of the framing).
  cornersOutOfView() {
    const box = this.framedBounds();
    let outside = 0;
    for (let i = 0; i < 8; ++i) {
      const corner = new THREE.Vector3(i & 1 ? box.max.x : box.min.x, i & 2 ? box.max.y : box.min.y, i & 4 ? box.max.z : box.min.z);
      const seen = corner.project(this.camera);
      if (Math.abs(seen.x) > 1 || Math.abs(seen.y) > 1 || Math.abs(seen.z) > 1) outside += 1;
    }
    return outside;
  }

  framedBounds() {
    return new THREE.Box3().setFromObject(this.objectFrame).union(new THREE.Box3().setFromObject(this.extras));
  }

  // Frames again as what is drawn grows (grasps taught one by one), until the user takes the camera.
  keepFramed() {
    if (!this.cameraTaken) this.frameAll();
  }

  // A TransformControls gizmo on `object` (in the object frame); returns the controls.
  attachGizmo(object) {
    this.objectFrame.add(object);
    const gizmo = new TransformControls(this.camera, this.renderer.domElement);
    gizmo.attach(object);
    gizmo.setSize(0.8);
    gizmo.addEventListener('dragging-changed', (e) => { this.controls.enabled = !e.value; });
    gizmo.addEventListener('change', () => this.wake());
    this.scene.add(gizmo.getHelper ? gizmo.getHelper() : gizmo);
    return gizmo;
  }

  detachGizmo(gizmo, object) {
    gizmo.detach();
    this.scene.remove(gizmo.getHelper ? gizmo.getHelper() : gizmo);
    gizmo.dispose();
    this.objectFrame.remove(object);
  }

  // Where the ray from `origin` along `direction` (object frame) first meets the object's model, or null.
  surfaceHit(origin, direction) {
    if (!this.objectMesh) return null;
    this.objectFrame.updateMatrixWorld(true);
    const toWorld = this.objectFrame.matrixWorld;
    const o = origin.clone().applyMatrix4(toWorld);
    const d = direction.clone().transformDirection(toWorld);
    const hit = new THREE.Raycaster(o, d).intersectObject(this.objectMesh, true)[0];
    if (!hit) return null;
    return hit.point.applyMatrix4(toWorld.clone().invert());
  }
}

function isSoftwareRenderer(renderer) {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '';
  return /swiftshader|llvmpipe|softpipe|software/i.test(name);
}

function objectMaterial() {
  return new THREE.MeshStandardMaterial({ color: 0xb8c0c8, roughness: 0.45, metalness: 0.3, side: THREE.DoubleSide });
}

// The level of detail for thousands: per candidate a stick back along its approach (z) in the candidate's colour, and
// a tick along its closing axis (x) in red: two lines, where the full frame would be three and a gripper 36
// triangles.
const STICK_VERTEX = 0;
const STICK_LENGTH = 0.04;

function framesFor(candidates, colours, tickLength) {
  const perCandidate = 4;
  const positions = new Float32Array(candidates.length * perCandidate * 3);
  const vertexColours = new Float32Array(candidates.length * perCandidate * 3);
  const origin = new THREE.Vector3();
  const tip = new THREE.Vector3();
  candidates.forEach((c, i) => {
    const m = poseMatrix(c);
    origin.setFromMatrixPosition(m);
    const at = i * perCandidate * 3;
    [[0, 0, -STICK_LENGTH, colours[i]], [tickLength, 0, 0, AXIS_COLOURS[0]]].forEach(([x, y, z, colour], line) => {
      tip.set(x, y, z).applyMatrix4(m);
      positions.set([origin.x, origin.y, origin.z, tip.x, tip.y, tip.z], at + line * 6);
      vertexColours.set([colour.r, colour.g, colour.b, colour.r, colour.g, colour.b], at + line * 6);
    });
  });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(vertexColours, 3));
  const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
  lines.name = 'approaches';
  lines.userData.verticesPerCandidate = perCandidate;
  return lines;
}

function axesFor(candidates, length) {
  const positions = new Float32Array(candidates.length * 18);
  const colours = new Float32Array(candidates.length * 18);
  const origin = new THREE.Vector3();
  const tip = new THREE.Vector3();
  candidates.forEach((c, i) => {
    const m = poseMatrix(c);
    origin.setFromMatrixPosition(m);
    for (let axis = 0; axis < 3; axis += 1) {
      tip.set(axis === 0 ? length : 0, axis === 1 ? length : 0, axis === 2 ? length : 0).applyMatrix4(m);
      const at = i * 18 + axis * 6;
      positions.set([origin.x, origin.y, origin.z, tip.x, tip.y, tip.z], at);
      const { r, g, b } = AXIS_COLOURS[axis];
      colours.set([r, g, b, r, g, b], at);
    }
  });
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  const lines = new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true }));
  lines.name = 'tcp frames';
  return lines;
}
