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

// Mapping at sensor rate: full 848 x 480 depth frames, every pixel, of a synthetic room seen from a moving
// camera, inserted one after another into a 0.05 m octree that already holds the frames before them (the steady
// state a robot sees), by arcnav::Mapper::insertDepthImage and by OctoMap from the same points, in the same run.
// Two option sets: pixels without a return clear nothing (the reference is OcTree::insertPointCloud with
// discretize = true, the same points and max range), and the demo's options, where +inf pixels clear up to the max
// range (the reference is OctoMap's insertPointCloud steps with the clearing beams not discretised, as the mapper
// casts them; insertPointCloud itself would discretise them too). Each map is compared with its reference leaf for
// leaf (keys and log-odds) after every frame of an untimed pass and after the last frame of every timed run, in
// which each method inserts the sequence on its own. Medians of the per-frame times over all runs, the first
// (empty-map) frame of each sequence left out.
// With --field: the planning world after each frame instead (the demo's mapping options): an SE2 ground robot's
// IncrementalWorld brought up to date with the map after every frame, the median time of an update that reuses the
// field and of the classification (CollisionMap) inside it, the voxels changed per frame, and after each run the
// validity of random states against a world built from scratch on the final map (0 differences expected).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "arcnav/mapping/Mapper.h"
#include "arcnav/world/CollisionMap.h"
#include "arcnav/world/IncrementalWorld.h"

using namespace arcnav;
using Clock = std::chrono::steady_clock;

namespace
{
    double median(std::vector<double> v)
    {
        if (v.empty())
            return 0.0;
        std::sort(v.begin(), v.end());
        const std::size_t n = v.size();
        return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
    }

    double msSince(Clock::time_point since)
    {
        return 1e3 * std::chrono::duration<double>(Clock::now() - since).count();
    }

    struct Box
    {
        Eigen::Vector3d lo, hi;
    };

    /** A room 7.5 x 6 x 2.8 m with furniture and a door in its far wall to a corridor that runs out of the camera's
        range. */
    struct Room
    {
        Box room{{-1.0, -3.0, 0.0}, {6.5, 3.0, 2.8}};
        Box corridor{{6.5, 0.4, 0.0}, {30.0, 1.4, 2.1}};                  // through the door (y 0.4-1.4 m, up to 2.1 m)
        std::vector<Box> obstacles{{{2.5, -1.5, 0.0}, {3.5, -0.5, 0.8}},  // table
                                   {{4.0, -0.3, 0.0}, {4.6, 0.3, 0.6}},   // crate
                                   {{5.0, 1.6, 0.0}, {5.4, 2.0, 2.8}},    // pillar
                                   {{1.5, 2.6, 0.0}, {6.0, 3.0, 2.0}},    // shelf
                                   {{5.5, -2.5, 0.0}, {6.5, -1.5, 1.2}}}; // cabinet

        /** Where the ray o + t d leaves \e box, o inside it. */
        static double exit(const Box &box, const Eigen::Vector3d &o, const Eigen::Vector3d &d)
        {
            double t = std::numeric_limits<double>::infinity();
            for (int a = 0; a < 3; ++a)
                if (d[a] != 0.0)
                    t = std::min(t, ((d[a] > 0.0 ? box.hi[a] : box.lo[a]) - o[a]) / d[a]);
            return t;
        }

        /** The ray parameter at which o + t d (o in the room) first meets a surface. */
        double cast(const Eigen::Vector3d &o, const Eigen::Vector3d &d) const
        {
            double t = exit(room, o, d);
            const Eigen::Vector3d p = o + t * d;
            if (d.x() > 0.0 && p.x() >= room.hi.x() - 1e-9 && p.y() > corridor.lo.y() && p.y() < corridor.hi.y() &&
                p.z() < corridor.hi.z())
                t = exit(corridor, o, d);
            for (const Box &b : obstacles)
            {
                double enter = 0.0, leave = std::numeric_limits<double>::infinity();
                for (int a = 0; a < 3 && enter <= leave; ++a)
                {
                    if (d[a] == 0.0)
                    {
                        if (o[a] < b.lo[a] || o[a] > b.hi[a])
                            leave = -1.0;
                        continue;
                    }
                    double t0 = (b.lo[a] - o[a]) / d[a], t1 = (b.hi[a] - o[a]) / d[a];
                    if (t0 > t1)
                        std::swap(t0, t1);
                    enter = std::max(enter, t0);
                    leave = std::min(leave, t1);
                }
                if (enter <= leave && enter > 0.0)
                    t = std::min(t, enter);
            }
            return t;
        }
    };

