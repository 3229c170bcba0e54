/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

#include "ompl/geometric/planners/bitstar2/datastructures/PathShortcut.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            namespace
            {
                // Shortcuts run close to obstacles by construction, and a discrete check at the validator's
                // resolution let them graze one between its states: on random boxes in R^4 and R^8 (1 s runs),
                // 2 and 6 of 10 shortened paths failed a re-check at four times the resolution when shortcuts were
                // checked at twice the resolution. They are checked at four times it.
                constexpr unsigned int SHORTCUT_RESOLUTION_FACTOR = 4u;

                // Whether the motion from a to b is valid at SHORTCUT_RESOLUTION_FACTOR (F) times the space's
                // checking resolution: with n = validSegmentCount(a, b), the states a + m / (F n) (b - a), m = 1 ..
                // F n - 1. Those with m a multiple of F are the states a discrete motion validator checks on the
                // motion itself; the others form F - 1 shifted copies of that lattice, the copy of phase j the
                // states j, j + F, ..., j + F (n - 1). Each copy is the motion from its first state to its last,
                // of n - 1 validity-checking steps, for the motion validator: it checks the copy at its own
                // resolution (OMPL's discrete validator, at the default segment count factor: exactly the copy's
                // states) and as fast as any motion (VAMP's validator checks eight states of a motion at once, at
                // about the cost of one state alone).
                bool validAtFinerResolution(const base::SpaceInformation &si, const base::State *a,
                                            const base::State *b, base::State *first, base::State *last)
                {
                    const unsigned int n = std::max(1u, si.getStateSpace()->validSegmentCount(a, b));
                    const double steps = static_cast<double>(SHORTCUT_RESOLUTION_FACTOR * n);
                    for (unsigned int j = 1u; j < SHORTCUT_RESOLUTION_FACTOR; ++j)
                    {
                        si.getStateSpace()->interpolate(a, b, j / steps, first);
                        si.getStateSpace()->interpolate(a, b, (j + SHORTCUT_RESOLUTION_FACTOR * (n - 1u)) / steps,
                                                        last);
                        if (!si.isValid(first) || !si.checkMotion(first, last))
                            return false;
                    }
                    return true;
                }
            } // namespace

            base::Cost shortcutPath(PathGeometric &path, const base::OptimizationObjectivePtr &opt,
                                    unsigned int attempts, RNG &rng, const base::PlannerTerminationCondition &ptc)
            {
                const base::OptimizationObjective &objective = *opt;
                const base::SpaceInformationPtr &si = path.getSpaceInformation();
                std::vector<base::State *> &states = path.getStates();
                base::State *a = si->allocState();
                base::State *b = si->allocState();
                base::State *shiftedA = si->allocState();
                base::State *shiftedB = si->allocState();
                for (unsigned int attempt = 0u; attempt < attempts && states.size() >= 3u && !ptc; ++attempt)
                {
                    // Segments i <= j (segment i runs from states[i] to states[i + 1]); one segment is straight.
                    const auto last = static_cast<int>(states.size()) - 2;
                    auto i = static_cast<std::size_t>(rng.uniformInt(0, last));
                    auto j = static_cast<std::size_t>(rng.uniformInt(0, last));
                    if (i == j)
                        continue;
                    if (j < i)
                        std::swap(i, j);
                    si->getStateSpace()->interpolate(states[i], states[i + 1u], rng.uniform01(), a);
                    si->getStateSpace()->interpolate(states[j], states[j + 1u], rng.uniform01(), b);

                    base::Cost between = objective.motionCost(a, states[i + 1u]);
                    for (std::size_t k = i + 1u; k < j; ++k)
                        between = objective.combineCosts(between, objective.motionCost(states[k], states[k + 1u]));
                    between = objective.combineCosts(between, objective.motionCost(states[j], b));
                    if (!objective.isCostBetterThan(objective.motionCost(a, b), between))
                        continue;
                    // The pieces of the old segments that stay are checked again, as finely: a discrete check looks
                    // at other states on a piece than on the whole segment, and a piece of an earlier shortcut runs
                    // as close to an obstacle as the shortcut did. The validator's checks of the three motions come
                    // first, the three times as many finer ones after them.
                    if (!si->isValid(a) || !si->isValid(b) || !si->checkMotion(a, b) ||
                        !si->checkMotion(states[i], a) || !si->checkMotion(b, states[j + 1u]) ||
                        !validAtFinerResolution(*si, a, b, shiftedA, shiftedB) ||
                        !validAtFinerResolution(*si, states[i], a, shiftedA, shiftedB) ||
                        !validAtFinerResolution(*si, b, states[j + 1u], shiftedA, shiftedB))
                        continue;

                    // states[i], a, b, states[j + 1]: the states between a and b go.
                    for (std::size_t k = i + 1u; k <= j; ++k)
                        si->freeState(states[k]);
                    states.erase(states.begin() + static_cast<std::ptrdiff_t>(i + 1u),
                                 states.begin() + static_cast<std::ptrdiff_t>(j + 1u));
                    states.insert(states.begin() + static_cast<std::ptrdiff_t>(i + 1u), {a, b});
                    a = si->allocState();
                    b = si->allocState();
                }
                si->freeState(a);
                si->freeState(b);
                si->freeState(shiftedA);
                si->freeState(shiftedB);
                return path.cost(opt);
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
