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

// BLIT* runs on past its termination condition: solve(0.1 s) on a 2D problem of 30 boxes does not return (OMPL 2.0.2,
// RNG seed 2). Build and run against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while the fault shows, "FIXED: ..." and exits 0 once it does not, "SKIP: ..." and
// exits 77 where OMPL has no BLIT*. The solve runs in a child process, stopped after 5 s.

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <random>
#include <vector>

#if __has_include(<ompl/geometric/planners/lazyinformedtrees/BLITstar.h>)
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/lazyinformedtrees/BLITstar.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    // 30 axis-aligned boxes of side 0.05-0.15 in the unit square, none over the start or goal corner (std::mt19937's
    // output is fixed by the standard, so the boxes are the same everywhere).
    std::mt19937 draw(1);
    auto uniform = [&draw] { return static_cast<double>(draw()) / 4294967296.0; };
    std::vector<double> boxes; // x0, y0, x1, y1 each
    while (boxes.size() < 4 * 30)
    {
        const double x = uniform(), y = uniform(), w = 0.05 + 0.1 * uniform(), h = 0.05 + 0.1 * uniform();
        if ((x < 0.15 && y < 0.15) || (x + w > 0.85 && y + h > 0.85))
            continue;
        boxes.insert(boxes.end(), {x, y, x + w, y + h});
    }
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0)
    {
        alarm(5);
        ompl::RNG::setSeed(2);
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        og::SimpleSetup setup(space);
        setup.setStateValidityChecker(
            [&boxes](const ob::State *state)
            {
                const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
                for (std::size_t i = 0; i < boxes.size(); i += 4)
                    if (v[0] > boxes[i] && v[0] < boxes[i + 2] && v[1] > boxes[i + 1] && v[1] < boxes[i + 3])
                        return false;
                return true;
            });
        ob::ScopedState<> start(space), goal(space);
        start[0] = start[1] = 0.05;
        goal[0] = goal[1] = 0.95;
        setup.setStartAndGoalStates(start, goal);
        setup.setPlanner(std::make_shared<og::BLITstar>(setup.getSpaceInformation()));
        setup.solve(0.1);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    {
        std::printf("FAULT: BLITstar::solve(0.1 s) had not returned after 5 s\n");
        return 1;
    }
    if (!WIFEXITED(status))
    {
        std::printf("FAULT: BLITstar::solve(0.1 s) killed the process with signal %d\n", WTERMSIG(status));
        return 1;
    }
    std::printf("FIXED: BLITstar::solve(0.1 s) returned\n");
    return 0;
}
#else
int main()
{
    std::printf("SKIP: this OMPL has no BLIT*\n");
    return 77;
}
#endif
