#pragma once
// Options every command shares (--config, --set, --out, --verbose) and the exit-status contract.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "apps/entry/entry_points.hpp"

namespace dctsync::apps {

/// The options shared by every command.
struct CommonOptions {
  std::optional<std::string> config_file;
  std::vector<std::string> sets;
  std::optional<std::string> out_dir;
  bool verbose = false;
};

/// A command's body, run after parsing; returns an ExitStatus.
using CommandBody = std::function<int()>;

/// Adds --config, --set, --out and --verbose to `command`.
void AddCommonOptions(CLI::App& command, CommonOptions& options);

/// Returns what --config and --set (and a --scenario) ask of the configuration.
config::ConfigRequest Request(const CommonOptions& options, const std::optional<std::string>& scenario = {});

/// Resolves the configuration of a command (baseline, scenario, --config, --set); throws InputError.
config::ResolvedConfig LoadConfig(const CommonOptions& options, const std::optional<std::string>& scenario = {});

/// Writes an entry point's files into `folder`, prints its closing lines on stderr; returns its status.
int Finish(const std::filesystem::path& folder, const RunOutput& output);

/// Returns --out, or ./dctsync-out/<command>.
std::filesystem::path OutputFolder(const CommonOptions& options, const std::string& command);

/// Returns true when progress should be shown on stderr (a terminal, or --verbose).
bool ShowProgress(const CommonOptions& options);

/// Registers one subcommand; `selected` is set to its body when the user names it.
using CommandRegistrar = void (*)(CLI::App& app, CommandBody& selected);

void RegisterConfigCommand(CLI::App& app, CommandBody& selected);
void RegisterScenariosCommand(CLI::App& app, CommandBody& selected);
void RegisterDesignCommand(CLI::App& app, CommandBody& selected);
void RegisterSimulateCommand(CLI::App& app, CommandBody& selected);
void RegisterReportCommand(CLI::App& app, CommandBody& selected);
void RegisterReproduceCommand(CLI::App& app, CommandBody& selected);
void RegisterTuneCommand(CLI::App& app, CommandBody& selected);
void RegisterSweepCommand(CLI::App& app, CommandBody& selected);
void RegisterCalibrateCommand(CLI::App& app, CommandBody& selected);

}  // namespace dctsync::apps
