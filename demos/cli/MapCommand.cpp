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

// arcnav map: depth images, point clouds and scan graphs into an OctoMap (.bt / .ot).

#include <chrono>
#include <iostream>
#include <memory>

#include "Commands.h"
#include "arcnav/common/Error.h"
#include "arcnav/mapping/MapIO.h"
#include "arcnav/mapping/Mapper.h"

namespace arcnav_cli
{
    namespace
    {
        struct MapOptions
        {
            std::string output;
            std::vector<std::string> depths, depthPoses, clouds, cloudPoses;
            std::string graph, intrinsics;
            double depthScale{0.001};
            arcnav::DepthInsertOptions depth; ///< stride, discretising, max-range clearing of the depth images
            arcnav::SensorModel model;
        };

        // "x y z qx qy qz qw" or "x y z" (identity rotation) into a pose.
        Eigen::Isometry3d parsePose(const std::string &text, const std::string &what)
        {
            const auto v = parseNumbers(text, what);
            if (v.size() != 3 && v.size() != 7)
                throw arcnav::Error(what, "pose",
                                    "expected 'x y z' or 'x y z qx qy qz qw', got " + std::to_string(v.size()) +
                                        " numbers");
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
            if (v.size() == 7)
            {
                Eigen::Quaterniond q(v[6], v[3], v[4], v[5]);
                if (q.norm() < 1e-9)
                    throw arcnav::Error(what, "quaternion", "expected a non-zero quaternion");
                T.linear() = q.normalized().toRotationMatrix();
            }
            return T;
        }

        /** The depth images' intrinsics (none without --depth), every input count and option checked. */
        arcnav::Intrinsics checkInputs(const MapOptions &o)
        {
            if (o.depths.empty() && o.clouds.empty() && o.graph.empty())
                throw arcnav::Error("arguments", "input", "expected at least one --depth, --cloud or --graph");
            if (o.depthPoses.size() != o.depths.size())
                throw arcnav::Error("--depth-pose", "count",
                                    "expected one pose per --depth image (" + std::to_string(o.depths.size()) +
                                        "), got " + std::to_string(o.depthPoses.size()));
            if (!o.cloudPoses.empty() && o.cloudPoses.size() != o.clouds.size())
                throw arcnav::Error("--cloud-pose", "count",
                                    "expected none or one pose per --cloud (" + std::to_string(o.clouds.size()) + ")");
            arcnav::Intrinsics K;
            if (!o.depths.empty())
            {
                if (o.depth.clearStride > 0 && !(o.model.maxRange > 0.0))
                    throw arcnav::Error("--clear-stride", "max range",
                                        "expected a positive --max-range to clear up to");
                const auto k = parseNumbers(o.intrinsics, "--intrinsics");
                if (k.size() != 4)
                    throw arcnav::Error("--intrinsics", "values", "expected fx,fy,cx,cy (pixels)");
                K = {k[0], k[1], k[2], k[3]};
                if (!(K.fx > 0) || !(K.fy > 0))
                    throw arcnav::Error("--intrinsics", "fx/fy", "expected positive focal lengths");
            }
            return K;
        }

        void run(const MapOptions &o)
        {
            const arcnav::Intrinsics K = checkInputs(o);
            // Parse every pose before the long work starts.
            std::vector<Eigen::Isometry3d> depthPoses, cloudPoses;
            for (const auto &p : o.depthPoses)
                depthPoses.push_back(parsePose(p, "--depth-pose"));
            for (const auto &p : o.cloudPoses)
                cloudPoses.push_back(parsePose(p, "--cloud-pose"));

            auto tree = arcnav::makeMap(o.model);
            arcnav::Mapper mapper(*tree, o.model);
            const auto start = std::chrono::steady_clock::now();
            std::size_t beams = 0;
            const std::size_t total = o.depths.size() + o.clouds.size();
            std::size_t done = 0;
            for (std::size_t i = 0; i < o.depths.size(); ++i)
            {
                const auto image = arcnav::readDepthImage(o.depths[i], o.depthScale);
                beams += mapper.insertDepthImage(image, K, depthPoses[i], o.depth).beams;
                progress("inserting", double(++done) / total);
            }
            for (std::size_t i = 0; i < o.clouds.size(); ++i)
            {
                const auto cloud = arcnav::loadPointCloud(o.clouds[i]);
                beams +=
                    mapper.insertPointCloud(cloud, cloudPoses.empty() ? Eigen::Isometry3d::Identity() : cloudPoses[i])
                        .beams;
                progress("inserting", double(++done) / total);
            }
            if (!o.graph.empty())
            {
                const auto graph = arcnav::readScanGraph(o.graph);
                beams += mapper.insertScanGraph(*graph, progress).beams;
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            tree->prune();
            arcnav::saveMap(*tree, o.output);
            const auto info = arcnav::mapInfo(*tree);
            std::cout << "wrote " << o.output << ": " << beams << " beams read and inserted in " << seconds << " s, "
                      << info.leaves << " leaves (" << info.occupiedLeaves << " occupied), resolution "
                      << info.resolution << " m\n";
        }
    } // namespace

