#include "ModelProblemPage.h"

#include "ChartView.h"
#include <QLineSeries>
#include "io/ModelIO.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

namespace catenary::ui {

namespace {

const char* const kSchemeNames[3] = {"trapezoidal", "newmark-0.3025-0.6", "generalized-alpha-0.1"};

struct StudyOutput {
    std::vector<std::pair<QString, analytic::StudyResult>> curves;
    QString error;
};

} // namespace

QString samplesDirectory() {
    const QString appDir = QCoreApplication::applicationDirPath();
    const QStringList candidates = {
        QDir(appDir).filePath(QStringLiteral("../") + QStringLiteral(CATENARY_INSTALL_SAMPLES_SUFFIX)),
        QDir(appDir).filePath(QStringLiteral("samples")),
        QStringLiteral(CATENARY_SOURCE_SAMPLES_DIR),
    };
    for (const QString& dir : candidates) {
        if (QFileInfo::exists(QDir(dir).filePath(QStringLiteral("model-problem-1.json")))) {
            return QDir(dir).canonicalPath();
        }
    }
    return QStringLiteral(CATENARY_SOURCE_SAMPLES_DIR);
}

ModelProblemPage::ModelProblemPage(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("modelProblemPage"));
    auto* layout = new QVBoxLayout(this);
    auto* bar = new QHBoxLayout;
    m_problem = new QComboBox;
    m_problem->addItems({tr("1: released force"), tr("2: impulse"), tr("3: moving force")});
    bar->addWidget(new QLabel(tr("Problem")));
    bar->addWidget(m_problem);
    m_damping = new QComboBox;
    m_damping->addItems({tr("viscous (2D/m)"), tr("Rayleigh (EN 50318)")});
    bar->addWidget(new QLabel(tr("Damping")));
    bar->addWidget(m_damping);
    m_run = new QPushButton(tr("Run"));
    m_run->setObjectName(QStringLiteral("runModelProblem"));
    bar->addWidget(m_run);
    bar->addStretch();
    layout->addLayout(bar);
    // The integrators on a row of their own: the page fits beside the model panel at 1024 px.
    bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("Integrators")));
    const QString labels[3] = {tr("trapezoidal"), tr("Newmark 0.3025/0.6"), tr("generalized-α 0.1")};
    for (int i = 0; i < 3; ++i) {
        m_schemes[i] = new QCheckBox(labels[i]);
        m_schemes[i]->setChecked(true);
        bar->addWidget(m_schemes[i]);
    }
    bar->addStretch();
    layout->addLayout(bar);
    // Side by side: at 1280 x 720 two charts stacked leave no height for their axis labels.
    auto* splitter = new QSplitter(Qt::Horizontal);
    m_displacement = new ChartView;
    m_velocity = new ChartView;
    splitter->addWidget(m_displacement);
    splitter->addWidget(m_velocity);
    layout->addWidget(splitter, 1);
    m_errors = new QLabel(tr("Choose a problem and integrators, then Run."));
    m_errors->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_errors->setWordWrap(true);
    layout->addWidget(m_errors);
    connect(m_run, &QPushButton::clicked, this, &ModelProblemPage::run);
    show({});
}

void ModelProblemPage::setProblem(int problem) { m_problem->setCurrentIndex(std::clamp(problem, 1, 3) - 1); }

void ModelProblemPage::setIntegrators(bool trapezoidal, bool dissipative, bool generalizedAlpha) {
    m_schemes[0]->setChecked(trapezoidal);
    m_schemes[1]->setChecked(dissipative);
    m_schemes[2]->setChecked(generalizedAlpha);
}

QString ModelProblemPage::errorText() const { return m_errors->text(); }

