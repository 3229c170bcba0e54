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

#include "arcnav/common/Yaml.h"

#include <cmath>
#include <map>

namespace arcnav
{
    namespace control
    {
        RegulatedPurePursuitParams parseRegulatedPurePursuitParams(const std::string &yamlText,
                                                                   const std::string &sourceName)
        {
            RegulatedPurePursuitParams p;
            const std::map<std::string, double *> numbers = {
                {"desired_linear_vel", &p.desired_linear_vel},
                {"lookahead_dist", &p.lookahead_dist},
                {"min_lookahead_dist", &p.min_lookahead_dist},
                {"max_lookahead_dist", &p.max_lookahead_dist},
                {"lookahead_time", &p.lookahead_time},
                {"min_approach_linear_velocity", &p.min_approach_linear_velocity},
                {"approach_velocity_scaling_dist", &p.approach_velocity_scaling_dist},
                {"regulated_linear_scaling_min_radius", &p.regulated_linear_scaling_min_radius},
                {"regulated_linear_scaling_min_speed", &p.regulated_linear_scaling_min_speed},
                {"cost_scaling_dist", &p.cost_scaling_dist},
                {"cost_scaling_gain", &p.cost_scaling_gain},
                {"max_angular_vel", &p.max_angular_vel},
                {"max_linear_accel", &p.max_linear_accel},
                {"max_angular_accel", &p.max_angular_accel},
                {"rotate_to_heading_angular_vel", &p.rotate_to_heading_angular_vel},
                {"rotate_to_heading_min_angle", &p.rotate_to_heading_min_angle},
                {"max_allowed_time_to_collision_up_to_carrot", &p.max_allowed_time_to_collision_up_to_carrot},
                {"footprint_radius", &p.footprint_radius},
                {"collision_release_margin", &p.collision_release_margin},
                {"xy_goal_tolerance", &p.xy_goal_tolerance},
                {"yaw_goal_tolerance", &p.yaw_goal_tolerance}};
            const std::map<std::string, bool *> booleans = {
                {"use_velocity_scaled_lookahead_dist", &p.use_velocity_scaled_lookahead_dist},
                {"use_regulated_linear_velocity_scaling", &p.use_regulated_linear_velocity_scaling},
                {"use_cost_regulated_linear_velocity_scaling", &p.use_cost_regulated_linear_velocity_scaling},
                {"use_rotate_to_heading", &p.use_rotate_to_heading},
                {"use_collision_detection", &p.use_collision_detection},
                {"collision_check_along_path", &p.collision_check_along_path},
                {"align_to_goal_heading", &p.align_to_goal_heading}};

            YAML::Node root = parseYaml(yamlText, sourceName);
            if (root.IsNull())
                return p;
            if (root.IsMap() && root["FollowPath"])
                root = root["FollowPath"];
            YamlFields f(root, sourceName, "", "a map of controller parameters");
            f.mark("plugin");
            Range finiteAtLeast0 = Range::atLeast(0.0);
            finiteAtLeast0.highOpen = true;
            for (const auto &n : numbers)
                *n.second = f.number(n.first, *n.second, finiteAtLeast0);
            for (const auto &b : booleans)
                *b.second = f.boolean(b.first, *b.second);
            f.rejectUnread("of the regulated pure pursuit controller (see doc/stack.md)");
            if (p.min_lookahead_dist > p.max_lookahead_dist)
                f.fail(f.get("min_lookahead_dist"), "min_lookahead_dist", "expected <= max_lookahead_dist");
            if (p.desired_linear_vel <= 0.0)
                f.fail(f.get("desired_linear_vel"), "desired_linear_vel", "expected a number > 0");
            return p;
        }
    } // namespace control
} // namespace arcnav
