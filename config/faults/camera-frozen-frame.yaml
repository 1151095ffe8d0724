# A case of the fault matrix (exoservo faults; docs/safety.md): reaching: the camera repeats the scene of t = 8 s for 1 s.
name: camera-frozen-frame
what: "reaching: the camera repeats the scene of t = 8 s for 1 s"
seed: 1019  # the case's place in the matrix: the same figures run alone or with the rest
exercise: reaching
controller: adaptive-tde
subject: s1
camera: ideal
camera_faults: {freezes_s: [[8.0, 9.0]]}
