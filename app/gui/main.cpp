// catenary-studio [MODEL.json|RESULTS_FOLDER] [--compare RESULTS_FOLDER]... [--run] [--model-problem N]
//                 [--study STUDY.json] [--tab NAME] [--select ITEM] [--frame F] [--follow]
//                 [--size WxH] [--screenshot FILE.png] [--screenshot-during-run SECONDS]
//                 [--error-estimate] [--report FILE.pdf] [--dxf FILE.dxf]
//                 [--animation FILE.gif|FILE.mp4|FILE.webm|FILE.ogv] [--animation-view 3d|elevation]
//                 [--export-views DIR]
#include "AnimationExport.h"
#include "LineView3D.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ModelProblemPage.h"
#include "ModelTree.h"
#include "ReportWriter.h"
#include "StudyPanel.h"
#include "ViewExport.h"
#include "ViewPanel.h"

#include "util/AtomicFile.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QEventLoop>
#include <QFileInfo>
#include <QFile>
#include <QGuiApplication>
#include <QMap>
#include <QMessageBox>
#include <QSize>
#include <QTimer>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string_view>

namespace {

// --study: the keys of the study file on the Study page, run on the open model (or, without
// one, on the study's model), the page shown. False when it cannot be loaded or run.
bool runStudy(catenary::ui::MainWindow& window, const QString& studyFile, bool openStudyModel) {
    catenary::ui::StudyPanel* panel = window.studyPanel();
    if (openStudyModel) {
        try {
            const catenary::study::StudySpec spec = catenary::study::loadStudy(studyFile.toStdString());
            if (!window.openFile(QString::fromStdString(spec.model.string()))) {
                return false; // the error is printed
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "catenary-studio: %s\n", e.what());
            return false;
        }
    }
    window.showTab(QStringLiteral("study"));
    if (!panel->loadStudyFile(studyFile) || !panel->setRangesFile(QString()) || !panel->run()) {
        std::fprintf(stderr, "catenary-studio: %s\n", qPrintable(panel->lastError()));
        return false;
    }
    QEventLoop loop;
    bool cancelled = true;
    QObject::connect(panel, &catenary::ui::StudyPanel::finished, &loop, [&](bool wasCancelled) {
        cancelled = wasCancelled;
        loop.quit();
    });
    QObject::connect(panel, &catenary::ui::StudyPanel::failed, &loop, [&](const QString& message) {
        std::fprintf(stderr, "catenary-studio: %s\n", qPrintable(message));
        loop.quit();
    });
    loop.exec();
    return !cancelled;
}

// Without a display Qt aborts in the QApplication constructor. --help and --version need none;
// anything else gets a one-line hint instead of the abort: the exit code then, else 0.
int checkDisplay(int argc, char* argv[]) {
    const auto env = [](const char* name) {
        const char* value = std::getenv(name);
        return value != nullptr && *value != '\0';
    };
    if (env("DISPLAY") || env("WAYLAND_DISPLAY") || env("QT_QPA_PLATFORM")) {
        return 0;
    }
    bool onlyInformation = false, platformGiven = false;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg(argv[i]);
        onlyInformation = onlyInformation || arg == "-h" || arg == "--help" || arg == "--help-all" || arg == "-v" ||
                          arg == "--version";
        platformGiven = platformGiven || arg == "-platform" || arg == "--platform";
    }
    if (onlyInformation) {
        setenv("QT_QPA_PLATFORM", "offscreen", 1);
    } else if (!platformGiven) {
        std::fprintf(stderr, "catenary-studio: no display (DISPLAY is not set): run it on a desktop or under "
                             "xvfb-run -a (for a report without the window: catenary-cli report)\n");
        return 2;
    }
    return 0;
}

