<?xml version="1.0" encoding="UTF-8"?>
<!-- Rush hour at the signalized junction, for `cosim bench raster`: heavy car flows queue on
     every arm and pedestrians crowd the sidewalks and crossings (about 100+ actors in view). -->
<routes>
    <vType id="car" vClass="passenger" length="4.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <vType id="walker" vClass="pedestrian" speedDev="0.2"/>
    <flow id="rush_n_s" type="car" begin="0" end="3600" vehsPerHour="600" from="n_in" to="s_out" departLane="best" departSpeed="max"/>
    <flow id="rush_n_e" type="car" begin="0" end="3600" vehsPerHour="200" from="n_in" to="e_out" departLane="best" departSpeed="max"/>
    <flow id="rush_n_w" type="car" begin="0" end="3600" vehsPerHour="200" from="n_in" to="w_out" departLane="best" departSpeed="max"/>
    <flow id="rush_e_w" type="car" begin="0" end="3600" vehsPerHour="600" from="e_in" to="w_out" departLane="best" departSpeed="max"/>
    <flow id="rush_e_s" type="car" begin="0" end="3600" vehsPerHour="200" from="e_in" to="s_out" departLane="best" departSpeed="max"/>
    <flow id="rush_e_n" type="car" begin="0" end="3600" vehsPerHour="200" from="e_in" to="n_out" departLane="best" departSpeed="max"/>
    <flow id="rush_s_n" type="car" begin="0" end="3600" vehsPerHour="600" from="s_in" to="n_out" departLane="best" departSpeed="max"/>
    <flow id="rush_s_w" type="car" begin="0" end="3600" vehsPerHour="200" from="s_in" to="w_out" departLane="best" departSpeed="max"/>
    <flow id="rush_s_e" type="car" begin="0" end="3600" vehsPerHour="200" from="s_in" to="e_out" departLane="best" departSpeed="max"/>
    <flow id="rush_w_e" type="car" begin="0" end="3600" vehsPerHour="600" from="w_in" to="e_out" departLane="best" departSpeed="max"/>
    <flow id="rush_w_n" type="car" begin="0" end="3600" vehsPerHour="200" from="w_in" to="n_out" departLane="best" departSpeed="max"/>
    <flow id="rush_w_s" type="car" begin="0" end="3600" vehsPerHour="200" from="w_in" to="s_out" departLane="best" departSpeed="max"/>
    <personFlow id="crowd_n_s_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="n_in" to="s_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_n_s_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="n_in" to="s_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_n_e_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="n_in" to="e_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_n_e_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="n_in" to="e_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_n_w_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="n_in" to="w_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_n_w_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="n_in" to="w_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_e_w_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="e_in" to="w_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_e_w_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="e_in" to="w_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_e_s_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="e_in" to="s_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_e_s_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="e_in" to="s_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_e_n_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="e_in" to="n_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_e_n_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="e_in" to="n_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_s_n_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="s_in" to="n_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_s_n_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="s_in" to="n_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_s_w_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="s_in" to="w_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_s_w_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="s_in" to="w_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_s_e_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="s_in" to="e_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_s_e_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="s_in" to="e_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_w_e_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="w_in" to="e_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_w_e_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="w_in" to="e_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_w_n_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="w_in" to="n_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_w_n_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="w_in" to="n_out" arrivalPos="15"/>
    </personFlow>
    <personFlow id="crowd_w_s_150" type="walker" begin="0" end="3600" period="20" departPos="150">
        <walk from="w_in" to="s_out" arrivalPos="50"/>
    </personFlow>
    <personFlow id="crowd_w_s_185" type="walker" begin="0" end="3600" period="20" departPos="185">
        <walk from="w_in" to="s_out" arrivalPos="15"/>
    </personFlow>
</routes>
