#include "tracker/runtime/compute_threads.h"

#include <dlfcn.h>
#include <torch/torch.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <thread>

#include "common/text.h"

namespace ldt::tracker {

int ComputeThreadsFromEnv(int fallback) {
  const char* env = std::getenv("LDTRACK_THREADS");
  const std::optional<long long> v = env != nullptr ? ParseInt(env) : std::nullopt;
  return v && *v > 0 && *v <= 1024 ? static_cast<int>(*v) : fallback;
}

int SetComputeThreads(int threads) {
  const int n =
      threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  at::set_num_threads(n);
  // OpenBLAS is reached through libblas.so.3; look the setter up at run time so that another BLAS
  // (reference BLAS, BLIS) still links and simply keeps its own behaviour
  using SetThreads = void (*)(int);
  if (auto* set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
    set(n);
  return n;
}

}  // namespace ldt::tracker
