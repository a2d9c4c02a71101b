#pragma once
// Charts of the results attached to the open model: probe displacement and velocity over time,
// static wire heights along the line, dropper unstretched lengths and forces; with a train the
// contact force along the track, its histogram and spectrum, the uplift at the supports and the
// assessment against accepted ranges.

#include "ResultCharts.h"

#include "util/Progress.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QLineSeries;
class QComboBox;
class QLabel;
class QSize;
class QTableWidget;
class QTabWidget;

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

class AssessmentPanel;
class ChartView;
class ModelDocument;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(ModelDocument* document, QWidget* parent = nullptr);

    enum Chart {
        // Same order as ResultChart.
        ProbeDisplacement, ProbeVelocity, WireHeights, DropperLengths, DropperForces, Elasticity,
        ContactForce, ForceHistogram, ForceSpectrum, SupportUplift, ChartCount
    };
    ChartView* chart(Chart which) const { return m_charts[which]; }
    // The contact-force panels: one per pantograph when the train has several (the first is
    // chart(ContactForce)), sharing the x axis; one panel with "all in one chart" or one pantograph.
    std::vector<ChartView*> contactPanels() const;
    ChartView* currentChart() const; // null on the statistics and assessment tabs
    void showChart(Chart which);
    void showAssessment();
    void showStatistics();
    QTableWidget* statistics() const { return m_statistics; }
    AssessmentPanel* assessment() const { return m_assessment; }
    // Two levels: the groups (Contact force, Line, Probes, Statistics & assessment) and the
    // pages of each group.
    enum Group { ContactGroup, LineGroup, ProbeGroup, AssessmentGroup, GroupCount };
    QTabWidget* tabs() const { return m_tabs; }
    QTabWidget* groupTabs(Group group) const { return m_groups[group]; }

    void exportCurrentPng();  // asks for file and size
    void exportCurrentCsv();  // asks for file
    // Every chart with data as NN-name.png (at `size`) and NN-name.csv into `folder`; the number
    // of charts written, or -1 with `error` set.
    int exportAllCharts(const QString& folder, const QSize& size, QString* error = nullptr);
    // Contact-force chart: the unfiltered force too; one pantograph (-1: each in its own panel,
    // -2: all in one chart).
    void setContactOptions(bool rawForce, int pantograph);

    // The contact-force chart while a dynamic run goes: the unfiltered force of each pantograph
    // of `model` grows with appendLiveContact; the next results (or endLiveContact) replace it.
    void beginLiveContact(const Model& model);
    void appendLiveContact(const ProgressObserver::PartialContact& partial);
    void endLiveContact(); // back to the charts of the document's results
    bool isLive() const { return m_live; }

private:
    void updateCharts();
    void updateContactControls();
    void fillContactPanels();
    void addChartPage(QTabWidget* group, int chart);
    QTabWidget* groupOf(int chart) const;

    ModelDocument* m_document;
    QTabWidget* m_tabs = nullptr;
    QTabWidget* m_groups[GroupCount] = {};
    ChartView* m_charts[ChartCount] = {};
    QWidget* m_contactPage = nullptr;          // the contact-force panels, stacked
    std::vector<ChartView*> m_morePanels;      // panels of the second and further pantographs
    AssessmentPanel* m_assessment = nullptr;
    QTableWidget* m_statistics = nullptr; // of every pantograph, band and span
    QLabel* m_readout = nullptr;
    QCheckBox* m_showAll = nullptr;
    QCheckBox* m_raw = nullptr;
    QComboBox* m_pantograph = nullptr;
    QWidget* m_contactBar = nullptr;
    ChartOptions m_options;

    // Live chart: per pantograph the series, its points so far and the open bucket of positions
    // (the force is drawn as the smallest and largest value of each short stretch, so that long
    // runs stay light). The series is replaced whole on each update: appended points would each
    // redo the line's geometry, quadratic in its length (25 s behind a 4 s run at 10 000 points).
    struct LiveCurve {
        QLineSeries* series = nullptr;
        QList<QPointF> points;
        double bucketStart = 0.0, lo = 0.0, hi = 0.0, xLo = 0.0, xHi = 0.0;
        bool open = false;
    };
    bool m_live = false;
    double m_liveBucket_m = 0.2; // stretch of track per bucket
    double m_liveX0 = 0.0, m_liveX1 = 0.0, m_liveY0 = 0.0, m_liveY1 = 0.0; // extent of the live points (m, N)
    std::vector<LiveCurve> m_liveCurves;
};

} // namespace catenary::ui
