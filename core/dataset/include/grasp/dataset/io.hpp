// Reading and writing datasets. Reading collects every problem it finds; writing is canonical and atomic, and a
// read–write round trip keeps every number bit for bit (shortest round-trip formatting).
#pragma once

#include <grasp/dataset/candidate.hpp>
#include <grasp/util/file_text.hpp>

#include <filesystem>
#include <string_view>

namespace grasp::dataset {

struct ReadResult {
    Dataset dataset;  // what could be read; complete only when there are no errors
    std::vector<Diagnostic> diagnostics;
};

// Parses the YAML subset datasets use with a fast streaming parser, and anything else with yaml-cpp.
ReadResult read_dataset_text(std::string_view text, const std::filesystem::path& file);
// Always yaml-cpp: the reference the fast path is tested against.
ReadResult read_dataset_text_with_yaml_cpp(std::string_view text, const std::filesystem::path& file);
ReadResult read_dataset_file(const std::filesystem::path& file, FileAccess access = FileAccess::map);

// Reads `file`; throws InputError with every error. Warnings are appended to `warnings` when given.
Dataset load_dataset(const std::filesystem::path& file, std::vector<Diagnostic>* warnings = nullptr,
                     FileAccess access = FileAccess::map);

std::string format_dataset(const Dataset& dataset);
void write_dataset(const std::filesystem::path& file, const Dataset& dataset);

// Shortest text that reads back as exactly `value`.
std::string format_number(double value);

}  // namespace grasp::dataset
