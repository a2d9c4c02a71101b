#pragma once
// All-or-nothing replacement of a result folder (docs/output-format.md, "The result folder").
//
// The new content is written into a hidden staging folder beside the target, `.NAME.staging-PID-R`,
// flushed to disk, and swapped with the target in one step (renameat2 RENAME_EXCHANGE; on file
// systems without it, two renames through `.NAME.old-PID-R`). A reader of the target sees the
// complete old content or the complete new one, never a mix. Entries of the old folder that are
// not results (a user's notes, a subfolder) are kept: files are hard-linked into the staging
// folder before the swap, folders moved across after it. Leftovers of an interrupted replacement
// are cleaned up by the next one: results in them are deleted, anything else is moved back.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace catenary {

struct FolderFile {
    std::string name; // a plain file name inside the folder
    std::string content;
};

// True for the names of files the folder's writer owns (replaced or removed by a new write).
using OwnedName = std::function<bool(std::string_view name)>;

// True for `.NAME.tmpDIGITS`, the temporary file of writeFileAtomically for NAME.
bool isTemporaryOf(std::string_view name, const OwnedName& owned);

// Throws IoError when `dir` may not be replaced: it exists and is not a folder, or it holds visible
// entries and none is an owned file (a folder of the user's, such as the home folder, not of results).
void checkReplaceableFolder(const std::filesystem::path& dir, const OwnedName& owned);

// Replaces the content of `dir` by `files` plus the entries of the old `dir` that are not owned
// (see above). Creates `dir` (and its parents) when missing. When the parent of `dir` is not
// writable or `dir` is a mount point, no staging folder can be made: the files are then written
// in place, `lastFile` (the marker of a complete set) removed first and written last.
void replaceFolder(const std::filesystem::path& dir, const std::vector<FolderFile>& files,
                   const OwnedName& owned, const std::string& lastFile);

// Cleans up after interrupted replacements of `dir`: restores `dir` from an old folder when the
// process died between the two renames of the fallback, empties leftover staging and old folders
// (owned files deleted, other entries moved back into `dir`) and removes them, and deletes
// temporaries of owned files inside `dir`. Leftovers of a live process are not touched.
void recoverFolder(const std::filesystem::path& dir, const OwnedName& owned);

namespace detail {
// For tests: forces the two-rename fallback instead of RENAME_EXCHANGE.
void setForceRenameFallback(bool force);
// For tests: writes an existing folder in place, as when its parent is not writable.
void setForceInPlace(bool force);
} // namespace detail

} // namespace catenary
