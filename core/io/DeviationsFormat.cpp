#include "io/DeviationsFormat.h"

#include "io/InputFile.h"
#include "util/NumberText.h"

#include <charconv>
#include <string_view>

namespace catenary::modelformat {

namespace {

constexpr const char* kObject = "/geometry_deviations";

std::string_view trimmed(std::string_view text) {
    while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) {
        text.remove_prefix(1);
    }
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) {
        text.remove_suffix(1);
    }
    return text;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    while (true) {
        const std::size_t comma = line.find(',');
        fields.push_back(trimmed(line.substr(0, comma)));
        if (comma == std::string_view::npos) {
            return fields;
        }
        line.remove_prefix(comma + 1);
    }
}

// A survey value: a finite number within `bound`, else an error naming file, line and column.
double surveyNumber(std::string_view field, const Bound& bound, const std::string& where, const std::string& path) {
    double v = 0.0;
    const auto res = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || res.ec != std::errc() || res.ptr != field.data() + field.size()) {
        fail(path, where + ": '" + std::string(field) + "' is not a number");
    }
    if (!bound.contains(v)) {
        fail(path, where + ": must be " + bound.describe() + " (got " + formatNumber(v) + ")");
    }
    return v;
}

std::vector<HeightProfilePoint> readProfile(const Node& node) {
    std::vector<HeightProfilePoint> points;
    for (const Node& item : node.items()) {
        const std::vector<double> pair = item.numbers(kAnyValue);
        if (pair.size() != 2) {
            item.fail("expected 2 numbers [x_m, dz_m] (got " + std::to_string(pair.size()) + ")");
        }
        points.push_back({pair[0], pair[1]});
    }
    if (points.size() < 2) {
        node.fail("needs at least 2 points [x_m, dz_m] (got " + std::to_string(points.size()) + ")");
    }
    return points;
}

std::vector<HeightProfilePoint> readSurveyFile(const Node& node, const std::filesystem::path& baseDirectory) {
    const std::string& name = node.string();
    if (name.empty()) {
        node.fail("must not be empty (the name of a CSV file with the columns x_m,dz_m)");
    }
    const std::filesystem::path file = std::filesystem::path(name).is_absolute() ? std::filesystem::path(name)
                                                                                 : baseDirectory / name;
    std::string text;
    try {
        text = readInputFile(file, "survey file");
    } catch (const IoError& e) {
        node.fail(e.what());
    }
    return parseSurveyCsv(text, name, node.path());
}

} // namespace

std::vector<HeightProfilePoint> parseSurveyCsv(const std::string& text, const std::string& fileName,
                                               const std::string& path) {
    std::vector<HeightProfilePoint> points;
    std::string_view rest(text);
    if (rest.starts_with("\xEF\xBB\xBF")) {
        rest.remove_prefix(3); // the UTF-8 byte-order mark spreadsheets write before the header
    }
    for (std::size_t line = 1; !rest.empty(); ++line) {
        const std::size_t end = rest.find('\n');
        const std::string_view content = trimmed(rest.substr(0, end));
        rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
        const std::string where = fileName + ": line " + std::to_string(line);
        if (line == 1) {
            const std::vector<std::string_view> header = splitFields(content);
            if (header.size() != 2 || header[0] != "x_m" || header[1] != "dz_m") {
                fail(path, where + ": expected the header 'x_m,dz_m' (got '" + std::string(content) + "')");
            }
            continue;
        }
        if (content.empty()) {
            continue; // blank lines, a missing or an extra final line feed
        }
        const std::vector<std::string_view> fields = splitFields(content);
        if (fields.size() != 2) {
            fail(path, where + ": expected 2 fields x_m,dz_m (got " + std::to_string(fields.size()) + ")");
        }
        const double x = surveyNumber(fields[0], kCoordinate, where + ", column 1 (x_m)", path);
        const double dz = surveyNumber(fields[1], kProfileDeviation, where + ", column 2 (dz_m)", path);
        if (!points.empty() && !(x > points.back().x)) {
            fail(path, where + ", column 1 (x_m): x must increase strictly (got " + formatNumber(x) + " after " +
                           formatNumber(points.back().x) + ")");
        }
        points.push_back({x, dz});
    }
    if (text.empty()) {
        fail(path, fileName + ": the file is empty (expected the header 'x_m,dz_m' and at least 2 points)");
    }
    if (points.size() < 2) {
        fail(path, fileName + ": needs at least 2 points (got " + std::to_string(points.size()) + ")");
    }
    return points;
}

