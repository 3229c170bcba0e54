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

#ifndef ARCNAV_CONTROL_OBSTACLE_TRACKER_
#define ARCNAV_CONTROL_OBSTACLE_TRACKER_

#include <vector>

#include <Eigen/Core>

#include "arcnav/control/CollisionMonitor.h"

namespace arcnav
{
    namespace control
    {
        /** \brief Parameters of ObstacleTracker; every one has a default (doc/stack.md lists them). */
        struct ObstacleTrackerParams
        {
            double clusterDistance = 0.15;  ///< points nearer than this to a cluster's point join it [m]
            int minClusterPoints = 3;       ///< fewer points are noise
            double maxClusterExtent = 0.6;  ///< a cluster wider than this from its centre is no person [m]
            double gate = 0.5;              ///< a cluster joins the track predicted within this of it [m]
            double measurementNoise = 0.08; ///< standard deviation of a cluster's centre [m]
            double accelerationNoise = 1.5; ///< white acceleration of the constant-velocity model [m/s^2]
            int confirmHits = 3;            ///< updates before a track counts
            double maxUnseen = 1.0;         ///< a track not seen this long is dropped [s]
            double anchorDistance = 0.25;   ///< a track this far from its spot has left it [m]
            double standingTime = 0.5;      ///< a track that stays on its spot this long stands: no velocity [s]
            double minTravel = 0.6;         ///< a track moves once this far from where it was first seen [m]
            /** \brief Or sooner, when its filter's speed is at least startSpeed and startSigmas standard deviations of
                its velocity estimate, and it has left its spot once (someone setting off from standing) [m/s]. */
            double startSpeed = 0.4;
            double startSigmas = 2.0;
            double maxSpeed = 1.8;  ///< faster than people walk: a cluster that jumps, not one that moves [m/s]
            double minRadius = 0.2; ///< the smallest radius given to a track [m]
            /** \brief A moving track that stays on its spot this long [s] is settled: no longer something that moves
                but something standing that may be a person (someone waiting at a desk is part of the room by now; a
                piece of a wall that seemed to move, and whose points were kept out of the map for it, stands for
                good). It moves again as one who sets off from standing (it leaves its spot with a speed its filter
                is sure of). */
            double settleTime = 10.0;
        };

        /** \brief One tracked obstacle: a constant-velocity Kalman filter on its cluster's centre. */
        struct Track
        {
            int id{0};
            Eigen::Vector4d x{Eigen::Vector4d::Zero()};     ///< x, y [m], vx, vy [m/s] at \e stamp
            Eigen::Matrix4d P{Eigen::Matrix4d::Identity()}; ///< its covariance
            double stamp{0.0};                              ///< time of the state [s]
            double lastSeen{0.0};                           ///< time of the last update [s]
            double radius{0.25};                            ///< its cluster's extent [m]
            int hits{0};                                    ///< updates so far
            bool confirmed{false};                          ///< hits >= confirmHits
            /** \brief It is something that moves: confirmed, it has left its spot (anchorDistance from where it was)
                at least twice and it is minTravel from where it was first seen, no faster than maxSpeed (a cluster
                whose centre only jumps about, as a piece of wall sampled by different beams, has not moved); or,
                from standing, it has left its spot once with a speed its filter is sure of (startSpeed,
                startSigmas). */
            bool hasMoved{false};
            /** \brief It moved, then stood settleTime on its spot (hasMoved false until it sets off again; this stays
                true): what it is, is in the map where it settled. */
            bool settled{false};
            Eigen::Vector2d birth{Eigen::Vector2d::Zero()};  ///< where it was first seen [m]
            Eigen::Vector2d anchor{Eigen::Vector2d::Zero()}; ///< where it was when it last left its spot [m]
            double standingSince{0.0}; ///< since when it has stayed within anchorDistance of \e anchor [s]
            int moves{0};              ///< how often it left its spot

            Eigen::Vector2d position() const
            {
                return x.head<2>();
            }
            Eigen::Vector2d velocity() const
            {
                return x.tail<2>();
            }
        };

        /** \brief Finds what moves among points the static map does not explain (the caller's test: e.g. in space
            the map has seen free): clusters them per frame, associates the clusters with the tracks' predicted
            positions (nearest first, within a gate) and updates a constant-velocity Kalman filter per track;
            unassociated clusters start tracks, tracks unseen for maxUnseen are dropped. */
        class ObstacleTracker
        {
        public:
            explicit ObstacleTracker(const ObstacleTrackerParams &params = ObstacleTrackerParams());

            /** \brief The points [m, world frame] of a frame at time \e t, seen from \e viewpoint_world (the sensors'
                position). */
            void update(double t, const std::vector<Eigen::Vector2d> &points_world,
                        const Eigen::Vector2d &viewpoint_world);

            /** \brief Every live track (tentative ones included). */
            const std::vector<Track> &tracks() const
            {
                return tracks_;
            }

            /** \brief The confirmed tracks that have moved, predicted to time \e t, for the collision monitor; one
                that stands (standingTime on its spot) with no velocity: its filter's velocity is noise. */
            std::vector<MovingObstacle> moving(double t) const;

            /** \brief A cluster of a frame: the centre of the body whose visible side it is, its radius, its points. */
            struct Cluster
            {
                Eigen::Vector2d centre;
                double extent;
                int points;
            };
            /** \brief The clusters of \e points_world seen from \e viewpoint_world. The sensors see the near half of a
                round body: its points' mean lies 2r/pi nearer the viewpoint than the body's centre, and their
                farthest from that mean sqrt(1 + 4/pi^2) r away; the centre is put back and the radius taken from
                that, so that the centre stays put as the robot walks round a standing person. */
            std::vector<Cluster> cluster(const std::vector<Eigen::Vector2d> &points_world,
                                         const Eigen::Vector2d &viewpoint_world) const;

            const ObstacleTrackerParams &params() const
            {
                return params_;
            }

        private:
            void predictTo(Track &track, double t) const;
            void correct(Track &track, const Cluster &c, double t) const;

            ObstacleTrackerParams params_;
            std::vector<Track> tracks_;
            int nextId_{1};
        };
    } // namespace control
} // namespace arcnav

#endif
