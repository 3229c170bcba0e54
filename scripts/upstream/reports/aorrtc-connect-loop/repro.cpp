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

// AORRTC runs on past its termination condition on OMPL's own KinematicChainSpace (the 10-link chain of
// demos/KinematicChainBenchmark.cpp, path length objective): solve(2 s) had not returned after 30 s (OMPL 2.0.2). It
// needs the demo's header, from OMPL's source tree:
//   g++ -std=c++17 -I$OMPL_SOURCE/demos repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while the fault shows, "FIXED: ..." and exits 0 once it does not. The solve runs in
// a child process, stopped after 30 s.

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>

#include "KinematicChain.h"
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/rrt/AORRTC.h>
#include <ompl/util/RandomNumbers.h>

int main()
{
    std::fflush(stdout);
    const pid_t child = fork();
    if (child == 0)
    {
        alarm(30);
        ompl::RNG::setSeed(1);
        // The problem of demos/KinematicChainBenchmark.cpp with 10 links.
        const unsigned int numLinks = 10;
        Environment env = createHornEnvironment(numLinks, log((double)numLinks) / (double)numLinks);
        auto chain = std::make_shared<KinematicChainSpace>(numLinks, 1. / (double)numLinks, &env);
        ompl::geometric::SimpleSetup setup(chain);
        setup.setStateValidityChecker(std::make_shared<KinematicChainValidityChecker>(setup.getSpaceInformation()));
        ompl::base::ScopedState<> start(chain), goal(chain);
        std::vector<double> startVec(numLinks, boost::math::constants::pi<double>() / (double)numLinks);
        std::vector<double> goalVec(numLinks, 0.);
        startVec[0] = 0.;
        goalVec[0] = boost::math::constants::pi<double>() - .001;
        chain->setup();
        chain->copyFromReals(start.get(), startVec);
        chain->copyFromReals(goal.get(), goalVec);
        setup.setStartAndGoalStates(start, goal);
        setup.setOptimizationObjective(
            std::make_shared<ompl::base::PathLengthOptimizationObjective>(setup.getSpaceInformation()));
        setup.setPlanner(std::make_shared<ompl::geometric::AORRTC>(setup.getSpaceInformation()));
        setup.solve(2.0);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    {
        std::printf("FAULT: AORRTC::solve(2 s) had not returned after 30 s\n");
        return 1;
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    {
        std::printf("FAULT: AORRTC::solve(2 s) did not end normally\n");
        return 1;
    }
    std::printf("FIXED: AORRTC::solve(2 s) returned\n");
    return 0;
}
