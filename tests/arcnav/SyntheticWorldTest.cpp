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

// Bodies, engines, state spaces and the motion validator on small worlds whose answers are known.

#include <fstream>

#include <gtest/gtest.h>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "TestWorlds.h"
#include "arcnav/common/Error.h"
#include "arcnav/world/ClearanceMotionValidator.h"
#include "arcnav/world/DistanceFieldEngine.h"
#include "arcnav/world/FclEngine.h"
#include "arcnav/world/OctoMapValidityChecker.h"
#include "arcnav/world/StateSpaces.h"

using namespace arcnav;

namespace
{
    Eigen::Isometry3d at(double x, double y, double z, double yaw = 0.0)
    {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.translation() = Eigen::Vector3d(x, y, z);
        T.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        return T;
    }

    // A unit cube as an ASCII STL (12 triangles), edge 2 * half.
    void writeCubeStl(const std::string &path, double half)
    {
        const double h = half;
        const Eigen::Vector3d v[8] = {{-h, -h, -h}, {h, -h, -h}, {h, h, -h}, {-h, h, -h},
                                      {-h, -h, h},  {h, -h, h},  {h, h, h},  {-h, h, h}};
        const int f[12][3] = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                              {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
        std::ofstream out(path);
        out << "solid cube\n";
        for (const auto &t : f)
        {
            out << "facet normal 0 0 0\nouter loop\n";
            for (int i : t)
                out << "vertex " << v[i].x() << ' ' << v[i].y() << ' ' << v[i].z() << '\n';
            out << "endloop\nendfacet\n";
        }
        out << "endsolid cube\n";
    }
} // namespace

TEST(BoxWorld, BothEnginesSeeTheBoxWhereItIs)
{
    auto map = std::make_shared<const CollisionMap>(*arcnav_test::boxWorld(), UnknownPolicy::Occupied);
    for (const Body &body : {Body::point(), Body::sphere(0.2), Body::box({0.3, 0.3, 0.3})})
    {
        FclEngine exact(map, body);
        DistanceFieldEngine fast(map, body);
        SCOPED_TRACE(body.describe());
        // Inside the box (0.7..1.3, -0.3..0.3, 0.2..0.8).
        EXPECT_FALSE(exact.isFree(at(1.0, 0.0, 0.5)));
        EXPECT_FALSE(fast.isFree(at(1.0, 0.0, 0.5)));
        // Well clear of it, in the free room.
        EXPECT_TRUE(exact.isFree(at(-1.0, 0.0, 1.0)));
        EXPECT_TRUE(fast.isFree(at(-1.0, 0.0, 1.0)));
        // Just beside the box: 0.25 m from its face at x = 0.7.
        const bool exactNear = exact.isFree(at(0.45, 0.0, 0.5));
        const bool fastNear = fast.isFree(at(0.45, 0.0, 0.5));
        EXPECT_TRUE(!fastNear || exactNear);
    }
    // A 0.2 m sphere 0.25 m from the face is free; 0.15 m from it, it is not.
    EXPECT_TRUE(FclEngine(map, Body::sphere(0.2)).isFree(at(0.45, 0.0, 0.5)));
    EXPECT_TRUE(DistanceFieldEngine(map, Body::sphere(0.2)).isFree(at(0.45, 0.0, 0.5)));
    EXPECT_FALSE(FclEngine(map, Body::sphere(0.2)).isFree(at(0.55, 0.0, 0.5)));
    EXPECT_FALSE(DistanceFieldEngine(map, Body::sphere(0.2)).isFree(at(0.55, 0.0, 0.5)));
}

TEST(BoxWorld, UnknownSpaceFollowsThePolicy)
{
    auto tree = arcnav_test::boxWorld();
    auto occupied = std::make_shared<const CollisionMap>(*tree, UnknownPolicy::Occupied);
    auto free = std::make_shared<const CollisionMap>(*tree, UnknownPolicy::Free);
    // The room ends at z = 2; a 0.3 m sphere at z = 1.9 reaches into unknown space.
    const Body body = Body::sphere(0.3);
    EXPECT_FALSE(FclEngine(occupied, body).isFree(at(0, 0, 1.9)));
    EXPECT_FALSE(DistanceFieldEngine(occupied, body).isFree(at(0, 0, 1.9)));
    EXPECT_TRUE(FclEngine(free, body).isFree(at(0, 0, 1.9)));
    EXPECT_TRUE(DistanceFieldEngine(free, body).isFree(at(0, 0, 1.9)));
    EXPECT_TRUE(occupied->isObstacle({0, 0, 2.5}));
    EXPECT_FALSE(free->isObstacle({0, 0, 2.5}));
}

TEST(BoxWorld, MarginKeepsDistance)
{
    auto map = std::make_shared<const CollisionMap>(*arcnav_test::boxWorld(), UnknownPolicy::Occupied);
    const Body body = Body::sphere(0.2);
    // 0.25 m from the face: free with a 0 margin, not with a 0.1 m margin.
    EXPECT_TRUE(DistanceFieldEngine(map, body, 0.0).isFree(at(0.45, 0, 0.5)));
    EXPECT_FALSE(DistanceFieldEngine(map, body, 0.1).isFree(at(0.45, 0, 0.5)));
    EXPECT_FALSE(FclEngine(map, body, 0.1).isFree(at(0.45, 0, 0.5)));
}

TEST(BoxWorld, StatesOutsideTheMapBoundsAreInvalid)
{
    WorldOptions options;
    options.unknown = UnknownPolicy::Free;
    const World world = makeWorld(*arcnav_test::boxWorld(), Body::point(), SpaceKind::R3, options);
    ompl::base::ScopedState<> s(world.si);
    setState(SpaceKind::R3, {-1.0, 0.0, 1.0}, s.get());
    EXPECT_TRUE(world.si->isValid(s.get()));
    setState(SpaceKind::R3, {-1.0, 0.0, 2.5}, s.get()); // unknown, free by policy, but above the map
    EXPECT_FALSE(world.si->isValid(s.get()));
    setState(SpaceKind::R3, {1.0, 0.0, 0.5}, s.get()); // in the box
    EXPECT_FALSE(world.si->isValid(s.get()));
}

TEST(BoxWorld, ExactAndFastAgreeOnRandomPosesOfEveryBodyKind)
{
    auto map = std::make_shared<const CollisionMap>(*arcnav_test::boxWorld(), UnknownPolicy::Occupied);
    const std::string stl = arcnav_test::tempFile("cube.stl");
    writeCubeStl(stl, 0.15);
    for (const Body &body :
         {Body::point(), Body::sphere(0.25), Body::sphereSet({{{0.2, 0, 0}, 0.1}, {{-0.2, 0, 0}, 0.1}}),
          Body::box({0.4, 0.2, 0.1}), Body::meshFromFile(stl)})
    {
        SCOPED_TRACE(body.describe());
        FclEngine exact(map, body);
        DistanceFieldEngine fast(map, body);
        ompl::RNG rng(3);
        int exactFree = 0, falseFree = 0;
        for (int i = 0; i < 5000; ++i)
        {
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.translation() = Eigen::Vector3d(rng.uniformReal(-2, 2), rng.uniformReal(-2, 2), rng.uniformReal(0, 2));
            double q[4];
            rng.quaternion(q);
            T.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
            const bool e = exact.isFree(T);
            exactFree += e;
            falseFree += fast.isFree(T) && !e;
        }
        EXPECT_EQ(falseFree, 0);
        EXPECT_GT(exactFree, 1000);
    }
    std::remove(stl.c_str());
}

TEST(TableWorld, GroundRobotAtTableTopHeightHitsTheTopButNotTheLegsGap)
{
    // SE(2) robot whose body frame is 0.75 m up (the height of the table top): a 0.2 m sphere.
    WorldOptions options;
    options.height = 0.75;
    const World world = makeWorld(*arcnav_test::tableWorld(), Body::sphere(0.2), SpaceKind::SE2, options);
    ompl::base::ScopedState<> s(world.si);
    setState(SpaceKind::SE2, {1.0, 1.0, 0.0}, s.get()); // under / in the table top
    EXPECT_FALSE(world.si->isValid(s.get()));
    setState(SpaceKind::SE2, {-1.0, -1.0, 0.3}, s.get()); // in the open
    EXPECT_TRUE(world.si->isValid(s.get()));
    // The same robot at 0.35 m fits between the legs under the table.
    options.height = 0.35;
    const World low = makeWorld(*arcnav_test::tableWorld(), Body::sphere(0.2), SpaceKind::SE2, options);
    ompl::base::ScopedState<> t(low.si);
    setState(SpaceKind::SE2, {1.0, 1.0, 0.0}, t.get());
    EXPECT_TRUE(low.si->isValid(t.get()));
}

TEST(StateSpaces, PosesFollowTheStates)
{
    auto se2 =
        makeStateSpace(SpaceKind::SE2, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1)));
    ompl::base::ScopedState<> a(se2);
    setState(SpaceKind::SE2, {0.5, -0.25, M_PI / 2}, a.get());
    const Eigen::Isometry3d T = poseFromState(SpaceKind::SE2, a.get(), 0.4);
    EXPECT_NEAR((T * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0.5, 0.75, 0.4)).norm(), 0.0, 1e-9);

    auto se3 =
        makeStateSpace(SpaceKind::SE3, Eigen::AlignedBox3d(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1)));
    ompl::base::ScopedState<> b(se3);
    setState(SpaceKind::SE3, {0.1, 0.2, 0.3, 0, 0, std::sin(M_PI / 4), std::cos(M_PI / 4)}, b.get());
    const Eigen::Isometry3d U = poseFromState(SpaceKind::SE3, b.get());
    EXPECT_NEAR((U * Eigen::Vector3d(1, 0, 0) - Eigen::Vector3d(0.1, 1.2, 0.3)).norm(), 0.0, 1e-9);
    const auto values = stateValues(SpaceKind::SE3, b.get());
    ASSERT_EQ(values.size(), 7u);
    EXPECT_NEAR(values[5], std::sin(M_PI / 4), 1e-12);

    EXPECT_THROW(setState(SpaceKind::SE3, {1, 2, 3}, b.get()), Error);
    EXPECT_THROW(setState(SpaceKind::SE3, {0, 0, 0, 0, 0, 0, 0}, b.get()), Error);
    EXPECT_THROW(parseSpaceKind("se4"), Error);
    EXPECT_EQ(parseSpaceKind("SE2"), SpaceKind::SE2);
}

