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

// The planning demo: 2BIT* (from the planner registry) through a 3D world of boxes (a room with shelves, a table and a
// wall with a doorway), printing the time to the first solution, the cost over time and the final path.
//
//   arcnav_plan3d [--time SECONDS] [--seed N] [--strategy nearest|random|mixed|adaptive] [--csv FILE]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/planners/PlannerRegistry.h"

#include "arcnav/common/Box.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    // A 10 m x 6 m x 3 m room: a wall at x = 5 with a doorway, a table, shelves and a pillar.
    std::vector<arcnav::Box> makeWorld()
    {
        using arcnav::Box;
        return {
            Box::fromCorners({4.9, 0.0, 0.0}, {5.1, 2.5, 3.0}, "wall, left of the doorway"),
            Box::fromCorners({4.9, 3.5, 0.0}, {5.1, 6.0, 3.0}, "wall, right of the doorway"),
            Box::fromCorners({4.9, 2.5, 2.2}, {5.1, 3.5, 3.0}, "lintel above the doorway"),
            Box::fromCorners({1.5, 1.5, 0.7}, {3.5, 4.5, 0.8}, "table top"),
            Box::fromCorners({7.0, 0.0, 0.0}, {7.5, 4.0, 2.0}, "shelf"),
            Box::fromCorners({8.0, 4.5, 0.0}, {8.6, 5.1, 3.0}, "pillar"),
        };
    }

    struct Options
    {
        double time = 2.0;
        unsigned long seed = 0;
        std::string strategy = "mixed";
        std::string csv;
    };

    Options parse(int argc, char **argv)
    {
        Options options;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string
            {
                if (i + 1 >= argc)
                    throw std::invalid_argument("option " + arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--time")
                options.time = std::stod(value());
            else if (arg == "--seed")
                options.seed = std::stoul(value());
            else if (arg == "--strategy")
                options.strategy = value();
            else if (arg == "--csv")
                options.csv = value();
            else if (arg == "--help" || arg == "-h")
            {
                std::cout << "usage: arcnav_plan3d [--time SECONDS] [--seed N] "
                             "[--strategy nearest|random|mixed|adaptive] [--csv FILE]\n";
                std::exit(0);
            }
            else
                throw std::invalid_argument("unknown option '" + arg + "' (see --help)");
        }
        if (!(options.time > 0.0))
            throw std::invalid_argument("--time must be positive");
        return options;
    }

    // The room as a 3D state space: the robot's sphere against the boxes, from under the table's far side to high up
    // behind the shelf, path length.
    og::SimpleSetupPtr makeSetup(const std::vector<arcnav::Box> &world, double robotRadius)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(3);
        ob::RealVectorBounds bounds(3);
        bounds.setLow(0, 0.0), bounds.setHigh(0, 10.0);
        bounds.setLow(1, 0.0), bounds.setHigh(1, 6.0);
        bounds.setLow(2, 0.0), bounds.setHigh(2, 3.0);
        space->setBounds(bounds);
        auto setup = std::make_shared<og::SimpleSetup>(space);
        setup->setStateValidityChecker(
            [world, robotRadius](const ob::State *state)
            {
                const double *p = state->as<ob::RealVectorStateSpace::StateType>()->values;
                for (const arcnav::Box &box : world)
                    if (box.contains(Eigen::Vector3d(p[0], p[1], p[2]), robotRadius))
                        return false;
                return true;
            });
        setup->getSpaceInformation()->setStateValidityCheckingResolution(0.005);
        ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
        start[0] = 0.5, start[1] = 3.0, start[2] = 0.3; // under the table's far side
        goal[0] = 9.5, goal[1] = 1.0, goal[2] = 2.5;    // high up behind the shelf
        setup->setStartAndGoalStates(start, goal);
        setup->setOptimizationObjective(
            std::make_shared<ob::PathLengthOptimizationObjective>(setup->getSpaceInformation()));
        return setup;
    }

    void printResults(og::SimpleSetup &setup, const ob::Planner &planner,
                      const std::vector<std::pair<double, double>> &progress)
    {
        const ob::ProblemDefinitionPtr pdef = setup.getProblemDefinition();
        const double bound = setup.getSpaceInformation()->distance(pdef->getStartState(0),
                                                                   pdef->getGoal()->as<ob::GoalState>()->getState());
        std::printf("time to first solution: %.4f s (cost %.4f m; straight-line lower bound %.4f m)\n",
                    progress.front().first, progress.front().second, bound);
        std::printf("cost over time:\n");
        for (const auto &[t, cost] : progress)
            std::printf("  %8.4f s  %.4f m\n", t, cost);

        auto &path = setup.getSolutionPath();
        std::printf("final path (%zu states, cost %.4f m):\n", path.getStateCount(),
                    path.cost(setup.getOptimizationObjective()).value());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *p = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            std::printf("  %.3f %.3f %.3f\n", p[0], p[1], p[2]);
        }
        ob::PlannerData data(setup.getSpaceInformation());
        planner.getPlannerData(data);
        for (const auto &[name, fn] : planner.getPlannerProgressProperties())
            std::printf("%-32s %s\n", name.c_str(), fn().c_str());
    }

    bool writeCsv(const std::string &file, const og::PathGeometric &path)
    {
        std::ofstream out(file);
        if (!out)
            return false;
        out << "x,y,z\n";
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            const double *p = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
            out << p[0] << "," << p[1] << "," << p[2] << "\n";
        }
        return true;
    }
} // namespace

int main(int argc, char **argv)
{
    Options options;
    try
    {
        options = parse(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::cerr << "arcnav_plan3d: " << e.what() << "\n";
        return 2;
    }
    if (options.seed != 0)
        ompl::RNG::setSeed(options.seed);
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

    const std::vector<arcnav::Box> world = makeWorld();
    const double robotRadius = 0.2;
    const og::SimpleSetupPtr setup = makeSetup(world, robotRadius);
    ob::PlannerPtr planner;
    try
    {
        planner = arcnav::planners::makePlanner("BITstar2", setup->getSpaceInformation(),
                                                {{"connection_strategy", options.strategy}});
    }
    catch (const std::exception &e)
    {
        std::cerr << "arcnav_plan3d: --strategy: " << e.what() << "\n";
        return 2;
    }
    setup->setPlanner(planner);
    setup->setup();

    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::pair<double, double>> progress;
    setup->getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost)
        {
            const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            progress.emplace_back(t, cost.value());
        });

    std::printf("2BIT* (%s) in a 10 x 6 x 3 m room, %zu boxes, robot radius %.2f m, %.1f s budget\n",
                options.strategy.c_str(), world.size(), robotRadius, options.time);
    const ob::PlannerStatus status = setup->solve(options.time);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::printf("no solution: %s\n", status.asString().c_str());
        return 1;
    }
    printResults(*setup, *planner, progress);
    if (!options.csv.empty() && !writeCsv(options.csv, setup->getSolutionPath()))
    {
        std::cerr << "arcnav_plan3d: cannot write --csv " << options.csv << "\n";
        return 2;
    }
    return 0;
}
