// The inputs that differ between the models of compared runs (study/ModelDiff): exactly the keys
// that changed, with readable labels, units and each model's value; names, descriptions and data
// sources left out; absent keys shown as "—".
#include "TestModels.h"

#include "io/ModelIO.h"
#include "study/ModelDiff.h"

#include <gtest/gtest.h>

using namespace catenary;
using namespace catenary::study;

TEST(ModelDiff, ExactlyTheChangedInputsWithLabelUnitAndValues) {
    Model a = test::simpleCatenary(3, 50.0);
    test::addTrain(a, test::twoMassPantograph(120.0), 250.0 / 3.6, 10.0);
    Model b = a;
    b.name = "another name";                 // not an input
    b.description = "another description";   // not an input
    b.train.speed = 300.0 / 3.6;
    b.sections[0].droppers[0].axialStiffness = 1.0e4;
    const std::vector<InputDifference> d = modelDifferences({serializeModel(a), serializeModel(b)});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d[0].pointer, "/sections/0/droppers/0/EA_N");
    EXPECT_EQ(d[0].label, "dropper EA [N]");
    EXPECT_EQ(d[0].name, "dropper EA");
    EXPECT_EQ(d[0].unit, "N");
    EXPECT_EQ(d[0].values, (std::vector<std::string>{"200000", "10000"}));
    EXPECT_EQ(d[1].pointer, "/train/speed_km_h");
    EXPECT_EQ(d[1].unit, "km/h");
    EXPECT_EQ(d[1].values, (std::vector<std::string>{"250", "300"}));
    EXPECT_EQ(differenceSummary(d, 1), "dropper EA 10000 N, train speed 300 km/h");
    EXPECT_EQ(differenceSummary(d, 1, 1), "dropper EA 10000 N (+1 more)");
    // the same model twice: no difference
    EXPECT_TRUE(modelDifferences({serializeModel(a), serializeModel(a)}).empty());
}

TEST(ModelDiff, ListsCompareWholeAndAbsentKeysShowADash) {
    Model a = test::simpleCatenary(3, 50.0);
    Model b = a;
    b.sections[0].droppers[0].positions = {5.0, 25.0, 45.0};
    Model c = a;
    test::addTrain(c, test::twoMassPantograph(120.0), 20.0, 10.0);
    const std::vector<InputDifference> d = modelDifferences({serializeModel(a), serializeModel(b)});
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d[0].pointer, "/sections/0/droppers/0/positions_m");
    EXPECT_EQ(d[0].values[0], "[5, 12.5, 20, 25, 30, 37.5, 45]");
    EXPECT_EQ(d[0].values[1], "[5, 25, 45]");
    // a train in one model only: its keys are "—" in the other
    const std::vector<InputDifference> t = modelDifferences({serializeModel(a), serializeModel(c)});
    ASSERT_FALSE(t.empty());
    bool speed = false;
    for (const InputDifference& x : t) {
        if (x.pointer == "/train/speed_km_h") {
            speed = true;
            EXPECT_EQ(x.values[0], "—");
            EXPECT_EQ(x.values[1], "72");
        }
    }
    EXPECT_TRUE(speed);
    EXPECT_THROW(modelDifferences({"{", "{}"}), std::exception);
}
