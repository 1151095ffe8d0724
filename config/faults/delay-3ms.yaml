# A case of the fault matrix (exoservo faults; docs/safety.md): every state 3 ms late for 2 s from t = 3 s.
name: delay-3ms
what: "every state 3 ms late for 2 s from t = 3 s"
seed: 1004  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_controller: {delay_s: 0.003, delay_start_s: 3.0, delay_end_s: 5.0}
