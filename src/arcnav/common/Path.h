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

#ifndef ARCNAV_COMMON_PATH_
#define ARCNAV_COMMON_PATH_

#include <vector>

#include <Eigen/Core>

#include "arcnav/common/Messages.h"

namespace arcnav
{
    /** \brief A planar path of points [m] in the world frame: what the SE(2) planner and the 2D slice give. */
    using Polyline2 = std::vector<Eigen::Vector2d>;
    /** \brief A path of 3D points [m] in the world frame: what the smoother optimises. */
    using Polyline3 = std::vector<Eigen::Vector3d>;
    /** \brief A planar path of poses, as the path follower takes it (the heading is used at the goal only). */
    using Path2 = std::vector<Pose2>;

    /** \brief The position of a path vertex (a point, or a pose's position). */
    inline const Eigen::Vector2d &positionOf(const Eigen::Vector2d &p)
    {
        return p;
    }
    /** \brief The position of a path vertex (a point, or a pose's position). */
    inline const Eigen::Vector3d &positionOf(const Eigen::Vector3d &p)
    {
        return p;
    }
    /** \brief The position of a path vertex (a point, or a pose's position). */
    inline Eigen::Vector2d positionOf(const Pose2 &p)
    {
        return {p.x, p.y};
    }

    /** \brief The length [m] of the polyline through the vertices of \e path, of any of the path types above. */
    template <class Path>
    double pathLength(const Path &path)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < path.size(); ++i)
            length += (positionOf(path[i]) - positionOf(path[i - 1])).norm();
        return length;
    }
} // namespace arcnav

#endif
