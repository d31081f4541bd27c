# Pick one block and place it on a target square. Field reference: docs/recipes.md.
name: pick_place
task: "Pick up the green block and place it on the target."
robot:
  backend: sim_panda
  robot_type: panda
workspace:
  box: {min: [0.35, -0.25, 0.0], max: [0.85, 0.25, 0.92]}
safety:
  mode: reject
table_height: 0.0
objects:
  - key: block
    name: green block
    size: [0.04, 0.04, 0.04]
    color: [0.1, 0.7, 0.2, 1.0]
    mass: 0.05
    friction: 1.0
    apriltag_id: 0
    pose: {position: [0.50, 0.10, 0.02]}
    randomize: {position: [0.05, 0.05, 0.0], yaw_deg: 40}
targets:
  - key: target
    name: target square
    size: [0.06, 0.06, 0.002]
    color: [0.1, 0.7, 0.2, 0.3]
    pose: {position: [0.65, -0.10, 0.001]}
    randomize: {position: [0.04, 0.05, 0.0]}
success:
  - {type: near, object: block, target: target, tolerance: 0.04}
cameras: []
rates:
  headset_hz: 90
  control_hz: 90
  record_fps: 30
episode:
  time_limit_s: 30
  reset_time_s: 0.5
