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

// Helpers shared by the stack suites: simulator messages as EKF messages, runs, errors.
#ifndef ARCNAV_TESTS_STACK_STACK_TEST_SUPPORT_
#define ARCNAV_TESTS_STACK_STACK_TEST_SUPPORT_

#include "arcnav/ekf/OfflineFusion.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "arcnav/sim/DriveScript.h"
#include "arcnav/common/Messages.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace stacktest
{
    inline std::string tmpPath(const std::string &name)
    {
        return std::string(ARCNAV_STACK_TEST_TMP) + "/" + name;
    }

    inline void writeFile(const std::string &path, const std::string &text)
    {
        std::ofstream out(path);
        out << text;
    }

    /** A recorded simulated drive. */
    struct Drive
    {
        std::vector<arcnav::OdometryTwist> odometry;
        std::vector<arcnav::ImuSample> imu;
        std::vector<arcnav::StampedPose> groundTruth;
    };

    /** Two laps of a rounded rectangle in the free strip of the lab (x in [1.5, 7], y in [1, 2.5]). */
    inline Drive driveLabLoop(const arcnav::sim::OdometryParams &odometry, std::uint32_t seed = 7, int laps = 2)
    {
        arcnav::sim::DiffDriveParams robot;
        arcnav::sim::ImuParams imu;
        arcnav::Pose2 start{2.0, 1.2, 0.0};
        arcnav::sim::DiffDriveSimulator sim(robot, odometry, imu, start, seed);
        arcnav::sim::run(sim, arcnav::sim::roundedRectangle(4.6, 0.5, 0.4, 0.5, laps));
        Drive d;
        for (const auto &m : sim.takeOdometry())
            d.odometry.push_back(m);
        for (const auto &m : sim.takeImu())
            d.imu.push_back(m);
        d.groundTruth = sim.groundTruth();
        return d;
    }

    /** Planar dead reckoning of odometry twists (what odometry alone would report). */
    inline std::vector<arcnav::StampedPose> deadReckoning(const std::vector<arcnav::OdometryTwist> &odometry, double x0,
                                                          double y0, double yaw0)
    {
        std::vector<arcnav::StampedPose> out;
        arcnav::Pose2 pose{x0, y0, yaw0};
        double t = 0.0;
        for (const auto &m : odometry)
        {
            pose = arcnav::deadReckon(pose, m, m.t - t);
            t = m.t;
            arcnav::StampedPose p;
            p.t = m.t;
            p.p_world_base = Eigen::Vector3d(pose.x, pose.y, 0.0);
            p.q_world_base = arcnav::ekf::quaternionFromRollPitchYaw(0, 0, pose.yaw);
            out.push_back(p);
        }
        return out;
    }

    /** Position RMSE [m] of an estimate against ground truth, matching each estimate to the nearest truth time. */
    inline double positionRmse(const std::vector<arcnav::StampedPose> &estimate,
                               const std::vector<arcnav::StampedPose> &truth)
    {
        double sum = 0.0;
        std::size_t n = 0, j = 0;
        for (const auto &e : estimate)
        {
            while (j + 1 < truth.size() && std::abs(truth[j + 1].t - e.t) <= std::abs(truth[j].t - e.t))
                ++j;
            if (std::abs(truth[j].t - e.t) > 0.01)
                continue;
            sum += (e.p_world_base - truth[j].p_world_base).squaredNorm();
            ++n;
        }
        return n ? std::sqrt(sum / n) : INFINITY;
    }

    /** The usual config: planar robot, odometry vx, vyaw and the IMU's yaw rate (and roll/pitch ignored). */
    inline const char *planarConfigYaml()
    {
        return R"(frequency: 50
two_d_mode: true
smooth_lagged_data: true
history_length: 2.0
odom0_config: [false, false, false,  false, false, false,
               true,  true,  false,  false, false, true,
               false, false, false]
odom0_twist_rejection_threshold: 5.0
imu0_config: [false, false, false,  false, false, false,
              false, false, false,  false, false, true,
              true,  true,  false]
imu0_remove_gravitational_acceleration: true
imu0_twist_rejection_threshold: 5.0
initial_state: [2.0, 1.2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]
)";
    }
} // namespace stacktest

#endif
