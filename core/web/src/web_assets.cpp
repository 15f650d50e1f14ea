#include <grasp/config/yaml_file.hpp>
#include <grasp/web/web_assets.hpp>
#include <grasp/util/installation.hpp>

#include <cstdlib>
#include <stdexcept>

namespace grasp::web {

namespace {

std::string content_type_of(const std::filesystem::path& file) {
    static const std::map<std::string, std::string> types{{".html", "text/html; charset=utf-8"},
                                                          {".js", "text/javascript; charset=utf-8"},
                                                          {".css", "text/css; charset=utf-8"},
                                                          {".json", "application/json"},
                                                          {".map", "application/json"},
                                                          {".png", "image/png"},
                                                          {".svg", "image/svg+xml"}};
    const auto found = types.find(file.extension().string());
    return found == types.end() ? "application/octet-stream" : found->second;
}

}  // namespace

WebAssets WebAssets::load(const std::filesystem::path& dir) {
    WebAssets assets;
    std::error_code error;
    if (!std::filesystem::is_directory(dir, error)) {
        assets.missing_reason_ = "the web GUI is not built: no folder " + dir.string();
        return assets;
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir)) {
        if (!entry.is_regular_file()) continue;
        const std::string name = entry.path().filename().string();
        if (name == "SKIPPED") {
            assets.missing_reason_ = "the web GUI was skipped at build time: " + config::read_text_file(entry.path());
            continue;
        }
        assets.assets_[name] = {content_type_of(entry.path()),
                                std::make_shared<const std::string>(config::read_text_file(entry.path()))};
    }
    if (!assets.assets_.count("index.html")) {
        assets.assets_.clear();
        if (assets.missing_reason_.empty())
            assets.missing_reason_ = "the web GUI is not built: no " + dir.string() + "/index.html";
    }
    return assets;
}

const WebAsset* WebAssets::find(const std::string& name) const {
    const auto found = assets_.find(name.empty() ? "index.html" : name);
    return found == assets_.end() ? nullptr : &found->second;
}

std::filesystem::path web_dir() {
    if (const char* dir = std::getenv("GRASP_WEB_DIR"); dir && *dir) return dir;
    return installation::prefix() / "share" / "grasp" / "web";
}

}  // namespace grasp::web
