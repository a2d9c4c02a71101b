#pragma once
// A model run once and written to a results folder of the test's own (under the temporary
// folder, named after the process), shared by the tests of the result reader and of reopening.
#include "run/Job.h"

#include <filesystem>
#include <string>
#include <unistd.h>

namespace catenary::test {

struct WrittenRun {
    Model model;
    JobResult job;
    std::filesystem::path dir; // the results folder; its parent is the test's scratch folder
};

// Runs `model` with dynamics and writes it to <tmp>/<scratch>-PID/<folder>, the scratch folder
// emptied first.
inline WrittenRun writeRun(const Model& model, const std::string& scratch, const std::string& folder) {
    namespace fs = std::filesystem;
    WrittenRun r;
    r.model = model;
    r.job = runJob(r.model, true);
    r.dir = fs::temp_directory_path() / (scratch + "-" + std::to_string(::getpid())) / folder;
    fs::remove_all(r.dir.parent_path());
    fs::create_directories(r.dir.parent_path());
    writeResults(r.model, r.job, r.dir);
    return r;
}

} // namespace catenary::test
