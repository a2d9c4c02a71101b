// The PDF report a designer hands to a client: the title block from the model's "project", the
// numbered tables of the model, vector charts (no bitmap per chart) with numbered captions, the 3D
// view at the largest uplift, the description in full; and the DXF drawing's units and title
// block. Reads the PDF back with poppler-utils (pdfimages, pdftotext).
#include "DesignCriteriaPanel.h"
#include "DxfExport.h"
#include "ReportWriter.h"
#include "UiTestSupport.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextDocument>
#include <gtest/gtest.h>
#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

// The EN 50318:2002 reference model at 250 km/h, one second of it, with a title block.
Model projectModel() {
    Model model = loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 1.0;
    model.dynamics.timeStep = 1e-3;
    model.dynamics.frameRate = 50.0;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from = 15.0;
    model.analysis.to = 60.0;
    model.project = {"Upgrade Northfield", "Line 42 km 10-16", "C", "J. Smith", "2026-12-16"};
    model.description += "\nSECOND PARAGRAPH: the end of the description.";
    return model;
}

std::shared_ptr<const JobResult> runOnce() {
    static const std::shared_ptr<const JobResult> result =
        std::make_shared<const JobResult>(runJob(projectModel(), true, nullptr));
    return result;
}

QString tool(const QString& program, const QStringList& arguments) {
    QProcess process;
    process.start(program, arguments);
    if (!process.waitForFinished(60000) || process.exitCode() != 0) {
        return QString();
    }
    return QString::fromUtf8(process.readAllStandardOutput());
}

bool havePoppler() {
    return !QStandardPaths::findExecutable(QStringLiteral("pdfimages")).isEmpty() &&
           !QStandardPaths::findExecutable(QStringLiteral("pdftotext")).isEmpty();
}

// The bitmaps `pdfimages -list` finds in the file (its table after two header lines).
int bitmapCount(const QString& pdf) {
    const QStringList lines = tool(QStringLiteral("pdfimages"), {QStringLiteral("-list"), pdf})
                                  .split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    return std::max(0, static_cast<int>(lines.size()) - 2);
}

// The text of the PDF, ligatures ("ﬁ") as their letters (NFKC).
QString pdfText(const QString& pdf) {
    return tool(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")})
        .normalized(QString::NormalizationForm_KC);
}

// The words of a text split at white space and after hyphens (where a line may break).
QSet<QString> words(const QString& text) {
    QSet<QString> set;
    QString spaced = text;
    spaced.replace(QLatin1Char('-'), QStringLiteral("- "));
    for (const QString& word : spaced.split(QRegularExpression(QStringLiteral("\\s+")), Qt::SkipEmptyParts)) {
        set.insert(word);
    }
    return set;
}

// Per page: how many lines of text it has in its body (without the header and the page number),
// how far down the body they reach (0..1), and whether it has a figure caption.
struct PageFill {
    int lines = 0;
    double bottom = 0.0;
    bool figure = false;
    bool startsWithCaption = false; // a figure's caption away from its figure
};
std::vector<PageFill> pageFills(const QString& pdf) {
    const QString html =
        tool(QStringLiteral("pdftotext"), {QStringLiteral("-bbox"), pdf, QStringLiteral("-")});
    const QRegularExpression pageTag(QStringLiteral("<page width=\"([\\d.]+)\" height=\"([\\d.]+)\">"));
    const QRegularExpression wordTag(QStringLiteral(
        "<word xMin=\"[\\d.]+\" yMin=\"([\\d.]+)\" xMax=\"[\\d.]+\" yMax=\"([\\d.]+)\">([^<]*)</word>"));
    std::vector<PageFill> pages;
    const QStringList parts = html.split(QStringLiteral("</page>"));
    for (const QString& part : parts) {
        const QRegularExpressionMatch page = pageTag.match(part);
        if (!page.hasMatch()) {
            continue;
        }
        const double mm = page.captured(2).toDouble() / 297.0; // points per mm
        PageFill fill;
        QSet<int> lines;
        QString previous;
        for (auto it = wordTag.globalMatch(part); it.hasNext();) {
            const QRegularExpressionMatch word = it.next();
            const double top = word.captured(1).toDouble() / mm, bottom = word.captured(2).toDouble() / mm;
            if (top < 20.0 || top > 277.0) {
                continue; // the header and the page number in the margins
            }
            lines.insert(qRound(bottom));
            fill.bottom = std::max(fill.bottom, (bottom - 20.0) / 257.0);
            const bool caption = previous == QStringLiteral("Figure") && word.captured(3).endsWith(':');
            fill.figure = fill.figure || caption;
            fill.startsWithCaption = fill.startsWithCaption || (caption && lines.size() == 1);
            previous = word.captured(3);
        }
        fill.lines = static_cast<int>(lines.size());
        pages.push_back(fill);
    }
    return pages;
}

} // namespace

