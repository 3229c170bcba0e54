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

#include "arcnav/sim/DepthCamera.h"

#include "arcnav/common/Error.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <random>
#include <string>
#include <system_error>
#include <thread>

namespace arcnav
{
    namespace sim
    {
        CameraIntrinsics CameraIntrinsics::d455()
        {
            return CameraIntrinsics{848, 480, 425.0, 425.0, 424.0, 240.0};
        }

        CameraIntrinsics CameraIntrinsics::d455Downscaled()
        {
            return d455().scaled(0.25);
        }

        CameraIntrinsics CameraIntrinsics::scaled(double factor) const
        {
            CameraIntrinsics k;
            k.width = static_cast<int>(std::lround(width * factor));
            k.height = static_cast<int>(std::lround(height * factor));
            k.fx = fx * factor;
            k.fy = fy * factor;
            k.cx = cx * factor;
            k.cy = cy * factor;
            return k;
        }

        Eigen::Matrix3d R_body_optical()
        {
            Eigen::Matrix3d R;
            // Columns: the optical x (right), y (down), z (forward) axes in the body frame (x fwd, y left, z up).
            R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
            return R;
        }

        Eigen::Isometry3d cameraMount(double x, double y, double z, double pitchDown)
        {
            Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
            T.linear() = Eigen::AngleAxisd(pitchDown, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_body_optical();
            T.translation() = Eigen::Vector3d(x, y, z);
            return T;
        }

        DepthCamera::DepthCamera(const DepthCameraParams &params) : params_(params)
        {
            if (params_.threads < 0)
                throw Error("depth camera", "threads", "expected an integer >= 0 (0: one per hardware thread)",
                            std::to_string(params_.threads));
        }

        Eigen::Vector3d DepthCamera::ray_optical(int u, int v) const
        {
            const CameraIntrinsics &k = params_.intrinsics;
            return Eigen::Vector3d((u + 0.5 - k.cx) / k.fx, (v + 0.5 - k.cy) / k.fy, 1.0);
        }

        namespace
        {
            /** Pixel rectangle [u0, u1) x [v0, v1). */
            struct PixelRect
            {
                int u0 = 0, v0 = 0, u1 = 0, v1 = 0;
                bool overlaps(const PixelRect &o) const
                {
                    return u0 < o.u1 && o.u0 < u1 && v0 < o.v1 && o.v0 < v1;
                }
            };

            /** Conservative image footprint of the convex hull of \a corners_world; false when it cannot be seen
                (behind the camera, beyond max range or outside the image). */
            template <std::size_t N>
            bool footprint(const std::array<Eigen::Vector3d, N> &corners_world,
                           const Eigen::Isometry3d &T_optical_world, const CameraIntrinsics &k, double maxRange,
                           PixelRect &rect)
            {
                double uMin = INFINITY, uMax = -INFINITY, vMin = INFINITY, vMax = -INFINITY, zMin = INFINITY,
                       zMax = -INFINITY;
                bool behind = false;
                for (const Eigen::Vector3d &c : corners_world)
                {
                    const Eigen::Vector3d p = T_optical_world * c;
                    zMin = std::min(zMin, p.z());
                    zMax = std::max(zMax, p.z());
                    if (p.z() < 1e-6)
                    {
                        behind = true;
                        continue;
                    }
                    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
                    uMin = std::min(uMin, u);
                    uMax = std::max(uMax, u);
                    vMin = std::min(vMin, v);
                    vMax = std::max(vMax, v);
                }
                if (zMax < 0.0 || zMin > maxRange)
                    return false;
                if (behind) // straddles the camera plane: the projection is unbounded, test everywhere
                {
                    rect = PixelRect{0, 0, k.width, k.height};
                    return true;
                }
                rect.u0 = std::max(0, static_cast<int>(std::floor(uMin)) - 1);
                rect.v0 = std::max(0, static_cast<int>(std::floor(vMin)) - 1);
                rect.u1 = std::min(k.width, static_cast<int>(std::ceil(uMax)) + 1);
                rect.v1 = std::min(k.height, static_cast<int>(std::ceil(vMax)) + 1);
                return rect.u0 < rect.u1 && rect.v0 < rect.v1;
            }

            std::array<Eigen::Vector3d, 8> corners(const Box &b)
            {
                std::array<Eigen::Vector3d, 8> out;
                const double c = std::cos(b.yaw), s = std::sin(b.yaw);
                for (int i = 0; i < 8; ++i)
                {
                    const Eigen::Vector3d local(((i & 1) ? 0.5 : -0.5) * b.size.x(),
                                                ((i & 2) ? 0.5 : -0.5) * b.size.y(),
                                                ((i & 4) ? 0.5 : -0.5) * b.size.z());
                    out[i] = b.center_world +
                             Eigen::Vector3d(c * local.x() - s * local.y(), s * local.x() + c * local.y(), local.z());
                }
                return out;
            }

            std::array<Eigen::Vector3d, 8> corners(const Cylinder &cyl)
            {
                std::array<Eigen::Vector3d, 8> out;
                for (int i = 0; i < 8; ++i)
                    out[i] = Eigen::Vector3d(cyl.center_world.x() + ((i & 1) ? cyl.radius : -cyl.radius),
                                             cyl.center_world.y() + ((i & 2) ? cyl.radius : -cyl.radius),
                                             cyl.zMin + ((i & 4) ? cyl.height : 0.0));
                return out;
            }

            constexpr int TILE = 16;

            /** Casts the rays through the pixels of \a tileRect against \a tile into \a image, drawing the noise
                (if any) from \a rng. */
            void castTile(const DepthCamera &camera, const World &tile, const Eigen::Isometry3d &T_world_optical,
                          const PixelRect &tileRect, std::mt19937 &rng, std::normal_distribution<double> &normal,
                          DepthImage &image)
            {
                const DepthCameraParams &params = camera.params();
                // No return, as REP 117 encodes it: +inf when nothing is within range, -inf when the nearest surface
                // is closer than the minimum range; 0 for both with invalidAsZero (a raw 16-bit depth image).
                const float nothing = params.invalidAsZero ? 0.0f : std::numeric_limits<float>::infinity();
                const float tooClose = params.invalidAsZero ? 0.0f : -std::numeric_limits<float>::infinity();
                const Eigen::Vector3d origin = T_world_optical.translation();
                const Eigen::Matrix3d R = T_world_optical.linear();
                for (int v = tileRect.v0; v < tileRect.v1; ++v)
                    for (int u = tileRect.u0; u < tileRect.u1; ++u)
                    {
                        // The ray has z = 1 in the optical frame, so its parameter at the hit is the depth.
                        const Eigen::Vector3d d_world = R * camera.ray_optical(u, v);
                        const double depthHit = tile.raycastDistance(origin, d_world, 0.0, params.maxRange);
                        float value = depthHit < params.minRange ? tooClose : nothing;
                        if (depthHit >= params.minRange && depthHit <= params.maxRange)
                        {
                            double depth = depthHit;
                            if (params.noiseCoefficient > 0.0)
                                depth += params.noiseCoefficient * depth * depth * normal(rng);
                            value = static_cast<float>(depth);
                        }
                        image.metres[static_cast<std::size_t>(v) * image.width + u] = value;
                    }
            }

            /** One frame's primitives and their image footprints: the shared, read-only input of the tile rows. */
            struct Footprints
            {
                std::vector<Cylinder> cylinders; ///< the world's and the people placed at the render time
                std::vector<std::pair<PixelRect, std::size_t>> boxRects, cylinderRects;
                std::vector<std::pair<PixelRect, std::array<Eigen::Vector3d, 3>>> triangleRects;
            };

            /** The image footprints, seen from T_optical_world, of the world's primitives and of its people at
                \a time. */
            Footprints footprints(const World &world, const Eigen::Isometry3d &T_optical_world, double time,
                                  const DepthCameraParams &params)
            {
                const CameraIntrinsics &k = params.intrinsics;
                Footprints f;
                // People move: place them once for this frame, as cylinders.
                f.cylinders = world.cylinders;
                for (const CrossingPerson &p : world.people)
                {
                    Cylinder c;
                    c.name = p.name;
                    c.center_world = p.position(time);
                    c.radius = p.radius;
                    c.height = p.height;
                    f.cylinders.push_back(c);
                }
                PixelRect rect;
                for (std::size_t i = 0; i < world.boxes.size(); ++i)
                    if (footprint(corners(world.boxes[i]), T_optical_world, k, params.maxRange, rect))
                        f.boxRects.emplace_back(rect, i);
                for (std::size_t i = 0; i < f.cylinders.size(); ++i)
                    if (footprint(corners(f.cylinders[i]), T_optical_world, k, params.maxRange, rect))
                        f.cylinderRects.emplace_back(rect, i);
                // A mesh's triangles are primitives of their own: a tile tests only the few that cover it.
                for (const MeshSolid &m : world.meshes)
                    for (const Eigen::Vector3i &t : m.surface.triangles)
                    {
                        const std::array<Eigen::Vector3d, 3> corners{m.surface.vertices[t[0]], m.surface.vertices[t[1]],
                                                                     m.surface.vertices[t[2]]};
                        if (footprint(corners, T_optical_world, k, params.maxRange, rect))
                            f.triangleRects.emplace_back(rect, corners);
                    }
                return f;
            }

            /** Fills the scratch world \a tile with the primitives whose footprints overlap \a tileRect. */
            void gatherTile(const World &world, const Footprints &f, const PixelRect &tileRect, World &tile)
            {
                tile.boxes.clear();
                tile.cylinders.clear();
                for (const auto &[r, i] : f.boxRects)
                    if (r.overlaps(tileRect))
                        tile.boxes.push_back(world.boxes[i]);
                for (const auto &[r, i] : f.cylinderRects)
                    if (r.overlaps(tileRect))
                        tile.cylinders.push_back(f.cylinders[i]);
                if (world.meshes.empty())
                    return;
                // One mesh of the triangles over this tile, kept between tiles (with none it hits nothing).
                tile.meshes.resize(1);
                TriangleMesh &surface = tile.meshes[0].surface;
                surface.vertices.clear();
                surface.triangles.clear();
                for (const auto &[r, corners] : f.triangleRects)
                    if (r.overlaps(tileRect))
                    {
                        const int n = static_cast<int>(surface.vertices.size());
                        surface.vertices.insert(surface.vertices.end(), corners.begin(), corners.end());
                        surface.triangles.emplace_back(n, n + 1, n + 2);
                    }
                tile.meshes[0].updateBounds();
            }

            /** Runs \a work on \a threads threads, the calling one among them (so 1 runs it inline), and rethrows
                on the calling thread the first exception any of them threw. When no more threads can be started,
                the ones running do all the work: \a work takes its share from a common counter. */
            template <typename Work>
            void runOnThreads(int threads, const Work &work)
            {
                std::vector<std::exception_ptr> errors(threads);
                auto guarded = [&](int i)
                {
                    try
                    {
                        work();
                    }
                    catch (...)
                    {
                        errors[i] = std::current_exception();
                    }
                };
                std::vector<std::thread> workers;
                workers.reserve(threads - 1);
                for (int i = 1; i < threads; ++i)
                {
                    try
                    {
                        workers.emplace_back(guarded, i);
                    }
                    catch (const std::system_error &)
                    {
                        break;
                    }
                }
                guarded(0);
                for (std::thread &t : workers)
                    t.join();
                for (const std::exception_ptr &e : errors)
                    if (e)
                        std::rethrow_exception(e);
            }
        } // namespace

        DepthImage DepthCamera::render(const World &world, const Eigen::Isometry3d &T_world_optical, double time,
                                       std::uint32_t seed) const
        {
            const CameraIntrinsics &k = params_.intrinsics;
            DepthImage image;
            image.width = k.width;
            image.height = k.height;
            image.time = time;
            image.metres.assign(static_cast<std::size_t>(k.width) * k.height, 0.0f);
            // Each primitive's image footprint; rays are cast per tile against the primitives overlapping it only.
            const Footprints f = footprints(world, T_world_optical.inverse(), time, params_);

            // Rows of tiles differ much in cost (the floor and the tables against the empty space above them), so
            // each thread takes the next row from a common counter, with a scratch world of its own. Each row
            // draws its noise from a generator of its own, so that the image does not depend on who cast what.
            const int tileRows = (k.height + TILE - 1) / TILE;
            std::atomic<int> nextRow{0};
            auto castRows = [&]
            {
                World tile;
                tile.floor = world.floor;
                for (int row = nextRow++; row < tileRows; row = nextRow++)
                {
                    std::seed_seq seeds{seed, static_cast<std::uint32_t>(row)};
                    std::mt19937 rng(seeds);
                    std::normal_distribution<double> normal(0.0, 1.0);
                    const int tv = row * TILE;
                    for (int tu = 0; tu < k.width; tu += TILE)
                    {
                        const PixelRect tileRect{tu, tv, std::min(tu + TILE, k.width), std::min(tv + TILE, k.height)};
                        gatherTile(world, f, tileRect, tile);
                        castTile(*this, tile, T_world_optical, tileRect, rng, normal, image);
                    }
                }
            };
            const int threads =
                params_.threads > 0 ? params_.threads : static_cast<int>(std::thread::hardware_concurrency());
            runOnThreads(std::clamp(threads, 1, std::max(1, tileRows)), castRows);
            return image;
        }
    } // namespace sim
} // namespace arcnav
