<?xml version="1.0"?>
<!-- RABBIT, the five-link point-foot biped (C. Chevallereau et al., "RABBIT: a testbed for
     advanced control theory", IEEE Control Systems Magazine 23(5), 2003), with the built robot's
     numbers as FROST's example five_link_walker.urdf gives them, and in its frames: the torso is
     the root; hips at its origin; each link along its frame's +z at zero angle (the legs point up
     there), turning about +y. Torso 12 kg, 0.63 m, 1.33 kg m^2, its centre of mass 0.24 m along;
     femur 6.8 kg, 0.4 m, 0.47 kg m^2, 0.11 m; tibia 3.2 kg, 0.4 m, 0.20 kg m^2, 0.24 m.
     Written here for bipedgen's URDF tests (tests/test_urdf_import.cpp). -->
<robot name="rabbit">
  <link name="torso">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="12"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="1.33" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="right_thigh">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.47" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="left_thigh">
    <inertial>
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <mass value="6.8"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.47" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="right_shin">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0"/>
    </inertial>
  </link>
  <link name="left_shin">
    <inertial>
      <origin xyz="0 0 0.24" rpy="0 0 0"/>
      <mass value="3.2"/>
      <inertia ixx="0" ixy="0" ixz="0" iyy="0.2" iyz="0" izz="0"/>
    </inertial>
  </link>
  <joint name="q1_right" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="torso"/>
    <child link="right_thigh"/>
  </joint>
  <joint name="q2_right" type="continuous">
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="right_thigh"/>
    <child link="right_shin"/>
  </joint>
  <joint name="q1_left" type="continuous">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="torso"/>
    <child link="left_thigh"/>
  </joint>
  <joint name="q2_left" type="continuous">
    <origin xyz="0 0 0.4" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <parent link="left_thigh"/>
    <child link="left_shin"/>
  </joint>
</robot>
