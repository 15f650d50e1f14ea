#include <grasp/web/viewer_page.hpp>

#include <grasp/util/atomic_file.hpp>
#include <grasp/web/viewer_endpoints.hpp>
#include <grasp/web/web_assets.hpp>

#include <stdexcept>

namespace grasp::web {

namespace {

std::string base64(const std::string& bytes) {
    static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t left = std::min<std::size_t>(3, bytes.size() - i);
        uint32_t chunk = 0;
        for (std::size_t k = 0; k < 3; ++k)
            chunk = (chunk << 8) | (k < left ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        for (std::size_t k = 0; k < 4; ++k) out += k <= left ? digits[(chunk >> (18 - 6 * k)) & 63] : '=';
    }
    return out;
}

// Text placed inside <script> must not close it: "</" becomes "<\/", the same in JavaScript and in JSON strings.
void append_inside_script(std::string& out, const std::string& text) {
    std::size_t from = 0;
    for (std::size_t at; (at = text.find("</", from)) != std::string::npos; from = at + 1) {
        out.append(text, from, at + 1 - from);
        out += '\\';
    }
    out.append(text, from);
}

const std::string& asset(const WebAssets& web, const std::string& name, const std::filesystem::path& dir) {
    const WebAsset* found = web.find(name);
    if (!found) {
        throw std::runtime_error("the web GUI is not built (" + (dir / (name.empty() ? "index.html" : name)).string() +
                                 " missing" + (web.empty() ? ": " + web.missing_reason() : "") +
                                 "): the viewer page needs it");
    }
    return *found->body;
}

}  // namespace

void write_viewer_page(const std::filesystem::path& output, const std::filesystem::path& web_dir,
                       const ViewerScene& scene, const std::string& dataset_name, std::size_t count,
                       const std::function<nlohmann::json(std::size_t)>& candidate) {
    const WebAssets web = WebAssets::load(web_dir);
    const std::string& html = asset(web, "", web_dir);
    const std::string style = "<link rel=\"stylesheet\" href=\"app.css\">";
    const std::string script = "<script type=\"module\" src=\"app.js\"></script>";
    const auto style_at = html.find(style);
    const auto script_at = html.find(script);
    if (style_at == std::string::npos || script_at == std::string::npos || script_at < style_at) {
        throw std::runtime_error((web_dir / "index.html").string() + " lacks the GUI's style and script: rebuild it");
    }
    // The scene GET /scene answers, its model embedded rather than fetched.
    const ViewerEndpoints endpoints(scene);
    nlohmann::json embedded{{"scene", endpoints.answer("GET", "/scene", {})->body}};
    if (!scene.object_model.empty()) {
        embedded["scene"]["object_model"]["url"] = "embedded:object_model";
        const auto model = endpoints.answer("GET", "/scene/object_model", {});
        if (model->status != 200) throw std::runtime_error(model->body.value("error", "the object's model"));
        embedded["object_model_base64"] = base64(*model->raw_body);
    }
    std::string data = embedded.dump();
    data.pop_back();  // the closing brace: the dataset follows
    data += ",\"datasets\":{" + nlohmann::json(dataset_name).dump() + ":[";

    std::string page;
    page.reserve(html.size() + data.size() + 400 * count + 4096);
    page.append(html, 0, style_at);
    page += "<style>" + asset(web, "app.css", web_dir) + "</style>";
    page.append(html, style_at + style.size(), script_at - style_at - style.size());
    page += "<script type=\"application/json\" id=\"grasp-embedded\">";
    append_inside_script(page, data);
    for (std::size_t i = 0; i < count; ++i) {
        if (i > 0) page += ',';
        append_inside_script(page, candidate(i).dump());
    }
    page += "]}}</script>\n  <script type=\"module\">";
    append_inside_script(page, asset(web, "app.js", web_dir));
    page += "</script>";
    page.append(html, script_at + script.size());
    write_file_atomically(output, page);
}

}  // namespace grasp::web
