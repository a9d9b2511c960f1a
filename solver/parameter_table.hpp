#pragma once
// Every parameter of RunParams, declared once: its place in the config file (group and key), its
// member, kind, unit, range and one line of documentation. The config file's reading and writing,
// params_equal, validate()'s per-field ranges and the README's parameter reference all loop over
// this table, so a new parameter is its struct member plus one line of the table.
// Metadata only: no I/O and no JSON here (verification/documents/config.cpp reads and writes the file).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>
#include <vector>

#include "solver/params.hpp"

namespace rocksph {

// An enumerator as its index into the parameter's names (the enumerator's value).
struct Choice {
  int index = 0;
  friend bool operator==(Choice, Choice) = default;
};

// One parameter's value; the alternatives are the kinds, in the order of ParamKind.
using ParamValue = std::variant<double, int, bool, std::uint64_t, Choice>;
enum class ParamKind { number, integer, boolean, seed, choice };

// One end of a range: the value and whether the value itself is allowed.
struct Bound {
  double value = 0;
  bool closed = false;
};
constexpr Bound gt(double v) { return {v, false}; }
constexpr Bound ge(double v) { return {v, true}; }
constexpr Bound lt(double v) { return {v, false}; }
constexpr Bound le(double v) { return {v, true}; }

// Numbers and integers only; a number with a range must also be finite.
struct Range {
  constexpr Range() = default;
  constexpr Range(Bound lo) : lower(lo) {}
  constexpr Range(Bound lo, Bound hi) : lower(lo), upper(hi) {}
  std::optional<Bound> lower, upper;
  bool any() const { return !lower && !upper; }
};

// Whether a parameter is written when it holds its default. unless_default: the files written before
// the parameter existed have no such key, and a missing key reads as the default, so they stay the
// same parameters key for key.
enum class Written { always, unless_default };

// How a table entry reaches its member of RunParams.
struct Access {
  ParamKind kind;
  ParamValue (*get)(const RunParams&);
  void (*set)(RunParams&, const ParamValue&);
};

namespace detail {
template <class T>
constexpr ParamKind kind_of() {
  if constexpr (std::is_same_v<T, double>) return ParamKind::number;
  else if constexpr (std::is_same_v<T, int>) return ParamKind::integer;
  else if constexpr (std::is_same_v<T, bool>) return ParamKind::boolean;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return ParamKind::seed;
  else {
    static_assert(std::is_enum_v<T>, "a parameter is a double, int, bool, uint64_t or enum");
    return ParamKind::choice;
  }
}
template <auto Group, auto Member>
using member_t = std::remove_cvref_t<decltype(std::declval<RunParams&>().*Group.*Member)>;

template <auto Group, auto Member>
ParamValue get(const RunParams& p) {
  const auto& v = p.*Group.*Member;
  if constexpr (std::is_enum_v<member_t<Group, Member>>) return Choice{static_cast<int>(v)};
  else return v;
}
template <auto Group, auto Member>
void set(RunParams& p, const ParamValue& v) {
  using T = member_t<Group, Member>;
  if constexpr (std::is_enum_v<T>) p.*Group.*Member = static_cast<T>(std::get<Choice>(v).index);
  else p.*Group.*Member = std::get<T>(v);
}
}  // namespace detail

// The member p.*Group.*Member, e.g. field<&RunParams::geometry, &Geometry::dx>.
template <auto Group, auto Member>
inline constexpr Access field{detail::kind_of<detail::member_t<Group, Member>>(), &detail::get<Group, Member>,
                              &detail::set<Group, Member>};

struct Parameter {
  std::string_view group;  // "geometry": the config file's object
  std::string_view key;    // "dx": the key in it, the member's name
  Access access;
  std::string_view unit;   // SI; empty for ratios and counts
  Range range;
  std::string_view doc;    // one line
  std::span<const std::string_view> names = {};  // kind choice: the names, by enumerator value
  Written written = Written::unless_default;  // a new parameter never changes a file at its default
  std::string_view range_note = {};  // said with the range, e.g. "0 = Weibull"
  // The short name rocksph drop gives it ("phi0" for phi0_deg: drop's names before the table
  // drove it); empty: the key.
  std::string_view alias = {};

  ParamKind kind() const { return access.kind; }
  std::string field() const;           // "geometry.dx"
  std::string_view short_name() const { return alias.empty() ? key : alias; }
  ParamValue value(const RunParams& p) const { return access.get(p); }
  ParamValue default_value() const { return access.get(RunParams{}); }
};

// The table, in the order of the config file's groups and keys (the order unknown-key messages list
// them in and type errors are found in).
std::span<const Parameter> parameter_table();

// The entry of a dotted field ("geometry.dx"); nullptr when there is none.
const Parameter* find_parameter(std::string_view field);

// The groups, in table order.
std::span<const std::string_view> parameter_groups();

// Throws InputError(field, "must ...") when the entry's value in p lies outside its range.
void check_range(const Parameter& e, const RunParams& p);

// check_range on the entries from index `from` through the one whose field is `through` (to the end
// when empty); returns the index after it. validate() interleaves its cross-field checks this way.
std::size_t check_ranges(const RunParams& p, std::size_t from, std::string_view through = {});

// Tests only: a new parameter is its member plus its one line of the table, and this shows the rest
// follows (tests/parameter_table_test.cpp, ANewParameterIsOneTableLine). While it lives, the line of
// `field` is out of the table, which is then as it was before that parameter existed; add_back() (or
// the destructor) puts it back where it was, which is what adding the line does. Entries' pointers
// taken while the table changes are not kept.
class ParameterLineOutForTesting {
 public:
  explicit ParameterLineOutForTesting(std::string_view field);
  ~ParameterLineOutForTesting();
  ParameterLineOutForTesting(const ParameterLineOutForTesting&) = delete;
  ParameterLineOutForTesting& operator=(const ParameterLineOutForTesting&) = delete;
  void add_back();

 private:
  std::size_t index_ = 0;
  std::optional<Parameter> line_;
};

// One parameter that differs between two parameter sets.
struct ParamChange {
  const Parameter* parameter;
  ParamValue from, to;
  std::string text() const;  // "material.phi1_deg: 5 -> 6"
};
// Every entry of the table whose value differs between a and b, in table order. Both sides are whole
// RunParams, so a key one file omits (its default) compares as the default.
std::vector<ParamChange> params_diff(const RunParams& a, const RunParams& b);

// Texts for messages and the reference: a number as short as round-trips ("1e8", "0.8", "1.5e-7"),
// a range ("(0, 90)", "> 0", "[1, inf)" as ">= 1"), a value ("0.001", "9000", "true", "bonded").
std::string number_text(double v);
std::string range_text(const Range& r);
std::string value_text(const Parameter& e, const ParamValue& v);

}  // namespace rocksph
