// Library and entry checks: the file loads, exports the entry alone, and its entry and factory answer.

#include "check_support.hpp"

#include <dlfcn.h>
#include <elf.h>
#include <cstring>
#include <fstream>
#include <set>

namespace grasp::conformance::detail {

std::string library_loads(const fs::path& path) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* error = ::dlerror();
        throw Failure{std::string("dlopen(RTLD_NOW) failed: ") + (error ? error : "unknown reason")};
    }
    ::dlclose(handle);
    return "loads with RTLD_NOW | RTLD_LOCAL";
}

namespace {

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

}  // namespace

std::string library_exports_only_entry(const fs::path& path) {
    static const std::set<std::string> linker_symbols{"_init", "_fini", "_edata", "_end", "__bss_start"};
    // Whether the entry is there is entry.symbol's to say: one fault, one failed check.
    std::vector<std::string> extra;
    for (const std::string& name : exported_symbols(path)) {
        if (name != GRASP_PLUGIN_ENTRY_SYMBOL && !linker_symbols.count(name)) extra.push_back(name);
    }
    if (!extra.empty()) {
        std::string list;
        for (std::size_t i = 0; i < extra.size() && i < 5; ++i) list += (i ? ", " : "") + extra[i];
        throw Failure{"exports " + std::to_string(extra.size()) + " symbol(s) besides " GRASP_PLUGIN_ENTRY_SYMBOL " (" +
                      list + (extra.size() > 5 ? ", ..." : "") +
                      "): build with hidden visibility and the version script (grasp_add_plugin does both)"};
    }
    return "exports nothing besides " GRASP_PLUGIN_ENTRY_SYMBOL;
}

namespace {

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

}  // namespace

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

}  // namespace grasp::conformance::detail
