#include <grasp/config/yaml_file.hpp>

#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>
#include <string_view>

namespace grasp::config {

namespace {
Diagnostic error_at(const std::filesystem::path& file, int line, int column, const std::string& message) {
    return Diagnostic{Severity::error, SourceLocation{file, line, column}, "", message};
}

}  // namespace

std::string read_text_file(const std::filesystem::path& file) {
    std::ifstream stream(file, std::ios::binary | std::ios::ate);
    if (!stream) throw InputError({error_at(file, 0, 0, "cannot open the file")});
    // One read of the whole file: a stringstream copy runs at a tenth of the speed on large datasets.
    const std::streamoff size = stream.tellg();
    if (size < 0) throw InputError({error_at(file, 0, 0, "cannot read the file")});
    std::string text(static_cast<std::size_t>(size), '\0');
    stream.seekg(0);
    if (!stream.read(text.data(), size)) throw InputError({error_at(file, 0, 0, "cannot read the file")});
    return text;
}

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

}  // namespace

YAML::Node parse_yaml(const std::string& text, const std::filesystem::path& file) {
    if (const auto where = too_deep(text, file)) {
        throw InputError({Diagnostic{Severity::error, *where, "",
                                     "nested more than " + std::to_string(max_nesting) +
                                         " levels deep; no configuration or dataset needs that many"}});
    }
    try {
        return YAML::Load(text);
    } catch (const YAML::Exception& e) {
        throw InputError({error_at(file, e.mark.line + 1, e.mark.column + 1, "YAML syntax error: " + e.msg)});
    }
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