TEST(MotionValidator, RejectsAMotionThroughTheBoxAndSkipsChecksInTheOpen)
{
    const World world = makeWorld(*arcnav_test::boxWorld(), Body::sphere(0.1), SpaceKind::R3);
    auto mv = std::dynamic_pointer_cast<ClearanceMotionValidator>(world.si->getMotionValidator());
    ASSERT_TRUE(mv);
    EXPECT_DOUBLE_EQ(mv->step(), 0.05);
    ompl::base::ScopedState<> a(world.si), b(world.si), c(world.si);
    setState(SpaceKind::R3, {0.3, 0.0, 0.5}, a.get());
    setState(SpaceKind::R3, {1.7, 0.0, 0.5}, b.get()); // straight through the box
    ASSERT_TRUE(world.si->isValid(a.get()));
    ASSERT_TRUE(world.si->isValid(b.get()));
    EXPECT_FALSE(world.si->checkMotion(a.get(), b.get()));
    std::pair<ompl::base::State *, double> last(c.get(), 0.0);
    EXPECT_FALSE(mv->checkMotion(a.get(), b.get(), last));
    EXPECT_GT(last.second, 0.0);
    EXPECT_LT(last.second, 0.4 / 1.4 + 0.01); // stops before the face at x = 0.7

    // Above the box, in the open: valid, with far fewer checks than 1.4 m / 5 cm.
    setState(SpaceKind::R3, {-1.5, -1.5, 1.5}, a.get());
    setState(SpaceKind::R3, {1.5, 1.5, 1.5}, b.get());
    const std::size_t before = mv->statesChecked();
    EXPECT_TRUE(world.si->checkMotion(a.get(), b.get()));
    EXPECT_LT(mv->statesChecked() - before, 30u);
    EXPECT_GT(mv->stretchesSkipped(), 0u);
}

