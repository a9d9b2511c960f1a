#include "solver/params.hpp"

#include <gtest/gtest.h>

namespace rocksph {

TEST(Params, PaperDefaultsAreValid) { EXPECT_NO_THROW(validate(RunParams{})); }

TEST(Params, ElasticConstantsMatchSpec) {
  Elastic e{Material{}};
  EXPECT_NEAR(e.lambda, 14.42e9, 0.01e9);
  EXPECT_NEAR(e.shear, 9.615e9, 0.001e9);
  EXPECT_NEAR(e.p_wave, 3530.0, 1.0);
  EXPECT_NEAR(e.bar_modulus, 27.47e9, 0.01e9);
}

TEST(Params, BadFieldsAreNamed) {
  RunParams p;
  p.geometry.dx = -1e-3;
  try {
    validate(p);
    FAIL() << "negative spacing accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "geometry.dx");
  }
  RunParams q;
  q.numerics.dt = 1e-6;  // c_p dt / h = 2.9 > 1
  try {
    validate(q);
    FAIL() << "unstable time step accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field, "numerics.dt");
    EXPECT_NE(std::string(e.what()).find("stability limit"), std::string::npos);
  }
  RunParams r;
  r.geometry.width = 0.0505;  // 50.5 spacings
  EXPECT_THROW(validate(r), InputError);
}

TEST(Params, InputErrorKeepsFieldAndReasonApart) {
  const InputError e("numerics.steps", "must lie in [0, 1e8]");
  EXPECT_EQ(e.field, "numerics.steps");
  EXPECT_EQ(e.reason, "must lie in [0, 1e8]");
  EXPECT_STREQ(e.what(), "numerics.steps: must lie in [0, 1e8]");
  const InputError moved = e.refiled("--steps");
  EXPECT_EQ(moved.field, "--steps");
  EXPECT_EQ(moved.reason, e.reason);
  EXPECT_STREQ(moved.what(), "--steps: must lie in [0, 1e8]");
  // A reason that itself holds ": " is kept whole (no parsing of what()).
  const InputError nested = InputError("x", "a: b").refiled("result.x");
  EXPECT_STREQ(nested.what(), "result.x: a: b");
  EXPECT_STREQ(InputError("", "bad line").what(), ": bad line");
}

}  // namespace rocksph

namespace rocksph {
namespace {

std::string error_of(const RunParams& p) {
  try {
    validate(p);
  } catch (const InputError& e) {
    return e.field + " | " + e.what();
  }
  return "(accepted)";
}

TEST(Params, CountsBeyondAnIntAreRefusedNotWrapped) {
  RunParams p;
  p.geometry.width = 4294967.296;  // 2^32 spacings of 1 mm: an int would wrap to 0
  p.geometry.height = 0.003;
  EXPECT_EQ(error_of(p).rfind("geometry.width | ", 0), 0u) << error_of(p);
  p.geometry.width = 0.003;
  p.geometry.height = 1e300;
  EXPECT_EQ(error_of(p).rfind("geometry.height | ", 0), 0u) << error_of(p);
}

TEST(Params, ASpecimenBeyondMemoryIsRefusedBeforeAllocating) {
  RunParams p;
  p.geometry.width = 1.1;
  p.geometry.height = 1.0;
  p.geometry.dx = 1e-4;  // 110 million particles, ~113 GB
  p.numerics.dt = 1e-8;
  set_memory_limit(0);
  const std::uint64_t phys = memory_limit();
  ASSERT_GT(phys, 0u);
  if (phys < 110000000ull * kBytesPerParticle) {
    const std::string got = error_of(p);
    EXPECT_EQ(got.rfind("geometry | ", 0), 0u) << got;
    EXPECT_NE(got.find("110000000 particles"), std::string::npos) << got;
    EXPECT_NE(got.find("machine's memory"), std::string::npos) << got;
  }
  // A limit set by --max-memory: the paper's 5,000 particles need ~5 MB.
  set_memory_limit(1 << 20);
  const std::string got = error_of(RunParams{});
  EXPECT_EQ(got.rfind("geometry | ", 0), 0u) << got;
  EXPECT_NE(got.find("--max-memory"), std::string::npos) << got;
  set_memory_limit(8 << 20);
  EXPECT_EQ(error_of(RunParams{}), "(accepted)");
  set_memory_limit(0);
}

TEST(Params, WeibullShapeIsBoundedByTheGeneratorsRange) {
  Heterogeneity h;
  // x0 = 33 MPa: the smallest cohesion x0 (2^-32)^(1/m) underflows below m = 22.18 / (708.4 + 17.3)
  // (one unit of log of margin: 22.18 / 724.4 = 0.0306).
  EXPECT_NEAR(min_weibull_shape(h), 0.0306, 0.0005);
  RunParams p;
  for (double m : {0.003, 0.01, 0.03}) {
    p.heterogeneity.weibull_m = m;
    EXPECT_EQ(error_of(p).rfind("heterogeneity.weibull_m | ", 0), 0u) << m << ": " << error_of(p);
  }
  p.heterogeneity.weibull_m = 0.031;
  EXPECT_EQ(error_of(p), "(accepted)");
  // Mean-matched: Gamma(1 + 1/m) overflows (GSL would abort) long before; refused by name.
  p.heterogeneity.mean_matched = true;
  p.heterogeneity.weibull_m = 0.004;
  EXPECT_EQ(error_of(p).rfind("heterogeneity.weibull_m | ", 0), 0u) << error_of(p);
  // A uniform cohesion needs no Weibull draw: m is not bounded then.
  p.heterogeneity.mean_matched = false;
  p.heterogeneity.weibull_m = 0.003;
  p.heterogeneity.uniform_cohesion = 30e6;
  EXPECT_EQ(error_of(p), "(accepted)");
}

}  // namespace
}  // namespace rocksph
