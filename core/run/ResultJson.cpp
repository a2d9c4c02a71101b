#include "run/ResultJson.h"

#include "io/JsonParse.h"
#include "io/ModelError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <vector>

namespace catenary {

namespace {

std::string mebibytes(std::uintmax_t bytes) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return buffer;
}

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& reason) {
    throw IoError("cannot read result file '" + file.string() + "': " + reason);
}

} // namespace

std::string readResultFile(const std::filesystem::path& file, std::uintmax_t limit) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (ec || !fs::exists(status)) {
        refuse(file, ec ? ec.message() : std::string(std::strerror(ENOENT)));
    }
    if (fs::is_directory(status)) {
        refuse(file, "is a directory");
    }
    if (!fs::is_regular_file(status)) {
        refuse(file, "not a regular file (a device, a FIFO or a socket)");
    }
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) {
        refuse(file, ec.message());
    }
    if (size > limit) {
        refuse(file, "the file has " + mebibytes(size) + ", more than the limit of " + mebibytes(limit) +
                         " for a file of a result folder");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        refuse(file, std::strerror(errno));
    }
    std::string text;
    text.reserve(static_cast<std::size_t>(size));
    std::vector<char> buffer(1 << 16);
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > limit) {
            refuse(file, "the file grew beyond the limit of " + mebibytes(limit) + " while it was read");
        }
    }
    if (in.bad()) {
        refuse(file, "read error");
    }
    return text;
}

json::Json parseResultJson(const std::string& text, const std::filesystem::path& file) {
    return readingFile(file, [&] { return parseStrictJson(text); });
}

std::int64_t wholeNumber(const json::Node& node, std::int64_t lo, std::int64_t hi) {
    const json::Json& v = node.json();
    node.expect(v.is_number_integer(), "an integer");
    if (v.is_number_unsigned() && v.get<std::uint64_t>() > static_cast<std::uint64_t>(hi)) {
        node.fail("integer out of range (got " + v.dump() + ", at most " + std::to_string(hi) + ")");
    }
    const std::int64_t value = v.get<std::int64_t>();
    if (value < lo || value > hi) {
        node.fail("integer out of range (got " + std::to_string(value) + ", expected " + std::to_string(lo) +
                  " to " + std::to_string(hi) + ")");
    }
    return value;
}

} // namespace catenary
