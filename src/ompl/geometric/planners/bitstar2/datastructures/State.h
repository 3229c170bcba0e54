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
                /** \brief The first child in this tree (nullptr for a leaf). The children form a list through
                    their \e nextSibling and \e previousSibling: a vertex's children take no allocation of their
                    own. */
                State *firstChild{nullptr};
                /** \brief The next child of the same parent (nullptr for the last). */
                State *nextSibling{nullptr};
                /** \brief The previous child of the same parent (nullptr for the first). */
                State *previousSibling{nullptr};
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
                graph; vertices refer to each other by raw pointers only (no ownership cycles). The graph allocates
                and frees the OMPL state, so that a state holds no pointer to its space. */
            class State
            {
            public:
                /** \brief A state of the graph around \e raw, an OMPL state the graph allocated. */
                State(base::State *raw, std::size_t id) : id_(static_cast<std::uint32_t>(id)), state_(raw)
                {
                }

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
                /** \brief The batch in which this state became a sample (or a sample again, after pruning). */
                std::uint32_t batchAdded{0u};
                /** \brief Where the graph caches this batch's neighbour list of this state (NO_NEIGHBOURS while
                    none is cached). */
                std::uint32_t neighboursSlot{NO_NEIGHBOURS};
                /** \brief The value of neighboursSlot while no list is cached. */
                static constexpr std::uint32_t NO_NEIGHBOURS = std::numeric_limits<std::uint32_t>::max();
                /** \brief Whether the planner lists this state as a meeting point of the two trees. */
                bool isMeeting{false};
                /** \brief Whether the state was drawn near a root rather than sampled uniformly
                    (BITstar2::addRootDraws()): a tree's growth does not count it. */
                bool drawnNearRoot{false};

            private:
                /** \brief The membership of a state outside a tree. */
                static const TreeVertex &outsideTree();

                /** \brief The unique id (declared next to the fields above, so that a State takes 56 bytes). */
                std::uint32_t id_;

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
