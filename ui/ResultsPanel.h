#pragma once
// Charts of the results attached to the open model: probe displacement and velocity over time,
// static wire heights along the line, dropper unstretched lengths and forces; with a train the
// contact force along the track, its histogram and spectrum, the uplift at the supports and the
// assessment against accepted ranges.

#include "ResultCharts.h"

#include <QWidget>

#include <memory>

class QTabWidget;
class QLabel;

namespace catenary {
struct JobResult;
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
    ChartView* currentChart() const; // null on the assessment tab
    void showChart(Chart which);
    void showAssessment();
    AssessmentPanel* assessment() const { return m_assessment; }
    QTabWidget* tabs() const { return m_tabs; }

    void exportCurrentPng();  // asks for file and size
    void exportCurrentCsv();  // asks for file

private:
    void updateCharts();

    ModelDocument* m_document;
    QTabWidget* m_tabs = nullptr;
    ChartView* m_charts[ChartCount] = {};
    AssessmentPanel* m_assessment = nullptr;
    QLabel* m_readout = nullptr;
};

} // namespace catenary::ui
