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

// The generated indoor worlds (issue 14's generator): reproducible from the seed, valid (every object inside the
// building, doorways open), and the free-space grid's answers (free, reachable, a closed room unreachable).

#include <random>

#include <gtest/gtest.h>

#include "arcnav/sim/IndoorWorlds.h"

using namespace arcnav::sim;

TEST(IndoorWorlds, TheSameSeedGivesTheSameWorldAndOthersDiffer)
{
    const IndoorWorld a = generateIndoorWorld(7), b = generateIndoorWorld(7), c = generateIndoorWorld(8);
    EXPECT_EQ(a.yaml, b.yaml);
    EXPECT_NE(a.yaml, c.yaml);
    EXPECT_EQ(a.world.boxes.size(), b.world.boxes.size());
    EXPECT_EQ(parseWorld(a.yaml).boxes.size(), a.world.boxes.size());
}

TEST(IndoorWorlds, EveryWorldIsFurnishedInsideItsWallsWithOpenDoorwaysAndFreeReachableEnds)
{
    const FootprintBody robot; // the demo's ground robot: radius 0.3 m, up to 1 m
    for (std::uint32_t seed = 1; seed <= 12; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const IndoorWorld g = generateIndoorWorld(seed);
        ASSERT_GE(g.rooms.size(), 1u);
        ASSERT_LE(g.rooms.size(), 3u);
        EXPECT_EQ(g.doorways.size(), g.rooms.size() - 1);
        for (const auto &r : g.rooms)
        {
            EXPECT_GE(r(2) - r(0), 6.0);
            EXPECT_LE(r(2) - r(0), 20.0);
            EXPECT_GE(r(3) - r(1), 6.0);
            EXPECT_LE(r(3) - r(1), 20.0);
        }
        // Every object within the outer walls (0.1 m thick around the rooms).
        const Eigen::Vector2d lo(-0.1 - 1e-6, -0.1 - 1e-6);
        const Eigen::Vector2d hi(g.rooms.back()(2) + 0.1 + 1e-6, g.rooms.back()(3) + 0.1 + 1e-6);
        for (const auto &box : g.world.boxes)
        {
            EXPECT_GE(box.center_world.x() - 0.5 * box.size.x(), lo.x() - 1.0) << box.name; // turned boxes: radius
            EXPECT_LE(box.center_world.x() + 0.5 * box.size.x(), hi.x() + 1.0) << box.name;
            EXPECT_GE(box.center_world.z() - 0.5 * box.size.z(), -1e-6) << box.name;
            EXPECT_LE(box.center_world.z() + 0.5 * box.size.z(), 2.5 + 1e-6) << box.name;
        }
        const auto bounds = g.world.bounds();
        EXPECT_GE(bounds.first.x(), lo.x());
        EXPECT_GE(bounds.first.y(), lo.y());
        EXPECT_LE(bounds.second.x(), hi.x());
        EXPECT_LE(bounds.second.y(), hi.y());
        EXPECT_GT(g.world.boxes.size() + g.world.cylinders.size(), 4u + 3u * g.doorways.size()); // furnished
        // Doorways are open for the robot: the two sides of each are connected through it.
        const FreeSpaceGrid grid(g.world, robot);
        for (const auto &d : g.doorways)
        {
            const Eigen::Vector2d west = d - Eigen::Vector2d(0.6, 0.0), east = d + Eigen::Vector2d(0.6, 0.0);
            EXPECT_TRUE(grid.isFree(d));
            EXPECT_TRUE(grid.reachable(west, east));
        }
        // Start and goal drawn as the batch command draws them are free for the body and reachable.
        std::mt19937 rng(seed);
        const auto start = grid.randomFree(rng);
        ASSERT_TRUE(start.has_value());
        const auto goal = grid.randomReachable(*start, rng);
        ASSERT_TRUE(goal.has_value());
        for (const auto &p : {*start, *goal})
            EXPECT_FALSE(g.world.collides(p.x(), p.y(), robot.radius - 0.05, robot.zMin, robot.zMax)) << p.transpose();
        EXPECT_TRUE(grid.reachable(*start, *goal));
    }
}

TEST(IndoorWorlds, ShelfBoardsAreOverhangsAboveTheRobotAndSomeWorldsHaveThem)
{
    int shelves = 0;
    for (std::uint32_t seed = 1; seed <= 12; ++seed)
        for (const auto &box : generateIndoorWorld(seed).world.boxes)
            if (box.name.find("_shelf") != std::string::npos)
            {
                ++shelves;
                EXPECT_GT(box.center_world.z() - 0.5 * box.size.z(), FootprintBody().zMax) << box.name;
            }
    EXPECT_GT(shelves, 0);
}

