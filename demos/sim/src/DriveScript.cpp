#include "arcnav/sim/DriveScript.h"

#include <cmath>

namespace arcnav
{
    namespace sim
    {
        std::vector<TimedCommand> roundedRectangle(double length, double width, double turnRadius, double speed,
                                                   int laps, double settle)
        {
            std::vector<TimedCommand> script;
            const double w = speed / turnRadius, quarter = (M_PI / 2.0) / w;
            for (int lap = 0; lap < laps; ++lap)
                for (int side = 0; side < 4; ++side)
                {
                    script.push_back({(side % 2 == 0 ? length : width) / speed, {speed, 0.0}});
                    script.push_back({quarter, {speed, w}});
                }
            if (settle > 0.0)
                script.push_back({settle, {0.0, 0.0}});
            return script;
        }

        void run(DiffDriveSimulator &simulator, const std::vector<TimedCommand> &script)
        {
            for (const TimedCommand &c : script)
                simulator.advance(c.duration, c.command);
        }
    } // namespace sim
} // namespace arcnav
