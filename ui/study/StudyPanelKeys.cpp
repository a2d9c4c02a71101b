// The Study page's keys: the rows of the keys (any number), the keys offered by the model the
// study runs on (the open one or the study file's), and the loading of a study file.
#include "StudyPanel.h"
#include "StudyPanelParts.h"

#include "ModelDocument.h"
#include "StudyDistributionEditor.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "study/ParameterLabel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpression>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

using namespace studypanel;

std::string studypanel::canonicalOrEmpty(const Model& model) {
    try {
        return serializeModel(model);
    } catch (const std::exception&) {
        return {};
    }
}

namespace {

QString keyTitle(int index, bool random) {
    if (index == 0) {
        return random ? StudyPanel::tr("Key") : StudyPanel::tr("Key (x axis)");
    }
    if (index == 1) {
        return random ? StudyPanel::tr("Second key") : StudyPanel::tr("Second key (one curve per value)");
    }
    return StudyPanel::tr("Key %1").arg(index + 1);
}

} // namespace

QWidget* StudyPanel::createParameterBox(int index) {
    ParameterRow& row = m_rows[static_cast<std::size_t>(index)];
    row.box = new QGroupBox(keyTitle(index, false));
    auto* form = new QFormLayout(row.box);
    row.key = new QComboBox;
    row.key->setObjectName(QStringLiteral("studyKey%1").arg(index + 1));
    row.key->setEditable(true); // a JSON pointer may be typed
    row.key->setInsertPolicy(QComboBox::NoInsert);
    row.key->setMinimumContentsLength(28);
    row.key->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    row.key->setToolTip(tr("A numeric key of the model, or a JSON pointer such as /train/speed_km_h"));
    row.current = new QLabel;
    row.current->setWordWrap(true);
    row.kind = new QComboBox;
    row.kind->addItems({tr("List of values"), tr("Range: from, to, count")});
    row.list = new QLineEdit;
    row.list->setObjectName(QStringLiteral("studyValues%1").arg(index + 1));
    row.list->setPlaceholderText(tr("e.g. 250, 275, 300"));
    row.from = numberBox();
    row.to = numberBox();
    row.count = new QSpinBox;
    row.count->setRange(1, kMaxRangeCount);
    row.count->setValue(5);
    auto* range = new QHBoxLayout;
    range->addWidget(row.from);
    range->addWidget(new QLabel(tr("to")));
    range->addWidget(row.to);
    range->addWidget(new QLabel(tr("count")));
    range->addWidget(row.count);
    form->addRow(tr("Key"), row.key);
    form->addRow(QString(), row.current);
    form->addRow(tr("Values"), row.kind);
    form->addRow(tr("List"), row.list);
    form->addRow(tr("Range"), range);
    row.distribution = new StudyDistributionEditor(index);
    form->addRow(tr("Distribution"), row.distribution);
    connect(row.key, &QComboBox::currentTextChanged, this, [this, index] { updateKeyInfo(index); });
    connect(row.kind, &QComboBox::currentIndexChanged, this, [this, index] { updateKindVisibility(index); });
    updateKindVisibility(index);
    return row.box;
}

int StudyPanel::keyCount() const {
    return m_second->isChecked() ? static_cast<int>(m_rows.size()) : 1;
}

void StudyPanel::setKeyCount(int count) {
    count = std::clamp(count, 1, kMaxKeys);
    m_second->setChecked(count > 1);
    while (static_cast<int>(m_rows.size()) < std::max(2, count)) {
        addKeyRow();
    }
    while (static_cast<int>(m_rows.size()) > std::max(2, count)) {
        removeKeyRow();
    }
}

// Keys 3 and more: a box like the first two, added below the second key.
void StudyPanel::addKeyRow() {
    if (static_cast<int>(m_rows.size()) >= kMaxKeys) {
        return;
    }
    m_second->setChecked(true);
    m_rows.emplace_back();
    const int index = static_cast<int>(m_rows.size()) - 1;
    m_keyLayout->addWidget(createParameterBox(index));
    const std::string canonical = canonicalOrEmpty(studyModel());
    ParameterRow& row = m_rows.back();
    for (const study::NumericKey& k : canonical.empty() ? std::vector<study::NumericKey>{} : study::numericKeys(canonical)) {
        row.key->addItem(QStringLiteral("%1  —  %2").arg(qs(k.label), qs(k.pointer)), qs(k.pointer));
    }
    row.key->setCurrentIndex(-1);
    updateKeyInfo(index);
    m_removeKey->setEnabled(true);
    m_addKey->setEnabled(static_cast<int>(m_rows.size()) < kMaxKeys);
}

void StudyPanel::removeKeyRow() {
    if (m_rows.size() <= 2) {
        return;
    }
    delete m_rows.back().box;
    m_rows.pop_back();
    m_removeKey->setEnabled(m_rows.size() > 2);
    m_addKey->setEnabled(true);
}

