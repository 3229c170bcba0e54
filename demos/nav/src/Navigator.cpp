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

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/EkfInput.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <map>
#include <fstream>
#include <limits>
#include <sstream>

#include <sys/resource.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/bitstar2/BITstar2.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Error.h"
#include "arcnav/control/BlockageMonitor.h"
#include "arcnav/control/LocalObstacleGrid.h"
#include "arcnav/control/RegulatedPurePursuit.h"
#include "arcnav/ekf/TrajectoryError.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/sim/Trajectory.h"
#include "arcnav/world/FclEngine.h"
#include "arcnav/world/StateSpaces.h"
#include "Internal.h"

#ifdef ARCNAV_NAV_HAVE_SMOOTHER
#include "arcnav/smoother/DistanceGrid2D.h"
#include "arcnav/smoother/PathSmoother.h"
#endif

namespace arcnav
{
    namespace nav
    {
        using Clock = std::chrono::steady_clock;
        static double secondsSince(Clock::time_point t0)
        {
            return std::chrono::duration<double>(Clock::now() - t0).count();
        }

        Body RobotModel::planningBody() const
        {
            // Each sphere of radius R covers the cylinder of radius r over +-sqrt(R^2 - r^2) = +-0.199 m of its centre.
            return Body::sphereSet({{{0.0, 0.0, 0.42}, 0.36}, {{0.0, 0.0, 0.81}, 0.36}});
        }

        sim::World loadSimWorld(const std::string &name, const std::string &what)
        {
            try
            {
                const auto builtins = sim::builtinWorldNames();
                if (std::find(builtins.begin(), builtins.end(), name) == builtins.end() &&
                    !std::filesystem::exists(name))
                    throw Error(what, "world",
                                "expected 'lab', 'corridor' or an existing world YAML file, got '" + name + "'");
                return sim::namedWorld(name);
            }
            catch (const sim::WorldError &e)
            {
                throw Error(what, "world file", e.what());
            }
        }

        namespace detail
        {
            EkfTracker::EkfTracker(const sim::Pose2 &start) : drX_(start.x), drY_(start.y), drYaw_(start.yaw)
            {
                ekf::FilterParams params;
                params.twoDMode = true;
                params.smoothLaggedData = true;
                params.historyLength = 1.0;
                params.initialState(ekf::StateIndex(0)) = start.x;
                params.initialState(ekf::StateIndex(1)) = start.y;
                params.initialState(ekf::StateIndex(5)) = start.yaw;
                estimator_ = ekf::Estimator(params);
                // The planar config of doc/stack.md: odometry vx, vy, vyaw; the IMU's yaw rate and acceleration.
                odomSensor_.name = "odom0";
                odomSensor_.type = ekf::SensorType::Odometry;
                odomSensor_.mask = {};
                odomSensor_.mask[6] = odomSensor_.mask[7] = odomSensor_.mask[11] = true;
                odomSensor_.twistRejectionThreshold = 5.0;
                imuSensor_.name = "imu0";
                imuSensor_.type = ekf::SensorType::Imu;
                imuSensor_.mask = {};
                imuSensor_.mask[11] = imuSensor_.mask[12] = imuSensor_.mask[13] = true;
                imuSensor_.twistRejectionThreshold = 5.0;
                imuSensor_.removeGravitationalAcceleration = true;
            }

            void EkfTracker::feed(std::vector<sim::OdometryMessage> odometry, std::vector<sim::ImuMessage> imu)
            {
                std::vector<ekf::Measurement> measurements;
                for (const auto &m : odometry)
                {
                    if (auto z = ekf::toMeasurement(sim::toEkf(m), odomSensor_, true))
                        measurements.push_back(*z);
                    // Dead reckoning (midpoint heading), what odometry alone reports.
                    const double dt = m.t - drT_;
                    drT_ = m.t;
                    drYaw_ += 0.5 * m.w_base.z() * dt;
                    drX_ += m.v_base.x() * dt * std::cos(drYaw_);
                    drY_ += m.v_base.x() * dt * std::sin(drYaw_);
                    drYaw_ += 0.5 * m.w_base.z() * dt;
                }
                const ekf::StateVector &x = estimator_.state();
                for (const auto &m : imu)
                {
                    for (auto &z : ekf::toMeasurements(sim::toEkf(m), imuSensor_, true, gravity_,
                                                       Eigen::Vector3d(x(3), x(4), x(5))))
                        measurements.push_back(z);
                }
                std::stable_sort(measurements.begin(), measurements.end(),
                                 [](const ekf::Measurement &a, const ekf::Measurement &b) { return a.time < b.time; });
                for (const auto &z : measurements)
                    estimator_.addMeasurement(z);
            }

            sim::Pose2 EkfTracker::pose(double t) const
            {
                if (!estimator_.initialized())
                    return {drX_, drY_, drYaw_};
                const ekf::StateVector x = estimator_.predictedState(t);
                return {x(0), x(1), x(5)};
            }

            double EkfTracker::forwardSpeed() const
            {
                return estimator_.initialized() ? estimator_.state()(6) : 0.0;
            }

            double EkfTracker::yawRate() const
            {
                return estimator_.initialized() ? estimator_.state()(11) : 0.0;
            }

            void EkfTracker::record(double t)
            {
                const sim::Pose2 p = pose(t);
                ekf::TumPose e;
                e.t = t;
                e.p_world_base = Eigen::Vector3d(p.x, p.y, 0.0);
                e.q_world_base = ekf::quaternionFromRollPitchYaw(0, 0, p.yaw);
                ekf_.push_back(e);
                ekf::TumPose o;
                o.t = t;
                o.p_world_base = Eigen::Vector3d(drX_, drY_, 0.0);
                o.q_world_base = ekf::quaternionFromRollPitchYaw(0, 0, drYaw_);
                odom_.push_back(o);
            }

            static sim::DepthCameraParams cameraParams(bool downscaled)
            {
                sim::DepthCameraParams p;
                p.intrinsics = downscaled ? sim::CameraIntrinsics::d455Downscaled() : sim::CameraIntrinsics::d455();
                return p;
            }

            Robot::Robot(const RobotModel &m, const sim::Pose2 &start, std::uint32_t seed, bool downscaled)
                : model(m), sim(
                                [&]
                                {
                                    sim::DiffDriveParams p;
                                    p.bodyRadius = m.radius;
                                    p.bodyHeight = m.height;
                                    return p;
                                }(),
                                []
                                {
                                    // Wheel odometry with a systematic yaw-rate error (uneven wheel wear, slip in
                                    // turns), as the EKF test drives use; the IMU's gyro corrects it.
                                    sim::OdometryParams p;
                                    p.yawRateBias = 0.02;
                                    return p;
                                }(),
                                sim::ImuParams(), start, seed),
                  ekf(start), mapCamera(cameraParams(downscaled)), liveCamera(cameraParams(true))
            {
                SensorModel sensor;
                sensor.resolution = 0.05;
                sensor.maxRange = mapCamera.params().maxRange;
                // The floor the robot drives on is not an obstacle (a floor exactly on a voxel boundary puts half
                // its returns in the layer above it); one voxel of tolerance.
                sensor.groundFilterDistance = sensor.resolution;
                sensor.groundHeight = RobotModel::floorHeight;
                tree = makeMap(sensor);
                mapper = std::make_unique<Mapper>(*tree, sensor);
            }

