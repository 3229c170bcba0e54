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

#include "Robot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "DriveFrames.h"
#include "Format.h"
#include "Timing.h"
#include "Safety.h"
#include "WorldContact.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                sim::DepthCameraParams cameraParams(bool downscaled)
                {
                    sim::DepthCameraParams p;
                    p.intrinsics = downscaled ? sim::CameraIntrinsics::d455Downscaled() : sim::CameraIntrinsics::d455();
                    return p;
                }

                sim::DiffDriveParams bodyParams(const RobotModel &m)
                {
                    sim::DiffDriveParams p;
                    p.bodyRadius = m.radius;
                    p.bodyHeight = m.height;
                    return p;
                }

                /** Wheel odometry with a systematic yaw-rate error (uneven wheel wear, slip in turns), as the EKF
                    test drives use; the IMU's gyro corrects it. */
                sim::OdometryParams biasedOdometry()
                {
                    sim::OdometryParams p;
                    p.yawRateBias = 0.02;
                    return p;
                }

                /** Hidden space at the map's 5 cm for the voxel layers that \e body (at z = 0) can touch. */
                HiddenSpace hiddenSpace(const RobotModel::Extent &body)
                {
                    const double resolution = 0.05;
                    return HiddenSpace(resolution, body.zMin - 0.5 * resolution, body.zMax + 0.5 * resolution);
                }

                Eigen::Isometry3d baseTransform(const Pose2 &p)
                {
                    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                    T.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
                    T.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
                    return T;
                }
            } // namespace

            std::uint64_t Neighbourhood::key(long i, long j)
            {
                return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint64_t(std::uint32_t(j));
            }

            void Neighbourhood::add(const Eigen::Vector2d &p)
            {
                if ((p - last_).norm() < 0.5 * cell)
                    return;
                last_ = p;
                const long i0 = long(std::floor((p.x() - reach_) / cell)),
                           i1 = long(std::floor((p.x() + reach_) / cell));
                const long j0 = long(std::floor((p.y() - reach_) / cell)),
                           j1 = long(std::floor((p.y() + reach_) / cell));
                for (long i = i0; i <= i1; ++i)
                    for (long j = j0; j <= j1; ++j)
                        if ((Eigen::Vector2d((i + 0.5) * cell, (j + 0.5) * cell) - p).norm() <= reach_)
                            cells_.insert(key(i, j));
            }

            bool Neighbourhood::near(double x, double y) const
            {
                return cells_.count(key(long(std::floor(x / cell)), long(std::floor(y / cell)))) != 0;
            }

            Robot::Robot(const RobotModel &m, const Pose2 &start, std::uint32_t seed, bool downscaled, double reach)
                : model(m), sim(bodyParams(m), biasedOdometry(), sim::ImuParams(), start, seed), ekf(start),
                  mapCamera(cameraParams(downscaled)), liveCamera(cameraParams(true)),
                  hidden(hiddenSpace(m.planningExtent())), visited(reach)
            {
                SensorModel sensor;
                sensor.resolution = hidden.resolution();
                sensor.maxRange = mapCamera.params().maxRange;
                // The floor the robot drives on is not an obstacle (a floor exactly on a voxel boundary puts half
                // its returns in the layer above it); one voxel of tolerance.
                sensor.groundFilterDistance = sensor.resolution;
                sensor.groundHeight = RobotModel::floorHeight;
                tree = makeMap(sensor);
                mapper = std::make_unique<Mapper>(*tree, sensor);
            }

            std::string Robot::silentSensor(double t) const
            {
                if (t - ekf.odometryGuard().lastAccepted() > silentAfter)
                    return "odometry";
                if (t - ekf.imuGuard().lastAccepted() > silentAfter)
                    return "IMU";
                return "";
            }

            void Robot::step(double dt, const VelocityCommand &wanted, const std::string &blindFor)
            {
                VelocityCommand command = wanted;
                if (safety && world)
                {
                    const double now = sim.time();
                    const Pose2 at = ekf.pose(now);
                    safety->sense(now, sim.pose(), at, ekf.yawRate(), *world, *tree,
                                  mapChanges ? &*mapChanges : nullptr);
                    const std::string blind = blindFor.empty() ? silentSensor(now) : blindFor;
                    command = blind.empty() ? safety->filter(now, at, {ekf.forwardSpeed(), ekf.yawRate()}, wanted)
                                            : safety->hold(now, wanted, blind + " silent");
                }
                ekf.command(sim.time(), command);
                sim.advance(dt, command);
                const double t = sim.time();
                std::vector<OdometryTwist> odometry = sim.takeOdometry();
                std::vector<ImuSample> imu = sim.takeImu();
                faults.apply(odometry, t);
                faults.apply(imu, t);
                ekf.feed(std::move(odometry), std::move(imu), t,
                         [this, t](const std::string &what)
                         {
                             if (report)
                                 report(t, what);
                         });
                ekf.record(t);
                if (people)
                    people->check(sim.pose().x, sim.pose().y, sim.velocity().v, t);
                if (frames)
                    frames->record(*this, followed);
            }

            Eigen::Isometry3d Robot::trueOptical() const
            {
                return baseTransform(sim.pose()) * sim::cameraMount(model.cameraForward, 0.0, model.cameraHeight);
            }

            Eigen::Isometry3d Robot::estimatedOptical() const
            {
                return baseTransform(ekf.pose(sim.time())) *
                       sim::cameraMount(model.cameraForward, 0.0, model.cameraHeight);
            }

            void Robot::mapFrame(const sim::World &world)
            {
                DepthImage frame = mapCamera.render(world, trueOptical(), sim.time());
                if (!acceptFrame(frame, sim.time(), mapCamera, "map camera"))
                    return;
                const auto t0 = Clock::now();
                const auto &k = mapCamera.params().intrinsics;
                // What moves does not become a static obstacle: the pixels on moving tracks are left out.
                if (safety)
                    safety->mask(frame, k.fx, k.fy, k.cx, k.cy, estimatedOptical(), sim.time());
                // The camera's pixel rays run through pixel centres (u + 0.5 - cx): the mapper's pinhole model with
                // the principal point half a pixel back.
                const Intrinsics K{k.fx, k.fy, k.cx - 0.5, k.cy - 0.5};
                mapper->recordChanges(mapChanges ? &*mapChanges : nullptr);
                const InsertStats stats = mapper->insertDepthImage(frame, K, estimatedOptical(), mapping);
                hidden.addView(frame, K, estimatedOptical(), mapCamera.params().maxRange);
                const Pose2 at = ekf.pose(sim.time());
                visited.add(Eigen::Vector2d(at.x, at.y));
                mappedPixels += stats.pixels;
                mappedBeams += stats.beams;
                clearOwnVolume();
                if (mapChanges && mapChanges->size() > maxMapChanges)
                {
                    *mapChanges = MapChanges();
                    mapChangesLost = true;
                }
                mappingMs += 1e3 * secondsSince(t0);
                ++mappingFrames;
            }

            bool Robot::acceptFrame(DepthImage &frame, double t, const sim::DepthCamera &camera, const char *name)
            {
                if (!faults.apply(frame, t))
                    return false;
                const DepthFrameCheck c = checkDepthFrame(frame, camera.params().maxRange);
                auto once = [&](bool &reported, const std::string &what)
                {
                    if (!reported && report)
                        report(t, std::string(name) + ": " + what + "; further ones are counted, not reported");
                    reported = true;
                };
                if (!c.usable())
                {
                    ++framesRejected;
                    const bool saturated = c.beyondRange >= c.noData;
                    const double share = 100.0 * double(saturated ? c.beyondRange : c.noData) / double(c.pixels);
                    once(saturated ? reportedSaturated_ : reportedNoData_,
                         "rejected a depth frame " +
                             std::string(saturated ? "beyond the sensor's range" : "without data") + " on " +
                             fmt(share, 0) + " % of its pixels" +
                             (saturated ? " (saturated: it would clear the map through the walls)" : ""));
                    return false;
                }
                if (c.noData > 0)
                {
                    pixelsWithoutData += c.noData;
                    once(reportedPixels_, "a depth frame with " + std::to_string(c.noData) +
                                              " pixels without data: those pixels are skipped");
                }
                return true;
            }

            void Robot::clearOwnVolume()
            {
                // The robot stands here, so the unknown voxels of its own volume are free. Only unknown ones: a wrong
                // estimate must not erase obstacles the camera has seen.
                const Pose2 p = ekf.pose(sim.time());
                if (clearedOnce && std::hypot(p.x - lastCleared.x, p.y - lastCleared.y) < 0.02)
                    return;
                clearedOnce = true;
                lastCleared = p;
                // From the floor layer (the margin takes the body's bottom into it) to the planning body's top, out
                // to its widest sphere, with its margin and a voxel: the robot's own pose is free to plan from.
                const RobotModel::Extent body = model.planningExtent();
                const double res = tree->getResolution(), r = body.radius + model.planningMargin + res;
                for (double z = 0.5 * res; z < body.zMax + model.planningMargin + res; z += res)
                    for (double dx = -r; dx <= r; dx += res)
                        for (double dy = -r; dy <= r; dy += res)
                        {
                            if (dx * dx + dy * dy > r * r)
                                continue;
                            const octomap::point3d q(float(p.x + dx), float(p.y + dy), float(z));
                            octomap::OcTreeKey key;
                            if (!tree->coordToKeyChecked(q, key) || tree->search(key))
                                continue;
                            const octomap::OcTreeNode *n = tree->updateNode(key, false);
                            if (mapChanges)
                                mapChanges->push_back({key, false, 0.0f, n->getLogOdds()});
                        }
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
