#include "verification/report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "solver/params.hpp"
#include "verification/atomic_file.hpp"
#include "verification/format.hpp"
#include "verification/gnuplot.hpp"
#include "verification/paper.hpp"
#include "verification/provenance.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---------------------------------------------------------------- small helpers

// A gnuplot enhanced-text string in double quotes (title text with \n).
std::string gp_text(const std::string& s) {
  std::string q = "\"";
  for (char ch : s) {
    if (ch == '\n') {
      q += "\\n";
      continue;
    }
    if (ch == '"' || ch == '\\') q += '\\';
    q += ch;
  }
  return q + "\"";
}

std::string md_cell(std::string s) {
  std::string out;
  for (char ch : s) {
    if (ch == '|') out += "\\|";
    else if (ch == '\n') out += ' ';
    else out += ch;
  }
  return out;
}

// ---------------------------------------------------------------- one run's data

struct Run {
  int scheme = 0;
  double m = 0;
  const json* j = nullptr;
  fs::path file;
  std::string who;  // "scheme 2 result" for error messages

  double number(const std::string& path) const {
    const json* v = lookup(*j, path);
    if (!v || !v->is_number()) throw InputError(who + ": " + path, "missing or not a number");
    return v->get<double>();
  }
  std::vector<double> array(const std::string& path) const {
    const json* v = lookup(*j, path);
    if (!v || !v->is_array()) throw InputError(who + ": " + path, "missing or not an array");
    std::vector<double> out;
    out.reserve(v->size());
    for (std::size_t i = 0; i < v->size(); ++i) {
      if (!(*v)[i].is_number()) throw InputError(who + ": " + path + "[" + std::to_string(i) + "]", "not a number");
      out.push_back((*v)[i].get<double>());
    }
    return out;
  }
  std::vector<double> sized(const std::string& path, std::size_t n) const {
    auto a = array(path);
    if (a.size() != n)
      throw InputError(who + ": " + path, "has " + std::to_string(a.size()) + " values, expected " + std::to_string(n));
    return a;
  }
  int nx() const { return static_cast<int>(number("lattice.nx")); }
  int ny() const { return static_cast<int>(number("lattice.ny")); }
  double dx() const { return number("lattice.dx_mm"); }
  std::size_t n() const { return static_cast<std::size_t>(nx()) * static_cast<std::size_t>(ny()); }
  std::string label() const { return "scheme " + std::to_string(scheme) + ", m = " + format_number(m, "%g"); }
};

std::vector<Run> collect_runs(const ReportInputs& in) {
  std::vector<Run> runs;
  std::set<int> seen;
  for (std::size_t k = 0; k < in.results.size(); ++k) {
    const SchemeResult& s = in.results[k];
    Run r;
    r.j = &s.result;
    r.file = s.file;
    r.who = s.file.empty() ? "result " + std::to_string(k + 1) : s.file.string();
    const json* m = lookup(s.result, "parameters.heterogeneity.weibull_m");
    if (!m || !m->is_number()) throw InputError(r.who + ": parameters.heterogeneity.weibull_m", "missing or not a number");
    r.m = m->get<double>();
    r.scheme = s.scheme;
    if (r.scheme == 0)
      for (int n = 1; n <= kPaperSchemes; ++n)
        if (scheme_shape(n) == r.m) r.scheme = n;
    if (r.scheme < 1 || r.scheme > kPaperSchemes)
      throw InputError(r.who + ": parameters.heterogeneity.weibull_m",
                       "m = " + format_number(r.m, "%g") + " is none of the paper's schemes (" + paper_shape_list() + ")");
    if (!seen.insert(r.scheme).second)
      throw InputError(r.who, "a second result for scheme " + std::to_string(r.scheme));
    r.who = "scheme " + std::to_string(r.scheme) + " result (" + r.who + ")";
    runs.push_back(r);
  }
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.scheme < b.scheme; });
  return runs;
}

// ---------------------------------------------------------------- gnuplot

struct Hashed {
  std::string path;  // relative to out_dir
  std::string sha256;
};

class Figures {
 public:
  explicit Figures(const fs::path& out_dir) : plot_(out_dir / "figures", "the report's figures") {}

  void data(const std::string& name, const std::string& content) {
    write_file_atomic(plot_.dir() / name, content);
    outputs.push_back({"figures/" + name, sha256_hex(content)});
  }

  // Writes NAME.gp and renders it (through a temporary PNG, renamed on success); both are hashed.
  void render(const std::string& name, int width, int height, const std::string& body) {
    const fs::path png = plot_.render(
        name, width, height, "# " + name + ": made by rocksph's report (verification/report.cpp). Re-run: gnuplot " + name + ".gp\n", body);
    outputs.push_back({"figures/" + name + ".gp", sha256_file(plot_.dir() / (name + ".gp"))});
    outputs.push_back({"figures/" + name + ".png", sha256_file(png)});
  }

  const fs::path& dir() const { return plot_.dir(); }
  std::vector<Hashed> outputs;

 private:
  Gnuplot plot_;
};

// Colours and dash types for schemes 1-4 (colour-blind safe, distinguishable in grey by dashes).
const char* kSchemeColour[5] = {"", "#0072b2", "#e69f00", "#009e73", "#cc0000"};
const int kSchemeDash[5] = {1, 1, 2, 4, 5};
const char* kIntact = "#d9d9d9";
const char* kTensile = "#0072b2";
const char* kShear = "#d62728";
const char kPanel[] = "abcdefgh";

