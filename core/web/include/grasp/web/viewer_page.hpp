// The page a VIEWER step writes (docs/gui.md): the built GUI's index.html with its style and its script inlined and,
// in a JSON island the GUI reads instead of fetching (hosts/web-gui/src/api.js), the scene as GET /scene answers it,
// the object's model, and one dataset as GET /datasets/NAME lists its candidates. The page loads nothing, so it opens
// from a file or a mail attachment.
#pragma once

#include <grasp/web/viewer_scene.hpp>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

namespace grasp::web {

// Writes the page to `output` atomically. `candidate(i)` gives candidate i of `count` in the candidate JSON
// (dataset::to_json), each written as soon as it is made: a page of 10^5 candidates holds no document of them all.
// Throws std::runtime_error when the GUI in `web_dir` is not built (or not the GUI), InputError for a model that
// cannot be read.
void write_viewer_page(const std::filesystem::path& output, const std::filesystem::path& web_dir,
                       const ViewerScene& scene, const std::string& dataset_name, std::size_t count,
                       const std::function<nlohmann::json(std::size_t)>& candidate);

}  // namespace grasp::web
