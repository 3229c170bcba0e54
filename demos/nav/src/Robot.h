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

// The simulated robot: simulator, EKF, cameras and the map it builds.

#ifndef ARCNAV_NAV_ROBOT_
#define ARCNAV_NAV_ROBOT_

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>

#include <Eigen/Geometry>
#include <octomap/OcTree.h>

#include "arcnav/mapping/Mapper.h"
#include "arcnav/mapping/HiddenSpace.h"
#include "arcnav/nav/Navigator.h"
#include "arcnav/sim/DepthCamera.h"
#include "arcnav/sim/DiffDriveSimulator.h"
#include "EkfTracker.h"
#include "SensorFaults.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            class DriveFrames;
            class PersonContact;
            class Safety;

            /** \brief The floor the robot has come near: every point within \e reach (m) of a position added, on a
                grid of 10 cm cells (a cell counts when its centre is within reach). */
            class Neighbourhood
            {
            public:
                explicit Neighbourhood(double reach) : reach_(reach)
                {
                }

                /** \brief The robot was at \e p. */
                void add(const Eigen::Vector2d &p);

                /** \brief Whether (x, y) is within reach of a position added. */
                bool near(double x, double y) const;

            private:
                static constexpr double cell = 0.1;
                static std::uint64_t key(long i, long j);
                double reach_;
                Eigen::Vector2d last_{Eigen::Vector2d::Constant(1e300)};
                std::unordered_set<std::uint64_t> cells_;
            };

            /** \brief A simulated robot with sensors, the EKF and the map: one "sense" step does what a robot's
                drivers and mapping node do. */
            struct Robot
            {
                RobotModel model;
                sim::DiffDriveSimulator sim;
                EkfTracker ekf;
                sim::DepthCamera mapCamera, liveCamera;
                std::shared_ptr<octomap::OcTree> tree;
                std::unique_ptr<Mapper> mapper;
                /** \brief When set, the changes of \e tree since its follower (LegPlanner) last took them: the
                    mapper's (Mapper::recordChanges) and the robot's own volume's. More than maxMapChanges of them are
                    dropped and \e mapChangesLost set: the follower then reads the whole map. */
                std::optional<MapChanges> mapChanges;
                bool mapChangesLost{false};
                static constexpr std::size_t maxMapChanges = std::size_t(1) << 22;
                /** \brief What the map frames showed to lie behind surfaces, in the planning body's height band. */
                HiddenSpace hidden;
                /** \brief Where the robot has mapped from, grown by DemoOptions::hiddenReach. */
                Neighbourhood visited;
                /** \brief How map frames become beams: every n-th pixel and row (1: every pixel), discretised to
                    their end voxels; pixels without a return within range (+inf) clear free space up to the camera's
                    range, at every n-th pixel and row. */
                DepthInsertOptions mapping{1, true, 1};
                double mappingMs{0.0};
                int mappingFrames{0};
                std::size_t mappedPixels{0}, mappedBeams{0}; ///< pixels looked at, beams cast (after discretising)
                bool clearedOnce{false};
                Pose2 lastCleared;
                /** \brief Bad data the simulated drivers hand on (none unless a run injects some). */
                SensorFaults faults;
                /** \brief Where the stack says it refused bad data (time, sentence); may be empty. */
                std::function<void(double, const std::string &)> report;
                /** \brief When set, every step offers it a frame of the drive, with \e followed, the path being
                    followed. */
                DriveFrames *frames{nullptr};
                std::vector<Eigen::Vector2d> followed;
                /** \brief When set, every step checks the true body against the world's people with it. */
                PersonContact *people{nullptr};
                /** \brief When set (with \e world, the true world its sensors see), every step senses with it and
                    passes the command through its collision monitor, and map frames keep moving tracks out. */
                Safety *safety{nullptr};
                const sim::World *world{nullptr};
                /** \brief Depth frames refused (map and live), pixels without data skipped in frames used. */
                std::size_t framesRejected{0}, pixelsWithoutData{0};

                Robot(const RobotModel &m, const Pose2 &start, std::uint32_t seed, bool downscaled,
                      double reach = DemoOptions{}.hiddenReach);
                /** \brief Advance the simulator by \e dt holding \e command (after the safety stage, if set) and fuse
                    the new messages. While the robot is blind (\e blindFor names a silent sensor, or silentSensor()
                    does) the safety stage holds it: a zero command, no give-way (a motion on a pose or a view that is
                    not known is a motion blind). */
                void step(double dt, const VelocityCommand &command, const std::string &blindFor = std::string());
                /** \brief The sensor the robot's pose rests on that has given no usable sample for silentAfter at
                    \e t ("odometry", "IMU"), else empty. */
                std::string silentSensor(double t) const;
                /** \brief Ten odometry periods, fifty IMU periods: longer than any gap between batches [s]. */
                static constexpr double silentAfter = 0.25;
                /** \brief The optical frame at the true pose (for rendering) and at the estimated pose (for mapping).
                 */
                Eigen::Isometry3d trueOptical() const;
                Eigen::Isometry3d estimatedOptical() const;
                /** \brief Render a map frame at the true pose and insert it at the EKF's pose; the robot's own volume
                    (unknown voxels inside its cylinder) is marked free; what the frame hides joins \e hidden, and the
                   EKF's position \e visited. */
                void mapFrame(const sim::World &world);
                /** \brief The frame \e camera (called \e name) took at \e t, after the faults: false when there is none
                   or it is unusable (checkDepthFrame: no data or saturated), which is counted and reported once per
                   kind. */
                bool acceptFrame(DepthImage &frame, double t, const sim::DepthCamera &camera, const char *name);

            private:
                bool reportedNoData_{false}, reportedSaturated_{false}, reportedPixels_{false};
                /** Mark the unknown voxels of the robot's volume at the EKF's pose free (once per 2 cm moved). */
                void clearOwnVolume();
            };
        } // namespace detail
    }     // namespace nav
} // namespace arcnav

#endif
