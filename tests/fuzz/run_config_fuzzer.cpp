// libFuzzer target: the run config reader (`ldtrack run --config`, the tuner's best.yaml).
#include "scenarios/run/run_config.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ldt::fuzz::ReadOrRefuse(data, size, [](const std::string& text) {
    ldt::scenarios::ParseRunConfig(text, "config.yaml");
  });
}
