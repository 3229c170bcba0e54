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

#ifndef ARCNAV_CONTROL_COLLISION_MONITOR_
#define ARCNAV_CONTROL_COLLISION_MONITOR_

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "arcnav/common/Messages.h"

namespace arcnav
{
    namespace control
    {
        /** \brief Parameters of CollisionMonitor; every one has a default (doc/stack.md lists them). */
        struct CollisionMonitorParams
        {
            double footprintRadius = 0.30; ///< the robot's round footprint [m]
            /** \brief Stop zone: the footprint grown by this [m]. A command that brings an obstacle into it (or,
                inside it, nearer) within the approach horizon is stopped or slowed. */
            double stopMargin = 0.05;
            /** \brief Slowdown zone: the footprint grown by this [m]; an obstacle in it ahead of the motion slows
                the robot to slowdownRatio. */
            double slowdownMargin = 0.10;
            double slowdownRatio = 0.5; ///< speed factor in the slowdown zones, in (0, 1]
            /** \brief A moving obstacle predicted within this of the footprint [m] within the horizon slows the robot
                to slowdownRatio. */
            double movingSlowdownMargin = 0.5;
            /** \brief Approach check: the commanded motion (from the current velocity within the acceleration
                limits) and the moving obstacles' predicted motion must keep out of the stop zone this long [s]; a
                static obstacle sooner scales the command by time to collision / this (Nav2's approach polygon),
                a moving one stops the robot, or makes it give way when it comes at the standing robot. */
            double timeBeforeCollision = 1.5;
            double simulationStep = 0.05;   ///< step of the predicted motion [s]
            double maxLinearAccel = 1.0;    ///< the base's limits for the predicted motion [m/s^2]
            double maxAngularAccel = 3.2;   ///< [rad/s^2]
            double minApproachSpeed = 0.05; ///< an approach slower than this stops the robot [m/s]
            /** \brief Give-way: a moving obstacle predicted to walk into the standing robot within this [s] makes it
                move out of the way, with the motion (of the candidates: forward at giveWaySpeed or half of it, or
                back at half of it, each straight or turning at +-giveWayTurnRate, for the whole horizon or a step of
                a third or two thirds of it and then standing) that keeps out of the stop zone of every obstacle,
                static and moving, over this horizon, preferring one after which the robot can stand for another
                horizon out of the way, then the shortest step, then the most clearance; when none keeps clear, the
                same with more of the room (back at giveWaySpeed too, turning at half and twice giveWayTurnRate as
                well); when none of those keeps clear either, the robot stands. */
            double giveWayHorizon = 3.0;
            double giveWaySpeed = 0.5;    ///< [m/s]
            double giveWayTurnRate = 1.0; ///< [rad/s]
            /** \brief Where a moving obstacle may be \e tau seconds ahead, for the commanded motion's check:
                anywhere between where it is now and where constant velocity takes it (it may slow down or stop),
                within a disc grown by predictionGrowth times its speed times \e tau, up to maxPredictionGrowth (it
                may turn: a turn of 0.25 rad takes it about that far off its line). Standing and the give-way motions
                are checked against the constant-velocity line. [rad] */
            double predictionGrowth = 0.25;
            double maxPredictionGrowth = 0.3; ///< [m]
            /** \brief A track slower than this keeps its constant-velocity prediction: its filter's speed is no surer
                than that of someone standing whose visible side changes as the robot drives round them. [m/s] */
            double minUncertainSpeed = 0.4;
            /** \brief Whether the standing robot would be walked into is judged on the wider prediction for a walking
                track heading at it within this angle of its line to the robot [rad], on the constant-velocity line
                for others: someone walking at the robot who turns or swerves a little still meets it, someone
                crossing ahead of it is waited for (stop), not given way to. */
            double approachCone = 0.7;
            /** \brief A person who paused (a moving track that stands) may set off again at any moment, and the
                tracker sees it walk only after some 0.3 m: a command whose motion over the approach horizon comes
                within this of such a track's disc [m] is capped at pausedPassSpeed. */
            double pausedPassMargin = 0.5;
            double pausedPassSpeed = 0.2; ///< [m/s]: stops within 2 cm at maxLinearAccel
            /** \brief The slow pass caps only a motion that comes nearer to the standing track (by 1 cm or more over
                the approach horizon): a robot that drives away from someone who sets off, or keeps as far, has
                their walk's distance and its own motion to stop in, where one that drives towards them has less
                than the tracker's 0.3 m. false: every motion within pausedPassMargin is capped. */
            bool fullSpeedAway = true;
            /** \brief No speed passes a person who paused this near [m]: one who sets off from here towards the
                robot reaches it before the tracker sees them walk (some 0.3 s at 1 m/s). A command whose motion comes
                within this of their disc is scaled as an approach to a static obstacle (a stop at its edge); one that
                keeps as far or moves away passes. A possible person is passed at pausedPassSpeed alone: it is as
                often a column of the building. */
            double pausedStopMargin = 0.3;
            /** \brief A person (a moving track, walking or paused) this near the footprint [m] stops every command
                that moves the robot (a turn on the spot does not): at a hand's breadth the robot stands until they
                step away, whether it would drive or give way. */
            double personStopMargin = 0.1;
        };

