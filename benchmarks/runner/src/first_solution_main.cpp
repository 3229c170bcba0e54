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

// arcnav_first_solution: every selected planner on every problem of a set, each run stopped at its first exact
// solution (or the problem's time limit). Prints, per problem, the solved runs, the median time to the first
// solution, its median cost and the median state and motion checks, and each planner's time as a ratio to the
// fastest planner of the same sweep. The planners take turns within each run, starting with a different one each
// run. Planners may be variants of a registry planner: "NAME:key=value,key=value"
// (e.g. BITstar2:stuck_tree_draws_per_batch=0). See doc/benchmarks.md.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Error.h"
#include "arcnav/common/Statistics.h"
#include "arcnav/common/Strings.h"
#include "arcnav/benchmark/Allocator.h"
#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/Planners.h"
#include "arcnav/benchmark/ProblemFactory.h"
#include "arcnav/benchmark/Runner.h"

namespace ab = arcnav::benchmark;
namespace ob = ompl::base;

namespace
{
    using arcnav::csvField;
    using arcnav::median;
    using Clock = std::chrono::steady_clock;

    // Counts the checks of the problem's own checker and validator; the planner's calls pass through.
    struct CheckCounts
    {
        std::atomic<std::size_t> states{0u};
        std::atomic<std::size_t> motions{0u};
    };

    class CountingChecker : public ob::StateValidityChecker
    {
    public:
        CountingChecker(const ob::SpaceInformationPtr &si, ob::StateValidityCheckerPtr inner, CheckCounts &counts)
            : ob::StateValidityChecker(si.get()), inner_(std::move(inner)), counts_(counts)
        {
        }
        bool isValid(const ob::State *state) const override
        {
            ++counts_.states;
            return inner_->isValid(state);
        }
        double clearance(const ob::State *state) const override
        {
            return inner_->clearance(state);
        }

    private:
        ob::StateValidityCheckerPtr inner_;
        CheckCounts &counts_;
    };

    class CountingValidator : public ob::MotionValidator
    {
    public:
        CountingValidator(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner, CheckCounts &counts)
            : ob::MotionValidator(si.get()), inner_(std::move(inner)), counts_(counts)
        {
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            ++counts_.motions;
            return inner_->checkMotion(s1, s2);
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2, std::pair<ob::State *, double> &last) const override
        {
            ++counts_.motions;
            return inner_->checkMotion(s1, s2, last);
        }

    private:
        ob::MotionValidatorPtr inner_;
        CheckCounts &counts_;
    };

    struct Run
    {
        double time{std::numeric_limits<double>::infinity()};
        double cost{std::numeric_limits<double>::infinity()};
        double states{0.0};
        double motions{0.0};
    };

    // "NAME:key=value,key=value" -> an instance of registry planner NAME with those parameters, named as written.
    void addVariant(ab::ProblemSet &set, const std::string &spec)
    {
        const std::size_t colon = spec.find(':');
        const std::string name = spec.substr(0u, colon);
        if (!ab::isAvailablePlanner(name))
            throw arcnav::Error("--planner", "", "expected a planner this build has", "'" + name + "'");
        if (colon != std::string::npos)
        {
            std::stringstream list(spec.substr(colon + 1u));
            std::string item;
            while (std::getline(list, item, ','))
            {
                const std::size_t eq = item.find('=');
                if (eq == std::string::npos || eq == 0u)
                    throw arcnav::Error("--planner", spec, "expected key=value", "'" + item + "'");
                set.plannerParameters[spec][item.substr(0u, eq)] = item.substr(eq + 1u);
            }
            set.plannerTypes[spec] = name;
        }
    }

    // One run of planner `p` (made for the problem and set up by the caller, cleared after each run, as
    // ompl::tools::Benchmark does).
    Run runOnce(const ob::PlannerPtr &p, const arcnav::problems::Problem &problem, double timeLimit,
                CheckCounts &counts)
    {
        const ob::ProblemDefinitionPtr &pdef = problem.setup->getProblemDefinition();
        pdef->clearSolutionPaths();
        counts.states = 0u;
        counts.motions = 0u;
        Run run;
        std::size_t statesAtFirst = 0u;
        std::size_t motionsAtFirst = 0u;
        bool seen = false;
        const auto noteFirst = [&]
        {
            if (seen)
                return;
            seen = true;
            statesAtFirst = counts.states;
            motionsAtFirst = counts.motions;
        };
        // The checks are read at the planner's first report (what it does after it, such as shortening the
        // solution, is not the first solution's work), or where the termination condition first sees a solution.
        pdef->setIntermediateSolutionCallback(
            [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &) { noteFirst(); });
        ab::FirstSolutionRecorder recorder;
        recorder.start(pdef);
        // Stops at the first exact solution: the planner's own report, or one in the problem definition.
        const ob::PlannerTerminationCondition first(
            [&]
            {
                if (recorder.calls() > 0u || pdef->hasExactSolution())
                    noteFirst();
                return seen;
            });
        p->solve(ob::plannerOrTerminationCondition(first, ob::timedPlannerTerminationCondition(timeLimit)));
        if (pdef->hasExactSolution())
        {
            const double firstCall = recorder.firstCallTime();
            run.time = std::isfinite(firstCall) ? firstCall : ab::FirstSolutionRecorder::solveDuration();
            run.cost = std::isfinite(recorder.firstCallCost())
                           ? recorder.firstCallCost()
                           : pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
            run.states = static_cast<double>(seen ? statesAtFirst : counts.states.load());
            run.motions = static_cast<double>(seen ? motionsAtFirst : counts.motions.load());
        }
        p->clear();
        return run;
    }

