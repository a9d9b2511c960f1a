#include "verification/documents/result_io.hpp"

#include <charconv>
#include <cstdio>
#include <stdexcept>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "solver/fingerprint.hpp"
#include "verification/documents/ae_catalogue_json.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/config.hpp"
#include "verification/documents/result_validation.hpp"

namespace rocksph {

namespace {

// Pa -> MPa by division: 3.1e6 / 1e6 gives 3.1, where 3.1e6 * 1e-6 gives 3.0999999999999996.
constexpr double Pa_per_MPa = 1e6;

// Shortest representation that reads back to the same double.
void append_number(std::string& out, double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  if (ec != std::errc{}) throw std::runtime_error("cannot format a number");
  out.append(buf, end);
}
void append_number(std::string& out, long v) { out += std::to_string(v); }

// One CSV line: the values comma-separated, each as append_number writes it (so a count given as
// long stays an integer).
template <class First, class... Rest>
void append_csv_row(std::string& out, First first, Rest... rest) {
  append_number(out, first);
  ((out += ',', append_number(out, rest)), ...);
  out += '\n';
}

void check_particles(const Particles& p) {
  const std::size_t n = p.size();
  if (n != static_cast<std::size_t>(p.nx) * static_cast<std::size_t>(p.ny))
    throw std::runtime_error("final state: " + std::to_string(n) + " particles, but nx * ny = " +
                             std::to_string(p.nx) + " * " + std::to_string(p.ny));
  for (const auto* v : {&p.y, &p.x0, &p.y0, &p.sxx, &p.syy, &p.sxy, &p.cohesion})
    if (v->size() != n) throw std::runtime_error("final state: particle arrays of different lengths");
  if (p.state.size() != n || p.fail_step.size() != n)
    throw std::runtime_error("final state: particle arrays of different lengths");
}

void pretty(std::string& out, const nlohmann::json& j, int indent) {
  const std::string pad(static_cast<std::size_t>(indent) + 2, ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (const auto& [k, v] : j.items()) {
      if (!first) out += ",\n";
      first = false;
      out += pad + nlohmann::json(k).dump() + ": ";
      pretty(out, v, indent + 2);
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}";
  } else if (j.is_array() && !j.empty() && j.front().is_object()) {
    out += "[\n";
    bool first = true;
    for (const auto& v : j) {
      if (!first) out += ",\n";
      first = false;
      out += pad + v.dump();
    }
    out += "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

// The summary's fields that result.json keeps as the solver does, each under its field's name (ADL
// finds this to_json); result_to_json adds the peak stress in MPa and the fingerprint in hex.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Summary, peak_strain, peak_step, ae_before_peak, ae_total, ae_rate_max,
                                   ae_rate_max_strain, failed_shear, failed_tensile, mode_changes, capped_events,
                                   capped_particles, final_strain)

nlohmann::json result_to_json(const RunResult& r, const nlohmann::json& provenance) {
  const Particles& p = r.final_state;
  check_particles(p);
  const std::size_t n = p.size();
  const Summary& s = r.summary;
  nlohmann::json j;
  j["schema"] = result_schema;
  j["parameters"] = params_to_json(r.params);
  j["provenance"] = provenance;
  nlohmann::json summary = s;
  summary["peak_stress_MPa"] = s.peak_stress / Pa_per_MPa;
  summary["fingerprint"] = fingerprint_hex(s.fingerprint);
  // Energies per metre of thickness (SPEC.md §11); b-values null where the events are too few.
  summary["ae_energy_J_per_m"] = s.ae_energy;
  summary["drop_energy_J_per_m"] = s.drop_energy;
  summary["wall_work_J_per_m"] = s.wall_work;
  summary["energy_residual"] = s.energy_residual;
  summary["ae_clusters"] = s.ae_clusters;
  const BValues& b = r.catalogue.b;
  const nlohmann::json whole = b_value_to_json(b.whole), pre_peak = b_value_to_json(b.pre_peak);
  summary["b_value"] = whole["b"];
  summary["b_value_sigma"] = whole["sigma"];
  summary["b_pre_peak"] = pre_peak["b"];
  summary["b_pre_peak_sigma"] = pre_peak["sigma"];
  j["summary"] = std::move(summary);
  j["performance"] = {{"wall_seconds", r.wall_seconds},
                      {"particle_steps_per_second", r.particle_steps_per_second},
                      {"threads", r.threads}};
  const auto& c = r.curve;
  j["curve"] = {{"step", json_column(c.size(), [&](std::size_t i) { return c[i].step; })},
                {"strain", json_column(c.size(), [&](std::size_t i) { return c[i].strain; })},
                {"stress_MPa", json_column(c.size(), [&](std::size_t i) { return c[i].stress / Pa_per_MPa; })}};
  const auto& a = r.ae;
  j["ae"] = {{"bin_steps", r.params.numerics.ae_bin},
             {"step_end", json_column(a.size(), [&](std::size_t i) { return a[i].step_end; })},
             {"strain", json_column(a.size(), [&](std::size_t i) { return a[i].strain; })},
             {"events", json_column(a.size(), [&](std::size_t i) { return a[i].events; })},
             {"cumulative", json_column(a.size(), [&](std::size_t i) { return a[i].cumulative; })},
             {"energy_J_per_m", json_column(a.size(), [&](std::size_t i) { return a[i].energy; })}};
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : r.events)
    events.push_back({{"particle", e.particle},
                      {"step", e.step},
                      {"strain", e.strain},
                      {"mode", std::string(to_string(e.mode))},
                      {"cohesion_MPa", e.cohesion / Pa_per_MPa},
                      {"energy_J_per_m", e.energy},
                      {"x_mm", e.x * mm_per_m},
                      {"y_mm", e.y * mm_per_m},
                      {"stress_MPa", e.stress / Pa_per_MPa}});
  j["events"] = std::move(events);
  j["energy"] = energy_to_json(r.energy);
  j["ae_catalogue"] = catalogue_to_json(r.catalogue);
  j["cohesion_MPa"] = json_column(n, [&](std::size_t i) { return p.cohesion[i] / Pa_per_MPa; });
  j["lattice"] = {{"nx", p.nx}, {"ny", p.ny}, {"dx_mm", r.params.geometry.dx * mm_per_m}};
  j["final_state"] = {
      {"x_mm", json_column(n, [&](std::size_t i) { return p.x[i] * mm_per_m; })},
      {"y_mm", json_column(n, [&](std::size_t i) { return p.y[i] * mm_per_m; })},
      {"ux_mm", json_column(n, [&](std::size_t i) { return (p.x[i] - p.x0[i]) * mm_per_m; })},
      {"uy_mm", json_column(n, [&](std::size_t i) { return (p.y[i] - p.y0[i]) * mm_per_m; })},
      {"state", json_column(n, [&](std::size_t i) { return static_cast<int>(p.state[i]); })},
      {"fail_step", json_column(n, [&](std::size_t i) { return p.fail_step[i]; })},
      {"sxx_MPa", json_column(n, [&](std::size_t i) { return p.sxx[i] / Pa_per_MPa; })},
      {"syy_MPa", json_column(n, [&](std::size_t i) { return p.syy[i] / Pa_per_MPa; })},
      {"sxy_MPa", json_column(n, [&](std::size_t i) { return p.sxy[i] / Pa_per_MPa; })}};
  return j;
}

std::string result_json_text(const nlohmann::json& result) {
  // Reading order: what a person looks at first comes first.
  static const char* order[] = {"schema", "summary",      "performance", "parameters", "provenance", "lattice",
                                "curve",  "ae",           "events",      "energy",     "ae_catalogue",
                                "cohesion_MPa", "final_state"};
  std::string out = "{\n";
  bool first = true;
  auto emit = [&](const std::string& k, const nlohmann::json& v) {
    if (!first) out += ",\n";
    first = false;
    out += "  " + nlohmann::json(k).dump() + ": ";
    pretty(out, v, 2);
  };
  for (const char* k : order)
    if (auto it = result.find(k); it != result.end()) emit(k, *it);
  for (const auto& [k, v] : result.items()) {
    bool listed = false;
    for (const char* o : order) listed = listed || k == o;
    if (!listed) emit(k, v);
  }
  out += "\n}\n";
  return out;
}

std::string curve_csv(const RunResult& r) {
  std::string out = "step,strain,stress_MPa\n";
  for (const auto& c : r.curve) append_csv_row(out, static_cast<long>(c.step), c.strain, c.stress / Pa_per_MPa);
  return out;
}

std::string ae_csv(const RunResult& r) {
  std::string out = "step_end,strain,events,cumulative,energy_J_per_m\n";
  for (const auto& b : r.ae)
    append_csv_row(out, static_cast<long>(b.step_end), b.strain, static_cast<long>(b.events),
                   static_cast<long>(b.cumulative), b.energy);
  return out;
}

std::vector<std::string> result_files() { return {"result.json", "curve.csv", "ae.csv"}; }

void stage_result(const OutputSet& set, const RunResult& r, const nlohmann::json& provenance) {
  // Build everything first, so that a bad result throws before any file is touched.
  const std::string json = result_json_text(result_to_json(r, provenance));
  const std::string curve = curve_csv(r);
  const std::string ae = ae_csv(r);
  set.write("curve.csv", curve);
  set.write("ae.csv", ae);
  set.write("result.json", json);
}

void write_result(const std::filesystem::path& dir, const RunResult& r, const nlohmann::json& provenance) {
  OutputSet set(dir, result_files());
  stage_result(set, r, provenance);
  set.commit();
}

nlohmann::json read_result(const std::filesystem::path& path) {
  return parse_result(read_file(path, "result"), path);
}

nlohmann::json parse_result(std::string_view text, const std::filesystem::path& path) {
  // As read_json_file(path, "result") parses the file's text; then the one validator of result.json.
  nlohmann::json j = parse_json(text, "result", "in " + path.string());
  try {
    validate_result_json(j);
  } catch (const InputError& e) {
    refuse_result(path, e.field + ": " + e.reason);
  }
  return j;
}

std::string vtk_snapshot(const Particles& p, int step) {
  const std::size_t n = p.size();
  check_particles(p);
  std::string out;
  out.reserve(n * 160 + 512);
  out += "# vtk DataFile Version 3.0\n";
  out += "rocksph particles, step " + std::to_string(step) + ", lengths mm, stresses MPa tension-positive\n";
  out += "ASCII\nDATASET POLYDATA\n";
  out += "POINTS " + std::to_string(n) + " double\n";
  for (std::size_t i = 0; i < n; ++i) {
    append_number(out, p.x[i] * mm_per_m);
    out += ' ';
    append_number(out, p.y[i] * mm_per_m);
    out += " 0\n";
  }
  out += "VERTICES " + std::to_string(n) + " " + std::to_string(2 * n) + "\n";
  for (std::size_t i = 0; i < n; ++i) out += "1 " + std::to_string(i) + "\n";
  out += "POINT_DATA " + std::to_string(n) + "\n";
  out += "VECTORS displacement double\n";
  for (std::size_t i = 0; i < n; ++i) {
    append_number(out, (p.x[i] - p.x0[i]) * mm_per_m);
    out += ' ';
    append_number(out, (p.y[i] - p.y0[i]) * mm_per_m);
    out += " 0\n";
  }
  auto scalars = [&](const char* name, const std::vector<double>& v) {
    out += std::string("SCALARS ") + name + " double 1\nLOOKUP_TABLE default\n";
    for (std::size_t i = 0; i < n; ++i) {
      append_number(out, v[i] / Pa_per_MPa);
      out += '\n';
    }
  };
  scalars("sxx", p.sxx);
  scalars("syy", p.syy);
  scalars("sxy", p.sxy);
  scalars("cohesion", p.cohesion);
  out += "SCALARS state int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out += std::to_string(static_cast<int>(p.state[i])) + "\n";
  out += "SCALARS fail_step int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out += std::to_string(p.fail_step[i]) + "\n";
  return out;
}

}  // namespace rocksph
