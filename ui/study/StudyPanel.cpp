#include "StudyPanel.h"
#include "StudyPanelParts.h"

#include "AssessmentRun.h"
#include "ChartView.h"
#include "ModelDocument.h"
#include "StudyDistributionEditor.h"
#include "StudyHistogram.h"
#include "StudyRunner.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "study/ParameterLabel.h"
#include "study/SweepRunner.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>

#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <thread>

namespace catenary::ui {

using namespace studypanel;

StudyPanel::StudyPanel(ModelDocument* document, QWidget* parent) : QWidget(parent), m_document(document) {
    setObjectName(QStringLiteral("studyPanel"));
    m_runner = new StudyRunner(this);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    // The form scrolls vertically on its own; the results take the rest of the width. Their
    // minimum is set low so that the page does not raise the window's minimum size (1024 x 640);
    // from 1280 px on both sides have the room their contents need.
    auto* splitter = new QSplitter(Qt::Horizontal);
    auto* scroll = new QScrollArea;
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    QWidget* form = createForm();
    scroll->setWidget(form);
    scroll->setMinimumWidth(form->minimumWidth() + scroll->verticalScrollBar()->sizeHint().width() + 4);
    QWidget* results = createResults();
    results->setMinimumWidth(200);
    splitter->addWidget(scroll);
    splitter->addWidget(results);
    splitter->setStretchFactor(0, 0);
    splitter->setStretchFactor(1, 1);
    splitter->setChildrenCollapsible(false);
    layout->addWidget(splitter);
    connectRunner();
    connect(m_document, &ModelDocument::modelChanged, this, &StudyPanel::updateKeys);
    updateKeys();
    setParameter(0, QStringLiteral("/train/speed_km_h"), {});
    updateModelLabel();
    updateCases();
    updateButtons();
}

StudyPanel::~StudyPanel() = default;

QWidget* StudyPanel::createRunOptions() {
    auto* options = new QGroupBox(tr("Run"));
    auto* grid = new QFormLayout(options);
    m_mode = new QComboBox;
    m_mode->setObjectName(QStringLiteral("studyMode"));
    m_mode->addItems({tr("every combination (grid)"), tr("pairwise (zip)"), tr("random samples (Monte Carlo)")});
    grid->addRow(tr("Cases"), m_mode);
    m_samples = new QSpinBox;
    m_samples->setObjectName(QStringLiteral("studySamples"));
    m_samples->setRange(1, kMaxSamples);
    m_samples->setValue(20);
    m_seed = new QSpinBox;
    m_seed->setObjectName(QStringLiteral("studySeed"));
    m_seed->setRange(0, std::numeric_limits<int>::max());
    m_seed->setValue(1);
    grid->addRow(tr("Samples"), m_samples);
    grid->addRow(tr("Seed"), m_seed);
    const auto showMode = [this] {
        for (int i = 0; i < static_cast<int>(m_rows.size()); ++i) {
            updateKindVisibility(i);
        }
    };
    connect(m_mode, &QComboBox::currentIndexChanged, this, showMode);
    m_rangesChoice = new QComboBox;
    m_rangesChoice->setObjectName(QStringLiteral("studyRanges"));
    m_rangesChoice->addItems({tr("none"), tr("bundled EN 50318:2002"), tr("ranges file…")});
    m_case = new QComboBox;
    m_case->setObjectName(QStringLiteral("studyRangesCase"));
    grid->addRow(tr("Accepted ranges"), m_rangesChoice);
    grid->addRow(tr("Ranges case"), m_case);
    m_threads = new QSpinBox;
    m_threads->setObjectName(QStringLiteral("studyThreads"));
    m_threads->setRange(1, std::max(1, static_cast<int>(std::thread::hardware_concurrency())) * 4);
    m_threads->setValue(static_cast<int>(study::defaultThreads()));
    grid->addRow(tr("Threads"), m_threads);
    m_outDir = new QLineEdit;
    m_outDir->setObjectName(QStringLiteral("studyOutputFolder"));
    m_outDir->setPlaceholderText(tr("none: results only on this page"));
    auto* chooseOut = new QPushButton(tr("…"));
    auto* outRow = new QHBoxLayout;
    outRow->addWidget(m_outDir, 1);
    outRow->addWidget(chooseOut);
    grid->addRow(tr("Output folder"), outRow);
    showMode(); // samples and seed only for random samples
    connect(m_rangesChoice, &QComboBox::activated, this, [this](int choice) {
        if (choice == RangesFromFile) {
            chooseRangesFile();
        } else if (choice == BundledRanges) {
            setRangesFile(QString());
        } else {
            setRangesNone();
        }
    });
    connect(m_case, &QComboBox::currentIndexChanged, this, &StudyPanel::updateResults);
    connect(chooseOut, &QPushButton::clicked, this, &StudyPanel::chooseOutputFolder);
    return options;
}

QWidget* StudyPanel::createForm() {
    auto* form = new QWidget;
    form->setMinimumWidth(380);
    form->setMaximumWidth(520);
    auto* layout = new QVBoxLayout(form);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* load = new QPushButton(tr("Load study file…"));
    load->setToolTip(tr("Take the keys and values of a study file of catenary-cli sweep; the study runs on the open model"));
    connect(load, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Load study file"), QString(),
                                                          tr("Study files (*.json)"));
        if (!file.isEmpty()) {
            loadStudyFile(file);
        }
    });
    layout->addWidget(load);
    m_modelLabel = new QLabel;
    m_modelLabel->setObjectName(QStringLiteral("studyModel"));
    m_modelLabel->setWordWrap(true);
    m_useOpenModel = new QPushButton(tr("Use the open model"));
    m_useOpenModel->setObjectName(QStringLiteral("studyUseOpenModel"));
    auto* modelRow = new QHBoxLayout;
    modelRow->addWidget(m_modelLabel, 1);
    modelRow->addWidget(m_useOpenModel);
    layout->addLayout(modelRow);
    connect(m_useOpenModel, &QPushButton::clicked, this, &StudyPanel::useOpenModel);
    m_rows.resize(2);
    layout->addWidget(createParameterBox(0));
    m_second = new QCheckBox(tr("Second key"));
    m_second->setObjectName(QStringLiteral("studySecondKey"));
    layout->addWidget(m_second);
    layout->addWidget(createParameterBox(1));
    m_keyLayout = new QVBoxLayout;
    m_keyLayout->setContentsMargins(0, 0, 0, 0);
    layout->addLayout(m_keyLayout);
    m_addKey = new QPushButton(tr("Add a key"));
    m_addKey->setObjectName(QStringLiteral("studyAddKey"));
    m_removeKey = new QPushButton(tr("Remove the last key"));
    m_removeKey->setObjectName(QStringLiteral("studyRemoveKey"));
    m_removeKey->setEnabled(false);
    auto* keyButtons = new QHBoxLayout;
    keyButtons->addWidget(m_addKey);
    keyButtons->addWidget(m_removeKey);
    keyButtons->addStretch(1);
    layout->addLayout(keyButtons);
    connect(m_addKey, &QPushButton::clicked, this, &StudyPanel::addKeyRow);
    connect(m_removeKey, &QPushButton::clicked, this, &StudyPanel::removeKeyRow);
    connect(m_second, &QCheckBox::toggled, this, [this](bool on) {
        for (std::size_t i = 1; i < m_rows.size(); ++i) {
            m_rows[i].box->setEnabled(on);
        }
        m_addKey->setEnabled(on && static_cast<int>(m_rows.size()) < kMaxKeys);
    });
    m_rows[1].box->setEnabled(false);
    m_addKey->setEnabled(false);

    layout->addWidget(createRunOptions());

    auto* buttons = new QHBoxLayout;
    m_runButton = new QPushButton(tr("Run study"));
    m_runButton->setObjectName(QStringLiteral("runStudyButton"));
    m_cancelButton = new QPushButton(tr("Cancel"));
    m_cancelButton->setObjectName(QStringLiteral("cancelStudyButton"));
    buttons->addWidget(m_runButton);
    buttons->addWidget(m_cancelButton);
    layout->addLayout(buttons);
    connect(m_runButton, &QPushButton::clicked, this, [this] { run(); });
    connect(m_cancelButton, &QPushButton::clicked, this, &StudyPanel::cancel);
    m_progress = new QProgressBar;
    m_progress->setObjectName(QStringLiteral("studyProgress"));
    m_progress->setTextVisible(true);
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progress->setFormat(tr("not run"));
    layout->addWidget(m_progress);
    m_status = new QLabel;
    m_status->setObjectName(QStringLiteral("studyStatus"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_status);
    layout->addStretch(1);
    return form;
}

