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

// arcnav_collision_speed: state checks per second of the mesh problems' collision checker
// (arcnav::benchmark::MeshCollisionChecker::isValid with margin 0: the bounds check and one FCL collide, OMPL.app's
// semantics) against a bare fcl::collide of the same two BVHModel<OBBRSSd> models at the same poses (default
// CollisionRequest: one contact), the poses computed beforehand from the same states with poseOf().
//
//   arcnav_collision_speed [--rounds R] [--poses N] [--seed S] [--sizes T...] [--min-time S] [--csv FILE]
//
// The meshes are made here: the robot is a torus, the world a fixed set of ellipsoids in a cube; each size T
// tessellates the same shapes more finely (about T/3 triangles for the robot, 2T/3 for the world). The N random
// SE(3) states in the cube (fixed seed) are the same for every size. Both answers are compared on every state; a
// mismatch is printed and makes the exit status 1. Each round times the bare loop and the checker loop (alternating
// which goes first), each going over the N states as many times as it takes to last --min-time seconds of the
// thread's CPU time (so that preemption on a shared machine is not counted); the table shows the medians over the
// rounds of the checks per CPU second, ratio = checker / bare, and the range of the rounds' own ratios. Not a test:
// no timing is asserted.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <time.h>

#include <CLI/CLI.hpp>

#include <fcl/narrowphase/collision.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/benchmark/MeshProblem.h"
#include "arcnav/common/Statistics.h"

namespace ob = ompl::base;
using arcnav::TriangleMesh;

namespace
{
    using arcnav::median;

    /** \brief Half the side of the cube [-L, L]^3 that holds the world and the states. */
    constexpr double L = 6.0;

    /** \brief An ellipsoid of the world: centre, semi-axes, orientation. */
    struct Ellipsoid
    {
        fcl::Vector3d centre, radii;
        fcl::Quaterniond rotation;
    };

    fcl::Quaterniond randomRotation(ompl::RNG &rng)
    {
        double q[4]; // x, y, z, w
        rng.quaternion(q);
        return fcl::Quaterniond(q[3], q[0], q[1], q[2]);
    }

