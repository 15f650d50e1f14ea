// The jaw physics simulates is the jaw the description gives: every box of sdk::boxes_of (what the GUI draws, from
// GET /scene) is a geom of the compiled MuJoCo model, of the same size and at the same place in the TCP frame, at any
// opening.
#include <grasp/physics/simulation.hpp>

#include "../src/mjcf.hpp"

#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <cstring>
#include <memory>

namespace {

using grasp::physics::ParallelJaw;
using grasp::physics::Scene;
namespace mjcf = grasp::physics::mjcf;

struct Compiled {
    std::unique_ptr<mjModel, void (*)(mjModel*)> model{nullptr, mj_deleteModel};
    std::unique_ptr<mjData, void (*)(mjData*)> data{nullptr, mj_deleteData};
};

// The scene's MJCF compiled, its fingers moved to `opening` and its kinematics computed.
Compiled compile(const Scene& scene, double opening) {
    const std::string text = mjcf::scene(scene, 1000.0);
    mjVFS vfs;
    mj_defaultVFS(&vfs);
    EXPECT_EQ(mj_makeEmptyFileVFS(&vfs, "scene.xml", static_cast<int>(text.size())), 0);
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, "scene.xml")], text.data(), text.size());
    char error[512] = "";
    Compiled c;
    c.model.reset(mj_loadXML("scene.xml", &vfs, error, sizeof error));
    mj_deleteVFS(&vfs);
    EXPECT_TRUE(c.model) << error;
    if (!c.model) return c;
    c.data.reset(mj_makeData(c.model.get()));
    const auto& jaw = std::get<ParallelJaw>(scene.gripper);
    for (const char* joint : {mjcf::left_joint, mjcf::right_joint}) {
        const int id = mj_name2id(c.model.get(), mjOBJ_JOINT, joint);
        c.data->qpos[c.model->jnt_qposadr[id]] = (jaw.stroke_max_m - opening) / 2.0;
    }
    mj_kinematics(c.model.get(), c.data.get());
    return c;
}

TEST(JawModel, EveryBoxOfTheDescriptionIsAGeomOfItsSizeWhereTheDescriptionPutsIt) {
    ParallelJaw jaw;
    jaw.stroke_max_m = 0.14;
    jaw.finger_length_m = 0.07;
    jaw.finger_thickness_m = 0.012;
    jaw.palm_width_m = 0.09;
    jaw.palm_depth_m = 0.07;
    jaw.palm_height_m = 0.03;
    Scene scene;
    scene.object.box_half_extents = Eigen::Vector3d(0.01, 0.01, 0.01);
    scene.object_in_world.position = Eigen::Vector3d(0.0, 0.0, -0.5);  // out of the way
    scene.gripper = jaw;
    for (const double opening : {0.14, 0.05}) {
        const Compiled c = compile(scene, opening);
        ASSERT_TRUE(c.model);
        const int hand = mj_name2id(c.model.get(), mjOBJ_BODY, mjcf::hand_body);
        const Eigen::Vector3d hand_at(c.data->xpos[3 * hand], c.data->xpos[3 * hand + 1], c.data->xpos[3 * hand + 2]);
        const auto boxes = grasp::sdk::boxes_of(jaw);
        ASSERT_EQ(boxes.size(), 5U) << "two pads, two links and the palm";
        for (const grasp::sdk::GripperBox& box : boxes) {
            const int geom = mj_name2id(c.model.get(), mjOBJ_GEOM, box.part.c_str());
            ASSERT_GE(geom, 0) << box.part;
            EXPECT_EQ(c.model->geom_type[geom], mjGEOM_BOX) << box.part;
            for (int axis = 0; axis < 3; ++axis) {
                EXPECT_NEAR(2.0 * c.model->geom_size[3 * geom + axis], box.size[static_cast<std::size_t>(axis)], 1e-9)
                    << box.part << " axis " << axis;
                const double expected =
                    box.centre[static_cast<std::size_t>(axis)] + (axis == 0 ? box.opens * opening / 2.0 : 0.0);
                EXPECT_NEAR(c.data->geom_xpos[3 * geom + axis] - hand_at[axis], expected, 1e-9)
                    << box.part << " axis " << axis << " at opening " << opening;
            }
        }
    }
}

}  // namespace