            void Robot::step(double dt, const sim::VelocityCommand &command)
            {
                sim.advance(dt, command);
                ekf.feed(sim.takeOdometry(), sim.takeImu());
                ekf.record(sim.time());
            }

            static Eigen::Isometry3d baseTransform(const sim::Pose2 &p)
            {
                Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                T.translation() = Eigen::Vector3d(p.x, p.y, 0.0);
                T.linear() = Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
                return T;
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
                const DepthImage frame = mapCamera.render(world, trueOptical(), sim.time());
                const auto t0 = Clock::now();
                // Every pixel with a return (with mapStride n > 1: every n-th pixel and row), along the camera's
                // own pixel rays. A pixel that reports nothing within range (+inf, REP 117) is a max-range beam
                // that clears free space, as costmaps' "infinite ray" clearing does: over the walls of a room
                // without a ceiling, or down a corridor whose end is out of range just above the floor (without
                // them the layer just below the camera would stay unknown beyond 2.4 m, where the floor returns
                // that cross it end). Those synthetic beams are cast at every clearStride-th pixel and row (full
                // resolution: every 2nd, 2.8 cm apart at the 6 m range, still several per 5 cm voxel). Any other
                // missing return (-inf: closer than the minimum range, NaN or 0: no reading) clears nothing: the
                // obstacle may be right in front of the camera.
                const int stride = std::max(1, mapStride), clear = std::max(stride, clearStride);
                const double far = 2.0 * mapCamera.params().maxRange;
                // Returns are discretised to their end voxel first, as OctoMap's insertPointCloud(..., discretize =
                // true) does: the hundreds of pixels that end in the same 5 cm floor voxel near the robot cast one
                // beam (to the voxel's centre) instead of hundreds of nearly identical ones.
                const Eigen::Isometry3d T_world_optical = estimatedOptical(),
                                        T_optical_world = T_world_optical.inverse();
                octomap::KeySet ends;
                PointCloud points;
                for (int v = 0; v < frame.height; v += stride)
                    for (int u = 0; u < frame.width; u += stride)
                    {
                        const float d = frame.at(u, v);
                        ++mappedPixels;
                        if (std::isfinite(d) && d > 0.0f)
                        {
                            const Eigen::Vector3d p_world = T_world_optical * (mapCamera.ray_optical(u, v) * double(d));
                            const octomap::OcTreeKey key = tree->coordToKey(
                                octomap::point3d(float(p_world.x()), float(p_world.y()), float(p_world.z())));
                            if (ends.insert(key).second)
                            {
                                const octomap::point3d c = tree->keyToCoord(key);
                                points.push_back(T_optical_world * Eigen::Vector3d(c.x(), c.y(), c.z()));
                            }
                        }
                        else if (d == std::numeric_limits<float>::infinity() && u % clear == 0 && v % clear == 0)
                            points.push_back(mapCamera.ray_optical(u, v) * far);
                    }
                mappedBeams += points.size();
                mapper->insertPointCloud(points, T_world_optical);
                // The robot stands here, so the unknown voxels of its own volume are free. Only unknown ones: a wrong
                // estimate must not erase obstacles the camera has seen.
                const sim::Pose2 p = ekf.pose(sim.time());
                if (clearedOnce && std::hypot(p.x - lastCleared.x, p.y - lastCleared.y) < 0.02)
                {
                    mappingMs += 1e3 * secondsSince(t0);
                    ++mappingFrames;
                    return;
                }
                clearedOnce = true;
                lastCleared = p;
                const double res = tree->getResolution(), r = 0.36 + res;
                for (double z = 0.5 * res + 0.05; z < 1.2; z += res)
                    for (double dx = -r; dx <= r; dx += res)
                        for (double dy = -r; dy <= r; dy += res)
                        {
                            if (dx * dx + dy * dy > r * r)
                                continue;
                            const octomap::point3d q(float(p.x + dx), float(p.y + dy), float(z));
                            if (!tree->search(q))
                                tree->updateNode(q, false);
                        }
                mappingMs += 1e3 * secondsSince(t0);
                ++mappingFrames;
            }

            double freeAhead(const Robot &robot, double wanted, double margin)
            {
                const sim::Pose2 p = robot.ekf.pose(robot.sim.time());
                const Slice slice = makeSlice(*robot.tree, bodyBand(robot.model));
                const double r = robot.model.radius + margin, step = slice.resolution;
                const Eigen::Vector2d at(p.x, p.y), ahead(std::cos(p.yaw), std::sin(p.yaw));
                // The disc must be free at every step: unknown counts as blocked. The robot's own disc is free
                // (mapFrame marks it), so the walk starts one step out.
                auto discFree = [&](const Eigen::Vector2d &c)
                {
                    for (double dx = -r; dx <= r; dx += 0.5 * step)
                        for (double dy = -r; dy <= r; dy += 0.5 * step)
                        {
                            int cx = 0, cy = 0;
                            if (dx * dx + dy * dy > r * r)
                                continue;
                            if (!slice.cellOf(c.x() + dx, c.y() + dy, cx, cy) || slice.at(cx, cy) != 0)
                                return false;
                        }
                    return true;
                };
                double free = 0.0;
                for (double s = step; s <= wanted + 1e-9; s += step)
                {
                    if (!discFree(at + s * ahead))
                        break;
                    free = s;
                }
                return free;
            }

            double mappingDrive(Robot &robot, const sim::World &world, const MappingDrive &drive, double framePeriod,
                                const ProgressFunction &progress)
            {
                const double dt = 0.05, w = 1.0, v = 0.5;
                const double firstTurn = (2.0 * M_PI + drive.heading) / w, lastTurn = (2.0 * M_PI + drive.lastTurn) / w;
                const double total = firstTurn + 0.5 + drive.forward / v + (drive.secondTurn ? lastTurn : 0.0) + 1.0;
                double nextFrame = robot.sim.time();
                const double t0 = robot.sim.time();
                robot.mapFrame(world);
                nextFrame += framePeriod;
                auto run = [&](double duration, const sim::VelocityCommand &command)
                {
                    // Whole steps: the simulator advances in physics steps of 1 ms and ignores less.
                    const int steps = std::max(1, int(std::lround(duration / dt)));
                    for (int k = 0; k < steps; ++k)
                    {
                        robot.step(dt, command);
                        if (robot.sim.time() >= nextFrame - 1e-9)
                        {
                            robot.mapFrame(world);
                            nextFrame += framePeriod;
                            if (progress)
                                progress("mapping", std::min(1.0, (robot.sim.time() - t0) / total));
                        }
                    }
                };
                run(firstTurn, {0.0, w});
                run(0.5, {0.0, 0.0});
                // Ahead only as far as the map seen from here shows free for the robot and a margin.
                const double forward = freeAhead(robot, drive.forward, 0.15);
                if (forward > 0.0)
                    run(forward / v, {v, 0.0});
                if (drive.secondTurn)
                    run(lastTurn, {0.0, w});
                run(1.0, {0.0, 0.0});
                return forward;
            }

