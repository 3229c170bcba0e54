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

#include "EkfTracker.h"

#include <algorithm>
#include <cmath>

#include "arcnav/common/Messages.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            EkfTracker::EkfTracker(const Pose2 &start) : deadReckoned_(start)
            {
                ekf::FilterParams params;
                params.twoDMode = true;
                params.smoothLaggedData = true;
                params.historyLength = 1.0;
                params.initialState(ekf::StateIndex(0)) = start.x;
                params.initialState(ekf::StateIndex(1)) = start.y;
                params.initialState(ekf::StateIndex(5)) = start.yaw;
                estimator_ = ekf::Estimator(params);
                // The planar config of doc/stack.md: odometry vx, vy, vyaw; the IMU's yaw rate and acceleration.
                odomSensor_.name = "odom0";
                odomSensor_.type = ekf::SensorType::Odometry;
                odomSensor_.mask = {};
                odomSensor_.mask[6] = odomSensor_.mask[7] = odomSensor_.mask[11] = true;
                odomSensor_.twistRejectionThreshold = 5.0;
                imuSensor_.name = "imu0";
                imuSensor_.type = ekf::SensorType::Imu;
                imuSensor_.mask = {};
                imuSensor_.mask[11] = imuSensor_.mask[12] = imuSensor_.mask[13] = true;
                imuSensor_.twistRejectionThreshold = 5.0;
                imuSensor_.removeGravitationalAcceleration = true;
                gyroBias_.setStill(true, 0.0, true);
            }

            void EkfTracker::command(double t, const VelocityCommand &command)
            {
                gyroBias_.setStill(command.v == 0.0 && command.w == 0.0, t);
            }

            void EkfTracker::feed(std::vector<OdometryTwist> odometry, std::vector<ImuSample> imu, double now,
                                  const ekf::InputGuard::Report &report)
            {
                std::vector<ekf::Measurement> measurements;
                for (const auto &m : odometry)
                {
                    if (odometryGuard_.check(m, now, report) != ekf::InputProblem::None)
                        continue;
                    if (auto z = ekf::toMeasurement(m, odomSensor_, true))
                        measurements.push_back(*z);
                    // Dead reckoning (midpoint heading), what odometry alone reports.
                    const double dt = m.t - drT_;
                    drT_ = m.t;
                    deadReckoned_ = deadReckon(deadReckoned_, m, dt);
                }
                const ekf::StateVector &x = estimator_.state();
                for (const auto &m : imu)
                {
                    if (imuGuard_.check(m, now, report) != ekf::InputProblem::None)
                        continue;
                    for (auto &z : ekf::toMeasurements(gyroBias_.correct(m), imuSensor_, true, gravity_,
                                                       Eigen::Vector3d(x(3), x(4), x(5))))
                        measurements.push_back(z);
                }
                std::stable_sort(measurements.begin(), measurements.end(),
                                 [](const ekf::Measurement &a, const ekf::Measurement &b) { return a.time < b.time; });
                for (const auto &z : measurements)
                    estimator_.addMeasurement(z);
            }

            Pose2 EkfTracker::pose(double t) const
            {
                if (!estimator_.initialized())
                    return deadReckoned_;
                const ekf::StateVector x = estimator_.predictedState(t);
                return {x(0), x(1), x(5)};
            }

            double EkfTracker::forwardSpeed() const
            {
                return estimator_.initialized() ? estimator_.state()(6) : 0.0;
            }

            double EkfTracker::yawRate() const
            {
                return estimator_.initialized() ? estimator_.state()(11) : 0.0;
            }

            void EkfTracker::record(double t)
            {
                const Pose2 p = pose(t);
                StampedPose e;
                e.t = t;
                e.p_world_base = Eigen::Vector3d(p.x, p.y, 0.0);
                e.q_world_base = ekf::quaternionFromRollPitchYaw(0, 0, p.yaw);
                ekf_.push_back(e);
                StampedPose o;
                o.t = t;
                o.p_world_base = Eigen::Vector3d(deadReckoned_.x, deadReckoned_.y, 0.0);
                o.q_world_base = ekf::quaternionFromRollPitchYaw(0, 0, deadReckoned_.yaw);
                odom_.push_back(o);
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