TEST(ReportTest, VectorChartsTablesTitleBlockAndDescription) {
    ASSERT_TRUE(havePoppler()) << "pdfimages and pdftotext (poppler-utils) are needed";
    const Model model = projectModel();
    const auto result = runOnce();
    ASSERT_TRUE(result->contact.has_value());
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    ReportOptions options;
    options.modelFile = QStringLiteral("project.json");
    QString error;
    ASSERT_TRUE(writeReport(pdf, model, *result, options, &error)) << error.toStdString();

    // (a) the charts are vectors: no bitmap at all without a 3D picture
    EXPECT_EQ(bitmapCount(pdf), 0);
    const QString text = pdfText(pdf);
    ASSERT_FALSE(text.isEmpty());
    // every chart with data is a numbered figure with its caption on a figure page
    for (const char* caption :
         {"Wire heights along the line in the static state.", "Dropper forces in the static state.",
          "Contact force, filtered 0–20 Hz, against the pantograph position",
          "Histogram of the filtered contact force", "Power spectral density (Welch)",
          "Largest uplift of the contact wire at every support."}) {
        EXPECT_TRUE(text.contains(QString::fromUtf8(caption))) << caption;
    }
    const QRegularExpression figure(QStringLiteral("Figure (\\d+): "));
    int figures = 0;
    for (auto it = figure.globalMatch(text); it.hasNext();) {
        figures = std::max(figures, it.next().captured(1).toInt());
    }
    EXPECT_GE(figures,
              8); // heights, lengths, forces, elasticity, probes x2 (if any), contact, histogram, ...
    // (b) the tables, numbered and captioned
    for (const char* title :
         {"Table 1: Tension sections", "Wires", "Dropper patterns", "Supports", "Pantograph model",
          "Train: 250.0 km/h", "Damping, discretization, dynamics and analysis",
          "Static equilibrium and form-finding", "Run summary",
          "Statistics of the contact force in the analysis section",
          "Assessment of the contact force against the accepted ranges", "Dry friction Ff"}) {
        EXPECT_TRUE(text.contains(QString::fromUtf8(title))) << title;
    }
    // (c) the title block on page 1
    const QString page1 = text.left(text.indexOf(QLatin1Char('\f')));
    for (const char* entry : {"Project", "Upgrade Northfield", "Line 42 km 10-16", "Revision", "J. Smith",
                              "2026-12-16", "project.json"}) {
        EXPECT_TRUE(page1.contains(QString::fromUtf8(entry))) << entry;
    }
    // the description in full, before the model's tables and the figures
    EXPECT_TRUE(text.contains(QStringLiteral("SECOND PARAGRAPH: the end of the description.")));
    EXPECT_LT(text.indexOf(QStringLiteral("Description of the model")),
              text.indexOf(QStringLiteral("Table 1:")));
    EXPECT_TRUE(text.contains(QStringLiteral("Page 1 of")));
}

TEST(ReportTest, PictureOfTheViewIsTheOnlyBitmap) {
    ASSERT_TRUE(havePoppler());
    const Model model = projectModel();
    const auto result = runOnce();
    const UpliftFrame peak = maxUpliftFrame(*result);
    ASSERT_GE(peak.frame, 1); // not the first frame
    EXPECT_GT(peak.uplift, 0.005);
    // it is the largest contact-wire uplift over all frames in the analysis section (15-60 m)
    EXPECT_GE(peak.x, 15.0);
    EXPECT_LE(peak.x, 60.0);
    const DynamicResult& d = *result->dynamics;
    int inside = 0;
    for (const MeshWire& wire : result->mesh.wires) {
        for (std::size_t f = 0; wire.role == WireRole::Contact && f < d.frameTimes.size(); ++f) {
            for (int node : wire.nodes) {
                const double x = result->mesh.nodes[node].design.x();
                if (x >= 15.0 && x <= 60.0) {
                    ++inside;
                    ASSERT_LE(d.frameUz[f * d.frameNodes + node], peak.uplift);
                }
            }
        }
    }
    EXPECT_GT(inside, 1000);
    QImage picture(600, 350, QImage::Format_RGB32);
    picture.fill(Qt::darkCyan);
    ReportOptions options;
    options.view3D = picture;
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    ASSERT_TRUE(writeReport(pdf, model, *result, options));
    EXPECT_EQ(bitmapCount(pdf), 1);
    const QString text = pdfText(pdf).simplified();
    EXPECT_TRUE(text.contains(
        QStringLiteral("3D view at the largest uplift of the contact wire in the analysis section: %1 mm")
            .arg(QString::number(1000.0 * peak.uplift, 'f', 1))))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("t = %1 s").arg(QString::number(peak.time, 'f', 3))));
}

