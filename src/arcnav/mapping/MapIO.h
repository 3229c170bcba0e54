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

#ifndef ARCNAV_MAPPING_MAP_IO_
#define ARCNAV_MAPPING_MAP_IO_

#include <memory>
#include <string>

#include <octomap/OcTree.h>

namespace arcnav
{
    /** \brief Load an occupancy map from .bt (OcTree::writeBinary) or .ot (OcTree::write, type OcTree). The file is
        checked completely before OctoMap parses it, so missing, truncated or wrong-format files throw an
        arcnav::Error naming the file and the field instead of crashing or hanging. */
    std::shared_ptr<octomap::OcTree> loadMap(const std::string &path);

    /** \brief Save \e tree as .bt (maximum-likelihood, compact) or .ot (full log-odds) by the file's extension.
        Throws arcnav::Error naming the file on any other extension or a write failure. */
    void saveMap(const octomap::OcTree &tree, const std::string &path);

    /** \brief Summary of a map for `arcnav info`. */
    struct MapInfo
    {
        double resolution{0.0};         ///< voxel edge (m)
        std::size_t nodes{0};           ///< all nodes
        std::size_t leaves{0};          ///< leaf nodes
        std::size_t occupiedLeaves{0};  ///< occupied leaves
        std::size_t freeLeaves{0};      ///< free leaves
        double occupiedVolume{0.0};     ///< m^3 of occupied space
        double freeVolume{0.0};         ///< m^3 of free space
        double min[3]{0, 0, 0};         ///< bounds of known space (m)
        double max[3]{0, 0, 0};         ///< bounds of known space (m)
        std::size_t memoryBytes{0};     ///< OcTree::memoryUsage()
        double occupancyThreshold{0.5}; ///< the tree's threshold
    };

    /** \brief Compute a MapInfo. */
    MapInfo mapInfo(const octomap::OcTree &tree);
} // namespace arcnav

#endif
