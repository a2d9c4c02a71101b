#include "StatisticsTable.h"

#include "run/Job.h"

#include <QCoreApplication>
#include <QHeaderView>
#include <QTableWidget>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("StatisticsTable", text); }

QString bandName(const post::FilterBand& band) {
    return band.low > 0.0 ? tr("%1-%2 Hz").arg(band.low).arg(band.high) : tr("0-%1 Hz").arg(band.high);
}

} // namespace

std::vector<StatisticsRow> statisticsRows(const JobResult& result) {
    std::vector<StatisticsRow> rows;
    if (!result.contact) {
        return rows;
    }
    for (std::size_t k = 0; k < result.contact->pantographs.size(); ++k) {
        const post::PantographAnalysis& p = result.contact->pantographs[k];
        const QString name = QString::fromStdString(p.name);
        for (std::size_t b = 0; b < p.bands.size() && b < p.bandStatistics.size(); ++b) {
            rows.push_back({name, bandName(p.bands[b].band), p.bandStatistics[b], std::nullopt, p.bands[b].band.low > 0.0});
            // the estimate compares the statistics of the first band (PantographAnalysis::statistics)
            if (b == 0 && result.errorEstimate && k < result.errorEstimate->pantographs.size()) {
                rows.back().error = result.errorEstimate->pantographs[k].error;
            }
        }
        for (const post::SpanStatistics& span : p.spans) { // on the first band
            rows.push_back({name, tr("span %1-%2 m").arg(span.from, 0, 'f', 0).arg(span.to, 0, 'f', 0),
                            span.statistics, std::nullopt});
        }
    }
    return rows;
}

QStringList statisticsHeader() {
    return {tr("Pantograph"), tr("Band / span"), tr("Fm [N]"),  tr("σ [N]"),   tr("Fm+3σ [N]"),
            tr("Fm−3σ [N]"),  tr("max [N]"),     tr("min [N]"), tr("samples"), tr("contact loss [%]")};
}

QStringList statisticsCells(const StatisticsRow& row) {
    const post::ForceStatistics& s = row.s;
    auto n = [](double v, int decimals = 1) {
        const QString text = QString::number(v, 'f', decimals);
        return text.startsWith(QLatin1Char('-')) && text.toDouble() == 0.0 ? text.mid(1) : text; // no "-0.0"
    };
    const std::optional<post::ForceStatistics>& e = row.error;
    auto pm = [&n, &e](double v, double error, int decimals = 1) {
        return e ? QStringLiteral("%1 ± %2").arg(n(v, decimals), n(error, decimals)) : n(v, decimals);
    };
    if (row.bandPass) {
        const QString none = QStringLiteral("—");
        return {row.pantograph, row.part, none, n(s.std), none, none, n(s.max), n(s.min),
                QString::number(s.samples), n(s.contactLossPercent, 2)};
    }
    if (!e) {
        return {row.pantograph, row.part,  n(s.mean), n(s.std),
                n(s.statMax),   n(s.statMin), n(s.max), n(s.min),
                QString::number(s.samples), n(s.contactLossPercent, 2)};
    }
    return {row.pantograph,
            row.part,
            pm(s.mean, e->mean),
            pm(s.std, e->std),
            pm(s.statMax, e->statMax),
            pm(s.statMin, e->statMin),
            pm(s.max, e->max),
            pm(s.min, e->min),
            QString::number(s.samples),
            pm(s.contactLossPercent, e->contactLossPercent, 2)};
}

void fillStatisticsTable(QTableWidget* table, const JobResult* result) {
    const QStringList header = statisticsHeader();
    table->clear();
    table->setColumnCount(static_cast<int>(header.size()));
    table->setHorizontalHeaderLabels(header);
    const std::vector<StatisticsRow> rows = result ? statisticsRows(*result) : std::vector<StatisticsRow>{};
    table->setRowCount(static_cast<int>(rows.size()));
    for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
        const QStringList cells = statisticsCells(rows[static_cast<std::size_t>(r)]);
        for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setFlags(Qt::ItemIsSelectable | Qt::ItemIsEnabled);
            if (c >= 2) {
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            }
            if (rows[static_cast<std::size_t>(r)].bandPass && cells[c] == QStringLiteral("—")) {
                item->setToolTip(tr("A band-pass signal fluctuates about 0 N: it has no mean force, and Fm ± 3σ "
                                    "is no force level. σ, max and min are those of the fluctuation."));
            }
            table->setItem(r, c, item);
        }
    }
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->resizeColumnsToContents();
}

} // namespace catenary::ui
