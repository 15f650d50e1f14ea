// Helpers for synthesis plugins (C++17, Eigen): the loop every sampling planner has (SamplingSynthesisPlugin), the
// candidates it emits (CandidateDraft), a reader for gripper descriptions whose errors name the key, and the TCP
// frame about an approach axis. Header-only, like the rest of the SDK; Eigen stays inside the plugin (only the C
// views cross the boundary), so the plugin's Eigen need not be the host's.
#pragma once

#include <grasp/sdk/plugin.hpp>
#include <grasp/sdk/registry.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace grasp::sdk {

// A rotation whose z (the TCP's approach) is `axis` and whose x is turned `angle` radians about it from a reference
// fixed by the axis alone (world x, or world y when the axis is close to x), so equal angles give equal turns.
inline Eigen::Matrix3d frame_about_axis(const Eigen::Vector3d& axis, double angle) {
    const Eigen::Vector3d z = axis.normalized();
    const Eigen::Vector3d helper = std::abs(z.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
    const Eigen::Vector3d x0 = (helper - helper.dot(z) * z).normalized();
    const Eigen::Vector3d x = Eigen::AngleAxisd(angle, z) * x0;
    Eigen::Matrix3d frame;
    frame.col(0) = x;
    frame.col(1) = z.cross(x);
    frame.col(2) = z;
    return frame;
}

// A gripper description (configs/grippers/*.yaml, handed to synthesis plugins as JSON) read key by key. Every
// refusal throws std::invalid_argument("<key path>: <problem>"), with nested keys as "finger/length_m", so a sampler
// library can use it without the plugin ABI; SamplingSynthesisPlugin reports it as the request's gripper error.
class GripperDescription {
public:
    // `what` names the description in errors ("a parallel-jaw gripper"); a key outside `known` is refused.
    GripperDescription(const nlohmann::json& json, const std::string& what, std::initializer_list<const char*> known) :
        GripperDescription(json, what, known, "") {}

    bool contains(const char* key) const { return json_.contains(key); }
    const nlohmann::json& json() const { return json_; }

    double positive(const char* key, double fallback) const { return number(key, fallback, false); }
    double non_negative(const char* key, double fallback) const { return number(key, fallback, true); }

    std::string text(const char* key, const std::string& fallback) const {
        if (!contains(key)) return fallback;
        if (!json_.at(key).is_string()) refuse(key, "expected text");
        return json_.at(key).get<std::string>();
    }

    // A registry number (gripper/type and the like) that must be one of `allowed`.
    int32_t registry_number(const char* key, int32_t fallback, std::initializer_list<registry::Entry> allowed) const {
        if (!contains(key)) return fallback;
        const nlohmann::json& value = json_.at(key);
        if (value.is_number_integer()) {
            for (const registry::Entry& entry : allowed) {
                if (value.get<int64_t>() == entry.number) return entry.number;
            }
        }
        std::string choices;
        for (const registry::Entry& entry : allowed) {
            choices += (choices.empty() ? "" : " or ") + std::to_string(entry.number) + " (" + entry.name + ")";
        }
        refuse(key, "expected " + choices);
    }

    // A nested mapping (an empty one when absent); its errors name "<key>/<nested key>".
    GripperDescription section(const char* key, std::initializer_list<const char*> known) const {
        static const nlohmann::json empty = nlohmann::json::object();
        return GripperDescription(contains(key) ? json_.at(key) : empty, what_, known, path(key) + "/");
    }

    [[noreturn]] void refuse(const char* key, const std::string& problem) const {
        throw std::invalid_argument(path(key) + ": " + problem);
    }

private:
    GripperDescription(const nlohmann::json& json, const std::string& what, std::initializer_list<const char*> known,
                       std::string prefix) :
        json_(json), what_(what), prefix_(std::move(prefix)) {
        if (!json_.is_object()) {
            if (prefix_.empty()) throw std::invalid_argument("the gripper description must be a mapping");
            throw std::invalid_argument(prefix_.substr(0, prefix_.size() - 1) + ": expected a mapping");
        }
        for (const auto& item : json_.items()) {
            const bool is_known =
                std::any_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; });
            if (!is_known) throw std::invalid_argument(prefix_ + item.key() + ": not " + what_ + " key");
        }
    }

    std::string path(const char* key) const { return prefix_ + key; }

    double number(const char* key, double fallback, bool zero_allowed) const {
        if (!contains(key)) return fallback;
        const nlohmann::json& value = json_.at(key);
        const double x = value.is_number() ? value.get<double>() : std::nan("");
        if (!std::isfinite(x) || x < 0.0 || (!zero_allowed && x == 0.0)) {
            refuse(key, std::string("expected a ") + (zero_allowed ? "non-negative" : "positive") + " number");
        }
        return x;
    }

    const nlohmann::json& json_;
    std::string what_;
    std::string prefix_;
};

