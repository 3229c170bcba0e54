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

#ifndef ARCNAV_WORLD_COLLISION_MAP_
#define ARCNAV_WORLD_COLLISION_MAP_

#include <memory>
#include <vector>

#include <cstdint>
#include <utility>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/mapping/MapChange.h"

namespace arcnav
{
    /** \brief A voxel of the map that changed: its key in the map's octree and whether it is an obstacle now. */
    struct VoxelChange
    {
        octomap::OcTreeKey key;
        bool occupied;
    };

    /** \brief How space the map has never seen is treated. */
    enum class UnknownPolicy
    {
        Occupied, ///< unknown space is an obstacle (default, safe)
        Free      ///< unknown space is free
    };

    /** \brief The map as both collision engines see it: a copy of an octomap::OcTree in which every voxel is
        either occupied or free, decided once with the source tree's own test (OcTree::isNodeOccupied, i.e. the
        tree's occupancy threshold), and unknown voxels are made occupied or left out by the UnknownPolicy.

        Deciding once keeps the two engines consistent: FCL calls a node occupied at log-odds >= threshold and
        octomap at > threshold; here occupied leaves are far above and free leaves far below any threshold. */
    class CollisionMap
    {
    public:
        /** \brief Build from \e source (not modified), with the voxels of \e overrides (keys at full depth) then
            made occupied or free, as if they had been set so in the source: a planning map that differs from the
            robot's map in a few voxels (space hidden behind surfaces) without a copy of the whole map. The bounds
            include the overridden voxels. Throws arcnav::Error if the map has no known voxel. */
        CollisionMap(const octomap::OcTree &source, UnknownPolicy unknown,
                     const std::vector<VoxelChange> &overrides = {});

        /** \brief Brings the map up to date in place with \e changes of \e source (the source's own changes since this
            map was built or last updated: Mapper::recordChanges) and with \e overrides instead of the ones it had,
            visiting only those voxels. Afterwards its obstacles and bounds are those of a CollisionMap built anew from
            \e source with \e overrides (under UnknownPolicy::Free the tree may lack free leaves that a new one has;
            they answer as unknown space, free, does). Returns the voxels whose obstacle status changed, in order (a
            voxel may appear more than once). Changes missing from \e changes are not seen. */
        std::vector<VoxelChange> update(const octomap::OcTree &source, const MapChanges &changes,
                                        const std::vector<VoxelChange> &overrides);

        /** \brief The classified tree (occupied leaves +2 log-odds, free leaves -2, threshold 0.5). */
        const std::shared_ptr<const octomap::OcTree> &tree() const
        {
            return tree_;
        }

        /** \brief Bounds of the source map's known voxels (m): states whose body origin lies outside are invalid. */
        const Eigen::AlignedBox3d &bounds() const
        {
            return bounds_;
        }

        /** \brief Voxel edge length (m). */
        double resolution() const
        {
            return tree_->getResolution();
        }

        /** \brief The unknown-space policy the map was built with. */
        UnknownPolicy unknownPolicy() const
        {
            return unknown_;
        }

        /** \brief True when the voxel containing \e p is an obstacle (occupied, or unknown under Occupied). */
        bool isObstacle(const Eigen::Vector3d &p) const;

        /** \brief Log-odds stored for occupied leaves of the classified tree. */
        static constexpr float occupiedLogOdds = 2.0f;
        /** \brief Log-odds stored for free leaves of the classified tree. */
        static constexpr float freeLogOdds = -2.0f;

    private:
        /** Overrides by packed key (packKey), sorted. */
        using Overrides = std::vector<std::pair<std::uint64_t, bool>>;
        static Overrides sorted(const std::vector<VoxelChange> &overrides);
        /** Whether the voxel \e key is an obstacle in \e source (a source leaf by its threshold, unknown space by
            the policy). */
        bool sourceObstacle(const octomap::OcTree &source, const octomap::OcTreeKey &key) const;
        void setBounds();

        std::shared_ptr<octomap::OcTree> writable_;
        std::shared_ptr<const octomap::OcTree> tree_; ///< writable_, as the engines read it
        Eigen::AlignedBox3d sourceBounds_;            ///< the source's known voxels
        Eigen::AlignedBox3d bounds_;                  ///< sourceBounds_ and the overridden voxels
        Overrides overrides_;
        UnknownPolicy unknown_;
    };
} // namespace arcnav

#endif
