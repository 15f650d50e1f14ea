// grasp dataset validate | format | info
#include "commands.hpp"

#include <grasp/dataset/io.hpp>
#include <grasp/dataset/registry.hpp>
#include <grasp/util/installation.hpp>
#include <grasp/util/json_text.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <limits>
#include <map>

namespace grasp::cli {

namespace fs = std::filesystem;

dataset::Registry load_registry(const Globals& globals) {
    dataset::Registry registry = dataset::Registry::load(installation::configs_dir() / "registry.yaml");
    for (const fs::path& extra : globals.registries) registry.merge(dataset::Registry::load(extra));
    return registry;
}

namespace {

nlohmann::json to_json(const Diagnostic& d) {
    return {{"severity", d.severity == Severity::error ? "error" : "warning"},
            {"file", d.location.file.string()},
            {"line", d.location.line},
            {"column", d.location.column},
            {"key", d.key},
            {"message", d.message}};
}

void add_validate(CLI::App& parent, Globals& globals) {
    auto* command = parent.add_subcommand("validate", "check datasets against the standard and the registry");
    auto files = std::make_shared<std::vector<fs::path>>();
    auto json = std::make_shared<bool>(false);
    command->add_option("FILE", *files, "dataset files")->required();
    command->add_flag("--json", *json, "print the findings as JSON");
    auto max_findings = std::make_shared<std::size_t>(100);
    command->add_option("--max-findings", *max_findings, "findings printed per file before a summary (0: all)")
        ->capture_default_str()
        ->check(whole_number<std::size_t>(0));
    command->callback([files, json, max_findings, &globals] {
        const dataset::Registry registry = load_registry(globals);
        nlohmann::json report = nlohmann::json::array();
        bool all_valid = true;
        for (const fs::path& file : *files) {
            dataset::ReadResult result = dataset::read_dataset_file(file);
            if (!has_errors(result.diagnostics)) {
                for (Diagnostic& d : dataset::validate_against_registry(result.dataset, registry)) {
                    result.diagnostics.push_back(std::move(d));
                }
            }
            const bool valid = !has_errors(result.diagnostics);
            all_valid = all_valid && valid;
            if (*json) {
                nlohmann::json findings = nlohmann::json::array();
                for (const Diagnostic& d : result.diagnostics) findings.push_back(to_json(d));
                report.push_back({{"file", file.string()},
                                  {"valid", valid},
                                  {"candidates", result.dataset.candidates.size()},
                                  {"diagnostics", findings}});
                continue;
            }
            // A broken generator can make a million findings: the first ones say what is wrong, a count the rest.
            const std::size_t shown =
                *max_findings == 0 ? result.diagnostics.size() : std::min(*max_findings, result.diagnostics.size());
            for (std::size_t i = 0; i < shown; ++i) std::cerr << result.diagnostics[i].to_string() << "\n";
            if (shown < result.diagnostics.size()) {
                std::cerr << file.string() << ": ... and " << result.diagnostics.size() - shown
                          << " more findings (--max-findings 0 prints them all)\n";
            }
            std::cout << file.string() << ": " << (valid ? "valid" : "INVALID") << " ("
                      << result.dataset.candidates.size() << " candidates)\n";
        }
        if (*json) std::cout << json_text(report, 2) << "\n";
        globals.exit_code = all_valid ? 0 : 1;
    });
}

void add_format(CLI::App& parent, Globals& globals) {
    auto* command = parent.add_subcommand("format", "rewrite a dataset in canonical form, every value unchanged");
    auto input = std::make_shared<fs::path>();
    auto output = std::make_shared<fs::path>();
    command->add_option("IN", *input, "dataset to read")->required()->check(CLI::ExistingFile);
    command->add_option("-o,--output", *output, "where to write it (may be IN itself); written atomically")->required();
    command->callback([input, output, &globals] {
        std::vector<Diagnostic> warnings;
        const dataset::Dataset data = dataset::load_dataset(*input, &warnings);
        for (const Diagnostic& d : warnings) std::cerr << d.to_string() << "\n";
        dataset::write_dataset(*output, data);
        std::cout << output->string() << ": " << data.candidates.size() << " candidates written\n";
        globals.exit_code = 0;
    });
}

void add_info(CLI::App& parent, Globals& globals) {
    auto* command = parent.add_subcommand("info", "summarise a dataset: types, frames, bounding box");
    auto file = std::make_shared<fs::path>();
    auto json = std::make_shared<bool>(false);
    command->add_option("FILE", *file, "dataset file")->required()->check(CLI::ExistingFile);
    command->add_flag("--json", *json, "print the summary as JSON");
    command->callback([file, json, &globals] {
        const dataset::Registry registry = load_registry(globals);
        const dataset::Dataset data = dataset::load_dataset(*file);
        std::map<int, std::size_t> methods;
        std::map<int, std::size_t> grippers;
        std::map<std::string, std::size_t> frames;
        Eigen::Vector3d low = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d high = -low;
        for (const dataset::Candidate& c : data.candidates) {
            ++methods[c.method_type];
            ++grippers[c.gripper_type];
            ++frames[c.parent_frame_id.empty() ? "(object)" : c.parent_frame_id];
            low = low.cwiseMin(c.pose.position);
            high = high.cwiseMax(c.pose.position);
        }
        auto method_name = [&](int id) { return registry.method(id) ? registry.method(id)->name : "unregistered"; };
        auto gripper_name = [&](int id) { return registry.gripper(id) ? registry.gripper(id)->name : "unregistered"; };
        if (*json) {
            nlohmann::json out{{"file", file->string()}, {"candidates", data.candidates.size()}};
            for (const auto& [id, n] : methods)
                out["method_types"].push_back({{"type", id}, {"name", method_name(id)}, {"count", n}});
            for (const auto& [id, n] : grippers)
                out["gripper_types"].push_back({{"type", id}, {"name", gripper_name(id)}, {"count", n}});
            for (const auto& [name, n] : frames) out["parent_frames"][name] = n;
            if (!data.candidates.empty()) {
                out["bounding_box"] = {{"min", {low.x(), low.y(), low.z()}}, {"max", {high.x(), high.y(), high.z()}}};
            }
            std::cout << json_text(out, 2) << "\n";
        } else {
            std::cout << file->string() << ": " << data.candidates.size() << " candidates\n";
            for (const auto& [id, n] : methods)
                std::cout << "  method type  " << id << " (" << method_name(id) << "): " << n << "\n";
            for (const auto& [id, n] : grippers)
                std::cout << "  gripper type " << id << " (" << gripper_name(id) << "): " << n << "\n";
            for (const auto& [name, n] : frames) std::cout << "  parent frame " << name << ": " << n << "\n";
            if (!data.candidates.empty()) {
                std::cout << "  positions from (" << low.x() << ", " << low.y() << ", " << low.z() << ") to ("
                          << high.x() << ", " << high.y() << ", " << high.z() << ") m" << std::endl;
            }
        }
        globals.exit_code = 0;
    });
}

}  // namespace

void add_dataset_commands(CLI::App& app, Globals& globals) {
    auto* dataset = app.add_subcommand("dataset", "grasp datasets in the standard format");
    dataset->require_subcommand(1);
    add_validate(*dataset, globals);
    add_format(*dataset, globals);
    add_info(*dataset, globals);
}

}  // namespace grasp::cli
