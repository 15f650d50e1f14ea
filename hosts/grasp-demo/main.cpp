// grasp-demo (run as `grasp demo`): the whole mimic-grasping story on this machine with no hardware. The handler tool
// is its real firmware in simavr (or its software twin), the stereo tracker is tracker-sim (started by graspd as the
// tool localiser's executor), and the part is found by object_registration in a shipped depth-camera scene. A scripted
// operator teaches grasps, one of them while moving (refused) and one cancelled; the dataset is post-processed with the
// thesis' pipeline, and a robot asks graspd for the best grasp over HTTP at the registered object pose.
#include "teaching_cell.hpp"

#include <grasp/dataset/io.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/process.hpp>

#include <grasp/cli/checks.hpp>
#include <Eigen/Geometry>
#include <csignal>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <thread>

namespace {

using namespace grasp;
using nlohmann::json;
using namespace std::chrono_literals;
namespace fs = std::filesystem;
namespace pins = handler_tool::pins;
namespace colour = handler_tool::colour;

volatile std::sig_atomic_t interrupted = 0;

struct DemoError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

void write_file(const fs::path& file, const std::string& text) {
    std::ofstream out(file);
    out << text;
    if (!out) throw DemoError("cannot write " + file.string());
}

class Demo {
public:
    Demo(fs::path dir, bool twin, bool serve) :
        dir_(std::move(dir)), twin_(twin), serve_(serve), cell_(dir_, installed_programs()) {}

    void run() {
        const auto start = std::chrono::steady_clock::now();
        fs::create_directories(dir_);
        fs::remove_all(dir_ / "taught");  // a kept folder from an earlier run: this run teaches afresh
        start_tool();
        configure();
        start_graspd();
        teach();
        postprocess();
        select();
        if (serve_) serve_until_interrupted();
        stop();
        std::printf("\nThe demo took %.1f s. Files (kept in %s):\n", seconds_since(start), dir_.string().c_str());
        for (const char* f : {"graspd.yaml", "graspd.log", "taught/file_0.yaml", "taught/journal.jsonl",
                              "postprocessed.yaml", "postprocess.log", "selection.json"}) {
            std::printf("  %s\n", (dir_ / f).string().c_str());
        }
    }

private:
    static double seconds_since(std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    }

    static cell::Programs installed_programs() {
        return {installation::helper_program("graspd"), installation::helper_program("tracker-sim"),
                installation::helper_program("handler-tool-twin"), installation::helper_program("handler-tool-sim"),
                installation::firmware_elf()};
    }

    void start_tool() { std::printf("handler tool  %s\n", cell_.plug_tool(!twin_).c_str()); }

