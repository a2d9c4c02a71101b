#include "ViewExport.h"

#include "AssessmentPanel.h"
#include "ChartView.h"
#include "DesignCriteriaPanel.h"
#include "ElevationView.h"
#include "ImageFile.h"
#include "LineView3D.h"
#include "MainWindow.h"
#include "ModelDocument.h"
#include "ResultCharts.h"
#include "ResultsPanel.h"
#include "ViewPanel.h"

#include "run/Job.h"
#include "util/AtomicFile.h"
#include "util/Csv.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QMessageBox>
#include <QPainter>
#include <QRegularExpression>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableWidget>

#include <algorithm>
#include <exception>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ViewExport", text); }

QString fileStem(const QString& title) {
    QString name = title.toLower();
    name.replace(QRegularExpression(QStringLiteral("[^a-z0-9]+")), QStringLiteral("-"));
    return name;
}

// The folder to write into: made when missing; a file or other non-folder refused.
bool prepareFolder(const QString& folder, QString& error) {
    const QFileInfo info(folder);
    if (info.exists() && !info.isDir()) {
        error = tr("cannot export the views into %1: it is a file, not a folder").arg(folder);
        return false;
    }
    if (!info.exists() && !QDir().mkpath(folder)) {
        error = tr("cannot export the views into %1: the folder cannot be made").arg(folder);
        return false;
    }
    return true;
}

bool writeText(const QString& path, const std::string& text, QString& error) {
    try {
        writeFileAtomically(QFile::encodeName(path).toStdString(), text);
    } catch (const std::exception& e) {
        error = QString::fromUtf8(e.what());
        return false;
    }
    return true;
}

// Each chart with data as NN-name.png and .csv (the contact force of several pantographs: one
// pair per panel), as ResultsPanel::exportAllCharts names them.
bool exportCharts(ResultsPanel& panel, const JobResult& result, const QDir& dir, const QSize& size,
                  ViewExportResult& out) {
    for (int i = 0; i < ResultsPanel::ChartCount; ++i) {
        const auto which = static_cast<ResultChart>(i);
        if (!chartHasData(which, result)) {
            continue;
        }
        const QString title = chartTabName(which);
        const QString base = QStringLiteral("%1-%2").arg(i + 1, 2, 10, QLatin1Char('0')).arg(fileStem(title));
        const std::vector<ChartView*> charts =
            i == ResultsPanel::ContactForce ? panel.contactPanels() : std::vector{panel.chart(ResultsPanel::Chart(i))};
        for (std::size_t k = 0; k < charts.size(); ++k) {
            const QString stem = charts.size() > 1 ? QStringLiteral("%1-%2").arg(base).arg(k + 1) : base;
            const QString shows = charts.size() > 1 ? tr("chart %1, panel %2").arg(title).arg(k + 1) : tr("chart %1").arg(title);
            if (!charts[k]->exportPng(dir.filePath(stem + QStringLiteral(".png")), size)) {
                out.error = tr("cannot write %1").arg(dir.filePath(stem + QStringLiteral(".png")));
                return false;
            }
            out.files.push_back({stem + QStringLiteral(".png"), QStringLiteral("chart"), shows + tr(" (picture)")});
            if (!charts[k]->exportCsv(dir.filePath(stem + QStringLiteral(".csv")))) {
                out.error = tr("cannot write %1").arg(dir.filePath(stem + QStringLiteral(".csv")));
                return false;
            }
            out.files.push_back({stem + QStringLiteral(".csv"), QStringLiteral("chart"), shows + tr(" (its series)")});
        }
    }
    return true;
}

bool exportTable(const QTableWidget& table, const QString& stem, const QString& title, const QDir& dir,
                 ViewExportResult& out) {
    if (table.rowCount() == 0 || table.columnCount() == 0) {
        return true; // nothing shown (no train, no criteria): no file
    }
    QString error;
    if (!writeText(dir.filePath(stem + QStringLiteral(".csv")), tableCsv(table), error)) {
        out.error = tr("cannot write %1: %2").arg(dir.filePath(stem + QStringLiteral(".csv")), error);
        return false;
    }
    out.files.push_back({stem + QStringLiteral(".csv"), QStringLiteral("table"), title + tr(" (rows)")});
    if (!writePngFile(tableImage(table, title), dir.filePath(stem + QStringLiteral(".png")), &error)) {
        out.error = tr("cannot write %1: %2").arg(dir.filePath(stem + QStringLiteral(".png")), error);
        return false;
    }
    out.files.push_back({stem + QStringLiteral(".png"), QStringLiteral("table"), title + tr(" (picture)")});
    return true;
}

