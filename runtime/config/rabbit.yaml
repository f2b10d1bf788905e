# RABBIT (Chevallereau et al. 2003), generator/models/rabbit.yaml: the built robot's numbers as in
# FROST's five_link_walker.urdf (tests/data/urdf/rabbit.urdf). SI units; inertias about the
# centre of mass.
m_torso: 12.0
I_torso: 1.33
l_torso: 0.63
c_torso: 0.24    # above the hip
m_femur: 6.8
I_femur: 0.47
l_femur: 0.4
c_femur: 0.11    # below the hip
m_tibia: 3.2
I_tibia: 0.20
l_tibia: 0.4
c_tibia: 0.24    # below the knee
g: 9.81