    void configure() {
        write_file(dir_ / "tracker.yaml", "port: " + std::to_string(cell_.tracker_port()) +
                                              "\nmarker_to_tcp: {position: [0, 0, 0.12], orientation: [0, 0, 0, 1]}\n");
        write_file(dir_ / "cascade.yaml",
                   "0_depth: {weight: 1, distance_threshold: 2}\n"
                   "1_roll: {weight: 150, min_angle_threshold: -35, max_angle_threshold: 35}\n"
                   "2_euclidean: {weight: 1, distance_threshold: 1}\n"
                   "3_joints: {chain_start: base_link, chain_end: gripper_urdf, timeout: 0.005,\n"
                   "           urdf_param: robots/ur5_with_gripper.urdf, insist: 10}\n");
        write_file(
            dir_ / "graspd.yaml",
            "# Written by grasp demo. The acquisition window is 0.5 s (3 s by default) to keep the demo short.\n"
            "tool:\n  device: " +
                cell_.tool_device().string() +
                "\n  gripper_type: 1\n  gripper_parameters: [125, 0.085, 0.14, 0.11, 0.14, 3, 70.65, 0.028, 0.0016]\n"
                "  dofs: [0.16049]\n"
                "localisation:\n  tool:\n    plugin_name: stereo_tracker_tcp\n    plugin_config_file: tracker.yaml\n"
                "    executor_cmd: " +
                cell_.tracker_command("--noise-mm 0.1 --noise-deg 0.02 --pose '0.5 0 0.4 1 0 0 0'") +
                "\n"
                "    acquisition_window_s: 0.5\n"
                "  object:\n    plugin_name: object_registration\n    plugin_config_file: " +
                scene_config().string() +
                "\n    ready_timeout_s: 120\n"
                "teaching:\n  output_dir: taught\n  dataset_file: taught/file_0.yaml\n"
                "selection:\n  cascades: {snippet_4_11: cascade.yaml}\n"
                "gui:\n  object_model: " +
                (scene_config().parent_path() / "support_bracket.stl").string() + "\n  object_scale: 0.1\n  gripper: " +
                (installation::configs_dir() / "grippers" / "robotiq_2f_140.yaml").string() +
                "\n  robot: " + (installation::configs_dir() / "robots" / "ur5_with_gripper.urdf").string() +
                "\n  gripper_urdf: " + robotiq_2f_140_urdf().string() +
                "\n  gripper_urdf_tcp: [0, 0, 0.19, 0, 0, 0.70710678, 0.70710678]  # between the pads, x closing\n"
                "api:\n  port: 0\n");
    }

    // Robotiq's 2F-140 URDF with its collision meshes (BSD-2-Clause, configs/grippers/urdf/robotiq_2f_140/LICENSE).
    static fs::path robotiq_2f_140_urdf() {
        return installation::configs_dir() / "grippers" / "urdf" / "robotiq_2f_140" / "urdf" /
               "robotiq_arg2f_140_model.urdf";
    }

    static fs::path scene_config() {
        return installation::configs_dir() / "scenes" / "support_bracket_table" / "object_registration.yaml";
    }

    void start_graspd() {
        cell_.start_graspd(dir_ / "graspd.yaml", dir_ / "graspd.log");
        std::printf("graspd        API on http://127.0.0.1:%u, log in %s\n", cell_.api_port(),
                    (dir_ / "graspd.log").string().c_str());
        std::printf("GUI           http://127.0.0.1:%u/gui/ (watch the teaching session live)\n", cell_.api_port());
        std::fflush(stdout);
        std::printf("tracker       tracker-sim on 127.0.0.1:%u, started by graspd as the tool localiser's executor\n",
                    cell_.tracker_port());
        std::printf("object        object_registration: the bracket's mesh against a depth camera's scene (%s)\n\n",
                    scene_config().parent_path().string().c_str());
        if (!cell_.wait_teaching(150s)) throw DemoError("graspd never got to teaching: " + status().dump());
        std::printf("The tool is connected (firmware %s) and Running: its LED is white.\n\n",
                    status()["tool"].value("firmware", "?").c_str());
        if (serve_) wait_for_a_watcher(60s);
    }

    // --serve: teaching starts once a browser shows the GUI (it subscribes to the event stream), so that the person
    // who opens the printed address sees every grasp arrive; or after `patience` without one.
    void wait_for_a_watcher(std::chrono::seconds patience) {
        std::printf("Teaching starts when the GUI is open at http://127.0.0.1:%u/gui/ (or in %lld s).\n",
                    cell_.api_port(), static_cast<long long>(patience.count()));
        std::fflush(stdout);
        const auto until = std::chrono::steady_clock::now() + patience;
        while (status().value("event_subscribers", 0) == 0 && std::chrono::steady_clock::now() < until) {
            std::this_thread::sleep_for(200ms);
        }
    }

    json status() { return cell_.status(); }

