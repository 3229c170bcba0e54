#ifndef ARCNAV_EKF_TRAJECTORYERROR_H
#define ARCNAV_EKF_TRAJECTORYERROR_H

#include "arcnav/ekf/SensorCsv.h"

#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief The error of one estimated pose against the ground truth at its time stamp. */
        struct PoseError
        {
            double t = 0.0;        ///< [s]
            double position = 0.0; ///< Euclidean position error [m]
            double yaw = 0.0;      ///< absolute heading error [rad]
        };

        /** \brief Absolute trajectory error without alignment (both trajectories are in the same world frame). */
        struct TrajectoryError
        {
            std::vector<PoseError> errors; ///< one per matched estimate
            double positionRmse = 0.0;     ///< [m]
            double positionMax = 0.0;      ///< [m]
            double yawRmse = 0.0;          ///< [rad]
        };

        /** \brief Compares each estimated pose with the truth interpolated at its stamp (linear in position, slerp
            in orientation); estimates outside the truth's time span, or in a gap of the truth longer than
            \a maxGap seconds, are skipped. */
        TrajectoryError compareTrajectories(const std::vector<TumPose> &estimate, const std::vector<TumPose> &truth,
                                            double maxGap = 0.1);
    } // namespace ekf
} // namespace arcnav

#endif
