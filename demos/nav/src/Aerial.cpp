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

// The aerial variant: the map the ground robot built, planned through by a flying robot (a sphere in R^3) with the
// same 2BIT* and world layer, checked against the true 3D world; the ground robot's plan between the same points for
// comparison.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <ompl/base/ScopedState.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Error.h"
#include "arcnav/figures/Caption.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Slice.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/world/StateSpaces.h"
#include "Bands.h"
#include "Format.h"
#include "MappingDrive.h"
#include "Paths.h"
#include "Planning.h"
#include "Plots.h"
#include "Robot.h"
#include "SimWorlds.h"
#include "Timing.h"

namespace arcnav
{
    namespace nav
    {
        using namespace detail;

        namespace
        {
            /** Colour of height \e z: blue at the floor, green at 0.75 m (the table tops), red from 1.5 m up. */
            void heightColour(double z, std::uint8_t &r, std::uint8_t &g, std::uint8_t &b)
            {
                const double f = std::clamp(z / 1.5, 0.0, 1.0);
                r = std::uint8_t(255 * std::max(0.0, 2 * f - 1));
                g = std::uint8_t(200 * (1.0 - std::abs(2 * f - 1)));
                b = std::uint8_t(255 * std::max(0.0, 1 - 2 * f));
            }

            figures::Colour heightRgb(double z)
            {
                figures::Colour c;
                heightColour(z, c.r, c.g, c.b);
                return c;
            }

            using Mark = figures::LegendEntry::Mark;

            /** Height of the top of whatever static object is under (x, y) (0: only the floor) and its name. */
            double obstacleTopUnder(const sim::World &world, double x, double y, double above, std::string &name)
            {
                // Cast down from above everything; the first hit that is not the floor is the object's top.
                const sim::RayHit hit =
                    world.raycast(Eigen::Vector3d(x, y, above), Eigen::Vector3d(0, 0, -1), 0.0, above + 1.0);
                name.clear();
                if (!hit.hit() || hit.object == "floor")
                    return 0.0;
                name = hit.object;
                return above - hit.t;
            }

            /** Exact distance [m] from \e p to the static geometry of \e world (boxes, vertical cylinders, the floor
                plane): a sphere of radius r at p is free iff this is >= r. */
            double distanceToWorld(const sim::World &world, const Eigen::Vector3d &p)
            {
                double d = world.floor ? p.z() : std::numeric_limits<double>::infinity();
                for (const auto &b : world.boxes)
                {
                    // Into the box's frame (rotated by yaw about z), then the distance to an axis-aligned box.
                    const Eigen::Vector3d q = p - b.center_world;
                    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
                    const Eigen::Vector3d local(c * q.x() + s * q.y(), -s * q.x() + c * q.y(), q.z());
                    const Eigen::Vector3d outside = (local.cwiseAbs() - 0.5 * b.size).cwiseMax(0.0);
                    d = std::min(d, outside.norm());
                }
                for (const auto &cyl : world.cylinders)
                {
                    const double radial = std::max(0.0, (p.head<2>() - cyl.center_world).norm() - cyl.radius);
                    const double vertical = std::max({0.0, cyl.zMin - p.z(), p.z() - (cyl.zMin + cyl.height)});
                    d = std::min(d, std::hypot(radial, vertical));
                }
                return d;
            }

