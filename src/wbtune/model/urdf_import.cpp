#include "wbtune/model/urdf_import.hpp"

#include "wbtune/io/scratch_folder.hpp"
#include "wbtune/model/name_suggestions.hpp"

#include <mujoco/mujoco.h>
#include <tinyxml2.h>

#include <Eigen/Geometry>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <vector>

namespace wbtune::model {
namespace {

namespace fs = std::filesystem;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// Efforts at or above this are simulator placeholders, not a motor's torque (iCub: 50000).
constexpr double kPlaceholderEffort = 10000.0;

// Where an error happened: the URDF, and the description that named it.
struct Source {
  std::string urdf, description;
  std::string where() const {
    std::string text = "URDF '" + urdf + "'";
    if (!description.empty()) text += " (robot description '" + description + "')";
    return text;
  }
  [[noreturn]] void fail(const std::string& what) const { throw Error(where() + ": " + what); }
};

std::string line_of(const XMLElement* e) { return "line " + std::to_string(e->GetLineNum()); }

std::string number_text(double value) {
  std::array<char, 32> buffer{};
  const auto end = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value).ptr;
  return std::string(buffer.data(), end);
}

// A URDF joint as far as the import needs it.
struct UrdfJoint {
  std::string name, type;
  double effort = std::nan("");  // NaN when the URDF gives none
  std::string effort_text;       // as written, for messages
};

std::vector<XMLElement*> children(XMLElement* parent, const char* name) {
  std::vector<XMLElement*> found;
  for (XMLElement* e = parent->FirstChildElement(name); e; e = e->NextSiblingElement(name)) found.push_back(e);
  return found;
}

std::string required_name(const XMLElement* e, const Source& source) {
  const char* name = e->Attribute("name");
  if (!name || !*name)
    source.fail("<" + std::string(e->Name()) + "> at " + line_of(e) +
                " has no name: every link and joint needs a unique name attribute");
  return name;
}

// Checks links and joints (names, types, parent/child links) and reads each joint's effort.
std::vector<UrdfJoint> read_joints(XMLElement* robot, const Source& source) {
  std::vector<std::string> links;
  for (XMLElement* link : children(robot, "link")) links.push_back(required_name(link, source));
  const std::set<std::string> known(links.begin(), links.end());
  std::vector<UrdfJoint> joints;
  for (XMLElement* e : children(robot, "joint")) {
    UrdfJoint joint;
    joint.name = required_name(e, source);
    joint.type = e->Attribute("type") ? e->Attribute("type") : "";
    const std::string what = "joint '" + joint.name + "' (" + line_of(e) + ")";
    if (joint.type == "floating" || joint.type == "planar")
      source.fail(what + " has type '" + joint.type +
                  "', which the import does not support (MuJoCo 2.2.2 makes a free joint inside the tree of a "
                  "floating one, three joints of a planar one): use revolute, continuous, prismatic or fixed joints");
    if (joint.type != "revolute" && joint.type != "continuous" && joint.type != "prismatic" && joint.type != "fixed")
      source.fail(what + " has type '" + joint.type + "'; expected revolute, continuous, prismatic or fixed");
    for (const char* end : {"parent", "child"}) {
      const XMLElement* link = e->FirstChildElement(end);
      const char* name = link ? link->Attribute("link") : nullptr;
      if (!name) source.fail(what + " has no <" + std::string(end) + " link=\"...\"/>");
      if (!known.contains(name))
        source.fail(what + ": " + end + " link '" + name + "' is not a link of the URDF; nearest names: " +
                    format_nearest_names(name, links));
    }
    if (const XMLElement* limit = e->FirstChildElement("limit"); limit && limit->Attribute("effort")) {
      joint.effort_text = limit->Attribute("effort");
      char* end = nullptr;
      joint.effort = std::strtod(joint.effort_text.c_str(), &end);
      if (end == joint.effort_text.c_str() || *end != '\0') joint.effort = std::nan("");
    }
    joints.push_back(std::move(joint));
  }
  return joints;
}

// Absolute path of a URDF mesh file name (see urdf_import.hpp), or an Error listing the tries.
std::string resolve_mesh(const std::string& filename, const fs::path& urdf_dir, const std::string& meshdir,
                         const XMLElement* mesh, const Source& source) {
  std::string name = filename;
  if (name.starts_with("file://")) name = name.substr(7);
  std::vector<fs::path> bases;
  if (!meshdir.empty()) bases.push_back(urdf_dir / meshdir);
  std::vector<std::string> parts;  // folders to try under each base, in runs
  if (name.starts_with("package://")) {
    for (fs::path dir = urdf_dir; bases.size() < 5; dir = dir.parent_path()) {
      bases.push_back(dir);
      if (dir == dir.parent_path()) break;
    }
    for (const fs::path& part : fs::path(name.substr(10)).parent_path()) parts.push_back(part.string());
  } else if (fs::path(name).is_absolute()) {
    if (fs::is_regular_file(name)) return fs::path(name).lexically_normal().string();
  } else {
    bases.push_back(urdf_dir);
    for (const fs::path& part : fs::path(name).parent_path()) parts.push_back(part.string());
  }
  const fs::path file = fs::path(name).filename();
  for (const fs::path& base : bases)
    for (std::size_t length = parts.size() + 1; length-- > 0;)
      for (std::size_t start = 0; start + length <= parts.size(); ++start) {
        fs::path candidate = base;
        for (std::size_t k = start; k < start + length; ++k) candidate /= parts[k];
        candidate = (candidate / file).lexically_normal();
        if (fs::is_regular_file(candidate)) return candidate.string();
      }
  std::string folders;
  for (const fs::path& base : bases) folders += (folders.empty() ? "'" : ", '") + base.lexically_normal().string() + "'";
  source.fail("mesh '" + filename + "' (" + line_of(mesh) + ") not found" +
              (bases.empty() ? std::string() : " under " + folders + " (and the folders named in its path below them)") +
              ": put the file there, or give its path relative to the URDF's folder");
}

// The copy MuJoCo reads: absolute mesh paths, and the compiler settings the import needs.
void prepare_for_mujoco(XMLElement* robot, const Source& source) {
  XMLElement* mujoco = robot->FirstChildElement("mujoco");
  if (!mujoco) mujoco = robot->InsertFirstChild(robot->GetDocument()->NewElement("mujoco"))->ToElement();
  XMLElement* compiler = mujoco->FirstChildElement("compiler");
  if (!compiler) compiler = mujoco->InsertFirstChild(robot->GetDocument()->NewElement("compiler"))->ToElement();
  const std::string meshdir = compiler->Attribute("meshdir") ? compiler->Attribute("meshdir") : "";
  compiler->DeleteAttribute("meshdir");
  compiler->SetAttribute("fusestatic", "false");  // keep fixed-joint frames (hands, soles) as bodies
  compiler->SetAttribute("strippath", "false");   // keep the absolute mesh paths written below
  if (!compiler->Attribute("discardvisual")) compiler->SetAttribute("discardvisual", "false");
  if (!compiler->Attribute("balanceinertia")) compiler->SetAttribute("balanceinertia", "true");
  const fs::path urdf_dir = fs::path(source.urdf).parent_path();
  for (XMLElement* link : children(robot, "link"))
    for (const char* kind : {"visual", "collision"})
      for (XMLElement* shape : children(link, kind)) {
        XMLElement* geometry = shape->FirstChildElement("geometry");
        XMLElement* mesh = geometry ? geometry->FirstChildElement("mesh") : nullptr;
        if (!mesh) continue;
        const char* filename = mesh->Attribute("filename");
        if (!filename || !*filename)
          source.fail("link '" + std::string(link->Attribute("name")) + "': <mesh> at " + line_of(mesh) +
                      " has no filename");
        mesh->SetAttribute("filename", resolve_mesh(filename, urdf_dir, meshdir, mesh, source).c_str());
      }
}

// MuJoCo's MJCF of the prepared URDF copy.
std::string mujoco_mjcf(XMLDocument& prepared, const Source& source) {
  const io::ScratchFolder scratch("wbtune_urdf_");  // removed when the import ends, whatever happens
  const std::string urdf_copy = (scratch.path() / "robot.urdf").string();
  const std::string mjcf = (scratch.path() / "robot.xml").string();
  if (prepared.SaveFile(urdf_copy.c_str()) != tinyxml2::XML_SUCCESS)
    throw Error("cannot write the URDF copy '" + urdf_copy + "' for " + source.where());
  std::array<char, 1024> message{};
  {
    // mj_saveLastXML writes the model that the last mj_loadXML parsed: a global of MuJoCo's.
    static std::mutex last_xml;
    const std::lock_guard lock(last_xml);
    mjModel* m = mj_loadXML(urdf_copy.c_str(), nullptr, message.data(), static_cast<int>(message.size()));
    if (!m) source.fail("MuJoCo cannot load it: " + std::string(message.data()));
    const int saved = mj_saveLastXML(mjcf.c_str(), m, message.data(), static_cast<int>(message.size()));
    mj_deleteModel(m);
    if (!saved) source.fail("MuJoCo cannot save it as MJCF: " + std::string(message.data()));
  }
  std::ifstream in(mjcf);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

XMLElement* root_body(XMLElement* mujoco, const Source& source) {
  XMLElement* world = mujoco->FirstChildElement("worldbody");
  const std::vector<XMLElement*> bodies = world ? children(world, "body") : std::vector<XMLElement*>{};
  if (bodies.size() != 1) {
    std::string names;
    for (const XMLElement* b : bodies) names += (names.empty() ? "'" : ", '") + std::string(b->Attribute("name")) + "'";
    source.fail("has " + std::to_string(bodies.size()) + " root links (" + (names.empty() ? "none" : names) +
                "): the import needs one tree, every link but the root the child of a joint");
  }
  return bodies.front();
}

// Three numbers of a URDF attribute ("x y z"), zeros when absent (MuJoCo has parsed it already).
Eigen::Vector3d triple(const XMLElement* e, const char* attribute) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  if (const char* text = e ? e->Attribute(attribute) : nullptr) std::istringstream(text) >> v.x() >> v.y() >> v.z();
  return v;
}

// mj_saveLastXML writes 6 significant digits (a rotation off by ~5e-7 rad): each link's frame is
// written again from its joint's <origin>, exactly (URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll)).
void restore_link_frames(XMLElement* body, const std::map<std::string, const XMLElement*>& origin_of_child) {
  for (XMLElement* e = body->FirstChildElement("body"); e; e = e->NextSiblingElement("body")) {
    const char* name = e->Attribute("name");
    if (auto it = name ? origin_of_child.find(name) : origin_of_child.end(); it != origin_of_child.end()) {
      const Eigen::Vector3d p = triple(it->second, "xyz"), rpy = triple(it->second, "rpy");
      const Eigen::Quaterniond q = Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                                   Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX());
      e->SetAttribute("pos", (number_text(p.x()) + " " + number_text(p.y()) + " " + number_text(p.z())).c_str());
      e->SetAttribute("quat", (number_text(q.w()) + " " + number_text(q.x()) + " " + number_text(q.y()) + " " +
                               number_text(q.z()))
                                  .c_str());
    }
    restore_link_frames(e, origin_of_child);
  }
}

