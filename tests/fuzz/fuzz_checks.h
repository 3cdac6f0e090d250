// What the fuzz targets share: how a bug is reported (printed, then abort: libFuzzer keeps the
// input, a replay test fails) and the check that a message for the user names the input.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace meshtext::fuzz {

[[noreturn]] inline void bug(const std::string& what) {
  std::fprintf(stderr, "fuzz target: %s\n", what.c_str());
  std::abort();
}

// Errors and warnings start with the input's name: "name: what" (fonts), "name:line: what" (SVG).
inline void expectNamed(const std::string& message, const std::string& prefix) {
  if (message.rfind(prefix, 0) != 0) bug("a message that does not name the input: " + message);
}

}  // namespace meshtext::fuzz
