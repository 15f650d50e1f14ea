#include <grasp/dataset/io.hpp>

#include <grasp/config/yaml_file.hpp>
#include <grasp/util/atomic_file.hpp>

#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>

namespace grasp::dataset {

namespace {

// A quaternion whose norm is this close to 1 is kept as written (so round trips stay exact); others are normalised.
constexpr double unit_norm_tolerance = 1e-5;

class Reader {
public:
    Reader(const std::filesystem::path& file, std::vector<Diagnostic>& diagnostics)
        : file_(file), diagnostics_(diagnostics) {}

    void read(const YAML::Node& root, Dataset& dataset) {
        if (!root.IsDefined() || root.IsNull()) {
            warn(root, "", "the dataset is empty");
            return;
        }
        if (!root.IsMap()) {
            error(root, "", "a dataset is a map of candidate_<id> entries");
            return;
        }
        check_unique_keys(root, "");
        for (const auto& entry : root) {
            const std::string key = entry.first.Scalar();
            std::size_t index = 0;
            if (parse_candidate_id(key, index)) {
                if (seen_ids_.insert(key).second) dataset.candidates.push_back(read_candidate(key, entry.first, entry.second));
            } else if (key.rfind("candidate_", 0) == 0) {
                error(entry.first, key, "expected candidate_<id> with a non-negative integer id without leading zeros");
            } else {
                warn(entry.first, key, "not a candidate; kept as it is");
                dataset.extras.emplace_back(key, entry.second);
            }
        }
        report_unknown_keys();
    }

private:
    Candidate read_candidate(const std::string& id, const YAML::Node& key_node, const YAML::Node& node) {
        Candidate candidate;
        candidate.id = id;
        candidate.location = config::location_of(key_node, file_);
        if (!node.IsMap()) {
            error(node.IsDefined() && !node.IsNull() ? node : key_node, id, "a candidate is a map");
            return candidate;
        }
        check_unique_keys(node, id);
        const std::set<std::string> known{"method", "gripper", "parent_frame_id", "position", "orientation"};
        for (const auto& entry : node) {
            const std::string key = entry.first.Scalar();
            if (!known.count(key)) keep_extra(candidate, "", entry, id);
        }

        if (const YAML::Node method = section(node, "method", id, true)) {
            candidate.method_type = integer(method, "type", id + "/method").value_or(0);
            keep_extras(candidate, "method", method, {"type"}, id);
        }
        if (const YAML::Node gripper = section(node, "gripper", id, true)) {
            const std::string key = id + "/gripper";
            candidate.gripper_type = integer(gripper, "type", key).value_or(0);
            candidate.gripper_parameters = numbers(gripper["parameters"], key + "/parameters");
            candidate.dofs = numbers(gripper["DOFs"], key + "/DOFs");
            keep_extras(candidate, "gripper", gripper, {"type", "parameters", "DOFs"}, id);
        }
        if (const YAML::Node frame = node["parent_frame_id"]; frame && !frame.IsNull()) {
            if (frame.IsScalar()) {
                candidate.parent_frame_id = frame.Scalar();
            } else {
                error(frame, id + "/parent_frame_id", "expected a frame name (a string)");
            }
        }
        if (const YAML::Node position = section(node, "position", id, true)) {
            const std::string key = id + "/position";
            candidate.pose.position = {number(position, "x", key).value_or(0.0), number(position, "y", key).value_or(0.0),
                                       number(position, "z", key).value_or(0.0)};
            keep_extras(candidate, "position", position, {"x", "y", "z"}, id);
        }
        if (const YAML::Node orientation = section(node, "orientation", id, true)) {
            read_orientation(orientation, id, candidate);
            keep_extras(candidate, "orientation", orientation, {"x", "y", "z", "w"}, id);
        }
        return candidate;
    }

    void read_orientation(const YAML::Node& node, const std::string& id, Candidate& candidate) {
        const std::string key = id + "/orientation";
        const std::array<std::optional<double>, 4> q{number(node, "x", key), number(node, "y", key),
                                                     number(node, "z", key), number(node, "w", key)};
        if (!q[0] || !q[1] || !q[2] || !q[3]) return;
        const Eigen::Quaterniond orientation(*q[3], *q[0], *q[1], *q[2]);
        const double norm = orientation.norm();
        if (norm == 0.0) {
            error(node, key, "the quaternion is zero; a rotation needs a unit quaternion");
            return;
        }
        candidate.pose.orientation = orientation;
        if (std::abs(norm - 1.0) > unit_norm_tolerance) {
            warn(node, key, "the quaternion has norm " + format_number(norm) + "; normalised");
            candidate.pose.orientation.normalize();
        }
    }

