# The sample's session (written by record.sh from config/sim/default.yaml): the settle times
# shortened (loop.settle_s 0.1, cartesian.settle_s 0.3) and the camera of sample-camera.yaml.

loop:
  rate_hz: 2000          # Rahman et al. §IV, Brahmi et al. §4.1: 0.5 ms control period
  settle_s: 0.1          # simulated after the reference ends (default 1.0)
  log_rate_hz: 500       # rows per second in log.csv (metrics use every tick)
  # The joints' velocity and acceleration for every controller: an extended state observer on the
  # encoder counts, driven by the nominal model and the torque sent (adaptive/joint_observer.hpp),
  # at this bandwidth (docs/results.md, "Joint observer", measures 8 Hz against others); 0: the
  # drive's filtered difference (plant.encoder.velocity_filter_hz) and its difference per tick.
  observer_bandwidth_hz: 8

plant:
  full_inertia: true           # products of inertia from the robot file (nominal: diagonal only)
  mass_perturbation: 0.10      # each link mass × (1 ± 10 %), inertia with it: CAD vs as built
  com_perturbation_m: 0.01     # each centre of mass moved up to ±1 cm per axis
  subject_arm: true            # the subject's own arm (nominal: an average adult male arm)
  friction:                    # harmonic drives and bearings: Coulomb with stiction, and viscous
    coulomb_nm: [1.5, 1.5, 0.8, 0.8, 0.4, 0.2, 0.2]
    viscous_nms_per_rad: [0.4, 0.4, 0.2, 0.2, 0.1, 0.05, 0.05]
  torque_saturation: true      # at the robot file's max_torque_nm
  command_delay_ticks: 1       # computed at tick k, applied from tick k+1, held (zero-order hold)
  actuator_time_constant_s: 0.0005  # current loop and motor electrical lag
  encoder:
    # Hall-sensor commutation counts on the motor side: 6 × pole pairs × gear ratio
    # (EC90 flat 12 pole pairs, ratio 120; EC45 flat 8 pole pairs, ratios 160/160/100/64/64).
    counts_per_rev: [8640, 8640, 7680, 7680, 4800, 3072, 3072]
    velocity_filter_hz: 20     # backward difference through a first-order low-pass
    zero_offset_deg: 0.3       # each encoder's zero off its link's by up to ± this (homing), seeded
  human_passive: true          # the subject's passive joint stiffness and damping
  spasticity: true             # as the subject file says (only spastic subjects have it)
  disturbance:                 # external torque noise, off by default
    enabled: false
    std_nm: [0.5, 0.5, 0.3, 0.3, 0.1, 0.05, 0.05]
    bandwidth_hz: 2
  end_stop_margin_deg: 5       # mechanical stops beyond the Table 2 workspace
  # The less friendly plant (issue 14, item 7; docs/simulation.md): encoder zero offsets (above),
  # DH twist errors, the tags on a compliant cuff, compliant drives, and the camera's latency jitter
  # and stamp noise (config/vision/). docs/experiments/friendly.sh makes the earlier, friendlier
  # plant from this file.
  dh_twist_error_deg: 0.2      # each joint axis's twist α off the drawing by up to ± this, seeded
  cuff:                        # the tags' cuff on soft tissue: a mass on a spring-damper to the hand
    enabled: true
    mass_kg: 0.15              # cuff and tag plate
    stiffness_n_per_m: 3000    # Schiebl et al. 2025: arm-cuff interfaces 2.1–4.5 N/mm
    damping_ratio: 0.3
  transmission:                # the harmonic drives: each rotor (the robot file's armature) sprung to
    enabled: true              # its link, passing nothing inside its lost motion; the encoders, the
    # drives' friction (above) and the brakes act on the rotors (docs/simulation.md).
    # K1, the catalogues' softest (low-torque) region: Harmonic Drive's size-32 gear, 6.7e4 N·m/rad,
    # scaled by size³ to the sizes the joints' ratings ask (25, 25, 17, 17, 14, 11, 11).
    stiffness_nm_per_rad: [31900, 31900, 10000, 10000, 5600, 2700, 2700]
    lost_motion_arcmin: 1      # the catalogues' lost motion at ±4 % of the rated torque
    damping_ratio: 0.05        # structural, of a rotor against its link held: our estimate

