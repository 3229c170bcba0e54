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

// Downstream use of the installed 2BIT* package: solve an empty R^2 problem, exit 0 on an exact solution.
#include <cstdio>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/bitstar2/BITstar2.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup setup(space);
    setup.setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<> start(space);
    ob::ScopedState<> goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    setup.setStartAndGoalStates(start, goal);
    setup.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(setup.getSpaceInformation()));
    setup.setPlanner(std::make_shared<og::BITstar2>(setup.getSpaceInformation()));

    const ob::PlannerStatus status = setup.solve(
        ob::plannerOrTerminationCondition(ob::exactSolnPlannerTerminationCondition(setup.getProblemDefinition()),
                                          ob::timedPlannerTerminationCondition(30.0)));
    if (ob::PlannerStatus::StatusType(status) != ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::printf("downstream: no exact solution (%s)\n", status.asString().c_str());
        return 1;
    }
    std::printf("downstream: solved, cost %.6f\n",
                setup.getSolutionPath().cost(setup.getOptimizationObjective()).value());
    return 0;
}
