#include <grasp/util/logging.hpp>

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <stdexcept>

namespace grasp {

spdlog::level::level_enum parse_log_level(const std::string& name) {
    std::string lower = name;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
    static const std::map<std::string, spdlog::level::level_enum> levels{
        {"trace", spdlog::level::trace},    {"debug", spdlog::level::debug},       {"info", spdlog::level::info},
        {"warn", spdlog::level::warn},      {"warning", spdlog::level::warn},      {"error", spdlog::level::err},
        {"fatal", spdlog::level::critical}, {"critical", spdlog::level::critical}, {"off", spdlog::level::off}};
    auto it = levels.find(lower);
    if (it == levels.end()) {
        throw std::invalid_argument("unknown log level '" + name +
                                    "' (use trace, debug, info, warn, error, fatal or off)");
    }
    return it->second;
}

void configure_logging(spdlog::level::level_enum level, const std::optional<std::filesystem::path>& log_file) {
    std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
    if (log_file) sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_file->string(), true));
    auto logger = std::make_shared<spdlog::logger>("grasp", sinks.begin(), sinks.end());
    logger->set_level(level);
    logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
    spdlog::set_default_logger(logger);
}

}  // namespace grasp
