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
#include "arcnav/ekf/Estimator.h"

#include <gtest/gtest.h>

#include <random>

using namespace arcnav;
using namespace arcnav::ekf;

namespace
{
    StateVector randomState(std::mt19937 &rng)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        StateVector x;
        for (int i = 0; i < STATE_SIZE; ++i)
            x(i) = u(rng);
        return x;
    }

    Measurement velocityMeasurement(double t, double vx, double vyaw, double variance)
    {
        Measurement m;
        m.time = t;
        m.z(VX) = vx;
        m.z(VYAW) = vyaw;
        m.covariance = StateMatrix::Identity() * variance;
        m.mask[VX] = true;
        m.mask[VYAW] = true;
        return m;
    }
} // namespace

TEST(Ekf, AnalyticJacobianMatchesFiniteDifferences)
{
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const StateVector x = randomState(rng);
        const double dt = 0.05;
        const StateMatrix F = Ekf::transitionJacobian(x, dt);
        for (int j = 0; j < STATE_SIZE; ++j)
        {
            const double h = 1e-6;
            StateVector xp = x, xm = x;
            xp(j) += h;
            xm(j) -= h;
            const StateVector column = (Ekf::transition(xp, dt) - Ekf::transition(xm, dt)) / (2 * h);
            for (int i = 0; i < STATE_SIZE; ++i)
                EXPECT_NEAR(F(i, j), column(i), 1e-6) << "d" << stateName(i) << "/d" << stateName(j);
        }
    }
}

TEST(Ekf, PredictMovesAlongBodyVelocityRotatedIntoWorld)
{
    Ekf ekf;
    StateVector x = StateVector::Zero();
    x(YAW) = M_PI / 2; // facing +y
    x(VX) = 2.0;
    ekf.setState(x);
    for (int i = 0; i < 100; ++i)
        ekf.predict(0.01);
    EXPECT_NEAR(ekf.state()(X), 0.0, 1e-9);
    EXPECT_NEAR(ekf.state()(Y), 2.0, 1e-9);
    EXPECT_NEAR(ekf.state()(YAW), M_PI / 2, 1e-12);
}

TEST(Ekf, PredictGrowsCovarianceByProcessNoise)
{
    Ekf ekf;
    const StateMatrix before = ekf.covariance();
    ekf.predict(0.5);
    for (int i = 0; i < STATE_SIZE; ++i)
        EXPECT_GE(ekf.covariance()(i, i), before(i, i) + 0.5 * defaultProcessNoiseCovariance()(i, i) - 1e-12);
}

TEST(Ekf, TwoDModeHoldsThreeDVariablesAtZero)
{
    Ekf ekf;
    ekf.setTwoDMode(true);
    StateVector x = StateVector::Constant(0.3);
    ekf.setState(x);
    ekf.setCovariance(StateMatrix::Identity());
    Measurement m;
    m.time = 0.0;
    m.z = StateVector::Constant(1.0);
    m.covariance = StateMatrix::Identity() * 0.01;
    m.mask.fill(true);
    ekf.correct(m);
    ekf.predict(0.1);
    for (int i = 0; i < STATE_SIZE; ++i)
    {
        if (isThreeDOnly(i))
        {
            EXPECT_EQ(ekf.state()(i), 0.0) << stateName(i);
        }
    }
    EXPECT_GT(ekf.state()(X), 0.6); // x was corrected towards 1
}

TEST(Ekf, CorrectionPullsTowardsMeasurementAndShrinksVariance)
{
    Ekf ekf;
    StateMatrix P = StateMatrix::Identity();
    ekf.setCovariance(P);
    const CorrectionResult r = ekf.correct(velocityMeasurement(0.0, 1.0, 0.0, 1.0));
    EXPECT_TRUE(r.accepted);
    EXPECT_EQ(r.dimension, 2);
    EXPECT_NEAR(ekf.state()(VX), 0.5, 1e-12); // equal variances: halfway
    EXPECT_NEAR(ekf.covariance()(VX, VX), 0.5, 1e-12);
    EXPECT_NEAR(ekf.covariance()(X, X), 1.0, 1e-12); // unobserved and uncorrelated: unchanged
}

TEST(Ekf, YawInnovationIsWrapped)
{
    Ekf ekf;
    StateVector x = StateVector::Zero();
    x(YAW) = M_PI - 0.05;
    ekf.setState(x);
    ekf.setCovariance(StateMatrix::Identity());
    Measurement m;
    m.z(YAW) = -M_PI + 0.05; // 0.1 rad away across the cut
    m.covariance = StateMatrix::Identity();
    m.mask[YAW] = true;
    ekf.correct(m);
    EXPECT_NEAR(std::abs(ekf.state()(YAW)), M_PI, 1e-9);
}

