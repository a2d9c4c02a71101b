#include "ResultCharts.h"

#include "ChartView.h"

#include "model/Model.h"
#include "run/Job.h"

#include <QCoreApplication>
#include <QLegend>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ResultCharts", text); }
std::optional<std::pair<double, double>> lineExtent(const Mesh& mesh);
QString qs(const std::string& text) { return QString::fromStdString(text); }

void fillProbes(ChartView* chart, const JobResult* result, bool velocity) {
    if (!result || !result->dynamics) {
        return;
    }
    const DynamicResult& dyn = *result->dynamics;
    for (const ProbeSeries& probe : dyn.probes) {
        const std::vector<double>& values = velocity ? probe.velocity : probe.displacement;
        const size_t n = std::min(dyn.sampleTimes.size(), values.size());
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(n));
        for (size_t i = 0; i < n; ++i) {
            points.append(QPointF(dyn.sampleTimes[i], values[i]));
        }
        chart->addSeries(qs(probe.name), points);
    }
}

void fillWireHeights(ChartView* chart, const JobResult* result) {
    if (!result) {
        return;
    }
    const std::vector<Eigen::Vector3d>& positions = result->statics.positions;
    std::map<std::string, QLineSeries*> stitches; // the first wire of each stitch wire, by name
    for (const MeshWire& wire : result->mesh.wires) {
        QList<QPointF> points;
        for (int node : wire.nodes) {
            if (node >= 0 && node < static_cast<int>(positions.size())) {
                points.append(QPointF(positions[node].x(), positions[node].z()));
            }
        }
        if (wire.stitchSupport < 0) {
            chart->addSeries(qs(wire.name), points);
            continue;
        }
        // One legend entry and one colour for the stitch wires of all the supports.
        const auto first = stitches.find(wire.name);
        QLineSeries* series = chart->addSeries(tr("%1 (stitch wires)").arg(qs(wire.name)), points);
        if (first == stitches.end()) {
            stitches[wire.name] = series;
            continue;
        }
        series->setPen(first->second->pen());
        for (QLegendMarker* marker : chart->chart()->legend()->markers(series)) {
            marker->setVisible(false);
        }
    }
    chart->setPreferredRange(lineExtent(result->mesh), std::nullopt);
}

void fillDroppers(ChartView* chart, const JobResult* result, bool forces) {
    if (!result) {
        return;
    }
    const Mesh& mesh = result->mesh;
    std::map<int, QList<QPointF>> groups; // by the wire they carry
    for (const MeshDropper& dropper : mesh.droppers) {
        if (dropper.element < 0 || dropper.element >= static_cast<int>(mesh.elements.size())) {
            continue;
        }
        if (!forces) {
            groups[dropper.lowerWire].append(QPointF(dropper.x, mesh.elements[dropper.element].restLength));
        } else if (dropper.element < static_cast<int>(result->statics.elementForce.size())) {
            groups[dropper.lowerWire].append(QPointF(dropper.x, result->statics.elementForce[dropper.element]));
        }
    }
    for (const auto& [wire, points] : groups) {
        chart->addScatter(tr("droppers on %1").arg(qs(mesh.wires[wire].name)), points);
    }
    chart->setPreferredRange(lineExtent(mesh), std::nullopt);
}


// The uniformity of the elasticity over the analysis spans, and the least uniform span.
QString uniformityText(const post::ElasticityUniformity& u) {
    const post::SpanUniformity* worst = nullptr;
    for (const post::SpanUniformity& span : u.spans) {
        if (span.inAnalysis && std::isfinite(span.u) && (!worst || span.u > worst->u)) {
            worst = &span;
        }
    }
    if (!worst) {
        return QString();
    }
    QString text = tr("uniformity u = (e_max − e_min)/(e_max + e_min), %1 analysis span(s): mean %2\n"
                      "least uniform: span %3 (%4), u %5, e_max %6 mm/N, e_min %7 mm/N")
                       .arg(u.assessedSpans)
                       .arg(u.meanU, 0, 'f', 3)
                       .arg(worst->span)
                       .arg(qs(worst->wire))
                       .arg(worst->u, 0, 'f', 3)
                       .arg(1000.0 * worst->eMax, 0, 'f', 3)
                       .arg(1000.0 * worst->eMin, 0, 'f', 3);
    return text;
}

