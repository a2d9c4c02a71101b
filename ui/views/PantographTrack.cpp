#include "PantographTrack.h"

#include "dynamics/DynamicResult.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace catenary::ui {

int leadingPantograph(const DynamicResult& d) {
    int best = -1;
    double bestX = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(d.pantographs.size()); ++i) {
        const PantographHistory& p = d.pantographs[static_cast<std::size_t>(i)];
        if (!p.position.empty() && p.position.front() > bestX) {
            bestX = p.position.front();
            best = i;
        }
    }
    return best;
}

PantographAt pantographAt(const DynamicResult& d, int index, double t) {
    PantographAt at;
    if (index < 0 || index >= static_cast<int>(d.pantographs.size()) || d.timeStep <= 0.0) {
        return at;
    }
    const PantographHistory& p = d.pantographs[static_cast<std::size_t>(index)];
    const std::size_t n = std::min({p.position.size(), p.headHeight.size(), p.force.size()});
    if (n == 0) {
        return at;
    }
    const double k = std::clamp(t / d.timeStep, 0.0, static_cast<double>(n - 1));
    const auto i0 = static_cast<std::size_t>(std::floor(k));
    const std::size_t i1 = std::min(i0 + 1, n - 1);
    const double w = k - static_cast<double>(i0);
    at.x = (1.0 - w) * p.position[i0] + w * p.position[i1];
    at.headZ = (1.0 - w) * p.headHeight[i0] + w * p.headHeight[i1];
    at.force = (1.0 - w) * p.force[i0] + w * p.force[i1];
    return at;
}

int frameAtLeadingPosition(const DynamicResult& d, double x) {
    const int lead = leadingPantograph(d);
    if (lead < 0 || d.frameTimes.empty()) {
        return -1;
    }
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (int f = 0; f < static_cast<int>(d.frameTimes.size()); ++f) {
        const double distance = std::abs(pantographAt(d, lead, d.frameTimes[static_cast<std::size_t>(f)]).x - x);
        if (distance < bestDistance) {
            bestDistance = distance;
            best = f;
        }
    }
    return best;
}

} // namespace catenary::ui