// The unattended switches (docs/user-guide.md, "Unattended use").
struct Options {
    QCommandLineOption run{QStringLiteral("run"), QStringLiteral("Run the model after loading it")};
    QCommandLineOption screenshot{QStringLiteral("screenshot"),
                                  QStringLiteral("Save the window as PNG once loaded (and run), then exit"),
                                  QStringLiteral("FILE.png")};
    QCommandLineOption duringRun{
        QStringLiteral("screenshot-during-run"),
        QStringLiteral("With --run: take the --screenshot this many seconds after the run starts (the --tab is shown "
                       "then), while the run goes, instead of after it"),
        QStringLiteral("SECONDS")};
    QCommandLineOption errorEstimate{
        QStringLiteral("error-estimate"),
        QStringLiteral("With --run: a dynamic run with the error estimate (Run > with error estimate)")};
    QCommandLineOption tab{
        QStringLiteral("tab"),
        QStringLiteral("Show a tab or chart: %1").arg(catenary::ui::MainWindow::tabNames().join(QStringLiteral(", "))),
        QStringLiteral("NAME")};
    QCommandLineOption select{
        QStringLiteral("select"),
        QStringLiteral("Select a model tree item for the editor: model, section, wire, pantograph-model, train, "
                       "pantograph, analysis, discretization, dynamics, geometry-deviations"),
        QStringLiteral("ITEM")};
    QCommandLineOption frame{QStringLiteral("frame"),
                             QStringLiteral("Show the animation frame at this fraction (0-1) of the run"),
                             QStringLiteral("F")};
    QCommandLineOption follow{QStringLiteral("follow"), QStringLiteral("3D view: follow the leading pantograph")};
    QCommandLineOption size{QStringLiteral("size"), QStringLiteral("Window size, e.g. 1200x700"),
                            QStringLiteral("WxH")};
    QCommandLineOption report{
        QStringLiteral("report"),
        QStringLiteral("Export the PDF report (File > Export report) once loaded and run, then exit; needs --run"),
        QStringLiteral("FILE.pdf")};
    QCommandLineOption dxf{
        QStringLiteral("dxf"), QStringLiteral("Export the DXF drawing (File > Export DXF) once loaded (and run), then exit"),
        QStringLiteral("FILE.dxf")};
    QCommandLineOption modelProblem{
        QStringLiteral("model-problem"),
        QStringLiteral("Run model problem N (1-3) with the three integrators on the model-problems page and show it"),
        QStringLiteral("N")};
    QCommandLineOption compare{
        QStringLiteral("compare"),
        QStringLiteral("Compare with the run in this results folder on the Compare tab (repeatable; the opened "
                       "folder or the run of --run comes first)"),
        QStringLiteral("RESULTS_FOLDER")};
    QCommandLineOption animation{
        QStringLiteral("animation"),
        QStringLiteral("Save the animation of the 3D view or the elevation (--animation-view; File > Export "
                       "animation) after --run, then exit; the extension chooses the format: .%1; the frames take "
                       "the --size and carry the time and the leading pantograph's position and span")
            .arg(catenary::ui::animationExtensions().join(QStringLiteral(", ."))),
        QStringLiteral("FILE")};
    QCommandLineOption animationView{
        QStringLiteral("animation-view"),
        QStringLiteral("The view of --animation: 3d (default) or elevation"), QStringLiteral("VIEW")};
    QCommandLineOption exportViews{
        QStringLiteral("export-views"),
        QStringLiteral("Export every view (File > Export all views: each chart as PNG and CSV, the statistics and "
                       "assessment tables as CSV and PNG, the 3D view and the elevation as PNG, index.csv) of the run "
                       "shown (--run or a results folder) into DIR at the --size (default 1600x900), then exit"),
        QStringLiteral("DIR")};
    QCommandLineOption study{
        QStringLiteral("study"),
        QStringLiteral("Run the parameter study of a study file (catenary-cli sweep) on the Study page: on MODEL.json "
                       "when given, else on the study's model"),
        QStringLiteral("STUDY.json")};

    void addTo(QCommandLineParser& parser) const {
        for (const QCommandLineOption* o : {&compare, &modelProblem, &study, &run, &duringRun, &errorEstimate, &tab,
                                            &select, &frame, &follow, &size, &screenshot, &report, &dxf, &animation,
                                            &animationView, &exportViews}) {
            parser.addOption(*o);
        }
    }
};

void describe(QCommandLineParser& parser) {
    parser.setApplicationDescription(
        QStringLiteral("Design and dynamic simulation of overhead contact lines\n"
                       "Examples:\n"
                       "  catenary-studio samples/en50318-2002-250.json\n"
                       "  xvfb-run -a catenary-studio samples/en50318-2002-250.json --run --tab contact "
                       "--screenshot contact.png --report en250.pdf --dxf en250.dxf"));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(QStringLiteral("model"),
                                 QStringLiteral("Model file (.json) or results folder (its model and saved run) to open"),
                                 QStringLiteral("[MODEL.json|RESULTS_FOLDER]"));
}

// --size WxH: false (and the message printed) when it is not of that form.
bool parseSize(const QString& text, QSize& size) {
    const QStringList parts = text.split(QLatin1Char('x'));
    if (parts.size() == 2 && parts[0].toInt() > 100 && parts[1].toInt() > 100) {
        size = QSize(parts[0].toInt(), parts[1].toInt());
        return true;
    }
    std::fprintf(stderr, "catenary-studio: --size expects WxH, e.g. 1200x700\n");
    return false;
}

