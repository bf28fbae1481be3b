# A push during a reach (issue 14). From t = 1.5 s someone presses down on the right forearm with
# 4 N (a push for the rest of the trial, world axes). The controller does not know it: the hand
# sags below its reference and the nominal trial ends 3.8 cm from the goal at 15 s (tolerance
# 3 cm), standing. Measured: default preset (what this file gets: it names no optimiser
# settings), first success at trial 6, stop after 9 trials (the acquisition's optimum
# repeating a trial; safe exploration on, 0 falls; 2026-12-25); paper preset with its own length
# scales (the authors' per-scenario factor belongs to their two scenarios only), first
# success at trial 2, no confidence stop within 15 (with the heavy weight's factor 8: trial 2,
# stop after 9).
# A horizontal push of the same size against the movement ([0, -4, 0] N) misses by 4.1 cm and
# is fixed by the paper preset at trial 6, while the default preset stops on a plateau after 9
# trials without a success; a 25 N shove of the chest for 0.2 s at t = 2 s is survived by every
# omega tried and 30 N topples every one (no waypoint of the hand saves a fall), so neither is
# shipped.
# Shared with heavy_weight.yaml: the floating-base robot stands on its own feet and reaches with
# its right hand to a target above the table (+0.15 m forward, +0.25 m left, 6.3 s), balancing
# with a CoM task; omega = [x, y, z, t] of the middle waypoint within +-[0.05, 0.05, 0.02, 1.0].
# Without the disturbance the nominal trial reaches the goal (models/scene_reach.xml: the table,
# nothing in the hand). Measured with build/wbtune optimize FILE --preset P --max-trials 15
# (wbtune 2026-12-18, this 2-core machine).
name: push_reach
description: Floating-base iCub reaching above the table while someone presses down on its right forearm with 4 N.

robot:
  description: ../models/icub_floating.robot.yaml   # model, frames, sole polygons, keyframe stand
  scene: ../models/scene_reach.xml
  friction: 1.0

control:
  period: 0.01

tasks:
  - name: right_hand
    type: position
    frame: r_hand
    axes: xyz
    kp: 70
    weight: 0.05
    trajectory:                          # relative to the hand at t = 0 (x forward, y left, z up)
      frame: start
      waypoints: [[0, 0, 0], [0.10, 0.10, 0.05], [0.15, 0.25, 0.0]]
      max_velocity: 0.05                 # the authors' value: gives t = 0, 3.0, 6.3 s
  - name: hand_orientation
    type: orientation
    frame: r_hand
    axes: xyz
    kp: 80
    weight: 0.05
  - name: com
    type: com
    axes: xy
    kp: 50
    weight: 1.0
  - name: torso
    type: position
    frame: torso
    axes: xy
    kp: 1
    kd: 2
    weight: 0.001
  - name: posture
    type: posture
    kp: 5
    weight: 1.0e-4
    joint_weights:
      r_ankle_pitch: 1.0
      l_ankle_pitch: 1.0
      r_hip_roll: 0.1
      l_hip_roll: 0.1
      r_hip_yaw: 0.1
      l_hip_yaw: 0.1
      torso_pitch: 0.1

optimisation:
  task: right_hand
  variables:
    - {waypoint: 1, coordinates: [x, y, z], time: true}
  bounds:
    rule: box
    half_widths: [0.05, 0.05, 0.02, 1.0]
  grid: {position: 0.03, time_steps: 20}
  optimizer: bo
  max_trials: 30
  seed: 1

disturbances:
  - type: push
    body: r_forearm
    force: [0, 0, -4]                   # N, world axes
    time: 1.5                           # s of trial time
    duration: 13.5                      # to the end of the trial

# The push's size (its force's length; setting it keeps the direction) and start (the push
# family draws them and stretches the push to the trial's end; docs/experience.md).
context:
  - {name: push_force_n, field: "disturbances[push].force", range: [3.0, 5.5]}
  - {name: push_time_s, field: "disturbances[push].time", range: [0.5, 2.5]}

# Closest approach so far, as in heavy_weight.yaml (a failed trial runs on far past the last waypoint).
cost:
  goal_error: closest_so_far

termination:
  goal_tolerance: 0.03
  time_limit: 15.0
  fall_height: 0.45
  fall_tilt: 0.5

report:
  snapshot_times: [0.0, 1.5, 3.0, 6.3]
  camera: {lookat: [0.2, 0.0, 0.55], distance: 1.8, azimuth: 210, elevation: -15}
  surrogate_dims: [3, 0]
