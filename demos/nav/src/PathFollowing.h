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

// The demo's path following with the blockage monitor.

#ifndef ARCNAV_NAV_PATH_FOLLOWING_
#define ARCNAV_NAV_PATH_FOLLOWING_

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arcnav/control/BlockageMonitor.h"
#include "arcnav/control/LocalObstacleGrid.h"
#include "arcnav/control/RegulatedPurePursuit.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/World.h"
#include "DecisionLog.h"
#include "LegPlanner.h"
#include "Robot.h"
#include "WorldContact.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief What following the path gave. */
            struct FollowOutcome
            {
                bool goalReached{false};
                std::string ending; ///< why following ended: the goal reached, or the decision that gave up
                int waits{0}, replans{0};
                int mapReplans{0};     ///< new legs because a map frame showed the path blocked
                int drivingReplans{0}; ///< plans on the latest map while driving (DemoOptions::replanPeriod)
                std::vector<double> drivingReplanTimes;              ///< when they were made (simulated time [s])
                int betterPaths{0};                                  ///< of those, taken because they were better
                int sensorStops{0};                                  ///< stops because a sensor fell silent
                double blindSeconds{0.0};                            ///< time stopped for a silent sensor [s]
                double controlStepUs{0.0};                           ///< mean time of a control step [us]
                std::vector<std::vector<Eigen::Vector2d>> replanned; ///< every later leg's smoothed path
                std::vector<std::string> monitorLog;                 ///< the blockage monitor's own log
            };

            /** \brief The demo's following phase: regulated pure pursuit at 20 Hz on the live depth frames (every
                0.1 s), mapping every 1 s and replanning when a map frame shows the path blocked, or on the latest map
               every DemoOptions::replanPeriod to take a better path; the blockage monitor decides when to wait and when
               to replan, a waypoint reached is looked around from and planned on from; the true body is checked against
               the static world (the people: PersonContact, at every step). */
            class PathFollowing
            {
            public:
                /** \brief Everything passed must outlive this; \e maxDrive [s] is when it gives up; \e events is
                    called with the simulated time before each step (the world's own changes, may be empty). */
                PathFollowing(Robot &robot, const sim::World &world, const DemoOptions &options, double maxDrive,
                              LegPlanner &legs, DecisionLog &decide, WorldContact &contact,
                              std::function<void(double)> events = {});

                /** \brief Follow \e path (and the legs after it) until the goal, giving up or \e maxDrive. */
                FollowOutcome run(const std::vector<Eigen::Vector2d> &path);
                /** \brief The first leg from \e from, waited for as planWaitingForGoal does (unsolved: none). */
                PlanAndSmooth firstLeg(const Pose2 &from);

            private:
                enum class Next
                {
                    Drive, ///< step the robot with the action's command
                    Again, ///< a new leg: compute the next command at once
                    Stop   ///< goal reached or given up
                };

                /** \brief Live frames and map frames due at \e t; true when a map frame shows the path blocked. */
                bool sense(double t);
                /** \brief The live frame due at \e t (the follower's obstacle grid and the safety stage). */
                void senseLive(double t);
                /** \brief The world's events, the live frame and the map frame due at \e t, with no path to check
                    (while standing or backing up). */
                void standStep(double t);
                /** \brief Stand for \e seconds, sensing and mapping. */
                void standFor(double seconds);
                /** \brief The back-up recovery (Nav2's BackUp behaviour): straight back along the robot's heading at
                    backUpSpeed, through the safety stage, sensing and mapping, until backUpDistance is driven, the
                    monitor would stop or turn the backward command, or twice the time it takes; returns where it
                    ended. */
                Pose2 backUp(double t);
                /** \brief Whether \e p is where the last static stop outlasted the wait (within backUpSpot); records
                    \e p as that place. */
                bool staticStopRepeats(const Pose2 &p);
                static constexpr double backUpDistance = 0.2; ///< [m]
                static constexpr double backUpSpeed = 0.15;   ///< [m/s]
                static constexpr double backUpSpot = 0.15;    ///< [m]
                /** \brief A leg from \e from; while there is none and a moving track or a possible person holds the
                    goal, stand (a second at a time, for up to goalPatience) and plan again: a goal blocked by
                    someone is waited for. */
                PlanAndSmooth planWaitingForGoal(const Pose2 &from);
                /** \brief How long the robot waits for something that moves to leave the goal [s]. */
                static constexpr double goalPatience = 60.0;
                /** \brief The sensor that has given nothing usable for too long at \e t (empty: none): odometry or
                    the IMU for 0.25 s, the live camera for 0.5 s. The robot then stands until it is back. */
                std::string silentSensor(double t) const;
                /** \brief Stand for one control period while \e sensor is silent (said once when it starts). */
                void standBlind(const std::string &sensor, double t);
                /** \brief The point of the current path nearest \e p. */
                std::size_t nearestOnPath(const Pose2 &p) const;
                /** \brief Whether the current path from the robot on is free on the current planning map. */
                bool pathAheadFree(double t);
                /** \brief At \e t, a plan on the latest map, followed when it is better (LegPlanner::better). */
                void replanWhileDriving(double t);
                /** \brief A new leg from \e p after the map filled in the path; false when there is none. */
                bool replanOnNewMap(const Pose2 &p, double t);
                /** \brief Turn once on the spot, mapping (as at a waypoint). */
                void lookAround();
                /** \brief planWaitingForGoal from \e from; when it finds no leg and the robot has not looked round in
                    the last lookAroundAge seconds, it turns on the spot to map and plans once more (Nav2's spin
                    recovery): the map changes as the robot drives, and what blocks the way to the goal may be space
                    half seen (hidden voxels round the goal, a person's trail). */
                PlanAndSmooth planLookingAround(const Pose2 &from);
                static constexpr double lookAroundAge = 5.0; ///< [s]
                double lastLookAround_{-1e9};                ///< when the robot last turned on the spot to map
                void reportChange(control::NavigationAction action, const control::FollowResult &step, double t);
                Next act(control::NavigationAction action, const Pose2 &p, double t);
                bool nextLeg(double t);
                void replan(const Pose2 &p, double t);
                void follow(const PlanAndSmooth &leg);
                void resume();
                /** \brief End following: \e reason becomes the outcome's ending and a decision. */
                void giveUp(const std::string &reason);
                /** \brief The true body against the true static world after a step. */
                void checkTruth();
                /** \brief What the robot does next, for the people's contact check (PersonContact::status). */
                void doing(const std::string &what);

                Robot &robot_;
                const sim::World &world_;
                const DemoOptions &options_;
                double maxDrive_;
                LegPlanner &legs_;
                DecisionLog &decide_;
                WorldContact &contact_;
                std::function<void(double)> events_;
                control::LocalObstacleGrid live_;
                control::RegulatedPurePursuit follower_;
                control::BlockageMonitor monitor_;
                control::NavigationAction lastAction_{control::NavigationAction::Continue};
                double nextLive_{0.0}, nextMap_{0.0}, nextReplan_{0.0}, controlSeconds_{0.0};
                double lastLiveFrame_{0.0}; ///< when the live camera last gave a usable frame
                std::string silent_;        ///< the sensor the robot stands for (empty: driving)
                std::string stoppedBy_; ///< why the collision monitor stops this step's command (empty: it does not)
                bool stoppedByStatic_{false};                           ///< the static points alone stop it
                bool staticStopKnown_{false};                           ///< a static stop has outlasted the wait before
                Eigen::Vector2d staticStopAt_{Eigen::Vector2d::Zero()}; ///< where the robot stood then
                int controlSteps_{0};
                FollowOutcome out_;
                std::vector<Eigen::Vector2d> current_; ///< the path being followed
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
