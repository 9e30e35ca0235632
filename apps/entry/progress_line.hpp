#pragma once
// One progress line on stderr: on a terminal, rewritten in place and cut to the terminal's width
// (a wrapped line cannot be overwritten by "\r"); otherwise (--verbose into a log) a plain line
// every few seconds.

#include <chrono>
#include <optional>
#include <string>

namespace dctsync::apps {

/// Returns the terminal's width in columns: the window size of stderr, else $COLUMNS; nullopt when
/// stderr is not a terminal.
std::optional<std::size_t> TerminalColumns();

/// Returns `text` cut to at most `columns` characters (UTF-8 sequences kept whole, "…" marks a cut).
std::string FitToColumns(const std::string& text, std::size_t columns);

/// Shows a command's progress line on stderr.
class ProgressLine {
 public:
  /// `log_interval_s`: the spacing of plain lines when stderr is not a terminal.
  explicit ProgressLine(double log_interval_s = 5.0);
  /// Shows `text`: in place on a terminal; as a new line when the last was `log_interval_s` ago
  /// (or `final`) otherwise.
  void Show(const std::string& text, bool final = false);
  /// Ends the line on a terminal so that later output starts on a line of its own.
  void End();

 private:
  double log_interval_s_;
  std::optional<std::chrono::steady_clock::time_point> last_logged_;
  bool shown_on_terminal_ = false;
};

}  // namespace dctsync::apps
