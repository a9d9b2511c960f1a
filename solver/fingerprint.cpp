#include "solver/fingerprint.hpp"

#include <cstdio>
#include <cstring>

namespace rocksph {

namespace {
struct Fnv1a {
  std::uint64_t h = 1469598103934665603ull;
  void bytes(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    bytes(v.data(), v.size() * sizeof(T));
  }
};
}  // namespace

std::uint64_t fingerprint(const Particles& p) {
  Fnv1a f;
  for (const auto* v : {&p.x, &p.y, &p.vx, &p.vy, &p.sxx, &p.syy, &p.sxy, &p.rho}) f.vec(*v);
  f.vec(p.state);
  return f.h;
}

std::string fingerprint_hex(std::uint64_t f) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(f));
  return buf;
}

}  // namespace rocksph
