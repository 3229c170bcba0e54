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

#include "arcnav/smoother/DistanceGrid2D.h"
#include "arcnav/smoother/PathSmoother.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

using arcnav::smoother::DistanceFunction;
using arcnav::smoother::PathSmoother;
using arcnav::smoother::SegmentValidator;
using arcnav::smoother::SmootherOptions;
using arcnav::smoother::SmoothResult;
using Path = std::vector<Eigen::Vector3d>;

namespace
{
    /** Signed distance to an axis-aligned box and its gradient (analytic). */
    struct Box
    {
        Eigen::Vector3d center;
        Eigen::Vector3d half;

        double distance(const Eigen::Vector3d &p, Eigen::Vector3d *gradient) const
        {
            const Eigen::Vector3d offset = p - center;
            const Eigen::Vector3d q = offset.cwiseAbs() - half;
            const Eigen::Vector3d outside = q.cwiseMax(0.0);
            const double outsideNorm = outside.norm();
            const Eigen::Vector3d sign = offset.unaryExpr([](double v) { return v < 0.0 ? -1.0 : 1.0; });
            if (outsideNorm > 0.0)
            {
                if (gradient)
                {
                    *gradient = sign.cwiseProduct(outside) / outsideNorm;
                }
                return outsideNorm;
            }
            Eigen::Index axis = 0;
            const double inside = q.maxCoeff(&axis);
            if (gradient)
            {
                *gradient = Eigen::Vector3d::Zero();
                (*gradient)[axis] = sign[axis];
            }
            return inside;
        }
    };

    /** Free space: far from everything, gradient zero. */
    double freeSpace(const Eigen::Vector3d &, Eigen::Vector3d *gradient)
    {
        if (gradient)
        {
            *gradient = Eigen::Vector3d::Zero();
        }
        return 100.0;
    }

    bool alwaysValid(const Eigen::Vector3d &, const Eigen::Vector3d &)
    {
        return true;
    }

    double segmentPointDistance(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &p)
    {
        const Eigen::Vector3d ab = b - a;
        const double length2 = ab.squaredNorm();
        const double t = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
        return (a + t * ab - p).norm();
    }

    /** Exact check against a box for a round robot: the signed distance is convex along a segment, so ternary
     *  search finds its minimum. */
    SegmentValidator boxValidator(const Box &box, double radius)
    {
        return [box, radius](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            auto at = [&](double t) { return box.distance(a + t * (b - a), nullptr); };
            double lo = 0.0;
            double hi = 1.0;
            for (int i = 0; i < 100; ++i)
            {
                const double m1 = lo + (hi - lo) / 3.0;
                const double m2 = hi - (hi - lo) / 3.0;
                if (at(m1) < at(m2))
                {
                    hi = m2;
                }
                else
                {
                    lo = m1;
                }
            }
            return std::min({at(0.0), at(1.0), at(0.5 * (lo + hi))}) >= radius;
        };
    }

    /** Rejects segments that come within radius of a point (a forbidden disk / ball). */
    SegmentValidator avoidBall(const Eigen::Vector3d &center, double radius)
    {
        return [center, radius](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        { return segmentPointDistance(a, b, center) >= radius; };
    }

    double sumSquaredTurning(const Path &path)
    {
        double sum = 0.0;
        for (std::size_t i = 1; i + 1 < path.size(); ++i)
        {
            const Eigen::Vector3d u = path[i] - path[i - 1];
            const Eigen::Vector3d v = path[i + 1] - path[i];
            if (u.norm() < 1e-12 || v.norm() < 1e-12)
            {
                continue;
            }
            const double angle = std::acos(std::clamp(u.normalized().dot(v.normalized()), -1.0, 1.0));
            sum += angle * angle;
        }
        return sum;
    }

    bool allSegmentsValid(const Path &path, const SegmentValidator &valid)
    {
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            if (!valid(path[i], path[i + 1]))
            {
                return false;
            }
        }
        return true;
    }