QWidget* StudyPanel::createResults() {
    auto* box = new QWidget;
    auto* layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    m_statistic = new QComboBox;
    m_statistic->setObjectName(QStringLiteral("studyStatistic"));
    for (int s = 0; s < kStudyStatisticCount; ++s) {
        m_statistic->addItem(studyStatisticAxisTitle(static_cast<StudyStatistic>(s)));
    }
    m_pantograph = new QComboBox;
    m_pantograph->setObjectName(QStringLiteral("studyPantograph"));
    m_pantograph->setMinimumWidth(140);
    auto* png = new QPushButton(tr("Export PNG…"));
    auto* csv = new QPushButton(tr("Export CSV…"));
    m_statistic->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_statistic->setMinimumContentsLength(24);
    bar->addWidget(new QLabel(tr("Statistic")));
    bar->addWidget(m_statistic, 1);
    layout->addLayout(bar);
    bar = new QHBoxLayout; // a second row: the results fit beside the form at 1280 px
    bar->addWidget(new QLabel(tr("Pantograph")));
    bar->addWidget(m_pantograph);
    m_view = new QComboBox;
    m_view->setObjectName(QStringLiteral("studyView"));
    m_view->addItems({tr("against key 1"), tr("histogram")}); // the keys of the study once it runs
    bar->addWidget(m_view);
    bar->addStretch(1);
    bar->addWidget(png);
    bar->addWidget(csv);
    layout->addLayout(bar);
    auto* split = new QSplitter(Qt::Vertical);
    m_chart = new ChartView;
    m_chart->setObjectName(QStringLiteral("studyChart"));
    m_chart->setMinimumHeight(240); // the chart first; the table scrolls
    m_chart->clearSeries(tr("Parameter study"), tr("key"), tr("statistic"));
    m_chart->finish();
    m_table = new QTableWidget;
    m_table->setObjectName(QStringLiteral("studyTable"));
    m_table->verticalHeader()->hide();
    m_table->setMinimumHeight(90);
    split->addWidget(m_chart);
    split->addWidget(m_table);
    split->setStretchFactor(0, 4);
    split->setStretchFactor(1, 1);
    split->setSizes({400, 110}); // the chart gets the height its axis titles need at 1280 x 720
    layout->addWidget(split, 1);
    connect(m_statistic, &QComboBox::currentIndexChanged, this, &StudyPanel::updateResults);
    connect(m_pantograph, &QComboBox::currentIndexChanged, this, &StudyPanel::updateResults);
    connect(m_view, &QComboBox::currentIndexChanged, this, &StudyPanel::updateResults);
    connect(png, &QPushButton::clicked, this, &StudyPanel::exportPng);
    connect(csv, &QPushButton::clicked, this, &StudyPanel::exportCsv);
    return box;
}

