// The analytic checks of verification/checks/analytic_checks.cpp pass, and a wrong expectation fails them.
#include "verification/checks/analytic_checks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

namespace rocksph {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

TEST(AnalyticChecks, EveryCheckPasses) {
  const std::vector<Check> checks = analytic_checks();
  ASSERT_GE(checks.size(), 20u);
  std::set<std::string> names;
  for (const Check& c : checks) {
    EXPECT_TRUE(c.pass) << c.name << ": expected " << c.expected << " measured " << c.measured << " tol "
                        << c.tolerance << " (" << c.note << ")";
    EXPECT_FALSE(c.note.empty()) << c.name;
    EXPECT_FALSE(c.unit.empty()) << c.name;
    EXPECT_TRUE(names.insert(c.name).second) << "duplicate name " << c.name;
  }
  for (const char* n : {"drop.uniaxial.k", "drop.tensile.sigma3_after", "drop.shear_return.radius",
                        "drop.edge_cap.fixed_point", "eq13.case1_right.sign", "eq13.case2_left_positive.sign",
                        "eq13.case3_left_negative.sign"})
    EXPECT_TRUE(names.count(n)) << "missing " << n;
}

TEST(AnalyticChecks, ACheckCanFail) {
  // The worked case's k with a wrong expectation (sin(phi1)/sin(phi0) with phi1 = 6 degrees).
  const std::vector<Check> checks = analytic_checks();
  const auto it = std::find_if(checks.begin(), checks.end(), [](const Check& c) { return c.name == "drop.uniaxial.k"; });
  ASSERT_NE(it, checks.end());
  const double k = it->measured;
  const Check wrong = make_check("k_wrong", std::sin(6 * deg) / std::sin(30 * deg), k, 1e-12, "1", "deliberately wrong");
  EXPECT_FALSE(wrong.pass);
  const Check right = make_check("k_right", std::sin(5 * deg) / std::sin(30 * deg), k, 1e-12, "1", "the closed form");
  EXPECT_TRUE(right.pass);
  EXPECT_FALSE(make_check("nan", 0.0, std::nan(""), 1.0, "1", "non-finite never passes").pass);
}

TEST(AnalyticChecks, Eq13ClosedFormPaperCases) {
  const double phi0 = 30 * deg, phi1 = 5 * deg, w = std::sin(phi0) - std::sin(phi1);
  const double rt_diff = 20.0 / std::tan(phi0);  // (c2 - c1)/tan(phi0) for c1 = 20, c2 = 40
  EXPECT_NEAR(eq13_d21(20, 20, 30, 40, phi0, phi1), (10 + rt_diff) * w, 1e-12);
  EXPECT_GT(eq13_d21(25, 20, 25, 40, phi0, phi1), 0.0);  // coincident centres
  EXPECT_GT(eq13_d21(40, 20, 30, 40, phi0, phi1), 0.0);  // left, bracket > 0
  EXPECT_LT(eq13_d21(60, 20, 10, 40, phi0, phi1), 0.0);  // left, bracket < 0
  EXPECT_EQ(eq13_d21(20, 20, 30, 40, phi0, phi0), 0.0);   // phi1 = phi0: no drop at all
}

TEST(AnalyticChecks, StressAtShearFailureIsOnTheLine) {
  const Strength m{30.0, 30 * deg, 5 * deg, 1.0 / 1.8, 0.5};
  const Stress2 s = stress_at_shear_failure(40.0, m);
  const DropResult r = stress_drop(s, m, FailureState::intact);
  EXPECT_EQ(r.event, FailureEvent::shear);
  const double rt = 30.0 / std::tan(30 * deg);
  EXPECT_NEAR(r.r0, (rt + 40.0) * std::sin(30 * deg), 1e-12 * 100);
  // A centre where the circle on the line is already past the tensile cut-off is refused.
  EXPECT_THROW(stress_at_shear_failure(-0.5 * rt, m), std::logic_error);
}

}  // namespace
}  // namespace rocksph
