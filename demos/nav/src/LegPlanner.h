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

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <octomap/OcTree.h>

#include "arcnav/nav/Navigator.h"
#include "arcnav/world/IncrementalWorld.h"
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
            /** \brief The map the robot plans on: its own map under UnknownSpace::Occupied; under Hidden its own map
                in which the unknown voxels hidden behind surfaces (Robot::hidden) near where the robot has been
                (Robot::visited) are occupied and the rest of unknown space is free, with a free voxel at the goal so
               that the goal lies inside the map's bounds. Those voxels are overrides of the robot's map
               (CollisionMap), not a copy of it. */
            struct PlanningMap
            {
                std::vector<VoxelChange> overrides;
                UnknownPolicy unknown;
                std::size_t hidden; ///< unknown voxels made occupied
            };

            /** \brief The planning map of \e robot under \e policy for a leg to \e goal: hiddenOverrides() and the
                discs of the moving tracks that stand (Safety::standing) occupied. */
            PlanningMap planningMap(const Robot &robot, UnknownSpace policy, const Eigen::Vector2d &goal);
            /** \brief The overrides of unknown space alone (see PlanningMap). */
            PlanningMap hiddenOverrides(const Robot &robot, UnknownSpace policy, const Eigen::Vector2d &goal);

            /** \brief The options of the SE(2) planning world for \e model's planning body and margin, with unknown
                space \e unknown and the fast engine. */
            WorldOptions planningWorldOptions(const RobotModel &model, UnknownPolicy unknown, const Progress &progress);

            /** \brief What the planning body touches at a pose: the voxel and what it is. */
            struct BodyContact
            {
                Eigen::Vector3d voxel; ///< its centre [m]
                std::string what;      ///< "an occupied voxel", "an unknown voxel", ...
            };

            /** \brief How far (m) a leg may start from the robot when the robot's own pose is blocked on the planning
                map: the robot steps straight out to the nearest free pose. */
            inline constexpr double escapeDistance = 0.5;

            /** \brief Plans the robot's legs on its current map: to the goal if the map has it free and a path to
                it; otherwise to the mapped free pose nearest the goal that 2BIT* reaches (at least half a metre
                nearer than the robot), to map on from there. Each plan brings one IncrementalWorld up to date with
                the planning map: its distance field follows the map's changes and is rebuilt only when the map
                outgrows its window. */
            class LegPlanner
            {
            public:
                /** \brief What the plans took, summed. */
                struct Timings
                {
                    double planSeconds{0.0}, smoothMs{0.0};
                    int plans{0}, smoothings{0};
                    /** The planning map (a copy of the map with the hidden voxels marked) made for each plan. */
                    double mapSeconds{0.0};
                    /** The planning world's distance field: built (first plan, and when the map left its window),
                        or updated with the voxels that changed. */
                    double fieldBuildSeconds{0.0}, fieldUpdateSeconds{0.0}, worstFieldUpdateSeconds{0.0};
                    int fieldBuilds{0}, fieldUpdates{0};
                    /** Latency of plan(): the planning map, the distance field, the planner and the smoother. */
                    double latencySeconds{0.0}, worstLatencySeconds{0.0};
                    int legs{0}; ///< calls of plan()
                };

                /** \brief For \e robot (its map and clock), which must outlive this; \e budget per plan [s]. From now
                    on the robot keeps its map's changes (Robot::mapChanges) for the planning world, until this ends. */
                LegPlanner(Robot &robot, const Eigen::Vector2d &goal, UnknownSpace policy, double budget,
                           Progress progress, LogFunction log, DecisionLog &decide);
                ~LegPlanner();
                LegPlanner(const LegPlanner &) = delete;
                LegPlanner &operator=(const LegPlanner &) = delete;

                /** \brief The next leg from \e from (unsolved: no path to the goal nor to a waypoint). */
                PlanAndSmooth plan(const Pose2 &from);

                /** \brief A plan from \e from on the latest map within \e budget [s], taken (the leg and its target
                    become the planner's) only when it is better than the current leg, which has \e remaining [m]
                    left: it reaches the goal where the current leg ends at a waypoint, or it reaches the same
                    target and is shorter by 10 % of \e remaining, at least 0.25 m. Otherwise nothing changes. */
                std::optional<PlanAndSmooth> better(const Pose2 &from, double remaining, double budget);

                /** \brief The first voxel that makes the planning body at \e at collide on the current planning map:
                    occupied, or unknown and hidden near where the robot has been (or unknown at all, under
                   UnknownSpace::Occupied). */
                std::optional<BodyContact> contactAt(const Eigen::Vector2d &at) const;

                /** \brief Whether \e path from index \e from on is still free for the planning body on the current
                    planning map (after the blocked stretch within escapeDistance that the robot stands in): no voxel
                   that a sphere of the planning body touches there is occupied, or unknown and hidden near where the
                   robot has been (or unknown at all, under UnknownSpace::Occupied); if not, \e blocked is its first
                   blocked point. */
                bool stillFree(const std::vector<Eigen::Vector2d> &path, std::size_t from,
                               Eigen::Vector2d &blocked) const;

                /** \brief Where the last solved leg ends: the goal or a waypoint. */
                const Eigen::Vector2d &target() const
                {
                    return target_;
                }

                /** \brief Why the last unsolved plan() found no leg. */
                const std::string &failure() const
                {
                    return failure_;
                }

                /** \brief The goal. */
                const Eigen::Vector2d &goal() const
                {
                    return goal_;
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
                PlanAndSmooth planLeg(const Pose2 &from);
                /** \brief A decision of planning at \e t: logged, or kept for better() to log if its plan is taken. */
                void decide(double t, const std::string &what);
                /** \brief " (the planning body touches ... at (x, y, z))", or "" when the body is free at \e at. */
                std::string contactText(const Eigen::Vector2d &at) const;
                /** \brief The leg from \e from (free) on \e planning: the goal, else a waypoint. */
                PlanAndSmooth plan(const World &planning, const Pose2 &from, bool goalFree);
                /** \brief The free pose nearest \e at within \e within (m), on rings a voxel apart. */
                std::optional<Eigen::Vector2d> nearestFree(const World &planning, const Eigen::Vector2d &at,
                                                           double within) const;
                PlanAndSmooth attempt(const World &planning, const Pose2 &from, const Eigen::Vector2d &to);
                PlanAndSmooth viaWaypoint(const World &planning, const Pose2 &from, bool goalFree);

                Robot &robot_; ///< read, and its map's changes taken at each plan
                Eigen::Vector2d goal_, target_;
                UnknownSpace policy_;
                double budget_;
                Progress progress_;
                LogFunction log_;
                DecisionLog &decide_;
                /** \brief Within better(): decisions wait in pending_ until its plan is taken. */
                bool trial_{false};
                std::vector<std::pair<double, std::string>> pending_;
                IncrementalWorld world_;
                Timings timings_;
                std::string failure_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
