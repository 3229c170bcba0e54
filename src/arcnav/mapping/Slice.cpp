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

#include "arcnav/mapping/Slice.h"

#include <cmath>
#include <fstream>
#include <set>

#include "arcnav/common/Error.h"

namespace arcnav
{
    void SliceOptions::validate() const
    {
        if (!std::isfinite(bandMin) || !std::isfinite(bandMax) || !(bandMax > bandMin))
            throw Error("slice", "band", "expected finite heights with bandMin < bandMax (m)");
        if (!std::isfinite(robotMin) || !std::isfinite(robotMax))
            throw Error("slice", "robot height", "expected finite heights (m)");
    }

    bool Slice::cellOf(double x, double y, int &cx, int &cy) const
    {
        cx = int(std::floor((x - origin.x()) / resolution));
        cy = int(std::floor((y - origin.y()) / resolution));
        return cx >= 0 && cy >= 0 && cx < width && cy < height;
    }

    std::size_t Slice::missedColumns() const
    {
        std::set<std::pair<int, int>> columns;
        for (const auto &m : missed)
            columns.emplace(m.column, m.row);
        return columns.size();
    }

    Slice makeSlice(const octomap::OcTree &tree, const SliceOptions &options)
    {
        options.validate();
        if (tree.getRoot() == nullptr || tree.getNumLeafNodes() == 0)
            throw Error("slice", "map", "expected a map with at least one known voxel");
        const double res = tree.getResolution();
        double x0, y0, z0, x1, y1, z1;
        tree.getMetricMin(x0, y0, z0);
        tree.getMetricMax(x1, y1, z1);
        if (options.bandMax < z0 || options.bandMin > z1)
            throw Error("slice", "band",
                        "expected a band that meets the map's z range [" + std::to_string(z0) + ", " +
                            std::to_string(z1) + "] m");
        SliceOptions o = options;
        if (!(o.robotMax > o.robotMin))
        {
            o.robotMin = o.bandMin;
            o.robotMax = o.bandMax;
        }

        Slice slice;
        slice.options = o;
        slice.resolution = res;
        const octomap::OcTreeKey kmin = tree.coordToKey(x0 + res / 2, y0 + res / 2, z0 + res / 2);
        const octomap::OcTreeKey kmax = tree.coordToKey(x1 - res / 2, y1 - res / 2, z1 - res / 2);
        const octomap::point3d c0 = tree.keyToCoord(kmin);
        slice.origin = Eigen::Vector2d(c0.x() - res / 2, c0.y() - res / 2);
        slice.width = int(kmax[0]) - int(kmin[0]) + 1;
        slice.height = int(kmax[1]) - int(kmin[1]) + 1;
        slice.cells.assign(std::size_t(slice.width) * slice.height, -1);

        // A voxel meets [lo, hi] when its key lies in [key(lo), key(hi)].
        auto zKey = [&](double z) { return int(std::floor(z / res)) + 32768; };
        const int bandLo = zKey(options.bandMin), bandHi = zKey(options.bandMax);
        const int robotLo = zKey(std::min(o.robotMin, o.bandMin)), robotHi = zKey(std::max(o.robotMax, o.bandMax));
        const unsigned int depth = tree.getTreeDepth();

        std::vector<octomap::OcTreeKey> candidates; // occupied voxels outside the band, in the robot's height
        const octomap::OcTreeKey bbMin(kmin[0], kmin[1], std::uint16_t(std::max(robotLo, int(kmin[2]))));
        const octomap::OcTreeKey bbMax(kmax[0], kmax[1], std::uint16_t(std::min(robotHi, int(kmax[2]))));
        if (bbMin[2] <= bbMax[2])
            for (auto it = tree.begin_leafs_bbx(bbMin, bbMax), end = tree.end_leafs_bbx(); it != end; ++it)
            {
                const int cube = 1 << (depth - it.getDepth());
                const octomap::OcTreeKey k = it.getIndexKey();
                const bool occupied = tree.isNodeOccupied(*it);
                for (int dx = 0; dx < cube; ++dx)
                    for (int dy = 0; dy < cube; ++dy)
                    {
                        const int cx = int(k[0]) + dx - int(kmin[0]), cy = int(k[1]) + dy - int(kmin[1]);
                        if (cx < 0 || cy < 0 || cx >= slice.width || cy >= slice.height)
                            continue;
                        std::int8_t &cell = slice.cells[std::size_t(cy) * slice.width + cx];
                        const int zlo = std::max(int(k[2]), robotLo), zhi = std::min(int(k[2]) + cube - 1, robotHi);
                        const bool inBand =
                            zlo <= bandHi && zhi >= bandLo && int(k[2]) <= bandHi && int(k[2]) + cube - 1 >= bandLo;
                        if (inBand)
                        {
                            if (occupied)
                                cell = 100;
                            else if (cell == -1)
                                cell = 0;
                        }
                        if (occupied)
                            for (int z = zlo; z <= zhi; ++z)
                                if (z < bandLo || z > bandHi)
                                    candidates.emplace_back(k[0] + dx, k[1] + dy, z);
                    }
            }
        for (const auto &k : candidates)
        {
            const int cx = int(k[0]) - int(kmin[0]), cy = int(k[1]) - int(kmin[1]);
            if (slice.cells[std::size_t(cy) * slice.width + cx] == 100)
                continue;
            const octomap::point3d c = tree.keyToCoord(k);
            slice.missed.push_back({Eigen::Vector3d(c.x(), c.y(), c.z()), cx, cy});
        }
        return slice;
    }

