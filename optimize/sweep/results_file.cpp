#include "optimize/sweep/results_file.hpp"

#include "sim/config/config_loader.hpp"
#include "sim/config/input_limits.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

#include "sim/config/json_text.hpp"

namespace dctsync::optimize::sweep {
namespace {

using config::InputError;
using config::Json;

constexpr double kSyncInterval_s = 1.0;  // fdatasync at most this often (a kill loses nothing written)

double Now_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Fnv1a(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (const unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(h));
  return buffer;
}

std::string Header(const std::vector<std::string>& columns) {
  std::string line;
  for (const auto& c : columns) line.append(line.empty() ? "" : ",").append(c);
  return line + "\n";
}

[[noreturn]] void SystemError(const std::string& what, const std::filesystem::path& path) {
  throw std::runtime_error(path.string() + ": " + what + ": " + std::strerror(errno));
}

// The status cell of a row (the columns before it are numbers and scenario names: no quotes).
std::string StatusOf(const std::string& row, std::size_t status_column) {
  std::size_t begin = 0;
  for (std::size_t c = 0; c < status_column; ++c) begin = row.find(',', begin) + 1;
  return row.substr(begin, row.find(',', begin) - begin);
}

}  // namespace

ShardSpec ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& part, std::size_t* out) {
    if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos || part.size() > 9) return false;
    *out = std::stoul(part);
    return true;
  };
  ShardSpec s;
  if (slash == std::string::npos || !number(text.substr(0, slash), &s.index) || !number(text.substr(slash + 1), &s.count))
    throw InputError("--shard " + text + ": expected I/N with whole numbers, e.g. --shard 0/4");
  if (s.count < 1 || s.index >= s.count)
    throw InputError("--shard " + text + ": shard index " + std::to_string(s.index) + " is out of range; must be 0 <= I < N = " +
                     std::to_string(s.count));
  return s;
}

RunIdentity RunIdentity::Of(const SweepSetup& setup, ShardSpec shard) {
  RunIdentity id;
  id.config_hash = Fnv1a(std::string(DCTSYNC_VERSION) + "\n" + config::WriteJson(setup.base).dump());
  id.cases = setup.plan.cases;
  id.scenarios = setup.scenario_bases.size();
  id.shard = shard;
  id.columns = setup.columns;
  return id;
}

Json RunIdentity::ToJson(const Json& config) const {
  return {{"dctsync_version", DCTSYNC_VERSION}, {"config_hash", config_hash}, {"cases", cases},
          {"scenarios", scenarios},  {"shard", {{"index", shard.index}, {"count", shard.count}}},
          {"columns", columns},      {"config", config}};
}

RunIdentity RunIdentity::Read(const std::filesystem::path& folder) {
  const auto path = folder / kRunFile;
  if (!std::filesystem::is_regular_file(path))
    throw InputError(path.string() + ": missing; " + folder.string() + " holds no results of `dctsync sweep`");
  try {
    const Json j = config::ParseJsonText(config::ReadInputFile(path), path.string());
    RunIdentity id;
    id.config_hash = j.at("config_hash").get<std::string>();
    id.cases = j.at("cases").get<std::size_t>();
    id.scenarios = j.at("scenarios").get<std::size_t>();
    id.shard = {j.at("shard").at("index").get<std::size_t>(), j.at("shard").at("count").get<std::size_t>()};
    id.columns = j.at("columns").get<std::vector<std::string>>();
    return id;
  } catch (const Json::exception& e) {
    throw InputError(path.string() + ": malformed: " + e.what());
  }
}

std::string RunIdentity::Difference(const RunIdentity& o, bool ignore_shard) const {
  if (config_hash != o.config_hash) return "configuration hash " + o.config_hash + " differs from " + config_hash;
  if (cases != o.cases || scenarios != o.scenarios || columns != o.columns) return "the cases or columns differ";
  if (!ignore_shard && (shard.index != o.shard.index || shard.count != o.shard.count))
    return "shard " + std::to_string(o.shard.index) + "/" + std::to_string(o.shard.count) + " differs from " +
           std::to_string(shard.index) + "/" + std::to_string(shard.count);
  return "";
}