void StudyPanel::connectRunner() {
    connect(m_runner, &StudyRunner::started, this, [this](int total) {
        m_progress->setRange(0, total);
        m_progress->setValue(0);
        m_progress->setFormat(tr("0 / %1 cases").arg(total));
        m_status->setText(tr("Running %n case(s)…", nullptr, total));
        updateButtons();
    });
    connect(m_runner, &StudyRunner::caseFinished, this,
            [this](const study::CaseResult& result, int finished, int total) {
                m_results.push_back(result);
                m_progress->setValue(finished);
                const double elapsed = m_runner->elapsedSeconds();
                QString text = tr("%1 / %2 cases").arg(finished).arg(total);
                if (finished < total && elapsed > 0.5) {
                    text += tr(", about %1 s left").arg(elapsed * (total - finished) / finished, 0, 'f', 0);
                }
                m_progress->setFormat(text);
                updateResults(); // the chart grows as the cases finish
                Q_EMIT caseFinished(finished, total);
            });
    connect(m_runner, &StudyRunner::finished, this,
            [this](const std::vector<study::CaseResult>& results, bool wasCancelled) {
                m_results = results;
                if (wasCancelled) { // keep what finished; cases never started are not shown
                    std::erase_if(m_results, [](const study::CaseResult& r) {
                        return r.status == study::kCancelledStatus;
                    });
                }
                std::size_t failed = 0;
                for (const study::CaseResult& r : m_results) {
                    failed += r.ok ? 0 : 1;
                }
                const double seconds = m_runner->elapsedSeconds();
                QString text = wasCancelled ? tr("Cancelled: %1 of %2 cases finished in %3 s.")
                                                  .arg(m_results.size()).arg(m_study->cases.size()).arg(seconds, 0, 'f', 1)
                                            : tr("%1 cases in %2 s on %3 thread(s).")
                                                  .arg(m_results.size()).arg(seconds, 0, 'f', 1).arg(m_threads->value());
                if (failed > 0) {
                    text += tr(" %1 failed (see the status column).").arg(failed);
                }
                if (!wasCancelled && !m_outDir->text().trimmed().isEmpty()) {
                    text += tr(" Written to %1.").arg(m_outDir->text().trimmed());
                }
                m_status->setText(text);
                m_progress->setFormat(wasCancelled ? tr("cancelled") : tr("%1 cases done").arg(m_results.size()));
                updateResults();
                Q_EMIT finished(wasCancelled);
            });
    connect(m_runner, &StudyRunner::failed, this, [this](const QString& message) {
        reportError(tr("The study outputs could not be written: %1").arg(message));
        Q_EMIT failed(m_error);
    });
    connect(m_runner, &StudyRunner::stopped, this, &StudyPanel::updateButtons);
}

