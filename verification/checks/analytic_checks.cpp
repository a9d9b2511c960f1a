#include "verification/checks/analytic_checks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "solver/angles.hpp"
#include "verification/checks/paper.hpp"

namespace rocksph {

double eq13_d21(double centre1, double c1, double centre2, double c2, double phi0, double phi1) {
  return (centre2 - centre1 + (c2 - c1) / std::tan(phi0)) * (std::sin(phi0) - std::sin(phi1));
}

Stress2 stress_at_shear_failure(double centre, const Strength& m) {
  const double rt = m.cohesion() / m.tan_phi0();
  const double r0 = (rt + centre) * m.sin_phi0();
  // Compression-positive σ1 = C + r0 along y, σ3 = C - r0 along x; tension-positive storage.
  Stress2 s{-(centre - r0), -(centre + r0), 0.0};
  // Rounding may leave the circle a hair inside the line: push σy (more compression) one ulp at a
  // time; each ulp raises r0 by about twice what it raises the line, so a few suffice.
  for (int ulps = 0; ulps < 64; ++ulps) {
    const DropResult r = stress_drop(s, m, FailureState::intact);
    if (r.event == FailureEvent::shear) return s;
    if (r.event == FailureEvent::tensile)
      throw std::logic_error("stress_at_shear_failure: centre " + std::to_string(centre) +
                             " fails in tension first");
    s.sy = std::nextafter(s.sy, -std::numeric_limits<double>::infinity());
  }
  throw std::logic_error("stress_at_shear_failure: no shear failure within 64 ulps of the line");
}

namespace {

// The paper's strength (SPEC.md §2) with c = 30 MPa; the map is homogeneous in (σ, c). The closed
// forms read the angles and take their own trigonometry; the map reads its Strength.
struct PaperStrength {
  double c, phi0, phi1, k1, k2;
  Strength map() const { return Strength(c, phi0, phi1, k1, k2); }
};

PaperStrength paper_strength(double c = 30.0) {
  const Material m = paper_material();
  return PaperStrength{c, radians(m.phi0_deg), radians(m.phi1_deg), m.k1, m.k2};
}

double as_bool(bool b) { return b ? 1.0 : 0.0; }

double max_abs_change(const Stress2& a, const Stress2& b) {
  return std::max({std::abs(a.sx - b.sx), std::abs(a.sy - b.sy), std::abs(a.txy - b.txy)});
}

// The smallest uniaxial σ1 (σ3 = 0, compression-positive) at which the map reports a failure,
// by bisection on the map alone: independent of the closed form it is compared with.
double uniaxial_failure_sigma1(const Strength& m) {
  double lo = 0.0, hi = 10.0 * m.cohesion();
  while (true) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) return hi;  // adjacent doubles
    const DropResult r = stress_drop(Stress2{0.0, -mid, 0.0}, m, FailureState::intact);
    (r.event == FailureEvent::none ? lo : hi) = mid;
  }
}

