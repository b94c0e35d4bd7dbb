<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <flow id="n_straight" type="car" begin="0" end="3600" vehsPerHour="300" from="n_in" to="s_out" departLane="best" departSpeed="max"/>
    <flow id="n_left" type="car" begin="0" end="3600" vehsPerHour="90" from="n_in" to="e_out" departLane="best" departSpeed="max"/>
    <flow id="n_right" type="car" begin="0" end="3600" vehsPerHour="90" from="n_in" to="w_out" departLane="best" departSpeed="max"/>
    <flow id="e_straight" type="car" begin="0" end="3600" vehsPerHour="300" from="e_in" to="w_out" departLane="best" departSpeed="max"/>
    <flow id="e_left" type="car" begin="0" end="3600" vehsPerHour="90" from="e_in" to="s_out" departLane="best" departSpeed="max"/>
    <flow id="e_right" type="car" begin="0" end="3600" vehsPerHour="90" from="e_in" to="n_out" departLane="best" departSpeed="max"/>
    <flow id="s_straight" type="car" begin="0" end="3600" vehsPerHour="300" from="s_in" to="n_out" departLane="best" departSpeed="max"/>
    <flow id="s_left" type="car" begin="0" end="3600" vehsPerHour="90" from="s_in" to="w_out" departLane="best" departSpeed="max"/>
    <flow id="s_right" type="car" begin="0" end="3600" vehsPerHour="90" from="s_in" to="e_out" departLane="best" departSpeed="max"/>
    <flow id="w_straight" type="car" begin="0" end="3600" vehsPerHour="300" from="w_in" to="e_out" departLane="best" departSpeed="max"/>
    <flow id="w_left" type="car" begin="0" end="3600" vehsPerHour="90" from="w_in" to="n_out" departLane="best" departSpeed="max"/>
    <flow id="w_right" type="car" begin="0" end="3600" vehsPerHour="90" from="w_in" to="s_out" departLane="best" departSpeed="max"/>
</routes>
