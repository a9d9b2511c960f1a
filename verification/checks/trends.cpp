#include "verification/checks/trends.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "solver/params.hpp"
#include "verification/documents/format.hpp"
#include "verification/checks/paper.hpp"

namespace rocksph {

namespace {

using nlohmann::json;

double num(const json& r, const char* block, const char* key) { return r.at(block).at(key).get<double>(); }

std::string series(const std::vector<double>& v, int digits) {
  std::string s;
  for (std::size_t k = 0; k < v.size(); ++k) s += (k ? ", " : "") + fixed(v[k], digits);
  return s;
}

// The share of consecutive pairs with v[k+1] > v[k] (rising) or < (falling).
double share(const std::vector<double>& v, bool rising) {
  if (v.size() < 2) return 0;
  int ok = 0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) ok += rising ? v[k + 1] > v[k] : v[k + 1] < v[k];
  return static_cast<double>(ok) / static_cast<double>(v.size() - 1);
}

// Which consecutive AE differences are inside the seed-to-seed noise.
std::string noise_note(const std::vector<double>& v) {
  std::string s;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) {
    const double mean = 0.5 * (v[k] + v[k + 1]);
    if (mean > 0 && std::abs(v[k + 1] - v[k]) < ae_seed_noise * mean)
      s += (s.empty() ? "" : ", ") + std::to_string(k + 1) + "->" + std::to_string(k + 2);
  }
  return s.empty() ? "every step exceeds the +-30% seed noise"
                   : "steps within the +-30% seed-to-seed noise (one field cannot decide them): " + s;
}

// The paper's trend `name` (verification/checks/paper.hpp) on the schemes' values v, in ascending m.
Check trend(const std::string& name, const std::vector<double>& v, int digits, const std::string& extra = "") {
  const PaperTrend& t = paper_trend(name);
  const bool rising = t.direction > 0;
  const double measured = share(v, rising);
  return make_check("trend." + name, 1.0, measured, 0.0, "share",
                    std::string(rising ? "rises" : "falls") + " with m: measured " + series(v, digits) +
                        "; paper: " + t.quoted_in_check() + (extra.empty() ? "" : "; " + extra));
}

