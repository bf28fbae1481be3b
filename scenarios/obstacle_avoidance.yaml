# Obstacle avoidance (paper Sec. IV-A). The fixed-base robot raises its right hand 25 cm
# straight up in 2.5 s; at t = 1.0 s a 1 cm plate appears above the hand's path, 12 cm above
# the start. The robot knows nothing of the plate: it only sees the cost of its executions.
# omega = [z', t'], the value and time of an optimisation waypoint inserted at t' = 1.25 s.
name: obstacle_avoidance
description: Right hand raised 25 cm past a plate that appears above it at t = 1.0 s (fixed base).

robot:
  description: ../models/icub_fixed.robot.yaml   # what the controller knows (model, frames, keyframe home)
  scene: ../models/scene_obstacle.xml    # what is simulated (robot + plate)

control:
  period: 0.01                           # 100 Hz, the paper's rate (physics at 1 ms)

tasks:
  - name: right_hand
    type: position
    frame: r_hand
    offset: [0.05, 0.0, 0.0]             # the point 5 cm ahead of the hand frame
    axes: xyz
    kp: 20
    weight: [1.0, 1.0, 1.0]
    weight_modulation: {axis: z, min: 0.01}   # the authors' variance-modulated z weight
    trajectory:
      frame: start                       # waypoints relative to the point at t = 0
      waypoints: [[0, 0, 0], [0, 0, 0.25]]
      times: [0.0, 2.5]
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
  insert_waypoints: [1.25]               # eq. 16: t' = the middle of the movement
  variables:
    - {waypoint: 1, coordinates: [z], time: true}
  bounds:                                # eq. 17; the authors' code kept t' in [0.25, 2.4] s
    rule: min_max
    time_margin_start: 0.25
    time_margin_end: 0.1
  grid: {position: 0.03, time_steps: 20} # 3 cm and t_n / 20
  optimizer: bo
  preset: paper
  max_trials: 30
  seed: 1
  # Reproduction of the authors' setting, read by the paper preset only (the default preset
  # chooses its own length scales, initial design and acquisition and does not use it).
  # The authors scaled their data-driven length scales by a per-scenario factor. Measured on
  # this scenario with the paper preset: factor 1 does not reach 99 % confidence in 30 trials,
  # 2 stops after 15 trials, 4 after 6, 8 after 5.
  bo:
    data_driven: {factor: 4}

disturbances:
  - type: obstacle
    body: obstacle
    time: 1.0
    relative_to_task: right_hand
    offset: [0.0, 0.0, 0.12]             # plate centre 12 cm above the hand's start

# The plate's instance (the obstacle and obstacle_early families of `wbtune bench
# sample-efficiency` draw these): runs on other instances share what they learned through an
# experience store (docs/experience.md).
context:
  - {name: plate_height_m, field: "disturbances[obstacle].offset[2]", range: [0.06, 0.18]}
  - {name: plate_time_s, field: "disturbances[obstacle].time", range: [0.4, 1.4]}

termination:
  goal_tolerance: 0.03
  time_limit: 10.0

report:
  snapshot_times: [0.5, 1.0, 1.5, 2.5]
  camera: {lookat: [0.15, -0.1, 0.62], distance: 1.6, azimuth: 215, elevation: -12}
  surrogate_dims: [1, 0]                 # t' across, z' up, as the paper's Fig. 3