void restore_link_frames(XMLElement* mujoco, XMLElement* robot) {
  std::map<std::string, const XMLElement*> origin_of_child;
  for (XMLElement* joint : children(robot, "joint"))
    origin_of_child.emplace(joint->FirstChildElement("child")->Attribute("link"), joint->FirstChildElement("origin"));
  if (XMLElement* world = mujoco->FirstChildElement("worldbody")) restore_link_frames(world, origin_of_child);
}

void place_base(XMLElement* mujoco, const RobotDescription& description, const Source& source) {
  if (description.base == RobotDescription::Base::AsModel) return;
  XMLElement* root = root_body(mujoco, source);
  const Eigen::Vector3d& p = description.base_position;
  root->SetAttribute("pos", (number_text(p.x()) + " " + number_text(p.y()) + " " + number_text(p.z())).c_str());
  const double half = 0.5 * description.base_yaw;
  root->SetAttribute("quat", ("" + number_text(std::cos(half)) + " 0 0 " + number_text(std::sin(half))).c_str());
  for (const char* other : {"euler", "axisangle", "xyaxes", "zaxis"}) root->DeleteAttribute(other);
  if (description.base != RobotDescription::Base::Floating) return;
  XMLElement* joint = root->GetDocument()->NewElement("freejoint");
  joint->SetAttribute("name", "root");
  root->InsertFirstChild(joint);
}

