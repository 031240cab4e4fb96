<?xml version="1.0"?>
<!-- A c172-sized JSBSim model written by hand for tools/tests/test_jsbsim_compare.py: linear
     build-up coefficients (made-up round values, Cessna-172-like), the aerodynamic reference
     point 2.2 in aft of and 22.9 in above the CG, and one J85 turbine on a direct thruster
     off the CG and tilted (pitch 5 deg, yaw 2 deg), so that the test's analytic build-up checks
     axes, signs and the moment reference point of every load the harness reads. -->
<fdm_config name="analytic" version="2.0" release="ALPHA">
  <metrics>
    <wingarea unit="FT2"> 174 </wingarea>
    <wingspan unit="FT"> 35.8 </wingspan>
    <chord unit="FT"> 4.9 </chord>
    <location name="AERORP" unit="IN"> <x> 43.2 </x> <y> 0 </y> <z> 59.4 </z> </location>
    <location name="EYEPOINT" unit="IN"> <x> 37 </x> <y> -14 </y> <z> 48 </z> </location>
    <location name="VRP" unit="IN"> <x> 42.6 </x> <y> 0 </y> <z> 38.5 </z> </location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2"> 948 </ixx>
    <iyy unit="SLUG*FT2"> 1346 </iyy>
    <izz unit="SLUG*FT2"> 1967 </izz>
    <emptywt unit="LBS"> 2300 </emptywt>
    <location name="CG" unit="IN"> <x> 41 </x> <y> 0 </y> <z> 36.5 </z> </location>
  </mass_balance>
  <ground_reactions>
    <contact type="BOGEY" name="NOSE">
      <location unit="IN"> <x> -6.8 </x> <y> 0 </y> <z> -20 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 1800 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 600 </damping_coeff>
      <max_steer unit="DEG"> 10 </max_steer> <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="IN"> <x> 58.2 </x> <y> -43 </y> <z> -17.9 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 5400 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1600 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> LEFT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="IN"> <x> 58.2 </x> <y> 43 </y> <z> -17.9 </z> </location>
      <static_friction> 0.8 </static_friction> <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="LBS/FT"> 5400 </spring_coeff>
      <damping_coeff unit="LBS/FT/SEC"> 1600 </damping_coeff>
      <max_steer unit="DEG"> 0 </max_steer> <brake_group> RIGHT </brake_group>
      <retractable> 0 </retractable>
    </contact>
  </ground_reactions>
  <propulsion>
    <engine file="J85-GE-5">
      <feed>0</feed>
      <thruster file="direct">
        <location unit="IN"> <x> 10 </x> <y> 6 </y> <z> 30 </z> </location>
        <orient unit="DEG"> <roll> 0 </roll> <pitch> 5 </pitch> <yaw> 2 </yaw> </orient>
      </thruster>
    </engine>
    <tank type="FUEL" number="0">
      <location unit="IN"> <x> 41 </x> <y> 0 </y> <z> 36.5 </z> </location>
      <capacity unit="LBS"> 400 </capacity>
      <contents unit="LBS"> 300 </contents>
    </tank>
  </propulsion>
  <flight_control name="analytic">
    <channel name="Pitch">
      <aerosurface_scale name="Elevator Control">
        <input>fcs/elevator-cmd-norm</input>
        <range> <min>-0.4</min> <max>0.3</max> </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
    </channel>
    <channel name="Roll">
      <aerosurface_scale name="Left Aileron Control">
        <input>fcs/aileron-cmd-norm</input>
        <range> <min>-0.3</min> <max>0.3</max> </range>
        <output>fcs/left-aileron-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Right Aileron Control">
        <input>fcs/aileron-cmd-norm</input>
        <range> <min>-0.3</min> <max>0.3</max> </range>
        <gain>-1</gain>
        <output>fcs/right-aileron-pos-rad</output>
      </aerosurface_scale>
    </channel>
    <channel name="Yaw">
      <aerosurface_scale name="Rudder Control">
        <input>fcs/rudder-cmd-norm</input>
        <range> <min>-0.4</min> <max>0.4</max> </range>
        <output>fcs/rudder-pos-rad</output>
      </aerosurface_scale>
    </channel>
  </flight_control>
  <aerodynamics>
    <axis name="LIFT">
      <function name="aero/force/lift">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <value>0.3</value>
            <product> <value>5.1</value> <property>aero/alpha-rad</property> </product>
            <product> <value>3.9</value> <property>aero/ci2vel</property>
                      <property>velocities/q-aero-rad_sec</property> </product>
            <product> <value>0.43</value> <property>fcs/elevator-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/drag">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <value>0.03</value>
            <product> <value>0.054</value> <property>aero/cl-squared</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/side">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <sum>
            <product> <value>-0.31</value> <property>aero/beta-rad</property> </product>
            <product> <value>0.19</value> <property>fcs/rudder-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/roll">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <product> <value>-0.089</value> <property>aero/beta-rad</property> </product>
            <product> <value>-0.47</value> <property>aero/bi2vel</property>
                      <property>velocities/p-aero-rad_sec</property> </product>
            <product> <value>0.178</value> <property>fcs/left-aileron-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/pitch">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <sum>
            <value>-0.015</value>
            <product> <value>-0.89</value> <property>aero/alpha-rad</property> </product>
            <product> <value>-12.4</value> <property>aero/ci2vel</property>
                      <property>velocities/q-aero-rad_sec</property> </product>
            <product> <value>-5.2</value> <property>aero/ci2vel</property>
                      <property>aero/alphadot-rad_sec</property> </product>
            <product> <value>-1.28</value> <property>fcs/elevator-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/yaw">
        <product>
          <property>aero/qbar-psf</property> <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <product> <value>0.065</value> <property>aero/beta-rad</property> </product>
            <product> <value>-0.099</value> <property>aero/bi2vel</property>
                      <property>velocities/r-aero-rad_sec</property> </product>
            <product> <value>-0.0657</value> <property>fcs/rudder-pos-rad</property> </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
