// `catenary-cli sweep`: a parameter study on the threads of one machine, or on several processes
// under mpirun (each process runs every size-th case on its own threads; rank 0 gathers the
// results and writes the summary files).
#include "Commands.h"

#include "io/ModelError.h"
#include "post/Assessment.h"
#include "study/CaseRecord.h"
#include "study/DistributionTable.h"
#include "study/Study.h"
#include "study/SweepReport.h"
#include "study/SweepRunner.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#ifdef CATENARY_HAVE_MPI
#include <mpi.h>
#endif

namespace catenary::cli {
namespace {

// The MPI world when launched by mpirun, else a single process. MPI is initialized only here,
// so plain runs need no MPI environment.
class World {
public:
    World() {
#ifdef CATENARY_HAVE_MPI
        if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE")) {
            int provided = 0;
            // Only the main thread calls MPI; the worker threads only compute.
            MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
            m_mpi = true;
            MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
            MPI_Comm_size(MPI_COMM_WORLD, &m_size);
        }
#endif
    }
    ~World() {
#ifdef CATENARY_HAVE_MPI
        if (m_mpi) {
            MPI_Finalize();
        }
#endif
    }
    World(const World&) = delete;
    World& operator=(const World&) = delete;

    int rank() const { return m_rank; }
    int size() const { return m_size; }

    // True when every process reports ok (a collective call).
    bool allOk(bool ok) const {
#ifdef CATENARY_HAVE_MPI
        if (m_mpi) {
            int mine = ok ? 1 : 0;
            int all = 0;
            MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
            return all == 1;
        }
#endif
        return ok;
    }

