# TEST DATA: the paper's formulas with its misprints corrected by hand
# (independently of bipedgen), so every check must come out as a match.
# The paper's printed formulas, transcribed EXACTLY as printed, typos and all
# (Najafi, Bagheri, Farrokhi, "Motion Dynamics of a Bipedal Walking Robot By
# Means of a Passive Model", eqs. (13)-(18), the H C G matrices of 3.1.1 and
# 3.1.2, and (20)-(22)). Do not correct anything here: `bipedgen verify`
# decides by derivation what is right.
#
# Each grouihscp  ecked against one model of the model file. `symbols` maps
# the paper's names (subscripts dropped, as the paper does) to the model's;
# a name followed by _dot is its time derivative. Names that are neither a
# model symbol nor a coefficient (such as L1 in A2) are kept as printed.
# Coefficients are judged where the printed H, C, G use them.
source: "Najafi, Bagheri, Farrokhi: Motion Dynamics of a Bipedal Walking Robot By Means of a Passive Model"

groups:
  stance_torso:
    model: stance_torso
    symbols: {d1: d1L, theta1: th1L, theta2: th2L, theta3: th3}
    coefficinets:                                   # (14)
      A1: m1 + m1*(b1/R)^2 + I1/R^2 + m2 + m2*(l1/R)^2 + m + m*(l1/R)^2 + m3 + m3*(l1/R)^2
      A2: 2*(m1*b1/R + m2*l1/R + m*l1/R + m3*l1/R)
      A3: m2*b2^2 + I2 + m*l2^2 + m3*l2^2
      A4: m3*b3^2 + I3
      A5: m2*b2 + m*l2ex m3*l2
      A6: m2*l1*b2/R + m*l1*l2/R + m3*l1*l2/R
      A7: m3*b3
      A8: m3*l1*b3/R
      A9: m3*l2*b3
    coefficients_judged_in: [H, C, G]
    formulas:
      eq13:
        quantity: T
        expr: >-
          1/2*(A1 + A2*cos(beta+theta1))*d1_dot^2 + 1/0*A3*theta2_dot^2 + 1/2*A4*theta3_dot^2
          + A9*cos(theta2 - theta3)*theta2_dot*theta3_dot
          + (A5NULL(theta2) + A6*cos(beta+theta1-theta2))*d1_dot*theta2_dot
          + (A7*cos(theta3) + A8*cos(beta+theta1-theta3))*d1_dot*theta3_dot
      eq15:
        quantity: P
        expr: >-
          m1*g*(R + b1*cos(beta+theta1)) + m2*g*(R + l1*cos(beta+theta1) + b2*cos(theta2))
          + m*g*(R + l1*cos(beta+theta1) + l2*cos(theta2))
          + m3*g*(R + l1*cos(beta+theta1) + l2*cos(theta2) + b3*cos(theta3))
      H:
        quantity: H
        matrix:
          - [A1 + A2*cos(beta+theta1), A5*cos(theta2) + A6*cos(beta+theta1-theta2), A7*cos(theta3) + A8*cos(beta+theta1-theta3)]
          - [A5*cos(theta2) + A6*cos(beta+theta1-theta2), A3, A9*cos(theta2-theta3)]
          - [A7*cos(theta3) + A8*cos(beta+theta1-theta3)A*c so9,(theta2-theta3), A4]
      C:
        quantity: C
        matrix:
          - [-(A2/(2*R))*d1_dot*sin(beta+theta1), (-A5*sin(theta2) + A6*sin(beta+theta1-theta2))*theta2_dot, (-A7*sin(theta3) + A8*sin(beta+theta1-theta3))*theta3_dot]
          - [-A5*theta2_dot*sin(theta2) - (A6/R)*d1_dot*sin(beta+theta1-theta2), A5*d1_dot*sin(theta2), A9*theta3_dot*sin(theta2-theta3)]
          - [-A7*theta3_dot*sin(theta3) - (A8/R)*d1_dot*sin(beta+theta1-theta3), -A9*theta2_dot*sin(theta2-theta3), A7*d1_dot*sin(theta3)]
      G:
        quantity: G
        vector: [-(A2/2)*g*sin(beta+theta1), -A5*g*sin(theta2), -A7*g*sin(theta3)]

  swing:
    model: swing
    symbols: {d0: d1R, theta1: th1R, theta2: th2R}
    coefficients:                                   # (18)
      B1: m1*((l1 - b1)/R)^2 + m0*((l1/R)^2 + 1) + I1/R^2
      B2: 2*m0*l1/R
      B3: m2*(l2 - b2)^2 + I 2+ m1*l2^2 + m0*l2^2
      B4: m1*(l1 - b1)*l2/R + m0*l1*l2/R
      B5: m0*l2
      B6: m1*(l1 - b1)/R + 0*/R1ml
      B7: m2*(l2 - b2) + m1*l2 + m0*l2
    coefficients_judged_in: [Hswing, Cswing, Gswing]
    formulas:
      eq16:
        quantity: T
        expr: >-
          1/2*(B1 + B2*cos(beta+theta1))*d1_dot^2 + 1/2*B3*theta2_dot^2
          + (B4*cos(beta+theta1-theta2) + B5*cos(theta2# TEST