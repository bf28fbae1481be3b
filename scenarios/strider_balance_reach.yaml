# Balance and reach on Strider (models/README.md, "Strider"), driven by this file and its robot
# description alone: the floating-base robot stands on its hexagonal soles (the description's
# contact polygons), keeps its CoM over them and reaches 15 cm forward and 15 cm to its left
# with the right palm above the table (models/scene_strider_balance.xml). Its legs have 5
# joints, so the controller's reduced formulation cannot eliminate them (it needs 6 per sole):
# each step solves the general QP. The nominal trial reaches the goal, standing.
name: strider_balance_reach
description: Strider (floating base) balances on its own feet while reaching over a table with its right palm.

robot:
  description: ../models/strider_floating.robot.yaml   # contacts: soles by default (floating, both soles)
  scene: ../models/scene_strider_balance.xml
  friction: 1.0

control:
  period: 0.01

tasks:
  - name: right_palm
    type: position
    frame: right_palm
    axes: xyz
    kp: 50
    weight: 0.05
    trajectory:
      frame: start
      waypoints: [[0, 0, 0], [0.08, 0.08, 0.05], [0.15, 0.15, 0.05]]
      max_velocity: 0.05
  - name: com
    type: com
    axes: xy
    kp: 50
    weight: 1.0
  - name: upper_body
    type: position
    frame: upper_body
    axes: xy
    kp: 1
    kd: 2
    weight: 0.001
  - name: posture
    type: posture
    kp: 5
    weight: 1.0e-3

optimisation:
  task: right_palm
  variables:
    - {waypoint: 1, coordinates: [x, y, z], time: true}
  bounds:
    rule: box
    half_widths: [0.05, 0.05, 0.02, 1.0]
  grid: {position: 0.03, time_steps: 20}
  optimizer: bo
  preset: default
  max_trials: 20
  seed: 1

cost:
  goal_error: closest_so_far

termination:
  goal_tolerance: 0.03
  time_limit: 10.0
  fall_height: 0.45
  fall_tilt: 0.5

report:
  snapshot_times: [0.0, 2.0, 4.0]
