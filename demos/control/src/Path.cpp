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

#include "arcnav/control/Path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace arcnav
{
    namespace control
    {
        namespace
        {
            Eigen::Vector2d point(const Pose2 &p)
            {
                return Eigen::Vector2d(p.x, p.y);
            }

            double segmentLength(const Path2 &path, std::size_t i)
            {
                return (point(path[i + 1]) - point(path[i])).norm();
            }

            double lengthBefore(const Path2 &path, std::size_t segment)
            {
                double s = 0.0;
                for (std::size_t i = 0; i < segment && i + 1 < path.size(); ++i)
                    s += segmentLength(path, i);
                return s;
            }
        } // namespace

        PathPoint closestPoint(const Path2 &path, const Eigen::Vector2d &p_world, std::size_t fromSegment,
                               std::size_t toSegment)
        {
            PathPoint best;
            if (path.empty())
                return best;
            if (path.size() == 1)
            {
                best.p_world = point(path[0]);
                return best;
            }
            toSegment = std::min(toSegment, path.size() - 1);
            fromSegment = std::min(fromSegment, toSegment - 1);
            double bestDistance = std::numeric_limits<double>::infinity();
            for (std::size_t i = fromSegment; i < toSegment; ++i)
            {
                const Eigen::Vector2d a = point(path[i]), b = point(path[i + 1]);
                const Eigen::Vector2d ab = b - a;
                const double l2 = ab.squaredNorm();
                const double f = l2 > 0.0 ? std::clamp((p_world - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
                const Eigen::Vector2d q = a + f * ab;
                const double d = (q - p_world).norm();
                if (d < bestDistance)
                {
                    bestDistance = d;
                    best.p_world = q;
                    best.segment = i;
                    best.fraction = f;
                }
            }
            best.distanceAlong = lengthBefore(path, best.segment) + best.fraction * segmentLength(path, best.segment);
            return best;
        }

        PathPoint firstPointOutside(const Path2 &path, const PathPoint &from, const Eigen::Vector2d &c, double radius)
        {
            PathPoint out = from;
            if (path.size() < 2)
                return out;
            double along = lengthBefore(path, from.segment);
            for (std::size_t i = from.segment; i + 1 < path.size(); ++i)
            {
                const Eigen::Vector2d a = point(path[i]), b = point(path[i + 1]);
                const double len = (b - a).norm();
                const double f0 = i == from.segment ? from.fraction : 0.0;
                if ((b - c).norm() >= radius && len > 0.0)
                {
                    // Solve |a + f (b - a) - c| = radius for the largest root in [f0, 1].
                    const Eigen::Vector2d d = b - a, m = a - c;
                    const double qa = d.squaredNorm(), qb = 2.0 * m.dot(d), qc = m.squaredNorm() - radius * radius;
                    const double disc = std::max(0.0, qb * qb - 4.0 * qa * qc);
                    const double f = std::clamp((-qb + std::sqrt(disc)) / (2.0 * qa), f0, 1.0);
                    out.p_world = a + f * d;
                    out.segment = i;
                    out.fraction = f;
                    out.distanceAlong = along + f * len;
                    return out;
                }
                along += len;
            }
            out.p_world = point(path.back());
            out.segment = path.size() - 2;
            out.fraction = 1.0;
            out.distanceAlong = along;
            return out;
        }
    } // namespace control
} // namespace arcnav
