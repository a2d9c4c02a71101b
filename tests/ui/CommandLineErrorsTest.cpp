// Typical mistakes on the command line of catenary-cli and catenary-studio: each gives one line
// naming the problem, fails before any long computation, and leaves no misleading output; and the
// unattended exports of catenary-studio (--report, --dxf).
#include "UiTestSupport.h"

#include "io/ModelIO.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::ui::test;

namespace {

struct Outcome {
    int exitCode = -1;
    QString errors; // stderr
    qint64 ms = 0;
};

Outcome runProgram(const QString& program, const QStringList& arguments, int timeoutMs = 60000,
                   bool offscreen = false) {
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (offscreen || program == QStringLiteral(CATENARY_CLI_PATH)) {
        env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
        env.remove(QStringLiteral("DISPLAY"));
    }
    process.setProcessEnvironment(env);
    QElapsedTimer clock;
    clock.start();
    process.start(program, arguments);
    Outcome outcome;
    if (!process.waitForFinished(timeoutMs)) {
        process.kill();
        process.waitForFinished(5000);
        outcome.errors = QStringLiteral("timed out");
        return outcome;
    }
    outcome.exitCode = process.exitStatus() == QProcess::NormalExit ? process.exitCode() : -1;
    outcome.errors = QString::fromUtf8(process.readAllStandardError()).trimmed();
    outcome.ms = clock.elapsed();
    return outcome;
}

Outcome cli(const QStringList& arguments, int timeoutMs = 60000) {
    return runProgram(QStringLiteral(CATENARY_CLI_PATH), arguments, timeoutMs);
}

Outcome studio(const QStringList& arguments, int timeoutMs = 60000) {
    return runProgram(QStringLiteral(CATENARY_STUDIO_PATH), arguments, timeoutMs);
}

// The simple catenary cut to one second: a dynamic run of a moment.
QString shortModel(const QTemporaryDir& dir) {
    Model model = loadModel(samplePath("simple-catenary.json").toStdString());
    model.dynamics.duration = 1.0; // the snapshots are at 0.5 and 1 s
    const QString path = dir.filePath(QStringLiteral("short.json"));
    saveModel(model, path.toStdString());
    return path;
}

// The 250 km/h reference model cut to one second, coarse (as in TrainTest).
QString shortTrainModel(const QTemporaryDir& dir) {
    Model model = loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 1.0;
    model.dynamics.timeStep = 1e-3;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from = 15.0;
    model.analysis.to = 60.0;
    const QString path = dir.filePath(QStringLiteral("train.json"));
    saveModel(model, path.toStdString());
    return path;
}

// A copy of simple-catenary.json with one text replacement.
QString editedSample(const QTemporaryDir& dir, const char* name, const QByteArray& from, const QByteArray& to) {
    QFile in(samplePath("simple-catenary.json"));
    EXPECT_TRUE(in.open(QIODevice::ReadOnly));
    QByteArray text = in.readAll();
    EXPECT_TRUE(text.contains(from));
    text.replace(from, to);
    const QString path = dir.filePath(QString::fromLatin1(name));
    QFile out(path);
    EXPECT_TRUE(out.open(QIODevice::WriteOnly));
    out.write(text);
    return path;
}

// One line from the program itself (Qt may add its own warnings, e.g. about XDG_RUNTIME_DIR).
bool oneLine(const QString& text) {
    int own = 0;
    for (const QString& line : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        own += line.startsWith(QStringLiteral("catenary-")) ? 1 : 0;
    }
    return own == 1;
}

} // namespace

TEST(CliErrorsTest, OutputFolderThatIsAFileFailsBeforeTheRun) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("results"));
    QFile touch(file);
    ASSERT_TRUE(touch.open(QIODevice::WriteOnly));
    touch.close();
    // the full 250 km/h run takes about a minute: the error must come before it
    const Outcome out = cli({QStringLiteral("run"), samplePath("en50318-2002-250.json"), QStringLiteral("--out"), file},
                            30000);
    EXPECT_EQ(out.exitCode, 1);
    EXPECT_TRUE(oneLine(out.errors)) << out.errors.toStdString();
    EXPECT_TRUE(out.errors.contains(QStringLiteral("exists and is not a folder"))) << out.errors.toStdString();
    EXPECT_LT(out.ms, 20000);
}

