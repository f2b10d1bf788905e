#pragma once
// One fuzz target: every parser of outside input must either accept the bytes
// or reject them with an InputError (a message naming file, key and problem).
// Anything else (a crash, a sanitizer report, another exception escaping) is a
// finding. The same entry point is built twice: with libFuzzer (make fuzz,
// clang) and with a replay main that ctest runs over the regression inputs,
// which compares each input's outcome with the one expected (README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "bipedgen/common/input_error.hpp"

namespace fuzz {

// What the last input came to: accepted, or rejected with the InputError's message.
struct Outcome {
  bool rejected = false;
  std::string message;
};
inline Outcome& last_outcome() {
  static Outcome outcome;
  return outcome;
}

// Runs `parse` on the input as text; an InputError is the expected rejection.
template <class Parse>
int accept_or_reject(const uint8_t* data, size_t size, Parse&& parse) {
  const std::string text(data, data + size);
  last_outcome() = {};
  try {
    parse(text);
  } catch (const bipedgen::InputError& e) {
    last_outcome() = {true, e.what()};
  }
  return 0;
}

}  // namespace fuzz
