#include "EditorPanel.h"

#include "EditorPageHelpers.h"
#include "ModelDocument.h"

#include <QFormLayout>
#include <QLabel>

// The editor's page of the geometry deviations: the seed, the random tolerances and the
// surveyed contact-wire height profile (model key "geometry_deviations").

namespace catenary::ui {

using namespace editor;

namespace {

// The deviations of a model, created (seed 0, nothing drawn) by the first edit of a field.
GeometryDeviationsSpec& deviationsOf(Model& m) {
    if (!m.geometryDeviations) {
        m.geometryDeviations.emplace();
    }
    return *m.geometryDeviations;
}

const GeometryDeviationsSpec kNone{};

const GeometryDeviationsSpec& deviationsOf(const Model& m) {
    return m.geometryDeviations ? *m.geometryDeviations : kNone;
}

} // namespace

void EditorPanel::buildGeometryDeviations(QFormLayout* form) {
    const QString p = QStringLiteral("/geometry_deviations");
    form->addRow(heading(tr("Geometry deviations")));
    addBool(form, tr("Line deviates from the design"), QStringLiteral("deviations.enabled"), p,
            [](const Model& m) { return m.geometryDeviations.has_value(); },
            [](Model& m, bool v) {
                if (v) {
                    deviationsOf(m);
                } else {
                    m.geometryDeviations.reset();
                }
            });
    addInt(form, tr("Seed"), QStringLiteral("deviations.seed"), p + "/seed",
           [](const Model& m) { return deviationsOf(m).seed; }, [](Model& m, int v) { deviationsOf(m).seed = v; });
    addChoice(form, tr("Contact-wire height distribution"), QStringLiteral("deviations.distribution"),
              p + "/distribution", {tr("normal (size = standard deviation)"), tr("uniform (size = half-width)")},
              [](const Model& m) { return static_cast<int>(deviationsOf(m).distribution); },
              [](Model& m, int v) { deviationsOf(m).distribution = static_cast<DeviationDistribution>(v); });
    addDouble(form, tr("Contact-wire height (droppers, supports)"), QStringLiteral("deviations.contactHeight"),
              p + "/contact_height_sd_m", 4, [](const Model& m) { return deviationsOf(m).contactHeightSd; },
              [](Model& m, double v) { deviationsOf(m).contactHeightSd = v; });
    addDouble(form, tr("Support height (standard deviation)"), QStringLiteral("deviations.supportHeight"),
              p + "/support_height_sd_m", 4, [](const Model& m) { return deviationsOf(m).supportHeightSd; },
              [](Model& m, double v) { deviationsOf(m).supportHeightSd = v; });
    addDouble(form, tr("Dropper cut length (standard deviation)"), QStringLiteral("deviations.dropperLength"),
              p + "/dropper_length_sd_m", 4, [](const Model& m) { return deviationsOf(m).dropperLengthSd; },
              [](Model& m, double v) { deviationsOf(m).dropperLengthSd = v; });
    addTable(form, tr("Surveyed contact-wire height (linear in x, 0 outside)"), QStringLiteral("deviations.profile"),
             p + "/contact_height_profile", {tr("x [m]"), tr("dz [m]\theight deviation, up positive")}, {0.0, 0.0}, 0,
             [](const Model& m) {
                 Rows rows;
                 for (const HeightProfilePoint& point : deviationsOf(m).contactHeightProfile) {
                     rows.push_back({point.x, point.dz});
                 }
                 return rows;
             },
             [](Model& m, const Rows& rows) {
                 std::vector<HeightProfilePoint> points;
                 for (const std::vector<double>& row : rows) {
                     points.push_back({row[0], row[1]});
                 }
                 deviationsOf(m).contactHeightProfile = points;
             });
    auto* note = new QLabel(tr("The statics form-find the droppers to the deviated heights, then add the cut-length "
                               "tolerance; the same seed draws the same deviations. Results: deviations.csv."));
    note->setWordWrap(true);
    form->addRow(note);
    m_bindings.push_back({m_form, QString(), [this] {
                              const bool on = m_document->model().geometryDeviations.has_value();
                              for (const char* name : {"deviations.seed", "deviations.distribution",
                                                       "deviations.contactHeight", "deviations.supportHeight",
                                                       "deviations.dropperLength", "deviations.profile"}) {
                                  if (auto* w = m_form->findChild<QWidget*>(QLatin1String(name))) {
                                      w->setEnabled(on);
                                  }
                              }
                          }});
}

} // namespace catenary::ui