// A tick step of 1, 2 or 5 times a power of ten, about span/5.
double nice_step(double span) {
  double raw = span / 5, p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string map_axes(const Run& r) {
  double w = r.nx() * r.dx(), h = r.ny() * r.dx();
  std::ostringstream os;
  os << "set size ratio -1\nset xrange [0:" << format_number(w, "%g") << "]\nset yrange [0:" << format_number(h, "%g") << "]\n"
     << "set xlabel 'x (mm)'\nset ylabel 'y (mm)'\nset xtics " << format_number(nice_step(w), "%g")
     << " out nomirror\nset ytics " << format_number(nice_step(h), "%g") << " out nomirror\n";
  return os.str();
}

// Panel k of n side by side on a width x height canvas, with margins in pixels: every panel gets the
// same plot area whatever its labels and keys.
std::string panel(std::size_t k, std::size_t n, int width, int height, int left, int right, int top, int bottom) {
  double pw = 1.0 / static_cast<double>(n);
  std::ostringstream os;
  os << "set lmargin at screen " << format_number(k * pw + static_cast<double>(left) / width, "%.5f") << "\n"
     << "set rmargin at screen " << format_number((k + 1) * pw - static_cast<double>(right) / width, "%.5f") << "\n"
     << "set tmargin at screen " << format_number(1.0 - static_cast<double>(top) / height, "%.5f") << "\n"
     << "set bmargin at screen " << format_number(static_cast<double>(bottom) / height, "%.5f") << "\n";
  return os.str();
}

// Canvas height for n map panels side by side, each plot area exactly to scale (height/width = aspect).
int map_canvas_height(std::size_t n, int width, int left, int right, int top, int bottom, double aspect) {
  double plot_w = static_cast<double>(width) / static_cast<double>(n) - left - right;
  return static_cast<int>(std::lround(plot_w * aspect)) + top + bottom;
}

double aspect_of(const Run& r) { return static_cast<double>(r.ny()) / static_cast<double>(r.nx()); }

// Failure map data: three index blocks (intact, tensile, shear) of "x0 y0" in mm; each block starts
// with a point far outside the plot so that no block is empty (gnuplot refuses empty blocks).
std::string failure_blocks(const std::vector<double>& x0, const std::vector<double>& y0, const std::vector<int>& state) {
  std::ostringstream os[3];
  for (int b = 0; b < 3; ++b) os[b] << "-1000 -1000\n";
  for (std::size_t i = 0; i < x0.size(); ++i) {
    int s = state[i] < 0 || state[i] > 2 ? 0 : state[i];
    os[s] << format_number(x0[i], "%.6g") << " " << format_number(y0[i], "%.6g") << "\n";
  }
  return "# x0_mm y0_mm: block 0 intact, 1 tensile-failed, 2 shear-failed (first row a dummy outside the plot)\n" +
         os[0].str() + "\n\n" + os[1].str() + "\n\n" + os[2].str();
}

// The mode legend of the failure maps, drawn once at the bottom centre of the canvas (a key would wrap
// inside a narrow panel): three swatches and their names.
std::string mode_legend(int width, int height) {
  const char* names[3] = {"intact", "tensile-failed", "shear-failed"};
  const char* colours[3] = {kIntact, kTensile, kShear};
  std::ostringstream os;
  double y = 22.0;  // px above the bottom
  for (int k = 0; k < 3; ++k) {
    double cx = width / 2.0 + (k - 1) * 190.0;
    os << "set object " << 10 + k << " rect from screen " << format_number((cx - 60) / width, "%.5f") << ", screen "
       << format_number((y - 7) / height, "%.5f") << " to screen " << format_number((cx - 44) / width, "%.5f") << ", screen "
       << format_number((y + 7) / height, "%.5f") << " fc rgb '" << colours[k] << "' fs solid 1.0 border lc rgb '#777777'\n";
    os << "set label " << 10 + k << " '" << names[k] << "' at screen " << format_number((cx - 36) / width, "%.5f") << ", screen "
       << format_number(y / height, "%.5f") << " left\n";
  }
  return os.str();
}

// Intact squares are drawn 3% larger so that antialiasing leaves no seams between them; failed ones
// are exact 1-dx squares on top.
std::string failure_plot(const std::string& dat, double half, bool titles) {
  std::string h = format_number(half, "%g"), hi = format_number(half * 1.03, "%g");
  auto t = [&](const char* s) { return titles ? std::string("title '") + s + "'" : std::string("notitle"); };
  return "plot " + gp_str(dat) + " index 0 using 1:2:(" + hi + "):(" + hi + ") with boxxyerror fs solid 1.0 noborder lc rgb '" +
         kIntact + "' " + t("intact") + ", \\\n     '' index 1 using 1:2:(" + h + "):(" + h +
         ") with boxxyerror fs solid 1.0 noborder lc rgb '" + kTensile + "' " + t("tensile") + ", \\\n     '' index 2 using 1:2:(" +
         h + "):(" + h + ") with boxxyerror fs solid 1.0 noborder lc rgb '" + kShear + "' " + t("shear") + "\n";
}

std::vector<double> initial(const std::vector<double>& x, const std::vector<double>& u) {
  std::vector<double> out(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) out[i] = x[i] - u[i];
  return out;
}

// Fig. 2: cohesion maps.
void fig2(Figures& f, const std::vector<Run>& runs) {
  double cmin = 1e300, cmax = -1e300;
  std::vector<std::vector<double>> coh;
  for (const Run& r : runs) {
    coh.push_back(r.sized("cohesion_MPa", r.n()));
    for (double c : coh.back()) cmin = std::min(cmin, c), cmax = std::max(cmax, c);
  }
  const int width = std::max(520, 380 * static_cast<int>(runs.size()));
  const int height = map_canvas_height(runs.size(), width, 70, 105, 80, 70, aspect_of(runs[0]));
  std::ostringstream body;
  body << "set multiplot title \"Fig. 2  Cohesion c of each scheme: one uniform field, Weibull shape m (common colour scale)\"\n"
       << map_axes(runs[0]) << "set cblabel 'c (MPa)' offset char 1.5, 0\nset cbrange [" << format_number(std::floor(cmin), "%g") << ":"
       << format_number(std::ceil(cmax), "%g") << "]\n"
       << "set palette defined (0 '#440154', 1 '#3b528b', 2 '#21918c', 3 '#5ec962', 4 '#fde725')\n"
       << "set colorbox vertical user origin graph 1.04, graph 0 size graph 0.06, graph 1\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    int nx = r.nx(), ny = r.ny();
    double dx = r.dx();
    std::ostringstream dat;
    dat << "# x_mm y_mm c_MPa, particle centres of the " << nx << "x" << ny << " lattice, one scan line per row\n";
    for (int row = 0; row < ny; ++row) {
      for (int col = 0; col < nx; ++col)
        dat << format_number((col + 0.5) * dx, "%.6g") << " " << format_number((row + 0.5) * dx, "%.6g") << " "
            << format_number(coh[k][static_cast<std::size_t>(row) * nx + col], "%.6g") << "\n";
      dat << "\n";
    }
    std::string name = "fig2_scheme" + std::to_string(r.scheme) + ".dat";
    f.data(name, dat.str());
    body << panel(k, runs.size(), width, height, 70, 105, 80, 70);
    body << "set title " << gp_text(std::string("(") + kPanel[r.scheme] + ") " + r.label()) << "\n";
    body << "plot " << gp_str(name) << " using 1:2:3 with image notitle\n";
  }
  body << "unset multiplot\n";
  f.render("fig2_cohesion", width, height, body.str());
}

struct Stage {
  int step;
  double strain;
  std::string what;
};

