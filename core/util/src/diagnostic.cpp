#include <grasp/util/diagnostic.hpp>

#include <algorithm>

namespace grasp {

std::string Diagnostic::to_string() const {
    std::string text = location.file.string();
    if (location.line > 0) {
        text += ":" + std::to_string(location.line);
        if (location.column > 0) text += ":" + std::to_string(location.column);
    }
    text += severity == Severity::error ? ": error: " : ": warning: ";
    if (!key.empty()) text += key + ": ";
    return text + message;
}

namespace {
std::string join_errors(const std::vector<Diagnostic>& diagnostics) {
    std::string text;
    for (const Diagnostic& d : diagnostics) {
        if (d.severity != Severity::error) continue;
        if (!text.empty()) text += "\n";
        text += d.to_string();
    }
    return text;
}
}  // namespace

InputError::InputError(std::vector<Diagnostic> diagnostics) :
    std::runtime_error(join_errors(diagnostics)), diagnostics_(std::move(diagnostics)) {}

bool has_errors(const std::vector<Diagnostic>& diagnostics) {
    return std::any_of(diagnostics.begin(), diagnostics.end(),
                       [](const Diagnostic& d) { return d.severity == Severity::error; });
}

}  // namespace grasp
