#pragma once
// The work estimate of the dynamic run next to the Run actions: DOFs, time steps and memory,
// computed from the model alone (run/WorkEstimate) whenever the model changes. Red, with the
// reason in the tooltip, when the run would exceed the memory limit and so be refused.

#include <QLabel>

namespace catenary {
struct Model;
}

namespace catenary::ui {

class WorkEstimateLabel : public QLabel {
    Q_OBJECT
public:
    explicit WorkEstimateLabel(QWidget* parent = nullptr);

    // `valid`: the model has no problems (an invalid model gets no estimate).
    void showEstimate(const Model& model, bool valid);
    bool exceedsLimit() const { return m_exceeds; }

private:
    bool m_exceeds = false;
};

} // namespace catenary::ui
