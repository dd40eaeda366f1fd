#include "tracker/runtime/compute_device.h"

#include <torch/cuda.h>

#include <cstdlib>
#include <string>

#include "common/error.h"
#include "common/text.h"

namespace ldt::tracker {

torch::Device ParseComputeDevice(const std::string& name) {
  const std::string what = "LDTRACK_DEVICE '" + name + "'";
  if (name.empty() || name == "cpu") return torch::Device(torch::kCPU);
  if (name.rfind("cuda", 0) != 0) throw InputError(what + ": expected cpu, cuda or cuda:N");
  int index = 0;
  if (name.size() > 4) {
    const std::optional<long long> n = name[4] == ':' ? ParseInt(name.substr(5)) : std::nullopt;
    if (!n || *n < 0 || *n > 255) throw InputError(what + ": expected cpu, cuda or cuda:N");
    index = static_cast<int>(*n);
  }
  const long long available = static_cast<long long>(torch::cuda::device_count());
  if (index >= available) {
    throw InputError(what + ": " +
                     (available == 0
                          ? std::string("LibTorch sees no CUDA device")
                          : "LibTorch sees " + std::to_string(available) + " CUDA device(s)"));
  }
  return torch::Device(torch::kCUDA, static_cast<torch::DeviceIndex>(index));
}

torch::Device ComputeDevice() {
  const char* env = std::getenv("LDTRACK_DEVICE");
  return ParseComputeDevice(env != nullptr ? env : "");
}

}  // namespace ldt::tracker
