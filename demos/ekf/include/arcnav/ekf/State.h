#ifndef ARCNAV_EKF_STATE_H
#define ARCNAV_EKF_STATE_H

#include <Eigen/Core>

#include <array>
#include <limits>
#include <string>

namespace arcnav
{
    namespace ekf
    {
        /** \brief Size of the filter state, as in robot_localization. */
        constexpr int STATE_SIZE = 15;

        /** \brief Index of each state variable. Position and orientation are in the world (odom) frame; linear and
            angular velocities and linear acceleration are in the body (base_link) frame, as robot_localization does. */
        enum StateIndex : int
        {
            X = 0,
            Y,
            Z,
            ROLL,
            PITCH,
            YAW,
            VX,
            VY,
            VZ,
            VROLL,
            VPITCH,
            VYAW,
            AX,
            AY,
            AZ
        };

        using StateVector = Eigen::Matrix<double, STATE_SIZE, 1>;
        using StateMatrix = Eigen::Matrix<double, STATE_SIZE, STATE_SIZE>;

        /** \brief Which of the 15 state variables a sensor measures (robot_localization's `odom0_config`). */
        using UpdateMask = std::array<bool, STATE_SIZE>;

        /** \brief The robot_localization name of a state variable ("x", "roll", "vyaw", "ax", ...). */
        const char *stateName(int index);

        /** \brief True for the variables a 2D filter holds at zero: z, roll, pitch, vz, vroll, vpitch, az. */
        bool isThreeDOnly(int index);

        /** \brief True for roll, pitch and yaw (wrapped to [-pi, pi)). */
        inline bool isAngle(int index)
        {
            return index == ROLL || index == PITCH || index == YAW;
        }

        /** \brief Wraps an angle to [-pi, pi). */
        double wrapAngle(double angle_rad);

        /** \brief "No gating": the default Mahalanobis rejection threshold. */
        constexpr double NO_REJECTION = std::numeric_limits<double>::max();
    } // namespace ekf
} // namespace arcnav

#endif
