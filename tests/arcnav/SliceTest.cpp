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

// The 2D slice: map_server output and the report of what the slice misses.

#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "arcnav/mapping/Slice.h"

using namespace arcnav;

namespace
{
    Slice tableSlice()
    {
        SliceOptions options;
        options.bandMin = 0.2; // a 2D laser between 0.2 and 0.4 m sees the legs, not the top
        options.bandMax = 0.4;
        options.robotMin = 0.15; // the robot is 0.15 .. 1.0 m tall (above the floor)
        options.robotMax = 1.0;
        return makeSlice(*arcnav_test::tableWorld(), options);
    }
} // namespace

TEST(Slice, TableTopAboveTheBandIsReportedAsMissed)
{
    const Slice slice = tableSlice();
    EXPECT_DOUBLE_EQ(slice.resolution, 0.1);
    EXPECT_EQ(slice.width, 40);
    EXPECT_EQ(slice.height, 40);
    int cx, cy;
    // A leg is in the band: occupied.
    ASSERT_TRUE(slice.cellOf(0.55, 0.55, cx, cy));
    EXPECT_EQ(slice.at(cx, cy), 100);
    // Under the table top, between the legs: free in the slice ...
    ASSERT_TRUE(slice.cellOf(1.0, 1.0, cx, cy));
    EXPECT_EQ(slice.at(cx, cy), 0);
    // ... and the top (1 x 1 m, 0.7 .. 0.8 m) is what the slice misses: 100 columns minus the 4 legs.
    EXPECT_EQ(slice.missed.size(), 96u);
    EXPECT_EQ(slice.missedColumns(), 96u);
    for (const auto &m : slice.missed)
    {
        EXPECT_NEAR(m.centre.z(), 0.75, 1e-6);
        EXPECT_GE(m.centre.x(), 0.5);
        EXPECT_LE(m.centre.x(), 1.5);
    }
    // The open room is free, the floor below the band is not reported (below the robot's height).
    ASSERT_TRUE(slice.cellOf(-1.5, -1.5, cx, cy));
    EXPECT_EQ(slice.at(cx, cy), 0);
}

TEST(Slice, MapServerFilesAndPicture)
{
    const Slice slice = tableSlice();
    const std::string yaml = arcnav_test::tempFile("map.yaml");
    const std::string pgm = writeMapServer(slice, yaml);
    EXPECT_EQ(pgm, yaml.substr(0, yaml.size() - 5) + ".pgm");

    std::ifstream y(yaml);
    std::stringstream ys;
    ys << y.rdbuf();
    const std::string text = ys.str();
    EXPECT_NE(text.find("image: " + pgm), std::string::npos) << text;
    EXPECT_NE(text.find("resolution: 0.1"), std::string::npos) << text;
    EXPECT_NE(text.find("origin: [-2, -2, 0.0]"), std::string::npos) << text;
    EXPECT_NE(text.find("occupied_thresh: 0.65"), std::string::npos);
    EXPECT_NE(text.find("free_thresh: 0.196"), std::string::npos);
    EXPECT_NE(text.find("negate: 0"), std::string::npos);

    std::ifstream p(pgm, std::ios::binary);
    std::string magic, comment;
    int w = 0, h = 0, maxval = 0;
    p >> magic;
    p.get();
    std::getline(p, comment);
    p >> w >> h >> maxval;
    p.get();
    ASSERT_EQ(magic, "P5");
    ASSERT_EQ(w, 40);
    ASSERT_EQ(h, 40);
    ASSERT_EQ(maxval, 255);
    std::string pixels((std::istreambuf_iterator<char>(p)), std::istreambuf_iterator<char>());
    ASSERT_EQ(pixels.size(), 1600u);
    // Image row 0 is the top (largest y). The leg cell (0.55, 0.55): column 25, row 25 from the bottom.
    auto pixel = [&](int col, int rowFromBottom) { return (unsigned char)pixels[(39 - rowFromBottom) * 40 + col]; };
    EXPECT_EQ(pixel(25, 25), 0);
    EXPECT_EQ(pixel(30, 30), 254);

    const RgbImage picture = renderSlice(slice, 2);
    EXPECT_EQ(picture.width(), 80);
    const auto &d = picture.data();
    const std::size_t i = ((std::size_t(39 - 30) * 2) * 80 + 30 * 2) * 3; // the table-top cell (1.05, 1.05)
    EXPECT_EQ(d[i], 230);
    EXPECT_EQ(d[i + 1], 30);
    const std::string png = arcnav_test::tempFile("slice.png");
    writePng(png, picture);
    std::ifstream in(png, std::ios::binary);
    char sig[8] = {0};
    in.read(sig, 8);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG");

    const std::string csv = arcnav_test::tempFile("missed.csv");
    writeMissedReport(slice, csv);
    std::ifstream c(csv);
    std::string line;
    int lines = 0;
    while (std::getline(c, line))
        ++lines;
    EXPECT_EQ(lines, 97);
    for (const auto &f : {yaml, pgm, png, csv})
        std::remove(f.c_str());
}
