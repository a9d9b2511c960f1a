#!/usr/bin/env bash
# Mutation testing of the default suite: a fixed list of one-character slips in the
# stress-drop map, the solver, the neighbour list, the trend checks and the golden comparison. Each
# mutant is applied to a scratch copy of the source tree (the working tree is never touched), built
# incrementally in a dedicated build folder, run against the default unit tests (those of ctest -L
# unit, run as one GoogleTest process that stops at the first failure) and the quick command-line
# tests, and reverted. Prints each mutant's fate and the kill rate.
#   scripts/mutate.sh [WORK_DIR] [MUTANT_NUMBER...]   (default WORK_DIR build-mutate; all mutants)
#   ROCKSPH_MUTATE_IN_PLACE_BUILD=build scripts/mutate.sh ...   mutates the working tree itself,
#   built in that existing build folder (each file restored after its mutant and on any exit).
# A mutant is KILLED when a test fails (or times out), SURVIVED when every test passes, and
# STILLBORN when it does not compile (not counted). Mutants marked `equivalent` change no result
# the suite could see, with the reason in the list; they are reported, not counted. Exit 1 when a
# non-equivalent mutant survives. Cost: one full build of the copy, then per mutant one translation
# unit, two links and the tests (measured on a 2-core machine beside other builds: 25 min for the
# copy's build, 9-103 s per mutant, about 30 min for the list; docs/measurements.md; docs/developing.md, Mutation testing).
set -uo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$root/build-mutate}
shift || true
only=("$@")
per_mutant_timeout=${ROCKSPH_MUTANT_TIMEOUT:-600}
jobs=${ROCKSPH_MUTATE_JOBS:-2}
quick_cli='drop|compare|run_small|run_errors|verify'
tests_cli="^cli\.($quick_cli)\$"

