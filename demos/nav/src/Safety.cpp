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

#include "Safety.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "Format.h"

namespace arcnav
{
    namespace nav
    {
        namespace detail
        {
            namespace
            {
                /** The band of a live frame's points the tracker looks at [m]: above the floor filter, up to a
                    person's shoulders. */
                constexpr double trackZMin = 0.1, trackZMax = 1.6;
                constexpr int trackStride = 4; ///< every n-th pixel and row of the live frame

                /** Whether a point of \p points lies closer than \p r to \p p. */
                bool anyWithin(const std::vector<Eigen::Vector2d> &points, const Eigen::Vector2d &p, double r)
                {
                    return std::any_of(points.begin(), points.end(),
                                       [&](const Eigen::Vector2d &q) { return (q - p).squaredNorm() < r * r; });
                }

                control::CollisionMonitorParams monitorParams(const RobotModel &model, bool fullSpeedAway)
                {
                    control::CollisionMonitorParams p;
                    p.footprintRadius = model.radius;
                    p.fullSpeedAway = fullSpeedAway;
                    return p;
                }
            } // namespace

            Safety::Safety(const RobotModel &model, bool monitor, bool tracking, bool fullSpeedAway,
                           std::function<void(double, const std::string &)> report)
                : model_(model), monitor_(monitor), tracking_(tracking), report_(std::move(report)),
                  monitorStage_(monitorParams(model, fullSpeedAway))
            {
            }

            bool Safety::explained(const octomap::OcTree &map, const Eigen::Vector3d &p) const
            {
                octomap::OcTreeKey key;
                if (!map.coordToKeyChecked(octomap::point3d(float(p.x()), float(p.y()), float(p.z())), key))
                    return true;
                // Near the robot unknown space explains nothing: a person walks in from where the map has not looked
                // yet. Farther away the scan's beams are too far apart to tell a wall's piece from a person; and
                // while the robot turns, the camera's view sweeps along the walls, whose unmapped rest would seem to
                // move.
                const octomap::OcTreeNode *n = map.search(key);
                if (n == nullptr ? turning_ || (p.head<2>() - robotAt_).norm() > unknownReach : map.isNodeOccupied(n))
                    return true;
                for (int dx = -1; dx <= 1; ++dx)
                    for (int dy = -1; dy <= 1; ++dy)
                        for (int dz = -1; dz <= 1; ++dz)
                        {
                            octomap::OcTreeKey k = key;
                            k[0] = octomap::key_type(int(k[0]) + dx);
                            k[1] = octomap::key_type(int(k[1]) + dy);
                            k[2] = octomap::key_type(int(k[2]) + dz);
                            const octomap::OcTreeNode *m = map.search(k);
                            if (m != nullptr && map.isNodeOccupied(m))
                                return true;
                        }
                return false;
            }

            void Safety::sense(double t, const Pose2 &truePose, const Pose2 &estimated, double yawRate,
                               const sim::World &world, octomap::OcTree &map, MapChanges *changes)
            {
                if (t < nextScan_ - 1e-9)
                    return;
                nextScan_ = t + scanPeriod;
                robotAt_ = Eigen::Vector2d(estimated.x, estimated.y);
                turning_ = std::abs(yawRate) > 0.2;
                const LaserScan s = lidar_.scan(world, truePose, t);
                scan_.clear();
                for (std::size_t i = 0; i < s.ranges.size(); ++i)
                {
                    if (!std::isfinite(s.ranges[i]))
                        continue;
                    const double a = estimated.yaw + s.angleMin + double(i) * s.angleIncrement;
                    scan_.emplace_back(estimated.x + s.ranges[i] * std::cos(a),
                                       estimated.y + s.ranges[i] * std::sin(a));
                }
                if (t - liveStamp_ > 0.3)
                {
                    // The live frame is old (the mapping drive has none): the scan alone.
                    live_.clear();
                    liveCandidates_.clear();
                }
                if (tracking_)
                {
                    updateTracks(t, map);
                    clearSeenThrough(map, changes);
                }
                std::vector<Eigen::Vector2d> points = scan_;
                points.insert(points.end(), live_.begin(), live_.end());
                // The map's cells are taken only if a give-way is weighed before the next scan (the robot's map,
                // which outlives this stage, is the one the monitor reads then).
                monitorStage_.setObstacles(t, points,
                                           tracking_ ? monitorTracks(t) : std::vector<control::MovingObstacle>(),
                                           [this, &map] { return mapPointsNear(map); });
            }

