#include "dynamics/DropperSlack.h"

#include <algorithm>

namespace catenary {

DropperSlack::DropperSlack(const DofMap& dofs, const std::vector<DropperLink>& droppers, bool enabled,
                           int maxSolves)
    : m_dofs(dofs), m_links(droppers), m_slack(droppers.size(), 0), m_lastToggleLayer(droppers.size(), -1),
      m_offset(static_cast<std::size_t>(dofs.count), 0.0), m_enabled(enabled), m_maxSolves(maxSolves) {
    for (std::size_t i = 0; i < m_links.size(); ++i) {
        if (m_links[i].slackAtRest) {
            m_slack[i] = 1;
            addOffset(m_links[i], 1.0);
        }
    }
}

void DropperSlack::addOffset(const DropperLink& d, double sign) {
    // A slack dropper no longer pulls: relative to the static state its internal force is
    // +N e at the upper node and -N e at the lower one.
    for (int comp = 0; comp < 3; ++comp) {
        const double f = sign * d.staticForce * d.direction[comp];
        const int d1 = m_dofs.dof(d.node1, comp), d2 = m_dofs.dof(d.node2, comp);
        if (d1 >= 0) {
            m_offset[static_cast<std::size_t>(d1)] += f;
        }
        if (d2 >= 0) {
            m_offset[static_cast<std::size_t>(d2)] -= f;
        }
    }
}

double DropperSlack::force(int i, const std::vector<double>& u) const {
    const DropperLink& d = link(i);
    double elongation = 0.0; // m, lower minus upper along the static direction
    for (int comp = 0; comp < 3; ++comp) {
        const int d1 = m_dofs.dof(d.node1, comp), d2 = m_dofs.dof(d.node2, comp);
        const double u1 = d1 >= 0 ? u[static_cast<std::size_t>(d1)] : 0.0;
        const double u2 = d2 >= 0 ? u[static_cast<std::size_t>(d2)] : 0.0;
        elongation += (u2 - u1) * d.direction[comp];
    }
    return d.staticForce + d.axialStiffness * elongation;
}

std::vector<int> DropperSlack::settle(const std::vector<double>& u, int layer) {
    std::vector<int> changed;
    for (std::size_t k = 0; k < m_links.size(); ++k) {
        const int i = static_cast<int>(k);
        const bool slackNow = force(i, u) < 0.0;
        if (slackNow == slack(i)) {
            continue;
        }
        // A dropper that went slack during this step stays slack for the rest of it:
        // otherwise a dropper at the verge of slackening could flip for ever. It is then
        // marginally longer than its rest length while carrying no force.
        if (!slackNow && m_lastToggleLayer[k] == layer) {
            ++m_heldSlack;
            continue;
        }
        // Taut -> slack releases the static force (offset +1), slack -> taut takes it back.
        addOffset(m_links[k], slackNow ? 1.0 : -1.0);
        m_slack[k] = slackNow ? 1 : 0;
        m_lastToggleLayer[k] = layer;
        ++m_stateChanges;
        changed.push_back(i);
    }
    return changed;
}

std::pair<int, int> DropperSlack::dofRange(const std::vector<int>& droppers) const {
    int lowest = m_dofs.count, highest = -1;
    for (int i : droppers) {
        const DropperLink& d = link(i);
        for (int comp = 0; comp < 3; ++comp) {
            for (const int node : {d.node1, d.node2}) {
                const int dof = node >= 0 ? m_dofs.dof(node, comp) : -1;
                if (dof >= 0) {
                    lowest = std::min(lowest, dof);
                    highest = std::max(highest, dof);
                }
            }
        }
    }
    return {lowest, highest};
}

int DropperSlack::slackCount() const {
    return static_cast<int>(std::count(m_slack.begin(), m_slack.end(), 1));
}

void DropperSlack::endStep() { m_maxSlack = std::max(m_maxSlack, slackCount()); }

} // namespace catenary
