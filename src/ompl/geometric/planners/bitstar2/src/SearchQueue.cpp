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
                // Equal keys: expansions and look-ups before edges (their keys bound their edges' keys), then a
                // deterministic order by ids.
                if (a.kind != b.kind)
                    return a.kind == QueueEntry::Kind::EDGE;
                if (a.parent->id() != b.parent->id())
                    return a.parent->id() > b.parent->id();
                return a.kind == QueueEntry::Kind::EDGE && a.child->id() > b.child->id();
            }

            void SearchQueue::push(const QueueEntry &entry)
            {
                heap_.push_back(entry);
                std::push_heap(heap_.begin(), heap_.end(),
                               [this](const QueueEntry &a, const QueueEntry &b) { return worse(a, b); });
            }

            void SearchQueue::pop()
            {
                std::pop_heap(heap_.begin(), heap_.end(),
                              [this](const QueueEntry &a, const QueueEntry &b) { return worse(a, b); });
                heap_.pop_back();
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
