#pragma once
// Atomic file writing: the content goes to a temporary file in the same folder, is flushed to
// disk and renamed over the target, so a reader never sees a half-written file.
//
// Only regular files are written. A target that exists and is something else (a folder, a device
// such as /dev/null, a FIFO, a socket) is refused with an IoError naming it, and left untouched.
// A symbolic link is written through: its target file is replaced (in the target's folder) and
// the link stays a link; a link to something that is not a regular file, or to nothing, is refused.

#include <filesystem>
#include <string>
#include <string_view>

namespace catenary {

// The file to write for `file`: `file` itself when it is missing or a regular file, the file a
// symbolic link points to (resolved) when it is a link to one. Throws IoError otherwise.
std::filesystem::path writableTarget(const std::filesystem::path& file);

// What `path` is when it exists and is not a regular file or a folder ("a character device",
// "a FIFO", ...), for messages; "" for a regular file, a folder or a missing path.
std::string specialFileKind(const std::filesystem::path& path);

void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

} // namespace catenary
