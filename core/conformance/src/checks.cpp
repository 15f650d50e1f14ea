#include <grasp/conformance/checks.hpp>

#include <grasp/config/json_schema.hpp>
#include <grasp/dataset/candidate.hpp>
#include <grasp/plugins/candidate_views.hpp>
#include <grasp/plugins/instance.hpp>

#include <nlohmann/json.hpp>

#include <dlfcn.h>
#include <unistd.h>
#include <elf.h>
#include <malloc.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <random>
#include <regex>
#include <set>
#include <thread>

namespace grasp::conformance {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using plugins::PluginInstance;
using plugins::PluginLibrary;

// A failed expectation: the check stops with this reason.
struct Failure {
    std::string reason;
};

void expect(bool condition, const std::string& reason) {
    if (!condition) throw Failure{reason};
}

struct NotApplicable {
    std::string reason;
};

// ---------------------------------------------------------------------------------------------------------------
// Synthetic inputs, seeded so a failure reproduces.

std::vector<dataset::Candidate> random_candidates(std::size_t count, uint32_t seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> position(-0.1, 0.1);
    std::normal_distribution<double> gaussian(0.0, 1.0);
    std::vector<dataset::Candidate> candidates(count);
    for (std::size_t i = 0; i < count; ++i) {
        dataset::Candidate& c = candidates[i];
        c.id = dataset::candidate_id(i);
        c.method_type = 5;
        c.gripper_type = 1;
        c.gripper_parameters = {125, 0.085, 0.14, 0.11, 0.14, 3};
        c.dofs = {0.05};
        c.pose.position = {position(random), position(random), position(random)};
        c.pose.orientation =
            Eigen::Quaterniond(gaussian(random), gaussian(random), gaussian(random), gaussian(random)).normalized();
    }
    return candidates;
}

struct Cube {
    std::vector<float> vertices;
    std::vector<uint32_t> triangles;
    grasp_mesh_view view() const {
        return {vertices.data(), vertices.size() / 3, 3 * sizeof(float), triangles.data(), triangles.size() / 3, "",
                "conformance-cube"};
    }
};

// A 5 cm cube centred on the object origin, outward-facing triangles.
Cube cube_mesh() {
    const float h = 0.025f;
    Cube cube;
    for (int i = 0; i < 8; ++i) {
        cube.vertices.insert(cube.vertices.end(), {(i & 1) ? h : -h, (i & 2) ? h : -h, (i & 4) ? h : -h});
    }
    cube.triangles = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                      2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return cube;
}

struct Scene {
    std::vector<float> points;
    grasp_point_cloud_view cloud{};
    Cube model = cube_mesh();
    grasp_mesh_view model_view{};
    std::vector<grasp_named_pose> frames;
    grasp_scoring_context context{};

    Scene() {
        std::mt19937 random(11);
        std::uniform_real_distribution<float> coordinate(-0.5f, 0.5f);
        for (int i = 0; i < 3000; ++i) points.push_back(coordinate(random));
        cloud = {points.data(), points.size() / 3, 3 * sizeof(float), nullptr, 0, ""};
        model_view = model.view();
        frames.push_back({"picking_box_center", "", {{0.5, 0.0, 0.0}, {0, 0, 0, 1}}});
        frames.push_back({"base_link", "", {{0.0, 0.0, 0.0}, {0, 0, 0, 1}}});
        context.struct_size = sizeof(grasp_scoring_context);
        context.object_in_world = {{0.5, 0.0, 0.02}, {0, 0, 0, 1}};
        context.tcp_in_world = {{0.3, 0.2, 0.4}, {1, 0, 0, 0}};  // pointing down
        context.frames = frames.data();
        context.frame_count = frames.size();
        context.scene_cloud = &cloud;
        context.object_model = &model_view;
    }
};

// ---------------------------------------------------------------------------------------------------------------
// Loading helpers.

struct Loaded {
    std::shared_ptr<PluginLibrary> library;
    std::vector<const grasp_plugin_descriptor*> descriptors;
};

Loaded load(const fs::path& path) {
    Loaded loaded;
    loaded.library = PluginLibrary::open(path);
    loaded.descriptors = loaded.library->descriptors();
    expect(!loaded.descriptors.empty(), "the factory lists no plugin");
    return loaded;
}

json default_config(const grasp_plugin_descriptor& d) {
    return config::sample_config_of(json::parse(d.config_schema ? d.config_schema : "{}", nullptr, false));
}

std::unique_ptr<PluginInstance> create_default(const Loaded& loaded, const grasp_plugin_descriptor& d,
                                               plugins::HostOptions options = {}) {
    try {
        return std::make_unique<PluginInstance>(loaded.library, d.id, default_config(d), std::move(options));
    } catch (const plugins::PluginError& e) {
        throw Failure{std::string("cannot create '") + d.id + "' with its schema's defaults: " + e.what()};
    }
}

struct RawCreate {
    grasp_status status = GRASP_OK;
    grasp_plugin* plugin = nullptr;
    std::string message;
};

RawCreate raw_create(const Loaded& loaded, const char* id, const char* config_json, const grasp_host* host) {
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    RawCreate result;
    const grasp_plugin_factory& factory = loaded.library->factory();
    result.status = factory.create(&factory, id, host, config_json, &result.plugin, &message);
    result.message = text.data();
    return result;
}

std::string plugin_label(const grasp_plugin_descriptor& d) { return std::string("'") + (d.id ? d.id : "?") + "'"; }

// ---------------------------------------------------------------------------------------------------------------
// Library checks.

std::string library_loads(const fs::path& path) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* error = ::dlerror();
        throw Failure{std::string("dlopen(RTLD_NOW) failed: ") + (error ? error : "unknown reason")};
    }
    ::dlclose(handle);
    return "loads with RTLD_NOW | RTLD_LOCAL";
}

