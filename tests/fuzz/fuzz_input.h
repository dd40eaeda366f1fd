#pragma once
// The one rule every fuzz target checks: a reader given any bytes either returns or throws
// ldt::InputError (the user's error, a message naming the input). Anything else escaping (another
// exception type, a crash, a sanitizer report, running out of memory) is a finding: libFuzzer
// stops and keeps the input.
#include <cstddef>
#include <cstdint>
#include <string>

#include "common/error.h"

namespace ldt::fuzz {

/// Calls read(text) with the fuzzer's bytes as a string; swallows ldt::InputError only.
template <class Read>
int ReadOrRefuse(const uint8_t* data, size_t size, Read&& read) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    read(text);
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace ldt::fuzz
