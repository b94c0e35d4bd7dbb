<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="forward" type="car" begin="0" end="3600" vehsPerHour="120" from="lead_in" to="lead_out" departLane="best" departSpeed="max"/>
    <flow id="reverse" type="car" begin="0" end="3600" vehsPerHour="120" from="-lead_out" to="-lead_in" departLane="best" departSpeed="max"/>
</routes>
