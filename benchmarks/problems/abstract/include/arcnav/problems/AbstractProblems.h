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

// Abstract OMPL planning problems shared by the planner tests and the benchmarks: axis-aligned box worlds
// in R^n, SE(2), SE(3) and Dubins spaces, a wall with a narrow gap, an empty world and a world with a
// known optimum, and a 2D occupancy grid parsed from ASCII art.
//
// Every problem comes as a ready SimpleSetup (path-length objective, validity checker, start and goal)
// plus the ground truth a test needs to re-validate a path independently of the planner:
//  - The planner's validity checker sees every obstacle inflated by `margin` (in each position axis).
//    The margin is just over half the longest segment the space's motion validator leaves unchecked, so
//    a motion that passes the planner's discrete check cannot touch a true (uninflated) obstacle.
//  - `validSegment(a, b, resolution)` checks the true obstacles along space->interpolate(a, b, t) at any
//    resolution the caller chooses, which is how a test re-validates a returned path.
#ifndef ARCNAV_PROBLEMS_ABSTRACT_PROBLEMS_
#define ARCNAV_PROBLEMS_ABSTRACT_PROBLEMS_

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

namespace arcnav
{
    namespace problems
    {
        /** \brief A closed axis-aligned box: lower[i] <= x[i] <= upper[i] in every dimension. */
        struct AABox
        {
            std::vector<double> lower;
            std::vector<double> upper;

            /** \brief Number of dimensions. */
            std::size_t dimension() const
            {
                return lower.size();
            }
            /** \brief Whether the point x (dimension() values) lies in the box grown by margin on every side. */
            bool contains(const double *x, double margin = 0.0) const;
            /** \brief Whether the segment from a to b meets the box grown by margin on every side (exact). */
            bool intersectsSegment(const double *a, const double *b, double margin = 0.0) const;
            /** \brief Volume of the box. */
            double volume() const;
        };

        /** \brief A union of boxes in a position space of fixed dimension, with position bounds. */
        class BoxWorld
        {
        public:
            BoxWorld(std::vector<double> lower, std::vector<double> upper, std::vector<AABox> boxes);

            std::size_t dimension() const
            {
                return lower_.size();
            }
            const std::vector<AABox> &boxes() const
            {
                return boxes_;
            }
            const std::vector<double> &lower() const
            {
                return lower_;
            }
            const std::vector<double> &upper() const
            {
                return upper_;
            }

            /** \brief Whether the position is outside every box grown by margin (bounds are not checked here). */
            bool isFree(const double *position, double margin = 0.0) const;
            /** \brief Whether the segment between two positions misses every box grown by margin (exact). */
            bool segmentFree(const double *a, const double *b, double margin = 0.0) const;
            /** \brief Whether the position is inside the bounds grown by tolerance. */
            bool insideBounds(const double *position, double tolerance = 0.0) const;

        private:
            std::vector<double> lower_;
            std::vector<double> upper_;
            std::vector<AABox> boxes_;
        };

        /** \brief Writes the position part of a state (the obstacles live in position space). */
        using PositionFn = std::function<void(const ompl::base::State *, double *)>;

        /** \brief A ready planning problem and the ground truth to check a planner's answer against. */
        struct Problem
        {
            /** \brief Short, unique name, e.g. "boxes_r4_seed3" (usable as a file name). */
            std::string name;
            /** \brief Space information, problem definition (start, goal, path-length objective), checker. */
            std::shared_ptr<ompl::geometric::SimpleSetup> setup;
            /** \brief The obstacles as they truly are (not inflated), in position space. */
            std::shared_ptr<const BoxWorld> world;
            /** \brief Extracts the position of a state. */
            PositionFn position;
            /** \brief Ground truth for one state in problems whose obstacles are not boxes in a position space (the
                kinematic chain, the hypercube corridor): then `world` and `position` are empty and validState() asks
                this instead. Empty for the box problems. */
            std::function<bool(const ompl::base::State *)> trueValidity;
            /** \brief How much the planner's checker inflates each box (and what the re-validation allows
                outside the bounds, for curves such as Dubins that may bulge between checked states). */
            double margin{0.0};
            /** \brief The optimal cost in the planner's (inflated) world when known analytically, NaN otherwise.
                A discretely checked motion may graze an inflated corner, so an answer can undercut it by O(margin)
                but never the optimum of the true world, trueOptimalCost. */
            double optimalCost{std::numeric_limits<double>::quiet_NaN()};
            /** \brief The optimal cost in the true world when known analytically, NaN otherwise. */
            double trueOptimalCost{std::numeric_limits<double>::quiet_NaN()};
            /** \brief Settings of one planner instance on top of the problem's own (key -> value, key -> where it
                was set, for messages), replacing those of the previous call; an empty map restores the problem's own.
                Set by problems that take such settings (a .cfg's per-planner `problem.*` keys), empty otherwise. */
            std::function<void(const std::map<std::string, std::string> &, const std::map<std::string, std::string> &)>
                configure;

            const ompl::base::SpaceInformationPtr &si() const
            {
                return setup->getSpaceInformation();
            }
            const ompl::base::ProblemDefinitionPtr &pdef() const
            {
                return setup->getProblemDefinition();
            }
            const ompl::base::StateSpacePtr &space() const
            {
                return setup->getStateSpace();
            }

