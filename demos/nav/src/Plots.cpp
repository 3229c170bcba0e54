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

#include "Plots.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            Eigen::Vector2d TopView::pixel(const Eigen::Vector2d &p_world) const
            {
                const double cx = (p_world.x() - slice.origin.x()) / slice.resolution;
                const double cy = (p_world.y() - slice.origin.y()) / slice.resolution;
                return {cx * scale, (slice.height - cy) * scale};
            }

            void TopView::polyline(const std::vector<Eigen::Vector2d> &path, std::uint8_t r, std::uint8_t g,
                                   std::uint8_t b, int thickness)
            {
                for (std::size_t i = 1; i < path.size(); ++i)
                {
                    const Eigen::Vector2d a = pixel(path[i - 1]), c = pixel(path[i]);
                    image.line(a.x(), a.y(), c.x(), c.y(), r, g, b, thickness);
                }
            }

            TopView makeTopView(const Slice &slice, int scale)
            {
                return TopView{renderSlice(slice, scale), slice, scale};
            }

            RgbImage errorPlot(const std::vector<std::pair<double, double>> &ekfError,
                               const std::vector<std::pair<double, double>> &odometryError, PlotAxes *axes)
            {
                const int w = 800, h = 400, margin = 30;
                RgbImage image(w, h, 255, 255, 255);
                double tMin = 1e300, tMax = -1e300, eMax = 0.1;
                for (const auto *series : {&ekfError, &odometryError})
                    for (const auto &p : *series)
                    {
                        tMin = std::min(tMin, p.first);
                        tMax = std::max(tMax, p.first);
                        eMax = std::max(eMax, p.second);
                    }
                if (!(tMax > tMin))
                    return image;
                eMax = std::ceil(eMax * 10.0) / 10.0;
                auto X = [&](double t) { return margin + (w - 2 * margin) * (t - tMin) / (tMax - tMin); };
                auto Y = [&](double e) { return h - margin - (h - 2 * margin) * e / eMax; };
                // Grid every 0.1 m (every 1 m when the error is large) and every 10 s.
                const double step = eMax > 2.0 ? 1.0 : 0.1;
                if (axes)
                    *axes = {tMin, tMax, eMax, step, 10.0};
                for (double e = 0.0; e <= eMax + 1e-9; e += step)
                    image.line(margin, Y(e), w - margin, Y(e), 225, 225, 225);
                for (double t = std::ceil(tMin / 10.0) * 10.0; t <= tMax; t += 10.0)
                    image.line(X(t), margin, X(t), h - margin, 225, 225, 225);
                image.line(margin, h - margin, w - margin, h - margin, 0, 0, 0);
                image.line(margin, margin, margin, h - margin, 0, 0, 0);
                auto draw =
                    [&](const std::vector<std::pair<double, double>> &s, std::uint8_t r, std::uint8_t g, std::uint8_t b)
                {
                    for (std::size_t i = 1; i < s.size(); ++i)
                        image.line(X(s[i - 1].first), Y(s[i - 1].second), X(s[i].first), Y(s[i].second), r, g, b, 2);
                };
                draw(odometryError, 220, 40, 40);
                draw(ekfError, 30, 80, 220);
                return image;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
