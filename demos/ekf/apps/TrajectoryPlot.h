// A picture of an estimate against ground truth: top view and position error over time (cairo).
#ifndef ARCNAV_EKF_APPS_TRAJECTORYPLOT_H
#define ARCNAV_EKF_APPS_TRAJECTORYPLOT_H

#include "arcnav/ekf/TrajectoryError.h"

#include <string>
#include <vector>

namespace arcnav
{
    namespace ekf
    {
        /** \brief Writes a 1200x500 PNG: left the x-y top view (truth grey, estimate blue), right the position error
            over time. Throws std::runtime_error naming the file when cairo cannot write it. */
        void plotTrajectoryError(const std::string &path, const std::vector<TumPose> &estimate,
                                 const std::vector<TumPose> &truth, const TrajectoryError &error);
    } // namespace ekf
} // namespace arcnav

#endif
