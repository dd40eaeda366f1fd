// libFuzzer target: the seqinfo.ini reader; a file it accepts must print and read back the same.
#include <cstdlib>

#include "motchallenge/seqinfo.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return ldt::fuzz::ReadOrRefuse(data, size, [](const std::string& text) {
    const ldt::mot::SeqInfo info = ldt::mot::ParseSeqInfo(text, "seqinfo.ini");
    const ldt::mot::SeqInfo again =
        ldt::mot::ParseSeqInfo(ldt::mot::FormatSeqInfo(info), "seqinfo.ini");
    if (again.seq_length != info.seq_length || again.image_width != info.image_width ||
        again.image_height != info.image_height)
      std::abort();  // what generate writes must read back as the same sequence
  });
}
