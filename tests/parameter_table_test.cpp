#include "solver/parameter_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "verification/documents/config.hpp"
#include "verification/documents/parameter_reference.hpp"
#include "refused_field.hpp"

namespace rocksph {
namespace {

struct AnyField {
  template <class T>
  operator T() const;
};
template <class T, class... A>
constexpr std::size_t field_count() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) return field_count<T, A..., AnyField>();
  else return sizeof...(A);
}

std::size_t entries_in(std::string_view group) {
  std::size_t n = 0;
  for (const Parameter& e : parameter_table()) n += e.group == group;
  return n;
}

constexpr double kInf = std::numeric_limits<double>::infinity();

// Values of the entry's kind other than its default, nearest first (the last bit of a double
// included); the caller keeps those validate() accepts.
std::vector<ParamValue> candidates(const Parameter& e, const ParamValue& d) {
  switch (e.kind()) {
    case ParamKind::number: {
      const double v = std::get<double>(d);
      std::vector<ParamValue> out{std::nextafter(v, kInf), std::nextafter(v, -kInf), 2 * v, v / 2};
      if (e.range.lower && e.range.upper) out.push_back((e.range.lower->value + e.range.upper->value) / 2);
      if (e.range.lower) out.push_back(e.range.lower->value + 1e-3);
      return out;
    }
    case ParamKind::integer: return {std::get<int>(d) + 1, std::get<int>(d) - 1};
    case ParamKind::boolean: return {!std::get<bool>(d)};
    case ParamKind::seed: return {std::numeric_limits<std::uint64_t>::max(), std::get<std::uint64_t>(d) + 1};
    case ParamKind::choice: {
      std::vector<ParamValue> out;
      for (std::size_t i = 0; i < e.names.size(); ++i)
        if (!(Choice{static_cast<int>(i)} == std::get<Choice>(d))) out.push_back(Choice{static_cast<int>(i)});
      return out;
    }
  }
  return {};
}

std::vector<ParamValue> other_values(const Parameter& e) {
  const ParamValue d = e.default_value();
  std::vector<ParamValue> out;
  for (const ParamValue& v : candidates(e, d))
    if (!(v == d)) out.push_back(v);
  return out;
}

