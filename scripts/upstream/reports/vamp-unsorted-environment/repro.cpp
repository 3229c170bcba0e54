// Copyright (c) 2026, ARC Nav authors. BSD 3-Clause License: see LICENSE at the repository's root.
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
