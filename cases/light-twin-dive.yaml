schema: gustreport/case/v1
id: light-twin-dive
title: Six-seat light twin at the design dive speed, 12,000 ft ISA (mixed units)
notes: >
  Representative six-seat piston twin (Baron class) at the design dive speed, maximum
  take-off weight, mid centre of gravity. Values are representative estimates for the
  class, not a certified data set; the yaw radius of gyration is taken from the inertia.
  Speed given in km/h, geometry in feet, inertias in kg·m².

  Category normal: a six-seat twin of 5,500 lb (2495 kg) fits the normal category (14 CFR
  23.3(a): at most nine passenger seats and 12,500 lb), where the Baron class is
  type-certificated. As a multiengine airplane it could also be certificated as a
  commuter (23.3(d)), which would add the 66 ft/s gust at the design speed for maximum
  gust intensity (23.333(c)(1)(iii)) and the tail gusts at that speed, the design dive
  speed and the design flap speed (23.443(b)). So here the tail gust at the design dive
  speed and, in the envelope, the gust at the design speed for maximum gust intensity
  are "not required for this category".
aircraft:
  mass: 2495 kg
  wing_area: 199.2 ft^2
  mean_chord: 5.27 ft
  span: 37.8 ft
  pitch_inertia: 6500 kg*m^2
  yaw_inertia: 11500 kg*m^2
  category: normal
  vertical_tail:
    area: 22.0 ft^2
    lift_curve_slope: 2.8
    mean_chord: 4.2 ft
    arm: 17.5 ft
derivatives:
  CL_alpha: 4.6
  Cm_alpha: -0.95
  Cm_alphadot: -6.0
  Cm_q: -14.0
  CY_beta: -0.60
  Cn_beta: 0.095
  Cn_r: -0.12
  vertical_tail:
    CY_beta: -0.32
    CY_r: 0.27
flight:
  speed: 520 km/h
  altitude: 12000 ft
  speed_point: VD
turbulence:
  scale: 762 m
  attenuation: {vertical: 0.6, lateral: 0.8}
  beta_max: 10
regulation:
  discrete: far23
  continuous: far25-appendix-g
envelope:
  # Sweep for `gustreport envelope`: altitudes x design speeds (EAS) x masses x c.g.
  # positions; the forward/aft stability derivatives are representative estimates.
  altitude_range: {from: 0 ft, to: 20000 ft, step: 1000 ft}
  speeds:
    - {speed_point: VB, equivalent_airspeed: 150 kt}
    - {speed_point: VC, equivalent_airspeed: 195 kt}
    - {speed_point: VD, equivalent_airspeed: 245 kt}
  masses: [1900 kg, 2200 kg, 2495 kg]
  loadings:
    - {name: forward c.g., Cm_alpha: -1.25, Cm_q: -14.5}
    - {name: aft c.g., Cm_alpha: -0.55, Cm_q: -13.5}