    std::string writeMapServer(const Slice &slice, const std::string &yamlPath)
    {
        std::string stem = yamlPath;
        const auto dot = stem.rfind('.');
        if (dot != std::string::npos && stem.find('/', dot) == std::string::npos)
            stem = stem.substr(0, dot);
        const std::string pgmPath = stem + ".pgm";
        {
            std::ofstream pgm(pgmPath, std::ios::binary);
            if (!pgm)
                throw Error(pgmPath, "file", "cannot create the .pgm image");
            pgm << "P5\n# arcnav slice\n" << slice.width << ' ' << slice.height << "\n255\n";
            for (int y = slice.height - 1; y >= 0; --y) // image row 0 is the top (largest y)
                for (int x = 0; x < slice.width; ++x)
                {
                    const std::int8_t c = slice.at(x, y);
                    const unsigned char v = c == 100 ? 0 : c == 0 ? 254 : 205;
                    pgm.put(char(v));
                }
            if (!pgm)
                throw Error(pgmPath, "file", "could not write the image");
        }
        std::ofstream yaml(yamlPath);
        if (!yaml)
            throw Error(yamlPath, "file", "cannot create the .yaml file");
        const auto slash = pgmPath.rfind('/');
        yaml << "image: " << (slash == std::string::npos ? pgmPath : pgmPath.substr(slash + 1)) << "\n";
        yaml << "mode: trinary\n";
        yaml.precision(10);
        yaml << "resolution: " << slice.resolution << "\n";
        yaml << "origin: [" << slice.origin.x() << ", " << slice.origin.y() << ", 0.0]\n";
        yaml << "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
        yaml << "# band: [" << slice.options.bandMin << ", " << slice.options.bandMax << "] m, robot: ["
             << slice.options.robotMin << ", " << slice.options.robotMax
             << "] m, missed voxels: " << slice.missed.size() << " in " << slice.missedColumns() << " columns\n";
        if (!yaml)
            throw Error(yamlPath, "file", "could not write the .yaml file");
        return pgmPath;
    }

    RgbImage renderSlice(const Slice &slice, int scale)
    {
        scale = std::max(1, scale);
        RgbImage image(slice.width * scale, slice.height * scale, 205, 205, 205);
        auto fill = [&](int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b)
        {
            const int top = (slice.height - 1 - y) * scale;
            for (int dy = 0; dy < scale; ++dy)
                for (int dx = 0; dx < scale; ++dx)
                    image.set(x * scale + dx, top + dy, r, g, b);
        };
        for (int y = 0; y < slice.height; ++y)
            for (int x = 0; x < slice.width; ++x)
            {
                const std::int8_t c = slice.at(x, y);
                if (c == 100)
                    fill(x, y, 0, 0, 0);
                else if (c == 0)
                    fill(x, y, 255, 255, 255);
            }
        for (const auto &m : slice.missed)
            fill(m.column, m.row, 230, 30, 30);
        return image;
    }

    void writeMissedReport(const Slice &slice, const std::string &csvPath)
    {
        std::ofstream out(csvPath);
        if (!out)
            throw Error(csvPath, "file", "cannot create the report");
        out << "x,y,z,column,row\n";
        out.precision(9);
        for (const auto &m : slice.missed)
            out << m.centre.x() << ',' << m.centre.y() << ',' << m.centre.z() << ',' << m.column << ',' << m.row
                << '\n';
        if (!out)
            throw Error(csvPath, "file", "could not write the report");
    }
} // namespace arcnav
