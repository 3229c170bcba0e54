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

#include "ompl/geometric/planners/bitstar2/datastructures/RandomGeometricGraph.h"

#include <cmath>
#include <cstdint>
#include <limits>

#include "ompl/util/Exception.h"
#include "ompl/util/GeometricEquations.h"

#include "ompl/geometric/planners/bitstar2/datastructures/EdgeCache.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            void RandomGeometricGraph::setup(const base::Planner *planner)
            {
                // The states of an earlier setup are freed by the space that allocated them.
                clear();
                si_ = planner->getSpaceInformation();
                nearest_ = allocNearestNeighbors(planner);
            }

            RandomGeometricGraph::~RandomGeometricGraph()
            {
                clear();
            }

            void RandomGeometricGraph::clear()
            {
                releaseNeighbours();
                if (nearest_)
                    nearest_->clear();
                for (const auto &state : states_)
                    si_->freeState(state->raw());
                states_.clear();
                cacheNeighbours_ = true;
                nextId_ = 0u;
                radius_ = 0.0;
                k_ = 0u;
            }

            State *RandomGeometricGraph::addState(const base::State *state, std::size_t batch)
            {
                if (nextId_ >= EdgeCache::ID_LIMIT)
                    throw Exception("BITstar2: more than 2^31 states drawn in one problem");
                base::State *raw = si_->allocState();
                try
                {
                    states_.push_back(std::make_unique<State>(raw, nextId_));
                }
                catch (...)
                {
                    si_->freeState(raw);
                    throw;
                }
                ++nextId_;
                State *added = states_.back().get();
                si_->copyState(added->raw(), state);
                added->batchAdded = static_cast<std::uint32_t>(batch);
                nearest_->add(added);
                return added;
            }

            void RandomGeometricGraph::removeLastState()
            {
                State *last = states_.back().get();
                if (!cached_.empty() && cached_.back() == last)
                {
                    cached_.pop_back();
                    lists_.pop_back();
                }
                nearest_->remove(last);
                si_->freeState(last->raw());
                states_.pop_back();
            }

            void RandomGeometricGraph::removeStates(const std::vector<bool> &remove)
            {
                releaseNeighbours();
                std::vector<std::unique_ptr<State>> survivors;
                survivors.reserve(states_.size());
                for (auto &state : states_)
                {
                    if (remove[state->id()])
                        si_->freeState(state->raw());
                    else
                        survivors.push_back(std::move(state));
                }
                states_ = std::move(survivors);

                std::vector<State *> all;
                all.reserve(states_.size());
                for (const auto &state : states_)
                    all.push_back(state.get());
                nearest_->clear();
                nearest_->add(all);
            }

            void RandomGeometricGraph::updateConnectionLimits(double informedMeasure, double rewireFactor)
            {
                const auto n = static_cast<double>(si_->getStateDimension());
                const auto q = static_cast<double>(std::max<std::size_t>(states_.size(), 2u));
                // The constants of the random geometric graph that make BIT* a.s.a.o. (Gammell et al., 2020).
                const double kRgg = std::exp(1.0) * (1.0 + 1.0 / n);
                k_ = static_cast<unsigned int>(std::ceil(rewireFactor * kRgg * std::log(q)));
                const double rRgg =
                    2.0 *
                    std::pow((1.0 + 1.0 / n) * (informedMeasure / unitNBallMeasure(si_->getStateDimension())), 1.0 / n);
                radius_ = rewireFactor * rRgg * std::pow(std::log(q) / q, 1.0 / n);
            }

            const std::vector<State *> &RandomGeometricGraph::neighbours(State *state, std::size_t batch)
            {
                if (batch != cacheBatch_)
                {
                    releaseNeighbours();
                    cacheBatch_ = batch;
                }
                if (state->neighboursSlot != State::NO_NEIGHBOURS)
                    return lists_[state->neighboursSlot];
                std::vector<State *> *list = &uncached_;
                if (cacheNeighbours_)
                {
                    state->neighboursSlot = static_cast<std::uint32_t>(lists_.size());
                    cached_.push_back(state);
                    lists_.emplace_back();
                    list = &lists_.back();
                }
                list->clear();
                if (useKNearest_)
                    nearest_->nearestK(state, k_ + 1u, *list);
                else
                    nearest_->nearestR(state, radius_, *list);
                return *list;
            }

            void RandomGeometricGraph::releaseNeighbours()
            {
                for (State *state : cached_)
                    state->neighboursSlot = State::NO_NEIGHBOURS;
                std::vector<State *>().swap(cached_);
                std::vector<std::vector<State *>>().swap(lists_);
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
