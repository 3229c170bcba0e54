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

#include "LegPlanner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "Format.h"
#include "Safety.h"
#include "Paths.h"
#include "Timing.h"
#include "Waypoints.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                /** Something that moves and has stood still for a while (Safety::standing) is an obstacle for the
                    planner, as occupied overrides of its disc up to the planning body's top: the map itself never
                    holds it, so once it walks on the space is free again. */
                void addStandingTracks(const Robot &robot, PlanningMap &map)
                {
                    if (!robot.safety)
                        return;
                    const double res = robot.tree->getResolution();
                    const double top = robot.model.planningExtent().zMax + res;
                    // The disc is grown by the collision monitor's distance for people who may set off (its
                    // pausedStopMargin), the planning margin beyond it: a path that passed nearer would be stopped at
                    // its edge. The robot's own volume is left free to plan from.
                    // A settled track (possible) is passed as a possible person is: its disc alone.
                    const double keepOut = robot.safety->keepOut();
                    const Pose2 at = robot.ekf.pose(robot.sim.time());
                    const double own = robot.model.planningExtent().radius + robot.model.planningMargin;
                    for (const control::MovingObstacle &m : robot.safety->standing(robot.sim.time()))
                        for (double z = 0.5 * res; z < top; z += res)
                        {
                            const double r = m.radius + (m.possible ? 0.0 : keepOut);
                            for (double dx = -r; dx <= r; dx += res)
                                for (double dy = -r; dy <= r; dy += res)
                                {
                                    octomap::OcTreeKey key;
                                    const octomap::point3d q(float(m.position_world.x() + dx),
                                                             float(m.position_world.y() + dy), float(z));
                                    if (dx * dx + dy * dy <= r * r && std::hypot(q.x() - at.x, q.y() - at.y) > own &&
                                        robot.tree->coordToKeyChecked(q, key))
                                        map.overrides.push_back({key, true});
                                }
                        }
                }
            } // namespace

            PlanningMap planningMap(const Robot &robot, UnknownSpace policy, const Eigen::Vector2d &goal)
            {
                PlanningMap map = hiddenOverrides(robot, policy, goal);
                addStandingTracks(robot, map);
                return map;
            }

            PlanningMap hiddenOverrides(const Robot &robot, UnknownSpace policy, const Eigen::Vector2d &goal)
            {
                if (policy == UnknownSpace::Occupied)
                    return {{}, UnknownPolicy::Occupied, 0};
                PlanningMap map{{}, UnknownPolicy::Free, 0};
                for (const octomap::OcTreeKey &k : robot.hidden.hiddenUnknown(*robot.tree, true))
                {
                    const octomap::point3d p = robot.tree->keyToCoord(k);
                    if (robot.visited.near(p.x(), p.y()))
                        map.overrides.push_back({k, true});
                }
                map.hidden = map.overrides.size();
                // Unknown space not hidden is free: a free voxel at the goal, if it is unknown and not hidden there,
                // puts the goal inside the map's bounds (where planning states must lie) and changes nothing else.
                const octomap::point3d g(float(goal.x()), float(goal.y()), float(robot.model.cameraHeight));
                if (robot.tree->search(g) == nullptr && !robot.hidden.hidden(Eigen::Vector3d(g.x(), g.y(), g.z())))
                    map.overrides.push_back({robot.tree->coordToKey(g), false});
                return map;
            }

            WorldOptions planningWorldOptions(const RobotModel &model, UnknownPolicy unknown, const Progress &progress)
            {
                WorldOptions options;
                options.margin = model.planningMargin;
                options.engine = EngineKind::Fast;
                options.unknown = unknown;
                options.field.progress = progress;
                options.fieldForMotions = true;
                return options;
            }

            LegPlanner::LegPlanner(Robot &robot, const Eigen::Vector2d &goal, UnknownSpace policy, double budget,
                                   Progress progress, LogFunction log, DecisionLog &decide)
                : robot_(robot), goal_(goal), target_(goal), policy_(policy), budget_(budget),
                  progress_(std::move(progress)), log_(std::move(log)), decide_(decide),
                  world_(robot.model.planningBody(), SpaceKind::SE2,
                         planningWorldOptions(robot.model,
                                              policy == UnknownSpace::Occupied ? UnknownPolicy::Occupied
                                                                               : UnknownPolicy::Free,
                                              progress_))
            {
                robot_.mapChanges.emplace(); // the planning world follows the map from its changes
                robot_.mapChangesLost = false;
            }

            LegPlanner::~LegPlanner()
            {
                robot_.mapChanges.reset();
            }

            PlanAndSmooth LegPlanner::plan(const Pose2 &from)
            {
                const auto t0 = Clock::now();
                PlanAndSmooth r = planLeg(from);
                const double latency = secondsSince(t0);
                timings_.latencySeconds += latency;
                timings_.worstLatencySeconds = std::max(timings_.worstLatencySeconds, latency);
                ++timings_.legs;
                return r;
            }

            std::optional<PlanAndSmooth> LegPlanner::better(const Pose2 &from, double remaining, double budget)
            {
                const Eigen::Vector2d target = target_;
                const bool wasGoal = targetIsGoal();
                const double full = budget_;
                budget_ = budget;
                trial_ = true;
                pending_.clear();
                PlanAndSmooth r = plan(from);
                trial_ = false;
                budget_ = full;
                const bool reachesGoal = r.plan.solved && targetIsGoal() && !wasGoal;
                const bool shorter = r.plan.solved && target_ == target &&
                                     pathLength(r.smoothed) < remaining - std::max(0.25, 0.1 * remaining);
                if (reachesGoal || shorter)
                {
                    for (const auto &[t, what] : pending_)
                        decide_(t, what);
                    return r;
                }
                target_ = target;
                return std::nullopt;
            }

            void LegPlanner::decide(double t, const std::string &what)
            {
                if (trial_)
                    pending_.emplace_back(t, what);
                else
                    decide_(t, what);
            }

            PlanAndSmooth LegPlanner::planLeg(const Pose2 &from)
            {
                const auto tm = Clock::now();
                const PlanningMap map = planningMap(robot_, policy_, goal_);
                timings_.mapSeconds += secondsSince(tm);
                const std::size_t builds = world_.statistics().builds;
                const auto tf = Clock::now();
                const World &planning = robot_.mapChangesLost
                                            ? world_.update(*robot_.tree, map.overrides)
                                            : world_.update(*robot_.tree, *robot_.mapChanges, map.overrides);
                robot_.mapChanges->clear();
                robot_.mapChangesLost = false;
                const double field = secondsSince(tf);
                if (world_.statistics().builds > builds)
                {
                    timings_.fieldBuildSeconds += field;
                    ++timings_.fieldBuilds;
                }
                else
                {
                    timings_.fieldUpdateSeconds += field;
                    timings_.worstFieldUpdateSeconds = std::max(timings_.worstFieldUpdateSeconds, field);
                    ++timings_.fieldUpdates;
                }
                const bool goalFree = planning.engine->isFree(bodyPose(goal_.x(), goal_.y()));
                const Eigen::Vector2d at(from.x, from.y);
                if (!planning.engine->isFree(bodyPose(from.x, from.y)))
                {
                    // Mapped obstacles creep into the robot's own volume (a wall mapped a few centimetres off, a
                    // person's trace): plan from the nearest free pose, a short straight step away.
                    if (const auto step = nearestFree(planning, at, escapeDistance))
                    {
                        Pose2 start = from;
                        start.x = step->x();
                        start.y = step->y();
                        decide(robot_.sim.time(), "the robot's own pose is blocked on the planning map" +
                                                      contactText(at) + ": planning from (" + fmt(step->x()) + ", " +
                                                      fmt(step->y()) + "), " + fmt((*step - at).norm()) + " m away");
                        PlanAndSmooth r = plan(planning, start, goalFree);
                        if (r.plan.solved)
                        {
                            r.smoothed.insert(r.smoothed.begin(), at);
                            r.plan.path.insert(r.plan.path.begin(), at);
                        }
                        return r;
                    }
                }
                return plan(planning, from, goalFree);
            }

            PlanAndSmooth LegPlanner::plan(const World &planning, const Pose2 &from, bool goalFree)
            {
                if (goalFree)
                {
                    PlanAndSmooth r = attempt(planning, from, goal_);
                    if (r.plan.solved)
                    {
                        target_ = goal_;
                        return r;
                    }
                }
                PlanAndSmooth r = viaWaypoint(planning, from, goalFree);
                if (r.plan.solved)
                    return r;
                // Why, only when it failed: naming the voxel costs a scan of the body's voxels.
                const Eigen::Vector2d at(from.x, from.y);
                failure_ = !planning.engine->isFree(bodyPose(from.x, from.y))
                               ? "the robot's own pose is blocked on the planning map" + contactText(at)
                           : goalFree ? "2BIT* found no path (" + fmt(budget_) +
                                            " s per try) to the goal, nor to a free pose nearer to it"
                                      : "the goal is not free on the planning map" + contactText(goal_) +
                                            ", and 2BIT* found no path to a free pose nearer to it";
                return r;
            }

            std::optional<Eigen::Vector2d> LegPlanner::nearestFree(const World &planning, const Eigen::Vector2d &at,
                                                                   double within) const
            {
                const double step = robot_.tree->getResolution();
                for (double r = step; r <= within + 1e-9; r += step)
                {
                    const int n = std::max(8, int(std::ceil(2.0 * M_PI * r / step)));
                    for (int i = 0; i < n; ++i)
                    {
                        const double a = 2.0 * M_PI * i / n;
                        const Eigen::Vector2d p = at + r * Eigen::Vector2d(std::cos(a), std::sin(a));
                        if (planning.engine->isFree(bodyPose(p.x(), p.y())))
                            return p;
                    }
                }
                return std::nullopt;
            }

            std::optional<BodyContact> LegPlanner::contactAt(const Eigen::Vector2d &at) const
            {
                // Every voxel a sphere of the planning body touches must be free, or unknown and not hidden near
                // where the robot has been (UnknownSpace::Hidden): the planning map's rule, without building it.
                const octomap::OcTree &tree = *robot_.tree;
                const double res = tree.getResolution();
                const Body body = robot_.model.planningBody();
                for (const Sphere &s : body.spheres())
                {
                    const Eigen::Vector3d centre = Eigen::Vector3d(at.x(), at.y(), 0.0) + s.centre;
                    const double radius = s.radius + robot_.model.planningMargin;
                    // The voxels of the sphere's bounding box, by index: [floor((c - r) / res), floor((c + r) / res)].
                    const Eigen::Vector3d lo = ((centre.array() - radius) / res).floor(),
                                          hi = ((centre.array() + radius) / res).floor();
                    for (double i = lo.x(); i <= hi.x(); ++i)
                        for (double j = lo.y(); j <= hi.y(); ++j)
                            for (double k = lo.z(); k <= hi.z(); ++k)
                            {
                                const Eigen::Vector3d c = (Eigen::Vector3d(i, j, k).array() + 0.5) * res;
                                // The voxel's point nearest the sphere's centre.
                                const Eigen::Vector3d q = centre.cwiseMax(c - Eigen::Vector3d::Constant(0.5 * res))
                                                              .cwiseMin(c + Eigen::Vector3d::Constant(0.5 * res));
                                if ((q - centre).norm() >= radius)
                                    continue;
                                const octomap::OcTreeNode *n = tree.search(c.x(), c.y(), c.z());
                                if (n != nullptr && tree.isNodeOccupied(n))
                                    return BodyContact{c, "an occupied voxel"};
                                if (n == nullptr && policy_ == UnknownSpace::Occupied)
                                    return BodyContact{c, "an unknown voxel"};
                                if (n == nullptr && robot_.visited.near(c.x(), c.y()) &&
                                    robot_.hidden.hiddenUnknown(tree, c, true))
                                    return BodyContact{c, "an unknown voxel hidden behind a surface"};
                            }
                }
                return std::nullopt;
            }

            bool LegPlanner::stillFree(const std::vector<Eigen::Vector2d> &path, std::size_t from,
                                       Eigen::Vector2d &blocked) const
            {
                // Every 10 cm along the path, and its end. The blocked stretch the robot stands in, within the
                // escape distance, is the step plan() takes out of it.
                const Eigen::Vector2d robot = from < path.size() ? path[from] : Eigen::Vector2d::Zero();
                bool leaving = true;
                double sinceCheck = 1e9;
                for (std::size_t i = from; i < path.size(); ++i)
                {
                    sinceCheck += i > from ? (path[i] - path[i - 1]).norm() : 0.0;
                    if (sinceCheck < 0.1 && i + 1 < path.size())
                        continue;
                    sinceCheck = 0.0;
                    const bool contact = bool(contactAt(path[i]));
                    leaving = leaving && contact && (path[i] - robot).norm() <= escapeDistance;
                    if (contact && !leaving)
                    {
                        blocked = path[i];
                        return false;
                    }
                }
                return true;
            }

            std::string LegPlanner::contactText(const Eigen::Vector2d &at) const
            {
                const auto c = contactAt(at);
                if (!c)
                    return "";
                return " (the planning body touches " + c->what + " at (" + fmt(c->voxel.x()) + ", " +
                       fmt(c->voxel.y()) + ", " + fmt(c->voxel.z()) + "))";
            }

            PlanAndSmooth LegPlanner::attempt(const World &planning, const Pose2 &from, const Eigen::Vector2d &to)
            {
                PlanAndSmooth r =
                    planAndSmooth(planning, *robot_.tree, robot_.model, from, to, budget_, progress_, log_);
                r.fieldBytes = planning.field ? planning.field->memoryBytes() : 0;
                timings_.planSeconds += r.plan.seconds;
                ++timings_.plans;
                if (r.smoothedOk)
                {
                    timings_.smoothMs += r.smoothMs;
                    ++timings_.smoothings;
                }
                return r;
            }

            PlanAndSmooth LegPlanner::viaWaypoint(const World &planning, const Pose2 &from, bool goalFree)
            {
                const double now = (Eigen::Vector2d(from.x, from.y) - goal_).norm();
                PlanAndSmooth r;
                for (const Eigen::Vector2d &w : waypointsTowards(planning, robot_.tree->getResolution(),
                                                                 Eigen::Vector2d(from.x, from.y), goal_, now - 0.5))
                {
                    r = attempt(planning, from, w);
                    if (!r.plan.solved)
                        continue;
                    target_ = w;
                    decide(robot_.sim.time(),
                           (goalFree ? std::string("no path to the goal on the planning map")
                                     : "the goal is not free on the planning map" + contactText(goal_)) +
                               ": heading for (" + fmt(w.x()) + ", " + fmt(w.y()) + "), " + fmt((w - goal_).norm()) +
                               " m from it, to map on from there");
                    return r;
                }
                r.plan.solved = false;
                return r;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
