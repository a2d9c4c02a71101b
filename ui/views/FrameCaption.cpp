#include "FrameCaption.h"

#include "PantographTrack.h"

#include "fem/Mesh.h"
#include "run/Job.h"

#include <QCoreApplication>

namespace catenary::ui {

int spanNumberAt(const Mesh& mesh, double x) {
    int number = 1;
    for (const std::vector<double>& xs : mesh.sectionSupportX) {
        for (std::size_t i = 0; i + 1 < xs.size(); ++i, ++number) {
            if (x >= xs[i] && x <= xs[i + 1]) {
                return number; // an overlap's span: the one of the earlier section
            }
        }
    }
    return 0;
}

QString frameCaption(const JobResult& result, int frame) {
    if (!result.dynamics || frame < 0 || frame >= static_cast<int>(result.dynamics->frameTimes.size())) {
        return {};
    }
    const DynamicResult& d = *result.dynamics;
    const double t = d.frameTimes[static_cast<std::size_t>(frame)];
    QString text = QCoreApplication::translate("FrameCaption", "t = %1 s").arg(t, 0, 'f', 3);
    const int lead = leadingPantograph(d);
    if (lead >= 0) {
        const double x = pantographAt(d, lead, t).x;
        const int span = spanNumberAt(result.mesh, x);
        text += span > 0 ? QCoreApplication::translate("FrameCaption", "   leading pantograph at x = %1 m, span %2")
                               .arg(x, 0, 'f', 1)
                               .arg(span)
                         : QCoreApplication::translate("FrameCaption", "   leading pantograph at x = %1 m, off the line")
                               .arg(x, 0, 'f', 1);
    }
    return text;
}

} // namespace catenary::ui
