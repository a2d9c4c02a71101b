#include "io/InputFile.h"

#include "io/ModelError.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <system_error>
#include <vector>

namespace catenary {

namespace {

std::string mebibytes(std::uintmax_t bytes) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
    return buffer;
}

[[noreturn]] void refuse(const std::filesystem::path& file, const std::string& what,
                         const std::string& reason) {
    throw IoError("cannot read " + what + " '" + file.string() + "': " + reason);
}

} // namespace

void checkInputFile(const std::filesystem::path& file, const std::string& what) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec); // follows symbolic links
    if (ec || !fs::exists(status)) {
        refuse(file, what, ec ? ec.message() : std::string(std::strerror(ENOENT)));
    }
    if (fs::is_directory(status)) {
        refuse(file, what, "is a directory");
    }
    if (!fs::is_regular_file(status)) {
        refuse(file, what, "not a regular file (a device, a FIFO or a socket)");
    }
    const std::uintmax_t size = fs::file_size(file, ec);
    if (ec) {
        refuse(file, what, ec.message());
    }
    if (size > kMaxInputFileBytes) {
        refuse(file, what,
               "the file has " + mebibytes(size) + ", more than the limit of " +
                   mebibytes(kMaxInputFileBytes) + " for an input file");
    }
}

std::string readInputFile(const std::filesystem::path& file, const std::string& what) {
    checkInputFile(file, what);
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        refuse(file, what, std::strerror(errno));
    }
    std::string text;
    std::vector<char> buffer(1 << 16);
    while (in) {
        in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxInputFileBytes) {
            refuse(file, what,
                   "the file grew beyond the limit of " + mebibytes(kMaxInputFileBytes) +
                       " for an input file while it was read");
        }
    }
    if (in.bad()) {
        refuse(file, what, "read error");
    }
    return text;
}

} // namespace catenary
