#pragma once
// Small helpers for writing numbers in CSV and JSON text: shortest round-trip representation.

#include <charconv>
#include <string>

namespace catenary {

inline void appendNumber(std::string& out, double v) {
    char buf[32];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, res.ptr);
}

} // namespace catenary