// The defined, global dynamic symbols of an ELF64 shared object.
std::vector<std::string> exported_symbols(const fs::path& path) {
    std::ifstream file(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    expect(bytes.size() >= sizeof(Elf64_Ehdr) && std::memcmp(bytes.data(), ELFMAG, SELFMAG) == 0 &&
               bytes[EI_CLASS] == ELFCLASS64,
           "not an ELF64 file");
    auto read = [&](std::size_t offset, auto& out) {
        expect(offset + sizeof(out) <= bytes.size(), "truncated ELF file");
        std::memcpy(&out, bytes.data() + offset, sizeof(out));
    };
    Elf64_Ehdr header;
    read(0, header);
    std::vector<Elf64_Shdr> sections(header.e_shnum);
    for (std::size_t i = 0; i < sections.size(); ++i) read(header.e_shoff + i * sizeof(Elf64_Shdr), sections[i]);
    std::vector<std::string> names;
    for (const Elf64_Shdr& section : sections) {
        if (section.sh_type != SHT_DYNSYM || section.sh_link >= sections.size()) continue;
        const Elf64_Shdr& strings = sections[section.sh_link];
        for (std::size_t offset = 0; offset + sizeof(Elf64_Sym) <= section.sh_size; offset += sizeof(Elf64_Sym)) {
            Elf64_Sym symbol;
            read(section.sh_offset + offset, symbol);
            const unsigned binding = ELF64_ST_BIND(symbol.st_info);
            if (symbol.st_shndx == SHN_UNDEF || (binding != STB_GLOBAL && binding != STB_WEAK)) continue;
            expect(strings.sh_offset + symbol.st_name < bytes.size(), "bad symbol name offset");
            names.emplace_back(bytes.data() + strings.sh_offset + symbol.st_name);
        }
    }
    return names;
}

std::string library_exports_only_entry(const fs::path& path) {
    static const std::set<std::string> linker_symbols{"_init", "_fini", "_edata", "_end", "__bss_start"};
    std::vector<std::string> extra;
    bool has_entry = false;
    for (const std::string& name : exported_symbols(path)) {
        if (name == GRASP_PLUGIN_ENTRY_SYMBOL) has_entry = true;
        else if (!linker_symbols.count(name)) extra.push_back(name);
    }
    expect(has_entry, "does not export " GRASP_PLUGIN_ENTRY_SYMBOL);
    if (!extra.empty()) {
        std::string list;
        for (std::size_t i = 0; i < extra.size() && i < 5; ++i) list += (i ? ", " : "") + extra[i];
        throw Failure{"exports " + std::to_string(extra.size()) + " symbol(s) besides " GRASP_PLUGIN_ENTRY_SYMBOL
                      " (" + list + (extra.size() > 5 ? ", ..." : "") +
                      "): build with hidden visibility and the version script (grasp_add_plugin does both)"};
    }
    return "exports " GRASP_PLUGIN_ENTRY_SYMBOL " only";
}

struct RawLibrary {
    void* handle = nullptr;
    RawLibrary(const fs::path& path) : handle(::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL)) {
        expect(handle != nullptr, "does not load");
    }
    ~RawLibrary() { ::dlclose(handle); }
    grasp_plugin_entry_fn entry() const {
        return reinterpret_cast<grasp_plugin_entry_fn>(::dlsym(handle, GRASP_PLUGIN_ENTRY_SYMBOL));
    }
};

std::string entry_symbol(const fs::path& path) {
    expect(RawLibrary(path).entry() != nullptr, "has no symbol " GRASP_PLUGIN_ENTRY_SYMBOL);
    return GRASP_PLUGIN_ENTRY_SYMBOL " is present";
}

std::string entry_version(const fs::path& path) {
    RawLibrary library(path);
    const grasp_plugin_entry_t* entry = library.entry()();
    expect(entry != nullptr, GRASP_PLUGIN_ENTRY_SYMBOL "() returned NULL");
    const grasp_abi_version host = GRASP_ABI_VERSION_INIT;
    expect(grasp_abi_is_compatible(host, entry->abi_version),
           "built for ABI " + plugins::format_version(entry->abi_version) + ", the host speaks " +
               plugins::format_version(host) + " (major must match, minor must not be newer)");
    expect(entry->struct_size >= sizeof(grasp_plugin_entry_t), "entry struct_size is smaller than ABI 1.0's");
    return "ABI " + plugins::format_version(entry->abi_version);
}

std::string entry_factory(const fs::path& path) {
    RawLibrary library(path);
    const grasp_plugin_entry_t* entry = library.entry()();
    expect(entry->init && entry->deinit && entry->get_factory, "the entry has a NULL function");
    expect(entry->init() != 0, "init() failed");
    expect(entry->init() != 0, "a second init() failed (init must be reference-counted)");
    const void* factory = entry->get_factory(GRASP_PLUGIN_FACTORY_ID);
    const void* unknown = entry->get_factory("org.example.no-such-factory/1");
    const void* trailing = entry->get_factory(GRASP_PLUGIN_FACTORY_ID "x");
    entry->deinit();
    entry->deinit();
    expect(factory != nullptr, "get_factory(" GRASP_PLUGIN_FACTORY_ID ") returned NULL");
    expect(unknown == nullptr, "get_factory of an unknown id did not return NULL");
    expect(trailing == nullptr, "get_factory of the factory id with trailing garbage did not return NULL");
    const auto* f = static_cast<const grasp_plugin_factory*>(factory);
    expect(f->plugin_count && f->get_descriptor && f->create, "the factory has a NULL function");
    return "init/deinit pair up; the factory is found and unknown ids are refused";
}

// ---------------------------------------------------------------------------------------------------------------
// Descriptor checks.

bool is_semver(const std::string& text) {
    static const std::regex semver(R"(^(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)(-[0-9A-Za-z.-]+)?(\+[0-9A-Za-z.-]+)?$)");
    return std::regex_match(text, semver);
}

bool is_reverse_dns(const std::string& text) {
    static const std::regex id(R"(^[a-z][a-z0-9_-]*(\.[a-z0-9][a-z0-9_-]*)+$)");
    return std::regex_match(text, id);
}

