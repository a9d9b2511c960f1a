#include "verification/report/objectivity_report.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "solver/errors.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/format.hpp"
#include "verification/report/report_style.hpp"
#include "verification/report/gnuplot.hpp"

namespace rocksph {
namespace {

using json = nlohmann::json;

const json& objectivity_member(const json& j, const char* key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) throw InputError("objectivity." + path + key, "missing");
  return j.at(key);
}
// The section's numbers as every report section prints them (documents/format.hpp), n/a for none.
std::string number_or_na(double v, const char* pattern) { return format_number(v, pattern, "n/a"); }

std::string column_name(const json& rule, const json& path) {
  std::string name = rule.at("rule").get<std::string>() + ", " + path.at("path").get<std::string>();
  if (path.contains("h_mm")) name += " " + number_or_na(num(path.at("h_mm")), "%g") + " mm";
  return name;
}

}  // namespace

namespace {

using Columns = std::vector<std::pair<const json*, const json*>>;  // (rule, path)

// What the study is, its verdict criterion, the negative control, the power and the summary.
void introduction(std::ostringstream& md, const json& doc) {
  md << "The committed study `objectivity/objectivity.json` of the reference folder (`scripts/objectivity.sh`: "
        "`rocksph converge` once per rule, then `rocksph objectivity`; not re-run by `reproduce`). Each rule is refined "
        "on two paths with the material held fixed (the cohesion on 1 mm cells): at fixed h/dx = 1.2 (h shrinks with dx) "
        "and at fixed h (h/dx grows as dx halves; in SPH a band follows h, not dx). Verdict: "
     << objectivity_member(doc, "criterion", "").get<std::string>() << ".\n\n";
  if (doc.contains("negative_control"))
    md << "**Negative control** (the paper's AE count per area at fixed h/dx): "
       << doc["negative_control"].value("statement", std::string()) << ".\n\n";
  if (doc.contains("power")) md << "**Power**: " << doc.value("power", std::string()) << ".\n\n";
  for (const auto& line : doc.value("summary", json::array())) md << "- " << line.get<std::string>() << "\n";
  md << "\n";
}

// The table: a row per scheme and quantity, a column per rule and path; then why, in numbers.
void verdict_table(std::ostringstream& md, const Columns& columns, const std::set<int>& schemes, const json& quantities) {
  md << "| scheme | quantity |";
  for (const auto& [r, p] : columns) md << " " << column_name(*r, *p) << " |";
  md << "\n|---|---|";
  for (std::size_t k = 0; k < columns.size(); ++k) md << "---|";
  md << "\n";
  std::vector<std::string> reasons;
  for (int scheme : schemes)
    for (const auto& qn : quantities) {
      const std::string name = qn.get<std::string>();
      md << "| " << scheme << " | " << name << " |";
      for (const auto& [r, p] : columns) {
        std::string cell = "—";
        for (const auto& s : p->at("schemes"))
          if (s.at("scheme").get<int>() == scheme)
            for (const auto& q : s.at("quantities"))
              if (q.at("quantity") == name) {
                cell = q.at("objective").get<bool>() ? "**objective**" : "not objective";
                reasons.push_back("scheme " + std::to_string(scheme) + ", " + name + ", " + column_name(*r, *p) + ": " +
                                  q.value("why", std::string()));
              }
        md << " " << cell << " |";
      }
      md << "\n";
    }
  md << "\nWhy, in numbers (the behaviour of the three finest levels' seed means, the GCI of the finest, the last "
        "refinement's paired change with its 95% interval over the seeds):\n\n";
  for (const auto& line : reasons) md << "- " << line << "\n";
  md << "\n";
}

// One scheme's figure: a panel per quantity, a line per rule and path.
std::filesystem::path scheme_figure(const Gnuplot& gp, const std::filesystem::path& out_dir, int scheme,
                                    const Columns& columns, const json& quantities) {
  std::string dat, plot;
  std::size_t block = 0;
  std::map<std::string, std::string> panels;
  std::map<std::string, std::string> units;
  for (const auto& [r, p] : columns)
    for (const auto& s : p->at("schemes")) {
      if (s.at("scheme").get<int>() != scheme) continue;
      for (const auto& q : s.at("quantities")) {
        const std::string name = q.at("quantity");
        units[name] = q.value("unit", std::string());
        bool finite = false;
        dat += "# " + column_name(*r, *p) + " " + name + ": dx_mm mean min max\n";
        for (const auto& l : q.at("levels")) {
          finite = finite || std::isfinite(num(l.at("mean")));
          dat += number_or_na(num(l.at("dx_mm")), "%.6g") + " " + number_or_na(num(l.at("mean")), "%.8g") + " " + number_or_na(num(l.at("min")), "%.8g") +
                 " " + number_or_na(num(l.at("max")), "%.8g") + "\n";
        }
        dat += "\n\n";
        const std::size_t index = block++;
        if (!finite) continue;  // gnuplot refuses a plot without a point
        std::string& panel = panels[name];
        panel += std::string(panel.empty() ? "" : ", \\\n     ") + "'objectivity_scheme" + std::to_string(scheme) +
                 ".dat' index " + std::to_string(index) + " using 1:2:3:4 with yerrorlines lw 2 title " + gp_str(column_name(*r, *p));
      }
    }
  plot = "set multiplot layout 2,5\nset logscale x 2\nset xlabel 'dx (mm)'\nset grid lc rgb '#dddddd'\n"
         "set termoption noenhanced\nset key top left font ',7'\n";
  for (const auto& qn : quantities) {
    const std::string name = qn.get<std::string>();
    if (!panels.count(name)) continue;
    plot += "set title " + gp_str(name + " (" + units[name] + ")") + " font ',10'\nplot " + panels[name] + "\n";
  }
  plot += "unset multiplot\n";
  write_file_atomic(out_dir / ("objectivity_scheme" + std::to_string(scheme) + ".dat"), dat);
  return gp.render("objectivity_scheme" + std::to_string(scheme), 2000, 850,
                   "# the objectivity section of rocksph's report (verification/report/objectivity_report.cpp).\n"
                   "# Re-run: gnuplot objectivity_scheme" + std::to_string(scheme) + ".gp\n",
                   plot);
}

}  // namespace

ReportSection objectivity_section(const json& doc, const std::filesystem::path& out_dir) {
  if (!doc.is_object() || doc.value("schema", "") != "rocksph.objectivity/1")
    throw InputError("objectivity.schema", "must be rocksph.objectivity/1");
  const json& rules = objectivity_member(doc, "rules", "");
  const json& quantities = objectivity_member(doc, "quantities", "");
  ReportSection sec;
  sec.title = "Mesh objectivity: does a failure rule's result belong to the rock?";
  std::ostringstream md;
  introduction(md, doc);
  Columns columns;
  for (const auto& r : rules)
    for (const auto& p : objectivity_member(r, "paths", "rules[].")) columns.emplace_back(&r, &p);
  std::set<int> schemes;
  for (const auto& [r, p] : columns)
    for (const auto& s : objectivity_member(*p, "schemes", "rules[].paths[].")) schemes.insert(s.at("scheme").get<int>());
  verdict_table(md, columns, schemes, quantities);
  const Gnuplot gp(out_dir, "the objectivity figures");
  for (int scheme : schemes) sec.figures.push_back(scheme_figure(gp, out_dir, scheme, columns, quantities));
  sec.markdown = md.str();
  return sec;
}

}  // namespace rocksph
