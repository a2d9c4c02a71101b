#include "EditorPanel.h"

#include "EditorPageHelpers.h"
#include "ModelDocument.h"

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

// The editor's pages of the line: model, sections, wires, droppers, supports, loads, probes.

namespace catenary::ui {

using namespace editor;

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
              4, [](const Model& m) { return m.gravity; },
              [](Model& m, double v) { m.gravity = v; });
}

void EditorPanel::buildSection(QFormLayout* form) {
    const int s = m_ref.section;
    const QString p = QStringLiteral("/sections/%1").arg(s);
    form->addRow(heading(tr("Section")));
    addText(form, tr("Name"), QStringLiteral("section.name"), p + "/name",
            [s](const Model& m) { return m.sections[s].name; },
            [s](Model& m, const std::string& v) { m.sections[s].name = v; });
    addDouble(form, tr("Start"), QStringLiteral("section.start"), p + "/start_m", 3,
              [s](const Model& m) { return m.sections[s].start; }, [s](Model& m, double v) { m.sections[s].start = v; });
    addList(form, tr("Span lengths"), QStringLiteral("section.spans"), p + "/spans", QStringLiteral("m"),
            [s](const Model& m) { return m.sections[s].spanLengths; },
            [s](Model& m, const std::vector<double>& v) { m.sections[s].spanLengths = v; });
    addDouble(form, tr("Contact height"), QStringLiteral("section.contactHeight"), p + "/contact_height_m",
              4, [s](const Model& m) { return m.sections[s].contactHeight; },
              [s](Model& m, double v) { m.sections[s].contactHeight = v; });
    addDouble(form, tr("Encumbrance"), QStringLiteral("section.encumbrance"), p + "/encumbrance_m",
              4, [s](const Model& m) { return m.sections[s].encumbrance; },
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
    addDouble(form, tr("Tension"), QStringLiteral("wire.tension"), p + "/tension_N", 1, [wire](const Model& m) { return wire(m).tension; },
              [wireRef](Model& m, double v) { wireRef(m).tension = v; });
    addDouble(form, tr("Mass per length"), QStringLiteral("wire.mass"), p + "/mass_kg_per_m", 4, [wire](const Model& m) { return wire(m).massPerLength; },
              [wireRef](Model& m, double v) { wireRef(m).massPerLength = v; });
    addDouble(form, tr("Axial stiffness EA"), QStringLiteral("wire.EA"), p + "/EA_N", 0, [wire](const Model& m) { return wire(m).axialStiffness; },
              [wireRef](Model& m, double v) { wireRef(m).axialStiffness = v; });
    addDouble(form, tr("Bending stiffness EI"), QStringLiteral("wire.EI"), p + "/EI_Nm2", 3, [wire](const Model& m) { return wire(m).bendingStiffness; },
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
    addDouble(form, tr("Height at supports"), QStringLiteral("wire.height"), p + "/height_m", 4,
              [wire, s](const Model& m) { return wire(m).heightAtSupports.value_or(m.sections[s].contactHeight); },
              [wireRef](Model& m, double v) { wireRef(m).heightAtSupports = v; });
    addDouble(form, tr("Presag at mid-span"), QStringLiteral("wire.presag"), p + "/presag_m", 4, [wire](const Model& m) { return wire(m).presag; },
              [wireRef](Model& m, double v) { wireRef(m).presag = v; });
    addList(form, tr("Stagger at supports"), QStringLiteral("wire.stagger"), p + "/stagger_m", QStringLiteral("m"),
            [wire](const Model& m) { return wire(m).stagger; },
            [wireRef](Model& m, const std::vector<double>& v) { wireRef(m).stagger = v; });
    addDouble(form, tr("Viscous damping 2D/m"), QStringLiteral("wire.viscousDamping"), p + "/viscous_damping_per_s",
              6, [wire](const Model& m) { return wire(m).viscousDamping; },
              [wireRef](Model& m, double v) { wireRef(m).viscousDamping = v; });
    if (wire(m_document->model()).role == WireRole::Stitch) {
        form->addRow(heading(tr("Stitch wire")));
        addDouble(form, tr("Length, clamp to clamp"), QStringLiteral("wire.stitchLength"), p + "/stitch_length_m", 3,
                  [wire](const Model& m) { return wire(m).stitchLength.value_or(0.0); },
                  [wireRef](Model& m, double v) { wireRef(m).stitchLength = v; });
        addList(form, tr("Stitched supports (1 = first inner, empty = all inner)"), QStringLiteral("wire.stitchSupports"),
                p + "/stitch_supports", QString(),
                [wire](const Model& m) {
                    std::vector<double> v;
                    for (int k : wire(m).stitchSupports) {
                        v.push_back(k);
                    }
                    return v;
                },
                [wireRef](Model& m, const std::vector<double>& v) {
                    wireRef(m).stitchSupports.clear();
                    for (double k : v) {
                        wireRef(m).stitchSupports.push_back(static_cast<int>(std::lround(k)));
                    }
                });
    }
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
              4, [dropper](const Model& m) { return dropper(m).massPerLength; },
              [dropperRef](Model& m, double v) { dropperRef(m).massPerLength = v; });
    addDouble(form, tr("Axial stiffness EA"), QStringLiteral("dropper.EA"), p + "/EA_N", 0, [dropper](const Model& m) { return dropper(m).axialStiffness; },
              [dropperRef](Model& m, double v) { dropperRef(m).axialStiffness = v; });
    addDouble(form, tr("Clamp mass, upper"), QStringLiteral("dropper.clampUpper"), p + "/clamp_mass_upper_kg",
              4, [dropper](const Model& m) { return dropper(m).clampMassUpper; },
              [dropperRef](Model& m, double v) { dropperRef(m).clampMassUpper = v; });
    addDouble(form, tr("Clamp mass, lower"), QStringLiteral("dropper.clampLower"), p + "/clamp_mass_lower_kg",
              4, [dropper](const Model& m) { return dropper(m).clampMassLower; },
              [dropperRef](Model& m, double v) { dropperRef(m).clampMassLower = v; });
    // spans counted from 1 as on every chart; the file keeps its 0-based indices
    addList(form, tr("Spans (1 = first, empty = all)"), QStringLiteral("dropper.spans"), p + "/spans", QString(),
            [dropper](const Model& m) {
                std::vector<double> v;
                for (int span : dropper(m).spans) {
                    v.push_back(span + 1);
                }
                return v;
            },
            [dropperRef](Model& m, const std::vector<double>& v) {
                dropperRef(m).spans.clear();
                for (double span : v) {
                    dropperRef(m).spans.push_back(static_cast<int>(std::lround(span)) - 1);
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
              1, [value](const Model& m) { return value(m).stiffness; },
              [access](Model& m, double v) { access(m)->stiffness = v; });
    addDouble(form, tr("Vertical damping"), keyPrefix + ".damping", path + "/damping_Ns_per_m",
              2, [value](const Model& m) { return value(m).damping; },
              [access](Model& m, double v) { access(m)->damping = v; });
    addDouble(form, tr("Mass"), keyPrefix + ".mass", path + "/mass_kg", 3,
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
    addDouble(form, tr("Position x (start)"), QStringLiteral("load.x"), p + "/x_m", 3, [load](const Model& m) { return load(m).x; }, [loadRef](Model& m, double v) { loadRef(m).x = v; });
    addDouble(form, tr("Vertical force (up +)"), QStringLiteral("load.force"), p + "/force_N", 2, [load](const Model& m) { return load(m).force; },
              [loadRef](Model& m, double v) { loadRef(m).force = v; });
    addDouble(form, tr("Lateral force"), QStringLiteral("load.lateralForce"), p + "/lateral_force_N",
              2, [load](const Model& m) { return load(m).lateralForce; },
              [loadRef](Model& m, double v) { loadRef(m).lateralForce = v; });
    addDouble(form, tr("Impulse (up +)"), QStringLiteral("load.impulse"), p + "/impulse_Ns", 4, [load](const Model& m) { return load(m).impulse; },
              [loadRef](Model& m, double v) { loadRef(m).impulse = v; });
    addDouble(form, tr("Speed"), QStringLiteral("load.speed"), p + "/speed_m_per_s", 3, [load](const Model& m) { return load(m).speed; },
              [loadRef](Model& m, double v) { loadRef(m).speed = v; });
    addDouble(form, tr("Time"), QStringLiteral("load.time"), p + "/time_s", 4,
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
    addDouble(form, tr("Position x"), QStringLiteral("probe.x"), p + "/x_m", 3,
              [i](const Model& m) { return m.probes[i].x; }, [i](Model& m, double v) { m.probes[i].x = v; });
}

} // namespace catenary::ui
