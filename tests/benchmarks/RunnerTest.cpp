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

// Unit tests of the benchmark runner: configuration errors, the runner's own problems, shards and the
// first-solution recorder.
#include <algorithm>
#include <atomic>
#include <fstream>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/Planners.h"
#include "arcnav/benchmark/ProblemFactory.h"
#include "arcnav/benchmark/Runner.h"
#include "arcnav/planners/PlannerRegistry.h"

namespace ab = arcnav::benchmark;
namespace ob = ompl::base;

namespace
{
    const char *kValid = R"(name: unit
time_limit: 0.5
runs: 4
planners: [BITstar2-mixed, RRTConnect]
problems:
  - name: boxes
    kind: random_boxes
    dimension: 4
    seed: 3
  - name: enclosed
    kind: double_enclosure
    dimension: 2
    time_limit: 2
)";

    // The message of the arcnav::Error that parsing `text` throws ("" when it does not throw).
    std::string errorOf(const std::string &text, const std::string &baseDir = ".")
    {
        try
        {
            ab::parseProblemSet(text, "cfg.yaml", baseDir);
        }
        catch (const arcnav::Error &e)
        {
            return e.what();
        }
        return "";
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    }
} // namespace

TEST(BenchmarkConfig, ParsesAValidSet)
{
    const ab::ProblemSet set = ab::parseProblemSet(kValid, "cfg.yaml", ".");
    EXPECT_EQ(set.name, "unit");
    EXPECT_EQ(set.runs, 4u);
    EXPECT_DOUBLE_EQ(set.timeBetweenUpdates, 0.001);
    ASSERT_EQ(set.planners.size(), 2u);
    ASSERT_EQ(set.problems.size(), 2u);
    EXPECT_EQ(set.problems[0].dimension, 4u);
    EXPECT_EQ(set.problems[0].seed, 3u);
    EXPECT_DOUBLE_EQ(set.problems[0].timeLimit, 0.5);
    EXPECT_DOUBLE_EQ(set.problems[1].timeLimit, 2.0);
    EXPECT_EQ(set.problems[1].where, "cfg.yaml:10");
}

TEST(BenchmarkConfig, MissingFieldNamesFileLineFieldAndExpectation)
{
    const std::string e = errorOf(replaced(kValid, "    kind: random_boxes\n", ""));
    EXPECT_NE(e.find("cfg.yaml:6: problems[0].kind: missing field; expected one of:"), std::string::npos) << e;
    EXPECT_NE(e.find("random_boxes"), std::string::npos) << e;
    const std::string e2 = errorOf(replaced(kValid, "    dimension: 4\n", ""));
    EXPECT_NE(e2.find("problems[0].dimension: missing field; expected an integer in [2, 16]"), std::string::npos) << e2;
}

TEST(BenchmarkConfig, UnknownPlanner)
{
    const std::string e = errorOf(replaced(kValid, "RRTConnect]", "RRTConect]"));
    EXPECT_NE(e.find("cfg.yaml:4: planners[1]: unknown planner 'RRTConect'; expected one of: BITstar2, BITstar2-mixed"),
              std::string::npos)
        << e;
}

TEST(BenchmarkConfig, UnknownProblemKind)
{
    const std::string e = errorOf(replaced(kValid, "kind: random_boxes", "kind: random_box"));
    EXPECT_NE(e.find("cfg.yaml:7: problems[0].kind: unknown problem kind 'random_box'; expected one of:"),
              std::string::npos)
        << e;
}