bool valid(const RunParams& p) {
  try {
    validate(p);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

// The field validate() refuses p on, or "" when it accepts it.
std::string field_validate_refuses(const RunParams& p) {
  try {
    validate(p);
    return "";
  } catch (const InputError& e) {
    return e.field;
  }
}

TEST(ParameterTable, KeysAreUniqueAndCoverEveryMember) {
  std::set<std::string> fields;
  for (const Parameter& e : parameter_table()) EXPECT_TRUE(fields.insert(e.field()).second) << e.field();
  // A member added to solver/params.hpp without its line in the table fails here.
  EXPECT_EQ(field_count<RunParams>(), parameter_groups().size());
  EXPECT_EQ(entries_in("geometry"), field_count<Geometry>());
  EXPECT_EQ(entries_in("material"), field_count<Material>());
  EXPECT_EQ(entries_in("heterogeneity"), field_count<Heterogeneity>());
  EXPECT_EQ(entries_in("loading"), field_count<Loading>());
  EXPECT_EQ(entries_in("numerics"), field_count<Numerics>());
  EXPECT_EQ(entries_in("ae"), field_count<AeClustering>());
  std::size_t in_groups = 0;
  for (std::string_view g : parameter_groups()) in_groups += entries_in(g);
  EXPECT_EQ(in_groups, parameter_table().size());
  for (const Parameter& e : parameter_table()) EXPECT_EQ(find_parameter(e.field()), &e);
  EXPECT_EQ(find_parameter("geometry.dy"), nullptr);
  EXPECT_EQ(find_parameter("geometrydx"), nullptr);
}

// With the counts above, every member has exactly one entry: setting one entry moves no other.
TEST(ParameterTable, EachEntryReachesAMemberOfItsOwn) {
  for (const Parameter& e : parameter_table()) {
    RunParams p;
    const ParamValue v = other_values(e).front();
    e.access.set(p, v);
    EXPECT_TRUE(e.value(p) == v) << e.field();
    for (const Parameter& f : parameter_table())
      if (&f != &e) {
        EXPECT_TRUE(f.value(p) == f.default_value()) << e.field() << " moved " << f.field();
      }
  }
}

TEST(ParameterTable, DefaultsAreRunParamsDefaults) {
  EXPECT_NO_THROW(validate(RunParams{}));
  // Every entry moved, then set back to the table's default: the defaults of RunParams{}.
  RunParams p;
  for (const Parameter& e : parameter_table()) e.access.set(p, other_values(e).front());
  for (const Parameter& e : parameter_table()) EXPECT_FALSE(e.value(p) == e.default_value()) << e.field();
  for (const Parameter& e : parameter_table()) e.access.set(p, e.default_value());
  EXPECT_TRUE(params_equal(p, RunParams{}));
  EXPECT_EQ(params_to_json(p).dump(), params_to_json(RunParams{}).dump());
  for (const Parameter& e : parameter_table()) {
    EXPECT_EQ(e.kind(), static_cast<ParamKind>(e.default_value().index())) << e.field();
    EXPECT_EQ(e.kind() == ParamKind::choice, !e.names.empty()) << e.field();
    EXPECT_TRUE(e.range.any() || e.kind() == ParamKind::number || e.kind() == ParamKind::integer) << e.field();
    EXPECT_FALSE(e.doc.empty()) << e.field();
  }
}

TEST(ParameterTable, EveryEntryRoundTripsThroughJsonExactly) {
  for (const Parameter& e : parameter_table()) {
    std::size_t tried = 0;
    for (const ParamValue& v : other_values(e)) {
      RunParams p;
      e.access.set(p, v);
      if (!valid(p)) continue;
      ++tried;
      const nlohmann::json j = params_to_json(p);
      EXPECT_TRUE(j.at(std::string(e.group)).contains(std::string(e.key))) << e.field();
      const RunParams q = params_from_json(nlohmann::json::parse(j.dump()));
      EXPECT_TRUE(e.value(q) == v) << e.field() << " = " << value_text(e, v);
      EXPECT_TRUE(params_equal(p, q)) << e.field();
      EXPECT_EQ(params_to_json(q).dump(), j.dump()) << e.field();
    }
    EXPECT_GE(tried, 1u) << e.field() << ": no value other than the default is valid";
  }
}

// The keys every result.json has had since the first: the only entries written at their default. A
// new entry is left out at its default (the table's default policy), so no golden changes; one added
// to this list changes every result.json written from then on.
// A choice set in code rather than read by name (a RunParams built by a caller) is checked too: an
// index beyond the names would index past them when the result is written.
TEST(ParameterTable, AChoiceIndexBeyondItsNamesIsRefused) {
  RunParams p;
  p.material.rule = static_cast<FailureRuleIndex>(find_parameter("material.rule")->names.size());
  EXPECT_EQ(field_validate_refuses(p), "material.rule");
  p.material.rule = static_cast<FailureRuleIndex>(-1);
  EXPECT_EQ(field_validate_refuses(p), "material.rule");
  p.material.rule = static_cast<FailureRuleIndex>(1);
  EXPECT_EQ(field_validate_refuses(p), "");
}

TEST(ParameterTable, OnlyTheFirstKeysAreWrittenAtTheirDefault) {
  const std::set<std::string> first = {
      "geometry.width", "geometry.height", "geometry.dx", "geometry.h_over_dx", "geometry.skin_over_dx",
      "geometry.lateral_roller", "material.density", "material.youngs", "material.poisson", "material.phi0_deg",
      "material.phi1_deg", "material.k1", "material.k2", "material.failure", "heterogeneity.weibull_m",
      "heterogeneity.weibull_x0", "heterogeneity.mean_matched", "heterogeneity.seed", "heterogeneity.uniform_cohesion",
      "loading.platen_velocity", "loading.platen", "numerics.dt", "numerics.steps", "numerics.av_alpha",
      "numerics.av_beta", "numerics.av_eta", "numerics.gradient_correction", "numerics.jaumann",
      "numerics.curve_every", "numerics.ae_bin"};
  for (const Parameter& e : parameter_table())
    EXPECT_EQ(e.written == Written::always, first.count(e.field()) == 1) << e.field();
  const Parameter added{"numerics", "new_key", field<&RunParams::numerics, &Numerics::ae_bin>, "", {}, "a new line"};
  EXPECT_EQ(added.written, Written::unless_default);
}

// params_diff: every entry, both sides, whatever a file left out.
TEST(ParameterTable, ParamsDiffNamesExactlyTheEntriesThatDiffer) {
  EXPECT_TRUE(params_diff(RunParams{}, RunParams{}).empty());
  for (const Parameter& e : parameter_table()) {
    RunParams p;
    e.access.set(p, other_values(e).front());
    for (const auto& [a, b] : {std::pair{RunParams{}, p}, std::pair{p, RunParams{}}}) {
      const auto d = params_diff(a, b);
      ASSERT_EQ(d.size(), 1u) << e.field();
      EXPECT_EQ(d[0].parameter, &e);
      EXPECT_TRUE(d[0].from == e.value(a) && d[0].to == e.value(b)) << e.field();
      EXPECT_EQ(d[0].text(), e.field() + ": " + value_text(e, e.value(a)) + " -> " + value_text(e, e.value(b)));
    }
  }
  // A key one side's file omits (written only when not the default) compares as its default.
  const RunParams unilateral = params_from_json(nlohmann::json::parse(R"({"loading": {"contact": "unilateral"}})"));
  const auto d = params_diff(RunParams{}, unilateral);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "loading.contact: bilateral -> unilateral");
  EXPECT_EQ(params_diff(unilateral, RunParams{})[0].text(), "loading.contact: unilateral -> bilateral");
  RunParams two;
  two.material.phi1_deg = 6;
  two.numerics.steps = 10;
  const auto both = params_diff(RunParams{}, two);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].text(), "material.phi1_deg: 5 -> 6");  // table order
  EXPECT_EQ(both[1].text(), "numerics.steps: 9000 -> 10");
}

