#include "ComparePanel.h"

#include "AssessmentRun.h"
#include "ChartView.h"
#include "CompareInputs.h"
#include "ResultCharts.h"

#include "fem/Mesh.h"

#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineSeries>
#include <QListWidget>
#include <QPushButton>
#include <QSplitter>
#include <QTableWidget>
#include <QTabWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <map>

namespace catenary::ui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

QList<QPointF> curve(const std::vector<double>& x, const std::vector<double>& y) {
    QList<QPointF> points;
    const std::size_t n = std::min(x.size(), y.size());
    points.reserve(static_cast<qsizetype>(n));
    for (std::size_t i = 0; i < n; ++i) {
        if (std::isfinite(x[i]) && std::isfinite(y[i])) {
            points.append(QPointF(x[i], y[i]));
        }
    }
    return points;
}

// The pantograph names of all runs, in the order they first appear.
QStringList pantographNames(const std::vector<std::shared_ptr<const RunRecord>>& runs) {
    QStringList names;
    for (const auto& run : runs) {
        for (const RunPantograph& p : run->pantographs) {
            if (!names.contains(qs(p.name))) {
                names << qs(p.name);
            }
        }
    }
    return names;
}

const RunPantograph* findPantograph(const RunRecord& run, const QString& name) {
    for (const RunPantograph& p : run.pantographs) {
        if (qs(p.name) == name) {
            return &p;
        }
    }
    return nullptr;
}

struct Quantity {
    const char* label;
    double RunPantograph::*value;
    int decimals;
};

constexpr Quantity kQuantities[] = {
    {"Fm [N]", &RunPantograph::mean, 1},          {"sigma [N]", &RunPantograph::std, 1},
    {"Fm+3sigma [N]", &RunPantograph::statMax, 1}, {"Fm-3sigma [N]", &RunPantograph::statMin, 1},
    {"max [N]", &RunPantograph::max, 1},           {"min [N]", &RunPantograph::min, 1},
    {"contact loss [%]", &RunPantograph::contactLossPercent, 2}};

} // namespace

ComparePanel::ComparePanel(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("comparePanel"));
    auto* side = new QWidget;
    side->setMaximumWidth(320); // the charts keep the room for their legends at 1280 x 720
    auto* sideLayout = new QVBoxLayout(side);
    sideLayout->setContentsMargins(0, 0, 0, 0);
    sideLayout->addWidget(new QLabel(tr("Runs (the first is the reference):")));
    m_list = new QListWidget;
    m_list->setObjectName(QStringLiteral("compareRuns"));
    sideLayout->addWidget(m_list, 1);
    auto* add = new QPushButton(tr("Add…"));
    add->setToolTip(tr("Add the run of a results folder"));
    add->setObjectName(QStringLiteral("compareAdd"));
    m_remove = new QPushButton(tr("Remove"));
    m_remove->setObjectName(QStringLiteral("compareRemove"));
    auto* clear = new QPushButton(tr("Clear"));
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(add);
    buttons->addWidget(m_remove);
    buttons->addWidget(clear);
    sideLayout->addLayout(buttons);
    m_hint = new QLabel;
    m_hint->setWordWrap(true);
    sideLayout->addWidget(m_hint);
    connect(add, &QPushButton::clicked, this, &ComparePanel::addFolderRequested);
    connect(m_remove, &QPushButton::clicked, this, [this] {
        if (m_list->currentRow() >= 0) {
            removeRun(m_list->currentRow());
        }
    });
    connect(clear, &QPushButton::clicked, this, &ComparePanel::clearRuns);

    auto* main = new QWidget;
    auto* mainLayout = new QVBoxLayout(main);
    mainLayout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Pantograph:")));
    m_pantograph = new QComboBox;
    m_pantograph->setObjectName(QStringLiteral("comparePantograph"));
    bar->addWidget(m_pantograph);
    m_raw = new QCheckBox(tr("Unfiltered force"));
    bar->addWidget(m_raw);
    bar->addStretch(1);
    mainLayout->addLayout(bar);
    m_tabs = new QTabWidget;
    m_inputs = new QTableWidget;
    m_inputs->setObjectName(QStringLiteral("compareInputs"));
    m_inputs->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_inputs->setWordWrap(true);
    m_force = new ChartView;
    m_table = new QTableWidget;
    m_table->setObjectName(QStringLiteral("compareStatistics"));
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_uplift = new ChartView;
    m_envelope = new ChartView;
    m_tabs->addTab(m_inputs, tr("Inputs && verdicts"));
    m_tabs->addTab(m_force, tr("Contact force"));
    m_tabs->addTab(m_table, tr("Statistics"));
    m_tabs->addTab(m_uplift, tr("Uplift at supports"));
    m_tabs->addTab(m_envelope, tr("Uplift envelope"));
    mainLayout->addWidget(m_tabs, 1);
    connect(m_pantograph, &QComboBox::currentIndexChanged, this, [this] {
        fillForce();
    });
    connect(m_raw, &QCheckBox::toggled, this, [this] { fillForce(); });

    auto* splitter = new QSplitter;
    splitter->addWidget(side);
    splitter->addWidget(main);
    splitter->setStretchFactor(1, 1);
    splitter->setSizes({200, 1080});
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(splitter);
    update();
}