TEST(FreeSpaceGrid, AClosedRoomIsUnreachableFromOutside)
{
    // A 6 m room whose inner 1 m room has no door.
    const World world = parseWorld("objects:\n"
                                   "  - {type: room, name: outer, min: [0, 0], max: [6, 6]}\n"
                                   "  - {type: room, name: closet, min: [3, 3], max: [4, 4]}\n");
    const FreeSpaceGrid grid(world, FootprintBody{0.2, 0.02, 1.0}, 0.05);
    const Eigen::Vector2d outside(1.0, 1.0), inside(3.5, 3.5), elsewhere(5.0, 1.0);
    EXPECT_TRUE(grid.isFree(outside));
    EXPECT_TRUE(grid.isFree(inside));
    EXPECT_FALSE(grid.isFree(Eigen::Vector2d(3.0, 3.5))); // in the closet's wall
    EXPECT_TRUE(grid.reachable(outside, elsewhere));
    EXPECT_FALSE(grid.reachable(outside, inside));
    std::mt19937 rng(1);
    for (int i = 0; i < 20; ++i)
    {
        const auto p = grid.randomReachable(inside, rng);
        ASSERT_TRUE(p.has_value());
        EXPECT_TRUE(grid.reachable(inside, *p));
        EXPECT_GT(p->x(), 3.0);
        EXPECT_LT(p->x(), 4.0);
    }
}

TEST(Walkers, GeneratedWalkersStandAWhileWhereTheirRouteEndsThenWalkBack)
{
    const WalkerOptions options;
    int walkers = 0;
    for (std::uint32_t seed = 1; seed <= 6; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const IndoorWorld g = generateIndoorWorld(seed);
        const FreeSpaceGrid grid(g.world, FootprintBody());
        std::mt19937 rng(seed);
        const auto start = grid.randomFree(rng);
        ASSERT_TRUE(start.has_value());
        const auto goal = grid.randomReachable(*start, rng);
        ASSERT_TRUE(goal.has_value());
        for (const CrossingPerson &p : generateWalkers(g.world, *start, *goal, rng, options))
        {
            SCOPED_TRACE(p.name);
            ++walkers;
            ASSERT_GE(p.route.size(), 2u);
            // Over five minutes after it sets off: it never stands longer than a pause, it reaches the end of its
            // route and comes back to where it set off.
            const double dt = 0.1;
            double stood = 0.0, longest = 0.0;
            bool reachedEnd = false, back = false;
            Eigen::Vector2d last = p.position(p.startTime);
            for (double t = p.startTime + dt; t < p.startTime + 300.0; t += dt)
            {
                const Eigen::Vector2d at = p.position(t);
                stood = (at - last).norm() < 1e-9 ? stood + dt : 0.0;
                longest = std::max(longest, stood);
                last = at;
                reachedEnd = reachedEnd || (at - p.route.back()).norm() < 1e-6;
                back = back || (reachedEnd && (at - p.route.front()).norm() < 1e-6);
            }
            EXPECT_LE(longest, std::max(options.maxEndPause, options.maxPause) + 2.0 * dt);
            EXPECT_TRUE(reachedEnd);
            EXPECT_TRUE(back);
        }
    }
    EXPECT_GE(walkers, 10);
}

TEST(Walkers, NoWalkerStandsWhereTheRobotStartsBeforeItSetsOff)
{
    // Small rooms, where a walker between random places often begins near the start: it stands there from power-on
    // until it sets off, and nobody stands where a robot is parked.
    IndoorWorldOptions small;
    small.maxRooms = 1;
    small.maxRoomSize = 6.0;
    WalkerOptions options;
    options.count = 6;
    int walkers = 0;
    for (std::uint32_t seed = 1; seed <= 40; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const IndoorWorld g = generateIndoorWorld(seed, small);
        const FreeSpaceGrid grid(g.world, FootprintBody());
        std::mt19937 rng(seed);
        const auto start = grid.randomFree(rng);
        ASSERT_TRUE(start.has_value());
        const auto goal = grid.randomReachable(*start, rng);
        if (!goal)
            continue;
        for (const CrossingPerson &p : generateWalkers(g.world, *start, *goal, rng, options))
        {
            ++walkers;
            EXPECT_GE((p.position(0.0) - *start).norm(), options.startClearance) << p.name;
        }
    }
    EXPECT_GE(walkers, 100);
}