// A new parameter is its member plus one line of the table (docs/developing.md, Adding a parameter):
// with band_h's line taken out, the table is as it was before the crack band rule existed; putting
// the line back is adding it, and the file format, the files written before, the comparisons (the
// gate's and the golden's parameters rows are params_diff), validation and the reference follow
// with no other edit.
TEST(ParameterTable, ANewParameterIsOneTableLine) {
  const nlohmann::json change = nlohmann::json::parse(R"({"material": {"band_h": 0.002}})");
  nlohmann::json written_before;
  {
    ParameterLineOutForTesting before("material.band_h");
    written_before = params_to_json(RunParams{});
    EXPECT_FALSE(written_before.at("material").contains("band_h"));
    EXPECT_EQ(refused_field([&] { read_params(change); }), "material.band_h");  // an unknown key
    EXPECT_EQ(parameter_reference_markdown().find("band_h"), std::string::npos);

    before.add_back();  // the new line
    // A file written before it reads as the default, and at the default nothing is written: the
    // goldens and results written before it stay the same documents, byte for byte.
    EXPECT_TRUE(params_equal(read_params(written_before), RunParams{}));
    EXPECT_EQ(params_to_json(RunParams{}).dump(), written_before.dump());
  }
  // Read, written, read back, compared, range-checked and documented by its line alone.
  const RunParams p = params_from_json(change);
  EXPECT_EQ(p.material.band_h, 0.002);
  EXPECT_EQ(params_to_json(p).at("material").at("band_h"), 0.002);
  EXPECT_TRUE(params_equal(read_params(params_to_json(p)), p));
  const auto d = params_diff(RunParams{}, p);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "material.band_h: 0.0012 -> 0.002");
  EXPECT_EQ(refused_field([] { params_from_json(nlohmann::json::parse(R"({"material": {"band_h": -1}})")); }),
            "material.band_h");
  EXPECT_NE(parameter_reference_markdown().find("`material.band_h` | number | 0.0012 | m | (0, 1]"), std::string::npos);
}

