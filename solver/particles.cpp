#include "solver/particles.hpp"

namespace rocksph {

void Particles::resize(std::size_t n) {
  for (auto* v : {&x, &y, &x0, &y0, &vx, &vy, &rho, &sxx, &syy, &sxy, &cohesion}) v->assign(n, 0.0);
  state.assign(n, FailureState::intact);
  fail_step.assign(n, -1);
}

}  // namespace rocksph