    void press(pins::Pin button, uint32_t ms = 80) { cell_.press(button, ms); }
    void expect_led(uint8_t wanted, const char* what) {
        if (!cell_.led_shows(wanted, 10s)) {
            throw DemoError(std::string("the tool's LED never showed ") + what + "; graspd: " + status().dump());
        }
    }
    void tracker(const json& message) { cell_.tell_tracker(message); }
    void grasp_at(const Eigen::Vector3d& position, double yaw) {
        const Eigen::Quaterniond down =
            Eigen::Quaterniond(Eigen::AngleAxisd(yaw * M_PI / 180.0, Eigen::Vector3d::UnitZ())) *
            Eigen::Quaterniond(0, 1, 0, 0);
        const Eigen::Vector3d marker = position - down * Eigen::Vector3d(0, 0, 0.12);  // the marker sits behind the TCP
        tracker({{"type", "sim_set"},
                 {"marker", "tool"},
                 {"position", {marker.x(), marker.y(), marker.z()}},
                 {"orientation", {down.x(), down.y(), down.z(), down.w()}},
                 {"velocity", {0, 0, 0}}});
        press(pins::grasp_button);
        expect_led(colour::cyan, "cyan (Active gripper)");
    }
    void release() {
        press(pins::grasp_button);
        expect_led(colour::white, "white (Running)");
    }

    void teach() {
        // Across the bracket's 100 mm plate, the pads just below its top face: grasps that hold (the demo's
        // evaluation, configs/evaluation/demo_taught_2f140.yaml, judges them in physics).
        const std::vector<std::pair<Eigen::Vector3d, double>> poses{{{0.50, 0.05, 0.014}, 90},
                                                                    {{0.53, 0.05, 0.015}, 100},
                                                                    {{0.47, 0.052, 0.014}, 80},
                                                                    {{0.51, 0.048, 0.013}, 120}};
        int step = 1;
        for (const auto& [position, yaw] : poses) {
            grasp_at(position, yaw);
            const auto saved = std::chrono::steady_clock::now();
            press(pins::save_button);
            expect_led(colour::green, "green (Success)");
            std::printf(
                "%d. grasp taught at (%.3f, %.3f, %.3f), yaw %+.0f°: the LED blinked blue for %.1f s, then green\n",
                step++, position.x(), position.y(), position.z(), yaw, seconds_since(saved));
            release();
        }
        grasp_at({0.51, 0.0, 0.05}, 30);
        tracker({{"type", "sim_set"}, {"marker", "tool"}, {"velocity", {0.03, 0, 0}}});
        press(pins::save_button);
        expect_led(colour::red, "red (Error)");
        tracker({{"type", "sim_set"}, {"marker", "tool"}, {"velocity", {0, 0, 0}}});
        std::printf("%d. the operator moved while saving: refused (%s), the LED blinks red\n", step++,
                    last_refusal().c_str());
        release();
        grasp_at({0.49, 0.0, 0.05}, -45);
        press(pins::save_button);
        expect_led(colour::green, "green (Success)");
        press(pins::save_button, 1400);  // held past the 1 s hold time
        expect_led(colour::cyan, "cyan (the grasp removed, the part still held)");
        std::printf("%d. a grasp taught, then cancelled by holding save: the LED went back to cyan\n", step++);
        release();
        const json s = status();
        taught_ = s["grasps"].get<std::size_t>();
        const json first = cell_.call("GET", "/grasps").body["grasps"].at(0);
        object_pose_ = first["object_in_world"];
        const auto& o = object_pose_["position"];
        std::printf(
            "\nThe object localiser registered the bracket at (%.4f, %.4f, %.4f), %.1f mm from where the scene "
            "put it, fitness %.2f; every grasp is stored in the bracket's frame\n",
            o[0].get<double>(), o[1].get<double>(), o[2].get<double>(),
            1000.0 * std::hypot(o[0].get<double>() - 0.5, o[1].get<double>(), o[2].get<double>() - 0.02),
            first["object_quality"].get<double>());
        const json latency = s["save_to_ack_latency"];
        // graspd leaves the figures out until it has measured an answer: "not measured", never a made-up 0.0 ms.
        char timing[160] = "the time from the save request to the answer was not measured";
        if (latency.value("count", 0) > 0 && latency.contains("mean_ms") && latency.contains("max_ms")) {
            std::snprintf(timing, sizeof timing,
                          "%.1f ms on average from the save request to the answer, without the 0.5 s acquisition "
                          "window (worst %.1f ms)",
                          latency["mean_ms"].get<double>(), latency["max_ms"].get<double>());
        }
        std::printf(
            "\n%zu grasps taught and kept, each made durable (journal, fsync, atomic export) before the tool "
            "heard \"success\": %s\n",
            taught_, timing);
        const auto exported = cell_.call("POST", "/export", "{}");
        if (exported.status != 200) throw DemoError("export failed: " + exported.body.dump());
    }

