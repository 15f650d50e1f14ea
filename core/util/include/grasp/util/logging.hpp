// The one place that configures logging: a console sink on stderr and, optionally, a log file.
#pragma once

#include <filesystem>
#include <optional>
#include <spdlog/spdlog.h>
#include <string>

namespace grasp {

// Accepts spdlog's names and the thesis' ROS names (DEBUG, INFO, WARN, ERROR, FATAL), case-insensitive.
// Throws std::invalid_argument for anything else.
spdlog::level::level_enum parse_log_level(const std::string& name);

void configure_logging(spdlog::level::level_enum level, const std::optional<std::filesystem::path>& log_file = {});

}  // namespace grasp
