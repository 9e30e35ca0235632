#pragma once
// Atomic file output: a reader sees the old file or the complete new one, never half of it.

#include <filesystem>
#include <string>
#include <vector>

namespace dctsync::reports {

/// One output file: its name inside the output folder and its complete content.
struct OutputFile {
  std::string name;
  std::string content;
};

/// Writes `content` to `path` through a temporary file in the same folder and a rename;
/// throws std::runtime_error naming the path when the file system refuses.
void WriteFileAtomically(const std::filesystem::path& path, const std::string& content);

/// Creates `folder` if missing and writes every file atomically; all content must be ready first.
void WriteOutputs(const std::filesystem::path& folder, const std::vector<OutputFile>& files);

}  // namespace dctsync::reports