void ComparePanel::addRun(std::shared_ptr<const RunRecord> run) {
    m_runs.push_back(std::move(run));
    update();
}

bool ComparePanel::addFolder(const QString& path, QString* error) {
    try {
        addRun(std::make_shared<RunRecord>(readResultFolder(path.toStdString())));
        return true;
    } catch (const std::exception& e) {
        if (error) {
            *error = QString::fromUtf8(e.what());
        }
        return false;
    }
}

void ComparePanel::removeRun(int index) {
    if (index >= 0 && index < runCount()) {
        m_runs.erase(m_runs.begin() + index);
        update();
    }
}

void ComparePanel::clearRuns() {
    m_runs.clear();
    update();
}

void ComparePanel::setPantograph(int index) { m_pantograph->setCurrentIndex(std::clamp(index + 1, 0, m_pantograph->count() - 1)); }

void ComparePanel::setRawForce(bool on) { m_raw->setChecked(on); }

void ComparePanel::showPage(Page page) {
    QWidget* pages[PageCount] = {m_force, m_table, m_uplift, m_envelope, m_inputs};
    m_tabs->setCurrentWidget(pages[page]);
}

ChartView* ComparePanel::chart(Page page) const {
    switch (page) {
    case ContactForce: return m_force;
    case Uplift: return m_uplift;
    case Envelope: return m_envelope;
    default: return nullptr;
    }
}

void ComparePanel::update() {
    std::vector<study::InputDifference> differences;
    try {
        differences = runDifferences(m_runs);
    } catch (const std::exception&) {
        differences.clear(); // a model that does not serialize: the runs keep their plain names
    }
    m_names = runNames(m_runs, differences);
    m_list->clear();
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        const RunRecord& r = *m_runs[i];
        auto* item = new QListWidgetItem(m_names[static_cast<qsizetype>(i)], m_list);
        item->setToolTip(QStringLiteral("%1\n%2").arg(qs(r.name), r.folder.empty() ? tr("a run of the open document")
                                                                                     : qs(r.folder)));
    }
    static const post::RangeSpec ranges = bundledRanges();
    fillInputsTable(m_inputs, m_runs, m_names, differences, ranges, qs(ranges.name));
    m_remove->setEnabled(!m_runs.empty());
    m_hint->setText(m_runs.size() < 2 ? tr("Add a second run to compare: File > Compare with results folder…, "
                                           "or Run > Compare with the previous run after a run.")
                                      : QString());
    updatePantographs();
    fillForce();
    fillTable();
    fillUplift();
    fillEnvelope();
    Q_EMIT runsChanged();
}

void ComparePanel::updatePantographs() {
    const QString current = m_pantograph->currentText();
    const QSignalBlocker block(m_pantograph);
    m_pantograph->clear();
    m_pantograph->addItem(tr("all"));
    m_pantograph->addItems(pantographNames(m_runs));
    const int index = m_pantograph->findText(current);
    m_pantograph->setCurrentIndex(index >= 0 ? index : 0);
}

