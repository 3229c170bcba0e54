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

#include "Waypoints.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>

#include "Paths.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                /** The cell centres of a grid of \e resolution over the map's bounds that the body reaches from
                    \e from (breadth-first, 4-neighbours, free cells only), with their distance to \e goal. */
                std::vector<std::pair<double, Eigen::Vector2d>> reachable(const World &world, double resolution,
                                                                          const Eigen::Vector2d &from,
                                                                          const Eigen::Vector2d &goal)
                {
                    const auto &b = world.map->bounds();
                    const int nx = std::max(1, int(std::floor((b.max().x() - b.min().x()) / resolution)));
                    const int ny = std::max(1, int(std::floor((b.max().y() - b.min().y()) / resolution)));
                    auto centre = [&](int i, int j) {
                        return Eigen::Vector2d(b.min().x() + (i + 0.5) * resolution,
                                               b.min().y() + (j + 0.5) * resolution);
                    };
                    const int si = int(std::floor((from.x() - b.min().x()) / resolution)),
                              sj = int(std::floor((from.y() - b.min().y()) / resolution));
                    if (si < 0 || sj < 0 || si >= nx || sj >= ny)
                        return {};
                    // 0 unvisited, 1 reached, 2 blocked.
                    std::vector<std::uint8_t> state(std::size_t(nx) * ny, 0);
                    std::vector<std::pair<int, int>> frontier{{si, sj}};
                    state[std::size_t(sj) * nx + si] = 1; // the robot stands there
                    std::vector<std::pair<double, Eigen::Vector2d>> cells;
                    for (std::size_t k = 0; k < frontier.size(); ++k)
                    {
                        const auto [i, j] = frontier[k];
                        const Eigen::Vector2d c = centre(i, j);
                        cells.emplace_back((c - goal).norm(), c);
                        for (const auto &[di, dj] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                        {
                            const int ni = i + di, nj = j + dj;
                            if (ni < 0 || nj < 0 || ni >= nx || nj >= ny)
                                continue;
                            std::uint8_t &st = state[std::size_t(nj) * nx + ni];
                            if (st != 0)
                                continue;
                            const Eigen::Vector2d n = centre(ni, nj);
                            st = world.engine->isFree(bodyPose(n.x(), n.y())) ? 1 : 2;
                            if (st == 1)
                                frontier.emplace_back(ni, nj);
                        }
                    }
                    return cells;
                }
            } // namespace

            std::vector<Eigen::Vector2d> waypointsTowards(const World &world, double resolution,
                                                          const Eigen::Vector2d &from, const Eigen::Vector2d &goal,
                                                          double within)
            {
                std::vector<std::pair<double, Eigen::Vector2d>> candidates;
                for (const auto &c : reachable(world, resolution, from, goal))
                    if (c.first < within)
                        candidates.push_back(c);
                std::sort(candidates.begin(), candidates.end(),
                          [](const auto &x, const auto &y) { return x.first < y.first; });
                std::vector<Eigen::Vector2d> out;
                for (const auto &c : candidates)
                {
                    bool apart = true;
                    for (const auto &w : out)
                        apart = apart && (w - c.second).norm() >= 0.5;
                    if (apart)
                        out.push_back(c.second);
                    if (out.size() == 3)
                        break;
                }
                return out;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
