#pragma once
// The "Study" page: a parameter study of the open model (in memory, saved or not), or of the model
// a loaded study file names, as `catenary-cli sweep` runs it: any number of numeric keys of the
// model (chosen from a list with readable names, or typed as a JSON pointer; the seed of the
// geometry deviations among them) over a list of values or a range (from, to, count), every
// combination or pairwise, or drawn at random; run on worker threads with progress per finished
// case and cancel; then a chart of each statistic of each pantograph against the key the user
// chooses, or its histogram over the cases, with the accepted range of a ranges file drawn as a
// band, a table of the cases, PNG/CSV export of the chart and, when a folder is chosen, the study
// output folder (case-NNN/, sweep.csv/json/md/svg). The key rows are in StudyPanelKeys.cpp.

#include "StudyPlot.h"

#include "post/Assessment.h"
#include "model/Model.h"
#include "study/Study.h"

#include <QString>
#include <QWidget>

#include <memory>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QVBoxLayout;

namespace catenary::ui {

class ChartView;
class ModelDocument;
class StudyDistributionEditor;
class StudyRunner;

class StudyPanel : public QWidget {
    Q_OBJECT
public:
    explicit StudyPanel(ModelDocument* document, QWidget* parent = nullptr);
    ~StudyPanel() override;

    // Parameter `index` (0, 1, ...; setting 1 or more enables the keys up to it): a JSON pointer
    // into the model and its values as a list.
    void setParameter(int index, const QString& pointer, const std::vector<double>& values);
    // The same with a range: `count` values evenly from `from` to `to`.
    void setParameterRange(int index, const QString& pointer, double from, double to, int count);
    void setSecondParameterEnabled(bool on);
    int keyCount() const; // the keys the study varies
    void setKeyCount(int count); // 1 or more: adds or removes key rows
    void setZip(bool zip); // pairwise instead of every combination
    // Random samples (Monte Carlo): `samples` cases drawn with `seed`; each key takes its
    // distribution (JSON text as in a study file, e.g. {"kind": "normal", "mean": 300, "sd": 5}).
    void setRandom(int samples, int seed);
    bool setDistribution(int index, const QString& pointer, const QString& distributionJson);
    void setHistogram(bool histogram); // the histogram over the cases instead of the chart against a key
    void setPlotKey(int index);        // the chart against key `index` (0-based)
    // The keys and values of a study file, with the model it names (the study runs on that model
    // until useOpenModel; when the file's model cannot be read, on the open model). False (and the
    // message shown) for an unreadable study or one this page cannot show (values that are not
    // numbers).
    bool loadStudyFile(const QString& path);
    void useOpenModel();
    bool usesStudyModel() const { return m_studyModel != nullptr; }
    // Accepted ranges: none, the bundled EN 50318:2002 ones (empty path) or a file; false (and the
    // message shown) when the file cannot be read. Case: empty for the case of each train speed.
    void setRangesNone();
    bool setRangesFile(const QString& path);
    void setRangesCase(const QString& caseName);
    void setThreads(int threads);
    void setOutputFolder(const QString& folder); // empty: no output folder
    void setStatistic(StudyStatistic statistic);
    void setPantograph(int index);

    // Builds and validates the study and starts it; false (and the one-line reason in
    // lastError()) when an input is wrong or a study is running.
    bool run();
    void cancel();
    bool isRunning() const;

    QString lastError() const { return m_error; }
    ChartView* chart() const { return m_chart; }
    QTableWidget* table() const { return m_table; }
    QProgressBar* progressBar() const { return m_progress; }
    QString statusText() const;
    const std::vector<study::CaseResult>& results() const { return m_results; }
    std::shared_ptr<const study::PreparedStudy> study() const { return m_study; }

Q_SIGNALS:
    void caseFinished(int finished, int total);
    void finished(bool wasCancelled); // after all cases (or a cancel), results shown
    void failed(const QString& message);

private:
    struct ParameterRow {
        QComboBox* key = nullptr;
        QLabel* current = nullptr; // the label and value of the key in the model
        QComboBox* kind = nullptr; // list or range
        QLineEdit* list = nullptr;
        QDoubleSpinBox* from = nullptr;
        QDoubleSpinBox* to = nullptr;
        QSpinBox* count = nullptr;
        StudyDistributionEditor* distribution = nullptr; // random mode
        QWidget* box = nullptr;
    };
    QWidget* createForm();
    QWidget* createRunOptions(); // mode, samples and seed, ranges, threads, output folder
    QWidget* createParameterBox(int index);
    void addKeyRow();
    void removeKeyRow();
    const Model& studyModel() const; // the study file's model, or the open one
    void updateModelLabel();
    void updateViewChoices(); // "against <key>" for each key of the study, and "histogram"
    bool histogramShown() const;
    QWidget* createResults();
    void connectRunner();
    void updateKeys();      // the list of numeric keys from the model
    void updateKeyInfo(int index);
    void updateKindVisibility(int index); // and the rows of the mode
    bool isRandom() const;
    void updateCases();     // of the ranges file
    void updateButtons();
    void updateResults();   // chart and table from m_results
    void chooseRangesFile();
    void chooseOutputFolder();
    void exportPng();
    void exportCsv();
    void reportError(const QString& message);
    std::string pointerOf(int index) const;
    std::vector<study::ParameterValue> valuesOf(int index) const; // throws catenary::Error
    study::StudySpec buildSpec() const;                           // throws catenary::Error

    ModelDocument* m_document;
    StudyRunner* m_runner = nullptr;
    std::vector<ParameterRow> m_rows; // key 1, key 2 and any further ones
    QCheckBox* m_second = nullptr;
    QVBoxLayout* m_keyLayout = nullptr; // the boxes of keys 3 and more
    QPushButton* m_addKey = nullptr;
    QPushButton* m_removeKey = nullptr;
    QLabel* m_modelLabel = nullptr;
    QPushButton* m_useOpenModel = nullptr;
    std::shared_ptr<const Model> m_studyModel; // null: the open model
    QString m_studyModelPath;
    QComboBox* m_mode = nullptr;
    QSpinBox* m_samples = nullptr;
    QSpinBox* m_seed = nullptr;
    QComboBox* m_view = nullptr; // chart against key 1 or histogram
    QComboBox* m_rangesChoice = nullptr;
    QComboBox* m_case = nullptr;
    QSpinBox* m_threads = nullptr;
    QLineEdit* m_outDir = nullptr;
    QPushButton* m_runButton = nullptr;
    QPushButton* m_cancelButton = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_status = nullptr;
    QComboBox* m_statistic = nullptr;
    QComboBox* m_pantograph = nullptr;
    ChartView* m_chart = nullptr;
    QTableWidget* m_table = nullptr;

    std::shared_ptr<post::RangeSpec> m_ranges; // null: no band
    QString m_rangesPath;
    std::shared_ptr<const study::PreparedStudy> m_study;
    std::vector<study::CaseResult> m_results;
    QString m_error;
};

} // namespace catenary::ui
