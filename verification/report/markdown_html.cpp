#include "verification/report/markdown_html.hpp"

#include <algorithm>
#include <sstream>
#include <vector>

#include "verification/documents/atomic_file.hpp"
#include "verification/documents/format.hpp"

namespace rocksph {
namespace {

namespace fs = std::filesystem;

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

}  // namespace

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

std::string html_page(const std::string& title, const std::string& markdown, const fs::path& base) {
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" +
         html_escape(title) +
         "</title>\n<style>\n"
         "body{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;line-height:1.45;color:#222}\n"
         "table{border-collapse:collapse;margin:1em 0;font-size:88%}\n"
         "th,td{border:1px solid #bbb;padding:3px 7px;text-align:left;vertical-align:top}\n"
         "th{background:#eee}\ntr:nth-child(even) td{background:#fafafa}\n"
         "td.fail{color:#b00000}\ntd.pass{color:#006400}\n"
         "img{max-width:100%;border:1px solid #ddd}\ncode{background:#f3f3f3;padding:0 .2em}\n"
         "pre{background:#f6f6f6;padding:.6em;overflow-x:auto}\n"
         "</style>\n</head>\n<body>\n" +
         markdown_to_html(markdown, base) + "</body>\n</html>\n";
}

}  // namespace rocksph
