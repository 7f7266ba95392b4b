schema: gustreport/case/v1
id: executive-jet-envelope
title: Executive jet of the paper (Table 1) over an envelope, with the tuned gust of 25.341(a)
notes: >
  The airplane of the paper's sample case (the paper's Table 1, with the same assumed
  vertical-tail geometry) evaluated over an envelope of altitudes, design speeds, masses
  and centre-of-gravity positions, with the tuned discrete gust of 14 CFR 25.341(a)
  beside the Pratt discrete gust and continuous turbulence at every condition. The
  single condition is the paper's.

  Illustrative data, not a certified data set: the design weights (for the flight
  profile alleviation factor), the maximum operating altitude, the envelope speeds (the
  design cruising speed of 350 kt EAS is the paper's condition: 244 m/s true airspeed at
  6100 m) and the derivatives at the forward and aft centre of gravity are
  representative estimates for the class. The two-degree-of-freedom model has no
  compressibility: the derivatives are the paper's at every speed.
aircraft:
  mass: 7880 kg
  wing_area: 31.8 m^2
  mean_chord: 2.6 m
  span: 13.6 m
  pitch_inertia: 39600 kg*m^2
  yaw_inertia: 69800 kg*m^2
  category: transport
  design_weights:
    maximum_takeoff: 7880 kg     # F_g of 25.341(a)(6): R1 = MLW/MTOW, R2 = MZFW/MTOW
    maximum_landing: 7100 kg
    maximum_zero_fuel: 5900 kg
  vertical_tail:
    area: 5.4 m^2
    lift_curve_slope: 3.0
    mean_chord: 1.8 m
    arm: 5.4 m
derivatives:
  CL_alpha: 5.17
  Cm_alpha: -1.03
  Cm_alphadot: -3.2
  Cm_q: -6.8
  CY_beta: -0.7918
  Cn_beta: 0.11699
  Cn_r: -0.14049
  vertical_tail:
    CY_beta: -0.50539
    CY_r: 0.418
flight:
  speed: 244 m/s
  density: 0.675 kg/m^3
  altitude: 6100 m
  speed_point: VC
  max_operating_altitude: 41000 ft
turbulence:
  scale: 764 m
  attenuation: {vertical: 0.8, lateral: 0.8}
  beta_max: 10
regulation:
  discrete: far25-1965
  continuous: far25-appendix-g
  tuned_gust: far25-341a        # 1-cos gusts of 30-350 ft at every envelope condition
envelope:
  # Sweep for `gustreport envelope`: altitudes x design speeds (EAS) x masses x c.g.
  altitude_range: {from: 0 ft, to: 20000 ft, step: 2000 ft}
  speeds:
    - {speed_point: VB, equivalent_airspeed: 270 kt}
    - {speed_point: VC, equivalent_airspeed: 350 kt}
    - {speed_point: VD, equivalent_airspeed: 400 kt}
  masses: [5900 kg, 7880 kg]
  loadings:
    - {name: forward c.g., Cm_alpha: -1.30, Cm_q: -7.2}
    - {name: aft c.g., Cm_alpha: -0.70, Cm_q: -6.4}
