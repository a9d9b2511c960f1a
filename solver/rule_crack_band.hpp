#pragma once
// The paper's drop with a crack band's strength (Bažant & Oh 1983, "Crack band theory for fracture
// of concrete", Materials and Structures 16:155-177; the sudden-drop form of Bažant & Cedolin 1979,
// J. Eng. Mech. Div. 105:297-315). Derivation and limits: docs/failure-rules.md, "crack_band".
//
// Why: an instantaneous drop releases w(σ) − w(σ') per unit volume, a density fixed by the
// strength, so the energy a failing band releases per unit crack length is that density times the
// band's width. In SPH the band's width follows the smoothing length h, not dx ("SPH as a nonlocal
// regularisation method", CMAME 277:281-304, 2014), so with the paper's rule the fracture energy
// G_f of the specimen shrinks with h under refinement. The crack band keeps it: every particle's
// strength is its drawn cohesion scaled by λ = sqrt(h0 / h), h0 = material.band_h the smoothing
// length at which the drawn cohesion is the strength. The map is homogeneous of degree 1 in
// (stress, cohesion), the energy density of degree 2, so a drop from a stress λσ releases λ² times
// the energy density of the paper's drop from σ, and per unit crack length (× h) the same energy
// at every h: G_f = (w(σ) − w(σ')) h0, a property of the rock, not of the lattice.
//
// At h = h0 (the paper's 1 mm lattice at h/dx = 1.2 with the default h0 = 1.2 mm) λ is 1 and the
// rule is the paper's bit for bit. What it does not regularise: the onset in a uniform stress,
// which rises with λ; the rule corrects the propagation of bands (the energy), as the crack band does.
#include "solver/failure_rule.hpp"

namespace rocksph {

FailureRuleInfo crack_band_rule();

// λ = sqrt(band_h / h) for these parameters, exactly 1 where h is band_h to rounding (1e-12).
double crack_band_scale(const RunParams& p);

}  // namespace rocksph
