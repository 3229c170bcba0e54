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

#ifndef OMPL_GEOMETRIC_PLANNERS_BITSTAR2_BITSTAR2_
#define OMPL_GEOMETRIC_PLANNERS_BITSTAR2_BITSTAR2_

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl/base/Planner.h"
#include "ompl/base/samplers/InformedStateSampler.h"
#include "ompl/geometric/PathGeometric.h"
#include "ompl/util/RandomNumbers.h"

#include "ompl/geometric/planners/bitstar2/datastructures/ConnectionStrategy.h"
#include "ompl/geometric/planners/bitstar2/datastructures/Direction.h"
#include "ompl/geometric/planners/bitstar2/datastructures/EdgeCache.h"
#include "ompl/geometric/planners/bitstar2/datastructures/RandomGeometricGraph.h"
#include "ompl/geometric/planners/bitstar2/datastructures/SearchQueue.h"
#include "ompl/geometric/planners/bitstar2/datastructures/State.h"
#include "ompl/geometric/planners/bitstar2/datastructures/Tree.h"

namespace ompl
{
    namespace geometric
    {
        /**
           @anchor gBITstar2
           @par Short description
           2BIT* is a bidirectional, almost-surely asymptotically optimal version of Batch Informed
           Trees (BIT*). One batch of informed samples is shared by a forward tree rooted at the start
           states and a reverse tree rooted at goal states. Both trees are searched in BIT*'s ordered,
           lazy way; edges between the trees are part of the same ordered search, so the planner keeps
           BIT*'s guarantees. In addition, after every expansion the planner tries to connect the two
           trees from the new vertex, either to its nearest vertex in the other tree or to a random one,
           chosen with probability P (or learnt online), which finds a first solution about as fast as
           RRT-Connect.
           @par External documentation
           M. Schlosser, S. Braun, J. Hoeppner, Y. Huang, F. Hemmert, M. Jaeger, A. Kirsch, 2BIT*:
           ARC Nav - A 3D Navigation Stack for Autonomous Robots, arXiv:2111.06923, 2021.<br>
           J. D. Gammell, T. D. Barfoot, S. S. Srinivasa, Batch Informed Trees (BIT*): Informed asymptotically
           optimal anytime search, The International Journal of Robotics Research, 39(5): 543-567, 2020.
           DOI: [10.1177/0278364919890396](https://doi.org/10.1177/0278364919890396)
        */

        /** \brief Bidirectional Batch Informed Trees (2BIT*). */
        class BITstar2 : public base::Planner
        {
        public:
            /** \brief Construct the planner for the given space information. */
            explicit BITstar2(const base::SpaceInformationPtr &si, const std::string &name = "BITstar2");

            /** \brief Destructor. */
            ~BITstar2() override;

            /** \brief Set up the planner: objective and nearest-neighbour structures. The problem definition may
                still lack its start and goal states; the informed sampler is made by solve(), once it has them. */
            void setup() override;

            /** \brief Forget everything: trees, samples, solutions and counters. */
            void clear() override;

            /** \brief Forget the query (starts, goals, solution) but keep settings. Same as clear() here,
                since samples of an informed set are specific to a query. */
            void clearQuery() override;

            /** \brief Solve until a solution is found (and, for an optimizing objective, until the
                termination condition holds). A repeated call continues from where the last one stopped. */
            base::PlannerStatus solve(const base::PlannerTerminationCondition &ptc) override;
            using Planner::solve;

            /** \brief Export both trees: start and goal roots tagged, edges in the start-to-goal direction. */
            void getPlannerData(base::PlannerData &data) const override;

            /** \brief The cost of the best solution found (infinite cost when none). */
            base::Cost bestCost() const;

            // Every numeric setter throws ompl::Exception, naming the parameter and its range, for a value outside
            // the range that its parameter declares; the parameter names are those of BIT* where BIT* has them.

            /** \brief Set the rewiring factor (the multiplier of the RGG radius or k), in [1, 100]
                (rewire_factor). */
            void setRewireFactor(double rewireFactor);
            /** \brief Get the rewiring factor. */
            double getRewireFactor() const;

            /** \brief Set the number of samples per batch, in [1, 10^6] (samples_per_batch). */
            void setSamplesPerBatch(unsigned int samples);
            /** \brief Get the number of samples per batch. */
            unsigned int getSamplesPerBatch() const;

