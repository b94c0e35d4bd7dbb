<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <personFlow id="walk_n_s" begin="0" end="3600" period="40" departPos="160">
        <walk from="n_in" to="s_out" arrivalPos="40"/>
    </personFlow>
    <personFlow id="walk_e_w" begin="0" end="3600" period="40" departPos="160">
        <walk from="e_in" to="w_out" arrivalPos="40"/>
    </personFlow>
    <personFlow id="walk_s_n" begin="0" end="3600" period="40" departPos="160">
        <walk from="s_in" to="n_out" arrivalPos="40"/>
    </personFlow>
    <personFlow id="walk_w_e" begin="0" end="3600" period="40" departPos="160">
        <walk from="w_in" to="e_out" arrivalPos="40"/>
    </personFlow>
</routes>
