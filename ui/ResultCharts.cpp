#include "ResultCharts.h"

#include "ChartView.h"

#include "model/Model.h"
#include "run/Job.h"

#include <QCoreApplication>
#include <QLineSeries>
#include <QPen>

#include <algorithm>
#include <cmath>
#include <map>

namespace catenary::ui {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("ResultCharts", text); }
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
    for (const MeshWire& wire : result->mesh.wires) {
        QList<QPointF> points;
        for (int node : wire.nodes) {
            if (node >= 0 && node < static_cast<int>(positions.size())) {
                points.append(QPointF(positions[node].x(), positions[node].z()));
            }
        }
        chart->addSeries(qs(wire.name), points);
    }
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
}

void fillContactForce(ChartView* chart, const Model& model, const JobResult* result) {
    if (!result || !result->contact) {
        return;
    }
    const post::ContactAnalysis& contact = *result->contact;
    for (const post::PantographAnalysis& p : contact.pantographs) {
        const size_t n = std::min(p.position.size(), p.rawForce.size());
        QList<QPointF> raw;
        raw.reserve(static_cast<qsizetype>(n));
        for (size_t i = 0; i < n; ++i) {
            raw.append(QPointF(p.position[i], p.rawForce[i]));
        }
        QLineSeries* rawSeries = chart->addSeries(tr("%1 raw").arg(qs(p.name)), raw);
        QPen pen = rawSeries->pen();
        pen.setWidthF(1.0);
        rawSeries->setPen(pen);
        if (!p.bands.empty()) {
            const post::BandSignal& band = p.bands.front();
            const size_t m = std::min(p.position.size(), band.force.size());
            QList<QPointF> filtered;
            filtered.reserve(static_cast<qsizetype>(m));
            for (size_t i = 0; i < m; ++i) {
                filtered.append(QPointF(p.position[i], band.force[i]));
            }
            QLineSeries* series = chart->addSeries(
                tr("%1 %2-%3 Hz").arg(qs(p.name)).arg(band.band.low).arg(band.band.high), filtered);
            QPen bandPen = series->pen();
            bandPen.setWidthF(2.0);
            series->setPen(bandPen);
        }
    }
    // the section is shaded only when the model limits it (else it is the whole run)
    const bool limited = model.analysis.from.has_value() || model.analysis.to.has_value();
    if (limited && !contact.pantographs.empty()) {
        const post::PantographAnalysis& first = contact.pantographs.front();
        if (first.to > first.from) {
            chart->addBand(tr("analysis section %1-%2 m").arg(first.from).arg(first.to), first.from, first.to);
        }
    }
}

void fillHistogram(ChartView* chart, const JobResult* result) {
    if (!result || !result->contact) {
        return;
    }
    for (const post::PantographAnalysis& p : result->contact->pantographs) {
        const post::Histogram& h = p.histogram;
        size_t total = 0;
        for (size_t count : h.counts) {
            total += count;
        }
        if (total == 0) {
            continue;
        }
        // outline of the bars: a step line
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
        chart->addSeries(qs(p.name), points);
    }
    chart->setNote(contactStatisticsText(*result));
}

void fillSpectrum(ChartView* chart, const JobResult* result) {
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
}

void fillUplift(ChartView* chart, const Model& model, const JobResult* result) {
    if (!result || !result->contact) {
        return;
    }
    std::map<std::string, QList<QPointF>> byWire;
    for (const SupportUplift& uplift : result->contact->supportUplift) {
        byWire[uplift.wire].append(QPointF(uplift.x, 1000.0 * uplift.maxUplift));
    }
    for (auto& [wire, points] : byWire) {
        std::sort(points.begin(), points.end(), [](const QPointF& a, const QPointF& b) { return a.x() < b.x(); });
        chart->addSeries(qs(wire), points);
        chart->addScatter(tr("%1 supports").arg(qs(wire)), points);
    }
    const bool limited = model.analysis.from.has_value() || model.analysis.to.has_value();
    if (limited && !result->contact->pantographs.empty()) {
        const post::PantographAnalysis& first = result->contact->pantographs.front();
        if (first.to > first.from) {
            chart->addBand(tr("analysis section"), first.from, first.to);
        }
    }
    chart->setNote(tr("largest uplift at a support in the section: %1 mm")
                       .arg(1000.0 * result->contact->maxUpliftAtSupports, 0, 'f', 1));
}

} // namespace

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
    for (const post::PantographAnalysis& p : result.contact->pantographs) {
        const post::ForceStatistics& s = p.statistics;
        lines << tr("%1 (%2-%3 m):").arg(qs(p.name)).arg(p.from, 0, 'f', 0).arg(p.to, 0, 'f', 0);
        lines << tr("  Fm %1 N   sigma %2 N").arg(s.mean, 0, 'f', 1).arg(s.std, 0, 'f', 1);
        lines << tr("  Fm+3s %1 N   Fm-3s %2 N").arg(s.statMax, 0, 'f', 1).arg(s.statMin, 0, 'f', 1);
        lines << tr("  max %1 N   min %2 N").arg(s.max, 0, 'f', 1).arg(s.min, 0, 'f', 1);
        lines << tr("  contact loss %1 %").arg(p.contactLossPercent, 0, 'f', 2);
    }
    return lines.join('\n');
}

void fillChart(ChartView* chart, ResultChart which, const Model& model, const JobResult* result) {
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
    case ResultChart::ContactForce:
        chart->clearSeries(tr("Contact force along the track"), tr("pantograph position x [m]"),
                           tr("contact force [N]"));
        fillContactForce(chart, model, result);
        break;
    case ResultChart::ForceHistogram:
        chart->clearSeries(tr("Contact force histogram (filtered, analysis section)"), tr("contact force [N]"),
                           tr("share of samples [%]"));
        fillHistogram(chart, result);
        break;
    case ResultChart::ForceSpectrum:
        chart->clearSeries(tr("Contact force spectrum (Welch PSD, analysis section)"), tr("frequency f [Hz]"),
                           tr("PSD [N²/Hz]"), true);
        fillSpectrum(chart, result);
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