TEST(CliErrorsTest, ModelMistakesNameTheField) {
    QTemporaryDir dir;
    const QString out = dir.filePath(QStringLiteral("out"));
    const Outcome typo = cli({QStringLiteral("run"),
                              editedSample(dir, "typo.json", "\"tension_N\": 16000", "\"tensoin_N\": 16000"),
                              QStringLiteral("--out"), out});
    EXPECT_EQ(typo.exitCode, 1);
    EXPECT_TRUE(oneLine(typo.errors));
    EXPECT_TRUE(typo.errors.contains(QStringLiteral("/sections/0/wires/0/tensoin_N: unknown key")))
        << typo.errors.toStdString();
    const Outcome negative = cli({QStringLiteral("run"),
                                  editedSample(dir, "negative.json", "\"tension_N\": 16000", "\"tension_N\": -16000"),
                                  QStringLiteral("--out"), out});
    EXPECT_EQ(negative.exitCode, 1);
    EXPECT_TRUE(negative.errors.contains(
        QStringLiteral("/sections/0/wires/0/tension_N: must be in [1, 1e+06] (got -16000)")))
        << negative.errors.toStdString();
    const Outcome missing = cli({QStringLiteral("run"), dir.filePath(QStringLiteral("none.json")),
                                 QStringLiteral("--out"), out});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.errors.contains(QStringLiteral("cannot read model file"))) << missing.errors.toStdString();
    EXPECT_FALSE(QFileInfo::exists(out)); // nothing computed, nothing written
}

TEST(CliErrorsTest, ReusedFolderKeepsOneSetOfResults) {
    QTemporaryDir dir;
    const QString model = shortModel(dir);
    const QString out = dir.filePath(QStringLiteral("out"));
    ASSERT_TRUE(QDir().mkpath(out));
    QFile own(QDir(out).filePath(QStringLiteral("notes.txt")));
    ASSERT_TRUE(own.open(QIODevice::WriteOnly));
    own.close();
    // a folder of the user's files and no results is not taken over by results
    const Outcome refused = cli({QStringLiteral("run"), model, QStringLiteral("--out"), out, QStringLiteral("--quiet")});
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(refused.errors.contains(QStringLiteral("holds files that are not results"))) << refused.errors.toStdString();
    EXPECT_EQ(QDir(out).entryList(QDir::Files | QDir::NoDotAndDotDot), QStringList{QStringLiteral("notes.txt")});
    ASSERT_TRUE(own.remove());
    EXPECT_EQ(cli({QStringLiteral("run"), model, QStringLiteral("--out"), out, QStringLiteral("--quiet")}).exitCode, 0);
    EXPECT_TRUE(QFileInfo::exists(QDir(out).filePath(QStringLiteral("probes.csv"))));
    ASSERT_TRUE(own.open(QIODevice::WriteOnly)); // the user's notes beside the results
    own.close();
    // statics into the same folder: the dynamic results of the first run go, the user's file stays
    EXPECT_EQ(cli({QStringLiteral("static"), model, QStringLiteral("--out"), out, QStringLiteral("--quiet")}).exitCode,
              0);
    EXPECT_TRUE(QFileInfo::exists(QDir(out).filePath(QStringLiteral("summary.json"))));
    EXPECT_FALSE(QFileInfo::exists(QDir(out).filePath(QStringLiteral("probes.csv"))));
    EXPECT_FALSE(QFileInfo::exists(QDir(out).filePath(QStringLiteral("snapshots.csv"))));
    EXPECT_TRUE(QFileInfo::exists(QDir(out).filePath(QStringLiteral("notes.txt"))));
}

TEST(CliErrorsTest, ReportChecksRangesCaseAndFolderFirst) {
    QTemporaryDir dir;
    const QString model = samplePath("en50318-2002-250.json"); // a full run would take a minute
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    const Outcome badCase = cli({QStringLiteral("report"), model, QStringLiteral("--ranges"),
                                 QStringLiteral("en50318-2002"), QStringLiteral("--case"), QStringLiteral("999 km/h"),
                                 QStringLiteral("--out"), pdf},
                                30000);
    EXPECT_EQ(badCase.exitCode, 1);
    EXPECT_TRUE(oneLine(badCase.errors)) << badCase.errors.toStdString();
    EXPECT_TRUE(badCase.errors.contains(QStringLiteral("--case"))) << badCase.errors.toStdString();
    const Outcome badRanges = cli({QStringLiteral("report"), model, QStringLiteral("--ranges"),
                                   QStringLiteral("no-such-ranges"), QStringLiteral("--out"), pdf},
                                  30000);
    EXPECT_EQ(badRanges.exitCode, 1);
    EXPECT_TRUE(badRanges.errors.contains(QStringLiteral("cannot find the ranges file 'no-such-ranges'")))
        << badRanges.errors.toStdString();
    const Outcome badFolder = cli({QStringLiteral("report"), model, QStringLiteral("--out"),
                                   dir.filePath(QStringLiteral("no-such-folder/report.pdf"))},
                                  30000);
    EXPECT_EQ(badFolder.exitCode, 1);
    EXPECT_TRUE(badFolder.errors.contains(QStringLiteral("does not exist"))) << badFolder.errors.toStdString();
    EXPECT_FALSE(QFileInfo::exists(pdf));

    // the bundled ranges by name, as validate takes them
    const Outcome named = cli({QStringLiteral("report"), shortTrainModel(dir), QStringLiteral("--ranges"),
                               QStringLiteral("en50318-2002"), QStringLiteral("--out"), pdf, QStringLiteral("--quiet")},
                              90000);
    EXPECT_EQ(named.exitCode, 0) << named.errors.toStdString();
    EXPECT_TRUE(QFileInfo(pdf).size() > 10 * 1024);
}

