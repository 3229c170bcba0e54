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

// `arcnav demo-batch`: the demo in generated indoor worlds it was not tuned for, from random start poses to random
// goals the robot's body can reach; a report that counts each outcome and names the reason of every failure.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "arcnav/common/Error.h"
#include "arcnav/common/Strings.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/IndoorWorlds.h"
#include "Commands.h"

namespace arcnav_cli
{
    namespace
    {
        struct BatchArgs
        {
            unsigned int worlds{10}, seed{1};
            int maxRooms{3}, walkers{3};
            double maxRoomSize{20.0}, maxDrive{-1.0};
            std::string out{"arcnav_batch_out"}, unknown{"hidden"};
            bool shortMode{false}, noMonitor{false}, noTracking{false}, noBackUp{false}, slowAway{false};
        };

        /** One run's outcome: "reached", "collision" (with the static world), "contact" (the robot moved into a
            person: not a success, whether it reached the goal or not), "not reached" (the drive ended short of the
            goal), "skipped" (no start in the world: no run) or "stopped" (the demo gave up with an error), and why. */
        struct Outcome
        {
            std::string kind, reason;
            arcnav::nav::DemoSummary summary;
        };

        Outcome runOne(const BatchArgs &a, unsigned int seed, const std::string &world, const Eigen::Vector3d &start,
                       const Eigen::Vector2d &goal, const std::string &dir)
        {
            arcnav::nav::DemoOptions o;
            o.world = world;
            o.hasStart = o.hasGoal = true;
            o.start = start;
            o.goal = goal;
            o.outDir = dir;
            o.shortMode = a.shortMode;
            o.seed = seed;
            o.unknown = arcnav::nav::parseUnknownSpace(a.unknown);
            o.maxDriveTime = a.maxDrive;
            o.collisionMonitor = !a.noMonitor;
            o.tracking = !a.noTracking;
            o.backUp = !a.noBackUp;
            o.fullSpeedAway = !a.slowAway;
            Outcome r;
            try
            {
                r.summary = arcnav::nav::runDemo(o);
            }
            catch (const std::exception &e)
            {
                return {"stopped", e.what(), {}};
            }
            const auto &s = r.summary;
            r.kind = s.collisions > 0             ? "collision"
                     : s.personContactsMoving > 0 ? "contact"
                     : s.goalReached              ? "reached"
                                                  : "not reached";
            if (r.kind == "reached")
                return r;
            r.reason = s.ending.empty() ? "no reason given" : s.ending;
            if (r.kind == "contact")
                r.reason = std::to_string(s.personContactsMoving) + " person contact" +
                           (s.personContactsMoving == 1 ? "" : "s") + " while moving; " + r.reason;
            return r;
        }

        /** The vertical cylinder around the stack's planning body (its spheres) and its planning margin, one map
            voxel (5 cm) wider: a map voxel that an obstacle surface enters is occupied as a whole, so passages in the
            map are up to a voxel narrower on each side than in the world. A start and a goal this cylinder connects,
            the planning body connects in the map. */
        arcnav::sim::FootprintBody planningEnvelope()
        {
            const arcnav::nav::RobotModel model;
            const arcnav::nav::RobotModel::Extent body = model.planningExtent();
            const double voxel = 0.05;
            return arcnav::sim::FootprintBody{body.radius + model.planningMargin + voxel, body.zMin, body.zMax};
        }

        /** A start from which the robot's camera sees what is round it: no obstacle in the band from 0.45 m to the
            robot's top within 1.1 m. The camera, 0.25 m up with a vertical field of view of +-29 degrees, sees a desk
            top (0.75 m) only from 0.85 m away, and while the robot turns on the spot it stands 0.2 m behind the
            camera: a robot started closer to a desk than that cannot know the desk top is there. */
        std::optional<Eigen::Vector2d> openStart(const arcnav::sim::World &world,
                                                 const arcnav::sim::FreeSpaceGrid &grid, std::mt19937 &rng)
        {
            const arcnav::sim::FreeSpaceGrid open(world, arcnav::sim::FootprintBody{1.1, 0.45, 1.0});
            for (int attempt = 0; attempt < 200; ++attempt)
            {
                const auto p = grid.randomFree(rng);
                if (p && open.isFree(*p))
                    return p;
            }
            return std::nullopt;
        }

        /** A distance for the report: empty when there is none (infinity). */
        std::string metres(double d)
        {
            if (!std::isfinite(d))
                return "";
            std::ostringstream o;
            o << std::fixed << std::setprecision(3) << d;
            return o.str();
        }

