#include "StudyRunner.h"

#include "study/SweepReport.h"
#include "study/SweepRunner.h"

#include <QMetaObject>
#include <QPointer>

#include <numeric>

namespace catenary::ui {

StudyRunner::StudyRunner(QObject* parent) : QObject(parent) {
}

StudyRunner::~StudyRunner() {
    if (m_worker.joinable()) {
        m_worker.request_stop();
        m_worker.join();
    }
}

double StudyRunner::elapsedSeconds() const {
    return m_clock.isValid() ? static_cast<double>(m_clock.elapsed()) / 1000.0 : 0.0;
}

bool StudyRunner::start(std::shared_ptr<const study::PreparedStudy> prepared, unsigned threads,
                        const std::filesystem::path& outDir) {
    if (m_running || !prepared) {
        return false;
    }
    if (m_worker.joinable()) {
        m_worker.join(); // the previous worker has reported already; it is ending
    }
    m_running = true;
    m_clock.start();
    const int total = static_cast<int>(prepared->cases.size());
    Q_EMIT started(total);
    QPointer<StudyRunner> self(this);
    m_worker = std::jthread([self, prepared, threads, outDir](std::stop_token stop) {
        StudyRunner* target = self.data(); // valid: the destructor joins this thread
        std::vector<std::size_t> indices(prepared->cases.size());
        std::iota(indices.begin(), indices.end(), std::size_t{0});
        const auto onFinished = [target](const study::CaseResult& r, std::size_t done, std::size_t count) {
            QMetaObject::invokeMethod(
                target,
                [target, r, done, count] {
                    target->onCaseFinished(r, static_cast<int>(done), static_cast<int>(count));
                },
                Qt::QueuedConnection);
        };
        std::vector<study::CaseResult> results;
        QString message;
        try {
            results = study::runCases(*prepared, indices, threads, outDir, onFinished, stop);
            if (!outDir.empty() && !stop.stop_requested()) {
                study::writeSweepOutputs(*prepared, results, outDir);
            }
        } catch (const std::exception& e) {
            message = QString::fromUtf8(e.what());
        }
        const bool wasCancelled = stop.stop_requested();
        QMetaObject::invokeMethod(
            target, [target, results, wasCancelled, message] { target->onWorkerDone(results, wasCancelled, message); },
            Qt::QueuedConnection);
    });
    return true;
}

void StudyRunner::cancel() {
    if (m_running && m_worker.joinable()) {
        m_worker.request_stop();
    }
}

void StudyRunner::onCaseFinished(const study::CaseResult& result, int finished, int total) {
    if (m_running) {
        Q_EMIT caseFinished(result, finished, total);
    }
}

void StudyRunner::onWorkerDone(const std::vector<study::CaseResult>& results, bool wasCancelled,
                               const QString& message) {
    m_running = false;
    if (m_worker.joinable()) {
        m_worker.join();
    }
    if (!message.isEmpty()) {
        Q_EMIT failed(message);
    } else {
        Q_EMIT finished(results, wasCancelled);
    }
    Q_EMIT stopped();
}

} // namespace catenary::ui
