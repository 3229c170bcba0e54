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

#ifndef ARCNAV_EKF_ESTIMATOR_
#define ARCNAV_EKF_ESTIMATOR_

#include "arcnav/ekf/Ekf.h"

#include <cstddef>
#include <cstdint>
#include <deque>

namespace arcnav
{
    namespace ekf
    {
        /** \brief Filter settings that do not depend on sensors (a subset of EkfConfig). */
        struct FilterParams
        {
            /** \brief robot_localization's two_d_mode. */
            bool twoDMode = false;
            /** \brief robot_localization's smooth_lagged_data: re-filter from a late measurement's time. */
            bool smoothLaggedData = false;
            /** \brief robot_localization's history_length [s]: how far back a late measurement may be. */
            double historyLength = 0.0;
            /** \brief initial_state. */
            StateVector initialState = StateVector::Zero();
            /** \brief initial_estimate_covariance. */
            StateMatrix initialEstimateCovariance = StateMatrix::Identity() * 1e-9;
            /** \brief process_noise_covariance (per second). */
            StateMatrix processNoiseCovariance = defaultProcessNoiseCovariance();
        };

        /** \brief What happened to a measurement handed to Estimator::addMeasurement. */
        enum class MeasurementStatus
        {
            Fused,      ///< in order and accepted by the gate
            Rejected,   ///< in order, rejected by the Mahalanobis gate
            Refiltered, ///< late; the filter went back to its time and re-processed everything after it
            DroppedLate ///< late and older than history_length (or smoothing is off): ignored
        };

        /** \brief Counters over the life of an Estimator. */
        struct EstimatorStatistics
        {
            std::size_t fused = 0;       ///< accepted corrections (re-filtered ones counted again)
            std::size_t rejected = 0;    ///< gated corrections (re-filtered ones counted again)
            std::size_t refiltered = 0;  ///< late measurements handled by re-filtering
            std::size_t droppedLate = 0; ///< late measurements ignored
        };

        /** \brief The time-keeping around the Ekf, like robot_localization's RosFilter: initialises on the first
            measurement, predicts to each measurement's time, and handles late (out-of-order) measurements by
            restoring the filter state saved before the measurement's time and re-processing the measurements after
            it, within history_length seconds. */
        class Estimator
        {
        public:
            /** \brief An estimator that has seen no measurement yet. */
            explicit Estimator(const FilterParams &params = FilterParams());

            /** \brief Processes one measurement; late ones are re-filtered or dropped (see MeasurementStatus). */
            MeasurementStatus addMeasurement(const Measurement &measurement);

            /** \brief True once a measurement has been processed. */
            bool initialized() const
            {
                return initialized_;
            }
            /** \brief Time of the filter state [s] (the latest processed measurement). */
            double time() const
            {
                return time_;
            }
            /** \brief The state at time(). */
            const StateVector &state() const
            {
                return filter_.state();
            }
            /** \brief The covariance at time(). */
            const StateMatrix &covariance() const
            {
                return filter_.covariance();
            }
            /** \brief The state predicted to \a t (no prediction when t <= time()); the filter is not changed. */
            StateVector predictedState(double t) const;
            /** \brief The underlying filter. */
            const Ekf &filter() const
            {
                return filter_;
            }
            /** \brief Counters. */
            const EstimatorStatistics &statistics() const
            {
                return statistics_;
            }
            /** \brief Number of measurements kept for re-filtering. */
            std::size_t historySize() const
            {
                return history_.size();
            }

        private:
            struct HistoryEntry
            {
                Measurement measurement;
                Ekf filterAfter;
                double timeAfter;
            };

            bool process(const Measurement &measurement);
            void pruneHistory();

            FilterParams params_;
            Ekf filter_;
            bool initialized_ = false;
            double time_ = 0.0;
            std::uint64_t nextSequence_ = 0;
            std::deque<HistoryEntry> history_;
            EstimatorStatistics statistics_;
        };
    } // namespace ekf
} // namespace arcnav

#endif
