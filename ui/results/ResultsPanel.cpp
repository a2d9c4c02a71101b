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
#include <QAbstractAxis>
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
    const QString groupNames[GroupCount] = {tr("Contact force"), tr("Line"), tr("Probes"),
                                            tr("Statistics && assessment")};
    for (int g = 0; g < GroupCount; ++g) {
        m_groups[g] = new QTabWidget;
        m_groups[g]->setObjectName(QStringLiteral("resultsGroup%1").arg(g));
        m_groups[g]->setDocumentMode(true);
        m_tabs->addTab(m_groups[g], groupNames[g]);
    }
    for (int i = 0; i < ChartCount; ++i) {
        m_charts[i] = new ChartView;
        m_charts[i]->setObjectName(QStringLiteral("chart%1").arg(i));
        connect(m_charts[i], &ChartView::readoutChanged, m_readout, &QLabel::setText);
    }
    // the contact-force panels: the first pantograph's is chart(ContactForce), the others follow
    m_contactPage = new QWidget;
    auto* contactLayout = new QVBoxLayout(m_contactPage);
    contactLayout->setContentsMargins(0, 0, 0, 0);
    contactLayout->setSpacing(0);
    contactLayout->addWidget(m_charts[ContactForce], 1);
    m_groups[ContactGroup]->addTab(m_contactPage, chartTabName(ResultChart::ContactForce));
    for (int i : {ForceHistogram, ForceSpectrum, SupportUplift}) {
        addChartPage(m_groups[ContactGroup], i);
    }
    for (int i : {WireHeights, DropperLengths, DropperForces, Elasticity}) {
        addChartPage(m_groups[LineGroup], i);
    }
    for (int i : {ProbeDisplacement, ProbeVelocity}) {
        addChartPage(m_groups[ProbeGroup], i);
    }
    m_statistics = new QTableWidget;
    m_statistics->setObjectName(QStringLiteral("statisticsTable"));
    m_statistics->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_statistics->setToolTip(tr("Contact-force statistics over the analysis section: every filter band, and every "
                                "span of the section on the first band"));
    m_groups[AssessmentGroup]->addTab(m_statistics, tr("Statistics"));
    m_assessment = new AssessmentPanel(m_document);
    m_groups[AssessmentGroup]->addTab(m_assessment, tr("Assessment"));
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
    for (QTabWidget* group : m_groups) {
        connect(group, &QTabWidget::currentChanged, this, enableChartButtons);
    }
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
            setContactOptions(m_options.rawForce, index <= 1 ? -1 - index : index - 2);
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

void ResultsPanel::addChartPage(QTabWidget* group, int chart) {
    group->addTab(m_charts[chart], chartTabName(static_cast<ResultChart>(chart)));
}

QTabWidget* ResultsPanel::groupOf(int chart) const {
    switch (chart) {
    case ContactForce:
    case ForceHistogram:
    case ForceSpectrum:
    case SupportUplift: return m_groups[ContactGroup];
    case ProbeDisplacement:
    case ProbeVelocity: return m_groups[ProbeGroup];
    default: return m_groups[LineGroup];
    }
}

std::vector<ChartView*> ResultsPanel::contactPanels() const {
    std::vector<ChartView*> panels{m_charts[ContactForce]};
    panels.insert(panels.end(), m_morePanels.begin(), m_morePanels.end());
    return panels;
}

ChartView* ResultsPanel::currentChart() const {
    auto* group = qobject_cast<QTabWidget*>(m_tabs->currentWidget());
    if (!group) {
        return nullptr;
    }
    if (group->currentWidget() == m_contactPage) {
        return m_charts[ContactForce];
    }
    return qobject_cast<ChartView*>(group->currentWidget());
}

void ResultsPanel::showChart(Chart which) {
    QTabWidget* group = groupOf(which);
    m_tabs->setCurrentWidget(group);
    group->setCurrentWidget(which == ContactForce ? m_contactPage : static_cast<QWidget*>(m_charts[which]));
}

void ResultsPanel::showAssessment() {
    m_tabs->setCurrentWidget(m_groups[AssessmentGroup]);
    m_groups[AssessmentGroup]->setCurrentWidget(m_assessment);
}

void ResultsPanel::showStatistics() {
    m_tabs->setCurrentWidget(m_groups[AssessmentGroup]);
    m_groups[AssessmentGroup]->setCurrentWidget(m_statistics);
}

void ResultsPanel::setContactOptions(bool rawForce, int pantograph) {
    m_options.rawForce = rawForce;
    m_options.pantograph = pantograph;
    const QSignalBlocker rawBlocker(m_raw);
    m_raw->setChecked(rawForce);
    const QSignalBlocker comboBlocker(m_pantograph);
    m_pantograph->setCurrentIndex(
        std::clamp(pantograph < 0 ? -1 - pantograph : pantograph + 2, 0, std::max(0, m_pantograph->count() - 1)));
    fillContactPanels();
}

