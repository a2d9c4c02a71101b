#include "study/CaseRecord.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "util/AtomicFile.h"
#include "util/NumberText.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <system_error>

namespace catenary::study {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kRecordFormat = "catenary-studio-case-result";
constexpr const char* kMarkerFormat = "catenary-studio-sweep-study";
constexpr std::size_t kMaxRecordBytes = 1 << 20; // a record is a few hundred bytes; refuse anything odd

std::optional<std::string> readSmallFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec) || std::filesystem::file_size(file, ec) > kMaxRecordBytes || ec) {
        return std::nullopt;
    }
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    if (!in && !in.eof()) {
        return std::nullopt;
    }
    return text.str();
}

Json valuesOf(const PreparedStudy& study, const StudyCase& c) {
    Json values = Json::object();
    for (std::size_t p = 0; p < study.spec.parameters.size(); ++p) {
        const ParameterSpec& param = study.spec.parameters[p];
        values[param.path] = Json::parse(param.values[c.valueIndex[p]].json);
    }
    return values;
}

std::filesystem::path recordPath(const PreparedStudy& study, const StudyCase& c, const std::filesystem::path& out) {
    return out / caseFolder(study, c.number) / kCaseRecordName;
}

constexpr int kRecordVersion = 2; // 2: with the hash of the folder's model.json

// The hash of the case folder's model.json, none when it cannot be read.
std::optional<std::string> folderModelHash(const PreparedStudy& study, const StudyCase& c,
                                           const std::filesystem::path& out) {
    const std::optional<std::string> text = readSmallFile(out / caseFolder(study, c.number) / "model.json");
    return text ? std::optional<std::string>(hashText(hashOfText(*text))) : std::nullopt;
}

bool close(double a, double b) {
    return std::abs(a - b) <= 1e-9 * (1.0 + std::abs(a) + std::abs(b));
}

std::string checkPantograph(const PantographRow& p) {
    const std::string name = "pantograph " + p.name + ": ";
    if (!std::isfinite(p.mean) || !std::isfinite(p.std) || !std::isfinite(p.max) || !std::isfinite(p.min) ||
        !std::isfinite(p.statMax) || !std::isfinite(p.statMin) || !std::isfinite(p.contactLossPercent)) {
        return name + "a statistic is missing or not a finite number";
    }
    if (p.std < 0.0) {
        return name + "sigma " + formatNumber(p.std) + " N < 0";
    }
    if (!close(p.statMax, p.mean + 3.0 * p.std) || !close(p.statMin, p.mean - 3.0 * p.std)) {
        return name + "Fm + 3 sigma and Fm - 3 sigma do not follow from Fm and sigma";
    }
    if (p.min > p.max || p.mean < p.min || p.mean > p.max) {
        return name + "Fm, min and max out of order";
    }
    if (p.contactLossPercent < 0.0 || p.contactLossPercent > 100.0) {
        return name + "contact loss " + formatNumber(p.contactLossPercent) + " % outside 0-100 %";
    }
    return {};
}

} // namespace

std::string hashText(std::uint64_t hash) {
    std::array<char, 24> buffer{};
    std::snprintf(buffer.data(), buffer.size(), "%016llx", static_cast<unsigned long long>(hash));
    return buffer.data();
}

void writeCaseRecord(const PreparedStudy& study, const StudyCase& studyCase, const CaseResult& result,
                     const std::filesystem::path& outDir) {
    Json j;
    j["format"] = kRecordFormat;
    j["version"] = kRecordVersion;
    j["study"] = hashText(study.studyHash);
    j["case_model"] = hashText(studyCase.modelHash);
    // what the results beside the record were computed from: a folder rewritten since differs
    j["model_json"] = folderModelHash(study, studyCase, outDir).value_or("");
    j["case"] = studyCase.number;
    j["values"] = valuesOf(study, studyCase);
    j["result"] = Json::parse(encodeResult(result));
    writeFileAtomically(recordPath(study, studyCase, outDir), j.dump(2) + "\n");
}

void removeCaseRecord(const PreparedStudy& study, const StudyCase& studyCase, const std::filesystem::path& outDir) {
    std::error_code ec;
    std::filesystem::remove(recordPath(study, studyCase, outDir), ec); // none is fine
}

