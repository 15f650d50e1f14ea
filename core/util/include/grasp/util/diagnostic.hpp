// The one error type for user input: where (file, line, column), which key, and what is wrong.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp {

enum class Severity { warning, error };

struct SourceLocation {
    std::filesystem::path file;
    int line = 0;    // 1-based; 0 when unknown
    int column = 0;  // 1-based; 0 when unknown
};

struct Diagnostic {
    Severity severity = Severity::error;
    SourceLocation location;
    std::string key;  // "candidate_12/orientation/w"; empty for the whole file
    std::string message;

    // "file.yaml:12:5: error: candidate_12/orientation/w: expected a number"
    std::string to_string() const;
};

// Thrown when input is refused; carries every error found (and the warnings seen on the way).
class InputError : public std::runtime_error {
public:
    explicit InputError(std::vector<Diagnostic> diagnostics);
    const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

private:
    std::vector<Diagnostic> diagnostics_;
};

bool has_errors(const std::vector<Diagnostic>& diagnostics);

}  // namespace grasp
