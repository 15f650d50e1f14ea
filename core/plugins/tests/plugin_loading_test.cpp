#include <grasp/plugins/catalog.hpp>
#include <grasp/plugins/instance.hpp>

#include "plugin_harness.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <fstream>

using namespace grasp;
using namespace grasp::plugins;
namespace fs = std::filesystem;

namespace {

std::string open_error(const fs::path& file) {
    try {
        PluginLibrary::open(file);
    } catch (const PluginError& e) {
        return e.what();
    }
    return "";
}

TEST(PluginLibrary, OpensABuiltinAndCreatesAnInstance) {
    const auto file = harness::builtin_plugin("grasp_scoring_euclidean");
    auto library = PluginLibrary::open(file);
    EXPECT_EQ(library->abi_version().major, GRASP_ABI_VERSION_MAJOR);
    ASSERT_EQ(library->descriptors().size(), 1u);
    EXPECT_NE(library->find("org.adaptive-grasp.scoring.euclidean"), nullptr);
    EXPECT_EQ(library->find("org.adaptive-grasp.scoring.euclidean-x"), nullptr);
    PluginInstance instance(library, "org.adaptive-grasp.scoring.euclidean", {{"weight", 2}});
    EXPECT_STREQ(instance.descriptor().name, "euclidean");
    EXPECT_THROW(instance.interface<grasp_synthesis_interface>(GRASP_SYNTHESIS_INTERFACE_ID), PluginError);
}

// dlopen searches the system's library path for a name without a slash: `grasp conformance libm.so.6` would test
// the system's libm, and a plugin named by its bare file name in the current folder would not load.
TEST(PluginLibrary, ABareFileNameIsTheFileInTheCurrentFolderNotASystemLibrary) {
    const fs::path before = fs::current_path();
    fs::current_path(harness::builtin_plugin("grasp_scoring_euclidean").parent_path());
    std::shared_ptr<PluginLibrary> local;
    EXPECT_NO_THROW(local = PluginLibrary::open("grasp_scoring_euclidean.so"));
    const std::string system = open_error("libm.so.6");
    fs::current_path(before);
    ASSERT_TRUE(local);
    EXPECT_EQ(local->descriptors().size(), 1u);
    EXPECT_NE(system.find("cannot load"), std::string::npos) << "libm.so.6 is not in the plugin folder: " << system;
}

TEST(PluginLibrary, AnInstanceKeepsItsLibraryLoaded) {
    auto instance = harness::make_instance(harness::builtin_plugin("grasp_scoring_euclidean"));
    // No other reference to the library is left: calling into it must still work.
    const auto result =
        harness::score(*instance, harness::make_context({}, {{0, 0, 1}, Eigen::Quaterniond::Identity()}),
                       {harness::make_candidate({0, 0, 0})});
    EXPECT_EQ(result.status, GRASP_OK);
    EXPECT_DOUBLE_EQ(result.costs[0], 1.0);
}

TEST(PluginLibrary, RefusedConfigsCarryThePluginsMessage) {
    auto library = PluginLibrary::open(harness::builtin_plugin("grasp_scoring_euclidean"));
    try {
        PluginInstance(library, "org.adaptive-grasp.scoring.euclidean", {{"weight", 0.5}});
        FAIL() << "expected a PluginError";
    } catch (const PluginError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("grasp_scoring_euclidean.so"), std::string::npos) << message;
        EXPECT_NE(message.find("invalid config"), std::string::npos) << message;
        EXPECT_NE(message.find("weight: must be at least 1"), std::string::npos) << message;
    }
    EXPECT_THROW(PluginInstance(library, "org.example.missing", {}), PluginError);
}

TEST(PluginLibrary, AFutureAbiIsRefusedNamingTheFileAndBothVersions) {
    const std::string message = open_error(harness::broken_plugin("future_abi"));
    EXPECT_NE(message.find("broken_future_abi.so"), std::string::npos) << message;
    EXPECT_NE(message.find("ABI 1.99.0"), std::string::npos) << message;
    EXPECT_NE(message.find("speaks ABI 1.0.0"), std::string::npos) << message;
}

