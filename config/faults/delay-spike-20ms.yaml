# A case of the fault matrix (exoservo faults; docs/safety.md): the states of 0.1 s from t = 3 s each 20 ms late.
name: delay-spike-20ms
what: "the states of 0.1 s from t = 3 s each 20 ms late"
seed: 1005  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_controller: {delay_s: 0.02, delay_start_s: 3.0, delay_end_s: 3.1}
