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

#include "DemoStatistics.h"

#include <algorithm>
#include <vector>

#include "arcnav/mapping/MapIO.h"
#include "Paths.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                std::vector<StampedPose> toTum(const std::vector<StampedPose> &poses)
                {
                    std::vector<StampedPose> out;
                    for (const auto &p : poses)
                    {
                        StampedPose t;
                        t.t = p.t;
                        t.p_world_base = p.p_world_base;
                        t.q_world_base = p.q_world_base;
                        out.push_back(t);
                    }
                    return out;
                }

                double mean(double sum, int count)
                {
                    return count ? sum / count : 0.0;
                }
            } // namespace

            void recordFirstPlan(const PlanAndSmooth &first, DemoSummary &summary)
            {
                summary.firstSolutionSeconds = first.plan.firstSeconds;
                summary.firstCost = first.plan.firstCost;
                summary.finalCost = first.plan.finalCost;
                summary.pathLength = pathLength(first.plan.path);
                summary.smoothedLength = pathLength(first.smoothed);
                summary.smoothed = first.smoothedOk;
                summary.stretchesReverted = first.reverted;
                summary.curvatureBefore = first.curvatureBefore;
                summary.curvatureAfter = first.curvatureAfter;
                summary.maxCurvatureBefore = first.maxCurvatureBefore;
                summary.maxCurvatureAfter = first.maxCurvatureAfter;
                summary.turningBefore = first.turningBefore;
                summary.turningAfter = first.turningAfter;
                summary.minMapClearance = first.minMapClearance;
                summary.minBandClearance = first.minBandClearance;
                summary.fieldMemoryBytes = first.fieldBytes;
            }

            void recordRun(const Robot &robot, const LegPlanner::Timings &timings, const FollowOutcome &follow,
                           const WorldContact &contact, const PersonContact &people, DemoSummary &summary)
            {
                summary.goalReached = follow.goalReached;
                summary.waits = follow.waits;
                summary.replans = follow.replans;
                summary.mapReplans = follow.mapReplans;
                summary.drivingReplans = follow.drivingReplans;
                std::vector<double> intervals;
                for (std::size_t i = 1; i < follow.drivingReplanTimes.size(); ++i)
                    intervals.push_back(follow.drivingReplanTimes[i] - follow.drivingReplanTimes[i - 1]);
                if (!intervals.empty())
                {
                    std::nth_element(intervals.begin(), intervals.begin() + intervals.size() / 2, intervals.end());
                    summary.replanIntervalSeconds = intervals[intervals.size() / 2];
                }
                summary.betterPaths = follow.betterPaths;
                summary.personContactsMoving = people.whileMoving();
                summary.personContactsStanding = people.whileStanding();
                summary.personContacts = summary.personContactsMoving + summary.personContactsStanding;
                summary.minPersonClearance = people.minClearance();
                summary.minPersonClearanceMoving = people.minClearanceMoving();
                summary.sensorStops = follow.sensorStops;
                summary.blindSeconds = follow.blindSeconds;
                summary.imuRejected = robot.ekf.imuGuard().counts().total();
                summary.odometryRejected = robot.ekf.odometryGuard().counts().total();
                summary.framesRejected = robot.framesRejected;
                summary.pixelsWithoutData = robot.pixelsWithoutData;
                summary.collisions = contact.collisions();
                summary.minWorldClearance = contact.minClearance();
                summary.simSeconds = robot.sim.time();
                summary.mappingFrames = robot.mappingFrames;
                summary.mappingFrameMs = mean(robot.mappingMs, robot.mappingFrames);
                summary.mapWidth = robot.mapCamera.params().intrinsics.width;
                summary.mapHeight = robot.mapCamera.params().intrinsics.height;
                summary.mapStride = robot.mapping.stride;
                summary.pixelsPerFrame = mean(double(robot.mappedPixels), robot.mappingFrames);
                summary.beamsPerFrame = mean(double(robot.mappedBeams), robot.mappingFrames);
                summary.fieldBuilds = timings.fieldBuilds;
                summary.fieldUpdates = timings.fieldUpdates;
                summary.fieldBuildSeconds = mean(timings.fieldBuildSeconds, timings.fieldBuilds);
                summary.fieldUpdateMs = 1e3 * mean(timings.fieldUpdateSeconds, timings.fieldUpdates);
                summary.worstFieldUpdateMs = 1e3 * timings.worstFieldUpdateSeconds;
                summary.planningMapMs = 1e3 * mean(timings.mapSeconds, timings.legs);
                summary.planSeconds = mean(timings.planSeconds, timings.plans);
                summary.plansMade = timings.legs;
                summary.plansPerSecond = robot.sim.time() > 0.0 ? timings.legs / robot.sim.time() : 0.0;
                summary.meanPlanLatency = mean(timings.latencySeconds, timings.legs);
                summary.worstPlanLatency = timings.worstLatencySeconds;
                summary.smoothingMs = mean(timings.smoothMs, timings.smoothings);
                summary.controlStepUs = follow.controlStepUs;
            }

            Accuracy recordAccuracy(const Robot &robot, DemoSummary &summary)
            {
                Accuracy a;
                a.truth = toTum(robot.sim.groundTruth());
                a.ekf = ekf::compareTrajectories(robot.ekf.ekfTrajectory(), a.truth);
                a.odometry = ekf::compareTrajectories(robot.ekf.odometryTrajectory(), a.truth);
                summary.ekfRmse = a.ekf.positionRmse;
                summary.ekfMaxError = a.ekf.positionMax;
                summary.odometryRmse = a.odometry.positionRmse;
                summary.gyroBiasLearned = robot.ekf.gyroBias().bias().z();
                summary.gyroBiasTrue = robot.sim.gyroBias().z();
                summary.gyroBiasWindows = robot.ekf.gyroBias().windowsUsed();
                const MapInfo info = mapInfo(*robot.tree);
                summary.mapLeaves = info.leaves;
                summary.mapMemoryBytes = info.memoryBytes;
                return a;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
