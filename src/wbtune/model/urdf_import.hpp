#pragma once
// URDF import: turns a published URDF robot into an MJCF model that wbtune can control, as the
// robot description asks (base, collisions, torque limits). MuJoCo 2.2.2 has no model-editing
// API, so the URDF goes through MuJoCo's own URDF parser (mj_loadXML on a prepared copy, then
// mj_saveLastXML) and the resulting MJCF text is edited with tinyxml2.
//
// What the MJCF holds, from the URDF:
//  * One body per link, fixed-joint links included (fusestatic is forced off: otherwise MuJoCo
//    fuses hand and sole frames into their parents, and the root link into the world).
//  * Each <collision> is a geom of group 0; each <visual> (unless the URDF's own
//    <mujoco><compiler discardvisual="true"/> drops them) a geom of group 1 with
//    contype = conaffinity = 0 and density 0: drawn, never in contact, no mass.
//  * Mesh files are written as absolute paths: `package://PKG/DIR/F` is looked up under the
//    URDF's folder and its parents (any run of PKG/DIR's folders, longest first, then F
//    alone), relative names under the URDF's folder, both also under the URDF's compiler
//    meshdir if it sets one. MuJoCo 2.2.2's URDF parser would keep only the file name.
//  * Link frames (body pos/quat) are written from the URDF origins at full precision; the other
//    numbers (inertials, geom sizes, joint axes and ranges) are MuJoCo's, 6 significant digits.
//  * No physics options are added (timestep, integrator, gravity): those are the scene's.
//
// What the description changes (model/robot_model.hpp, RobotDescription):
//  * base: Floating adds <freejoint name="root"/> as the root body's first joint (a URDF joint
//    named "root" is then an error) and puts the root at base_position, turned by base_yaw
//    about z (the free joint's qpos0); Fixed puts the root there with no joint; AsModel leaves
//    the root at the world origin, with no joint.
//  * Motors: one <motor> per hinge/slide joint, named like the joint, gear 1, with
//    ctrlrange = forcerange = [-L, L]: L from torque_limits, else from the URDF's
//    <limit effort>. An effort that is missing, 0, not a number or >= 10000 N m (a simulator
//    placeholder, like iCub's 50000) without a torque_limits entry is an error listing every
//    such joint.
//  * collisions: EnvironmentOnly gives every colliding robot geom contype = 2, conaffinity = 1.
//    MuJoCo tests two geoms for contact when (contype1 & conaffinity2) || (contype2 &
//    conaffinity1): robot-robot is (2 & 1) || (2 & 1) = 0, never; robot against an environment
//    geom with MuJoCo's default contype = conaffinity = 1 is (2 & 1) || (1 & 1) = 1, always. AsModel keeps
//    MuJoCo's default: every pair collides except a body with its parent, so with fixed-joint
//    links kept as bodies, geoms two links apart (across a fixed joint) may touch.
//
// Refused, with an Error naming the URDF file (and the description file when there is one),
// the element and its line, and the value: a root element other than <robot>, an unnamed
// link or joint, a joint type other than revolute, continuous, prismatic and fixed (MuJoCo
// would make a free joint inside the tree, or three joints, of a floating or planar one), a
// joint naming an unknown link, more than one root link, a mesh file not found, and a
// torque_limits entry naming no hinge/slide joint (with the nearest names) or not > 0.
#include "wbtune/model/robot_model.hpp"

#include <string>

namespace wbtune::model {

// Converts a URDF robot into MJCF text that MuJoCo 2.2.2 loads, following the description.
// `description.model_file` is the URDF (absolute). Throws Error naming the URDF (and the
// description file `description.file` when non-empty), the element/joint and the value.
std::string urdf_to_mjcf(const RobotDescription& description);

// Writes that MJCF into `directory` (created if needed), never next to the user's files;
// returns the file path: `directory`/<URDF file stem>.xml. The mesh paths in it are absolute.
std::string write_urdf_as_mjcf(const RobotDescription& description, const std::string& directory);

}  // namespace wbtune::model
