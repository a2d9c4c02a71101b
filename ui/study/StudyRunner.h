#pragma once
// Runs a prepared parameter study (core/study) on a worker std::jthread, which hands the cases
// to the core's SweepRunner threads. Finished cases are forwarded to the GUI thread through
// queued calls; cancel requests a stop through the stop token: no case starts after it and the
// running ones end at their solver's next check.

#include "study/Study.h"

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

namespace catenary::ui {

class StudyRunner : public QObject {
    Q_OBJECT
public:
    explicit StudyRunner(QObject* parent = nullptr);
    ~StudyRunner() override; // requests a stop and joins the worker

    bool isRunning() const { return m_running; }
    // Runs every case of `study` on `threads` threads (0: all cores); with a non-empty outDir the
    // case folders and sweep.csv/json/md/svg are written there as `catenary-cli sweep` does.
    // False when a study is running already.
    bool start(std::shared_ptr<const study::PreparedStudy> study, unsigned threads, const std::filesystem::path& outDir);
    void cancel();
    double elapsedSeconds() const; // since the start of the current or last study

Q_SIGNALS:
    void started(int total);
    void caseFinished(const catenary::study::CaseResult& result, int finished, int total);
    // All results, one per case in case order (cases not run: status "cancelled").
    void finished(const std::vector<catenary::study::CaseResult>& results, bool wasCancelled);
    void failed(const QString& message); // the outputs could not be written
    void stopped();                       // after finished or failed

public:
    // Called on the GUI thread through queued invocations from the worker.
    void onCaseFinished(const study::CaseResult& result, int finished, int total);
    void onWorkerDone(const std::vector<study::CaseResult>& results, bool wasCancelled, const QString& message);

private:
    std::jthread m_worker;
    bool m_running = false;
    QElapsedTimer m_clock;
};

} // namespace catenary::ui
