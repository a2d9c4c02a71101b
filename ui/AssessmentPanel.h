#pragma once
// The assessment of a run with a train against accepted ranges (EN 50318 style): a ranges file
// (the bundled EN 50318:2002 one by default, or one the user chooses), the case (from the train
// speed or chosen), and a table of pantograph, quantity, value, accepted range and pass/fail.

#include "post/Assessment.h"

#include <QWidget>

#include <memory>
#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace catenary {
struct JobResult;
struct Model;
}

namespace catenary::ui {

class ModelDocument;

// The bundled EN 50318:2002 ranges (from the application's resources).
post::RangeSpec bundledRanges();
// Loads a ranges file; an empty path gives the bundled ranges. Throws catenary::Error.
post::RangeSpec loadRangesFile(const QString& path);
// The case for the run: `caseName` if not empty, else the one matching the train speed.
// Empty when there is none (the reason in `why`).
std::string chooseCase(const post::RangeSpec& ranges, const Model& model, const std::string& caseName,
                       QString* why = nullptr);
// Assesses a run with pantographs; nullopt (the reason in `why`) when there is no contact
// analysis or no case.
std::optional<post::Assessment> assessRun(const post::RangeSpec& ranges, const Model& model,
                                          const JobResult& result, const std::string& caseName,
                                          QString* why = nullptr);
// Display text of an assessed value and of its range.
QString formatAssessedValue(const post::AssessmentRow& row);
QString formatRange(const post::AssessmentRow& row);

class AssessmentPanel : public QWidget {
    Q_OBJECT
public:
    explicit AssessmentPanel(ModelDocument* document, QWidget* parent = nullptr);

    // Empty path: the bundled ranges. False (and the message shown) when it cannot be read.
    bool setRangesFile(const QString& path);
    QString rangesFile() const { return m_rangesFile; }
    // Empty: from the train speed.
    void setCase(const QString& caseName);
    QString currentCase() const; // the case used, empty when none

    QTableWidget* table() const { return m_table; }
    const std::optional<post::Assessment>& assessment() const { return m_assessment; }
    const post::RangeSpec& ranges() const { return m_ranges; }

private:
    void chooseFile();
    void updateCases();
    void updateTable();

    ModelDocument* m_document;
    post::RangeSpec m_ranges;
    QString m_rangesFile;
    QLineEdit* m_fileEdit = nullptr;
    QComboBox* m_case = nullptr;
    QLabel* m_summary = nullptr;
    QTableWidget* m_table = nullptr;
    std::optional<post::Assessment> m_assessment;
    bool m_updating = false;
};

} // namespace catenary::ui
