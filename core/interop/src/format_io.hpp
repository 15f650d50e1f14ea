// Each format's reader and writer (one source file each); formats.cpp dispatches to them.
#pragma once

#include <grasp/interop/formats.hpp>

namespace grasp::interop {

dataset::Dataset read_moveit_msgs(const std::filesystem::path& file, Format format, Conversion& conversion);
void write_moveit_msgs(const std::filesystem::path& file, Format format, const dataset::Dataset& dataset,
                       Conversion& conversion);

dataset::Dataset read_graspit(const std::filesystem::path& file, Conversion& conversion);
void write_graspit(const std::filesystem::path& folder, const dataset::Dataset& dataset, Conversion& conversion);

dataset::Dataset read_acronym(const std::filesystem::path& file, Conversion& conversion);
void write_acronym(const std::filesystem::path& file, const dataset::Dataset& dataset, Conversion& conversion);

dataset::Dataset read_graspnet(const std::filesystem::path& file, Conversion& conversion);
void write_graspnet(const std::filesystem::path& file, const dataset::Dataset& dataset, Conversion& conversion);

dataset::Dataset read_isaac_grasp(const std::filesystem::path& file, Conversion& conversion);
void write_isaac_grasp(const std::filesystem::path& file, const dataset::Dataset& dataset, Conversion& conversion);

// The most grasps one file may hold: 10^7, the most a synthesis job makes.
constexpr std::size_t max_grasps_per_file = 10'000'000;

// Refuses, naming the file, a file of `grasps` grasps that this machine has not the free memory to convert (its
// MemAvailable, and the address-space limit when one is set): a file declares its size before it holds it, and a
// conversion that dies of std::bad_alloc names nothing.
void require_memory_for(const std::filesystem::path& file, const std::string& key, std::size_t grasps);

// An error in `file` at `key` (and the line where there is one).
[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& key, const std::string& message,
                         int line = 0);

}  // namespace grasp::interop
