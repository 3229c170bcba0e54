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

// The paper's claim as an experiment: a 2D slice at sensor height misses the table tops that a 1 m tall robot hits;
// planning in the 3D map does not.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include <ompl/base/spaces/SE2StateSpace.h>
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

namespace arcnav
{
    namespace nav
    {
        using namespace detail;

        namespace
        {
            /** The 2D checker: a state is free iff every slice cell within the robot's radius is known free. */
            bool sliceFree(const Slice &slice, double x, double y, double radius)
            {
                const int reach = int(std::ceil(radius / slice.resolution)) + 1;
                int cx, cy;
                if (!slice.cellOf(x, y, cx, cy))
                    return false;
                for (int j = cy - reach; j <= cy + reach; ++j)
                    for (int i = cx - reach; i <= cx + reach; ++i)
                    {
                        // Distance from (x, y) to the cell's nearest point.
                        const double x0 = slice.origin.x() + i * slice.resolution;
                        const double y0 = slice.origin.y() + j * slice.resolution;
                        const double dx = std::max({x0 - x, 0.0, x - (x0 + slice.resolution)});
                        const double dy = std::max({y0 - y, 0.0, y - (y0 + slice.resolution)});
                        if (dx * dx + dy * dy > radius * radius)
                            continue;
                        if (i < 0 || j < 0 || i >= slice.width || j >= slice.height || slice.at(i, j) != 0)
                            return false;
                    }
                return true;
            }

            /** Walk \e path every centimetre and check the true robot cylinder against the static world. */
            PlanCheck checkPath(const std::vector<Eigen::Vector2d> &path, const sim::World &world,
                                const RobotModel &model)
            {
                PlanCheck c;
                c.solved = !path.empty();
                c.path = path;
                c.length = pathLength(path);
                std::set<std::string> hit;
                bool inside = false;
                for (std::size_t i = 1; i < path.size(); ++i)
                {
                    const Eigen::Vector2d a = path[i - 1], b = path[i];
                    const int n = std::max(1, int(std::ceil((b - a).norm() / 0.01)));
                    for (int k = 0; k < n; ++k)
                    {
                        const Eigen::Vector2d p = a + (b - a) * (double(k) / n);
                        const bool collides = world.collides(p.x(), p.y(), model.radius, 0.02, model.height, 0.0);
                        if (collides)
                        {
                            c.collisionLength += (b - a).norm() / n;
                            c.collisionPoints.push_back(p);
                            if (!inside)
                                ++c.collisionStretches;
                            // Name what is hit: horizontal rays from the axis to the rim at several heights.
                            for (double z = 0.05; z <= model.height; z += 0.05)
                                for (int d = 0; d < 32; ++d)
                                {
                                    const double th = 2.0 * M_PI * d / 32;
                                    const sim::RayHit r = world.raycast(
                                        Eigen::Vector3d(p.x(), p.y(), z),
                                        Eigen::Vector3d(std::cos(th), std::sin(th), 0.0), 0.0, model.radius, 0.0);
                                    if (r.hit())
                                        hit.insert(r.object);
                                }
                        }
                        inside = collides;
                    }
                }
                c.hitObjects.assign(hit.begin(), hit.end());
                return c;
            }

            /** The 2D planner's space: SE(2) over \e slice, free iff the inflated footprint covers only free cells.
                \e slice and \e model must outlive it. */
            ompl::base::SpaceInformationPtr sliceSpace(const Slice &slice, const RobotModel &model)
            {
                auto space = std::make_shared<ompl::base::SE2StateSpace>();
                ompl::base::RealVectorBounds bounds(2);
                bounds.setLow(0, slice.origin.x());
                bounds.setHigh(0, slice.origin.x() + slice.width * slice.resolution);
                bounds.setLow(1, slice.origin.y());
                bounds.setHigh(1, slice.origin.y() + slice.height * slice.resolution);
                space->setBounds(bounds);
                auto si = std::make_shared<ompl::base::SpaceInformation>(space);
                si->setStateValidityChecker(
                    [&slice, &model](const ompl::base::State *s)
                    {
                        const auto *st = s->as<ompl::base::SE2StateSpace::StateType>();
                        return sliceFree(slice, st->getX(), st->getY(), model.radius);
                    });
                si->setStateValidityCheckingResolution(0.5 * slice.resolution / space->getMaximumExtent());
                si->setup();
                return si;
            }

