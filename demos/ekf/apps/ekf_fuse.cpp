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

// arcnav_ekf_fuse: robot_localization-style EKF over recorded CSV sensor files; writes a TUM trajectory.
#include "arcnav/ekf/OfflineFusion.h"
#include "arcnav/ekf/TrajectoryError.h"
#ifdef ARCNAV_HAVE_CAIRO
#include "TrajectoryPlot.h"
#endif

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char **argv)
{
    CLI::App app{"Fuse odometry and IMU CSV files with the ARC Nav EKF; write the estimate as a TUM trajectory."};
    std::string configPath, outputPath = "ekf.tum", truthPath, plotPath;
    std::vector<std::string> odometry, imu;
    app.add_option("config", configPath, "YAML config with robot_localization keys")->required();
    app.add_option("-o,--output", outputPath, "TUM trajectory to write")->capture_default_str();
    app.add_option("--odom", odometry, "odometry CSV files overriding odom0, odom1, ... of the config");
    app.add_option("--imu", imu, "IMU CSV files overriding imu0, imu1, ... of the config");
    app.add_option("--truth", truthPath, "ground-truth TUM trajectory: print the position and yaw RMSE against it");
#ifdef ARCNAV_HAVE_CAIRO
    app.add_option("--plot", plotPath, "with --truth: write a PNG of the top view and the error over time");
#endif
    CLI11_PARSE(app, argc, argv);

    try
    {
        arcnav::ekf::EkfConfig config = arcnav::ekf::loadConfig(configPath);
        for (const std::string &w : config.warnings)
            std::cerr << "warning: " << configPath << ": " << w << '\n';
        std::size_t nOdom = 0, nImu = 0;
        for (arcnav::ekf::SensorConfig &s : config.sensors)
        {
            if (s.type == arcnav::ekf::SensorType::Odometry && nOdom < odometry.size())
                s.path = odometry[nOdom++];
            else if (s.type == arcnav::ekf::SensorType::Imu && nImu < imu.size())
                s.path = imu[nImu++];
        }
        std::cerr << "fusing " << config.sensors.size() << " sensor(s) ...\n";
        const arcnav::ekf::FusionResult result = arcnav::ekf::fuseFiles(config);
        arcnav::writeTum(outputPath, result.poses);
        std::cerr << "wrote " << result.poses.size() << " poses to " << outputPath << " (fused "
                  << result.statistics.fused << ", rejected " << result.statistics.rejected << ", late re-filtered "
                  << result.statistics.refiltered << ", late dropped " << result.statistics.droppedLate << ")\n";
        if (!truthPath.empty())
        {
            const std::vector<arcnav::StampedPose> truth = arcnav::readTum(truthPath);
            const arcnav::ekf::TrajectoryError error = arcnav::ekf::compareTrajectories(result.poses, truth);
            std::cout << "position RMSE " << error.positionRmse << " m (max " << error.positionMax << " m), yaw RMSE "
                      << error.yawRmse << " rad over " << error.errors.size() << " poses\n";
#ifdef ARCNAV_HAVE_CAIRO
            if (!plotPath.empty())
            {
                arcnav::ekf::plotTrajectoryError(plotPath, result.poses, truth, error);
                std::cerr << "wrote " << plotPath << "\n";
            }
#endif
        }
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