TEST(BenchmarkConfig, BadValuesAndUnknownFields)
{
    const std::string e = errorOf(replaced(kValid, "dimension: 4", "dimension: 40"));
    EXPECT_NE(e.find("problems[0].dimension: expected an integer in [2, 16], got '40'"), std::string::npos) << e;
    const std::string e2 = errorOf(replaced(kValid, "    seed: 3\n", "    sead: 3\n"));
    EXPECT_NE(e2.find("problems[0].sead: unknown key for kind 'random_boxes'; expected one of:"), std::string::npos)
        << e2;
    const std::string e3 = errorOf(replaced(kValid, "time_limit: 0.5", "time_limit: soon"));
    EXPECT_NE(e3.find("cfg.yaml:2: time_limit: expected a number in (0, 1e+06], got 'soon'"), std::string::npos) << e3;
    const std::string e4 = errorOf("name: [unclosed\n");
    EXPECT_NE(e4.find("cfg.yaml:"), std::string::npos) << e4;
    EXPECT_NE(e4.find("expected valid YAML"), std::string::npos) << e4;
}

TEST(BenchmarkConfig, BadMapPath)
{
    const std::string text = "name: maps\nplanners: [RRTConnect]\nproblems:\n"
                             "  - {name: m, kind: grid_map, map_file: no/such/map.txt}\n";
    const std::string e = errorOf(text, "/base");
    EXPECT_NE(e.find("cfg.yaml:4: problems[0].map_file: cannot read '/base/no/such/map.txt'; expected an existing, "
                     "readable ASCII map file"),
              std::string::npos)
        << e;
}

TEST(BenchmarkConfig, PlannersMissingFromThisOmplAreSkipped)
{
    const ab::ProblemSet set = ab::parseProblemSet(
        "name: s\nplanners: [RRTConnect, EITstar, AORRTC]\nproblems: [{name: b, kind: wall_gap, dimension: 2}]\n",
        "cfg.yaml", ".");
    EXPECT_EQ(set.planners.size() + set.unavailablePlanners.size(), 3u);
    EXPECT_EQ(set.planners.front(), "RRTConnect");
    for (const auto &name : set.unavailablePlanners)
        EXPECT_FALSE(ab::isAvailablePlanner(name)) << name;
}

TEST(BenchmarkPlanners, EveryAvailablePlannerIsBuiltUnderItsName)
{
    const auto problem = ab::makeEnclosureProblem(2, ab::Enclosure::Start);
    for (const auto &name : ab::availablePlanners())
    {
        const auto planner = ab::makePlanner(name, problem.si());
        ASSERT_TRUE(planner != nullptr) << name;
        const std::string expected = name == "BITstar" || name == "ABITstar" ? "k" + name : name;
        EXPECT_EQ(planner->getName(), expected);
    }
    EXPECT_THROW(ab::makePlanner("RRTConnect", problem.si(), {{"no_such_parameter", "1"}}), std::invalid_argument);
    EXPECT_NO_THROW(ab::makePlanner("BITstar2-mixed", problem.si(), {{"samples_per_batch", "50"}}));
}

// The project's one registry (the runner's and the CLI's): names looked up in any case, and its own planners
// (untimed, as the CLI and the demos make them) built under the runner's names.
TEST(PlannerRegistry, TheRunnerAndTheCliShareOneRegistry)
{
    for (const char *name : {"BITstar2", "BITstar2-mixed", "RRTConnect", "BFMT", "EITstar", "BLITstar", "AORRTC"})
        EXPECT_TRUE(arcnav::planners::isKnownPlanner(name)) << name;
    EXPECT_EQ(arcnav::planners::canonicalPlannerName("rrtconnect"), "RRTConnect");
    EXPECT_EQ(arcnav::planners::canonicalPlannerName("2BIT*"), "BITstar2");
    EXPECT_EQ(arcnav::planners::canonicalPlannerName("eitSTAR"), "EITstar");
    EXPECT_EQ(arcnav::planners::canonicalPlannerName("fastplanner"), "");
    const auto problem = ab::makeEnclosureProblem(2, ab::Enclosure::Start);
    for (const auto &name : arcnav::planners::availablePlanners())
    {
        SCOPED_TRACE(name);
        auto planner = arcnav::planners::makePlanner(name, problem.si());
        EXPECT_EQ(planner->getName(), arcnav::planners::logName(name));
        planner->clear(); // before setup(): every planner of the registry survives it
    }
    const auto adaptive = arcnav::planners::makePlanner("BITstar2-adaptive", problem.si());
    EXPECT_EQ(adaptive->params().getParam("connection_strategy")->getValue(), "adaptive");
    EXPECT_THROW(arcnav::planners::makePlanner("rrtconnect", problem.si()), std::invalid_argument); // exact names
    EXPECT_THROW(arcnav::planners::makePlanner("RRTConnect", problem.si(), {{"rang", "1"}}), std::invalid_argument);
}

