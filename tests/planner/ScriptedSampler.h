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

// A scripted informed sampler for the 2BIT* tests: the objective hands the planner a sampler that gives out a
// fixed list of R^2 samples, each once and only when it lies in the informed set asked for, and records them; when
// the list is used up it gives none. The tests so know every uniform sample the planner sees.
#ifndef ARCNAV_TESTS_PLANNER_SCRIPTED_SAMPLER_
#define ARCNAV_TESTS_PLANNER_SCRIPTED_SAMPLER_

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/samplers/InformedStateSampler.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace arcnav
{
    namespace test
    {
        namespace ob = ompl::base;

        // The samples to give out, the next one, and every one given out.
        struct Script
        {
            std::vector<std::array<double, 2>> samples;
            std::size_t next{0u};
            std::vector<std::array<double, 2>> handedOut;
        };

        class ScriptedSampler : public ob::InformedSampler
        {
        public:
            ScriptedSampler(const ob::ProblemDefinitionPtr &pdef, unsigned int maxCalls, std::shared_ptr<Script> script)
                : ob::InformedSampler(pdef, maxCalls), script_(std::move(script))
            {
            }

            bool sampleUniform(ob::State *state, const ob::Cost &maxCost) override
            {
                return sampleUniform(state, opt_->identityCost(), maxCost);
            }

            bool sampleUniform(ob::State *state, const ob::Cost &minCost, const ob::Cost &maxCost) override
            {
                if (script_->next >= script_->samples.size())
                    return false;
                const auto &sample = script_->samples[script_->next++];
                auto *values = state->as<ob::RealVectorStateSpace::StateType>()->values;
                values[0] = sample[0];
                values[1] = sample[1];
                const ob::Cost bound = heuristicSolnCost(state);
                if (!opt_->isCostBetterThan(bound, maxCost) || opt_->isCostBetterThan(bound, minCost))
                    return false;
                script_->handedOut.push_back(sample);
                return true;
            }

            bool hasInformedMeasure() const override
            {
                return false;
            }

            double getInformedMeasure(const ob::Cost &) const override
            {
                return space_->getMeasure();
            }

        private:
            std::shared_ptr<Script> script_;
        };

        class ScriptedObjective : public ob::PathLengthOptimizationObjective
        {
        public:
            ScriptedObjective(const ob::SpaceInformationPtr &si, std::shared_ptr<Script> script)
                : ob::PathLengthOptimizationObjective(si), script_(std::move(script))
            {
            }

            ob::InformedSamplerPtr allocInformedStateSampler(const ob::ProblemDefinitionPtr &pdef,
                                                             unsigned int maxNumberCalls) const override
            {
                return std::make_shared<ScriptedSampler>(pdef, maxNumberCalls, script_);
            }

        private:
            std::shared_ptr<Script> script_;
        };

        // Holds from the second batch after the one at which the script ran dry (those batches add nothing, so they
        // only search); *dryBatch is that batch, 0 while the script lasts.
        inline ob::PlannerTerminationCondition twoBatchesAfterTheScriptRanDry(const ob::Planner &planner,
                                                                              std::shared_ptr<const Script> script,
                                                                              std::shared_ptr<std::size_t> dryBatch)
        {
            return ob::PlannerTerminationCondition(
                [&planner, script = std::move(script), dryBatch = std::move(dryBatch)]
                {
                    const auto batches = static_cast<std::size_t>(
                        std::stod(planner.getPlannerProgressProperties().at("batches INTEGER")()));
                    if (*dryBatch == 0u && script->next >= script->samples.size())
                        *dryBatch = batches;
                    return *dryBatch != 0u && batches >= *dryBatch + 2u;
                });
        }
    } // namespace test
} // namespace arcnav

#endif // ARCNAV_TESTS_PLANNER_SCRIPTED_SAMPLER_
