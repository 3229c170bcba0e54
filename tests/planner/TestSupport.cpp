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

#include "TestSupport.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace arcnav
{
    namespace test
    {
        std::shared_ptr<Planner> makePlanner(const problems::Problem &problem)
        {
            auto planner = std::make_shared<Planner>(problem.si());
            planner->setProblemDefinition(problem.pdef());
            return planner;
        }

        double slowdown()
        {
            double factor = 1.0;
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
            factor *= 5.0;
#endif
#ifndef NDEBUG
            factor *= 3.0;
#endif
            return factor;
        }

        ob::PlannerTerminationCondition evaluationLimit(std::size_t n)
        {
            auto count = std::make_shared<std::size_t>(0u);
            return ob::PlannerTerminationCondition([count, n] { return ++(*count) > n; });
        }

        ob::PlannerTerminationCondition safetyCap(double capSeconds)
        {
            return ob::timedPlannerTerminationCondition(capSeconds * slowdown());
        }

        ob::PlannerTerminationCondition either(const ob::PlannerTerminationCondition &a,
                                               const ob::PlannerTerminationCondition &b)
        {
            return ob::plannerOrTerminationCondition(a, b);
        }

        ob::PlannerTerminationCondition firstSolutionOrCap(const ob::ProblemDefinitionPtr &pdef, double capSeconds)
        {
            return either(ob::exactSolnPlannerTerminationCondition(pdef), safetyCap(capSeconds));
        }

        double fineResolution(const problems::Problem &problem)
        {
            return problem.checkStep() / 8.0;
        }

        std::shared_ptr<og::PathGeometric> solutionPath(const ob::ProblemDefinitionPtr &pdef)
        {
            if (!pdef->hasSolution())
                return nullptr;
            return std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
        }

        double solutionCost(const ob::ProblemDefinitionPtr &pdef)
        {
            if (!pdef->hasSolution())
                return std::numeric_limits<double>::infinity();
            return pdef->getSolutionPath()->cost(pdef->getOptimizationObjective()).value();
        }

        ob::SpaceInformationPtr unitSquare(std::function<bool(double, double)> isFree, double resolution)
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2u);
            space->setBounds(0.0, 1.0);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(
                [isFree = std::move(isFree)](const ob::State *state)
                {
                    const auto *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
                    return isFree(x[0], x[1]);
                });
            si->setStateValidityCheckingResolution(resolution);
            si->setup();
            return si;
        }

        ob::ProblemDefinitionPtr squareProblem(const ob::SpaceInformationPtr &si, const std::array<double, 2> &start,
                                               const std::array<double, 2> &goal,
                                               const ob::OptimizationObjectivePtr &objective)
        {
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> from(si), to(si);
            for (unsigned int i = 0u; i < 2u; ++i)
            {
                from[i] = start[i];
                to[i] = goal[i];
            }
            pdef->setStartAndGoalStates(from, to);
            pdef->setOptimizationObjective(objective);
            return pdef;
        }

        bool sameState(const ob::SpaceInformationPtr &si, const ob::State *a, const ob::State *b)
        {
            return si->distance(a, b) < 1e-9;
        }

        ::testing::AssertionResult isValidSolution(const problems::Problem &problem, const og::PathGeometric &path,
                                                   const ob::ProblemDefinitionPtr &pdef)
        {
            const ob::SpaceInformationPtr &si = problem.si();
            if (path.getStateCount() < 2u)
                return ::testing::AssertionFailure() << "the path has " << path.getStateCount() << " states";

            bool startsAtStart = false;
            for (unsigned int i = 0; i < pdef->getStartStateCount(); ++i)
                startsAtStart = startsAtStart || sameState(si, path.getState(0), pdef->getStartState(i));
            if (!startsAtStart)
                return ::testing::AssertionFailure() << "the path does not start at a start state";

            const ob::State *last = path.getState(path.getStateCount() - 1u);
            if (!pdef->getGoal()->isSatisfied(last))
                return ::testing::AssertionFailure() << "the path's last state does not satisfy the goal";

            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                if (!si->isValid(path.getState(i)))
                    return ::testing::AssertionFailure()
                           << "state " << i << " of " << path.getStateCount() << " is invalid for si->isValid";
            }
            for (std::size_t i = 0; i + 1u < path.getStateCount(); ++i)
            {
                if (!si->checkMotion(path.getState(i), path.getState(i + 1u)))
                    return ::testing::AssertionFailure()
                           << "segment " << i << " -> " << i + 1u << " of " << path.getStateCount()
                           << " states fails si->checkMotion in path order";
            }
            std::string why;
            if (!problem.validPath(path, fineResolution(problem), &why))
                return ::testing::AssertionFailure() << "ground truth: " << why;
            return ::testing::AssertionSuccess();
        }

        ::testing::AssertionResult isValidSolution(const problems::Problem &problem, const og::PathGeometric &path)
        {
            return isValidSolution(problem, path, problem.pdef());
        }

        std::string progressValue(const ob::Planner &planner, const std::string &name)
        {
            const auto &properties = planner.getPlannerProgressProperties();
            const auto it = properties.find(name);
            if (it == properties.end())
                throw std::runtime_error("the planner has no progress property '" + name + "'");
            return it->second();
        }

        double progressDouble(const ob::Planner &planner, const std::string &name)
        {
            const std::string text = progressValue(planner, name);
            char *end = nullptr;
            const double value = std::strtod(text.c_str(), &end);
            if (end == text.c_str())
                throw std::runtime_error("progress property '" + name + "' is not a number: '" + text + "'");
            return value;
        }

        const std::vector<std::string> &expectedProgressProperties()
        {
            static const std::vector<std::string> names{
                "best cost DOUBLE",
                "iterations INTEGER",
                "batches INTEGER",
                "forward vertices INTEGER",
                "reverse vertices INTEGER",
                "state collision checks INTEGER",
                "edge collision checks INTEGER",
                "connection attempts INTEGER",
                "connection successes INTEGER",
            };
            return names;
        }

        const std::vector<std::string> &expectedParameters()
        {
            static const std::vector<std::string> names{
                "rewire_factor",
                "samples_per_batch",
                "use_k_nearest",
                "use_graph_pruning",
                "prune_threshold_as_fractional_cost_change",
                "connection_strategy",
                "nearest_connection_probability",
                "delay_rewiring_to_first_solution",
                "stuck_tree_draws_per_batch",
                "root_draws",
                "initial_inflation_factor",
                "max_initial_goal_states",
                "max_goal_states_per_batch",
                "find_approximate_solutions",
                "stop_on_each_solution_improvement",
            };
            return names;
        }

        const std::vector<std::string> &connectionStrategies()
        {
            static const std::vector<std::string> names{"nearest", "random", "mixed", "adaptive"};
            return names;
        }

        std::size_t residentBytes()
        {
            std::ifstream statm("/proc/self/statm");
            std::size_t sizePages = 0u;
            std::size_t residentPages = 0u;
            statm >> sizePages >> residentPages;
            return residentPages * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
        }

        LogCapture::LogCapture() : previousLevel_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
        }

        LogCapture::~LogCapture()
        {
            ompl::msg::restorePreviousOutputHandler();
            ompl::msg::setLogLevel(previousLevel_);
        }

        void LogCapture::log(const std::string &text, ompl::msg::LogLevel level, const char * /*filename*/,
                             int /*line*/)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            entries_.push_back(Entry{level, text});
        }

        bool LogCapture::hasMessageAtLeast(ompl::msg::LogLevel level) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            for (const Entry &e : entries_)
            {
                if (e.level >= level)
                    return true;
            }
            return false;
        }

        std::string LogCapture::dump() const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::ostringstream out;
            for (const Entry &e : entries_)
            {
                const char *name = e.level >= ompl::msg::LOG_ERROR  ? "ERROR"
                                   : e.level >= ompl::msg::LOG_WARN ? "WARN"
                                   : e.level >= ompl::msg::LOG_INFO ? "INFO"
                                                                    : "DEBUG";
                out << "  [" << name << "] " << e.text << "\n";
            }
            if (entries_.empty())
                out << "  (no messages)\n";
            return out.str();
        }
    } // namespace test
} // namespace arcnav