            std::vector<Eigen::Vector2d> Safety::mapPointsNear(const octomap::OcTree &map) const
            {
                const double res = map.getResolution();
                const octomap::point3d lo(float(robotAt_.x() - mapReach), float(robotAt_.y() - mapReach),
                                          float(mapBandMin)),
                    hi(float(robotAt_.x() + mapReach), float(robotAt_.y() + mapReach), float(model_.height));
                std::vector<Eigen::Vector2d> out;
                std::vector<std::pair<long, long>> cells;
                for (auto it = map.begin_leafs_bbx(lo, hi), end = map.end_leafs_bbx(); it != end; ++it)
                {
                    if (!map.isNodeOccupied(*it))
                        continue;
                    // A pruned leaf stands for the cells it covers.
                    const double size = it.getSize();
                    const int n = std::max(1, int(std::lround(size / res)));
                    const double x0 = it.getX() - 0.5 * size + 0.5 * res, y0 = it.getY() - 0.5 * size + 0.5 * res;
                    for (int i = 0; i < n; ++i)
                        for (int j = 0; j < n; ++j)
                        {
                            const Eigen::Vector2d q(x0 + i * res, y0 + j * res);
                            // Not under the robot: a voxel there is the map's error, the robot stands there.
                            const double d = (q - robotAt_).norm();
                            if (d > mapReach || d < model_.radius)
                                continue;
                            cells.emplace_back(long(std::floor(q.x() / res)), long(std::floor(q.y() / res)));
                        }
                }
                std::sort(cells.begin(), cells.end());
                cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
                out.reserve(cells.size());
                for (const auto &c : cells)
                    out.emplace_back((double(c.first) + 0.5) * res, (double(c.second) + 0.5) * res);
                return out;
            }

            std::vector<control::MovingObstacle> Safety::monitorTracks(double t) const
            {
                std::vector<control::MovingObstacle> out = tracker_.moving(t);
                // A moving track that settled (stood the tracker's settleTime) is a possible person too: its points
                // go into the map and are static obstacles, and the robot passes it slowly.
                for (const control::Track &tr : tracker_.tracks())
                    if (tr.confirmed && !tr.hasMoved && isPossiblePerson(tr))
                        out.push_back({tr.id, tr.position(), Eigen::Vector2d::Zero(), tr.radius, true});
                return out;
            }

            bool Safety::personHighColumn(const octomap::OcTree &map, const Eigen::Vector2d &c) const
            {
                const double res = map.getResolution(), reach = 0.4;
                bool chest = false;
                for (double x = c.x() - reach; x <= c.x() + reach + 1e-9; x += res)
                    for (double y = c.y() - reach; y <= c.y() + reach + 1e-9; y += res)
                    {
                        if (std::hypot(x - c.x(), y - c.y()) > reach)
                            continue;
                        for (double z = 0.5 * res; z <= personHead + 0.6; z += res)
                        {
                            if (z < personChest || (z > 1.6 && z < personHead))
                                continue;
                            const octomap::OcTreeNode *n = map.search(x, y, z);
                            if (n == nullptr || !map.isNodeOccupied(n))
                                continue;
                            if (z >= personHead)
                                return false;
                            chest = true;
                        }
                    }
                return chest;
            }

            std::vector<char> Safety::possiblePeople(const octomap::OcTree &map,
                                                     std::vector<Eigen::Vector2d> &centres) const
            {
                // Runs of the scan (its points come in beam order) with no gap wider than the tracker's clusters'.
                std::vector<char> on(scan_.size(), 0);
                centres.clear();
                const double lidarHeight = lidar_.params().height;
                const double joined = tracker_.params().clusterDistance;
                std::size_t first = 0;
                while (first < scan_.size())
                {
                    std::size_t last = first;
                    while (last + 1 < scan_.size() && (scan_[last + 1] - scan_[last]).norm() <= joined)
                        ++last;
                    const std::size_t begin = first, end = last + 1;
                    first = end;
                    if (int(end - begin) < tracker_.params().minClusterPoints)
                        continue;
                    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
                    for (std::size_t k = begin; k < end; ++k)
                        mean += scan_[k];
                    mean /= double(end - begin);
                    if ((mean - robotAt_).norm() > trackRange)
                        continue;
                    bool small = true, mapped = false;
                    for (std::size_t k = begin; k < end && small; ++k)
                    {
                        small = (scan_[k] - mean).norm() <= personExtent;
                        mapped = mapped || explained(map, Eigen::Vector3d(scan_[k].x(), scan_[k].y(), lidarHeight));
                    }
                    if (!small || !mapped)
                        continue;
                    bool free = true;
                    for (std::size_t m = 0; m < scan_.size() && free; ++m)
                        if (m < begin || m >= end)
                            for (std::size_t k = begin; k < end && free; ++k)
                                free = (scan_[m] - scan_[k]).squaredNorm() >= personGap * personGap;
                    if (!free)
                        continue;
                    if (!personHighColumn(map, mean))
                        continue;
                    for (std::size_t k = begin; k < end; ++k)
                        on[k] = 1;
                    centres.push_back(mean);
                }
                return on;
            }

