#pragma once
// `dctsync sweep --merge DIR...`: shard folders of one sweep joined into the unsharded results.csv.

#include <filesystem>
#include <vector>

#include "optimize/sweep/results_file.hpp"

namespace dctsync::optimize::sweep {

/// Writes `out`/results.csv (byte-identical to the unsharded run) and `out`/sweep_run.json from
/// complete shard folders; returns the merged identity. Throws config::InputError, before writing
/// anything, when the folders hold different runs, a shard is missing, repeated or unfinished.
RunIdentity MergeShards(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out,
                        const AtomicWriter& write_atomically);

}  // namespace dctsync::optimize::sweep
