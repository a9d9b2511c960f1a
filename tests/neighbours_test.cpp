#include "solver/neighbours.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/params.hpp"
#include "solver/specimen.hpp"

namespace rocksph {

namespace {
RunParams small_neighbours() {
  RunParams p;
  p.geometry.width = 10e-3;
  p.geometry.height = 12e-3;
  return p;
}
}  // namespace

TEST(Neighbours, ListHoldsEveryPairWithinReachInSortedOrder) {
  const RunParams p = small_neighbours();
  const Particles part = make_specimen(p);
  const Walls w{p.geometry.width, p.geometry.height, 0.2, false};
  const double support = 2.4e-3, skin = 1e-3;
  const NeighbourList list = build_neighbours(part, w, BoundaryConfig{true, true, false}, support, skin);
  const auto n = static_cast<std::int32_t>(part.size());
  for (std::int32_t i = 0; i < n; ++i) {
    std::vector<std::int32_t> brute;
    for (std::int32_t j = 0; j < n; ++j) {
      for (int kind : {image_kind(mx_none, my_none), image_kind(mx_none, my_bottom), image_kind(mx_none, my_top)}) {
        if (kind == 0 && j == i) continue;
        const Image g = mirror(kind, part.x[j], part.y[j], 0, 0, w);
        // Images exist only for particles within reach of their wall.
        if (kind == image_kind(mx_none, my_bottom) && part.y[j] >= support + skin) continue;
        if (kind == image_kind(mx_none, my_top) && w.platen_y - part.y[j] >= support + skin) continue;
        if (std::hypot(part.x[i] - g.x, part.y[i] - g.y) < support + skin) brute.push_back(j + kind * n);
      }
    }
    std::sort(brute.begin(), brute.end());
    std::vector<std::int32_t> got(list.entry.begin() + list.offset[i], list.entry.begin() + list.offset[i + 1]);
    EXPECT_EQ(got, brute) << "particle " << i;
  }
}

TEST(Neighbours, RebuildOnlyAfterMovingHalfTheSkin) {
  const RunParams p = small_neighbours();
  Particles part = make_specimen(p);
  Walls w{p.geometry.width, p.geometry.height, 0.2, false};
  const NeighbourList list = build_neighbours(part, w, BoundaryConfig{}, 2.4e-3, 1e-3);
  EXPECT_FALSE(needs_rebuild(list, part, w));
  part.x[5] += 0.49e-3;
  EXPECT_FALSE(needs_rebuild(list, part, w));
  part.x[5] += 0.02e-3;
  EXPECT_TRUE(needs_rebuild(list, part, w));
  part.x[5] -= 0.51e-3;
  w.platen_y -= 0.26e-3;  // a top image moves by twice the platen's displacement
  EXPECT_TRUE(needs_rebuild(list, part, w));
}

TEST(Boundary, MirrorRules) {
  const Walls w{0.05, 0.1, 0.2, false};
  const Image top = mirror(image_kind(mx_none, my_top), 0.01, 0.0995, 0.3, -0.1, w);
  EXPECT_DOUBLE_EQ(top.y, 0.1005);
  EXPECT_DOUBLE_EQ(top.vy, -2 * 0.2 + 0.1);  // the wall's mean velocity is -v
  EXPECT_DOUBLE_EQ(top.vx, 0.3);             // frictionless: tangential velocity kept
  EXPECT_EQ(top.sxy_sign, -1.0);             // and shear stress flipped
  const Walls bonded{0.05, 0.1, 0.2, true};
  const Image tb = mirror(image_kind(mx_none, my_top), 0.01, 0.0995, 0.3, -0.1, bonded);
  EXPECT_DOUBLE_EQ(tb.vx, -0.3);  // no slip
  EXPECT_EQ(tb.sxy_sign, 1.0);    // shear stress copied
  const Image bottom = mirror(image_kind(mx_none, my_bottom), 0.01, 0.0005, 0.3, -0.1, w);
  EXPECT_DOUBLE_EQ(bottom.y, -0.0005);
  EXPECT_DOUBLE_EQ(bottom.vy, 0.1);
  const Image corner = mirror(image_kind(mx_right, my_bottom), 0.0495, 0.0005, 0.3, -0.1, w);
  EXPECT_DOUBLE_EQ(corner.x, 0.0505);
  EXPECT_DOUBLE_EQ(corner.vx, -0.3);
  EXPECT_EQ(corner.sxy_sign, 1.0);  // two mirrors: a half turn keeps tau
}

// The list is bounded: a clump (every particle of a row at one point) gets an error naming the
// particle instead of a quadratic list; a non-finite or exploded position gets one too.
TEST(Neighbours, CandidatesPerParticleAreBounded) {
  const RunParams p = small_neighbours();
  const Walls w{p.geometry.width, p.geometry.height, 0.2, false};
  const double dx = p.geometry.dx, support = 2.4 * dx, skin = 0.4 * dx;
  const Particles part = make_specimen(p);
  const int bound = candidate_bound(support + skin, dx);
  EXPECT_EQ(bound, 182);  // 4 pi (2.8 + 1)^2 = 181.5
  const NeighbourList ok = build_neighbours(part, w, BoundaryConfig{}, support, skin, bound);
  for (std::size_t i = 0; i + 1 < ok.offset.size(); ++i) EXPECT_LE(ok.offset[i + 1] - ok.offset[i], 30);
  RunParams big = p;
  big.geometry.width = big.geometry.height = 20e-3;  // 400 particles
  Particles clump = make_specimen(big);
  const Walls wb{big.geometry.width, big.geometry.height, 0.2, false};
  for (std::size_t i = 100; i < 300; ++i) clump.x[i] = clump.y[i] = 10e-3;  // 200 particles on one point
  try {
    build_neighbours(clump, wb, BoundaryConfig{}, support, skin, bound);
    FAIL() << "no NumericalInstability";
  } catch (const NumericalInstability& e) {
    EXPECT_NE(std::string(e.what()).find("more than 182 neighbour candidates"), std::string::npos) << e.what();
  }
  Particles nan = make_specimen(p);
  nan.vx[3] = nan.x[3] = std::nan("");
  EXPECT_THROW(build_neighbours(nan, w, BoundaryConfig{}, support, skin, bound), NumericalInstability);
  Particles far = make_specimen(p);
  far.x[3] = 1e6;  // a particle 1000 km away would make the grid 1e11 cells
  EXPECT_THROW(build_neighbours(far, w, BoundaryConfig{}, support, skin, bound), NumericalInstability);
}

}  // namespace rocksph