            /** \brief Whether the problem carries ground truth (true obstacles) to re-validate a path with: a box
                world or a trueValidity function. Problems without it (the .cfg meshes) are checked by their own
                validity checker only (the runner's valid_at_4x_resolution). */
            bool hasGroundTruth() const
            {
                return static_cast<bool>(trueValidity) || world != nullptr;
            }
            /** \brief Ground truth for one state: inside the bounds (within margin) and outside every true box, or
                trueValidity() where the problem has it. Throws std::logic_error without ground truth. */
            bool validState(const ompl::base::State *state) const;
            /** \brief Ground truth for the motion from a to b (in that order): every state
                space->interpolate(a, b, t) at steps of at most `resolution` (state-space distance) is valid. */
            bool validSegment(const ompl::base::State *a, const ompl::base::State *b, double resolution) const;
            /** \brief validSegment() over every segment of the path, in path order. On failure, `why` (if given)
                says which state or segment failed. */
            bool validPath(const ompl::geometric::PathGeometric &path, double resolution,
                           std::string *why = nullptr) const;
            /** \brief The distance that the planner's motion validator leaves unchecked between two states. */
            double checkStep() const;
        };

        /** \brief Options of the random box worlds. */
        struct RandomBoxOptions
        {
            /** \brief Number of boxes; 0 picks a default for the dimension (12, 16, 20, ...). */
            unsigned int numBoxes{0u};
            /** \brief Sum of the box volumes as a fraction of the unit hypercube's volume (overlaps counted twice,
                so the covered fraction is a little lower). */
            double obstacleFraction{0.3};
            /** \brief Clearance (L-infinity) every box keeps from the hidden free corridor. */
            double corridorClearance{0.04};
            /** \brief Random way points of the hidden corridor between start and goal. */
            unsigned int corridorWaypoints{2u};
        };

        /** \brief Random axis-aligned boxes in the unit hypercube [0,1]^dimension. Start at 0.1 and goal at 0.9 in
            every coordinate. Reproducible: the boxes come from a std::mt19937 seeded with `seed` (OMPL's RNG is not
            used). Solvable by construction: no box comes near a hidden polyline corridor from start to goal through
            random way points. */
        Problem makeRandomBoxWorld(unsigned int dimension, std::uint32_t seed, const RandomBoxOptions &options = {});

        /** \brief A wall across the middle of dimension 0 (x0 in [0.5 - t/2, 0.5 + t/2]) with one hyper-rectangular
            hole of side gapWidth in dimensions 1..n-1, centred off the start-goal diagonal (0.3, 0.7, 0.3, ...).
            Unit hypercube, start at 0.1 and goal at 0.9 in every coordinate. */
        Problem makeWallGap(unsigned int dimension, double gapWidth = 0.1, double wallThickness = 0.05);

        /** \brief A wall across the middle of dimension 0 with no hole: start and goal are in different components,
            so no exact solution exists. */
        Problem makeClosedWall(unsigned int dimension);

        /** \brief No obstacles. Optimal cost |goal - start| = 0.8 sqrt(n) (start 0.1, goal 0.9). */
        Problem makeEmptyWorld(unsigned int dimension);

        /** \brief R^2 with one box [0.4, 1] x [0, 0.6] that reaches the right and bottom bounds, start (0.2, 0.2),
            goal (0.8, 0.8): every path goes around the box's corner c, so the optimum is |s - c| + |c - g|,
            computed analytically (for the inflated corner in optimalCost, the true corner in trueOptimalCost). */
        Problem makeCornerWorld();

        /** \brief A 2D occupancy grid parsed from ASCII rows: '#' occupied, '.' free, 'S' start, 'G' goal (both
            free). Each cell is 1 x 1; row 0 is the top; bounds [0, columns] x [0, rows]. Throws
            std::invalid_argument naming the row and column on a malformed map. */
        Problem makeGridMap(const std::vector<std::string> &rows, const std::string &name = "grid_map");

        /** \brief The built-in small ASCII map used by the tests (a few rooms and corridors). */
        const std::vector<std::string> &defaultGridMapRows();

        /** \brief SE(2) (point robot with a heading) among random boxes in the unit square (seeded as in
            makeRandomBoxWorld). Start (0.1, 0.1, 0), goal (0.9, 0.9, pi/2). */
        Problem makeSE2BoxWorld(std::uint32_t seed);

        /** \brief SE(3) (point robot with an orientation) among random boxes in the unit cube (seeded as in
            makeRandomBoxWorld). Start at 0.1 with identity rotation, goal at 0.9 rotated by pi/2 about z. */
        Problem makeSE3BoxWorld(std::uint32_t seed);

        /** \brief Dubins car (forward only, so motions are asymmetric) with turning radius `turningRadius` among
            random boxes in the unit square. Start (0.15, 0.15, 0), goal (0.85, 0.85, -pi). */
        Problem makeDubinsBoxWorld(std::uint32_t seed, double turningRadius = 0.08);

        /** \brief Length of the shortest path from a to b that passes through the point c (|a - c| + |c - b|). */
        double distanceVia(const std::vector<double> &a, const std::vector<double> &c, const std::vector<double> &b);
    } // namespace problems
} // namespace arcnav

#endif // ARCNAV_PROBLEMS_ABSTRACT_PROBLEMS_
