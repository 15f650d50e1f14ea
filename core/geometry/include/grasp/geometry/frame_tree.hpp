// Named frames (world, object, tcp, robot base, workspace, camera ...) as a tree rooted at "world"; resolves the
// pose of any frame in any other.
#pragma once

#include <grasp/geometry/pose.hpp>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::geometry {

class FrameError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class FrameTree {
public:
    static constexpr const char* world = "world";

    // Sets (or replaces) `frame` as `pose_in_parent` relative to `parent`, which must be known. Throws FrameError
    // when it would make a cycle or redefine the world.
    void set(const std::string& frame, const std::string& parent, const Pose& pose_in_parent);

    bool contains(const std::string& frame) const;

    // The pose of `frame` expressed in `base`. Throws FrameError naming an unknown frame.
    Pose pose_of(const std::string& frame, const std::string& base = world) const;

    std::vector<std::string> frames() const;

private:
    struct Link {
        std::string parent;
        Pose pose_in_parent;
    };
    Pose in_world(const std::string& frame) const;

    std::map<std::string, Link> links_;
};

}  // namespace grasp::geometry
