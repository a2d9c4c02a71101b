#pragma once
// JSON text -> DOM for the project's input files (model, ranges): duplicate keys and nesting
// deeper than 64 levels are errors, and every error is a ModelError with the JSON pointer of
// the place (and the byte offset for syntax errors).

#include <nlohmann/json.hpp>

#include <string>

namespace catenary {

nlohmann::ordered_json parseStrictJson(const std::string& text); // keys in file order

} // namespace catenary
