// readResultFolder: a folder written by writeResults reads back with the same numbers and the
// same model; folders that are not complete results are refused with the reason.
#include "TestModels.h"
#include "WrittenRun.h"

#include "io/ModelError.h"
#include "io/ModelIO.h"
#include "run/Job.h"
#include "run/ResultReader.h"
#include "util/CsvReader.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
using namespace catenary;

namespace {

Model trainModel() {
    Model model = test::simpleCatenary(4, 50.0);
    model.name = "reader, \"quoted\" model";
    model.dynamics.plane = Plane::Vertical;
    model.dynamics.duration = 2.0;
    test::addTrain(model, test::twoMassPantograph(120.0), 60.0, 20.0);
    model.train.pantographs[0].name = "P,1"; // a name that needs quoting in the CSV header
    return model;
}

using Written = test::WrittenRun;

const Written& written() {
    static const Written w = test::writeRun(trainModel(), "catenary-reader-test", "run-a");
    return w;
}

std::string expectError(const fs::path& dir) {
    try {
        (void)readResultFolder(dir);
    } catch (const Error& e) {
        return e.what();
    }
    ADD_FAILURE() << "no error for " << dir;
    return {};
}

fs::path copyOf(const char* name) {
    const fs::path copy = written().dir.parent_path() / name;
    fs::remove_all(copy);
    fs::copy(written().dir, copy);
    return copy;
}

} // namespace

TEST(ResultReader, ReadsBackTheNumbersAndTheModelOfAWrittenRun) {
    const Written& w = written();
    ASSERT_TRUE(w.job.contact.has_value());
    EXPECT_TRUE(fs::exists(w.dir / "model.json"));
    const RunRecord r = readResultFolder(w.dir);
    EXPECT_EQ(r.name, w.model.name + " (run-a)");
    EXPECT_EQ(r.label, "run-a");
    EXPECT_TRUE(r.dynamic);
    ASSERT_TRUE(r.model.has_value());
    EXPECT_EQ(serializeModel(*r.model), serializeModel(w.model));
    const post::PantographAnalysis& p = w.job.contact->pantographs.front();
    ASSERT_EQ(r.pantographs.size(), 1u);
    const RunPantograph& rp = r.pantographs.front();
    EXPECT_EQ(rp.name, "P,1");
    EXPECT_DOUBLE_EQ(rp.mean, p.statistics.mean);
    EXPECT_DOUBLE_EQ(rp.std, p.statistics.std);
    EXPECT_DOUBLE_EQ(rp.max, p.statistics.max);
    EXPECT_DOUBLE_EQ(rp.statMin, p.statistics.statMin);
    EXPECT_EQ(rp.samples, static_cast<long long>(p.statistics.samples));
    ASSERT_EQ(rp.position.size(), p.position.size());
    ASSERT_GT(rp.position.size(), 100u);
    for (std::size_t k = 0; k < p.position.size(); k += 37) {
        EXPECT_EQ(rp.position[k], p.position[k]); // shortest round-trip text: exact
        EXPECT_EQ(rp.rawForce[k], p.rawForce[k]);
        EXPECT_EQ(rp.filteredForce[k], p.bands.front().force[k]);
    }
    ASSERT_EQ(r.uplift.size(), w.job.contact->supportUplift.size());
    ASSERT_FALSE(r.uplift.empty());
    EXPECT_EQ(r.uplift[1].support, w.job.contact->supportUplift[1].support + 1);
    EXPECT_NEAR(r.uplift[1].maxUplift, w.job.contact->supportUplift[1].maxUplift, 1e-15);
    EXPECT_NEAR(r.maxUpliftAtSupports, w.job.contact->maxUpliftAtSupports, 1e-15);
    // the envelope of every contact-wire node, as the run recorded it
    ASSERT_TRUE(r.hasEnvelope);
    std::size_t nodes = 0;
    for (const WireEnvelope& e : w.job.dynamics->envelopes) {
        nodes += e.x.size();
    }
    ASSERT_EQ(r.envelope.size(), nodes);
    const WireEnvelope& first = w.job.dynamics->envelopes.front();
    EXPECT_EQ(r.envelope[1].wire, first.wire);
    EXPECT_EQ(r.envelope[1].x, first.x[1]);
    EXPECT_EQ(r.envelope[1].maxUz, first.maxUz[1]);
    EXPECT_EQ(r.envelope[1].minUz, first.minUz[1]);

    const RunRecord m = makeRunRecord(w.model, w.job, "in memory");
    ASSERT_EQ(m.pantographs.size(), 1u);
    EXPECT_EQ(m.pantographs[0].filteredForce, rp.filteredForce);
    EXPECT_EQ(m.uplift.size(), r.uplift.size());
}

