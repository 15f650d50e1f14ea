// The MuJoCo engine (libmujoco 2.2.2 from Debian). Models are compiled from MJCF text through MuJoCo's virtual file
// system, so nothing is written to disk. The hand follows a mocap target through a stiff weld, so it goes where a
// trial puts it and carries what it holds.
#include "mjcf.hpp"

#include <grasp/physics/simulation.hpp>

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace grasp::physics {

namespace {

struct ModelDeleter {
    void operator()(mjModel* model) const { mj_deleteModel(model); }
};
struct DataDeleter {
    void operator()(mjData* data) const { mj_deleteData(data); }
};
using ModelPointer = std::unique_ptr<mjModel, ModelDeleter>;
using DataPointer = std::unique_ptr<mjData, DataDeleter>;

ModelPointer compile(const std::string& text) {
    // mjVFS holds its file names inline (megabytes): on the heap, not the stack. MuJoCo's XML parser keeps global
    // state, so compiles take turns.
    static std::mutex parser;
    const std::lock_guard<std::mutex> lock(parser);
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    const char* name = "scene.xml";
    if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(text.size())) != 0) {
        throw std::invalid_argument("MuJoCo: the scene does not fit its virtual file system");
    }
    std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], text.data(), text.size());
    char error[1024] = "";
    ModelPointer model(mj_loadXML(name, vfs.get(), error, sizeof error));
    mj_deleteVFS(vfs.get());
    if (!model) throw std::invalid_argument(std::string("MuJoCo: ") + error);
    return model;
}

int id_of(const mjModel* model, int type, const char* name) {
    const int id = mj_name2id(model, type, name);
    if (id < 0) throw std::logic_error(std::string("MuJoCo model without ") + name);
    return id;
}

class MujocoSimulation final : public Simulation {
public:
    MujocoSimulation(ModelPointer model, const Scene& scene) :
        model_(std::move(model)), data_(mj_makeData(model_.get())), max_opening_(scene.gripper.max_opening_m) {
        object_ = id_of(model_.get(), mjOBJ_BODY, mjcf::object_body);
        hand_ = id_of(model_.get(), mjOBJ_BODY, mjcf::hand_body);
        left_ = id_of(model_.get(), mjOBJ_BODY, mjcf::left_finger_body);
        right_ = id_of(model_.get(), mjOBJ_BODY, mjcf::right_finger_body);
        left_q_ = model_->jnt_qposadr[id_of(model_.get(), mjOBJ_JOINT, mjcf::left_joint)];
        right_q_ = model_->jnt_qposadr[id_of(model_.get(), mjOBJ_JOINT, mjcf::right_joint)];
        mocap_ = model_->body_mocapid[id_of(model_.get(), mjOBJ_BODY, mjcf::hand_target_body)];
        mj_forward(model_.get(), data_.get());
    }

    void move_hand(const geometry::Pose& tcp) override {
        const Eigen::Quaterniond q = tcp.orientation.normalized();
        for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * mocap_ + i] = tcp.position[i];
        const double quaternion[4] = {q.w(), q.x(), q.y(), q.z()};
        for (int i = 0; i < 4; ++i) data_->mocap_quat[4 * mocap_ + i] = quaternion[i];
    }

    void grip(double force_n) override {
        data_->ctrl[0] = force_n;
        data_->ctrl[1] = force_n;
    }

    void set_gravity(bool on) override { model_->opt.gravity[2] = on ? -9.81 : 0.0; }

    void push_object(const Eigen::Vector3d& force) override {
        for (int i = 0; i < 3; ++i) data_->xfrc_applied[6 * object_ + i] = force[i];
    }

    void step(double seconds) override {
        const long steps = std::lround(seconds / model_->opt.timestep);
        for (long i = 0; i < steps; ++i) mj_step(model_.get(), data_.get());
        // MuJoCo resets a simulation that diverged and says so only in its warnings: a trial must not read on.
        if (data_->warning[mjWARN_BADQACC].number > 0) {
            throw std::runtime_error(
                "MuJoCo: the simulation diverged (bad accelerations) at t = " + std::to_string(data_->time) + " s");
        }
    }

    double time() const override { return data_->time; }

    geometry::Pose object_pose() const override { return pose_of(object_); }
    geometry::Pose hand_pose() const override { return pose_of(hand_); }

    double opening_m() const override { return max_opening_ - data_->qpos[left_q_] - data_->qpos[right_q_]; }

    Contacts contacts() const override {
        Contacts contacts;
        for (int i = 0; i < data_->ncon; ++i) {
            const mjContact& contact = data_->contact[i];
            if (contact.dist > 0.0) continue;  // within the margin, not touching
            const int a = model_->geom_bodyid[contact.geom1], b = model_->geom_bodyid[contact.geom2];
            const auto touches = [&](int first, int second) {
                return (a == first && b == second) || (a == second && b == first);
            };
            contacts.left_pad |= touches(left_, object_);
            contacts.right_pad |= touches(right_, object_);
            contacts.palm_on_object |= touches(hand_, object_);
            contacts.object_on_support |= touches(0, object_);
            contacts.gripper_on_support |= touches(0, hand_) || touches(0, left_) || touches(0, right_);
        }
        return contacts;
    }

private:
    geometry::Pose pose_of(int body) const {
        geometry::Pose pose;
        for (int i = 0; i < 3; ++i) pose.position[i] = data_->xpos[3 * body + i];
        const mjtNum* q = data_->xquat + 4 * body;
        pose.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
        return pose;
    }

    ModelPointer model_;
    DataPointer data_;
    double max_opening_;
    int object_ = 0, hand_ = 0, left_ = 0, right_ = 0, mocap_ = 0;
    int left_q_ = 0, right_q_ = 0;
};

class MujocoEngine final : public Engine {
public:
    std::string name() const override { return std::string("MuJoCo ") + mj_versionString(); }

    std::unique_ptr<Simulation> create(const Scene& scene) const override {
        const double density = scene.object.box_half_extents ? 0.0 : scene.object.mass_kg / volume(scene.object);
        return std::make_unique<MujocoSimulation>(compile(mjcf::scene(scene, density)), scene);
    }

    double volume(const ObjectModel& object) const override {
        const ModelPointer alone = compile(mjcf::object_alone(object));  // at density 1, its mass is its volume
        const double volume = alone->body_mass[id_of(alone.get(), mjOBJ_BODY, mjcf::object_body)];
        if (!(volume > 0.0)) throw std::invalid_argument("the object's convex parts enclose no volume");
        return volume;
    }
};

}  // namespace

std::unique_ptr<Engine> mujoco_engine() { return std::make_unique<MujocoEngine>(); }

}  // namespace grasp::physics
