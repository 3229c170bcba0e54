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

#ifndef ARCNAV_CONTROL_PATH_FOLLOWER_
#define ARCNAV_CONTROL_PATH_FOLLOWER_

#include "arcnav/control/Path.h"

#include <string>

namespace arcnav
{
    namespace control
    {
        /** \brief What the follower is doing. */
        enum class FollowStatus
        {
            NoPath,            ///< no path set: zero command
            Following,         ///< driving along the path
            RotatingToHeading, ///< turning on the spot towards the path or the goal heading
            Blocked,           ///< an obstacle is within the collision horizon ahead: zero command
            GoalReached        ///< within the goal tolerance (and heading): zero command
        };

        /** \brief Name of a status, for logs. */
        const char *toString(FollowStatus status);

        /** \brief One control step's result, with the quantities that decided it (for logging). */
        struct FollowResult
        {
            VelocityCommand command;                                ///< what to send to the base
            FollowStatus status = FollowStatus::NoPath;             ///< what the follower is doing
            Eigen::Vector2d carrot_world = Eigen::Vector2d::Zero(); ///< the lookahead point [m]
            double lookahead = 0.0;                                 ///< lookahead distance used [m]
            double curvature = 0.0;                                 ///< of the arc to the carrot [1/m]
            double angleToCarrot = 0.0;                             ///< bearing of the carrot in the robot frame [rad]
            double clearance = 0.0;                                 ///< smallest clearance seen ahead [m]
            double remaining = 0.0;                                 ///< path length left to the goal [m]
            std::string reason;                                     ///< which limit set the speed
        };

        /** \brief The one interface of a path follower (Nav2's controller plugin): set a path, then call
            computeVelocity at the control rate with the current pose and velocity. */
        class PathFollower
        {
        public:
            virtual ~PathFollower() = default;
            /** \brief Replaces the path (at least one pose; one pose means "go there"). */
            virtual void setPath(const Path2 &path) = 0;
            /** \brief One control step: \a pose in the path's frame, \a velocity the current one, \a dt since the
                last call [s] (for acceleration limits). */
            virtual FollowResult computeVelocity(const Pose2 &pose, const VelocityCommand &velocity, double dt) = 0;
        };
    } // namespace control
} // namespace arcnav

#endif
