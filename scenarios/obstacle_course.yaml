# Obstacle course: twelve variables, beyond the paper's grid. The fixed-base robot raises its
# right hand 30 cm straight up in 3 s through two plates it knows nothing of, both in place
# from the start: a low one 8 cm above the hand's start that covers the hand's path and the
# inner side (its outer edge 8 cm out, towards the robot's right), and a high one 24 cm above
# the start that covers the outer side (its inner edge 4 cm out). The hand must weave: out
# and under the low plate's edge, up between the plates, back in, and up past the high
# plate's inner edge. One waypoint cannot bend the path both ways, so three are inserted, at
# 0.75, 1.5 and 2.25 s, and each of them is optimised in x, y, z and time:
# omega = [x', y', z', t', x'2, y'2, z'2, t'2, x'3, y'3, z'3, t'3], 12 variables, bounded by
# the nominal values +- [0.05, 0.2, 0.12, 0.3] m, m, m, s per waypoint (the time half width
# keeps the three times in order). The paper preset's grid (3 cm, t_n / 20) would have
# 1.6e10 points, so it refuses this scenario; the default preset searches continuously.
# Measured: the nominal trial stops 25 cm short under the low plate; the hand-drawn weave
# [0, -0.15, 0.03, 0.75,  0, -0.15, 0.17, 1.5,  0, 0.05, 0.17, 2.25] reaches the goal at 5.8 s.
# The default preset first succeeds at trial 6 and stops after trial 12, when the acquisition's
# optimum for trial 13 repeats trial 10 at the scenario's resolution (2026-12-24).
name: obstacle_course
description: Right hand raised 30 cm through two staggered plates, weaving out, up, in and up (fixed base, 12 variables).

robot:
  description: ../models/icub_fixed.robot.yaml   # what the controller knows (model, frames, keyframe home)
  scene: ../models/scene_obstacle_course.xml    # what is simulated (robot + two plates)

control:
  period: 0.01

tasks:
  - name: right_hand
    type: position
    frame: r_hand
    offset: [0.05, 0.0, 0.0]             # the point 5 cm ahead of the hand frame
    axes: xyz
    kp: 20
    weight: [1.0, 1.0, 1.0]
    trajectory:
      frame: start                       # waypoints relative to the point at t = 0 (x forward, y left, z up)
      waypoints: [[0, 0, 0], [0, 0, 0.30]]
      times: [0.0, 3.0]
  - name: posture
    type: posture
    kp: 5
    weight: 1.0e-4
  - name: torso
    type: joint_posture
    joints: [torso_pitch, torso_roll, torso_yaw]
    reference: [0, 0, 0]
    kp: 30
    weight: 0.01

optimisation:
  task: right_hand
  insert_waypoints: [0.75, 1.5, 2.25]
  variables:
    - {waypoint: 1, coordinates: [x, y, z], time: true}
    - {waypoint: 2, coordinates: [x, y, z], time: true}
    - {waypoint: 3, coordinates: [x, y, z], time: true}
  bounds:
    rule: box
    half_widths: [0.05, 0.2, 0.12, 0.3, 0.05, 0.2, 0.12, 0.3, 0.05, 0.2, 0.12, 0.3]
  optimizer: bo
  max_trials: 30
  seed: 1

disturbances:
  - type: obstacle                       # the low plate: covers y from -0.08 to +0.30 m
    body: plate_low
    time: 0.0
    relative_to_task: right_hand
    offset: [0.0, 0.11, 0.08]
  - type: obstacle                       # the high plate: covers y from -0.40 to -0.04 m
    body: plate_high
    time: 0.0
    relative_to_task: right_hand
    offset: [0.0, -0.22, 0.24]

# The plates' heights above the hand's start (the course family draws them; docs/experience.md).
context:
  - {name: low_plate_height_m, field: "disturbances[0].offset[2]", range: [0.05, 0.11]}
  - {name: high_plate_height_m, field: "disturbances[1].offset[2]", range: [0.20, 0.28]}

termination:
  goal_tolerance: 0.03
  time_limit: 10.0

report:
  snapshot_times: [0.75, 1.5, 2.25, 3.0]
  camera: {lookat: [0.15, -0.15, 0.8], distance: 1.3, azimuth: 180, elevation: -8}
  surrogate_dims: [5, 9]                 # y'2 across, y'3 up: out, then back in