            void Safety::updateTracks(double t, const octomap::OcTree &map)
            {
                std::vector<Eigen::Vector2d> candidates, mapped, people;
                const double lidarHeight = lidar_.params().height;
                std::vector<Eigen::Vector2d> centres;
                const std::vector<char> onPerson = possiblePeople(map, centres);
                for (std::size_t i = 0; i < scan_.size(); ++i)
                {
                    const Eigen::Vector2d &p = scan_[i];
                    if ((p - robotAt_).norm() > trackRange)
                        continue;
                    if (onPerson[i])
                        people.push_back(p);
                    else
                        (explained(map, Eigen::Vector3d(p.x(), p.y(), lidarHeight)) ? mapped : candidates).push_back(p);
                }
                for (const Eigen::Vector3d &p : liveCandidates_)
                    if ((p.head<2>() - robotAt_).norm() <= trackRange && !explained(map, p))
                        candidates.push_back(p.head<2>());
                // What stands free: a point beside a mapped one is more of a mapped surface (a wall's piece the map
                // has not filled in yet), not someone walking. (A person this near a wall is not tracked: it stays
                // an obstacle of the live points, and the map may keep it.)
                std::vector<Eigen::Vector2d> unexplained;
                for (const Eigen::Vector2d &p : candidates)
                    if (!anyWithin(mapped, p, besideMapped))
                        unexplained.push_back(p);
                liveCandidates_.clear(); // each live frame is used once
                unexplained.insert(unexplained.end(), people.begin(), people.end());
                tracker_.update(t, unexplained, robotAt_);
                // A possible person stays one while its track lives (a scan that misses its run does not make it
                // a wall's piece).
                std::vector<int> alive;
                for (const control::Track &tr : tracker_.tracks())
                {
                    bool possible = std::find(possible_.begin(), possible_.end(), tr.id) != possible_.end();
                    for (const Eigen::Vector2d &c : centres)
                        possible = possible || (tr.position() - c).norm() < tracker_.params().gate;
                    if (possible)
                        alive.push_back(tr.id);
                }
                possible_ = std::move(alive);
                for (const control::Track &tr : tracker_.tracks())
                    if (tr.confirmed && tr.hasMoved &&
                        std::find(reported_.begin(), reported_.end(), tr.id) == reported_.end())
                    {
                        reported_.push_back(tr.id);
                        ++counts_.movingTracks;
                        if (report_)
                            report_(t, "track " + std::to_string(tr.id) + ": something moves at (" +
                                           fmt(tr.position().x()) + ", " + fmt(tr.position().y()) + "), " +
                                           fmt(tr.velocity().norm()) +
                                           " m/s: kept out of the map, its motion predicted");
                    }
            }

            void Safety::clearSeenThrough(octomap::OcTree &map, MapChanges *changes)
            {
                // A person who stood still from before the robot looked (at a desk, waiting) is in the map, and
                // points on occupied voxels are not tracked: once they are seen to walk, the scan's beams through
                // where they came from tell that the map is wrong there.
                // Where each moving track was first seen (kept while the track lives, with whether its spot was
                // freed whole: freeWhereTheyStood).
                std::vector<Birth> births;
                for (const control::Track &tr : tracker_.tracks())
                    if (tr.confirmed && tr.hasMoved)
                    {
                        const auto it =
                            std::find_if(births_.begin(), births_.end(), [&](const Birth &b) { return b.id == tr.id; });
                        // A possible person stood there since before the robot looked; one that settled, since it
                        // settled: either is in the map with its whole body.
                        const bool possible = isPossiblePerson(tr);
                        Birth b{tr.id, tr.birth, tr.radius, possible};
                        if (it != births_.end() && (it->at - tr.birth).norm() < 1e-9)
                        {
                            b.possible = b.possible || it->possible;
                            b.freed = it->freed;
                        }
                        births.push_back(b);
                    }
                births_ = std::move(births);
                if (births_.empty())
                    return;
                std::vector<Eigen::Vector2d> spots;
                for (const Birth &b : births_)
                    spots.push_back(b.at);
                const double res = map.getResolution(), height = lidar_.params().height;
                for (const Eigen::Vector2d &hit : scan_)
                {
                    const Eigen::Vector2d ray = hit - robotAt_;
                    const double range = ray.norm();
                    const Eigen::Vector2d dir = ray / std::max(range, 1e-9);
                    for (double s = model_.radius; s < range - seenThroughGap; s += 0.5 * res)
                    {
                        const Eigen::Vector2d q = robotAt_ + s * dir;
                        if (!anyWithin(spots, q, seenThroughReach))
                            continue;
                        const octomap::OcTreeNode *n =
                            map.search(octomap::point3d(float(q.x()), float(q.y()), float(height)));
                        if (n == nullptr || !map.isNodeOccupied(n))
                            continue;
                        // A beam grazing a surface passes the edge of its voxels: only a voxel with no return
                        // beside it is seen through, and its neighbouring columns with it (the camera saw the
                        // body's sides from above at slightly other places than the scan does at its height).
                        if (!anyWithin(scan_, q, seenThroughGap))
                            for (int dx = -1; dx <= 1; ++dx)
                                for (int dy = -1; dy <= 1; ++dy)
                                    freeColumn(map, q + res * Eigen::Vector2d(dx, dy), changes);
                    }
                }
                freeWhereTheyStood(map, changes);
            }

