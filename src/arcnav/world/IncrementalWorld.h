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

#ifndef ARCNAV_WORLD_INCREMENTAL_WORLD_
#define ARCNAV_WORLD_INCREMENTAL_WORLD_

#include <chrono>
#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/world/Body.h"
#include "arcnav/world/DistanceFieldEngine.h"
#include "arcnav/world/StateSpaces.h"

namespace arcnav
{
    /** \brief A planning World that follows a changing map, as a robot's planner needs between sensor frames.

        Its distance field is built once, with DistanceFieldOptions::incremental, over a window larger than the map:
        the map's bounds grown by the body's reach and \e growth in x and y, and in z too, except for SE2, whose
        window is the band the body's spheres reach at their height (DistanceFieldOptions::heightBand). Each update()
        brings its classified map up to date, from the map's changes (CollisionMap::update) or by classifying the
        whole map, applies the voxels whose obstacle status changed to the field in place (DistanceFieldEngine::update)
        and makes a new SpaceInformation with the map's bounds. The field is built again only when the map outgrows
        the window or changes resolution. Its validity answers equal those of makeWorld() on the same map
        (IncrementalWorld.*, MapChanges.*). The engine is always the fast one. */
    class IncrementalWorld
    {
    public:
        /** \brief What the world did so far. */
        struct Statistics
        {
            std::size_t builds{0};      ///< distance fields built (the first, and each time the map left the window)
            std::size_t updates{0};     ///< update() calls that reused the field
            std::size_t lastChanged{0}; ///< voxels changed by the last update()
            double lastMapSeconds{0.0}; ///< wall time the last update() took to bring the map up to date
            double buildSeconds{0.0};   ///< wall time of the builds, summed
            double updateSeconds{0.0};  ///< wall time of the updates that reused the field, summed
            double worstUpdateSeconds{0.0};
        };

        /** \brief A world of \e kind for \e body with \e options (the engine is made fast; options.field.window,
            options.field.incremental and options.field.heightBand are set here) whose window extends \e growth (m, >=
           0) beyond the map. */
        IncrementalWorld(Body body, SpaceKind kind, WorldOptions options, double growth = 1.0);

        /** \brief The world on \e map with the voxels of \e overrides made occupied or free (CollisionMap). Throws
            arcnav::Error as makeWorld() does (a map without a known voxel, an SE2 height outside the map's z range,
            a window too large). */
        const World &update(const octomap::OcTree &map, const std::vector<VoxelChange> &overrides = {});

        /** \brief The world on \e map with \e overrides, where \e changes are all the changes of \e map since the
            previous update() (Mapper::recordChanges): only the voxels they name and the overrides are visited
            (CollisionMap::update), and their obstacle changes go to the field. The first update() classifies the
            whole map, as does one at another resolution; one whose map outgrows the window builds the field again
            from the map kept here. The answers equal those of makeWorld() on \e map with \e overrides as long as no
            change of \e map is missing from \e changes. */
        const World &update(const octomap::OcTree &map, const MapChanges &changes,
                            const std::vector<VoxelChange> &overrides = {});

        /** \brief The world of the last update() (throws std::logic_error before the first). update() brings this same
            object up to date: copies of it share its map and its field, which follow too. */
        const World &world() const;

        const Statistics &statistics() const
        {
            return stats_;
        }

        /** \brief The window the field needs for \e map: its bounds grown by the body's reach and \e growth (the
            SE2 band in z). */
        Eigen::AlignedBox3d windowFor(const CollisionMap &map, double growth) const;

    private:
        /** Builds the field for map_ over a new window. */
        void build();
        /** Makes the world on map_ and the field, and counts the update that began at \e start. */
        void record(bool reused, std::chrono::steady_clock::time_point start);

        Body body_;
        SpaceKind kind_;
        WorldOptions options_;
        double growth_;
        std::shared_ptr<CollisionMap> map_;
        std::shared_ptr<DistanceFieldEngine> field_;
        World world_;
        bool built_{false};
        Statistics stats_;
    };
} // namespace arcnav

#endif
