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

// Bad input and hopeless problems: each gives the right PlannerStatus and a warning or error in OMPL's log, and
// never a crash.
#include <cmath>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;
using ob::PlannerStatus;

namespace
{
    constexpr double kCap = 30.0; // seconds, safety only

    // A goal region around a point that offers no way to sample it.
    class PointRegion : public ob::GoalRegion
    {
    public:
        PointRegion(const ob::SpaceInformationPtr &si, std::vector<double> centre)
            : ob::GoalRegion(si), centre_(std::move(centre))
        {
            setThreshold(0.05);
        }

        double distanceGoal(const ob::State *state) const override
        {
            const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
            double d = 0.0;
            for (std::size_t i = 0; i < centre_.size(); ++i)
                d += (x[i] - centre_[i]) * (x[i] - centre_[i]);
            return std::sqrt(d);
        }

    private:
        std::vector<double> centre_;
    };

    // A sampleable goal region that has no states to give (maxSampleCount() == 0, so canSample() is false).
    class NoSamplesGoal : public ob::GoalSampleableRegion
    {
    public:
        explicit NoSamplesGoal(const ob::SpaceInformationPtr &si) : ob::GoalSampleableRegion(si)
        {
            setThreshold(0.05);
        }

        double distanceGoal(const ob::State *) const override
        {
            return 1.0;
        }

        void sampleGoal(ob::State *) const override
        {
            ADD_FAILURE() << "sampleGoal() called on a goal with maxSampleCount() == 0";
        }

        unsigned int maxSampleCount() const override
        {
            return 0u;
        }
    };

    ob::ScopedState<> point(const problems::Problem &problem, std::initializer_list<double> values)
    {
        ob::ScopedState<> s(problem.space());
        unsigned int i = 0;
        for (double v : values)
            s[i++] = v;
        return s;
    }

    // Solves with a fixed number of termination-condition evaluations (and a safety cap).
    PlannerStatus solveBriefly(test::Planner &planner, std::size_t evaluations = 2000u)
    {
        return planner.solve(test::either(test::evaluationLimit(evaluations), test::safetyCap(kCap)));
    }

#define EXPECT_WARNED(log)                                                                                             \
    EXPECT_TRUE((log).hasMessageAtLeast(ompl::msg::LOG_WARN)) << "no warning or error was logged; log:\n"              \
                                                              << (log).dump()
} // namespace

TEST(BITstar2, InvalidStartGivesInvalidStart)
{
    const problems::Problem problem = problems::makeCornerWorld();
    problem.pdef()->clearStartStates();
    problem.pdef()->addStartState(point(problem, {0.7, 0.3})); // inside the box
    ASSERT_FALSE(problem.si()->isValid(problem.pdef()->getStartState(0)));
    auto planner = test::makePlanner(problem);

    test::LogCapture log;
    const PlannerStatus status = solveBriefly(*planner);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::INVALID_START) << status.asString();
    EXPECT_FALSE(problem.pdef()->hasSolution());
    EXPECT_WARNED(log);
}

TEST(BITstar2, InvalidGoalGivesInvalidGoal)
{
    const problems::Problem problem = problems::makeCornerWorld();
    problem.pdef()->setGoalState(point(problem, {0.7, 0.3})); // inside the box
    auto planner = test::makePlanner(problem);

    // OMPL's PlannerInputStates keeps waiting (10 ms sleeps) for a valid sample of a goal that could still be
    // sampled, until the termination condition: keep the budget small.
    test::LogCapture log;
    const PlannerStatus status = solveBriefly(*planner, 100u);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::INVALID_GOAL) << status.asString();
    EXPECT_FALSE(problem.pdef()->hasSolution());
    EXPECT_WARNED(log);
}

TEST(BITstar2, GoalThatIsNotSampleableGivesUnrecognizedGoalType)
{
    const problems::Problem problem = problems::makeCornerWorld();
    problem.pdef()->setGoal(std::make_shared<PointRegion>(problem.si(), std::vector<double>{0.8, 0.8}));
    auto planner = test::makePlanner(problem);

    test::LogCapture log;
    const PlannerStatus status = solveBriefly(*planner);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::UNRECOGNIZED_GOAL_TYPE) << status.asString();
    EXPECT_FALSE(problem.pdef()->hasSolution());
    EXPECT_WARNED(log);
}

TEST(BITstar2, SampleableGoalWithoutSamplesGivesInvalidGoal)
{
    const problems::Problem problem = problems::makeCornerWorld();
    auto goal = std::make_shared<NoSamplesGoal>(problem.si());
    ASSERT_FALSE(goal->canSample());
    problem.pdef()->setGoal(goal);
    auto planner = test::makePlanner(problem);

    test::LogCapture log;
    const PlannerStatus status = solveBriefly(*planner);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::INVALID_GOAL) << status.asString();
    EXPECT_FALSE(problem.pdef()->hasSolution());
    EXPECT_WARNED(log);
}

TEST(BITstar2, UnsolvableProblemTimesOut)
{
    const problems::Problem problem = problems::makeClosedWall(2u);
    auto planner = test::makePlanner(problem);

    test::LogCapture log;
    const PlannerStatus status = solveBriefly(*planner);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::TIMEOUT) << status.asString();
    EXPECT_FALSE(problem.pdef()->hasSolution());
    EXPECT_WARNED(log);
}

TEST(BITstar2, UnsolvableProblemGivesApproximateSolutionWhenAsked)
{
    const problems::Problem problem = problems::makeClosedWall(2u);
    auto planner = test::makePlanner(problem);
    ASSERT_TRUE(planner->params().setParam("find_approximate_solutions", "1"));
    ASSERT_TRUE(planner->getFindApproximateSolutions());

    test::LogCapture log;
    const PlannerStatus status = solveBriefly(*planner);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::APPROXIMATE_SOLUTION) << status.asString();
    EXPECT_TRUE(problem.pdef()->hasApproximateSolution());
    EXPECT_FALSE(problem.pdef()->hasExactSolution());
    EXPECT_WARNED(log);

    // The approximate path is still a valid path from the start (it just does not reach the goal).
    auto path = test::solutionPath(problem.pdef());
    ASSERT_NE(path, nullptr);
    ASSERT_GE(path->getStateCount(), 1u);
    EXPECT_TRUE(test::sameState(problem.si(), path->getState(0), problem.pdef()->getStartState(0)));
    std::string why;
    EXPECT_TRUE(problem.validPath(*path, test::fineResolution(problem), &why)) << why;
    // The wall stops it on the start's side (x0 < 0.5).
    const double *end = path->getState(path->getStateCount() - 1u)->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_LT(end[0], 0.5);
}

TEST(BITstar2, ZeroTimeBudgetTimesOut)
{
    const problems::Problem problem = problems::makeCornerWorld();
    auto planner = test::makePlanner(problem);

    test::LogCapture log;
    const PlannerStatus status = planner->solve(0.0);
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::TIMEOUT) << status.asString();
    EXPECT_FALSE(problem.pdef()->hasExactSolution());
    EXPECT_WARNED(log);

    // The planner is still usable afterwards.
    const PlannerStatus again = planner->solve(test::firstSolutionOrCap(problem.pdef(), kCap));
    EXPECT_EQ(PlannerStatus::StatusType(again), PlannerStatus::EXACT_SOLUTION) << again.asString();
}