// One panel per pantograph (the trailing one no longer hides the leading one), their x axes
// kept together; or one chart with all or one pantograph.
void ResultsPanel::fillContactPanels() {
    for (ChartView* panel : m_morePanels) {
        delete panel;
    }
    m_morePanels.clear();
    const Model& model = m_document->model();
    const std::shared_ptr<const JobResult> result = m_document->results();
    const int count = result && result->contact ? static_cast<int>(result->contact->pantographs.size()) : 0;
    ChartOptions options = m_options;
    const bool panels = m_options.pantograph == -1 && count > 1;
    options.pantograph = panels ? 0 : std::max(-1, m_options.pantograph);
    fillChart(m_charts[ContactForce], ResultChart::ContactForce, model, result.get(), options);
    m_charts[ContactForce]->chart()->legend()->setVisible(!panels); // the panels' legend: below the last
    if (!panels) {
        return;
    }
    auto* layout = static_cast<QVBoxLayout*>(m_contactPage->layout());
    for (int k = 1; k < count; ++k) {
        auto* panel = new ChartView;
        panel->setObjectName(QStringLiteral("contactPanel%1").arg(k + 1));
        options.pantograph = k;
        fillChart(panel, ResultChart::ContactForce, model, result.get(), options);
        connect(panel, &ChartView::readoutChanged, m_readout, &QLabel::setText);
        panel->chart()->legend()->setVisible(k + 1 == count);
        layout->addWidget(panel, 1);
        m_morePanels.push_back(panel);
    }
    const std::vector<ChartView*> all = contactPanels();
    for (ChartView* panel : all) {
        // short titles and margins: several panels share the height of one chart
        panel->chart()->setMargins(QMargins(2, 0, 2, 0));
        for (QAbstractAxis* axis : panel->chart()->axes(Qt::Vertical)) {
            axis->setTitleText(tr("force [N]"));
        }
        if (panel != all.back()) {
            for (QAbstractAxis* axis : panel->chart()->axes(Qt::Horizontal)) {
                axis->setTitleVisible(false); // the x axis is named below the last panel
            }
        }
    }
    for (ChartView* from : all) {
        for (ChartView* to : all) {
            if (from != to) {
                connect(from, &ChartView::xRangeChanged, to, &ChartView::setXRange);
            }
        }
    }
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
    for (ChartView* panel : m_morePanels) {
        delete panel;
    }
    m_morePanels.clear();
    m_tabs->setTabVisible(ContactGroup, true);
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
    m_contactBar->setVisible(m_tabs->currentIndex() == ContactGroup &&
                             m_groups[ContactGroup]->currentWidget() == m_contactPage);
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
        // the contact force of a train of several pantographs: one picture per panel
        const std::vector<ChartView*> charts = i == ContactForce ? contactPanels() : std::vector{m_charts[i]};
        for (std::size_t k = 0; k < charts.size(); ++k) {
            const QString file = charts.size() > 1 ? QStringLiteral("%1-%2").arg(base).arg(k + 1) : base;
            if (!charts[k]->exportPng(file + QStringLiteral(".png"), size) ||
                !charts[k]->exportCsv(file + QStringLiteral(".csv"))) {
                if (error) {
                    *error = tr("Could not write %1.png or .csv.").arg(file);
                }
                return -1;
            }
            ++written;
        }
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
        m_pantograph->addItem(tr("each in its own panel"));
        m_pantograph->addItem(tr("all in one chart"));
        for (const PantographSpec& p : m_document->model().train.pantographs) {
            m_pantograph->addItem(QString::fromStdString(p.name));
        }
        if (m_options.pantograph + 2 >= m_pantograph->count()) {
            m_options.pantograph = -1;
        }
        m_pantograph->setCurrentIndex(m_options.pantograph < 0 ? -1 - m_options.pantograph : m_options.pantograph + 2);
    }
    for (int i = 0; i < ChartCount; ++i) {
        if (i != ContactForce) {
            fillChart(m_charts[i], static_cast<ResultChart>(i), m_document->model(), result.get(), m_options);
        }
    }
    fillContactPanels();
    updateContactControls();
    // the contact charts, statistics and assessment only for runs with a train; probes only when recorded
    const bool contact = result && result->contact && !result->contact->pantographs.empty();
    m_tabs->setTabVisible(ContactGroup, contact);
    m_tabs->setTabVisible(AssessmentGroup, contact);
    m_tabs->setTabVisible(ProbeGroup, !result || chartHasData(ResultChart::ProbeDisplacement, *result));
    if (contact && !m_tabs->isTabVisible(m_tabs->currentIndex())) {
        m_tabs->setCurrentIndex(ContactGroup);
    }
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