TEST(Ekf, MahalanobisGateRejectsOutlierAndKeepsState)
{
    Ekf ekf;
    ekf.setCovariance(StateMatrix::Identity() * 0.01);
    Measurement m = velocityMeasurement(0.0, 5.0, 0.0, 0.01);
    m.rejectionThreshold = 3.0;
    const StateVector before = ekf.state();
    const CorrectionResult r = ekf.correct(m);
    EXPECT_FALSE(r.accepted);
    EXPECT_GT(r.mahalanobis, 3.0);
    EXPECT_EQ(ekf.state(), before);

    Measurement small = velocityMeasurement(0.0, 0.1, 0.0, 0.01);
    small.rejectionThreshold = 3.0;
    EXPECT_TRUE(ekf.correct(small).accepted);
}

TEST(Estimator, InitialisesAtFirstMeasurementAndPredictsBetween)
{
    FilterParams params;
    params.twoDMode = true;
    Estimator estimator(params);
    EXPECT_FALSE(estimator.initialized());
    estimator.addMeasurement(velocityMeasurement(10.0, 1.0, 0.0, 1e-6));
    EXPECT_TRUE(estimator.initialized());
    EXPECT_DOUBLE_EQ(estimator.time(), 10.0);
    for (int i = 1; i <= 100; ++i)
        estimator.addMeasurement(velocityMeasurement(10.0 + 0.01 * i, 1.0, 0.0, 1e-6));
    EXPECT_NEAR(estimator.state()(X), 1.0, 0.02);
    EXPECT_NEAR(estimator.predictedState(12.0)(X), 2.0, 0.03);
    EXPECT_NEAR(estimator.state()(X), 1.0, 0.02); // predictedState does not change the filter
}

TEST(Estimator, LateMeasurementIsDroppedWithoutSmoothing)
{
    FilterParams params;
    params.smoothLaggedData = false;
    Estimator estimator(params);
    estimator.addMeasurement(velocityMeasurement(1.0, 1.0, 0.0, 0.1));
    estimator.addMeasurement(velocityMeasurement(2.0, 1.0, 0.0, 0.1));
    EXPECT_EQ(estimator.addMeasurement(velocityMeasurement(1.5, 1.0, 0.0, 0.1)), MeasurementStatus::DroppedLate);
    EXPECT_EQ(estimator.statistics().droppedLate, 1u);
}

TEST(Estimator, LateMeasurementOlderThanHistoryIsDropped)
{
    FilterParams params;
    params.smoothLaggedData = true;
    params.historyLength = 0.5;
    Estimator estimator(params);
    for (int i = 0; i <= 20; ++i)
        estimator.addMeasurement(velocityMeasurement(0.1 * i, 1.0, 0.0, 0.1));
    EXPECT_EQ(estimator.addMeasurement(velocityMeasurement(1.2, 1.0, 0.0, 0.1)), MeasurementStatus::DroppedLate);
    EXPECT_EQ(estimator.addMeasurement(velocityMeasurement(1.8, 1.0, 0.0, 0.1)), MeasurementStatus::Refiltered);
    EXPECT_LE(estimator.historySize(), 8u);
}

TEST(Estimator, ThreeDModeClimbsARampFromImuPitchAndOdometrySpeed)
{
    // A robot driving at 1 m/s up a 0.1 rad ramp: odometry gives vx, the IMU gives roll/pitch (pitch < 0 is
    // nose-up in ZYX/REP 103).
    FilterParams params;
    params.twoDMode = false;
    params.initialEstimateCovariance = StateMatrix::Identity() * 1e-6;
    Estimator estimator(params);
    const double pitch = -0.1;
    for (int i = 0; i <= 500; ++i)
    {
        const double t = 0.01 * i;
        Measurement odom;
        odom.time = t;
        odom.covariance = StateMatrix::Identity() * 1e-4;
        for (int k : {VX, VY, VZ, VROLL, VPITCH, VYAW})
            odom.mask[k] = true;
        odom.z(VX) = 1.0;
        estimator.addMeasurement(odom);
        Measurement imu;
        imu.time = t + 0.005;
        imu.covariance = StateMatrix::Identity() * 1e-4;
        imu.mask[ROLL] = imu.mask[PITCH] = true;
        imu.z(PITCH) = pitch;
        estimator.addMeasurement(imu);
    }
    const StateVector &x = estimator.state();
    EXPECT_NEAR(x(PITCH), pitch, 1e-3);
    EXPECT_NEAR(x(Z), 5.0 * std::sin(-pitch), 0.03);
    EXPECT_NEAR(x(X), 5.0 * std::cos(pitch), 0.03);
}
