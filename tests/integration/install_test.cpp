// `cmake --install` gives a relocatable tree: grasp finds its plugins relative to itself, and a plugin built out of
// tree against the installed SDK is listed through GRASP_PLUGIN_PATH and passes conformance.
#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace grasp;
using nlohmann::json;

namespace {

// GRASP_CMAKE_COMMAND: the cmake that configured this build, wherever it is installed.
ProcessResult run(const std::vector<std::string>& argv, std::vector<std::pair<std::string, std::string>> env = {}) {
    return run_process(argv, {std::chrono::seconds(300), std::move(env)});
}

TEST(Install, APluginBuiltOutOfTreeAgainstTheInstalledSdkWorks) {
    harness::TemporaryFolder folder;
    const auto prefix = folder.path() / "prefix with space";
    const ProcessResult install =
        run({GRASP_CMAKE_COMMAND, "--install", harness::build_dir().string(), "--prefix", prefix.string()});
    ASSERT_TRUE(install.succeeded()) << install.standard_output << install.standard_error;
    const auto grasp = (prefix / "bin" / "grasp").string();
    for (const char* file : {"include/grasp/plugin_api.h", "include/grasp/sdk/plugin.hpp",
                             "lib/cmake/GraspPlanner/GraspPlannerConfig.cmake", "libexec/grasp/grasp-plugin-probe",
                             "share/grasp/configs/registry.yaml", "lib/grasp/plugins/grasp_scoring_euclidean.so"}) {
        EXPECT_TRUE(std::filesystem::exists(prefix / file)) << file;
    }

    const ProcessResult listed = run({grasp, "plugins", "list", "--json"});
    ASSERT_EQ(listed.exit_code, 0) << listed.standard_error;
    const json builtin = json::parse(listed.standard_output);
    std::size_t built = 0;
    for (const auto& entry : std::filesystem::directory_iterator(harness::build_dir() / "lib" / "grasp" / "plugins")) {
        built += entry.path().extension() == ".so";
    }
    std::set<std::string> libraries;  // a library may hold several plugins
    for (const json& plugin : builtin.at("plugins")) {
        EXPECT_EQ(plugin.at("path").get<std::string>().rfind(prefix.string(), 0), 0u)
            << "found beside the installed grasp";
        libraries.insert(plugin.at("path").get<std::string>());
    }
    ASSERT_EQ(libraries.size(), built) << "every built-in plugin library is installed and found";

    const auto example_build = folder.path() / "example-build";
    const ProcessResult configure =
        run({GRASP_CMAKE_COMMAND, "-S", (harness::source_dir() / "examples" / "third_party_scorer").string(), "-B",
             example_build.string(), "-DCMAKE_PREFIX_PATH=" + prefix.string(),
             "-DCMAKE_CXX_FLAGS=-Wall -Wextra -Wpedantic -Werror"});
    ASSERT_TRUE(configure.succeeded()) << configure.standard_output << configure.standard_error;
    const ProcessResult build = run({GRASP_CMAKE_COMMAND, "--build", example_build.string()});
    ASSERT_TRUE(build.succeeded()) << build.standard_output << build.standard_error;

    const ProcessResult with_example =
        run({grasp, "plugins", "list", "--json"}, {{"GRASP_PLUGIN_PATH", example_build.string()}});
    const json all = json::parse(with_example.standard_output);
    bool found = false;
    for (const json& plugin : all.at("plugins")) found |= plugin.at("id") == "com.example.scoring.top-down";
    EXPECT_TRUE(found) << all.dump(2);
    const ProcessResult conformance = run({grasp, "conformance", (example_build / "top_down_scorer.so").string()});
    EXPECT_EQ(conformance.exit_code, 0) << conformance.standard_output << conformance.standard_error;
}

}  // namespace
