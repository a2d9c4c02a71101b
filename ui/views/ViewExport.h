#pragma once
// File > Export all views… and catenary-studio --export-views DIR: every view of the run the
// window shows (a fresh run or a reopened results folder) into one folder: each chart with data
// (PNG and CSV, the charts' own exports), the statistics and assessment tables (CSV and PNG), the
// 3D view and the elevation at their shown frame (PNG), and index.csv naming each file and what
// it shows. Every file is written atomically; a DIR that is not a folder is refused.

#include <QImage>
#include <QSize>
#include <QString>

#include <string>
#include <vector>

class QTableWidget;
class QWidget;

namespace catenary::ui {

class MainWindow;

struct ExportedView {
    QString file; // name inside the folder
    QString kind; // "chart", "table", "view"
    QString shows;
};

struct ViewExportResult {
    bool ok = false;
    QString error; // one line when not ok
    std::vector<ExportedView> files; // in the order written, index.csv last
};

// The views of `window` into `folder` (made when missing); charts and the two views at `size`.
ViewExportResult exportAllViews(MainWindow& window, const QString& folder, const QSize& size);
// Asks for the folder, exports at 1600x900, tells the result in the status bar or a message.
void exportAllViewsInteractive(MainWindow& window);

// A table as CSV text (its header and cells as shown) and as a picture of its header and rows.
std::string tableCsv(const QTableWidget& table);
QImage tableImage(const QTableWidget& table, const QString& title);

} // namespace catenary::ui
