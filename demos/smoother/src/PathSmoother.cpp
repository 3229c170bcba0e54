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

#include "arcnav/smoother/PathSmoother.h"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>

namespace arcnav::smoother
{
    namespace
    {
        using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;

        // Larger resampled paths than this are a configuration error (max_step far too small for the path).
        constexpr std::size_t kMaxResampledPoints = 1000000;
        // Step halvings tried when a relinearised solution raises the true (non-linear) cost.
        constexpr int kMaxStepHalvings = 6;
        // Smooth-and-check rounds, each re-smoothing with the previous rounds' reverted stretches pinned.
        constexpr int kMaxResmoothRounds = 4;

        void log(const std::string &message)
        {
            std::cerr << "[arcnav_smoother] " << message << '\n';
        }

        void requireNonNegative(const char *field, double value)
        {
            if (!std::isfinite(value) || value < 0.0)
            {
                std::ostringstream out;
                out << "SmootherOptions." << field << " must be a finite number >= 0, got " << value;
                throw std::invalid_argument(out.str());
            }
        }

        /** Sum of squared turning angles at the interior points; zero-length segments are skipped. */
        double turningCost(const Polyline3 &path)
        {
            double sum = 0.0;
            std::optional<Eigen::Vector3d> previous;
            for (std::size_t i = 1; i < path.size(); ++i)
            {
                const Eigen::Vector3d step = path[i] - path[i - 1];
                if (step.norm() <= 1e-12)
                {
                    continue;
                }
                if (previous)
                {
                    const double cosine = std::clamp(previous->normalized().dot(step.normalized()), -1.0, 1.0);
                    const double angle = std::acos(cosine);
                    sum += angle * angle;
                }
                previous = step;
            }
            return sum;
        }

        /** The path without consecutive repeated points. */
        Polyline3 withoutDuplicates(const Polyline3 &path)
        {
            Polyline3 out;
            out.reserve(path.size());
            for (const auto &point : path)
            {
                if (out.empty() || (point - out.back()).norm() > 1e-12)
                {
                    out.push_back(point);
                }
            }
            // Keep the goal exactly as given even if it repeated a point within the tolerance.
            if (!path.empty())
            {
                out.back() = path.back();
            }
            return out;
        }

        /** Points inserted along each segment so that no segment is longer than maxStep (0 = unchanged). */
        Polyline3 resampled(const Polyline3 &path, double maxStep)
        {
            if (maxStep <= 0.0 || path.size() < 2)
            {
                return path;
            }
            Polyline3 out;
            out.push_back(path.front());
            for (std::size_t i = 1; i < path.size(); ++i)
            {
                const Eigen::Vector3d from = path[i - 1];
                const double pieces = std::ceil((path[i] - from).norm() / maxStep);
                if (pieces + static_cast<double>(out.size()) > static_cast<double>(kMaxResampledPoints))
                {
                    std::ostringstream message;
                    message << "SmootherOptions.max_step = " << maxStep << " would resample the path to more than "
                            << kMaxResampledPoints << " points";
                    throw std::invalid_argument(message.str());
                }
                const auto count = static_cast<std::size_t>(std::max(1.0, pieces));
                for (std::size_t k = 1; k < count; ++k)
                {
                    out.push_back(from + (path[i] - from) * (static_cast<double>(k) / static_cast<double>(count)));
                }
                out.push_back(path[i]);
            }
            return out;
        }

        /** One obstacle sample: distance and unit-ish gradient at a point, if the distance function gave finite ones.
         */
        struct ObstacleSample
        {
            double distance;
            Eigen::Vector3d gradient;
        };

        /**
         * The least-squares problem over the points of a path that are not pinned (the endpoints always are).
         *
         *     ws^2 sum_i |p[i-1] - 2 p[i] + p[i+1]|^2 + wa^2 sum_i |p[i] - q[i]|^2
         *   + wo^2 sum_{d(p[i]) < c} (c - d(p[i]))^2
         *
         * The first two terms are linear; the obstacle term is linearised at the current points (Gauss-Newton):
         * residual wo (c - d(p)) with Jacobian -wo grad d(p).
         */
        class Problem
        {
        public:
            /** \e pinned marks the points that stay at the anchor (at least the endpoints). */
            Problem(const SmootherOptions &options, const Polyline3 &anchor, const DistanceFunction &distance, int dims,
                    const std::vector<bool> &pinned)
                : options_(options), anchor_(anchor), distance_(distance), dims_(dims), slot_(anchor.size(), -1)
            {
                for (std::size_t i = 0; i < anchor.size(); ++i)
                {
                    if (!pinned[i])
                    {
                        slot_[i] = free_++;
                    }
                }
            }

