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

#ifndef ARCNAV_MAPPING_RAY_CAST_
#define ARCNAV_MAPPING_RAY_CAST_

#include <cmath>
#include <limits>

#include <octomap/OcTree.h>

namespace arcnav
{
    /** \brief Visit the keys of the voxels a beam from \e origin to \e end traverses, excluding the end voxel: the
        same voxels, in the same order and with the same floating-point steps, as OcTree::computeRayKeys() (a 3D DDA,
        Amanatides and Woo), but without filling a KeyRay, so that callers can deduplicate on the fly. \e visit is
        called with each octomap::OcTreeKey. Returns false when either point is outside the addressable cube. */
    template <typename Visit>
    inline bool castRay(const octomap::OcTree &tree, const octomap::point3d &origin, const octomap::point3d &end,
                        Visit &&visit)
    {
        octomap::OcTreeKey key, endKey;
        if (!tree.coordToKeyChecked(origin, key) || !tree.coordToKeyChecked(end, endKey))
            return false;
        if (key == endKey)
            return true;
        visit(key);

        octomap::point3d direction = end - origin;
        const float length = float(direction.norm());
        direction /= length;
        const double resolution = tree.getResolution();
        int step[3];
        double tMax[3], tDelta[3];
        for (unsigned int i = 0; i < 3; ++i)
        {
            step[i] = direction(i) > 0.0 ? 1 : direction(i) < 0.0 ? -1 : 0;
            if (step[i] != 0)
            {
                double border = tree.keyToCoord(key[i]);
                border += float(step[i] * resolution * 0.5);
                tMax[i] = (border - origin(i)) / direction(i);
                tDelta[i] = resolution / std::fabs(direction(i));
            }
            else
            {
                tMax[i] = std::numeric_limits<double>::max();
                tDelta[i] = std::numeric_limits<double>::max();
            }
        }
        while (true)
        {
            const unsigned int dim = tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2);
            key[dim] += step[dim];
            tMax[dim] += tDelta[dim];
            if (key == endKey)
                return true;
            if (std::min(std::min(tMax[0], tMax[1]), tMax[2]) > length)
                return true;
            visit(key);
        }
    }
} // namespace arcnav

#endif
