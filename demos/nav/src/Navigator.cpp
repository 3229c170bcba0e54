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

// The demo's orchestration: its phases in order (DemoSetup, MappingPhase, LegPlanner, PathFollowing,
// DemoStatistics, DemoOutputs), and its summary.

#include "arcnav/nav/Navigator.h"

#include <algorithm>
#include <optional>
#include <cmath>
#include <limits>
#include <sstream>

#include <sys/resource.h>

#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Error.h"
#include "DecisionLog.h"
#include "DemoOutputs.h"
#include "DemoSetup.h"
#include "DemoStatistics.h"
#include "DriveFrames.h"
#include "Format.h"
#include "LegPlanner.h"
#include "MappingPhase.h"
#include "PathFollowing.h"
#include "PersonCrossing.h"
#include "Robot.h"
#include "Safety.h"
#include "Timing.h"
#include "WorldContact.h"

namespace arcnav
{
    namespace nav
    {
        using namespace detail;

        Body RobotModel::planningBody() const
        {
            // Each sphere of radius R covers the cylinder of radius r over +-sqrt(R^2 - r^2) = +-0.199 m of its centre.
            return Body::sphereSet({{{0.0, 0.0, 0.42}, 0.36}, {{0.0, 0.0, 0.81}, 0.36}});
        }

