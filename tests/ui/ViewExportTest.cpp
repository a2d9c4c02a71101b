// Export of every view (ui/ViewExport): catenary-studio --run --export-views DIR writes each
// chart as PNG and CSV, the tables as CSV and PNG, the 3D view and the elevation as PNG and
// index.csv; a DIR that is a file is refused with one line (under xvfb-run: CommandLine*).
#include "UiTestSupport.h"

#include "io/ModelIO.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::ui::test;

namespace {

// The 250 km/h reference model cut to 0.6 s, coarse, 20 frames a second.
Model shortReferenceModel() {
    Model model = loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 0.6;
    model.dynamics.timeStep = 1e-3;
    model.dynamics.frameRate = 20.0;
    model.discretization.maxElementLength = 1.0;
    model.analysis.from = 15.0;
    model.analysis.to = 60.0;
    model.snapshots.times.clear();
    return model;
}

QStringList lines(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QString::fromUtf8(file.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
}

} // namespace

TEST(CommandLineExportViewsTest, EveryViewIsWrittenWithAnIndex) {
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("short.json"));
    saveModel(shortReferenceModel(), model.toStdString());
    const QString out = dir.filePath(QStringLiteral("views"));
    QProcess process;
    process.start(QStringLiteral(CATENARY_STUDIO_PATH), {model, QStringLiteral("--run"), QStringLiteral("--size"),
                                                         QStringLiteral("800x450"), QStringLiteral("--export-views"), out});
    ASSERT_TRUE(process.waitForFinished(180000));
    ASSERT_EQ(process.exitCode(), 0) << process.readAllStandardError().toStdString();
    const QStringList index = lines(QDir(out).filePath(QStringLiteral("index.csv")));
    ASSERT_GT(index.size(), 1);
    EXPECT_EQ(index.front(), QStringLiteral("file,kind,shows"));
    QStringList listed;
    for (int i = 1; i < index.size(); ++i) {
        listed << index[i].section(QLatin1Char(','), 0, 0);
    }
    // the views, the tables and the charts of a run with a train
    for (const QString& name : {QStringLiteral("3d-view.png"), QStringLiteral("elevation.png"),
                                QStringLiteral("statistics.csv"), QStringLiteral("statistics.png"),
                                QStringLiteral("assessment.csv"), QStringLiteral("assessment.png")}) {
        EXPECT_TRUE(listed.contains(name)) << name.toStdString();
    }
    int charts = 0;
    for (const QString& name : listed) {
        SCOPED_TRACE(name.toStdString());
        const QString path = QDir(out).filePath(name);
        ASSERT_TRUE(QFileInfo(path).isFile());
        EXPECT_GT(QFileInfo(path).size(), 0);
        if (name.endsWith(QStringLiteral(".png"))) {
            const QImage image(path);
            ASSERT_FALSE(image.isNull());
            if (!name.startsWith(QStringLiteral("statistics")) && !name.startsWith(QStringLiteral("assessment")) &&
                !name.startsWith(QStringLiteral("design"))) {
                EXPECT_EQ(image.size(), QSize(800, 450)); // charts and views at the --size
            }
            EXPECT_GT(distinctColours(image), 5);
            charts += name.front().isDigit() ? 1 : 0;
        } else {
            EXPECT_GE(lines(path).size(), 2); // a header and rows
        }
    }
    EXPECT_GE(charts, 6); // wire heights, dropper lengths and forces, elasticity, contact force, histogram, ...
    // every file in the folder is listed (no temporary leftovers), index.csv itself too
    QStringList present = QDir(out).entryList(QDir::Files | QDir::Hidden);
    present.removeAll(QStringLiteral("index.csv"));
    present.sort();
    listed.sort();
    EXPECT_EQ(present, listed);

    // a DIR that is a regular file: one line, a non-zero exit code, before any run
    QProcess bad;
    bad.start(QStringLiteral(CATENARY_STUDIO_PATH), {model, QStringLiteral("--run"), QStringLiteral("--export-views"), model});
    ASSERT_TRUE(bad.waitForFinished(60000));
    EXPECT_NE(bad.exitCode(), 0);
    const QString error = QString::fromUtf8(bad.readAllStandardError()).trimmed().section(QLatin1Char('\n'), -1);
    EXPECT_TRUE(error.contains(QStringLiteral("it is a file, not a folder"))) << error.toStdString();
    // no run: nothing to show
    QProcess none;
    none.start(QStringLiteral(CATENARY_STUDIO_PATH),
               {model, QStringLiteral("--export-views"), dir.filePath(QStringLiteral("empty"))});
    ASSERT_TRUE(none.waitForFinished(60000));
    EXPECT_EQ(none.exitCode(), 2);
    EXPECT_TRUE(QString::fromUtf8(none.readAllStandardError()).contains(QStringLiteral("no run to show")));
}