            /** \brief Use a k-nearest (true) or r-disc (false) random geometric graph (use_k_nearest). */
            void setUseKNearest(bool useKNearest);
            /** \brief Get whether the graph is k-nearest. */
            bool getUseKNearest() const;

            /** \brief Prune samples and vertices that cannot improve the solution at each new batch
                (use_graph_pruning). */
            void setUseGraphPruning(bool prune);
            /** \brief Get whether graph pruning is enabled. */
            bool getUseGraphPruning() const;

            /** \brief Prune only when the solution improved by at least this fraction since the last prune, in
                [0, 1] (prune_threshold_as_fractional_cost_change). */
            void setPruneThresholdFraction(double fractionalChange);
            /** \brief Get the fractional cost change that triggers pruning. */
            double getPruneThresholdFraction() const;

            /** \brief Set the connection strategy: "nearest", "random", "mixed" or "adaptive"
                (connection_strategy). Throws ompl::Exception on any other name. */
            void setConnectionStrategy(const std::string &strategy);
            /** \brief Get the connection strategy's name. */
            std::string getConnectionStrategy() const;

            /** \brief Set P, the probability of connecting to the nearest (not a random) vertex in "mixed" mode
                and the initial P in "adaptive" mode, in [0, 1] (nearest_connection_probability). */
            void setNearestConnectionProbability(double probability);
            /** \brief Get P. */
            double getNearestConnectionProbability() const;

            /** \brief Before the first solution, only queue edges that add states to a tree; the rewirings are
                queued once, at the first batch after the first solution (delay_rewiring_to_first_solution). */
            void setDelayRewiringUntilInitialSolution(bool delay);
            /** \brief Get whether rewiring is delayed until the first solution. */
            bool getDelayRewiringUntilInitialSolution() const;

            /** \brief Set the factor on the cost-to-go heuristic in the queue's keys before the first solution
                (ABIT*'s inflation; 1 gives BIT*'s order), in [1, 10^6] (initial_inflation_factor). From the first
                solution on, keys are admissible. Used with objectives whose costs add up from zero and are
                minimised. */
            void setInitialInflationFactor(double factor);
            /** \brief Get the inflation factor used before the first solution. */
            double getInitialInflationFactor() const;

            /** \brief Before the first solution, the draws per batch near a tree that gained no vertex in the last
                batch although the batch brought valid samples, or while no batch has brought one (a tree in a
                cavity): each draw is a state near a random vertex of that tree (while no batch has brought a valid
                sample, near the vertex nearest to a uniform state), kept as that vertex's child when the motion
                between them is valid. A tree whose last round kept more than half of its draws draws a twentieth of
                this, at batches ever further apart. In [0, 10^6]; 0 switches this off (stuck_tree_draws_per_batch). */
            void setStuckTreeDrawsPerBatch(unsigned int draws);
            /** \brief Get the draws per batch near a stuck tree. */
            unsigned int getStuckTreeDrawsPerBatch() const;

            /** \brief The draws near each tree's roots when the first batch's search of a query ends without a
                solution, in [0, 10^6] (root_draws; 0 switches them off): states at a tenth, a twentieth and a fortieth
                of the space's maximum extent from a root, in turn, spread over the tree's roots, each kept only if the
                space's distance to it is at most sqrt(dimension) times its reach. The valid ones join the first
                batch as samples, so its search gets short edges out of a root that long edges cannot leave (a
                gripper inside a shelf); they are not uniform samples and a tree's growth does not count them. */
            void setRootDraws(unsigned int draws);
            /** \brief Get the draws near each tree's roots after a first batch without a solution. */
            unsigned int getRootDraws() const;

            /** \brief The random shortcuts tried on each new solution, in [0, 10^6] (solution_shortcuts; 0 switches
                them off). A shortened solution is published instead of the graph's when it costs less, and its cost
                bounds the informed set from then on: both trees' samples, pruning and queue. Each shortcut is
                checked by the motion validator and at four times the checking resolution (bitstar2::shortcutPath()).
                No shortcut starts once solve()'s termination condition holds; a solution whose shortcuts it cut short
                is shortened again when the next solve() starts. */
            void setSolutionShortcuts(unsigned int attempts);
            /** \brief Get the random shortcuts tried on each new solution. */
            unsigned int getSolutionShortcuts() const;

            /** \brief The most goal states taken before the first batch, in [1, 10^6] (max_initial_goal_states).
                solve() waits, within its termination condition, for the first; the others are taken if the goal
                has them ready. */
            void setMaxInitialGoalStates(unsigned int goalStates);
            /** \brief Get the most goal states taken before the first batch. */
            unsigned int getMaxInitialGoalStates() const;

