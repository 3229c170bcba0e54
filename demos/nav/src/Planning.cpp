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

#include "Planning.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "arcnav/planners/PlannerRegistry.h"
#include "Timing.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                /** Stops after \e limit seconds from \e t0, reporting the fraction of \e budget spent. */
                ompl::base::PlannerTerminationCondition timed(Clock::time_point t0, double limit, double budget,
                                                              const Progress &progress)
                {
                    return ompl::base::PlannerTerminationCondition(
                        [t0, limit, &progress, budget]
                        {
                            const double t = secondsSince(t0);
                            if (progress)
                                progress("planning", t / budget);
                            return t >= limit;
                        });
                }

                Eigen::Vector2d xy(const ompl::base::State *state)
                {
                    const auto *st = state->as<ompl::base::SE2StateSpace::StateType>();
                    return Eigen::Vector2d(st->getX(), st->getY());
                }
            } // namespace

            TimedSolve solveTimed(const ompl::base::SpaceInformationPtr &si, const ompl::base::ScopedState<> &start,
                                  const ompl::base::ScopedState<> &goal, double budget, const Progress &progress)
            {
                TimedSolve out;
                auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
                pdef->setStartAndGoalStates(start, goal);
                pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si));
                const ompl::base::PlannerPtr planner = planners::makePlanner(stackPlanner, si);
                planner->setProblemDefinition(pdef);
                planner->setup();
                const auto t0 = Clock::now();
                planner->solve(ompl::base::plannerOrTerminationCondition(
                    timed(t0, budget, budget, progress), ompl::base::exactSolnPlannerTerminationCondition(pdef)));
                if (!pdef->hasExactSolution())
                {
                    out.seconds = secondsSince(t0);
                    return out;
                }
                out.solved = true;
                out.firstSeconds = secondsSince(t0);
                const auto objective = pdef->getOptimizationObjective();
                out.firstCost = pdef->getSolutionPath()->cost(objective).value();
                if (out.firstSeconds < budget)
                    planner->solve(timed(t0, budget, budget, progress));
                out.seconds = secondsSince(t0);
                out.path = std::make_shared<ompl::geometric::PathGeometric>(
                    *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
                out.finalCost = out.path->cost(objective).value();
                return out;
            }

            PlanOutcome planSE2(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &start,
                                const Eigen::Vector2d &goal, double budget, const Progress &progress)
            {
                ompl::base::ScopedState<ompl::base::SE2StateSpace> s(si), g(si);
                s->setXY(start.x(), start.y());
                s->setYaw(start.z());
                g->setXY(goal.x(), goal.y());
                g->setYaw(std::atan2(goal.y() - start.y(), goal.x() - start.x()));
                const TimedSolve r = solveTimed(si, s, g, budget, progress);
                PlanOutcome out;
                out.solved = r.solved;
                out.firstSeconds = r.firstSeconds;
                out.firstCost = r.firstCost;
                out.finalCost = r.finalCost;
                out.seconds = r.seconds;
                if (!r.solved)
                    return out;
                ompl::geometric::PathGeometric path = *r.path;
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    out.vertices.push_back(xy(path.getState(i)));
                path.interpolate(std::max<unsigned int>(path.getStateCount(), unsigned(path.length() / 0.05) + 2));
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    out.path.push_back(xy(path.getState(i)));
                return out;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
