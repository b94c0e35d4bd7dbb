<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="W0_to_E0" type="car" begin="0" end="3600" vehsPerHour="120" from="W0_J00" to="J30_E0" departLane="best" departSpeed="max"/>
    <flow id="E0_to_W0" type="car" begin="0" end="3600" vehsPerHour="120" from="E0_J30" to="J00_W0" departLane="best" departSpeed="max"/>
    <flow id="W1_to_E1" type="car" begin="0" end="3600" vehsPerHour="120" from="W1_J01" to="J31_E1" departLane="best" departSpeed="max"/>
    <flow id="E1_to_W1" type="car" begin="0" end="3600" vehsPerHour="120" from="E1_J31" to="J01_W1" departLane="best" departSpeed="max"/>
    <flow id="W2_to_E2" type="car" begin="0" end="3600" vehsPerHour="120" from="W2_J02" to="J32_E2" departLane="best" departSpeed="max"/>
    <flow id="E2_to_W2" type="car" begin="0" end="3600" vehsPerHour="120" from="E2_J32" to="J02_W2" departLane="best" departSpeed="max"/>
    <flow id="W3_to_E3" type="car" begin="0" end="3600" vehsPerHour="120" from="W3_J03" to="J33_E3" departLane="best" departSpeed="max"/>
    <flow id="E3_to_W3" type="car" begin="0" end="3600" vehsPerHour="120" from="E3_J33" to="J03_W3" departLane="best" departSpeed="max"/>
    <flow id="S0_to_N0" type="car" begin="0" end="3600" vehsPerHour="120" from="S0_J00" to="J03_N0" departLane="best" departSpeed="max"/>
    <flow id="N0_to_S0" type="car" begin="0" end="3600" vehsPerHour="120" from="N0_J03" to="J00_S0" departLane="best" departSpeed="max"/>
    <flow id="S1_to_N1" type="car" begin="0" end="3600" vehsPerHour="120" from="S1_J10" to="J13_N1" departLane="best" departSpeed="max"/>
    <flow id="N1_to_S1" type="car" begin="0" end="3600" vehsPerHour="120" from="N1_J13" to="J10_S1" departLane="best" departSpeed="max"/>
    <flow id="S2_to_N2" type="car" begin="0" end="3600" vehsPerHour="120" from="S2_J20" to="J23_N2" departLane="best" departSpeed="max"/>
    <flow id="N2_to_S2" type="car" begin="0" end="3600" vehsPerHour="120" from="N2_J23" to="J20_S2" departLane="best" departSpeed="max"/>
    <flow id="S3_to_N3" type="car" begin="0" end="3600" vehsPerHour="120" from="S3_J30" to="J33_N3" departLane="best" departSpeed="max"/>
    <flow id="N3_to_S3" type="car" begin="0" end="3600" vehsPerHour="120" from="N3_J33" to="J30_S3" departLane="best" departSpeed="max"/>
</routes>
