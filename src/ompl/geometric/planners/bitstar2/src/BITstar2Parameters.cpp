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

// The planner's parameters: one rule for all of them. Every numeric parameter has one range, declared with
// declareParam() and enforced by its setter, which throws ompl::Exception naming the parameter and the range for
// a value outside it (and for NaN); the connection strategy's setter throws for an unknown name.

#include "ompl/geometric/planners/bitstar2/BITstar2.h"

#include <iomanip>
#include <locale>
#include <sstream>
#include <string>
#include <type_traits>

#include "ompl/util/Exception.h"

namespace ompl
{
    namespace geometric
    {
        namespace
        {
            // The range of a numeric parameter: [min, max], with a step for tools that sweep it.
            template <typename T>
            struct Range
            {
                const char *name;
                T min;
                T step;
                T max;
            };

            namespace ranges
            {
                constexpr Range<double> REWIRE_FACTOR{"rewire_factor", 1.0, 0.01, 100.0};
                constexpr Range<unsigned int> SAMPLES_PER_BATCH{"samples_per_batch", 1u, 1u, 1000000u};
                constexpr Range<double> PRUNE_THRESHOLD{"prune_threshold_as_fractional_cost_change", 0.0, 0.01, 1.0};
                constexpr Range<double> NEAREST_PROBABILITY{"nearest_connection_probability", 0.0, 0.05, 1.0};
                constexpr Range<unsigned int> STUCK_TREE_DRAWS{"stuck_tree_draws_per_batch", 0u, 10u, 1000000u};
                constexpr Range<unsigned int> ROOT_DRAWS{"root_draws", 0u, 1u, 1000000u};
                constexpr Range<unsigned int> SOLUTION_SHORTCUTS{"solution_shortcuts", 0u, 10u, 1000000u};
                constexpr Range<double> INFLATION_FACTOR{"initial_inflation_factor", 1.0, 0.5, 1000000.0};
                constexpr Range<unsigned int> INITIAL_GOAL_STATES{"max_initial_goal_states", 1u, 1u, 1000000u};
                constexpr Range<unsigned int> GOAL_STATES_PER_BATCH{"max_goal_states_per_batch", 0u, 1u, 1000000u};
            } // namespace ranges

            constexpr const char *CONNECTION_STRATEGIES = "nearest,random,mixed,adaptive";

            std::string text(double value)
            {
                // Fifteen digits: 1000000 rather than 1e+06, 0.01 rather than 0.01000000000000000021.
                std::ostringstream stream;
                stream.imbue(std::locale::classic());
                stream << std::setprecision(15) << value;
                return stream.str();
            }

            std::string text(unsigned int value)
            {
                return std::to_string(value);
            }

            // OMPL's range suggestion, "min:step:max".
            template <typename T>
            std::string suggestion(const Range<T> &range)
            {
                return text(range.min) + ":" + text(range.step) + ":" + text(range.max);
            }

            template <typename T>
            T checked(const std::string &planner, const Range<T> &range, T value)
            {
                // Written so that NaN fails too.
                if (!(value >= range.min && value <= range.max))
                    throw Exception(planner, std::string(range.name) + " must be in [" + text(range.min) + ", " +
                                                 text(range.max) + "], got " + text(value));
                return value;
            }
        } // namespace

        void BITstar2::declareParameters()
        {
            auto declare = [this](const auto &range, auto setter, auto getter)
            {
                using Value = std::decay_t<decltype(range.min)>;
                declareParam<Value>(range.name, this, setter, getter, suggestion(range));
            };
            auto declareBool = [this](const char *name, auto setter, auto getter)
            { declareParam<bool>(name, this, setter, getter, "0,1"); };

            declare(ranges::REWIRE_FACTOR, &BITstar2::setRewireFactor, &BITstar2::getRewireFactor);
            declare(ranges::SAMPLES_PER_BATCH, &BITstar2::setSamplesPerBatch, &BITstar2::getSamplesPerBatch);
            declareBool("use_k_nearest", &BITstar2::setUseKNearest, &BITstar2::getUseKNearest);
            declareBool("use_graph_pruning", &BITstar2::setUseGraphPruning, &BITstar2::getUseGraphPruning);
            declare(ranges::PRUNE_THRESHOLD, &BITstar2::setPruneThresholdFraction,
                    &BITstar2::getPruneThresholdFraction);
            declareParam<std::string>("connection_strategy", this, &BITstar2::setConnectionStrategy,
                                      &BITstar2::getConnectionStrategy, CONNECTION_STRATEGIES);
            declare(ranges::NEAREST_PROBABILITY, &BITstar2::setNearestConnectionProbability,
                    &BITstar2::getNearestConnectionProbability);
            declareBool("delay_rewiring_to_first_solution", &BITstar2::setDelayRewiringUntilInitialSolution,
                        &BITstar2::getDelayRewiringUntilInitialSolution);
            declare(ranges::STUCK_TREE_DRAWS, &BITstar2::setStuckTreeDrawsPerBatch,
                    &BITstar2::getStuckTreeDrawsPerBatch);
            declare(ranges::ROOT_DRAWS, &BITstar2::setRootDraws, &BITstar2::getRootDraws);
            declare(ranges::SOLUTION_SHORTCUTS, &BITstar2::setSolutionShortcuts, &BITstar2::getSolutionShortcuts);
            declare(ranges::INFLATION_FACTOR, &BITstar2::setInitialInflationFactor,
                    &BITstar2::getInitialInflationFactor);
            declare(ranges::INITIAL_GOAL_STATES, &BITstar2::setMaxInitialGoalStates,
                    &BITstar2::getMaxInitialGoalStates);
            declare(ranges::GOAL_STATES_PER_BATCH, &BITstar2::setMaxGoalStatesPerBatch,
                    &BITstar2::getMaxGoalStatesPerBatch);
            declareBool("find_approximate_solutions", &BITstar2::setFindApproximateSolutions,
                        &BITstar2::getFindApproximateSolutions);
            declareBool("stop_on_each_solution_improvement", &BITstar2::setStopOnEachSolutionImprovement,
                        &BITstar2::getStopOnEachSolutionImprovement);
        }

