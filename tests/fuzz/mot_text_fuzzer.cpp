// libFuzzer target: the MOTChallenge text reader (gt.txt, results, det.txt), each kind in turn.
#include "motchallenge/mot_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ldt::fuzz::ReadOrRefuse(data, size, [](const std::string& text) {
    for (auto kind : {ldt::mot::MotFileKind::kGroundTruth, ldt::mot::MotFileKind::kResult,
                      ldt::mot::MotFileKind::kDetections}) {
      try {
        ldt::mot::ParseMotText(text, "fuzz.txt", kind);
      } catch (const ldt::InputError&) {
      }
    }
  });
}
