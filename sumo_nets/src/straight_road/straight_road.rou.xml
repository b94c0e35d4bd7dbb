<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="oncoming" type="car" begin="0" end="3600" vehsPerHour="180" from="-road" to="-road" departLane="best" departSpeed="max"/>
    <flow id="with" type="car" begin="0" end="3600" vehsPerHour="90" from="road" to="road" departLane="best" departSpeed="max"/>
</routes>