            int unknowns() const
            {
                return free_ * dims_;
            }

            std::optional<ObstacleSample> sample(const Eigen::Vector3d &point) const
            {
                if (!distance_ || options_.obstacle_weight <= 0.0)
                {
                    return std::nullopt;
                }
                Eigen::Vector3d gradient = Eigen::Vector3d::Zero();
                const double d = distance_(point, &gradient);
                if (!std::isfinite(d) || !gradient.allFinite())
                {
                    return std::nullopt;
                }
                if (dims_ == 2)
                {
                    gradient.z() = 0.0; // a ground path stays at its height
                }
                return ObstacleSample{d, gradient};
            }

            /** The true (non-linearised) cost of a path with the anchor's endpoints. */
            double cost(const Polyline3 &path) const
            {
                const double ws2 = options_.smoothness_weight * options_.smoothness_weight;
                const double wa2 = options_.anchor_weight * options_.anchor_weight;
                const double wo2 = options_.obstacle_weight * options_.obstacle_weight;
                double sum = 0.0;
                for (std::size_t i = 1; i + 1 < path.size(); ++i)
                {
                    sum += ws2 * (path[i - 1] - 2.0 * path[i] + path[i + 1]).squaredNorm();
                    sum += wa2 * (path[i] - anchor_[i]).squaredNorm();
                    if (const auto s = sample(path[i]); s && s->distance < options_.clearance_target)
                    {
                        const double gap = options_.clearance_target - s->distance;
                        sum += wo2 * gap * gap;
                    }
                }
                return sum;
            }

