#include "wbtune/record/sweep_item.hpp"

#include "wbtune/common/error.hpp"
#include "wbtune/record/json_fields.hpp"

namespace wbtune::record {

nlohmann::json to_json(const SweepItem& item) {
  nlohmann::json j = {{"kind", item.kind == SweepItem::Kind::run ? "run" : "check"},
                      {"instance", item.instance},
                      {"parameters", to_json(item.parameters)}};
  if (item.kind == SweepItem::Kind::run) {
    j["optimizer"] = item.optimizer;
    j["seed"] = item.seed;
    if (item.repeat) j["repeat"] = *item.repeat;
  }
  return j;
}

SweepItem sweep_item_from_json(const nlohmann::json& j, const std::string& where) {
  const JsonFields f(j, where);
  SweepItem item;
  const std::string kind = f.string("kind");
  if (kind != "check" && kind != "run")
    throw Error(where + ": field 'kind' must be \"check\" or \"run\", got \"" + kind + "\"");
  item.kind = kind == "run" ? SweepItem::Kind::run : SweepItem::Kind::check;
  item.instance = f.integer("instance");
  item.parameters = instance_parameters_from(f, "parameters");
  if (item.kind == SweepItem::Kind::run) {
    item.optimizer = f.string("optimizer");
    item.seed = f.unsigned_integer("seed");
    item.repeat = f.optional_integer("repeat");
  }
  return item;
}

std::string to_text(const SweepItem& item) { return to_json(item).dump(); }

SweepItem sweep_item_from_text(const std::string& text, const std::string& where) {
  return sweep_item_from_json(parse_json_text(text, where), where);
}

}  // namespace wbtune::record
