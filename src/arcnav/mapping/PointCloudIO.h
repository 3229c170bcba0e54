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
