#include <grasp/daemon/request_codec.hpp>

#include <grasp/util/diagnostic.hpp>

#include <gtest/gtest.h>

namespace {

using grasp::InputError;
using grasp::daemon::decode_select_request;
using nlohmann::json;

json valid_body() {
    return json::parse(R"({
        "cascade": "default", "dataset": "bracket",
        "object_pose": [0.5, 0, 0.02, 0, 0, 0, 1],
        "tcp_pose": {"position": [0.4, 0.1, 0.4], "orientation": [1, 0, 0, 0]},
        "frames": [{"name": "picking_box_center", "parent": "", "pose": [0.5, 0, 0, 0, 0, 0, 1]},
                   {"name": "camera", "pose": {"position": {"x": 1, "y": 0, "z": 2}}}],
        "top_k": 3, "all": true})");
}

// The field the refusal names and its message, or "accepted".
std::pair<std::string, std::string> refusal(const json& body) {
    try {
        decode_select_request(body, {"default", "bin_picking"});
    } catch (const InputError& e) {
        if (e.diagnostics().empty()) return {"", e.what()};
        return {e.diagnostics().front().key, e.diagnostics().front().message};
    }
    return {"accepted", ""};
}

TEST(SelectRequest, DecodesEveryFieldOfTheApiReferencesExample) {
    const auto decoded = decode_select_request(valid_body(), {"default", "bin_picking"});
    EXPECT_EQ(decoded.cascade, "default");
    EXPECT_EQ(decoded.dataset, "bracket");
    EXPECT_TRUE(decoded.dataset_file.empty());
    const auto& request = decoded.request;
    EXPECT_TRUE(request.object_in_world.position.isApprox(Eigen::Vector3d(0.5, 0, 0.02)));
    EXPECT_EQ(request.tcp_in_world.orientation.x(), 1.0);
    ASSERT_EQ(request.frames.size(), 2U);
    EXPECT_EQ(request.frames[0].name, "picking_box_center");
    EXPECT_EQ(request.frames[1].parent, "") << "no parent is the world";
    EXPECT_TRUE(request.frames[1].pose.position.isApprox(Eigen::Vector3d(1, 0, 2)));
    EXPECT_EQ(request.top_k, 3U);
    EXPECT_TRUE(request.evaluate_all);
    EXPECT_EQ(request.dataset, nullptr) << "the daemon resolves the dataset";
}

TEST(SelectRequest, DefaultsAreTheEnginesAndAFileCanStandForTheDataset) {
    const auto decoded =
        decode_select_request({{"dataset_file", "/data/b.yaml"}, {"object_pose", {0, 0, 0, 0, 0, 0, 1}}}, {"only"});
    EXPECT_EQ(decoded.cascade, "only") << "the daemon's only cascade when the request names none";
    EXPECT_EQ(decoded.dataset_file, "/data/b.yaml");
    EXPECT_EQ(decoded.request.top_k, grasp::selection::Request{}.top_k);
    EXPECT_FALSE(decoded.request.evaluate_all);
    EXPECT_TRUE(decoded.request.tcp_in_world.position.isZero());
}

TEST(SelectRequest, EveryRefusalNamesTheFieldItIsAbout) {
    const auto without = [](const char* field) {
        json body = valid_body();
        body.erase(field);
        return body;
    };
    const auto with = [](const std::string& pointer, json value) {
        json body = valid_body();
        body[json::json_pointer(pointer)] = std::move(value);
        return body;
    };
    EXPECT_EQ(refusal(json::array()).first, "");
    EXPECT_EQ(refusal(with("/dataset", "")),
              std::make_pair(std::string("dataset"), std::string("a non-empty string is required")));
    auto no_dataset = without("dataset");
    EXPECT_EQ(refusal(no_dataset).first, "dataset");
    EXPECT_EQ(refusal(without("object_pose")), std::make_pair(std::string("object_pose"), std::string("required")));
    EXPECT_EQ(refusal(with("/object_pose", json::array({1, 2, 3}))).first, "object_pose");
    EXPECT_EQ(refusal(with("/tcp_pose/orientation", json::array({0, 0, 0, 0}))).first, "tcp_pose.orientation");
    EXPECT_EQ(refusal(with("/frames", "camera")).first, "frames");
    EXPECT_EQ(refusal(with("/frames/1", 3)).first, "frames/1");
    EXPECT_EQ(refusal(with("/frames/1/name", 7)).first, "frames/1/name");
    EXPECT_EQ(refusal(with("/frames/0/parent", 7)).first, "frames/0/parent");
    EXPECT_EQ(refusal(with("/frames/1/pose/orientaton", json::array({0, 0, 0, 1}))).first, "frames/1/pose.orientaton");
    json twice = valid_body();
    twice["frames"].push_back(twice["frames"][0]);
    EXPECT_EQ(refusal(twice).first, "frames/" + std::to_string(twice["frames"].size() - 1) + "/name");
    EXPECT_NE(refusal(twice).second.find("a second frame named"), std::string::npos);
    EXPECT_EQ(refusal(with("/top_k", 0)).first, "top_k");
    EXPECT_EQ(refusal(with("/top_k", -2)).first, "top_k");
    EXPECT_EQ(refusal(with("/top_k", 1.5)).first, "top_k");
    EXPECT_EQ(refusal(with("/all", "yes")).first, "all");
    EXPECT_EQ(refusal(with("/cascade", 4)).first, "cascade");
    EXPECT_EQ(refusal(without("cascade")).first, "cascade") << "two cascades: the request must name one";
    json unknown = valid_body();
    unknown["cascade"] = "nope";
    unknown.erase("object_pose");
    EXPECT_EQ(refusal(unknown),
              std::make_pair(std::string("cascade"), std::string("no cascade named 'nope' (selection/cascades)")))
        << "the cascade is checked before the rest";
}

