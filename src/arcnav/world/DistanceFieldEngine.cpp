/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

#include "arcnav/world/DistanceFieldEngine.h"

#include <chrono>
#include <cmath>
#include <limits>

#include <dynamicEDT3D/dynamicEDT3D.h>

#include "arcnav/Error.h"

namespace arcnav
{
    namespace
    {
        // dynamicEDT3D's bytes per cell: its dataCell (float, four ints, char, bool, padded) plus the bool grid.
        constexpr std::size_t edtBytesPerCell = 28 + 1;
        constexpr std::size_t maxWindowCells = std::size_t(1) << 30;
    }  // namespace

    DistanceFieldEngine::DistanceFieldEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin,
                                             DistanceFieldOptions options)
      : CollisionEngine(std::move(map), std::move(body), margin)
    {
        const auto start = std::chrono::steady_clock::now();
        const octomap::OcTree &tree = *map_->tree();
        const double res = tree.getResolution();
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
            throw Error("distance field", "window", "expected at most 2^30 voxels, got " + std::to_string(cells));
        const octomap::point3d wmin = tree.keyToCoord(kmin), wmax = tree.keyToCoord(kmax);
        window_ = Eigen::AlignedBox3d(Eigen::Vector3d(wmin.x(), wmin.y(), wmin.z()) - Eigen::Vector3d::Constant(res / 2),
                                      Eigen::Vector3d(wmax.x(), wmax.y(), wmax.z()) + Eigen::Vector3d::Constant(res / 2));

        // The occupancy grid, in dynamicEDT3D's layout (it takes ownership and frees it).
        const int nx = size_.x(), ny = size_.y(), nz = size_.z();
        bool ***grid = new bool **[nx];
        for (int x = 0; x < nx; ++x)
        {
            grid[x] = new bool *[ny];
            for (int y = 0; y < ny; ++y)
            {
                grid[x][y] = new bool[nz];
                std::fill(grid[x][y], grid[x][y] + nz, false);
            }
        }
        // Unknown space is either filled into the classified tree as occupied leaves or absent (free): only
        // occupied leaves matter. Leaves can be large cubes; each is clipped to the window.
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
                lo[i] = std::max(int(k[i]), minKey_[i]) - minKey_[i];
                hi[i] = std::min(int(k[i]) + cube - 1, minKey_[i] + size_[i] - 1) - minKey_[i];
            }
            for (int x = lo[0]; x <= hi[0]; ++x)
                for (int y = lo[1]; y <= hi[1]; ++y)
                    std::fill(grid[x][y] + lo[2], grid[x][y] + hi[2] + 1, true);
        }
        if (options.progress)
            options.progress(0.2);

        const int maxCells = int(std::ceil(maxDistance_ * inverseResolution_ + std::sqrt(3.0) + options.slackVoxels)) + 1;
        DynamicEDT3D edt(maxCells * maxCells);
        edt.initializeMap(nx, ny, nz, grid);
        edt.update(false);
        if (options.progress)
            options.progress(0.8);
        buildBytes_ = cells * edtBytesPerCell + std::size_t(nx) * ny * 2 * sizeof(void *);

        // Conservative distances, capped by the distance to the window's faces (nothing beyond is known).
        const double correction = std::sqrt(3.0) + options.slackVoxels;
        field_.resize(cells);
        for (int x = 0; x < nx; ++x)
            for (int y = 0; y < ny; ++y)
                for (int z = 0; z < nz; ++z)
                {
                    const int sq = edt.getSQCellDistance(x, y, z);
                    double d = sq == 0 ? -correction : std::sqrt(double(sq)) - correction;
                    const int face = std::min({x, y, z, nx - 1 - x, ny - 1 - y, nz - 1 - z});
                    d = std::min(d, double(face));
                    field_[(std::size_t(x) * ny + y) * nz + z] = float(std::min(d * res, maxDistance_));
                }
        buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (options.progress)
            options.progress(1.0);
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

    bool DistanceFieldEngine::isFree(const Eigen::Isometry3d &T_world_body) const
    {
        for (const auto &s : body_.spheres())
            if (!(lowerBoundDistance(T_world_body * s.centre) > s.radius + margin_))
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
}  // namespace arcnav
