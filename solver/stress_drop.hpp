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

// Strength of one particle: what the map reads and nothing it ignores. The friction angles enter
// only through their trigonometry, taken once here; the map never sees an angle, so no angle can
// disagree with the values it uses.
class Strength {
 public:
  // Angles in radians. Throws InputError naming the first bad field, in the order c, phi0, phi1,
  // k1, k2: c finite > 0; phi0 in (0, pi/2); phi1 in (0, phi0]; k1 (Rt0 = k1 Rt) and k2
  // (Rt1 = k2 Rt0) in (0, 1].
  Strength(double cohesion, double phi0, double phi1, double k1, double k2);

  // The same friction and tensile ratios with another cohesion, unchecked: for the solver, whose
  // cohesions are drawn and validated once (SPEC.md §6), building one Strength per particle per step.
  Strength with_cohesion(double cohesion) const {
    Strength s = *this;
    s.cohesion_ = cohesion;
    return s;
  }

  double cohesion() const { return cohesion_; }
  double tan_phi0() const { return tan_phi0_; }  // Rt = c / tan phi0
  double sin_phi0() const { return sin_phi0_; }  // the initial line (Rt + C) sin phi0
  double sin_phi1() const { return sin_phi1_; }  // the residual line (Rt + C) sin phi1
  double k1() const { return k1_; }
  double k2() const { return k2_; }

 private:
  double cohesion_, tan_phi0_, sin_phi0_, sin_phi1_, k1_, k2_;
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

// Throws InputError naming the field on a non-finite or huge stress ("sx", "sy", "txy", magnitude
// <= 1e100, so the square in Eq. 5 cannot overflow).
void check_stress(const Stress2& s);

// Checks the stress (check_stress) and the state ("state"), then maps. A Strength is valid by
// construction. Never returns NaN or infinity.
DropResult stress_drop(const Stress2& s, const Strength& m, FailureState state);

// The same map without validation, for the solver's inner loop (inputs already validated once).
DropResult stress_drop_unchecked(const Stress2& s, const Strength& m, FailureState state);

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

// Steps 1 and 2 of SPEC.md §5 alone: the state after the paper's onset criteria (the tension
// cut-off and the initial Mohr-Coulomb line, Eqs. 5 and 10) and its event, judged on the stress
// before any drop. The paper's map runs exactly this; the other failure rules share the onset and
// differ in the drop (solver/failure_rule.hpp).
struct Onset {
  FailureState state;
  FailureEvent event;
};
Onset failure_onset(const Mohr& before, const Strength& m, FailureState state);

}  // namespace rocksph