            /** \brief The most goal states taken at each later batch, in [0, 10^6] (max_goal_states_per_batch): a
                goal region with many or infinitely many states is sampled over time. */
            void setMaxGoalStatesPerBatch(unsigned int goalStates);
            /** \brief Get the most goal states taken at each later batch. */
            unsigned int getMaxGoalStatesPerBatch() const;

            /** \brief Return the forward vertex closest to the goal when no exact solution is found
                (find_approximate_solutions). */
            void setFindApproximateSolutions(bool findApproximate);
            /** \brief Get whether approximate solutions are returned. */
            bool getFindApproximateSolutions() const;

            /** \brief Return from solve() after every improvement of the solution
                (stop_on_each_solution_improvement). */
            void setStopOnEachSolutionImprovement(bool stop);
            /** \brief Get whether solve() returns after each improvement. */
            bool getStopOnEachSolutionImprovement() const;

            /** \brief Number of iterations (processed edges and connection attempts) so far. */
            std::size_t numIterations() const;
            /** \brief Number of batches started so far. */
            std::size_t numBatches() const;

            /** \brief Attach a problem definition; the search of an earlier problem is forgotten. */
            void setProblemDefinition(const base::ProblemDefinitionPtr &pdef) override;

        private:
            /** \brief The direction of a tree (forward from the starts, reverse from the goals). */
            using Direction = bitstar2::Direction;

            /** \brief Declare every parameter with its setter, getter and range (BITstar2Parameters.cpp). */
            void declareParameters();

            /** \brief Add the progress properties, each reading an atomic. */
            void addProgressProperties();

            /** \name The steps of solve()
                @{ */

            /** \brief Set up if needed; false when there is no problem definition or set-up failed. */
            bool ensureSetup();

            /** \brief Whether the problem definition has a start state and a goal the planner can use. Returns
                UNKNOWN when it has, else the status that says what is missing. */
            base::PlannerStatus checkProblem() const;

            /** \brief Make the informed sampler for the current query. */
            void allocateSampler();

            /** \brief The start states and, for goals made of states, the goal states, as reals: what an informed
                sampler is made of, so a changed signature means a new sampler. */
            std::vector<double> querySignature() const;

            /** \brief Add new start states and, while the reverse tree has no root, the first goal states.
                Returns UNKNOWN when the planner can go on, else the status that says why it cannot. */
            base::PlannerStatus ensureStartAndGoalStates(const base::PlannerTerminationCondition &ptc);

            /** \brief Add up to \e maxNew goal states that are ready now, as reverse roots. */
            void addNewGoalStates(unsigned int maxNew);

            /** \brief Process the best queue entry, or start a new batch when no entry can improve the solution. */
            void iterate(const base::PlannerTerminationCondition &ptc);

            /** \brief End the batch: prune, add goal states and samples, grow stuck trees and queue the new
                batch's search. */
            void startNewBatch(const base::PlannerTerminationCondition &ptc);

            /** \brief Whether the solution improved by more than the prune threshold since the last prune. */
            bool improvedSinceLastPrune() const;

            /** \brief Draw this batch's samples from the informed set and add the valid ones to the graph. */
            void addSamples(const base::PlannerTerminationCondition &ptc);

            /** \brief When the first batch's search of a query has ended without a solution, add valid states drawn
                near each tree's roots as samples of that batch and expand the roots again (root_draws). */
            void addRootDraws(const base::PlannerTerminationCondition &ptc);

            /** \brief Queue the batch's search: expansions of new roots (of every vertex in a full search) and
                look-ups of the new samples (of every state in a full search). */
            void queueBatchSearch();

            /** \brief Before the first solution, grow each tree that gained no vertex in the last batch, which
                brought \e endedBatchSamples valid samples, by draws near its vertices. */
            void growStuckTrees(std::size_t endedBatchSamples, const base::PlannerTerminationCondition &ptc);

            /** \brief Draw states near vertices of the tree in \e direction (drawVertex()) and keep each valid one
                whose motion to its vertex is valid, as that vertex's child; adapt the draws' reach. */
            void growStuckTree(Direction direction, const base::PlannerTerminationCondition &ptc);

            /** \brief The vertex of the tree in \e direction to draw near: a random one, or, while no batch has
                brought a valid sample, the one nearest to a uniform state (drawn into \e target). */
            bitstar2::State *drawVertex(Direction direction, bitstar2::State &target);

