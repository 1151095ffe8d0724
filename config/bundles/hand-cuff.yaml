# Three 36h11 tags on the hand cuff, on three faces of a hexagonal sleeve around the hand's long
# axis (x of the end-effector frame, the tool frame of the robot file): the camera sees at least
# one whatever the forearm's rotation, and sees two at different angles, which removes the
# planar pose ambiguity. The faces are 60° apart, 4.5 cm from the axis (5.2 cm wide, room for a
# 3.5 cm tag and its white ring). T_ee_tag places each tag frame (x right, y down as printed,
# z into the tag, toward the hand's axis). rpy_deg: roll, pitch, yaw about the fixed x, y, z axes.
name: hand-cuff
description: "three 3.5 cm tags on faces of the hand cuff at −60°, 0°, +60° around the hand's axis"
family: 36h11
tags:
  - id: 0
    size_m: 0.035
    T_ee_tag: {translation_m: [0.0, 0.0, -0.045], rpy_deg: [0, 0, 0]}
  - id: 1
    size_m: 0.035
    T_ee_tag: {translation_m: [0.0, 0.038971, -0.0225], rpy_deg: [60, 0, 0]}
  - id: 2
    size_m: 0.035
    T_ee_tag: {translation_m: [0.0, -0.038971, -0.0225], rpy_deg: [-60, 0, 0]}
