# A case of the fault matrix (exoservo faults; docs/safety.md): reaching: the camera sees nothing for 0.5 s from t = 8 s.
name: camera-dropout-0.5s
what: "reaching: the camera sees nothing for 0.5 s from t = 8 s"
seed: 1016  # the case's place in the matrix: the same figures run alone or with the rest
exercise: reaching
controller: adaptive-tde
subject: s1
camera: ideal
blackouts_s: [[8.0, 8.5]]
