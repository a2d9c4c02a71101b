#pragma once
// Bounds and units of the model format's number keys, for editors: the same limits as the file
// validator, read from its field tables (io/FieldTable.h) instead of being restated.

#include <string>
#include <string_view>

namespace catenary {

struct FieldInfo {
    std::string pattern; // JSON pointer with '*' for array indices and names: "/sections/*/wires/*/tension_N"
    double minimum;      // -infinity when unbounded below
    double maximum;      // +infinity when unbounded above
    bool minimumOpen;    // the minimum itself is refused (> rather than >=)
    bool maximumOpen;
    bool integer;        // an integer key (a count, iterations)
    std::string unit;    // display unit from the key's suffix: "N", "kg/m", "km/h"; empty for a ratio
};

// The entry of a number key: `pointer` may name one field ("/sections/0/wires/1/tension_N") or
// be a pattern with '*' segments. nullptr for a key that is not a bounded number of the format.
const FieldInfo* fieldInfo(std::string_view pointer);

// The display unit a key's suffix gives ("tension_N" -> "N", "speed_km_h" -> "km/h").
std::string unitOfKey(std::string_view key);

} // namespace catenary
