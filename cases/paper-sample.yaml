schema: gustreport/case/v1
id: paper-sample
title: Executive jet of the paper's sample calculations (Table 1)
notes: >
  Table 1 of the source paper, read as the report's section "Method and assumptions"
  explains. The cell "W = 26000 N" does not fit m = 7880 kg, so the mass is used. The
  paper gives no vertical-tail area, chord or lift-curve slope: the vertical-tail
  geometry of this case is assumed, for the discrete tail-load comparison only. Three
  derivatives of Table 1 are not used by the two-degree-of-freedom method: the
  side-force derivative due to yaw rate (0.394) and the vertical tail's shares of the
  yawing-moment derivatives Cₙᵦ and Cₙᵣ.

  Category transport: m = 7880 kg (17,370 lb) is above the 12,500 lb of the normal,
  utility and acrobatic categories (14 CFR 23.3(a)-(c)); the commuter category of
  23.3(d) (multiengine, up to 19,000 lb) was created only by Amdt. 23-34 in 1987; and the
  paper compares its results with FAR 25 (February 1965), the transport category code.
aircraft:
  mass: 7880 kg
  wing_area: 31.8 m^2
  mean_chord: 2.6 m
  span: 13.6 m
  pitch_inertia: 39600 kg*m^2
  yaw_inertia: 69800 kg*m^2
  category: transport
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
turbulence:
  scale: 764 m
  attenuation: {vertical: 0.8, lateral: 0.8}
  beta_max: 10
regulation:
  discrete: far25-1965
  continuous: far25-appendix-g
report:
  paper_sample: true             # the paper's Table 1 airplane: compare with its sample results
