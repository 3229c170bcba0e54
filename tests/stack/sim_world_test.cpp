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

#include "StackTestSupport.h"
#include "UnitCubeStl.h"

#include "arcnav/sim/DepthCamera.h"
#include "arcnav/sim/World.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <vector>

using namespace arcnav;
using namespace arcnav::sim;
using arcnav::Box;
using arcnav::DepthImage;

namespace
{
    World oneBox(double distance)
    {
        World w;
        w.floor = false;
        Box b;
        b.name = "target";
        b.center_world = Eigen::Vector3d(distance + 0.5, 0.0, 0.5); // near face at x = distance
        b.size = Eigen::Vector3d(1.0, 2.0, 1.0);
        w.boxes.push_back(b);
        return w;
    }

    std::string worldErrorOf(const std::string &yaml)
    {
        try
        {
            parseWorld(yaml, "room.yaml");
        }
        catch (const arcnav::Error &e)
        {
            return e.what();
        }
        ADD_FAILURE() << "no arcnav::Error for:\n" << yaml;
        return "";
    }
} // namespace

TEST(DepthCamera, SeesABoxAtTheDistanceGeometrySays)
{
    const World world = oneBox(2.0);
    DepthCameraParams params;
    params.intrinsics = CameraIntrinsics::d455Downscaled();
    const DepthCamera camera(params);
    // Robot at the origin, camera 0.25 m up looking along +x.
    const Eigen::Isometry3d T_world_optical = cameraMount(0.0, 0.0, 0.25);
    const DepthImage image = camera.render(world, T_world_optical);
    ASSERT_EQ(image.width, 212);
    ASSERT_EQ(image.height, 120);

    // Depth is along the optical axis, so every pixel on the flat face reads 2.0 m.
    EXPECT_NEAR(image.at(106, 60), 2.0, 1e-5);
    EXPECT_NEAR(image.at(60, 70), 2.0, 1e-5);
    // The face spans y in [-1, 1]: its edge is at u = cx + fx * 1 / 2 = 106 + 53.
    EXPECT_NEAR(image.at(158, 60), 2.0, 1e-5);
    EXPECT_EQ(image.at(160, 60), std::numeric_limits<float>::infinity()); // past the edge: nothing (no floor, no walls)
    // The box top is at z = 1: 0.75 m above the camera, i.e. 0.375 rad-ish up; rows above it see nothing.
    const int vTop = static_cast<int>(60 - 106.25 * 0.75 / 2.0);
    EXPECT_NEAR(image.at(106, vTop + 2), 2.0, 1e-5);
    EXPECT_EQ(image.at(106, vTop - 2), std::numeric_limits<float>::infinity());
}

TEST(DepthCamera, NoReturnSaysWhyAsRep117Does)
{
    DepthCameraParams params;
    params.intrinsics = CameraIntrinsics::d455Downscaled();
    const DepthCamera camera(params);
    const Eigen::Isometry3d T_world_optical = cameraMount(0.0, 0.0, 0.25);
    // Closer than the 0.4 m minimum range: -inf; nothing within range: +inf; raw mode: 0 for both.
    EXPECT_EQ(camera.render(oneBox(0.2), T_world_optical).at(106, 60), -std::numeric_limits<float>::infinity());
    EXPECT_EQ(camera.render(oneBox(7.0), T_world_optical).at(106, 60), std::numeric_limits<float>::infinity());
    params.invalidAsZero = true;
    const DepthCamera raw(params);
    EXPECT_EQ(raw.render(oneBox(0.2), T_world_optical).at(106, 60), 0.0f);
    EXPECT_EQ(raw.render(oneBox(7.0), T_world_optical).at(106, 60), 0.0f);
}

TEST(DepthCamera, SeesTheFloorAndHonoursRangeLimitsAndIntrinsics)
{
    World world; // floor only
    DepthCameraParams params;
    params.maxRange = 4.0;
    params.invalidAsZero = true;
    const DepthCamera camera(params);
    const DepthImage image = camera.render(world, cameraMount(0.0, 0.0, 0.25));
    ASSERT_EQ(image.width, 848);
    ASSERT_EQ(image.height, 480);
    // Bottom row: the ray drops (v + 0.5 - cy) / fy per metre of depth, so it meets z = 0 at h * fy / (v + 0.5 - cy).
    const double expected = 0.25 * 425.0 / (479.5 - 240.0);
    EXPECT_NEAR(image.at(424, 479), expected, 1e-4);
    // Above the horizon: no return, written as 0.
    EXPECT_EQ(image.at(424, 100), 0.0f);
    // Near the horizon the floor is beyond max range.
    EXPECT_EQ(image.at(424, 245), 0.0f);
}

