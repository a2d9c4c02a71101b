#include "DesignCriteriaPanel.h"

#include "ModelDocument.h"

#include "post/ContactAnalysis.h"
#include "run/Job.h"
#include "io/ModelError.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>

static void initCatenaryCriteriaResources() { Q_INIT_RESOURCE(catenary); }

namespace catenary::ui {

namespace {

QString qs(const std::string& text) { return QString::fromStdString(text); }
QString qs(std::string_view text) { return QString::fromUtf8(text.data(), static_cast<qsizetype>(text.size())); }

// A value with the precision of its quantity: forces in N with one decimal, speeds in km/h
// with one, lengths in m with three, shares in % with three.
QString formatValue(double value, const std::string& unit) {
    if (!std::isfinite(value)) {
        return QStringLiteral("–");
    }
    if (unit == "m") { // uplifts and their allowance in mm, as everywhere else
        return QStringLiteral("%1 mm").arg(1000.0 * value, 0, 'f', 1);
    }
    const int decimals = unit == "%" ? 3 : 1;
    return QStringLiteral("%1 %2").arg(value, 0, 'f', decimals).arg(qs(unit));
}

// The notation of the rest of the application: σ, ≤, ≥, Fm − 3σ.
QString notation(QString text) {
    return text.replace(QStringLiteral(" - 3 sigma"), QStringLiteral(" − 3σ"))
        .replace(QStringLiteral("sigma"), QStringLiteral("σ"))
        .replace(QStringLiteral("<="), QStringLiteral("≤"))
        .replace(QStringLiteral(">="), QStringLiteral("≥"));
}

QColor verdictColour(post::Verdict v, bool foreground) {
    switch (v) {
    case post::Verdict::Passed: return foreground ? QColor(0x10, 0x60, 0x10) : QColor(0xc8, 0xf0, 0xc8);
    case post::Verdict::Failed: return foreground ? QColor(0x90, 0x10, 0x10) : QColor(0xff, 0xc8, 0xc8);
    case post::Verdict::NotAssessed: break;
    }
    return foreground ? QColor(0x50, 0x50, 0x50) : QColor(0xee, 0xee, 0xee);
}

} // namespace

post::CriteriaSpec loadCriteriaFile(const QString& path) {
    if (!path.isEmpty()) {
        return post::loadCriteria(path.toStdString());
    }
    initCatenaryCriteriaResources();
    QFile file(QStringLiteral(":/criteria/en50367-design.json"));
    if (!file.open(QIODevice::ReadOnly)) {
        throw Error("the bundled design criteria are missing from the application's resources");
    }
    return post::parseCriteria(file.readAll().toStdString());
}

DesignCriteriaPanel::DesignCriteriaPanel(ModelDocument* document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("designCriteriaPanel"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    m_fileEdit = new QLineEdit;
    m_fileEdit->setObjectName(QStringLiteral("criteriaFile"));
    m_fileEdit->setReadOnly(true);
    auto* choose = new QPushButton(tr("Criteria file…"));
    auto* bundled = new QPushButton(tr("Bundled"));
    bundled->setToolTip(tr("The bundled EN 50367 / EN 50119 design criteria (public secondary sources)"));
    bar->addWidget(new QLabel(tr("Criteria")));
    bar->addWidget(m_fileEdit, 1);
    bar->addWidget(choose);
    bar->addWidget(bundled);
    layout->addLayout(bar);

    auto* inputs = new QHBoxLayout;
    m_supply = new QComboBox;
    m_supply->setObjectName(QStringLiteral("criteriaSupply"));
    m_supply->addItem(tr("AC"), QStringLiteral("ac"));
    m_supply->addItem(tr("DC 3 kV"), QStringLiteral("dc-3kv"));
    m_supply->addItem(tr("DC 1.5 kV"), QStringLiteral("dc-1.5kv"));
    m_variant = new QComboBox;
    m_variant->setObjectName(QStringLiteral("criteriaVariant"));
    m_variant->setToolTip(tr("Where the public limits conflict, the variant to use; none: those criteria are not "
                             "assessed"));
    m_allowance = new QDoubleSpinBox;
    m_allowance->setObjectName(QStringLiteral("upliftAllowance"));
    m_allowance->setRange(0.0, 2.0);
    m_allowance->setDecimals(3);
    m_allowance->setSingleStep(0.01);
    m_allowance->setSuffix(QStringLiteral(" m"));
    m_allowance->setSpecialValueText(tr("not given"));
    m_allowance->setToolTip(tr("The space for the steady-arm uplift of the design (EN 50119 5.10.2)"));
    m_limited = new QCheckBox(tr("uplift limited mechanically"));
    inputs->addWidget(new QLabel(tr("Supply")));
    inputs->addWidget(m_supply);
    inputs->addWidget(new QLabel(tr("Variant")));
    inputs->addWidget(m_variant);
    inputs->addStretch(1);
    layout->addLayout(inputs);
    auto* uplift = new QHBoxLayout;
    uplift->addWidget(new QLabel(tr("Steady-arm uplift space")));
    uplift->addWidget(m_allowance);
    uplift->addWidget(m_limited);
    uplift->addStretch(1);
    layout->addLayout(uplift);

    m_summary = new QLabel;
    m_summary->setObjectName(QStringLiteral("designSummary"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_table = new QTableWidget(0, 7);
    m_table->setObjectName(QStringLiteral("designTable"));
    m_table->setHorizontalHeaderLabels(
        {tr("Criterion"), tr("Subject"), tr("Value"), tr("Limit"), tr("Result"), tr("Confidence"), tr("Source")});
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->setWordWrap(true);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    layout->addWidget(m_table, 1);

    connect(choose, &QPushButton::clicked, this, &DesignCriteriaPanel::chooseFile);
    connect(bundled, &QPushButton::clicked, this, [this] { setCriteriaFile(QString()); });
    connect(m_supply, &QComboBox::currentIndexChanged, this, &DesignCriteriaPanel::updateVariants);
    for (QComboBox* box : {m_variant}) {
        connect(box, &QComboBox::currentIndexChanged, this, [this] {
            if (!m_updating) {
                updateTable();
            }
        });
    }
    connect(m_allowance, &QDoubleSpinBox::valueChanged, this, &DesignCriteriaPanel::updateTable);
    connect(m_limited, &QCheckBox::toggled, this, &DesignCriteriaPanel::updateTable);
    connect(m_document, &ModelDocument::resultsChanged, this, &DesignCriteriaPanel::updateTable);
    connect(m_document, &ModelDocument::modelChanged, this, &DesignCriteriaPanel::updateTable);
    setCriteriaFile(QString());
}

bool DesignCriteriaPanel::setCriteriaFile(const QString& path) {
    try {
        m_criteria = loadCriteriaFile(path);
        m_fileEdit->setText(path.isEmpty() ? tr("bundled: %1").arg(qs(m_criteria.name)) : path);
        m_fileEdit->setCursorPosition(0);
        m_fileEdit->setToolTip(qs(m_criteria.description));
        updateVariants();
        return true;
    } catch (const std::exception& e) {
        m_summary->setText(tr("Cannot read the criteria file %1: %2").arg(path, QString::fromUtf8(e.what())));
        return false;
    }
}

void DesignCriteriaPanel::setSupply(const QString& supply) {
    const int index = m_supply->findData(supply);
    if (index >= 0) {
        m_supply->setCurrentIndex(index);
    }
}

void DesignCriteriaPanel::setUpliftAllowance(double metres) { m_allowance->setValue(metres); }

void DesignCriteriaPanel::chooseFile() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Design criteria file"), QString(), tr("Criteria (*.json)"));
    if (!path.isEmpty()) {
        setCriteriaFile(path);
    }
}

void DesignCriteriaPanel::updateVariants() {
    m_updating = true;
    const QString previous = m_variant->currentData().toString();
    m_variant->clear();
    m_variant->addItem(tr("none chosen"), QString());
    for (const std::string& name : post::variantsOf(m_criteria, m_supply->currentData().toString().toStdString())) {
        m_variant->addItem(qs(name), qs(name));
    }
    const int index = m_variant->findData(previous);
    m_variant->setCurrentIndex(index >= 0 ? index : 0);
    m_variant->setEnabled(m_variant->count() > 1);
    m_updating = false;
    updateTable();
}

void DesignCriteriaPanel::updateTable() {
    m_table->setRowCount(0);
    m_assessment.reset();
    const std::shared_ptr<const JobResult> result = m_document->results();
    if (!result || !result->contact) {
        m_summary->setText(tr("Run the model with a train (dynamic run) to judge the design against the criteria."));
        return;
    }
    post::DesignChoice choice;
    choice.supply = m_supply->currentData().toString().toStdString();
    choice.variant = m_variant->currentData().toString().toStdString();
    if (m_allowance->value() > 0.0) {
        choice.upliftAllowance = m_allowance->value();
    }
    choice.upliftLimited = m_limited->isChecked();
    try {
        m_assessment = post::assessDesign(m_criteria, post::designInputs(m_document->model(), *result->contact), choice);
    } catch (const std::exception& e) {
        m_summary->setText(QString::fromUtf8(e.what()));
        return;
    }
    const post::DesignAssessment& a = *m_assessment;
    m_table->setRowCount(static_cast<int>(a.rows.size()));
    for (int r = 0; r < static_cast<int>(a.rows.size()); ++r) {
        const post::CriterionResult& row = a.rows[static_cast<std::size_t>(r)];
        const QString limit = std::isfinite(row.limit)
                                  ? qs(row.relation) + QStringLiteral(" ") + formatValue(row.limit, row.unit)
                                  : QStringLiteral("–");
        const QString verdict = row.verdict == post::Verdict::NotAssessed
                                    ? tr("not assessed: %1").arg(qs(row.reason))
                                    : qs(post::verdictName(row.verdict));
        const QString cells[7] = {notation(qs(row.label)), qs(row.subject), formatValue(row.value, row.unit),
                                  notation(limit),         notation(verdict), qs(row.confidence), qs(row.source)};
        for (int c = 0; c < 7; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            item->setToolTip(cells[c]);
            if (c == 2 || c == 3) {
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            }
            if (c == 4) {
                item->setBackground(verdictColour(row.verdict, false));
                item->setForeground(verdictColour(row.verdict, true));
            }
            if (c == 5 && (row.confidence == "U" || row.confidence == "L")) {
                item->setToolTip(tr("Confidence %1: check this limit against the standard").arg(qs(row.confidence)));
                item->setForeground(QColor(0x90, 0x50, 0x00));
            }
            m_table->setItem(r, c, item);
        }
    }
    m_table->resizeColumnsToContents();
    QHeaderView* header = m_table->horizontalHeader();
    header->setSectionResizeMode(0, QHeaderView::Stretch);
    header->setSectionResizeMode(4, QHeaderView::Stretch);
    const int passed = a.count(post::Verdict::Passed);
    const int failed = a.count(post::Verdict::Failed);
    const int open = a.count(post::Verdict::NotAssessed);
    const QString head = tr("%1, %2, %3 km/h")
                             .arg(qs(a.criteriaName).toHtmlEscaped(), m_supply->currentText())
                             .arg(a.speedKmh, 0, 'f', 0);
    const int total = static_cast<int>(a.rows.size());
    m_summary->setText(failed == 0 && passed > 0
                           ? tr("<b>%1: %2 of %3 criteria met, none failed</b>%4. Limits of confidence L or U "
                                "still need checking against the standard.")
                                 .arg(head).arg(passed).arg(total)
                                 .arg(open > 0 ? tr(", %1 not assessed").arg(open) : QString())
                           : tr("<b>%1: %2 of %3 criteria failed</b> (%4 met, %5 not assessed).")
                                 .arg(head).arg(failed).arg(total).arg(passed).arg(open));
}

} // namespace catenary::ui
