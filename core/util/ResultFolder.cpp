#include "util/ResultFolder.h"

#include "io/ModelError.h"
#include "util/AtomicFile.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <optional>
#include <random>
#include <sys/stat.h>
#include <unistd.h>

namespace catenary {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_forceRenameFallback{false};
std::atomic<bool> g_forceInPlace{false};

[[noreturn]] void failWith(const std::string& what, int err) {
    throw IoError(what + ": " + std::strerror(err));
}

// "PID-RANDOM", unique among the leftovers of live processes.
std::string uniqueSuffix() {
    std::random_device rd;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%08x", rd());
    return std::to_string(::getpid()) + "-" + buf;
}

bool isDirectoryEntry(const fs::path& p) {
    struct stat st {};
    return ::lstat(p.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

bool sameFile(const fs::path& a, const fs::path& b) {
    struct stat sa {
    }, sb{};
    return ::lstat(a.c_str(), &sa) == 0 && ::lstat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev &&
           sa.st_ino == sb.st_ino;
}

// An owned file (or its temporary) that a new write replaces; never a folder.
bool isOwnedFile(const fs::path& p, const OwnedName& owned) {
    const std::string name = p.filename().string();
    return (owned(name) || isTemporaryOf(name, owned)) && !isDirectoryEntry(p);
}

void syncFolder(const fs::path& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd >= 0) {
        ::fsync(fd); // best effort: some file systems refuse fsync on folders
        ::close(fd);
    }
}

bool processAlive(long pid) {
    if (pid <= 0) {
        return false;
    }
    if (pid == static_cast<long>(::getpid())) {
        return true;
    }
    return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// A staging or old folder of an earlier replacement of the folder `name`: ".NAME.staging-PID-R"
// or ".NAME.old-PID-R". Returns the process id, or nothing when `entry` is not one.
std::optional<long> leftoverPid(const std::string& entry, const std::string& name, bool& isOld) {
    const std::string prefix = "." + name + ".";
    if (entry.rfind(prefix, 0) != 0) {
        return std::nullopt;
    }
    std::string rest = entry.substr(prefix.size());
    if (rest.rfind("staging-", 0) == 0) {
        isOld = false;
        rest.erase(0, 8);
    } else if (rest.rfind("old-", 0) == 0) {
        isOld = true;
        rest.erase(0, 4);
    } else {
        return std::nullopt;
    }
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) {
        return std::nullopt;
    }
    return std::stol(rest.substr(0, dash));
}

// Empties a staging or old folder: owned files are deleted, hard links of files that `target`
// holds are dropped, other entries are moved into `target` when it has no entry of that name.
// Removes the folder when it ends up empty (it is kept, with what could not be placed, otherwise).
void disposeLeftover(const fs::path& leftover, const fs::path& target, const OwnedName& owned) {
    std::error_code ec;
    const bool haveTarget = isDirectoryEntry(target);
    std::vector<fs::path> entries;
    for (const fs::directory_entry& e : fs::directory_iterator(leftover, ec)) {
        entries.push_back(e.path());
    }
    for (const fs::path& p : entries) {
        const fs::path there = target / p.filename();
        const bool linkedThere = haveTarget && !isDirectoryEntry(p) && sameFile(p, there);
        if (isOwnedFile(p, owned) || linkedThere) {
            ::unlink(p.c_str()); // a result, or the user's file linked into the new folder
        } else if (haveTarget && !fs::exists(fs::symlink_status(there, ec))) {
            ::rename(p.c_str(), there.c_str()); // the user's entry goes back where it was
        }
    }
    ::rmdir(leftover.c_str()); // fails, and keeps it, when something could not be placed
}

// Hard-links every entry of `from` that is neither owned nor a folder into `to`.
void carryOver(const fs::path& from, const fs::path& to, const OwnedName& owned) {
    std::error_code ec;
    for (const fs::directory_entry& e : fs::directory_iterator(from, ec)) {
        const fs::path& p = e.path();
        if (isOwnedFile(p, owned) || isDirectoryEntry(p)) {
            continue; // folders are moved across after the swap
        }
        const fs::path link = to / p.filename();
        if (::linkat(AT_FDCWD, p.c_str(), AT_FDCWD, link.c_str(), 0) != 0) {
            failWith("cannot keep " + p.string() + " in the new result folder", errno);
        }
    }
    if (ec) {
        throw IoError("cannot read " + from.string() + ": " + ec.message());
    }
}

// Puts `staging` in the place of the existing `target`; returns where the old content now is.
fs::path swapIn(const fs::path& staging, const fs::path& target) {
#ifdef RENAME_EXCHANGE
    if (!g_forceRenameFallback) {
        if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, target.c_str(), RENAME_EXCHANGE) == 0) {
            return staging;
        }
        if (errno != EINVAL && errno != ENOSYS && errno != EOPNOTSUPP && errno != ENOTSUP) {
            failWith("cannot replace " + target.string(), errno);
        }
    }
#endif
    fs::path old = target.parent_path() / ("." + target.filename().string() + ".old-" + uniqueSuffix());
    if (::rename(target.c_str(), old.c_str()) != 0) {
        failWith("cannot replace " + target.string(), errno);
    }
    if (::rename(staging.c_str(), target.c_str()) != 0) {
        const int err = errno;
        ::rename(old.c_str(), target.c_str());
        failWith("cannot replace " + target.string(), err);
    }
    return old;
}

