// Dropper slackening (core/dynamics/DropperSlack).

#include "dynamics/DropperSlack.h"

#include <gtest/gtest.h>

using namespace catenary;

namespace {

// Two nodes with a vertical DOF each: the upper end (DOF 0) above the lower end (DOF 1).
DofMap twoNodes() {
    DofMap dofs;
    dofs.index = {{-1, -1, 0}, {-1, -1, 1}};
    dofs.count = 2;
    dofs.bandwidth = 1;
    return dofs;
}

DropperLink vertical(double staticForce) {
    DropperLink d;
    d.node1 = 0;
    d.node2 = 1;
    d.direction = Eigen::Vector3d(0.0, 0.0, -1.0); // upper -> lower
    d.staticForce = staticForce;
    d.axialStiffness = 1.0e4;
    return d;
}

} // namespace

// Lifting the lower end by 20 mm shortens the dropper by more than its static stretch: it goes
// slack and its static force is released, g = +N e at the upper end, -N e at the lower one, so
// F - g pushes the upper end up and the lower end down by exactly N.
TEST(DropperSlack, SlackDropperReleasesItsStaticForce) {
    const DofMap dofs = twoNodes();
    DropperSlack slack(dofs, {vertical(100.0)}, true, 20);
    EXPECT_EQ(slack.offset(), (std::vector<double>{0.0, 0.0}));
    const std::vector<double> lifted{0.0, 0.02};
    EXPECT_DOUBLE_EQ(slack.force(0, lifted), 100.0 - 1.0e4 * 0.02);
    const std::vector<int> changed = slack.settle(lifted, 3);
    ASSERT_EQ(changed, std::vector<int>{0});
    EXPECT_TRUE(slack.slack(0));
    EXPECT_EQ(slack.slackCount(), 1);
    EXPECT_DOUBLE_EQ(-slack.offset()[0], 100.0);
    EXPECT_DOUBLE_EQ(-slack.offset()[1], -100.0);
    EXPECT_EQ(slack.dofRange(changed).first, 0);

    // Taut again within the same step: held slack (no flip-flop within a step).
    const std::vector<double> back{0.0, 0.0};
    EXPECT_TRUE(slack.settle(back, 3).empty());
    EXPECT_EQ(slack.heldSlack(), 1);
    EXPECT_TRUE(slack.slack(0));
    // In the next step it takes its force back and the offset is gone.
    EXPECT_EQ(slack.settle(back, 4), std::vector<int>{0});
    EXPECT_FALSE(slack.slack(0));
    EXPECT_EQ(slack.offset(), (std::vector<double>{0.0, 0.0}));
    EXPECT_EQ(slack.stateChanges(), 2);
}

// A dropper already slack in the static state starts slack, with its offset.
TEST(DropperSlack, SlackAtRestStartsReleased) {
    const DofMap dofs = twoNodes();
    DropperLink d = vertical(0.0);
    d.slackAtRest = true;
    DropperSlack slack(dofs, {d, vertical(50.0)}, true, 1);
    EXPECT_TRUE(slack.slack(0));
    EXPECT_FALSE(slack.slack(1));
    EXPECT_EQ(slack.offset(), (std::vector<double>{0.0, 0.0})); // no static force to release
    slack.endStep();
    EXPECT_EQ(slack.maxSlack(), 1);
    EXPECT_EQ(slack.maxSolves(), 1);
    slack.markUnsettled();
    EXPECT_EQ(slack.unsettledSteps(), 1);
}

// Without slackening a step is solved once, whatever max_slack_iterations says.
TEST(DropperSlack, DisabledMeansOneSolve) {
    const DofMap dofs = twoNodes();
    const DropperSlack slack(dofs, {vertical(100.0)}, false, 20);
    EXPECT_FALSE(slack.enabled());
    EXPECT_EQ(slack.maxSolves(), 1);
}
