# The reference sim scene of the OpenVR paper: two 4 cm blocks, two translucent target
# blocks, the second target stacked on the first. Field reference: docs/recipes.md.
name: stack_blocks
task: "Stack the red block on the first target, then the blue block on top of the red block."
robot:
  backend: sim_panda
  robot_type: panda
  max_joint_velocity: 2.0
  gripper_max_width: 0.08
workspace:
  # The reference app's box in Franka base coordinates, with the floor at the table top
  # (our end-effector polytope reaches the fingertips, so the floor is the table itself).
  box: {min: [0.35, -0.25, 0.0], max: [0.85, 0.25, 0.92]}
safety:
  mode: reject
  max_linear_speed: 1.0
  max_angular_speed_deg: 180
  max_gripper_speed: 0.2
  jump_threshold: 0.15
  link_timeout: 0.25
table_height: 0.0
objects:
  - key: block_1
    name: red block
    type: block
    size: [0.04, 0.04, 0.04]
    color: [0.85, 0.1, 0.1, 1.0]
    mass: 0.05
    friction: 1.0
    apriltag_id: 0
    pose: {position: [0.50, 0.12, 0.02]}
    randomize: {position: [0.04, 0.03, 0.0], yaw_deg: 30}
  - key: block_2
    name: blue block
    type: block
    size: [0.04, 0.04, 0.04]
    color: [0.1, 0.2, 0.85, 1.0]
    mass: 0.05
    friction: 1.0
    apriltag_id: 1
    pose: {position: [0.50, -0.12, 0.02]}
    randomize: {position: [0.04, 0.03, 0.0], yaw_deg: 30}
targets:
  - key: target_1
    name: first target
    size: [0.04, 0.04, 0.04]
    color: [0.85, 0.1, 0.1, 0.3]
    pose: {position: [0.68, 0.0, 0.02]}
    randomize: {position: [0.03, 0.05, 0.0]}
  - key: target_2
    name: second target
    size: [0.04, 0.04, 0.04]
    color: [0.1, 0.2, 0.85, 0.3]
    relative_to: target_1
    pose: {position: [0.0, 0.0, 0.04]}
success:
  - {type: near, object: block_1, target: target_1, tolerance: 0.05}
  - {type: near, object: block_2, target: target_2, tolerance: 0.05}
  - {type: on_top, object: block_2, base: block_1, tolerance: 0.02}
cameras:
  - name: front
    kind: sim
    width: 320
    height: 240
    fov_deg: 60
    fps: 6  # rendered in its own process: ~50 ms a frame on one core
    position: [1.25, 0.0, 0.55]
    look_at: [0.6, 0.0, 0.05]
  # For the tag tracker (`--objects vision`, the default with this camera): the blocks' 3 cm
  # tags are ~18 px wide here (`front` sees them ~4 px wide: too small to decode). Not
  # recorded: a 640x480 TinyRenderer frame costs ~160 ms, in the detector's own process.
  - name: tags
    kind: sim
    width: 640
    height: 480
    fov_deg: 60
    fps: 10
    position: [0.85, 0.0, 0.45]
    look_at: [0.55, 0.0, 0.0]
    record: false
rates:
  headset_hz: 90
  control_hz: 90
  record_fps: 30
  physics_hz: 240
  scene_tick_hz: 30
episode:
  time_limit_s: 40
  reset_time_s: 0.5
