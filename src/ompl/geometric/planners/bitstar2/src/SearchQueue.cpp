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

#include "ompl/geometric/planners/bitstar2/datastructures/SearchQueue.h"

#include <algorithm>

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            bool SearchQueue::worse(const QueueEntry &a, const QueueEntry &b) const
            {
                // std heaps put the greatest element first: "a < b" must mean "a is worse than b".
                if (objective_->isCostBetterThan(b.key, a.key))
                    return true;
                if (objective_->isCostBetterThan(a.key, b.key))
                    return false;
                // Equal keys: expansions, then look-ups, then edges (the first two bound their edges' keys), then by
                // ids and direction: a total order, so that the entries come up in one order however they were queued.
                const auto rank = [](QueueEntry::Kind kind) {
                    return kind == QueueEntry::Kind::EXPANSION ? 0 : kind == QueueEntry::Kind::LOOKUP ? 1 : 2;
                };
                if (a.kind != b.kind)
                    return rank(a.kind) > rank(b.kind);
                if (a.parent->id() != b.parent->id())
                    return a.parent->id() > b.parent->id();
                if (a.direction != b.direction)
                    return a.direction == Direction::REVERSE;
                return a.kind == QueueEntry::Kind::EDGE && a.child->id() > b.child->id();
            }

            void SearchQueue::push(const QueueEntry &entry)
            {
                if (sweeping_ && entry.kind != QueueEntry::Kind::EDGE)
                {
                    sweep_[sweepOf(entry)].push_back(SweepEntry{entry.parent, entry.key});
                    return;
                }
                heap_.push_back(entry);
                std::push_heap(heap_.begin(), heap_.end(),
                               [this](const QueueEntry &a, const QueueEntry &b) { return worse(a, b); });
                bestKnown_ = false;
            }

            QueueEntry SearchQueue::entryOf(const SweepEntry &entry, std::size_t sweep)
            {
                return QueueEntry{entry.state, nullptr, entry.key,
                                  sweep == 2u ? Direction::REVERSE : Direction::FORWARD,
                                  sweep == 0u ? QueueEntry::Kind::LOOKUP : QueueEntry::Kind::EXPANSION};
            }

            void SearchQueue::endSweep()
            {
                if (!sweeping_)
                    return;
                sweeping_ = false;
                for (std::size_t i = 0u; i < SWEEPS; ++i)
                {
                    std::sort(sweep_[i].begin(), sweep_[i].end(),
                              [this, i](const SweepEntry &a, const SweepEntry &b)
                              { return worse(entryOf(a, i), entryOf(b, i)); });
                    sweep_[i].shrink_to_fit();
                }
                updateBestSweep();
            }

            void SearchQueue::updateBestSweep()
            {
                bestSweep_ = HEAP;
                for (std::size_t i = 0u; i < SWEEPS; ++i)
                    if (!sweep_[i].empty() &&
                        (bestSweep_ == HEAP ||
                         worse(entryOf(sweep_[bestSweep_].back(), bestSweep_), entryOf(sweep_[i].back(), i))))
                        bestSweep_ = i;
                bestKnown_ = false;
            }

            std::size_t SearchQueue::best() const
            {
                if (!bestKnown_)
                {
                    best_ = bestSweep_ != HEAP && (heap_.empty() ||
                                                   worse(heap_.front(), entryOf(sweep_[bestSweep_].back(), bestSweep_)))
                                ? bestSweep_
                                : HEAP;
                    if (best_ != HEAP)
                        sweepTop_ = entryOf(sweep_[best_].back(), best_);
                    bestKnown_ = true;
                }
                return best_;
            }

            const QueueEntry &SearchQueue::topWithSweep() const
            {
                return best() == HEAP ? heap_.front() : sweepTop_;
            }

            void SearchQueue::popHeap()
            {
                std::pop_heap(heap_.begin(), heap_.end(),
                              [this](const QueueEntry &a, const QueueEntry &b) { return worse(a, b); });
                heap_.pop_back();
                bestKnown_ = false;
            }

            void SearchQueue::popWithSweep()
            {
                const std::size_t where = best();
                if (where == HEAP)
                {
                    popHeap();
                    return;
                }
                sweep_[where].pop_back();
                updateBestSweep();
            }

            void SearchQueue::clear()
            {
                std::vector<QueueEntry>().swap(heap_);
                for (auto &sweep : sweep_)
                    std::vector<SweepEntry>().swap(sweep);
                sweeping_ = false;
                bestSweep_ = HEAP;
                bestKnown_ = false;
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