TEST(ResultReader, ReadsTheUpliftEnvelopeWhenTheFolderHasOne) {
    const fs::path dir = copyOf("with-envelope");
    std::ofstream(dir / "uplift_envelope.csv") << "wire,x,max_uz_m,min_uz_m\nCW,0,0,0\nCW,25.5,0.031,-0.012\n";
    {   // a folder of a version that did not list the files' rows in summary.json
        std::ifstream in(dir / "summary.json");
        nlohmann::json summary = nlohmann::json::parse(in);
        summary.erase("files");
        std::ofstream(dir / "summary.json", std::ios::trunc) << summary.dump(2);
    }
    const RunRecord r = readResultFolder(dir);
    ASSERT_TRUE(r.hasEnvelope);
    ASSERT_EQ(r.envelope.size(), 2u);
    EXPECT_EQ(r.envelope[1].wire, "CW");
    EXPECT_DOUBLE_EQ(r.envelope[1].x, 25.5);
    EXPECT_DOUBLE_EQ(r.envelope[1].maxUz, 0.031);
    EXPECT_DOUBLE_EQ(r.envelope[1].minUz, -0.012);
}

TEST(ResultReader, RefusesWhatIsNotACompleteResultFolderNamingTheProblem) {
    const fs::path parent = written().dir.parent_path();
    EXPECT_NE(expectError(parent / "missing").find("does not exist"), std::string::npos);
    const fs::path empty = parent / "empty";
    fs::create_directories(empty);
    EXPECT_NE(expectError(empty).find("has no summary.json"), std::string::npos);

    const fs::path noContact = copyOf("no-contact");
    fs::remove(noContact / "contact.csv");
    EXPECT_NE(expectError(noContact).find("has no contact.csv"), std::string::npos);

    const fs::path truncated = copyOf("truncated");
    {
        std::ifstream in(truncated / "contact.csv");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        std::ofstream(truncated / "contact.csv", std::ios::trunc) << text.substr(0, text.size() / 2);
    }
    EXPECT_NE(expectError(truncated).find("truncated"), std::string::npos);

    const fs::path newer = copyOf("newer");
    {
        std::ifstream in(newer / "summary.json");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string key = "\"format\": 1";
        ASSERT_NE(text.find(key), std::string::npos);
        text.replace(text.find(key), key.size(), "\"format\": 99");
        std::ofstream(newer / "summary.json", std::ios::trunc) << text;
    }
    EXPECT_NE(expectError(newer).find("result format 99"), std::string::npos);
}

TEST(CsvReader, ParsesQuotedFieldsAndRefusesRaggedRows) {
    const CsvTable t = parseCsv("a,\"b,\"\"c\"\"\",d\r\n1,\"x\ny\",\n", "t.csv");
    ASSERT_EQ(t.header.size(), 3u);
    EXPECT_EQ(t.header[1], "b,\"c\"");
    ASSERT_EQ(t.rows.size(), 1u);
    EXPECT_EQ(t.rows[0][1], "x\ny");
    EXPECT_EQ(t.rows[0][2], "");
    EXPECT_EQ(t.column("d"), 2);
    EXPECT_THROW(parseCsv("a,b\n1\n", "t.csv"), IoError);
    EXPECT_THROW(parseCsv("a,b\n1,\"2\n", "t.csv"), IoError);
    EXPECT_THROW(csvNumber("1.5x", "t.csv", 0, "a"), IoError);
    EXPECT_TRUE(std::isnan(csvNumber("", "t.csv", 0, "a")));
}
