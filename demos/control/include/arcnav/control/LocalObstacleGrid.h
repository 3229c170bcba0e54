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

#ifndef ARCNAV_CONTROL_LOCAL_OBSTACLE_GRID_
#define ARCNAV_CONTROL_LOCAL_OBSTACLE_GRID_

#include "arcnav/control/RegulatedPurePursuit.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <unordered_set>
#include <vector>

namespace arcnav
{
    namespace control
    {
        /** \brief Settings of LocalObstacleGrid. */
        struct LocalObstacleGridParams
        {
            double resolution = 0.05;  ///< cell size [m]
            double zMin = 0.05;        ///< points lower than this are floor [m]
            double zMax = 1.0;         ///< points higher than this are above the robot [m]
            double maxRange = 4.0;     ///< depth beyond this is ignored [m]
            double searchRadius = 2.0; ///< clearance() returns at most this [m]
            int pixelStride = 1;       ///< use every n-th pixel in each direction
        };

        /** \brief The obstacles of the live depth frames as occupied cells of a 2D grid (any height between zMin and
            zMax), for the follower's clearance callback: what the robot sees now, independent of the map. */
        class LocalObstacleGrid
        {
        public:
            /** \brief An empty grid. */
            explicit LocalObstacleGrid(const LocalObstacleGridParams &params = LocalObstacleGridParams());

            /** \brief Forgets all obstacles (call before adding the newest frame for a "live" view). */
            void clear()
            {
                cells_.clear();
            }

            /** \brief Adds the returns of a depth image: \a depth row-major, metres along the optical axis, any value
                that is not finite and positive meaning no return (NaN, 0, REP 117's +-inf); pinhole intrinsics; the
                optical frame (x right, y down, z forward) in the world. */
            void addDepthImage(const float *depth, int width, int height, double fx, double fy, double cx, double cy,
                               const Eigen::Isometry3d &T_world_optical);

            /** \brief Adds one point [m, world frame] if it is within the height band. */
            void addPoint(const Eigen::Vector3d &p_world);

            /** \brief Horizontal distance from (x, y) to the nearest occupied cell's edge, at most searchRadius. */
            double clearance(double x, double y) const;

            /** \brief clearance() as a callback (refers to this grid, which must outlive it). */
            ClearanceFunction clearanceFunction() const;

            /** \brief The occupied cells' centres [m, world frame]. */
            std::vector<Eigen::Vector2d> points() const;

            /** \brief Number of occupied cells. */
            std::size_t size() const
            {
                return cells_.size();
            }

        private:
            static std::uint64_t key(std::int64_t ix, std::int64_t iy)
            {
                return (static_cast<std::uint64_t>(ix) << 32) ^ (static_cast<std::uint64_t>(iy) & 0xffffffffu);
            }

            LocalObstacleGridParams params_;
            std::unordered_set<std::uint64_t> cells_;
        };
    } // namespace control
} // namespace arcnav

#endif