# file | original text (must occur exactly once) | replacement | expected (killed|equivalent: why)
#   [| more command-line tests, comma-separated names after cli., run beside the quick ones: the
#   tests of a refusal that only a command shows]
#   [| a GoogleTest filter of the tests written for this check, run first: a mutant they kill costs
#   no run of the whole suite, and one they miss still meets every test; by default the mutated
#   file's namesake suites, e.g. StressDrop* for stress_drop.cpp]
mutants=(
  'solver/stress_drop.cpp|if (centre + d.rt0 < r0) {|if (centre + d.rt0 <= r0) {|killed'
  'solver/stress_drop.cpp|    } else if (r0 >= line0) {|    } else if (r0 > line0) {|killed'
  'solver/stress_drop.cpp|if (state == FailureState::tensile && r0 >= line0) {|if (state == FailureState::tensile && r0 > line0) {|killed'
  'solver/stress_drop.cpp|case FailureState::tensile: return std::min(initial_line(centre, d), centre + d.rt1);|case FailureState::tensile: return std::min(initial_line(centre, d), centre + d.rt0);|killed'
  'solver/stress_drop.cpp|case FailureState::shear: return std::min((d.rt + centre) * d.sin1, centre + d.rt1);|case FailureState::shear: return std::min((d.rt + centre) * d.sin0, centre + d.rt1);|killed'
  'solver/stress_drop.cpp|  if (target < 0.0) {|  if (target <= 0.0) {|killed'
  'solver/stress_drop.cpp|out.stress = Stress2{mean + k * half_diff, mean - k * half_diff, k * s.txy};|out.stress = Stress2{mean - k * half_diff, mean + k * half_diff, k * s.txy};|killed'
  'solver/stress_drop.cpp|return Mohr{-0.5 * (s.sx + s.sy),|return Mohr{0.5 * (s.sx + s.sy),|killed'
  'solver/stress_drop.cpp|  const double rt0 = m.k1() * rt;|  const double rt0 = m.k2() * rt;|killed'
  'solver/stress_drop.cpp|    out.stress = Stress2{d.rt1, d.rt1, 0.0};|    out.stress = Stress2{d.rt0, d.rt0, 0.0};|killed'
  'solver/sph.cpp|const double pi_ij = (-av_c * mu + beta * mu * mu)|const double pi_ij = (av_c * mu + beta * mu * mu)|killed'
  'solver/sph.cpp|const double visc = vr < 0 ? pi_ij : 0.0;|const double visc = vr > 0 ? pi_ij : 0.0;|killed'
  'solver/sph.cpp|  const bool jaumann = params_.numerics.jaumann;|  const bool jaumann = false;|killed'
  'solver/sph.cpp|      dsxx += 2 * p_.sxy[i] * w;|      dsxx -= 2 * p_.sxy[i] * w;|killed'
  'solver/sph.cpp|      dsxy += w * (p_.syy[i] - p_.sxx[i]);|      dsxy += w * (p_.sxx[i] - p_.syy[i]);|killed'
  'solver/sph.cpp|const double kick = step_ == 0 ? 0.5 * dt_ : dt_;|const double kick = step_ == 0 ? 1.0 * dt_ : dt_;|killed'
  'solver/sph.cpp|    p_.rho[i] -= dt_ * p_.rho[i] * (L.xx + L.yy);|    p_.rho[i] += dt_ * p_.rho[i] * (L.xx + L.yy);|killed'
  'solver/sph.cpp|exy = 0.5 * (L.xy + L.yx);|exy = 0.5 * (L.xy - L.yx);|killed'
  'solver/sph.cpp|    double dsxy = 2 * shear_ * exy;|    double dsxy = 1 * shear_ * exy;|killed'
  'solver/sph.cpp|const double txy = (sxy[i] + sign * sxy[j]) * inv;|const double txy = (sxy[i] - sign * sxy[j]) * inv;|killed'
  'solver/sph.cpp|events.ae_modes.push_back((f & flag_ae_tensile) ? FailureState::tensile : FailureState::shear);|events.ae_modes.push_back((f & flag_ae_tensile) ? FailureState::shear : FailureState::tensile);|killed'
  'solver/sph.cpp|      if (code > i) {|      if (code >= i) {|equivalent: code == i never occurs (a particle is not its own candidate), so the pair list is the same'
  'solver/sph.cpp|bad \|= !(vx[i] * vx[i] + vy[i] * vy[i] < v2_limit);|bad \|= !(vx[i] * vx[i] + vy[i] * vy[i] > v2_limit);|killed'
  'solver/neighbours.cpp|  return 2.0 * dmax > list.skin;|  return 1.0 * dmax > list.skin;|killed'
  'solver/neighbours.cpp|          if (dx * dx + dy * dy < r2max) mine.push_back(q.entry);|          if (dx * dx + dy * dy <= r2max) mine.push_back(q.entry);|equivalent: a candidate exactly at 2h + skin lies beyond the support (skin > 0) or on it (skin = 0), where the kernel gradient is exactly 0; no lattice distance equals the radius here'
  'verification/checks/paper.cpp|{"peak_stress_rises", "peak_stress_MPa", +1, true,|{"peak_stress_rises", "peak_stress_MPa", -1, true,|killed'
  'verification/checks/trends.cpp|ok += rising ? v[k + 1] > v[k] : v[k + 1] < v[k];|ok += rising ? v[k + 1] >= v[k] : v[k + 1] < v[k];|killed'
  'verification/checks/trends.cpp|"ae_rate_max_strain") > num(r, "summary", "peak_strain")|"ae_rate_max_strain") < num(r, "summary", "peak_strain")|killed'
  'verification/checks/trends.cpp|(mn + 1 == kPaperPrePeakShareSmallest)|(mn == kPaperPrePeakShareSmallest)|killed'
  'verification/checks/paper.cpp|{"ae_total_falls", "ae_total", -1, true,|{"ae_total_falls", "ae_total", +1, true,|killed'
  'verification/golden/golden.cpp|      row.pass = equal \|\| std::abs(av - gv) <= rule.value;|      row.pass = equal \|\| std::abs(av - gv) < rule.value;|killed'
  'verification/golden/golden.cpp|rule.value * std::max(std::abs(gv), rule.floor);|rule.value * std::min(std::abs(gv), rule.floor);|killed'
  'verification/golden/golden.cpp|(std::isfinite(row.difference) && row.difference <= rule.value);|(std::isfinite(row.difference) && row.difference >= rule.value);|killed'
  'verification/golden/golden.cpp|    bool equal = ints ? (*g == *a) : (av == gv);|    bool equal = ints ? (*g != *a) : (av == gv);|killed'
  'verification/golden/golden.cpp|  if (gx.size() != ax.size())|  if (false && gx.size() != ax.size())|killed'
  'verification/golden/golden.cpp|    if (!ax[i].is_number() \|\| ax[i].get<double>() != gx[i].get<double>())|    if (!ax[i].is_number())|killed'
  'verification/gate/gate_run.cpp|    if (std::none_of(settings.margins.begin()|    if (false && std::none_of(settings.margins.begin()|killed'
  'verification/ensemble/runner.cpp|  if (total <= static_cast<double>(limit)) return;|  return;|killed'
  'verification/cli/main.cpp|      if ((type == "INT" \|\| type == "UINT") && !decimal_integer(value))|      if ((type == "INT" \|\| type == "UINT") && !decimal_integer(value) && false)|killed'
  'solver/parameter_table.cpp|    if (index < 0 \|\| static_cast<std::size_t>(index) >= e.names.size())|    if (index < 0)|killed'
  'solver/rule_hold_sigma3.cpp|    if (out.capped \|\| out.k == 1.0 \|\| sigma3 < 0.0) return out;|    if (out.capped \|\| out.k == 1.0 \|\| sigma3 < -1e300) return out;|killed'
  'solver/rule_cohesionless.cpp|      case FailureState::shear: return std::min(centre * m.sin_phi1(), centre);|      case FailureState::shear: return std::min((m.cohesion() / m.tan_phi0() + centre) * m.sin_phi1(), centre);|killed'
  'solver/kernel.hpp|const double inner = 3.0 * q * q - 6.0, outer = -3.0 * t * t;|const double inner = 3.0 * q * q - 6.0, outer = -1.0 * t * t;|killed'
  'solver/sph.cpp|    energy_.drops += drop_energy_[i];|    energy_.drops += 0.0 * drop_energy_[i];|killed'
  'solver/sph.cpp|    energy_.drop_lag += drop_lag_[i];|    energy_.drop_lag += 0.0;|killed'
  'solver/sph.cpp|      viscous_work_[i] = -w * (vis_x * mean_vx + vis_y * mean_vy);|      viscous_work_[i] = 0.0;|killed'
  'solver/b_value.cpp|  if (n < needed \|\| !(mean_excess > 0)) return out;|  if (!(mean_excess > 0)) return out;|killed'
  'solver/ae_catalogue.cpp|failures[f].time - failures[oldest].time > window.duration) ++oldest;|failures[f].time - failures[oldest].time > 1e300) ++oldest;|killed'
  'verification/documents/ae_catalogue_json.cpp|    if (!(m[i].is_number() \|\| m[i].is_null())) refuse_result(|    if (false) refuse_result(|killed'
  'verification/documents/result_validation.cpp|    if (summary.contains(k)) need_number(summary, "summary", k);|    (void)k;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|  if (!v.is_number()) throw InputError(at + "." + key, "must be a number, not " + json_echo(v));|  if (false) throw InputError(at + "." + key, "must be a number, not " + json_echo(v));|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|"ae_before_peak", "ae_total", "ae_rate_max",|"ae_before_peak", "ae_rate_max",|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|    if (summary.contains(k) && !summary[k].is_null()) need_number(summary, "summary", k);|    (void)k;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|find_first_not_of("0123456789abcdef") != std::string::npos)|find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|    params_from_json(parameters);|    (void)parameters;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|  object_member(doc, "", "provenance");|  (void)0;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|    if (static_cast<long>(v.size()) != n)|    if (false)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|      if (!v[i].is_number()) throw InputError(item(field, i),|      if (false) throw InputError(item(field, i),|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|      if (i > 0 && v[i].get<double>() < v[i - 1].get<double>())|      if (false)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|  if (!(s >= 0 && s <= std::numeric_limits<int>::max()) \|\| s != static_cast<double>(static_cast<long>(s)))|  if (!(s >= 0 && s <= std::numeric_limits<int>::max()))|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|!(s >= 0 && s <= std::numeric_limits<int>::max())|!(s >= 0)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|  need_number(ae, "ae", "bin_steps");|  (void)ae;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/json.cpp|  if (!it->is_string() \|\| it->get<std::string>() != schema)|  if (false)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|for (const char* k : {"wall_seconds", "particle_steps_per_second", "threads"}) need_number(perf, "performance", k);|(void)perf;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|v.get<std::int64_t>() >= 1 &&||killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|  if (count > kMaxParticles)|  if (false)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp| \|\| p.get<std::int64_t>() >= particles)|)|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|    if (mode != "tensile" && mode != "shear") throw|    if (false) throw|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|    need_number(e, at, "strain");|    (void)e;|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|  need_columns(r, "", {"cohesion_MPa"}, n);|  need_columns(r, "", {"cohesion_MPa"}, -1);|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/documents/result_validation.cpp|{"x_mm", "y_mm", "ux_mm", "uy_mm", "state", "fail_step", "sxx_MPa", "syy_MPa", "sxy_MPa"}, n);|{"x_mm", "y_mm", "ux_mm", "uy_mm", "state", "fail_step", "sxx_MPa", "syy_MPa", "sxy_MPa"}, -1);|killed||ResultValidation.*:ResultIo.*:GoldenValidation.*:Golden.*'
  'verification/golden/golden_validation.cpp|if (!g.contains("scheme") \|\| !g["scheme"].is_number_integer()) throw|if (false) throw|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|  if (t["rules"].empty()) throw|  if (false) throw|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|    if (!seen.insert(metric).second) throw|    if (false) throw|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|if (kind != "exact" && kind != "absolute" && kind != "relative" && kind != "curve")|if (false)|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|        throw InputError(at + "." + key, "missing");|        continue;|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|!std::isfinite(r[key].get<double>()) \|\| r[key].get<double>() < 0)|!std::isfinite(r[key].get<double>()))|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|if (kind == "curve" && metric.rfind("curve.", 0) != 0 && metric.rfind("ae.", 0) != 0)|if (false)|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|    if (r.contains("informational") && !r["informational"].is_boolean())|    if (false)|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden_validation.cpp|    if (!r.contains("why") \|\| !r["why"].is_string() \|\| r["why"].get<std::string>().empty())|    if (false)|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden.cpp|    row.note = !g ? "missing in the golden (re-bless)" : "missing in the result";|    row.pass = true;|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden.cpp|  row.pass = d.empty();|  row.pass = true;|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden.cpp|    if (covered.count(metric)) continue;|    continue;|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden.cpp|  row.informational = true;|  row.informational = false;|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden.cpp|  c.pass = c.moved.empty();|  c.pass = true;|killed||Golden.*:GoldenValidation.*'
  'verification/golden/golden.cpp|if (!row.pass && !row.informational) c.moved.push_back(row.metric);|if (!row.pass && false) c.moved.push_back(row.metric);|killed||Golden.*:GoldenValidation.*'
  'verification/gate/gate.cpp|  if (s.alpha >= 0.5) throw|  if (false) throw|killed||GateSettings.*:Metrics*'
  'verification/gate/gate.cpp|      if (other.metric == g.metric) throw|      if (false) throw|killed||GateSettings.*:Metrics*'
  'verification/gate/gate.cpp|    if (kind != "relative" && kind != "absolute")|    if (false)|killed||GateSettings.*:Metrics*'
  'verification/gate/gate.cpp|    if (!m.contains("why") \|\| !m["why"].is_string() \|\| m["why"].get<std::string>().empty())|    if (false)|killed||GateSettings.*:Metrics*'
  'verification/gate/gate.cpp|  if (!j.contains("margins") \|\| !j["margins"].is_array() \|\| j["margins"].empty())|  if (!j.contains("margins") \|\| !j["margins"].is_array())|killed||GateSettings.*:Metrics*'
  'verification/gate/gate.cpp|  if (!std::isfinite(v) \|\| v <= 0) throw|  if (!std::isfinite(v)) throw|killed||GateSettings.*:Metrics*'
  'verification/gate/gate.cpp|    if (!golden_has_metric(golden, settings.margins[i].index))|    if (false)|killed||GateSettings.*:Metrics*'
  'verification/ensemble/golden_ensemble.cpp|(!g.schemes.empty() && v.get<int>() <= g.schemes.back()))|false)|killed||GoldenEnsemble.*'
  'verification/ensemble/golden_ensemble.cpp|(!g.seeds.empty() && seeds[i].get<std::uint64_t>() <= g.seeds.back()))|false)|killed||GoldenEnsemble.*'
  'verification/ensemble/golden_ensemble.cpp|    if (!list.is_array() \|\| list.size() != g.seeds.size())|    if (!list.is_array())|killed||GoldenEnsemble.*'
  'verification/ensemble/golden_ensemble.cpp|  if (!non_negative_integer(s) \|\| s.get<std::uint64_t>() != seed)|  if (!non_negative_integer(s))|killed||GoldenEnsemble.*'
  'verification/report/ae_report.cpp|  if (d < -2 * s) return|  if (d < 0) return|killed'
  'verification/convergence/convergence.cpp|  const bool gci_ok = monotone && std::isfinite(gci) && gci < gci_limit;|  const bool gci_ok = monotone && std::isfinite(gci);|killed'
  'verification/convergence/convergence.cpp|(lo > change_limit \|\| hi < -change_limit);|(false);|killed'
  'verification/convergence/convergence.cpp|  v.objective = gci_ok && change_known && !change_beyond && unreached.empty();|  v.objective = gci_ok && change_known && !change_beyond;|killed'
  'verification/checks/elastic_checks.cpp|8 * p.geometry.dx, std::ceil(4 * h / p.geometry.dx - 1e-9) * p.geometry.dx});|8 * p.geometry.dx, 0.0 * h});|killed'
  'solver/rule_crack_band.cpp|check_range(*find_parameter(field), p);|(void)field;|killed'
  'verification/convergence/objectivity.cpp|    if (!seen.insert(rule).second) throw|    if (!seen.insert(rule).second && false) throw|killed'
  'verification/convergence/objectivity.cpp|    all_not = all_not && q && !q->at("objective").get<bool>();|    all_not = all_not && q;|killed'
  'verification/cli/cmd_bless.cpp|"with --ensemble: runs at a time (default 2)")->needs(ensemble);|"with --ensemble: runs at a time (default 2)");|killed|bless'
  'verification/golden/golden_bless.cpp|  if (ci && *ci && std::string(ci) != "false" && std::string(ci) != "0")|  if (false)|killed||GoldenBless.*'
  'verification/golden/golden_bless.cpp|  if (reason.find_first_not_of(" \t\r\n") == std::string::npos)|  if (false)|killed||GoldenBless.*'
  'verification/gate/gate_looks.cpp|        if (exec.jobs && *exec.jobs < 1) throw|        if (false) throw|killed||GateRun.RunGate*'
  'verification/ensemble/ensemble_run.cpp|    if (job.jobs && *job.jobs < 1) throw|    if (false) throw|killed||EnsembleRun.*'
  'verification/cli/cmd_gate.cpp|          ->needs("--max-seeds");|          ;|killed|gate'
  'verification/gate/calibration_run.cpp|  if (o.seeds_per_look < 1 \|\| o.seeds_per_look >= o.null_seeds)|  if (o.seeds_per_look < 1)|killed'
  'verification/gate/calibration_run.cpp|  if (o.gates_per_family < 1 \|\| o.gates_per_family > 64)|  if (false)|killed'
  'verification/gate/calibration_run.cpp|    if (!whole) continue;|    (void)whole;|killed|gate'
  'verification/gate/calibration_run.cpp|  if (pool.nulls.empty())|  if (false)|killed|gate'
  'verification/gate/gate.cpp|&& bitwise_equal(g.metrics, c.metrics)|&& true|killed'
  'verification/gate/gate.cpp|  if (expect_changed) return detected(overall) ? 0 : 1;|  if (expect_changed) return overall == CellVerdict::changed ? 0 : 1;|killed'
  'verification/gate/gate_stats.cpp|    if (inside) return CellVerdict::shifted_within_margin;|    if (inside) return CellVerdict::equivalent;|killed'
  'verification/gate/gate_stats.cpp|    return t.p_beyond < alpha ? CellVerdict::beyond_margin : CellVerdict::changed;|    return CellVerdict::changed;|killed'
  'verification/gate/gate_run.cpp|  return look + 1 < s.looks.size() && judged.overall == CellVerdict::inconclusive;|  return look + 1 < s.looks.size() && judged.overall != CellVerdict::identical;|killed'
  'verification/gate/calibration_reader.cpp|  if (r.count > r.of \|\| !(r.lo <= r.rate && r.rate <= r.hi))|  if (false)|killed'
  'verification/gate/calibration_reader.cpp|  if (x.observed_fail > count(predicted, "of", pat))|  if (false)|killed'
  'verification/documents/atomic_file.cpp|  ec.clear();|  ;|killed'
  'verification/gate/calibration_run.cpp|  if (o.no_run && !fs::is_directory(o.pool, ec))|  if (false)|killed|gate'
  'verification/cli/cmd_gate_calibrate.cpp|  if (!o.out.empty()) check_can_write_file(out, "--out");|  if (false) check_can_write_file(out, "--out");|killed|gate'
  'verification/documents/atomic_file.cpp|  if (fs::is_directory(path, ec)) throw InputError(field,|  if (false) throw InputError(field,|killed'
  'verification/convergence/study.cpp|    if (!decimal_number_text(item) \|\| !std::isfinite(v))|    if (!std::isfinite(v))|killed|converge'
  'verification/convergence/study.cpp|  if (!v.is_number()) throw InputError(file.string() + "." + key,|  if (false) throw InputError(file.string() + "." + key,|killed|converge'
  'verification/documents/reference_dir.cpp|  if (!valid_utf8(value))|  if (false)|killed'
  'verification/documents/config.cpp|{ return s.size() <= 40 ? s : s.substr(0, 40) + "..."; }|{ return s; }|killed'
  'verification/ensemble/ensemble.cpp|    if (!todo.empty()) fs::remove(out / "ensemble.json", ec);|    if (false) fs::remove(out / "ensemble.json", ec);|killed|ensemble'
  'verification/gate/calibration_archive.cpp|  if (!d.empty())|  if (false)|killed'
  'verification/gate/calibration_archive.cpp|  if (g.seeds != plan.seeds) return|  if (false) return|killed'
  'verification/gate/calibration_archive.cpp|    if (!golden_has_metric(g, k))|    if (false)|killed'
  'tests/cli/file_local_names.sh|if (n[k] > 1) print|if (n[k] > 99) print|killed|file_local_names'
  'solver/rule_nonlocal_onset.cpp|    if (state != FailureState::intact) return stress_drop_unchecked(s, m, state);|    if (false) return stress_drop_unchecked(s, m, state);|killed'
  'solver/rule_nonlocal_onset.cpp|    const Onset o = failure_onset(mohr_of(onset), m, state);|    const Onset o = failure_onset(mohr_of(s), m, state);|killed'
  'solver/nonlocal_average.cpp|  while (static_cast<double>(reach_ + 1) * dx <= l) ++reach_;|  while (static_cast<double>(reach_ + 1) * dx < l) ++reach_;|killed'
  'solver/sph.cpp|  if (params.material.failure && rule_info.onset_length) {|  if (false) {|killed||RuleNonlocalOnset*'
  'solver/sph.cpp|    ae_flag_[i] = apply_failure_rule(i, e[0], e[1], e[2], volume, false, &onset, sigma);|    ae_flag_[i] = apply_failure_rule(i, e[0], e[1], e[2], volume, false, &onset, sigma); effective_[3 * static_cast<std::size_t>(i)] = sigma.sx, effective_[3 * static_cast<std::size_t>(i) + 1] = sigma.sy, effective_[3 * static_cast<std::size_t>(i) + 2] = sigma.txy;|killed||RuleNonlocalOnset*'
  'solver/sph.cpp|      const Stress2 effective = advance(f[0], f[1], f[2]);|      const Stress2 effective = sigma;|killed||RuleNonlocalOnset*'
  'verification/checks/drop_batch.cpp|  if (!info.onset_length) {|  if (false) {|killed||DropBatch*'
  'verification/checks/drop_batch.cpp|    throw e.refiled("onset_" + e.field);|    (void)e;|killed||DropBatch*'
  'verification/cli/cmd_drop.cpp|      if (o.onset_opts[i]->count() == 0)|      if (false)|killed|drop'
  'solver/sph.cpp|    bad \|= out_of_bounds(sigma, p_.rho[i], slim, rho_lo, rho_hi);  // the stress of the rule|    bad = false;|killed||Sph.NegativeViscosity*'
)

