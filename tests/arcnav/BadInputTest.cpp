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

// Missing, truncated and wrong-format files, and nonsense arguments, give an arcnav::Error that names the input.

#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "arcnav/common/Error.h"
#include "arcnav/common/Image.h"
#include "arcnav/common/Mesh.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Mapper.h"
#include "arcnav/mapping/PointCloudIO.h"
#include "arcnav/mapping/Slice.h"
#include "arcnav/world/StateSpaces.h"

using namespace arcnav;

namespace
{
    std::string readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream os;
        os << in.rdbuf();
        return os.str();
    }

    void writeBytes(const std::string &path, const std::string &bytes)
    {
        std::ofstream(path, std::ios::binary) << bytes;
    }

    // Runs f, expects an arcnav::Error whose message contains every one of the words.
    template <typename F>
    void expectError(F f, std::initializer_list<std::string> words)
    {
        try
        {
            f();
            ADD_FAILURE() << "no error thrown";
        }
        catch (const Error &e)
        {
            for (const auto &w : words)
                EXPECT_NE(std::string(e.what()).find(w), std::string::npos) << "'" << w << "' not in: " << e.what();
        }
    }

    // A scratch file removed at the end of the scope.
    struct Scratch
    {
        explicit Scratch(const std::string &name) : path(arcnav_test::tempFile(name))
        {
        }
        ~Scratch()
        {
            std::remove(path.c_str());
        }
        std::string path;
    };
} // namespace

TEST(BadInput, MissingFilesNameTheFile)
{
    expectError([] { loadMap("/nonexistent/map.bt"); }, {"/nonexistent/map.bt", "cannot open"});
    expectError([] { loadPointCloud("/nonexistent/cloud.ply"); }, {"/nonexistent/cloud.ply", "cannot open"});
    expectError([] { readScanGraph("/nonexistent/scans.graph"); }, {"/nonexistent/scans.graph"});
    expectError([] { readDepthImage("/nonexistent/depth.png"); }, {"/nonexistent/depth.png"});
    expectError([] { Body::meshFromFile("/nonexistent/robot.stl"); }, {"/nonexistent/robot.stl"});
}

TEST(BadInput, TruncatedMapsAreRejectedNotParsed)
{
    const std::string geb = readBytes(arcnav_test::dataFile("geb079.bt"));
    ASSERT_GT(geb.size(), 100000u);
    Scratch bt("truncated.bt");
    for (const std::size_t keep : {std::size_t(20), std::size_t(150), geb.size() / 2, geb.size() - 1})
    {
        writeBytes(bt.path, geb.substr(0, keep));
        expectError([&] { loadMap(bt.path); }, {bt.path});
    }
    // The same for .ot.
    Scratch ot("map.ot");
    saveMap(*arcnav_test::boxWorld(), ot.path);
    const std::string full = readBytes(ot.path);
    writeBytes(ot.path, full.substr(0, full.size() - 3));
    expectError([&] { loadMap(ot.path); }, {ot.path, "truncated"});
}

TEST(BadInput, WrongFormatsAreNamed)
{
    Scratch text("notamap.bt");
    writeBytes(text.path, "hello world\n");
    expectError([&] { loadMap(text.path); }, {text.path, "first line", "# Octomap OcTree binary file"});
    expectError([] { loadMap("map.png"); }, {"map.png", ".bt or .ot"});

    // A .bt where a .ot is expected (and vice versa) is named as such.
    Scratch swapped("swapped.ot");
    writeBytes(swapped.path, readBytes(arcnav_test::dataFile("geb079.bt")));
    expectError([&] { loadMap(swapped.path); }, {swapped.path, "# Octomap OcTree file"});

    // A map given as a scan graph.
    Scratch graph("notagraph.graph");
    writeBytes(graph.path, readBytes(arcnav_test::dataFile("geb079.bt")));
    expectError([&] { readScanGraph(graph.path); }, {graph.path});
    const std::string g = readBytes(arcnav_test::dataFile("spherical_scan.graph"));
    writeBytes(graph.path, g.substr(0, g.size() / 2));
    expectError([&] { readScanGraph(graph.path); }, {graph.path, "truncated"});

    // Depth images: not a PNG, an 8-bit PNG.
    Scratch png("depth.png");
    writeBytes(png.path, "GIF89a....");
    expectError([&] { readDepthImage(png.path); }, {png.path, "PNG"});
    RgbImage rgb(4, 4);
    writePng(png.path, rgb);
    expectError([&] { readDepthImage(png.path); }, {png.path, "16-bit"});
    Gray16Image depth;
    depth.width = 64;
    depth.height = 64;
    depth.pixels.assign(64 * 64, 1000);
    writePng(png.path, depth);
    const std::string pngBytes = readBytes(png.path);
    writeBytes(png.path, pngBytes.substr(0, pngBytes.size() / 2));
    expectError([&] { readDepthImage(png.path); }, {png.path});

    // A mesh file that is not a mesh.
    Scratch mesh("robot.stl");
    writeBytes(mesh.path, "this is not a mesh");
    expectError([&] { Body::meshFromFile(mesh.path); }, {mesh.path});
}

