// Text put into XML or XHTML (the conformance suite's JUnit file, the evaluation's report page): the five special
// characters escaped, and the control characters XML 1.0 cannot hold at all dropped.
#pragma once

#include <string>
#include <string_view>

namespace grasp {

inline std::string xml_escaped(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        case '\'':
            out += "&#39;";
            break;
        default:
            if (static_cast<unsigned char>(c) >= 0x20 || c == '\n' || c == '\t') out += c;
        }
    }
    return out;
}

}  // namespace grasp
