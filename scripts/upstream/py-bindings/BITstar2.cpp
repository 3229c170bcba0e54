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

/* Python binding of 2BIT* (ompl::geometric::BITstar2) for OMPL's nanobind module. scripts/upstream/make-pr.sh
   copies this file to py-bindings/geometric/planners/bitstar2/BITstar2.cpp of an OMPL checkout. */

#include <nanobind/nanobind.h>
#include <nanobind/stl/shared_ptr.h>
#include <nanobind/stl/string.h>

#include "ompl/base/PlannerData.h"
#include "ompl/base/PlannerTerminationCondition.h"
#include "ompl/geometric/planners/bitstar2/BITstar2.h"
#include "../../init.h"

namespace nb = nanobind;
namespace ob = ompl::base;
namespace og = ompl::geometric;

void ompl::binding::geometric::initPlannersBitstar2_BITstar2(nb::module_ &m)
{
    nb::class_<og::BITstar2, ob::Planner>(m, "BITstar2")
        .def(nb::init<const ob::SpaceInformationPtr &, const std::string &>(), nb::arg("si"),
             nb::arg("name") = "BITstar2")

        // solve(ptc) or solve(seconds)
        .def("solve",
             [](og::BITstar2 &planner, nb::object limit)
             {
                 if (nb::isinstance<ob::PlannerTerminationCondition>(limit))
                     return planner.solve(nb::cast<ob::PlannerTerminationCondition>(limit));
                 if (nb::isinstance<double>(limit) || nb::isinstance<int>(limit))
                     return planner.solve(ob::timedPlannerTerminationCondition(nb::cast<double>(limit)));
                 throw nb::type_error("BITstar2.solve: expected a PlannerTerminationCondition or a time in seconds");
             })
        .def(
            "getPlannerData", [](const og::BITstar2 &planner, ob::PlannerData &data) { planner.getPlannerData(data); },
            nb::arg("data"))
        .def("setup", &og::BITstar2::setup)
        .def("clear", &og::BITstar2::clear)
        .def("clearQuery", &og::BITstar2::clearQuery)

        // Progress
        .def("bestCost", &og::BITstar2::bestCost)
        .def("numIterations", &og::BITstar2::numIterations)
        .def("numBatches", &og::BITstar2::numBatches)

        // Parameters (the same as the planner's declared parameters)
        .def("setRewireFactor", &og::BITstar2::setRewireFactor, nb::arg("rewireFactor"))
        .def("getRewireFactor", &og::BITstar2::getRewireFactor)
        .def("setSamplesPerBatch", &og::BITstar2::setSamplesPerBatch, nb::arg("samples"))
        .def("getSamplesPerBatch", &og::BITstar2::getSamplesPerBatch)
        .def("setUseKNearest", &og::BITstar2::setUseKNearest, nb::arg("useKNearest"))
        .def("getUseKNearest", &og::BITstar2::getUseKNearest)
        .def("setUseGraphPruning", &og::BITstar2::setUseGraphPruning, nb::arg("prune"))
        .def("getUseGraphPruning", &og::BITstar2::getUseGraphPruning)
        .def("setPruneThresholdFraction", &og::BITstar2::setPruneThresholdFraction, nb::arg("fractionalChange"))
        .def("getPruneThresholdFraction", &og::BITstar2::getPruneThresholdFraction)
        .def("setConnectionStrategy", &og::BITstar2::setConnectionStrategy, nb::arg("strategy"))
        .def("getConnectionStrategy", &og::BITstar2::getConnectionStrategy)
        .def("setNearestConnectionProbability", &og::BITstar2::setNearestConnectionProbability, nb::arg("probability"))
        .def("getNearestConnectionProbability", &og::BITstar2::getNearestConnectionProbability)
        .def("setDelayRewiringUntilInitialSolution", &og::BITstar2::setDelayRewiringUntilInitialSolution,
             nb::arg("delay"))
        .def("getDelayRewiringUntilInitialSolution", &og::BITstar2::getDelayRewiringUntilInitialSolution)
        .def("setInitialInflationFactor", &og::BITstar2::setInitialInflationFactor, nb::arg("factor"))
        .def("getInitialInflationFactor", &og::BITstar2::getInitialInflationFactor)
        .def("setStuckTreeDrawsPerBatch", &og::BITstar2::setStuckTreeDrawsPerBatch, nb::arg("draws"))
        .def("getStuckTreeDrawsPerBatch", &og::BITstar2::getStuckTreeDrawsPerBatch)
        .def("setRootDraws", &og::BITstar2::setRootDraws, nb::arg("draws"))
        .def("getRootDraws", &og::BITstar2::getRootDraws)
        .def("setSolutionShortcuts", &og::BITstar2::setSolutionShortcuts, nb::arg("attempts"))
        .def("getSolutionShortcuts", &og::BITstar2::getSolutionShortcuts)
        .def("setMaxInitialGoalStates", &og::BITstar2::setMaxInitialGoalStates, nb::arg("goalStates"))
        .def("getMaxInitialGoalStates", &og::BITstar2::getMaxInitialGoalStates)
        .def("setMaxGoalStatesPerBatch", &og::BITstar2::setMaxGoalStatesPerBatch, nb::arg("goalStates"))
        .def("getMaxGoalStatesPerBatch", &og::BITstar2::getMaxGoalStatesPerBatch)
        .def("setFindApproximateSolutions", &og::BITstar2::setFindApproximateSolutions, nb::arg("findApproximate"))
        .def("getFindApproximateSolutions", &og::BITstar2::getFindApproximateSolutions)
        .def("setStopOnEachSolutionImprovement", &og::BITstar2::setStopOnEachSolutionImprovement, nb::arg("stop"))
        .def("getStopOnEachSolutionImprovement", &og::BITstar2::getStopOnEachSolutionImprovement);
}
