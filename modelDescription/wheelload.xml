<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="wheelload" guid="{a5388167-1bfe-7a34-a5ba-b0ab19a121f3}" description="C-segment hatchback (wheelload default): full-vehicle wheel-centre loads (wheelload)" author="wheelload" version="0.1.0" generationTool="wheelload 0.1.0" generationDateAndTime="2026-01-01T00:00:00Z" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="wheelload" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/m">
      <BaseUnit m="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad3">
      <BaseUnit kg="1" m="2" s="-2" rad="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="N/m3">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="Nm">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Nm s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="Nm/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="Ns/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="m/m">
      <BaseUnit/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/N">
      <BaseUnit kg="-1" m="-1" s="2" rad="1"/>
    </Unit>
    <Unit name="rad/Nm">
      <BaseUnit kg="-1" m="-2" s="2" rad="1"/>
    </Unit>
    <Unit name="rad/m">
      <BaseUnit m="-1" rad="1"/>
    </Unit>
    <Unit name="rad/m2">
      <BaseUnit m="-2" rad="1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Calls that return fmi2Error or fmi2Fatal: the reason (always reported)"/>
    <Category name="logStatusWarning" description="fmi2Warning, and fmi2Discard (a step the model could not complete; always reported)"/>
    <Category name="logEvents" description="Life cycle: instantiation, experiment set-up, initialisation, termination, reset, FMU state get/set"/>
    <Category name="logAll" description="Everything, including a trace of every step and set call"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.0025"/>
  <ModelVariables>
    <ScalarVariable name="body.wheelbase" valueReference="0" description="wheelbase, front to rear axle at design" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="20.0" nominal="2.65" start="2.65"/>
    </ScalarVariable>
    <ScalarVariable name="body.mass" valueReference="1" description="sprung mass (body, without the four unsprung corner masses)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="50.0" max="50000.0" nominal="1350.0" start="1350.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.cg_to_front_axle" valueReference="2" description="longitudinal distance from the front axle to the sprung-mass CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="10.0" nominal="1.0404" start="1.0404"/>
    </ScalarVariable>
    <ScalarVariable name="body.cg_lateral" valueReference="3" description="lateral offset of the sprung-mass CG, + left" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.5" max="0.5" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.cg_height" valueReference="4" description="height of the sprung-mass CG above flat ground at design ride height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.1" max="3.0" nominal="0.55" start="0.55"/>
    </ScalarVariable>
    <ScalarVariable name="body.ixx" valueReference="5" description="sprung-mass roll inertia about its CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="1.0" max="1000000.0" nominal="500.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.iyy" valueReference="6" description="sprung-mass pitch inertia about its CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="1.0" max="1000000.0" nominal="2150.0" start="2150.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.izz" valueReference="7" description="sprung-mass yaw inertia about its CG" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="1.0" max="1000000.0" nominal="2400.0" start="2400.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.ixz" valueReference="8" description="sprung-mass roll-yaw product of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="-100000.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.aero.enabled" valueReference="9" description="apply aerodynamic drag" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="body.aero.drag_area" valueReference="10" description="drag coefficient times frontal area c_d A (0.30 x 2.2 m2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.0" max="20.0" nominal="0.66" start="0.66"/>
    </ScalarVariable>
    <ScalarVariable name="body.aero.air_density" valueReference="11" description="air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" min="0.5" max="1.5" nominal="1.2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.track" valueReference="12" description="track width at the contact patches at design" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="3.0" nominal="1.55" start="1.55"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.unsprung_mass" valueReference="13" description="unsprung mass per corner (wheel, tyre, hub, brake, knuckle, share of links)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="1000.0" nominal="38.0" start="38.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.wheel_mass" valueReference="14" description="rim and tyre mass outboard of a hub wheel-force transducer (part of the unsprung mass; its inertia is removed from the wheel-centre loads as a WFT does)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="500.0" nominal="20.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.wheel_spin_inertia" valueReference="15" description="spin inertia of rim and tyre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.01" max="100.0" nominal="0.85" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.hub_spin_inertia" valueReference="16" description="spin inertia of hub, brake disc and drive shaft share" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.0" max="100.0" nominal="0.15" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.spring.rate" valueReference="17" description="linear spring rate k1 at the spring (wheel rate = k1 MR^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="10000000.0" nominal="26600.0" start="26600.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.spring.quadratic" valueReference="18" description="quadratic rate k2 (progressive spring) at the spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.spring.cubic" valueReference="19" description="cubic rate k3 at the spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.spring.motion_ratio" valueReference="20" description="spring deflection per unit wheel travel at design" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.05" max="2.0" nominal="0.95" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.spring.motion_ratio_slope" valueReference="21" description="change of the spring motion ratio per unit wheel travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.motion_ratio" valueReference="22" description="damper velocity per unit wheel velocity" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.05" max="2.0" nominal="0.95" start="0.95"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[1]" valueReference="23" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="1.0" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[2]" valueReference="24" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.3" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[3]" valueReference="25" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.1" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[4]" valueReference="26" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[5]" valueReference="27" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[6]" valueReference="28" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.3" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.velocity[7]" valueReference="29" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[1]" valueReference="30" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="2100.0" start="-2100.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[2]" valueReference="31" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="1050.0" start="-1050.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[3]" valueReference="32" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="500.0" start="-500.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[4]" valueReference="33" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[5]" valueReference="34" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="220.0" start="220.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[6]" valueReference="35" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="420.0" start="420.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.damper.force[7]" valueReference="36" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="850.0" start="850.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.anti_roll_bar_rate" valueReference="37" description="anti-roll bar rate at the wheel: force on each wheel per unit travel difference left-right (roll stiffness = rate·t², 550 Nm/deg front)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000.0" nominal="13100.0" start="13100.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.static_toe" valueReference="38" description="toe at design, toe-in +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.1" max="0.1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.toe_gradient" valueReference="39" description="bump steer: toe change per wheel travel, toe-in +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-2.0" max="2.0" nominal="0.035" start="-0.035"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.toe_curvature" valueReference="40" description="quadratic term of the bump-steer curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.static_camber" valueReference="41" description="camber at design, top-out +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.1" max="0.1" nominal="0.0087" start="-0.0087"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.camber_gradient" valueReference="42" description="bump camber: camber change per wheel travel, top-out +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-3.0" max="3.0" nominal="0.26" start="-0.26"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.camber_curvature" valueReference="43" description="quadratic term of the bump-camber curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.half_track_gradient" valueReference="44" description="half-track change at the contact patch per travel, outward + (sets the roll-centre height (t/2)·gradient and jacking)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/m" min="-1.0" max="1.0" nominal="0.1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.half_track_curvature" valueReference="45" description="quadratic term of the half-track curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.recession_gradient" valueReference="46" description="wheel-centre longitudinal displacement per travel, forward + (drive anti-squat/anti-lift for inboard drive)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/m" min="-1.0" max="1.0" nominal="0.05" start="-0.05"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.recession_curvature" valueReference="47" description="quadratic term of the wheel-recession curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.kinematics.spin_gradient" valueReference="48" description="wheel-carrier pitch rotation per travel, ISO +y (caster change); with recession it sets the brake anti-dive/anti-lift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-5.0" max="5.0" nominal="0.3" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.compliance.toe_per_lateral_force" valueReference="49" description="toe change per lateral force towards the vehicle centre, toe-in + (front: toe-out, 0.1 deg/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/N" min="-0.0001" max="0.0001" nominal="1.75e-6" start="-1.75e-6"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.compliance.toe_per_longitudinal_force" valueReference="50" description="toe change per longitudinal force Fx, toe-in + (braking Fx &lt; 0 gives toe-in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/N" min="-0.0001" max="0.0001" nominal="8.7e-7" start="-8.7e-7"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.compliance.steer_per_aligning_torque" valueReference="51" description="steer of the wheel about z per aligning torque Mz, in the sense of Mz (bushings only; the steering column is modelled separately)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/Nm" min="-0.001" max="0.001" nominal="8.7e-6" start="8.7e-6"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.compliance.camber_per_lateral_force" valueReference="52" description="camber change per lateral force towards the vehicle centre, top-out + (0.3 deg/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/N" min="-0.0001" max="0.0001" nominal="5.2e-6" start="5.2e-6"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.compliance.lateral_per_lateral_force" valueReference="53" description="wheel-centre displacement towards the centre per lateral force towards the centre (0.5 mm/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/N" min="0.0" max="0.0001" nominal="5e-7" start="5e-7"/>
    </ScalarVariable>
    <ScalarVariable name="axle.front.compliance.longitudinal_per_longitudinal_force" valueReference="54" description="wheel-centre longitudinal displacement per Fx (2 mm/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/N" min="0.0" max="0.0001" nominal="2e-6" start="2e-6"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.track" valueReference="55" description="track width at the contact patches at design" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.5" max="3.0" nominal="1.53" start="1.53"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.unsprung_mass" valueReference="56" description="unsprung mass per corner (wheel, tyre, hub, brake, knuckle, share of links)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="1.0" max="1000.0" nominal="32.0" start="32.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.wheel_mass" valueReference="57" description="rim and tyre mass outboard of a hub wheel-force transducer (part of the unsprung mass; its inertia is removed from the wheel-centre loads as a WFT does)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.0" max="500.0" nominal="20.0" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.wheel_spin_inertia" valueReference="58" description="spin inertia of rim and tyre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.01" max="100.0" nominal="0.85" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.hub_spin_inertia" valueReference="59" description="spin inertia of hub, brake disc and drive shaft share" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.0" max="100.0" nominal="0.15" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.spring.rate" valueReference="60" description="linear spring rate k1 at the spring (wheel rate = k1 MR^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="1.0" max="10000000.0" nominal="47300.0" start="47300.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.spring.quadratic" valueReference="61" description="quadratic rate k2 (progressive spring) at the spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m2" min="-1000000000.0" max="1000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.spring.cubic" valueReference="62" description="cubic rate k3 at the spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.spring.motion_ratio" valueReference="63" description="spring deflection per unit wheel travel at design" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.05" max="2.0" nominal="0.65" start="0.65"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.spring.motion_ratio_slope" valueReference="64" description="change of the spring motion ratio per unit wheel travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.motion_ratio" valueReference="65" description="damper velocity per unit wheel velocity" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.05" max="2.0" nominal="0.85" start="0.85"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[1]" valueReference="66" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="1.0" start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[2]" valueReference="67" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.3" start="-0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[3]" valueReference="68" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.1" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[4]" valueReference="69" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[5]" valueReference="70" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[6]" valueReference="71" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="0.3" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.velocity[7]" valueReference="72" description="damper velocity points, compression + (rising)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="-20.0" max="20.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[1]" valueReference="73" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="2300.0" start="-2300.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[2]" valueReference="74" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="1150.0" start="-1150.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[3]" valueReference="75" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="550.0" start="-550.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[4]" valueReference="76" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[5]" valueReference="77" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="240.0" start="240.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[6]" valueReference="78" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="460.0" start="460.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.damper.force[7]" valueReference="79" description="damper force at the velocity points, + resists compression" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="-1000000.0" max="1000000.0" nominal="930.0" start="930.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.anti_roll_bar_rate" valueReference="80" description="anti-roll bar rate at the wheel: force on each wheel per unit travel difference left-right (roll stiffness = rate·t², 550 Nm/deg front)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="10000000.0" nominal="4900.0" start="4900.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.static_toe" valueReference="81" description="toe at design, toe-in +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.1" max="0.1" nominal="0.0017" start="0.0017"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.toe_gradient" valueReference="82" description="bump steer: toe change per wheel travel, toe-in +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-2.0" max="2.0" nominal="0.017" start="0.017"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.toe_curvature" valueReference="83" description="quadratic term of the bump-steer curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.static_camber" valueReference="84" description="camber at design, top-out +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.1" max="0.1" nominal="0.0175" start="-0.0175"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.camber_gradient" valueReference="85" description="bump camber: camber change per wheel travel, top-out +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-3.0" max="3.0" nominal="0.05" start="-0.05"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.camber_curvature" valueReference="86" description="quadratic term of the bump-camber curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m2" min="-100.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.half_track_gradient" valueReference="87" description="half-track change at the contact patch per travel, outward + (sets the roll-centre height (t/2)·gradient and jacking)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/m" min="-1.0" max="1.0" nominal="0.2" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.half_track_curvature" valueReference="88" description="quadratic term of the half-track curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.recession_gradient" valueReference="89" description="wheel-centre longitudinal displacement per travel, forward + (drive anti-squat/anti-lift for inboard drive)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/m" min="-1.0" max="1.0" nominal="0.15" start="-0.15"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.recession_curvature" valueReference="90" description="quadratic term of the wheel-recession curve" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/m" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.kinematics.spin_gradient" valueReference="91" description="wheel-carrier pitch rotation per travel, ISO +y (caster change); with recession it sets the brake anti-dive/anti-lift" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="-5.0" max="5.0" nominal="0.3" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.compliance.toe_per_lateral_force" valueReference="92" description="toe change per lateral force towards the vehicle centre, toe-in + (front: toe-out, 0.1 deg/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/N" min="-0.0001" max="0.0001" nominal="8.7e-7" start="8.7e-7"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.compliance.toe_per_longitudinal_force" valueReference="93" description="toe change per longitudinal force Fx, toe-in + (braking Fx &lt; 0 gives toe-in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/N" min="-0.0001" max="0.0001" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.compliance.steer_per_aligning_torque" valueReference="94" description="steer of the wheel about z per aligning torque Mz, in the sense of Mz (bushings only; the steering column is modelled separately)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/Nm" min="-0.001" max="0.001" nominal="3.5e-6" start="3.5e-6"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.compliance.camber_per_lateral_force" valueReference="95" description="camber change per lateral force towards the vehicle centre, top-out + (0.3 deg/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/N" min="-0.0001" max="0.0001" nominal="5.2e-6" start="5.2e-6"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.compliance.lateral_per_lateral_force" valueReference="96" description="wheel-centre displacement towards the centre per lateral force towards the centre (0.5 mm/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/N" min="0.0" max="0.0001" nominal="6e-7" start="6e-7"/>
    </ScalarVariable>
    <ScalarVariable name="axle.rear.compliance.longitudinal_per_longitudinal_force" valueReference="97" description="wheel-centre longitudinal displacement per Fx (2 mm/kN)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/N" min="0.0" max="0.0001" nominal="4e-6" start="4e-6"/>
    </ScalarVariable>
    <ScalarVariable name="steering.pinion_radius" valueReference="98" description="pinion pitch radius r_p (C-factor 2π r_p = 53 mm/rev)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.001" max="0.1" nominal="0.0085" start="0.0085"/>
    </ScalarVariable>
    <ScalarVariable name="steering.steer_gain" valueReference="99" description="road-wheel angle per rack travel at centre g1 (1/steering-arm length; i_s = 1/(g1 r_p) = 15)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m" min="0.1" max="100.0" nominal="7.84" start="7.84"/>
    </ScalarVariable>
    <ScalarVariable name="steering.ackermann" valueReference="100" description="quadratic term g2 of the steer curve: the inner wheel steers more for g2 &gt; 0" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/m2" min="-1000.0" max="1000.0" nominal="10.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_mass" valueReference="101" description="rack and tie-rod mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.1" max="100.0" nominal="4.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering.kingpin_inertia" valueReference="102" description="inertia of wheel and knuckle about the kingpin axis, per side" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.0" max="50.0" nominal="1.2" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="steering.rack_damping" valueReference="103" description="viscous damping of the rack (seals, gear)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ns/m" min="0.0" max="1000000.0" nominal="600.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering.torsion_bar_rate" valueReference="104" description="column torsion-bar stiffness k_tb (2 Nm/deg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Nm/rad" min="1.0" max="100000.0" nominal="115.0" start="115.0"/>
    </ScalarVariable>
    <ScalarVariable name="steering.torsion_bar_damping" valueReference="105" description="column torsion-bar damping c_tb" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Nm s/rad" min="0.0" max="100.0" nominal="0.2" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="steering.wheel_inertia" valueReference="106" description="steering-wheel inertia J_sw (torque input only)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.001" max="10.0" nominal="0.04" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="steering.caster" valueReference="107" description="caster angle of the kingpin axis (top rearward +)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.5" max="0.5" nominal="0.087" start="0.087"/>
    </ScalarVariable>
    <ScalarVariable name="steering.kingpin_inclination" valueReference="108" description="kingpin inclination (top inward +)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="-0.5" max="0.5" nominal="0.21" start="0.21"/>
    </ScalarVariable>
    <ScalarVariable name="steering.scrub_radius" valueReference="109" description="kingpin ground point inboard of the contact centre +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.2" max="0.2" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="steering.caster_trail" valueReference="110" description="kingpin ground point ahead of the contact centre +" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="-0.2" max="0.2" nominal="0.02" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="driveline.front_drive_share" valueReference="111" description="share of the drive torque on the front axle (1 = front-wheel drive, 0 = rear, between = AWD)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="driveline.front_brake_share" valueReference="112" description="share of the brake torque on the front axle" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.7" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="driveline.max_drive_torque" valueReference="113" description="largest total drive torque at the wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Nm" min="0.0" max="100000.0" nominal="3500.0" start="3500.0"/>
    </ScalarVariable>
    <ScalarVariable name="driveline.max_brake_torque" valueReference="114" description="largest total brake torque at the wheels" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Nm" min="0.0" max="100000.0" nominal="10000.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="driveline.brake_hold_time" valueReference="115" description="time constant τ with which a braked wheel is brought to rest once the brake can hold it (stick; rate 1/τ)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.001" max="1.0" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="tire.rolling_radius_ratio" valueReference="116" description="scale on the effective rolling radius of the tyre file (calibration)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.5" max="1.5" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.vertical_damping_scale" valueReference="117" description="scale on the tyre file&apos;s vertical damping" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.vertical_stiffness_scale" valueReference="118" description="scale on the tyre file&apos;s vertical stiffness (on its LCZ; calibration, e.g. a rig tyre at another pressure than the file&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.3" max="3.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.low_speed" valueReference="119" description="speed below which slip damping is blended in (VXLOW idea of MF 6.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.05" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.low_speed_damping" valueReference="120" description="slip damping at standstill: force per slip velocity, fading to zero at low_speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Ns/m" min="0.0" max="100000.0" nominal="770.0" start="770.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.enveloping.enabled" valueReference="121" description="feel the road through tandem elliptical cams instead of the point under the wheel centre" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="tire.enveloping.length" valueReference="122" description="cam half-length a_e over the unloaded radius (ELLIPS_LENGTH)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.enveloping.height" valueReference="123" description="cam half-height b_e over the unloaded radius (ELLIPS_HEIGHT)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.1" max="2.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.enveloping.order" valueReference="124" description="cam contour exponent c_e (ELLIPS_ORDER)" causality="parameter" variability="fixed" initial="exact">
      <Real min="1.0" max="10.0" nominal="1.8" start="1.8"/>
    </ScalarVariable>
    <ScalarVariable name="tire.enveloping.shift" valueReference="125" description="half cam spacing l_s over the static half contact length (ELLIPS_SHIFT)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="2.0" nominal="0.8" start="0.8"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.enabled" valueReference="126" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.amplitude" valueReference="127" description="scale on the friction force (0 = no friction)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.lugre.coulomb" valueReference="128" description="sliding (Coulomb) friction Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" nominal="120.0" start="120.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.lugre.stiction" valueReference="129" description="break-away (static) friction Fs &gt;= Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" nominal="150.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.lugre.stribeck_velocity" valueReference="130" description="Stribeck velocity vs over which Fs falls to Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-5" max="1.0" nominal="0.005" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.lugre.presliding" valueReference="131" description="pre-sliding deflection Fs/σ0 (0.05–0.5 mm for struts)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="0.01" nominal="0.0002" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="effects.strut_friction.lugre.viscous" valueReference="132" description="viscous friction σ2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.enabled" valueReference="133" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.amplitude" valueReference="134" description="scale on the stop forces (0 = no stops)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.jounce_clearance" valueReference="135" description="free wheel travel before the bumper touches" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" nominal="0.06" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.compression[1]" valueReference="136" description="bumper compression points (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.compression[2]" valueReference="137" description="bumper compression points (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" nominal="0.005" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.compression[3]" valueReference="138" description="bumper compression points (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.compression[4]" valueReference="139" description="bumper compression points (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" nominal="0.015" start="0.015"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.compression[5]" valueReference="140" description="bumper compression points (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" nominal="0.025" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.force[1]" valueReference="141" description="bumper force at the compression points (docs/physics.md §3.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.force[2]" valueReference="142" description="bumper force at the compression points (docs/physics.md §3.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" nominal="500.0" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.force[3]" valueReference="143" description="bumper force at the compression points (docs/physics.md §3.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" nominal="1500.0" start="1500.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.force[4]" valueReference="144" description="bumper force at the compression points (docs/physics.md §3.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" nominal="4000.0" start="4000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.force[5]" valueReference="145" description="bumper force at the compression points (docs/physics.md §3.1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="1000000.0" nominal="10000.0" start="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.hysteresis" valueReference="146" description="half relative loop height η: loading ×(1+η), unloading ×(1−η)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="0.9" nominal="0.15" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.hysteresis_velocity" valueReference="147" description="compression rate over which the branch changes" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0001" max="1.0" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.rebound_clearance" valueReference="148" description="free rebound travel before the rebound stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.5" nominal="0.08" start="0.08"/>
    </ScalarVariable>
    <ScalarVariable name="effects.bump_stop.stop.rebound_rate" valueReference="149" description="rebound stop stiffness" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="0.0" max="100000000.0" nominal="200000.0" start="200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.damper_asymmetry.enabled" valueReference="150" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.damper_asymmetry.amplitude" valueReference="151" description="extra compression damping Δc at the damper, F = Δc·max(v, 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" min="-10000.0" max="10000.0" nominal="600.0" start="600.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.top_mount.enabled" valueReference="152" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.top_mount.amplitude" valueReference="153" description="scale on the mount&apos;s compliance (0 = rigid mount)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.top_mount.mount.stiffness" valueReference="154" description="axial stiffness k_t of the damper-path mount (1.2 kN/mm)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="1000000000.0" nominal="1200000.0" start="1200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.top_mount.mount.damping" valueReference="155" description="axial damping c_t of the mount (rubber loss)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" min="1.0" max="100000.0" nominal="300.0" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.top_mount.mount.clearance" valueReference="156" description="total axial free play g of the damper path (worn bushing, loose mount): no force while |s| &lt; g/2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.02" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.top_mount.mount.carries_spring" valueReference="157" description="the mount carries the spring as well (a MacPherson strut&apos;s top mount): spring and damper act through it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.tire_relaxation.enabled" valueReference="158" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.tire_relaxation.amplitude" valueReference="159" description="exponent a of sigma = sigma_nom (sigma(Fz)/sigma_nom)^a: 0 the nominal-load lengths, 1 the tyre file&apos;s load-dependent lengths" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.enabled" valueReference="160" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.amplitude" valueReference="161" description="scale on the friction torque" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.lugre.coulomb" valueReference="162" description="sliding (Coulomb) friction Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" nominal="3.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.lugre.stiction" valueReference="163" description="break-away (static) friction Fs &gt;= Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" nominal="4.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.lugre.stribeck_velocity" valueReference="164" description="Stribeck velocity vs over which Fs falls to Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-5" max="1.0" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.lugre.presliding" valueReference="165" description="pre-sliding deflection Fs/σ0 (0.05–0.5 mm for struts)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="0.01" nominal="0.0005" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kingpin_friction.lugre.viscous" valueReference="166" description="viscous friction σ2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.enabled" valueReference="167" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.amplitude" valueReference="168" description="scale on the friction force" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.lugre.coulomb" valueReference="169" description="sliding (Coulomb) friction Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" nominal="150.0" start="150.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.lugre.stiction" valueReference="170" description="break-away (static) friction Fs &gt;= Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="100000.0" nominal="200.0" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.lugre.stribeck_velocity" valueReference="171" description="Stribeck velocity vs over which Fs falls to Fc" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="1e-5" max="1.0" nominal="0.002" start="0.002"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.lugre.presliding" valueReference="172" description="pre-sliding deflection Fs/σ0 (0.05–0.5 mm for struts)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-6" max="0.01" nominal="5e-5" start="5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="effects.rack_friction.lugre.viscous" valueReference="173" description="viscous friction σ2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" min="0.0" max="100000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.enabled" valueReference="174" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.amplitude" valueReference="175" description="scale on the assist torque" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.dead_band" valueReference="176" description="torsion-bar torque below which there is no assist (T0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="10.0" nominal="0.3" start="0.3"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.boost_gain" valueReference="177" description="boost slope k beyond the dead band (assist Nm per torsion-bar Nm at G = 1)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="50.0" nominal="2.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.max_torque" valueReference="178" description="largest assist torque at the pinion" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="500.0" nominal="60.0" start="60.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.gain_parking" valueReference="179" description="speed gain at standstill G0" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="20.0" nominal="3.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.gain_high_speed" valueReference="180" description="speed gain at high speed G∞" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="20.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.half_gain_speed" valueReference="181" description="speed at which the gain is halfway (v½)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.1" max="100.0" nominal="15.0" start="15.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.motor_lag" valueReference="182" description="actuator time constant τ: the EPS motor&apos;s (5–20 ms) or the hydraulics&apos;" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0.0001" max="1.0" nominal="0.01" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.active_damping" valueReference="183" description="active damping on the pinion speed; it must exceed G k k_tb τ or the lagged assist destabilises the rack" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m s/rad" min="0.0" max="100.0" nominal="5.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.hydraulic" valueReference="184" description="hydraulic rotary valve (HPS) instead of the EPS boost curve: assist force A_p Δp(T_tb) at the rack, no speed gain" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_torque[1]" valueReference="185" description="torsion-bar torques of the valve curve (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_torque[2]" valueReference="186" description="torsion-bar torques of the valve curve (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="50.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_torque[3]" valueReference="187" description="torsion-bar torques of the valve curve (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="50.0" nominal="2.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_torque[4]" valueReference="188" description="torsion-bar torques of the valve curve (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="50.0" nominal="3.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_torque[5]" valueReference="189" description="torsion-bar torques of the valve curve (rising, from 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="50.0" nominal="5.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_pressure[1]" valueReference="190" description="valve pressure difference at those torques (docs/physics.md §5: 0.2–0.5 MPa at 1 N.m, 1.5–3 at 2, 7–10 at 3–5); held beyond the last point (relief valve)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="30000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_pressure[2]" valueReference="191" description="valve pressure difference at those torques (docs/physics.md §5: 0.2–0.5 MPa at 1 N.m, 1.5–3 at 2, 7–10 at 3–5); held beyond the last point (relief valve)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="30000000.0" nominal="350000.0" start="350000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_pressure[3]" valueReference="192" description="valve pressure difference at those torques (docs/physics.md §5: 0.2–0.5 MPa at 1 N.m, 1.5–3 at 2, 7–10 at 3–5); held beyond the last point (relief valve)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="30000000.0" nominal="2200000.0" start="2200000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_pressure[4]" valueReference="193" description="valve pressure difference at those torques (docs/physics.md §5: 0.2–0.5 MPa at 1 N.m, 1.5–3 at 2, 7–10 at 3–5); held beyond the last point (relief valve)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="30000000.0" nominal="8000000.0" start="8000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.valve_pressure[5]" valueReference="194" description="valve pressure difference at those torques (docs/physics.md §5: 0.2–0.5 MPa at 1 N.m, 1.5–3 at 2, 7–10 at 3–5); held beyond the last point (relief valve)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" min="0.0" max="30000000.0" nominal="9500000.0" start="9500000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_assist.eps.piston_area" valueReference="195" description="rack piston area A_p (8–12 cm2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" min="0.0" max="0.01" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_freeplay.enabled" valueReference="196" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.steering_freeplay.amplitude" valueReference="197" description="total angular freeplay at the steering wheel (1 deg; 0 = none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.5" nominal="0.017" start="0.017"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.enabled" valueReference="198" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.amplitude" valueReference="199" description="scale on the loop heights" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.toe_loop" valueReference="200" description="height of the toe-travel loop (upper minus lower envelope)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.05" nominal="0.0015" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.camber_loop" valueReference="201" description="height of the camber-travel loop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.05" nominal="0.0015" start="0.0015"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.lateral_loop" valueReference="202" description="height of the loop of wheel-centre lateral position against travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.05" nominal="0.0008" start="0.0008"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.longitudinal_loop" valueReference="203" description="height of the loop of wheel-centre longitudinal position against travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.05" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.beta" valueReference="204" description="Fancher transition length β: travel after a reversal to reach the other envelope within e^-1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.2" nominal="0.004" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.toe_force_loop" valueReference="205" description="height of the toe loop against the lateral force towards the vehicle centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.05" nominal="0.0005" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.camber_force_loop" valueReference="206" description="height of the camber loop against the lateral force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="0.0" max="0.05" nominal="0.0005" start="0.0005"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.lateral_force_loop" valueReference="207" description="height of the loop of wheel-centre lateral position against the lateral force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.05" nominal="0.0002" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.longitudinal_force_loop" valueReference="208" description="height of the loop of wheel-centre longitudinal position against the longitudinal force" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="0.0" max="0.05" nominal="0.0003" start="0.0003"/>
    </ScalarVariable>
    <ScalarVariable name="effects.kc_hysteresis.beta_force" valueReference="209" description="Fancher transition in force: force change after a reversal to reach the other envelope within e^-1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="1.0" max="100000.0" nominal="300.0" start="300.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.enabled" valueReference="210" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.amplitude" valueReference="211" description="fraction of the ring that is free (0 = rigid tyre, 1 = full rigid-ring carcass)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.mass" valueReference="212" description="ring (belt + tread) mass m_b (TNO 205/60R15: 7.698 of 9.3 kg)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" min="0.5" max="50.0" nominal="7.698" start="7.698"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.inertia_xz" valueReference="213" description="ring inertia about the carrier x and z axes I_bx = I_bz" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.005" max="10.0" nominal="0.3519" start="0.3519"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.inertia_y" valueReference="214" description="ring inertia about the spin axis I_by" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg m2" min="0.005" max="10.0" nominal="0.4889" start="0.4889"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.longitudinal.frequency" valueReference="215" description="undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² m_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="5.0" max="300.0" nominal="76.63" start="76.63"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.longitudinal.damping_ratio" valueReference="216" description="viscous damping ratio of that mode: k = 2 ζ (2π f) m_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.049" start="0.049"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.longitudinal.negative_ratio" valueReference="217" description="asymmetry: stiffness for negative deflection / stiffness for positive deflection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.2" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.longitudinal.cubic" valueReference="218" description="progressive term c3: F_el = c d + c3 d³" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.longitudinal.hysteresis_force" valueReference="219" description="Dahl hysteresis force amplitude Fh (slow-loop width 2 Fh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" nominal="100.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.longitudinal.hysteresis_deflection" valueReference="220" description="Dahl characteristic deflection δh: 63 % of Fh after δh of travel from rest (tangent Fh/δh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.01" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.lateral.frequency" valueReference="221" description="undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² m_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="5.0" max="300.0" nominal="41.47" start="41.47"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.lateral.damping_ratio" valueReference="222" description="viscous damping ratio of that mode: k = 2 ζ (2π f) m_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.005" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.lateral.negative_ratio" valueReference="223" description="asymmetry: stiffness for negative deflection / stiffness for positive deflection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.2" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.lateral.cubic" valueReference="224" description="progressive term c3: F_el = c d + c3 d³" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.lateral.hysteresis_force" valueReference="225" description="Dahl hysteresis force amplitude Fh (slow-loop width 2 Fh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" nominal="50.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.lateral.hysteresis_deflection" valueReference="226" description="Dahl characteristic deflection δh: 63 % of Fh after δh of travel from rest (tangent Fh/δh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.01" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.vertical.frequency" valueReference="227" description="undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² m_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="5.0" max="300.0" nominal="76.63" start="76.63"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.vertical.damping_ratio" valueReference="228" description="viscous damping ratio of that mode: k = 2 ζ (2π f) m_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.049" start="0.049"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.vertical.negative_ratio" valueReference="229" description="asymmetry: stiffness for negative deflection / stiffness for positive deflection" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.2" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.vertical.cubic" valueReference="230" description="progressive term c3: F_el = c d + c3 d³" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m3" min="0.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.vertical.hysteresis_force" valueReference="231" description="Dahl hysteresis force amplitude Fh (slow-loop width 2 Fh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" min="0.0" max="10000.0" nominal="100.0" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.vertical.hysteresis_deflection" valueReference="232" description="Dahl characteristic deflection δh: 63 % of Fh after δh of travel from rest (tangent Fh/δh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" min="1e-5" max="0.01" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.camber.frequency" valueReference="233" description="undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² I_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="5.0" max="300.0" nominal="53.46" start="53.46"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.camber.damping_ratio" valueReference="234" description="viscous damping ratio of that mode: k = 2 ζ (2π f) I_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.camber.negative_ratio" valueReference="235" description="asymmetry: stiffness for negative rotation / stiffness for positive rotation" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.2" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.camber.cubic" valueReference="236" description="progressive term c3: M_el = c θ + c3 θ³" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad3" min="0.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.camber.hysteresis_force" valueReference="237" description="Dahl hysteresis moment amplitude Mh (slow-loop width 2 Mh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" nominal="2.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.camber.hysteresis_deflection" valueReference="238" description="Dahl characteristic rotation δh: 63 % of Mh after δh from rest (tangent Mh/δh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-5" max="0.1" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.windup.frequency" valueReference="239" description="undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² I_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="5.0" max="300.0" nominal="67.73" start="67.73"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.windup.damping_ratio" valueReference="240" description="viscous damping ratio of that mode: k = 2 ζ (2π f) I_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.052" start="0.052"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.windup.negative_ratio" valueReference="241" description="asymmetry: stiffness for negative rotation / stiffness for positive rotation" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.2" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.windup.cubic" valueReference="242" description="progressive term c3: M_el = c θ + c3 θ³" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad3" min="0.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.windup.hysteresis_force" valueReference="243" description="Dahl hysteresis moment amplitude Mh (slow-loop width 2 Mh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" nominal="5.0" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.windup.hysteresis_deflection" valueReference="244" description="Dahl characteristic rotation δh: 63 % of Mh after δh from rest (tangent Mh/δh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-5" max="0.1" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.yaw.frequency" valueReference="245" description="undamped natural frequency of the ring on a fixed rim, contact free: c = (2π f)² I_b" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" min="5.0" max="300.0" nominal="53.46" start="53.46"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.yaw.damping_ratio" valueReference="246" description="viscous damping ratio of that mode: k = 2 ζ (2π f) I_b" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.yaw.negative_ratio" valueReference="247" description="asymmetry: stiffness for negative rotation / stiffness for positive rotation" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.2" max="5.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.yaw.cubic" valueReference="248" description="progressive term c3: M_el = c θ + c3 θ³" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad3" min="0.0" max="10000000000.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.yaw.hysteresis_force" valueReference="249" description="Dahl hysteresis moment amplitude Mh (slow-loop width 2 Mh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" min="0.0" max="1000.0" nominal="2.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.yaw.hysteresis_deflection" valueReference="250" description="Dahl characteristic rotation δh: 63 % of Mh after δh from rest (tangent Mh/δh)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" min="1e-5" max="0.1" nominal="0.001" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.residual_stiffness" valueReference="251" description="residual vertical stiffness c_rz ring→road in series: 1/Cz = 1/c_bz + 1/c_rz (230 N/mm total)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" min="10000.0" max="100000000.0" nominal="264000.0" start="264000.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass.ring.residual_damping" valueReference="252" description="residual vertical damping k_rz ring→road" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N s/m" min="0.0" max="100000.0" nominal="50.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass_hysteresis.enabled" valueReference="253" description="switch the effect on (on by default; no effect without the carcass)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="effects.carcass_hysteresis.amplitude" valueReference="254" description="scale on the ring&apos;s Dahl hysteresis forces and moments in all six directions (0 = elastic and viscous carcass only)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="10.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.force_transfer.enabled" valueReference="255" description="switch the effect on (on by default: part of the core model)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="effects.force_transfer.amplitude" valueReference="256" description="scale on the rod angles tan θ = ∂y_cp/∂z, tan φ = ∂x_cp/∂z (1 = the K&amp;C curves&apos; slopes; 0 = roll and pitch centres at the ground: no jacking, anti-dive or anti-squat)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="2.0" nominal="1.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="effects.damper_blow_off.enabled" valueReference="257" description="switch the effect on" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="effects.damper_blow_off.amplitude" valueReference="258" description="share of the F-v table&apos;s force rise beyond the knee the valve takes off (1 = flat beyond it)" causality="parameter" variability="fixed" initial="exact">
      <Real min="0.0" max="1.0" nominal="0.5" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="effects.damper_blow_off.knee" valueReference="259" description="damper velocity at which the blow-off valve opens (both directions)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.02" max="2.0" nominal="0.15" start="0.15"/>
    </ScalarVariable>
    <ScalarVariable name="solver.step" valueReference="260" description="largest fixed integration step; the model divides it by the smallest whole number that keeps stiff effects (the ring carcass) stable" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="1e-5" max="0.01" nominal="0.0025" start="0.0025"/>
    </ScalarVariable>
    <ScalarVariable name="solver.order" valueReference="261" description="explicit Runge-Kutta method by its order: 2 (midpoint), 3 (Kutta), 4 (classical); as many evaluations per step" causality="parameter" variability="fixed" initial="exact">
      <Real min="2.0" max="4.0" nominal="3.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.static_equilibrium" valueReference="262" description="start in static equilibrium with the first inputs; off: at the design state (wheels at design height under the lever-rule loads), as the split vehicle&apos;s subsystems start" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="fmu.initial_speed" valueReference="263" description="forward speed at the start, rolling straight at design ride height" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" min="0.0" max="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="fmu.steering_mode" valueReference="264" description="0: the steering input is driver.sw_angle; 1: driver.sw_torque" causality="parameter" variability="fixed" initial="exact">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="fmu.external_road" valueReference="265" description="false: the road in the FMU&apos;s resources; true: road.&lt;corner&gt;.height inputs" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="driver.sw_angle" valueReference="266" description="steering-wheel angle, + left (steering mode 0)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-12.566370614359172" max="12.566370614359172" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="driver.sw_torque" valueReference="267" description="driver&apos;s steering-wheel torque (steering mode 1)" causality="input" variability="continuous">
      <Real unit="N.m" min="-200.0" max="200.0" nominal="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="driver.drive_torque" valueReference="268" description="total drive torque at the driven wheels (negative: engine braking)" causality="input" variability="continuous">
      <Real unit="N.m" min="-100000.0" max="100000.0" nominal="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="driver.brake_torque" valueReference="269" description="total brake torque at the wheels, &gt;= 0" causality="input" variability="continuous">
      <Real unit="N.m" min="0.0" max="100000.0" nominal="100.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.FL.height" valueReference="270" description="road height under the wheel (external road only)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.FR.height" valueReference="271" description="road height under the wheel (external road only)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.RL.height" valueReference="272" description="road height under the wheel (external road only)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="road.RR.height" valueReference="273" description="road height under the wheel (external road only)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.Fx" valueReference="274" description="wheel-centre longitudinal force, carrier frame (WFT) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.Fy" valueReference="275" description="wheel-centre lateral force, carrier frame (WFT) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.Fz" valueReference="276" description="wheel-centre vertical force, carrier frame (WFT) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.Mx" valueReference="277" description="wheel-centre overturning moment, carrier frame (WFT) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.My" valueReference="278" description="wheel-centre spin-axis moment, carrier frame (WFT) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.Mz" valueReference="279" description="wheel-centre vertical-axis moment, carrier frame (WFT) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.x" valueReference="280" description="wheel-centre position x, world (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.y" valueReference="281" description="wheel-centre position y, world (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.z" valueReference="282" description="wheel-centre position z, world (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.toe" valueReference="283" description="toe angle relative to the body, toe-in +, incl. compliance (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.camber" valueReference="284" description="camber angle relative to the body, top-out +, incl. compliance (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.steer" valueReference="285" description="road-wheel angle about body z, + left, incl. toe (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FL.spin" valueReference="286" description="wheel spin speed (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.Fx" valueReference="287" description="contact-patch longitudinal force, contact axes (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.Fy" valueReference="288" description="contact-patch lateral force, contact axes (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.Fz" valueReference="289" description="contact-patch normal force (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.Mx" valueReference="290" description="contact-patch overturning moment (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.My" valueReference="291" description="contact-patch rolling-resistance moment (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.Mz" valueReference="292" description="contact-patch aligning moment (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.slip_ratio" valueReference="293" description="longitudinal slip after relaxation (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.slip_angle" valueReference="294" description="slip angle after relaxation (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.inclination" valueReference="295" description="inclination angle to the road (ISO) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.deflection" valueReference="296" description="radial tyre deflection (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.rolling_radius" valueReference="297" description="effective rolling radius (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.carcass_dx" valueReference="298" description="carcass (ring - rim) longitudinal deflection, carrier axes (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.carcass_dy" valueReference="299" description="carcass lateral deflection, carrier axes (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.carcass_dz" valueReference="300" description="carcass vertical deflection, carrier axes (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.carcass_rx" valueReference="301" description="carcass camber deflection (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.carcass_ry" valueReference="302" description="carcass wind-up deflection (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FL.carcass_rz" valueReference="303" description="carcass yaw deflection (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FL.travel" valueReference="304" description="wheel travel relative to the body, jounce + (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FL.travel_rate" valueReference="305" description="wheel travel rate, jounce + (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FL.spring_force" valueReference="306" description="spring force at the wheel (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FL.damper_force" valueReference="307" description="damper force at the wheel (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FL.arb_force" valueReference="308" description="anti-roll bar force at the wheel (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FL.effects_force" valueReference="309" description="force of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry) (FL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.Fx" valueReference="310" description="wheel-centre longitudinal force, carrier frame (WFT) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.Fy" valueReference="311" description="wheel-centre lateral force, carrier frame (WFT) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.Fz" valueReference="312" description="wheel-centre vertical force, carrier frame (WFT) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.Mx" valueReference="313" description="wheel-centre overturning moment, carrier frame (WFT) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.My" valueReference="314" description="wheel-centre spin-axis moment, carrier frame (WFT) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.Mz" valueReference="315" description="wheel-centre vertical-axis moment, carrier frame (WFT) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.x" valueReference="316" description="wheel-centre position x, world (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.y" valueReference="317" description="wheel-centre position y, world (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.z" valueReference="318" description="wheel-centre position z, world (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.toe" valueReference="319" description="toe angle relative to the body, toe-in +, incl. compliance (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.camber" valueReference="320" description="camber angle relative to the body, top-out +, incl. compliance (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.steer" valueReference="321" description="road-wheel angle about body z, + left, incl. toe (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.FR.spin" valueReference="322" description="wheel spin speed (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.Fx" valueReference="323" description="contact-patch longitudinal force, contact axes (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.Fy" valueReference="324" description="contact-patch lateral force, contact axes (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.Fz" valueReference="325" description="contact-patch normal force (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.Mx" valueReference="326" description="contact-patch overturning moment (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.My" valueReference="327" description="contact-patch rolling-resistance moment (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.Mz" valueReference="328" description="contact-patch aligning moment (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.slip_ratio" valueReference="329" description="longitudinal slip after relaxation (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.slip_angle" valueReference="330" description="slip angle after relaxation (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.inclination" valueReference="331" description="inclination angle to the road (ISO) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.deflection" valueReference="332" description="radial tyre deflection (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.rolling_radius" valueReference="333" description="effective rolling radius (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.carcass_dx" valueReference="334" description="carcass (ring - rim) longitudinal deflection, carrier axes (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.carcass_dy" valueReference="335" description="carcass lateral deflection, carrier axes (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.carcass_dz" valueReference="336" description="carcass vertical deflection, carrier axes (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.carcass_rx" valueReference="337" description="carcass camber deflection (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.carcass_ry" valueReference="338" description="carcass wind-up deflection (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.FR.carcass_rz" valueReference="339" description="carcass yaw deflection (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FR.travel" valueReference="340" description="wheel travel relative to the body, jounce + (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FR.travel_rate" valueReference="341" description="wheel travel rate, jounce + (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FR.spring_force" valueReference="342" description="spring force at the wheel (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FR.damper_force" valueReference="343" description="damper force at the wheel (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FR.arb_force" valueReference="344" description="anti-roll bar force at the wheel (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.FR.effects_force" valueReference="345" description="force of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry) (FR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.Fx" valueReference="346" description="wheel-centre longitudinal force, carrier frame (WFT) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.Fy" valueReference="347" description="wheel-centre lateral force, carrier frame (WFT) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.Fz" valueReference="348" description="wheel-centre vertical force, carrier frame (WFT) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.Mx" valueReference="349" description="wheel-centre overturning moment, carrier frame (WFT) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.My" valueReference="350" description="wheel-centre spin-axis moment, carrier frame (WFT) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.Mz" valueReference="351" description="wheel-centre vertical-axis moment, carrier frame (WFT) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.x" valueReference="352" description="wheel-centre position x, world (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.y" valueReference="353" description="wheel-centre position y, world (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.z" valueReference="354" description="wheel-centre position z, world (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.toe" valueReference="355" description="toe angle relative to the body, toe-in +, incl. compliance (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.camber" valueReference="356" description="camber angle relative to the body, top-out +, incl. compliance (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.steer" valueReference="357" description="road-wheel angle about body z, + left, incl. toe (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RL.spin" valueReference="358" description="wheel spin speed (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.Fx" valueReference="359" description="contact-patch longitudinal force, contact axes (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.Fy" valueReference="360" description="contact-patch lateral force, contact axes (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.Fz" valueReference="361" description="contact-patch normal force (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.Mx" valueReference="362" description="contact-patch overturning moment (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.My" valueReference="363" description="contact-patch rolling-resistance moment (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.Mz" valueReference="364" description="contact-patch aligning moment (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.slip_ratio" valueReference="365" description="longitudinal slip after relaxation (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.slip_angle" valueReference="366" description="slip angle after relaxation (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.inclination" valueReference="367" description="inclination angle to the road (ISO) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.deflection" valueReference="368" description="radial tyre deflection (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.rolling_radius" valueReference="369" description="effective rolling radius (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.carcass_dx" valueReference="370" description="carcass (ring - rim) longitudinal deflection, carrier axes (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.carcass_dy" valueReference="371" description="carcass lateral deflection, carrier axes (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.carcass_dz" valueReference="372" description="carcass vertical deflection, carrier axes (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.carcass_rx" valueReference="373" description="carcass camber deflection (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.carcass_ry" valueReference="374" description="carcass wind-up deflection (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RL.carcass_rz" valueReference="375" description="carcass yaw deflection (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RL.travel" valueReference="376" description="wheel travel relative to the body, jounce + (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RL.travel_rate" valueReference="377" description="wheel travel rate, jounce + (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RL.spring_force" valueReference="378" description="spring force at the wheel (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RL.damper_force" valueReference="379" description="damper force at the wheel (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RL.arb_force" valueReference="380" description="anti-roll bar force at the wheel (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RL.effects_force" valueReference="381" description="force of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry) (RL)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.Fx" valueReference="382" description="wheel-centre longitudinal force, carrier frame (WFT) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.Fy" valueReference="383" description="wheel-centre lateral force, carrier frame (WFT) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.Fz" valueReference="384" description="wheel-centre vertical force, carrier frame (WFT) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.Mx" valueReference="385" description="wheel-centre overturning moment, carrier frame (WFT) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.My" valueReference="386" description="wheel-centre spin-axis moment, carrier frame (WFT) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.Mz" valueReference="387" description="wheel-centre vertical-axis moment, carrier frame (WFT) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.x" valueReference="388" description="wheel-centre position x, world (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.y" valueReference="389" description="wheel-centre position y, world (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.z" valueReference="390" description="wheel-centre position z, world (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.toe" valueReference="391" description="toe angle relative to the body, toe-in +, incl. compliance (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.camber" valueReference="392" description="camber angle relative to the body, top-out +, incl. compliance (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.steer" valueReference="393" description="road-wheel angle about body z, + left, incl. toe (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wheel.RR.spin" valueReference="394" description="wheel spin speed (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.Fx" valueReference="395" description="contact-patch longitudinal force, contact axes (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.Fy" valueReference="396" description="contact-patch lateral force, contact axes (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.Fz" valueReference="397" description="contact-patch normal force (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.Mx" valueReference="398" description="contact-patch overturning moment (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.My" valueReference="399" description="contact-patch rolling-resistance moment (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.Mz" valueReference="400" description="contact-patch aligning moment (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.slip_ratio" valueReference="401" description="longitudinal slip after relaxation (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.slip_angle" valueReference="402" description="slip angle after relaxation (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.inclination" valueReference="403" description="inclination angle to the road (ISO) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.deflection" valueReference="404" description="radial tyre deflection (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.rolling_radius" valueReference="405" description="effective rolling radius (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.carcass_dx" valueReference="406" description="carcass (ring - rim) longitudinal deflection, carrier axes (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.carcass_dy" valueReference="407" description="carcass lateral deflection, carrier axes (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.carcass_dz" valueReference="408" description="carcass vertical deflection, carrier axes (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.carcass_rx" valueReference="409" description="carcass camber deflection (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.carcass_ry" valueReference="410" description="carcass wind-up deflection (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tire.RR.carcass_rz" valueReference="411" description="carcass yaw deflection (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RR.travel" valueReference="412" description="wheel travel relative to the body, jounce + (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RR.travel_rate" valueReference="413" description="wheel travel rate, jounce + (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RR.spring_force" valueReference="414" description="spring force at the wheel (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RR.damper_force" valueReference="415" description="damper force at the wheel (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RR.arb_force" valueReference="416" description="anti-roll bar force at the wheel (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="susp.RR.effects_force" valueReference="417" description="force of the switched-on suspension effects at the wheel (friction, stops, damper asymmetry) (RR)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="body.x" valueReference="418" description="CG position x, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.y" valueReference="419" description="CG position y, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.z" valueReference="420" description="CG position z, world" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll" valueReference="421" description="roll angle (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch" valueReference="422" description="pitch angle (ISO 8855)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.yaw" valueReference="423" description="yaw angle (ISO 8855), in (−π, π]" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="body.vx" valueReference="424" description="CG velocity, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.vy" valueReference="425" description="CG velocity, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.vz" valueReference="426" description="CG velocity, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.roll_rate" valueReference="427" description="angular velocity, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.pitch_rate" valueReference="428" description="angular velocity, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.yaw_rate" valueReference="429" description="angular velocity, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="body.ax" valueReference="430" description="CG acceleration, body x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.ay" valueReference="431" description="CG acceleration, body y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.az" valueReference="432" description="CG acceleration, body z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="body.sideslip" valueReference="433" description="sideslip angle at the CG" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steer.sw_angle" valueReference="434" description="steering-wheel angle, + left" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="steer.sw_torque" valueReference="435" description="steering-wheel (torsion-bar) torque" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="steer.rack" valueReference="436" description="rack travel, + steers left" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="steer.rack_rate" valueReference="437" description="rack velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="steer.rack_force" valueReference="438" description="rack force from the tyres (kingpin moments through the steer curve)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N" nominal="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="steer.assist_torque" valueReference="439" description="power-assist torque at the pinion (steering_assist effect)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="275" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="276" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="277" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="278" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="279" dependencies="269 270 271" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="280" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="281" dependencies=""/>
      <Unknown index="282" dependencies=""/>
      <Unknown index="283" dependencies=""/>
      <Unknown index="284" dependencies=""/>
      <Unknown index="285" dependencies=""/>
      <Unknown index="286" dependencies=""/>
      <Unknown index="287" dependencies=""/>
      <Unknown index="288" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="289" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="290" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="291" dependencies=""/>
      <Unknown index="292" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="293" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="294" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="295" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="296" dependencies=""/>
      <Unknown index="297" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="298" dependencies="271" dependenciesKind="dependent"/>
      <Unknown index="299" dependencies=""/>
      <Unknown index="300" dependencies=""/>
      <Unknown index="301" dependencies=""/>
      <Unknown index="302" dependencies=""/>
      <Unknown index="303" dependencies=""/>
      <Unknown index="304" dependencies=""/>
      <Unknown index="305" dependencies=""/>
      <Unknown index="306" dependencies=""/>
      <Unknown index="307" dependencies=""/>
      <Unknown index="308" dependencies=""/>
      <Unknown index="309" dependencies=""/>
      <Unknown index="310" dependencies=""/>
      <Unknown index="311" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="312" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="313" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="314" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="315" dependencies="269 270 272" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="316" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="317" dependencies=""/>
      <Unknown index="318" dependencies=""/>
      <Unknown index="319" dependencies=""/>
      <Unknown index="320" dependencies=""/>
      <Unknown index="321" dependencies=""/>
      <Unknown index="322" dependencies=""/>
      <Unknown index="323" dependencies=""/>
      <Unknown index="324" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="325" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="326" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="327" dependencies=""/>
      <Unknown index="328" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="329" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="330" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="331" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="332" dependencies=""/>
      <Unknown index="333" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="334" dependencies="272" dependenciesKind="dependent"/>
      <Unknown index="335" dependencies=""/>
      <Unknown index="336" dependencies=""/>
      <Unknown index="337" dependencies=""/>
      <Unknown index="338" dependencies=""/>
      <Unknown index="339" dependencies=""/>
      <Unknown index="340" dependencies=""/>
      <Unknown index="341" dependencies=""/>
      <Unknown index="342" dependencies=""/>
      <Unknown index="343" dependencies=""/>
      <Unknown index="344" dependencies=""/>
      <Unknown index="345" dependencies=""/>
      <Unknown index="346" dependencies=""/>
      <Unknown index="347" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="348" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="349" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="350" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="351" dependencies="269 270 273" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="352" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="353" dependencies=""/>
      <Unknown index="354" dependencies=""/>
      <Unknown index="355" dependencies=""/>
      <Unknown index="356" dependencies=""/>
      <Unknown index="357" dependencies=""/>
      <Unknown index="358" dependencies=""/>
      <Unknown index="359" dependencies=""/>
      <Unknown index="360" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="361" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="362" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="363" dependencies=""/>
      <Unknown index="364" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="365" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="366" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="367" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="368" dependencies=""/>
      <Unknown index="369" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="370" dependencies="273" dependenciesKind="dependent"/>
      <Unknown index="371" dependencies=""/>
      <Unknown index="372" dependencies=""/>
      <Unknown index="373" dependencies=""/>
      <Unknown index="374" dependencies=""/>
      <Unknown index="375" dependencies=""/>
      <Unknown index="376" dependencies=""/>
      <Unknown index="377" dependencies=""/>
      <Unknown index="378" dependencies=""/>
      <Unknown index="379" dependencies=""/>
      <Unknown index="380" dependencies=""/>
      <Unknown index="381" dependencies=""/>
      <Unknown index="382" dependencies=""/>
      <Unknown index="383" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="384" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="385" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="386" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="387" dependencies="269 270 274" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="388" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="389" dependencies=""/>
      <Unknown index="390" dependencies=""/>
      <Unknown index="391" dependencies=""/>
      <Unknown index="392" dependencies=""/>
      <Unknown index="393" dependencies=""/>
      <Unknown index="394" dependencies=""/>
      <Unknown index="395" dependencies=""/>
      <Unknown index="396" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="397" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="398" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="399" dependencies=""/>
      <Unknown index="400" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="401" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="402" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="403" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="404" dependencies=""/>
      <Unknown index="405" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="406" dependencies="274" dependenciesKind="dependent"/>
      <Unknown index="407" dependencies=""/>
      <Unknown index="408" dependencies=""/>
      <Unknown index="409" dependencies=""/>
      <Unknown index="410" dependencies=""/>
      <Unknown index="411" dependencies=""/>
      <Unknown index="412" dependencies=""/>
      <Unknown index="413" dependencies=""/>
      <Unknown index="414" dependencies=""/>
      <Unknown index="415" dependencies=""/>
      <Unknown index="416" dependencies=""/>
      <Unknown index="417" dependencies=""/>
      <Unknown index="418" dependencies=""/>
      <Unknown index="419" dependencies=""/>
      <Unknown index="420" dependencies=""/>
      <Unknown index="421" dependencies=""/>
      <Unknown index="422" dependencies=""/>
      <Unknown index="423" dependencies=""/>
      <Unknown index="424" dependencies=""/>
      <Unknown index="425" dependencies=""/>
      <Unknown index="426" dependencies=""/>
      <Unknown index="427" dependencies=""/>
      <Unknown index="428" dependencies=""/>
      <Unknown index="429" dependencies=""/>
      <Unknown index="430" dependencies=""/>
      <Unknown index="431" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="432" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="433" dependencies="269 270 271 272 273 274" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="434" dependencies=""/>
      <Unknown index="435" dependencies="267" dependenciesKind="fixed"/>
      <Unknown index="436" dependencies="267" dependenciesKind="dependent"/>
      <Unknown index="437" dependencies=""/>
      <Unknown index="438" dependencies=""/>
      <Unknown index="439" dependencies="271 272" dependenciesKind="dependent dependent"/>
      <Unknown index="440" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="350"/>
      <Unknown index="351"/>
      <Unknown index="352"/>
      <Unknown index="353"/>
      <Unknown index="354"/>
      <Unknown index="355"/>
      <Unknown index="356"/>
      <Unknown index="357"/>
      <Unknown index="358"/>
      <Unknown index="359"/>
      <Unknown index="360"/>
      <Unknown index="361"/>
      <Unknown index="362"/>
      <Unknown index="363"/>
      <Unknown index="364"/>
      <Unknown index="365"/>
      <Unknown index="366"/>
      <Unknown index="367"/>
      <Unknown index="368"/>
      <Unknown index="369"/>
      <Unknown index="370"/>
      <Unknown index="371"/>
      <Unknown index="372"/>
      <Unknown index="373"/>
      <Unknown index="374"/>
      <Unknown index="375"/>
      <Unknown index="376"/>
      <Unknown index="377"/>
      <Unknown index="378"/>
      <Unknown index="379"/>
      <Unknown index="380"/>
      <Unknown index="381"/>
      <Unknown index="382"/>
      <Unknown index="383"/>
      <Unknown index="384"/>
      <Unknown index="385"/>
      <Unknown index="386"/>
      <Unknown index="387"/>
      <Unknown index="388"/>
      <Unknown index="389"/>
      <Unknown index="390"/>
      <Unknown index="391"/>
      <Unknown index="392"/>
      <Unknown index="393"/>
      <Unknown index="394"/>
      <Unknown index="395"/>
      <Unknown index="396"/>
      <Unknown index="397"/>
      <Unknown index="398"/>
      <Unknown index="399"/>
      <Unknown index="400"/>
      <Unknown index="401"/>
      <Unknown index="402"/>
      <Unknown index="403"/>
      <Unknown index="404"/>
      <Unknown index="405"/>
      <Unknown index="406"/>
      <Unknown index="407"/>
      <Unknown index="408"/>
      <Unknown index="409"/>
      <Unknown index="410"/>
      <Unknown index="411"/>
      <Unknown index="412"/>
      <Unknown index="413"/>
      <Unknown index="414"/>
      <Unknown index="415"/>
      <Unknown index="416"/>
      <Unknown index="417"/>
      <Unknown index="418"/>
      <Unknown index="419"/>
      <Unknown index="420"/>
      <Unknown index="421"/>
      <Unknown index="422"/>
      <Unknown index="423"/>
      <Unknown index="424"/>
      <Unknown index="425"/>
      <Unknown index="426"/>
      <Unknown index="427"/>
      <Unknown index="428"/>
      <Unknown index="429"/>
      <Unknown index="430"/>
      <Unknown index="431"/>
      <Unknown index="432"/>
      <Unknown index="433"/>
      <Unknown index="434"/>
      <Unknown index="435"/>
      <Unknown index="436"/>
      <Unknown index="437"/>
      <Unknown index="438"/>
      <Unknown index="439"/>
      <Unknown index="440"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