TEST(DepthCamera, PitchedCameraLooksDown)
{
    World world;
    const DepthCamera camera(DepthCameraParams{CameraIntrinsics::d455Downscaled(), 0.1, 10.0, 0.0, false});
    const double pitch = 0.3;
    const DepthImage image = camera.render(world, cameraMount(0.0, 0.0, 0.5, pitch));
    // The optical axis meets the floor at range 0.5 / sin(pitch).
    EXPECT_NEAR(image.at(106, 60), 0.5 / std::sin(pitch), 0.04);
}

TEST(World, RaycastHitsRotatedBoxAndCylinderFromOutsideOnly)
{
    World w;
    w.floor = false;
    Box b;
    b.name = "rotated";
    b.center_world = Eigen::Vector3d(5, 0, 0);
    b.size = Eigen::Vector3d(1, 1, 1);
    b.yaw = M_PI / 4;
    w.boxes.push_back(b);
    Cylinder c;
    c.name = "post";
    c.center_world = Eigen::Vector2d(0, 3);
    c.radius = 0.5;
    c.height = 2.0;
    w.cylinders.push_back(c);

    RayHit h = w.raycast(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), 0.0, 100.0);
    EXPECT_EQ(h.object, "rotated");
    EXPECT_NEAR(h.t, 5.0 - std::sqrt(0.5), 1e-9); // a corner points at us
    h = w.raycast(Eigen::Vector3d(0, 0, 1.0), Eigen::Vector3d(0, 1, 0), 0.0, 100.0);
    EXPECT_EQ(h.object, "post");
    EXPECT_NEAR(h.t, 2.5, 1e-9);
    EXPECT_FALSE(w.raycast(Eigen::Vector3d(0, 0, 2.5), Eigen::Vector3d(0, 1, 0), 0.0, 100.0).hit()); // above it
    EXPECT_FALSE(w.raycast(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(-1, 0, 0), 0.0, 100.0).hit());
}

TEST(World, LabTablesAreAboveSensorHeightAndBelowRobotTop)
{
    const World lab = builtinWorld("lab");
    EXPECT_EQ(lab.name, "lab");
    ASSERT_EQ(lab.people.size(), 1u);
    int tables = 0;
    for (const Box &b : lab.boxes)
        if (b.name.find(".top") != std::string::npos)
        {
            ++tables;
            const double top = b.center_world.z() + 0.5 * b.size.z();
            EXPECT_NEAR(top, LabDimensions::TABLE_HEIGHT, 1e-9);
            EXPECT_GT(top, LabDimensions::SENSOR_HEIGHT);
            EXPECT_LT(top, LabDimensions::ROBOT_HEIGHT);
        }
    EXPECT_EQ(tables, 3);

    // Under table_c's top at sensor height only the legs are in the way, but the robot's body hits the top.
    const double x = 5.0, y = 4.0;
    EXPECT_GT(lab.clearance(x, y, LabDimensions::SENSOR_HEIGHT, LabDimensions::SENSOR_HEIGHT), 0.3);
    EXPECT_EQ(lab.clearance(x, y, 0.0, LabDimensions::ROBOT_HEIGHT), 0.0);
    EXPECT_TRUE(lab.collides(x, y, 0.3, 0.0, LabDimensions::ROBOT_HEIGHT));

    // Walls bound the room.
    const auto [lo, hi] = lab.bounds();
    EXPECT_NEAR(lo.x(), -0.1, 1e-9);
    EXPECT_NEAR(hi.y(), 8.1, 1e-9);
    EXPECT_NEAR(lab.clearance(0.5, 4.5, 0.0, 2.0), 0.5, 1e-9); // west wall (the bench ends at y = 3.6)

    const World corridor = builtinWorld("corridor");
    EXPECT_EQ(corridor.name, "corridor");
    EXPECT_NEAR(corridor.clearance(3.0, 1.0, 0.0, 1.0), 1.0, 1e-9);
}

