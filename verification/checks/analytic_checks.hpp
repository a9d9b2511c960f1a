#pragma once
// Hand-derived checks of the stress-drop map (SPEC.md §5 and §8, Eq. 13): each compares a closed
// form, derived independently of solver/stress_drop.cpp, with what the map computes.
#include <vector>

#include "solver/stress_drop.hpp"
#include "verification/checks/check.hpp"

namespace rocksph {

// Every analytic check (names "drop.*" and "eq13.*"), in a fixed order. Stresses in MPa.
std::vector<Check> analytic_checks();

// Eq. 13 (SPEC.md §8): d21 = d2 - d1 = (C2 - C1 + (c2 - c1)/tanφ0)(sinφ0 - sinφ1) for two particles
// exactly at shear failure whose drops land on the residual line; C compression-positive centres,
// c cohesions, angles in radians. Any consistent stress unit.
double eq13_d21(double centre1, double c1, double centre2, double c2, double phi0, double phi1);

// A tension-positive stress with compression-positive centre `centre` whose circle touches the
// initial line, r0 = (Rt + C) sinφ0, with σ1 along y and τ = 0 (uniaxial-like); nudged outward by
// the fewest ulps needed for the map to call it a shear failure. Throws std::logic_error when the
// map fails it otherwise (in tension, or not at all): the centre is outside the shear-only range.
Stress2 stress_at_shear_failure(double centre, const Strength& m);

}  // namespace rocksph
