// The C++ SDK's boundary: descriptors built from metadata, configs parsed and refused, exceptions turned into
// statuses, messages truncated safely. Uses the SDK's Library directly, without loading a file.
#include <grasp/sdk/plugin.hpp>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include <array>
#include <stdexcept>

namespace {

class Thrower final : public grasp::sdk::PostprocessingPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.example.test.thrower")
            .name("THROWER")
            .vendor("tests")
            .version("1.2.3")
            .description("throws what it is told")
            .license("MIT")
            .config_schema(
                R"schema({"type": "object", "properties": {"throw": {"type": "string", "default": "none"}}})schema");

    // The schema's default is the one the plugin reads: written once.
    Thrower(const grasp::sdk::Host&, const nlohmann::json& json) :
        what_(grasp::sdk::Config(json).require<std::string>("throw")) {
        if (what_ == "in-constructor") throw std::runtime_error("constructor failed");
    }

    void process(const grasp_dataset_view&, const grasp::sdk::CandidateSink&) override {
        if (what_ == "std") throw std::logic_error("logic");
        if (what_ == "sdk") throw grasp::sdk::Error(GRASP_ERROR_NOT_READY, "not yet");
        if (what_ == "int") throw 42;
    }

private:
    std::string what_;
};

class Scorer final : public grasp::sdk::ScoringPlugin {
public:
    static constexpr auto metadata = grasp::sdk::Metadata()
                                         .id("org.example.test.scorer")
                                         .name("scorer")
                                         .vendor("tests")
                                         .version("0.1.0")
                                         .description("scores one")
                                         .license("MIT")
                                         .flags(GRASP_FLAG_THREAD_SAFE)
                                         .config_schema(R"schema({"type": "object"})schema");
    Scorer(const grasp::sdk::Host&, const nlohmann::json&) {}
    void score(const grasp_scoring_context&, const grasp::sdk::Candidates& candidates,
               grasp_scoring_output& output) override {
        for (std::size_t i = 0; i < candidates.size(); ++i) output.costs[i] = candidates[i].pose.position[0];
    }
};

using Library = grasp::sdk::Library<Thrower, Scorer>;

grasp_host silent_host() {
    grasp_host host{};
    host.struct_size = sizeof(grasp_host);
    host.log = [](const grasp_host*, int32_t, const char*) {};
    host.report_progress = [](const grasp_host*, double, const char*) {};
    host.is_cancelled = [](const grasp_host*) -> int32_t { return 0; };
    return host;
}

struct Created {
    grasp_status status;
    grasp_plugin* plugin;
    std::string message;
};

Created create(const char* id, const char* config) {
    const grasp_plugin_entry_t* entry = Library::entry();
    const auto* factory = static_cast<const grasp_plugin_factory*>(entry->get_factory(GRASP_PLUGIN_FACTORY_ID));
    static const grasp_host host = silent_host();
    std::array<char, 256> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    grasp_plugin* plugin = nullptr;
    const grasp_status status = factory->create(factory, id, &host, config, &plugin, &message);
    return {status, plugin, text.data()};
}

grasp_status run_thrower(const char* what, std::string& message_out) {
    const std::string config = std::string(R"({"throw": ")") + what + "\"}";
    Created created = create("org.example.test.thrower", config.c_str());
    EXPECT_EQ(created.status, GRASP_OK) << created.message;
    const auto* interface = static_cast<const grasp_postprocessing_interface*>(
        created.plugin->get_interface(created.plugin, GRASP_POSTPROCESSING_INTERFACE_ID));
    grasp_dataset_view input{sizeof(grasp_dataset_view), 0, nullptr, {nullptr, 0, sizeof(grasp_candidate)}};
    grasp_candidate_sink sink{
        nullptr, [](void*, const grasp_candidate*, int64_t, const char*) -> grasp_status { return GRASP_OK; }};
    std::array<char, 256> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_status status = interface->process(created.plugin, &input, &sink, &message);
    message_out = text.data();
    created.plugin->destroy(created.plugin);
    return status;
}

