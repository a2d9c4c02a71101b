#include "ReportCommand.h"

#include "AssessmentRun.h"
#include "Commands.h"
#include "ReportWriter.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <QApplication>
#include "LineView3D.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

namespace catenary::cli {

namespace {

// One line per stage and per 25 %.
class StageProgress : public ProgressObserver {
public:
    explicit StageProgress(bool quiet) : m_quiet(quiet) {}
    void progress(std::string_view stage, double fraction, double) override {
        if (m_quiet) {
            return;
        }
        const int quarter = static_cast<int>(std::floor(fraction * 4.0));
        if (stage != m_stage || quarter != m_quarter) {
            m_stage = std::string(stage);
            m_quarter = quarter;
            std::fprintf(stderr, "%s: %d%%\n", m_stage.c_str(), 25 * quarter);
        }
    }

private:
    bool m_quiet;
    std::string m_stage;
    int m_quarter = -1;
};

bool haveDisplay() {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    return (display && *display) || (wayland && *wayland);
}

} // namespace

int reportCommand(const ReportCommandOptions& options, int argc, char** argv) {
    // The charts are rendered by widgets: a QApplication, on the offscreen platform without a display.
    if (!haveDisplay() && !std::getenv("QT_QPA_PLATFORM")) {
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    }
    ui::LineView3D::setDefaultSurfaceFormat();
    QApplication app(argc, argv);

    const Model model = loadModel(options.model);
    checkOutputFile(options.out);
    // --ranges takes a file or a bundled name, as for validate; a bad file or --case fails here,
    // before the run, instead of leaving a note in the report.
    const std::string rangesFile =
        options.ranges.empty() ? std::string() : dataFile("ranges", options.ranges).string();
    if (!rangesFile.empty() || !options.caseName.empty()) {
        const post::RangeSpec ranges = ui::loadRangesFile(QString::fromStdString(rangesFile));
        if (!options.caseName.empty() && !ranges.cases.contains(options.caseName)) {
            throw Error("--case: the ranges file has no case '" + options.caseName + "'");
        }
    }
    std::optional<post::CriteriaSpec> criteria;
    post::DesignChoice choice;
    if (!options.criteria.empty()) { // a bad file, supply or variant fails here, before the run
        criteria = post::loadCriteria(dataFile("criteria", options.criteria));
        choice.supply = options.supply;
        choice.variant = options.variant;
        choice.upliftAllowance = options.upliftAllowance;
        choice.upliftLimited = options.upliftLimited;
        post::checkDesignChoice(*criteria, choice);
    }
    StageProgress progress(options.quiet);
    const auto result =
        std::make_shared<const JobResult>(runJob(model, !options.staticOnly && model.dynamics.enabled, &progress));
    for (const RunWarning& w : result->warnings) { // also listed in the report
        std::fprintf(stderr, "warning: %s: %s\n", w.key.c_str(), w.message.c_str());
    }

    ui::ReportOptions report;
    report.modelFile = QString::fromStdString(options.model);
    report.rangesFile = QString::fromStdString(rangesFile);
    report.caseName = QString::fromStdString(options.caseName);
    if (criteria && result->contact) {
        report.design = post::assessDesign(*criteria, post::designInputs(model, *result->contact), choice);
    }
    if (ui::canRender3D()) {
        // printed 170 mm wide: at 840 pixels its labels print at about 7-8 pt and are not clipped
        report.view3D = ui::render3DPicture(model, result, QSize(840, 490));
    }
    QString error;
    if (!ui::writeReport(QString::fromStdString(options.out), model, *result, report, &error)) {
        std::fprintf(stderr, "catenary-cli: error: %s\n", qPrintable(error));
        return 1;
    }
    if (!options.quiet) {
        std::printf("report written to %s%s\n", options.out.c_str(),
                    report.view3D.isNull() ? " (without the 3D picture: no display)" : "");
    }
    return 0;
}

} // namespace catenary::cli
