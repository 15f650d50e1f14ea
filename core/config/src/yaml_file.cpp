#include <grasp/config/yaml_file.hpp>

#include <grasp/util/file_text.hpp>

#include <cctype>
#include <cstring>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string_view>

namespace grasp::config {

namespace {
Diagnostic error_at(const std::filesystem::path& file, int line, int column, const std::string& message) {
    return Diagnostic{Severity::error, SourceLocation{file, line, column}, "", message};
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file) { return read_whole_file(file); }

namespace {

// yaml-cpp recurses once per level of nesting: a hostile file a few thousand levels deep overflows the stack, and from
// about 600 it fails with "bad file". No configuration or dataset nests more than a few dozen levels, so deeper flow
// collections ([ and {, outside quotes and comments) and "- - -" runs are refused first, where they start.
constexpr int max_nesting = 256;

std::optional<SourceLocation> too_deep(std::string_view text, const std::filesystem::path& file) {
    int flow = 0, line = 1, column = 0, dashes = 0;
    bool line_start = true;
    char quote = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        ++column;
        if (c == '\n') {
            ++line;
            column = 0;
            line_start = true;
            dashes = 0;
            if (quote == '\'') quote = 0;  // a single-quoted scalar may span lines; this guard does not need to know
            continue;
        }
        if (quote != 0) {
            if (quote == '"' && c == '\\') {
                ++i;
                ++column;
            } else if (c == quote) {
                quote = 0;
            }
            continue;
        }
        if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
            while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
            continue;
        }
        if (line_start && c == '-' && (i + 1 == text.size() || text[i + 1] == ' ' || text[i + 1] == '\n')) {
            ++dashes;
        } else if (c == '"' || c == '\'') {
            quote = c;
        } else if (c == '[' || c == '{') {
            ++flow;
        } else if ((c == ']' || c == '}') && flow > 0) {
            --flow;
        }
        if (c != ' ' && c != '-') line_start = false;
        if (flow + dashes > max_nesting) return SourceLocation{file, line, column};
    }
    return std::nullopt;
}

// yaml-cpp keeps every key of a map, and a lookup finds the first: a key written twice would silently lose the
// second value. Shared (aliased) nodes are visited once, so an alias bomb costs its text, not its expansion.
void find_duplicate_keys(const YAML::Node& node, const std::filesystem::path& file, const std::string& key,
                         std::set<int>& visited, std::vector<Diagnostic>& out) {
    if (!(node.IsMap() || node.IsSequence())) return;
    if (!node.Mark().is_null() && !visited.insert(node.Mark().pos).second) return;
    const std::string prefix = key.empty() ? "" : key + "/";
    if (node.IsSequence()) {
        for (std::size_t i = 0; i < node.size(); ++i) {
            find_duplicate_keys(node[i], file, prefix + std::to_string(i), visited, out);
        }
        return;
    }
    std::map<std::string, YAML::Mark> seen;
    for (const auto& entry : node) {
        const std::string name = entry.first.IsScalar() ? entry.first.Scalar() : "?";
        if (entry.first.IsScalar()) {
            const auto [first, fresh] = seen.emplace(name, entry.first.Mark());
            if (!fresh) {
                const YAML::Mark at = entry.first.Mark();
                out.push_back(
                    {Severity::error,
                     {file, at.line + 1, at.column + 1},
                     prefix + name,
                     "key given twice in one map (first at line " + std::to_string(first->second.line + 1) + ")"});
            }
        }
        find_duplicate_keys(entry.second, file, prefix + name, visited, out);
    }
}

// The line of a second document's marker, if the text has one. A line starting "---" or "..." (then a space or its
// end) is a document marker wherever it stands in YAML 1.2, even inside a scalar, so splitting at them is exact;
// a part holding only blanks, comments and directives is no document.
std::optional<int> second_document(std::string_view text) {
    int documents = 0, line = 0, marker_line = 1;
    bool content = false;
    std::size_t start = 0;
    auto close_part = [&] {
        if (content) ++documents;
        content = false;
    };
    while (start <= text.size()) {
        ++line;
        const std::size_t end = std::min(text.find('\n', start), text.size());
        std::string_view row = text.substr(start, end - start);
        if (!row.empty() && row.back() == '\r') row.remove_suffix(1);
        const bool marker = (row.substr(0, 3) == "---" || row.substr(0, 3) == "...") &&
                            (row.size() == 3 || row[3] == ' ' || row[3] == '\t');
        if (marker) {
            close_part();
            if (documents >= 1) marker_line = line;
            row.remove_prefix(3);
        }
        const std::size_t first = row.find_first_not_of(" \t");
        if (first != std::string_view::npos && row[first] != '#' && !(row[first] == '%' && first == 0 && !marker)) {
            if (!content && documents >= 1) return marker_line;
            content = true;
        }
        start = end + 1;
    }
    return std::nullopt;
}

// yaml-cpp reads a document starting with ',' (", z: 1\nb: 2") as empty, without a word: found by fuzz_dataset. A
// document read as null must hold nothing but a null's spelling, besides blanks, comments, directives and markers.
std::optional<std::pair<SourceLocation, char>> content_read_as_nothing(std::string_view text,
                                                                       const std::filesystem::path& file) {
    int line = 0;
    for (std::size_t start = 0; start <= text.size();) {
        ++line;
        const std::size_t end = std::min(text.find('\n', start), text.size());
        const std::string_view row = text.substr(start, end - start);
        start = end + 1;
        if (row.substr(0, 1) == "%") continue;
        const bool marker = (row.substr(0, 3) == "---" || row.substr(0, 3) == "...") &&
                            (row.size() == 3 || std::strchr(" \t\r", row[3]) != nullptr);
        const std::size_t column = row.find_first_not_of(" \t\r", marker ? 3 : 0);
        if (column == std::string_view::npos || row[column] == '#') continue;
        std::string_view value = row.substr(column, row.find(" #", column) - column);
        value = value.substr(0, value.find_last_not_of(" \t\r") + 1);
        if (value == "~" || value == "null" || value == "Null" || value == "NULL" || value.substr(0, 6) == "!!null") {
            continue;
        }
        return std::pair{SourceLocation{file, line, static_cast<int>(column) + 1}, row[column]};
    }
    return std::nullopt;
}

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::filesystem::path& file, DuplicateKeys duplicate_keys) {
    if (const auto where = too_deep(text, file)) {
        throw InputError({Diagnostic{Severity::error, *where, "",
                                     "nested more than " + std::to_string(max_nesting) +
                                         " levels deep; no configuration or dataset needs that many"}});
    }
    if (const auto second = second_document(text)) {
        throw InputError({error_at(file, *second, 1,
                                   "a second YAML document (after ---): a file holds one, and the rest would be "
                                   "ignored")});
    }
    YAML::Node document;
    try {
        document = YAML::Load(text);  // not LoadAll: it loops forever on some malformed input (", 0]}")
    } catch (const YAML::Exception& e) {
        throw InputError({error_at(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg)});
    }
    if (document.IsNull()) {
        if (const auto content = content_read_as_nothing(text, file)) {
            throw InputError({Diagnostic{Severity::error, content->first, "",
                                         std::string("YAML syntax error: '") + content->second +
                                             "' cannot start a document (yaml-cpp would read the file as empty)"}});
        }
    }
    if (duplicate_keys == DuplicateKeys::caller_reports) return document;
    std::vector<Diagnostic> duplicates;
    std::set<int> visited;
    find_duplicate_keys(document, file, "", visited, duplicates);
    if (!duplicates.empty()) throw InputError(std::move(duplicates));
    return document;
}

