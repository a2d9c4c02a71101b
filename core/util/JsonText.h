#pragma once
// Small text helpers shared by the JSON readers (model, ranges, studies).

#include <string>
#include <string_view>

namespace catenary {

// One JSON pointer reference token (RFC 6901): '~' -> "~0", '/' -> "~1"; control characters,
// which no key of the format has, as \u00XX so that an error message stays one line.
inline std::string jsonPointerToken(std::string_view key) {
    std::string token;
    token.reserve(key.size());
    for (const char c : key) {
        if (c == '~') {
            token += "~0";
        } else if (c == '/') {
            token += "~1";
        } else if (static_cast<unsigned char>(c) < 0x20) {
            // a control character as \u00XX: a key with a line break still gives a one-line error
            static constexpr char kHex[] = "0123456789abcdef";
            token += "\\u00";
            token += kHex[(static_cast<unsigned char>(c) >> 4) & 0xf];
            token += kHex[static_cast<unsigned char>(c) & 0xf];
        } else {
            token += c;
        }
    }
    return token;
}

// "[json.exception.parse_error.101] parse error at ..." -> "parse error at ..."
inline std::string withoutJsonExceptionId(const char* what) {
    std::string text(what);
    if (!text.empty() && text.front() == '[') {
        const std::size_t end = text.find("] ");
        if (end != std::string::npos) {
            text.erase(0, end + 2);
        }
    }
    return text;
}

} // namespace catenary
