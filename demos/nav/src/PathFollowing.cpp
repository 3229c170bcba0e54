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

#include "PathFollowing.h"

#include <algorithm>
#include <cmath>

#include "Format.h"
#include "MappingDrive.h"
#include "Paths.h"
#include "Safety.h"
#include "Timing.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                const double controlPeriod = 0.05, livePeriod = 0.1, mapPeriod = 1.0;

                control::RegulatedPurePursuitParams followerParams(const RobotModel &model)
                {
                    control::RegulatedPurePursuitParams rpp;
                    rpp.footprint_radius = model.radius;
                    // People cross at up to ~1 m/s: check the path 2 s (1 m at cruise speed) ahead, whatever the
                    // current speed, and move again only once it clears them by 10 cm more than it must.
                    rpp.max_allowed_time_to_collision_up_to_carrot = 2.0;
                    rpp.collision_check_along_path = true;
                    rpp.collision_release_margin = 0.1;
                    return rpp;
                }
            } // namespace

            PathFollowing::PathFollowing(Robot &robot, const sim::World &world, const DemoOptions &options,
                                         double maxDrive, LegPlanner &legs, DecisionLog &decide, WorldContact &contact,
                                         std::function<void(double)> events)
                : robot_(robot), world_(world), options_(options), maxDrive_(maxDrive), legs_(legs), decide_(decide),
                  contact_(contact), events_(std::move(events)),
                  follower_(followerParams(robot.model), live_.clearanceFunction()), monitor_(options.waitTimeout)
            {
            }

            FollowOutcome PathFollowing::run(const std::vector<Eigen::Vector2d> &path)
            {
                follower_.setPath(toControlPath(path));
                current_ = path;
                robot_.followed = path;
                const double initialLength = pathLength(path), t0 = robot_.sim.time();
                nextLive_ = t0;
                lastLiveFrame_ = t0;
                nextMap_ = t0 + mapPeriod;
                nextReplan_ = t0 + options_.replanPeriod;
                contact_.restart();
                while (robot_.sim.time() - t0 < maxDrive_)
                {
                    const double t = robot_.sim.time();
                    if (events_)
                        events_(t);
                    const bool blocked = sense(t);
                    const std::string silent = silentSensor(t);
                    if (!silent.empty())
                    {
                        standBlind(silent, t);
                        continue;
                    }
                    if (!silent_.empty())
                    {
                        decide_(t, silent_ + " back: drive on");
                        silent_.clear();
                    }
                    const Pose2 p = robot_.ekf.pose(t);
                    if (blocked && !replanOnNewMap(p, t))
                        break;
                    const auto tc = Clock::now();
                    const VelocityCommand current{robot_.ekf.forwardSpeed(), robot_.ekf.yawRate()};
                    const control::FollowResult step =
                        follower_.computeVelocity({p.x, p.y, p.yaw}, current, controlPeriod);
                    // The collision monitor stopping the follower's command is a blockage like the follower's own:
                    // the blockage monitor waits for it to clear, and replans after its timeout.
                    // Once it has stopped the robot, the way counts as clear only when driving on (at least 0.25 m/s,
                    // even where the follower would first turn on the spot) is: a turn on the spot is always clear.
                    const bool latched = !stoppedBy_.empty();
                    stoppedBy_.clear();
                    stoppedByStatic_ = false;
                    if (robot_.safety && robot_.safety->monitoring())
                    {
                        VelocityCommand probe = step.command;
                        if (latched && lastAction_ == control::NavigationAction::Wait)
                            probe.v = std::max(probe.v, 0.25);
                        const control::MonitorDecision d = robot_.safety->preview(t, p, current, probe);
                        if (d.action == control::MonitorAction::Stop || d.action == control::MonitorAction::GiveWay)
                        {
                            stoppedBy_ = d.reason;
                            stoppedByStatic_ = d.action == control::MonitorAction::Stop && d.byStatic;
                        }
                    }
                    const control::NavigationAction action =
                        monitor_.update(t, stoppedBy_.empty() ? step.status : control::FollowStatus::Blocked);
                    controlSeconds_ += secondsSince(tc);
                    ++controlSteps_;
                    reportChange(action, step, t);
                    const Next next = act(action, p, t);
                    if (next == Next::Stop)
                        break;
                    if (next == Next::Again)
                        continue;
                    doing(std::string("status ") + control::toString(step.status));
                    robot_.step(controlPeriod, action == control::NavigationAction::Continue
                                                   ? VelocityCommand{step.command.v, step.command.w}
                                                   : VelocityCommand{0.0, 0.0});
                    checkTruth();
                    if (options_.progress && controlSteps_ % 10 == 0)
                        options_.progress("driving", initialLength > 0 ? 1.0 - step.remaining / initialLength : 0.0);
                }
                if (options_.progress)
                    options_.progress("driving", 1.0);
                if (!out_.goalReached && out_.ending.empty())
                    giveUp("timeout: goal not reached within " + fmt(maxDrive_, 0) + " s of driving");
                out_.waits = monitor_.waits();
                out_.replans = monitor_.replans();
                out_.controlStepUs = controlSteps_ ? 1e6 * controlSeconds_ / controlSteps_ : 0.0;
                out_.monitorLog = monitor_.log();
                return out_;
            }

            bool PathFollowing::sense(double t)
            {
                senseLive(t);
                if (t >= nextMap_ - 1e-9)
                {
                    robot_.mapFrame(world_); // map along the way: the replan sees what changed
                    nextMap_ += mapPeriod;
                    // While the monitor waits for a blockage to clear (a person in the way), it decides.
                    if (lastAction_ == control::NavigationAction::Wait)
                        return false;
                    if (!pathAheadFree(t))
                        return true;
                    if (t >= nextReplan_ - 1e-9)
                    {
                        nextReplan_ = t + options_.replanPeriod;
                        replanWhileDriving(t);
                    }
                }
                return false;
            }

            void PathFollowing::senseLive(double t)
            {
                if (t >= nextLive_ - 1e-9)
                {
                    DepthImage frame = robot_.liveCamera.render(world_, robot_.trueOptical(), t);
                    if (robot_.acceptFrame(frame, t, robot_.liveCamera, "live camera"))
                    {
                        const auto &K = robot_.liveCamera.params().intrinsics;
                        live_.clear();
                        live_.addDepthImage(frame.metres.data(), frame.width, frame.height, K.fx, K.fy, K.cx, K.cy,
                                            robot_.estimatedOptical());
                        if (robot_.safety)
                            robot_.safety->setLiveFrame(t, live_.points(), frame, K.fx, K.fy, K.cx, K.cy,
                                                        robot_.estimatedOptical());
                        lastLiveFrame_ = t;
                    }
                    nextLive_ += livePeriod;
                }
            }

            void PathFollowing::standStep(double t)
            {
                if (events_)
                    events_(t);
                senseLive(t);
                if (t >= nextMap_ - 1e-9)
                {
                    robot_.mapFrame(world_);
                    nextMap_ += mapPeriod;
                }
            }

            void PathFollowing::standFor(double seconds)
            {
                const double end = robot_.sim.time() + seconds;
                doing("waiting for the goal to clear");
                while (robot_.sim.time() < end - 1e-9)
                {
                    standStep(robot_.sim.time());
                    robot_.step(controlPeriod, {0.0, 0.0});
                    checkTruth();
                }
            }

            bool PathFollowing::staticStopRepeats(const Pose2 &p)
            {
                const Eigen::Vector2d at(p.x, p.y);
                const bool repeats = staticStopKnown_ && (at - staticStopAt_).norm() < backUpSpot;
                staticStopKnown_ = true;
                staticStopAt_ = at;
                return repeats;
            }

            Pose2 PathFollowing::backUp(double t)
            {
                decide_(t, "the stop before a static obstacle repeats where the robot stands: back up " +
                               fmt(backUpDistance) + " m, then replan");
                doing("backing up");
                const Pose2 start = robot_.ekf.pose(t);
                const VelocityCommand back{-backUpSpeed, 0.0};
                const double end = t + 2.0 * backUpDistance / backUpSpeed;
                Pose2 at = start;
                while (robot_.sim.time() < end - 1e-9)
                {
                    const double now = robot_.sim.time();
                    standStep(now);
                    at = robot_.ekf.pose(now);
                    if (std::hypot(at.x - start.x, at.y - start.y) >= backUpDistance)
                        break;
                    const VelocityCommand current{robot_.ekf.forwardSpeed(), robot_.ekf.yawRate()};
                    const control::MonitorDecision d = robot_.safety->preview(now, at, current, back);
                    if (d.action != control::MonitorAction::Pass && d.action != control::MonitorAction::Slowdown)
                    {
                        decide_(now, "backing up stopped after " + fmt(std::hypot(at.x - start.x, at.y - start.y)) +
                                         " m: " + d.reason);
                        break;
                    }
                    robot_.step(controlPeriod, back);
                    checkTruth();
                }
                // Come to a stop before planning: the plan starts from where the robot stands.
                while (std::abs(robot_.ekf.forwardSpeed()) > 0.01 && robot_.sim.time() < end + 1.0)
                {
                    robot_.step(controlPeriod, {0.0, 0.0});
                    checkTruth();
                }
                return robot_.ekf.pose(robot_.sim.time());
            }

            PlanAndSmooth PathFollowing::firstLeg(const Pose2 &from)
            {
                const double t0 = robot_.sim.time();
                nextLive_ = t0;
                lastLiveFrame_ = t0;
                nextMap_ = t0 + mapPeriod;
                return planWaitingForGoal(from);
            }

            PlanAndSmooth PathFollowing::planWaitingForGoal(const Pose2 &from)
            {
                PlanAndSmooth r = legs_.plan(from);
                const double t0 = robot_.sim.time();
                // The planning body round the goal, the distance the planner keeps from a person who stands, and a
                // margin: a track there holds the goal.
                const double reach = robot_.model.planningExtent().radius + robot_.model.planningMargin +
                                     (robot_.safety ? robot_.safety->keepOut() : 0.0) + 0.1;
                int holder = -1;
                while (!r.plan.solved && robot_.safety &&
                       (holder = robot_.safety->movingNear(legs_.goal(), reach, robot_.sim.time())) >= 0 &&
                       robot_.sim.time() - t0 < goalPatience)
                {
                    if (robot_.sim.time() == t0)
                        decide_(t0, "no path, and track " + std::to_string(holder) +
                                        " (something that moves, or a possible person) is at the goal: wait for it to "
                                        "leave, up to " +
                                        fmt(goalPatience, 0) + " s");
                    standFor(1.0);
                    r = legs_.plan(robot_.ekf.pose(robot_.sim.time()));
                }
                return r;
            }

            std::string PathFollowing::silentSensor(double t) const
            {
                // Five live frames: longer than any gap between them.
                const double frames = 0.5;
                const std::string pose = robot_.silentSensor(t);
                if (!pose.empty())
                    return pose;
                if (t - lastLiveFrame_ > frames)
                    return "live camera";
                return "";
            }

            void PathFollowing::standBlind(const std::string &sensor, double t)
            {
                if (silent_ != sensor)
                {
                    if (silent_.empty())
                        ++out_.sensorStops;
                    decide_(t, sensor + " silent: stop until it is back");
                    silent_ = sensor;
                }
                doing(sensor + " silent");
                robot_.step(controlPeriod, {0.0, 0.0}, sensor);
                out_.blindSeconds += controlPeriod;
                checkTruth();
            }

            std::size_t PathFollowing::nearestOnPath(const Pose2 &p) const
            {
                std::size_t nearest = 0;
                for (std::size_t i = 1; i < current_.size(); ++i)
                    if ((current_[i] - Eigen::Vector2d(p.x, p.y)).squaredNorm() <
                        (current_[nearest] - Eigen::Vector2d(p.x, p.y)).squaredNorm())
                        nearest = i;
                return nearest;
            }

            bool PathFollowing::pathAheadFree(double t)
            {
                const Pose2 p = robot_.ekf.pose(t);
                const std::size_t nearest = nearestOnPath(p);
                Eigen::Vector2d blocked;
                if (legs_.stillFree(current_, nearest, blocked))
                    return true;
                decide_(t, "the map now blocks the path at (" + fmt(blocked.x()) + ", " + fmt(blocked.y()) + "), " +
                               fmt((blocked - Eigen::Vector2d(p.x, p.y)).norm()) + " m ahead: replan");
                return false;
            }

            void PathFollowing::replanWhileDriving(double t)
            {
                const Pose2 p = robot_.ekf.pose(t);
                const std::size_t from = nearestOnPath(p);
                double remaining = (current_[from] - Eigen::Vector2d(p.x, p.y)).norm();
                for (std::size_t i = from + 1; i < current_.size(); ++i)
                    remaining += (current_[i] - current_[i - 1]).norm();
                ++out_.drivingReplans;
                out_.drivingReplanTimes.push_back(t);
                const auto leg = legs_.better(p, remaining, options_.replanTime);
                if (!leg)
                    return;
                ++out_.betterPaths;
                decide_(t, "a better path on the latest map (" + fmt(pathLength(leg->smoothed)) + " m" +
                               (legs_.targetIsGoal() ? " to the goal" : "") + " instead of " + fmt(remaining) +
                               " m left): switch");
                follow(*leg);
            }

            void PathFollowing::lookAround()
            {
                doing("turning on the spot to map");
                mappingDrive(robot_, world_, MappingDrive{0.0, 0.0, false, 0.0}, mapFramePeriod(options_.shortMode),
                             {});
                lastLookAround_ = robot_.sim.time();
            }

            PlanAndSmooth PathFollowing::planLookingAround(const Pose2 &from)
            {
                const PlanAndSmooth r = planWaitingForGoal(from);
                if (r.plan.solved || robot_.sim.time() - lastLookAround_ < lookAroundAge)
                    return r;
                decide_(robot_.sim.time(),
                        "no path (" + legs_.failure() + "): turn on the spot to map, then plan again");
                lookAround();
                return planWaitingForGoal(robot_.ekf.pose(robot_.sim.time()));
            }

            bool PathFollowing::replanOnNewMap(const Pose2 &p, double t)
            {
                const PlanAndSmooth r = planLookingAround(p);
                if (!r.plan.solved)
                {
                    giveUp("goal unreachable on the map at " + fmt(t, 1) + " s: " + legs_.failure());
                    return false;
                }
                ++out_.mapReplans;
                follow(r);
                resume();
                return true;
            }

            void PathFollowing::giveUp(const std::string &reason)
            {
                out_.ending = reason;
                decide_(robot_.sim.time(), "gave up: " + reason);
            }

            void PathFollowing::reportChange(control::NavigationAction action, const control::FollowResult &step,
                                             double t)
            {
                if (action == lastAction_)
                    return;
                if (action == control::NavigationAction::Wait && !stoppedBy_.empty() && robot_.safety)
                    robot_.safety->countWait();
                if (action == control::NavigationAction::Wait)
                    decide_(t, (stoppedBy_.empty() ? "path ahead blocked in the live depth frame (clearance " +
                                                         fmt(step.clearance) + " m)"
                                                   : "the collision monitor stops the robot: " + stoppedBy_) +
                                   ": stop and wait up to " + fmt(options_.waitTimeout, 1) + " s");
                else if (action == control::NavigationAction::Continue &&
                         lastAction_ == control::NavigationAction::Wait)
                    decide_(t, "path ahead clear again: continue");
                lastAction_ = action;
            }

            PathFollowing::Next PathFollowing::act(control::NavigationAction action, const Pose2 &p, double t)
            {
                // A waypoint within the goal tolerance is the goal: the map may call the goal pose itself blocked (a
                // voxel the body would touch there, a wall mapped a few centimetres off), yet the robot stands by it.
                const double toGoal = (Eigen::Vector2d(p.x, p.y) - legs_.goal()).norm();
                const bool atGoal = legs_.targetIsGoal() || toGoal <= options_.goalTolerance;
                if (action == control::NavigationAction::Done && !atGoal)
                    return nextLeg(t) ? Next::Again : Next::Stop;
                if (action == control::NavigationAction::Done)
                {
                    decide_(t, "goal reached (" + fmt(toGoal, 3) + " m from it)");
                    out_.goalReached = true;
                    out_.ending = "goal reached";
                    return Next::Stop;
                }
                if (action == control::NavigationAction::Replan)
                    replan(p, t);
                return Next::Drive;
            }

            bool PathFollowing::nextLeg(double t)
            {
                // A waypoint: look around, then the next leg.
                decide_(t, "waypoint reached: turn on the spot to map, then plan on");
                lookAround();
                const PlanAndSmooth r = planLookingAround(robot_.ekf.pose(robot_.sim.time()));
                if (!r.plan.solved)
                {
                    giveUp("goal unreachable from the waypoint: " + legs_.failure());
                    return false;
                }
                follow(r);
                resume();
                return true;
            }

            void PathFollowing::replan(const Pose2 &p, double t)
            {
                decide_(t, "blocked for " + fmt(options_.waitTimeout, 1) + " s: replan on the updated map");
                // A static obstacle does not step aside: a stop before one that outlasts the wait again where the
                // last one did is one the new path did not get out of (it starts where the planning body already
                // touches the obstacle, and curves into it). Back off first, then plan from there.
                Pose2 from = p;
                if (options_.backUp && stoppedByStatic_ && staticStopRepeats(p))
                    from = backUp(t);
                robot_.mapFrame(world_);
                const PlanAndSmooth r = planWaitingForGoal(from);
                if (r.plan.solved)
                    follow(r);
                else
                    decide_(robot_.sim.time(), "no path on the updated map: keep waiting");
                resume();
            }

            void PathFollowing::follow(const PlanAndSmooth &leg)
            {
                follower_.setPath(toControlPath(leg.smoothed));
                current_ = leg.smoothed;
                robot_.followed = leg.smoothed;
                out_.replanned.push_back(leg.smoothed);
                decide_(robot_.sim.time(), "new path (" + fmt(pathLength(leg.smoothed)) + " m), following");
            }

            void PathFollowing::resume()
            {
                monitor_.resetAfterReplan();
                lastAction_ = control::NavigationAction::Continue;
            }

            void PathFollowing::doing(const std::string &what)
            {
                if (robot_.people)
                    robot_.people->status = what;
            }

            void PathFollowing::checkTruth()
            {
                // The true body against the true static world; the people are checked at every step (PersonContact).
                const Pose2 truth = robot_.sim.pose();
                if (contact_.enters(truth.x, truth.y))
                    decide_(robot_.sim.time(), "COLLISION with the static world");
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
