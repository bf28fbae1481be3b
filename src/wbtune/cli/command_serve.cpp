// `wbtune serve --root DIR`: studies over HTTP for a robot computer that runs its own loop
// (serve/study_server.hpp). SIGINT, SIGTERM or SIGHUP stop every study (each summary says it was
// interrupted) and then the server; `serve --resume` continues them.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/cli/flag_checks.hpp"
#include "wbtune/common/error.hpp"
#include "wbtune/common/stop_request.hpp"
#include "wbtune/serve/study_server.hpp"

#include <signal.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>

namespace {

struct ServeArgs {
  wbtune::serve::ServeSettings settings;
  std::string token_file;
  double max_body_mb = 64.0;
};

extern "C" void on_stop_signal(int) { wbtune::request_stop(); }

std::string read_token(const ServeArgs& args) {
  if (!args.token_file.empty()) {
    std::ifstream in(args.token_file);
    if (!in) throw wbtune::Error("--token-file " + args.token_file + ": cannot read it");
    std::string token;
    std::getline(in, token);
    while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
    if (token.size() < 16) throw wbtune::Error("--token-file " + args.token_file + ": the token has " + std::to_string(token.size()) + " characters; give at least 16");
    return token;
  }
  const char* env = std::getenv("WBTUNE_SERVE_TOKEN");
  return env ? env : "";
}

void serve(ServeArgs& args) {
  args.settings.token = read_token(args);
  args.settings.max_body_bytes = static_cast<std::size_t>(args.max_body_mb * 1024 * 1024);
  wbtune::serve::StudyServer server(args.settings);
  const int port = server.bind();
  std::cout << "serve: listening on http://" << args.settings.host << ":" << port << " (root " << args.settings.root
            << (args.settings.token.empty() ? "" : "; requests need the token") << ")" << std::endl;
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &action, nullptr);
  std::thread watcher([&server] {
    while (!wbtune::stop_requested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    server.stop();
  });
  server.listen();
  wbtune::request_stop();
  watcher.join();
  server.stop();
  std::cout << "serve: stopped; continue the studies with `wbtune serve --root " << args.settings.root << " --resume`" << std::endl;
  wbtune::cli::exit_status() = wbtune::cli::kExitInterrupted;
}

const wbtune::cli::RegisterCommand serve_command{{
    "", "serve", "Serve studies over HTTP to a robot computer that runs the trials (ask for a reference, tell its log)",
    [](CLI::App& app) {
      static ServeArgs args;
      app.add_option("--root", args.settings.root, "Folder of the studies (each a results folder ROOT/NAME)")->required();
      app.add_option("--host", args.settings.host, "Address to listen on (default 127.0.0.1; beyond the loopback a token is required)");
      app.add_option("--port", args.settings.port, "Port (default 8750; 0: any free port, printed)")->check(wbtune::cli::whole_number(0, 65535));
      app.add_option("--token-file", args.token_file,
                     "File whose first line is the token every request must carry (Authorization: Bearer TOKEN); "
                     "else the environment variable WBTUNE_SERVE_TOKEN");
      app.add_flag("--resume", args.settings.resume, "Reopen the studies of ROOT/studies.json and continue them");
      app.add_option("--trial-timeout", args.settings.trial_timeout_s,
                     "Seconds from a trial's first ask until it fails for want of a log (default 600)")
          ->check(CLI::PositiveNumber);
      app.add_option("--trial-attempts", args.settings.attempts, "Tells of a trial whose log is refused, in all (default 3)")
          ->check(wbtune::cli::whole_number(1, 100));
      app.add_option("--max-body-mb", args.max_body_mb, "Largest request body taken, in MiB (default 64)")->check(CLI::Range(0.001, 4096.0));
      app.callback([] { serve(args); });
    }}};

}  // namespace
