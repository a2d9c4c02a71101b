#pragma once
// Text of one Markdown table cell: '|' escaped, line breaks as spaces (names may hold both).

#include <string>
#include <string_view>

namespace catenary {

inline std::string markdownCell(std::string_view text) {
    std::string out;
    for (char c : text) {
        if (c == '|') {
            out += "\\|";
        } else if (c == '\n' || c == '\r') {
            out += ' ';
        } else {
            out += c;
        }
    }
    return out;
}

} // namespace catenary
