#pragma once
// Runs the built dctsync executable as a user would and captures its exit status and output.

#include <string>
#include <vector>

namespace dctsync::testing {

/// What one run of the executable produced.
struct RunResult {
  int status = -1;
  std::string out;
  std::string err;
};

/// Runs `dctsync <arguments>` (each argument passed verbatim) in `working_dir`; stdin is empty.
RunResult RunDctsync(const std::vector<std::string>& arguments, const std::string& working_dir = ".");

/// Starts `dctsync <arguments>` in the background (output discarded) and returns its process id.
int StartDctsync(const std::vector<std::string>& arguments);

/// Kills process `pid` with SIGKILL and reaps it; returns true when the signal ended it (false: it had finished).
bool KillDctsync(int pid);

/// Returns a fresh empty temporary folder whose name starts with `stem`.
std::string MakeTempFolder(const std::string& stem);

/// Writes `content` to `path`.
void WriteText(const std::string& path, const std::string& content);

/// Reads the whole file at `path`.
std::string ReadText(const std::string& path);

}  // namespace dctsync::testing