// Six steps of a run for Fig. 4: first failure, two pre-peak, the peak, two post-peak.
std::vector<Stage> fig4_stages(const Run& r) {
  auto steps = r.array("curve.step");
  auto strains = r.array("curve.strain");
  int peak = static_cast<int>(r.number("summary.peak_step"));
  int last = steps.empty() ? peak : static_cast<int>(steps.back());
  last = std::max(last, peak);
  std::vector<int> fail;
  for (double s : r.sized("final_state.fail_step", r.n()))
    if (s >= 0) fail.push_back(static_cast<int>(s));
  std::sort(fail.begin(), fail.end());
  int first = fail.empty() ? peak / 3 : std::min(fail.front(), peak);
  // Step at which the cumulative count of failures first reaches `count`.
  auto reach = [&](double count) {
    if (fail.empty()) return -1;
    std::size_t k = static_cast<std::size_t>(std::clamp(std::ceil(count), 1.0, static_cast<double>(fail.size())));
    return fail[k - 1];
  };
  std::size_t before = static_cast<std::size_t>(std::upper_bound(fail.begin(), fail.end(), peak) - fail.begin());
  auto clamp_step = [](int s, int lo, int hi) { return std::min(std::max(s, lo), hi); };
  int b = reach(before / 3.0), c = reach(2.0 * before / 3.0);
  if (b < 0 || b <= first || b >= peak) b = first + (peak - first) / 3;
  if (c < 0 || c <= b || c >= peak) c = b + (peak - b) / 2;
  double after = static_cast<double>(fail.size() - before);
  int e = after >= 2 ? reach(before + after / 2.0) : -1;
  if (e <= peak || e >= last) e = peak + (last - peak) / 2;
  std::vector<Stage> st = {{first, 0, "first failure"},
                           {clamp_step(b, first, peak), 0, "pre-peak"},
                           {clamp_step(c, first, peak), 0, "pre-peak"},
                           {peak, 0, "peak σ_c"},
                           {clamp_step(e, peak, last), 0, "post-peak"},
                           {last, 0, "end of run"}};
  // Strain of a step: ε_a is linear in the step (ε_a = t v / H); from the curve's sampling.
  double per_step = 0;
  if (steps.size() >= 2 && steps.back() != steps.front())
    per_step = (strains.back() - strains.front()) / (steps.back() - steps.front());
  else if (peak > 0)
    per_step = r.number("summary.peak_strain") / peak;
  double s0 = steps.empty() ? 0 : strains.front() - per_step * steps.front();
  for (auto& s : st) s.strain = s0 + per_step * s.step;
  st[3].strain = r.number("summary.peak_strain");
  return st;
}

// Fig. 3: stress-strain curves.
void fig3(Figures& f, const std::vector<Run>& runs, const Run* seq, const std::vector<Stage>& stages) {
  std::ostringstream body, peaks;
  peaks << "# strain_1e-3 peak_stress_MPa scheme\n";
  double max_strain = 0;
  for (const Run& r : runs) max_strain = std::max(max_strain, r.number("summary.final_strain"));
  for (const Run& r : runs) {
    auto strain = r.array("curve.strain");
    auto stress = r.sized("curve.stress_MPa", strain.size());
    std::ostringstream dat;
    dat << "# strain_1e-3 stress_MPa (" << r.label() << ")\n";
    for (std::size_t i = 0; i < strain.size(); ++i)
      dat << format_number(strain[i] * 1e3, "%.8g") << " " << format_number(stress[i], "%.8g") << "\n";
    f.data("fig3_scheme" + std::to_string(r.scheme) + ".dat", dat.str());
    peaks << format_number(r.number("summary.peak_strain") * 1e3, "%.8g") << " " << format_number(r.number("summary.peak_stress_MPa"), "%.8g")
          << " " << r.scheme << "\n";
  }
  f.data("fig3_peaks.dat", peaks.str());
  body << "set title \"Fig. 3  Axial stress σ_a against axial strain ε_a (peaks marked)\"\n"
       << "set xlabel 'ε_a (10^{-3})'\nset ylabel 'σ_a (MPa)'\nset grid lc rgb '#dddddd'\n"
       << "set key top left box opaque\nset xrange [0:" << format_number(max_strain * 1e3, "%.8g") << "]\n";
  std::string plot = "plot ";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    plot += gp_str("fig3_scheme" + std::to_string(r.scheme) + ".dat") + " using 1:2 with lines lw 2.5 dt " +
            std::to_string(kSchemeDash[r.scheme]) + " lc rgb '" + kSchemeColour[r.scheme] + "' title " +
            gp_text("m = " + format_number(r.m, "%g") + " (scheme " + std::to_string(r.scheme) + ")") + ", \\\n     ";
    plot += "'fig3_peaks.dat' every ::" + std::to_string(k) + "::" + std::to_string(k) +
            " using 1:2 with points pt 7 ps 1.6 lc rgb '" + kSchemeColour[r.scheme] + "' notitle, \\\n     ";
  }
  plot += "keyentry with points pt 7 ps 1.6 lc rgb 'black' title 'peak (ε_c, σ_c)'";
  if (seq) {
    std::ostringstream pts;
    pts << "# strain_1e-3 stress_MPa label: the Fig. 4 stages on the " << seq->label() << " curve\n";
    auto strain = seq->array("curve.strain");
    auto stress = seq->sized("curve.stress_MPa", strain.size());
    auto steps = seq->sized("curve.step", strain.size());
    for (std::size_t k = 0; k < stages.size(); ++k) {
      // σ_a at the stage: the nearest curve sample (the peak: the summary's).
      double sig = 0;
      if (k == 3) {
        sig = seq->number("summary.peak_stress_MPa");
      } else if (!steps.empty()) {
        std::size_t best = 0;
        for (std::size_t i = 0; i < steps.size(); ++i)
          if (std::abs(steps[i] - stages[k].step) < std::abs(steps[best] - stages[k].step)) best = i;
        sig = stress[best];
      }
      pts << format_number(stages[k].strain * 1e3, "%.8g") << " " << format_number(sig, "%.8g") << " " << kPanel[k] << "_1\n";
    }
    f.data("fig3_fig4_stages.dat", pts.str());
    plot += ", \\\n     'fig3_fig4_stages.dat' using 1:2 with points pt 6 ps 1.4 lw 1.5 lc rgb 'black' title " +
            gp_text("Fig. 4 stages a_1-f_1 (scheme " + std::to_string(seq->scheme) + ")") +
            ", \\\n     '' using 1:2:3 with labels offset char 0.9,0.9 notitle";
  }
  body << plot << "\n";
  f.render("fig3_stress_strain", 1100, 760, body.str());
}

