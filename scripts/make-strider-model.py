#!/usr/bin/env python3
"""Writes models/strider_body.xml and models/strider_actuators.xml: Strider, wbtune's own humanoid.

Strider is the project's own design (not a model of any existing robot). Every link is a primitive
solid (box, solid cylinder, sphere); the inertias written to the MJCF are those solids' moments at
the link mass, about the link's centre of mass, axes = body axes. Run from anywhere:

    scripts/make-strider-model.py

Conventions (see models/README.md, "Strider"): every body frame has world axes at the zero pose
(x forward, y left, z up); roll joints turn about +x, pitch joints about +y (elbow and wrist about
-y, so that flexion is positive), yaw joints about +z.
"""
import os

MODELS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")


def box(m, sx, sy, sz):  # full edge lengths
    return (m / 12 * (sy * sy + sz * sz), m / 12 * (sx * sx + sz * sz), m / 12 * (sx * sx + sy * sy))


def cylinder_z(m, r, length):  # solid cylinder along z
    t = m * (3 * r * r + length * length) / 12
    return (t, t, m * r * r / 2)


def sphere(m, r):
    i = 0.4 * m * r * r
    return (i, i, i)


def f(x):
    return f"{x:.6g}"


def vec(v):
    return " ".join(f(x) for x in v)


def inertial(pos, mass, moments):
    return f'<inertial pos="{vec(pos)}" mass="{f(mass)}" diaginertia="{vec(moments)}"/>'


# ---- dimensions (m) and masses (kg) ---------------------------------------------------------
HIP_Y, HIP_Z = 0.075, -0.07        # hip centre in the pelvis frame (y = +-HIP_Y)
THIGH, SHIN = 0.26, 0.26           # hip-knee and knee-ankle lengths
ANKLE_H = 0.055                    # ankle centre above the sole
FOOT = (0.20, 0.10, 0.025)         # foot box: length, width, thickness
FOOT_X = 0.03                      # foot box centre ahead of the ankle
WAIST_Z = 0.08                     # waist joints above the pelvis origin
SHOULDER = (0.0, 0.16, 0.27)       # shoulder centre in the upper_body frame
NECK_Z = 0.33                      # neck joint above the waist
UPPER_ARM, FOREARM = 0.20, 0.18    # shoulder-elbow, elbow-wrist
PALM = 0.06                        # palm centre below the wrist joint

M = {"pelvis": 5.0, "waist": 0.5, "upper_body": 9.0, "head": 2.0,
     "hip": 0.6, "thigh": 3.2, "shin": 2.0, "ankle": 0.3, "foot": 0.9,
     "shoulder": 0.3, "shoulder_yoke": 0.3, "upper_arm": 1.4, "forearm": 0.8, "hand": 0.4}

# joint: (axis, range per side {'left': (lo, hi), 'right': (lo, hi)} or one range, torque limit, class)
LEG = [("hip_roll", "1 0 0", {"left": (-0.35, 0.8), "right": (-0.8, 0.35)}, 80, "leg"),
       ("hip_pitch", "0 1 0", (-1.9, 0.6), 120, "leg"),
       ("knee", "0 1 0", (0.0, 2.3), 120, "leg"),
       ("ankle_pitch", "0 1 0", (-0.8, 0.8), 80, "leg"),
       ("ankle_roll", "1 0 0", (-0.4, 0.4), 60, "leg")]
ARM = [("shoulder_pitch", "0 1 0", (-3.0, 1.0), 50, "arm"),
       ("shoulder_roll", "1 0 0", {"left": (-0.3, 2.6), "right": (-2.6, 0.3)}, 50, "arm"),
       ("shoulder_yaw", "0 0 1", (-1.5, 1.5), 30, "arm"),
       ("elbow", "0 -1 0", (0.0, 2.3), 30, "arm"),
       ("wrist_pitch", "0 -1 0", (-1.2, 1.2), 5, "wrist")]
TRUNK = [("waist_yaw", "0 0 1", (-1.0, 1.0), 80, "trunk"),
         ("waist_pitch", "0 1 0", (-0.35, 0.9), 100, "trunk"),
         ("neck_yaw", "0 0 1", (-1.3, 1.3), 10, "neck")]


