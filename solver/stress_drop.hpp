#pragma once
// The brittle stress drop under invariant spherical stress (paper Section 3, Eqs. 5-11; SPEC.md §5).
// A pure function: same input, same output, no state, no I/O.
#include <string_view>

namespace rocksph {

enum class FailureState : unsigned char { intact = 0, tensile = 1, shear = 2 };
enum class FailureEvent : unsigned char { none = 0, tensile = 1, shear = 2, mode_change = 3 };

std::string_view to_string(FailureState s);   // "intact", "tensile", "shear"
std::string_view to_string(FailureEvent e);   // "none", "tensile", "shear", "mode_change"
FailureState parse_failure_state(std::string_view s);  // throws InputError("state") on anything else

// Stress tension-positive, Pa (or any consistent unit: the map is homogeneous of degree 1 in
// stress and cohesion).
struct Stress2 {
  double sx, sy, txy;
};

// Strength of one particle. Angles in radians.
struct Strength {
  double cohesion;  // c > 0
  double phi0;      // initial friction angle, (0, pi/2)
  double phi1;      // residual friction angle, (0, phi0]
  double k1;        // Rt0 = k1 Rt, (0, 1]
  double k2;        // Rt1 = k2 Rt0, (0, 1]
};

struct DropResult {
  Stress2 stress;      // after the map
  FailureState state;  // after the map
  FailureEvent event;  // AE event (tensile, shear), mode change, or none
  double k;            // r1 / r0 in [0, 1]; 1 when untouched
  double r0;           // Mohr radius before (Eq. 5)
  double r1;           // Mohr radius after
  bool capped;         // the edge cap of SPEC.md §5.5 applied
};

// Throws InputError naming the field on non-finite stress or out-of-range strength
// ("sx", "sy", "txy", "c", "phi0", "phi1", "k1", "k2"). Never returns NaN or infinity.
DropResult stress_drop(const Stress2& s, const Strength& m, FailureState state);

// The same map without validation, for the solver's inner loop (inputs already validated once).
DropResult stress_drop_unchecked(const Stress2& s, const Strength& m, FailureState state);

// The friction angles' trigonometry, computed once per material rather than once per call: the
// solver calls the map for every particle at every step.
struct FrictionTrig {
  double tan_phi0, sin_phi0, sin_phi1;
};
FrictionTrig friction_trig(double phi0, double phi1);
DropResult stress_drop_unchecked(const Stress2& s, const Strength& m, FailureState state, const FrictionTrig& trig);

// Yield radius R(C) of a state (SPEC.md §5), C compression-positive centre.
double yield_radius(FailureState state, double centre, const Strength& m);

// Compression-positive Mohr quantities of a tension-positive stress: the one place that converts.
struct Mohr {
  double centre;  // C = -(sx + sy)/2
  double radius;  // r0 = sqrt(((sx - sy)/2)^2 + txy^2)
  double sigma1() const { return centre + radius; }
  double sigma3() const { return centre - radius; }
};
Mohr mohr_of(const Stress2& s);

}  // namespace rocksph
