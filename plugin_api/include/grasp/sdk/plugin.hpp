// Header-only C++17 SDK for plugin authors: derive from one kind's base class, give it `metadata` (a Metadata) and a
// constructor taking (const Host&, const nlohmann::json& config), and export it with GRASP_EXPORT_PLUGINS.
// Every C entry point is wrapped here so that no exception ever crosses the boundary.
#ifndef GRASP_SDK_PLUGIN_HPP
#define GRASP_SDK_PLUGIN_HPP

#include <grasp/plugin_api.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace grasp::sdk {

// An error with the status it maps to at the boundary.
class Error : public std::runtime_error {
public:
    Error(grasp_status status, const std::string& message) : std::runtime_error(message), status_(status) {}
    grasp_status status() const noexcept { return status_; }

private:
    grasp_status status_;
};

// The error a plugin's constructor throws for a configuration it refuses; `message` starts with the key.
inline Error config_error(const std::string& message) { return Error(GRASP_ERROR_INVALID_CONFIG, message); }

inline void write_message(grasp_message* message, std::string_view text) noexcept {
    if (message == nullptr || message->data == nullptr || message->capacity == 0) return;
    std::size_t length = std::min<std::size_t>(text.size(), message->capacity - 1);
    // Never cut a UTF-8 sequence in half: back up over continuation bytes.
    while (length > 0 && length < text.size() && (static_cast<unsigned char>(text[length]) & 0xC0u) == 0x80u) {
        --length;
    }
    std::memcpy(message->data, text.data(), length);
    message->data[length] = '\0';
}

// Runs `body`, turning any exception into a status and a message.
template <class Body>
grasp_status guarded(grasp_message* error, Body&& body) noexcept {
    try {
        body();
        return GRASP_OK;
    } catch (const Error& e) {
        write_message(error, e.what());
        return e.status() == GRASP_OK ? GRASP_ERROR_INTERNAL : e.status();
    } catch (const std::exception& e) {
        write_message(error, std::string("unexpected exception: ") + e.what());
    } catch (...) {
        write_message(error, "unexpected exception of unknown type");
    }
    return GRASP_ERROR_INTERNAL;
}

// Typed access to a configuration object, with messages that name the key.
class Config {
public:
    explicit Config(const nlohmann::json& json) : json_(json) {}

    template <class T>
    T get(const std::string& key, const T& fallback) const {
        auto it = json_.find(key);
        if (it == json_.end()) return fallback;
        return convert<T>(key, *it);
    }

    // A key the schema gives a default for is always present (detail::create fills the defaults in): read it with
    // require, so that the default is written once.
    template <class T>
    T require(const std::string& key) const {
        auto it = json_.find(key);
        if (it == json_.end()) throw Error(GRASP_ERROR_INVALID_CONFIG, key + ": required key is missing");
        return convert<T>(key, *it);
    }

    const nlohmann::json& json() const { return json_; }

private:
    template <class T>
    static T convert(const std::string& key, const nlohmann::json& value) {
        try {
            return value.get<T>();
        } catch (const nlohmann::json::exception&) {
            throw Error(GRASP_ERROR_INVALID_CONFIG, key + ": has the wrong type (" + value.type_name() + ")");
        }
    }

    const nlohmann::json& json_;
};

// The host's services for one instance.
class Host {
public:
    explicit Host(const grasp_host* host) : host_(host) {}

    void log(int32_t level, const std::string& message) const { host_->log(host_, level, message.c_str()); }
    void debug(const std::string& message) const { log(GRASP_LOG_DEBUG, message); }
    void info(const std::string& message) const { log(GRASP_LOG_INFO, message); }
    void warn(const std::string& message) const { log(GRASP_LOG_WARN, message); }

    void progress(double fraction, const char* stage = nullptr) const {
        host_->report_progress(host_, fraction, stage);
    }
    bool cancelled() const { return host_->is_cancelled(host_) != 0; }
    void throw_if_cancelled() const {
        if (cancelled()) throw Error(GRASP_ERROR_CANCELLED, "cancelled by the host");
    }