void ModelProblemPage::run() {
    if (m_running) {
        return;
    }
    const int problem = m_problem->currentIndex() + 1;
    const bool rayleigh = m_damping->currentIndex() == 1;
    std::vector<std::string> schemes;
    for (int i = 0; i < 3; ++i) {
        if (m_schemes[i]->isChecked()) {
            schemes.emplace_back(kSchemeNames[i]);
        }
    }
    if (schemes.empty()) {
        m_errors->setText(tr("Choose at least one integrator."));
        return;
    }
    const QString file = QDir(samplesDirectory()).filePath(QStringLiteral("model-problem-%1.json").arg(problem));
    m_running = true;
    m_run->setEnabled(false);
    m_errors->setText(tr("Running…"));
    auto* watcher = new QFutureWatcher<StudyOutput>(this);
    connect(watcher, &QFutureWatcher<StudyOutput>::finished, this, [this, watcher] {
        const StudyOutput output = watcher->result();
        watcher->deleteLater();
        m_running = false;
        m_run->setEnabled(true);
        if (!output.error.isEmpty()) {
            m_errors->setText(tr("Failed: %1").arg(output.error));
            Q_EMIT failed(output.error);
            return;
        }
        std::vector<Curve> curves;
        for (const auto& [label, result] : output.curves) {
            curves.push_back({label, result});
        }
        show(curves);
        Q_EMIT finished();
    });
    watcher->setFuture(QtConcurrent::run([file, problem, rayleigh, schemes] {
        StudyOutput output;
        try {
            const Model base = loadModel(file.toStdString());
            for (const std::string& scheme : schemes) {
                analytic::StudySettings settings;
                settings.problem = problem;
                settings.integrator = *namedIntegrator(scheme);
                settings.damping = rayleigh ? DampingModel::Rayleigh : DampingModel::Viscous;
                output.curves.emplace_back(QString::fromStdString(scheme), analytic::runModelProblem(base, settings));
            }
        } catch (const std::exception& e) {
            output.error = QString::fromUtf8(e.what());
        }
        return output;
    }));
}

void ModelProblemPage::show(const std::vector<Curve>& curves) {
    m_displacement->clearSeries(tr("Mid-span displacement"), tr("time t [s]"), tr("displacement uz [m]"));
    m_velocity->clearSeries(tr("Mid-span velocity"), tr("time t [s]"), tr("velocity vz [m/s]"));
    QStringList errors;
    for (size_t c = 0; c < curves.size(); ++c) {
        const analytic::StudyResult& r = curves[c].result;
        if (c == 0) {
            QList<QPointF> u, v;
            for (size_t i = 0; i < r.times.size() && i < r.exactDisplacement.size(); ++i) {
                u.append(QPointF(r.times[i], r.exactDisplacement[i]));
                if (i < r.exactVelocity.size()) {
                    v.append(QPointF(r.times[i], r.exactVelocity[i]));
                }
            }
            QPen pen(Qt::black);
            pen.setWidthF(2.0);
            pen.setStyle(Qt::DashLine);
            m_displacement->addSeries(tr("exact"), u)->setPen(pen);
            m_velocity->addSeries(tr("exact"), v)->setPen(pen);
        }
        QList<QPointF> u, v;
        for (size_t i = 0; i < r.times.size() && i < r.displacement.size(); ++i) {
            u.append(QPointF(r.times[i], r.displacement[i]));
            if (i < r.velocity.size()) {
                v.append(QPointF(r.times[i], r.velocity[i]));
            }
        }
        m_displacement->addSeries(curves[c].label, u);
        m_velocity->addSeries(curves[c].label, v);
        QString line = tr("%1: displacement error %2 %, velocity error %3 %, velocity RMS error %4 m/s")
                           .arg(curves[c].label)
                           .arg(100.0 * r.displacementError, 0, 'f', 2)
                           .arg(100.0 * r.velocityError, 0, 'f', 2)
                           .arg(r.velocityRmsError, 0, 'g', 3);
        if (r.shapeTime > 0.0) {
            line += tr(", wave shape error at t = %1 s: %2 %").arg(r.shapeTime, 0, 'g', 4)
                        .arg(100.0 * r.shapeError, 0, 'f', 2);
        }
        line += tr(" (%1 DOFs, %2 steps, %3 s)").arg(r.dofs).arg(r.steps).arg(r.wallSeconds, 0, 'f', 2);
        errors << line;
    }
    m_displacement->finish();
    m_velocity->finish();
    if (!curves.empty()) {
        m_errors->setText(tr("Relative L2 errors against the closed-form solution:\n") + errors.join('\n'));
    }
}

} // namespace catenary::ui
