// rocksph: the command line. Each subcommand lives in cmd_NAME.cpp; this file parses and dispatches,
// and turns every error into one line on stderr and a non-zero exit.
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>
#include <algorithm>

#include <nlohmann/json.hpp>

#include "solver/errors.hpp"
#include "verification/cli/command.hpp"
#include "verification/documents/json.hpp"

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
bool decimal_integer(const std::string& v) {
  const std::size_t digits = v.size() - (v.starts_with('-') ? 1 : 0);
  return digits > 0 && v.find_first_not_of("0123456789", v.size() - digits) == std::string::npos;
}

// Checks every option given on the command line, for every command at once: an empty value
// (--sx '', --steps '', --out '') is an error naming the option, not "unset" or 0; --threads and
// --jobs are bounded (2147483647 threads would exhaust memory in the OpenMP runtime, not fail).
void check_option_values(const CLI::App& sub) {
  constexpr long long kMaxThreads = 1024;
  for (const CLI::Option* opt : sub.get_options()) {
    if (opt->count() == 0 || opt->get_type_size_max() == 0) continue;  // not given, or a flag
    const std::string name = opt->get_name();
    for (const std::string& value : opt->results()) {
      if (value.find_first_not_of(" \t\r\n") == std::string::npos)
        throw rocksph::InputError(name, "empty value (give a value or leave the option out)");
      // Values end up in JSON (provenance, results): invalid UTF-8 would fail the write after the run.
      try {
        (void)nlohmann::json(value).dump();
      } catch (const nlohmann::json::type_error&) {
        throw rocksph::InputError(name, "not valid UTF-8");
      }
      // One number syntax everywhere: an integer option is decimal digits with an optional minus, as
      // --seed, the config file and drop read them (CLI11 alone took --steps 0x10 as 16, " 5" and "+5").
      const std::string type = opt->get_type_name();
      if ((type == "INT" || type == "UINT") && !decimal_integer(value))
        throw rocksph::InputError(name, "\"" + value.substr(0, 40) + "\" is not a decimal integer");
      if (name == "--threads" || name == "--jobs") {
        errno = 0;
        char* end = nullptr;
        const long long v = std::strtoll(value.c_str(), &end, 10);
        if (errno == ERANGE || v > kMaxThreads)
          throw rocksph::InputError(name, "must be at most " + std::to_string(kMaxThreads) + ", not " + value.substr(0, 40));
      }
    }
  }
}

// A failed write to stdout (a full disk, a closed pipe) is an error, not exit 0.
bool stdout_ok() {
  std::cout.flush();
  return std::cout.good() && std::fflush(stdout) == 0 && !std::ferror(stdout);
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
    for (auto& [sub, action] : actions) {
      if (!sub->parsed()) continue;
      check_option_values(*sub);
      const int rc = action();
      if (!stdout_ok()) {
        print_error("stdout: write failed");
        return rc == 0 ? 1 : rc;
      }
      return rc;
    }
    return 2;
  } catch (const InputError& e) {
    print_error(e.what());
    return 2;
  } catch (const nlohmann::json::exception& e) {
    // The backstop of read_document: a document read where no reader names its file.
    print_error(("a JSON document is not as this build reads it (" + rocksph::json_error_text(e) + ")").c_str());
    return 2;
  } catch (const std::exception& e) {
    print_error(e.what());
    return 1;
  }
}
