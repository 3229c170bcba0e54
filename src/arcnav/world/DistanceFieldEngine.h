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

#ifndef ARCNAV_WORLD_DISTANCE_FIELD_ENGINE_
#define ARCNAV_WORLD_DISTANCE_FIELD_ENGINE_

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include <memory>

#include <octomap/OcTreeKey.h>

#include "arcnav/common/Progress.h"
#include "arcnav/world/CollisionEngine.h"

class DynamicEDT3D;

namespace arcnav
{
    /** \brief Settings of the distance-field engine; every one has a default. */
    struct DistanceFieldOptions
    {
        /** \brief The window (m) the field covers; default: the map's bounds grown by the body's bounding radius,
            the margin and two voxels. Obstacles outside the window are taken to lie just outside it. */
        std::optional<Eigen::AlignedBox3d> window;
        /** \brief Distances are computed up to this value (m); 0 picks the body's largest sphere radius plus the
            margin plus four voxels, the least that lets every state be decided. Larger values make clearance()
            (and with it the motion validator's skips) see further at the cost of build time. */
        double maxDistance{0.0};
        /** \brief Extra distance (voxels) subtracted for dynamicEDT3D's propagation, which is not proven exact. */
        double slackVoxels{0.5};
        /** \brief Told how far the build is (label "distance field"). */
        Progress progress;
        /** \brief The window's z range is a band the body never leaves (a ground robot, SE2, whose spheres stay at
           their heights): obstacles below and above it can never touch the body, so the distance bounds are not capped
           at the window's z faces and are bounds on the distance to the obstacles inside the band. The window must then
            hold every sphere's reach (radius and margin) in z. */
        bool heightBand{false};
        /** \brief Keep dynamicEDT3D's state after the build (29 bytes per window voxel) so that update() can apply
            changes of the map without a rebuild. */
        bool incremental{false};
    };

    /** \brief The fast engine: a Euclidean distance field (dynamicEDT3D) over a bounded window of the map, for the
        body's sphere set (the body itself, or a conservative cover of a box or mesh).

        The field holds, for each voxel, a lower bound on the distance from \e any point of that voxel to \e any
        point of any obstacle voxel: dynamicEDT3D measures d between voxel centres, a query point lies up to half a
        voxel diagonal from its voxel's centre and an obstacle voxel reaches half a diagonal from its own, so the
        bound is (d - sqrt(3) - slack) * resolution. A sphere (centre c, radius r) whose bound at c exceeds r plus
        the margin is free at once. Only spheres in the band where the bound cannot decide (within about two voxels
        of an obstacle) are refined against the window's occupancy bits: the exact distance from c to every
        obstacle voxel in reach. Either way the engine never calls a state free that the exact engine (with the same
        spheres and margin) calls in collision, and it is almost as permissive. */
    class DistanceFieldEngine : public CollisionEngine
    {
    public:
        ~DistanceFieldEngine() override;
        /** \brief Build the field for \e body over \e map. Throws arcnav::Error if the window is empty or too big (over
         * 2^27 voxels). */
        DistanceFieldEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin = 0.0,
                            DistanceFieldOptions options = DistanceFieldOptions());

        bool isFree(const Eigen::Isometry3d &T_world_body) const override;
        double clearance(const Eigen::Isometry3d &T_world_body) const override;
        bool hasCheapClearance() const override
        {
            return true;
        }
        std::string name() const override
        {
            return "fast";
        }

        /** \brief The conservative distance (m) from any point of the voxel holding \e p to the nearest obstacle
            voxel, capped at maxDistance(); -infinity outside the window. */
        double lowerBoundDistance(const Eigen::Vector3d &p) const;

        /** \brief The window covered (m, voxel-aligned). */
        const Eigen::AlignedBox3d &window() const
        {
            return window_;
        }

        /** \brief Voxels along x, y, z. */
        const Eigen::Vector3i &size() const
        {
            return size_;
        }

        /** \brief Largest distance represented (m). */
        double maxDistance() const
        {
            return maxDistance_;
        }

        /** \brief Bytes the engine keeps: one float (distance bound) and one bit (occupancy) per window voxel. */
        std::size_t memoryBytes() const
        {
            return field_.size() * sizeof(float) + occupied_.size() * sizeof(std::uint64_t);
        }

        /** \brief True when the sphere (\e centre, \e radius) keeps more than the margin from every obstacle voxel. */
        bool isSphereFree(const Eigen::Vector3d &centre, double radius) const;

        /** \brief Spheres decided by the bound alone / by refinement since construction (statistics). */
        std::size_t refinedQueries() const
        {
            return refined_;
        }

        /** \brief Bytes dynamicEDT3D needed while the field was built (its cells, occupancy grid and row pointers). */
        std::size_t buildMemoryBytes() const
        {
            return buildBytes_;
        }

        /** \brief Seconds spent building the field. */
        double buildSeconds() const
        {
            return buildSeconds_;
        }

        /** \brief Applies \e changes of the map (voxels outside the window are ignored) through dynamicEDT3D's
            incremental update, and refreshes the distance bounds within reach of them: afterwards the engine
            answers as one built on the changed map does. The engine's CollisionMap is not changed (the caller owns
            the map). Returns the voxels whose occupancy changed. Throws std::logic_error unless the engine was built
            with DistanceFieldOptions::incremental. Not thread-safe against concurrent queries. */
        std::size_t update(const std::vector<VoxelChange> &changes);

        /** \brief Makes \e map (the changed map, classified as the one the engine was built on) the engine's map:
            update() with the voxels of the window where \e map and the engine differ, and \e map's bounds for
            validity checks. Afterwards the engine answers as one built on \e map with the same window. Returns the
            voxels whose occupancy changed. Throws std::invalid_argument when \e map is null or its resolution is not
            the field's. */
        std::size_t updateFrom(std::shared_ptr<const CollisionMap> map);

    private:
        bool occupiedCell(int x, int y, int z) const
        {
            const std::size_t i = (std::size_t(x) * size_.y() + y) * size_.z() + z;
            return (occupied_[i >> 6] >> (i & 63)) & 1u;
        }
        bool refine(const Eigen::Vector3d &centre, double reach) const;
        /** Recomputes field_ from the distance transform over window cells [lo, hi] (inclusive). */
        void refreshField(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi);

        std::vector<float> field_;
        std::vector<std::uint64_t> occupied_;
        mutable std::atomic<std::size_t> refined_{0};
        double resolution_;
        Eigen::AlignedBox3d window_;
        Eigen::Vector3i size_;
        Eigen::Vector3i minKey_;
        double inverseResolution_;
        double maxDistance_;
        std::size_t buildBytes_{0};
        double buildSeconds_{0.0};
        double correction_{0.0};            ///< voxels taken off dynamicEDT3D's distances (sqrt(3) + slack)
        int reachCells_{0};                 ///< how far (voxels) dynamicEDT3D propagates a change
        bool heightBand_{false};            ///< DistanceFieldOptions::heightBand
        std::vector<float> bounds_;         ///< the distance bound (m) of each squared cell distance
        std::unique_ptr<DynamicEDT3D> edt_; ///< kept when incremental
    };
} // namespace arcnav

#endif
