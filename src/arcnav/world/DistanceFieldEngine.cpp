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

#include "arcnav/world/DistanceFieldEngine.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <dynamicEDT3D/dynamicEDT3D.h>

#include "arcnav/common/Error.h"

namespace arcnav
{
    namespace
    {
        // dynamicEDT3D's bytes per cell: its dataCell (float, four ints, char, bool, padded) plus the bool grid.
        constexpr std::size_t edtBytesPerCell = 28 + 1;
        constexpr std::size_t maxWindowCells = std::size_t(1) << 27; // about 3.7 GiB while dynamicEDT3D runs
    }                                                                // namespace

    namespace
    {
        /** \brief One bit per voxel of the window (minKey, size) of the classified \e tree, in the engine's layout:
            set where an occupied leaf covers the voxel. Unknown space is either filled into the classified tree as
            occupied leaves or absent (free): only occupied leaves matter. Leaves can be large cubes; each is clipped
            to the window. */
        std::vector<std::uint64_t> obstacleBits(const octomap::OcTree &tree, const Eigen::Vector3i &minKey,
                                                const Eigen::Vector3i &size)
        {
            const std::size_t ny = std::size_t(size.y()), nz = std::size_t(size.z());
            std::vector<std::uint64_t> bits((std::size_t(size.x()) * ny * nz + 63) / 64, 0);
            octomap::OcTreeKey kmin, kmax;
            for (int i = 0; i < 3; ++i)
            {
                kmin[i] = octomap::key_type(minKey[i]);
                kmax[i] = octomap::key_type(minKey[i] + size[i] - 1);
            }
            const unsigned int depth = tree.getTreeDepth();
            for (auto it = tree.begin_leafs_bbx(kmin, kmax), end = tree.end_leafs_bbx(); it != end; ++it)
            {
                if (it->getLogOdds() <= 0.0f)
                    continue;
                const int cube = 1 << (depth - it.getDepth());
                const octomap::OcTreeKey k = it.getIndexKey();
                int lo[3], hi[3];
                for (int i = 0; i < 3; ++i)
                {
                    lo[i] = std::max(int(k[i]), minKey[i]) - minKey[i];
                    hi[i] = std::min(int(k[i]) + cube - 1, minKey[i] + size[i] - 1) - minKey[i];
                }
                for (int x = lo[0]; x <= hi[0]; ++x)
                    for (int y = lo[1]; y <= hi[1]; ++y)
                        for (int z = lo[2]; z <= hi[2]; ++z)
                        {
                            const std::size_t i = (std::size_t(x) * ny + std::size_t(y)) * nz + std::size_t(z);
                            bits[i >> 6] |= std::uint64_t(1) << (i & 63);
                        }
            }
            return bits;
        }
    } // namespace

