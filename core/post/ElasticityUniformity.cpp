#include "post/ElasticityUniformity.h"

#include "io/ModelError.h"
#include "model/Model.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace catenary::post {

namespace {

constexpr double kOnSupport = 1e-6; // m: a sample this close to a support counts as on it

// The span's extremes and mean over the samples from one support to the next.
SpanUniformity spanOf(const ElasticityCurve& curve, double from, double to) {
    SpanUniformity s;
    s.from = from;
    s.to = to;
    s.eMax = -std::numeric_limits<double>::infinity();
    s.eMin = std::numeric_limits<double>::infinity();
    double sum = 0.0;
    for (std::size_t i = 0; i < curve.x.size(); ++i) {
        if (curve.x[i] < from - kOnSupport || curve.x[i] > to + kOnSupport) {
            continue;
        }
        const double e = curve.elasticity[i];
        s.eMax = std::max(s.eMax, e);
        s.eMin = std::min(s.eMin, e);
        sum += e;
        ++s.samples;
    }
    if (s.samples == 0) {
        throw Error("elasticity uniformity: no sample of wire '" + curve.wire +
                    "' between x = " + std::to_string(from) + " and " + std::to_string(to) + " m");
    }
    s.eMean = sum / s.samples;
    if (!(s.eMax > 0.0)) { // held all along the span (no free node): no elasticity, no uniformity
        s.u = std::numeric_limits<double>::quiet_NaN();
        s.ratio = std::numeric_limits<double>::quiet_NaN();
        return s;
    }
    s.u = (s.eMax - s.eMin) / (s.eMax + s.eMin);
    s.ratio = s.eMin > 0.0 ? s.eMax / s.eMin : std::numeric_limits<double>::infinity();
    return s;
}

// The distances (m) from the wire's start that must be samples: every support and mid-span.
std::vector<double> requiredOffsets(const std::vector<double>& supportX) {
    std::vector<double> offsets;
    for (std::size_t k = 0; k < supportX.size(); ++k) {
        offsets.push_back(supportX[k] - supportX.front());
        if (k + 1 < supportX.size()) {
            offsets.push_back(0.5 * (supportX[k] + supportX[k + 1]) - supportX.front());
        }
    }
    return offsets;
}

// Whole millimetres of a distance, or -1 when it is not a whole number of millimetres.
std::int64_t wholeMillimetres(double metres) {
    const double mm = 1000.0 * metres;
    const double rounded = std::round(mm);
    return std::abs(mm - rounded) <= 1e-6 * std::max(1.0, std::abs(mm)) ? static_cast<std::int64_t>(rounded)
                                                                        : -1;
}

} // namespace

ElasticityUniformity elasticityUniformity(const std::vector<ElasticityCurve>& curves,
                                          const std::vector<CurveSupports>& supports,
                                          std::optional<double> from, std::optional<double> to) {
    if (curves.size() != supports.size()) {
        throw Error("elasticity uniformity: " + std::to_string(curves.size()) + " curves but " +
                    std::to_string(supports.size()) + " support lists");
    }
    ElasticityUniformity result;
    double sumU = 0.0, sumRatio = 0.0;
    for (std::size_t c = 0; c < curves.size(); ++c) {
        const std::vector<double>& xs = supports[c].supportX;
        for (std::size_t k = 0; k + 1 < xs.size(); ++k) {
            SpanUniformity s = spanOf(curves[c], xs[k], xs[k + 1]);
            s.section = supports[c].section;
            s.wire = curves[c].wire;
            s.span = static_cast<int>(k) + 1;
            const double mid = 0.5 * (s.from + s.to);
            s.inAnalysis = (!from || mid >= *from) && (!to || mid <= *to);
            if (s.inAnalysis && std::isfinite(s.u)) {
                result.worstU = std::max(result.worstU, s.u);
                result.worstRatio = std::max(result.worstRatio, s.ratio);
                sumU += s.u;
                sumRatio += s.ratio;
                ++result.assessedSpans;
            }
            result.spans.push_back(std::move(s));
        }
    }
    if (result.assessedSpans > 0) {
        result.meanU = sumU / result.assessedSpans;
        result.meanRatio = sumRatio / result.assessedSpans;
    }
    return result;
}

