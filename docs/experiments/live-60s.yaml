# Elbow flexion/extension from 90°, slow (max 25°/s): Rahman et al. Fig. 5
# Format: rest_deg is the posture the exercise starts and ends in (joints 1..7, degrees); each
# waypoint names the joints it moves (the others keep their previous value); one repetition
# visits the waypoints in order. Every posture and the path between them stays 5° inside the
# workspace of seed 001 Table 2. Joint names are those of config/robots/ets-marse.yaml.
name: elbow-flexion-slow-60s
description: "elbow-flexion-slow five times (about 60 s): the live run's wall-clock figures"
space: joint
profile: cubic
max_velocity_deg_s: 25
repetitions: 5
dwell_s: 0.5
rest_deg: [30, 20, 0, 90, 0, -5, 0]
waypoints:
  - {elbow: 20}
  - {elbow: 110}
