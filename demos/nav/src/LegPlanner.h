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

// The demo's leg planner: goal or waypoint, on the current map.

#ifndef ARCNAV_NAV_LEG_PLANNER_
#define ARCNAV_NAV_LEG_PLANNER_

#include <Eigen/Core>

#include "arcnav/nav/Navigator.h"
#include "arcnav/world/StateSpaces.h"
#include "DecisionLog.h"
#include "PlanAndSmooth.h"
#include "Robot.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief Plans the robot's legs on its current map: to the goal if the map has it free and a path to
                it; otherwise to the mapped free pose nearest the goal that 2BIT* reaches (at least half a metre
                nearer than the robot), to map on from there. Each plan rebuilds the planning world (the distance
                field) from the map. */
            class LegPlanner
            {
            public:
                /** \brief What the plans took, summed. */
                struct Timings
                {
                    double planSeconds{0.0}, smoothMs{0.0}, fieldSeconds{0.0};
                    int plans{0}, smoothings{0}, fieldBuilds{0};
                };

                /** \brief For \e robot (its map and clock), which must outlive this; \e budget per plan [s]. */
                LegPlanner(const Robot &robot, const Eigen::Vector2d &goal, double budget, Progress progress,
                           LogFunction log, DecisionLog &decide);

                /** \brief The next leg from \e from (unsolved: no path to the goal nor to a waypoint). */
                PlanAndSmooth plan(const Pose2 &from);

                /** \brief Where the last solved leg ends: the goal or a waypoint. */
                const Eigen::Vector2d &target() const
                {
                    return target_;
                }

                /** \brief Whether the last solved leg ends at the goal. */
                bool targetIsGoal() const
                {
                    return target_ == goal_;
                }

                const Timings &timings() const
                {
                    return timings_;
                }

            private:
                PlanAndSmooth attempt(const World &planning, const Pose2 &from, const Eigen::Vector2d &to);
                PlanAndSmooth viaWaypoint(const World &planning, const Pose2 &from, bool goalFree);

                const Robot &robot_;
                Eigen::Vector2d goal_, target_;
                double budget_;
                Progress progress_;
                LogFunction log_;
                DecisionLog &decide_;
                Timings timings_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
