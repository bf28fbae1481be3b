# Obstacle avoidance on Strider (models/README.md, "Strider"), the paper's Sec. IV-A problem on
# a humanoid that is not iCub, driven by this file and its robot description alone. The
# fixed-base robot raises its right palm 25 cm in 2.5 s; at t = 1.2 s a 1 cm plate appears above
# the palm's path, 10 cm above the start (models/scene_strider_obstacle.xml). The controller
# knows nothing of the plate: the nominal trial ends under it, 11.1 cm from the goal.
# omega = [z', t'] of a waypoint inserted at t' = 1.25 s, as in the paper's obstacle problem.
# Measured (build/wbtune optimize, 2026-12-18): default preset, first success at trial 3
# (confidence stop after 7 trials); paper preset, first success at trial 1. With the plate at
# t = 1.0 s, or a third variable x', the successes came only after 20 trials or more.
name: strider_obstacle
description: Strider (fixed base) raises its right palm 25 cm past a plate that appears above it at t = 1.2 s.

robot:
  description: ../models/strider_fixed.robot.yaml
  scene: ../models/scene_strider_obstacle.xml

control:
  period: 0.01

tasks:
  - name: right_palm
    type: position
    frame: right_palm
    axes: xyz
    kp: 20
    weight: [1.0, 1.0, 1.0]
    weight_modulation: {axis: z, min: 0.01}
    trajectory:
      frame: start
      waypoints: [[0, 0, 0], [0, 0, 0.25]]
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
    - {waypoint: 1, coordinates: [z], time: true}
  bounds:
    rule: box
    half_widths: [0.15, 1.0]
  grid: {position: 0.03, time_steps: 20}
  optimizer: bo
  preset: default
  max_trials: 30
  seed: 1

disturbances:
  - type: obstacle
    body: obstacle
    time: 1.2
    relative_to_task: right_palm
    offset: [0.0, 0.0, 0.10]

termination:
  goal_tolerance: 0.03
  time_limit: 10.0

report:
  snapshot_times: [0.5, 1.0, 1.5, 2.5]
