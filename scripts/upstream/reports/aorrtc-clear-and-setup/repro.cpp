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

// AORRTC and the planner life cycle ompl::tools::Benchmark uses (OMPL 2.0.2): destroying or clearing an AORRTC that was
// never set up, and solve() after clear(), crash. Build and run against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while a fault shows, "FIXED: ..." and exits 0 once none does, "SKIP: ..." and exits
// 77 where OMPL has no AORRTC. Each case runs in a child process, so that a crash is observed, not suffered.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

#if __has_include(<ompl/geometric/planners/rrt/AORRTC.h>)
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/AORRTC.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

// The unit square without the square (0.3, 0.7)^2, from (0.1, 0.1) to (0.9, 0.9).
static og::SimpleSetup problem()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker(
        [](const ob::State *state)
        {
            const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return !(x[0] > 0.3 && x[0] < 0.7 && x[1] > 0.3 && x[1] < 0.7);
        });
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    setup.setStartAndGoalStates(start, goal);
    return setup;
}

// Runs one case in a child process; returns whether it ended normally.
static bool survives(const char *name, void (*run)())
{
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0)
    {
        run();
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
    bool ok = survives("destroyed without setup()", [] { og::AORRTC planner(problem().getSpaceInformation()); });
    ok = survives("clear() before setup()",
                  []
                  {
                      og::AORRTC planner(problem().getSpaceInformation());
                      planner.clear();
                  }) &&
         ok;
    ok = survives("solve() after setup(), solve(), clear()",
                  []
                  {
                      og::SimpleSetup setup = problem();
                      auto planner = std::make_shared<og::AORRTC>(setup.getSpaceInformation());
                      setup.setPlanner(planner);
                      setup.setup();
                      planner->solve(ob::timedPlannerTerminationCondition(0.05));
                      planner->clear(); // as ompl::tools::Benchmark does between runs
                      setup.getProblemDefinition()->clearSolutionPaths();
                      if (!planner->solve(ob::timedPlannerTerminationCondition(0.05)))
                          _exit(2);
                  }) &&
         ok;
    if (!ok)
    {
        std::printf("FAULT: AORRTC crashes in the set-up and clear life cycle\n");
        return 1;
    }
    std::printf("FIXED: every case ends normally\n");
    return 0;
}
#else
int main()
{
    std::printf("SKIP: this OMPL has no AORRTC\n");
    return 77;
}
#endif
