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

// The MotionBenchMaker benchmark's driver, without a collision checker: its options, the problem file (the JSON of
// mbm_convert.py and OMPL's MotionBenchMaker demo), the runs (every planner of the project's registry over every
// problem of the chosen families), and the OMPL benchmark logs, one experiment per family. arcnav_mbm gives it VAMP's
// Panda; the tests give it a collision checker of their own.
#ifndef ARCNAV_MBM_MBM_
#define ARCNAV_MBM_MBM_

#include <array>
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <ompl/base/PlannerStatus.h>
#include <ompl/base/SpaceInformation.h>

namespace arcnav
{
    namespace mbm
    {
        /** \brief What one invocation runs. */
        struct Options
        {
            std::string problemsFile;
            /** \brief Families to run (empty: all of the file's). */
            std::vector<std::string> families;
            /** \brief Problems [firstProblem, lastProblem) of each family in index order; lastProblem 0: to the end. */
            unsigned int firstProblem{0u};
            unsigned int lastProblem{0u};
            /** \brief The planners: a registry name, optionally with parameters ("BITstar2:samples_per_batch=50"),
                which is also the planner's name in the logs (variants of one planner side by side). */
            std::vector<std::string> planners{"BITstar2", "RRTConnect", "BITstar"};
            /** \brief Seconds per run. */
            double timeLimit{1.0};
            /** \brief Runs of each planner on each problem. */
            unsigned int runs{1u};
            /** \brief Times (seconds from the start of solve()) at which the log gives the best cost. */
            std::vector<double> marks{0.001, 0.01, 0.1, 1.0};
            /** \brief Stop each run at its first exact solution (mode "first"), or plan for the whole limit
                ("anytime"). */
            bool stopAtFirst{true};
            /** \brief Count and time every collision check of each solve() (state checks and motion checks): the log
                then tells the checks' share of each run from the planner's own work. Costs two clock readings per
                check, so the headline timings are measured without it. */
            bool countChecks{false};
            std::string outDir{"mbm_out"};
            std::uint32_t seed{1u};
            bool progress{true};
        };

        /** \brief The text of --help. */
        std::string usage(const std::string &program);

        /** \brief Thrown by parseArguments() for --help. */
        struct HelpRequested
        {
            std::string text;
        };

        /** \brief The options of a command line (args without the program name). Throws arcnav::Error naming the option
            and what it expects; HelpRequested for --help. Planner names are checked against the registry and given in
            its spelling. */
        Options parseArguments(const std::vector<std::string> &args);

        /** \brief A planner of the options: its registry name and parameters ("NAME:key=value:key=value"). */
        struct PlannerSpec
        {
            std::string name;
            std::map<std::string, std::string> parameters;
        };

        /** \brief Splits "NAME:key=value:..." (arcnav::Error naming --planners for a malformed one). */
        PlannerSpec parsePlannerSpec(const std::string &text);

        /** \brief An obstacle of a scene. Orientation: static-frame x-y-z Euler angles (R = Rz(c) Ry(b) Rx(a)). */
        struct Obstacle
        {
            enum class Kind
            {
                Sphere,
                Cylinder,
                Box
            };
            Kind kind{Kind::Sphere};
            std::string name;
            std::array<double, 3> position{};
            std::array<double, 3> eulerXyz{};
            /** \brief Box half extents. */
            std::array<double, 3> halfExtents{};
            /** \brief Sphere and cylinder radius. */
            double radius{0.0};
            /** \brief Cylinder length (along its z axis). */
            double length{0.0};
        };

        /** \brief One problem: a scene and a start and goal configuration. */
        struct Problem
        {
            std::string family;
            int index{0};
            /** \brief False when the file marks the problem invalid (then it is not run). */
            bool valid{true};
            std::vector<Obstacle> obstacles;
            std::vector<double> start;
            /** \brief The goal configurations; the runs use the first (as OMPL's demo does). */
            std::vector<std::vector<double>> goals;
        };

        /** \brief A problem file: its robot, joints and families (in name order, problems in index order). */
        struct ProblemFile
        {
            std::string robot;
            std::vector<std::string> joints;
            std::map<std::string, std::vector<Problem>> families;
        };

