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

// `arcnav demo`: the whole stack on a simulated robot (map at the EKF's pose, plan with 2BIT*, smooth, follow while a
// person crosses; wait and replan), with a summary and the output folder. The work is in arcnav_nav.

#include <iostream>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "arcnav/common/Error.h"
#include "arcnav/nav/Navigator.h"
#include "Commands.h"

namespace arcnav_cli
{
    void registerDemo(CLI::App &app)
    {
        struct Args
        {
            std::string world{"lab"}, goal, start, out{"arcnav_demo_out"}, aerialStart, aerialGoal, unknown{"hidden"};
            double aerialRadius{0.2};
            bool shortMode{false}, quiet{false}, aerial{false}, animate{false}, noMonitor{false}, noTracking{false},
                noBackUp{false}, slowAway{false};
            unsigned int seed{1};
            int mapStride{1};
            double planTime{-1.0}, waitTimeout{3.0}, personStop{-1.0}, maxDrive{-1.0};
            double replanPeriod{1.0}, replanTime{0.25};
            std::vector<std::string> faults;
        };
        auto a = std::make_shared<Args>();
        CLI::App *sub = app.add_subcommand(
            "demo", "The navigation stack on a simulated robot: map, plan (2BIT*), smooth, follow, wait, replan");
        CLI::Option *world = sub->add_option("--world", a->world, "lab, corridor or a world YAML file (default lab)");
        CLI::Option *goal = sub->add_option("--goal", a->goal, "Goal 'x,y' [m] (default: the world's)");
        CLI::Option *start = sub->add_option("--start", a->start, "Start 'x,y,yaw' (default: the world's)");
        sub->add_option("--out", a->out, "Output folder (default arcnav_demo_out)");
        sub->add_flag("--short", a->shortMode, "Quick CI mode: downscaled camera, shorter mapping drive");
        sub->add_option("--seed", a->seed, "Seed of the simulator and the planner (default 1)");
        sub->add_option("--plan-time", a->planTime, "Planning budget [s] (default 1.5 with --short, else 3)");
        CLI::Option *wait = sub->add_option("--wait-timeout", a->waitTimeout,
                                            "Wait this long for a blocked path before replanning [s]");
        CLI::Option *replanPeriod = sub->add_option(
            "--replan-period", a->replanPeriod,
            "While driving, plan again on the latest map this often and take a shorter path [s] (default 1; inf: "
            "only when the path is blocked)");
        CLI::Option *replanTime =
            sub->add_option("--replan-time", a->replanTime, "Planning budget of those replans [s] (default 0.25)");
        CLI::Option *personStop =
            sub->add_option("--person-stop", a->personStop,
                            "The person stops where its route crosses the planned path for this long [s] (inf: stays; "
                            "default: walks on)");
        CLI::Option *stride = sub->add_option(
            "--map-stride", a->mapStride, "Map every n-th pixel and row of each depth frame (default 1: every pixel)");
        CLI::Option *maxDrive =
            sub->add_option("--max-drive", a->maxDrive,
                            "Give up after driving this long [s] (default 60 with --short, else 150)")
                ->check(CLI::PositiveNumber);
        CLI::Option *unknown = sub->add_option(
            "--unknown", a->unknown,
            "Unknown space: hidden (unknown voxels the depth frames showed behind a surface are obstacles, the rest "
            "is free for planning; default) or occupied (every unknown voxel is an obstacle)");
        CLI::Option *aerial = sub->add_flag(
            "--aerial", a->aerial,
            "The aerial variant: a flying robot (sphere, R^3) plans over table_c in the ground robot's map");
        CLI::Option *aerialStart =
            sub->add_option("--aerial-start", a->aerialStart, "With --aerial: start 'x,y,z' [m] (default 5,2.3,1)");
        CLI::Option *aerialGoal =
            sub->add_option("--aerial-goal", a->aerialGoal, "With --aerial: goal 'x,y,z' [m] (default 4.6,6.2,0.5)");
        CLI::Option *aerialRadius =
            sub->add_option("--aerial-radius", a->aerialRadius, "With --aerial: the flying robot's radius [m] (0.2)");
        CLI::Option *faults = sub->add_option(
            "--fault", a->faults,
            "Inject bad sensor data KIND@START+DURATION [s of simulated time], repeatable: imu-nan, odom-nan, "
            "stamp-back, stamp-ahead, imu-missing, odom-missing, camera-missing, depth-nan, depth-zero, depth-max");
        CLI::Option *animate =
            sub->add_flag("--animate", a->animate,
                          "Write the drive as a PNG sequence (a frame every second of simulated time) into OUT/drive");
        CLI::Option *noMonitor = sub->add_flag("--no-collision-monitor", a->noMonitor,
                                               "Send the controller's commands to the wheels unchecked (no "
                                               "stop/slowdown zones, approach check, give-way)");
        CLI::Option *noTracking = sub->add_flag(
            "--no-tracking", a->noTracking,
            "Track nothing that moves: no predicted motion for the monitor, people's points go into the map");
        CLI::Option *noBackUp =
            sub->add_flag("--no-back-up", a->noBackUp,
                          "Replan where the robot stands when a stop before a static obstacle repeats (no back-up)");
        CLI::Option *slowAway = sub->add_flag(
            "--slow-pass-away", a->slowAway,
            "Pass a person standing who may set off slowly while driving away from them too (not only towards them)");
        sub->add_flag("--quiet", a->quiet, "No progress bars");
        // The aerial variant flies in the lab after the ground robot's lab mapping drive: the ground robot's world,
        // goal and driving options do not apply to it, and its own options need it (an error rather than ignored).
        for (CLI::Option *groundOnly : {world, goal, start, wait, replanPeriod, replanTime, personStop, stride, unknown,
                                        maxDrive, faults, animate, noMonitor, noTracking, noBackUp, slowAway})
            aerial->excludes(groundOnly);
        for (CLI::Option *aerialOnly : {aerialStart, aerialGoal, aerialRadius})
            aerialOnly->needs(aerial);
        sub->callback(
            [a]
            {
                arcnav::nav::DemoOptions o;
                o.world = a->world;
                o.collisionMonitor = !a->noMonitor;
                o.tracking = !a->noTracking;
                o.backUp = !a->noBackUp;
                o.fullSpeedAway = !a->slowAway;
                if (!a->goal.empty())
                {
                    const auto v = parseNumbers(a->goal, "--goal");
                    if (v.size() != 2)
                        throw arcnav::Error("--goal", "values", "expected 2 numbers 'x,y'");
                    o.hasGoal = true;
                    o.goal = {v[0], v[1]};
                }
                if (!a->start.empty())
                {
                    const auto v = parseNumbers(a->start, "--start");
                    if (v.size() != 3)
                        throw arcnav::Error("--start", "values", "expected 3 numbers 'x,y,yaw'");
                    o.hasStart = true;
                    o.start = {v[0], v[1], v[2]};
                }
                o.outDir = a->out;
                o.shortMode = a->shortMode;
                o.seed = a->seed;
                o.planTime = a->planTime;
                o.waitTimeout = a->waitTimeout;
                o.replanPeriod = a->replanPeriod;
                o.replanTime = a->replanTime;
                o.personStop = a->personStop;
                o.mapStride = a->mapStride;
                o.unknown = arcnav::nav::parseUnknownSpace(a->unknown);
                o.maxDriveTime = a->maxDrive;
                o.animate = a->animate;
                for (const std::string &f : a->faults)
                    o.faults.push_back(arcnav::nav::parseSensorFault(f, "--fault"));
                o.log = [](const std::string &line)
                {
                    endProgressLine();
                    std::cerr << line << std::endl;
                };
                if (!a->quiet)
                    o.progress = [](const std::string &label, double f) { progress(label, f); };
                if (a->aerial)
                {
                    arcnav::nav::AerialOptions air;
                    air.outDir = a->out == "arcnav_demo_out" ? std::string("arcnav_aerial_out") : a->out;
                    air.shortMode = a->shortMode;
                    air.seed = a->seed;
                    air.planTime = a->planTime;
                    air.log = o.log;
                    air.progress = o.progress;
                    air.radius = a->aerialRadius;
                    for (auto [text, target, name] : {std::make_tuple(&a->aerialStart, &air.start, "--aerial-start"),
                                                      std::make_tuple(&a->aerialGoal, &air.goal, "--aerial-goal")})
                    {
                        if (text->empty())
                            continue;
                        const auto v = parseNumbers(*text, name);
                        if (v.size() != 3)
                            throw arcnav::Error(name, "values", "expected 3 numbers 'x,y,z'");
                        *target = Eigen::Vector3d(v[0], v[1], v[2]);
                    }
                    const arcnav::nav::AerialSummary s = arcnav::nav::runAerialDemo(air);
                    endProgressLine();
                    std::cout << arcnav::nav::formatAerialSummary(s) << std::flush;
                    if (!s.solved || s.collisions > 0)
                        throw CLI::RuntimeError("arcnav demo --aerial: no valid flight", 4);
                    return;
                }
                const arcnav::nav::DemoSummary s = arcnav::nav::runDemo(o);
                endProgressLine();
                std::cout << arcnav::nav::formatSummary(s) << std::flush;
                if (s.collisions > 0)
                    throw CLI::RuntimeError("arcnav demo: the robot collided with the world", 4);
                if (!s.goalReached)
                    throw CLI::RuntimeError("arcnav demo: the goal was not reached", 4);
            });
    }
} // namespace arcnav_cli
