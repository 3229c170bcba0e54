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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_RANDOMGEOMETRICGRAPH_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_RANDOMGEOMETRICGRAPH_

#include <cstddef>
#include <memory>
#include <vector>

#include "ompl/base/Planner.h"
#include "ompl/base/SpaceInformation.h"
#include "ompl/datastructures/NearestNeighbors.h"

#include "ompl/geometric/planners/bitstar2/datastructures/State.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            /** \brief The shared random geometric graph (RGG) of both trees: it owns every state (samples, roots and
                the states added near a stuck tree), finds their neighbours (k-nearest or within the radius, cached per
                batch) and keeps the connection limits at BIT*'s almost-surely asymptotically optimal values for the
                number of states it holds. Which states to prune is the planner's decision; the graph forgets them. */
            class RandomGeometricGraph
            {
            public:
                RandomGeometricGraph() = default;

                /** \brief Free every state. */
                ~RandomGeometricGraph();

                /** \brief Not copyable: it owns its states. */
                RandomGeometricGraph(const RandomGeometricGraph &) = delete;

                /** \brief Not copyable: it owns its states. */
                RandomGeometricGraph &operator=(const RandomGeometricGraph &) = delete;

                /** \brief Forget every state and make the nearest-neighbour structure OMPL chooses for the
                    planner's space. */
                void setup(const base::Planner *planner);

                /** \brief Forget every state; ids start from 0 again. */
                void clear();

                /** \brief Add a copy of \e state, marked with \e batch (the batch in which it becomes a sample). */
                State *addState(const base::State *state, std::size_t batch);

                /** \brief Remove the state added last (one that is not worth keeping); its id is not given out
                    again. */
                void removeLastState();

                /** \brief Forget the states marked in \e remove (indexed by id) and rebuild the nearest-neighbour
                    structure from the others. Every cached neighbour list is dropped, since it may name a removed
                    state. */
                void removeStates(const std::vector<bool> &remove);

                /** \brief The states, in the order they were added. */
                const std::vector<std::unique_ptr<State>> &states() const
                {
                    return states_;
                }

                /** \brief The number of states. */
                std::size_t size() const
                {
                    return states_.size();
                }

                /** \brief One more than the largest id given out: the size of a table indexed by id. */
                std::size_t idLimit() const
                {
                    return nextId_;
                }

                /** \brief Use a k-nearest (true) or r-disc (false) graph. */
                void setUseKNearest(bool useKNearest)
                {
                    useKNearest_ = useKNearest;
                }

                /** \brief Whether the graph is k-nearest. */
                bool getUseKNearest() const
                {
                    return useKNearest_;
                }

                /** \brief Set k and the radius for the current number of states, BIT*'s a.s.a.o. values times
                    \e rewireFactor, the radius for an informed set of the given measure. */
                void updateConnectionLimits(double informedMeasure, double rewireFactor);

                /** \brief The connection radius of the r-disc graph. */
                double radius() const
                {
                    return radius_;
                }

                /** \brief The number of neighbours of the k-nearest graph. */
                unsigned int k() const
                {
                    return k_;
                }

                /** \brief The neighbours of \e state in \e batch (states are added only when a batch starts); the
                    list contains \e state itself. While caching is on, a list is cached on its state for the rest
                    of the batch (a new sample's look-up and its expansion share it); else it is computed at every
                    call. The reference is valid until the next call. */
                const std::vector<State *> &neighbours(State *state, std::size_t batch);

                /** \brief Cache the neighbour lists computed from here on (the default), or not. */
                void setCacheNeighbours(bool cache)
                {
                    cacheNeighbours_ = cache;
                }

                /** \brief Free the cached neighbour lists, so that the cache holds the current batch's only. Costs
                    the number of lists cached, not the number of states. */
                void releaseNeighbours();

            private:
                /** \brief The space the states live in. */
                base::SpaceInformationPtr si_;

                /** \brief Every state of the graph, owned here with its OMPL state; trees and queue entries point
                    into it. */
                std::vector<std::unique_ptr<State>> states_;

                /** \brief All states, for neighbour queries. */
                std::unique_ptr<NearestNeighbors<State *>> nearest_;

                /** \brief The states whose neighbour list is cached (those releaseNeighbours() frees). */
                std::vector<State *> cached_;
                /** \brief The cached neighbour lists; State::neighboursSlot indexes them. */
                std::vector<std::vector<State *>> lists_;
                /** \brief The batch the cached lists belong to. */
                std::size_t cacheBatch_{0u};

                /** \brief Whether neighbours() caches the lists it computes. */
                bool cacheNeighbours_{true};

                /** \brief The list of the last call to neighbours() that was not cached. */
                std::vector<State *> uncached_;

                /** \brief The id of the next state added. */
                std::size_t nextId_{0u};

                /** \brief Whether the graph is k-nearest (else r-disc). */
                bool useKNearest_{true};

                /** \brief The connection radius of the r-disc graph. */
                double radius_{0.0};

                /** \brief The number of neighbours of the k-nearest graph. */
                unsigned int k_{0u};
            };
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_RANDOMGEOMETRICGRAPH_
