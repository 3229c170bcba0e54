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

// Problems in the spirit of OMPL's own demo benchmarks (demos/KinematicChainBenchmark.cpp and
// demos/HypercubeBenchmark.cpp), written for the project: a planar kinematic chain on its own state space with a
// workspace metric, threaded into a narrow horn-shaped channel, and a thin tube along edges of the unit hypercube.
// Both come as a Problem (AbstractProblems.h) whose ground truth is a trueValidity function: the obstacles as they
// are, while the planner's checker keeps a margin of just over half the motion validator's step from them.
#ifndef ARCNAV_PROBLEMS_OMPL_DEMO_PROBLEMS_
#define ARCNAV_PROBLEMS_OMPL_DEMO_PROBLEMS_

#include <array>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "arcnav/problems/AbstractProblems.h"

namespace arcnav
{
    namespace problems
    {
        /** \brief A segment in the plane, from a to b. */
        struct PlaneSegment
        {
            std::array<double, 2> a;
            std::array<double, 2> b;
        };

        /** \brief Shortest distance between two segments in the plane (0 when they meet). */
        double segmentDistance(const PlaneSegment &s, const PlaneSegment &t);

        /** \brief The joint angles of a planar chain of N links of length 1/N whose base is fixed at the origin.
            State i is the angle of link i relative to link i - 1 (link 0: relative to the x axis), wrapped into
            [-pi, pi). A workspace metric: the distance between two configurations is the sum over the N joints (the
            ends of the links) of how far each would move if every link before it turned on its own from one
            direction to the other (the sum of those links' chords |u_i - u'_i| / N), an upper bound of the sum of
            the joints' Euclidean distances in the plane (OMPL's KinematicChainSpace demo), equal when the links turn
            alike. Interpolation turns every link's direction in the plane the short way round at a constant rate, so
            that the distance to the target falls strictly along a motion: with the demo's joint-by-joint
            interpolation and its metric, a step could move away from its target, and RRTConnect's connect loop then
            added the same state forever (seen on 20 links, far past the time limit). */
        class KinematicChainSpace : public ompl::base::RealVectorStateSpace
        {
        public:
            /** \brief A chain of `links` links (at least 2), each 1 / links long. */
            explicit KinematicChainSpace(unsigned int links);

            /** \brief Length of one link. */
            double linkLength() const
            {
                return linkLength_;
            }
            /** \brief The N + 1 joint positions (base first, tip last) of a configuration, as x, y pairs. */
            void jointPositions(const ompl::base::State *state, std::vector<std::array<double, 2>> &out) const;

            double distance(const ompl::base::State *a, const ompl::base::State *b) const override;
            double getMaximumExtent() const override;
            void enforceBounds(ompl::base::State *state) const override;
            bool satisfiesBounds(const ompl::base::State *state) const override;
            void interpolate(const ompl::base::State *from, const ompl::base::State *to, double t,
                             ompl::base::State *state) const override;

        private:
            double linkLength_;
        };

        /** \brief Options of the kinematic chain problem. */
        struct KinematicChainOptions
        {
            /** \brief Number of links (at least 2); the chain is 1 long. */
            unsigned int links{10u};
            /** \brief Distance from the folded goal chain to each wall of its channel; <= 0 picks log(N) / N (the
                half-width of OMPL's demo horn). */
            double gap{0.0};
            /** \brief Segments of each wall, 1 to N - 1, from the end of the first link on (N - 1: the whole folded
                chain but its first link is in the channel); 0 picks N - 1. */
            unsigned int wallSegments{0u};
        };

        /** \brief A planar chain of N links (base at the origin, 1 long) and a narrow channel shaped like the horn of
            OMPL's KinematicChainBenchmark, built for this project: the goal is the chain folded into an arc (first
            link along +x, every other joint turned by pi / N), the channel's two walls are the chain's parallel
            offsets at +-gap, from the end of the first link on, `wallSegments` segments each; the start is the chain
            stretched straight out to the left (first angle pi - 0.001, the others 0), outside the channel. A state is
            valid (ground truth) when no link meets a wall and no two non-adjacent links meet; the planner's checker
            wants every link at least the margin from every wall and non-adjacent links twice the margin apart, the
            margin being just over half the motion validator's step in the workspace metric (which bounds how far
            any point of the chain moves between two checked states). Start and goal are checked valid (throws
            std::invalid_argument otherwise, e.g. for a gap not wider than the margin). */
        Problem makeKinematicChain(const KinematicChainOptions &options);

        /** \brief The walls of makeKinematicChain()'s channel (for tests and pictures). */
        std::vector<PlaneSegment> kinematicChainWalls(const KinematicChainOptions &options);

        /** \brief R^n (n >= 2) in the unit hypercube, the free space a tube of half-width `width` (0 < width < 0.5)
            along a chain of n edges from the origin corner to the opposite one, after OMPL's HypercubeBenchmark:
            x is free when, for some k, every coordinate before k is >= 1 - width and every coordinate after k is
            <= width (coordinate k anywhere in [0, 1]). Start at the origin, goal at (1, ..., 1). The planner's
            checker shrinks the tube by the margin (just over half the motion validator's step; checking resolution
            0.001 of the diagonal, as in the demo); the ground truth is the tube itself. Throws
            std::invalid_argument for a width outside (margin, 0.5). */
        Problem makeHypercubeCorridor(unsigned int dimension, double width = 0.1);

        /** \brief Whether x (n values) lies in the hypercube corridor of half-width `width` (bounds not checked). */
        bool inHypercubeCorridor(const double *x, unsigned int dimension, double width);
    } // namespace problems
} // namespace arcnav

#endif // ARCNAV_PROBLEMS_OMPL_DEMO_PROBLEMS_