            TimedSolve solveTimed(const ompl::base::SpaceInformationPtr &si, const ompl::base::ScopedState<> &start,
                                  const ompl::base::ScopedState<> &goal, double budget,
                                  const ProgressFunction &progress)
            {
                TimedSolve out;
                auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
                pdef->setStartAndGoalStates(start, goal);
                pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si));
                auto planner = std::make_shared<ompl::geometric::BITstar2>(si);
                planner->setProblemDefinition(pdef);
                planner->setup();
                const auto t0 = Clock::now();
                auto timed = [&](double limit)
                {
                    return ompl::base::PlannerTerminationCondition(
                        [t0, limit, &progress, budget]
                        {
                            const double t = secondsSince(t0);
                            if (progress)
                                progress("planning", t / budget);
                            return t >= limit;
                        });
                };
                planner->solve(ompl::base::plannerOrTerminationCondition(
                    timed(budget), ompl::base::exactSolnPlannerTerminationCondition(pdef)));
                if (!pdef->hasExactSolution())
                {
                    out.seconds = secondsSince(t0);
                    return out;
                }
                out.solved = true;
                out.firstSeconds = secondsSince(t0);
                const auto objective = pdef->getOptimizationObjective();
                out.firstCost = pdef->getSolutionPath()->cost(objective).value();
                if (out.firstSeconds < budget)
                    planner->solve(timed(budget));
                out.seconds = secondsSince(t0);
                out.path = std::make_shared<ompl::geometric::PathGeometric>(
                    *pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
                out.finalCost = out.path->cost(objective).value();
                return out;
            }

            PlanOutcome planSE2(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector3d &start,
                                const Eigen::Vector2d &goal, double budget, const ProgressFunction &progress)
            {
                ompl::base::ScopedState<ompl::base::SE2StateSpace> s(si), g(si);
                s->setXY(start.x(), start.y());
                s->setYaw(start.z());
                g->setXY(goal.x(), goal.y());
                g->setYaw(std::atan2(goal.y() - start.y(), goal.x() - start.x()));
                const TimedSolve r = solveTimed(si, s, g, budget, progress);
                PlanOutcome out;
                out.solved = r.solved;
                out.firstSeconds = r.firstSeconds;
                out.firstCost = r.firstCost;
                out.finalCost = r.finalCost;
                out.seconds = r.seconds;
                if (!r.solved)
                    return out;
                auto xy = [](const ompl::base::State *state)
                {
                    const auto *st = state->as<ompl::base::SE2StateSpace::StateType>();
                    return Eigen::Vector2d(st->getX(), st->getY());
                };
                ompl::geometric::PathGeometric path = *r.path;
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    out.vertices.push_back(xy(path.getState(i)));
                path.interpolate(std::max<unsigned int>(path.getStateCount(), unsigned(path.length() / 0.05) + 2));
                for (std::size_t i = 0; i < path.getStateCount(); ++i)
                    out.path.push_back(xy(path.getState(i)));
                return out;
            }

            sim::World staticCopy(const sim::World &world)
            {
                sim::World w = world;
                w.people.clear();
                return w;
            }

            double length(const std::vector<Eigen::Vector2d> &path)
            {
                double l = 0.0;
                for (std::size_t i = 1; i < path.size(); ++i)
                    l += (path[i] - path[i - 1]).norm();
                return l;
            }
        } // namespace detail

        using namespace detail;

        namespace
        {
            struct WorldDefaults
            {
                sim::Pose2 start;
                Eigen::Vector2d goal;
            };

            WorldDefaults defaultsFor(const std::string &name, const sim::World &world)
            {
                if (name == "lab")
                    return {{2.0, 1.2, 0.0}, {7.0, 4.2}};
                if (name == "corridor")
                    return {{1.0, 1.0, 0.0}, {8.0, 1.2}};
                const auto b = world.bounds();
                return {{b.first.x() + 1.0, b.first.y() + 1.0, 0.0}, {b.first.x() + 4.0, b.first.y() + 1.0}};
            }

            /** The mapping drive: the lab's heads 0.3 rad left, into the room (the drive its results were measured
                with); any other world's towards the goal, so that the goal comes within the camera's range. */
            MappingDrive mappingDriveFor(const std::string &name, const sim::Pose2 &start, const Eigen::Vector2d &goal)
            {
                MappingDrive drive;
                drive.forward = 2.5;
                if (name == "lab")
                {
                    drive.heading = drive.lastTurn = 0.3;
                    return drive;
                }
                drive.heading =
                    std::remainder(std::atan2(goal.y() - start.y, goal.x() - start.x) - start.yaw, 2.0 * M_PI);
                return drive;
            }

            /** The planning world of the current map (distance field rebuilt). */
            World buildPlanningWorld(const octomap::OcTree &tree, const Body &body, const ProgressFunction &progress)
            {
                WorldOptions options;
                options.engine = EngineKind::Fast;
                options.unknown = UnknownPolicy::Occupied;
                options.field.progress = [&progress](double f)
                {
                    if (progress)
                        progress("distance field", f);
                };
                return makeWorld(tree, body, SpaceKind::SE2, options);
            }

            Eigen::Isometry3d bodyPose(double x, double y)
            {
                Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
                T.translation() = Eigen::Vector3d(x, y, 0.0);
                return T;
            }

            control::Path toControlPath(const std::vector<Eigen::Vector2d> &points)
            {
                control::Path path;
                for (std::size_t i = 0; i < points.size(); ++i)
                {
                    const Eigen::Vector2d d =
                        i + 1 < points.size() ? points[i + 1] - points[i] : points[i] - points[i > 0 ? i - 1 : 0];
                    path.push_back({points[i].x(), points[i].y(), std::atan2(d.y(), d.x())});
                }
                return path;
            }

            /** Plan + smooth on the current map: the one call the orchestration makes when it decides to (re)plan. */
            struct PlanAndSmooth
            {
                PlanOutcome plan;
                std::vector<Eigen::Vector2d> smoothed;
                bool smoothedOk{false};
                std::size_t reverted{0};
                double curvatureBefore{0.0}, curvatureAfter{0.0};
                double maxCurvatureBefore{0.0}, maxCurvatureAfter{0.0}, turningBefore{0.0}, turningAfter{0.0};
                double smoothMs{0.0};
                double minMapClearance{0.0};
                double minBandClearance{-1.0}; ///< robot edge to the mapped obstacles of its height band (< 0: none)
                std::size_t fieldBytes{0};
            };

