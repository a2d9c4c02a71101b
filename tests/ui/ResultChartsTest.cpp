// The result charts as a designer judges them (offscreen): the contact-force range follows the
// analysis section and not the spike at the anchor, supports and droppers are marked, the
// histogram stands on 0, the spectrum shows 0-30 Hz with the passing frequencies; export of
// every chart in one step.
#include "ChartView.h"
#include "ModelDocument.h"
#include "ResultCharts.h"
#include "ResultsPanel.h"
#include "UiTestSupport.h"

#include "io/ModelIO.h"
#include "run/Job.h"

#include <QAreaSeries>
#include <QDir>
#include <QFile>
#include <QLineSeries>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QValueAxis>

#include <gtest/gtest.h>

#include <memory>

using namespace catenary;
using namespace catenary::ui;
using namespace catenary::ui::test;

namespace {

// The 2002 sample run once (about 10 s) and shared by the tests of this file.
struct SampleRun {
    Model model;
    std::shared_ptr<const JobResult> result;
};

const SampleRun& en50318Run() {
    static const SampleRun run = [] {
        SampleRun r;
        r.model = loadModel(samplePath("en50318-2002-250.json").toStdString());
        r.result = std::make_shared<JobResult>(runJob(r.model, true));
        return r;
    }();
    return run;
}

QValueAxis* axis(ChartView& chart, Qt::Orientation orientation) {
    for (QAbstractAxis* a : chart.chart()->axes(orientation)) {
        if (auto* value = qobject_cast<QValueAxis*>(a)) {
            return value;
        }
    }
    return nullptr;
}

QLineSeries* seriesNamed(ChartView& chart, const QString& prefix) {
    for (QAbstractSeries* s : chart.chart()->series()) {
        if (s->name().startsWith(prefix)) {
            return qobject_cast<QLineSeries*>(s);
        }
    }
    return nullptr;
}

} // namespace

TEST(ResultCharts, ContactForceRangeShowsTheWholeLineButNotTheEndSpike) {
    const SampleRun& run = en50318Run();
    ChartView chart;
    chart.resize(1000, 600);
    fillChart(&chart, ResultChart::ContactForce, run.model, run.result.get());
    QValueAxis* y = axis(chart, Qt::Vertical);
    ASSERT_NE(y, nullptr);
    EXPECT_GE(y->max(), run.result->contact->pantographs.front().statistics.max) << "the section's maximum shows";
    EXPECT_DOUBLE_EQ(y->min(), 0.0) << "a force chart starts at 0 N (contact loss)";
    // every peak along the line shows (the sample has 215 N at x = 49 m, outside the 240-360 m
    // section), except the spike where the pantograph runs onto the anchor in the last metres
    double largest = 0.0, beforeAnchor = 0.0;
    for (const QPointF& p : seriesNamed(chart, QStringLiteral("pantograph 0-20"))->points()) {
        largest = std::max(largest, p.y());
        if (p.x() < 580.0) { // m, the line ends at 600 m
            beforeAnchor = std::max(beforeAnchor, p.y());
        }
    }
    ASSERT_GT(largest, 400.0) << "the sample has its spike at the anchor";
    ASSERT_GT(beforeAnchor, 205.0) << "the sample's peak outside the section";
    EXPECT_GE(y->max(), beforeAnchor) << "no peak before the anchor is cut off";
    EXPECT_LE(y->max(), 0.75 * largest) << "the anchor spike does not flatten the curve";
    chart.setShowAll(true);
    EXPECT_GE(y->max(), largest);
    chart.setShowAll(false);
    EXPECT_GE(y->max(), beforeAnchor);
    EXPECT_LE(y->max(), 0.75 * largest);
    // the raw force only when asked for, behind the filtered curve
    EXPECT_EQ(seriesNamed(chart, QStringLiteral("pantograph raw")), nullptr);
    ChartOptions options;
    options.rawForce = true;
    fillChart(&chart, ResultChart::ContactForce, run.model, run.result.get(), options);
    EXPECT_NE(seriesNamed(chart, QStringLiteral("pantograph raw")), nullptr);
}

TEST(ResultCharts, ContactForceMarksSupportsSpansAndDroppers) {
    const SampleRun& run = en50318Run();
    ChartView chart;
    fillChart(&chart, ResultChart::ContactForce, run.model, run.result.get());
    QLineSeries* droppers = seriesNamed(chart, QStringLiteral("droppers"));
    ASSERT_NE(droppers, nullptr);
    EXPECT_EQ(droppers->count(), 3 * 90) << "a tick (up, down, along) per dropper";
    // support lines: the unnamed overlay with one line per support, 11 supports of 10 spans
    int supportLines = 0;
    for (QAbstractSeries* s : chart.chart()->series()) {
        if (s->name().isEmpty() && s->property("overlay").toBool()) {
            supportLines = static_cast<int>(qobject_cast<QLineSeries*>(s)->count() / 3);
        }
    }
    EXPECT_EQ(supportLines, 11);
    // the shading covers the full height of the axis, also after a zoom
    QValueAxis* y = axis(chart, Qt::Vertical);
    y->setRange(50.0, 120.0);
    for (QAbstractSeries* s : chart.chart()->series()) {
        if (s->name().startsWith(QStringLiteral("analysis section"))) {
            const auto* area = qobject_cast<QAreaSeries*>(s);
            ASSERT_NE(area, nullptr);
            EXPECT_DOUBLE_EQ(area->upperSeries()->at(0).y(), 120.0);
            EXPECT_DOUBLE_EQ(area->lowerSeries()->at(0).y(), 50.0);
        }
    }
}

