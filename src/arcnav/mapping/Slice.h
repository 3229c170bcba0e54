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

#ifndef ARCNAV_MAPPING_SLICE_
#define ARCNAV_MAPPING_SLICE_

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <octomap/OcTree.h>

#include "arcnav/common/Image.h"

namespace arcnav
{
    /** \brief What a 2D slice covers. */
    struct SliceOptions
    {
        /** \brief Lower edge of the height band (m). */
        double bandMin{0.0};
        /** \brief Upper edge of the height band (m). */
        double bandMax{0.0};
        /** \brief The robot's height range (m) for the missed-voxel report; by default (min >= max) the band. */
        double robotMin{0.0};
        /** \brief See robotMin. */
        double robotMax{0.0};

        /** \brief Throws arcnav::Error naming the field if the band is empty or not finite. */
        void validate() const;
    };

    /** \brief An occupied voxel the slice misses: inside the robot's height but outside the band, in a column the
        slice does not mark occupied. */
    struct MissedVoxel
    {
        /** \brief Voxel centre (m). */
        Eigen::Vector3d centre;
        /** \brief Column in the slice (x to the right, y counted from the bottom). */
        int column{0}, row{0};
    };

    /** \brief A 2D occupancy grid in ROS OccupancyGrid convention (cells from the origin, x right, y up): 100
        occupied, 0 free, -1 unknown. */
    struct Slice
    {
        double resolution{0.0};           ///< cell edge (m)
        Eigen::Vector2d origin{0.0, 0.0}; ///< world (x, y) of the lower-left corner of cell (0, 0)
        int width{0};                     ///< cells along x
        int height{0};                    ///< cells along y
        std::vector<std::int8_t> cells;   ///< row-major from y = 0 (bottom row)
        SliceOptions options;             ///< what was sliced
        std::vector<MissedVoxel> missed;  ///< what the slice misses

        /** \brief Cell at column \e x, row \e y (y from the bottom). */
        std::int8_t at(int x, int y) const
        {
            return cells[std::size_t(y) * width + x];
        }
        /** \brief The cell holding world point (x, y); false when outside. */
        bool cellOf(double x, double y, int &cx, int &cy) const;
        /** \brief Number of missed voxel columns (distinct cells). */
        std::size_t missedColumns() const;
    };

    /** \brief Slice \e tree: a column is occupied if any occupied voxel meets the band, free if none does and some
        free voxel does, unknown otherwise. Throws arcnav::Error if the band misses the map or the map is empty. */
    Slice makeSlice(const octomap::OcTree &tree, const SliceOptions &options);

    /** \brief Write \e slice in ROS map_server format: \e yamlPath and a .pgm beside it (same stem); occupied 0,
        free 254, unknown 205, thresholds 0.65 / 0.196, mode trinary. Returns the .pgm path. */
    std::string writeMapServer(const Slice &slice, const std::string &yamlPath);

    /** \brief The slice as a picture, north up: free white, occupied black, unknown grey, missed voxels red. */
    RgbImage renderSlice(const Slice &slice, int scale = 1);

    /** \brief Write the missed voxels as CSV (x,y,z,column,row), one line each, with a header. */
    void writeMissedReport(const Slice &slice, const std::string &csvPath);
} // namespace arcnav

#endif
