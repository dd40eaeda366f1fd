#include "tracker/runtime/compute_threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <thread>

namespace ldt::tracker {

int ComputeThreadsFromEnv(int fallback) {
  const char* env = std::getenv("LDTRACK_THREADS");
  if (env != nullptr) {
    char* end = nullptr;
    const long v = std::strtol(env, &end, 10);
    if (end != env && *end == '\0' && v > 0 && v <= 1024) return static_cast<int>(v);
  }
  return fallback;
}

int SetComputeThreads(int threads) {
  const int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(n);
  // OpenBLAS is reached through libblas.so.3; look the setter up at run time so that another BLAS
  // (reference BLAS, BLIS) still links and simply keeps its own behaviour
  using SetThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"))) set(n);
  return n;
}

}  // namespace ldt::tracker
