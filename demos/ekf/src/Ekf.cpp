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

#include "arcnav/ekf/Ekf.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include <cmath>
#include <vector>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            // Variances below this are raised to it (as robot_localization does) so that S stays invertible.
            constexpr double MIN_VARIANCE = 1e-9;
            // Measurement-sized blocks: at most 15 rows, so they live on the stack (no allocation per update).
            using SubVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, STATE_SIZE, 1>;
            using SubMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, STATE_SIZE, STATE_SIZE>;
            using GainMatrix = Eigen::Matrix<double, STATE_SIZE, Eigen::Dynamic, 0, STATE_SIZE, STATE_SIZE>;

            // Keeps the Euler-rate terms finite near pitch = +-90 degrees.
            constexpr double MIN_COS_PITCH = 1e-6;

            const char *const STATE_NAMES[STATE_SIZE] = {"x",  "y",     "z",      "roll", "pitch", "yaw", "vx", "vy",
                                                         "vz", "vroll", "vpitch", "vyaw", "ax",    "ay",  "az"};

            double safeCos(double c)
            {
                if (std::abs(c) < MIN_COS_PITCH)
                    return c < 0.0 ? -MIN_COS_PITCH : MIN_COS_PITCH;
                return c;
            }

            Eigen::Matrix3d rotX(double a)
            {
                Eigen::Matrix3d r;
                r << 1, 0, 0, 0, std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a);
                return r;
            }
            Eigen::Matrix3d rotY(double a)
            {
                Eigen::Matrix3d r;
                r << std::cos(a), 0, std::sin(a), 0, 1, 0, -std::sin(a), 0, std::cos(a);
                return r;
            }
            Eigen::Matrix3d rotZ(double a)
            {
                Eigen::Matrix3d r;
                r << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
                return r;
            }
            Eigen::Matrix3d dRotX(double a)
            {
                Eigen::Matrix3d r;
                r << 0, 0, 0, 0, -std::sin(a), -std::cos(a), 0, std::cos(a), -std::sin(a);
                return r;
            }
            Eigen::Matrix3d dRotY(double a)
            {
                Eigen::Matrix3d r;
                r << -std::sin(a), 0, std::cos(a), 0, 0, 0, -std::cos(a), 0, -std::sin(a);
                return r;
            }
            Eigen::Matrix3d dRotZ(double a)
            {
                Eigen::Matrix3d r;
                r << -std::sin(a), -std::cos(a), 0, std::cos(a), -std::sin(a), 0, 0, 0, 0;
                return r;
            }
        } // namespace

        const char *stateName(int index)
        {
            return index >= 0 && index < STATE_SIZE ? STATE_NAMES[index] : "?";
        }

        bool isThreeDOnly(int index)
        {
            return index == Z || index == ROLL || index == PITCH || index == VZ || index == VROLL || index == VPITCH ||
                   index == AZ;
        }

        double wrapAngle(double angle_rad)
        {
            const double twoPi = 2.0 * M_PI;
            double a = std::fmod(angle_rad + M_PI, twoPi);
            if (a < 0.0)
                a += twoPi;
            return a - M_PI;
        }

        StateMatrix defaultProcessNoiseCovariance()
        {
            StateVector d;
            d << 0.05, 0.05, 0.06, 0.03, 0.03, 0.06, 0.025, 0.025, 0.04, 0.01, 0.01, 0.02, 0.01, 0.01, 0.015;
            return d.asDiagonal();
        }

        Ekf::Ekf()
            : state_(StateVector::Zero()), covariance_(StateMatrix::Identity() * 1e-9),
              processNoise_(defaultProcessNoiseCovariance())
        {
        }

        void Ekf::setState(const StateVector &state)
        {
            state_ = state;
            wrapStateAngles();
            if (twoDMode_)
                enforceTwoD();
        }

        void Ekf::setCovariance(const StateMatrix &covariance)
        {
            covariance_ = covariance;
            if (twoDMode_)
                enforceTwoD();
        }

        void Ekf::setTwoDMode(bool twoD)
        {
            twoDMode_ = twoD;
            if (twoDMode_)
                enforceTwoD();
        }

        StateVector Ekf::transition(const StateVector &x, double dt)
        {
            StateVector out = x;
            const double roll = x(ROLL), pitch = x(PITCH), yaw = x(YAW);
            const Eigen::Matrix3d R_world_base = rotZ(yaw) * rotY(pitch) * rotX(roll);
            const Eigen::Vector3d v_base = x.segment<3>(VX);
            const Eigen::Vector3d a_base = x.segment<3>(AX);
            out.segment<3>(X) += R_world_base * (v_base * dt + 0.5 * a_base * dt * dt);

            // Body rates to Euler-angle rates (ZYX), as robot_localization integrates them.
            const double sr = std::sin(roll), cr = std::cos(roll);
            const double cp = safeCos(std::cos(pitch)), tp = std::sin(pitch) / cp;
            const double wr = x(VROLL), wp = x(VPITCH), wy = x(VYAW);
            out(ROLL) = roll + dt * (wr + sr * tp * wp + cr * tp * wy);
            out(PITCH) = pitch + dt * (cr * wp - sr * wy);
            out(YAW) = yaw + dt * (sr / cp * wp + cr / cp * wy);

            out.segment<3>(VX) += a_base * dt;
            return out;
        }

        StateMatrix Ekf::transitionJacobian(const StateVector &x, double dt)
        {
            StateMatrix F = StateMatrix::Identity();
            const double roll = x(ROLL), pitch = x(PITCH), yaw = x(YAW);
            const Eigen::Matrix3d Rx = rotX(roll), Ry = rotY(pitch), Rz = rotZ(yaw);
            const Eigen::Matrix3d R_world_base = Rz * Ry * Rx;
            const Eigen::Vector3d d_base = x.segment<3>(VX) * dt + 0.5 * x.segment<3>(AX) * dt * dt;

            F.block<3, 1>(X, ROLL) = Rz * Ry * dRotX(roll) * d_base;
            F.block<3, 1>(X, PITCH) = Rz * dRotY(pitch) * Rx * d_base;
            F.block<3, 1>(X, YAW) = dRotZ(yaw) * Ry * Rx * d_base;
            F.block<3, 3>(X, VX) = R_world_base * dt;
            F.block<3, 3>(X, AX) = R_world_base * (0.5 * dt * dt);

            const double sr = std::sin(roll), cr = std::cos(roll);
            const double sp = std::sin(pitch), cp = safeCos(std::cos(pitch));
            const double tp = sp / cp, sec2 = 1.0 / (cp * cp);
            const double wp = x(VPITCH), wy = x(VYAW);

            F(ROLL, ROLL) = 1.0 + dt * (cr * tp * wp - sr * tp * wy);
            F(ROLL, PITCH) = dt * (sr * sec2 * wp + cr * sec2 * wy);
            F(ROLL, VROLL) = dt;
            F(ROLL, VPITCH) = dt * sr * tp;
            F(ROLL, VYAW) = dt * cr * tp;

            F(PITCH, ROLL) = dt * (-sr * wp - cr * wy);
            F(PITCH, VPITCH) = dt * cr;
            F(PITCH, VYAW) = -dt * sr;

            F(YAW, ROLL) = dt * (cr / cp * wp - sr / cp * wy);
            F(YAW, PITCH) = dt * (sr * wp + cr * wy) * sp * sec2;
            F(YAW, VPITCH) = dt * sr / cp;
            F(YAW, VYAW) = dt * cr / cp;

            F.block<3, 3>(VX, AX) = Eigen::Matrix3d::Identity() * dt;
            return F;
        }

        void Ekf::predict(double dt)
        {
            if (!(dt > 0.0))
                return;
            const StateMatrix F = transitionJacobian(state_, dt);
            state_ = transition(state_, dt);
            covariance_ = F * covariance_ * F.transpose() + processNoise_ * dt;
            wrapStateAngles();
            if (twoDMode_)
                enforceTwoD();
        }

        CorrectionResult Ekf::correct(const Measurement &m)
        {
            CorrectionResult result;
            int indices[STATE_SIZE];
            int n = 0;
            for (int i = 0; i < STATE_SIZE; ++i)
            {
                if (!m.mask[i] || !std::isfinite(m.z(i)))
                    continue;
                if (twoDMode_ && isThreeDOnly(i))
                    continue;
                indices[n++] = i;
            }
            result.dimension = n;
            if (n == 0)
                return result;

            // H selects state variables, so H P H^T and P H^T are sub-blocks of P.
            SubVector innovation(n);
            SubMatrix R(n, n), S(n, n);
            GainMatrix PHt(STATE_SIZE, n);
            for (int r = 0; r < n; ++r)
            {
                const int i = indices[r];
                innovation(r) = m.z(i) - state_(i);
                if (isAngle(i))
                    innovation(r) = wrapAngle(innovation(r));
                for (int c = 0; c < n; ++c)
                    R(r, c) = m.covariance(i, indices[c]);
                R(r, r) = std::max(std::abs(R(r, r)), MIN_VARIANCE);
                PHt.col(r) = covariance_.col(i);
            }
            for (int r = 0; r < n; ++r)
                for (int c = 0; c < n; ++c)
                    S(r, c) = covariance_(indices[r], indices[c]) + R(r, c);

            const Eigen::LDLT<SubMatrix> ldlt(S);
            const SubVector sInvInnovation = ldlt.solve(innovation);
            const double squared = innovation.dot(sInvInnovation);
            result.mahalanobis = std::sqrt(std::max(0.0, squared));
            if (m.rejectionThreshold < NO_REJECTION && squared >= m.rejectionThreshold * m.rejectionThreshold)
                return result;

            // K = P H^T S^-1; Joseph form keeps P symmetric positive semi-definite.
            const GainMatrix K = ldlt.solve(PHt.transpose()).transpose();
            state_ += K * innovation;
            StateMatrix IKH = StateMatrix::Identity();
            for (int c = 0; c < n; ++c)
                IKH.col(indices[c]) -= K.col(c);
            covariance_ = IKH * covariance_ * IKH.transpose() + K * R * K.transpose();
            wrapStateAngles();
            if (twoDMode_)
                enforceTwoD();
            result.accepted = true;
            return result;
        }

        void Ekf::enforceTwoD()
        {
            // robot_localization fuses a zero measurement for these; holding them at zero with a tiny variance has
            // the same effect and keeps P well conditioned.
            for (int i = 0; i < STATE_SIZE; ++i)
            {
                if (!isThreeDOnly(i))
                    continue;
                state_(i) = 0.0;
                covariance_.row(i).setZero();
                covariance_.col(i).setZero();
                covariance_(i, i) = MIN_VARIANCE;
            }
        }

        void Ekf::wrapStateAngles()
        {
            state_(ROLL) = wrapAngle(state_(ROLL));
            state_(PITCH) = wrapAngle(state_(PITCH));
            state_(YAW) = wrapAngle(state_(YAW));
        }
    } // namespace ekf
} // namespace arcnav
