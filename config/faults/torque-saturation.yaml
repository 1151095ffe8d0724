# A case of the fault matrix (exoservo faults; docs/safety.md): the elbow's drive gives at most 3 N·m (of 15) for 2 s from t = 3 s.
name: torque-saturation
what: "the elbow's drive gives at most 3 N·m (of 15) for 2 s from t = 3 s"
seed: 1022  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
drive: {joint: 4, start_s: 3.0, end_s: 5.0, max_torque_nm: 3.0}