    /** Points every `step` metres along the path (and its vertices). */
    Path densified(const Path &path, double step)
    {
        Path out;
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            const int pieces = std::max(1, static_cast<int>(std::ceil((path[i + 1] - path[i]).norm() / step)));
            for (int k = 0; k < pieces; ++k)
            {
                out.push_back(path[i] + (path[i + 1] - path[i]) * (static_cast<double>(k) / pieces));
            }
        }
        out.push_back(path.back());
        return out;
    }

    double meanClearance(const Path &path, const Box &box)
    {
        const Path samples = densified(path, 0.005);
        double sum = 0.0;
        for (const auto &p : samples)
        {
            sum += box.distance(p, nullptr);
        }
        return sum / static_cast<double>(samples.size());
    }

    double minClearance(const Path &path, const Box &box)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const auto &p : densified(path, 0.001))
        {
            best = std::min(best, box.distance(p, nullptr));
        }
        return best;
    }

    Path zigZag(int teeth, double height, double z = 0.0)
    {
        Path path;
        for (int i = 0; i <= 2 * teeth; ++i)
        {
            path.emplace_back(static_cast<double>(i), (i % 2 == 1) ? height : 0.0, z);
        }
        return path;
    }

    /** A planner-like path over the top of a box, hugging it closer than the clearance target. */
    Path pathOverBox()
    {
        return {{-2.0, 0.0, 0.0}, {-1.2, 0.3, 0.0},  {-0.75, 0.78, 0.0}, {-0.3, 0.76, 0.0},
                {0.2, 0.8, 0.0},  {0.74, 0.77, 0.0}, {1.2, 0.35, 0.0},   {2.0, 0.0, 0.0}};
    }

    void expectEndpointsKept(const Path &input, const Path &output)
    {
        ASSERT_FALSE(output.empty());
        EXPECT_EQ(output.front(), input.front());
        EXPECT_EQ(output.back(), input.back());
    }

    std::string messageOf(const SmootherOptions &options)
    {
        try
        {
            PathSmoother smoother(options);
        }
        catch (const std::invalid_argument &error)
        {
            return error.what();
        }
        return "";
    }
} // namespace

