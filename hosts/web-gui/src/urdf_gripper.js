// The gripper's own URDF (graspd.yaml's gui/gripper_urdf), drawn at one candidate with its DOFs set on the joints the
// registry names for its gripper type (thesis §4.1.4.5: method and gripper type say how to read DOFs). Collision
// meshes are drawn: the shipped Robotiq package has no visual ones. Files come through the API, with the token.
import * as THREE from 'three';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import URDFLoader from 'urdf-loader';
import { bytes, text } from './api.js';
import { poseMatrix } from './grippers.js';

export class UrdfGripper {
  // info: /scene's gripper_urdf; dofJoints: /scene's dof_joints.
  static async load(info, dofJoints) {
    const loader = new URDFLoader();
    loader.parseVisual = false;
    loader.parseCollision = true;
    loader.packages = () => info.package_url.replace(/\/$/, '');
    const material = new THREE.MeshStandardMaterial({ color: 0x3d4450, roughness: 0.5, metalness: 0.4 });
    const pending = [];
    loader.loadMeshCb = (path, manager, urdfMaterial, done) => {
      pending.push(bytes(path).then((data) => done(new THREE.Mesh(new STLLoader().parse(data), material)))
        .catch((e) => done(null, e)));
    };
    const robot = loader.parse(await text(info.url));
    await Promise.all(pending);
    robot.traverse((child) => { if (child.isURDFCollider) child.visible = true; });
    return new UrdfGripper(robot, poseMatrix(info.tcp).invert(), dofJoints || {});
  }

  constructor(robot, urdfInTcp, dofJoints) {
    this.robot = robot;
    this.urdfInTcp = urdfInTcp;
    this.dofJoints = dofJoints;
    this.robot.name = 'gripper URDF';
  }

  // Poses the gripper at `candidate` (in its parent's frame) with its DOFs on the registry's joints; returns the joint
  // values set, by name.
  place(candidate) {
    const names = this.dofJoints[String(candidate.gripper)] || [];
    const set = {};
    names.forEach((name, i) => {
      const value = candidate.dofs ? candidate.dofs[i] : undefined;
      if (this.robot.joints[name] && Number.isFinite(value)) {
        this.robot.joints[name].setJointValue(value);
        set[name] = value;
      }
    });
    poseMatrix(candidate).multiply(this.urdfInTcp).decompose(this.robot.position, this.robot.quaternion, this.robot.scale);
    return set;
  }
}