    std::string resolve_path(const std::string& path) const {
        std::vector<char> buffer(256);
        uint32_t required = 0;
        for (int attempt = 0; attempt < 2; ++attempt) {
            grasp_status status = host_->resolve_path(host_, path.c_str(), buffer.data(),
                                                      static_cast<uint32_t>(buffer.size()), &required);
            if (status == GRASP_OK) return std::string(buffer.data());
            if (required <= buffer.size()) break;
            buffer.resize(required);
        }
        throw Error(GRASP_ERROR_IO, "cannot resolve path '" + path + "'");
    }

    void read_dataset(const std::string& path, const grasp_candidate_sink& sink) const {
        std::array<char, 1024> text{};
        grasp_message error{text.data(), static_cast<uint32_t>(text.size()), 0};
        grasp_status status = host_->read_dataset(host_, path.c_str(), &sink, &error);
        if (status != GRASP_OK) throw Error(status, text.data());
    }

    const grasp_host* raw() const { return host_; }

private:
    const grasp_host* host_;
};

// A strided, borrowed array of candidates.
class Candidates {
public:
    explicit Candidates(const grasp_candidate_array& array) : array_(array) {}
    std::size_t size() const { return static_cast<std::size_t>(array_.count); }
    const grasp_candidate& operator[](std::size_t i) const {
        return *reinterpret_cast<const grasp_candidate*>(reinterpret_cast<const unsigned char*>(array_.items) +
                                                         i * array_.stride);
    }

private:
    grasp_candidate_array array_;
};

// A borrowed mesh copied out of its strided view: xyz triplets and index triplets. Throws
// Error(GRASP_ERROR_INVALID_ARGUMENT) when it has no triangles or a triangle names a vertex it does not have.
struct MeshCopy {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles;
};

inline MeshCopy copy_mesh(const grasp_mesh_view* mesh) {
    if (mesh == nullptr || mesh->triangle_count == 0 || mesh->vertices == nullptr || mesh->triangles == nullptr) {
        throw Error(GRASP_ERROR_INVALID_ARGUMENT, "the object model has no triangles");
    }
    MeshCopy copy;
    copy.vertices.reserve(3 * mesh->vertex_count);
    for (uint64_t v = 0; v < mesh->vertex_count; ++v) {
        const auto* p = reinterpret_cast<const float*>(reinterpret_cast<const unsigned char*>(mesh->vertices) +
                                                       v * mesh->vertex_stride);
        copy.vertices.insert(copy.vertices.end(), p, p + 3);
    }
    copy.triangles.assign(mesh->triangles, mesh->triangles + 3 * mesh->triangle_count);
    for (const uint32_t index : copy.triangles) {
        if (index >= mesh->vertex_count) {
            throw Error(GRASP_ERROR_INVALID_ARGUMENT, "a triangle refers to vertex " + std::to_string(index) + " of " +
                                                          std::to_string(mesh->vertex_count));
        }
    }
    return copy;
}

// A synthesis request's gripper description as a JSON object (an empty one when the host gave none).
inline nlohmann::json gripper_description(const grasp_synthesis_request& request) {
    nlohmann::json json = nlohmann::json::parse(request.gripper_json ? request.gripper_json : "{}", nullptr, false);
    if (json.is_discarded()) throw Error(GRASP_ERROR_INVALID_ARGUMENT, "gripper: not valid JSON");
    return json.is_null() ? nlohmann::json::object() : json;
}

// The host's output sink; throws when the host refuses a candidate.
class CandidateSink {
public:
    explicit CandidateSink(const grasp_candidate_sink* sink) : sink_(sink) {}
    void emit(const grasp_candidate& candidate, int64_t source_index = -1, const char* origin = nullptr) const {
        grasp_status status = sink_->emit(sink_->host_data, &candidate, source_index, origin);
        if (status != GRASP_OK) throw Error(status, "the host refused a candidate");
    }

private:
    const grasp_candidate_sink* sink_;
};

