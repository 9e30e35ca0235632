#pragma once
// A self-contained HTML report page: headings with a table of contents, paragraphs, lists,
// tables and inline SVG figures, styled by one compact <style> block (screen and print).

#include <string>
#include <vector>

namespace dctsync::reports::html {

/// One table cell: its text and an optional CSS class ("pass", "fail", "bad", "num").
struct Cell {
  std::string text;
  std::string css_class;
  /// Creates a cell from text (implicit, so rows can be written as {"a", "b"}).
  Cell(std::string text_, std::string css_class_ = "")  // NOLINT: implicit by design
      : text(std::move(text_)), css_class(std::move(css_class_)) {}
  /// Creates a cell from a C string.
  Cell(const char* text_) : text(text_) {}  // NOLINT: implicit by design
};

/// Builds one HTML document block by block; every text passed in is escaped.
class HtmlPage {
 public:
  /// Starts a page with this <title> and top heading.
  explicit HtmlPage(std::string title);
  /// Adds a line under the top heading (e.g. the generator and the source folder).
  void Subtitle(const std::string& text);
  /// Adds a heading at `level` (2 or 3); level-2 headings are listed in the table of contents.
  void Heading(const std::string& text, int level = 2);
  /// Adds a paragraph of text.
  void Paragraph(const std::string& text);
  /// Adds a bulleted list.
  void List(const std::vector<std::string>& items);
  /// Adds a table; every row must have as many cells as there are headers (throws std::logic_error).
  void Table(const std::vector<std::string>& headers, const std::vector<std::vector<Cell>>& rows);
  /// Adds an SVG figure (trusted markup from RenderSvg) with an optional caption.
  void Figure(const std::string& svg, const std::string& caption = "");
  /// Returns the complete document (<!DOCTYPE html> … </html>).
  std::string Render() const;

 private:
  struct Anchor {
    std::string id, text;
  };
  std::string title_;
  std::string subtitle_;
  std::string body_;
  std::vector<Anchor> contents_;
  int next_id_ = 0;
};

}  // namespace dctsync::reports::html
