#include "EditorPanel.h"

#include "EditorPageHelpers.h"
#include "ModelDocument.h"

#include "io/FieldInfo.h"
#include "model/DiscretizationRule.h"
#include "run/WorkEstimate.h"
#include "util/Units.h"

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

#include <algorithm>
#include <cmath>
#include <limits>

// The editor's pages of the solvers and the train: damping, discretization, statics, dynamics,
// snapshots, pantograph models, train, pantographs, analysis.

namespace catenary::ui {

using namespace editor;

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
              6, [](const Model& m) { return m.damping.alpha; },
              [](Model& m, double v) { m.damping.alpha = v; });
    addDouble(form, tr("Rayleigh beta (stiffness)"), QStringLiteral("damping.beta"), QStringLiteral("/damping/beta_s"),
              7, [](const Model& m) { return m.damping.beta; },
              [](Model& m, double v) { m.damping.beta = v; });
    form->addRow(new QLabel(tr("Viscous damping uses each wire's rate 2D/m (wire editor).")));
}

void EditorPanel::buildDiscretization(QFormLayout* form) {
    const QString path = QStringLiteral("/discretization/accuracy");
    form->addRow(heading(tr("Discretization")));
    addChoice(form, tr("Element length and time step"), QStringLiteral("discretization.mode"), path,
              {tr("explicit"), tr("from an accuracy")},
              [](const Model& m) { return m.discretization.accuracy ? 1 : 0; },
              [](Model& m, int v) {
                  if (v == 0) {
                      m.discretization.accuracy.reset();
                  } else {
                      m.discretization.accuracy = 0.01;
                  }
              });
    // The key is a fraction; the editor shows it in percent.
    auto* accuracy = new QDoubleSpinBox;
    accuracy->setObjectName(QStringLiteral("discretization.accuracy"));
    if (const FieldInfo* info = fieldInfo(path.toStdString())) { // the validator's bounds
        accuracy->setRange(100.0 * info->minimum, 100.0 * info->maximum);
    }
    accuracy->setDecimals(2);
    accuracy->setSuffix(QStringLiteral(" %"));
    accuracy->setKeyboardTracking(false);
    accuracy->setToolTip(tr("Relative tolerance of the discretization (discretization.accuracy, stored as a "
                            "fraction: 1 % is 0.01)"));
    form->addRow(tr("Accuracy"), accuracy);
    connect(accuracy, &QDoubleSpinBox::valueChanged, this, [this](double percent) {
        const std::optional<double>& current = m_document->model().discretization.accuracy;
        if (m_refreshing || !current || std::abs(100.0 * *current - percent) < 0.005) {
            return;
        }
        apply(tr("Change Accuracy"), [percent](Model& m) { m.discretization.accuracy = percent / 100.0; });
    });
    m_bindings.push_back({accuracy, path, [this, accuracy] {
                              const std::optional<double>& a = m_document->model().discretization.accuracy;
                              accuracy->setValue(100.0 * a.value_or(0.01));
                              accuracy->setEnabled(a.has_value());
                          }});
    // What the rule chooses, read only, updated with every edit.
    auto* chosen = new QLabel;
    chosen->setObjectName(QStringLiteral("discretization.chosen"));
    chosen->setWordWrap(true);
    form->addRow(QString(), chosen);
    m_bindings.push_back({chosen, QString(), [this, chosen] {
                              const Model& m = m_document->model();
                              chosen->setVisible(m.discretization.accuracy.has_value());
                              if (m.discretization.accuracy) {
                                  chosen->setText(accuracyChoiceText(m));
                              }
                          }});
    addDouble(form, tr("Maximum element length"), QStringLiteral("discretization.maxElementLength"),
              QStringLiteral("/discretization/max_element_length_m"), 4,
              [](const Model& m) { return m.discretization.maxElementLength; },
              [](Model& m, double v) { m.discretization.maxElementLength = v; });
    auto* note = new QLabel(tr("Not used with an accuracy: the rule sets the element length, and the time step "
                               "instead of the Dynamics page's time step or Courant number."));
    note->setObjectName(QStringLiteral("discretization.note"));
    note->setWordWrap(true);
    form->addRow(QString(), note);
    m_bindings.push_back({note, QString(), [this, note] {
                              const bool fromAccuracy = m_document->model().discretization.accuracy.has_value();
                              note->setVisible(fromAccuracy);
                              if (auto* w = m_form->findChild<QWidget*>(QStringLiteral("discretization.maxElementLength"))) {
                                  w->setEnabled(!fromAccuracy);
                              }
                          }});
    addChoice(form, tr("Mass matrix"), QStringLiteral("discretization.mass"),
              QStringLiteral("/discretization/mass_matrix"), {tr("consistent"), tr("lumped"), tr("averaged (½ consistent + ½ lumped)")},
              [](const Model& m) { return static_cast<int>(m.discretization.mass); },
              [](Model& m, int v) { m.discretization.mass = static_cast<MassMatrix>(v); });
}