// The 3D view draws only once shown: its tab brought forward for a moment, then the one before.
bool show3DView(MainWindow& window) {
    LineView3D* view = window.viewPanel()->view();
    if (view->isValid()) {
        return true;
    }
    QWidget* before = window.centralTabs()->currentWidget();
    window.centralTabs()->setCurrentWidget(window.viewPanel());
    QElapsedTimer clock;
    clock.start();
    while (!view->isValid() && clock.elapsed() < 3000) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    window.centralTabs()->setCurrentWidget(before);
    return view->isValid();
}

bool exportViews(MainWindow& window, const QDir& dir, const QSize& size, ViewExportResult& out) {
    ViewPanel* panel = window.viewPanel();
    QString error;
    ElevationView* elevation = panel->elevation();
    const QString elevationShows = elevation->frame() >= 0
                                       ? tr("elevation at t = %1 s").arg(elevation->frameTime(elevation->frame()), 0, 'f', 3)
                                       : tr("elevation, static state");
    if (!writePngFile(elevation->renderFrame(elevation->frame(), size), dir.filePath(QStringLiteral("elevation.png")),
                      &error)) {
        out.error = tr("cannot write %1: %2").arg(dir.filePath(QStringLiteral("elevation.png")), error);
        return false;
    }
    out.files.push_back({QStringLiteral("elevation.png"), QStringLiteral("view"), elevationShows});
    LineView3D* view = panel->view();
    if (!show3DView(window)) {
        out.error = tr("the 3D view cannot be drawn (no OpenGL): run under xvfb-run -a");
        return false;
    }
    const QImage image = view->renderFrame(view->frame(), size);
    if (!writePngFile(image, dir.filePath(QStringLiteral("3d-view.png")), &error)) {
        out.error = tr("cannot write %1: %2").arg(dir.filePath(QStringLiteral("3d-view.png")),
                                                  error.isEmpty() ? tr("the 3D view drew nothing") : error);
        return false;
    }
    out.files.push_back({QStringLiteral("3d-view.png"), QStringLiteral("view"),
                         view->frame() >= 0 ? tr("3D view at t = %1 s").arg(view->frameTime(view->frame()), 0, 'f', 3)
                                            : tr("3D view, static state")});
    return true;
}

} // namespace

std::string tableCsv(const QTableWidget& table) {
    CsvWriter csv;
    for (int c = 0; c < table.columnCount(); ++c) {
        const QTableWidgetItem* item = table.horizontalHeaderItem(c);
        csv.field((item ? item->text() : QString::number(c + 1)).simplified().toStdString());
    }
    csv.endRow();
    for (int r = 0; r < table.rowCount(); ++r) {
        for (int c = 0; c < table.columnCount(); ++c) {
            const QTableWidgetItem* item = table.item(r, c);
            csv.field((item ? item->text() : QString()).simplified().toStdString());
        }
        csv.endRow();
    }
    return csv.take();
}

