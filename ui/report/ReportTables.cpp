#include "ReportTables.h"

#include "model/DiscretizationRule.h"
#include "model/Model.h"
#include "util/Units.h"

#include <QCoreApplication>

#include <cmath>
#include <exception>
#include <utility>
#include <optional>

namespace catenary::ui::report {

namespace {

QString tr(const char* text) {
    return QCoreApplication::translate("ReportWriter", text);
}
QString g(double value, int digits = 6) {
    const QString text = QString::number(value, 'g', digits);
    // "200000", not "2e+05": an exponent only for values a reader would not write out
    return text.contains(QLatin1Char('e')) && std::abs(value) >= 1.0 && std::abs(value) < 1e7
               ? QString::number(value, 'f', 0)
               : text;
}
QString fixed(double value, int decimals) {
    return QString::number(value, 'f', decimals);
}

QString numberList(const std::vector<double>& values) {
    QStringList items;
    for (double v : values) {
        items << g(v);
    }
    return items.join(QStringLiteral(", "));
}

QString supportKindName(SupportKind kind) {
    switch (kind) {
    case SupportKind::Fixed:
        return tr("fixed");
    case SupportKind::Spring:
        return tr("spring");
    case SupportKind::Truss:
        return tr("truss");
    }
    return QString();
}

QStringList supportCells(const QString& section, const QString& where, const SupportSpec& s) {
    const bool spring = s.kind == SupportKind::Spring;
    QStringList members;
    for (const TrussMember& m : s.members) {
        members << tr("[%1, %2, %3] m, EA %4 N").arg(g(m.dx), g(m.dy), g(m.dz), g(m.axialStiffness, 4));
    }
    return {section,
            where,
            supportKindName(s.kind),
            spring ? g(s.stiffness, 4) : QStringLiteral("–"),
            spring ? g(s.damping, 4) : QStringLiteral("–"),
            s.kind == SupportKind::Fixed ? QStringLiteral("–") : g(s.mass, 4),
            members.isEmpty() ? QStringLiteral("–") : members.join(QStringLiteral("; ")).toHtmlEscaped()};
}

} // namespace

QString cell(const std::string& text) {
    return text.empty() ? QStringLiteral("–") : QString::fromStdString(text).toHtmlEscaped();
}

QString tableRow(const QStringList& cells, bool header) {
    QString html = QStringLiteral("<tr>");
    for (const QString& c : cells) {
        html += header ? QStringLiteral("<th align=\"left\" bgcolor=\"#e8e8e8\">%1</th>").arg(c)
                       : QStringLiteral("<td>%1</td>").arg(c);
    }
    html += QStringLiteral("</tr>");
    // header rows repeat at the top of the next page when the table is broken
    return header ? QStringLiteral("<thead>%1</thead>").arg(html) : html;
}

QString tableStart() {
    return QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"3\" width=\"100%\" "
                          "style=\"border-collapse: collapse; border-color: #888; font-size: 8.5pt;\">");
}

QString tableCaption(int& number, const QString& caption) {
    // a heading (level 3) to the page layout: kept on the page of its table
    return QStringLiteral("<h3><b>%1</b> %2</h3>")
        .arg(tr("Table %1:").arg(++number), caption.toHtmlEscaped());
}

QString titleBlock(const Model& model) {
    const ProjectInfo& p = model.project;
    if (p.empty()) {
        return QString();
    }
    QStringList cells; // key and value pairs of the entries given, two pairs a row
    for (const auto& [key, value] : {std::pair{tr("Project"), p.name}, std::pair{tr("Line"), p.line},
                                     std::pair{tr("Revision"), p.revision}, std::pair{tr("Author"), p.author},
                                     std::pair{tr("Date"), p.date}}) {
        if (!value.empty()) {
            cells << QStringLiteral("<td width=\"15%\" bgcolor=\"#e8e8e8\"><b>%1</b></td><td width=\"35%\">%2</td>")
                         .arg(key, cell(value));
        }
    }
    if (cells.size() % 2 == 1) {
        cells << QStringLiteral("<td width=\"15%\"></td><td width=\"35%\"></td>");
    }
    QString html = QStringLiteral("<table border=\"1\" cellspacing=\"0\" cellpadding=\"4\" width=\"100%\" "
                                  "style=\"border-collapse: collapse; border-color: #000;\">");
    for (qsizetype i = 0; i < cells.size(); i += 2) {
        html += QStringLiteral("<tr>%1%2</tr>").arg(cells[i], cells[i + 1]);
    }
    return html + QStringLiteral("</table>");
}

