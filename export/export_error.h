#pragma once
/// \file export_error.h
/// Writing an output failed (disk full, permissions). Exit status 3: the input was fine.

#include "core/errors.h"

namespace spiralcool {

class ExportError : public Error {
 public:
  using Error::Error;
};

}  // namespace spiralcool
