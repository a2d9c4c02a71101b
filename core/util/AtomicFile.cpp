#include "util/AtomicFile.h"

#include "io/ModelError.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace catenary {

namespace fs = std::filesystem;

namespace {

std::string kindOf(mode_t mode) {
    if (S_ISREG(mode)) {
        return "";
    }
    if (S_ISDIR(mode)) {
        return "a folder";
    }
    if (S_ISCHR(mode)) {
        return "a character device";
    }
    if (S_ISBLK(mode)) {
        return "a block device";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a regular file";
}

} // namespace

std::string specialFileKind(const fs::path& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 || S_ISDIR(st.st_mode)) {
        return "";
    }
    return kindOf(st.st_mode);
}

fs::path writableTarget(const fs::path& file) {
    struct stat st {};
    if (::lstat(file.c_str(), &st) != 0) {
        return file; // missing (or unreachable: the write names the reason)
    }
    if (S_ISREG(st.st_mode)) {
        return file;
    }
    if (!S_ISLNK(st.st_mode)) {
        throw IoError("cannot write " + file.string() + ": it is " + kindOf(st.st_mode) +
                      ", not a regular file (left untouched)");
    }
    struct stat target {};
    if (::stat(file.c_str(), &target) != 0) {
        throw IoError("cannot write " + file.string() + ": it is a symbolic link to a missing file");
    }
    if (!S_ISREG(target.st_mode)) {
        throw IoError("cannot write " + file.string() + ": it is a symbolic link to " + kindOf(target.st_mode) +
                      ", not to a regular file (left untouched)");
    }
    std::error_code ec;
    const fs::path resolved = fs::canonical(file, ec);
    if (ec) {
        throw IoError("cannot write " + file.string() + ": cannot follow the symbolic link: " + ec.message());
    }
    return resolved; // the link stays, its target gets the content
}

void writeFileAtomically(const fs::path& requested, std::string_view content) {
    const fs::path file = writableTarget(requested);
    const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
    std::random_device rd;
    const fs::path tmp = dir / ("." + file.filename().string() + ".tmp" + std::to_string(rd() % 1000000));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) {
        throw IoError("cannot write " + requested.string() + ": " + std::strerror(errno));
    }
    const char* data = content.data();
    std::size_t left = content.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, data, left);
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            const int err = errno;
            ::close(fd);
            ::unlink(tmp.c_str());
            throw IoError("cannot write " + requested.string() + ": " + std::strerror(err));
        }
        data += n;
        left -= static_cast<std::size_t>(n);
    }
    if (::fsync(fd) != 0 || ::close(fd) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw IoError("cannot write " + requested.string() + ": " + std::strerror(err));
    }
    if (::rename(tmp.c_str(), file.c_str()) != 0) {
        const int err = errno;
        ::unlink(tmp.c_str());
        throw IoError("cannot write " + requested.string() + ": " + std::strerror(err));
    }
}

} // namespace catenary