            bool Safety::isPossiblePerson(const control::Track &tr) const
            {
                return tr.settled || std::find(possible_.begin(), possible_.end(), tr.id) != possible_.end();
            }

            void Safety::freeWhereTheyStood(octomap::OcTree &map, MapChanges *changes)
            {
                // Someone who stood since before the robot looked is in the map with their whole body, and the parts
                // that neither the scan plane nor the camera's view (from nearby: its top edge) pass through stay.
                // Once the scan sees through the middle of their spot and nothing stands in it, it is freed whole.
                const double res = map.getResolution();
                for (Birth &b : births_)
                {
                    if (!b.possible || b.freed || anyWithin(scan_, b.at, b.radius))
                        continue;
                    const Eigen::Vector2d to = b.at - robotAt_;
                    const double d = to.norm();
                    if (d > trackRange || d < 1e-6)
                        continue;
                    const bool through = std::any_of(scan_.begin(), scan_.end(),
                                                     [&](const Eigen::Vector2d &hit)
                                                     {
                                                         const Eigen::Vector2d ray = hit - robotAt_;
                                                         const double range = ray.norm();
                                                         if (range < d + b.radius)
                                                             return false;
                                                         const Eigen::Vector2d dir = ray / range;
                                                         const double off =
                                                             std::abs(dir.x() * to.y() - dir.y() * to.x());
                                                         return dir.dot(to) > 0.0 && off < seenThroughGap;
                                                     });
                    if (!through)
                        continue;
                    const int n = int(std::ceil((b.radius + res) / res));
                    for (int i = -n; i <= n; ++i)
                        for (int j = -n; j <= n; ++j)
                            if (res * std::hypot(i, j) <= b.radius + res)
                                freeColumn(map, b.at + res * Eigen::Vector2d(i, j), changes);
                    b.freed = true;
                }
            }

            void Safety::freeColumn(octomap::OcTree &map, const Eigen::Vector2d &q, MapChanges *changes)
            {
                const double res = map.getResolution();
                // Voxel centres, not a running sum: a height on a voxel boundary would skip a voxel.
                for (int k = int(std::floor(0.5 * trackZMin / res)); (k + 0.5) * res <= 1.8; ++k)
                {
                    octomap::OcTreeKey key;
                    if (!map.coordToKeyChecked(octomap::point3d(float(q.x()), float(q.y()), float((k + 0.5) * res)),
                                               key))
                        continue;
                    octomap::OcTreeNode *n = map.search(key);
                    if (n == nullptr || !map.isNodeOccupied(n))
                        continue;
                    const float before = n->getLogOdds();
                    n = map.setNodeValue(key, map.getClampingThresMinLog());
                    ++counts_.voxelsCleared;
                    if (changes)
                        changes->push_back({key, true, before, n->getLogOdds()});
                }
            }

            void Safety::setLiveFrame(double t, const std::vector<Eigen::Vector2d> &points, const DepthImage &frame,
                                      double fx, double fy, double cx, double cy,
                                      const Eigen::Isometry3d &T_world_optical)
            {
                liveStamp_ = t;
                live_ = points;
                liveCandidates_.clear();
                if (!tracking_)
                    return;
                for (int v = 0; v < frame.height; v += trackStride)
                    for (int u = 0; u < frame.width; u += trackStride)
                    {
                        const float z = frame.at(u, v);
                        if (!std::isfinite(z) || z <= 0.0f || z > 4.0f)
                            continue;
                        const Eigen::Vector3d p =
                            T_world_optical * Eigen::Vector3d((u + 0.5 - cx) / fx * z, (v + 0.5 - cy) / fy * z, z);
                        if (p.z() >= trackZMin && p.z() <= trackZMax)
                            liveCandidates_.push_back(p);
                    }
            }

