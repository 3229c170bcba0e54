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

// VAMP's collision checks walk each obstacle list of an environment and stop at the first obstacle farther from the
// robot's base than the robot's spheres reach: they assume the lists are sorted by that distance. VAMP's Python
// builder sorts on every insertion; a C++ environment filled by hand, as OMPL 2.0.2's MotionBenchMaker demo
// (demos/vamp/MotionBenchmakerDemo.cpp) fills it, is not, and then obstacles after a distant one are never checked.
// This program puts a distant box first and a box through the Panda's base second, and checks the home
// configuration with OMPL's VampStateValidityChecker, unsorted and sorted. Exit code 1 when the unsorted environment
// reports the colliding configuration valid (the fault), 0 when both refuse it.
// Build (with the prefix OMPL was installed into, VAMP on; pdqsort.h and nigh/ from the OMPL build's _deps):
//   g++ -std=c++17 -O1 -march=native -I$PREFIX/include/ompl-2.0 -I/usr/include/eigen3 -I$PDQSORT -I$NIGH/src \
//       repro.cpp -L$PREFIX/lib -lompl -Wl,-rpath,$PREFIX/lib -o repro && ./repro
#include <cstdio>

#include <ompl/base/ScopedState.h>
#include <ompl/vamp/VampStateSpace.h>
#include <ompl/vamp/VampStateValidityChecker.h>
#include <vamp/collision/factory.hh>
#include <vamp/robots/panda.hh>

using Robot = vamp::robots::Panda;
using Environment = vamp::collision::Environment<vamp::FloatVector<vamp::FloatVectorWidth>>;
namespace factory = vamp::collision::factory;

bool homeIsValid(const Environment &env)
{
    auto space = std::make_shared<ompl::vamp::VampStateSpace<Robot>>();
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    ompl::vamp::VampStateValidityChecker<Robot> checker(si, env);
    ompl::base::ScopedState<> home(space);
    const double joints[Robot::dimension] = {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
    for (unsigned int i = 0; i < Robot::dimension; ++i)
        home[i] = joints[i];
    return checker.isValid(home.get());
}

int main()
{
    vamp::collision::Environment<float> env;
    // Far away (2.5 m), then a box the base stands in.
    env.cuboids.push_back(factory::cuboid::array({2.5f, 0.0f, 0.5f}, {0.0f, 0.0f, 0.1f}, {0.1f, 0.1f, 0.1f}));
    env.cuboids.push_back(factory::cuboid::array({0.0f, 0.0f, 0.3f}, {0.0f, 0.0f, 0.1f}, {0.2f, 0.2f, 0.2f}));
    const bool unsorted = homeIsValid(Environment(env));
    env.sort();
    const bool sorted = homeIsValid(Environment(env));
    std::printf("home configuration inside a box: valid %s unsorted, %s sorted\n", unsorted ? "yes" : "no",
                sorted ? "yes" : "no");
    if (unsorted && !sorted)
    {
        std::printf("FAULT: with the obstacle lists unsorted, the box after the distant one is never checked\n");
        return 1;
    }
    std::printf("fixed: the unsorted environment refuses the colliding configuration too\n");
    return sorted ? 2 : 0;
}