            /** \brief Process a queued edge: lazily, heuristic first, then cost, then the collision check. */
            void processEdge(const bitstar2::QueueEntry &edge);

            /** \brief Try one long edge from \e state (just added to the tree in \e direction) to the other tree,
                to its nearest or a random vertex as the connection strategy draws. */
            void tryConnectTrees(bitstar2::State *state, Direction direction);

            /** \brief Publish what was found and say how solve() ended. */
            base::PlannerStatus reportStatus();

            /** @} */

            /** \name The graph and the trees
                @{ */

            /** \brief Forget the search: trees, graph, queue, edge cache, solutions and counters. */
            void resetSearch();

            /** \brief Add a copy of \e state to the graph, with its heuristics. */
            bitstar2::State *addState(const base::State *state);

            /** \brief Compute the admissible cost-to-come and cost-to-go heuristics of \e state. */
            void updateHeuristics(bitstar2::State *state) const;

            /** \brief Whether no solution can cost less than \e cost (to within rounding). */
            bool isOptimal(const base::Cost &cost);

            /** \brief Make \e state a root of the tree in \e direction, to be expanded at the next batch. */
            void addRoot(bitstar2::State *state, Direction direction);

            /** \brief Make \e parent the parent of \e child in the tree in \e direction; the costs below \e child
                and the solutions through them follow, and the descendants are queued for expansion again. */
            void connect(bitstar2::State *parent, bitstar2::State *child, Direction direction,
                         const base::Cost &edgeCost);

            /** \brief Keep \e forwardVertex as the approximate solution if it is the closest to the goal yet. */
            void updateApproximateSolution(bitstar2::State *forwardVertex);

            /** \brief The uninflated key g + h^ of the expansion of \e state in \e direction. */
            base::Cost expansionKey(bitstar2::State *state, Direction direction) const;

            /** \brief Queue the expansion of vertex \e state if it can still improve the solution. */
            void queueExpansion(bitstar2::State *state, Direction direction);

            /** \brief Queue the look-up of \e sample if it can still improve the solution. */
            void queueLookup(bitstar2::State *sample);

            /** \brief The key of an edge or look-up: costToCome + costToGo, inflated before the first solution. */
            base::Cost queueKey(const base::Cost &costToCome, const base::Cost &costToGo) const;

            /** \brief Decide whether keys are inflated before the first solution (the objective allows it). */
            void updateInflatable();

            /** \brief Queue the edges from vertex \e state to its neighbours. */
            void expand(bitstar2::State *state, Direction direction);

            /** \brief Queue the edge from \e parent to \e child in \e direction if it can still help. */
            void queueEdge(bitstar2::State *parent, bitstar2::State *child, Direction direction);

            /** \brief Remove the states that cannot improve the solution from the trees and the graph. */
            void prune();

            /** \brief The states (by id) that cannot be on a better solution; their number in \e numPrunable. */
            std::vector<bool> prunableStates(std::size_t &numPrunable) const;

            /** \brief Remove the prunable states, with their subtrees, from the trees. */
            void disconnectPrunableStates(const std::vector<bool> &prunable);

            /** \brief Forget the checked edges that touch a removed state (by id). */
            void forgetCheckedEdges(const std::vector<bool> &removed);

            /** \brief The tree in \e direction. */
            bitstar2::Tree &tree(Direction direction)
            {
                return trees_[bitstar2::index(direction)];
            }

            /** \brief The tree in \e direction. */
            const bitstar2::Tree &tree(Direction direction) const
            {
                return trees_[bitstar2::index(direction)];
            }

            /** @} */

            /** \name Edges, always validated and costed in the start-to-goal direction
                @{ */

            /** \brief The admissible heuristic of the cost of the edge. */
            base::Cost edgeCostHeuristic(bitstar2::State *parent, bitstar2::State *child, Direction direction) const;

            /** \brief The cost of the edge. */
            base::Cost edgeCost(bitstar2::State *parent, bitstar2::State *child, Direction direction) const;

            /** \brief Whether the edge is collision-free, checked at most once per edge (cached). */
            bool isEdgeValid(bitstar2::State *parent, bitstar2::State *child, Direction direction);

            /** \brief Whether cost \e a is better than cost \e b under the objective. */
            bool better(const base::Cost &a, const base::Cost &b) const
            {
                return opt_->isCostBetterThan(a, b);
            }

            /** @} */

            /** \name Solutions: a state in both trees is a solution of cost g_F + g_R
                @{ */

