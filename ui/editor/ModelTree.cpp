#include "ModelTree.h"

#include "ModelDocument.h"
#include "model/Stitch.h"
#include "util/Units.h"

#include <QHeaderView>

#include <algorithm>
#include <stdexcept>

namespace catenary::ui {

namespace {

constexpr int kRefRole = Qt::UserRole + 1;

QString qs(const std::string& text) { return QString::fromStdString(text); }

WireSpec defaultWire(const SectionSpec& section) {
    WireSpec wire;
    wire.name = "W" + std::to_string(section.wires.size() + 1);
    wire.role = WireRole::Auxiliary;
    wire.tension = 10000.0;
    wire.massPerLength = 1.0;
    wire.axialStiffness = 1.0e7;
    return wire;
}

// The text that changes only when the tree's structure or labels change.
QString signatureOf(const Model& model) {
    QString s = qs(model.name) + '|';
    for (const SectionSpec& section : model.sections) {
        s += qs(section.name) + '{';
        for (const WireSpec& wire : section.wires) {
            s += qs(wire.name) + ',';
        }
        for (const DropperSpec& dropper : section.droppers) {
            s += qs(dropper.upperWire) + '>' + qs(dropper.lowerWire) + ',';
        }
        s += '}';
    }
    for (const LoadSpec& load : model.loads) {
        s += QString::fromLatin1(toString(load.kind)) + qs(load.wire) + ';';
    }
    for (const ProbeSpec& probe : model.probes) {
        s += qs(probe.name) + ';';
    }
    s += '|';
    for (const PantographModel& pantograph : model.pantographModels) {
        s += qs(pantograph.name) + QString::number(pantograph.stages.size()) + ';';
    }
    s += '|';
    for (const PantographSpec& pantograph : model.train.pantographs) {
        s += qs(pantograph.name) + '>' + qs(pantograph.model) + ';';
    }
    return s;
}

} // namespace

PantographModel defaultPantographModel(const std::string& name) {
    // two masses, of the order of the EN 50318:2002 reference pantograph
    PantographModel model;
    model.name = name;
    model.stages = {{7.2, 4200.0, 10.0, 0.0, 0.0}, {15.0, 50.0, 90.0, 0.0, 0.0}};
    model.staticForce = 120.0;
    return model;
}

ModelTree::ModelTree(ModelDocument* document, QWidget* parent) : QTreeWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("modelTree"));
    setHeaderHidden(true);
    setColumnCount(1);
    header()->setStretchLastSection(true);
    connect(this, &QTreeWidget::currentItemChanged, this, [this] { Q_EMIT currentRefChanged(currentRef()); });
    connect(m_document, &ModelDocument::modelChanged, this, [this] {
        if (signatureOf(m_document->model()) != m_signature) {
            rebuild();
        }
    });
    rebuild();
}

QTreeWidgetItem* ModelTree::addNode(QTreeWidgetItem* parent, const QString& text, const ItemRef& ref) {
    auto* item = parent ? new QTreeWidgetItem(parent) : new QTreeWidgetItem(this);
    item->setText(0, text);
    item->setData(0, kRefRole, QVariant::fromValue(ref));
    return item;
}