UniformitySampling uniformitySampling(const Mesh& mesh, double target, int maxPoints) {
    // The greatest common divisor (whole mm) of every support and mid-span distance from the
    // start of its wire; 0 when one of them is not a whole number of millimetres.
    std::int64_t gcd = 0;
    bool whole = true;
    double longest = 0.0;
    for (const MeshWire& w : mesh.wires) {
        if (w.role != WireRole::Contact) {
            continue;
        }
        longest = std::max(longest, w.xEnd - w.xStart);
        for (const double d : requiredOffsets(mesh.sectionSupportX[static_cast<std::size_t>(w.section)])) {
            const std::int64_t mm = wholeMillimetres(d);
            whole = whole && mm >= 0;
            gcd = mm > 0 ? std::gcd(gcd, mm) : gcd;
        }
    }
    UniformitySampling s;
    if (whole && gcd > 0) {
        // `unit` divided in `parts`: as many as reach `target`, as few as `maxPoints` asks
        const double unit = 1e-3 * static_cast<double>(gcd);
        const double units = std::round(longest / unit);
        const double parts = std::min(std::ceil(unit / target - 1e-9), std::floor(maxPoints / units));
        if (parts >= 1.0) {
            const double spacing = unit / parts;
            // a hair above the spacing: staticElasticity's ceil(length / spacing) is then exactly
            // the whole number of spacings, not one more from rounding
            return {spacing * (1.0 + 1e-9), static_cast<int>(units * parts), true};
        }
    }
    s.maxPoints = maxPoints;
    s.spacing = std::max(longest / maxPoints, 1e-3);
    s.aligned = false;
    return s;
}

ElasticityUniformity uniformityOfStatics(const Model& model, const Mesh& mesh, const StaticResult& statics,
                                         const std::vector<ElasticityCurve>& runCurves) {
    // Each sample is one solve with the whole band: samples x nodes stays below kWork (about
    // 1 s on the 22-span etalon); a line too long for a sample on each support and mid-span
    // within it keeps the run's own curves.
    constexpr double kWork = 1e8;
    const int maxPoints = static_cast<int>(
        std::clamp(kWork / std::max(1.0, static_cast<double>(mesh.nodes.size())), 1.0, 5000.0));
    const UniformitySampling sampling = uniformitySampling(mesh, 1.0, maxPoints);
    std::vector<ElasticityCurve> curves = runCurves;
    if (sampling.aligned) {
        Mesh copy = mesh;
        curves = staticElasticity(model, copy, statics, sampling.spacing, sampling.maxPoints);
    }
    std::vector<CurveSupports> supports; // in the order of staticElasticity: the contact wires of the mesh
    double maxOffset = 0.0;
    for (const MeshWire& w : mesh.wires) {
        if (w.role != WireRole::Contact) {
            continue;
        }
        const std::vector<double>& xs = mesh.sectionSupportX[static_cast<std::size_t>(w.section)];
        supports.push_back({model.sections[static_cast<std::size_t>(w.section)].name, xs});
        const ElasticityCurve& curve = curves[supports.size() - 1];
        for (const double d : requiredOffsets(xs)) {
            const double x = xs.front() + d;
            const auto nearest = std::min_element(curve.x.begin(), curve.x.end(), [x](double a, double b) {
                return std::abs(a - x) < std::abs(b - x);
            });
            maxOffset = std::max(maxOffset, nearest == curve.x.end() ? 0.0 : std::abs(*nearest - x));
        }
    }
    ElasticityUniformity result =
        elasticityUniformity(curves, supports, model.analysis.from, model.analysis.to);
    result.sampleSpacing = 0.0;
    for (const ElasticityCurve& c : curves) {
        for (std::size_t i = 1; i < c.x.size(); ++i) {
            result.sampleSpacing = std::max(result.sampleSpacing, c.x[i] - c.x[i - 1]);
        }
    }
    result.maxSampleOffset = maxOffset;
    result.supportsSampled = maxOffset <= kOnSupport;
    return result;
}

} // namespace catenary::post
