// The reproduction report on synthetic four-scheme results (a 10 x 20 lattice): every output exists,
// the figures are PNGs, the HTML is self-contained, Table 1 carries the paper's numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "solver/params.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/golden/golden.hpp"
#include "verification/checks/paper.hpp"
#include "verification/documents/provenance.hpp"
#include "verification/report/report.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A plausible result.json ("rocksph.result/1") for shape m on an nx x ny lattice: elastic rise to a
// peak, a brittle drop, scattered pre-peak failures of weak particles and an inclined shear band after
// the peak. Deterministic.
// The synthetic run's shape: the cohesions (Weibull, shape m), the stress of step k with its peak.
struct SyntheticRun {
  int nx, ny, n, peak;
  double m;
  int steps = 900, every = 20;
  double dx = 1.0, de = 3.0e-6;  // mm; strain per step
  std::vector<double> c;
  SyntheticRun(double m_, int nx_, int ny_) : nx(nx_), ny(ny_), n(nx_ * ny_), peak(500 + static_cast<int>(40 * m_)), m(m_) {
    std::uint64_t s = 2020;
    auto uniform = [&] {
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      return (static_cast<double>(s >> 11) + 0.5) / 9007199254740992.0;
    };
    c.resize(n);
    for (int i = 0; i < n; ++i) c[i] = 33.0 * std::pow(-std::log(1.0 - uniform()), 1.0 / m);
  }
  double sigma(int k) const {
    double e = k * de;
    if (k <= peak) return 27470.0 * e * (1.0 - 0.25 * std::pow(static_cast<double>(k) / peak, 3.0));
    double sp = 27470.0 * peak * de * 0.75;
    return sp * (0.35 + 0.65 * std::exp(-(k - peak) / (30.0 * m)));
  }
};

// Failures as (step, particle), in order: weak particles before the peak, a band (y = 2x + const)
// after it.
std::vector<std::pair<int, int>> synthetic_failures(const SyntheticRun& run) {
  std::vector<std::pair<int, int>> order;
  for (int i = 0; i < run.n; ++i) {
    int row = i / run.nx, col = i % run.nx;
    double d = std::abs(row - 2.0 * col - 1.0) / std::sqrt(5.0);
    int step = -1;
    if (run.c[i] < 33.0 * std::pow(0.25, 1.0 / run.m) * 0.9) step = run.peak - 200 + static_cast<int>(i * 7 % 190);
    else if (d < 1.2)
      step = run.peak + 5 + static_cast<int>((row * 13 + col * 7) % (150 + 10 * static_cast<int>(run.m)));
    if (step >= 0) order.push_back({step, i});
  }
  std::sort(order.begin(), order.end());
  return order;
}

// The events of the failures, the first after the peak tensile; each particle's step and state.
json synthetic_events(const SyntheticRun& run, const std::vector<std::pair<int, int>>& order,
                      std::vector<int>& fail, std::vector<int>& state) {
  json events = json::array();
  bool tensile_done = false;
  for (auto [step, i] : order) {
    fail[i] = step;
    int mode = (!tensile_done && step > run.peak) ? 1 : 2;
    tensile_done = tensile_done || mode == 1;
    state[i] = mode;
    events.push_back({{"particle", i},
                      {"step", step},
                      {"strain", step * run.de},
                      {"mode", mode == 1 ? "tensile" : "shear"},
                      {"cohesion_MPa", run.c[i]}});
  }
  return events;
}

json synthetic_ae(const SyntheticRun& run, const std::vector<std::pair<int, int>>& order, int& rate_max,
                  double& rate_max_strain, int& cum) {
  json ae = {{"bin_steps", 20}, {"step_end", json::array()}, {"strain", json::array()}, {"events", json::array()},
             {"cumulative", json::array()}};
  std::size_t e = 0;
  for (int k = 20; k <= run.steps; k += 20) {
    int count = 0;
    while (e < order.size() && order[e].first <= k) ++count, ++e;
    cum += count;
    if (count > rate_max) rate_max = count, rate_max_strain = k * run.de;
    ae["step_end"].push_back(k);
    ae["strain"].push_back(k * run.de);
    ae["events"].push_back(count);
    ae["cumulative"].push_back(cum);
  }
  return ae;
}