            PlanAndSmooth planAndSmooth(const World &world, const octomap::OcTree &tree, const RobotModel &model,
                                        const sim::Pose2 &from, const Eigen::Vector2d &goal, double budget,
                                        const ProgressFunction &progress, const LogFunction &log)
            {
                PlanAndSmooth out;
                const Body body = model.planningBody();
                if (!world.engine->isFree(bodyPose(from.x, from.y)) && log)
                    log("the start pose (" + fmt(from.x) + ", " + fmt(from.y) +
                        ") is not free in the map; 2BIT* will report no solution");
                out.plan = planSE2(world.si, Eigen::Vector3d(from.x, from.y, from.yaw), goal, budget, progress);
                if (!out.plan.solved)
                    return out;
                out.smoothed = out.plan.path;
#ifdef ARCNAV_NAV_HAVE_SMOOTHER
                {
                    const auto ts = Clock::now();
                    // The exact engine re-validates the smoothed path: FCL, every half voxel.
                    const FclEngine exact(world.map, body, 0.0);
                    const double step = 0.5 * world.map->resolution();
                    // The smoother's distance: the robot's horizontal clearance from the map's obstacles in its height
                    // band (a slice from just above the floor voxels to its top, unknown counted as occupied, like
                    // the planner does). The body's 3D clearance would be the 6 cm to the floor everywhere, with no
                    // horizontal gradient to push the path away from anything.
                    const SliceOptions band = bodyBand(model);
                    const Slice slice = makeSlice(tree, band);
                    std::vector<bool> occupied(slice.cells.size());
                    for (std::size_t i = 0; i < occupied.size(); ++i)
                        occupied[i] = slice.cells[i] != 0;
                    const smoother::DistanceGrid2D grid(slice.origin, slice.resolution, slice.width, slice.height,
                                                        occupied, model.radius);
                    const smoother::DistanceFunction distance = grid.function();
                    smoother::SegmentValidator valid = [&](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
                    {
                        const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
                        for (int i = 0; i <= n; ++i)
                        {
                            const Eigen::Vector3d p = a + (b - a) * (double(i) / n);
                            if (!world.map->bounds().contains(
                                    Eigen::Vector3d(p.x(), p.y(), world.map->bounds().center().z())) ||
                                !exact.isFree(bodyPose(p.x(), p.y())))
                                return false;
                        }
                        return true;
                    };
                    // The planner's own vertices, resampled every 0.15 m by the smoother: with the display path's 5 cm
                    // points the anchor term would hold each point and the smoothness term reach only ~0.2 m.
                    std::vector<Eigen::Vector3d> in;
                    for (const auto &p : out.plan.vertices)
                        in.emplace_back(p.x(), p.y(), 0.0);
                    smoother::SmootherOptions options;
                    options.max_step = 0.15;
                    const smoother::PathSmoother smoother(options);
                    const smoother::SmoothResult r = smoother.smooth(in, distance, valid);
                    const smoother::PathShape before = smoother::measureShape(in),
                                              after = smoother::measureShape(r.path);
                    out.maxCurvatureBefore = before.max_curvature;
                    out.maxCurvatureAfter = after.max_curvature;
                    out.turningBefore = before.total_turning;
                    out.turningAfter = after.total_turning;
                    out.minBandClearance = std::numeric_limits<double>::infinity();
                    for (const auto &q : r.path)
                        out.minBandClearance = std::min(out.minBandClearance, grid.distance(q.head<2>()));
                    out.smoothed.clear();
                    for (const auto &p : r.path)
                        out.smoothed.emplace_back(p.x(), p.y());
                    out.smoothedOk = true;
                    out.reverted = r.stretches_reverted;
                    if (r.input_invalid_segments > 0 && log)
                        log("smoother: the exact check rejects " + std::to_string(r.input_invalid_segments) +
                            " segments of the planner's path (kept unchanged)");
                    out.curvatureBefore = r.curvature_before;
                    out.curvatureAfter = r.curvature_after;
                    out.smoothMs = 1e3 * secondsSince(ts);
                }
#else
                if (log)
                    log("note: arcnav_smoother is not part of this build; following the planner's path unsmoothed");
#endif
                // Minimum clearance of the body along the path, by FCL's exact distance (every ~10 cm).
                const FclEngine exactClearance(world.map, body, 0.0);
                out.minMapClearance = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < out.smoothed.size(); i += 2)
                    out.minMapClearance =
                        std::min(out.minMapClearance,
                                 exactClearance.clearance(bodyPose(out.smoothed[i].x(), out.smoothed[i].y())));
                return out;
            }

            /** Poses nearer than \e within to \e goal that the robot can reach from \e from through free space of
                the planning world, nearest the goal first, at least 0.5 m apart; at most three. Reachability is a
                breadth-first search over a grid of \e resolution on the map's bounds, between 4-neighbours where
                the planning body is free (a coarse check, so that 2BIT* is asked only for poses it can reach). */
            std::vector<Eigen::Vector2d> waypointsTowards(const World &world, double resolution,
                                                          const Eigen::Vector2d &from, const Eigen::Vector2d &goal,
                                                          double within)
            {
                const auto &b = world.map->bounds();
                const int nx = std::max(1, int(std::floor((b.max().x() - b.min().x()) / resolution)));
                const int ny = std::max(1, int(std::floor((b.max().y() - b.min().y()) / resolution)));
                auto centre = [&](int i, int j)
                { return Eigen::Vector2d(b.min().x() + (i + 0.5) * resolution, b.min().y() + (j + 0.5) * resolution); };
                const int si = int(std::floor((from.x() - b.min().x()) / resolution)),
                          sj = int(std::floor((from.y() - b.min().y()) / resolution));
                if (si < 0 || sj < 0 || si >= nx || sj >= ny)
                    return {};
                // 0 unvisited, 1 reached, 2 blocked.
                std::vector<std::uint8_t> state(std::size_t(nx) * ny, 0);
                std::vector<std::pair<int, int>> frontier{{si, sj}};
                state[std::size_t(sj) * nx + si] = 1; // the robot stands there
                std::vector<std::pair<double, Eigen::Vector2d>> candidates;
                for (std::size_t k = 0; k < frontier.size(); ++k)
                {
                    const auto [i, j] = frontier[k];
                    const Eigen::Vector2d c = centre(i, j);
                    const double d = (c - goal).norm();
                    if (d < within)
                        candidates.emplace_back(d, c);
                    for (const auto &[di, dj] : {std::pair<int, int>{1, 0}, {-1, 0}, {0, 1}, {0, -1}})
                    {
                        const int ni = i + di, nj = j + dj;
                        if (ni < 0 || nj < 0 || ni >= nx || nj >= ny)
                            continue;
                        std::uint8_t &st = state[std::size_t(nj) * nx + ni];
                        if (st != 0)
                            continue;
                        const Eigen::Vector2d n = centre(ni, nj);
                        st = world.engine->isFree(bodyPose(n.x(), n.y())) ? 1 : 2;
                        if (st == 1)
                            frontier.emplace_back(ni, nj);
                    }
                }
                std::sort(candidates.begin(), candidates.end(),
                          [](const auto &x, const auto &y) { return x.first < y.first; });
                std::vector<Eigen::Vector2d> out;
                for (const auto &c : candidates)
                {
                    bool apart = true;
                    for (const auto &w : out)
                        apart = apart && (w - c.second).norm() >= 0.5;
                    if (apart)
                        out.push_back(c.second);
                    if (out.size() == 3)
                        break;
                }
                return out;
            }

