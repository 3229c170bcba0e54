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

#ifndef ARCNAV_EKF_MEASUREMENT_
#define ARCNAV_EKF_MEASUREMENT_

#include "arcnav/ekf/State.h"

#include <cstdint>
#include <string>

namespace arcnav
{
    namespace ekf
    {
        /** \brief One measurement in state space, ready for the filter.

            Only the entries whose `mask` is true are used: `z(i)` is the measured value of state variable i, and the
            sub-block of `covariance` at the masked rows/columns is its covariance. A measurement is one "group" of a
            sensor message (robot_localization gates the pose, twist and acceleration of a message separately). */
        struct Measurement
        {
            /** \brief Time stamp [s]. */
            double time = 0.0;
            /** \brief Name for diagnostics, e.g. "odom0_twist" or "imu0_acceleration". */
            std::string source;
            /** \brief Measured values, indexed like the state. */
            StateVector z = StateVector::Zero();
            /** \brief Measurement covariance, indexed like the state. */
            StateMatrix covariance = StateMatrix::Identity();
            /** \brief Which state variables this measurement observes. */
            UpdateMask mask{};
            /** \brief Mahalanobis gate in standard deviations; NO_REJECTION disables it. */
            double rejectionThreshold = NO_REJECTION;
            /** \brief Arrival order, assigned by the Estimator; breaks ties between equal time stamps. */
            std::uint64_t sequence = 0;
        };
    } // namespace ekf
} // namespace arcnav

#endif
