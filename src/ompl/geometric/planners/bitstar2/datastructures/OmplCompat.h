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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_OMPLCOMPAT_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_OMPLCOMPAT_

// The one place where 2BIT* deals with differences between OMPL releases (1.5.2 as in Debian 12, up to 2.x).
// The planner is written against the API common to all of them; this header says which calls were
// chosen for that reason, and holds the only version switch.

// OMPL >= 2.0 headers no longer include config.h for us; without it, OMPL_VERSION_VALUE would read as 0.
#include "ompl/config.h"

#include "ompl/base/OptimizationObjective.h"
#include "ompl/base/PlannerStatus.h"
#include "ompl/base/ProblemDefinition.h"
#include "ompl/geometric/PathGeometric.h"

// OMPL_VERSION is an empty string in Debian's 1.5.2: compare OMPL_VERSION_VALUE (e.g. 1005002, 2000002).
#ifndef OMPL_VERSION_VALUE
#error "ompl/config.h does not define OMPL_VERSION_VALUE"
#endif

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            namespace compat
            {
                /** \brief Publish a solution path. ProblemDefinition::addSolutionPath(PathPtr, ...) marks the
                    solution optimized only from OMPL 2.0.2 on, so build the PlannerSolution and set its
                    optimization result explicitly (the same calls exist in every release). */
                inline void addSolution(const base::ProblemDefinitionPtr &pdef, const base::PathPtr &path,
                                        const base::OptimizationObjectivePtr &objective, const base::Cost &cost,
                                        const std::string &plannerName, bool approximate, double difference)
                {
                    base::PlannerSolution solution(path);
                    solution.setPlannerName(plannerName);
                    if (approximate)
                        solution.setApproximate(difference);
                    solution.setOptimized(objective, cost, objective->isSatisfied(cost));
                    pdef->addSolutionPath(solution);
                }

                /** \brief Build a path from start-to-goal ordered states. The PathGeometric constructor taking a
                    vector of states exists from OMPL 1.6.0 only; append() exists everywhere. */
                template <typename StateRange>
                inline std::shared_ptr<PathGeometric> makePath(const base::SpaceInformationPtr &si,
                                                               const StateRange &states)
                {
                    auto path = std::make_shared<PathGeometric>(si);
                    for (const base::State *state : states)
                        path->append(state);
                    return path;
                }

                /** \brief Whether a status is a solution. PlannerStatus::INFEASIBLE exists from OMPL 1.6.0 on, so
                    the planner never names it and never switches over all statuses without a default. */
                inline bool isSolved(const base::PlannerStatus &status)
                {
                    return status == base::PlannerStatus::EXACT_SOLUTION ||
                           status == base::PlannerStatus::APPROXIMATE_SOLUTION;
                }
            } // namespace compat

            // Other differences the planner avoids rather than switches on:
            // - OptimizationObjective::motionCostBestEstimate and subtractCosts (OMPL >= 1.7): not used.
            // - PlannerInputStates::use(const ProblemDefinition *) (removed in 1.6.0): the planner lets
            //   Planner::setProblemDefinition() attach the problem, and never calls use() itself.
            // - Planner::solve(double) is hidden by the override: BITstar2.h has `using Planner::solve;`.
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_OMPLCOMPAT_