// Every hinge/slide <joint> of the body tree, in MuJoCo's joint order (document order).
void collect_joints(XMLElement* body, std::vector<XMLElement*>& joints) {
  for (XMLElement* e = body->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    const char* type = e->Attribute("type");
    if (tag == "joint" && (!type || std::string(type) == "hinge" || std::string(type) == "slide")) joints.push_back(e);
    if (tag == "body") collect_joints(e, joints);
  }
}

// Joint -> torque limit from the description, checked against the URDF's moving joints.
std::map<std::string, double> checked_torque_limits(const RobotDescription& description,
                                                    const std::vector<std::string>& moving, const Source& source) {
  std::map<std::string, double> limits;
  for (const auto& [joint, limit] : description.torque_limits) {
    if (std::find(moving.begin(), moving.end(), joint) == moving.end())
      source.fail("torque_limits: '" + joint + "' is not a revolute, continuous or prismatic joint; nearest names: " +
                  format_nearest_names(joint, moving));
    if (!std::isfinite(limit) || limit <= 0.0)
      source.fail("torque_limits." + joint + " = " + number_text(limit) + ": expected a number > 0 (N m or N)");
    if (!limits.emplace(joint, limit).second) source.fail("torque_limits: joint '" + joint + "' is given twice");
  }
  return limits;
}

