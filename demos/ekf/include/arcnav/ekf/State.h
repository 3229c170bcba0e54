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

#ifndef ARCNAV_EKF_STATE_
#define ARCNAV_EKF_STATE_

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>

namespace arcnav
{
    namespace ekf
    {
        /** \brief Size of the filter state, as in robot_localization. */
        constexpr int STATE_SIZE = 15;

        /** \brief Index of each state variable. Position and orientation are in the world (odom) frame; linear and
            angular velocities and linear acceleration are in the body (base_link) frame, as robot_localization does. */
        enum StateIndex : int
        {
            X = 0,
            Y,
            Z,
            ROLL,
            PITCH,
            YAW,
            VX,
            VY,
            VZ,
            VROLL,
            VPITCH,
            VYAW,
            AX,
            AY,
            AZ
        };

        using StateVector = Eigen::Matrix<double, STATE_SIZE, 1>;
        using StateMatrix = Eigen::Matrix<double, STATE_SIZE, STATE_SIZE>;

        /** \brief Which of the 15 state variables a sensor measures (robot_localization's `odom0_config`). */
        using UpdateMask = std::array<bool, STATE_SIZE>;

        /** \brief The robot_localization name of a state variable ("x", "roll", "vyaw", "ax", ...). */
        const char *stateName(int index);

        /** \brief True for the variables a 2D filter holds at zero: z, roll, pitch, vz, vroll, vpitch, az. */
        bool isThreeDOnly(int index);

        /** \brief True for roll, pitch and yaw (wrapped to [-pi, pi)). */
        inline bool isAngle(int index)
        {
            return index == ROLL || index == PITCH || index == YAW;
        }

        /** \brief Wraps an angle to [-pi, pi). */
        double wrapAngle(double angle_rad);

        /** \brief "No gating": the default Mahalanobis rejection threshold. */
        constexpr double NO_REJECTION = std::numeric_limits<double>::max();
    } // namespace ekf
} // namespace arcnav

#endif
