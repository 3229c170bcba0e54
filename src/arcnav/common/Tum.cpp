/*********************************************************************
 * Software License Agreement (BSD License)
 *
 *  Copyright (c) 2026, ARC Nav authors
 *  All rights reserved.
 *
 *  Redistribution and use in source and binary forms, with or without
 *  modification, are permitted provided that the following conditions
 *  are met:
 *
 *   * Redistributions of source code must retain the above copyright
 *     notice, this list of conditions and the following disclaimer.
 *   * Redistributions in binary form must reproduce the above
 *     copyright notice, this list of conditions and the following
 *     disclaimer in the documentation and/or other materials provided
 *     with the distribution.
 *   * Neither the name of the copyright holder nor the names of its
 *     contributors may be used to endorse or promote products derived
 *     from this software without specific prior written permission.
 *
 *  THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS
 *  "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT
 *  LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS
 *  FOR A PARTICULAR PURPOSE ARE DISCLAIMED. IN NO EVENT SHALL THE
 *  COPYRIGHT OWNER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT,
 *  INCIDENTAL, SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING,
 *  BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR SERVICES;
 *  LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER
 *  CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN CONTRACT, STRICT
 *  LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN
 *  ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
 *  POSSIBILITY OF SUCH DAMAGE.
 *********************************************************************/

/* Authors: ARC Nav authors */

#include "arcnav/common/Tum.h"

#include <cmath>

#include "arcnav/common/Error.h"
#include "arcnav/common/Table.h"

namespace arcnav
{
    std::vector<StampedPose> readTum(const std::string &path)
    {
        const NumericTable table(path, {"t", "x", "y", "z", "qx", "qy", "qz", "qw"}, ' ', false);
        std::vector<StampedPose> out;
        for (std::size_t r = 0; r < table.rows().size(); ++r)
        {
            const std::vector<double> &row = table.rows()[r];
            StampedPose p;
            p.t = row[0];
            p.p_world_base = Eigen::Vector3d(row[1], row[2], row[3]);
            const Eigen::Quaterniond q(row[7], row[4], row[5], row[6]);
            if (std::abs(q.norm() - 1.0) > 1e-3)
                throw Error(table.where(r), "qx qy qz qw", "expected a unit quaternion",
                            "norm " + std::to_string(q.norm()));
            p.q_world_base = q.normalized();
            out.push_back(p);
        }
        return out;
    }

    void writeTum(const std::string &path, const std::vector<StampedPose> &poses)
    {
        std::ofstream out = openForWriting(path);
        out << "# t x y z qx qy qz qw\n";
        for (const StampedPose &p : poses)
        {
            const Eigen::Quaterniond &q = p.q_world_base;
            out << p.t << ' ' << p.p_world_base.x() << ' ' << p.p_world_base.y() << ' ' << p.p_world_base.z() << ' '
                << q.x() << ' ' << q.y() << ' ' << q.z() << ' ' << q.w() << '\n';
        }
        if (!out)
            throw Error(path, "", "could not write the trajectory");
    }
} // namespace arcnav
