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

#include "LegPlanner.h"

#include <string>
#include <utility>

#include "Format.h"
#include "Paths.h"
#include "Timing.h"
#include "Waypoints.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                /** The planning world of the current map (distance field rebuilt). */
                World buildPlanningWorld(const octomap::OcTree &tree, const Body &body, const Progress &progress)
                {
                    WorldOptions options;
                    options.engine = EngineKind::Fast;
                    options.unknown = UnknownPolicy::Occupied;
                    options.field.progress = progress;
                    return makeWorld(tree, body, SpaceKind::SE2, options);
                }
            } // namespace

            LegPlanner::LegPlanner(const Robot &robot, const Eigen::Vector2d &goal, double budget, Progress progress,
                                   LogFunction log, DecisionLog &decide)
                : robot_(robot), goal_(goal), target_(goal), budget_(budget), progress_(std::move(progress)),
                  log_(std::move(log)), decide_(decide)
            {
            }

            PlanAndSmooth LegPlanner::plan(const Pose2 &from)
            {
                const auto tf = Clock::now();
                const World planning = buildPlanningWorld(*robot_.tree, robot_.model.planningBody(), progress_);
                timings_.fieldSeconds += secondsSince(tf);
                ++timings_.fieldBuilds;
                const bool goalFree = planning.engine->isFree(bodyPose(goal_.x(), goal_.y()));
                if (goalFree)
                {
                    PlanAndSmooth r = attempt(planning, from, goal_);
                    if (r.plan.solved)
                    {
                        target_ = goal_;
                        return r;
                    }
                }
                return viaWaypoint(planning, from, goalFree);
            }

            PlanAndSmooth LegPlanner::attempt(const World &planning, const Pose2 &from, const Eigen::Vector2d &to)
            {
                PlanAndSmooth r =
                    planAndSmooth(planning, *robot_.tree, robot_.model, from, to, budget_, progress_, log_);
                r.fieldBytes = planning.field ? planning.field->memoryBytes() : 0;
                timings_.planSeconds += r.plan.seconds;
                ++timings_.plans;
                if (r.smoothedOk)
                {
                    timings_.smoothMs += r.smoothMs;
                    ++timings_.smoothings;
                }
                return r;
            }

            PlanAndSmooth LegPlanner::viaWaypoint(const World &planning, const Pose2 &from, bool goalFree)
            {
                const double now = (Eigen::Vector2d(from.x, from.y) - goal_).norm();
                PlanAndSmooth r;
                for (const Eigen::Vector2d &w : waypointsTowards(planning, robot_.tree->getResolution(),
                                                                 Eigen::Vector2d(from.x, from.y), goal_, now - 0.5))
                {
                    r = attempt(planning, from, w);
                    if (!r.plan.solved)
                        continue;
                    target_ = w;
                    decide_(robot_.sim.time(),
                            std::string(goalFree ? "no path to the goal in the mapped space"
                                                 : "the goal is not free in the mapped space (unknown or occupied)") +
                                ": heading for (" + fmt(w.x()) + ", " + fmt(w.y()) + "), " + fmt((w - goal_).norm()) +
                                " m from it, to map on from there");
                    return r;
                }
                r.plan.solved = false;
                return r;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
