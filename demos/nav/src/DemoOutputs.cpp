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

#include "DemoOutputs.h"

#include <filesystem>
#include <fstream>
#include <utility>

#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Slice.h"
#include "arcnav/common/Tum.h"
#include "arcnav/figures/Caption.h"
#include "Bands.h"
#include "Format.h"
#include "Plots.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                using figures::LegendEntry;
                using Mark = LegendEntry::Mark;

                /** "world: what - the robot, the planner". */
                std::string title(const std::string &world, const std::string &what, const RobotModel &model)
                {
                    // A world file is named by its file name, a built-in world by its name.
                    return std::filesystem::path(world).filename().string() + ": " + what +
                           " - differential-drive robot (" + fmt(2 * model.radius) + " m wide, " + fmt(model.height) +
                           " m tall, camera at " + fmt(model.cameraHeight) + " m), 2BIT* in SE(2) with the 3D body";
                }

                /** Planned blue, smoothed green, replanned purple, driven (truth) orange, EKF cyan; the person's
                    crossing magenta, start green, goal orange. */
                RgbImage topView(const Slice &slice, const DemoRecord &record, const Accuracy &accuracy,
                                 const Robot &robot, const DemoSummary &summary)
                {
                    TopView view = makeTopView(slice, 4);
                    std::vector<Eigen::Vector2d> driven, estimated;
                    for (const auto &p : accuracy.truth)
                        driven.emplace_back(p.p_world_base.x(), p.p_world_base.y());
                    for (const auto &p : robot.ekf.ekfTrajectory())
                        estimated.emplace_back(p.p_world_base.x(), p.p_world_base.y());
                    view.polyline(record.planned, 60, 90, 230, 2);
                    view.polyline(record.smoothed, 20, 170, 60, 2);
                    for (const auto &r : record.replanned)
                        view.polyline(r, 150, 60, 200, 2);
                    view.polyline(driven, 230, 120, 0, 1);
                    view.polyline(estimated, 0, 190, 200, 1);
                    if (summary.personCrossesPath)
                    {
                        const Eigen::Vector2d c = view.pixel(summary.personCrossing);
                        view.image.disc(c.x(), c.y(), 4, 200, 0, 200);
                    }
                    const Eigen::Vector2d s = view.pixel({record.start.x, record.start.y}), g = view.pixel(record.goal);
                    view.image.disc(s.x(), s.y(), 5, 0, 160, 0);
                    view.image.disc(g.x(), g.y(), 5, 230, 90, 0);
                    figures::Caption caption;
                    caption.title = title(summary.world, "top view after the run", robot.model);
                    caption.legend = figures::sliceLegend(slice.options, "at the camera's height");
                    caption.legend.push_back({"first planned path (2BIT*)", {60, 90, 230}});
                    caption.legend.push_back({"planned path, smoothed", {20, 170, 60}});
                    if (!record.replanned.empty())
                        caption.legend.push_back({"later legs and replans, smoothed", {150, 60, 200}});
                    caption.legend.push_back({"driven (ground truth)", {230, 120, 0}});
                    caption.legend.push_back({"EKF estimate", {0, 190, 200}});
                    if (summary.personCrossesPath)
                        caption.legend.push_back(
                            {"where the person's route crosses the path", {200, 0, 200}, Mark::Dot});
                    caption.legend.push_back({"start", {0, 160, 0}, Mark::Dot});
                    caption.legend.push_back({"goal", {230, 90, 0}, Mark::Dot});
                    caption.metresPerPixel = slice.resolution / view.scale;
                    caption.notes = {"north up; unknown space " + summary.unknown + "; " +
                                     (summary.goalReached ? std::string("goal reached") : summary.ending)};
                    return figures::annotate(view.image, caption);
                }

                RgbImage errorImage(const Accuracy &accuracy, const Robot &robot, const DemoSummary &summary)
                {
                    std::vector<std::pair<double, double>> e1, e2;
                    for (const auto &e : accuracy.ekf.errors)
                        e1.emplace_back(e.t, e.position);
                    for (const auto &e : accuracy.odometry.errors)
                        e2.emplace_back(e.t, e.position);
                    PlotAxes axes;
                    const RgbImage plot = errorPlot(e1, e2, &axes);
                    figures::Caption caption;
                    caption.title = title(summary.world, "position error against ground truth", robot.model);
                    caption.legend = {
                        {"EKF (odometry + IMU, gyro bias learned at standstill), RMSE " + fmt(summary.ekfRmse, 3) +
                             " m",
                         {30, 80, 220}},
                        {"wheel odometry alone, RMSE " + fmt(summary.odometryRmse, 3) + " m", {220, 40, 40}}};
                    caption.notes = {"x: simulated time, " + fmt(axes.tMin, 1) + " to " + fmt(axes.tMax, 1) +
                                         " s, grid every " + fmt(axes.tStep, 0) + " s",
                                     "y: position error, 0 to " + fmt(axes.eMax, 1) + " m, grid every " +
                                         fmt(axes.eStep, 1) + " m"};
                    return figures::annotate(plot, caption);
                }

                void writeDecisions(const std::string &file, const DemoSummary &summary, const DemoRecord &record)
                {
                    std::ofstream f(file);
                    for (const auto &d : summary.decisions)
                        f << d << '\n';
                    for (const auto &d : record.monitorLog)
                        f << "monitor: " << d << '\n';
                    for (const auto &d : record.collisionMonitorLog)
                        f << "collision monitor: " << d << '\n';
                }
            } // namespace

            void writeMappingSnapshot(const Robot &robot, const std::string &world, const std::string &outDir)
            {
                saveMap(*robot.tree, outDir + "/map_after_mapping.bt");
                const Slice slice = makeSlice(*robot.tree, sensorBand(robot.model));
                figures::Caption caption;
                caption.title = title(world, "2D slice of the map after the mapping drive", robot.model);
                caption.legend = figures::sliceLegend(slice.options, "at the camera's height");
                caption.metresPerPixel = slice.resolution / 4;
                caption.notes = {"north up; what a 2D planner at the camera's height would see"};
                writePng(outDir + "/slice_after_mapping.png", figures::annotate(renderSlice(slice, 4), caption));
            }

            void writeDemoOutputs(const Robot &robot, const DemoRecord &record, const Accuracy &accuracy,
                                  const std::string &outDir, DemoSummary &summary)
            {
                const std::string out = outDir + "/";
                auto wrote = [&](const std::string &name) { summary.files.push_back(out + name); };
                saveMap(*robot.tree, out + "map.bt");
                wrote("map.bt");
                const Slice slice = makeSlice(*robot.tree, sensorBand(robot.model));
                writeMapServer(slice, out + "slice.yaml");
                wrote("slice.yaml");
                wrote("slice.pgm");
                writeTum(out + "ground_truth.tum", robot.sim.groundTruth());
                wrote("ground_truth.tum");
                writeTum(out + "ekf.tum", robot.ekf.ekfTrajectory());
                wrote("ekf.tum");
                writeTum(out + "odometry.tum", robot.ekf.odometryTrajectory());
                wrote("odometry.tum");
                writePng(out + "top_view.png", topView(slice, record, accuracy, robot, summary));
                wrote("top_view.png");
                writePng(out + "ekf_error.png", errorImage(accuracy, robot, summary));
                wrote("ekf_error.png");
                writeDecisions(out + "decisions.log", summary, record);
                wrote("decisions.log");
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
