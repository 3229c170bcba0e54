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

// BLIT* and the planner life cycle ompl::tools::Benchmark uses (OMPL 2.0.2): clear() before setup() crashes, and so
// does a second query after clear(). Build and run against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while a fault shows, "FIXED: ..." and exits 0 once none does, "SKIP: ..." and exits
// 77 where OMPL has no BLIT*. Each case runs in a child process, so that a crash is observed, not suffered.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#if __has_include(<ompl/geometric/planners/lazyinformedtrees/BLITstar.h>)
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The unit square without the disc of radius 0.2 at its centre; with queries, three queries across it with clear()
// between them, as ompl::tools::Benchmark clears a planner before every run; without, clear() before any setup().
static void run(bool queries)
{
    ompl::RNG::setSeed(1);
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        [](const ob::State *state)
        {
            const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return (x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5) > 0.04;
        });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    og::BLITstar planner(si);
    planner.setProblemDefinition(pdef);
    if (!queries)
    {
        planner.clear();
        return;
    }
    const double ends[3][4] = {{0.1, 0.1, 0.9, 0.9}, {0.9, 0.1, 0.1, 0.9}, {0.1, 0.5, 0.9, 0.5}};
    ob::ScopedState<> start(space), goal(space);
    for (int q = 0; q < 3; ++q)
    {
        start[0] = ends[q][0], start[1] = ends[q][1], goal[0] = ends[q][2], goal[1] = ends[q][3];
        pdef->setStartAndGoalStates(start, goal);
        if (q == 0)
            planner.setup();
        else
            planner.clear();
        pdef->clearSolutionPaths();
        planner.solve(ob::timedPlannerTerminationCondition(0.1));
    }
}

// Runs one case in a child process; returns whether it ended normally.
static bool survives(const char *name, bool queries)
{
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0)
    {
        run(queries);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
    std::printf("%s: %s\n", name, ok ? "ok" : WIFSIGNALED(status) ? "killed by a signal" : "failed");
    return ok;
}

int main()
{
    bool ok = survives("clear() before setup()", false);
    ok = survives("setup(), then three queries with clear() between them", true) && ok;
    if (!ok)
    {
        std::printf("FAULT: BLIT* crashes in the clear and repeated-query life cycle\n");
        return 1;
    }
    std::printf("FIXED: every case ends normally\n");
    return 0;
}
#else
int main()
{
    std::printf("SKIP: this OMPL has no BLIT*\n");
    return 77;
}
#endif