TEST(DatasetRequest, NeedsANameAndAFile) {
    const auto decoded = grasp::daemon::decode_dataset_request(json{{"name", "bracket"}, {"file", "/data/b.yaml"}});
    EXPECT_EQ(decoded.name, "bracket");
    EXPECT_EQ(decoded.file, "/data/b.yaml");
    auto field_refused = [](const json& body) {
        try {
            grasp::daemon::decode_dataset_request(body);
        } catch (const InputError& e) {
            return e.diagnostics().front().key + ": " + e.diagnostics().front().message;
        }
        return std::string("accepted");
    };
    EXPECT_EQ(field_refused(json{{"file", "b.yaml"}}), "name: a non-empty string is required");
    EXPECT_EQ(field_refused(json{{"name", "b"}, {"file", ""}}), "file: a non-empty string is required");
    EXPECT_EQ(field_refused(json{{"name", 3}, {"file", "b.yaml"}}), "name: a non-empty string is required");
    EXPECT_EQ(field_refused(json::array()), ": the body must be a JSON object (docs/api.md)");
}

// The field a decoder refuses and its message, or "accepted".
template <class Decode>
std::string field_refused_by(Decode decode, const json& body) {
    try {
        decode(body);
    } catch (const InputError& e) {
        return e.diagnostics().front().key + ": " + e.diagnostics().front().message;
    }
    return "accepted";
}

TEST(ToolTestRequest, TakesTheLedAndRelayBitsInTheirRanges) {
    const auto decoded = grasp::daemon::decode_tool_test_request(json{{"led", 5}, {"relays", 2}});
    EXPECT_EQ(decoded.led, 5);
    EXPECT_EQ(decoded.relays, 2);
    const auto refused = [](const json& body) {
        return field_refused_by(grasp::daemon::decode_tool_test_request, body);
    };
    EXPECT_EQ(refused(json{{"led", 8}, {"relays", 0}}), "led: expected an integer in 0..7");
    EXPECT_EQ(refused(json{{"led", 1}}), "relays: expected an integer in 0..3");
    EXPECT_EQ(refused(json{{"led", 1.5}, {"relays", 0}}), "led: expected an integer in 0..7");
    EXPECT_EQ(refused(json{{"led", 1}, {"relays", 0}, {"buzzer", 1}}), "buzzer: unknown member (known: led, relays)");
}

TEST(ToolConfiguration, KeepsWhatIsLeftOutAndRefusesTimingsBelowTheirMinimum) {
    const auto& names = handler_protocol::configuration_field_names;
    const auto& fields = handler_protocol::configuration_fields;
    const handler_protocol::Configuration decoded =
        grasp::daemon::decode_tool_configuration(json{{names[0], fields[0].min_ms}});
    EXPECT_EQ(decoded.*(fields[0].field), fields[0].min_ms);
    for (std::size_t i = 1; i < std::size(names); ++i) EXPECT_EQ(decoded.*(fields[i].field), 0) << names[i];
    const auto refused = [](const json& body) {
        return field_refused_by(grasp::daemon::decode_tool_configuration, body);
    };
    if (fields[0].min_ms > 1) {
        EXPECT_EQ(refused(json{{names[0], 1}}).substr(0, std::string(names[0]).size() + 20),
                  std::string(names[0]) + ": expected 0 (keep) ");
    }
    EXPECT_EQ(refused(json{{names[0], fields[0].max_ms + 1}}),
              std::string(names[0]) + ": expected an integer in 0.." + std::to_string(fields[0].max_ms));
    EXPECT_EQ(refused(json{{"hold", 10}}).substr(0, 21), "hold: unknown member ");
}

TEST(ManualGraspRequest, NeedsAPoseWithinReachAndFiniteDofs) {
    const auto decoded = grasp::daemon::decode_manual_grasp_request(
        json{{"pose", json::array({0.1, 0, 0.2, 0, 0, 0, 1})}, {"dofs", json::array({0.4})}});
    EXPECT_DOUBLE_EQ(decoded.pose.position.z(), 0.2);
    ASSERT_TRUE(decoded.dofs);
    EXPECT_EQ(*decoded.dofs, std::vector<double>{0.4});
    EXPECT_FALSE(grasp::daemon::decode_manual_grasp_request(json{{"pose", json::array({0, 0, 0, 0, 0, 0, 1})}}).dofs)
        << "no dofs: the tool's";
    const auto refused = [](const json& body) {
        return field_refused_by(grasp::daemon::decode_manual_grasp_request, body);
    };
    EXPECT_EQ(refused(json::object()), "pose: missing: the candidate's pose in the object");
    EXPECT_EQ(refused(json{{"pose", json::array({11, 0, 0, 0, 0, 0, 1})}}),
              "pose/position: a grasp placed by hand lies within 10 m of the object's frame");
    EXPECT_EQ(refused(json{{"pose", json::array({0, 0, 0, 0, 0, 0, 1})}, {"dofs", 3}}),
              "dofs: expected a list of numbers");
    EXPECT_EQ(refused(json{{"pose", json::array({0, 0, 0, 0, 0, 0, 1})}, {"dofs", json::array({"a"})}}),
              "dofs: expected finite numbers");
    EXPECT_EQ(refused(json{{"pose", json::array({0, 0, 0, 0, 0, 1})}}).substr(0, 5), "pose:");
}

}  // namespace
