#include "wbtune/record/bo_state_json.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/bo_settings_json.hpp"

#include <string>
#include <vector>

namespace wbtune::record {
namespace {

nlohmann::json vector_to_json(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
nlohmann::json optional_vector_to_json(const std::optional<Eigen::VectorXd>& v) {
  return v ? vector_to_json(*v) : nlohmann::json(nullptr);
}

// Any size: BayesianOptimizer::from_state checks it against the dimension.
Eigen::VectorXd vector_from_json(const nlohmann::json& j) {
  const auto values = j.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
}
std::optional<Eigen::VectorXd> optional_vector_from_json(const nlohmann::json& j) {
  if (j.is_null()) return std::nullopt;
  return vector_from_json(j);
}

nlohmann::json samples_to_json(const bo::BoState& s) {
  nlohmann::json xs = nlohmann::json::array();
  std::vector<double> ys;
  std::vector<bool> failed;
  for (const bo::Observation& o : s.samples) {
    xs.push_back(vector_to_json(o.x));
    ys.push_back(o.y);
    failed.push_back(o.failed);
  }
  return {{"x", xs}, {"y", ys}, {"failed", failed}, {"believed", s.believed}};
}

nlohmann::json suggestion_to_json(const std::optional<bo::BoSuggestion>& l) {
  if (!l) return nullptr;
  return {{"x", vector_to_json(l->x)}, {"confidence", l->confidence}, {"mean", l->mean},
          {"variance", l->variance},   {"acquisition", l->acquisition}, {"kappa", l->kappa},
          {"iteration", l->iteration}};
}

void read_samples(const nlohmann::json& samples, bo::BoState& s) {
  const auto& xs = samples.at("x");
  const auto ys = samples.at("y").get<std::vector<double>>();
  const std::size_t n = ys.size();
  if (xs.size() != n) throw Error("bo state: samples.x and samples.y differ in length");
  // States saved before failure flags existed have none: no trial was flagged.
  const std::vector<bool> failed =
      samples.contains("failed") ? samples.at("failed").get<std::vector<bool>>() : std::vector<bool>(n, false);
  if (failed.size() != n) throw Error("bo state: samples.failed and samples.y differ in length");
  s.believed = samples.value("believed", std::size_t{0});  // older states hold no lies
  for (std::size_t i = 0; i < n; ++i) s.samples.push_back({vector_from_json(xs[i]), ys[i], failed[i]});
}

bo::BoHyperparameters hyperparameters_from_json(const nlohmann::json& h) {
  bo::BoHyperparameters out;
  out.length_scales = vector_from_json(h.at("length_scales"));
  out.signal_variance = h.at("signal_variance").get<double>();
  out.noise_variance = h.at("noise_variance").get<double>();
  // Informative, and never read back: taken when it is a number, never refused.
  if (h.contains("jitter") && h.at("jitter").is_number()) out.jitter = h.at("jitter").get<double>();
  return out;
}

bo::BoSuggestion suggestion_from_json(const nlohmann::json& l) {
  bo::BoSuggestion s;
  s.x = vector_from_json(l.at("x"));
  s.confidence = l.at("confidence").get<double>();
  s.mean = l.at("mean").get<double>();
  s.variance = l.at("variance").get<double>();
  s.acquisition = l.at("acquisition").get<double>();
  s.kappa = l.at("kappa").get<double>();
  s.iteration = l.at("iteration").get<int>();
  return s;
}

}  // namespace

nlohmann::json to_json(const bo::BoState& s) {
  nlohmann::json j;
  j["format"] = "wbtune.bo.optimizer";
  j["version"] = 1;
  j["settings"] = to_json(s.settings);
  j["lower"] = vector_to_json(s.lower);
  j["upper"] = vector_to_json(s.upper);
  j["default_point"] = optional_vector_to_json(s.default_point);
  nlohmann::json design = nlohmann::json::array();
  for (const Eigen::VectorXd& row : s.design) design.push_back(vector_to_json(row));
  j["design"] = design;
  j["samples"] = samples_to_json(s);
  const bo::BoHyperparameters& h = s.hyperparameters;
  j["hyperparameters"] = {{"length_scales", vector_to_json(h.length_scales)},
                          {"signal_variance", h.signal_variance},
                          {"noise_variance", h.noise_variance},
                          {"jitter", h.jitter}};
  j["samples_at_last_fit"] = s.samples_at_last_fit;
  j["random_state"] = s.random_state;
  j["pending"] = optional_vector_to_json(s.pending);
  j["pending_repeats"] = s.pending_repeats;
  j["last_bo"] = suggestion_to_json(s.last_bo);
  return j;
}

// The keys in the order the reader has always taken them, so that a state with several faults
// of form is refused with the same message.
bo::BoState bo_state_from_json(const nlohmann::json& j) {
  try {
    if (!j.is_object() || j.value("format", "") != "wbtune.bo.optimizer")
      throw Error("bo state: not a wbtune.bo.optimizer JSON object");
    if (j.at("version").get<int>() != 1) throw Error("bo state: unsupported version (expected 1)");
    bo::BoState s;
    s.settings = bo_settings_from_json(j.at("settings"));
    s.lower = vector_from_json(j.at("lower"));
    s.upper = vector_from_json(j.at("upper"));
    s.default_point = optional_vector_from_json(j.at("default_point"));
    const nlohmann::json& design = j.at("design");
    for (std::size_t i = 0; i < design.size(); ++i) s.design.push_back(vector_from_json(design[i]));
    s.random_state = j.at("random_state").get<std::string>();
    read_samples(j.at("samples"), s);
    s.hyperparameters = hyperparameters_from_json(j.at("hyperparameters"));
    s.samples_at_last_fit = j.at("samples_at_last_fit").get<long>();
    s.pending = optional_vector_from_json(j.at("pending"));
    s.pending_repeats = j.value("pending_repeats", -1L);  // absent before the repeat stop
    if (!j.at("last_bo").is_null()) s.last_bo = suggestion_from_json(j.at("last_bo"));
    return s;
  } catch (const nlohmann::json::exception& e) {
    throw Error(std::string("bo state: malformed JSON (") + e.what() + ")");
  }
}

}  // namespace wbtune::record
