// Reading one of the evaluation's strict YAML files (an evaluation, a trial log) key by key: every key read is ticked
// off, what is left over is refused, and every refusal names the file, the line and the key. Private to
// core/evaluation.
#pragma once

#include <grasp/config/yaml_file.hpp>
#include <grasp/geometry/pose.hpp>
#include <grasp/util/diagnostic.hpp>
#include <grasp/util/installation.hpp>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <tuple>
#include <vector>

namespace grasp::evaluation {

namespace fs = std::filesystem;

// One mapping of the file.
class Section {
public:
    // `kind` names the file's keys in a refusal: "is not an evaluation key here".
    Section(const YAML::Node& node, std::string prefix, const fs::path& file, std::vector<Diagnostic>& diagnostics,
            std::string kind) :
        node_(node), prefix_(std::move(prefix)), file_(file), diagnostics_(diagnostics), kind_(std::move(kind)) {}

    bool valid() const { return node_ && node_.IsMap(); }

    YAML::Node take(const std::string& key) {
        taken_.push_back(key);
        return valid() ? node_[key] : YAML::Node();
    }

    // Refuses the keys nobody took; `known` lists them for the message.
    void finish(const std::string& known) {
        if (!valid()) return;
        for (const auto& entry : node_) {
            if (!entry.first
                     .IsScalar()) {  // "? [a, b]: c" (found by fuzz_configs): YAML allows it, no file of ours does
                error(entry.first, "", "expected a key's name, not a list or mapping as a key");
                continue;
            }
            const std::string key = entry.first.Scalar();
            if (std::find(taken_.begin(), taken_.end(), key) == taken_.end()) {
                error(entry.first, key, "is not " + article(kind_) + " key here (" + known + ")");
            }
        }
    }

    double number(const std::string& key, double fallback, double low, double high, const std::string& range) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) return fallback;
        double number = 0.0;
        if (!config::parse_double(value, number)) {
            error(value, key, "expected a number");
        } else if (!std::isfinite(number)) {
            error(value, key, "expected a finite number, not " + value.Scalar());
        } else if (!(number >= low && number <= high)) {
            error(value, key, "must be " + range);
        } else {
            return number;
        }
        return fallback;
    }

    long long integer(const std::string& key, long long fallback, long long low, long long high) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) return fallback;
        long long number = 0;
        if (!config::parse_integer(value, number)) {
            error(value, key, "expected a whole number");
        } else if (number < low || number > high) {
            error(value, key, "must be from " + std::to_string(low) + " to " + std::to_string(high));
        } else {
            return number;
        }
        return fallback;
    }

    // A number, or [low, high] with low <= high, each in [minimum, maximum].
    std::pair<double, double> range(const std::string& key, std::pair<double, double> fallback, double minimum,
                                    double maximum, const std::string& what) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) return fallback;
        const auto read = [&](const YAML::Node& item, double& out) {
            return config::parse_double(item, out) && std::isfinite(out) && out >= minimum && out <= maximum;
        };
        double low = 0.0, high = 0.0;
        if (value.IsScalar() && read(value, low)) return {low, low};
        if (value.IsSequence() && value.size() == 2 && read(value[0], low) && read(value[1], high) && low <= high) {
            return {low, high};
        }
        error(value, key, "expected " + what + ", or [low, high] with low <= high");
        return fallback;
    }

    // [x, y, z, qx, qy, qz, qw], in metres; the quaternion is normalised. Required.
    geometry::Pose pose(const std::string& key) {
        const YAML::Node value = take(key);
        double v[7] = {};
        bool ok = value && value.IsSequence() && value.size() == 7;
        for (std::size_t i = 0; ok && i < 7; ++i) ok = config::parse_double(value[i], v[i]) && std::isfinite(v[i]);
        const Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
        if (!ok || !(q.norm() > 1e-9)) {
            error(value, key, "expected [x, y, z, qx, qy, qz, qw] with a quaternion that is not zero");
            return {};
        }
        return geometry::Pose{Eigen::Vector3d(v[0], v[1], v[2]), q.normalized()};
    }

    fs::path path(const std::string& key, bool required) {
        const YAML::Node value = take(key);
        if (!value || value.IsNull()) {
            if (required) error(node_, key, "is required");
            return {};
        }
        if (!value.IsScalar()) {
            error(value, key, "expected a path");
            return {};
        }
        return existing(value, key, value.Scalar());
    }

    fs::path existing(const YAML::Node& at, const std::string& key, const std::string& text) {
        const fs::path found = installation::beside_or_shipped(file_, text);
        std::error_code e;
        if (!fs::is_regular_file(found, e)) {
            error(at, key, "no such file: " + found.string());
            return {};
        }
        return found;
    }

    void error(const YAML::Node& at, const std::string& key, const std::string& message) {
        diagnostics_.push_back({Severity::error, config::location_of(at ? at : node_, file_), prefix_ + key, message});
    }

    const YAML::Node& node() const { return node_; }
    const std::string& kind() const { return kind_; }

private:
    YAML::Node node_;
    std::string prefix_;
    const fs::path& file_;
    std::vector<Diagnostic>& diagnostics_;
    std::vector<std::string> taken_;
    std::string kind_;

    static std::string article(const std::string& word) {
        return (std::string("aeiou").find(word.front()) != std::string::npos ? "an " : "a ") + word;
    }
};

// A nested mapping, or an error when the key holds something else.
inline Section section(Section& parent, const std::string& key, const std::string& prefix, const fs::path& file,
                       std::vector<Diagnostic>& diagnostics) {
    const YAML::Node node = parent.take(key);
    if (node && !node.IsNull() && !node.IsMap()) parent.error(node, key, "expected a mapping");
    return Section(node && node.IsMap() ? node : YAML::Node(), prefix + key + "/", file, diagnostics, parent.kind());
}

// Throws the errors, if any, sorted into the file's order.
inline void throw_in_file_order(std::vector<Diagnostic>& diagnostics) {
    if (!has_errors(diagnostics)) return;
    std::stable_sort(diagnostics.begin(), diagnostics.end(), [](const Diagnostic& a, const Diagnostic& b) {
        return std::tie(a.location.line, a.location.column) < std::tie(b.location.line, b.location.column);
    });
    throw InputError(diagnostics);
}

}  // namespace grasp::evaluation
