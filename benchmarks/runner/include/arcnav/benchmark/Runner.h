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

// Runs one shard of a problem set (problems x planners x run range) with ompl::tools::Benchmark and writes one
// OMPL .log file per problem.
#ifndef ARCNAV_BENCHMARK_RUNNER_
#define ARCNAV_BENCHMARK_RUNNER_

#include <chrono>
#include <cstdint>
#include <limits>
#include <mutex>
#include <ostream>
#include <string>
#include <vector>

#include <ompl/base/Cost.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include <arcnav/problems/AbstractProblems.h>
#include <ompl/geometric/PathGeometric.h>

#include "arcnav/benchmark/Config.h"

namespace arcnav
{
    namespace benchmark
    {
        /** \brief The part of a set one invocation runs. Empty name lists mean "all". */
        struct ShardSelection
        {
            std::vector<std::string> problems;
            std::vector<std::string> planners;
            /** \brief Runs [firstRun, lastRun) (0-based); lastRun 0 means the set's run count. */
            unsigned int firstRun{0u};
            unsigned int lastRun{0u};
            /** \brief Overrides every problem's time limit when positive. */
            double timeLimit{0.0};
            std::string outDir{"."};
            bool progressBar{true};
        };

        /** \brief Parses "A:B" (0 <= A < B) into a run range. Throws std::invalid_argument. */
        void parseRunRange(const std::string &text, unsigned int &first, unsigned int &last);

        /** \brief Checks the selection's names against the set and fills empty lists with everything. Throws
            arcnav::Error naming the unknown name and the choices. */
        ShardSelection resolveSelection(const ProblemSet &set, ShardSelection selection);

        /** \brief The seed of OMPL's RNG for a shard: a hash of the set's seed, the selection and the run range
            (so that every shard is reproducible and different shards draw different samples). */
        std::uint32_t shardSeed(const ProblemSet &set, const ShardSelection &selection);

        /** \brief A planner or problem name as part of a file name: characters other than letters, digits, '-', '_'
            and '.' become '_' ("RRT*prune" -> "RRT_prune"). */
        std::string fileNamePart(const std::string &name);

        /** \brief The log file a shard writes for one problem. */
        std::string logFileName(const ShardSelection &selection, const std::string &problem);

        /** \brief One line per shard, "problem<TAB>planner<TAB>A:B" (planner names may hold spaces), splitting every
           problem x planner pair of the selection into chunks of runsPerShard runs. */
        std::vector<std::string> listShards(const ProblemSet &set, const ShardSelection &selection,
                                            unsigned int runsPerShard);

        /** \brief Records the first exact solution of a run, the same way for every planner: the pre-run event
            calls start(), which wraps the problem definition's intermediate-solution callback (the wrapper
            forwards to the callback that was there before); the time of the first call after start(), measured from
            the start of the planner's solve() (solve_clock), is the time to first solution. The post-run event reads
            it; planners that never call the callback but solved exactly (they stop at their first solution) get the
            duration of their solve() instead. */
        class FirstSolutionRecorder
        {
        public:
            /** \brief Installs the wrapper on pdef and restarts the clock. */
            void start(const ompl::base::ProblemDefinitionPtr &pdef);
            /** \brief Number of callback calls since start(). */
            unsigned int calls() const;
            /** \brief Seconds from the start of the run's solve() (from start() for a planner that makeSetPlanner()
                did not make) to the first callback call, infinity if there was none. */
            double firstCallTime() const;
            /** \brief Seconds the run's solve() took (solve_clock); NaN for a planner that makePlanner() did not make
                or before solve() returned. */
            static double solveDuration();
            /** \brief Cost passed to the first callback call, infinity if there was none. */
            double firstCallCost() const;

        private:
            mutable std::mutex mutex_;
            std::chrono::steady_clock::time_point start_{};
            unsigned int calls_{0u};
            std::chrono::steady_clock::time_point firstCallAt_{};
            double firstCost_{std::numeric_limits<double>::infinity()};
            ompl::base::ReportIntermediateSolutionFn original_;
            bool haveOriginal_{false};
        };

        /** \brief Makes the set's planner `name` (an instance name: its registry type from set.plannerTypes) with
            the set's parameters for it, named `name` in the log. Throws arcnav::Error naming where a rejected
            parameter was set. */
        /** \brief Applies the set's per-planner context keys of instance `name` (a .cfg's `problem.*` keys in
            [planner]) to the problem, or the problem's own settings for an instance without them; nothing for problems
            that take no such keys. The runner calls it when the benchmark switches to the planner. Throws arcnav::Error
            for a key or value that the problem does not take. */
        void configurePlanner(const ProblemSet &set, const std::string &name, const problems::Problem &problem);

        ompl::base::PlannerPtr makeSetPlanner(const ProblemSet &set, const std::string &name,
                                              const ompl::base::SpaceInformationPtr &si);

        /** \brief Re-validates a solution path with its space information's own validity checker at `factor` times
            the resolution its motion validator uses: every state, and on each segment `factor` x
            StateSpace::validSegmentCount() evenly spaced interpolated states. The log's "valid_at_4x_resolution"
            column (factor 4) shows paths whose motions pass the planner's check but graze an obstacle between the
            states it checked. */
        bool validAtFinerResolution(const ompl::geometric::PathGeometric &path, unsigned int factor);

        /** \brief Runs the selection, writes the logs into selection.outDir, draws a progress bar on `progress`
            (when selection.progressBar). Returns the paths of the logs written. */
        std::vector<std::string> runShard(const ProblemSet &set, const ShardSelection &selection,
                                          std::ostream &progress);
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_RUNNER_
