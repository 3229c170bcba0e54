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

#include "arcnav/control/ObstacleTracker.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

namespace arcnav
{
    namespace control
    {
        namespace
        {
            int findRoot(std::vector<int> &parent, int i)
            {
                while (parent[i] != i)
                    i = parent[i] = parent[parent[i]];
                return i;
            }

            std::uint64_t cellKey(long i, long j)
            {
                return (std::uint64_t(std::uint32_t(i)) << 32) | std::uint64_t(std::uint32_t(j));
            }
        } // namespace

        ObstacleTracker::ObstacleTracker(const ObstacleTrackerParams &params) : params_(params)
        {
        }

        std::vector<ObstacleTracker::Cluster> ObstacleTracker::cluster(const std::vector<Eigen::Vector2d> &pts,
                                                                       const Eigen::Vector2d &viewpoint) const
        {
            // Union-find over a grid of clusterDistance cells: only neighbouring cells can hold points that close.
            const double d = params_.clusterDistance;
            std::unordered_map<std::uint64_t, std::vector<int>> cells;
            std::vector<long> ci(pts.size()), cj(pts.size());
            for (std::size_t k = 0; k < pts.size(); ++k)
            {
                ci[k] = long(std::floor(pts[k].x() / d));
                cj[k] = long(std::floor(pts[k].y() / d));
                cells[cellKey(ci[k], cj[k])].push_back(int(k));
            }
            std::vector<int> parent(pts.size());
            std::iota(parent.begin(), parent.end(), 0);
            for (std::size_t k = 0; k < pts.size(); ++k)
                for (long di = -1; di <= 1; ++di)
                    for (long dj = -1; dj <= 1; ++dj)
                    {
                        const auto it = cells.find(cellKey(ci[k] + di, cj[k] + dj));
                        if (it == cells.end())
                            continue;
                        for (const int m : it->second)
                            if (m > int(k) && (pts[k] - pts[m]).squaredNorm() <= d * d)
                                parent[findRoot(parent, m)] = findRoot(parent, int(k));
                    }
            std::unordered_map<int, std::vector<int>> members;
            for (std::size_t k = 0; k < pts.size(); ++k)
                members[findRoot(parent, int(k))].push_back(int(k));
            std::vector<Cluster> out;
            for (const auto &[root, idx] : members)
            {
                if (int(idx.size()) < params_.minClusterPoints)
                    continue;
                Eigen::Vector2d c = Eigen::Vector2d::Zero();
                for (const int k : idx)
                    c += pts[k];
                c /= double(idx.size());
                double extent = 0.0;
                for (const int k : idx)
                    extent = std::max(extent, (pts[k] - c).norm());
                if (extent > params_.maxClusterExtent)
                    continue;
                const double radius = extent / std::sqrt(1.0 + 4.0 / (M_PI * M_PI));
                const Eigen::Vector2d away = c - viewpoint;
                if (away.norm() > 1e-6)
                    c += away.normalized() * (2.0 / M_PI) * radius;
                out.push_back({c, radius, int(idx.size())});
            }
            // A stable order (by position), so that the same points give the same tracks.
            std::sort(out.begin(), out.end(),
                      [](const Cluster &a, const Cluster &b) {
                          return a.centre.x() != b.centre.x() ? a.centre.x() < b.centre.x()
                                                              : a.centre.y() < b.centre.y();
                      });
            return out;
        }

        void ObstacleTracker::predictTo(Track &track, double t) const
        {
            const double dt = t - track.stamp;
            if (dt <= 0.0)
                return;
            Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
            F(0, 2) = F(1, 3) = dt;
            // Piecewise-constant white acceleration.
            const double q = params_.accelerationNoise * params_.accelerationNoise;
            const double dt2 = dt * dt, dt3 = dt2 * dt / 2.0, dt4 = dt2 * dt2 / 4.0;
            Eigen::Matrix4d Q = Eigen::Matrix4d::Zero();
            Q(0, 0) = Q(1, 1) = dt4 * q;
            Q(0, 2) = Q(2, 0) = Q(1, 3) = Q(3, 1) = dt3 * q;
            Q(2, 2) = Q(3, 3) = dt2 * q;
            track.x = F * track.x;
            track.P = F * track.P * F.transpose() + Q;
            track.stamp = t;
        }