void add_motors(XMLElement* mujoco, const RobotDescription& description, const std::vector<UrdfJoint>& urdf_joints,
                const Source& source) {
  std::map<std::string, const UrdfJoint*> by_name;
  std::vector<std::string> moving;
  for (const UrdfJoint& j : urdf_joints) {
    by_name.emplace(j.name, &j);
    if (j.type != "fixed") moving.push_back(j.name);
  }
  const std::map<std::string, double> limits = checked_torque_limits(description, moving, source);
  std::vector<XMLElement*> joints;
  if (XMLElement* world = mujoco->FirstChildElement("worldbody")) collect_joints(world, joints);
  XMLElement* actuator = mujoco->FirstChildElement("actuator");
  if (!actuator) actuator = mujoco->InsertEndChild(mujoco->GetDocument()->NewElement("actuator"))->ToElement();
  std::vector<std::string> placeholders;
  for (const XMLElement* joint : joints) {
    const std::string name = joint->Attribute("name") ? joint->Attribute("name") : "";
    double limit = 0.0;
    if (auto it = limits.find(name); it != limits.end()) {
      limit = it->second;
    } else {
      const auto urdf = by_name.find(name);
      limit = urdf == by_name.end() ? std::nan("") : urdf->second->effort;
      if (!(limit > 0.0 && limit < kPlaceholderEffort)) {  // also NaN: no effort
        const std::string text = urdf == by_name.end() ? "" : urdf->second->effort_text;
        placeholders.push_back("'" + name + "' (effort " + (text.empty() ? "missing" : "\"" + text + "\"") + ")");
        continue;
      }
    }
    const std::string range = number_text(-limit) + " " + number_text(limit);
    XMLElement* motor = mujoco->GetDocument()->NewElement("motor");
    motor->SetAttribute("name", name.c_str());
    motor->SetAttribute("joint", name.c_str());
    motor->SetAttribute("gear", "1");
    motor->SetAttribute("ctrllimited", "true");
    motor->SetAttribute("ctrlrange", range.c_str());
    motor->SetAttribute("forcelimited", "true");
    motor->SetAttribute("forcerange", range.c_str());
    actuator->InsertEndChild(motor);
  }
  if (placeholders.empty()) return;
  std::string list;
  for (const std::string& p : placeholders) list += (list.empty() ? "" : ", ") + p;
  source.fail(std::to_string(placeholders.size()) + " joint(s) have no usable torque limit: " + list +
              ". An effort that is missing, not > 0 or >= " + number_text(kPlaceholderEffort) +
              " N m is a placeholder, not a motor's torque: give each joint's limit under `torque_limits:` in the "
              "robot description");
}

