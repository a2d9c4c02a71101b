#include "AssessmentPanel.h"

#include "AssessmentRun.h"
#include "DesignCriteriaPanel.h"
#include "ModelDocument.h"

#include "run/Job.h"
#include "util/Units.h"

#include <QComboBox>
#include <QFile>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QStackedWidget>
#include <QTableWidget>
#include <QVBoxLayout>


namespace catenary::ui {

namespace {
QString qs(const std::string& text) { return QString::fromStdString(text); }
constexpr int kCaseFromSpeed = 0;
} // namespace

AssessmentPanel::AssessmentPanel(ModelDocument* document, QWidget* parent) : QWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("assessmentPanel"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(4, 4, 4, 4);
    // What the run is judged against: the simulator's validation ranges, or a design's criteria.
    auto* modeBar = new QHBoxLayout;
    m_mode = new QComboBox;
    m_mode->setObjectName(QStringLiteral("assessmentMode"));
    m_mode->addItem(tr("EN 50318 validation ranges (is the simulation valid?)"));
    m_mode->addItem(tr("Design criteria, EN 50367 / EN 50119 (does the line meet them?)"));
    m_mode->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_mode->setMinimumContentsLength(36);
    modeBar->addWidget(new QLabel(tr("Judge against")));
    modeBar->addWidget(m_mode);
    modeBar->addStretch(1);
    outer->addLayout(modeBar);
    m_pages = new QStackedWidget;
    outer->addWidget(m_pages, 1);
    auto* rangesPage = new QWidget;
    m_pages->addWidget(rangesPage);
    m_design = new DesignCriteriaPanel(document);
    m_pages->addWidget(m_design);
    connect(m_mode, &QComboBox::currentIndexChanged, m_pages, &QStackedWidget::setCurrentIndex);
    connect(m_mode, &QComboBox::activated, this, [this] { m_modeChosen = true; });
    auto* layout = new QVBoxLayout(rangesPage);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    m_fileEdit = new QLineEdit;
    m_fileEdit->setObjectName(QStringLiteral("rangesFile"));
    m_fileEdit->setReadOnly(true);
    auto* choose = new QPushButton(tr("Ranges file…"));
    auto* bundled = new QPushButton(tr("Bundled EN 50318:2002"));
    m_case = new QComboBox;
    m_case->setObjectName(QStringLiteral("assessmentCase"));
    m_case->setMinimumWidth(200);
    bar->addWidget(new QLabel(tr("Ranges")));
    bar->addWidget(m_fileEdit, 1);
    bar->addWidget(choose);
    bar->addWidget(bundled);
    bar->addWidget(new QLabel(tr("Case")));
    bar->addWidget(m_case);
    layout->addLayout(bar);
    m_summary = new QLabel;
    m_summary->setObjectName(QStringLiteral("assessmentSummary"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_table = new QTableWidget(0, 5);
    m_table->setObjectName(QStringLiteral("assessmentTable"));
    m_table->setHorizontalHeaderLabels({tr("Pantograph"), tr("Quantity"), tr("Value"), tr("Accepted range"),
                                        tr("Result")});
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    layout->addWidget(m_table, 1);

    connect(choose, &QPushButton::clicked, this, &AssessmentPanel::chooseFile);
    connect(bundled, &QPushButton::clicked, this, [this] { setRangesFile(QString()); });
    connect(m_case, &QComboBox::currentIndexChanged, this, [this] {
        if (!m_updating) {
            updateTable();
        }
    });
    connect(m_document, &ModelDocument::resultsChanged, this, &AssessmentPanel::updateTable);
    connect(m_document, &ModelDocument::modelChanged, this, &AssessmentPanel::updateCases);
    setRangesFile(QString());
}

bool AssessmentPanel::setRangesFile(const QString& path) {
    try {
        m_ranges = loadRangesFile(path);
        m_rangesFile = path;
        m_fileEdit->setText(path.isEmpty() ? tr("bundled: %1").arg(qs(m_ranges.name)) : path);
        m_fileEdit->setCursorPosition(0);
        m_fileEdit->setToolTip(qs(m_ranges.signal));
        updateCases();
        return true;
    } catch (const std::exception& e) {
        m_summary->setText(tr("Cannot read the ranges file %1: %2").arg(path, QString::fromUtf8(e.what())));
        return false;
    }
}

void AssessmentPanel::chooseFile() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Ranges file"), QString(), tr("Ranges (*.json)"));
    if (!path.isEmpty()) {
        setRangesFile(path);
    }
}

void AssessmentPanel::setCase(const QString& caseName) {
    const int index = caseName.isEmpty() ? kCaseFromSpeed : m_case->findData(caseName);
    if (index >= 0) {
        m_case->setCurrentIndex(index);
    }
}

void AssessmentPanel::showDesignCriteria(bool design) {
    m_modeChosen = true;
    m_mode->setCurrentIndex(design ? 1 : 0);
}

bool AssessmentPanel::showsDesignCriteria() const { return m_mode->currentIndex() == 1; }

QString AssessmentPanel::currentCase() const {
    return m_assessment ? qs(m_assessment->caseName) : QString();
}

void AssessmentPanel::updateCases() {
    m_updating = true;
    const QString previous = m_case->currentData().toString();
    m_case->clear();
    const Model& model = m_document->model();
    const auto fromSpeed = post::caseForSpeed(m_ranges, kmPerHourFromMetresPerSecond(model.train.speed));
    m_case->addItem(fromSpeed ? tr("from the train speed: %1").arg(qs(*fromSpeed))
                              : tr("from the train speed: none for %1 km/h").arg(kmPerHourFromMetresPerSecond(model.train.speed), 0, 'f', 0),
                    QString());
    for (const auto& [name, quantities] : m_ranges.cases) {
        m_case->addItem(qs(name), qs(name));
    }
    const int index = m_case->findData(previous);
    m_case->setCurrentIndex(index >= 0 ? index : kCaseFromSpeed);
    m_updating = false;
    updateTable();
}

void AssessmentPanel::updateTable() {
    m_table->setRowCount(0);
    m_assessment.reset();
    const std::shared_ptr<const JobResult> result = m_document->results();
    if (!result) {
        m_summary->setText(tr("Run the model with a train (dynamic run) to assess the contact force."));
        return;
    }
    QString why;
    m_assessment = assessRun(m_ranges, m_document->model(), *result, m_case->currentData().toString().toStdString(),
                             &why);
    if (!m_assessment) {
        m_summary->setText(why);
        // The validation ranges hold no case for this speed (e.g. 320 km/h against the 2002 ranges'
        // 250 and 300): what a designer asks of such a run is whether the line meets its criteria.
        const bool fromSpeed = m_case->currentIndex() == kCaseFromSpeed;
        if (fromSpeed && !m_modeChosen &&
            !post::caseForSpeed(m_ranges, kmPerHourFromMetresPerSecond(m_document->model().train.speed))) {
            m_mode->setCurrentIndex(1);
        }
        return;
    }
    const post::Assessment& a = *m_assessment;
    m_table->setRowCount(static_cast<int>(a.rows.size()));
    for (int r = 0; r < static_cast<int>(a.rows.size()); ++r) {
        const post::AssessmentRow& row = a.rows[r];
        const QString cells[5] = {qs(row.pantograph), qs(post::quantityLabel(row.quantity)), formatAssessedValue(row),
                                  formatRange(row), row.pass ? tr("pass") : tr("FAIL")};
        for (int c = 0; c < 5; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (c == 2 || c == 3) {
                item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
            }
            if (c == 4) {
                item->setBackground(row.pass ? QColor(0xc8, 0xf0, 0xc8) : QColor(0xff, 0xc8, 0xc8));
                item->setForeground(row.pass ? QColor(0x10, 0x60, 0x10) : QColor(0x90, 0x10, 0x10));
                item->setTextAlignment(Qt::AlignCenter);
            }
            m_table->setItem(r, c, item);
        }
    }
    m_table->resizeColumnsToContents();
    m_table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::Stretch);
    int failed = 0;
    for (const post::AssessmentRow& row : a.rows) {
        failed += row.pass ? 0 : 1;
    }
    m_summary->setText(a.pass() ? tr("<b>%1, case %2: every quantity within its range.</b>")
                                      .arg(qs(m_ranges.name).toHtmlEscaped(), qs(a.caseName).toHtmlEscaped())
                                : tr("<b>%1, case %2: %3 of %4 quantities out of range.</b>")
                                      .arg(qs(m_ranges.name).toHtmlEscaped(), qs(a.caseName).toHtmlEscaped())
                                      .arg(failed).arg(a.rows.size()));
}

} // namespace catenary::ui
