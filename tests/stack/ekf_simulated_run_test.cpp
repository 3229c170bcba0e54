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

// The EKF on simulated drives in the lab world: accuracy against ground truth, gating, late measurements.
#include "StackTestSupport.h"

#include "arcnav/ekf/Config.h"
#include "arcnav/ekf/OfflineFusion.h"
#include "arcnav/common/Tum.h"
#include "arcnav/sim/World.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace arcnav;

namespace
{
    std::vector<ekf::SensorRecording> recordings(const ekf::EkfConfig &config, const stacktest::Drive &drive)
    {
        std::vector<ekf::SensorRecording> r(2);
        r[0].sensor = config.sensors.at(0);
        r[0].odometry = drive.odometry;
        r[1].sensor = config.sensors.at(1);
        r[1].imu = drive.imu;
        return r;
    }

    /** The drive as filter measurements in time order (IMU first at equal stamps, as fuseRecordings sorts them). */
    std::vector<ekf::Measurement> measurements(const ekf::EkfConfig &config, const stacktest::Drive &drive)
    {
        std::vector<ekf::Measurement> out;
        for (const auto &m : drive.odometry)
            if (auto meas = ekf::toMeasurement(m, config.sensors[0], true))
                out.push_back(*meas);
        for (const auto &s : drive.imu)
            for (const auto &meas : ekf::toMeasurements(s, config.sensors[1], true, 9.80665, Eigen::Vector3d::Zero()))
                out.push_back(meas);
        std::stable_sort(out.begin(), out.end(), [](const auto &a, const auto &b) { return a.time < b.time; });
        return out;
    }

    double maxPositionGap(const std::vector<StampedPose> &a, const std::vector<StampedPose> &b)
    {
        double gap = 0.0;
        for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i)
            gap = std::max(gap, (a[i].p_world_base - b[i].p_world_base).norm());
        return gap;
    }
} // namespace

TEST(EkfSimulatedRun, LabLoopStaysAccurateAndBeatsBiasedOdometry)
{
    sim::OdometryParams odometry;
    odometry.yawRateBias = 0.03; // rad/s: a slipping wheel; the gyro's bias is ~15x smaller
    const stacktest::Drive drive = stacktest::driveLabLoop(odometry);

    // The drive stays in the lab's free strip (a check on the test itself).
    sim::World lab = sim::builtinWorld("lab");
    lab.people.clear(); // the drive is open loop; only the furniture matters here
    for (const auto &p : drive.groundTruth)
        ASSERT_FALSE(lab.collides(p.p_world_base.x(), p.p_world_base.y(), 0.3, 0.0, 1.0)) << "t=" << p.t;

    // Through files, the way real data comes in.
    ekf::writeOdometryCsv(stacktest::tmpPath("lab_odom.csv"), drive.odometry);
    ekf::writeImuCsv(stacktest::tmpPath("lab_imu.csv"), drive.imu);
    stacktest::writeFile(stacktest::tmpPath("lab_ekf.yaml"),
                         std::string(stacktest::planarConfigYaml()) + "odom0: lab_odom.csv\nimu0: lab_imu.csv\n");
    const ekf::EkfConfig config = ekf::loadConfig(stacktest::tmpPath("lab_ekf.yaml"));
    const ekf::FusionResult fused = ekf::fuseFiles(config);
    writeTum(stacktest::tmpPath("lab_ekf.tum"), fused.poses);
    writeTum(stacktest::tmpPath("lab_truth.tum"), drive.groundTruth);
    const auto estimate = readTum(stacktest::tmpPath("lab_ekf.tum"));
    ASSERT_GT(estimate.size(), 2000u); // 50 Hz over ~52 s
    EXPECT_EQ(fused.statistics.droppedLate, 0u);

    const auto odometryOnly = stacktest::deadReckoning(drive.odometry, 2.0, 1.2, 0.0);
    const double rmseEkf = stacktest::positionRmse(estimate, drive.groundTruth);
    const double rmseOdometry = stacktest::positionRmse(odometryOnly, drive.groundTruth);
    RecordProperty("rmse_ekf_m", std::to_string(rmseEkf));
    RecordProperty("rmse_odometry_m", std::to_string(rmseOdometry));
    std::cout << "position RMSE: EKF " << rmseEkf << " m, odometry only " << rmseOdometry << " m\n";
    EXPECT_LT(rmseEkf, 0.2);
    EXPECT_LT(rmseEkf, 0.25 * rmseOdometry);
}

