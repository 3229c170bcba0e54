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

#ifndef ARCNAV_TEST_WORLDS_
#define ARCNAV_TEST_WORLDS_

#include <cstdio>
#include <memory>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

namespace arcnav_test
{
    /** The folder with OctoMap's sample data. */
    inline std::string dataFile(const std::string &name)
    {
        return std::string(ARCNAV_OCTOMAP_DATA) + "/" + name;
    }

    /** A scratch file name unique to this test. */
    inline std::string tempFile(const std::string &name)
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        std::string base = std::string("arcnav_") + (info ? info->test_suite_name() : "x") + "_" +
                           (info ? info->name() : "x") + "_" + name;
        for (auto &c : base)
            if (c == '/')
                c = '_';
        return base;
    }

    /** Mark every voxel in [min, max] free, then every voxel in each box occupied. */
    inline void fill(octomap::OcTree &tree, const Eigen::Vector3d &min, const Eigen::Vector3d &max, bool occupied)
    {
        const double r = tree.getResolution();
        for (double x = min.x() + r / 2; x < max.x(); x += r)
            for (double y = min.y() + r / 2; y < max.y(); y += r)
                for (double z = min.z() + r / 2; z < max.z(); z += r)
                    tree.updateNode(octomap::point3d(float(x), float(y), float(z)), occupied, true);
    }

    /** A 4 x 4 x 2 m room of free space at 0.1 m with an occupied 0.6 m box centred at (1, 0, 0.5). Space outside
        the room is unknown. */
    inline std::shared_ptr<octomap::OcTree> boxWorld()
    {
        auto tree = std::make_shared<octomap::OcTree>(0.1);
        fill(*tree, {-2, -2, 0}, {2, 2, 2}, false);
        fill(*tree, {0.7, -0.3, 0.2}, {1.3, 0.3, 0.8}, true);
        tree->updateInnerOccupancy();
        return tree;
    }

    /** A 4 x 4 x 2 m room with a table: legs up to 0.7 m are thin, the top is a 1 x 1 m plate at 0.7-0.8 m centred
        at (1, 1). */
    inline std::shared_ptr<octomap::OcTree> tableWorld()
    {
        auto tree = std::make_shared<octomap::OcTree>(0.1);
        fill(*tree, {-2, -2, 0}, {2, 2, 2}, false);
        fill(*tree, {0.5, 0.5, 0.7}, {1.5, 1.5, 0.8}, true); // the top
        for (const auto &leg : {Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(1.4, 0.5), Eigen::Vector2d(0.5, 1.4),
                                Eigen::Vector2d(1.4, 1.4)})
            fill(*tree, {leg.x(), leg.y(), 0.0}, {leg.x() + 0.1, leg.y() + 0.1, 0.7}, true); // the legs
        fill(*tree, {-2, -2, 0}, {2, 2, 0.1}, true);                                         // the floor
        tree->updateInnerOccupancy();
        return tree;
    }
} // namespace arcnav_test

#endif
