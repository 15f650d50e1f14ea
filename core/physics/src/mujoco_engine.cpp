// The MuJoCo engine (libmujoco 2.2.2 from Debian). Models are compiled from MJCF text through MuJoCo's virtual file
// system, so nothing is written to disk. The hand follows a mocap target through a stiff weld, so it goes where a
// trial puts it and carries what it holds.
#include "mjcf.hpp"

#include <grasp/physics/simulation.hpp>

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>
#include <vector>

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

// Compiling a scene takes most of a short trial (MuJoCo computes the hull of every convex part), while trials of one
// evaluation differ only in friction, mass and poses. So a scene is compiled once with those at canonical values, kept
// here, and each trial gets a copy with its own values set (apply() below).
class ModelCache {
public:
    ModelPointer copy_of(const std::string& text) {
        const std::lock_guard<std::mutex> lock(mutex_);
        auto found =
            std::find_if(models_.begin(), models_.end(), [&](const auto& entry) { return entry.first == text; });
        if (found == models_.end()) {
            if (models_.size() == capacity) models_.erase(models_.begin());
            models_.emplace_back(text, compile(text));
            found = models_.end() - 1;
        }
        return ModelPointer(mj_copyModel(nullptr, found->second.get()));
    }

private:
    static constexpr std::size_t capacity = 4;  // the scenes of one evaluation: an object with and without support
    std::mutex mutex_;
    std::vector<std::pair<std::string, ModelPointer>> models_;
};

int id_of(const mjModel* model, int type, const char* name) {
    const int id = mj_name2id(model, type, name);
    if (id < 0) throw std::logic_error(std::string("MuJoCo model without ") + name);
    return id;
}

void set_free_body(mjModel* model, int body, const geometry::Pose& pose) {
    const int qpos = model->jnt_qposadr[model->body_jntadr[body]];
    const Eigen::Quaterniond q = pose.orientation.normalized();
    const double values[7] = {pose.position.x(), pose.position.y(), pose.position.z(), q.w(), q.x(), q.y(), q.z()};
    std::copy(values, values + 7, model->qpos0 + qpos);
}

// A trial's own values on a copy of the canonical model: compiled at friction 1, mass 1, poses at the origin and the
// support at height 0, each of which scales or moves exactly.
void apply(mjModel* model, const Scene& scene) {
    for (int g = 0; g < model->ngeom; ++g) model->geom_friction[3 * g] = scene.friction;
    const int object = id_of(model, mjOBJ_BODY, mjcf::object_body);
    model->body_mass[object] *= scene.object.mass_kg;
    for (int k = 0; k < 3; ++k) model->body_inertia[3 * object + k] *= scene.object.mass_kg;
    set_free_body(model, object, scene.object_in_world);
    set_free_body(model, id_of(model, mjOBJ_BODY, mjcf::hand_body), scene.hand_in_world);
    const int target = id_of(model, mjOBJ_BODY, mjcf::hand_target_body);
    const Eigen::Quaterniond q = scene.hand_in_world.orientation.normalized();
    for (int k = 0; k < 3; ++k) model->body_pos[3 * target + k] = scene.hand_in_world.position[k];
    const double quaternion[4] = {q.w(), q.x(), q.y(), q.z()};
    std::copy(quaternion, quaternion + 4, model->body_quat + 4 * target);
    const auto* jaw = std::get_if<ParallelJaw>(&scene.gripper);
    if (jaw && scene.opening_m) {
        // The fingers cannot open past the opening: each joint's lower limit is where it starts (MujocoSimulation).
        // A slide joint's qpos0 is its reference, not its start: moving it would move the finger's zero instead.
        const double travel = std::clamp((jaw->stroke_max_m - *scene.opening_m) / 2.0, 0.0, jaw->stroke_max_m / 2.0);
        for (const char* name : {mjcf::left_joint, mjcf::right_joint}) {
            model->jnt_range[2 * id_of(model, mjOBJ_JOINT, name)] = travel;
        }
    }
    if (scene.support_height_m) {
        model->body_pos[3 * id_of(model, mjOBJ_BODY, mjcf::support_body) + 2] = *scene.support_height_m;
    }
}

class MujocoSimulation final : public Simulation {
public:
    MujocoSimulation(ModelPointer model, const Scene& scene) :
        model_(std::move(model)), data_(mj_makeData(model_.get())) {
        mj_setConst(model_.get(), data_.get());  // the constants that follow from the masses and poses just set
        mj_resetData(model_.get(), data_.get());
        object_ = id_of(model_.get(), mjOBJ_BODY, mjcf::object_body);
        hand_ = id_of(model_.get(), mjOBJ_BODY, mjcf::hand_body);
        if (const auto* jaw = std::get_if<ParallelJaw>(&scene.gripper)) {
            max_opening_ = jaw->stroke_max_m;
            for (const char* name : {mjcf::left_joint, mjcf::right_joint}) {  // at their lower limits: the opening
                const int joint = id_of(model_.get(), mjOBJ_JOINT, name);
                data_->qpos[model_->jnt_qposadr[joint]] = model_->jnt_range[2 * joint];
            }
            left_ = id_of(model_.get(), mjOBJ_BODY, mjcf::left_finger_body);
            right_ = id_of(model_.get(), mjOBJ_BODY, mjcf::right_finger_body);
            left_q_ = model_->jnt_qposadr[id_of(model_.get(), mjOBJ_JOINT, mjcf::left_joint)];
            right_q_ = model_->jnt_qposadr[id_of(model_.get(), mjOBJ_JOINT, mjcf::right_joint)];
        } else {
            lip_ = id_of(model_.get(), mjOBJ_BODY, mjcf::lip_body);
            holding_force_ = std::get<SuctionCup>(scene.gripper).holding_force_n();
        }
        mocap_ = model_->body_mocapid[id_of(model_.get(), mjOBJ_BODY, mjcf::hand_target_body)];
        support_ = mj_name2id(model_.get(), mjOBJ_BODY, mjcf::support_body);  // -1 when there is none
        mj_forward(model_.get(), data_.get());
    }

