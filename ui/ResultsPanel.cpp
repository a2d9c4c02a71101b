#include "ResultsPanel.h"

#include "AssessmentPanel.h"
#include "ChartView.h"
#include "ModelDocument.h"
#include "StatisticsTable.h"

#include "run/Job.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineSeries>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTableWidget>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

namespace {
// The live chart draws each stretch of track as its smallest and largest force: at least 0.2 m,
// and no more than 1000 stretches over a pantograph's travel (2000 points, about three per
// pixel of a full-width chart; each update redraws the whole line on the GUI thread).
constexpr double kLiveBucketMin_m = 0.2;
constexpr double kLiveBuckets = 1000.0;
}

ResultsPanel::ResultsPanel(ModelDocument* document, QWidget* parent) : QWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("resultsPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    auto* bar = new QHBoxLayout;
    auto* reset = new QPushButton(tr("Reset zoom"));
    reset->setToolTip(tr("Back to the default range (double click or Home in the chart)"));
    m_showAll = new QCheckBox(tr("Show all"));
    m_showAll->setObjectName(QStringLiteral("showAllData"));
    m_showAll->setToolTip(tr("The whole range of the data, e.g. the contact force where a pantograph reaches an "
                             "anchor, instead of the default range"));
    auto* png = new QPushButton(tr("Export PNG…"));
    auto* csv = new QPushButton(tr("Export CSV…"));
    auto* all = new QPushButton(tr("Export all charts…"));
    all->setObjectName(QStringLiteral("exportAllCharts"));
    all->setToolTip(tr("Every chart as PNG and CSV into a folder"));
    m_readout = new QLabel;
    m_readout->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    bar->addWidget(reset);
    bar->addWidget(m_showAll);
    bar->addWidget(png);
    bar->addWidget(csv);
    bar->addWidget(all);
    bar->addWidget(m_readout, 1);
    layout->addLayout(bar);
    // options of the contact-force chart
    m_contactBar = new QWidget;
    auto* contactBar = new QHBoxLayout(m_contactBar);
    contactBar->setContentsMargins(0, 0, 0, 0);
    m_pantograph = new QComboBox;
    m_pantograph->setObjectName(QStringLiteral("contactPantograph"));
    m_raw = new QCheckBox(tr("unfiltered force too"));
    m_raw->setObjectName(QStringLiteral("contactRaw"));
    contactBar->addWidget(new QLabel(tr("Pantograph")));
    contactBar->addWidget(m_pantograph);
    contactBar->addWidget(m_raw);
    contactBar->addStretch();
    layout->addWidget(m_contactBar);
    m_tabs = new QTabWidget;
    m_tabs->setObjectName(QStringLiteral("resultsTabs"));
    layout->addWidget(m_tabs, 1);
    for (int i = 0; i < ChartCount; ++i) {
        m_charts[i] = new ChartView;
        m_charts[i]->setObjectName(QStringLiteral("chart%1").arg(i));
        m_tabs->addTab(m_charts[i], chartTabName(static_cast<ResultChart>(i)));
        connect(m_charts[i], &ChartView::readoutChanged, m_readout, &QLabel::setText);
    }
    m_statistics = new QTableWidget;
    m_statistics->setObjectName(QStringLiteral("statisticsTable"));
    m_statistics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_statistics->setToolTip(tr("Contact-force statistics over the analysis section: every filter band, and every "
                                "span of the section on the first band"));
    m_tabs->addTab(m_statistics, tr("Statistics"));
    m_assessment = new AssessmentPanel(m_document);
    m_tabs->addTab(m_assessment, tr("Assessment"));
    auto enableChartButtons = [this, reset, png, csv] {
        ChartView* chart = currentChart();
        reset->setEnabled(chart);
        png->setEnabled(chart);
        csv->setEnabled(chart);
        m_showAll->setEnabled(chart);
        const QSignalBlocker blocker(m_showAll);
        m_showAll->setChecked(chart && chart->showAll());
        updateContactControls();
    };
    connect(m_tabs, &QTabWidget::currentChanged, this, enableChartButtons);
    connect(m_showAll, &QCheckBox::toggled, this, [this](bool checked) {
        if (ChartView* chart = currentChart()) {
            chart->setShowAll(checked);
        }
    });
    connect(m_raw, &QCheckBox::toggled, this, [this](bool checked) {
        setContactOptions(checked, m_options.pantograph);
    });
    connect(m_pantograph, &QComboBox::currentIndexChanged, this, [this](int index) {
        if (index >= 0) {
            setContactOptions(m_options.rawForce, index - 1);
        }
    });
    connect(all, &QPushButton::clicked, this, [this] {
        const QString folder = QFileDialog::getExistingDirectory(this, tr("Export all charts into"));
        if (folder.isEmpty()) {
            return;
        }
        QString error;
        const int written = exportAllCharts(folder, QSize(1600, 900), &error);
        if (written < 0) {
            QMessageBox::warning(this, tr("Export all charts"), error);
        }
    });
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

void ResultsPanel::showStatistics() { m_tabs->setCurrentWidget(m_statistics); }

void ResultsPanel::setContactOptions(bool rawForce, int pantograph) {
    m_options.rawForce = rawForce;
    m_options.pantograph = pantograph;
    const QSignalBlocker rawBlocker(m_raw);
    m_raw->setChecked(rawForce);
    const QSignalBlocker comboBlocker(m_pantograph);
    m_pantograph->setCurrentIndex(std::clamp(pantograph + 1, 0, std::max(0, m_pantograph->count() - 1)));
    fillChart(m_charts[ContactForce], ResultChart::ContactForce, m_document->model(), m_document->results().get(),
              m_options);
}

void ResultsPanel::beginLiveContact(const Model& model) {
    m_live = true;
    m_liveCurves.clear();
    m_liveX0 = m_liveY0 = std::numeric_limits<double>::max();
    m_liveX1 = m_liveY1 = -std::numeric_limits<double>::max();
    m_liveBucket_m = std::max(kLiveBucketMin_m, std::abs(model.train.speed) * model.dynamics.duration / kLiveBuckets);
    ChartView* chart = m_charts[ContactForce];
    chart->clearSeries(tr("Contact force along the track (running, unfiltered)"), tr("pantograph position x [m]"),
                       tr("contact force [N]"));
    for (const PantographSpec& p : model.train.pantographs) {
        LiveCurve curve;
        curve.series = chart->addSeries(tr("%1 raw").arg(QString::fromStdString(p.name)), {});
        QPen pen = curve.series->pen();
        pen.setWidthF(1.0);
        curve.series->setPen(pen);
        m_liveCurves.push_back(curve);
    }
    chart->setYFromZero(true);
    chart->finish();
    m_tabs->setTabVisible(ContactForce, true);
}

void ResultsPanel::appendLiveContact(const ProgressObserver::PartialContact& partial) {
    if (!m_live) {
        return;
    }
    bool grew = false;
    for (std::size_t k = 0; k < partial.pantographs.size() && k < m_liveCurves.size(); ++k) {
        const ProgressObserver::PartialContact::Pantograph& p = partial.pantographs[k];
        LiveCurve& c = m_liveCurves[k];
        const qsizetype before = c.points.size();
        const std::size_t n = std::min(p.position.size(), p.force.size());
        for (std::size_t i = 0; i < n; ++i) {
            const double x = p.position[i], f = p.force[i];
            if (c.open && std::abs(x - c.bucketStart) < m_liveBucket_m) {
                if (f < c.lo) {
                    c.lo = f;
                    c.xLo = x;
                }
                if (f > c.hi) {
                    c.hi = f;
                    c.xHi = x;
                }
                continue;
            }
            if (c.open) {
                // the extremes of the closed stretch, in the order they occurred
                c.points.append(c.xLo <= c.xHi ? QPointF(c.xLo, c.lo) : QPointF(c.xHi, c.hi));
                c.points.append(c.xLo <= c.xHi ? QPointF(c.xHi, c.hi) : QPointF(c.xLo, c.lo));
            }
            c.bucketStart = c.xLo = c.xHi = x;
            c.lo = c.hi = f;
            c.open = true;
        }
        if (c.points.size() > before) {
            c.series->replace(c.points);
            grew = true;
            for (qsizetype i = before; i < c.points.size(); ++i) {
                const QPointF& q = c.points[i];
                m_liveX0 = std::min(m_liveX0, q.x());
                m_liveX1 = std::max(m_liveX1, q.x());
                m_liveY0 = std::min(m_liveY0, q.y());
                m_liveY1 = std::max(m_liveY1, q.y());
            }
        }
    }
    if (grew && !m_charts[ContactForce]->shows(QRectF(QPointF(m_liveX0, m_liveY0), QPointF(m_liveX1, m_liveY1)))) {
        m_charts[ContactForce]->finish();
    }
}

void ResultsPanel::endLiveContact() {
    if (m_live) {
        updateCharts();
    }
}

void ResultsPanel::updateContactControls() {
    m_contactBar->setVisible(m_tabs->currentIndex() == ContactForce);
}

int ResultsPanel::exportAllCharts(const QString& folder, const QSize& size, QString* error) {
    const std::shared_ptr<const JobResult> result = m_document->results();
    if (!result) {
        if (error) {
            *error = tr("There are no results to export: run the model first.");
        }
        return -1;
    }
    const QDir dir(folder);
    if (!dir.exists() && !QDir().mkpath(folder)) {
        if (error) {
            *error = tr("Cannot create the folder %1.").arg(folder);
        }
        return -1;
    }
    int written = 0;
    for (int i = 0; i < ChartCount; ++i) {
        if (!chartHasData(static_cast<ResultChart>(i), *result)) {
            continue;
        }
        QString name = chartTabName(static_cast<ResultChart>(i)).toLower();
        name.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
        const QString base = dir.filePath(QStringLiteral("%1-%2").arg(i + 1, 2, 10, QLatin1Char('0')).arg(name));
        if (!m_charts[i]->exportPng(base + QStringLiteral(".png"), size) ||
            !m_charts[i]->exportCsv(base + QStringLiteral(".csv"))) {
            if (error) {
                *error = tr("Could not write %1.png or .csv.").arg(base);
            }
            return -1;
        }
        ++written;
    }
    return written;
}

void ResultsPanel::updateCharts() {
    m_live = false;
    m_liveCurves.clear();
    const std::shared_ptr<const JobResult> result = m_document->results();
    {
        // the pantograph choice of the contact-force chart follows the train
        const QSignalBlocker blocker(m_pantograph);
        m_pantograph->clear();
        m_pantograph->addItem(tr("all"));
        for (const PantographSpec& p : m_document->model().train.pantographs) {
            m_pantograph->addItem(QString::fromStdString(p.name));
        }
        if (m_options.pantograph + 1 >= m_pantograph->count()) {
            m_options.pantograph = -1;
        }
        m_pantograph->setCurrentIndex(m_options.pantograph + 1);
    }
    for (int i = 0; i < ChartCount; ++i) {
        fillChart(m_charts[i], static_cast<ResultChart>(i), m_document->model(), result.get(), m_options);
    }
    updateContactControls();
    // the contact charts are shown only for runs with a train
    const bool contact = result && result->contact && !result->contact->pantographs.empty();
    for (int i = ContactForce; i <= SupportUplift; ++i) {
        m_tabs->setTabVisible(i, contact);
    }
    m_tabs->setTabVisible(m_tabs->indexOf(m_assessment), contact);
    m_tabs->setTabVisible(m_tabs->indexOf(m_statistics), contact);
    fillStatisticsTable(m_statistics, result.get());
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