            /** \brief Take the best of the current solution and the meeting states whose cost changed. */
            void updateBestSolution();

            /** \brief Publish the best solution and then, when solution_shortcuts allows, its shortened path (the
                first solution's as its shortening goes). */
            void publishSolution();

            /** \brief Put \e path, of cost \e cost, into the problem definition and tell the callback, if it is
                better than the last one published. */
            void publishPath(const std::shared_ptr<PathGeometric> &path, const base::Cost &cost);

            /** \brief The states of the solution through \e meeting, start to goal. */
            std::vector<const base::State *> solutionStates(bitstar2::State *meeting) const;

            /** \brief Put the path to the forward vertex closest to the goal into the problem definition. */
            void publishApproximateSolution();

            /** @} */

            /** \brief The multiplier of the RGG radius or k (rewire_factor). */
            double rewireFactor_{1.1};

            /** \brief Samples per batch once the batches have grown (samples_per_batch). */
            unsigned int samplesPerBatch_{100u};

            /** \brief Whether to prune at new batches (use_graph_pruning). */
            bool usePruning_{true};

            /** \brief The fractional cost change that triggers a prune (prune_threshold_as_fractional_cost_change). */
            double pruneFraction_{0.05};

            /** \brief Whether rewirings wait for the first solution (delay_rewiring_to_first_solution). */
            bool delayRewiring_{true};

            /** \brief Draws per batch near a stuck tree (stuck_tree_draws_per_batch). */
            unsigned int stuckTreeDraws_{100u};

            /** \brief Draws near each tree's roots after a first batch without a solution (root_draws). */
            unsigned int rootDraws_{10u};

            /** \brief Whether the first batch's search has yet to end: the draws near the roots come then, unless
                it found a solution (addRootDraws()). */
            bool rootDrawsDue_{false};

            /** \brief Random shortcuts tried on each new solution (solution_shortcuts). */
            unsigned int solutionShortcuts_{100u};

            /** \brief The heuristic's factor in the keys before the first solution (initial_inflation_factor). */
            double inflationFactor_{5.0};

            /** \brief Whether the objective allows inflated keys (see updateInflatable()). */
            bool inflatable_{false};

            /** \brief The most goal states taken before the first batch (max_initial_goal_states). */
            unsigned int maxInitialGoalStates_{10u};

            /** \brief The most goal states taken at each later batch (max_goal_states_per_batch). */
            unsigned int maxGoalStatesPerBatch_{5u};

            /** \brief Whether to return approximate solutions (find_approximate_solutions). */
            bool findApproximate_{false};

            /** \brief Whether solve() returns after each improvement (stop_on_each_solution_improvement). */
            bool stopOnImprovement_{false};

            /** \brief Where connection attempts go (connection_strategy, nearest_connection_probability). */
            bitstar2::ConnectionStrategy strategy_;

            /** \brief The optimization objective of the problem. */
            base::OptimizationObjectivePtr opt_;

            /** \brief The sampler of the informed set. */
            base::InformedSamplerPtr sampler_;

            /** \brief The sampler of draws near the vertices of a stuck tree (growStuckTree()). */
            base::StateSamplerPtr nearSampler_;

            /** \brief The goal the sampler was made for. Informed samplers keep the start and goal states they were
                made with: clear() keeps the sampler, solve() makes a new one when the query changed. */
            const base::Goal *samplerGoal_{nullptr};

            /** \brief The querySignature() the sampler was made for. */
            std::vector<double> samplerQuery_;

            /** \brief The planner's random numbers (connection targets, stuck-tree vertices). */
            RNG rng_;

            /** \brief Every state, with the nearest-neighbour structure and connection limits of the batch. */
            bitstar2::RandomGeometricGraph graph_;

            /** \brief The forward and the reverse tree, indexed by bitstar2::index(Direction). */
            bitstar2::Tree trees_[2]{bitstar2::Tree(Direction::FORWARD), bitstar2::Tree(Direction::REVERSE)};

            /** \brief Meeting states whose cost changed since the last updateBestSolution(). */
            std::vector<bitstar2::State *> changedMeetings_;

            /** \brief Roots added since the last batch started, to be expanded when the next one starts. */
            std::vector<std::pair<bitstar2::State *, Direction>> pendingRoots_;

            /** \brief The index in the graph's states from which the current batch's look-ups are queued. */
            std::size_t lookupFrom_{0u};

            /** \brief The valid uniform samples of the latest batch (addSamples()). */
            std::size_t batchSamples_{0u};

