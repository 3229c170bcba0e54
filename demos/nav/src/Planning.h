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

// The planning call of the stack: 2BIT* from the planner registry, timed to its first solution.

#ifndef ARCNAV_NAV_PLANNING_
#define ARCNAV_NAV_PLANNING_

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "arcnav/nav/Navigator.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief The planner the stack plans with, by its name in arcnav::planners' registry: 2BIT*. */
            inline constexpr const char *stackPlanner = "BITstar2";

            /** \brief What one timed planner call gave, in any state space. */
            struct TimedSolve
            {
                bool solved{false};
                double firstSeconds{0.0}, firstCost{0.0}, finalCost{0.0}, seconds{0.0};
                std::shared_ptr<ompl::geometric::PathGeometric> path; ///< the planner's states (null: unsolved)
            };

            /** \brief The stack's planner (path length) from \e start to \e goal: first to the first exact solution
                (timed), then on for the rest of \e budget seconds. */
            TimedSolve solveTimed(const ompl::base::SpaceInformationPtr &si, const ompl::base::ScopedState<> &start,
                                  const ompl::base::ScopedState<> &goal, double budget, const Progress &progress);

            /** \brief What one SE(2) plan gave. */
            struct PlanOutcome
            {
                bool solved{false};
                double firstSeconds{0.0}, firstCost{0.0}, finalCost{0.0}, seconds{0.0};
                std::vector<Eigen::Vector2d> path;     ///< interpolated every ~5 cm
                std::vector<Eigen::Vector2d> vertices; ///< the planner's states (its straight segments' ends)
            };

            /** \brief Plan from (x, y, yaw) to (gx, gy) in \e si (SE(2)) with solveTimed(); the goal heading points
                from the start to the goal. */
            PlanOutcome planSE2(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &start,
                                const Eigen::Vector2d &goal, double budget, const Progress &progress);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
