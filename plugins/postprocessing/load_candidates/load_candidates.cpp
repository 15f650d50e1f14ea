// LOAD_CANDIDATES (thesis §4.1.4.1, Snippet 4.6): merges <model_file_name>/<ns_filename_of_candidate><i>.yaml for
// i in [0, number_of_files) after the candidates it is given, in file order. The host numbers the loaded
// candidates after the ones before them, so ids never collide; each keeps "<file>:<id>" as its origin.
#include <grasp/sdk/plugin.hpp>

#include <filesystem>

namespace {

class LoadCandidates final : public grasp::sdk::PostprocessingPlugin {
public:
    static constexpr auto metadata =
        grasp::sdk::Metadata()
            .id("org.adaptive-grasp.postprocessing.load-candidates")
            .name("LOAD_CANDIDATES")
            .vendor("Adaptive Grasp Planner")
            .version("1.0.0")
            .description("Loads and merges the dataset files of one object, renumbering candidates without collisions.")
            .license("Apache-2.0")
            .flags(GRASP_FLAG_DETERMINISTIC | GRASP_FLAG_LOADER)
            .config_schema(R"schema({
  "type": "object",
  "properties": {
    "model_file_name": {"type": "string", "default": "",
                        "description": "the object's folder, relative to dataset_path"},
    "ns_filename_of_candidate": {"type": "string", "default": "file_",
                                 "description": "file name prefix; files are <prefix><i>.yaml"},
    "number_of_files": {"type": "integer", "minimum": 1, "default": 1},
    "dataset_path": {"type": "string", "default": "",
                     "description": "folder holding model_file_name; default: the pipeline file's folder"}
  },
  "additionalProperties": false
})schema");

    LoadCandidates(const grasp::sdk::Host& host, const nlohmann::json& json) : host_(host) {
        const grasp::sdk::Config config(json);
        model_ = config.require<std::string>("model_file_name");
        prefix_ = config.require<std::string>("ns_filename_of_candidate");
        files_ = config.require<long long>("number_of_files");
        base_ = config.require<std::string>("dataset_path");
        if (files_ < 1) throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG, "number_of_files: must be at least 1");
        if (prefix_.find('/') != std::string::npos) {
            throw grasp::sdk::Error(GRASP_ERROR_INVALID_CONFIG,
                                    "ns_filename_of_candidate: a file name prefix, not a path");
        }
    }

    void process(const grasp_dataset_view& input, const grasp::sdk::CandidateSink& output) override {
        const grasp::sdk::Candidates given(input.candidates);
        for (std::size_t i = 0; i < given.size(); ++i) output.emit(given[i], static_cast<int64_t>(i));
        const std::filesystem::path folder =
            std::filesystem::path(host_.resolve_path(base_.empty() ? "." : base_)) / model_;
        for (long long i = 0; i < files_; ++i) {
            host_.throw_if_cancelled();
            const std::filesystem::path file = (folder / (prefix_ + std::to_string(i) + ".yaml")).lexically_normal();
            Forward forward{&output, file.filename().string(), 0};
            const grasp_candidate_sink sink{&forward, &Forward::emit};
            host_.read_dataset(file.string(), sink);
            host_.info("loaded " + std::to_string(forward.count) + " candidates from " + file.string());
        }
    }

private:
    // Passes each loaded candidate on without its file-local id, noting where it came from.
    struct Forward {
        const grasp::sdk::CandidateSink* output;
        std::string file;
        std::size_t count;

        static grasp_status emit(void* self, const grasp_candidate* candidate, int64_t, const char*) {
            auto& forward = *static_cast<Forward*>(self);
            return grasp::sdk::guarded(nullptr, [&] {
                grasp_candidate renumbered = *candidate;
                const std::string origin = forward.file + ":" + (candidate->id ? candidate->id : "?");
                renumbered.id = nullptr;
                forward.output->emit(renumbered, -1, origin.c_str());
                ++forward.count;
            });
        }
    };

    grasp::sdk::Host host_;
    std::string model_;
    std::string prefix_;
    long long files_ = 1;
    std::string base_;
};

}  // namespace

GRASP_EXPORT_PLUGINS(LoadCandidates)
