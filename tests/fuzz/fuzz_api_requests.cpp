// graspd's request bodies (docs/api.md): the first byte picks POST /select, /datasets, /tool/test, /tool/configure
// or /grasps/manual, the rest is the body, parsed as graspd parses it (nesting bounded). A body is JSON or refused; a
// JSON body decodes or is refused with an InputError naming its field.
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
        const auto require_pose = [](const grasp::geometry::Pose& pose) {
            if (!pose.position.allFinite() || std::abs(pose.orientation.norm() - 1.0) > 1e-9) std::abort();
        };
        // Grown from 2 to 5 as decoders came, so that the corpus' first bytes keep their decoder.
        switch (data[0] % 5) {
        case 0:
            require_pose(grasp::daemon::decode_select_request(body, {"default", "b"}).request.object_in_world);
            break;
        case 1: {
            const grasp::daemon::DatasetRequest request = grasp::daemon::decode_dataset_request(body);
            if (request.name.empty() || request.file.empty()) std::abort();
            break;
        }
        case 2: {
            const grasp::daemon::ToolTestRequest request = grasp::daemon::decode_tool_test_request(body);
            if (request.led > 7 || request.relays > 3) std::abort();
            break;
        }
        case 3: {
            const handler_protocol::Configuration timings = grasp::daemon::decode_tool_configuration(body);
            for (const handler_protocol::ConfigurationField& f : handler_protocol::configuration_fields) {
                const unsigned value = timings.*(f.field);
                if (value != 0 && (value < f.min_ms || value > f.max_ms)) std::abort();
            }
            break;
        }
        default: {
            const grasp::daemon::ManualGraspRequest request = grasp::daemon::decode_manual_grasp_request(body);
            require_pose(request.pose);
            if (!(request.pose.position.norm() <= grasp::daemon::max_manual_reach_m)) std::abort();
            for (const double dof : request.dofs.value_or(std::vector<double>{}))
                if (!std::isfinite(dof)) std::abort();
            break;
        }
        }
    } catch (const grasp::InputError& e) {
        if (e.diagnostics().empty()) std::abort();  // every refusal names what is wrong
    }
    return 0;
}
