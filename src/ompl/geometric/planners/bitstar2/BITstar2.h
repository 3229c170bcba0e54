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
#include <unordered_map>
#include <utility>
#include <vector>

#include "ompl/base/Planner.h"
#include "ompl/base/samplers/InformedStateSampler.h"
#include "ompl/datastructures/NearestNeighbors.h"
#include "ompl/util/RandomNumbers.h"

#include "ompl/geometric/planners/bitstar2/datastructures/ConnectionStrategy.h"
#include "ompl/geometric/planners/bitstar2/datastructures/Direction.h"
#include "ompl/geometric/planners/bitstar2/datastructures/SearchQueue.h"
#include "ompl/geometric/planners/bitstar2/datastructures/State.h"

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

            /** \brief Set the rewiring factor (the multiplier of the RGG radius or k). */
            void setRewireFactor(double rewireFactor);
            /** \brief Get the rewiring factor. */
            double getRewireFactor() const;

            /** \brief Set the number of samples per batch. */
            void setSamplesPerBatch(unsigned int samples);
            /** \brief Get the number of samples per batch. */
            unsigned int getSamplesPerBatch() const;

            /** \brief Use a k-nearest (true) or r-disc (false) random geometric graph. */
            void setUseKNearest(bool useKNearest);
            /** \brief Get whether the graph is k-nearest. */
            bool getUseKNearest() const;

            /** \brief Prune samples and vertices that cannot improve the solution at each new batch. */
            void setUseGraphPruning(bool prune);
            /** \brief Get whether graph pruning is enabled. */
            bool getUseGraphPruning() const;

            /** \brief Prune only when the solution improved by at least this fraction since the last prune. */
            void setPruneThresholdFraction(double fractionalChange);
            /** \brief Get the fractional cost change that triggers pruning. */
            double getPruneThresholdFraction() const;

            /** \brief Set the connection strategy: "nearest", "random", "mixed" or "adaptive". Throws
                ompl::Exception on any other name. */
            void setConnectionStrategy(const std::string &strategy);
            /** \brief Get the connection strategy's name. */
            std::string getConnectionStrategy() const;

            /** \brief Set P, the probability of connecting to the nearest (not a random) vertex in "mixed"
                mode, and the initial P in "adaptive" mode. */
            void setNearestConnectionProbability(double probability);
            /** \brief Get P. */
            double getNearestConnectionProbability() const;

            /** \brief Before the first solution, only queue edges that add states to a tree; the rewirings are
                queued once, at the first batch after the first solution. */
            void setDelayRewiringUntilInitialSolution(bool delay);
            /** \brief Get whether rewiring is delayed until the first solution. */
            bool getDelayRewiringUntilInitialSolution() const;

            /** \brief Set the factor on the cost-to-go heuristic in the queue's keys before the first solution
                (ABIT*'s inflation; 1 gives BIT*'s order). From the first solution on, keys are admissible. Used
                with objectives whose costs add up from zero and are minimised. Throws below 1. */
            void setInitialInflationFactor(double factor);
            /** \brief Get the inflation factor used before the first solution. */
            double getInitialInflationFactor() const;

            /** \brief Before the first solution, the draws per batch near a tree that did not grow in the last batch
                (a tree in a cavity): each draw is a state near a random vertex of that tree, kept as that vertex's
                child when the motion between them is valid. 0 switches this off. */
            void setStuckTreeDrawsPerBatch(unsigned int draws);
            /** \brief Get the draws per batch near a stuck tree. */
            unsigned int getStuckTreeDrawsPerBatch() const;

            /** \brief Return the forward vertex closest to the goal when no exact solution is found. */
            void setFindApproximateSolutions(bool findApproximate);
            /** \brief Get whether approximate solutions are returned. */
            bool getFindApproximateSolutions() const;

            /** \brief Return from solve() after every improvement of the solution. */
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
            using Direction = bitstar2::Direction;

            // The steps of solve().
            bool ensureSetup();
            void allocateSampler();
            std::vector<double> querySignature() const;
            base::PlannerStatus ensureStartAndGoalStates(const base::PlannerTerminationCondition &ptc);
            void addNewGoalStates(unsigned int maxNew);
            void iterate(const base::PlannerTerminationCondition &ptc);
            void startNewBatch(const base::PlannerTerminationCondition &ptc);
            void growStuckTrees(const base::PlannerTerminationCondition &ptc);
            void processEdge(const bitstar2::QueueEntry &edge);
            void tryConnectTrees(bitstar2::State *state, Direction direction);
            base::PlannerStatus reportStatus();

            // The graph.
            void resetSearch();
            bitstar2::State *addState(const base::State *state);
            void updateHeuristics(bitstar2::State *state) const;
            bool isOptimal(const base::Cost &cost);
            void addRoot(bitstar2::State *state, Direction direction);
            void connect(bitstar2::State *parent, bitstar2::State *child, Direction direction,
                         const base::Cost &edgeCost);
            void updateDescendantCosts(bitstar2::State *state, Direction direction);
            void updateApproximateSolution(bitstar2::State *forwardVertex);
            base::Cost expansionKey(bitstar2::State *state, Direction direction) const;
            void queueExpansion(bitstar2::State *state, Direction direction);
            base::Cost queueKey(const base::Cost &costToCome, const base::Cost &costToGo) const;
            void updateInflatable();
            void expand(bitstar2::State *state, Direction direction);
            void queueEdge(bitstar2::State *parent, bitstar2::State *child, Direction direction);
            const std::vector<bitstar2::State *> &neighbours(bitstar2::State *state);
            void removeFromTree(bitstar2::State *state, Direction direction, std::vector<bitstar2::State *> &removed);
            void prune();
            void updateRadius();

            // Edges, always validated and costed in the start-to-goal direction.
            base::Cost edgeCostHeuristic(bitstar2::State *parent, bitstar2::State *child, Direction direction) const;
            base::Cost edgeCost(bitstar2::State *parent, bitstar2::State *child, Direction direction) const;
            bool isEdgeValid(bitstar2::State *parent, bitstar2::State *child, Direction direction);
            bool better(const base::Cost &a, const base::Cost &b) const
            {
                return opt_->isCostBetterThan(a, b);
            }

            // Solutions: a state in both trees is a solution of cost g_F + g_R.
            void updateBestSolution();
            void publishSolution();
            std::vector<const base::State *> solutionStates(bitstar2::State *meeting) const;
            void publishApproximateSolution();

            // Settings.
            double rewireFactor_{1.1};
            unsigned int samplesPerBatch_{100u};
            bool useKNearest_{true};
            bool usePruning_{true};
            double pruneFraction_{0.05};
            bool delayRewiring_{true};
            unsigned int stuckTreeDraws_{100u};
            double inflationFactor_{5.0};
            bool inflatable_{false};
            bool findApproximate_{false};
            bool stopOnImprovement_{false};
            bitstar2::ConnectionStrategy strategy_;

            // Problem.
            base::OptimizationObjectivePtr opt_;
            base::InformedSamplerPtr sampler_;
            // Draws near the vertices of a stuck tree (growStuckTrees()).
            base::StateSamplerPtr nearSampler_;
            // The query the sampler was made for (informed samplers keep the start and goal states they were made
            // with): clear() keeps the sampler, solve() makes a new one when the query changed.
            const base::Goal *samplerGoal_{nullptr};
            std::vector<double> samplerQuery_;
            RNG rng_;

            // Graph: every sample is one State that may be a vertex of either tree, of both, or of neither.
            std::vector<std::unique_ptr<bitstar2::State>> states_;
            std::unique_ptr<NearestNeighbors<bitstar2::State *>> samplesNN_;
            std::unique_ptr<NearestNeighbors<bitstar2::State *>> treeNN_[2];
            std::vector<bitstar2::State *> treeVertices_[2];
            std::vector<bitstar2::State *> roots_[2];
            std::vector<bitstar2::State *> changedMeetings_;
            std::vector<std::pair<bitstar2::State *, Direction>> pendingRoots_;
            // Vertices each tree gained since the start of the current batch.
            std::size_t grown_[2]{0u, 0u};
            // The reach of the draws near each tree's vertices (0 until a tree is first stuck).
            double stuckReach_[2]{0.0, 0.0};
            std::size_t nextId_{0u};
            double radius_{0.0};
            unsigned int k_{0u};

            // Search.
            bitstar2::SearchQueue queue_;
            std::unordered_map<std::uint64_t, bool> checkedEdges_;
            bool symmetricMotions_{true};
            base::Cost bestCost_{std::numeric_limits<double>::infinity()};
            base::Cost prunedCost_{std::numeric_limits<double>::infinity()};
            base::Cost publishedCost_{std::numeric_limits<double>::infinity()};
            base::Cost lowerBound_{std::numeric_limits<double>::infinity()}; // see isOptimal()
            bool lowerBoundStale_{true}, lowerBoundAllGoals_{false};
            bitstar2::State *bestMeeting_{nullptr};
            bool rewiringPending_{false};
            // The batch from which the next full search runs (every vertex expanded, every state looked up).
            std::size_t nextFullSearch_{0u};
            bool solutionsDirty_{false};
            bool newSolution_{false};
            bitstar2::State *approximateState_{nullptr};
            double approximateDistance_{std::numeric_limits<double>::infinity()};

            // Progress, read from the benchmark's thread while solve() runs.
            std::atomic<double> bestCostValue_{std::numeric_limits<double>::infinity()};
            std::atomic<std::size_t> iterations_{0u};
            std::atomic<std::size_t> batches_{0u};
            std::atomic<std::size_t> numVertices_[2];
            std::atomic<std::size_t> stateChecks_{0u};
            std::atomic<std::size_t> edgeChecks_{0u};
            std::atomic<std::size_t> connectionAttempts_{0u};
            std::atomic<std::size_t> connectionSuccesses_{0u};
        };
    } // namespace geometric
} // namespace ompl

#endif // OMPL_GEOMETRIC_PLANNERS_BITSTAR2_BITSTAR2_
