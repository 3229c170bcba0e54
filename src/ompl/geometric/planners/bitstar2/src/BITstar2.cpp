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

#include "ompl/geometric/planners/bitstar2/BITstar2.h"

#include <algorithm>
#include <cmath>
#include <iterator>

#include "ompl/base/ScopedState.h"
#include "ompl/base/goals/GoalSampleableRegion.h"
#include "ompl/base/goals/GoalState.h"
#include "ompl/base/goals/GoalStates.h"
#include "ompl/base/objectives/PathLengthOptimizationObjective.h"
#include "ompl/base/samplers/informed/RejectionInfSampler.h"
#include "ompl/util/Exception.h"
#include "ompl/util/String.h"

#include "ompl/geometric/planners/bitstar2/datastructures/OmplCompat.h"
#include "ompl/geometric/planners/bitstar2/datastructures/PathShortcut.h"

namespace ompl
{
    namespace geometric
    {
        using bitstar2::Direction;
        using bitstar2::index;
        using bitstar2::opposite;
        using bitstar2::QueueEntry;

        namespace
        {
            // Samples in the first batch; the batches before the first solution double up to samples_per_batch.
            constexpr unsigned int INITIAL_BATCH_SIZE = 10u;
            // Goals with more states than this are sampled by rejection (see allocateSampler()).
            constexpr unsigned int MAX_GOALS_FOR_DIRECT_SAMPLING = 10000u;
            // Draws one sampleUniform() call may make before it gives up. A call does not look at the termination
            // condition, and when the informed set is a tiny part of the space (a near-optimal solution, a goal
            // region, an objective without a direct sampler) an unbounded call can run for seconds; the batch
            // loop looks at the condition between calls.
            constexpr unsigned int SAMPLE_ATTEMPTS_PER_CALL = 100u;
            // A stuck tree whose draws are mostly kept draws a probe of stuck_tree_draws_per_batch divided by this.
            constexpr unsigned int STUCK_PROBE_DIVISOR = 20u;
            // The reaches of the draws near the roots, as fractions of the space's maximum extent, taken in turn.
            constexpr double ROOT_DRAW_REACHES[] = {0.1, 0.05, 0.025};
        } // namespace

        BITstar2::BITstar2(const base::SpaceInformationPtr &si, const std::string &name) : base::Planner(si, name)
        {
            specs_.recognizedGoal = base::GOAL_SAMPLEABLE_REGION;
            specs_.approximateSolutions = true;
            specs_.optimizingPaths = true;
            specs_.multithreaded = false;
            specs_.directed = true;
            specs_.canReportIntermediateSolutions = true;

            declareParameters();
            addProgressProperties();
        }

        void BITstar2::addProgressProperties()
        {
            // Every property reads an atomic: they are polled from the benchmark's thread during solve().
            addPlannerProgressProperty("best cost DOUBLE", [this] { return ompl::toString(bestCostValue_.load()); });
            addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
            addPlannerProgressProperty("batches INTEGER", [this] { return std::to_string(batches_.load()); });
            addPlannerProgressProperty("forward vertices INTEGER",
                                       [this] { return std::to_string(tree(Direction::FORWARD).numVertices()); });
            addPlannerProgressProperty("reverse vertices INTEGER",
                                       [this] { return std::to_string(tree(Direction::REVERSE).numVertices()); });
            addPlannerProgressProperty("state collision checks INTEGER",
                                       [this] { return std::to_string(stateChecks_.load()); });
            addPlannerProgressProperty("edge collision checks INTEGER",
                                       [this] { return std::to_string(edgeChecks_.load()); });
            addPlannerProgressProperty("connection attempts INTEGER",
                                       [this] { return std::to_string(connectionAttempts_.load()); });
            addPlannerProgressProperty("connection successes INTEGER",
                                       [this] { return std::to_string(connectionSuccesses_.load()); });
        }

        BITstar2::~BITstar2() = default;

        // ---------------------------------------------------------------------------------------------------
        // Set-up and re-entrance.

        void BITstar2::setup()
        {
            Planner::setup();
            if (!pdef_)
            {
                OMPL_WARN("%s: setup() was called without a problem definition; it will run again in solve().",
                          getName().c_str());
                setup_ = false;
                return;
            }

            if (pdef_->hasOptimizationObjective())
                opt_ = pdef_->getOptimizationObjective();
            else
            {
                OMPL_INFORM("%s: No optimization objective specified. Defaulting to optimizing path length.",
                            getName().c_str());
                opt_ = std::make_shared<base::PathLengthOptimizationObjective>(si_);
                pdef_->setOptimizationObjective(opt_);
            }
            queue_.setObjective(opt_);
            updateInflatable();
            symmetricMotions_ = si_->getStateSpace()->hasSymmetricInterpolate();

            // The informed sampler needs the start and goal states, which a problem definition may not have yet
            // (OMPL's own tests set a planner up before they add them): solve() makes it.
            sampler_.reset();
            samplerGoal_ = nullptr;
            samplerQuery_.clear();
            nearSampler_ = si_->allocStateSampler();

            graph_.setup(this);
            for (auto &tree : trees_)
                tree.setup(this, opt_);
            resetSearch();
        }

        void BITstar2::allocateSampler()
        {
            // Informed sampling where the objective offers it, rejection sampling of the informed set otherwise.
            // OMPL's direct path-length sampler enumerates every goal state in its constructor (one ellipse per
            // start-goal pair), which never ends for a region with unboundedly many states: use rejection
            // sampling for those too.
            const unsigned int maxCalls = SAMPLE_ATTEMPTS_PER_CALL;
            const auto *goal = dynamic_cast<const base::GoalSampleableRegion *>(pdef_->getGoal().get());
            const bool countableGoal = goal != nullptr && goal->maxSampleCount() <= MAX_GOALS_FOR_DIRECT_SAMPLING;
            sampler_.reset();
            if (countableGoal)
            {
                try
                {
                    sampler_ = opt_->allocInformedStateSampler(pdef_, maxCalls);
                }
                catch (const ompl::Exception &e)
                {
                    OMPL_INFORM("%s: no direct informed sampler for this problem (%s); using rejection sampling.",
                                getName().c_str(), e.what());
                }
            }
            if (!sampler_)
                sampler_ = std::make_shared<base::RejectionInfSampler>(pdef_, maxCalls);

            samplerGoal_ = pdef_->getGoal().get();
            samplerQuery_ = querySignature();
        }

