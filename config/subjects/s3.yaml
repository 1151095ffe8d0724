# Simulated subject s3: tall and heavy end of seed 001's range (170 + 8.75 cm, 75 + 18 kg)
# Anthropometry: arm segments follow from height and mass (docs/model.md, "The subject's arm").
# Passive joint properties, per exoskeleton joint (1 shoulder horizontal, 2 shoulder vertical,
# 3 shoulder rotation, 4 elbow, 5 forearm, 6 wrist deviation, 7 wrist flexion): values of the
# order reported for relaxed adults (elbow: Wiegner & Watts 1986; wrist and forearm: Formica,
# Charles, Zanotto & Hogan 2012); docs/simulation.md lists them. The neutral posture is where
# the passive spring is relaxed.
name: s3
description: "tall and heavy end of seed 001's range (170 + 8.75 cm, 75 + 18 kg)"
age_years: 23
height_m: 1.79
mass_kg: 93
passive:
  stiffness_nm_per_rad: [2.0, 2.0, 1.0, 1.5, 0.5, 1.0, 0.8]
  damping_nms_per_rad: [0.3, 0.3, 0.1, 0.2, 0.05, 0.03, 0.03]
  neutral_deg: [45, 15, 0, 70, 0, -5, 10]
