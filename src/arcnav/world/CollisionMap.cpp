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

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "arcnav/common/Error.h"

namespace arcnav
{
    namespace
    {
        using Node = octomap::OcTreeNode;

        /** \brief An OcTree whose root this file may create: the classified tree is built node by node. */
        class ClassifiedTree : public octomap::OcTree
        {
        public:
            explicit ClassifiedTree(double resolution) : octomap::OcTree(resolution)
            {
            }

            Node *makeRoot()
            {
                root = new Node();
                ++tree_size;
                return root;
            }
        };

        /** \brief Extends \e box (m) by the voxel \e key: key k spans [(k - 2^15) res, (k - 2^15 + 1) res). */
        void extendByVoxel(Eigen::AlignedBox3d &box, const octomap::OcTreeKey &key, double res)
        {
            const Eigen::Array3d lo = (Eigen::Array3d(key[0], key[1], key[2]) - 32768.0) * res;
            box.extend(lo.matrix());
            box.extend((lo + res).matrix());
        }

        /** \brief The keys the source's leaves span, [lo, hi). */
        struct KnownLeaves
        {
            Eigen::Array3i lo{Eigen::Array3i::Constant(std::numeric_limits<int>::max())};
            Eigen::Array3i hi{Eigen::Array3i::Constant(std::numeric_limits<int>::min())};
        };

        /** \brief Builds below \e out the classified copy of the source subtree at \e in: a source leaf becomes
            clearly occupied or clearly free by octomap's own test (occupied iff log-odds > the source's threshold),
            a missing child (an unknown cube) an occupied leaf of its size when \e fillUnknown is set, and eight
            equal leaves are merged into their parent at once (but at the root, \e depth 0), as OcTree::prune()
            would merge them. Inner nodes hold their children's largest log-odds, as
            OcTree::updateInnerOccupancy() sets them. Only the pruned result is ever allocated, never a full copy of
            the source. The extent (in keys) of the source's leaves is gathered in \e known in the same pass: the
            subtree's cube starts at key \e corner and spans \e size keys. */
        void classify(const octomap::OcTree &source, const Node *in, ClassifiedTree &tree, Node *out,
                      double thresholdLogOdds, bool fillUnknown, unsigned int depth, const Eigen::Array3i &corner,
                      int size, KnownLeaves &known)
        {
            if (!source.nodeHasChildren(in))
            {
                out->setLogOdds(in->getLogOdds() > thresholdLogOdds ? CollisionMap::occupiedLogOdds
                                                                    : CollisionMap::freeLogOdds);
                known.lo = known.lo.min(corner);
                known.hi = known.hi.max(corner + size);
                return;
            }
            const int half = size / 2;
            for (unsigned int i = 0; i < 8; ++i)
            {
                // octomap's child order: bit 0 of the index is x, bit 1 y, bit 2 z.
                if (source.nodeChildExists(in, i))
                    classify(source, source.getNodeChild(in, i), tree, tree.createNodeChild(out, i), thresholdLogOdds,
                             fillUnknown, depth + 1,
                             corner + half * Eigen::Array3i(int(i & 1u), int((i >> 1) & 1u), int((i >> 2) & 1u)), half,
                             known);
                else if (fillUnknown)
                    tree.createNodeChild(out, i)->setLogOdds(CollisionMap::occupiedLogOdds);
            }
            if (depth > 0 && tree.isNodeCollapsible(out)) // OcTree::prune() keeps the root
                tree.pruneNode(out);
            else
                out->updateOccupancyChildren();
        }
    } // namespace

    CollisionMap::CollisionMap(const octomap::OcTree &source, UnknownPolicy unknown,
                               const std::vector<VoxelChange> &overrides)
        : unknown_(unknown)
    {
        if (source.getRoot() == nullptr)
            throw Error("map", "voxels", "expected a map with at least one known voxel");

        auto tree = std::make_shared<ClassifiedTree>(source.getResolution());
        tree->setOccupancyThres(0.5);
        tree->setClampingThresMin(octomap::probability(freeLogOdds));
        tree->setClampingThresMax(octomap::probability(occupiedLogOdds));
        tree->setProbHit(source.getProbHit());
        tree->setProbMiss(source.getProbMiss());
        KnownLeaves known;
        const int keys = 1 << source.getTreeDepth();
        classify(source, source.getRoot(), *tree, tree->makeRoot(), source.getOccupancyThresLog(),
                 unknown == UnknownPolicy::Occupied, 0, Eigen::Array3i::Zero(), keys, known);
        // The bounds of the source's leaves, as OcTree::getMetricMin/Max give them: key k starts at (k - 2^15) res.
        const double res = source.getResolution();
        const Eigen::Array3d offset = Eigen::Array3d::Constant(double(keys / 2));
        sourceBounds_ = Eigen::AlignedBox3d(((known.lo.cast<double>() - offset) * res).matrix(),
                                            ((known.hi.cast<double>() - offset) * res).matrix());
        overrides_ = sorted(overrides);
        for (const auto &[packed, occupied] : overrides_)
            // Not lazy: the voxel's ancestors are updated on the way, instead of a pass over the whole tree after.
            tree->setNodeValue(unpackKey(packed), occupied ? occupiedLogOdds : freeLogOdds, false);
        writable_ = std::move(tree);
        tree_ = writable_;
        setBounds();
    }

