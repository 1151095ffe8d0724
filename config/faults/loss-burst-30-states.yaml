# A case of the fault matrix (exoservo faults; docs/safety.md): 30 state packets in a row lost at t = 3 s (15 ms).
name: loss-burst-30-states
what: "30 state packets in a row lost at t = 3 s (15 ms)"
seed: 1002  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_controller: {burst_start_s: 3.0, burst_length: 30}
