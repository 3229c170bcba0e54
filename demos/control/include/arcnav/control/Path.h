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

#ifndef ARCNAV_CONTROL_PATH_
#define ARCNAV_CONTROL_PATH_

#include <Eigen/Core>

#include "arcnav/common/Path.h"

#include <vector>

namespace arcnav
{
    namespace control
    {
        /** \brief A point on the path, found by projection or by walking along it. */
        struct PathPoint
        {
            Eigen::Vector2d p_world = Eigen::Vector2d::Zero(); ///< [m]
            std::size_t segment = 0;                           ///< index of the segment's first vertex
            double fraction = 0.0;                             ///< position along that segment in [0, 1]
            double distanceAlong = 0.0;                        ///< arc length from the path start [m]
        };

        /** \brief The point of segments [fromSegment, toSegment) closest to \a p_world. */
        PathPoint closestPoint(const Path2 &path, const Eigen::Vector2d &p_world, std::size_t fromSegment,
                               std::size_t toSegment);

        /** \brief The first point after \a from whose distance to \a center_world is at least \a radius (the
            intersection of the path with the circle), or the path's end when the path stays inside. */
        PathPoint firstPointOutside(const Path2 &path, const PathPoint &from, const Eigen::Vector2d &center_world,
                                    double radius);
    } // namespace control
} // namespace arcnav

#endif
