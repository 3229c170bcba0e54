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

#include "arcnav/sim/DepthCamera.h"
#include "arcnav/sim/Person.h"
#include "arcnav/sim/World.h"

#include <gtest/gtest.h>

#include <limits>

using namespace arcnav;
using namespace arcnav::sim;
using arcnav::DepthImage;

namespace
{
    CrossingPerson crossing()
    {
        CrossingPerson p;
        p.start_world = Eigen::Vector2d(0.0, -2.0);
        p.end_world = Eigen::Vector2d(0.0, 2.0);
        p.speed = 0.5;
        p.startTime = 1.0;
        return p;
    }
} // namespace

TEST(CrossingPerson, WalksTheSegmentAtTheGivenSpeedAndTurnsBack)
{
    const CrossingPerson p = crossing();
    EXPECT_TRUE(p.position(0.0).isApprox(Eigen::Vector2d(0.0, -2.0))); // waiting to start
    EXPECT_TRUE(p.position(1.0).isApprox(Eigen::Vector2d(0.0, -2.0)));
    EXPECT_NEAR(p.position(3.0).y(), -1.0, 1e-12); // 2 s at 0.5 m/s
    EXPECT_NEAR(p.position(9.0).y(), 2.0, 1e-12);  // the end after 8 s
    EXPECT_NEAR(p.position(11.0).y(), 1.0, 1e-12); // coming back
    EXPECT_NEAR(p.position(17.0).y(), -2.0, 1e-12);
    EXPECT_NEAR(p.velocity(5.0).y(), 0.5, 1e-6);
    EXPECT_NEAR(p.velocity(12.0).y(), -0.5, 1e-6);

    CrossingPerson once = p;
    once.pingPong = false;
    EXPECT_NEAR(once.position(20.0).y(), 2.0, 1e-12);
    EXPECT_NEAR(once.velocity(20.0).norm(), 0.0, 1e-9);
}

TEST(CrossingPerson, StopsInTheWayWhenToldAndResumesAfterTheDuration)
{
    CrossingPerson p = crossing();
    p.stopAtFraction = 0.5; // the middle of the segment: (0, 0)
    p.stopDuration = 4.0;
    EXPECT_NEAR(p.position(4.0).y(), -0.5, 1e-12);
    EXPECT_NEAR(p.position(5.0).y(), 0.0, 1e-12); // arrives at 1 + 2 / 0.5
    EXPECT_NEAR(p.position(8.9).y(), 0.0, 1e-12); // standing
    EXPECT_NEAR(p.velocity(7.0).norm(), 0.0, 1e-9);
    EXPECT_NEAR(p.position(11.0).y(), 1.0, 1e-12); // walking again since t = 9

    p.stopDuration = std::numeric_limits<double>::infinity();
    EXPECT_NEAR(p.position(1000.0).y(), 0.0, 1e-12);
}

TEST(CrossingPerson, DepthCameraSeesThePersonWhereTheyAre)
{
    World world;
    world.floor = false;
    CrossingPerson p = crossing();
    p.start_world = Eigen::Vector2d(3.0, -2.0);
    p.end_world = Eigen::Vector2d(3.0, 2.0);
    world.people.push_back(p);
    DepthCameraParams params;
    params.intrinsics = CameraIntrinsics::d455Downscaled();
    const DepthCamera camera(params);
    const Eigen::Isometry3d T_world_optical = cameraMount(0.0, 0.0, 0.25);

    // At t = 5 the person is at (3, 0): the centre pixel sees the front of the cylinder.
    const DepthImage crossingNow = camera.render(world, T_world_optical, 5.0);
    EXPECT_NEAR(crossingNow.at(106, 60), 3.0 - p.radius, 1e-3);
    // At t = 0 they stand at (3, -2), off to the right (optical +x is world -y): the centre sees nothing.
    const DepthImage before = camera.render(world, T_world_optical, 0.0);
    EXPECT_EQ(before.at(106, 60), std::numeric_limits<float>::infinity());
    // ... and the world's clearance follows them too.
    EXPECT_NEAR(world.clearance(2.0, 0.0, 0.0, 1.0, 5.0), 1.0 - p.radius, 1e-9);
}
