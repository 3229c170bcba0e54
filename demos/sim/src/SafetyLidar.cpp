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

#include "arcnav/sim/SafetyLidar.h"

#include <cmath>
#include <limits>

namespace arcnav
{
    namespace sim
    {
        SafetyLidar::SafetyLidar(const SafetyLidarParams &params) : params_(params), rng_(params.seed)
        {
        }

        LaserScan SafetyLidar::scan(const World &world, const Pose2 &pose_world, double t)
        {
            LaserScan s;
            s.t = t;
            s.angleMin = -M_PI;
            s.angleIncrement = 2.0 * M_PI / params_.beams;
            s.rangeMin = params_.rangeMin;
            s.rangeMax = params_.rangeMax;
            s.ranges.resize(params_.beams);
            std::normal_distribution<double> noise(0.0, params_.rangeNoise);
            const Eigen::Vector3d origin(pose_world.x, pose_world.y, params_.height);
            for (int i = 0; i < params_.beams; ++i)
            {
                const double a = pose_world.yaw + s.angleMin + i * s.angleIncrement;
                const double d = world.raycastDistance(origin, Eigen::Vector3d(std::cos(a), std::sin(a), 0.0),
                                                       params_.rangeMin, params_.rangeMax, t);
                s.ranges[i] = std::isfinite(d) ? float(std::max(params_.rangeMin, d + noise(rng_)))
                                               : std::numeric_limits<float>::infinity();
            }
            return s;
        }
    } // namespace sim
} // namespace arcnav
