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
// Header rows are given with tableRow(cells, true), in <thead>: repeated after a page break.
// "Table N: caption" above a table, kept on its page; `number` is incremented.
QString tableCaption(int& number, const QString& caption);

// The title block of page 1: the entries of the model's "project" that are given; empty without them.
QString titleBlock(const Model& model);

QString dropperTable(const Model& model, int& tableNumber);
QString supportTable(const Model& model, int& tableNumber);
QString pantographTables(const Model& model, int& tableNumber);
QString trainTable(const Model& model, int& tableNumber);
QString settingsTable(const Model& model, int& tableNumber);

} // namespace catenary::ui::report
