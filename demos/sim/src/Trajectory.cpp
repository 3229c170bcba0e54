#include "arcnav/sim/Trajectory.h"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace arcnav
{
    namespace sim
    {
        void writeTumTrajectory(const std::string &path, const std::vector<StampedPose> &poses)
        {
            std::ofstream out(path);
            if (!out)
                throw std::runtime_error(path + ": cannot open for writing (TUM trajectory)");
            out << std::setprecision(12) << "# t x y z qx qy qz qw\n";
            for (const StampedPose &p : poses)
            {
                const Eigen::Quaterniond &q = p.q_world_base;
                out << p.t << ' ' << p.p_world_base.x() << ' ' << p.p_world_base.y() << ' ' << p.p_world_base.z() << ' '
                    << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
            }
        }
    } // namespace sim
} // namespace arcnav