// What a client reads: words whole, the verdict on page 1, one way of writing σ, no local folder,
// no page left nearly empty but for figures.
TEST(ReportTest, ClientReadyText) {
    ASSERT_TRUE(havePoppler());
    const Model model = projectModel();
    const auto result = runOnce();
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    ReportOptions options;
    options.modelFile = samplePath("en50318-2002-250.json"); // a path with its folder
    options.rangesFile = QStringLiteral(CATENARY_SOURCE_DIR "/resources/ranges/en50318-2002.json");
    ASSERT_TRUE(writeReport(pdf, model, *result, options));
    const QString text = pdfText(pdf);
    ASSERT_FALSE(text.isEmpty());

    // every word of the description whole: not broken in the middle nor after a "/"
    const QSet<QString> printed = words(text);
    for (const QString& word :
         words(QString::fromStdString(model.description).normalized(QString::NormalizationForm_KC))) {
        EXPECT_TRUE(printed.contains(word)) << word.toStdString();
    }
    for (const char* label : {"[kg/m]", "[N/m]", "pantograph", "Tensioning", "Encumbrance"}) {
        EXPECT_TRUE(printed.contains(QString::fromUtf8(label))) << label;
    }
    // page 1: what was assessed and the verdict
    const QString page1 = text.left(text.indexOf(QLatin1Char('\f')));
    for (const char* entry : {"Summary", "Verdict", "250.0 km/h", "Analysis section", "x = 15.0 to 60.0 m"}) {
        EXPECT_TRUE(page1.contains(QString::fromUtf8(entry))) << entry;
    }
    EXPECT_TRUE(page1.contains(QRegularExpression(QStringLiteral("(Pass|Fail): .* assessed values"))))
        << page1.toStdString();
    // σ throughout, no "sigma"; file names without their folder
    EXPECT_FALSE(text.contains(QStringLiteral("sigma"), Qt::CaseInsensitive));
    EXPECT_TRUE(text.contains(QStringLiteral("Fm + 3σ")));
    EXPECT_FALSE(text.contains(QStringLiteral(CATENARY_SOURCE_DIR)));
    EXPECT_FALSE(text.contains(QStringLiteral("/samples/")));
    EXPECT_FALSE(text.contains(QStringLiteral("/resources/")));
    EXPECT_TRUE(page1.contains(QStringLiteral("en50318-2002-250.json")));
    // no page nearly empty: a few lines at least, and all but the last filled to 40 %, unless
    // it holds a figure
    const std::vector<PageFill> pages = pageFills(pdf);
    ASSERT_GE(pages.size(), 4u);
    for (std::size_t p = 0; p < pages.size(); ++p) {
        EXPECT_FALSE(pages[p].startsWithCaption) << "page " << p + 1;
        if (pages[p].figure) {
            continue;
        }
        EXPECT_GE(pages[p].lines, 6) << "page " << p + 1;
        if (p + 1 < pages.size()) {
            EXPECT_GT(pages[p].bottom, 0.4) << "page " << p + 1;
        }
    }
}

// A table broken over pages repeats its header row at the top of the next page, and a row is
// never split (each row on one page).
TEST(ReportTest, TableHeaderRepeatsAfterAPageBreak) {
    ASSERT_TRUE(havePoppler());
    JobResult result = *runOnce();
    for (int i = 0; i < 150; ++i) {
        result.warnings.push_back({"/train/speed_km_h", "warning row " + std::to_string(i) + " of many"});
    }
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    ASSERT_TRUE(writeReport(pdf, projectModel(), result, ReportOptions{}));
    const QStringList pages = pdfText(pdf).split(QLatin1Char('\f'));
    int broken = 0;
    for (const QString& page : pages) {
        const qsizetype row = page.indexOf(QStringLiteral("warning row "));
        if (row < 0) {
            continue;
        }
        const qsizetype header = page.indexOf(QRegularExpression(QStringLiteral("Field +Warning")));
        EXPECT_GE(header, 0) << page.left(400).toStdString();
        EXPECT_LT(header, row);
        ++broken;
    }
    EXPECT_GE(broken, 2); // the table spans pages
    const QString text = pages.join(QString());
    for (int i = 0; i < 150; ++i) {
        EXPECT_EQ(text.count(QStringLiteral("warning row %1 of many").arg(i)), 1) << i;
    }
}