TEST(World, YamlWorldLoadsAndBadFieldsAreNamed)
{
    const std::string path = stacktest::tmpPath("two_things.yaml");
    stacktest::writeFile(path, "name: two\nfloor: false\nobjects:\n"
                               "  - {type: box, center: [1, 2, 0.5], size: [1, 1, 1], yaw: 0.1}\n"
                               "  - {type: cylinder, name: can, center: [3, 3], radius: 0.2, height: 0.4}\n");
    const World w = loadWorld(path);
    EXPECT_EQ(w.name, "two");
    EXPECT_FALSE(w.floor);
    ASSERT_EQ(w.boxes.size(), 1u);
    ASSERT_EQ(w.cylinders.size(), 1u);
    EXPECT_EQ(w.cylinders[0].name, "can");

    std::string m = worldErrorOf("objects:\n  - {type: box, center: [1, 2], size: [1, 1, 1]}\n");
    EXPECT_NE(m.find("room.yaml:2: objects[0].center: expected a list of 3 numbers"), std::string::npos) << m;
    m = worldErrorOf("objects:\n  - {type: cylinder, center: [1, 2], radius: -1, height: 1}\n");
    EXPECT_NE(m.find("objects[0].radius"), std::string::npos) << m;
    EXPECT_NE(m.find("> 0"), std::string::npos) << m;
    m = worldErrorOf("objects:\n  - {type: sphere, center: [1, 2, 3]}\n");
    EXPECT_NE(m.find("objects[0].type"), std::string::npos) << m;
    m = worldErrorOf("objects:\n  - {type: box, center: [1, 2, 3], size: [1, 1, 1], colour: red}\n");
    EXPECT_NE(m.find("objects[0].colour"), std::string::npos) << m;
    m = worldErrorOf("people:\n  - {start: [0, 0], end: [1, 0], stop_at: 2}\n");
    EXPECT_NE(m.find("people[0].stop_at"), std::string::npos) << m;
    m = worldErrorOf("flor: true\n");
    EXPECT_NE(m.find("room.yaml:1: flor: unknown key of a world; expected one of: floor, name, objects, people"),
              std::string::npos)
        << m;
    EXPECT_THROW(builtinWorld("garden"), arcnav::Error);
    EXPECT_THROW(loadWorld("/nonexistent/world.yaml"), arcnav::Error);
}

TEST(DepthCamera, TiledRenderingEqualsOneRayPerPixelAgainstEverything)
{
    const World lab = builtinWorld("lab");
    DepthCameraParams params;
    params.intrinsics = CameraIntrinsics::d455Downscaled();
    const DepthCamera camera(params);
    const Eigen::Isometry3d T_base_optical = cameraMount(0.2, 0.0, LabDimensions::SENSOR_HEIGHT, 0.1);
    // Poses looking at tables, chairs, the crossing person, a wall up close and out of a corner.
    const double poses[][4] = {{2.0, 1.2, 0.0, 0.0},  {5.0, 1.5, 1.57, 3.0}, {6.0, 2.0, 1.2, 8.0},
                               {9.5, 7.5, -2.4, 0.0}, {0.5, 0.5, 0.8, 12.0}, {4.0, 2.2, 3.0, 5.0}};
    int valid = 0;
    for (const auto &p : poses)
    {
        Eigen::Isometry3d T_world_base = Eigen::Isometry3d::Identity();
        T_world_base.translate(Eigen::Vector3d(p[0], p[1], 0.0))
            .rotate(Eigen::AngleAxisd(p[2], Eigen::Vector3d::UnitZ()));
        const Eigen::Isometry3d T_world_optical = T_world_base * T_base_optical;
        const DepthImage image = camera.render(lab, T_world_optical, p[3]);
        for (int v = 0; v < image.height; ++v)
            for (int u = 0; u < image.width; ++u)
            {
                const Eigen::Vector3d d = T_world_optical.linear() * camera.ray_optical(u, v);
                const double t = lab.raycastDistance(T_world_optical.translation(), d, 0.0, params.maxRange, p[3]);
                const bool hit = t >= params.minRange && t <= params.maxRange;
                ASSERT_EQ(hit, std::isfinite(image.at(u, v)))
                    << "pose " << p[0] << "," << p[1] << " pixel " << u << "," << v;
                if (hit)
                {
                    ASSERT_EQ(static_cast<float>(t), image.at(u, v));
                    ++valid;
                }
            }
    }
    EXPECT_GT(valid, 6 * 212 * 120 / 2);
}