void ModelTree::rebuild() {
    const ItemRef previous = currentRef();
    QSignalBlocker blocker(this);
    clear();
    const Model& model = m_document->model();
    m_signature = signatureOf(model);
    addNode(nullptr, tr("Model: %1").arg(qs(model.name)), {ItemRef::Model});
    QTreeWidgetItem* sections = addNode(nullptr, tr("Sections"), {ItemRef::Sections});
    for (int s = 0; s < static_cast<int>(model.sections.size()); ++s) {
        const SectionSpec& section = model.sections[s];
        QTreeWidgetItem* sectionItem =
            addNode(sections, tr("Section %1 (%2 spans)").arg(qs(section.name)).arg(section.spanLengths.size()),
                    {ItemRef::Section, s});
        QTreeWidgetItem* wires = addNode(sectionItem, tr("Wires"), {ItemRef::Wires, s});
        for (int w = 0; w < static_cast<int>(section.wires.size()); ++w) {
            const WireSpec& wire = section.wires[w];
            addNode(wires, tr("%1 (%2)").arg(qs(wire.name), QString::fromLatin1(toString(wire.role))),
                    {ItemRef::Wire, s, w});
        }
        QTreeWidgetItem* droppers = addNode(sectionItem, tr("Droppers"), {ItemRef::Droppers, s});
        for (int d = 0; d < static_cast<int>(section.droppers.size()); ++d) {
            const DropperSpec& dropper = section.droppers[d];
            addNode(droppers, tr("Pattern %1: %2 \u2192 %3").arg(d + 1).arg(qs(dropper.upperWire), qs(dropper.lowerWire)),
                    {ItemRef::Dropper, s, d});
        }
        addNode(sectionItem, tr("Supports"), {ItemRef::Supports, s});
    }
    QTreeWidgetItem* loads = addNode(nullptr, tr("Loads"), {ItemRef::Loads});
    for (int i = 0; i < static_cast<int>(model.loads.size()); ++i) {
        const LoadSpec& load = model.loads[i];
        addNode(loads, tr("Load %1: %2 on %3").arg(i + 1).arg(QString::fromLatin1(toString(load.kind)), qs(load.wire)),
                {ItemRef::Load, -1, i});
    }
    QTreeWidgetItem* probes = addNode(nullptr, tr("Probes"), {ItemRef::Probes});
    for (int i = 0; i < static_cast<int>(model.probes.size()); ++i) {
        addNode(probes, tr("Probe %1").arg(qs(model.probes[i].name)), {ItemRef::Probe, -1, i});
    }
    QTreeWidgetItem* pantographModels = addNode(nullptr, tr("Pantograph models"), {ItemRef::PantographModels});
    for (int i = 0; i < static_cast<int>(model.pantographModels.size()); ++i) {
        addNode(pantographModels,
                tr("%1 (%2 stages)").arg(qs(model.pantographModels[i].name)).arg(model.pantographModels[i].stages.size()),
                {ItemRef::PantographModel, -1, i});
    }
    QTreeWidgetItem* train = addNode(nullptr, tr("Train"), {ItemRef::Train});
    for (int i = 0; i < static_cast<int>(model.train.pantographs.size()); ++i) {
        const PantographSpec& pantograph = model.train.pantographs[i];
        addNode(train, tr("Pantograph %1 (%2)").arg(qs(pantograph.name), qs(pantograph.model)),
                {ItemRef::Pantograph, -1, i});
    }
    addNode(nullptr, tr("Contact-force analysis"), {ItemRef::Analysis});
    addNode(nullptr, tr("Damping"), {ItemRef::Damping});
    addNode(nullptr, tr("Discretization"), {ItemRef::Discretization});
    addNode(nullptr, tr("Statics"), {ItemRef::Statics});
    addNode(nullptr, tr("Geometry deviations"), {ItemRef::GeometryDeviations});
    addNode(nullptr, tr("Dynamics"), {ItemRef::Dynamics});
    addNode(nullptr, tr("Snapshots"), {ItemRef::Snapshots});
    expandAll();
    QTreeWidgetItem* item = find(previous);
    if (!item) {
        // the item is gone (undo, removal): fall back to its list, else the model
        ItemRef parentRef = previous;
        switch (previous.kind) {
        case ItemRef::Wire: parentRef = {ItemRef::Wires, previous.section}; break;
        case ItemRef::Dropper: parentRef = {ItemRef::Droppers, previous.section}; break;
        case ItemRef::Load: parentRef = {ItemRef::Loads}; break;
        case ItemRef::Probe: parentRef = {ItemRef::Probes}; break;
        case ItemRef::PantographModel: parentRef = {ItemRef::PantographModels}; break;
        case ItemRef::Pantograph: parentRef = {ItemRef::Train}; break;
        default: parentRef = {ItemRef::Model}; break;
        }
        item = find(parentRef);
        if (!item) {
            item = topLevelItem(0);
        }
    }
    setCurrentItem(item);
    blocker.unblock();
    Q_EMIT currentRefChanged(currentRef()); // the editor refreshes or changes its form
}

ItemRef ModelTree::currentRef() const {
    const QTreeWidgetItem* item = currentItem();
    return item ? item->data(0, kRefRole).value<ItemRef>() : ItemRef{};
}

QTreeWidgetItem* ModelTree::find(const ItemRef& ref) const {
    for (QTreeWidgetItemIterator it(const_cast<ModelTree*>(this)); *it; ++it) {
        if ((*it)->data(0, kRefRole).value<ItemRef>() == ref) {
            return *it;
        }
    }
    return nullptr;
}

bool ModelTree::select(const ItemRef& ref) {
    QTreeWidgetItem* item = find(ref);
    if (item) {
        setCurrentItem(item);
    }
    return item != nullptr;
}

bool ModelTree::canAdd() const {
    switch (currentRef().kind) {
    case ItemRef::Sections: case ItemRef::Section: case ItemRef::Wires: case ItemRef::Wire:
    case ItemRef::Droppers: case ItemRef::Dropper: case ItemRef::Loads: case ItemRef::Load:
    case ItemRef::Probes: case ItemRef::Probe: case ItemRef::PantographModels: case ItemRef::PantographModel:
    case ItemRef::Train: case ItemRef::Pantograph:
        return true;
    default:
        return false;
    }
}