            /**
             * Solves the problem linearised at \e current with CHOLMOD; returns the new points, or nothing (with the
             * reason logged) if the factorisation or the solve fails.
             */
            std::optional<Polyline3> solveLinearised(const Polyline3 &current) const
            {
                const double ws = options_.smoothness_weight;
                const double wa = options_.anchor_weight;
                const double wo = options_.obstacle_weight;
                const int n = static_cast<int>(current.size());

                std::vector<Eigen::Triplet<double>> triplets;
                std::vector<double> rhs;
                triplets.reserve(static_cast<std::size_t>(unknowns()) * 6);
                int row = 0;
                auto index = [this](int point, int axis)
                { return slot_[static_cast<std::size_t>(point)] * dims_ + axis; };
                auto isUnknown = [this](int point) { return slot_[static_cast<std::size_t>(point)] >= 0; };
                if (unknowns() == 0)
                {
                    return current;
                }

                // Smoothness: one row per interior point and axis; pinned points move to the right-hand side.
                if (ws > 0.0)
                {
                    for (int i = 1; i < n - 1; ++i)
                    {
                        if (!isUnknown(i - 1) && !isUnknown(i) && !isUnknown(i + 1))
                        {
                            continue;
                        }
                        for (int axis = 0; axis < dims_; ++axis)
                        {
                            double b = 0.0;
                            const int points[3] = {i - 1, i, i + 1};
                            const double coefficients[3] = {1.0, -2.0, 1.0};
                            for (int k = 0; k < 3; ++k)
                            {
                                if (isUnknown(points[k]))
                                {
                                    triplets.emplace_back(row, index(points[k], axis), ws * coefficients[k]);
                                }
                                else
                                {
                                    b -= ws * coefficients[k] * current[static_cast<std::size_t>(points[k])][axis];
                                }
                            }
                            rhs.push_back(b);
                            ++row;
                        }
                    }
                }
                // Anchor: wa (p - q).
                if (wa > 0.0)
                {
                    for (int i = 1; i < n - 1; ++i)
                    {
                        for (int axis = 0; axis < dims_ && isUnknown(i); ++axis)
                        {
                            triplets.emplace_back(row, index(i, axis), wa);
                            rhs.push_back(wa * anchor_[static_cast<std::size_t>(i)][axis]);
                            ++row;
                        }
                    }
                }
                // Obstacles: wo (c - d(p0) - g.(p - p0)) linearised at p0; as a row, wo g.p = wo (g.p0 + c - d(p0)).
                for (int i = 1; i < n - 1; ++i)
                {
                    const Eigen::Vector3d &p0 = current[static_cast<std::size_t>(i)];
                    const auto s = isUnknown(i) ? sample(p0) : std::nullopt;
                    if (!s || s->distance >= options_.clearance_target || s->gradient.squaredNorm() <= 1e-18)
                    {
                        continue;
                    }
                    for (int axis = 0; axis < dims_; ++axis)
                    {
                        triplets.emplace_back(row, index(i, axis), wo * s->gradient[axis]);
                    }
                    rhs.push_back(wo * (s->gradient.dot(p0) + options_.clearance_target - s->distance));
                    ++row;
                }

                SparseMatrix jacobian(row, unknowns());
                jacobian.setFromTriplets(triplets.begin(), triplets.end());
                const Eigen::Map<const Eigen::VectorXd> b(rhs.data(), static_cast<Eigen::Index>(rhs.size()));
                const SparseMatrix normal =
                    SparseMatrix(jacobian.transpose() * jacobian).triangularView<Eigen::Lower>();
                const Eigen::VectorXd jtb = jacobian.transpose() * b;

                Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> cholesky;
                cholesky.compute(normal);
                if (cholesky.info() != Eigen::Success)
                {
                    log("CHOLMOD could not factorise the normal equations (" + std::to_string(unknowns()) +
                        " unknowns); returning the planner's path unchanged");
                    return std::nullopt;
                }
                const Eigen::VectorXd x = cholesky.solve(jtb);
                if (cholesky.info() != Eigen::Success || !x.allFinite())
                {
                    log("CHOLMOD solve failed or gave non-finite points; returning the planner's path unchanged");
                    return std::nullopt;
                }

                Polyline3 next = current;
                for (int i = 1; i < n - 1; ++i)
                {
                    for (int axis = 0; axis < dims_ && isUnknown(i); ++axis)
                    {
                        next[static_cast<std::size_t>(i)][axis] = x[index(i, axis)];
                    }
                }
                return next;
            }

        private:
            const SmootherOptions &options_;
            const Polyline3 &anchor_;
            const DistanceFunction &distance_;
            int dims_;
            std::vector<int> slot_; ///< index of each point among the unknowns, -1 when pinned
            int free_{0};
        };

        /** Gauss-Newton with step halving on the true cost; nothing if CHOLMOD failed. */
        std::optional<Polyline3> optimise(const SmootherOptions &options, const Polyline3 &anchor,
                                          const std::vector<bool> &pinned, const DistanceFunction &distance)
        {
            const bool ground =
                std::all_of(anchor.begin(), anchor.end(),
                            [&](const Eigen::Vector3d &p) { return std::abs(p.z() - anchor.front().z()) <= 1e-9; });
            const Problem problem(options, anchor, distance, ground ? 2 : 3, pinned);

            Polyline3 current = anchor;
            double currentCost = problem.cost(current);
            for (int iteration = 0; iteration < options.iterations; ++iteration)
            {
                const auto proposal = problem.solveLinearised(current);
                if (!proposal)
                {
                    return std::nullopt;
                }
                // The linear terms are exact; only the obstacle term's linearisation can overshoot. Halve towards
                // the current points until the true cost does not rise.
                Polyline3 candidate = *proposal;
                double candidateCost = problem.cost(candidate);
                for (int halving = 0; halving < kMaxStepHalvings && candidateCost > currentCost; ++halving)
                {
                    for (std::size_t i = 1; i + 1 < candidate.size(); ++i)
                    {
                        candidate[i] = 0.5 * (candidate[i] + current[i]);
                    }
                    candidateCost = problem.cost(candidate);
                }
                if (candidateCost > currentCost)
                {
                    break; // no descent along this direction; keep the best so far
                }
                const double improvement = currentCost - candidateCost;
                current = std::move(candidate);
                currentCost = candidateCost;
                if (improvement <= 1e-12 * std::max(1.0, currentCost))
                {
                    break;
                }
            }
            return current;
        }

