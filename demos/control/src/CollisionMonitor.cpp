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

#include "arcnav/control/CollisionMonitor.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace arcnav
{
    namespace control
    {
        namespace
        {
            std::string fmt(double x, int digits = 2)
            {
                std::ostringstream o;
                o.setf(std::ios::fixed);
                o.precision(digits);
                o << x;
                return o.str();
            }

            bool isZero(const VelocityCommand &c)
            {
                return std::abs(c.v) < 1e-6 && std::abs(c.w) < 1e-6;
            }

            double towards(double target, double current, double maxStep)
            {
                return current + std::clamp(target - current, -maxStep, maxStep);
            }

            VelocityCommand scaled(const VelocityCommand &c, double ratio)
            {
                return {c.v * ratio, c.w * ratio};
            }

            /** Whether a track walks (faster than 0.05 m/s); one that does not stands, as a person who paused or a
                possible person does. */
            bool walks(const MovingObstacle &m)
            {
                return m.velocity_world.norm() > 0.05;
            }
        } // namespace

        const char *toString(MonitorAction action)
        {
            switch (action)
            {
                case MonitorAction::Pass:
                    return "pass";
                case MonitorAction::Slowdown:
                    return "slow down";
                case MonitorAction::Approach:
                    return "approach";
                case MonitorAction::Stop:
                    return "stop";
                case MonitorAction::GiveWay:
                    return "give way";
            }
            return "?";
        }

        CollisionMonitor::CollisionMonitor(const CollisionMonitorParams &params) : params_(params)
        {
        }

        void CollisionMonitor::setObstacles(double t, const std::vector<Eigen::Vector2d> &points_world,
                                            std::vector<MovingObstacle> moving,
                                            const std::vector<Eigen::Vector2d> &map_world)
        {
            setObstacles(
                t, points_world, std::move(moving),
                map_world.empty() ? std::function<std::vector<Eigen::Vector2d>()>()
                                  : [map_world] { return map_world; });
        }

        void CollisionMonitor::setObstacles(double t, const std::vector<Eigen::Vector2d> &points_world,
                                            std::vector<MovingObstacle> moving,
                                            std::function<std::vector<Eigen::Vector2d>()> map_source)
        {
            stamp_ = t;
            moving_ = std::move(moving);
            points_ = offTracks(points_world);
            mapSource_ = std::move(map_source);
            mapPoints_.clear();
            mapPointsTaken_ = !mapSource_;
        }

        std::vector<Eigen::Vector2d> CollisionMonitor::offTracks(const std::vector<Eigen::Vector2d> &in) const
        {
            std::vector<Eigen::Vector2d> out;
            for (const Eigen::Vector2d &p : in)
            {
                const bool onTrack =
                    std::any_of(moving_.begin(), moving_.end(),
                                [&](const MovingObstacle &m)
                                { return !m.possible && (p - m.position_world).norm() < m.radius + 0.1; });
                if (!onTrack)
                    out.push_back(p);
            }
            return out;
        }

        void CollisionMonitor::takeMapPoints() const
        {
            if (mapPointsTaken_)
                return;
            mapPoints_ = offTracks(mapSource_());
            mapPointsTaken_ = true;
        }

        double CollisionMonitor::clearanceAt(const Eigen::Vector2d &c, double t, int &id, double &moving,
                                             bool uncertain, double *paused, bool withMap, double *pausedPeople,
                                             bool approachingOnly) const
        {
            if (paused)
                *paused = std::numeric_limits<double>::infinity();
            if (pausedPeople)
                *pausedPeople = std::numeric_limits<double>::infinity();
            double best = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector2d &p : points_)
                best = std::min(best, (p - c).squaredNorm());
            if (withMap)
                for (const Eigen::Vector2d &p : mapPoints_)
                    best = std::min(best, (p - c).squaredNorm());
            best = std::sqrt(best) - params_.footprintRadius;
            id = -1;
            moving = std::numeric_limits<double>::infinity();
            const double tau = std::max(0.0, t - stamp_);
            for (const MovingObstacle &m : moving_)
            {
                const Eigen::Vector2d way = tau * m.velocity_world;
                const double size = m.radius + params_.footprintRadius;
                // One that stands is an obstacle like a wall (approach, not stop-and-wait or give-way).
                const bool walking = walks(m);
                double d = (m.position_world + way - c).norm() - size;
                if (!walking && paused)
                    *paused = std::min(*paused, d);
                if (!walking && !m.possible && pausedPeople)
                    *pausedPeople = std::min(*pausedPeople, d);
                if (m.possible)
                    continue; // its points are the obstacle
                if (walking)
                {
                    moving = std::min(moving, d);
                    // Anywhere from where it is now to where constant velocity takes it (it may stop), within a
                    // growing disc (it may turn).
                    const double length2 = way.squaredNorm();
                    const double along =
                        length2 > 1e-12 ? std::clamp((c - m.position_world).dot(way) / length2, 0.0, 1.0) : 0.0;
                    // A turn takes it off the line by about its speed times the time times the turn's angle.
                    const double growth =
                        std::min(params_.predictionGrowth * m.velocity_world.norm() * tau, params_.maxPredictionGrowth);
                    // Only those heading at c (within approachCone), when asked: someone crossing ahead of the
                    // robot is waited for, not given way to.
                    const Eigen::Vector2d toC = c - m.position_world;
                    const bool heading =
                        !approachingOnly || toC.dot(m.velocity_world) >
                                                std::cos(params_.approachCone) * toC.norm() * m.velocity_world.norm();
                    if (uncertain && heading && m.velocity_world.norm() >= params_.minUncertainSpeed)
                        d = (m.position_world + along * way - c).norm() - size - growth;
                }
                if (d < best)
                {
                    best = d;
                    id = walking ? m.id : -1;
                }
            }
            return best;
        }

        double CollisionMonitor::standingDistance(const MovingObstacle &m, const Eigen::Vector2d &c) const
        {
            if (walks(m))
                return std::numeric_limits<double>::infinity();
            return (m.position_world - c).norm() - m.radius - params_.footprintRadius;
        }

        double CollisionMonitor::personClearance(const Eigen::Vector2d &c) const
        {
            double best = std::numeric_limits<double>::infinity();
            for (const MovingObstacle &m : moving_)
                if (!m.possible)
                    best = std::min(best, (m.position_world - c).norm() - m.radius - params_.footprintRadius);
            return best;
        }

        CollisionMonitor::Prediction CollisionMonitor::predict(double t, const Pose2 &pose,
                                                               const VelocityCommand &current,
                                                               const VelocityCommand &command, double horizon,
                                                               Pose2 *end, VelocityCommand *endVelocity, double moveFor,
                                                               bool uncertain, bool withMap, bool approachingOnly) const
        {
            Prediction p;
            const double dt = params_.simulationStep;
            const int steps = std::max(1, int(std::ceil(horizon / dt - 1e-9)));
            Pose2 x = pose;
            VelocityCommand v = current;
            int id = -1;
            double moving = 0.0;
            double previousPaused = 0.0, ignored = 0.0;
            double previous =
                clearanceAt({x.x, x.y}, t, id, moving, uncertain, &ignored, withMap, &previousPaused, approachingOnly);
            // Each standing track's distance from where the motion starts: the slow pass looks at those it nears.
            std::vector<double> standingFrom;
            for (const MovingObstacle &m : moving_)
                standingFrom.push_back(standingDistance(m, {x.x, x.y}));
            for (int k = 1; k <= steps; ++k)
            {
                const bool driving = (k - 1) * dt < moveFor - 1e-9;
                v.v = towards(driving ? command.v : 0.0, v.v, params_.maxLinearAccel * dt);
                v.w = towards(driving ? command.w : 0.0, v.w, params_.maxAngularAccel * dt);
                x.yaw += 0.5 * v.w * dt;
                x.x += v.v * dt * std::cos(x.yaw);
                x.y += v.v * dt * std::sin(x.yaw);
                x.yaw += 0.5 * v.w * dt;
                double paused = 0.0, pausedPeople = 0.0;
                const double c = clearanceAt({x.x, x.y}, t + k * dt, id, moving, uncertain, &paused, withMap,
                                             &pausedPeople, approachingOnly);
                p.minClearance = std::min(p.minClearance, c);
                p.minMovingClearance = std::min(p.minMovingClearance, moving);
                p.minPausedClearance = std::min(p.minPausedClearance, paused);
                for (std::size_t i = 0; i < moving_.size(); ++i)
                {
                    const double d = standingDistance(moving_[i], {x.x, x.y});
                    if (d < standingFrom[i] - 0.01)
                        p.minPausedClearanceNearer = std::min(p.minPausedClearanceNearer, d);
                }
                // Entering the stop zone, or coming nearer inside it: a standing robot in the zone is no contact.
                if (c < params_.stopMargin && c < previous - 1e-4 && !std::isfinite(p.timeToCollision))
                {
                    p.timeToCollision = k * dt;
                    p.obstacle = id;
                }
                if (pausedPeople < params_.pausedStopMargin && pausedPeople < previousPaused - 1e-4 &&
                    !std::isfinite(p.timeToPausedZone))
                    p.timeToPausedZone = k * dt;
                previous = c;
                previousPaused = pausedPeople;
            }
            if (end)
                *end = x;
            if (endVelocity)
                *endVelocity = v;
            return p;
        }

        MonitorDecision CollisionMonitor::giveWay(double t, const Pose2 &pose, const VelocityCommand &current) const
        {
            takeMapPoints();
            const double fast = params_.giveWaySpeed, slow = 0.5 * params_.giveWaySpeed;
            const double turn = params_.giveWayTurnRate;
            const std::vector<double> speeds{fast, slow, -slow}, turnRates{0.0, turn, -turn};
            // A motion of the wider set under way is kept while it stays clear, as one of the first.
            const auto among = [](const std::vector<double> &set, double x)
            { return std::find(set.begin(), set.end(), x) != set.end(); };
            const bool wider = last_ == MonitorAction::GiveWay &&
                               (!among(speeds, lastGiveWay_.v) || !among(turnRates, lastGiveWay_.w));
            MonitorDecision best;
            if (!wider)
                // Against everywhere the people may be (they stop and turn): a motion clear of the constant-velocity
                // line alone meets a walker who turns the way the robot stepped.
                best = giveWay(t, pose, current, speeds, turnRates, true);
            if (wider || best.action != MonitorAction::GiveWay)
                // None of those keeps clear: more of the room, backing as fast as going forward, turning tighter
                // and wider, against the people's constant-velocity line (of which there is more room clear).
                best = giveWay(t, pose, current, {fast, slow, -slow, -fast},
                               {0.0, turn, -turn, 0.5 * turn, -0.5 * turn, 2.0 * turn, -2.0 * turn}, false);
            return best;
        }

        MonitorDecision CollisionMonitor::giveWay(double t, const Pose2 &pose, const VelocityCommand &current,
                                                  const std::vector<double> &speeds,
                                                  const std::vector<double> &turnRates, bool uncertain) const
        {
            MonitorDecision best;
            best.action = MonitorAction::Stop;
            double bestClearance = -std::numeric_limits<double>::infinity();
            const double horizon = params_.giveWayHorizon;
            for (const double v : speeds)
                for (const double w : turnRates)
                    // A step aside and standing (in a furnished room there is often no room for more), or the
                    // motion for the whole horizon.
                    for (const double share : {1.0 / 3.0, 2.0 / 3.0, 1.0})
                    {
                        const double moveFor = share * horizon;
                        Pose2 end;
                        VelocityCommand endVelocity;
                        // Against the map too: the motion may go where the live sensors do not look.
                        const Prediction p =
                            predict(t, pose, current, {v, w}, horizon, &end, &endVelocity, moveFor, uncertain, true);
                        // Only a motion that keeps clear of everything: moving into someone is worse than standing.
                        if (!std::isinf(p.timeToCollision))
                            continue;
                        // Out of the way: standing where the motion ends, still clear for another horizon (backing
                        // off before someone walking on only puts the contact off); the shorter step; the more
                        // clearance. The motion already under way is kept while it stays clear (no switching
                        // between two).
                        const Prediction after =
                            predict(t + horizon, end, endVelocity, {0.0, 0.0}, horizon, nullptr, nullptr,
                                    std::numeric_limits<double>::infinity(), uncertain, true);
                        const double score = (std::isinf(after.timeToCollision) ? 100.0 : 0.0) + (1.0 - share) +
                                             std::min(1.0, std::min(p.minClearance, after.minClearance));
                        const bool same = last_ == MonitorAction::GiveWay && lastGiveWay_.v == v && lastGiveWay_.w == w;
                        if (same || score > bestClearance + 1e-9)
                        {
                            best.action = MonitorAction::GiveWay;
                            best.command = {v, w};
                            bestClearance = same ? std::numeric_limits<double>::infinity() : score;
                        }
                    }
            return best;
        }

        MonitorDecision CollisionMonitor::check(double t, const Pose2 &pose, const VelocityCommand &current,
                                                const VelocityCommand &command)
        {
            const MonitorDecision d = evaluate(t, pose, current, command);
            record(t, d);
            return d;
        }

        MonitorDecision CollisionMonitor::evaluate(double t, const Pose2 &pose, const VelocityCommand &current,
                                                   const VelocityCommand &command) const
        {
            MonitorDecision d;
            d.command = command;
            int nearestId = -1;
            double moving = 0.0;
            d.clearance = clearanceAt({pose.x, pose.y}, t, nearestId, moving, false);
            // The command's own motion against the people's uncertain prediction (they may stop or turn); standing
            // and the give-way motions against their constant-velocity line (else no way out would ever be clear).
            const double inf = std::numeric_limits<double>::infinity();
            const Prediction p =
                predict(t, pose, current, command, params_.timeBeforeCollision, nullptr, nullptr, inf, true);
            d.timeToCollision = p.timeToCollision;
            d.obstacle = p.obstacle;
            const double horizon = params_.timeBeforeCollision;
            // Would a moving obstacle walk into the robot if it stood? (After giving way, until it keeps 0.2 m more
            // than the stop margin: the robot does not step back into its way.)
            const Prediction standing =
                predict(t, pose, current, {0.0, 0.0}, params_.giveWayHorizon, nullptr, nullptr, inf, true, false, true);
            const bool walkedInto =
                standing.timeToCollision < params_.giveWayHorizon ||
                (last_ == MonitorAction::GiveWay && standing.minMovingClearance < params_.stopMargin + 0.2);
            const bool moves = !isZero(command);
            // Giving way takes time: look at the command over the give-way horizon, not the approach horizon.
            const Prediction later =
                moves ? predict(t, pose, current, command, params_.giveWayHorizon, nullptr, nullptr, inf, true) : p;
            const bool meets = later.obstacle >= 0 && later.timeToCollision < params_.giveWayHorizon;
            const double person = personClearance({pose.x, pose.y});
            if (person < params_.personStopMargin && (std::abs(command.v) > 1e-6 || walkedInto))
            {
                // No motion is safe this near someone: the robot stands until they step away (a turn on the spot
                // does not move the round footprint).
                d.action = MonitorAction::Stop;
                d.command = {0.0, command.w};
                d.reason = "a person " + fmt(person) + " m from the footprint: stand until they step away";
            }
            else if (walkedInto && (!moves || meets))
            {
                MonitorDecision g = giveWay(t, pose, current);
                g.clearance = d.clearance;
                g.timeToCollision = standing.timeToCollision;
                g.obstacle = standing.obstacle;
                g.reason = "obstacle " + std::to_string(standing.obstacle) +
                           " (moving) comes at the standing robot (stop zone in " + fmt(standing.timeToCollision) +
                           " s): " +
                           (g.action == MonitorAction::GiveWay
                                ? "move at " + fmt(g.command.v) + " m/s, " + fmt(g.command.w) + " rad/s"
                                : std::string("no motion keeps clear: stand"));
                d = g;
            }
            else if (p.timeToCollision < horizon && p.obstacle >= 0)
            {
                // A moving obstacle that passes the standing robot: slowing down may keep the robot in its way.
                d.action = MonitorAction::Stop;
                d.command = {0.0, 0.0};
                d.reason = "obstacle " + std::to_string(p.obstacle) + " (moving) predicted in the stop zone in " +
                           fmt(p.timeToCollision) + " s; it passes the standing robot";
            }
            else if (std::min(p.timeToCollision, p.timeToPausedZone) < horizon && moves)
            {
                // A person who paused is kept further from than a static obstacle, as one.
                const bool paused = p.timeToPausedZone < p.timeToCollision;
                const double ttc = std::min(p.timeToCollision, p.timeToPausedZone);
                const double ratio = ttc / horizon;
                d.command = scaled(command, ratio);
                d.action =
                    std::abs(d.command.v) < params_.minApproachSpeed ? MonitorAction::Stop : MonitorAction::Approach;
                if (d.action == MonitorAction::Stop)
                    d.command = {0.0, 0.0};
                d.byStatic = !paused;
                d.reason = (paused ? "within " + fmt(params_.pausedStopMargin) +
                                         " m of a person standing who may set off in " + fmt(ttc) + " s"
                                   : "a static obstacle in the stop zone in " + fmt(ttc) + " s") +
                           " along the command" +
                           (d.action == MonitorAction::Stop ? std::string(": stop") : ": speed x" + fmt(ratio));
            }
            else if (!isZero(command))
            {
                // Slowdown zones: a moving obstacle predicted near, or a static point near and ahead of the motion.
                // Hysteresis: once slowing down, the zone is 0.15 m wider until the robot leaves it, so that a
                // prediction at its edge does not switch the speed at every step.
                const double grow = last_ == MonitorAction::Slowdown ? 0.15 : 0.0;
                const double movingMargin = params_.movingSlowdownMargin + grow;
                bool slow = p.minMovingClearance < movingMargin;
                if (!slow && std::abs(command.v) > 1e-6)
                {
                    const Eigen::Vector2d at(pose.x, pose.y);
                    const Eigen::Vector2d ahead =
                        (command.v > 0 ? 1.0 : -1.0) * Eigen::Vector2d(std::cos(pose.yaw), std::sin(pose.yaw));
                    for (const Eigen::Vector2d &q : points_)
                        if ((q - at).dot(ahead) > 0.0 &&
                            (q - at).norm() - params_.footprintRadius < params_.slowdownMargin + grow)
                        {
                            slow = true;
                            break;
                        }
                }
                if (slow)
                {
                    d.action = MonitorAction::Slowdown;
                    d.command.v = command.v * params_.slowdownRatio;
                    d.reason =
                        p.minMovingClearance < movingMargin
                            ? "a moving obstacle predicted " + fmt(p.minMovingClearance) + " m from the footprint"
                            : "an obstacle in the slowdown zone ahead";
                }
                passPaused(p, pose, grow, d);
            }
            return d;
        }

        MonitorDecision CollisionMonitor::hold(double t, const std::string &why)
        {
            MonitorDecision d;
            d.action = MonitorAction::Stop;
            d.command = {0.0, 0.0};
            d.reason = "blind: " + why + ", stand until it is back";
            record(t, d);
            return d;
        }

        void CollisionMonitor::passPaused(const Prediction &p, const Pose2 &pose, double grow, MonitorDecision &d) const
        {
            // Someone who paused may set off into the robot before the tracker sees them walk: pass them slowly
            // (the command's curvature kept), but do not stand by them for good.
            const double cap = params_.pausedPassSpeed;
            const double passes = params_.fullSpeedAway ? p.minPausedClearanceNearer : p.minPausedClearance;
            if (passes >= params_.pausedPassMargin + grow || std::abs(d.command.v) <= cap)
                return;
            const double ratio = cap / std::abs(d.command.v);
            d.command = scaled(d.command, ratio);
            d.action = MonitorAction::Slowdown;
            // Which one, for the log: the standing track nearest to the robot now.
            const MovingObstacle *nearest = nullptr;
            double nearestDistance = std::numeric_limits<double>::infinity();
            for (const MovingObstacle &m : moving_)
            {
                const double distance = standingDistance(m, {pose.x, pose.y});
                if (distance < nearestDistance)
                {
                    nearest = &m;
                    nearestDistance = distance;
                }
            }
            const std::string which = nearest
                                          ? " (obstacle " + std::to_string(nearest->id) +
                                                (nearest->possible ? ", a possible person)" : ", a person who paused)")
                                          : std::string();
            d.reason = "a person standing who may set off" + which + " " + fmt(passes) +
                       " m from the footprint: pass at " + fmt(cap) + " m/s";
        }

        void CollisionMonitor::record(double t, const MonitorDecision &d)
        {
            if (d.action == MonitorAction::GiveWay)
                lastGiveWay_ = d.command;
            if (d.action == last_)
                return;
            last_ = d.action;
            log_.push_back(fmt(t) + " s: " + toString(d.action) + (d.reason.empty() ? "" : " (" + d.reason + ")"));
        }
    } // namespace control
} // namespace arcnav
