#pragma once
// Resuming a study (`catenary-cli sweep --resume`): every finished case leaves a small result
// record, case-NNN/case-result.json, written atomically as its last step; the study folder holds
// sweep-study.json, the study's identity. A later run of the same study takes each case with a
// valid record (same study, same case model) from it and runs the others.

#include "study/Study.h"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace catenary::study {

inline constexpr const char* kCaseRecordName = "case-result.json";
inline constexpr const char* kStudyMarkerName = "sweep-study.json";

// Writes case-NNN/case-result.json (the folder must exist): the study and case hashes, the
// parameter values and the encoded result.
void writeCaseRecord(const PreparedStudy& study, const StudyCase& studyCase, const CaseResult& result,
                     const std::filesystem::path& outDir);
void removeCaseRecord(const PreparedStudy& study, const StudyCase& studyCase, const std::filesystem::path& outDir);

// The result of a finished case from its record, or why it cannot be taken (`reason`): there is
// none, it cannot be read, it is of another study or case, the case folder's model.json is not
// the one the record describes (the folder was written by another run since), or its values are
// not well-formed (a missing or non-numeric value, not finite, sigma < 0, Fm + 3 sigma not
// Fm + 3 sigma, min > max, a contact loss outside 0-100 %, pantographs other than the model's).
struct RecordCheck {
    std::optional<CaseResult> result;
    std::string reason; // empty when taken
};
RecordCheck checkCaseRecord(const PreparedStudy& study, const StudyCase& studyCase, const std::filesystem::path& outDir);
std::optional<CaseResult> readCaseRecord(const PreparedStudy& study, const StudyCase& studyCase,
                                         const std::filesystem::path& outDir);
// Empty when `r` is a well-formed result of `studyCase` (the value checks of checkCaseRecord).
std::string checkRecordValues(const StudyCase& studyCase, const CaseResult& r);

// sweep-study.json: the study hash, model, mode, seed, samples and parameters (written atomically).
void writeStudyMarker(const PreparedStudy& study, const std::filesystem::path& outDir);
// Throws catenary::Error when outDir holds the marker of another study (or an unreadable one);
// a folder without a marker is fine (nothing to resume, or records that will not match).
void checkResumable(const PreparedStudy& study, const std::filesystem::path& outDir);

// What a new sweep (without --resume) finds in its folder: the study it held (from its marker)
// and the case folders that are not cases of `study` (an older, larger or other study's).
struct FolderSurvey {
    bool otherStudy = false;       // a marker of a different study
    std::string described;         // "samples/x.json, mode grid, 12 cases" of the marker's study
    std::vector<std::filesystem::path> strayCases; // case-* folders that are not this study's
};
FolderSurvey surveyStudyFolder(const PreparedStudy& study, const std::filesystem::path& outDir);
// Removes the stray case folders (a new study replaces what the folder held).
void removeStrayCases(const FolderSurvey& survey);

struct ResumeSplit {
    std::vector<CaseResult> taken;   // from their records
    std::vector<std::size_t> toRun;  // 0-based indices into study.cases, in the order given
    std::vector<std::string> reasons; // per toRun entry: why its record was not taken
};
ResumeSplit splitForResume(const PreparedStudy& study, const std::vector<std::size_t>& indices,
                           const std::filesystem::path& outDir);

std::string hashText(std::uint64_t hash); // 16 hex digits

} // namespace catenary::study
