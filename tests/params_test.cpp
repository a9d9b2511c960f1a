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

TEST(Params, SchemeShapes) {
  EXPECT_EQ(scheme_shape(1), 2.5);
  EXPECT_EQ(scheme_shape(4), 5.0);
  EXPECT_THROW(scheme_shape(5), InputError);
}

}  // namespace rocksph
