#pragma once
/// \file errors.h
/// The small exception hierarchy every stage throws from. The CLI maps each kind to an exit status
/// (contract.md): InputError and DesignError → 2 (found before anything is written: exit 1 only
/// ever comes with a complete output), ExportError and anything else → 3.

#include <stdexcept>
#include <string>

namespace spiralcool {

/// Base of every SpiralCool error. The message is one line, ready to be printed after "error: ".
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The input cannot be used as given: unreadable file, invalid mesh, bad option value. The message
/// names the file (or option) and what is wrong, with the found and the allowed value where one
/// exists.
class InputError : public Error {
 public:
  using Error::Error;
};

/// The input is valid but the requested design cannot be made (for example a surface that is not
/// ω-simple before decomposition exists).
class DesignError : public Error {
 public:
  using Error::Error;
};

}  // namespace spiralcool
