#include "verification/report/report_figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "verification/documents/atomic_file.hpp"
#include "verification/documents/format.hpp"
#include "verification/report/gnuplot.hpp"
#include "verification/documents/provenance.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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
        name, width, height, "# " + name + ": made by rocksph's report (verification/report/report.cpp). Re-run: gnuplot " + name + ".gp\n", body);
    outputs.push_back({"figures/" + name + ".gp", sha256_file(plot_.dir() / (name + ".gp"))});
    outputs.push_back({"figures/" + name + ".png", sha256_file(png)});
  }

  const fs::path& dir() const { return plot_.dir(); }
  std::vector<HashedOutput> outputs;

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

std::string map_axes(const ReportRun& r) {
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

double aspect_of(const ReportRun& r) { return static_cast<double>(r.ny()) / static_cast<double>(r.nx()); }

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
void fig2(Figures& f, const std::vector<ReportRun>& runs) {
  double cmin = 1e300, cmax = -1e300;
  std::vector<std::vector<double>> coh;
  for (const ReportRun& r : runs) {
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
    const ReportRun& r = runs[k];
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


// Fig. 3: stress-strain curves.
void fig3(Figures& f, const std::vector<ReportRun>& runs, const ReportRun* seq, const std::vector<Fig4Stage>& stages) {
  std::ostringstream body, peaks;
  peaks << "# strain_1e-3 peak_stress_MPa scheme\n";
  double max_strain = 0;
  for (const ReportRun& r : runs) max_strain = std::max(max_strain, r.number("summary.final_strain"));
  for (const ReportRun& r : runs) {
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
    const ReportRun& r = runs[k];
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

std::vector<int> state_array(const ReportRun& r, const std::string& path) {
  auto v = r.sized(path, r.n());
  std::vector<int> out(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<int>(v[i]);
  return out;
}

struct InitialPositions {
  std::vector<double> x, y;  // mm
};

InitialPositions initial_positions(const ReportRun& r) {
  std::size_t n = r.n();
  auto x0 = initial(r.sized("final_state.x_mm", n), r.sized("final_state.ux_mm", n));
  auto y0 = initial(r.sized("final_state.y_mm", n), r.sized("final_state.uy_mm", n));
  return {std::move(x0), std::move(y0)};
}

// Fig. 4 and Fig. 5: failure maps side by side at the particles' initial positions under one title,
// with the mode legend drawn once for all of them.
class FailureMaps {
 public:
  // `top`: the pixels above the plot areas, for the figure's title and the panels' titles.
  FailureMaps(Figures& f, std::size_t panels, int width, int top, const ReportRun& axes, const std::string& title)
      : f_(f), panels_(panels), width_(width), top_(top),
        height_(map_canvas_height(panels, width, kLeft, kRight, top, kBottom, aspect_of(axes))) {
    body_ << "set multiplot title " << gp_text(title) << "\n" << map_axes(axes) << "unset key\n"
          << mode_legend(width_, height_);
  }

  // Panel k: the states of run r's particles at `at`, written to the data file `dat`.
  void panel(std::size_t k, const ReportRun& r, const std::string& dat, const InitialPositions& at,
             const std::vector<int>& state, const std::string& title) {
    f_.data(dat, failure_blocks(at.x, at.y, state));
    body_ << "set title " << gp_text(title) << "\n"
          << rocksph::panel(k, panels_, width_, height_, kLeft, kRight, top_, kBottom)
          << failure_plot(dat, 0.5 * r.dx(), false);
    // The legend's objects and labels are set once; later panels would draw them again.
    if (k == 0) body_ << "unset object\nunset label\n";
  }

  void render(const std::string& name) {
    body_ << "unset multiplot\n";
    f_.render(name, width_, height_, body_.str());
  }

 private:
  static constexpr int kLeft = 75, kRight = 15, kBottom = 110;  // margins in pixels
  Figures& f_;
  std::size_t panels_;
  int width_, top_, height_;
  std::ostringstream body_;
};

// Fig. 4: failure sequence of one run at six stages.
void fig4(Figures& f, const ReportRun& r, const std::vector<Fig4Stage>& stages) {
  std::size_t n = r.n();
  const InitialPositions at = initial_positions(r);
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
  FailureMaps maps(f, stages.size(), std::max(900, 300 * static_cast<int>(stages.size())), 140, r,
                   "Fig. 4  Failure sequence of " + r.label() +
                       ": particles failed by each stage, in the mode of their AE event, at their initial positions");
  for (std::size_t k = 0; k < stages.size(); ++k) {
    std::vector<int> st(n, 0);
    int failed = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (fail[i] >= 0 && fail[i] <= stages[k].step) st[i] = mode[i] == 1 ? 1 : 2, ++failed;
    maps.panel(k, r, std::string("fig4_") + kPanel[k] + ".dat", at, st,
               std::string("(") + kPanel[k] + ") " + stages[k].what + "\nε_a = " +
                   format_number(stages[k].strain * 1e3, "%.3f") + "×10^{-3}, step " + std::to_string(stages[k].step) +
                   "\n" + std::to_string(failed) + " failed");
  }
  maps.render("fig4_failure_sequence");
}

// Fig. 5: final failure maps.
void fig5(Figures& f, const std::vector<ReportRun>& runs) {
  FailureMaps maps(f, runs.size(), std::max(600, 360 * static_cast<int>(runs.size())), 120, runs[0],
                   "Fig. 5  Final failure maps (ε_a at the end of the run), at the particles' initial positions");
  for (std::size_t k = 0; k < runs.size(); ++k) {
    const ReportRun& r = runs[k];
    const InitialPositions at = initial_positions(r);
    auto st = state_array(r, "final_state.state");
    int sh = 0, te = 0;
    for (int s : st) sh += s == 2, te += s == 1;
    maps.panel(k, r, "fig5_scheme" + std::to_string(r.scheme) + ".dat", at, st,
               std::string("(") + kPanel[k] + ") " + r.label() + "\nshear " + std::to_string(sh) + ", tensile " +
                   std::to_string(te));
  }
  maps.render("fig5_failure_maps");
}

// Fig. 6: AE rate and cumulative AE.
void fig6(Figures& f, const std::vector<ReportRun>& runs) {
  int cols = runs.size() == 1 ? 1 : 2;
  int rows = static_cast<int>((runs.size() + 1) / 2);
  std::ostringstream body, peaks;
  peaks << "# peak_strain_1e-3 cumulative_AE_at_peak scheme\n";
  for (const ReportRun& r : runs)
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
    const ReportRun& r = runs[k];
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

}  // namespace

std::vector<Fig4Stage> fig4_stages(const ReportRun& r) {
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
  std::vector<Fig4Stage> st = {{first, 0, "first failure"},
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

char panel_letter(std::size_t k) { return kPanel[k]; }

std::vector<HashedOutput> draw_report_figures(const fs::path& out_dir, const std::vector<ReportRun>& runs,
                                              const ReportRun& sequence, const std::vector<Fig4Stage>& stages) {
  Figures f(out_dir);
  fig2(f, runs);
  fig3(f, runs, &sequence, stages);
  fig4(f, sequence, stages);
  fig5(f, runs);
  fig6(f, runs);
  return f.outputs;
}

}  // namespace rocksph