            control::MonitorDecision Safety::preview(double t, const Pose2 &pose, const VelocityCommand &current,
                                                     const VelocityCommand &command) const
            {
                if (!monitor_)
                {
                    control::MonitorDecision d;
                    d.command = command;
                    return d;
                }
                return monitorStage_.evaluate(t, pose, current, command);
            }

            VelocityCommand Safety::filter(double t, const Pose2 &pose, const VelocityCommand &current,
                                           const VelocityCommand &command)
            {
                if (!monitor_)
                    return command;
                const control::MonitorDecision d = monitorStage_.check(t, pose, current, command);
                note(t, command, d);
                return d.command;
            }

            VelocityCommand Safety::hold(double t, const VelocityCommand &command, const std::string &why)
            {
                if (!monitor_)
                    return command;
                const control::MonitorDecision d = monitorStage_.hold(t, why);
                note(t, command, d);
                return d.command;
            }

            void Safety::note(double t, const VelocityCommand &command, const control::MonitorDecision &d)
            {
                if (d.action != last_)
                {
                    using control::MonitorAction;
                    // Stops and give-ways that change what the robot does go to the decisions and are counted; every
                    // change is in the monitor's own log.
                    const bool moving = std::abs(command.v) > 1e-6 || std::abs(command.w) > 1e-6;
                    counts_.stops += d.action == MonitorAction::Stop && moving ? 1 : 0;
                    counts_.giveWays += d.action == MonitorAction::GiveWay ? 1 : 0;
                    counts_.slowdowns += d.action == MonitorAction::Slowdown ? 1 : 0;
                    counts_.approaches += d.action == MonitorAction::Approach ? 1 : 0;
                    if ((d.action == MonitorAction::Stop && moving) || d.action == MonitorAction::GiveWay)
                        if (report_)
                            report_(t, std::string("collision monitor: ") + control::toString(d.action) + " (" +
                                           d.reason + ")");
                    last_ = d.action;
                }
            }

            void Safety::mask(DepthImage &frame, double fx, double fy, double cx, double cy,
                              const Eigen::Isometry3d &T_world_optical, double t)
            {
                if (!tracking_)
                    return;
                const std::vector<control::MovingObstacle> moving = tracker_.moving(t);
                if (moving.empty())
                    return;
                for (int v = 0; v < frame.height; ++v)
                    for (int u = 0; u < frame.width; ++u)
                    {
                        float &z = frame.metres[std::size_t(v) * frame.width + u];
                        if (!std::isfinite(z) || z <= 0.0f)
                            continue;
                        const Eigen::Vector3d p =
                            T_world_optical * Eigen::Vector3d((u + 0.5 - cx) / fx * z, (v + 0.5 - cy) / fy * z, z);
                        if (p.z() < 0.5 * trackZMin || p.z() > 2.2)
                            continue;
                        for (const control::MovingObstacle &m : moving)
                            if ((p.head<2>() - m.position_world).norm() < m.radius + 0.1)
                            {
                                z = std::numeric_limits<float>::quiet_NaN();
                                ++counts_.pixelsMasked;
                                break;
                            }
                    }
            }

            std::vector<control::MovingObstacle> Safety::standing(double t) const
            {
                std::vector<control::MovingObstacle> out;
                if (!tracking_)
                    return out;
                for (const control::Track &tr : tracker_.tracks())
                    if (tr.confirmed && tr.hasMoved && t - tr.standingSince >= standAfter)
                        out.push_back({tr.id, tr.position(), Eigen::Vector2d::Zero(), tr.radius});
                    else if (tr.confirmed && !tr.hasMoved && tr.settled)
                        // A settled track's pixels go into the map, but only once the camera looks its way: until
                        // then it is a planning obstacle as well (possible: no keep-out).
                        out.push_back({tr.id, tr.position(), Eigen::Vector2d::Zero(), tr.radius, true});
                return out;
            }

            int Safety::movingNear(const Eigen::Vector2d &p, double reach, double t) const
            {
                if (!tracking_)
                    return -1;
                for (const control::MovingObstacle &m : monitorTracks(t))
                    if ((m.position_world - p).norm() < m.radius + reach)
                        return m.id;
                return -1;
            }
        } // namespace detail
    }     // namespace nav
} // namespace arcnav
