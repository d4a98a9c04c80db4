# Pictures of the simulated AIBO (sim_bridge.render): PyBullet's TinyRenderer, headless (DIRECT), no display.
# The demo (`make demo`, scripts/demo.py --render) writes one animated GIF and one contact sheet per segment.
camera:
  width_px: 240
  height_px: 180
  distance_m: 0.60          # from the point it looks at
  yaw_from_heading_deg: 125 # 0 = from behind the robot, 90 = from its left, 180 = from the front; follows its heading
  pitch_deg: -22            # negative: looking down
  fov_deg: 45
  target_height_m: 0.07     # looks at this height above the floor, under the trunk
  near_m: 0.05
  far_m: 10.0
light:
  direction: [0.6, 0.4, 1.0]   # of the robot's shading (TinyRenderer)
colours:                    # RGBA 0-1 (the URDF has no materials)
  trunk: [0.92, 0.92, 0.94, 1.0]
  legs: [0.80, 0.80, 0.84, 1.0]
floor:                      # a checkerboard fixed in the world (drawn by sim_bridge.render, not TinyRenderer)
  tile_m: 0.2
  light: [214, 218, 226]    # RGB 0-255
  dark: [150, 166, 192]
  sky: [236, 240, 246]
  fade_start_m: 2.0         # tiles further than this from the camera fade into their mean colour
  fade_length_m: 2.0
  shadow_radius_m: 0.09     # soft shadow under the trunk
  shadow_strength: 0.35
film:
  fps: 12.5                 # frames per second of simulated time (the GIF plays in real time)
  seconds: 4.0              # each segment's film: its last seconds, where the gait has settled
  gif_colours: 48           # palette size: keeps a 4 s film at about 100-200 kB
  sheet_stills: 8           # contact sheet: this many stills over one gait cycle at the segment's end
  sheet_columns: 4
  overlay_font_px: 13
