#pragma once
// The one place that chooses where the networks (LDTrack, the re-ID CNN) run. CPU by default, so
// that a scenario and seed give the same tracks on every machine; an accelerator is opted into.
#include <torch/types.h>

#include <string>

namespace ldt::tracker {

/// The compute device from the LDTRACK_DEVICE environment variable: unset, empty or "cpu": the
/// CPU; "cuda" or "cuda:N": that CUDA device, where LibTorch was built with CUDA and sees it.
/// Throws ldt::InputError naming the variable, its value and the reason otherwise.
torch::Device ComputeDevice();

/// The device named by `name` by the same rules (`name` as LDTRACK_DEVICE would hold it).
torch::Device ParseComputeDevice(const std::string& name);

}  // namespace ldt::tracker
