#include "optimize/sweep/merge.hpp"

#include "sim/config/config_loader.hpp"
#include "sim/config/input_limits.hpp"

#include <fstream>

#include "sim/config/json_text.hpp"

namespace dctsync::optimize::sweep {
namespace {

using config::InputError;

// The complete lines of a file (each with its newline).
std::vector<std::string> Lines(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot read the file");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line))
    if (!in.eof()) lines.push_back(line + "\n");
  return lines;
}

}  // namespace

RunIdentity MergeShards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                        const AtomicWriter& write_atomically) {
  if (shards.empty()) throw InputError("--merge: no shard folders given");
  std::vector<RunIdentity> ids;
  for (const auto& folder : shards) ids.push_back(RunIdentity::Read(folder));
  const RunIdentity& first = ids.front();
  std::vector<const std::filesystem::path*> by_index(first.shard.count, nullptr);
  std::vector<std::vector<std::string>> rows(first.shard.count);
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const RunIdentity& id = ids[k];
    const std::string difference = first.Difference(id, true);
    if (!difference.empty() || id.shard.count != first.shard.count)
      throw InputError("--merge " + shards[k].string() + ": not a shard of the same sweep as " + shards[0].string() + " (" +
                       (difference.empty() ? "split into " + std::to_string(id.shard.count) + " shards, not " +
                                                 std::to_string(first.shard.count)
                                           : difference) +
                       ")");
    if (by_index[id.shard.index])
      throw InputError("--merge " + shards[k].string() + ": shard " + std::to_string(id.shard.index) + "/" +
                       std::to_string(id.shard.count) + " is also in " + by_index[id.shard.index]->string());
    by_index[id.shard.index] = &shards[k];
    std::vector<std::string> lines = Lines(shards[k] / kResultsFile);
    const std::size_t expected = id.shard.CasesOf(id.cases) * id.scenarios;
    if (lines.empty() || lines.size() - 1 != expected)
      throw InputError("--merge " + shards[k].string() + ": results.csv holds " +
                       std::to_string(lines.empty() ? 0 : lines.size() - 1) + " of " + std::to_string(expected) +
                       " rows; finish the shard first (dctsync sweep --resume --shard " + std::to_string(id.shard.index) +
                       "/" + std::to_string(id.shard.count) + ")");
    rows[id.shard.index] = std::move(lines);
  }
  for (std::size_t i = 0; i < by_index.size(); ++i)
    if (!by_index[i])
      throw InputError("--merge: shard " + std::to_string(i) + "/" + std::to_string(first.shard.count) + " is missing");
  std::string text = rows[0][0];  // the header (the same in every shard: same columns)
  for (std::size_t c = 0; c < first.cases; ++c) {
    const auto& shard_rows = rows[c % first.shard.count];
    const std::size_t at = 1 + (c / first.shard.count) * first.scenarios;
    for (std::size_t s = 0; s < first.scenarios; ++s) text += shard_rows[at + s];
  }
  RunIdentity merged = first;
  merged.shard = {};
  std::filesystem::create_directories(out);
  const auto run_path = shards[0] / kRunFile;
  const config::Json run = config::ParseJsonText(config::ReadInputFile(run_path), run_path.string());
  write_atomically(out / kResultsFile, text);
  write_atomically(out / kRunFile, config::JsonText(merged.ToJson(run.at("config"))));
  return merged;
}

}  // namespace dctsync::optimize::sweep
