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

// arcnav_mbm: the MotionBenchMaker benchmark with VAMP's Panda (OMPL 2.x built with VAMP). Usage: arcnav_mbm --help.
#include <iostream>
#include <memory>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/vamp/VampMotionValidator.h>
#include <ompl/vamp/VampStateSpace.h>
#include <ompl/vamp/VampStateValidityChecker.h>
#include <vamp/collision/factory.hh>
#include <vamp/robots/panda.hh>
#include <vamp/vector.hh>

#include "arcnav/common/Error.h"
#include "arcnav/mbm/Mbm.h"

namespace
{
    namespace ob = ompl::base;
    using Robot = vamp::robots::Panda;
    using Environment = vamp::collision::Environment<vamp::FloatVector<vamp::FloatVectorWidth>>;

    std::array<float, 3> floats(const std::array<double, 3> &v)
    {
        return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
    }

    /** \brief VAMP's Panda among a problem's spheres, capsules and cuboids; OMPL's VAMP validity checker and motion
        validator. */
    class PandaBackend : public arcnav::mbm::Backend
    {
    public:
        std::string robot() const override
        {
            return "panda";
        }
        unsigned int dimension() const override
        {
            return Robot::dimension;
        }
        std::string description() const override
        {
            return "VAMP Panda, SIMD width " + std::to_string(vamp::FloatVectorWidth) +
                   "; OMPL's VampStateValidityChecker and VampMotionValidator; cylinders as capsules (cuboids in "
                   "the box family, as VAMP's own loader does)";
        }

        ob::SpaceInformationPtr prepare(const arcnav::mbm::Problem &problem) override
        {
            using Kind = arcnav::mbm::Obstacle::Kind;
            namespace factory = vamp::collision::factory;
            vamp::collision::Environment<float> env;
            // As VAMP's own environment builder does: shapes whose axis is the z axis go to the lists VAMP checks
            // with its z-aligned tests, and every list is sorted by distance from the robot's base, which VAMP's
            // checks require (they stop at the first obstacle farther than the robot's spheres reach).
            const auto addCuboid = [&env](const vamp::collision::Cuboid<float> &c)
            { (c.axis_3_z == 1.0f ? env.z_aligned_cuboids : env.cuboids).push_back(c); };
            for (const arcnav::mbm::Obstacle &o : problem.obstacles)
            {
                const auto position = floats(o.position);
                const auto euler = floats(o.eulerXyz);
                const auto radius = static_cast<float>(o.radius);
                if (o.kind == Kind::Sphere)
                    env.spheres.push_back(factory::sphere::array(position, radius));
                else if (o.kind == Kind::Box)
                    addCuboid(factory::cuboid::array(position, euler, floats(o.halfExtents)));
                else if (problem.family == "box")
                    // The box family's top-down grasp of the can: a capsule's round caps would overapproximate it.
                    addCuboid(
                        factory::cuboid::array(position, euler, {radius, radius, static_cast<float>(o.length / 2.0)}));
                else
                {
                    const auto capsule =
                        factory::capsule::center::array(position, euler, radius, static_cast<float>(o.length));
                    (capsule.xv == 0.0f && capsule.yv == 0.0f ? env.z_aligned_capsules : env.capsules)
                        .push_back(capsule);
                }
            }
            env.sort();
            environment_ = std::make_shared<Environment>(env);
            auto space = std::make_shared<ompl::vamp::VampStateSpace<Robot>>();
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(
                std::make_shared<ompl::vamp::VampStateValidityChecker<Robot>>(si, *environment_));
            si->setMotionValidator(std::make_shared<ompl::vamp::VampMotionValidator<Robot>>(si, *environment_));
            si->setup();
            return si;
        }

    private:
        std::shared_ptr<Environment> environment_;
    };
} // namespace

int main(int argc, char **argv)
{
    try
    {
        const arcnav::mbm::Options options =
            arcnav::mbm::parseArguments(std::vector<std::string>(argv + 1, argv + argc));
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(options.seed);
        PandaBackend backend;
        const unsigned int invalid = arcnav::mbm::runBenchmark(options, backend, std::cout, std::cerr);
        if (invalid > 0u)
            std::cout << invalid << " runs returned a path that VAMP's validator refuses (column valid)\n";
        return 0;
    }
    catch (const arcnav::mbm::HelpRequested &help)
    {
        std::cout << help.text;
        return 0;
    }
    catch (const arcnav::Error &e)
    {
        std::cerr << "arcnav_mbm: " << e.what() << "\n";
        return 2;
    }
}
