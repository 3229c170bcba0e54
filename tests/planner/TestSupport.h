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

// Helpers shared by the 2BIT* test suites: the planner under test, termination conditions that do not depend
// on the clock, path re-validation against the problem's ground truth, OMPL log capture and memory readings.
#ifndef ARCNAV_TESTS_PLANNER_TEST_SUPPORT_
#define ARCNAV_TESTS_PLANNER_TEST_SUPPORT_

#include <array>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <ompl/geometric/planners/bitstar2/BITstar2.h>

#include "arcnav/problems/AbstractProblems.h"

namespace arcnav
{
    namespace test
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;

        /** \brief The planner under test. */
        using Planner = og::BITstar2;

        /** \brief A planner with default settings on the problem's space, with the problem's definition set. */
        std::shared_ptr<Planner> makePlanner(const problems::Problem &problem);

        /** \brief How much slower than a plain Release build this binary runs (sanitizers, debug): scales the
            safety caps, never an expectation. */
        double slowdown();

        /** \brief True once the termination condition has been evaluated more than n times (deterministic for a
            deterministic planner: no clock involved). */
        ob::PlannerTerminationCondition evaluationLimit(std::size_t n);

        /** \brief Stops at the first exact solution, or at a safety cap of capSeconds * slowdown(). The cap only
            keeps a broken planner from hanging the suite; reaching it makes the test fail on the missing solution. */
        ob::PlannerTerminationCondition firstSolutionOrCap(const ob::ProblemDefinitionPtr &pdef, double capSeconds);

        /** \brief Either of two conditions. */
        ob::PlannerTerminationCondition either(const ob::PlannerTerminationCondition &a,
                                               const ob::PlannerTerminationCondition &b);

        /** \brief A safety cap of capSeconds * slowdown(). */
        ob::PlannerTerminationCondition safetyCap(double capSeconds);

        /** \brief The resolution at which tests re-validate motions: an eighth of what the planner's motion validator
            leaves unchecked, independent of it. */
        double fineResolution(const problems::Problem &problem);

        /** \brief The exact solution's path as a PathGeometric (nullptr if the problem has no solution). */
        std::shared_ptr<og::PathGeometric> solutionPath(const ob::ProblemDefinitionPtr &pdef);

        /** \brief The cost of the problem definition's solution path under its objective. */
        double solutionCost(const ob::ProblemDefinitionPtr &pdef);

        /** \brief Everything a returned path must satisfy, checked independently of the planner:
            - it starts at one of the problem definition's start states and its last state satisfies the goal;
            - every state is valid for the planner's checker (si->isValid) and for the ground truth;
            - every segment, in path order, passes si->checkMotion(a, b) and the ground-truth check at
              fineResolution() through space->interpolate(a, b, t). */
        ::testing::AssertionResult isValidSolution(const problems::Problem &problem, const og::PathGeometric &path,
                                                   const ob::ProblemDefinitionPtr &pdef);
        /** \brief isValidSolution() against the problem's own problem definition. */
        ::testing::AssertionResult isValidSolution(const problems::Problem &problem, const og::PathGeometric &path);

        /** \brief The unit square [0, 1]^2 whose free points are those \e isFree(x, y) accepts, checked every
            \e resolution of its diagonal; set up. */
        ob::SpaceInformationPtr unitSquare(std::function<bool(double, double)> isFree, double resolution);

        /** \brief A problem definition on the R^2 space \e si from \e start to \e goal under \e objective. */
        ob::ProblemDefinitionPtr squareProblem(const ob::SpaceInformationPtr &si, const std::array<double, 2> &start,
                                               const std::array<double, 2> &goal,
                                               const ob::OptimizationObjectivePtr &objective);

        /** \brief Whether two states are the same (distance below 1e-9). */
        bool sameState(const ob::SpaceInformationPtr &si, const ob::State *a, const ob::State *b);

        /** \brief Value of a progress property (e.g. "best cost DOUBLE"); throws if the planner has no such
            property. */
        std::string progressValue(const ob::Planner &planner, const std::string &name);
        /** \brief Progress property parsed as a double. */
        double progressDouble(const ob::Planner &planner, const std::string &name);

        /** \brief The progress properties the planner must report. */
        const std::vector<std::string> &expectedProgressProperties();
        /** \brief The parameters the planner must declare. */
        const std::vector<std::string> &expectedParameters();
        /** \brief The connection strategies. */
        const std::vector<std::string> &connectionStrategies();

        /** \brief Resident set size of this process in bytes (from /proc/self/statm). */
        std::size_t residentBytes();

        /** \brief Captures OMPL's log messages while alive (installs itself with ompl::msg::useOutputHandler and
            lowers the log level to INFO); restores the previous handler and level when destroyed. */
        class LogCapture : public ompl::msg::OutputHandler
        {
        public:
            LogCapture();
            ~LogCapture() override;
            LogCapture(const LogCapture &) = delete;
            LogCapture &operator=(const LogCapture &) = delete;

            void log(const std::string &text, ompl::msg::LogLevel level, const char *filename, int line) override;

            /** \brief Whether a message at level or above was logged. */
            bool hasMessageAtLeast(ompl::msg::LogLevel level) const;
            /** \brief Every captured message, one a line, with its level (for failure output). */
            std::string dump() const;

        private:
            struct Entry
            {
                ompl::msg::LogLevel level;
                std::string text;
            };
            mutable std::mutex mutex_;
            std::vector<Entry> entries_;
            ompl::msg::LogLevel previousLevel_;
        };
    } // namespace test
} // namespace arcnav

#endif // ARCNAV_TESTS_PLANNER_TEST_SUPPORT_