        /** \brief An obstacle that moves (a track): where it is at the monitor's time, its velocity and size. */
        struct MovingObstacle
        {
            int id{-1};
            Eigen::Vector2d position_world{Eigen::Vector2d::Zero()}; ///< [m]
            Eigen::Vector2d velocity_world{Eigen::Vector2d::Zero()}; ///< [m/s]
            double radius{0.25};                                     ///< [m]
            /** \brief Something standing that may be a person who has stood since before the robot looked: its
                points stay static obstacles, and it is passed as a person who paused (pausedPassSpeed). */
            bool possible{false};
        };

        /** \brief What the monitor did with a command. */
        enum class MonitorAction
        {
            Pass,     ///< the command goes to the wheels as it is
            Slowdown, ///< an obstacle in a slowdown zone: the speed scaled by slowdownRatio
            Approach, ///< a static obstacle within the approach horizon: the command scaled
            Stop,     ///< zero command: a contact predicted, and standing is safe
            GiveWay   ///< a moving obstacle comes at the standing robot: a motion away from it
        };

        /** \brief Name of an action, for logs ("pass", "slow down", ...). */
        const char *toString(MonitorAction action);

        /** \brief The monitor's answer for one command. */
        struct MonitorDecision
        {
            MonitorAction action{MonitorAction::Pass};
            VelocityCommand command;                                         ///< what to send to the wheels
            double clearance{std::numeric_limits<double>::infinity()};       ///< footprint to nearest obstacle now [m]
            double timeToCollision{std::numeric_limits<double>::infinity()}; ///< along the command [s]
            int obstacle{-1}; ///< the moving obstacle that decided (-1: the static points, or none)
            /** \brief The static points alone decided: an approach to them, or a stop before them. */
            bool byStatic{false};
            std::string reason; ///< one sentence
        };

        /** \brief The stage between the controller and the wheels, as Nav2's Collision Monitor: it checks each
            velocity command against the live obstacle points (static and moving alike: whatever the sensors return
            now, independent of the map and the planner) and the moving obstacles' predicted motion, with stop and
            slowdown zones round the round footprint and an approach check (time to collision along the commanded
            motion); it logs each change of its decision. */
        class CollisionMonitor
        {
        public:
            explicit CollisionMonitor(const CollisionMonitorParams &params = CollisionMonitorParams());

            /** \brief The obstacles sensed at time \e t: live points [m, world frame, in the robot's height band]
                and the moving obstacles (their positions at \e t). Points within a moving obstacle's radius + 0.1 m
                belong to it and are not static. \e map_world: the map's occupied cells near the robot in its height
                band, for the give-way motions alone (a robot that turns or backs away moves where the live sensors
                may not look: a table top above the scan plane and out of the camera's view); points on a moving
                obstacle drop out of them too. */
            void setObstacles(double t, const std::vector<Eigen::Vector2d> &points_world,
                              std::vector<MovingObstacle> moving,
                              const std::vector<Eigen::Vector2d> &map_world = std::vector<Eigen::Vector2d>());

            /** \brief As above, with the map's cells asked of \e map_source only when a give-way motion is weighed
                (at most once until the next setObstacles()): most decisions need none of them. \e map_source is
                not kept past the next setObstacles(). */
            void setObstacles(double t, const std::vector<Eigen::Vector2d> &points_world,
                              std::vector<MovingObstacle> moving,
                              std::function<std::vector<Eigen::Vector2d>()> map_source);

            /** \brief The command to send at time \e t for \e command, the robot at \e pose moving at \e current. A
                zero command is checked too: a moving obstacle that would reach the standing robot makes it give way
                when a give-way motion keeps clear longer. */
            MonitorDecision check(double t, const Pose2 &pose, const VelocityCommand &current,
                                  const VelocityCommand &command);

            /** \brief The robot is blind at \e t (\e why: a sensor its pose or view rests on is silent): a stop
                (zero command), whatever the obstacles; no give-way, since a motion on a pose that is not known is a
                motion blind. Logged as check()'s decisions are; a give-way under way ends. */
            MonitorDecision hold(double t, const std::string &why);

