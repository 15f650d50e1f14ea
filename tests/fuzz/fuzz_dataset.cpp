// The dataset reader, both paths. Three properties on any input: no crash or sanitizer report; when the fast
// streaming reader and yaml-cpp both accept a text they read the same dataset; and what `format` writes of an
// accepted dataset is read back without errors, as the same dataset.
#include <grasp/dataset/io.hpp>

#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace grasp::dataset;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    const ReadResult read = read_dataset_text(text, "fuzz.yaml");
    const ReadResult reference = read_dataset_text_with_yaml_cpp(text, "fuzz.yaml");
    if (grasp::has_errors(read.diagnostics)) return 0;
    const std::string written = format_dataset(read.dataset);
    if (!grasp::has_errors(reference.diagnostics) && format_dataset(reference.dataset) != written) std::abort();
    const ReadResult again = read_dataset_text(written, "written.yaml");
    if (grasp::has_errors(again.diagnostics) || format_dataset(again.dataset) != written) std::abort();
    return 0;
}
