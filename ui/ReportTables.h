#pragma once
// HTML tables of the report that describe the model as designed: the title block, dropper
// patterns, supports, pantograph models with their stages, the train, and the damping,
// discretization, dynamics and analysis settings. Used by ReportWriter.

#include <QString>
#include <QStringList>

namespace catenary {
struct Model;
}

namespace catenary::ui::report {

QString cell(const std::string& text); // escaped, "–" when empty
QString tableRow(const QStringList& cells, bool header = false);
QString tableStart();
// "Table N: caption" above a table; `number` is incremented.
QString tableCaption(int& number, const QString& caption);

// The title block of page 1: project, line, revision, author, date, model, model file, written.
QString titleBlock(const Model& model, const QString& modelFile, const QString& written);

QString dropperTable(const Model& model, int& tableNumber);
QString supportTable(const Model& model, int& tableNumber);
QString pantographTables(const Model& model, int& tableNumber);
QString trainTable(const Model& model, int& tableNumber);
QString settingsTable(const Model& model, int& tableNumber);

} // namespace catenary::ui::report
