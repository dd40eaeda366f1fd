#pragma once
// CPU threads of the networks (LDTrack, the re-ID CNN). LibTorch's own pool and the BLAS it calls
// (Debian's LibTorch uses OpenBLAS through libblas.so.3) keep separate thread counts; OpenBLAS
// starts one pthread per core whose idle workers spin in sched_yield between calls. With
// at::set_num_threads(1) alone, training here spent half its CPU time in that spin (measured
// with strace -c: 177k sched_yield calls in 8 s) and ran 0.27 s/step instead of 0.14 s/step.

namespace ldt::tracker {

/// Threads from the LDTRACK_THREADS environment variable when it holds a positive integer,
/// else `fallback` (0 = every core).
int ComputeThreadsFromEnv(int fallback = 0);

/// Sets LibTorch's intra-op threads and OpenBLAS's threads (when OpenBLAS is the loaded BLAS) to
/// `threads`; 0 = every core. Returns the count set (>= 1).
int SetComputeThreads(int threads);

}  // namespace ldt::tracker
