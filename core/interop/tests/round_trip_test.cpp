// Every format there and back: what a format holds comes back as it was, what it cannot hold is named in a warning.
#include "interop_fixture.hpp"

#include <fstream>

using namespace grasp;
using namespace grasp::interop;
using namespace grasp::interop::testing;

namespace {

struct RoundTrip {
    Format format;
    const char* file;
    bool keeps_dofs;
    bool keeps_quality;
    bool keeps_pre_grasp;
    bool keeps_parent_frame;
    const char* warning;  // part of what writing it must say it drops
};

class EveryFormat : public ::testing::TestWithParam<RoundTrip> {};

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) { return a.angularDistance(b); }

TEST_P(EveryFormat, KeepsWhatItHoldsAndNamesWhatItDrops) {
    const RoundTrip& trip = GetParam();
    const dataset::Registry registry = shipped_registry();
    harness::TemporaryFolder folder;
    dataset::Dataset written = known_grasps(25);
    written.candidates[3].parent_frame_id = "picking_box_center";
    const std::filesystem::path file = folder.path() / trip.file;
    Conversion out{
        registry, gripper_described_by(registry, gripper_file("robotiq_2f_85")), ObjectModel{"mug.obj", 0.5}, {}};
    write_grasps(file, trip.format, written, out);
    EXPECT_TRUE(has_warning(out.warnings, trip.warning)) << "nothing said of " << trip.warning;
    EXPECT_EQ(has_warning(out.warnings, "parent frames"), !trip.keeps_parent_frame);

    Conversion in{registry, gripper_described_by(registry, gripper_file("robotiq_2f_85")), std::nullopt, {}};
    const dataset::Dataset read = read_grasps(file, trip.format, in);
    ASSERT_EQ(read.candidates.size(), written.candidates.size());
    if (trip.format != Format::moveit_yaml && trip.format != Format::moveit_json && trip.format != Format::graspnet) {
        ASSERT_TRUE(in.object) << "the object's file came back";
        EXPECT_EQ(in.object->file, "mug.obj");
        if (trip.format != Format::graspit) {
            EXPECT_EQ(in.object->scale, 0.5);
        }
    }
    for (std::size_t i = 0; i < written.candidates.size(); ++i) {
        const dataset::Candidate& a = written.candidates[i];
        const dataset::Candidate& b = read.candidates[i];
        SCOPED_TRACE(a.id);
        EXPECT_LT((a.pose.position - b.pose.position).norm(), 1e-12);
        EXPECT_LT(angle_between(a.pose.orientation, b.pose.orientation), 1e-12);
        EXPECT_EQ(b.method_type, 7) << "imported";
        EXPECT_EQ(b.gripper_type, 1) << "the description's";
        ASSERT_EQ(b.gripper_parameters.size(), 6u) << "made from the 2F-85's description";
        EXPECT_EQ(b.gripper_parameters[0], 125.0);
        EXPECT_TRUE(dataset::validate_against_registry({{b}, {}}, registry).empty()) << "a dataset validate takes";
        if (trip.keeps_dofs) {
            ASSERT_EQ(b.dofs.size(), 1u);
            EXPECT_NEAR(b.dofs[0], a.dofs[0], 1e-12);
            EXPECT_NEAR(b.gripper_parameters[3], a.gripper_parameters[3], 1e-12) << "the width from the finger joint";
        }
        if (trip.keeps_pre_grasp) {
            EXPECT_NEAR(b.gripper_parameters[2], a.gripper_parameters[2], 1e-12);
        }
        if (trip.keeps_quality) {
            double quality = 0.0;
            ASSERT_TRUE(config::parse_double(a.extras[0].value, quality));
            ASSERT_FALSE(b.extras.empty());
            EXPECT_EQ(b.extras[0].key, "quality");
            double back = 0.0;
            ASSERT_TRUE(config::parse_double(b.extras[0].value, back));
            EXPECT_EQ(back, quality);
        }
        if (trip.keeps_parent_frame) {
            EXPECT_EQ(b.parent_frame_id, a.parent_frame_id);
        }
    }
}

