#pragma once
// The specimen of the paper's Section 4 (SPEC.md §2): nx x ny particles on a square lattice with
// centres at ((i + 1/2) dx, (j + 1/2) dx), at rest, stress-free, with the Weibull cohesion field.
#include "solver/particles.hpp"
#include "solver/params.hpp"

namespace rocksph {

Particles make_specimen(const RunParams& params);

}  // namespace rocksph
