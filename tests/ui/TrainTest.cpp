// Runs with a train: the pantograph, train and analysis editors with undo, the contact charts,
// the assessment table, the PDF report, the DXF drawing and the command line's `report`.
#include "AssessmentPanel.h"
#include "ChartView.h"
#include "DxfExport.h"
#include "EditorPanel.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ModelTree.h"
#include "ReportWriter.h"
#include "ResultsPanel.h"
#include "RunController.h"
#include "UiTestSupport.h"

#include "io/ModelIO.h"

#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QProcess>
#include <QPushButton>
#include <QProcessEnvironment>
#include <QScreen>
#include <QTableWidget>
#include <QTextBlock>
#include <QTemporaryDir>
#include <QTextDocument>
#include <QUndoStack>

#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>

#include <gtest/gtest.h>

#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

// The EN 50318:2002 reference model at 250 km/h, cut to one second and coarser, with the
// analysis section inside the distance the pantograph travels.
Model shortTrainModel() {
    Model model = loadModel(samplePath("en50318-2002-250.json").toStdString());
    model.dynamics.duration = 1.0;
    model.dynamics.timeStep = 1e-3;
    model.discretization.maxElementLength = 0.5;
    model.analysis.from = 15.0;
    model.analysis.to = 60.0;
    // a description of several paragraphs, longer than 600 characters: the notes on the sources
    for (const DataSource& source : model.dataSources) {
        model.description += "\n" + source.pointer + ": " + source.note;
    }
    return model;
}

int countOf(const QByteArray& data, const QByteArray& what) {
    int count = 0;
    for (qsizetype at = data.indexOf(what); at >= 0; at = data.indexOf(what, at + 1)) {
        ++count;
    }
    return count;
}

// Page objects of a PDF ("/Type /Page", not "/Type /Pages").
int pdfPages(const QByteArray& pdf) { return countOf(pdf, "/Type /Page\n") + countOf(pdf, "/Type /Page ") +
                                              countOf(pdf, "/Type /Page/") + countOf(pdf, "/Type /Page>"); }

class TrainTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_window = std::make_unique<MainWindow>();
        m_window->setInteractive(false);
        m_window->document()->reset(shortTrainModel(), QString());
        m_original = m_window->document()->canonicalText();
        QObject::connect(m_window.get(), &MainWindow::runFinished, [this](bool ok) {
            m_finished = true;
            m_succeeded = ok;
        });
    }
    void TearDown() override {
        if (m_window->runner()->isRunning()) {
            m_window->cancelRun();
            waitFor([this] { return !m_window->runner()->isRunning(); }, 5000);
        }
        m_window.reset();
    }
    template <typename T>
    T* field(const char* name) {
        return m_window->editor()->findChild<T*>(QLatin1String(name));
    }
    // Changes one edited value and waits for the deferred edit.
    bool waitModel(const std::function<bool(const Model&)>& done) {
        return waitFor([&] { return done(m_window->document()->model()); }, 2000);
    }

    std::unique_ptr<MainWindow> m_window;
    std::string m_original;
    bool m_finished = false;
    bool m_succeeded = false;
};

} // namespace

