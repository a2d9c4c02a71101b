#include "io/JsonParse.h"

#include "io/ModelError.h"
#include "util/JsonText.h"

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
    } catch (const Json::exception& e) {
        // e.g. a number too large for a double
        throw ModelError("", "invalid JSON: " + withoutJsonExceptionId(e.what()));
    }
}

} // namespace catenary