            /** The 2D plan red, the 3D plan blue, the 2D plan's collisions magenta, the table tops the slice cannot
                see outlined in orange, start and goal. */
            RgbImage comparisonView(const Slice &slice, const sim::World &world, const RobotModel &model,
                                    const Compare2dResult &result)
            {
                TopView view = makeTopView(slice, 4);
                view.polyline(result.plan2d.path, 220, 40, 40, 2);
                view.polyline(result.plan3d.path, 30, 80, 220, 2);
                for (const auto &pt : result.plan2d.collisionPoints)
                {
                    const Eigen::Vector2d px = view.pixel(pt);
                    view.image.disc(px.x(), px.y(), 2, 255, 0, 255);
                }
                for (const auto &b : world.boxes)
                    if (b.center_world.z() - 0.5 * b.size.z() > model.cameraHeight + 0.05 &&
                        b.center_world.z() - 0.5 * b.size.z() < model.height)
                    {
                        const Eigen::Vector2d lo = b.center_world.head<2>() - 0.5 * b.size.head<2>();
                        const Eigen::Vector2d hi = b.center_world.head<2>() + 0.5 * b.size.head<2>();
                        view.polyline({lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}, lo}, 240, 150, 0, 1);
                    }
                const Eigen::Vector2d s = view.pixel(result.start), g = view.pixel(result.goal);
                view.image.disc(s.x(), s.y(), 5, 0, 160, 0);
                view.image.disc(g.x(), g.y(), 5, 230, 90, 0);
                using Mark = figures::LegendEntry::Mark;
                figures::Caption caption;
                caption.title = "lab: 2D slice against 3D map - the ground robot (" + fmt(2 * model.radius) +
                                " m wide, " + fmt(model.height) + " m tall), 2BIT* in SE(2) on each";
                caption.legend = {{"free in the 2D slice at the camera's height", {255, 255, 255}, Mark::Area},
                                  {"occupied in the slice", {0, 0, 0}, Mark::Area},
                                  {"unknown", {205, 205, 205}, Mark::Area},
                                  {"obstacles the slice misses within the robot's height", {230, 30, 30}, Mark::Area},
                                  {"plan on the 2D slice", {220, 40, 40}},
                                  {"plan in the 3D map (the robot's 3D body)", {30, 80, 220}},
                                  {"where the 2D plan's robot hits the true world", {255, 0, 255}, Mark::Dot},
                                  {"table tops the slice cannot see (true outlines)", {240, 150, 0}},
                                  {"start", {0, 160, 0}, Mark::Dot},
                                  {"goal", {230, 90, 0}, Mark::Dot}};
                caption.metresPerPixel = slice.resolution / view.scale;
                caption.notes = {"north up"};
                return figures::annotate(view.image, caption);
            }
        } // namespace

        Compare2dResult runCompare2d(const Compare2dOptions &o)
        {
            if (!(o.planTime > 0))
                throw Error("--plan-time", "value", "expected a positive number of seconds");
            std::error_code ec;
            std::filesystem::create_directories(o.outDir, ec);
            if (ec || !std::filesystem::is_directory(o.outDir))
                throw Error(o.outDir, "--out", "expected a folder that can be created (" + ec.message() + ")");
            ompl::RNG::setSeed(o.seed);

            // The lab without the person (the comparison is about static geometry), mapped by a drive along the
            // free strip that sees table_c from both sides.
            const sim::World world = staticCopy(sim::builtinWorld("lab"));
            const RobotModel model;
            Robot robot(model, {2.0, 1.8, 0.0}, o.seed, o.shortMode);
            robot.mapping.clearStride = o.shortMode ? 1 : 2; // as in the demo
            if (o.log)
                o.log("mapping the lab");
            mappingDrive(robot, world, MappingDrive{0.3, 4.5, true, 0.3}, 0.2, o.progress);
            if (o.progress)
                o.progress("mapping", 1.0);

            Compare2dResult result;
            // Straight through under table_c (legs 1.1 m apart, the top at 0.75 m), between its two chairs.
            result.start = {3.3, 4.0};
            result.goal = {6.7, 4.0};
            const Eigen::Vector3d start(result.start.x(), result.start.y(), 0.0);
            const Slice slice = makeSlice(*robot.tree, sensorBand(model));
            saveMap(*robot.tree, o.outDir + "/compare_2d_map.bt");
            const ompl::base::SpaceInformationPtr si2 = sliceSpace(slice, model);
            if (!sliceFree(slice, start.x(), start.y(), model.radius) ||
                !sliceFree(slice, result.goal.x(), result.goal.y(), model.radius))
                throw Error("compare-2d", "start/goal", "expected free cells in the 2D slice (mapping missed them)");
            if (o.log)
                o.log("planning on the 2D slice at " + fmt(model.cameraHeight) + " m");
            const PlanOutcome p2 = planSE2(si2, start, result.goal, o.planTime, o.progress);
            if (o.log)
                o.log("planning in the 3D map");
            const World world3 = makeWorld(*robot.tree, model.planningBody(), SpaceKind::SE2, WorldOptions());
            const PlanOutcome p3 = planSE2(world3.si, start, result.goal, o.planTime, o.progress);

            result.plan2d = checkPath(p2.path, world, model);
            result.plan2d.solved = p2.solved;
            result.plan3d = checkPath(p3.path, world, model);
            result.plan3d.solved = p3.solved;
            result.png = o.outDir + "/compare_2d.png";
            writePng(result.png, comparisonView(slice, world, model, result));
            return result;
        }
    } // namespace nav
} // namespace arcnav