TEST(PathSmoother, ZigZagInFreeSpaceGetsLowerCurvatureAndStaysValid)
{
    const Path input = zigZag(4, 1.0);
    const SegmentValidator inCorridor = [](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
    { return std::min(a.y(), b.y()) >= -0.01 && std::max(a.y(), b.y()) <= 1.01; };
    ASSERT_TRUE(allSegmentsValid(input, inCorridor));

    const SmoothResult result = PathSmoother().smooth(input, freeSpace, inCorridor);

    ASSERT_EQ(result.path.size(), input.size());
    expectEndpointsKept(input, result.path);
    EXPECT_TRUE(allSegmentsValid(result.path, inCorridor));
    EXPECT_EQ(result.stretches_reverted, 0u);
    EXPECT_EQ(result.input_invalid_segments, 0u);
    EXPECT_NEAR(result.curvature_before, sumSquaredTurning(input), 1e-9);
    EXPECT_NEAR(result.curvature_after, sumSquaredTurning(result.path), 1e-9);
    EXPECT_LT(result.curvature_after, 0.5 * result.curvature_before);
    for (const auto &p : result.path)
    {
        EXPECT_EQ(p.z(), 0.0);
    }
}

TEST(PathSmoother, GroundPathStaysAtItsHeightEvenWithAVerticalGradient)
{
    const Path input = zigZag(3, 0.8, 0.25);
    // An obstacle field whose gradient points up: a ground path must not climb.
    const DistanceFunction floorField = [](const Eigen::Vector3d &p, Eigen::Vector3d *gradient)
    {
        if (gradient)
        {
            *gradient = Eigen::Vector3d(0.0, 0.0, 1.0);
        }
        return p.z() - 0.1;
    };
    const SmoothResult result = PathSmoother().smooth(input, floorField, alwaysValid);
    ASSERT_EQ(result.path.size(), input.size());
    for (const auto &p : result.path)
    {
        EXPECT_EQ(p.z(), 0.25);
    }
    EXPECT_LT(result.curvature_after, result.curvature_before);
}

TEST(PathSmoother, AerialPathIsSmoothedInAllThreeAxes)
{
    Path input;
    for (int i = 0; i <= 8; ++i)
    {
        input.emplace_back(i, (i % 2) * 0.6, 1.0 + ((i / 2) % 2) * 0.8);
    }
    const SmoothResult result = PathSmoother().smooth(input, freeSpace, alwaysValid);
    ASSERT_EQ(result.path.size(), input.size());
    expectEndpointsKept(input, result.path);
    EXPECT_LT(result.curvature_after, result.curvature_before);
    bool zMoved = false;
    for (std::size_t i = 1; i + 1 < input.size(); ++i)
    {
        zMoved = zMoved || std::abs(result.path[i].z() - input[i].z()) > 1e-3;
    }
    EXPECT_TRUE(zMoved);
}

TEST(PathSmoother, PathNearABoxEndsValidAndFurtherAwayOnAverage)
{
    const Box box{{0.0, 0.0, 0.0}, {0.5, 0.5, 1.0}};
    const double radius = 0.2;
    const SegmentValidator valid = boxValidator(box, radius);
    const DistanceFunction distance = [&box](const Eigen::Vector3d &p, Eigen::Vector3d *g)
    { return box.distance(p, g); };
    const Path input = pathOverBox();
    ASSERT_TRUE(allSegmentsValid(input, valid));
    ASSERT_GE(minClearance(input, box), radius);

    for (const double maxStep : {0.0, 0.1})
    {
        SmootherOptions options;
        options.max_step = maxStep;
        const SmoothResult result = PathSmoother(options).smooth(input, distance, valid);
        SCOPED_TRACE("max_step " + std::to_string(maxStep));

        expectEndpointsKept(input, result.path);
        EXPECT_TRUE(allSegmentsValid(result.path, valid));
        // Independent re-check at 1 mm along every segment.
        EXPECT_GE(minClearance(result.path, box), radius);
        EXPECT_GE(meanClearance(result.path, box), meanClearance(input, box));
        EXPECT_LT(result.curvature_after, result.curvature_before);
        if (maxStep > 0.0)
        {
            // Dense enough to bend around the box: the whole path is pushed out towards the clearance target.
            EXPECT_GT(result.path.size(), input.size());
            EXPECT_EQ(result.stretches_reverted, 0u);
            EXPECT_GT(minClearance(result.path, box), minClearance(input, box) + 0.05);
        }
    }
}

TEST(PathSmoother, RejectedRegionForcesARevertedStretchAndStaysValid)
{
    const Path input = zigZag(3, 1.0);
    // A forbidden ball under the middle corner: the input passes it at 0.57 m, the flattened path would cut through.
    const SegmentValidator valid = avoidBall({3.0, 0.2, 0.0}, 0.3);
    ASSERT_TRUE(allSegmentsValid(input, valid));
    const SmoothResult unchecked = PathSmoother().smooth(input, freeSpace, alwaysValid);
    ASSERT_FALSE(allSegmentsValid(unchecked.path, valid)) << "the scenario must make the smoothed path invalid";

    const SmoothResult result = PathSmoother().smooth(input, freeSpace, valid);

    ASSERT_EQ(result.path.size(), input.size());
    EXPECT_GE(result.stretches_reverted, 1u);
    EXPECT_TRUE(allSegmentsValid(result.path, valid));
    EXPECT_EQ(result.path[3], input[3]); // the corner next to the ball is the planner's
    bool smoothedSomewhere = false;
    for (std::size_t i = 0; i < input.size(); ++i)
    {
        smoothedSomewhere = smoothedSomewhere || (result.path[i] - input[i]).norm() > 1e-3;
    }
    EXPECT_TRUE(smoothedSomewhere);
    // Re-smoothed against the pinned corner, the rest still gets straighter.
    EXPECT_LT(result.curvature_after, result.curvature_before);
}

TEST(PathSmoother, InvalidInputIsKeptUnchangedThereAndReported)
{
    const Path input = zigZag(3, 1.0);
    // The segment (2,0) -> (3,1) passes through this ball: the input itself is invalid there.
    const SegmentValidator valid = avoidBall({2.5, 0.5, 0.0}, 0.1);
    ASSERT_FALSE(valid(input[2], input[3]));

    const SmoothResult result = PathSmoother().smooth(input, freeSpace, valid);

    ASSERT_EQ(result.path.size(), input.size());
    EXPECT_EQ(result.input_invalid_segments, 1u);
    EXPECT_EQ(result.path[2], input[2]);
    EXPECT_EQ(result.path[3], input[3]);
    for (std::size_t i = 0; i + 1 < result.path.size(); ++i)
    {
        if (i != 2)
        {
            EXPECT_TRUE(valid(result.path[i], result.path[i + 1])) << "segment " << i;
        }
    }
}

TEST(PathSmoother, RandomValidPathsAmongBallsStayValid)
{
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    int checked = 0;
    for (int trial = 0; trial < 200 && checked < 60; ++trial)
    {
        Path input{{0.0, 0.0, 0.0}};
        for (int i = 1; i < 12; ++i)
        {
            input.emplace_back(i * 0.5, coordinate(random), 0.0);
        }
        std::vector<Eigen::Vector3d> balls;
        for (int k = 0; k < 6; ++k)
        {
            balls.emplace_back(3.0 + 3.0 * coordinate(random), coordinate(random), 0.0);
        }
        const double radius = 0.15;
        const SegmentValidator valid = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            return std::all_of(balls.begin(), balls.end(),
                               [&](const Eigen::Vector3d &c) { return segmentPointDistance(a, b, c) >= radius; });
        };
        const DistanceFunction distance = [&](const Eigen::Vector3d &p, Eigen::Vector3d *gradient)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const auto &c : balls)
            {
                const double d = (p - c).norm();
                if (d < best)
                {
                    best = d;
                    if (gradient)
                    {
                        *gradient = d > 0.0 ? Eigen::Vector3d((p - c) / d) : Eigen::Vector3d::UnitX();
                    }
                }
            }
            return best;
        };
        if (!allSegmentsValid(input, valid))
        {
            continue;
        }
        ++checked;
        SmootherOptions options;
        options.max_step = (trial % 2 == 0) ? 0.0 : 0.2;
        const SmoothResult result = PathSmoother(options).smooth(input, distance, valid);
        expectEndpointsKept(input, result.path);
        EXPECT_TRUE(allSegmentsValid(result.path, valid)) << "trial " << trial;
        EXPECT_EQ(result.input_invalid_segments, 0u);
    }
    EXPECT_GE(checked, 20);
}

