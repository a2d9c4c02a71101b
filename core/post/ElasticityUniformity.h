#pragma once
// Uniformity of the contact wires' static elasticity span by span (docs/theory.md, "Elasticity
// uniformity"): e_max, e_min and e_mean over the samples of each span, u = (e_max - e_min) /
// (e_max + e_min) and e_max / e_min, and the line's worst and mean values over the spans of the
// analysis section.

#include "statics/StaticSolver.h"

#include <optional>
#include <string>
#include <vector>

namespace catenary {
struct Model;
}

namespace catenary::post {

struct SpanUniformity {
    std::string section;
    std::string wire;
    int span = 0;       // counted from 1 within the section
    double from = 0.0;  // m, the span's first support
    double to = 0.0;    // m, the span's last support
    double eMax = 0.0;  // m/N
    double eMin = 0.0;  // m/N
    double eMean = 0.0; // m/N, mean over the samples in the span (both supports included)
    double u = 0.0;     // (e_max - e_min) / (e_max + e_min)
    double ratio = 0.0; // e_max / e_min (infinity when e_min is 0)
    int samples = 0;
    bool inAnalysis = false; // counted in the line's values
};

struct ElasticityUniformity {
    std::vector<SpanUniformity> spans;
    // Over the spans with inAnalysis (every span when the model has no analysis section):
    double worstU = 0.0;
    double meanU = 0.0;
    double worstRatio = 0.0;
    double meanRatio = 0.0;
    int assessedSpans = 0;
    // How the curves were sampled (uniformityElasticity): spacing, and whether every support and
    // mid-span is a sample; when not, the largest distance of one from its nearest sample.
    double sampleSpacing = 0.0; // m
    bool supportsSampled = true;
    double maxSampleOffset = 0.0; // m
};

// The supports of the section a contact-wire curve belongs to.
struct CurveSupports {
    std::string section;
    std::vector<double> supportX; // m, increasing
};

// Per span of each curve (curves[i] on supports[i]); a sample belongs to every span whose
// supports enclose it (a support sample to both of its spans). A span is in the analysis
// section when its mid-span lies in [from, to] (ends included); without from/to every span is.
// Throws catenary::Error when the lists differ in size or a span holds no sample.
ElasticityUniformity elasticityUniformity(const std::vector<ElasticityCurve>& curves,
                                          const std::vector<CurveSupports>& supports,
                                          std::optional<double> from = std::nullopt,
                                          std::optional<double> to = std::nullopt);

// The sampling of staticElasticity that places a sample on every support and mid-span of every
// contact wire: a spacing (m) dividing every such distance from the wire's start (in whole
// millimetres), at most `target` (m) or coarser where more than `maxPoints` samples per wire
// would be needed; when even the supports and mid-spans alone need more, or a distance is not a
// whole number of millimetres, the spacing of `maxPoints` samples on the longest wire
// (aligned = false).
struct UniformitySampling {
    double spacing = 0.0; // m
    int maxPoints = 0;
    bool aligned = false;
};
UniformitySampling uniformitySampling(const Mesh& mesh, double target = 1.0, int maxPoints = 5000);

// The elasticity curves of `statics` on uniformitySampling(mesh) and their uniformity per span
// (the analysis section of the model). The samples are bounded by the mesh size (samples x
// nodes <= 1e8); when they cannot be aligned within that, `runCurves` (the run's own curves,
// JobResult::elasticity) are used and maxSampleOffset says how far a support or mid-span is from
// a sample. `mesh` is copied: staticElasticity may touch it.
ElasticityUniformity uniformityOfStatics(const Model& model, const Mesh& mesh, const StaticResult& statics,
                                         const std::vector<ElasticityCurve>& runCurves);

} // namespace catenary::post