// --run: runs the opened model and waits for it; with --screenshot-during-run the picture of
// the running job (the live contact-force chart) is taken while it goes. The run's success.
bool runModel(catenary::ui::MainWindow& window, const QCommandLineParser& parser, const Options& o,
              const bool& errorPrinted, bool& shotDuringRun) {
    QEventLoop loop;
    bool succeeded = false;
    QObject::connect(&window, &catenary::ui::MainWindow::runFinished, &loop, [&](bool result) {
        succeeded = result;
        loop.quit();
    });
    const bool dynamics = window.document()->model().dynamics.enabled;
    window.setErrorEstimate(parser.isSet(o.errorEstimate));
    if (parser.isSet(o.duringRun) && parser.isSet(o.screenshot)) {
        const int ms = static_cast<int>(1000.0 * std::max(0.0, parser.value(o.duringRun).toDouble()));
        QTimer::singleShot(ms, &window, [&window, &parser, &o] {
            if (parser.isSet(o.tab)) {
                window.showTab(parser.value(o.tab));
            }
        });
        QTimer::singleShot(ms + 300, &window, [&window, &parser, &o, &shotDuringRun] {
            shotDuringRun = window.saveScreenshot(parser.value(o.screenshot));
        });
    }
    if (window.startRun(dynamics)) {
        loop.exec();
    }
    if (!succeeded && !errorPrinted) {
        std::fprintf(stderr, "catenary-studio: the run did not succeed\n");
    }
    return succeeded;
}

// --select ITEM: the model tree item shown in the editor (a message when there is none).
void selectItem(catenary::ui::MainWindow& window, const QString& item) {
    using catenary::ui::ItemRef;
    const QMap<QString, ItemRef> refs{{QStringLiteral("model"), {ItemRef::Model}},
                                      {QStringLiteral("section"), {ItemRef::Section, 0}},
                                      {QStringLiteral("wire"), {ItemRef::Wire, 0, 0}},
                                      {QStringLiteral("pantograph-model"), {ItemRef::PantographModel, -1, 0}},
                                      {QStringLiteral("train"), {ItemRef::Train}},
                                      {QStringLiteral("pantograph"), {ItemRef::Pantograph, -1, 0}},
                                      {QStringLiteral("analysis"), {ItemRef::Analysis}},
                                      {QStringLiteral("discretization"), {ItemRef::Discretization}},
                                      {QStringLiteral("dynamics"), {ItemRef::Dynamics}},
                                      {QStringLiteral("geometry-deviations"), {ItemRef::GeometryDeviations}}};
    if (!refs.contains(item) || !window.tree()->select(refs.value(item))) {
        std::fprintf(stderr, "catenary-studio: cannot select '%s'\n", qPrintable(item));
    }
}

// --model-problem N: solves it on the model-problems page. 2 for a bad N, 1 when it failed, else 0.
int solveModelProblem(catenary::ui::MainWindow& window, const QString& text) {
    bool valid = false;
    const int problem = text.toInt(&valid);
    if (!valid || problem < 1 || problem > 3) {
        std::fprintf(stderr, "catenary-studio: --model-problem expects 1, 2 or 3\n");
        return 2;
    }
    catenary::ui::ModelProblemPage* page = window.modelProblems();
    page->setProblem(problem);
    window.showTab(QStringLiteral("problems"));
    QEventLoop loop;
    bool solved = false;
    QObject::connect(page, &catenary::ui::ModelProblemPage::finished, &loop, [&] {
        solved = true;
        loop.quit();
    });
    QObject::connect(page, &catenary::ui::ModelProblemPage::failed, &loop, [&](const QString& message) {
        std::fprintf(stderr, "catenary-studio: model problem %d: %s\n", problem, qPrintable(message));
        loop.quit();
    });
    page->run();
    if (page->isRunning()) {
        loop.exec();
    }
    return solved ? 0 : 1;
}

// --animation FILE: the 3D view's frames written; 0 on success, else 2 (the reason printed).
int exportAnimation(catenary::ui::MainWindow& window, const QString& file, const QSize& frameSize,
                    catenary::ui::AnimationView view) {
    if (window.viewPanel()->view()->frameCount() <= 0) {
        std::fprintf(stderr, "catenary-studio: --animation needs animation frames: add --run with a "
                             "dynamic run (dynamics enabled, frame_rate_Hz > 0)\n");
        return 2;
    }
    const catenary::ui::AnimationExportResult written = window.exportAnimation(file, frameSize, false, view);
    if (written.status != catenary::ui::AnimationExportResult::Written) {
        return 2; // the reason is printed
    }
    std::printf("catenary-studio: %s: %d frames of %dx%d, %lld bytes, in %.1f s (%.1f frames/s)\n", qPrintable(file),
                written.frames, written.size.width(), written.size.height(), static_cast<long long>(written.bytes),
                written.seconds, written.frames / std::max(written.seconds, 1e-3));
    return 0;
}