TEST(Sdk, EntryCarriesTheAbiVersionFirst) {
    const grasp_plugin_entry_t* entry = Library::entry();
    const auto* version = reinterpret_cast<const uint32_t*>(entry);
    EXPECT_EQ(version[0], GRASP_ABI_VERSION_MAJOR);
    EXPECT_EQ(version[1], GRASP_ABI_VERSION_MINOR);
    EXPECT_EQ(entry->struct_size, sizeof(grasp_plugin_entry_t));
    EXPECT_NE(entry->init(), 0);
    entry->deinit();
}

TEST(Sdk, DescriptorsComeFromMetadataWithTheKindOfTheBaseClass) {
    const auto* factory =
        static_cast<const grasp_plugin_factory*>(Library::entry()->get_factory(GRASP_PLUGIN_FACTORY_ID));
    ASSERT_EQ(factory->plugin_count(factory), 2u);
    const grasp_plugin_descriptor* thrower = factory->get_descriptor(factory, 0);
    const grasp_plugin_descriptor* scorer = factory->get_descriptor(factory, 1);
    EXPECT_STREQ(thrower->id, "org.example.test.thrower");
    EXPECT_EQ(thrower->kind, static_cast<uint32_t>(GRASP_KIND_POSTPROCESSING));
    EXPECT_EQ(scorer->kind, static_cast<uint32_t>(GRASP_KIND_SCORING));
    EXPECT_EQ(scorer->flags, GRASP_FLAG_THREAD_SAFE);
    EXPECT_STREQ(scorer->version, "0.1.0");
    EXPECT_EQ(factory->get_descriptor(factory, 2), nullptr);
    EXPECT_EQ(Library::entry()->get_factory("grasp.plugin-factory/2"), nullptr);
}

TEST(Sdk, MetadataFieldsAreNamedInAnyOrderAndTheOmittedOnesAreEmpty) {
    constexpr auto metadata = grasp::sdk::Metadata().version("2.0.1").name("late").id("org.example.test.late");
    static_assert(metadata.fields().flags == 0);
    EXPECT_STREQ(metadata.fields().id, "org.example.test.late");
    EXPECT_STREQ(metadata.fields().name, "late");
    EXPECT_STREQ(metadata.fields().version, "2.0.1");
    EXPECT_STREQ(metadata.fields().vendor, "");
    EXPECT_STREQ(metadata.fields().url, "");
    EXPECT_EQ(nlohmann::json::parse(metadata.fields().config_schema)["additionalProperties"], false)
        << "the default schema takes only an empty configuration";
    const auto later = metadata.vendor("Example").flags(GRASP_FLAG_DETERMINISTIC);
    EXPECT_STREQ(later.fields().vendor, "Example");
    EXPECT_STREQ(metadata.fields().vendor, "") << "a setter returns a copy";
}

TEST(Sdk, UnknownIdsAndBadConfigsAreRefusedWithAMessage) {
    Created unknown = create("org.example.test.nobody", "{}");
    EXPECT_EQ(unknown.status, GRASP_ERROR_INVALID_ARGUMENT);
    EXPECT_EQ(unknown.plugin, nullptr);
    EXPECT_NE(unknown.message.find("org.example.test.nobody"), std::string::npos);

    Created malformed = create("org.example.test.thrower", "{oops");
    EXPECT_EQ(malformed.status, GRASP_ERROR_INVALID_CONFIG);
    EXPECT_NE(malformed.message.find("not valid JSON"), std::string::npos);

    Created wrong_type = create("org.example.test.thrower", R"({"throw": 3})");
    EXPECT_EQ(wrong_type.status, GRASP_ERROR_INVALID_CONFIG);
    EXPECT_NE(wrong_type.message.find("throw: has the wrong type"), std::string::npos);

    Created not_object = create("org.example.test.thrower", "[]");
    EXPECT_EQ(not_object.status, GRASP_ERROR_INVALID_CONFIG);
}

TEST(Sdk, TheSchemasDefaultsFillInTheKeysAConfigurationLeavesOut) {
    Created defaulted = create("org.example.test.thrower", "{}");
    ASSERT_EQ(defaulted.status, GRASP_OK) << defaulted.message;
    defaulted.plugin->destroy(defaulted.plugin);
    Created null_config = create("org.example.test.thrower", nullptr);
    ASSERT_EQ(null_config.status, GRASP_OK) << null_config.message;
    null_config.plugin->destroy(null_config.plugin);
}

