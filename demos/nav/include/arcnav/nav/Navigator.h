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

#ifndef ARCNAV_NAV_NAVIGATOR_
#define ARCNAV_NAV_NAVIGATOR_

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arcnav/common/Progress.h"
#include "arcnav/sim/World.h"
#include "arcnav/world/Body.h"

namespace arcnav
{
    namespace nav
    {
        /** \brief The robot as the stack sees it: a vertical cylinder (the simulator's body) with a depth camera. */
        struct RobotModel
        {
            double radius{0.30};        ///< footprint radius of the true body [m]
            double height{1.0};         ///< top of the true body [m]
            double cameraForward{0.20}; ///< camera position ahead of base_link [m]
            double cameraHeight{0.25};  ///< camera height (the 2D slice's sensor height) [m]
            /** \brief Distance the planner keeps between the planning body and mapped obstacles [m], for the EKF's
                drift (a few centimetres over a run) and the follower's tracking error. */
            double planningMargin{0.05};
            /** \brief Height of the floor in the odometry frame [m]: the mapper's ground filter plane. */
            static constexpr double floorHeight = 0.0;
            /** \brief The planning body: two spheres of radius 0.36 m on the axis at 0.42 m and 0.81 m. They cover the
                cylinder of \e radius from 0.22 m to 1.0 m (every obstacle of the built-in worlds stands on the floor
                and reaches above 0.22 m) and stay 6 cm above the floor voxels. The body is symmetric about its axis,
                so its validity does not depend on the heading. */
            Body planningBody() const;

            /** \brief The vertical cylinder round the planning body's spheres (not grown by the margin). */
            struct Extent
            {
                double radius, zMin, zMax; ///< [m]
            };

            /** \brief The planning body's extent. */
            Extent planningExtent() const;
        };

        /** \brief How the ground robot plans through space its map calls unknown. */
        enum class UnknownSpace
        {
            /** \brief Unknown space near where the robot has been (DemoOptions::hiddenReach) that a map frame
                showed to lie behind a surface (HiddenSpace) is an obstacle; other unknown space (never in view: above
               or below the camera's vertical field of view, behind the robot, beyond range; or in view between beams)
               is free for planning. The follower re-checks the path on every map frame and replans when the map has
               filled in an obstacle on it. */
            Hidden,
            /** \brief Every unknown voxel is an obstacle: the robot plans in mapped free space only, and heads for
                mapped free poses nearer the goal (waypoints) when the goal is not in it. */
            Occupied
        };

        /** \brief "hidden" or "occupied". */
        const char *toString(UnknownSpace policy);

        /** \brief The policy named \e text ("hidden" or "occupied"); throws arcnav::Error naming \e input. */
        UnknownSpace parseUnknownSpace(const std::string &text, const std::string &input = "--unknown");

        /** \brief Bad sensor data injected into a run (`arcnav demo --fault`), to see the stack refuse it. */
        struct SensorFault
        {
            enum class Kind
            {
                ImuNonFinite,      ///< "imu-nan": IMU samples with a NaN yaw rate and an infinite acceleration
                OdometryNonFinite, ///< "odom-nan": odometry with a NaN forward speed
                StampBack,         ///< "stamp-back": odometry and IMU stamped 5 s in the past
                StampAhead,        ///< "stamp-ahead": odometry and IMU stamped 5 s in the future
                ImuMissing,        ///< "imu-missing": no IMU samples
                OdometryMissing,   ///< "odom-missing": no odometry
                CameraMissing,     ///< "camera-missing": no depth frames (map and live)
                DepthNaN,          ///< "depth-nan": every other pixel of every depth frame NaN
                DepthZero,         ///< "depth-zero": depth frames of zeros (no data)
                DepthMax           ///< "depth-max": depth frames saturated at 65.535 m (the 16-bit maximum)
            };
            Kind kind;
            double start;    ///< simulated time [s]
            double duration; ///< [s]

            bool active(double t) const
            {
                return t >= start && t < start + duration;
            }
        };

        /** \brief The fault's name, as parseSensorFault() reads it ("imu-nan", ...). */
        const char *toString(SensorFault::Kind kind);

        /** \brief "KIND@START+DURATION" (seconds of simulated time, START >= 0, DURATION > 0), e.g. "imu-nan@18+2";
            throws arcnav::Error naming \e input and the known kinds. */
        SensorFault parseSensorFault(const std::string &text, const std::string &input = "--fault");

        /** \brief A line of progress or a logged decision. */
        using LogFunction = std::function<void(const std::string &)>;