// The folder in place, when no staging folder beside it is possible: `lastFile` goes first and
// comes back last, so its presence still marks a complete set of files of one write.
void writeInPlace(const fs::path& target, const std::vector<FolderFile>& files, const OwnedName& owned,
                  const std::string& lastFile) {
    std::error_code ec;
    fs::remove(target / lastFile, ec);
    for (const FolderFile& f : files) {
        if (f.name != lastFile) {
            writeFileAtomically(target / f.name, f.content);
        }
    }
    std::vector<fs::path> stale;
    for (const fs::directory_entry& e : fs::directory_iterator(target, ec)) {
        const std::string name = e.path().filename().string();
        const bool written =
            std::any_of(files.begin(), files.end(), [&](const FolderFile& f) { return f.name == name; });
        if (!written && isOwnedFile(e.path(), owned)) {
            stale.push_back(e.path());
        }
    }
    for (const fs::path& p : stale) {
        fs::remove(p, ec);
    }
    for (const FolderFile& f : files) {
        if (f.name == lastFile) {
            writeFileAtomically(target / f.name, f.content);
        }
    }
}

fs::path resolveTarget(const fs::path& dir) {
    if (dir.empty()) {
        throw IoError("no output folder given");
    }
    std::error_code ec;
    fs::path p = fs::absolute(dir, ec).lexically_normal();
    if (!p.has_filename()) {
        p = p.parent_path(); // "out/"
    }
    const fs::path resolved = fs::weakly_canonical(p, ec); // a link to a folder: the folder
    if (!ec) {
        p = resolved;
    }
    if (p == p.root_path()) {
        throw IoError("the root folder cannot be an output folder");
    }
    return p;
}

bool isMountPoint(const fs::path& dir) {
    struct stat a {
    }, b{};
    return ::stat(dir.c_str(), &a) == 0 && ::stat(dir.parent_path().c_str(), &b) == 0 && a.st_dev != b.st_dev;
}

} // namespace

bool isTemporaryOf(std::string_view name, const OwnedName& owned) {
    const std::size_t pos = name.rfind(".tmp");
    if (name.size() < 2 || name.front() != '.' || pos == std::string_view::npos || pos < 2 ||
        pos + 4 == name.size() || name.find_first_not_of("0123456789", pos + 4) != std::string_view::npos) {
        return false;
    }
    return owned(name.substr(1, pos - 1));
}

void checkReplaceableFolder(const fs::path& dir, const OwnedName& owned) {
    std::error_code ec;
    const fs::file_status status = fs::status(dir, ec);
    if (!fs::exists(status)) {
        return;
    }
    if (!fs::is_directory(status)) {
        const std::string kind = specialFileKind(dir);
        throw IoError("output folder " + dir.string() + " exists and is not a folder (it is " +
                      (kind.empty() ? "a file" : kind) + "; left untouched)");
    }
    std::string foreign;
    for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
        if (isOwnedFile(e.path(), owned)) {
            return; // a folder of results, perhaps with the user's notes beside them
        }
        const std::string name = e.path().filename().string();
        if (foreign.empty() && name.front() != '.') {
            foreign = name; // hidden entries (a file manager's .directory) do not make it a user's folder
        }
    }
    if (!foreign.empty()) {
        throw IoError(
            "output folder " + dir.string() + " holds files that are not results (such as '" + foreign +
            "'); results replace the whole folder, so choose a new or empty folder or one of earlier "
            "results");
    }
}

