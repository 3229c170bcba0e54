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

// The simulator's sensor messages as the EKF's inputs (the same fields a real robot's drivers log). Header-only:
// for targets that link both arcnav_sim and arcnav_ekf; neither library depends on the other.
#ifndef ARCNAV_SIM_EKF_INPUT_H
#define ARCNAV_SIM_EKF_INPUT_H

#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/sim/DiffDriveSimulator.h"

namespace arcnav
{
    namespace sim
    {
        /** \brief A wheel-odometry message as the EKF's twist input. */
        inline ekf::OdometryTwist toEkf(const OdometryMessage &m)
        {
            ekf::OdometryTwist o;
            o.t = m.t;
            o.v_base = m.v_base;
            o.w_base = m.w_base;
            o.variance = m.variance;
            return o;
        }

        /** \brief An IMU message as the EKF's IMU input. */
        inline ekf::ImuSample toEkf(const ImuMessage &m)
        {
            ekf::ImuSample s;
            s.t = m.t;
            s.q_world_imu = m.q_world_imu;
            s.w_imu = m.w_imu;
            s.a_imu = m.a_imu;
            s.varOrientation = m.varOrientation;
            s.varAngularVelocity = m.varAngularVelocity;
            s.varLinearAcceleration = m.varLinearAcceleration;
            return s;
        }
    } // namespace sim
} // namespace arcnav

#endif // ARCNAV_SIM_EKF_INPUT_H
