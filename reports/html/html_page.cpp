#include "reports/html/html_page.hpp"

#include <stdexcept>

#include "reports/html/escape.hpp"

namespace dctsync::reports::html {
namespace {

constexpr const char* kStyle = R"css(
:root { --ink: #1d2430; --muted: #5b6472; --rule: #d9dde3; --head: #f2f4f7; }
* { box-sizing: border-box; }
body { margin: 0 auto; max-width: 1040px; padding: 28px 32px 56px; color: var(--ink);
  font: 14px/1.5 system-ui, -apple-system, "Segoe UI", Roboto, Helvetica, Arial, sans-serif; }
h1 { font-size: 24px; margin: 0 0 4px; }
h2 { font-size: 19px; margin: 34px 0 10px; padding-bottom: 4px; border-bottom: 2px solid var(--rule); }
h3 { font-size: 15px; margin: 22px 0 8px; }
p.subtitle { color: var(--muted); margin: 0 0 18px; }
nav { background: var(--head); border: 1px solid var(--rule); border-radius: 6px; padding: 8px 14px; }
nav ol { margin: 4px 0; padding-left: 22px; columns: 2; }
nav a { color: #1f5fa8; text-decoration: none; }
table { display: block; overflow-x: auto; max-width: 100%; border-collapse: collapse; margin: 8px 0 14px; font-variant-numeric: tabular-nums; font-size: 13px; }
th, td { border: 1px solid var(--rule); padding: 4px 9px; text-align: left; vertical-align: top; }
th { background: var(--head); font-weight: 600; }
tbody tr:nth-child(even) td { background: #fafbfc; }
td.num { text-align: right; }
td.pass { background: #e3f4e8 !important; color: #17612f; font-weight: 600; }
td.fail, td.bad { background: #fbe4e6 !important; color: #9b1c2c; font-weight: 600; }
figure { margin: 14px 0 20px; break-inside: avoid; page-break-inside: avoid; }
figure svg { display: block; max-width: 100%; height: auto; border: 1px solid var(--rule); border-radius: 4px; }
figcaption { color: var(--muted); font-size: 12.5px; margin-top: 4px; }
@media print {
  body { max-width: none; padding: 0; font-size: 11pt; }
  nav { display: none; }
  h2 { break-after: avoid; page-break-after: avoid; }
  table, figure { break-inside: avoid; page-break-inside: avoid; }
  figure svg { border: none; }
}
)css";

}  // namespace

HtmlPage::HtmlPage(std::string title) : title_(std::move(title)) {}

void HtmlPage::Subtitle(const std::string& text) { subtitle_ = text; }

void HtmlPage::Heading(const std::string& text, int level) {
  if (level <= 2) {
    std::string id = "s";
    id += std::to_string(++next_id_);
    contents_.push_back({id, text});
    body_ += "<h2 id=\"" + id + "\">" + Escape(text) + "</h2>\n";
  } else {
    body_ += "<h3>" + Escape(text) + "</h3>\n";
  }
}

void HtmlPage::Paragraph(const std::string& text) { body_ += "<p>" + Escape(text) + "</p>\n"; }

void HtmlPage::List(const std::vector<std::string>& items) {
  body_ += "<ul>\n";
  for (const auto& item : items) body_ += "<li>" + Escape(item) + "</li>\n";
  body_ += "</ul>\n";
}

void HtmlPage::Table(const std::vector<std::string>& headers, const std::vector<std::vector<Cell>>& rows) {
  body_ += "<table>\n<thead><tr>";
  for (const auto& h : headers) body_ += "<th>" + Escape(h) + "</th>";
  body_ += "</tr></thead>\n<tbody>\n";
  for (const auto& row : rows) {
    if (row.size() != headers.size()) throw std::logic_error("HtmlPage::Table: row width differs from the header");
    body_ += "<tr>";
    for (const auto& cell : row)
      body_ += (cell.css_class.empty() ? "<td>" : "<td class=\"" + Escape(cell.css_class) + "\">") + Escape(cell.text) +
               "</td>";
    body_ += "</tr>\n";
  }
  body_ += "</tbody>\n</table>\n";
}

void HtmlPage::Figure(const std::string& svg, const std::string& caption) {
  body_ += "<figure>\n" + svg;
  if (!caption.empty()) body_ += "<figcaption>" + Escape(caption) + "</figcaption>\n";
  body_ += "</figure>\n";
}

std::string HtmlPage::Render() const {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
                    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" +
                    Escape(title_) + "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n<h1>" + Escape(title_) +
                    "</h1>\n";
  if (!subtitle_.empty()) out += "<p class=\"subtitle\">" + Escape(subtitle_) + "</p>\n";
  if (contents_.size() > 1) {
    out += "<nav><strong>Contents</strong>\n<ol>\n";
    for (const auto& a : contents_) out += "<li><a href=\"#" + a.id + "\">" + Escape(a.text) + "</a></li>\n";
    out += "</ol>\n</nav>\n";
  }
  return out + body_ + "</body>\n</html>\n";
}

}  // namespace dctsync::reports::html
