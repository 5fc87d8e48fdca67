#pragma once
/// @file errors.h  The three failure classes and their exit codes (docs/user_guide.md, The executable).
#include <sstream>
#include <stdexcept>
#include <string>

namespace tsunamix
{
  /// Bad input: unknown/malformed parameter, value out of range, missing file. Exit code 2.
  struct InputError : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  /// Numerical failure: NaN, particles escaping, time-step collapse. Exit code 3.
  struct NumericalFailure : std::runtime_error
  {
    using std::runtime_error::runtime_error;
  };

  /// @p v as a message shows it (the stream's default: 0.4, 1e-06).
  inline std::string number_text(const double v)
  {
    std::ostringstream o;
    o << v;
    return o.str();
  }

  constexpr int exit_input_error       = 2;
  constexpr int exit_numerical_failure = 3;
} // namespace tsunamix
