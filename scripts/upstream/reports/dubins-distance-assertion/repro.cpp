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

// DubinsStateSpace::distance() aborts on an assertion for two valid states (OMPL 1.5.2 as Debian 12 builds it, with
// assertions on). Build and run against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while the fault shows, "FIXED: ..." and exits 0 once it does not. The distance is
// computed in a child process, so that the assertion's abort is observed, not suffered.

#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/config.h>

namespace ob = ompl::base;

int main()
{
    std::printf("OMPL %d.%d.%d\n", OMPL_MAJOR_VERSION, OMPL_MINOR_VERSION, OMPL_PATCH_VERSION);
    auto space = std::make_shared<ob::DubinsStateSpace>(0.08); // turning radius 0.08 in the unit square
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(1.0);
    space->setBounds(bounds);
    ob::ScopedState<ob::DubinsStateSpace> a(space), b(space);
    a->setXY(0.280439693545039, 0.98950037013619752);
    a->setYaw(-0.80046853817384545);
    b->setXY(0.85776988661415621, 0.23267292029640813);
    b->setYaw(1.191306077782488);
    std::printf("both states satisfy the bounds: %s\n",
                space->satisfiesBounds(a.get()) && space->satisfiesBounds(b.get()) ? "yes" : "no");
    std::fflush(stdout);

    const pid_t child = fork();
    if (child == 0)
    {
        std::printf("distance: %.17g\n", space->distance(a.get(), b.get()));
        std::fflush(stdout);
        _exit(0);
    }
    int status = 0;
    waitpid(child, &status, 0);
    if (WIFSIGNALED(status))
    {
        std::printf("FAULT: DubinsStateSpace::distance() killed the process with signal %d (%s)\n", WTERMSIG(status),
                    WTERMSIG(status) == SIGABRT ? "an assertion" : "not an assertion");
        return 1;
    }
    std::printf("FIXED: the distance of the two states is computed\n");
    return 0;
}
