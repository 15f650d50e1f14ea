#include <grasp/plugins/candidate_views.hpp>

#include <grasp/dataset/candidate_json.hpp>
#include <grasp/util/json_text.hpp>

#include <grasp/config/plugin_config.hpp>
#include <grasp/util/yaml_number.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace grasp::plugins {

namespace {

YAML::Node json_to_yaml(const nlohmann::json& value) {
    if (value.is_object()) {
        YAML::Node node(YAML::NodeType::Map);
        for (const auto& [key, member] : value.items()) node[key] = json_to_yaml(member);
        return node;
    }
    if (value.is_array()) {
        YAML::Node node(YAML::NodeType::Sequence);
        for (const auto& member : value) node.push_back(json_to_yaml(member));
        return node;
    }
    if (value.is_string()) {
        YAML::Node text(value.get<std::string>());
        text.SetTag("!");  // a string, as a quoted scalar is: written quoted, "1.5" stays text
        return text;
    }
    if (value.is_null()) return YAML::Node(YAML::NodeType::Null);
    if (value.is_number_float())
        return YAML::Node(yaml_number(value.get<double>()));  // JSON's 1e-17 is text in YAML 1.1
    return YAML::Node(value.dump());  // whole numbers and booleans in their JSON spelling, which YAML reads the same
}

const std::vector<std::string> sections{"method", "gripper", "position", "orientation"};

std::vector<dataset::ExtraKey> extras_from_json(const nlohmann::json& object) {
    std::vector<dataset::ExtraKey> extras;
    for (const auto& [key, value] : object.items()) {
        const bool is_section = std::find(sections.begin(), sections.end(), key) != sections.end();
        if (is_section && value.is_object()) {
            for (const auto& [inner, inner_value] : value.items())
                extras.push_back({key, inner, json_to_yaml(inner_value)});
        } else {
            extras.push_back({"", key, json_to_yaml(value)});
        }
    }
    return extras;
}

std::vector<double> copy_array(const double* values, uint64_t count) {
    if (values == nullptr || count == 0) return {};
    return std::vector<double>(values, values + count);
}

}  // namespace

std::string extras_to_json(const std::vector<dataset::ExtraKey>& extras) {
    return extras.empty() ? "{}" : dataset::extras_json(extras).dump();
}

CandidateViews::CandidateViews(const std::vector<dataset::Candidate>& candidates) {
    extra_json_.reserve(candidates.size());
    views_.reserve(candidates.size());
    for (const dataset::Candidate& c : candidates) {
        extra_json_.push_back(extras_to_json(c.extras));
        grasp_candidate view{};
        view.struct_size = sizeof(grasp_candidate);
        view.method_type = c.method_type;
        view.gripper_type = c.gripper_type;
        view.id = c.id.c_str();
        view.parent_frame_id = c.parent_frame_id.c_str();
        view.pose = geometry::to_abi(c.pose);
        view.gripper_parameters = c.gripper_parameters.data();
        view.gripper_parameter_count = c.gripper_parameters.size();
        view.dofs = c.dofs.data();
        view.dof_count = c.dofs.size();
        view.extra_json = extra_json_.back().c_str();
        views_.push_back(view);
    }
}

grasp_candidate_array CandidateViews::array() const { return {views_.data(), views_.size(), sizeof(grasp_candidate)}; }

CandidateCollector::CandidateCollector(const std::vector<dataset::Candidate>* sources,
                                       const CandidateViews* source_views, bool keep_origins) :
    sources_(sources),
    source_views_(source_views),
    sink_{this, &CandidateCollector::emit},
    keep_origins_(keep_origins) {
    if (sources_ != nullptr) {  // most steps emit about as many candidates as they read
        candidates_.reserve(sources_->size());
        source_indices_.reserve(sources_->size());
        if (keep_origins_) origins_.reserve(sources_->size());
    }
}

bool CandidateCollector::seen(std::size_t index) const {
    if (index >= next_index_) return false;
    return std::binary_search(ascending_ids_.begin(), ascending_ids_.end(), index) || other_ids_.count(index) > 0;
}