TEST(CommandLineTest, StudioBatchErrorsAreOneLine) {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    const Outcome typo = studio({editedSample(dir, "typo.json", "\"tension_N\": 16000", "\"tensoin_N\": 16000"),
                                 QStringLiteral("--run"), QStringLiteral("--screenshot"), png});
    EXPECT_EQ(typo.exitCode, 1);
    EXPECT_TRUE(typo.errors.contains(QStringLiteral("/sections/0/wires/0/tensoin_N: unknown key")))
        << typo.errors.toStdString();
    EXPECT_FALSE(QFileInfo::exists(png)); // no picture of an empty window
    const Outcome missing = studio({dir.filePath(QStringLiteral("none.json")), QStringLiteral("--screenshot"), png});
    EXPECT_EQ(missing.exitCode, 1);
    EXPECT_TRUE(missing.errors.contains(QStringLiteral("cannot read model file"))) << missing.errors.toStdString();
    // a run that fails (the analysis section is beyond the distance run): the reason, once
    Model unreached = loadModel(samplePath("en50318-2002-250.json").toStdString());
    unreached.dynamics.duration = 0.2;
    unreached.dynamics.timeStep = 1e-3;
    unreached.discretization.maxElementLength = 0.5;
    const QString unreachedFile = dir.filePath(QStringLiteral("unreached.json"));
    saveModel(unreached, unreachedFile.toStdString());
    const Outcome failed = studio({unreachedFile, QStringLiteral("--run"), QStringLiteral("--screenshot"), png});
    EXPECT_EQ(failed.exitCode, 1);
    EXPECT_TRUE(oneLine(failed.errors)) << failed.errors.toStdString();
    EXPECT_TRUE(failed.errors.contains(QStringLiteral("analysis section"))) << failed.errors.toStdString();
    const Outcome noResults = studio({shortModel(dir), QStringLiteral("--report"),
                                      dir.filePath(QStringLiteral("r.pdf"))});
    EXPECT_EQ(noResults.exitCode, 2);
    EXPECT_TRUE(noResults.errors.contains(QStringLiteral("--run"))) << noResults.errors.toStdString();
}

TEST(CommandLineTest, StudioWithoutOpenGlSaysSoInsteadOfCrashing) {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    const Outcome offscreen = runProgram(QStringLiteral(CATENARY_STUDIO_PATH),
                                         {samplePath("simple-catenary.json"), QStringLiteral("--screenshot"), png},
                                         30000, true);
    EXPECT_EQ(offscreen.exitCode, 2); // not a crash
    EXPECT_TRUE(offscreen.errors.contains(QStringLiteral("xvfb-run"))) << offscreen.errors.toStdString();
    EXPECT_FALSE(QFileInfo::exists(png));
    const Outcome help = runProgram(QStringLiteral(CATENARY_STUDIO_PATH), {QStringLiteral("--help")}, 30000, true);
    EXPECT_EQ(help.exitCode, 0);
}

TEST(CommandLineTest, StudioExportsReportAndDrawing) {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    const QString dxf = dir.filePath(QStringLiteral("line.dxf"));
    const Outcome out = studio({shortTrainModel(dir), QStringLiteral("--run"), QStringLiteral("--report"), pdf,
                                QStringLiteral("--dxf"), dxf},
                               90000);
    EXPECT_EQ(out.exitCode, 0) << out.errors.toStdString();
    QFile report(pdf);
    ASSERT_TRUE(report.open(QIODevice::ReadOnly));
    EXPECT_TRUE(report.readAll().startsWith("%PDF"));
    QFile drawing(dxf);
    ASSERT_TRUE(drawing.open(QIODevice::ReadOnly));
    EXPECT_TRUE(drawing.readAll().contains("DROPPERS"));
}

TEST(CommandLineTest, StudioRunsAModelProblemUnattended) {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("mp2.png"));
    const Outcome out = studio({QStringLiteral("--model-problem"), QStringLiteral("2"), QStringLiteral("--size"),
                                QStringLiteral("1280x720"), QStringLiteral("--screenshot"), png},
                               90000);
    EXPECT_EQ(out.exitCode, 0) << out.errors.toStdString();
    const QImage image(png);
    EXPECT_EQ(image.size(), QSize(1280, 720));
    EXPECT_GT(distinctColours(image), 50);
    const Outcome bad = studio({QStringLiteral("--model-problem"), QStringLiteral("4"), QStringLiteral("--screenshot"),
                                dir.filePath(QStringLiteral("bad.png"))});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.errors.endsWith(QStringLiteral("--model-problem expects 1, 2 or 3"))) << bad.errors.toStdString();
}
