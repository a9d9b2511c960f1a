// The nonlocal onset's average (solver/nonlocal_average.cpp): the Gaussian weight cut off at l, a
// uniform stress its own average everywhere (the normalisation), a linear field exact in the
// interior (the weights are symmetric), a spike seen with the weight of its offsets and nowhere past l.
#include "solver/nonlocal_average.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace rocksph {
namespace {

std::vector<double> stress_field(int nx, int ny, double (*f)(int col, int row)) {
  std::vector<double> s(3 * static_cast<std::size_t>(nx) * ny);
  for (int i = 0; i < nx * ny; ++i) {
    const double v = f(i % nx, i / nx);
    s[3 * i] = v, s[3 * i + 1] = -2 * v, s[3 * i + 2] = 0.5 * v;
  }
  return s;
}

// Both sums of the average, as the solver runs them (every row sum before any column sum).
std::vector<Stress2> averages(const NonlocalAverage& a, int n, const std::vector<double>& s) {
  std::vector<double> rows(3 * static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) a.row_sum(i, s.data(), &rows[3 * i]);
  std::vector<Stress2> out;
  for (int i = 0; i < n; ++i) out.push_back(a.average(i, rows.data()));
  return out;
}

TEST(NonlocalAverage, TheWeightIsGaussianAndZeroPastL) {
  EXPECT_EQ(nonlocal_weight(0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(nonlocal_weight(1.0, 2.0), std::exp(-1.0));   // 2x/l = 1
  EXPECT_DOUBLE_EQ(nonlocal_weight(-2.0, 2.0), std::exp(-4.0));  // at l, 1.8%
  EXPECT_EQ(nonlocal_weight(2.0001, 2.0), 0.0);
  EXPECT_EQ(NonlocalAverage(20, 20, 1e-3, 3e-3).reach(), 3);
  EXPECT_EQ(NonlocalAverage(20, 20, 1e-3, 2.9e-3).reach(), 2);
  EXPECT_EQ(NonlocalAverage(20, 20, 1e-3, 0.5e-3).reach(), 0);  // below one spacing: itself
}

TEST(NonlocalAverage, AUniformStressIsItsOwnAverageEverywhere) {
  const int nx = 17, ny = 23;
  const NonlocalAverage a(nx, ny, 1e-3, 3.7e-3);
  const auto avg = averages(a, nx * ny, stress_field(nx, ny, [](int, int) { return -41.3e6; }));
  for (int i = 0; i < nx * ny; ++i) {
    EXPECT_NEAR(avg[i].sx, -41.3e6, 1e-14 * 41.3e6) << i;
    EXPECT_NEAR(avg[i].sy, 82.6e6, 1e-14 * 82.6e6) << i;
    EXPECT_NEAR(avg[i].txy, -20.65e6, 1e-14 * 20.65e6) << i;
  }
  EXPECT_GT(a.norm(11 * nx + 8), a.norm(0));  // the corner has a quarter of the weights and its axes
}

TEST(NonlocalAverage, ALinearFieldIsExactInTheInterior) {
  const int nx = 21, ny = 21;
  const NonlocalAverage a(nx, ny, 1e-3, 3.5e-3);
  const auto avg = averages(a, nx * ny, stress_field(nx, ny, [](int col, int row) { return 1e6 * (3.0 * col - 2.0 * row + 5.0); }));
  EXPECT_NEAR(avg[10 * nx + 10].sx, 1e6 * (30.0 - 20.0 + 5.0), 1e-6);
  // At a face the average leans inwards: the field rises with col, so at col 0 it lies above s.
  EXPECT_GT(avg[10 * nx].sx, 1e6 * (0.0 - 20.0 + 5.0));
}

// A spike at one particle reaches the particles whose offsets are both within l, with the product
// of the two axes' weights, over the receiving particle's own sum of weights.
TEST(NonlocalAverage, ASpikeIsSeenWithTheWeightOfItsOffsets) {
  const int nx = 15, ny = 15, centre = 7 * nx + 7;
  const double l = 2.5e-3, dx = 1e-3;
  const NonlocalAverage a(nx, ny, dx, l);
  std::vector<double> s(3 * nx * ny, 0.0);
  s[3 * centre] = 1.0;
  const auto avg = averages(a, nx * ny, s);
  for (int i = 0; i < nx * ny; ++i) {
    const double dcol = i % nx - 7, drow = i / nx - 7;
    const double expected = nonlocal_weight(dcol * dx, l) * nonlocal_weight(drow * dx, l) / a.norm(i);
    EXPECT_NEAR(avg[i].sx, expected, 1e-15) << i;
    if (std::abs(dcol) > 2 || std::abs(drow) > 2) {
      EXPECT_EQ(avg[i].sx, 0.0) << i;
    }
  }
}

}  // namespace
}  // namespace rocksph