        /** \brief A box that appears in the world while the robot follows its path, as if dropped there: the
            sensors and the true-world collision check see it from then on. */
        struct DroppedBox
        {
            Box box;
            /** \brief When [s of simulated time]; a box already due when following starts appears then. */
            double time{0.0};
        };

        /** \brief Options of runDemo(); every one has a default. */
        struct DemoOptions
        {
            std::string world{"lab"};              ///< "lab", "corridor" or a world YAML file
            bool hasGoal{false};                   ///< use \e goal instead of the world's default goal
            Eigen::Vector2d goal{0.0, 0.0};        ///< goal position [m]
            bool hasStart{false};                  ///< use \e start instead of the world's default start
            Eigen::Vector3d start{0.0, 0.0, 0.0};  ///< start pose x, y, yaw
            std::string outDir{"arcnav_demo_out"}; ///< output folder (created)
            bool shortMode{false};                 ///< CI: downscaled camera, shorter mapping drive, shorter budgets
            std::uint32_t seed{1};                 ///< simulator, sensor noise and planner seed
            double planTime{-1.0};                 ///< planning budget [s]; < 0: 1.5 s (short) or 3 s
            double waitTimeout{3.0};               ///< how long to wait for a blocked path before replanning [s]
            /** \brief While driving, plan again on the latest map this often [s] (at the next map frame, every 1 s),
                and take the new path when it is shorter (by 10 %, at least 0.25 m) or reaches the goal where the
                current one ends at a waypoint; infinity: replan only when the map blocks the path or after a wait. */
            double replanPeriod{1.0};
            /** \brief The planning budget of those replans [s]. */
            double replanTime{0.25};
            int mapStride{1}; ///< map every n-th pixel and row of a depth frame (1: every one)
            UnknownSpace unknown{UnknownSpace::Hidden}; ///< how the robot plans through unknown space
            /** \brief Under UnknownSpace::Hidden, hidden voxels this near (m, horizontally) a position the robot
                has mapped from are obstacles; farther ones are free for planning until the robot comes near. */
            double hiddenReach{1.5};
            /** \brief The goal counts as reached when the robot stops this near it (m; Nav2's goal checker default):
                when the map calls the goal itself blocked, the robot heads for the nearest free pose instead. */
            double goalTolerance{0.25};
            /** \brief The crossing person (the world's first) stops where its route crosses the first planned path
                for this long [s], if it has not passed that point yet; < 0: it walks on as the world file says;
                infinity: it stays there for good (the robot waits, then replans around it). */
            double personStop{-1.0};
            double maxDriveTime{-1.0};       ///< give up following after this [s]; < 0: 60 s (short) or 150 s
            std::vector<SensorFault> faults; ///< bad sensor data to inject (none by default)
            std::vector<DroppedBox> drops;   ///< boxes that appear while the robot follows its path (none)
            /** \brief The collision monitor between the controller and the wheels (stop and slowdown zones, the
                approach check, giving way); false: commands go to the wheels unchecked. */
            bool collisionMonitor{true};
            /** \brief Track what moves (safety lidar and live depth points the map does not explain): the tracks'
                predicted motion feeds the collision monitor, their points are kept out of the map, and a goal they
                hold is waited for; false: none of that. */
            bool tracking{true};
            /** \brief Back-up recovery: when the collision monitor's stop before a static obstacle outlasts the wait
                again where the robot stood at the last such timeout, the robot backs off before it replans (see
                doc/stack.md); false: it replans where it stands. */
            bool backUp{true};
            /** \brief The collision monitor slows down past a standing person only while its motion comes nearer to
                them (CollisionMonitorParams::fullSpeedAway; see doc/stack.md); false: also while it drives away. */
            bool fullSpeedAway{true};
            /** \brief Write the drive as a PNG sequence, a frame every second of simulated time, into outDir/drive. */
            bool animate{false};
            LogFunction log;   ///< decisions and phase lines (may be empty)
            Progress progress; ///< progress bars (may be empty)
        };