    /** Frame i of the camera's path: through the room, weaving and turning, 0.6 m up. */
    Eigen::Isometry3d cameraPose(int i)
    {
        Eigen::Matrix3d optical; // optical x right, y down, z forward -> world -y, -z, +x
        optical.col(0) = Eigen::Vector3d(0, -1, 0);
        optical.col(1) = Eigen::Vector3d(0, 0, -1);
        optical.col(2) = Eigen::Vector3d(1, 0, 0);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = Eigen::AngleAxisd(0.35 * std::sin(0.15 * i), Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                     Eigen::AngleAxisd(0.05 * std::sin(0.4 * i), Eigen::Vector3d::UnitY()).toRotationMatrix() * optical;
        T.translation() = Eigen::Vector3d(0.1 * i, 0.3 * std::sin(0.2 * i), 0.6);
        return T;
    }

    /** The depth image of the room: +inf where nothing is within range, NaN at about 1 % of the pixels (dropouts). */
    DepthImage render(const Room &room, const Intrinsics &K, int width, int height, const Eigen::Isometry3d &T,
                      double range, unsigned seed)
    {
        DepthImage image;
        image.width = width;
        image.height = height;
        image.metres.resize(std::size_t(width) * height);
        unsigned state = seed * 2654435761u + 1u;
        for (int v = 0; v < height; ++v)
            for (int u = 0; u < width; ++u)
            {
                state = state * 1664525u + 1013904223u;
                const Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
                const double depth = room.cast(T.translation(), T.linear() * ray); // optical z of the ray is 1
                float d = depth <= range ? float(depth) : std::numeric_limits<float>::infinity();
                if ((state >> 24) < 3)
                    d = std::numeric_limits<float>::quiet_NaN();
                image.metres[std::size_t(v) * width + u] = d;
            }
        return image;
    }

    /** The points Mapper::insertDepthImage() casts to, in the world frame, as OctoMap takes them. */
    struct FrameClouds
    {
        octomap::Pointcloud returns, clearing;
    };

    FrameClouds clouds(const DepthImage &image, const Intrinsics &K, const Eigen::Isometry3d &T, double clearDepth)
    {
        FrameClouds c;
        for (int v = 0; v < image.height; ++v)
            for (int u = 0; u < image.width; ++u)
            {
                const float d = image.at(u, v);
                const Eigen::Vector3d ray((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
                if (std::isfinite(d) && d > 0.0f)
                {
                    const Eigen::Vector3d w = T * (ray * double(d));
                    c.returns.push_back(float(w.x()), float(w.y()), float(w.z()));
                }
                else if (d == std::numeric_limits<float>::infinity())
                {
                    const Eigen::Vector3d w = T * (ray * clearDepth);
                    c.clearing.push_back(float(w.x()), float(w.y()), float(w.z()));
                }
            }
        return c;
    }

    /** OctoMap's insertion of one frame: insertPointCloud(returns, discretize = true) when nothing clears, else its
        steps with the clearing beams added undiscretised (occupied over free, then updateNode as it does). */
    void octomapInsert(octomap::OcTree &tree, const FrameClouds &c, const octomap::point3d &origin, double maxRange,
                       bool clear)
    {
        if (!clear)
        {
            tree.insertPointCloud(c.returns, origin, maxRange, false, true);
            return;
        }
        octomap::KeySet free, occupied, clearFree, none;
        tree.computeDiscreteUpdate(c.returns, origin, free, occupied, maxRange);
        tree.computeUpdate(c.clearing, origin, clearFree, none, maxRange);
        for (const auto &k : clearFree)
            if (occupied.count(k) == 0)
                free.insert(k);
        for (const auto &k : free)
            tree.updateNode(k, false);
        for (const auto &k : occupied)
            tree.updateNode(k, true);
    }

    /** Leaves of pruned copies of the maps that differ (missing from the other map, or another log-odds), both ways.
        Copies: the maps go on as they are (the mapper's updates are lazy and leave pruning to the user). */
    std::size_t differingLeaves(const octomap::OcTree &ours, const octomap::OcTree &plain)
    {
        octomap::OcTree a(ours), b(plain);
        a.prune();
        b.prune();
        std::size_t differ = 0;
        auto oneWay = [&differ](const octomap::OcTree &from, const octomap::OcTree &to)
        {
            for (auto it = from.begin_leafs(), end = from.end_leafs(); it != end; ++it)
            {
                const auto *n = to.search(it.getKey(), it.getDepth());
                differ += n == nullptr || n->getLogOdds() != it->getLogOdds();
            }
        };
        oneWay(a, b);
        oneWay(b, a);
        return differ;
    }

    struct Result
    {
        std::vector<double> oursMs, octomapMs, oursCpuMs;
        std::vector<double> beams;
        std::size_t differing{0}, comparisons{0}, leaves{0};
    };
} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"arcnav mapping benchmark: full depth frames into a growing octree, Mapper vs OctoMap"};
    int runs = 3, frames = 30, width = 848, height = 480;
    double resolution = 0.05, range = 6.0;
    app.add_option("--runs", runs, "Repetitions of the frame sequence (medians are reported)")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    app.add_option("--frames", frames, "Frames per sequence (the camera moves 0.1 m a frame)")
        ->capture_default_str()
        ->check(CLI::Range(2, 1000));
    app.add_option("--width", width, "Image width (pixels)")->capture_default_str()->check(CLI::Range(16, 4096));
    app.add_option("--height", height, "Image height (pixels)")->capture_default_str()->check(CLI::Range(16, 4096));
    app.add_option("--resolution", resolution, "Voxel size (m)")->capture_default_str()->check(CLI::Range(0.01, 1.0));
    app.add_option("--range", range, "Camera and sensor-model max range (m)")
        ->capture_default_str()
        ->check(CLI::Range(0.5, 50.0));
    bool mapperOnly = false;
    app.add_flag("--mapper-only", mapperOnly, "Run the mapper alone: no OctoMap reference, no comparison (to profile)");
    bool field = false;
    app.add_flag("--field", field, "Measure the planning world's update after each frame instead (IncrementalWorld)");
    CLI11_PARSE(app, argc, argv);

    // A RealSense D435-like depth camera at 848 x 480 (87 degrees across), scaled with the image.
    const double f = 425.0 * width / 848.0;
    const Intrinsics K{f, f, 0.5 * (width - 1), 0.5 * (height - 1)};
    SensorModel model;
    model.resolution = resolution;
    model.maxRange = range;
    const Room room;

    std::printf("rendering %d frames of %d x %d ...\n", frames, width, height);
    std::vector<DepthImage> images;
    std::vector<Eigen::Isometry3d> poses;
    std::vector<FrameClouds> frameClouds;
    std::size_t inf = 0, nan = 0;
    for (int i = 0; i < frames; ++i)
    {
        poses.push_back(cameraPose(i));
        images.push_back(render(room, K, width, height, poses.back(), range, unsigned(i)));
        frameClouds.push_back(clouds(images.back(), K, poses.back(), 2.0 * range));
        for (const float d : images.back().metres)
        {
            inf += std::isinf(d);
            nan += std::isnan(d);
        }
    }
    const double pixels = double(width) * height * frames;
    std::printf("  pixels without a return: %.1f %% +inf (nothing within %.1f m), %.1f %% NaN\n", 100.0 * inf / pixels,
                range, 100.0 * nan / pixels);

    if (field)
    {
        // The demo's ground robot: two spheres above the floor, 5 cm margin, unknown space free (its hidden policy
        // without the hidden voxels).
        const Body body = Body::sphereSet({{{0.0, 0.0, 0.35}, 0.2}, {{0.0, 0.0, 0.75}, 0.2}});
        WorldOptions options;
        options.unknown = UnknownPolicy::Free;
        options.margin = 0.05;
        options.height = 0.0;
        DepthInsertOptions insert;
        insert.discretise = true;
        insert.clearStride = 1;
        // Two worlds follow the same map: one classifies the whole map at each update, the other is given the
        // map's changes (Mapper::recordChanges).
        struct Way
        {
            const char *name{nullptr};
            std::vector<double> updateMs, mapMs, fieldMs;
            std::size_t differences{0};
        };
        Way whole, following;
        whole.name = "classifying the whole map (update(map))";
        following.name = "from the map's changes (update(map, changes))";
        std::vector<double> changed;
        std::size_t builds = 0, compared = 0;
        for (int run = 0; run < runs; ++run)
        {
            auto map = makeMap(model);
            Mapper mapper(*map, model);
            MapChanges changes;
            mapper.recordChanges(&changes);
            IncrementalWorld wholeWorld(body, SpaceKind::SE2, options, 1.0);
            IncrementalWorld followingWorld(body, SpaceKind::SE2, options, 1.0);
            for (int i = 0; i < frames; ++i)
            {
                mapper.insertDepthImage(images[i], K, poses[i], insert);
                auto measureUpdate = [&](Way &way, IncrementalWorld &world, bool withChanges)
                {
                    const std::size_t before = world.statistics().builds;
                    const auto t = Clock::now();
                    if (withChanges)
                        world.update(*map, changes);
                    else
                        world.update(*map);
                    const double ms = msSince(t);
                    if (world.statistics().builds > before)
                        return false;
                    const double mapMs = 1e3 * world.statistics().lastMapSeconds;
                    way.updateMs.push_back(ms);
                    way.mapMs.push_back(mapMs);
                    way.fieldMs.push_back(std::max(0.0, ms - mapMs));
                    return true;
                };
                const bool reused = measureUpdate(whole, wholeWorld, false);
                if (measureUpdate(following, followingWorld, true) && reused)
                    changed.push_back(double(followingWorld.statistics().lastChanged));
                else
                    ++builds;
                changes.clear();
            }
            const World rebuilt = makeWorld(*map, body, SpaceKind::SE2, options);
            ompl::base::State *state = rebuilt.si->allocState();
            auto sampler = rebuilt.si->allocStateSampler();
            for (int k = 0; k < 100000; ++k, ++compared)
            {
                sampler->sampleUniform(state);
                const bool valid = rebuilt.si->isValid(state);
                whole.differences += wholeWorld.world().si->isValid(state) != valid;
                following.differences += followingWorld.world().si->isValid(state) != valid;
            }
            rebuilt.si->freeState(state);
            std::printf("  run %d of %d done (%zu leaves)\n", run + 1, runs, map->getNumLeafNodes());
        }
        const std::string rule(100, '-');
        std::printf("\narcnav planning-world benchmark: %d frames of %d x %d into a %.2f m map (the demo's mapping "
                    "options), SE2 ground robot, one core, medians of %zu updates (%d runs; %zu frames with a field "
                    "build left out)\n%s\n",
                    frames, width, height, resolution, following.updateMs.size(), runs, builds, rule.c_str());
        for (const Way *way : {&whole, &following})
        {
            std::printf("update after a frame, %s\n", way->name);
            std::printf("  whole update (IncrementalWorld::update)         %8.2f ms\n", median(way->updateMs));
            std::printf("  of which the map (CollisionMap)                 %8.2f ms\n", median(way->mapMs));
            std::printf("  the rest: the field and the space               %8.2f ms\n", median(way->fieldMs));
            std::printf("  validity vs a world built on the final map: %zu differences in %zu states\n",
                        way->differences, compared);
        }
        std::printf("voxels changed per frame (obstacle status)         %8.0f\n", median(changed));
        std::printf("update from changes vs classifying the whole map: %.1fx faster\n%s\n",
                    median(whole.updateMs) / median(following.updateMs), rule.c_str());
        const std::size_t differences = whole.differences + following.differences;
        return differences == 0 ? 0 : 1;
    }

    auto measure = [&](bool clear)
    {
        Result r;
        DepthInsertOptions options;
        options.stride = 1;
        options.discretise = true;
        options.clearStride = clear ? 1 : 0;
        auto origin = [&](int i)
        {
            const Eigen::Vector3d o = poses[i].translation();
            return octomap::point3d(float(o.x()), float(o.y()), float(o.z()));
        };
        if (!mapperOnly)
        {
            // Untimed: both maps frame by frame, compared after every frame.
            auto ours = makeMap(model), plain = makeMap(model);
            Mapper mapper(*ours, model);
            for (int i = 0; i < frames; ++i)
            {
                mapper.insertDepthImage(images[i], K, poses[i], options);
                octomapInsert(*plain, frameClouds[i], origin(i), model.maxRange, clear);
                r.differing += differingLeaves(*ours, *plain);
                ++r.comparisons;
            }
            std::printf("  compared after each of %d frames\n", frames);
        }
        // Timed: each method inserts the whole sequence on its own (so that neither evicts the other's memory from
        // the caches between frames); the final maps are compared.
        for (int run = 0; run < runs; ++run)
        {
            auto ours = makeMap(model), plain = makeMap(model);
            Mapper mapper(*ours, model);
            for (int i = 0; i < frames; ++i)
            {
                const auto t = Clock::now();
                const std::clock_t c = std::clock();
                const InsertStats stats = mapper.insertDepthImage(images[i], K, poses[i], options);
                const double ms = msSince(t), cpu = 1e3 * double(std::clock() - c) / CLOCKS_PER_SEC;
                if (i > 0)
                {
                    r.oursMs.push_back(ms);
                    r.oursCpuMs.push_back(cpu);
                }
                r.beams.push_back(double(stats.beams));
            }
            if (!mapperOnly)
            {
                for (int i = 0; i < frames; ++i)
                {
                    const auto t = Clock::now();
                    octomapInsert(*plain, frameClouds[i], origin(i), model.maxRange, clear);
                    if (i > 0)
                        r.octomapMs.push_back(msSince(t));
                }
                r.differing += differingLeaves(*ours, *plain);
                ++r.comparisons;
                r.leaves = plain->getNumLeafNodes();
            }
            std::printf("  run %d of %d done\n", run + 1, runs);
        }
        return r;
    };

    std::printf("inserting, pixels without a return clear nothing ...\n");
    const Result none = measure(false);
    std::printf("inserting, +inf pixels clear to the max range (the demo's options) ...\n");
    const Result clearing = measure(true);

    const std::string rule(100, '-');
    std::printf(
        "\narcnav mapping benchmark: %d frames of %d x %d (every pixel), %.2f m voxels, range %.1f m, one core, "
        "median of %zu frames (%d runs, frame 1 left out)\n",
        frames, width, height, resolution, range, none.oursMs.size(), runs);
    std::printf("%s\n%-46s %10s %10s %12s %12s %8s\n%s\n", rule.c_str(), "per frame", "ms", "cpu ms", "OctoMap ms",
                "ours is", "beams", rule.c_str());
    auto row = [](const char *name, const Result &r)
    {
        const double ours = median(r.oursMs), plain = median(r.octomapMs);
        std::printf("%-46s %10.1f %10.1f %12.1f %11.2fx %8.0f\n", name, ours, median(r.oursCpuMs), plain, plain / ours,
                    median(r.beams));
    };
    row("no return: nothing (vs insertPointCloud)", none);
    row("+inf: clear to max range (vs OctoMap's steps)", clearing);
    std::printf("%s\ndiffering leaves (keys and log-odds, pruned maps, both ways): %zu in %zu comparisons; %zu in %zu "
                "comparisons with clearing\nleaves of the final map: %zu without clearing, %zu with\n%s\n",
                rule.c_str(), none.differing, none.comparisons, clearing.differing, clearing.comparisons, none.leaves,
                clearing.leaves, rule.c_str());
    return none.differing + clearing.differing == 0 ? 0 : 1;
}