void ComparePanel::fillForce() {
    m_force->clearSeries(m_raw->isChecked() ? tr("Contact force of each run (unfiltered)")
                                            : tr("Contact force of each run (filtered)"),
                         tr("pantograph position x [m]"), tr("contact force [N]"));
    const QStringList names = pantographNames(m_runs);
    const QString only = m_pantograph->currentIndex() > 0 ? m_pantograph->currentText() : QString();
    const bool withPantograph = only.isEmpty() && names.size() > 1;
    double from = 0.0, to = 0.0;
    std::vector<QList<QPointF>> shown;
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        const auto& run = m_runs[i];
        for (const RunPantograph& p : run->pantographs) {
            if (!only.isEmpty() && qs(p.name) != only) {
                continue;
            }
            if (to <= from && p.to > p.from) {
                from = p.from;
                to = p.to;
            }
            const QString name = withPantograph ? QStringLiteral("%1: %2").arg(m_names[static_cast<qsizetype>(i)], qs(p.name))
                                                : m_names[static_cast<qsizetype>(i)];
            const QList<QPointF> points = curve(p.position, m_raw->isChecked() ? p.rawForce : p.filteredForce);
            m_force->addSeries(name, points);
            shown.push_back(points);
        }
    }
    markRunLine(m_force);
    if (to > from) {
        // x and y of the analysis section by default (not the spikes at the ends of the line)
        double lo = 1e300, hi = -1e300;
        for (const QList<QPointF>& points : shown) {
            for (const QPointF& q : points) {
                if (q.x() >= from && q.x() <= to) {
                    lo = std::min(lo, q.y());
                    hi = std::max(hi, q.y());
                }
            }
        }
        m_force->addBand(tr("analysis section"), from, to);
        const double pad = 0.08 * (hi - lo);
        m_force->setPreferredRange(std::pair(from - 0.1 * (to - from), to + 0.1 * (to - from)),
                                   hi > lo ? std::optional(std::pair(lo - pad, hi + pad)) : std::nullopt);
    }
    if (m_runs.empty()) {
        m_force->setNote(tr("no runs: add a results folder"));
    } else if (names.isEmpty()) {
        m_force->setNote(tr("no contact force: the runs have no train"));
    }
    m_force->finish();
}

void ComparePanel::fillTable() {
    QStringList header;
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        header << m_names[static_cast<qsizetype>(i)];
        if (i > 0) {
            header << tr("%1. − 1. ").arg(i + 1) << tr("%1. − 1. [%]").arg(i + 1);
        }
    }
    QStringList rows;
    std::vector<std::vector<double>> values; // per row, per run (NaN: not in this run)
    for (const QString& pantograph : pantographNames(m_runs)) {
        for (const Quantity& q : kQuantities) {
            rows << QStringLiteral("%1 %2").arg(pantograph, QLatin1String(q.label));
            values.emplace_back();
            for (const auto& run : m_runs) {
                const RunPantograph* p = findPantograph(*run, pantograph);
                values.back().push_back(p ? (*p).*(q.value) : std::nan(""));
            }
        }
    }
    rows << tr("largest uplift at a support [mm]");
    values.emplace_back();
    for (const auto& run : m_runs) {
        values.back().push_back(run->pantographs.empty() ? std::nan("") : 1000.0 * run->maxUpliftAtSupports);
    }
    m_table->clear();
    m_table->setColumnCount(static_cast<int>(header.size()));
    m_table->setRowCount(m_runs.empty() ? 0 : static_cast<int>(rows.size()));
    m_table->setHorizontalHeaderLabels(header);
    m_table->setVerticalHeaderLabels(rows);
    const auto text = [](double v, int decimals) {
        return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("—");
    };
    for (int r = 0; r < m_table->rowCount(); ++r) {
        const int decimals = r < static_cast<int>(rows.size()) - 1
                                 ? kQuantities[static_cast<std::size_t>(r) % std::size(kQuantities)].decimals : 1;
        const std::vector<double>& v = values[static_cast<std::size_t>(r)];
        int column = 0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            m_table->setItem(r, column++, new QTableWidgetItem(text(v[i], decimals)));
            if (i > 0) {
                const double d = v[i] - v[0];
                const double percent = v[0] != 0.0 ? 100.0 * d / std::abs(v[0]) : std::nan("");
                m_table->setItem(r, column++, new QTableWidgetItem(text(d, decimals)));
                m_table->setItem(r, column++, new QTableWidgetItem(text(percent, 1)));
            }
        }
    }
    for (int c = 0; c < m_table->columnCount(); ++c) {
        const std::size_t run = c == 0 ? 0 : static_cast<std::size_t>((c - 1) / 3 + 1);
        m_table->horizontalHeaderItem(c)->setToolTip(qs(m_runs[run]->name));
    }
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    m_table->resizeColumnsToContents();
    for (int c = 0; c < m_table->columnCount(); ++c) {
        m_table->setColumnWidth(c, std::min(m_table->columnWidth(c), 260));
    }
}

