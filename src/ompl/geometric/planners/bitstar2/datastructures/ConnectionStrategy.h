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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_CONNECTIONSTRATEGY_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_CONNECTIONSTRATEGY_

#include <string>

#include "ompl/util/RandomNumbers.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            /** \brief Chooses how the planner tries to connect a new vertex to the other tree: to that
                tree's nearest vertex, or to a random vertex of it.
                - "nearest": always the nearest vertex;
                - "random": always a random vertex;
                - "mixed": the nearest with probability P, else a random one (the paper's rule);
                - "adaptive": like "mixed", but P follows the strategies' recent success rates (a two-armed
                  bandit with probability matching over discounted counts, P clamped to [0.05, 0.95] so
                  that neither strategy starves). */
            class ConnectionStrategy
            {
            public:
                /** \brief What to connect to. */
                enum class Target
                {
                    NEAREST,
                    RANDOM
                };

                /** \brief The strategy's mode. */
                enum class Mode
                {
                    NEAREST,
                    RANDOM,
                    MIXED,
                    ADAPTIVE
                };

                /** \brief Mixed mode with P = 0.5. */
                ConnectionStrategy()
                {
                    reset();
                }

                /** \brief Set the mode by name ("nearest", "random", "mixed" or "adaptive"). Returns false, and keeps
                    the mode, for any other name. */
                bool setMode(const std::string &name);

                /** \brief The mode's name. */
                std::string modeName() const;

                /** \brief The mode. */
                Mode mode() const
                {
                    return mode_;
                }

                /** \brief Set P (the probability of the nearest target), in [0, 1]: the planner's setter checks it. */
                void setProbability(double probability);

                /** \brief The configured P. */
                double probability() const
                {
                    return probability_;
                }

                /** \brief The P in use now (learnt P in adaptive mode). */
                double currentProbability() const;

                /** \brief Draw the target of the next attempt. */
                Target choose(RNG &rng) const;

                /** \brief Tell the adaptive mode whether an attempt with the given target improved the solution. */
                void report(Target target, bool success);

                /** \brief Forget what the adaptive mode has learnt. */
                void reset();

            private:
                /** \brief The mode. */
                Mode mode_{Mode::MIXED};

                /** \brief The configured P. */
                double probability_{0.5};

                /** \brief Discounted successes per target (index 0 nearest, 1 random), for the adaptive mode. */
                double successes_[2]{0.0, 0.0};

                /** \brief Discounted attempts per target (index 0 nearest, 1 random), for the adaptive mode. */
                double attempts_[2]{0.0, 0.0};
            };
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_CONNECTIONSTRATEGY_