QString dropperTable(const Model& model, int& tableNumber) {
    QString html =
        tableCaption(tableNumber, tr("Dropper patterns (positions from the left support of each span; spans counted "
                                     "from 1, as in the charts)"));
    html +=
        tableStart() + tableRow({tr("Section"), tr("Upper → lower wire"), tr("Positions [m]"), tr("Spans"),
                                 tr("EA [N]"), tr("Mass [kg/m]"), tr("Clamps upper / lower [kg]")},
                                true);
    bool any = false;
    for (const SectionSpec& section : model.sections) {
        for (const DropperSpec& d : section.droppers) {
            any = true;
            QStringList spans;
            for (int s : d.spans) {
                spans << QString::number(s + 1); // the file counts from 0
            }
            html += tableRow(
                {cell(section.name), cell(d.upperWire) + QStringLiteral(" → ") + cell(d.lowerWire),
                 numberList(d.positions), spans.isEmpty() ? tr("all") : spans.join(QStringLiteral(", ")),
                 g(d.axialStiffness, 4), g(d.massPerLength, 4),
                 QStringLiteral("%1 / %2").arg(g(d.clampMassUpper, 4), g(d.clampMassLower, 4))});
        }
    }
    if (!any) {
        html += tableRow({tr("none"), QString(), QString(), QString(), QString(), QString(), QString()});
    }
    return html + QStringLiteral("</table>");
}

QString supportTable(const Model& model, int& tableNumber) {
    QString html =
        tableCaption(tableNumber, tr("Supports (wires not listed are fixed at the intermediate supports)"));
    html += tableStart() + tableRow({tr("Section"), tr("Where"), tr("Type"), tr("Stiffness [N/m]"),
                                     tr("Damping [N s/m]"), tr("Mass [kg]"), tr("Truss members")},
                                    true);
    for (const SectionSpec& section : model.sections) {
        html += tableRow(supportCells(cell(section.name), tr("section ends, all wires"), section.ends));
        for (const WireSupportSpec& w : section.supports) {
            html += tableRow(
                supportCells(cell(section.name), tr("intermediate, %1").arg(cell(w.wire)), w.support));
        }
    }
    return html + QStringLiteral("</table>");
}

QString pantographTables(const Model& model, int& tableNumber) {
    if (model.pantographModels.empty()) {
        return QString();
    }
    QString html;
    for (const PantographModel& p : model.pantographModels) {
        QStringList lift;
        for (const LiftTablePoint& point : p.liftTable) {
            lift << tr("%1 N at %2 km/h").arg(g(point.force, 4), g(kmPerHourFromMetresPerSecond(point.speed), 6));
        }
        html += tableCaption(tableNumber,
                             tr("Pantograph model '%1': stages (stage 1 is the head, the last the frame "
                                "on the roof)")
                                 .arg(QString::fromStdString(p.name)));
        html += QStringLiteral("<p>%1</p>")
                    .arg(tr("Static force F0 %1 N, contact stiffness %2 N/m, head half-width %3 m, friction "
                            "smoothing "
                            "%4 m/s, aerodynamic lift table: %5.")
                             .arg(g(p.staticForce, 5), g(p.contactStiffness, 5), g(p.headHalfWidth, 4),
                                  g(p.frictionSmoothing, 4),
                                  lift.isEmpty() ? tr("none") : lift.join(QStringLiteral(", "))));
        html += tableStart() +
                tableRow({tr("Stage"), tr("Mass m [kg]"), tr("Stiffness k [N/m]"), tr("Damping c [N s/m]"),
                          tr("Dry friction Ff [N]"), tr("Lift coefficient cL [N s²/m²]")},
                         true);
        for (std::size_t i = 0; i < p.stages.size(); ++i) {
            const PantographStage& s = p.stages[i];
            html += tableRow({QString::number(i + 1), g(s.mass, 5), g(s.stiffness, 5), g(s.damping, 5),
                              g(s.friction, 5), g(s.liftCoefficient, 5)});
        }
        html += QStringLiteral("</table>");
    }
    return html;
}

QString trainTable(const Model& model, int& tableNumber) {
    if (model.train.pantographs.empty()) {
        return QString();
    }
    QString html =
        tableCaption(tableNumber, tr("Train: %1 km/h, reference at x = %2 m at t = 0")
                                      .arg(fixed(kmPerHourFromMetresPerSecond(model.train.speed), 1), g(model.train.start)));
    html += tableStart() + tableRow({tr("Pantograph"), tr("Model"), tr("Offset [m]")}, true);
    for (const PantographSpec& p : model.train.pantographs) {
        html += tableRow({cell(p.name), cell(p.model), g(p.offset)});
    }
    return html + QStringLiteral("</table>");
}