    DistanceFieldEngine::DistanceFieldEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin,
                                             DistanceFieldOptions options)
        : CollisionEngine(std::move(map), std::move(body), margin)
    {
        const auto start = std::chrono::steady_clock::now();
        const octomap::OcTree &tree = *map_->tree();
        const double res = tree.getResolution();
        resolution_ = res;
        inverseResolution_ = 1.0 / res;

        double maxRadius = 0.0;
        for (const auto &s : body_.spheres())
            maxRadius = std::max(maxRadius, s.radius);
        maxDistance_ = options.maxDistance > 0.0 ? options.maxDistance : maxRadius + margin_ + 4 * res;

        Eigen::AlignedBox3d wanted;
        if (options.window)
            wanted = *options.window;
        else
        {
            const double pad = body_.boundingRadius() + margin_ + 2 * res;
            wanted = Eigen::AlignedBox3d(map_->bounds().min() - Eigen::Vector3d::Constant(pad),
                                         map_->bounds().max() + Eigen::Vector3d::Constant(pad));
        }
        if (wanted.isEmpty() || !wanted.min().allFinite() || !wanted.max().allFinite())
            throw Error("distance field", "window", "expected a non-empty box");

        octomap::OcTreeKey kmin, kmax;
        if (!tree.coordToKeyChecked(octomap::point3d(wanted.min().x(), wanted.min().y(), wanted.min().z()), kmin) ||
            !tree.coordToKeyChecked(octomap::point3d(wanted.max().x(), wanted.max().y(), wanted.max().z()), kmax))
            throw Error("distance field", "window", "expected a window inside the octree's addressable cube");
        for (int i = 0; i < 3; ++i)
        {
            minKey_[i] = kmin[i];
            size_[i] = int(kmax[i]) - int(kmin[i]) + 1;
        }
        const std::size_t cells = std::size_t(size_.x()) * size_.y() * size_.z();
        if (cells > maxWindowCells)
            throw Error("distance field", "window",
                        "expected at most 2^27 voxels (set DistanceFieldOptions::window to a smaller box), got " +
                            std::to_string(cells));
        const octomap::point3d wmin = tree.keyToCoord(kmin), wmax = tree.keyToCoord(kmax);
        window_ =
            Eigen::AlignedBox3d(Eigen::Vector3d(wmin.x(), wmin.y(), wmin.z()) - Eigen::Vector3d::Constant(res / 2),
                                Eigen::Vector3d(wmax.x(), wmax.y(), wmax.z()) + Eigen::Vector3d::Constant(res / 2));

        occupied_ = obstacleBits(tree, minKey_, size_);
        if (options.progress)
            options.progress("distance field", 0.2);

        // The occupancy grid, in dynamicEDT3D's layout (it takes ownership and frees it).
        const int nx = size_.x(), ny = size_.y(), nz = size_.z();
        bool ***grid = new bool **[nx];
        for (int x = 0; x < nx; ++x)
        {
            grid[x] = new bool *[ny];
            for (int y = 0; y < ny; ++y)
            {
                grid[x][y] = new bool[nz];
                for (int z = 0; z < nz; ++z)
                    grid[x][y][z] = occupiedCell(x, y, z);
            }
        }

        // dynamicEDT3D gives cells it does not reach maxCells^2: at least maxDistance after the correction.
        const int maxCells = int(std::ceil(maxDistance_ * inverseResolution_ + std::sqrt(3.0) + options.slackVoxels));
        reachCells_ = maxCells + 1;
        correction_ = std::sqrt(3.0) + options.slackVoxels;
        heightBand_ = options.heightBand;
        bounds_.resize(std::size_t(maxCells) * maxCells + 1);
        for (std::size_t sq = 0; sq < bounds_.size(); ++sq)
        {
            const double d = sq == 0 ? -correction_ : std::sqrt(double(sq)) - correction_;
            bounds_[sq] = float(std::min(d * resolution_, maxDistance_));
        }
        edt_ = std::make_unique<DynamicEDT3D>(maxCells * maxCells);
        edt_->initializeMap(nx, ny, nz, grid);
        edt_->update(false);
        if (options.progress)
            options.progress("distance field", 0.8);
        buildBytes_ = cells * edtBytesPerCell + std::size_t(nx) * ny * 2 * sizeof(void *);

        field_.resize(cells);
        refreshField(Eigen::Vector3i::Zero(), size_ - Eigen::Vector3i::Ones());
        if (!options.incremental)
            edt_.reset();
        buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (options.progress)
            options.progress("distance field", 1.0);
    }

    DistanceFieldEngine::~DistanceFieldEngine() = default;

    void DistanceFieldEngine::refreshField(const Eigen::Vector3i &lo, const Eigen::Vector3i &hi)
    {
        // Conservative distances, capped by the distance to the window's faces (nothing beyond is known; in a height
        // band nothing beyond the z faces matters). Squared cell distances are at most maxCells^2: their bounds come
        // from a table.
        const int band = heightBand_ ? std::numeric_limits<int>::max() / 2 : 0;
        const int nx = size_.x(), ny = size_.y(), nz = size_.z();
        for (int x = lo.x(); x <= hi.x(); ++x)
            for (int y = lo.y(); y <= hi.y(); ++y)
            {
                const int faceXY = std::min({x, y, nx - 1 - x, ny - 1 - y});
                float *out = field_.data() + (std::size_t(x) * ny + y) * nz;
                for (int z = lo.z(); z <= hi.z(); ++z)
                {
                    const int sq = edt_->getSQCellDistance(x, y, z);
                    const float bound = std::size_t(sq) < bounds_.size() ? bounds_[std::size_t(sq)] : bounds_.back();
                    const int face = std::min({faceXY, z + band, nz - 1 - z + band});
                    out[z] = std::min(bound, float(double(face) * resolution_));
                }
            }
    }

    std::size_t DistanceFieldEngine::update(const std::vector<VoxelChange> &changes)
    {
        if (!edt_)
            throw std::logic_error("DistanceFieldEngine::update: the engine was not built with "
                                   "DistanceFieldOptions::incremental");
        Eigen::Vector3i lo = size_, hi = Eigen::Vector3i::Constant(-1);
        std::size_t changed = 0;
        for (const VoxelChange &c : changes)
        {
            const Eigen::Vector3i v(int(c.key[0]) - minKey_.x(), int(c.key[1]) - minKey_.y(),
                                    int(c.key[2]) - minKey_.z());
            if ((v.array() < 0).any() || (v.array() >= size_.array()).any())
                continue;
            const std::size_t i = (std::size_t(v.x()) * size_.y() + v.y()) * size_.z() + v.z();
            const std::uint64_t bit = std::uint64_t(1) << (i & 63);
            if (bool(occupied_[i >> 6] & bit) == c.occupied)
                continue;
            occupied_[i >> 6] ^= bit;
            if (c.occupied)
                edt_->occupyCell(v.x(), v.y(), v.z());
            else
                edt_->clearCell(v.x(), v.y(), v.z());
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
            ++changed;
        }
        if (changed == 0)
            return 0;
        edt_->update(false);
        // A change moves distances only as far as dynamicEDT3D propagates it.
        const Eigen::Vector3i reach = Eigen::Vector3i::Constant(reachCells_);
        refreshField((lo - reach).cwiseMax(Eigen::Vector3i::Zero()),
                     (hi + reach).cwiseMin(size_ - Eigen::Vector3i::Ones()));
        return changed;
    }

    std::size_t DistanceFieldEngine::updateFrom(std::shared_ptr<const CollisionMap> map)
    {
        if (!map || map->resolution() != resolution_)
            throw std::invalid_argument(
                "DistanceFieldEngine::updateFrom: no map, or its resolution is not the field's");
        const std::vector<std::uint64_t> now = obstacleBits(*map->tree(), minKey_, size_);
        map_ = std::move(map);
        std::vector<VoxelChange> changes;
        const std::size_t ny = std::size_t(size_.y()), nz = std::size_t(size_.z());
        for (std::size_t w = 0; w < now.size(); ++w)
            for (std::uint64_t diff = now[w] ^ occupied_[w]; diff != 0; diff &= diff - 1)
            {
                const std::size_t i = 64 * w + std::size_t(__builtin_ctzll(diff));
                const std::size_t z = i % nz, y = (i / nz) % ny, x = i / (nz * ny);
                VoxelChange c;
                c.key =
                    octomap::OcTreeKey(octomap::key_type(minKey_.x() + int(x)), octomap::key_type(minKey_.y() + int(y)),
                                       octomap::key_type(minKey_.z() + int(z)));
                c.occupied = (now[w] >> (i & 63)) & 1u;
                changes.push_back(c);
            }
        return update(changes);
    }

    double DistanceFieldEngine::lowerBoundDistance(const Eigen::Vector3d &p) const
    {
        // The same discretisation as octomap's coordToKey: floor(p / resolution) + 2^15.
        const int x = int(std::floor(p.x() * inverseResolution_)) + 32768 - minKey_.x();
        const int y = int(std::floor(p.y() * inverseResolution_)) + 32768 - minKey_.y();
        const int z = int(std::floor(p.z() * inverseResolution_)) + 32768 - minKey_.z();
        if (x < 0 || y < 0 || z < 0 || x >= size_.x() || y >= size_.y() || z >= size_.z() || !p.allFinite())
            return -std::numeric_limits<double>::infinity();
        return field_[(std::size_t(x) * size_.y() + y) * size_.z() + z];
    }

    namespace
    {
        // FCL decides contact with its own tolerances; a sphere that clears a voxel by less than this is not free.
        constexpr double contactTolerance = 1e-4;
    } // namespace

    bool DistanceFieldEngine::refine(const Eigen::Vector3d &c, double reach) const
    {
        ++refined_;
        // Voxel x spans [(key - 2^15) * res, (key - 2^15 + 1) * res); window index i has key minKey + i.
        int lo[3], hi[3];
        for (int a = 0; a < 3; ++a)
        {
            lo[a] = int(std::floor((c[a] - reach) * inverseResolution_)) + 32768 - minKey_[a];
            hi[a] = int(std::floor((c[a] + reach) * inverseResolution_)) + 32768 - minKey_[a];
            if (lo[a] < 0 || hi[a] >= size_[a])
                return false; // the sphere reaches beyond the window: nothing known there
        }
        const double reach2 = reach * reach;
        for (int x = lo[0]; x <= hi[0]; ++x)
        {
            const double x0 = double(x + minKey_[0] - 32768) * resolution_;
            const double dx = std::max({x0 - c.x(), 0.0, c.x() - (x0 + resolution_)});
            for (int y = lo[1]; y <= hi[1]; ++y)
            {
                const double y0 = double(y + minKey_[1] - 32768) * resolution_;
                const double dy = std::max({y0 - c.y(), 0.0, c.y() - (y0 + resolution_)});
                const double dxy2 = dx * dx + dy * dy;
                if (dxy2 >= reach2)
                    continue;
                for (int z = lo[2]; z <= hi[2]; ++z)
                {
                    if (!occupiedCell(x, y, z))
                        continue;
                    const double z0 = double(z + minKey_[2] - 32768) * resolution_;
                    const double dz = std::max({z0 - c.z(), 0.0, c.z() - (z0 + resolution_)});
                    if (dxy2 + dz * dz < reach2)
                        return false;
                }
            }
        }
        return true;
    }

    bool DistanceFieldEngine::isSphereFree(const Eigen::Vector3d &centre, double radius) const
    {
        const double bound = lowerBoundDistance(centre);
        if (bound > radius + margin_ + contactTolerance)
            return true;
        if (bound == -std::numeric_limits<double>::infinity())
            return false;
        return refine(centre, radius + margin_ + contactTolerance);
    }

    bool DistanceFieldEngine::isFree(const Eigen::Isometry3d &T_world_body) const
    {
        // Cheap decisions first: every sphere the bound clears, then the undecided ones refined.
        const auto &spheres = body_.spheres();
        bool undecided = false;
        for (const auto &s : spheres)
        {
            const double bound = lowerBoundDistance(T_world_body * s.centre);
            if (bound > s.radius + margin_ + contactTolerance)
                continue;
            if (bound == -std::numeric_limits<double>::infinity() || bound < -2.0 * resolution_)
                return false; // outside the window, or the centre is inside an obstacle voxel
            undecided = true;
        }
        if (!undecided)
            return true;
        for (const auto &s : spheres)
            if (!isSphereFree(T_world_body * s.centre, s.radius))
                return false;
        return true;
    }

    double DistanceFieldEngine::clearance(const Eigen::Isometry3d &T_world_body) const
    {
        double best = std::numeric_limits<double>::infinity();
        for (const auto &s : body_.spheres())
            best = std::min(best, lowerBoundDistance(T_world_body * s.centre) - s.radius);
        return best;
    }
} // namespace arcnav
