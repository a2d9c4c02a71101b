#include "RunController.h"

#include "util/Progress.h"

#include <QMetaObject>
#include <QPointer>

#include <chrono>

namespace catenary::ui {

namespace {

enum Outcome { Finished = 0, Failed = 1, WasCancelled = 2 };

// Forwards the core's progress from the worker thread, at most about 30 times a second, and the
// partial contact force of the main run (not of the error estimate's second run).
class QueuedObserver : public ProgressObserver {
public:
    explicit QueuedObserver(RunController* target) : m_target(target) {}
    void stopPartials() { m_partials = false; }
    bool wantsPartialContact() const override { return m_partials; }
    void partialContact(const PartialContact& partial) override {
        auto copy = std::make_shared<const PartialContact>(partial);
        RunController* target = m_target;
        QMetaObject::invokeMethod(
            target, [target, copy] { target->onWorkerPartial(copy); }, Qt::QueuedConnection);
    }
    void progress(std::string_view stage, double fraction, double /*simulatedSeconds*/) override {
        const auto now = std::chrono::steady_clock::now();
        const bool stageChanged = stage != m_lastStage;
        if (!stageChanged && fraction < 1.0 && now - m_last < std::chrono::milliseconds(33)) {
            return;
        }
        m_last = now;
        m_lastStage = std::string(stage);
        const QString stageText = QString::fromUtf8(stage.data(), static_cast<qsizetype>(stage.size()));
        RunController* target = m_target;
        QMetaObject::invokeMethod(
            target, [target, stageText, fraction] { target->onWorkerProgress(stageText, fraction); },
            Qt::QueuedConnection);
    }

private:
    RunController* m_target;
    std::chrono::steady_clock::time_point m_last{};
    std::string m_lastStage;
    bool m_partials = true;
};

} // namespace

RunController::RunController(QObject* parent) : QObject(parent) {
}

RunController::~RunController() {
    if (m_worker.joinable()) {
        m_worker.request_stop();
        m_worker.join();
    }
}

double RunController::remainingSeconds(double elapsedSeconds, double fraction) {
    if (fraction <= 0.02 || elapsedSeconds < 0.2) {
        return -1.0;
    }
    return elapsedSeconds * (1.0 - fraction) / fraction;
}

bool RunController::start(const Model& model, bool withDynamics, bool errorEstimate) {
    if (m_running) {
        return false;
    }
    if (m_worker.joinable()) {
        m_worker.join(); // the previous worker has reported already; it is ending
    }
    m_running = true;
    m_stage.clear();
    m_stageClock.start();
    Q_EMIT started(withDynamics);
    QPointer<RunController> self(this);
    std::shared_ptr<const JobResult> earlier = m_last; // read only on the worker; kept alive by the copy
    m_worker = std::jthread([self, model, withDynamics, errorEstimate, earlier](std::stop_token stop) {
        QueuedObserver observer(self.data());
        int outcome = Finished;
        std::shared_ptr<const JobResult> result;
        QString message;
        try {
            auto job = std::make_shared<JobResult>(runJob(model, withDynamics, &observer, stop, false, earlier.get()));
            if (errorEstimate && job->dynamics && job->contact && !job->contact->pantographs.empty()) {
                observer.stopPartials();
                try {
                    estimateDiscretizationError(model, *job, &observer, stop);
                } catch (const Cancelled&) {
                    throw;
                } catch (const std::exception& e) {
                    // the run stands; only the estimate is missing
                    const QString why = QString::fromUtf8(e.what());
                    RunController* target = self.data();
                    QMetaObject::invokeMethod(
                        target, [target, why] { Q_EMIT target->errorEstimateFailed(why); }, Qt::QueuedConnection);
                }
            }
            result = std::move(job);
        } catch (const Cancelled&) {
            outcome = WasCancelled;
        } catch (const std::exception& e) {
            outcome = Failed;
            message = QString::fromUtf8(e.what());
        } catch (...) {
            outcome = Failed;
            message = QStringLiteral("unknown error");
        }
        if (stop.stop_requested() && outcome == Finished) {
            outcome = WasCancelled;
        }
        // The controller outlives the worker (its destructor joins), so the pointer is valid.
        RunController* target = self.data();
        QMetaObject::invokeMethod(
            target, [target, outcome, result, message] { target->onWorkerDone(outcome, result, message); },
            Qt::QueuedConnection);
    });
    return true;
}

void RunController::cancel() {
    if (m_running && m_worker.joinable()) {
        m_worker.request_stop();
    }
}

void RunController::onWorkerProgress(const QString& stage, double fraction) {
    if (!m_running) {
        return;
    }
    if (stage != m_stage) {
        m_stage = stage;
        m_stageClock.restart();
    }
    const double elapsed = static_cast<double>(m_stageClock.elapsed()) / 1000.0;
    Q_EMIT progress(stage, fraction, remainingSeconds(elapsed, fraction));
}

void RunController::onWorkerPartial(std::shared_ptr<const catenary::ProgressObserver::PartialContact> partial) {
    if (m_running) {
        Q_EMIT partialContact(std::move(partial));
    }
}

void RunController::onWorkerDone(int outcome, std::shared_ptr<const catenary::JobResult> result,
                                 const QString& message) {
    m_running = false;
    if (m_worker.joinable()) {
        m_worker.join();
    }
    switch (outcome) {
    case Finished:
        m_last = result;
        Q_EMIT finished(std::move(result));
        break;
    case WasCancelled: Q_EMIT cancelled(); break;
    default: Q_EMIT failed(message); break;
    }
    Q_EMIT stopped();
}

} // namespace catenary::ui
