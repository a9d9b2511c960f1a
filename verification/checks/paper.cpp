#include "verification/checks/paper.hpp"

#include <stdexcept>

#include "verification/documents/format.hpp"

namespace rocksph {

namespace {

constexpr double kShapes[kPaperSchemes] = {2.5, 3.0, 4.0, 5.0};

std::string change(double first, double last, const char* pattern, std::string_view arrow) {
  return printf_text(pattern, first) + std::string(arrow) + printf_text(pattern, last);
}

const PaperTable1Row& first_row() { return paper_table1().front(); }
const PaperTable1Row& last_row() { return paper_table1().back(); }

}  // namespace

double scheme_shape(int scheme) {
  if (scheme < 1 || scheme > kPaperSchemes)
    throw InputError("scheme", "must be 1, 2, 3 or 4 (m = " + paper_shape_list() + ")");
  return kShapes[scheme - 1];
}

std::string paper_shape_list() {
  std::string s;
  for (int n = 0; n < kPaperSchemes; ++n) s += (n ? ", " : "") + printf_text("%g", kShapes[n]);
  return s;
}

RunParams shape_params(double m, const RunParams& base) {
  RunParams p = base;
  p.heterogeneity.weibull_m = m;
  return p;
}

RunParams scheme_params(int scheme, const RunParams& base) { return shape_params(scheme_shape(scheme), base); }

bool is_paper_specimen(const RunParams& p) {
  const RunParams paper{};
  const LatticeSize a = lattice_size(p.geometry), b = lattice_size(paper.geometry);
  return a.nx * a.ny == b.nx * b.ny && p.numerics.steps == paper.numerics.steps &&
         p.loading.platen_velocity == paper.loading.platen_velocity;
}

const std::vector<PaperTable1Row>& paper_table1() {
  // SPEC.md §9: the text gives the AE of schemes 1 and 4 only.
  static const std::vector<PaperTable1Row> rows = {{1, scheme_shape(1), 318, 1082, 21.6},
                                                   {2, scheme_shape(2), 0, 0, 0},
                                                   {3, scheme_shape(3), 0, 0, 0},
                                                   {4, scheme_shape(4), 105, 491, 9.8}};
  return rows;
}

const PaperTable1Row& paper_table1_row(int scheme) {
  for (const auto& row : paper_table1())
    if (row.scheme == scheme) return row;
  throw std::out_of_range("paper_table1_row: no scheme " + std::to_string(scheme));
}

std::string paper_ae_before_peak_change(std::string_view arrow) {
  return change(first_row().ae_before_peak, last_row().ae_before_peak, "%.0f", arrow);
}
std::string paper_ae_total_change(std::string_view arrow) {
  return change(first_row().ae_final, last_row().ae_final, "%.0f", arrow);
}
std::string paper_ae_percent_change(std::string_view arrow) {
  return change(first_row().ae_percent, last_row().ae_percent, "%.1f%%", arrow);
}

const std::vector<PaperTrend>& paper_trends() {
  static const std::vector<PaperTrend> t = {
      {"peak_stress_rises", "peak_stress_MPa", +1, true, "peak sigma_c rises with m", "rises (values not in the text)", ""},
      {"peak_strain_rises", "peak_strain", +1, true, "peak strain eps_c rises with m", "rises (values not in the text)", ""},
      {"ae_before_peak_falls", "ae_before_peak", -1, true, "AE before the peak falls with m",
       paper_ae_before_peak_change(" -> "), ""},
      {"ae_total_falls", "ae_total", -1, true, "final AE falls with m",
       paper_ae_total_change(" -> ") + " (" + paper_ae_percent_change(" -> ") + ")", ""},
      {"ae_rate_max_rises", "ae_rate_max", +1, true, "the maximum AE rate rises with m", "rises", ""},
      {"ae_rate_max_after_peak", "rate_max_after_peak_strain", +1, false,
       "the maximum AE rate comes after the peak (in each scheme)", "after the peak in every scheme", "all after"},
      {"pre_peak_share_order", "pre_peak_ae_share", 0, true,
       "before the peak, the share of the final AE is largest for scheme " + std::to_string(kPaperPrePeakShareLargest) +
           ", smallest for scheme " + std::to_string(kPaperPrePeakShareSmallest),
       "largest " + std::to_string(kPaperPrePeakShareLargest) + ", smallest " + std::to_string(kPaperPrePeakShareSmallest),
       ""},
      {"scatter_outside_band_falls", "band_outside_share", -1, true,
       "fewer failed particles outside the main shear band as m rises", "more scattered failure the smaller m",
       "fewer failed particles outside the main band as m rises"},
  };
  return t;
}

const PaperTrend& paper_trend(std::string_view name) {
  for (const auto& t : paper_trends())
    if (t.name == name) return t;
  throw std::out_of_range("paper_trend: no trend " + std::string(name));
}

}  // namespace rocksph
