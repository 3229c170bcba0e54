#include "arcnav/ekf/TrajectoryError.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace ekf
    {
        TrajectoryError compareTrajectories(const std::vector<TumPose> &estimate, const std::vector<TumPose> &truth,
                                            double maxGap)
        {
            TrajectoryError result;
            if (truth.empty())
                return result;
            double sumPosition = 0.0, sumYaw = 0.0;
            std::size_t j = 0;
            for (const TumPose &e : estimate)
            {
                if (e.t < truth.front().t || e.t > truth.back().t)
                    continue;
                while (j + 1 < truth.size() && truth[j + 1].t < e.t)
                    ++j;
                const TumPose &a = truth[j];
                const TumPose &b = j + 1 < truth.size() ? truth[j + 1] : truth[j];
                const double span = b.t - a.t;
                if (span > maxGap)
                    continue;
                const double f = span > 0.0 ? std::clamp((e.t - a.t) / span, 0.0, 1.0) : 0.0;
                const Eigen::Vector3d p = (1.0 - f) * a.p_world_base + f * b.p_world_base;
                const Eigen::Quaterniond q = a.q_world_base.slerp(f, b.q_world_base);
                PoseError err;
                err.t = e.t;
                err.position = (e.p_world_base - p).norm();
                err.yaw = std::abs(wrapAngle(rollPitchYaw(e.q_world_base)(2) - rollPitchYaw(q)(2)));
                sumPosition += err.position * err.position;
                sumYaw += err.yaw * err.yaw;
                result.positionMax = std::max(result.positionMax, err.position);
                result.errors.push_back(err);
            }
            if (!result.errors.empty())
            {
                result.positionRmse = std::sqrt(sumPosition / result.errors.size());
                result.yawRmse = std::sqrt(sumYaw / result.errors.size());
            }
            return result;
        }
    } // namespace ekf
} // namespace arcnav