        std::vector<double> BITstar2::querySignature() const
        {
            // The start states and, for goals made of states, the goal states: what an informed sampler is made of.
            std::vector<double> signature;
            std::vector<double> reals;
            auto append = [&](const base::State *state)
            {
                si_->getStateSpace()->copyToReals(reals, state);
                signature.insert(signature.end(), reals.begin(), reals.end());
            };
            signature.push_back(static_cast<double>(pdef_->getStartStateCount()));
            for (unsigned int i = 0u; i < pdef_->getStartStateCount(); ++i)
                append(pdef_->getStartState(i));
            if (const auto *goal = dynamic_cast<const base::GoalState *>(pdef_->getGoal().get()))
                append(goal->getState());
            else if (const auto *goals = dynamic_cast<const base::GoalStates *>(pdef_->getGoal().get()))
            {
                signature.push_back(static_cast<double>(goals->getStateCount()));
                for (std::size_t i = 0u; i < goals->getStateCount(); ++i)
                    append(goals->getState(static_cast<unsigned int>(i)));
            }
            return signature;
        }

        void BITstar2::setProblemDefinition(const base::ProblemDefinitionPtr &pdef)
        {
            Planner::setProblemDefinition(pdef);
            resetSearch();
            setup_ = false;
        }

        void BITstar2::clear()
        {
            // The planner stays set up (its sampler and nearest-neighbour structures are kept, emptied): solve()
            // checks whether the query changed.
            Planner::clear();
            resetSearch();
            strategy_.reset();
        }

        void BITstar2::clearQuery()
        {
            // Samples of an informed set belong to one query: forgetting the query forgets the graph.
            clear();
        }

        void BITstar2::resetSearch()
        {
            lowerBoundStale_ = true;
            queue_.clear();
            for (auto &tree : trees_)
                tree.clear();
            graph_.clear();
            changedMeetings_.clear();
            pendingRoots_.clear();
            checkedEdges_.clear();
            stuckDraws_[0] = StuckDraws{};
            stuckDraws_[1] = StuckDraws{};
            batchSamples_ = 0u;
            uniformSamples_ = 0u;
            lookupFrom_ = 0u;
            const base::Cost infinite{std::numeric_limits<double>::infinity()};
            bestCost_ = opt_ ? opt_->infiniteCost() : infinite;
            graphCost_ = bestCost_;
            prunedCost_ = bestCost_;
            publishedCost_ = bestCost_;
            publishedPath_.reset();
            shortcutsPending_ = false;
            bestMeeting_ = nullptr;
            rewiringPending_ = false;
            nextFullSearch_ = 0u;
            solutionsDirty_ = false;
            newSolution_ = false;
            approximateState_ = nullptr;
            approximateDistance_ = std::numeric_limits<double>::infinity();
            bestCostValue_ = bestCost_.value();
            iterations_ = 0u;
            batches_ = 0u;
            rootDrawsDue_ = false;
            stateChecks_ = 0u;
            edgeChecks_ = 0u;
            connectionAttempts_ = 0u;
            connectionSuccesses_ = 0u;
        }

        bool BITstar2::ensureSetup()
        {
            if (!pdef_)
            {
                OMPL_ERROR("%s: no problem definition was set.", getName().c_str());
                return false;
            }
            if (!setup_)
                setup();
            return setup_;
        }

        // ---------------------------------------------------------------------------------------------------
        // solve() and its steps.

        base::PlannerStatus BITstar2::solve(const base::PlannerTerminationCondition &ptc)
        {
            if (!ensureSetup())
                return base::PlannerStatus::ABORT;
            const base::PlannerStatus problemStatus = checkProblem();
            if (problemStatus != base::PlannerStatus::UNKNOWN)
                return problemStatus;
            const base::PlannerStatus inputStatus = ensureStartAndGoalStates(ptc);
            if (inputStatus != base::PlannerStatus::UNKNOWN)
                return inputStatus;
            if (!sampler_ || samplerGoal_ != pdef_->getGoal().get() || querySignature() != samplerQuery_)
                allocateSampler();

            OMPL_INFORM("%s: starting planning with %u states (%u forward and %u reverse vertices).", getName().c_str(),
                        static_cast<unsigned int>(graph_.size()),
                        static_cast<unsigned int>(tree(Direction::FORWARD).numVertices()),
                        static_cast<unsigned int>(tree(Direction::REVERSE).numVertices()));

            // The solutions' shortcuts stop at the same condition (publishSolution()), however deep in the search.
            struct TerminationScope
            {
                const base::PlannerTerminationCondition *&slot;
                ~TerminationScope()
                {
                    slot = nullptr;
                }
            } scope{solveTermination_};
            solveTermination_ = &ptc;
            if (shortcutsPending_ && bestMeeting_ != nullptr)
                publishSolution();
            newSolution_ = false;
            while (!ptc && !(stopOnImprovement_ && newSolution_))
            {
                if (bestMeeting_ != nullptr && (opt_->isSatisfied(bestCost_) || isOptimal(bestCost_)))
                    break;
                iterate(ptc);
            }
            return reportStatus();
        }

        base::PlannerStatus BITstar2::checkProblem() const
        {
            // An incomplete problem is reported as a status (Planner::checkValidity() would throw).
            if (pdef_->getStartStateCount() == 0u)
            {
                OMPL_ERROR("%s: the problem definition has no start state.", getName().c_str());
                return base::PlannerStatus::INVALID_START;
            }
            if (!pdef_->getGoal())
            {
                OMPL_ERROR("%s: the problem definition has no goal.", getName().c_str());
                return base::PlannerStatus::INVALID_GOAL;
            }
            if (dynamic_cast<base::GoalSampleableRegion *>(pdef_->getGoal().get()) == nullptr)
            {
                OMPL_ERROR("%s: the goal must be a GoalSampleableRegion (the reverse tree grows from goal states).",
                           getName().c_str());
                return base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
            }
            return base::PlannerStatus::UNKNOWN;
        }

        base::PlannerStatus BITstar2::ensureStartAndGoalStates(const base::PlannerTerminationCondition &ptc)
        {
            bool newStarts = false;
            while (const base::State *start = pis_.nextStart())
            {
                addRoot(addState(start), Direction::FORWARD);
                newStarts = true;
            }
            if (tree(Direction::FORWARD).roots().empty())
            {
                OMPL_ERROR("%s: there are no valid start states.", getName().c_str());
                return base::PlannerStatus::INVALID_START;
            }

            if (tree(Direction::REVERSE).roots().empty())
            {
                // Wait (within the termination condition) for the first goal state, then take what is ready.
                if (const base::State *goal = pis_.nextGoal(ptc))
                    addRoot(addState(goal), Direction::REVERSE);
                addNewGoalStates(maxInitialGoalStates_ - 1u);
            }
            if (tree(Direction::REVERSE).roots().empty())
            {
                OMPL_ERROR("%s: there are no valid goal states (none could be sampled, or all were invalid).",
                           getName().c_str());
                return base::PlannerStatus::INVALID_GOAL;
            }

            if (newStarts)
                for (const auto &state : graph_.states())
                    updateHeuristics(state.get());
            return base::PlannerStatus::UNKNOWN;
        }