void ComparePanel::fillUplift() {
    m_uplift->clearSeries(tr("Largest uplift at the contact-wire supports"), tr("support position x [m]"),
                          tr("largest uplift [mm]"));
    m_uplift->setYFromZero(true);
    QStringList notes;
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        const auto& run = m_runs[i];
        std::map<std::string, QList<QPointF>> byWire;
        for (const RunUplift& u : run->uplift) {
            byWire[u.wire].append(QPointF(u.x, 1000.0 * u.maxUplift));
        }
        for (auto& [wire, points] : byWire) {
            std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
            const QString name = byWire.size() > 1 ? QStringLiteral("%1: %2").arg(m_names[static_cast<qsizetype>(i)], qs(wire))
                                                   : m_names[static_cast<qsizetype>(i)];
            m_uplift->addSeries(name, points);
            m_uplift->addScatter(tr("%1 supports").arg(name), points);
        }
        if (!run->pantographs.empty()) {
            notes << tr("%1: largest in the section %2 mm").arg(m_names[static_cast<qsizetype>(i)]).arg(1000.0 * run->maxUpliftAtSupports, 0, 'f', 1);
        }
    }
    markRunLine(m_uplift);
    m_uplift->setNote(notes.join(QLatin1Char('\n')));
    m_uplift->finish();
}

void ComparePanel::markRunLine(ChartView* chart) {
    for (const auto& run : m_runs) {
        if (!run->model) {
            continue;
        }
        try {
            markLine(chart, buildMesh(*run->model)); // the mesh alone, no statics: cheap
        } catch (const std::exception&) {
            // a line that cannot be meshed has no marks
        }
        return;
    }
}

void ComparePanel::fillEnvelope() {
    m_envelope->clearSeries(tr("Uplift envelope of the contact wires"), tr("position x [m]"),
                            tr("vertical displacement uz [mm]"));
    QStringList missing;
    for (std::size_t i = 0; i < m_runs.size(); ++i) {
        const auto& run = m_runs[i];
        if (!run->hasEnvelope) {
            missing << m_names[static_cast<qsizetype>(i)];
            continue;
        }
        std::map<std::string, std::pair<QList<QPointF>, QList<QPointF>>> byWire;
        for (const RunEnvelopePoint& e : run->envelope) {
            byWire[e.wire].first.append(QPointF(e.x, 1000.0 * e.maxUz)); // mm, as the uplift at supports
            byWire[e.wire].second.append(QPointF(e.x, 1000.0 * e.minUz));
        }
        for (auto& [wire, curves] : byWire) {
            const QString name = byWire.size() > 1 ? QStringLiteral("%1: %2").arg(m_names[static_cast<qsizetype>(i)], qs(wire))
                                                   : m_names[static_cast<qsizetype>(i)];
            QLineSeries* up = m_envelope->addSeries(tr("%1 max").arg(name), curves.first);
            QLineSeries* down = m_envelope->addSeries(tr("%1 min").arg(name), curves.second);
            QPen pen = down->pen();
            pen.setColor(up->pen().color());
            pen.setStyle(Qt::DashLine);
            down->setPen(pen);
        }
    }
    markRunLine(m_envelope);
    if (!missing.isEmpty()) {
        m_envelope->setNote(tr("no envelope in this result: %1").arg(missing.join(QStringLiteral(", "))));
    }
    m_envelope->finish();
}

} // namespace catenary::ui
