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

// How the run counts contacts with people: one definition of "while moving" for the contacts and the closest
// approach.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "WorldContact.h"

namespace
{
    /** A person standing at (2, 0) for good. */
    arcnav::sim::World personStanding()
    {
        arcnav::sim::World w;
        arcnav::sim::CrossingPerson p;
        p.name = "walker";
        p.start_world = Eigen::Vector2d(2.0, 0.0);
        p.end_world = Eigen::Vector2d(2.0, 1.0);
        p.startTime = 1e9; // it stands at its start until then
        w.people.push_back(p);
        return w;
    }
} // namespace

TEST(PersonContact, AContactDuringWhichTheRobotMovesIsOneWhileMovingAsTheClosestApproachWhileMovingSays)
{
    const arcnav::sim::World world = personStanding();
    std::vector<std::string> reports;
    arcnav::nav::detail::PersonContact people(world, arcnav::nav::RobotModel(),
                                              [&](double, const std::string &r) { reports.push_back(r); });
    // The body (0.30 m) touches the person (0.25 m) nearer than 0.55 m: it stands touching them, then drives on
    // through them at 0.2 m/s.
    people.check(1.5, 0.0, 0.0, 0.0);
    EXPECT_EQ(people.whileStanding(), 1);
    EXPECT_EQ(people.whileMoving(), 0);
    people.check(1.55, 0.0, 0.2, 0.1);
    EXPECT_LT(people.minClearanceMoving(), 0.0);
    EXPECT_EQ(people.whileMoving(), 1);
    EXPECT_EQ(people.whileStanding(), 0);
    ASSERT_EQ(reports.size(), 2u);
    EXPECT_NE(reports[1].find("moves in contact with walker"), std::string::npos) << reports[1];
    // The same contact is counted once.
    people.check(1.6, 0.0, 0.2, 0.2);
    EXPECT_EQ(people.whileMoving() + people.whileStanding(), 1);
}

TEST(PersonContact, AContactWhileStandingThroughoutStaysOneWhileStanding)
{
    const arcnav::sim::World world = personStanding();
    arcnav::nav::detail::PersonContact people(world, arcnav::nav::RobotModel(), {});
    // Moving up to the person, then standing while touching (a turn on the spot does not move the body).
    people.check(1.3, 0.0, 0.2, 0.0);
    people.check(1.5, 0.0, 0.0, 0.1);
    people.check(1.5, 0.0, 0.02, 0.2);
    EXPECT_EQ(people.whileStanding(), 1);
    EXPECT_EQ(people.whileMoving(), 0);
    EXPECT_GE(people.minClearanceMoving(), 0.0);
    // Out of contact and in again while moving: a second contact, this one while moving.
    people.check(1.0, 0.0, 0.0, 0.3);
    people.check(1.5, 0.0, 0.3, 0.4);
    EXPECT_EQ(people.whileMoving(), 1);
    EXPECT_EQ(people.whileStanding(), 1);
}