void fillElasticity(ChartView* chart, const JobResult* result) {
    if (!result) {
        return;
    }
    for (const ElasticityCurve& c : result->elasticity) {
        QList<QPointF> points;
        for (std::size_t i = 0; i < c.x.size(); ++i) {
            points.append(QPointF(c.x[i], 1000.0 * c.elasticity[i]));
        }
        chart->addSeries(qs(c.wire), points);
    }
    markLine(chart, result->mesh);
    chart->setYFromZero(true);
    if (result->uniformity) {
        chart->setNote(uniformityText(*result->uniformity));
    }
}

// Supports of the line (m, sorted, those closer than 0.5 m merged: sections that overlap).
std::vector<double> supportPositions(const Mesh& mesh) {
    std::vector<double> xs;
    for (const std::vector<double>& section : mesh.sectionSupportX) {
        xs.insert(xs.end(), section.begin(), section.end());
    }
    std::sort(xs.begin(), xs.end());
    std::vector<double> merged;
    for (double x : xs) {
        if (merged.empty() || x - merged.back() > 0.5) {
            merged.push_back(x);
        }
    }
    return merged;
}

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0.0;
    }
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2), values.end());
    return values[values.size() / 2];
}

// The line from its first to its last support (m): the x range of the charts along the track,
// not widened to round numbers (1210 m stays 1210 m, not 1500 m).
std::optional<std::pair<double, double>> lineExtent(const Mesh& mesh) {
    const std::vector<double> supports = supportPositions(mesh);
    if (supports.size() < 2) {
        return std::nullopt;
    }
    return std::pair(supports.front(), supports.back());
}

// Typical dropper spacing (m): the median distance between neighbouring droppers on one wire.
double dropperSpacing(const Mesh& mesh) {
    std::map<int, std::vector<double>> byWire;
    for (const MeshDropper& d : mesh.droppers) {
        byWire[d.lowerWire].push_back(d.x);
    }
    std::vector<double> gaps;
    for (auto& [wire, xs] : byWire) {
        std::sort(xs.begin(), xs.end());
        for (std::size_t i = 1; i < xs.size(); ++i) {
            if (xs[i] - xs[i - 1] > 1e-6) {
                gaps.push_back(xs[i] - xs[i - 1]);
            }
        }
    }
    return median(gaps);
}

} // namespace

// Span numbers between the supports on the top edge, dropper ticks on the bottom edge.
void markLine(ChartView* chart, const Mesh& mesh) {
    const std::vector<double> supports = supportPositions(mesh);
    QStringList spans;
    for (std::size_t i = 1; i < supports.size(); ++i) {
        spans << QString::number(i);
    }
    chart->setTopLabels(supports, spans);
    std::vector<double> droppers;
    for (const MeshDropper& d : mesh.droppers) {
        droppers.push_back(d.x);
    }
    chart->addBottomTicks(tr("droppers"), droppers, QColor(70, 70, 70));
    chart->setPreferredRange(lineExtent(mesh), std::nullopt);
}