    // Rank 0 receives the encoded results of every other rank; the others send theirs.
    std::vector<std::string> gather(const std::vector<std::string>& mine) const {
        std::vector<std::string> all = mine;
#ifdef CATENARY_HAVE_MPI
        if (m_mpi && m_size > 1) {
            std::string packed;
            for (const std::string& s : mine) {
                packed += s + '\n'; // encoded results are single-line JSON
            }
            constexpr int kLengthTag = 1, kDataTag = 2;
            if (m_rank != 0) {
                const auto length = static_cast<unsigned long long>(packed.size());
                MPI_Send(&length, 1, MPI_UNSIGNED_LONG_LONG, 0, kLengthTag, MPI_COMM_WORLD);
                MPI_Send(packed.data(), static_cast<int>(packed.size()), MPI_CHAR, 0, kDataTag, MPI_COMM_WORLD);
                return {};
            }
            for (int source = 1; source < m_size; ++source) {
                unsigned long long length = 0;
                MPI_Recv(&length, 1, MPI_UNSIGNED_LONG_LONG, source, kLengthTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
                std::string data(static_cast<std::size_t>(length), '\0');
                MPI_Recv(data.data(), static_cast<int>(length), MPI_CHAR, source, kDataTag, MPI_COMM_WORLD,
                         MPI_STATUS_IGNORE);
                std::size_t begin = 0;
                for (std::size_t end = data.find('\n'); end != std::string::npos; end = data.find('\n', begin)) {
                    all.push_back(data.substr(begin, end - begin));
                    begin = end + 1;
                }
            }
        }
#endif
        return all;
    }

private:
    bool m_mpi = false;
    int m_rank = 0;
    int m_size = 1;
};

unsigned processesOnThisMachine() {
    if (const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) {
        const int n = std::atoi(local);
        return n > 0 ? static_cast<unsigned>(n) : 1u;
    }
    return 1u;
}

std::string describeValues(const study::PreparedStudy& s, const study::StudyCase& c) {
    std::string text;
    for (std::size_t p = 0; p < s.spec.parameters.size(); ++p) {
        text += (p > 0 ? ", " : "") + s.spec.parameters[p].path + " = " +
                s.spec.parameters[p].values[c.valueIndex[p]].label();
    }
    return text;
}

// The ranges of the in-range shares: none for "none", or a bundled default that is missing.
std::shared_ptr<post::RangeSpec> sweepRanges(const SweepOptions& options) {
    if (options.ranges == "none") {
        return nullptr;
    }
    std::filesystem::path file;
    try {
        file = dataFile("ranges", options.ranges);
    } catch (const IoError&) {
        if (options.rangesGiven) {
            throw;
        }
        return nullptr; // an installation without the bundled data: the table has no shares
    }
    auto ranges = std::make_shared<post::RangeSpec>(post::loadRanges(file));
    if (!options.caseName.empty() && !ranges->cases.contains(options.caseName)) {
        throw Error("the ranges file " + file.string() + " has no case '" + options.caseName + "'");
    }
    return ranges;
}

struct SweepSetup {
    study::PreparedStudy prepared;
    std::shared_ptr<post::RangeSpec> ranges;
};

// The design criteria of --criteria or the study file's "criteria" (the options' supply,
// variant and uplift allowance over the file's); none: the cases are not judged.
void setSweepCriteria(const SweepOptions& options, study::PreparedStudy& prepared) {
    const std::optional<study::StudyCriteria>& fromStudy = prepared.spec.criteria;
    if (options.criteria.empty() && !fromStudy) {
        return;
    }
    post::DesignChoice choice = fromStudy ? fromStudy->choice : post::DesignChoice{};
    choice.supply = options.supply.value_or(choice.supply);
    choice.variant = options.variant.value_or(choice.variant);
    if (options.upliftAllowance) {
        choice.upliftAllowance = options.upliftAllowance;
    }
    choice.upliftLimited = choice.upliftLimited || options.upliftLimited;
    const std::string given = options.criteria.empty() ? fromStudy->file : options.criteria;
    try {
        study::setStudyCriteria(prepared, post::loadCriteria(dataFile("criteria", given)), choice);
    } catch (const std::exception& e) {
        if (options.criteria.empty()) {
            throw Error(std::string(e.what()) + " (the study file's \"criteria\")");
        }
        throw;
    }
}

// A new study in the folder of another replaces it: the other's case folders that this study
// does not rewrite are removed, after saying so (the folder then holds one study, as sweep.csv
// says). The same study with fewer cases than an earlier run (a random study with fewer samples)
// removes the earlier run's extra cases alike.
void clearStrayCases(const SweepOptions& options, const study::PreparedStudy& prepared) {
    const study::FolderSurvey survey = study::surveyStudyFolder(prepared, options.outDir);
    if (survey.otherStudy) {
        std::fprintf(stderr, "sweep: %s held another study (%s); this study replaces it\n", options.outDir.c_str(),
                     survey.described.c_str());
    }
    if (survey.strayCases.empty()) {
        return;
    }
    const char* whose = survey.otherStudy       ? " of the other study"
                        : !survey.described.empty() ? " of an earlier run with more cases"
                                                    : ""; // a folder without a study marker
    std::fprintf(stderr, "sweep: removing %zu case folder%s%s from %s (%s%s), not cases of this study of %zu\n",
                 survey.strayCases.size(), survey.strayCases.size() > 1 ? "s" : "", whose, options.outDir.c_str(),
                 survey.strayCases.front().filename().c_str(),
                 survey.strayCases.size() > 1 ? (" ... " + survey.strayCases.back().filename().string()).c_str() : "",
                 prepared.cases.size());
    study::removeStrayCases(survey); // IoError naming the folder that cannot be removed
}

// Every process prepares (and so validates) all cases: an invalid study fails everywhere before
// any computing. Empty error text when all is well.
std::string prepareSweep(const SweepOptions& options, SweepSetup& setup, int rank) {
    try {
        setup.prepared = study::prepareStudy(study::loadStudy(options.study));
        setup.ranges = sweepRanges(options);
        setSweepCriteria(options, setup.prepared); // a bad criteria file, supply or variant fails before any run
        prepareOutputFolder(options.outDir);
        if (options.resume) {
            study::checkResumable(setup.prepared, options.outDir); // another study's folder is refused
        }
        if (rank == 0) {
            clearStrayCases(options, setup.prepared); // before any case is written
        }
    } catch (const std::exception& e) {
        return e.what();
    }
    return {};
}

void printCaseLine(const study::PreparedStudy& prepared, const study::CaseResult& r, const std::string& rankTag,
                   std::size_t finished, std::size_t count) {
    const study::StudyCase& c = prepared.cases[r.number - 1];
    std::string line = "case " + std::to_string(r.number) + "/" + std::to_string(prepared.cases.size()) + rankTag +
                       " (" + std::to_string(finished) + "/" + std::to_string(count) + " here): " +
                       describeValues(prepared, c) + ": ";
    if (r.ok && !r.pantographs.empty()) {
        char buf[128];
        std::snprintf(buf, sizeof buf, "Fm %.1f N, sigma %.1f N, ", r.pantographs.front().mean,
                      r.pantographs.front().std);
        line += buf;
    }
    line += r.status + " (" + std::to_string(r.wallSeconds).substr(0, 5) + " s)";
    std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
}

// This process's cases (rank r: r, r + n, ...), those with a valid record taken from it under
// --resume, the others run on `threads` threads.
std::vector<study::CaseResult> runMyCases(const SweepOptions& options, const study::PreparedStudy& prepared,
                                          const World& world, unsigned threads) {
    std::vector<std::size_t> mine;
    for (std::size_t i = static_cast<std::size_t>(world.rank()); i < prepared.cases.size();
         i += static_cast<std::size_t>(world.size())) {
        mine.push_back(i); // static round-robin: neighbouring (similar) cases go to different ranks
    }
    study::ResumeSplit split;
    if (options.resume) {
        split = study::splitForResume(prepared, mine, options.outDir);
    } else {
        split.toRun = mine;
    }
    const std::string rankTag = world.size() > 1 ? " [rank " + std::to_string(world.rank()) + "]" : "";
    if (options.resume && !options.quiet) {
        std::fprintf(stderr, "sweep%s: %zu of %zu cases taken from the records in %s, %zu to run\n", rankTag.c_str(),
                     split.taken.size(), mine.size(), options.outDir.c_str(), split.toRun.size());
        for (std::size_t k = 0; k < split.toRun.size(); ++k) { // why each of those runs again
            std::fprintf(stderr, "sweep%s: case %zu runs again: %s\n", rankTag.c_str(),
                         prepared.cases[split.toRun[k]].number, split.reasons[k].c_str());
        }
    }
    const auto onFinished = [&](const study::CaseResult& r, std::size_t finished, std::size_t count) {
        if (!options.quiet) {
            printCaseLine(prepared, r, rankTag, finished, count);
        }
    };
    // Each process writes its case folders itself: the output folder must be shared by all.
    std::vector<study::CaseResult> results = study::runCases(prepared, split.toRun, threads, options.outDir, onFinished);
    results.insert(results.end(), split.taken.begin(), split.taken.end());
    return results;
}

// Rank 0: the summary files and the tables on the terminal; the exit code.
int writeSweepSummary(const SweepOptions& options, const SweepSetup& setup, const std::vector<study::CaseResult>& all) {
    const study::PreparedStudy& prepared = setup.prepared;
    study::writeSweepOutputs(prepared, all, options.outDir);
    const study::DistributionTable table =
        study::distributionTable(prepared, all, {setup.ranges.get(), options.caseName});
    study::writeDistributionOutputs(table, options.outDir);
    std::size_t failed = 0;
    for (const study::CaseResult& r : all) {
        failed += r.ok ? 0 : 1;
    }
    if (!options.quiet) {
        std::printf("%s\n%s\n", study::sweepMarkdown(prepared, all).c_str(), study::distributionMarkdown(table).c_str());
    }
    std::printf("results    %s (sweep.csv, sweep.json, sweep.md, sweep.svg, distribution.csv, distribution.json, "
                "distribution.md%s, case-*/)\n",
                options.outDir.c_str(), prepared.criteria ? ", distribution_criteria.csv" : "");
    if (failed > 0) {
        std::fprintf(stderr, "sweep: %zu of %zu cases failed (see the status column)\n", failed, all.size());
        return 4;
    }
    return 0;
}

} // namespace

int sweepCommand(const SweepOptions& options) {
    World world;
    SweepSetup setup;
    const std::string error = prepareSweep(options, setup, world.rank());
    if (!world.allOk(error.empty())) {
        if (world.rank() == 0) {
            std::fprintf(stderr, "catenary-cli: error: %s\n",
                         error.empty() ? "another process could not prepare the study" : error.c_str());
        }
        return 1;
    }
    const study::PreparedStudy& prepared = setup.prepared;
    if (world.rank() == 0) {
        study::writeStudyMarker(prepared, options.outDir); // what a later --resume checks
    }
    const unsigned threads = options.jobs > 0 ? static_cast<unsigned>(options.jobs)
                                              : study::defaultThreads(processesOnThisMachine());
    if (world.rank() == 0 && !options.quiet) {
        std::fprintf(stderr, "sweep: %zu cases of %s, %d process%s x %u thread%s\n", prepared.cases.size(),
                     prepared.spec.model.string().c_str(), world.size(), world.size() > 1 ? "es" : "", threads,
                     threads > 1 ? "s" : "");
    }
    const std::vector<study::CaseResult> results = runMyCases(options, prepared, world, threads);

    std::vector<std::string> encoded;
    for (const study::CaseResult& r : results) {
        encoded.push_back(study::encodeResult(r));
    }
    const std::vector<std::string> gathered = world.gather(encoded);
    if (world.rank() != 0) {
        return 0;
    }
    std::vector<study::CaseResult> all;
    for (const std::string& text : gathered) {
        all.push_back(study::decodeResult(text));
    }
    if (all.size() != prepared.cases.size()) {
        std::fprintf(stderr, "catenary-cli: error: gathered %zu results of %zu cases\n", all.size(),
                     prepared.cases.size());
        return 1;
    }
    return writeSweepSummary(options, setup, all);
}

} // namespace catenary::cli