        RobotModel::Extent RobotModel::planningExtent() const
        {
            Extent e{0.0, std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
            const Body body = planningBody();
            for (const Sphere &s : body.spheres())
            {
                e.radius = std::max(e.radius, std::hypot(s.centre.x(), s.centre.y()) + s.radius);
                e.zMin = std::min(e.zMin, s.centre.z() - s.radius);
                e.zMax = std::max(e.zMax, s.centre.z() + s.radius);
            }
            return e;
        }

        namespace
        {
            /** The first leg: planned on the map of the mapping drive; the person's crossing scheduled on it.
                Unsolved: the run ends there, the goal unreachable. */
            PlanAndSmooth firstLeg(PathFollowing &following, LegPlanner &legs, Robot &robot, DemoSetup &setup,
                                   const DemoOptions &o, DecisionLog &decide, DemoSummary &summary)
            {
                PlanAndSmooth first = following.firstLeg(robot.ekf.pose(robot.sim.time()));
                if (!first.plan.solved)
                {
                    summary.ending = "goal unreachable on the map after the mapping drive: " + legs.failure();
                    decide(robot.sim.time(), "gave up: " + summary.ending);
                    return first;
                }
                recordFirstPlan(first, summary);
                decide(robot.sim.time(), "path found (first after " + fmt(first.plan.firstSeconds, 3) + " s, cost " +
                                             fmt(first.plan.finalCost) + " m), following");
                if (setup.world.people.empty())
                    return first;
                const Crossing c = scheduleCrossing(setup.world.people.front(), first.smoothed, robot.sim.time(),
                                                    o.personStop, decide);
                summary.personCrossesPath = c.crosses;
                summary.personCrossing = c.at;
                summary.personCrossingAlong = c.along;
                return first;
            }
        } // namespace

        DemoSummary runDemo(const DemoOptions &o)
        {
            const auto wall0 = Clock::now();
            DemoSetup setup = checkDemoOptions(o);
            ompl::RNG::setSeed(o.seed);
            DemoSummary summary;
            summary.world = o.world;
            DecisionLog decide(o.log);

            Robot robot(RobotModel(), setup.start, o.seed, o.shortMode, o.hiddenReach);
            robot.faults = SensorFaults(o.faults);
            robot.report = [&decide](double t, const std::string &what) { decide(t, what); };
            std::optional<DriveFrames> frames;
            if (o.animate)
            {
                frames.emplace(o.outDir + "/drive", setup.world, o.world, 1.0);
                robot.frames = &*frames;
            }
            robot.mapping.stride = o.mapStride;
            robot.mapping.clearStride = o.shortMode ? 1 : 2;
            WorldContact contact(setup.staticWorld, robot.model);
            PersonContact people(setup.world, robot.model,
                                 [&decide](double t, const std::string &what) { decide(t, what); });
            robot.people = &people;
            Safety safety(robot.model, o.collisionMonitor, o.tracking, o.fullSpeedAway,
                          [&decide](double t, const std::string &what) { decide(t, what); });
            robot.safety = &safety;
            robot.world = &setup.world;
            runMappingPhase(robot, o, setup, decide, contact);
            writeMappingSnapshot(robot, o.world, o.outDir);

            summary.unknown = toString(o.unknown);
            summary.collisionMonitor = o.collisionMonitor;
            summary.tracking = o.tracking;
            LegPlanner legs(robot, setup.goal, o.unknown, setup.planTime, o.progress, o.log, decide);
            // Boxes dropped into the world while the robot drives: the sensors and the collision check see them.
            std::vector<bool> dropped(o.drops.size(), false);
            auto events = [&](double t)
            {
                for (std::size_t i = 0; i < o.drops.size(); ++i)
                    if (!dropped[i] && t >= o.drops[i].time)
                    {
                        dropped[i] = true;
                        const Box &b = o.drops[i].box;
                        setup.world.boxes.push_back(b);
                        setup.staticWorld.boxes.push_back(b);
                        decide(t, "world: a box of " + fmt(b.size.x()) + " x " + fmt(b.size.y()) + " x " +
                                      fmt(b.size.z()) + " m appears at (" + fmt(b.center_world.x()) + ", " +
                                      fmt(b.center_world.y()) + ")");
                    }
            };
            PathFollowing following(robot, setup.world, o, setup.maxDrive, legs, decide, contact, events);
            const PlanAndSmooth first = firstLeg(following, legs, robot, setup, o, decide, summary);
            FollowOutcome follow;
            if (first.plan.solved)
            {
                follow = following.run(first.smoothed);
                summary.ending = follow.ending;
            }

            robot.people = nullptr;
            robot.safety = nullptr;
            recordRun(robot, legs.timings(), follow, contact, people, summary);
            const SafetyCounts &safe = safety.counts();
            summary.monitorStops = safe.stops;
            summary.monitorGiveWays = safe.giveWays;
            summary.monitorSlowdowns = safe.slowdowns;
            summary.monitorApproaches = safe.approaches;
            summary.movingTracks = safe.movingTracks;
            summary.pixelsMasked = safe.pixelsMasked;
            summary.voxelsCleared = safe.voxelsCleared;
            if (frames)
            {
                summary.animationFrames = frames->frames();
                summary.animationDir = o.outDir + "/drive";
                robot.frames = nullptr;
            }
            const Accuracy accuracy = recordAccuracy(robot, summary);
            summary.decisions = decide.lines();
            const DemoRecord record{first.plan.path, first.smoothed,    follow.replanned,   setup.start,
                                    setup.goal,      follow.monitorLog, safety.monitorLog()};
            writeDemoOutputs(robot, record, accuracy, o.outDir, summary);

            rusage usage{};
            getrusage(RUSAGE_SELF, &usage);
            summary.peakMemoryMiB = usage.ru_maxrss / 1024.0;
            summary.wallSeconds = secondsSince(wall0);
            return summary;
        }

        const char *toString(UnknownSpace policy)
        {
            return policy == UnknownSpace::Hidden ? "hidden" : "occupied";
        }

        UnknownSpace parseUnknownSpace(const std::string &text, const std::string &input)
        {
            for (const UnknownSpace p : {UnknownSpace::Hidden, UnknownSpace::Occupied})
                if (text == toString(p))
                    return p;
            throw Error(input, "policy", "expected hidden or occupied", text);
        }

        std::string formatSummary(const DemoSummary &s)
        {
            std::ostringstream o;
            o << "arcnav demo summary (" << s.world << ")\n";
            o << "  EKF position RMSE        " << fmt(s.ekfRmse, 3) << " m (max " << fmt(s.ekfMaxError, 3)
              << " m); odometry only " << fmt(s.odometryRmse, 3) << " m\n";
            o << "  gyro yaw bias            " << fmt(s.gyroBiasLearned, 4) << " rad/s learned at standstill ("
              << s.gyroBiasWindows << (s.gyroBiasWindows == 1 ? " window" : " windows") << "; simulated "
              << fmt(s.gyroBiasTrue, 4) << " rad/s)\n";
            o << "  map                      " << s.mapLeaves << " leaves, " << fmt(s.mapMemoryBytes / 1048576.0)
              << " MiB octree, " << fmt(s.fieldMemoryBytes / 1048576.0) << " MiB distance field\n";
            o << "  planning (2BIT*, SE2)    first solution after " << fmt(s.firstSolutionSeconds, 3) << " s, cost "
              << fmt(s.firstCost) << " m; final cost " << fmt(s.finalCost) << " m\n";
            o << "  path                     planned " << fmt(s.pathLength) << " m, smoothed " << fmt(s.smoothedLength)
              << " m"
              << (s.smoothed ? " (" + std::to_string(s.stretchesReverted) + " stretches reverted)"
                             : " (smoother not built: unsmoothed)")
              << "\n";
            if (s.smoothed)
                o << "  smoothing (0.1 m steps)  max curvature " << fmt(s.maxCurvatureBefore) << " -> "
                  << fmt(s.maxCurvatureAfter) << " 1/m, total turning " << fmt(s.turningBefore) << " -> "
                  << fmt(s.turningAfter) << " rad\n";
            o << "  minimum clearance        ";
            if (s.minBandClearance >= 0.0)
                o << fmt(s.minBandClearance, 3) << " m (robot vs mapped obstacles, smoothed path); ";
            o << fmt(s.minMapClearance, 3) << " m (planning body vs map incl. floor); " << fmt(s.minWorldClearance, 3)
              << " m (true world vs robot, driven)\n";
            o << "  collisions (true world)  " << s.collisions << " static, " << s.personContacts
              << " person contacts (" << s.personContactsMoving << " while the robot moved, "
              << s.personContactsStanding << " while it stood: the person walked into it)\n";
            if (std::isfinite(s.minPersonClearance))
                o << "  closest to a person      " << fmt(s.minPersonClearance, 3) << " m (robot edge to person edge); "
                  << (std::isfinite(s.minPersonClearanceMoving) ? fmt(s.minPersonClearanceMoving, 3) + " m"
                                                                : std::string("n/a"))
                  << " while moving\n";
            o << "  safety                   collision monitor "
              << (s.collisionMonitor ? std::to_string(s.monitorStops) + " stops, " + std::to_string(s.monitorGiveWays) +
                                           " give-ways, " + std::to_string(s.monitorSlowdowns) + " slowdowns, " +
                                           std::to_string(s.monitorApproaches) + " approach slowdowns"
                                     : std::string("off"))
              << "; "
              << (s.tracking ? std::to_string(s.movingTracks) + " moving tracks, " + std::to_string(s.pixelsMasked) +
                                   " pixels on them kept out of the map, " + std::to_string(s.voxelsCleared) +
                                   " voxels where they came from freed"
                             : std::string("tracking off"))
              << "\n";
            o << "  waits / replans          " << s.waits << " / " << s.replans << " (after waits), " << s.mapReplans
              << " (the map blocked the path), " << s.drivingReplans << " on the latest map while driving ("
              << s.betterPaths << " better, taken)\n";
            o << "  bad sensor data          " << s.imuRejected << " IMU and " << s.odometryRejected
              << " odometry samples rejected, " << s.framesRejected << " depth frames rejected, " << s.pixelsWithoutData
              << " pixels without data skipped; " << s.sensorStops << " stops for a silent sensor ("
              << fmt(s.blindSeconds, 1) << " s)\n";
            if (s.animationFrames > 0)
                o << "  animation                " << s.animationFrames << " frames, " << s.animationDir
                  << "/frame_0001.png ...\n";
            o << "  goal reached             " << (s.goalReached ? "yes" : "NO: " + s.ending) << " (unknown space "
              << s.unknown << ")\n";
            o << "  mapping                  " << s.mapWidth << "x" << s.mapHeight << " frames, "
              << (s.mapStride == 1 ? std::string("every pixel") : "every " + std::to_string(s.mapStride) + ". pixel")
              << " (" << fmt(s.pixelsPerFrame, 0) << " per frame, " << fmt(s.beamsPerFrame, 0)
              << " beams after discretising), " << fmt(s.mappingFrameMs, 1) << " ms per frame\n";
            o << "  timings                  " << s.mappingFrames << " map frames, planning map "
              << fmt(s.planningMapMs, 1) << " ms, plan " << fmt(s.planSeconds, 3) << " s, smoothing "
              << fmt(s.smoothingMs) << " ms, control step " << fmt(s.controlStepUs, 1) << " us\n";
            o << "  distance field           " << s.fieldBuilds << (s.fieldBuilds == 1 ? " build" : " builds") << " ("
              << fmt(s.fieldBuildSeconds, 3) << " s each), " << s.fieldUpdates << " incremental updates (mean "
              << fmt(s.fieldUpdateMs, 1) << " ms, worst " << fmt(s.worstFieldUpdateMs, 1) << " ms)\n";
            o << "  plans                    " << s.plansMade << " (" << fmt(s.plansPerSecond, 2)
              << " per simulated second";
            if (s.replanIntervalSeconds > 0.0)
                o << "; while driving one every " << fmt(s.replanIntervalSeconds, 2) << " s, median";
            o << "), latency mean " << fmt(s.meanPlanLatency, 3) << " s, worst " << fmt(s.worstPlanLatency, 3)
              << " s\n";
            o << "  real time                " << fmt(s.simSeconds, 1) << " s simulated in " << fmt(s.wallSeconds, 1)
              << " s wall: " << (s.wallSeconds < s.simSeconds ? "faster" : "SLOWER") << " than real time ("
              << fmt(s.simSeconds / std::max(1e-9, s.wallSeconds), 1) << "x)\n";
            o << "  peak memory              " << fmt(s.peakMemoryMiB, 1) << " MiB\n";
            o << "  files                   " << fileList(s.files) << "\n";
            return o.str();
        }
    } // namespace nav
} // namespace arcnav
