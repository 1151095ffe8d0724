# A case of the fault matrix (exoservo faults; docs/safety.md): one bit flipped in 1 % of the packets, each way.
name: crc-corruption-1pct
what: "one bit flipped in 1 % of the packets, each way"
seed: 1008  # the case's place in the matrix: the same figures run alone or with the rest
exercise: elbow-flexion-slow
controller: ctc
subject: s1
camera: off
to_robot: {corrupt: 0.01}
to_controller: {corrupt: 0.01}
