# An ideal robot: an upper bound, not a real machine.
#
# It is cando-sim's own generous mechanism (cando_sim/physics/robot.py) with no limit of
# its own: no payload limit, a grip strong enough for the heaviest household things, and
# a lift that reaches over the top shelf of a cupboard. Use it to ask what a plan would do if the robot were no
# limit; never report it as a real robot's success.
format: cando-robot/1
name: ideal
title: Ideal robot (upper bound)
description: >-
  No payload limit, a 0.5 m gripper aperture, and a hand that reaches from the floor to
  2.36 m: what a plan achieves when the robot is never the limit.
sources:
  - "cando-sim's own mechanism (cando_sim/physics/robot.py): a 0.5 m jaw opening and a beam lifted from 0.05 m to 2.59 m, the hanging grip GRIP_DROP (0.226 m) below it"
payload_kg: null
gripper_aperture_m: 0.50
hand_height_m: [-0.04, 2.36]
grip_force_n: 80.0
base_footprint_m: [0.36, 0.36]
