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
#include <unordered_set>

#include "arcnav/common/Error.h"
#include "arcnav/common/Image.h"
#include "arcnav/mapping/DepthBeams.h"
#include "arcnav/mapping/RayCast.h"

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

    namespace
    {
        // castRay() specialised for the dense scratch grid: the same DDA steps and stopping rules (so the same voxels
        // as OcTree::computeRayKeys), with the grid index advanced alongside the key, the key compared as one
        // integer, and the next axis chosen once per step (the smallest tMax is also what the end test needs).
        template <typename Visit>
        void castRayDense(const octomap::OcTree &tree, const octomap::point3d &origin, const octomap::point3d &end,
                          const octomap::OcTreeKey &lo, std::size_t sy, std::size_t sz, Visit &&visit)
        {
            octomap::OcTreeKey key, endKey;
            if (!tree.coordToKeyChecked(origin, key) || !tree.coordToKeyChecked(end, endKey) || key == endKey)
                return;
            auto pack = [](const octomap::OcTreeKey &k)
            { return std::uint64_t(k[0]) | (std::uint64_t(k[1]) << 16) | (std::uint64_t(k[2]) << 32); };
            std::uint64_t packed = pack(key);
            const std::uint64_t packedEnd = pack(endKey);
            std::int64_t index =
                (std::int64_t(key[0] - lo[0]) * std::int64_t(sy) + std::int64_t(key[1] - lo[1])) * std::int64_t(sz) +
                std::int64_t(key[2] - lo[2]);
            visit(std::size_t(index), packed);

            octomap::point3d direction = end - origin;
            const float length = float(direction.norm());
            direction /= length;
            const double resolution = tree.getResolution();
            int step[3];
            double tMax[3], tDelta[3];
            std::int64_t indexStep[3], packedStep[3];
            const std::int64_t stride[3] = {std::int64_t(sy * sz), std::int64_t(sz), 1};
            for (unsigned int i = 0; i < 3; ++i)
            {
                step[i] = direction(i) > 0.0 ? 1 : direction(i) < 0.0 ? -1 : 0;
                indexStep[i] = step[i] * stride[i];
                packedStep[i] = std::int64_t(step[i]) * (std::int64_t(1) << (16 * i));
                if (step[i] != 0)
                {
                    double border = tree.keyToCoord(key[i]);
                    border += float(step[i] * resolution * 0.5);
                    tMax[i] = (border - origin(i)) / direction(i);
                    tDelta[i] = resolution / std::fabs(direction(i));
                }
                else
                {
                    tMax[i] = std::numeric_limits<double>::max();
                    tDelta[i] = std::numeric_limits<double>::max();
                }
            }
            // The stepping loop keeps tMax in registers and picks the axis with selects rather than branches (the
            // comparisons are unpredictable). The choice is octomap's: x if tMax.x < tMax.y and < tMax.z, y if
            // tMax.y <= tMax.x and < tMax.z, z otherwise.
            double t0 = tMax[0], t1 = tMax[1], t2 = tMax[2];
            const double d0 = tDelta[0], d1 = tDelta[1], d2 = tDelta[2];
            const double limit = length;
            while (true)
            {
                const bool xy = t0 < t1;
                const bool notZ = (xy ? t0 : t1) < t2;
                const bool s0 = xy && notZ, s1 = !xy && notZ, s2 = !notZ;
                packed += (s0 ? std::uint64_t(packedStep[0]) : 0) + (s1 ? std::uint64_t(packedStep[1]) : 0) +
                          (s2 ? std::uint64_t(packedStep[2]) : 0);
                index += (s0 ? indexStep[0] : 0) + (s1 ? indexStep[1] : 0) + (s2 ? indexStep[2] : 0);
                t0 += s0 ? d0 : 0.0;
                t1 += s1 ? d1 : 0.0;
                t2 += s2 ? d2 : 0.0;
                if (packed == packedEnd)
                    return;
                if (std::min(std::min(t0, t1), t2) > limit)
                    return;
                visit(std::size_t(index), packed);
            }
        }

        // OcTree::updateNode(key, update, lazy = true) without its second descent: octomap first searches the key
        // (to skip voxels already at the clamping bound) and then descends again to update. Here one descent does
        // both, with octomap's rules: a pruned leaf on the way is expanded, a missing child is created, and a leaf
        // already at the bound in the update's direction is left alone. The root must exist.
        void lazyUpdate(octomap::OcTree &tree, const octomap::OcTreeKey &key, float update)
        {
            const float clampMin = tree.getClampingThresMinLog(), clampMax = tree.getClampingThresMaxLog();
            auto saturated = [&](const octomap::OcTreeNode *n)
            { return (update >= 0 && n->getLogOdds() >= clampMax) || (update <= 0 && n->getLogOdds() <= clampMin); };
            const int depth = int(tree.getTreeDepth());
            octomap::OcTreeNode *node = tree.getRoot();
            bool justCreated = false;
            for (int d = 0; d < depth; ++d)
            {
                const unsigned int pos = octomap::computeChildIdx(key, depth - 1 - d);
                if (!tree.nodeChildExists(node, pos))
                {
                    if (!tree.nodeHasChildren(node) && !justCreated)
                    {
                        if (saturated(node))
                            return; // a pruned leaf at the bound: octomap's search() would stop here too
                        tree.expandNode(node);
                        justCreated = false;
                    }
                    else
                    {
                        tree.createNodeChild(node, pos);
                        justCreated = true;
                    }
                }
                else
                    justCreated = false;
                node = tree.getNodeChild(node, pos);
            }
            if (!justCreated && saturated(node))
                return;
            tree.updateNodeLogOdds(node, update);
        }
    } // namespace

    Mapper::Mapper(octomap::OcTree &tree, SensorModel model) : tree_(tree), model_(model)
    {
        model_.resolution = tree.getResolution();
        model_.validate();
        tree_.setProbHit(model_.probHit);
        tree_.setProbMiss(model_.probMiss);
        tree_.setClampingThresMin(model_.clampMin);
        tree_.setClampingThresMax(model_.clampMax);
        tree_.setOccupancyThres(model_.occupancyThreshold);
    }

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

        /** The distinct voxels one scan updates, each listed once as free or occupied: a dense scratch grid over
            the beams' key box (1 byte a voxel: 1 free, 2 occupied), or hash sets when that box is too large. */
        class ScanVoxels
        {
        public:
            ScanVoxels(const octomap::OcTree &tree, const Beams &beams, std::vector<std::uint8_t> &scratch,
                       std::vector<octomap::OcTreeKey> &free, std::vector<octomap::OcTreeKey> &occupied)
                : tree_(tree), lo_(beams.lo), sy_(std::size_t(beams.hi[1] - lo_[1]) + 1),
                  sz_(std::size_t(beams.hi[2] - lo_[2]) + 1), scratch_(scratch), free_(free), occupied_(occupied)
            {
                const std::size_t sx = std::size_t(beams.hi[0] - lo_[0]) + 1;
                dense_ = sx * sy_ * sz_ <= (std::size_t(1) << 27);
                if (dense_)
                    scratch_.assign(sx * sy_ * sz_, 0);
                free_.clear();
                occupied_.clear();
            }

            /** The voxels the beam from \e origin to \e end traverses (not its end voxel) are free. */
            void castFree(const octomap::point3d &origin, const octomap::point3d &end)
            {
                if (dense_)
                    castRayDense(tree_, origin, end, lo_, sy_, sz_,
                                 [&](std::size_t at, std::uint64_t packed)
                                 {
                                     std::uint8_t &c = scratch_[at];
                                     if (c == 0)
                                     {
                                         c = 1;
                                         free_.emplace_back(std::uint16_t(packed), std::uint16_t(packed >> 16),
                                                            std::uint16_t(packed >> 32));
                                     }
                                 });
                else
                    castRay(tree_, origin, end,
                            [&](const octomap::OcTreeKey &k)
                            {
                                if (freeSet_.insert(k).second)
                                    free_.push_back(k);
                            });
            }

            void markFree(const octomap::OcTreeKey &key)
            {
                if (!dense_)
                {
                    if (freeSet_.insert(key).second)
                        free_.push_back(key);
                    return;
                }
                std::uint8_t &c = scratch_[index(key)];
                if (c == 0)
                {
                    c = 1;
                    free_.push_back(key);
                }
            }

            void markOccupied(const octomap::OcTreeKey &key)
            {
                if (!dense_)
                {
                    if (occupiedSet_.insert(key).second)
                        occupied_.push_back(key);
                    return;
                }
                std::uint8_t &c = scratch_[index(key)];
                if (c != 2)
                {
                    c = 2;
                    occupied_.push_back(key);
                }
            }

            bool occupied(const octomap::OcTreeKey &key) const
            {
                return dense_ ? scratch_[index(key)] == 2 : occupiedSet_.count(key) > 0;
            }

        private:
            std::size_t index(const octomap::OcTreeKey &k) const
            {
                return (std::size_t(k[0] - lo_[0]) * sy_ + std::size_t(k[1] - lo_[1])) * sz_ +
                       std::size_t(k[2] - lo_[2]);
            }

            const octomap::OcTree &tree_;
            const octomap::OcTreeKey lo_;
            const std::size_t sy_, sz_;
            bool dense_{false};
            std::vector<std::uint8_t> &scratch_;
            std::vector<octomap::OcTreeKey> &free_, &occupied_;
            std::unordered_set<octomap::OcTreeKey, octomap::OcTreeKey::KeyHash> freeSet_, occupiedSet_;
        };

        /** Occupied wins over free; the updates are lazy and the inner nodes are recomputed once. */
        void applyUpdates(octomap::OcTree &tree, const ScanVoxels &voxels, const std::vector<octomap::OcTreeKey> &free,
                          const std::vector<octomap::OcTreeKey> &occupied, InsertStats &stats)
        {
            const float missLog = tree.getProbMissLog(), hitLog = tree.getProbHitLog();
            auto update = [&tree](const octomap::OcTreeKey &k, float logOdds)
            {
                if (tree.getRoot() == nullptr)
                    tree.updateNode(k, logOdds, true); // creates the root
                else
                    lazyUpdate(tree, k, logOdds);
            };
            for (const auto &k : free)
            {
                if (!voxels.occupied(k))
                {
                    update(k, missLog);
                    ++stats.freeVoxels;
                }
            }
            for (const auto &k : occupied)
            {
                update(k, hitLog);
                ++stats.occupiedVoxels;
            }
            tree.updateInnerOccupancy();
        }
    } // namespace

    InsertStats Mapper::insertWorldPoints(const std::vector<octomap::point3d> &points, const octomap::point3d &origin)
    {
        InsertStats stats;
        stats.beams = points.size();
        const Beams beams = beamEnds(tree_, model_, points, origin);
        stats.groundBeams = beams.groundBeams;
        ScanVoxels voxels(tree_, beams, scratch_, free_, occupied_);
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
        applyUpdates(tree_, voxels, free_, occupied_, stats);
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