// SPEC.md §5 worked case: uniaxial compression, shear failure on the initial line, drop to φ1.
void worked_uniaxial_case(std::vector<Check>& out) {
  const PaperStrength p = paper_strength();
  const Strength m = p.map();
  const double c = p.c, s0 = std::sin(p.phi0), s1 = std::sin(p.phi1);
  const double rt = c / std::tan(p.phi0);
  // Closed forms: r0 = σ1/2 = (Rt + σ1/2) sinφ0  =>  σ1 = 2c cosφ0 / (1 - sinφ0).
  const double sigma1_fail = 2.0 * c * std::cos(p.phi0) / (1.0 - s0);
  const double centre = 0.5 * sigma1_fail;
  const double r1 = (rt + centre) * s1;  // Eq. 6; the cut-off C + Rt1 = 2.21c does not bind
  const double tol = 1e-9 * c;

  const double sigma1_map = uniaxial_failure_sigma1(m);
  out.push_back(make_check("drop.uniaxial.sigma1_at_failure", sigma1_fail, sigma1_map, tol, "MPa",
                           "closed form 2c cos(phi0)/(1-sin(phi0)) vs the smallest uniaxial sigma1 the map "
                           "fails (bisection to adjacent doubles); c = 30 MPa, phi0 = 30 deg"));
  const DropResult r = stress_drop(Stress2{0.0, -sigma1_map, 0.0}, m, FailureState::intact);
  const Mohr after = mohr_of(r.stress);
  out.push_back(make_check("drop.uniaxial.is_shear_failure", 1.0,
                           as_bool(r.event == FailureEvent::shear && r.state == FailureState::shear), 0.0,
                           "bool", "the failing uniaxial state is a shear AE event (sigma3 = 0 > -Rt0)"));
  out.push_back(make_check("drop.uniaxial.k", s1 / s0, r.k, 1e-12, "1",
                           "on the initial line k = r1/r0 = sin(phi1)/sin(phi0) vs the map's k"));
  out.push_back(make_check("drop.uniaxial.sigma1_after", centre + r1, after.sigma1(), tol, "MPa",
                           "C + (Rt + C) sin(phi1) (Eq. 6 with C = sigma1/2) vs sigma1 of the map's output"));
  out.push_back(make_check("drop.uniaxial.sigma3_after", centre - r1, after.sigma3(), tol, "MPa",
                           "C - (Rt + C) sin(phi1) vs sigma3 of the map's output"));
  out.push_back(make_check("drop.uniaxial.centre_after", centre, after.centre, tol, "MPa",
                           "the centre sigma1/2 is invariant (Eqs. 7-9) vs the map's output centre"));
  // The values SPEC.md §5 prints, in units of c, to their printed precision.
  const auto spec = [&](const char* name, double printed, double measured, double tol, const char* unit) {
    out.push_back(make_check(std::string("drop.uniaxial.spec_") + name, printed, measured, tol, unit,
                             "SPEC.md section 5 printed value (rounded, so half its last digit) vs the map"));
  };
  spec("sigma1_at_failure", 3.464, sigma1_map / c, 5e-4, "c");
  spec("sigma1_after", 2.034, after.sigma1() / c, 5e-4, "c");
  spec("sigma3_after", 1.430, after.sigma3() / c, 5e-4, "c");
  spec("centre_after", 1.732, after.centre / c, 5e-4, "c");
  spec("k", 0.1743, r.k, 5e-5, "1");
}

// Tensile failure landing on the residual cut-off, then a later return to it.
void tensile_cases(std::vector<Check>& out) {
  const PaperStrength p = paper_strength();
  const Strength m = p.map();
  const double rt = p.c / std::tan(p.phi0), rt1 = p.k2 * p.k1 * rt;
  // σx = -0.1 Rt, σy = +0.6 Rt (tension-positive): C = -0.25 Rt, r0 = 0.35 Rt, σ3 = -0.6 Rt < -Rt0 =
  // -0.556 Rt; the initial line (Rt + C) sinφ0 = 0.375 Rt > r0, so tension only; C + Rt1 = 0.028 Rt > 0.
  const Stress2 in{-0.1 * rt, 0.6 * rt, 0.0};
  const DropResult r = stress_drop(in, m, FailureState::intact);
  const double tol = 1e-9 * rt;
  out.push_back(make_check("drop.tensile.is_tensile_failure", 1.0,
                           as_bool(r.event == FailureEvent::tensile && r.state == FailureState::tensile &&
                                   !r.capped),
                           0.0, "bool", "sigma3 = -0.6 Rt < -Rt0 and r0 < the initial line: tensile AE event"));
  out.push_back(make_check("drop.tensile.sigma3_after", -rt1, mohr_of(r.stress).sigma3(), tol, "MPa",
                           "corrected Eq. 11, r1 = C + Rt1, puts sigma3 at -Rt1 (compression-positive) vs "
                           "the map's output sigma3"));
  out.push_back(make_check("drop.tensile.k", (-0.25 * rt + rt1) / (0.35 * rt), r.k, 1e-12, "1",
                           "(C + Rt1)/r0 with C = -0.25 Rt, r0 = 0.35 Rt vs the map's k"));
  // More tension on y: σy += 0.02 Rt gives C = -0.26 Rt, r = 0.0378 Rt > C + Rt1 = 0.0178 Rt.
  Stress2 later = r.stress;
  later.sy += 0.02 * rt;
  const DropResult back = stress_drop(later, m, FailureState::tensile);
  const Mohr b = mohr_of(back.stress);
  out.push_back(make_check("drop.tensile_return.sigma3", -rt1, b.sigma3(), tol, "MPa",
                           "a tensile-failed particle pulled past its cut-off returns to sigma3 = -Rt1, "
                           "no event (perfectly plastic) vs the map"));
  out.push_back(make_check("drop.tensile_return.no_event", 1.0,
                           as_bool(back.event == FailureEvent::none && back.state == FailureState::tensile),
                           0.0, "bool", "a return to the residual surface is no AE event"));
}

