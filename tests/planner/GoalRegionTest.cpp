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

// Goal regions with infinitely many states are sampled over time: the planner solves, the path ends in the region,
// and the number of goal roots grows boundedly with the batches, never in a loop that ignores the termination
// condition; nor does the informed sampler draw without bound between two looks at the condition.
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;

namespace
{
    // A ball of goal states that can always be sampled again (maxSampleCount is unbounded).
    class BallRegion : public ob::GoalSampleableRegion
    {
    public:
        BallRegion(const ob::SpaceInformationPtr &si, std::vector<double> centre, double radius)
            : ob::GoalSampleableRegion(si), centre_(std::move(centre)), radius_(radius)
        {
            setThreshold(radius);
        }

        double distanceGoal(const ob::State *state) const override
        {
            ++distanceCalls_;
            const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
            double d = 0.0;
            for (std::size_t i = 0; i < centre_.size(); ++i)
                d += (x[i] - centre_[i]) * (x[i] - centre_[i]);
            // Distance to the ball (0 inside): an admissible cost-to-go for path length.
            return std::max(0.0, std::sqrt(d) - radius_);
        }

        bool isSatisfied(const ob::State *state, double *distance) const override
        {
            const double d = distanceGoal(state);
            if (distance != nullptr)
                *distance = d;
            return d <= 1e-12;
        }

        void sampleGoal(ob::State *state) const override
        {
            double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
            // Uniform in the axis-aligned cube inscribed in the ball, so every sample is inside.
            const double half = radius_ / std::sqrt(static_cast<double>(centre_.size()));
            for (std::size_t i = 0; i < centre_.size(); ++i)
                x[i] = centre_[i] + rng_.uniformReal(-half, half);
            ++samples_;
        }

        unsigned int maxSampleCount() const override
        {
            return std::numeric_limits<unsigned int>::max();
        }

        std::size_t samples() const
        {
            return samples_;
        }

        /** \brief Calls of distanceGoal(): the path-length objective's cost-to-go, which a rejection sampler
            evaluates once per draw. */
        std::size_t distanceCalls() const
        {
            return distanceCalls_;
        }

    private:
        std::vector<double> centre_;
        double radius_;
        mutable ompl::RNG rng_;
        mutable std::size_t samples_{0u};
        mutable std::size_t distanceCalls_{0u};
    };

} // namespace

// A goal region (no direct informed sampler) in a space 10^4 times larger than the problem: once solved, the informed
// set is about 2e-5 of the space, so a rejection sampler needs about 1e5 draws per informed sample (each draw
// evaluates the goal's distance, which the test counts). The planner must
// look at the termination condition between bounded runs of draws, never after an unbounded one (it would overrun a
// time limit by as long as one informed sample takes: seconds when the set is tinier still). Counted in draws, not in
// time.
TEST(BITstar2, TerminationIsCheckedBetweenBoundedRunsOfSampleDrawsWhenTheInformedSetIsTiny)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
    space->setBounds(-50.0, 50.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si);
    start[0] = 0.0;
    start[1] = 0.0;
    pdef->addStartState(start);
    auto region = std::make_shared<BallRegion>(si, std::vector<double>{1.0, 0.0}, 0.1);
    pdef->setGoal(region);

    auto planner = std::make_shared<test::Planner>(si);
    planner->setProblemDefinition(pdef);
    std::size_t previousDraws = 0u, maxDrawsBetweenChecks = 0u, evaluations = 0u;
    const ob::PlannerTerminationCondition counted(
        [&]
        {
            const std::size_t draws = region->distanceCalls();
            maxDrawsBetweenChecks = std::max(maxDrawsBetweenChecks, draws - previousDraws);
            previousDraws = draws;
            return ++evaluations > 3000u;
        });
    const ob::PlannerStatus status = planner->solve(test::either(counted, test::safetyCap(120.0)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(evaluations, 3000u) << "stopped by the safety cap";
    EXPECT_GE(test::progressDouble(*planner, "batches INTEGER"), 2.0) << "never sampled an informed set";
    EXPECT_LE(maxDrawsBetweenChecks, 1000u);
}

TEST(BITstar2, GoalRegionWithInfinitelyManyStatesIsSampledOverTime)
{
    const problems::Problem problem = problems::makeWallGap(2u);
    auto region = std::make_shared<BallRegion>(problem.si(), std::vector<double>{0.85, 0.85}, 0.08);
    problem.pdef()->setGoal(region);

    auto planner = test::makePlanner(problem);
    // A fixed number of termination-condition evaluations: the solve must come back on its own.
    const ob::PlannerStatus status = planner->solve(test::either(test::evaluationLimit(20000), test::safetyCap(60.0)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);

    auto path = test::solutionPath(problem.pdef());
    ASSERT_NE(path, nullptr);
    EXPECT_TRUE(region->isSatisfied(path->getState(path->getStateCount() - 1u), nullptr));
    EXPECT_TRUE(test::isValidSolution(problem, *path));

    // Goal states are taken a few per batch, not in a loop: at most 10 before the first batch and 5 per batch.
    ob::PlannerData data(problem.si());
    planner->getPlannerData(data);
    const double batches = test::progressDouble(*planner, "batches INTEGER");
    EXPECT_GE(data.numGoalVertices(), 1u);
    EXPECT_LE(static_cast<double>(data.numGoalVertices()), 10.0 + 5.0 * batches);
    EXPECT_LE(static_cast<double>(region->samples()), 10.0 + 5.0 * batches);
}

TEST(BITstar2, GoalSamplingLimitsBoundTheGoalStatesTaken)
{
    const problems::Problem problem = problems::makeWallGap(2u);
    auto region = std::make_shared<BallRegion>(problem.si(), std::vector<double>{0.85, 0.85}, 0.08);
    problem.pdef()->setGoal(region);

    auto planner = test::makePlanner(problem);
    ASSERT_TRUE(planner->params().setParam("max_initial_goal_states", "3"));
    ASSERT_TRUE(planner->params().setParam("max_goal_states_per_batch", "0"));
    const ob::PlannerStatus status = planner->solve(test::either(test::evaluationLimit(20000), test::safetyCap(60.0)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);

    // Three goal states before the first batch, none after.
    ob::PlannerData data(problem.si());
    planner->getPlannerData(data);
    EXPECT_GE(data.numGoalVertices(), 1u);
    EXPECT_LE(data.numGoalVertices(), 3u);
    EXPECT_LE(region->samples(), 3u);
    EXPECT_GE(test::progressDouble(*planner, "batches INTEGER"), 2.0);
}
