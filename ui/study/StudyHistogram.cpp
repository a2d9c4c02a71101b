#include "StudyHistogram.h"

#include "ChartView.h"

#include "post/AssessmentCase.h"
#include "study/DistributionTable.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace catenary::ui {
namespace {

constexpr int kMinBins = 5, kMaxBins = 40;

QString number(double v, int decimals) {
    return std::isfinite(v) ? QString::number(v, 'f', decimals) : QStringLiteral("-");
}

// The row of the distribution table for the statistic (the uplift row has no pantograph).
const study::DistributionRow* rowFor(const study::DistributionTable& table, const std::string& pantograph,
                                     StudyStatistic statistic) {
    const std::string quantity = studyStatisticQuantity(statistic);
    for (const study::DistributionRow& row : table.rows) {
        if (row.quantity == quantity && (statistic == StudyStatistic::Uplift || row.pantograph == pantograph)) {
            return &row;
        }
    }
    return nullptr;
}

// The accepted ranges of the quantity over the cases: one per ranges case that applies.
std::map<std::string, std::pair<double, double>> rangesOf(const study::PreparedStudy& study,
                                                          const std::vector<study::CaseResult>& results,
                                                          StudyStatistic statistic, const StudyRanges& ranges) {
    std::map<std::string, std::pair<double, double>> found;
    if (!ranges.ranges) {
        return found;
    }
    const std::string quantity = studyStatisticQuantity(statistic);
    for (const study::CaseResult& r : results) {
        if (!r.ok || r.number == 0 || r.number > study.cases.size()) {
            continue;
        }
        const std::string name =
            post::chooseCase(*ranges.ranges, study.cases[r.number - 1].model, ranges.caseName).name;
        if (name.empty()) {
            continue;
        }
        const auto& quantities = ranges.ranges->cases.at(name);
        if (const auto it = quantities.find(quantity); it != quantities.end()) {
            found.emplace(name, it->second);
        }
    }
    return found;
}

} // namespace

HistogramBins histogramBins(const std::vector<double>& values) {
    HistogramBins bins;
    if (values.empty()) {
        return bins;
    }
    const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
    const auto n = static_cast<int>(values.size());
    const int count = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))),
                                 std::min(kMinBins, n), kMaxBins);
    // Equal values still get a bar of some width.
    const double span = *hi - *lo > 0.0 ? *hi - *lo : std::max(1e-6, 0.01 * std::abs(*hi));
    bins.start = *hi - *lo > 0.0 ? *lo : *lo - 0.5 * span;
    bins.width = span / count;
    bins.counts.assign(static_cast<std::size_t>(count), 0);
    for (const double v : values) {
        const auto k = static_cast<int>(std::floor((v - bins.start) / bins.width));
        ++bins.counts[static_cast<std::size_t>(std::clamp(k, 0, count - 1))];
    }
    return bins;
}

void fillStudyHistogram(ChartView* chart, const study::PreparedStudy& study,
                        const std::vector<study::CaseResult>& results, const std::string& pantograph,
                        StudyStatistic statistic, const StudyRanges& ranges) {
    const QString of = statistic == StudyStatistic::Uplift ? QString() : QObject::tr(" of %1").arg(QString::fromStdString(pantograph));
    chart->clearSeries(QObject::tr("Distribution of %1%2 over the cases").arg(studyStatisticName(statistic), of),
                       studyStatisticAxisTitle(statistic), QObject::tr("cases"));
    chart->setYFromZero(true);
    chart->setYCounts(true);
    chart->setXNice(true); // the bars and bands stay in view, the ticks at round values
    std::vector<double> values;
    for (const study::CaseResult& r : results) {
        if (const std::optional<double> v = studyValue(r, pantograph, statistic)) {
            values.push_back(*v);
        }
    }
    const HistogramBins bins = histogramBins(values);
    if (!bins.counts.empty()) {
        QList<QPointF> outline{QPointF(bins.start, 0.0)};
        double x = bins.start;
        for (const int count : bins.counts) {
            outline.append(QPointF(x, count));
            outline.append(QPointF(x + bins.width, count));
            x += bins.width;
        }
        outline.append(QPointF(x, 0.0));
        chart->addArea(QObject::tr("cases per bin"), outline);
    }
    double xLo = bins.start, xHi = bins.start + bins.width * static_cast<double>(bins.counts.size());
    for (const auto& [name, range] : rangesOf(study, results, statistic, ranges)) {
        chart->addBand(QObject::tr("accepted range (%1)").arg(QString::fromStdString(name)), range.first, range.second);
        xLo = std::min(xLo, range.first);
        xHi = std::max(xHi, range.second);
    }
    const study::DistributionTable table = study::distributionTable(study, results, {ranges.ranges, ranges.caseName});
    if (const study::DistributionRow* row = rowFor(table, pantograph, statistic); row && row->summary.count > 0) {
        const int decimals = statistic == StudyStatistic::ContactLoss ? 2 : 1;
        const study::SampleSummary& s = row->summary;
        QString note = QObject::tr("n = %1   mean %2   sd %3\nP5 %4   P50 %5   P95 %6")
                           .arg(s.count).arg(number(s.mean, decimals), number(s.std, decimals), number(s.p5, decimals),
                                             number(s.p50, decimals), number(s.p95, decimals));
        if (row->assessed > 0) {
            note += QObject::tr("\nin range: %1 % of %2")
                        .arg(100.0 * static_cast<double>(row->inRange) / static_cast<double>(row->assessed), 0, 'f', 1)
                        .arg(row->assessed);
        }
        chart->setNote(note);
    }
    if (!bins.counts.empty() && xHi > xLo) { // the bars and every range band in view
        const double pad = 0.05 * (xHi - xLo);
        chart->setPreferredRange(std::pair(xLo - pad, xHi + pad), std::nullopt);
    }
    chart->finish();
}

} // namespace catenary::ui
