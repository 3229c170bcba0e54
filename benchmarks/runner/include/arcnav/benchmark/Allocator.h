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

// The allocator set-up of the benchmark programs (arcnav_benchmark, bitstar2_speed). Header only.
#ifndef ARCNAV_BENCHMARK_ALLOCATOR_
#define ARCNAV_BENCHMARK_ALLOCATOR_

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace arcnav
{
    namespace benchmark
    {
        /** \brief Call first in main(). glibc keeps small freed blocks in "fast bins" and merges them only at the next
            large allocation. A planner's clear() frees its whole graph (often 10^5-10^6 small blocks, in the arena of
            the thread the Benchmark ran it in), so the next run's thread, reusing that arena, paid for merging them
            inside its timed solve(): measured 15-55 ms on the first solution of runs that followed a 1 s run, against
            0.2-0.7 ms with fast bins off. Off, freed blocks merge when freed (in clear(), outside the timed part), for
            every planner alike. */
        inline void setUpAllocator()
        {
#ifdef __GLIBC__
            mallopt(M_MXFAST, 0);
#endif
        }
    } // namespace benchmark
} // namespace arcnav

#endif // ARCNAV_BENCHMARK_ALLOCATOR_
