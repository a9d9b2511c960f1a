#pragma once
// The Gutenberg-Richter b-value of an AE catalogue (log10 N(>= M) = a - b M): the slope whose fall
// before the peak is the classic precursor of failure in rock (Scholz 1968; Lockner 1993), computed
// from the magnitudes of solver/ae_catalogue.hpp. The estimator is the maximum-likelihood one for
// continuous magnitudes above a completeness magnitude Mc (Aki 1965; Utsu 1965), with Shi & Bolt's
// (1982) uncertainty, and Mc from the maximum curvature of the frequency-magnitude distribution
// (Wiemer & Wyss 2000) with Woessner & Wiemer's (2005, BSSA 95:684-698) +0.2 correction.
// Pure functions: no I/O, no exceptions; NaN marks "no estimate", never an infinity.
#include <limits>
#include <vector>

namespace rocksph {

// Completeness magnitude by maximum curvature (Wiemer & Wyss 2000) plus the +0.2 correction of
// Woessner & Wiemer (2005): bins of width `bin` aligned on multiples of bin (floor(M/bin)); Mc = lower
// edge of the most populated bin (the lowest such bin on a tie) + correction. The maximum curvature of
// the cumulative distribution is the peak of the non-cumulative one, the modal bin. NaN (and other
// non-finite) magnitudes are ignored. NaN if no finite magnitude, or if bin is not > 0.
double completeness_magnitude(const std::vector<double>& magnitudes, double bin = 0.1, double correction = 0.2);

struct BValue {
  bool sufficient = false;  // at least min_events magnitudes >= completeness (and a spread above it)
  int events = 0;           // magnitudes >= completeness
  double completeness = std::numeric_limits<double>::quiet_NaN();    // Mc used
  double mean_magnitude = std::numeric_limits<double>::quiet_NaN();  // of the events; NaN when none
  // Aki (1965)-Utsu maximum likelihood for continuous magnitudes: b = log10(e) / (mean(M) - Mc), over
  // M >= Mc; NaN unless sufficient. The magnitudes are not rounded to bins, so there is no half-bin
  // term (Utsu's Mc - dM/2).
  double b = std::numeric_limits<double>::quiet_NaN();
  // Shi & Bolt (1982): 2.30 b^2 sqrt(sum (M_i - mean)^2 / (n (n-1))); NaN unless sufficient.
  double sigma = std::numeric_limits<double>::quiet_NaN();
};

constexpr int kMinEventsForB = 100;  // Shi & Bolt: about 100 events for a stable b

// With Mc given (e.g. the whole catalogue's Mc applied to a stage of it). Non-finite magnitudes are
// ignored. sufficient needs events >= max(min_events, 2) (sigma needs two) and mean(M) > Mc: when
// every event sits at Mc the likelihood has no maximum (b would be infinite), so b and sigma stay NaN
// and sufficient is false though `events` still counts them. A non-finite Mc (NaN: no
// completeness) selects no events.
BValue b_value_above(const std::vector<double>& magnitudes, double completeness, int min_events = kMinEventsForB);

// Mc from completeness_magnitude(magnitudes).
BValue b_value(const std::vector<double>& magnitudes, int min_events = kMinEventsForB);

}  // namespace rocksph