// Registry look-ups and failed configurations destroy planners that were never set up, and OMPL's own tests clear
// planners before setup(): every planner must survive both (OMPL 2.0.2's AORRTC crashed in its destructor).
TEST(BenchmarkPlanners, EveryAvailablePlannerSurvivesClearAndDestructionBeforeSetup)
{
    const auto problem = ab::makeEnclosureProblem(2, ab::Enclosure::Start);
    for (const auto &name : ab::availablePlanners())
    {
        SCOPED_TRACE(name);
        {
            auto planner = ab::makePlanner(name, problem.si());
            planner->clear();
            planner->clear();
        }
        {
            auto planner = ab::makePlanner(name, problem.si());
            planner->setProblemDefinition(problem.pdef());
            planner->clear();
        }
        {
            auto planner = ab::makePlanner(name, problem.si());
            planner->setProblemDefinition(problem.pdef());
            planner->setup();
            planner->clear();
            EXPECT_EQ(planner->getProblemDefinition(), problem.pdef()) << "clear() keeps the problem";
        }
    }
}

// ompl::tools::Benchmark sets a planner up once and calls clear() before every run: every planner of the headline
// sweeps must solve again after clear() without another setup() (OMPL 2.0.2's AORRTC crashed in its second run).
// BLIT* is left out: OMPL 2.0.2's crashes on some repeated runs (BLITstar::isValidAtResolution()) whatever the
// caller does.
TEST(BenchmarkPlanners, EveryHeadlinePlannerSolvesAgainAfterClearAsTheBenchmarkRunsIt)
{
    // R^4: in R^2, OMPL 2.0.2's AORRTC simplifies its first path to zero length and returns INVALID_GOAL.
    const auto problem = arcnav::problems::makeRandomBoxWorld(4u, 1u);
    const std::vector<std::string> available = ab::availablePlanners();
    for (const std::string name : {"BITstar2-mixed", "BITstar2-adaptive", "RRTConnect", "BITstar", "ABITstar",
                                   "AITstar", "InformedRRTstar", "RRTstar", "BFMT", "EITstar", "AORRTC"})
    {
        if (std::find(available.begin(), available.end(), name) == available.end())
            continue;
        SCOPED_TRACE(name);
        auto planner = ab::makePlanner(name, problem.si());
        planner->setProblemDefinition(problem.pdef());
        planner->setup();
        for (int run = 0; run < 3; ++run)
        {
            planner->clear();
            problem.pdef()->clearSolutionPaths();
            auto evaluations = std::make_shared<std::atomic<unsigned int>>(0u);
            const ob::PlannerTerminationCondition ptc([evaluations] { return ++*evaluations > 3000u; });
            const ob::PlannerStatus status = planner->solve(ptc);
            EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION ||
                        status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT)
                << "run " << run << ": " << status.asString();
        }
    }
}

