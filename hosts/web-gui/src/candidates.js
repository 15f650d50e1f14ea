// How the GUI reads a candidate as the API writes it (core/dataset/candidate_json.hpp: id, method, gripper,
// parameters, dofs, parent_frame_id, position [x, y, z], orientation [x, y, z, w]) and a taught grasp as GET /grasps
// and the grasp_taught event carry it ({sequence, candidate, ...}). No DOM and no three.js here, so that
// tests/candidate_reader_test.mjs holds these readers against the C++ writer under node.

// A candidate's gripper parameter by its name in the registry's layout for its type (GET /scene's layouts), or
// undefined.
export function parameterOf(candidate, name, scene) {
  const layout = scene.layouts && scene.layouts[String(candidate.gripper)];
  const index = layout ? layout.indexOf(name) : -1;
  const value = index >= 0 && candidate.parameters ? candidate.parameters[index] : undefined;
  return Number.isFinite(value) ? value : undefined;
}

// Parameters in the registry's layout for `type` with the named ones set (the rest 0): what the manual feeder saves.
export function parametersFor(type, values, scene) {
  const layout = (scene.layouts && scene.layouts[String(type)]) || [];
  return layout.map((name) => (name in values ? values[name] : 0));
}

// The quality the C++ reads (dataset::quality_of, written into every candidate's JSON), or undefined.
export function qualityOf(candidate) {
  return Number.isFinite(candidate.quality) ? candidate.quality : undefined;
}

// A pose's position and orientation as numbers ({position: [x, y, z], orientation: [x, y, z, w]}); throws on any
// other shape, so that a change of the wire form is an error, not a gripper drawn at the origin.
export function poseOf(pose) {
  const numbers = (values, count, what) => {
    if (!Array.isArray(values) || values.length !== count || !values.every(Number.isFinite)) {
      throw new Error(`a pose's ${what} is ${count} numbers, not ${JSON.stringify(values)}`);
    }
    return values;
  };
  return { position: numbers(pose.position, 3, 'position'), orientation: numbers(pose.orientation, 4, 'orientation') };
}

// The taught grasps as candidates the viewer draws, each named by its sequence in the journal (the export's
// candidate_<sequence> too).
export function taughtCandidates(grasps) {
  return grasps.map((g) => ({ ...g.candidate, id: `grasp ${g.sequence}`, sequence: g.sequence }));
}
