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

#include "arcnav/mbm/Mbm.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <fstream>
#include <iomanip>
#include <limits>
#include <mutex>
#include <sstream>
#include <thread>

#include <CLI/CLI.hpp>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Error.h"
#include "arcnav/common/Progress.h"
#include "arcnav/common/Strings.h"
#include "arcnav/common/Yaml.h"
#include "arcnav/planners/PlannerRegistry.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace mbm
    {
        namespace
        {
            using Clock = std::chrono::steady_clock;
            constexpr double kInf = std::numeric_limits<double>::infinity();

            double seconds(Clock::time_point from, Clock::time_point to)
            {
                return std::chrono::duration<double>(to - from).count();
            }

            /** \brief A number as the log writes it: "inf" for infinity (ompl_benchmark_statistics stores it as
                NULL), else all 17 digits. */
            std::string real(double v)
            {
                if (std::isinf(v) || std::isnan(v))
                    return "inf";
                std::ostringstream s;
                s << std::setprecision(17) << v;
                return s.str();
            }

            /** \brief "1ms", "10ms", "1s", "2.5s": a mark as part of a column name. */
            std::string markName(double mark)
            {
                std::ostringstream s;
                if (mark < 1.0)
                    s << std::round(mark * 1e6) / 1e3 << "ms";
                else
                    s << mark << "s";
                std::string text = s.str();
                std::replace(text.begin(), text.end(), '.', '_');
                return text;
            }

            std::vector<std::string> splitList(const std::string &text)
            {
                std::vector<std::string> out;
                std::stringstream s(text);
                std::string item;
                while (std::getline(s, item, ','))
                    if (!trim(item).empty())
                        out.push_back(trim(item));
                return out;
            }

            double quantile(std::vector<double> v, double q)
            {
                if (v.empty())
                    return std::numeric_limits<double>::quiet_NaN();
                std::sort(v.begin(), v.end());
                // The nearest-rank quantile: a value some run had (infinity for unsolved runs is a value too).
                const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size())));
                return v[std::min(v.size() - 1, rank == 0 ? 0 : rank - 1)];
            }

            std::string formatTime(double s)
            {
                if (std::isinf(s))
                    return "-";
                std::ostringstream o;
                o << std::fixed;
                if (s < 1e-3)
                    o << std::setprecision(1) << s * 1e6 << " µs";
                else if (s < 1.0)
                    o << std::setprecision(2) << s * 1e3 << " ms";
                else
                    o << std::setprecision(2) << s << " s";
                return o.str();
            }

            std::string formatCost(double c)
            {
                if (std::isinf(c) || std::isnan(c))
                    return "-";
                std::ostringstream o;
                o << std::fixed << std::setprecision(3) << c;
                return o.str();
            }

            /** \brief Watches a run for exact solutions, the same way for every planner: the planner's own termination
                checks look at the problem definition (planners that put each solution there as they find it), and the
                problem definition's intermediate-solution callback reports the solutions of planners that call it
                (BIT* and its family keep theirs until solve() returns). Records the first exact solution (time, cost,
                path) and each improvement of the best cost. */
            class SolutionWatch
            {
            public:
                SolutionWatch(ob::ProblemDefinitionPtr pdef, ob::OptimizationObjectivePtr objective)
                    : pdef_(std::move(pdef)), objective_(std::move(objective))
                {
                    pdef_->setIntermediateSolutionCallback(
                        [this](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost &)
                        { reported(states); });
                }

                void start()
                {
                    start_ = Clock::now();
                }

                /** \brief Looks at the problem definition; returns whether an exact solution has been seen. */
                bool look()
                {
                    const std::size_t count = pdef_->getSolutionCount();
                    if (count == seen_)
                        return haveExact_;
                    seen_ = count;
                    const double now = seconds(start_, Clock::now());
                    for (const ob::PlannerSolution &s : pdef_->getSolutions())
                        if (!s.approximate_ && s.path_)
                            record(now, s.path_);
                    return haveExact_;
                }

                bool haveExact() const
                {
                    return haveExact_;
                }
                double firstTime() const
                {
                    return haveExact_ ? firstTime_ : kInf;
                }
                double firstCost() const
                {
                    return haveExact_ ? firstCost_ : kInf;
                }
                double bestCost() const
                {
                    return best_;
                }
                const ob::PathPtr &firstPath() const
                {
                    return firstPath_;
                }
                const std::vector<std::pair<double, double>> &progress() const
                {
                    return progress_;
                }

            private:
                /** \brief A solution from the callback, as a path from the start (planners differ in the order). */
                void reported(const std::vector<const ob::State *> &states)
                {
                    const double now = seconds(start_, Clock::now());
                    const ob::SpaceInformationPtr &si = pdef_->getSpaceInformation();
                    auto path = std::make_shared<og::PathGeometric>(si);
                    for (const ob::State *state : states)
                        path->append(state);
                    if (path->getStateCount() > 1u &&
                        si->distance(path->getState(0), pdef_->getStartState(0)) >
                            si->distance(path->getState(path->getStateCount() - 1u), pdef_->getStartState(0)))
                        path->reverse();
                    record(now, path);
                }

                void record(double now, const ob::PathPtr &path)
                {
                    const double cost = path->cost(objective_).value();
                    if (!haveExact_)
                    {
                        haveExact_ = true;
                        firstTime_ = now;
                        firstCost_ = cost;
                        firstPath_ = path;
                    }
                    if (cost < best_)
                    {
                        best_ = cost;
                        progress_.emplace_back(now, cost);
                    }
                }

                ob::ProblemDefinitionPtr pdef_;
                ob::OptimizationObjectivePtr objective_;
                Clock::time_point start_{};
                std::size_t seen_{0u};
                bool haveExact_{false};
                double firstTime_{kInf};
                double firstCost_{kInf};
                double best_{kInf};
                ob::PathPtr firstPath_;
                std::vector<std::pair<double, double>> progress_;
            };

            /** \brief Collision checks of one solve(): counts and the time they took. */
            struct CheckTally
            {
                unsigned long states{0u};
                unsigned long motions{0u};
                Clock::duration time{};
                /** \brief Inside a motion check: a motion validator that checks its states through the space
                    information (OMPL's discrete one) makes state checks that belong to the motion. */
                bool inMotion{false};
            };

            /** \brief A validity checker that counts and times the checks of another. */
            class CountingValidityChecker : public ob::StateValidityChecker
            {
            public:
                CountingValidityChecker(const ob::SpaceInformationPtr &si, ob::StateValidityCheckerPtr inner,
                                        CheckTally &tally)
                    : ob::StateValidityChecker(si), inner_(std::move(inner)), tally_(tally)
                {
                }
                bool isValid(const ob::State *state) const override
                {
                    if (tally_.inMotion)
                        return inner_->isValid(state);
                    const auto t = Clock::now();
                    const bool valid = inner_->isValid(state);
                    tally_.time += Clock::now() - t;
                    ++tally_.states;
                    return valid;
                }

            private:
                ob::StateValidityCheckerPtr inner_;
                CheckTally &tally_;
            };

            /** \brief A motion validator that counts and times the checks of another. */
            class CountingMotionValidator : public ob::MotionValidator
            {
            public:
                CountingMotionValidator(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner,
                                        CheckTally &tally)
                    : ob::MotionValidator(si), inner_(std::move(inner)), tally_(tally)
                {
                }
                bool checkMotion(const ob::State *a, const ob::State *b) const override
                {
                    const auto t = Clock::now();
                    tally_.inMotion = true;
                    const bool valid = inner_->checkMotion(a, b);
                    tally_.inMotion = false;
                    tally_.time += Clock::now() - t;
                    ++tally_.motions;
                    return valid;
                }
                bool checkMotion(const ob::State *a, const ob::State *b,
                                 std::pair<ob::State *, double> &lastValid) const override
                {
                    const auto t = Clock::now();
                    tally_.inMotion = true;
                    const bool valid = inner_->checkMotion(a, b, lastValid);
                    tally_.inMotion = false;
                    tally_.time += Clock::now() - t;
                    ++tally_.motions;
                    return valid;
                }

            private:
                ob::MotionValidatorPtr inner_;
                CheckTally &tally_;
            };

            /** \brief Whether a path is a real solution: it starts at the start, ends in the goal, and every state and
                motion passes the space information's checkers (the problem's own collision checker). */
            bool validSolution(const ob::PathPtr &path, const ob::ProblemDefinitionPtr &pdef)
            {
                const auto *geometric = path ? dynamic_cast<const og::PathGeometric *>(path.get()) : nullptr;
                if (geometric == nullptr || geometric->getStateCount() < 2u)
                    return false;
                const ob::SpaceInformationPtr &si = pdef->getSpaceInformation();
                const ob::State *first = geometric->getState(0);
                const ob::State *last = geometric->getState(geometric->getStateCount() - 1u);
                if (si->distance(first, pdef->getStartState(0)) > 1e-6 || !pdef->getGoal()->isSatisfied(last))
                    return false;
                for (std::size_t i = 0u; i < geometric->getStateCount(); ++i)
                    if (!si->isValid(geometric->getState(i)))
                        return false;
                for (std::size_t i = 0u; i + 1u < geometric->getStateCount(); ++i)
                    if (!si->checkMotion(geometric->getState(i), geometric->getState(i + 1u)))
                        return false;
                return true;
            }

            /** \brief Ends the process when a planner runs far past its termination condition (a planner that does
                not stop would otherwise hang the whole benchmark): it names the run and exits with code 3. */
            class Watchdog
            {
            public:
                explicit Watchdog(double grace) : grace_(grace), thread_([this] { loop(); })
                {
                }
                ~Watchdog()
                {
                    {
                        std::lock_guard<std::mutex> lock(mutex_);
                        stop_ = true;
                    }
                    wake_.notify_all();
                    thread_.join();
                }
                void arm(double limit, std::string what)
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(limit * 5.0 + grace_));
                    what_ = std::move(what);
                    armed_ = true;
                    wake_.notify_all();
                }
                void disarm()
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    armed_ = false;
                }

            private:
                void loop()
                {
                    std::unique_lock<std::mutex> lock(mutex_);
                    while (!stop_)
                    {
                        if (!armed_)
                        {
                            wake_.wait(lock);
                            continue;
                        }
                        if (wake_.wait_until(lock, deadline_) == std::cv_status::timeout && armed_ && !stop_ &&
                            Clock::now() >= deadline_)
                        {
                            std::cerr << "\narcnav_mbm: " << what_ << " ran far past its time limit; stopping the "
                                      << "benchmark (the logs of the families done so far are written)" << std::endl;
                            std::_Exit(3);
                        }
                    }
                }

                double grace_;
                std::mutex mutex_;
                std::condition_variable wake_;
                Clock::time_point deadline_{};
                std::string what_;
                bool armed_{false};
                bool stop_{false};
                std::thread thread_;
            };

            /** \brief A configuration of the problem as a state of the space. */
            ob::ScopedState<> configuration(const ob::SpaceInformationPtr &si, const std::vector<double> &values)
            {
                ob::ScopedState<> state(si->getStateSpace());
                for (std::size_t i = 0u; i < values.size(); ++i)
                    state[i] = values[i];
                return state;
            }

            RunResult runOnce(const std::string &plannerName, const Problem &problem, const ob::SpaceInformationPtr &si,
                              const Options &options, Watchdog &watchdog, CheckTally &tally)
            {
                auto pdef = std::make_shared<ob::ProblemDefinition>(si);
                pdef->setStartAndGoalStates(configuration(si, problem.start), configuration(si, problem.goals.front()));
                auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
                pdef->setOptimizationObjective(objective);

                SolutionWatch watch(pdef, objective);
                const PlannerSpec spec = parsePlannerSpec(plannerName);
                ob::PlannerPtr planner = planners::makePlanner(spec.name, si, spec.parameters);
                planner->setProblemDefinition(pdef);
                planner->setup();

                const bool stopAtFirst = options.stopAtFirst;
                ob::PlannerTerminationCondition ptc([&watch, stopAtFirst] { return watch.look() && stopAtFirst; });
                ob::PlannerTerminationCondition limit =
                    ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(options.timeLimit));

                watchdog.arm(options.timeLimit,
                             plannerName + " on " + problem.family + " problem " + std::to_string(problem.index));
                tally = CheckTally{};
                watch.start();
                const auto began = Clock::now();
                const ob::PlannerStatus status = planner->solve(limit);
                const auto ended = Clock::now();
                watchdog.disarm();
                watch.look();

                RunResult r;
                r.stateChecks = tally.states;
                r.motionChecks = tally.motions;
                r.checkSeconds = std::chrono::duration<double>(tally.time).count();
                r.problem = problem.index;
                r.status = static_cast<ob::PlannerStatus::StatusType>(status);
                r.time = seconds(began, ended);
                r.solved = watch.haveExact();
                r.firstTime = watch.firstTime();
                r.firstCost = watch.firstCost();
                r.bestCost = watch.bestCost();
                r.progress = watch.progress();
                for (double mark : options.marks)
                {
                    double c = kInf;
                    for (const auto &p : r.progress)
                        if (p.first <= mark)
                            c = p.second;
                    r.costAtMarks.push_back(c);
                }
                if (r.solved)
                {
                    r.firstValid = validSolution(watch.firstPath(), pdef);
                    const ob::PathPtr returned = pdef->getSolutionPath();
                    r.valid = validSolution(returned, pdef);
                    if (const auto *g = dynamic_cast<const og::PathGeometric *>(returned.get()))
                        r.states = static_cast<unsigned int>(g->getStateCount());
                }
                return r;
            }

            /** \brief "2 x <model>": the processor in one line, for the summary (the log carries OMPL's own
                description). */
            std::string cpuInfo()
            {
                std::ifstream in("/proc/cpuinfo");
                std::string line;
                unsigned int cpus = 0u;
                std::string model;
                while (std::getline(in, line))
                {
                    if (line.rfind("processor", 0) == 0)
                        ++cpus;
                    if (model.empty() && line.rfind("model name", 0) == 0)
                        model = trim(line.substr(line.find(':') + 1u));
                }
                return std::to_string(cpus) + " x " + (model.empty() ? "unknown CPU" : model);
            }

            std::string omplVersion()
            {
                return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                       std::to_string(OMPL_PATCH_VERSION);
            }

            std::string nowText()
            {
                const std::time_t t = std::time(nullptr);
                char text[64];
                std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", std::gmtime(&t));
                return text;
            }
        } // namespace

        std::string usage(const std::string &program)
        {
            return "Usage: " + program +
                   " --problems-file FILE.json [options]\n"
                   "Runs planners of the project's registry over MotionBenchMaker problems (the JSON of\n"
                   "benchmarks/mbm/mbm_convert.py) and writes one OMPL benchmark log per family.\n"
                   "  --problems-file FILE   the problems (required)\n"
                   "  --families A,B,...     families to run (default: all)\n"
                   "  --problems A:B         problems [A, B) of each family, 0-based in index order (default: all)\n"
                   "  --planners A,B,...     registry planner names, each with optional parameters as\n"
                   "                         NAME:key=value:key=value (default: BITstar2,RRTConnect,BITstar)\n"
                   "  --time SECONDS         limit of each run (default 1)\n"
                   "  --runs N               runs of each planner on each problem (default 1)\n"
                   "  --marks T1,T2,...      seconds at which the log gives the best cost (default 0.001,0.01,0.1,1)\n"
                   "  --mode first|anytime   stop each run at its first exact solution (default) or plan for the\n"
                   "                         whole limit\n"
                   "  --out DIR              output folder (default mbm_out)\n"
                   "  --seed N               OMPL's random seed (default 1)\n"
                   "  --count-checks         count and time every collision check (adds two clock readings per\n"
                   "                         check; the log and summary then split each run's time)\n"
                   "  --quiet                no progress bar\n";
        }

        Options parseArguments(const std::vector<std::string> &args)
        {
            Options o;
            std::string families, problems, plannerList, marks, mode = "first";
            bool quiet = false, help = false;
            CLI::App app("arcnav_mbm");
            app.set_help_flag();
            app.add_flag("-h,--help", help);
            app.add_option("--problems-file", o.problemsFile);
            app.add_option("--families", families);
            app.add_option("--problems", problems);
            app.add_option("--planners", plannerList);
            app.add_option("--time", o.timeLimit);
            app.add_option("--runs", o.runs);
            app.add_option("--marks", marks);
            app.add_option("--mode", mode);
            app.add_option("--out", o.outDir);
            app.add_option("--seed", o.seed);
            app.add_flag("--quiet", quiet);
            app.add_flag("--count-checks", o.countChecks);
            std::vector<std::string> reversed(args.rbegin(), args.rend());
            try
            {
                app.parse(reversed);
            }
            catch (const CLI::ParseError &e)
            {
                throw Error("command line", "", std::string("expected the options of --help: ") + e.what());
            }
            if (help)
                throw HelpRequested{usage("arcnav_mbm")};
            if (o.problemsFile.empty())
                throw Error("--problems-file", "", "expected the problems' JSON file (benchmarks/mbm/mbm_convert.py)");
            if (!(o.timeLimit > 0.0) || !std::isfinite(o.timeLimit))
                throw Error("--time", "", "expected a number of seconds > 0", std::to_string(o.timeLimit));
            if (o.runs == 0u)
                throw Error("--runs", "", "expected an integer >= 1", "0");
            if (mode != "first" && mode != "anytime")
                throw Error("--mode", "", "expected first or anytime", "'" + mode + "'");
            o.stopAtFirst = mode == "first";
            o.progress = !quiet;
            o.families = splitList(families);
            if (!problems.empty())
            {
                const auto colon = problems.find(':');
                const auto digits = [](const std::string &s)
                { return !s.empty() && s.size() < 9 && s.find_first_not_of("0123456789") == std::string::npos; };
                const std::string a = colon == std::string::npos ? "" : problems.substr(0, colon);
                const std::string b = colon == std::string::npos ? "" : problems.substr(colon + 1u);
                if (!digits(a) || !digits(b) || std::stoul(a) >= std::stoul(b))
                    throw Error("--problems", "", "expected A:B with integers 0 <= A < B", "'" + problems + "'");
                o.firstProblem = static_cast<unsigned int>(std::stoul(a));
                o.lastProblem = static_cast<unsigned int>(std::stoul(b));
            }
            if (!plannerList.empty())
            {
                o.planners.clear();
                for (const std::string &entry : splitList(plannerList))
                {
                    PlannerSpec spec = parsePlannerSpec(entry);
                    const std::string &name = spec.name;
                    const std::string canonical = planners::canonicalPlannerName(name);
                    if (canonical.empty())
                        throw Error("--planners", "",
                                    "expected planners of the registry: " + joined(planners::availablePlanners()),
                                    "'" + name + "'");
                    if (!planners::isAvailablePlanner(canonical))
                        throw Error("--planners", "",
                                    "expected a planner this OMPL (" + omplVersion() +
                                        ") has: " + joined(planners::availablePlanners()),
                                    "'" + name + "'");
                    std::string full = canonical;
                    for (const auto &kv : spec.parameters)
                        full += ":" + kv.first + "=" + kv.second;
                    o.planners.push_back(full);
                }
                if (o.planners.empty())
                    throw Error("--planners", "", "expected at least one planner name");
            }
            if (!marks.empty())
            {
                o.marks.clear();
                for (const std::string &m : splitList(marks))
                {
                    char *end = nullptr;
                    const double v = std::strtod(m.c_str(), &end);
                    if (end == m.c_str() || *end != '\0' || !(v > 0.0) || !std::isfinite(v) ||
                        (!o.marks.empty() && v <= o.marks.back()))
                        throw Error("--marks", "", "expected increasing numbers of seconds > 0", "'" + m + "'");
                    o.marks.push_back(v);
                }
            }
            return o;
        }

        PlannerSpec parsePlannerSpec(const std::string &text)
        {
            PlannerSpec spec;
            std::stringstream in(text);
            std::string part;
            std::getline(in, spec.name, ':');
            while (std::getline(in, part, ':'))
            {
                const auto eq = part.find('=');
                if (eq == std::string::npos || eq == 0u || eq + 1u == part.size())
                    throw Error("--planners", "", "expected NAME or NAME:key=value:key=value", "'" + text + "'");
                spec.parameters[part.substr(0, eq)] = part.substr(eq + 1u);
            }
            if (spec.name.empty())
                throw Error("--planners", "", "expected NAME or NAME:key=value:key=value", "'" + text + "'");
            return spec;
        }

        ProblemFile loadProblems(const std::string &path, unsigned int dimension)
        {
            const YAML::Node root = loadYamlFile(path);
            YamlFields top(root, path, "", "a map with robot, joints and problems");
            ProblemFile file;
            file.robot = top.string("robot", "");
            if (top.has("joints"))
                for (const YAML::Node &j : top.get("joints"))
                    file.joints.push_back(j.as<std::string>(""));
            const YAML::Node families = top.require("problems", "a map from family name to a list of problems");
            if (!families.IsMap() || families.size() == 0)
                top.fail(families, "problems", "expected a map from family name to a list of problems",
                         describe(families));
            for (const auto &entry : families)
            {
                const std::string family = entry.first.as<std::string>("");
                const YAML::Node list = entry.second;
                if (family.empty() || !list.IsSequence())
                    top.fail(list, "problems." + family, "expected a list of problems", describe(list));
                std::vector<Problem> &problems = file.families[family];
                for (std::size_t i = 0u; i < list.size(); ++i)
                {
                    const std::string where = "problems." + family + "[" + std::to_string(i) + "]";
                    YamlFields p(list[i], path, where, "a problem (a map)");
                    Problem problem;
                    problem.family = family;
                    problem.index = static_cast<int>(p.integer("index", static_cast<long long>(i), 0, 1 << 30));
                    problem.valid = p.boolean("valid", true);
                    problem.start = p.numbers("start", dimension, true, Range::finite());
                    const YAML::Node goals = p.require("goals", "a list of goal configurations");
                    if (!goals.IsSequence() || goals.size() == 0)
                        p.fail(goals, "goals", "expected a list of goal configurations", describe(goals));
                    for (std::size_t g = 0u; g < goals.size(); ++g)
                    {
                        const std::string name = "goals[" + std::to_string(g) + "]";
                        if (!goals[g].IsSequence() || goals[g].size() != dimension)
                            p.fail(goals[g], name, "expected a list of " + std::to_string(dimension) + " numbers",
                                   describe(goals[g]));
                        std::vector<double> goal;
                        for (std::size_t k = 0u; k < dimension; ++k)
                            goal.push_back(
                                p.toNumber(goals[g][k], name + "[" + std::to_string(k) + "]", Range::finite()));
                        problem.goals.push_back(goal);
                    }
                    const std::pair<const char *, Obstacle::Kind> kinds[] = {{"sphere", Obstacle::Kind::Sphere},
                                                                             {"cylinder", Obstacle::Kind::Cylinder},
                                                                             {"box", Obstacle::Kind::Box}};
                    for (const auto &kind : kinds)
                    {
                        const YAML::Node objects = p.get(kind.first);
                        if (!objects)
                            continue;
                        if (!objects.IsSequence())
                            p.fail(objects, kind.first, "expected a list of obstacles", describe(objects));
                        for (std::size_t k = 0u; k < objects.size(); ++k)
                        {
                            YamlFields o(objects[k], path, where + "." + kind.first + "[" + std::to_string(k) + "]",
                                         "an obstacle (a map)");
                            Obstacle obstacle;
                            obstacle.kind = kind.second;
                            obstacle.name = o.string("name", "");
                            const std::string positionKey = o.has("position") ? "position" : "center";
                            const auto position = o.numbers(positionKey, 3, true, Range::finite());
                            std::copy(position.begin(), position.end(), obstacle.position.begin());
                            if (kind.second != Obstacle::Kind::Sphere)
                            {
                                const auto euler = o.numbers("orientation_euler_xyz", 3, true, Range::finite());
                                std::copy(euler.begin(), euler.end(), obstacle.eulerXyz.begin());
                            }
                            if (kind.second == Obstacle::Kind::Box)
                            {
                                const auto half = o.numbers("half_extents", 3, true, Range::positive());
                                std::copy(half.begin(), half.end(), obstacle.halfExtents.begin());
                            }
                            else
                                obstacle.radius = o.requiredNumber("radius", Range::positive());
                            if (kind.second == Obstacle::Kind::Cylinder)
                                obstacle.length = o.requiredNumber("length", Range::positive());
                            problem.obstacles.push_back(obstacle);
                        }
                    }
                    problems.push_back(std::move(problem));
                }
                std::stable_sort(problems.begin(), problems.end(),
                                 [](const Problem &a, const Problem &b) { return a.index < b.index; });
            }
            return file;
        }

        std::map<std::string, std::vector<Problem>> selectProblems(const ProblemFile &file, const Options &options)
        {
            std::vector<std::string> names;
            for (const auto &f : file.families)
                names.push_back(f.first);
            std::map<std::string, std::vector<Problem>> chosen;
            for (const std::string &family : options.families.empty() ? names : options.families)
            {
                const auto it = file.families.find(family);
                if (it == file.families.end())
                    throw Error("--families", "", "expected families of " + options.problemsFile + ": " + joined(names),
                                "'" + family + "'");
                const std::vector<Problem> &all = it->second;
                const std::size_t first = std::min<std::size_t>(options.firstProblem, all.size());
                const std::size_t last =
                    options.lastProblem == 0u ? all.size() : std::min<std::size_t>(options.lastProblem, all.size());
                if (first >= last)
                    throw Error("--problems", "",
                                "expected a range that leaves problems of family " + family + " (it has " +
                                    std::to_string(all.size()) + ")");
                chosen[family].assign(all.begin() + static_cast<std::ptrdiff_t>(first),
                                      all.begin() + static_cast<std::ptrdiff_t>(last));
            }
            return chosen;
        }

        FamilyResults runFamily(const std::string &family, const std::vector<Problem> &problems, const Options &options,
                                Backend &backend, std::ostream &progress)
        {
            FamilyResults results;
            results.family = family;
            for (const std::string &name : options.planners)
                results.planners.emplace_back(name, std::vector<RunResult>{});
            ProgressBar bar(progress, options.progress);
            Watchdog watchdog(30.0);
            CheckTally tally;
            const auto began = Clock::now();
            const std::size_t total = problems.size() * options.planners.size() * options.runs;
            std::size_t done = 0u;
            for (const Problem &problem : problems)
            {
                if (!problem.valid)
                {
                    results.invalidProblems.push_back(problem.index);
                    done += options.planners.size() * options.runs;
                    continue;
                }
                const ob::SpaceInformationPtr si = backend.prepare(problem);
                if (options.countChecks)
                {
                    si->setStateValidityChecker(
                        std::make_shared<CountingValidityChecker>(si, si->getStateValidityChecker(), tally));
                    si->setMotionValidator(
                        std::make_shared<CountingMotionValidator>(si, si->getMotionValidator(), tally));
                    si->setup();
                }
                if (!si->isValid(configuration(si, problem.start).get()) ||
                    !si->isValid(configuration(si, problem.goals.front()).get()))
                {
                    results.invalidProblems.push_back(problem.index);
                    done += options.planners.size() * options.runs;
                    continue;
                }
                for (auto &planner : results.planners)
                    for (unsigned int run = 0u; run < options.runs; ++run)
                    {
                        if (options.progress)
                            bar.show(family + " " + planner.first, static_cast<double>(done) / total,
                                     "problem " + std::to_string(problem.index));
                        RunResult r = runOnce(planner.first, problem, si, options, watchdog, tally);
                        r.run = run;
                        planner.second.push_back(std::move(r));
                        ++done;
                    }
            }
            if (options.progress)
            {
                bar.show(family, 1.0);
                bar.endLine();
            }
            results.seconds = seconds(began, Clock::now());
            return results;
        }

        void writeLog(std::ostream &out, const FamilyResults &results, const Options &options, const Backend &backend)
        {
            std::size_t runsPerPlanner = 0u;
            for (const auto &p : results.planners)
                runsPerPlanner = std::max(runsPerPlanner, p.second.size());
            out << "OMPL version " << omplVersion() << "\n";
            out << "Experiment " << results.family << "\n";
            out << "5 experiment properties\n";
            out << "robot STRING = " << backend.robot() << "\n";
            out << "problems_file STRING = " << options.problemsFile << "\n";
            out << "mode STRING = " << (options.stopAtFirst ? "first" : "anytime") << "\n";
            out << "invalid_problems INTEGER = " << results.invalidProblems.size() << "\n";
            out << "dimension INTEGER = " << backend.dimension() << "\n";
            out << "Running on " << ompl::machine::getHostname() << "\n";
            out << "Starting at " << nowText() << "\n";
            out << "<<<|\n" << backend.description() << "\n|>>>\n";
            out << "<<<|\n" << ompl::machine::getCPUInfo() << "|>>>\n";
            out << options.seed << " is the random seed\n";
            out << options.timeLimit << " seconds per run\n";
            out << "0 MB per run\n";
            out << runsPerPlanner << " runs per planner\n";
            out << results.seconds << " seconds spent to collect the data\n";
            out << "1 enum type\nstatus";
            for (int i = 0; i < ob::PlannerStatus::TYPE_COUNT; ++i)
                out << '|' << ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(i)).asString();
            out << "\n" << results.planners.size() << " planners\n";

            std::vector<std::string> columns = {"best_cost REAL",
                                                "first_solution_cost REAL",
                                                "first_solution_valid BOOLEAN",
                                                "path_states INTEGER",
                                                "problem INTEGER",
                                                "run_index INTEGER",
                                                "solved BOOLEAN",
                                                "status ENUM",
                                                "time REAL",
                                                "time_first_solution REAL",
                                                "valid BOOLEAN"};
            for (double mark : options.marks)
                columns.push_back("cost_at_" + markName(mark) + " REAL");
            if (options.countChecks)
                columns.insert(columns.end(), {"state_checks INTEGER", "motion_checks INTEGER", "check_time REAL"});
            std::sort(columns.begin(), columns.end());
            for (const auto &planner : results.planners)
            {
                out << "geometric_" << planner.first << "\n0 common properties\n";
                out << columns.size() << " properties for each run\n";
                for (const std::string &c : columns)
                    out << c << "\n";
                out << planner.second.size() << " runs\n";
                for (const RunResult &r : planner.second)
                {
                    std::map<std::string, std::string> values = {
                        {"best_cost REAL", real(r.bestCost)},
                        {"first_solution_cost REAL", real(r.firstCost)},
                        {"first_solution_valid BOOLEAN", r.firstValid ? "1" : "0"},
                        {"path_states INTEGER", std::to_string(r.states)},
                        {"problem INTEGER", std::to_string(r.problem)},
                        {"run_index INTEGER", std::to_string(r.run)},
                        {"solved BOOLEAN", r.solved ? "1" : "0"},
                        {"time REAL", real(r.time)},
                        {"time_first_solution REAL", real(r.firstTime)},
                        {"valid BOOLEAN", r.valid ? "1" : "0"}};
                    values["status ENUM"] = std::to_string(static_cast<int>(r.status));
                    for (std::size_t m = 0u; m < options.marks.size(); ++m)
                        values["cost_at_" + markName(options.marks[m]) + " REAL"] = real(r.costAtMarks[m]);
                    values["state_checks INTEGER"] = std::to_string(r.stateChecks);
                    values["motion_checks INTEGER"] = std::to_string(r.motionChecks);
                    values["check_time REAL"] = real(r.checkSeconds);
                    for (const std::string &c : columns)
                        out << values[c] << "; ";
                    out << "\n";
                }
                // The best cost at each improvement, as OMPL's progress properties (what PDT-style plots read).
                out << "2 progress properties for each run\nbest cost REAL\ntime REAL\n";
                out << planner.second.size() << " runs\n";
                for (const RunResult &r : planner.second)
                {
                    for (const auto &p : r.progress)
                        out << real(p.second) << "," << real(p.first) << ",;";
                    out << "\n";
                }
                out << ".\n";
            }
        }

        std::string summaryTable(const std::vector<FamilyResults> &families, const Options &options)
        {
            std::ostringstream t;
            t << "| family | planner | success | median first | p95 first | first cost |";
            for (double m : options.marks)
                t << " cost @" << formatTime(m) << " |";
            t << " valid |\n|---|---|---|---|---|---|";
            for (std::size_t i = 0u; i < options.marks.size(); ++i)
                t << "---|";
            t << "---|\n";
            for (const FamilyResults &f : families)
                for (const auto &planner : f.planners)
                {
                    const auto &runs = planner.second;
                    std::vector<double> first, firstCost;
                    std::size_t solved = 0u, valid = 0u;
                    for (const RunResult &r : runs)
                    {
                        first.push_back(r.firstTime);
                        firstCost.push_back(r.firstCost);
                        solved += r.solved ? 1u : 0u;
                        valid += r.solved && r.valid && r.firstValid ? 1u : 0u;
                    }
                    const double n = static_cast<double>(std::max<std::size_t>(runs.size(), 1u));
                    t << "| " << f.family << " | " << planner.first << " | " << std::fixed << std::setprecision(0)
                      << 100.0 * solved / n << " % | " << formatTime(quantile(first, 0.5)) << " | "
                      << formatTime(quantile(first, 0.95)) << " | " << formatCost(quantile(firstCost, 0.5)) << " |";
                    for (std::size_t m = 0u; m < options.marks.size(); ++m)
                    {
                        std::vector<double> c;
                        for (const RunResult &r : runs)
                            c.push_back(r.costAtMarks[m]);
                        t << " " << formatCost(quantile(c, 0.5)) << " |";
                    }
                    t << " " << std::fixed << std::setprecision(0) << (solved ? 100.0 * valid / solved : 0.0)
                      << " % |\n";
                }
            if (!options.countChecks)
                return t.str();
            t << "\nCollision checks during solve() (medians over runs; \"other\" is solve() time outside the "
                 "checks)\n\n| family | planner | solve time | state checks | motion checks | check time | other | "
                 "checks' share |\n|---|---|---|---|---|---|---|---|\n";
            for (const FamilyResults &f : families)
                for (const auto &planner : f.planners)
                {
                    std::vector<double> time, states, motions, check, other, share;
                    for (const RunResult &r : planner.second)
                    {
                        time.push_back(r.time);
                        states.push_back(static_cast<double>(r.stateChecks));
                        motions.push_back(static_cast<double>(r.motionChecks));
                        check.push_back(r.checkSeconds);
                        other.push_back(r.time - r.checkSeconds);
                        share.push_back(r.time > 0.0 ? r.checkSeconds / r.time : 0.0);
                    }
                    t << "| " << f.family << " | " << planner.first << " | " << formatTime(quantile(time, 0.5)) << " | "
                      << std::setprecision(0) << quantile(states, 0.5) << " | " << quantile(motions, 0.5) << " | "
                      << formatTime(quantile(check, 0.5)) << " | " << formatTime(quantile(other, 0.5)) << " | "
                      << 100.0 * quantile(share, 0.5) << " % |\n";
                }
            return t.str();
        }

        unsigned int runBenchmark(const Options &options, Backend &backend, std::ostream &out, std::ostream &progress)
        {
            // Every planner and its parameters, made once on a stand-in space before anything runs (after the caller
            // seeded OMPL: making a planner starts its random number generator).
            {
                auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(1u));
                for (const std::string &entry : options.planners)
                {
                    const PlannerSpec spec = parsePlannerSpec(entry);
                    try
                    {
                        planners::makePlanner(spec.name, si, spec.parameters);
                    }
                    catch (const std::exception &e)
                    {
                        throw Error("--planners", "", std::string("expected parameters the planner takes: ") + e.what(),
                                    "'" + entry + "'");
                    }
                }
            }
            const ProblemFile file = loadProblems(options.problemsFile, backend.dimension());
            if (!file.robot.empty() && file.robot != backend.robot())
                throw Error(options.problemsFile, "robot", "expected problems for " + backend.robot(),
                            "'" + file.robot + "'");
            const auto chosen = selectProblems(file, options);
            std::error_code ec;
            std::filesystem::create_directories(options.outDir, ec);
            if (ec)
                throw Error("--out", "", "expected a folder that can be made", options.outDir + ": " + ec.message());
            std::vector<FamilyResults> all;
            unsigned int invalidPaths = 0u;
            for (const auto &family : chosen)
            {
                all.push_back(runFamily(family.first, family.second, options, backend, progress));
                const std::string path = options.outDir + "/mbm_" + family.first + ".log";
                std::ofstream log(path);
                writeLog(log, all.back(), options, backend);
                if (!log)
                    throw Error(path, "", "expected a file that can be written");
                for (const auto &planner : all.back().planners)
                    for (const RunResult &r : planner.second)
                        invalidPaths += r.solved && !(r.valid && r.firstValid) ? 1u : 0u;
                if (!all.back().invalidProblems.empty())
                    out << family.first << ": " << all.back().invalidProblems.size()
                        << " problems with an invalid start or goal are not run\n";
            }
            const std::string table = summaryTable(all, options);
            std::ofstream summary(options.outDir + "/summary.md");
            summary << "MotionBenchMaker (" << backend.robot() << "), mode "
                    << (options.stopAtFirst ? "first" : "anytime") << ", " << options.timeLimit << " s per run, "
                    << options.runs << " run(s) per problem, seed " << options.seed << ", " << nowText() << " UTC, "
                    << cpuInfo() << ", OMPL " << omplVersion() << "\n\n"
                    << table;
            out << table;
            return invalidPaths;
        }
    } // namespace mbm
} // namespace arcnav