    YAML::Node section(const YAML::Node& node, const std::string& name, const std::string& id, bool required) {
        const YAML::Node child = node[name];
        if (!child) {
            if (required) error(node, id + "/" + name, "required key is missing");
            return YAML::Node(YAML::NodeType::Undefined);
        }
        if (!child.IsMap()) {
            error(child, id + "/" + name, "expected a map");
            return YAML::Node(YAML::NodeType::Undefined);
        }
        check_unique_keys(child, id + "/" + name);
        return child;
    }

    std::optional<double> number(const YAML::Node& map, const std::string& name, const std::string& prefix) {
        const YAML::Node node = map[name];
        if (!node) {
            error(map, prefix + "/" + name, "required key is missing");
            return std::nullopt;
        }
        return finite_number(node, prefix + "/" + name);
    }

    std::optional<double> finite_number(const YAML::Node& node, const std::string& key) {
        double value = 0.0;
        if (!config::parse_double(node, value)) {
            error(node, key, "expected a number");
            return std::nullopt;
        }
        if (!std::isfinite(value)) {
            error(node, key, "expected a finite number, got " + node.Scalar());
            return std::nullopt;
        }
        return value;
    }

    std::optional<long long> integer(const YAML::Node& map, const std::string& name, const std::string& prefix) {
        const YAML::Node node = map[name];
        const std::string key = prefix + "/" + name;
        if (!node) {
            error(map, key, "required key is missing");
            return std::nullopt;
        }
        long long value = 0;
        if (!config::parse_integer(node, value) || value < 0 || value > 1'000'000) {
            error(node, key, "expected a registry number (a non-negative integer)");
            return std::nullopt;
        }
        return value;
    }

    std::vector<double> numbers(const YAML::Node& node, const std::string& key) {
        std::vector<double> values;
        if (!node || node.IsNull()) return values;
        if (!node.IsSequence()) {
            error(node, key, "expected a list of numbers");
            return values;
        }
        for (std::size_t i = 0; i < node.size(); ++i) {
            if (auto value = finite_number(node[i], key + "/" + std::to_string(i))) values.push_back(*value);
        }
        return values;
    }

    void keep_extras(Candidate& candidate, const std::string& section, const YAML::Node& map,
                     const std::set<std::string>& known, const std::string& id) {
        for (const auto& entry : map) {
            if (!known.count(entry.first.Scalar())) keep_extra(candidate, section, entry, id);
        }
    }

    void keep_extra(Candidate& candidate, const std::string& section,
                    const YAML::detail::iterator_value& entry, const std::string& id) {
        const std::string key = entry.first.Scalar();
        const std::string path = (section.empty() ? "" : section + "/") + key;
        auto [it, first] = unknown_keys_.try_emplace(path, UnknownKey{{}, 0});
        if (first) {
            it->second.first_seen = {Severity::warning, config::location_of(entry.first, file_), id + "/" + path, ""};
        }
        ++it->second.count;
        candidate.extras.push_back({section, key, entry.second});
    }

    // One warning per unknown key, at its first place, rather than one per candidate.
    void report_unknown_keys() {
        for (auto& [path, unknown] : unknown_keys_) {
            unknown.first_seen.message = "not part of the dataset standard; kept as it is";
            if (unknown.count > 1) unknown.first_seen.message += " (in " + std::to_string(unknown.count) + " candidates)";
            diagnostics_.push_back(std::move(unknown.first_seen));
        }
    }

    void check_unique_keys(const YAML::Node& map, const std::string& prefix) {
        std::map<std::string, int> first_line;
        for (const auto& entry : map) {
            if (!entry.first.IsScalar()) {
                error(entry.first, prefix, "keys must be plain names");
                continue;
            }
            const std::string key = entry.first.Scalar();
            const int line = entry.first.Mark().line + 1;
            auto [it, inserted] = first_line.emplace(key, line);
            if (!inserted) {
                error(entry.first, prefix.empty() ? key : prefix + "/" + key,
                      "duplicate key (first defined at line " + std::to_string(it->second) + ")");
            }
        }
    }

