// The demo end to end in its short CI mode, and the errors of bad options and configs.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "arcnav/Error.h"
#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/ekf/TrajectoryError.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/nav/Navigator.h"

namespace
{
    std::string tmp(const std::string &name)
    {
        return std::string(ARCNAV_NAV_TEST_TMP) + "/" + name;
    }

    std::string readAll(const std::string &path)
    {
        std::ifstream in(path);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    /** Runs the CLI with \e args; returns the exit code, fills stdout and stderr. */
    int runCli(const std::string &args, std::string &out, std::string &err)
    {
        const std::string o = tmp("cli_out.txt"), e = tmp("cli_err.txt");
        const int status = std::system((std::string(ARCNAV_CLI) + " " + args + " >" + o + " 2>" + e).c_str());
        out = readAll(o);
        err = readAll(e);
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
} // namespace

TEST(NavDemo, ShortRunReachesTheGoalWithoutCollisionsAndWritesEveryFile)
{
    const std::string dir = tmp("demo_short");
    std::filesystem::remove_all(dir);
    std::string out, err;
    const int code = runCli("demo --short --quiet --out " + dir, out, err);
    ASSERT_EQ(code, 0) << out << err;
    EXPECT_NE(out.find("collisions (true world)  0 static"), std::string::npos) << out;
    EXPECT_NE(out.find("goal reached             yes"), std::string::npos) << out;
    for (const char *name : {"map.bt", "slice.yaml", "slice.pgm", "ground_truth.tum", "ekf.tum", "odometry.tum",
                             "top_view.png", "ekf_error.png", "decisions.log"})
    {
        const std::string path = dir + "/" + name;
        ASSERT_TRUE(std::filesystem::exists(path)) << path;
        EXPECT_GT(std::filesystem::file_size(path), 0u) << path;
    }
    // The files are what they claim to be: a loadable map, TUM trajectories; the EKF beats biased odometry.
    const auto tree = arcnav::loadMap(dir + "/map.bt");
    EXPECT_GT(tree->getNumLeafNodes(), 1000u);
    const auto truth = arcnav::ekf::readTum(dir + "/ground_truth.tum");
    const auto ekf = arcnav::ekf::readTum(dir + "/ekf.tum");
    const auto odom = arcnav::ekf::readTum(dir + "/odometry.tum");
    ASSERT_GT(truth.size(), 100u);
    const double ekfRmse = arcnav::ekf::compareTrajectories(ekf, truth).positionRmse;
    const double odomRmse = arcnav::ekf::compareTrajectories(odom, truth).positionRmse;
    EXPECT_LT(ekfRmse, 0.2);
    EXPECT_LT(ekfRmse, odomRmse);
    EXPECT_NE(readAll(dir + "/slice.yaml").find("slice.pgm"), std::string::npos);
}

TEST(NavDemo, BadOptionsExitNonZeroNamingTheInput)
{
    std::string out, err;
    EXPECT_NE(runCli("demo --short --world " + tmp("nowhere.yaml") + " --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("nowhere.yaml"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --goal 1,2,3 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --goal 50,50 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --goal abc,1 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    // A goal on a table (inside its legs' footprint is free, but the 1 m robot cannot stand there) is refused.
    EXPECT_NE(runCli("demo --short --goal 9.75,2.0 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--goal"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --start 0.05,0.05,0 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--start"), std::string::npos) << err;

    EXPECT_NE(runCli("demo --short --wait-timeout -1 --out " + tmp("bad"), out, err), 0);
    EXPECT_NE(err.find("--wait-timeout"), std::string::npos) << err;
}

TEST(NavDemo, BadWorldFileNamesTheFileAndField)
{
    const std::string path = tmp("broken_world.yaml");
    {
        std::ofstream f(path);
        f << "objects:\n  - {type: box, center: [1, 2], size: [1, 1, 1]}\n";
    }
    arcnav::nav::DemoOptions options;
    options.world = path;
    options.outDir = tmp("bad");
    try
    {
        arcnav::nav::runDemo(options);
        FAIL() << "expected an arcnav::Error";
    }
    catch (const arcnav::Error &e)
    {
        const std::string what = e.what();
        EXPECT_EQ(e.input(), "--world");
        EXPECT_NE(what.find("broken_world.yaml"), std::string::npos) << what;
        EXPECT_NE(what.find("center"), std::string::npos) << what;
    }
}