        void BITstar2::addNewGoalStates(unsigned int maxNew)
        {
            for (unsigned int i = 0u; i < maxNew && pis_.haveMoreGoalStates(); ++i)
            {
                const base::State *goal = pis_.nextGoal();
                if (goal == nullptr)
                    break;
                bitstar2::State *state = addState(goal);
                // A goal state that cannot be on a better solution is not worth a root.
                if (bestMeeting_ != nullptr &&
                    !better(opt_->combineCosts(state->costToComeHeuristic, state->costToGoHeuristic), bestCost_))
                {
                    graph_.removeLastState();
                    continue;
                }
                addRoot(state, Direction::REVERSE);
            }
        }

        void BITstar2::iterate(const base::PlannerTerminationCondition &ptc)
        {
            ++iterations_;
            if (queue_.empty() || !better(queue_.top().key, graphCost_))
            {
                if (rootDrawsDue_)
                {
                    rootDrawsDue_ = false;
                    addRootDraws(ptc);
                    return;
                }
                startNewBatch(ptc);
                return;
            }
            const QueueEntry entry = queue_.top();
            queue_.pop();
            switch (entry.kind)
            {
                case QueueEntry::Kind::EDGE:
                    processEdge(entry);
                    break;
                case QueueEntry::Kind::EXPANSION:
                    // A vertex whose cost fell since this entry was queued has a newer entry (every fall of a cost
                    // queues one): expanding the old one too would queue its edges twice.
                    if (!better(expansionKey(entry.parent, entry.direction), entry.key))
                        expand(entry.parent, entry.direction);
                    break;
                case QueueEntry::Kind::LOOKUP:
                    for (bitstar2::State *vertex : graph_.neighbours(entry.parent, batches_.load()))
                        for (auto d : {Direction::FORWARD, Direction::REVERSE})
                            if (vertex->inTree(d))
                                queueEdge(vertex, entry.parent, d);
                    break;
            }
            if (solutionsDirty_)
                updateBestSolution();
        }

        void BITstar2::startNewBatch(const base::PlannerTerminationCondition &ptc)
        {
            ++batches_;
            queue_.clear();
            // The batch's new states are appended from here on; a prune moves the states and marks survivors
            // anywhere (prune() then scans from the start).
            lookupFrom_ = graph_.size();
            if (usePruning_ && bestMeeting_ != nullptr && improvedSinceLastPrune())
                prune();
            // New goal states and new samples are marked with this batch (so are the survivors of pruned subtrees).
            if (batches_ > 1u)
                addNewGoalStates(maxGoalStatesPerBatch_);
            const std::size_t endedBatchSamples = batchSamples_;
            addSamples(ptc);
            rootDrawsDue_ = batches_ == 1u && rootDraws_ > 0u;
            graph_.updateConnectionLimits(sampler_->getInformedMeasure(bestCost_), rewireFactor_);
            growStuckTrees(endedBatchSamples, ptc);
            // From here on, the trees' growth counts what this batch's search adds (the draws above do not count).
            for (auto &tree : trees_)
                tree.resetGrowth();
            queueBatchSearch();
        }

        bool BITstar2::improvedSinceLastPrune() const
        {
            if (!opt_->isFinite(prunedCost_))
                return true;
            const double change =
                std::abs(prunedCost_.value() - bestCost_.value()) / std::max(std::abs(prunedCost_.value()), 1e-12);
            return change > pruneFraction_;
        }

        void BITstar2::addSamples(const base::PlannerTerminationCondition &ptc)
        {
            // New samples from the informed set of the current solution (the whole space without one). Before the
            // first solution the batches grow geometrically up to samples_per_batch (10, 20, 40, ...): the samples
            // are uniform either way, but an easy problem is solved after a few of them.
            unsigned int batchSize = samplesPerBatch_;
            if (bestMeeting_ == nullptr)
            {
                const std::size_t doublings = std::min<std::size_t>(batches_.load() - 1u, 20u);
                batchSize = static_cast<unsigned int>(
                    std::min<std::size_t>(samplesPerBatch_, std::size_t{INITIAL_BATCH_SIZE} << doublings));
            }
            base::State *sample = si_->allocState();
            batchSamples_ = 0u;
            for (unsigned int i = 0u; i < batchSize && !ptc; ++i)
            {
                if (!sampler_->sampleUniform(sample, bestCost_))
                    continue;
                ++stateChecks_;
                if (si_->isValid(sample))
                {
                    addState(sample);
                    ++batchSamples_;
                    ++uniformSamples_;
                }
            }
            si_->freeState(sample);
        }

        void BITstar2::addRootDraws(const base::PlannerTerminationCondition &ptc)
        {
            // A root can be confined where the uniform samples are not: a gripper's goal inside a shelf, an arm
            // tucked between obstacles. Every long edge from it fails, and the first batches search in vain, where
            // RRT-Connect's steps of a fifth of the extent leave it. When the first batch's search has ended without
            // a solution, states drawn near each root at a few scales give the search short edges out of such a root,
            // and a straight line perturbed at its ends, without knowing the scale at which the root's free space
            // opens; the batch's search goes on with them. Drawn only then, they cost nothing where the first batch
            // solves the problem (extra states in every neighbour query cost more than a search where the space's
            // distance is dear, as a car's is). They are samples of the first batch, checked lazily like the
            // uniform ones; finitely many, once per query (doc/2bitstar.md, "Asymptotic optimality").
            if (bestMeeting_ != nullptr)
                return;
            const double extent = si_->getMaximumExtent();
            // A sampler's neighbourhood need not be near in the space's distance: for a car (Dubins, Reeds-Shepp) a
            // state beside the root with another heading is a long manoeuvre away. A draw counts only if its motion
            // from (to) the root is no longer than the diagonal of the box a real vector sampler draws it from.
            const double nearFactor = std::sqrt(static_cast<double>(si_->getStateDimension()));
            base::State *draw = si_->allocState();
            for (auto d : {Direction::FORWARD, Direction::REVERSE})
            {
                const std::vector<bitstar2::State *> &roots = tree(d).roots();
                for (unsigned int i = 0u; i < rootDraws_ && !roots.empty() && !ptc; ++i)
                {
                    const bitstar2::State *root = roots[i % roots.size()];
                    const double reach = extent * ROOT_DRAW_REACHES[i % std::size(ROOT_DRAW_REACHES)];
                    nearSampler_->sampleUniformNear(draw, root->raw(), reach);
                    const double distance =
                        d == Direction::FORWARD ? si_->distance(root->raw(), draw) : si_->distance(draw, root->raw());
                    if (distance > nearFactor * reach)
                        continue;
                    ++stateChecks_;
                    if (si_->isValid(draw))
                        addState(draw)->drawnNearRoot = true;
                }
            }
            si_->freeState(draw);
            // The roots' cached neighbour lists lack the draws: expanded again, each root queues its edges to them
            // (the edges it has tried are in the edge cache).
            graph_.releaseNeighbours();
            for (auto d : {Direction::FORWARD, Direction::REVERSE})
                for (bitstar2::State *root : tree(d).roots())
                    queueExpansion(root, d);
        }