namespace
{
    /** Boxes (one turned, one closer than the minimum range), a cylinder and a crossing person on the floor. */
    World boxesCylinderAndPerson()
    {
        World w;
        const auto box = [&](double x, double y, double z, double sx, double sy, double sz, double yaw)
        {
            Box b;
            b.center_world = Eigen::Vector3d(x, y, z);
            b.size = Eigen::Vector3d(sx, sy, sz);
            b.yaw = yaw;
            w.boxes.push_back(b);
        };
        box(3.0, 1.0, 0.5, 1.0, 0.8, 1.0, 0.0);
        box(4.0, -1.2, 0.4, 0.6, 1.5, 0.8, 0.7);
        box(0.35, -0.25, 0.25, 0.1, 0.1, 0.1, 0.0); // 0.3 m ahead: too close
        Cylinder c;
        c.center_world = Eigen::Vector2d(2.5, -0.3);
        c.radius = 0.3;
        c.height = 1.2;
        w.cylinders.push_back(c);
        CrossingPerson p;
        p.start_world = Eigen::Vector2d(3.5, -2.0);
        p.end_world = Eigen::Vector2d(3.5, 2.0);
        w.people.push_back(p);
        return w;
    }

    bool sameBits(const DepthImage &a, const DepthImage &b)
    {
        return a.width == b.width && a.height == b.height && a.metres.size() == b.metres.size() &&
               std::memcmp(a.metres.data(), b.metres.data(), a.metres.size() * sizeof(float)) == 0;
    }
} // namespace

TEST(DepthCamera, ImageIsTheSameForAnyThreadCountAndDependsOnlyOnTheSeed)
{
    const World world = boxesCylinderAndPerson();
    DepthCameraParams params;
    params.noiseCoefficient = 0.01;
    const Eigen::Isometry3d T_world_optical = cameraMount(0.0, 0.0, 0.25, 0.05);
    const double time = 2.0;
    std::vector<DepthImage> images;
    for (const int threads : {1, 2, 3})
    {
        params.threads = threads;
        images.push_back(DepthCamera(params).render(world, T_world_optical, time, 7));
    }
    // Every kind of pixel is there: surfaces, too close (-inf) and nothing in range (+inf).
    int finite = 0, tooClose = 0, nothing = 0;
    for (const float d : images[0].metres)
    {
        finite += std::isfinite(d) ? 1 : 0;
        tooClose += d == -std::numeric_limits<float>::infinity() ? 1 : 0;
        nothing += d == std::numeric_limits<float>::infinity() ? 1 : 0;
    }
    EXPECT_GT(finite, 100000);
    EXPECT_GT(tooClose, 100);
    EXPECT_GT(nothing, 10000);
    EXPECT_TRUE(sameBits(images[0], images[1])) << "2 threads";
    EXPECT_TRUE(sameBits(images[0], images[2])) << "3 threads";

    // The same seed again: the same image; another seed, or no noise: another image.
    params.threads = 0;
    const DepthCamera camera(params);
    EXPECT_TRUE(sameBits(camera.render(world, T_world_optical, time, 7), images[0]));
    EXPECT_FALSE(sameBits(camera.render(world, T_world_optical, time, 8), images[0]));
    params.noiseCoefficient = 0.0;
    EXPECT_FALSE(sameBits(DepthCamera(params).render(world, T_world_optical, time, 7), images[0]));
}

TEST(DepthCamera, NegativeThreadCountIsRefusedNamingTheField)
{
    DepthCameraParams params;
    params.threads = -1;
    try
    {
        DepthCamera camera(params);
        ADD_FAILURE() << "no arcnav::Error for threads = -1";
    }
    catch (const arcnav::Error &e)
    {
        EXPECT_EQ(e.field(), "threads");
        EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
    }
}

namespace
{
    /** A world file next to cube.stl holding the cube as a mesh, placed by \a placement (YAML keys). */
    World cubeMeshWorld(const std::string &placement)
    {
        std::filesystem::create_directories(stacktest::tmpPath("mesh"));
        arcnavtest::writeUnitCubeStl(stacktest::tmpPath("mesh/cube.stl"));
        const std::string world = stacktest::tmpPath("mesh/world.yaml");
        stacktest::writeFile(world, "floor: false\nobjects:\n  - {type: mesh, name: crate, file: cube.stl, " +
                                        placement + "}\n");
        return loadWorld(world);
    }
} // namespace