study::StudySpec StudyPanel::buildSpec() const {
    study::StudySpec spec;
    const QString file = m_studyModel ? m_studyModelPath : m_document->filePath();
    spec.model = (file.isEmpty() ? QStringLiteral("untitled.json") : file).toStdString();
    spec.mode = isRandom() ? study::StudyMode::Random
                : m_mode->currentIndex() == ZipMode ? study::StudyMode::Zip
                                                    : study::StudyMode::Grid;
    spec.samples = isRandom() ? static_cast<std::size_t>(m_samples->value()) : 0;
    spec.seed = isRandom() ? static_cast<std::uint64_t>(m_seed->value()) : 0;
    const std::string canonical = serializeModel(studyModel());
    const int keys = keyCount();
    for (int i = 0; i < keys; ++i) {
        const std::string pointer = pointerOf(i);
        if (pointer.empty()) {
            throw Error(tr("key %1: choose a key of the model or type a JSON pointer").arg(i + 1).toStdString());
        }
        if (!study::numberAt(canonical, pointer)) {
            throw Error(tr("key %1: \"%2\" names no number of the model (a JSON pointer such as /train/speed_km_h)")
                            .arg(i + 1).arg(qs(pointer)).toStdString());
        }
        for (std::size_t j = 0; j < spec.parameters.size(); ++j) {
            if (pointer == spec.parameters[j].path) {
                throw Error(tr("key %1: \"%2\" is key %3 already").arg(i + 1).arg(qs(pointer)).arg(j + 1).toStdString());
            }
        }
        if (isRandom()) {
            const std::string where = "key " + std::to_string(i + 1) + " distribution";
            spec.parameters.push_back(
                {pointer, {}, study::parseDistribution(m_rows[static_cast<std::size_t>(i)].distribution->json(), where)});
        } else {
            spec.parameters.push_back({pointer, valuesOf(i), std::nullopt});
        }
    }
    study::expandCases(spec); // the count of a zip study is checked here
    return spec;
}