        /** What the batch prints after the outcomes: contacts, closest approaches, reach rate, time to goal. */
        struct Totals
        {
            int collisions{0}, contactsMoving{0}, contactsStanding{0}, runsWithMovingContact{0};
            double closest{INFINITY}, closestMoving{INFINITY};
            std::vector<double> reachedSeconds;

            void add(const Outcome &r)
            {
                const auto &s = r.summary;
                collisions += s.collisions;
                contactsMoving += s.personContactsMoving;
                contactsStanding += s.personContactsStanding;
                runsWithMovingContact += s.personContactsMoving > 0 ? 1 : 0;
                closest = std::min(closest, s.minPersonClearance);
                closestMoving = std::min(closestMoving, s.minPersonClearanceMoving);
                if (s.goalReached)
                    reachedSeconds.push_back(s.simSeconds);
            }

            void print(std::ostream &out, int runs) const
            {
                out << "  static collisions " << collisions << "\n  person contacts   " << contactsMoving
                    << " while the robot moved (in " << runsWithMovingContact << " runs), " << contactsStanding
                    << " while it stood\n";
                if (std::isfinite(closest))
                    out << "  closest approach  " << metres(closest) << " m to a person (robot edge to person edge), "
                        << (std::isfinite(closestMoving) ? metres(closestMoving) + " m" : std::string("n/a"))
                        << " while moving\n";
                out << "  goal reached      " << reachedSeconds.size() << " of " << runs << " runs";
                if (!reachedSeconds.empty())
                {
                    std::vector<double> t = reachedSeconds;
                    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
                    out << ", median simulated time " << std::fixed << std::setprecision(1) << t[t.size() / 2] << " s"
                        << std::defaultfloat;
                }
                out << "\n";
            }
        };

        void run(const BatchArgs &a)
        {
            arcnav::nav::parseUnknownSpace(a.unknown); // before the first world
            if (a.worlds == 0)
                throw arcnav::Error("--worlds", "count", "expected at least 1 world");
            arcnav::sim::IndoorWorldOptions worldOptions;
            worldOptions.maxRooms = a.maxRooms;
            worldOptions.people = a.walkers > 0 ? 0 : 1;
            if (a.walkers < 0)
                throw arcnav::Error("--walkers", "count", "expected 0 or more walkers");
            worldOptions.maxRoomSize = a.maxRoomSize;
            if (a.maxRooms < 1)
                throw arcnav::Error("--max-rooms", "count", "expected at least 1 room");
            if (!(a.maxRoomSize >= worldOptions.minRoomSize))
                throw arcnav::Error("--max-room-size", "value",
                                    "expected at least " + std::to_string(worldOptions.minRoomSize) + " m");
            std::filesystem::create_directories(a.out);
            std::ofstream report(a.out + "/report.csv");
            if (!report)
                throw arcnav::Error(a.out + "/report.csv", "", "cannot open the file for writing");
            report << "world_seed,start_x,start_y,start_yaw,goal_x,goal_y,outcome,collisions,person_contacts_moving,"
                      "person_contacts_standing,closest_person_m,closest_person_moving_m,goal_reached,sim_s,wall_s,"
                      "path_m,ekf_rmse_m,ekf_max_m,reason\n";
            std::map<std::string, int> counts;
            Totals totals;
            for (unsigned int i = 0; i < a.worlds; ++i)
            {
                const unsigned int seed = a.seed + i;
                const auto generated = arcnav::sim::generateIndoorWorld(seed, worldOptions);
                const std::string world = a.out + "/world_" + std::to_string(seed) + ".yaml";
                // Start and goal: free for the planning body and connected for it in the true world.
                const arcnav::sim::FreeSpaceGrid grid(generated.world, planningEnvelope());
                std::mt19937 rng(seed);
                const auto start = openStart(generated.world, grid, rng);
                const auto goal = start ? grid.randomReachable(*start, rng) : std::nullopt;
                // People that behave like people, placed for this start and goal (or the generator's straight
                // walker with --walkers 0).
                std::string yaml = generated.yaml;
                if (a.walkers > 0 && start && goal)
                {
                    arcnav::sim::WalkerOptions w;
                    w.count = a.walkers;
                    yaml +=
                        arcnav::sim::peopleYaml(arcnav::sim::generateWalkers(generated.world, *start, *goal, rng, w));
                }
                std::ofstream(world) << yaml;
                Outcome r;
                Eigen::Vector3d pose = Eigen::Vector3d::Zero();
                if (!start || !goal)
                    r = {"skipped", "no start in the generated world with 1.1 m of open floor round it", {}};
                else
                {
                    pose = Eigen::Vector3d(start->x(), start->y(), std::uniform_real_distribution<>(-M_PI, M_PI)(rng));
                    std::cerr << "world " << seed << " (" << i + 1 << "/" << a.worlds << "): from (" << pose.x() << ", "
                              << pose.y() << ") to (" << goal->x() << ", " << goal->y() << ") ...\n";
                    r = runOne(a, seed, world, pose, *goal, a.out + "/run_" + std::to_string(seed));
                }
                ++counts[r.kind];
                totals.add(r);
                std::cerr << "world " << seed << ": " << r.kind << (r.reason.empty() ? "" : " (" + r.reason + ")")
                          << "\n";
                report << seed << ',' << pose.x() << ',' << pose.y() << ',' << pose.z() << ','
                       << (goal ? goal->x() : NAN) << ',' << (goal ? goal->y() : NAN) << ',' << r.kind << ','
                       << r.summary.collisions << ',' << r.summary.personContactsMoving << ','
                       << r.summary.personContactsStanding << ',' << metres(r.summary.minPersonClearance) << ','
                       << metres(r.summary.minPersonClearanceMoving) << ',' << (r.summary.goalReached ? 1 : 0) << ','
                       << r.summary.simSeconds << ',' << r.summary.wallSeconds << ',' << r.summary.smoothedLength << ','
                       << r.summary.ekfRmse << ',' << r.summary.ekfMaxError << ',' << arcnav::csvField(r.reason, true)
                       << '\n'
                       << std::flush; // a batch stopped part way keeps the rows of its runs
            }
            std::cout << "arcnav demo-batch: " << a.worlds << " generated worlds (seeds " << a.seed << ".."
                      << a.seed + a.worlds - 1 << "), each goal reachable for the planning body; unknown space "
                      << a.unknown << "; "
                      << (a.walkers > 0 ? std::to_string(a.walkers) + " walkers per world"
                                        : std::string("one straight walker"))
                      << "; collision monitor " << (a.noMonitor ? "off" : "on") << ", tracking "
                      << (a.noTracking ? "off" : "on") << ", back-up " << (a.noBackUp ? "off" : "on") << ", slow pass "
                      << (a.slowAway ? "towards and away" : "towards") << "\n";
            // Percentages of the runs: a world without a start (skipped) has none.
            const int runs = int(a.worlds) - counts["skipped"];
            for (const auto &[kind, n] : counts)
                if (n > 0)
                    std::cout << "  " << kind << std::string(kind.size() < 12 ? 12 - kind.size() : 1, ' ') << n
                              << (kind == "skipped"
                                      ? std::string(" (no run)")
                                      : " (" + std::to_string(std::lround(100.0 * n / std::max(1, runs))) + " % of " +
                                            std::to_string(runs) + " runs)")
                              << "\n";
            totals.print(std::cout, runs);
            std::cout << "  report            " << a.out << "/report.csv\n";
        }
    } // namespace

