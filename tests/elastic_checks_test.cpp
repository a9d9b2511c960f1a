// The elastic checks pass on the solver as built and fail on a solver broken on purpose: each
// check can fail. Shortened loading (3000 steps, eps_a to 0.9e-3) to keep the suite fast.
#include "verification/checks/elastic_checks.hpp"

#include <gtest/gtest.h>

#include <map>

namespace rocksph {

namespace {
RunParams shortened() {
  RunParams p;
  p.numerics.steps = 3000;
  return p;
}
std::map<std::string, Check> by_name(const std::vector<Check>& checks) {
  std::map<std::string, Check> m;
  for (const auto& c : checks) m[c.name] = c;
  return m;
}
const char* const wave_and_modulus[] = {"p_wave_speed", "bar_wave_speed", "elastic_modulus"};
}  // namespace

TEST(ElasticChecks, PassOnTheSolverAsBuilt) {
  const auto checks = by_name(elastic_checks(1, shortened()));
  for (const char* name : wave_and_modulus) {
    ASSERT_TRUE(checks.count(name)) << name;
    EXPECT_TRUE(checks.at(name).pass) << name << ": measured " << checks.at(name).measured << ", expected "
                                      << checks.at(name).expected << " +- " << checks.at(name).tolerance;
  }
}

TEST(ElasticChecks, FailOnAWrongModulus) {
  RunParams broken = shortened();
  broken.material.youngs *= 1.2;  // the solver 20% stiffer than the checks expect
  const auto checks = by_name(elastic_checks(1, shortened(), &broken));
  for (const char* name : wave_and_modulus) EXPECT_FALSE(checks.at(name).pass) << name << " passed a wrong modulus";
}

TEST(ElasticChecks, FailOnAWrongSmoothingLength) {
  RunParams broken = shortened();
  broken.geometry.h_over_dx = 1.6;  // another kernel scale: another lattice factor than SPEC.md's 0.9452
  const auto checks = by_name(elastic_checks(1, shortened(), &broken));
  EXPECT_FALSE(checks.at("p_wave_speed").pass) << "measured " << checks.at("p_wave_speed").measured;
}

}  // namespace rocksph
