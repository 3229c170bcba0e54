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

#ifndef ARCNAV_MAPPING_MAPPER_
#define ARCNAV_MAPPING_MAPPER_

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>
#include <octomap/ScanGraph.h>

#include "arcnav/common/Image.h"
#include "arcnav/common/Progress.h"
#include "arcnav/mapping/MapChange.h"
#include "arcnav/mapping/PointCloudIO.h"

namespace arcnav
{
    class ScanVoxels;

    /** \brief The sensor model of an occupancy map; defaults as octomap_server. */
    struct SensorModel
    {
        /** \brief Voxel edge length (m) of new maps. */
        double resolution{0.05};
        /** \brief Probability a hit voxel is occupied. */
        double probHit{0.7};
        /** \brief Probability a traversed voxel is occupied. */
        double probMiss{0.4};
        /** \brief Lower clamping bound of occupancy. */
        double clampMin{0.12};
        /** \brief Upper clamping bound of occupancy. */
        double clampMax{0.97};
        /** \brief Occupancy above which a voxel counts as occupied. */
        double occupancyThreshold{0.5};
        /** \brief Beams longer than this (m) mark free space up to it and no hit; negative: unlimited. */
        double maxRange{-1.0};
        /** \brief Ground filter, after octomap_server's filter_ground with a known floor plane: a return within
            this distance (m) of the horizontal plane z = groundHeight (world frame) is floor, not obstacle: it
            clears the voxels along its beam and its end voxel, so the floor a ground robot drives on is known free
            space (a floor return that rounds into the voxel layer above the floor does not block the robot, and
            with unknown space taken as occupied the floor is not unknown either; octomap_server leaves the end
            voxel unknown). An obstacle another beam hits in the same scan stays occupied. Negative: off (the
            default; every return is an obstacle). */
        double groundFilterDistance{-1.0};
        /** \brief Height (m, world frame) of the floor plane the ground filter uses. */
        double groundHeight{0.0};

        /** \brief Throws arcnav::Error naming the field if a value is out of range. */
        void validate() const;
    };

    /** \brief A new, empty map with \e model's resolution and probabilities. */
    std::shared_ptr<octomap::OcTree> makeMap(const SensorModel &model);

    /** \brief Pinhole intrinsics (pixels), optical frame: x right, y down, z forward. */
    struct Intrinsics
    {
        double fx{0.0}, fy{0.0}, cx{0.0}, cy{0.0};
    };

    /** \brief Read a depth image: a 16-bit grey PNG whose values times \e pngScale are metres (default 0.001: mm),
        or a PFM file of float metres. Throws arcnav::Error naming the file if it is missing, truncated or of
        another format. */
    DepthImage readDepthImage(const std::string &path, double pngScale = 0.001);

    /** \brief Points (optical frame) of a depth image, skipping pixels without a return. */
    PointCloud depthToPoints(const DepthImage &image, const Intrinsics &intrinsics);

    /** \brief How Mapper::insertDepthImage() turns a depth image into beams. The defaults cast one beam per return
        and nothing for pixels without one. */
    struct DepthInsertOptions
    {
        /** \brief Use every n-th pixel of every n-th row (1: every pixel). */
        int stride{1};
        /** \brief Discretise the returns to their end voxels first and cast one beam to each voxel's centre, as
            OcTree::insertPointCloud(..., discretize = true) does: the many pixels that end in the same voxel near
            the sensor cast one beam instead of many nearly identical ones. */
        bool discretise{false};
        /** \brief Max-range clearing: a pixel that reports nothing within range (+inf, REP 117) casts a beam that
            clears free space up to the sensor model's max range (which must then be positive), as costmaps'
            "infinite ray" clearing does, at every n-th pixel and row (at least every stride-th); 0: off. Other
            missing returns (-inf: closer than the minimum range, NaN, 0) clear nothing: the obstacle may be right in
            front of the sensor. */
        int clearStride{0};

        /** \brief Throws arcnav::Error naming the field if a value is out of range. */
        void validate() const;
    };

    /** \brief What a depth frame holds: the check a robot's mapping makes before it inserts a frame. */
    struct DepthFrameCheck
    {
        std::size_t pixels{0};      ///< all pixels
        std::size_t noData{0};      ///< NaN, 0 or negative: the sensor gave nothing for the pixel
        std::size_t beyondRange{0}; ///< finite but beyond the sensor's maximum range: a saturated reading
        /** \brief Usable unless at least \e fraction of the pixels are without data or beyond range. A frame of
            zeros is a sensor that gave nothing; a frame at its maximum value is one that saturated, and inserted it
            would clear free space through every wall in view. (+inf, "nothing within range", and -inf, "closer than
            the minimum range", are readings, not missing data.) */
        bool usable(double fraction = 0.9) const
        {
            return pixels > 0 && double(noData + beyondRange) < fraction * double(pixels);
        }
    };

