#include "verification/report/gnuplot.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "verification/documents/atomic_file.hpp"

namespace rocksph {

namespace fs = std::filesystem;

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

std::string gp_str(const std::string& s) {
  std::string q = "'";
  for (char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
  return q + "'";
}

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

namespace {
// Creates DIR/PREFIXXXXXXX exclusively and returns its file name.
std::string make_temporary(const fs::path& dir, const std::string& prefix) {
  std::string path = (dir / (prefix + "XXXXXX")).string();
  const int fd = ::mkstemp(path.data());
  if (fd < 0) throw std::runtime_error("cannot create a temporary file in " + dir.string() + ": " + std::strerror(errno));
  ::close(fd);
  return fs::path(path).filename().string();
}
}  // namespace

Gnuplot::Gnuplot(fs::path dir, const std::string& purpose) : dir_(std::move(dir)) {
  const char* env = std::getenv("ROCKSPH_GNUPLOT");
  exe_ = env && *env ? env : "gnuplot";
  if (std::system(("command -v " + shell_quote(exe_) + " >/dev/null 2>&1").c_str()) != 0)
    throw std::runtime_error("gnuplot not found ('" + exe_ + "'): " + purpose +
                             " need it (install gnuplot-nox, or set ROCKSPH_GNUPLOT)");
  cairo_ = std::system((shell_quote(exe_) + " -e 'set terminal pngcairo' >/dev/null 2>&1").c_str()) == 0;
  fs::create_directories(dir_);
}

fs::path Gnuplot::render(const std::string& name, int width, int height, const std::string& header,
                         const std::string& body) const {
  const std::string png = name + ".png";
  std::string head = header;
  head += "if (!exists('out')) out = " + gp_str(png) + "\n";
  head += cairo_ ? "set terminal pngcairo size " + std::to_string(width) + "," + std::to_string(height) +
                       " enhanced font 'Sans,11'\n"
                 : "set terminal png size " + std::to_string(width) + "," + std::to_string(height) + " enhanced\n";
  head += "set encoding utf8\nset output out\n";
  write_file_atomic(dir_ / (name + ".gp"), head + body + "\nunset output\n");
  // Both temporaries created exclusively under unpredictable names (mkstemp), never a planted file.
  const std::string tmp = make_temporary(dir_, png + ".tmp.");
  std::string log;
  try {
    log = make_temporary(dir_, name + ".log.tmp.");
  } catch (...) {
    std::error_code ec;
    fs::remove(dir_ / tmp, ec);
    throw;
  }
  const std::string cmd = "cd " + shell_quote(dir_.string()) + " && " + shell_quote(exe_) + " -e " +
                          shell_quote("out='" + tmp + "'") + " " + shell_quote(name + ".gp") + " >" +
                          shell_quote(log) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::string msg;
  {
    std::ifstream lf(dir_ / log);
    std::stringstream ss;
    ss << lf.rdbuf();
    msg = ss.str();
  }
  std::error_code ec;
  fs::remove(dir_ / log, ec);
  if (rc != 0 || !fs::exists(dir_ / tmp) || fs::file_size(dir_ / tmp) == 0) {
    fs::remove(dir_ / tmp, ec);
    for (auto& ch : msg)
      if (ch == '\n') ch = ' ';
    if (msg.size() > 600) msg = "..." + msg.substr(msg.size() - 600);
    throw std::runtime_error("gnuplot failed on " + (dir_ / (name + ".gp")).string() + " (status " +
                             std::to_string(rc) + "): " + msg);
  }
  fs::rename(dir_ / tmp, dir_ / png);
  return dir_ / png;
}

}  // namespace rocksph
