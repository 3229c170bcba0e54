# Software License Agreement (BSD License)
#
# Copyright (c) 2026, ARC Nav authors.
# All rights reserved.
#
# Redistribution and use in source and binary forms, with or without modification, are permitted provided that the
# following conditions are met: redistributions of source code must retain the above copyright notice, this list of
# conditions and the following disclaimer; redistributions in binary form must reproduce the above copyright notice,
# this list of conditions and the following disclaimer in the documentation and/or other materials provided with the
# distribution; neither the name of the copyright holder nor the names of its contributors may be used to endorse or
# promote products derived from this software without specific prior written permission.
#
# THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS" AND ANY EXPRESS OR IMPLIED WARRANTIES,
# INCLUDING, BUT NOT LIMITED TO, THE IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE ARE
# DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL,
# SPECIAL, EXEMPLARY, OR CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF SUBSTITUTE GOODS OR
# SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY,
# WHETHER IN CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE) ARISING IN ANY WAY OUT OF THE USE
# OF THIS SOFTWARE, EVEN IF ADVISED OF THE POSSIBILITY OF SUCH DAMAGE.

# Author: ARC Nav authors

"""2BIT* (ompl.geometric.BITstar2) from Python: R^2 and SE(2), every parameter, progress during solve()."""

import math

import pytest
from ompl import base as ob
from ompl import geometric as og


def make_setup(space, is_valid, start_values, goal_values):
    """A SimpleSetup on space with the validity checker is_valid, a start, a goal and the path-length objective."""
    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(is_valid)
    si.setup()
    ss = og.SimpleSetup(si)
    start = si.allocState()
    goal = si.allocState()
    for i, value in enumerate(start_values):
        start[i] = value
    for i, value in enumerate(goal_values):
        goal[i] = value
    ss.setStartAndGoalStates(start, goal)
    ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    return ss, si, start


def r2_setup():
    """The unit square with the square (0.3, 0.7)^2 taken out; start and goal at opposite corners."""
    space = ob.RealVectorStateSpace(2)
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(0.0)
    bounds.setHigh(1.0)
    space.setBounds(bounds)

    def is_valid(state):
        return not (0.3 < state[0] < 0.7 and 0.3 < state[1] < 0.7)

    return make_setup(space, is_valid, (0.1, 0.1), (0.9, 0.9))


def se2_setup():
    """SE(2) in [-1, 1]^2 with a disc of radius 0.4 at the origin; start left of it, goal right of it, turned."""
    space = ob.SE2StateSpace()
    bounds = ob.RealVectorBounds(2)
    bounds.setLow(-1.0)
    bounds.setHigh(1.0)
    space.setBounds(bounds)

    def is_valid(state):
        return math.hypot(state.getX(), state.getY()) > 0.4

    si = ob.SpaceInformation(space)
    si.setStateValidityChecker(is_valid)
    si.setup()
    ss = og.SimpleSetup(si)
    start = space.allocState()
    start.setX(-0.8)
    start.setY(0.0)
    start.setYaw(0.0)
    goal = space.allocState()
    goal.setX(0.8)
    goal.setY(0.0)
    goal.setYaw(math.pi / 2.0)
    ss.setStartAndGoalStates(start, goal)
    ss.setOptimizationObjective(ob.PathLengthOptimizationObjective(si))
    return ss, si, start


def check_path(ss, si, start):
    """The solution is exact, valid, joins the start to the goal and is no shorter than the straight line.
    (The start is the caller's state: ProblemDefinition.getStartState() hands its state to Python to own.)"""
    assert ss.haveExactSolutionPath()
    path = ss.getSolutionPath()
    assert path.getStateCount() >= 2
    assert path.check(), "every state and motion of the path must be valid"
    first, last = path.getState(0), path.getState(path.getStateCount() - 1)
    assert si.distance(first, start) == pytest.approx(0.0, abs=1e-9)
    assert ss.getProblemDefinition().getGoal().isSatisfied(last)
    assert path.length() >= si.distance(start, last) - 1e-9


