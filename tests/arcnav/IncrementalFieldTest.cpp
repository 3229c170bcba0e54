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

// The distance field updated in place after the map changes answers as one rebuilt on the changed map.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <ompl/util/RandomNumbers.h>

#include "TestWorlds.h"
#include "arcnav/common/Error.h"
#include "arcnav/mapping/Mapper.h"
#include "arcnav/world/CollisionMap.h"
#include "arcnav/world/DistanceFieldEngine.h"
#include "arcnav/world/FclEngine.h"
#include "arcnav/world/IncrementalWorld.h"
#include "arcnav/world/StateSpaces.h"

using namespace arcnav;

namespace
{
    /** Sets every voxel of the box [lo, hi] to \e occupied in \e tree and lists the changes. */
    void setBox(octomap::OcTree &tree, const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, bool occupied,
                std::vector<VoxelChange> &changes)
    {
        const double r = tree.getResolution();
        for (double x = lo.x() + r / 2; x < hi.x(); x += r)
            for (double y = lo.y() + r / 2; y < hi.y(); y += r)
                for (double z = lo.z() + r / 2; z < hi.z(); z += r)
                {
                    const octomap::OcTreeKey key = tree.coordToKey(float(x), float(y), float(z));
                    tree.setNodeValue(key, occupied ? 2.0f : -2.0f);
                    changes.push_back({key, occupied});
                }
    }

    /** A frame of a sensor in a 4 x 4 x 2 m room with two boxes: returns on the walls, the floor and the boxes'
        faces seen from \e origin (no occlusion: beams also cross the boxes and clear parts of them, so voxels flip
        between free and occupied from frame to frame), in the sensor frame at \e origin. */
    PointCloud roomFrame(ompl::RNG &rng, const Eigen::Vector3d &origin, int points)
    {
        const Eigen::AlignedBox3d boxes[2] = {{Eigen::Vector3d(0.6, -0.4, 0.0), Eigen::Vector3d(1.2, 0.3, 0.7)},
                                              {Eigen::Vector3d(-1.3, 0.5, 0.0), Eigen::Vector3d(-0.8, 1.4, 1.1)}};
        PointCloud cloud;
        for (int i = 0; i < points; ++i)
        {
            Eigen::Vector3d p;
            const int what = rng.uniformInt(0, 9);
            if (what < 4) // a box face
            {
                const Eigen::AlignedBox3d &b = boxes[what % 2];
                p = Eigen::Vector3d(rng.uniformReal(b.min().x(), b.max().x()),
                                    rng.uniformReal(b.min().y(), b.max().y()),
                                    rng.uniformReal(b.min().z(), b.max().z()));
                const int axis = rng.uniformInt(0, 2);
                p[axis] = rng.uniformBool() ? b.min()[axis] : b.max()[axis];
            }
            else // a wall, the floor or the ceiling
            {
                p = Eigen::Vector3d(rng.uniformReal(-2.0, 2.0), rng.uniformReal(-2.0, 2.0), rng.uniformReal(0.0, 2.0));
                const int axis = rng.uniformInt(0, 2);
                p[axis] = axis == 2 ? (rng.uniformInt(0, 3) == 0 ? 1.99 : 0.01) : (rng.uniformBool() ? -1.99 : 1.99);
            }
            cloud.push_back(p - origin);
        }
        return cloud;
    }

    Eigen::Isometry3d at(const Eigen::Vector3d &origin)
    {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = origin;
        return T;
    }

    /** -1 unknown, else 0 below the threshold, 1 at it, 2 above: octomap's two tests (>=, >) at once. */
    int voxelClass(const octomap::OcTree &tree, const octomap::OcTreeKey &key)
    {
        const octomap::OcTreeNode *n = tree.search(key);
        if (n == nullptr)
            return -1;
        const float t = tree.getOccupancyThresLog();
        return int(n->getLogOdds() >= t) + int(n->getLogOdds() > t);
    }

    /** The two planning worlds a robot's map serves: a ground robot (unknown space free, as with hidden space) and
        a flying one (unknown space occupied), 5 cm margin, SE2 at 5 cm up. */
    struct WorldCase
    {
        SpaceKind kind;
        UnknownPolicy unknown;
        const char *name;

        WorldOptions options() const
        {
            WorldOptions o;
            o.unknown = unknown;
            o.margin = 0.05;
            o.height = 0.05;
            return o;
        }
    };
    const WorldCase worldCases[] = {{SpaceKind::SE2, UnknownPolicy::Free, "SE2, unknown free"},
                                    {SpaceKind::SE3, UnknownPolicy::Occupied, "SE3, unknown occupied"}};