TEST(PathSmoother, DegenerateInputsAreHandled)
{
    const PathSmoother smoother;
    EXPECT_TRUE(smoother.smooth({}, freeSpace, alwaysValid).path.empty());

    const Path one{{1.0, 2.0, 0.0}};
    EXPECT_EQ(smoother.smooth(one, freeSpace, alwaysValid).path, one);

    const Path two{{0.0, 0.0, 0.0}, {1.0, 1.0, 0.0}};
    const SmoothResult twoResult = smoother.smooth(two, freeSpace, alwaysValid);
    EXPECT_EQ(twoResult.path, two);
    EXPECT_EQ(twoResult.curvature_before, 0.0);
    EXPECT_EQ(twoResult.curvature_after, 0.0);

    const Path same{{1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}, {1.0, 1.0, 0.0}};
    EXPECT_EQ(smoother.smooth(same, freeSpace, alwaysValid).path, same);

    // Repeated points inside a zig-zag: dropped, the rest smoothed, every point finite.
    Path duplicates;
    for (const auto &p : zigZag(3, 1.0))
    {
        duplicates.push_back(p);
        duplicates.push_back(p);
    }
    const SmoothResult result = smoother.smooth(duplicates, freeSpace, alwaysValid);
    expectEndpointsKept(duplicates, result.path);
    EXPECT_EQ(result.path.size(), zigZag(3, 1.0).size());
    for (const auto &p : result.path)
    {
        EXPECT_TRUE(p.allFinite());
    }
    EXPECT_LT(result.curvature_after, result.curvature_before);

    // Without an obstacle field (empty function) only the smoothness and anchor terms act.
    EXPECT_LT(smoother.smooth(zigZag(2, 1.0), nullptr, alwaysValid).curvature_after, sumSquaredTurning(zigZag(2, 1.0)));
}

TEST(PathSmoother, BadInputsThrowNamingTheProblem)
{
    const PathSmoother smoother;
    try
    {
        smoother.smooth(zigZag(1, 1.0), freeSpace, nullptr);
        FAIL() << "an empty validator must throw";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("segmentValid"), std::string::npos);
    }
    Path bad = zigZag(1, 1.0);
    bad[1].x() = std::nan("");
    try
    {
        smoother.smooth(bad, freeSpace, alwaysValid);
        FAIL() << "a non-finite point must throw";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("point 1"), std::string::npos);
    }
}