ResultsAppender::ResultsAppender(const std::filesystem::path& folder, const RunIdentity& identity,
                                 const config::Config& config, bool resume, const AtomicWriter& write_atomically)
    : path_(folder / kResultsFile) {
  std::filesystem::create_directories(folder);
  const std::string header = Header(identity.columns);
  const bool has_run_file = std::filesystem::exists(folder / kRunFile);
  const bool has_results = std::filesystem::exists(path_);
  std::string kept_bytes;
  if (resume && has_results && !has_run_file)
    throw InputError(path_.string() + ": no " + kRunFile + " beside it, so it cannot be told which run wrote it; "
                     "run without --resume to start afresh");
  if (resume && has_run_file) {
    const std::string difference = RunIdentity::Read(folder).Difference(identity, false);
    if (!difference.empty())
      throw InputError((folder / kRunFile).string() + ": --resume of a different run (" + difference +
                       "); run without --resume to start afresh, or use another --out");
    const std::string text = has_results ? config::ReadInputFile(path_) : "";
    if (text.compare(0, header.size(), header) == 0) {
      // Complete lines only, then whole cases only, each row where the order puts it.
      std::size_t at = header.size(), rows = 0, row_failed = 0, case_end = at, failed_at_case_end = 0;
      std::size_t status_index = 0;
      for (std::size_t c = 0; c < identity.columns.size(); ++c)
        if (identity.columns[c] == "status") status_index = c;
      while (true) {
        const auto newline = text.find('\n', at);
        if (newline == std::string::npos) break;
        const std::string row = text.substr(at, newline - at);
        const std::size_t expected_case = identity.shard.CaseAt(rows / identity.scenarios);
        if (row.substr(0, row.find(',')) != std::to_string(expected_case))
          throw InputError(path_.string() + ": row " + std::to_string(rows + 1) + " is not case " +
                           std::to_string(expected_case) + "; the file was changed by hand; run without --resume");
        row_failed += StatusOf(row, status_index) != "ok";
        at = newline + 1;
        ++rows;
        if (rows % identity.scenarios == 0) {
          case_end = at;
          failed_at_case_end = row_failed;
        }
      }
      kept_ = rows / identity.scenarios;
      kept_failed_ = failed_at_case_end;
      kept_bytes = text.substr(0, case_end);
    }
  }
  if (kept_bytes.empty()) {  // afresh: the run file first, then results.csv with its header
    for (const char* name : {kResultsFile, "summary.json", "sweep.html", kRunFile})
      std::filesystem::remove(folder / name);
    write_atomically(folder / kRunFile, config::JsonText(identity.ToJson(config::WriteJson(config))));
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd_ < 0) SystemError("cannot create", path_);
    Append(header);
  } else {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) SystemError("cannot open", path_);
    if (::ftruncate(fd_, static_cast<off_t>(kept_bytes.size())) != 0) SystemError("cannot cut the torn end", path_);
    if (::lseek(fd_, 0, SEEK_END) < 0) SystemError("cannot seek", path_);
  }
  if (::fdatasync(fd_) != 0) SystemError("cannot sync", path_);
  last_sync_s_ = Now_s();
  failed_rows_ = kept_failed_;
}

ResultsAppender::~ResultsAppender() {
  if (fd_ >= 0) ::close(fd_);
}

void ResultsAppender::Append(const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) SystemError("cannot write", path_);
    done += static_cast<std::size_t>(n);
  }
}

std::pair<std::size_t, std::size_t> ResultsAppender::Insert(std::size_t position, CaseOutput output) {
  std::lock_guard<std::mutex> lock(mutex_);
  pending_.emplace(position - kept_, std::move(output));
  std::string bytes;
  for (auto it = pending_.find(next_); it != pending_.end(); it = pending_.find(next_)) {
    bytes += it->second.rows;
    failed_rows_ += static_cast<std::size_t>(it->second.failed_rows);
    pending_.erase(it);
    ++next_;
  }
  if (!bytes.empty()) {
    Append(bytes);
    if (Now_s() - last_sync_s_ > kSyncInterval_s) {
      if (::fdatasync(fd_) != 0) SystemError("cannot sync", path_);
      last_sync_s_ = Now_s();
    }
  }
  return {kept_ + next_, failed_rows_};
}

void ResultsAppender::Close(std::size_t expected_cases) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (kept_ + next_ != expected_cases)
    throw std::runtime_error(path_.string() + ": " + std::to_string(kept_ + next_) + " of " +
                             std::to_string(expected_cases) + " cases written");
  if (::fdatasync(fd_) != 0 || ::close(fd_) != 0) SystemError("cannot finish", path_);
  fd_ = -1;
}

}  // namespace dctsync::optimize::sweep