namespace {

// Low and high end of the y range to show by default: the values inside the analysis section
// (without the spikes where a pantograph reaches an anchor) or, for a whole-run section, the
// 0.5 % and 99.5 % quantiles; never above 0 at the low end, so that contact loss (0 N) shows.
// The force axis over the whole line, not only the analysis section (peaks outside it are
// shown too): from 0 N (contact loss) to the 99.5 % quantile of the samples in view with room
// above it, so that the few samples where the pantograph runs onto a fixed anchor at the line's
// end (up to several times Fm over the last metre or two) do not flatten the rest of the curve.
std::pair<double, double> forceRange(const std::vector<QList<QPointF>>& curves) {
    std::vector<double> values;
    for (const QList<QPointF>& curve : curves) {
        for (const QPointF& p : curve) {
            if (std::isfinite(p.y())) {
                values.push_back(p.y());
            }
        }
    }
    if (values.empty()) {
        return {0.0, 1.0};
    }
    std::sort(values.begin(), values.end());
    const auto at = [&](double share) {
        return values[static_cast<std::size_t>(share * static_cast<double>(values.size() - 1))];
    };
    const double lo = std::min(0.0, values.front());
    const double hi = at(0.995);
    return {lo, hi + 0.1 * (hi - lo)};
}

// One colour per pantograph on every contact chart, whether in its own panel or all in one.
QColor pantographColour(std::size_t k) {
    static const QColor colours[] = {QColor(31, 119, 180), QColor(214, 39, 40), QColor(44, 160, 44),
                                     QColor(148, 103, 189), QColor(140, 86, 75)};
    return colours[k % std::size(colours)];
}

void fillContactForce(ChartView* chart, const Model& model, const JobResult* result, const ChartOptions& options) {
    if (!result || !result->contact) {
        return;
    }
    const post::ContactAnalysis& contact = *result->contact;
    std::vector<QList<QPointF>> shown;
    auto curve = [](const std::vector<double>& x, const std::vector<double>& y) {
        const size_t n = std::min(x.size(), y.size());
        QList<QPointF> points;
        points.reserve(static_cast<qsizetype>(n));
        for (size_t i = 0; i < n; ++i) {
            points.append(QPointF(x[i], y[i]));
        }
        return points;
    };
    for (std::size_t k = 0; k < contact.pantographs.size(); ++k) {
        if (options.pantograph >= 0 && static_cast<std::size_t>(options.pantograph) != k) {
            continue;
        }
        const post::PantographAnalysis& p = contact.pantographs[k];
        if (options.rawForce || p.bands.empty()) {
            shown.push_back(curve(p.position, p.rawForce));
            QLineSeries* raw = chart->addSeries(tr("%1 raw").arg(qs(p.name)), shown.back());
            QPen pen = raw->pen();
            pen.setWidthF(1.0);
            pen.setColor(pantographColour(k).lighter(150));
            raw->setPen(pen);
        }
    }
    // the filtered curves last, so that they are drawn in front
    for (std::size_t k = 0; k < contact.pantographs.size(); ++k) {
        const post::PantographAnalysis& p = contact.pantographs[k];
        if ((options.pantograph >= 0 && static_cast<std::size_t>(options.pantograph) != k) || p.bands.empty()) {
            continue;
        }
        const post::BandSignal& band = p.bands.front();
        shown.push_back(curve(p.position, band.force));
        QLineSeries* series = chart->addSeries(
            tr("%1 %2-%3 Hz").arg(qs(p.name)).arg(band.band.low).arg(band.band.high), shown.back());
        QPen pen = series->pen();
        pen.setWidthF(2.0);
        pen.setColor(pantographColour(k));
        series->setPen(pen);
    }
    markLine(chart, result->mesh);
    chart->setYFromZero(true); // a force: 0 N is contact loss
    // the section is shaded only when the model limits it (else it is the whole run)
    const bool limited = model.analysis.from.has_value() || model.analysis.to.has_value();
    double from = 0.0, to = 0.0;
    if (!contact.pantographs.empty()) {
        from = contact.pantographs.front().from;
        to = contact.pantographs.front().to;
    }
    if (limited && to > from) {
        chart->addBand(tr("analysis section %1-%2 m").arg(from).arg(to), from, to);
    }
    chart->setPreferredRange(lineExtent(result->mesh), forceRange(shown));
}

void fillHistogram(ChartView* chart, const JobResult* result) {
    if (!result || !result->contact) {
        return;
    }
    chart->setYFromZero(true);
    for (const post::PantographAnalysis& p : result->contact->pantographs) {
        const post::Histogram& h = p.histogram;
        size_t total = 0;
        for (size_t count : h.counts) {
            total += count;
        }
        if (total == 0) {
            continue;
        }
        // the bars as one filled outline from 0
        QList<QPointF> points;
        double x = h.start;
        points.append(QPointF(x, 0.0));
        for (size_t count : h.counts) {
            const double share = 100.0 * static_cast<double>(count) / static_cast<double>(total);
            points.append(QPointF(x, share));
            points.append(QPointF(x + h.binWidth, share));
            x += h.binWidth;
        }
        points.append(QPointF(x, 0.0));
        chart->addArea(qs(p.name), points);
    }
    chart->setNote(contactStatisticsText(*result));
}

constexpr double kSpectrumShownHz = 30.0; // the default x range: the 0-20 Hz band and a margin

void fillSpectrum(ChartView* chart, const Model& model, const JobResult* result) {
    if (!result || !result->contact) {
        return;
    }
    for (const post::PantographAnalysis& p : result->contact->pantographs) {
        QList<QPointF> points;
        const size_t n = std::min(p.psd.frequency.size(), p.psd.value.size());
        for (size_t i = 1; i < n; ++i) { // without the mean (0 Hz)
            points.append(QPointF(p.psd.frequency[i], p.psd.value[i]));
        }
        chart->addSeries(qs(p.name), points);
    }
    // passing frequencies: v / span length and v / dropper spacing, with their harmonics
    const double speed = model.train.speed; // m/s
    std::vector<double> gaps;
    const std::vector<double> supports = supportPositions(result->mesh);
    for (std::size_t i = 1; i < supports.size(); ++i) {
        gaps.push_back(supports[i] - supports[i - 1]);
    }
    const double span = median(gaps);
    const double spacing = dropperSpacing(result->mesh);
    if (speed > 0.0 && span > 0.0) {
        chart->addVerticalLines(tr("span passing v/L = %1 Hz (L = %2 m)").arg(speed / span, 0, 'f', 2).arg(span, 0, 'f', 1),
                                {speed / span}, QColor(40, 120, 40), Qt::DashLine);
    }
    if (speed > 0.0 && spacing > 0.0) {
        chart->addVerticalLines(tr("dropper passing v/d = %1 Hz (d = %2 m)")
                                    .arg(speed / spacing, 0, 'f', 2)
                                    .arg(spacing, 0, 'f', 1),
                                {speed / spacing}, QColor(170, 40, 40), Qt::DashLine);
    }
    chart->setPreferredRange(std::pair(0.0, kSpectrumShownHz), std::nullopt);
}

void fillUplift(ChartView* chart, const Model& model, const JobResult* result) {
    if (!result || !result->contact) {
        return;
    }
    const bool several = result->contact->pantographs.size() > 1;
    std::map<std::string, QList<QPointF>> byWire;
    for (const SupportUplift& uplift : result->contact->supportUplift) {
        byWire[uplift.wire].append(QPointF(uplift.x, 1000.0 * uplift.maxUplift));
    }
    for (auto& [wire, points] : byWire) {
        std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
        const QString name = several ? tr("%1, largest of all pantographs").arg(qs(wire)) : qs(wire);
        QLineSeries* line = chart->addSeries(name, points);
        if (several) {
            QPen pen = line->pen();
            pen.setColor(QColor(60, 60, 60));
            pen.setWidthF(2.5);
            line->setPen(pen);
        } else {
            chart->addScatter(tr("%1 supports").arg(qs(wire)), points);
        }
    }
    QStringList notes;
    if (several) {
        // each pantograph's own uplift as it passes each support
        for (const PantographSupportUplift& p : supportUpliftPerPantograph(model, *result)) {
            std::map<std::string, QList<QPointF>> wires;
            for (const SupportPassUplift& u : p.supports) {
                wires[u.wire].append(QPointF(u.x, 1000.0 * u.uplift));
            }
            for (auto& [wire, points] : wires) {
                std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
                chart->addScatter(byWire.size() > 1 ? tr("%1 passing, %2").arg(qs(p.pantograph), qs(wire))
                                                    : tr("%1 passing").arg(qs(p.pantograph)),
                                  points);
            }
            notes << tr("%1: %2 mm").arg(qs(p.pantograph)).arg(1000.0 * p.maxInSection, 0, 'f', 1);
        }
    }
    const bool limited = model.analysis.from.has_value() || model.analysis.to.has_value();
    if (limited && !result->contact->pantographs.empty()) {
        const post::PantographAnalysis& first = result->contact->pantographs.front();
        if (first.to > first.from) {
            chart->addBand(tr("analysis section"), first.from, first.to);
        }
    }
    chart->setYFromZero(true);
    chart->setPreferredRange(lineExtent(result->mesh), std::nullopt);
    QString note = tr("largest uplift at a support in the section: %1 mm")
                       .arg(1000.0 * result->contact->maxUpliftAtSupports, 0, 'f', 1);
    if (!notes.isEmpty()) {
        note += tr("\nas each pantograph passes: ") + notes.join(QStringLiteral(", "));
    }
    chart->setNote(note);
}

// The static height (m) of wire `name` at x, or NaN off the wire.
double staticHeight(const JobResult& result, const std::string& name, double x) {
    const Mesh& mesh = result.mesh;
    const int wire = mesh.findWire(name, x);
    int segment = 0;
    double w2 = 0.0;
    if (wire < 0 || !mesh.locate(wire, x, segment, w2)) {
        return std::nan("");
    }
    const std::vector<int>& nodes = mesh.wires[static_cast<std::size_t>(wire)].nodes;
    const auto z = [&](int i) { return result.statics.positions[static_cast<std::size_t>(nodes[static_cast<std::size_t>(i)])].z(); };
    return (1.0 - w2) * z(segment) + w2 * z(segment + 1);
}

} // namespace

