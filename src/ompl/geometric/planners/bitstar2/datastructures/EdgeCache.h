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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_EDGECACHE_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_EDGECACHE_

#include <cstddef>
#include <cstdint>
#include <vector>

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            /** \brief Which motions have been checked and whether they were valid, keyed by the ids of the motion's
                two states (each below 2^31). An open-addressing hash table with linear probing, at most three
                quarters full: 8 bytes a slot, so 11-21 bytes an entry (a node-based map takes about 40). */
            class EdgeCache
            {
            public:
                /** \brief What the cache knows of a motion. */
                enum class Result
                {
                    UNKNOWN,
                    VALID,
                    INVALID
                };

                /** \brief The largest id a key can hold, plus one. */
                static constexpr std::uint64_t ID_LIMIT = std::uint64_t{1} << 31u;

                /** \brief What is known of the motion from the state with id \e from to the one with id \e to. */
                Result find(std::uint64_t from, std::uint64_t to) const;

                /** \brief Record the motion's validity; the motion must not be known yet. */
                void insert(std::uint64_t from, std::uint64_t to, bool valid);

                /** \brief Forget every motion with an end marked in \e removed (indexed by id). */
                void forget(const std::vector<bool> &removed);

                /** \brief Forget everything and release the memory. */
                void clear();

                /** \brief The number of motions recorded. */
                std::size_t size() const
                {
                    return size_;
                }

                /** \brief The number of slots of the table (8 bytes each). */
                std::size_t capacity() const
                {
                    return slots_.size();
                }

            private:
                /** \brief A slot: 0 when empty, else 1 + (key << 1 | valid) with key = from << 31 | to. */
                using Slot = std::uint64_t;

                /** \brief The key of a motion. */
                static std::uint64_t key(std::uint64_t from, std::uint64_t to)
                {
                    return from << 31u | to;
                }

                /** \brief The slot where \e key's probe sequence starts. */
                std::size_t home(std::uint64_t key) const;

                /** \brief Put \e slot into the table, which has room for it. */
                void place(Slot slot);

                /** \brief Rebuild the table with \e capacity slots (a power of two) from the slots kept. */
                void rebuild(std::size_t capacity, const std::vector<bool> *removed);

                /** \brief The table; its size is 0 or a power of two. */
                std::vector<Slot> slots_;

                /** \brief The number of occupied slots. */
                std::size_t size_{0u};
            };
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_EDGECACHE_
