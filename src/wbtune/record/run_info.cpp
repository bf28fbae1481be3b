#include "wbtune/record/run_info.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

#include <cstdint>
#include <fstream>

namespace wbtune::record {

nlohmann::json to_json(const RunInfo& r) {
  nlohmann::json j = {{"scenario_file", r.scenario_file},
                      {"optimizer", r.optimizer},
                      {"preset", r.preset},
                      {"seed", r.seed},
                      {"omega_names", r.omega_names}};
  if (r.parallel > 1) j["parallel"] = r.parallel;
  if (!r.trials_run_by.empty()) j["trials_run_by"] = r.trials_run_by;
  if (!r.context.empty()) j["context"] = r.context;
  if (r.experience)
    j["experience"] = {{"store", r.experience->store}, {"trials_up_to", r.experience->trials_up_to}, {"run", r.experience->run}};
  if (r.inputs) {
    nlohmann::json inputs = nlohmann::json::object();
    for (const auto& [role, input] : *r.inputs) inputs[role] = {{"file", input.file}, {"hash", input.hash}};
    j["inputs"] = inputs;
  }
  return j;
}

RunInfo run_info_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  RunInfo r;
  r.scenario_file = f.string("scenario_file");
  r.optimizer = f.string("optimizer");
  r.preset = f.string("preset");
  r.seed = f.unsigned_integer("seed");
  r.omega_names = f.strings("omega_names");
  r.parallel = f.optional_integer("parallel").value_or(1);
  r.trials_run_by = f.optional_string("trials_run_by").value_or("");
  if (const std::optional<JsonFields> context = f.optional_object("context"))
    for (const auto& item : context->json().items()) r.context.emplace(item.key(), context->number(item.key()));
  if (const std::optional<JsonFields> experience = f.optional_object("experience")) {
    const auto whole = [&](const char* key) {
      const std::uint64_t value = experience->unsigned_integer(key);
      if (value > static_cast<std::uint64_t>(INT64_MAX)) throw Error(where + ": field 'experience." + key + "' is too large");
      return static_cast<std::int64_t>(value);
    };
    r.experience = RunExperience{experience->string("store"), whole("trials_up_to"), whole("run")};
  }
  if (r.parallel < 2 && f.has("parallel"))
    throw Error(where + ": field 'parallel' is " + std::to_string(r.parallel) + ", expected a width > 1 (absent for 1)");
  if (const std::optional<JsonFields> inputs = f.optional_object("inputs")) {
    r.inputs.emplace();
    for (const auto& item : inputs->json().items()) {
      const JsonFields input = inputs->object(item.key());
      (*r.inputs)[item.key()] = InputFile{input.string("file"), input.string("hash")};
    }
  }
  return r;
}

RunInfo read_run_info(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw Error(file.string() + ": cannot be read");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw Error(file.string() + ": unreadable (" + e.what() + ")");
  }
  if (!j.is_object()) throw Error(file.string() + ": unreadable (expected a JSON object)");
  return run_info_from_json(j, file.string());
}

void write_run_info(const std::filesystem::path& file, const RunInfo& run) { write_json_file(file, to_json(run)); }

}  // namespace wbtune::record
