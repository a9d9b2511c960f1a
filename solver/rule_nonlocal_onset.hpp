#pragma once
// The paper's drop with a nonlocal onset (Pijaudier-Cabot & Bažant 1987, "Nonlocal damage theory",
// J. Eng. Mech. 113:1512-1533; the review: Bažant & Jirásek 2002, J. Eng. Mech. 128:1119-1149).
// Derivation and limits: docs/failure-rules.md, "nonlocal_onset".
//
// Why: the paper's rule judges each particle's onset on its own stress, so a failure raises the
// stress of its neighbours at the scale of the lattice and the failed zone's width, the AE count
// and σ_c follow dx (the solution-verification study). A nonlocal criterion judges the onset of an
// intact particle on an average over a fixed radius ℓ = material.onset_length, a length of the
// rock, with the particle's own strength; the drop itself and everything after failure (the
// residual surface, the mode change, the cap) stay local and the paper's. Stress concentrations
// narrower than ℓ then do not start a failure, so the failing zone's width is set by ℓ, not dx.
//
// What is averaged is the effective stress C : ε (continuum damage mechanics' stress of the
// undamaged material at the particle's strain; C is uniform here, so it is C of the averaged
// strain): the variable of the nonlocal models that regularise (Pijaudier-Cabot & Bažant average
// the strain-driven damage variable, not the stress; Bažant & Jirásek 2002). While a particle is
// intact it is its stress; after its drop it goes on growing with its strain. Averaging the stress
// itself was tried first and fails: a dropped particle lowers its neighbours' averages, failures
// shield each other, and in the objectivity study every run at dx <= 1 mm was still loading at the
// end of the paper's loading (docs/failure-rules.md).
//
// The average is over the reference lattice (a total-Lagrangian average: strains stay below a few
// per cent), with the Gaussian weight of Pijaudier-Cabot & Bažant, exp(−(2r/ℓ)²) cut off at ℓ per
// axis, normalised by the weights of the particles the specimen has (so a uniform field averages
// to itself, at the faces too: solver/nonlocal_average.hpp). The solver integrates the effective
// stress and computes the average; the map here is pure: it gets the particle's stress and the
// average. With the average equal to the stress (ℓ below one spacing, every particle intact until
// its own drop) the rule is the paper's bit for bit.
#include "solver/failure_rule.hpp"

namespace rocksph {

FailureRuleInfo nonlocal_onset_rule();

}  // namespace rocksph
