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

// The MotionBenchMaker driver (benchmarks/mbm) without VAMP, for test_mbm.py: the options, problem file, runs and logs
// of arcnav_mbm, with a collision checker of the test's own. The robot is a point: a state is in collision when its
// first three coordinates lie inside an obstacle of the problem (spheres, boxes and cylinders with their poses).
#include <cmath>
#include <iostream>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "arcnav/common/Error.h"
#include "arcnav/mbm/Mbm.h"

namespace
{
    namespace ob = ompl::base;
    using arcnav::mbm::Obstacle;

    /** \brief p in the obstacle's frame (R = Rz(c) Ry(b) Rx(a), so local = R^T (p - position)). */
    std::array<double, 3> local(const Obstacle &o, const double *p)
    {
        const double a = o.eulerXyz[0], b = o.eulerXyz[1], c = o.eulerXyz[2];
        const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
                     sc = std::sin(c);
        const double r[3][3] = {{cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa},
                                {sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa},
                                {-sb, cb * sa, cb * ca}};
        const double d[3] = {p[0] - o.position[0], p[1] - o.position[1], p[2] - o.position[2]};
        std::array<double, 3> out{};
        for (int i = 0; i < 3; ++i)
            out[i] = r[0][i] * d[0] + r[1][i] * d[1] + r[2][i] * d[2];
        return out;
    }

    bool inside(const Obstacle &o, const double *p)
    {
        const auto q = local(o, p);
        switch (o.kind)
        {
            case Obstacle::Kind::Sphere:
                return q[0] * q[0] + q[1] * q[1] + q[2] * q[2] <= o.radius * o.radius;
            case Obstacle::Kind::Box:
                return std::abs(q[0]) <= o.halfExtents[0] && std::abs(q[1]) <= o.halfExtents[1] &&
                       std::abs(q[2]) <= o.halfExtents[2];
            case Obstacle::Kind::Cylinder:
                return q[0] * q[0] + q[1] * q[1] <= o.radius * o.radius && std::abs(q[2]) <= o.length / 2.0;
        }
        return false;
    }

    class PointBackend : public arcnav::mbm::Backend
    {
    public:
        std::string robot() const override
        {
            return "point";
        }
        unsigned int dimension() const override
        {
            return 3u;
        }
        std::string description() const override
        {
            return "a point robot among the problem's obstacles (test)";
        }
        ob::SpaceInformationPtr prepare(const arcnav::mbm::Problem &problem) override
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(3u);
            space->setBounds(-2.0, 2.0);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            const std::vector<Obstacle> obstacles = problem.obstacles;
            si->setStateValidityChecker(
                [si, obstacles](const ob::State *s)
                {
                    const double *p = s->as<ob::RealVectorStateSpace::StateType>()->values;
                    if (!si->satisfiesBounds(s))
                        return false;
                    for (const Obstacle &o : obstacles)
                        if (inside(o, p))
                            return false;
                    return true;
                });
            si->setStateValidityCheckingResolution(0.005);
            si->setup();
            return si;
        }
    };
} // namespace

int main(int argc, char **argv)
{
    try
    {
        const auto options = arcnav::mbm::parseArguments(std::vector<std::string>(argv + 1, argv + argc));
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(options.seed);
        PointBackend backend;
        const unsigned int invalid = arcnav::mbm::runBenchmark(options, backend, std::cout, std::cerr);
        std::cout << "invalid paths: " << invalid << "\n";
        return 0;
    }
    catch (const arcnav::mbm::HelpRequested &help)
    {
        std::cout << help.text;
        return 0;
    }
    catch (const arcnav::Error &e)
    {
        std::cerr << "mbm_point_driver: " << e.what() << "\n";
        return 2;
    }
}
