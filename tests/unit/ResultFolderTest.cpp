// The result folder is replaced all-or-nothing (docs/output-format.md, "The result folder"):
// user files survive, folders of other files are refused, leftovers of interrupted writes are
// cleaned up, and a writer killed at any moment leaves the old result or the new one.
#include "util/ResultFolder.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <gtest/gtest.h>
#include <map>
#include <random>
#include <sstream>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace catenary;

namespace {

using Files = std::map<std::string, std::string>;

std::string readFile(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void writeFile(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
}

// The result files of a folder (the output contract) with their content.
Files resultFiles(const fs::path& dir) {
    Files files;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (isResultFile(name)) {
            files[name] = readFile(e.path());
        }
    }
    return files;
}

// Entries of `parent` other than `keep`: leftovers of a replacement.
std::vector<std::string> strays(const fs::path& parent, const std::string& keep) {
    std::vector<std::string> out;
    for (const fs::directory_entry& e : fs::directory_iterator(parent)) {
        if (e.path().filename() != keep) {
            out.push_back(e.path().filename().string());
        }
    }
    return out;
}

// Temporaries of writeFileAtomically inside `dir`.
std::vector<std::string> temporaries(const fs::path& dir) {
    std::vector<std::string> out;
    for (const fs::directory_entry& e : fs::directory_iterator(dir)) {
        if (isTemporaryOf(e.path().filename().string(), isResultFile)) {
            out.push_back(e.path().filename().string());
        }
    }
    return out;
}

// A process id that no process has now (a child that has exited and been reaped).
long deadPid() {
    const pid_t pid = ::fork();
    if (pid == 0) {
        ::_exit(0);
    }
    int status = 0;
    ::waitpid(pid, &status, 0);
    return pid;
}

struct Jobs {
    Model modelA, modelB;
    JobResult a, b;
    Files filesA, filesB;
};

// Two different dynamic results with pantographs of the test model with odd names (every file
// of the contract is written and differs between the two).
const Jobs& jobs() {
    static const Jobs j = [] {
        Jobs r;
        r.modelA = loadModel(CATENARY_SOURCE_DIR "/tests/csv/odd-names.json");
        r.modelB = r.modelA;
        r.modelB.sections[0].wires[0].tension *= 1.1;
        r.modelB.train.speed *= 0.95;
        r.a = runJob(r.modelA, true);
        r.b = runJob(r.modelB, true);
        const fs::path ref =
            fs::temp_directory_path() / ("catenary-folder-ref-" + std::to_string(::getpid()));
        writeResults(r.modelA, r.a, ref / "a");
        writeResults(r.modelB, r.b, ref / "b");
        r.filesA = resultFiles(ref / "a");
        r.filesB = resultFiles(ref / "b");
        fs::remove_all(ref);
        return r;
    }();
    return j;
}

class ResultFolder : public ::testing::Test {
protected:
    void SetUp() override {
        m_parent =
            fs::temp_directory_path() / ("catenary-result-folder-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(m_parent);
        fs::create_directories(m_parent);
        m_dir = m_parent / "result";
    }
    void TearDown() override {
        detail::setForceRenameFallback(false);
        detail::setForceInPlace(false);
        fs::remove_all(m_parent);
    }
    fs::path m_parent, m_dir;
};

} // namespace

TEST_F(ResultFolder, UserFilesAndFoldersInAResultFolderAreKept) {
    const Jobs& j = jobs();
    writeResults(j.modelA, j.a, m_dir);
    writeFile(m_dir / "notes.txt", "my notes\n");
    fs::create_directories(m_dir / "plots");
    writeFile(m_dir / "plots" / "force.png", "png");
    const JobResult staticOnly = runJob(j.modelB, false);
    writeResults(j.modelB, staticOnly, m_dir);
    EXPECT_EQ(readFile(m_dir / "notes.txt"), "my notes\n");
    EXPECT_EQ(readFile(m_dir / "plots" / "force.png"), "png");
    for (const char* name : {"probes.csv", "snapshots.csv", "contact.csv", "uplift.csv", "psd.csv"}) {
        EXPECT_FALSE(fs::exists(m_dir / name))
            << name; // files of the earlier run that this one does not write
    }
    EXPECT_TRUE(fs::exists(m_dir / "summary.json"));
    EXPECT_TRUE(strays(m_parent, "result").empty());
}

TEST_F(ResultFolder, AFolderThatHoldsNoResultsIsRefusedAndLeftAlone) {
    fs::create_directories(m_dir);
    writeFile(m_dir / "thesis.tex", "\\documentclass{article}\n");
    const Jobs& j = jobs();
    EXPECT_THROW(checkResultFolder(m_dir), IoError);
    EXPECT_THROW(writeResults(j.modelA, j.a, m_dir), IoError);
    EXPECT_EQ(readFile(m_dir / "thesis.tex"), "\\documentclass{article}\n");
    EXPECT_FALSE(fs::exists(m_dir / "summary.json"));
    EXPECT_TRUE(strays(m_parent, "result").empty());
    fs::remove(m_dir / "thesis.tex");
    EXPECT_NO_THROW(checkResultFolder(m_dir)); // empty: fine
    EXPECT_NO_THROW(checkResultFolder(m_parent / "missing"));
}

TEST_F(ResultFolder, LeftoversOfAnInterruptedWriteAreCleanedUp) {
    const Jobs& j = jobs();
    writeResults(j.modelA, j.a, m_dir);
    writeFile(m_dir / "notes.txt", "mine\n");
    writeFile(m_dir / ".contact.csv.tmp4711", "half a file");
    const long pid = deadPid();
    const fs::path staging = m_parent / (".result.staging-" + std::to_string(pid) + "-0000abcd");
    const fs::path old = m_parent / (".result.old-" + std::to_string(pid) + "-0000abce");
    fs::create_directories(staging);
    fs::create_directories(old);
    writeFile(staging / "static_nodes.csv", "wire,x,y,z\n");
    writeFile(staging / ".summary.json.tmp12", "{");
    ASSERT_EQ(::link((m_dir / "notes.txt").c_str(), (staging / "notes.txt").c_str()), 0);
    writeFile(old / "probes.csv", "t\n");
    writeFile(old / "rescued.txt", "only here\n"); // a user's file left in an old folder: moved back
    const fs::path live = m_parent / (".result.staging-" + std::to_string(::getppid()) + "-0000abcf");
    fs::create_directories(live); // of a live process: not touched
    writeResults(j.modelB, j.b, m_dir);
    const std::vector<std::string> left = strays(m_parent, "result");
    ASSERT_EQ(left.size(), 1u);
    EXPECT_EQ(left.front(), live.filename().string());
    EXPECT_TRUE(temporaries(m_dir).empty());
    EXPECT_EQ(readFile(m_dir / "notes.txt"), "mine\n");
    EXPECT_EQ(readFile(m_dir / "rescued.txt"), "only here\n");
    EXPECT_EQ(resultFiles(m_dir), j.filesB);
}

TEST_F(ResultFolder, AFolderMissingBetweenTheTwoRenamesIsRestored) {
    const Jobs& j = jobs();
    const fs::path old = m_parent / (".result.old-" + std::to_string(deadPid()) + "-00000001");
    writeResults(j.modelA, j.a, old);
    writeFile(old / "notes.txt", "mine\n");
    ASSERT_FALSE(fs::exists(m_dir));
    recoverFolder(m_dir, isResultFile);
    ASSERT_TRUE(fs::is_directory(m_dir));
    EXPECT_EQ(resultFiles(m_dir), j.filesA);
    EXPECT_EQ(readFile(m_dir / "notes.txt"), "mine\n");
    EXPECT_TRUE(strays(m_parent, "result").empty());
}

TEST_F(ResultFolder, TheTwoRenameFallbackReplacesTheFolderToo) {
    detail::setForceRenameFallback(true);
    const Jobs& j = jobs();
    writeResults(j.modelA, j.a, m_dir);
    writeFile(m_dir / "notes.txt", "mine\n");
    writeResults(j.modelB, j.b, m_dir);
    EXPECT_EQ(resultFiles(m_dir), j.filesB);
    EXPECT_EQ(readFile(m_dir / "notes.txt"), "mine\n");
    EXPECT_TRUE(strays(m_parent, "result").empty());
}

TEST_F(ResultFolder, ALinkToAFolderStaysALinkAndThePermissionsStay) {
    const Jobs& j = jobs();
    fs::create_directories(m_parent / "real");
    ::chmod((m_parent / "real").c_str(), 0750);
    fs::create_directory_symlink("real", m_dir);
    writeResults(j.modelA, j.a, m_dir);
    writeResults(j.modelB, j.b, m_dir.string() + "/");
    EXPECT_TRUE(fs::is_symlink(m_dir));
    EXPECT_EQ(resultFiles(m_parent / "real"), j.filesB);
    struct stat st {};
    ASSERT_EQ(::stat((m_parent / "real").c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 07777, 0750u);
    const std::vector<std::string> left = strays(m_parent, "result");
    EXPECT_EQ(left, std::vector<std::string>{"real"});
}

namespace {

// Starts writeResults of `job` into `dir` in a child process and kills it with SIGKILL after
// `delay`; true when the child finished before the signal.
bool writeAndKill(const Model& model, const JobResult& job, const fs::path& dir,
                  std::chrono::microseconds delay) {
    const pid_t pid = ::fork();
    if (pid == 0) {
        try {
            writeResults(model, job, dir);
        } catch (...) {
            ::_exit(2);
        }
        ::_exit(0);
    }
    const auto deadline = std::chrono::steady_clock::now() + delay;
    int status = 0;
    while (std::chrono::steady_clock::now() < deadline) {
        if (::waitpid(pid, &status, WNOHANG) == pid) {
            return WIFEXITED(status) && WEXITSTATUS(status) == 0; // finished before the kill
        }
        std::this_thread::sleep_for(std::chrono::microseconds(50));
    }
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

struct KillStats {
    int old = 0, fresh = 0, leftovers = 0, incomplete = 0;
};

// `points` kills at random delays over the write phase; after each the folder must hold exactly
// the old result or the new one (with the fallback after the recovery a next write starts with).
enum class Mode { Exchange, Fallback, InPlace };

KillStats killWriters(const fs::path& parent, const fs::path& dir, int points, unsigned seed, Mode mode) {
    const Jobs& j = jobs();
    detail::setForceRenameFallback(mode == Mode::Fallback);
    writeResults(j.modelA, j.a, dir);
    detail::setForceInPlace(mode == Mode::InPlace); // in place: the folder must exist already
    writeFile(dir / "notes.txt", "mine\n");
    // the time of an uninterrupted write in a child process (the longest of three), so that the
    // kills spread over the whole write phase and a little after it
    std::chrono::steady_clock::duration writeTime{};
    for (int i = 0; i < 3; ++i) {
        const auto start = std::chrono::steady_clock::now();
        EXPECT_TRUE(writeAndKill(i % 2 ? j.modelA : j.modelB, i % 2 ? j.a : j.b, dir, std::chrono::hours(1)));
        writeTime = std::max(writeTime, std::chrono::steady_clock::now() - start);
    } // dir now holds B
    std::printf("one write of the result folder in a child process: %.1f ms\n",
                std::chrono::duration<double, std::milli>(writeTime).count());
    bool holdsA = false;
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> fraction(0.0, 1.3);
    KillStats stats;
    for (int i = 0; i < points; ++i) {
        const auto delay = std::chrono::duration_cast<std::chrono::microseconds>(writeTime * fraction(rng));
        writeAndKill(holdsA ? j.modelB : j.modelA, holdsA ? j.b : j.a, dir, delay);
        stats.leftovers += strays(parent, dir.filename().string()).empty() ? 0 : 1;
        if (mode == Mode::Fallback) {
            recoverFolder(dir, isResultFile);
        }
        const Files now = resultFiles(dir);
        const bool isA = now == j.filesA, isB = now == j.filesB;
        if (mode == Mode::InPlace && !now.contains("summary.json")) {
            ++stats.incomplete; // in place, an interrupted write shows as a folder without a summary
            continue;
        }
        EXPECT_TRUE(isA || isB) << "kill " << i << " after " << delay.count() << " us: a mix of two results";
        EXPECT_EQ(readFile(dir / "notes.txt"), "mine\n") << "kill " << i;
        (isA == holdsA ? stats.old : stats.fresh) += 1;
        holdsA = isA;
    }
    writeResults(j.modelA, j.a, dir);
    EXPECT_EQ(strays(parent, dir.filename().string()), std::vector<std::string>{})
        << "leftovers after a write";
    EXPECT_TRUE(temporaries(dir).empty());
    EXPECT_EQ(resultFiles(dir), j.filesA);
    return stats;
}

} // namespace

// Kills in batches until every outcome has been seen at least once (or `maxBatches` batches):
// on a loaded machine the write takes longer than when its time was measured, and one batch can
// miss a window. Every kill of every batch is checked all the same.
KillStats killUntilSeen(const fs::path& parent, const fs::path& dir, int points, unsigned seed, Mode mode,
                        bool needOldAndNew, int maxBatches = 6) {
    KillStats total;
    for (int b = 0; b < maxBatches; ++b) {
        const KillStats s = killWriters(parent, dir, points, seed + static_cast<unsigned>(b), mode);
        total.old += s.old;
        total.fresh += s.fresh;
        total.leftovers += s.leftovers;
        total.incomplete += s.incomplete;
        if (total.leftovers > 0 && (!needOldAndNew || (total.old > 0 && total.fresh > 0))) {
            break;
        }
    }
    return total;
}

TEST_F(ResultFolder, AWriterKilledAtRandomPointsLeavesTheOldResultOrTheNewOne) {
    const KillStats s = killUntilSeen(m_parent, m_dir, 40, 20261216u, Mode::Exchange, true);
    std::printf("kills: %d left the old result, %d the new one, %d left a staging folder behind\n", s.old,
                s.fresh, s.leftovers);
    // the kills fell before, inside and after the write phase
    EXPECT_GT(s.old, 0);
    EXPECT_GT(s.fresh, 0);
    EXPECT_GT(s.leftovers, 0);
}

TEST_F(ResultFolder, AWriterKilledAtRandomPointsWithTheRenameFallback) {
    const KillStats s = killUntilSeen(m_parent, m_dir, 20, 7u, Mode::Fallback, false);
    std::printf("kills: %d left the old result, %d the new one, %d left a folder behind\n", s.old, s.fresh,
                s.leftovers);
    EXPECT_GT(s.leftovers, 0);
}

TEST_F(ResultFolder, AWriterKilledInPlaceLeavesNoSummaryOrACompleteResult) {
    const KillStats s = killWriters(m_parent, m_dir, 20, 11u, Mode::InPlace);
    std::printf("20 kills in place: %d old, %d new, %d without a summary\n", s.old, s.fresh, s.incomplete);
    EXPECT_EQ(s.leftovers, 0); // no staging folder in this mode
}
