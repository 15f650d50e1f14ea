// The web GUI's static files (hosts/web-gui, built by npm at build time into <prefix>/share/grasp/web), read into
// memory once so that serving them touches no file and no path a request names. When the build skipped the GUI (npm
// unreachable), the folder holds SKIPPED with the reason instead, and the server says so.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>

namespace grasp::web {

struct WebAsset {
    std::string content_type;
    std::shared_ptr<const std::string> body;  // shared with every answer in flight
};

class WebAssets {
public:
    WebAssets() = default;
    // Reads every regular file directly in `dir` (no subfolders); a missing or unbuilt folder gives no assets and a
    // reason. Throws std::runtime_error only when a file is there but cannot be read.
    static WebAssets load(const std::filesystem::path& dir);

    // The asset for a URL path below /gui/ ("" is the index); null for anything else.
    const WebAsset* find(const std::string& name) const;
    bool empty() const { return assets_.empty(); }
    // Why there are no assets: the build's SKIPPED note, or that the folder is missing.
    const std::string& missing_reason() const { return missing_reason_; }

private:
    std::map<std::string, WebAsset> assets_;
    std::string missing_reason_;
};

// The folder graspd and `grasp view` serve the GUI from: GRASP_WEB_DIR, else <prefix>/share/grasp/web.
std::filesystem::path web_dir();

}  // namespace grasp::web