std::vector<PantographSupportUplift> supportUpliftPerPantograph(const Model& model, const JobResult& result) {
    std::vector<PantographSupportUplift> out;
    if (!result.contact) {
        return out;
    }
    for (std::size_t k = 0; k < result.contact->pantographs.size(); ++k) {
        const post::PantographAnalysis& p = result.contact->pantographs[k];
        double kc = 50000.0; // N/m, the default penalty stiffness when the model is not found
        if (k < model.train.pantographs.size()) {
            for (const PantographModel& m : model.pantographModels) {
                if (m.name == model.train.pantographs[k].model) {
                    kc = m.contactStiffness;
                }
            }
        }
        PantographSupportUplift entry{p.name, {}, 0.0};
        const std::size_t n = std::min({p.position.size(), p.headHeight.size(), p.rawForce.size()});
        for (const SupportUplift& u : result.contact->supportUplift) {
            const auto wireIt = std::find(p.wireNames.begin(), p.wireNames.end(), u.wire);
            const std::vector<double>* force = &p.rawForce;
            if (wireIt != p.wireNames.end()) {
                force = &p.wireForce[static_cast<std::size_t>(wireIt - p.wireNames.begin())];
            }
            // the two samples around the support, interpolated linearly in position
            for (std::size_t i = 1; i < n && i < force->size(); ++i) {
                const double a = p.position[i - 1], b = p.position[i];
                if ((u.x - a) * (u.x - b) > 0.0 || a == b) {
                    continue;
                }
                const double w = (u.x - a) / (b - a);
                const double f = (1.0 - w) * (*force)[i - 1] + w * (*force)[i];
                const double head = (1.0 - w) * p.headHeight[i - 1] + w * p.headHeight[i];
                const double z = staticHeight(result, u.wire, u.x);
                if (f > 0.0 && std::isfinite(z)) {
                    const bool in = u.x >= p.from && u.x <= p.to;
                    entry.supports.push_back({u.wire, u.x, head - f / kc - z, in});
                    if (in) {
                        entry.maxInSection = std::max(entry.maxInSection, head - f / kc - z);
                    }
                }
                break;
            }
        }
        out.push_back(std::move(entry));
    }
    return out;
}