    Eigen::Isometry3d randomPose(ompl::RNG &rng)
    {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() =
            Eigen::Vector3d(rng.uniformReal(-1.9, 1.9), rng.uniformReal(-1.9, 1.9), rng.uniformReal(0.1, 1.9));
        double q[4];
        rng.quaternion(q);
        T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
        return T;
    }
} // namespace

TEST(IncrementalField, UpdatedFieldEqualsTheRebuiltOneAndStaysConservative)
{
    const auto source = arcnav_test::boxWorld();
    octomap::OcTree tree(*source);
    const Body body = Body::sphereSet({{{0.15, 0, 0}, 0.15}, {{-0.15, 0, 0.1}, 0.2}});
    DistanceFieldOptions options;
    options.window = Eigen::AlignedBox3d(Eigen::Vector3d(-2.4, -2.4, -0.4), Eigen::Vector3d(2.4, 2.4, 2.4));
    options.incremental = true;
    DistanceFieldEngine updated(std::make_shared<const CollisionMap>(tree, UnknownPolicy::Occupied), body, 0.05,
                                options);
    DistanceFieldOptions rebuilt = options;
    rebuilt.incremental = false;

    ompl::RNG rng(11);
    std::size_t compared = 0, queried = 0, changedTotal = 0;
    for (int frame = 0; frame < 6; ++frame)
    {
        // A "frame": boxes appear (an obstacle seen), others vanish (space seen free), inside the room.
        std::vector<VoxelChange> changes;
        for (int k = 0; k < 3; ++k)
        {
            const Eigen::Vector3d lo(rng.uniformReal(-1.9, 1.4), rng.uniformReal(-1.9, 1.4), rng.uniformReal(0.0, 1.5));
            const Eigen::Vector3d size(rng.uniformReal(0.1, 0.5), rng.uniformReal(0.1, 0.5), rng.uniformReal(0.1, 0.5));
            setBox(tree, lo, lo + size, k != 2, changes);
        }
        if (frame == 3) // the original box cleared away
            setBox(tree, {0.7, -0.3, 0.2}, {1.3, 0.3, 0.8}, false, changes);
        changedTotal += updated.update(changes);

        const auto map = std::make_shared<const CollisionMap>(tree, UnknownPolicy::Occupied);
        const DistanceFieldEngine fresh(map, body, 0.05, rebuilt);
        const FclEngine exact(map, body, 0.05);
        ASSERT_EQ(fresh.size(), updated.size());
        int differences = 0, falseFree = 0, exactFree = 0;
        for (int i = 0; i < 100000 / 6 + 1; ++i)
        {
            const Eigen::Vector3d p(rng.uniformReal(-2.3, 2.3), rng.uniformReal(-2.3, 2.3), rng.uniformReal(-0.3, 2.3));
            differences += updated.lowerBoundDistance(p) != fresh.lowerBoundDistance(p);
            ++compared;
        }
        for (int i = 0; i < 3000; ++i)
        {
            const Eigen::Isometry3d T = randomPose(rng);
            const bool free = updated.isFree(T), e = exact.isFree(T);
            differences += free != fresh.isFree(T);
            falseFree += free && !e;
            exactFree += e;
            ++queried;
        }
        EXPECT_EQ(differences, 0) << "frame " << frame;
        EXPECT_EQ(falseFree, 0) << "frame " << frame;
        EXPECT_GT(exactFree, 500) << "frame " << frame;
    }
    EXPECT_GE(compared, 100000u);
    EXPECT_GT(changedTotal, 100u);
    // Changes outside the window and changes to what is already there do nothing.
    std::vector<VoxelChange> none{{tree.coordToKey(10.0f, 10.0f, 1.0f), true}};
    EXPECT_EQ(updated.update(none), 0u);
    none = {{tree.coordToKey(-1.95f, -1.95f, 1.95f), false}}; // free already
    EXPECT_EQ(updated.update(none), 0u);
}

TEST(IncrementalField, UpdateNeedsAnIncrementalEngine)
{
    const auto map = std::make_shared<const CollisionMap>(*arcnav_test::boxWorld(), UnknownPolicy::Occupied);
    DistanceFieldEngine engine(map, Body::sphere(0.2));
    EXPECT_THROW(engine.update({}), std::logic_error);
}