std::vector<int> state_array(const Run& r, const std::string& path) {
  auto v = r.sized(path, r.n());
  std::vector<int> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<int>(v[i]);
  return out;
}

// Fig. 4: failure sequence of one run at six stages.
void fig4(Figures& f, const Run& r, const std::vector<Stage>& stages) {
  std::size_t n = r.n();
  auto x0 = initial(r.sized("final_state.x_mm", n), r.sized("final_state.ux_mm", n));
  auto y0 = initial(r.sized("final_state.y_mm", n), r.sized("final_state.uy_mm", n));
  auto fail = state_array(r, "final_state.fail_step");
  auto final_state = state_array(r, "final_state.state");
  // The mode of each particle's AE event (the event list); the final state where it has none.
  std::vector<int> mode(n, 0);
  for (std::size_t i = 0; i < n; ++i) mode[i] = final_state[i];
  if (const json* ev = lookup(*r.j, "events"); ev && ev->is_array()) {
    for (const auto& e : *ev) {
      if (!e.is_object() || !e.contains("particle") || !e["particle"].is_number_integer() || !e.contains("mode") ||
          !e["mode"].is_string())
        throw InputError(r.who + ": events", "each event needs an integer particle and a mode");
      long p = e["particle"].get<long>();
      if (p < 0 || static_cast<std::size_t>(p) >= n) throw InputError(r.who + ": events.particle", "out of range");
      mode[static_cast<std::size_t>(p)] = e["mode"].get<std::string>() == "tensile" ? 1 : 2;
    }
  }
  const int width = std::max(900, 300 * static_cast<int>(stages.size()));
  const int height = map_canvas_height(stages.size(), width, 75, 15, 140, 110, aspect_of(r));
  std::ostringstream body;
  body << "set multiplot title "
       << gp_text("Fig. 4  Failure sequence of " + r.label() +
                  ": particles failed by each stage, in the mode of their AE event, at their initial positions")
       << "\n"
       << map_axes(r) << "unset key\n" << mode_legend(width, height);
  for (std::size_t k = 0; k < stages.size(); ++k) {
    std::vector<int> st(n, 0);
    int failed = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (fail[i] >= 0 && fail[i] <= stages[k].step) st[i] = mode[i] == 1 ? 1 : 2, ++failed;
    std::string name = std::string("fig4_") + kPanel[k] + ".dat";
    f.data(name, failure_blocks(x0, y0, st));
    body << "set title " << gp_text(std::string("(") + kPanel[k] + ") " + stages[k].what + "\nε_a = " +
                                    format_number(stages[k].strain * 1e3, "%.3f") + "×10^{-3}, step " +
                                    std::to_string(stages[k].step) + "\n" + std::to_string(failed) + " failed")
         << "\n"
         << panel(k, stages.size(), width, height, 75, 15, 140, 110) << failure_plot(name, 0.5 * r.dx(), false);
    if (k == 0) body << "unset object\nunset label\n";
  }
  body << "unset multiplot\n";
  f.render("fig4_failure_sequence", width, height, body.str());
}

// Fig. 5: final failure maps.
void fig5(Figures& f, const std::vector<Run>& runs) {
  const int width = std::max(600, 360 * static_cast<int>(runs.size()));
  const int height = map_canvas_height(runs.size(), width, 75, 15, 120, 110, aspect_of(runs[0]));
  std::ostringstream body;
  body << "set multiplot title "
       << gp_text("Fig. 5  Final failure maps (ε_a at the end of the run), at the particles' initial positions") << "\n"
       << map_axes(runs[0]) << "unset key\n" << mode_legend(width, height);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    std::size_t n = r.n();
    auto x0 = initial(r.sized("final_state.x_mm", n), r.sized("final_state.ux_mm", n));
    auto y0 = initial(r.sized("final_state.y_mm", n), r.sized("final_state.uy_mm", n));
    auto st = state_array(r, "final_state.state");
    int sh = 0, te = 0;
    for (int s : st) sh += s == 2, te += s == 1;
    std::string name = "fig5_scheme" + std::to_string(r.scheme) + ".dat";
    f.data(name, failure_blocks(x0, y0, st));
    body << "set title " << gp_text(std::string("(") + kPanel[k] + ") " + r.label() + "\nshear " + std::to_string(sh) +
                                    ", tensile " + std::to_string(te))
         << "\n"
         << panel(k, runs.size(), width, height, 75, 15, 120, 110) << failure_plot(name, 0.5 * r.dx(), false);
    if (k == 0) body << "unset object\nunset label\n";
  }
  body << "unset multiplot\n";
  f.render("fig5_failure_maps", width, height, body.str());
}

// Fig. 6: AE rate and cumulative AE.
void fig6(Figures& f, const std::vector<Run>& runs) {
  int cols = runs.size() == 1 ? 1 : 2;
  int rows = static_cast<int>((runs.size() + 1) / 2);
  std::ostringstream body, peaks;
  peaks << "# peak_strain_1e-3 cumulative_AE_at_peak scheme\n";
  for (const Run& r : runs)
    peaks << format_number(r.number("summary.peak_strain") * 1e3, "%.8g") << " " << format_number(r.number("summary.ae_before_peak"), "%g")
          << " " << r.scheme << "\n";
  f.data("fig6_peaks.dat", peaks.str());
  body << "set multiplot layout " << rows << "," << cols << " title "
       << gp_text("Fig. 6  AE rate (events per 20 steps) and cumulative AE against ε_a; dashed line and circle: peak ε_c")
       << "\n"
       << "set xlabel 'ε_a (10^{-3})'\nset ylabel 'AE rate (events / 20 steps)'\nset y2label 'cumulative AE (events)'\n"
       << "set ytics nomirror\nset y2tics\nset yrange [0:*]\nset y2range [0:*]\nset offsets 0, 0, graph 0.1, 0\n"
       << "set key top left box opaque font ',10'\nset grid lc rgb '#eeeeee'\n";
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const Run& r = runs[k];
    auto strain = r.array("ae.strain");
    auto events = r.sized("ae.events", strain.size());
    auto cum = r.sized("ae.cumulative", strain.size());
    std::ostringstream dat;
    dat << "# strain_1e-3 events_per_bin cumulative (" << r.label() << ")\n";
    for (std::size_t i = 0; i < strain.size(); ++i)
      dat << format_number(strain[i] * 1e3, "%.8g") << " " << format_number(events[i], "%g") << " " << format_number(cum[i], "%g") << "\n";
    std::string name = "fig6_scheme" + std::to_string(r.scheme) + ".dat";
    f.data(name, dat.str());
    double pk = r.number("summary.peak_strain") * 1e3;
    body << "set xrange [0:" << format_number(r.number("summary.final_strain") * 1e3, "%.8g") << "]\n";
    body << "set title " << gp_text(std::string("(") + kPanel[k] + ") " + r.label()) << "\n"
         << "set arrow 1 from " << format_number(pk, "%.8g") << ", graph 0 to " << format_number(pk, "%.8g")
         << ", graph 1 nohead dt 2 lw 1.5 lc rgb '#555555'\n"
         << "plot " << gp_str(name) << " using 1:2 with impulses lw 2 lc rgb '" << kTensile << "' title 'AE rate', \\\n"
         << "     '' using 1:3 axes x1y2 with lines lw 2.5 lc rgb '" << kShear << "' title 'cumulative AE', \\\n"
         << "     'fig6_peaks.dat' every ::" << k << "::" << k
         << " using 1:2 axes x1y2 with points pt 6 ps 2 lw 2 lc rgb 'black' title 'peak ε_c'\n";
  }
  body << "unset multiplot\n";
  f.render("fig6_acoustic_emission", cols == 1 ? 800 : 1400, rows == 1 ? 560 : 1040, body.str());
}