void recoverFolder(const fs::path& dir, const OwnedName& owned) {
    const fs::path target = resolveTarget(dir);
    const fs::path parent = target.parent_path();
    const std::string name = target.filename().string();
    std::error_code ec;
    std::vector<fs::path> olds, stagings;
    for (const fs::directory_entry& e : fs::directory_iterator(parent, ec)) {
        bool isOld = false;
        const std::optional<long> pid = leftoverPid(e.path().filename().string(), name, isOld);
        if (pid && !processAlive(*pid) && isDirectoryEntry(e.path())) {
            (isOld ? olds : stagings).push_back(e.path());
        }
    }
    if (!fs::exists(fs::symlink_status(target, ec)) && !olds.empty()) {
        // died between the two renames of the fallback: the old folder is the complete result
        if (::rename(olds.front().c_str(), target.c_str()) == 0) {
            olds.erase(olds.begin());
        }
    }
    for (const auto* list : {&stagings, &olds}) {
        for (const fs::path& p : *list) {
            disposeLeftover(p, target, owned);
        }
    }
    if (isDirectoryEntry(target)) {
        std::vector<fs::path> temporaries;
        for (const fs::directory_entry& e : fs::directory_iterator(target, ec)) {
            if (isTemporaryOf(e.path().filename().string(), owned) && !isDirectoryEntry(e.path())) {
                temporaries.push_back(e.path());
            }
        }
        for (const fs::path& p : temporaries) {
            ::unlink(p.c_str());
        }
    }
}

void replaceFolder(const fs::path& dir, const std::vector<FolderFile>& files, const OwnedName& owned,
                   const std::string& lastFile) {
    const fs::path target = resolveTarget(dir);
    const fs::path parent = target.parent_path();
    std::error_code ec;
    fs::create_directories(parent, ec);
    if (ec) {
        throw IoError("cannot create output folder " + dir.string() + ": " + ec.message());
    }
    recoverFolder(target, owned);
    checkReplaceableFolder(target, owned);
    const bool exists = fs::exists(fs::symlink_status(target, ec));
    if (exists && (g_forceInPlace || isMountPoint(target))) {
        writeInPlace(target, files, owned, lastFile);
        return;
    }
    const fs::path staging = parent / ("." + target.filename().string() + ".staging-" + uniqueSuffix());
    if (::mkdir(staging.c_str(), 0777) != 0) {
        const int err = errno;
        if (exists && (err == EACCES || err == EPERM || err == ENAMETOOLONG)) {
            writeInPlace(target, files, owned, lastFile); // the parent is not writable, the folder is
            return;
        }
        failWith("cannot create output folder " + dir.string(), err);
    }
    fs::path old;
    try {
        if (exists) {
            fs::permissions(staging, fs::status(target).permissions(), ec);
        }
        for (const FolderFile& f : files) {
            if (f.name != lastFile) {
                writeFileAtomically(staging / f.name, f.content);
            }
        }
        for (const FolderFile& f : files) {
            if (f.name == lastFile) {
                writeFileAtomically(staging / f.name, f.content);
            }
        }
        if (exists) {
            carryOver(target, staging, owned);
        }
        syncFolder(staging);
        if (!exists) {
            if (::rename(staging.c_str(), target.c_str()) != 0) {
                failWith("cannot create output folder " + dir.string(), errno);
            }
        } else {
            old = swapIn(staging, target);
        }
    } catch (...) {
        disposeLeftover(staging, target, owned);
        throw;
    }
    syncFolder(parent);
    if (!old.empty()) {
        disposeLeftover(old, target, owned);
    }
}

namespace detail {
void setForceRenameFallback(bool force) {
    g_forceRenameFallback = force;
}
void setForceInPlace(bool force) {
    g_forceInPlace = force;
}
} // namespace detail

} // namespace catenary
