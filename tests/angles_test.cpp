#include "solver/angles.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace rocksph {
namespace {

// The solver's formula, bit for bit: the goldens were blessed with it.
TEST(Angles, RadiansIsTheSolversFormula) {
  for (double deg : {30.0, 5.0, 6.0, 89.0, 0.1, 45.0})
    EXPECT_EQ(radians(deg), deg * std::numbers::pi / 180.0) << deg;
  EXPECT_EQ(radians(180.0), std::numbers::pi);
  EXPECT_EQ(radians(0.0), 0.0);
  static_assert(radians(90.0) == std::numbers::pi / 2);
}

}  // namespace
}  // namespace rocksph
