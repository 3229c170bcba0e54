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

#include "arcnav/world/CollisionMap.h"

#include "arcnav/common/Error.h"

namespace arcnav
{
    namespace
    {
        using Node = octomap::OcTreeNode;

        // Classifies the subtree at node in place: leaves become clearly occupied or clearly free, and missing
        // children (unknown cubes one level down) become occupied leaves of that size when fillUnknown is set.
        void classify(octomap::OcTree &tree, Node *node, double thresholdLogOdds, bool fillUnknown)
        {
            if (!tree.nodeHasChildren(node))
            {
                // octomap's own test: occupied iff log-odds > the tree's threshold
                node->setLogOdds(node->getLogOdds() > thresholdLogOdds ? CollisionMap::occupiedLogOdds
                                                                       : CollisionMap::freeLogOdds);
                return;
            }
            for (unsigned int i = 0; i < 8; ++i)
            {
                if (tree.nodeChildExists(node, i))
                    classify(tree, tree.getNodeChild(node, i), thresholdLogOdds, fillUnknown);
                else if (fillUnknown)
                    tree.createNodeChild(node, i)->setLogOdds(CollisionMap::occupiedLogOdds);
            }
        }
    } // namespace

    CollisionMap::CollisionMap(const octomap::OcTree &source, UnknownPolicy unknown) : unknown_(unknown)
    {
        if (source.getRoot() == nullptr || source.getNumLeafNodes() == 0)
            throw Error("map", "voxels", "expected a map with at least one known voxel");
        double x0, y0, z0, x1, y1, z1;
        source.getMetricMin(x0, y0, z0);
        source.getMetricMax(x1, y1, z1);
        bounds_ = Eigen::AlignedBox3d(Eigen::Vector3d(x0, y0, z0), Eigen::Vector3d(x1, y1, z1));

        auto copy = std::make_shared<octomap::OcTree>(source);
        const double threshold = source.getOccupancyThresLog();
        copy->setOccupancyThres(0.5);
        copy->setClampingThresMin(octomap::probability(freeLogOdds));
        copy->setClampingThresMax(octomap::probability(occupiedLogOdds));
        classify(*copy, copy->getRoot(), threshold, unknown == UnknownPolicy::Occupied);
        copy->updateInnerOccupancy();
        copy->prune();
        tree_ = std::move(copy);
    }

    bool CollisionMap::isObstacle(const Eigen::Vector3d &p) const
    {
        const Node *node = tree_->search(p.x(), p.y(), p.z());
        if (node == nullptr)
            return unknown_ == UnknownPolicy::Occupied;
        return node->getLogOdds() > 0.0f;
    }
} // namespace arcnav
