#pragma once
// What differs between compared runs: the inputs that changed (from each run's model, see
// study/ModelDiff), the name of each run by its model and its changed inputs, and each run's
// verdict against accepted ranges. The table is the Compare tab's "Inputs & verdicts" page.

#include "post/Assessment.h"
#include "run/ResultReader.h"
#include "study/ModelDiff.h"

#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

class QTableWidget;

namespace catenary::ui {

using RunList = std::vector<std::shared_ptr<const RunRecord>>;

// The changed inputs over the runs that hold their model (model.json); the values of a run
// without one are "—".
std::vector<study::InputDifference> runDifferences(const RunList& runs);
// "1. en50318-2002-250 · train speed 300 km/h": the number, the folder (or the model's name for
// a run in memory) and the changed inputs of that run.
QStringList runNames(const RunList& runs, const std::vector<study::InputDifference>& differences);
// "pass (8 of 8 in range)", "FAIL: σ, Fm + 3σ out of range (250 km/h)", or "not assessed: …".
QString runVerdict(const RunRecord& run, const post::RangeSpec& ranges);
// One row per changed input (label with unit, each run's value) and the verdict row last.
void fillInputsTable(QTableWidget* table, const RunList& runs, const QStringList& names,
                     const std::vector<study::InputDifference>& differences, const post::RangeSpec& ranges,
                     const QString& rangesName);

} // namespace catenary::ui
