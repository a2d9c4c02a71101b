#include "EditorPanel.h"

#include "ModelDocument.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>

#include <cmath>
#include <limits>

namespace catenary::ui {

namespace {

QString qs(const std::string& text) { return QString::fromStdString(text); }
constexpr double kBig = 1.0e12;

QStringList sectionWireNames(const Model& model, int section) {
    QStringList names;
    if (section >= 0 && section < static_cast<int>(model.sections.size())) {
        for (const WireSpec& wire : model.sections[section].wires) {
            names << qs(wire.name);
        }
    }
    return names;
}

QStringList allWireNames(const Model& model) {
    QStringList names;
    for (int s = 0; s < static_cast<int>(model.sections.size()); ++s) {
        names << sectionWireNames(model, s);
    }
    return names;
}

QLabel* heading(const QString& text) {
    auto* label = new QLabel(QStringLiteral("<b>%1</b>").arg(text.toHtmlEscaped()));
    label->setContentsMargins(0, 8, 0, 2);
    return label;
}

} // namespace

bool parseNumberList(const QString& text, std::vector<double>& values) {
    values.clear();
    const QStringList parts = text.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
    for (const QString& part : parts) {
        bool ok = false;
        const double value = part.toDouble(&ok);
        if (!ok || !std::isfinite(value)) {
            return false;
        }
        values.push_back(value);
    }
    return true;
}

QString formatNumberList(const std::vector<double>& values) {
    QStringList parts;
    for (double value : values) {
        parts << QString::number(value, 'g', 12);
    }
    return parts.join(QStringLiteral(", "));
}

EditorPanel::EditorPanel(ModelDocument* document, QWidget* parent) : QScrollArea(parent), m_document(document) {
    setObjectName(QStringLiteral("editorPanel"));
    setWidgetResizable(true);
    // Fields wrap below their labels when the panel is narrow; the form never scrolls sideways.
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    connect(m_document, &ModelDocument::modelChanged, this, [this] {
        if (!refValid()) {
            showItem({ItemRef::Model});
        } else {
            refresh();
        }
    });
    connect(m_document, &ModelDocument::problemsChanged, this, &EditorPanel::markProblems);
    showItem({ItemRef::Model});
}

EditorPanel::~EditorPanel() = default;

bool EditorPanel::refValid() const {
    const Model& model = m_document->model();
    const int sections = static_cast<int>(model.sections.size());
    switch (m_ref.kind) {
    case ItemRef::Section: case ItemRef::Wires: case ItemRef::Droppers: case ItemRef::Supports:
        return m_ref.section >= 0 && m_ref.section < sections;
    case ItemRef::Wire:
        return m_ref.section >= 0 && m_ref.section < sections && m_ref.index >= 0 &&
               m_ref.index < static_cast<int>(model.sections[m_ref.section].wires.size());
    case ItemRef::Dropper:
        return m_ref.section >= 0 && m_ref.section < sections && m_ref.index >= 0 &&
               m_ref.index < static_cast<int>(model.sections[m_ref.section].droppers.size());
    case ItemRef::Load:
        return m_ref.index >= 0 && m_ref.index < static_cast<int>(model.loads.size());
    case ItemRef::Probe:
        return m_ref.index >= 0 && m_ref.index < static_cast<int>(model.probes.size());
    case ItemRef::PantographModel:
        return m_ref.index >= 0 && m_ref.index < static_cast<int>(model.pantographModels.size());
    case ItemRef::Pantograph:
        return m_ref.index >= 0 && m_ref.index < static_cast<int>(model.train.pantographs.size());
    default:
        return true;
    }
}

void EditorPanel::showItem(const ItemRef& ref) {
    if (ref == m_ref && m_form && refValid()) {
        refresh();
        return;
    }
    m_ref = ref;
    if (!refValid()) {
        m_ref = {ItemRef::Model};
    }
    build();
}

void EditorPanel::apply(const QString& text, const std::function<void(Model&)>& change) {
    if (m_refreshing) {
        return;
    }
    // Deferred: the edit may rebuild this form, and the widget that reported is still in its handler.
    QTimer::singleShot(0, this, [this, text, change] { m_document->edit(text, change); });
}

void EditorPanel::build() {
    if (m_form) {
        m_form->hide();
        m_form->deleteLater();
    }
    m_bindings.clear();
    m_form = new QWidget;
    auto* form = new QFormLayout(m_form);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    form->setRowWrapPolicy(QFormLayout::WrapLongRows);
    switch (m_ref.kind) {
    case ItemRef::Model: buildModel(form); break;
    case ItemRef::Section: buildSection(form); break;
    case ItemRef::Wire: buildWire(form); break;
    case ItemRef::Dropper: buildDropper(form); break;
    case ItemRef::Supports: buildSupports(form); break;
    case ItemRef::Load: buildLoad(form); break;
    case ItemRef::Probe: buildProbe(form); break;
    case ItemRef::Damping: buildDamping(form); break;
    case ItemRef::Discretization: buildDiscretization(form); break;
    case ItemRef::Statics: buildStatics(form); break;
    case ItemRef::Dynamics: buildDynamics(form); break;
    case ItemRef::Snapshots: buildSnapshots(form); break;
    case ItemRef::PantographModel: buildPantographModel(form); break;
    case ItemRef::Train: buildTrain(form); break;
    case ItemRef::Pantograph: buildPantograph(form); break;
    case ItemRef::Analysis: buildAnalysis(form); break;
    default:
        form->addRow(new QLabel(tr("Select an item of the model tree; use Add/Remove for lists.")));
        break;
    }
    setWidget(m_form);
    refresh();
}

void EditorPanel::refresh() {
    m_refreshing = true;
    for (const Binding& binding : m_bindings) {
        const QSignalBlocker blocker(binding.widget);
        binding.refresh();
    }
    m_refreshing = false;
    markProblems();
}

void EditorPanel::markProblems() {
    const QList<ModelProblem>& problems = m_document->problems();
    for (const Binding& binding : m_bindings) {
        if (binding.path.isEmpty()) {
            continue;
        }
        QString message;
        for (const ModelProblem& problem : problems) {
            if (problem.path == binding.path || problem.path.startsWith(binding.path + '/')) {
                message = problem.message;
            }
        }
        QString warning; // allowed but suspect (run/Warnings.h): yellow instead of red
        for (const ModelProblem& w : m_document->warnings()) {
            if (w.path == binding.path) {
                warning = w.message;
            }
        }
        binding.widget->setStyleSheet(!message.isEmpty()   ? QStringLiteral("background-color: #ffd6d6;")
                                      : !warning.isEmpty() ? QStringLiteral("background-color: #fff1c4;")
                                                           : QString());
        binding.widget->setToolTip(message.isEmpty() ? warning : message);
    }
}

// ---- field builders ----

void EditorPanel::addText(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                          std::function<std::string(const Model&)> get,
                          std::function<void(Model&, const std::string&)> set) {
    auto* edit = new QLineEdit;
    edit->setObjectName(key);
    form->addRow(label, edit);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit, get, set, label] {
        const std::string value = edit->text().toStdString();
        if (value != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({edit, path, [this, edit, get] { edit->setText(qs(get(m_document->model()))); }});
}

void EditorPanel::addTextArea(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                              std::function<std::string(const Model&)> get,
                              std::function<void(Model&, const std::string&)> set) {
    auto* edit = new QPlainTextEdit;
    edit->setObjectName(key);
    edit->setTabChangesFocus(true);
    edit->setMinimumHeight(6 * edit->fontMetrics().lineSpacing());
    auto* pause = new QTimer(edit);
    pause->setSingleShot(true);
    pause->setInterval(700);
    form->addRow(new QLabel(label));
    form->addRow(edit);
    connect(edit, &QPlainTextEdit::textChanged, pause, [this, pause] {
        if (!m_refreshing) {
            pause->start();
        }
    });
    connect(pause, &QTimer::timeout, this, [this, edit, get, set, label] {
        const std::string value = edit->toPlainText().toStdString();
        if (value != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({edit, path, [this, edit, get] {
                              const QString text = qs(get(m_document->model()));
                              if (edit->toPlainText() != text) { // keeps the cursor while typing
                                  edit->setPlainText(text);
                              }
                          }});
}

void EditorPanel::addDouble(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                            const QString& suffix, double minimum, double maximum, int decimals,
                            std::function<double(const Model&)> get, std::function<void(Model&, double)> set) {
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(key);
    spin->setRange(minimum, maximum);
    spin->setDecimals(decimals);
    spin->setKeyboardTracking(false);
    spin->setAccelerated(true);
    if (!suffix.isEmpty()) {
        spin->setSuffix(QStringLiteral(" ") + suffix);
    }
    form->addRow(label, spin);
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, spin, get, set, label](double value) {
        if (m_refreshing) {
            return;
        }
        const double current = get(m_document->model());
        if (std::abs(value - current) > 0.5 * std::pow(10.0, -spin->decimals())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({spin, path, [this, spin, get] { spin->setValue(get(m_document->model())); }});
}

void EditorPanel::addInt(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                         int minimum, int maximum, std::function<int(const Model&)> get,
                         std::function<void(Model&, int)> set) {
    auto* spin = new QSpinBox;
    spin->setObjectName(key);
    spin->setRange(minimum, maximum);
    spin->setKeyboardTracking(false);
    form->addRow(label, spin);
    connect(spin, &QSpinBox::valueChanged, this, [this, get, set, label](int value) {
        if (value != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({spin, path, [this, spin, get] { spin->setValue(get(m_document->model())); }});
}

void EditorPanel::addBool(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                          std::function<bool(const Model&)> get, std::function<void(Model&, bool)> set) {
    auto* box = new QCheckBox;
    box->setObjectName(key);
    form->addRow(label, box);
    connect(box, &QCheckBox::toggled, this, [this, get, set, label](bool value) {
        if (value != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({box, path, [this, box, get] { box->setChecked(get(m_document->model())); }});
}

void EditorPanel::addChoice(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                            const QStringList& items, std::function<int(const Model&)> get,
                            std::function<void(Model&, int)> set) {
    auto* combo = new QComboBox;
    combo->setObjectName(key);
    combo->addItems(items);
    form->addRow(label, combo);
    connect(combo, &QComboBox::currentIndexChanged, this, [this, get, set, label](int value) {
        if (value >= 0 && value != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({combo, path, [this, combo, get] { combo->setCurrentIndex(get(m_document->model())); }});
}

void EditorPanel::addName(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                          std::function<QStringList(const Model&)> names, std::function<std::string(const Model&)> get,
                          std::function<void(Model&, const std::string&)> set) {
    auto* combo = new QComboBox;
    combo->setObjectName(key);
    form->addRow(label, combo);
    connect(combo, &QComboBox::currentTextChanged, this, [this, get, set, label](const QString& text) {
        const std::string value = text.toStdString();
        if (!m_refreshing && value != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, value](Model& m) { set(m, value); });
        }
    });
    m_bindings.push_back({combo, path, [this, combo, names, get] {
                              QStringList items = names(m_document->model());
                              const QString current = qs(get(m_document->model()));
                              if (!items.contains(current)) {
                                  items.prepend(current);
                              }
                              combo->clear();
                              combo->addItems(items);
                              combo->setCurrentText(current);
                          }});
}

void EditorPanel::addList(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                          const QString& unit, std::function<std::vector<double>(const Model&)> get,
                          std::function<void(Model&, const std::vector<double>&)> set) {
    auto* edit = new QLineEdit;
    edit->setObjectName(key);
    edit->setPlaceholderText(tr("comma-separated values"));
    form->addRow(unit.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit), edit);
    connect(edit, &QLineEdit::editingFinished, this, [this, edit, get, set, label] {
        std::vector<double> values;
        if (!parseNumberList(edit->text(), values)) {
            edit->setStyleSheet(QStringLiteral("background-color: #ffd6d6;"));
            edit->setToolTip(tr("not a list of numbers"));
            return;
        }
        if (values != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, values](Model& m) { set(m, values); });
        }
    });
    m_bindings.push_back({edit, path, [this, edit, get] { edit->setText(formatNumberList(get(m_document->model()))); }});
}

void EditorPanel::addTable(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                           const QStringList& columns, const std::vector<double>& newRow, int minimumRows,
                           std::function<Rows(const Model&)> get, std::function<void(Model&, const Rows&)> set) {
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* table = new QTableWidget(0, static_cast<int>(columns.size()));
    table->setObjectName(key);
    // a column title may carry its long form after a tab: "k [N/m]\tstiffness"
    for (int c = 0; c < static_cast<int>(columns.size()); ++c) {
        const QStringList parts = columns[c].split(QLatin1Char('\t'));
        QString title = parts.front();
        title.replace(QStringLiteral(" ["), QStringLiteral("\n[")); // the unit on a line of its own
        auto* header = new QTableWidgetItem(title);
        header->setToolTip(parts.size() > 1 ? parts[1] + QStringLiteral(" ") + parts.front() : parts.front());
        table->setHorizontalHeaderItem(c, header);
    }
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    table->verticalHeader()->setDefaultSectionSize(22);
    table->setMinimumHeight(110);
    table->setSizeAdjustPolicy(QAbstractScrollArea::AdjustToContents);
    layout->addWidget(table);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(tr("Add row"));
    add->setObjectName(key + QStringLiteral(".add"));
    auto* remove = new QPushButton(tr("Remove row"));
    remove->setObjectName(key + QStringLiteral(".remove"));
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addLayout(buttons);
    form->addRow(new QLabel(label));
    form->addRow(box);

    connect(table, &QTableWidget::cellChanged, this, [this, table, get, set, label] {
        if (m_refreshing) {
            return;
        }
        Rows rows(static_cast<size_t>(table->rowCount()));
        for (int r = 0; r < table->rowCount(); ++r) {
            for (int c = 0; c < table->columnCount(); ++c) {
                const QTableWidgetItem* item = table->item(r, c);
                bool ok = false;
                const double value = item ? item->text().toDouble(&ok) : 0.0;
                if (!ok || !std::isfinite(value)) {
                    table->setToolTip(tr("row %1, column %2: not a number").arg(r + 1).arg(c + 1));
                    table->setStyleSheet(QStringLiteral("background-color: #ffd6d6;"));
                    return;
                }
                rows[static_cast<size_t>(r)].push_back(value);
            }
        }
        if (rows != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, rows](Model& m) { set(m, rows); });
        }
    });
    connect(add, &QPushButton::clicked, this, [this, get, set, label, newRow, table] {
        Rows rows = get(m_document->model());
        const int at = table->currentRow() >= 0 ? table->currentRow() + 1 : static_cast<int>(rows.size());
        rows.insert(rows.begin() + std::min(at, static_cast<int>(rows.size())),
                    rows.empty() || table->currentRow() < 0 ? newRow : rows[static_cast<size_t>(table->currentRow())]);
        apply(tr("Add row to %1").arg(label), [set, rows](Model& m) { set(m, rows); });
    });
    connect(remove, &QPushButton::clicked, this, [this, get, set, label, table, minimumRows] {
        Rows rows = get(m_document->model());
        if (static_cast<int>(rows.size()) <= minimumRows || rows.empty()) {
            return;
        }
        const int row = table->currentRow() >= 0 ? table->currentRow() : static_cast<int>(rows.size()) - 1;
        rows.erase(rows.begin() + std::min(row, static_cast<int>(rows.size()) - 1));
        apply(tr("Remove row from %1").arg(label), [set, rows](Model& m) { set(m, rows); });
    });
    m_bindings.push_back({table, path, [this, table, get] {
                              const Rows rows = get(m_document->model());
                              table->setRowCount(static_cast<int>(rows.size()));
                              for (int r = 0; r < static_cast<int>(rows.size()); ++r) {
                                  for (int c = 0; c < table->columnCount(); ++c) {
                                      const double value = c < static_cast<int>(rows[r].size()) ? rows[r][c] : 0.0;
                                      table->setItem(r, c, new QTableWidgetItem(QString::number(value, 'g', 10)));
                                  }
                              }
                          }});
}

// ---- forms ----

void EditorPanel::buildModel(QFormLayout* form) {
    form->addRow(heading(tr("Model")));
    addText(form, tr("Name"), QStringLiteral("model.name"), QStringLiteral("/name"),
            [](const Model& m) { return m.name; }, [](Model& m, const std::string& v) { m.name = v; });
    addTextArea(form, tr("Description"), QStringLiteral("model.description"), QStringLiteral("/description"),
            [](const Model& m) { return m.description; },
            [](Model& m, const std::string& v) { m.description = v; });
    // the title block of the report and the drawing (optional "project" keys)
    addText(form, tr("Project"), QStringLiteral("model.project.name"), QStringLiteral("/project/name"),
            [](const Model& m) { return m.project.name; }, [](Model& m, const std::string& v) { m.project.name = v; });
    addText(form, tr("Line"), QStringLiteral("model.project.line"), QStringLiteral("/project/line"),
            [](const Model& m) { return m.project.line; }, [](Model& m, const std::string& v) { m.project.line = v; });
    addText(form, tr("Revision"), QStringLiteral("model.project.revision"), QStringLiteral("/project/revision"),
            [](const Model& m) { return m.project.revision; },
            [](Model& m, const std::string& v) { m.project.revision = v; });
    addText(form, tr("Author"), QStringLiteral("model.project.author"), QStringLiteral("/project/author"),
            [](const Model& m) { return m.project.author; },
            [](Model& m, const std::string& v) { m.project.author = v; });
    addText(form, tr("Date"), QStringLiteral("model.project.date"), QStringLiteral("/project/date"),
            [](const Model& m) { return m.project.date; }, [](Model& m, const std::string& v) { m.project.date = v; });
    addDouble(form, tr("Gravity"), QStringLiteral("model.gravity"), QStringLiteral("/gravity_m_per_s2"),
              QStringLiteral("m/s²"), 0.0, 100.0, 4, [](const Model& m) { return m.gravity; },
              [](Model& m, double v) { m.gravity = v; });
}

void EditorPanel::buildSection(QFormLayout* form) {
    const int s = m_ref.section;
    const QString p = QStringLiteral("/sections/%1").arg(s);
    form->addRow(heading(tr("Section")));
    addText(form, tr("Name"), QStringLiteral("section.name"), p + "/name",
            [s](const Model& m) { return m.sections[s].name; },
            [s](Model& m, const std::string& v) { m.sections[s].name = v; });
    addDouble(form, tr("Start"), QStringLiteral("section.start"), p + "/start_m", QStringLiteral("m"), -kBig, kBig, 3,
              [s](const Model& m) { return m.sections[s].start; }, [s](Model& m, double v) { m.sections[s].start = v; });
    addList(form, tr("Span lengths"), QStringLiteral("section.spans"), p + "/spans", QStringLiteral("m"),
            [s](const Model& m) { return m.sections[s].spanLengths; },
            [s](Model& m, const std::vector<double>& v) { m.sections[s].spanLengths = v; });
    addDouble(form, tr("Contact height"), QStringLiteral("section.contactHeight"), p + "/contact_height_m",
              QStringLiteral("m"), 0.0, 100.0, 4, [s](const Model& m) { return m.sections[s].contactHeight; },
              [s](Model& m, double v) { m.sections[s].contactHeight = v; });
    addDouble(form, tr("Encumbrance"), QStringLiteral("section.encumbrance"), p + "/encumbrance_m",
              QStringLiteral("m"), 0.0, 100.0, 4, [s](const Model& m) { return m.sections[s].encumbrance; },
              [s](Model& m, double v) { m.sections[s].encumbrance = v; });
}

void EditorPanel::buildWire(QFormLayout* form) {
    const int s = m_ref.section;
    const int w = m_ref.index;
    const QString p = QStringLiteral("/sections/%1/wires/%2").arg(s).arg(w);
    auto wire = [s, w](const Model& m) -> const WireSpec& { return m.sections[s].wires[w]; };
    auto wireRef = [s, w](Model& m) -> WireSpec& { return m.sections[s].wires[w]; };
    form->addRow(heading(tr("Wire")));
    addText(form, tr("Name"), QStringLiteral("wire.name"), p + "/name", [wire](const Model& m) { return wire(m).name; },
            [wireRef](Model& m, const std::string& v) { wireRef(m).name = v; });
    addChoice(form, tr("Role"), QStringLiteral("wire.role"), p + "/role",
              {tr("messenger"), tr("contact"), tr("stitch"), tr("auxiliary")},
              [wire](const Model& m) { return static_cast<int>(wire(m).role); },
              [wireRef](Model& m, int v) { wireRef(m).role = static_cast<WireRole>(v); });
    addDouble(form, tr("Tension"), QStringLiteral("wire.tension"), p + "/tension_N", QStringLiteral("N"), -kBig, kBig,
              1, [wire](const Model& m) { return wire(m).tension; },
              [wireRef](Model& m, double v) { wireRef(m).tension = v; });
    addDouble(form, tr("Mass per length"), QStringLiteral("wire.mass"), p + "/mass_kg_per_m", QStringLiteral("kg/m"),
              -kBig, kBig, 4, [wire](const Model& m) { return wire(m).massPerLength; },
              [wireRef](Model& m, double v) { wireRef(m).massPerLength = v; });
    addDouble(form, tr("Axial stiffness EA"), QStringLiteral("wire.EA"), p + "/EA_N", QStringLiteral("N"), -kBig,
              kBig, 0, [wire](const Model& m) { return wire(m).axialStiffness; },
              [wireRef](Model& m, double v) { wireRef(m).axialStiffness = v; });
    addDouble(form, tr("Bending stiffness EI"), QStringLiteral("wire.EI"), p + "/EI_Nm2", QStringLiteral("N m²"),
              -kBig, kBig, 3, [wire](const Model& m) { return wire(m).bendingStiffness; },
              [wireRef](Model& m, double v) { wireRef(m).bendingStiffness = v; });
    addChoice(form, tr("Tensioning"), QStringLiteral("wire.tensioning"), p + "/tensioning",
              {tr("automatic (balance weights)"), tr("fixed terminations")},
              [wire](const Model& m) { return static_cast<int>(wire(m).tensioning); },
              [wireRef](Model& m, int v) { wireRef(m).tensioning = static_cast<Tensioning>(v); });
    addBool(form, tr("Own height at supports"), QStringLiteral("wire.hasHeight"), p + "/height_m",
            [wire](const Model& m) { return wire(m).heightAtSupports.has_value(); },
            [wireRef, s](Model& m, bool v) {
                if (v) {
                    wireRef(m).heightAtSupports = m.sections[s].contactHeight;
                } else {
                    wireRef(m).heightAtSupports.reset();
                }
            });
    addDouble(form, tr("Height at supports"), QStringLiteral("wire.height"), p + "/height_m", QStringLiteral("m"),
              -kBig, kBig, 4,
              [wire, s](const Model& m) { return wire(m).heightAtSupports.value_or(m.sections[s].contactHeight); },
              [wireRef](Model& m, double v) { wireRef(m).heightAtSupports = v; });
    addDouble(form, tr("Presag at mid-span"), QStringLiteral("wire.presag"), p + "/presag_m", QStringLiteral("m"),
              -kBig, kBig, 4, [wire](const Model& m) { return wire(m).presag; },
              [wireRef](Model& m, double v) { wireRef(m).presag = v; });
    addList(form, tr("Stagger at supports"), QStringLiteral("wire.stagger"), p + "/stagger_m", QStringLiteral("m"),
            [wire](const Model& m) { return wire(m).stagger; },
            [wireRef](Model& m, const std::vector<double>& v) { wireRef(m).stagger = v; });
    addDouble(form, tr("Viscous damping 2D/m"), QStringLiteral("wire.viscousDamping"), p + "/viscous_damping_per_s",
              QStringLiteral("1/s"), -kBig, kBig, 6, [wire](const Model& m) { return wire(m).viscousDamping; },
              [wireRef](Model& m, double v) { wireRef(m).viscousDamping = v; });
}

void EditorPanel::buildDropper(QFormLayout* form) {
    const int s = m_ref.section;
    const int d = m_ref.index;
    const QString p = QStringLiteral("/sections/%1/droppers/%2").arg(s).arg(d);
    auto dropper = [s, d](const Model& m) -> const DropperSpec& { return m.sections[s].droppers[d]; };
    auto dropperRef = [s, d](Model& m) -> DropperSpec& { return m.sections[s].droppers[d]; };
    auto names = [s](const Model& m) { return sectionWireNames(m, s); };
    form->addRow(heading(tr("Dropper pattern")));
    addName(form, tr("Upper wire"), QStringLiteral("dropper.upper"), p + "/upper_wire", names,
            [dropper](const Model& m) { return dropper(m).upperWire; },
            [dropperRef](Model& m, const std::string& v) { dropperRef(m).upperWire = v; });
    addName(form, tr("Lower wire"), QStringLiteral("dropper.lower"), p + "/lower_wire", names,
            [dropper](const Model& m) { return dropper(m).lowerWire; },
            [dropperRef](Model& m, const std::string& v) { dropperRef(m).lowerWire = v; });
    addList(form, tr("Positions from left support"), QStringLiteral("dropper.positions"), p + "/positions_m",
            QStringLiteral("m"), [dropper](const Model& m) { return dropper(m).positions; },
            [dropperRef](Model& m, const std::vector<double>& v) { dropperRef(m).positions = v; });
    addDouble(form, tr("Mass per length"), QStringLiteral("dropper.mass"), p + "/mass_kg_per_m",
              QStringLiteral("kg/m"), -kBig, kBig, 4, [dropper](const Model& m) { return dropper(m).massPerLength; },
              [dropperRef](Model& m, double v) { dropperRef(m).massPerLength = v; });
    addDouble(form, tr("Axial stiffness EA"), QStringLiteral("dropper.EA"), p + "/EA_N", QStringLiteral("N"), -kBig,
              kBig, 0, [dropper](const Model& m) { return dropper(m).axialStiffness; },
              [dropperRef](Model& m, double v) { dropperRef(m).axialStiffness = v; });
    addDouble(form, tr("Clamp mass, upper"), QStringLiteral("dropper.clampUpper"), p + "/clamp_mass_upper_kg",
              QStringLiteral("kg"), -kBig, kBig, 4, [dropper](const Model& m) { return dropper(m).clampMassUpper; },
              [dropperRef](Model& m, double v) { dropperRef(m).clampMassUpper = v; });
    addDouble(form, tr("Clamp mass, lower"), QStringLiteral("dropper.clampLower"), p + "/clamp_mass_lower_kg",
              QStringLiteral("kg"), -kBig, kBig, 4, [dropper](const Model& m) { return dropper(m).clampMassLower; },
              [dropperRef](Model& m, double v) { dropperRef(m).clampMassLower = v; });
    addList(form, tr("Spans (0-based, empty = all)"), QStringLiteral("dropper.spans"), p + "/spans", QString(),
            [dropper](const Model& m) {
                std::vector<double> v;
                for (int span : dropper(m).spans) {
                    v.push_back(span);
                }
                return v;
            },
            [dropperRef](Model& m, const std::vector<double>& v) {
                dropperRef(m).spans.clear();
                for (double span : v) {
                    dropperRef(m).spans.push_back(static_cast<int>(std::lround(span)));
                }
            });
}

void EditorPanel::addSupportFields(QFormLayout* form, const QString& title, const QString& keyPrefix,
                                   const QString& path, std::function<const SupportSpec*(const Model&)> get,
                                   std::function<SupportSpec*(Model&)> access) {
    form->addRow(heading(title));
    static const SupportSpec fixedSupport;
    auto value = [get](const Model& m) -> const SupportSpec& {
        const SupportSpec* spec = get(m);
        return spec ? *spec : fixedSupport;
    };
    addChoice(form, tr("Type"), keyPrefix + ".type", path + "/type", {tr("fixed"), tr("spring"), tr("truss")},
              [value](const Model& m) { return static_cast<int>(value(m).kind); },
              [access](Model& m, int v) {
                  SupportSpec& spec = *access(m);
                  spec.kind = static_cast<SupportKind>(v);
                  if (spec.kind == SupportKind::Fixed) {
                      spec = SupportSpec{};
                  }
                  if (spec.kind != SupportKind::Spring) {
                      spec.stiffness = 0.0;
                      spec.damping = 0.0;
                  }
                  if (spec.kind != SupportKind::Truss) {
                      spec.members.clear();
                  }
              });
    addDouble(form, tr("Vertical stiffness"), keyPrefix + ".stiffness", path + "/stiffness_N_per_m",
              QStringLiteral("N/m"), -kBig, kBig, 1, [value](const Model& m) { return value(m).stiffness; },
              [access](Model& m, double v) { access(m)->stiffness = v; });
    addDouble(form, tr("Vertical damping"), keyPrefix + ".damping", path + "/damping_Ns_per_m",
              QStringLiteral("N s/m"), -kBig, kBig, 2, [value](const Model& m) { return value(m).damping; },
              [access](Model& m, double v) { access(m)->damping = v; });
    addDouble(form, tr("Mass"), keyPrefix + ".mass", path + "/mass_kg", QStringLiteral("kg"), -kBig, kBig, 3,
              [value](const Model& m) { return value(m).mass; }, [access](Model& m, double v) { access(m)->mass = v; });
    auto* members = new QLabel;
    form->addRow(tr("Truss members"), members);
    m_bindings.push_back({members, path + "/members", [this, members, value] {
                              members->setText(tr("%n member(s) (edit in the model file)", nullptr,
                                                  static_cast<int>(value(m_document->model()).members.size())));
                          }});
}

void EditorPanel::buildSupports(QFormLayout* form) {
    const int s = m_ref.section;
    const QString p = QStringLiteral("/sections/%1/supports").arg(s);
    addSupportFields(form, tr("Section ends (all wires)"), QStringLiteral("ends"), p + "/ends",
                     [s](const Model& m) { return &m.sections[s].ends; },
                     [s](Model& m) { return &m.sections[s].ends; });
    const SectionSpec& section = m_document->model().sections[s];
    for (const WireSpec& wireSpec : section.wires) {
        const std::string name = wireSpec.name;
        auto find = [s, name](const Model& m) -> const SupportSpec* {
            for (const WireSupportSpec& entry : m.sections[s].supports) {
                if (entry.wire == name) {
                    return &entry.support;
                }
            }
            return nullptr;
        };
        auto access = [s, name](Model& m) -> SupportSpec* {
            for (WireSupportSpec& entry : m.sections[s].supports) {
                if (entry.wire == name) {
                    return &entry.support;
                }
            }
            m.sections[s].supports.push_back({name, SupportSpec{}});
            return &m.sections[s].supports.back().support;
        };
        QString key = QString::fromStdString(name);
        key.replace(QLatin1Char('~'), QStringLiteral("~0")).replace(QLatin1Char('/'), QStringLiteral("~1"));
        addSupportFields(form, tr("Intermediate supports of %1").arg(qs(name)),
                         QStringLiteral("intermediate.") + qs(name), p + "/intermediate/" + key, find, access);
    }
}

void EditorPanel::buildLoad(QFormLayout* form) {
    const int i = m_ref.index;
    const QString p = QStringLiteral("/loads/%1").arg(i);
    auto load = [i](const Model& m) -> const LoadSpec& { return m.loads[i]; };
    auto loadRef = [i](Model& m) -> LoadSpec& { return m.loads[i]; };
    form->addRow(heading(tr("Load")));
    addChoice(form, tr("Type"), QStringLiteral("load.type"), p + "/type",
              {tr("static point force"), tr("released force"), tr("impulse"), tr("moving force")},
              [load](const Model& m) { return static_cast<int>(load(m).kind); },
              [loadRef](Model& m, int v) {
                  LoadSpec& l = loadRef(m);
                  l.kind = static_cast<LoadKind>(v);
                  // keys of the other types are not allowed in the file
                  if (l.kind != LoadKind::StaticPoint) l.lateralForce = 0.0;
                  if (l.kind != LoadKind::Impulse) l.impulse = 0.0;
                  if (l.kind == LoadKind::Impulse) l.force = 0.0;
                  if (l.kind != LoadKind::Moving) l.speed = 0.0;
                  if (l.kind == LoadKind::StaticPoint) l.time = 0.0;
              });
    addName(form, tr("Wire"), QStringLiteral("load.wire"), p + "/wire", allWireNames,
            [load](const Model& m) { return load(m).wire; },
            [loadRef](Model& m, const std::string& v) { loadRef(m).wire = v; });
    addDouble(form, tr("Position x (start)"), QStringLiteral("load.x"), p + "/x_m", QStringLiteral("m"), -kBig, kBig,
              3, [load](const Model& m) { return load(m).x; }, [loadRef](Model& m, double v) { loadRef(m).x = v; });
    addDouble(form, tr("Vertical force (up +)"), QStringLiteral("load.force"), p + "/force_N", QStringLiteral("N"),
              -kBig, kBig, 2, [load](const Model& m) { return load(m).force; },
              [loadRef](Model& m, double v) { loadRef(m).force = v; });
    addDouble(form, tr("Lateral force"), QStringLiteral("load.lateralForce"), p + "/lateral_force_N",
              QStringLiteral("N"), -kBig, kBig, 2, [load](const Model& m) { return load(m).lateralForce; },
              [loadRef](Model& m, double v) { loadRef(m).lateralForce = v; });
    addDouble(form, tr("Impulse (up +)"), QStringLiteral("load.impulse"), p + "/impulse_Ns", QStringLiteral("N s"),
              -kBig, kBig, 4, [load](const Model& m) { return load(m).impulse; },
              [loadRef](Model& m, double v) { loadRef(m).impulse = v; });
    addDouble(form, tr("Speed"), QStringLiteral("load.speed"), p + "/speed_m_per_s", QStringLiteral("m/s"), -kBig,
              kBig, 3, [load](const Model& m) { return load(m).speed; },
              [loadRef](Model& m, double v) { loadRef(m).speed = v; });
    addDouble(form, tr("Time"), QStringLiteral("load.time"), p + "/time_s", QStringLiteral("s"), -kBig, kBig, 4,
              [load](const Model& m) { return load(m).time; }, [loadRef](Model& m, double v) { loadRef(m).time = v; });
}

void EditorPanel::buildProbe(QFormLayout* form) {
    const int i = m_ref.index;
    const QString p = QStringLiteral("/probes/%1").arg(i);
    form->addRow(heading(tr("Probe")));
    addText(form, tr("Name"), QStringLiteral("probe.name"), p + "/name", [i](const Model& m) { return m.probes[i].name; },
            [i](Model& m, const std::string& v) { m.probes[i].name = v; });
    addName(form, tr("Wire"), QStringLiteral("probe.wire"), p + "/wire", allWireNames,
            [i](const Model& m) { return m.probes[i].wire; },
            [i](Model& m, const std::string& v) { m.probes[i].wire = v; });
    addDouble(form, tr("Position x"), QStringLiteral("probe.x"), p + "/x_m", QStringLiteral("m"), -kBig, kBig, 3,
              [i](const Model& m) { return m.probes[i].x; }, [i](Model& m, double v) { m.probes[i].x = v; });
}

void EditorPanel::buildDamping(QFormLayout* form) {
    form->addRow(heading(tr("Damping")));
    addChoice(form, tr("Model"), QStringLiteral("damping.model"), QStringLiteral("/damping/model"),
              {tr("none"), tr("Rayleigh"), tr("viscous (per wire)")},
              [](const Model& m) { return static_cast<int>(m.damping.model); },
              [](Model& m, int v) {
                  m.damping.model = static_cast<DampingModel>(v);
                  if (m.damping.model == DampingModel::Rayleigh) {
                      if (m.damping.alpha == 0.0 && m.damping.beta == 0.0) {
                          m.damping.alpha = 1.25e-2; // EN 50318
                          m.damping.beta = 1e-4;
                      }
                  } else {
                      m.damping.alpha = 0.0;
                      m.damping.beta = 0.0;
                  }
              });
    addDouble(form, tr("Rayleigh alpha (mass)"), QStringLiteral("damping.alpha"), QStringLiteral("/damping/alpha_per_s"),
              QStringLiteral("1/s"), -kBig, kBig, 6, [](const Model& m) { return m.damping.alpha; },
              [](Model& m, double v) { m.damping.alpha = v; });
    addDouble(form, tr("Rayleigh beta (stiffness)"), QStringLiteral("damping.beta"), QStringLiteral("/damping/beta_s"),
              QStringLiteral("s"), -kBig, kBig, 7, [](const Model& m) { return m.damping.beta; },
              [](Model& m, double v) { m.damping.beta = v; });
    form->addRow(new QLabel(tr("Viscous damping uses each wire's rate 2D/m (wire editor).")));
}

void EditorPanel::buildDiscretization(QFormLayout* form) {
    form->addRow(heading(tr("Discretization")));
    addDouble(form, tr("Maximum element length"), QStringLiteral("discretization.maxElementLength"),
              QStringLiteral("/discretization/max_element_length_m"), QStringLiteral("m"), -kBig, kBig, 4,
              [](const Model& m) { return m.discretization.maxElementLength; },
              [](Model& m, double v) { m.discretization.maxElementLength = v; });
    addChoice(form, tr("Mass matrix"), QStringLiteral("discretization.mass"),
              QStringLiteral("/discretization/mass_matrix"), {tr("consistent"), tr("lumped")},
              [](const Model& m) { return static_cast<int>(m.discretization.mass); },
              [](Model& m, int v) { m.discretization.mass = static_cast<MassMatrix>(v); });
}

void EditorPanel::buildStatics(QFormLayout* form) {
    const QString p = QStringLiteral("/statics");
    form->addRow(heading(tr("Statics")));
    addChoice(form, tr("Method"), QStringLiteral("statics.method"), p + "/method",
              {tr("Newton (line search)"), tr("fixed point")},
              [](const Model& m) { return static_cast<int>(m.statics.method); },
              [](Model& m, int v) { m.statics.method = static_cast<StaticMethod>(v); });
    addDouble(form, tr("Relaxation"), QStringLiteral("statics.relaxation"), p + "/relaxation", QString(), -kBig, kBig,
              3, [](const Model& m) { return m.statics.relaxation; }, [](Model& m, double v) { m.statics.relaxation = v; });
    addDouble(form, tr("Residual tolerance"), QStringLiteral("statics.tolerance"), p + "/tolerance_N",
              QStringLiteral("N"), -kBig, kBig, 9, [](const Model& m) { return m.statics.tolerance; },
              [](Model& m, double v) { m.statics.tolerance = v; });
    addInt(form, tr("Maximum iterations"), QStringLiteral("statics.maxIterations"), p + "/max_iterations", -1000000,
           1000000, [](const Model& m) { return m.statics.maxIterations; },
           [](Model& m, int v) { m.statics.maxIterations = v; });
    addBool(form, tr("Form-finding of dropper lengths"), QStringLiteral("statics.formFinding"), p + "/form_finding",
            [](const Model& m) { return m.statics.formFinding; }, [](Model& m, bool v) { m.statics.formFinding = v; });
    addDouble(form, tr("Height tolerance"), QStringLiteral("statics.heightTolerance"), p + "/height_tolerance_m",
              QStringLiteral("m"), -kBig, kBig, 8, [](const Model& m) { return m.statics.heightTolerance; },
              [](Model& m, double v) { m.statics.heightTolerance = v; });
    addInt(form, tr("Maximum form iterations"), QStringLiteral("statics.maxFormIterations"),
           p + "/max_form_iterations", -1000000, 1000000, [](const Model& m) { return m.statics.maxFormIterations; },
           [](Model& m, int v) { m.statics.maxFormIterations = v; });
}

namespace {

enum IntegratorChoice { Trapezoidal, NewmarkDissipative, GeneralizedAlpha01, NewmarkCustom, GeneralizedAlphaCustom };

int integratorChoice(const IntegratorSpec& spec) {
    if (spec.name == "trapezoidal") return Trapezoidal;
    if (spec.name == "newmark-0.3025-0.6" || spec.name == "newmark-dissipative") return NewmarkDissipative;
    if (spec.name == "generalized-alpha-0.1") return GeneralizedAlpha01;
    return spec.rhoInf ? GeneralizedAlphaCustom : NewmarkCustom;
}

} // namespace

void EditorPanel::buildDynamics(QFormLayout* form) {
    const QString p = QStringLiteral("/dynamics");
    form->addRow(heading(tr("Dynamics")));
    addBool(form, tr("Enabled"), QStringLiteral("dynamics.enabled"), p + "/enabled",
            [](const Model& m) { return m.dynamics.enabled; }, [](Model& m, bool v) { m.dynamics.enabled = v; });
    addChoice(form, tr("Integrator"), QStringLiteral("dynamics.integrator"), p + "/integrator",
              {tr("trapezoidal (Newmark 1/4, 1/2)"), tr("Newmark dissipative (0.3025, 0.6)"),
               tr("generalized-alpha, rho_inf 0.1"), tr("Newmark (beta, gamma)"), tr("generalized-alpha (rho_inf)")},
              [](const Model& m) { return integratorChoice(m.dynamics.integrator); },
              [](Model& m, int v) {
                  IntegratorSpec& spec = m.dynamics.integrator;
                  switch (v) {
                  case Trapezoidal: spec = *namedIntegrator("trapezoidal"); break;
                  case NewmarkDissipative: spec = *namedIntegrator("newmark-0.3025-0.6"); break;
                  case GeneralizedAlpha01: spec = *namedIntegrator("generalized-alpha-0.1"); break;
                  case NewmarkCustom: spec = newmarkIntegrator(spec.beta, std::max(spec.gamma, 0.5)); break;
                  default: spec = generalizedAlphaIntegrator(spec.rhoInf.value_or(0.5)); break;
                  }
              });
    addDouble(form, tr("Newmark beta"), QStringLiteral("dynamics.beta"), p + "/integrator/beta", QString(), -kBig,
              kBig, 5, [](const Model& m) { return m.dynamics.integrator.beta; },
              [](Model& m, double v) { m.dynamics.integrator = newmarkIntegrator(v, m.dynamics.integrator.gamma); });
    addDouble(form, tr("Newmark gamma"), QStringLiteral("dynamics.gamma"), p + "/integrator/gamma", QString(), -kBig,
              kBig, 5, [](const Model& m) { return m.dynamics.integrator.gamma; },
              [](Model& m, double v) { m.dynamics.integrator = newmarkIntegrator(m.dynamics.integrator.beta, v); });
    addDouble(form, tr("Generalized-alpha rho_inf"), QStringLiteral("dynamics.rhoInf"), p + "/integrator/rho_inf",
              QString(), -kBig, kBig, 4, [](const Model& m) { return m.dynamics.integrator.rhoInf.value_or(0.1); },
              [](Model& m, double v) { m.dynamics.integrator = generalizedAlphaIntegrator(v); });
    addChoice(form, tr("Time step from"), QStringLiteral("dynamics.stepMode"), p + "/time_step_s",
              {tr("time step"), tr("Courant number")},
              [](const Model& m) { return m.dynamics.timeStep ? 0 : 1; },
              [](Model& m, int v) {
                  if (v == 0) {
                      m.dynamics.timeStep = 1e-3;
                      m.dynamics.courant.reset();
                  } else {
                      m.dynamics.timeStep.reset();
                      m.dynamics.courant = 0.5;
                  }
              });
    addDouble(form, tr("Time step"), QStringLiteral("dynamics.timeStep"), p + "/time_step_s", QStringLiteral("s"),
              -kBig, kBig, 6, [](const Model& m) { return m.dynamics.timeStep.value_or(0.0); },
              [](Model& m, double v) {
                  m.dynamics.timeStep = v;
                  m.dynamics.courant.reset();
              });
    addDouble(form, tr("Courant number"), QStringLiteral("dynamics.courant"), p + "/courant", QString(), -kBig, kBig, 4,
              [](const Model& m) { return m.dynamics.courant.value_or(m.dynamics.timeStep ? 0.0 : 0.5); },
              [](Model& m, double v) {
                  m.dynamics.courant = v;
                  m.dynamics.timeStep.reset();
              });
    addDouble(form, tr("Duration"), QStringLiteral("dynamics.duration"), p + "/duration_s", QStringLiteral("s"), -kBig,
              kBig, 4, [](const Model& m) { return m.dynamics.duration; },
              [](Model& m, double v) { m.dynamics.duration = v; });
    addDouble(form, tr("Output rate"), QStringLiteral("dynamics.outputRate"), p + "/output_rate_Hz",
              QStringLiteral("Hz"), -kBig, kBig, 2, [](const Model& m) { return m.dynamics.outputRate; },
              [](Model& m, double v) { m.dynamics.outputRate = v; });
    addDouble(form, tr("Animation frame rate"), QStringLiteral("dynamics.frameRate"), p + "/frame_rate_Hz",
              QStringLiteral("Hz"), -kBig, kBig, 2, [](const Model& m) { return m.dynamics.frameRate; },
              [](Model& m, double v) { m.dynamics.frameRate = v; });
    addChoice(form, tr("Plane"), QStringLiteral("dynamics.plane"), p + "/plane",
              {tr("3D"), tr("vertical (x-z) only")}, [](const Model& m) { return static_cast<int>(m.dynamics.plane); },
              [](Model& m, int v) { m.dynamics.plane = static_cast<Plane>(v); });
    addChoice(form, tr("Formulation"), QStringLiteral("dynamics.formulation"), p + "/formulation",
              {tr("full (x, y, z)"), tr("transverse only")},
              [](const Model& m) { return static_cast<int>(m.dynamics.formulation); },
              [](Model& m, int v) { m.dynamics.formulation = static_cast<Formulation>(v); });
    addBool(form, tr("Slack droppers"), QStringLiteral("dynamics.dropperSlack"), p + "/dropper_slack",
            [](const Model& m) { return m.dynamics.dropperSlack; },
            [](Model& m, bool v) { m.dynamics.dropperSlack = v; });
    addInt(form, tr("Maximum slack iterations"), QStringLiteral("dynamics.maxSlackIterations"),
           p + "/max_slack_iterations", -1000000, 1000000,
           [](const Model& m) { return m.dynamics.maxSlackIterations; },
           [](Model& m, int v) { m.dynamics.maxSlackIterations = v; });
    // Only the fields of the chosen integrator and time step mode are enabled.
    m_bindings.push_back({m_form, QString(), [this] {
                              const Model& m = m_document->model();
                              const int choice = integratorChoice(m.dynamics.integrator);
                              auto enable = [this](const char* name, bool on) {
                                  if (auto* w = m_form->findChild<QWidget*>(QLatin1String(name))) {
                                      w->setEnabled(on);
                                  }
                              };
                              enable("dynamics.beta", choice == NewmarkCustom);
                              enable("dynamics.gamma", choice == NewmarkCustom);
                              enable("dynamics.rhoInf", choice == GeneralizedAlphaCustom);
                              enable("dynamics.timeStep", m.dynamics.timeStep.has_value());
                              enable("dynamics.courant", !m.dynamics.timeStep.has_value());
                          }});
}

void EditorPanel::buildSnapshots(QFormLayout* form) {
    form->addRow(heading(tr("Snapshots")));
    addList(form, tr("Times"), QStringLiteral("snapshots.times"), QStringLiteral("/snapshots/times_s"),
            QStringLiteral("s"), [](const Model& m) { return m.snapshots.times; },
            [](Model& m, const std::vector<double>& v) { m.snapshots.times = v; });
    auto* wires = new QLineEdit;
    wires->setObjectName(QStringLiteral("snapshots.wires"));
    wires->setPlaceholderText(tr("all wires"));
    form->addRow(tr("Wires (comma-separated)"), wires);
    connect(wires, &QLineEdit::editingFinished, this, [this, wires] {
        std::vector<std::string> names;
        for (const QString& name : wires->text().split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            names.push_back(name.trimmed().toStdString());
        }
        if (names != m_document->model().snapshots.wires) {
            apply(tr("Change snapshot wires"), [names](Model& m) { m.snapshots.wires = names; });
        }
    });
    m_bindings.push_back({wires, QStringLiteral("/snapshots/wires"), [this, wires] {
                              QStringList names;
                              for (const std::string& name : m_document->model().snapshots.wires) {
                                  names << qs(name);
                              }
                              wires->setText(names.join(QStringLiteral(", ")));
                          }});
}

void EditorPanel::buildPantographModel(QFormLayout* form) {
    const int i = m_ref.index;
    const QString p = QStringLiteral("/pantograph_models/%1").arg(i);
    auto get = [i](const Model& m) -> const PantographModel& { return m.pantographModels[i]; };
    auto access = [i](Model& m) -> PantographModel& { return m.pantographModels[i]; };
    form->addRow(heading(tr("Pantograph model")));
    addText(form, tr("Name"), QStringLiteral("pantographModel.name"), p + "/name",
            [get](const Model& m) { return get(m).name; },
            [i](Model& m, const std::string& v) {
                // the train's pantographs follow the rename
                for (PantographSpec& pantograph : m.train.pantographs) {
                    if (pantograph.model == m.pantographModels[i].name) {
                        pantograph.model = v;
                    }
                }
                m.pantographModels[i].name = v;
            });
    addDouble(form, tr("Static force F0 (up)"), QStringLiteral("pantographModel.staticForce"), p + "/static_force_N",
              QStringLiteral("N"), -kBig, kBig, 2, [get](const Model& m) { return get(m).staticForce; },
              [access](Model& m, double v) { access(m).staticForce = v; });
    addDouble(form, tr("Contact stiffness"), QStringLiteral("pantographModel.contactStiffness"),
              p + "/contact_stiffness_N_per_m", QStringLiteral("N/m"), -kBig, kBig, 1,
              [get](const Model& m) { return get(m).contactStiffness; },
              [access](Model& m, double v) { access(m).contactStiffness = v; });
    addDouble(form, tr("Head half-width"), QStringLiteral("pantographModel.headHalfWidth"), p + "/head_half_width_m",
              QStringLiteral("m"), -kBig, kBig, 3, [get](const Model& m) { return get(m).headHalfWidth; },
              [access](Model& m, double v) { access(m).headHalfWidth = v; });
    addDouble(form, tr("Friction smoothing"), QStringLiteral("pantographModel.frictionSmoothing"),
              p + "/friction_smoothing_m_per_s", QStringLiteral("m/s"), -kBig, kBig, 4,
              [get](const Model& m) { return get(m).frictionSmoothing; },
              [access](Model& m, double v) { access(m).frictionSmoothing = v; });
    addTable(form, tr("Stages (first = head, last = frame on the roof)"), QStringLiteral("pantographModel.stages"),
             p + "/stages",
             {tr("m [kg]\tmass"), tr("k [N/m]\tstiffness to the next stage down"),
              tr("c [N s/m]\tviscous damping to the next stage down"), tr("Ff [N]\tdry friction force"),
              tr("cL [N s²/m²]\taerodynamic lift coefficient, F = cL v²")},
             {10.0, 5000.0, 10.0, 0.0, 0.0}, 1,
             [get](const Model& m) {
                 Rows rows;
                 for (const PantographStage& stage : get(m).stages) {
                     rows.push_back({stage.mass, stage.stiffness, stage.damping, stage.friction, stage.liftCoefficient});
                 }
                 return rows;
             },
             [access](Model& m, const Rows& rows) {
                 std::vector<PantographStage> stages;
                 for (const std::vector<double>& row : rows) {
                     stages.push_back({row[0], row[1], row[2], row[3], row[4]});
                 }
                 access(m).stages = stages;
             });
    addTable(form, tr("Aerodynamic lift on the head (linear in speed)"), QStringLiteral("pantographModel.liftTable"),
             p + "/lift_table", {tr("speed [km/h]"), tr("force [N]")}, {0.0, 0.0}, 0,
             [get](const Model& m) {
                 Rows rows;
                 for (const LiftTablePoint& point : get(m).liftTable) {
                     rows.push_back({point.speed * 3.6, point.force});
                 }
                 return rows;
             },
             [access](Model& m, const Rows& rows) {
                 std::vector<LiftTablePoint> table;
                 for (const std::vector<double>& row : rows) {
                     table.push_back({row[0] / 3.6, row[1]});
                 }
                 access(m).liftTable = table;
             });
}

void EditorPanel::buildTrain(QFormLayout* form) {
    const QString p = QStringLiteral("/train");
    form->addRow(heading(tr("Train")));
    addDouble(form, tr("Speed"), QStringLiteral("train.speed"), p + "/speed_km_h", QStringLiteral("km/h"), -kBig, kBig,
              2, [](const Model& m) { return m.train.speed * 3.6; }, [](Model& m, double v) { m.train.speed = v / 3.6; });
    addDouble(form, tr("Start of the reference"), QStringLiteral("train.start"), p + "/start_m", QStringLiteral("m"),
              -kBig, kBig, 3, [](const Model& m) { return m.train.start; }, [](Model& m, double v) { m.train.start = v; });
    auto* note = new QLabel(tr("Pantographs: add them with Add on the Train item; offsets are relative to the "
                               "train reference (the leading pantograph usually at 0, the others behind, "
                               "negative)."));
    note->setWordWrap(true);
    form->addRow(note);
    // a read-only list of the pantographs
    auto* list = new QLabel;
    list->setObjectName(QStringLiteral("train.pantographs"));
    list->setWordWrap(true);
    form->addRow(tr("Pantographs"), list);
    m_bindings.push_back({list, p + "/pantographs", [this, list] {
                              QStringList lines;
                              for (const PantographSpec& s : m_document->model().train.pantographs) {
                                  lines << tr("%1: %2 at %3 m").arg(qs(s.name), qs(s.model)).arg(s.offset);
                              }
                              list->setText(lines.isEmpty() ? tr("none (no train)") : lines.join('\n'));
                          }});
}

void EditorPanel::buildPantograph(QFormLayout* form) {
    const int i = m_ref.index;
    const QString p = QStringLiteral("/train/pantographs/%1").arg(i);
    form->addRow(heading(tr("Pantograph")));
    addText(form, tr("Name"), QStringLiteral("pantograph.name"), p + "/name",
            [i](const Model& m) { return m.train.pantographs[i].name; },
            [i](Model& m, const std::string& v) { m.train.pantographs[i].name = v; });
    addName(form, tr("Model"), QStringLiteral("pantograph.model"), p + "/model",
            [](const Model& m) {
                QStringList names;
                for (const PantographModel& model : m.pantographModels) {
                    names << qs(model.name);
                }
                return names;
            },
            [i](const Model& m) { return m.train.pantographs[i].model; },
            [i](Model& m, const std::string& v) { m.train.pantographs[i].model = v; });
    addDouble(form, tr("Offset from the train reference"), QStringLiteral("pantograph.offset"), p + "/offset_m",
              QStringLiteral("m"), -kBig, kBig, 3, [i](const Model& m) { return m.train.pantographs[i].offset; },
              [i](Model& m, double v) { m.train.pantographs[i].offset = v; });
}

void EditorPanel::buildAnalysis(QFormLayout* form) {
    const QString p = QStringLiteral("/analysis");
    form->addRow(heading(tr("Contact-force analysis")));
    addBool(form, tr("Limit to a section of the track"), QStringLiteral("analysis.limited"), p + "/from_m",
            [](const Model& m) { return m.analysis.from.has_value() || m.analysis.to.has_value(); },
            [](Model& m, bool v) {
                if (!v) {
                    m.analysis.from.reset();
                    m.analysis.to.reset();
                    return;
                }
                // default: the middle third of the line
                double x0 = 0.0, x1 = 100.0;
                if (!m.sections.empty()) {
                    x0 = m.sections.front().start;
                    x1 = x0;
                    for (const SectionSpec& section : m.sections) {
                        double end = section.start;
                        for (double length : section.spanLengths) {
                            end += length;
                        }
                        x0 = std::min(x0, section.start);
                        x1 = std::max(x1, end);
                    }
                }
                m.analysis.from = x0 + (x1 - x0) / 3.0;
                m.analysis.to = x0 + 2.0 * (x1 - x0) / 3.0;
            });
    addDouble(form, tr("From"), QStringLiteral("analysis.from"), p + "/from_m", QStringLiteral("m"), -kBig, kBig, 3,
              [](const Model& m) { return m.analysis.from.value_or(0.0); },
              [](Model& m, double v) { m.analysis.from = v; });
    addDouble(form, tr("To"), QStringLiteral("analysis.to"), p + "/to_m", QStringLiteral("m"), -kBig, kBig, 3,
              [](const Model& m) { return m.analysis.to.value_or(0.0); }, [](Model& m, double v) { m.analysis.to = v; });
    addDouble(form, tr("Sample rate"), QStringLiteral("analysis.sampleRate"), p + "/sample_rate_Hz",
              QStringLiteral("Hz"), -kBig, kBig, 2, [](const Model& m) { return m.analysis.sampleRate; },
              [](Model& m, double v) { m.analysis.sampleRate = v; });
    addDouble(form, tr("Histogram bin"), QStringLiteral("analysis.histogramBin"), p + "/histogram_bin_N",
              QStringLiteral("N"), -kBig, kBig, 3, [](const Model& m) { return m.analysis.histogramBin; },
              [](Model& m, double v) { m.analysis.histogramBin = v; });
    addTable(form, tr("Filters (low 0 = low-pass; the first is the assessed one)"), QStringLiteral("analysis.filters"),
             p + "/filters", {tr("low [Hz]"), tr("high [Hz]")}, {0.0, 20.0}, 0,
             [](const Model& m) {
                 Rows rows;
                 for (const FilterSpec& filter : m.analysis.filters) {
                     rows.push_back({filter.low, filter.high});
                 }
                 return rows;
             },
             [](Model& m, const Rows& rows) {
                 std::vector<FilterSpec> filters;
                 for (const std::vector<double>& row : rows) {
                     filters.push_back({row[0], row[1]});
                 }
                 m.analysis.filters = filters;
             });
    m_bindings.push_back({m_form, QString(), [this] {
                              const Model& m = m_document->model();
                              const bool limited = m.analysis.from.has_value() || m.analysis.to.has_value();
                              for (const char* name : {"analysis.from", "analysis.to"}) {
                                  if (auto* w = m_form->findChild<QWidget*>(QLatin1String(name))) {
                                      w->setEnabled(limited);
                                  }
                              }
                          }});
}

} // namespace catenary::ui
