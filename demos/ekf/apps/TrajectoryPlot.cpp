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

#include "TrajectoryPlot.h"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            struct Panel
            {
                double x0, y0, width, height;  // pixels
                double xMin, xMax, yMin, yMax; // data
                double px(double x) const
                {
                    return x0 + (x - xMin) / (xMax - xMin) * width;
                }
                double py(double y) const
                {
                    return y0 + height - (y - yMin) / (yMax - yMin) * height;
                }
            };

            void frame(cairo_t *cr, const Panel &p, const char *title, const char *xLabel, const char *yLabel)
            {
                cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
                cairo_set_line_width(cr, 1.0);
                cairo_rectangle(cr, p.x0, p.y0, p.width, p.height);
                cairo_stroke(cr);
                cairo_set_font_size(cr, 15.0);
                cairo_move_to(cr, p.x0, p.y0 - 10);
                cairo_show_text(cr, title);
                cairo_set_font_size(cr, 12.0);
                char buffer[64];
                std::snprintf(buffer, sizeof(buffer), "%s  [%.2f, %.2f]", xLabel, p.xMin, p.xMax);
                cairo_move_to(cr, p.x0, p.y0 + p.height + 18);
                cairo_show_text(cr, buffer);
                std::snprintf(buffer, sizeof(buffer), "%s  [%.2f, %.2f]", yLabel, p.yMin, p.yMax);
                cairo_move_to(cr, p.x0, p.y0 + p.height + 34);
                cairo_show_text(cr, buffer);
            }

            template <typename Points>
            void polyline(cairo_t *cr, const Panel &p, const Points &points, double r, double g, double b, double w)
            {
                cairo_set_source_rgb(cr, r, g, b);
                cairo_set_line_width(cr, w);
                bool first = true;
                for (const auto &[x, y] : points)
                {
                    if (first)
                        cairo_move_to(cr, p.px(x), p.py(y));
                    else
                        cairo_line_to(cr, p.px(x), p.py(y));
                    first = false;
                }
                cairo_stroke(cr);
            }
        } // namespace

        void plotTrajectoryError(const std::string &path, const std::vector<StampedPose> &estimate,
                                 const std::vector<StampedPose> &truth, const TrajectoryError &error)
        {
            cairo_surface_t *surface = cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1200, 500);
            cairo_t *cr = cairo_create(surface);
            cairo_set_source_rgb(cr, 1, 1, 1);
            cairo_paint(cr);

            std::vector<std::pair<double, double>> truthXY, estimateXY, errorT;
            double xMin = INFINITY, xMax = -INFINITY, yMin = INFINITY, yMax = -INFINITY;
            auto grow = [&](double x, double y)
            {
                xMin = std::min(xMin, x);
                xMax = std::max(xMax, x);
                yMin = std::min(yMin, y);
                yMax = std::max(yMax, y);
            };
            for (const StampedPose &p : truth)
            {
                truthXY.emplace_back(p.p_world_base.x(), p.p_world_base.y());
                grow(p.p_world_base.x(), p.p_world_base.y());
            }
            for (const StampedPose &p : estimate)
            {
                estimateXY.emplace_back(p.p_world_base.x(), p.p_world_base.y());
                grow(p.p_world_base.x(), p.p_world_base.y());
            }
            if (!(xMax > xMin))
                xMax = xMin + 1.0;
            if (!(yMax > yMin))
                yMax = yMin + 1.0;
            // Equal scale on both axes in a 520x400 box.
            const double scale = std::min(520.0 / (xMax - xMin), 400.0 / (yMax - yMin));
            const double cx = 0.5 * (xMin + xMax), cy = 0.5 * (yMin + yMax);
            const Panel top{40, 40, 520, 400, cx - 260 / scale, cx + 260 / scale, cy - 200 / scale, cy + 200 / scale};
            frame(cr, top, "top view: truth (grey), estimate (blue)", "x [m]", "y [m]");
            polyline(cr, top, truthXY, 0.6, 0.6, 0.6, 3.0);
            polyline(cr, top, estimateXY, 0.1, 0.3, 0.9, 1.5);

            double tMin = INFINITY, tMax = -INFINITY, eMax = 0.0;
            for (const PoseError &e : error.errors)
            {
                errorT.emplace_back(e.t, e.position);
                tMin = std::min(tMin, e.t);
                tMax = std::max(tMax, e.t);
                eMax = std::max(eMax, e.position);
            }
            if (!(tMax > tMin))
                tMax = tMin + 1.0;
            const Panel err{640, 40, 520, 400, tMin, tMax, 0.0, std::max(eMax * 1.1, 1e-3)};
            char title[128];
            std::snprintf(title, sizeof(title), "position error: RMSE %.3f m, max %.3f m", error.positionRmse,
                          error.positionMax);
            frame(cr, err, title, "t [s]", "error [m]");
            polyline(cr, err, errorT, 0.8, 0.2, 0.1, 1.5);

            cairo_destroy(cr);
            const cairo_status_t status = cairo_surface_write_to_png(surface, path.c_str());
            cairo_surface_destroy(surface);
            if (status != CAIRO_STATUS_SUCCESS)
                throw std::runtime_error(path + ": cannot write PNG (" + cairo_status_to_string(status) + ")");
        }
    } // namespace ekf
} // namespace arcnav
