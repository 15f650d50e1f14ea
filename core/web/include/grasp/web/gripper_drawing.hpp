// What the GUI draws grippers from and reads their parameters by, for GET /scene and the viewer page alike, so that
// the GUI applies no default and indexes no parameter by slot:
//   gripper     the scene's gripper description as read (config::to_json: every default applied, a jaw's boxes), or
//               null;
//   grippers    a drawing for each gripper type with a shape (parallel jaws, suction cups): the scene's description
//               for its own type, the SDK's defaults for the others;
//   layouts     each gripper type's parameter names, in the order of gripper/parameters;
//   dof_joints  the URDF joints each type's DOFs set.
#pragma once

#include <grasp/dataset/registry.hpp>

#include <nlohmann/json.hpp>

#include <filesystem>

namespace grasp::web {

// `description` may be empty (none); throws InputError for one that cannot be read.
nlohmann::json gripper_drawings(const std::filesystem::path& description, const dataset::Registry& registry);

}  // namespace grasp::web
