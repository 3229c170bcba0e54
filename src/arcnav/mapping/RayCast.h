/* Authors: ARC Nav authors. BSD licence, see the repository's LICENSE. */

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
