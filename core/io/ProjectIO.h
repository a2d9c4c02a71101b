#pragma once
// The optional "project" object of the model format: the title block of the report and the
// drawing (project, line, revision, author, date; all strings, all optional).

#include "model/Model.h"

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace catenary {

// Reads the object at `path` (a JSON pointer, for the errors); throws ModelError naming the
// offending key (an unknown key, a value that is not a string).
ProjectInfo readProjectInfo(const nlohmann::ordered_json& value, const std::string& path);

// The object with the non-empty fields only, in a fixed order.
nlohmann::ordered_json writeProjectInfo(const ProjectInfo& project);

// The optional "data_sources" object: JSON pointer -> note (strings). Throws ModelError naming
// the offending key (a value that is not a string, a key that is not a JSON pointer).
std::vector<DataSource> readDataSources(const nlohmann::ordered_json& value, const std::string& path);
nlohmann::ordered_json writeDataSources(const std::vector<DataSource>& sources);

} // namespace catenary
