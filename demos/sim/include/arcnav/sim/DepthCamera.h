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

#ifndef ARCNAV_SIM_DEPTH_CAMERA_
#define ARCNAV_SIM_DEPTH_CAMERA_

#include "arcnav/common/Image.h"
#include "arcnav/sim/World.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <limits>
#include <vector>

namespace arcnav
{
    namespace sim
    {
        /** \brief Pinhole intrinsics of a depth camera (pixels). */
        struct CameraIntrinsics
        {
            int width = 848;   ///< [px]
            int height = 480;  ///< [px]
            double fx = 425.0; ///< [px]
            double fy = 425.0; ///< [px]
            double cx = 424.0; ///< [px]
            double cy = 240.0; ///< [px]

            /** \brief RealSense D455 depth at 848x480 (about 87 x 58 degrees). */
            static CameraIntrinsics d455();
            /** \brief The same field of view at 212x120 (a quarter of the resolution). */
            static CameraIntrinsics d455Downscaled();
            /** \brief These intrinsics scaled by \a factor (e.g. 0.25). */
            CameraIntrinsics scaled(double factor) const;
        };

        /** \brief Depth camera settings. */
        struct DepthCameraParams
        {
            CameraIntrinsics intrinsics = CameraIntrinsics::d455(); ///< intrinsics
            double minRange = 0.4;         ///< closer returns are invalid [m] (depth, i.e. along the optical axis)
            double maxRange = 6.0;         ///< farther returns are invalid [m]
            double noiseCoefficient = 0.0; ///< depth noise stddev = this * depth^2 [1/m] (D455: about 0.002)
            bool invalidAsZero = false;    ///< write 0 for both kinds of "no return" (a raw 16-bit depth image)
            /** \brief Threads that cast the image, >= 0 (0: std::thread::hardware_concurrency(), at least 1; 1: on
                the calling thread). The image is the same for any count. */
            int threads = 0;
        };

        /** \brief Rotation from the camera optical frame (x right, y down, z forward) to a body frame whose x is
            forward and z up (REP 103 / REP 105). */
        Eigen::Matrix3d R_body_optical();

        /** \brief The usual mounting: optical frame at (x, y, z) in base_link, looking forward, pitched down by
            \a pitchDown [rad]. */
        Eigen::Isometry3d cameraMount(double x, double y, double z, double pitchDown = 0.0);

        /** \brief Renders depth images by casting one ray per pixel centre against the world's primitives
            analytically (boxes, cylinders, floor, people at the render time). */
        class DepthCamera
        {
        public:
            /** \brief A camera with these settings; throws arcnav::Error when DepthCameraParams::threads is
                negative. */
            explicit DepthCamera(const DepthCameraParams &params = DepthCameraParams());

            /** \brief Renders the world seen from the optical frame T_world_optical at \a time; noise (if any) is
                drawn from one generator per row of tiles, seeded with \a seed and the row: the same \a seed gives the
                same image, whatever DepthCameraParams::threads is. No return as REP 117 has it: +inf when nothing
                is within maxRange, -inf when the surface is closer than minRange (0 for both with
                DepthCameraParams::invalidAsZero). */
            DepthImage render(const World &world, const Eigen::Isometry3d &T_world_optical, double time = 0.0,
                              std::uint32_t seed = 0) const;

            /** \brief The ray through pixel centre (u, v) in the optical frame, scaled so that z = 1. */
            Eigen::Vector3d ray_optical(int u, int v) const;

            /** \brief The settings. */
            const DepthCameraParams &params() const
            {
                return params_;
            }

        private:
            DepthCameraParams params_;
        };
    } // namespace sim
} // namespace arcnav

#endif