    std::string last_refusal() {
        const json events = cell_.call("GET", "/events").body["events"];
        for (auto it = events.rbegin(); it != events.rend(); ++it) {
            if ((*it)["event"] == "save_refused") return (*it).value("message", "");
        }
        return "?";
    }

    void postprocess() {
        // With the web GUI built, the pipeline ends in a viewer page of its result (the VIEWER step).
        const bool gui = fs::exists(installation::prefix() / "share" / "grasp" / "web" / "index.html");
        const std::string viewer = "  3_VIEWER: {gripper_file_name: '" +
                                   (installation::configs_dir() / "grippers" / "robotiq_2f_140.yaml").string() +
                                   "', object_file_name: '" +
                                   (scene_config().parent_path() / "support_bracket.stl").string() +
                                   "', object_scale: 0.1, output_file: postprocessed.html}\n";
        write_file(
            dir_ / "pipeline.yaml",
            "# The thesis' pipeline (Snippet 4.5) on the taught grasps.\n"
            "output_file_path: postprocessed.yaml\noutput_log_path: postprocess.log\napm_mode: false\n"
            "ros_verbosity_level: 'INFO'\npipeline:\n"
            "  0_LOAD_CANDIDATES: {model_file_name: taught, ns_filename_of_candidate: 'file_', number_of_files: 1}\n"
            "  1_DISTANCE_FILTER: {abs_euclidean_distance_threshold: 0.01, abs_roll_distance_threshold: 20,\n"
            "                      abs_pitch_distance_threshold: 20, abs_yaw_distance_threshold: 20}\n"
            "  2_TCP_ANGLE_TWIN: {Rz: 180, Ry: 0, Rx: 0}\n" +
                (gui ? viewer : std::string()));
        const ProcessResult r = run_process({installation::helper_program("grasp").string(), "--log-level", "warn",
                                             "postprocess", (dir_ / "pipeline.yaml").string()},
                                            {std::chrono::seconds(60), {}});
        if (!r.succeeded()) throw DemoError("the pipeline failed: " + r.standard_error);
        const auto dataset = dataset::load_dataset(dir_ / "postprocessed.yaml");
        std::printf(
            "\nPost-processing (Snippet 4.5: load, distance filter, 180° TCP twins): %zu taught grasps became "
            "%zu candidates%s\n",
            taught_, dataset.candidates.size(),
            gui ? (", and a viewer page of them: " + (dir_ / "postprocessed.html").string()).c_str() : "");
    }