    /** \brief Counts what \e image holds against a sensor of range \e maxRange [m] (<= 0: unlimited). */
    DepthFrameCheck checkDepthFrame(const DepthImage &image, double maxRange);

    /** \brief What one insertion did. */
    struct InsertStats
    {
        /** \brief Beams cast. */
        std::size_t beams{0};
        /** \brief Distinct voxels updated as free. */
        std::size_t freeVoxels{0};
        /** \brief Distinct voxels updated as occupied. */
        std::size_t occupiedVoxels{0};
        /** \brief Beams whose return the ground filter took for the floor (they only cleared space). */
        std::size_t groundBeams{0};
        /** \brief Depth image pixels looked at (with a stride: the strided ones); 0 for point clouds. */
        std::size_t pixels{0};
    };

    /** \brief Inserts sensor data into an octomap::OcTree with ray casting for free space.

        The result is the same map OcTree::insertPointCloud() (not discretised) builds: each beam clears the
        voxels it traverses (OctoMap's own ray keys) and marks its end voxel occupied, beams longer than the max
        range clear up to it; a voxel is updated once per scan and occupied wins over free. With the ground filter
        on, returns on the floor plane clear their beam and end voxel and mark nothing occupied. It is faster because
        distinct voxels are found with a scratch byte grid around the sensor instead of a hash set, and the tree is
        updated in one descent in key order (the grid is laid out so that reading it gives that order), which also
        recomputes the inner nodes on the updated paths and leaves the rest of the tree alone. The leaves are not
        pruned (as with OctoMap's lazy updates); OcTree::prune() merges them. */
    class Mapper
    {
    public:
        /** \brief Insert into \e tree, whose probabilities and clamping are set to \e model's. */
        Mapper(octomap::OcTree &tree, SensorModel model = SensorModel());
        ~Mapper();

        /** \brief Insert \e points_sensor (sensor frame) seen from \e T_world_sensor. */
        InsertStats insertPointCloud(const PointCloud &points_sensor, const Eigen::Isometry3d &T_world_sensor);

        /** \brief Insert an octomap point cloud given in the sensor frame. */
        InsertStats insertPointCloud(const octomap::Pointcloud &points_sensor, const Eigen::Isometry3d &T_world_sensor);

        /** \brief Insert a depth image seen from \e T_world_sensor (the optical frame's pose), its pixels and
            beams chosen by \e options. Pixel (u, v) looks along ((u - cx) / fx, (v - cy) / fy, 1). Throws
            arcnav::Error naming the option if \e options are out of range. */
        InsertStats insertDepthImage(const DepthImage &image, const Intrinsics &intrinsics,
                                     const Eigen::Isometry3d &T_world_sensor,
                                     const DepthInsertOptions &options = DepthInsertOptions());

        /** \brief Insert every node of a scan graph (scans in the node's frame); \e progress gets (done, total). */
        InsertStats insertScanGraph(const octomap::ScanGraph &graph, const Progress &progress = {});

        /** \brief The sensor model. */
        const SensorModel &model() const
        {
            return model_;
        }

        /** \brief From now on, each insertion appends to \e changes the voxels whose class it changed (MapChange), for
            a consumer that follows the map without reading all of it (IncrementalWorld); null stops it. The caller
            owns the vector and empties it when it has taken the changes. */
        void recordChanges(MapChanges *changes)
        {
            changes_ = changes;
        }

    private:
        InsertStats insertWorldPoints(const std::vector<octomap::point3d> &points_world,
                                      const octomap::point3d &origin);

        octomap::OcTree &tree_;
        SensorModel model_;
        std::unique_ptr<ScanVoxels> voxels_; // scratch memory, kept from scan to scan
        MapChanges *changes_{nullptr};
    };

    /** \brief A 6D pose of octomap as an Eigen isometry. */
    Eigen::Isometry3d toIsometry(const octomap::pose6d &pose);

    /** \brief Read an OctoMap ScanGraph (.graph, binary). Throws arcnav::Error naming the file if it is missing,
        truncated or not a scan graph. */
    std::unique_ptr<octomap::ScanGraph> readScanGraph(const std::string &path);
} // namespace arcnav

#endif