// ---------------------------------------------------------------- Markdown

// A paper trend that one cohesion field does not show is a finding about the paper, not a failure
// of the software: it is reported ("not reproduced") but does not fail the report.
bool is_paper_trend(const Check& c) { return c.name.rfind("trend.", 0) == 0; }

std::string check_table(const std::vector<Check>& checks) {
  std::ostringstream os;
  os << "| check | expected | measured | tolerance | unit | result | what is compared |\n"
     << "|---|---|---|---|---|---|---|\n";
  for (const Check& c : checks)
    os << "| `" << md_cell(c.name) << "` | " << format_number(c.expected, "%.6g") << " | " << format_number(c.measured, "%.6g") << " | "
       << format_number(c.tolerance, "%.3g") << " | " << md_cell(c.unit) << " | "
       << (c.pass ? "pass" : (is_paper_trend(c) ? "*not reproduced*" : "**FAIL**")) << " | " << md_cell(c.note) << " |\n";
  return os.str();
}

std::string golden_markdown(const GoldenComparison& c) {
  std::ostringstream os;
  os << "### Scheme " << c.scheme;
  if (c.weibull_m > 0) os << " (m = " << format_number(c.weibull_m, "%g") << ")";
  os << "\n\n";
  if (!c.label.empty()) os << md_cell(c.label) << "\n\n";
  os << (c.pass ? "**PASS**: every metric within tolerance" : "**FAIL**: moved beyond tolerance: ");
  if (!c.pass)
    for (std::size_t i = 0; i < c.moved.size(); ++i) os << (i ? ", " : "") << "`" << c.moved[i] << "`";
  os << ". Fingerprint: " << (c.fingerprints_match ? "bitwise identical" : "differs (informational)") << ".\n\n";
  os << "| metric | golden | actual | difference | tolerance | result | note |\n|---|---|---|---|---|---|---|\n";
  for (const auto& r : c.rows) {
    std::string diff = std::isnan(r.difference) ? "—" : format_number(r.difference, "%.3g");
    std::string verdict = r.pass ? "pass" : (r.informational ? "differs (informational)" : "**FAIL**");
    os << "| `" << r.metric << "` | " << md_cell(r.golden) << " | " << md_cell(r.actual) << " | " << diff << " | "
       << md_cell(r.tolerance) << " | " << verdict << " | " << md_cell(r.note) << " |\n";
  }
  if (c.worst.empty()) {
    os << "\nWorst curve points: none, σ_a agrees at all " << c.curve_samples << " compared samples.\n\n";
  } else {
    os << "\nWorst curve points:\n\n| step | ε_a (10^-3) | golden σ_a (MPa) | actual σ_a (MPa) | difference (MPa) |\n"
       << "|---|---|---|---|---|\n";
    for (const auto& p : c.worst)
      os << "| " << p.step << " | " << format_number(p.strain * 1e3, "%.4f") << " | " << format_number(p.golden, "%.8g") << " | "
         << format_number(p.actual, "%.8g") << " | " << format_number(p.difference, "%.4g") << " |\n";
    os << "\n";
  }
  return os.str();
}

std::string table1(const std::vector<Run>& runs) {
  std::ostringstream os;
  os << "| scheme | m | σ_c (MPa) | paper | ε_c (10^-3) | paper | AE before peak | paper | final AE | paper | "
        "AE % of particles | paper | before-peak share of final AE | paper | max AE rate (events / 20 steps) | "
        "at ε_a (10^-3) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Run& r : runs) {
    const PaperTable1Row* p = nullptr;
    for (const auto& row : paper_table1())
      if (row.scheme == r.scheme) p = &row;
    double before = r.number("summary.ae_before_peak"), total = r.number("summary.ae_total");
    double particles = static_cast<double>(r.n());
    auto paper_int = [](int v) { return v > 0 ? std::to_string(v) : std::string("—"); };
    std::string paper_share = p && p->ae_before_peak > 0 && p->ae_final > 0
                                  ? format_number(100.0 * p->ae_before_peak / p->ae_final, "%.1f") + "%"
                                  : "—";
    os << "| " << r.scheme << " | " << format_number(r.m, "%g") << " | " << format_number(r.number("summary.peak_stress_MPa"), "%.2f")
       << " | — | " << format_number(r.number("summary.peak_strain") * 1e3, "%.3f") << " | — | " << format_number(before, "%g") << " | "
       << paper_int(p ? p->ae_before_peak : 0) << " | " << format_number(total, "%g") << " | " << paper_int(p ? p->ae_final : 0)
       << " | " << format_number(100.0 * total / particles, "%.1f") << "% | "
       << (p && p->ae_percent > 0 ? format_number(p->ae_percent, "%.1f") + "%" : "—") << " | "
       << (total > 0 ? format_number(100.0 * before / total, "%.1f") + "%" : "—") << " | " << paper_share << " | "
       << format_number(r.number("summary.ae_rate_max"), "%g") << " | " << format_number(r.number("summary.ae_rate_max_strain") * 1e3, "%.3f")
       << " |\n";
  }
  return os.str();
}

std::string provenance_value(const json& p, const std::string& key) {
  const json* v = lookup(p, key);
  if (!v) return "—";
  return v->is_string() ? v->get<std::string>() : v->dump();
}

