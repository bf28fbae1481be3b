// `wbtune import-urdf DESCRIPTION --out FILE.xml`: writes the MJCF that a robot description
// makes of its URDF (free joint or fixed root, one motor per joint from the torque limits,
// collision filter, fixed-joint frames kept), so that a scene can <include> the robot exactly
// as the controller loads it. The controller itself converts the URDF in memory; this command
// is only for building scenes.
#include "wbtune/cli/command_registry.hpp"
#include "wbtune/io/checked_file.hpp"
#include "wbtune/model/robot_description.hpp"
#include "wbtune/model/robot_model.hpp"
#include "wbtune/model/urdf_import.hpp"

#include <iostream>

namespace {

void import_urdf(const std::string& description_file, const std::string& out) {
  const wbtune::model::RobotDescription description = wbtune::model::read_robot_description(description_file);
  if (!wbtune::model::is_urdf_file(description.model_file))
    throw wbtune::Error(description_file + ": model = '" + description.model_file +
                        "' is not a URDF (.urdf); an MJCF model needs no import, a scene can include it as it is");
  // The whole description is checked (frames, actuators, initial state) before anything is written.
  const wbtune::model::RobotModel robot = wbtune::model::RobotModel::load_description(description_file);
  wbtune::io::CheckedFile file(out, wbtune::io::CheckedFile::Mode::Truncate);
  file.stream() << "<!-- Written by `wbtune import-urdf " << description_file << "` from " << description.model_file
                << "; regenerate rather than edit. -->\n"
                << wbtune::model::urdf_to_mjcf(description);
  file.close();
  std::cout << "import-urdf: wrote " << out << " (" << robot.nq() << " qpos, " << robot.nv() << " dofs, " << robot.nu()
            << " motors, " << (robot.floating_base() ? "floating" : "fixed") << " base)\n";
}

const wbtune::cli::RegisterCommand reg{
    {"", "import-urdf", "Write the MJCF a robot description makes of its URDF, for scenes to include",
     [](CLI::App& app) {
       static std::string description, out;
       app.add_option("DESCRIPTION", description, "robot description (YAML) whose model is a URDF")->required();
       app.add_option("--out", out, "MJCF file to write")->required();
       app.callback([] { import_urdf(description, out); });
     }}};

}  // namespace
