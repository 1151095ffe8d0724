# Simulated subject s1: Subject-1 of Brahmi et al. 2018 (27 years, 177 cm, 83 kg)
# Anthropometry: arm segments follow from height and mass (docs/model.md, "The subject's arm").
# Passive joint properties, per exoskeleton joint (1 shoulder horizontal, 2 shoulder vertical,
# 3 shoulder rotation, 4 elbow, 5 forearm, 6 wrist deviation, 7 wrist flexion): values of the
# order reported for relaxed adults (elbow: Wiegner & Watts 1986; wrist and forearm: Formica,
# Charles, Zanotto & Hogan 2012); docs/simulation.md lists them. The neutral posture is where
# the passive spring is relaxed.
# Optional `envelope:` (the therapist's limits for this patient, inside the robot's workspace and
# speeds; docs/safety.md): the supervisor keeps every session inside it, and an exercise that
# leaves it is refused before it starts, e.g.
#   envelope:
#     lower_deg: [0, 0, -30, 30, -45, -20, -30]
#     upper_deg: [90, 90, 30, 115, 45, 15, 40]
#     max_velocity_deg_s: [60, 60, 60, 60, 90, 90, 90]
name: s1
description: "Subject-1 of Brahmi et al. 2018 (27 years, 177 cm, 83 kg)"
age_years: 27
height_m: 1.77
mass_kg: 83
passive:
  stiffness_nm_per_rad: [2.0, 2.0, 1.0, 1.5, 0.5, 1.0, 0.8]
  damping_nms_per_rad: [0.3, 0.3, 0.1, 0.2, 0.05, 0.03, 0.03]
  neutral_deg: [45, 15, 0, 70, 0, -5, 10]
