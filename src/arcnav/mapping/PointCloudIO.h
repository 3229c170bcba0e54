/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

#ifndef ARCNAV_MAPPING_POINT_CLOUD_IO_
#define ARCNAV_MAPPING_POINT_CLOUD_IO_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace arcnav
{
    /** \brief Points (m) in one frame. */
    using PointCloud = std::vector<Eigen::Vector3d>;

    /** \brief Read the whole file, decompressing it when its name ends in .gz or .bz2. Throws arcnav::Error naming
        the file if it is missing, unreadable or not valid compressed data. */
    std::string readFileMaybeCompressed(const std::string &path);

    /** \brief Load a point cloud: PLY (ascii or binary little-endian, vertex x y z), PCD (ascii or binary, fields
        x y z) or text with "x y z" a line (any other extension; '#' starts a comment), each optionally compressed
        (.gz, .bz2). Non-finite points are dropped. Throws arcnav::Error naming the file, the field and what was
        expected on any malformed or truncated input. */
    PointCloud loadPointCloud(const std::string &path);

    /** \brief Save a point cloud as .ply (binary little-endian), .pcd (ascii) or "x y z" text (other extensions). */
    void savePointCloud(const std::string &path, const PointCloud &points);
} // namespace arcnav

#endif
