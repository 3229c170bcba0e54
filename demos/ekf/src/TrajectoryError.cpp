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

#include "arcnav/ekf/TrajectoryError.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace ekf
    {
        TrajectoryError compareTrajectories(const std::vector<StampedPose> &estimate,
                                            const std::vector<StampedPose> &truth, double maxGap)
        {
            TrajectoryError result;
            if (truth.empty())
                return result;
            double sumPosition = 0.0, sumYaw = 0.0;
            std::size_t j = 0;
            for (const StampedPose &e : estimate)
            {
                if (e.t < truth.front().t || e.t > truth.back().t)
                    continue;
                while (j + 1 < truth.size() && truth[j + 1].t < e.t)
                    ++j;
                const StampedPose &a = truth[j];
                const StampedPose &b = j + 1 < truth.size() ? truth[j + 1] : truth[j];
                const double span = b.t - a.t;
                if (span > maxGap)
                    continue;
                const double f = span > 0.0 ? std::clamp((e.t - a.t) / span, 0.0, 1.0) : 0.0;
                const Eigen::Vector3d p = (1.0 - f) * a.p_world_base + f * b.p_world_base;
                const Eigen::Quaterniond q = a.q_world_base.slerp(f, b.q_world_base);
                PoseError err;
                err.t = e.t;
                err.position = (e.p_world_base - p).norm();
                err.yaw = std::abs(wrapAngle(rollPitchYaw(e.q_world_base)(2) - rollPitchYaw(q)(2)));
                sumPosition += err.position * err.position;
                sumYaw += err.yaw * err.yaw;
                result.positionMax = std::max(result.positionMax, err.position);
                result.errors.push_back(err);
            }
            if (!result.errors.empty())
            {
                result.positionRmse = std::sqrt(sumPosition / result.errors.size());
                result.yawRmse = std::sqrt(sumYaw / result.errors.size());
            }
            return result;
        }
    } // namespace ekf
} // namespace arcnav
