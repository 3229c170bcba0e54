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

#include "arcnav/problems/MapProblems.h"

#include <cmath>
#include <fstream>
#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>

#include <arcnav/common/Error.h>
#include <arcnav/world/StateSpaces.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace problems
    {
        std::shared_ptr<octomap::OcTree> voxelizeWorld(const sim::World &world, double resolution)
        {
            if (!(resolution >= 0.01 && resolution <= 1.0))
                throw std::invalid_argument("resolution: expected a voxel size in [0.01, 1] m, got " +
                                            std::to_string(resolution));
            if (world.boxes.empty() && world.cylinders.empty() && world.meshes.empty())
                throw std::invalid_argument("world '" + world.name + "': expected at least one box, cylinder or mesh");
            sim::World solids = world;
            solids.people.clear(); // moving obstacles are not part of a static map
            const auto [lo, hi] = solids.bounds();

            auto tree = std::make_shared<octomap::OcTree>(resolution);
            // Voxel (key) centres covering [lo, hi] (z from 0: the floor is the plane z = 0).
            const octomap::OcTreeKey kLo = tree->coordToKey(lo.x(), lo.y(), std::max(0.0, lo.z()) + 1e-9);
            const octomap::OcTreeKey kHi = tree->coordToKey(hi.x(), hi.y(), hi.z() - 1e-9);
            const double half = 0.5 * resolution;
            const double reach = half * std::sqrt(2.0); // horizontal half-diagonal of a voxel
            octomap::OcTreeKey key;
            for (key[0] = kLo[0]; key[0] <= kHi[0]; ++key[0])
                for (key[1] = kLo[1]; key[1] <= kHi[1]; ++key[1])
                {
                    for (key[2] = kLo[2]; key[2] <= kHi[2]; ++key[2])
                    {
                        const octomap::point3d c = tree->keyToCoord(key);
                        const bool occupied = solids.clearance(c.x(), c.y(), c.z() - half, c.z() + half) < reach;
                        tree->updateNode(key, occupied, true);
                    }
                    if (solids.floor)
                    {
                        octomap::OcTreeKey below = key;
                        below[2] = tree->coordToKey(0.0, 0.0, -half)[2];
                        tree->updateNode(below, true, true);
                    }
                }
            tree->updateInnerOccupancy();
            tree->prune();
            return tree;
        }

        Problem makeMapProblem(const octomap::OcTree &map, const MapProblemOptions &options, const std::string &name)
        {
            WorldOptions worldOptions;
            SpaceKind kind;
            Body body = Body::point();
            try
            {
                kind = parseSpaceKind(options.space, "space");
                worldOptions.engine = parseEngineKind(options.engine, "engine");
                worldOptions.unknown = parseUnknownPolicy(options.unknown, "unknown");
                worldOptions.margin = options.margin;
                worldOptions.height = options.height;
                body = Body::parse(options.robot, "robot");
            }
            catch (const Error &e)
            {
                throw std::invalid_argument(e.what());
            }

            World world;
            try
            {
                world = makeWorld(map, body, kind, worldOptions);
            }
            catch (const Error &e)
            {
                throw std::invalid_argument(e.what());
            }
            Problem p;
            p.name = name;
            p.setup = std::make_shared<og::SimpleSetup>(world.si);
            ob::ScopedState<> start(world.si);
            ob::ScopedState<> goal(world.si);
            auto set = [kind](const std::vector<double> &values, ob::State *state, const char *what)
            {
                try
                {
                    setState(kind, values, state, what);
                }
                catch (const Error &e)
                {
                    throw std::invalid_argument(e.what());
                }
            };
            set(options.start, start.get(), "start");
            set(options.goal, goal.get(), "goal");
            const std::string bodyText = body.describe() + " in " + toString(kind);
            for (const auto &[state, what] : {std::make_pair(start.get(), "start"), std::make_pair(goal.get(), "goal")})
            {
                if (!world.si->satisfiesBounds(state))
                    throw std::invalid_argument(std::string(what) +
                                                ": expected a pose inside the map's known bounds; it is outside");
                if (!world.si->isValid(state))
                    throw std::invalid_argument(std::string(what) + ": expected a collision-free pose; the " +
                                                bodyText + " collides with an occupied or unknown voxel there");
            }
            p.setup->setStartAndGoalStates(start, goal);
            p.setup->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(world.si));
            p.setup->setup();
            return p;
        }
    } // namespace problems
} // namespace arcnav
