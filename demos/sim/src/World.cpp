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

#include "arcnav/sim/World.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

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

            /** cos and sin of a box's yaw: most boxes are not turned, and the depth camera asks per ray. */
            void yawCosSin(double yaw, double &c, double &s)
            {
                if (yaw == 0.0)
                {
                    c = 1.0;
                    s = 0.0;
                }
                else
                {
                    c = std::cos(yaw);
                    s = std::sin(yaw);
                }
            }

            /** Entry parameter of the ray into a box, or INF. Inside the box counts as a hit at tMin. */
            double rayBox(const Box &box, const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin, double tMax)
            {
                double c, s;
                yawCosSin(box.yaw, c, s);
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

            /** Ray parameter of the hit with triangle \a i of \a mesh (either side; Moller-Trumbore), or INF. */
            double rayTriangle(const TriangleMesh &mesh, std::size_t i, const Eigen::Vector3d &o,
                               const Eigen::Vector3d &d, double tMin, double tMax)
            {
                const Eigen::Vector3i &tri = mesh.triangles[i];
                const Eigen::Vector3d &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]],
                                      &c = mesh.vertices[tri[2]];
                const Eigen::Vector3d e1 = b - a, e2 = c - a, p = d.cross(e2);
                const double det = e1.dot(p);
                if (std::abs(det) < 1e-15)
                    return INF;
                const double inv = 1.0 / det;
                const Eigen::Vector3d s = o - a;
                const double u = s.dot(p) * inv;
                if (u < 0.0 || u > 1.0)
                    return INF;
                const Eigen::Vector3d q = s.cross(e1);
                const double v = d.dot(q) * inv;
                if (v < 0.0 || u + v > 1.0)
                    return INF;
                const double t = e2.dot(q) * inv;
                return t >= tMin && t <= tMax ? t : INF;
            }

            /** Nearest hit of the ray with the mesh's triangles (its bounds tested first), or INF. */
            double rayMesh(const MeshSolid &m, const Eigen::Vector3d &o, const Eigen::Vector3d &d, double tMin,
                           double tMax)
            {
                double tNear = tMin, tFar = tMax;
                for (int i = 0; i < 3; ++i)
                    if (!slab(o(i), d(i), m.lo(i), m.hi(i), tNear, tFar))
                        return INF;
                double best = INF;
                for (std::size_t i = 0; i < m.surface.triangles.size(); ++i)
                    best = std::min(best, rayTriangle(m.surface, i, o, d, tMin, std::min(best, tMax)));
                return best;
            }

            /** Distance from q to the segment a-b, in the plane. */
            double segmentDistance(const Eigen::Vector2d &q, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
            {
                const Eigen::Vector2d ab = b - a;
                const double l2 = ab.squaredNorm();
                const double t = l2 > 0.0 ? std::clamp((q - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
                return (a + t * ab - q).norm();
            }

            /** Horizontal distance from (x, y) to the part of triangle \a i of \a mesh inside the height band
                [zMin, zMax] (the triangle clipped to the band, projected down): 0 when (x, y) lies under it; INF
                when it misses the band. */
            double bandDistance(const TriangleMesh &mesh, std::size_t i, double x, double y, double zMin, double zMax)
            {
                // Sutherland-Hodgman against z >= zMin, then z <= zMax: at most 5 vertices.
                const Eigen::Vector3i &t = mesh.triangles[i];
                std::array<Eigen::Vector3d, 8> poly{mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]},
                    clipped;
                int n = 3;
                auto clip = [&](double level, bool keepAbove)
                {
                    int m = 0;
                    for (int i = 0; i < n; ++i)
                    {
                        const Eigen::Vector3d &p = poly[i], &q = poly[(i + 1) % n];
                        const bool pIn = keepAbove ? p.z() >= level : p.z() <= level;
                        const bool qIn = keepAbove ? q.z() >= level : q.z() <= level;
                        if (pIn)
                            clipped[m++] = p;
                        if (pIn != qIn)
                            clipped[m++] = p + (q - p) * ((level - p.z()) / (q.z() - p.z()));
                    }
                    n = m;
                    poly = clipped;
                };
                clip(zMin, true);
                if (n > 0)
                    clip(zMax, false);
                if (n == 0)
                    return INF;
                const Eigen::Vector2d q(x, y);
                double best = INF, area = 0.0;
                bool left = true, right = true;
                for (int i = 0; i < n; ++i)
                {
                    const Eigen::Vector2d a = poly[i].head<2>(), b = poly[(i + 1) % n].head<2>();
                    best = std::min(best, segmentDistance(q, a, b));
                    const double cross = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
                    left = left && cross >= 0.0;
                    right = right && cross <= 0.0;
                    area += a.x() * b.y() - a.y() * b.x();
                }
                return std::abs(area) > 1e-18 && (left || right) ? 0.0 : best;
            }

            /** Whether \a p is inside the closed surface: an odd number of crossings along a fixed ray. */
            bool insideMesh(const MeshSolid &m, const Eigen::Vector3d &p)
            {
                if ((p.array() < m.lo.array()).any() || (p.array() > m.hi.array()).any())
                    return false;
                // An irrational-looking direction, so that the ray almost surely meets no edge or vertex exactly.
                const Eigen::Vector3d d = Eigen::Vector3d(1.0, 0.3713, 0.1173).normalized();
                int crossings = 0;
                for (std::size_t i = 0; i < m.surface.triangles.size(); ++i)
                    crossings += rayTriangle(m.surface, i, p, d, 0.0, INF) < INF ? 1 : 0;
                return crossings % 2 == 1;
            }
        } // namespace

        void MeshSolid::updateBounds()
        {
            lo = Eigen::Vector3d::Constant(INF);
            hi = Eigen::Vector3d::Constant(-INF);
            for (const Eigen::Vector3i &t : surface.triangles)
                for (int k = 0; k < 3; ++k)
                {
                    lo = lo.cwiseMin(surface.vertices[t[k]]);
                    hi = hi.cwiseMax(surface.vertices[t[k]]);
                }
        }

        namespace
        {
            enum class HitKind
            {
                None,
                Floor,
                Box,
                Cylinder,
                Mesh,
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
                for (std::size_t i = 0; i < w.meshes.size(); ++i)
                    consider(rayMesh(w.meshes[i], o, d, tMin, best), HitKind::Mesh, i);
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
                case HitKind::Mesh:
                    hit.object = meshes[index].name;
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
                double c, s;
                yawCosSin(b.yaw, c, s);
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
            for (const MeshSolid &m : meshes)
            {
                if (!overlaps(m.lo.z(), m.hi.z(), zMin, zMax))
                    continue;
                // Its bounds' footprint is no farther than any of its triangles.
                const double bx = std::max({m.lo.x() - x, x - m.hi.x(), 0.0}),
                             by = std::max({m.lo.y() - y, y - m.hi.y(), 0.0});
                if (std::hypot(bx, by) >= best)
                    continue;
                for (std::size_t i = 0; i < m.surface.triangles.size(); ++i)
                    best = std::min(best, bandDistance(m.surface, i, x, y, zMin, zMax));
                // No surface over (x, y) in the band: the vertical line may still run inside the solid.
                if (best > 0.0 &&
                    insideMesh(m, Eigen::Vector3d(x, y, 0.5 * (std::max(zMin, m.lo.z()) + std::min(zMax, m.hi.z())))))
                    best = 0.0;
            }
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
            for (const MeshSolid &m : meshes)
            {
                lo = lo.cwiseMin(m.lo);
                hi = hi.cwiseMax(m.hi);
            }
            if (boxes.empty() && cylinders.empty() && meshes.empty())
                lo = hi = Eigen::Vector3d::Zero();
            return {lo, hi};
        }
    } // namespace sim
} // namespace arcnav
