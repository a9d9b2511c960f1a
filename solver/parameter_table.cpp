#include "solver/parameter_table.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

#include "solver/failure_rule.hpp"

namespace rocksph {

namespace {

constexpr std::string_view kPlatenNames[] = {"frictionless", "bonded"};
constexpr std::string_view kContactNames[] = {"bilateral", "unilateral"};

using R = RunParams;
using G = Geometry;
using M = Material;
using H = Heterogeneity;
using L = Loading;
using N = Numerics;
using A = AeClustering;

// One line per parameter. Defaults are the members' initialisers (solver/params.hpp). A new line is
// left out of every file while it holds its default (Written::unless_default, the default), so the
// results and goldens written before it existed stay the same documents; the lines marked
// Written::always are the keys every result.json has had since the first.
// A function's static: the rule names come from the registry, so the table is built on first use,
// never before another file's static initialiser might read it.
// Held in a vector so that a test can take a line out (ParameterLineOutForTesting); nothing else
// changes it.
std::vector<Parameter>& lines() {
  static const Parameter kTable[] = {
    {"geometry", "width", field<&R::geometry, &G::width>, "m", {gt(0)}, "specimen width", {}, Written::always},
    {"geometry", "height", field<&R::geometry, &G::height>, "m", {gt(0)}, "specimen height", {}, Written::always},
    {"geometry", "dx", field<&R::geometry, &G::dx>, "m", {gt(0)}, "lattice spacing; width and height are whole numbers (>= 3) of it", {}, Written::always},
    {"geometry", "h_over_dx", field<&R::geometry, &G::h_over_dx>, "", {ge(0.8), le(5)}, "smoothing length h over dx", {}, Written::always},
    {"geometry", "skin_over_dx", field<&R::geometry, &G::skin_over_dx>, "", {ge(0), le(2)}, "neighbour-list skin over dx (results are the same bits for any skin)", {}, Written::always},
    {"geometry", "lateral_roller", field<&R::geometry, &G::lateral_roller>, "", {}, "mirror walls on the lateral faces (a confined column)", {}, Written::always},
    {"material", "density", field<&R::material, &M::density>, "kg/m^3", {gt(0)}, "density", {}, Written::always},
    {"material", "youngs", field<&R::material, &M::youngs>, "Pa", {gt(0)}, "Young's modulus", {}, Written::always},
    {"material", "poisson", field<&R::material, &M::poisson>, "", {gt(-1), lt(0.5)}, "Poisson's ratio", {}, Written::always},
    {"material", "phi0_deg", field<&R::material, &M::phi0_deg>, "degrees", {gt(0), lt(90)}, "initial friction angle", {}, Written::always, {}, "phi0"},
    {"material", "phi1_deg", field<&R::material, &M::phi1_deg>, "degrees", {gt(0), lt(90)}, "residual friction angle, at most phi0_deg", {}, Written::always, {}, "phi1"},
    {"material", "k1", field<&R::material, &M::k1>, "", {gt(0), le(1)}, "actual over theoretical tensile strength Rt0/Rt", {}, Written::always},
    {"material", "k2", field<&R::material, &M::k2>, "", {gt(0), le(1)}, "residual over actual tensile strength Rt1/Rt0", {}, Written::always},
    {"material", "failure", field<&R::material, &M::failure>, "", {}, "the stress-drop map on; off: purely elastic", {}, Written::always},
    {"material", "rule", field<&R::material, &M::rule>, "", {}, "the failure rule: what a failed particle's stress does (rocksph rules)", failure_rule_names(), Written::unless_default},
    {"material", "band_h", field<&R::material, &M::band_h>, "m", {gt(0), le(1)}, "crack_band rule: the smoothing length h at which the drawn cohesion is the strength (strength x sqrt(band_h / h))", {}, Written::unless_default},
    {"material", "onset_length", field<&R::material, &M::onset_length>, "m", {gt(0), le(0.05)}, "nonlocal_onset rule: the length l of the average of the effective stress (C : strain) its onset criterion reads (weight exp(-(2r/l)^2), cut off at l)", {}, Written::unless_default},
    {"heterogeneity", "weibull_m", field<&R::heterogeneity, &H::weibull_m>, "", {gt(0), le(100)}, "Weibull shape (homogeneity degree) of the cohesion", {}, Written::always},
    {"heterogeneity", "weibull_x0", field<&R::heterogeneity, &H::weibull_x0>, "Pa", {gt(0)}, "Weibull scale of the cohesion (Eq. 12)", {}, Written::always},
    {"heterogeneity", "mean_matched", field<&R::heterogeneity, &H::mean_matched>, "", {}, "scale x0 / Gamma(1 + 1/m), so that the mean is x0", {}, Written::always},
    {"heterogeneity", "seed", field<&R::heterogeneity, &H::seed>, "", {}, "seed of the one uniform field every scheme shares", {}, Written::always},
    {"heterogeneity", "uniform_cohesion", field<&R::heterogeneity, &H::uniform_cohesion>, "Pa", {ge(0)}, "> 0: every particle gets this cohesion instead of a Weibull draw", {}, Written::always, "0 = Weibull"},
    {"heterogeneity", "cell", field<&R::heterogeneity, &H::cell>, "m", {ge(0)}, "> 0: the field is drawn on square cells of this side (fixed under refinement)", {}, Written::unless_default, "0 = one draw per particle"},
    {"loading", "platen_velocity", field<&R::loading, &L::platen_velocity>, "m/s", {ge(0), lt(100)}, "downward speed of the top platen", {}, Written::always},
    {"loading", "platen", field<&R::loading, &L::platen>, "", {}, "how the platens hold the end faces", kPlatenNames, Written::always},
    {"loading", "contact", field<&R::loading, &L::contact>, "", {}, "the top platen: pulls too (bilateral) or only pushes", kContactNames, Written::unless_default},
    {"loading", "bottom_contact", field<&R::loading, &L::bottom_contact>, "", {}, "the bottom roller: pulls too (bilateral) or only pushes", kContactNames, Written::unless_default},
    {"numerics", "dt", field<&R::numerics, &N::dt>, "s", {gt(0)}, "time step, within the Courant limit h/c_p", {}, Written::always},
    {"numerics", "steps", field<&R::numerics, &N::steps>, "", {ge(0), le(1e8)}, "number of time steps", {}, Written::always},
    {"numerics", "av_alpha", field<&R::numerics, &N::av_alpha>, "", {ge(0)}, "Monaghan artificial viscosity, linear term", {}, Written::always},
    {"numerics", "av_beta", field<&R::numerics, &N::av_beta>, "", {ge(0)}, "Monaghan artificial viscosity, quadratic term", {}, Written::always},
    {"numerics", "av_eta", field<&R::numerics, &N::av_eta>, "", {gt(0)}, "artificial viscosity's guard: eta^2 h^2 in its denominator", {}, Written::always},
    {"numerics", "gradient_correction", field<&R::numerics, &N::gradient_correction>, "", {}, "kernel gradient correction", {}, Written::always},
    {"numerics", "jaumann", field<&R::numerics, &N::jaumann>, "", {}, "Jaumann stress rate", {}, Written::always},
    {"numerics", "curve_every", field<&R::numerics, &N::curve_every>, "", {ge(1)}, "stress-strain curve sample interval, steps", {}, Written::always},
    {"numerics", "ae_bin", field<&R::numerics, &N::ae_bin>, "", {ge(1)}, "AE rate bin, steps", {}, Written::always},
    {"ae", "cluster_radius", field<&R::ae, &A::cluster_radius>, "m", {ge(0), le(1)}, "failures closer than this (and within cluster_duration) form one AE event; 0: one event per failure", {}, Written::unless_default},
    {"ae", "cluster_duration", field<&R::ae, &A::cluster_duration>, "s", {ge(0), le(1)}, "failures within this time (and within cluster_radius) form one AE event", {}, Written::unless_default},
  };
  static std::vector<Parameter> kLines(std::begin(kTable), std::end(kTable));
  return kLines;
}

std::span<const Parameter> table() { return lines(); }

constexpr std::string_view kGroups[] = {"geometry", "material", "heterogeneity", "loading", "numerics", "ae"};

bool inside(const Range& r, double v) {
  if (r.lower && !(r.lower->closed ? v >= r.lower->value : v > r.lower->value)) return false;
  if (r.upper && !(r.upper->closed ? v <= r.upper->value : v < r.upper->value)) return false;
  return true;
}

// "must lie in (0, 90) degrees", "must be finite and positive (Pa)", "must be >= 1".
std::string range_message(const Parameter& e) {
  const Range& r = e.range;
  const bool number = e.kind() == ParamKind::number;
  std::string aside(e.unit);
  if (!e.range_note.empty()) aside += (aside.empty() ? "" : "; ") + std::string(e.range_note);
  if (r.lower && r.upper) return "must lie in " + range_text(r) + (e.unit.empty() ? "" : " " + std::string(e.unit));
  std::string msg = number ? "must be finite and " : "must be ";
  if (number && r.lower && !r.lower->closed && r.lower->value == 0) msg += "positive";
  else msg += range_text(r);
  return aside.empty() ? msg : msg + " (" + aside + ")";
}

}  // namespace

std::string Parameter::field() const { return std::string(group) + "." + std::string(key); }

std::span<const Parameter> parameter_table() { return table(); }
std::span<const std::string_view> parameter_groups() { return kGroups; }

const Parameter* find_parameter(std::string_view field) {
  for (const Parameter& e : table())
    if (field.size() == e.group.size() + 1 + e.key.size() && field.starts_with(e.group) &&
        field[e.group.size()] == '.' && field.ends_with(e.key))
      return &e;
  return nullptr;
}

void check_range(const Parameter& e, const RunParams& p) {
  const ParamValue v = e.value(p);
  if (e.kind() == ParamKind::choice) {  // an enumerator set in code rather than read by its name
    const int index = std::get<Choice>(v).index;
    if (index < 0 || static_cast<std::size_t>(index) >= e.names.size())
      throw InputError(e.field(), "must be one of its names (index " + std::to_string(index) + ")");
    return;
  }
  if (e.range.any()) return;
  bool ok = true;
  if (e.kind() == ParamKind::number) ok = std::isfinite(std::get<double>(v)) && inside(e.range, std::get<double>(v));
  else if (e.kind() == ParamKind::integer) ok = inside(e.range, std::get<int>(v));
  if (!ok) throw InputError(e.field(), range_message(e));
}

std::size_t check_ranges(const RunParams& p, std::size_t from, std::string_view through) {
  const auto table = parameter_table();
  for (std::size_t i = from; i < table.size(); ++i) {
    check_range(table[i], p);
    if (!through.empty() && table[i].field() == through) return i + 1;
  }
  if (!through.empty()) throw std::logic_error("check_ranges: no field " + std::string(through) + " after the start");
  return table.size();
}

std::vector<ParamChange> params_diff(const RunParams& a, const RunParams& b) {
  std::vector<ParamChange> out;
  for (const Parameter& e : table()) {
    const ParamValue from = e.value(a), to = e.value(b);
    if (!(from == to)) out.push_back({&e, from, to});
  }
  return out;
}

ParameterLineOutForTesting::ParameterLineOutForTesting(std::string_view field) {
  auto& all = lines();
  for (index_ = 0; index_ < all.size() && all[index_].field() != field; ++index_) {
  }
  if (index_ == all.size()) throw std::logic_error("ParameterLineOutForTesting: no line " + std::string(field));
  line_ = all[index_];
  all.erase(all.begin() + static_cast<std::ptrdiff_t>(index_));
}

void ParameterLineOutForTesting::add_back() {
  if (!line_) return;
  auto& all = lines();
  all.insert(all.begin() + static_cast<std::ptrdiff_t>(index_), *line_);
  line_.reset();
}

ParameterLineOutForTesting::~ParameterLineOutForTesting() { add_back(); }

std::string ParamChange::text() const {
  return parameter->field() + ": " + value_text(*parameter, from) + " -> " + value_text(*parameter, to);
}

std::string number_text(double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string s(buf.data(), res.ptr);
  // "1e+08" -> "1e8", "1.5e-07" -> "1.5e-7"
  if (const auto e = s.find('e'); e != std::string::npos) {
    std::string exp = s.substr(e + 1);
    const bool negative = exp[0] == '-';
    if (exp[0] == '+' || exp[0] == '-') exp.erase(0, 1);
    exp.erase(0, std::min(exp.find_first_not_of('0'), exp.size() - 1));
    s = s.substr(0, e + 1) + (negative ? "-" : "") + exp;
  }
  return s;
}

std::string range_text(const Range& r) {
  if (r.lower && r.upper)
    return std::string(r.lower->closed ? "[" : "(") + number_text(r.lower->value) + ", " + number_text(r.upper->value) +
           (r.upper->closed ? "]" : ")");
  if (r.lower) return (r.lower->closed ? ">= " : "> ") + number_text(r.lower->value);
  if (r.upper) return (r.upper->closed ? "<= " : "< ") + number_text(r.upper->value);
  return "";
}

std::string value_text(const Parameter& e, const ParamValue& v) {
  switch (e.kind()) {
    case ParamKind::number: return number_text(std::get<double>(v));
    case ParamKind::integer: return std::to_string(std::get<int>(v));
    case ParamKind::boolean: return std::get<bool>(v) ? "true" : "false";
    case ParamKind::seed: return std::to_string(std::get<std::uint64_t>(v));
    case ParamKind::choice: return std::string(e.names[static_cast<std::size_t>(std::get<Choice>(v).index)]);
  }
  return "";
}

}  // namespace rocksph
