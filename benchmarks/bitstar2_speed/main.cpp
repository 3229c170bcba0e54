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

// bitstar2_speed: the speed benchmark of 2BIT* against its peers, on ompl::tools::Benchmark.
//
//   bitstar2_speed [--runs N] [--time T] [--out DIR] [--seed S]
//
// Problems: random boxes in R^4, random boxes in R^8, the wall with a narrow gap in R^4 (benchmarks/problems/abstract).
// Planners: BITstar2-mixed (defaults), BITstar2-adaptive (connection_strategy adaptive), RRTConnect, BITstar (OMPL).
// Each planner runs N times (default 50) for T seconds (default 1.0) per problem; one OMPL log file per problem goes to
// DIR (default ./bitstar2_speed_logs, readable by ompl_benchmark_statistics), with extra run properties:
//   time_first_solution REAL  wall time from the pre-run event (just before solve()) to the first call of the
//                             problem definition's intermediate-solution callback; for a planner that never calls it
//                             (RRTConnect) the run's solve time when it solved (it stops at its first solution);
//   final_cost REAL           the cost of the planner's exact solution at the time limit (paths are not simplified);
//   heap_growth REAL          heap in use at the end of the run minus at its start [MB] (mallinfo2, one arena);
//   planner_heap REAL         heap that the planner's clear() frees right after the run [MB].
// Then a markdown table per problem (stdout, and DIR/summary.md): success rate and the medians of time to first
// solution, cost at the time limit, memory (the Benchmark's field) and heap growth (unsolved runs count as infinite
// time and cost), and the ratios of the 2BIT* variants' medians to RRTConnect's and BIT*'s. Progress goes to stderr.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/stat.h>

#include <ompl/config.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <ompl/geometric/planners/bitstar2/BITstar2.h>

