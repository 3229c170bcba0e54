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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_TREE_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_TREE_

#include <atomic>
#include <cstddef>
#include <memory>
#include <vector>

#include "ompl/base/OptimizationObjective.h"
#include "ompl/base/Planner.h"
#include "ompl/datastructures/NearestNeighbors.h"
#include "ompl/util/RandomNumbers.h"

#include "ompl/geometric/planners/bitstar2/datastructures/Direction.h"
#include "ompl/geometric/planners/bitstar2/datastructures/State.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            /** \brief One of the two search trees over the states of the random geometric graph: its vertices, its
                roots and a nearest-neighbour structure of its vertices. The tree in a state is the state's
                TreeVertex for this tree's direction; the states themselves belong to the graph. Costs are
                start-to-goal in both directions: a reverse-tree vertex's cost is its cost to the goal. */
            class Tree
            {
            public:
                /** \brief An empty tree growing in the given direction. */
                explicit Tree(Direction direction) : direction_(direction)
                {
                }

                /** \brief Make the nearest-neighbour structure OMPL chooses for the planner's space, and cost
                    edges with \e objective. */
                void setup(const base::Planner *planner, const base::OptimizationObjectivePtr &objective);

                /** \brief Forget every vertex (the states keep their TreeVertex; the planner forgets the states). */
                void clear();

                /** \brief The direction the tree grows in. */
                Direction direction() const
                {
                    return direction_;
                }

                /** \brief Make \e state a root (cost-to-come identity). */
                void addRoot(State *state);

                /** \brief Make \e parent the parent of \e child with the given edge cost, adding \e child to the
                    tree or moving it from its old parent. The costs of \e child's descendants are not updated: see
                    updateDescendantCosts(). Returns whether \e child is new to the tree. */
                bool connect(State *parent, State *child, const base::Cost &edgeCost);

                /** \brief Recompute the costs of the descendants of \e state from their edge costs, and call
                    \e updated(descendant) for each, parents before children. */
                template <typename Updated>
                void updateDescendantCosts(State *state, Updated &&updated)
                {
                    // Iterative depth-first walk (trees can be deep).
                    std::vector<State *> stack;
                    pushChildren(state->membership(direction_), stack);
                    while (!stack.empty())
                    {
                        State *current = stack.back();
                        stack.pop_back();
                        TreeVertex &vertex = current->membership(direction_);
                        vertex.cost =
                            objective_->combineCosts(vertex.parent->membership(direction_).cost, vertex.edgeCost);
                        updated(current);
                        pushChildren(vertex, stack);
                    }
                }

                /** \brief Remove \e state and its subtree from the tree and append them to \e removed. The states
                    stay in the graph. The nearest-neighbour structure is updated by rebuildNearestNeighbors(). */
                void removeSubtree(State *state, std::vector<State *> &removed);

                /** \brief Rebuild the nearest-neighbour structure from the vertices (after removeSubtree()). */
                void rebuildNearestNeighbors();

                /** \brief The vertex nearest to \e state; the tree must not be empty. */
                State *nearest(State *state) const
                {
                    return nearest_->nearest(state);
                }

                /** \brief A vertex drawn uniformly with \e rng; the tree must not be empty. */
                State *randomVertex(RNG &rng) const
                {
                    return vertices_[rng.uniformInt(0, static_cast<int>(vertices_.size()) - 1)];
                }

                /** \brief The vertices, in no particular order. */
                const std::vector<State *> &vertices() const
                {
                    return vertices_;
                }

                /** \brief The roots, in the order they were added. */
                const std::vector<State *> &roots() const
                {
                    return roots_;
                }

                /** \brief The number of vertices; safe to call from any thread while the planner runs. */
                std::size_t numVertices() const
                {
                    return numVertices_.load();
                }

                /** \brief The number of vertices connect() added since the last resetGrowth(), not counting states
                    drawn near a root: those say nothing about whether the tree reaches the uniform samples. */
                std::size_t growth() const
                {
                    return growth_;
                }

                /** \brief Start counting the growth anew. */
                void resetGrowth()
                {
                    growth_ = 0u;
                }

            private:
                /** \brief Append \e state to the vertex list and the nearest-neighbour structure. */
                void addVertex(State *state);
                /** \brief Put \e child, a vertex without a parent's list, at the front of \e parent's children. */
                void linkChild(State *parent, State *child);
                /** \brief Take \e child, which has a parent, out of its parent's children. */
                void unlinkChild(State *child);
                /** \brief Append the children of \e vertex, a vertex of this tree, to \e stack. */
                void pushChildren(const TreeVertex &vertex, std::vector<State *> &stack) const
                {
                    for (State *child = vertex.firstChild; child != nullptr;
                         child = child->membership(direction_).nextSibling)
                        stack.push_back(child);
                }

                /** \brief The direction the tree grows in (which TreeVertex of a state is this tree's). */
                const Direction direction_;

                /** \brief The objective that adds up the costs along the tree. */
                base::OptimizationObjectivePtr objective_;

                /** \brief The vertices, for nearest-vertex queries. */
                std::unique_ptr<NearestNeighbors<State *>> nearest_;

                /** \brief The vertices; TreeVertex::listIndex is a vertex's position here (O(1) removal). */
                std::vector<State *> vertices_;

                /** \brief The roots. */
                std::vector<State *> roots_;

                /** \brief The number of vertices, for the progress properties (read from other threads). */
                std::atomic<std::size_t> numVertices_{0u};

                /** \brief The vertices connect() added since the last resetGrowth(). */
                std::size_t growth_{0u};
            };
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_TREE_