            /** Side view: height over the distance along the path, with the tops of the objects below it. */
            RgbImage profilePlot(const std::vector<Eigen::Vector3d> &path, const std::vector<double> &below,
                                 double radius)
            {
                const int w = 800, h = 300, margin = 30;
                RgbImage image(w, h, 255, 255, 255);
                double total = 0.0;
                std::vector<double> s{0.0};
                for (std::size_t i = 1; i < path.size(); ++i)
                    s.push_back(total += (path[i] - path[i - 1]).norm());
                const double zMax = 2.0;
                auto px = [&](double along) { return margin + (w - 2 * margin) * along / std::max(total, 1e-9); };
                auto py = [&](double z) { return h - margin - (h - 2 * margin) * z / zMax; };
                for (double z = 0.0; z <= zMax + 1e-9; z += 0.25) // grid every 0.25 m
                    image.line(margin, py(z), w - margin, py(z), 225, 225, 225);
                for (std::size_t i = 0; i < path.size(); ++i) // obstacles under the path: grey
                    if (below[i] > 0.0)
                        image.line(px(s[i]), py(0.0), px(s[i]), py(below[i]), 150, 150, 150, 2);
                image.line(margin, py(0.0), w - margin, py(0.0), 0, 0, 0); // floor
                for (std::size_t i = 1; i < path.size(); ++i)
                {
                    // The body's lower edge (thin) and its centre (thick), coloured by height.
                    std::uint8_t r, g, b;
                    heightColour(path[i].z(), r, g, b);
                    image.line(px(s[i - 1]), py(path[i - 1].z()), px(s[i]), py(path[i].z()), r, g, b, 3);
                    image.line(px(s[i - 1]), py(path[i - 1].z() - radius), px(s[i]), py(path[i].z() - radius), r, g, b,
                               1);
                }
                figures::Caption caption;
                caption.title =
                    "lab: aerial variant, side profile of the flight - sphere of " + fmt(radius) + " m, 2BIT* in R^3";
                caption.legend = {{"the flying robot's centre, coloured by height", heightRgb(0.75)},
                                  {"its lower edge (centre - radius)", heightRgb(0.5)},
                                  {"tops of the objects under the path", {150, 150, 150}},
                                  {"floor", {0, 0, 0}}};
                caption.notes = {"x: distance along the path, 0 to " + fmt(total) + " m",
                                 "y: height, 0 to " + fmt(zMax) + " m, grid every 0.25 m"};
                return figures::annotate(image, caption);
            }

            /** The options checked against the lab (\e staticWorld) before the long work; the output folder made. */
            void checkAerialOptions(const AerialOptions &o, const sim::World &staticWorld)
            {
                for (const auto *p : {&o.start, &o.goal})
                {
                    const char *what = p == &o.start ? "--aerial-start" : "--aerial-goal";
                    if (!p->allFinite() || p->z() - o.radius < 0.0 || distanceToWorld(staticWorld, *p) < o.radius)
                        throw Error(what, "position",
                                    "expected a free position for a sphere of radius " + fmt(o.radius) +
                                        " m above the floor of the lab");
                }
                std::error_code ec;
                std::filesystem::create_directories(o.outDir, ec);
                if (ec || !std::filesystem::is_directory(o.outDir))
                    throw Error(o.outDir, "--out", "expected a folder that can be created (" + ec.message() + ")");
            }

            WorldOptions planningOptions()
            {
                WorldOptions options;
                options.engine = EngineKind::Fast;
                options.unknown = UnknownPolicy::Occupied;
                return options;
            }

            /** The flying robot: a sphere in R^3 through the ground robot's map (unknown = occupied); the path
                every 2 cm. */
            void planFlight(const octomap::OcTree &tree, const AerialOptions &o, double budget, AerialSummary &out)
            {
                const World air = makeWorld(tree, Body::sphere(o.radius), SpaceKind::R3, planningOptions());
                ompl::base::ScopedState<> s(air.si), g(air.si);
                for (int i = 0; i < 3; ++i)
                {
                    s[i] = o.start[i];
                    g[i] = o.goal[i];
                }
                if (!air.si->isValid(s.get()) || !air.si->isValid(g.get()))
                    throw Error(air.si->isValid(s.get()) ? "--aerial-goal" : "--aerial-start", "position",
                                "expected a position the map knows to be free for the sphere (unknown counts as "
                                "occupied)");
                if (o.log)
                    o.log("planning the flight (2BIT*, R^3, sphere of " + fmt(o.radius) + " m)");
                const TimedSolve flight = solveTimed(air.si, s, g, budget, o.progress);
                out.solved = flight.solved;
                out.firstSeconds = flight.firstSeconds;
                out.finalCost = flight.finalCost;
                if (!flight.solved)
                    return;
                ompl::geometric::PathGeometric path = *flight.path;
                path.interpolate(std::max<unsigned int>(path.getStateCount(), unsigned(path.length() / 0.02) + 2));
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                {
                    const auto v = stateValues(SpaceKind::R3, path.getState(i));
                    out.path.emplace_back(v[0], v[1], v[2]);
                }
            }

