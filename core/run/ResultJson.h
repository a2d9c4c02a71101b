#pragma once
// Reading the files of a result folder as hostile input (run/ResultReader, run/DynamicsFile): the
// size bounded before reading, the JSON strict (io/JsonParse), every value typed and finite, and
// every problem an IoError naming the file and the key ("summary.json: /pantographs/0/mean_N:
// expected a number (got a string)"), never the JSON library's own text.

#include "io/JsonNode.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace catenary {

// 256 MiB per text file of a result folder (summary.json, model.json, the CSV files): the
// etalon's largest file (contact.csv) has a few MiB.
inline constexpr std::uintmax_t kMaxResultTextBytes = 256ull * 1024ull * 1024ull;

// Throws IoError "cannot read result file '<file>': <reason>" for a missing file, a folder, a
// device or FIFO, a file above `limit` (checked before reading) or one that grows past it.
std::string readResultFile(const std::filesystem::path& file, std::uintmax_t limit = kMaxResultTextBytes);

// Strict JSON (duplicate keys, overflowing numbers refused); IoError naming the file.
json::Json parseResultJson(const std::string& text, const std::filesystem::path& file);

// An integer written as one (2.0 and "2" refused) within [lo, hi].
std::int64_t wholeNumber(const json::Node& node, std::int64_t lo, std::int64_t hi);

// Runs `read`, turning a ModelError (a key's problem) into an IoError "FILE: /key: problem".
template <class F> auto readingFile(const std::filesystem::path& file, F&& read) -> decltype(read()) {
    try {
        return read();
    } catch (const ModelError& e) {
        throw IoError(file.string() + ": " + e.what());
    }
}

} // namespace catenary
