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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_SEARCHQUEUE_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_SEARCHQUEUE_

#include <vector>

#include "ompl/base/OptimizationObjective.h"

#include "ompl/geometric/planners/bitstar2/datastructures/Direction.h"
#include "ompl/geometric/planners/bitstar2/datastructures/State.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            /** \brief One entry of the search queue: an edge to process, a vertex to expand or a sample to look up.
                Its key is a lower bound on the cost of any solution that processing the entry can produce, so that
                all three kinds are processed in one order. */
            struct QueueEntry
            {
                /** \brief What processing the entry does. */
                enum class Kind
                {
                    /** \brief Process the edge from vertex \e parent of the tree in \e direction to state \e child;
                        key g(parent) + c^(parent, child) + h^(child) at insertion time. */
                    EDGE,
                    /** \brief Queue the edges from vertex \e parent to its neighbours; key g(parent) + h^(parent),
                        which bounds the keys of all its edges. */
                    EXPANSION,
                    /** \brief Queue the edges into sample \e parent from the tree vertices among its neighbours (so
                        that the k-nearest graph is used symmetrically); key h^(start, parent) + h^(parent, goal). */
                    LOOKUP
                };
                /** \brief The edge's parent, the vertex to expand or the sample to look up. */
                State *parent;
                /** \brief The edge's child (nullptr for the other kinds). */
                State *child;
                /** \brief The sort key, a lower bound on the cost of a solution through the entry. */
                base::Cost key;
                /** \brief The tree the entry belongs to (FORWARD for a look-up, which serves both trees). */
                Direction direction;
                /** \brief What processing the entry does (declared next to the direction: an entry is 32 bytes). */
                Kind kind;
            };

            /** \brief One priority queue for the entries of both trees, best key first. Both searches are
                interleaved by their keys, so the tree whose best entry promises the cheaper solution is
                expanded next. Keys can go stale when a parent is rewired; the planner re-evaluates an
                entry when it is popped, so stale entries cost time, never correctness.

                The expansions and look-ups queued when a batch starts (every state and vertex of the graph in a
                full search) are known all at once: pushed between beginSweep() and endSweep(), they are held in
                three sorted arrays (look-ups, forward and reverse expansions) of 16 bytes an entry instead of
                the binary heap's 32, and come up in the same order as from the heap. */
            class SearchQueue
            {
            public:
                /** \brief Order by the given objective. */
                void setObjective(const base::OptimizationObjectivePtr &objective)
                {
                    objective_ = objective;
                }

                /** \brief Insert an entry. */
                void push(const QueueEntry &entry);

                /** \brief From here to endSweep(), push() puts expansions and look-ups into the sweep. */
                void beginSweep()
                {
                    sweeping_ = true;
                }

                /** \brief Sort the sweep's entries (nothing to do after no beginSweep()); push() puts every entry
                    into the heap again. */
                void endSweep();

                /** \brief The entry with the best key; the queue must not be empty, nor in a sweep. The reference is
                    valid until the next push() or pop(). */
                const QueueEntry &top() const
                {
                    return bestSweep_ == HEAP ? heap_.front() : topWithSweep();
                }

                /** \brief Remove the entry with the best key. */
                void pop()
                {
                    if (bestSweep_ == HEAP)
                        popHeap();
                    else
                        popWithSweep();
                }

                /** \brief Whether the queue is empty. */
                bool empty() const
                {
                    return size() == 0u;
                }

                /** \brief Number of queued entries. */
                std::size_t size() const
                {
                    return heap_.size() + sweep_[0].size() + sweep_[1].size() + sweep_[2].size();
                }

                /** \brief Remove all entries and release their memory. */
                void clear();

            private:
                /** \brief An entry of a sweep: its kind and direction are those of its array. */
                struct SweepEntry
                {
                    State *state;
                    base::Cost key;
                };

                /** \brief The number of sweep arrays: look-ups, forward and reverse expansions. */
                static constexpr std::size_t SWEEPS = 3u;

                /** \brief best()'s answer when the best entry is in the heap. */
                static constexpr std::size_t HEAP = SWEEPS;

                /** \brief The sweep array of an expansion or look-up entry. */
                static std::size_t sweepOf(const QueueEntry &entry)
                {
                    return entry.kind == QueueEntry::Kind::LOOKUP ? 0u : 1u + index(entry.direction);
                }

                /** \brief The queue entry of \e entry, an entry of sweep_[sweep]. */
                static QueueEntry entryOf(const SweepEntry &entry, std::size_t sweep);

                /** \brief Where the best entry is: sweep_[i], or HEAP (the queue must not be empty). */
                std::size_t best() const;

                /** \brief Find the sweep array whose last entry is the best of the arrays' last entries. */
                void updateBestSweep();

                /** \brief top() while a sweep array holds entries. */
                const QueueEntry &topWithSweep() const;

                /** \brief Remove the heap's best entry. */
                void popHeap();

                /** \brief pop() while a sweep array holds entries. */
                void popWithSweep();

                /** \brief The heap order: whether \e a comes after \e b (worse key; ties broken by kind and ids). */
                bool worse(const QueueEntry &a, const QueueEntry &b) const;

                /** \brief The objective that compares keys. */
                base::OptimizationObjectivePtr objective_;

                /** \brief The entries, a binary heap under worse(). */
                std::vector<QueueEntry> heap_;

                /** \brief The sweep: look-ups, forward and reverse expansions, each sorted best last. */
                std::vector<SweepEntry> sweep_[SWEEPS];

                /** \brief Whether push() puts expansions and look-ups into the sweep. */
                bool sweeping_{false};

                /** \brief The sweep array with the best last entry (HEAP while all are empty). */
                std::size_t bestSweep_{HEAP};

                /** \brief best()'s last answer, while bestKnown_ (a push or pop forgets it). */
                mutable std::size_t best_{HEAP};

                /** \brief Whether best_ is up to date. */
                mutable bool bestKnown_{false};

                /** \brief The best entry while it is a sweep array's (what top() refers to then). */
                mutable QueueEntry sweepTop_{nullptr, nullptr, base::Cost(0.0), Direction::FORWARD,
                                             QueueEntry::Kind::EDGE};
            };
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_SEARCHQUEUE_
