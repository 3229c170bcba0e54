#ifndef ARCNAV_SIM_TRAJECTORY_H
#define ARCNAV_SIM_TRAJECTORY_H

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace arcnav
{
    namespace sim
    {
        /** \brief A time-stamped 3D pose (a line of a TUM trajectory). */
        struct StampedPose
        {
            double t = 0.0;                                                   ///< [s]
            Eigen::Vector3d p_world_base = Eigen::Vector3d::Zero();           ///< [m]
            Eigen::Quaterniond q_world_base = Eigen::Quaterniond::Identity(); ///< orientation
        };

        /** \brief Writes poses in TUM format (`t x y z qx qy qz qw`, one per line, '#' header). Throws
            std::runtime_error naming the file when it cannot be written. */
        void writeTumTrajectory(const std::string &path, const std::vector<StampedPose> &poses);
    } // namespace sim
} // namespace arcnav

#endif
