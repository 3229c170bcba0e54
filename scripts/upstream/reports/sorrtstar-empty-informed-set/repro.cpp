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

// SORRT* does not return from solve() once its solution is the straight line from start to goal: its ordered
// informed sampler loops for ever looking for a sample better than that cost (OMPL 1.5.2 and 2.0.2). Build and run
// against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while the fault shows, "FIXED: ..." and exits 0 once it does not. The solve runs in
// a child process, stopped after 5 s.

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <memory>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0)
    {
        alarm(5);
        ompl::RNG::setSeed(1);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        og::SimpleSetup setup(space);
        setup.setStateValidityChecker([](const ob::State *) { return true; }); // no obstacle
        ob::ScopedState<> start(space), goal(space);
        start[0] = start[1] = 0.1;
        goal[0] = goal[1] = 0.9;
        setup.setStartAndGoalStates(start, goal);
        setup.setOptimizationObjective(
            std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation()));
        auto planner = std::make_shared<og::SORRTstar>(setup.getSpaceInformation());
        planner->setRange(2.0); // a range longer than the square: the first path is the straight line
        setup.setPlanner(planner);
        setup.solve(0.2);
        std::printf("solve(0.2 s) returned, cost %.6f\n", setup.getSolutionPath().length());
        std::fflush(stdout);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    {
        std::printf("FAULT: SORRTstar::solve(0.2 s) had not returned after 5 s\n");
        return 1;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
        std::printf("FAULT: SORRTstar::solve(0.2 s) did not end normally\n");
        return 1;
    }
    std::printf("FIXED: SORRTstar::solve(0.2 s) returned\n");
    return 0;
}
