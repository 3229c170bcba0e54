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

#ifndef ARCNAV_MAPPING_MAP_CHANGE_
#define ARCNAV_MAPPING_MAP_CHANGE_

#include <cstdint>
#include <vector>

#include <octomap/OcTreeKey.h>

namespace arcnav
{
    /** \brief An OcTreeKey as one integer: x | y << 16 | z << 32. */
    inline std::uint64_t packKey(const octomap::OcTreeKey &k)
    {
        return std::uint64_t(k[0]) | (std::uint64_t(k[1]) << 16) | (std::uint64_t(k[2]) << 32);
    }

    /** \brief The key packKey() packed. */
    inline octomap::OcTreeKey unpackKey(std::uint64_t packed)
    {
        return octomap::OcTreeKey(std::uint16_t(packed), std::uint16_t(packed >> 16), std::uint16_t(packed >> 32));
    }

    /** \brief A voxel (full depth) whose class an update of the map changed: it became known, or its log-odds
        crossed the map's occupancy threshold (with either of octomap's tests, >= or >). Its log-odds before the
        update (if it was known) and after it are given, so that a consumer decides with its own rule. */
    struct MapChange
    {
        octomap::OcTreeKey key;
        bool wasKnown{false}; ///< false: the voxel was unknown (not in the tree) before the update
        float before{0.0f};   ///< its log-odds before the update, if it was known
        float after{0.0f};    ///< its log-odds after the update
    };

    /** \brief The changes of a map since someone last took them, in the order they happened (a voxel may appear
        more than once). */
    using MapChanges = std::vector<MapChange>;
} // namespace arcnav

#endif
