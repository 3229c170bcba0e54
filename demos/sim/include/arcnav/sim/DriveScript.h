#ifndef ARCNAV_SIM_DRIVESCRIPT_H
#define ARCNAV_SIM_DRIVESCRIPT_H

#include "arcnav/sim/DiffDriveSimulator.h"

#include <vector>

namespace arcnav
{
    namespace sim
    {
        /** \brief Hold \a command for \a duration seconds. */
        struct TimedCommand
        {
            double duration = 0.0;   ///< [s]
            VelocityCommand command; ///< what to send
        };

        /** \brief Open-loop commands that drive \a laps laps of a rounded rectangle counter-clockwise, starting at
            the start of the first straight, heading along it. The straights are
            \a length and \a width long [m], the corners quarter circles of \a turnRadius [m], at \a speed [m/s];
            the robot stops for \a settle seconds at the end. */
        std::vector<TimedCommand> roundedRectangle(double length, double width, double turnRadius, double speed,
                                                   int laps, double settle = 1.0);

        /** \brief Runs the commands on the simulator. */
        void run(DiffDriveSimulator &simulator, const std::vector<TimedCommand> &script);
    } // namespace sim
} // namespace arcnav

#endif