const Model& StudyPanel::studyModel() const { return m_studyModel ? *m_studyModel : m_document->model(); }

void StudyPanel::useOpenModel() {
    m_studyModel.reset();
    m_studyModelPath.clear();
    updateKeys();
}

void StudyPanel::updateModelLabel() {
    if (!m_modelLabel) {
        return;
    }
    m_modelLabel->setText(m_studyModel ? tr("Model: %1 (named by the study file)").arg(QFileInfo(m_studyModelPath).fileName())
                                       : tr("Model: the open model"));
    m_modelLabel->setToolTip(m_studyModel ? m_studyModelPath : QString());
    m_useOpenModel->setVisible(m_studyModel != nullptr);
}

void StudyPanel::updateKeys() {
    const std::string canonical = canonicalOrEmpty(studyModel());
    const std::vector<study::NumericKey> keys =
        canonical.empty() ? std::vector<study::NumericKey>{} : study::numericKeys(canonical);
    for (ParameterRow& row : m_rows) {
        const QString text = row.key->currentText();
        const QSignalBlocker block(row.key);
        row.key->clear();
        for (const study::NumericKey& k : keys) {
            row.key->addItem(QStringLiteral("%1  —  %2").arg(qs(k.label), qs(k.pointer)), qs(k.pointer));
        }
        row.key->setCurrentIndex(-1);
        row.key->setEditText(text);
    }
    for (int i = 0; i < static_cast<int>(m_rows.size()); ++i) {
        updateKeyInfo(i);
    }
    m_pantograph->clear();
    for (const PantographSpec& p : studyModel().train.pantographs) {
        m_pantograph->addItem(qs(p.name));
    }
    updateModelLabel();
}

std::string StudyPanel::pointerOf(int index) const {
    const QComboBox* key = m_rows[static_cast<std::size_t>(index)].key;
    const QString text = key->currentText().trimmed();
    const int item = key->findText(text);
    return (item >= 0 ? key->itemData(item).toString() : text).toStdString();
}

void StudyPanel::updateKeyInfo(int index) {
    ParameterRow& row = m_rows[static_cast<std::size_t>(index)];
    const std::string pointer = pointerOf(index);
    if (pointer.empty()) {
        row.current->setText(tr("Choose a key or type a JSON pointer."));
        return;
    }
    const std::optional<double> value = study::numberAt(canonicalOrEmpty(studyModel()), pointer);
    row.current->setText(value ? tr("%1, now %2 in the model").arg(qs(study::parameterLabel(pointer))).arg(*value, 0, 'g', 8)
                               : tr("\"%1\" names no number of the model").arg(qs(pointer)));
    if (value) {
        row.distribution->suggestAround(*value);
    }
}

bool StudyPanel::isRandom() const { return m_mode && m_mode->currentIndex() == RandomMode; }

void StudyPanel::updateKindVisibility(int index) {
    ParameterRow& row = m_rows[static_cast<std::size_t>(index)];
    const bool random = isRandom();
    const bool range = row.kind->currentIndex() == RangeOfValues;
    auto* form = qobject_cast<QFormLayout*>(row.box->layout());
    form->setRowVisible(kKindRow, !random);
    form->setRowVisible(row.list, !random && !range);
    form->setRowVisible(kRangeRow, !random && range);
    form->setRowVisible(kDistributionRow, random);
    qobject_cast<QGroupBox*>(row.box)->setTitle(keyTitle(index, random));
    if (auto* grid = m_samples ? qobject_cast<QFormLayout*>(m_samples->parentWidget()->layout()) : nullptr) {
        grid->setRowVisible(m_samples, random);
        grid->setRowVisible(m_seed, random);
    }
}

std::vector<study::ParameterValue> StudyPanel::valuesOf(int index) const {
    const ParameterRow& row = m_rows[static_cast<std::size_t>(index)];
    const QString which = tr("key %1").arg(index + 1);
    std::vector<study::ParameterValue> values;
    if (row.kind->currentIndex() == RangeOfValues) {
        const double from = row.from->value(), to = row.to->value();
        const int count = row.count->value();
        for (int i = 0; i < count; ++i) {
            values.push_back(numberValue(count == 1 ? from : from + (to - from) * i / (count - 1)));
        }
        return values;
    }
    const QStringList parts =
        row.list->text().split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
    if (parts.isEmpty()) {
        throw Error(tr("%1: no values (give a list such as 250, 275, 300 or a range)").arg(which).toStdString());
    }
    for (const QString& part : parts) {
        bool ok = false;
        const double v = part.toDouble(&ok);
        if (!ok || !std::isfinite(v)) {
            throw Error(tr("%1: '%2' is not a number").arg(which, part).toStdString());
        }
        values.push_back(numberValue(v));
    }
    return values;
}

