#include "arcnav/sim/Person.h"

#include <algorithm>
#include <cmath>

namespace arcnav
{
    namespace sim
    {
        double CrossingPerson::distanceWalked(double t) const
        {
            const double tau = t - startTime;
            if (tau <= 0.0)
                return 0.0;
            const double length = (end_world - start_world).norm();
            if (stopAtFraction >= 0.0)
            {
                const double dStop = std::min(stopAtFraction, 1.0) * length;
                const double tReach = dStop / speed;
                if (tau >= tReach)
                {
                    if (tau - tReach < stopDuration)
                        return dStop;
                    return speed * (tau - stopDuration);
                }
            }
            return speed * tau;
        }

        Eigen::Vector2d CrossingPerson::position(double t) const
        {
            const Eigen::Vector2d delta = end_world - start_world;
            const double length = delta.norm();
            if (length <= 0.0)
                return start_world;
            const double d = distanceWalked(t);
            double along = 0.0;
            if (pingPong)
            {
                const double phase = std::fmod(d, 2.0 * length);
                along = phase <= length ? phase : 2.0 * length - phase;
            }
            else
                along = std::min(d, length);
            return start_world + delta * (along / length);
        }

        Eigen::Vector2d CrossingPerson::velocity(double t) const
        {
            // Central difference of the exact position: the motion is piecewise linear in time.
            const double h = 1e-4;
            return (position(t + h) - position(t - h)) / (2.0 * h);
        }
    } // namespace sim
} // namespace arcnav
