schema: gustreport/case/v1
id: utility-single-us
title: Four-seat utility single at the design cruising speed, 5,000 ft ISA (US units)
notes: >
  Representative high-wing four-seat single (Cessna 182 class), cruise configuration,
  maximum weight. Mass, geometry, inertias and stability derivatives are of the order
  published for this class in airplane flight-dynamics textbooks; they are not a
  certified data set. Vertical-tail geometry estimated from three-view drawings. The
  attenuation factor a = 0.8 is the paper's value, not fitted for this planform.

  Category normal: "utility" in the title is the kind of airplane, not its certification
  category; a four-seat single of 2,950 lb is within the normal category (14 CFR
  23.3(a)), where this class is type-certificated. (The utility category would raise the
  positive manoeuvring load factor from 3.8 to 4.4, 23.337(a); the gusts of 23.333(c) are
  the same for both.) The data of the V-n diagram (stall speeds, design speeds) are
  representative of the class, not a certified data set.
aircraft:
  weight: 2950 lbf
  wing_area: 174 ft^2
  mean_chord: 4.9 ft
  span: 36 ft
  pitch_inertia: 1346 slug*ft^2
  yaw_inertia: 1967 slug*ft^2
  category: normal
  design_weights:
    maximum_takeoff: 2950 lbf      # W of 23.337(a)(1) and of the V_C minimum, 23.335(a)
  vertical_tail:
    area: 18.5 ft^2
    lift_curve_slope: 2.5
    mean_chord: 3.9 ft
    arm: 15.4 ft
derivatives:
  CL_alpha: 4.41
  Cm_alpha: -0.613
  Cm_alphadot: -7.27
  Cm_q: -12.4
  CY_beta: -0.393
  Cn_beta: 0.0587
  Cn_r: -0.0937
  vertical_tail:
    CY_beta: -0.25
    CY_r: 0.214
flight:
  speed: 151 kt      # true airspeed: V_C = 140 kt EAS at 5,000 ft ISA (flight_envelope.VC)
  altitude: 5000 ft
  speed_point: VC
turbulence:
  scale: 2500 ft
  attenuation: {vertical: 0.8, lateral: 0.8}
  beta_max: 10
regulation:
  discrete: far23
  continuous: far25-appendix-g
mission:
  # Appendix G (c) mission analysis. P1, b1, P2, b2 are ILLUSTRATIVE values of the order
  # of Appendix G Figures 1 and 2 (not digitised by gustreport): replace them with the
  # values read from the regulation for each segment altitude before using the result.
  rate_per_hour: 2.0e-5
  segments:
    - name: climb
      time_fraction: 0.10
      altitude: 2500 ft
      speed: 100 kt
      P1: 1.0
      b1: 3.5 ft/s
      P2: 0.002
      b2: 10 ft/s
    - name: cruise
      time_fraction: 0.80
      altitude: 7500 ft
      speed: 140 kt
      P1: 0.4
      b1: 3.0 ft/s
      P2: 0.001
      b2: 9 ft/s
    - name: descent
      time_fraction: 0.10
      altitude: 2500 ft
      speed: 150 kt
      P1: 1.0
      b1: 3.5 ft/s
      P2: 0.002
      b2: 10 ft/s
flight_envelope:
  # The V-n diagram of 23.333(d): design speeds as equivalent airspeeds; V_A at its
  # minimum V_S sqrt(n_1) (not given); load factors the normal category's minima.
  stall_speed: 56 kt
  CN_min: -0.9
  VC: 140 kt
  VD: 196 kt
  VF: 95 kt
  flap_stall_speed: 49 kt
report:
  units: US
document:
  # Document control of the report (an example: names and numbers are placeholders).
  number: GR-0042
  revision: B
  date: 2026-12-01
  prepared: {name: A. Engineer, role: Loads}
  checked: {name: B. Engineer, role: Stress}
  approved: {name: C. Engineer, role: Chief of Structures}
  history:
    - {revision: A, date: 2026-10-02, description: first issue}
    - {revision: B, date: 2026-12-01, description: gust loads at 5000 ft with the mission analysis}
  distribution: Internal; loads and stress groups
  notice: Proprietary. Example document control, not a certified data set.