    void registerMap(CLI::App &app)
    {
        auto o = std::make_shared<MapOptions>();
        CLI::App *sub = app.add_subcommand("map", "Build an OctoMap from depth images, point clouds or a scan graph");
        sub->add_option("-o,--output", o->output, "Map to write (.bt or .ot)")->required();
        sub->add_option("--depth", o->depths, "Depth image: 16-bit PNG (units set by --depth-scale) or PFM (float m)")
            ->check(CLI::ExistingFile);
        sub->add_option("--depth-pose", o->depthPoses, "Optical-frame pose per depth image: 'x y z qx qy qz qw'");
        sub->add_option("--intrinsics", o->intrinsics, "Pinhole intrinsics for depth images: fx,fy,cx,cy (pixels)");
        sub->add_option("--depth-scale", o->depthScale, "Metres per PNG depth unit")
            ->capture_default_str()
            ->check(CLI::PositiveNumber);
        sub->add_option("--depth-stride", o->depth.stride,
                        "Insert every n-th pixel and row of each depth image (arcnav demo: --map-stride)")
            ->capture_default_str()
            ->check(CLI::PositiveNumber);
        sub->add_flag("--discretise", o->depth.discretise,
                      "Cast one beam per end voxel of a depth image, to its centre (arcnav demo does)");
        sub->add_option("--clear-stride", o->depth.clearStride,
                        "Depth pixels without a return within range (+inf, PFM) clear up to --max-range, at every "
                        "n-th pixel and row; 0: off (arcnav demo: 2, 1 with --short)")
            ->capture_default_str()
            ->check(CLI::NonNegativeNumber);
        sub->add_option("--cloud", o->clouds, "Point cloud: .ply, .pcd or 'x y z' text, optionally .gz/.bz2")
            ->check(CLI::ExistingFile);
        sub->add_option("--cloud-pose", o->cloudPoses, "Sensor pose per cloud: 'x y z [qx qy qz qw]' (default origin)");
        sub->add_option("--graph", o->graph, "OctoMap scan graph (.graph)")->check(CLI::ExistingFile);
        sub->add_option("-r,--resolution", o->model.resolution, "Voxel size (m)")
            ->capture_default_str()
            ->check(CLI::PositiveNumber);
        sub->add_option("--max-range", o->model.maxRange, "Beam range cap (m); negative: unlimited")
            ->capture_default_str();
        sub->add_option("--ground-filter", o->model.groundFilterDistance,
                        "Returns within this distance (m) of the floor plane only clear space; negative: off")
            ->capture_default_str();
        sub->add_option("--ground-height", o->model.groundHeight, "Height (m) of the floor plane of --ground-filter")
            ->capture_default_str();
        sub->add_option("--prob-hit", o->model.probHit, "Sensor model hit probability")
            ->capture_default_str()
            ->check(CLI::Range(0.5, 1.0));
        sub->add_option("--prob-miss", o->model.probMiss, "Sensor model miss probability")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 0.5));
        sub->add_option("--clamp-min", o->model.clampMin, "Lower clamping probability")->capture_default_str();
        sub->add_option("--clamp-max", o->model.clampMax, "Upper clamping probability")->capture_default_str();
        sub->callback([o] { run(*o); });
    }
} // namespace arcnav_cli
