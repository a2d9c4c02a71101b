#include "io/ProjectIO.h"

#include "io/ModelError.h"

#include <array>

namespace catenary {

namespace {

struct ProjectKey {
    const char* key;
    std::string ProjectInfo::*member;
};

const std::array<ProjectKey, 5> kProjectKeys{{{"name", &ProjectInfo::name},
                                              {"line", &ProjectInfo::line},
                                              {"revision", &ProjectInfo::revision},
                                              {"author", &ProjectInfo::author},
                                              {"date", &ProjectInfo::date}}};

std::string typeName(const nlohmann::ordered_json& value) {
    if (value.is_null()) {
        return "null";
    }
    if (value.is_boolean()) {
        return "a boolean";
    }
    if (value.is_number()) {
        return "a number";
    }
    if (value.is_array()) {
        return "an array";
    }
    if (value.is_object()) {
        return "an object";
    }
    return "a string";
}

// A key as a JSON pointer token (RFC 6901): '~' as "~0", '/' as "~1".
std::string pointerToken(const std::string& key) {
    std::string token;
    for (char c : key) {
        token += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
    }
    return token;
}

} // namespace

ProjectInfo readProjectInfo(const nlohmann::ordered_json& value, const std::string& path) {
    if (!value.is_object()) {
        throw ModelError(path, "expected an object (got " + typeName(value) + ")");
    }
    ProjectInfo project;
    for (auto it = value.begin(); it != value.end(); ++it) {
        const ProjectKey* found = nullptr;
        for (const ProjectKey& key : kProjectKeys) {
            if (it.key() == key.key) {
                found = &key;
            }
        }
        const std::string keyPath = path + "/" + pointerToken(it.key());
        if (!found) {
            throw ModelError(keyPath, "unknown key (expected name, line, revision, author or date)");
        }
        if (!it.value().is_string()) {
            throw ModelError(keyPath, "expected a string (got " + typeName(it.value()) + ")");
        }
        project.*(found->member) = it.value().get<std::string>();
    }
    return project;
}

nlohmann::ordered_json writeProjectInfo(const ProjectInfo& project) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const ProjectKey& key : kProjectKeys) {
        if (!(project.*(key.member)).empty()) {
            object[key.key] = project.*(key.member);
        }
    }
    return object;
}

std::vector<DataSource> readDataSources(const nlohmann::ordered_json& value, const std::string& path) {
    if (!value.is_object()) {
        throw ModelError(path, "expected an object of JSON pointer -> note (got " + typeName(value) + ")");
    }
    std::vector<DataSource> sources;
    for (auto it = value.begin(); it != value.end(); ++it) {
        const std::string keyPath = path + "/" + pointerToken(it.key());
        if (it.key().empty() || it.key().front() != '/') {
            throw ModelError(keyPath, "expected a JSON pointer to a value of the model, e.g. \"/sections/0/wires/0/tension_N\"");
        }
        if (!it.value().is_string()) {
            throw ModelError(keyPath, "expected a string (got " + typeName(it.value()) + ")");
        }
        sources.push_back({it.key(), it.value().get<std::string>()});
    }
    return sources;
}

nlohmann::ordered_json writeDataSources(const std::vector<DataSource>& sources) {
    nlohmann::ordered_json object = nlohmann::ordered_json::object();
    for (const DataSource& source : sources) {
        object[source.pointer] = source.note;
    }
    return object;
}

} // namespace catenary
