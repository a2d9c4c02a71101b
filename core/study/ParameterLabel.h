#pragma once
// Readable names of model keys for axis titles and tables: a JSON pointer into the canonical
// model JSON such as "/train/speed_km_h" becomes "train speed [km/h]", from the names of the
// key and of the item holding it and from the unit suffix of the key (the convention of
// docs/model-format.md: _m, _N, _km_h, _Hz, _kg_per_m, _N_per_m, _s, ...).

#include <optional>
#include <string>
#include <vector>

namespace catenary::study {

// The unit of a key from its suffix ("N/m" for "stiffness_N_per_m"); empty when the key has
// no unit suffix ("max_iterations", "rho_inf").
std::string keyUnit(const std::string& key);
// The key without its unit suffix, its words separated by spaces ("time step" for "time_step_s").
std::string keyWords(const std::string& key);

// "train speed [km/h]", "dropper EA [N]", "wire tension [N]", "support MW stiffness [N/m]",
// "statics max iterations" (no unit). Array indices are left out; a pointer that is not a JSON
// pointer is returned as it is.
std::string parameterLabel(const std::string& pointer);

// A key of the model that holds a single number, for choosing a study parameter.
struct NumericKey {
    std::string pointer; // "/train/speed_km_h"
    std::string label;   // parameterLabel(pointer)
    double value = 0.0;  // its value in the model
};

// Every member of an object in `canonicalJson` (the serializeModel text) whose value is a
// number, in document order; numbers inside arrays of numbers (dropper positions, stagger) are
// left out. Throws nlohmann::json::parse_error for text that is not JSON.
std::vector<NumericKey> numericKeys(const std::string& canonicalJson);

// The number at `pointer` in `canonicalJson`; nullopt when the pointer is malformed, names no
// field or a field that is not a number.
std::optional<double> numberAt(const std::string& canonicalJson, const std::string& pointer);

} // namespace catenary::study
