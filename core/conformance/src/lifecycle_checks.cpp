// Lifecycle checks: instances are made and destroyed cleanly, unknown ids refused, nothing leaks.

#include "check_support.hpp"

#include <malloc.h>

// Under AddressSanitizer the heap is ASan's and mallinfo2 knows nothing of it; LeakSanitizer is asked instead.
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#define GRASP_LEAK_SANITIZER 1
#endif

namespace grasp::conformance::detail {

namespace {

const char* interface_id_of(uint32_t kind) {
    switch (kind) {
    case GRASP_KIND_LOCALISATION:
        return GRASP_LOCALISATION_INTERFACE_ID;
    case GRASP_KIND_SYNTHESIS:
        return GRASP_SYNTHESIS_INTERFACE_ID;
    case GRASP_KIND_POSTPROCESSING:
        return GRASP_POSTPROCESSING_INTERFACE_ID;
    default:
        return GRASP_SCORING_INTERFACE_ID;
    }
}

}  // namespace

std::string lifecycle_create_destroy(const fs::path& path) {
    const Loaded loaded = load(path);
    const std::array<const char*, 4> kinds{GRASP_LOCALISATION_INTERFACE_ID, GRASP_SYNTHESIS_INTERFACE_ID,
                                           GRASP_POSTPROCESSING_INTERFACE_ID, GRASP_SCORING_INTERFACE_ID};
    for (const grasp_plugin_descriptor* d : loaded.descriptors) {
        for (int round = 0; round < 50; ++round) {
            auto instance = create_default(loaded, *d);
            grasp_plugin* raw = instance->raw();
            expect(raw->descriptor == d,
                   plugin_label(*d) + ": the instance's descriptor is not the one it was created from");
            for (const char* id : kinds) {
                const bool own = std::strcmp(id, interface_id_of(d->kind)) == 0;
                const void* found = raw->get_interface(raw, id);
                expect(
                    own ? found != nullptr : found == nullptr,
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
    for (const std::string& id :
         {std::string("org.example.no-such-plugin"), first_id + "x", first_id.substr(0, first_id.size() - 1)}) {
        RawCreate created = raw_create(loaded, id.c_str(), "{}", host.raw());
        if (created.plugin) created.plugin->destroy(created.plugin);
        expect(created.status != GRASP_OK && created.plugin == nullptr,
               "create('" + id + "') did not refuse an unknown id");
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
#if defined(GRASP_LEAK_SANITIZER)
    // LeakSanitizer sees a block lost once as surely as one lost 200 times, and statics stay reachable: 20 rounds,
    // no warm-up (under ASan a plugin that starts work per instance, object_registration, took 10 s for 220).
    cycle(20);
    // It prints what leaked, and from where, on stderr; the runner quotes the start of it.
    expect(__lsan_do_recoverable_leak_check() == 0,
           "LeakSanitizer found memory leaked over 20 create/destroy rounds (its report is on stderr)");
    return "LeakSanitizer found no leak over 20 create/destroy rounds";
#else
    cycle(20);  // warm up lazily initialised statics
    const std::size_t before = ::mallinfo2().uordblks;
    cycle(200);
    const std::size_t after = ::mallinfo2().uordblks;
    const std::size_t growth = after > before ? after - before : 0;
    expect(growth < 64 * 1024, "the heap grew by " + std::to_string(growth) + " bytes over 200 create/destroy rounds");
    return "heap growth over 200 rounds: " + std::to_string(growth) + " bytes";
#endif
}

}  // namespace grasp::conformance::detail