// Without a "project" no title block (no row of dashes); a speed the ranges have no case for
// is said so, not asked of the reader.
TEST(ReportTest, NoTitleBlockAndNotAssessedInWords) {
    Model model = projectModel();
    model.project = {};
    model.train.speed = 320.0 / 3.6;
    QTextDocument document;
    buildReportDocument(document, model, *runOnce(), ReportOptions{});
    const QString text = document.toPlainText();
    EXPECT_FALSE(text.contains(QStringLiteral("Revision")));
    EXPECT_FALSE(text.contains(QStringLiteral("(not saved)")));
    EXPECT_TRUE(
        text.contains(QStringLiteral("Not assessed against the EN 50318:2002 reference results (accepted "
                                     "ranges): they are given for 250 km/h and 300 km/h; this run is at "
                                     "320.0 km/h.")))
        << text.left(3000).toStdString();
    EXPECT_FALSE(text.contains(QStringLiteral("choose")));
    EXPECT_FALSE(
        text.contains(QStringLiteral("Assessment of the contact force against the accepted ranges")));
}

// A stitched line judged against the design criteria: the stitch wires named with their
// supports, the elasticity per span, the criteria with their confidences, the verdict on page 1.
TEST(ReportTest, StitchWiresUniformityAndDesignCriteria) {
    Model model = loadModel(samplePath("stitched-250.json").toStdString());
    model.dynamics.duration = 1.0;
    model.dynamics.timeStep = 1e-3;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from = 15.0;
    model.analysis.to = 60.0;
    const JobResult result = runJob(model, true, nullptr);
    ASSERT_TRUE(result.contact);
    ASSERT_TRUE(result.uniformity);
    ReportOptions options;
    post::DesignChoice choice;
    choice.upliftAllowance = 0.2;
    options.design = post::assessDesign(loadCriteriaFile(QString()), post::designInputs(model, *result.contact), choice);
    QTextDocument document;
    buildReportDocument(document, model, result, options);
    const QString text = document.toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Stitch wire SW in section open line: 18.0 m from clamp to clamp on the "
                                             "messenger, at supports 2, 3, 4, 5, 6, 7, 8, 9, 10")))
        << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Static elasticity of the contact wires per span of the analysis section")));
    EXPECT_TRUE(text.contains(QStringLiteral("design criteria met, none failed")));
    EXPECT_TRUE(text.contains(QStringLiteral("Simulation check (EN 50318 ranges")));
    EXPECT_TRUE(text.contains(QStringLiteral("≤ 130.6 N"))); // the AC limit at 250 km/h
    EXPECT_FALSE(text.contains(QStringLiteral("sigma")));
    // page 1: the design verdict before the description
    EXPECT_LT(text.indexOf(QStringLiteral("design criteria met")), text.indexOf(QStringLiteral("Description of the model")));
}

TEST(DxfExportTest, MetresAndTitleBlock) {
    Model model = projectModel();
    QTemporaryDir dir;
    const QString dxf = dir.filePath(QStringLiteral("line.dxf"));
    ASSERT_TRUE(writeDxf(dxf, model, nullptr));
    QFile file(dxf);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString data = QString::fromUtf8(file.readAll());
    // header variable, group code 70, value 6 (metres)
    EXPECT_TRUE(data.contains(QRegularExpression(QStringLiteral("\\$INSUNITS\\n +70\\n6\\n"))))
        << data.left(600).toStdString();
    EXPECT_LT(data.indexOf(QStringLiteral("$INSUNITS")), data.indexOf(QStringLiteral("ENTITIES")));
    // the title block: its entries as TEXT on layer TITLE
    for (const char* entry : {"PROJECT", "Upgrade Northfield", "LINE", "Line 42 km 10-16", "REVISION",
                              "AUTHOR", "J. Smith", "DATE", "2026-12-16", "MODEL", "UNITS"}) {
        EXPECT_TRUE(data.contains(QStringLiteral("\n  1\n%1\n").arg(QString::fromUtf8(entry)))) << entry;
    }
    EXPECT_TRUE(data.contains(QString::fromStdString("\n  1\n" + model.name + "\n")));
    EXPECT_TRUE(data.contains(QStringLiteral("metres; along the track 1:1, heights 10:1")));
    EXPECT_GE(data.count(QStringLiteral("\n  8\nTITLE\n")), 8 + 2 * 7); // frame lines and texts
    // without project keys the entries are dashes
    ASSERT_TRUE(writeDxf(dxf, loadModel(samplePath("simple-catenary.json").toStdString()), nullptr));
    QFile plain(dxf);
    ASSERT_TRUE(plain.open(QIODevice::ReadOnly));
    EXPECT_TRUE(plain.readAll().contains("PROJECT"));
}
