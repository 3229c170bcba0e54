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

#include "ompl/geometric/planners/bitstar2/datastructures/EdgeCache.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            namespace
            {
                // The table grows (doubles) before it is more than three quarters full: linear probing then looks at
                // 2.5 slots on average for a motion the cache holds and 8.5 for one it does not, neighbours in memory.
                constexpr std::size_t MIN_CAPACITY = 64u;

                std::uint64_t keyOf(std::uint64_t slot)
                {
                    return (slot - 1u) >> 1u;
                }

                bool touches(std::uint64_t slot, const std::vector<bool> &removed)
                {
                    const std::uint64_t key = keyOf(slot);
                    return removed[key >> 31u] || removed[key & (EdgeCache::ID_LIMIT - 1u)];
                }
            } // namespace

            std::size_t EdgeCache::home(std::uint64_t key) const
            {
                // Fibonacci hashing: the multiplication spreads consecutive ids over the high bits.
                return static_cast<std::size_t>((key * 0x9e3779b97f4a7c15ull) >> 32u) & (slots_.size() - 1u);
            }

            EdgeCache::Result EdgeCache::find(std::uint64_t from, std::uint64_t to) const
            {
                if (slots_.empty())
                    return Result::UNKNOWN;
                const std::uint64_t k = key(from, to);
                for (std::size_t i = home(k);; i = (i + 1u) & (slots_.size() - 1u))
                {
                    const Slot slot = slots_[i];
                    if (slot == 0u)
                        return Result::UNKNOWN;
                    if (keyOf(slot) == k)
                        return ((slot - 1u) & 1u) != 0u ? Result::VALID : Result::INVALID;
                }
            }

            void EdgeCache::insert(std::uint64_t from, std::uint64_t to, bool valid)
            {
                if (4u * (size_ + 1u) > 3u * slots_.size())
                    rebuild(slots_.empty() ? MIN_CAPACITY : 2u * slots_.size(), nullptr);
                place(1u + (key(from, to) << 1u | (valid ? 1u : 0u)));
                ++size_;
            }

            void EdgeCache::place(Slot slot)
            {
                std::size_t i = home(keyOf(slot));
                while (slots_[i] != 0u)
                    i = (i + 1u) & (slots_.size() - 1u);
                slots_[i] = slot;
            }

            void EdgeCache::forget(const std::vector<bool> &removed)
            {
                std::size_t kept = 0u;
                for (const Slot slot : slots_)
                    if (slot != 0u && !touches(slot, removed))
                        ++kept;
                std::size_t capacity = MIN_CAPACITY;
                while (4u * kept > 3u * capacity)
                    capacity *= 2u;
                rebuild(capacity, &removed);
            }

            void EdgeCache::rebuild(std::size_t capacity, const std::vector<bool> *removed)
            {
                std::vector<Slot> old(capacity, 0u);
                old.swap(slots_);
                size_ = 0u;
                for (const Slot slot : old)
                {
                    if (slot == 0u)
                        continue;
                    if (removed != nullptr && touches(slot, *removed))
                        continue;
                    place(slot);
                    ++size_;
                }
            }

            void EdgeCache::clear()
            {
                std::vector<Slot>().swap(slots_);
                size_ = 0u;
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