        void BITstar2::queueBatchSearch()
        {
            // Lazy, ordered connection of the new samples: each is queued with the key h^(start, x) + h^(x, goal),
            // which bounds the keys of all edges into it, and when it comes up, the tree vertices among its k
            // nearest neighbours (or within the radius) queue their edges to it. New roots are expanded in full.
            // Within a batch, a vertex whose cost falls is expanded again, its descendants too (connect()), so the
            // batch's search is a complete label-correcting search of the edges it has queued. Old vertices are not
            // expanded at every batch; a full search (every vertex expanded, every state looked up) runs at the first
            // batch after the first solution (the rewirings delayed until then) and from there at batches whose
            // number has doubled (b, 2b, 4b, ...): infinitely many batches search the whole current graph, as BIT*
            // does at every batch (doc/2bitstar.md, "Asymptotic optimality"). A full search's expansions and
            // look-ups go to the queue's sweep.
            for (const auto &[root, direction] : pendingRoots_)
                queueExpansion(root, direction);
            pendingRoots_.clear();
            const bool fullSearch = bestMeeting_ != nullptr && (rewiringPending_ || batches_ >= nextFullSearch_);
            if (fullSearch)
            {
                queue_.beginSweep();
                rewiringPending_ = false;
                nextFullSearch_ = 2u * batches_.load();
                for (auto d : {Direction::FORWARD, Direction::REVERSE})
                    for (bitstar2::State *vertex : tree(d).vertices())
                        queueExpansion(vertex, d);
            }
            // Neighbour lists of earlier batches are stale: free them, so the cache holds this batch's only. A full
            // search looks up and expands every state: cached, its lists would hold k entries for every state of
            // the graph.
            graph_.releaseNeighbours();
            graph_.setCacheNeighbours(!fullSearch);
            const auto &states = graph_.states();
            for (std::size_t i = fullSearch ? 0u : lookupFrom_; i < states.size(); ++i)
                if (fullSearch || states[i]->batchAdded == batches_.load())
                    queueLookup(states[i].get());
            queue_.endSweep();
        }

        void BITstar2::queueLookup(bitstar2::State *sample)
        {
            // Before the first solution a state drawn near a root is not looked up: it is one of its root's nearest
            // neighbours, so the root's expansion queues the edge to it, and once it has joined, its connection
            // attempt reaches for the other tree. Its look-up would come first of all (its key is about the straight
            // edge's) and query the neighbours of a state that most problems do not need.
            if (sample->drawnNearRoot && bestMeeting_ == nullptr)
                return;
            const base::Cost &toCome = sample->costToComeHeuristic;
            const base::Cost &toGo = sample->costToGoHeuristic;
            if (!better(opt_->combineCosts(toCome, toGo), graphCost_))
                return;
            const base::Cost key = opt_->betterCost(queueKey(toCome, toGo), queueKey(toGo, toCome));
            queue_.push(QueueEntry{sample, nullptr, key, Direction::FORWARD, QueueEntry::Kind::LOOKUP});
        }

        void BITstar2::growStuckTrees(std::size_t endedBatchSamples, const base::PlannerTerminationCondition &ptc)
        {
            // Before the first solution, a tree that gained no vertex in a batch that brought new valid samples has
            // searched every edge the graph offers it, new samples included: it sits in a cavity whose way out no
            // sample has hit yet (BFMT*'s extended mode starts at the same point). A batch without a valid sample
            // says nothing about the tree: where the free space is a sliver of the space (a thin corridor), most
            // batches bring none, and draws there would only slow the uniform stream that solves it. While no
            // batch has brought a valid sample at all, the draws are the only source of states (a long kinematic
            // chain's free space, which uniform samples do not hit). Uniform samples reach a small cavity's way
            // out too rarely; draws near the tree's own vertices, kept when the motion to that vertex is valid,
            // grow it through the opening as a random tree would. These states are not uniform: they are added
            // only before the first solution, finitely many, next to the uniform samples of every batch
            // (doc/2bitstar.md, "Asymptotic optimality").
            if (bestMeeting_ != nullptr || stuckTreeDraws_ == 0u || batches_ <= 1u)
                return;
            // Both are decided before either grows: a draw kept by one tree may connect to the other.
            bool stuck[2];
            for (auto d : {Direction::FORWARD, Direction::REVERSE})
                stuck[index(d)] = tree(d).growth() == 0u && (endedBatchSamples > 0u || uniformSamples_ == 0u) &&
                                  !tree(d).vertices().empty();
            for (auto d : {Direction::FORWARD, Direction::REVERSE})
                if (stuck[index(d)])
                    growStuckTree(d, ptc);
        }