            /** \brief check() without logging: what the monitor would do with \e command. */
            MonitorDecision evaluate(double t, const Pose2 &pose, const VelocityCommand &current,
                                     const VelocityCommand &command) const;

            /** \brief Each change of decision: "12.35 s: stop (...)". */
            const std::vector<std::string> &log() const
            {
                return log_;
            }
            const CollisionMonitorParams &params() const
            {
                return params_;
            }

        private:
            /** \brief The predicted motion under a command: when it first enters the stop zone (or, inside it, comes
                nearer), its least clearance, and to what. */
            struct Prediction
            {
                double timeToCollision{std::numeric_limits<double>::infinity()};
                double minClearance{std::numeric_limits<double>::infinity()};
                double minMovingClearance{std::numeric_limits<double>::infinity()};
                double minPausedClearance{std::numeric_limits<double>::infinity()}; ///< to moving tracks that stand
                /** \brief The same, counting only the standing tracks the motion comes nearer to (1 cm or more than
                    where it starts). */
                double minPausedClearanceNearer{std::numeric_limits<double>::infinity()};
                /** \brief When the motion first comes within pausedStopMargin of a person who paused (or, inside it,
                    nearer). */
                double timeToPausedZone{std::numeric_limits<double>::infinity()};
                int obstacle{-1}; ///< the moving obstacle hit first (-1: static or none)
            };
            /** \brief The motion under \e command for \e moveFor seconds, then standing, over \e horizon. */
            Prediction predict(double t, const Pose2 &pose, const VelocityCommand &current,
                               const VelocityCommand &command, double horizon, Pose2 *end = nullptr,
                               VelocityCommand *endVelocity = nullptr,
                               double moveFor = std::numeric_limits<double>::infinity(), bool uncertain = false,
                               bool withMap = false, bool approachingOnly = false) const;
            /** \brief Footprint clearance at \e c [m] at \e t to the static points and the moving obstacles
                (\e uncertain: each anywhere it may be, see predictionGrowth; else at constant velocity); \e id the
                nearest moving obstacle when it is the nearest thing (else -1); \e moving the moving ones' alone, at
                constant velocity; \e paused (when given) the standing ones' alone, \e pausedPeople those of them that
                are no possible people; \e withMap: the map's points too. */
            double clearanceAt(const Eigen::Vector2d &c, double t, int &id, double &moving, bool uncertain,
                               double *paused = nullptr, bool withMap = false, double *pausedPeople = nullptr,
                               bool approachingOnly = false) const;
            /** \brief Footprint clearance at \e c [m] to the tracks of people (walking or paused) where they are now.
             */
            double personClearance(const Eigen::Vector2d &c) const;
            /** \brief The clearance from a footprint at \e c to \e m if it stands (infinite if it walks). */
            double standingDistance(const MovingObstacle &m, const Eigen::Vector2d &c) const;
            /** \brief Caps \e d's command at pausedPassSpeed when \e p passes a moving track that stands within
                pausedPassMargin (+ \e grow, the slowdown's hysteresis); the reason names the standing track nearest
                to the robot at \e pose. */
            void passPaused(const Prediction &p, const Pose2 &pose, double grow, MonitorDecision &d) const;
            /** \brief The best give-way motion at \e t (action GiveWay), or Stop when none keeps clear. */
            MonitorDecision giveWay(double t, const Pose2 &pose, const VelocityCommand &current) const;
            /** \brief The best of the motions at \e speeds and \e turnRates (each whole or as a step), against the
                people's \e uncertain prediction (see predictionGrowth) or their constant-velocity line. */
            MonitorDecision giveWay(double t, const Pose2 &pose, const VelocityCommand &current,
                                    const std::vector<double> &speeds, const std::vector<double> &turnRates,
                                    bool uncertain) const;
            void record(double t, const MonitorDecision &d);

            CollisionMonitorParams params_;
            double stamp_{0.0};
            std::vector<Eigen::Vector2d> points_;
            /** \brief The points of \p in that lie on no moving obstacle (within its radius + 0.1 m). */
            std::vector<Eigen::Vector2d> offTracks(const std::vector<Eigen::Vector2d> &in) const;
            /** \brief Take the map's cells from mapSource_ if not yet taken. */
            void takeMapPoints() const;

            std::function<std::vector<Eigen::Vector2d>()> mapSource_;
            mutable std::vector<Eigen::Vector2d> mapPoints_; ///< for the give-way motions, once taken
            mutable bool mapPointsTaken_{true};
            std::vector<MovingObstacle> moving_;
            MonitorAction last_{MonitorAction::Pass};
            VelocityCommand lastGiveWay_; ///< the last give-way motion
            std::vector<std::string> log_;
        };
    } // namespace control
} // namespace arcnav

#endif