TEST(ParameterTable, OnlyTheMarkedEntriesAreLeftOutAtTheirDefault) {
  const nlohmann::json j = params_to_json(RunParams{});
  for (const Parameter& e : parameter_table())
    EXPECT_EQ(j.contains(std::string(e.group)) && j.at(std::string(e.group)).contains(std::string(e.key)),
              e.written == Written::always)
        << e.field();
}

// A value just outside each bound is refused naming the field, the bound or the value just inside
// passes the range check; for every entry with a range, written once.
TEST(ParameterTable, EveryRangeIsEnforced) {
  for (const Parameter& e : parameter_table()) {
    if (e.range.any()) continue;
    const bool integer = e.kind() == ParamKind::integer;
    auto as_value = [&](double v) { return integer ? ParamValue(static_cast<int>(v)) : ParamValue(v); };
    auto step = [&](double v, double toward) { return integer ? v + (toward > v ? 1 : -1) : std::nextafter(v, toward); };
    auto probe = [&](double v, bool inside, const char* what) {
      RunParams p;
      e.access.set(p, as_value(v));
      if (inside) EXPECT_NO_THROW(check_range(e, p)) << e.field() << " " << what << " " << v;
      else EXPECT_EQ(field_validate_refuses(p), e.field()) << e.field() << " " << what << " " << v;
    };
    for (const auto& [bound, outward] : {std::pair{e.range.lower, -kInf}, {e.range.upper, kInf}}) {
      if (!bound) continue;
      const double b = bound->value;
      probe(bound->closed ? step(b, outward) : b, false, "just outside");
      probe(bound->closed ? b : step(b, -outward), true, "just inside");
    }
    if (!integer) {
      probe(std::nan(""), false, "nan");
      probe(kInf, false, "inf");
      probe(-kInf, false, "-inf");
    }
  }
}

// The messages validate() gave before the table, field for field.
TEST(ParameterTable, RangeMessages) {
  const std::pair<const char*, const char*> expected[] = {
      {"geometry.width", "must be finite and positive (m)"},
      {"geometry.height", "must be finite and positive (m)"},
      {"geometry.dx", "must be finite and positive (m)"},
      {"geometry.h_over_dx", "must lie in [0.8, 5]"},
      {"geometry.skin_over_dx", "must lie in [0, 2]"},
      {"material.density", "must be finite and positive (kg/m^3)"},
      {"material.youngs", "must be finite and positive (Pa)"},
      {"material.poisson", "must lie in (-1, 0.5)"},
      {"material.phi0_deg", "must lie in (0, 90) degrees"},
      {"material.phi1_deg", "must lie in (0, 90) degrees"},
      {"material.k1", "must lie in (0, 1]"},
      {"material.k2", "must lie in (0, 1]"},
      {"material.band_h", "must lie in (0, 1] m"},
      {"material.onset_length", "must lie in (0, 0.05] m"},
      {"heterogeneity.weibull_m", "must lie in (0, 100]"},
      {"heterogeneity.weibull_x0", "must be finite and positive (Pa)"},
      {"heterogeneity.uniform_cohesion", "must be finite and >= 0 (Pa; 0 = Weibull)"},
      {"heterogeneity.cell", "must be finite and >= 0 (m; 0 = one draw per particle)"},
      {"loading.platen_velocity", "must lie in [0, 100) m/s"},
      {"numerics.dt", "must be finite and positive (s)"},
      {"numerics.steps", "must lie in [0, 1e8]"},
      {"numerics.av_alpha", "must be finite and >= 0"},
      {"numerics.av_beta", "must be finite and >= 0"},
      {"numerics.av_eta", "must be finite and positive"},
      {"numerics.curve_every", "must be >= 1"},
      {"numerics.ae_bin", "must be >= 1"},
      {"ae.cluster_radius", "must lie in [0, 1] m"},
      {"ae.cluster_duration", "must lie in [0, 1] s"},
  };
  std::size_t ranged = 0;
  for (const Parameter& e : parameter_table()) ranged += !e.range.any();
  EXPECT_EQ(ranged, std::size(expected));
  for (const auto& [field, message] : expected) {
    const Parameter* e = find_parameter(field);
    ASSERT_NE(e, nullptr) << field;
    RunParams p;
    e->access.set(p, e->kind() == ParamKind::integer ? ParamValue(-1000000000) : ParamValue(-kInf));
    try {
      check_range(*e, p);
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& err) {
      EXPECT_EQ(err.field, field);
      EXPECT_EQ(err.reason, message) << field;
    }
  }
}