// Least-squares slope of the curve over [lo, hi] in strain.
double curve_slope(const json& r, double lo, double hi) {
  const auto& strain = r.at("curve").at("strain");
  const auto& stress = r.at("curve").at("stress_MPa");
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < strain.size(); ++k) {
    const double x = strain[k].get<double>(), y = stress[k].get<double>() * 1e6;
    if (x < lo || x > hi) continue;
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  return n < 3 ? 0.0 : (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

ShearBand main_shear_band(const json& r) {
  const int nx = r.at("lattice").at("nx").get<int>(), ny = r.at("lattice").at("ny").get<int>();
  const auto& state = r.at("final_state").at("state");
  const auto n = static_cast<std::size_t>(nx) * ny;
  std::vector<int> label(n, -1);
  ShearBand band;
  std::vector<std::size_t> best, current, stack;
  for (std::size_t s = 0; s < n; ++s) {
    if (state[s].get<int>() == 0) continue;
    ++band.failed;
    if (label[s] >= 0) continue;
    current.clear();
    stack.assign(1, s);
    label[s] = static_cast<int>(s);
    while (!stack.empty()) {  // flood fill over the 8 lattice neighbours
      const std::size_t i = stack.back();
      stack.pop_back();
      current.push_back(i);
      const int row = static_cast<int>(i) / nx, col = static_cast<int>(i) % nx;
      for (int dr = -1; dr <= 1; ++dr) {
        for (int dc = -1; dc <= 1; ++dc) {
          const int r2 = row + dr, c2 = col + dc;
          if (r2 < 0 || c2 < 0 || r2 >= ny || c2 >= nx) continue;
          const std::size_t j = static_cast<std::size_t>(r2) * nx + c2;
          if (label[j] >= 0 || state[j].get<int>() == 0) continue;
          label[j] = static_cast<int>(s);
          stack.push_back(j);
        }
      }
    }
    if (current.size() > best.size()) best = current;
  }
  band.particles = static_cast<int>(best.size());
  if (best.empty()) return band;
  bool left = false, right = false, bottom = false, top = false;
  double mx = 0, my = 0;
  for (std::size_t i : best) {
    const int row = static_cast<int>(i) / nx, col = static_cast<int>(i) % nx;
    left |= col == 0, right |= col == nx - 1, bottom |= row == 0, top |= row == ny - 1;
    mx += col, my += row;
  }
  mx /= best.size(), my /= best.size();
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (std::size_t i : best) {
    const double dx = static_cast<int>(i) % nx - mx, dy = static_cast<int>(i) / nx - my;
    cov(0, 0) += dx * dx, cov(0, 1) += dx * dy, cov(1, 1) += dy * dy;
  }
  cov(1, 0) = cov(0, 1);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);  // largest eigenvalue last
  double angle = std::atan2(axis.y(), axis.x()) * 180.0 / std::numbers::pi;
  if (angle <= -90) angle += 180;
  if (angle > 90) angle -= 180;
  band.angle_deg = angle;
  band.width_spacings = std::sqrt(12.0 * std::max(0.0, eig.eigenvalues()(0)) / static_cast<double>(best.size()) + 1.0);
  std::vector<std::string> faces;
  if (left) faces.push_back("left");
  if (right) faces.push_back("right");
  if (bottom) faces.push_back("bottom");
  if (top) faces.push_back("top");
  for (std::size_t k = 0; k < faces.size(); ++k) band.faces += (k ? "+" : "") + faces[k];
  band.spans = faces.size() >= 2;
  band.outside_share = band.failed > 0 ? 1.0 - static_cast<double>(band.particles) / band.failed : 0.0;
  return band;
}

std::vector<Check> run_sanity_checks(const json& r, const std::string& label) {
  std::vector<Check> out;
  const auto& s = r.at("summary");
  const int ae_total = s.at("ae_total").get<int>();
  const int failed = s.at("failed_shear").get<int>() + s.at("failed_tensile").get<int>();
  const auto events = static_cast<int>(r.at("events").size());
  const auto particles = static_cast<int>(r.at("cohesion_MPa").size());
  out.push_back(make_check(label + ".ae_equals_failed", ae_total, failed, 0, "particles",
                           "each particle fails once (one AE event): AE total against failed particles"));
  out.push_back(make_check(label + ".ae_equals_events", ae_total, events, 0, "events",
                           "AE total against the events listed in result.json"));
  out.push_back(make_check(label + ".ae_within_particles", 1, ae_total <= particles ? 1 : 0, 0, "bool",
                           "AE total " + std::to_string(ae_total) + " <= " + std::to_string(particles) + " particles"));

  // The pre-peak slope over [0, eps_c/2], against E' times the lattice factor (the elastic_modulus
  // check's expectation, SPEC.md §4). The loading wave (period about 380 steps, 1.1e-4 in strain)
  // biases a slope over so short a window: with failure off, windows [0, 0.6e-3 .. 1e-3] give
  // 25.2-25.6 GPa against 25.97, i.e. up to 3% low; early AE events soften it by 1-2% more.
  RunParams p;
  p.material.youngs = r.at("parameters").at("material").at("youngs").get<double>();
  p.material.poisson = r.at("parameters").at("material").at("poisson").get<double>();
  const bool corrected = r.at("parameters").at("numerics").at("gradient_correction").get<bool>();
  const double e_lattice = Elastic(p.material).bar_modulus * (corrected ? 1.0 : 0.9452);
  const double peak_strain = s.at("peak_strain").get<double>();
  const double pre = curve_slope(r, 0.0, 0.5 * peak_strain);
  out.push_back(make_check(label + ".pre_peak_modulus", e_lattice / 1e9, pre / 1e9, 0.05 * e_lattice / 1e9, "GPa",
                           "slope of sigma_a-eps_a over [0, eps_c/2] against the discretised modulus "
                           "(E' x 0.9452); tolerance 5%: the loading wave biases a short-window slope by up to "
                           "3% (measured with failure off) and early AE events soften it by 1-2%"));
  const double peak = s.at("peak_stress_MPa").get<double>();
  const double bound = 0.945 * Elastic(p.material).bar_modulus * peak_strain / 1e6;
  out.push_back(make_check(label + ".peak_below_elastic_line", 1, peak < bound ? 1 : 0, 0, "bool",
                           "sigma_c = " + fixed(peak, 2) + " MPa < 0.945 E' eps_c = " + fixed(bound, 2) +
                               " MPa (SPEC.md §9: pre-peak hardening bends the curve below the elastic line)"));
  const ShearBand band = main_shear_band(r);
  out.push_back(make_check(label + ".main_band_spans", 1, band.spans ? 1 : 0, 0, "bool",
                           "largest 8-connected cluster of failed particles: " + std::to_string(band.particles) +
                               " of " + std::to_string(band.failed) + ", faces " +
                               (band.faces.empty() ? "none" : band.faces) + ", axis " + fixed(band.angle_deg, 1) +
                               " deg from horizontal (paper: one straight through-going band)"));
  return out;
}

std::vector<Check> trend_checks(const std::vector<json>& results) {
  std::vector<json> rs = results;
  std::sort(rs.begin(), rs.end(), [](const json& a, const json& b) {
    return a.at("parameters").at("heterogeneity").at("weibull_m").get<double>() <
           b.at("parameters").at("heterogeneity").at("weibull_m").get<double>();
  });
  std::vector<double> m, peak, strain, ae_before, ae_total, rate_max, before_share, outside;
  std::vector<std::string> after_peak;
  for (const auto& r : rs) {
    m.push_back(r.at("parameters").at("heterogeneity").at("weibull_m").get<double>());
    peak.push_back(num(r, "summary", "peak_stress_MPa"));
    strain.push_back(num(r, "summary", "peak_strain") * 1e3);
    ae_before.push_back(num(r, "summary", "ae_before_peak"));
    ae_total.push_back(num(r, "summary", "ae_total"));
    rate_max.push_back(num(r, "summary", "ae_rate_max"));
    before_share.push_back(ae_total.back() > 0 ? ae_before.back() / ae_total.back() : 0);
    outside.push_back(main_shear_band(r).outside_share);
    after_peak.push_back(num(r, "summary", "ae_rate_max_strain") > num(r, "summary", "peak_strain") ? "yes" : "no");
  }
  std::vector<Check> out;
  const std::string ms = "m = " + series(m, 1);
  out.push_back(trend("peak_stress_rises", peak, 2, ms + " (MPa)"));
  out.push_back(trend("peak_strain_rises", strain, 3, "x 1e-3"));
  out.push_back(trend("ae_before_peak_falls", ae_before, 0, noise_note(ae_before)));
  out.push_back(trend("ae_total_falls", ae_total, 0, noise_note(ae_total)));
  out.push_back(trend("ae_rate_max_rises", rate_max, 0, noise_note(rate_max)));
  int after = 0;
  std::string flags;
  for (std::size_t k = 0; k < after_peak.size(); ++k) {
    after += after_peak[k] == "yes";
    flags += (k ? ", " : "") + after_peak[k];
  }
  out.push_back(make_check("trend.ae_rate_max_after_peak", 1.0, rs.empty() ? 0.0 : static_cast<double>(after) / rs.size(),
                           0.0, "share", "maximum AE rate after the peak, per scheme: " + flags + "; paper: " +
                                             paper_trend("ae_rate_max_after_peak").quoted_in_check()));
  // Before the peak, the share of the final AE: which scheme has the largest and which the smallest.
  if (before_share.size() == kPaperSchemes) {
    const auto mx = std::max_element(before_share.begin(), before_share.end()) - before_share.begin();
    const auto mn = std::min_element(before_share.begin(), before_share.end()) - before_share.begin();
    const double holds = (mx + 1 == kPaperPrePeakShareLargest) + (mn + 1 == kPaperPrePeakShareSmallest);
    out.push_back(make_check("trend.pre_peak_share_order", 2.0, holds, 0.0, "of 2",
                             "pre-peak share of final AE " + series(before_share, 3) + ": largest scheme " +
                                 std::to_string(mx + 1) + ", smallest scheme " + std::to_string(mn + 1) +
                                 "; paper: " + paper_trend("pre_peak_share_order").quoted_in_check()));
  }
  out.push_back(trend("scatter_outside_band_falls", outside, 3, "share of failed particles outside the largest cluster"));
  return out;
}

bool is_paper_trend(const Check& c) { return c.name.rfind("trend.", 0) == 0; }

}  // namespace rocksph