bool StudyPanel::run() {
    if (m_runner->isRunning()) {
        reportError(tr("A study is running already."));
        return false;
    }
    std::shared_ptr<const study::PreparedStudy> prepared;
    std::filesystem::path outDir;
    try {
        prepared = std::make_shared<const study::PreparedStudy>(study::prepareStudy(buildSpec(), studyModel()));
        outDir = m_outDir->text().trimmed().toStdString();
        if (!outDir.empty()) {
            std::error_code ec;
            if (std::filesystem::exists(outDir, ec) && !std::filesystem::is_directory(outDir, ec)) {
                throw IoError("output folder " + outDir.string() + " exists and is not a folder");
            }
            std::filesystem::create_directories(outDir, ec);
            if (ec) {
                throw IoError("cannot create output folder " + outDir.string() + ": " + ec.message());
            }
        }
    } catch (const std::exception& e) {
        reportError(QString::fromUtf8(e.what()));
        return false;
    }
    m_error.clear();
    m_study = prepared;
    m_results.clear();
    updateViewChoices();
    updateResults();
    return m_runner->start(prepared, static_cast<unsigned>(m_threads->value()), outDir);
}

void StudyPanel::cancel() { m_runner->cancel(); }

bool StudyPanel::isRunning() const { return m_runner->isRunning(); }

QString StudyPanel::statusText() const { return m_status->text(); }

void StudyPanel::reportError(const QString& message) {
    m_error = message;
    m_status->setText(tr("Error: %1").arg(message));
}

void StudyPanel::updateButtons() {
    const bool running = m_runner->isRunning();
    m_runButton->setEnabled(!running);
    m_cancelButton->setEnabled(running);
}

void StudyPanel::updateResults() {
    if (!m_study) {
        return;
    }
    const std::string pantograph =
        m_pantograph->currentIndex() >= 0 && static_cast<std::size_t>(m_pantograph->currentIndex()) < m_study->pantographs.size()
            ? m_study->pantographs[static_cast<std::size_t>(m_pantograph->currentIndex())]
            : (m_study->pantographs.empty() ? std::string() : m_study->pantographs.front());
    StudyRanges ranges;
    ranges.ranges = m_ranges.get();
    ranges.caseName = m_case->currentIndex() > 0 ? m_case->currentText().toStdString() : std::string();
    const auto statistic = static_cast<StudyStatistic>(m_statistic->currentIndex());
    if (histogramShown()) {
        fillStudyHistogram(m_chart, *m_study, m_results, pantograph, statistic, ranges);
    } else {
        const int key = std::clamp(m_view->currentIndex(), 0, static_cast<int>(m_study->spec.parameters.size()) - 1);
        fillStudyChart(m_chart, *m_study, m_results, pantograph, statistic, ranges, static_cast<std::size_t>(key));
    }
    fillStudyTable(m_table, *m_study, m_results, pantograph);
}

void StudyPanel::updateCases() {
    const QString current = m_case->currentText();
    const QSignalBlocker block(m_case);
    m_case->clear();
    m_case->addItem(tr("from the train speed of each case"));
    if (m_ranges) {
        for (const auto& [name, quantities] : m_ranges->cases) {
            m_case->addItem(qs(name));
        }
    }
    m_case->setEnabled(m_ranges != nullptr);
    m_case->setCurrentIndex(std::max(0, m_case->findText(current)));
}

void StudyPanel::setRangesNone() {
    m_ranges.reset();
    m_rangesPath.clear();
    m_rangesChoice->setCurrentIndex(NoRanges);
    updateCases();
    updateResults();
}

