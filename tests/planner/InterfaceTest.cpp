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

// 2BIT* as an OMPL planner: declared parameters and progress properties, the connection-strategy setting,
// getPlannerData() with both trees, and reproducibility from OMPL's seed.
#include <array>
#include <cstdio>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <cmath>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/util/Exception.h>

#include "TestSupport.h"

using namespace arcnav;
namespace ob = ompl::base;
using ob::PlannerStatus;

namespace
{
    constexpr double kCap = 60.0; // seconds, safety only

    // Whether the parameter set takes the value: setParam() returns false, or the setter's exception passes through
    // (OMPL's ParamSet only catches conversion errors).
    bool paramAccepted(ob::Planner &planner, const std::string &name, const std::string &value)
    {
        try
        {
            return planner.params().setParam(name, value);
        }
        catch (const ompl::Exception &)
        {
            return false;
        }
    }
} // namespace

TEST(BITstar2, DeclaresEveryParameter)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    auto planner = test::makePlanner(problem);
    EXPECT_EQ(planner->getName(), "BITstar2");
    for (const std::string &name : test::expectedParameters())
        EXPECT_TRUE(planner->params().hasParam(name)) << name;
}

TEST(BITstar2, ReportsEveryProgressProperty)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    auto planner = test::makePlanner(problem);
    const auto &properties = planner->getPlannerProgressProperties();
    for (const std::string &name : test::expectedProgressProperties())
        EXPECT_EQ(properties.count(name), 1u) << name;
}

// Every method a caller may use before the problem is complete: set up while the problem definition has no start
// and no goal (OMPL's own tests do), data, progress, clear() and clearQuery() before and after, and a solve() on the
// incomplete problem reports it instead of throwing.
TEST(BITstar2, EveryMethodWorksBeforeTheProblemHasStates)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    const ob::SpaceInformationPtr si = problem.si();
    auto planner = std::make_shared<test::Planner>(si);

    // No problem definition at all.
    ob::PlannerData before(si);
    EXPECT_NO_THROW(planner->getPlannerData(before));
    EXPECT_EQ(before.numVertices(), 0u);
    EXPECT_NO_THROW(planner->clear());
    EXPECT_NO_THROW(planner->clearQuery());
    for (const std::string &name : test::expectedProgressProperties())
        EXPECT_NO_THROW(test::progressValue(*planner, name)) << name;
    EXPECT_TRUE(std::isinf(planner->bestCost().value()));

    // A problem definition without states: set up, then everything again.
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    planner->setProblemDefinition(pdef);
    ASSERT_NO_THROW(planner->setup());
    EXPECT_TRUE(planner->isSetup());
    ob::PlannerData empty(si);
    EXPECT_NO_THROW(planner->getPlannerData(empty));
    EXPECT_EQ(empty.numVertices(), 0u);
    EXPECT_EQ(test::progressValue(*planner, "forward vertices INTEGER"), "0");
    EXPECT_NO_THROW(planner->clear());
    EXPECT_NO_THROW(planner->clearQuery());

    // solve() with a goal and no start says so; then the states arrive and the same object solves.
    ob::ScopedState<> start(si), goal(si);
    const ob::ProblemDefinitionPtr complete = problem.pdef();
    si->copyState(start.get(), complete->getStartState(0u));
    si->copyState(goal.get(), complete->getGoal()->as<ob::GoalState>()->getState());
    pdef->setGoalState(goal);
    PlannerStatus status = planner->solve(test::safetyCap(kCap));
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::INVALID_START) << status.asString();
    pdef->addStartState(start);
    status = planner->solve(test::firstSolutionOrCap(pdef, kCap));
    EXPECT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    EXPECT_GE(data.numStartVertices(), 1u);
    EXPECT_GE(data.numGoalVertices(), 1u);
}

TEST(BITstar2, InflationFactorBelowOneIsRefusedAndOneGivesBITstarsOrder)
{
    const problems::Problem problem = problems::makeCornerWorld();
    auto planner = test::makePlanner(problem);
    const double before = planner->getInitialInflationFactor();
    EXPECT_THROW(planner->setInitialInflationFactor(0.5), ompl::Exception);
    EXPECT_FALSE(paramAccepted(*planner, "initial_inflation_factor", "0.9"));
    EXPECT_EQ(planner->getInitialInflationFactor(), before);
    EXPECT_TRUE(planner->params().setParam("initial_inflation_factor", "1"));
    EXPECT_EQ(planner->getInitialInflationFactor(), 1.0);
    // Either order finds a valid first solution and converges past it.
    for (const double factor : {1.0, 5.0, 1000.0})
    {
        SCOPED_TRACE("factor " + std::to_string(factor));
        planner->clear();
        problem.pdef()->clearSolutionPaths();
        planner->setInitialInflationFactor(factor);
        const PlannerStatus status = planner->solve(test::either(test::evaluationLimit(5000u), test::safetyCap(kCap)));
        ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
        auto path = test::solutionPath(problem.pdef());
        ASSERT_NE(path, nullptr);
        EXPECT_TRUE(test::isValidSolution(problem, *path));
        EXPECT_LE(test::solutionCost(problem.pdef()), 1.05 * problem.optimalCost);
    }
}

