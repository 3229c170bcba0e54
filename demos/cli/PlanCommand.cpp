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

// arcnav plan: load a map, a body, a space kind, start and goal; plan with 2BIT* or any OMPL planner; write the
// path as CSV and a PNG top view over a slice of the map.

#include <chrono>
#include <fstream>
#include <filesystem>
#include <iostream>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/util/RandomNumbers.h>

#include "Commands.h"
#include "PlannerFactory.h"
#include "arcnav/common/Error.h"
#include "arcnav/figures/Caption.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Slice.h"
#include "arcnav/world/StateSpaces.h"

namespace arcnav_cli
{
    namespace
    {
        struct PlanArgs
        {
            std::string map, body{"sphere:0.2"}, space{"se3"}, start, goal, planner, engine{"fast"};
            std::string unknown{"occupied"}, objective{"length"}, output{"path.csv"}, png;
            double time{5.0}, margin{0.0}, height{0.0};
            double bandMin{NAN}, bandMax{NAN};
            bool simplify{false};
            bool first{false};
            int interpolate{0};
            unsigned int seed{0};
            int scale{2};
        };

        std::string stem(const std::string &path)
        {
            const auto dot = path.rfind('.');
            return dot == std::string::npos || path.find('/', dot) != std::string::npos ? path : path.substr(0, dot);
        }