        /** \brief Everything the demo measured. */
        struct DemoSummary
        {
            std::string world;
            double ekfRmse{0.0}, odometryRmse{0.0}, ekfMaxError{0.0};
            /** The gyro's yaw-rate bias as learned at standstill and as simulated (at the end) [rad/s], and the
                still windows that taught it. */
            double gyroBiasLearned{0.0}, gyroBiasTrue{0.0};
            std::size_t gyroBiasWindows{0};
            std::size_t mapLeaves{0}, mapMemoryBytes{0}, fieldMemoryBytes{0};
            double firstSolutionSeconds{0.0}, firstCost{0.0}, finalCost{0.0};
            double pathLength{0.0}, smoothedLength{0.0};
            double minMapClearance{0.0};   ///< planning body vs map (floor included) along the smoothed path [m]
            double minBandClearance{-1.0}; ///< robot edge vs the mapped obstacles of its height band [m] (< 0: n/a)
            double minWorldClearance{0.0}; ///< true static world vs the robot cylinder along the driven path [m]
            bool smoothed{false};
            std::size_t stretchesReverted{0};
            double curvatureBefore{0.0}, curvatureAfter{0.0}; ///< the smoother's sums of squared turning angles
            /** Shape of the planner's and the smoothed path, both resampled every 0.1 m: largest curvature [1/m] and
                total turning [rad]. */
            double maxCurvatureBefore{0.0}, maxCurvatureAfter{0.0}, turningBefore{0.0}, turningAfter{0.0};
            int collisions{0}; ///< entries of the true body into static geometry along the driven trajectory
            /** Entries of the true body into a person, over the whole run (mapping drive included): all of them, those
                while the robot moved (forward speed at least 5 cm/s at any step of the contact: a run with one is not
                a success) and those while it stood throughout (the person walked into it). */
            int personContacts{0}, personContactsMoving{0}, personContactsStanding{0};
            /** Closest approach of the robot's edge to a person's [m], over the run and while the robot moved (the
                steps at 5 cm/s or more; negative: in contact, and then a contact while moving is counted; infinity:
                no people, or never moved). */
            double minPersonClearance{std::numeric_limits<double>::infinity()};
            double minPersonClearanceMoving{std::numeric_limits<double>::infinity()};
            int waits{0}, replans{0};
            /** The collision monitor's decisions (onsets of each) and the tracker's moving tracks; map-frame pixels on
                moving tracks kept out of the map. */
            int monitorStops{0}, monitorGiveWays{0}, monitorSlowdowns{0}, monitorApproaches{0}, movingTracks{0};
            std::size_t pixelsMasked{0};
            /** Occupied voxels freed where a moving track came from (a person the map held before they walked). */
            std::size_t voxelsCleared{0};
            bool personCrossesPath{false};            ///< the person's route crosses the first planned path ahead
            Eigen::Vector2d personCrossing{0.0, 0.0}; ///< where [m]
            double personCrossingAlong{0.0};          ///< how far along the planned path [m]
            bool goalReached{false};
            std::string ending;  ///< why the run ended: "goal reached", "goal unreachable: ...", "timeout: ..."
            std::string unknown; ///< the unknown-space policy, toString(UnknownSpace)
            bool collisionMonitor{true}, tracking{true}; ///< DemoOptions' switches of the safety stage
            int mapReplans{0};                           ///< new legs because a map frame showed the path blocked
            int drivingReplans{0}, betterPaths{0};       ///< plans on the latest map while driving, and those taken
            /** Bad sensor data refused: IMU and odometry samples (non-finite, stamped before the sensor's last one,
                or too far ahead of the clock), depth frames without data or saturated (map and live), and the
                pixels without data skipped in the frames that were used. */
            std::size_t imuRejected{0}, odometryRejected{0}, framesRejected{0}, pixelsWithoutData{0};
            std::size_t animationFrames{0}; ///< frames written (DemoOptions::animate)
            std::string animationDir;       ///< where: outDir/drive
            int sensorStops{0};             ///< stops because a sensor fell silent while following
            double blindSeconds{0.0};       ///< simulated time stopped for a silent sensor [s]
            double mappingFrameMs{0.0}, planSeconds{0.0}, smoothingMs{0.0}, controlStepUs{0.0};
            /** The planning world's distance field: builds (mean seconds each), updates with the voxels that
                changed (mean and worst ms); the planning map made for each plan (mean ms). */
            int fieldBuilds{0}, fieldUpdates{0};
            double fieldBuildSeconds{0.0}, fieldUpdateMs{0.0}, worstFieldUpdateMs{0.0}, planningMapMs{0.0};
            /** Plans (legs and replans) made, per simulated second, and their latency (planning map, distance
                field, planner, smoother) [s]. */
            int plansMade{0};
            double plansPerSecond{0.0}, meanPlanLatency{0.0}, worstPlanLatency{0.0};
            /** Median simulated time between consecutive replans while driving [s] (0 with fewer than two). */
            double replanIntervalSeconds{0.0};
            int mappingFrames{0};
            int mapWidth{0}, mapHeight{0}, mapStride{1};    ///< map frames and the pixel stride they were mapped at
            double pixelsPerFrame{0.0}, beamsPerFrame{0.0}; ///< pixels mapped, beams cast (after discretising)
            double simSeconds{0.0}, wallSeconds{0.0};
            double peakMemoryMiB{0.0};
            std::vector<std::string> decisions; ///< the logged decisions
            std::vector<std::string> files;     ///< what was written
        };