            /** Where the segment a0-a1 meets b0-b1: the fractions along each, or false. */
            bool intersect(const Eigen::Vector2d &a0, const Eigen::Vector2d &a1, const Eigen::Vector2d &b0,
                           const Eigen::Vector2d &b1, double &ta, double &tb)
            {
                const Eigen::Vector2d da = a1 - a0, db = b1 - b0, d0 = b0 - a0;
                const double cross = da.x() * db.y() - da.y() * db.x();
                if (std::abs(cross) < 1e-12)
                    return false;
                ta = (d0.x() * db.y() - d0.y() * db.x()) / cross;
                tb = (d0.x() * da.y() - d0.y() * da.x()) / cross;
                return ta >= 0.0 && ta <= 1.0 && tb >= 0.0 && tb <= 1.0;
            }

            /** Finds where the person's route first crosses \e path, ahead of where the person is at \e now, and
                (with \e stop >= 0) makes it stand there for \e stop seconds. Changing the stop point ahead of the
                person leaves its motion up to now as it was. */
            template <typename Decide>
            void scheduleCrossing(sim::CrossingPerson &person, const std::vector<Eigen::Vector2d> &path, double now,
                                  double stop, DemoSummary &summary, Decide &&decide)
            {
                const double routeLength = (person.end_world - person.start_world).norm();
                if (routeLength <= 0.0)
                    return;
                const double walked = person.distanceWalked(now);
                double along = 0.0;
                for (std::size_t i = 1; i < path.size(); ++i)
                {
                    double tPath = 0.0, tRoute = 0.0;
                    const double segment = (path[i] - path[i - 1]).norm();
                    // First pass only: that is the pass stopAtFraction applies to.
                    if (intersect(path[i - 1], path[i], person.start_world, person.end_world, tPath, tRoute) &&
                        tRoute * routeLength > walked)
                    {
                        summary.personCrossesPath = true;
                        summary.personCrossing = path[i - 1] + tPath * (path[i] - path[i - 1]);
                        summary.personCrossingAlong = along + tPath * segment;
                        std::string what = "the person's route crosses the path " + fmt(summary.personCrossingAlong) +
                                           " m ahead, at (" + fmt(summary.personCrossing.x()) + ", " +
                                           fmt(summary.personCrossing.y()) + ")";
                        if (stop >= 0.0)
                        {
                            person.stopAtFraction = tRoute;
                            person.stopDuration = stop;
                            what += std::isinf(stop) ? "; it will stop there and stay"
                                                     : "; it will stop there for " + fmt(stop, 1) + " s";
                        }
                        decide(now, "scenario: " + what);
                        return;
                    }
                    along += segment;
                }
                decide(now, "scenario: the person's route does not cross the path ahead of the person");
            }

            std::vector<ekf::TumPose> toTum(const std::vector<sim::StampedPose> &poses)
            {
                std::vector<ekf::TumPose> out;
                for (const auto &p : poses)
                {
                    ekf::TumPose t;
                    t.t = p.t;
                    t.p_world_base = p.p_world_base;
                    t.q_world_base = p.q_world_base;
                    out.push_back(t);
                }
                return out;
            }
        } // namespace