// The cross-field checks keep their place among the ranges: the first bad field is reported.
TEST(ParameterTable, ValidateReportsTheFirstBadFieldInTheOrderBefore) {
  RunParams p;
  p.geometry.dx = -1;
  p.geometry.width = -1;
  EXPECT_EQ(field_validate_refuses(p), "geometry.dx");
  RunParams q;
  q.geometry.width = 0.0505;  // not a whole number of dx: reported before h_over_dx's range
  q.geometry.h_over_dx = 5;
  EXPECT_EQ(field_validate_refuses(q), "geometry.width");
  RunParams r;
  r.material.phi1_deg = 40;  // beyond phi0: reported before k1's range
  r.material.k1 = 2;
  EXPECT_EQ(field_validate_refuses(r), "material.phi1_deg");
  RunParams s;
  s.heterogeneity.weibull_m = 0.01;  // below the shape that stays finite: before cell's range
  s.heterogeneity.cell = -1;
  EXPECT_EQ(field_validate_refuses(s), "heterogeneity.weibull_m");
  RunParams t;
  t.heterogeneity.cell = 1e-12;  // too many cells: before platen_velocity's range
  t.loading.platen_velocity = -1;
  EXPECT_EQ(field_validate_refuses(t), "heterogeneity.cell");
  RunParams u;
  u.numerics.dt = 1e-6;  // beyond the Courant limit: after every range
  u.numerics.ae_bin = 0;
  EXPECT_EQ(field_validate_refuses(u), "numerics.ae_bin");
}

TEST(ParameterTable, Texts) {
  EXPECT_EQ(number_text(1e8), "1e8");
  EXPECT_EQ(number_text(1.5e-7), "1.5e-7");
  EXPECT_EQ(number_text(0.8), "0.8");
  EXPECT_EQ(number_text(100), "100");
  EXPECT_EQ(number_text(25e9), "2.5e10");
  EXPECT_EQ(number_text(-1), "-1");
  EXPECT_EQ(range_text(Range{gt(0), lt(90)}), "(0, 90)");
  EXPECT_EQ(range_text(Range{ge(0), le(1e8)}), "[0, 1e8]");
  EXPECT_EQ(range_text(Range{gt(0)}), "> 0");
  EXPECT_EQ(range_text(Range{ge(1)}), ">= 1");
  EXPECT_EQ(range_text(Range{}), "");
  const Parameter& platen = *find_parameter("loading.platen");
  EXPECT_EQ(value_text(platen, Choice{1}), "bonded");
  EXPECT_EQ(value_text(*find_parameter("heterogeneity.seed"), std::uint64_t{2020}), "2020");
}

}  // namespace
}  // namespace rocksph
