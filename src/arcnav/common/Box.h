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

#ifndef ARCNAV_COMMON_BOX_
#define ARCNAV_COMMON_BOX_

#include <cmath>
#include <string>

#include <Eigen/Core>

namespace arcnav
{
    /** \brief The one solid box of ARC Nav's 3D worlds: a centre, edge lengths along its own axes and a rotation by
        yaw about the vertical axis through its centre (0: axis-aligned). The simulator's worlds and the planning
        demo's room are made of these. */
    struct Box
    {
        /** \brief For diagnostics (may be empty). */
        std::string name;
        /** \brief Centre [m]. */
        Eigen::Vector3d center_world = Eigen::Vector3d::Zero();
        /** \brief Full extents along its own axes [m]. */
        Eigen::Vector3d size = Eigen::Vector3d::Ones();
        /** \brief Rotation about z [rad]. */
        double yaw = 0.0;

        /** \brief The axis-aligned box from corner \e lo to corner \e hi. */
        static Box fromCorners(const Eigen::Vector3d &lo, const Eigen::Vector3d &hi, const std::string &name = "")
        {
            Box b;
            b.name = name;
            b.center_world = 0.5 * (lo + hi);
            b.size = hi - lo;
            return b;
        }

        /** \brief Whether \e p lies in the box grown by \e margin on every side. */
        bool contains(const Eigen::Vector3d &p, double margin = 0.0) const
        {
            const double c = std::cos(yaw), s = std::sin(yaw);
            const Eigen::Vector3d rel = p - center_world;
            const Eigen::Vector3d local(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
            return (local.cwiseAbs() - 0.5 * size).maxCoeff() <= margin;
        }
    };
} // namespace arcnav

#endif
