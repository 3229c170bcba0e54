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

// Microseconds per EKF predict and update. Run:
//   build/benchmarks/ekf/arcnav_ekf_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "arcnav/ekf/Ekf.h"
#include "arcnav/ekf/Estimator.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

using namespace arcnav::ekf;

namespace
{
    Ekf movingFilter(bool twoD)
    {
        Ekf ekf;
        ekf.setTwoDMode(twoD);
        StateVector x = StateVector::Zero();
        x(VX) = 0.5;
        x(VYAW) = 0.2;
        x(ROLL) = twoD ? 0.0 : 0.05;
        x(PITCH) = twoD ? 0.0 : -0.03;
        ekf.setState(x);
        ekf.setCovariance(StateMatrix::Identity() * 0.01);
        return ekf;
    }

    Measurement measurement(std::initializer_list<int> indices, double value)
    {
        Measurement m;
        m.covariance = StateMatrix::Identity() * 0.01;
        for (int i : indices)
        {
            m.mask[i] = true;
            m.z(i) = value;
        }
        m.rejectionThreshold = 1e6;
        return m;
    }

    void BM_Predict(benchmark::State &state)
    {
        Ekf ekf = movingFilter(state.range(0) != 0);
        for (auto _ : state)
        {
            ekf.predict(0.005);
            benchmark::DoNotOptimize(ekf.covariance().data());
        }
    }

    void runCorrect(benchmark::State &state, const Measurement &m)
    {
        Ekf ekf = movingFilter(false);
        const Ekf start = ekf;
        std::size_t n = 0;
        for (auto _ : state)
        {
            // Keep the filter from collapsing to zero covariance over millions of updates.
            if (++n % 1000 == 0)
                ekf = start;
            const CorrectionResult r = ekf.correct(m);
            benchmark::DoNotOptimize(r);
        }
    }

    void BM_UpdateOdometryTwist(benchmark::State &state)
    {
        runCorrect(state, measurement({VX, VY, VYAW}, 0.5));
    }

    void BM_UpdateImuGyro(benchmark::State &state)
    {
        runCorrect(state, measurement({VROLL, VPITCH, VYAW}, 0.2));
    }

    void BM_UpdateImuFull(benchmark::State &state)
    {
        runCorrect(state, measurement({ROLL, PITCH, YAW, VROLL, VPITCH, VYAW, AX, AY, AZ}, 0.1));
    }

    void BM_UpdateAllFifteen(benchmark::State &state)
    {
        runCorrect(state, measurement({X, Y, Z, ROLL, PITCH, YAW, VX, VY, VZ, VROLL, VPITCH, VYAW, AX, AY, AZ}, 0.1));
    }

    /** A predict + update through the Estimator, in order, as at run time (history kept). */
    void BM_EstimatorInOrderStep(benchmark::State &state)
    {
        FilterParams params;
        params.twoDMode = true;
        params.smoothLaggedData = true;
        params.historyLength = 1.0;
        Estimator estimator(params);
        Measurement m = measurement({VX, VY, VYAW}, 0.5);
        double t = 0.0;
        for (auto _ : state)
        {
            m.time = (t += 0.005);
            benchmark::DoNotOptimize(estimator.addMeasurement(m));
        }
    }

    /** A measurement 0.1 s late at 250 measurements/s: re-filters about 25 measurements. */
    void BM_EstimatorLateMeasurement(benchmark::State &state)
    {
        FilterParams params;
        params.twoDMode = true;
        params.smoothLaggedData = true;
        params.historyLength = 1.0;
        Estimator estimator(params);
        Measurement m = measurement({VX, VY, VYAW}, 0.5);
        double t = 0.0;
        for (int i = 0; i < 400; ++i)
        {
            m.time = (t += 0.004);
            estimator.addMeasurement(m);
        }
        for (auto _ : state)
        {
            m.time = (t += 0.004);
            estimator.addMeasurement(m);
            Measurement late = m;
            late.time = t - 0.1;
            benchmark::DoNotOptimize(estimator.addMeasurement(late));
        }
    }
} // namespace

BENCHMARK(BM_Predict)->Arg(0)->Arg(1)->ArgName("two_d")->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdateOdometryTwist)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdateImuGyro)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdateImuFull)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_UpdateAllFifteen)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EstimatorInOrderStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EstimatorLateMeasurement)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
