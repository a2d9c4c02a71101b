#pragma once
// The contact-force statistics of every pantograph, whether or not a ranges case applies: one
// row per filter band over the analysis section and one per span of the section (on the first
// band). Shown in the results panel and written into the report.

#include "post/Statistics.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

class QTableWidget;

namespace catenary {
struct JobResult;
}

namespace catenary::ui {

struct StatisticsRow {
    QString pantograph;
    QString part;              // "0-20 Hz", or "span 240-300 m" (on the first band)
    post::ForceStatistics s;
    std::optional<post::ForceStatistics> error; // estimated discretization error (analysis section row)
    // A band-pass band (e.g. 5-20 Hz): the signal fluctuates about 0 N, so its mean and Fm ± 3σ
    // are no force levels and show as "—"; σ, max and min are those of the fluctuation.
    bool bandPass = false;
};

std::vector<StatisticsRow> statisticsRows(const JobResult& result);
QStringList statisticsHeader(); // the column titles, with units
QStringList statisticsCells(const StatisticsRow& row); // one text per column; "27.9 ± 0.1" with an error
// Fills `table` with the rows (cleared when the result has no contact analysis).
void fillStatisticsTable(QTableWidget* table, const JobResult* result);

} // namespace catenary::ui
