<mujoco model="nsamt">
  <compiler angle="radian"/>

  <option timestep="2e-05" impratio="4" gravity="0 0 0" integrator="implicitfast" cone="elliptic">
    <flag multiccd="disable"/>
  </option>

  <statistic extent="0.25" center="0 0 0"/>

  <visual>
    <global offwidth="1280" offheight="960"/>
  </visual>

  <asset>
    <material name="steel" rgba="0.62 0.64 0.68 1"/>
    <material name="sleeve" rgba="0.85 0.55 0.15 1"/>
    <material name="ring1" rgba="0.25 0.45 0.85 1"/>
    <material name="ring2" rgba="0.2 0.7 0.35 1"/>
    <material name="motor" rgba="0.35 0.35 0.4 1"/>
    <mesh name="sleeve_tooth" file="sleeve_tooth.stl"/>
    <mesh name="ring_tooth_roof" file="ring_tooth_roof.stl"/>
    <mesh name="ring_tooth_flank" file="ring_tooth_flank.stl"/>
  </asset>

  <worldbody>
    <body name="output_shaft">
      <inertial pos="0 0 0" mass="5" diaginertia="0.01 0.01 0.02"/>
      <joint name="output_shaft"/>
      <geom size="0.01 0.09" type="cylinder" contype="0" conaffinity="0" group="1" density="0" material="steel"/>
      <geom size="0.010400000000000001 0.004 0.0895" type="box" contype="0" conaffinity="0" group="1" density="0" material="steel"/>
      <body name="sleeve">
        <inertial pos="0 0 0" mass="0.5" diaginertia="0.000592 0.000592 0.001184"/>
        <joint name="sleeve" type="slide" solreflimit="-100000000 -10000" solimplimit="0.99 0.99" solreffriction="4e-05" solimpfriction="0.9999 0.9999" range="-0.004001110699893028 0.004001110699893028" frictionloss="5"/>
        <geom size="0.054 0.0048000000000000004" type="cylinder" contype="0" conaffinity="0" group="1" rgba="0.85 0.55 0.15 0.25" density="0" material="sleeve"/>
        <geom name="sleeve_tooth00" quat="0.9978589232386035 0 0 0.06540312923014306" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth01" quat="0.9807852804032304 0 0 0.19509032201612825" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth02" quat="0.9469301294951057 0 0 0.32143946530316153" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth03" quat="0.8968727415326884 0 0 0.44228869021900125" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth04" quat="0.8314696123025452 0 0 0.5555702330196022" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth05" quat="0.7518398074789774 0 0 0.6593458151000688" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth06" quat="0.6593458151000688 0 0 0.7518398074789774" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth07" quat="0.5555702330196023 0 0 0.8314696123025452" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth08" quat="0.44228869021900147 0 0 0.8968727415326883" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth09" quat="0.3214394653031617 0 0 0.9469301294951056" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth10" quat="0.19509032201612853 0 0 0.9807852804032304" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth11" quat="0.06540312923014327 0 0 0.9978589232386035" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth12" quat="-0.06540312923014292 0 0 0.9978589232386035" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth13" quat="-0.19509032201612797 0 0 0.9807852804032305" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth14" quat="-0.32143946530316136 0 0 0.9469301294951057" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth15" quat="-0.44228869021900113 0 0 0.8968727415326884" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth16" quat="-0.555570233019602 0 0 0.8314696123025455" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth17" quat="-0.6593458151000685 0 0 0.7518398074789777" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth18" quat="-0.7518398074789773 0 0 0.659345815100069" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth19" quat="-0.831469612302545 0 0 0.5555702330196025" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth20" quat="-0.8968727415326881 0 0 0.4422886902190017" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth21" quat="-0.9469301294951056 0 0 0.32143946530316175" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth22" quat="-0.9807852804032304 0 0 0.1950903220161286" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <geom name="sleeve_tooth23" quat="-0.9978589232386035 0 0 0.06540312923014356" type="mesh" conaffinity="0" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="sleeve" mesh="sleeve_tooth"/>
        <site name="sleeve_fork" size="0.003 0 0" pos="0 0.054 0"/>
      </body>
    </body>
    <body name="vehicle" pos="0 0 0.12">
      <inertial pos="0 0 0" mass="10" diaginertia="4.2 4.2 8.4"/>
      <joint name="vehicle"/>
      <geom size="0.01 0.02" type="cylinder" contype="0" conaffinity="0" group="1" density="0" material="steel"/>
      <geom size="0.010400000000000001 0.004 0.0205" type="box" contype="0" conaffinity="0" group="1" density="0" material="motor"/>
    </body>
    <body name="ring1">
      <inertial pos="0 0 -0.0205" mass="2" diaginertia="0.002 0.002 0.004"/>
      <joint name="ring1"/>
      <geom name="ring1_tooth00_roof" pos="0 0 -0.0145" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth00_flank" pos="0 0 -0.0145" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth01_roof" pos="0 0 -0.0145" quat="0.9914448613738104 0 0 0.13052619222005157" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth01_flank" pos="0 0 -0.0145" quat="0.9914448613738104 0 0 0.13052619222005157" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth02_roof" pos="0 0 -0.0145" quat="0.9659258262890683 0 0 0.25881904510252074" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth02_flank" pos="0 0 -0.0145" quat="0.9659258262890683 0 0 0.25881904510252074" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth03_roof" pos="0 0 -0.0145" quat="0.9238795325112867 0 0 0.3826834323650898" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth03_flank" pos="0 0 -0.0145" quat="0.9238795325112867 0 0 0.3826834323650898" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth04_roof" pos="0 0 -0.0145" quat="0.8660254037844387 0 0 0.49999999999999994" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth04_flank" pos="0 0 -0.0145" quat="0.8660254037844387 0 0 0.49999999999999994" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth05_roof" pos="0 0 -0.0145" quat="0.7933533402912353 0 0 0.6087614290087205" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth05_flank" pos="0 0 -0.0145" quat="0.7933533402912353 0 0 0.6087614290087205" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth06_roof" pos="0 0 -0.0145" quat="0.7071067811865476 0 0 0.7071067811865475" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth06_flank" pos="0 0 -0.0145" quat="0.7071067811865476 0 0 0.7071067811865475" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth07_roof" pos="0 0 -0.0145" quat="0.6087614290087207 0 0 0.7933533402912352" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth07_flank" pos="0 0 -0.0145" quat="0.6087614290087207 0 0 0.7933533402912352" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth08_roof" pos="0 0 -0.0145" quat="0.5000000000000001 0 0 0.8660254037844386" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth08_flank" pos="0 0 -0.0145" quat="0.5000000000000001 0 0 0.8660254037844386" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth09_roof" pos="0 0 -0.0145" quat="0.38268343236508984 0 0 0.9238795325112867" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth09_flank" pos="0 0 -0.0145" quat="0.38268343236508984 0 0 0.9238795325112867" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth10_roof" pos="0 0 -0.0145" quat="0.25881904510252096 0 0 0.9659258262890682" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth10_flank" pos="0 0 -0.0145" quat="0.25881904510252096 0 0 0.9659258262890682" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth11_roof" pos="0 0 -0.0145" quat="0.1305261922200517 0 0 0.9914448613738104" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth11_flank" pos="0 0 -0.0145" quat="0.1305261922200517 0 0 0.9914448613738104" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth12_roof" pos="0 0 -0.0145" quat="6.123233995736766e-17 0 0 1" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth12_flank" pos="0 0 -0.0145" quat="6.123233995736766e-17 0 0 1" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth13_roof" pos="0 0 -0.0145" quat="-0.13052619222005138 0 0 0.9914448613738105" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth13_flank" pos="0 0 -0.0145" quat="-0.13052619222005138 0 0 0.9914448613738105" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth14_roof" pos="0 0 -0.0145" quat="-0.25881904510252063 0 0 0.9659258262890683" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth14_flank" pos="0 0 -0.0145" quat="-0.25881904510252063 0 0 0.9659258262890683" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth15_roof" pos="0 0 -0.0145" quat="-0.3826834323650895 0 0 0.9238795325112868" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth15_flank" pos="0 0 -0.0145" quat="-0.3826834323650895 0 0 0.9238795325112868" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth16_roof" pos="0 0 -0.0145" quat="-0.4999999999999998 0 0 0.8660254037844387" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth16_flank" pos="0 0 -0.0145" quat="-0.4999999999999998 0 0 0.8660254037844387" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth17_roof" pos="0 0 -0.0145" quat="-0.6087614290087203 0 0 0.7933533402912354" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth17_flank" pos="0 0 -0.0145" quat="-0.6087614290087203 0 0 0.7933533402912354" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth18_roof" pos="0 0 -0.0145" quat="-0.7071067811865475 0 0 0.7071067811865476" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth18_flank" pos="0 0 -0.0145" quat="-0.7071067811865475 0 0 0.7071067811865476" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth19_roof" pos="0 0 -0.0145" quat="-0.793353340291235 0 0 0.6087614290087209" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth19_flank" pos="0 0 -0.0145" quat="-0.793353340291235 0 0 0.6087614290087209" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth20_roof" pos="0 0 -0.0145" quat="-0.8660254037844385 0 0 0.5000000000000003" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth20_flank" pos="0 0 -0.0145" quat="-0.8660254037844385 0 0 0.5000000000000003" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth21_roof" pos="0 0 -0.0145" quat="-0.9238795325112867 0 0 0.3826834323650899" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth21_flank" pos="0 0 -0.0145" quat="-0.9238795325112867 0 0 0.3826834323650899" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth22_roof" pos="0 0 -0.0145" quat="-0.9659258262890682 0 0 0.258819045102521" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth22_flank" pos="0 0 -0.0145" quat="-0.9659258262890682 0 0 0.258819045102521" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom name="ring1_tooth23_roof" pos="0 0 -0.0145" quat="-0.9914448613738104 0 0 0.130526192220052" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_roof"/>
      <geom name="ring1_tooth23_flank" pos="0 0 -0.0145" quat="-0.9914448613738104 0 0 0.130526192220052" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -2037.2169061390425" solimp="0.0001 0.0001" density="0" material="ring1" mesh="ring_tooth_flank"/>
      <geom size="0.064 0.006" pos="0 0 -0.0205" type="cylinder" contype="0" conaffinity="0" group="1" density="0" material="ring1"/>
    </body>
    <body name="ring2">
      <inertial pos="0 0 0.0205" mass="2" diaginertia="0.002 0.002 0.004"/>
      <joint name="ring2"/>
      <geom name="ring2_tooth00_roof" pos="0 0 0.0145" quat="0 1 0 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth00_flank" pos="0 0 0.0145" quat="0 1 0 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth01_roof" pos="0 0 0.0145" quat="0 0.9914448613738104 0.13052619222005157 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth01_flank" pos="0 0 0.0145" quat="0 0.9914448613738104 0.13052619222005157 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth02_roof" pos="0 0 0.0145" quat="0 0.9659258262890683 0.25881904510252074 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth02_flank" pos="0 0 0.0145" quat="0 0.9659258262890683 0.25881904510252074 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth03_roof" pos="0 0 0.0145" quat="0 0.9238795325112867 0.3826834323650898 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth03_flank" pos="0 0 0.0145" quat="0 0.9238795325112867 0.3826834323650898 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth04_roof" pos="0 0 0.0145" quat="0 0.8660254037844387 0.49999999999999994 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth04_flank" pos="0 0 0.0145" quat="0 0.8660254037844387 0.49999999999999994 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth05_roof" pos="0 0 0.0145" quat="0 0.7933533402912353 0.6087614290087205 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth05_flank" pos="0 0 0.0145" quat="0 0.7933533402912353 0.6087614290087205 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth06_roof" pos="0 0 0.0145" quat="0 0.7071067811865476 0.7071067811865475 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth06_flank" pos="0 0 0.0145" quat="0 0.7071067811865476 0.7071067811865475 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth07_roof" pos="0 0 0.0145" quat="0 0.6087614290087207 0.7933533402912352 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth07_flank" pos="0 0 0.0145" quat="0 0.6087614290087207 0.7933533402912352 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth08_roof" pos="0 0 0.0145" quat="0 0.5000000000000001 0.8660254037844386 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth08_flank" pos="0 0 0.0145" quat="0 0.5000000000000001 0.8660254037844386 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth09_roof" pos="0 0 0.0145" quat="0 0.38268343236508984 0.9238795325112867 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth09_flank" pos="0 0 0.0145" quat="0 0.38268343236508984 0.9238795325112867 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth10_roof" pos="0 0 0.0145" quat="0 0.25881904510252096 0.9659258262890682 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth10_flank" pos="0 0 0.0145" quat="0 0.25881904510252096 0.9659258262890682 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth11_roof" pos="0 0 0.0145" quat="0 0.1305261922200517 0.9914448613738104 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth11_flank" pos="0 0 0.0145" quat="0 0.1305261922200517 0.9914448613738104 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth12_roof" pos="0 0 0.0145" quat="0 6.123233995736766e-17 1 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth12_flank" pos="0 0 0.0145" quat="0 6.123233995736766e-17 1 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth13_roof" pos="0 0 0.0145" quat="-0 -0.13052619222005138 0.9914448613738105 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth13_flank" pos="0 0 0.0145" quat="-0 -0.13052619222005138 0.9914448613738105 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth14_roof" pos="0 0 0.0145" quat="-0 -0.25881904510252063 0.9659258262890683 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth14_flank" pos="0 0 0.0145" quat="-0 -0.25881904510252063 0.9659258262890683 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth15_roof" pos="0 0 0.0145" quat="-0 -0.3826834323650895 0.9238795325112868 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth15_flank" pos="0 0 0.0145" quat="-0 -0.3826834323650895 0.9238795325112868 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth16_roof" pos="0 0 0.0145" quat="-0 -0.4999999999999998 0.8660254037844387 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth16_flank" pos="0 0 0.0145" quat="-0 -0.4999999999999998 0.8660254037844387 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth17_roof" pos="0 0 0.0145" quat="-0 -0.6087614290087203 0.7933533402912354 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth17_flank" pos="0 0 0.0145" quat="-0 -0.6087614290087203 0.7933533402912354 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth18_roof" pos="0 0 0.0145" quat="-0 -0.7071067811865475 0.7071067811865476 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth18_flank" pos="0 0 0.0145" quat="-0 -0.7071067811865475 0.7071067811865476 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth19_roof" pos="0 0 0.0145" quat="-0 -0.793353340291235 0.6087614290087209 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth19_flank" pos="0 0 0.0145" quat="-0 -0.793353340291235 0.6087614290087209 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth20_roof" pos="0 0 0.0145" quat="-0 -0.8660254037844385 0.5000000000000003 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth20_flank" pos="0 0 0.0145" quat="-0 -0.8660254037844385 0.5000000000000003 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth21_roof" pos="0 0 0.0145" quat="-0 -0.9238795325112867 0.3826834323650899 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth21_flank" pos="0 0 0.0145" quat="-0 -0.9238795325112867 0.3826834323650899 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth22_roof" pos="0 0 0.0145" quat="-0 -0.9659258262890682 0.258819045102521 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth22_flank" pos="0 0 0.0145" quat="-0 -0.9659258262890682 0.258819045102521 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom name="ring2_tooth23_roof" pos="0 0 0.0145" quat="-0 -0.9914448613738104 0.130526192220052 0" type="mesh" contype="0" priority="1" friction="0.1 0 0" solref="-1388750 -138.875" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_roof"/>
      <geom name="ring2_tooth23_flank" pos="0 0 0.0145" quat="-0 -0.9914448613738104 0.130526192220052 0" type="mesh" contype="0" conaffinity="0" priority="1" friction="0.1 0 0" solref="-13332000 -1926.1943831789445" solimp="0.0001 0.0001" density="0" material="ring2" mesh="ring_tooth_flank"/>
      <geom size="0.064 0.006" pos="0 0 0.0205" type="cylinder" contype="0" conaffinity="0" group="1" density="0" material="ring2"/>
    </body>
    <body name="drive_motor" pos="0.16 0 0">
      <inertial pos="0 0 0" mass="10" diaginertia="0.0225 0.0225 0.045"/>
      <joint name="drive_motor"/>
      <geom size="0.06 0.05" type="cylinder" contype="0" conaffinity="0" group="1" density="0" material="motor"/>
      <geom size="0.058 0.006 0.0505" type="box" contype="0" conaffinity="0" group="1" density="0" material="steel"/>
    </body>
    <body name="shift_shaft" pos="0 0.074 0">
      <inertial pos="0 0 0" mass="0.2" diaginertia="1e-05 1e-05 1e-05"/>
      <joint name="shift_shaft" axis="-1 0 0"/>
      <geom size="0.003 0.01" pos="0 -0.01 0" quat="0.7071067811865476 -0.7071067811865475 0 0" type="capsule" contype="0" conaffinity="0" group="1" density="0" material="steel"/>
      <geom size="0.005 0.03" quat="0.7071067811865476 0 -0.7071067811865475 0" type="cylinder" contype="0" conaffinity="0" group="1" density="0" material="steel"/>
    </body>
  </worldbody>

  <contact>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring1_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -2037.2169061390425" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth00" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth01" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth02" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth03" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth04" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth05" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth06" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth07" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth08" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth09" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth10" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth11" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth12" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth13" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth14" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth15" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth16" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth17" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth18" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth19" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth20" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth21" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth22" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth00_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth01_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth02_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth03_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth04_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth05_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth06_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth07_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth08_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth09_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth10_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth11_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth12_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth13_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth14_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth15_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth16_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth17_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth18_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth19_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth20_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth21_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth22_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
    <pair geom1="sleeve_tooth23" geom2="ring2_tooth23_flank" friction="0.1 0.1 0 0 0" solref="-13332000 -1926.1943831789445" solreffriction="-0.16665 -86.79687499999999" solimp="0.0001 0.0001"/>
  </contact>

  <tendon>
    <fixed name="half_shaft" stiffness="760" damping="3.049875059598815" springlength="0">
      <joint joint="output_shaft" coef="1"/>
      <joint joint="vehicle" coef="-1"/>
    </fixed>
    <fixed name="fork" stiffness="500000" damping="50" springlength="0">
      <joint joint="sleeve" coef="1"/>
      <joint joint="shift_shaft" coef="-0.02"/>
    </fixed>
  </tendon>

  <equality>
    <joint name="gear1_mesh" joint1="ring1" joint2="drive_motor" polycoef="0 0.4 0 0 0" solref="8e-05" solimp="0.999 0.999"/>
    <joint name="gear2_mesh" joint1="ring2" joint2="drive_motor" polycoef="0 0.6666666666666666 0 0 0" solref="8e-05" solimp="0.999 0.999"/>
  </equality>

  <actuator>
    <general name="shift_motor" joint="shift_shaft" ctrlrange="-12 12" ctrllimited="true" actlimited="false" gear="20" damping="0.005" armature="0.0008" dyntype="dcmotor" dynprm="0.045957446808510646" actearly="true" actdim="1" gaintype="dcmotor" biastype="dcmotor" gainprm="0.47 0.04898979485566356"/>
    <general name="drive_motor" joint="drive_motor" ctrlrange="-250 250" ctrllimited="true" dyntype="filterexact" dynprm="0.002"/>
    <general name="road_load" joint="vehicle"/>
    <general name="sleeve_disturbance" joint="sleeve"/>
  </actuator>

  <sensor>
    <jointpos joint="output_shaft" name="output_shaft_pos"/>
    <jointvel joint="output_shaft" name="output_shaft_vel"/>
    <jointpos joint="sleeve" name="sleeve_pos"/>
    <jointvel joint="sleeve" name="sleeve_vel"/>
    <jointpos joint="ring1" name="ring1_pos"/>
    <jointvel joint="ring1" name="ring1_vel"/>
    <jointpos joint="ring2" name="ring2_pos"/>
    <jointvel joint="ring2" name="ring2_vel"/>
    <jointpos joint="drive_motor" name="drive_motor_pos"/>
    <jointvel joint="drive_motor" name="drive_motor_vel"/>
    <jointpos joint="shift_shaft" name="shift_shaft_pos"/>
    <jointvel joint="shift_shaft" name="shift_shaft_vel"/>
    <jointpos joint="vehicle" name="vehicle_pos"/>
    <jointvel joint="vehicle" name="vehicle_vel"/>

    <actuatorfrc actuator="shift_motor" name="shift_motor_force"/>

    <actuatorfrc actuator="drive_motor" name="drive_motor_torque"/>

    <tendonpos tendon="fork" name="fork_deflection"/>

    <tendonpos tendon="half_shaft" name="half_shaft_twist"/>
    <contact body1="ring1" body2="sleeve" data="found force torque pos" reduce="netforce" name="contact_ring1"/>
    <contact body1="ring1" body2="sleeve" num="8" data="found force pos normal tangent" reduce="maxforce" name="contacts_ring1"/>
    <contact body1="ring2" body2="sleeve" data="found force torque pos" reduce="netforce" name="contact_ring2"/>
    <contact body1="ring2" body2="sleeve" num="8" data="found force pos normal tangent" reduce="maxforce" name="contacts_ring2"/>
  </sensor>
</mujoco>
