#pragma once
// Reading the project's input files (model, ranges, study): only regular files of at most
// kMaxInputFileBytes are read, so that /dev/zero, a FIFO or a huge file fails at once with a
// clear message instead of filling the memory.

#include <cstdint>
#include <filesystem>
#include <string>

namespace catenary {

// 64 MiB: the largest sample model is a few kB; a model of 10 000 spans with every key written
// out stays below 10 MiB.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64u * 1024u * 1024u;

// Throws IoError "cannot read <what> '<file>': <reason>" when the file is missing, a directory,
// not a regular file (device, FIFO, socket) or larger than kMaxInputFileBytes.
void checkInputFile(const std::filesystem::path& file, const std::string& what);

// checkInputFile, then the whole content (never more than kMaxInputFileBytes, even if the file
// grows while it is read).
std::string readInputFile(const std::filesystem::path& file, const std::string& what);

} // namespace catenary
