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

#include "ompl/geometric/planners/bitstar2/datastructures/Tree.h"

#include <cstdint>

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            void Tree::linkChild(State *parent, State *child)
            {
                TreeVertex &parentVertex = parent->membership(direction_);
                TreeVertex &childVertex = child->membership(direction_);
                childVertex.previousSibling = nullptr;
                childVertex.nextSibling = parentVertex.firstChild;
                if (parentVertex.firstChild != nullptr)
                    parentVertex.firstChild->membership(direction_).previousSibling = child;
                parentVertex.firstChild = child;
            }

            void Tree::unlinkChild(State *child)
            {
                TreeVertex &childVertex = child->membership(direction_);
                if (childVertex.previousSibling != nullptr)
                    childVertex.previousSibling->membership(direction_).nextSibling = childVertex.nextSibling;
                else
                    childVertex.parent->membership(direction_).firstChild = childVertex.nextSibling;
                if (childVertex.nextSibling != nullptr)
                    childVertex.nextSibling->membership(direction_).previousSibling = childVertex.previousSibling;
                childVertex.previousSibling = nullptr;
                childVertex.nextSibling = nullptr;
            }

            void Tree::setup(const base::Planner *planner, const base::OptimizationObjectivePtr &objective)
            {
                objective_ = objective;
                nearest_ = allocNearestNeighbors(planner);
            }

            void Tree::clear()
            {
                if (nearest_)
                    nearest_->clear();
                vertices_.clear();
                roots_.clear();
                numVertices_ = 0u;
                growth_ = 0u;
            }

            void Tree::addVertex(State *state)
            {
                TreeVertex &vertex = state->joinTree(direction_);
                vertex.listIndex = static_cast<std::uint32_t>(vertices_.size());
                vertices_.push_back(state);
                nearest_->add(state);
                ++numVertices_;
            }

            void Tree::addRoot(State *state)
            {
                addVertex(state);
                TreeVertex &vertex = state->membership(direction_);
                vertex.isRoot = true;
                vertex.parent = nullptr;
                vertex.cost = objective_->identityCost();
                vertex.edgeCost = objective_->identityCost();
                roots_.push_back(state);
            }

            bool Tree::connect(State *parent, State *child, const base::Cost &edgeCost)
            {
                const bool added = !child->inTree(direction_);
                if (added)
                {
                    addVertex(child);
                    if (!child->drawnNearRoot)
                        ++growth_;
                }
                TreeVertex &vertex = child->membership(direction_);
                if (!added)
                    unlinkChild(child);
                vertex.parent = parent;
                vertex.edgeCost = edgeCost;
                vertex.cost = objective_->combineCosts(parent->membership(direction_).cost, edgeCost);
                linkChild(parent, child);
                return added;
            }

            void Tree::removeSubtree(State *state, std::vector<State *> &removed)
            {
                if (state->membership(direction_).parent != nullptr)
                    unlinkChild(state);
                std::vector<State *> stack{state};
                while (!stack.empty())
                {
                    State *current = stack.back();
                    stack.pop_back();
                    removed.push_back(current);
                    const TreeVertex &vertex = current->membership(direction_);
                    pushChildren(vertex, stack);
                    // O(1) removal from the vertex list: the last vertex takes the removed one's place.
                    State *last = vertices_.back();
                    vertices_[vertex.listIndex] = last;
                    last->membership(direction_).listIndex = vertex.listIndex;
                    vertices_.pop_back();
                    --numVertices_;
                    current->leaveTree(direction_);
                }
            }

            void Tree::rebuildNearestNeighbors()
            {
                nearest_->clear();
                nearest_->add(vertices_);
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
