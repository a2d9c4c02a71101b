#pragma once
// The model tree of the left panel: model, sections (wires, dropper patterns, supports), loads,
// probes, pantograph models, the train with its pantographs, the contact-force analysis and the
// solver settings. Each item refers to a part of the model by ItemRef.

#include "model/Model.h"

#include <QTreeWidget>

#include <string>

namespace catenary::ui {

class ModelDocument;

struct ItemRef {
    enum Kind {
        None, Model, Sections, Section, Wires, Wire, Droppers, Dropper, Supports, Loads, Load,
        Probes, Probe, Damping, Discretization, Statics, Dynamics, Snapshots,
        PantographModels, PantographModel, Train, Pantograph, Analysis, GeometryDeviations
    };
    Kind kind = None;
    int section = -1; // index into Model::sections
    int index = -1;   // wire / dropper pattern / load / probe / pantograph model / pantograph index
    bool operator==(const ItemRef&) const = default;
};

class ModelTree : public QTreeWidget {
    Q_OBJECT
public:
    explicit ModelTree(ModelDocument* document, QWidget* parent = nullptr);

    ItemRef currentRef() const;
    bool select(const ItemRef& ref); // false if no such item
    void rebuild();                  // keeps the selection when it still exists

    // Structural edits of the selected list (add after / remove the selected item).
    void addItem();
    void removeItem();
    bool canAdd() const;
    bool canRemove() const;
    // Adds a stitch wire to the selected item's section (hanging from it the messenger's droppers
    // that lie on it), or removes it again; false with the reason when the section cannot take it.
    bool toggleStitchWire(QString* reason = nullptr);

Q_SIGNALS:
    void currentRefChanged(const catenary::ui::ItemRef& ref);

private:
    QTreeWidgetItem* addNode(QTreeWidgetItem* parent, const QString& text, const ItemRef& ref);
    QTreeWidgetItem* find(const ItemRef& ref) const;

    ModelDocument* m_document;
    QString m_signature; // structure shown, to skip rebuilds when only values changed
};

// A two-mass pantograph model (used when the user adds one).
PantographModel defaultPantographModel(const std::string& name);

} // namespace catenary::ui

Q_DECLARE_METATYPE(catenary::ui::ItemRef)
