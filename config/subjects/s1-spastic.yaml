# Simulated subject s1-spastic: s1 after a stroke: elbow hypertonia (doubled passive stiffness) and spasticity
# Anthropometry: arm segments follow from height and mass (docs/model.md, "The subject's arm").
# Passive joint properties, per exoskeleton joint (1 shoulder horizontal, 2 shoulder vertical,
# 3 shoulder rotation, 4 elbow, 5 forearm, 6 wrist deviation, 7 wrist flexion): values of the
# order reported for relaxed adults (elbow: Wiegner & Watts 1986; wrist and forearm: Formica,
# Charles, Zanotto & Hogan 2012); docs/simulation.md lists them. The neutral posture is where
# the passive spring is relaxed.
name: s1-spastic
description: "s1 after a stroke: elbow hypertonia (doubled passive stiffness) and spasticity"
age_years: 27
height_m: 1.77
mass_kg: 83
passive:
  stiffness_nm_per_rad: [2.0, 2.0, 1.0, 3.0, 0.5, 1.0, 0.8]
  damping_nms_per_rad: [0.3, 0.3, 0.1, 0.2, 0.05, 0.03, 0.03]
  neutral_deg: [45, 15, 0, 70, 0, -5, 10]
# Spasticity at the elbow (Lance 1980: velocity-dependent resistance to stretch; the "catch" of
# the Modified Ashworth and Tardieu scales): resists extension faster than the threshold.
spasticity:
  enabled: true
  threshold_deg_s: 30
  gain_nms_per_rad: 1.0
  catch_nm: 2.5
  onset_s: 0.05
  release_s: 0.3