def joint_xml(side, spec):
    name, axis, rng, _, cls = spec
    lo, hi = rng[side] if isinstance(rng, dict) else rng
    full = f"{side}_{name}" if side else name
    return f'<joint name="{full}" class="strider_{cls}" axis="{axis}" range="{f(lo)} {f(hi)}"/>'


def leg(side, s):
    y = s * HIP_Y
    fx, fy, fz = FOOT
    foot_com = (FOOT_X, 0, -ANKLE_H + 0.02)
    return f"""
    <!-- {side} leg: hip roll, hip pitch, knee, ankle pitch, ankle roll -->
    <body name="{side}_hip" pos="0 {f(y)} {f(HIP_Z)}">
      {joint_xml(side, LEG[0])}
      {inertial((0, 0, 0), M['hip'], sphere(M['hip'], 0.045))}
      <geom name="{side}_hip_geom" type="sphere" size="0.045"/>
      <body name="{side}_thigh">
        {joint_xml(side, LEG[1])}
        {inertial((0, 0, -0.12), M['thigh'], cylinder_z(M['thigh'], 0.05, THIGH))}
        <geom name="{side}_thigh_geom" type="capsule" size="0.05" fromto="0 0 -0.03 0 0 -0.22"/>
        <body name="{side}_shin" pos="0 0 {f(-THIGH)}">
          {joint_xml(side, LEG[2])}
          {inertial((0, 0, -0.11), M['shin'], cylinder_z(M['shin'], 0.04, SHIN))}
          <geom name="{side}_shin_geom" type="capsule" size="0.04" fromto="0 0 -0.02 0 0 -0.21"/>
          <body name="{side}_ankle" pos="0 0 {f(-SHIN)}">
            {joint_xml(side, LEG[3])}
            {inertial((0, 0, 0), M['ankle'], sphere(M['ankle'], 0.03))}
            <body name="{side}_foot">
              {joint_xml(side, LEG[4])}
              {inertial(foot_com, M['foot'], box(M['foot'], fx, fy, 0.04))}
              <geom name="{side}_foot_box" class="strider_foot" pos="{f(FOOT_X)} 0 {f(-ANKLE_H + fz / 2)}"/>
              <geom name="{side}_ankle_geom" type="capsule" size="0.03" fromto="0 -0.025 -0.01 0 0.025 -0.01"/>
              <!-- sole frame: centre of the foot box's bottom face; x forward, y left, z up -->
              <site name="{side}_foot_sole" class="strider_frame" pos="{f(FOOT_X)} 0 {f(-ANKLE_H)}"/>
            </body>
          </body>
        </body>
      </body>
    </body>"""


def arm(side, s):
    sx, sy, sz = SHOULDER
    return f"""
        <!-- {side} arm: shoulder pitch, roll, yaw, elbow, wrist pitch -->
        <body name="{side}_shoulder" pos="{f(sx)} {f(s * sy)} {f(sz)}">
          {joint_xml(side, ARM[0])}
          {inertial((0, 0, 0), M['shoulder'], sphere(M['shoulder'], 0.04))}
          <geom name="{side}_shoulder_geom" type="sphere" size="0.045"/>
          <body name="{side}_shoulder_yoke">
            {joint_xml(side, ARM[1])}
            {inertial((0, 0, 0), M['shoulder_yoke'], sphere(M['shoulder_yoke'], 0.04))}
            <body name="{side}_upper_arm">
              {joint_xml(side, ARM[2])}
              {inertial((0, 0, -0.10), M['upper_arm'], cylinder_z(M['upper_arm'], 0.035, UPPER_ARM))}
              <geom name="{side}_upper_arm_geom" type="capsule" size="0.035" fromto="0 0 -0.03 0 0 -0.17"/>
              <body name="{side}_forearm" pos="0 0 {f(-UPPER_ARM)}">
                {joint_xml(side, ARM[3])}
                {inertial((0, 0, -0.09), M['forearm'], cylinder_z(M['forearm'], 0.03, FOREARM))}
                <geom name="{side}_forearm_geom" type="capsule" size="0.03" fromto="0 0 0 0 0 -0.15"/>
                <body name="{side}_hand" pos="0 0 {f(-FOREARM)}">
                  {joint_xml(side, ARM[4])}
                  {inertial((0, 0, -PALM), M['hand'], box(M['hand'], 0.07, 0.03, 0.10))}
                  <geom name="{side}_hand_geom" type="box" size="0.035 0.015 0.05" pos="0 0 {f(-PALM)}"/>
                  <!-- palm frame: centre of the hand; axes = hand body axes (world axes at q = 0) -->
                  <site name="{side}_palm" class="strider_frame" pos="0 0 {f(-PALM)}"/>
                </body>
              </body>
            </body>
          </body>
        </body>"""