// What a plugin class declares about itself, field by named field (a swapped vendor and version cannot compile):
//
//   static constexpr auto metadata = grasp::sdk::Metadata()
//                                        .id("com.example.scoring.top-down")
//                                        .name("top_down")
//                                        .vendor("Example Ltd")
//                                        .version("1.0.0")
//                                        .description("Prefers candidates approaching from above.")
//                                        .license("MIT")
//                                        .flags(GRASP_FLAG_THREAD_SAFE)
//                                        .config_schema(R"({"type": "object"})");
//
// A field left out is empty ("", flags 0); the schema's default accepts only an empty configuration. The
// conformance suite (grasp plugins check) says which fields a plugin must fill and how.
class Metadata {
public:
    struct Fields {
        const char* id = "";
        const char* name = "";
        const char* vendor = "";
        const char* version = "";
        const char* description = "";
        const char* license = "";
        const char* url = "";
        uint64_t flags = 0;
        const char* config_schema = R"({"type": "object", "properties": {}, "additionalProperties": false})";
    };

    constexpr Metadata id(const char* value) const { return with(&Fields::id, value); }
    constexpr Metadata name(const char* value) const { return with(&Fields::name, value); }
    constexpr Metadata vendor(const char* value) const { return with(&Fields::vendor, value); }
    constexpr Metadata version(const char* value) const { return with(&Fields::version, value); }
    constexpr Metadata description(const char* value) const { return with(&Fields::description, value); }
    constexpr Metadata license(const char* value) const { return with(&Fields::license, value); }
    constexpr Metadata url(const char* value) const { return with(&Fields::url, value); }
    constexpr Metadata config_schema(const char* value) const { return with(&Fields::config_schema, value); }
    constexpr Metadata flags(uint64_t value) const {
        Metadata copy = *this;
        copy.fields_.flags = value;
        return copy;
    }

    constexpr const Fields& fields() const { return fields_; }

private:
    constexpr Metadata with(const char* Fields::*field, const char* value) const {
        Metadata copy = *this;
        copy.fields_.*field = value;
        return copy;
    }

    Fields fields_;
};

// The four kinds' base classes. Each method may throw grasp::sdk::Error (or anything else) to fail the call.
class ScoringPlugin {
public:
    static constexpr uint32_t kind = GRASP_KIND_SCORING;
    virtual ~ScoringPlugin() = default;
    virtual void prepare(const grasp_scoring_context& /*context*/) {}
    virtual void score(const grasp_scoring_context& context, const Candidates& candidates,
                       grasp_scoring_output& output) = 0;
    virtual const char* describe_verdict(int32_t /*verdict*/) const { return nullptr; }
};

class PostprocessingPlugin {
public:
    static constexpr uint32_t kind = GRASP_KIND_POSTPROCESSING;
    virtual ~PostprocessingPlugin() = default;
    virtual void process(const grasp_dataset_view& input, const CandidateSink& output) = 0;
};

class LocalisationPlugin {
public:
    static constexpr uint32_t kind = GRASP_KIND_LOCALISATION;
    virtual ~LocalisationPlugin() = default;
    // Throws Error(GRASP_ERROR_NOT_READY, reason) when no pose can be had now.
    virtual void check_ready() = 0;
    virtual grasp_pose_result get_pose(const grasp_pose_request& request) = 0;
};

class SynthesisPlugin {
public:
    static constexpr uint32_t kind = GRASP_KIND_SYNTHESIS;
    virtual ~SynthesisPlugin() = default;
    virtual void synthesize(const grasp_synthesis_request& request, const CandidateSink& output) = 0;
};

