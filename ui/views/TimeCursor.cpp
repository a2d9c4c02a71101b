#include "TimeCursor.h"

#include "ChartView.h"
#include "ModelDocument.h"
#include "PantographTrack.h"
#include "ResultsPanel.h"
#include "ViewPanel.h"

#include "run/Job.h"

namespace catenary::ui {

void linkTimeCursor(ViewPanel* view, ResultsPanel* results, ModelDocument* document) {
    ChartView* contact = results->chart(ResultsPanel::ContactForce);
    QObject::connect(view, &ViewPanel::frameShown, contact, [contact, document](int frame, double time) {
        const auto result = document->results();
        if (frame < 0 || !result || !result->dynamics) {
            contact->setCursorX(std::nullopt);
            return;
        }
        const int lead = leadingPantograph(*result->dynamics);
        contact->setCursorX(lead >= 0 ? std::optional<double>(pantographAt(*result->dynamics, lead, time).x)
                                      : std::nullopt);
    });
    QObject::connect(contact, &ChartView::clicked, view, [view, document](double x) {
        const auto result = document->results();
        if (result && result->dynamics) {
            const int frame = frameAtLeadingPosition(*result->dynamics, x);
            if (frame >= 0) {
                view->setFrame(frame);
            }
        }
    });
}

} // namespace catenary::ui
