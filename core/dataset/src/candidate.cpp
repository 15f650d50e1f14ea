#include <grasp/dataset/candidate.hpp>

#include <charconv>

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

}  // namespace grasp::dataset
