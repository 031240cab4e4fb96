<?xml version="1.0"?>

<!--
  File:     PT6A.xml
  Author:   AeromatiC++ v 3.2.5

  See: http://wiki.flightgear.org/JSBSim_Engines#FGTurboprop

  Inputs:
    name:                   PT6A
    type:                   Turboprop Engine
    power:                  549.8 hp
    inlet temperature:      725.0 degrees C
    overall pressure ratio: 6.3:1

  Outputs:
    psfc:                   0.641 lbs/hr/hp
    engine weight:          298.2 lbs
    engine length:          4.6 ft
    engine diameter:        1.8 ft
-->

<turboprop_engine name="PT6A">
  <milthrust unit="LBS">       1231.6   </milthrust>
  <idlen1>                       60.0   </idlen1>
  <maxn1>                       100.0   </maxn1>
  <maxpower unit="HP">          549.8   </maxpower>
  <psfc unit="LBS/HR/HP">         0.641 </psfc>
  <n1idle_max_delay>              1     </n1idle_max_delay>
  <maxstartingtime>              20     </maxstartingtime>
  <startern1>                    20     </startern1>
  <ielumaxtorque unit="FT*LB"> 1303.7   </ielumaxtorque>
  <itt_delay>                     0.05  </itt_delay>
  <betarangeend>                 64     </betarangeend>
  <reversemaxpower>              60     </reversemaxpower>

  <function name="EnginePowerVC">
    <table>
      <description> Engine power, function of airspeed and pressure </description>
      <independentVar lookup="row">atmosphere/P-psf</independentVar>
      <independentVar lookup="column">velocities/ve-kts</independentVar>
      <tableData>
              0      50    100    150    200    250
        503   0.357  0.380  0.400  0.425  0.457  0.486
       1048   0.586  0.589  0.600  0.621  0.650  0.686
       1328   0.707  0.721  0.731  0.757  0.786  0.821
       1496   0.779  0.786  0.808  0.821  0.857  0.900
       1684   0.850  0.857  0.874  0.900  0.943  0.979
       1896   0.914  0.929  0.946  0.971  1      1.057
       2135   1      1.011  1.029  1.043  1.083  1.150
       2213   1.029  1.043  1.057  1.079  1.114  1.171
     </tableData>
   </table>
  </function>

  <table name="EnginePowerRPM_N1" type="internal">
    <description> Engine Power, function of RPM and N1 </description>
    <tableData>
              0       5       60      86      94      95      96      97      98      99     100     101
      0.0     0.0     0.4     0.4     0.4     0.4     0.4     0.4     0.4     0.4     0.4     0.4     0.4
    862.7     0.0     0.4    25.9   148.0   259.0   281.2   310.8   340.4   370.0   392.2   429.2   458.8
   1291.7     0.0     0.4    22.2   170.2   296.0   318.2   347.8   373.7   407.0   436.6   473.6   503.2
   1723.0     0.0     0.4     3.7   177.6   325.6   351.5   377.4   407.0   440.3   466.2   503.2   532.8
   2154.4     0.0     0.1     0.1   166.5   333.0   366.3   388.5   418.1   451.4   481.0   518.0   551.3
   2370.1     0.0     0.1     0.1   151.7   325.6   355.2   381.1   414.4   447.7   477.3   514.3   549.8
    </tableData>
  </table>

  <table name="ITT_N1" type="internal">
    <description> Inter-Turbine Temperature ITT [deg C] depending on N1 and engine run (0=off / 1=running) </description>
    <tableData>
              0     1
        0     0     0
       15   105.1   105.1
       60   188.5   546.7
       96   283.5   714.8
      100   294.4   790.2
    </tableData>
  </table>

  <table name="CombustionEfficiency_N1" type="internal">
    <description>Dependency of fuel efficiency coefficient on N1 (and RPM)</description>
    <tableData>
      90    0.1221
      91.2  0.2834
      92.2  0.5336
      93.4  0.7188
      94.1  0.7741
      95.2  0.8471
      96.5  0.9001
     100    1
      </tableData>
  </table>
</turboprop_engine>
