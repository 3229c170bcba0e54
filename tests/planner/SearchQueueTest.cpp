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

// The planner's search queue, bitstar2::SearchQueue: entries come up best key first, in the same order whether the
// expansions and look-ups of a batch's start go through its sweep or through its heap.
#include <cstddef>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/bitstar2/datastructures/SearchQueue.h>

#include "TestSupport.h"

namespace
{
    namespace ob = ompl::base;
    namespace bs = ompl::geometric::bitstar2;

    // Random entries over a few states and a few keys, so that many tie on their key.
    struct Entries
    {
        explicit Entries(std::size_t numStates)
        {
            for (std::size_t i = 0u; i < numStates; ++i)
                states.push_back(std::make_unique<bs::State>(nullptr, i));
        }

        bs::QueueEntry draw(std::mt19937_64 &rng, bool edges)
        {
            std::uniform_int_distribution<std::size_t> state(0u, states.size() - 1u);
            std::uniform_int_distribution<int> key(0, 20);
            std::uniform_int_distribution<int> kind(edges ? 0 : 1, 2);
            const auto k = static_cast<bs::QueueEntry::Kind>(kind(rng));
            const bs::Direction d = k != bs::QueueEntry::Kind::LOOKUP && (rng() & 1u) != 0u ? bs::Direction::REVERSE
                                                                                            : bs::Direction::FORWARD;
            bs::State *child = k == bs::QueueEntry::Kind::EDGE ? states[state(rng)].get() : nullptr;
            return bs::QueueEntry{states[state(rng)].get(), child, ob::Cost(0.1 * key(rng)), d, k};
        }

        std::vector<std::unique_ptr<bs::State>> states;
    };

    bool sameEntry(const bs::QueueEntry &a, const bs::QueueEntry &b)
    {
        return a.parent == b.parent && a.child == b.child && a.key.value() == b.key.value() &&
               a.direction == b.direction && a.kind == b.kind;
    }
} // namespace

TEST(BITstar2SearchQueue, EntriesComeUpInOneOrderWhetherSweptOrPushed)
{
    const ob::SpaceInformationPtr si = arcnav::test::unitSquare([](double, double) { return true; }, 0.01);
    const auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    for (unsigned int seed = 1u; seed <= 20u; ++seed)
    {
        std::mt19937_64 rng(seed);
        Entries entries(30u);
        bs::SearchQueue pushed;
        bs::SearchQueue swept;
        pushed.setObjective(objective);
        swept.setObjective(objective);

        // A batch's start: expansions and look-ups, in the sweep of one queue and the heap of the other.
        swept.beginSweep();
        for (int i = 0; i < 300; ++i)
        {
            const bs::QueueEntry entry = entries.draw(rng, false);
            pushed.push(entry);
            swept.push(entry);
        }
        swept.endSweep();
        ASSERT_EQ(swept.size(), pushed.size());

        // The search: pop, and push entries of every kind as processing the popped one would.
        double lastKey = 0.0;
        bool pushedSince = false;
        while (!pushed.empty())
        {
            ASSERT_FALSE(swept.empty());
            const bs::QueueEntry a = pushed.top();
            const bs::QueueEntry b = swept.top();
            ASSERT_TRUE(sameEntry(a, b)) << "seed " << seed << ": " << a.key.value() << " against " << b.key.value();
            if (!pushedSince)
            {
                EXPECT_GE(a.key.value(), lastKey) << "seed " << seed;
            }
            lastKey = a.key.value();
            pushed.pop();
            swept.pop();
            pushedSince = rng() % 4u == 0u;
            if (pushedSince)
            {
                const bs::QueueEntry entry = entries.draw(rng, true);
                pushed.push(entry);
                swept.push(entry);
            }
            ASSERT_EQ(swept.size(), pushed.size());
        }
        EXPECT_TRUE(swept.empty());
    }
}