namespace detail {

template <class T>
struct Instance {
    grasp_plugin raw{};
    Host host;
    std::unique_ptr<T> object;
};

template <class T>
T& object_of(const grasp_plugin* plugin) {
    return *static_cast<Instance<T>*>(plugin->plugin_data)->object;
}

template <class T>
const void* interface_for(const char* interface_id) {
    if constexpr (std::is_base_of_v<ScoringPlugin, T>) {
        static const grasp_scoring_interface table{
            [](grasp_plugin* p, const grasp_scoring_context* c, grasp_message* e) {
                return guarded(e, [&] { object_of<T>(p).prepare(*c); });
            },
            [](grasp_plugin* p, const grasp_scoring_context* c, const grasp_candidate_array* a, grasp_scoring_output* o,
               grasp_message* e) {
                return guarded(e, [&] {
                    if (c == nullptr || a == nullptr || o == nullptr || o->count != a->count)
                        throw Error(GRASP_ERROR_INVALID_ARGUMENT, "score: NULL argument or count mismatch");
                    object_of<T>(p).score(*c, Candidates(*a), *o);
                });
            },
            [](const grasp_plugin* p, int32_t verdict) noexcept -> const char* {
                try {
                    return object_of<T>(p).describe_verdict(verdict);
                } catch (...) {
                    return nullptr;
                }
            }};
        if (std::strcmp(interface_id, GRASP_SCORING_INTERFACE_ID) == 0) return &table;
    } else if constexpr (std::is_base_of_v<PostprocessingPlugin, T>) {
        static const grasp_postprocessing_interface table{
            [](grasp_plugin* p, const grasp_dataset_view* in, const grasp_candidate_sink* out, grasp_message* e) {
                return guarded(e, [&] {
                    if (in == nullptr || out == nullptr) throw Error(GRASP_ERROR_INVALID_ARGUMENT, "NULL argument");
                    object_of<T>(p).process(*in, CandidateSink(out));
                });
            }};
        if (std::strcmp(interface_id, GRASP_POSTPROCESSING_INTERFACE_ID) == 0) return &table;
    } else if constexpr (std::is_base_of_v<LocalisationPlugin, T>) {
        static const grasp_localisation_interface table{
            [](grasp_plugin* p, grasp_message* e) { return guarded(e, [&] { object_of<T>(p).check_ready(); }); },
            [](grasp_plugin* p, const grasp_pose_request* r, grasp_pose_result* out, grasp_message* e) {
                return guarded(e, [&] {
                    if (r == nullptr || out == nullptr) throw Error(GRASP_ERROR_INVALID_ARGUMENT, "NULL argument");
                    grasp_pose_result result = object_of<T>(p).get_pose(*r);
                    result.struct_size = sizeof(grasp_pose_result);
                    *out = result;
                });
            }};
        if (std::strcmp(interface_id, GRASP_LOCALISATION_INTERFACE_ID) == 0) return &table;
    } else if constexpr (std::is_base_of_v<SynthesisPlugin, T>) {
        static const grasp_synthesis_interface table{
            [](grasp_plugin* p, const grasp_synthesis_request* r, const grasp_candidate_sink* out, grasp_message* e) {
                return guarded(e, [&] {
                    if (r == nullptr || out == nullptr) throw Error(GRASP_ERROR_INVALID_ARGUMENT, "NULL argument");
                    object_of<T>(p).synthesize(*r, CandidateSink(out));
                });
            }};
        if (std::strcmp(interface_id, GRASP_SYNTHESIS_INTERFACE_ID) == 0) return &table;
    }
    return nullptr;
}

template <class T>
grasp_plugin_descriptor make_descriptor() {
    const Metadata::Fields& m = T::metadata.fields();
    return grasp_plugin_descriptor{sizeof(grasp_plugin_descriptor),
                                   T::kind,
                                   m.flags,
                                   m.id,
                                   m.name,
                                   m.vendor,
                                   m.version,
                                   m.description,
                                   m.license,
                                   m.url,
                                   m.config_schema};
}

template <class T>
grasp_status create(const grasp_plugin_descriptor* descriptor, const grasp_host* host, const char* config_json,
                    grasp_plugin** out, grasp_message* error) {
    return guarded(error, [&] {
        nlohmann::json config;
        try {
            config = nlohmann::json::parse(config_json == nullptr ? "{}" : config_json);
        } catch (const nlohmann::json::parse_error& e) {
            throw Error(GRASP_ERROR_INVALID_CONFIG, std::string("configuration is not valid JSON: ") + e.what());
        }
        if (!config.is_object()) throw Error(GRASP_ERROR_INVALID_CONFIG, "configuration must be a JSON object");
        // The schema's defaults for the keys the configuration leaves out: a default is written once, in the
        // schema, and the plugin reads it with Config::require.
        const nlohmann::json schema = nlohmann::json::parse(descriptor->config_schema, nullptr, false);
        if (schema.is_object() && schema.contains("properties") && schema["properties"].is_object()) {
            for (const auto& [key, property] : schema["properties"].items()) {
                if (property.is_object() && property.contains("default") && !config.contains(key)) {
                    config[key] = property["default"];
                }
            }
        }
        auto instance = std::make_unique<Instance<T>>(Instance<T>{{}, Host(host), nullptr});
        instance->object = std::make_unique<T>(instance->host, config);
        instance->raw.struct_size = sizeof(grasp_plugin);
        instance->raw.descriptor = descriptor;
        instance->raw.plugin_data = instance.get();
        instance->raw.destroy = [](grasp_plugin* p) { delete static_cast<Instance<T>*>(p->plugin_data); };
        instance->raw.get_interface = [](const grasp_plugin*, const char* id) -> const void* {
            return id == nullptr ? nullptr : interface_for<T>(id);
        };
        *out = &instance.release()->raw;
    });
}

}  // namespace detail

