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

#include "arcnav/mapping/Mapper.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>

#include "arcnav/common/Error.h"
#include "arcnav/common/Image.h"
#include "arcnav/mapping/DepthBeams.h"
#include "arcnav/mapping/ScanVoxels.h"

namespace arcnav
{
    void SensorModel::validate() const
    {
        auto check = [](bool ok, const char *field, const char *expected)
        {
            if (!ok)
                throw Error("sensor model", field, expected);
        };
        check(resolution > 0.0 && std::isfinite(resolution), "resolution", "expected a positive voxel size in metres");
        check(probHit > 0.5 && probHit < 1.0, "probHit", "expected a probability in (0.5, 1)");
        check(probMiss > 0.0 && probMiss < 0.5, "probMiss", "expected a probability in (0, 0.5)");
        check(clampMin > 0.0 && clampMin < clampMax && clampMax < 1.0, "clamping",
              "expected 0 < clampMin < clampMax < 1");
        check(occupancyThreshold > 0.0 && occupancyThreshold < 1.0, "occupancyThreshold",
              "expected a probability in (0, 1)");
        check(std::isfinite(maxRange), "maxRange", "expected a finite range in metres (negative: unlimited)");
        check(std::isfinite(groundFilterDistance), "groundFilterDistance",
              "expected a finite distance in metres (negative: no ground filter)");
        check(std::isfinite(groundHeight), "groundHeight", "expected a finite floor height in metres");
    }

    std::shared_ptr<octomap::OcTree> makeMap(const SensorModel &model)
    {
        model.validate();
        auto tree = std::make_shared<octomap::OcTree>(model.resolution);
        tree->setProbHit(model.probHit);
        tree->setProbMiss(model.probMiss);
        tree->setClampingThresMin(model.clampMin);
        tree->setClampingThresMax(model.clampMax);
        tree->setOccupancyThres(model.occupancyThreshold);
        return tree;
    }

    Eigen::Isometry3d toIsometry(const octomap::pose6d &pose)
    {
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        const auto &q = pose.rot();
        T.linear() = Eigen::Quaterniond(q.u(), q.x(), q.y(), q.z()).normalized().toRotationMatrix();
        T.translation() = Eigen::Vector3d(pose.x(), pose.y(), pose.z());
        return T;
    }

    Mapper::Mapper(octomap::OcTree &tree, SensorModel model)
        : tree_(tree), model_(model), voxels_(std::make_unique<ScanVoxels>())
    {
        model_.resolution = tree.getResolution();
        model_.validate();
        tree_.setProbHit(model_.probHit);
        tree_.setProbMiss(model_.probMiss);
        tree_.setClampingThresMin(model_.clampMin);
        tree_.setClampingThresMax(model_.clampMax);
        tree_.setOccupancyThres(model_.occupancyThreshold);
    }

    Mapper::~Mapper() = default;

    InsertStats Mapper::insertPointCloud(const PointCloud &points_sensor, const Eigen::Isometry3d &T_world_sensor)
    {
        std::vector<octomap::point3d> world;
        world.reserve(points_sensor.size());
        for (const auto &p : points_sensor)
        {
            const Eigen::Vector3d w = T_world_sensor * p;
            if (w.allFinite())
                world.emplace_back(float(w.x()), float(w.y()), float(w.z()));
        }
        const Eigen::Vector3d o = T_world_sensor.translation();
        return insertWorldPoints(world, octomap::point3d(float(o.x()), float(o.y()), float(o.z())));
    }

    InsertStats Mapper::insertPointCloud(const octomap::Pointcloud &points_sensor,
                                         const Eigen::Isometry3d &T_world_sensor)
    {
        PointCloud points;
        points.reserve(points_sensor.size());
        for (const auto &p : points_sensor)
            points.emplace_back(p.x(), p.y(), p.z());
        return insertPointCloud(points, T_world_sensor);
    }

    InsertStats Mapper::insertDepthImage(const DepthImage &image, const Intrinsics &intrinsics,
                                         const Eigen::Isometry3d &T_world_sensor, const DepthInsertOptions &options)
    {
        options.validate();
        if (options.clearStride > 0 && !(model_.maxRange > 0.0))
            throw Error("depth insertion", "clearStride",
                        "expected a positive sensor max range for max-range clearing");
        // Twice the max range: every clearing beam is cut to the max range, so each clears up to it.
        const DepthBeams beams = depthBeams(image, intrinsics, T_world_sensor, options, tree_, 2.0 * model_.maxRange);
        const Eigen::Vector3d o = T_world_sensor.translation();
        InsertStats stats =
            insertWorldPoints(beams.ends_world, octomap::point3d(float(o.x()), float(o.y()), float(o.z())));
        stats.pixels = beams.pixels;
        return stats;
    }