        /** \brief Reads a problem file; every configuration must have `dimension` finite values. Throws arcnav::Error
            naming the file, the family, the problem and the field. */
        ProblemFile loadProblems(const std::string &path, unsigned int dimension);

        /** \brief The problems an invocation runs: the chosen families (arcnav::Error naming an unknown one and the
            choices), each cut to [firstProblem, lastProblem) (arcnav::Error when that leaves none). */
        std::map<std::string, std::vector<Problem>> selectProblems(const ProblemFile &file, const Options &options);

        /** \brief The robot and its collision checker. */
        class Backend
        {
        public:
            virtual ~Backend() = default;
            /** \brief The robot's name, as problem files give it. */
            virtual std::string robot() const = 0;
            /** \brief Degrees of freedom. */
            virtual unsigned int dimension() const = 0;
            /** \brief A set-up space information whose validity checker and motion validator check the robot against
                the problem's obstacles. */
            virtual ompl::base::SpaceInformationPtr prepare(const Problem &problem) = 0;
            /** \brief A line about the collision checker, for the logs. */
            virtual std::string description() const = 0;
        };

        /** \brief What one run of one planner on one problem gave. */
        struct RunResult
        {
            int problem{0};
            unsigned int run{0u};
            ompl::base::PlannerStatus::StatusType status{ompl::base::PlannerStatus::UNKNOWN};
            /** \brief Seconds solve() took. */
            double time{0.0};
            bool solved{false};
            /** \brief Seconds from the start of solve() to the first termination check (or the end of solve()) that saw
                an exact solution in the problem definition; infinity if none. */
            double firstTime{0.0};
            double firstCost{0.0};
            double bestCost{0.0};
            /** \brief Best cost at each mark (infinity before the first solution). */
            std::vector<double> costAtMarks;
            /** \brief The first and the returned exact path pass the motion validator, start at the start and end at
                the goal. */
            bool firstValid{false};
            bool valid{false};
            unsigned int states{0u};
            /** \brief With Options::countChecks: state and motion checks during solve(), and the seconds they took. */
            unsigned long stateChecks{0u};
            unsigned long motionChecks{0u};
            double checkSeconds{0.0};
            /** \brief (seconds, best cost) at each improvement seen. */
            std::vector<std::pair<double, double>> progress;
        };

        /** \brief One family's runs, by planner (in the options' order). */
        struct FamilyResults
        {
            std::string family;
            std::vector<std::pair<std::string, std::vector<RunResult>>> planners;
            /** \brief Indices of problems whose start or goal the checker finds invalid (not run). */
            std::vector<int> invalidProblems;
            double seconds{0.0};
        };

        /** \brief Runs every planner of the options `options.runs` times on each problem, stopping each run at the
            time limit (and at its first exact solution in mode "first"). Progress goes to `progress`. */
        FamilyResults runFamily(const std::string &family, const std::vector<Problem> &problems, const Options &options,
                                Backend &backend, std::ostream &progress);

        /** \brief Writes a family's runs as an OMPL benchmark log (ompl::tools::Benchmark's format, for
            ompl_benchmark_statistics and Planner Arena): one experiment named after the family, one run per
            problem and repetition. */
        void writeLog(std::ostream &out, const FamilyResults &results, const Options &options, const Backend &backend);

        /** \brief The summary table (markdown) of the families: per planner success, median and 95th percentile time
            to first solution, median cost at each mark, valid paths. */
        std::string summaryTable(const std::vector<FamilyResults> &families, const Options &options);

        /** \brief The whole benchmark: loads and selects the problems, runs each family, writes
            outDir/mbm_FAMILY.log as each family ends and outDir/summary.md, prints the summary on `out`. Returns
            the number of runs whose returned path failed validation. Throws arcnav::Error for bad input. */
        unsigned int runBenchmark(const Options &options, Backend &backend, std::ostream &out, std::ostream &progress);
    } // namespace mbm
} // namespace arcnav

#endif // ARCNAV_MBM_MBM_