// The entry, factory and descriptors of a library holding `Plugins...`.
template <class... Plugins>
class Library {
public:
    static const grasp_plugin_entry_t* entry() {
        static const grasp_plugin_entry_t value{GRASP_ABI_VERSION_INIT, sizeof(grasp_plugin_entry_t), &init, &deinit,
                                                &get_factory};
        return &value;
    }

private:
    static constexpr std::size_t count = sizeof...(Plugins);
    using Creator = grasp_status (*)(const grasp_plugin_descriptor*, const grasp_host*, const char*, grasp_plugin**,
                                     grasp_message*);

    static const std::array<grasp_plugin_descriptor, count>& descriptors() {
        static const std::array<grasp_plugin_descriptor, count> value{detail::make_descriptor<Plugins>()...};
        return value;
    }

    static std::atomic<int>& references() {
        static std::atomic<int> value{0};
        return value;
    }
    static int32_t init() {
        references().fetch_add(1);
        return 1;
    }
    static void deinit() { references().fetch_sub(1); }

    static const void* get_factory(const char* factory_id) {
        static const grasp_plugin_factory factory{&plugin_count, &get_descriptor, &create};
        if (factory_id == nullptr || std::strcmp(factory_id, GRASP_PLUGIN_FACTORY_ID) != 0) return nullptr;
        return &factory;
    }
    static uint32_t plugin_count(const grasp_plugin_factory*) { return static_cast<uint32_t>(count); }
    static const grasp_plugin_descriptor* get_descriptor(const grasp_plugin_factory*, uint32_t index) {
        return index < count ? &descriptors()[index] : nullptr;
    }
    static grasp_status create(const grasp_plugin_factory*, const char* plugin_id, const grasp_host* host,
                               const char* config_json, grasp_plugin** out, grasp_message* error) {
        static constexpr std::array<Creator, count> creators{&detail::create<Plugins>...};
        if (out == nullptr) return GRASP_ERROR_INVALID_ARGUMENT;
        *out = nullptr;
        if (plugin_id == nullptr || host == nullptr) {
            write_message(error, "create: plugin id and host are required");
            return GRASP_ERROR_INVALID_ARGUMENT;
        }
        for (std::size_t i = 0; i < count; ++i) {
            if (std::strcmp(descriptors()[i].id, plugin_id) == 0)
                return creators[i](&descriptors()[i], host, config_json, out, error);
        }
        write_message(error, std::string("no plugin with id '") + plugin_id + "' in this library");
        return GRASP_ERROR_INVALID_ARGUMENT;
    }
};

}  // namespace grasp::sdk

// Exports the library entry for the listed plugin classes. Use once per library, at namespace scope.
#define GRASP_EXPORT_PLUGINS(...)                                                         \
    extern "C" GRASP_PLUGIN_EXPORT const grasp_plugin_entry_t* grasp_plugin_entry(void) { \
        return ::grasp::sdk::Library<__VA_ARGS__>::entry();                               \
    }

#endif
