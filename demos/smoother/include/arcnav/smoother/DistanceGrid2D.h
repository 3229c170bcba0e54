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

/**
 * \file DistanceGrid2D.h
 * \brief The exact Euclidean distance transform of a 2D occupancy grid, as a DistanceFunction for the smoother.
 */
#ifndef ARCNAV_SMOOTHER_DISTANCE_GRID2D_
#define ARCNAV_SMOOTHER_DISTANCE_GRID2D_

#include "arcnav/smoother/PathSmoother.h"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace arcnav::smoother
{

    /**
     * \brief Distance [m] from any point of the plane to the nearest occupied cell of a grid (Felzenszwalb &
     * Huttenlocher's exact squared-distance transform, two 1D passes), bilinearly interpolated between cell centres,
     * minus an offset (e.g. the robot's radius, so that the value is the body's clearance).
     *
     * For a ground robot whose body is symmetric about its vertical axis, the 2D projection of the obstacles in
     * its height band is all that its clearance depends on; a 3D clearance of the body would also count the floor
     * under it and give the smoother no horizontal gradient. Outside the grid every point is "far" (the distance
     * to the grid plus the distance at its border).
     */
    class DistanceGrid2D
    {
    public:
        /**
         * \param origin world (x, y) of the lower-left corner of cell (0, 0) [m]
         * \param resolution cell edge [m], > 0
         * \param width, height cells along x and y, > 0
         * \param occupied row-major from y = 0, width * height entries; true = obstacle
         * \param offset subtracted from every distance [m] (e.g. the body radius)
         * \throws std::invalid_argument naming the argument when the sizes or the resolution are wrong
         */
        DistanceGrid2D(const Eigen::Vector2d &origin, double resolution, int width, int height,
                       const std::vector<bool> &occupied, double offset = 0.0);

        /** \brief Interpolated distance at (x, y) minus the offset; its gradient if \e gradient != nullptr. */
        double distance(const Eigen::Vector2d &p, Eigen::Vector2d *gradient = nullptr) const;

        /** \brief distance() as the smoother's DistanceFunction (z ignored, gradient z = 0); refers to this grid. */
        DistanceFunction function() const;

        /** \brief Distance [m] from the centre of cell (x, y) to the nearest occupied cell centre (no offset);
            infinity in a grid without obstacles. */
        double cellDistance(int x, int y) const
        {
            return distance_[static_cast<std::size_t>(y) * width_ + x];
        }

    private:
        double sample(int x, int y) const;

        Eigen::Vector2d origin_;
        double resolution_;
        int width_, height_;
        double offset_;
        std::vector<double> distance_; // [m], cell centres
    };

} // namespace arcnav::smoother

#endif
