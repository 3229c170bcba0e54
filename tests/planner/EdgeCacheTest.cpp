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

// The planner's cache of checked motions, bitstar2::EdgeCache, against a std::map of the same motions.
#include <cstdint>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/geometric/planners/bitstar2/datastructures/EdgeCache.h>

using ompl::geometric::bitstar2::EdgeCache;

namespace
{
    using Motions = std::map<std::pair<std::uint64_t, std::uint64_t>, bool>;

    // Every motion of the reference is known with its validity, and a sample of others is unknown.
    void expectSame(const EdgeCache &cache, const Motions &reference, std::uint64_t idLimit, std::mt19937_64 &rng)
    {
        ASSERT_EQ(cache.size(), reference.size());
        for (const auto &[motion, valid] : reference)
            ASSERT_EQ(cache.find(motion.first, motion.second),
                      valid ? EdgeCache::Result::VALID : EdgeCache::Result::INVALID);
        std::uniform_int_distribution<std::uint64_t> id(0u, idLimit - 1u);
        for (int i = 0; i < 2000; ++i)
        {
            const auto motion = std::make_pair(id(rng), id(rng));
            if (reference.count(motion) == 0u)
            {
                ASSERT_EQ(cache.find(motion.first, motion.second), EdgeCache::Result::UNKNOWN);
            }
        }
    }
} // namespace

TEST(BITstar2EdgeCache, KnowsEveryMotionItWasToldAndNoOther)
{
    std::mt19937_64 rng(7u);
    EdgeCache cache;
    EXPECT_EQ(cache.find(0u, 1u), EdgeCache::Result::UNKNOWN);
    Motions reference;
    // Ids up to the limit (the high bits of a key) and clustered ones (consecutive ids hash apart).
    std::uniform_int_distribution<std::uint64_t> id(0u, EdgeCache::ID_LIMIT - 1u);
    std::uniform_int_distribution<std::uint64_t> near(0u, 300u);
    while (reference.size() < 20000u)
    {
        const bool clustered = reference.size() % 2u == 0u;
        const auto motion = clustered ? std::make_pair(near(rng), near(rng)) : std::make_pair(id(rng), id(rng));
        if (reference.count(motion) != 0u)
            continue;
        const bool valid = (rng() & 1u) != 0u;
        cache.insert(motion.first, motion.second, valid);
        reference[motion] = valid;
    }
    expectSame(cache, reference, 300u, rng);
    // A motion and its reverse are different motions.
    EdgeCache directed;
    directed.insert(3u, 5u, true);
    EXPECT_EQ(directed.find(3u, 5u), EdgeCache::Result::VALID);
    EXPECT_EQ(directed.find(5u, 3u), EdgeCache::Result::UNKNOWN);
}

TEST(BITstar2EdgeCache, ForgetsTheMotionsOfRemovedStatesAndKeepsTheOthers)
{
    std::mt19937_64 rng(11u);
    constexpr std::uint64_t idLimit = 5000u;
    EdgeCache cache;
    Motions reference;
    std::uniform_int_distribution<std::uint64_t> id(0u, idLimit - 1u);
    for (int round = 0; round < 4; ++round)
    {
        for (int i = 0; i < 8000; ++i)
        {
            const auto motion = std::make_pair(id(rng), id(rng));
            if (reference.count(motion) != 0u)
                continue;
            const bool valid = (rng() & 1u) != 0u;
            cache.insert(motion.first, motion.second, valid);
            reference[motion] = valid;
        }
        std::vector<bool> removed(idLimit, false);
        for (std::uint64_t s = 0u; s < idLimit; ++s)
            removed[s] = rng() % 3u == 0u;
        cache.forget(removed);
        for (auto it = reference.begin(); it != reference.end();)
            it = removed[it->first.first] || removed[it->first.second] ? reference.erase(it) : std::next(it);
        expectSame(cache, reference, idLimit, rng);
    }
    cache.clear();
    EXPECT_EQ(cache.size(), 0u);
    EXPECT_EQ(cache.find(reference.begin()->first.first, reference.begin()->first.second), EdgeCache::Result::UNKNOWN);
}

TEST(BITstar2EdgeCache, ItsTableIsAtMostThreeQuartersFullAndNoLargerThanThatNeeds)
{
    // The table is the smallest power of two (of at least 64 slots) that holds the motions at three quarters full:
    // after every insert, and after forgetting some.
    const auto expectTight = [](const EdgeCache &cache)
    {
        const std::size_t slots = cache.capacity();
        EXPECT_LE(4u * cache.size(), 3u * slots) << cache.size() << " motions in " << slots << " slots";
        if (slots > 64u)
        {
            EXPECT_GT(8u * cache.size(), 3u * slots) << cache.size() << " motions in " << slots << " slots";
        }
    };
    std::mt19937_64 rng(5u);
    constexpr std::uint64_t idLimit = 4000u;
    std::uniform_int_distribution<std::uint64_t> id(0u, idLimit - 1u);
    EdgeCache cache;
    Motions reference;
    while (reference.size() < 10000u)
    {
        const auto motion = std::make_pair(id(rng), id(rng));
        if (reference.count(motion) != 0u)
            continue;
        cache.insert(motion.first, motion.second, true);
        reference[motion] = true;
        expectTight(cache);
        if (::testing::Test::HasFailure())
            return;
    }
    std::vector<bool> removed(idLimit, false);
    for (std::uint64_t s = 0u; s < idLimit; s += 2u)
        removed[s] = true;
    cache.forget(removed);
    expectTight(cache);
    EXPECT_LT(cache.size(), reference.size() / 2u);
}
