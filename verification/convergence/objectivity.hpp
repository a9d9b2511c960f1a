#pragma once
// Is a failure rule mesh-objective (issue 22)? From one solution-verification document per rule
// (rocksph.convergence/1, each with its failure study at fixed h/dx and at fixed h), the verdict
// per rule, refinement path, scheme and quantity named in advance, by objectivity_verdict
// (convergence.hpp): objective when the finest GCI is below 10% and the last refinement's paired
// change is not resolved beyond 10%. The paper's rule is the negative control: its AE count per
// area must come out not objective at fixed h/dx (about 3x per halving, README), or the study has no
// power. Pure: documents in, a document out (rocksph.objectivity/1); `rocksph objectivity` writes it.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace rocksph {

inline constexpr const char* objectivity_schema = "rocksph.objectivity/1";

// The quantities judged, named before the study ran: sigma_c, eps_c, the softening after the peak,
// the energy every drop dissipated per area, the AE energy per area, the clustered AE events per
// area, the b-value, the band's width in mm and in h; and the AE count per area (the control).
const std::vector<std::string>& objectivity_quantities();

struct RuleStudy {
  std::string source;            // where the document was read from, for the record
  nlohmann::ordered_json study;  // rocksph.convergence/1
};

// InputError ("--study", naming the source) when a document is not a convergence study, has no
// failure study, or two documents are of the same rule.
nlohmann::ordered_json objectivity_document(const std::vector<RuleStudy>& studies);

}  // namespace rocksph
