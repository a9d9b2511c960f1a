// rocksph: the command line. Each subcommand lives in cmd_NAME.cpp; this file parses and dispatches,
// and turns every error into one line on stderr and a non-zero exit.
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <algorithm>

#include "solver/params.hpp"
#include "verification/cli/command.hpp"

namespace rocksph::cli {
namespace {
struct Entry {
  std::string name, description;
  Configure configure;
};
std::vector<Entry>& registry() {
  static std::vector<Entry> r;
  return r;
}
}  // namespace

bool register_command(const char* name, const char* description, Configure configure) {
  registry().push_back({name, description, std::move(configure)});
  return true;
}
}  // namespace rocksph::cli

namespace {
// One write per error line: std::cerr is unbuffered, so a chain of << becomes several writes, and
// under mpirun the lines of two ranks (and mpirun's own notice) interleave mid-line.
void print_error(const char* what) {
  const std::string line = std::string("rocksph: error: ") + what + "\n";
  std::fwrite(line.data(), 1, line.size(), stderr);
  std::fflush(stderr);
}
}  // namespace

int main(int argc, char** argv) {
  using namespace rocksph;
  CLI::App app{"rocksph: SPH verification harness for heterogeneous rock under uniaxial compression "
               "(SHU et al., Rock and Soil Mechanics 41(10), 2020)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("rocksph ") + ROCKSPH_VERSION_STRING);
  std::map<CLI::App*, std::function<int()>> actions;
  auto& entries = cli::registry();
  std::sort(entries.begin(), entries.end(), [](auto& a, auto& b) { return a.name < b.name; });
  for (auto& e : entries) {
    CLI::App* sub = app.add_subcommand(e.name, e.description);
    actions[sub] = e.configure(*sub);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    print_error(e.what());
    return 2;
  }
  try {
    for (auto& [sub, action] : actions)
      if (sub->parsed()) return action();
    return 2;
  } catch (const InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const std::exception& e) {
    print_error(e.what());
    return 1;
  }
}