TEST_F(TrainTest, PantographModelEditorWithUndo) {
    ModelDocument* document = m_window->document();
    ASSERT_TRUE(m_window->tree()->select({ItemRef::PantographModel, -1, 0}));
    auto* stages = field<QTableWidget>("pantographModel.stages");
    ASSERT_NE(stages, nullptr);
    ASSERT_EQ(stages->rowCount(), 2);
    EXPECT_EQ(stages->item(0, 0)->text(), QStringLiteral("7.2"));
    stages->item(0, 0)->setText(QStringLiteral("8.5"));
    ASSERT_TRUE(waitModel([](const Model& m) { return m.pantographModels[0].stages[0].mass == 8.5; }));
    auto* force = field<QDoubleSpinBox>("pantographModel.staticForce");
    ASSERT_NE(force, nullptr);
    force->setValue(130.0);
    ASSERT_TRUE(waitModel([](const Model& m) { return m.pantographModels[0].staticForce == 130.0; }));
    // a lift table row in km/h
    auto* lift = field<QTableWidget>("pantographModel.liftTable");
    ASSERT_NE(lift, nullptr);
    field<QPushButton>("pantographModel.liftTable.add")->click();
    ASSERT_TRUE(waitModel([](const Model& m) { return m.pantographModels[0].liftTable.size() == 1; }));
    lift = field<QTableWidget>("pantographModel.liftTable");
    lift->item(0, 0)->setText(QStringLiteral("360"));
    ASSERT_TRUE(waitModel([](const Model& m) {
        return !m.pantographModels[0].liftTable.empty() && std::abs(m.pantographModels[0].liftTable[0].speed - 100.0) < 1e-9;
    }));
    // a bad stage (mass 0) is named by validation and marked in the table
    stages = field<QTableWidget>("pantographModel.stages");
    stages->item(1, 0)->setText(QStringLiteral("0"));
    ASSERT_TRUE(waitFor([&] { return !document->problems().isEmpty(); }, 2000));
    EXPECT_TRUE(document->problems().front().path.startsWith(QStringLiteral("/pantograph_models/0/stages/1")));
    EXPECT_FALSE(field<QTableWidget>("pantographModel.stages")->styleSheet().isEmpty());

    while (document->undoStack()->canUndo()) {
        document->undoStack()->undo();
    }
    EXPECT_EQ(document->canonicalText(), m_original);
    EXPECT_EQ(field<QTableWidget>("pantographModel.stages")->item(0, 0)->text(), QStringLiteral("7.2"));
}

TEST_F(TrainTest, TrainPantographAndAnalysisEditorsWithUndo) {
    ModelDocument* document = m_window->document();
    ASSERT_TRUE(m_window->tree()->select({ItemRef::Train}));
    auto* speed = field<QDoubleSpinBox>("train.speed");
    ASSERT_NE(speed, nullptr);
    EXPECT_NEAR(speed->value(), 250.0, 1e-9); // km/h in the editor
    speed->setValue(300.0);
    ASSERT_TRUE(waitModel([](const Model& m) { return std::abs(m.train.speed - 300.0 / 3.6) < 1e-9; }));

    // add a second pantograph (and remove it again) through the tree
    m_window->tree()->addItem();
    ASSERT_EQ(document->model().train.pantographs.size(), 2u);
    EXPECT_EQ(m_window->tree()->currentRef().kind, ItemRef::Pantograph);
    auto* offset = field<QDoubleSpinBox>("pantograph.offset");
    ASSERT_NE(offset, nullptr);
    offset->setValue(-150.0);
    ASSERT_TRUE(waitModel([](const Model& m) { return m.train.pantographs.size() == 2 && m.train.pantographs[1].offset == -150.0; }));
    m_window->tree()->removeItem();
    EXPECT_EQ(document->model().train.pantographs.size(), 1u);

    // pantograph models: add one, it is listed in the tree
    ASSERT_TRUE(m_window->tree()->select({ItemRef::PantographModels}));
    m_window->tree()->addItem();
    ASSERT_EQ(document->model().pantographModels.size(), 2u);
    EXPECT_EQ(m_window->tree()->currentRef().kind, ItemRef::PantographModel);

    ASSERT_TRUE(m_window->tree()->select({ItemRef::Analysis}));
    auto* rate = field<QDoubleSpinBox>("analysis.sampleRate");
    ASSERT_NE(rate, nullptr);
    rate->setValue(400.0);
    ASSERT_TRUE(waitModel([](const Model& m) { return m.analysis.sampleRate == 400.0; }));
    auto* filters = field<QTableWidget>("analysis.filters");
    ASSERT_NE(filters, nullptr);
    ASSERT_EQ(filters->rowCount(), 3);
    filters->item(0, 1)->setText(QStringLiteral("250")); // above the Nyquist frequency of 400 Hz
    ASSERT_TRUE(waitFor([&] { return !document->problems().isEmpty(); }, 2000));
    EXPECT_TRUE(document->problems().front().path.startsWith(QStringLiteral("/analysis/filters/0")));
    EXPECT_FALSE(m_window->startRun(true));

    while (document->undoStack()->canUndo()) {
        document->undoStack()->undo();
    }
    EXPECT_EQ(document->canonicalText(), m_original);
    EXPECT_TRUE(document->problems().isEmpty());
}

