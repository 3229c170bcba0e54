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

// arcnav_sim_record: drives the simulated robot round a loop in a world and records what a real robot would log:
// odometry and IMU CSV (the EKF's input formats), ground truth (TUM), depth frames (PNG) and an EKF config for them.
#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/sim/DepthCamera.h"
#include "arcnav/sim/DepthPng.h"
#include "arcnav/sim/DriveScript.h"
#include "arcnav/common/Messages.h"
#include "arcnav/sim/World.h"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace
{
} // namespace

int main(int argc, char **argv)
{
    CLI::App app{"Record a simulated drive: odometry/IMU CSV, ground-truth TUM, depth PNGs, an EKF config."};
    std::string worldName = "lab", outDir = "sim_out";
    std::vector<double> start;
    double length = -1.0, width = -1.0, turnRadius = 0.4, speed = 0.5, yawRateBias = 0.0, depthPeriod = 1.0;
    int laps = 2;
    unsigned seed = 1;
    bool fullResolution = false;
    app.add_option("--world", worldName, "built-in world (lab, corridor) or a YAML world file")->capture_default_str();
    app.add_option("-o,--out", outDir, "output folder")->capture_default_str();
    app.add_option("--start", start, "start pose x y yaw [m, m, rad] (default: the world's free loop)")->expected(3);
    app.add_option("--length", length, "length of the loop's long straights [m]");
    app.add_option("--width", width, "length of the loop's short straights [m]");
    app.add_option("--turn-radius", turnRadius, "corner radius [m]")->capture_default_str();
    app.add_option("--speed", speed, "driving speed [m/s]")->capture_default_str();
    app.add_option("--laps", laps, "number of laps")->capture_default_str();
    app.add_option("--odom-yaw-rate-bias", yawRateBias, "systematic error of the odometry yaw rate [rad/s]")
        ->capture_default_str();
    app.add_option("--depth-period", depthPeriod, "seconds between depth frames (0: none)")->capture_default_str();
    app.add_flag("--full-resolution", fullResolution, "depth at 848x480 instead of 212x120");
    app.add_option("--seed", seed, "random seed")->capture_default_str();
    CLI11_PARSE(app, argc, argv);

    try
    {
        namespace sim = arcnav::sim;
        const sim::World world = sim::namedWorld(worldName);
        // Loops known to be free in the built-in worlds.
        if (start.empty())
            start = worldName == "corridor" ? std::vector<double>{1.0, 0.6, 0.0} : std::vector<double>{2.0, 1.2, 0.0};
        if (length < 0.0)
            length = worldName == "corridor" ? 4.0 : 4.6;
        if (width < 0.0)
            width = worldName == "corridor" ? 0.0 : 0.5;

        std::filesystem::create_directories(outDir);
        sim::OdometryParams odometry;
        odometry.yawRateBias = yawRateBias;
        sim::DiffDriveSimulator robot(sim::DiffDriveParams(), odometry, sim::ImuParams(),
                                      arcnav::Pose2{start[0], start[1], start[2]}, seed);
        sim::DepthCameraParams cameraParams;
        if (!fullResolution)
            cameraParams.intrinsics = sim::CameraIntrinsics::d455Downscaled();
        const sim::DepthCamera camera(cameraParams);
        const Eigen::Isometry3d T_base_optical = sim::cameraMount(0.2, 0.0, sim::LabDimensions::SENSOR_HEIGHT);

        std::vector<arcnav::OdometryTwist> odometryLog;
        std::vector<arcnav::ImuSample> imuLog;
        const auto script = sim::roundedRectangle(length, width, turnRadius, speed, laps);
        double total = 0.0;
        for (const auto &c : script)
            total += c.duration;
        std::cerr << "world '" << world.name << "': driving " << laps << " lap(s), " << total << " s simulated\n";

        sim::World staticWorld = world;
        staticWorld.people.clear();
        int frames = 0, collisions = 0, personContacts = 0;
        double nextFrame = 0.0, renderSeconds = 0.0;
        const double step = 0.05;
        double elapsed = 0.0;
        for (const auto &c : script)
            for (double t = 0.0; t < c.duration - 1e-9; t += step)
            {
                robot.advance(std::min(step, c.duration - t), c.command);
                elapsed = robot.time();
                const arcnav::Pose2 pose = robot.pose();
                const double radius = robot.robotParams().bodyRadius, height = robot.robotParams().bodyHeight;
                if (staticWorld.collides(pose.x, pose.y, radius, 0.0, height))
                    ++collisions;
                else if (world.collides(pose.x, pose.y, radius, 0.0, height, elapsed))
                    ++personContacts;
                if (depthPeriod > 0.0 && elapsed >= nextFrame)
                {
                    const auto t0 = std::chrono::steady_clock::now();
                    const arcnav::DepthImage image =
                        camera.render(world, robot.T_world_base() * T_base_optical, elapsed);
                    renderSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                    char name[64];
                    std::snprintf(name, sizeof(name), "depth_%04d", frames++);
                    sim::writeDepthPng(outDir + "/" + name + ".png", image, sim::DepthPngFormat::Preview8,
                                       cameraParams.maxRange);
                    sim::writeDepthPng(outDir + "/" + name + "_mm.png", image, sim::DepthPngFormat::Millimetres16);
                    nextFrame += depthPeriod;
                    if (frames % 10 == 1)
                        std::fprintf(stderr, "  t = %6.1f / %.1f s, %d depth frame(s)\n", elapsed, total, frames);
                }
                for (const auto &m : robot.takeOdometry())
                    odometryLog.push_back(m);
                for (const auto &m : robot.takeImu())
                    imuLog.push_back(m);
            }
        arcnav::ekf::writeOdometryCsv(outDir + "/odom.csv", odometryLog);
        arcnav::ekf::writeImuCsv(outDir + "/imu.csv", imuLog);
        writeTum(outDir + "/ground_truth.tum", robot.groundTruth());
        std::ofstream config(outDir + "/ekf.yaml");
        config << "# EKF config for this recording (robot_localization key names); run:\n"
               << "#   arcnav_ekf_fuse " << outDir << "/ekf.yaml -o " << outDir << "/ekf.tum\n"
               << "frequency: 50\ntwo_d_mode: true\nsmooth_lagged_data: true\nhistory_length: 1.0\n"
               << "initial_state: [" << start[0] << ", " << start[1] << ", 0, 0, 0, " << start[2]
               << ", 0, 0, 0, 0, 0, 0, 0, 0, 0]\n"
               << "odom0: odom.csv\n"
               << "odom0_config: [false, false, false, false, false, false, true, true, false, false, false, true, "
                  "false, false, false]\n"
               << "odom0_twist_rejection_threshold: 5.0\n"
               << "imu0: imu.csv\n"
               << "imu0_config: [false, false, false, false, false, false, false, false, false, false, false, true, "
                  "true, true, false]\n"
               << "imu0_remove_gravitational_acceleration: true\n"
               << "imu0_twist_rejection_threshold: 5.0\n";
        std::cerr << "wrote " << odometryLog.size() << " odometry and " << imuLog.size() << " IMU messages, "
                  << robot.groundTruth().size() << " ground-truth poses and " << frames << " depth frames to " << outDir
                  << "/";
        if (frames)
            std::cerr << " (" << 1000.0 * renderSeconds / frames << " ms per depth frame)";
        std::cerr << "\n";
        if (collisions)
            std::cerr << "warning: the robot overlapped a static obstacle at " << collisions << " step(s) of 50 ms\n";
        if (personContacts)
            std::cerr << "note: the (open-loop) robot and a person overlapped at " << personContacts
                      << " step(s) of 50 ms; nobody avoids anybody in a recording\n";
    }
    catch (const std::exception &e)
    {
        std::cerr << "error: " << e.what() << '\n';
        return 1;
    }
    return 0;
}
