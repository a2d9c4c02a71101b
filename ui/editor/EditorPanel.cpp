#include "EditorPanel.h"

#include "EditorPageHelpers.h"
#include "ModelDocument.h"

#include "io/FieldInfo.h"
#include "util/Units.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QAbstractTextDocumentLayout>
#include <QEvent>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QTextDocument>
#include <QPushButton>
#include <QSpinBox>
#include <QTableWidget>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

namespace {

using editor::qs;

constexpr double kBig = 1.0e12;   // spin boxes need finite limits: an unbounded end stops here
constexpr double kBigInt = 1.0e6; // the same for integer keys

// The limits of a number field are those of the file validator (io/FieldInfo.h), so that the
// editor neither refuses a valid value nor accepts one the file would refuse.
struct FieldLimits {
    double minimum = -kBig;
    double maximum = kBig;
    QString unit;
};

FieldLimits fieldLimits(const QString& path) {
    FieldLimits limits;
    if (const FieldInfo* info = fieldInfo(path.toStdString())) {
        limits.minimum = std::max(info->minimum, -kBig);
        limits.maximum = std::min(info->maximum, kBig);
        limits.unit = qs(info->unit);
    }
    return limits;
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
    case ItemRef::GeometryDeviations: buildGeometryDeviations(form); break;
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
                            int decimals, std::function<double(const Model&)> get,
                            std::function<void(Model&, double)> set) {
    const FieldLimits limits = fieldLimits(path);
    const QString& suffix = limits.unit;
    auto* spin = new QDoubleSpinBox;
    spin->setObjectName(key);
    spin->setRange(limits.minimum, limits.maximum);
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
                         std::function<int(const Model&)> get, std::function<void(Model&, int)> set) {
    const FieldLimits limits = fieldLimits(path);
    auto* spin = new QSpinBox;
    spin->setObjectName(key);
    // a finite bound of the format is kept (the seed's 2^31 - 1), an open end stops at kBigInt
    const double maximum = limits.maximum < kBig ? limits.maximum : kBigInt;
    spin->setRange(static_cast<int>(std::max(limits.minimum, -kBigInt)), static_cast<int>(maximum));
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

namespace {

// Calls `done` when the watched widget loses the focus (a multi-line field has no editingFinished).
class FocusOutWatcher : public QObject {
public:
    FocusOutWatcher(QObject* parent, std::function<void()> done) : QObject(parent), m_done(std::move(done)) {}
    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::FocusOut) {
            m_done();
        }
        return QObject::eventFilter(watched, event);
    }

private:
    std::function<void()> m_done;
};

// A list field wraps its values, so it needs no more width than a short number field.
class ListEdit : public QPlainTextEdit {
public:
    QSize sizeHint() const override { return {120, QPlainTextEdit::sizeHint().height()}; }
    QSize minimumSizeHint() const override { return {80, QPlainTextEdit::minimumSizeHint().height()}; }
};

// The height of a list field: every line of its wrapped text, at least two and at most eight.
void fitListHeight(QPlainTextEdit* edit) {
    const int lines = std::clamp(static_cast<int>(edit->document()->size().height()), 2, 8);
    const QMargins m = edit->contentsMargins();
    edit->setFixedHeight(lines * edit->fontMetrics().lineSpacing() +
                         static_cast<int>(2.0 * edit->document()->documentMargin()) + m.top() + m.bottom() + 2);
}

} // namespace

// A list of numbers in a field of several lines that wraps, so that every value shows (a dropper
// pattern's ten positions are read without scrolling).
void EditorPanel::addList(QFormLayout* form, const QString& label, const QString& key, const QString& path,
                          const QString& unit, std::function<std::vector<double>(const Model&)> get,
                          std::function<void(Model&, const std::vector<double>&)> set) {
    auto* edit = new ListEdit;
    edit->setObjectName(key);
    edit->setPlaceholderText(tr("values separated by commas"));
    edit->setLineWrapMode(QPlainTextEdit::WidgetWidth);
    edit->setTabChangesFocus(true);
    edit->setVerticalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    form->addRow(unit.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit), edit);
    connect(edit->document()->documentLayout(), &QAbstractTextDocumentLayout::documentSizeChanged, edit,
            [edit] { fitListHeight(edit); });
    auto commit = [this, edit, get, set, label] {
        std::vector<double> values;
        if (!parseNumberList(edit->toPlainText(), values)) {
            edit->setStyleSheet(QStringLiteral("background-color: #ffd6d6;"));
            edit->setToolTip(tr("not a list of numbers"));
            return;
        }
        edit->setStyleSheet(QString());
        edit->setToolTip(QString());
        if (values != get(m_document->model())) {
            apply(tr("Change %1").arg(label), [set, values](Model& m) { set(m, values); });
        }
    };
    edit->installEventFilter(new FocusOutWatcher(edit, commit));
    m_bindings.push_back({edit, path, [this, edit, get] {
                              const QString text = formatNumberList(get(m_document->model()));
                              if (edit->toPlainText() != text) {
                                  edit->setPlainText(text);
                              }
                              fitListHeight(edit);
                          }});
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

} // namespace catenary::ui