TEST(BenchmarkProblems, DoubleEnclosureOpensOnlyAwayFromTheOtherEnd)
{
    const auto p = ab::makeEnclosureProblem(2, ab::Enclosure::Both);
    const auto &space = p.space();
    auto at = [&space](double x, double y)
    {
        ob::ScopedState<> s(space);
        s[0] = x;
        s[1] = y;
        return s;
    };
    // Out through the back (-x0) of the start's shell, around, in through the back (+x0) of the goal's shell.
    const std::vector<ob::ScopedState<>> path{at(0.25, 0.25), at(0.05, 0.25), at(0.05, 0.95),
                                              at(0.95, 0.95), at(0.95, 0.75), at(0.75, 0.75)};
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        EXPECT_TRUE(p.si()->checkMotion(path[i].get(), path[i + 1].get())) << "segment " << i;
        EXPECT_TRUE(p.validSegment(path[i].get(), path[i + 1].get(), 1e-3)) << "segment " << i;
    }
    // Every other face is closed.
    EXPECT_FALSE(p.si()->checkMotion(at(0.25, 0.25).get(), at(0.75, 0.75).get()));
    EXPECT_FALSE(p.si()->checkMotion(at(0.25, 0.25).get(), at(0.45, 0.25).get()));
    EXPECT_FALSE(p.si()->checkMotion(at(0.25, 0.25).get(), at(0.25, 0.05).get()));
    EXPECT_FALSE(p.si()->checkMotion(at(0.25, 0.25).get(), at(0.25, 0.45).get()));
    EXPECT_FALSE(p.si()->checkMotion(at(0.75, 0.75).get(), at(0.55, 0.75).get()));
}

TEST(BenchmarkProblems, EnclosureShellHasAHoleOfTheRequestedSizeInEveryDimension)
{
    for (unsigned int n : {2u, 3u, 5u})
    {
        const std::vector<double> c(n, 0.5);
        const auto boxes = ab::enclosureBoxes(c, 0.1, 0.02, 0.04, -1);
        EXPECT_EQ(boxes.size(), 2u * n - 1u + 2u * (n - 1u));
        std::vector<double> inHole(c);
        inHole[0] = 0.5 - 0.11; // inside the -x0 wall, in the hole
        std::vector<double> besideHole(inHole);
        besideHole[n - 1] = 0.5 + 0.03; // inside the wall, just outside the hole
        bool holeFree = true;
        bool besideBlocked = false;
        for (const auto &b : boxes)
        {
            holeFree = holeFree && !b.contains(inHole.data());
            besideBlocked = besideBlocked || b.contains(besideHole.data());
        }
        EXPECT_TRUE(holeFree) << n;
        EXPECT_TRUE(besideBlocked) << n;
    }
}

TEST(BenchmarkProblems, EveryKindBuilds)
{
    const std::string map = testing::TempDir() + "/arcnav_bench_map.txt";
    {
        std::ofstream out(map);
        out << "; a comment\n#######\n#S...G#\n#######\n";
    }
    const ab::ProblemSet set = ab::parseProblemSet("name: all\nplanners: [RRTConnect]\nproblems:\n"
                                                   "  - {name: a, kind: random_boxes, dimension: 3}\n"
                                                   "  - {name: b, kind: wall_gap, dimension: 8}\n"
                                                   "  - {name: c, kind: start_enclosure, dimension: 16}\n"
                                                   "  - {name: d, kind: goal_enclosure, dimension: 4}\n"
                                                   "  - {name: e, kind: se2_boxes}\n"
                                                   "  - {name: f, kind: se3_boxes}\n"
                                                   "  - {name: g, kind: dubins_boxes, seed: 2}\n"
                                                   "  - {name: h, kind: reeds_shepp_boxes, seed: 2}\n"
                                                   "  - {name: i, kind: grid_map, map_file: " +
                                                       map + "}\n",
                                                   "cfg.yaml", ".");
    for (const auto &spec : set.problems)
    {
        const auto p = ab::makeProblem(spec);
        EXPECT_EQ(p.name, spec.name);
        EXPECT_TRUE(p.validState(p.pdef()->getStartState(0))) << spec.name;
    }
}

