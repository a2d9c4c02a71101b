#pragma once
// Comparison of runs: saved result folders (run/ResultReader) and runs of the open document.
// Each run is named by its model and its changed inputs; a page lists the inputs that differ
// and each run's verdict against the bundled EN 50318 ranges (CompareInputs).
// The contact force of each run over position, overlaid (all pantographs or one), with a legend
// naming the runs; the statistics with one column per run and the differences to the first run
// (absolute and %); the uplift at the supports and the uplift envelope of each run.

#include "run/ResultReader.h"

#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QLabel;
class QListWidget;
class QPushButton;
class QTableWidget;
class QTabWidget;

namespace catenary::ui {

class ChartView;

class ComparePanel : public QWidget {
    Q_OBJECT
public:
    explicit ComparePanel(QWidget* parent = nullptr);

    // Inputs: the changed inputs and each run's verdict (the first page shown).
    enum Page { ContactForce, Statistics, Uplift, Envelope, Inputs, PageCount };

    // The first run is the reference of the differences.
    void addRun(std::shared_ptr<const RunRecord> run);
    // Reads the folder and adds its run; false and `error` (one line) when it is not a result folder.
    bool addFolder(const QString& path, QString* error = nullptr);
    void removeRun(int index);
    void clearRuns();
    int runCount() const { return static_cast<int>(m_runs.size()); }
    const RunRecord& run(int index) const { return *m_runs[static_cast<std::size_t>(index)]; }

    // The contact-force charts: one pantograph (index into the names of the first run) or -1: all.
    void setPantograph(int index);
    void setRawForce(bool on);
    void showPage(Page page);

    ChartView* chart(Page page) const; // null for Statistics
    QTableWidget* table() const { return m_table; }
    QTableWidget* inputsTable() const { return m_inputs; }
    QString runName(int index) const { return m_names.value(index); } // as in legends and columns
    QTabWidget* tabs() const { return m_tabs; }
    QListWidget* runList() const { return m_list; }

Q_SIGNALS:
    void addFolderRequested(); // the "Add results folder…" button
    void runsChanged();

private:
    void update();
    void updatePantographs();
    void fillForce();
    void fillTable();
    void fillUplift();
    void fillEnvelope();
    void markRunLine(ChartView* chart); // supports, span numbers and droppers of the first run's line

    std::vector<std::shared_ptr<const RunRecord>> m_runs;
    QListWidget* m_list = nullptr;
    QPushButton* m_remove = nullptr;
    QComboBox* m_pantograph = nullptr;
    QCheckBox* m_raw = nullptr;
    QTabWidget* m_tabs = nullptr;
    ChartView* m_force = nullptr;
    ChartView* m_uplift = nullptr;
    ChartView* m_envelope = nullptr;
    QTableWidget* m_table = nullptr;
    QTableWidget* m_inputs = nullptr;
    QLabel* m_hint = nullptr;
    QStringList m_names; // of the runs, with their changed inputs
};

} // namespace catenary::ui
