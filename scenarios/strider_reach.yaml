# Strider, the project's own humanoid (models/README.md, "Strider"): not iCub, other joint and
# frame names, 5-joint legs, hexagonal feet. Driven by this file and its robot description
# alone, with no C++ change. Fixed base: the right palm reaches 20 cm forward and 10 cm up in
# 2.5 s, above the table (models/scene_strider_reach.xml), with nothing in the way: the nominal
# trial reaches the goal.
# omega = [x', z', t'] of a waypoint inserted at t' = 1.25 s.
name: strider_reach
description: Strider (fixed base) reaches forward and up with its right palm over a table.

robot:
  description: ../models/strider_fixed.robot.yaml   # model, frames, keyframe home
  scene: ../models/scene_strider_reach.xml

control:
  period: 0.01

tasks:
  - name: right_palm
    type: position
    frame: right_palm
    axes: xyz
    kp: 20
    weight: 1.0
    trajectory:
      frame: start
      waypoints: [[0, 0, 0], [0.20, 0.0, 0.10]]
      times: [0.0, 2.5]
  - name: posture
    type: posture
    kp: 5
    weight: 1.0e-4
  - name: waist
    type: joint_posture
    joints: [waist_yaw, waist_pitch]
    reference: [0, 0]
    kp: 30
    weight: 0.01

optimisation:
  task: right_palm
  insert_waypoints: [1.25]
  variables:
    - {waypoint: 1, coordinates: [x, z], time: true}
  bounds:
    rule: min_max
    time_margin_start: 0.25
    time_margin_end: 0.1
  grid: {position: 0.03, time_steps: 20}
  optimizer: bo
  preset: default
  max_trials: 20
  seed: 1

termination:
  goal_tolerance: 0.03
  time_limit: 6.0

report:
  snapshot_times: [0.0, 1.0, 2.5]
