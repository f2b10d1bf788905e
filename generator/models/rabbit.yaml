# RABBIT: the five-link biped with point feet of C. Chevallereau, G. Abba, Y. Aoustin, F. Plestan,
# E. R. Westervelt, C. Canudas-de-Wit and J. W. Grizzle, "RABBIT: a testbed for advanced control
# theory", IEEE Control Systems Magazine 23(5), 57-79, 2003. The built robot's numbers as in
# FROST's five_link_walker.urdf (tests/data/urdf/rabbit.urdf): torso 12 kg, 0.63 m, 1.33 kg m^2,
# centre of mass 0.24 m above the hip; femur 6.8 kg, 0.4 m, 0.47 kg m^2, 0.11 m below the hip;
# tibia 3.2 kg, 0.4 m, 0.20 kg m^2, 0.24 m below the knee (inertias about the centre of mass;
# runtime/config/rabbit.yaml).
# Frame: origin at the stance foot, x forward, y up; a link of length l at angle a from point p ends
# at p + l (sin a, cos a). The torso's angle is absolute (from the vertical); hips and knees are
# relative, as RABBIT's motors are: at hip = 0 the femur is in line with the torso, at knee = 0 the
# tibia in line with the femur. Each leg link's angle is that of the vector up the link (foot to
# knee, knee to hip), so a knee bends forward with knee > 0.
name: rabbit
gravity: g

parameters:
  m_torso: {kind: mass, doc: torso}
  I_torso: {kind: inertia, doc: "torso, about its centre of mass"}
  l_torso: {kind: length, doc: "torso, hip to head"}
  c_torso: {kind: length, doc: "torso's centre of mass above the hip"}
  m_femur: {kind: mass, doc: "femur (each)"}
  I_femur: {kind: inertia, doc: "femur, about its centre of mass"}
  l_femur: {kind: length, doc: "femur, hip to knee"}
  c_femur: {kind: length, doc: "femur's centre of mass below the hip"}
  m_tibia: {kind: mass, doc: "tibia (each)"}
  I_tibia: {kind: inertia, doc: "tibia, about its centre of mass"}
  l_tibia: {kind: length, doc: "tibia, knee to foot"}
  c_tibia: {kind: length, doc: "tibia's centre of mass below the knee"}
  g: {kind: acceleration, doc: gravity}

coordinates:
  th_torso: {kind: angle, doc: "torso, from the vertical (unactuated: the point foot has no ankle motor)"}
  hip_st: {kind: angle, doc: "stance hip: stance femur relative to the torso"}
  knee_st: {kind: angle, doc: "stance knee: stance tibia relative to its femur"}
  hip_sw: {kind: angle, doc: "swing hip: swing femur relative to the torso"}
  knee_sw: {kind: angle, doc: "swing knee: swing tibia relative to its femur"}

points:
  foot_st: {at: [0, 0]}                                                       # the stance foot: the origin
  stance_knee: {from: foot_st, length: l_tibia, angle: th_torso + hip_st + knee_st}
  hip: {from: stance_knee, length: l_femur, angle: th_torso + hip_st}
  head: {from: hip, length: l_torso, angle: th_torso}
  swing_knee: {from: hip, length: -l_femur, angle: th_torso + hip_sw}
  foot_sw: {from: swing_knee, length: -l_tibia, angle: th_torso + hip_sw + knee_sw}

bodies:
  tibia_st: {mass: m_tibia, inertia: I_tibia, angle: th_torso + hip_st + knee_st,
             com: {from: stance_knee, length: -c_tibia, angle: th_torso + hip_st + knee_st}}
  femur_st: {mass: m_femur, inertia: I_femur, angle: th_torso + hip_st, com: {from: hip, length: -c_femur, angle: th_torso + hip_st}}
  torso: {mass: m_torso, inertia: I_torso, angle: th_torso, com: {from: hip, length: c_torso, angle: th_torso}}
  femur_sw: {mass: m_femur, inertia: I_femur, angle: th_torso + hip_sw, com: {from: hip, length: -c_femur, angle: th_torso + hip_sw}}
  tibia_sw: {mass: m_tibia, inertia: I_tibia, angle: th_torso + hip_sw + knee_sw,
             com: {from: swing_knee, length: -c_tibia, angle: th_torso + hip_sw + knee_sw}}

models:
  single_support:
    doc: "the stance foot pinned to the ground: the swing phase of a walk"
    coordinates: [th_torso, hip_st, knee_st, hip_sw, knee_sw]
    bodies: [tibia_st, femur_st, torso, femur_sw, tibia_sw]
  floating:
    doc: "single_support on a free base at the stance foot (base_x, base_y; no pitch: the torso's absolute angle turns the robot about its point foot), for simulation and impacts"
    base: foot_st
    base_pitch: false
    coordinates: [th_torso, hip_st, knee_st, hip_sw, knee_sw]
    bodies: [tibia_st, femur_st, torso, femur_sw, tibia_sw]

# Walking roles (docs/model_file.md).
contacts:
  foot_st: {point: foot_st, shape: point}
  foot_sw: {point: foot_sw, shape: point}
legs:                # at touch-down the swing leg becomes the stance leg
  stance: foot_st
  swing: foot_sw
  swap: {th_torso: th_torso, hip_st: hip_sw, knee_st: knee_sw, hip_sw: hip_st, knee_sw: knee_st}
actuated: [hip_st, knee_st, hip_sw, knee_sw]   # hips and knees; the point foot's ankle is passive
limits:              # the knees bend one way only
  knee_flexion_st: {holds: "knee_st >= 0", doc: stance knee}
  knee_flexion_sw: {holds: "knee_sw >= 0", doc: swing knee}
parameter_constraints:   # a parameter file must satisfy these
  c_tibia: {holds: "c_tibia <= l_tibia", doc: "the tibia's centre of mass lies on the tibia"}
  c_femur: {holds: "c_femur <= l_femur", doc: "the femur's centre of mass lies on the femur"}
