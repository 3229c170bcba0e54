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

#include "arcnav/problems/OmplDemoProblems.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include <boost/math/constants/constants.hpp>

#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/informed/RejectionInfSampler.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace problems
    {
        namespace
        {
            constexpr double kPi = boost::math::constants::pi<double>();
            constexpr double kTwoPi = 2.0 * kPi;

            // Fraction of the maximum extent (N + 1 in the chain's metric) between the states a motion check looks at.
            // A step of the metric moves no point of the chain farther than the step (to first order: a point of a
            // link moves at most as far as the farther of the link's ends, a joint at most the sum of the chords of
            // the links before it, and the metric adds up those sums over all the joints).
            constexpr double kChainResolution = 0.002;

            double wrapAngle(double v)
            {
                v = std::fmod(v + kPi, kTwoPi);
                if (v < 0.0)
                    v += kTwoPi;
                return v - kPi;
            }

            double pointSegmentDistance(const std::array<double, 2> &p, const PlaneSegment &s)
            {
                const double dx = s.b[0] - s.a[0];
                const double dy = s.b[1] - s.a[1];
                const double len2 = dx * dx + dy * dy;
                double t = len2 > 0.0 ? ((p[0] - s.a[0]) * dx + (p[1] - s.a[1]) * dy) / len2 : 0.0;
                t = std::clamp(t, 0.0, 1.0);
                const double ex = s.a[0] + t * dx - p[0];
                const double ey = s.a[1] + t * dy - p[1];
                return std::sqrt(ex * ex + ey * ey);
            }

            double cross(const std::array<double, 2> &o, const std::array<double, 2> &a, const std::array<double, 2> &b)
            {
                return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
            }

            // Links and walls in the plane; `linkMargin` and `selfMargin` are the clearances a valid state keeps
            // (0 for the ground truth: nothing may meet).
            class ChainChecker : public ob::StateValidityChecker
            {
            public:
                ChainChecker(const ob::SpaceInformationPtr &si, std::vector<PlaneSegment> walls, double wallMargin,
                             double selfMargin)
                    : ob::StateValidityChecker(si), walls_(std::move(walls)), wallMargin_(wallMargin),
                      selfMargin_(selfMargin)
                {
                }

                bool isValid(const ob::State *state) const override
                {
                    return si_->satisfiesBounds(state) && free(state);
                }

                bool free(const ob::State *state) const
                {
                    thread_local std::vector<std::array<double, 2>> joints;
                    si_->getStateSpace()->as<KinematicChainSpace>()->jointPositions(state, joints);
                    const std::size_t links = joints.size() - 1u;
                    for (std::size_t i = 0; i < links; ++i)
                    {
                        const PlaneSegment link{joints[i], joints[i + 1u]};
                        for (const auto &wall : walls_)
                            if (tooClose(link, wall, wallMargin_))
                                return false;
                        for (std::size_t j = i + 2u; j < links; ++j)
                            if (tooClose(link, PlaneSegment{joints[j], joints[j + 1u]}, selfMargin_))
                                return false;
                    }
                    return true;
                }

            private:
                // Bounding boxes first: most pairs are far apart.
                static bool tooClose(const PlaneSegment &s, const PlaneSegment &t, double margin)
                {
                    for (int k = 0; k < 2; ++k)
                    {
                        if (std::min(s.a[k], s.b[k]) - margin > std::max(t.a[k], t.b[k]) ||
                            std::min(t.a[k], t.b[k]) - margin > std::max(s.a[k], s.b[k]))
                            return false;
                    }
                    const double d = segmentDistance(s, t);
                    return margin > 0.0 ? d < margin : d <= 0.0;
                }

                std::vector<PlaneSegment> walls_;
                double wallMargin_;
                double selfMargin_;
            };

            // The objective's direct informed sampler assumes a Euclidean R^n; the chain's metric is not, so its
            // informed set is sampled by rejection (exact for any metric).
            class ChainPathLength : public ob::PathLengthOptimizationObjective
            {
            public:
                using ob::PathLengthOptimizationObjective::PathLengthOptimizationObjective;

                ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr &probDefn,
                                                                 unsigned int maxNumberCalls) const override
                {
                    return std::make_shared<ob::RejectionInfSampler>(probDefn, maxNumberCalls);
                }
            };

            unsigned int wallSegmentsOf(const KinematicChainOptions &o)
            {
                return o.wallSegments == 0u ? o.links - 1u : o.wallSegments;
            }

            double gapOf(const KinematicChainOptions &o)
            {
                return o.gap > 0.0 ? o.gap : std::log(static_cast<double>(o.links)) / o.links;
            }

            void checkOptions(const KinematicChainOptions &o)
            {
                if (o.links < 2u)
                    throw std::invalid_argument("kinematic chain: links must be at least 2, got " +
                                                std::to_string(o.links));
                if (wallSegmentsOf(o) > o.links - 1u)
                    throw std::invalid_argument(
                        "kinematic chain: wall_segments must be in [1, links - 1 = " + std::to_string(o.links - 1u) +
                        "], got " + std::to_string(o.wallSegments));
                if (!std::isfinite(o.gap))
                    throw std::invalid_argument("kinematic chain: gap must be a finite number");
            }

            // The folded goal: first link along +x, every other joint turned by pi / N.
            std::vector<double> foldedAngles(unsigned int links)
            {
                std::vector<double> q(links, kPi / links);
                q[0] = 0.0;
                return q;
            }
        } // namespace

        double segmentDistance(const PlaneSegment &s, const PlaneSegment &t)
        {
            const double d1 = cross(s.a, s.b, t.a);
            const double d2 = cross(s.a, s.b, t.b);
            const double d3 = cross(t.a, t.b, s.a);
            const double d4 = cross(t.a, t.b, s.b);
            if (((d1 > 0.0 && d2 < 0.0) || (d1 < 0.0 && d2 > 0.0)) &&
                ((d3 > 0.0 && d4 < 0.0) || (d3 < 0.0 && d4 > 0.0)))
                return 0.0; // proper crossing
            return std::min({pointSegmentDistance(s.a, t), pointSegmentDistance(s.b, t), pointSegmentDistance(t.a, s),
                             pointSegmentDistance(t.b, s)});
        }

        KinematicChainSpace::KinematicChainSpace(unsigned int links)
            : ob::RealVectorStateSpace(links), linkLength_(1.0 / static_cast<double>(links))
        {
            if (links < 2u)
                throw std::invalid_argument("KinematicChainSpace: at least 2 links, got " + std::to_string(links));
            setName("KinematicChain" + std::to_string(links));
            setBounds(-kPi, kPi);
        }

        void KinematicChainSpace::jointPositions(const ob::State *state, std::vector<std::array<double, 2>> &out) const
        {
            const double *q = state->as<StateType>()->values;
            out.resize(dimension_ + 1u);
            out[0] = {0.0, 0.0};
            double theta = 0.0;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                theta += q[i];
                out[i + 1u] = {out[i][0] + linkLength_ * std::cos(theta), out[i][1] + linkLength_ * std::sin(theta)};
            }
        }

        double KinematicChainSpace::distance(const ob::State *a, const ob::State *b) const
        {
            // Link i (0-based) carries the N - i joints beyond it; turned on its own from direction A to B it moves
            // each of them by the chord |u(A) - u(B)| = 2 |sin((A - B) / 2)| link lengths.
            const double *qa = a->as<StateType>()->values;
            const double *qb = b->as<StateType>()->values;
            double ta = 0.0;
            double tb = 0.0;
            double sum = 0.0;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                ta += qa[i];
                tb += qb[i];
                sum += (dimension_ - i) * std::abs(std::sin(0.5 * (ta - tb)));
            }
            return 2.0 * linkLength_ * sum;
        }

        double KinematicChainSpace::getMaximumExtent() const
        {
            // Joint i (1-based) lies within i link lengths of the base, so two configurations put it at most 2 i
            // link lengths apart: the sum is N (N + 1) link lengths = N + 1.
            return linkLength_ * dimension_ * (dimension_ + 1.0);
        }

        void KinematicChainSpace::enforceBounds(ob::State *state) const
        {
            double *q = state->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
                q[i] = wrapAngle(q[i]);
        }

        bool KinematicChainSpace::satisfiesBounds(const ob::State *state) const
        {
            const double *q = state->as<StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
                if (!(q[i] >= -kPi - 1e-12 && q[i] <= kPi + 1e-12))
                    return false;
            return true;
        }

        void KinematicChainSpace::interpolate(const ob::State *from, const ob::State *to, double t,
                                              ob::State *state) const
        {
            // Every link turns its direction in the plane the short way round, at a constant rate; the joint angles
            // follow. So the distance to `to` falls strictly with t (each link's chord does), which the planners'
            // steering relies on (RRTConnect's connect loop never ends where a step can move away from its target).
            const double *a = from->as<StateType>()->values;
            const double *b = to->as<StateType>()->values;
            double *out = state->as<StateType>()->values;
            double ta = 0.0;
            double tb = 0.0;
            double previous = 0.0;
            for (unsigned int i = 0; i < dimension_; ++i)
            {
                ta += a[i];
                tb += b[i];
                const double direction = ta + t * wrapAngle(tb - ta);
                out[i] = i == 0u ? wrapAngle(direction) : wrapAngle(direction - previous);
                previous = direction;
            }
        }

        std::vector<PlaneSegment> kinematicChainWalls(const KinematicChainOptions &options)
        {
            checkOptions(options);
            const unsigned int n = options.links;
            const double l = 1.0 / n;
            const double gap = gapOf(options);
            // The folded chain's joints P_1..P_N and the direction of each link (link k leaves P_k at k pi / N).
            std::vector<std::array<double, 2>> p(n + 1u);
            p[0] = {0.0, 0.0};
            for (unsigned int k = 0; k < n; ++k)
            {
                const double theta = k * kPi / n;
                p[k + 1u] = {p[k][0] + l * std::cos(theta), p[k][1] + l * std::sin(theta)};
            }
            // Parallel offsets of the polyline P_1..P_N: at a joint along the bisector of its two links (at P_1,
            // links 0 and 1), stretched by 1 / cos(half the turn), so every wall segment runs at exactly `gap` from
            // its link and the walls' mouth at `gap` from the first link.
            const double halfTurn = 0.5 * kPi / n;
            auto offset = [&](unsigned int k, double side) -> std::array<double, 2>
            {
                double angle = 0.0;
                double stretch = 1.0;
                if (k == n)
                    angle = (n - 1u) * kPi / n;
                else
                {
                    angle = (k - 0.5) * kPi / n; // between links k - 1 and k
                    stretch = 1.0 / std::cos(halfTurn);
                }
                return {p[k][0] - side * gap * stretch * std::sin(angle),
                        p[k][1] + side * gap * stretch * std::cos(angle)};
            };
            std::vector<PlaneSegment> walls;
            const unsigned int segments = wallSegmentsOf(options);
            for (double side : {1.0, -1.0})
                for (unsigned int k = 1u; k <= segments; ++k)
                    walls.push_back(PlaneSegment{offset(k, side), offset(k + 1u, side)});
            return walls;
        }

        Problem makeKinematicChain(const KinematicChainOptions &options)
        {
            checkOptions(options);
            const unsigned int n = options.links;
            auto space = std::make_shared<KinematicChainSpace>(n);
            Problem p;
            std::ostringstream name;
            name << "kinematic_chain_" << n;
            p.name = name.str();
            p.setup = std::make_shared<og::SimpleSetup>(space);
            const ob::SpaceInformationPtr &si = p.setup->getSpaceInformation();
            si->setStateValidityCheckingResolution(kChainResolution);
            p.margin = 0.51 * kChainResolution * space->getMaximumExtent();
            const double gap = gapOf(options);
            if (!(gap > p.margin))
                throw std::invalid_argument("kinematic chain: gap " + std::to_string(gap) +
                                            " must be wider than the checker's margin " + std::to_string(p.margin));
            std::vector<PlaneSegment> walls = kinematicChainWalls(options);
            si->setStateValidityChecker(std::make_shared<ChainChecker>(si, walls, p.margin, 2.0 * p.margin));
            auto truth = std::make_shared<ChainChecker>(si, walls, 0.0, 0.0);
            p.trueValidity = [truth, space](const ob::State *state)
            {
                // Bounds: joint angles wrap, so any angle in [-pi, pi] is a configuration.
                return space->satisfiesBounds(state) && truth->free(state);
            };
            p.setup->setOptimizationObjective(std::make_shared<ChainPathLength>(si));

            ob::ScopedState<> start(space);
            ob::ScopedState<> goal(space);
            const std::vector<double> folded = foldedAngles(n);
            for (unsigned int i = 0; i < n; ++i)
            {
                start[i] = i == 0u ? kPi - 0.001 : 0.0;
                goal[i] = folded[i];
            }
            p.setup->setStartAndGoalStates(start, goal);
            si->setup();
            if (!si->isValid(start.get()))
                throw std::invalid_argument("kinematic chain: the stretched start is in collision");
            if (!si->isValid(goal.get()))
                throw std::invalid_argument("kinematic chain: the folded goal is in collision (gap " +
                                            std::to_string(gap) + ")");
            return p;
        }
    } // namespace problems
} // namespace arcnav