            /** \brief The termination condition of the solve() under way (nullptr outside one). */
            const base::PlannerTerminationCondition *solveTermination_{nullptr};

            /** \brief Whether the termination condition cut the best solution's shortcuts short. */
            bool shortcutsPending_{false};

            /** \brief The valid uniform samples of all batches so far. */
            std::size_t uniformSamples_{0u};

            /** \brief What the draws near a stuck tree have learnt (growStuckTree()). */
            struct StuckDraws
            {
                /** \brief The reach of the draws near the tree's vertices (0 until the tree is first stuck). */
                double reach{0.0};
                /** \brief Whether a round has measured the tree's surroundings yet. */
                bool measured{false};
                /** \brief Whether the last round kept more than half of its draws. */
                bool open{false};
                /** \brief The first batch at which an open tree draws again. */
                std::size_t nextProbe{0u};
            };

            /** \brief The draws near each tree. */
            StuckDraws stuckDraws_[2];

            /** \brief Chooses the vertices the draws start from, apart from the planner's other random choices. */
            RNG drawRng_;

            /** \brief The search queue of both trees. */
            bitstar2::SearchQueue queue_;

            /** \brief Every checked edge and whether it is valid, keyed by the ids of its states. */
            bitstar2::EdgeCache checkedEdges_;

            /** \brief Whether the space's interpolation is symmetric (one cache entry per unordered pair). */
            bool symmetricMotions_{true};

            /** \brief The cost of the best solution known: the graph's best, or its shortened path when that costs
                less (publishSolution()). It bounds the informed set: the samples, pruning and new goal states. */
            base::Cost bestCost_{std::numeric_limits<double>::infinity()};

            /** \brief The cost of the graph's own best solution (the trees'). It bounds the search: the queue, the
                sample look-ups and the connection attempts, so that a graph solution that costs more than the
                shortened path, but may shorten below it, is still found. */
            base::Cost graphCost_{std::numeric_limits<double>::infinity()};

            /** \brief The best cost at the last prune. */
            base::Cost prunedCost_{std::numeric_limits<double>::infinity()};

            /** \brief The cost of the last published solution. */
            base::Cost publishedCost_{std::numeric_limits<double>::infinity()};

            /** \brief The last published path (re-published when the user empties the problem's solutions). */
            std::shared_ptr<PathGeometric> publishedPath_;

            /** \brief A lower bound on the cost of every solution (see isOptimal()). */
            base::Cost lowerBound_{std::numeric_limits<double>::infinity()};

            /** \brief Whether lowerBound_ must be recomputed (the roots changed). */
            bool lowerBoundStale_{true};

            /** \brief Whether lowerBound_ was computed when the goal had no more states to give. */
            bool lowerBoundAllGoals_{false};

            /** \brief The meeting state of the best solution (nullptr without one). */
            bitstar2::State *bestMeeting_{nullptr};

            /** \brief Whether the next batch is a full search because rewirings waited for the first solution. */
            bool rewiringPending_{false};

            /** \brief The batch from which the next full search runs (every vertex expanded, every state looked
                up). */
            std::size_t nextFullSearch_{0u};

            /** \brief Whether changedMeetings_ may hold a better solution. */
            bool solutionsDirty_{false};

            /** \brief Whether the current solve() found a better solution. */
            bool newSolution_{false};

            /** \brief The forward vertex closest to the goal (for approximate solutions). */
            bitstar2::State *approximateState_{nullptr};

            /** \brief The goal distance of approximateState_. */
            double approximateDistance_{std::numeric_limits<double>::infinity()};

            /** \brief The best cost, for the progress properties (read from other threads while solve() runs). */
            std::atomic<double> bestCostValue_{std::numeric_limits<double>::infinity()};

            /** \brief Iterations so far (progress). */
            std::atomic<std::size_t> iterations_{0u};

            /** \brief Batches so far (progress). */
            std::atomic<std::size_t> batches_{0u};

            /** \brief State collision checks so far (progress). */
            std::atomic<std::size_t> stateChecks_{0u};

            /** \brief Edge collision checks so far (progress). */
            std::atomic<std::size_t> edgeChecks_{0u};

            /** \brief Connection attempts so far (progress). */
            std::atomic<std::size_t> connectionAttempts_{0u};

            /** \brief Connection attempts that improved the solution (progress). */
            std::atomic<std::size_t> connectionSuccesses_{0u};
        };
    } // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_BITSTAR2_
