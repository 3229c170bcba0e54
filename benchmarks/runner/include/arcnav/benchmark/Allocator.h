// The allocator set-up of the benchmark programs (arcnav_benchmark, bitstar2_speed). Header only.
#ifndef ARCNAV_BENCHMARK_ALLOCATOR_H
#define ARCNAV_BENCHMARK_ALLOCATOR_H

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

#endif // ARCNAV_BENCHMARK_ALLOCATOR_H
