#include <grasp/geometry/frame_tree.hpp>

namespace grasp::geometry {

void FrameTree::set(const std::string& frame, const std::string& parent, const Pose& pose_in_parent) {
    if (frame.empty()) throw FrameError("a frame needs a name");
    if (frame == world) throw FrameError("the world frame cannot be given a parent");
    if (!contains(parent)) throw FrameError("frame '" + frame + "': unknown parent frame '" + parent + "'");
    for (std::string ancestor = parent; ancestor != world; ancestor = links_.at(ancestor).parent) {
        if (ancestor == frame) {
            throw FrameError("frame '" + frame + "' under '" + parent + "' would make a cycle");
        }
    }
    links_[frame] = Link{parent, pose_in_parent};
}

bool FrameTree::contains(const std::string& frame) const { return frame == world || links_.count(frame) > 0; }

Pose FrameTree::in_world(const std::string& frame) const {
    Pose pose = Pose::identity();
    for (std::string current = frame; current != world;) {
        auto it = links_.find(current);
        if (it == links_.end()) throw FrameError("unknown frame '" + current + "'");
        pose = it->second.pose_in_parent * pose;
        current = it->second.parent;
    }
    return pose;
}

Pose FrameTree::pose_of(const std::string& frame, const std::string& base) const {
    return in_world(base).inverse() * in_world(frame);
}

std::vector<std::string> FrameTree::frames() const {
    std::vector<std::string> names{world};
    for (const auto& [name, link] : links_) names.push_back(name);
    return names;
}

}  // namespace grasp::geometry