def body():
    trunk = f"""
    <!-- trunk: waist yaw, waist pitch, then the upper body with the arms and the neck -->
    <body name="waist" pos="0 0 {f(WAIST_Z)}">
      {joint_xml(None, TRUNK[0])}
      {inertial((0, 0, 0), M['waist'], cylinder_z(M['waist'], 0.06, 0.04))}
      <geom name="waist_geom" type="cylinder" size="0.06 0.03"/>
      <body name="upper_body">
        {joint_xml(None, TRUNK[1])}
        {inertial((0, 0, 0.16), M['upper_body'], box(M['upper_body'], 0.16, 0.26, 0.30))}
        <geom name="upper_body_geom" type="box" size="0.08 0.12 0.14" pos="0 0 0.17"/>{arm('left', 1)}{arm('right', -1)}
        <body name="head" pos="0 0 {f(NECK_Z)}">
          {joint_xml(None, TRUNK[2])}
          {inertial((0.01, 0, 0.08), M['head'], sphere(M['head'], 0.09))}
          <geom name="neck_geom" type="capsule" size="0.03" fromto="0 0 -0.02 0 0 0.02"/>
          <geom name="head_geom" type="sphere" size="0.09" pos="0.01 0 0.08"/>
        </body>
      </body>
    </body>"""
    pelvis = f"""
    {inertial((0, 0, -0.01), M['pelvis'], box(M['pelvis'], 0.14, 0.24, 0.12))}
    <geom name="pelvis_geom" type="box" size="0.07 0.12 0.05"/>"""
    head = ("<!-- Strider, wbtune's own humanoid: the contents of body \"pelvis\". Generated by\n"
            "     scripts/make-strider-model.py; edit that script, not this file. The including file opens\n"
            "     <body name=\"pelvis\" childclass=\"strider\" ...>, adds a free joint or not and includes this\n"
            "     file inside it. Body frames have world axes at q = 0 (x forward, y left, z up). -->\n")
    return head + "<mujoco>" + pelvis + leg("left", 1) + leg("right", -1) + trunk + "\n</mujoco>\n"


def actuators():
    rows = []
    # qpos order: left leg, right leg, waist yaw and pitch, left arm, right arm, neck
    order = [(s, j) for s in ("left", "right") for j in LEG] + [(None, j) for j in TRUNK[:2]] + \
            [(s, j) for s in ("left", "right") for j in ARM] + [(None, TRUNK[2])]
    for side, (name, _, _, limit, _) in order:
        full = f"{side}_{name}" if side else name
        rows.append(f'    <motor name="{full}" joint="{full}" class="strider" ctrlrange="{f(-limit)} {f(limit)}" '
                    f'forcerange="{f(-limit)} {f(limit)}"/>')
    return ("<!-- Strider's torque motors, one per joint, named like the joint (N.m). Generated by\n"
            "     scripts/make-strider-model.py. -->\n<mujoco>\n  <actuator>\n" + "\n".join(rows) +
            "\n  </actuator>\n</mujoco>\n")


if __name__ == "__main__":
    with open(os.path.join(MODELS, "strider_body.xml"), "w") as out:
        out.write(body())
    with open(os.path.join(MODELS, "strider_actuators.xml"), "w") as out:
        out.write(actuators())
    print("total mass", sum(M[k] for k in ("pelvis", "waist", "upper_body", "head")) +
          2 * sum(M[k] for k in ("hip", "thigh", "shin", "ankle", "foot")) +
          2 * sum(M[k] for k in ("shoulder", "shoulder_yoke", "upper_arm", "forearm", "hand")))
