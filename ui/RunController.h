#pragma once
// Runs an analysis job on a worker thread. The core's observer is called on the worker; it is
// forwarded to the GUI thread through queued signals only. Cancel requests a stop through the
// job's std::stop_token; the worker then ends at the core's next check.

#include "run/Job.h"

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
    // Starts a job on a copy of `model`; false if one is running already.
    bool start(const Model& model, bool withDynamics);
    void cancel();

    // Remaining time estimate (s) from the progress so far; negative when unknown.
    static double remainingSeconds(double elapsedSeconds, double fraction);

Q_SIGNALS:
    void started(bool withDynamics);
    // stage "mesh", "statics", "dynamics"; fraction in [0, 1]; remaining < 0: unknown.
    void progress(const QString& stage, double fraction, double remainingSeconds);
    void finished(std::shared_ptr<const catenary::JobResult> result);
    void failed(const QString& message);
    void cancelled();
    void stopped(); // after any of finished, failed, cancelled

public:
    // Called on the GUI thread through queued invocations from the worker.
    void onWorkerProgress(const QString& stage, double fraction);
    void onWorkerDone(int outcome, std::shared_ptr<const catenary::JobResult> result,
                      const QString& message);

private:
    std::jthread m_worker;
    bool m_running = false;
    QElapsedTimer m_stageClock;
    QString m_stage;
};

} // namespace catenary::ui