GeometryDeviationsSpec readGeometryDeviations(const Node& node, const std::filesystem::path& baseDirectory) {
    const ObjectReader r(node);
    r.checkKeys(keysOf(kGeometryDeviationFields, kAllKinds,
                       {"contact_height_profile", "contact_height_file", "distribution"}));
    GeometryDeviationsSpec spec;
    readFields(r, spec, kGeometryDeviationFields);
    if (const auto n = r.find("distribution")) {
        spec.distribution = n->choice(kDeviationDistributions);
    }
    const std::optional<Node> profile = r.find("contact_height_profile");
    const std::optional<Node> file = r.find("contact_height_file");
    if (profile && file) {
        file->fail("not allowed together with contact_height_profile (give one of them)");
    }
    if (profile) {
        spec.contactHeightProfile = readProfile(*profile);
    } else if (file) {
        spec.contactHeightProfile = readSurveyFile(*file, baseDirectory);
    }
    return spec;
}

void checkGeometryDeviations(const Model& model) {
    if (!model.geometryDeviations) {
        return;
    }
    const GeometryDeviationsSpec& spec = *model.geometryDeviations;
    checkFields(spec, kObject, kGeometryDeviationFields);
    checkChoice(std::string(kObject) + "/distribution", spec.distribution, kDeviationDistributions);
    const std::string profilePath = std::string(kObject) + "/contact_height_profile";
    if (spec.contactHeightProfile.size() == 1) {
        fail(profilePath, "needs at least 2 points [x_m, dz_m] (got 1)");
    }
    for (std::size_t i = 0; i < spec.contactHeightProfile.size(); ++i) {
        const HeightProfilePoint& p = spec.contactHeightProfile[i];
        const std::string itemPath = child(profilePath, i);
        checkNumber(child(itemPath, 0), p.x, kCoordinate);
        checkNumber(child(itemPath, 1), p.dz, kProfileDeviation);
        if (i > 0 && !(p.x > spec.contactHeightProfile[i - 1].x)) {
            fail(child(itemPath, 0), "x must increase strictly (got " + formatNumber(p.x) + " after " +
                                         formatNumber(spec.contactHeightProfile[i - 1].x) + ")");
        }
    }
    // Only form-finding moves the droppers' lower ends to the deviated heights: without it the
    // droppers keep their starting lengths and the heights would be neither design nor deviated.
    bool hasDroppers = false;
    for (const SectionSpec& section : model.sections) {
        hasDroppers = hasDroppers || !section.droppers.empty();
    }
    const bool aimsAtHeights = !spec.contactHeightProfile.empty() || spec.contactHeightSd > 0.0;
    if (aimsAtHeights && hasDroppers && !model.statics.formFinding) {
        const std::string key = spec.contactHeightProfile.empty() ? "/contact_height_sd_m" : "/contact_height_profile";
        fail(kObject + key, "needs statics.form_finding = true: the contact-wire height deviations at the droppers "
                            "are reached by form-finding the dropper lengths (without it the droppers keep their "
                            "starting lengths and the heights are not the ones asked for)");
    }
}

Json writeGeometryDeviations(const GeometryDeviationsSpec& spec) {
    Json j = Json::object();
    writeFields(j, spec, kGeometryDeviationFields);
    j["distribution"] = std::string(nameOf(spec.distribution, kDeviationDistributions));
    if (!spec.contactHeightProfile.empty()) {
        Json profile = Json::array();
        for (const HeightProfilePoint& p : spec.contactHeightProfile) {
            profile.push_back(Json::array({p.x, p.dz}));
        }
        j["contact_height_profile"] = std::move(profile);
    }
    return j;
}

} // namespace catenary::modelformat