std::string descriptor_fields(const fs::path& path) {
    const Loaded loaded = load(path);
    const grasp_plugin_factory& factory = loaded.library->factory();
    const uint32_t count = factory.plugin_count(&factory);
    expect(factory.get_descriptor(&factory, count) == nullptr, "get_descriptor(count) is not NULL");
    expect(loaded.descriptors.size() == count, "get_descriptor returned NULL inside [0, count)");
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        auto text = [&](const char* value, const char* field, bool may_be_empty = false) {
            expect(value != nullptr, plugin_label(*d) + ": " + field + " is NULL");
            expect(may_be_empty || *value != '\0', plugin_label(*d) + ": " + field + " is empty");
            return std::string(value);
        };
        expect(d->struct_size >= sizeof(grasp_plugin_descriptor), "a descriptor's struct_size is too small");
        const std::string id = text(d->id, "id");
        expect(is_reverse_dns(id), "'" + id + "': the id must be reverse-DNS, lower case (org.example.kind.name)");
        text(d->name, "name");
        text(d->vendor, "vendor");
        expect(is_semver(text(d->version, "version")), plugin_label(*d) + ": version is not semver");
        text(d->description, "description");
        text(d->license, "license");
        text(d->url, "url", true);
        text(d->config_schema, "config_schema");
        expect(d->kind >= GRASP_KIND_LOCALISATION && d->kind <= GRASP_KIND_SCORING,
               plugin_label(*d) + ": kind " + std::to_string(d->kind) + " is not one of the four kinds");
        const uint64_t known_flags =
            GRASP_FLAG_THREAD_SAFE | GRASP_FLAG_DETERMINISTIC | GRASP_FLAG_EXPENSIVE | GRASP_FLAG_LOADER;
        expect((d->flags & ~known_flags) == 0, plugin_label(*d) + ": unknown flag bits set");
    }
    return std::to_string(count) + " plugin(s) with complete descriptors";
}

std::string descriptor_unique_ids(const fs::path& path) {
    const Loaded loaded = load(path);
    std::set<std::string> ids;
    std::map<std::string, std::string> names;  // "kind/name" must be unique too: configs refer to plugins by it
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        expect(ids.insert(d->id).second, std::string("the id '") + d->id + "' appears twice");
        const std::string name = std::string(grasp_kind_name(d->kind)) + "/" + d->name;
        expect(names.emplace(name, d->id).second, "the " + name + " plugin appears twice");
    }
    return "ids and names are unique";
}

std::string descriptor_config_schema(const fs::path& path) {
    const Loaded loaded = load(path);
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        const json schema = json::parse(d->config_schema, nullptr, false);
        expect(!schema.is_discarded(), plugin_label(*d) + ": config_schema is not valid JSON");
        expect(schema.is_object() && schema.value("type", "") == "object",
               plugin_label(*d) + ": config_schema must describe an object (\"type\": \"object\")");
        const std::vector<std::string> problems = config::check_schema(schema);
        expect(problems.empty(), plugin_label(*d) + ": config_schema: " + (problems.empty() ? "" : problems.front()));
        const auto violations = config::validate(config::sample_config_of(schema), schema);
        expect(violations.empty(), plugin_label(*d) + ": the schema's defaults (and examples) do not satisfy it: " +
                                       (violations.empty() ? "" : violations.front().pointer + " " +
                                                                      violations.front().message));
    }
    return "every schema is a usable JSON Schema whose defaults satisfy it";
}

// ---------------------------------------------------------------------------------------------------------------
// Lifecycle and configuration checks.

const char* interface_id_of(uint32_t kind) {
    switch (kind) {
    case GRASP_KIND_LOCALISATION: return GRASP_LOCALISATION_INTERFACE_ID;
    case GRASP_KIND_SYNTHESIS: return GRASP_SYNTHESIS_INTERFACE_ID;
    case GRASP_KIND_POSTPROCESSING: return GRASP_POSTPROCESSING_INTERFACE_ID;
    default: return GRASP_SCORING_INTERFACE_ID;
    }
}

std::string lifecycle_create_destroy(const fs::path& path) {
    const Loaded loaded = load(path);
    const std::array<const char*, 4> kinds{GRASP_LOCALISATION_INTERFACE_ID, GRASP_SYNTHESIS_INTERFACE_ID,
                                           GRASP_POSTPROCESSING_INTERFACE_ID, GRASP_SCORING_INTERFACE_ID};
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        for (int round = 0; round < 50; ++round) {
            auto instance = create_default(loaded, *d);
            grasp_plugin* raw = instance->raw();
            expect(raw->descriptor == d, plugin_label(*d) + ": the instance's descriptor is not the one it was created from");
            for (const char* id : kinds) {
                const bool own = std::strcmp(id, interface_id_of(d->kind)) == 0;
                const void* found = raw->get_interface(raw, id);
                expect(own ? found != nullptr : found == nullptr,
                       plugin_label(*d) + (own ? ": lacks its kind's interface " : ": offers a foreign interface ") + id);
            }
            expect(raw->get_interface(raw, "org.example.unknown/1") == nullptr,
                   plugin_label(*d) + ": an unknown interface id did not return NULL");
            expect(raw->get_interface(raw, (std::string(interface_id_of(d->kind)) + "x").c_str()) == nullptr,
                   plugin_label(*d) + ": an interface id with trailing garbage did not return NULL");
        }
    }
    return "50 create/destroy rounds per plugin; interfaces match the kind";
}

std::string lifecycle_unknown_id(const fs::path& path) {
    const Loaded loaded = load(path);
    plugins::HostServices host("conformance", {});
    const std::string first_id = loaded.descriptors.front()->id;
    for (const std::string& id : {std::string("org.example.no-such-plugin"), first_id + "x", first_id.substr(0, first_id.size() - 1)}) {
        RawCreate created = raw_create(loaded, id.c_str(), "{}", host.raw());
        if (created.plugin) created.plugin->destroy(created.plugin);
        expect(created.status != GRASP_OK && created.plugin == nullptr, "create('" + id + "') did not refuse an unknown id");
        expect(!created.message.empty(), "create('" + id + "') refused without a message");
    }
    return "unknown ids, and ids with trailing or missing characters, are refused with a message";
}

