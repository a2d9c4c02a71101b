#pragma once
// The acceptance of a line design against design criteria (EN 50367 / EN 50119 style,
// post/DesignCriteria.h): a criteria file (the bundled en50367-design by default, or one the user
// chooses), the current system and, where the public limits conflict, the variant; the
// designer's steady-arm uplift allowance; a table of criterion, subject, value, limit, result,
// and each limit's confidence and source, so that a user sees which limits still need checking
// against the standard.

#include "post/DesignCriteria.h"

#include <QWidget>

#include <optional>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace catenary::ui {

class ModelDocument;

// The bundled criteria (from the application's resources); empty path: those. Throws
// catenary::Error (or ModelError naming the key) when a file cannot be read.
post::CriteriaSpec loadCriteriaFile(const QString& path);

class DesignCriteriaPanel : public QWidget {
    Q_OBJECT
public:
    explicit DesignCriteriaPanel(ModelDocument* document, QWidget* parent = nullptr);

    // Empty path: the bundled criteria. False (and the message shown) when it cannot be read.
    bool setCriteriaFile(const QString& path);
    void setSupply(const QString& supply); // "ac", "dc-3kv", "dc-1.5kv"
    void setUpliftAllowance(double metres); // 0: not given

    QTableWidget* table() const { return m_table; }
    const std::optional<post::DesignAssessment>& assessment() const { return m_assessment; }

private:
    void chooseFile();
    void updateVariants();
    void updateTable();

    ModelDocument* m_document;
    post::CriteriaSpec m_criteria;
    QLineEdit* m_fileEdit = nullptr;
    QComboBox* m_supply = nullptr;
    QComboBox* m_variant = nullptr;
    QDoubleSpinBox* m_allowance = nullptr;
    QCheckBox* m_limited = nullptr;
    QLabel* m_summary = nullptr;
    QTableWidget* m_table = nullptr;
    std::optional<post::DesignAssessment> m_assessment;
    bool m_updating = false;
};

} // namespace catenary::ui
