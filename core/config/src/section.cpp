#include <grasp/config/section.hpp>
#include <grasp/config/yaml_file.hpp>
#include <grasp/util/file_text.hpp>
#include <grasp/util/installation.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace grasp::config {

namespace fs = std::filesystem;

Section::Section(const YAML::Node& node, std::string prefix, const fs::path& file,
                 std::vector<Diagnostic>& diagnostics) :
    node_(node), prefix_(std::move(prefix)), file_(file), diagnostics_(diagnostics) {}

YAML::Node Section::take(const std::string& key) {
    taken_.push_back(key);
    return valid() ? node_[key] : YAML::Node();
}

bool Section::require(const std::string& key) {
    if (!valid()) return false;
    const YAML::Node value = node_[key];
    if (value && !value.IsNull()) return true;
    error(node_, key, "required key is missing");
    return false;
}

void Section::finish(const std::string& known) {
    if (!valid()) return;
    for (const auto& entry : node_) {
        if (!entry.first.IsScalar()) {  // YAML allows "? [a, b]: c"; no file of ours has such a key
            error(entry.first, "", "expected a key's name, not a list or mapping as a key");
            continue;
        }
        const std::string key = entry.first.Scalar();
        if (std::find(taken_.begin(), taken_.end(), key) == taken_.end()) {
            error(entry.first, key, "unknown key (known keys: " + known + ")");
        }
    }
}

std::vector<std::pair<std::string, YAML::Node>> Section::entries() {
    std::vector<std::pair<std::string, YAML::Node>> out;
    if (!valid()) return out;
    for (const auto& entry : node_) {
        if (!entry.first.IsScalar()) continue;  // finish() refuses it
        taken_.push_back(entry.first.Scalar());
        out.emplace_back(entry.first.Scalar(), entry.second);
    }
    return out;
}

double Section::number(const std::string& key, double fallback, double low, double high, const std::string& range,
                       const std::string& why) {
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) return fallback;
    double number = 0.0;
    if (!parse_double(value, number)) {
        error(value, key, "expected a number");
    } else if (!std::isfinite(number)) {
        error(value, key, "expected a finite number, not " + value.Scalar());
    } else if (!(number >= low && number <= high)) {
        error(value, key, "must be " + range + why);
    } else {
        return number;
    }
    return fallback;
}

long long Section::integer(const std::string& key, long long fallback, long long low, long long high,
                           const std::string& why) {
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) return fallback;
    long long number = 0;
    if (!parse_integer(value, number)) {
        double approximate = 0.0;
        const bool too_large = parse_double(value, approximate) && std::abs(approximate) >= 9.2e18;
        error(value, key,
              "expected a whole number" + (value.IsScalar() ? ", not " + value.Scalar() : std::string()) +
                  (too_large ? " (beyond " + std::to_string(std::numeric_limits<long long>::max()) + ")" : ""));
    } else if (number < low || number > high) {
        error(value, key, "must be from " + std::to_string(low) + " to " + std::to_string(high) + why);
    } else {
        return number;
    }
    return fallback;
}

std::pair<double, double> Section::range(const std::string& key, std::pair<double, double> fallback, double minimum,
                                         double maximum, const std::string& what) {
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) return fallback;
    const auto read = [&](const YAML::Node& item, double& out) {
        return parse_double(item, out) && std::isfinite(out) && out >= minimum && out <= maximum;
    };
    double low = 0.0, high = 0.0;
    if (value.IsScalar() && read(value, low)) return {low, low};
    if (value.IsSequence() && value.size() == 2 && read(value[0], low) && read(value[1], high) && low <= high) {
        return {low, high};
    }
    error(value, key, "expected " + what + ", or [low, high] with low <= high");
    return fallback;
}

bool Section::flag(const std::string& key, bool fallback) {
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) return fallback;
    const std::string text = value.IsScalar() ? value.Scalar() : "";
    if (text == "true" || text == "True") return true;
    if (text == "false" || text == "False") return false;
    error(value, key, "expected true or false");
    return fallback;
}

std::string Section::text(const std::string& key, const std::string& fallback) {
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) return fallback;
    if (!value.IsScalar()) {
        error(value, key, "expected text, not a list or mapping");
        return fallback;
    }
    return value.Scalar();
}

fs::path Section::path(const std::string& key, bool required) {
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) {
        if (required) error(node_, key, "required key is missing");
        return {};
    }
    if (!value.IsScalar()) {
        error(value, key, "expected a path");
        return {};
    }
    return existing(value, key, value.Scalar());
}

fs::path Section::existing(const YAML::Node& at, const std::string& key, const std::string& text) {
    const fs::path found = installation::beside_or_shipped(file_, text);
    if (const auto why = not_a_regular_file(found)) {
        error(at, key, *why + ": " + found.string());
        return {};
    }
    return found;
}

std::vector<std::pair<std::string, YAML::Node>> Section::items(const std::string& key, const std::string& what) {
    std::vector<std::pair<std::string, YAML::Node>> out;
    const YAML::Node value = take(key);
    if (!value || value.IsNull()) return out;
    if (!value.IsSequence()) {
        error(value, key, "expected a list of " + what);
        return out;
    }
    for (std::size_t i = 0; i < value.size(); ++i) out.emplace_back(key + "/" + std::to_string(i), value[i]);
    return out;
}

std::vector<double> Section::numbers(const std::string& key) {
    std::vector<double> out;
    for (const auto& [at, item] : items(key, "numbers")) {
        double number = 0.0;
        if (!parse_double(item, number)) {
            error(item, at, "expected a number");
        } else if (!std::isfinite(number)) {
            error(item, at, "expected a finite number, not " + item.Scalar());
        }
        out.push_back(number);
    }
    return out;
}

std::vector<fs::path> Section::files(const std::string& key, const std::string& what) {
    std::vector<fs::path> out;
    for (const auto& [at, item] : items(key, what)) {
        if (!item.IsScalar()) {
            error(item, at, "expected a path");
        } else if (fs::path found = existing(item, at, item.Scalar()); !found.empty()) {
            out.push_back(found);
        }
    }
    return out;
}

Section Section::section(const std::string& key) {
    const YAML::Node value = take(key);
    if (value && !value.IsNull() && !value.IsMap()) error(value, key, "expected a mapping");
    return nested(value && value.IsMap() ? value : YAML::Node(), key);
}

Section Section::nested(const YAML::Node& node, const std::string& key) const {
    return Section(node, prefix_ + key + "/", file_, diagnostics_);
}

void Section::error(const YAML::Node& at, const std::string& key, const std::string& message) {
    // The mapping itself when no key of it is meant ("formats", not "formats/").
    const std::string path = key.empty() && !prefix_.empty() ? prefix_.substr(0, prefix_.size() - 1) : prefix_ + key;
    diagnostics_.push_back({Severity::error, location_of(at ? at : node_, file_), path, message});
}

void throw_in_file_order(std::vector<Diagnostic>& diagnostics) {
    if (!has_errors(diagnostics)) return;
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::tie(a.location.line, a.location.column) < std::tie(b.location.line, b.location.column);
    });
    throw InputError(diagnostics);
}

}  // namespace grasp::config