std::string lifecycle_no_leak(const fs::path& path) {
    const Loaded loaded = load(path);
    auto cycle = [&](int rounds) {
        for (int i = 0; i < rounds; ++i) {
            for (const grasp_plugin_descriptor* d : loaded.descriptors) create_default(loaded, *d);
        }
    };
    cycle(20);  // warm up lazily initialised statics
    const std::size_t before = ::mallinfo2().uordblks;
    cycle(200);
    const std::size_t after = ::mallinfo2().uordblks;
    const std::size_t growth = after > before ? after - before : 0;
    expect(growth < 64 * 1024, "the heap grew by " + std::to_string(growth) + " bytes over 200 create/destroy rounds");
    return "heap growth over 200 rounds: " + std::to_string(growth) + " bytes";
}

json wrong_value_for(const json& property_schema) {
    const std::string type = property_schema.value("type", "");
    if (type == "string") return 12345;
    if (type == "number" || type == "integer" || type == "boolean" || type == "array" || type == "object") {
        return "not a " + type;
    }
    return nullptr;
}

std::string config_refuses_malformed(const fs::path& path) {
    const Loaded loaded = load(path);
    plugins::HostServices host("conformance", {});
    int refused = 0;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        auto must_refuse = [&](const std::string& config, const std::string& what) {
            RawCreate created = raw_create(loaded, d->id, config.c_str(), host.raw());
            if (created.plugin) created.plugin->destroy(created.plugin);
            expect(created.status != GRASP_OK && created.plugin == nullptr, plugin_label(*d) + ": accepted " + what);
            expect(!created.message.empty(), plugin_label(*d) + ": refused " + what + " without a message");
            ++refused;
        };
        must_refuse("{not json", "malformed JSON");
        must_refuse("[1, 2, 3]", "a configuration that is not an object");
        const json schema = json::parse(d->config_schema);
        const json defaults = config::sample_config_of(schema);
        const json properties = schema.value("properties", json::object());
        for (const auto& [name, property] : properties.items()) {
            const json wrong = wrong_value_for(property);
            if (wrong.is_null()) continue;
            json config = defaults.is_object() ? defaults : json::object();
            config[name] = wrong;
            must_refuse(config.dump(), "a wrong-typed '" + name + "' (" + wrong.dump() + ")");
        }
    }
    return std::to_string(refused) + " malformed configurations refused with a message";
}

// A random value that satisfies `schema` (for the subset check_schema accepts).
json random_value(const json& schema, std::mt19937& random, int depth = 0) {
    if (schema.contains("const")) return schema["const"];
    if (schema.contains("enum")) {
        const json& options = schema["enum"];
        return options[std::uniform_int_distribution<std::size_t>(0, options.size() - 1)(random)];
    }
    std::string type = "null";
    if (schema.contains("type")) type = schema["type"].is_array() ? schema["type"][0].get<std::string>() : schema["type"].get<std::string>();
    if (type == "boolean") return std::bernoulli_distribution(0.5)(random);
    if (type == "number" || type == "integer") {
        double low = schema.value("minimum", schema.value("exclusiveMinimum", -1000.0));
        double high = schema.value("maximum", schema.value("exclusiveMaximum", 1000.0));
        if (high < low) std::swap(low, high);
        double value = std::uniform_real_distribution<double>(low, high)(random);
        if (type == "integer") {
            value = std::ceil(value);
            if (value > high) value = std::floor(high);
            return static_cast<long long>(value);
        }
        if (schema.contains("exclusiveMinimum") && value <= low) value = std::nextafter(low, high);
        return value;
    }
    if (type == "string") {
        const std::size_t length = std::max<std::size_t>(schema.value("minLength", 0u), 1 + random() % 12);
        std::string text;
        for (std::size_t i = 0; i < length; ++i) text += static_cast<char>('a' + random() % 26);
        return text;
    }
    if (type == "array") {
        json array = json::array();
        const std::size_t low = schema.value("minItems", 0u);
        const std::size_t high = schema.value("maxItems", low + 4);
        const std::size_t count = low + (high > low ? random() % (high - low + 1) : 0);
        for (std::size_t i = 0; i < count && depth < 4; ++i) array.push_back(random_value(schema.value("items", json::object()), random, depth + 1));
        return array;
    }
    if (type == "object") {
        json object = json::object();
        const json required = schema.value("required", json::array());
        const json properties = schema.value("properties", json::object());
        for (const auto& [name, sub] : properties.items()) {
            const bool needed = std::find(required.begin(), required.end(), name) != required.end();
            if ((needed || std::bernoulli_distribution(0.7)(random)) && depth < 4) object[name] = random_value(sub, random, depth + 1);
        }
        return object;
    }
    return nullptr;
}

std::string config_fuzz(const fs::path& path) {
    const Loaded loaded = load(path);
    int created_count = 0;
    int refused = 0;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        const json schema = json::parse(d->config_schema);
        std::mt19937 random(1234);
        for (int round = 0; round < 60; ++round) {
            const json config = random_value(schema, random);
            if (!config::validate(config, schema).empty()) continue;  // the host never passes these
            plugins::HostServices host("conformance", {});
            RawCreate created = raw_create(loaded, d->id, config.dump().c_str(), host.raw());
            if (created.status == GRASP_OK) {
                expect(created.plugin != nullptr, plugin_label(*d) + ": create returned OK and no instance");
                created.plugin->destroy(created.plugin);
                ++created_count;
            } else {
                expect(created.plugin == nullptr, plugin_label(*d) + ": a failed create returned an instance");
                expect(created.status == GRASP_ERROR_INVALID_CONFIG || created.status == GRASP_ERROR_IO ||
                           created.status == GRASP_ERROR_NOT_READY,
                       plugin_label(*d) + ": a schema-valid configuration " + config.dump() + " failed with " +
                           grasp_status_name(created.status) + ": " + created.message);
                expect(!created.message.empty(), plugin_label(*d) + ": refused " + config.dump() + " without a message");
                ++refused;
            }
        }
    }
    return std::to_string(created_count) + " random schema-valid configurations accepted, " + std::to_string(refused) +
           " refused with a message";
}