            /** Checks the flight every 2 cm against the true world (exact sphere-to-geometry distance) and notes
                what it flies over; returns the height of the object under each point (0: only the floor). */
            std::vector<double> checkFlight(const sim::World &staticWorld, double radius, AerialSummary &out)
            {
                out.minTrueClearance = std::numeric_limits<double>::infinity();
                std::vector<double> below;
                std::set<std::string> over;
                for (std::size_t i = 0; i < out.path.size(); ++i)
                {
                    const Eigen::Vector3d &p = out.path[i];
                    out.length += i ? (p - out.path[i - 1]).norm() : 0.0;
                    out.maxHeight = std::max(out.maxHeight, p.z());
                    const double c = distanceToWorld(staticWorld, p) - radius;
                    out.minTrueClearance = std::min(out.minTrueClearance, c);
                    out.collisions += c < 0.0 ? 1 : 0;
                    std::string name;
                    below.push_back(obstacleTopUnder(staticWorld, p.x(), p.y(), 3.0, name));
                    if (!name.empty() && name != "walls")
                        over.insert(name);
                }
                out.flewOver.assign(over.begin(), over.end());
                return below;
            }

            /** The ground robot between the same points (its body, SE(2)), for comparison. */
            void planGround(const octomap::OcTree &tree, const RobotModel &model, const AerialOptions &o, double budget,
                            AerialSummary &out)
            {
                const World ground = makeWorld(tree, model.planningBody(), SpaceKind::SE2, planningOptions());
                const PlanOutcome p = planSE2(ground.si, Eigen::Vector3d(o.start.x(), o.start.y(), 0.0),
                                              o.goal.head<2>(), budget, o.progress);
                out.groundSolved = p.solved;
                out.groundLength = p.solved ? pathLength(p.path) : 0.0;
                out.groundPath = p.path;
            }

            /** The top view: the ground robot's plan blue, the flight coloured by height, start and goal. */
            RgbImage aerialTopView(const Robot &robot, const AerialOptions &o, const AerialSummary &out)
            {
                TopView view = makeTopView(makeSlice(*robot.tree, bodyBand(robot.model)), 4);
                view.polyline(out.groundPath, 60, 90, 230, 2);
                for (std::size_t i = 1; i < out.path.size(); ++i)
                {
                    std::uint8_t r, g, b;
                    heightColour(out.path[i].z(), r, g, b);
                    const Eigen::Vector2d a = view.pixel(out.path[i - 1].head<2>()),
                                          c = view.pixel(out.path[i].head<2>());
                    view.image.line(a.x(), a.y(), c.x(), c.y(), r, g, b, 3);
                }
                const Eigen::Vector2d ps = view.pixel(o.start.head<2>()), pg = view.pixel(o.goal.head<2>());
                view.image.disc(ps.x(), ps.y(), 5, 0, 160, 0);
                view.image.disc(pg.x(), pg.y(), 5, 230, 90, 0);
                figures::Caption caption;
                caption.title =
                    "lab: aerial variant, top view - flying robot (sphere of " + fmt(o.radius) +
                    " m, R^3) and the ground robot (SE(2)), both planned by 2BIT* in the ground robot's map";
                caption.legend = {{"free (2D slice over the ground robot's height)", {255, 255, 255}, Mark::Area},
                                  {"occupied in the slice", {0, 0, 0}, Mark::Area},
                                  {"unknown", {205, 205, 205}, Mark::Area},
                                  {"ground robot's path", {60, 90, 230}},
                                  {"flight at 0 m (blue)", heightRgb(0.0)},
                                  {"flight at 0.75 m (green)", heightRgb(0.75)},
                                  {"flight at 1.5 m and above (red)", heightRgb(1.5)},
                                  {"start", {0, 160, 0}, Mark::Dot},
                                  {"goal", {230, 90, 0}, Mark::Dot}};
                caption.metresPerPixel = view.slice.resolution / view.scale;
                caption.notes = {"north up; the flight's colour is its height"};
                return figures::annotate(view.image, caption);
            }

