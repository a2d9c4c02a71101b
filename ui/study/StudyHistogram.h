#pragma once
// The histogram of one statistic over the cases of a study (Monte Carlo mostly): bars counting
// the successful cases per bin, the accepted range of the statistic as a band, and a note with
// the summary of the distribution table (n, mean, P5, P50, P95, share in range).

#include "StudyPlot.h"

#include "study/Study.h"

#include <vector>

namespace catenary::ui {

class ChartView;

// Equal bins over [min, max] of the values: about sqrt(n) of them, from 5 (with 5 values or
// more) to 40; counts per bin, the last bin closed. Empty for no values.
struct HistogramBins {
    double start = 0.0;
    double width = 0.0;
    std::vector<int> counts;
};
HistogramBins histogramBins(const std::vector<double>& values);

void fillStudyHistogram(ChartView* chart, const study::PreparedStudy& study,
                        const std::vector<study::CaseResult>& results, const std::string& pantograph,
                        StudyStatistic statistic, const StudyRanges& ranges);

} // namespace catenary::ui
