<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="main_eastbound" type="car" begin="0" end="3600" vehsPerHour="120" from="main0" to="main2" departLane="best" departSpeed="max"/>
    <flow id="main_westbound" type="car" begin="0" end="3600" vehsPerHour="120" from="-main2" to="-main0" departLane="best" departSpeed="max"/>
    <flow id="side_a_northbound" type="car" begin="0" end="3600" vehsPerHour="90" from="side_a0" to="side_a1" departLane="best" departSpeed="max"/>
    <flow id="side_a_southbound" type="car" begin="0" end="3600" vehsPerHour="90" from="-side_a1" to="-side_a0" departLane="best" departSpeed="max"/>
    <flow id="side_p_northbound" type="car" begin="0" end="3600" vehsPerHour="90" from="side_p0" to="side_p1" departLane="best" departSpeed="max"/>
    <flow id="side_p_southbound" type="car" begin="0" end="3600" vehsPerHour="90" from="-side_p1" to="-side_p0" departLane="best" departSpeed="max"/>
</routes>
