// Error types that map onto CLI exit codes: InputError -> 2 (bad input: the
// message names the file, record or field), anything else -> 1.
#pragma once

#include <stdexcept>
#include <string>

namespace cp {

// Bad user input: malformed or invalid file, bad field, unreadable path.
// The message must name the file and the record or JSON path at fault.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace cp
