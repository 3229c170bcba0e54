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

#ifndef ARCNAV_EKF_GYRO_BIAS_
#define ARCNAV_EKF_GYRO_BIAS_

#include <cstddef>

#include <Eigen/Core>

#include "arcnav/common/Messages.h"

namespace arcnav
{
    namespace ekf
    {
        /** \brief The gyro's bias, learned whenever the robot stands still, and taken off every IMU sample.

            robot_localization's filter has no bias state: a gyro bias goes straight into the heading (0.002 rad/s
            is 14 degrees in two minutes). Robots therefore calibrate the gyro at standstill, as many IMU drivers
            do at start-up. Here every still window (the wheels commanded to stop, after a settling time) measures
            the bias as the mean of its gyro samples; the windows are combined per axis by a scalar Kalman filter
            whose variance grows between windows by the bias's random walk, so the latest windows weigh most.

            The caller says when the robot is commanded to stand still (setStill); a sample whose rate is far from
            the estimate (the robot was pushed, or had not stopped) discards the window. */
        class GyroBiasEstimator
        {
        public:
            struct Params
            {
                /** \brief Time from the stop command until samples count [s]: the robot decelerates. */
                double settleTime = 1.0;
                /** \brief A still window with fewer seconds of samples is not used [s]. */
                double minimumWindow = 0.5;
                /** \brief A sample whose rate differs from the estimate by more than this (any axis) is motion: the
                    window is discarded [rad/s]. */
                double motionRate = 0.05;
                /** \brief Standard deviation of the bias before any window [rad/s]. */
                double initialStddev = 0.01;
                /** \brief Random walk of the bias [rad/s/sqrt(s)]. */
                double randomWalk = 2e-5;
                /** \brief Lower bound on a sample's rate noise when weighing a window [rad/s]. */
                double minimumNoise = 1e-4;
            };

            explicit GyroBiasEstimator(const Params &params);
            GyroBiasEstimator() : GyroBiasEstimator(Params())
            {
            }

            /** \brief From time \e t on the robot is commanded to stand still (true) or to move (false). Samples
                count from settleTime after the stop command, or from \e t when \e settled (the robot is known to be
                at rest, as at power-on). A change closes the open window: if long enough and undisturbed, it updates
                the estimate. */
            void setStill(bool still, double t, bool settled = false);

            /** \brief Learns from \e sample when it falls in a still window; returns it with the current estimate
                taken off its angular velocity. */
            ImuSample correct(const ImuSample &sample);

            /** \brief The bias estimate [rad/s] (zero before the first window) and its standard deviation at \e t. */
            const Eigen::Vector3d &bias() const
            {
                return bias_;
            }
            Eigen::Vector3d stddev(double t) const;

            /** \brief Still windows used and discarded. */
            std::size_t windowsUsed() const
            {
                return used_;
            }
            std::size_t windowsDiscarded() const
            {
                return discarded_;
            }

        private:
            void closeWindow();

            Params params_;
            Eigen::Vector3d bias_{Eigen::Vector3d::Zero()};
            Eigen::Vector3d variance_;
            double varianceTime_{0.0};
            bool still_{false};
            double stillSince_{0.0};
            // The open window: sums of the counted samples and their squares, first and last stamps.
            std::size_t count_{0};
            Eigen::Vector3d sum_{Eigen::Vector3d::Zero()}, sumSquares_{Eigen::Vector3d::Zero()};
            double first_{0.0}, last_{0.0};
            bool disturbed_{false};
            std::size_t used_{0}, discarded_{0};
        };
    } // namespace ekf
} // namespace arcnav

#endif