void StudyPanel::setParameter(int index, const QString& pointer, const std::vector<double>& values) {
    if (index >= 1) {
        setKeyCount(std::max(keyCount(), index + 1));
    }
    ParameterRow& row = m_rows[static_cast<std::size_t>(index)];
    const int item = row.key->findData(pointer);
    if (item >= 0) {
        row.key->setCurrentIndex(item);
    } else {
        row.key->setEditText(pointer);
    }
    QStringList texts;
    for (double v : values) {
        texts << QString::number(v, 'g', 12);
    }
    row.list->setText(texts.join(QStringLiteral(", ")));
    row.kind->setCurrentIndex(ListOfValues);
    updateKeyInfo(index);
}

void StudyPanel::setParameterRange(int index, const QString& pointer, double from, double to, int count) {
    setParameter(index, pointer, {});
    ParameterRow& row = m_rows[static_cast<std::size_t>(index)];
    row.from->setValue(from);
    row.to->setValue(to);
    row.count->setValue(count);
    row.kind->setCurrentIndex(RangeOfValues);
}

void StudyPanel::setSecondParameterEnabled(bool on) { m_second->setChecked(on); }

// The model a study file names (the path already resolved against the file's folder), or null
// with the reason in `why`.
static std::shared_ptr<const Model> studyFileModel(const std::filesystem::path& model, QString* why) {
    if (model.empty()) {
        return nullptr;
    }
    try {
        return std::make_shared<const Model>(loadModel(model));
    } catch (const std::exception& e) {
        *why = QString::fromUtf8(e.what());
        return nullptr;
    }
}

bool StudyPanel::loadStudyFile(const QString& path) {
    study::StudySpec spec;
    try {
        spec = study::loadStudy(path.toStdString());
        for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
            for (const study::ParameterValue& v : spec.parameters[p].values) {
                if (!v.number) {
                    throw Error("/parameters/" + std::to_string(p) + ": the value " + v.json +
                                " is not a number; this page studies numeric keys");
                }
            }
        }
        if (static_cast<int>(spec.parameters.size()) > kMaxKeys) {
            throw Error("the study has " + std::to_string(spec.parameters.size()) + " parameters; this page shows up to " +
                        std::to_string(kMaxKeys) + " (run it with catenary-cli sweep)");
        }
        if (spec.mode == study::StudyMode::Random && spec.seed > static_cast<std::uint64_t>(std::numeric_limits<int>::max())) {
            throw Error(tr("the seed %1 is beyond what this page takes (%2); run the study with catenary-cli sweep")
                            .arg(spec.seed).arg(std::numeric_limits<int>::max()).toStdString());
        }
    } catch (const std::exception& e) {
        reportError(QString::fromUtf8(e.what()));
        return false;
    }
    // the study runs on the open model when every key is a number of it, else on the model the
    // file names (e.g. the seed of its geometry deviations, which the open model may not have)
    const auto hasEveryKey = [&spec](const Model& model) {
        const std::string canonical = canonicalOrEmpty(model);
        return std::all_of(spec.parameters.begin(), spec.parameters.end(), [&](const study::ParameterSpec& p) {
            return study::numberAt(canonical, p.path).has_value();
        });
    };
    QString why;
    m_studyModel.reset();
    m_studyModelPath.clear();
    if (!hasEveryKey(m_document->model())) {
        m_studyModel = studyFileModel(spec.model, &why);
        if (m_studyModel) {
            m_studyModelPath = QDir::cleanPath(QString::fromStdString(spec.model.string()));
        }
    }
    updateKeys();
    setKeyCount(static_cast<int>(spec.parameters.size()));
    if (spec.mode == study::StudyMode::Random) {
        for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
            setParameter(static_cast<int>(p), qs(spec.parameters[p].path), {});
            m_rows[p].distribution->setDistribution(*spec.parameters[p].distribution);
        }
        setRandom(static_cast<int>(spec.samples), static_cast<int>(spec.seed));
    } else {
        for (std::size_t p = 0; p < spec.parameters.size(); ++p) {
            std::vector<double> values;
            for (const study::ParameterValue& v : spec.parameters[p].values) {
                values.push_back(*v.number);
            }
            setParameter(static_cast<int>(p), qs(spec.parameters[p].path), values);
        }
        setZip(spec.mode == study::StudyMode::Zip);
        setHistogram(false);
    }
    const QString name = QFileInfo(path).fileName();
    m_status->setText(m_studyModel ? tr("%1 loaded: %n key(s), on its model %2 (the open model lacks a key).", nullptr,
                                        keyCount()).arg(name, QFileInfo(m_studyModelPath).fileName())
                      : why.isEmpty() ? tr("Keys of %1 loaded; the study runs on the open model.").arg(name)
                                      : tr("Keys of %1 loaded; its model could not be read (%2), the study runs on the "
                                           "open model.").arg(name, why));
    m_error.clear();
    return true;
}

} // namespace catenary::ui