// The batch outputs once the window has settled: screenshot, report, DXF, animation. The exit
// code: 2 when one cannot be written, else 0 (1 when the run before had failed).
int writeBatchOutputs(catenary::ui::MainWindow& window, const QCommandLineParser& parser, const Options& o,
                      const QSize& frameSize, bool shotDuringRun, bool ok) {
    // let the window lay out and the 3D view render before grabbing
    QEventLoop settle;
    QTimer::singleShot(300, &settle, &QEventLoop::quit);
    settle.exec();
    if (parser.isSet(o.screenshot) && !shotDuringRun) {
        const QString file = parser.value(o.screenshot);
        QString error;
        if (!window.saveScreenshot(file, &error)) {
            std::fprintf(stderr, "catenary-studio: %s\n", qPrintable(error.isEmpty() ? "cannot write " + file : error));
            return 2;
        }
    }
    if (parser.isSet(o.report)) {
        if (!window.document()->results()) {
            std::fprintf(stderr, "catenary-studio: --report needs results: add --run\n");
            return 2;
        }
        if (!window.exportReport(parser.value(o.report))) {
            return 2; // the reason is printed
        }
    }
    if (parser.isSet(o.dxf) && !window.exportDxf(parser.value(o.dxf))) {
        return 2;
    }
    catenary::ui::AnimationView view = catenary::ui::AnimationView::View3D;
    catenary::ui::animationViewFor(parser.value(o.animationView), view); // checked before the run
    if (parser.isSet(o.animation) && exportAnimation(window, parser.value(o.animation), frameSize, view) != 0) {
        return 2;
    }
    if (parser.isSet(o.exportViews)) {
        const QString dir = parser.value(o.exportViews);
        const catenary::ui::ViewExportResult written =
            catenary::ui::exportAllViews(window, dir, frameSize.isEmpty() ? QSize(1600, 900) : frameSize);
        if (!written.ok) {
            std::fprintf(stderr, "catenary-studio: %s\n", qPrintable(written.error));
            return 2;
        }
        std::printf("catenary-studio: %s: %d files (index.csv lists them)\n", qPrintable(dir),
                    static_cast<int>(written.files.size()));
    }
    return ok ? 0 : 1;
}

// The window opened, run and shown as the switches say; the exit code in batch use, -1 to
// continue interactively. errorPrinted turns true once an error has gone to the terminal.
int openAndRun(catenary::ui::MainWindow& window, const QCommandLineParser& parser, const Options& o,
               const bool& errorPrinted) {
    const bool batch = parser.isSet(o.screenshot) || parser.isSet(o.report) || parser.isSet(o.dxf) ||
                       parser.isSet(o.animation) || parser.isSet(o.exportViews);
    window.setInteractive(!batch);
    window.setPersistent(!batch); // the autosave and the recent files are the interactive session's
    for (const QCommandLineOption* output : {&o.screenshot, &o.report, &o.dxf, &o.animation}) {
        try { // a device, FIFO or folder as an output fails before any run
            if (parser.isSet(*output)) {
                catenary::writableTarget(QFile::encodeName(parser.value(*output)).toStdString());
            }
        } catch (const std::exception& e) {
            std::fprintf(stderr, "catenary-studio: %s\n", e.what());
            return 2;
        }
    }
    QSize frameSize;
    if (parser.isSet(o.size)) {
        if (!parseSize(parser.value(o.size), frameSize)) {
            return 2;
        }
        window.resize(frameSize);
    }
    window.show();
    if (!batch) {
        window.offerRecovery();
    }
    bool ok = true;
    const QStringList files = parser.positionalArguments();
    if (!files.isEmpty()) {
        ok = window.openAtStart(files.front()); // keeps recovered edits of that file
        if (!ok && batch) {
            return 1; // the error is printed; a picture or report of the empty model would mislead
        }
    }
    bool shotDuringRun = false;
    if (ok && parser.isSet(o.run)) {
        ok = runModel(window, parser, o, errorPrinted, shotDuringRun);
        if (!ok && batch) {
            return 1;
        }
    }
    for (const QString& folder : parser.values(o.compare)) {
        if (!window.addComparison(folder)) {
            return 2; // the reason is printed
        }
    }
    if (parser.isSet(o.select)) {
        selectItem(window, parser.value(o.select));
    }
    if (parser.isSet(o.modelProblem)) {
        const int code = solveModelProblem(window, parser.value(o.modelProblem));
        if (code == 2 || (code != 0 && batch)) {
            return code;
        }
    }
    if (parser.isSet(o.study) && !runStudy(window, parser.value(o.study), files.isEmpty()) && batch) {
        return 1;
    }
    if (parser.isSet(o.tab) && !window.showTab(parser.value(o.tab))) {
        std::fprintf(stderr, "catenary-studio: unknown tab '%s'\n", qPrintable(parser.value(o.tab)));
        return 2;
    }
    if (parser.isSet(o.follow)) {
        window.viewPanel()->setFollowLeadingPantograph(true);
    }
    if (parser.isSet(o.frame)) {
        const double fraction = std::clamp(parser.value(o.frame).toDouble(), 0.0, 1.0);
        if (window.viewPanel()->view()->frameCount() > 0) {
            window.viewPanel()->showFrameAt(fraction);
        }
    }
    return batch ? writeBatchOutputs(window, parser, o, frameSize, shotDuringRun, ok) : -1;
}

} // namespace