// ---------------------------------------------------------------------------------------------------------------
// Per-kind behaviour.

constexpr uint64_t canary_bits = 0x7FF4DEADBEEF0001ull;  // a signalling NaN no plugin writes by accident
constexpr int32_t canary_verdict = 0x5A5A5A5A;
constexpr std::size_t guard = 16;

bool is_canary(double value) {
    uint64_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits == canary_bits;
}

struct ScoreRun {
    grasp_status status = GRASP_OK;
    std::string message;
    std::vector<double> costs;
    std::vector<int32_t> verdicts;
};

// Scores with canary-guarded output buffers; fails the check on an overrun or an entry left unwritten.
ScoreRun score_guarded(const PluginInstance& instance, const grasp_scoring_context& context,
                       const std::vector<dataset::Candidate>& candidates, bool require_complete = true) {
    const auto& scoring = instance.interface<grasp_scoring_interface>(GRASP_SCORING_INTERFACE_ID);
    const plugins::CandidateViews views(candidates);
    double canary_cost;
    std::memcpy(&canary_cost, &canary_bits, sizeof canary_cost);
    const std::size_t n = candidates.size();
    std::vector<double> costs(n + 2 * guard, canary_cost);
    std::vector<int32_t> verdicts(n + 2 * guard, canary_verdict);
    grasp_scoring_output output{costs.data() + guard, verdicts.data() + guard, n, nullptr,
                                [](void*, uint64_t, const char*, const double*, uint64_t) -> grasp_status { return GRASP_OK; }};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_candidate_array array = views.array();
    ScoreRun run;
    run.status = scoring.prepare(instance.raw(), &context, &message);
    if (run.status == GRASP_OK) run.status = scoring.score(instance.raw(), &context, &array, &output, &message);
    run.message = text.data();
    for (std::size_t i = 0; i < guard; ++i) {
        expect(is_canary(costs[i]) && verdicts[i] == canary_verdict, "wrote before the start of the output arrays");
        expect(is_canary(costs[guard + n + i]) && verdicts[guard + n + i] == canary_verdict,
               "wrote past the end of the output arrays (" + std::to_string(n) + " entries)");
    }
    run.costs.assign(costs.begin() + guard, costs.begin() + guard + static_cast<std::ptrdiff_t>(n));
    run.verdicts.assign(verdicts.begin() + guard, verdicts.begin() + guard + static_cast<std::ptrdiff_t>(n));
    if (run.status == GRASP_OK && require_complete) {
        for (std::size_t i = 0; i < n; ++i) {
            expect(run.verdicts[i] != canary_verdict && run.verdicts[i] >= 0,
                   "candidate " + std::to_string(i) + ": no verdict written (or a negative one)");
            if (run.verdicts[i] == GRASP_VERDICT_KEEP) {
                expect(std::isfinite(run.costs[i]), "candidate " + std::to_string(i) + ": kept with a non-finite cost");
            } else {
                expect(scoring.describe_verdict(instance.raw(), run.verdicts[i]) != nullptr,
                       "discard reason " + std::to_string(run.verdicts[i]) + " has no description");
            }
        }
    }
    return run;
}

std::string scoring_contract(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Scene scene;
    auto instance = create_default(loaded, d);
    const auto candidates = random_candidates(64, 3);
    const ScoreRun run = score_guarded(*instance, scene.context, candidates);
    expect(run.status == GRASP_OK, "score failed on 64 valid candidates: " + run.message);
    const ScoreRun empty = score_guarded(*instance, scene.context, {});
    expect(empty.status == GRASP_OK, "score failed on an empty batch: " + empty.message);
    const long kept = std::count(run.verdicts.begin(), run.verdicts.end(), GRASP_VERDICT_KEEP);
    return "64 candidates: " + std::to_string(kept) + " kept with finite costs, " + std::to_string(64 - kept) +
           " discarded with described reasons; output buffers untouched outside their bounds";
}

std::string scoring_robustness(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Scene scene;
    auto instance = create_default(loaded, d);
    auto candidates = random_candidates(200, 5);
    const ScoreRun forward = score_guarded(*instance, scene.context, candidates);
    std::vector<dataset::Candidate> reversed(candidates.rbegin(), candidates.rend());
    const ScoreRun backward = score_guarded(*instance, scene.context, reversed);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const std::size_t j = candidates.size() - 1 - i;
        expect(forward.verdicts[i] == backward.verdicts[j] &&
                   (forward.verdicts[i] != GRASP_VERDICT_KEEP || forward.costs[i] == backward.costs[j]),
               "a candidate's result depends on its position in the batch");
    }
    std::vector<dataset::Candidate> hostile = random_candidates(4, 9);
    hostile[0].pose.position.x() = std::numeric_limits<double>::quiet_NaN();
    hostile[1].pose.position.y() = std::numeric_limits<double>::infinity();
    hostile[2].pose.orientation = Eigen::Quaterniond(std::numeric_limits<double>::quiet_NaN(), 0, 0, 0);
    const ScoreRun bad = score_guarded(*instance, scene.context, hostile);
    expect(bad.status == GRASP_OK || !bad.message.empty(), "non-finite input failed without a message");
    // Expensive stages (IK, collision) are called lazily on small batches, so they are held to a smaller large one.
    const std::size_t many = (d.flags & GRASP_FLAG_EXPENSIVE) ? 2000 : 20000;
    const ScoreRun large = score_guarded(*instance, scene.context, random_candidates(many, 13));
    expect(large.status == GRASP_OK, "score failed on " + std::to_string(many) + " candidates: " + large.message);
    return "order-independent; non-finite poses handled; " + std::to_string(many) + " candidates in one batch";
}

