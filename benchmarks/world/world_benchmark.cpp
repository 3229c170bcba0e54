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

// Speed figures of the 3D-world layer, each measured in the same run as its reference:
//  1. states checked per second on geb079 by the fast engine (distance field) and by FCL (the same spheres, and a
//     box bounding them, vs fcl::OcTree), on the same random SE(3) states;
//  2. inserting scan.dat (88,206 points) at 0.1 m with a 5 m range cap: arcnav::Mapper vs OcTree::insertPointCloud,
//     and whether the two maps agree;
//  3. the memory of the distance-field window.
// Every figure is the median over --runs repetitions.

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Statistics.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Mapper.h"
#include "arcnav/mapping/PointCloudIO.h"
#include "arcnav/world/DistanceFieldEngine.h"
#include "arcnav/world/FclEngine.h"

using namespace arcnav;
using Clock = std::chrono::steady_clock;

namespace
{
    using arcnav::median;

    double seconds(Clock::time_point since)
    {
        return std::chrono::duration<double>(Clock::now() - since).count();
    }

    struct EngineRun
    {
        std::vector<double> statesPerSecond;
        std::size_t free{0};
    };

    EngineRun measure(const CollisionEngine &engine, const std::vector<Eigen::Isometry3d> &poses, int runs)
    {
        EngineRun r;
        for (int k = 0; k < runs; ++k)
        {
            std::size_t free = 0;
            const auto t = Clock::now();
            for (const auto &T : poses)
                free += engine.isFree(T);
            r.statesPerSecond.push_back(double(poses.size()) / seconds(t));
            r.free = free;
        }
        return r;
    }

    struct MapCounts
    {
        std::size_t occupied{0}, free{0};
    };

    MapCounts counts(const octomap::OcTree &tree)
    {
        MapCounts c;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
            (tree.isNodeOccupied(*it) ? c.occupied : c.free)++;
        return c;
    }

