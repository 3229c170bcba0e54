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

#include "PersonCrossing.h"

#include <cmath>
#include <string>

#include "Format.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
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

                /** The crossing's decision, making the person stop there with \e stop >= 0. */
                std::string stopThere(sim::CrossingPerson &person, const Crossing &c, double tRoute, double stop)
                {
                    std::string what = "the person's route crosses the path " + fmt(c.along) + " m ahead, at (" +
                                       fmt(c.at.x()) + ", " + fmt(c.at.y()) + ")";
                    if (stop < 0.0)
                        return what;
                    person.stopAtFraction = tRoute;
                    person.stopDuration = stop;
                    return what + (std::isinf(stop) ? "; it will stop there and stay"
                                                    : "; it will stop there for " + fmt(stop, 1) + " s");
                }
            } // namespace

            Crossing scheduleCrossing(sim::CrossingPerson &person, const std::vector<Eigen::Vector2d> &path, double now,
                                      double stop, DecisionLog &decide)
            {
                Crossing c;
                const double routeLength = (person.end_world - person.start_world).norm();
                if (routeLength <= 0.0 || person.route.size() >= 2)
                    return c; // a walker keeps to its own route and pauses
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
                        c.crosses = true;
                        c.at = path[i - 1] + tPath * (path[i] - path[i - 1]);
                        c.along = along + tPath * segment;
                        decide(now, "scenario: " + stopThere(person, c, tRoute, stop));
                        return c;
                    }
                    along += segment;
                }
                decide(now, "scenario: the person's route does not cross the path ahead of the person");
                return c;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