QString chartTabName(ResultChart which) {
    switch (which) {
    case ResultChart::ProbeDisplacement: return tr("Probe displacement");
    case ResultChart::ProbeVelocity: return tr("Probe velocity");
    case ResultChart::WireHeights: return tr("Wire heights");
    case ResultChart::DropperLengths: return tr("Dropper lengths");
    case ResultChart::DropperForces: return tr("Dropper forces");
    case ResultChart::Elasticity: return tr("Elasticity");
    case ResultChart::ContactForce: return tr("Contact force");
    case ResultChart::ForceHistogram: return tr("Histogram");
    case ResultChart::ForceSpectrum: return tr("Spectrum");
    case ResultChart::SupportUplift: return tr("Uplift at supports");
    case ResultChart::Count: break;
    }
    return QString();
}

bool chartHasData(ResultChart which, const JobResult& result) {
    switch (which) {
    case ResultChart::ProbeDisplacement:
    case ResultChart::ProbeVelocity: return result.dynamics && !result.dynamics->probes.empty();
    case ResultChart::ContactForce:
    case ResultChart::ForceHistogram:
    case ResultChart::ForceSpectrum: return result.contact && !result.contact->pantographs.empty();
    case ResultChart::SupportUplift: return result.contact && !result.contact->supportUplift.empty();
    default: return true;
    }
}