// A candidate under construction, owning what the C view borrows. Keep one and refill it per candidate: its
// arrays keep their capacity, so emitting allocates nothing after the first.
struct CandidateDraft {
    int32_t method_type = registry::method::manual;
    int32_t gripper_type = registry::gripper::generic;
    std::string parent_frame;  // "" is the object's frame
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    std::vector<double> gripper_parameters;
    std::vector<double> dofs;
    std::string extra_json;  // further keys as a JSON object; "" for none

    grasp_candidate view() const {
        grasp_candidate candidate{};
        candidate.struct_size = sizeof(grasp_candidate);
        candidate.method_type = method_type;
        candidate.gripper_type = gripper_type;
        candidate.parent_frame_id = parent_frame.c_str();
        candidate.pose = {{position.x(), position.y(), position.z()},
                          {orientation.x(), orientation.y(), orientation.z(), orientation.w()}};
        candidate.gripper_parameters = gripper_parameters.empty() ? nullptr : gripper_parameters.data();
        candidate.gripper_parameter_count = gripper_parameters.size();
        candidate.dofs = dofs.empty() ? nullptr : dofs.data();
        candidate.dof_count = dofs.size();
        candidate.extra_json = extra_json.empty() ? nullptr : extra_json.c_str();
        return candidate;
    }
};

// Where a request's sampler puts its candidates: it passes them to the host until the request has as many as it
// asked for, and drops the rest.
class CandidateEmitter {
public:
    CandidateEmitter(const CandidateSink& sink, uint64_t wanted) : sink_(sink), wanted_(wanted) {}

    void emit(const CandidateDraft& draft) {
        if (emitted_ == wanted_) return;
        sink_.emit(draft.view());
        ++emitted_;
    }
    bool wants_more() const { return emitted_ < wanted_; }
    uint64_t emitted() const { return emitted_; }
    uint64_t wanted() const { return wanted_; }

private:
    const CandidateSink& sink_;
    uint64_t wanted_;
    uint64_t emitted_ = 0;
};

// The shape of a sampling planner (antipodal, suction and surface_sampler; an eigengrasp planner the same way): per
// request a sampler is set up from the object and the gripper description, then samples are drawn until the request
// has its candidates or the budget (max_samples_per_candidate per candidate asked for) is spent. Cancellation and
// progress are checked every 32 samples; the host hears a summary, and a warning when fewer than asked were found.
// Subclasses give the set-up (start) and one sample (RequestSampler::sample).
//
// Configuration keys it reads: method_type (a registry number), default_max_candidates (when the request gives no
// count) and, where the loop has a budget, max_samples_per_candidate.
class SamplingSynthesisPlugin : public SynthesisPlugin {
public:
    // One request's sampler.
    class RequestSampler {
    public:
        virtual ~RequestSampler() = default;
        // Draws one sample and emits its candidates (none, one or several) at or above `min_quality`.
        virtual void sample(std::mt19937_64& random, double min_quality, CandidateEmitter& output) = 0;
        // Appended to the summary line the host logs ("; the vacuum holds 9.8 N").
        virtual std::string summary() const { return {}; }
    };

    struct Loop {
        const char* stage;  // the progress stage's name ("sampling seals")
        // Samples allowed per candidate asked for before giving up (the default of max_samples_per_candidate);
        // 0: no budget and no such key, for samplers whose every sample gives a candidate.
        uint64_t default_samples_per_candidate;
        const char* shortfall;  // why a budget can run out ("the cup seals or holds in few places")
    };

