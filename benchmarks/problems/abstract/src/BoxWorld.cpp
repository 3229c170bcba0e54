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

#include "arcnav/problems/AbstractProblems.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace arcnav
{
    namespace problems
    {
        bool AABox::contains(const double *x, double margin) const
        {
            for (std::size_t i = 0; i < lower.size(); ++i)
            {
                if (x[i] < lower[i] - margin || x[i] > upper[i] + margin)
                    return false;
            }
            return true;
        }

        bool AABox::intersectsSegment(const double *a, const double *b, double margin) const
        {
            // Slab method: intersect the parameter interval [0, 1] of a + t (b - a) with every slab.
            double tEnter = 0.0;
            double tExit = 1.0;
            for (std::size_t i = 0; i < lower.size(); ++i)
            {
                const double lo = lower[i] - margin;
                const double hi = upper[i] + margin;
                const double d = b[i] - a[i];
                if (std::abs(d) < 1e-15)
                {
                    if (a[i] < lo || a[i] > hi)
                        return false;
                    continue;
                }
                double t0 = (lo - a[i]) / d;
                double t1 = (hi - a[i]) / d;
                if (t0 > t1)
                    std::swap(t0, t1);
                tEnter = std::max(tEnter, t0);
                tExit = std::min(tExit, t1);
                if (tEnter > tExit)
                    return false;
            }
            return true;
        }

        double AABox::volume() const
        {
            double v = 1.0;
            for (std::size_t i = 0; i < lower.size(); ++i)
                v *= std::max(0.0, upper[i] - lower[i]);
            return v;
        }

        BoxWorld::BoxWorld(std::vector<double> lower, std::vector<double> upper, std::vector<AABox> boxes)
            : lower_(std::move(lower)), upper_(std::move(upper)), boxes_(std::move(boxes))
        {
            if (lower_.size() != upper_.size() || lower_.empty())
                throw std::invalid_argument("BoxWorld: bounds 'lower' and 'upper' must have the same, non-zero size");
            for (std::size_t b = 0; b < boxes_.size(); ++b)
            {
                if (boxes_[b].lower.size() != lower_.size() || boxes_[b].upper.size() != lower_.size())
                    throw std::invalid_argument("BoxWorld: box " + std::to_string(b) + " has dimension " +
                                                std::to_string(boxes_[b].lower.size()) + ", expected " +
                                                std::to_string(lower_.size()));
            }
        }

        bool BoxWorld::isFree(const double *position, double margin) const
        {
            for (const AABox &box : boxes_)
            {
                if (box.contains(position, margin))
                    return false;
            }
            return true;
        }

        bool BoxWorld::segmentFree(const double *a, const double *b, double margin) const
        {
            for (const AABox &box : boxes_)
            {
                if (box.intersectsSegment(a, b, margin))
                    return false;
            }
            return true;
        }

        bool BoxWorld::insideBounds(const double *position, double tolerance) const
        {
            for (std::size_t i = 0; i < lower_.size(); ++i)
            {
                if (position[i] < lower_[i] - tolerance || position[i] > upper_[i] + tolerance)
                    return false;
            }
            return true;
        }
    } // namespace problems
} // namespace arcnav
