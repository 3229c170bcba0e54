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

#include "arcnav/ekf/GyroBias.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace arcnav
{
    namespace ekf
    {
        GyroBiasEstimator::GyroBiasEstimator(const Params &params) : params_(params)
        {
            if (!(params.settleTime >= 0.0) || !(params.minimumWindow >= 0.0) || !(params.motionRate > 0.0) ||
                !(params.initialStddev > 0.0) || !(params.randomWalk >= 0.0) || !(params.minimumNoise > 0.0))
                throw std::invalid_argument("GyroBiasEstimator: settleTime, minimumWindow and randomWalk must be >= 0, "
                                            "motionRate, initialStddev and minimumNoise > 0");
            variance_ = Eigen::Vector3d::Constant(params.initialStddev * params.initialStddev);
        }

        void GyroBiasEstimator::setStill(bool still, double t, bool settled)
        {
            if (still == still_)
                return;
            closeWindow();
            still_ = still;
            stillSince_ = settled ? t : t + params_.settleTime;
        }

        ImuSample GyroBiasEstimator::correct(const ImuSample &sample)
        {
            if (still_ && sample.t >= stillSince_ && std::isfinite(sample.t) && sample.w_imu.allFinite())
            {
                if ((sample.w_imu - bias_).cwiseAbs().maxCoeff() > params_.motionRate)
                    disturbed_ = true;
                if (count_ == 0)
                    first_ = sample.t;
                last_ = sample.t;
                ++count_;
                sum_ += sample.w_imu;
                sumSquares_ += sample.w_imu.cwiseProduct(sample.w_imu);
            }
            ImuSample out = sample;
            out.w_imu -= bias_;
            return out;
        }

        Eigen::Vector3d GyroBiasEstimator::stddev(double t) const
        {
            const double grown = params_.randomWalk * params_.randomWalk * std::max(0.0, t - varianceTime_);
            return (variance_.array() + grown).sqrt();
        }

        void GyroBiasEstimator::closeWindow()
        {
            const std::size_t n = count_;
            const bool disturbed = disturbed_;
            const Eigen::Vector3d sum = sum_, sumSquares = sumSquares_;
            const double duration = last_ - first_;
            count_ = 0;
            sum_.setZero();
            sumSquares_.setZero();
            disturbed_ = false;
            if (n == 0)
                return;
            if (disturbed || n < 2 || duration < params_.minimumWindow)
            {
                ++discarded_;
                return;
            }
            const Eigen::Vector3d mean = sum / double(n);
            const double floor = params_.minimumNoise * params_.minimumNoise;
            for (int i = 0; i < 3; ++i)
            {
                const double sampleVariance = std::max(floor, (sumSquares(i) - n * mean(i) * mean(i)) / double(n - 1));
                const double measured = sampleVariance / double(n);
                const double prior = std::pow(stddev(last_)(i), 2);
                const double gain = prior / (prior + measured);
                bias_(i) += gain * (mean(i) - bias_(i));
                variance_(i) = (1.0 - gain) * prior;
            }
            varianceTime_ = last_;
            ++used_;
        }
    } // namespace ekf
} // namespace arcnav