TEST(IncrementalWorld, FollowsAGrowingMapAsARebuiltWorldDoes)
{
    // A robot's map: a known free region that grows as it explores, obstacles seen and cleared inside it.
    const Body body = Body::sphereSet({{{0.0, 0.0, 0.25}, 0.25}, {{0.1, 0.0, 0.6}, 0.2}});
    for (const WorldCase &c : worldCases)
    {
        SCOPED_TRACE(c.name);
        octomap::OcTree tree(0.1);
        arcnav_test::fill(tree, {-1, -1, 0}, {1, 1, 2}, false);
        const WorldOptions options = c.options();
        IncrementalWorld live(body, c.kind, options, 1.0);
        EXPECT_THROW(live.world(), std::logic_error);

        ompl::RNG rng(5);
        std::size_t compared = 0, changed = 0;
        int differences = 0;
        for (int frame = 0; frame < 8; ++frame)
        {
            if (frame == 3) // explored a little further: inside the window's growth
                arcnav_test::fill(tree, {1, -1, 0}, {1.6, 1, 2}, false);
            if (frame == 6) // far beyond it: the field is built again
                arcnav_test::fill(tree, {1.6, -1, 0}, {4.0, 1, 2}, false);
            double x0, y0, z0, x1, y1, z1;
            tree.getMetricMin(x0, y0, z0);
            tree.getMetricMax(x1, y1, z1);
            for (int k = 0; k < 3; ++k)
            {
                const Eigen::Vector3d lo(rng.uniformReal(x0, x1 - 0.4), rng.uniformReal(y0, y1 - 0.4),
                                         rng.uniformReal(0.0, 0.8));
                const Eigen::Vector3d size(rng.uniformReal(0.1, 0.4), rng.uniformReal(0.1, 0.4), 0.3);
                arcnav_test::fill(tree, lo, lo + size, k != 2);
            }
            tree.updateInnerOccupancy();
            const World &updated = live.update(tree);
            changed += live.statistics().lastChanged;

            const World rebuilt = makeWorld(tree, body, c.kind, options);
            ompl::base::State *state = rebuilt.si->allocState();
            auto sampler = rebuilt.si->allocStateSampler();
            int valid = 0;
            for (int i = 0; i < 5000; ++i)
            {
                sampler->sampleUniform(state);
                const bool v = rebuilt.si->isValid(state);
                differences += updated.si->isValid(state) != v;
                valid += v;
                ++compared;
            }
            rebuilt.si->freeState(state);
            EXPECT_GT(valid, 500) << "frame " << frame;
            EXPECT_EQ(updated.map->bounds().max(), rebuilt.map->bounds().max());
        }
        EXPECT_EQ(differences, 0);
        EXPECT_EQ(compared, 40000u);
        EXPECT_EQ(live.statistics().builds, 2u);
        EXPECT_EQ(live.statistics().updates, 6u);
        EXPECT_GT(changed, 100u);
        EXPECT_EQ(&live.world(), &live.update(tree));
        EXPECT_EQ(live.statistics().lastChanged, 0u); // nothing changed since
    }
    EXPECT_THROW(IncrementalWorld(body, SpaceKind::SE2, WorldOptions(), -1.0), Error);
}

TEST(MapChanges, TheMapperLogsExactlyTheVoxelsWhoseClassItChanged)
{
    octomap::OcTree tree(0.1);
    Mapper mapper(tree);
    MapChanges changes;
    mapper.recordChanges(&changes);
    ompl::RNG rng(3);
    std::size_t logged = 0, flips = 0;
    for (int frame = 0; frame < 6; ++frame)
    {
        const octomap::OcTree before(tree);
        const Eigen::Vector3d origin(rng.uniformReal(-1.5, 1.5), rng.uniformReal(-1.5, 1.5), rng.uniformReal(0.3, 1.5));
        mapper.insertPointCloud(roomFrame(rng, origin, 3000), at(origin));
        // Every voxel the frame changed, from the trees: the mapper never prunes, so leaves are voxels.
        std::vector<octomap::OcTreeKey> expected;
        for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
        {
            ASSERT_EQ(it.getDepth(), tree.getTreeDepth());
            if (voxelClass(before, it.getKey()) != voxelClass(tree, it.getKey()))
                expected.push_back(it.getKey());
        }
        ASSERT_EQ(changes.size(), expected.size()) << "frame " << frame;
        octomap::KeySet seen;
        for (const MapChange &c : changes)
        {
            ASSERT_TRUE(seen.insert(c.key).second) << "a voxel logged twice in one frame";
            ASSERT_NE(voxelClass(before, c.key), voxelClass(tree, c.key));
            EXPECT_EQ(c.wasKnown, before.search(c.key) != nullptr);
            if (c.wasKnown)
            {
                EXPECT_EQ(c.before, before.search(c.key)->getLogOdds());
                ++flips;
            }
            EXPECT_EQ(c.after, tree.search(c.key)->getLogOdds());
        }
        logged += changes.size();
        changes.clear();
    }
    EXPECT_GT(logged, 1000u);
    EXPECT_GT(flips, 10u); // known voxels crossed the threshold too, not only new ones
    mapper.recordChanges(nullptr);
    mapper.insertPointCloud(roomFrame(rng, Eigen::Vector3d(0, 0, 1), 100), at(Eigen::Vector3d(0, 0, 1)));
    EXPECT_TRUE(changes.empty());
}

