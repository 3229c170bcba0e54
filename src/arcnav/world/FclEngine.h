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

#ifndef ARCNAV_WORLD_FCL_ENGINE_
#define ARCNAV_WORLD_FCL_ENGINE_

#include <utility>
#include <vector>

#include "arcnav/world/CollisionEngine.h"

namespace fcl
{
    template <typename S>
    class CollisionGeometry;
    template <typename S>
    class CollisionObject;
} // namespace fcl

namespace arcnav
{
    /** \brief The exact engine: the body's own geometry (spheres, a box or a mesh; a point is a sphere of 1 um)
        against an fcl::OcTree built on the CollisionMap, so every occupied voxel (and every unknown one under
        UnknownPolicy::Occupied) is a box. The margin inflates spheres and boxes; meshes are checked as they are. */
    class FclEngine : public CollisionEngine
    {
    public:
        /** \brief Build the FCL octree and the body's geometry. */
        FclEngine(std::shared_ptr<const CollisionMap> map, Body body, double margin = 0.0);
        ~FclEngine() override;

        bool isFree(const Eigen::Isometry3d &T_world_body) const override;
        /** \brief FCL's distance from the body to the octree (slow; 0 when in collision). */
        double clearance(const Eigen::Isometry3d &T_world_body) const override;
        bool hasCheapClearance() const override
        {
            return false;
        }
        std::string name() const override
        {
            return "exact";
        }

    private:
        std::shared_ptr<fcl::CollisionObject<double>> tree_;
        std::vector<std::pair<std::shared_ptr<fcl::CollisionGeometry<double>>, Eigen::Isometry3d>> parts_;
    };
} // namespace arcnav

#endif
