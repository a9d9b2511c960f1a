#pragma once
// Degrees (the config file, the paper) to radians (the map): the one conversion of the solver's
// angles, so that every run and check meets the same rounded values.
#include <numbers>

namespace rocksph {

constexpr double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

}  // namespace rocksph
