#include "apps/entry/progress_line.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace dctsync::apps {

std::optional<std::size_t> TerminalColumns() {
  if (!::isatty(STDERR_FILENO)) return std::nullopt;
  winsize size{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &size) == 0 && size.ws_col > 0) return size.ws_col;
  if (const char* columns = std::getenv("COLUMNS")) {
    const long n = std::strtol(columns, nullptr, 10);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  return 80;
}

std::string FitToColumns(const std::string& text, std::size_t columns) {
  const auto is_continuation = [](char c) { return (static_cast<unsigned char>(c) & 0xC0) == 0x80; };
  std::size_t characters = 0;
  for (char c : text) characters += is_continuation(c) ? 0 : 1;
  if (characters <= columns) return text;
  if (columns == 0) return "";
  std::size_t end = 0;  // the byte after the (columns - 1)-th character
  for (std::size_t kept = 0; end < text.size(); ++end) {
    if (!is_continuation(text[end]) && kept++ == columns - 1) break;
  }
  return text.substr(0, end) + "…";
}

ProgressLine::ProgressLine(double log_interval_s) : log_interval_s_(log_interval_s) {}

void ProgressLine::Show(const std::string& text, bool final) {
  if (const auto columns = TerminalColumns()) {
    // One column is left free: a line that fills the last one wraps on some terminals.
    std::fprintf(stderr, "\r%s\033[K", FitToColumns(text, *columns > 1 ? *columns - 1 : 1).c_str());
    std::fflush(stderr);
    shown_on_terminal_ = true;
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (!final && last_logged_ && std::chrono::duration<double>(now - *last_logged_).count() < log_interval_s_) return;
  last_logged_ = now;
  std::fprintf(stderr, "%s\n", text.c_str());
}

void ProgressLine::End() {
  if (shown_on_terminal_) std::fputc('\n', stderr);
  shown_on_terminal_ = false;
}

}  // namespace dctsync::apps