            /** Outputs: the map, the path CSV, the top view coloured by height, the side profile. */
            void writeAerialOutputs(const Robot &robot, const AerialOptions &o, const std::vector<double> &below,
                                    AerialSummary &out)
            {
                const std::string dir = o.outDir + "/";
                saveMap(*robot.tree, dir + "map.bt");
                out.files.push_back(dir + "map.bt");
                {
                    std::ofstream csv(dir + "aerial_path.csv");
                    csv << "x,y,z\n";
                    for (const auto &p : out.path)
                        csv << p.x() << ',' << p.y() << ',' << p.z() << '\n';
                }
                out.files.push_back(dir + "aerial_path.csv");
                writePng(dir + "aerial_top_view.png", aerialTopView(robot, o, out));
                out.files.push_back(dir + "aerial_top_view.png");
                writePng(dir + "aerial_profile.png", profilePlot(out.path, below, o.radius));
                out.files.push_back(dir + "aerial_profile.png");
            }
        } // namespace

        AerialSummary runAerialDemo(const AerialOptions &o)
        {
            const auto wall0 = Clock::now();
            if (!(o.radius > 0.0) || !std::isfinite(o.radius))
                throw Error("--aerial-radius", "value", "expected a radius > 0 m");
            const sim::World world = loadSimWorld("lab");
            const sim::World staticWorld = staticCopy(world);
            checkAerialOptions(o, staticWorld);
            ompl::RNG::setSeed(o.seed);
            const double budget = o.planTime > 0 ? o.planTime : (o.shortMode ? 1.5 : 3.0);

            // The ground robot maps the lab, as in `arcnav demo`.
            Robot robot(RobotModel(), {2.0, 1.2, 0.0}, o.seed, o.shortMode);
            robot.mapping.clearStride = o.shortMode ? 1 : 2;
            if (o.log)
                o.log("mapping the lab with the ground robot");
            mappingDrive(robot, world, MappingDrive{0.3, 2.5, true, 0.3}, mapFramePeriod(o.shortMode), o.progress);
            if (o.progress)
                o.progress("mapping", 1.0);

            AerialSummary out;
            out.start = o.start;
            out.goal = o.goal;
            out.radius = o.radius;
            planFlight(*robot.tree, o, budget, out);
            const std::vector<double> below = checkFlight(staticWorld, o.radius, out);
            planGround(*robot.tree, robot.model, o, budget, out);
            if (o.progress)
                o.progress("planning", 1.0);
            writeAerialOutputs(robot, o, below, out);
            out.wallSeconds = secondsSince(wall0);
            return out;
        }

        std::string formatAerialSummary(const AerialSummary &s)
        {
            std::ostringstream o;
            o << "arcnav demo --aerial summary (lab)\n";
            o << "  flying robot             sphere of " << fmt(s.radius) << " m in R^3, from (" << fmt(s.start.x())
              << ", " << fmt(s.start.y()) << ", " << fmt(s.start.z()) << ") to (" << fmt(s.goal.x()) << ", "
              << fmt(s.goal.y()) << ", " << fmt(s.goal.z()) << ")\n";
            o << "  planning (2BIT*, R3)     " << (s.solved ? "solved" : "NOT solved") << ", first solution after "
              << fmt(s.firstSeconds, 3) << " s, final cost " << fmt(s.finalCost) << " m\n";
            o << "  flight                   length " << fmt(s.length) << " m, highest " << fmt(s.maxHeight)
              << " m, flies over";
            for (const auto &n : s.flewOver)
                o << " " << n;
            if (s.flewOver.empty())
                o << " nothing";
            o << "\n";
            o << "  true world               " << s.collisions << " points in collision, minimum clearance "
              << fmt(s.minTrueClearance, 3) << " m\n";
            o << "  ground robot (SE2)       "
              << (s.groundSolved ? "length " + fmt(s.groundLength) + " m (around)" : std::string("no path")) << "\n";
            o << "  wall time                " << fmt(s.wallSeconds, 1) << " s\n";
            o << "  files                   " << fileList(s.files) << "\n";
            return o.str();
        }
    } // namespace nav
} // namespace arcnav