        void BITstar2::growStuckTree(Direction direction, const base::PlannerTerminationCondition &ptc)
        {
            // Draws are refused where the space next to the tree is blocked at their reach: the tree sits in a
            // cavity or a passage, and a full round of draws is what finds its way out. Where a round keeps more
            // than half of them, the tree has free space around it at the graph's own scale, and the uniform samples
            // connect to it as they land there: full rounds would only fill that space, at the cost of a checked
            // motion per draw. Such a tree draws again only at a batch twice as late, and only a probe of a
            // twentieth of the budget; the first round of a tree is such a probe too. A round stops early once it
            // shows that most of its draws are kept. While no batch has brought a valid sample, nothing else adds
            // states, and every round is full.
            StuckDraws &record = stuckDraws_[index(direction)];
            const bool uniformStream = uniformSamples_ > 0u;
            if (uniformStream && record.open && batches_.load() < record.nextProbe)
                return;
            const bool probe = uniformStream && (!record.measured || record.open);
            const unsigned int budget = probe ? std::max(1u, stuckTreeDraws_ / STUCK_PROBE_DIVISOR) : stuckTreeDraws_;

            // The draws' reach starts at the connection radius, halves after a round that kept none (a cavity much
            // smaller than the radius, as in high dimensions) and doubles, up to the radius, after one that kept more
            // than a tenth.
            double &reach = record.reach;
            if (!(reach > 0.0) || reach > graph_.radius())
                reach = graph_.radius();
            base::State *draw = si_->allocState();
            base::ScopedState<> targetState(si_);
            bitstar2::State target(targetState.get(), 0u);
            unsigned int kept = 0u;
            unsigned int drawn = 0u;
            bool mostKept = false;
            for (; drawn < budget && bestMeeting_ == nullptr && !ptc && !mostKept; ++drawn)
            {
                bitstar2::State *vertex = drawVertex(direction, target);
                nearSampler_->sampleUniformNear(draw, vertex->raw(), reach);
                ++stateChecks_;
                if (!si_->isValid(draw))
                    continue;
                ++edgeChecks_;
                if (!(direction == Direction::FORWARD ? si_->checkMotion(vertex->raw(), draw)
                                                      : si_->checkMotion(draw, vertex->raw())))
                    continue;
                bitstar2::State *added = addState(draw);
                connect(vertex, added, direction, edgeCost(vertex, added, direction));
                queueExpansion(added, direction);
                tryConnectTrees(added, direction);
                ++kept;
                // A round ends as soon as its draws show that most are kept (more than half, by two standard
                // deviations of a fair coin: kept - drawn / 2 > sqrt(drawn), first possible at 5 of 5): the tree has
                // free space around it, and the rest of a full round would only fill it. Not while the draws are
                // the only source of states.
                const double n = static_cast<double>(drawn + 1u);
                mostKept = uniformStream && static_cast<double>(kept) - 0.5 * n > std::sqrt(n);
            }
            si_->freeState(draw);
            if (drawn < budget && !mostKept)
                return; // interrupted: the round measured nothing
            record.measured = true;
            record.open = 2u * kept > drawn;
            if (record.open)
                record.nextProbe = 2u * batches_.load();
            if (kept == 0u)
                reach *= 0.5;
            else if (10u * kept > drawn)
                reach = std::min(2.0 * reach, graph_.radius());
        }

        bitstar2::State *BITstar2::drawVertex(Direction direction, bitstar2::State &target)
        {
            // A tree that is stuck while valid samples arrive sits in a cavity whose way out may be next to any of its
            // vertices. While no batch has brought a valid sample, the draws are the only source of states and a tree
            // explores as a random tree does: the vertex nearest to a uniform state is one on the tree's frontier,
            // whose Voronoi cell is large (RRT's Voronoi bias), and the tree runs along a thin corridor or a chain's
            // narrow free space instead of filling the space around its root.
            if (uniformSamples_ > 0u)
                return tree(direction).randomVertex(drawRng_);
            nearSampler_->sampleUniform(target.raw());
            return tree(direction).nearest(&target);
        }

        void BITstar2::processEdge(const QueueEntry &edge)
        {
            bitstar2::State *parent = edge.parent;
            bitstar2::State *child = edge.child;
            const Direction d = edge.direction;
            const bitstar2::TreeVertex &parentVertex = parent->vertex(d);
            const bitstar2::TreeVertex &childVertex = child->vertex(d);
            if (!parentVertex.inTree || childVertex.isRoot || childVertex.parent == parent)
                return;

            // Lazy: first the heuristic, then the true cost, the collision check only if the edge still helps.
            const base::Cost costToGoHeuristic =
                d == Direction::FORWARD ? child->costToGoHeuristic : child->costToComeHeuristic;
            const base::Cost newCostHeuristic =
                opt_->combineCosts(parentVertex.cost, edgeCostHeuristic(parent, child, d));
            if (!better(opt_->combineCosts(newCostHeuristic, costToGoHeuristic), graphCost_))
                return;
            if (childVertex.inTree && !better(newCostHeuristic, childVertex.cost))
                return;

            const base::Cost cost = edgeCost(parent, child, d);
            const base::Cost newCost = opt_->combineCosts(parentVertex.cost, cost);
            if (!better(opt_->combineCosts(newCost, costToGoHeuristic), graphCost_))
                return;
            if (childVertex.inTree && !better(newCost, childVertex.cost))
                return;
            if (!isEdgeValid(parent, child, d))
                return;

            const bool wasInTree = childVertex.inTree;
            connect(parent, child, d, cost);
            queueExpansion(child, d);
            if (!wasInTree)
                tryConnectTrees(child, d);
        }

        void BITstar2::tryConnectTrees(bitstar2::State *state, Direction direction)
        {
            const Direction other = opposite(direction);
            const bitstar2::Tree &otherTree = tree(other);
            if (otherTree.vertices().empty() || state->inTree(other))
                return;

            const auto target = strategy_.choose(rng_);
            bitstar2::State *goal = target == bitstar2::ConnectionStrategy::Target::NEAREST
                                        ? otherTree.nearest(state)
                                        : otherTree.randomVertex(rng_);
            const bitstar2::TreeVertex &goalVertex = goal->vertex(direction);
            if (goal == state || goalVertex.isRoot)
                return;

            // The connection makes `goal` a vertex of this tree, so the solution through it costs
            // g(state) + c(state, goal) + g_other(goal). Skip attempts that cannot improve anything.
            const base::Cost &stateCost = state->vertex(direction).cost;
            const base::Cost &otherCost = goal->vertex(other).cost;
            const base::Cost viaHeuristic = opt_->combineCosts(stateCost, edgeCostHeuristic(state, goal, direction));
            if (!better(opt_->combineCosts(viaHeuristic, otherCost), graphCost_))
                return;
            if (goalVertex.inTree && !better(viaHeuristic, goalVertex.cost))
                return;

            ++connectionAttempts_;
            const base::Cost cost = edgeCost(state, goal, direction);
            const base::Cost via = opt_->combineCosts(stateCost, cost);
            const bool success = better(opt_->combineCosts(via, otherCost), graphCost_) &&
                                 (!goalVertex.inTree || better(via, goalVertex.cost)) &&
                                 isEdgeValid(state, goal, direction);
            strategy_.report(target, success);
            if (!success)
                return;
            ++connectionSuccesses_;
            connect(state, goal, direction, cost);
            updateBestSolution();
            queueExpansion(goal, direction);
        }