void CandidateCollector::remember(std::size_t index) {
    if (index >= next_index_) {
        ascending_ids_.push_back(index);
        next_index_ = index + 1;
    } else {
        other_ids_.insert(index);
    }
}

bool CandidateCollector::same_extras_as_source(const char* extra_json, int64_t source_index) const {
    const auto index = static_cast<std::size_t>(source_index);
    if (source_views_ != nullptr) {
        const char* source_json = source_views_->views()[index].extra_json;
        return extra_json == source_json || std::strcmp(extra_json, source_json) == 0;
    }
    return extras_to_json((*sources_)[index].extras) == extra_json;
}

grasp_status CandidateCollector::emit(void* self, const grasp_candidate* candidate, int64_t source_index,
                                      const char* origin) {
    try {
        return static_cast<CandidateCollector*>(self)->add(*candidate, source_index, origin);
    } catch (const std::exception& e) {
        static_cast<CandidateCollector*>(self)->first_error_ = e.what();
        return GRASP_ERROR_INTERNAL;
    }
}

grasp_status CandidateCollector::add(const grasp_candidate& view, int64_t source_index, const char* origin) {
    auto refuse = [&](const std::string& why) {
        if (first_error_.empty()) first_error_ = "emitted candidate " + std::to_string(candidates_.size()) + ": " + why;
        return GRASP_ERROR_INVALID_ARGUMENT;
    };
    if (view.struct_size < offsetof(grasp_candidate, extra_json)) return refuse("struct_size is too small");
    const std::size_t source_count = sources_ ? sources_->size() : 0;
    if (source_index < -1 || (source_index >= 0 && static_cast<std::size_t>(source_index) >= source_count)) {
        return refuse("source_index " + std::to_string(source_index) + " is out of range");
    }
    dataset::Candidate candidate;
    candidate.id = view.id ? view.id : dataset::candidate_id(next_index_);
    std::size_t index = 0;
    if (!dataset::parse_candidate_id(candidate.id, index))
        return refuse("id '" + candidate.id + "' is not candidate_<n>");
    if (seen(index)) return refuse("id '" + candidate.id + "' was emitted twice");
    candidate.method_type = view.method_type;
    candidate.gripper_type = view.gripper_type;
    candidate.gripper_parameters = copy_array(view.gripper_parameters, view.gripper_parameter_count);
    candidate.dofs = copy_array(view.dofs, view.dof_count);
    candidate.parent_frame_id = view.parent_frame_id ? view.parent_frame_id : "";
    candidate.pose = geometry::from_abi(view.pose);
    const double norm = candidate.pose.orientation.norm();
    if (!candidate.pose.position.allFinite() || !candidate.pose.orientation.coeffs().allFinite() || norm == 0.0) {
        return refuse("the pose must be finite with a non-zero quaternion");
    }
    for (double value : candidate.gripper_parameters) {
        if (!std::isfinite(value)) return refuse("gripper parameters must be finite");
    }
    if (source_index >= 0) {
        const dataset::Candidate& source = (*sources_)[static_cast<std::size_t>(source_index)];
        candidate.extras = source.extras;
        candidate.source = source.source;
        if (view.extra_json != nullptr && !same_extras_as_source(view.extra_json, source_index)) {
            const auto extras = parse_json(view.extra_json);
            if (!extras || !extras->is_object())
                return refuse("extra_json must be a JSON object, nested at most 64 deep");
            candidate.extras = extras_from_json(*extras);
        }
    } else if (view.extra_json != nullptr && *view.extra_json != '\0' && std::strcmp(view.extra_json, "{}") != 0) {
        const auto extras = parse_json(view.extra_json);
        if (!extras || !extras->is_object()) return refuse("extra_json must be a JSON object, nested at most 64 deep");
        candidate.extras = extras_from_json(*extras);
    }
    remember(index);
    candidates_.push_back(std::move(candidate));
    if (keep_origins_) origins_.emplace_back(origin ? origin : "");
    source_indices_.push_back(source_index);
    return GRASP_OK;
}

}  // namespace grasp::plugins
