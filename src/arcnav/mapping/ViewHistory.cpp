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

#include "arcnav/mapping/ViewHistory.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "arcnav/common/Error.h"

namespace arcnav
{
    namespace
    {
        /** Clips [low, high] to the z where alpha + beta z >= 0. */
        void clip(double alpha, double beta, double &low, double &high)
        {
            if (beta > 0.0)
                low = std::max(low, -alpha / beta);
            else if (beta < 0.0)
                high = std::min(high, -alpha / beta);
            else if (alpha < 0.0)
                high = -std::numeric_limits<double>::infinity();
        }
    } // namespace

    ViewHistory::ViewHistory(double resolution) : resolution_(resolution)
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw Error("view history", "resolution", "expected a positive resolution in metres",
                        std::to_string(resolution));
    }

    std::int64_t ViewHistory::columnIndex(double coordinate) const
    {
        return std::int64_t(std::floor(coordinate / resolution_));
    }

    std::uint64_t ViewHistory::key(std::int64_t i, std::int64_t j)
    {
        return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint64_t(std::uint32_t(j));
    }

    void ViewHistory::addView(const Intrinsics &K, int width, int height, const Eigen::Isometry3d &T_world_sensor,
                              double range)
    {
        if (width <= 0 || height <= 0 || !(K.fx > 0.0) || !(K.fy > 0.0))
            throw Error("view history", "intrinsics", "expected a positive image size and focal lengths");
        if (!(range > 0.0) || !std::isfinite(range))
            throw Error("view history", "range", "expected a positive, finite range in metres", std::to_string(range));
        // The frustum through the outermost pixel centres, to depth range.
        const double xl = -K.cx / K.fx, xr = (width - 1 - K.cx) / K.fx;
        const double yl = -K.cy / K.fy, yr = (height - 1 - K.cy) / K.fy;
        const Eigen::Matrix3d R = T_world_sensor.linear();
        const Eigen::Vector3d t = T_world_sensor.translation();
        Eigen::AlignedBox2d footprint(t.head<2>());
        for (const double x : {xl, xr})
            for (const double y : {yl, yr})
                footprint.extend((T_world_sensor * (Eigen::Vector3d(x, y, 1.0) * range)).head<2>());
        // Along a column's vertical line p(z) = c + z e_z the optical-frame point is a + z b.
        const Eigen::Vector3d b = R.transpose() * Eigen::Vector3d::UnitZ();
        const std::int64_t i0 = columnIndex(footprint.min().x()), i1 = columnIndex(footprint.max().x());
        const std::int64_t j0 = columnIndex(footprint.min().y()), j1 = columnIndex(footprint.max().y());
        for (std::int64_t i = i0; i <= i1; ++i)
            for (std::int64_t j = j0; j <= j1; ++j)
            {
                const Eigen::Vector3d c((i + 0.5) * resolution_, (j + 0.5) * resolution_, 0.0);
                const Eigen::Vector3d a = R.transpose() * (c - t);
                double low = -std::numeric_limits<double>::infinity(), high = -low;
                clip(a.z(), b.z(), low, high);                           // in front of the camera
                clip(range - a.z(), -b.z(), low, high);                  // within range
                clip(a.x() - xl * a.z(), b.x() - xl * b.z(), low, high); // right of the left edge
                clip(xr * a.z() - a.x(), xr * b.z() - b.x(), low, high); // left of the right edge
                clip(a.y() - yl * a.z(), b.y() - yl * b.z(), low, high); // below the top edge
                clip(yr * a.z() - a.y(), yr * b.z() - b.y(), low, high); // above the bottom edge
                if (!(low <= high) || !std::isfinite(low) || !std::isfinite(high))
                    continue;
                const auto [it, added] = columns_.try_emplace(key(i, j), Extent{float(low), float(high)});
                if (!added)
                {
                    it->second.low = std::min(it->second.low, float(low));
                    it->second.high = std::max(it->second.high, float(high));
                }
            }
    }

    bool ViewHistory::inView(const Eigen::Vector3d &p) const
    {
        const auto it = columns_.find(key(columnIndex(p.x()), columnIndex(p.y())));
        return it != columns_.end() && it->second.low <= p.z() && p.z() <= it->second.high;
    }

    std::vector<octomap::OcTreeKey> ViewHistory::hiddenUnknown(const octomap::OcTree &tree, double zMin,
                                                               double zMax) const
    {
        if (std::abs(tree.getResolution() - resolution_) > 1e-9)
            throw Error("view history", "resolution",
                        "expected the map's resolution " + std::to_string(resolution_) + " m",
                        std::to_string(tree.getResolution()));
        std::vector<octomap::OcTreeKey> hidden;
        for (const auto &[k, extent] : columns_)
        {
            const double x = (std::int32_t(std::uint32_t(k >> 32)) + 0.5) * resolution_;
            const double y = (std::int32_t(std::uint32_t(k & 0xffffffffu)) + 0.5) * resolution_;
            const double low = std::max(double(extent.low), zMin), high = std::min(double(extent.high), zMax);
            for (double level = std::ceil(low / resolution_ - 0.5); (level + 0.5) * resolution_ <= high; ++level)
            {
                octomap::OcTreeKey voxel;
                if (tree.coordToKeyChecked(x, y, (level + 0.5) * resolution_, voxel) && tree.search(voxel) == nullptr)
                    hidden.push_back(voxel);
            }
        }
        return hidden;
    }
} // namespace arcnav
