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

// Depth images into beams: the pixel rays, the stride, end-voxel discretising and max-range clearing of
// Mapper::insertDepthImage().

#ifndef ARCNAV_MAPPING_DEPTH_BEAMS_
#define ARCNAV_MAPPING_DEPTH_BEAMS_

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/mapping/Mapper.h"

namespace arcnav
{
    /** \brief The ray through pixel (u, v) of \e intrinsics in the optical frame, scaled so that z = 1. */
    Eigen::Vector3d pixelRay(const Intrinsics &intrinsics, int u, int v);

    /** \brief The beams of one depth image, in the world frame, in pixel order. */
    struct DepthBeams
    {
        /** \brief Where each beam ends: a return, its end voxel's centre (discretised) or a max-range point. */
        std::vector<octomap::point3d> ends_world;
        /** \brief Pixels looked at. */
        std::size_t pixels{0};
    };

    /** \brief The beams \e options choose from \e image seen from \e T_world_sensor: \e tree gives the voxels of
        the discretising, \e clearRange how far along its pixel ray (depth, m) a max-range beam reaches. Throws
        arcnav::Error naming the intrinsics if they are not a pinhole camera. */
    DepthBeams depthBeams(const DepthImage &image, const Intrinsics &intrinsics,
                          const Eigen::Isometry3d &T_world_sensor, const DepthInsertOptions &options,
                          const octomap::OcTree &tree, double clearRange);
} // namespace arcnav

#endif
