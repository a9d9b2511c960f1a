#pragma once
// The two errors of the whole project: bad input, and a run that went numerically wrong. Each is one
// line for the user; the command line maps InputError to exit 2 (verification/cli/main.cpp).
#include <stdexcept>
#include <string>

namespace rocksph {

// Bad input names the field it came from (a config key, a CLI option, a JSON Lines key) and says
// what is wrong with it; what() is "field: reason".
struct InputError : std::runtime_error {
  std::string field;
  std::string reason;
  InputError(std::string field_, std::string reason_)
      : std::runtime_error(field_ + ": " + reason_), field(std::move(field_)), reason(std::move(reason_)) {}
  // The same reason filed under another field: the CLI option that set a config key, or the key
  // with the path of the document it sits in.
  InputError refiled(std::string new_field) const { return InputError(std::move(new_field), reason); }
};

// A run that went numerically wrong (SPEC.md §3 is small-deformation, subsonic solid mechanics):
// a particle faster than the P-wave speed, a stress beyond the P-wave modulus, a density outside
// (rho0/2, 2 rho0), a non-finite value, or a neighbour list past its bound. One line, naming what
// failed, the step and the particle. The solver stops at the step it is detected.
struct NumericalInstability : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace rocksph
