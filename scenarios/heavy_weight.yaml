# Moving a heavy weight (paper Sec. IV-B). The floating-base robot stands on its own feet
# (not fixed to the floor) and carries a cube welded to its right hand to a target over the
# table, while a CoM task keeps its balance. The controller's model does not contain the cube:
# its unmodelled weight makes the hand sag below its reference (the hand task's PD needs an
# error to carry it), and the nominal trial ends about 7.6 cm short of the goal, standing.
# The paper's cube weighs 1 kg; our wrist pronosupination motor gives 0.45 N m, the 1 kg cube
# needs about 0.6 N m, so at 1 kg the wrist gives way, the orientation task pulls the whole
# body and the nominal trial falls within 1.3 s (also when the controller is told the payload,
# known_to_controller in scenarios/README.md, unless the orientation weight drops to 1e-3).
# 0.5 kg needs about 0.3 N m: within the arm's capacity, the hand sags and the robot stands.
# Waypoints are in world axes: x forward (towards the table), y to the robot's left. The
# right hand starts at y = -0.12 m; +0.25 m in y ends at y = +0.13 m, over the table (which
# spans y = +-0.32 m) in front of the body, where -0.25 m would end beyond the table's edge
# at the limit of the arm's reach.
# omega = [x, y, z, t] of the middle waypoint, bounded by omega +- [0.05, 0.05, 0.02, 1.0].
name: heavy_weight
description: Floating-base iCub carrying a 0.5 kg cube, unknown to its controller, to a target above the table while balancing.

robot:
  model: ../models/icub_floating.xml
  scene: ../models/scene_heavy_weight.xml
  keyframe: stand
  contacts: soles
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
  preset: paper
  max_trials: 30
  seed: 1
  bo:
    data_driven: {factor: 4}

disturbances:
  - type: payload                      # the cube of scene_heavy_weight.xml (1 kg in the file)
    body: payload
    mass: 0.5

termination:
  goal_tolerance: 0.03
  time_limit: 15.0
  fall_height: 0.45
  fall_tilt: 0.5

report:
  snapshot_times: [0.0, 3.0, 6.3, 9.0]
  camera: {lookat: [0.2, 0.0, 0.55], distance: 1.8, azimuth: 210, elevation: -15}
  surrogate_dims: [3, 0]