// A loader reads files: in an empty folder it must refuse cleanly, naming what it could not read.
std::string loader_contract(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const fs::path empty = fs::temp_directory_path() / ("grasp-conformance-" + std::to_string(::getpid()));
    fs::create_directories(empty);
    plugins::HostOptions options;
    options.config_dir = empty;
    auto instance = create_default(loaded, d, options);
    const auto candidates = random_candidates(4, 2);
    const plugins::CandidateViews views(candidates);
    plugins::CandidateCollector collector(&candidates, &views);
    const grasp_dataset_view input{sizeof(grasp_dataset_view), 0, "conformance", views.array()};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_status status = instance->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID)
                                    .process(instance->raw(), &input, collector.sink(), &message);
    fs::remove_all(empty);
    expect(status == GRASP_ERROR_IO, std::string("a loader in an empty folder returned ") + grasp_status_name(status) +
                                         " (expected an i/o error)");
    expect(text[0] != '\0', "a loader in an empty folder failed without saying which file");
    return std::string("refuses an empty folder cleanly: ") + text.data();
}

std::string postprocessing_contract(const Loaded& loaded, const grasp_plugin_descriptor& d, std::size_t count) {
    if (d.flags & GRASP_FLAG_LOADER) return loader_contract(loaded, d);
    auto instance = create_default(loaded, d);
    const auto& interface = instance->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID);
    const auto candidates = random_candidates(count, 21);
    const plugins::CandidateViews views(candidates);
    plugins::CandidateCollector collector(&candidates, &views);
    const grasp_dataset_view input{sizeof(grasp_dataset_view), 0, "conformance", views.array()};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const grasp_status status = interface.process(instance->raw(), &input, collector.sink(), &message);
    expect(collector.first_error().empty(), "emitted an invalid candidate: " + collector.first_error());
    expect(status == GRASP_OK, "process failed on " + std::to_string(count) + " valid candidates: " + grasp_status_name(status) + ": " + text.data());
    for (const dataset::Candidate& c : collector.candidates()) {
        expect(std::abs(c.pose.orientation.norm() - 1.0) < 1e-6, c.id + ": emitted a non-unit quaternion");
    }
    return std::to_string(count) + " candidates in, " + std::to_string(collector.candidates().size()) + " valid out";
}

std::string postprocessing_robustness(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    if (d.flags & GRASP_FLAG_LOADER) throw NotApplicable{"loaders are checked on real files by their own tests"};
    const std::string empty = postprocessing_contract(loaded, d, 0);
    const std::string large = postprocessing_contract(loaded, d, 50000);
    if (d.flags & GRASP_FLAG_DETERMINISTIC) {
        auto run = [&] {
            auto instance = create_default(loaded, d);
            const auto candidates = random_candidates(100, 4);
            const plugins::CandidateViews views(candidates);
            plugins::CandidateCollector collector(&candidates, &views);
            const grasp_dataset_view input{sizeof(grasp_dataset_view), 0, "conformance", views.array()};
            instance->interface<grasp_postprocessing_interface>(GRASP_POSTPROCESSING_INTERFACE_ID)
                .process(instance->raw(), &input, collector.sink(), nullptr);
            std::vector<double> values;
            for (const auto& c : collector.candidates()) {
                values.insert(values.end(), c.pose.position.data(), c.pose.position.data() + 3);
                values.insert(values.end(), c.pose.orientation.coeffs().data(), c.pose.orientation.coeffs().data() + 4);
            }
            return values;
        };
        expect(run() == run(), "flagged deterministic, but two runs on the same input differ");
    }
    return "empty input: " + empty + "; large input: " + large;
}

std::string localisation_call(PluginInstance& instance, double timeout_s) {
    const auto& interface = instance.interface<grasp_localisation_interface>(GRASP_LOCALISATION_INTERFACE_ID);
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const auto ready_start = std::chrono::steady_clock::now();
    const grasp_status ready = interface.check_ready(instance.raw(), &message);
    expect(std::chrono::steady_clock::now() - ready_start < std::chrono::seconds(2), "check_ready took over 2 s");
    expect(ready == GRASP_OK || ready == GRASP_ERROR_NOT_READY,
           std::string("check_ready returned ") + grasp_status_name(ready) + " (expected ok or not ready)");
    expect(ready == GRASP_OK || text[0] != '\0', "not ready without a reason");
    grasp_pose_request request{sizeof(grasp_pose_request), 0, timeout_s, 0.0};
    grasp_pose_result result{};
    const auto start = std::chrono::steady_clock::now();
    const grasp_status status = interface.get_pose(instance.raw(), &request, &result, &message);
    const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    expect(took < timeout_s + 0.5, "get_pose took " + std::to_string(took) + " s with a " + std::to_string(timeout_s) + " s timeout");
    if (status != GRASP_OK) {
        expect(status == GRASP_ERROR_NOT_READY || status == GRASP_ERROR_TIMEOUT || status == GRASP_ERROR_MOVING,
               std::string("get_pose returned ") + grasp_status_name(status) + ": " + text.data());
        expect(text[0] != '\0', "get_pose failed without a reason");
        return std::string("not ready here (") + text.data() + "); the timeout was honoured";
    }
    const geometry::Pose pose = geometry::from_abi(result.pose);
    expect(pose.position.allFinite() && pose.orientation.coeffs().allFinite(), "the pose is not finite");
    expect(std::abs(pose.orientation.norm() - 1.0) < 1e-6, "the pose's quaternion is not unit");
    expect(result.quality >= 0.0 && result.quality <= 1.0, "quality is outside [0, 1]");
    return "a finite unit pose with quality " + std::to_string(result.quality) + " in " + std::to_string(took) + " s";
}

