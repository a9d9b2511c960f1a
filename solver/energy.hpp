#pragma once
// The elastic strain energy of an in-plane stress under plane strain (SPEC.md §11): the measure by
// which a failure rule's drop must dissipate (w after <= w before) and, per particle, the energy a
// failure releases.
#include "solver/stress_drop.hpp"

namespace rocksph {

// w(σ) per unit volume (J/m^3 for Pa): s² (1 − ν') / (4E') + r² / (2G), with s = σx + σy, r the
// Mohr radius, E' = E / (1 − ν²), ν' = ν / (1 − ν), G = E / (2(1 + ν)). Equal to ½ σ:ε with the
// plane-strain compliance (σz = ν(σx + σy) does no work: εz = 0). E > 0, −1 < ν < 0.5.
double elastic_energy_density(const Stress2& s, double youngs, double poisson);

// The energy a drop from `before` to `after` releases in a particle of area `volume` (m^2, i.e. per
// metre of thickness: J/m): (w(before) − w(after)) V (SPEC.md §11). An instantaneous drop does no
// work (the strain is unchanged), so what w loses is released; every failure rule keeps it >= 0.
double released_energy(const Stress2& before, const Stress2& after, double youngs, double poisson, double volume);

}  // namespace rocksph