std::string checkRecordValues(const StudyCase& studyCase, const CaseResult& r) {
    if (!r.ok || r.number != studyCase.number) {
        return "it does not describe a finished case " + std::to_string(studyCase.number);
    }
    std::vector<std::string> names;
    for (const PantographRow& p : r.pantographs) {
        names.push_back(p.name);
    }
    std::vector<std::string> expected;
    for (const PantographSpec& p : studyCase.model.train.pantographs) {
        expected.push_back(p.name);
    }
    if (names != expected) {
        return "its pantographs (" + std::to_string(names.size()) + ") are not the model's (" +
               std::to_string(expected.size()) + ")";
    }
    for (const PantographRow& p : r.pantographs) {
        if (std::string problem = checkPantograph(p); !problem.empty()) {
            return problem;
        }
    }
    if (!expected.empty() && (!r.maxUpliftAtSupports || !std::isfinite(*r.maxUpliftAtSupports))) {
        return "the uplift at the supports is missing";
    }
    if (r.uniformity) {
        const LineUniformity& u = *r.uniformity;
        if (!(u.worstU >= 0.0 && u.worstU <= 1.0 && u.meanU >= 0.0 && u.meanU <= u.worstU * (1 + 1e-12) &&
              u.worstRatio >= 1.0 && u.spans > 0)) {
            return "the elasticity uniformity is out of its range (0 <= mean u <= worst u <= 1, e_max/e_min >= 1)";
        }
    }
    if (!(r.wallSeconds >= 0.0)) {
        return "the wall time is not a number >= 0";
    }
    return {};
}

RecordCheck checkCaseRecord(const PreparedStudy& study, const StudyCase& studyCase, const std::filesystem::path& outDir) {
    RecordCheck check;
    const std::optional<std::string> text = readSmallFile(recordPath(study, studyCase, outDir));
    if (!text) {
        check.reason = "no result record (the case did not finish)";
        return check;
    }
    Json j;
    try {
        j = Json::parse(*text);
    } catch (const std::exception&) {
        check.reason = "its record is not valid JSON (damaged or half-written)";
        return check;
    }
    const auto field = [&](const char* key) { return j.is_object() && j.contains(key) ? j.at(key) : Json(); };
    if (field("format") != kRecordFormat) {
        check.reason = "its record is not a case result record";
    } else if (field("version") != kRecordVersion) {
        check.reason = "its record is of format version " + field("version").dump() + ", not " +
                       std::to_string(kRecordVersion);
    } else if (field("study") != hashText(study.studyHash)) {
        check.reason = "its record is of another study";
        // The model hash covers the base model and this case's values; the values are compared
        // too, so a record names its case even to a reader without the hash.
    } else if (field("case_model") != hashText(studyCase.modelHash) || field("case") != studyCase.number ||
               field("values") != valuesOf(study, studyCase)) {
        check.reason = "its record is of another case (other parameter values)";
    } else if (const std::optional<std::string> folderHash = folderModelHash(study, studyCase, outDir); !folderHash) {
        check.reason = "its folder has no readable model.json";
    } else if (field("model_json") != *folderHash ||
               *folderHash != hashText(hashOfText(serializeModel(studyCase.model)))) {
        check.reason = "its folder's model.json is not the case's model (written by another run since)";
    }
    if (!check.reason.empty()) {
        return check;
    }
    CaseResult r;
    try {
        r = decodeResult(field("result").dump());
    } catch (const std::exception& e) {
        check.reason = "its record is damaged (" + std::string(e.what()) + ")";
        return check;
    }
    check.reason = checkRecordValues(studyCase, r);
    if (check.reason.empty()) {
        check.result = std::move(r);
    } else {
        check.reason = "its record's values are not well-formed (" + check.reason + ")";
    }
    return check;
}

std::optional<CaseResult> readCaseRecord(const PreparedStudy& study, const StudyCase& studyCase,
                                         const std::filesystem::path& outDir) {
    return checkCaseRecord(study, studyCase, outDir).result;
}

