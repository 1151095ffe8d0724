# The tag tracker's settings (vision::DetectorConfig).
detector:
  decimate: 1.5                # apriltag quad_decimate, full frame: < 6 ms, 99 % of 6 cm tags to 1.5 m
  roi_decimate: 1.0            # ... inside the region of interest (small, so full resolution)
  threads: 1
  sharpening: 0.25             # apriltag decode_sharpening
  roi_tracking: true           # search around the predicted tags first
  roi_margin: 0.5              # of the predicted tags' extent
  roi_min_margin_px: 24
  temporal_window_s: 0.5       # an older pose does not decide the planar ambiguity
  max_rotation_rate_deg_s: 360 # faster apparent hand rotation between frames is reported
  ambiguity_factor: 1.5        # a second planar solution fitting within 1.5 × best + 0.3 px
  ambiguity_slack_px: 0.3      #   competes (corner noise is ~0.05–0.2 px)
  max_reprojection_px: 3.0
