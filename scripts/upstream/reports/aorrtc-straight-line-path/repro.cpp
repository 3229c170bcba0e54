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

// AORRTC on a problem whose straight line from start to goal is free: the solution path AOXRRTConnect adds begins at
// the goal, not at the start, and AORRTC's simplification turns it into a path of length 0 (OMPL 2.0.2). Build and run
// against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while the fault shows, "FIXED: ..." and exits 0 once it does not, "SKIP: ..." and
// exits 77 where OMPL has no AORRTC.

#include <cstdio>
#include <vector>

#if __has_include(<ompl/geometric/planners/rrt/AORRTC.h>)
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/AORRTC.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker([](const ob::State *) { return true; }); // no obstacle
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    setup.setStartAndGoalStates(start, goal);
    setup.setPlanner(std::make_shared<og::AORRTC>(setup.getSpaceInformation()));
    const ob::PlannerStatus status = setup.solve(0.1);
    std::printf("status: %s\n", status.asString().c_str());

    bool fault = status != ob::PlannerStatus::EXACT_SOLUTION;
    const std::vector<ob::PlannerSolution> solutions = setup.getProblemDefinition()->getSolutions();
    std::printf("%zu solutions in the problem definition\n", solutions.size());
    for (std::size_t i = 0; i < solutions.size(); ++i)
    {
        const auto &path = static_cast<const og::PathGeometric &>(*solutions[i].path_);
        const bool fromStart = path.getStateCount() > 0 && space->equalStates(path.getState(0), start.get());
        if (i < 3)
            std::printf("%s's path: %zu states, length %.6f, first state the start: %s\n",
                        solutions[i].plannerName_.c_str(), path.getStateCount(), path.length(),
                        fromStart ? "yes" : "no");
        fault = fault || !fromStart || path.length() < space->distance(start.get(), goal.get()) - 1e-9;
    }
    if (fault)
    {
        std::printf("FAULT: AORRTC's solution does not start at the start or is shorter than the straight line\n");
        return 1;
    }
    std::printf("FIXED: every solution starts at the start and is no shorter than the straight line\n");
    return 0;
}
#else
int main()
{
    std::printf("SKIP: this OMPL has no AORRTC\n");
    return 77;
}
#endif
