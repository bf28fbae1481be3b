# Moving a heavy weight (paper Sec. IV-B). The floating-base robot stands on its own feet
# (not fixed to the floor) and carries the paper's 1 kg cube, welded to its right hand, to a
# target over the table, while a CoM task keeps its balance. The cube is twice the arm's
# rated payload (about 0.5 kg, see the paper); the controller is told a payload at the cube's
# centre but assumes that rated 0.5 kg, so half of the weight is unmodelled: the hand sags
# below its reference (the hand task's PD needs an error to carry it), the wrist motors
# (0.45 / 0.65 N m) are near their limits and the robot leans to keep the cube level; the
# nominal trial ends about 7.6 cm short of the goal at 15 s, standing.
# With none of the cube modelled the sag is about 11 cm and no middle waypoint within the
# bounds reaches the goal; with all of it modelled the controller asks the wrist for more
# torque than it has, the cube tips the hand and the robot leans past the fall threshold;
# a 0.5 kg cube is reached nominally (tests/scenario/test_heavy_weight_scenario.cpp).
# Waypoints are in world axes: x forward (towards the table), y to the robot's left. The
# right hand starts at y = -0.12 m; +0.25 m in y ends at y = +0.13 m, over the table (which
# spans y = +-0.32 m) in front of the body, where -0.25 m would end beyond the table's edge
# at the limit of the arm's reach.
# omega = [x, y, z, t] of the middle waypoint, bounded by omega +- [0.05, 0.05, 0.02, 1.0].
name: heavy_weight
description: Floating-base iCub carrying a 1 kg cube, which its controller takes for 0.5 kg, to a target above the table while balancing.

robot:
  description: ../models/icub_floating.robot.yaml   # model, frames, sole polygons, keyframe stand
  scene: ../models/scene_heavy_weight.xml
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
  # Reproduction of the authors' setting, read by the paper preset only (the default preset
  # chooses its own length scales, initial design and acquisition and does not use it).
  # The authors scaled their data-driven length scales by a per-scenario factor. Measured on
  # this scenario with the paper preset and the closest-approach cost below (first successful
  # trial / trials until 99 %): factor 1 -> 10 / no stop in 30; 2 -> 9 / no stop in 30;
  # 4 -> 9 / 16; 8 -> 2 / 8; 16 -> 3 / 5. With the paper's instantaneous goal error the cost is
  # nearly flat outside the small successful region and only 8 found it before trial 15.
  bo:
    data_driven: {factor: 8}

disturbances:
  - type: payload                      # the cube of scene_heavy_weight.xml
    body: payload
    mass: 1.0
    known_to_controller: true
    modelled_mass: 0.5                 # the arm's rated payload: the controller's estimate
    frame: r_hand                      # the cube's centre: 4 cm along the palm normal of
    offset: [-0.057654, -0.045557, 0.013694]   # site r_hand, in the r_hand body frame

# The instance: the cube's mass and where it goes (the weight family draws them: the mass, and
# the target within 3 cm per axis; docs/experience.md).
context:
  - {name: payload_mass_kg, field: "disturbances[payload].mass", range: [0.6, 1.7]}
  - {name: target_x_m, field: "tasks[right_hand].trajectory.waypoints[-1][0]", range: [0.11, 0.19]}
  - {name: target_y_m, field: "tasks[right_hand].trajectory.waypoints[-1][1]", range: [0.21, 0.29]}
  - {name: target_z_m, field: "tasks[right_hand].trajectory.waypoints[-1][2]", range: [-0.04, 0.04]}

# The goal term scores the closest approach so far, not the paper's instantaneous goal error.
# A failed trial runs to 15 s, far past the last waypoint (6.3 s), where the paper's weight
# (t / 6.3)^10 reaches about 5800: its goal term is then set by the final sag, the same
# 7.6 cm for every omega. Measured over a 3^4 grid of omega (5 points succeed, all at t = 2 s):
# the 74 failed trials that ran to 15 s cost 354-378 (goal terms 294-296.5, energy 57-82), and
# the nearer a trial came to the goal the MORE it cost (Spearman rank correlation -0.43 between
# closest approach and cost): the faster movements that come near use more torque. Their
# closest approaches span 3.4-7.4 cm. With the running minimum, the failed trials of the two
# presets' shipped runs cost 0.58-1.11 times the nominal one, lowest near the successful corner.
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
