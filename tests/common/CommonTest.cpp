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

// The common layer: one error shape, the YAML field reader's checks and messages, the progress bar's output,
// the numeric table and TUM round trip, path lengths.

#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "arcnav/common/Error.h"
#include "arcnav/common/Isolated.h"
#include "arcnav/common/Mesh.h"
#include "arcnav/common/Path.h"
#include "arcnav/common/Progress.h"
#include "arcnav/common/Statistics.h"
#include "arcnav/common/Strings.h"
#include "arcnav/common/Table.h"
#include "arcnav/common/Tum.h"
#include "arcnav/common/Yaml.h"
#include "UnitCubeStl.h"

using namespace arcnav;

namespace
{
    /** The message of the Error \e f throws ("" when it throws none). */
    template <class F>
    std::string errorOf(F f)
    {
        try
        {
            f();
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return "";
    }

    std::string tmpFile(const std::string &name, const std::string &text)
    {
        const std::string path = "/tmp/arcnav_common_test_" + std::to_string(getpid()) + "_" + name;
        std::ofstream(path) << text;
        return path;
    }
} // namespace

TEST(Error, NamesInputFieldExpectationAndWhatWasFound)
{
    const Error e(atLine("room.yaml", 12), "objects[3].size", "expected a list of 3 numbers", "a list of 2");
    EXPECT_STREQ(e.what(), "room.yaml:12: objects[3].size: expected a list of 3 numbers, got a list of 2");
    EXPECT_EQ(e.input(), "room.yaml:12");
    EXPECT_EQ(e.field(), "objects[3].size");
    EXPECT_STREQ(Error("--time", "", "expected a positive number").what(), "--time: expected a positive number");
    EXPECT_EQ(atLine("f", 0), "f");
}

TEST(Strings, CsvFieldQuotesOnlyWhatNeedsItAndDoublesQuotes)
{
    EXPECT_EQ(arcnav::csvField("BITstar2"), "BITstar2");
    EXPECT_EQ(arcnav::csvField("BITstar2:a=1,b=2"), "\"BITstar2:a=1,b=2\"");
    EXPECT_EQ(arcnav::csvField("say \"hi\""), "\"say \"\"hi\"\"\"");
    EXPECT_EQ(arcnav::csvField("two\nlines"), "\"two\nlines\"");
    EXPECT_EQ(arcnav::csvField("", true), "\"\"");
}

TEST(Statistics, MedianOfOddEvenInfiniteAndNoValues)
{
    EXPECT_EQ(arcnav::median({3.0, 1.0, 2.0}), 2.0);
    EXPECT_EQ(arcnav::median({4.0, 1.0, 3.0, 2.0}), 2.5);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_EQ(arcnav::median({1.0, inf, inf}), inf);
    EXPECT_EQ(arcnav::median({1.0, 2.0, inf, inf}), inf);
    EXPECT_TRUE(std::isnan(arcnav::median({})));
}

TEST(YamlFields, ReadsValuesAndNamesFileLineAndPathOfEveryProblem)
{
    const YAML::Node root = parseYaml("a: 1.5\nb: [1, 2, 3]\nc: true\nd: text\nn: 7\n", "x.yaml");
    YamlFields f(root, "x.yaml", "top");
    EXPECT_DOUBLE_EQ(f.number("a", 0.0, Range::above(0.0)), 1.5);
    EXPECT_EQ(f.numbers("b", 3, true), (std::vector<double>{1, 2, 3}));
    EXPECT_TRUE(f.boolean("c", false));
    EXPECT_EQ(f.string("d", ""), "text");
    EXPECT_EQ(f.integer("n", 0, 0, 10), 7);
    EXPECT_DOUBLE_EQ(f.number("absent", 4.0), 4.0);
    EXPECT_NO_THROW(f.rejectUnread("of a test"));

    YamlFields g(root, "x.yaml", "top");
    EXPECT_EQ(errorOf([&] { g.number("a", 0.0, Range::closed(2.0, 3.0)); }),
              "x.yaml:1: top.a: expected a number in [2, 3], got '1.5'");
    EXPECT_EQ(errorOf([&] { g.numbers("b", 2, true); }),
              "x.yaml:2: top.b: expected a list of 2 numbers, got a list of 3");
    EXPECT_EQ(errorOf([&] { g.boolean("d", false); }), "x.yaml:4: top.d: expected true or false, got 'text'");
    EXPECT_EQ(errorOf([&] { g.integer("n", 0, 0, 5); }), "x.yaml:5: top.n: expected an integer in [0, 5], got '7'");
    EXPECT_NE(errorOf([&] { g.requiredNumber("missing"); }).find("top.missing: missing field; expected a number"),
              std::string::npos);
    EXPECT_EQ(errorOf(
                  [&] {
                      g.choice("d", {"one", "two"}, "one");
                  }),
              "x.yaml:4: top.d: expected one of: one, two, got 'text'");
    YamlFields h(root, "x.yaml");
    h.number("a", 0.0);
    EXPECT_EQ(errorOf([&] { h.rejectUnread("of a test"); }), "x.yaml:2: b: unknown key of a test; expected one of: a");
}

TEST(YamlFields, RangesNanInfinityAndSyntax)
{
    EXPECT_TRUE(Range::any().contains(INFINITY));
    EXPECT_FALSE(Range::finite().contains(INFINITY));
    EXPECT_FALSE(Range::any().contains(NAN));
    EXPECT_FALSE(Range::above(0.0).contains(0.0));
    EXPECT_TRUE(Range::atLeast(0.0).contains(0.0));
    EXPECT_EQ(Range::openClosed(0.0, 1.0).text(), "a number in (0, 1]");
    const YAML::Node root = parseYaml("a: inf\nb: .nan\n", "y.yaml");
    YamlFields f(root, "y.yaml");
    EXPECT_TRUE(std::isinf(f.number("a", 0.0)));
    EXPECT_NE(errorOf([&] { f.number("b", 0.0); }).find("y.yaml:2: b: expected a number"), std::string::npos);
    EXPECT_NE(errorOf([] { parseYaml("a: [1, 2\n", "z.yaml"); }).find("z.yaml:2: expected valid YAML"),
              std::string::npos);
    EXPECT_NE(errorOf([] { YamlFields(parseYaml("[1, 2]", "l.yaml"), "l.yaml", "", "a map of settings"); })
                  .find("l.yaml:1: expected a map of settings, got a list of 2"),
              std::string::npos);
    EXPECT_NE(errorOf([] { loadYamlFile("/nonexistent/a.yaml"); }).find("/nonexistent/a.yaml: cannot open"),
              std::string::npos);
}

TEST(ProgressBar, IntoAFileALinePerLabelAndTenPercentStep)
{
    std::ostringstream out;
    ProgressBar bar(out, false);
    for (int i = 0; i <= 100; ++i)
        bar.show("mapping", i / 100.0);
    bar.show("planning", 0.5, "run 1/2");
    bar.endLine();
    std::istringstream lines(out.str());
    std::string line;
    int count = 0;
    while (std::getline(lines, line))
        ++count;
    EXPECT_EQ(count, 12); // mapping 0 %, 10 %, ..., 100 %, then planning
    EXPECT_NE(out.str().find("mapping [###############               ] 50%\n"), std::string::npos) << out.str();
    EXPECT_NE(out.str().find("planning [###############               ] 50% run 1/2\n"), std::string::npos);
    EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

TEST(ProgressBar, OnATerminalRedrawsInPlaceOnlyWhenItChanges)
{
    std::ostringstream out;
    ProgressBar bar(out, true);
    bar.show("a", 0.5);
    bar.show("a", 0.501); // the same percentage: nothing drawn
    bar.callback()("a", 1.0);
    EXPECT_EQ(out.str(),
              "\r\033[Ka [###############               ] 50%\r\033[Ka [##############################] 100%\n");
}

TEST(NumericTable, TumRoundTripAndErrorsNameLineAndColumn)
{
    std::vector<StampedPose> poses(2);
    poses[1].t = 0.5;
    poses[1].p_world_base = Eigen::Vector3d(1, 2, 3);
    poses[1].q_world_base = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
    const std::string path = tmpFile("a.tum", "");
    writeTum(path, poses);
    const auto back = readTum(path);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[1].p_world_base, poses[1].p_world_base);
    EXPECT_NEAR(back[1].q_world_base.angularDistance(poses[1].q_world_base), 0.0, 1e-9);

    const std::string bad = tmpFile("bad.tum", "# t x y z qx qy qz qw\n0 0 0 0 0 0 0 1\n\n1 0 0 x 0 0 0 1\n");
    EXPECT_EQ(errorOf([&] { readTum(bad); }), bad + ":4: z: expected a finite number, got 'x'");
    const std::string back2 = tmpFile("back.tum", "1 0 0 0 0 0 0 1\n0.5 0 0 0 0 0 0 1\n");
    EXPECT_NE(errorOf([&] { readTum(back2); }).find(back2 + ":2: t: expected time stamps that do not decrease"),
              std::string::npos);
    const std::string norm = tmpFile("norm.tum", "0 0 0 0 0 0 0 2\n");
    EXPECT_EQ(errorOf([&] { readTum(norm); }), norm + ":1: qx qy qz qw: expected a unit quaternion, got norm 2.000000");
    const std::string csv = tmpFile("h.csv", "a,b\n1,2\n");
    EXPECT_EQ(NumericTable(csv, {"a", "b"}, ',', true).rows(), (std::vector<std::vector<double>>{{1, 2}}));
    EXPECT_NE(errorOf(
                  [&] {
                      NumericTable(csv, {"a", "c"}, ',', true);
                  })
                  .find(csv + ":1: <header>: expected the header 'a,c'"),
              std::string::npos);
    for (const auto &p : {path, bad, back2, norm, csv})
        std::remove(p.c_str());
}

TEST(Path, OneLengthForEveryPathType)
{
    const Polyline2 p2{{0, 0}, {3, 4}, {3, 5}};
    const Polyline3 p3{{0, 0, 0}, {1, 2, 2}};
    Path2 poses(2);
    poses[1].x = 6;
    poses[1].y = 8;
    EXPECT_DOUBLE_EQ(pathLength(p2), 6.0);
    EXPECT_DOUBLE_EQ(pathLength(p3), 3.0);
    EXPECT_DOUBLE_EQ(pathLength(poses), 10.0);
    EXPECT_DOUBLE_EQ(pathLength(Polyline2{}), 0.0);
}

TEST(Isolated, ReturnsTheChildsBytesAndThrowsItsErrorAgain)
{
    std::string big(3 << 20, '\0'); // larger than a pipe's buffer, with zero bytes in it
    for (std::size_t i = 0; i < big.size(); i += 7)
        big[i] = char(i % 251);
    EXPECT_EQ(runIsolated("in", [&] { return big; }, {}), big);
    EXPECT_EQ(runIsolated("in", [] { return std::string(); }, {}), "");

    try
    {
        runIsolated("in", []() -> std::string { throw Error("room.yaml:3", "size", "expected 3 numbers", "2"); }, {});
        ADD_FAILURE() << "no Error";
    }
    catch (const Error &e)
    {
        EXPECT_EQ(e.input(), "room.yaml:3");
        EXPECT_EQ(e.field(), "size");
        EXPECT_EQ(e.expected(), "expected 3 numbers");
        EXPECT_EQ(e.got(), "2");
    }
    EXPECT_NE(errorOf([] { runIsolated("f.dae", []() -> std::string { throw std::logic_error("odd"); }, {}); })
                  .find("f.dae: its reader failed: odd"),
              std::string::npos);
}

TEST(Isolated, AHangACrashAndTooMuchMemoryStopTheChildNotTheCaller)
{
    IsolationLimits quick;
    quick.seconds = 0.3;
    const std::string hang = errorOf(
        [&]
        {
            runIsolated(
                "hang.dae",
                []() -> std::string
                {
                    for (volatile unsigned long i = 0;; i = i + 1)
                    {
                    }
                },
                quick);
        });
    EXPECT_NE(hang.find("hang.dae: its reader did not finish within 0.3 s"), std::string::npos) << hang;

    const std::string crash = errorOf([] { runIsolated("crash.stl", []() -> std::string { std::abort(); }, {}); });
    EXPECT_NE(crash.find("crash.stl: its reader crashed (signal " + std::to_string(SIGABRT)), std::string::npos)
        << crash;

    IsolationLimits small;
    small.bytes = 64 << 20;
    const std::string memory = errorOf(
        [&]
        {
            runIsolated(
                "big.ply",
                []
                {
                    std::vector<char> v(std::size_t(1) << 30, 'x');
                    return std::string(v.begin(), v.begin() + 1);
                },
                small);
        });
    // A plain build's bad_alloc reaches the child's handler; a sanitizer's allocator ends the child instead.
    EXPECT_NE(memory.find("big.ply: its reader "), std::string::npos) << memory;
    EXPECT_NE(memory.find("64 MiB of memory"), std::string::npos) << memory;

    EXPECT_NE(errorOf(
                  [] {
                      runIsolated("x", [] { return std::string(); }, {0.0, 1});
                  })
                  .find("positive"),
              std::string::npos);
}

TEST(Isolated, MeshesLoadThroughTheChildAsBefore)
{
    const std::string path = tmpFile("cube.stl", "");
    arcnavtest::writeUnitCubeStl(path);
    const TriangleMesh joined = loadTriangleMesh(path, MeshImport::Joined);
    EXPECT_EQ(joined.vertices.size(), 8u);
    EXPECT_EQ(joined.triangles.size(), 12u);
    EXPECT_TRUE(joined.lower().isApprox(Eigen::Vector3d::Zero()));
    EXPECT_TRUE(joined.upper().isApprox(Eigen::Vector3d::Ones()));
    const TriangleMesh stored = loadTriangleMesh(path, MeshImport::AsStored);
    EXPECT_EQ(stored.vertices.size(), 36u);
    EXPECT_EQ(stored.triangles.size(), 12u);
    for (const auto &t : stored.triangles)
        EXPECT_TRUE((t.array() >= 0).all() && (t.array() < 36).all());

    // An assimp that cannot read the file names it as before: the Error comes back from the child.
    const std::string empty = tmpFile("empty.stl", "solid nothing\nendsolid nothing\n");
    EXPECT_NE(errorOf([&] { loadTriangleMesh(empty, MeshImport::AsStored); }).find("empty.stl: mesh: "),
              std::string::npos);
    std::remove(path.c_str());
    std::remove(empty.c_str());

    const IsolationLimits limits = meshLimits(5'000'000);
    EXPECT_DOUBLE_EQ(limits.seconds, 15.0);
    EXPECT_EQ(limits.bytes, (std::size_t(2) << 30) + 160'000'000u);
}
