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

// planner_soak: 2BIT* used as MoveIt uses a planner. One planner object per space answers many consecutive queries,
// each with a new random valid start and goal and a new ProblemDefinition handed over with setProblemDefinition();
// a third of the queries (seeded) call clear() first, half of those before and half after the new problem definition
// is set. The queries cycle through the spaces of the chosen problems of a problem set (default: geb079_sphere R^3,
// lab_ground SE(2) and geb079_box SE(3) of benchmarks/problems/sets/maps3d.yaml, built by the runner's factory).
//
//   planner_soak [--queries N] [--time T|LO:HI] [--seed S] [--out DIR] [--map PATH] [--set FILE] [--problem NAME...]
//                [--rss-every K] [--verbose]
//
// An OMPL planner is bound to the SpaceInformation it is constructed with (Planner has no way to re-point si_), so
// "one planner object" is one per space, each reused for every query in its space for the whole run.
//
// While the queries run, a second thread reads every progress property of every planner, over and over (a short pause
// between rounds), and checks that each value is a well-formed number of the property's SQL type. Every path the
// problem definition holds after a query (exact and approximate) is re-validated: PathGeometric::check(), bounds and
// validity of every state, the space information's motion validator on every segment, the first state equal to the
// start, and the last state in the goal (exact) or at the distance from it that the solution reports (approximate).
// The returned status must agree with the problem definition.
//
// Output: a progress line on stderr every 5 %; a summary on stdout and in DIR/summary.md (default ./planner_soak_out):
// exact / approximate / unsolved counts per space, invalid paths, exceptions, median and p95 wall time per query,
// resident memory (VmRSS) and heap in use after 100, 1,000 and 10,000 queries; DIR/rss.csv (both every K queries) and
// DIR/failures.txt (each failed query with its index, space, seed, start, goal and path). Exit status: 0 when every
// path was valid and nothing threw, 1 otherwise, 2 for a bad option or problem set. To replay the run up to a failed
// query k, pass the same options with --queries k+1 (the planners' internal state depends on all earlier queries).
#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <malloc.h>
#include <sys/stat.h>

#include <CLI/CLI.hpp>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/config.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <ompl/geometric/planners/bitstar2/BITstar2.h>

#include "arcnav/benchmark/Allocator.h"
#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/ProblemFactory.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ab = arcnav::benchmark;

namespace
{
    using Clock = std::chrono::steady_clock;

    double secondsSince(Clock::time_point start)
    {
        return std::chrono::duration<double>(Clock::now() - start).count();
    }

    struct Options
    {
        std::size_t queries{10000u};
        std::string time{"0.05:0.15"};
        double timeLow{0.05};
        double timeHigh{0.15};
        std::uint32_t seed{1u};
        std::string out{"planner_soak_out"};
        std::string map;
        std::string set{PLANNER_SOAK_DEFAULT_SET};
        std::vector<std::string> problems{"geb079_sphere", "lab_ground", "geb079_box"};
        std::size_t rssEvery{10u};
        bool verbose{false};
    };

    /** \brief Parses "T" or "LO:HI" (seconds, 0 < LO <= HI). Throws arcnav::Error naming --time. */
    void parseTimeRange(Options &o)
    {
        const std::size_t colon = o.time.find(':');
        auto number = [&o](const std::string &text)
        {
            char *end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (text.empty() || *end != '\0' || !(value > 0.0) || !std::isfinite(value))
                throw arcnav::Error("--time", "", "expected seconds > 0 as T or LO:HI", "'" + o.time + "'");
            return value;
        };
        o.timeLow = number(o.time.substr(0u, colon));
        o.timeHigh = colon == std::string::npos ? o.timeLow : number(o.time.substr(colon + 1u));
        if (o.timeHigh < o.timeLow)
            throw arcnav::Error("--time", "", "expected LO <= HI", "'" + o.time + "'");
    }

    /** \brief Resident memory of this process in MiB (VmRSS of /proc/self/status), NaN when unreadable. */
    double residentMiB()
    {
        std::ifstream status("/proc/self/status");
        std::string line;
        while (std::getline(status, line))
        {
            if (line.compare(0u, 6u, "VmRSS:") == 0)
                return std::strtod(line.c_str() + 6, nullptr) / 1024.0;
        }
        return std::numeric_limits<double>::quiet_NaN();
    }