YAML::Node load_yaml_file(const std::filesystem::path& file) { return parse_yaml(read_text_file(file), file); }

SourceLocation location_of(const YAML::Node& node, const std::filesystem::path& file) {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return {file, 0, 0};
    return {file, mark.line + 1, mark.column + 1};
}

bool parse_double(const YAML::Node& node, double& value) {
    return node.IsScalar() && parse_double(node.Scalar(), node.Tag() == "?", value);
}

bool parse_integer(const YAML::Node& node, long long& value) {
    return node.IsScalar() && parse_integer(node.Scalar(), node.Tag() == "?", value);
}

bool parse_double(std::string_view text, bool plain, double& value) {
    if (!plain) return false;
    // Only ".inf", "-.inf", ".nan" and the like start with a dot after the sign.
    const std::size_t dot = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
    if (text.size() > dot && text[dot] == '.' && text.size() >= 4 + dot &&
        !std::isdigit(static_cast<unsigned char>(text[dot + 1]))) {
        static const std::pair<const char*, double> specials[] = {
            {".inf", std::numeric_limits<double>::infinity()},   {".Inf", std::numeric_limits<double>::infinity()},
            {".INF", std::numeric_limits<double>::infinity()},   {"+.inf", std::numeric_limits<double>::infinity()},
            {"-.inf", -std::numeric_limits<double>::infinity()}, {"-.Inf", -std::numeric_limits<double>::infinity()},
            {"+.Inf", std::numeric_limits<double>::infinity()},  {"+.INF", std::numeric_limits<double>::infinity()},
            {"-.INF", -std::numeric_limits<double>::infinity()}, {".nan", std::numeric_limits<double>::quiet_NaN()},
            {".NaN", std::numeric_limits<double>::quiet_NaN()},  {".NAN", std::numeric_limits<double>::quiet_NaN()}};
        for (const auto& [name, special] : specials) {
            if (text == name) {
                value = special;
                return true;
            }
        }
        return false;
    }
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    if (begin == end || *begin == '+' || *begin == 'i' || *begin == 'n' || *begin == 'I' || *begin == 'N') {
        return false;  // from_chars would take "inf"/"nan", which YAML spells .inf/.nan
    }
    const auto [last, error] = std::from_chars(begin, end, value);
    return error == std::errc() && last == end;
}

bool parse_integer(std::string_view text, bool plain, long long& value) {
    if (!plain) return false;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto [last, error] = std::from_chars(begin, end, value);
    return error == std::errc() && last == end;
}

}  // namespace grasp::config