TEST_F(TrainTest, RunGivesContactChartsAssessmentReportAndDrawing) {
    m_finished = false;
    ASSERT_TRUE(m_window->startRun(true));
    ASSERT_TRUE(waitFor([this] { return m_finished; }, 60000));
    ASSERT_TRUE(m_succeeded);
    const auto result = m_window->document()->results();
    ASSERT_NE(result, nullptr);
    ASSERT_TRUE(result->contact.has_value());

    ResultsPanel* results = m_window->results();
    ChartView* contact = results->chart(ResultsPanel::ContactForce);
    EXPECT_GE(contact->seriesCount(), 3); // filtered, analysis section, supports, droppers
    EXPECT_GT(contact->pointCount(), 150); // the filtered force (the raw one is off by default)
    EXPECT_GT(results->chart(ResultsPanel::ForceHistogram)->pointCount(), 4);
    EXPECT_TRUE(results->chart(ResultsPanel::ForceHistogram)->note().contains(QStringLiteral("Fm")));
    EXPECT_GT(results->chart(ResultsPanel::ForceSpectrum)->pointCount(), 10);
    EXPECT_GT(results->chart(ResultsPanel::SupportUplift)->pointCount(), 2);

    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("contact.png"));
    ASSERT_TRUE(contact->exportPng(png, QSize(1000, 560)));
    EXPECT_GT(distinctColours(QImage(png)), 20);
    const QString csv = dir.filePath(QStringLiteral("contact.csv"));
    ASSERT_TRUE(contact->exportCsv(csv));
    EXPECT_GT(QFileInfo(csv).size(), 5000);

    // assessment: one pantograph, eight quantities of the 250 km/h case
    AssessmentPanel* assessment = results->assessment();
    ASSERT_TRUE(assessment->assessment().has_value());
    EXPECT_EQ(assessment->currentCase(), QStringLiteral("250 km/h"));
    QTableWidget* table = assessment->table();
    ASSERT_EQ(table->rowCount(), 8);
    for (int r = 0; r < table->rowCount(); ++r) {
        const QString verdict = table->item(r, 4)->text();
        EXPECT_TRUE(verdict == QStringLiteral("pass") || verdict == QStringLiteral("FAIL"));
        EXPECT_NE(table->item(r, 4)->background().color(), QColor(Qt::white));
    }
    assessment->setCase(QStringLiteral("300 km/h"));
    EXPECT_EQ(assessment->currentCase(), QStringLiteral("300 km/h"));
    EXPECT_EQ(table->rowCount(), 8);
    EXPECT_FALSE(assessment->setRangesFile(dir.filePath(QStringLiteral("missing.json"))));

    // PDF report
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    ASSERT_TRUE(m_window->exportReport(pdf));
    QFile pdfFile(pdf);
    ASSERT_TRUE(pdfFile.open(QIODevice::ReadOnly));
    const QByteArray pdfData = pdfFile.readAll();
    EXPECT_GT(pdfData.size(), 10 * 1024);
    EXPECT_TRUE(pdfData.startsWith("%PDF"));
    EXPECT_GE(pdfPages(pdfData), 3);
    QTextDocument document;
    buildReportDocument(document, m_window->document()->model(), *result, ReportOptions{});
    const QString text = document.toPlainText();
    EXPECT_TRUE(text.contains(QStringLiteral("Assessment")));
    EXPECT_TRUE(text.contains(QStringLiteral("Mean contact force")));
    EXPECT_TRUE(text.contains(QStringLiteral("Degrees of freedom")));
    // one section and one pantograph: singular words
    EXPECT_TRUE(text.contains(QStringLiteral("1 section, 10 spans,"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("in 1 pattern.")));
    EXPECT_TRUE(text.contains(QStringLiteral("Train: 1 pantograph at 250.0 km/h.")));
    // the long description in full, in its own section
    EXPECT_TRUE(text.contains(QStringLiteral("Description of the model")));
    const QString description = QString::fromStdString(m_window->document()->model().description);
    ASSERT_GT(description.size(), 700);
    EXPECT_TRUE(text.contains(description.right(80))); // its end: no longer cut at 600 characters
    // the charts are figures drawn onto the PDF pages, not images of the text
    int pictures = 0;
    for (QTextBlock block = document.begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            pictures += it.fragment().charFormat().isImageFormat() ? 1 : 0;
        }
    }
    EXPECT_EQ(pictures, 0);
    EXPECT_TRUE(text.contains(QStringLiteral("Figure 4: ")));

    // DXF drawing
    const QString dxf = dir.filePath(QStringLiteral("line.dxf"));
    ASSERT_TRUE(m_window->exportDxf(dxf));
    QFile dxfFile(dxf);
    ASSERT_TRUE(dxfFile.open(QIODevice::ReadOnly));
    const QByteArray dxfData = dxfFile.readAll();
    EXPECT_GT(dxfData.size(), 10000);
    EXPECT_TRUE(dxfData.trimmed().startsWith("0\nSECTION\n  2\nHEADER"));
    const int droppers = static_cast<int>(result->mesh.droppers.size());
    // side view: one polyline per wire; plan view: one per contact wire
    EXPECT_EQ(countOf(dxfData, "\nLWPOLYLINE\n") + countOf(dxfData, "\nPOLYLINE\n"), 3);
    // droppers, masts (side), support marks (plan), two track lines
    EXPECT_GE(countOf(dxfData, "\nLINE\n"), droppers + 2 * 11 + 2);
    EXPECT_GE(countOf(dxfData, "\nTEXT\n"), droppers);
    EXPECT_TRUE(dxfData.contains("DROPPER SCHEDULE"));
}

