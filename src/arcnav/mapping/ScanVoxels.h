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

// The distinct voxels one scan updates and their update of the octree: Mapper's inner loop (ray casting into a
// scratch grid, then one pass over the tree in key order).

#ifndef ARCNAV_MAPPING_SCAN_VOXELS_
#define ARCNAV_MAPPING_SCAN_VOXELS_

#include <cstddef>
#include <cstdint>
#include <vector>

#include <octomap/OcTree.h>

#include "arcnav/mapping/MapChange.h"

namespace arcnav
{
    /** \brief The Morton code of (x, y, z), each of \e bits bits: bit 3 b + a of the code is bit b of coordinate a,
        so that at every level the three bits are octomap's child index (computeChildIdx) and sorted codes are the
        octree's depth-first order. */
    std::uint64_t mortonCode(std::uint32_t x, std::uint32_t y, std::uint32_t z, unsigned int bits = 16);

    /** \brief A set of packed keys (any 64-bit values but ~0): open addressing with linear probing, no erase. */
    class PackedKeySet
    {
    public:
        /** \brief An empty set with room for about \e expected values before it grows. */
        explicit PackedKeySet(std::size_t expected = 1024);

        /** \brief Adds \e value; false if it was there already. */
        bool insert(std::uint64_t value)
        {
            if (2 * (size_ + 1) > slots_.size())
                grow();
            return insertInto(slots_, value);
        }

        /** \brief Whether \e value is in the set. */
        bool contains(std::uint64_t value) const;

        /** \brief Removes every value, keeping the memory. */
        void clear();

        std::size_t size() const
        {
            return size_;
        }

        /** \brief Calls \e f with each value, in no particular order. */
        template <typename F>
        void forEach(F &&f) const
        {
            for (const std::uint64_t v : slots_)
                if (v != empty)
                    f(v);
        }

    private:
        static constexpr std::uint64_t empty = ~std::uint64_t(0);

        static std::size_t slot(std::uint64_t value, std::size_t mask)
        {
            return std::size_t((value * 0x9E3779B97F4A7C15ull) >> 20) & mask;
        }

        bool insertInto(std::vector<std::uint64_t> &slots, std::uint64_t value)
        {
            const std::size_t mask = slots.size() - 1;
            for (std::size_t i = slot(value, mask);; i = (i + 1) & mask)
            {
                if (slots[i] == value)
                    return false;
                if (slots[i] == empty)
                {
                    slots[i] = value;
                    ++size_;
                    return true;
                }
            }
        }

        void grow();

        std::vector<std::uint64_t> slots_;
        std::size_t size_{0};
    };

    /** \brief The distinct voxels of one scan, each marked free, occupied or both (occupied wins), and their update
        of the tree. Within a box of at most 2^27 voxels (plus a margin) the marks are bytes of a scratch grid of 8^3
        bricks, each brick in Morton order, so that the grid read brick by brick (bricks in Morton order) gives the
        voxels in the tree's key order; beyond that, hash sets of packed keys. Reused from scan to scan. */
    class ScanVoxels
    {
    public:
        /** \brief Starts a scan whose beams start and end in the key box [lo, hi] of \e tree. */
        void reset(const octomap::OcTree &tree, const octomap::OcTreeKey &lo, const octomap::OcTreeKey &hi);

        /** \brief The voxels the beam from \e origin to \e end traverses, without its end voxel, are free: those of
            OcTree::computeRayKeys(), by the same floating-point steps. Nothing if either point is outside the
            addressable cube or both are in one voxel. In the grid the beams are traced in batches, two at a time. */
        void castFree(const octomap::point3d &origin, const octomap::point3d &end);

        /** \brief \e key (inside the box) is free. */
        void markFree(const octomap::OcTreeKey &key);

        /** \brief \e key (inside the box) is occupied. */
        void markOccupied(const octomap::OcTreeKey &key);

        /** \brief Updates \e tree: a miss for each voxel marked free only, a hit for each one marked occupied, once
            each, as OcTree::updateNode(key, occupied, lazy = true) would (saturated voxels, also pruned ones, are left
            alone; pruned nodes are expanded; new nodes created), in one descent in key order; the inner nodes on the
            updated paths get the maximum of their children (the rest of the tree is not visited). Counts the
            voxels into \e freeVoxels and \e occupiedVoxels, and appends to \e changes (unless null) the voxels whose
            class changed. */
        void apply(octomap::OcTree &tree, std::size_t &freeVoxels, std::size_t &occupiedVoxels,
                   MapChanges *changes = nullptr);

    private:
        std::size_t cell(std::uint64_t relative) const
        {
            return std::size_t(offset_[0][relative & 0xffff]) + offset_[1][(relative >> 16) & 0xffff] +
                   offset_[2][relative >> 32];
        }
        std::uint64_t relativeKey(const octomap::OcTreeKey &k) const
        {
            return std::uint64_t(k[0] - lo_[0]) | (std::uint64_t(k[1] - lo_[1]) << 16) |
                   (std::uint64_t(k[2] - lo_[2]) << 32);
        }
        void sortedCodes();
        void traceRays();

        /** A beam's DDA state after its first voxel: octomap's tMax and tDelta, its length, and the grid-relative
            packed keys of the current and the end voxel with the key step along each axis. */
        struct Ray
        {
            double t[3], delta[3], length;
            std::uint64_t at, stop, step[3];
        };

        const octomap::OcTree *tree_{nullptr};
        bool dense_{false};
        octomap::OcTreeKey lo_;                // the grid's corner, a multiple of 8 on each axis
        std::size_t bricks_[3]{0, 0, 0};       // bricks along x, y, z
        std::vector<std::uint32_t> offset_[3]; // per axis: key - lo -> its part of the cell index
        std::vector<std::uint8_t> cells_;      // 512 a brick: bit 0 free, bit 1 occupied
        PackedKeySet free_, occupied_;         // beyond the grid's size
        std::vector<std::uint64_t> codes_;     // the updates in key order: Morton code << 1 | occupied
        std::vector<std::uint64_t> bricksInOrder_;
        std::vector<Ray> rays_; // set up, not yet traced
    };
} // namespace arcnav

#endif