// Robot geoms collide with the environment only (the contype/conaffinity rule is in the header).
void restrict_collisions(XMLElement* element) {
  for (XMLElement* e = element->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name();
    if (tag == "geom") {
      const bool visual_only = e->IntAttribute("contype", 1) == 0 && e->IntAttribute("conaffinity", 1) == 0;
      if (!visual_only) {
        e->SetAttribute("contype", 2);
        e->SetAttribute("conaffinity", 1);
      }
    }
    if (tag == "body") restrict_collisions(e);
  }
}

}  // namespace

std::string urdf_to_mjcf(const RobotDescription& description) {
  const Source source{description.model_file, description.file};
  if (!fs::is_regular_file(description.model_file)) source.fail("does not exist or is not a file");
  XMLDocument urdf;
  if (urdf.LoadFile(description.model_file.c_str()) != tinyxml2::XML_SUCCESS)
    source.fail("not readable XML: " + std::string(urdf.ErrorStr()));
  XMLElement* robot = urdf.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    source.fail("the root element is <" + std::string(robot ? robot->Name() : "") + ">, expected <robot>");
  const std::vector<UrdfJoint> joints = read_joints(robot, source);
  if (description.base == RobotDescription::Base::Floating)
    for (const UrdfJoint& joint : joints)
      if (joint.name == "root")
        source.fail("a joint is named 'root', the name of the free joint that a floating base adds: rename it");
  prepare_for_mujoco(robot, source);

  XMLDocument mjcf;
  if (mjcf.Parse(mujoco_mjcf(urdf, source).c_str()) != tinyxml2::XML_SUCCESS)
    source.fail("MuJoCo's MJCF of it does not parse: " + std::string(mjcf.ErrorStr()));
  XMLElement* mujoco = mjcf.RootElement();
  restore_link_frames(mujoco, robot);
  place_base(mujoco, description, source);
  add_motors(mujoco, description, joints, source);
  if (description.collisions == RobotDescription::Collisions::EnvironmentOnly)
    if (XMLElement* world = mujoco->FirstChildElement("worldbody")) restrict_collisions(world);
  // Physics options (timestep, integrator, contacts) are left to the scene that includes it.
  std::string note = " Generated by wbtune from " + source.where() + ". ";
  for (std::size_t at = note.find("--"); at != std::string::npos; at = note.find("--")) note.replace(at, 2, "- -");
  mjcf.InsertFirstChild(mjcf.NewComment(note.c_str()));  // "--" may not appear in an XML comment
  tinyxml2::XMLPrinter printer;
  mjcf.Print(&printer);
  return printer.CStr();
}

std::string write_urdf_as_mjcf(const RobotDescription& description, const std::string& directory) {
  const std::string text = urdf_to_mjcf(description);
  std::error_code error;
  fs::create_directories(directory, error);
  if (error) throw Error("cannot create folder '" + directory + "' for the MJCF of URDF '" +
                         description.model_file + "': " + error.message());
  const fs::path file = fs::path(directory) / (fs::path(description.model_file).stem().string() + ".xml");
  // Written whole then renamed: a reader never sees half a model.
  const fs::path partial = file.string() + ".partial." + std::to_string(getpid());
  {
    std::ofstream out(partial);
    out << text;
    if (!out.flush()) throw Error("cannot write '" + partial.string() + "' (MJCF of URDF '" + description.model_file + "')");
  }
  fs::rename(partial, file, error);
  if (error) throw Error("cannot rename '" + partial.string() + "' to '" + file.string() + "': " + error.message());
  return file.string();
}

}  // namespace wbtune::model