        base::PlannerStatus BITstar2::reportStatus()
        {
            if (solutionsDirty_)
                updateBestSolution();
            if (bestMeeting_ != nullptr)
            {
                // Solutions are published when found; re-publish if the user emptied the problem's solutions.
                if (!pdef_->hasExactSolution() && publishedPath_)
                    bitstar2::compat::addSolution(pdef_, publishedPath_, opt_, publishedCost_, getName(), false, 0.0);
                OMPL_INFORM("%s: solution of cost %.6f; %u batches, %u iterations, %u forward and %u reverse "
                            "vertices, %u samples, %u edge checks.",
                            getName().c_str(), publishedCost_.value(), static_cast<unsigned int>(batches_.load()),
                            static_cast<unsigned int>(iterations_.load()),
                            static_cast<unsigned int>(tree(Direction::FORWARD).numVertices()),
                            static_cast<unsigned int>(tree(Direction::REVERSE).numVertices()),
                            static_cast<unsigned int>(graph_.size()), static_cast<unsigned int>(edgeChecks_.load()));
                return base::PlannerStatus::EXACT_SOLUTION;
            }
            if (findApproximate_ && approximateState_ != nullptr)
            {
                publishApproximateSolution();
                OMPL_WARN("%s: no exact solution; returning an approximate solution %.6f from the goal.",
                          getName().c_str(), approximateDistance_);
                return base::PlannerStatus::APPROXIMATE_SOLUTION;
            }
            OMPL_WARN(
                "%s: no solution found before the termination condition (%u batches, %u samples, %u edge checks).",
                getName().c_str(), static_cast<unsigned int>(batches_.load()), static_cast<unsigned int>(graph_.size()),
                static_cast<unsigned int>(edgeChecks_.load()));
            return base::PlannerStatus::TIMEOUT;
        }

        // ---------------------------------------------------------------------------------------------------
        // The graph.

        bitstar2::State *BITstar2::addState(const base::State *state)
        {
            bitstar2::State *added = graph_.addState(state, batches_.load());
            updateHeuristics(added);
            return added;
        }

        bool BITstar2::isOptimal(const base::Cost &cost)
        {
            // A lower bound on every solution: once the goal has no more states to give, every solution ends at a
            // goal root, so the best start-to-goal-root heuristic; otherwise the best start's admissible cost-to-go
            // to the goal region. A solution that costs no more (the straight edge), to within rounding, cannot be
            // improved, and the time left is not spent. Recomputed only when the roots changed.
            const bool allGoals = !pis_.haveMoreGoalStates();
            if (lowerBoundStale_ || allGoals != lowerBoundAllGoals_)
            {
                lowerBound_ = opt_->infiniteCost();
                for (bitstar2::State *start : tree(Direction::FORWARD).roots())
                {
                    if (!allGoals)
                        lowerBound_ = opt_->betterCost(lowerBound_, start->costToGoHeuristic);
                    else
                        for (bitstar2::State *goal : tree(Direction::REVERSE).roots())
                            lowerBound_ =
                                opt_->betterCost(lowerBound_, opt_->motionCostHeuristic(start->raw(), goal->raw()));
                }
                lowerBoundStale_ = false;
                lowerBoundAllGoals_ = allGoals;
            }
            if (!opt_->isFinite(lowerBound_))
                return false;
            const base::Cost slack(1e-9 * std::max(1.0, std::abs(lowerBound_.value())));
            return !better(opt_->combineCosts(lowerBound_, slack), cost);
        }

        void BITstar2::updateHeuristics(bitstar2::State *state) const
        {
            base::Cost toCome = opt_->infiniteCost();
            for (bitstar2::State *start : tree(Direction::FORWARD).roots())
                toCome = opt_->betterCost(toCome, opt_->motionCostHeuristic(start->raw(), state->raw()));
            if (tree(Direction::FORWARD).roots().empty())
                toCome = opt_->identityCost();
            state->costToComeHeuristic = toCome;
            state->costToGoHeuristic = opt_->costToGo(state->raw(), pdef_->getGoal().get());
        }

        void BITstar2::addRoot(bitstar2::State *state, Direction direction)
        {
            lowerBoundStale_ = true;
            tree(direction).addRoot(state);
            pendingRoots_.emplace_back(state, direction);
            if (direction == Direction::FORWARD)
                updateApproximateSolution(state);
            if (state->inTree(opposite(direction)))
            {
                state->isMeeting = true;
                changedMeetings_.push_back(state);
                solutionsDirty_ = true;
            }
        }

        void BITstar2::connect(bitstar2::State *parent, bitstar2::State *child, Direction direction,
                               const base::Cost &edgeCost)
        {
            bitstar2::Tree &grown = tree(direction);
            if (grown.connect(parent, child, edgeCost) && child->inTree(opposite(direction)))
                child->isMeeting = true;
            if (child->isMeeting)
                changedMeetings_.push_back(child);
            // Meeting states whose cost fell are noted, and every descendant is queued for expansion again: its edges
            // rejected under the old cost may help now, and its queued ones carry old keys.
            grown.updateDescendantCosts(child,
                                        [this, direction](bitstar2::State *descendant)
                                        {
                                            if (descendant->isMeeting)
                                                changedMeetings_.push_back(descendant);
                                            queueExpansion(descendant, direction);
                                        });
            solutionsDirty_ = solutionsDirty_ || !changedMeetings_.empty();

            if (direction == Direction::FORWARD)
                updateApproximateSolution(child);
        }

        void BITstar2::updateApproximateSolution(bitstar2::State *forwardVertex)
        {
            // Only when asked for: the goal distance costs a call per new forward vertex.
            if (!findApproximate_)
                return;
            double distance = std::numeric_limits<double>::infinity();
            pdef_->getGoal()->isSatisfied(forwardVertex->raw(), &distance);
            if (distance < approximateDistance_)
            {
                approximateDistance_ = distance;
                approximateState_ = forwardVertex;
            }
        }

        void BITstar2::updateInflatable()
        {
            // Inflating a heuristic by a factor means something for costs that add up from zero and are minimised
            // (path length, work, time); other objectives keep BIT*'s order.
            inflatable_ = opt_ && inflationFactor_ != 1.0 && opt_->identityCost().value() == 0.0 &&
                          opt_->isCostBetterThan(base::Cost(0.0), base::Cost(1.0));
        }

        base::Cost BITstar2::queueKey(const base::Cost &costToCome, const base::Cost &costToGo) const
        {
            // Before the first solution the order is greedy, ABIT*-style: g + e h^ with e = initial_inflation_factor.
            // No bound is read from a key then (the best cost is infinite); at the first solution the keys become
            // admissible, and the next batch is a full search with admissible keys (startNewBatch()).
            if (bestMeeting_ != nullptr || !inflatable_)
                return opt_->combineCosts(costToCome, costToGo);
            return opt_->combineCosts(costToCome, base::Cost(inflationFactor_ * costToGo.value()));
        }

        base::Cost BITstar2::expansionKey(bitstar2::State *state, Direction direction) const
        {
            // Uninflated: g + h^ bounds the (inflated or not) keys of all the vertex's edges.
            const base::Cost costToGo =
                direction == Direction::FORWARD ? state->costToGoHeuristic : state->costToComeHeuristic;
            return opt_->combineCosts(state->vertex(direction).cost, costToGo);
        }