// A shear-failed particle loaded further returns to its residual line (SPEC.md §5 step 4).
void residual_return(std::vector<Check>& out) {
  const PaperStrength p = paper_strength();
  const Strength m = p.map();
  const double c = p.c, rt = c / std::tan(p.phi0);
  const double sigma1_fail = 2.0 * c * std::cos(p.phi0) / (1.0 - std::sin(p.phi0));
  const double centre = 0.5 * sigma1_fail, r1 = (rt + centre) * std::sin(p.phi1);
  // The worked case after its drop (σ1 along y), then 0.5c more compression on y: C rises by 0.25c
  // and r by 0.25c, past the residual line, which rises only by 0.25c sinφ1.
  const Stress2 dropped{-(centre - r1), -(centre + r1), 0.0};
  const Stress2 loaded{dropped.sx, dropped.sy - 0.5 * c, 0.0};
  const DropResult r = stress_drop(loaded, m, FailureState::shear);
  const double centre_new = centre + 0.25 * c;
  out.push_back(make_check("drop.shear_return.radius", (rt + centre_new) * std::sin(p.phi1),
                           mohr_of(r.stress).radius, 1e-9 * c, "MPa",
                           "residual line (Rt + C) sin(phi1) at the new centre C + 0.25c vs the map's "
                           "output radius"));
  out.push_back(make_check("drop.shear_return.no_event", 1.0,
                           as_bool(r.event == FailureEvent::none && r.state == FailureState::shear &&
                                   r.k < 1.0),
                           0.0, "bool", "the return drops (k < 1) with no AE event, state stays shear"));
}

