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

#include "arcnav/mapping/ScanVoxels.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "arcnav/mapping/RayCast.h"

namespace arcnav
{
    std::uint64_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z, unsigned int bits)
    {
        // Spreads the bits of v three apart (bit b to bit 3 b), for up to 21 bits.
        auto spread = [](std::uint64_t v)
        {
            v &= 0x1fffff;
            v = (v | v << 32) & 0x1f00000000ffffull;
            v = (v | v << 16) & 0x1f0000ff0000ffull;
            v = (v | v << 8) & 0x100f00f00f00f00full;
            v = (v | v << 4) & 0x10c30c30c30c30c3ull;
            v = (v | v << 2) & 0x1249249249249249ull;
            return v;
        };
        const std::uint32_t mask = bits >= 32 ? ~0u : (1u << bits) - 1u;
        return spread(x & mask) | (spread(y & mask) << 1) | (spread(z & mask) << 2);
    }

    PackedKeySet::PackedKeySet(std::size_t expected)
    {
        std::size_t n = 16;
        while (n < 2 * expected)
            n *= 2;
        slots_.assign(n, empty);
    }

    bool PackedKeySet::contains(std::uint64_t value) const
    {
        const std::size_t mask = slots_.size() - 1;
        for (std::size_t i = slot(value, mask);; i = (i + 1) & mask)
        {
            if (slots_[i] == value)
                return true;
            if (slots_[i] == empty)
                return false;
        }
    }

    void PackedKeySet::clear()
    {
        std::fill(slots_.begin(), slots_.end(), empty);
        size_ = 0;
    }

    void PackedKeySet::grow()
    {
        std::vector<std::uint64_t> bigger(2 * slots_.size(), empty);
        size_ = 0;
        for (const std::uint64_t v : slots_)
            if (v != empty)
                insertInto(bigger, v);
        slots_.swap(bigger);
    }

    namespace
    {
        // The dense grid's limit (bytes), as the scratch grid before it: 128 MiB.
        constexpr std::size_t maxCells = std::size_t(1) << 27;

        // Bits of a value 0-7 at positions a, a + 3 and a + 6: axis a's part of a cell's place in its brick.
        std::uint32_t inBrick(unsigned int v, unsigned int a)
        {
            return ((v & 1u) << a) | (((v >> 1) & 1u) << (3 + a)) | (((v >> 2) & 1u) << (6 + a));
        }
    } // namespace

    void ScanVoxels::reset(const octomap::OcTree &tree, const octomap::OcTreeKey &lo, const octomap::OcTreeKey &hi)
    {
        tree_ = &tree;
        // One voxel of margin: near a voxel border, rounding can make the DDA step one voxel past the end key
        // before its length test stops it.
        std::size_t cells = 512;
        octomap::OcTreeKey top;
        for (int a = 0; a < 3; ++a)
        {
            lo_[a] = std::uint16_t((lo[a] > 0 ? lo[a] - 1 : 0) & ~7u);
            top[a] = std::uint16_t(hi[a] < 0xffff ? hi[a] + 1 : 0xffff);
            bricks_[a] = std::size_t((top[a] >> 3) - (lo_[a] >> 3)) + 1;
            cells *= bricks_[a];
        }
        // At the addressable cube's faces (3.2 km out at 5 cm) the margin does not fit: hash sets there.
        bool inside = true;
        for (int a = 0; a < 3; ++a)
            inside = inside && lo[a] > 0 && hi[a] < 0xffff;
        dense_ = inside && cells <= maxCells;
        codes_.clear();
        rays_.clear();
        if (!dense_)
        {
            free_.clear();
            occupied_.clear();
            return;
        }
        const std::size_t stride[3] = {bricks_[1] * bricks_[2] * 512, bricks_[2] * 512, 512};
        for (int a = 0; a < 3; ++a)
        {
            offset_[a].resize(bricks_[a] * 8);
            for (std::size_t i = 0; i < offset_[a].size(); ++i)
                offset_[a][i] = std::uint32_t((i >> 3) * stride[a] + inBrick(unsigned(i & 7), unsigned(a)));
        }
        cells_.assign(cells, 0);
    }

    void ScanVoxels::castFree(const octomap::point3d &origin, const octomap::point3d &end)
    {
        if (!dense_)
        {
            castRay(*tree_, origin, end, [&](const octomap::OcTreeKey &k) { free_.insert(packKey(k)); });
            return;
        }
        octomap::OcTreeKey key, endKey;
        if (!tree_->coordToKeyChecked(origin, key) || !tree_->coordToKeyChecked(end, endKey) || key == endKey)
            return;
        Ray ray;
        ray.at = relativeKey(key);
        ray.stop = relativeKey(endKey);
        cells_[cell(ray.at)] |= 1;

        // octomap's set-up (computeRayKeys), operation for operation.
        octomap::point3d direction = end - origin;
        const float length = float(direction.norm());
        direction /= length;
        ray.length = length;
        const double resolution = tree_->getResolution();
        for (unsigned int i = 0; i < 3; ++i)
        {
            const int s = direction(i) > 0.0 ? 1 : direction(i) < 0.0 ? -1 : 0;
            ray.step[i] = std::uint64_t(std::int64_t(s) * (std::int64_t(1) << (16 * i)));
            if (s != 0)
            {
                double border = tree_->keyToCoord(key[i]);
                border += float(s * resolution * 0.5);
                ray.t[i] = (border - origin(i)) / direction(i);
                ray.delta[i] = resolution / std::fabs(direction(i));
            }
            else
            {
                ray.t[i] = std::numeric_limits<double>::max();
                ray.delta[i] = std::numeric_limits<double>::max();
            }
        }
        rays_.push_back(ray);
        if (rays_.size() >= 256)
            traceRays();
    }

    void ScanVoxels::traceRays()
    {
        // octomap's stepping: x if tMax.x < tMax.y and < tMax.z, y if tMax.y <= tMax.x and < tMax.z, z otherwise;
        // stop on reaching the end voxel or when the next border lies beyond the ray's end, else the voxel is free.
        // One step is a chain of comparisons, a choice and a sum; the choice is unpredictable. With SSE2 two rays
        // step side by side in the two lanes of a register, choosing with masks (adding 0 to the axes not chosen
        // leaves them as they are), so that the two chains overlap and nothing branches on the choice.
        std::uint8_t *const cells = cells_.data();
        const std::uint32_t *const ox = offset_[0].data(), *const oy = offset_[1].data(), *const oz = offset_[2].data();
        auto mark = [&](std::uint64_t at)
        { cells[std::size_t(ox[at & 0xffff]) + oy[(at >> 16) & 0xffff] + oz[at >> 32]] |= 1; };
#if defined(__SSE2__)
        std::size_t next = 0;
        // Lane state: the keys and steps in integers, the times in registers; a lane without a ray is idle.
        std::uint64_t at[2] = {0, 0}, stop[2] = {0, 0}, step[2][4] = {{0, 0, 0, 0}, {0, 0, 0, 0}};
        bool busy[2] = {false, false};
        alignas(16) double t[3][2] = {{0, 0}, {0, 0}, {0, 0}}, d[3][2] = {{0, 0}, {0, 0}, {0, 0}}, len[2] = {0, 0};
        auto load = [&](int lane)
        {
            busy[lane] = next < rays_.size();
            if (!busy[lane])
                return;
            const Ray &r = rays_[next++];
            for (int a = 0; a < 3; ++a)
            {
                t[a][lane] = r.t[a];
                d[a][lane] = r.delta[a];
            }
            len[lane] = r.length;
            at[lane] = r.at;
            stop[lane] = r.stop;
            // Indexed by the choice's mask bits (x: 1, y: 2, z: 0).
            step[lane][0] = r.step[2];
            step[lane][1] = r.step[0];
            step[lane][2] = r.step[1];
        };
        load(0);
        load(1);
        while (busy[0] || busy[1])
        {
            __m128d T0 = _mm_load_pd(t[0]), T1 = _mm_load_pd(t[1]), T2 = _mm_load_pd(t[2]);
            const __m128d D0 = _mm_load_pd(d[0]), D1 = _mm_load_pd(d[1]), D2 = _mm_load_pd(d[2]);
            const __m128d L = _mm_load_pd(len);
            bool reload = false;
            while (!reload)
            {
                const __m128d c01 = _mm_cmplt_pd(T0, T1), c02 = _mm_cmplt_pd(T0, T2), c12 = _mm_cmplt_pd(T1, T2);
                const __m128d s0 = _mm_and_pd(c01, c02), s1 = _mm_andnot_pd(c01, c12);
                T0 = _mm_add_pd(T0, _mm_and_pd(s0, D0));
                T1 = _mm_add_pd(T1, _mm_and_pd(s1, D1));
                T2 = _mm_add_pd(T2, _mm_andnot_pd(_mm_or_pd(s0, s1), D2));
                const int m0 = _mm_movemask_pd(s0), m1 = _mm_movemask_pd(s1);
                const int past = _mm_movemask_pd(_mm_cmpgt_pd(_mm_min_pd(_mm_min_pd(T0, T1), T2), L));
                for (int lane = 0; lane < 2; ++lane)
                {
                    if (!busy[lane])
                        continue;
                    at[lane] += step[lane][((m0 >> lane) & 1) | (((m1 >> lane) & 1) << 1)];
                    if (at[lane] == stop[lane] || ((past >> lane) & 1))
                        reload = true;
                    else
                        mark(at[lane]);
                }
            }
            // A lane finished: keep the other lane's state, give the finished one the next ray.
            _mm_store_pd(t[0], T0);
            _mm_store_pd(t[1], T1);
            _mm_store_pd(t[2], T2);
            const int past = _mm_movemask_pd(_mm_cmpgt_pd(_mm_min_pd(_mm_min_pd(T0, T1), T2), L));
            for (int lane = 0; lane < 2; ++lane)
                if (busy[lane] && (at[lane] == stop[lane] || ((past >> lane) & 1)))
                    load(lane);
        }
#else
        for (const Ray &r : rays_)
        {
            double t0 = r.t[0], t1 = r.t[1], t2 = r.t[2];
            std::uint64_t at = r.at;
            while (true)
            {
                const bool s0 = t0 < t1 && t0 < t2, s1 = !(t0 < t1) && t1 < t2;
                at += s0 ? r.step[0] : s1 ? r.step[1] : r.step[2];
                t0 += s0 ? r.delta[0] : 0.0;
                t1 += s1 ? r.delta[1] : 0.0;
                t2 += (s0 || s1) ? 0.0 : r.delta[2];
                if (at == r.stop || std::min(std::min(t0, t1), t2) > r.length)
                    break;
                mark(at);
            }
        }
#endif
        rays_.clear();
    }

    void ScanVoxels::markFree(const octomap::OcTreeKey &key)
    {
        if (dense_)
            cells_[cell(relativeKey(key))] |= 1;
        else
            free_.insert(packKey(key));
    }

    void ScanVoxels::markOccupied(const octomap::OcTreeKey &key)
    {
        if (dense_)
            cells_[cell(relativeKey(key))] |= 2;
        else
            occupied_.insert(packKey(key));
    }

    void ScanVoxels::sortedCodes()
    {
        traceRays();
        codes_.clear();
        if (!dense_)
        {
            auto code = [](std::uint64_t packed, bool occupied)
            {
                return mortonCode(std::uint32_t(packed & 0xffff), std::uint32_t((packed >> 16) & 0xffff),
                                  std::uint32_t(packed >> 32))
                           << 1 |
                       std::uint64_t(occupied);
            };
            occupied_.forEach([&](std::uint64_t k) { codes_.push_back(code(k, true)); });
            free_.forEach(
                [&](std::uint64_t k)
                {
                    if (!occupied_.contains(k))
                        codes_.push_back(code(k, false));
                });
            std::sort(codes_.begin(), codes_.end());
            return;
        }
        // The bricks with a mark, by the Morton code of their (absolute) brick coordinates; a brick's cells are in
        // Morton order already, so its code << 9 | its place in the brick is the voxel's Morton code.
        bricksInOrder_.clear();
        const std::size_t count = bricks_[0] * bricks_[1] * bricks_[2];
        for (std::size_t b = 0; b < count; ++b)
        {
            const std::uint8_t *brick = cells_.data() + b * 512;
            std::uint64_t any = 0;
            for (std::size_t i = 0; i < 512; i += 8)
            {
                std::uint64_t word;
                std::memcpy(&word, brick + i, 8);
                any |= word;
            }
            if (any == 0)
                continue;
            const std::size_t bz = b % bricks_[2], by = (b / bricks_[2]) % bricks_[1],
                              bx = b / (bricks_[1] * bricks_[2]);
            const std::uint64_t morton =
                mortonCode(std::uint32_t((lo_[0] >> 3) + bx), std::uint32_t((lo_[1] >> 3) + by),
                           std::uint32_t((lo_[2] >> 3) + bz), 13);
            bricksInOrder_.push_back(morton << 24 | b); // at most 2^18 bricks
        }
        std::sort(bricksInOrder_.begin(), bricksInOrder_.end());
        for (const std::uint64_t entry : bricksInOrder_)
        {
            const std::uint64_t morton = entry >> 24;
            const std::uint8_t *brick = cells_.data() + (entry & 0xffffff) * 512;
            for (std::uint64_t i = 0; i < 512; ++i)
                if (brick[i] != 0)
                    codes_.push_back(((morton << 9 | i) << 1) | std::uint64_t(brick[i] >> 1));
        }
    }

    namespace
    {
        /** The update of a tree by sorted codes (Morton code << 1 | occupied): one depth-first descent that meets
            every node on the updated paths once, with octomap's rules for each key (OcTree::updateNode, lazy). */
        class SortedUpdate
        {
        public:
            SortedUpdate(octomap::OcTree &tree, MapChanges *changes)
                : tree_(tree), changes_(changes), depth_(tree.getTreeDepth()), hit_(tree.getProbHitLog()),
                  miss_(tree.getProbMissLog()), clampMin_(tree.getClampingThresMinLog()),
                  clampMax_(tree.getClampingThresMaxLog()), threshold_(tree.getOccupancyThresLog())
            {
            }

            void run(const std::uint64_t *first, const std::uint64_t *last)
            {
                if (first == last)
                    return;
                if (tree_.getRoot() == nullptr)
                {
                    // Creates the root and the path to the first voxel, whose leaf starts at 0 (as a new one does)
                    // and gets its update below.
                    tree_.updateNode(key(*first), 0.0f, true);
                    fresh_ = first;
                }
                descend(tree_.getRoot(), 0, first, last, false);
            }

        private:
            octomap::OcTreeKey key(std::uint64_t code) const
            {
                std::uint32_t k[3] = {0, 0, 0};
                const std::uint64_t morton = code >> 1;
                for (unsigned int b = 0; b < depth_; ++b)
                    for (unsigned int a = 0; a < 3; ++a)
                        k[a] |= std::uint32_t((morton >> (3 * b + a)) & 1u) << b;
                return octomap::OcTreeKey(std::uint16_t(k[0]), std::uint16_t(k[1]), std::uint16_t(k[2]));
            }

            float update(std::uint64_t code) const
            {
                return (code & 1) ? hit_ : miss_;
            }

            // octomap's early abort: a voxel (or the pruned node it lies in) already at the bound the update
            // pushes towards is left as it is.
            bool saturated(const octomap::OcTreeNode *node, std::uint64_t code) const
            {
                const float u = update(code), v = node->getLogOdds();
                return (u >= 0 && v >= clampMax_) || (u <= 0 && v <= clampMin_);
            }

            // node at depth d holds the voxels [first, last); created: it was made by this update.
            void descend(octomap::OcTreeNode *node, unsigned int d, const std::uint64_t *first,
                         const std::uint64_t *last, bool created)
            {
                if (d == depth_) // one voxel: the keys are distinct
                {
                    const bool known = !created && first != fresh_;
                    if (known && saturated(node, *first))
                        return;
                    const float before = node->getLogOdds();
                    tree_.updateNodeLogOdds(node, update(*first));
                    if (changes_ && (!known || classOf(before) != classOf(node->getLogOdds())))
                        changes_->push_back({key(*first), known, before, node->getLogOdds()});
                    return;
                }
                if (!created && !tree_.nodeHasChildren(node))
                {
                    // A pruned leaf: octomap's search ends here for each of these keys.
                    if (std::all_of(first, last, [&](std::uint64_t c) { return saturated(node, c); }))
                        return;
                    tree_.expandNode(node);
                }
                const unsigned int shift = 3 * (depth_ - 1 - d) + 1;
                for (const std::uint64_t *group = first; group != last;)
                {
                    const std::uint64_t prefix = *group >> shift;
                    const std::uint64_t *next =
                        (last[-1] >> shift) == prefix
                            ? last
                            : std::upper_bound(group, last, (prefix << shift) | ((std::uint64_t(1) << shift) - 1));
                    const unsigned int pos = unsigned(prefix & 7);
                    bool made = false;
                    if (!tree_.nodeChildExists(node, pos))
                    {
                        tree_.createNodeChild(node, pos);
                        made = true;
                    }
                    descend(tree_.getNodeChild(node, pos), d + 1, group, next, made);
                    group = next;
                }
                node->updateOccupancyChildren();
            }

            // Below, at or above the threshold: a change of class by either of octomap's tests (>= or >).
            int classOf(float logOdds) const
            {
                return int(logOdds >= threshold_) + int(logOdds > threshold_);
            }

            octomap::OcTree &tree_;
            MapChanges *changes_;
            const unsigned int depth_;
            const float hit_, miss_, clampMin_, clampMax_, threshold_;
            const std::uint64_t *fresh_{nullptr}; // the voxel whose leaf run() created
        };
    } // namespace

    void ScanVoxels::apply(octomap::OcTree &tree, std::size_t &freeVoxels, std::size_t &occupiedVoxels,
                           MapChanges *changes)
    {
        sortedCodes();
        for (const std::uint64_t c : codes_)
            ++((c & 1) ? occupiedVoxels : freeVoxels);
        SortedUpdate(tree, changes).run(codes_.data(), codes_.data() + codes_.size());
    }
} // namespace arcnav