TEST(PluginLibrary, LoadFailuresSayWhy) {
    EXPECT_NE(open_error(harness::broken_plugin("missing_symbol")).find("undefined symbol"), std::string::npos);
    EXPECT_NE(open_error(harness::broken_plugin("null_entry")).find("returned NULL"), std::string::npos);
    EXPECT_NE(open_error(harness::broken_plugin("no_entry")).find("does not export grasp_plugin_entry"),
              std::string::npos);
    harness::TemporaryFolder folder;
    std::ofstream(folder.path() / "garbage.so") << "not an ELF file";
    EXPECT_NE(open_error(folder.path() / "garbage.so").find("cannot load"), std::string::npos);
}

TEST(HostServices, ResolvedPathsAreAbsoluteSoTheyAreNotResolvedTwice) {
    plugins::HostOptions options;
    options.config_dir = "examples/postprocess";
    plugins::HostServices services("test", options);
    std::array<char, 4096> out{};
    ASSERT_EQ(services.raw()->resolve_path(services.raw(), "support_bracket", out.data(), out.size(), nullptr),
              GRASP_OK);
    const fs::path once(out.data());
    EXPECT_TRUE(once.is_absolute()) << once;
    EXPECT_EQ(once, fs::absolute("examples/postprocess/support_bracket").lexically_normal());
    ASSERT_EQ(services.raw()->resolve_path(services.raw(), out.data(), out.data(), out.size(), nullptr), GRASP_OK);
    EXPECT_EQ(fs::path(out.data()), once);
}

TEST(Discovery, SearchesBuiltinThenConfigThenTheEnvironment) {
    ::setenv("GRASP_PLUGIN_PATH", "/opt/a::/opt/b:rel", 1);
    const auto dirs = plugin_search_dirs({"/etc/grasp/plugins", "mine"});
    ::unsetenv("GRASP_PLUGIN_PATH");
    ASSERT_EQ(dirs.size(), 6u);
    EXPECT_EQ(dirs[0].filename(), "plugins");
    EXPECT_EQ(dirs[1], "/etc/grasp/plugins");
    EXPECT_EQ(dirs[2], fs::current_path() / "mine") << "a folder given on the command line is the user's own";
    EXPECT_EQ(dirs[3], "/opt/a");
    EXPECT_EQ(dirs[4], "/opt/b");
    EXPECT_EQ(dirs[5], "rel") << "kept as written, so that the search can refuse it";
}

TEST(Discovery, FindsSharedObjectsOnceInNameOrder) {
    harness::TemporaryFolder folder;
    for (const char* name : {"b.so", "a.so", "notes.txt", "c.so.1"}) std::ofstream(folder.path() / name) << "x";
    const auto found = find_plugin_files({folder.path(), folder.path() / "a.so", folder.path() / "missing"});
    ASSERT_EQ(found.files.size(), 2u);
    EXPECT_EQ(found.files[0].filename(), "a.so");
    EXPECT_EQ(found.files[1].filename(), "b.so");
    ASSERT_EQ(found.skipped.size(), 1u) << "a missing location is said, not skipped silently";
    EXPECT_NE(found.skipped[0].error.find("missing: not searched for plugins: no such file or folder"),
              std::string::npos)
        << found.skipped[0].error;
}

