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

#include "ompl/geometric/planners/bitstar2/datastructures/State.h"

#include "ompl/tools/config/SelfConfig.h"

namespace ompl
{
    namespace geometric
    {
        namespace bitstar2
        {
            TreeVertex &State::joinTree(Direction direction)
            {
                auto &membership = vertices_[index(direction)];
                membership = std::make_unique<TreeVertex>();
                membership->inTree = true;
                return *membership;
            }

            const TreeVertex &State::outsideTree()
            {
                static const TreeVertex outside;
                return outside;
            }

            std::unique_ptr<NearestNeighbors<State *>> allocNearestNeighbors(const base::Planner *planner)
            {
                std::unique_ptr<NearestNeighbors<State *>> nearest(
                    tools::SelfConfig::getDefaultNearestNeighbors<State *>(planner));
                nearest->setDistanceFunction([si = planner->getSpaceInformation()](State *const &a, State *const &b)
                                             { return si->distance(a->raw(), b->raw()); });
                return nearest;
            }
        } // namespace bitstar2
    }     // namespace geometric
} // namespace ompl