        void BITstar2::setRewireFactor(double rewireFactor)
        {
            rewireFactor_ = checked(getName(), ranges::REWIRE_FACTOR, rewireFactor);
        }

        double BITstar2::getRewireFactor() const
        {
            return rewireFactor_;
        }

        void BITstar2::setSamplesPerBatch(unsigned int samples)
        {
            samplesPerBatch_ = checked(getName(), ranges::SAMPLES_PER_BATCH, samples);
        }

        unsigned int BITstar2::getSamplesPerBatch() const
        {
            return samplesPerBatch_;
        }

        void BITstar2::setUseKNearest(bool useKNearest)
        {
            graph_.setUseKNearest(useKNearest);
        }

        bool BITstar2::getUseKNearest() const
        {
            return graph_.getUseKNearest();
        }

        void BITstar2::setUseGraphPruning(bool prune)
        {
            usePruning_ = prune;
        }

        bool BITstar2::getUseGraphPruning() const
        {
            return usePruning_;
        }

        void BITstar2::setPruneThresholdFraction(double fractionalChange)
        {
            pruneFraction_ = checked(getName(), ranges::PRUNE_THRESHOLD, fractionalChange);
        }

        double BITstar2::getPruneThresholdFraction() const
        {
            return pruneFraction_;
        }

        void BITstar2::setConnectionStrategy(const std::string &strategy)
        {
            if (!strategy_.setMode(strategy))
                throw Exception(getName(), "connection_strategy must be one of " + std::string(CONNECTION_STRATEGIES) +
                                               ", got '" + strategy + "'");
        }

        std::string BITstar2::getConnectionStrategy() const
        {
            return strategy_.modeName();
        }

        void BITstar2::setNearestConnectionProbability(double probability)
        {
            strategy_.setProbability(checked(getName(), ranges::NEAREST_PROBABILITY, probability));
        }

        double BITstar2::getNearestConnectionProbability() const
        {
            return strategy_.probability();
        }

        void BITstar2::setDelayRewiringUntilInitialSolution(bool delay)
        {
            delayRewiring_ = delay;
        }

        bool BITstar2::getDelayRewiringUntilInitialSolution() const
        {
            return delayRewiring_;
        }

        void BITstar2::setInitialInflationFactor(double factor)
        {
            inflationFactor_ = checked(getName(), ranges::INFLATION_FACTOR, factor);
            updateInflatable();
        }

        double BITstar2::getInitialInflationFactor() const
        {
            return inflationFactor_;
        }

        void BITstar2::setStuckTreeDrawsPerBatch(unsigned int draws)
        {
            stuckTreeDraws_ = checked(getName(), ranges::STUCK_TREE_DRAWS, draws);
        }

        unsigned int BITstar2::getStuckTreeDrawsPerBatch() const
        {
            return stuckTreeDraws_;
        }

        void BITstar2::setRootDraws(unsigned int draws)
        {
            rootDraws_ = checked(getName(), ranges::ROOT_DRAWS, draws);
        }

        unsigned int BITstar2::getRootDraws() const
        {
            return rootDraws_;
        }

        void BITstar2::setSolutionShortcuts(unsigned int attempts)
        {
            solutionShortcuts_ = checked(getName(), ranges::SOLUTION_SHORTCUTS, attempts);
        }

        unsigned int BITstar2::getSolutionShortcuts() const
        {
            return solutionShortcuts_;
        }

        void BITstar2::setMaxInitialGoalStates(unsigned int goalStates)
        {
            maxInitialGoalStates_ = checked(getName(), ranges::INITIAL_GOAL_STATES, goalStates);
        }

        unsigned int BITstar2::getMaxInitialGoalStates() const
        {
            return maxInitialGoalStates_;
        }

        void BITstar2::setMaxGoalStatesPerBatch(unsigned int goalStates)
        {
            maxGoalStatesPerBatch_ = checked(getName(), ranges::GOAL_STATES_PER_BATCH, goalStates);
        }

        unsigned int BITstar2::getMaxGoalStatesPerBatch() const
        {
            return maxGoalStatesPerBatch_;
        }

        void BITstar2::setFindApproximateSolutions(bool findApproximate)
        {
            findApproximate_ = findApproximate;
        }

        bool BITstar2::getFindApproximateSolutions() const
        {
            return findApproximate_;
        }

        void BITstar2::setStopOnEachSolutionImprovement(bool stop)
        {
            stopOnImprovement_ = stop;
        }

        bool BITstar2::getStopOnEachSolutionImprovement() const
        {
            return stopOnImprovement_;
        }
    } // namespace geometric
} // namespace ompl