// SPEC.md §5 step 5: mean tension beyond Rt1 in a failed state.
void edge_cap(std::vector<Check>& out) {
  const PaperStrength p = paper_strength();
  const Strength m = p.map();
  const double rt = p.c / std::tan(p.phi0), rt1 = p.k2 * p.k1 * rt;
  // σx = σy = 2 Rt1, τ = 0.3 Rt1: C = -2 Rt1, R = C + Rt1 = -Rt1 < 0; r0 = 0.3 Rt1 stays under the
  // initial line (Rt - 2 Rt1) sinφ0 = 0.22 Rt, so no mode change.
  const Stress2 in{2.0 * rt1, 2.0 * rt1, 0.3 * rt1};
  const DropResult r = stress_drop(in, m, FailureState::tensile);
  const double tol = 1e-12 * rt;
  out.push_back(make_check("drop.edge_cap.applied", 1.0,
                           as_bool(r.capped && r.state == FailureState::tensile && r.event == FailureEvent::none &&
                                   r.k == 0.0 && r.r1 == 0.0),
                           0.0, "bool", "target radius -Rt1 < 0: capped, k = 0, r1 = 0, no event"));
  out.push_back(make_check("drop.edge_cap.sx", rt1, r.stress.sx, tol, "MPa", "SPEC: sx = Rt1 vs the map"));
  out.push_back(make_check("drop.edge_cap.sy", rt1, r.stress.sy, tol, "MPa", "SPEC: sy = Rt1 vs the map"));
  out.push_back(make_check("drop.edge_cap.txy", 0.0, r.stress.txy, 0.0, "MPa", "SPEC: txy = 0 vs the map"));
  const Mohr capped = mohr_of(r.stress);
  out.push_back(make_check("drop.edge_cap.on_surface", 0.0,
                           yield_radius(FailureState::tensile, capped.centre, m) - capped.radius, 0.0, "MPa",
                           "at C = -Rt1: R(C) = min((Rt - Rt1) sin(phi0), C + Rt1) = 0 = r, the cap point "
                           "is on the surface, exactly (map's R minus r)"));
  const DropResult again = stress_drop(r.stress, m, r.state);
  out.push_back(make_check("drop.edge_cap.fixed_point", 0.0, max_abs_change(again.stress, r.stress), 0.0,
                           "MPa", "re-applying the map to the capped stress changes nothing (idempotent)"));
}

// Eq. 13 and its three sign cases (paper Section 5.2; SPEC.md §8).
void eq13_cases(std::vector<Check>& out) {
  const double c1 = 20.0, c2 = 40.0;  // MPa; (c2 - c1)/tanφ0 = 34.64 MPa
  const PaperStrength p1 = paper_strength(c1);
  const Strength m1 = p1.map(), m2 = paper_strength(c2).map();
  struct Case {
    const char* name;
    double centre1, centre2, sign;
    const char* note;
  };
  const Case cases[] = {
      {"eq13.case1_right", 20.0, 30.0, +1.0, "C2 > C1 => d21 > 0"},
      {"eq13.case1_coincident", 25.0, 25.0, +1.0, "C2 = C1 => d21 = (c2-c1)/tan(phi0) (sin phi0 - sin phi1) > 0"},
      {"eq13.case2_left_positive", 40.0, 30.0, +1.0, "C2 < C1, bracket -10 + 34.64 > 0 => d21 > 0"},
      {"eq13.case3_left_negative", 60.0, 10.0, -1.0, "C2 < C1, bracket -50 + 34.64 < 0 => d21 < 0"},
  };
  for (const Case& k : cases) {
    const DropResult d1 = stress_drop(stress_at_shear_failure(k.centre1, m1), m1, FailureState::intact);
    const DropResult d2 = stress_drop(stress_at_shear_failure(k.centre2, m2), m2, FailureState::intact);
    const double measured = (d2.r0 - d2.r1) - (d1.r0 - d1.r1);
    const double expected = eq13_d21(k.centre1, c1, k.centre2, c2, p1.phi0, p1.phi1);
    out.push_back(make_check(std::string(k.name) + ".d21", expected, measured, 1e-9, "MPa",
                             std::string("closed form (C2-C1+(c2-c1)/tan phi0)(sin phi0-sin phi1) vs the map's "
                                         "(r0-r1) of particle 2 minus particle 1; c1 = 20, c2 = 40 MPa; ") +
                                 k.note));
    out.push_back(make_check(std::string(k.name) + ".sign", k.sign, (measured > 0) - (measured < 0), 0.0, "1",
                             std::string("the paper's predicted sign vs the sign of the map's d21: ") + k.note));
  }
}

}  // namespace

std::vector<Check> analytic_checks() {
  std::vector<Check> out;
  worked_uniaxial_case(out);
  tensile_cases(out);
  residual_return(out);
  edge_cap(out);
  eq13_cases(out);
  return out;
}

}  // namespace rocksph
