"""The ROS bridge: a translator node (text topic + REST -> /voice_cmd), an executor node
(/voice_cmd -> cmd_vel from odometry, the simulator's control code) and a simulated base
(our pymunk robot behind cmd_vel/odom). ROS 1 (rospy) and ROS 2 (rclpy) sit behind one small
adapter (adapter.py); importing this package imports neither."""