TEST(BadInput, MalformedPointCloudsNameTheLineOrField)
{
    Scratch xyz("cloud.xyz");
    writeBytes(xyz.path, "1 2 3\n4 5\n");
    expectError([&] { loadPointCloud(xyz.path); }, {xyz.path, "line 2", "x y z"});
    writeBytes(xyz.path, "1 2 3\n4 five 6\n");
    expectError([&] { loadPointCloud(xyz.path); }, {xyz.path, "line 2"});

    Scratch ply("cloud.ply");
    savePointCloud(ply.path, {{1, 2, 3}, {4, 5, 6}, {7, 8, 9}});
    const std::string bytes = readBytes(ply.path);
    writeBytes(ply.path, bytes.substr(0, bytes.size() - 5));
    expectError([&] { loadPointCloud(ply.path); }, {ply.path, "truncated"});
    writeBytes(ply.path,
               "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n");
    expectError([&] { loadPointCloud(ply.path); }, {ply.path, "x, y and z"});

    Scratch pcd("cloud.pcd");
    writeBytes(pcd.path, "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nPOINTS 1\nDATA ascii\n1 2\n");
    expectError([&] { loadPointCloud(pcd.path); }, {pcd.path, "x, y and z"});
    writeBytes(pcd.path,
               "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nPOINTS 1\nDATA binary_compressed\n");
    expectError([&] { loadPointCloud(pcd.path); }, {pcd.path, "DATA"});

    Scratch bz("cloud.xyz.bz2");
    const std::string scan = readBytes(arcnav_test::dataFile("scan.dat.bz2"));
    writeBytes(bz.path, scan.substr(0, scan.size() / 3));
    expectError([&] { loadPointCloud(bz.path); }, {bz.path, "truncated"});
    Scratch gz("cloud.xyz.gz");
    writeBytes(gz.path, "not gzip at all");
    expectError([&] { loadPointCloud(gz.path); }, {gz.path, "gzip"});
}

TEST(BadInput, NonsenseArgumentsAreRejected)
{
    SensorModel model;
    model.probHit = 0.3;
    expectError([&] { model.validate(); }, {"probHit"});
    model = SensorModel();
    model.resolution = -1;
    expectError([&] { makeMap(model); }, {"resolution"});

    SliceOptions slice;
    slice.bandMin = 1.0;
    slice.bandMax = 0.5;
    expectError([&] { makeSlice(*arcnav_test::boxWorld(), slice); }, {"band"});
    slice.bandMin = 10.0;
    slice.bandMax = 11.0;
    expectError([&] { makeSlice(*arcnav_test::boxWorld(), slice); }, {"band", "z range"});

    expectError([] { parseSpaceKind("se7", "--space"); }, {"--space", "r3, se2 or se3"});
    expectError([] { parseEngineKind("quick", "--engine"); }, {"--engine", "exact or fast"});
    expectError([] { Body::parse("sphere:0", "--body"); }, {"--body", "radius"});
    // Mesh files other than STL, OBJ, PLY and DAE never reach assimp (its OFF importer crashed on a fuzzed file).
    {
        const std::string off = arcnav_test::tempFile("tri.off");
        std::ofstream(off) << "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
        expectError([&] { loadTriangleMesh(off, MeshImport::AsStored); }, {"tri.off", ".stl, .obj, .ply or .dae"});
        expectError([&] { Body::parse("mesh:" + off, "--body"); }, {"tri.off", ".dae"});
        std::remove(off.c_str());
    }
    // A needle-thin box would need more covering spheres than memory holds.
    expectError([] { Body::parse("box:8.5,0.03,6666666666661.1", "--body"); }, {"--body", "box size", "spheres"});
    EXPECT_NO_THROW(Body::parse("box:1,0.1,0.1", "--body"));

    WorldOptions options;
    options.height = 5.0; // above the 2 m room
    expectError([&] { makeWorld(*arcnav_test::boxWorld(), Body::point(), SpaceKind::SE2, options); }, {"height"});
    options = WorldOptions();
    options.margin = -0.1;
    expectError([&] { makeWorld(*arcnav_test::boxWorld(), Body::point(), SpaceKind::R3, options); }, {"margin"});

    octomap::OcTree empty(0.1);
    expectError([&] { CollisionMap(empty, UnknownPolicy::Occupied); }, {"map"});

    DepthImage image;
    image.width = image.height = 1;
    image.metres = {1.0f};
    expectError([&] { depthToPoints(image, Intrinsics{0, 0, 0, 0}); }, {"intrinsics"});
}