        /** "[x0..x1, y0..y1, z0..z1] m". */
        std::string boundsText(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
        {
            return "[" + std::to_string(lo.x()) + ".." + std::to_string(hi.x()) + ", " + std::to_string(lo.y()) + ".." +
                   std::to_string(hi.y()) + ", " + std::to_string(lo.z()) + ".." + std::to_string(hi.z()) + "] m";
        }

        void checkEndpoint(const arcnav::World &world, const ompl::base::State *s, const std::string &what)
        {
            if (world.si->isValid(s))
                return;
            const auto &b = world.map->bounds();
            const Eigen::Vector3d p = arcnav::poseFromState(world.kind, s, world.options.height).translation();
            if (!b.contains(p))
                throw arcnav::Error(what, "position",
                                    "expected a position inside the map's bounds " + boundsText(b.min(), b.max()));
            throw arcnav::Error(
                what, "pose",
                "expected a collision-free pose; the body collides with an occupied" +
                    std::string(world.options.unknown == arcnav::UnknownPolicy::Occupied ? " or unknown" : "") +
                    " voxel there");
        }

        void writeCsv(const std::string &path, arcnav::SpaceKind kind, const ompl::geometric::PathGeometric &p)
        {
            std::ofstream out(path);
            if (!out)
                throw arcnav::Error(path, "file", "cannot create the path CSV");
            out << (kind == arcnav::SpaceKind::SE3   ? "x,y,z,qx,qy,qz,qw\n"
                    : kind == arcnav::SpaceKind::SE2 ? "x,y,yaw\n"
                                                     : "x,y,z\n");
            out.precision(9);
            for (std::size_t i = 0; i < p.getStateCount(); ++i)
            {
                const auto v = arcnav::stateValues(kind, p.getState(i));
                for (std::size_t j = 0; j < v.size(); ++j)
                    out << (j ? "," : "") << v[j];
                out << '\n';
            }
            if (!out)
                throw arcnav::Error(path, "file", "could not write the path");
        }

        /** The validated query of the command line. */
        struct PlanQuery
        {
            arcnav::SpaceKind kind;
            arcnav::WorldOptions options;
            arcnav::Body body;
            std::vector<double> start, goal;
        };

        /** Checks every option before anything slow runs; fills in the default planner and seeds OMPL. */
        PlanQuery readQuery(PlanArgs &a)
        {
            if (!(a.time > 0))
                throw arcnav::Error("--time", "value", "expected a positive number of seconds");
            PlanQuery q{arcnav::parseSpaceKind(a.space, "--space"),
                        {},
                        arcnav::Body::parse(a.body, "--body"),
                        parseNumbers(a.start, "--start"),
                        parseNumbers(a.goal, "--goal")};
            q.options.engine = arcnav::parseEngineKind(a.engine, "--engine");
            q.options.unknown = arcnav::parseUnknownPolicy(a.unknown, "--unknown");
            q.options.margin = a.margin;
            q.options.height = a.height;
            if (a.objective != "length" && a.objective != "clearance")
                throw arcnav::Error("--objective", "name", "expected length or clearance, got '" + a.objective + "'");
            if (a.planner.empty())
                a.planner = haveBITstar2() ? "BITstar2" : "RRTConnect";
            validatePlannerName(a.planner);
            if (a.seed != 0)
                ompl::RNG::setSeed(a.seed);
            for (const auto *v : {&q.start, &q.goal})
                if (v->size() != arcnav::stateValueCount(q.kind))
                    throw arcnav::Error(v == &q.start ? "--start" : "--goal", "values",
                                        "expected " + std::to_string(arcnav::stateValueCount(q.kind)) +
                                            " numbers for a " + arcnav::toString(q.kind) + " state, got " +
                                            std::to_string(v->size()));
            return q;
        }

        /** Refuses start and goal positions outside the map before the (slower) world is built. */
        void checkInsideMap(const octomap::OcTree &tree, const PlanQuery &q)
        {
            Eigen::Vector3d lo, hi;
            tree.getMetricMin(lo.x(), lo.y(), lo.z());
            tree.getMetricMax(hi.x(), hi.y(), hi.z());
            for (const auto *v : {&q.start, &q.goal})
            {
                const double z = q.kind == arcnav::SpaceKind::SE2 ? q.options.height : (*v)[2];
                const Eigen::Vector3d p((*v)[0], (*v)[1], z);
                if ((p.array() < lo.array()).any() || (p.array() > hi.array()).any())
                    throw arcnav::Error(v == &q.start ? "--start" : "--goal", "position",
                                        "expected a position inside the map's bounds " + boundsText(lo, hi));
            }
        }

        /** Runs the planner on \e pdef for the --time budget (to the first solution with --first), with a
            progress bar; returns the seconds it took. Throws when it found no exact solution. */
        double solve(const PlanArgs &a, ompl::base::Planner &planner, const ompl::base::ProblemDefinitionPtr &pdef)
        {
            std::cerr << "planning with " << planner.getName() << " for up to " << a.time << " s ...\n";
            const auto t0 = std::chrono::steady_clock::now();
            const double budget = a.time;
            // The termination condition is polled often by every planner: the bar is told every 5 %.
            auto ptc = ompl::base::PlannerTerminationCondition(
                [t0, budget, lastPercent = -1]() mutable
                {
                    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    const int percent = int(100 * std::min(1.0, s / budget));
                    if (percent != lastPercent && percent % 5 == 0)
                    {
                        lastPercent = percent;
                        progress("planning", s / budget);
                    }
                    return s >= budget;
                });
            // Anytime planners run to the budget (unless --first); the others stop at their first solution.
            const auto status = planner.solve(a.first ? ompl::base::plannerOrTerminationCondition(
                                                            ptc, ompl::base::exactSolnPlannerTerminationCondition(pdef))
                                                      : ptc);
            endProgressLine();
            if (status != ompl::base::PlannerStatus::EXACT_SOLUTION)
                throw CLI::RuntimeError("arcnav plan: no solution found by " + planner.getName() + " in " +
                                            std::to_string(a.time) + " s (" + status.asString() + ")",
                                        3);
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        }

        /** The top view: the path, start and goal over a slice of the map at the start's height. */
        void writeTopView(const PlanArgs &a, arcnav::SpaceKind kind, const octomap::OcTree &tree,
                          const ompl::geometric::PathGeometric &path, const std::string &png)
        {
            const ompl::base::State *start = path.getState(0), *goal = path.getState(path.getStateCount() - 1);
            const Eigen::Vector3d s0 = arcnav::poseFromState(kind, start, a.height).translation();
            arcnav::SliceOptions band;
            band.bandMin = std::isnan(a.bandMin) ? s0.z() - 0.1 : a.bandMin;
            band.bandMax = std::isnan(a.bandMax) ? s0.z() + 0.1 : a.bandMax;
            const arcnav::Slice slice = arcnav::makeSlice(tree, band);
            arcnav::RgbImage image = arcnav::renderSlice(slice, a.scale);
            auto pixel = [&](const ompl::base::State *st)
            {
                const Eigen::Vector3d p = arcnav::poseFromState(kind, st, a.height).translation();
                const double px = (p.x() - slice.origin.x()) / slice.resolution * a.scale;
                const double py = (slice.height - (p.y() - slice.origin.y()) / slice.resolution) * a.scale;
                return Eigen::Vector2d(px, py);
            };
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const auto p = pixel(path.getState(i)), q = pixel(path.getState(i + 1));
                image.line(p.x(), p.y(), q.x(), q.y(), 20, 80, 230, 2);
            }
            const auto ps = pixel(start), pg = pixel(goal);
            image.disc(ps.x(), ps.y(), 2.5 * a.scale, 0, 170, 0);
            image.disc(pg.x(), pg.y(), 2.5 * a.scale, 240, 140, 0);
            arcnav::figures::Caption caption;
            caption.title = std::filesystem::path(a.map).filename().string() + ": " + a.planner + " in " +
                            arcnav::toString(kind) + ", body " + a.body + " (path length " +
                            std::to_string(path.length()).substr(0, 5) + ")";
            caption.legend = arcnav::figures::sliceLegend(slice.options);
            caption.legend.push_back({"the path", {20, 80, 230}});
            caption.legend.push_back({"start", {0, 170, 0}, arcnav::figures::LegendEntry::Mark::Dot});
            caption.legend.push_back({"goal", {240, 140, 0}, arcnav::figures::LegendEntry::Mark::Dot});
            caption.metresPerPixel = slice.resolution / a.scale;
            caption.notes = {"north up; the slice is taken round the start's height"};
            arcnav::writePng(png, arcnav::figures::annotate(image, caption));
        }