// One rule for every setter: a value outside the parameter's range throws an ompl::Exception that names the parameter
// and the range, and leaves the setting as it was; a value inside it is taken and read back through params().
TEST(BITstar2, EverySetterRejectsAValueOutsideItsRangeAndAcceptsOneInside)
{
    struct Case
    {
        std::string name;
        std::string outside;
        std::string inside;
        std::string range;
    };
    const std::vector<Case> cases{
        {"rewire_factor", "0.5", "2.5", "[1, 100]"},
        {"samples_per_batch", "0", "250", "[1, 1000000]"},
        {"prune_threshold_as_fractional_cost_change", "1.5", "0.25", "[0, 1]"},
        {"nearest_connection_probability", "-0.1", "0.75", "[0, 1]"},
        {"stuck_tree_draws_per_batch", "1000001", "20", "[0, 1000000]"},
        {"root_draws", "1000001", "0", "[0, 1000000]"},
        {"initial_inflation_factor", "0.9", "2.5", "[1, 1000000]"},
        {"max_initial_goal_states", "0", "3", "[1, 1000000]"},
        {"max_goal_states_per_batch", "1000001", "0", "[0, 1000000]"},
        {"connection_strategy", "closest", "adaptive", "nearest,random,mixed,adaptive"},
    };
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    auto planner = test::makePlanner(problem);
    for (const Case &c : cases)
    {
        SCOPED_TRACE(c.name);
        ASSERT_TRUE(planner->params().hasParam(c.name));
        std::string before;
        ASSERT_TRUE(planner->params().getParam(c.name, before));
        try
        {
            planner->params().setParam(c.name, c.outside);
            ADD_FAILURE() << c.outside << " was accepted";
        }
        catch (const ompl::Exception &e)
        {
            const std::string message = e.what();
            EXPECT_NE(message.find(c.name), std::string::npos) << message;
            EXPECT_NE(message.find(c.range), std::string::npos) << message;
        }
        std::string value;
        ASSERT_TRUE(planner->params().getParam(c.name, value));
        EXPECT_EQ(value, before);

        EXPECT_TRUE(planner->params().setParam(c.name, c.inside));
        ASSERT_TRUE(planner->params().getParam(c.name, value));
        EXPECT_EQ(value, c.inside);
    }
    EXPECT_EQ(planner->getRewireFactor(), 2.5);
    EXPECT_EQ(planner->getSamplesPerBatch(), 250u);
    EXPECT_EQ(planner->getMaxInitialGoalStates(), 3u);
    EXPECT_EQ(planner->getMaxGoalStatesPerBatch(), 0u);
    EXPECT_EQ(planner->getConnectionStrategy(), "adaptive");
}

TEST(BITstar2, GoalSamplingLimitsRoundTripThroughParams)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    auto planner = test::makePlanner(problem);
    EXPECT_EQ(planner->getMaxInitialGoalStates(), 10u);
    EXPECT_EQ(planner->getMaxGoalStatesPerBatch(), 5u);
    planner->setMaxInitialGoalStates(7u);
    planner->setMaxGoalStatesPerBatch(2u);
    std::string value;
    ASSERT_TRUE(planner->params().getParam("max_initial_goal_states", value));
    EXPECT_EQ(value, "7");
    ASSERT_TRUE(planner->params().getParam("max_goal_states_per_batch", value));
    EXPECT_EQ(value, "2");
    ASSERT_TRUE(planner->params().setParam("max_initial_goal_states", "1"));
    ASSERT_TRUE(planner->params().setParam("max_goal_states_per_batch", "12"));
    EXPECT_EQ(planner->getMaxInitialGoalStates(), 1u);
    EXPECT_EQ(planner->getMaxGoalStatesPerBatch(), 12u);
    EXPECT_THROW(planner->setMaxInitialGoalStates(0u), ompl::Exception);
    EXPECT_EQ(planner->getMaxInitialGoalStates(), 1u);
}

TEST(BITstar2, ConnectionStrategyIsSetByParameterAndBySetter)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    auto planner = test::makePlanner(problem);
    for (const std::string &strategy : test::connectionStrategies())
    {
        ASSERT_TRUE(planner->params().setParam("connection_strategy", strategy)) << strategy;
        EXPECT_EQ(planner->getConnectionStrategy(), strategy);
    }
    for (const std::string &strategy : test::connectionStrategies())
    {
        planner->setConnectionStrategy(strategy);
        std::string value;
        ASSERT_TRUE(planner->params().getParam("connection_strategy", value));
        EXPECT_EQ(value, strategy);
    }
}

TEST(BITstar2, UnknownConnectionStrategyThrows)
{
    const problems::Problem problem = problems::makeEmptyWorld(2u);
    auto planner = test::makePlanner(problem);
    planner->setConnectionStrategy("nearest");
    EXPECT_THROW(planner->setConnectionStrategy("closest"), ompl::Exception);
    EXPECT_EQ(planner->getConnectionStrategy(), "nearest");

    // Through the parameter interface the name is rejected too; the setting is unchanged.
    EXPECT_FALSE(paramAccepted(*planner, "connection_strategy", "closest"));
    EXPECT_EQ(planner->getConnectionStrategy(), "nearest");
}

