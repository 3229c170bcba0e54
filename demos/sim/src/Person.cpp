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

#include "arcnav/sim/Person.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace sim
    {
        double CrossingPerson::distanceWalked(double t) const
        {
            const double tau = t - startTime;
            if (tau <= 0.0)
                return 0.0;
            const double length = (end_world - start_world).norm();
            if (stopAtFraction >= 0.0)
            {
                const double dStop = std::min(stopAtFraction, 1.0) * length;
                const double tReach = dStop / speed;
                if (tau >= tReach)
                {
                    if (tau - tReach < stopDuration)
                        return dStop;
                    return speed * (tau - stopDuration);
                }
            }
            return speed * tau;
        }

        namespace
        {
            /** Where a walker on \e route is \e tau seconds after it set off (see CrossingPerson). */
            Eigen::Vector2d walk(const std::vector<Eigen::Vector2d> &route, const std::vector<double> &pauses,
                                 double speed, bool pingPong, double tau)
            {
                // One pass: pause at each point, then its leg; back the same way with pingPong.
                std::vector<int> order;
                for (int i = 0; i < int(route.size()); ++i)
                    order.push_back(i);
                if (pingPong)
                    for (int i = int(route.size()) - 2; i >= 1; --i)
                        order.push_back(i);
                auto pause = [&](int i) { return i < int(pauses.size()) ? std::max(0.0, pauses[i]) : 0.0; };
                double cycle = 0.0;
                const std::size_t legs = pingPong ? order.size() : order.size() - 1;
                for (std::size_t k = 0; k < legs; ++k)
                    cycle += pause(order[k]) + (route[order[(k + 1) % order.size()]] - route[order[k]]).norm() / speed;
                if (pingPong && cycle > 0.0)
                    tau = std::fmod(tau, cycle);
                for (std::size_t k = 0; k < legs; ++k)
                {
                    const Eigen::Vector2d &a = route[order[k]], &b = route[order[(k + 1) % order.size()]];
                    tau -= pause(order[k]);
                    if (tau <= 0.0)
                        return a;
                    const double duration = (b - a).norm() / speed;
                    if (tau < duration)
                        return a + (b - a) * (tau / duration);
                    tau -= duration;
                }
                return route[order.back()];
            }
        } // namespace

        Eigen::Vector2d CrossingPerson::position(double t) const
        {
            if (route.size() >= 2)
                return walk(route, pauses, speed, pingPong, std::max(0.0, t - startTime));
            const Eigen::Vector2d delta = end_world - start_world;
            const double length = delta.norm();
            if (length <= 0.0)
                return start_world;
            const double d = distanceWalked(t);
            double along = 0.0;
            if (pingPong)
            {
                const double phase = std::fmod(d, 2.0 * length);
                along = phase <= length ? phase : 2.0 * length - phase;
            }
            else
                along = std::min(d, length);
            return start_world + delta * (along / length);
        }

        Eigen::Vector2d CrossingPerson::velocity(double t) const
        {
            // Central difference of the exact position: the motion is piecewise linear in time.
            const double h = 1e-4;
            return (position(t + h) - position(t - h)) / (2.0 * h);
        }
    } // namespace sim
} // namespace arcnav