    CollisionMap::Overrides CollisionMap::sorted(const std::vector<VoxelChange> &overrides)
    {
        Overrides out;
        out.reserve(overrides.size());
        for (const VoxelChange &c : overrides)
            out.emplace_back(packKey(c.key), c.occupied);
        // The last override of a voxel holds, as when they are set one after the other.
        std::stable_sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
        Overrides last;
        last.reserve(out.size());
        for (const auto &o : out)
        {
            if (!last.empty() && last.back().first == o.first)
                last.back() = o;
            else
                last.push_back(o);
        }
        return last;
    }

    void CollisionMap::setBounds()
    {
        bounds_ = sourceBounds_;
        const double res = writable_->getResolution();
        for (const auto &o : overrides_)
            extendByVoxel(bounds_, unpackKey(o.first), res);
    }

    bool CollisionMap::sourceObstacle(const octomap::OcTree &source, const octomap::OcTreeKey &key) const
    {
        const Node *node = source.search(key);
        return node == nullptr ? unknown_ == UnknownPolicy::Occupied
                               : node->getLogOdds() > source.getOccupancyThresLog();
    }

    std::vector<VoxelChange> CollisionMap::update(const octomap::OcTree &source, const MapChanges &changes,
                                                  const std::vector<VoxelChange> &overrides)
    {
        if (source.getResolution() != writable_->getResolution())
            throw std::invalid_argument("CollisionMap::update: the source's resolution is not the map's");
        std::vector<VoxelChange> out;
        auto set = [&](const octomap::OcTreeKey &key, bool occupied)
        {
            writable_->setNodeValue(key, occupied ? occupiedLogOdds : freeLogOdds, false);
            out.push_back({key, occupied});
        };
        auto overridden = [](const Overrides &o, std::uint64_t packed)
        {
            const auto it = std::lower_bound(o.begin(), o.end(), std::make_pair(packed, false));
            return it != o.end() && it->first == packed ? &*it : nullptr;
        };
        const float threshold = source.getOccupancyThresLog();
        const bool unknownIsObstacle = unknown_ == UnknownPolicy::Occupied;
        const double res = writable_->getResolution();
        // The source's changes, where no override (of before this update) hides them: each change starts from
        // where the one before it (or the map as classified) left the voxel.
        for (const MapChange &c : changes)
        {
            if (!c.wasKnown)
                extendByVoxel(sourceBounds_, c.key, res);
            if (overridden(overrides_, packKey(c.key)))
                continue;
            const bool before = c.wasKnown ? c.before > threshold : unknownIsObstacle;
            const bool after = c.after > threshold;
            if (before != after)
                set(c.key, after);
        }
        // Overrides that end give their voxels back to the source; new ones take theirs.
        const Overrides next = sorted(overrides);
        for (const auto &[packed, occupied] : overrides_)
            if (!overridden(next, packed))
            {
                const octomap::OcTreeKey key = unpackKey(packed);
                if (sourceObstacle(source, key) != occupied)
                    set(key, !occupied);
            }
        for (const auto &[packed, occupied] : next)
        {
            const octomap::OcTreeKey key = unpackKey(packed);
            const auto *old = overridden(overrides_, packed);
            if ((old ? old->second : sourceObstacle(source, key)) != occupied)
                set(key, occupied);
        }
        overrides_ = next;
        setBounds();
        return out;
    }

    bool CollisionMap::isObstacle(const Eigen::Vector3d &p) const
    {
        const Node *node = tree_->search(p.x(), p.y(), p.z());
        if (node == nullptr)
            return unknown_ == UnknownPolicy::Occupied;
        return node->getLogOdds() > 0.0f;
    }
} // namespace arcnav
