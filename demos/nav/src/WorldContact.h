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

// The true-world collision check of the driven path.

#ifndef ARCNAV_NAV_WORLD_CONTACT_
#define ARCNAV_NAV_WORLD_CONTACT_

#include <functional>
#include <string>
#include <vector>

#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/World.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            /** \brief The true robot body against the true static world along the driven path: its smallest
                clearance and how often it entered the static geometry. */
            class WorldContact
            {
            public:
                /** \brief Against \e staticWorld, which must outlive this. */
                WorldContact(const sim::World &staticWorld, const RobotModel &model);
                /** \brief The body at (x, y): true when it has just entered the static geometry (a collision). */
                bool enters(double x, double y);
                /** \brief A new stretch of driving: the body counts as outside until checked. */
                void restart()
                {
                    inside_ = false;
                }
                /** \brief Whether the body was inside the static geometry at the last check. */
                bool inside() const
                {
                    return inside_;
                }
                /** \brief The smallest clearance so far [m] (negative: inside); infinity before the first check. */
                double minClearance() const
                {
                    return minClearance_;
                }
                int collisions() const
                {
                    return collisions_;
                }

            private:
                const sim::World &world_;
                RobotModel model_;
                double minClearance_;
                int collisions_{0};
                bool inside_{false};
            };

            /** \brief The true robot body against the world's people at every simulator step, whatever the robot is
                doing (mapping drive, following, waiting): each entry into a person is a contact, counted as "while
                moving" when the robot's true forward speed is at least standingSpeed at any step while it touches
                them (as it enters, or later: a robot walked into that then drives on moves in contact), else "while
                standing" (a turn on the spot does not move the round body: the person walked into it); and the
                closest approach to any person, overall and while moving (at the steps with that speed). The two
                agree: the closest approach while moving is negative exactly when a contact while moving is
                counted. */
            class PersonContact
            {
            public:
                /** \brief Below this forward speed [m/s] the robot stands. */
                static constexpr double standingSpeed = 0.05;

                /** \brief Against the people of \e world (which must outlive this; they are placed at each check's
                    time); \e report is told of each contact (time, sentence; may be empty). */
                PersonContact(const sim::World &world, const RobotModel &model,
                              std::function<void(double, const std::string &)> report);
                /** \brief The true body at (x, y) with forward speed \e speed at time \e t. */
                void check(double x, double y, double speed, double t);
                /** \brief What the robot does now, named in the contact's sentence. */
                std::string status{"mapping drive"};

                int whileMoving() const
                {
                    return moving_;
                }
                int whileStanding() const
                {
                    return standing_;
                }
                /** \brief Closest approach, robot edge to person edge [m] (negative: in contact); infinity when the
                    world has no people (or the robot never moved, for the second). */
                double minClearance() const
                {
                    return minClearance_;
                }
                double minClearanceMoving() const
                {
                    return minClearanceMoving_;
                }

            private:
                const sim::World &world_;
                RobotModel model_;
                std::function<void(double, const std::string &)> report_;
                std::vector<bool> inside_;
                std::vector<bool> countedMoving_; ///< the contact under way is counted as one while moving
                int moving_{0}, standing_{0};
                double minClearance_, minClearanceMoving_;
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