TEST(ResultCharts, HistogramBarsStartAtZero) {
    const SampleRun& run = en50318Run();
    ChartView chart;
    fillChart(&chart, ResultChart::ForceHistogram, run.model, run.result.get());
    QValueAxis* y = axis(chart, Qt::Vertical);
    ASSERT_NE(y, nullptr);
    EXPECT_DOUBLE_EQ(y->min(), 0.0);
    bool filled = false;
    for (QAbstractSeries* s : chart.chart()->series()) {
        filled = filled || s->type() == QAbstractSeries::SeriesTypeArea;
    }
    EXPECT_TRUE(filled) << "bars, not an outline";
}

TEST(ResultCharts, SpectrumShowsTheBandAndThePassingFrequencies) {
    const SampleRun& run = en50318Run();
    ChartView chart;
    fillChart(&chart, ResultChart::ForceSpectrum, run.model, run.result.get());
    QValueAxis* x = axis(chart, Qt::Horizontal);
    ASSERT_NE(x, nullptr);
    EXPECT_DOUBLE_EQ(x->min(), 0.0);
    EXPECT_DOUBLE_EQ(x->max(), 30.0);
    // 250 km/h over 60 m spans: 1.157 Hz; over the 6.5 m dropper spacing of the sample: 10.68 Hz
    QLineSeries* span = seriesNamed(chart, QStringLiteral("span passing"));
    QLineSeries* dropper = seriesNamed(chart, QStringLiteral("dropper passing"));
    ASSERT_NE(span, nullptr);
    ASSERT_NE(dropper, nullptr);
    EXPECT_NEAR(span->at(0).x(), 250.0 / 3.6 / 60.0, 1e-9);
    EXPECT_NEAR(dropper->at(0).x(), 250.0 / 3.6 / 6.5, 1e-9);
}

TEST(ResultCharts, ExportAllChartsWritesEveryChartWithData) {
    const SampleRun& run = en50318Run();
    ModelDocument document;
    document.reset(run.model, QString());
    document.setResults(run.result);
    ResultsPanel panel(&document);
    QTemporaryDir dir;
    QString error;
    const int written = panel.exportAllCharts(dir.path(), QSize(800, 500), &error);
    EXPECT_EQ(written, 10) << error.toStdString();
    const QStringList png = QDir(dir.path()).entryList({QStringLiteral("*.png")});
    const QStringList csv = QDir(dir.path()).entryList({QStringLiteral("*.csv")});
    EXPECT_EQ(png.size(), written);
    EXPECT_EQ(csv.size(), written);
    EXPECT_TRUE(png.contains(QStringLiteral("07-contact-force.png"))) << png.join(' ').toStdString();
    QFile contact(QDir(dir.path()).filePath(QStringLiteral("07-contact-force.csv")));
    ASSERT_TRUE(contact.open(QIODevice::ReadOnly));
    const QByteArray text = contact.readAll();
    EXPECT_TRUE(text.contains("pantograph 0-20 Hz"));
    EXPECT_FALSE(text.contains("droppers")) << "marks are not data";
}

TEST(ResultCharts, StatisticsTableHasEveryBandAndSpanWithoutARangesCase) {
    const SampleRun& run = en50318Run();
    ModelDocument document;
    Model model = run.model;
    model.train.speed = 160.0 / 3.6; // m/s: no case of the bundled ranges matches (the result is unchanged)
    document.reset(model, QString());
    document.setResults(run.result);
    ResultsPanel panel(&document);
    QTableWidget* table = panel.statistics();
    ASSERT_NE(table, nullptr);
    // 3 filter bands and the 2 spans of the 240-360 m section
    ASSERT_EQ(table->rowCount(), 5);
    EXPECT_EQ(table->item(0, 1)->text(), QStringLiteral("0-20 Hz"));
    EXPECT_EQ(table->item(1, 1)->text(), QStringLiteral("0-5 Hz"));
    EXPECT_EQ(table->item(2, 1)->text(), QStringLiteral("5-20 Hz"));
    EXPECT_EQ(table->item(3, 1)->text(), QStringLiteral("span 240-300 m"));
    const post::ForceStatistics& s = run.result->contact->pantographs.front().statistics;
    EXPECT_EQ(table->item(0, 2)->text(), QString::number(s.mean, 'f', 1));
    EXPECT_EQ(table->item(0, 3)->text(), QString::number(s.std, 'f', 1));
    EXPECT_EQ(table->horizontalHeaderItem(3)->text(), QStringLiteral("σ [N]"));
}
