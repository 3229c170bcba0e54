#ifndef ARCNAV_SIM_PERSON_H
#define ARCNAV_SIM_PERSON_H

#include <Eigen/Core>

#include <limits>
#include <string>

namespace arcnav
{
    namespace sim
    {
        /** \brief A person, modelled as a vertical cylinder, walking along the segment start -> end at constant
            speed from startTime on; back and forth when pingPong, else stopping at the end. Optionally the person
            stops at a fraction of the segment (first pass) for stopDuration seconds (infinity: for good), e.g. to
            stand in the robot's way. Position is a pure function of time. */
        struct CrossingPerson
        {
            std::string name = "person";                           ///< for diagnostics
            Eigen::Vector2d start_world = Eigen::Vector2d::Zero(); ///< segment start [m]
            Eigen::Vector2d end_world = Eigen::Vector2d(1.0, 0.0); ///< segment end [m]
            double speed = 1.0;                                    ///< walking speed [m/s], > 0
            double startTime = 0.0;                                ///< when it starts walking [s]
            bool pingPong = true;                                  ///< walk back and forth
            double radius = 0.25;                                  ///< [m]
            double height = 1.75;                                  ///< [m]
            /** \brief Where to stop, as a fraction of the segment in [0, 1]; negative: never stops. */
            double stopAtFraction = -1.0;
            /** \brief How long to stand still there [s]. */
            double stopDuration = std::numeric_limits<double>::infinity();

            /** \brief Position of the axis at time t [s]. */
            Eigen::Vector2d position(double t) const;
            /** \brief Velocity at time t [m/s] (zero while standing). */
            Eigen::Vector2d velocity(double t) const;
            /** \brief Distance walked along the path at time t [m] (not folded by pingPong). */
            double distanceWalked(double t) const;
        };
    } // namespace sim
} // namespace arcnav

#endif
