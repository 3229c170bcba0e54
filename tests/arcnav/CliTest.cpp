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

// The arcnav command line: every subcommand validates its arguments and exits non-zero naming the bad input.

#ifdef ARCNAV_CLI

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "TestWorlds.h"
#include "arcnav/mapping/MapIO.h"

namespace
{
    struct Result
    {
        int code;
        std::string output;
    };

    Result run(const std::string &arguments)
    {
        const std::string command = std::string(ARCNAV_CLI) + " " + arguments + " 2>&1";
        FILE *pipe = popen(command.c_str(), "r");
        if (pipe == nullptr)
            return {-1, "popen failed"};
        std::string out;
        std::array<char, 4096> buffer;
        std::size_t n;
        while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
            out.append(buffer.data(), n);
        const int status = pclose(pipe);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
    }

    void expectFailureNaming(const std::string &arguments, const std::string &named)
    {
        const Result r = run(arguments);
        EXPECT_NE(r.code, 0) << arguments << "\n" << r.output;
        EXPECT_NE(r.code, -1) << "crashed: " << arguments << "\n" << r.output;
        EXPECT_NE(r.output.find(named), std::string::npos) << "'" << named << "' not named by: " << arguments << "\n"
                                                           << r.output;
    }

    const std::string geb = arcnav_test::dataFile("geb079.bt");
} // namespace

TEST(Cli, EverySubcommandHasHelp)
{
    for (const std::string sub : {"map", "slice", "plan", "info"})
    {
        const Result r = run(sub + " --help");
        EXPECT_EQ(r.code, 0) << sub;
        EXPECT_NE(r.output.find("Usage"), std::string::npos) << r.output;
    }
    EXPECT_NE(run("").code, 0);
    expectFailureNaming("fly", "fly");
}

TEST(Cli, BadArgumentsAreNamed)
{
    expectFailureNaming("info /nonexistent/map.bt", "/nonexistent/map.bt");
    expectFailureNaming("info " + arcnav_test::dataFile("scan.dat.bz2"), ".bt or .ot");
    expectFailureNaming("map -o out.bt", "--depth");
    expectFailureNaming("map -o out.bt --graph " + geb, geb);
    expectFailureNaming("map -o out.bt --resolution -1 --graph " + arcnav_test::dataFile("spherical_scan.graph"),
                        "--resolution");
    expectFailureNaming("map -o out.bt --cloud " + geb + " --cloud-pose '1 2'", "--cloud-pose");
    expectFailureNaming("slice --map " + geb + " -o x.yaml --band-min 1 --band-max 0.5", "band");
    expectFailureNaming("slice --map " + geb + " -o x.yaml --band-min abc --band-max 0.5", "--band-min");
    expectFailureNaming("plan --map " + geb + " --start '0 0 1' --goal '1 0 1' --space se4", "--space");
    expectFailureNaming("plan --map " + geb + " --start '0 0 1' --goal '1 0 1' --space r3 --planner Foo", "--planner");
    expectFailureNaming("plan --map " + geb + " --start '0 0' --goal '1 0 1' --space r3", "--start");
    expectFailureNaming("plan --map " + geb + " --start '-4 -1 1' --goal '99 0 1' --space r3", "--goal");
    expectFailureNaming("plan --map " + geb + " --start '-4 -1 1' --goal '6.5 -1 1' --space r3 --body box:1,2",
                        "--body");
    expectFailureNaming("plan --map " + geb + " --start '-4 -1 1' --goal '6.5 -1 1' --space r3 --engine quick",
                        "--engine");
}

TEST(Cli, InfoSliceMapAndPlanWork)
{
    Result r = run("info " + geb);
    ASSERT_EQ(r.code, 0) << r.output;
    EXPECT_NE(r.output.find("resolution:     0.080 m"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("428144 leaves"), std::string::npos) << r.output;

    const std::string yaml = arcnav_test::tempFile("slice.yaml");
    r = run("slice --map " + geb + " -o " + yaml + " --band-min 0.3 --band-max 0.5 --robot-min 0.1 --robot-max 1.8");
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string stem = yaml.substr(0, yaml.size() - 5);
    for (const auto &f : {yaml, stem + ".pgm", stem + ".png", stem + "_missed.csv"})
    {
        EXPECT_TRUE(std::ifstream(f).good()) << f;
        std::remove(f.c_str());
    }

    const std::string bt = arcnav_test::tempFile("scan.bt");
    r = run("map -o " + bt + " -r 0.1 --graph " + arcnav_test::dataFile("spherical_scan.graph"));
    ASSERT_EQ(r.code, 0) << r.output;
    r = run("info " + bt);
    EXPECT_EQ(r.code, 0) << r.output;
    std::remove(bt.c_str());

    const std::string csv = arcnav_test::tempFile("path.csv");
    r = run("plan --map " + geb +
            " --space r3 --body sphere:0.15 --start '-4 -1 1' --goal '6.5 -1 1' -t 2 "
            "--planner RRTConnect --seed 1 -o " +
            csv);
    ASSERT_EQ(r.code, 0) << r.output;
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "x,y,z");
    std::remove(csv.c_str());
    std::remove((csv.substr(0, csv.size() - 4) + ".png").c_str());
}

TEST(Cli, NoSolutionExitsWithCodeThreeAndSaysSo)
{
    // A room cut in two by a wall: no path from one half to the other.
    auto tree = std::make_shared<octomap::OcTree>(0.1);
    arcnav_test::fill(*tree, {-2, -2, 0}, {2, 2, 2}, false);
    arcnav_test::fill(*tree, {-0.1, -2, 0}, {0.1, 2, 2}, true);
    tree->updateInnerOccupancy();
    const std::string map = arcnav_test::tempFile("walled.bt"), csv = arcnav_test::tempFile("none.csv");
    arcnav::saveMap(*tree, map);
    const Result r = run("plan --map " + map +
                         " --space r3 --body sphere:0.1 --start '-1 0 1' --goal '1 0 1' -t 0.5 "
                         "--planner RRTConnect -o " +
                         csv);
    std::remove(map.c_str());
    EXPECT_EQ(r.code, 3) << r.output;
    EXPECT_NE(r.output.find("no solution"), std::string::npos) << r.output;
    EXPECT_FALSE(std::ifstream(csv).good());
}

TEST(Cli, PlanUsesTheDefaultPlannerAndWritesCsvAndPng)
{
    const std::string csv = arcnav_test::tempFile("path.csv"), png = arcnav_test::tempFile("top.png");
    const Result r = run("plan --map " + geb +
                         " --start '-4 -1 1 0 0 0 1' --goal '6.5 -1 1 0 0 0 1' -t 10 --first "
                         "--seed 3 -o " +
                         csv + " --png " + png);
    ASSERT_EQ(r.code, 0) << r.output;
#ifdef ARCNAV_HAVE_BITSTAR2
    EXPECT_NE(r.output.find("BITstar2"), std::string::npos) << r.output;
#else
    EXPECT_NE(r.output.find("RRTConnect"), std::string::npos) << r.output;
#endif
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line, "x,y,z,qx,qy,qz,qw");
    int states = 0;
    while (std::getline(in, line))
        ++states;
    EXPECT_GE(states, 2);
    std::ifstream p(png, std::ios::binary);
    char sig[4] = {0};
    p.read(sig, 4);
    EXPECT_EQ(std::string(sig + 1, 3), "PNG");
    std::remove(csv.c_str());
    std::remove(png.c_str());
}

#endif