QString EditorPanel::accuracyChoiceText(const Model& model) {
    try {
        const DiscretizationChoice c = chooseDiscretization(model, model.discretization.accuracy.value_or(0.01));
        QString text = tr("The rule chooses elements of %1 m and a time step of %2 ms%3 (shortest wave %4 m).")
                           .arg(c.element_m, 0, 'g', 3)
                           .arg(1000.0 * c.timeStep_s, 0, 'g', 3)
                           .arg(c.timeStepCapped ? tr(", held at the sampling bound") : QString())
                           .arg(c.wavelength_m, 0, 'g', 3);
        if (m_document->problems().isEmpty()) {
            Model run = model;
            run.dynamics.enabled = true;
            text += QStringLiteral("\n");
            text += tr("Estimate: %1").arg(QString::fromStdString(describeWork(estimateWork(run, true))));
        }
        return text;
    } catch (const std::exception& e) {
        return tr("The rule cannot be applied: %1").arg(QString::fromUtf8(e.what()));
    }
}

void EditorPanel::buildStatics(QFormLayout* form) {
    const QString p = QStringLiteral("/statics");
    form->addRow(heading(tr("Statics")));
    addChoice(form, tr("Method"), QStringLiteral("statics.method"), p + "/method",
              {tr("Newton (line search)"), tr("fixed point")},
              [](const Model& m) { return static_cast<int>(m.statics.method); },
              [](Model& m, int v) { m.statics.method = static_cast<StaticMethod>(v); });
    addDouble(form, tr("Relaxation"), QStringLiteral("statics.relaxation"), p + "/relaxation", 3, [](const Model& m) { return m.statics.relaxation; }, [](Model& m, double v) { m.statics.relaxation = v; });
    addDouble(form, tr("Residual tolerance"), QStringLiteral("statics.tolerance"), p + "/tolerance_N",
              9, [](const Model& m) { return m.statics.tolerance; },
              [](Model& m, double v) { m.statics.tolerance = v; });
    addInt(form, tr("Maximum iterations"), QStringLiteral("statics.maxIterations"), p + "/max_iterations", [](const Model& m) { return m.statics.maxIterations; },
           [](Model& m, int v) { m.statics.maxIterations = v; });
    addBool(form, tr("Form-finding of dropper lengths"), QStringLiteral("statics.formFinding"), p + "/form_finding",
            [](const Model& m) { return m.statics.formFinding; }, [](Model& m, bool v) { m.statics.formFinding = v; });
    addDouble(form, tr("Height tolerance"), QStringLiteral("statics.heightTolerance"), p + "/height_tolerance_m",
              8, [](const Model& m) { return m.statics.heightTolerance; },
              [](Model& m, double v) { m.statics.heightTolerance = v; });
    addInt(form, tr("Maximum form iterations"), QStringLiteral("statics.maxFormIterations"),
           p + "/max_form_iterations", [](const Model& m) { return m.statics.maxFormIterations; },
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
    addDouble(form, tr("Newmark beta"), QStringLiteral("dynamics.beta"), p + "/integrator/beta", 5, [](const Model& m) { return m.dynamics.integrator.beta; },
              [](Model& m, double v) { m.dynamics.integrator = newmarkIntegrator(v, m.dynamics.integrator.gamma); });
    addDouble(form, tr("Newmark gamma"), QStringLiteral("dynamics.gamma"), p + "/integrator/gamma", 5, [](const Model& m) { return m.dynamics.integrator.gamma; },
              [](Model& m, double v) { m.dynamics.integrator = newmarkIntegrator(m.dynamics.integrator.beta, v); });
    addDouble(form, tr("Generalized-alpha rho_inf"), QStringLiteral("dynamics.rhoInf"), p + "/integrator/rho_inf",
              4, [](const Model& m) { return m.dynamics.integrator.rhoInf.value_or(0.1); },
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
    addDouble(form, tr("Time step"), QStringLiteral("dynamics.timeStep"), p + "/time_step_s", 6, [](const Model& m) { return m.dynamics.timeStep.value_or(0.0); },
              [](Model& m, double v) {
                  m.dynamics.timeStep = v;
                  m.dynamics.courant.reset();
              });
    addDouble(form, tr("Courant number"), QStringLiteral("dynamics.courant"), p + "/courant", 4,
              [](const Model& m) { return m.dynamics.courant.value_or(m.dynamics.timeStep ? 0.0 : 0.5); },
              [](Model& m, double v) {
                  m.dynamics.courant = v;
                  m.dynamics.timeStep.reset();
              });
    auto* stepNote = new QLabel(tr("Not used: the accuracy on the Discretization page chooses the time step."));
    stepNote->setObjectName(QStringLiteral("dynamics.stepNote"));
    stepNote->setWordWrap(true);
    form->addRow(QString(), stepNote);
    addDouble(form, tr("Duration"), QStringLiteral("dynamics.duration"), p + "/duration_s", 4, [](const Model& m) { return m.dynamics.duration; },
              [](Model& m, double v) { m.dynamics.duration = v; });
    addDouble(form, tr("Output rate"), QStringLiteral("dynamics.outputRate"), p + "/output_rate_Hz",
              2, [](const Model& m) { return m.dynamics.outputRate; },
              [](Model& m, double v) { m.dynamics.outputRate = v; });
    addDouble(form, tr("Animation frame rate"), QStringLiteral("dynamics.frameRate"), p + "/frame_rate_Hz",
              2, [](const Model& m) { return m.dynamics.frameRate; },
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
           p + "/max_slack_iterations", [](const Model& m) { return m.dynamics.maxSlackIterations; },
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
                              // an accuracy chooses the time step (Discretization page)
                              const bool fromAccuracy = m.discretization.accuracy.has_value();
                              enable("dynamics.stepMode", !fromAccuracy);
                              enable("dynamics.timeStep", !fromAccuracy && m.dynamics.timeStep.has_value());
                              enable("dynamics.courant", !fromAccuracy && !m.dynamics.timeStep.has_value());
                              if (auto* note = m_form->findChild<QWidget*>(QStringLiteral("dynamics.stepNote"))) {
                                  note->setVisible(fromAccuracy);
                              }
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
              2, [get](const Model& m) { return get(m).staticForce; },
              [access](Model& m, double v) { access(m).staticForce = v; });
    // Order of StaticForceHeight.
    addChoice(form, tr("F0 + lift pushes at"), QStringLiteral("pantographModel.staticForceAt"),
              p + "/static_force_at",
              {tr("working height (mean static uplift)"), tr("start height (unloaded wire)")},
              [get](const Model& m) { return static_cast<int>(get(m).staticForceAt); },
              [access](Model& m, int v) { access(m).staticForceAt = static_cast<StaticForceHeight>(v); });
    addDouble(form, tr("Contact stiffness"), QStringLiteral("pantographModel.contactStiffness"),
              p + "/contact_stiffness_N_per_m", 1,
              [get](const Model& m) { return get(m).contactStiffness; },
              [access](Model& m, double v) { access(m).contactStiffness = v; });
    addDouble(form, tr("Head half-width"), QStringLiteral("pantographModel.headHalfWidth"), p + "/head_half_width_m",
              3, [get](const Model& m) { return get(m).headHalfWidth; },
              [access](Model& m, double v) { access(m).headHalfWidth = v; });
    addDouble(form, tr("Friction smoothing"), QStringLiteral("pantographModel.frictionSmoothing"),
              p + "/friction_smoothing_m_per_s", 4,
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
                     rows.push_back({kmPerHourFromMetresPerSecond(point.speed), point.force});
                 }
                 return rows;
             },
             [access](Model& m, const Rows& rows) {
                 std::vector<LiftTablePoint> table;
                 for (const std::vector<double>& row : rows) {
                     table.push_back({metresPerSecondFromKmPerHour(row[0]), row[1]});
                 }
                 access(m).liftTable = table;
             });
}

