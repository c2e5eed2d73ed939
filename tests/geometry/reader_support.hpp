#pragma once
// Test support for the polygon readers: the message a reader throws for a given text.
#include <string>

#include "geometry/input_error.hpp"

namespace quadra::test {

/// Runs read(text) and returns the InputError's message, or "no error" if nothing was thrown.
template <class Read>
std::string error_of(Read read, const std::string& text) {
  try {
    read(text);
  } catch (const geometry::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace quadra::test
