// The paper's numbers in verification/checks/paper.hpp against what SPEC.md §2 and §9 state, and the
// parameters of a scheme built from them: a typo in the one home of a paper value fails here.
#include "verification/checks/paper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "verification/documents/format.hpp"

namespace rocksph {
namespace {

// SPEC.md §2: "Weibull shape m = 2.5, 3, 4, 5 → schemes 1-4".
TEST(Paper, SchemeShapes) {
  EXPECT_EQ(scheme_shape(1), 2.5);
  EXPECT_EQ(scheme_shape(2), 3.0);
  EXPECT_EQ(scheme_shape(3), 4.0);
  EXPECT_EQ(scheme_shape(4), 5.0);
  EXPECT_THROW(scheme_shape(0), InputError);
  EXPECT_THROW(scheme_shape(5), InputError);
  EXPECT_EQ(paper_shape_list(), "2.5, 3, 4, 5");
  try {
    scheme_shape(5);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "scheme: must be 1, 2, 3 or 4 (m = 2.5, 3, 4, 5)");
  }
}

// SPEC.md §2: "φ0 = 30°, φ1 = 5°, k1 = 1/1.8, k2 = 1/2", "E = 25 GPa, ν = 0.3", 2700 kg/m^3.
TEST(Paper, MaterialIsTheSolversDefault) {
  const Material m = paper_material();
  EXPECT_EQ(m.phi0_deg, 30.0);
  EXPECT_EQ(m.phi1_deg, 5.0);
  EXPECT_EQ(m.k1, 1.0 / 1.8);
  EXPECT_EQ(m.k2, 0.5);
  EXPECT_EQ(m.youngs, 25.0e9);
  EXPECT_EQ(m.poisson, 0.3);
  EXPECT_EQ(m.density, 2700.0);
}

// SPEC.md §9: "AE before the peak falls 318 → 105; final AE falls 1082 → 491 (21.6% → 9.8% of the
// particles)", for schemes 1 and 4; the text gives no values for schemes 2 and 3.
TEST(Paper, Table1AsSpecSection9States) {
  const auto& t = paper_table1();
  ASSERT_EQ(t.size(), 4u);
  EXPECT_EQ(paper_table1_row(1).ae_before_peak, 318);
  EXPECT_EQ(paper_table1_row(4).ae_before_peak, 105);
  EXPECT_EQ(paper_table1_row(1).ae_final, 1082);
  EXPECT_EQ(paper_table1_row(4).ae_final, 491);
  EXPECT_EQ(paper_table1_row(1).ae_percent, 21.6);
  EXPECT_EQ(paper_table1_row(4).ae_percent, 9.8);
  for (int n : {2, 3}) {
    EXPECT_EQ(paper_table1_row(n).ae_before_peak, 0) << n;
    EXPECT_EQ(paper_table1_row(n).ae_final, 0) << n;
  }
  for (int n = 1; n <= kPaperSchemes; ++n) EXPECT_EQ(paper_table1_row(n).m, scheme_shape(n)) << n;
  EXPECT_THROW(paper_table1_row(5), std::out_of_range);
  EXPECT_EQ(paper_ae_before_peak_change(" -> "), "318 -> 105");
  EXPECT_EQ(paper_ae_total_change(" → "), "1082 → 491");
  EXPECT_EQ(paper_ae_percent_change(" -> "), "21.6% -> 9.8%");
}

// SPEC.md §9: σ_c, ε_c and the maximum AE rate rise with m, the AE counts fall, the maximum rate
// comes after the peak, the pre-peak share is largest for scheme 2 and smallest for scheme 4, and
// the scatter outside the main band falls as m rises.
TEST(Paper, TrendsAndTheirDirections) {
  EXPECT_EQ(paper_trend("peak_stress_rises").direction, +1);
  EXPECT_EQ(paper_trend("peak_strain_rises").direction, +1);
  EXPECT_EQ(paper_trend("ae_rate_max_rises").direction, +1);
  EXPECT_EQ(paper_trend("ae_before_peak_falls").direction, -1);
  EXPECT_EQ(paper_trend("ae_total_falls").direction, -1);
  EXPECT_EQ(paper_trend("scatter_outside_band_falls").direction, -1);
  EXPECT_FALSE(paper_trend("ae_rate_max_after_peak").across_schemes);
  EXPECT_EQ(paper_trend("pre_peak_share_order").direction, 0);
  EXPECT_EQ(kPaperPrePeakShareLargest, 2);
  EXPECT_EQ(kPaperPrePeakShareSmallest, 4);
  EXPECT_EQ(paper_trend("ae_before_peak_falls").paper, "318 -> 105");
  EXPECT_EQ(paper_trend("ae_total_falls").paper, "1082 -> 491 (21.6% -> 9.8%)");
  EXPECT_EQ(paper_trend("pre_peak_share_order").paper, "largest 2, smallest 4");
  EXPECT_EQ(paper_trend("ae_rate_max_after_peak").quoted_in_check(), "all after");
  EXPECT_EQ(paper_trend("ae_total_falls").quoted_in_check(), paper_trend("ae_total_falls").paper);
  EXPECT_THROW(paper_trend("no_such_trend"), std::out_of_range);
  // Each name appears once.
  for (std::size_t i = 0; i < paper_trends().size(); ++i)
    for (std::size_t j = i + 1; j < paper_trends().size(); ++j)
      EXPECT_NE(paper_trends()[i].name, paper_trends()[j].name);
}

TEST(Paper, SchemeParamsChangeOnlyTheShape) {
  RunParams base;
  base.numerics.steps = 123;
  base.heterogeneity.seed = 7;
  const RunParams p = scheme_params(4, base);
  EXPECT_EQ(p.heterogeneity.weibull_m, 5.0);
  EXPECT_EQ(p.numerics.steps, 123);
  EXPECT_EQ(p.heterogeneity.seed, 7u);
  EXPECT_EQ(scheme_params(1).heterogeneity.weibull_m, 2.5);
  EXPECT_EQ(scheme_params(1).numerics.steps, RunParams{}.numerics.steps);
  EXPECT_EQ(shape_params(3.7, base).heterogeneity.weibull_m, 3.7);
  EXPECT_THROW(scheme_params(0), InputError);
}

TEST(Format, PatternsAndNonFiniteValues) {
  EXPECT_EQ(format_number(1.23456, "%.3f"), "1.235");
  EXPECT_EQ(format_number(-std::nan(""), "%g"), "nan");  // printf would write "-nan"
  EXPECT_EQ(format_number(INFINITY, "%g"), "inf");
  EXPECT_EQ(format_number(INFINITY, "%.2f", "–"), "–");
  EXPECT_EQ(format_number(std::nan(""), "%.2f", "-"), "-");
  EXPECT_EQ(format_number(2.5, "%+.2f", "-"), "+2.50");
  EXPECT_EQ(printf_text("%d of %s", 3, "four"), "3 of four");
  EXPECT_EQ(printf_text("%0300d", 1).size(), 300u);  // longer than any fixed buffer
  EXPECT_EQ(short_number(2.5), "2.5");
  EXPECT_EQ(short_number(3.0), "3");
  EXPECT_EQ(short_number(0.1), "0.1");
  EXPECT_EQ(fixed(28.2, 2), "28.20");
  EXPECT_EQ(fixed(1.0, 0), "1");
}

}  // namespace
}  // namespace rocksph
