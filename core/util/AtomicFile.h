#pragma once
// Atomic file writing: the content goes to a temporary file in the same folder, is flushed to
// disk and renamed over the target, so a reader never sees a half-written file.

#include <filesystem>
#include <string_view>

namespace catenary {

void writeFileAtomically(const std::filesystem::path& file, std::string_view content);

} // namespace catenary
