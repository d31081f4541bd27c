# Hardware template: a real Franka Panda driven through FrankaPy. Copy it, then set the
# objects and targets of your task (cameras: see below). Set-up and every key: docs/hardware.md;
# the other fields are those of any recipe (docs/recipes.md).
name: franka_template
task: "Hardware template task: pick up the block and place it on the target square."
robot:
  backend: frankapy
  robot_type: panda
  # The world frame is the Franka base (FrankaPy's "world"); the table top is z = 0.
  base_pose: {position: [0.0, 0.0, 0.0], orientation: [0.0, 0.0, 0.0, 1.0]}
  home_joints: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
  gripper_max_width: 0.08
  hand: parallel            # five_finger: an Inspire RH56 on a serial line (hand_* keys)
  settings:
    ros_topic: franka_ros_interface/sensor   # FrankaConstants.DEFAULT_SENSOR_PUBLISHER_TOPIC
    ros_node_name: democollect_station
    robot_num: 1
    pose_duration_s: 1000.0   # one dynamic pose skill lives this long, then is restarted
    buffer_time_s: 10.0
    skill_check_s: 1.0
    ignore_virtual_walls: false
    gripper_speed: 0.15       # m/s
    gripper_force: 60.0       # N, when gripper_grasp is true
    gripper_grasp: false
    gripper_deadband: 0.001   # m
    tool_offset_z: 0.0        # our EE = FrankaPy's tool frame (the fingertip centre)
    home_on_start: true       # moves the arm to home_joints when the station starts
    home_duration_s: 5.0
workspace:
  # Inside FrankaPy's own virtual walls (x -0.41..0.75, y -0.46..0.46, z -0.05..1.0).
  box: {min: [0.30, -0.30, 0.0], max: [0.72, 0.30, 0.60]}
safety:
  mode: reject
  max_linear_speed: 0.5
  max_angular_speed_deg: 90
  max_gripper_speed: 0.15
  jump_threshold: 0.10
  link_timeout: 0.25
table_height: 0.0
objects:
  - key: block
    name: block
    size: [0.04, 0.04, 0.04]
    color: [0.1, 0.7, 0.2, 1.0]
    apriltag_id: 0            # tag36h11 id stuck on the block
    pose: {position: [0.50, 0.10, 0.02]}
targets:
  - key: target
    name: target square
    size: [0.06, 0.06, 0.002]
    color: [0.1, 0.7, 0.2, 0.3]
    pose: {position: [0.55, -0.15, 0.001]}
success:
  - {type: near, object: block, target: target, tolerance: 0.04}
# A static and a wrist RealSense, as on the reference rig (pyrealsense2 needed; docs/vision.md):
# their frames are recorded and the tag tracker runs on both (`--objects vision`, the default
# then): the static one because it reads the objects' tags (>= 12 px wide at their poses), the
# wrist one because of `detect: true`; their detections are fused. Place the static one with
# `democollect calibrate` (position / look_at in the Franka base frame); the wrist one's
# position / look_at are in the end-effector frame (FrankaPy's tool frame: z out of the hand,
# fingers opening along y). With two RealSenses set each one's serial (`rs-enumerate-devices`).
# A USB webcam: `kind: opencv` with `device: 0` (and its calibrated `camera_matrix`, `dist_coeffs`).
cameras:
  - name: static
    kind: realsense
    serial_number: null       # null: the only RealSense plugged in
    width: 640
    height: 480
    fov_deg: 42               # the D435 colour stream's; detection uses the device's own intrinsics
    fps: 30
    position: [1.0, 0.0, 0.6]
    look_at: [0.5, 0.0, 0.0]
  - name: wrist
    kind: realsense
    serial_number: null
    mount: ee                 # rides on the hand: its pose follows the end effector every frame
    detect: true
    width: 640
    height: 480
    fov_deg: 58               # a D405's colour stream
    fps: 30
    position: [0.07, 0.0, -0.11]   # beside the hand, behind the fingertips
    look_at: [-0.10, 0.0, 0.15]    # past the fingertips, tilted ~33 deg: tags seen head-on are ambiguous
    up: [1.0, 0.0, 0.0]
rates:
  headset_hz: 90
  control_hz: 60
  record_fps: 30
  scene_tick_hz: 30
episode:
  time_limit_s: 60
  reset_time_s: 2.0