bool ModelTree::canRemove() const {
    switch (currentRef().kind) {
    case ItemRef::Section: case ItemRef::Wire: case ItemRef::Dropper: case ItemRef::Load: case ItemRef::Probe:
    case ItemRef::PantographModel: case ItemRef::Pantograph:
        return true;
    default:
        return false;
    }
}

namespace {

// A copy of the last section after its end, its wire names suffixed with the new number.
void appendSection(Model& m) {
    SectionSpec section = m.sections.empty() ? SectionSpec{} : m.sections.back();
    section.name = "section" + std::to_string(m.sections.size() + 1);
    double end = 0.0;
    if (!m.sections.empty()) {
        end = m.sections.back().start;
        for (double length : m.sections.back().spanLengths) {
            end += length;
        }
    }
    section.start = end;
    for (WireSpec& wire : section.wires) {
        wire.name += "_" + std::to_string(m.sections.size() + 1);
    }
    for (DropperSpec& dropper : section.droppers) {
        dropper.upperWire += "_" + std::to_string(m.sections.size() + 1);
        dropper.lowerWire += "_" + std::to_string(m.sections.size() + 1);
    }
    for (WireSupportSpec& support : section.supports) {
        support.wire += "_" + std::to_string(m.sections.size() + 1);
    }
    if (section.spanLengths.empty()) {
        section.spanLengths = {50.0};
    }
    m.sections.push_back(section);
}

// One dropper from the first messenger to the first contact wire of section s.
void appendDropperPattern(Model& m, int s) {
    DropperSpec dropper;
    for (const WireSpec& wire : m.sections[s].wires) {
        if (wire.role == WireRole::Messenger && dropper.upperWire.empty()) {
            dropper.upperWire = wire.name;
        } else if (wire.role == WireRole::Contact && dropper.lowerWire.empty()) {
            dropper.lowerWire = wire.name;
        }
    }
    dropper.positions = {5.0};
    dropper.massPerLength = 0.117;
    dropper.axialStiffness = 2.0e5;
    m.sections[s].droppers.push_back(dropper);
}

void appendLoad(Model& m) {
    LoadSpec load;
    if (!m.sections.empty() && !m.sections[0].wires.empty()) {
        load.wire = m.sections[0].wires.back().name;
        load.x = m.sections[0].start;
    }
    m.loads.push_back(load);
}

void appendProbe(Model& m) {
    ProbeSpec probe;
    probe.name = "probe" + std::to_string(m.probes.size() + 1);
    if (!m.sections.empty() && !m.sections[0].wires.empty()) {
        probe.wire = m.sections[0].wires.back().name;
        probe.x = m.sections[0].start;
    }
    m.probes.push_back(probe);
}

// A default pantograph model, or a copy of model `source` (when valid) under a new name.
void appendPantographModel(Model& m, int source) {
    const std::string name = "pantograph-model-" + std::to_string(m.pantographModels.size() + 1);
    PantographModel added = defaultPantographModel(name);
    if (source >= 0 && source < static_cast<int>(m.pantographModels.size())) {
        added = m.pantographModels[source];
        added.name = name;
    }
    m.pantographModels.push_back(added);
}

// The first pantograph starts the train on the line; later ones follow 200 m behind the last.
void appendPantograph(Model& m) {
    if (m.pantographModels.empty()) {
        m.pantographModels.push_back(defaultPantographModel("pantograph-model-1"));
    }
    PantographSpec pantograph;
    pantograph.name = "pantograph" + std::to_string(m.train.pantographs.size() + 1);
    pantograph.model = m.pantographModels.front().name;
    if (m.train.pantographs.empty()) {
        if (m.train.speed <= 0.0) {
            m.train.speed = metresPerSecondFromKmPerHour(250.0);
        }
        if (!m.sections.empty()) {
            m.train.start = m.sections.front().start;
        }
    } else {
        // behind the last one
        pantograph.offset = m.train.pantographs.back().offset - 200.0;
    }
    m.train.pantographs.push_back(pantograph);
}

} // namespace