TEST(Sdk, ExceptionsBecomeStatusesAtTheBoundary) {
    std::string message;
    EXPECT_EQ(run_thrower("none", message), GRASP_OK);
    EXPECT_EQ(run_thrower("sdk", message), GRASP_ERROR_NOT_READY);
    EXPECT_EQ(message, "not yet");
    EXPECT_EQ(run_thrower("std", message), GRASP_ERROR_INTERNAL);
    EXPECT_EQ(message, "unexpected exception: logic");
    EXPECT_EQ(run_thrower("int", message), GRASP_ERROR_INTERNAL);
    EXPECT_EQ(message, "unexpected exception of unknown type");

    Created failing = create("org.example.test.thrower", R"({"throw": "in-constructor"})");
    EXPECT_EQ(failing.status, GRASP_ERROR_INTERNAL);
    EXPECT_EQ(failing.plugin, nullptr);
    EXPECT_NE(failing.message.find("constructor failed"), std::string::npos);
}

TEST(Sdk, OnlyTheKindsOwnInterfaceIsOffered) {
    Created scorer = create("org.example.test.scorer", "{}");
    ASSERT_EQ(scorer.status, GRASP_OK);
    EXPECT_NE(scorer.plugin->get_interface(scorer.plugin, GRASP_SCORING_INTERFACE_ID), nullptr);
    EXPECT_EQ(scorer.plugin->get_interface(scorer.plugin, GRASP_SYNTHESIS_INTERFACE_ID), nullptr);
    EXPECT_EQ(scorer.plugin->get_interface(scorer.plugin, "grasp.scoring/1x"), nullptr);
    EXPECT_EQ(scorer.plugin->get_interface(scorer.plugin, nullptr), nullptr);
    scorer.plugin->destroy(scorer.plugin);
}

TEST(Sdk, StridedCandidatesAreReadAtTheirStride) {
    struct Padded {
        grasp_candidate candidate;
        double appended_by_a_newer_producer;
    };
    std::array<Padded, 3> items{};
    for (std::size_t i = 0; i < items.size(); ++i) items[i].candidate.pose.position[0] = 10.0 * static_cast<double>(i);
    const grasp::sdk::Candidates candidates({&items[0].candidate, items.size(), sizeof(Padded)});
    EXPECT_EQ(candidates[2].pose.position[0], 20.0);
}

TEST(Sdk, MessagesAreTruncatedWithoutSplittingUtf8) {
    std::array<char, 6> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    grasp::sdk::write_message(&message, "abcd\xC3\xA9xyz");  // "abcdé..." with é at bytes 4-5
    EXPECT_STREQ(text.data(), "abcd");
    grasp::sdk::write_message(&message, "ok");
    EXPECT_STREQ(text.data(), "ok");
    grasp::sdk::write_message(nullptr, "ignored");
    grasp_message empty{nullptr, 0, 0};
    grasp::sdk::write_message(&empty, "ignored");
}

// Every function of the C ABI, a struct's function pointer or an exported function, opens its comment with the tag of
// the threads that may call it (plugin.h lists them): a plugin author greps for them as for CLAP's [thread-safe].
TEST(Abi, EveryFunctionSaysWhichThreadsMayCallIt) {
    const std::regex function(R"(\(\*\w+\)\(|^GRASP_PLUGIN_EXPORT )");
    const std::regex tag(R"(/\* \[(thread-safe|instance-thread|caller-thread|creating-thread)\])");
    std::size_t functions = 0;
    for (const auto& entry : std::filesystem::directory_iterator(GRASP_ABI_HEADERS)) {
        std::ifstream in(entry.path());
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            if (!std::regex_search(lines[i], function) || lines[i].rfind("typedef", 0) == 0) continue;
            ++functions;
            std::size_t start = i;  // the first line of the comment above, past the declaration's own lines
            while (start > 0 && lines[start - 1].find("*/") == std::string::npos) --start;
            while (start > 0 && lines[start - 1].find("/*") == std::string::npos) --start;
            const bool tagged = start > 0 && std::regex_search(lines[start - 1], tag);
            EXPECT_TRUE(tagged) << entry.path().filename().string() << ":" << i + 1 << ": " << lines[i];
        }
    }
    EXPECT_GE(functions, 22u) << "the ABI's functions were found";
}

}  // namespace