TEST(MeshObjects, ACubeMeshLooksAndCollidesLikeTheSameBox)
{
    // The unit cube scaled by 0.8, turned by 0.5 rad and moved: the box of the same size, yaw and place.
    const World mesh = cubeMeshWorld("position: [2.0, -0.3, 0.1], yaw: 0.5, scale: 0.8");
    ASSERT_EQ(mesh.meshes.size(), 1u);
    EXPECT_EQ(mesh.meshes[0].surface.triangles.size(), 12u);
    World box;
    box.floor = false;
    Box b;
    b.size = Eigen::Vector3d::Constant(0.8);
    b.yaw = 0.5;
    const Eigen::Vector2d half(0.4 * std::cos(0.5) - 0.4 * std::sin(0.5), 0.4 * std::sin(0.5) + 0.4 * std::cos(0.5));
    b.center_world = Eigen::Vector3d(2.0 + half.x(), -0.3 + half.y(), 0.5);
    box.boxes.push_back(b);

    // The depth camera: the same image, pixel for pixel.
    DepthCameraParams params;
    params.intrinsics = CameraIntrinsics::d455Downscaled();
    const DepthCamera camera(params);
    const Eigen::Isometry3d T = cameraMount(0.0, 0.1, 0.5);
    const DepthImage a = camera.render(mesh, T), c = camera.render(box, T);
    int seen = 0;
    for (int v = 0; v < a.height; ++v)
        for (int u = 0; u < a.width; ++u)
        {
            const float x = a.at(u, v), y = c.at(u, v);
            if (std::isfinite(y))
            {
                ++seen;
                ASSERT_NEAR(x, y, 1e-5) << u << "," << v;
            }
            else
                ASSERT_EQ(x, y) << u << "," << v;
        }
    EXPECT_GT(seen, 1000);
    EXPECT_EQ(mesh.raycast({0.0, 0.1, 0.5}, {1.0, 0.0, 0.0}, 0.0, 10.0).object, "crate");

    // Clearance and collisions over a grid of places and height bands, inside the solid included.
    for (double x = 1.0; x <= 4.0; x += 0.17)
        for (double y = -1.5; y <= 1.5; y += 0.17)
            for (const auto &band : {std::pair<double, double>{0.0, 1.0}, {0.5, 0.6}, {0.85, 2.0}, {0.95, 2.0}})
            {
                const double expected = box.clearance(x, y, band.first, band.second);
                if (std::isinf(expected))
                {
                    ASSERT_TRUE(std::isinf(mesh.clearance(x, y, band.first, band.second)));
                    continue;
                }
                ASSERT_NEAR(mesh.clearance(x, y, band.first, band.second), expected, 1e-9)
                    << x << "," << y << " band " << band.first << "-" << band.second;
            }
    EXPECT_EQ(mesh.clearance(2.3, 0.2, 0.2, 0.3), 0.0); // inside, no surface in the band above the point
    EXPECT_TRUE(std::isinf(mesh.clearance(2.3, 0.2, 1.0, 2.0)));
    const auto [lo, hi] = mesh.bounds();
    const auto [blo, bhi] = box.bounds();
    EXPECT_LT((lo - blo).norm() + (hi - bhi).norm(), 1e-9) << lo.transpose() << " / " << blo.transpose();
}

TEST(MeshObjects, BadMeshEntriesNameTheFieldAndTheFile)
{
    std::filesystem::create_directories(stacktest::tmpPath("mesh"));
    stacktest::writeFile(stacktest::tmpPath("mesh/not_a_mesh.stl"), "this is not a mesh\n");
    const std::string cases[][2] = {
        {"objects:\n  - {type: mesh, file: no_such.stl}\n", "objects[0].file"},
        {"objects:\n  - {type: mesh}\n", "objects[0].file"},
        {"objects:\n  - {type: mesh, file: not_a_mesh.stl}\n", "objects[0].file"},
        {"objects:\n  - {type: mesh, file: cube.stl, scale: 0}\n", "objects[0].scale"},
        {"objects:\n  - {type: mesh, file: cube.stl, size: 1}\n", "objects[0].size"},
    };
    arcnavtest::writeUnitCubeStl(stacktest::tmpPath("mesh/cube.stl"));
    for (const auto &c : cases)
    {
        const std::string path = stacktest::tmpPath("mesh/bad.yaml");
        stacktest::writeFile(path, c[0]);
        try
        {
            loadWorld(path);
            ADD_FAILURE() << "no error for " << c[0];
        }
        catch (const arcnav::Error &e)
        {
            const std::string what = e.what();
            EXPECT_NE(what.find(path), std::string::npos) << what;
            EXPECT_NE(what.find(c[1]), std::string::npos) << what;
        }
    }
}