// The final state: a uniform lateral bulge and axial shortening, each particle's state.
json synthetic_final_state(const SyntheticRun& run, const std::vector<int>& fail, const std::vector<int>& state) {
  json fs_ = {{"x_mm", json::array()},  {"y_mm", json::array()},  {"ux_mm", json::array()},
              {"uy_mm", json::array()}, {"state", json::array()}, {"fail_step", json::array()},
              {"sxx_MPa", json::array()}, {"syy_MPa", json::array()}, {"sxy_MPa", json::array()}};
  for (int i = 0; i < run.n; ++i) {
    double x0 = (i % run.nx + 0.5) * run.dx, y0 = (i / run.nx + 0.5) * run.dx;
    double ux = 0.01 * (x0 - run.nx * run.dx / 2) * 0.3, uy = -0.0027 * y0;
    fs_["x_mm"].push_back(x0 + ux);
    fs_["y_mm"].push_back(y0 + uy);
    fs_["ux_mm"].push_back(ux);
    fs_["uy_mm"].push_back(uy);
    fs_["state"].push_back(state[i]);
    fs_["fail_step"].push_back(fail[i]);
    fs_["sxx_MPa"].push_back(0.0);
    fs_["syy_MPa"].push_back(-run.sigma(run.steps));
    fs_["sxy_MPa"].push_back(0.0);
  }
  return fs_;
}

json synthetic_parameters(const SyntheticRun& run) {
  return {
      {"geometry",
       {{"width", run.nx * 1e-3}, {"height", run.ny * 1e-3}, {"dx", 1e-3}, {"h_over_dx", 1.2}, {"skin_over_dx", 1.0}}},
      {"material",
       {{"density", 2700.0}, {"youngs", 25e9}, {"poisson", 0.3}, {"phi0_deg", 30.0}, {"phi1_deg", 5.0}, {"k1", 1.0 / 1.8},
        {"k2", 0.5}, {"failure", true}}},
      {"heterogeneity",
       {{"weibull_m", run.m}, {"weibull_x0", 33e6}, {"mean_matched", false}, {"seed", 2020}, {"uniform_cohesion", 0.0}}},
      {"loading", {{"platen_velocity", 0.2}, {"platen", "frictionless"}}},
      {"numerics", {{"dt", 1.5e-7}, {"steps", run.steps}, {"curve_every", run.every}, {"ae_bin", 20}}}};
}

