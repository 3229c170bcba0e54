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

/* Authors: ARC Nav authors */

#include "arcnav/mapping/HiddenSpace.h"

#include <bitset>
#include <cmath>
#include <string>

#include "arcnav/common/Error.h"

namespace arcnav
{
    HiddenSpace::HiddenSpace(double resolution, double zMin, double zMax) : resolution_(resolution)
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw Error("hidden space", "resolution", "expected a positive resolution in metres",
                        std::to_string(resolution));
        if (!std::isfinite(zMin) || !std::isfinite(zMax) || !(zMin <= zMax))
            throw Error("hidden space", "band", "expected a finite band with zMin <= zMax",
                        std::to_string(zMin) + ", " + std::to_string(zMax));
        firstLayer_ = std::int64_t(std::ceil(zMin / resolution - 0.5));
        layers_ = int(std::floor(zMax / resolution - 0.5) - firstLayer_ + 1);
        if (layers_ < 1 || layers_ > 64)
            throw Error("hidden space", "band", "expected 1 to 64 voxel layers",
                        std::to_string(layers_) + " layers of " + std::to_string(resolution) + " m");
    }

    std::int64_t HiddenSpace::index(double coordinate) const
    {
        return std::int64_t(std::floor(coordinate / resolution_));
    }

    std::uint64_t HiddenSpace::key(std::int64_t i, std::int64_t j)
    {
        return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint64_t(std::uint32_t(j));
    }

    void HiddenSpace::addView(const DepthImage &depth, const Intrinsics &K, const Eigen::Isometry3d &T_world_sensor,
                              double range)
    {
        const int width = depth.width, height = depth.height;
        if (width <= 0 || height <= 0 || depth.metres.size() != std::size_t(width) * height || !(K.fx > 0.0) ||
            !(K.fy > 0.0))
            throw Error("hidden space", "image",
                        "expected a depth image with width * height values and positive "
                        "focal lengths");
        if (!(range > 0.0) || !std::isfinite(range))
            throw Error("hidden space", "range", "expected a positive, finite range in metres", std::to_string(range));
        // The columns under the frustum through the image's corners, to depth range.
        const Eigen::Vector3d t = T_world_sensor.translation();
        Eigen::AlignedBox2d footprint(t.head<2>());
        for (const double u : {0.0, double(width - 1)})
            for (const double v : {0.0, double(height - 1)})
                footprint.extend(
                    (T_world_sensor * (Eigen::Vector3d((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0) * range)).head<2>());
        const Eigen::Matrix3d Rt = T_world_sensor.linear().transpose();
        // A voxel is behind the return of its pixel when nearer than it by more than the voxel's diagonal.
        const double tolerance = std::sqrt(3.0) * resolution_;
        for (std::int64_t i = index(footprint.min().x()); i <= index(footprint.max().x()); ++i)
            for (std::int64_t j = index(footprint.min().y()); j <= index(footprint.max().y()); ++j)
            {
                std::uint64_t bits = 0;
                for (int k = 0; k < layers_; ++k)
                {
                    const Eigen::Vector3d c((i + 0.5) * resolution_, (j + 0.5) * resolution_,
                                            (firstLayer_ + k + 0.5) * resolution_);
                    const Eigen::Vector3d q = Rt * (c - t);
                    if (!(q.z() > 0.0) || q.z() > range)
                        continue;
                    const long u = std::lround(K.fx * q.x() / q.z() + K.cx),
                               v = std::lround(K.fy * q.y() / q.z() + K.cy);
                    if (u < 0 || v < 0 || u >= width || v >= height)
                        continue;
                    const float d = depth.at(int(u), int(v));
                    if (std::isfinite(d) && d > 0.0f && d < q.z() - tolerance)
                        bits |= std::uint64_t(1) << k;
                }
                if (bits != 0)
                    columns_[key(i, j)] |= bits;
            }
    }

    bool HiddenSpace::hidden(const Eigen::Vector3d &p) const
    {
        const std::int64_t k = index(p.z()) - firstLayer_;
        if (k < 0 || k >= layers_)
            return false;
        const auto it = columns_.find(key(index(p.x()), index(p.y())));
        return it != columns_.end() && (it->second >> k & 1u) != 0;
    }

    namespace
    {
        void checkResolution(const octomap::OcTree &tree, double resolution)
        {
            if (std::abs(tree.getResolution() - resolution) > 1e-9)
                throw Error("hidden space", "resolution",
                            "expected the map's resolution " + std::to_string(resolution) + " m",
                            std::to_string(tree.getResolution()));
        }

        bool knownFree(const octomap::OcTree &tree, const octomap::OcTreeKey &key)
        {
            const octomap::OcTreeNode *n = tree.search(key);
            return n != nullptr && !tree.isNodeOccupied(n);
        }
    } // namespace

    std::vector<octomap::OcTreeKey> HiddenSpace::hiddenUnknown(const octomap::OcTree &tree, bool standingOnly) const
    {
        checkResolution(tree, resolution_);
        std::vector<octomap::OcTreeKey> out;
        for (const auto &[column, bits] : columns_)
        {
            const double x = (std::int32_t(std::uint32_t(column >> 32)) + 0.5) * resolution_;
            const double y = (std::int32_t(std::uint32_t(column & 0xffffffffu)) + 0.5) * resolution_;
            // Bottom up: with standingOnly, the column's first known free voxel ends what can stand.
            for (int k = 0; k < layers_ && bits >> k != 0; ++k)
            {
                octomap::OcTreeKey voxel;
                if (!tree.coordToKeyChecked(x, y, (firstLayer_ + k + 0.5) * resolution_, voxel))
                    continue;
                const bool isHidden = (bits >> k & 1u) != 0;
                if (!isHidden && !standingOnly)
                    continue;
                const octomap::OcTreeNode *n = tree.search(voxel);
                if (n == nullptr && isHidden)
                    out.push_back(voxel);
                else if (standingOnly && n != nullptr && !tree.isNodeOccupied(n))
                    break;
            }
        }
        return out;
    }

    bool HiddenSpace::hiddenUnknown(const octomap::OcTree &tree, const Eigen::Vector3d &p, bool standingOnly) const
    {
        checkResolution(tree, resolution_);
        octomap::OcTreeKey voxel;
        if (!hidden(p) || !tree.coordToKeyChecked(p.x(), p.y(), p.z(), voxel) || tree.search(voxel) != nullptr)
            return false;
        if (!standingOnly)
            return true;
        const std::int64_t k = index(p.z()) - firstLayer_;
        for (std::int64_t below = 0; below < k; ++below)
        {
            octomap::OcTreeKey under;
            if (tree.coordToKeyChecked(p.x(), p.y(), (firstLayer_ + below + 0.5) * resolution_, under) &&
                knownFree(tree, under))
                return false;
        }
        return true;
    }

    std::size_t HiddenSpace::count() const
    {
        std::size_t n = 0;
        for (const auto &[column, bits] : columns_)
            n += std::bitset<64>(bits).count();
        return n;
    }
} // namespace arcnav
