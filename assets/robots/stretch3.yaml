# Hello Robot Stretch 3: the default robot of cando-sim.
#
# Each limit names its source. The lift travel and arm extension are the joint ranges
# Hello Robot ships in stretch_body's robot parameters (range_m of "lift" and "arm");
# the payload, gripper aperture and base footprint are the published product figures
# of Stretch 3. Where a figure is a reading of ours (how high the hand is at the top of
# the lift's travel), the comment says so.
format: cando-robot/1
name: stretch3
title: Hello Robot Stretch 3
description: >-
  A real mobile manipulator's limits: a 2 kg payload, a 13 cm gripper aperture, and a
  hand that travels from the floor to 1.1 m. The simulated mechanism keeps cando-sim's
  own kinematics (a holonomic base, a mast and a telescoping arm); these limits bound it.
sources:
  - "Hello Robot, Stretch 3 product specification, https://hello-robot.com/stretch-3-product (payload 2 kg, gripper aperture, base footprint 34 x 33 cm)"
  - "Hello Robot, Stretch 3 Hardware Guide, https://docs.hello-robot.com/0.3/hardware/hardware_guide_stretch_3/"
  - "Hello Robot, stretch_body robot parameters, https://github.com/hello-robot/stretch_body (lift range_m [0.0, 1.10], arm range_m [0.0, 0.52])"
  - "C. C. Kemp et al., The Design of Stretch, ICRA 2022 (lift 1.1 m vertical, arm 0.5 m horizontal, 34 x 34 cm footprint)"
# Most the hand lifts, kilograms: heavier things fail as too_heavy.
payload_kg: 2.0
# Widest opening between the finger pads, metres: wider things fail as too_wide.
gripper_aperture_m: 0.13
# Height range of the hand's grip centre above the floor, metres: the lift's 1.10 m of
# travel, from the floor (Stretch picks things off the floor) to 1.10 m.
hand_height_m: [0.0, 1.10]
# Squeeze of the gripper, newtons (ours: enough to hold the payload with the pads' friction).
grip_force_n: 20.0
# Base footprint (depth, width), metres.
base_footprint_m: [0.33, 0.34]
