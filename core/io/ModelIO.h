#pragma once
// Reading and writing the JSON model format (docs/model-format.md, schema in
// resources/schema/model.schema.json). Loading validates everything before any computing and
// throws ModelError naming the JSON path of the first problem found.
// Implemented in ModelReader.cpp, ModelValidator.cpp and ModelWriter.cpp; the keys, their
// bounds and their variants are in FieldTable.h.

#include "model/Model.h"

#include <filesystem>
#include <string>

namespace catenary {

inline constexpr int kModelFormatVersion = 1;
inline constexpr const char* kModelFormatName = "catenary-studio-model";

Model parseModel(const std::string& jsonText);
// A "contact_height_file" is read relative to `baseDirectory` (parseModel(text): the current
// folder; loadModel: the model file's folder).
Model parseModel(const std::string& jsonText, const std::filesystem::path& baseDirectory);
Model loadModel(const std::filesystem::path& file);
std::string serializeModel(const Model& model); // canonical JSON text, round-trips through parseModel
void saveModel(const Model& model, const std::filesystem::path& file); // atomic
// The autosave of a model being edited, which may have problems (an empty name, a dropper off its
// span): written and read back without validateModel; each key's own checks still apply.
std::string serializeModelUnvalidated(const Model& model);
Model parseModelUnvalidated(const std::string& jsonText, const std::filesystem::path& baseDirectory);

// Checks cross-field consistency (dropper inside its span, probes on existing wires, ...).
// parseModel calls it; editors can call it on a model built in memory.
void validateModel(const Model& model);

} // namespace catenary
