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
