#include "wbtune/serve/study_server.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/common/text.hpp"
#include "wbtune/io/atomic_file.hpp"
#include "wbtune/optim/results_folder.hpp"
#include "wbtune/record/json_fields.hpp"
#include "wbtune/record/trial_record.hpp"

#include <httplib.h>

#include <filesystem>
#include <fstream>

namespace wbtune::serve {

namespace fs = std::filesystem;

namespace {

using Json = nlohmann::json;

void reply(httplib::Response& res, int status, const Json& body) {
  res.status = status;
  res.set_content(body.dump(2) + "\n", "application/json");
}
void refuse(httplib::Response& res, int status, const std::string& why) { reply(res, status, {{"error", why}}); }

// Compares without stopping at the first difference, so the time says nothing of the token.
bool same_token(const std::string& given, const std::string& token) {
  unsigned char diff = given.size() == token.size() ? 0 : 1;
  for (std::size_t i = 0; i < given.size(); ++i) diff |= static_cast<unsigned char>(given[i] ^ token[i % std::max<std::size_t>(1, token.size())]);
  return diff == 0 && !token.empty();
}

Json parse_body(const httplib::Request& req, const std::string& where) {
  try {
    return Json::parse(req.body);
  } catch (const Json::parse_error& e) {
    throw Error(where + ": the body is not JSON (" + std::string(e.what()) + ")");
  }
}

double wait_seconds(const httplib::Request& req) {
  if (!req.has_param("wait")) return 30.0;
  const std::string text = req.get_param_value("wait");
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(v >= 0.0) || v > 3600.0) throw Error("ask: wait=" + text + ": expected seconds from 0 to 3600");
  return v;
}

Json outcome_json(const scenario::TrialOutcome& o) {
  return {{"success", o.success},
          {"fell", o.fell},
          {"failure", o.failure.empty() ? Json(nullptr) : Json(o.failure)},
          {"goal_error_m", std::isfinite(o.goal_error) ? Json(o.goal_error) : Json(nullptr)},
          {"sim_s", o.sim_time},
          {"control_steps", o.sums.steps}};
}

Json json_file(const fs::path& path) { return record::read_json_file(path); }

}  // namespace

bool is_loopback(const std::string& host) { return host == "127.0.0.1" || host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0; }

StudyServer::StudyServer(ServeSettings settings) : settings_(std::move(settings)), server_(std::make_unique<httplib::Server>()) {
  if (!is_loopback(settings_.host) && settings_.token.empty())
    throw Error("serve: --host " + settings_.host + " listens beyond the loopback: give a token (--token-file FILE or the environment "
                "variable WBTUNE_SERVE_TOKEN) that every request must carry");
  if (settings_.root.empty()) throw Error("serve: --root is required");
  const fs::path registry = fs::path(settings_.root) / "studies.json";
  std::error_code ec;
  if (settings_.resume && !fs::exists(registry, ec))
    throw Error("serve --resume: " + registry.string() + " does not exist: no studies to continue under --root " + settings_.root);
  auto lock = std::make_shared<optim::ResultsFolder>(optim::ResultsFolderRequest{settings_.root, "--root", settings_.resume, false, {}});
  root_lock_ = lock;
  if (settings_.resume) {
    const Json j = json_file(registry);
    if (!j.is_object() || !j.contains("studies") || !j["studies"].is_array())
      throw Error(registry.string() + ": expected {\"studies\": [...]}");
    for (std::size_t i = 0; i < j["studies"].size(); ++i)
      specs_.push_back(study_spec_from_json(j["studies"][i], registry.string() + ": studies[" + std::to_string(i) + "]"));
    for (const StudySpec& spec : specs_) add_study(spec, true);
  }
  add_routes();
}

StudyServer::~StudyServer() { stop(); }

void StudyServer::add_study(const StudySpec& spec, bool resume) {
  const fs::path folder = fs::path(settings_.root) / spec.name;
  std::error_code ec;
  const bool has_run = fs::exists(folder / "run.json", ec);
  // A study whose nominal trial never finished has no run to resume: it starts again.
  if (resume && !has_run) fs::remove_all(folder, ec);
  studies_[spec.name] = std::make_shared<Study>(spec, folder.string(), settings_.trial_timeout_s, settings_.attempts, resume && has_run);
}

void StudyServer::write_registry() const {
  Json list = Json::array();
  for (const StudySpec& s : specs_) list.push_back(to_json(s));
  io::write_file_atomically((fs::path(settings_.root) / "studies.json").string(), Json{{"studies", list}}.dump(2) + "\n");
}

std::shared_ptr<Study> StudyServer::find(const std::string& name) const {
  std::lock_guard lock(mutex_);
  const auto it = studies_.find(name);
  return it == studies_.end() ? nullptr : it->second;
}

int StudyServer::bind() {
  const int port = settings_.port == 0 ? server_->bind_to_any_port(settings_.host) : (server_->bind_to_port(settings_.host, settings_.port) ? settings_.port : -1);
  if (port < 0) throw Error("serve: cannot listen on " + settings_.host + ":" + std::to_string(settings_.port) + " (in use, or not this host's address)");
  return port;
}

void StudyServer::listen() { server_->listen_after_bind(); }

void StudyServer::stop() {
  std::map<std::string, std::shared_ptr<Study>> studies;
  {
    std::lock_guard lock(mutex_);
    studies = studies_;
  }
  for (auto& [name, study] : studies) study->close();
  if (server_) server_->stop();
}