// A plugin runs as the host's user: a location anyone could have put it in is skipped, and says why.
TEST(Discovery, RelativeAndWorldWritableLocationsAreSkippedAndLinksAreNamed) {
    harness::TemporaryFolder folder;
    const fs::path open_dir = folder.path() / "open", safe = folder.path() / "safe";
    fs::create_directories(open_dir);
    fs::create_directories(safe);
    std::ofstream(open_dir / "planted.so") << "x";
    std::ofstream(safe / "good.so") << "x";
    std::ofstream(safe / "loose.so") << "x";
    fs::permissions(open_dir, fs::perms::others_write, fs::perm_options::add);
    fs::permissions(safe / "loose.so", fs::perms::others_write, fs::perm_options::add);
    fs::create_directory_symlink(safe, folder.path() / "link");

    const auto found = find_plugin_files({"plugins", open_dir, folder.path() / "link"});
    ASSERT_EQ(found.files.size(), 1u);
    EXPECT_EQ(found.files[0].filename(), "good.so");
    ASSERT_EQ(found.skipped.size(), 3u);
    EXPECT_NE(found.skipped[0].error.find("a relative location would load code from wherever the command runs"),
              std::string::npos)
        << found.skipped[0].error;
    EXPECT_NE(found.skipped[1].error.find("the folder is world-writable"), std::string::npos) << found.skipped[1].error;
    EXPECT_NE(found.skipped[2].error.find("loose.so: not searched for plugins: the file is world-writable"),
              std::string::npos)
        << found.skipped[2].error;
    ASSERT_EQ(found.notes.size(), 1u);
    EXPECT_NE(found.notes[0].find("link is a link to " + fs::canonical(safe).string()), std::string::npos)
        << found.notes[0];

    const auto catalog = Catalog::scan(found, std::chrono::seconds(5), harness::probe_helper());
    ASSERT_GE(catalog.errors().size(), 3u) << "what the search skipped is in the catalog's errors";
    EXPECT_EQ(catalog.errors()[0].error, found.skipped[0].error);
    EXPECT_EQ(catalog.notes(), found.notes);
}

TEST(Catalog, BrokenLibrariesBecomeErrorsAndTheRestIsListed) {
    const std::vector<fs::path> files{harness::builtin_plugin("grasp_scoring_euclidean"),
                                      harness::broken_plugin("crash_in_entry"),
                                      harness::broken_plugin("hang_in_create"), harness::broken_plugin("future_abi"),
                                      harness::broken_plugin("missing_symbol")};
    const Catalog catalog = Catalog::scan(files, std::chrono::seconds(5), harness::probe_helper());
    ASSERT_EQ(catalog.plugins().size(), 2u) << "euclidean, and the hanging plugin, whose probe does not create it";
    EXPECT_NE(catalog.find("euclidean", "scoring"), nullptr);
    EXPECT_NE(catalog.find("org.adaptive-grasp.scoring.euclidean"), nullptr);
    EXPECT_EQ(catalog.find("euclidean", "synthesis"), nullptr);
    ASSERT_EQ(catalog.errors().size(), 3u);
#if defined(__SANITIZE_ADDRESS__)
    const char* crash = "store to null pointer";  // UBSan stops it before the SEGV
#else
    const char* crash = "signal 11";
#endif
    EXPECT_NE(catalog.errors()[0].error.find(crash), std::string::npos) << catalog.errors()[0].error;
    EXPECT_NE(catalog.errors()[1].error.find("ABI 1.99.0"), std::string::npos) << catalog.errors()[1].error;
    EXPECT_NE(catalog.errors()[2].error.find("undefined symbol"), std::string::npos) << catalog.errors()[2].error;
}

TEST(Catalog, DuplicateIdsKeepTheFirstLibrary) {
    const auto file = harness::builtin_plugin("grasp_scoring_euclidean");
    harness::TemporaryFolder folder;
    fs::copy_file(file, folder.path() / "copy.so");
    const Catalog catalog =
        Catalog::scan({file, folder.path() / "copy.so"}, std::chrono::seconds(5), harness::probe_helper());
    ASSERT_EQ(catalog.plugins().size(), 1u);
    EXPECT_EQ(catalog.plugins()[0].path, file);
    ASSERT_EQ(catalog.errors().size(), 1u);
    EXPECT_NE(catalog.errors()[0].error.find("already provided"), std::string::npos);
}

}  // namespace
