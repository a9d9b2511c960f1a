#pragma once
// A 64-bit FNV-1a hash of the bytes of the final state (positions, velocities, stresses, densities,
// failure states): two runs with equal fingerprints ended bit-identical.
#include <cstdint>
#include <string>

#include "solver/particles.hpp"

namespace rocksph {

std::uint64_t fingerprint(const Particles& p);
std::string fingerprint_hex(std::uint64_t f);  // 16 lowercase hex digits

}  // namespace rocksph
