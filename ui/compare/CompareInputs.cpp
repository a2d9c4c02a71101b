#include "CompareInputs.h"

#include "io/ModelIO.h"
#include "post/AssessmentCase.h"
#include "util/Units.h"

#include <QCoreApplication>
#include <QHeaderView>
#include <QTableWidget>

#include <cmath>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("CompareInputs", text); }
QString qs(const std::string& s) { return QString::fromStdString(s); }

// Short symbols of the assessed quantities, as the statistics tables write them.
QString quantitySymbol(const std::string& quantity) {
    if (quantity == "mean_N") return QStringLiteral("Fm");
    if (quantity == "std_N") return QStringLiteral("σ");
    if (quantity == "stat_max_N") return QStringLiteral("Fm + 3σ");
    if (quantity == "stat_min_N") return QStringLiteral("Fm − 3σ");
    if (quantity == "max_N") return QStringLiteral("max");
    if (quantity == "min_N") return QStringLiteral("min");
    if (quantity == "max_uplift_at_supports_mm") return QStringLiteral("uplift");
    if (quantity == "contact_loss_percent") return QStringLiteral("contact loss");
    return qs(quantity);
}

} // namespace

std::vector<study::InputDifference> runDifferences(const RunList& runs) {
    std::vector<std::string> texts;
    std::vector<std::size_t> withModel;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        if (runs[i]->model) {
            texts.push_back(serializeModelUnvalidated(*runs[i]->model));
            withModel.push_back(i);
        }
    }
    std::vector<study::InputDifference> differences = texts.size() > 1 ? study::modelDifferences(texts)
                                                                       : std::vector<study::InputDifference>{};
    for (study::InputDifference& d : differences) {
        std::vector<std::string> all(runs.size(), "—");
        for (std::size_t k = 0; k < withModel.size(); ++k) {
            all[withModel[k]] = d.values[k];
        }
        d.values = std::move(all);
    }
    return differences;
}

QStringList runNames(const RunList& runs, const std::vector<study::InputDifference>& differences) {
    QStringList names;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        const RunRecord& r = *runs[i];
        QString base = qs(!r.folder.empty() || r.modelName.empty() ? r.label : r.modelName);
        if (base.isEmpty()) {
            base = qs(r.name);
        }
        if (base.size() > 40) {
            base = base.left(39) + QStringLiteral("…");
        }
        const std::string changed = r.model ? study::differenceSummary(differences, i, 1) : std::string();
        names << (changed.empty() ? QStringLiteral("%1. %2").arg(i + 1).arg(base)
                                  : QStringLiteral("%1. %2 · %3").arg(i + 1).arg(base, qs(changed)));
    }
    return names;
}

QString runVerdict(const RunRecord& run, const post::RangeSpec& ranges) {
    if (run.pantographs.empty()) {
        return tr("not assessed: no train");
    }
    if (!run.model) {
        return tr("not assessed: the folder has no model.json (the train speed is unknown)");
    }
    const post::CaseChoice choice = post::chooseCase(ranges, *run.model, std::string());
    if (choice.name.empty()) {
        return tr("not assessed: no case for %1 km/h").arg(choice.speedKmh, 0, 'f', 0);
    }
    std::vector<std::pair<std::string, post::AssessedValues>> values;
    for (const RunPantograph& p : run.pantographs) {
        post::ForceStatistics s;
        s.mean = p.mean;
        s.std = p.std;
        s.statMax = p.statMax;
        s.statMin = p.statMin;
        s.max = p.max;
        s.min = p.min;
        s.contactLossPercent = p.contactLossPercent;
        values.emplace_back(p.name, post::assessedValues(s, 1000.0 * run.maxUpliftAtSupports));
    }
    const post::Assessment assessment = post::assess(ranges, choice.name, values);
    QStringList failed;
    int passed = 0;
    for (const post::AssessmentRow& row : assessment.rows) {
        if (row.pass) {
            ++passed;
        } else {
            const QString symbol = quantitySymbol(row.quantity);
            const QString item = run.pantographs.size() > 1 ? QStringLiteral("%1 %2").arg(qs(row.pantograph), symbol)
                                                            : symbol;
            failed << item;
        }
    }
    if (assessment.pass()) {
        return tr("pass: %1 of %2 in range (%3)").arg(passed).arg(assessment.rows.size()).arg(qs(choice.name));
    }
    return tr("FAIL: %1 out of range (%2)").arg(failed.join(QStringLiteral(", ")), qs(choice.name));
}

void fillInputsTable(QTableWidget* table, const RunList& runs, const QStringList& names,
                     const std::vector<study::InputDifference>& differences, const post::RangeSpec& ranges,
                     const QString& rangesName) {
    table->clear();
    table->setColumnCount(static_cast<int>(runs.size()));
    table->setHorizontalHeaderLabels(names);
    QStringList rows;
    for (const study::InputDifference& d : differences) {
        rows << qs(d.label);
    }
    if (differences.empty() && runs.size() > 1) {
        rows << tr("changed inputs");
    }
    rows << tr("verdict (EN 50318 ranges)");
    table->setRowCount(runs.empty() ? 0 : static_cast<int>(rows.size()));
    table->setVerticalHeaderLabels(rows);
    auto cell = [](const QString& text, const QString& tip = QString()) {
        auto* item = new QTableWidgetItem(text);
        item->setToolTip(tip.isEmpty() ? text : tip);
        return item;
    };
    for (std::size_t r = 0; r < differences.size(); ++r) {
        const study::InputDifference& d = differences[r];
        for (std::size_t i = 0; i < runs.size(); ++i) {
            table->setItem(static_cast<int>(r), static_cast<int>(i), cell(qs(d.values[i]), qs(d.pointer)));
        }
        table->verticalHeaderItem(static_cast<int>(r))->setToolTip(qs(d.pointer));
    }
    if (differences.empty() && runs.size() > 1) {
        for (std::size_t i = 0; i < runs.size(); ++i) {
            table->setItem(0, static_cast<int>(i),
                           cell(runs[i]->model ? tr("none: the same model") : tr("unknown: no model.json")));
        }
    }
    const int verdictRow = table->rowCount() - 1;
    if (verdictRow >= 0) {
        table->verticalHeaderItem(verdictRow)->setToolTip(rangesName);
    }
    for (std::size_t i = 0; verdictRow >= 0 && i < runs.size(); ++i) {
        const QString verdict = runVerdict(*runs[i], ranges);
        QTableWidgetItem* item = cell(verdict);
        if (verdict.startsWith(QStringLiteral("pass"))) {
            item->setBackground(QColor(200, 235, 200));
        } else if (verdict.startsWith(QStringLiteral("FAIL"))) {
            item->setBackground(QColor(245, 200, 200));
        }
        table->setItem(verdictRow, static_cast<int>(i), item);
    }
    // the runs share the width, long verdicts wrap: no horizontal scrolling at 1280 px
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    table->resizeRowsToContents();
}

} // namespace catenary::ui