        /**
         * Builds the output from the smoothed points where \e useSmoothed says so and the anchor's elsewhere, and
         * reverts every maximal run of invalid segments to the anchor's points, re-checking the new joins until every
         * segment touching a smoothed point passes (each round reverts at least one point, so at most N rounds).
         * Segments between two anchor points are not checked: they are the planner's own. Returns the reverted points.
         */
        std::vector<bool> revertInvalidStretches(const Polyline3 &anchor, const Polyline3 &smoothed,
                                                 std::vector<bool> useSmoothed, const SegmentValidator &segmentValid,
                                                 Polyline3 &output)
        {
            const std::size_t n = anchor.size();
            std::vector<bool> reverted(n, false);
            output.assign(n, Eigen::Vector3d::Zero());
            bool changed = true;
            while (changed)
            {
                changed = false;
                for (std::size_t i = 0; i < n; ++i)
                {
                    output[i] = useSmoothed[i] ? smoothed[i] : anchor[i];
                }
                std::vector<bool> segmentInvalid(n - 1, false);
                for (std::size_t i = 0; i + 1 < n; ++i)
                {
                    segmentInvalid[i] =
                        (useSmoothed[i] || useSmoothed[i + 1]) && !segmentValid(output[i], output[i + 1]);
                }
                for (std::size_t i = 0; i + 1 < n; ++i)
                {
                    if (!segmentInvalid[i])
                    {
                        continue;
                    }
                    for (const std::size_t point : {i, i + 1})
                    {
                        if (useSmoothed[point])
                        {
                            useSmoothed[point] = false;
                            reverted[point] = true;
                            changed = true;
                        }
                    }
                }
            }
            return reverted;
        }

        /** Counts the maximal runs of true entries. */
        std::size_t countRuns(const std::vector<bool> &flags)
        {
            std::size_t runs = 0;
            for (std::size_t i = 0; i < flags.size(); ++i)
            {
                if (flags[i] && (i == 0 || !flags[i - 1]))
                {
                    ++runs;
                }
            }
            return runs;
        }
    } // namespace

    PathSmoother::PathSmoother(SmootherOptions options) : options_(options)
    {
        requireNonNegative("smoothness_weight", options_.smoothness_weight);
        requireNonNegative("obstacle_weight", options_.obstacle_weight);
        requireNonNegative("anchor_weight", options_.anchor_weight);
        requireNonNegative("clearance_target", options_.clearance_target);
        requireNonNegative("max_step", options_.max_step);
        if (options_.smoothness_weight <= 0.0 && options_.anchor_weight <= 0.0)
        {
            throw std::invalid_argument(
                "SmootherOptions.smoothness_weight and SmootherOptions.anchor_weight are both 0; "
                "at least one must be > 0 for the least-squares problem to be well posed");
        }
        if (options_.iterations < 1)
        {
            throw std::invalid_argument("SmootherOptions.iterations must be >= 1, got " +
                                        std::to_string(options_.iterations));
        }
    }

    SmoothResult PathSmoother::smooth(const Polyline3 &path, const DistanceFunction &distance,
                                      const SegmentValidator &segmentValid) const
    {
        if (!segmentValid)
        {
            throw std::invalid_argument("PathSmoother::smooth: segmentValid is empty; the exact checker is required");
        }
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            if (!path[i].allFinite())
            {
                throw std::invalid_argument("PathSmoother::smooth: path point " + std::to_string(i) + " is not finite");
            }
        }