QString contactStatisticsText(const JobResult& result) {
    if (!result.contact) {
        return QString();
    }
    QStringList lines;
    for (std::size_t k = 0; k < result.contact->pantographs.size(); ++k) {
        const post::PantographAnalysis& p = result.contact->pantographs[k];
        const post::ForceStatistics& s = p.statistics;
        // with the error estimate: "27.9 ± 0.1"
        const post::ForceStatistics* e = result.errorEstimate && k < result.errorEstimate->pantographs.size()
                                             ? &result.errorEstimate->pantographs[k].error
                                             : nullptr;
        auto v = [e](double value, double post::ForceStatistics::*field, int decimals = 1) {
            QString text = QString::number(value, 'f', decimals);
            if (e) {
                text += QStringLiteral(" ± ") + QString::number(e->*field, 'f', decimals);
            }
            return text;
        };
        using S = post::ForceStatistics;
        lines << tr("%1 (%2-%3 m):").arg(qs(p.name)).arg(p.from, 0, 'f', 0).arg(p.to, 0, 'f', 0);
        lines << tr("  Fm %1 N   σ %2 N").arg(v(s.mean, &S::mean), v(s.std, &S::std));
        lines << tr("  Fm + 3σ %1 N   Fm − 3σ %2 N").arg(v(s.statMax, &S::statMax), v(s.statMin, &S::statMin));
        lines << tr("  max %1 N   min %2 N").arg(v(s.max, &S::max), v(s.min, &S::min));
        lines << tr("  contact loss %1 %").arg(v(p.contactLossPercent, &S::contactLossPercent, 2));
    }
    return lines.join('\n');
}

void fillChart(ChartView* chart, ResultChart which, const Model& model, const JobResult* result,
               const ChartOptions& options) {
    switch (which) {
    case ResultChart::ProbeDisplacement:
        chart->clearSeries(tr("Probe displacement"), tr("time t [s]"), tr("vertical displacement uz [m]"));
        fillProbes(chart, result, false);
        break;
    case ResultChart::ProbeVelocity:
        chart->clearSeries(tr("Probe velocity"), tr("time t [s]"), tr("vertical velocity vz [m/s]"));
        fillProbes(chart, result, true);
        break;
    case ResultChart::WireHeights:
        chart->clearSeries(tr("Static wire heights"), tr("x [m]"), tr("height z [m]"));
        fillWireHeights(chart, result);
        break;
    case ResultChart::DropperLengths:
        chart->clearSeries(tr("Dropper unstretched lengths"), tr("x [m]"), tr("length l0 [m]"));
        fillDroppers(chart, result, false);
        break;
    case ResultChart::DropperForces:
        chart->clearSeries(tr("Static dropper forces"), tr("x [m]"), tr("force [N]"));
        fillDroppers(chart, result, true);
        break;
    case ResultChart::Elasticity:
        chart->clearSeries(tr("Static elasticity (uplift per unit force)"), tr("x [m]"), tr("elasticity [mm/N]"));
        fillElasticity(chart, result);
        break;
    case ResultChart::ContactForce: {
        QString title = tr("Contact force along the track");
        if (result && result->contact && result->contact->pantographs.size() > 1 && options.pantograph >= 0 &&
            static_cast<std::size_t>(options.pantograph) < result->contact->pantographs.size()) {
            title = tr("Contact force of %1 (%2 of %3)")
                        .arg(qs(result->contact->pantographs[static_cast<std::size_t>(options.pantograph)].name))
                        .arg(options.pantograph + 1)
                        .arg(result->contact->pantographs.size());
        }
        chart->clearSeries(title, tr("pantograph position x [m]"), tr("contact force [N]"));
        fillContactForce(chart, model, result, options);
        break;
    }
    case ResultChart::ForceHistogram:
        chart->clearSeries(tr("Contact force histogram (filtered, analysis section)"), tr("contact force [N]"),
                           tr("share of samples [%]"));
        fillHistogram(chart, result);
        break;
    case ResultChart::ForceSpectrum:
        chart->clearSeries(tr("Contact force spectrum (Welch PSD, analysis section)"), tr("frequency f [Hz]"),
                           tr("PSD [N²/Hz]"), true);
        fillSpectrum(chart, model, result);
        break;
    case ResultChart::SupportUplift:
        chart->clearSeries(tr("Largest uplift at the contact-wire supports"), tr("x [m]"), tr("uplift [mm]"));
        fillUplift(chart, model, result);
        break;
    case ResultChart::Count:
        break;
    }
    chart->finish();
}

} // namespace catenary::ui
