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

#include "arcnav/problems/OmplDemoProblems.h"

#include <cmath>
#include <stdexcept>

#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace arcnav
{
    namespace problems
    {
        namespace
        {
            // Fraction of the diagonal between the states a motion check looks at (OMPL's demo uses the same).
            constexpr double kCorridorResolution = 0.001;

            class CorridorChecker : public ob::StateValidityChecker
            {
            public:
                CorridorChecker(const ob::SpaceInformationPtr &si, double width)
                    : ob::StateValidityChecker(si), width_(width)
                {
                }

                bool isValid(const ob::State *state) const override
                {
                    return si_->satisfiesBounds(state) &&
                           inHypercubeCorridor(state->as<ob::RealVectorStateSpace::StateType>()->values,
                                               si_->getStateDimension(), width_);
                }

            private:
                double width_;
            };
        } // namespace

        bool inHypercubeCorridor(const double *x, unsigned int dimension, double width)
        {
            // The edge k the point may be on: the leading coordinates at the far end (>= 1 - width) are the edges
            // already walked; every coordinate after k must still be at the near end (<= width).
            unsigned int k = 0u;
            while (k + 1u < dimension && x[k] >= 1.0 - width)
                ++k;
            for (unsigned int i = k + 1u; i < dimension; ++i)
                if (x[i] > width)
                    return false;
            return true;
        }

        Problem makeHypercubeCorridor(unsigned int dimension, double width)
        {
            if (dimension < 2u)
                throw std::invalid_argument("hypercube corridor: dimension must be at least 2, got " +
                                            std::to_string(dimension));
            auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
            space->setBounds(0.0, 1.0);
            Problem p;
            p.name = "hypercube_corridor_r" + std::to_string(dimension);
            p.setup = std::make_shared<og::SimpleSetup>(space);
            const ob::SpaceInformationPtr &si = p.setup->getSpaceInformation();
            si->setStateValidityCheckingResolution(kCorridorResolution);
            // A point between two checked states is within half a step of one of them (Euclidean, so in every
            // coordinate): shrinking the tube by just over that keeps every checked motion inside the true tube.
            p.margin = 0.51 * kCorridorResolution * space->getMaximumExtent();
            if (!(width > p.margin && width < 0.5))
                throw std::invalid_argument("hypercube corridor: width must be in (" + std::to_string(p.margin) +
                                            ", 0.5), got " + std::to_string(width));
            si->setStateValidityChecker(std::make_shared<CorridorChecker>(si, width - p.margin));
            const double tolerance = p.margin;
            p.trueValidity = [space, dimension, width, tolerance](const ob::State *state)
            {
                const double *x = state->as<ob::RealVectorStateSpace::StateType>()->values;
                for (unsigned int i = 0; i < dimension; ++i)
                    if (!(x[i] >= -tolerance && x[i] <= 1.0 + tolerance))
                        return false;
                return inHypercubeCorridor(x, dimension, width);
            };
            p.setup->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
            ob::ScopedState<> start(space);
            ob::ScopedState<> goal(space);
            for (unsigned int i = 0; i < dimension; ++i)
            {
                start[i] = 0.0;
                goal[i] = 1.0;
            }
            p.setup->setStartAndGoalStates(start, goal);
            si->setup();
            if (!si->isValid(start.get()) || !si->isValid(goal.get()))
                throw std::logic_error("hypercube corridor: start or goal outside the tube");
            return p;
        }
    } // namespace problems
} // namespace arcnav
