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

#include "DriveFrames.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "arcnav/common/Error.h"
#include "arcnav/figures/Caption.h"
#include "arcnav/mapping/Slice.h"
#include "Bands.h"
#include "Format.h"
#include "Robot.h"
#include "Safety.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                constexpr double cell = 0.05; // m, the map's voxels
                constexpr int scale = 2;      // pixels per cell
            }                                 // namespace

            DriveFrames::DriveFrames(std::string dir, const sim::World &world, std::string worldName, double period)
                : dir_(std::move(dir)), worldName_(std::move(worldName)), period_(period)
            {
                const auto bounds = world.bounds();
                min_ = bounds.first.head<2>() - Eigen::Vector2d::Constant(0.5);
                max_ = bounds.second.head<2>() + Eigen::Vector2d::Constant(0.5);
                std::filesystem::create_directories(dir_);
            }

            void DriveFrames::record(const Robot &robot, const std::vector<Eigen::Vector2d> &path)
            {
                const double t = robot.sim.time();
                driven_.emplace_back(robot.sim.pose().x, robot.sim.pose().y);
                if (t < next_ - 1e-9)
                    return;
                next_ = t + period_;
                const int w = int((max_.x() - min_.x()) / cell), h = int((max_.y() - min_.y()) / cell);
                RgbImage image(w * scale, h * scale, 205, 205, 205);
                auto pixel = [&](const Eigen::Vector2d &p)
                { return Eigen::Vector2d((p.x() - min_.x()) / cell * scale, (max_.y() - p.y()) / cell * scale); };
                Slice slice;
                try
                {
                    slice = makeSlice(*robot.tree, sensorBand(robot.model));
                }
                catch (const Error &)
                {
                    // Nothing in the band yet: an empty canvas.
                }
                if (slice.width > 0)
                {
                    // The slice as renderSlice() draws it, placed on the canvas by its origin (same cell size).
                    const RgbImage drawn = renderSlice(slice, scale);
                    const Eigen::Vector2d topLeft =
                        pixel({slice.origin.x(), slice.origin.y() + slice.height * slice.resolution});
                    const int x0 = int(std::lround(topLeft.x())), y0 = int(std::lround(topLeft.y()));
                    const std::vector<std::uint8_t> &px = drawn.data();
                    for (int y = 0; y < drawn.height(); ++y)
                        for (int x = 0; x < drawn.width(); ++x)
                        {
                            const std::uint8_t *c = &px[(std::size_t(y) * drawn.width() + x) * 3];
                            image.set(x0 + x, y0 + y, c[0], c[1], c[2]);
                        }
                }
                for (std::size_t i = 1; i < path.size(); ++i)
                {
                    const Eigen::Vector2d a = pixel(path[i - 1]), b = pixel(path[i]);
                    image.line(a.x(), a.y(), b.x(), b.y(), 20, 170, 60, 2);
                }
                for (std::size_t i = 1; i < driven_.size(); ++i)
                {
                    const Eigen::Vector2d a = pixel(driven_[i - 1]), b = pixel(driven_[i]);
                    image.line(a.x(), a.y(), b.x(), b.y(), 230, 120, 0, 2);
                }
                // The true people (grey discs), the safety lidar's scan (dots), the moving tracks (magenta rings) and
                // their motion predicted over the collision monitor's approach horizon (magenta lines).
                if (robot.world)
                    for (const sim::CrossingPerson &person : robot.world->people)
                    {
                        const Eigen::Vector2d p = pixel(person.position(t));
                        image.disc(p.x(), p.y(), person.radius / cell * scale, 140, 140, 140);
                    }
                if (robot.safety)
                {
                    for (const Eigen::Vector2d &q : robot.safety->scanPoints())
                    {
                        const Eigen::Vector2d p = pixel(q);
                        image.disc(p.x(), p.y(), 1.5, 120, 0, 160);
                    }
                    const double horizon = control::CollisionMonitorParams().timeBeforeCollision;
                    for (const control::MovingObstacle &m : robot.safety->tracker().moving(t))
                    {
                        const Eigen::Vector2d p = pixel(m.position_world),
                                              q = pixel(m.position_world + horizon * m.velocity_world);
                        const double r = m.radius / cell * scale;
                        for (int k = 0; k < 48; ++k)
                        {
                            const double a0 = 2.0 * M_PI * k / 48, a1 = 2.0 * M_PI * (k + 1) / 48;
                            image.line(p.x() + r * std::cos(a0), p.y() + r * std::sin(a0), p.x() + r * std::cos(a1),
                                       p.y() + r * std::sin(a1), 230, 0, 200, 2);
                        }
                        image.line(p.x(), p.y(), q.x(), q.y(), 230, 0, 200, 2);
                        image.disc(q.x(), q.y(), 3.0, 230, 0, 200);
                    }
                }
                const Eigen::Vector2d at = pixel(driven_.back());
                image.disc(at.x(), at.y(), robot.model.radius / cell * scale, 0, 120, 220);
                const double yaw = robot.sim.pose().yaw;
                image.line(at.x(), at.y(), at.x() + 12 * std::cos(yaw), at.y() - 12 * std::sin(yaw), 255, 255, 255, 2);

                using Mark = figures::LegendEntry::Mark;
                figures::Caption caption;
                caption.title = std::filesystem::path(worldName_).filename().string() + ", t = " + fmt(t, 1) +
                                " s: the map filling in - differential-drive robot, 2BIT* in SE(2)";
                caption.legend = {{"free in the map (slice at the camera's height)", {255, 255, 255}, Mark::Area},
                                  {"occupied", {0, 0, 0}, Mark::Area},
                                  {"not yet seen", {205, 205, 205}, Mark::Area},
                                  {"obstacles the slice misses within the robot's height: table tops, overhangs",
                                   {230, 30, 30},
                                   Mark::Area},
                                  {"the robot (true pose, white: heading)", {0, 120, 220}, Mark::Dot},
                                  {"people (true)", {140, 140, 140}, Mark::Dot},
                                  {"safety lidar returns", {120, 0, 160}, Mark::Dot},
                                  {"moving tracks and their motion predicted over 1.5 s", {230, 0, 200}},
                                  {"driven so far", {230, 120, 0}},
                                  {"the path it follows, smoothed", {20, 170, 60}}};
                caption.metresPerPixel = cell / scale;
                caption.notes = {"north up; frame " + std::to_string(count_ + 1) + ", one every " + fmt(period_, 1) +
                                 " s of simulated time"};
                char name[32];
                std::snprintf(name, sizeof(name), "frame_%04zu.png", count_ + 1);
                writePng(dir_ + "/" + name, figures::annotate(image, caption));
                ++count_;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
