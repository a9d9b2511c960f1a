#pragma once
// Drawing figures with gnuplot ($ROCKSPH_GNUPLOT, else `gnuplot` on PATH): each figure is a script
// NAME.gp written beside its data, re-runnable by hand, rendered to NAME.png through a temporary
// name, so a failed plot never leaves a half-written PNG. Shared by the report and its ensemble
// section.
#include <filesystem>
#include <string>

namespace rocksph {

// A shell word in single quotes.
std::string shell_quote(const std::string& s);
// A gnuplot string literal in single quotes (doubles the quote).
std::string gp_str(const std::string& s);
// A gnuplot string in double quotes, for enhanced-text titles: a newline becomes \n.
std::string gp_text(const std::string& s);

class Gnuplot {
 public:
  // Throws std::runtime_error when gnuplot is missing; `purpose` names what needs it.
  Gnuplot(std::filesystem::path dir, const std::string& purpose);

  // Writes NAME.gp (`header` comment lines, then the terminal, then `body`) and renders NAME.png.
  // Throws std::runtime_error with gnuplot's message when it fails. Returns the PNG's path.
  std::filesystem::path render(const std::string& name, int width, int height, const std::string& header,
                               const std::string& body) const;

  const std::filesystem::path& dir() const { return dir_; }

 private:
  std::filesystem::path dir_;
  std::string exe_;
  bool cairo_ = false;
};

}  // namespace rocksph
