#pragma once
// Runs an analysis job on a worker thread. The core's observer is called on the worker; it is
// forwarded to the GUI thread through queued signals only. Cancel requests a stop through the
// job's std::stop_token; the worker then ends at the core's next check. The contact force of a
// dynamic run is forwarded while it grows (partialContact), and the last finished result is
// kept and lent to the next run, which reuses its mesh and statics when only dynamic settings
// changed.

#include "run/Job.h"
#include "util/Progress.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <memory>
#include <thread>

namespace catenary::ui {

class RunController : public QObject {
    Q_OBJECT
public:
    explicit RunController(QObject* parent = nullptr);
    ~RunController() override; // requests a stop and joins the worker

    bool isRunning() const { return m_running; }
    // Starts a job on a copy of `model`; false if one is running already. errorEstimate: after a
    // dynamic run with pantographs, a second run at twice h and dt fills JobResult::errorEstimate.
    bool start(const Model& model, bool withDynamics, bool errorEstimate = false);
    void cancel();
    // The result lent to the next run (the last finished one); forgetting it makes the next run
    // start from the mesh.
    std::shared_ptr<const JobResult> lastResult() const { return m_last; }
    void forgetLastResult() { m_last.reset(); }

    // Remaining time estimate (s) from the progress so far; negative when unknown.
    static double remainingSeconds(double elapsedSeconds, double fraction);

Q_SIGNALS:
    void started(bool withDynamics);
    // stage "mesh", "statics", "dynamics"; fraction in [0, 1]; remaining < 0: unknown.
    void progress(const QString& stage, double fraction, double remainingSeconds);
    // New contact-force samples of each pantograph since the last signal (dynamics only).
    void partialContact(std::shared_ptr<const catenary::ProgressObserver::PartialContact> partial);
    void finished(std::shared_ptr<const catenary::JobResult> result);
    // The error estimate could not be made (the run's results come with finished all the same).
    void errorEstimateFailed(const QString& message);
    void failed(const QString& message);
    void cancelled();
    void stopped(); // after any of finished, failed, cancelled

public:
    // Called on the GUI thread through queued invocations from the worker.
    void onWorkerProgress(const QString& stage, double fraction);
    void onWorkerPartial(std::shared_ptr<const catenary::ProgressObserver::PartialContact> partial);
    void onWorkerDone(int outcome, std::shared_ptr<const catenary::JobResult> result,
                      const QString& message);

private:
    std::jthread m_worker;
    bool m_running = false;
    QElapsedTimer m_stageClock;
    QString m_stage;
    std::shared_ptr<const JobResult> m_last;
};

} // namespace catenary::ui
