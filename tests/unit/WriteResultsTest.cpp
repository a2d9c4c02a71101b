#include "io/ModelIO.h"
#include "run/Job.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

TEST(WriteResults, AStaticJobRemovesTheDynamicFilesOfAnEarlierRunInTheFolder) {
    const catenary::Model model = catenary::loadModel(CATENARY_SOURCE_DIR "/samples/simple-catenary.json");
    const fs::path dir = fs::temp_directory_path() / "catenary-write-results-test";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* name : {"probes.csv", "snapshots.csv", "contact.csv", "uplift.csv", "psd.csv", "notes.txt"}) {
        std::ofstream(dir / name) << "from an earlier run\n";
    }
    const catenary::JobResult job = catenary::runJob(model, false);
    ASSERT_FALSE(job.dynamics.has_value());
    catenary::writeResults(model, job, dir);
    EXPECT_TRUE(fs::exists(dir / "summary.json"));
    EXPECT_TRUE(fs::exists(dir / "static_nodes.csv"));
    for (const char* name : {"probes.csv", "snapshots.csv", "contact.csv", "uplift.csv", "psd.csv"}) {
        EXPECT_FALSE(fs::exists(dir / name)) << name;
    }
    EXPECT_TRUE(fs::exists(dir / "notes.txt")); // not a result file: left alone
    fs::remove_all(dir);
}