// ---------------------------------------------------------------- Markdown to HTML


std::string image_src(const std::string& src, const fs::path& base) {
  if (src.rfind("http", 0) == 0 || src.rfind("data:", 0) == 0) return src;
  fs::path p = fs::path(src).is_absolute() ? fs::path(src) : base / src;
  std::string bytes = read_file(p, "figure");
  return "data:image/png;base64," + base64(bytes);
}

std::string inline_html(const std::string& s, const fs::path& base) {
  std::string o;
  std::size_t i = 0;
  while (i < s.size()) {
    char ch = s[i];
    if (ch == '\\' && i + 1 < s.size() && std::string("|*`[]()!\\").find(s[i + 1]) != std::string::npos) {
      o += html_escape(std::string(1, s[i + 1]));
      i += 2;
    } else if (ch == '`') {
      std::size_t e = s.find('`', i + 1);
      if (e == std::string::npos) {
        o += "`";
        ++i;
      } else {
        o += "<code>" + html_escape(s.substr(i + 1, e - i - 1)) + "</code>";
        i = e + 1;
      }
    } else if (ch == '*' && s.compare(i, 2, "**") == 0 && s.find("**", i + 2) != std::string::npos) {
      std::size_t e = s.find("**", i + 2);
      o += "<strong>" + inline_html(s.substr(i + 2, e - i - 2), base) + "</strong>";
      i = e + 2;
    } else if ((ch == '!' && i + 1 < s.size() && s[i + 1] == '[') || ch == '[') {
      bool img = ch == '!';
      std::size_t open = img ? i + 1 : i;
      std::size_t close = s.find("](", open);
      std::size_t end = close == std::string::npos ? close : s.find(')', close);
      if (close == std::string::npos || end == std::string::npos) {
        o += html_escape(std::string(1, ch));
        ++i;
        continue;
      }
      std::string text = s.substr(open + 1, close - open - 1), url = s.substr(close + 2, end - close - 2);
      if (img)
        o += "<img alt=\"" + html_escape(text) + "\" src=\"" + image_src(url, base) + "\">";
      else
        o += "<a href=\"" + html_escape(url) + "\">" + inline_html(text, base) + "</a>";
      i = end + 1;
    } else {
      o += html_escape(std::string(1, ch));
      ++i;
    }
  }
  return o;
}

std::vector<std::string> table_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::string cur;
  std::size_t i = 0, n = line.size();
  while (n > 0 && (line[n - 1] == ' ' || line[n - 1] == '\r')) --n;
  if (i < n && line[i] == '|') ++i;
  for (; i < n; ++i) {
    if (line[i] == '\\' && i + 1 < n && line[i + 1] == '|') {
      cur += "\\|";
      ++i;
    } else if (line[i] == '|') {
      cells.push_back(cur);
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  if (!cur.empty() && cur.find_first_not_of(' ') != std::string::npos) cells.push_back(cur);
  for (auto& c : cells) {
    std::size_t a = c.find_first_not_of(' '), b = c.find_last_not_of(' ');
    c = a == std::string::npos ? "" : c.substr(a, b - a + 1);
  }
  return cells;
}

std::string sha_entry_path(const fs::path& p) { return p.string(); }

}  // namespace

std::string html_escape(std::string_view s) {
  std::string o;
  for (char ch : s) {
    switch (ch) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += ch;
    }
  }
  return o;
}

// ---------------------------------------------------------------- public

std::string base64(std::string_view bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string o;
  o.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                 static_cast<unsigned char>(bytes[i + 2]);
    o += t[(v >> 18) & 63];
    o += t[(v >> 12) & 63];
    o += t[(v >> 6) & 63];
    o += t[v & 63];
  }
  if (i + 1 == bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    o += t[(v >> 18) & 63];
    o += t[(v >> 12) & 63];
    o += "==";
  } else if (i + 2 == bytes.size()) {
    unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8);
    o += t[(v >> 18) & 63];
    o += t[(v >> 12) & 63];
    o += t[(v >> 6) & 63];
    o += '=';
  }
  return o;
}

std::string markdown_to_html(const std::string& md, const fs::path& base) {
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ostringstream o;
  std::string para;
  auto flush_para = [&] {
    if (!para.empty()) o << "<p>" << inline_html(para, base) << "</p>\n";
    para.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```", 0) == 0) {
      flush_para();
      o << "<pre>";
      for (++i; i < lines.size() && lines[i].rfind("```", 0) != 0; ++i) o << html_escape(lines[i]) << "\n";
      o << "</pre>\n";
    } else if (!l.empty() && l[0] == '#') {
      flush_para();
      std::size_t lvl = l.find_first_not_of('#');
      if (lvl == std::string::npos || lvl > 6 || l[lvl] != ' ') {
        para += l;
        continue;
      }
      o << "<h" << lvl << ">" << inline_html(l.substr(lvl + 1), base) << "</h" << lvl << ">\n";
    } else if (!l.empty() && l[0] == '|') {
      flush_para();
      o << "<table>\n";
      bool header = true;
      for (; i < lines.size() && !lines[i].empty() && lines[i][0] == '|'; ++i) {
        auto cells = table_cells(lines[i]);
        bool sep = !cells.empty() && std::all_of(cells.begin(), cells.end(), [](const std::string& c) {
          return !c.empty() && c.find_first_not_of("-: ") == std::string::npos;
        });
        if (sep) continue;
        o << "<tr>";
        for (const auto& c : cells) {
          std::string cls = c.find("**FAIL**") != std::string::npos ? " class=\"fail\"" : (c == "pass" ? " class=\"pass\"" : "");
          o << (header ? "<th>" : "<td" + cls + ">") << inline_html(c, base) << (header ? "</th>" : "</td>");
        }
        o << "</tr>\n";
        header = false;
      }
      --i;
      o << "</table>\n";
    } else if (l.rfind("- ", 0) == 0) {
      flush_para();
      o << "<ul>\n";
      for (; i < lines.size() && lines[i].rfind("- ", 0) == 0; ++i) o << "<li>" << inline_html(lines[i].substr(2), base) << "</li>\n";
      --i;
      o << "</ul>\n";
    } else if (l.find_first_not_of(" \t\r") == std::string::npos) {
      flush_para();
    } else {
      if (!para.empty()) para += ' ';
      para += l;
    }
  }
  flush_para();
  return o.str();
}

bool report_passes(const ReportInputs& in) {
  for (const auto& c : in.verify)
    if (!c.pass) return false;
  for (const auto& c : in.trends)
    if (!c.pass && !is_paper_trend(c)) return false;
  for (const auto& g : in.golden)
    if (!g.pass) return false;
  return true;
}

