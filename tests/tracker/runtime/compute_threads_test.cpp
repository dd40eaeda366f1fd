// LDTRACK_THREADS parsing and the thread count that SetComputeThreads leaves in LibTorch.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <cstdlib>
#include <thread>

#include "tracker/runtime/compute_threads.h"

namespace ldt::tracker {
namespace {

TEST(ComputeThreads, EnvironmentOverridesTheFallbackOnlyWhenValid) {
  ::unsetenv("LDTRACK_THREADS");
  EXPECT_EQ(ComputeThreadsFromEnv(3), 3);
  ::setenv("LDTRACK_THREADS", "1", 1);
  EXPECT_EQ(ComputeThreadsFromEnv(3), 1);
  for (const char* bad : {"0", "-2", "two", "2x", ""}) {
    ::setenv("LDTRACK_THREADS", bad, 1);
    EXPECT_EQ(ComputeThreadsFromEnv(3), 3) << bad;
  }
  ::unsetenv("LDTRACK_THREADS");
}

TEST(ComputeThreads, SetsLibTorchThreads) {
  EXPECT_EQ(SetComputeThreads(1), 1);
  EXPECT_EQ(at::get_num_threads(), 1);
  const int all = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  EXPECT_EQ(SetComputeThreads(0), all);
  EXPECT_EQ(at::get_num_threads(), all);
}

}  // namespace
}  // namespace ldt::tracker
