#include "io/JsonParse.h"

#include "io/ModelError.h"
#include "util/JsonText.h"

#include <cctype>
#include <charconv>
#include <cstring>
#include <system_error>
#include <set>
#include <string>
#include <vector>

namespace catenary {

namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kMaxNesting = 64; // no valid input file nests deeper than about 8 levels

// nlohmann keeps the last of duplicate keys; a file with a key given twice is an error instead,
// since one of the two would be ignored silently.
class DuplicateKeyGuard {
public:
    bool operator()(Json::parse_event_t event, const Json& parsed) {
        switch (event) {
        case Json::parse_event_t::object_start:
        case Json::parse_event_t::array_start:
            if (m_frames.size() >= kMaxNesting) {
                throw ModelError(path(), "nested deeper than " + std::to_string(kMaxNesting) + " levels");
            }
            m_frames.push_back({event == Json::parse_event_t::array_start, 0, nextSegment(), {}, {}});
            break;
        case Json::parse_event_t::key: {
            Frame& frame = m_frames.back();
            const std::string& key = parsed.get_ref<const std::string&>();
            if (!frame.keys.insert(key).second) {
                throw ModelError(path() + "/" + jsonPointerToken(key), "duplicate key");
            }
            frame.lastKey = key;
            break;
        }
        case Json::parse_event_t::value:
            countItem();
            break;
        case Json::parse_event_t::object_end:
        case Json::parse_event_t::array_end:
            m_frames.pop_back();
            countItem();
            break;
        }
        return true;
    }

    // The pointer of the value being read: the container's path and the key or index after it.
    std::string pendingPath() const {
        if (m_frames.empty()) {
            return {};
        }
        const Frame& frame = m_frames.back();
        return path() + (frame.isArray ? "/" + std::to_string(frame.items) : "/" + jsonPointerToken(frame.lastKey));
    }

private:
    struct Frame {
        bool isArray = false;
        std::size_t items = 0; // arrays: items completed so far
        std::string segment;   // "/key" or "/index" of this container in its parent
        std::set<std::string> keys;
        std::string lastKey;
    };

    void countItem() {
        if (!m_frames.empty() && m_frames.back().isArray) {
            ++m_frames.back().items;
        }
    }

    std::string nextSegment() const {
        if (m_frames.empty()) {
            return {};
        }
        const Frame& parent = m_frames.back();
        return parent.isArray ? "/" + std::to_string(parent.items) : "/" + jsonPointerToken(parent.lastKey);
    }

    std::string path() const {
        std::string result;
        for (const Frame& frame : m_frames) {
            result += frame.segment;
        }
        return result;
    }

    std::vector<Frame> m_frames;
};

struct TextPosition {
    std::size_t line = 1, column = 1; // 1-based, columns in bytes
};

TextPosition positionOf(const std::string& text, std::size_t offset) {
    TextPosition p;
    for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
        if (text[i] == '\n') {
            ++p.line;
            p.column = 1;
        } else {
            ++p.column;
        }
    }
    return p;
}

// The first number literal outside strings that does not fit a double (the one the parser
// stopped at: it reads the text in order): its offset and text, or npos.
std::pair<std::size_t, std::string> firstOverflowingNumber(const std::string& text) {
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') {
                ++i;
            } else if (c == '"') {
                inString = false;
            }
            continue;
        }
        if (c == '"') {
            inString = true;
            continue;
        }
        if (c != '-' && !std::isdigit(static_cast<unsigned char>(c))) {
            continue;
        }
        std::size_t end = i;
        while (end < text.size() && std::strchr("+-.eE0123456789", text[end]) != nullptr) {
            ++end;
        }
        const std::string literal = text.substr(i, end - i);
        double value = 0.0; // from_chars: independent of the locale (the GUI sets one)
        const auto parsed = std::from_chars(literal.data(), literal.data() + literal.size(), value);
        const bool negativeExponent =
            literal.find("e-") != std::string::npos || literal.find("E-") != std::string::npos;
        if (parsed.ec == std::errc::result_out_of_range && !negativeExponent) { // not an underflow
            return {i, literal};
        }
        i = end - 1;
    }
    return {std::string::npos, {}};
}

} // namespace

nlohmann::ordered_json parseStrictJson(const std::string& text) {
    DuplicateKeyGuard guard;
    try {
        return Json::parse(text, [&guard](int /*depth*/, Json::parse_event_t event, Json& parsed) {
            return guard(event, parsed);
        });
    } catch (const Json::parse_error& e) {
        throw ModelError("", "invalid JSON: " + withoutJsonExceptionId(e.what()) + " (byte " +
                                 std::to_string(e.byte) + ")");
    } catch (const Json::out_of_range& e) {
        // a number too large for a double: name the key, the line and the column
        const auto [offset, literal] = firstOverflowingNumber(text);
        if (offset != std::string::npos) {
            const TextPosition at = positionOf(text, offset);
            throw ModelError(guard.pendingPath(), "number " + literal + " at line " + std::to_string(at.line) +
                                                      ", column " + std::to_string(at.column) +
                                                      " is too large for a double (magnitude above 1.8e308)");
        }
        throw ModelError(guard.pendingPath(), "invalid JSON: " + withoutJsonExceptionId(e.what()));
    } catch (const Json::exception& e) {
        throw ModelError("", "invalid JSON: " + withoutJsonExceptionId(e.what()));
    }
}

} // namespace catenary
