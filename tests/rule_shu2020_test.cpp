// The paper's rule through the family's interface (solver/rule_shu2020.cpp).
#include "solver/rule_shu2020.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

namespace rocksph {
namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// The paper's rule through the interface is the map the solver called before the family existed.
TEST(RuleShu2020, IsTheStressDropMapBitForBit) {
  const auto rule = shu2020_rule().make(RunParams{});
  const Strength m = particle_strength(RunParams{}.material, 30e6);
  for (const Stress2 s : {Stress2{-10e6, -120e6, 7e6}, Stress2{20e6, -5e6, 1e6}, Stress2{40e6, 40e6, 0}})
    for (const FailureState st : {FailureState::intact, FailureState::tensile, FailureState::shear}) {
      const DropResult a = rule->drop(s, m, st), b = stress_drop_unchecked(s, m, st);
      EXPECT_TRUE(same_bits(a.stress.sx, b.stress.sx) && same_bits(a.stress.sy, b.stress.sy) && same_bits(a.stress.txy, b.stress.txy) && a.state == b.state && a.event == b.event && same_bits(a.k, b.k));
    }
}

TEST(RuleShu2020, ItsInvariantIsTheMeanStressAndTheCapIsExempt) {
  const auto rule = shu2020_rule().make(RunParams{});
  const Stress2 before{-10e6, -50e6, 0};
  DropResult after{{-20e6, -40e6, 0}, FailureState::shear, FailureEvent::shear, 0.5, 20e6, 10e6, false};
  EXPECT_TRUE(rule->keeps_invariant(before, after, 1.0));
  after.stress.sx = -21e6;  // the mean moved by 0.5 MPa
  EXPECT_FALSE(rule->keeps_invariant(before, after, 1.0));
  after.capped = true;
  EXPECT_TRUE(rule->keeps_invariant(before, after, 1.0));
}

}  // namespace
}  // namespace rocksph
