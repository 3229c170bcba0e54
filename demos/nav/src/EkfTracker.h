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

// The EKF of the stack, fed by simulator messages.

#ifndef ARCNAV_NAV_EKF_TRACKER_
#define ARCNAV_NAV_EKF_TRACKER_

#include <vector>

#include "arcnav/ekf/Config.h"
#include "arcnav/ekf/Estimator.h"
#include "arcnav/ekf/GyroBias.h"
#include "arcnav/ekf/InputGuard.h"
#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/sim/DiffDriveSimulator.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief The EKF (robot_localization style, 2D mode) fed with the simulator's odometry and IMU
                messages, the gyro's bias learned at standstill taken off the IMU samples, plus the odometry-only
                dead reckoning for comparison. The robot stands at rest when the tracker starts. */
            class EkfTracker
            {
            public:
                EkfTracker(const Pose2 &start);
                /** \brief The robot is commanded \e command from time \e t on (zero: stand still). */
                void command(double t, const VelocityCommand &command);
                /** \brief Fuse the messages the simulator produced since the last call, in time order, received at
                    \e now: each sensor's InputGuard refuses non-finite samples and stamps that jump (the first of
                    each kind goes to \e report). */
                void feed(std::vector<OdometryTwist> odometry, std::vector<ImuSample> imu, double now,
                          const ekf::InputGuard::Report &report = {});
                /** \brief The estimate predicted to \e t (x, y, yaw) and its forward / yaw velocity. */
                Pose2 pose(double t) const;
                double forwardSpeed() const;
                double yawRate() const;
                /** \brief Record the estimate and the dead reckoning at \e t (TUM). */
                void record(double t);
                const ekf::GyroBiasEstimator &gyroBias() const
                {
                    return gyroBias_;
                }
                const ekf::InputGuard &odometryGuard() const
                {
                    return odometryGuard_;
                }
                const ekf::InputGuard &imuGuard() const
                {
                    return imuGuard_;
                }
                const std::vector<StampedPose> &ekfTrajectory() const
                {
                    return ekf_;
                }
                const std::vector<StampedPose> &odometryTrajectory() const
                {
                    return odom_;
                }

            private:
                ekf::Estimator estimator_;
                ekf::SensorConfig odomSensor_, imuSensor_;
                ekf::GyroBiasEstimator gyroBias_;
                ekf::InputGuard odometryGuard_{"odometry"}, imuGuard_{"IMU"};
                double gravity_{9.80665};
                /** \brief The odometry-only pose and its time. */
                Pose2 deadReckoned_;
                double drT_{0.0};
                std::vector<StampedPose> ekf_, odom_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
