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

#include "arcnav/problems/AbstractProblems.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <boost/math/constants/constants.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace problems
    {
        namespace
        {
            // Positions are copied into a small stack buffer on every check.
            constexpr std::size_t kMaxPositionDimension = 16u;
            using PositionBuffer = std::array<double, kMaxPositionDimension>;

            // The planner's state validity checker: inside the bounds and outside every box grown by the margin.
            class BoxValidityChecker : public ob::StateValidityChecker
            {
            public:
                BoxValidityChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const BoxWorld> world,
                                   PositionFn position, double margin)
                    : ob::StateValidityChecker(si), world_(std::move(world)), position_(std::move(position)),
                      margin_(margin)
                {
                }

                bool isValid(const ob::State *state) const override
                {
                    if (!si_->satisfiesBounds(state))
                        return false;
                    PositionBuffer p;
                    position_(state, p.data());
                    return world_->isFree(p.data(), margin_);
                }

            private:
                std::shared_ptr<const BoxWorld> world_;
                PositionFn position_;
                double margin_;
            };

            // Checks a motion at steps of at most the longest valid segment measured by the space's own distance,
            // in the order a -> b. Used for Dubins curves: OMPL's compound spaces count segments from the
            // straight-line distance of the components, which undercounts a curve that loops.
            class SteppedMotionValidator : public ob::MotionValidator
            {
            public:
                explicit SteppedMotionValidator(const ob::SpaceInformationPtr &si) : ob::MotionValidator(si)
                {
                }

                bool checkMotion(const ob::State *s1, const ob::State *s2) const override
                {
                    std::pair<ob::State *, double> unused{nullptr, 0.0};
                    return check(s1, s2, unused, false);
                }

                bool checkMotion(const ob::State *s1, const ob::State *s2,
                                 std::pair<ob::State *, double> &lastValid) const override
                {
                    return check(s1, s2, lastValid, true);
                }

            private:
                bool check(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &lastValid,
                           bool report) const
                {
                    const ob::StateSpace *space = si_->getStateSpace().get();
                    const double step = space->getLongestValidSegmentLength();
                    const auto n = static_cast<unsigned int>(std::max(1.0, std::ceil(space->distance(s1, s2) / step)));
                    ob::State *tmp = si_->allocState();
                    bool ok = true;
                    unsigned int i = 1;
                    for (; i <= n; ++i)
                    {
                        space->interpolate(s1, s2, static_cast<double>(i) / n, tmp);
                        if (!si_->isValid(tmp))
                        {
                            ok = false;
                            break;
                        }
                    }
                    if (!ok && report)
                    {
                        lastValid.second = static_cast<double>(i - 1) / n;
                        if (lastValid.first != nullptr)
                            space->interpolate(s1, s2, lastValid.second, lastValid.first);
                    }
                    si_->freeState(tmp);
                    if (ok)
                        ++valid_;
                    else
                        ++invalid_;
                    return ok;
                }
            };

            // Fraction of the maximum extent that the motion validator leaves unchecked.
            constexpr double kRealVectorResolution = 0.005;

            // The inflation that makes a discretely checked motion safe in the true world: a point of the true box
            // lies farther than the margin (L-infinity, so also Euclidean) from both checked neighbours, which are at
            // most one step apart, so a step shorter than twice the margin cannot reach it.
            double marginForStep(double step)
            {
                return 0.51 * step;
            }

            std::vector<double> filled(unsigned int n, double value)
            {
                return std::vector<double>(n, value);
            }

            void checkDimension(unsigned int dimension, const char *what)
            {
                if (dimension < 1u || dimension > kMaxPositionDimension)
                    throw std::invalid_argument(std::string(what) + ": dimension " + std::to_string(dimension) +
                                                " is outside [1, " + std::to_string(kMaxPositionDimension) + "]");
            }

            PositionFn realVectorPosition(unsigned int dimension)
            {
                return [dimension](const ob::State *state, double *out)
                {
                    const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
                    std::copy(v, v + dimension, out);
                };
            }

            PositionFn se2Position()
            {
                return [](const ob::State *state, double *out)
                {
                    const auto *s = state->as<ob::SE2StateSpace::StateType>();
                    out[0] = s->getX();
                    out[1] = s->getY();
                };
            }

            PositionFn se3Position()
            {
                return [](const ob::State *state, double *out)
                {
                    const auto *s = state->as<ob::SE3StateSpace::StateType>();
                    out[0] = s->getX();
                    out[1] = s->getY();
                    out[2] = s->getZ();
                };
            }

            // Puts a space, a world and a checker together into a Problem (start and goal are set by the caller).
            Problem assemble(std::string name, const ob::StateSpacePtr &space, std::shared_ptr<const BoxWorld> world,
                             PositionFn position, double resolutionFraction, bool steppedMotions)
            {
                Problem p;
                p.name = std::move(name);
                p.setup = std::make_shared<og::SimpleSetup>(space);
                p.world = std::move(world);
                p.position = std::move(position);
                const ob::SpaceInformationPtr &si = p.setup->getSpaceInformation();
                si->setStateValidityCheckingResolution(resolutionFraction);
                p.margin = marginForStep(resolutionFraction * space->getMaximumExtent());
                si->setStateValidityChecker(std::make_shared<BoxValidityChecker>(si, p.world, p.position, p.margin));
                if (steppedMotions)
                    si->setMotionValidator(std::make_shared<SteppedMotionValidator>(si));
                p.setup->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
                return p;
            }

            void finish(Problem &p)
            {
                p.setup->getSpaceInformation()->setup();
                const ob::SpaceInformationPtr &si = p.si();
                for (unsigned int i = 0; i < p.pdef()->getStartStateCount(); ++i)
                {
                    if (!si->isValid(p.pdef()->getStartState(i)))
                        throw std::logic_error("problem '" + p.name + "': start state " + std::to_string(i) +
                                               " is invalid");
                }
                const auto *goal = p.pdef()->getGoal()->as<ob::GoalState>();
                if (!si->isValid(goal->getState()))
                    throw std::logic_error("problem '" + p.name + "': the goal state is invalid");
            }

            Problem makeRealVectorProblem(std::string name, unsigned int dimension,
                                          std::shared_ptr<const BoxWorld> world, const std::vector<double> &start,
                                          const std::vector<double> &goal)
            {
                auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
                ob::RealVectorBounds bounds(dimension);
                for (unsigned int i = 0; i < dimension; ++i)
                {
                    bounds.setLow(i, world->lower()[i]);
                    bounds.setHigh(i, world->upper()[i]);
                }
                space->setBounds(bounds);
                Problem p = assemble(std::move(name), space, std::move(world), realVectorPosition(dimension),
                                     kRealVectorResolution, false);
                ob::ScopedState<> s(space);
                ob::ScopedState<> g(space);
                for (unsigned int i = 0; i < dimension; ++i)
                {
                    s[i] = start[i];
                    g[i] = goal[i];
                }
                p.setup->setStartAndGoalStates(s, g);
                finish(p);
                return p;
            }

            // Random boxes that keep clear of a hidden polyline start -> way points -> goal.
            std::vector<AABox> randomBoxes(unsigned int dimension, std::uint32_t seed, const RandomBoxOptions &options,
                                           const std::vector<double> &start, const std::vector<double> &goal)
            {
                std::mt19937 gen(seed);
                std::uniform_real_distribution<double> unit(0.0, 1.0);

                std::vector<std::vector<double>> corridor{start};
                for (unsigned int w = 0; w < options.corridorWaypoints; ++w)
                {
                    std::vector<double> point(dimension);
                    for (double &x : point)
                        x = 0.1 + 0.8 * unit(gen);
                    corridor.push_back(point);
                }
                corridor.push_back(goal);

                const unsigned int numBoxes = options.numBoxes > 0u ? options.numBoxes : 10u + 2u * dimension;
                const double volume = options.obstacleFraction / numBoxes;
                const double side = std::pow(volume, 1.0 / dimension);
                std::uniform_real_distribution<double> logScale(-std::log(2.0), std::log(2.0));

                std::vector<AABox> boxes;
                for (unsigned int b = 0; b < numBoxes; ++b)
                {
                    for (unsigned int attempt = 0; attempt < 1000u; ++attempt)
                    {
                        std::vector<double> sides(dimension);
                        double product = 1.0;
                        for (double &s : sides)
                        {
                            s = side * std::exp(logScale(gen));
                            product *= s;
                        }
                        const double rescale = std::pow(volume / product, 1.0 / dimension);
                        AABox box{std::vector<double>(dimension), std::vector<double>(dimension)};
                        for (unsigned int i = 0; i < dimension; ++i)
                        {
                            const double s = std::min(0.8, sides[i] * rescale);
                            box.lower[i] = (1.0 - s) * unit(gen);
                            box.upper[i] = box.lower[i] + s;
                        }
                        bool clear = true;
                        for (std::size_t k = 0; clear && k + 1 < corridor.size(); ++k)
                            clear = !box.intersectsSegment(corridor[k].data(), corridor[k + 1].data(),
                                                           options.corridorClearance);
                        if (clear)
                        {
                            boxes.push_back(std::move(box));
                            break;
                        }
                    }
                }
                return boxes;
            }

            // The slab x0 in [x0lo, x0hi] minus the hole prod_i [c_i - w/2, c_i + w/2] (i >= 1), as 2 (n - 1) boxes.
            std::vector<AABox> wallBoxes(unsigned int dimension, double thickness, double gapWidth, bool withHole)
            {
                const double x0lo = 0.5 - 0.5 * thickness;
                const double x0hi = 0.5 + 0.5 * thickness;
                std::vector<AABox> boxes;
                if (!withHole || dimension == 1u)
                {
                    AABox slab{filled(dimension, 0.0), filled(dimension, 1.0)};
                    slab.lower[0] = x0lo;
                    slab.upper[0] = x0hi;
                    boxes.push_back(slab);
                    return boxes;
                }
                for (unsigned int i = 1; i < dimension; ++i)
                {
                    const double centre = (i % 2u == 1u) ? 0.3 : 0.7;
                    AABox below{filled(dimension, 0.0), filled(dimension, 1.0)};
                    below.lower[0] = x0lo;
                    below.upper[0] = x0hi;
                    below.upper[i] = centre - 0.5 * gapWidth;
                    AABox above = below;
                    above.upper[i] = 1.0;
                    above.lower[i] = centre + 0.5 * gapWidth;
                    boxes.push_back(below);
                    boxes.push_back(above);
                }
                return boxes;
            }

            std::shared_ptr<const BoxWorld> unitWorld(unsigned int dimension, std::vector<AABox> boxes)
            {
                return std::make_shared<const BoxWorld>(filled(dimension, 0.0), filled(dimension, 1.0),
                                                        std::move(boxes));
            }
        } // namespace

        bool Problem::validState(const ob::State *state) const
        {
            if (trueValidity)
                return trueValidity(state);
            if (!world)
                throw std::logic_error("problem '" + name + "' has no ground truth to check a state against");
            PositionBuffer p;
            position(state, p.data());
            return world->insideBounds(p.data(), margin) && world->isFree(p.data(), 0.0);
        }

        bool Problem::validSegment(const ob::State *a, const ob::State *b, double resolution) const
        {
            if (!(resolution > 0.0))
                throw std::invalid_argument("Problem::validSegment: resolution must be positive");
            const ob::StateSpacePtr &sp = space();
            const double d = sp->distance(a, b);
            const auto n = static_cast<unsigned int>(std::max(1.0, std::ceil(d / resolution)));
            ob::State *tmp = sp->allocState();
            bool ok = true;
            for (unsigned int i = 0; ok && i <= n; ++i)
            {
                sp->interpolate(a, b, static_cast<double>(i) / n, tmp);
                ok = validState(tmp);
            }
            sp->freeState(tmp);
            return ok;
        }

        bool Problem::validPath(const og::PathGeometric &path, double resolution, std::string *why) const
        {
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                if (!validState(path.getState(i)))
                {
                    if (why != nullptr)
                        *why = "state " + std::to_string(i) + " of " + std::to_string(path.getStateCount()) +
                               " is in collision or out of bounds";
                    return false;
                }
            }
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                if (!validSegment(path.getState(i), path.getState(i + 1), resolution))
                {
                    if (why != nullptr)
                        *why = "segment " + std::to_string(i) + " -> " + std::to_string(i + 1) + " of " +
                               std::to_string(path.getStateCount()) + " states collides at resolution " +
                               std::to_string(resolution);
                    return false;
                }
            }
            return true;
        }

        double Problem::checkStep() const
        {
            return si()->getStateValidityCheckingResolution() * space()->getMaximumExtent();
        }

        double distanceVia(const std::vector<double> &a, const std::vector<double> &c, const std::vector<double> &b)
        {
            double d1 = 0.0;
            double d2 = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                d1 += (c[i] - a[i]) * (c[i] - a[i]);
                d2 += (b[i] - c[i]) * (b[i] - c[i]);
            }
            return std::sqrt(d1) + std::sqrt(d2);
        }

        Problem makeRandomBoxWorld(unsigned int dimension, std::uint32_t seed, const RandomBoxOptions &options)
        {
            checkDimension(dimension, "makeRandomBoxWorld");
            const std::vector<double> start = filled(dimension, 0.1);
            const std::vector<double> goal = filled(dimension, 0.9);
            auto world = unitWorld(dimension, randomBoxes(dimension, seed, options, start, goal));
            return makeRealVectorProblem("boxes_r" + std::to_string(dimension) + "_seed" + std::to_string(seed),
                                         dimension, std::move(world), start, goal);
        }

        Problem makeWallGap(unsigned int dimension, double gapWidth, double wallThickness)
        {
            checkDimension(dimension, "makeWallGap");
            if (dimension < 2u)
                throw std::invalid_argument("makeWallGap: dimension must be at least 2 (the gap needs a direction)");
            auto world = unitWorld(dimension, wallBoxes(dimension, wallThickness, gapWidth, true));
            std::ostringstream name;
            name << "wall_gap_r" << dimension;
            return makeRealVectorProblem(name.str(), dimension, std::move(world), filled(dimension, 0.1),
                                         filled(dimension, 0.9));
        }

        Problem makeClosedWall(unsigned int dimension)
        {
            checkDimension(dimension, "makeClosedWall");
            auto world = unitWorld(dimension, wallBoxes(dimension, 0.05, 0.0, false));
            return makeRealVectorProblem("closed_wall_r" + std::to_string(dimension), dimension, std::move(world),
                                         filled(dimension, 0.1), filled(dimension, 0.9));
        }

        Problem makeEmptyWorld(unsigned int dimension)
        {
            checkDimension(dimension, "makeEmptyWorld");
            const std::vector<double> start = filled(dimension, 0.1);
            const std::vector<double> goal = filled(dimension, 0.9);
            Problem p = makeRealVectorProblem("empty_r" + std::to_string(dimension), dimension,
                                              unitWorld(dimension, {}), start, goal);
            p.optimalCost = 0.8 * std::sqrt(static_cast<double>(dimension));
            p.trueOptimalCost = p.optimalCost;
            return p;
        }

        Problem makeCornerWorld()
        {
            // The box reaches the right (x = 1) and bottom (y = 0) bounds, so the only way from s to g passes
            // above-left of its corner (0.4, 0.6); s -> c stays left of x = 0.4 and c -> g above y = 0.6, so the two
            // straight segments touching the corner are the optimum.
            AABox box{{0.4, 0.0}, {1.0, 0.6}};
            const std::vector<double> start{0.2, 0.2};
            const std::vector<double> goal{0.8, 0.8};
            Problem p = makeRealVectorProblem("corner_r2", 2u, unitWorld(2u, {box}), start, goal);
            p.optimalCost = distanceVia(start, {0.4 - p.margin, 0.6 + p.margin}, goal);
            p.trueOptimalCost = distanceVia(start, {0.4, 0.6}, goal);
            return p;
        }

        const std::vector<std::string> &defaultGridMapRows()
        {
            static const std::vector<std::string> rows{
                "########################", //
                "#S.....#...............#", //
                "#......#...............#", //
                "#......#.....#####.....#", //
                "#......#.........#.....#", //
                "#..........#.....#.....#", //
                "#######....#.....#.....#", //
                "#..........#.....#######", //
                "#..........#...........#", //
                "#....#######...........#", //
                "#..........#.....#.....#", //
                "#..........#.....#.....#", //
                "######.....#.....#.....#", //
                "#................#....G#", //
                "#................#.....#", //
                "########################", //
            };
            return rows;
        }

        Problem makeGridMap(const std::vector<std::string> &rows, const std::string &name)
        {
            if (rows.empty() || rows.front().empty())
                throw std::invalid_argument("makeGridMap: map '" + name + "' has no cells");
            const std::size_t numRows = rows.size();
            const std::size_t numCols = rows.front().size();
            std::vector<AABox> boxes;
            std::vector<double> start;
            std::vector<double> goal;
            for (std::size_t r = 0; r < numRows; ++r)
            {
                if (rows[r].size() != numCols)
                    throw std::invalid_argument("makeGridMap: map '" + name + "' row " + std::to_string(r) + " has " +
                                                std::to_string(rows[r].size()) + " columns, expected " +
                                                std::to_string(numCols));
                const double yLow = static_cast<double>(numRows - 1u - r);
                std::size_t c = 0;
                while (c < numCols)
                {
                    const char cell = rows[r][c];
                    if (cell == '#')
                    {
                        // One box per horizontal run of occupied cells.
                        std::size_t end = c;
                        while (end < numCols && rows[r][end] == '#')
                            ++end;
                        boxes.push_back(AABox{{static_cast<double>(c), yLow}, {static_cast<double>(end), yLow + 1.0}});
                        c = end;
                        continue;
                    }
                    if (cell == 'S' || cell == 'G')
                    {
                        std::vector<double> &target = cell == 'S' ? start : goal;
                        if (!target.empty())
                            throw std::invalid_argument("makeGridMap: map '" + name + "' has a second '" +
                                                        std::string(1, cell) + "' at row " + std::to_string(r) +
                                                        ", column " + std::to_string(c));
                        target = {static_cast<double>(c) + 0.5, yLow + 0.5};
                    }
                    else if (cell != '.')
                        throw std::invalid_argument("makeGridMap: map '" + name + "' row " + std::to_string(r) +
                                                    ", column " + std::to_string(c) + ": unexpected character '" +
                                                    std::string(1, cell) + "', expected one of '#', '.', 'S', 'G'");
                    ++c;
                }
            }
            if (start.empty() || goal.empty())
                throw std::invalid_argument("makeGridMap: map '" + name + "' needs exactly one 'S' and one 'G'");

            auto world = std::make_shared<const BoxWorld>(
                std::vector<double>{0.0, 0.0},
                std::vector<double>{static_cast<double>(numCols), static_cast<double>(numRows)}, std::move(boxes));
            auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
            ob::RealVectorBounds bounds(2u);
            bounds.setLow(0.0);
            bounds.setHigh(0, static_cast<double>(numCols));
            bounds.setHigh(1, static_cast<double>(numRows));
            space->setBounds(bounds);
            // A step of about a fiftieth of a cell.
            const double resolution = 0.02 / space->getMaximumExtent();
            Problem p = assemble(name, space, std::move(world), realVectorPosition(2u), resolution, false);
            ob::ScopedState<> s(space);
            ob::ScopedState<> g(space);
            s[0] = start[0];
            s[1] = start[1];
            g[0] = goal[0];
            g[1] = goal[1];
            p.setup->setStartAndGoalStates(s, g);
            finish(p);
            return p;
        }

        Problem makeSE2BoxWorld(std::uint32_t seed)
        {
            RandomBoxOptions options;
            options.obstacleFraction = 0.25;
            auto world = unitWorld(2u, randomBoxes(2u, seed, options, {0.1, 0.1}, {0.9, 0.9}));
            auto space = std::make_shared<ob::SE2StateSpace>();
            ob::RealVectorBounds bounds(2u);
            bounds.setLow(0.0);
            bounds.setHigh(1.0);
            space->setBounds(bounds);
            Problem p = assemble("se2_boxes_seed" + std::to_string(seed), space, std::move(world), se2Position(),
                                 kRealVectorResolution, false);
            ob::ScopedState<ob::SE2StateSpace> s(space);
            ob::ScopedState<ob::SE2StateSpace> g(space);
            s->setXY(0.1, 0.1);
            s->setYaw(0.0);
            g->setXY(0.9, 0.9);
            g->setYaw(0.5 * boost::math::constants::pi<double>());
            p.setup->setStartAndGoalStates(s, g);
            finish(p);
            return p;
        }

        Problem makeSE3BoxWorld(std::uint32_t seed)
        {
            RandomBoxOptions options;
            options.obstacleFraction = 0.25;
            auto world = unitWorld(3u, randomBoxes(3u, seed, options, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}));
            auto space = std::make_shared<ob::SE3StateSpace>();
            ob::RealVectorBounds bounds(3u);
            bounds.setLow(0.0);
            bounds.setHigh(1.0);
            space->setBounds(bounds);
            Problem p = assemble("se3_boxes_seed" + std::to_string(seed), space, std::move(world), se3Position(),
                                 kRealVectorResolution, false);
            ob::ScopedState<ob::SE3StateSpace> s(space);
            ob::ScopedState<ob::SE3StateSpace> g(space);
            s->setXYZ(0.1, 0.1, 0.1);
            s->rotation().setIdentity();
            g->setXYZ(0.9, 0.9, 0.9);
            g->rotation().setAxisAngle(0.0, 0.0, 1.0, 0.5 * boost::math::constants::pi<double>());
            p.setup->setStartAndGoalStates(s, g);
            finish(p);
            return p;
        }

        Problem makeDubinsBoxWorld(std::uint32_t seed, double turningRadius)
        {
            // Fewer boxes and a wide corridor: the car needs room to turn.
            RandomBoxOptions options;
            options.numBoxes = 8u;
            options.obstacleFraction = 0.15;
            options.corridorClearance = 0.1;
            options.corridorWaypoints = 1u;
            const std::vector<double> start{0.15, 0.15};
            const std::vector<double> goal{0.85, 0.85};
            auto world = unitWorld(2u, randomBoxes(2u, seed, options, start, goal));
            auto space = std::make_shared<ob::DubinsStateSpace>(turningRadius, false);
            ob::RealVectorBounds bounds(2u);
            bounds.setLow(0.0);
            bounds.setHigh(1.0);
            space->setBounds(bounds);
            Problem p = assemble("dubins_boxes_seed" + std::to_string(seed), space, std::move(world), se2Position(),
                                 kRealVectorResolution, true);
            ob::ScopedState<ob::SE2StateSpace> s(space);
            ob::ScopedState<ob::SE2StateSpace> g(space);
            s->setXY(start[0], start[1]);
            s->setYaw(0.0);
            g->setXY(goal[0], goal[1]);
            g->setYaw(-boost::math::constants::pi<double>()); // SO(2) bounds are [-pi, pi)
            p.setup->setStartAndGoalStates(s, g);
            finish(p);
            return p;
        }
    } // namespace problems
} // namespace arcnav
