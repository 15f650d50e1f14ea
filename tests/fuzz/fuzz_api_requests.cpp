// graspd's request bodies (docs/api.md): the first byte picks POST /select or POST /datasets, the rest is the
// body, parsed as graspd parses it (nesting bounded). A body is JSON or refused; a JSON body decodes or is refused
// with an InputError naming its field.
#include <grasp/daemon/request_codec.hpp>

#include <grasp/util/diagnostic.hpp>
#include <grasp/util/json_text.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) return 0;
    const std::optional<nlohmann::json> parsed =
        grasp::parse_json(std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1));
    if (!parsed) return 0;  // the API answers 400 before decoding
    const nlohmann::json& body = *parsed;
    try {
        if (data[0] % 2 == 0) {
            const grasp::daemon::SelectRequest request = grasp::daemon::decode_select_request(body, {"default", "b"});
            const auto& pose = request.request.object_in_world;
            if (!pose.position.allFinite() || std::abs(pose.orientation.norm() - 1.0) > 1e-9) std::abort();
        } else {
            const grasp::daemon::DatasetRequest request = grasp::daemon::decode_dataset_request(body);
            if (request.name.empty() || request.file.empty()) std::abort();
        }
    } catch (const grasp::InputError& e) {
        if (e.diagnostics().empty()) std::abort();  // every refusal names what is wrong
    }
    return 0;
}
