// The MJCF text for a grasp scene: MuJoCo's model of docs/evaluation.md's gripper, object and support.
#pragma once

#include <grasp/physics/simulation.hpp>

#include <string>

namespace grasp::physics::mjcf {

// Names the engine finds its parts by.
inline constexpr const char* object_body = "object";
inline constexpr const char* hand_body = "hand";
inline constexpr const char* hand_target_body = "hand_target";  // the mocap body the hand is welded to
// The hand stands for an arm, whose inertia dwarfs a part's: with a light hand (0.2 to 20 kg) the weld gave under the
// fingers' reaction and pinches at 1.1 mu* slipped; from 50 kg on the friction-limit tests hold.
inline constexpr double hand_mass_kg = 100.0;
inline constexpr const char* left_finger_body = "left_finger";
inline constexpr const char* right_finger_body = "right_finger";
inline constexpr const char* left_joint = "left";
inline constexpr const char* right_joint = "right";

inline constexpr const char* lip_body = "lip";  // a suction cup's lip segments

inline constexpr const char* support_body = "support";

// Throws std::invalid_argument for what MuJoCo could not build or would build wrong, in our words.
void check(const Scene& scene);

// The whole scene. `object_density` is the object's mass over its volume (kg/m³); a box carries its mass instead.
std::string scene(const Scene& scene, double object_density);

// The object alone at density 1, so that the compiled body's mass is its volume.
std::string object_alone(const ObjectModel& object);

}  // namespace grasp::physics::mjcf
