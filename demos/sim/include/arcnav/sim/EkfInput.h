// The simulator's sensor messages as the EKF's inputs (the same fields a real robot's drivers log). Header-only:
// for targets that link both arcnav_sim and arcnav_ekf; neither library depends on the other.
#ifndef ARCNAV_SIM_EKF_INPUT_H
#define ARCNAV_SIM_EKF_INPUT_H

#include "arcnav/ekf/SensorCsv.h"
#include "arcnav/sim/DiffDriveSimulator.h"

namespace arcnav
{
    namespace sim
    {
        /** \brief A wheel-odometry message as the EKF's twist input. */
        inline ekf::OdometryTwist toEkf(const OdometryMessage &m)
        {
            ekf::OdometryTwist o;
            o.t = m.t;
            o.v_base = m.v_base;
            o.w_base = m.w_base;
            o.variance = m.variance;
            return o;
        }

        /** \brief An IMU message as the EKF's IMU input. */
        inline ekf::ImuSample toEkf(const ImuMessage &m)
        {
            ekf::ImuSample s;
            s.t = m.t;
            s.q_world_imu = m.q_world_imu;
            s.w_imu = m.w_imu;
            s.a_imu = m.a_imu;
            s.varOrientation = m.varOrientation;
            s.varAngularVelocity = m.varAngularVelocity;
            s.varLinearAcceleration = m.varLinearAcceleration;
            return s;
        }
    } // namespace sim
} // namespace arcnav

#endif // ARCNAV_SIM_EKF_INPUT_H
