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

// arcnav_benchmark: runs a problem set (or one shard of it) with ompl::tools::Benchmark and writes OMPL .log
// files for ompl_benchmark_statistics. See doc/benchmarks.md.
#include <iostream>

#include <CLI/CLI.hpp>

#include <ompl/config.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/benchmark/Allocator.h"
#include "arcnav/benchmark/Config.h"
#include "arcnav/benchmark/Planners.h"
#include "arcnav/benchmark/ProblemFactory.h"
#include "arcnav/benchmark/Runner.h"

namespace ab = arcnav::benchmark;

int main(int argc, char **argv)
{
    arcnav::benchmark::setUpAllocator();
    CLI::App app{"Benchmarks planners on a YAML problem set with ompl::tools::Benchmark; writes OMPL .log files "
                 "(one per problem) that ompl_benchmark_statistics loads into an SQLite database."};
    std::string configPath;
    ab::ShardSelection selection;
    std::string runs;
    unsigned int listShards = 0u;
    bool list = false;
    bool check = false;
    bool quiet = false;
    bool verbose = false;
    app.add_option("config", configPath, "problem-set configuration (YAML) or OMPL.app benchmark configuration (.cfg)")
        ->required();
    app.add_option("--problem", selection.problems, "run only this problem (repeatable)");
    app.add_option("--planner", selection.planners, "run only this planner (repeatable)");
    app.add_option("--runs", runs, "run range A:B, runs A..B-1 (default 0:runs of the set)");
    app.add_option("--time", selection.timeLimit, "time limit per run in seconds (overrides the set)")
        ->check(CLI::PositiveNumber);
    app.add_option("--out", selection.outDir,
                   "output folder for the .log files (default: the working directory; for a .cfg its 'output' or "
                   "its folder)");
    app.add_option("--list-shards", listShards,
                   "print one line 'problem planner A:B' per shard of N runs and exit (input for GNU parallel, Slurm)");
    app.add_flag("--list", list, "print the problems, the planners and the planners this build lacks, and exit");
    app.add_flag("--check", check,
                 "validate the configuration, build every selected problem and planner (with its parameters), then "
                 "exit");
    app.add_flag("--quiet", quiet, "no progress bar");
    app.add_flag("--verbose", verbose, "show OMPL's informational messages");
    CLI11_PARSE(app, argc, argv);

    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_WARN);
    try
    {
        const ab::ProblemSet set = ab::loadProblemSet(configPath);
        if (!runs.empty())
            ab::parseRunRange(runs, selection.firstRun, selection.lastRun);
        if (app.count("--out") == 0u && !set.defaultOutDir.empty())
            selection.outDir = set.defaultOutDir; // a .cfg's `output`, or its folder (as ompl_benchmark)
        selection = ab::resolveSelection(set, selection);
        selection.progressBar = !quiet;
        for (const auto &warning : set.warnings)
            std::cerr << "arcnav_benchmark: warning: " << warning << "\n";
        for (const auto &name : quiet ? std::vector<std::string>{} : set.unavailablePlanners)
            std::cerr << "arcnav_benchmark: note: skipping planner '" << name << "': OMPL " << OMPL_MAJOR_VERSION << "."
                      << OMPL_MINOR_VERSION << "." << OMPL_PATCH_VERSION << " does not have it\n";
        if (list)
        {
            std::cout << "set " << set.name << " (" << set.file << "): " << set.runs << " runs, time limit "
                      << set.timeLimit << " s\nproblems:\n";
            for (const auto &p : set.problems)
                std::cout << "  " << p.name << " (" << p.kind << ", " << p.timeLimit << " s)\n";
            std::cout << "planners:\n";
            for (const auto &p : set.planners)
                std::cout << "  " << p << "\n";
            std::cout << "planners this build can run:";
            for (const auto &p : ab::availablePlanners())
                std::cout << " " << p;
            std::cout << "\nproblem kinds:";
            for (const auto &k : ab::problemKinds())
                std::cout << " " << k;
            std::cout << "\n";
            return 0;
        }
        if (listShards > 0u)
        {
            for (const auto &line : ab::listShards(set, selection, listShards))
                std::cout << line << "\n";
            return 0;
        }
        if (check)
        {
            for (const auto &name : selection.problems)
                for (const auto &spec : set.problems)
                    if (spec.name == name)
                    {
                        const auto problem = ab::makeProblem(spec);
                        for (const auto &planner : selection.planners)
                        {
                            ab::makeSetPlanner(set, planner, problem.si()); // rejects bad planner parameters
                            ab::configurePlanner(set, planner, problem);    // ... and bad per-planner problem keys
                        }
                    }
            std::cout << set.file << ": ok (" << selection.problems.size() << " problems, " << selection.planners.size()
                      << " planners)\n";
            return 0;
        }
        const std::uint32_t seed = ab::shardSeed(set, selection);
        ompl::RNG::setSeed(seed);
        for (const auto &log : ab::runShard(set, selection, std::cerr))
            std::cout << log << "\n";
    }
    catch (const arcnav::Error &e)
    {
        std::cerr << "arcnav_benchmark: configuration error: " << e.what() << "\n";
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "arcnav_benchmark: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
