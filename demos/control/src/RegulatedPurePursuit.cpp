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

#include "arcnav/control/RegulatedPurePursuit.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace control
    {
        namespace
        {
            double wrap(double a)
            {
                return std::atan2(std::sin(a), std::cos(a));
            }
        } // namespace

        const char *toString(FollowStatus status)
        {
            switch (status)
            {
                case FollowStatus::NoPath:
                    return "no-path";
                case FollowStatus::Following:
                    return "following";
                case FollowStatus::RotatingToHeading:
                    return "rotating-to-heading";
                case FollowStatus::Blocked:
                    return "blocked";
                case FollowStatus::GoalReached:
                    return "goal-reached";
            }
            return "?";
        }

        RegulatedPurePursuit::RegulatedPurePursuit(const RegulatedPurePursuitParams &params,
                                                   ClearanceFunction clearance)
            : params_(params), clearance_(std::move(clearance))
        {
        }

        void RegulatedPurePursuit::setPath(const Path2 &path)
        {
            path_ = path;
            progressSegment_ = 0;
            blocked_ = false;
        }

        double RegulatedPurePursuit::limitAcceleration(double target, double current, double maxAccel, double dt) const
        {
            if (!(dt > 0.0))
                return target;
            return std::clamp(target, current - maxAccel * dt, current + maxAccel * dt);
        }

        bool RegulatedPurePursuit::arcCollides(const Pose2 &pose, double v, double w, double horizon, double radius,
                                               double &minClearance) const
        {
            if (!clearance_ || v <= 0.0)
                return false;
            // Walk the constant-twist arc in steps of a fraction of the footprint.
            const double distance = std::max(v * horizon, params_.footprint_radius);
            const double step = 0.25 * params_.footprint_radius;
            const double curvature = w / v;
            for (double s = step; s <= distance + 1e-9; s += step)
            {
                double x, y;
                if (std::abs(curvature) > 1e-9)
                {
                    const double yaw = pose.yaw + curvature * s;
                    x = pose.x + (std::sin(yaw) - std::sin(pose.yaw)) / curvature;
                    y = pose.y - (std::cos(yaw) - std::cos(pose.yaw)) / curvature;
                }
                else
                {
                    x = pose.x + s * std::cos(pose.yaw);
                    y = pose.y + s * std::sin(pose.yaw);
                }
                const double c = clearance_(x, y);
                minClearance = std::min(minClearance, c);
                if (c < radius)
                    return true;
            }
            return false;
        }

        bool RegulatedPurePursuit::pathCollides(const PathPoint &from, double distance, double radius,
                                                double &minClearance) const
        {
            if (!clearance_)
                return false;
            const double step = 0.25 * params_.footprint_radius;
            Eigen::Vector2d a = from.p_world;
            double walked = 0.0, next = step;
            for (std::size_t i = from.segment; i + 1 < path_.size() && next <= distance + 1e-9; ++i)
            {
                const Eigen::Vector2d b(path_[i + 1].x, path_[i + 1].y);
                const double l = (b - a).norm();
                for (; next <= walked + l + 1e-12 && next <= distance + 1e-9; next += step)
                {
                    const Eigen::Vector2d q = l > 0.0 ? Eigen::Vector2d(a + (b - a) * ((next - walked) / l)) : b;
                    const double c = clearance_(q.x(), q.y());
                    minClearance = std::min(minClearance, c);
                    if (c < radius)
                        return true;
                }
                walked += l;
                a = b;
            }
            return false;
        }

        PathPoint RegulatedPurePursuit::advanceProgress(const Eigen::Vector2d &robot)
        {
            std::size_t windowEnd = progressSegment_;
            double windowLength = 0.0;
            while (windowEnd + 1 < path_.size() && windowLength < 2.0 * params_.max_lookahead_dist + 1.0)
            {
                windowLength += std::hypot(path_[windowEnd + 1].x - path_[windowEnd].x,
                                           path_[windowEnd + 1].y - path_[windowEnd].y);
                ++windowEnd;
            }
            const PathPoint closest =
                closestPoint(path_, robot, progressSegment_, std::max(windowEnd, progressSegment_ + 1));
            progressSegment_ = closest.segment;
            return closest;
        }

        bool RegulatedPurePursuit::finishAtGoal(const Pose2 &pose, const VelocityCommand &velocity, double dt,
                                                FollowResult &result) const
        {
            const RegulatedPurePursuitParams &p = params_;
            const Pose2 &goal = path_.back();
            const double goalDistance = std::hypot(goal.x - pose.x, goal.y - pose.y);
            if (goalDistance > p.xy_goal_tolerance || result.remaining > p.xy_goal_tolerance + 1e-9)
                return false;
            const double headingError = wrap(goal.yaw - pose.yaw);
            if (p.align_to_goal_heading && std::abs(headingError) > p.yaw_goal_tolerance)
            {
                result.status = FollowStatus::RotatingToHeading;
                const double w = std::copysign(p.rotate_to_heading_angular_vel, headingError);
                result.command.w = limitAcceleration(w, velocity.w, p.max_angular_accel, dt);
                result.reason = "align to goal heading";
                return true;
            }
            result.status = FollowStatus::GoalReached;
            result.reason = "within goal tolerance";
            return true;
        }

        void RegulatedPurePursuit::aimAtCarrot(const Pose2 &pose, const VelocityCommand &velocity,
                                               const PathPoint &closest, FollowResult &result) const
        {
            const RegulatedPurePursuitParams &p = params_;
            const Eigen::Vector2d robot(pose.x, pose.y);
            double lookahead = p.lookahead_dist;
            if (p.use_velocity_scaled_lookahead_dist)
                lookahead = std::abs(velocity.v) * p.lookahead_time;
            lookahead = std::clamp(lookahead, p.min_lookahead_dist, p.max_lookahead_dist);
            const PathPoint carrot = firstPointOutside(path_, closest, robot, lookahead);
            result.carrot_world = carrot.p_world;
            result.lookahead = lookahead;
            const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
            const Eigen::Vector2d rel = carrot.p_world - robot;
            const double xBase = c * rel.x() + s * rel.y(), yBase = -s * rel.x() + c * rel.y();
            const double d2 = xBase * xBase + yBase * yBase;
            result.curvature = d2 > 1e-12 ? 2.0 * yBase / d2 : 0.0;
            result.angleToCarrot = std::atan2(yBase, xBase);
        }

        double RegulatedPurePursuit::regulatedSpeed(FollowResult &result) const
        {
            const RegulatedPurePursuitParams &p = params_;
            double v = p.desired_linear_vel;
            result.reason = "cruise";
            // Curvature and proximity: each a ceiling below the cruise speed.
            double regulated = v;
            if (p.use_regulated_linear_velocity_scaling && std::abs(result.curvature) > 1e-9)
            {
                const double radius = 1.0 / std::abs(result.curvature);
                if (radius < p.regulated_linear_scaling_min_radius)
                {
                    regulated = v * radius / p.regulated_linear_scaling_min_radius;
                    result.reason = "curvature";
                }
            }
            if (p.use_cost_regulated_linear_velocity_scaling && clearance_ && result.clearance < p.cost_scaling_dist)
            {
                const double byCost = v * p.cost_scaling_gain * result.clearance / p.cost_scaling_dist;
                if (byCost < regulated)
                {
                    regulated = byCost;
                    result.reason = "obstacle proximity";
                }
            }
            if (regulated < v)
                v = std::max(regulated, std::min(p.regulated_linear_scaling_min_speed, v));
            // Approach: slow down over the last stretch of the path.
            if (result.remaining < p.approach_velocity_scaling_dist)
            {
                const double byApproach =
                    std::max(p.desired_linear_vel * result.remaining / p.approach_velocity_scaling_dist,
                             p.min_approach_linear_velocity);
                if (byApproach < v)
                {
                    v = byApproach;
                    result.reason = "approach";
                }
            }
            return v;
        }

        bool RegulatedPurePursuit::blockedAhead(const Pose2 &pose, const PathPoint &closest, double v, bool wasBlocked,
                                                FollowResult &result) const
        {
            const RegulatedPurePursuitParams &p = params_;
            const double radius = p.footprint_radius + (wasBlocked ? p.collision_release_margin : 0.0);
            const double horizon = p.max_allowed_time_to_collision_up_to_carrot;
            const bool collides =
                p.collision_check_along_path
                    ? pathCollides(closest, std::max(p.desired_linear_vel * horizon, p.footprint_radius), radius,
                                   result.clearance)
                    : arcCollides(pose, v, v * result.curvature, horizon, radius, result.clearance);
            return p.use_collision_detection && collides;
        }

        FollowResult RegulatedPurePursuit::computeVelocity(const Pose2 &pose, const VelocityCommand &velocity,
                                                           double dt)
        {
            FollowResult result;
            const bool wasBlocked = blocked_;
            blocked_ = false;
            if (path_.empty())
                return result;
            const RegulatedPurePursuitParams &p = params_;
            const PathPoint closest = advanceProgress(Eigen::Vector2d(pose.x, pose.y));
            result.remaining = std::max(0.0, pathLength(path_) - closest.distanceAlong);
            result.clearance = clearance_ ? clearance_(pose.x, pose.y) : INFINITY;
            if (finishAtGoal(pose, velocity, dt, result))
                return result;

            aimAtCarrot(pose, velocity, closest, result);
            // Facing away from the carrot: turn on the spot first.
            if (p.use_rotate_to_heading && std::abs(result.angleToCarrot) > p.rotate_to_heading_min_angle)
            {
                result.status = FollowStatus::RotatingToHeading;
                const double w = std::copysign(p.rotate_to_heading_angular_vel, result.angleToCarrot);
                result.command.w = limitAcceleration(w, velocity.w, p.max_angular_accel, dt);
                result.reason = "rotate to path heading";
                return result;
            }

            double v = regulatedSpeed(result);
            // Collision ahead along the arc we would drive (checked at the regulated, not the ramped, speed).
            if (blockedAhead(pose, closest, v, wasBlocked, result))
            {
                blocked_ = true;
                result.status = FollowStatus::Blocked;
                result.reason =
                    "collision ahead within " + std::to_string(p.max_allowed_time_to_collision_up_to_carrot) + " s";
                return result;
            }

            v = limitAcceleration(v, velocity.v, p.max_linear_accel, dt);
            double w = v * result.curvature;
            if (std::abs(w) > p.max_angular_vel)
            {
                v *= p.max_angular_vel / std::abs(w);
                w = std::copysign(p.max_angular_vel, w);
            }
            result.command = {v, w};
            result.status = FollowStatus::Following;
            return result;
        }
    } // namespace control
} // namespace arcnav
