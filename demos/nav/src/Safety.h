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

// The robot's safety stage: the safety lidar, the moving-obstacle tracker and the collision monitor between the
// commands and the wheels.

#ifndef ARCNAV_NAV_SAFETY_
#define ARCNAV_NAV_SAFETY_

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/common/Image.h"
#include "arcnav/mapping/MapChange.h"
#include "arcnav/control/CollisionMonitor.h"
#include "arcnav/control/ObstacleTracker.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/SafetyLidar.h"
#include "arcnav/sim/World.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief What the safety stage did over a run. */
            struct SafetyCounts
            {
                /** Onsets of each monitor action; a stop counts when it stops a moving command at the wheels or makes
                    the path follower wait (each is a decision in decisions.log). */
                int stops{0}, giveWays{0}, slowdowns{0}, approaches{0};
                int movingTracks{0};          ///< tracks found to move
                std::size_t pixelsMasked{0};  ///< map-frame pixels on moving tracks kept out of the map
                std::size_t voxelsCleared{0}; ///< occupied voxels where a moving track came from, seen through
            };

            /** \brief The safety stage of the simulated robot. Every scanPeriod it takes a safety-lidar scan (true
                pose, placed at the EKF's pose) and updates the tracker with the points the map does not explain
                (no occupied voxel at or beside them) from the scan and the latest
                live depth frame; filter() passes each velocity command through the collision monitor, on the
                scan's and the live frame's points and the moving tracks' predicted motion. */
            class Safety
            {
            public:
                static constexpr double scanPeriod = 0.1; ///< [s]

                /** \brief With \e monitor false commands pass unchanged; with \e tracking false nothing is tracked
                    (no prediction, nothing kept out of the map); \e fullSpeedAway is the monitor's
                    CollisionMonitorParams::fullSpeedAway. \e report gets the monitor's stops and give-ways and the
                    tracks' first sightings (time, sentence; may be empty). */
                Safety(const RobotModel &model, bool monitor, bool tracking, bool fullSpeedAway,
                       std::function<void(double, const std::string &)> report);

                /** \brief A scan and a tracker update when one is due at \e t; then the occupied voxels the scan
                    sees through near where a moving track was first seen are freed (recorded in \e changes when
                    given). */
                void sense(double t, const Pose2 &truePose, const Pose2 &estimated, double yawRate,
                           const sim::World &world, octomap::OcTree &map, MapChanges *changes = nullptr);
                /** \brief The live depth frame at \e t (its obstacle points, 2D, for the monitor; \e frame for the
                    tracker). */
                void setLiveFrame(double t, const std::vector<Eigen::Vector2d> &points, const DepthImage &frame,
                                  double fx, double fy, double cx, double cy, const Eigen::Isometry3d &T_world_optical);
                /** \brief The command to send at \e t: \e command through the monitor (logged). */
                VelocityCommand filter(double t, const Pose2 &pose, const VelocityCommand &current,
                                       const VelocityCommand &command);
                /** \brief The command to send at \e t while the robot is blind (\e why: which sensor is silent):
                    with the monitor, a stop whatever the obstacles, no give-way (logged as filter()'s decisions are);
                    without it, \e command unchanged. */
                VelocityCommand hold(double t, const VelocityCommand &command, const std::string &why);
                /** \brief What the monitor would do with \e command (not logged). */
                control::MonitorDecision preview(double t, const Pose2 &pose, const VelocityCommand &current,
                                                 const VelocityCommand &command) const;
                /** \brief Pixels of \e frame (taken at \e t) whose points lie on a moving track become NaN (no data):
                    kept out of the map. */
                void mask(DepthImage &frame, double fx, double fy, double cx, double cy,
                          const Eigen::Isometry3d &T_world_optical, double t);
                /** \brief The path follower waits because preview() stops its command: a stop of the monitor's. */
                void countWait()
                {
                    ++counts_.stops;
                }
                /** \brief Moving tracks that have stood still for standAfter, and settled tracks (marked possible):
                    obstacles for the planner. */
                std::vector<control::MovingObstacle> standing(double t) const;
                /** \brief A moving track or a possible person whose disc comes within \e reach of \e p: its id, else
                    -1. */
                int movingNear(const Eigen::Vector2d &p, double reach, double t) const;

                /** \brief How far the monitor keeps the robot from a person who paused and may set off (its
                    pausedStopMargin) [m]: the planner keeps its paths that far from them too. */
                double keepOut() const
                {
                    return monitorStage_.params().pausedStopMargin;
                }
                bool monitoring() const
                {
                    return monitor_;
                }
                const SafetyCounts &counts() const
                {
                    return counts_;
                }
                const std::vector<std::string> &monitorLog() const
                {
                    return monitorStage_.log();
                }
                const control::ObstacleTracker &tracker() const
                {
                    return tracker_;
                }
                /** \brief The last scan's points [m, world]. */
                const std::vector<Eigen::Vector2d> &scanPoints() const
                {
                    return scan_;
                }

                /** \brief Points farther than this from the robot are not tracked [m]: the scan's beams (1 degree
                   apart) are 10 cm apart there, and a person stays a cluster. */
                static constexpr double trackRange = 6.0;
                /** \brief Unknown space this near the robot explains no point [m] while the robot does not turn (faster
                    than 0.2 rad/s); farther away, or while it turns, it does. */
                static constexpr double unknownReach = 3.0;

                /** \brief A point this near a scan point the map explains is no track's [m]. */
                static constexpr double besideMapped = 0.25;

                /** \brief A moving track standing this long becomes a planning obstacle [s]. */
                static constexpr double standAfter = 1.0;

                /** \brief Occupied voxels this near where a moving track was first seen [m] are freed when a scan beam
                    passes through them (at the scan's height) and no scan point lies within seenThroughGap of them:
                    where a person stood before they were seen to move (the map holds them as an obstacle, and points
                    on occupied voxels are not tracked). */
                static constexpr double seenThroughReach = 1.2;
                static constexpr double seenThroughGap = 0.2; ///< [m]

                /** \brief The map's occupied voxels this near the robot [m], from mapBandMin to the body's top, are
                    obstacles of the monitor's give-way motions (one that turns or backs the robot moves where the
                    scan plane and the camera's view may miss what stands: a table top). */
                static constexpr double mapReach = 1.8;
                static constexpr double mapBandMin = 0.1; ///< [m]: above the floor filter's layer

                /** \brief Someone who has stood since before the robot looked is in the map, and points on occupied
                    voxels are not tracked: a run of the scan's points the size of a person (at most personExtent from
                    its mean), with no other return within personGap of it, on a column the map holds occupied
                    between personChest and personHead (a table, a chair, a crate or a cart is lower) and not above
                    personHead (a column of the building is higher), is tracked all the same. The tracks of such runs
                    are possible people: the monitor passes them as it passes a person who paused, their points
                    staying static obstacles, and one at the goal is waited for. [m] */
                static constexpr double personExtent = 0.35;
                static constexpr double personGap = 0.25;
                static constexpr double personChest = 1.05, personHead = 1.95;

            private:
                /** \brief Counts and reports the monitor's decision \e d on \e command when it changes. */
                void note(double t, const VelocityCommand &command, const control::MonitorDecision &d);
                /** \brief Whether the map explains a point: in or beside an occupied voxel. */
                bool explained(const octomap::OcTree &map, const Eigen::Vector3d &p) const;
                void updateTracks(double t, const octomap::OcTree &map);
                /** \brief Frees the voxels the last scan sees through near where moving tracks were first seen. */
                void clearSeenThrough(octomap::OcTree &map, MapChanges *changes);
                /** \brief Frees the whole spot (the track's disc, from the floor layer to a person's height) where a
                    possible person who has walked off stood, once a scan beam passes through its middle (within
                    seenThroughGap of its centre, returning beyond it) and no scan point lies in it. */
                void freeWhereTheyStood(octomap::OcTree &map, MapChanges *changes);
                /** \brief Whether \e tr is passed as a possible person: it stood since before the robot looked, or it
                    settled. */
                bool isPossiblePerson(const control::Track &tr) const;
                /** \brief Frees the column of occupied voxels at \e q from the floor layer to a person's height. */
                void freeColumn(octomap::OcTree &map, const Eigen::Vector2d &q, MapChanges *changes);
                /** \brief The map's occupied voxels within mapReach of the robot in the body's band, as 2D points
                    (one per column of the map's resolution). */
                std::vector<Eigen::Vector2d> mapPointsNear(const octomap::OcTree &map) const;
                /** \brief Flags the scan's points on possible people (see personExtent) that the map explains; their
                    runs' means in \e centres. */
                std::vector<char> possiblePeople(const octomap::OcTree &map,
                                                 std::vector<Eigen::Vector2d> &centres) const;
                /** \brief Whether the map holds a person-high column within 0.4 m of \e c (see personChest). */
                bool personHighColumn(const octomap::OcTree &map, const Eigen::Vector2d &c) const;
                /** \brief The moving tracks, and the possible people standing (no velocity), for the monitor. */
                std::vector<control::MovingObstacle> monitorTracks(double t) const;

                RobotModel model_;
                bool monitor_, tracking_;
                std::function<void(double, const std::string &)> report_;
                sim::SafetyLidar lidar_;
                control::ObstacleTracker tracker_;
                control::CollisionMonitor monitorStage_;
                double nextScan_{0.0}, liveStamp_{-1e9};
                Eigen::Vector2d robotAt_{Eigen::Vector2d::Zero()}; ///< the EKF's position at the last scan
                bool turning_{false};                              ///< the robot turned at the last scan
                std::vector<Eigen::Vector2d> scan_, live_;
                std::vector<Eigen::Vector3d> liveCandidates_; ///< the live frame's points in the tracking band
                control::MonitorAction last_{control::MonitorAction::Pass};
                std::vector<int> reported_;
                std::vector<int> possible_; ///< ids of standing tracks that are possible people
                /** \brief Where a moving track was first seen. */
                struct Birth
                {
                    int id;
                    Eigen::Vector2d at;
                    double radius;
                    bool possible;     ///< a possible person's: it stood there since before the robot looked
                    bool freed{false}; ///< its spot freed whole (freeWhereTheyStood)
                };
                std::vector<Birth> births_;
                SafetyCounts counts_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
