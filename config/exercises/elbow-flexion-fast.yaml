# Elbow flexion/extension from 90°, faster (max 60°/s): Rahman et al. Fig. 6
# Format: rest_deg is the posture the exercise starts and ends in (joints 1..7, degrees); each
# waypoint names the joints it moves (the others keep their previous value); one repetition
# visits the waypoints in order. Every posture and the path between them stays 5° inside the
# workspace of seed 001 Table 2. Joint names are those of config/robots/ets-marse.yaml.
name: elbow-flexion-fast
description: "Elbow flexion/extension from 90°, faster (max 60°/s): Rahman et al. Fig. 6"
space: joint
# Minimum jerk (quintic, rest to rest at each waypoint: every one here is a turn), its
# acceleration bounded: the cubic's short last move (110° → 90° at 60°/s) decelerated the falling
# forearm at 480°/s² with a step at its start, and with gravity near its largest at 90° that asked
# a heavy or hypertonic arm's elbow for more than its 15 N·m (docs/safety.md, "Feasible
# exercises"). The long moves' peaks are 66–85°/s², under the bound; the last move takes 1.07 s.
# Rahman et al. generated their references with cubic polynomials: this departs from them (the
# exercise lasts 13.7 s instead of 11.0), and the bound, not minimum jerk, is what the hypertonic
# arm needed; 100°/s² is the round value that clears every shipped subject, not a torque budget.
profile: quintic
max_velocity_deg_s: 60
max_acceleration_deg_s2: 100
repetitions: 2
dwell_s: 0.5
rest_deg: [30, 20, 0, 90, 0, -5, 0]
waypoints:
  - {elbow: 20}
  - {elbow: 110}
