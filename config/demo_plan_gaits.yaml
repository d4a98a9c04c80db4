# The demo's script for another robot profile (scripts/demo.py --profile a1): demo_plan.yaml's gait part
# (no cmd_vel: steering needs a speed map measured for the mapping, and none is for the A1/Mini Cheetah).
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
    hold_s: 3