TEST(EkfSimulatedRun, WildOdometryMeasurementIsGatedAndEstimateDoesNotJump)
{
    const stacktest::Drive clean = stacktest::driveLabLoop(sim::OdometryParams(), 11, 1);
    stacktest::Drive corrupted = clean;
    const auto at =
        std::find_if(corrupted.odometry.begin(), corrupted.odometry.end(), [](const auto &m) { return m.t >= 10.0; });
    ASSERT_NE(at, corrupted.odometry.end());
    at->v_base = Eigen::Vector3d(4.0, 2.0, 0.0); // the robot drives at 0.5 m/s
    at->w_base = Eigen::Vector3d(0.0, 0.0, -3.0);

    const ekf::EkfConfig gated = ekf::parseConfig(stacktest::planarConfigYaml());
    const ekf::FusionResult reference = ekf::fuseRecordings(gated, recordings(gated, clean));
    const ekf::FusionResult withOutlier = ekf::fuseRecordings(gated, recordings(gated, corrupted));
    EXPECT_EQ(withOutlier.statistics.rejected, reference.statistics.rejected + 1);
    EXPECT_LT(maxPositionGap(reference.poses, withOutlier.poses), 0.005);

    // Without the gate the same outlier visibly moves the estimate: the gate is what saves it.
    ekf::EkfConfig ungated = gated;
    ungated.sensors[0].twistRejectionThreshold = ekf::NO_REJECTION;
    const ekf::FusionResult hit = ekf::fuseRecordings(ungated, recordings(ungated, corrupted));
    EXPECT_GT(maxPositionGap(reference.poses, hit.poses), 0.02);
}

TEST(EkfSimulatedRun, LateMeasurementGivesTheInOrderResult)
{
    const stacktest::Drive drive = stacktest::driveLabLoop(sim::OdometryParams(), 5, 1);
    const ekf::EkfConfig config = ekf::parseConfig(stacktest::planarConfigYaml());
    const std::vector<ekf::Measurement> inOrder = measurements(config, drive);

    // Delay every 50th odometry measurement by 0.3 s (well inside history_length = 2 s).
    std::vector<std::pair<double, ekf::Measurement>> arrivals;
    std::size_t delayed = 0;
    for (std::size_t i = 0; i < inOrder.size(); ++i)
    {
        const bool late = inOrder[i].source == "odom0_twist" && i % 50 == 0 && inOrder[i].time > 1.0;
        delayed += late ? 1 : 0;
        arrivals.emplace_back(inOrder[i].time + (late ? 0.3 : 0.0), inOrder[i]);
    }
    std::stable_sort(arrivals.begin(), arrivals.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
    ASSERT_GT(delayed, 5u);

    ekf::Estimator reference(config.filter), shuffled(config.filter);
    for (const auto &m : inOrder)
        reference.addMeasurement(m);
    for (const auto &a : arrivals)
        shuffled.addMeasurement(a.second);

    EXPECT_EQ(shuffled.statistics().refiltered, delayed);
    EXPECT_EQ(shuffled.statistics().droppedLate, 0u);
    EXPECT_DOUBLE_EQ(shuffled.time(), reference.time());
    for (int i = 0; i < ekf::STATE_SIZE; ++i)
        EXPECT_NEAR(shuffled.state()(i), reference.state()(i), 1e-9) << ekf::stateName(i);
    EXPECT_NEAR((shuffled.covariance() - reference.covariance()).cwiseAbs().maxCoeff(), 0.0, 1e-12);

    // Dropping the late ones instead (no smoothing) gives a different answer: re-filtering did the work.
    ekf::FilterParams noSmoothing = config.filter;
    noSmoothing.smoothLaggedData = false;
    ekf::Estimator dropping(noSmoothing);
    for (const auto &a : arrivals)
        dropping.addMeasurement(a.second);
    EXPECT_EQ(dropping.statistics().droppedLate, delayed);
    EXPECT_GT((dropping.covariance() - reference.covariance()).cwiseAbs().maxCoeff(), 1e-12);
}