    void select() {
        const auto loaded = cell_.call(
            "POST", "/datasets", json{{"name", "bracket"}, {"file", (dir_ / "postprocessed.yaml").string()}}.dump());
        if (loaded.status != 200) throw DemoError("pre-loading failed: " + loaded.body.dump());
        json object_pose = object_pose_["position"];
        for (const json& q : object_pose_["orientation"]) object_pose.push_back(q);
        const json request = {{"cascade", "snippet_4_11"},
                              {"dataset", "bracket"},
                              {"object_pose", object_pose},
                              {"tcp_pose", {0.4, 0.1, 0.4, 0.70710678, 0.70710678, 0, 0}},
                              {"top_k", 3}};
        std::vector<double> ms;
        web::HttpReply answer;
        for (int i = 0; i < 20; ++i) {
            const auto t = std::chrono::steady_clock::now();
            answer = cell_.call("POST", "/select", request.dump());
            ms.push_back(seconds_since(t) * 1000.0);
            if (answer.status != 200) throw DemoError("selection failed: " + answer.body.dump());
        }
        std::sort(ms.begin(), ms.end());
        write_file(dir_ / "selection.json", answer.body.dump(2) + "\n");
        const json& best = answer.body["best"];
        if (!answer.body.value("feasible", false)) {
            std::printf("\nThe robot asked graspd for a grasp (Snippet 4.11: depth, roll, UR5 IK): none is feasible\n");
            return;
        }
        const auto& p = best["pose"]["position"];
        std::printf(
            "\nThe robot asked graspd over HTTP for the best grasp (Snippet 4.11: depth, roll, euclidean, UR5 "
            "IK): %s at (%.3f, %.3f, %.3f) in the world, cost %.3f; %zu requests, median %.1f ms each\n",
            best.value("id", "?").c_str(), p[0].get<double>(), p[1].get<double>(), p[2].get<double>(),
            best.value("cost", 0.0), ms.size(), ms[ms.size() / 2]);
    }

    // --serve: graspd stays up with everything the demo made (taught grasps, the pre-loaded dataset) for a person to
    // browse in the GUI, until Ctrl-C or SIGTERM.
    void serve_until_interrupted() {
        struct sigaction on_signal {};
        on_signal.sa_handler = [](int) { interrupted = 1; };
        sigaction(SIGINT, &on_signal, nullptr);
        sigaction(SIGTERM, &on_signal, nullptr);
        std::printf(
            "\nThe GUI stays at http://127.0.0.1:%u/gui/ with the demo's grasps and datasets; Ctrl-C ends it.\n",
            cell_.api_port());
        std::fflush(stdout);
        // Whichever thread the signal lands on sets the flag.
        while (!interrupted) std::this_thread::sleep_for(100ms);
        std::printf("\n");
    }

    void stop() {
        cell_.graspd().stop(10s);
        cell_.unplug_tool();
        std::printf("graspd stopped (exit %d): its executor (tracker-sim) ended with it\n",
                    cell_.graspd().exit_status().value_or(-1));
    }

    fs::path dir_;
    bool twin_;
    bool serve_;
    cell::TeachingCell cell_;
    std::size_t taught_ = 0;
    json object_pose_;
};

}  // namespace

int main(int argc, char** argv) {
    CLI::App app(
        "grasp demo: teach grasps with a simulated handler tool and tracker, post-process them and select "
        "one over HTTP; no hardware needed");
    std::string keep;
    bool twin = false;
    bool serve = false;
    app.add_option("--keep", keep, "leave every file the demo makes in this folder");
    app.add_flag("--twin", twin, "use the tool's software twin even when the firmware and simavr are there");
    app.add_flag("--serve", serve, "keep graspd and its web GUI up after the demo, until Ctrl-C");
    if (const auto stop = grasp::cli::parse_command_line(app, argc, argv)) return *stop;
    const bool temporary = keep.empty();
    const fs::path dir =
        temporary ? fs::temp_directory_path() / ("grasp-demo-" + std::to_string(::getpid())) : fs::path(keep);
    int exit_code = 0;
    try {
        Demo(fs::absolute(dir), twin, serve).run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "grasp demo: %s\n", e.what());
        exit_code = 1;
    }
    if (temporary) {
        std::error_code ignored;
        fs::remove_all(dir, ignored);
        std::printf("(the folder was temporary and is gone: --keep DIR keeps it)\n");
    }
    return exit_code;
}