void StudyServer::add_routes() {
  httplib::Server& s = *server_;
  s.set_payload_max_length(settings_.max_body_bytes);
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (settings_.token.empty()) return httplib::Server::HandlerResponse::Unhandled;
    const std::string auth = req.get_header_value("Authorization");
    if (auth.rfind("Bearer ", 0) == 0 && same_token(auth.substr(7), settings_.token)) return httplib::Server::HandlerResponse::Unhandled;
    refuse(res, 401, auth.empty() ? "no token: this server needs \"Authorization: Bearer TOKEN\" on every request"
                                  : "the token is wrong");
    return httplib::Server::HandlerResponse::Handled;
  });
  s.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return;
    if (res.status == 413) refuse(res, 413, "the body is larger than this server takes");
    else if (res.status == 404) refuse(res, 404, "no route " + req.method + " " + req.path);
    else refuse(res, res.status, "HTTP " + std::to_string(res.status));
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    try {
      std::rethrow_exception(ep);
    } catch (const Error& e) {
      refuse(res, 400, e.what());
    } catch (const std::exception& e) {
      refuse(res, 500, std::string("internal error: ") + e.what());
    }
  });

  s.Post("/studies", [this](const httplib::Request& req, httplib::Response& res) {
    StudySpec spec = study_spec_from_json(parse_body(req, "POST /studies"), "POST /studies");
    std::lock_guard lock(mutex_);
    if (studies_.count(spec.name)) return refuse(res, 409, "study '" + spec.name + "' exists already");
    add_study(spec, false);
    specs_.push_back(spec);
    write_registry();
    reply(res, 201, studies_[spec.name]->status());
  });
  s.Get("/studies", [this](const httplib::Request&, httplib::Response& res) {
    Json list = Json::array();
    std::lock_guard lock(mutex_);
    for (const StudySpec& spec : specs_) list.push_back(studies_.at(spec.name)->status());
    reply(res, 200, {{"studies", list}});
  });
  const std::string study = R"(/studies/([A-Za-z0-9_-]+))";
  s.Get(study, [this](const httplib::Request& req, httplib::Response& res) {
    if (auto st = find(req.matches[1])) return reply(res, 200, st->status());
    refuse(res, 404, "no study '" + std::string(req.matches[1]) + "'");
  });
  s.Post(study + "/ask", [this](const httplib::Request& req, httplib::Response& res) {
    const auto st = find(req.matches[1]);
    if (!st) return refuse(res, 404, "no study '" + std::string(req.matches[1]) + "'");
    const double wait = wait_seconds(req);
    if (st->state() == Study::State::Running) st->executor().wait_for_pending(wait);
    if (const auto asked = st->executor().take_ask())
      return reply(res, 200, {{"study", st->spec().name}, {"trial", asked->index}, {"trial_id", asked->trial_id}, {"attempt", asked->attempt},
                              {"reference", asked->reference}, {"reference_csv", asked->reference_csv},
                              {"tell", "/studies/" + st->spec().name + "/trials/" + asked->trial_id + "/log"}});
    if (st->state() == Study::State::Finished) {
      const fs::path summary = fs::path(st->folder()) / "summary.json";
      return reply(res, 200, {{"done", true}, {"summary", json_file(summary)}});
    }
    if (st->state() != Study::State::Running) return reply(res, 409, st->status());
    reply(res, 202, {{"state", "optimising"}, {"hint", "no trial yet: ask again"}});
  });
  s.Post(study + R"(/trials/([A-Za-z0-9_-]+)/log)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto st = find(req.matches[1]);
    if (!st) return refuse(res, 404, "no study '" + std::string(req.matches[1]) + "'");
    const std::string id = req.matches[2];
    std::string log = req.body, qpos;
    if (req.get_header_value("Content-Type").rfind("application/json", 0) == 0) {
      const Json j = parse_body(req, "the tell of trial " + id);
      if (!j.is_object() || !j.contains("log") || !j["log"].is_string()) throw Error("the tell of trial " + id + ": expected {\"log\": CSV text, [\"qpos\": CSV text]}");
      log = j["log"].get<std::string>();
      if (j.contains("qpos") && j["qpos"].is_string()) qpos = j["qpos"].get<std::string>();
    }
    try {
      const TellVerdict verdict = st->executor().tell(id, execution::with_trial_id(log, id), std::move(qpos));
      if (verdict.accepted) return reply(res, 200, {{"accepted", true}, {"trial_id", id}, {"outcome", outcome_json(verdict.outcome)}});
      reply(res, 422, {{"error", verdict.refusal}, {"attempts_left", verdict.attempts_left}});
    } catch (const RemoteExecutor::TellRefused& e) {
      refuse(res, 409, e.what());
    }
  });
  s.Get(study + "/summary", [this](const httplib::Request& req, httplib::Response& res) {
    const auto st = find(req.matches[1]);
    if (!st) return refuse(res, 404, "no study '" + std::string(req.matches[1]) + "'");
    const fs::path summary = fs::path(st->folder()) / "summary.json";
    std::error_code ec;
    if (st->state() == Study::State::Running || !fs::exists(summary, ec)) return refuse(res, 404, "study '" + st->spec().name + "' has no summary yet");
    reply(res, 200, json_file(summary));
  });
  s.Get(study + "/trials", [this](const httplib::Request& req, httplib::Response& res) {
    const auto st = find(req.matches[1]);
    if (!st) return refuse(res, 404, "no study '" + std::string(req.matches[1]) + "'");
    Json trials = Json::array();
    std::error_code ec;
    const fs::path log = fs::path(st->folder()) / "trials.jsonl";
    if (fs::exists(log, ec))
      for (const record::TrialRecord& t : record::read_trial_log(log).records) trials.push_back(record::to_json(t));
    reply(res, 200, {{"trials", trials}});
  });
}

}  // namespace wbtune::serve