std::string localisation_contract(const Loaded& loaded, const grasp_plugin_descriptor& d, double timeout_s) {
    auto instance = create_default(loaded, d);
    return localisation_call(*instance, timeout_s);
}

struct SynthesisRun {
    grasp_status status = GRASP_OK;
    std::string message;
    std::vector<dataset::Candidate> candidates;
    double seconds = 0.0;
};

SynthesisRun synthesize(const Loaded& loaded, const grasp_plugin_descriptor& d, const grasp_mesh_view& mesh,
                        uint64_t max_candidates, bool cancel_before, double cancel_after_s = -1.0) {
    plugins::HostOptions options;
    auto instance = create_default(loaded, d, options);
    const auto& interface = instance->interface<grasp_synthesis_interface>(GRASP_SYNTHESIS_INTERFACE_ID);
    if (cancel_before) instance->host().cancel();
    std::thread canceller;
    if (cancel_after_s >= 0) {
        canceller = std::thread([&, cancel_after_s] {
            std::this_thread::sleep_for(std::chrono::duration<double>(cancel_after_s));
            instance->host().cancel();
        });
    }
    plugins::CandidateCollector collector;
    const grasp_synthesis_request request{sizeof(grasp_synthesis_request), 0, &mesh, "{}", 7, max_candidates, 0.0};
    std::array<char, 1024> text{};
    grasp_message message{text.data(), static_cast<uint32_t>(text.size()), 0};
    const auto start = std::chrono::steady_clock::now();
    SynthesisRun run;
    run.status = interface.synthesize(instance->raw(), &request, collector.sink(), &message);
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (canceller.joinable()) canceller.join();
    expect(collector.first_error().empty(), "emitted an invalid candidate: " + collector.first_error());
    run.message = text.data();
    run.candidates = std::move(collector.candidates());
    return run;
}

std::string synthesis_contract(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Cube cube = cube_mesh();
    const SynthesisRun run = synthesize(loaded, d, cube.view(), 20, false);
    expect(run.status == GRASP_OK, std::string("synthesis on a cube failed: ") + grasp_status_name(run.status) + ": " + run.message);
    expect(run.candidates.size() <= 20, "emitted " + std::to_string(run.candidates.size()) + " candidates, max_candidates was 20");
    for (const auto& c : run.candidates) {
        expect(std::abs(c.pose.orientation.norm() - 1.0) < 1e-6, "emitted a non-unit quaternion");
    }
    if (d.flags & GRASP_FLAG_DETERMINISTIC) {
        const SynthesisRun again = synthesize(loaded, d, cube.view(), 20, false);
        expect(again.candidates.size() == run.candidates.size(), "flagged deterministic, but the count differs between runs");
        for (std::size_t i = 0; i < run.candidates.size(); ++i) {
            expect(run.candidates[i].pose.position == again.candidates[i].pose.position &&
                       run.candidates[i].pose.orientation.coeffs() == again.candidates[i].pose.orientation.coeffs(),
                   "flagged deterministic, but the same seed gave other candidates");
        }
    }
    return std::to_string(run.candidates.size()) + " valid candidates on a 5 cm cube";
}

std::string synthesis_robustness(const Loaded& loaded, const grasp_plugin_descriptor& d) {
    const Cube cube = cube_mesh();
    const SynthesisRun cancelled = synthesize(loaded, d, cube.view(), 1000000, true);
    expect(cancelled.status == GRASP_ERROR_CANCELLED,
           std::string("cancelled before the call, it returned ") + grasp_status_name(cancelled.status));
    const SynthesisRun midway = synthesize(loaded, d, cube.view(), 100000000, false, 0.05);
    expect(midway.status == GRASP_ERROR_CANCELLED || midway.status == GRASP_OK,
           std::string("cancelled midway, it returned ") + grasp_status_name(midway.status));
    expect(midway.seconds < 1.05, "cancelled after 50 ms, it returned after " + std::to_string(midway.seconds) + " s");
    const grasp_mesh_view empty{nullptr, 0, 3 * sizeof(float), nullptr, 0, "", "empty"};
    const SynthesisRun nothing = synthesize(loaded, d, empty, 10, false);
    expect(nothing.status != GRASP_OK || nothing.candidates.empty(), "made candidates on an empty mesh");
    expect(nothing.status == GRASP_OK || !nothing.message.empty(), "failed on an empty mesh without a message");
    return "cancellation honoured (midway: " + std::to_string(midway.seconds) + " s); an empty mesh is handled";
}

std::string for_each_plugin(const fs::path& path,
                            const std::function<std::string(const Loaded&, const grasp_plugin_descriptor&)>& check) {
    const Loaded loaded = load(path);
    std::string details;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        try {
            details += (details.empty() ? "" : "; ") + std::string(d->id) + ": " + check(loaded, *d);
        } catch (const Failure& failure) {
            throw Failure{std::string(d->id) + ": " + failure.reason};
        }
    }
    return details;
}

std::string kind_contract(const fs::path& path) {
    return for_each_plugin(path, [](const Loaded& loaded, const grasp_plugin_descriptor& d) -> std::string {
        switch (d.kind) {
        case GRASP_KIND_SCORING: return scoring_contract(loaded, d);
        case GRASP_KIND_POSTPROCESSING: return postprocessing_contract(loaded, d, 32);
        case GRASP_KIND_LOCALISATION: return localisation_contract(loaded, d, 1.0);
        default: return synthesis_contract(loaded, d);
        }
    });
}

std::string kind_robustness(const fs::path& path) {
    return for_each_plugin(path, [](const Loaded& loaded, const grasp_plugin_descriptor& d) -> std::string {
        switch (d.kind) {
        case GRASP_KIND_SCORING: return scoring_robustness(loaded, d);
        case GRASP_KIND_POSTPROCESSING: return postprocessing_robustness(loaded, d);
        case GRASP_KIND_LOCALISATION: return localisation_contract(loaded, d, 0.05);
        default: return synthesis_robustness(loaded, d);
        }
    });
}

