#ifndef ARCNAV_EKF_MEASUREMENT_H
#define ARCNAV_EKF_MEASUREMENT_H

#include "arcnav/ekf/State.h"

#include <cstdint>
#include <string>

namespace arcnav
{
    namespace ekf
    {
        /** \brief One measurement in state space, ready for the filter.

            Only the entries whose `mask` is true are used: `z(i)` is the measured value of state variable i, and the
            sub-block of `covariance` at the masked rows/columns is its covariance. A measurement is one "group" of a
            sensor message (robot_localization gates the pose, twist and acceleration of a message separately). */
        struct Measurement
        {
            /** \brief Time stamp [s]. */
            double time = 0.0;
            /** \brief Name for diagnostics, e.g. "odom0_twist" or "imu0_acceleration". */
            std::string source;
            /** \brief Measured values, indexed like the state. */
            StateVector z = StateVector::Zero();
            /** \brief Measurement covariance, indexed like the state. */
            StateMatrix covariance = StateMatrix::Identity();
            /** \brief Which state variables this measurement observes. */
            UpdateMask mask{};
            /** \brief Mahalanobis gate in standard deviations; NO_REJECTION disables it. */
            double rejectionThreshold = NO_REJECTION;
            /** \brief Arrival order, assigned by the Estimator; breaks ties between equal time stamps. */
            std::uint64_t sequence = 0;
        };
    } // namespace ekf
} // namespace arcnav

#endif
