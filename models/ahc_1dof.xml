<!-- AHC-1DOF benchmark (docs/benchmark.md): a vessel on a prescribed heave joint, the inline
     compensating cylinder as a slide joint under it, and a 50 t payload. The cylinder joint axis
     points down, so qpos = x_p (extension pays line out) and payload heave = x_h - x_p + const.
     Gravity is on; the benchmark scenarios switch the payload weight off (plant.payload_weight).

     Everything below the two physical geoms ("hull", "module") is visual only (src/render/):
     massless geoms (mass="0", contype="0", conaffinity="0"), sites, cameras, lights, textures and
     the "sea" height field, whose elevation the renderer rewrites every frame. None of them enters
     the dynamics: the time series is byte-identical with and without them. -->
<mujoco model="ahc_1dof">
  <compiler angle="radian"/>
  <option timestep="0.001" gravity="0 0 -9.81" integrator="Euler">
    <flag contact="disable"/>
  </option>
  <!-- No contacts, limits or equality constraints: no step has a constraint row. MuJoCo's
       defaults (njmax 500, nconmax 100) size a 10 MB stack that every mj_makeData allocates and
       clears, 20 MB per sweep case; these bounds give 0.2 MB and change no result (a run that
       ever needed more would log MuJoCo's "constraint buffer full" warning as an event). -->
  <size njmax="64" nconmax="16"/>
  <!-- Fixed view statistics, so fog and clip distances do not depend on the visual geoms. -->
  <statistic extent="50" center="0 0 -14"/>
  <visual>
    <global offwidth="640" offheight="360" fovy="45"/>
    <quality shadowsize="2048" offsamples="0"/>
    <!-- Fog (used for the underwater camera) from 0.3 to 1.6 extents = 15 m to 80 m. -->
    <map fogstart="0.3" fogend="1.6" znear="0.02" zfar="20" shadowclip="1.5"/>
    <rgba fog="0.05 0.22 0.3 1" haze="0.62 0.72 0.82 1"/>
    <headlight ambient="0.32 0.34 0.36" diffuse="0.25 0.25 0.25" specular="0.05 0.05 0.05"/>
  </visual>
  <default>
    <default class="visual">
      <geom mass="0" contype="0" conaffinity="0" group="1"/>
    </default>
  </default>
  <asset>
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.64 0.76 0.88"
             rgb2="0.05 0.12 0.2" width="256" height="256"/>
    <texture name="sand" type="2d" builtin="checker" rgb1="0.56 0.51 0.4" rgb2="0.5 0.45 0.35"
             width="128" height="128"/>
    <material name="seabed" texture="sand" texrepeat="32 14" reflectance="0.15"/>
    <material name="water" rgba="0.12 0.42 0.6 0.32" specular="0.7" shininess="0.9"/>
    <material name="hull" rgba="0.16 0.23 0.36 1" specular="0.3"/>
    <material name="antifouling" rgba="0.58 0.12 0.1 1"/>
    <material name="deck" rgba="0.62 0.64 0.62 1"/>
    <material name="white" rgba="0.92 0.92 0.9 1" specular="0.3"/>
    <material name="glass" rgba="0.1 0.14 0.18 1" specular="0.8" shininess="0.9"/>
    <material name="crane" rgba="0.95 0.72 0.1 1" specular="0.4"/>
    <material name="steel" rgba="0.25 0.25 0.27 1" specular="0.5"/>
    <material name="rope" rgba="0.12 0.12 0.12 1"/>
    <material name="gauge_a" rgba="0.95 0.95 0.95 1"/>
    <material name="gauge_b" rgba="0.85 0.15 0.1 1"/>
    <!-- Sea surface: 160 m x 70 m, elevation -6 m .. +6 m (geom at z = -6, size z = 12), water
         column down to the seabed at -40 m. Rows run along y, columns along x (the wave travels
         along +x). -->
    <hfield name="sea" nrow="3" ncol="161" size="80 35 12 34.2"/>
  </asset>
  <custom>
    <text name="cylinder:plugin" data="hydraulic.cylinder"/>
    <text name="cylinder:joint" data="stroke"/>
    <text name="cylinder:payload_body" data="payload"/>
    <!-- 50 t steel module: 50000 kg / 7850 kg/m^3 = 6.4 m^3 displaced (buoyancy when weight on) -->
    <numeric name="cylinder:displaced_volume_m3" data="6.4"/>
  </custom>
  <worldbody>
    <light name="sun" directional="true" pos="-20 -30 60" dir="0.3 0.45 -1" castshadow="true"
           diffuse="0.75 0.74 0.7" specular="0.3 0.3 0.3"/>
    <light name="fill" directional="true" pos="20 30 40" dir="-0.3 -0.5 -1" castshadow="false"
           diffuse="0.25 0.27 0.3" specular="0 0 0"/>
    <camera name="wide" pos="-30 -64 9" xyaxes="0.9055 -0.4244 0 0.1102 0.2351 0.9657"/>
    <geom name="sea" class="visual" type="hfield" hfield="sea" pos="0 0 -6" material="water"/>
    <geom name="seabed" class="visual" type="box" size="80 35 1.5" pos="0 0 -41.5"
          material="seabed"/>
    <!-- World-fixed depth gauge beside the payload: 1 m bands from -30 m to -20 m. -->
    <geom name="gauge_post" class="visual" type="cylinder" fromto="-4 3 -40 -4 3 -30" size="0.12"
          material="steel"/>
    <geom class="visual" type="box" pos="-4 3 -29.5" size="0.16 0.16 0.5" material="gauge_a"/>
    <geom class="visual" type="box" pos="-4 3 -28.5" size="0.16 0.16 0.5" material="gauge_b"/>
    <geom class="visual" type="box" pos="-4 3 -27.5" size="0.16 0.16 0.5" material="gauge_a"/>
    <geom class="visual" type="box" pos="-4 3 -26.5" size="0.16 0.16 0.5" material="gauge_b"/>
    <geom class="visual" type="box" pos="-4 3 -25.5" size="0.16 0.16 0.5" material="gauge_a"/>
    <geom class="visual" type="box" pos="-4 3 -24.5" size="0.16 0.16 0.5" material="gauge_b"/>
    <geom class="visual" type="box" pos="-4 3 -23.5" size="0.16 0.16 0.5" material="gauge_a"/>
    <geom class="visual" type="box" pos="-4 3 -22.5" size="0.16 0.16 0.5" material="gauge_b"/>
    <geom class="visual" type="box" pos="-4 3 -21.5" size="0.16 0.16 0.5" material="gauge_a"/>
    <geom class="visual" type="box" pos="-4 3 -20.5" size="0.16 0.16 0.5" material="gauge_b"/>
    <body name="vessel" pos="0 0 0">
      <joint name="vessel_heave" type="slide" axis="0 0 1"/>
      <geom name="hull" type="box" size="10 4 1.5" mass="2e6" material="hull"/>
      <geom class="visual" type="box" size="10.02 4.02 0.5" pos="0 0 -1.02"
            material="antifouling"/>
      <geom class="visual" type="box" size="9.8 3.8 0.05" pos="0 0 1.55" material="deck"/>
      <geom class="visual" type="box" size="1.3 1.3 0.02" pos="0 0 1.61" material="steel"/>
      <!-- Deckhouse and bridge at the bow. -->
      <geom class="visual" type="box" size="1.8 3 1.4" pos="7.4 0 3" material="white"/>
      <geom class="visual" type="box" size="1.5 3.3 0.75" pos="7.6 0 5.15" material="white"/>
      <geom class="visual" type="box" size="1.52 3.32 0.28" pos="7.6 0 5.3" material="glass"/>
      <!-- A-frame over the moonpool, with the sheave the hoist line runs over. -->
      <geom class="visual" type="capsule" fromto="0 -3.4 1.6 0 -0.8 11.6" size="0.25"
            material="crane"/>
      <geom class="visual" type="capsule" fromto="0 3.4 1.6 0 0.8 11.6" size="0.25"
            material="crane"/>
      <geom class="visual" type="box" size="0.35 1.2 0.35" pos="0 0 11.9" material="crane"/>
      <geom class="visual" type="cylinder" fromto="-0.25 0 11.2 0.25 0 11.2" size="0.55"
            material="steel"/>
      <!-- Winch aft. -->
      <geom class="visual" type="cylinder" fromto="-5.5 -1.2 2.4 -5.5 1.2 2.4" size="0.75"
            material="antifouling"/>
      <geom class="visual" type="box" size="0.9 1.5 0.4" pos="-5.5 0 1.95" material="steel"/>
      <site name="line_top" pos="0 0 10.65" size="0.1" group="3"/>
      <camera name="deck" pos="-15 -15 9" xyaxes="0.7071 -0.7071 0 0.509 0.509 0.6941"/>
      <body name="payload" pos="0 0 -25">
        <joint name="stroke" type="slide" axis="0 0 -1"/>
        <geom name="module" type="box" size="2 2 1.6" mass="50000" rgba="0.9 0.6 0.1 1"/>
        <!-- Rigging: hook block and four slings to the module's corners. -->
        <geom class="visual" type="box" size="0.3 0.2 0.35" pos="0 0 4.85" material="steel"/>
        <geom class="visual" type="capsule" fromto="0 0 4.5 1.85 1.85 1.6" size="0.04"
              material="rope"/>
        <geom class="visual" type="capsule" fromto="0 0 4.5 -1.85 1.85 1.6" size="0.04"
              material="rope"/>
        <geom class="visual" type="capsule" fromto="0 0 4.5 1.85 -1.85 1.6" size="0.04"
              material="rope"/>
        <geom class="visual" type="capsule" fromto="0 0 4.5 -1.85 -1.85 1.6" size="0.04"
              material="rope"/>
        <site name="line_bottom" pos="0 0 5.2" size="0.1" group="3"/>
        <camera name="payload" mode="track" pos="-13 -15 1.5"
                xyaxes="0.7557 -0.6549 0 0.1294 0.1493 0.9803"/>
      </body>
    </body>
  </worldbody>
</mujoco>
