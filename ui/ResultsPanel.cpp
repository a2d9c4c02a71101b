#include "ResultsPanel.h"

#include "AssessmentPanel.h"
#include "ChartView.h"
#include "ModelDocument.h"

#include "run/Job.h"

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
    for (int i = 0; i < ChartCount; ++i) {
        m_charts[i] = new ChartView;
        m_charts[i]->setObjectName(QStringLiteral("chart%1").arg(i));
        m_tabs->addTab(m_charts[i], chartTabName(static_cast<ResultChart>(i)));
        connect(m_charts[i], &ChartView::readoutChanged, m_readout, &QLabel::setText);
    }
    m_assessment = new AssessmentPanel(m_document);
    m_tabs->addTab(m_assessment, tr("Assessment"));
    auto enableChartButtons = [this, reset, png, csv] {
        const bool chart = currentChart() != nullptr;
        reset->setEnabled(chart);
        png->setEnabled(chart);
        csv->setEnabled(chart);
    };
    connect(m_tabs, &QTabWidget::currentChanged, this, enableChartButtons);
    connect(reset, &QPushButton::clicked, this, [this] {
        if (ChartView* chart = currentChart()) {
            chart->resetZoom();
        }
    });
    connect(png, &QPushButton::clicked, this, &ResultsPanel::exportCurrentPng);
    connect(csv, &QPushButton::clicked, this, &ResultsPanel::exportCurrentCsv);
    connect(m_document, &ModelDocument::resultsChanged, this, &ResultsPanel::updateCharts);
    updateCharts();
}

ChartView* ResultsPanel::currentChart() const { return qobject_cast<ChartView*>(m_tabs->currentWidget()); }

void ResultsPanel::showChart(Chart which) { m_tabs->setCurrentIndex(which); }

void ResultsPanel::showAssessment() { m_tabs->setCurrentWidget(m_assessment); }

void ResultsPanel::updateCharts() {
    const std::shared_ptr<const JobResult> result = m_document->results();
    for (int i = 0; i < ChartCount; ++i) {
        fillChart(m_charts[i], static_cast<ResultChart>(i), m_document->model(), result.get());
    }
    // the contact charts are shown only for runs with a train
    const bool contact = result && result->contact && !result->contact->pantographs.empty();
    for (int i = ContactForce; i <= SupportUplift; ++i) {
        m_tabs->setTabVisible(i, contact);
    }
    m_tabs->setTabVisible(m_tabs->indexOf(m_assessment), contact);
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
    if (!currentChart()) {
        return;
    }
    if (!file.isEmpty() && !currentChart()->exportPng(file, QSize(width->value(), height->value()))) {
        QMessageBox::warning(this, tr("Export chart"), tr("Could not write %1.").arg(file));
    }
}

void ResultsPanel::exportCurrentCsv() {
    if (!currentChart()) {
        return;
    }
    const QString file = QFileDialog::getSaveFileName(this, tr("Export series"), QString(), tr("CSV files (*.csv)"));
    if (!file.isEmpty() && !currentChart()->exportCsv(file)) {
        QMessageBox::warning(this, tr("Export series"), tr("Could not write %1.").arg(file));
    }
}

} // namespace catenary::ui
