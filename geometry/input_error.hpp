#pragma once
// The one exception type for bad user input: its message says what is wrong and where.
#include <stdexcept>
#include <string>

namespace quadra::geometry {

/// Thrown for unusable input (parse error, invalid geometry, bad option); what() names the place
/// (file:line, vertex or edge index in the file's own numbering, JSON path).
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace quadra::geometry