int main(int argc, char* argv[]) {
    catenary::ui::LineView3D::setDefaultSurfaceFormat();
    if (const int code = checkDisplay(argc, argv); code != 0) {
        return code;
    }
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("CatenaryStudio"));
    QApplication::setApplicationName(QStringLiteral("catenary-studio"));
    QApplication::setApplicationDisplayName(QStringLiteral("Catenary Studio"));
    QApplication::setApplicationVersion(QStringLiteral(CATENARY_VERSION));

    QCommandLineParser parser;
    describe(parser);
    const Options options;
    options.addTo(parser);
    parser.process(app);
    if (!catenary::ui::canRender3D()) {
        // The 3D view is an OpenGL widget: the offscreen and minimal platforms crash in Qt when it is shown.
        std::fprintf(stderr, "catenary-studio: the '%s' platform has no OpenGL for the 3D view: run under xvfb-run -a "
                             "instead (for a report without the window: catenary-cli report)\n",
                     qPrintable(QGuiApplication::platformName()));
        return 2;
    }
    try {
        catenary::ui::AnimationFormat animationFormat = catenary::ui::AnimationFormat::Gif;
        if (parser.isSet(options.animation) &&
            !catenary::ui::animationFormatFor(parser.value(options.animation), animationFormat)) {
            std::fprintf(stderr, "catenary-studio: %s\n",
                         qPrintable(catenary::ui::unsupportedAnimationFormatMessage(parser.value(options.animation))));
            return 2; // before any run
        }
        catenary::ui::AnimationView animationView = catenary::ui::AnimationView::View3D;
        if (parser.isSet(options.animationView) &&
            !catenary::ui::animationViewFor(parser.value(options.animationView), animationView)) {
            std::fprintf(stderr, "catenary-studio: --animation-view '%s': expected %s\n",
                         qPrintable(parser.value(options.animationView)),
                         qPrintable(catenary::ui::animationViewNames().join(QStringLiteral(" or "))));
            return 2;
        }
        if (parser.isSet(options.exportViews)) {
            const QFileInfo dir(parser.value(options.exportViews));
            if (dir.exists() && !dir.isDir()) {
                std::fprintf(stderr, "catenary-studio: --export-views %s: it is a file, not a folder\n",
                             qPrintable(parser.value(options.exportViews)));
                return 2; // before any run
            }
        }
        catenary::ui::MainWindow window;
        // Errors go to the terminal too, on one line: in batch use there is no message box to read them in.
        bool errorPrinted = false;
        QObject::connect(&window, &catenary::ui::MainWindow::errorReported, &window,
                         [&errorPrinted](const QString& message) {
                             QString line = message;
                             line.replace(QLatin1Char('\n'), QStringLiteral("; "));
                             std::fprintf(stderr, "catenary-studio: %s\n", qPrintable(line));
                             errorPrinted = true;
                         });
        const int code = openAndRun(window, parser, options, errorPrinted);
        return code >= 0 ? code : QApplication::exec();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "catenary-studio: %s\n", e.what());
        QMessageBox::critical(nullptr, QStringLiteral("Catenary Studio"), QString::fromUtf8(e.what()));
        return 1;
    } catch (...) {
        std::fprintf(stderr, "catenary-studio: unknown error\n");
        return 1;
    }
}
