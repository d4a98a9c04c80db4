# The demo's script (scripts/demo.py): what a user would type in a terminal, and when (seconds after the graph
# is up). Each command is a literal `ros2` command line, carried out with rclpy exactly as the CLI would.
# The CPG node and these commands are the same whichever bridge (sim or aibo) sits behind it.
# A `-r 10 -t N` line streams N Twists at 10 Hz (cmd_vel stops the robot 0.5 s after a stream ends); the next
# line on the same topic replaces a stream still running, as a new command in that terminal would.
settle_s: 3.0          # metrics of a segment skip its first seconds (transition and settling)
steps:
  - at_s: 0
    command: 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: walk}"'
  - at_s: 12
    command: 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: trot}"'
  - at_s: 24
    command: 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: pace}"'
  - at_s: 33
    command: 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: bound}"'
  - at_s: 41
    command: 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: walk}"'
  - at_s: 47
    command: 'ros2 topic pub --once /cpg/frequency std_msgs/msg/Float64 "{data: 1.5}"'
  - at_s: 52
    command: 'ros2 topic pub --once /cpg/amplitude std_msgs/msg/Float64 "{data: 0.7}"'
  - at_s: 57
    command: 'ros2 service call /cpg/stop std_srvs/srv/Trigger'
  # Steering with cmd_vel (a 10 Hz stream, like teleop_twist_keyboard): forward, turn left, turn right. Every
  # command is one the walk can do (its speed map for the default mapping sim_feet: 0.05-0.28 m/s), so the
  # commanded path is the one to follow; a faster linear.x would saturate at 0.28 m/s.
  - at_s: 60
    command: 'ros2 topic pub -r 10 -t 80 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}}"'
  - at_s: 68
    command: 'ros2 topic pub -r 10 -t 60 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}, angular: {z: 0.3}}"'
  - at_s: 74
    command: 'ros2 topic pub -r 10 -t 60 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}, angular: {z: -0.3}}"'
  # a square with rounded corners: 4 x (0.6 m forward, 90 deg left on an arc of 0.5 m radius)
  - at_s: 80
    command: 'ros2 topic pub -r 10 -t 40 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}}"'
  - at_s: 84
    command: 'ros2 topic pub -r 10 -t 52 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}, angular: {z: 0.3}}"'
  - at_s: 89.2
    command: 'ros2 topic pub -r 10 -t 40 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}}"'
  - at_s: 93.2
    command: 'ros2 topic pub -r 10 -t 52 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}, angular: {z: 0.3}}"'
  - at_s: 98.4
    command: 'ros2 topic pub -r 10 -t 40 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}}"'
  - at_s: 102.4
    command: 'ros2 topic pub -r 10 -t 52 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}, angular: {z: 0.3}}"'
  - at_s: 107.6
    command: 'ros2 topic pub -r 10 -t 40 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}}"'
  - at_s: 111.6
    command: 'ros2 topic pub -r 10 -t 52 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.15}, angular: {z: 0.3}}"'
  - at_s: 116.8
    command: 'ros2 topic pub --once /cmd_vel geometry_msgs/msg/Twist "{}"'
  # gait auto: the commanded speed picks the gait (config/steering.yaml auto_gait): 0.35 m/s is beyond the
  # walk's 0.28, so cpg_node switches to trot; back at 0.10 m/s it walks again
  - at_s: 120
    command: 'ros2 topic pub --once /cpg/gait std_msgs/msg/String "{data: auto}"'
  - at_s: 121
    command: 'ros2 topic pub -r 10 -t 100 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.35}}"'
  - at_s: 131
    command: 'ros2 topic pub -r 10 -t 80 /cmd_vel geometry_msgs/msg/Twist "{linear: {x: 0.10}}"'
  - at_s: 139
    command: 'ros2 topic pub --once /cmd_vel geometry_msgs/msg/Twist "{}"'
    hold_s: 3
