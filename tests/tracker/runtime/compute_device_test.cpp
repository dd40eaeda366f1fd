// The one device choice: CPU unless LDTRACK_DEVICE names a CUDA device LibTorch sees; every other
// value is an error naming the variable.
#include <gtest/gtest.h>
#include <torch/cuda.h>

#include <cstdlib>
#include <string>

#include "common/error.h"
#include "tracker/runtime/compute_device.h"

namespace ldt::tracker {
namespace {

std::string ErrorOf(const std::string& name) {
  try {
    ParseComputeDevice(name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ComputeDevice, CpuByDefault) {
  EXPECT_TRUE(ParseComputeDevice("").is_cpu());
  EXPECT_TRUE(ParseComputeDevice("cpu").is_cpu());
  ::unsetenv("LDTRACK_DEVICE");
  EXPECT_TRUE(ComputeDevice().is_cpu());
}

TEST(ComputeDevice, BadNamesAreErrorsNamingTheVariable) {
  for (const std::string bad : {"gpu", "CPU", "cuda:", "cuda:x", "cuda1", "cuda:-1"}) {
    SCOPED_TRACE(bad);
    const std::string error = ErrorOf(bad);
    EXPECT_NE(error.find("LDTRACK_DEVICE '" + bad + "'"), std::string::npos) << error;
    EXPECT_NE(error.find("expected cpu, cuda or cuda:N"), std::string::npos) << error;
  }
}

TEST(ComputeDevice, CudaNeedsADeviceLibTorchSees) {
  const int available = static_cast<int>(torch::cuda::device_count());
  if (available == 0) {
    EXPECT_NE(ErrorOf("cuda").find("LibTorch sees no CUDA device"), std::string::npos);
  } else {
    EXPECT_TRUE(ParseComputeDevice("cuda").is_cuda());
  }
  EXPECT_NE(ErrorOf("cuda:" + std::to_string(available)).find("LibTorch sees"), std::string::npos);
  ::setenv("LDTRACK_DEVICE", "tpu", 1);
  EXPECT_THROW(ComputeDevice(), InputError);
  ::unsetenv("LDTRACK_DEVICE");
}

}  // namespace
}  // namespace ldt::tracker
