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

#include "arcnav/smoother/DistanceGrid2D.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace arcnav::smoother
{

    namespace
    {
        constexpr double INF = std::numeric_limits<double>::infinity();

        /** Felzenszwalb & Huttenlocher (2012): d[q] = min_p (q - p)^2 + f[p], f given, in place; n >= 1. */
        void squaredDistance1D(std::vector<double> &f, std::vector<double> &d, std::vector<int> &v,
                               std::vector<double> &z)
        {
            const int n = static_cast<int>(f.size());
            int k = 0;
            v[0] = -1;
            for (int q = 0; q < n; ++q) // the first finite sample starts the lower envelope
                if (f[q] < INF)
                {
                    v[0] = q;
                    break;
                }
            if (v[0] < 0)
            {
                std::fill(d.begin(), d.end(), INF);
                return;
            }
            z[0] = -INF;
            z[1] = INF;
            for (int q = v[0] + 1; q < n; ++q)
            {
                if (!(f[q] < INF))
                    continue;
                double s = 0.0;
                while (true) // z[0] = -inf ends the loop at k = 0 at the latest
                {
                    const int p = v[k];
                    s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * (q - p));
                    if (s > z[k])
                        break;
                    --k;
                }
                ++k;
                v[k] = q;
                z[k] = s;
                z[k + 1] = INF;
            }
            k = 0;
            for (int q = 0; q < n; ++q)
            {
                while (z[k + 1] < q)
                    ++k;
                const double dq = q - v[k];
                d[q] = dq * dq + f[v[k]];
            }
        }
    } // namespace

    DistanceGrid2D::DistanceGrid2D(const Eigen::Vector2d &origin, double resolution, int width, int height,
                                   const std::vector<bool> &occupied, double offset)
        : origin_(origin), resolution_(resolution), width_(width), height_(height), offset_(offset)
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw std::invalid_argument("DistanceGrid2D: resolution must be a finite number > 0 [m], got " +
                                        std::to_string(resolution));
        if (width <= 0 || height <= 0)
            throw std::invalid_argument("DistanceGrid2D: width and height must be > 0, got " + std::to_string(width) +
                                        " x " + std::to_string(height));
        if (occupied.size() != static_cast<std::size_t>(width) * height)
            throw std::invalid_argument(
                "DistanceGrid2D: occupied must have width * height = " + std::to_string(std::size_t(width) * height) +
                " entries, got " + std::to_string(occupied.size()));
        if (!origin.allFinite() || !std::isfinite(offset))
            throw std::invalid_argument("DistanceGrid2D: origin and offset must be finite");
        const std::size_t n = occupied.size();
        std::vector<double> sq(n);
        for (std::size_t i = 0; i < n; ++i)
            sq[i] = occupied[i] ? 0.0 : INF;
        const int longest = std::max(width, height);
        std::vector<double> f(longest), d(longest), z(longest + 1);
        std::vector<int> v(longest);
        // Columns, then rows (the squared distance separates).
        f.resize(height);
        d.resize(height);
        for (int x = 0; x < width; ++x)
        {
            for (int y = 0; y < height; ++y)
                f[y] = sq[std::size_t(y) * width + x];
            squaredDistance1D(f, d, v, z);
            for (int y = 0; y < height; ++y)
                sq[std::size_t(y) * width + x] = d[y];
        }
        f.resize(width);
        d.resize(width);
        for (int y = 0; y < height; ++y)
        {
            std::copy(sq.begin() + std::size_t(y) * width, sq.begin() + std::size_t(y + 1) * width, f.begin());
            squaredDistance1D(f, d, v, z);
            std::copy(d.begin(), d.end(), sq.begin() + std::size_t(y) * width);
        }
        distance_.resize(n);
        for (std::size_t i = 0; i < n; ++i)
            distance_[i] = std::sqrt(sq[i]) * resolution;
    }

    double DistanceGrid2D::sample(int x, int y) const
    {
        // Outside the grid: the border value plus the distance to the border (a lower bound would be 0; this keeps
        // the field continuous and pointing away from the grid's obstacles).
        const int cx = std::clamp(x, 0, width_ - 1), cy = std::clamp(y, 0, height_ - 1);
        const double out = std::hypot(double(x - cx), double(y - cy)) * resolution_;
        return distance_[std::size_t(cy) * width_ + cx] + out;
    }

    double DistanceGrid2D::distance(const Eigen::Vector2d &p, Eigen::Vector2d *gradient) const
    {
        // Bilinear between the four cell centres around p.
        const double gx = (p.x() - origin_.x()) / resolution_ - 0.5, gy = (p.y() - origin_.y()) / resolution_ - 0.5;
        const double fx = std::floor(gx), fy = std::floor(gy);
        const int x0 = static_cast<int>(fx), y0 = static_cast<int>(fy);
        const double tx = gx - fx, ty = gy - fy;
        const double d00 = sample(x0, y0), d10 = sample(x0 + 1, y0), d01 = sample(x0, y0 + 1),
                     d11 = sample(x0 + 1, y0 + 1);
        if (!std::isfinite(d00 + d10 + d01 + d11))
        {
            if (gradient)
                gradient->setZero();
            return INF;
        }
        if (gradient)
            *gradient = Eigen::Vector2d(((d10 - d00) * (1 - ty) + (d11 - d01) * ty) / resolution_,
                                        ((d01 - d00) * (1 - tx) + (d11 - d10) * tx) / resolution_);
        return (d00 * (1 - tx) + d10 * tx) * (1 - ty) + (d01 * (1 - tx) + d11 * tx) * ty - offset_;
    }

    DistanceFunction DistanceGrid2D::function() const
    {
        return [this](const Eigen::Vector3d &p, Eigen::Vector3d *g)
        {
            Eigen::Vector2d g2;
            const double d = distance(p.head<2>(), g ? &g2 : nullptr);
            if (g)
                *g = Eigen::Vector3d(g2.x(), g2.y(), 0.0);
            return d;
        };
    }

} // namespace arcnav::smoother
