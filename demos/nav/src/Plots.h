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

// Pictures: a top view over a 2D slice with paths drawn in world coordinates, and a line plot of errors over
// time.

#ifndef ARCNAV_NAV_PLOTS_
#define ARCNAV_NAV_PLOTS_

#include <cstdint>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "arcnav/common/Image.h"
#include "arcnav/mapping/Slice.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief A picture of \e slice (scaled) and a function mapping world (x, y) to its pixels. */
            struct TopView
            {
                RgbImage image;
                Slice slice;
                int scale;
                Eigen::Vector2d pixel(const Eigen::Vector2d &p_world) const;
                void polyline(const std::vector<Eigen::Vector2d> &path, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                              int thickness);
            };
            TopView makeTopView(const Slice &slice, int scale);

            /** \brief What an error plot spans: time left to right, error from 0 at the bottom, grid steps. */
            struct PlotAxes
            {
                double tMin{0.0}, tMax{0.0}, eMax{0.0}, eStep{0.1}, tStep{10.0};
            };

            /** \brief The position error over time, EKF (blue) and odometry only (red); 0 at the bottom, grid every
                0.1 m (1 m above 2 m) and 10 s; \e axes gets the ranges. */
            RgbImage errorPlot(const std::vector<std::pair<double, double>> &ekfError,
                               const std::vector<std::pair<double, double>> &odometryError, PlotAxes *axes = nullptr);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