    std::string number(double value, int precision = 3)
    {
        if (std::isinf(value))
            return "inf";
        if (std::isnan(value))
            return "n/a";
        std::ostringstream out;
        out << std::setprecision(precision) << value;
        return out.str();
    }
    // The problem's table: solved runs, medians of time, cost and checks, and each planner's time over the fastest's.
    void printTable(std::ostream &out, const std::string &problem, unsigned int runs, double limit,
                    const std::vector<std::string> &planners, const std::map<std::string, std::vector<Run>> &results)
    {
        double fastest = std::numeric_limits<double>::infinity();
        std::map<std::string, double> medians;
        for (const auto &[planner, list] : results)
        {
            std::vector<double> times;
            for (const Run &run : list)
                times.push_back(run.time);
            medians[planner] = median(times);
            fastest = std::min(fastest, medians[planner]);
        }
        out << "\n### " << problem << " (" << runs << " runs, " << limit << " s)\n\n"
            << "| planner | solved | median first solution [ms] | / fastest | median first cost | "
               "median state checks | median motion checks |\n| --- | ---: | ---: | ---: | ---: | ---: | "
               "---: |\n";
        for (const auto &planner : planners)
        {
            const auto &list = results.at(planner);
            std::vector<double> costs;
            std::vector<double> states;
            std::vector<double> motions;
            unsigned int solved = 0u;
            for (const Run &run : list)
            {
                costs.push_back(run.cost);
                if (std::isfinite(run.time))
                {
                    ++solved;
                    states.push_back(run.states);
                    motions.push_back(run.motions);
                }
            }
            const double t = medians.at(planner);
            out << "| " << planner << " | " << solved << "/" << list.size() << " | " << number(1e3 * t) << " | "
                << (std::isfinite(fastest) ? number(t / fastest, 2) : "n/a") << " | " << number(median(costs), 4)
                << " | " << number(median(states), 4) << " | " << number(median(motions), 4) << " |\n";
        }
        out << std::flush;
    }

} // namespace

int main(int argc, char **argv)
{
    ab::setUpAllocator();
    CLI::App app{"Runs planners on a problem set until their first exact solution; prints medians per problem and "
                 "each planner's time as a ratio to the fastest."};
    std::string configPath;
    std::vector<std::string> problems;
    std::vector<std::string> planners;
    unsigned int runs = 0u;
    double time = 0.0;
    std::uint32_t seed = 1u;
    std::string csvPath;
    app.add_option("config", configPath, "problem set (YAML) or OMPL.app benchmark configuration (.cfg)")->required();
    app.add_option("--problem", problems, "run only this problem (repeatable)");
    app.add_option("--planner", planners,
                   "planner, or a variant NAME:key=value,... (repeatable; default: the set's planners)");
    app.add_option("--runs", runs, "runs per planner and problem (default: the set's)");
    app.add_option("--time", time, "time limit per run in seconds (default: each problem's)")
        ->check(CLI::PositiveNumber);
    app.add_option("--seed", seed, "OMPL's random seed (default 1)");
    app.add_option("--csv", csvPath, "also write every run as CSV to this file");
    CLI11_PARSE(app, argc, argv);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);

    try
    {
        ab::ProblemSet set = ab::loadProblemSet(configPath);
        if (planners.empty())
            planners = set.planners;
        for (const auto &spec : planners)
            addVariant(set, spec);
        if (runs == 0u)
            runs = set.runs;
        std::ofstream csv;
        if (!csvPath.empty())
        {
            csv.open(csvPath);
            if (!csv)
                throw arcnav::Error(csvPath, "", "cannot write the file");
            csv << "problem,planner,run,time,cost,state_checks,motion_checks\n";
        }
        for (const auto &spec : set.problems)
        {
            if (!problems.empty() && std::find(problems.begin(), problems.end(), spec.name) == problems.end())
                continue;
            const arcnav::problems::Problem problem = ab::makeProblem(spec);
            const ob::SpaceInformationPtr &si = problem.si();
            CheckCounts counts;
            si->setStateValidityChecker(std::make_shared<CountingChecker>(si, si->getStateValidityChecker(), counts));
            si->setMotionValidator(std::make_shared<CountingValidator>(si, si->getMotionValidator(), counts));
            si->setup();
            const double limit = time > 0.0 ? time : spec.timeLimit;
            std::map<std::string, std::vector<Run>> results;
            std::map<std::string, ob::PlannerPtr> instances;
            for (const auto &planner : planners)
            {
                ab::configurePlanner(set, planner, problem);
                ob::PlannerPtr &p = instances[planner];
                p = ab::makeSetPlanner(set, planner, si);
                p->setProblemDefinition(problem.setup->getProblemDefinition());
                p->setup();
            }
            for (unsigned int r = 0u; r < runs; ++r)
                for (std::size_t i = 0u; i < planners.size(); ++i)
                {
                    // Each run starts with the next planner, so that none always runs first (on a cold cache).
                    const std::string &planner = planners[(i + r) % planners.size()];
                    ab::configurePlanner(set, planner, problem);
                    const Run run = runOnce(instances.at(planner), problem, limit, counts);
                    results[planner].push_back(run);
                    if (csv)
                        csv << spec.name << "," << csvField(planner) << "," << r << "," << run.time << "," << run.cost
                            << "," << run.states << "," << run.motions << "\n";
                    std::cerr << "\r" << spec.name << ": run " << (r + 1u) << "/" << runs << std::flush;
                }
            std::cerr << "\r";
            printTable(std::cout, spec.name, runs, limit, planners, results);
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "arcnav_first_solution: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
