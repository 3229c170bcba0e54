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

#ifndef ARCNAV_MAPPING_HIDDEN_SPACE_
#define ARCNAV_MAPPING_HIDDEN_SPACE_

#include <cstddef>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/common/Image.h"
#include "arcnav/mapping/Mapper.h"

namespace arcnav
{
    /** \brief The space that depth frames showed to lie behind a surface: a voxel is hidden when, in some frame,
        it projects into the image within range and the pixel it projects to has a return nearer than the voxel
        by more than the voxel's diagonal.

        A map leaves three kinds of space unknown: space hidden behind surfaces; space never in view (above or
        below the camera's vertical field of view, behind it, beyond its range); and space in view that no beam
        happened to cross (between the beams of a strided or distant image, along grazing beams). Only the first
        is evidence of something the camera could not see past; a robot can plan through the others and look as
        it comes. HiddenSpace keeps the first, for the voxels of a height band, as one bit per voxel in each map
        column. */
    class HiddenSpace
    {
    public:
        /** \brief Voxels of \e resolution (m), the map's, whose centres lie in [zMin, zMax] (m; at most 64 voxel
            layers). Throws arcnav::Error on a bad resolution or band. */
        HiddenSpace(double resolution, double zMin, double zMax);

        /** \brief Add what \e depth (metres along the optical axis; +inf or NaN: no return) seen from
            \e T_world_sensor (optical frame) with \e intrinsics hides, up to depth \e range (m). Pixel (u, v)
            looks along ((u - cx) / fx, (v - cy) / fy, 1). */
        void addView(const DepthImage &depth, const Intrinsics &intrinsics, const Eigen::Isometry3d &T_world_sensor,
                     double range);

        /** \brief Whether the voxel holding \e p is hidden (false outside the band). */
        bool hidden(const Eigen::Vector3d &p) const;

        /** \brief The hidden voxels that \e tree (of this resolution) still calls unknown. With \e standingOnly,
            only those that an object standing on the floor could fill: no voxel of the band below them in their
            column is known free in \e tree. A camera below an overhang sees its underside, so what stays hidden
            above a column seen free is the space above other surfaces (behind a table top seen from below its
            height), not an object in the air. */
        std::vector<octomap::OcTreeKey> hiddenUnknown(const octomap::OcTree &tree, bool standingOnly = false) const;

        /** \brief Whether the voxel holding \e p is hidden, unknown in \e tree and, with \e standingOnly, has no
            known free voxel of the band below it (as hiddenUnknown()). */
        bool hiddenUnknown(const octomap::OcTree &tree, const Eigen::Vector3d &p, bool standingOnly = false) const;

        /** \brief Hidden voxels, known or not. */
        std::size_t count() const;

        /** \brief Voxel edge length (m). */
        double resolution() const
        {
            return resolution_;
        }

    private:
        /** \brief The voxel index holding \e coordinate (m). */
        std::int64_t index(double coordinate) const;

        /** \brief The hash key of column (i, j). */
        static std::uint64_t key(std::int64_t i, std::int64_t j);

        /** \brief Voxel edge length (m). */
        double resolution_;
        /** \brief Index of the band's lowest voxel layer, and how many layers it has. */
        std::int64_t firstLayer_;
        int layers_;
        /** \brief For each column with a hidden voxel, bit k for layer firstLayer_ + k. */
        std::unordered_map<std::uint64_t, std::uint64_t> columns_;
    };
} // namespace arcnav

#endif