#include "arcnav/problems/AbstractProblems.h"
#include "arcnav/common/Statistics.h"
#include <arcnav/benchmark/Allocator.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace
{
    using arcnav::median;

    // --- Run properties. Benchmark::RunProperties is a std::map<std::string, std::string> in OMPL 1.5.2 and a struct
    // deriving from it from 1.7.0 (ompl-notes item 7); both take operator[] and find(), which is all this file uses.
    using RunProperties = ot::Benchmark::RunProperties;

    void setProperty(RunProperties &run, const std::string &key, double value)
    {
        std::ostringstream out;
        out << std::setprecision(std::numeric_limits<double>::max_digits10) << value;
        run[key] = out.str();
    }

    bool getProperty(const std::map<std::string, std::string> &run, const std::string &key, double &value)
    {
        const auto it = run.find(key);
        if (it == run.end() || it->second.empty())
            return false;
        char *end = nullptr;
        value = std::strtod(it->second.c_str(), &end);
        return end != it->second.c_str();
    }

    const double kInf = std::numeric_limits<double>::infinity();

    struct Options
    {
        unsigned int runs{50u};
        double time{1.0};
        std::string out{"bitstar2_speed_logs"};
        bool haveSeed{false};
        unsigned long seed{0ul};
    };

    [[noreturn]] void usage(const char *program, const std::string &error)
    {
        if (!error.empty())
            std::cerr << program << ": " << error << "\n";
        std::cerr << "usage: " << program << " [--runs N] [--time T] [--out DIR] [--seed S]\n"
                  << "  --runs N   runs per planner and problem (default 50)\n"
                  << "  --time T   time limit per run in seconds (default 1.0)\n"
                  << "  --out DIR  folder for the OMPL log files and summary.md (default ./bitstar2_speed_logs)\n"
                  << "  --seed S   OMPL's random seed (default: OMPL picks one; it is printed)\n";
        std::exit(error.empty() ? 0 : 2);
    }

    Options parse(int argc, char **argv)
    {
        Options o;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            auto value = [&]() -> std::string
            {
                if (i + 1 >= argc)
                    usage(argv[0], "option " + arg + " needs a value");
                return argv[++i];
            };
            if (arg == "--runs")
            {
                const long runs = std::strtol(value().c_str(), nullptr, 10);
                if (runs < 1)
                    usage(argv[0], "--runs: expected a positive integer");
                o.runs = static_cast<unsigned int>(runs);
            }
            else if (arg == "--time")
            {
                o.time = std::strtod(value().c_str(), nullptr);
                if (!(o.time > 0.0))
                    usage(argv[0], "--time: expected a positive number of seconds");
            }
            else if (arg == "--out")
                o.out = value();
            else if (arg == "--seed")
            {
                o.seed = std::strtoul(value().c_str(), nullptr, 10);
                o.haveSeed = true;
            }
            else if (arg == "--help" || arg == "-h")
                usage(argv[0], "");
            else
                usage(argv[0], "unknown option '" + arg + "'");
        }
        return o;
    }

    struct PlannerSummary
    {
        std::string name;
        unsigned int runs{0u};
        unsigned int solved{0u};
        double timeFirst{kInf};
        double cost{kInf};
        double memory{std::numeric_limits<double>::quiet_NaN()};
        double heap{std::numeric_limits<double>::quiet_NaN()};
    };

    std::string plannerName(const std::string &experimentName)
    {
        const std::string prefix = "geometric_";
        return experimentName.compare(0, prefix.size(), prefix) == 0 ? experimentName.substr(prefix.size())
                                                                     : experimentName;
    }

    PlannerSummary summarise(const ot::Benchmark::PlannerExperiment &experiment)
    {
        PlannerSummary s;
        s.name = plannerName(experiment.name);
        std::vector<double> times;
        std::vector<double> costs;
        std::vector<double> memory;
        std::vector<double> heap;
        for (const auto &run : experiment.runs)
        {
            ++s.runs;
            double solved = 0.0;
            const bool exact = getProperty(run, "solved BOOLEAN", solved) && solved != 0.0;
            double value = 0.0;
            if (exact)
                ++s.solved;
            times.push_back(exact && getProperty(run, "time_first_solution REAL", value) ? value : kInf);
            costs.push_back(exact && getProperty(run, "final_cost REAL", value) ? value : kInf);
            if (getProperty(run, "memory REAL", value))
                memory.push_back(value);
            if (getProperty(run, "heap_growth REAL", value))
                heap.push_back(value);
        }
        s.timeFirst = median(times);
        s.cost = median(costs);
        s.memory = median(memory);
        s.heap = median(heap);
        return s;
    }

    std::string number(double value, int precision = 4)
    {
        if (std::isnan(value))
            return "n/a";
        if (std::isinf(value))
            return "inf";
        std::ostringstream out;
        out << std::setprecision(precision) << value;
        return out.str();
    }

    std::string ratio(double a, double b)
    {
        if (std::isnan(a) || std::isnan(b) || std::isinf(a) || std::isinf(b) || b == 0.0)
            return "n/a";
        std::ostringstream out;
        out << std::fixed << std::setprecision(2) << a / b;
        return out.str();
    }

    const PlannerSummary *find(const std::vector<PlannerSummary> &all, const std::string &name)
    {
        for (const auto &s : all)
        {
            if (s.name == name)
                return &s;
        }
        return nullptr;
    }

    std::string table(const std::string &problem, const Options &o, const std::vector<PlannerSummary> &all)
    {
        std::ostringstream out;
        out << "### " << problem << " (" << o.runs << " runs, " << number(o.time) << " s)\n\n";
        out << "| planner | solved | median time to first solution [s] | median cost at " << number(o.time)
            << " s | median memory [MB] | median heap growth [MB] |\n";
        out << "| --- | ---: | ---: | ---: | ---: | ---: |\n";
        for (const auto &s : all)
        {
            out << "| " << s.name << " | " << number(s.runs == 0u ? 0.0 : 100.0 * s.solved / s.runs, 4) << " % | "
                << number(s.timeFirst) << " | " << number(s.cost) << " | " << number(s.memory) << " | "
                << number(s.heap) << " |\n";
        }
        const PlannerSummary *rrtc = find(all, "RRTConnect");
        const PlannerSummary *bit = find(all, "BITstar");
        out << "\n| ratio of medians | target |";
        std::vector<const PlannerSummary *> ours;
        for (const char *name : {"BITstar2-mixed", "BITstar2-adaptive"})
        {
            if (const PlannerSummary *s = find(all, name))
            {
                ours.push_back(s);
                out << " " << name << " |";
            }
        }
        out << "\n| --- | --- |";
        for (std::size_t i = 0; i < ours.size(); ++i)
            out << " ---: |";
        out << "\n";
        auto row = [&](const std::string &label, const std::string &target, double PlannerSummary::*field,
                       const PlannerSummary *peer)
        {
            out << "| " << label << " | " << target << " |";
            for (const PlannerSummary *s : ours)
                out << " " << (peer != nullptr ? ratio(s->*field, peer->*field) : std::string("n/a")) << " |";
            out << "\n";
        };
        row("time to first solution / RRTConnect", "<= 1.5", &PlannerSummary::timeFirst, rrtc);
        row("time to first solution / BITstar", "<= 0.5", &PlannerSummary::timeFirst, bit);
        row("cost at time limit / BITstar", "<= 1.0", &PlannerSummary::cost, bit);
        row("memory / BITstar", "<= 1.5", &PlannerSummary::memory, bit);
        row("heap growth / BITstar", "(<= 1.5)", &PlannerSummary::heap, bit);
        out << "\n";
        return out.str();
    }

    // OMPL's BIT* as a peer. Its progress properties read the search graph, unsynchronised, from the benchmark's
    // collector thread and crash it at a 1 ms update period (OMPL 1.5.2), so this benchmark runs it without them; its
    // time to first solution comes from the intermediate-solution callback like every other planner's. Its default
    // name ("kBITstar" after the k-nearest setting renames it) is set back to "BITstar".
    class PeerBITstar : public og::BITstar
    {
    public:
        explicit PeerBITstar(const ob::SpaceInformationPtr &si) : og::BITstar(si, "BITstar")
        {
            setName("BITstar");
            plannerProgressProperties_.clear();
        }

        void setup() override
        {
            og::BITstar::setup();
            setName("BITstar");
        }
    };

    // 2BIT* under the same harness as its peers: RRTConnect has no progress properties and BIT*'s are off (above),
    // so the Benchmark starts no collector thread for them. With its nine properties polled every millisecond, the
    // collector thread alone added about 0.7-0.9 ms to 2BIT*'s first solution on the R^4 boxes (1.0-1.3 ms against
    // 0.4 ms without, median of 30, load average 4-6 on two cores): measured here without it, like the others.
    // Cost over time with progress properties is the runner's job (benchmarks/runner).
    class PeerBITstar2 : public og::BITstar2
    {
    public:
        PeerBITstar2(const ob::SpaceInformationPtr &si, const std::string &name) : og::BITstar2(si, name)
        {
            plannerProgressProperties_.clear();
        }
    };

    // Heap bytes in use (all arenas: main() limits malloc to one arena so that mallinfo2 sees every thread).
    double heapInUseMB()
    {
        const struct mallinfo2 info = mallinfo2();
        return static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
    }

    // Records the time to the first intermediate solution of one run.
    struct FirstSolutionClock
    {
        ompl::time::point start;
        std::atomic<bool> seen{false};
        std::atomic<double> seconds{0.0};
        double heapAtStartMB{0.0};
    };
} // namespace

