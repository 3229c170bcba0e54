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

#include "arcnav/world/IncrementalWorld.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "arcnav/common/Error.h"

namespace arcnav
{
    IncrementalWorld::IncrementalWorld(Body body, SpaceKind kind, WorldOptions options, double growth)
        : body_(std::move(body)), kind_(kind), options_(std::move(options)), growth_(growth)
    {
        if (!(growth >= 0.0) || !std::isfinite(growth))
            throw Error("incremental world", "growth", "expected a distance >= 0 m");
        if (!(options_.margin >= 0.0) || !std::isfinite(options_.margin))
            throw Error("world", "margin", "expected a distance >= 0 m");
        options_.engine = EngineKind::Fast;
        options_.field.incremental = true;
        options_.field.heightBand = kind_ == SpaceKind::SE2;
    }

    Eigen::AlignedBox3d IncrementalWorld::windowFor(const CollisionMap &map, double growth) const
    {
        // The engine's own padding: the body's reach from a state inside the bounds, and two voxels.
        const double res = map.resolution();
        const double pad = body_.boundingRadius() + options_.margin + 2 * res;
        const Eigen::Vector3d grow(pad + growth, pad + growth, pad + growth);
        Eigen::AlignedBox3d window(map.bounds().min() - grow, map.bounds().max() + grow);
        if (kind_ == SpaceKind::SE2)
        {
            // The body stays at its height: the band its spheres reach, with the margin and a quarter voxel for the
            // engine's contact tolerance (DistanceFieldOptions::heightBand).
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const Sphere &s : body_.spheres())
            {
                lo = std::min(lo, s.centre.z() - s.radius);
                hi = std::max(hi, s.centre.z() + s.radius);
            }
            window.min().z() = options_.height + lo - options_.margin - 0.25 * res;
            window.max().z() = options_.height + hi + options_.margin + 0.25 * res;
        }
        return window;
    }

    void IncrementalWorld::build()
    {
        // Free the old field first: the build needs dynamicEDT3D's state for the whole new window.
        world_ = World();
        field_.reset();
        WorldOptions options = options_;
        options.field.window = windowFor(*map_, growth_);
        field_ = std::make_shared<DistanceFieldEngine>(map_, body_, options_.margin, options.field);
        stats_.lastChanged = 0;
    }

    void IncrementalWorld::record(bool reused, std::chrono::steady_clock::time_point start)
    {
        world_ = makeWorld(map_, field_, body_, kind_, options_);
        built_ = true;
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (reused)
        {
            ++stats_.updates;
            stats_.updateSeconds += seconds;
            stats_.worstUpdateSeconds = std::max(stats_.worstUpdateSeconds, seconds);
        }
        else
        {
            ++stats_.builds;
            stats_.buildSeconds += seconds;
        }
    }

    const World &IncrementalWorld::update(const octomap::OcTree &map, const std::vector<VoxelChange> &overrides)
    {
        const auto start = std::chrono::steady_clock::now();
        auto classified = std::make_shared<CollisionMap>(map, options_.unknown, overrides);
        stats_.lastMapSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        checkHeight(*classified, kind_, options_);
        const bool reuse = field_ && map_->resolution() == classified->resolution() &&
                           field_->window().contains(windowFor(*classified, 0.0));
        map_ = std::move(classified);
        if (reuse)
            stats_.lastChanged = field_->updateFrom(map_);
        else
            build();
        record(reuse, start);
        return world_;
    }

    const World &IncrementalWorld::update(const octomap::OcTree &map, const MapChanges &changes,
                                          const std::vector<VoxelChange> &overrides)
    {
        if (!field_ || map_->resolution() != map.getResolution())
            return update(map, overrides);
        const auto start = std::chrono::steady_clock::now();
        const std::vector<VoxelChange> changed = map_->update(map, changes, overrides);
        stats_.lastMapSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const bool reuse = field_->window().contains(windowFor(*map_, 0.0));
        if (reuse)
            stats_.lastChanged = field_->update(changed);
        else
            build();
        checkHeight(*map_, kind_, options_); // the map and the field stay in step if this throws
        record(reuse, start);
        return world_;
    }

    const World &IncrementalWorld::world() const
    {
        if (!built_)
            throw std::logic_error("IncrementalWorld::world: no update() yet");
        return world_;
    }
} // namespace arcnav
