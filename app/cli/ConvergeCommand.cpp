// catenary-cli converge: runs the ladder and writes convergence.md, convergence.json and
// convergence.csv into the output folder.
#include "ConvergeCommand.h"

#include "Commands.h"
#include "io/ModelIO.h"
#include "study/Convergence.h"
#include "util/AtomicFile.h"

#include <cstdio>
#include <filesystem>

namespace catenary::cli {

namespace {

class LevelProgress : public ProgressObserver {
public:
    explicit LevelProgress(bool quiet) : m_quiet(quiet) {}
    void progress(std::string_view stage, double fraction, double) override {
        if (m_quiet || stage != "dynamics" || fraction < 1.0) {
            return;
        }
        std::fprintf(stderr, "level %d done\n", m_level++);
    }

private:
    bool m_quiet;
    int m_level = 0;
};

} // namespace

int convergeCommand(const ConvergeOptions& options) {
    const Model model = loadModel(options.model);
    prepareOutputFolder(options.outDir);
    study::LadderOptions lo;
    lo.levels = options.levels;
    lo.tolerance = options.tolerance;
    lo.finestElement_m = options.finestElement_m;
    lo.finestTimeStep_s = options.finestTimeStep_s;
    lo.allowLarge = options.allowLarge;
    LevelProgress progress(options.quiet);
    const study::LadderResult r = study::runLadder(model, lo, &progress);
    const std::string name = std::filesystem::path(options.model).filename().string();
    const std::string md = study::ladderMarkdown(r, "Discretization ladder of " + name);
    const std::filesystem::path dir(options.outDir);
    writeFileAtomically(dir / "convergence.md", md);
    writeFileAtomically(dir / "convergence.json", study::ladderJson(r, name));
    writeFileAtomically(dir / "convergence.csv", study::ladderCsv(r));
    if (!options.quiet) {
        std::printf("%s", md.c_str());
    }
    std::printf("results    %s/convergence.md, convergence.json, convergence.csv\n", options.outDir.c_str());
    return r.chosenLevel >= 0 ? 0 : 5;
}

} // namespace catenary::cli