INSTANTIATE_TEST_SUITE_P(
    Conversion, EveryFormat,
    ::testing::Values(RoundTrip{Format::moveit_yaml, "grasps.moveit.yaml", true, true, true, true, "method types"},
                      RoundTrip{Format::moveit_json, "grasps.json", true, true, true, true, "method types"},
                      RoundTrip{Format::graspit, "worlds", true, false, false, false, "qualities"},
                      RoundTrip{Format::acronym, "grasps.h5", false, false, false, false, "DOFs"},
                      RoundTrip{Format::graspnet, "grasps.npy", true, true, false, false, "DOFs"},
                      RoundTrip{Format::isaac_grasp, "grasps.isaac.yaml", true, true, true, false,
                                "gripper parameters"}),
    [](const auto& info) {
        return std::string(interop::info(info.param.format).name == std::string("moveit-json")
                               ? "moveit_json"
                               : interop::info(info.param.format).name);
    });

TEST(Convert, GuessesFormatsRefusesItsOwnInputAndWritesNothingOnBadInput) {
    const dataset::Registry registry = shipped_registry();
    harness::TemporaryFolder folder;
    const std::filesystem::path dataset_file = folder.path() / "grasps.yaml";
    dataset::write_dataset(dataset_file, known_grasps(3));
    const ConvertResult result = convert({dataset_file, folder.path() / "grasps.npy", {}, {}, {}, {}}, registry);
    EXPECT_EQ(result.from, Format::dataset);
    EXPECT_EQ(result.to, Format::graspnet);
    EXPECT_EQ(result.candidates, 3u);
    EXPECT_THROW(convert({dataset_file, dataset_file, {}, Format::isaac_grasp, {}, {}}, registry), InputError);
    EXPECT_THROW(convert({dataset_file, folder.path() / "grasps.txt", {}, {}, {}, {}}, registry), InputError);
    std::ofstream(folder.path() / "bad.npy") << "not numpy";
    EXPECT_THROW(convert({folder.path() / "bad.npy", folder.path() / "out.yaml", {}, {}, {}, {}}, registry),
                 InputError);
    EXPECT_FALSE(std::filesystem::exists(folder.path() / "out.yaml"));
    // A 23-digit dimension ended as "grasp: stoull", naming no file.
    std::string huge("\x93NUMPY\x01\x00", 8);
    const std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (12345678901234567890123, 17), }";
    huge += static_cast<char>(header.size() + 1);
    huge += '\0';
    huge += header + "\n";
    std::ofstream(folder.path() / "huge.npy", std::ios::binary) << huge;
    try {
        convert({folder.path() / "huge.npy", folder.path() / "out.yaml", {}, {}, {}, {}}, registry);
        ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("huge.npy"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("has a dimension beyond"), std::string::npos) << e.what();
    }
    const ConvertResult other_gripper =
        convert({dataset_file, folder.path() / "cup.npy", {}, {}, gripper_file("small_bellows"), {}}, registry);
    EXPECT_TRUE(has_warning(other_gripper.warnings, "gripper type 1, but --gripper small_bellows.yaml is type 3"));
    EXPECT_EQ(guess_format(folder.path() / "x.isaac.yaml"), Format::isaac_grasp);
    // Files that exist are known by their first keys, whatever their names.
    convert({dataset_file, folder.path() / "plain.yaml", {}, Format::isaac_grasp, {}, {}}, registry);
    EXPECT_EQ(guess_format(folder.path() / "plain.yaml"), Format::isaac_grasp);
    convert({dataset_file, folder.path() / "other.yaml", {}, Format::moveit_yaml, {}, {}}, registry);
    EXPECT_EQ(guess_format(folder.path() / "other.yaml"), Format::moveit_yaml);
    EXPECT_EQ(guess_format(dataset_file), Format::dataset) << "by its candidate_ entries";
}

}  // namespace