    /** \brief A torus about the z axis (radii R and r) on a 2n x n grid: 4 n^2 triangles. */
    TriangleMesh torus(double R, double r, int n)
    {
        TriangleMesh m;
        const int nu = 2 * n, nv = n;
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j)
            {
                const double u = 2.0 * M_PI * i / nu, v = 2.0 * M_PI * j / nv;
                m.vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                                        r * std::sin(v));
            }
        auto at = [&](int i, int j) { return (i % nu) * nv + j % nv; };
        for (int i = 0; i < nu; ++i)
            for (int j = 0; j < nv; ++j)
            {
                m.triangles.emplace_back(at(i, j), at(i + 1, j), at(i + 1, j + 1));
                m.triangles.emplace_back(at(i, j), at(i + 1, j + 1), at(i, j + 1));
            }
        return m;
    }

    /** \brief Appends an ellipsoid tessellated with s stacks and 2s slices: 4 s (s - 1) triangles. */
    void appendEllipsoid(const Ellipsoid &e, int s, TriangleMesh &m)
    {
        const int t = 2 * s;
        const std::size_t north = m.vertices.size();
        auto point = [&](double theta, double phi)
        {
            const fcl::Vector3d unit(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
            return fcl::Vector3d(e.centre + e.rotation * unit.cwiseProduct(e.radii));
        };
        m.vertices.push_back(point(0.0, 0.0));
        for (int k = 1; k < s; ++k) // rings
            for (int j = 0; j < t; ++j)
                m.vertices.push_back(point(M_PI * k / s, 2.0 * M_PI * j / t));
        const std::size_t south = m.vertices.size();
        m.vertices.push_back(point(M_PI, 0.0));
        auto ring = [&](int k, int j) { return north + 1 + (k - 1) * t + j % t; };
        for (int j = 0; j < t; ++j)
        {
            m.triangles.emplace_back(north, ring(1, j), ring(1, j + 1));
            for (int k = 1; k + 1 < s; ++k)
            {
                m.triangles.emplace_back(ring(k, j), ring(k + 1, j), ring(k + 1, j + 1));
                m.triangles.emplace_back(ring(k, j), ring(k + 1, j + 1), ring(k, j + 1));
            }
            m.triangles.emplace_back(south, ring(s - 1, j + 1), ring(s - 1, j));
        }
    }

    /** \brief CPU time of the calling thread [s]: the time the shared machine gives to other processes is not
        counted. */
    double cpuSeconds()
    {
        timespec t;
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
        return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
    }

    /** \brief Calls per CPU second of `check` on the indices 0..n-1, over and over until minTime CPU seconds have
        passed. `count` receives the number of true answers of one pass (which also keeps the calls from being
        optimised away). */
    template <typename Check>
    double rate(std::size_t n, double minTime, const Check &check, std::size_t &count)
    {
        std::size_t calls = 0;
        double elapsed = 0.0;
        const double start = cpuSeconds();
        do
        {
            count = 0;
            for (std::size_t i = 0; i < n; ++i)
                count += check(i);
            calls += n;
            elapsed = cpuSeconds() - start;
        } while (elapsed < minTime);
        return double(calls) / elapsed;
    }
} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"arcnav collision speed: MeshCollisionChecker::isValid vs bare fcl::collide on SE(3) states"};
    int rounds = 5;
    std::size_t poses = 2000;
    unsigned int seed = 1;
    double minTime = 0.3;
    std::vector<int> sizes{300, 3000, 30000, 100000};
    std::string csvPath;
    app.add_option("--rounds", rounds, "Rounds of the two measurements (medians are reported)")
        ->capture_default_str()
        ->check(CLI::Range(1, 1000));
    app.add_option("--poses", poses, "Random SE(3) states")->capture_default_str()->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "Seed of the world and the states")->capture_default_str();
    app.add_option("--sizes", sizes, "Total triangle counts (robot and world), about")
        ->capture_default_str()
        ->check(CLI::Range(100, 10000000));
    app.add_option("--min-time", minTime, "CPU seconds each measurement lasts at least")->capture_default_str();
    app.add_option("--csv", csvPath, "Also write the table to this CSV file");
    CLI11_PARSE(app, argc, argv);

    // The shapes and the states, the same for every size.
    ompl::RNG rng(seed);
    std::vector<Ellipsoid> ellipsoids(8);
    for (auto &e : ellipsoids)
        e = {{rng.uniformReal(-L, L), rng.uniformReal(-L, L), rng.uniformReal(-L, L)},
             {rng.uniformReal(1.0, 3.0), rng.uniformReal(1.0, 3.0), rng.uniformReal(1.0, 3.0)},
             randomRotation(rng)};
    auto space = std::make_shared<ob::SE3StateSpace>();
    ob::RealVectorBounds bounds(3);
    bounds.setLow(-L);
    bounds.setHigh(L);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    std::vector<ob::ScopedState<ob::SE3StateSpace>> states(poses, ob::ScopedState<ob::SE3StateSpace>(space));
    std::vector<fcl::Transform3d> transforms;
    for (auto &s : states)
    {
        s->setXYZ(rng.uniformReal(-L, L), rng.uniformReal(-L, L), rng.uniformReal(-L, L));
        const fcl::Quaterniond q = randomRotation(rng);
        s->rotation().x = q.x();
        s->rotation().y = q.y();
        s->rotation().z = q.z();
        s->rotation().w = q.w();
        transforms.push_back(arcnav::benchmark::poseOf(s.get()));
    }

    std::ofstream csv;
    if (!csvPath.empty())
    {
        csv.open(csvPath);
        csv << "robot_triangles,world_triangles,poses,rounds,colliding_fraction,bare_checks_per_second,"
               "checker_checks_per_second,ratio,mismatches\n";
    }
    std::printf("%zu random SE(3) states in [%g, %g]^3 (seed %u), robot: a torus, world: %zu ellipsoids; medians of "
                "%d rounds of at least %g CPU s per measurement (checks/s: per CPU second)\n",
                poses, -L, L, seed, ellipsoids.size(), rounds, minTime);
    std::printf("%11s %11s %10s %15s %17s %7s %15s\n", "robot tris", "world tris", "colliding", "bare checks/s",
                "checker checks/s", "ratio", "round ratios");
    std::size_t mismatches = 0;
    for (const int size : sizes)
    {
        const int n = std::max(2, int(std::lround(std::sqrt(size / 12.0))));
        const int s = std::max(2, int(std::lround(0.5 * (1.0 + std::sqrt(1.0 + size / 12.0)))));
        TriangleMesh worldMesh;
        for (const auto &e : ellipsoids)
            appendEllipsoid(e, s, worldMesh);
        const TriangleMesh robotMesh = torus(1.0, 0.35, n);
        const auto robot = arcnav::benchmark::makeBVH(robotMesh);
        const auto world = arcnav::benchmark::makeBVH(worldMesh);
        const auto checker = std::make_shared<arcnav::benchmark::MeshCollisionChecker>(si, robot, world, 0.0);
        const ob::StateValidityChecker &validity = *checker; // called as a planner calls it

        const fcl::CollisionRequestd request;
        auto bare = [&](std::size_t i)
        {
            fcl::CollisionResultd result;
            fcl::collide(robot.get(), transforms[i], world.get(), fcl::Transform3d::Identity(), request, result);
            return result.isCollision();
        };
        auto invalid = [&](std::size_t i) { return !validity.isValid(states[i].get()); };

        std::size_t colliding = 0, sizeMismatches = 0;
        for (std::size_t i = 0; i < poses; ++i)
        {
            const bool c = bare(i);
            colliding += c;
            if (c != invalid(i))
            {
                ++sizeMismatches;
                const auto &p = transforms[i].translation();
                const auto &r = states[i]->rotation();
                std::printf("MISMATCH: %zu triangles, state %zu at (%g, %g, %g), quaternion (%g, %g, %g, %g): bare "
                            "collide %d, checker valid %d\n",
                            robotMesh.triangles.size() + worldMesh.triangles.size(), i, p.x(), p.y(), p.z(), r.x, r.y,
                            r.z, r.w, c, !c);
            }
        }
        mismatches += sizeMismatches;

        std::vector<double> bareRates, checkerRates, ratios;
        std::size_t count = 0;
        for (int k = 0; k < rounds; ++k)
        {
            if (k % 2 == 0)
                bareRates.push_back(rate(poses, minTime, bare, count));
            checkerRates.push_back(rate(poses, minTime, invalid, count));
            if (k % 2 == 1)
                bareRates.push_back(rate(poses, minTime, bare, count));
            ratios.push_back(checkerRates.back() / bareRates.back());
        }
        const double bareMedian = median(bareRates), checkerMedian = median(checkerRates);
        const double fraction = double(colliding) / double(poses), ratio = checkerMedian / bareMedian;
        std::printf("%11zu %11zu %9.1f%% %15.0f %17.0f %6.3fx %7.3f-%.3f\n", robotMesh.triangles.size(),
                    worldMesh.triangles.size(), 100.0 * fraction, bareMedian, checkerMedian, ratio,
                    *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()));
        std::fflush(stdout);
        if (csv.is_open())
            csv << robotMesh.triangles.size() << ',' << worldMesh.triangles.size() << ',' << poses << ',' << rounds
                << ',' << fraction << ',' << bareMedian << ',' << checkerMedian << ',' << ratio << ',' << sizeMismatches
                << '\n';
    }
    if (mismatches > 0)
    {
        std::printf("%zu states where the checker and the bare collide disagree\n", mismatches);
        return 1;
    }
    return 0;
}
