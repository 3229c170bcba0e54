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

#ifndef ARCNAV_EKF_EKF_
#define ARCNAV_EKF_EKF_

#include "arcnav/ekf/Measurement.h"
#include "arcnav/ekf/State.h"

namespace arcnav
{
    namespace ekf
    {
        /** \brief Outcome of one correction step. */
        struct CorrectionResult
        {
            /** \brief False when the Mahalanobis gate rejected the measurement (or it had nothing to fuse). */
            bool accepted = false;
            /** \brief Mahalanobis distance of the innovation, in standard deviations. */
            double mahalanobis = 0.0;
            /** \brief Number of state variables fused. */
            int dimension = 0;
        };

        /** \brief The Extended Kalman Filter of robot_localization's ekf_localization_node: 15-D state, omnidirectional
            (constant acceleration, body-frame velocity) motion model, direct state-space measurements.

            This class is the mathematics only; time ordering, late measurements and initialisation live in Estimator.
         */
        class Ekf
        {
        public:
            Ekf();

            /** \brief Sets the state estimate. */
            void setState(const StateVector &state);
            /** \brief The state estimate. */
            const StateVector &state() const
            {
                return state_;
            }

            /** \brief Sets the estimate covariance. */
            void setCovariance(const StateMatrix &covariance);
            /** \brief The estimate covariance. */
            const StateMatrix &covariance() const
            {
                return covariance_;
            }

            /** \brief Sets the process noise covariance Q (per second: the prediction adds Q * dt). */
            void setProcessNoiseCovariance(const StateMatrix &q)
            {
                processNoise_ = q;
            }
            /** \brief The process noise covariance per second. */
            const StateMatrix &processNoiseCovariance() const
            {
                return processNoise_;
            }

            /** \brief In 2D mode z, roll, pitch and their rates (and az) are held at 0. */
            void setTwoDMode(bool twoD);
            /** \brief Whether 2D mode is on. */
            bool twoDMode() const
            {
                return twoDMode_;
            }

            /** \brief Propagates state and covariance by dt seconds (dt <= 0 does nothing). */
            void predict(double dt);

            /** \brief Fuses a measurement (with Mahalanobis gating and a Joseph-form covariance update). */
            CorrectionResult correct(const Measurement &measurement);

            /** \brief The motion model f(x, dt). */
            static StateVector transition(const StateVector &state, double dt);

            /** \brief The Jacobian of the motion model df/dx at (x, dt), derived analytically. */
            static StateMatrix transitionJacobian(const StateVector &state, double dt);

        private:
            void enforceTwoD();
            void wrapStateAngles();

            StateVector state_;
            StateMatrix covariance_;
            StateMatrix processNoise_;
            bool twoDMode_ = false;
        };

        /** \brief robot_localization's default process_noise_covariance (diagonal). */
        StateMatrix defaultProcessNoiseCovariance();
    } // namespace ekf
} // namespace arcnav

#endif
