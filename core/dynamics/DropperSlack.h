#pragma once
// Dropper slackening (docs/theory.md, "Dropper slackening"): a dropper whose force
// N = N_static + (EA/l0) e.(u_lower - u_upper) would become negative goes slack, its stiffness
// leaves K and S and its static force is released by a constant internal force offset g; the
// step is solved again until no state changes, at most max_slack_iterations solves.

#include "dynamics/LinearSystem.h"

#include <utility>
#include <vector>

namespace catenary {

class DropperSlack {
public:
    // enabled = dynamics.dropper_slack; maxSolves = max_slack_iterations (solves per step).
    DropperSlack(const DofMap& dofs, const std::vector<DropperLink>& droppers, bool enabled, int maxSolves);

    bool enabled() const { return m_enabled; }
    // Solves of one step at most (1 without slackening).
    int maxSolves() const { return m_enabled ? m_maxSolves : 1; }

    // Droppers that change state after a solve of the step that starts at `layer`, with u the
    // displacement of that solve; the states and g are updated. A dropper that went slack
    // within this step is held slack for the rest of it (counted in heldSlack()).
    std::vector<int> settle(const std::vector<double>& u, int layer);
    // The step ends with changes after its last solve: they act from the next step on.
    void markUnsettled() { ++m_unsettled; }
    // Lowest and highest DOF touched by the droppers (n and -1 when none): S changes only
    // between them.
    std::pair<int, int> dofRange(const std::vector<int>& droppers) const;
    // Takes the number of slack droppers of a completed step into maxSlack().
    void endStep();

    const DropperLink& link(int i) const { return m_links[static_cast<std::size_t>(i)]; }
    bool slack(int i) const { return m_slack[static_cast<std::size_t>(i)] != 0; }
    const std::vector<char>& slackStates() const { return m_slack; } // Mesh::droppers order
    int slackCount() const;
    // Axial force (N) of dropper i for the displacement u as if taut.
    double force(int i, const std::vector<double>& u) const;
    // Internal force offset g (N, equation order): +N_static e at the upper, -N_static e at the
    // lower end of every slack dropper, so that it carries no force at all.
    const std::vector<double>& offset() const { return m_offset; }

    int stateChanges() const { return m_stateChanges; }
    int unsettledSteps() const { return m_unsettled; }
    int heldSlack() const { return m_heldSlack; }
    int maxSlack() const { return m_maxSlack; }

private:
    void addOffset(const DropperLink& d, double sign);

    const DofMap& m_dofs;
    std::vector<DropperLink> m_links;
    std::vector<char> m_slack;
    std::vector<int> m_lastToggleLayer; // layer whose step last changed the state (-1: none)
    std::vector<double> m_offset;
    bool m_enabled = true;
    int m_maxSolves = 1;
    int m_stateChanges = 0, m_unsettled = 0, m_heldSlack = 0, m_maxSlack = 0;
};

} // namespace catenary
