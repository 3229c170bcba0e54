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

#include "arcnav/control/LocalObstacleGrid.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace control
    {
        LocalObstacleGrid::LocalObstacleGrid(const LocalObstacleGridParams &params) : params_(params)
        {
        }

        void LocalObstacleGrid::addPoint(const Eigen::Vector3d &p_world)
        {
            if (p_world.z() < params_.zMin || p_world.z() > params_.zMax)
                return;
            const auto ix = static_cast<std::int64_t>(std::floor(p_world.x() / params_.resolution));
            const auto iy = static_cast<std::int64_t>(std::floor(p_world.y() / params_.resolution));
            cells_.insert(key(ix, iy));
        }

        void LocalObstacleGrid::addDepthImage(const float *depth, int width, int height, double fx, double fy,
                                              double cx, double cy, const Eigen::Isometry3d &T_world_optical)
        {
            const int stride = std::max(1, params_.pixelStride);
            for (int v = 0; v < height; v += stride)
                for (int u = 0; u < width; u += stride)
                {
                    const float z = depth[static_cast<std::size_t>(v) * width + u];
                    if (!std::isfinite(z) || z <= 0.0f || z > params_.maxRange)
                        continue;
                    const Eigen::Vector3d p_optical((u + 0.5 - cx) / fx * z, (v + 0.5 - cy) / fy * z, z);
                    addPoint(T_world_optical * p_optical);
                }
        }

        double LocalObstacleGrid::clearance(double x, double y) const
        {
            if (cells_.empty())
                return params_.searchRadius;
            const double res = params_.resolution;
            const auto cx = static_cast<std::int64_t>(std::floor(x / res));
            const auto cy = static_cast<std::int64_t>(std::floor(y / res));
            const auto maxRing = static_cast<std::int64_t>(std::ceil(params_.searchRadius / res)) + 1;
            double best = params_.searchRadius;
            auto visit = [&](std::int64_t ix, std::int64_t iy)
            {
                if (!cells_.count(key(ix, iy)))
                    return;
                // Distance from the point to the cell's square.
                const double dx = std::max({0.0, ix * res - x, x - (ix + 1) * res});
                const double dy = std::max({0.0, iy * res - y, y - (iy + 1) * res});
                best = std::min(best, std::hypot(dx, dy));
            };
            for (std::int64_t r = 0; r <= maxRing; ++r)
            {
                // Every cell on ring r is at least (r - 1) * res away: stop once that exceeds the best found.
                if ((r - 1) * res > best)
                    break;
                if (r == 0)
                {
                    visit(cx, cy);
                    continue;
                }
                for (std::int64_t i = -r; i <= r; ++i)
                {
                    visit(cx + i, cy - r);
                    visit(cx + i, cy + r);
                }
                for (std::int64_t i = -r + 1; i <= r - 1; ++i)
                {
                    visit(cx - r, cy + i);
                    visit(cx + r, cy + i);
                }
            }
            return best;
        }

        std::vector<Eigen::Vector2d> LocalObstacleGrid::points() const
        {
            std::vector<Eigen::Vector2d> out;
            out.reserve(cells_.size());
            for (const std::uint64_t k : cells_)
            {
                const auto ix = static_cast<std::int32_t>(k >> 32);
                const auto iy = static_cast<std::int32_t>(k & 0xffffffffu);
                out.emplace_back((ix + 0.5) * params_.resolution, (iy + 0.5) * params_.resolution);
            }
            return out;
        }

        ClearanceFunction LocalObstacleGrid::clearanceFunction() const
        {
            return [this](double x, double y) { return clearance(x, y); };
        }
    } // namespace control
} // namespace arcnav
