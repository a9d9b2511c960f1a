#pragma once
// The report's Markdown as HTML: the subset the report writes (headings, paragraphs, "- " lists, pipe
// tables, fenced code, `code`, **bold**, [links](url), ![images](path)), with images whose path is
// relative read from a base folder and embedded, so the page is one self-contained file.
#include <filesystem>
#include <string>
#include <string_view>

namespace rocksph {

// Markdown to an HTML body; a table cell holding **FAIL** gets class "fail", one that is "pass"
// class "pass".
std::string markdown_to_html(const std::string& markdown, const std::filesystem::path& base);

// A whole HTML document: the title, the report's style sheet, markdown_to_html(markdown, base).
std::string html_page(const std::string& title, const std::string& markdown, const std::filesystem::path& base);

std::string base64(std::string_view bytes);

}  // namespace rocksph