    void rule()
    {
        std::printf("%s\n", std::string(100, '-').c_str());
    }
} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"arcnav world benchmark: fast engine vs FCL, mapping vs OcTree::insertPointCloud, field memory"};
    std::string data = ARCNAV_OCTOMAP_DATA;
    int runs = 5;
    std::size_t states = 200000;
    app.add_option("--data", data, "Folder with geb079.bt and scan.dat.bz2")->capture_default_str();
    app.add_option("--runs", runs, "Repetitions per figure (medians are reported)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    app.add_option("--states", states, "Random states per engine run")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    std::printf("loading %s/geb079.bt ...\n", data.c_str());
    const auto tree = loadMap(data + "/geb079.bt");
    // The body: three spheres along x (a small aerial robot, 0.54 x 0.30 x 0.34 m), and the box around them.
    const Body spheres = Body::sphereSet({{{-0.15, 0, 0}, 0.12}, {{0, 0, 0.02}, 0.15}, {{0.15, 0, 0}, 0.12}});
    const Body box = Body::box({0.54, 0.30, 0.34}, {0, 0, 0.01});
    auto map = std::make_shared<const CollisionMap>(*tree, UnknownPolicy::Occupied);

    std::printf("building engines ...\n");
    const auto tf = Clock::now();
    DistanceFieldEngine fast(map, spheres);
    const double fieldSeconds = seconds(tf);
    FclEngine fclSpheres(map, spheres);
    FclEngine fclBox(map, box);

    ompl::RNG rng(42);
    const auto &b = map->bounds();
    std::vector<Eigen::Isometry3d> poses(states);
    for (auto &T : poses)
    {
        T = Eigen::Isometry3d::Identity();
        T.translation() =
            Eigen::Vector3d(rng.uniformReal(b.min().x(), b.max().x()), rng.uniformReal(b.min().y(), b.max().y()),
                            rng.uniformReal(b.min().z(), b.max().z()));
        double q[4];
        rng.quaternion(q);
        T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
    }
    std::printf("checking %zu random SE(3) states x %d runs per engine ...\n", states, runs);
    const EngineRun rf = measure(fast, poses, runs);
    std::printf("  fast done\n");
    const EngineRun rs = measure(fclSpheres, poses, runs);
    std::printf("  FCL spheres done\n");
    const EngineRun rb = measure(fclBox, poses, runs);
    std::printf("  FCL box done\n");
    std::size_t falseFree = 0;
    for (const auto &T : poses)
        falseFree += fast.isFree(T) && !fclSpheres.isFree(T);

    std::printf("loading %s/scan.dat.bz2 ...\n", data.c_str());
    const PointCloud scan = loadPointCloud(data + "/scan.dat.bz2");
    octomap::Pointcloud cloud;
    for (const auto &p : scan)
        cloud.push_back(float(p.x()), float(p.y()), float(p.z()));
    SensorModel model;
    model.resolution = 0.1;
    model.maxRange = 5.0;
    std::vector<double> plainTimes, oursTimes, plainCpu, oursCpu;
    MapCounts plainCounts, oursCounts;
    std::size_t mismatched = 0;
    for (int k = 0; k < runs; ++k)
    {
        auto plain = makeMap(model);
        auto t = Clock::now();
        std::clock_t c = std::clock();
        plain->insertPointCloud(cloud, octomap::point3d(0, 0, 0), model.maxRange);
        plainTimes.push_back(seconds(t));
        plainCpu.push_back(double(std::clock() - c) / CLOCKS_PER_SEC);

        auto ours = makeMap(model);
        Mapper mapper(*ours, model);
        t = Clock::now();
        c = std::clock();
        mapper.insertPointCloud(scan, Eigen::Isometry3d::Identity());
        oursTimes.push_back(seconds(t));
        oursCpu.push_back(double(std::clock() - c) / CLOCKS_PER_SEC);

        if (k == 0)
        {
            plain->prune();
            ours->prune();
            plainCounts = counts(*plain);
            oursCounts = counts(*ours);
            for (auto it = ours->begin_leafs(), end = ours->end_leafs(); it != end; ++it)
            {
                const auto *n = plain->search(it.getKey(), it.getDepth());
                mismatched += n == nullptr || plain->isNodeOccupied(n) != ours->isNodeOccupied(*it);
            }
        }
    }
    std::printf("  mapping done\n\n");

    const double fastMed = median(rf.statesPerSecond), sphMed = median(rs.statesPerSecond),
                 boxMed = median(rb.statesPerSecond);
    std::printf("arcnav world benchmark: geb079.bt (0.08 m), %zu random SE(3) states, unknown = occupied, "
                "median of %d runs\n",
                states, runs);
    rule();
    std::printf("%-44s %14s %12s %10s %12s\n", "collision checking", "states/s", "us/state", "free", "fast is");
    rule();
    auto row = [&](const char *name, double sps, std::size_t free)
    { std::printf("%-44s %14.0f %12.3f %10zu %11.1fx\n", name, sps, 1e6 / sps, free, fastMed / sps); };
    row("fast: distance field, 3 spheres", fastMed, rf.free);
    row("exact: FCL, 3 spheres vs fcl::OcTree", sphMed, rs.free);
    row("exact: FCL, box 0.54x0.30x0.34 vs fcl::OcTree", boxMed, rb.free);
    std::printf("false free (fast free, FCL spheres in collision): %zu of %zu\n", falseFree, states);
    rule();
    const double plainMed = median(plainTimes), oursMed = median(oursTimes);
    const double plainCpuMed = median(plainCpu), oursCpuMed = median(oursCpu);
    std::printf("%-44s %14s %12s %10s %12s\n", "mapping scan.dat (88,206 pts, 0.1 m, 5 m cap)", "wall ms", "cpu ms", "",
                "ours is");
    rule();
    std::printf("%-44s %14.1f %12.1f %10s %6.2fx wall\n", "OcTree::insertPointCloud", 1e3 * plainMed, 1e3 * plainCpuMed,
                "", plainMed / oursMed);
    std::printf("%-44s %14.1f %12.1f %10s %6.2fx cpu\n", "arcnav::Mapper::insertPointCloud", 1e3 * oursMed,
                1e3 * oursCpuMed, "", plainCpuMed / oursCpuMed);
    const auto pct = [](std::size_t a, std::size_t b) { return b ? 100.0 * (double(a) - double(b)) / double(b) : 0.0; };
    std::printf("leaves (pruned): occupied %zu vs %zu (%+.2f %%), free %zu vs %zu (%+.2f %%), differing %zu\n",
                oursCounts.occupied, plainCounts.occupied, pct(oursCounts.occupied, plainCounts.occupied),
                oursCounts.free, plainCounts.free, pct(oursCounts.free, plainCounts.free), mismatched);
    rule();
    const auto &s = fast.size();
    std::printf("distance-field window: %d x %d x %d voxels = %.2f M voxels, built in %.2f s\n", s.x(), s.y(), s.z(),
                double(s.x()) * s.y() * s.z() / 1e6, fieldSeconds);
    std::printf("  kept: %.1f MiB (float bound + occupancy bit per voxel); during build: %.1f MiB (dynamicEDT3D)\n",
                fast.memoryBytes() / 1048576.0, fast.buildMemoryBytes() / 1048576.0);
    std::printf("  for comparison, the octree itself: %.1f MiB\n", tree->memoryUsage() / 1048576.0);
    rule();
    return 0;
}
