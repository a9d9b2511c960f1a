#pragma once
// The complete brittle drop: a failed particle keeps no cohesion and no tensile strength, only
// friction, as a broken bond of a bonded-particle model keeps only a frictional contact (Potyondy &
// Cundall 2004, "A bonded-particle model for rock", Int. J. Rock Mech. Min. Sci. 41:1329-1364) and as
// the residual envelope of broken rock with zero residual cohesion. Derivation: docs/failure-rules.md.
//
// Compression-positive centre C, Mohr radius r. The onset is the paper's (SPEC.md §5, Eqs. 5 and 10,
// intact surface unchanged). The failed surfaces pass through the origin instead of the apex:
//   tensile-failed: R(C) = min((Rt + C) sinφ0, C)   (σ3 >= 0: no tension left)
//   shear-failed:   R(C) = min(C sinφ1, C) = C sinφ1 for C >= 0
// The drop holds the mean stress and scales the deviator onto R(C), as the paper's; where R(C) < 0
// (a tensile in-plane mean, C < 0) no stress but zero is admissible: σ = 0 (the edge cap).
#include "solver/failure_rule.hpp"

namespace rocksph {

FailureRuleInfo cohesionless_rule();

}  // namespace rocksph