        /** \brief The demo: map at the EKF's pose, plan with 2BIT*, smooth, follow with regulated pure pursuit while
           the person crosses (wait, replan), write the outputs. Throws arcnav::Error naming the input on bad options.
         */
        DemoSummary runDemo(const DemoOptions &options);

        /** \brief The summary as the lines `arcnav demo` prints. */
        std::string formatSummary(const DemoSummary &summary);

        /** \brief Options of runCompare2d(). */
        struct Compare2dOptions
        {
            std::string outDir{"arcnav_compare2d_out"}; ///< output folder (created)
            bool shortMode{false};                      ///< downscaled camera
            std::uint32_t seed{1};                      ///< seed
            double planTime{2.0};                       ///< budget per plan [s]
            LogFunction log;                            ///< phase lines
            Progress progress;                          ///< progress bars
        };

        /** \brief One plan of the comparison, checked against the true 3D world. */
        struct PlanCheck
        {
            bool solved{false};
            double length{0.0};
            int collisionStretches{0};           ///< separate stretches of the path where the true body hits something
            double collisionLength{0.0};         ///< metres of path in collision
            std::vector<std::string> hitObjects; ///< names of the objects hit (ray casts at the body's rim)
            std::vector<Eigen::Vector2d> path;
            std::vector<Eigen::Vector2d> collisionPoints;
        };

        /** \brief The result of runCompare2d(). */
        struct Compare2dResult
        {
            PlanCheck plan2d, plan3d;
            Eigen::Vector2d start{0.0, 0.0}, goal{0.0, 0.0};
            std::string png;
        };

        /** \brief The paper's claim: in the lab, plan on the 2D slice at sensor height (robot-radius inflation) and in
            the 3D map, and count each path's collisions with the true 3D world. */
        Compare2dResult runCompare2d(const Compare2dOptions &options);

        /** \brief Options of runAerialDemo(). */
        struct AerialOptions
        {
            std::string outDir{"arcnav_aerial_out"}; ///< output folder (created)
            bool shortMode{false};                   ///< downscaled camera for the mapping drive
            std::uint32_t seed{1};                   ///< simulator and planner seed
            double planTime{-1.0};                   ///< budget per plan [s]; < 0: 1.5 s (short) or 3 s
            Eigen::Vector3d start{5.0, 2.3, 1.0};    ///< south of table_c [m]
            Eigen::Vector3d goal{4.6, 6.2, 0.5};     ///< north of it, beyond its chairs, low [m]
            double radius{0.2};                      ///< the flying robot's sphere [m]
            LogFunction log;                         ///< phase lines
            Progress progress;                       ///< progress bars
        };

        /** \brief What runAerialDemo() measured. */
        struct AerialSummary
        {
            Eigen::Vector3d start{0.0, 0.0, 0.0}, goal{0.0, 0.0, 0.0};
            double radius{0.0};
            bool solved{false};
            double firstSeconds{0.0}, finalCost{0.0};
            std::vector<Eigen::Vector3d> path; ///< every 2 cm
            double length{0.0}, maxHeight{0.0};
            int collisions{0};                 ///< path points whose sphere meets the true static world (must be 0)
            double minTrueClearance{0.0};      ///< sphere vs the true world (floor included) [m]
            std::vector<std::string> flewOver; ///< static objects under the path (not the walls)
            bool groundSolved{false};
            double groundLength{0.0};                ///< the ground robot's plan between the same (x, y)
            std::vector<Eigen::Vector2d> groundPath; ///< every ~5 cm
            double wallSeconds{0.0};
            std::vector<std::string> files;
        };

        /** \brief The aerial variant: the ground robot maps the lab; a flying robot (a sphere) plans with 2BIT* in
            R^3 through that 3D map, over table_c; the path is checked against the true world and compared with the
            ground robot's plan between the same points. Throws arcnav::Error naming the input on bad options. */
        AerialSummary runAerialDemo(const AerialOptions &options);

        /** \brief The aerial summary as `arcnav demo --aerial` prints it. */
        std::string formatAerialSummary(const AerialSummary &summary);

        /** \brief Load a simulator world: "lab", "corridor" or a YAML file. Throws arcnav::Error naming \e what. */
        sim::World loadSimWorld(const std::string &name, const std::string &what = "--world");
    } // namespace nav
} // namespace arcnav

#endif
