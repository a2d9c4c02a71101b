#include "ResultsPanel.h"

#include "ChartView.h"
#include "ModelDocument.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTabWidget>
#include <QVBoxLayout>

#include <map>

namespace catenary::ui {

ResultsPanel::ResultsPanel(ModelDocument* document, QWidget* parent) : QWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("resultsPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    auto* reset = new QPushButton(tr("Reset zoom"));
    auto* png = new QPushButton(tr("Export PNG…"));
    auto* csv = new QPushButton(tr("Export CSV…"));
    m_readout = new QLabel;
    bar->addWidget(reset);
    bar->addWidget(png);
    bar->addWidget(csv);
    bar->addStretch();
    bar->addWidget(m_readout);
    layout->addLayout(bar);
    m_tabs = new QTabWidget;
    m_tabs->setObjectName(QStringLiteral("resultsTabs"));
    layout->addWidget(m_tabs, 1);
    const QString names[ChartCount] = {tr("Probe displacement"), tr("Probe velocity"), tr("Wire heights"),
                                       tr("Dropper lengths"), tr("Dropper forces")};
    for (int i = 0; i < ChartCount; ++i) {
        m_charts[i] = new ChartView;
        m_charts[i]->setObjectName(QStringLiteral("chart%1").arg(i));
        m_tabs->addTab(m_charts[i], names[i]);
        connect(m_charts[i], &ChartView::readoutChanged, m_readout, &QLabel::setText);
    }
    connect(reset, &QPushButton::clicked, this, [this] { currentChart()->resetZoom(); });
    connect(png, &QPushButton::clicked, this, &ResultsPanel::exportCurrentPng);
    connect(csv, &QPushButton::clicked, this, &ResultsPanel::exportCurrentCsv);
    connect(m_document, &ModelDocument::resultsChanged, this, &ResultsPanel::updateCharts);
    updateCharts();
}

ChartView* ResultsPanel::currentChart() const { return static_cast<ChartView*>(m_tabs->currentWidget()); }

void ResultsPanel::showChart(Chart which) { m_tabs->setCurrentIndex(which); }

void ResultsPanel::updateCharts() {
    const std::shared_ptr<const JobResult> result = m_document->results();
    m_charts[ProbeDisplacement]->clearSeries(tr("Probe displacement"), tr("time t [s]"),
                                             tr("vertical displacement uz [m]"));
    m_charts[ProbeVelocity]->clearSeries(tr("Probe velocity"), tr("time t [s]"), tr("vertical velocity vz [m/s]"));
    m_charts[WireHeights]->clearSeries(tr("Static wire heights"), tr("x [m]"), tr("height z [m]"));
    m_charts[DropperLengths]->clearSeries(tr("Dropper unstretched lengths"), tr("x [m]"), tr("length l0 [m]"));
    m_charts[DropperForces]->clearSeries(tr("Static dropper forces"), tr("x [m]"), tr("force [N]"));
    if (result) {
        if (result->dynamics) {
            const DynamicResult& dyn = *result->dynamics;
            for (const ProbeSeries& probe : dyn.probes) {
                QList<QPointF> u, v;
                const size_t n = std::min({dyn.sampleTimes.size(), probe.displacement.size(), probe.velocity.size()});
                u.reserve(static_cast<qsizetype>(n));
                v.reserve(static_cast<qsizetype>(n));
                for (size_t i = 0; i < n; ++i) {
                    u.append(QPointF(dyn.sampleTimes[i], probe.displacement[i]));
                    v.append(QPointF(dyn.sampleTimes[i], probe.velocity[i]));
                }
                m_charts[ProbeDisplacement]->addSeries(QString::fromStdString(probe.name), u);
                m_charts[ProbeVelocity]->addSeries(QString::fromStdString(probe.name), v);
            }
        }
        const Mesh& mesh = result->mesh;
        const std::vector<Eigen::Vector3d>& positions = result->statics.positions;
        for (const MeshWire& wire : mesh.wires) {
            QList<QPointF> points;
            for (int node : wire.nodes) {
                if (node >= 0 && node < static_cast<int>(positions.size())) {
                    points.append(QPointF(positions[node].x(), positions[node].z()));
                }
            }
            m_charts[WireHeights]->addSeries(QString::fromStdString(wire.name), points);
        }
        // droppers grouped by the wire they carry
        std::map<int, QList<QPointF>> lengths, forces;
        for (const MeshDropper& dropper : mesh.droppers) {
            if (dropper.element < 0 || dropper.element >= static_cast<int>(mesh.elements.size())) {
                continue;
            }
            lengths[dropper.lowerWire].append(QPointF(dropper.x, mesh.elements[dropper.element].restLength));
            if (dropper.element < static_cast<int>(result->statics.elementForce.size())) {
                forces[dropper.lowerWire].append(QPointF(dropper.x, result->statics.elementForce[dropper.element]));
            }
        }
        for (const auto& [wire, points] : lengths) {
            const QString name = tr("droppers on %1").arg(QString::fromStdString(mesh.wires[wire].name));
            m_charts[DropperLengths]->addScatter(name, points);
        }
        for (const auto& [wire, points] : forces) {
            const QString name = tr("droppers on %1").arg(QString::fromStdString(mesh.wires[wire].name));
            m_charts[DropperForces]->addScatter(name, points);
        }
    }
    for (ChartView* chart : m_charts) {
        chart->finish();
    }
}

void ResultsPanel::exportCurrentPng() {
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Export chart as PNG"));
    auto* form = new QFormLayout(&dialog);
    auto* width = new QSpinBox;
    width->setRange(100, 10000);
    width->setValue(1600);
    width->setSuffix(tr(" px"));
    auto* height = new QSpinBox;
    height->setRange(100, 10000);
    height->setValue(900);
    height->setSuffix(tr(" px"));
    form->addRow(tr("Width"), width);
    form->addRow(tr("Height"), height);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    if (dialog.exec() != QDialog::Accepted) {
        return;
    }
    const QString file = QFileDialog::getSaveFileName(this, tr("Export chart"), QString(), tr("PNG images (*.png)"));
    if (!file.isEmpty() && !currentChart()->exportPng(file, QSize(width->value(), height->value()))) {
        QMessageBox::warning(this, tr("Export chart"), tr("Could not write %1.").arg(file));
    }
}

void ResultsPanel::exportCurrentCsv() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export series"), QString(), tr("CSV files (*.csv)"));
    if (!file.isEmpty() && !currentChart()->exportCsv(file)) {
        QMessageBox::warning(this, tr("Export series"), tr("Could not write %1.").arg(file));
    }
}

} // namespace catenary::ui