        SmoothResult result;
        result.curvature_before = turningCost(path);
        result.path = path;
        std::vector<bool> inputSegmentValid(path.size() > 1 ? path.size() - 1 : 0);
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            inputSegmentValid[i] = segmentValid(path[i], path[i + 1]);
            result.input_invalid_segments += inputSegmentValid[i] ? 0 : 1;
        }

        const Polyline3 anchor = resampled(withoutDuplicates(path), options_.max_step);
        if (anchor.size() < 3)
        {
            // Nothing to move: no interior point once repeated points are dropped.
            result.curvature_after = result.curvature_before;
            if (result.input_invalid_segments > 0)
            {
                log("the input path has " + std::to_string(result.input_invalid_segments) +
                    " invalid segment(s); returned unchanged");
            }
            return result;
        }

        // The input is invalid where the checker rejects one of its segments: keep it exactly as given there,
        // never "fix" it silently. Endpoints are always pinned.
        const std::size_t n = anchor.size();
        std::vector<bool> pinned(n, false);
        pinned.front() = pinned.back() = true;
        std::size_t anchorInvalid = 0;
        // Same size means no repeated point dropped and none inserted: the anchor is the input, already checked.
        const bool anchorIsInput = n == path.size();
        for (std::size_t i = 0; i + 1 < n; ++i)
        {
            if (!(anchorIsInput ? inputSegmentValid[i] : segmentValid(anchor[i], anchor[i + 1])))
            {
                pinned[i] = pinned[i + 1] = true;
                ++anchorInvalid;
            }
        }

        // Smooth, then revert the invalid stretches; while that reverted anything, smooth again with the reverted
        // points pinned so that the smoothed parts join them without a kink, and check again. Every round ends with
        // a path whose every segment touching a smoothed point passed the checker.
        std::vector<bool> reverted(n, false);
        Polyline3 output;
        for (int round = 0; round < kMaxResmoothRounds; ++round)
        {
            const auto smoothed = optimise(options_, anchor, pinned, distance);
            if (!smoothed)
            {
                result.curvature_after = result.curvature_before;
                return result;
            }
            std::vector<bool> useSmoothed(n);
            for (std::size_t i = 0; i < n; ++i)
            {
                useSmoothed[i] = !pinned[i];
            }
            const std::vector<bool> newlyReverted =
                revertInvalidStretches(anchor, *smoothed, useSmoothed, segmentValid, output);
            if (std::none_of(newlyReverted.begin(), newlyReverted.end(), [](bool b) { return b; }))
            {
                break;
            }
            for (std::size_t i = 0; i < n; ++i)
            {
                if (newlyReverted[i])
                {
                    reverted[i] = pinned[i] = true;
                }
            }
        }

        result.path = std::move(output);
        result.stretches_reverted = countRuns(reverted);
        result.curvature_after = turningCost(result.path);
        if (anchorInvalid > 0 || result.input_invalid_segments > 0)
        {
            log("the input path has " + std::to_string(std::max(anchorInvalid, result.input_invalid_segments)) +
                " invalid segment(s); kept unchanged there, the result is NOT valid");
        }
        return result;
    }

    PathShape measureShape(const Polyline3 &path, double step)
    {
        if (!(step > 0.0) || !std::isfinite(step))
        {
            throw std::invalid_argument("measureShape: step must be a finite number > 0 [m], got " +
                                        std::to_string(step));
        }
        PathShape shape;
        // Points every `step` of arc length (the last one at the end).
        Polyline3 points;
        double carried = 0.0; // arc length since the last emitted point
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            const Eigen::Vector3d a = path[i], b = path[i + 1];
            const double l = (b - a).norm();
            if (points.empty())
                points.push_back(a);
            shape.length += l;
            double s = step - carried;
            while (s <= l + 1e-12)
            {
                points.push_back(a + (b - a) * (s / l));
                s += step;
            }
            carried = l - (s - step);
        }
        if (points.empty() || (path.size() > 1 && (points.back() - path.back()).norm() > 1e-9))
            points.push_back(path.empty() ? Eigen::Vector3d::Zero() : path.back());
        for (std::size_t i = 1; i + 1 < points.size(); ++i)
        {
            const Eigen::Vector3d u = points[i] - points[i - 1], v = points[i + 1] - points[i];
            if (u.norm() < 1e-9 || v.norm() < 1e-9)
                continue;
            const double angle = std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
            shape.total_turning += angle;
            shape.max_curvature = std::max(shape.max_curvature, angle / step);
            shape.squared_curvature += angle * angle / step;
        }
        return shape;
    }
} // namespace arcnav::smoother