TEST(MapChanges, AWorldFollowingTheMapsChangesAnswersAsOneBuiltAnew)
{
    // A robot maps a room frame by frame, the planning map overrides a few voxels (hidden space made occupied,
    // one made free) that change from frame to frame; the world updated from the map's changes answers as a world
    // built on the map from scratch, its map has the same obstacles and bounds, and it never calls free what FCL
    // calls in collision.
    const Body body = Body::sphereSet({{{0.0, 0.0, 0.25}, 0.2}, {{0.1, 0.0, 0.6}, 0.2}});
    for (const WorldCase &c : worldCases)
    {
        SCOPED_TRACE(c.name);
        octomap::OcTree tree(0.1);
        Mapper mapper(tree);
        MapChanges changes;
        mapper.recordChanges(&changes);
        const WorldOptions options = c.options();
        IncrementalWorld live(body, c.kind, options, 1.0);
        ompl::RNG rng(8);
        std::size_t compared = 0, changed = 0;
        int differences = 0, falseFree = 0, obstacleDifferences = 0;
        for (int frame = 0; frame < 10; ++frame)
        {
            const Eigen::Vector3d origin(rng.uniformReal(-1.5, 1.5), rng.uniformReal(-1.5, 1.5),
                                         rng.uniformReal(0.3, 1.5));
            mapper.insertPointCloud(roomFrame(rng, origin, 2000), at(origin));
            if (frame == 0)
            {
                const World &first = live.update(tree, changes); // classifies the whole map
                EXPECT_EQ(live.statistics().builds, 1u);
                EXPECT_EQ(&first, &live.world());
                changes.clear();
                continue;
            }
            // Overrides: a block of voxels (some unknown, some known) occupied, one voxel freed, a part of them
            // kept from the frame before.
            std::vector<VoxelChange> overrides;
            for (int k = 0; k < 40; ++k)
                overrides.push_back(
                    {tree.coordToKey(float(rng.uniformReal(-2.5, 2.5)), float(rng.uniformReal(-2.5, 2.5)),
                                     float(rng.uniformReal(0.0, 1.0))),
                     k != 0});
            const World &updated = live.update(tree, changes, overrides);
            changes.clear();
            changed += live.statistics().lastChanged;

            const auto fresh = std::make_shared<const CollisionMap>(tree, c.unknown, overrides);
            const World rebuiltWithOverrides = makeWorld(
                fresh, std::make_shared<const DistanceFieldEngine>(fresh, body, options.margin), body, c.kind, options);
            EXPECT_EQ(updated.map->bounds().min(), fresh->bounds().min()) << "frame " << frame;
            EXPECT_EQ(updated.map->bounds().max(), fresh->bounds().max()) << "frame " << frame;
            for (double x = -2.45; x < 2.5; x += 0.1)
                for (double y = -2.45; y < 2.5; y += 0.1)
                    for (double z = 0.05; z < 2.0; z += 0.1)
                        obstacleDifferences += updated.map->isObstacle({x, y, z}) != fresh->isObstacle({x, y, z});
            const FclEngine exact(fresh, body, options.margin);
            ompl::base::State *state = rebuiltWithOverrides.si->allocState();
            auto sampler = rebuiltWithOverrides.si->allocStateSampler();
            for (int i = 0; i < 100000 / 9 + 1; ++i)
            {
                sampler->sampleUniform(state);
                const bool v = rebuiltWithOverrides.si->isValid(state);
                const bool u = updated.si->isValid(state);
                differences += u != v;
                if (u && i % 10 == 0)
                    falseFree += !exact.isFree(poseFromState(c.kind, state, options.height));
                ++compared;
            }
            rebuiltWithOverrides.si->freeState(state);
        }
        EXPECT_EQ(obstacleDifferences, 0);
        EXPECT_EQ(differences, 0);
        EXPECT_EQ(falseFree, 0);
        EXPECT_GE(compared, 100000u);
        EXPECT_EQ(live.statistics().builds, 1u); // the room stays inside the window
        EXPECT_GT(changed, 100u);
    }
}