json synthetic_result(double m, int nx = 10, int ny = 20) {
  const SyntheticRun run(m, nx, ny);
  const auto order = synthetic_failures(run);
  std::vector<int> fail(run.n, -1), state(run.n, 0);
  const json events = synthetic_events(run, order, fail, state);
  json curve = {{"step", json::array()}, {"strain", json::array()}, {"stress_MPa", json::array()}};
  double peak_stress = 0;
  int peak_step = 0;
  for (int k = 0; k <= run.steps; ++k)
    if (run.sigma(k) > peak_stress) peak_stress = run.sigma(k), peak_step = k;
  for (int k = run.every; k <= run.steps; k += run.every) {
    curve["step"].push_back(k);
    curve["strain"].push_back(k * run.de);
    curve["stress_MPa"].push_back(run.sigma(k));
  }
  int cum = 0, rate_max = 0;
  double rate_max_strain = 0;
  const json ae = synthetic_ae(run, order, rate_max, rate_max_strain, cum);
  int before = 0, shear = 0, tens = 0;
  for (auto [step, i] : order) before += step <= peak_step;
  for (int st : state) shear += st == 2, tens += st == 1;
  const double de = run.de;
  json r;
  r["schema"] = "rocksph.result/1";
  r["parameters"] = synthetic_parameters(run);
  r["provenance"] = {{"version", "0.1.0"}, {"git_commit", "synthetic"}, {"compiler", "GNU 12"}, {"cxx_flags", "-O2"},
                     {"build_type", "Release"}, {"date_utc", "2024-01-01T00:00:00Z"}, {"threads", 1}};
  r["summary"] = {{"peak_stress_MPa", peak_stress}, {"peak_strain", peak_step * de}, {"peak_step", peak_step},
                  {"ae_before_peak", before},      {"ae_total", cum},              {"ae_rate_max", rate_max},
                  {"ae_rate_max_strain", rate_max_strain}, {"failed_shear", shear}, {"failed_tensile", tens},
                  {"mode_changes", 0}, {"capped_events", 0}, {"capped_particles", 0}, {"final_strain", run.steps * de},
                  {"fingerprint", "0123456789abcdef"}};
  r["performance"] = {{"wall_seconds", 1.0}, {"particle_steps_per_second", 1e6}, {"threads", 1}};
  r["curve"] = curve;
  r["ae"] = ae;
  r["events"] = events;
  r["cohesion_MPa"] = run.c;
  r["lattice"] = {{"nx", nx}, {"ny", ny}, {"dx_mm", run.dx}};
  r["final_state"] = synthetic_final_state(run, fail, state);
  return r;
}

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("rocksph_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

bool is_png(const fs::path& p) {
  std::string bytes = read_file(p);
  return bytes.size() > 100 && bytes.compare(0, 8, std::string("\x89PNG\r\n\x1a\n", 8)) == 0;
}

ReportInputs four_schemes(const fs::path& dir) {
  ReportInputs in;
  for (int n = 1; n <= 4; ++n) {
    json r = synthetic_result(scheme_shape(n));
    fs::path file = dir / ("result" + std::to_string(n) + ".json");
    write_file_atomic(file, r.dump());
    in.results.push_back({0, r, file});
  }
  in.verify.push_back(make_check("p_wave_speed", 3530, 3528, 10, "m/s", "synthetic"));
  in.verify.push_back(make_check("elastic_modulus", 27.47, 26.0, 0.5, "GPa", "synthetic, failing on purpose"));
  in.trends.push_back(make_check("peak_stress_rises_with_m", 1, 1, 0, "", "synthetic"));
  in.provenance = {{"version", "0.1.0"}, {"git_commit", "synthetic"}, {"date_utc", "2024-01-01T00:00:00Z"}};
  json tol = load_json_file(fs::path(ROCKSPH_SOURCE_DIR) / "reference" / "tolerances.json");
  json golden = make_golden(in.results[3].result, 4, "test");
  json moved = in.results[3].result;
  moved["summary"]["peak_stress_MPa"] = moved["summary"]["peak_stress_MPa"].get<double>() * 1.01;
  in.golden.push_back(compare_to_golden(in.results[3].result, golden, tol));
  in.golden.push_back(compare_to_golden(moved, golden, tol));
  return in;
}

TEST(Report, WritesEveryOutputWithPngFiguresAndTable1) {
  fs::path dir = fresh_dir("report");
  ReportInputs in = four_schemes(dir);
  fs::path extra_png = dir / "extra.png";
  {
    // A figure for an extra section: borrow Fig. 3 of a first report.
    ReportInputs first = in;
    write_report(first, dir / "first");
    fs::copy_file(dir / "first" / "figures" / "fig3_stress_strain.png", extra_png);
  }
  in.extra.push_back({"Ensemble", "Seed spread: **none yet**.\n\n| a | b |\n|---|---|\n| 1 | 2 |\n", {extra_png}});
  fs::path out = dir / "out";
  write_report(in, out);

  for (const char* f : {"report.md", "report.html", "provenance.json"}) {
    ASSERT_TRUE(fs::exists(out / f)) << f;
    EXPECT_GT(fs::file_size(out / f), 0u) << f;
  }
  for (const char* f : {"fig2_cohesion.png", "fig3_stress_strain.png", "fig4_failure_sequence.png",
                        "fig5_failure_maps.png", "fig6_acoustic_emission.png", "extra1_extra.png"}) {
    ASSERT_TRUE(fs::exists(out / "figures" / f)) << f;
    EXPECT_TRUE(is_png(out / "figures" / f)) << f;
  }
  std::string md = read_file(out / "report.md");
  std::string html = read_file(out / "report.html");
  EXPECT_NE(html.find("data:image/png;base64,"), std::string::npos);
  EXPECT_EQ(html.find("src=\"figures/"), std::string::npos) << "every image embedded";
  // Table 1 carries the paper's numbers.
  std::size_t t1 = md.find("## Table 1");
  ASSERT_NE(t1, std::string::npos);
  std::string table = md.substr(t1, md.find("\n\n", md.find("| 4 |", t1)) - t1);
  EXPECT_NE(table.find("| 318 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 1082 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 105 |"), std::string::npos) << table;
  EXPECT_NE(table.find("| 491 |"), std::string::npos) << table;
  EXPECT_NE(table.find("21.6%"), std::string::npos) << table;
  for (const char* fig : {"figures/fig2_cohesion.png", "figures/fig3_stress_strain.png", "figures/fig4_failure_sequence.png",
                          "figures/fig5_failure_maps.png", "figures/fig6_acoustic_emission.png"})
    EXPECT_NE(md.find(std::string("](") + fig + ")"), std::string::npos) << fig;
  // Verdict sections and the failure summary.
  EXPECT_NE(md.find("## Verification checks"), std::string::npos);
  EXPECT_NE(md.find("## Trend checks"), std::string::npos);
  EXPECT_NE(md.find("## Golden comparison"), std::string::npos);
  EXPECT_NE(md.find("## Ensemble"), std::string::npos);
  std::string summary = md.substr(md.find("## Summary of failures"));
  EXPECT_NE(summary.find("elastic_modulus"), std::string::npos) << summary;
  EXPECT_NE(summary.find("summary.peak_stress_MPa"), std::string::npos) << summary;
  EXPECT_EQ(summary.find("p_wave_speed"), std::string::npos) << summary;
  EXPECT_FALSE(report_passes(in));

  // provenance.json: every input and every output but itself and the HTML, with correct hashes.
  json prov = load_json_file(out / "provenance.json");
  EXPECT_EQ(prov["schema"], "rocksph.report-provenance/1");
  ASSERT_EQ(prov["inputs"].size(), 4u);
  EXPECT_EQ(prov["inputs"][0]["sha256"], sha256_file(dir / "result1.json"));
  std::set<std::string> hashed;
  for (const auto& o : prov["outputs"]) {
    hashed.insert(o["path"].get<std::string>());
    EXPECT_EQ(o["sha256"], sha256_file(out / o["path"].get<std::string>())) << o["path"];
  }
  for (const auto& entry : fs::directory_iterator(out / "figures"))
    EXPECT_TRUE(hashed.count("figures/" + entry.path().filename().string())) << entry.path();
  EXPECT_TRUE(hashed.count("report.md"));
  EXPECT_FALSE(hashed.count("report.html"));
  EXPECT_TRUE(prov["not_hashed"].contains("report.html"));
  // No temporary files left behind.
  for (const auto& entry : fs::recursive_directory_iterator(out))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  if (!std::getenv("ROCKSPH_KEEP_TEST_OUTPUT")) fs::remove_all(dir);  // keep it to look at the figures
}

TEST(Report, MissingGnuplotIsAClearError) {
  fs::path dir = fresh_dir("report_nognuplot");
  ReportInputs in = four_schemes(dir);
  ::setenv("ROCKSPH_GNUPLOT", "/nonexistent/gnuplot", 1);
  try {
    write_report(in, dir / "out");
    ADD_FAILURE() << "no error without gnuplot";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot not found"), std::string::npos) << e.what();
  }
  ::unsetenv("ROCKSPH_GNUPLOT");
  EXPECT_FALSE(fs::exists(dir / "out" / "report.md"));
  fs::remove_all(dir);
}

TEST(Report, MalformedResultNamesTheField) {
  fs::path dir = fresh_dir("report_bad");
  ReportInputs in;
  json r = synthetic_result(5.0);
  r["final_state"].erase("fail_step");
  in.results.push_back({4, r, {}});
  try {
    write_report(in, dir / "out");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("final_state.fail_step"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rocksph