TEST(BenchmarkShards, RunRangesAndShardLists)
{
    unsigned int a = 0;
    unsigned int b = 0;
    ab::parseRunRange("5:12", a, b);
    EXPECT_EQ(a, 5u);
    EXPECT_EQ(b, 12u);
    EXPECT_THROW(ab::parseRunRange("3:3", a, b), std::invalid_argument);
    EXPECT_THROW(ab::parseRunRange("3", a, b), std::invalid_argument);
    EXPECT_THROW(ab::parseRunRange("-1:2", a, b), std::invalid_argument);

    const ab::ProblemSet set = ab::parseProblemSet(kValid, "cfg.yaml", ".");
    const ab::ShardSelection all = ab::resolveSelection(set, {});
    EXPECT_EQ(all.lastRun, 4u);
    const auto shards = ab::listShards(set, all, 3);
    ASSERT_EQ(shards.size(), 2u * 2u * 2u);
    EXPECT_EQ(shards[0], "boxes\tBITstar2-mixed\t0:3");
    EXPECT_EQ(shards[1], "boxes\tBITstar2-mixed\t3:4");

    ab::ShardSelection unknown;
    unknown.problems = {"nope"};
    EXPECT_THROW(ab::resolveSelection(set, unknown), arcnav::Error);

    ab::ShardSelection other = all;
    other.firstRun = 2;
    EXPECT_NE(ab::shardSeed(set, all), ab::shardSeed(set, other));
    EXPECT_EQ(ab::shardSeed(set, all), ab::shardSeed(set, ab::resolveSelection(set, {})));
}

TEST(BenchmarkRecorder, WrapsTheCallbackOnceAndRecordsTheFirstCall)
{
    const auto problem = ab::makeEnclosureProblem(2, ab::Enclosure::Start);
    const ob::ProblemDefinitionPtr pdef = problem.pdef();
    int originalCalls = 0;
    pdef->setIntermediateSolutionCallback([&originalCalls](const ob::Planner *, const std::vector<const ob::State *> &,
                                                           const ob::Cost) { ++originalCalls; });
    ab::FirstSolutionRecorder recorder;
    for (int round = 0; round < 2; ++round)
    {
        recorder.start(pdef);
        EXPECT_EQ(recorder.calls(), 0u);
        EXPECT_TRUE(std::isinf(recorder.firstCallTime()));
        pdef->getIntermediateSolutionCallback()(nullptr, {}, ob::Cost(3.0));
        pdef->getIntermediateSolutionCallback()(nullptr, {}, ob::Cost(2.0));
        EXPECT_EQ(recorder.calls(), 2u);
        EXPECT_DOUBLE_EQ(recorder.firstCallCost(), 3.0);
        EXPECT_GE(recorder.firstCallTime(), 0.0);
        EXPECT_EQ(originalCalls, 2 * (round + 1)); // forwarded exactly once per call, also after a restart
    }
}

TEST(BenchmarkRevalidation, FindsAnObstacleBetweenTheStatesTheMotionValidatorChecks)
{
    // A wall x in [0.52, 0.53] of the unit square. The motion validator checks one state in the middle of a 0.1 long
    // segment (validSegmentCount 2), which misses the wall; four times as many steps find it.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        [](const ob::State *s)
        {
            const double x = s->as<ob::RealVectorStateSpace::StateType>()->values[0];
            return x < 0.52 || x > 0.53;
        });
    si->setStateValidityCheckingResolution(0.06 / space->getMaximumExtent());
    si->setup();
    ob::ScopedState<> a(space), b(space), c(space);
    a[0] = 0.45;
    a[1] = 0.5;
    b[0] = 0.55;
    b[1] = 0.5;
    c[0] = 0.55;
    c[1] = 0.6;
    ASSERT_EQ(space->validSegmentCount(a.get(), b.get()), 2u);
    ASSERT_TRUE(si->checkMotion(a.get(), b.get()));

    ompl::geometric::PathGeometric grazing(si, a.get(), b.get());
    EXPECT_TRUE(ab::validAtFinerResolution(grazing, 1u));
    EXPECT_FALSE(ab::validAtFinerResolution(grazing, 4u));

    ompl::geometric::PathGeometric clear(si, b.get(), c.get());
    EXPECT_TRUE(ab::validAtFinerResolution(clear, 4u));
}