TEST(BITstar2, PlannerDataContainsBothTrees)
{
    // Dubins (asymmetric), so that edge directions are meaningful.
    const problems::Problem problem = problems::makeDubinsBoxWorld(1u);
    auto planner = test::makePlanner(problem);
    PlannerStatus status = planner->solve(test::firstSolutionOrCap(problem.pdef(), kCap));
    ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();
    status = planner->solve(test::either(test::evaluationLimit(200u), test::safetyCap(kCap)));
    ASSERT_EQ(PlannerStatus::StatusType(status), PlannerStatus::EXACT_SOLUTION) << status.asString();

    ob::PlannerData data(problem.si());
    planner->getPlannerData(data);
    ASSERT_GE(data.numStartVertices(), 1u);
    ASSERT_GE(data.numGoalVertices(), 1u);
    EXPECT_GT(data.numEdges(), 0u);

    // Each tree has one edge per non-root vertex (an edge both trees share is exported once), so the edges must cover
    // the bigger tree and at most both trees.
    const double forward = test::progressDouble(*planner, "forward vertices INTEGER");
    const double reverse = test::progressDouble(*planner, "reverse vertices INTEGER");
    const double edges = data.numEdges();
    const double forwardEdges = forward - data.numStartVertices();
    const double reverseEdges = reverse - data.numGoalVertices();
    EXPECT_GE(forward, 1.0);
    EXPECT_GE(reverse, 1.0);
    EXPECT_GE(static_cast<double>(data.numVertices()), std::max(forward, reverse));
    EXPECT_GE(edges, std::max(forwardEdges, reverseEdges)) << forward << " forward, " << reverse << " reverse vertices";
    EXPECT_LE(edges, forwardEdges + reverseEdges) << forward << " forward, " << reverse << " reverse vertices";

    // The roots of both trees are connected to the graph.
    auto degree = [&data](unsigned int v)
    {
        std::vector<unsigned int> out;
        std::vector<unsigned int> in;
        return data.getEdges(v, out) + data.getIncomingEdges(v, in);
    };
    unsigned int startEdges = 0u;
    for (unsigned int i = 0; i < data.numStartVertices(); ++i)
        startEdges += degree(data.getStartIndex(i));
    unsigned int goalEdges = 0u;
    for (unsigned int i = 0; i < data.numGoalVertices(); ++i)
        goalEdges += degree(data.getGoalIndex(i));
    EXPECT_GT(startEdges, 0u) << "no edge at a start vertex";
    EXPECT_GT(goalEdges, 0u) << "no edge at a goal vertex";

    // Every edge points from start to goal: it is a valid motion in its direction and weighs its cost.
    const auto objective = problem.pdef()->getOptimizationObjective();
    unsigned int checked = 0u;
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        std::vector<unsigned int> out;
        data.getEdges(v, out);
        for (unsigned int w : out)
        {
            const ob::State *from = data.getVertex(v).getState();
            const ob::State *to = data.getVertex(w).getState();
            EXPECT_TRUE(problem.si()->checkMotion(from, to)) << "edge " << v << " -> " << w;
            ob::Cost weight;
            ASSERT_TRUE(data.getEdgeWeight(v, w, &weight));
            const double cost = objective->motionCost(from, to).value();
            EXPECT_NEAR(weight.value(), cost, 1e-6 * std::max(1.0, cost)) << "edge " << v << " -> " << w;
            ++checked;
        }
    }
    EXPECT_EQ(checked, data.numEdges());
}

namespace
{
    struct RunOutput
    {
        int exitCode{-1};
        std::string text;
    };

    RunOutput runSeeded(unsigned int seed)
    {
        const std::string command = std::string(BITSTAR2_SEEDED_RUN) + " --seed " + std::to_string(seed);
        RunOutput result;
        FILE *pipe = popen(command.c_str(), "r");
        if (pipe == nullptr)
            return result;
        std::array<char, 4096> buffer{};
        std::size_t n = 0;
        while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
            result.text.append(buffer.data(), n);
        const int status = pclose(pipe);
        result.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
        return result;
    }
} // namespace

TEST(BITstar2, SameSeedGivesSameResult)
{
    // OMPL's seed can be set once per process, so each run is a process of its own.
    const RunOutput first = runSeeded(42u);
    const RunOutput second = runSeeded(42u);
    const RunOutput other = runSeeded(43u);
    ASSERT_EQ(first.exitCode, 0) << first.text;
    ASSERT_EQ(second.exitCode, 0) << second.text;
    ASSERT_EQ(other.exitCode, 0) << other.text;
    EXPECT_NE(first.text.find("cost "), std::string::npos) << first.text;
    EXPECT_EQ(first.text, second.text);
    EXPECT_NE(first.text, other.text) << "a different seed gave the very same search";
}
