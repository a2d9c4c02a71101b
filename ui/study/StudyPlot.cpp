#include "StudyPlot.h"

#include "ChartView.h"

#include "study/ParameterLabel.h"
#include "util/Units.h"

#include <QHeaderView>
#include <QLineSeries>
#include <QTableWidget>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace catenary::ui {
namespace {

QString qs(const std::string& text) { return QString::fromStdString(text); }

constexpr double kMillimetresPerMetre = 1000.0;

const study::PantographRow* rowOf(const study::CaseResult& r, const std::string& name) {
    for (const study::PantographRow& p : r.pantographs) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

QString valueText(const study::ParameterSpec& p, const study::ParameterValue& v) { return studyValueText(p, v); }

// The decimals a value of this unit is shown with; -1: as given (up to 12 digits).
int decimalsOfUnit(const std::string& unit) {
    if (unit == "N" || unit == "km/h" || unit == "%" || unit == "mm") {
        return 1;
    }
    if (unit == "m") {
        return 3;
    }
    if (unit == "Hz" || unit == "kg/m" || unit == "kg") {
        return 3;
    }
    return -1;
}

double xOf(const study::ParameterSpec& param, std::size_t index) {
    const study::ParameterValue& v = param.values[index];
    return v.number ? *v.number : static_cast<double>(index);
}

// The accepted-range bands: one per case of the ranges file, over the x values of the points it
// applies to (widened by half the spacing of the values, so that a single point shows a band).
void addRangeBands(ChartView* chart, const study::ParameterSpec& xParam, const std::vector<double>& xsOfCase,
                   const std::vector<std::string>& caseOfCase, StudyStatistic statistic, const StudyRanges& ranges) {
    const std::string quantity = studyStatisticQuantity(statistic);
    std::map<std::string, std::pair<double, double>> extent; // case name -> x range of its points
    for (std::size_t k = 0; k < xsOfCase.size(); ++k) {
        if (caseOfCase[k].empty()) {
            continue;
        }
        auto [it, inserted] = extent.try_emplace(caseOfCase[k], xsOfCase[k], xsOfCase[k]);
        it->second.first = std::min(it->second.first, xsOfCase[k]);
        it->second.second = std::max(it->second.second, xsOfCase[k]);
    }
    std::vector<double> xs;
    for (const study::ParameterValue& v : xParam.values) {
        xs.push_back(v.number.value_or(static_cast<double>(xs.size())));
    }
    std::sort(xs.begin(), xs.end());
    double spacing = 0.0;
    for (std::size_t k = 1; k < xs.size(); ++k) {
        const double d = xs[k] - xs[k - 1];
        spacing = d > 0.0 && (spacing == 0.0 || d < spacing) ? d : spacing;
    }
    for (const auto& [caseName, x] : extent) {
        const auto found = ranges.ranges->cases.at(caseName).find(quantity);
        if (found == ranges.ranges->cases.at(caseName).end()) {
            continue; // the case gives no range for this statistic
        }
        const QString name = QObject::tr("accepted range (%1)").arg(qs(caseName));
        if (extent.size() == 1 && !ranges.caseName.empty()) {
            chart->addYBand(name, found->second.first, found->second.second); // the whole chart
        } else {
            const double pad = spacing > 0.0 ? 0.5 * spacing : std::max(0.5, 0.02 * std::abs(x.first));
            chart->addYBand(name, found->second.first, found->second.second,
                            std::pair(x.first - pad, x.second + pad));
        }
    }
}

} // namespace

QString studyValueText(const study::ParameterSpec& parameter, const study::ParameterValue& value) {
    if (!value.number) {
        return qs(value.label());
    }
    const double v = *value.number;
    const bool seed = parameter.distribution && parameter.distribution->kind == study::DistributionKind::Seed;
    if (seed || (std::abs(v) < 1e15 && v == std::round(v) && !parameter.distribution)) {
        return QString::number(v, 'f', 0); // a seed, a count or a whole value of a list
    }
    const int decimals = decimalsOfUnit(study::keyUnit(parameter.path.substr(parameter.path.rfind('/') + 1)));
    if (decimals < 0) {
        return QString::number(v, 'g', parameter.distribution ? 4 : 12);
    }
    const QString text = QString::number(v, 'f', decimals);
    return text.toDouble() == 0.0 && text.startsWith(QLatin1Char('-')) ? text.mid(1) : text; // no "-0.0"
}

QString studyStatisticName(StudyStatistic statistic) {
    static const std::array<QString, kStudyStatisticCount> names = {
        QStringLiteral("Fm"),  QStringLiteral("σ"),   QStringLiteral("Fm + 3σ"),      QStringLiteral("Fm − 3σ"),
        QStringLiteral("max"), QStringLiteral("min"), QStringLiteral("contact loss"), QStringLiteral("uplift")};
    return names[static_cast<std::size_t>(statistic)];
}

std::string studyStatisticQuantity(StudyStatistic statistic) {
    return std::string(post::kQuantities[static_cast<std::size_t>(statistic) < 6
                                             ? static_cast<std::size_t>(statistic)
                                             : statistic == StudyStatistic::ContactLoss ? 7 : 6]);
}

QString studyStatisticAxisTitle(StudyStatistic statistic) {
    static const std::array<QString, kStudyStatisticCount> titles = {
        QObject::tr("mean contact force Fm [N]"),
        QObject::tr("standard deviation σ [N]"),
        QObject::tr("statistical maximum Fm + 3σ [N]"),
        QObject::tr("statistical minimum Fm − 3σ [N]"),
        QObject::tr("actual maximum [N]"),
        QObject::tr("actual minimum [N]"),
        QObject::tr("contact loss [%]"),
        QObject::tr("maximum uplift at supports [mm]")};
    return titles[static_cast<std::size_t>(statistic)];
}

std::optional<double> studyValue(const study::CaseResult& result, const std::string& pantograph,
                                 StudyStatistic statistic) {
    if (!result.ok) {
        return std::nullopt;
    }
    if (statistic == StudyStatistic::Uplift) {
        return result.maxUpliftAtSupports ? std::optional(kMillimetresPerMetre * *result.maxUpliftAtSupports)
                                          : std::nullopt;
    }
    const study::PantographRow* row = rowOf(result, pantograph);
    if (!row) {
        return std::nullopt;
    }
    const std::array<double, 7> values = {row->mean, row->std, row->statMax, row->statMin,
                                          row->max,  row->min, row->contactLossPercent};
    const double v = values[static_cast<std::size_t>(statistic)];
    return std::isfinite(v) ? std::optional(v) : std::nullopt;
}

void fillStudyChart(ChartView* chart, const study::PreparedStudy& study,
                    const std::vector<study::CaseResult>& results, const std::string& pantograph,
                    StudyStatistic statistic, const StudyRanges& ranges, std::size_t xParameter) {
    const std::size_t xp = std::min(xParameter, study.spec.parameters.size() - 1);
    const study::ParameterSpec& xParam = study.spec.parameters[xp];
    const std::string xLabel = study::parameterLabel(xParam.path);
    const QString of = statistic == StudyStatistic::Uplift ? QString() : QObject::tr(" of %1").arg(qs(pantograph));
    chart->clearSeries(QObject::tr("%1%2 against %3")
                           .arg(studyStatisticName(statistic), of, qs(xLabel.substr(0, xLabel.find(" [")))),
                       qs(xLabel), studyStatisticAxisTitle(statistic));
    // a grid or zip of two keys: one curve per value of the other key; else one point per case
    const bool random = study.spec.mode == study::StudyMode::Random;
    const bool curves = !random && study.spec.parameters.size() == 2;
    const std::size_t other = 1 - std::min<std::size_t>(xp, 1);
    std::map<std::size_t, QList<QPointF>> series;
    std::vector<double> xs;
    std::vector<std::string> caseNames;
    for (const study::CaseResult& r : results) {
        if (r.number == 0 || r.number > study.cases.size()) {
            continue;
        }
        const study::StudyCase& c = study.cases[r.number - 1];
        const std::optional<double> y = studyValue(r, pantograph, statistic);
        if (!y) {
            continue;
        }
        const double x = xOf(xParam, c.valueIndex[xp]);
        series[curves ? c.valueIndex[other] : 0].append(QPointF(x, *y));
        xs.push_back(x);
        std::string caseName = ranges.caseName;
        if (ranges.ranges && caseName.empty()) {
            caseName = post::caseForSpeed(*ranges.ranges, kmPerHourFromMetresPerSecond(c.model.train.speed)).value_or(std::string());
        }
        caseNames.push_back(ranges.ranges && ranges.ranges->cases.contains(caseName) ? caseName : std::string());
    }
    for (auto& [index, points] : series) {
        std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
        QString name = studyStatisticName(statistic);
        if (curves) {
            const study::ParameterSpec& p = study.spec.parameters[other];
            const std::string label = study::parameterLabel(p.path);
            const std::string unit = study::keyUnit(p.path.substr(p.path.rfind('/') + 1));
            name = QStringLiteral("%1 = %2%3")
                       .arg(qs(label.substr(0, label.find(" ["))), valueText(p, p.values[index]),
                            unit.empty() ? QString() : QStringLiteral(" ") + qs(unit));
        }
        if (curves || study.spec.parameters.size() == 1) {
            QLineSeries* line = chart->addSeries(name, points);
            line->setPointsVisible(true);
        } else {
            chart->addScatter(QObject::tr("%1, one point per case").arg(name), points); // no order to join them in
        }
    }
    if (ranges.ranges) {
        addRangeBands(chart, xParam, xs, caseNames, statistic, ranges);
    }
    chart->finish();
}

void fillStudyTable(QTableWidget* table, const study::PreparedStudy& study,
                    const std::vector<study::CaseResult>& results, const std::string& pantograph) {
    QStringList headers{QObject::tr("Case")};
    for (const study::ParameterSpec& p : study.spec.parameters) {
        headers << qs(study::parameterLabel(p.path));
    }
    for (int s = 0; s < kStudyStatisticCount; ++s) {
        const auto statistic = static_cast<StudyStatistic>(s);
        headers << studyStatisticName(statistic) +
                       (statistic == StudyStatistic::ContactLoss ? QStringLiteral(" [%]")
                        : statistic == StudyStatistic::Uplift    ? QStringLiteral(" [mm]")
                                                                 : QStringLiteral(" [N]"));
    }
    headers << QObject::tr("Wall [s]") << QObject::tr("Status");
    std::vector<const study::CaseResult*> sorted;
    for (const study::CaseResult& r : results) {
        if (r.number >= 1 && r.number <= study.cases.size()) {
            sorted.push_back(&r);
        }
    }
    std::sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) { return a->number < b->number; });
    table->clear();
    table->setColumnCount(static_cast<int>(headers.size()));
    table->setHorizontalHeaderLabels(headers);
    table->setRowCount(static_cast<int>(sorted.size()));
    const auto cell = [&](int row, int column, const QString& text) {
        auto* item = new QTableWidgetItem(text);
        item->setFlags(item->flags() & ~Qt::ItemIsEditable);
        item->setTextAlignment(column + 1 == headers.size() ? Qt::AlignLeft | Qt::AlignVCenter
                                                           : Qt::AlignRight | Qt::AlignVCenter);
        table->setItem(row, column, item);
    };
    for (int row = 0; row < static_cast<int>(sorted.size()); ++row) {
        const study::CaseResult& r = *sorted[static_cast<std::size_t>(row)];
        const study::StudyCase& c = study.cases[r.number - 1];
        int column = 0;
        cell(row, column++, QString::number(r.number));
        for (std::size_t p = 0; p < study.spec.parameters.size(); ++p) {
            cell(row, column++, valueText(study.spec.parameters[p], study.spec.parameters[p].values[c.valueIndex[p]]));
        }
        for (int s = 0; s < kStudyStatisticCount; ++s) {
            const auto statistic = static_cast<StudyStatistic>(s);
            const std::optional<double> v = studyValue(r, pantograph, statistic);
            cell(row, column++, v ? QString::number(*v, 'f', statistic == StudyStatistic::ContactLoss ? 2 : 1)
                                  : QStringLiteral("-"));
        }
        cell(row, column++, QString::number(r.wallSeconds, 'f', 2));
        cell(row, column++, qs(r.status));
    }
    table->resizeColumnsToContents();
}

} // namespace catenary::ui