namespace {

// Counts the entities of a DXF file as dxflib reads them back.
class EntityCounter : public DL_CreationAdapter {
public:
    void addLine(const DL_LineData&) override { ++lines; }
    void addPolyline(const DL_PolylineData&) override { ++polylines; }
    void addVertex(const DL_VertexData&) override { ++vertices; }
    void addText(const DL_TextData&) override { ++texts; }
    void addLayer(const DL_LayerData&) override { ++layers; }
    int lines = 0, polylines = 0, vertices = 0, texts = 0, layers = 0;
};

} // namespace

TEST(DxfExportTest, DesignGeometryWithoutResults) {
    QTemporaryDir dir;
    const QString dxf = dir.filePath(QStringLiteral("design.dxf"));
    DxfSummary summary;
    QString error;
    ASSERT_TRUE(writeDxf(dxf, MainWindow::newModelTemplate(), nullptr, DxfOptions{}, &summary, &error))
        << error.toStdString();
    EXPECT_EQ(summary.polylines, 3); // MW, CW side view; CW plan view
    QFile file(dxf);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray data = file.readAll();
    EXPECT_TRUE(data.trimmed().startsWith("0\nSECTION\n  2\nHEADER")) << data.left(120).toStdString();
    // dxflib reads it back with the entities written
    EntityCounter counter;
    DL_Dxf reader;
    ASSERT_TRUE(reader.in(QFile::encodeName(dxf).toStdString(), &counter));
    EXPECT_EQ(counter.polylines, summary.polylines);
    EXPECT_EQ(counter.lines, summary.lines);
    EXPECT_EQ(counter.texts, summary.texts);
    EXPECT_GT(counter.vertices, 100);
    EXPECT_GE(counter.layers, 6);
    EXPECT_GE(summary.lines, 10 + 6 + 2);
    EXPECT_FALSE(writeDxf(QStringLiteral("/nonexistent-dir/x.dxf"), MainWindow::newModelTemplate(), nullptr));
}

TEST(ReportCommandTest, WritesPdfOffscreen) {
    QTemporaryDir dir;
    const QString model = dir.filePath(QStringLiteral("train.json"));
    saveModel(shortTrainModel(), model.toStdString());
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    QProcess process;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.remove(QStringLiteral("DISPLAY"));
    process.setProcessEnvironment(env);
    process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process.start(QStringLiteral(CATENARY_CLI_PATH), {QStringLiteral("report"), model, QStringLiteral("--out"), pdf,
                                                      QStringLiteral("--quiet")});
    ASSERT_TRUE(process.waitForFinished(90000));
    EXPECT_EQ(process.exitCode(), 0);
    QFile file(pdf);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QByteArray data = file.readAll();
    EXPECT_GT(data.size(), 10 * 1024);
    EXPECT_TRUE(data.startsWith("%PDF"));
    EXPECT_GE(pdfPages(data), 3);

    // a missing model is an error, not a crash
    QProcess bad;
    bad.setProcessEnvironment(env);
    bad.start(QStringLiteral(CATENARY_CLI_PATH), {QStringLiteral("report"), dir.filePath(QStringLiteral("none.json")),
                                                  QStringLiteral("--out"), dir.filePath(QStringLiteral("x.pdf"))});
    ASSERT_TRUE(bad.waitForFinished(30000));
    EXPECT_EQ(bad.exitCode(), 1);
}
