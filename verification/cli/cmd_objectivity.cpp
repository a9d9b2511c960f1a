// rocksph objectivity --study FILE [--study FILE ...] [--out DIR]
// The mesh-objectivity verdicts (verification/convergence/objectivity.hpp) from one convergence
// study per failure rule (rocksph converge, with its fixed-h path): DIR/objectivity.json,
// DIR/objectivity.md and its figures, and the summary lines. scripts/objectivity.sh runs the studies.
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "verification/cli/command.hpp"
#include "verification/cli/run_options.hpp"
#include "verification/convergence/objectivity.hpp"
#include "verification/documents/atomic_file.hpp"
#include "verification/documents/json.hpp"
#include "verification/report/objectivity_report.hpp"

namespace rocksph::cli {
namespace {

namespace fs = std::filesystem;

struct ObjectivityOpts {
  std::vector<std::string> studies;
  std::string out = "out/objectivity";
};

int objectivity_command(const ObjectivityOpts& o) {
  const fs::path out(o.out);
  check_can_write_file(out / "objectivity.json", "--out");
  std::vector<RuleStudy> studies;
  for (const std::string& file : o.studies)
    studies.push_back({file, nlohmann::ordered_json::parse(read_json_file(file, "--study").dump())});
  const nlohmann::ordered_json doc = objectivity_document(studies);
  write_file_atomic(out / "objectivity.json", doc.dump(1) + "\n");
  const ReportSection sec = objectivity_section(nlohmann::json::parse(doc.dump()), out / "figures");
  std::string md = "# " + sec.title + "\n\n" + sec.markdown;
  for (const auto& fig : sec.figures) md += "![" + fig.filename().string() + "](figures/" + fig.filename().string() + ")\n\n";
  write_file_atomic(out / "objectivity.md", md);
  std::cerr << "objectivity: wrote " << (out / "objectivity.json").string() << " and " << (out / "objectivity.md").string() << "\n";
  std::cout << "negative control: " << doc["negative_control"]["statement"].get<std::string>() << "\n"
            << "power: " << doc["power"].get<std::string>() << "\n";
  for (const auto& line : doc["summary"]) std::cout << line.get<std::string>() << "\n";
  return 0;
}

const bool registered_objectivity = register_command(
    "objectivity", "Mesh-objectivity verdicts per failure rule, path and quantity, from one convergence study per rule",
    [](CLI::App& sub) {
      auto o = std::make_shared<ObjectivityOpts>();
      sub.add_option("--study", o->studies, "A rule's convergence.json (rocksph converge), once per rule")->required()->type_name("FILE");
      add_out_option(sub, o->out, "Folder of objectivity.json, objectivity.md and figures/ (default out/objectivity)");
      return std::function<int()>([o] { return objectivity_command(*o); });
    });

}  // namespace
}  // namespace rocksph::cli
