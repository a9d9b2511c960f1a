#pragma once
// The paper (SHU, WANG, ZHAO, BAI 2020) in one place: its four schemes (SPEC.md §2), the AE values
// its text gives (Table 1 of the report) and its trends with their direction and wording (SPEC.md
// §9). Every check, document and report quotes the paper from here. Its material constants are the
// solver's defaults (solver/params.hpp Material, SPEC.md §2): paper_material() names them.
#include <string>
#include <string_view>
#include <vector>

#include "solver/params.hpp"

namespace rocksph {

// The paper's schemes are 1..kPaperSchemes.
inline constexpr int kPaperSchemes = 4;

// The Weibull shape of the paper's scheme n = 1..4 (2.5, 3, 4, 5); throws InputError("scheme")
// otherwise.
double scheme_shape(int scheme);

// The four shapes as a text, "2.5, 3, 4, 5".
std::string paper_shape_list();

// base with the Weibull shape m; base with the shape of the paper's scheme n (throws as
// scheme_shape). Every other parameter is base's: by default the paper's (SPEC.md §2).
RunParams shape_params(double m, const RunParams& base = {});
RunParams scheme_params(int scheme, const RunParams& base = {});

// The paper's material (SPEC.md §2: rho, E, nu, phi0, phi1, k1, k2): the solver's defaults.
inline Material paper_material() { return Material{}; }

// The paper's specimen and loading (SPEC.md §2): 5000 particles (50 x 100 mm at 1 mm), 9000 steps at
// 0.2 m/s. Only for it do AE counts compare with the paper's numbers; elsewhere its trends do.
bool is_paper_specimen(const RunParams& p);

// One scheme's AE values as the paper's text gives them (SPEC.md §9); 0 where the text has none.
struct PaperTable1Row {
  int scheme;
  double m;
  int ae_before_peak;  // 0: not in the text
  int ae_final;        // 0: not in the text
  double ae_percent;   // of the 5000 particles; 0: not in the text
};
const std::vector<PaperTable1Row>& paper_table1();
const PaperTable1Row& paper_table1_row(int scheme);  // throws std::out_of_range

// The change from scheme 1 to scheme 4 as the text gives it, with the arrow given:
// "318 -> 105", "1082 -> 491", "21.6% -> 9.8%".
std::string paper_ae_before_peak_change(std::string_view arrow);
std::string paper_ae_total_change(std::string_view arrow);
std::string paper_ae_percent_change(std::string_view arrow);

// Before the peak, the share of the final AE is largest for this scheme and smallest for that one.
inline constexpr int kPaperPrePeakShareLargest = 2;
inline constexpr int kPaperPrePeakShareSmallest = 4;

// One of the paper's results over the schemes, in the order the checks list them.
struct PaperTrend {
  std::string name;          // the single-field check is "trend." + name
  std::string metric;        // the metric it is measured on (a name of verification/ensemble/metrics.hpp)
  int direction;             // +1 rises with m, -1 falls; 0: an ordering of the schemes, no direction
  bool across_schemes;       // compared between schemes (false: holds within each scheme)
  std::string statement;     // the result in words
  std::string paper;         // the paper's numbers or words, quoted beside a measurement
  std::string check_paper;   // as the single-field check quotes it, when it words it otherwise
  const std::string& quoted_in_check() const { return check_paper.empty() ? paper : check_paper; }
};
const std::vector<PaperTrend>& paper_trends();
const PaperTrend& paper_trend(std::string_view name);  // throws std::out_of_range

}  // namespace rocksph
