#pragma once
// The assessment of a run with a train: against the design criteria of a line (the second page,
// ui/DesignCriteriaPanel) or against accepted ranges (EN 50318 style): a ranges file
// (the bundled EN 50318:2002 one by default, or one the user chooses), the case (from the train
// speed or chosen), and a table of pantograph, quantity, value, accepted range and pass/fail.

#include "post/Assessment.h"

#include <QWidget>

#include <optional>

class QComboBox;
class QLabel;
class QStackedWidget;
class QLineEdit;
class QTableWidget;

namespace catenary::ui {

class DesignCriteriaPanel;
class ModelDocument;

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

    // The design-criteria page (post/DesignCriteria) instead of the ranges.
    void showDesignCriteria(bool design);
    bool showsDesignCriteria() const;
    DesignCriteriaPanel* designCriteria() const { return m_design; }

    QTableWidget* table() const { return m_table; }
    const std::optional<post::Assessment>& assessment() const { return m_assessment; }
    const post::RangeSpec& ranges() const { return m_ranges; }

private:
    void chooseFile();
    void updateCases();
    void updateTable();

    ModelDocument* m_document;
    QComboBox* m_mode = nullptr;
    QStackedWidget* m_pages = nullptr;
    DesignCriteriaPanel* m_design = nullptr;
    post::RangeSpec m_ranges;
    QString m_rangesFile;
    QLineEdit* m_fileEdit = nullptr;
    QComboBox* m_case = nullptr;
    QLabel* m_summary = nullptr;
    QTableWidget* m_table = nullptr;
    std::optional<post::Assessment> m_assessment;
    bool m_updating = false;
    bool m_modeChosen = false; // the user picked what to judge against: never switched for them
};

} // namespace catenary::ui