        void BITstar2::queueExpansion(bitstar2::State *state, Direction direction)
        {
            const base::Cost key = expansionKey(state, direction);
            if (better(key, graphCost_))
                queue_.push(QueueEntry{state, nullptr, key, direction, QueueEntry::Kind::EXPANSION});
        }

        void BITstar2::expand(bitstar2::State *state, Direction direction)
        {
            if (!state->inTree(direction))
                return;
            for (bitstar2::State *candidate : graph_.neighbours(state, batches_.load()))
                queueEdge(state, candidate, direction);
        }

        void BITstar2::queueEdge(bitstar2::State *parent, bitstar2::State *child, Direction direction)
        {
            const bitstar2::TreeVertex &vertex = parent->vertex(direction);
            const bitstar2::TreeVertex &childVertex = child->vertex(direction);
            if (child == parent || child == vertex.parent || childVertex.isRoot || childVertex.parent == parent)
                return;
            const base::Cost costToGo =
                direction == Direction::FORWARD ? child->costToGoHeuristic : child->costToComeHeuristic;
            // Before the first solution only edges that grow a tree are worth their cost; rewirings wait.
            if (childVertex.inTree && delayRewiring_ && bestMeeting_ == nullptr)
                return;
            const base::Cost via = opt_->combineCosts(vertex.cost, edgeCostHeuristic(parent, child, direction));
            if (!better(opt_->combineCosts(via, costToGo), graphCost_))
                return;
            if (childVertex.inTree && !better(via, childVertex.cost))
                return;
            queue_.push(QueueEntry{parent, child, queueKey(via, costToGo), direction, QueueEntry::Kind::EDGE});
        }

        void BITstar2::prune()
        {
            prunedCost_ = bestCost_;
            std::size_t numRemoved = 0u;
            const std::vector<bool> remove = prunableStates(numRemoved);
            if (numRemoved == 0u)
                return;

            disconnectPrunableStates(remove);
            graph_.removeStates(remove);
            lookupFrom_ = 0u;
            for (auto &tree : trees_)
                tree.rebuildNearestNeighbors();
            for (bitstar2::State *s : tree(Direction::FORWARD).vertices())
                s->isMeeting = s->inTree(Direction::REVERSE);
            changedMeetings_.clear();
            forgetCheckedEdges(remove);
            if (approximateState_ != nullptr && remove[approximateState_->id()])
                approximateState_ = nullptr;
            OMPL_DEBUG("%s: pruned %u states, %u remain.", getName().c_str(), static_cast<unsigned int>(numRemoved),
                       static_cast<unsigned int>(graph_.size()));
        }

        std::vector<bool> BITstar2::prunableStates(std::size_t &numPrunable) const
        {
            // States on the best solution are never pruned (their heuristic may exceed its cost by rounding).
            std::vector<bool> keep(graph_.idLimit(), false);
            for (bitstar2::State *s = bestMeeting_; s != nullptr; s = s->vertex(Direction::FORWARD).parent)
                keep[s->id()] = true;
            for (bitstar2::State *s = bestMeeting_; s != nullptr; s = s->vertex(Direction::REVERSE).parent)
                keep[s->id()] = true;

            std::vector<bool> prunable(graph_.idLimit(), false);
            numPrunable = 0u;
            for (const auto &state : graph_.states())
            {
                const bitstar2::State *s = state.get();
                if (keep[s->id()] || s->vertex(Direction::FORWARD).isRoot || s->vertex(Direction::REVERSE).isRoot)
                    continue;
                const base::Cost bound = opt_->combineCosts(s->costToComeHeuristic, s->costToGoHeuristic);
                if (better(bestCost_, bound))
                {
                    prunable[s->id()] = true;
                    ++numPrunable;
                }
            }
            return prunable;
        }

        void BITstar2::disconnectPrunableStates(const std::vector<bool> &prunable)
        {
            // The subtrees below a prunable vertex leave its tree with it.
            std::vector<bitstar2::State *> disconnected;
            for (const auto &state : graph_.states())
                for (auto d : {Direction::FORWARD, Direction::REVERSE})
                    if (prunable[state->id()] && state->inTree(d))
                        tree(d).removeSubtree(state.get(), disconnected);
            // Survivors of removed subtrees are samples again, to be reconnected like new ones.
            for (bitstar2::State *s : disconnected)
            {
                s->isMeeting = false;
                if (!prunable[s->id()])
                    s->batchAdded = static_cast<std::uint32_t>(batches_.load());
            }
        }

        void BITstar2::forgetCheckedEdges(const std::vector<bool> &removed)
        {
            // Forget checked edges that touch removed states, so the cache stays as small as the graph.
            checkedEdges_.forget(removed);
        }

        // ---------------------------------------------------------------------------------------------------
        // Edges. In the reverse tree the motion runs from the child to its parent (towards the goal).

        base::Cost BITstar2::edgeCostHeuristic(bitstar2::State *parent, bitstar2::State *child,
                                               Direction direction) const
        {
            return direction == Direction::FORWARD ? opt_->motionCostHeuristic(parent->raw(), child->raw())
                                                   : opt_->motionCostHeuristic(child->raw(), parent->raw());
        }

        base::Cost BITstar2::edgeCost(bitstar2::State *parent, bitstar2::State *child, Direction direction) const
        {
            return direction == Direction::FORWARD ? opt_->motionCost(parent->raw(), child->raw())
                                                   : opt_->motionCost(child->raw(), parent->raw());
        }

        bool BITstar2::isEdgeValid(bitstar2::State *parent, bitstar2::State *child, Direction direction)
        {
            bitstar2::State *from = direction == Direction::FORWARD ? parent : child;
            bitstar2::State *to = direction == Direction::FORWARD ? child : parent;
            std::uint64_t a = from->id();
            std::uint64_t b = to->id();
            if (symmetricMotions_ && b < a)
                std::swap(a, b);
            const bitstar2::EdgeCache::Result known = checkedEdges_.find(a, b);
            if (known != bitstar2::EdgeCache::Result::UNKNOWN)
                return known == bitstar2::EdgeCache::Result::VALID;
            ++edgeChecks_;
            const bool valid = si_->checkMotion(from->raw(), to->raw());
            checkedEdges_.insert(a, b, valid);
            return valid;
        }

        // ---------------------------------------------------------------------------------------------------
        // Solutions.