        DemoSummary runDemo(const DemoOptions &o)
        {
            const auto wall0 = Clock::now();
            auto log = [&o](const std::string &line)
            {
                if (o.log)
                    o.log(line);
            };
            // Check every option before the long work.
            sim::World world = loadSimWorld(o.world);
            const WorldDefaults defaults = defaultsFor(o.world, world);
            const sim::Pose2 start = o.hasStart ? sim::Pose2{o.start.x(), o.start.y(), o.start.z()} : defaults.start;
            const Eigen::Vector2d goal = o.hasGoal ? o.goal : defaults.goal;
            const auto bounds = world.bounds();
            const RobotModel model;
            auto inside = [&](double x, double y) {
                return x >= bounds.first.x() && x <= bounds.second.x() && y >= bounds.first.y() &&
                       y <= bounds.second.y();
            };
            if (!std::isfinite(goal.x()) || !std::isfinite(goal.y()) || !inside(goal.x(), goal.y()))
                throw Error("--goal", "position",
                            "expected a position inside the world's bounds [" + fmt(bounds.first.x()) + ", " +
                                fmt(bounds.second.x()) + "] x [" + fmt(bounds.first.y()) + ", " +
                                fmt(bounds.second.y()) + "]");
            const sim::World staticWorld = staticCopy(world);
            if (!inside(start.x, start.y) ||
                staticWorld.collides(start.x, start.y, model.radius, 0.02, model.height, 0.0))
                throw Error("--start", "pose",
                            "expected a free pose inside the world for the robot (radius " + fmt(model.radius) + " m)");
            if (staticWorld.collides(goal.x(), goal.y(), model.radius, 0.02, model.height, 0.0))
                throw Error("--goal", "position",
                            "expected a position where the robot (radius " + fmt(model.radius) +
                                " m) does not touch an obstacle of the world");
            const double planTime = o.planTime > 0 ? o.planTime : (o.shortMode ? 1.5 : 3.0);
            const double maxDrive = o.maxDriveTime > 0 ? o.maxDriveTime : (o.shortMode ? 60.0 : 150.0);
            if (!(o.waitTimeout > 0) || !std::isfinite(o.waitTimeout))
                throw Error("--wait-timeout", "value", "expected a positive number of seconds");
            if (o.mapStride < 1)
                throw Error("--map-stride", "value", "expected an integer >= 1 (1: every pixel)");
            if (std::isnan(o.personStop))
                throw Error("--person-stop", "value", "expected a number of seconds (< 0: no stop, inf: stays)");
            std::error_code ec;
            std::filesystem::create_directories(o.outDir, ec);
            if (ec || !std::filesystem::is_directory(o.outDir))
                throw Error(o.outDir, "--out", "expected a folder that can be created (" + ec.message() + ")");
            ompl::RNG::setSeed(o.seed);

            DemoSummary summary;
            summary.world = o.world;
            auto decide = [&](double t, const std::string &what)
            {
                const std::string line = fmt(t) + " s: " + what;
                summary.decisions.push_back(line);
                log("decision: " + line);
            };

            // 1. Map: a scripted drive, depth frames inserted at the EKF's pose.
            Robot robot(model, start, o.seed, o.shortMode);
            robot.mapStride = o.mapStride;
            robot.clearStride = o.shortMode ? 1 : 2;
            log("mapping the " + world.name + " world (" + std::to_string(robot.mapCamera.params().intrinsics.width) +
                "x" + std::to_string(robot.mapCamera.params().intrinsics.height) + " depth frames at the EKF pose)");
            const MappingDrive drive = mappingDriveFor(o.world, start, goal);
            const double framePeriod = o.shortMode ? 0.25 : 0.2;
            const double ahead = mappingDrive(robot, world, drive, framePeriod, o.progress);
            if (o.progress)
                o.progress("mapping", 1.0);
            decide(robot.sim.time(),
                   "mapping drive done (" + std::to_string(robot.mappingFrames) + " frames; " + fmt(ahead) +
                       " m ahead" +
                       (ahead < drive.forward - 1e-9 ? " of " + fmt(drive.forward) + ", as far as the map showed free"
                                                     : "") +
                       "), planning");

            // The scripted drive is checked like the followed one: the true body against the static world.
            double mappingClearance = std::numeric_limits<double>::infinity();
            {
                bool inside = false;
                for (const auto &p : robot.sim.groundTruth())
                {
                    const double c =
                        staticWorld.clearance(p.p_world_base.x(), p.p_world_base.y(), 0.02, model.height, 0.0);
                    mappingClearance = std::min(mappingClearance, c - model.radius);
                    const bool hit = c < model.radius;
                    if (hit && !inside)
                    {
                        ++summary.collisions;
                        decide(p.t, "COLLISION with the static world during the mapping drive");
                    }
                    inside = hit;
                }
            }

            // The map as mapped, before planning (so that a failed plan leaves something to look at).
            {
                saveMap(*robot.tree, o.outDir + "/map_after_mapping.bt");
                const SliceOptions band = sensorBand(model);
                writePng(o.outDir + "/slice_after_mapping.png", renderSlice(makeSlice(*robot.tree, band), 4));
            }

            // 2. Plan and smooth.
            double planSeconds = 0.0, smoothMs = 0.0, fieldSeconds = 0.0;
            int plans = 0, smoothings = 0, fieldBuilds = 0;
            // A leg: to the goal if the map has it free and a path to it; otherwise to the mapped free pose nearest
            // the goal that 2BIT* reaches (at least half a metre nearer than the robot), to map on from there.
            Eigen::Vector2d target = goal;
            auto plan = [&](const sim::Pose2 &from) -> PlanAndSmooth
            {
                const Body body = model.planningBody();
                const auto tf = Clock::now();
                const World planning = buildPlanningWorld(*robot.tree, body, o.progress);
                const double fieldTime = secondsSince(tf);
                fieldSeconds += fieldTime;
                ++fieldBuilds;
                auto attempt = [&](const Eigen::Vector2d &to)
                {
                    PlanAndSmooth r = planAndSmooth(planning, *robot.tree, model, from, to, planTime, o.progress, log);
                    r.fieldBytes = planning.field ? planning.field->memoryBytes() : 0;
                    planSeconds += r.plan.seconds;
                    ++plans;
                    if (r.smoothedOk)
                    {
                        smoothMs += r.smoothMs;
                        ++smoothings;
                    }
                    return r;
                };
                const bool goalFree = planning.engine->isFree(bodyPose(goal.x(), goal.y()));
                if (goalFree)
                {
                    PlanAndSmooth r = attempt(goal);
                    if (r.plan.solved)
                    {
                        target = goal;
                        return r;
                    }
                }
                const double now = (Eigen::Vector2d(from.x, from.y) - goal).norm();
                PlanAndSmooth r;
                for (const Eigen::Vector2d &w : waypointsTowards(planning, robot.tree->getResolution(),
                                                                 Eigen::Vector2d(from.x, from.y), goal, now - 0.5))
                {
                    r = attempt(w);
                    if (r.plan.solved)
                    {
                        target = w;
                        decide(robot.sim.time(),
                               std::string(goalFree ? "no path to the goal in the mapped space"
                                                    : "the goal is not free in the mapped space (unknown or "
                                                      "occupied)") +
                                   ": heading for (" + fmt(w.x()) + ", " + fmt(w.y()) + "), " + fmt((w - goal).norm()) +
                                   " m from it, to map on from there");
                        return r;
                    }
                }
                r.plan.solved = false;
                return r;
            };
            PlanAndSmooth first = plan(robot.ekf.pose(robot.sim.time()));
            if (!first.plan.solved)
                throw Error("--goal", "plan",
                            "expected a goal reachable in the mapped space, or a mapped free pose nearer to it: "
                            "2BIT* found no path (" +
                                fmt(planTime) + " s per try) on the map after the mapping drive");
            summary.firstSolutionSeconds = first.plan.firstSeconds;
            summary.firstCost = first.plan.firstCost;
            summary.finalCost = first.plan.finalCost;
            summary.pathLength = length(first.plan.path);
            summary.smoothedLength = length(first.smoothed);
            summary.smoothed = first.smoothedOk;
            summary.stretchesReverted = first.reverted;
            summary.curvatureBefore = first.curvatureBefore;
            summary.curvatureAfter = first.curvatureAfter;
            summary.maxCurvatureBefore = first.maxCurvatureBefore;
            summary.maxCurvatureAfter = first.maxCurvatureAfter;
            summary.turningBefore = first.turningBefore;
            summary.turningAfter = first.turningAfter;
            summary.minMapClearance = first.minMapClearance;
            summary.minBandClearance = first.minBandClearance;
            summary.fieldMemoryBytes = first.fieldBytes;
            decide(robot.sim.time(), "path found (first after " + fmt(first.plan.firstSeconds, 3) + " s, cost " +
                                         fmt(first.plan.finalCost) + " m), following");
            const std::vector<Eigen::Vector2d> plannedPath = first.plan.path, smoothedPath = first.smoothed;
            if (!world.people.empty())
                scheduleCrossing(world.people.front(), smoothedPath, robot.sim.time(), o.personStop, summary, decide);
            std::vector<std::vector<Eigen::Vector2d>> replannedPaths;

            // 3. Follow; the orchestration decides when to wait and when to replan.
            control::RegulatedPurePursuitParams rpp;
            rpp.footprint_radius = model.radius;
            // People cross at up to ~1 m/s: check the path 2 s (1 m at cruise speed) ahead, whatever the current
            // speed, and move again only once it clears them by 10 cm more than it must.
            rpp.max_allowed_time_to_collision_up_to_carrot = 2.0;
            rpp.collision_check_along_path = true;
            rpp.collision_release_margin = 0.1;
            control::LocalObstacleGrid live;
            control::RegulatedPurePursuit follower(rpp, live.clearanceFunction());
            follower.setPath(toControlPath(smoothedPath));
            control::BlockageMonitor monitor(o.waitTimeout);
            const double dt = 0.05, livePeriod = 0.1, mapPeriod = 1.0;
            const double t0 = robot.sim.time();
            double nextLive = t0, nextMap = t0 + mapPeriod, controlSeconds = 0.0;
            int controlSteps = 0;
            bool inCollision = false, inPerson = false;
            summary.minWorldClearance = mappingClearance;
            sim::VelocityCommand command;
            const double initialLength = summary.smoothedLength;
            control::NavigationAction lastAction = control::NavigationAction::Continue;
            while (robot.sim.time() - t0 < maxDrive)
            {
                const double t = robot.sim.time();
                if (t >= nextLive - 1e-9)
                {
                    const DepthImage frame = robot.liveCamera.render(world, robot.trueOptical(), t);
                    const auto &K = robot.liveCamera.params().intrinsics;
                    live.clear();
                    live.addDepthImage(frame.metres.data(), frame.width, frame.height, K.fx, K.fy, K.cx, K.cy,
                                       robot.estimatedOptical());
                    nextLive += livePeriod;
                }
                if (t >= nextMap - 1e-9)
                {
                    robot.mapFrame(world); // map along the way: the replan sees what changed
                    nextMap += mapPeriod;
                }
                const auto tc = Clock::now();
                const sim::Pose2 p = robot.ekf.pose(t);
                const control::FollowResult step =
                    follower.computeVelocity({p.x, p.y, p.yaw}, {robot.ekf.forwardSpeed(), robot.ekf.yawRate()}, dt);
                const control::NavigationAction action = monitor.update(t, step.status);
                controlSeconds += secondsSince(tc);
                ++controlSteps;
                if (action != lastAction)
                {
                    if (action == control::NavigationAction::Wait)
                        decide(t, "path ahead blocked in the live depth frame (clearance " + fmt(step.clearance) +
                                      " m): stop and wait up to " + fmt(o.waitTimeout, 1) + " s");
                    else if (action == control::NavigationAction::Continue &&
                             lastAction == control::NavigationAction::Wait)
                        decide(t, "path ahead clear again: continue");
                    lastAction = action;
                }
                if (action == control::NavigationAction::Done && target != goal)
                {
                    // A waypoint: look around, then the next leg.
                    decide(t, "waypoint reached: turn on the spot to map, then plan on");
                    mappingDrive(robot, world, MappingDrive{0.0, 0.0, false, 0.0}, framePeriod, {});
                    PlanAndSmooth r = plan(robot.ekf.pose(robot.sim.time()));
                    if (!r.plan.solved)
                    {
                        decide(robot.sim.time(), "gave up: no path to the goal, or to a mapped free pose nearer to it");
                        break;
                    }
                    follower.setPath(toControlPath(r.smoothed));
                    replannedPaths.push_back(r.smoothed);
                    monitor.resetAfterReplan();
                    lastAction = control::NavigationAction::Continue;
                    decide(robot.sim.time(), "new path (" + fmt(length(r.smoothed)) + " m), following");
                    continue;
                }
                if (action == control::NavigationAction::Done)
                {
                    decide(t, "goal reached (" + fmt((Eigen::Vector2d(p.x, p.y) - goal).norm(), 3) + " m from it)");
                    summary.goalReached = true;
                    break;
                }
                if (action == control::NavigationAction::Replan)
                {
                    decide(t, "blocked for " + fmt(o.waitTimeout, 1) + " s: replan on the updated map");
                    robot.mapFrame(world);
                    PlanAndSmooth r = plan(p);
                    if (r.plan.solved)
                    {
                        follower.setPath(toControlPath(r.smoothed));
                        replannedPaths.push_back(r.smoothed);
                        decide(robot.sim.time(), "new path (" + fmt(length(r.smoothed)) + " m), following");
                    }
                    else
                        decide(robot.sim.time(), "no path on the updated map: keep waiting");
                    monitor.resetAfterReplan();
                    lastAction = control::NavigationAction::Continue;
                }
                command = action == control::NavigationAction::Continue
                              ? sim::VelocityCommand{step.command.v, step.command.w}
                              : sim::VelocityCommand{0.0, 0.0};
                robot.step(dt, command);
                // The true body against the true world: static geometry and the person, separately.
                const sim::Pose2 truth = robot.sim.pose();
                const double c = staticWorld.clearance(truth.x, truth.y, 0.02, model.height, 0.0);
                summary.minWorldClearance = std::min(summary.minWorldClearance, c - model.radius);
                const bool hit = c < model.radius;
                if (hit && !inCollision)
                {
                    ++summary.collisions;
                    decide(robot.sim.time(), "COLLISION with the static world");
                }
                inCollision = hit;
                const bool touch =
                    world.collides(truth.x, truth.y, model.radius, 0.02, model.height, robot.sim.time()) && !hit;
                if (touch && !inPerson)
                {
                    // Whether the robot drove into the person or stood while the person walked into it.
                    const double speed = std::abs(robot.sim.velocity().v);
                    ++summary.personContacts;
                    if (speed < 0.05)
                        ++summary.personContactsStanding;
                    decide(robot.sim.time(),
                           "contact with the crossing person (robot " +
                               (speed < 0.05 ? std::string("standing") : "at " + fmt(speed) + " m/s") + ", status " +
                               std::string(control::toString(step.status)) + ")");
                }
                inPerson = touch;
                if (o.progress && controlSteps % 10 == 0)
                    o.progress("driving", initialLength > 0 ? 1.0 - step.remaining / initialLength : 0.0);
            }
            if (o.progress)
                o.progress("driving", 1.0);
            if (!summary.goalReached)
                decide(robot.sim.time(), "gave up: goal not reached within " + fmt(maxDrive, 0) + " s");
            summary.waits = monitor.waits();
            summary.replans = monitor.replans();
            summary.simSeconds = robot.sim.time();
            summary.mappingFrames = robot.mappingFrames;
            summary.mappingFrameMs = robot.mappingFrames ? robot.mappingMs / robot.mappingFrames : 0.0;
            summary.mapWidth = robot.mapCamera.params().intrinsics.width;
            summary.mapHeight = robot.mapCamera.params().intrinsics.height;
            summary.mapStride = robot.mapStride;
            summary.pixelsPerFrame = robot.mappingFrames ? double(robot.mappedPixels) / robot.mappingFrames : 0.0;
            summary.beamsPerFrame = robot.mappingFrames ? double(robot.mappedBeams) / robot.mappingFrames : 0.0;
            summary.fieldSeconds = fieldBuilds ? fieldSeconds / fieldBuilds : 0.0;
            summary.planSeconds = plans ? planSeconds / plans : 0.0;
            summary.smoothingMs = smoothings ? smoothMs / smoothings : 0.0;
            summary.controlStepUs = controlSteps ? 1e6 * controlSeconds / controlSteps : 0.0;

            // 4. Accuracy and outputs.
            const std::vector<ekf::TumPose> truth = toTum(robot.sim.groundTruth());
            const ekf::TrajectoryError ekfError = ekf::compareTrajectories(robot.ekf.ekfTrajectory(), truth);
            const ekf::TrajectoryError odomError = ekf::compareTrajectories(robot.ekf.odometryTrajectory(), truth);
            summary.ekfRmse = ekfError.positionRmse;
            summary.ekfMaxError = ekfError.positionMax;
            summary.odometryRmse = odomError.positionRmse;
            const MapInfo info = mapInfo(*robot.tree);
            summary.mapLeaves = info.leaves;
            summary.mapMemoryBytes = info.memoryBytes;

            const std::string out = o.outDir + "/";
            auto wrote = [&](const std::string &name) { summary.files.push_back(out + name); };
            saveMap(*robot.tree, out + "map.bt");
            wrote("map.bt");
            const SliceOptions band = sensorBand(model);
            const Slice slice = makeSlice(*robot.tree, band);
            writeMapServer(slice, out + "slice.yaml");
            wrote("slice.yaml");
            wrote("slice.pgm");
            sim::writeTumTrajectory(out + "ground_truth.tum", robot.sim.groundTruth());
            wrote("ground_truth.tum");
            ekf::writeTum(out + "ekf.tum", robot.ekf.ekfTrajectory());
            wrote("ekf.tum");
            ekf::writeTum(out + "odometry.tum", robot.ekf.odometryTrajectory());
            wrote("odometry.tum");

            TopView view = makeTopView(slice, 4);
            std::vector<Eigen::Vector2d> driven, estimated;
            for (const auto &p : truth)
                driven.emplace_back(p.p_world_base.x(), p.p_world_base.y());
            for (const auto &p : robot.ekf.ekfTrajectory())
                estimated.emplace_back(p.p_world_base.x(), p.p_world_base.y());
            view.polyline(plannedPath, 60, 90, 230, 2);  // planned: blue
            view.polyline(smoothedPath, 20, 170, 60, 2); // smoothed: green
            for (const auto &r : replannedPaths)
                view.polyline(r, 150, 60, 200, 2);    // replanned: purple
            view.polyline(driven, 230, 120, 0, 1);    // driven (truth): orange
            view.polyline(estimated, 0, 190, 200, 1); // EKF: cyan
            if (summary.personCrossesPath)
            {
                const Eigen::Vector2d c = view.pixel(summary.personCrossing);
                view.image.disc(c.x(), c.y(), 4, 200, 0, 200); // where the person's route crosses the path: magenta
            }
            const Eigen::Vector2d s = view.pixel({start.x, start.y}), g = view.pixel(goal);
            view.image.disc(s.x(), s.y(), 5, 0, 160, 0);
            view.image.disc(g.x(), g.y(), 5, 230, 90, 0);
            writePng(out + "top_view.png", view.image);
            wrote("top_view.png");
            std::vector<std::pair<double, double>> e1, e2;
            for (const auto &e : ekfError.errors)
                e1.emplace_back(e.t, e.position);
            for (const auto &e : odomError.errors)
                e2.emplace_back(e.t, e.position);
            writePng(out + "ekf_error.png", errorPlot(e1, e2));
            wrote("ekf_error.png");
            {
                std::ofstream f(out + "decisions.log");
                for (const auto &d : summary.decisions)
                    f << d << '\n';
                for (const auto &d : monitor.log())
                    f << "monitor: " << d << '\n';
            }
            wrote("decisions.log");

            rusage usage{};
            getrusage(RUSAGE_SELF, &usage);
            summary.peakMemoryMiB = usage.ru_maxrss / 1024.0;
            summary.wallSeconds = secondsSince(wall0);
            return summary;
        }