nominal:
  diagonal_inertia: true       # Rahman et al. §IV: only Ixx, Iyy, Izz
  # Rahman et al. §IV estimated masses and inertias from the CAD model: links, not the motors'
  # rotor inertia reflected through the gears. Their SMC and CTC gains fit that link-only model
  # (docs/simulation.md, "Reflected rotor inertia"); the plant has it.
  armature: false
  # Rahman et al. §IV: "the dynamic model also includes ... adult male arm's model"; their
  # subjects averaged 177 cm and 81 kg.
  subject: {height_m: 1.77, mass_kg: 81}
  coulomb_nm: [1.0, 1.0, 0.5, 0.5, 0.3, 0.15, 0.15]   # eq. (2), about two thirds of the truth
  coulomb_smoothing_deg_s: 1.0

supervisor:
  workspace_margin_deg: 1      # stop within 1° of a Table 2 limit (exercises keep 5° away)
  velocity_fraction: 1.0       # of each joint's max velocity in the robot file
  torque_rate_nm_s: 2000       # 1 N·m per 0.5 ms tick
  torque_trip_s: 0.05          # a command above the limit is clipped; held above it this long, stop
  torque_trip_factor: 3.0      # ... and above 3 × the limit, stop at once
  hold_damping_nms_per_rad: 2.0
  hold_s: 1.0
  tracking_error_deg: 10       # the law running, a joint this far from its reference: stop
  tracking_error_m: 0.05       # ... or, Cartesian, the hand this far from x_d (as the loop measures it)
  # Resistance (docs/safety.md, "Resistance"): |ρ| above these for 0.15 s pauses the exercise;
  # every joint below them for 1 s resumes it (crossings undone within 50 ms ignored); more than
  # 10 s of pauses in a session stops it.
  resistance_nm: [6, 10, 4, 4.4, 2, 1.5, 1.5]   # docs/experiments/resistance.sh
  resistance_sustain_s: 0.15
  resistance_resume_s: 1.0
  resistance_pause_budget_s: 10

camera:
  mode: rendered               # rendered (images through the tag tracker), ideal (pose + noise), off
  intrinsics: kinect-v1        # config/cameras/
  bundle: hand-cuff            # config/bundles/
  simulated: datasets/samples/recipe/sample-camera.yaml  # default: simulated-kinect
  detector: default            # config/vision/ (detector:)
  # A Kinect above the hand, a little in front, looking down at it (z0 points down, so negative
  # z is above the shoulder); the image's up is the patient's forward, +x0. Placed so that over
  # the elbow and elbow-forearm exercises one cuff tag always faces it within 52° (docs/vision.md).
  position_m: [0.45, 0.25, -0.55]
  look_at_m: [0.30, 0.17, 0.40]
  image_up_m: [1.0, 0.0, 0.0]
  # Optional fault injection: loop-time windows [start, end) in s when the view is blocked, e.g.
  # blackouts_s: [[6.0, 6.5]] (camera/encoder fallback: docs/adaptive.md, "Camera loss").
  blackouts_s: []

# What the adaptation must handle in Cartesian sessions (seed 001; issue 5), drawn per seed.
uncertainty:
  length_fraction: 0.10        # true upper-arm and forearm lengths within ±10 % of the robot file
  tool_fraction: 0.10          # true tool (tag) offset: each component ±10 % of its length
  camera_rotation_deg: 1.5     # camera-to-base calibration error, about a random axis
  camera_translation_m: 0.005  # ... and a few millimetres
  camera_scale: 0.005          # the true focal length is 0.5 % longer than the intrinsics file says

# Camera/encoder fusion (adaptive::CameraFusion).
fusion:
  max_age_s: 0.25              # a measurement older than this on arrival is not used
  loss_timeout_s: 0.3          # silent this long: continue on the encoders alone ...
  encoder_only_s: 2.0          # ... for at most this long, then hold the posture

# Cartesian sessions: settle at the start position before the path begins.
cartesian:
  settle_s: 0.3
