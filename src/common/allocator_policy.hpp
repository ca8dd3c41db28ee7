// How the process's allocator treats the solver's large, short-lived blocks.
//
// A sliding sweep allocates and frees tens of megabytes per position (each band connectivity's
// symbolic analysis and factorisation, the Jacobian, the CG vectors). glibc's defaults hand
// blocks above a dynamic threshold to fresh mmaps and return the heap's free top to the
// system, so the next position's blocks arrive as new pages, each zeroed by the kernel on its
// first touch (in this virtual machine a costly trap: perf shows it). Kept in the heap
// instead, bench_gear_sweep on the prototype cell (draft, one thread) measured: symbolic
// analysis 64 -> 47 ms and factorisation 101 -> 82 ms per input position, 3.2 -> 3.6
// positions/s; the fast stage 1.47 -> 1.60 positions/s. The cost is memory: the heap keeps
// its high-water mark (a few hundred MB on the largest gear cells).
// Call once at the start of main (zgear, the benchmarks).
#pragma once
#include <malloc.h>

namespace zg {

inline void keep_freed_memory_in_the_heap() {
  mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);   // glibc's upper bound on 64-bit
  mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
  mallopt(M_TOP_PAD, 64 * 1024 * 1024);
}

}  // namespace zg