    void move_hand(const geometry::Pose& tcp) override {
        const Eigen::Quaterniond q = tcp.orientation.normalized();
        for (int i = 0; i < 3; ++i) data_->mocap_pos[3 * mocap_ + i] = tcp.position[i];
        const double quaternion[4] = {q.w(), q.x(), q.y(), q.z()};
        for (int i = 0; i < 4; ++i) data_->mocap_quat[4 * mocap_ + i] = quaternion[i];
    }

    void grip(double force_n) override {
        if (lip_ >= 0) {
            data_->ctrl[0] = std::clamp(force_n, 0.0, holding_force_);
        } else {
            data_->ctrl[0] = force_n;
            data_->ctrl[1] = force_n;
        }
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

    double opening_m() const override {
        return lip_ >= 0 ? 0.0 : max_opening_ - data_->qpos[left_q_] - data_->qpos[right_q_];
    }

    Contacts contacts() const override {
        Contacts contacts;
        // Read at every step of an approach: a jaw's call allocates nothing.
        std::vector<bool> lip_segment(lip_ >= 0 ? static_cast<std::size_t>(model_->ngeom) : 0, false);
        for (int i = 0; i < data_->ncon; ++i) {
            const mjContact& contact = data_->contact[i];
            const int a = model_->geom_bodyid[contact.geom1], b = model_->geom_bodyid[contact.geom2];
            const auto touches = [&](int first, int second) {
                return (a == first && b == second) || (a == second && b == first);
            };
            if (lip_ >= 0 && touches(lip_, object_)) {  // within the margin: the compliance the bellows reach across
                lip_segment[static_cast<std::size_t>(a == lip_ ? contact.geom1 : contact.geom2)] = true;
                continue;
            }
            // Touching: overlapping, or carrying a force. A convex mesh held by a pad sits a hair apart (dist > 0)
            // while its contact carries the grip, which dist alone read as "dropped".
            mjtNum force[6];
            mj_contactForce(model_.get(), data_.get(), i, force);
            if (contact.dist > 0.0 && !(force[0] > 0.0)) continue;
            contacts.left_pad |= touches(left_, object_);
            contacts.right_pad |= touches(right_, object_);
            contacts.palm_on_object |= touches(hand_, object_);
            contacts.object_on_support |= touches(support_, object_);
            contacts.gripper_on_support |= touches(support_, hand_) || touches(support_, left_) ||
                                           touches(support_, right_) || touches(support_, lip_);
        }
        contacts.lip_segments_on_object = static_cast<int>(std::count(lip_segment.begin(), lip_segment.end(), true));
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
    double max_opening_ = 0.0;
    double holding_force_ = 0.0;
    int object_ = 0, hand_ = 0, left_ = -1, right_ = -1, lip_ = -1, mocap_ = 0, support_ = -1;
    int left_q_ = 0, right_q_ = 0;
};

class MujocoEngine final : public Engine {
public:
    std::string name() const override { return std::string("MuJoCo ") + mj_versionString(); }

    std::unique_ptr<Simulation> create(const Scene& scene) const override {
        Scene canonical = scene;
        canonical.friction = 1.0;
        canonical.object.mass_kg = 1.0;
        canonical.object_in_world = geometry::Pose{};
        canonical.hand_in_world = geometry::Pose{};
        if (canonical.support_height_m) canonical.support_height_m = 0.0;
        mjcf::check(scene);
        const double density = scene.object.box_half_extents ? 0.0 : 1.0 / volume(scene.object);
        ModelPointer model = cache_.copy_of(mjcf::scene(canonical, density));
        apply(model.get(), scene);
        return std::make_unique<MujocoSimulation>(std::move(model), scene);
    }

    double volume(const ObjectModel& object) const override {
        const ModelPointer alone = cache_.copy_of(mjcf::object_alone(object));  // at density 1, its mass is its volume
        const double volume = alone->body_mass[id_of(alone.get(), mjOBJ_BODY, mjcf::object_body)];
        if (!(volume > 0.0)) throw std::invalid_argument("the object's convex parts enclose no volume");
        return volume;
    }

private:
    mutable ModelCache cache_;
};

}  // namespace

std::unique_ptr<Engine> mujoco_engine() { return std::make_unique<MujocoEngine>(); }

}  // namespace grasp::physics
