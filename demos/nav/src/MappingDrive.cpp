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

#include "MappingDrive.h"

#include <algorithm>
#include <cmath>

#include "arcnav/mapping/Slice.h"
#include "Bands.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            double mapFramePeriod(bool shortMode)
            {
                return shortMode ? 0.25 : 0.2;
            }

            double freeAhead(const Robot &robot, double wanted, double margin)
            {
                const Pose2 p = robot.ekf.pose(robot.sim.time());
                const Slice slice = makeSlice(*robot.tree, bodyBand(robot.model));
                const double r = robot.model.radius + margin, step = slice.resolution;
                const Eigen::Vector2d at(p.x, p.y), ahead(std::cos(p.yaw), std::sin(p.yaw));
                // The disc must be free at every step: unknown counts as blocked. The robot's own disc is free
                // (mapFrame marks it), so the walk starts one step out.
                auto discFree = [&](const Eigen::Vector2d &c)
                {
                    for (double dx = -r; dx <= r; dx += 0.5 * step)
                        for (double dy = -r; dy <= r; dy += 0.5 * step)
                        {
                            int cx = 0, cy = 0;
                            if (dx * dx + dy * dy > r * r)
                                continue;
                            if (!slice.cellOf(c.x() + dx, c.y() + dy, cx, cy) || slice.at(cx, cy) != 0)
                                return false;
                        }
                    return true;
                };
                double free = 0.0;
                for (double s = step; s <= wanted + 1e-9; s += step)
                {
                    if (!discFree(at + s * ahead))
                        break;
                    free = s;
                }
                return free;
            }

            double mappingDrive(Robot &robot, const sim::World &world, const MappingDrive &drive, double framePeriod,
                                const Progress &progress)
            {
                const double dt = 0.05, w = 1.0, v = 0.5;
                // The robot stands still first while the EKF's tracker learns the gyro's bias.
                const double calibration = 2.0;
                const double firstTurn = (2.0 * M_PI + drive.heading) / w, lastTurn = (2.0 * M_PI + drive.lastTurn) / w;
                const double total =
                    calibration + firstTurn + 0.5 + drive.forward / v + (drive.secondTurn ? lastTurn : 0.0) + 1.0;
                double nextFrame = robot.sim.time();
                const double t0 = robot.sim.time();
                robot.mapFrame(world);
                nextFrame += framePeriod;
                auto run = [&](double duration, const VelocityCommand &command)
                {
                    // Whole steps: the simulator advances in physics steps of 1 ms and ignores less.
                    const int steps = std::max(1, int(std::lround(duration / dt)));
                    for (int k = 0; k < steps; ++k)
                    {
                        robot.step(dt, command);
                        if (robot.sim.time() >= nextFrame - 1e-9)
                        {
                            robot.mapFrame(world);
                            nextFrame += framePeriod;
                            if (progress)
                                progress("mapping", std::min(1.0, (robot.sim.time() - t0) / total));
                        }
                    }
                };
                run(calibration, {0.0, 0.0});
                run(firstTurn, {0.0, w});
                run(0.5, {0.0, 0.0});
                // Ahead only as far as the map seen from here shows free for the robot and a margin.
                const double forward = freeAhead(robot, drive.forward, 0.15);
                if (forward > 0.0)
                    run(forward / v, {v, 0.0});
                if (drive.secondTurn)
                    run(lastTurn, {0.0, w});
                run(1.0, {0.0, 0.0});
                return forward;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
