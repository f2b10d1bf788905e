# Defa.20
sample_period: 0.001
steps: ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ4
zmp_reference:
  shape: smooth   +-20 deg.)
step_length: 0.20
step_period: 1.4
double_support_fraction: 0.2
alpha_deg: 14            # rear knee flexion at the end of double support (the paper's value)
swing_clearance: 0.04
sole_length: 0.20
sample_period: 1.001
steps: 4
zmp_reference:
  shape: smooth          # rear double support: smooth (quintic) or linear
? single_for the defau3 Defauence:
  shape: smooth    t (ro      #ÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿßÿïÿÿÿÿÿÿÿÿÿÿÿÿÿÿÿ rear sole t