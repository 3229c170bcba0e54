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

#ifndef ARCNAV_CONTROL_REGULATED_PURE_PURSUIT_
#define ARCNAV_CONTROL_REGULATED_PURE_PURSUIT_

#include "arcnav/control/PathFollower.h"

#include <functional>
#include <string>

namespace arcnav
{
    namespace control
    {
        /** \brief Distance [m] from the world point (x, y) to the nearest obstacle the robot body could hit
            (0 inside one, large when free). Supplied by the map (distance field) or the simulator. */
        using ClearanceFunction = std::function<double(double x, double y)>;

        /** \brief Parameters of RegulatedPurePursuit, named and defaulted as in Nav2's
            nav2_regulated_pure_pursuit_controller (plus goal and footprint settings, which Nav2 keeps elsewhere). */
        struct RegulatedPurePursuitParams
        {
            double desired_linear_vel = 0.5;                   ///< cruise speed [m/s]
            double lookahead_dist = 0.6;                       ///< fixed lookahead [m] (when not velocity-scaled)
            double min_lookahead_dist = 0.3;                   ///< [m]
            double max_lookahead_dist = 0.9;                   ///< [m]
            double lookahead_time = 1.5;                       ///< velocity-scaled lookahead = |v| * this [s]
            bool use_velocity_scaled_lookahead_dist = true;    ///< scale the lookahead with speed
            double min_approach_linear_velocity = 0.05;        ///< floor of the approach slow-down [m/s]
            double approach_velocity_scaling_dist = 0.6;       ///< slow down within this path length of the goal [m]
            bool use_regulated_linear_velocity_scaling = true; ///< slow down on tight curves
            double regulated_linear_scaling_min_radius = 0.9;  ///< curves tighter than this are slowed [m]
            double regulated_linear_scaling_min_speed = 0.25;  ///< regulation never goes below this [m/s]
            bool use_cost_regulated_linear_velocity_scaling = true; ///< slow down near obstacles
            double cost_scaling_dist = 0.6;                         ///< clearance below which to slow [m]
            double cost_scaling_gain = 1.0;                         ///< speed factor = gain * clearance / dist
            double max_angular_vel = 1.8;                           ///< [rad/s]
            double max_linear_accel = 1.0;                          ///< [m/s^2]
            double max_angular_accel = 3.2;                         ///< [rad/s^2]
            bool use_rotate_to_heading = true;                      ///< turn on the spot when facing away
            double rotate_to_heading_angular_vel = 1.8;             ///< [rad/s]
            double rotate_to_heading_min_angle = 0.785; ///< turn on the spot beyond this heading error [rad]
            bool use_collision_detection = true;        ///< stop when the arc ahead hits an obstacle
            double max_allowed_time_to_collision_up_to_carrot = 1.0; ///< collision horizon [s]
            double footprint_radius = 0.3;                           ///< robot radius for the collision check [m]
            /** \brief Hysteresis of the collision check [m]: after a Blocked step the arc must clear the obstacles by
                footprint_radius + this before the robot moves again, so an obstacle at the edge of the check does
                not make it creep forward in stop-and-go steps (not in Nav2; 0 = off). */
            double collision_release_margin = 0.0;
            /** \brief Check the path ahead instead of the constant-twist arc (not in Nav2): from the robot's
                projection on the path over desired_linear_vel * max_allowed_time_to_collision_up_to_carrot (at least
                footprint_radius). The arc extrapolates the current curvature, which swings while the robot stops and
                starts (the lookahead shrinks with the speed), so it can sweep over an obstacle beside a path that
                does not; the path is where the robot is going. */
            bool collision_check_along_path = false;
            double xy_goal_tolerance = 0.1;     ///< [m]
            double yaw_goal_tolerance = 0.25;   ///< [rad]
            bool align_to_goal_heading = false; ///< turn to the goal pose's yaw at the end
        };

        /** \brief Regulated pure pursuit (Macenski et al., 2023): a pure-pursuit carrot at a speed-scaled lookahead;
            speed limited by the curvature to the carrot, by the clearance to obstacles, and slowed on approach to
            the goal; rotates in place when facing away; stops when the arc ahead would collide. */
        class RegulatedPurePursuit : public PathFollower
        {
        public:
            /** \brief A follower; \a clearance may be empty (no obstacle regulation, no collision detection). */
            explicit RegulatedPurePursuit(const RegulatedPurePursuitParams &params = RegulatedPurePursuitParams(),
                                          ClearanceFunction clearance = ClearanceFunction());

            void setPath(const Path2 &path) override;
            FollowResult computeVelocity(const Pose2 &pose, const VelocityCommand &velocity, double dt) override;

            /** \brief Replaces the clearance callback. */
            void setClearanceFunction(ClearanceFunction clearance)
            {
                clearance_ = std::move(clearance);
            }
            /** \brief The parameters. */
            const RegulatedPurePursuitParams &params() const
            {
                return params_;
            }

        private:
            /** \brief \e target reached from \e current with at most \e maxAccel over \e dt. */
            double limitAcceleration(double target, double current, double maxAccel, double dt) const;
            /** \brief Whether the arc driven at (\e v, \e w) for \e horizon seconds comes closer than \e radius to an
                obstacle; lowers \e minClearance to the least clearance seen. */
            bool arcCollides(const Pose2 &pose, double v, double w, double horizon, double radius,
                             double &minClearance) const;
            /** \brief The same along the path for \e distance metres from \e from. */
            bool pathCollides(const PathPoint &from, double distance, double radius, double &minClearance) const;
            /** \brief The path point closest to \e robot in a window ahead of the progress so far (so that a path
                passing near itself does not make the robot skip ahead); advances the progress. */
            PathPoint advanceProgress(const Eigen::Vector2d &robot);
            /** \brief At the goal: fills \e result (align to the goal heading, or stop) and returns true. */
            bool finishAtGoal(const Pose2 &pose, const VelocityCommand &velocity, double dt,
                              FollowResult &result) const;
            /** \brief The carrot (where the path leaves the lookahead circle) and the curvature to it, into
                \e result. */
            void aimAtCarrot(const Pose2 &pose, const VelocityCommand &velocity, const PathPoint &closest,
                             FollowResult &result) const;
            /** \brief The cruise speed regulated by curvature, obstacle proximity and the approach to the goal; the
                limiting one becomes \e result's reason. */
            double regulatedSpeed(FollowResult &result) const;
            /** \brief Whether driving on at \e v collides within the time horizon (along the arc or the path). */
            bool blockedAhead(const Pose2 &pose, const PathPoint &closest, double v, bool wasBlocked,
                              FollowResult &result) const;

            /** \brief The parameters. */
            RegulatedPurePursuitParams params_;
            /** \brief The obstacle clearance at a point (may be empty: no collision checks). */
            ClearanceFunction clearance_;
            /** \brief The path followed. */
            Path2 path_;
            /** \brief The robot has passed the vertices before this segment. */
            std::size_t progressSegment_ = 0;
            /** \brief The last step was Blocked (the release margin applies). */
            bool blocked_ = false;
        };

        /** \brief Reads RegulatedPurePursuitParams from YAML text (the keys above; a Nav2 `FollowPath:` map or a
            flat map). Unknown keys and bad values throw arcnav::Error naming \a sourceName, the line and the key. */
        RegulatedPurePursuitParams parseRegulatedPurePursuitParams(const std::string &yamlText,
                                                                   const std::string &sourceName = "<string>");
    } // namespace control
} // namespace arcnav

#endif