// The title above, the header in bold on grey, the rows with the cells' own backgrounds.
QImage tableImage(const QTableWidget& table, const QString& title) {
    QFont font = table.font();
    QFont bold = font;
    bold.setBold(true);
    const QFontMetrics metrics(font), boldMetrics(bold);
    const int rowH = boldMetrics.height() + 8, pad = 8;
    std::vector<int> widths(static_cast<std::size_t>(table.columnCount()), 30);
    const auto text = [&table](int r, int c) {
        const QTableWidgetItem* item = r < 0 ? table.horizontalHeaderItem(c) : table.item(r, c);
        return item ? item->text().simplified() : QString();
    };
    for (int c = 0; c < table.columnCount(); ++c) {
        int& w = widths[static_cast<std::size_t>(c)];
        w = std::max(w, boldMetrics.horizontalAdvance(text(-1, c)) + 2 * pad);
        for (int r = 0; r < table.rowCount(); ++r) {
            w = std::max(w, metrics.horizontalAdvance(text(r, c)) + 2 * pad);
        }
    }
    int width = 2 * pad;
    for (int w : widths) {
        width += w;
    }
    width = std::clamp(std::max(width, boldMetrics.horizontalAdvance(title) + 2 * pad), 200, 8000);
    const int height = std::min(16000, rowH * (table.rowCount() + 2) + 2 * pad);
    QImage image(width, height, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setFont(bold);
    painter.setPen(Qt::black);
    painter.drawText(QRect(pad, pad, width - 2 * pad, rowH), Qt::AlignLeft | Qt::AlignVCenter, title);
    for (int r = -1; r < table.rowCount(); ++r) {
        const int y = pad + rowH * (r + 2);
        int x = pad;
        painter.setFont(r < 0 ? bold : font);
        for (int c = 0; c < table.columnCount(); ++c) {
            const QRect cell(x, y, widths[static_cast<std::size_t>(c)], rowH);
            const QTableWidgetItem* item = r < 0 ? nullptr : table.item(r, c);
            const QBrush background = item ? item->background() : QBrush();
            painter.fillRect(cell, r < 0 ? QColor(230, 230, 230)
                                         : background.style() != Qt::NoBrush ? background.color() : QColor(Qt::white));
            painter.setPen(QColor(190, 190, 190));
            painter.drawRect(cell);
            painter.setPen(item && item->foreground().style() != Qt::NoBrush ? item->foreground().color() : QColor(Qt::black));
            painter.drawText(cell.adjusted(pad, 0, -pad, 0), Qt::AlignLeft | Qt::AlignVCenter, text(r, c));
            x += widths[static_cast<std::size_t>(c)];
        }
    }
    return image;
}

ViewExportResult exportAllViews(MainWindow& window, const QString& folder, const QSize& size) {
    ViewExportResult out;
    const std::shared_ptr<const JobResult> result = window.document()->results();
    if (!result) {
        out.error = tr("cannot export the views: there is no run to show (add --run, or open a results folder)");
        return out;
    }
    if (!prepareFolder(folder, out.error)) {
        return out;
    }
    const QDir dir(folder);
    ResultsPanel* results = window.results();
    AssessmentPanel* assessment = results->assessment();
    if (!exportCharts(*results, *result, dir, size, out) ||
        !exportTable(*results->statistics(), QStringLiteral("statistics"), tr("Statistics of the contact force"), dir,
                     out) ||
        !exportTable(*assessment->table(), QStringLiteral("assessment"), tr("Assessment against the accepted ranges"),
                     dir, out) ||
        !exportTable(*assessment->designCriteria()->table(), QStringLiteral("design-criteria"),
                     tr("Assessment against the design criteria"), dir, out) ||
        !exportViews(window, dir, size, out)) {
        return out;
    }
    CsvWriter index({"file", "kind", "shows"});
    for (const ExportedView& file : out.files) {
        index.field(file.file.toStdString()).field(file.kind.toStdString()).field(file.shows.toStdString()).endRow();
    }
    QString error;
    if (!writeText(dir.filePath(QStringLiteral("index.csv")), index.text(), error)) {
        out.error = tr("cannot write %1: %2").arg(dir.filePath(QStringLiteral("index.csv")), error);
        return out;
    }
    out.files.push_back({QStringLiteral("index.csv"), QStringLiteral("index"), tr("this list")});
    out.ok = true;
    return out;
}

void exportAllViewsInteractive(MainWindow& window) {
    const QString folder = QFileDialog::getExistingDirectory(&window, tr("Export all views into a folder"));
    if (folder.isEmpty()) {
        return;
    }
    const ViewExportResult written = exportAllViews(window, folder, QSize(1600, 900));
    if (!written.ok) {
        QMessageBox::warning(&window, tr("Export all views"), written.error);
        return;
    }
    window.statusBar()->showMessage(
        tr("%1 files written to %2 (index.csv lists them)").arg(written.files.size()).arg(folder), 10000);
}

} // namespace catenary::ui
