#pragma once
// The drop at constant minor principal stress σ3: the assumption of the classical
// elastic-brittle-plastic analyses (Brown, Bray, Ladanyi & Hoek 1983, "Ground response curves for
// rock tunnels", J. Geotech. Eng. 109(1):15-39: at the elastic-plastic boundary the radial stress,
// the minor principal stress, is continuous, and the major one drops from the peak to the residual
// strength). Derivation: docs/failure-rules.md.
//
// Compression-positive, σ1 >= σ3, C = (σ1 + σ3)/2, r = (σ1 − σ3)/2. The onset and the surfaces are
// the paper's (SPEC.md §5). A circle beyond its state's surface with σ3 >= 0 keeps σ3 and shrinks
// to the circle through σ3 tangent to the residual line r = (Rt + C) sinφ1:
//   r' = (Rt + σ3) sinφ1 / (1 − sinφ1),   C' = σ3 + r',   σ1' = σ3 + 2 r'
// (the cut-off C + Rt1 >= r holds there: it is σ3 >= −Rt1). The principal axes are kept. With σ3 < 0
// (the minor principal stress tensile) the rule is the paper's drop at constant mean stress:
// the classical analyses hold a confining σ3 and say nothing of tension, and holding a tensile σ3
// can raise the elastic energy (docs/failure-rules.md), which no instantaneous drop may do.
#include "solver/failure_rule.hpp"

namespace rocksph {

FailureRuleInfo hold_sigma3_rule();

}  // namespace rocksph