TEST(MotionValidator, RotationCountsThroughTheBodyRadius)
{
    // A long thin body (two spheres 0.5 m from the origin) turning in place next to the box.
    const Body body = Body::sphereSet({{{0.5, 0, 0}, 0.05}, {{-0.5, 0, 0}, 0.05}});
    const World world = makeWorld(*arcnav_test::boxWorld(), body, SpaceKind::SE2,
                                  []
                                  {
                                      WorldOptions o;
                                      o.height = 0.5;
                                      return o;
                                  }());
    ompl::base::ScopedState<> a(world.si), b(world.si);
    // At (0.1, -0.0): pointing along y the ends are clear of the box face at x = 0.7; along x one end is in it.
    setState(SpaceKind::SE2, {0.2, 0.0, M_PI / 2}, a.get());
    setState(SpaceKind::SE2, {0.2, 0.0, -M_PI / 2 + 0.01}, b.get());
    ASSERT_TRUE(world.si->isValid(a.get()));
    ASSERT_TRUE(world.si->isValid(b.get()));
    // Turning the short way from +90 to -90 degrees sweeps through 0 (pointing into the box).
    EXPECT_FALSE(world.si->checkMotion(a.get(), b.get()));
}

TEST(Bodies, ParseAndLoad)
{
    EXPECT_EQ(Body::parse("point").kind(), Body::Kind::Point);
    EXPECT_DOUBLE_EQ(Body::parse("sphere:0.3").spheres()[0].radius, 0.3);
    EXPECT_EQ(Body::parse("spheres:0,0,0,0.1;0.2,0,0,0.1").spheres().size(), 2u);
    const Body box = Body::parse("box:0.4,0.2,0.1");
    EXPECT_EQ(box.kind(), Body::Kind::Box);
    // The sphere cover contains the box's corners.
    for (int i = 0; i < 8; ++i)
    {
        const Eigen::Vector3d corner(i & 1 ? 0.2 : -0.2, i & 2 ? 0.1 : -0.1, i & 4 ? 0.05 : -0.05);
        bool inside = false;
        for (const auto &s : box.spheres())
            inside |= (corner - s.centre).norm() <= s.radius;
        EXPECT_TRUE(inside) << corner.transpose();
    }
    const std::string stl = arcnav_test::tempFile("cube.stl");
    writeCubeStl(stl, 0.5);
    const Body mesh = Body::parse("mesh:" + stl + ":0.5");
    EXPECT_EQ(mesh.triangleMesh().triangles.size(), 12u);
    EXPECT_NEAR(mesh.localBounds().sizes().minCoeff(), 0.5, 0.3);
    std::remove(stl.c_str());

    EXPECT_THROW(Body::parse("sphere:-1"), Error);
    EXPECT_THROW(Body::parse("sphere:abc"), Error);
    EXPECT_THROW(Body::parse("box:1,2"), Error);
    EXPECT_THROW(Body::parse("cylinder:1"), Error);
    EXPECT_THROW(Body::parse("mesh:/nonexistent/robot.dae"), Error);
    try
    {
        Body::parse("box:1,x,1", "--body");
        FAIL();
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("--body"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("'x'"), std::string::npos) << e.what();
    }
}