std::string kind_thread_safety(const fs::path& path) {
    const Loaded loaded = load(path);
    int checked = 0;
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        if (!(d->flags & GRASP_FLAG_THREAD_SAFE)) continue;
        auto instance = create_default(loaded, *d);
        if (d->kind == GRASP_KIND_SCORING) {
            const Scene scene;
            const auto candidates = random_candidates(256, 17);
            const ScoreRun reference = score_guarded(*instance, scene.context, candidates);
            std::atomic<bool> mismatch{false};
            const int rounds = (d->flags & GRASP_FLAG_EXPENSIVE) ? 8 : 40;
            auto worker = [&] {
                for (int i = 0; i < rounds; ++i) {
                    const ScoreRun run = score_guarded(*instance, scene.context, candidates);
                    if (run.verdicts != reference.verdicts) mismatch = true;
                }
            };
            std::thread a(worker), b(worker);
            a.join();
            b.join();
            expect(!mismatch, std::string(d->id) + ": concurrent calls gave other results than one call alone");
        } else if (d->kind == GRASP_KIND_LOCALISATION) {
            // One instance called from both threads: that is what the flag promises. A Failure must not escape
            // a thread (it would end the process), so the first one is carried out.
            std::mutex mutex;
            std::string failure;
            auto worker = [&] {
                for (int i = 0; i < 10; ++i) {
                    try {
                        localisation_call(*instance, 0.2);
                    } catch (const Failure& f) {
                        const std::lock_guard lock(mutex);
                        if (failure.empty()) failure = f.reason;
                        return;
                    }
                }
            };
            std::thread a(worker), b(worker);
            a.join();
            b.join();
            expect(failure.empty(), std::string(d->id) + ": called from two threads at once: " + failure);
        }
        ++checked;
    }
    if (checked == 0) throw NotApplicable{"no plugin in the library claims to be thread-safe"};
    return std::to_string(checked) + " thread-safe plugin(s) called from two threads at once";
}

using CheckFunction = std::string (*)(const fs::path&);

const std::map<std::string, CheckFunction>& check_functions() {
    static const std::map<std::string, CheckFunction> functions{
        {"library.loads", library_loads},
        {"library.exports_only_entry", library_exports_only_entry},
        {"entry.symbol", entry_symbol},
        {"entry.version", entry_version},
        {"entry.factory", entry_factory},
        {"descriptor.fields", descriptor_fields},
        {"descriptor.unique_ids", descriptor_unique_ids},
        {"descriptor.config_schema", descriptor_config_schema},
        {"lifecycle.create_destroy", lifecycle_create_destroy},
        {"lifecycle.unknown_id", lifecycle_unknown_id},
        {"lifecycle.no_leak", lifecycle_no_leak},
        {"config.refuses_malformed", config_refuses_malformed},
        {"config.fuzz", config_fuzz},
        {"kind.contract", kind_contract},
        {"kind.robustness", kind_robustness},
        {"kind.thread_safety", kind_thread_safety}};
    return functions;
}

}  // namespace

std::string outcome_name(Outcome outcome) {
    switch (outcome) {
    case Outcome::pass: return "pass";
    case Outcome::skip: return "skip";
    default: return "fail";
    }
}

const std::vector<CheckSpec>& all_checks() {
    static const std::vector<CheckSpec> checks{
        {"library.loads", {}, "loads with RTLD_NOW | RTLD_LOCAL (every symbol resolves, no constructor crashes)"},
        {"library.exports_only_entry", {"library.loads"}, "exports grasp_plugin_entry and nothing else"},
        {"entry.symbol", {"library.loads"}, "grasp_plugin_entry is present"},
        {"entry.version", {"entry.symbol"}, "the entry is not NULL and its ABI version is compatible"},
        {"entry.factory", {"entry.version"}, "init/deinit pair, the factory is found, unknown factory ids refused"},
        {"descriptor.fields", {"entry.factory"}, "every descriptor is complete: reverse-DNS id, semver, kind, license"},
        {"descriptor.unique_ids", {"descriptor.fields"}, "ids and kind/name pairs are unique"},
        {"descriptor.config_schema", {"descriptor.fields"}, "each schema is a usable JSON Schema whose defaults satisfy it"},
        {"lifecycle.create_destroy", {"descriptor.config_schema"}, "create/destroy many times; interfaces match the kind"},
        {"lifecycle.unknown_id", {"entry.factory"}, "unknown plugin ids are refused with a message"},
        {"lifecycle.no_leak", {"lifecycle.create_destroy"}, "create/destroy does not grow the heap"},
        {"config.refuses_malformed", {"lifecycle.create_destroy"}, "malformed and wrong-typed configs refused with a message"},
        {"config.fuzz", {"lifecycle.create_destroy"}, "random schema-valid configs are accepted or refused cleanly"},
        {"kind.contract", {"lifecycle.create_destroy"}, "the kind's behavioural contract on valid input"},
        {"kind.robustness", {"kind.contract"}, "empty, non-finite, huge and reordered input; cancellation; determinism"},
        {"kind.thread_safety", {"kind.contract"}, "plugins flagged thread-safe give the same results from two threads"}};
    return checks;
}

CheckResult run_check(const std::string& name, const fs::path& path) {
    CheckResult result{name, Outcome::fail, "", 0.0};
    const auto start = std::chrono::steady_clock::now();
    auto it = check_functions().find(name);
    if (it == check_functions().end()) {
        result.detail = "no such check";
        return result;
    }
    try {
        result.detail = it->second(path);
        result.outcome = Outcome::pass;
    } catch (const Failure& failure) {
        result.detail = failure.reason;
    } catch (const NotApplicable& skip) {
        result.outcome = Outcome::skip;
        result.detail = "not applicable: " + skip.reason;
    } catch (const std::exception& e) {
        result.detail = std::string("exception: ") + e.what();
    } catch (...) {
        result.detail = "an exception of unknown type crossed the plugin boundary";
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return result;
}

}  // namespace grasp::conformance