@pytest.mark.parametrize("make_setup, seconds", [(r2_setup, 1.0), (se2_setup, 2.0)], ids=["R2", "SE2"])
def test_bitstar2_plans(make_setup, seconds):
    ss, si, start = make_setup()
    ss.setPlanner(og.BITstar2(si))
    assert ss.solve(seconds)
    check_path(ss, si, start)
    # The obstacle stands on the straight line in both problems: the path goes round it.
    path = ss.getSolutionPath()
    assert path.length() > si.distance(start, path.getState(path.getStateCount() - 1)) + 1e-3


def test_bitstar2_every_parameter():
    """Each setter's value comes back from its getter; a value out of range is refused; the planner plans with all
    of them set."""
    ss, si, start = r2_setup()
    planner = og.BITstar2(si, "BITstar2-python")
    assert planner.getName() == "BITstar2-python"
    values = [
        ("RewireFactor", 1.5),
        ("SamplesPerBatch", 50),
        ("UseKNearest", False),
        ("UseGraphPruning", False),
        ("PruneThresholdFraction", 0.1),
        ("ConnectionStrategy", "adaptive"),
        ("NearestConnectionProbability", 0.25),
        ("DelayRewiringUntilInitialSolution", False),
        ("InitialInflationFactor", 2.0),
        ("StuckTreeDrawsPerBatch", 20),
        ("RootDraws", 5),
        ("SolutionShortcuts", 10),
        ("MaxInitialGoalStates", 2),
        ("MaxGoalStatesPerBatch", 1),
        ("FindApproximateSolutions", True),
        ("StopOnEachSolutionImprovement", True),
    ]
    for accessor, value in values:
        getattr(planner, "set" + accessor)(value)
        got = getattr(planner, "get" + accessor)()
        if isinstance(value, float):
            assert got == pytest.approx(value), accessor
        else:
            assert got == value, accessor
    with pytest.raises(Exception):
        planner.setRewireFactor(0.5)
    with pytest.raises(Exception):
        planner.setConnectionStrategy("no such strategy")
    assert planner.getRewireFactor() == pytest.approx(1.5)
    assert planner.getConnectionStrategy() == "adaptive"

    planner.setStopOnEachSolutionImprovement(False)
    ss.setPlanner(planner)
    assert ss.solve(1.0)
    check_path(ss, si, start)


def test_bitstar2_progress_during_solve():
    """The progress properties are read while solve() runs (from the termination condition, which solve() calls)
    and the cost they report never increases."""
    ss, si, start = r2_setup()
    planner = og.BITstar2(si)
    ss.setPlanner(planner)
    ss.setup()
    properties = planner.getPlannerProgressProperties()
    for name in ("best cost DOUBLE", "iterations INTEGER", "batches INTEGER"):
        assert name in properties, name

    seen = []

    def stop():
        seen.append(
            (
                float(properties["best cost DOUBLE"]()),
                int(properties["iterations INTEGER"]()),
                int(properties["batches INTEGER"]()),
            )
        )
        return len(seen) >= 2000

    status = planner.solve(ob.PlannerTerminationCondition(stop))
    assert status
    assert len(seen) >= 2
    costs = [cost for cost, _, _ in seen]
    finite = [cost for cost in costs if math.isfinite(cost)]
    assert finite, "a cost must be reported before solve() returns"
    assert all(later <= earlier + 1e-12 for earlier, later in zip(finite, finite[1:]))
    assert seen[-1][1] > 0 and seen[-1][2] > 0
    # The property is text with six significant digits; the planner's own getter has the full value.
    assert planner.bestCost().value() <= finite[-1] * (1.0 + 1e-5)
    assert planner.numIterations() >= seen[-1][1]
    check_path(ss, si, start)

    data = ob.PlannerData(si)
    planner.getPlannerData(data)
    assert data.numVertices() > 2
    assert data.numStartVertices() == 1
    assert data.numGoalVertices() >= 1

    # A second query after clear() plans again from nothing.
    planner.clear()
    ss.getProblemDefinition().clearSolutionPaths()
    assert ss.solve(1.0)
    check_path(ss, si, start)