QString settingsTable(const Model& model, int& tableNumber) {
    QString html = tableCaption(tableNumber, tr("Damping, discretization, dynamics and analysis settings"));
    html += tableStart() + tableRow({tr("Setting"), tr("Value")}, true);
    const DampingSpec& d = model.damping;
    QString damping = tr("none");
    if (d.model == DampingModel::Rayleigh) {
        damping = tr("Rayleigh, C = α M + β K with α = %1 1/s, β = %2 s").arg(g(d.alpha, 4), g(d.beta, 4));
    } else if (d.model == DampingModel::Viscous) {
        QStringList rates;
        for (const SectionSpec& section : model.sections) {
            for (const WireSpec& w : section.wires) {
                rates << QStringLiteral("%1 %2 1/s").arg(cell(w.name), g(w.viscousDamping, 4));
            }
        }
        damping = tr("viscous, per wire: %1").arg(rates.join(QStringLiteral(", ")));
    }
    const DynamicsSpec& dyn = model.dynamics;
    const IntegratorSpec& integ = dyn.integrator;
    html += tableRow({tr("Damping"), damping});
    // With an accuracy the rule's element and step are the run's; the explicit keys are not used.
    std::optional<DiscretizationChoice> rule;
    if (model.discretization.accuracy) {
        try {
            rule = chooseDiscretization(model, *model.discretization.accuracy);
        } catch (const std::exception&) {
            // refused by the validator before any run; the explicit settings are shown
        }
    }
    const QString fromRule = rule ? tr(" (accuracy rule for %1 %)").arg(g(100.0 * rule->accuracy, 3)) : QString();
    html += tableRow({tr("Element length (largest)"),
                      (rule ? tr("%1 m").arg(g(rule->element_m, 4))
                            : tr("%1 m").arg(g(model.discretization.maxElementLength))) +
                          fromRule});
    html += tableRow({tr("Mass matrix"),
                      model.discretization.mass == MassMatrix::Lumped     ? tr("lumped")
                      : model.discretization.mass == MassMatrix::Averaged ? tr("averaged")
                                                                          : tr("consistent")});
    html += tableRow({tr("Dynamic run"), dyn.enabled ? tr("yes") : tr("no (statics only)")});
    html += tableRow({tr("Integrator"), tr("%1 (αm = %2, αf = %3, β = %4, γ = %5)")
                                            .arg(cell(integ.name), g(integ.alphaM, 4), g(integ.alphaF, 4),
                                                 g(integ.beta, 4), g(integ.gamma, 4))});
    html += tableRow({tr("Time step"), rule           ? tr("%1 s").arg(g(rule->timeStep_s, 4)) + fromRule
                                       : dyn.timeStep ? tr("%1 s").arg(g(*dyn.timeStep, 4))
                                                      : tr("Courant number %1").arg(g(dyn.courant.value_or(0.5), 4))});
    html += tableRow({tr("Duration"), tr("%1 s").arg(g(dyn.duration))});
    html += tableRow({tr("Probe output rate / animation frame rate"),
                      tr("%1 Hz / %2 Hz").arg(g(dyn.outputRate), g(dyn.frameRate))});
    html +=
        tableRow({tr("Motion"), dyn.plane == Plane::Vertical ? tr("vertical plane (x-z) only") : tr("3D")});
    html += tableRow({tr("Formulation"), dyn.formulation == Formulation::Transverse
                                         ? tr("transverse only (no DOFs along the track)")
                                         : tr("full (x, y and z)")});
    html += tableRow(
        {tr("Dropper slackening"),
         dyn.dropperSlack ? tr("on, at most %1 solves per step").arg(dyn.maxSlackIterations) : tr("off")});
    const AnalysisSpec& a = model.analysis;
    QStringList filters;
    for (const FilterSpec& f : a.filters) {
        filters << tr("%1–%2 Hz").arg(g(f.low), g(f.high));
    }
    html += tableRow({tr("Analysis section"),
                      !a.from && !a.to ? tr("the whole run")
                                       : tr("%1 to %2")
                                             .arg(a.from ? tr("%1 m").arg(g(*a.from)) : tr("start"),
                                                  a.to ? tr("%1 m").arg(g(*a.to)) : tr("end"))});
    html += tableRow({tr("Contact-force sampling / histogram bin"),
                      tr("%1 Hz / %2 N").arg(g(a.sampleRate), g(a.histogramBin))});
    html += tableRow({tr("Filter bands (the first is assessed)"), filters.join(QStringLiteral(", "))});
    return html + QStringLiteral("</table>");
}

} // namespace catenary::ui::report
