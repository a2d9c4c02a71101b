#pragma once
// Form editor of the item selected in the model tree. Every change becomes one undoable edit of
// the document; the fields follow the model on undo/redo and are marked when validation names
// them.

#include "ModelTree.h"
#include "model/Model.h"

#include <QScrollArea>

#include <functional>
#include <vector>

class QFormLayout;

namespace catenary::ui {

class ModelDocument;

class EditorPanel : public QScrollArea {
    Q_OBJECT
public:
    explicit EditorPanel(ModelDocument* document, QWidget* parent = nullptr);
    ~EditorPanel() override;

    void showItem(const ItemRef& ref);
    ItemRef item() const { return m_ref; }

private:
    struct Binding {
        QWidget* widget = nullptr;
        QString path; // JSON pointer prefix of the field (canonical text)
        std::function<void()> refresh;
    };

    void refresh();
    void markProblems();
    void build();

    // Field builders. Getters read the current model; setters change a copy inside an edit.
    void addText(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                 std::function<std::string(const Model&)> get, std::function<void(Model&, const std::string&)> set);
    // Several lines of free text (the model's description), committed after a pause in typing.
    void addTextArea(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                     std::function<std::string(const Model&)> get,
                     std::function<void(Model&, const std::string&)> set);
    // Numbers take their limits and unit from the format's field table for `path` (io/FieldInfo.h).
    void addDouble(QFormLayout* form, const QString& label, const QString& key, const QString& path, int decimals,
                   std::function<double(const Model&)> get, std::function<void(Model&, double)> set);
    void addInt(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                std::function<int(const Model&)> get, std::function<void(Model&, int)> set);
    void addBool(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                 std::function<bool(const Model&)> get, std::function<void(Model&, bool)> set);
    void addChoice(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                   const QStringList& items, std::function<int(const Model&)> get,
                   std::function<void(Model&, int)> set);
    // A choice among names computed from the model (wire names); the current value is kept.
    void addName(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                 std::function<QStringList(const Model&)> names, std::function<std::string(const Model&)> get,
                 std::function<void(Model&, const std::string&)> set);
    // A list of numbers as comma-separated text with a unit.
    void addList(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                 const QString& unit, std::function<std::vector<double>(const Model&)> get,
                 std::function<void(Model&, const std::vector<double>&)> set);

    // A table of numbers (one row per item, one column per field) with add/remove row buttons.
    using Rows = std::vector<std::vector<double>>;
    void addTable(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                  const QStringList& columns, const std::vector<double>& newRow, int minimumRows,
                  std::function<Rows(const Model&)> get, std::function<void(Model&, const Rows&)> set);

    void buildModel(QFormLayout* form);
    void buildSection(QFormLayout* form);
    void buildWire(QFormLayout* form);
    void buildDropper(QFormLayout* form);
    void buildSupports(QFormLayout* form);
    void buildLoad(QFormLayout* form);
    void buildProbe(QFormLayout* form);
    void buildDamping(QFormLayout* form);
    void buildDiscretization(QFormLayout* form);
    // What discretization.accuracy chooses (element length, time step, work), or why it cannot.
    QString accuracyChoiceText(const Model& model);
    void buildStatics(QFormLayout* form);
    void buildGeometryDeviations(QFormLayout* form); // EditorDeviationsPage.cpp
    void buildDynamics(QFormLayout* form);
    void buildSnapshots(QFormLayout* form);
    void buildPantographModel(QFormLayout* form);
    void buildTrain(QFormLayout* form);
    void buildPantograph(QFormLayout* form);
    void buildAnalysis(QFormLayout* form);
    void addSupportFields(QFormLayout* form, const QString& title, const QString& keyPrefix, const QString& path,
                          std::function<const SupportSpec*(const Model&)> get,
                          std::function<SupportSpec*(Model&)> access);
    bool refValid() const;
    void apply(const QString& text, const std::function<void(Model&)>& change);

    ModelDocument* m_document;
    ItemRef m_ref;
    QWidget* m_form = nullptr;
    std::vector<Binding> m_bindings;
    bool m_refreshing = false;
};

// Parses "4, 11, 18" (also blanks or semicolons as separators); false on a bad number.
bool parseNumberList(const QString& text, std::vector<double>& values);
QString formatNumberList(const std::vector<double>& values);

} // namespace catenary::ui