    void synthesize(const grasp_synthesis_request& request, const CandidateSink& output) final {
        host_.throw_if_cancelled();
        const std::unique_ptr<RequestSampler> sampler = start_reporting_gripper_errors(request);
        CandidateEmitter emitter(output, request.max_candidates ? request.max_candidates : default_max_candidates_);
        const uint64_t budget = samples_per_candidate_ == 0 ? UINT64_MAX : emitter.wanted() * samples_per_candidate_;
        std::mt19937_64 random(request.seed);
        uint64_t samples = 0;
        for (; samples < budget && emitter.wants_more(); ++samples) {
            if (samples % 32 == 0) {
                host_.throw_if_cancelled();
                host_.progress(static_cast<double>(emitter.emitted()) / static_cast<double>(emitter.wanted()),
                               loop_.stage);
            }
            sampler->sample(random, request.min_quality, emitter);
        }
        host_.progress(1.0, loop_.stage);
        char counts[96];
        std::snprintf(counts, sizeof counts, "%llu candidates from %llu samples",
                      static_cast<unsigned long long>(emitter.emitted()), static_cast<unsigned long long>(samples));
        host_.info(counts + sampler->summary());
        if (emitter.wants_more()) {
            host_.warn("stopped after " + std::to_string(samples) + " samples (max_samples_per_candidate " +
                       std::to_string(samples_per_candidate_) + "): " + loop_.shortfall);
        }
    }

protected:
    SamplingSynthesisPlugin(const Host& host, const nlohmann::json& json, int32_t default_method_type, Loop loop) :
        host_(host), loop_(loop) {
        const Config config(json);
        method_type_ = config.get<int32_t>("method_type", default_method_type);
        default_max_candidates_ = config.get<uint64_t>("default_max_candidates", 100);
        samples_per_candidate_ =
            loop.default_samples_per_candidate == 0
                ? 0
                : config.get<uint64_t>("max_samples_per_candidate", loop.default_samples_per_candidate);
        if (method_type_ < 0) throw Error(GRASP_ERROR_INVALID_CONFIG, "method_type: a registry number (>= 0)");
        if (default_max_candidates_ < 1)
            throw Error(GRASP_ERROR_INVALID_CONFIG, "default_max_candidates: must be at least 1");
        if (loop.default_samples_per_candidate != 0 && samples_per_candidate_ < 1) {
            throw Error(GRASP_ERROR_INVALID_CONFIG, "max_samples_per_candidate: must be at least 1");
        }
    }

    // The request's sampler, from its object model and gripper description (read_gripper). A std::invalid_argument
    // it throws (an object the sampler cannot use) is the request's fault: GRASP_ERROR_INVALID_ARGUMENT.
    virtual std::unique_ptr<RequestSampler> start(const grasp_synthesis_request& request) = 0;

    // The request's gripper description read by `read` (a function of the JSON that throws std::invalid_argument
    // naming the key); its refusal reaches the host as "gripper: <key>: <problem>".
    template <class Read>
    static auto read_gripper(const grasp_synthesis_request& request, Read&& read) {
        const nlohmann::json description = gripper_description(request);
        try {
            return read(description);
        } catch (const std::invalid_argument& e) {
            throw Error(GRASP_ERROR_INVALID_ARGUMENT, std::string("gripper: ") + e.what());
        }
    }

    const Host& host() const { return host_; }
    int32_t method_type() const { return method_type_; }

private:
    std::unique_ptr<RequestSampler> start_reporting_gripper_errors(const grasp_synthesis_request& request) {
        try {
            return start(request);
        } catch (const std::invalid_argument& e) {
            throw Error(GRASP_ERROR_INVALID_ARGUMENT, e.what());
        }
    }

    Host host_;
    Loop loop_;
    int32_t method_type_ = 0;
    uint64_t default_max_candidates_ = 100;
    uint64_t samples_per_candidate_ = 0;
};

}  // namespace grasp::sdk
