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

#ifndef ARCNAV_EKF_TRAJECTORY_ERROR_
#define ARCNAV_EKF_TRAJECTORY_ERROR_

#include "arcnav/ekf/SensorCsv.h"

#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief The error of one estimated pose against the ground truth at its time stamp. */
        struct PoseError
        {
            double t = 0.0;        ///< [s]
            double position = 0.0; ///< Euclidean position error [m]
            double yaw = 0.0;      ///< absolute heading error [rad]
        };

        /** \brief Absolute trajectory error without alignment (both trajectories are in the same world frame). */
        struct TrajectoryError
        {
            std::vector<PoseError> errors; ///< one per matched estimate
            double positionRmse = 0.0;     ///< [m]
            double positionMax = 0.0;      ///< [m]
            double yawRmse = 0.0;          ///< [rad]
        };

        /** \brief Compares each estimated pose with the truth interpolated at its stamp (linear in position, slerp
            in orientation); estimates outside the truth's time span, or in a gap of the truth longer than
            \a maxGap seconds, are skipped. */
        TrajectoryError compareTrajectories(const std::vector<StampedPose> &estimate,
                                            const std::vector<StampedPose> &truth, double maxGap = 0.1);
    } // namespace ekf
} // namespace arcnav

#endif
