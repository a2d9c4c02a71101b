#pragma once
// dynamics.bin of a result folder (docs/output-format.md, "dynamics.bin"): the whole dynamic
// result of a run (DynamicResult) in a compact binary file, so that a reopened folder shows the
// animation, the dropper states, the pantograph histories and every chart of the run without
// running it again. Little-endian, an 8-byte magic, a JSON header with the scalars and the list
// of arrays, then the arrays (float64, float32 frames, uint8 dropper states), each padded to 8 bytes.

#include "dynamics/DynamicResult.h"

#include <cstdint>
#include <filesystem>
#include <string>

namespace catenary {

inline constexpr char kDynamicsFileName[] = "dynamics.bin";
inline constexpr int kDynamicsFileVersion = 1;
// 2 GiB: the etalon's file is a few MiB; a run at the step and frame limits of the model format
// with a mesh of 100 000 nodes stays below. The size is checked before anything is read.
inline constexpr std::uintmax_t kMaxDynamicsFileBytes = 2048ull * 1024ull * 1024ull;

std::string dynamicsFileContent(const DynamicResult& result);

// What the mesh the file belongs to has: frames and dropper states must fit it.
struct DynamicsFileShape {
    std::size_t nodes = 0;
    std::size_t droppers = 0;
};

// Reads and checks `file`: its size against the limit and against the header before the arrays
// are read, every count against the mesh and against each other, every number finite (except the
// lateral contact position, NaN without contact, and a clearance of +inf without droppers).
// Throws IoError naming the file, and the array or key and the index of a bad value.
DynamicResult readDynamicsFile(const std::filesystem::path& file, const DynamicsFileShape& shape);

} // namespace catenary
