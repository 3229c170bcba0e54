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

// The pieces the demo and the 2D-vs-3D comparison share: the EKF fed by simulator messages, the mapping drive, the
// 2BIT* planning call, the true-world check, pictures.

#ifndef ARCNAV_NAV_INTERNAL_
#define ARCNAV_NAV_INTERNAL_

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <octomap/OcTree.h>

#include "arcnav/ekf/Config.h"
#include "arcnav/ekf/Estimator.h"
#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/common/Image.h"
#include "arcnav/mapping/Mapper.h"
#include "arcnav/mapping/Slice.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/DepthCamera.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "arcnav/sim/DriveScript.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** The EKF (robot_localization style, 2D mode) fed with the simulator's odometry and IMU messages, plus
                the odometry-only dead reckoning for comparison. */
            class EkfTracker
            {
            public:
                EkfTracker(const sim::Pose2 &start);
                /** Fuse the messages the simulator produced since the last call, in time order. */
                void feed(std::vector<sim::OdometryMessage> odometry, std::vector<sim::ImuMessage> imu);
                /** The estimate predicted to \e t (x, y, yaw) and its forward / yaw velocity. */
                sim::Pose2 pose(double t) const;
                double forwardSpeed() const;
                double yawRate() const;
                /** Record the estimate and the dead reckoning at \e t (TUM). */
                void record(double t);
                const std::vector<ekf::TumPose> &ekfTrajectory() const
                {
                    return ekf_;
                }
                const std::vector<ekf::TumPose> &odometryTrajectory() const
                {
                    return odom_;
                }

            private:
                ekf::Estimator estimator_;
                ekf::SensorConfig odomSensor_, imuSensor_;
                double gravity_{9.80665};
                double drX_, drY_, drYaw_, drT_{0.0};
                std::vector<ekf::TumPose> ekf_, odom_;
            };

            /** A simulated robot with sensors, the EKF and the map: one "sense" step does what a robot's drivers and
                mapping node do. */
            struct Robot
            {
                RobotModel model;
                sim::DiffDriveSimulator sim;
                EkfTracker ekf;
                sim::DepthCamera mapCamera, liveCamera;
                std::shared_ptr<octomap::OcTree> tree;
                std::unique_ptr<Mapper> mapper;
                int mapStride{1};   ///< insert every n-th pixel and row of a map frame
                int clearStride{1}; ///< cast the max-range clearing beams at every n-th pixel and row
                double mappingMs{0.0};
                int mappingFrames{0};
                std::size_t mappedPixels{0}, mappedBeams{0}; ///< pixels looked at, beams cast (after discretising)
                bool clearedOnce{false};
                sim::Pose2 lastCleared;

                Robot(const RobotModel &m, const sim::Pose2 &start, std::uint32_t seed, bool downscaled);
                /** Advance the simulator by \e dt holding \e command and fuse the new messages. */
                void step(double dt, const sim::VelocityCommand &command);
                /** The optical frame at the true pose (for rendering) and at the estimated pose (for mapping). */
                Eigen::Isometry3d trueOptical() const;
                Eigen::Isometry3d estimatedOptical() const;
                /** Render a map frame at the true pose and insert it at the EKF's pose; the robot's own volume
                    (unknown voxels inside its cylinder) is marked free. */
                void mapFrame(const sim::World &world);
            };

            /** A scripted mapping drive: turn on the spot a full circle and \e heading more, drive ahead up to
                \e forward metres, turn a full circle and \e lastTurn more. */
            struct MappingDrive
            {
                double heading{0.0}; ///< [rad], relative to the start heading
                double forward{2.5}; ///< [m]
                bool secondTurn{true};
                double lastTurn{0.0}; ///< [rad]
            };
            /** How far (m, at most \e wanted) the robot can drive straight ahead with its footprint plus \e margin
                over free cells of the current map's body-band slice (unknown counts as blocked). */
            double freeAhead(const Robot &robot, double wanted, double margin);
            /** Drive \e drive, inserting a map frame every \e framePeriod seconds; the straight leg goes no farther
                than freeAhead() after the first turn. Returns the metres driven ahead. */
            double mappingDrive(Robot &robot, const sim::World &world, const MappingDrive &drive, double framePeriod,
                                const ProgressFunction &progress);
            /** What one 2BIT* call gave. */
            struct PlanOutcome
            {
                bool solved{false};
                double firstSeconds{0.0}, firstCost{0.0}, finalCost{0.0}, seconds{0.0};
                std::vector<Eigen::Vector2d> path;     ///< interpolated every ~5 cm
                std::vector<Eigen::Vector2d> vertices; ///< the planner's states (its straight segments' ends)
            };

            /** What one timed 2BIT* call gave, in any state space. */
            struct TimedSolve
            {
                bool solved{false};
                double firstSeconds{0.0}, firstCost{0.0}, finalCost{0.0}, seconds{0.0};
                std::shared_ptr<ompl::geometric::PathGeometric> path; ///< the planner's states (null: unsolved)
            };

            /** 2BIT* (path length) from \e start to \e goal: first to the first exact solution (timed), then on for
                the rest of \e budget seconds. */
            TimedSolve solveTimed(const ompl::base::SpaceInformationPtr &si, const ompl::base::ScopedState<> &start,
                                  const ompl::base::ScopedState<> &goal, double budget,
                                  const ProgressFunction &progress);

            /** Plan from (x, y, yaw) to (gx, gy) in \e si (SE(2)) with 2BIT*: first to the first solution (timed),
                then on for the rest of \e budget. */
            PlanOutcome planSE2(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &start,
                                const Eigen::Vector2d &goal, double budget, const ProgressFunction &progress);

            /** The static copy of a world (people removed). */
            sim::World staticCopy(const sim::World &world);

            /** The 2D slice at the depth sensor's height (band +-5 cm; missed voxels reported over the robot's
                height): the map a 2D stack would see. */
            SliceOptions sensorBand(const RobotModel &model);
            /** The robot's own height band, from just above the floor voxels (0.1 m) to its top: every obstacle the
                body can hit, projected to 2D. */
            SliceOptions bodyBand(const RobotModel &model);

            /** " a b c": the file list of a summary's last line. */
            std::string fileList(const std::vector<std::string> &files);

            /** \e v with \e precision decimals. */
            std::string fmt(double v, int precision = 2);

            /** Path length. */
            double length(const std::vector<Eigen::Vector2d> &path);

            /** A picture of \e slice (scaled) and a function mapping world (x, y) to its pixels. */
            struct TopView
            {
                RgbImage image;
                Slice slice;
                int scale;
                Eigen::Vector2d pixel(const Eigen::Vector2d &p_world) const;
                void polyline(const std::vector<Eigen::Vector2d> &path, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                              int thickness);
            };
            TopView makeTopView(const Slice &slice, int scale);

            /** The position error over time, EKF (blue) and odometry only (red); 0 at the bottom, grid every 0.1 m. */
            RgbImage errorPlot(const std::vector<std::pair<double, double>> &ekfError,
                               const std::vector<std::pair<double, double>> &odometryError);
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
