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

// EIT* checks edges with its own discretisation, not the space information's motion validator: where the validator is
// stricter than states at the space's resolution (VAMP's, or an exact one as here), EIT* returns exact solutions that
// the validator refuses (OMPL 2.0.2). Build and run against the installed OMPL:
//   g++ -std=c++17 repro.cpp -o repro $(pkg-config --cflags --libs ompl) && ./repro
// Prints "FAULT: ..." and exits 1 while the fault shows, "FIXED: ..." and exits 0 once it does not, "SKIP: ..." and
// exits 77 where OMPL has no EIT*.

#include <cstdio>

#if __has_include(<ompl/geometric/planners/informedtrees/EITstar.h>)
#include <ompl/base/MotionValidator.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/EITstar.h>
#include <ompl/util/RandomNumbers.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A wall 0.002 wide at x = 0.5 across the unit square but for a gap at y > 0.9: no state inside it is valid.
constexpr double WALL_LOW = 0.499, WALL_HIGH = 0.501, GAP = 0.9;

// The exact motion validator: a straight motion is valid when its ends are and it does not cross the wall below the
// gap.
class ExactWallValidator : public ob::MotionValidator
{
public:
    using ob::MotionValidator::MotionValidator;
    bool checkMotion(const ob::State *a, const ob::State *b) const override
    {
        const double *p = a->as<ob::RealVectorStateSpace::StateType>()->values;
        const double *q = b->as<ob::RealVectorStateSpace::StateType>()->values;
        if (!si_->isValid(a) || !si_->isValid(b))
            return false;
        if ((p[0] - WALL_LOW) * (q[0] - WALL_LOW) > 0.0 && (p[0] - WALL_HIGH) * (q[0] - WALL_HIGH) > 0.0 &&
            (p[0] < WALL_LOW) == (q[0] < WALL_LOW))
            return true; // both ends on one side of the wall
        const double x = p[0] < q[0] ? WALL_LOW : WALL_HIGH;
        const double y = p[1] + (q[1] - p[1]) * (x - p[0]) / (q[0] - p[0]); // where it meets the wall's face
        return y > GAP;
    }
    bool checkMotion(const ob::State *a, const ob::State *b, std::pair<ob::State *, double> &) const override
    {
        return checkMotion(a, b);
    }
};

int main()
{
    ompl::RNG::setSeed(1);
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup setup(space);
    const ob::SpaceInformationPtr si = setup.getSpaceInformation();
    setup.setStateValidityChecker(
        [](const ob::State *state)
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return !(v[0] >= WALL_LOW && v[0] <= WALL_HIGH && v[1] <= GAP);
        });
    si->setMotionValidator(std::make_shared<ExactWallValidator>(si));
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.1, start[1] = 0.5, goal[0] = 0.9, goal[1] = 0.5;
    setup.setStartAndGoalStates(start, goal);
    setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    setup.setPlanner(std::make_shared<og::EITstar>(si));
    const ob::PlannerStatus status = setup.solve(0.5);
    if (status != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::printf("FIXED: no exact solution claimed (%s)\n", status.asString().c_str());
        return 0;
    }
    const og::PathGeometric &path = setup.getSolutionPath();
    std::size_t refused = 0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        refused += si->checkMotion(path.getState(i), path.getState(i + 1)) ? 0 : 1;
    std::printf("exact solution of %zu states, length %.4f; motions the validator refuses: %zu\n", path.getStateCount(),
                path.length(), refused);
    if (refused > 0)
    {
        std::printf("FAULT: EIT*'s exact solution has motions the space information's motion validator refuses\n");
        return 1;
    }
    std::printf("FIXED: every motion of EIT*'s solution passes the motion validator\n");
    return 0;
}
#else
int main()
{
    std::printf("SKIP: this OMPL has no EIT*\n");
    return 77;
}
#endif
