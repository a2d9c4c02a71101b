#include "WorkEstimateLabel.h"

#include "io/ModelError.h"
#include "model/Model.h"
#include "run/WorkEstimate.h"

namespace catenary::ui {

WorkEstimateLabel::WorkEstimateLabel(QWidget* parent) : QLabel(parent) {
    setObjectName(QStringLiteral("workEstimate"));
    setContentsMargins(8, 0, 8, 0);
    setTextFormat(Qt::PlainText);
}

void WorkEstimateLabel::showEstimate(const Model& model, bool valid) {
    m_exceeds = false;
    setStyleSheet(QString());
    if (!valid) {
        setText(tr("Estimate: fix the problems first"));
        setToolTip(tr("The work estimate needs a model without problems."));
        return;
    }
    Model run = model;
    run.dynamics.enabled = true; // the estimate of the dynamic run (Run > Dynamic run)
    try {
        const WorkEstimate estimate = estimateWork(run, true);
        QString tip = tr("Estimated before the run from the model alone:");
        for (const WorkEstimate::Part& part : estimate.parts) {
            tip += QStringLiteral("\n%1 for %2 (%3)")
                       .arg(QString::fromStdString(formatBytes(part.bytes)), QString::fromStdString(part.what),
                            QString::fromStdString(part.key));
        }
        tip += tr("\nLimit for one run: %1").arg(QString::fromStdString(formatBytes(memoryLimitBytes(false))));
        setText(tr("Estimate: %1").arg(QString::fromStdString(describeWork(estimate))));
        try {
            checkWork(estimate, false);
        } catch (const ModelError& e) {
            m_exceeds = true;
            setStyleSheet(QStringLiteral("color: #b00020;"));
            setText(tr("Estimate: %1 (above the limit)").arg(QString::fromStdString(describeWork(estimate))));
            tip = QString::fromStdString(e.what()) + QStringLiteral("\n\n") + tip;
        }
        setToolTip(tip);
    } catch (const ModelError& e) {
        m_exceeds = true;
        setStyleSheet(QStringLiteral("color: #b00020;"));
        setText(tr("Estimate: the run is refused"));
        setToolTip(QString::fromStdString(e.what()));
    }
}

} // namespace catenary::ui
