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

#include "arcnav/benchmark/ProblemFactory.h"

#include "arcnav/benchmark/MeshProblem.h"

#ifdef ARCNAV_HAVE_MAP_PROBLEMS
#include <arcnav/mapping/MapIO.h>
#include <arcnav/problems/MapProblems.h>
#endif

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <arcnav/problems/OmplDemoProblems.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            // Fraction of the space's maximum extent between the states a motion check looks at, as in the abstract
            // problems; boxes are inflated by just over half of that step so that no unchecked stretch of a motion
            // can touch a true box.
            constexpr double kResolution = 0.005;
            constexpr double kMarginPerStep = 0.51;

            class InflatedBoxChecker : public ob::StateValidityChecker
            {
            public:
                InflatedBoxChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const problems::BoxWorld> world,
                                   problems::PositionFn position, double margin)
                    : ob::StateValidityChecker(si), world_(std::move(world)), position_(std::move(position)),
                      margin_(margin)
                {
                }

                bool isValid(const ob::State *state) const override
                {
                    if (!si_->satisfiesBounds(state))
                        return false;
                    double p[16];
                    position_(state, p);
                    return world_->isFree(p, margin_);
                }

            private:
                std::shared_ptr<const problems::BoxWorld> world_;
                problems::PositionFn position_;
                double margin_;
            };

            // Space information, checker and objective for a world; start and goal are set by the caller.
            problems::Problem assemble(const std::string &name, const ob::StateSpacePtr &space,
                                       std::shared_ptr<const problems::BoxWorld> world, problems::PositionFn position)
            {
                problems::Problem p;
                p.name = name;
                p.setup = std::make_shared<og::SimpleSetup>(space);
                p.world = std::move(world);
                p.position = std::move(position);
                const ob::SpaceInformationPtr &si = p.setup->getSpaceInformation();
                si->setStateValidityCheckingResolution(kResolution);
                p.margin = kMarginPerStep * kResolution * space->getMaximumExtent();
                si->setStateValidityChecker(std::make_shared<InflatedBoxChecker>(si, p.world, p.position, p.margin));
                p.setup->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
                return p;
            }

            void checkEnds(problems::Problem &p)
            {
                p.setup->setup();
                if (!p.si()->isValid(p.pdef()->getStartState(0)))
                    throw std::invalid_argument("problem '" + p.name + "': the start state is in collision");
                if (!p.si()->isValid(p.pdef()->getGoal()->as<ob::GoalState>()->getState()))
                    throw std::invalid_argument("problem '" + p.name + "': the goal state is in collision");
            }

            problems::AABox box(const std::vector<double> &lower, const std::vector<double> &upper)
            {
                return problems::AABox{lower, upper};
            }
        } // namespace

        std::vector<problems::AABox> enclosureBoxes(const std::vector<double> &centre, double halfSize,
                                                    double wallThickness, double opening, int side)
        {
            const std::size_t n = centre.size();
            const double outer = halfSize + wallThickness;
            std::vector<double> lowFull(n);
            std::vector<double> highFull(n);
            for (std::size_t k = 0; k < n; ++k)
            {
                lowFull[k] = centre[k] - outer;
                highFull[k] = centre[k] + outer;
            }
            std::vector<problems::AABox> boxes;
            for (std::size_t d = 0; d < n; ++d)
            {
                for (int sigma : {-1, 1})
                {
                    std::vector<double> lo = lowFull;
                    std::vector<double> hi = highFull;
                    if (sigma < 0)
                        hi[d] = centre[d] - halfSize;
                    else
                        lo[d] = centre[d] + halfSize;
                    if (d != 0 || sigma != side)
                    {
                        boxes.push_back(box(lo, hi));
                        continue;
                    }
                    // The face with the opening: cover face minus hole with 2 (n - 1) disjoint slabs. Slab k keeps
                    // dimensions 1..k-1 inside the hole, leaves dimension k on either side of it and k+1.. free.
                    for (std::size_t k = 1; k < n; ++k)
                    {
                        std::vector<double> l = lo;
                        std::vector<double> h = hi;
                        for (std::size_t j = 1; j < k; ++j)
                        {
                            l[j] = centre[j] - 0.5 * opening;
                            h[j] = centre[j] + 0.5 * opening;
                        }
                        std::vector<double> l2 = l;
                        std::vector<double> h2 = h;
                        h[k] = centre[k] - 0.5 * opening;
                        l2[k] = centre[k] + 0.5 * opening;
                        boxes.push_back(box(l, h));
                        boxes.push_back(box(l2, h2));
                    }
                }
            }
            return boxes;
        }

        problems::Problem makeEnclosureProblem(unsigned int dimension, Enclosure which, double halfSize,
                                               double wallThickness, double opening)
        {
            if (dimension < 2u || dimension > 16u)
                throw std::invalid_argument("enclosure problem: dimension must be in [2, 16]");
            const double outer = halfSize + wallThickness;
            // Start 0.25 and goal 0.75: the shells must stay inside the unit cube, apart, and leave room behind
            // their openings (between the shell and the bound) for a path.
            if (!(halfSize > 0.0 && wallThickness > 0.0 && opening > 0.0 && opening < 2.0 * halfSize) || outer >= 0.2)
                throw std::invalid_argument("enclosure problem: expected 0 < opening < 2 half_size and "
                                            "half_size + wall_thickness < 0.2");
            const std::vector<double> start(dimension, 0.25);
            const std::vector<double> goal(dimension, 0.75);
            std::vector<problems::AABox> boxes;
            std::string prefix = "double_enclosure";
            if (which != Enclosure::Goal)
            {
                auto b = enclosureBoxes(start, halfSize, wallThickness, opening, -1);
                boxes.insert(boxes.end(), b.begin(), b.end());
            }
            if (which != Enclosure::Start)
            {
                auto b = enclosureBoxes(goal, halfSize, wallThickness, opening, +1);
                boxes.insert(boxes.end(), b.begin(), b.end());
            }
            if (which == Enclosure::Start)
                prefix = "start_enclosure";
            else if (which == Enclosure::Goal)
                prefix = "goal_enclosure";
            auto world = std::make_shared<problems::BoxWorld>(std::vector<double>(dimension, 0.0),
                                                              std::vector<double>(dimension, 1.0), std::move(boxes));
            auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
            space->setBounds(0.0, 1.0);
            problems::PositionFn position = [dimension](const ob::State *s, double *out)
            {
                const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
                for (unsigned int i = 0; i < dimension; ++i)
                    out[i] = v->values[i];
            };
            problems::Problem p = assemble(prefix + "_r" + std::to_string(dimension), space, world, position);
            ob::ScopedState<> s(space);
            ob::ScopedState<> g(space);
            for (unsigned int i = 0; i < dimension; ++i)
            {
                s[i] = start[i];
                g[i] = goal[i];
            }
            p.setup->setStartAndGoalStates(s, g);
            checkEnds(p);
            return p;
        }

        problems::Problem makeReedsSheppBoxWorld(std::uint32_t seed, double turningRadius)
        {
            // Same rectangles, start and goal as the Dubins problem, so the two cars are directly comparable.
            const problems::Problem dubins = problems::makeDubinsBoxWorld(seed, turningRadius);
            auto space = std::make_shared<ob::ReedsSheppStateSpace>(turningRadius);
            ob::RealVectorBounds bounds(2u);
            bounds.setLow(0, dubins.world->lower()[0]);
            bounds.setLow(1, dubins.world->lower()[1]);
            bounds.setHigh(0, dubins.world->upper()[0]);
            bounds.setHigh(1, dubins.world->upper()[1]);
            space->setBounds(bounds);
            problems::PositionFn position = [](const ob::State *s, double *out)
            {
                const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
                out[0] = se2->getX();
                out[1] = se2->getY();
            };
            problems::Problem p =
                assemble("reeds_shepp_boxes_seed" + std::to_string(seed), space, dubins.world, position);
            const auto *ds = dubins.pdef()->getStartState(0)->as<ob::SE2StateSpace::StateType>();
            const auto *dg =
                dubins.pdef()->getGoal()->as<ob::GoalState>()->getState()->as<ob::SE2StateSpace::StateType>();
            ob::ScopedState<ob::SE2StateSpace> s(space);
            ob::ScopedState<ob::SE2StateSpace> g(space);
            s->setXY(ds->getX(), ds->getY());
            s->setYaw(ds->getYaw());
            g->setXY(dg->getX(), dg->getY());
            g->setYaw(dg->getYaw());
            p.setup->setStartAndGoalStates(s, g);
            checkEnds(p);
            return p;
        }

        namespace
        {
            problems::Problem makeMap3dProblem(const ProblemSpec &spec)
            {
#ifdef ARCNAV_HAVE_MAP_PROBLEMS
                const auto &m = spec.map;
                std::shared_ptr<octomap::OcTree> tree;
                if (spec.kind == "octomap")
                    tree = loadMap(m.file); // throws arcnav::Error naming the file
                else
                    tree = problems::voxelizeWorld(sim::namedWorld(m.world), m.resolution);
                return problems::makeMapProblem(*tree, m.options, spec.name);
#else
                throw std::invalid_argument(
                    "this runner was built without the 3D-world layer (ARCNAV_BUILD_WORLD=OFF), "
                    "which the kinds octomap and sim_world need; rebuild with it");
#endif
            }
        } // namespace

        problems::Problem makeProblem(const ProblemSpec &spec)
        {
            auto fail = [&spec](const std::string &what)
            { return Error(spec.where, "problem '" + spec.name + "' (kind " + spec.kind + ")", what); };
            problems::Problem p;
            try
            {
                if (spec.kind == "random_boxes")
                {
                    problems::RandomBoxOptions options;
                    options.numBoxes = spec.numBoxes;
                    options.obstacleFraction = spec.obstacleFraction;
                    p = problems::makeRandomBoxWorld(spec.dimension, spec.seed, options);
                }
                else if (spec.kind == "wall_gap")
                    p = problems::makeWallGap(spec.dimension, spec.gapWidth, spec.wallThickness);
                else if (spec.kind == "start_enclosure" || spec.kind == "goal_enclosure" ||
                         spec.kind == "double_enclosure")
                {
                    const Enclosure which = spec.kind == "start_enclosure"  ? Enclosure::Start
                                            : spec.kind == "goal_enclosure" ? Enclosure::Goal
                                                                            : Enclosure::Both;
                    p = makeEnclosureProblem(spec.dimension, which, spec.enclosureHalfSize, spec.wallThickness,
                                             spec.opening);
                }
                else if (spec.kind == "se2_boxes")
                    p = problems::makeSE2BoxWorld(spec.seed);
                else if (spec.kind == "se3_boxes")
                    p = problems::makeSE3BoxWorld(spec.seed);
                else if (spec.kind == "dubins_boxes")
                    p = problems::makeDubinsBoxWorld(spec.seed, spec.turningRadius);
                else if (spec.kind == "reeds_shepp_boxes")
                    p = makeReedsSheppBoxWorld(spec.seed, spec.turningRadius);
                else if (spec.kind == "se3_mesh" || spec.kind == "se2_mesh")
                    p = makeMeshProblem(spec.mesh, spec.name);
                else if (spec.kind == "grid_map")
                {
                    std::ifstream in(spec.mapFile);
                    if (!in)
                        throw fail("map_file: cannot read '" + spec.mapFile + "'; expected a readable ASCII map file");
                    std::vector<std::string> rows;
                    std::string line;
                    while (std::getline(in, line))
                    {
                        if (!line.empty() && line.back() == '\r')
                            line.pop_back();
                        if (!line.empty() && line[0] != ';') // ';' starts a comment line
                            rows.push_back(line);
                    }
                    try
                    {
                        p = problems::makeGridMap(rows, spec.name);
                    }
                    catch (const std::exception &e)
                    {
                        throw fail("map_file '" + spec.mapFile + "': " + e.what());
                    }
                }
                else if (spec.kind == "kinematic_chain")
                {
                    problems::KinematicChainOptions options;
                    options.links = spec.links;
                    options.gap = spec.chainGap;
                    options.wallSegments = spec.wallSegments;
                    p = problems::makeKinematicChain(options);
                }
                else if (spec.kind == "hypercube_corridor")
                    p = problems::makeHypercubeCorridor(spec.dimension, spec.corridorWidth);
                else if (spec.kind == "octomap" || spec.kind == "sim_world")
                    p = makeMap3dProblem(spec);
                else
                    throw fail("unknown problem kind; expected one of the kinds the runner lists with --list");
            }
            catch (const Error &)
            {
                throw;
            }
            catch (const std::exception &e)
            {
                throw fail(e.what());
            }
            p.name = spec.name;
            return p;
        }
    } // namespace benchmark
} // namespace arcnav
