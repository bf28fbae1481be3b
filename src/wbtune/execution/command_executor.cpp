#include "wbtune/execution/command_executor.hpp"

#include "wbtune/common/stop_request.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/execution/program_run.hpp"
#include "wbtune/execution/reference_files.hpp"
#include "wbtune/io/checked_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace wbtune::execution {

namespace fs = std::filesystem;

namespace {

const std::map<std::string, std::string>& placeholder_variables() {
  static const std::map<std::string, std::string> names{
      {"reference", "WBTUNE_REFERENCE"}, {"reference_csv", "WBTUNE_REFERENCE_CSV"}, {"log", "WBTUNE_LOG"},
      {"qpos", "WBTUNE_QPOS"},           {"trial", "WBTUNE_TRIAL"},                 {"trial_id", "WBTUNE_TRIAL_ID"},
      {"scenario", "WBTUNE_SCENARIO"}};
  return names;
}

std::string shell_quoted(const std::string& value) {
  std::string q = "'";
  for (char c : value) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Calls on_placeholder(name) for every {name} in the command; returns the text with each
// replaced by what it returns.
template <class F>
std::string replace_placeholders(const std::string& command, F&& on_placeholder) {
  std::string out;
  for (std::size_t i = 0; i < command.size(); ++i) {
    const std::size_t close = command[i] == '{' ? command.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      out += command[i];
      continue;
    }
    out += on_placeholder(command.substr(i + 1, close - i - 1));
    i = close;
  }
  return out;
}

// The placeholders' values for a trial.
std::map<std::string, std::string> placeholder_values(const TrialRequest& r) {
  return {{"reference", r.files.reference_json}, {"reference_csv", r.files.reference_csv}, {"log", r.files.log},
          {"qpos", r.files.qpos},               {"trial", std::to_string(r.index)},        {"trial_id", r.trial_id},
          {"scenario", r.runner->scenario().file}};
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string expand_command(const std::string& command, const std::map<std::string, std::string>& values) {
  return replace_placeholders(command, [&](const std::string& name) {
    const auto it = values.find(name);
    if (it == values.end()) throw Error("--trial-command: unknown placeholder {" + name + "}");
    return shell_quoted(it->second);
  });
}

CommandExecutor::CommandExecutor(CommandSettings settings) : ExternalExecutor(settings.attempts), settings_(std::move(settings)) {
  if (settings_.command.find_first_not_of(" \t") == std::string::npos) throw Error("--trial-command: the command is empty");
  replace_placeholders(settings_.command, [&](const std::string& name) {
    if (!placeholder_variables().count(name)) {
      std::string known;
      for (const auto& [p, v] : placeholder_variables()) known += (known.empty() ? "{" : ", {") + p + "}";
      throw Error("--trial-command '" + settings_.command + "': unknown placeholder {" + name + "}; the placeholders are " + known);
    }
    return std::string();
  });
  if (!(settings_.timeout_s > 0.0) || !std::isfinite(settings_.timeout_s))
    throw Error("--trial-timeout " + number_text(settings_.timeout_s) + ": expected a number of seconds > 0");
}

TrialAnswer CommandExecutor::attempt(const TrialRequest& request, int attempt) const {
  const std::map<std::string, std::string> values = placeholder_values(request);
  const std::string command = expand_command(settings_.command, values);
  std::map<std::string, std::string> environment;
  for (const auto& [name, variable] : placeholder_variables()) environment[variable] = values.at(name);
  {
    io::CheckedFile note(request.files.program_output, attempt == 1 ? io::CheckedFile::Mode::Truncate : io::CheckedFile::Mode::Append);
    note.stream() << "# wbtune: trial " << request.index << ", attempt " << attempt << ": " << command << "\n";
    note.close();
  }
  const ProgramRun program = run_program(command, environment, request.files.program_output, settings_.timeout_s);
  if (program.end == ProgramRun::End::Stopped) {
    remove_trial_logs(request.stem);
    throw Interrupted("interrupted during trial " + std::to_string(request.index) + " (its program was stopped; continue with --resume)");
  }
  if (program.end == ProgramRun::End::TimedOut)
    return {TrialAnswer::Kind::TimedOut, {}, {}, "the trial program gave no log within " + number_text(settings_.timeout_s) +
            " s (killed after " + number_text(program.wall_s) + " s; its output: " + request.files.program_output + ")", program.wall_s};
  if (!program.ok()) {
    const std::string tail = file_tail(request.files.program_output);
    return TrialAnswer::refused("the trial program " + program.describe() + (tail.empty() ? "" : "; its last output:\n" + tail) +
                                    " (all of it: " + request.files.program_output + ")",
                                program.wall_s);
  }
  if (!fs::exists(request.files.log))
    return TrialAnswer::refused(request.files.log + ": the trial program exited without writing its log", program.wall_s);
  return {TrialAnswer::Kind::Log, read_text_file(request.files.log), {}, {}, program.wall_s};
}

}  // namespace wbtune::execution
