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

// What the planner's graph and trees hold per state: a state's size, and that rewiring a tree's vertices allocates
// nothing (a vertex's children are a list through the children themselves).
#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/bitstar2/BITstar2.h>
#include <ompl/geometric/planners/bitstar2/datastructures/State.h>
#include <ompl/geometric/planners/bitstar2/datastructures/Tree.h>

#include "TestSupport.h"

namespace
{
    // Heap allocations made through operator new in this process (this test binary replaces it).
    std::atomic<long> allocations{0};
} // namespace

void *operator new(std::size_t size)
{
    ++allocations;
    if (void *p = std::malloc(size == 0u ? 1u : size))
        return p;
    throw std::bad_alloc();
}

void operator delete(void *p) noexcept
{
    std::free(p);
}

void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}

namespace
{
    namespace ob = ompl::base;
    namespace bs = ompl::geometric::bitstar2;

    // States of a tree on the unit square, each around its own OMPL state.
    struct Vertices
    {
        explicit Vertices(const ob::SpaceInformationPtr &si, std::size_t n) : si_(si)
        {
            for (std::size_t i = 0u; i < n; ++i)
                states.push_back(std::make_unique<bs::State>(si->allocState(), i));
        }
        ~Vertices()
        {
            for (const auto &state : states)
                si_->freeState(state->raw());
        }
        Vertices(const Vertices &) = delete;
        Vertices &operator=(const Vertices &) = delete;
        bs::State *operator[](std::size_t i) const
        {
            return states[i].get();
        }
        ob::SpaceInformationPtr si_;
        std::vector<std::unique_ptr<bs::State>> states;
    };

    std::set<bs::State *> descendants(bs::Tree &tree, bs::State *state)
    {
        std::set<bs::State *> visited;
        tree.updateDescendantCosts(state, [&visited](bs::State *s) { visited.insert(s); });
        return visited;
    }
} // namespace

TEST(BITstar2Memory, AStateOfTheGraphTakesSevenWords)
{
    // The id, the batch, the neighbour list's slot and the meeting flag share two words; no pointer to the space.
    EXPECT_LE(sizeof(bs::State), 7u * sizeof(void *));
    EXPECT_LE(sizeof(bs::TreeVertex), 7u * sizeof(void *));
}

TEST(BITstar2Memory, RewiringAllocatesNothingAndTheTreesChildrenFollow)
{
    const ob::SpaceInformationPtr si = arcnav::test::unitSquare([](double, double) { return true; }, 0.01);
    ompl::geometric::BITstar2 planner(si);
    const auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    bs::Tree tree(bs::Direction::FORWARD);
    tree.setup(&planner, objective);

    // A root with two children a and b; fifty children of a.
    constexpr std::size_t n = 50u;
    Vertices v(si, n + 3u);
    bs::State *root = v[0];
    bs::State *a = v[1];
    bs::State *b = v[2];
    tree.addRoot(root);
    tree.connect(root, a, ob::Cost(1.0));
    tree.connect(root, b, ob::Cost(2.0));
    std::set<bs::State *> children;
    for (std::size_t i = 0u; i < n; ++i)
    {
        tree.connect(a, v[3u + i], ob::Cost(1.0));
        children.insert(v[3u + i]);
    }
    EXPECT_EQ(descendants(tree, a), children);
    EXPECT_TRUE(descendants(tree, b).empty());

    // Every child of a moves to b, first, last and middle ones alike: no allocation.
    const long before = allocations.load();
    for (std::size_t i : {0u, 49u, 25u})
        tree.connect(b, v[3u + i], ob::Cost(0.5));
    for (std::size_t i = 0u; i < n; ++i)
        tree.connect(b, v[3u + i], ob::Cost(0.5));
    EXPECT_EQ(allocations.load() - before, 0);

    // b's descendants are the fifty, at b's cost plus their edge; a has none.
    EXPECT_TRUE(descendants(tree, a).empty());
    EXPECT_EQ(descendants(tree, b), children);
    for (bs::State *child : children)
        EXPECT_DOUBLE_EQ(child->vertex(bs::Direction::FORWARD).cost.value(), 2.5);

    // Removing a takes a alone; removing b takes b and the fifty; the root stays with no children.
    std::vector<bs::State *> removed;
    tree.removeSubtree(a, removed);
    EXPECT_EQ(removed, std::vector<bs::State *>{a});
    removed.clear();
    tree.removeSubtree(b, removed);
    std::set<bs::State *> expected(children);
    expected.insert(b);
    EXPECT_EQ(std::set<bs::State *>(removed.begin(), removed.end()), expected);
    EXPECT_EQ(removed.size(), n + 1u);
    EXPECT_TRUE(descendants(tree, root).empty());
    EXPECT_EQ(tree.vertices(), std::vector<bs::State *>{root});
    for (bs::State *s : expected)
        EXPECT_FALSE(s->inTree(bs::Direction::FORWARD));
}
