#include "extra_writer.hpp"

#include <map>
#include <optional>
#include <utility>

namespace grasp::dataset {

namespace {

bool has_carriage_return(const std::string& text) { return text.find('\r') != std::string::npos; }

// The nesting guard in front of yaml-cpp (config/yaml_file.cpp) counts '[' and '{' outside quotes, even inside plain
// text, so text holding them is written quoted: found by fuzz_dataset, a key of 388 '[' read back as too deep.
bool quoted_when_written(const std::string& text) {
    return has_carriage_return(text) || text.find_first_of("[{") != std::string::npos;
}

// YAML allows an implicit key of at most 1024 characters, and yaml-cpp's emitter judges a key by its bytes before
// escaping, which can make four characters of one ("\x1c"): found by fuzz_dataset, a key of 350 control bytes was
// written as an implicit key of 1400 characters that no reader takes back. Keys that could grow past the limit are
// written in the explicit form ("? key").
constexpr std::size_t longest_implicit_key_bytes = 1024 / 4;
bool needs_explicit_form(const YAML::Node& key) {
    return key.IsScalar() && key.Scalar().size() > longest_implicit_key_bytes;
}

// Writes a node as yaml-cpp's emitter would (anchors named 1, 2, ... in the order written; every tag but the
// non-specific ones), except where that emitter is wrong: a scalar holding a '\r' (or brackets, for our own reader), a
// quoted scalar, a key too long once escaped. Every extra goes through here, so that what `format` writes does not
// depend on what the extra holds.
class ExtraWriter {
public:
    explicit ExtraWriter(YAML::Emitter& out) : out_(out) {}

    // Counts the references to each collection, walking a shared one once (a node inside itself stops there too).
    void count_references(const YAML::Node& node) {
        const auto id = identity(node);
        if (!id) return;
        if (++references_[*id].count > 1) return;
        if (node.IsMap()) {
            for (const auto& entry : node) {
                count_references(entry.first);
                count_references(entry.second);
            }
        } else {
            for (const auto& item : node) count_references(item);
        }
    }

    void text(const std::string& text) {
        if (quoted_when_written(text)) out_ << YAML::DoubleQuoted;
        out_ << text;
    }

    void write(const YAML::Node& node) {
        if (!(node.IsMap() || node.IsSequence())) {
            write_scalar(node);
            return;
        }
        write_tag(node);
        if (const auto id = identity(node); id && references_[*id].count > 1) {
            Shared& shared = references_[*id];
            if (!shared.anchor.empty()) {
                out_ << YAML::Alias(shared.anchor);
                return;
            }
            shared.anchor = std::to_string(++anchors_);
            out_ << YAML::Anchor(shared.anchor);
        }
        if (node.Style() == YAML::EmitterStyle::Flow) out_ << YAML::Flow;
        if (node.IsMap()) {
            out_ << YAML::BeginMap;
            for (const auto& entry : node) {
                if (needs_explicit_form(entry.first)) out_ << YAML::LongKey;
                out_ << YAML::Key;
                write(entry.first);
                out_ << YAML::Value;
                write(entry.second);
            }
            out_ << YAML::EndMap;
        } else {
            out_ << YAML::BeginSeq;
            for (const auto& item : node) write(item);
            out_ << YAML::EndSeq;
        }
    }

private:
    void write_scalar(const YAML::Node& node) {
        if (node.IsScalar() && quoted_when_written(node.Scalar())) {
            write_tag(node);
            text(node.Scalar());
        } else if (node.IsScalar() && node.Tag() == "!") {
            // Quoted where it was read, so text: written plain, "1.5", "true" or "~" would read back as a number, a
            // boolean or null. yaml-cpp's emitter drops the quotes unless told.
            out_ << YAML::DoubleQuoted << node.Scalar();
        } else {
            out_ << node;  // a scalar or null, with its tag
        }
    }

    // "?" and "!" are what a parser gives an untagged node, plain or quoted: no tag to write.
    void write_tag(const YAML::Node& node) {
        const std::string& tag = node.Tag();
        if (!tag.empty() && tag != "?" && tag != "!") out_ << YAML::VerbatimTag(tag);
    }

    // yaml-cpp gives a node no identity, but a parsed collection keeps its mark wherever it is referenced.
    using Identity = std::pair<int, int>;
    static std::optional<Identity> identity(const YAML::Node& node) {
        if (!(node.IsMap() || node.IsSequence()) || node.Mark().is_null()) return std::nullopt;
        return Identity{node.Mark().pos, static_cast<int>(node.Type())};
    }

    struct Shared {
        int count = 0;
        std::string anchor;
    };

    YAML::Emitter& out_;
    std::map<Identity, Shared> references_;
    int anchors_ = 0;
};

}  // namespace

void emit_extra(YAML::Emitter& out, const std::string& key, const YAML::Node& value) {
    ExtraWriter writer(out);
    out << YAML::BeginMap;
    if (key.size() > longest_implicit_key_bytes) out << YAML::LongKey;
    out << YAML::Key;
    writer.text(key);
    out << YAML::Value;
    writer.count_references(value);
    writer.write(value);
    out << YAML::EndMap;
}

}  // namespace grasp::dataset