# Replaces the one occurrence of $2 in file $1 by $3; 1 if absent, 2 if not unique.
apply() {
  local f=$1 old=$2 new=$3 text rest
  text=$(cat "$f"; printf x) && text=${text%x}
  rest=${text#*"$old"}
  [[ "$rest" != "$text" ]] || return 1
  [[ "$rest" != *"$old"* ]] || return 2
  printf '%s' "${text%%"$old"*}$new$rest" >"$f"
}

log=$work/logs
mkdir -p "$log"
if [ -n "${ROCKSPH_MUTATE_IN_PLACE_BUILD:-}" ]; then
  # In place, for a machine too loaded for a second full build: the mutants go into the working
  # tree itself, built in its existing build folder; the file is restored after each mutant and on
  # any exit (trap), and the folder is rebuilt from the restored files on the way out (it once kept
  # the last mutant's binaries, which the next test run, or a study, then used).
  src=$root
  build=$ROCKSPH_MUTATE_IN_PLACE_BUILD
  restore() { [ -n "${current:-}" ] && cp "$work/original" "$src/$current" && current=""; }
  trap 'restore; echo "mutate: rebuilding $build from the restored tree" >&2; build_it "$log/rebuild.log" ||
    echo "mutate: the restored tree did not rebuild: $log/rebuild.log" >&2' EXIT
  trap 'exit 130' INT TERM
  echo "mutate: in place in $root, building in $build" >&2
else
  src=$work/src
  build=$work/build
  mkdir -p "$src"
  # A scratch copy of the tracked and untracked (not ignored) files: mutants never touch $root.
  (cd "$root" && git ls-files -co --exclude-standard -z | xargs -0 tar -cf - 2>/dev/null) | (cd "$src" && tar -xf -)
  echo "mutate: building the copy in $build (once)" >&2
  cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=Release -DROCKSPH_MPI=OFF -DROCKSPH_BENCH=OFF >"$log/configure.log" 2>&1 ||
    { cat "$log/configure.log"; exit 1; }
fi
build_it() { cmake --build "$build" -j"$jobs" --target rocksph rocksph_tests >"$1" 2>&1; }
export build jobs tests_cli rc_params focus
build_it "$log/build.log" || { tail -30 "$log/build.log"; echo "mutate: the unmutated copy does not build" >&2; exit 1; }
# The default unit tests (every test of ctest -L unit: the GoogleTest binary, run directly in one
# process with CTest's RapidCheck seed, stopping at the first failure), then the quick
# command-line tests through ctest.
rc_params=$(sed -n 's/.*set(ROCKSPH_RC_PARAMS "\(.*\)").*/\1/p' "$root/tests/CMakeLists.txt" | tail -1)
run_tests() {
  : >"$1"
  if [ -n "${focus:-}" ]; then
    (cd "$build/tests" && RC_PARAMS="$rc_params" ./rocksph_tests --gtest_filter="$focus" --gtest_fail_fast --gtest_brief=1) >>"$1" 2>&1 ||
      return 1
  fi
  (cd "$build/tests" && RC_PARAMS="$rc_params" ./rocksph_tests --gtest_fail_fast --gtest_brief=1) >>"$1" 2>&1 &&
    ctest --test-dir "$build" -R "$tests_cli" --stop-on-failure --timeout 300 >>"$1" 2>&1
}
export -f build_it run_tests
run_tests "$log/baseline.log" || { tail -30 "$log/baseline.log"; echo "mutate: the unmutated copy fails its tests" >&2; exit 1; }

killed=0 survived=0 stillborn=0 equivalent_survived=0 equivalent_killed=0 counted=0
report=()
for idx in "${!mutants[@]}"; do
  n=$((idx + 1))
  if ((${#only[@]})) && [[ " ${only[*]} " != *" $n "* ]]; then continue; fi
  IFS='|' read -r file old new expect extra focus <<<"$(sed 's/\\|/\x01/g' <<<"${mutants[$idx]}")"
  old=${old//$'\x01'/|} new=${new//$'\x01'/|} expect=${expect//$'\x01'/|}
  # No filter named: the namesake tests of the mutated file (stress_drop.cpp -> StressDrop*) first.
  [ -n "$focus" ] || focus="$(basename "${file%%.*}" | sed -E 's/(^|_)([a-z0-9])/\U\2/g')*"
  export focus
  tests_cli="^cli\.($quick_cli${extra:+|${extra//,/|}})\$"
  cp "$src/$file" "$work/original"
  current=$file
  apply "$src/$file" "$old" "$new"
  rc=$?
  if ((rc)); then
    echo "mutate: mutant $n: '$old' $( ((rc == 1)) && echo "not found" || echo "not unique") in $file" >&2
    exit 1
  fi
  start=$SECONDS
  if ! timeout "$per_mutant_timeout" bash -c 'build_it "$0"' "$log/mutant$n.build.log"; then
    fate=STILLBORN
    ((stillborn++))
  elif timeout "$per_mutant_timeout" bash -c 'run_tests "$0"' "$log/mutant$n.test.log"; then
    fate=SURVIVED
  else
    fate=KILLED
  fi
  cp "$work/original" "$src/$file" && current=""  # reverted (a fresh timestamp: the next build recompiles it)
  by=""
  if [ "$fate" = KILLED ]; then
    by=$( (grep -E '^\[  FAILED  \] [A-Za-z0-9_.]+' "$log/mutant$n.test.log" | sed -E 's/^\[  FAILED  \] ([A-Za-z0-9_.]+).*/\1/';
           grep -E '^[[:space:]]*[0-9]+ - [^ ]+ \(' "$log/mutant$n.test.log" | sed -E 's/^[[:space:]]*[0-9]+ - //; s/ \(.*//') |
          sort -u | head -3 | paste -sd, -)
    [ -n "$by" ] || by="timeout"
  fi
  case "$expect" in
    equivalent*)
      if [ "$fate" = SURVIVED ]; then ((equivalent_survived++)); elif [ "$fate" = KILLED ]; then ((equivalent_killed++)); fi ;;
    *)
      if [ "$fate" != STILLBORN ]; then ((counted++)); fi
      if [ "$fate" = KILLED ]; then ((killed++)); elif [ "$fate" = SURVIVED ]; then ((survived++)); fi ;;
  esac
  line=$(printf '%2d %-9s %4ds  %s: %s -> %s' "$n" "$fate" $((SECONDS - start)) "$file" "$old" "$new")
  [ -n "$by" ] && line+="  [by ${by}]"
  [[ "$expect" == equivalent* ]] && line+="  (${expect})"
  echo "$line"
  report+=("$line")
done

echo
echo "mutate: ${#report[@]} mutants run: $killed of $counted non-equivalent killed" \
  "($( ((counted)) && echo "$((100 * killed / counted))" || echo 0)%), $survived survived, $stillborn stillborn;" \
  "equivalent: $equivalent_survived survived as expected, $equivalent_killed killed"
((survived == 0))
