// A streaming parser for the YAML that datasets are written in: block maps, flow maps, flow sequences, plain and
// quoted scalars, comments. It hands over one top-level entry at a time, so memory stays flat for any file size.
// Anything outside that subset (anchors, tags, block scalars, block sequences, multi-line scalars, odd escapes) or
// malformed throws FastYaml::Unsupported, and the caller parses the whole file with yaml-cpp instead, which also
// gives the syntax error messages. Private to core/dataset/src.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace grasp::dataset::fast_yaml {

struct Unsupported {};

struct Node {
    enum class Kind : uint8_t { scalar, map, sequence };
    Kind kind = Kind::scalar;
    bool plain = true;  // an unquoted scalar (YAML's "?" tag)
    int line = 0;       // 0-based, like yaml-cpp's marks
    int column = 0;
    std::string_view text;                         // a scalar's value (unescaped)
    std::size_t source_begin = 0, source_end = 0;  // the node's bytes in the file, for re-parsing with yaml-cpp
    uint32_t first_child = 0;  // into Document's child list: map: key, value, key, value ...; sequence: items
    uint32_t child_count = 0;
};

class Document;

// A yaml-cpp-like view of one node, so the dataset reader can be written once for both parsers.
class Ref {
public:
    Ref() = default;
    Ref(const Document* document, uint32_t index) : document_(document), index_(index) {}

    bool IsDefined() const { return document_ != nullptr; }
    bool IsNull() const;
    bool IsScalar() const { return IsDefined() && node().kind == Node::Kind::scalar && !IsNull(); }
    bool IsMap() const { return IsDefined() && node().kind == Node::Kind::map; }
    bool IsSequence() const { return IsDefined() && node().kind == Node::Kind::sequence; }
    std::string Scalar() const { return std::string(scalar_view()); }
    std::string_view scalar_view() const {
        return IsDefined() && node().kind == Node::Kind::scalar ? node().text : std::string_view();
    }
    std::string Tag() const { return IsDefined() && node().kind == Node::Kind::scalar && !node().plain ? "!" : "?"; }
    YAML::Mark Mark() const;
    std::size_t size() const;
    Ref operator[](std::size_t index) const;
    Ref operator[](std::string_view key) const;
    explicit operator bool() const { return IsDefined(); }

    // Calls f(key, value) for each entry of a map, in order.
    template <class F>
    void for_each_entry(F&& f) const;

    // The node as yaml-cpp reads it (for unknown keys kept verbatim).
    YAML::Node to_yaml() const;

private:
    const Node& node() const;
    const Document* document_ = nullptr;
    uint32_t index_ = 0;
};

class Document {
public:
    explicit Document(std::string_view text) : text_(text) {}
    const Node& node(uint32_t index) const { return nodes_[index]; }
    uint32_t child(const Node& node, uint32_t i) const { return children_[node.first_child + i]; }
    std::string_view text() const { return text_; }

    // Calls `entry` for each top-level key and its value, in order. Throws Unsupported (see above).
    void for_each_entry(const std::function<void(Ref key, Ref value)>& entry);

private:
    uint32_t add(Node node);
    Node node_here(Node::Kind kind) const;  // a node starting at the current position
    std::string_view keep(std::string text);

    // Block structure.
    bool next_content_line();  // skips blank and comment lines; false at the end
    int indentation() const;
    uint32_t parse_block_map(int indent);
    uint32_t parse_value_after_colon(int indent);
    // One line's pieces.
    uint32_t parse_key();
    uint32_t parse_inline_value(bool in_flow);
    uint32_t parse_flow_map();
    uint32_t parse_flow_sequence();
    uint32_t parse_quoted();
    uint32_t parse_plain(bool in_flow, bool is_key);
    void skip_spaces(bool newlines_too);
    void expect_line_end();
    char peek(std::size_t ahead = 0) const {
        return position_ + ahead < text_.size() ? text_[position_ + ahead] : '\0';
    }
    void advance();
    [[noreturn]] static void unsupported() { throw Unsupported{}; }
    // Counts one level of nesting while it lives; deeper than any dataset is yaml-cpp's to judge (the recursion here
    // would overflow the stack on a hostile file).
    struct Nesting {
        explicit Nesting(int& depth) : depth_(depth) {
            if (++depth_ > max_depth) unsupported();
        }
        ~Nesting() { --depth_; }
        Nesting(const Nesting&) = delete;
        Nesting& operator=(const Nesting&) = delete;
        static constexpr int max_depth = 64;
        int& depth_;
    };
    int depth_ = 0;

    std::string_view text_;
    std::size_t position_ = 0;
    int line_ = 0;
    std::size_t line_start_ = 0;
    // Moves the children pushed on the stack since `mark` into the child list, as `node`'s.
    void adopt_children(Node& node, std::size_t mark);

    std::vector<Node> nodes_;
    std::vector<uint32_t> children_;
    std::vector<uint32_t> stack_;
    std::deque<std::string> unescaped_;
};

template <class F>
void Ref::for_each_entry(F&& f) const {
    if (!IsMap()) return;
    const Node& map = node();
    for (uint32_t i = 0; i + 1 < map.child_count; i += 2)
        f(Ref(document_, document_->child(map, i)), Ref(document_, document_->child(map, i + 1)));
}

}  // namespace grasp::dataset::fast_yaml