    /** \brief Heap in use in MiB (mallinfo2: glibc's main arena, where the planning thread allocates). Finer than
        VmRSS, which keeps pages that were touched once; not meaningful under AddressSanitizer (its own allocator). */
    double heapInUseMiB()
    {
        const struct mallinfo2 info = mallinfo2();
        return static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
    }

    double quantile(std::vector<double> values, double q)
    {
        if (values.empty())
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        // Nearest rank: the smallest value with at least q of the values at or below it.
        const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(values.size())));
        return values[std::min(values.size() - 1u, rank == 0u ? 0u : rank - 1u)];
    }

    std::string fixed(double value, int precision)
    {
        if (std::isnan(value))
            return "n/a";
        std::ostringstream out;
        out << std::fixed << std::setprecision(precision) << value;
        return out.str();
    }

    std::string reals(const ob::SpaceInformation &si, const ob::State *state)
    {
        std::vector<double> values;
        si.getStateSpace()->copyToReals(values, state);
        std::ostringstream out;
        out << std::setprecision(std::numeric_limits<double>::max_digits10) << "[";
        for (std::size_t i = 0u; i < values.size(); ++i)
            out << (i == 0u ? "" : ", ") << values[i];
        out << "]";
        return out.str();
    }

    /** \brief Counts OMPL's warnings and errors (and keeps the first few) instead of printing them in the middle of
        the progress lines; with --verbose prints everything as well. */
    class MessageCounter : public ompl::msg::OutputHandler
    {
    public:
        explicit MessageCounter(bool echo) : echo_(echo)
        {
        }

        void log(const std::string &text, ompl::msg::LogLevel level, const char *filename, int line) override
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (echo_)
                std::cerr << "ompl: " << text << "\n";
            if (level == ompl::msg::LOG_WARN || level == ompl::msg::LOG_ERROR)
            {
                ++(level == ompl::msg::LOG_WARN ? warnings_ : errors_);
                // One entry per place in the source: its count and its first text.
                const std::string where = std::string(filename) + ":" + std::to_string(line);
                auto it =
                    std::find_if(first_.begin(), first_.end(), [&where](const Message &m) { return m.where == where; });
                if (it != first_.end())
                    ++it->count;
                else if (first_.size() < 10u)
                    first_.push_back({where, (level == ompl::msg::LOG_WARN ? "warning: " : "error: ") + text, 1u});
            }
        }

        std::size_t warnings() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return warnings_;
        }
        std::size_t errors() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return errors_;
        }
        /** \brief A place in the source that logged, how often, and its first message. */
        struct Message
        {
            std::string where;
            std::string text;
            std::size_t count;
        };
        std::vector<Message> first() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            return first_;
        }

    private:
        bool echo_;
        mutable std::mutex mutex_;
        std::size_t warnings_{0u};
        std::size_t errors_{0u};
        std::vector<Message> first_;
    };

    /** \brief Reads every progress property of every planner from its own thread, round after round, until stopped,
        and checks each value against the SQL type that ends the property's name. */
    class ProgressReader
    {
    public:
        explicit ProgressReader(std::vector<const ob::Planner *> planners) : planners_(std::move(planners))
        {
        }
        ~ProgressReader()
        {
            stop();
        }

        void start()
        {
            thread_ = std::thread([this] { run(); });
        }
        void stop()
        {
            stop_ = true;
            if (thread_.joinable())
                thread_.join();
        }

        std::size_t reads() const
        {
            return reads_.load();
        }
        std::size_t rounds() const
        {
            return rounds_.load();
        }
        std::size_t malformed() const
        {
            return malformed_.load();
        }
        std::size_t properties() const
        {
            std::size_t n = 0u;
            for (const ob::Planner *planner : planners_)
                n += planner->getPlannerProgressProperties().size();
            return n;
        }
        /** \brief The first malformed value (call after stop()). */
        const std::string &firstMalformed() const
        {
            return firstMalformed_;
        }

    private:
        static bool wellFormed(const std::string &name, const std::string &value)
        {
            const std::string type = name.substr(name.find_last_of(' ') + 1u);
            char *end = nullptr;
            if (type == "INTEGER" || type == "BOOLEAN")
            {
                std::strtoll(value.c_str(), &end, 10);
                return !value.empty() && *end == '\0';
            }
            if (type == "REAL" || type == "DOUBLE")
            {
                std::strtod(value.c_str(), &end); // accepts "inf" and "nan" (an unsolved best cost is infinite)
                return !value.empty() && *end == '\0';
            }
            return !value.empty(); // VARCHAR and others: any text
        }

        void run()
        {
            while (!stop_.load())
            {
                for (const ob::Planner *planner : planners_)
                {
                    for (const auto &property : planner->getPlannerProgressProperties())
                    {
                        std::string value;
                        bool ok = false;
                        try
                        {
                            value = property.second();
                            ok = wellFormed(property.first, value);
                        }
                        catch (const std::exception &e)
                        {
                            value = std::string("exception: ") + e.what();
                        }
                        ++reads_;
                        if (!ok && malformed_++ == 0u)
                            firstMalformed_ = planner->getName() + " '" + property.first + "' = '" + value + "'";
                    }
                }
                ++rounds_;
                std::this_thread::sleep_for(std::chrono::microseconds(200));
            }
        }

        std::vector<const ob::Planner *> planners_;
        std::thread thread_;
        std::atomic<bool> stop_{false};
        std::atomic<std::size_t> reads_{0u};
        std::atomic<std::size_t> rounds_{0u};
        std::atomic<std::size_t> malformed_{0u};
        std::string firstMalformed_;
    };

    /** \brief What happened in one space. */
    struct SpaceStats
    {
        std::size_t queries{0u};
        std::size_t exact{0u};
        std::size_t approximate{0u};
        std::size_t unsolved{0u};
        std::size_t other{0u}; // any other status (INVALID_START, CRASH, ...): listed in failures.txt
        std::size_t cleared{0u};
        std::size_t paths{0u};
        std::size_t invalidPaths{0u};
        std::size_t inconsistent{0u}; // status and problem definition disagree
        std::size_t exceptions{0u};
        std::size_t samplingFailures{0u};
        double maxOverrun{0.0}; // solve() wall time beyond its limit [s]
        std::size_t maxOverrunQuery{0u};
        std::vector<double> solveSeconds;
        std::vector<double> querySeconds;
    };

    /** \brief One space: its problem, the planner reused for all its queries, and the start and goal sampler. */
    struct Space
    {
        std::string name;
        std::string description;
        arcnav::problems::Problem problem;
        std::shared_ptr<og::BITstar2> planner;
        ob::StateSamplerPtr sampler;
        SpaceStats stats;
    };

    std::string describe(const ab::ProblemSpec &spec)
    {
        const auto &m = spec.map.options;
        std::string where = spec.kind == "octomap" ? spec.map.file : "sim world " + spec.map.world;
        std::string space = m.space == "r3" ? "R^3" : m.space == "se2" ? "SE(2)" : m.space == "se3" ? "SE(3)" : m.space;
        return space + ", " + m.robot + ", " + m.engine + " engine, " + where;
    }

    /** \brief Builds the named problems of the set, with --map replacing the map file of its octomap problems. */
    std::vector<Space> loadSpaces(const Options &o)
    {
        const ab::ProblemSet set = ab::loadProblemSet(o.set);
        std::vector<Space> spaces;
        for (const std::string &name : o.problems)
        {
            auto it = std::find_if(set.problems.begin(), set.problems.end(),
                                   [&name](const ab::ProblemSpec &spec) { return spec.name == name; });
            if (it == set.problems.end())
                throw arcnav::Error("--problem", "", "expected the name of a problem of " + o.set, "'" + name + "'");
            ab::ProblemSpec spec = *it;
            if (spec.kind != "octomap" && spec.kind != "sim_world")
                throw arcnav::Error("--problem", "", "expected a 3D-map problem (kind octomap or sim_world)",
                                    "'" + name + "' of kind " + spec.kind);
            if (spec.kind == "octomap" && !o.map.empty())
                spec.map.file = o.map;
            Space space;
            space.name = name;
            space.description = describe(spec);
            space.problem = ab::makeProblem(spec);
            spaces.push_back(std::move(space));
        }
        return spaces;
    }

    /** \brief A uniformly random state inside the bounds that the validity checker accepts; false after many tries. */
    bool sampleValid(const Space &space, ob::State *state)
    {
        const ob::SpaceInformation &si = *space.problem.si();
        for (int attempt = 0; attempt < 100000; ++attempt)
        {
            space.sampler->sampleUniform(state);
            if (si.satisfiesBounds(state) && si.isValid(state))
                return true;
        }
        return false;
    }

    /** \brief Re-validates one solution path independently of the planner; returns what is wrong ("" = valid). */
    std::string checkPath(const ob::SpaceInformation &si, const ob::PlannerSolution &solution, const ob::State *start,
                          const ob::Goal &goal)
    {
        const auto path = std::dynamic_pointer_cast<og::PathGeometric>(solution.path_);
        if (!path)
            return "the path is not a PathGeometric";
        const std::size_t n = path->getStateCount();
        if (n == 0u)
            return "the path has no states";
        std::ostringstream why;
        if (!path->check())
            why << "PathGeometric::check() fails; ";
        for (std::size_t i = 0u; i < n; ++i)
        {
            if (!si.satisfiesBounds(path->getState(i)))
                why << "state " << i << " is out of bounds; ";
            if (!si.isValid(path->getState(i)))
                why << "state " << i << " is invalid; ";
        }
        for (std::size_t i = 0u; i + 1u < n; ++i)
        {
            if (!si.checkMotion(path->getState(i), path->getState(i + 1u)))
                why << "motion " << i << "-" << i + 1u << " is invalid; ";
        }
        const double tolerance = 1e-9 * (1.0 + si.getMaximumExtent());
        const double startDistance = si.distance(path->getState(0u), start);
        if (!(startDistance <= tolerance))
            why << "the first state is " << startDistance << " from the start; ";
        double goalDistance = std::numeric_limits<double>::quiet_NaN();
        const bool inGoal = goal.isSatisfied(path->getState(n - 1u), &goalDistance);
        if (!solution.approximate_ && !inGoal)
            why << "the last state of an exact solution is " << goalDistance << " from the goal; ";
        if (solution.approximate_ &&
            !(std::abs(goalDistance - solution.difference_) <= 1e-9 * (1.0 + std::abs(goalDistance))))
            why << "an approximate solution reports difference " << solution.difference_ << " but its last state is "
                << goalDistance << " from the goal; ";
        std::string text = why.str();
        return text.empty() ? text : text.substr(0u, text.size() - 2u);
    }

    /** \brief What the status says against what the problem definition holds; "" when they agree. */
    std::string checkStatus(const ob::PlannerStatus &status, const ob::ProblemDefinition &pdef)
    {
        switch (static_cast<ob::PlannerStatus::StatusType>(status))
        {
            case ob::PlannerStatus::EXACT_SOLUTION:
                return pdef.hasExactSolution() ? "" : "status EXACT_SOLUTION without an exact solution";
            case ob::PlannerStatus::APPROXIMATE_SOLUTION:
                return pdef.hasSolution() && pdef.hasApproximateSolution()
                           ? ""
                           : "status APPROXIMATE_SOLUTION without an approximate solution";
            case ob::PlannerStatus::TIMEOUT:
                return pdef.hasSolution() ? "status TIMEOUT with a solution" : "";
            default:
                return "";
        }
    }

    struct Failure
    {
        std::size_t query;
        std::string space;
        std::string what;
        std::string details;
    };

    struct Run
    {
        std::vector<Failure> failures;
        struct Checkpoint
        {
            std::size_t queries;
            double rssMiB;
            double heapMiB;
        };
        std::vector<Checkpoint> checkpoints;
        double seconds{0.0};
    };

    /** \brief One query in `space`; returns the failures it found (appended to run.failures). */
    void runQuery(std::size_t index, Space &space, std::mt19937 &rng, const Options &o, Run &run)
    {
        SpaceStats &stats = space.stats;
        ++stats.queries;
        const ob::SpaceInformationPtr &si = space.problem.si();
        const double limit = std::uniform_real_distribution<double>(o.timeLow, o.timeHigh)(rng);
        const double clearDraw = std::uniform_real_distribution<double>(0.0, 1.0)(rng);
        const bool clearBefore = clearDraw < 1.0 / 6.0;
        const bool clearAfter = !clearBefore && clearDraw < 1.0 / 3.0;
        stats.cleared += clearBefore || clearAfter ? 1u : 0u;

        const Clock::time_point queryStart = Clock::now();
        ob::ScopedState<> start(si);
        ob::ScopedState<> goal(si);
        if (!sampleValid(space, start.get()) || !sampleValid(space, goal.get()))
        {
            ++stats.samplingFailures;
            return;
        }
        auto context = [&]()
        {
            std::ostringstream out;
            out << "seed " << o.seed << ", time limit " << limit << " s, clear() "
                << (clearBefore  ? "before"
                    : clearAfter ? "after"
                                 : "not called around")
                << " setProblemDefinition, "
                << "start " << reals(*si, start.get()) << ", goal " << reals(*si, goal.get());
            return out.str();
        };

        try
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->setStartAndGoalStates(start.get(), goal.get());
            pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
            if (clearBefore)
                space.planner->clear();
            space.planner->setProblemDefinition(pdef);
            if (clearAfter)
                space.planner->clear();

            const Clock::time_point solveStart = Clock::now();
            const ob::PlannerStatus status = space.planner->solve(ob::timedPlannerTerminationCondition(limit));
            const double solveSeconds = secondsSince(solveStart);
            stats.solveSeconds.push_back(solveSeconds);
            if (solveSeconds - limit > stats.maxOverrun)
            {
                stats.maxOverrun = solveSeconds - limit;
                stats.maxOverrunQuery = index;
            }

            if (status == ob::PlannerStatus::EXACT_SOLUTION)
                ++stats.exact;
            else if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
                ++stats.approximate;
            else if (status == ob::PlannerStatus::TIMEOUT)
                ++stats.unsolved;
            else
            {
                ++stats.other;
                run.failures.push_back({index, space.name, "status " + status.asString(), context()});
            }
            const std::string statusProblem = checkStatus(status, *pdef);
            if (!statusProblem.empty())
            {
                ++stats.inconsistent;
                run.failures.push_back({index, space.name, statusProblem, context()});
            }
            for (const ob::PlannerSolution &solution : pdef->getSolutions())
            {
                ++stats.paths;
                const std::string why = checkPath(*si, solution, start.get(), *pdef->getGoal());
                if (why.empty())
                    continue;
                ++stats.invalidPaths;
                std::ostringstream details;
                details << context() << "\n    " << (solution.approximate_ ? "approximate" : "exact") << " path:";
                if (const auto path = std::dynamic_pointer_cast<og::PathGeometric>(solution.path_))
                {
                    for (std::size_t i = 0u; i < path->getStateCount(); ++i)
                        details << " " << reals(*si, path->getState(i));
                }
                run.failures.push_back({index, space.name, "invalid path: " + why, details.str()});
            }
        }
        catch (const std::exception &e)
        {
            ++stats.exceptions;
            run.failures.push_back({index, space.name, std::string("exception: ") + e.what(), context()});
        }
        stats.querySeconds.push_back(secondsSince(queryStart));
    }

    std::string commandLine(const Options &o)
    {
        std::ostringstream out;
        out << "planner_soak --queries " << o.queries << " --time " << o.time << " --seed " << o.seed << " --out "
            << o.out;
        if (!o.map.empty())
            out << " --map " << o.map;
        for (const auto &name : o.problems)
            out << " --problem " << name;
        return out.str();
    }

    std::string summarise(const Options &o, const std::vector<Space> &spaces, const Run &run,
                          const ProgressReader &reader, const MessageCounter &messages)
    {
        std::ostringstream out;
        std::size_t invalid = 0u;
        std::size_t inconsistent = 0u;
        std::size_t exceptions = 0u;
        std::size_t other = 0u;
        for (const Space &space : spaces)
        {
            invalid += space.stats.invalidPaths;
            inconsistent += space.stats.inconsistent;
            exceptions += space.stats.exceptions;
            other += space.stats.other;
        }
        char date[64];
        const std::time_t now = std::time(nullptr);
        std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S %Z", std::localtime(&now));
        out << "# Planner soak\n\n"
            << "Command: `" << commandLine(o) << "`  \n"
            << "Finished: " << date << "; OMPL " << OMPL_VERSION_VALUE << "; " << run.seconds << " s wall time.\n\n"
            << "| crashes | invalid paths | status/problem-definition mismatches | exceptions | other statuses |\n"
            << "| ---: | ---: | ---: | ---: | ---: |\n"
            << "| 0 (the run finished) | " << invalid << " | " << inconsistent << " | " << exceptions << " | " << other
            << " |\n\n";

        out << "| space | problem | queries | exact | approximate | unsolved | cleared | paths checked | invalid | "
               "median solve [ms] | p95 solve [ms] | median query [ms] | p95 query [ms] | max overrun [ms] |\n"
            << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
        for (const Space &space : spaces)
        {
            const SpaceStats &s = space.stats;
            out << "| " << space.name << " | " << space.description << " | " << s.queries << " | " << s.exact << " | "
                << s.approximate << " | " << s.unsolved << " | " << s.cleared << " | " << s.paths << " | "
                << s.invalidPaths << " | " << fixed(1e3 * quantile(s.solveSeconds, 0.5), 1) << " | "
                << fixed(1e3 * quantile(s.solveSeconds, 0.95), 1) << " | "
                << fixed(1e3 * quantile(s.querySeconds, 0.5), 1) << " | "
                << fixed(1e3 * quantile(s.querySeconds, 0.95), 1) << " | " << fixed(1e3 * s.maxOverrun, 1) << " (query "
                << s.maxOverrunQuery << ") |\n";
        }
        std::size_t samplingFailures = 0u;
        for (const Space &space : spaces)
            samplingFailures += space.stats.samplingFailures;
        out << "\nSolve: the wall time of solve(); query: sampling the start and goal, the new problem definition, "
               "clear(), solve() and the re-validation. Start or goal sampling failures (query skipped): "
            << samplingFailures << ".\n\n";

        out << "| memory after | VmRSS [MiB] | heap in use [MiB] |\n| ---: | ---: | ---: |\n";
        for (const auto &checkpoint : run.checkpoints)
            out << "| " << checkpoint.queries << " queries | " << fixed(checkpoint.rssMiB, 1) << " | "
                << fixed(checkpoint.heapMiB, 2) << " |\n";
        if (run.checkpoints.size() >= 2u)
        {
            // The planners' steady state against the end: after 1,000 against after 10,000 queries (after 100
            // against the end for shorter runs).
            const auto &reference = run.checkpoints[run.checkpoints.size() >= 3u ? 1u : 0u];
            const auto &last = run.checkpoints.back();
            out << "\nVmRSS after " << last.queries << " / after " << reference.queries
                << " queries: " << fixed(last.rssMiB / reference.rssMiB, 3)
                << " (target: flat, within 5 %); heap in use: " << fixed(last.heapMiB / reference.heapMiB, 3)
                << ". Both every " << o.rssEvery << " queries: rss.csv.\n";
        }
        out << "\nProgress properties: " << reader.properties() << " (all planners) read " << reader.reads()
            << " times in " << reader.rounds()
            << " rounds from a second thread; malformed values: " << reader.malformed()
            << (reader.malformed() > 0u ? " (first: " + reader.firstMalformed() + ")" : "")
            << ".  \nOMPL messages: " << messages.warnings() << " warnings, " << messages.errors() << " errors.\n";
        for (const auto &message : messages.first())
            out << "- " << message.count << " x " << message.where << ", first: " << message.text << "\n";
        if (!run.failures.empty())
        {
            out << "\nFailures (" << run.failures.size() << ", details in failures.txt):\n";
            for (std::size_t i = 0u; i < run.failures.size() && i < 20u; ++i)
                out << "- query " << run.failures[i].query << " (" << run.failures[i].space
                    << "): " << run.failures[i].what << "\n";
        }
        return out.str();
    }
} // namespace