void ModelTree::addItem() {
    const ItemRef ref = currentRef();
    const Model& model = m_document->model();
    ItemRef next;
    switch (ref.kind) {
    case ItemRef::Sections:
    case ItemRef::Section: {
        const int s = static_cast<int>(model.sections.size());
        m_document->edit(tr("Add section"), [](Model& m) { appendSection(m); });
        next = {ItemRef::Section, s};
        break;
    }
    case ItemRef::Wires:
    case ItemRef::Wire: {
        const int s = ref.section;
        const int w = static_cast<int>(model.sections[s].wires.size());
        m_document->edit(tr("Add wire"), [s](Model& m) { m.sections[s].wires.push_back(defaultWire(m.sections[s])); });
        next = {ItemRef::Wire, s, w};
        break;
    }
    case ItemRef::Droppers:
    case ItemRef::Dropper: {
        const int s = ref.section;
        const int d = static_cast<int>(model.sections[s].droppers.size());
        m_document->edit(tr("Add dropper pattern"), [s](Model& m) { appendDropperPattern(m, s); });
        next = {ItemRef::Dropper, s, d};
        break;
    }
    case ItemRef::Loads:
    case ItemRef::Load: {
        const int i = static_cast<int>(model.loads.size());
        m_document->edit(tr("Add load"), [](Model& m) { appendLoad(m); });
        next = {ItemRef::Load, -1, i};
        break;
    }
    case ItemRef::Probes:
    case ItemRef::Probe: {
        const int i = static_cast<int>(model.probes.size());
        m_document->edit(tr("Add probe"), [](Model& m) { appendProbe(m); });
        next = {ItemRef::Probe, -1, i};
        break;
    }
    case ItemRef::PantographModels:
    case ItemRef::PantographModel: {
        const int i = static_cast<int>(model.pantographModels.size());
        const int source = ref.kind == ItemRef::PantographModel ? ref.index : -1;
        m_document->edit(tr("Add pantograph model"), [source](Model& m) { appendPantographModel(m, source); });
        next = {ItemRef::PantographModel, -1, i};
        break;
    }
    case ItemRef::Train:
    case ItemRef::Pantograph: {
        const int i = static_cast<int>(model.train.pantographs.size());
        m_document->edit(tr("Add pantograph"), [](Model& m) { appendPantograph(m); });
        next = {ItemRef::Pantograph, -1, i};
        break;
    }
    default:
        return;
    }
    select(next);
}

bool ModelTree::toggleStitchWire(QString* reason) {
    const ItemRef ref = currentRef();
    const Model& model = m_document->model();
    const int s = ref.section;
    if (s < 0 || s >= static_cast<int>(model.sections.size())) {
        if (reason) {
            *reason = tr("Select a section (or one of its wires or dropper patterns) first.");
        }
        return false;
    }
    const SectionSpec& section = model.sections[static_cast<std::size_t>(s)];
    const bool has = std::any_of(section.wires.begin(), section.wires.end(),
                                 [](const WireSpec& w) { return w.role == WireRole::Stitch; });
    if (has) {
        m_document->edit(tr("Remove stitch wire"), [s](Model& m) { removeStitchWire(m.sections[static_cast<std::size_t>(s)]); });
        return true;
    }
    try {
        SectionSpec trial = section;
        addStitchWire(trial, defaultStitchDesign(trial)); // throws without a messenger
    } catch (const std::invalid_argument& e) {
        if (reason) {
            *reason = QString::fromStdString(e.what());
        }
        return false;
    }
    m_document->edit(tr("Add stitch wire"), [s](Model& m) {
        SectionSpec& target = m.sections[static_cast<std::size_t>(s)];
        addStitchWire(target, defaultStitchDesign(target));
    });
    select({ItemRef::Wire, s, static_cast<int>(m_document->model().sections[static_cast<std::size_t>(s)].wires.size()) - 1});
    return true;
}

void ModelTree::removeItem() {
    const ItemRef ref = currentRef();
    switch (ref.kind) {
    case ItemRef::Section:
        m_document->edit(tr("Remove section"), [ref](Model& m) { m.sections.erase(m.sections.begin() + ref.section); });
        break;
    case ItemRef::Wire:
        m_document->edit(tr("Remove wire"), [ref](Model& m) {
            auto& wires = m.sections[ref.section].wires;
            wires.erase(wires.begin() + ref.index);
        });
        break;
    case ItemRef::Dropper:
        m_document->edit(tr("Remove dropper pattern"), [ref](Model& m) {
            auto& droppers = m.sections[ref.section].droppers;
            droppers.erase(droppers.begin() + ref.index);
        });
        break;
    case ItemRef::Load:
        m_document->edit(tr("Remove load"), [ref](Model& m) { m.loads.erase(m.loads.begin() + ref.index); });
        break;
    case ItemRef::Probe:
        m_document->edit(tr("Remove probe"), [ref](Model& m) { m.probes.erase(m.probes.begin() + ref.index); });
        break;
    case ItemRef::PantographModel:
        m_document->edit(tr("Remove pantograph model"),
                         [ref](Model& m) { m.pantographModels.erase(m.pantographModels.begin() + ref.index); });
        break;
    case ItemRef::Pantograph:
        m_document->edit(tr("Remove pantograph"), [ref](Model& m) {
            m.train.pantographs.erase(m.train.pantographs.begin() + ref.index);
        });
        break;
    default:
        break;
    }
}

} // namespace catenary::ui
