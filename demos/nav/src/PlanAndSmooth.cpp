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

#include "PlanAndSmooth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arcnav/world/FclEngine.h"
#include "Format.h"
#include "Paths.h"
#include "Timing.h"

#ifdef ARCNAV_NAV_HAVE_SMOOTHER
#include "arcnav/mapping/Slice.h"
#include "arcnav/smoother/DistanceGrid2D.h"
#include "arcnav/smoother/PathSmoother.h"
#include "Bands.h"
#endif

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
#ifdef ARCNAV_NAV_HAVE_SMOOTHER
                /** The smoother's distance: the robot's horizontal clearance from the map's obstacles in its height
                    band (a slice from just above the floor voxels to its top, unknown counted as occupied, like the
                    planner does). The body's 3D clearance would be the 6 cm to the floor everywhere, with no
                    horizontal gradient to push the path away from anything. */
                smoother::DistanceGrid2D bandDistance(const octomap::OcTree &tree, const RobotModel &model)
                {
                    const Slice slice = makeSlice(tree, bodyBand(model));
                    std::vector<bool> occupied(slice.cells.size());
                    for (std::size_t i = 0; i < occupied.size(); ++i)
                        occupied[i] = slice.cells[i] != 0;
                    return smoother::DistanceGrid2D(slice.origin, slice.resolution, slice.width, slice.height, occupied,
                                                    model.radius);
                }

                /** A segment is valid when the exact engine finds the body free every half voxel along it, inside
                    the map's bounds. */
                smoother::SegmentValidator exactValidator(const World &world, const FclEngine &exact)
                {
                    const double step = 0.5 * world.map->resolution();
                    return [&world, &exact, step](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
                    {
                        const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
                        for (int i = 0; i <= n; ++i)
                        {
                            const Eigen::Vector3d p = a + (b - a) * (double(i) / n);
                            if (!world.map->bounds().contains(
                                    Eigen::Vector3d(p.x(), p.y(), world.map->bounds().center().z())) ||
                                !exact.isFree(bodyPose(p.x(), p.y())))
                                return false;
                        }
                        return true;
                    };
                }

                void smooth(PlanAndSmooth &out, const World &world, const octomap::OcTree &tree,
                            const RobotModel &model, const LogFunction &log)
                {
                    const auto ts = Clock::now();
                    // The exact engine re-validates the smoothed path: FCL, every half voxel.
                    const FclEngine exact(world.map, model.planningBody(), model.planningMargin);
                    const smoother::DistanceGrid2D grid = bandDistance(tree, model);
                    // The planner's own vertices, resampled every 0.15 m by the smoother: with the display path's
                    // 5 cm points the anchor term would hold each point and the smoothness term reach only ~0.2 m.
                    std::vector<Eigen::Vector3d> in;
                    for (const auto &p : out.plan.vertices)
                        in.emplace_back(p.x(), p.y(), 0.0);
                    smoother::SmootherOptions options;
                    options.max_step = 0.15;
                    const smoother::PathSmoother smoother(options);
                    const smoother::SmoothResult r = smoother.smooth(in, grid.function(), exactValidator(world, exact));
                    const smoother::PathShape before = smoother::measureShape(in),
                                              after = smoother::measureShape(r.path);
                    out.maxCurvatureBefore = before.max_curvature;
                    out.maxCurvatureAfter = after.max_curvature;
                    out.turningBefore = before.total_turning;
                    out.turningAfter = after.total_turning;
                    out.minBandClearance = std::numeric_limits<double>::infinity();
                    for (const auto &q : r.path)
                        out.minBandClearance = std::min(out.minBandClearance, grid.distance(q.head<2>()));
                    out.smoothed.clear();
                    for (const auto &p : r.path)
                        out.smoothed.emplace_back(p.x(), p.y());
                    out.smoothedOk = true;
                    out.reverted = r.stretches_reverted;
                    if (r.input_invalid_segments > 0 && log)
                        log("smoother: the exact check rejects " + std::to_string(r.input_invalid_segments) +
                            " segments of the planner's path (kept unchanged)");
                    out.curvatureBefore = r.curvature_before;
                    out.curvatureAfter = r.curvature_after;
                    out.smoothMs = 1e3 * secondsSince(ts);
                }
#else
                void smooth(PlanAndSmooth &, const World &, const octomap::OcTree &, const RobotModel &,
                            const LogFunction &log)
                {
                    if (log)
                        log("note: arcnav_smoother is not part of this build; following the planner's path unsmoothed");
                }
#endif

                /** Minimum clearance of the body along \e path, by FCL's exact distance (every ~10 cm). */
                double minClearance(const World &world, const Body &body, const std::vector<Eigen::Vector2d> &path)
                {
                    const FclEngine exact(world.map, body, 0.0);
                    double c = std::numeric_limits<double>::infinity();
                    for (std::size_t i = 0; i < path.size(); i += 2)
                        c = std::min(c, exact.clearance(bodyPose(path[i].x(), path[i].y())));
                    return c;
                }
            } // namespace

            PlanAndSmooth planAndSmooth(const World &world, const octomap::OcTree &tree, const RobotModel &model,
                                        const Pose2 &from, const Eigen::Vector2d &goal, double budget,
                                        const Progress &progress, const LogFunction &log)
            {
                PlanAndSmooth out;
                if (!world.engine->isFree(bodyPose(from.x, from.y)) && log)
                    log("the start pose (" + fmt(from.x) + ", " + fmt(from.y) +
                        ") is not free in the map; 2BIT* will report no solution");
                out.plan = planSE2(world.si, Eigen::Vector3d(from.x, from.y, from.yaw), goal, budget, progress);
                if (!out.plan.solved)
                    return out;
                out.smoothed = out.plan.path;
                smooth(out, world, tree, model, log);
                out.minMapClearance = minClearance(world, model.planningBody(), out.smoothed);
                return out;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
