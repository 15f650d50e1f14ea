#include <grasp/config/yaml_file.hpp>
#include <grasp/dataset/candidate.hpp>
#include <grasp/util/yaml_number.hpp>

#include <charconv>
#include <cmath>

namespace grasp::dataset {

namespace {
constexpr std::string_view prefix = "candidate_";
}

std::string candidate_id(std::size_t index) { return std::string(prefix) + std::to_string(index); }

bool parse_candidate_id(const std::string& key, std::size_t& index) {
    if (key.size() <= prefix.size() || key.compare(0, prefix.size(), prefix) != 0) return false;
    const char* begin = key.data() + prefix.size();
    const char* end = key.data() + key.size();
    if (*begin == '0' && end - begin > 1) return false;
    if (*begin < '0' || *begin > '9') return false;
    const auto [last, error] = std::from_chars(begin, end, index);
    return error == std::errc() && last == end;
}

std::optional<double> extra_number(const Candidate& candidate, const std::string& key) {
    for (const ExtraKey& extra : candidate.extras) {
        if (!extra.section.empty() || extra.key != key) continue;
        double value = 0.0;
        if (extra.value.IsScalar() && config::parse_double(extra.value, value) && std::isfinite(value)) return value;
        return std::nullopt;
    }
    return std::nullopt;
}

void set_extra_number(Candidate& candidate, const std::string& key, double value) {
    YAML::Node number(yaml_number(value));
    number.SetTag("?");  // a plain scalar, as the reader gives one: a number, not text
    for (ExtraKey& extra : candidate.extras) {
        if (extra.section.empty() && extra.key == key) {
            extra.value = number;
            return;
        }
    }
    candidate.extras.push_back({"", key, number});
}

std::optional<double> quality_of(const Candidate& candidate) { return extra_number(candidate, "quality"); }

}  // namespace grasp::dataset