    void error(const YAML::Node& node, const std::string& key, const std::string& message) {
        diagnostics_.push_back({Severity::error, config::location_of(node, file_), key, message});
    }
    void warn(const YAML::Node& node, const std::string& key, const std::string& message) {
        diagnostics_.push_back({Severity::warning, config::location_of(node, file_), key, message});
    }

    struct UnknownKey {
        Diagnostic first_seen;
        std::size_t count;
    };

    const std::filesystem::path& file_;
    std::vector<Diagnostic>& diagnostics_;
    std::set<std::string> seen_ids_;
    std::map<std::string, UnknownKey> unknown_keys_;
};

std::string quoted(const std::string& text) {
    YAML::Emitter emitter;
    emitter << YAML::DoubleQuoted << text;
    return emitter.c_str();
}

std::string number_list(const std::vector<double>& values) {
    std::string text = "[";
    for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + format_number(values[i]);
    return text + "]";
}

void append_extras(std::string& out, const Candidate& candidate, const std::string& section, int indent) {
    const std::string pad(static_cast<std::size_t>(indent), ' ');
    for (const ExtraKey& extra : candidate.extras) {
        if (extra.section != section) continue;
        YAML::Emitter emitter;
        emitter << YAML::BeginMap << YAML::Key << extra.key << YAML::Value << extra.value << YAML::EndMap;
        std::string text = emitter.c_str();
        for (std::size_t start = 0; start < text.size();) {
            const std::size_t end = text.find('\n', start);
            out += pad + text.substr(start, end == std::string::npos ? std::string::npos : end - start) + "\n";
            if (end == std::string::npos) break;
            start = end + 1;
        }
    }
}

}  // namespace

std::string format_number(double value) {
    std::array<char, 32> buffer{};
    const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    return std::string(buffer.data(), result.ptr);
}

ReadResult read_dataset_text(const std::string& text, const std::filesystem::path& file) {
    ReadResult result;
    try {
        Reader(file, result.diagnostics).read(config::parse_yaml(text, file), result.dataset);
    } catch (const InputError& e) {
        result.diagnostics.insert(result.diagnostics.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
    return result;
}

ReadResult read_dataset_file(const std::filesystem::path& file) {
    try {
        return read_dataset_text(config::read_text_file(file), file);
    } catch (const InputError& e) {
        return ReadResult{{}, e.diagnostics()};
    }
}

Dataset load_dataset(const std::filesystem::path& file, std::vector<Diagnostic>* warnings) {
    ReadResult result = read_dataset_file(file);
    if (has_errors(result.diagnostics)) throw InputError(std::move(result.diagnostics));
    if (warnings) warnings->insert(warnings->end(), result.diagnostics.begin(), result.diagnostics.end());
    return std::move(result.dataset);
}

std::string format_dataset(const Dataset& dataset) {
    std::string out;
    for (const Candidate& c : dataset.candidates) {
        const Eigen::Vector3d& p = c.pose.position;
        const Eigen::Quaterniond& q = c.pose.orientation;
        out += c.id + ":\n";
        out += "  method:\n    type: " + std::to_string(c.method_type) + "\n";
        append_extras(out, c, "method", 4);
        out += "  gripper:\n    type: " + std::to_string(c.gripper_type) + "\n";
        out += "    parameters: " + number_list(c.gripper_parameters) + "\n";
        out += "    DOFs: " + number_list(c.dofs) + "\n";
        append_extras(out, c, "gripper", 4);
        out += "  parent_frame_id: " + quoted(c.parent_frame_id) + "\n";
        out += "  position:\n    x: " + format_number(p.x()) + "\n    y: " + format_number(p.y()) +
               "\n    z: " + format_number(p.z()) + "\n";
        append_extras(out, c, "position", 4);
        out += "  orientation:\n    x: " + format_number(q.x()) + "\n    y: " + format_number(q.y()) +
               "\n    z: " + format_number(q.z()) + "\n    w: " + format_number(q.w()) + "\n";
        append_extras(out, c, "orientation", 4);
        append_extras(out, c, "", 2);
    }
    for (const auto& [key, value] : dataset.extras) {
        YAML::Emitter emitter;
        emitter << YAML::BeginMap << YAML::Key << key << YAML::Value << value << YAML::EndMap;
        out += std::string(emitter.c_str()) + "\n";
    }
    return out;
}

void write_dataset(const std::filesystem::path& file, const Dataset& dataset) {
    write_file_atomically(file, format_dataset(dataset));
}

}  // namespace grasp::dataset