int main(int argc, char **argv)
{
    arcnav::benchmark::setUpAllocator();
    Options o;
    CLI::App app{"planner_soak: one 2BIT* object per space answering many consecutive queries (new start, goal and "
                 "problem definition each), every path re-validated, progress properties read from a second thread, "
                 "resident memory tracked. See doc/reliability.md."};
    app.add_option("--queries", o.queries, "Number of queries, cycling through the spaces")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_option("--time", o.time, "Time limit per query [s]: T, or LO:HI drawn uniformly per query")
        ->capture_default_str();
    app.add_option("--seed", o.seed, "Seed of OMPL's RNG (starts, goals, the planners) and of the query choices")
        ->capture_default_str();
    app.add_option("--out", o.out, "Output folder (summary.md, rss.csv, failures.txt)")->capture_default_str();
    app.add_option("--map", o.map, "OctoMap file for the octomap problems (default: the problem set's)");
    app.add_option("--set", o.set, "Problem set (YAML) holding the problems")->capture_default_str();
    app.add_option("--problem", o.problems, "Problem of the set to plan in (repeatable; a 3D-map problem)")
        ->capture_default_str();
    app.add_option("--rss-every", o.rssEvery, "Write VmRSS to rss.csv every K queries")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    app.add_flag("--verbose", o.verbose, "Print OMPL's messages (informational ones too)");
    CLI11_PARSE(app, argc, argv);

    // Before any OMPL RNG exists, so that the starts and goals (and the planners' samples) follow the seed.
    ompl::RNG::setSeed(o.seed);
    auto messages = std::make_shared<MessageCounter>(o.verbose);
    ompl::msg::useOutputHandler(messages.get());
    ompl::msg::setLogLevel(o.verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);

    std::vector<Space> spaces;
    try
    {
        parseTimeRange(o);
        if (!o.map.empty() && !std::ifstream(o.map).good())
            throw arcnav::Error("--map", "", "expected a readable OctoMap file (.bt/.ot)", "'" + o.map + "'");
        spaces = loadSpaces(o);
    }
    catch (const std::exception &e)
    {
        std::cerr << "planner_soak: " << e.what() << "\n";
        ompl::msg::restorePreviousOutputHandler();
        return 2;
    }
    if (::mkdir(o.out.c_str(), 0755) != 0 && errno != EEXIST)
    {
        std::cerr << "planner_soak: --out: cannot create folder '" << o.out << "'\n";
        ompl::msg::restorePreviousOutputHandler();
        return 2;
    }

    std::vector<const ob::Planner *> planners;
    for (Space &space : spaces)
    {
        space.planner = std::make_shared<og::BITstar2>(space.problem.si());
        space.sampler = space.problem.si()->allocStateSampler();
        planners.push_back(space.planner.get());
        std::cerr << "planner_soak: " << space.name << ": " << space.description << "\n";
    }
    std::cerr << "planner_soak: " << o.queries << " queries, time limit " << o.time << " s, seed " << o.seed
              << ", output in " << o.out << "\n";

    std::ofstream rssCsv(o.out + "/rss.csv");
    rssCsv << "queries,seconds,vmrss_mib,heap_mib\n0,0," << residentMiB() << "," << heapInUseMiB() << "\n";
    std::mt19937 rng(o.seed);
    Run run;
    ProgressReader reader(planners);
    reader.start();
    const Clock::time_point runStart = Clock::now();
    const std::size_t progressEvery = std::max<std::size_t>(1u, o.queries / 20u);
    for (std::size_t q = 0u; q < o.queries; ++q)
    {
        runQuery(q, spaces[q % spaces.size()], rng, o, run);
        const std::size_t done = q + 1u;
        if (done % o.rssEvery == 0u || done == o.queries)
            rssCsv << done << "," << secondsSince(runStart) << "," << residentMiB() << "," << heapInUseMiB() << "\n"
                   << std::flush;
        if (done == 100u || done == 1000u || done == 10000u || done == o.queries)
            run.checkpoints.push_back({done, residentMiB(), heapInUseMiB()});
        if (done % progressEvery == 0u || done == o.queries)
        {
            std::size_t exact = 0u, approximate = 0u, unsolved = 0u, invalid = 0u, exceptions = 0u;
            for (const Space &space : spaces)
            {
                exact += space.stats.exact;
                approximate += space.stats.approximate;
                unsolved += space.stats.unsolved;
                invalid += space.stats.invalidPaths;
                exceptions += space.stats.exceptions;
            }
            std::cerr << "[" << std::setw(3) << (100u * done) / o.queries << " %] " << done << "/" << o.queries
                      << " queries, " << fixed(secondsSince(runStart), 1) << " s, VmRSS " << fixed(residentMiB(), 1)
                      << " MiB, exact " << exact << ", approximate " << approximate << ", unsolved " << unsolved
                      << ", invalid paths " << invalid << ", exceptions " << exceptions << "\n";
        }
    }
    run.seconds = secondsSince(runStart);
    reader.stop();

    const std::string summary = summarise(o, spaces, run, reader, *messages);
    std::cout << summary << std::flush;
    std::ofstream(o.out + "/summary.md") << summary;
    std::ofstream failures(o.out + "/failures.txt");
    for (const Failure &f : run.failures)
        failures << "query " << f.query << " (" << f.space << "): " << f.what << "\n    " << f.details << "\n";

    bool bad = false;
    for (const Space &space : spaces)
        bad = bad || space.stats.invalidPaths > 0u || space.stats.inconsistent > 0u || space.stats.exceptions > 0u;
    ompl::msg::restorePreviousOutputHandler();
    return bad ? 1 : 0;
}