bool StudyPanel::setRangesFile(const QString& path) {
    try {
        m_ranges = std::make_shared<post::RangeSpec>(loadRangesFile(path));
    } catch (const std::exception& e) {
        reportError(tr("ranges file %1: %2").arg(path, QString::fromUtf8(e.what())));
        setRangesNone();
        return false;
    }
    m_rangesPath = path;
    m_rangesChoice->setCurrentIndex(path.isEmpty() ? BundledRanges : RangesFromFile);
    m_rangesChoice->setToolTip(path.isEmpty() ? tr("bundled EN 50318:2002") : path);
    updateCases();
    updateResults();
    return true;
}

void StudyPanel::setRangesCase(const QString& caseName) {
    m_case->setCurrentIndex(caseName.isEmpty() ? 0 : std::max(0, m_case->findText(caseName)));
}

void StudyPanel::chooseRangesFile() {
    const QString file = QFileDialog::getOpenFileName(this, tr("Ranges file"), QString(), tr("Ranges files (*.json)"));
    if (file.isEmpty()) {
        m_rangesChoice->setCurrentIndex(m_ranges ? (m_rangesPath.isEmpty() ? BundledRanges : RangesFromFile) : NoRanges);
        return;
    }
    setRangesFile(file);
}

void StudyPanel::chooseOutputFolder() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Study output folder"));
    if (!folder.isEmpty()) {
        m_outDir->setText(folder);
    }
}

void StudyPanel::exportPng() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export chart"), QString(), tr("PNG images (*.png)"));
    if (!file.isEmpty() && !m_chart->exportPng(file, QSize(1600, 900))) {
        reportError(tr("could not write %1").arg(file));
    }
}

void StudyPanel::exportCsv() {
    const QString file = QFileDialog::getSaveFileName(this, tr("Export series"), QString(), tr("CSV files (*.csv)"));
    if (!file.isEmpty() && !m_chart->exportCsv(file)) {
        reportError(tr("could not write %1").arg(file));
    }
}

void StudyPanel::setZip(bool zip) { m_mode->setCurrentIndex(zip ? ZipMode : GridMode); }

void StudyPanel::setRandom(int samples, int seed) {
    m_samples->setValue(samples);
    m_seed->setValue(seed);
    m_mode->setCurrentIndex(RandomMode);
    setHistogram(true);
}

bool StudyPanel::setDistribution(int index, const QString& pointer, const QString& distributionJson) {
    try {
        const study::Distribution d = study::parseDistribution(distributionJson.toStdString(), "distribution");
        setParameter(index, pointer, {});
        m_rows[index].distribution->setDistribution(d);
    } catch (const std::exception& e) {
        reportError(QString::fromUtf8(e.what()));
        return false;
    }
    return true;
}

void StudyPanel::setHistogram(bool histogram) { m_view->setCurrentIndex(histogram ? m_view->count() - 1 : 0); }

void StudyPanel::setPlotKey(int index) { m_view->setCurrentIndex(std::clamp(index, 0, m_view->count() - 2)); }

bool StudyPanel::histogramShown() const { return m_view->currentIndex() == m_view->count() - 1; }

// The chart against any key of the study (the user chooses which), or the histogram.
void StudyPanel::updateViewChoices() {
    const bool histogram = histogramShown();
    const int key = m_view->currentIndex();
    const QSignalBlocker block(m_view);
    m_view->clear();
    for (const study::ParameterSpec& p : m_study->spec.parameters) {
        const std::string label = study::parameterLabel(p.path);
        m_view->addItem(tr("against %1").arg(qs(label.substr(0, label.find(" [")))), qs(p.path));
    }
    m_view->addItem(tr("histogram"));
    m_view->setCurrentIndex(histogram ? m_view->count() - 1 : std::clamp(key, 0, m_view->count() - 2));
}

void StudyPanel::setThreads(int threads) { m_threads->setValue(threads); }

void StudyPanel::setOutputFolder(const QString& folder) { m_outDir->setText(folder); }

void StudyPanel::setStatistic(StudyStatistic statistic) { m_statistic->setCurrentIndex(static_cast<int>(statistic)); }

void StudyPanel::setPantograph(int index) { m_pantograph->setCurrentIndex(index); }

} // namespace catenary::ui
