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
