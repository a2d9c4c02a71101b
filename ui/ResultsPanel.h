#pragma once
// Charts of the results attached to the open model: probe displacement and velocity over time,
// static wire heights along the line, dropper unstretched lengths and forces.

#include <QWidget>

#include <memory>

class QTabWidget;
class QLabel;

namespace catenary {
struct JobResult;
}

namespace catenary::ui {

class ChartView;
class ModelDocument;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(ModelDocument* document, QWidget* parent = nullptr);

    enum Chart { ProbeDisplacement, ProbeVelocity, WireHeights, DropperLengths, DropperForces, ChartCount };
    ChartView* chart(Chart which) const { return m_charts[which]; }
    ChartView* currentChart() const;
    void showChart(Chart which);

    void exportCurrentPng();  // asks for file and size
    void exportCurrentCsv();  // asks for file

private:
    void updateCharts();

    ModelDocument* m_document;
    QTabWidget* m_tabs = nullptr;
    ChartView* m_charts[ChartCount] = {};
    QLabel* m_readout = nullptr;
};

} // namespace catenary::ui
