// What the gate's calibration runs (verification/gate/calibration_design.hpp): the harmless families'
// perturbations seeded, in range and extensible; every family held out from the margins and moving
// only its parameter; the dose ladder the changes issue 23 asks for.
#include "verification/gate/calibration_design.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace rocksph {
namespace {

using json = nlohmann::json;

TEST(CalibrationDesign, FamilyPerturbationsAreSeededAndInTheirRange) {
  const auto a = family_perturbations(2e-5, 16, 7), b = family_perturbations(2e-5, 16, 7);
  EXPECT_EQ(a, b);
  bool both_signs[2] = {false, false};
  for (double e : a) {
    EXPECT_GE(std::abs(e), 2e-5);
    EXPECT_LE(std::abs(e), 4e-5);
    both_signs[e > 0] = true;
  }
  EXPECT_TRUE(both_signs[0] && both_signs[1]);
  // More gates later keep the ones already run: the draws of 8 are the first 8 of 16.
  EXPECT_EQ(family_perturbations(2e-5, 8, 7), std::vector<double>(a.begin(), a.begin() + 8));
  // Every family and change draws from its own generator.
  std::set<std::uint64_t> seeds;
  for (std::size_t k = 0; k < 8; ++k) seeds.insert(family_seed(20201010, k)), seeds.insert(ladder_seed(20201010, k));
  EXPECT_EQ(seeds.size(), 16u);
}

TEST(CalibrationDesign, FourFamiliesHeldOutFromTheMarginsEachMovingOneParameter) {
  const auto families = harmless_families();
  ASSERT_GE(families.size(), 4u);
  const RunParams ref;
  for (const auto& f : families) {
    // Young's modulus set the margins; no null gate may use it.
    EXPECT_NE(f.parameter->field(), "material.youngs");
    const RunParams p = perturbed(ref, *f.parameter, 3e-5);
    const auto d = params_diff(ref, p);
    ASSERT_EQ(d.size(), 1u) << f.name;
    EXPECT_EQ(d[0].parameter, f.parameter);
    EXPECT_DOUBLE_EQ(std::get<double>(f.parameter->value(p)), std::get<double>(f.parameter->value(ref)) * (1 + 3e-5));
  }
}

TEST(CalibrationDesign, TheDoseLadderIsTheIssuesChanges) {
  const auto c = dose_ladder();
  ASSERT_EQ(c.size(), 8u);
  EXPECT_EQ(change_config(c[2]), json::parse(R"({"material": {"phi1_deg": 6.0}})"));
  EXPECT_NEAR(c[0].relative_change(), 0.05, 1e-15);   // phi1 5.25 deg
  EXPECT_NEAR(c[3].relative_change(), 0.1, 1e-15);    // k2 0.55
  EXPECT_NEAR(c[5].relative_change(), 0.005, 1e-12);  // x0 +0.5%
  EXPECT_NEAR(c[7].relative_change(), 0.02, 1e-12);   // x0 +2%
}

}  // namespace
}  // namespace rocksph