        void ObstacleTracker::correct(Track &track, const Cluster &c, double t) const
        {
            predictTo(track, t);
            Eigen::Matrix<double, 2, 4> H = Eigen::Matrix<double, 2, 4>::Zero();
            H(0, 0) = H(1, 1) = 1.0;
            const Eigen::Matrix2d R = Eigen::Matrix2d::Identity() * params_.measurementNoise * params_.measurementNoise;
            const Eigen::Vector2d y = c.centre - H * track.x;
            const Eigen::Matrix2d S = H * track.P * H.transpose() + R;
            const Eigen::Matrix<double, 4, 2> K = track.P * H.transpose() * S.inverse();
            track.x += K * y;
            const Eigen::Matrix4d I_KH = Eigen::Matrix4d::Identity() - K * H;
            track.P = I_KH * track.P * I_KH.transpose() + K * R * K.transpose();
            track.lastSeen = t;
            track.radius = std::max(params_.minRadius, 0.7 * track.radius + 0.3 * (c.extent + 0.05));
            ++track.hits;
            track.confirmed = track.hits >= params_.confirmHits;
            // Standing or walking from where the track has been, not from its velocity: the filter's velocity of a
            // cluster whose visible side changes is noisy.
            if ((track.position() - track.anchor).norm() > params_.anchorDistance)
            {
                track.anchor = track.position();
                track.standingSince = t;
                ++track.moves;
            }
            if (track.hasMoved && t - track.standingSince >= params_.settleTime)
            {
                // Settled: from here on it has to set off as from standing, and where it stands is its birth.
                track.hasMoved = false;
                track.settled = true;
                track.moves = 0;
                track.birth = track.anchor = track.position();
            }
            const double speed = track.velocity().norm();
            const bool travelled = track.moves >= 2 && (track.position() - track.birth).norm() >= params_.minTravel;
            // Setting off from standing: one leave of its spot at a speed well above the velocity's uncertainty
            // (a jumping cluster's filter stays unsure of its speed; a walker's is sure after a few frames).
            const double sigma = std::sqrt(0.5 * track.P.bottomRightCorner<2, 2>().trace());
            const bool setsOff =
                track.moves >= 1 && speed >= params_.startSpeed && speed >= params_.startSigmas * sigma;
            track.hasMoved = track.hasMoved || (track.confirmed && (travelled || setsOff) && speed <= params_.maxSpeed);
        }

        void ObstacleTracker::update(double t, const std::vector<Eigen::Vector2d> &points_world,
                                     const Eigen::Vector2d &viewpoint_world)
        {
            const std::vector<Cluster> clusters = cluster(points_world, viewpoint_world);
            for (Track &track : tracks_)
                predictTo(track, t);
            // Greedy nearest-first association within the gate (grown by the track's uncertainty).
            struct Pair
            {
                double d;
                std::size_t track, cluster;
            };
            std::vector<Pair> pairs;
            for (std::size_t i = 0; i < tracks_.size(); ++i)
                for (std::size_t j = 0; j < clusters.size(); ++j)
                {
                    const double d = (tracks_[i].position() - clusters[j].centre).norm();
                    const double gate = params_.gate + 2.0 * std::sqrt(tracks_[i].P.topLeftCorner<2, 2>().trace());
                    if (d <= gate)
                        pairs.push_back({d, i, j});
                }
            std::sort(pairs.begin(), pairs.end(), [](const Pair &a, const Pair &b) { return a.d < b.d; });
            std::vector<bool> trackUsed(tracks_.size(), false), clusterUsed(clusters.size(), false);
            for (const Pair &p : pairs)
                if (!trackUsed[p.track] && !clusterUsed[p.cluster])
                {
                    trackUsed[p.track] = clusterUsed[p.cluster] = true;
                    correct(tracks_[p.track], clusters[p.cluster], t);
                }
            tracks_.erase(std::remove_if(tracks_.begin(), tracks_.end(),
                                         [&](const Track &tr) { return t - tr.lastSeen > params_.maxUnseen; }),
                          tracks_.end());
            for (std::size_t j = 0; j < clusters.size(); ++j)
                if (!clusterUsed[j])
                {
                    Track tr;
                    tr.id = nextId_++;
                    tr.x.head<2>() = clusters[j].centre;
                    tr.P = Eigen::Vector4d(0.01, 0.01, 1.0, 1.0).asDiagonal();
                    tr.stamp = tr.lastSeen = t;
                    tr.radius = std::max(params_.minRadius, clusters[j].extent + 0.05);
                    tr.hits = 1;
                    tr.anchor = tr.birth = clusters[j].centre;
                    tr.standingSince = t;
                    tracks_.push_back(tr);
                }
        }

        std::vector<MovingObstacle> ObstacleTracker::moving(double t) const
        {
            std::vector<MovingObstacle> out;
            for (const Track &tr : tracks_)
                if (tr.confirmed && tr.hasMoved)
                {
                    const double dt = std::max(0.0, t - tr.stamp);
                    const bool stands = tr.lastSeen - tr.standingSince >= params_.standingTime;
                    const Eigen::Vector2d v = stands ? Eigen::Vector2d::Zero() : tr.velocity();
                    out.push_back({tr.id, tr.position() + dt * v, v, tr.radius});
                }
            return out;
        }
    } // namespace control
} // namespace arcnav
