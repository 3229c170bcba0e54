#include "arcnav/sim/World.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace sim
    {
        namespace
        {
            constexpr double EPS = 1e-12;
            constexpr double INF = std::numeric_limits<double>::infinity();

            /** Intersects [lo, hi] with the ray's slab for one axis; false when empty. */
            bool slab(double o, double d, double lo, double hi, double &tNear, double &tFar)
            {
                if (std::abs(d) < EPS)
                    return o >= lo && o <= hi;
                double t1 = (lo - o) / d, t2 = (hi - o) / d;
                if (t1 > t2)
                    std::swap(t1, t2);
                tNear = std::max(tNear, t1);
                tFar = std::min(tFar, t2);
                return tNear <= tFar;
            }

            /** Entry parameter of the ray into a box, or INF. Inside the box counts as a hit at tMin. */
            double rayBox(const Box &box, const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin, double tMax)
            {
                const double c = std::cos(box.yaw), s = std::sin(box.yaw);
                const Eigen::Vector3d rel = o - box.center_world;
                // Into the box frame: R_z(-yaw).
                const Eigen::Vector3d o_box(c * rel.x() + s * rel.y(), -s * rel.x() + c * rel.y(), rel.z());
                const Eigen::Vector3d d_box(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z());
                const Eigen::Vector3d h = 0.5 * box.size;
                double tNear = tMin, tFar = tMax;
                for (int i = 0; i < 3; ++i)
                    if (!slab(o_box(i), d_box(i), -h(i), h(i), tNear, tFar))
                        return INF;
                return tNear;
            }

            double rayCylinder(const Eigen::Vector2d &center, double zMin, double zMax, double r,
                               const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin, double tMax)
            {
                double tNear = tMin, tFar = tMax;
                if (!slab(o.z(), d.z(), zMin, zMax, tNear, tFar))
                    return INF;
                const double ox = o.x() - center.x(), oy = o.y() - center.y();
                const double a = d.x() * d.x() + d.y() * d.y();
                const double b = 2.0 * (ox * d.x() + oy * d.y());
                const double c = ox * ox + oy * oy - r * r;
                if (a < EPS)
                    return c <= 0.0 ? tNear : INF;
                const double disc = b * b - 4.0 * a * c;
                if (disc < 0.0)
                    return INF;
                const double sq = std::sqrt(disc);
                const double t1 = (-b - sq) / (2.0 * a), t2 = (-b + sq) / (2.0 * a);
                tNear = std::max(tNear, t1);
                tFar = std::min(tFar, t2);
                return tNear <= tFar ? tNear : INF;
            }

            bool overlaps(double aMin, double aMax, double bMin, double bMax)
            {
                return aMin <= bMax && bMin <= aMax;
            }
        } // namespace

        WorldError::WorldError(const std::string &file, const std::string &field, const std::string &expected,
                               const std::string &got)
            : std::runtime_error(file + ": field '" + field + "': expected " + expected +
                                 (got.empty() ? "" : ", got " + got))
        {
        }

        namespace
        {
            enum class HitKind
            {
                None,
                Floor,
                Box,
                Cylinder,
                Person
            };

            /** The nearest hit's ray parameter (tMax + something on a miss), kind and index. */
            double nearestHit(const World &w, const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin,
                              double tMax, double time, HitKind &kind, std::size_t &index)
            {
                kind = HitKind::None;
                index = 0;
                double best = tMax;
                auto consider = [&](double t, HitKind k, std::size_t i)
                {
                    if (t <= best && t >= tMin)
                    {
                        best = t;
                        kind = k;
                        index = i;
                    }
                };
                if (w.floor && d.z() < -EPS)
                    consider(-o.z() / d.z(), HitKind::Floor, 0);
                for (std::size_t i = 0; i < w.boxes.size(); ++i)
                    consider(rayBox(w.boxes[i], o, d, tMin, best), HitKind::Box, i);
                for (std::size_t i = 0; i < w.cylinders.size(); ++i)
                {
                    const Cylinder &c = w.cylinders[i];
                    consider(rayCylinder(c.center_world, c.zMin, c.zMin + c.height, c.radius, o, d, tMin, best),
                             HitKind::Cylinder, i);
                }
                for (std::size_t i = 0; i < w.people.size(); ++i)
                {
                    const CrossingPerson &p = w.people[i];
                    consider(rayCylinder(p.position(time), 0.0, p.height, p.radius, o, d, tMin, best), HitKind::Person,
                             i);
                }
                return kind == HitKind::None ? INF : best;
            }
        } // namespace

        RayHit World::raycast(const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin, double tMax,
                              double time) const
        {
            HitKind kind;
            std::size_t index;
            RayHit hit;
            hit.t = nearestHit(*this, o, d, tMin, tMax, time, kind, index);
            switch (kind)
            {
                case HitKind::None:
                    break;
                case HitKind::Floor:
                    hit.object = "floor";
                    break;
                case HitKind::Box:
                    hit.object = boxes[index].name;
                    break;
                case HitKind::Cylinder:
                    hit.object = cylinders[index].name;
                    break;
                case HitKind::Person:
                    hit.object = people[index].name;
                    break;
            }
            return hit;
        }

        double World::raycastDistance(const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin, double tMax,
                                      double time) const
        {
            HitKind kind;
            std::size_t index;
            return nearestHit(*this, o, d, tMin, tMax, time, kind, index);
        }

        double World::clearance(double x, double y, double zMin, double zMax, double time) const
        {
            double best = INF;
            for (const Box &b : boxes)
            {
                if (!overlaps(b.center_world.z() - 0.5 * b.size.z(), b.center_world.z() + 0.5 * b.size.z(), zMin, zMax))
                    continue;
                const double c = std::cos(b.yaw), s = std::sin(b.yaw);
                const double rx = x - b.center_world.x(), ry = y - b.center_world.y();
                const double lx = c * rx + s * ry, ly = -s * rx + c * ry;
                const double dx = std::max(std::abs(lx) - 0.5 * b.size.x(), 0.0);
                const double dy = std::max(std::abs(ly) - 0.5 * b.size.y(), 0.0);
                best = std::min(best, std::hypot(dx, dy));
            }
            auto circle = [&](const Eigen::Vector2d &center, double r)
            { best = std::min(best, std::max(0.0, std::hypot(x - center.x(), y - center.y()) - r)); };
            for (const Cylinder &cyl : cylinders)
                if (overlaps(cyl.zMin, cyl.zMin + cyl.height, zMin, zMax))
                    circle(cyl.center_world, cyl.radius);
            for (const CrossingPerson &p : people)
                if (overlaps(0.0, p.height, zMin, zMax))
                    circle(p.position(time), p.radius);
            return best;
        }

        std::pair<Eigen::Vector3d, Eigen::Vector3d> World::bounds() const
        {
            Eigen::Vector3d lo = Eigen::Vector3d::Constant(INF), hi = Eigen::Vector3d::Constant(-INF);
            for (const Box &b : boxes)
            {
                const double c = std::abs(std::cos(b.yaw)), s = std::abs(std::sin(b.yaw));
                const Eigen::Vector3d h(0.5 * (c * b.size.x() + s * b.size.y()),
                                        0.5 * (s * b.size.x() + c * b.size.y()), 0.5 * b.size.z());
                lo = lo.cwiseMin(b.center_world - h);
                hi = hi.cwiseMax(b.center_world + h);
            }
            for (const Cylinder &cyl : cylinders)
            {
                lo = lo.cwiseMin(
                    Eigen::Vector3d(cyl.center_world.x() - cyl.radius, cyl.center_world.y() - cyl.radius, cyl.zMin));
                hi = hi.cwiseMax(Eigen::Vector3d(cyl.center_world.x() + cyl.radius, cyl.center_world.y() + cyl.radius,
                                                 cyl.zMin + cyl.height));
            }
            if (boxes.empty() && cylinders.empty())
                lo = hi = Eigen::Vector3d::Zero();
            return {lo, hi};
        }
    } // namespace sim
} // namespace arcnav