int main(int argc, char **argv)
{
    arcnav::benchmark::setUpAllocator();
    const Options options = parse(argc, argv);
    // One malloc arena for all threads, so that mallinfo2() accounts for the solver thread's allocations too.
    mallopt(M_ARENA_MAX, 1);
    // Keep stdout to the tables (the Benchmark silences OMPL only once its runs start).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    if (options.haveSeed)
        ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(options.seed));
    ::mkdir(options.out.c_str(), 0755);
    std::cerr << "bitstar2_speed: OMPL " << OMPL_VERSION_VALUE << ", seed " << ompl::RNG::getSeed() << ", "
              << options.runs << " runs x " << options.time << " s, logs in " << options.out << "\n";

    std::vector<arcnav::problems::Problem> problems;
    problems.push_back(arcnav::problems::makeRandomBoxWorld(4u, 1u));
    problems.push_back(arcnav::problems::makeRandomBoxWorld(8u, 1u));
    problems.push_back(arcnav::problems::makeWallGap(4u));

    std::ostringstream summary;
    summary << "Command: `bitstar2_speed --runs " << options.runs << " --time " << options.time << " --seed "
            << ompl::RNG::getSeed() << "`\n\n";
    for (std::size_t p = 0; p < problems.size(); ++p)
    {
        arcnav::problems::Problem &problem = problems[p];
        const ob::SpaceInformationPtr &si = problem.si();
        ot::Benchmark benchmark(*problem.setup, problem.name);
        benchmark.addExperimentParameter("dimension", "INTEGER", std::to_string(si->getStateDimension()));
        benchmark.addExperimentParameter("boxes", "INTEGER", std::to_string(problem.world->boxes().size()));

        auto mixed = std::make_shared<PeerBITstar2>(si, "BITstar2-mixed");
        auto adaptive = std::make_shared<PeerBITstar2>(si, "BITstar2-adaptive");
        adaptive->setConnectionStrategy("adaptive");
        auto rrtConnect = std::make_shared<og::RRTConnect>(si);
        auto bitStar = std::make_shared<PeerBITstar>(si);
        const std::vector<ob::PlannerPtr> planners{mixed, adaptive, rrtConnect, bitStar};
        for (const auto &planner : planners)
            benchmark.addPlanner(planner);

        FirstSolutionClock clock;
        benchmark.setPreRunEvent(
            [&](const ob::PlannerPtr &planner)
            {
                std::size_t index = 0u;
                while (index < planners.size() && planners[index] != planner)
                    ++index;
                std::cerr << "\r[problem " << p + 1u << "/" << problems.size() << " " << problem.name << "] planner "
                          << index + 1u << "/" << planners.size() << " " << std::left << std::setw(18)
                          << planner->getName() << " run " << benchmark.getStatus().activeRun + 1u << "/"
                          << options.runs << "   " << std::flush;
                clock.seen = false;
                clock.seconds = 0.0;
                planner->getProblemDefinition()->setIntermediateSolutionCallback(
                    [&clock](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost &)
                    {
                        if (!clock.seen.load())
                        {
                            clock.seconds = ompl::time::seconds(ompl::time::now() - clock.start);
                            clock.seen = true;
                        }
                    });
                clock.heapAtStartMB = heapInUseMB();
                clock.start = ompl::time::now();
            });
        benchmark.setPostRunEvent(
            [&](const ob::PlannerPtr &planner, RunProperties &run)
            {
                const ob::ProblemDefinitionPtr &pdef = planner->getProblemDefinition();
                pdef->setIntermediateSolutionCallback(ob::ReportIntermediateSolutionFn());
                const bool exact = pdef->hasExactSolution();
                run["first_solution_callback BOOLEAN"] = clock.seen.load() ? "1" : "0";
                // What the planner holds at the time limit: the heap that grew during the run (this includes the
                // run's progress samples, which the Benchmark still holds), and the heap its clear() gives back (the
                // Benchmark clears it before the next run anyway; the solution path belongs to the problem definition).
                const double heapBefore = heapInUseMB();
                setProperty(run, "heap_growth REAL", heapBefore - clock.heapAtStartMB);
                planner->clear();
                setProperty(run, "planner_heap REAL", heapBefore - heapInUseMB());
                double solveTime = 0.0;
                if (clock.seen.load())
                    setProperty(run, "time_first_solution REAL", clock.seconds.load());
                else if (exact && getProperty(run, "time REAL", solveTime))
                    setProperty(run, "time_first_solution REAL", solveTime);
                if (exact)
                    setProperty(run, "final_cost REAL",
                                pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value());
            });

        ot::Benchmark::Request request;
        request.maxTime = options.time;
        request.maxMem = 8192.0;
        request.runCount = options.runs;
        request.timeBetweenUpdates = 0.001;
        request.displayProgress = false;
        request.saveConsoleOutput = false;
        request.simplify = false; // report the planners' own paths and costs
        benchmark.benchmark(request);
        std::cerr << "\n";

        const std::string logFile = options.out + "/" + problem.name + ".log";
        if (!benchmark.saveResultsToFile(logFile.c_str()))
            std::cerr << "bitstar2_speed: could not write " << logFile << "\n";

        std::vector<PlannerSummary> summaries;
        for (const auto &experiment : benchmark.getRecordedExperimentData().planners)
            summaries.push_back(summarise(experiment));
        const std::string text = table(problem.name, options, summaries);
        std::cout << text << std::flush;
        summary << text;
    }
    const char *notes =
        "Notes: unsolved runs count as infinite time and cost in the medians. Time to first solution: from the pre-run "
        "event to the first intermediate-solution callback, or the solve time for planners that never call it "
        "(RRTConnect). 'memory' is the Benchmark's own field: in OMPL 1.5.2 the growth of the process's virtual size "
        "since the start of the problem's benchmark, so a planner inherits the growth of the planners run before it. "
        "'heap growth' is the heap in use at the end of a run minus at its start (mallinfo2 with one malloc arena): "
        "what the planner holds at the time limit. No planner runs with progress properties here (RRTConnect has "
        "none; OMPL's BIT* ones are not thread-safe in 1.5.2; 2BIT*'s are switched off so that the Benchmark's "
        "collector thread slows none of them): every planner is measured under the same harness. The logs also hold "
        "'planner_heap', the heap each planner's "
        "clear() frees after the run.\n";
    std::cout << notes;
    summary << notes;
    std::ofstream(options.out + "/summary.md") << summary.str();
    return 0;
}