TEST(PathSmoother, BadOptionsThrowWithAMessageNamingTheField)
{
    const auto expectNamed = [](SmootherOptions options, const std::string &field)
    {
        const std::string message = messageOf(options);
        EXPECT_NE(message.find(field), std::string::npos) << "message: '" << message << "'";
    };
    SmootherOptions o;
    EXPECT_EQ(messageOf(o), "");

    o = {};
    o.smoothness_weight = -1.0;
    expectNamed(o, "smoothness_weight");
    o = {};
    o.obstacle_weight = -0.1;
    expectNamed(o, "obstacle_weight");
    o = {};
    o.anchor_weight = std::nan("");
    expectNamed(o, "anchor_weight");
    o = {};
    o.clearance_target = -0.4;
    expectNamed(o, "clearance_target");
    o = {};
    o.iterations = 0;
    expectNamed(o, "iterations");
    o = {};
    o.max_step = -0.1;
    expectNamed(o, "max_step");
    o = {};
    o.max_step = std::numeric_limits<double>::infinity();
    expectNamed(o, "max_step");
    o = {};
    o.smoothness_weight = 0.0;
    o.anchor_weight = 0.0;
    expectNamed(o, "anchor_weight");

    o = {};
    o.max_step = 1e-9;
    try
    {
        PathSmoother(o).smooth(zigZag(2, 1.0), freeSpace, alwaysValid);
        FAIL() << "a resampling to billions of points must throw";
    }
    catch (const std::invalid_argument &error)
    {
        EXPECT_NE(std::string(error.what()).find("max_step"), std::string::npos);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// The 2D distance grid, the shape measure, and the demo's use of both.

using arcnav::smoother::DistanceGrid2D;
using arcnav::smoother::measureShape;
using arcnav::smoother::PathShape;

namespace
{
    /** A grid of \e resolution over [x0, x1] x [y0, y1] whose cells with a centre inside \e box are occupied. */
    DistanceGrid2D rasterised(const Box &box, double x0, double y0, double x1, double y1, double resolution,
                              double offset)
    {
        const int w = int(std::lround((x1 - x0) / resolution)), h = int(std::lround((y1 - y0) / resolution));
        std::vector<bool> occupied(std::size_t(w) * h);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
            {
                const Eigen::Vector3d c(x0 + (x + 0.5) * resolution, y0 + (y + 0.5) * resolution, 0.0);
                occupied[std::size_t(y) * w + x] = box.distance(c, nullptr) <= 0.0;
            }
        return DistanceGrid2D(Eigen::Vector2d(x0, y0), resolution, w, h, occupied, offset);
    }
} // namespace

TEST(DistanceGrid2D, MatchesTheEuclideanDistanceOfTheOccupiedCells)
{
    const Box box{Eigen::Vector3d(5.0, 3.0, 0.0), Eigen::Vector3d(0.6, 0.4, 10.0)};
    const double res = 0.05;
    const DistanceGrid2D grid = rasterised(box, 2.0, 0.0, 8.0, 6.0, res, 0.0);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> x(2.2, 7.8), y(0.2, 5.8);
    for (int i = 0; i < 500; ++i)
    {
        const Eigen::Vector3d p(x(rng), y(rng), 0.0);
        const double exact = std::max(0.0, box.distance(p, nullptr));
        // Occupied cell centres lie up to half a cell inside the box; interpolation adds up to a cell.
        EXPECT_NEAR(grid.distance(p.head<2>()), exact, 1.5 * res) << p.transpose();
    }
    // The gradient points away from the box, with unit length away from it.
    Eigen::Vector2d g;
    const double d = grid.distance(Eigen::Vector2d(5.0, 4.2), &g);
    EXPECT_NEAR(d, 0.8, 0.06);
    EXPECT_GT(g.y(), 0.9);
    EXPECT_NEAR(g.norm(), 1.0, 0.1);
    // The offset is subtracted (the body's radius: the value is then the body's clearance).
    const DistanceGrid2D offset = rasterised(box, 2.0, 0.0, 8.0, 6.0, res, 0.3);
    EXPECT_NEAR(offset.distance(Eigen::Vector2d(5.0, 4.2)), d - 0.3, 1e-12);
    // Beyond the grid the distance keeps growing.
    EXPECT_GT(grid.distance(Eigen::Vector2d(12.0, 3.0)), grid.distance(Eigen::Vector2d(7.9, 3.0)));
}

TEST(DistanceGrid2D, EmptyGridIsFarEverywhereAndBadArgumentsThrow)
{
    const DistanceGrid2D empty(Eigen::Vector2d(0, 0), 0.1, 4, 3, std::vector<bool>(12, false));
    EXPECT_TRUE(std::isinf(empty.distance(Eigen::Vector2d(0.2, 0.2))));
    EXPECT_TRUE(std::isinf(empty.cellDistance(1, 1)));
    auto message = [](auto &&make)
    {
        try
        {
            make();
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(
        message([] { DistanceGrid2D(Eigen::Vector2d(0, 0), 0.0, 4, 3, std::vector<bool>(12)); }).find("resolution"),
        std::string::npos);
    EXPECT_NE(message([] { DistanceGrid2D(Eigen::Vector2d(0, 0), 0.1, 4, 3, std::vector<bool>(11)); })
                  .find("occupied must have width * height = 12 entries, got 11"),
              std::string::npos);
    EXPECT_NE(message([] { DistanceGrid2D(Eigen::Vector2d(0, 0), 0.1, 0, 3, std::vector<bool>()); }).find("width"),
              std::string::npos);
}

TEST(PathShape, ArcAndStraightLine)
{
    Path arc;
    const double r = 2.0;
    for (int i = 0; i <= 400; ++i)
    {
        const double a = 0.5 * M_PI * i / 400.0;
        arc.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
    const PathShape s = measureShape(arc, 0.1);
    EXPECT_NEAR(s.length, 0.5 * M_PI * r, 1e-3);
    EXPECT_NEAR(s.total_turning, 0.5 * M_PI, 0.06);
    EXPECT_NEAR(s.max_curvature, 1.0 / r, 0.03);
    const PathShape line = measureShape({{0, 0, 0}, {1, 1, 0}, {3, 3, 0}}, 0.1);
    EXPECT_NEAR(line.total_turning, 0.0, 1e-6);
    EXPECT_NEAR(line.max_curvature, 0.0, 1e-5);
    // A corner of 90 degrees is one turn of pi/2 on the resampling: angle / step.
    const PathShape corner = measureShape({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}}, 0.1);
    EXPECT_NEAR(corner.max_curvature, 0.5 * M_PI / 0.1, 1e-6);
    EXPECT_THROW(measureShape(arc, 0.0), std::invalid_argument);
}

// The demo's case (arcnav demo, lab): the planner's few vertices around the corner of a table with its chair, the
// clearance from the 2D distance grid of the robot's height band, resampled to 0.15 m, re-checked exactly.
TEST(PathSmoother, DemoLikePathAroundATableCornerGetsLowerCurvatureAndStaysValid)
{
    const Box table{Eigen::Vector3d(5.0, 3.74, 0.0), Eigen::Vector3d(0.6, 0.86, 10.0)}; // table_c + chair_c_south
    const double radius = 0.30;
    const DistanceGrid2D grid = rasterised(table, 2.0, 0.0, 9.0, 6.0, 0.05, radius);
    const SegmentValidator valid = boxValidator(table, radius);
    const Path planned = {{3.5, 2.3, 0.0}, {6.05, 2.5, 0.0}, {6.6, 3.3, 0.0}, {7.0, 4.4, 0.0}};
    ASSERT_TRUE(allSegmentsValid(planned, valid));
    SmootherOptions options;
    options.max_step = 0.15;
    const SmoothResult r = PathSmoother(options).smooth(planned, grid.function(), valid);
    EXPECT_TRUE(allSegmentsValid(r.path, valid));
    EXPECT_EQ(r.input_invalid_segments, 0u);
    EXPECT_EQ(r.path.front(), planned.front());
    EXPECT_EQ(r.path.back(), planned.back());
    const PathShape before = measureShape(planned), after = measureShape(r.path);
    EXPECT_LT(after.max_curvature, 0.5 * before.max_curvature) << before.max_curvature << " -> " << after.max_curvature;
    EXPECT_LT(after.squared_curvature, before.squared_curvature)
        << before.squared_curvature << " -> " << after.squared_curvature;
    // Visibly changed: the points moved by centimetres, not micrometres.
    double moved = 0.0;
    for (const auto &p : r.path)
    {
        double nearest = INFINITY;
        for (std::size_t i = 0; i + 1 < planned.size(); ++i)
            nearest = std::min(nearest, segmentPointDistance(planned[i], planned[i + 1], p));
        moved = std::max(moved, nearest);
    }
    EXPECT_GT(moved, 0.05);
    // Without resampling (the 4 vertices alone) two interior points can barely move: the resampling is what works.
    const SmoothResult sparse = PathSmoother().smooth(planned, grid.function(), valid);
    EXPECT_GT(measureShape(sparse.path).max_curvature, after.max_curvature);
}
