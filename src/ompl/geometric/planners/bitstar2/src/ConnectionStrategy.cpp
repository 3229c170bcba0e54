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

#include "ompl/geometric/planners/bitstar2/datastructures/ConnectionStrategy.h"

#include <algorithm>

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            namespace
            {
                // Weight of the prior (pseudo-attempts) that makes the adaptive P start at the configured P.
                constexpr double PRIOR_ATTEMPTS = 4.0;
                // Each report multiplies the old counts by this factor: the bandit follows a changing
                // environment (long shortcuts pay off early, short ones late).
                constexpr double DISCOUNT = 0.98;
                constexpr double MIN_PROBABILITY = 0.05;
                constexpr double MAX_PROBABILITY = 0.95;
            } // namespace

            bool ConnectionStrategy::setMode(const std::string &name)
            {
                if (name == "nearest")
                    mode_ = Mode::NEAREST;
                else if (name == "random")
                    mode_ = Mode::RANDOM;
                else if (name == "mixed")
                    mode_ = Mode::MIXED;
                else if (name == "adaptive")
                    mode_ = Mode::ADAPTIVE;
                else
                    return false;
                reset();
                return true;
            }

            std::string ConnectionStrategy::modeName() const
            {
                switch (mode_)
                {
                    case Mode::NEAREST:
                        return "nearest";
                    case Mode::RANDOM:
                        return "random";
                    case Mode::MIXED:
                        return "mixed";
                    case Mode::ADAPTIVE:
                        return "adaptive";
                }
                return "mixed";
            }

            void ConnectionStrategy::setProbability(double probability)
            {
                probability_ = probability;
                reset();
            }

            double ConnectionStrategy::currentProbability() const
            {
                switch (mode_)
                {
                    case Mode::NEAREST:
                        return 1.0;
                    case Mode::RANDOM:
                        return 0.0;
                    case Mode::MIXED:
                        return probability_;
                    case Mode::ADAPTIVE:
                        break;
                }
                const double rateNearest = successes_[0] / attempts_[0];
                const double rateRandom = successes_[1] / attempts_[1];
                const double sum = rateNearest + rateRandom;
                const double p = sum > 0.0 ? rateNearest / sum : probability_;
                return std::clamp(p, MIN_PROBABILITY, MAX_PROBABILITY);
            }

            ConnectionStrategy::Target ConnectionStrategy::choose(RNG &rng) const
            {
                const double p = currentProbability();
                if (p >= 1.0)
                    return Target::NEAREST;
                if (p <= 0.0)
                    return Target::RANDOM;
                return rng.uniform01() < p ? Target::NEAREST : Target::RANDOM;
            }

            void ConnectionStrategy::report(Target target, bool success)
            {
                if (mode_ != Mode::ADAPTIVE)
                    return;
                for (int i = 0; i < 2; ++i)
                {
                    successes_[i] *= DISCOUNT;
                    attempts_[i] *= DISCOUNT;
                }
                // Keep the prior's floor so that a long run of failures does not divide by ~0.
                const int i = target == Target::NEAREST ? 0 : 1;
                attempts_[i] += 1.0;
                if (success)
                    successes_[i] += 1.0;
                const double prior[2] = {probability_, 1.0 - probability_};
                for (int j = 0; j < 2; ++j)
                {
                    if (attempts_[j] < 1.0)
                    {
                        attempts_[j] = 1.0;
                        successes_[j] = std::max(successes_[j], 1e-3 * prior[j]);
                    }
                }
            }

            void ConnectionStrategy::reset()
            {
                // A prior of PRIOR_ATTEMPTS attempts per target whose success rates are P and 1 - P.
                successes_[0] = PRIOR_ATTEMPTS * probability_;
                successes_[1] = PRIOR_ATTEMPTS * (1.0 - probability_);
                attempts_[0] = attempts_[1] = PRIOR_ATTEMPTS;
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