void EditorPanel::buildTrain(QFormLayout* form) {
    const QString p = QStringLiteral("/train");
    form->addRow(heading(tr("Train")));
    addDouble(form, tr("Speed"), QStringLiteral("train.speed"), p + "/speed_km_h", 2, [](const Model& m) { return kmPerHourFromMetresPerSecond(m.train.speed); }, [](Model& m, double v) { m.train.speed = metresPerSecondFromKmPerHour(v); });
    addDouble(form, tr("Start of the reference"), QStringLiteral("train.start"), p + "/start_m", 3, [](const Model& m) { return m.train.start; }, [](Model& m, double v) { m.train.start = v; });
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
              3, [i](const Model& m) { return m.train.pantographs[i].offset; },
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
    addDouble(form, tr("From"), QStringLiteral("analysis.from"), p + "/from_m", 3,
              [](const Model& m) { return m.analysis.from.value_or(0.0); },
              [](Model& m, double v) { m.analysis.from = v; });
    addDouble(form, tr("To"), QStringLiteral("analysis.to"), p + "/to_m", 3,
              [](const Model& m) { return m.analysis.to.value_or(0.0); }, [](Model& m, double v) { m.analysis.to = v; });
    addDouble(form, tr("Sample rate"), QStringLiteral("analysis.sampleRate"), p + "/sample_rate_Hz",
              2, [](const Model& m) { return m.analysis.sampleRate; },
              [](Model& m, double v) { m.analysis.sampleRate = v; });
    addDouble(form, tr("Histogram bin"), QStringLiteral("analysis.histogramBin"), p + "/histogram_bin_N",
              3, [](const Model& m) { return m.analysis.histogramBin; },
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