    InsertStats Mapper::insertScanGraph(const octomap::ScanGraph &graph, const Progress &progress)
    {
        InsertStats total;
        std::size_t done = 0;
        for (auto it = graph.begin(); it != graph.end(); ++it)
        {
            const InsertStats s = insertPointCloud(*(*it)->scan, toIsometry((*it)->pose));
            total.beams += s.beams;
            total.freeVoxels += s.freeVoxels;
            total.occupiedVoxels += s.occupiedVoxels;
            if (progress)
                progress("scan graph", static_cast<double>(++done) / static_cast<double>(graph.size()));
        }
        return total;
    }

    namespace
    {
        /** The beams of one scan: where each ends (its point, or the point at max range along a longer beam),
            whether it ends in an obstacle or on the floor, and the key box around the sensor and every end. */
        struct Beams
        {
            std::vector<octomap::point3d> ends;
            std::vector<bool> hit, ground;
            octomap::OcTreeKey lo, hi;
            std::size_t groundBeams{0};
        };

        Beams beamEnds(const octomap::OcTree &tree, const SensorModel &model,
                       const std::vector<octomap::point3d> &points, const octomap::point3d &origin)
        {
            Beams b;
            b.ends.resize(points.size());
            b.hit.resize(points.size());
            b.ground.resize(points.size());
            if (!tree.coordToKeyChecked(origin, b.lo))
                throw Error("point cloud", "sensor origin",
                            "expected a sensor origin inside the map's addressable cube");
            b.hi = b.lo;
            const double maxRange = model.maxRange;
            const bool filterGround = model.groundFilterDistance >= 0.0;
            octomap::OcTreeKey key;
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                const octomap::point3d &p = points[i];
                if (maxRange < 0.0 || (p - origin).norm() <= maxRange)
                {
                    b.ends[i] = p;
                    b.ground[i] = filterGround && std::abs(p.z() - model.groundHeight) <= model.groundFilterDistance;
                    b.hit[i] = !b.ground[i];
                    b.groundBeams += b.ground[i] ? 1 : 0;
                }
                else
                {
                    b.ends[i] = origin + (p - origin).normalized() * float(maxRange);
                    b.hit[i] = false;
                }
                if (tree.coordToKeyChecked(b.ends[i], key))
                    for (int a = 0; a < 3; ++a)
                    {
                        b.lo[a] = std::min(b.lo[a], key[a]);
                        b.hi[a] = std::max(b.hi[a], key[a]);
                    }
            }
            return b;
        }

    } // namespace

    InsertStats Mapper::insertWorldPoints(const std::vector<octomap::point3d> &points, const octomap::point3d &origin)
    {
        InsertStats stats;
        stats.beams = points.size();
        const Beams beams = beamEnds(tree_, model_, points, origin);
        stats.groundBeams = beams.groundBeams;
        ScanVoxels &voxels = *voxels_;
        voxels.reset(tree_, beams.lo, beams.hi);
        octomap::OcTreeKey key;
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            voxels.castFree(origin, beams.ends[i]);
            // A floor return's end voxel is seen free too (unless another beam hits an obstacle there).
            if (beams.ground[i] && tree_.coordToKeyChecked(beams.ends[i], key))
                voxels.markFree(key);
            else if (beams.hit[i] && tree_.coordToKeyChecked(beams.ends[i], key))
                voxels.markOccupied(key);
        }
        voxels.apply(tree_, stats.freeVoxels, stats.occupiedVoxels, changes_);
        return stats;
    }

    namespace
    {
        DepthImage readPfm(const std::string &path)
        {
            std::ifstream in(path, std::ios::binary);
            if (!in)
                throw Error(path, "file", "cannot open (missing or unreadable)");
            std::string magic;
            int width = 0, height = 0;
            double scale = 0.0;
            in >> magic >> width >> height >> scale;
            if (magic != "Pf")
                throw Error(path, "magic", "expected a single-channel PFM ('Pf') of float metres");
            if (!in || width <= 0 || height <= 0 || width > 100000 || height > 100000 || scale == 0.0)
                throw Error(path, "header", "expected 'Pf', width, height and a non-zero scale");
            in.get(); // the single whitespace before the data
            // The data must be there before the image is allocated: a header may claim 100000 x 100000 pixels.
            const std::streampos dataStart = in.tellg();
            in.seekg(0, std::ios::end);
            const std::streamoff available = in.tellg() - dataStart;
            in.seekg(dataStart);
            if (available < std::streamoff(width) * height * std::streamoff(sizeof(float)))
                throw Error(path, "data",
                            "expected " + std::to_string(height) + " rows of " + std::to_string(width) +
                                " floats (file truncated)");
            DepthImage image;
            image.width = width;
            image.height = height;
            image.metres.resize(std::size_t(width) * height);
            std::vector<float> row(width);
            const bool swap = scale > 0.0; // positive scale: big-endian data
            for (int y = 0; y < height; ++y)
            {
                if (!in.read(reinterpret_cast<char *>(row.data()), std::streamsize(width * sizeof(float))))
                    throw Error(path, "data",
                                "expected " + std::to_string(height) + " rows of " + std::to_string(width) +
                                    " floats (file truncated)");
                for (int x = 0; x < width; ++x)
                {
                    float v = row[x];
                    if (swap)
                    {
                        std::uint32_t b;
                        std::memcpy(&b, &v, 4);
                        b = __builtin_bswap32(b);
                        std::memcpy(&v, &b, 4);
                    }
                    // PFM rows run bottom to top.
                    image.metres[std::size_t(height - 1 - y) * width + x] = v;
                }
            }
            return image;
        }
    } // namespace

    DepthImage readDepthImage(const std::string &path, double pngScale)
    {
        if (!(pngScale > 0.0) || !std::isfinite(pngScale))
            throw Error(path, "depth scale", "expected a positive number of metres per PNG unit");
        std::string lower = path;
        for (auto &c : lower)
            c = char(std::tolower(static_cast<unsigned char>(c)));
        if (lower.size() >= 4 && lower.compare(lower.size() - 4, 4, ".pfm") == 0)
            return readPfm(path);
        const Gray16Image png = readPng16(path);
        DepthImage image;
        image.width = png.width;
        image.height = png.height;
        image.metres.resize(png.pixels.size());
        for (std::size_t i = 0; i < png.pixels.size(); ++i)
            image.metres[i] = float(png.pixels[i] * pngScale);
        return image;
    }

    namespace
    {
        // Walks a ScanGraph binary file with bounds checks so octomap never reads past its end.
        void validateScanGraph(const std::string &path, const std::string &data)
        {
            std::size_t pos = 0;
            auto need = [&](std::size_t n, const std::string &field)
            {
                if (data.size() - pos < n)
                    throw Error(path, field, "expected more data (file truncated or not an OctoMap scan graph)");
            };
            auto u32 = [&](const std::string &field)
            {
                need(4, field);
                std::uint32_t v;
                std::memcpy(&v, data.data() + pos, 4);
                pos += 4;
                return v;
            };
            auto vector = [&](std::uint32_t dim, const std::string &field)
            {
                if (u32(field) != dim)
                    throw Error(path, field, "expected a " + std::to_string(dim) + "-vector (not a scan graph)");
                need(8 * dim, field);
                for (std::uint32_t i = 0; i < dim; ++i)
                {
                    double v;
                    std::memcpy(&v, data.data() + pos, 8);
                    if (!std::isfinite(v))
                        throw Error(path, field, "expected finite numbers");
                    pos += 8;
                }
            };
            const std::uint32_t nodes = u32("node count");
            if (nodes > data.size() / 80)
                throw Error(path, "node count", "expected at most one node per 80 bytes (not an OctoMap scan graph)");
            for (std::uint32_t n = 0; n < nodes; ++n)
            {
                const std::string node = "node " + std::to_string(n);
                const std::uint32_t points = u32(node + " point count");
                if (points > (data.size() - pos) / 28)
                    throw Error(path, node + " point count",
                                "expected no more points than the file holds (file truncated or not a scan graph)");
                for (std::uint32_t i = 0; i < points; ++i)
                    vector(3, node + " point");
                vector(3, node + " position");
                vector(4, node + " orientation");
                u32(node + " id");
            }
            const std::uint32_t edges = u32("edge count");
            if (edges > (data.size() - pos) / 80)
                throw Error(path, "edge count", "expected no more edges than the file holds");
            for (std::uint32_t e = 0; e < edges; ++e)
            {
                const std::string edge = "edge " + std::to_string(e);
                u32(edge + " first id");
                u32(edge + " second id");
                vector(3, edge + " position");
                vector(4, edge + " orientation");
                need(8, edge + " weight");
                pos += 8;
            }
        }
    } // namespace

    DepthFrameCheck checkDepthFrame(const DepthImage &image, double maxRange)
    {
        DepthFrameCheck c;
        c.pixels = image.metres.size();
        const bool limited = maxRange > 0.0;
        for (const float d : image.metres)
        {
            if (std::isnan(d) || (std::isfinite(d) && d <= 0.0f))
                ++c.noData;
            else if (limited && std::isfinite(d) && double(d) > maxRange)
                ++c.beyondRange;
        }
        return c;
    }

    std::unique_ptr<octomap::ScanGraph> readScanGraph(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Error(path, "file", "cannot open (missing or unreadable)");
        std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        validateScanGraph(path, data);
        in.clear();
        in.seekg(0);
        auto graph = std::make_unique<octomap::ScanGraph>();
        graph->readBinary(in);
        if (graph->size() == 0)
            throw Error(path, "nodes", "expected at least one scan in the graph");
        return graph;
    }
} // namespace arcnav
