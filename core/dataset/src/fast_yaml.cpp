#include "fast_yaml.hpp"

#include <cstring>

namespace grasp::dataset::fast_yaml {

namespace {
bool is_space(char c) { return c == ' '; }
bool is_line_end(char c) { return c == '\n' || c == '\r' || c == '\0'; }
bool is_flow_indicator(char c) { return c == ',' || c == '[' || c == ']' || c == '{' || c == '}'; }
// YAML's indicators. A plain scalar cannot start with one ("-", "?" and ":" can, before a non-space: "-1"); what
// starts with one is yaml-cpp's to read or refuse. Found by fuzz_dataset: keys starting with ',' were once taken.
bool is_indicator(char c) { return c != '\0' && std::strchr("-?:,[]{}#&*!|>'\"%@`", c) != nullptr; }
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Ref

const Node& Ref::node() const { return document_->node(index_); }

bool Ref::IsNull() const {
    if (!IsDefined() || node().kind != Node::Kind::scalar || !node().plain) return false;
    const std::string_view t = node().text;
    return t.empty() || t == "~" || t == "null" || t == "Null" || t == "NULL";
}

YAML::Mark Ref::Mark() const {
    YAML::Mark mark;
    if (IsDefined()) {
        mark.line = node().line;
        mark.column = node().column;
        mark.pos = static_cast<int>(node().source_begin);
    }
    return mark;
}

std::size_t Ref::size() const {
    if (!IsDefined()) return 0;
    return node().kind == Node::Kind::map ? node().child_count / 2 : node().child_count;
}

Ref Ref::operator[](std::size_t index) const {
    if (!IsSequence() || index >= node().child_count) return {};
    return {document_, document_->child(node(), static_cast<uint32_t>(index))};
}

Ref Ref::operator[](std::string_view key) const {
    if (!IsMap()) return {};
    const Node& map = node();
    for (uint32_t i = 0; i + 1 < map.child_count; i += 2) {
        const Node& k = document_->node(document_->child(map, i));
        if (k.kind == Node::Kind::scalar && k.text == key) return {document_, document_->child(map, i + 1)};
    }
    return {};
}

YAML::Node Ref::to_yaml() const {
    const Node& n = node();
    std::string_view source = document_->text().substr(n.source_begin, n.source_end - n.source_begin);
    // A block map starts at its first key: indent the first line like the rest so yaml-cpp sees one block.
    try {
        const YAML::Node loaded =
            YAML::Load(std::string(static_cast<std::size_t>(n.column), ' ') + std::string(source));
        // An empty value ("key:" and nothing) loads as a node that writes as nothing, not as null: found by
        // fuzz_dataset, whose formatted text then lost the key's colon.
        if (!loaded.IsDefined() || loaded.IsNull()) return YAML::Node(YAML::NodeType::Null);
        return loaded;
    } catch (const YAML::Exception&) {
        // Found by fuzz_dataset: text this reader took that yaml-cpp does not; yaml-cpp reads (and words) the file.
        throw Unsupported{};
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Document

void Document::adopt_children(Node& node, std::size_t mark) {
    node.first_child = static_cast<uint32_t>(children_.size());
    node.child_count = static_cast<uint32_t>(stack_.size() - mark);
    children_.insert(children_.end(), stack_.begin() + static_cast<std::ptrdiff_t>(mark), stack_.end());
    stack_.resize(mark);
}

Node Document::node_here(Node::Kind kind) const {
    Node node;
    node.kind = kind;
    node.line = line_;
    node.column = static_cast<int>(position_ - line_start_);
    node.source_begin = position_;
    return node;
}

uint32_t Document::add(Node node) {
    nodes_.push_back(std::move(node));
    return static_cast<uint32_t>(nodes_.size() - 1);
}

std::string_view Document::keep(std::string text) {
    unescaped_.push_back(std::move(text));
    return unescaped_.back();
}

void Document::advance() {
    if (text_[position_] == '\n') {
        ++line_;
        line_start_ = position_ + 1;
    }
    ++position_;
}

int Document::indentation() const {
    std::size_t p = line_start_;
    while (p < text_.size() && text_[p] == ' ') ++p;
    if (p < text_.size() && text_[p] == '\t') unsupported();
    return static_cast<int>(p - line_start_);
}

bool Document::next_content_line() {
    for (;;) {
        if (position_ >= text_.size()) return false;
        std::size_t p = line_start_;
        bool tab = false;
        while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\t' || text_[p] == '\r')) tab |= text_[p++] == '\t';
        if (p < text_.size() && text_[p] != '\n' && text_[p] != '#') {
            if (tab) unsupported();  // tabs in indentation: yaml-cpp says what is wrong
            position_ = p;
            return true;
        }
        const std::size_t end = text_.find('\n', p);
        if (end == std::string_view::npos) {
            position_ = text_.size();
            return false;
        }
        position_ = end;
        advance();
    }
}

void Document::skip_spaces(bool newlines_too) {
    for (;;) {
        const char c = peek();
        if (is_space(c) || (newlines_too && (c == '\n' || c == '\r'))) {
            advance();
        } else if (newlines_too && c == '#' &&
                   (position_ == 0 || text_[position_ - 1] == ' ' || text_[position_ - 1] == '\n')) {
            while (!is_line_end(peek())) advance();
        } else {
            return;
        }
    }
}

void Document::expect_line_end() {
    skip_spaces(false);
    if (peek() == '#') {
        while (!is_line_end(peek())) advance();
    }
    if (peek() == '\r') {
        advance();
        if (peek() != '\n') unsupported();  // a lone CR: yaml-cpp keeps it in the scalar, so it decides
    }
    if (peek() == '\n') {
        advance();
    } else if (peek() != '\0') {
        unsupported();
    }
}

void Document::for_each_entry(const std::function<void(Ref, Ref)>& entry) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") unsupported();  // a byte-order mark
    // peek() answers '\0' at the end of the text; a NUL inside it would read as an end that never advances.
    if (text_.find('\0') != std::string_view::npos) unsupported();
    if (text_.substr(0, 3) == "---") {
        const std::size_t end = text_.find('\n');
        if (text_.find_first_not_of(" \r", 3) != end) unsupported();  // "--- value" on the marker line
        position_ = end == std::string_view::npos ? text_.size() : end;
        if (position_ < text_.size()) advance();
    }
    while (next_content_line()) {
        if (indentation() != 0) unsupported();
        if (text_.substr(position_, 3) == "---" || text_.substr(position_, 3) == "...") unsupported();
        nodes_.clear();
        children_.clear();
        unescaped_.clear();
        const uint32_t key = parse_key();
        const uint32_t value = parse_value_after_colon(0);
        entry(Ref(this, key), Ref(this, value));
    }
}

uint32_t Document::parse_block_map(int indent) {
    const Nesting level(depth_);
    Node map;
    map.kind = Node::Kind::map;
    map.line = line_;
    map.column = indent;
    map.source_begin = position_;
    const std::size_t mark = stack_.size();
    while (next_content_line()) {
        const int here = indentation();
        if (here < indent) break;
        if (here > indent) unsupported();  // a continuation line or a misplaced key: yaml-cpp decides
        const uint32_t key = parse_key();
        const uint32_t value = parse_value_after_colon(indent);
        stack_.push_back(key);
        stack_.push_back(value);
        map.source_end = nodes_[value].source_end;
    }
    adopt_children(map, mark);
    return add(std::move(map));
}

uint32_t Document::parse_value_after_colon(int indent) {
    skip_spaces(false);
    if (is_line_end(peek()) || peek() == '#') {
        expect_line_end();
        const std::size_t empty_at = position_;
        const bool more = next_content_line();
        if (more && indentation() > indent) {
            if (peek() == '-' &&
                (position_ + 1 >= text_.size() || text_[position_ + 1] == ' ' || text_[position_ + 1] == '\n')) {
                unsupported();  // block sequence
            }
            return parse_block_map(indentation());
        }
        Node null;  // "key:" with nothing under it; located, like yaml-cpp does, at the token after it
        null.line = line_;
        null.column = more ? static_cast<int>(position_ - line_start_) : 0;
        null.source_begin = null.source_end = empty_at;
        return add(std::move(null));
    }
    const uint32_t value = parse_inline_value(false);
    expect_line_end();
    return value;
}

uint32_t Document::parse_key() {
    const char c = peek();
    uint32_t key;
    if (c == '"' || c == '\'') {
        key = parse_quoted();
    } else {
        if (is_indicator(c)) unsupported();
        key = parse_plain(false, true);
    }
    skip_spaces(false);
    if (peek() != ':') unsupported();
    advance();
    if (!is_line_end(peek()) && !is_space(peek())) unsupported();
    return key;
}

uint32_t Document::parse_inline_value(bool in_flow) {
    const char c = peek();
    if (c == '{') return parse_flow_map();
    if (c == '[') return parse_flow_sequence();
    if (c == '"' || c == '\'') return parse_quoted();
    const bool dash_in_scalar = c == '-' && !is_space(peek(1)) && !is_line_end(peek(1));  // "-1"
    if (is_indicator(c) && !dash_in_scalar) unsupported();
    return parse_plain(in_flow, false);
}

uint32_t Document::parse_flow_map() {
    const Nesting level(depth_);
    Node map = node_here(Node::Kind::map);
    advance();  // {
    skip_spaces(true);
    const std::size_t mark = stack_.size();
    while (peek() != '}') {
        uint32_t key;
        if (peek() == '"' || peek() == '\'') {
            key = parse_quoted();
        } else {
            if (is_indicator(peek()) || peek() == '\0') unsupported();
            key = parse_plain(true, true);
        }
        skip_spaces(true);
        if (peek() != ':') unsupported();
        advance();
        skip_spaces(true);
        const uint32_t value = parse_inline_value(true);
        stack_.push_back(key);
        stack_.push_back(value);
        skip_spaces(true);
        if (peek() == ',') {
            advance();
            skip_spaces(true);
        } else if (peek() != '}') {
            unsupported();
        }
    }
    advance();  // }
    map.source_end = position_;
    adopt_children(map, mark);
    return add(std::move(map));
}

uint32_t Document::parse_flow_sequence() {
    const Nesting level(depth_);
    Node sequence = node_here(Node::Kind::sequence);
    advance();  // [
    skip_spaces(true);
    const std::size_t mark = stack_.size();
    while (peek() != ']') {
        if (peek() == '\0' || peek() == ',') unsupported();
        stack_.push_back(parse_inline_value(true));
        skip_spaces(true);
        if (peek() == ',') {
            advance();
            skip_spaces(true);
        } else if (peek() != ']') {
            unsupported();
        }
    }
    advance();  // ]
    sequence.source_end = position_;
    adopt_children(sequence, mark);
    return add(std::move(sequence));
}

uint32_t Document::parse_quoted() {
    Node scalar = node_here(Node::Kind::scalar);
    scalar.plain = false;
    const char quote = peek();
    advance();
    const std::size_t start = position_;
    std::string unescaped;
    bool escaped = false;
    for (;;) {
        const char c = peek();
        if (is_line_end(c)) unsupported();  // multi-line quoted scalars are yaml-cpp's
        if (quote == '\'' && c == '\'') {
            if (position_ + 1 < text_.size() && text_[position_ + 1] == '\'') {
                unescaped += '\'';
                escaped = true;
                advance();
                advance();
                continue;
            }
            break;
        }
        if (quote == '"' && c == '"') break;
        if (quote == '"' && c == '\\') {
            const char next = position_ + 1 < text_.size() ? text_[position_ + 1] : '\0';
            const char* from = "\\\"/nt";
            const char* to = "\\\"/\n\t";
            const char* found = next ? std::strchr(from, next) : nullptr;
            if (found == nullptr) unsupported();
            unescaped += to[found - from];
            escaped = true;
            advance();
            advance();
            continue;
        }
        unescaped += c;
        advance();
    }
    scalar.text = escaped ? keep(std::move(unescaped)) : text_.substr(start, position_ - start);
    advance();  // closing quote
    scalar.source_end = position_;
    return add(std::move(scalar));
}

uint32_t Document::parse_plain(bool in_flow, bool is_key) {
    Node scalar = node_here(Node::Kind::scalar);
    std::size_t end = position_;
    for (;;) {
        const char c = peek();
        if (is_line_end(c)) break;
        if (c == ':' && (position_ + 1 >= text_.size() || is_space(text_[position_ + 1]) ||
                         is_line_end(text_[position_ + 1]) || (in_flow && is_flow_indicator(text_[position_ + 1])))) {
            if (!is_key) unsupported();  // "a: b: c"
            break;
        }
        if (c == '#' && position_ > 0 && is_space(text_[position_ - 1])) break;
        if (in_flow && is_flow_indicator(c)) break;
        if (c == '\t') unsupported();  // trailing, it is stripped, and "\t#" starts a comment: yaml-cpp decides
        advance();
        if (!is_space(c)) end = position_;
    }
    if (end == scalar.source_begin) unsupported();
    scalar.text = text_.substr(scalar.source_begin, end - scalar.source_begin);
    scalar.source_end = end;
    return add(std::move(scalar));
}

}  // namespace grasp::dataset::fast_yaml
