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

#include "arcnav/benchmark/Runner.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/benchmark/Planners.h"
#include "arcnav/common/Progress.h"
#include "arcnav/common/Strings.h"
#include "arcnav/benchmark/ProblemFactory.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace arcnav
{
    namespace benchmark
    {
        namespace
        {
            std::string real(double v)
            {
                if (std::isinf(v))
                    return "inf"; // ompl_benchmark_statistics stores inf and nan as NULL
                std::ostringstream s;
                s << std::setprecision(17) << v;
                return s.str();
            }

            // "<out>/<problem>.<planner>.<run index | shortest>.path"; one state per line (for SE(3): x y z qx qy qz
            // qw), as PathGeometric::printAsMatrix writes it and the OMPL.app GUI reads it.
            std::string pathFileName(const ShardSelection &selection, const std::string &problem,
                                     const std::string &planner, const std::string &which)
            {
                std::string name = planner;
                if (name.rfind("geometric_", 0) == 0)
                    name = name.substr(10);
                return selection.outDir + "/" + problem + "." + fileNamePart(name) + "." + which + ".path";
            }

            void writePath(const og::PathGeometric &path, const std::string &file)
            {
                std::ofstream out(file);
                if (!out)
                    throw std::runtime_error("cannot write the path file '" + file + "'");
                path.printAsMatrix(out);
            }

            void makeDirectories(const std::string &dir)
            {
                std::string partial;
                std::stringstream parts(dir);
                std::string part;
                if (!dir.empty() && dir[0] == '/')
                    partial = "/";
                while (std::getline(parts, part, '/'))
                {
                    if (part.empty())
                        continue;
                    partial += part + "/";
                    if (mkdir(partial.c_str(), 0775) != 0 && errno != EEXIST)
                        throw std::runtime_error("cannot create the output folder '" + partial + "'");
                }
            }
        } // namespace

        std::string fileNamePart(const std::string &name)
        {
            std::string out = name;
            for (char &c : out)
                if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.')
                    c = '_';
            return out;
        }

        bool validAtFinerResolution(const og::PathGeometric &path, unsigned int factor)
        {
            const ob::SpaceInformationPtr &si = path.getSpaceInformation();
            const ob::StateSpacePtr &space = si->getStateSpace();
            ob::State *between = si->allocState();
            bool valid = true;
            for (std::size_t i = 0u; valid && i < path.getStateCount(); ++i)
            {
                valid = si->isValid(path.getState(i));
                if (!valid || i + 1u == path.getStateCount())
                    break;
                const ob::State *a = path.getState(i);
                const ob::State *b = path.getState(i + 1u);
                const unsigned int steps = std::max(1u, factor * space->validSegmentCount(a, b));
                for (unsigned int k = 1u; valid && k < steps; ++k)
                {
                    space->interpolate(a, b, static_cast<double>(k) / steps, between);
                    valid = si->isValid(between);
                }
            }
            si->freeState(between);
            return valid;
        }

        void parseRunRange(const std::string &text, unsigned int &first, unsigned int &last)
        {
            const auto colon = text.find(':');
            auto number = [&text](const std::string &s) -> unsigned int
            {
                if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 9)
                    throw std::invalid_argument("--runs '" + text + "': expected A:B with integers 0 <= A < B");
                return static_cast<unsigned int>(std::stoul(s));
            };
            if (colon == std::string::npos)
                throw std::invalid_argument("--runs '" + text + "': expected A:B with integers 0 <= A < B");
            first = number(text.substr(0, colon));
            last = number(text.substr(colon + 1));
            if (first >= last)
                throw std::invalid_argument("--runs '" + text + "': expected A < B (runs A..B-1)");
        }

        ShardSelection resolveSelection(const ProblemSet &set, ShardSelection selection)
        {
            std::vector<std::string> problemNames;
            for (const auto &p : set.problems)
                problemNames.push_back(p.name);
            for (const auto &name : selection.problems)
                if (std::find(problemNames.begin(), problemNames.end(), name) == problemNames.end())
                    throw Error(set.file, "",
                                "--problem '" + name + "' is not in the set; expected one of: " + joined(problemNames));
            for (const auto &name : selection.planners)
                if (std::find(set.planners.begin(), set.planners.end(), name) == set.planners.end())
                    throw Error(
                        set.file, "",
                        "--planner '" + name + "' is not among the set's planners" +
                            (isKnownPlanner(name) && !isAvailablePlanner(name) ? " (this build's OMPL lacks it)" : "") +
                            "; expected one of: " + joined(set.planners));
            if (selection.problems.empty())
                selection.problems = problemNames;
            if (selection.planners.empty())
                selection.planners = set.planners;
            if (selection.lastRun == 0u)
                selection.lastRun = std::max(set.runs, selection.firstRun + 1u);
            return selection;
        }

        std::uint32_t shardSeed(const ProblemSet &set, const ShardSelection &selection)
        {
            // FNV-1a over the set's seed, the selected names and the run range.
            std::uint32_t h = 2166136261u;
            auto mix = [&h](const std::string &s)
            {
                for (unsigned char c : s)
                {
                    h ^= c;
                    h *= 16777619u;
                }
                h ^= 0xffu;
                h *= 16777619u;
            };
            mix(std::to_string(set.seed));
            for (const auto &p : selection.problems)
                mix(p);
            for (const auto &p : selection.planners)
                mix(p);
            mix(std::to_string(selection.firstRun) + ":" + std::to_string(selection.lastRun));
            return h == 0u ? 1u : h;
        }

        std::string logFileName(const ShardSelection &selection, const std::string &problem)
        {
            const std::string planner =
                selection.planners.size() == 1u ? fileNamePart(selection.planners.front()) : "all";
            return selection.outDir + "/" + problem + "." + planner + ".runs" + std::to_string(selection.firstRun) +
                   "-" + std::to_string(selection.lastRun) + ".log";
        }

        std::vector<std::string> listShards(const ProblemSet &set, const ShardSelection &selection,
                                            unsigned int runsPerShard)
        {
            if (runsPerShard == 0u)
                throw std::invalid_argument("runs per shard: expected a positive integer");
            std::vector<std::string> lines;
            for (const auto &problem : selection.problems)
                for (const auto &planner : selection.planners)
                    for (unsigned int a = selection.firstRun; a < selection.lastRun; a += runsPerShard)
                        lines.push_back(problem + "\t" + planner + "\t" + std::to_string(a) + ":" +
                                        std::to_string(std::min(a + runsPerShard, selection.lastRun)));
            (void)set;
            return lines;
        }

        void FirstSolutionRecorder::start(const ob::ProblemDefinitionPtr &pdef)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (!haveOriginal_)
            {
                original_ = pdef->getIntermediateSolutionCallback();
                haveOriginal_ = true;
            }
            calls_ = 0u;
            solve_clock::reset();
            firstCost_ = std::numeric_limits<double>::infinity();
            start_ = std::chrono::steady_clock::now();
            pdef->setIntermediateSolutionCallback(
                [this](const ob::Planner *planner, const std::vector<const ob::State *> &states, const ob::Cost cost)
                {
                    const auto now = std::chrono::steady_clock::now();
                    {
                        std::lock_guard<std::mutex> guard(mutex_);
                        if (calls_++ == 0u)
                        {
                            firstCallAt_ = now;
                            firstCost_ = cost.value();
                        }
                    }
                    if (original_)
                        original_(planner, states, cost);
                });
        }

        unsigned int FirstSolutionRecorder::calls() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return calls_;
        }

        double FirstSolutionRecorder::firstCallTime() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (calls_ == 0u)
                return std::numeric_limits<double>::infinity();
            const auto solveStart = solve_clock::started();
            const auto origin = solveStart == solve_clock::Clock::time_point{} ? start_ : solveStart;
            return std::chrono::duration<double>(firstCallAt_ - origin).count();
        }

        double FirstSolutionRecorder::solveDuration()
        {
            const auto started = solve_clock::started();
            const auto ended = solve_clock::ended();
            if (started == solve_clock::Clock::time_point{} || ended < started)
                return std::numeric_limits<double>::quiet_NaN();
            return std::chrono::duration<double>(ended - started).count();
        }

        double FirstSolutionRecorder::firstCallCost() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return firstCost_;
        }

        ob::PlannerPtr makeSetPlanner(const ProblemSet &set, const std::string &name, const ob::SpaceInformationPtr &si)
        {
            const auto type = set.plannerTypes.find(name);
            const std::string registryName = type == set.plannerTypes.end() ? name : type->second;
            const auto params = set.plannerParameters.find(name);
            const auto where = set.parameterWhere.find(name);
            ob::PlannerPtr planner;
            try
            {
                if (where == set.parameterWhere.end())
                    planner = makePlanner(registryName, si,
                                          params == set.plannerParameters.end() ? std::map<std::string, std::string>{}
                                                                                : params->second);
                else
                    planner = makePlanner(registryName, si);
            }
            catch (const std::invalid_argument &e)
            {
                throw Error(set.file, "planner_parameters." + name, e.what());
            }
            if (where != set.parameterWhere.end())
            {
                // One parameter at a time, so that a rejected one is reported where it was set (.cfg sets).
                for (const auto &kv : params->second)
                {
                    try
                    {
                        makePlanner(registryName, si, {kv});
                    }
                    catch (const std::exception &e)
                    {
                        const auto at = where->second.find(kv.first);
                        throw Error(at == where->second.end() ? set.file : at->second, "", e.what());
                    }
                }
                planner = makePlanner(registryName, si, params->second);
            }
            if (type != set.plannerTypes.end())
                planner->setName(name); // a .cfg's renamed or repeated instance
            return planner;
        }

        void configurePlanner(const ProblemSet &set, const std::string &name, const problems::Problem &problem)
        {
            if (!problem.configure)
                return;
            const auto context = set.plannerContext.find(name);
            if (context == set.plannerContext.end())
                problem.configure({}, {});
            else
                problem.configure(context->second, set.plannerContextWhere.at(name));
        }

        std::vector<std::string> runShard(const ProblemSet &set, const ShardSelection &selection,
                                          std::ostream &progress)
        {
            makeDirectories(selection.outDir);
            const unsigned int runCount = selection.lastRun - selection.firstRun;
            ProgressBar bar(progress, isatty(STDERR_FILENO) != 0);
            const std::size_t total = selection.problems.size() * selection.planners.size() * runCount;
            std::size_t done = 0u;
            std::vector<std::string> logs;
            for (const auto &problemName : selection.problems)
            {
                const ProblemSpec &spec =
                    *std::find_if(set.problems.begin(), set.problems.end(),
                                  [&problemName](const ProblemSpec &p) { return p.name == problemName; });
                problems::Problem problem = makeProblem(spec);
                const ob::ProblemDefinitionPtr pdef = problem.pdef();
                ot::Benchmark b(*problem.setup, spec.name);
                b.addExperimentParameter("problem_set", "TEXT", set.name);
                b.addExperimentParameter("kind", "TEXT", spec.kind);
                b.addExperimentParameter("dimension", "INTEGER", std::to_string(problem.space()->getDimension()));
                for (const auto &plannerName : selection.planners)
                {
                    b.addPlanner(makeSetPlanner(set, plannerName, problem.si()));
                }

                // save_paths (.cfg): every run's solution, or the shortest exact one of each planner.
                std::map<std::string, std::pair<double, std::shared_ptr<og::PathGeometric>>> shortest;
                FirstSolutionRecorder recorder;
                std::map<std::string, unsigned int> runsDone;
                std::map<std::string, unsigned int> solvedRuns;
                b.setPreRunEvent([&recorder, &pdef](const ob::PlannerPtr &) { recorder.start(pdef); });
                if (problem.configure)
                    b.setPlannerSwitchEvent([&set, &problem](const ob::PlannerPtr &planner)
                                            { configurePlanner(set, planner->getName(), problem); });
                b.setPostRunEvent(
                    [&](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run)
                    {
                        const std::string &name = planner->getName();
                        const unsigned int index = selection.firstRun + runsDone[name]++;
                        const bool exact = pdef->hasExactSolution();
                        const double inf = std::numeric_limits<double>::infinity();
                        double bestCost = inf;
                        if (exact)
                            bestCost = pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
                        const bool fromCallback = recorder.calls() > 0u;
                        double firstTime = inf;
                        double firstCost = inf;
                        if (exact)
                        {
                            // Both from the start of solve(): planners that report intermediate solutions are timed at
                            // the first report; the others (RRTConnect, BFMT*, ...) stop at their first solution, so
                            // the duration of their solve() is it.
                            const double solveTime = FirstSolutionRecorder::solveDuration();
                            firstTime = fromCallback            ? recorder.firstCallTime()
                                        : std::isnan(solveTime) ? std::stod(run["time REAL"])
                                                                : solveTime;
                            firstCost = fromCallback ? recorder.firstCallCost() : bestCost;
                        }
                        // The benchmark copies each progress property's last value into the run, so planners
                        // with a "best cost" progress property would get a second best_cost column (which
                        // ompl_benchmark_statistics rejects). Ours replaces it: the same value, for every planner.
                        for (auto it = run.begin(); it != run.end();)
                        {
                            if (it->first.rfind("best cost ", 0) == 0)
                                it = run.erase(it);
                            else
                                ++it;
                        }
                        run["time_first_solution REAL"] = real(firstTime);
                        run["best_cost REAL"] = real(bestCost);
                        run["first_solution_cost REAL"] = real(firstCost);
                        run["first_solution_from_callback BOOLEAN"] = fromCallback ? "1" : "0";
                        run["intermediate_solutions INTEGER"] = std::to_string(recorder.calls());
                        run["run_index INTEGER"] = std::to_string(index);
                        // Every run has the column (OMPL's log takes the columns from the first run); empty when
                        // unsolved, which ompl_benchmark_statistics stores as NULL.
                        std::string finer;
                        if (exact)
                            if (const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath()))
                                finer = validAtFinerResolution(*path, 4u) ? "1" : "0";
                        run["valid_at_4x_resolution BOOLEAN"] = finer;
                        if (exact)
                            ++solvedRuns[name];
                        if (set.savePaths != "none" && pdef->getSolutionPath())
                        {
                            const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
                            if (path && set.savePaths == "all")
                                writePath(*path, pathFileName(selection, spec.name, name, std::to_string(index)));
                            else if (path && exact && (!shortest.count(name) || bestCost < shortest[name].first))
                                shortest[name] = {bestCost, std::make_shared<og::PathGeometric>(*path)};
                        }
                        ++done;
                        if (selection.progressBar)
                            bar.show(spec.name + " " + name, static_cast<double>(done) / static_cast<double>(total),
                                     "run " + std::to_string(runsDone[name]) + "/" + std::to_string(runCount) +
                                         ", solved " + std::to_string(solvedRuns[name]));
                    });

                ot::Benchmark::Request request(selection.timeLimit > 0.0 ? selection.timeLimit : spec.timeLimit,
                                               set.memoryLimit, runCount, set.timeBetweenUpdates, false, false,
                                               set.simplify);
                b.benchmark(request);
                for (const auto &entry : shortest)
                    writePath(*entry.second.second, pathFileName(selection, spec.name, entry.first, "shortest"));
                const std::string file = logFileName(selection, spec.name);
                if (!b.saveResultsToFile(file.c_str()))
                    throw std::runtime_error("cannot write the log file '" + file + "'");
                logs.push_back(file);
            }
            bar.endLine();
            return logs;
        }
    } // namespace benchmark
} // namespace arcnav
