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

/* Authors: ARC Nav authors */

#ifndef ARCNAV_MAPPING_VIEW_HISTORY_
#define ARCNAV_MAPPING_VIEW_HISTORY_

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/mapping/Mapper.h"

namespace arcnav
{
    /** \brief The space a depth camera has looked into: for each column of the map's grid (x, y at the map's
        resolution), the vertical extent of the view frusta of all the frames added, up to the camera's range.

        A voxel inside that extent that the map still calls unknown lay in some frame's view, yet no beam reached
        it: it is hidden behind a surface (or between the beams of a strided image). An unknown voxel outside it
        was never in view: above or below the camera's vertical field of view, behind the robot, beyond range.
        The extent of a column is the hull of its frusta's intervals: exact for a camera at a fixed height and
        pitch, and larger (so more unknown space counts as hidden) otherwise. */
    class ViewHistory
    {
    public:
        /** \brief Columns of \e resolution (m): the resolution of the map whose unknown space this classifies. */
        explicit ViewHistory(double resolution);

        /** \brief Add the view of a \e width x \e height depth frame with \e intrinsics (pixel (u, v) looks along
            ((u - cx) / fx, (v - cy) / fy, 1)) from \e T_world_sensor (optical frame), up to depth \e range (m). */
        void addView(const Intrinsics &intrinsics, int width, int height, const Eigen::Isometry3d &T_world_sensor,
                     double range);

        /** \brief Whether the point \e p lay in the view of a frame added (its column's extent holds p.z). */
        bool inView(const Eigen::Vector3d &p) const;

        /** \brief The voxels of \e tree (at its finest depth) with centres in [zMin, zMax] that are unknown in
            \e tree and lay in view: the hidden ones. \e tree's resolution must be this history's. */
        std::vector<octomap::OcTreeKey> hiddenUnknown(const octomap::OcTree &tree, double zMin, double zMax) const;

        /** \brief Columns with a view. */
        std::size_t columns() const
        {
            return columns_.size();
        }

        /** \brief Voxel edge length and column width (m). */
        double resolution() const
        {
            return resolution_;
        }

    private:
        /** \brief A column's vertical extent in view (m). */
        struct Extent
        {
            float low, high;
        };

        /** \brief The column holding (x, y). */
        std::int64_t columnIndex(double coordinate) const;

        /** \brief The hash key of column (i, j). */
        static std::uint64_t key(std::int64_t i, std::int64_t j);

        /** \brief Column width (m). */
        double resolution_;
        /** \brief The extent in view of each column with one. */
        std::unordered_map<std::uint64_t, Extent> columns_;
    };
} // namespace arcnav

#endif
