# Three 36h11 tags on the hand cuff, on three faces of a hexagonal sleeve around the hand's long
# axis (x of the end-effector frame, the tool frame of the robot file), on its dorsal side (+z of
# that frame: up when the forearm is horizontal), where a camera above and in front of the
# patient sees them through the elbow's whole range. Two tags at different angles remove the
# planar pose ambiguity. The faces are 60° apart (φ = −60°, 0°, +60° from +z, turning toward −y),
# 4.5 cm from the axis (5.2 cm wide: room for a 3.5 cm tag and its white ring).
# T_ee_tag places each tag frame (x right, y down as printed, z into the tag, i.e. toward the
# hand's axis): position 0.045 (0, −sin φ, cos φ), rotation RotX(φ + 180°).
# rpy_deg: roll, pitch, yaw about the fixed x, y, z axes (R = Rz Ry Rx).
name: hand-cuff
description: "three 3.5 cm tags on the dorsal faces of the hand cuff at φ = −60°, 0°, +60° around the hand's axis"
family: 36h11
tags:
  - id: 0
    size_m: 0.035
    T_ee_tag: {translation_m: [0.0, 0.0, 0.045], rpy_deg: [180, 0, 0]}
  - id: 1
    size_m: 0.035
    T_ee_tag: {translation_m: [0.0, -0.038971, 0.0225], rpy_deg: [-120, 0, 0]}
  - id: 2
    size_m: 0.035
    T_ee_tag: {translation_m: [0.0, 0.038971, 0.0225], rpy_deg: [120, 0, 0]}