void write_report(const ReportInputs& in, const fs::path& out_dir) {
  std::vector<Run> runs = collect_runs(in);
  fs::create_directories(out_dir);
  std::vector<Hashed> outputs;
  std::ostringstream md;

  md << "# " << in.title << "\n\n";
  md << "Reproduction of SHU Qin, WANG Xue-bin, ZHAO Yang-feng, BAI Xue-yuan, \"Numerical simulation of failure "
        "processes of heterogeneous rock specimens under assumption of invariant spherical stress during stress drop\", "
        "Rock and Soil Mechanics 41(10):3465-3472, 2020 (doi 10.16285/j.rsm.2020.0077): Figs. 2-6 and Table 1, "
        "from the runs of this build, with the verification checks, the trend checks against the paper and the "
        "golden comparisons.\n\n";
  md << "- build: rocksph " << provenance_value(in.provenance, "version") << ", commit `"
     << provenance_value(in.provenance, "git_commit") << "` (dirty: " << provenance_value(in.provenance, "git_dirty")
     << "), " << provenance_value(in.provenance, "compiler") << ", `" << provenance_value(in.provenance, "cxx_flags")
     << "`\n";
  md << "- made: " << provenance_value(in.provenance, "date_utc") << " on " << provenance_value(in.provenance, "cpu")
     << "\n";
  if (const auto r = in.provenance.find("reference"); r != in.provenance.end() && r->is_object() && r->contains("path"))
    md << "- reference data: `" << provenance_value(*r, "path") << "` (" << provenance_value(*r, "chosen_by")
       << "; SHA-256 of its " << provenance_value(*r, "files") << " files `" << provenance_value(*r, "sha256") << "`)\n";
  md << "- overall: " << (report_passes(in) ? "**PASS**" : "**FAIL**") << " (details in the summary at the end)\n\n";

  Run const* seq = nullptr;
  std::vector<Stage> stages;
  if (!runs.empty()) {
    Figures f(out_dir);
    seq = &runs.back();  // scheme 4 when present (the paper's Fig. 4), else the highest scheme given
    stages = fig4_stages(*seq);
    fig2(f, runs);
    fig3(f, runs, seq, stages);
    fig4(f, *seq, stages);
    fig5(f, runs);
    fig6(f, runs);
    outputs = f.outputs;
  }

  md << "## Table 1: statistics of the schemes\n\n";
  if (runs.empty()) {
    md << "No result was given: no table and no figures.\n\n";
  } else {
    md << table1(runs) << "\n";
    md << "Measured beside the paper's numbers where its text gives them (SPEC.md §9): AE before the peak "
       << paper_ae_before_peak_change(" → ") << " and final AE " << paper_ae_total_change(" → ") << " ("
       << paper_ae_percent_change(" → ") << " of the 5000 particles) for m = " << format_number(scheme_shape(1), "%g") << " → "
       << format_number(scheme_shape(kPaperSchemes), "%g")
       << "; its intermediate values "
          "and its σ_c, ε_c are not in the text (—). The paper: σ_c, ε_c and the maximum AE rate rise with m, the "
          "maximum AE rate comes after the peak, and the before-peak share of the final AE is largest for scheme 2, "
          "then 1 and 3, smallest for scheme 4. σ_c is the maximum of σ_a over every step, ε_c its strain; the AE "
          "rate counts the failure events in bins of 20 steps.\n\n";
  }

  if (!runs.empty()) {
    md << "## Figures\n\n";
    md << "![Fig. 2: cohesion maps](figures/fig2_cohesion.png)\n\n";
    md << "**Fig. 2.** Cohesion c (MPa) of each particle, at the particle centres of the lattice, for each scheme (the "
          "paper's Figs. 2(b)-(e)). The same uniform draw at every position in every scheme, so the maps are "
          "rank-identical; a smaller m spreads c further. Common colour scale; axes in mm, to scale.\n\n";
    md << "![Fig. 3: stress-strain curves](figures/fig3_stress_strain.png)\n\n";
    md << "**Fig. 3.** σ_a (MPa, compression-positive, signed: the mean σ_yy of the top two layers) against ε_a "
          "(10^-3); filled circles: the peaks (ε_c, σ_c); open circles a_1-f_1: the stages of Fig. 4 on the "
       << seq->label() << " curve.\n\n";
    md << "![Fig. 4: failure sequence](figures/fig4_failure_sequence.png)\n\n";
    md << "**Fig. 4.** Failure sequence of " << seq->label()
       << ": the particles failed by each stage (step ≤ the stage's step, from final_state.fail_step), coloured by "
          "the mode of their AE event (blue tensile, red shear, grey intact), drawn as 1-dx squares at their "
          "initial positions (x_mm - ux_mm), to scale. Stages: ";
    for (std::size_t k = 0; k < stages.size(); ++k)
      md << (k ? "; " : "") << "(" << kPanel[k] << ") " << stages[k].what << " at step " << stages[k].step
         << ", ε_a = " << format_number(stages[k].strain * 1e3, "%.3f") << "×10^-3";
    md << ". The two pre-peak stages are where a third and two thirds of the pre-peak failures have happened, the "
          "first post-peak stage where half of the post-peak failures have.\n\n";
    md << "![Fig. 5: final failure maps](figures/fig5_failure_maps.png)\n\n";
    md << "**Fig. 5.** Final failure maps (end of the run) of each scheme: the final state of each particle (red "
          "shear-failed, including tensile-failed particles that later failed in shear; blue tensile-failed; grey "
          "intact) at its initial position, to scale.\n\n";
    md << "![Fig. 6: acoustic emission](figures/fig6_acoustic_emission.png)\n\n";
    md << "**Fig. 6.** AE rate (events per 20 steps, impulses, left axis) and cumulative AE (line, right axis) "
          "against ε_a (10^-3), per scheme; the dashed line and the open circle on the cumulative curve mark the "
          "peak strain ε_c.\n\n";
  }

  md << "## Verification checks\n\n";
  if (in.verify.empty())
    md << "No verification checks were given.\n\n";
  else
    md << check_table(in.verify) << "\n";

  md << "## Trend checks against the paper\n\n";
  if (in.trends.empty())
    md << "No trend checks were given.\n\n";
  else
    md << "Per run: the sanity of its bookkeeping and curve (these must pass). Then the paper's trends over the four "
          "schemes (SPEC.md §9), each measured as the share of consecutive scheme pairs that follow it. One cohesion "
          "field decides a trend only where the difference between schemes exceeds the field-to-field noise (AE counts "
          "move by about ±30%); a trend this field does not show is reported as *not reproduced*, a finding about the "
          "paper's single-field result rather than a failure, and the ensemble section judges it over many fields.\n\n"
       << check_table(in.trends) << "\n";

  md << "## Golden comparison\n\n";
  if (in.golden.empty())
    md << "No golden comparison was given.\n\n";
  else
    for (const auto& g : in.golden) md << golden_markdown(g);

  // Extra sections (the ensemble section comes in here).
  for (std::size_t s = 0; s < in.extra.size(); ++s) {
    const ReportSection& sec = in.extra[s];
    md << "## " << sec.title << "\n\n" << sec.markdown << "\n\n";
    for (std::size_t k = 0; k < sec.figures.size(); ++k) {
      const fs::path& src = sec.figures[k];
      std::string name = "extra" + std::to_string(s + 1) + "_" + src.filename().string();
      fs::path dst = out_dir / "figures" / name;
      std::error_code ec;
      if (!(fs::exists(dst) && fs::equivalent(src, dst, ec))) write_file_atomic(dst, read_file(src, "figure"));
      outputs.push_back({"figures/" + name, sha256_file(dst)});
      md << "![" << sec.title << " " << k + 1 << "](figures/" << name << ")\n\n";
    }
  }

  md << "## Provenance\n\n| key | value |\n|---|---|\n";
  for (const char* key : {"version", "git_commit", "git_dirty", "compiler", "cxx_flags", "fp_flags", "build_type",
                          "os", "cpu", "threads", "date_utc", "command"})
    md << "| " << key << " | " << md_cell(provenance_value(in.provenance, key)) << " |\n";
  md << "\nThe full provenance and the SHA-256 of every input and output file are in `provenance.json` (not "
        "hashed there: `provenance.json` itself, and `report.html`, which is written after it and embeds the hashed "
        "figures).\n\n";

  // Summary of failures.
  md << "## Summary of failures\n\n";
  std::vector<std::string> failures;
  for (const auto& c : in.verify)
    if (!c.pass)
      failures.push_back("verify `" + c.name + "`: measured " + format_number(c.measured, "%.6g") + " " + c.unit + ", expected " +
                         format_number(c.expected, "%.6g") + " ± " + format_number(c.tolerance, "%.3g"));
  std::vector<std::string> findings;
  for (const auto& c : in.trends)
    if (!c.pass && is_paper_trend(c)) findings.push_back("`" + c.name + "`: " + c.note);
  for (const auto& c : in.trends)
    if (!c.pass && !is_paper_trend(c))
      failures.push_back("sanity `" + c.name + "`: measured " + format_number(c.measured, "%.6g") + " " + c.unit + ", expected " +
                         format_number(c.expected, "%.6g") + " ± " + format_number(c.tolerance, "%.3g") +
                         (c.note.empty() ? "" : " (" + c.note + ")"));
  for (const auto& g : in.golden)
    if (!g.pass) {
      std::string m;
      for (const auto& x : g.moved) m += (m.empty() ? "`" : ", `") + x + "`";
      failures.push_back("golden scheme " + std::to_string(g.scheme) + (g.label.empty() ? "" : " (" + g.label + ")") +
                         ": moved beyond tolerance: " + m);
    }
  if (failures.empty()) {
    md << "No failures: " << in.verify.size() << " verification checks, the per-run sanity checks and "
       << in.golden.size() << " golden comparisons pass.\n";
  } else {
    md << failures.size() << " failure" << (failures.size() == 1 ? "" : "s") << ":\n\n";
    for (const auto& f : failures) md << "- " << md_cell(f) << "\n";
  }
  if (!findings.empty()) {
    md << "\nPaper trends not reproduced by this cohesion field (findings, not failures):\n\n";
    for (const auto& f : findings) md << "- " << md_cell(f) << "\n";
  }

  std::string md_text = md.str();
  write_file_atomic(out_dir / "report.md", md_text);
  outputs.push_back({"report.md", sha256_hex(md_text)});

  // provenance.json: inputs and outputs with their SHA-256.
  json prov;
  prov["schema"] = "rocksph.report-provenance/1";
  prov["provenance"] = in.provenance;
  prov["inputs"] = json::array();
  for (const Run& r : runs) {
    json e = {{"role", "result, " + r.label()}};
    if (!r.file.empty()) {
      e["path"] = sha_entry_path(r.file);
      e["sha256"] = sha256_file(r.file);
    } else {
      e["path"] = nullptr;
      e["sha256"] = sha256_hex(r.j->dump());
      e["note"] = "held in memory: SHA-256 of its compact JSON dump";
    }
    prov["inputs"].push_back(e);
  }
  for (const auto& p : in.input_files)
    prov["inputs"].push_back({{"role", "input"}, {"path", sha_entry_path(p)}, {"sha256", sha256_file(p)}});
  prov["outputs"] = json::array();
  for (const auto& o : outputs) prov["outputs"].push_back({{"path", o.path}, {"sha256", o.sha256}});
  prov["not_hashed"] = {
      {"provenance.json", "this file: it cannot hold its own hash"},
      {"report.html", "written after this file; the same content as report.md with the hashed PNGs embedded"}};
  prov["verdict"] = {{"pass", report_passes(in)},
                     {"failures", failures},
                     {"verify_checks", in.verify.size()},
                     {"trend_checks", in.trends.size()},
                     {"golden_comparisons", in.golden.size()}};
  prov["golden"] = json::array();
  for (const auto& g : in.golden) prov["golden"].push_back(comparison_to_json(g));
  write_file_atomic(out_dir / "provenance.json", prov.dump(2) + "\n");

  std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
                     html_escape(in.title) +
                     "</title>\n<style>\n"
                     "body{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}\n"
                     "table{border-collapse:collapse;margin:1em 0;font-size:88%}\n"
                     "th,td{border:1px solid #bbb;padding:3px 7px;text-align:left;vertical-align:top}\n"
                     "th{background:#eee}\ntr:nth-child(even) td{background:#fafafa}\n"
                     "td.fail{color:#b00000}\ntd.pass{color:#006400}\n"
                     "img{max-width:100%;border:1px solid #ddd}\ncode{background:#f3f3f3;padding:0 .2em}\n"
                     "pre{background:#f6f6f6;padding:.6em;overflow-x:auto}\n"
                     "</style>\n</head>\n<body>\n" +
                     markdown_to_html(md_text, out_dir) + "</body>\n</html>\n";
  write_file_atomic(out_dir / "report.html", html);
}

}  // namespace rocksph
