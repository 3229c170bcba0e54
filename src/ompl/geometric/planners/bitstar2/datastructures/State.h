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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_STATE_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_STATE_

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include "ompl/base/Cost.h"
#include "ompl/base/Planner.h"
#include "ompl/base/SpaceInformation.h"
#include "ompl/datastructures/NearestNeighbors.h"

#include "ompl/geometric/planners/bitstar2/datastructures/Direction.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            class State;

            /** \brief A state's membership of one tree, held only while the state is a vertex of it. In the
                reverse tree the parent is the next state towards the goal, and \e edgeCost is the cost of the
                motion child -> parent. */
            struct TreeVertex
            {
                /** \brief The parent in this tree (nullptr for a root). */
                State *parent{nullptr};
                /** \brief Cost-to-come from the tree's roots (start-to-goal direction in both trees). */
                base::Cost cost{std::numeric_limits<double>::infinity()};
                /** \brief Cost of the edge between the parent and this state, in start-to-goal direction. */
                base::Cost edgeCost{std::numeric_limits<double>::infinity()};
                /** \brief The children in this tree. */
                std::vector<State *> children;
                /** \brief Position in the planner's list of this tree's vertices (for O(1) removal). */
                std::uint32_t listIndex{0u};
                /** \brief Whether the state is a vertex of this tree (false only in State::vertex()'s empty
                    membership of a state outside the tree). */
                bool inTree{false};
                /** \brief Whether this state is a root of this tree. */
                bool isRoot{false};
            };

            /** \brief One sample of the shared random geometric graph. It can be a vertex of the forward
                tree, of the reverse tree, of both, or of neither (an unconnected sample). Owned by the
                planner; vertices refer to each other by raw pointers only (no ownership cycles). */
            class State
            {
            public:
                /** \brief Allocate the underlying state in the given space, which must outlive the state. */
                State(const base::SpaceInformationPtr &si, std::size_t id);

                /** \brief Free the underlying state. */
                ~State();

                /** \brief Not copyable: trees and queue entries point to a state. */
                State(const State &) = delete;

                /** \brief Not copyable: trees and queue entries point to a state. */
                State &operator=(const State &) = delete;

                /** \brief The OMPL state. */
                base::State *raw() const
                {
                    return state_;
                }

                /** \brief A unique, stable id (creation order). */
                std::size_t id() const
                {
                    return id_;
                }

                /** \brief Membership of the tree in the given direction: an empty one (not in the tree, infinite
                    cost, no parent, no children) if the state is not a vertex of it. */
                const TreeVertex &vertex(Direction direction) const
                {
                    const auto &membership = vertices_[index(direction)];
                    return membership ? *membership : outsideTree();
                }

                /** \brief Whether the state is a vertex of the tree in the given direction. */
                bool inTree(Direction direction) const
                {
                    return vertices_[index(direction)] != nullptr;
                }

                /** \brief Membership of the tree in the given direction, for the tree to change; the state must be
                    a vertex of it. */
                TreeVertex &membership(Direction direction)
                {
                    return *vertices_[index(direction)];
                }

                /** \brief Make the state a vertex of the tree in the given direction (parentless, infinite cost). */
                TreeVertex &joinTree(Direction direction);

                /** \brief Free the membership of the tree in the given direction. */
                void leaveTree(Direction direction)
                {
                    vertices_[index(direction)].reset();
                }

                /** \brief Admissible estimate of the cost from the starts to this state. */
                base::Cost costToComeHeuristic{0.0};
                /** \brief Admissible estimate of the cost from this state to the goal. */
                base::Cost costToGoHeuristic{0.0};
                /** \brief The neighbours in the random geometric graph, valid in the batch neighboursBatch (none
                    while no list is cached). */
                std::unique_ptr<std::vector<State *>> neighbours;
                /** \brief The batch in which this state became a sample (or a sample again, after pruning). */
                std::uint32_t batchAdded{0u};
                /** \brief The batch in which neighbours was computed. */
                std::uint32_t neighboursBatch{0u};
                /** \brief Whether the planner lists this state as a meeting point of the two trees. */
                bool isMeeting{false};

            private:
                /** \brief The membership of a state outside a tree. */
                static const TreeVertex &outsideTree();

                /** \brief The unique id (declared next to the flag above, so that the two share eight bytes). */
                std::uint32_t id_;

                /** \brief The space that allocated the state (and frees it); the graph that owns the state holds
                    it. */
                const base::SpaceInformation *si_;

                /** \brief The OMPL state. */
                base::State *state_;

                /** \brief Membership of the forward and the reverse tree, indexed by index(Direction), allocated
                    while the state is a vertex of the tree: most states of the graph are vertices of neither. */
                std::unique_ptr<TreeVertex> vertices_[2];
            };

            /** \brief The nearest-neighbour structure OMPL chooses for the planner's space, over states by the
                space's distance. */
            std::unique_ptr<NearestNeighbors<State *>> allocNearestNeighbors(const base::Planner *planner);
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_DATASTRUCTURES_STATE_
