#pragma once
// Charts and table of a parameter study: one statistic of one pantograph against the first
// parameter (one series per value of the second), the accepted range of the statistic drawn as a
// horizontal band, and a table of every case.

#include "post/Assessment.h"
#include "study/Study.h"

#include <QString>

#include <optional>
#include <vector>

class QTableWidget;

namespace catenary::ui {

class ChartView;

// The statistics shown against the parameter, in the order of the page's list.
enum class StudyStatistic { Mean, Std, StatMax, StatMin, Max, Min, ContactLoss, Uplift };
inline constexpr int kStudyStatisticCount = 8;

QString studyStatisticName(StudyStatistic statistic);   // "Fm", "σ", "Fm + 3σ", ...
std::string studyStatisticQuantity(StudyStatistic statistic); // the ranges file's name: "mean_N", ...
QString studyStatisticAxisTitle(StudyStatistic statistic);   // "mean contact force Fm [N]"

// The value of a statistic in a case (uplift in mm); nullopt for a failed case or a missing value.
std::optional<double> studyValue(const study::CaseResult& result, const std::string& pantograph,
                                 StudyStatistic statistic);

struct StudyRanges {
    const post::RangeSpec* ranges = nullptr; // none: no band
    std::string caseName;                    // empty: the case of each case's train speed
};

// Replaces the chart's content with `statistic` of `pantograph` against parameter `xParameter` of
// `study` for the finished cases among `results` (any order). Numbers only: a parameter holding
// strings is plotted at the index of its value. A grid or zip of two keys gives one curve per
// value of the other key; random samples, or more keys, give one point per case.
void fillStudyChart(ChartView* chart, const study::PreparedStudy& study,
                    const std::vector<study::CaseResult>& results, const std::string& pantograph,
                    StudyStatistic statistic, const StudyRanges& ranges, std::size_t xParameter = 0);

// A parameter's value with the precision of its quantity: N with 1 decimal, m to the mm, km/h
// with 1, Hz with 2, a count or a seed without decimals ("20479.7", not "20479.7107").
QString studyValueText(const study::ParameterSpec& parameter, const study::ParameterValue& value);

// One row per case in `results` (sorted by case number): the parameter values, the statistics of
// `pantograph`, the uplift, the wall time and the status.
void fillStudyTable(QTableWidget* table, const study::PreparedStudy& study,
                    const std::vector<study::CaseResult>& results, const std::string& pantograph);

} // namespace catenary::ui