        void BITstar2::updateBestSolution()
        {
            // Costs only fall, so the best solution is the best of the current one and the meeting states
            // whose cost changed since the last update.
            solutionsDirty_ = false;
            bitstar2::State *best = bestMeeting_;
            base::Cost bestCost = opt_->infiniteCost();
            if (best != nullptr)
                bestCost =
                    opt_->combineCosts(best->vertex(Direction::FORWARD).cost, best->vertex(Direction::REVERSE).cost);
            for (bitstar2::State *s : changedMeetings_)
            {
                if (!s->isMeeting)
                    continue;
                const base::Cost cost =
                    opt_->combineCosts(s->vertex(Direction::FORWARD).cost, s->vertex(Direction::REVERSE).cost);
                if (best == nullptr || better(cost, bestCost))
                {
                    best = s;
                    bestCost = cost;
                }
            }
            changedMeetings_.clear();
            if (best == nullptr || !better(bestCost, graphCost_))
                return;
            if (bestMeeting_ == nullptr && delayRewiring_)
                rewiringPending_ = true;
            bestMeeting_ = best;
            graphCost_ = bestCost;
            if (better(graphCost_, bestCost_))
                bestCost_ = graphCost_;
            newSolution_ = true;
            publishSolution();
        }

        std::vector<const base::State *> BITstar2::solutionStates(bitstar2::State *meeting) const
        {
            std::vector<const base::State *> states;
            if (meeting == nullptr)
                return states;
            for (bitstar2::State *s = meeting; s != nullptr; s = s->vertex(Direction::FORWARD).parent)
                states.push_back(s->raw());
            std::reverse(states.begin(), states.end());
            for (bitstar2::State *s = meeting->vertex(Direction::REVERSE).parent; s != nullptr;
                 s = s->vertex(Direction::REVERSE).parent)
                states.push_back(s->raw());
            return states;
        }

        void BITstar2::publishSolution()
        {
            // The graph's first solution as found, so that shortening never delays it; then the same path
            // shortened. The shorter path is published, and its cost bounds the informed set from here on
            // (bestCost_: the samples, pruning and goal states), while the graph's own cost bounds the search
            // (graphCost_), so that a graph solution costlier than the published path is still found and shortened:
            // a bound that is the cost of a valid solution excludes no better one, and a looser bound on the search
            // drops no edge the tighter one keeps (doc/2bitstar.md, "Asymptotic optimality").
            // Later graph solutions are published shortened only: the problem definition keeps every path it is
            // given.
            auto path = bitstar2::compat::makePath(si_, solutionStates(bestMeeting_));
            const bool first = !opt_->isFinite(publishedCost_);
            if (solutionShortcuts_ == 0u || first)
            {
                publishPath(path, path->cost(opt_));
                if (solutionShortcuts_ == 0u)
                    return;
                path = std::make_shared<PathGeometric>(*path); // the published path stays as it is
            }
            // The shortcuts stop at the solve's termination condition; a solution whose shortening it cut short is
            // shortened again at the start of the next solve() (a first-solution condition, then a timed one).
            const base::PlannerTerminationCondition &stop =
                solveTermination_ != nullptr ? *solveTermination_ : base::plannerAlwaysTerminatingCondition();
            // The first solution is published as its shortening goes, after 1, 2, 4, ... attempts (the same
            // attempts as in one run): a caller waiting for a path gets the shorter ones as they come. Later ones
            // are published once, so that the problem definition holds a few paths per solution.
            unsigned int done = 0u;
            for (unsigned int chunk = first ? 1u : solutionShortcuts_; done < solutionShortcuts_ && !stop();
                 chunk *= 2u)
            {
                const unsigned int attempts = std::min(chunk, solutionShortcuts_ - done);
                const base::Cost cost = bitstar2::shortcutPath(*path, opt_, attempts, rng_, stop);
                done += attempts;
                publishPath(done < solutionShortcuts_ ? std::make_shared<PathGeometric>(*path) : path, cost);
            }
            if (done == 0u) // stopped before any attempt: the graph's path, where it beats the published one
                publishPath(path, path->cost(opt_));
            shortcutsPending_ = stop();
        }

        void BITstar2::publishPath(const std::shared_ptr<PathGeometric> &path, const base::Cost &cost)
        {
            if (opt_->isFinite(publishedCost_) && !better(cost, publishedCost_))
                return;
            publishedCost_ = cost;
            publishedPath_ = path;
            if (better(cost, bestCost_))
                bestCost_ = cost;
            bestCostValue_ = cost.value();
            bitstar2::compat::addSolution(pdef_, path, opt_, cost, getName(), false, 0.0);
            if (const auto &callback = pdef_->getIntermediateSolutionCallback())
            {
                const std::vector<const base::State *> states(path->getStates().begin(), path->getStates().end());
                callback(this, states, cost);
            }
        }

        void BITstar2::publishApproximateSolution()
        {
            std::vector<const base::State *> states;
            for (bitstar2::State *s = approximateState_; s != nullptr; s = s->vertex(Direction::FORWARD).parent)
                states.push_back(s->raw());
            std::reverse(states.begin(), states.end());
            auto path = bitstar2::compat::makePath(si_, states);
            bitstar2::compat::addSolution(pdef_, path, opt_, path->cost(opt_), getName(), true, approximateDistance_);
        }

        void BITstar2::getPlannerData(base::PlannerData &data) const
        {
            Planner::getPlannerData(data);
            for (bitstar2::State *root : tree(Direction::FORWARD).roots())
                data.addStartVertex(base::PlannerDataVertex(root->raw(), 1));
            for (bitstar2::State *root : tree(Direction::REVERSE).roots())
                data.addGoalVertex(base::PlannerDataVertex(root->raw(), 2));
            for (auto d : {Direction::FORWARD, Direction::REVERSE})
            {
                const int tag = d == Direction::FORWARD ? 1 : 2;
                for (bitstar2::State *s : tree(d).vertices())
                {
                    const bitstar2::TreeVertex &vertex = s->vertex(d);
                    if (vertex.parent == nullptr)
                        continue;
                    // Edges in the start-to-goal direction: forward parent -> child, reverse child -> parent.
                    base::PlannerDataVertex parent(vertex.parent->raw(), tag);
                    base::PlannerDataVertex child(s->raw(), tag);
                    if (d == Direction::FORWARD)
                        data.addEdge(parent, child, base::PlannerDataEdge(), vertex.edgeCost);
                    else
                        data.addEdge(child, parent, base::PlannerDataEdge(), vertex.edgeCost);
                }
            }
            data.properties["best cost DOUBLE"] = ompl::toString(bestCostValue_.load());
        }

        base::Cost BITstar2::bestCost() const
        {
            return base::Cost(bestCostValue_.load());
        }

        std::size_t BITstar2::numIterations() const
        {
            return iterations_.load();
        }
        std::size_t BITstar2::numBatches() const
        {
            return batches_.load();
        }
    } // namespace geometric
} // namespace ompl