        std::string formatSummary(const DemoSummary &s)
        {
            std::ostringstream o;
            o << "arcnav demo summary (" << s.world << ")\n";
            o << "  EKF position RMSE        " << fmt(s.ekfRmse, 3) << " m (max " << fmt(s.ekfMaxError, 3)
              << " m); odometry only " << fmt(s.odometryRmse, 3) << " m\n";
            o << "  map                      " << s.mapLeaves << " leaves, " << fmt(s.mapMemoryBytes / 1048576.0)
              << " MiB octree, " << fmt(s.fieldMemoryBytes / 1048576.0) << " MiB distance field\n";
            o << "  planning (2BIT*, SE2)    first solution after " << fmt(s.firstSolutionSeconds, 3) << " s, cost "
              << fmt(s.firstCost) << " m; final cost " << fmt(s.finalCost) << " m\n";
            o << "  path                     planned " << fmt(s.pathLength) << " m, smoothed " << fmt(s.smoothedLength)
              << " m"
              << (s.smoothed ? " (" + std::to_string(s.stretchesReverted) + " stretches reverted)"
                             : " (smoother not built: unsmoothed)")
              << "\n";
            if (s.smoothed)
                o << "  smoothing (0.1 m steps)  max curvature " << fmt(s.maxCurvatureBefore) << " -> "
                  << fmt(s.maxCurvatureAfter) << " 1/m, total turning " << fmt(s.turningBefore) << " -> "
                  << fmt(s.turningAfter) << " rad\n";
            o << "  minimum clearance        ";
            if (s.minBandClearance >= 0.0)
                o << fmt(s.minBandClearance, 3) << " m (robot vs mapped obstacles, smoothed path); ";
            o << fmt(s.minMapClearance, 3) << " m (planning body vs map incl. floor); " << fmt(s.minWorldClearance, 3)
              << " m (true world vs robot, driven)\n";
            o << "  collisions (true world)  " << s.collisions << " static, " << s.personContacts << " person contacts";
            if (s.personContactsStanding > 0)
                o << " (" << s.personContactsStanding << " while the robot stood: the person walked into it)";
            o << "\n";
            o << "  waits / replans          " << s.waits << " / " << s.replans << "\n";
            o << "  goal reached             " << (s.goalReached ? "yes" : "NO") << "\n";
            o << "  mapping                  " << s.mapWidth << "x" << s.mapHeight << " frames, "
              << (s.mapStride == 1 ? std::string("every pixel") : "every " + std::to_string(s.mapStride) + ". pixel")
              << " (" << fmt(s.pixelsPerFrame, 0) << " per frame, " << fmt(s.beamsPerFrame, 0)
              << " beams after discretising), " << fmt(s.mappingFrameMs, 1) << " ms per frame\n";
            o << "  timings                  " << s.mappingFrames << " map frames, distance field "
              << fmt(s.fieldSeconds, 3) << " s, plan " << fmt(s.planSeconds, 3) << " s, smoothing "
              << fmt(s.smoothingMs) << " ms, control step " << fmt(s.controlStepUs, 1) << " us\n";
            o << "  real time                " << fmt(s.simSeconds, 1) << " s simulated in " << fmt(s.wallSeconds, 1)
              << " s wall: " << (s.wallSeconds < s.simSeconds ? "faster" : "SLOWER") << " than real time ("
              << fmt(s.simSeconds / std::max(1e-9, s.wallSeconds), 1) << "x)\n";
            o << "  peak memory              " << fmt(s.peakMemoryMiB, 1) << " MiB\n";
            o << "  files                   " << fileList(s.files) << "\n";
            return o.str();
        }
    } // namespace nav
} // namespace arcnav
