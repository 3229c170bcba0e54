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

#include "WorldContact.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "Format.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            WorldContact::WorldContact(const sim::World &staticWorld, const RobotModel &model)
                : world_(staticWorld), model_(model), minClearance_(std::numeric_limits<double>::infinity())
            {
            }

            bool WorldContact::enters(double x, double y)
            {
                const double c = world_.clearance(x, y, 0.02, model_.height, 0.0);
                minClearance_ = std::min(minClearance_, c - model_.radius);
                const bool hit = c < model_.radius, entered = hit && !inside_;
                collisions_ += entered ? 1 : 0;
                inside_ = hit;
                return entered;
            }

            PersonContact::PersonContact(const sim::World &world, const RobotModel &model,
                                         std::function<void(double, const std::string &)> report)
                : world_(world), model_(model), report_(std::move(report)),
                  minClearance_(std::numeric_limits<double>::infinity()),
                  minClearanceMoving_(std::numeric_limits<double>::infinity())
            {
            }

            void PersonContact::check(double x, double y, double speed, double t)
            {
                inside_.resize(world_.people.size(), false);
                countedMoving_.resize(world_.people.size(), false);
                const bool moving = std::abs(speed) >= standingSpeed;
                // Said only when a contact is reported: this runs at every simulator step.
                const auto robotMotion = [&]
                { return moving ? "at " + fmt(std::abs(speed)) + " m/s" : std::string("standing"); };
                for (std::size_t i = 0; i < world_.people.size(); ++i)
                {
                    const sim::CrossingPerson &person = world_.people[i];
                    const double c =
                        (person.position(t) - Eigen::Vector2d(x, y)).norm() - person.radius - model_.radius;
                    minClearance_ = std::min(minClearance_, c);
                    if (moving)
                        minClearanceMoving_ = std::min(minClearanceMoving_, c);
                    const bool touch = c < 0.0;
                    if (touch && !inside_[i])
                    {
                        (moving ? moving_ : standing_) += 1;
                        countedMoving_[i] = moving;
                        if (report_)
                            report_(t,
                                    "contact with " + person.name + " (robot " + robotMotion() + ", " + status + ")");
                    }
                    else if (touch && moving && !countedMoving_[i])
                    {
                        // One contact, one kind: a robot that moves while it touches someone moves in contact, as
                        // the closest approach while moving counts it.
                        standing_ -= 1;
                        moving_ += 1;
                        countedMoving_[i] = true;
                        if (report_)
                            report_(t, "the robot moves in contact with " + person.name + " (" + robotMotion() + ", " +
                                           status + "): a contact while moving");
                    }
                    inside_[i] = touch;
                }
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