    void registerDemoBatch(CLI::App &app)
    {
        auto a = std::make_shared<BatchArgs>();
        CLI::App *sub = app.add_subcommand(
            "demo-batch", "The demo in N generated indoor worlds, random reachable start/goal pairs; a report of "
                          "the outcomes");
        sub->add_option("--worlds", a->worlds, "How many generated worlds (default 10)");
        sub->add_option("--seed", a->seed, "Seed of the first world (default 1; world i has seed + i)");
        sub->add_option("--max-rooms", a->maxRooms, "At most this many rooms per world (default 3)");
        sub->add_option("--max-room-size", a->maxRoomSize, "Rooms' sides at most [m] (default 20; at least 6)");
        sub->add_option("--out", a->out, "Output folder: worlds, runs, report.csv (default arcnav_batch_out)");
        sub->add_option("--walkers", a->walkers,
                        "People per world that set off at random times and walk head-on, across the robot's way and "
                        "between random places, stopping and turning (default 3; 0: one straight walker as the "
                        "world generator places it)");
        sub->add_flag("--short", a->shortMode, "The demo's quick mode (downscaled camera, shorter budgets)");
        sub->add_option("--max-drive", a->maxDrive,
                        "Give up a run after driving this long [s] (default: the demo's, 60 with --short, else 150)")
            ->check(CLI::PositiveNumber);
        sub->add_flag("--no-collision-monitor", a->noMonitor, "As arcnav demo: commands go to the wheels unchecked");
        sub->add_flag("--no-tracking", a->noTracking, "As arcnav demo: nothing that moves is tracked");
        sub->add_flag("--no-back-up", a->noBackUp, "As arcnav demo: no back-up before replanning at a static stop");
        sub->add_flag("--slow-pass-away", a->slowAway,
                      "As arcnav demo: the slow pass of a person standing caps driving away from them too");
        sub->add_option("--unknown", a->unknown, "Unknown space: hidden (default) or occupied, as arcnav demo");
        sub->callback([a] { run(*a); });
    }
} // namespace arcnav_cli
