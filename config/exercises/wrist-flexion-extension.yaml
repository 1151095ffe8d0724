# Wrist flexion/extension (max 30°/s)
# Format: rest_deg is the posture the exercise starts and ends in (joints 1..7, degrees); each
# waypoint names the joints it moves (the others keep their previous value); one repetition
# visits the waypoints in order. Every posture and the path between them stays 5° inside the
# workspace of seed 001 Table 2. Joint names are those of config/robots/ets-marse.yaml.
name: wrist-flexion-extension
description: "Wrist flexion/extension (max 30°/s)"
space: joint
profile: cubic
max_velocity_deg_s: 30
repetitions: 2
dwell_s: 0.5
rest_deg: [30, 20, 0, 90, 0, -5, 0]
waypoints:
  - {wrist_flexion: -40}
  - {wrist_flexion: 50}
