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

#include "arcnav/ekf/Estimator.h"

#include <algorithm>
#include <vector>

namespace arcnav
{
    namespace ekf
    {
        namespace
        {
            bool before(const Measurement &a, const Measurement &b)
            {
                return a.time < b.time || (a.time == b.time && a.sequence < b.sequence);
            }
        } // namespace

        Estimator::Estimator(const FilterParams &params) : params_(params)
        {
            filter_.setTwoDMode(params_.twoDMode);
            filter_.setProcessNoiseCovariance(params_.processNoiseCovariance);
            filter_.setState(params_.initialState);
            filter_.setCovariance(params_.initialEstimateCovariance);
        }

        MeasurementStatus Estimator::addMeasurement(const Measurement &input)
        {
            Measurement measurement = input;
            measurement.sequence = nextSequence_++;

            if (!initialized_ || measurement.time >= time_)
                return process(measurement) ? MeasurementStatus::Fused : MeasurementStatus::Rejected;

            // A late measurement: go back to the last state saved at or before its time, then re-process it and
            // everything that came after it, in time order.
            const bool tooOld = measurement.time < time_ - params_.historyLength;
            if (!params_.smoothLaggedData || tooOld || history_.empty() ||
                history_.front().measurement.time > measurement.time)
            {
                ++statistics_.droppedLate;
                return MeasurementStatus::DroppedLate;
            }

            std::vector<Measurement> replay{measurement};
            while (!history_.empty() && before(measurement, history_.back().measurement))
            {
                replay.push_back(history_.back().measurement);
                history_.pop_back();
            }
            // history_ is not empty here: its front is at or before the late measurement.
            filter_ = history_.back().filterAfter;
            time_ = history_.back().timeAfter;
            std::sort(replay.begin(), replay.end(), before);
            for (const Measurement &m : replay)
                process(m);
            ++statistics_.refiltered;
            return MeasurementStatus::Refiltered;
        }

        bool Estimator::process(const Measurement &measurement)
        {
            if (!initialized_)
            {
                initialized_ = true;
                time_ = measurement.time;
            }
            else
            {
                filter_.predict(measurement.time - time_);
                time_ = std::max(time_, measurement.time);
            }
            const bool accepted = filter_.correct(measurement).accepted;
            if (accepted)
                ++statistics_.fused;
            else
                ++statistics_.rejected;

            if (params_.smoothLaggedData)
            {
                history_.push_back(HistoryEntry{measurement, filter_, time_});
                pruneHistory();
            }
            return accepted;
        }

        void Estimator::pruneHistory()
        {
            // Keep the newest entry older than the window too: it is the state a late measurement restarts from.
            const double oldest = time_ - params_.historyLength;
            while (history_.size() >= 2 && history_[1].measurement.time < oldest)
                history_.pop_front();
        }

        StateVector Estimator::predictedState(double t) const
        {
            if (!initialized_ || t <= time_)
                return filter_.state();
            Ekf copy = filter_;
            copy.predict(t - time_);
            return copy.state();
        }
    } // namespace ekf
} // namespace arcnav