void writeStudyMarker(const PreparedStudy& study, const std::filesystem::path& outDir) {
    Json j;
    j["format"] = kMarkerFormat;
    j["version"] = 1;
    j["study"] = hashText(study.studyHash);
    j["model"] = study.spec.model.string();
    j["mode"] = modeName(study.spec.mode);
    j["cases"] = study.cases.size();
    if (study.spec.mode == StudyMode::Random) {
        j["samples"] = study.spec.samples;
        j["seed"] = study.spec.seed;
    }
    Json params = Json::array();
    for (const ParameterSpec& p : study.spec.parameters) {
        params.push_back({{"path", p.path}, {"definition", p.distribution ? Json::parse(p.distribution->json)
                                                                          : Json(p.values.size())}});
    }
    j["parameters"] = params;
    std::filesystem::create_directories(outDir);
    writeFileAtomically(outDir / kStudyMarkerName, j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n");
}

void checkResumable(const PreparedStudy& study, const std::filesystem::path& outDir) {
    const std::filesystem::path marker = outDir / kStudyMarkerName;
    std::error_code ec;
    if (!std::filesystem::exists(marker, ec)) {
        return;
    }
    std::string found;
    if (const std::optional<std::string> text = readSmallFile(marker)) {
        try {
            const Json j = Json::parse(*text);
            if (j.at("format") == kMarkerFormat) {
                found = j.at("study").get<std::string>();
            }
        } catch (const std::exception&) {
            found.clear();
        }
    }
    if (found.empty()) {
        throw Error("cannot resume in " + outDir.string() + ": " + marker.string() + " cannot be read");
    }
    if (found != hashText(study.studyHash)) {
        throw Error("cannot resume in " + outDir.string() + ": it holds the results of a different study (its model, "
                    "mode, seed or parameters differ); choose another folder or run without --resume");
    }
}

FolderSurvey surveyStudyFolder(const PreparedStudy& study, const std::filesystem::path& outDir) {
    FolderSurvey survey;
    if (const std::optional<std::string> text = readSmallFile(outDir / kStudyMarkerName)) {
        try {
            const Json j = Json::parse(*text);
            survey.otherStudy = j.at("study") != hashText(study.studyHash);
            survey.described = j.at("model").get<std::string>() + ", mode " + j.at("mode").get<std::string>();
            if (j.contains("cases")) {
                survey.described += ", " + std::to_string(j.at("cases").get<std::size_t>()) + " cases";
            }
        } catch (const std::exception&) {
            survey.otherStudy = true;
            survey.described = "an unreadable " + std::string(kStudyMarkerName);
        }
    }
    std::vector<std::string> mine;
    for (const StudyCase& c : study.cases) {
        mine.push_back(caseFolder(study, c.number));
    }
    std::sort(mine.begin(), mine.end());
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(outDir, ec)) {
        const std::string name = entry.path().filename().string();
        const bool caseName = name.size() > 5 && name.starts_with("case-") &&
                              std::all_of(name.begin() + 5, name.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (caseName && entry.is_directory(ec) && !std::binary_search(mine.begin(), mine.end(), name)) {
            survey.strayCases.push_back(entry.path());
        }
    }
    std::sort(survey.strayCases.begin(), survey.strayCases.end());
    return survey;
}

void removeStrayCases(const FolderSurvey& survey) {
    for (const std::filesystem::path& folder : survey.strayCases) {
        std::error_code ec;
        std::filesystem::remove_all(folder, ec);
        if (ec) {
            throw IoError("cannot remove " + folder.string() + ": " + ec.message());
        }
    }
}

ResumeSplit splitForResume(const PreparedStudy& study, const std::vector<std::size_t>& indices,
                           const std::filesystem::path& outDir) {
    ResumeSplit split;
    for (const std::size_t i : indices) {
        RecordCheck check = checkCaseRecord(study, study.cases.at(i), outDir);
        if (check.result) {
            judgeCase(study, *check.result); // against the study's criteria of today
            split.taken.push_back(std::move(*check.result));
        } else {
            split.toRun.push_back(i);
            split.reasons.push_back(std::move(check.reason));
        }
    }
    return split;
}

} // namespace catenary::study