        void run(PlanArgs a)
        {
            const PlanQuery q = readQuery(a);
            const auto tree = arcnav::loadMap(a.map);
            checkInsideMap(*tree, q);
            std::cerr << "building the " << arcnav::toString(q.kind) << " world for " << q.body.describe() << " ...\n";
            arcnav::WorldOptions options = q.options;
            options.field.progress = progress;
            const arcnav::World world = arcnav::makeWorld(*tree, q.body, q.kind, options);
            auto si = world.si;
            ompl::base::ScopedState<> start(si), goal(si);
            arcnav::setState(q.kind, q.start, start.get(), "--start");
            arcnav::setState(q.kind, q.goal, goal.get(), "--goal");
            checkEndpoint(world, start.get(), "--start");
            checkEndpoint(world, goal.get(), "--goal");

            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            pdef->setStartAndGoalStates(start, goal);
            if (a.objective == "clearance")
                pdef->setOptimizationObjective(std::make_shared<ompl::base::MaximizeMinClearanceObjective>(si));
            else
                pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si));
            auto planner = makePlanner(a.planner, si);
            planner->setProblemDefinition(pdef);
            planner->setup();
            const double seconds = solve(a, *planner, pdef);

            ompl::geometric::PathGeometric path(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
            if (a.simplify)
                ompl::geometric::PathSimplifier(si).simplifyMax(path);
            if (a.interpolate > 0)
                path.interpolate(std::max<unsigned int>(a.interpolate, path.getStateCount()));
            const bool allValid = path.check();
            writeCsv(a.output, q.kind, path);
            const std::string png = a.png.empty() ? stem(a.output) + ".png" : a.png;
            writeTopView(a, q.kind, *tree, path, png);

            std::cout << planner->getName() << ": solution with " << path.getStateCount() << " states, length "
                      << path.length() << " m-equivalent, cost "
                      << pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value() << ", in " << seconds
                      << " s" << (allValid ? "" : " (WARNING: the path does not re-check as valid)") << "\n";
            std::cout << "wrote " << a.output << " and " << png << "\n";
        }
    } // namespace

    void registerPlan(CLI::App &app)
    {
        auto a = std::make_shared<PlanArgs>();
        CLI::App *sub = app.add_subcommand("plan", "Plan a path for a body in a map with 2BIT* or any OMPL planner");
        sub->add_option("--map", a->map, "Map (.bt or .ot)")->required();
        sub->add_option("--start", a->start,
                        "Start: 'x y z' (r3), 'x y yaw' (se2) or 'x y z qx qy qz qw' (se3), commas or spaces")
            ->required();
        sub->add_option("--goal", a->goal, "Goal, like --start")->required();
        sub->add_option("--space", a->space, "State space: r3, se2 (fixed --height) or se3")->capture_default_str();
        sub->add_option("--body", a->body, "point | sphere:R | spheres:x,y,z,r;... | box:SX,SY,SZ | mesh:FILE[:SCALE]")
            ->capture_default_str();
        sub->add_option(
            "--planner", a->planner,
            "Planner name, in any case (default BITstar2, i.e. 2BIT*); one of: " +
                []
                {
                    std::string s;
                    for (const auto &n : plannerNames())
                        s += (s.empty() ? "" : ", ") + n;
                    return s;
                }());
        sub->add_option("-t,--time", a->time, "Planning time (s)")->capture_default_str();
        sub->add_option("--engine", a->engine, "Validity engine: fast (distance field) or exact (FCL)")
            ->capture_default_str();
        sub->add_option("--unknown", a->unknown, "Unknown space: occupied or free")->capture_default_str();
        sub->add_option("--margin", a->margin, "Extra distance kept from obstacles (m)")->capture_default_str();
        sub->add_option("--height", a->height, "Body height for se2 (m)")->capture_default_str();
        sub->add_option("--objective", a->objective, "Optimisation objective: length or clearance")
            ->capture_default_str();
        sub->add_option("-o,--output", a->output, "Path CSV to write")->capture_default_str();
        sub->add_option("--png", a->png, "Top view to write (default: <output>.png)");
        sub->add_option("--band-min", a->bandMin, "Slice band under the top view (default: start height - 0.1 m)");
        sub->add_option("--band-max", a->bandMax, "Slice band under the top view (default: start height + 0.1 m)");
        sub->add_option("--interpolate", a->interpolate, "Write at least this many states (0: the planner's)");
        sub->add_flag("--simplify", a->simplify, "Shorten the path with OMPL's simplifier");
        sub->add_flag("--first", a->first, "Stop at the first solution (anytime planners otherwise use all of --time)");
        sub->add_option("--seed", a->seed, "Random seed (0: OMPL's default)");
        sub->add_option("--scale", a->scale, "Pixels per map cell in the PNG")->check(CLI::Range(1, 16));
        sub->callback([a] { run(*a); });
    }
} // namespace arcnav_cli
