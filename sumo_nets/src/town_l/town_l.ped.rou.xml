<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <personFlow id="walk_W0_J00_J30_E0" begin="0" end="3600" period="90">
        <walk from="W0_J00" to="J30_E0"/>
    </personFlow>
    <personFlow id="walk_E0_J30_J00_W0" begin="0" end="3600" period="90">
        <walk from="E0_J30" to="J00_W0"/>
    </personFlow>
    <personFlow id="walk_W1_J01_J31_E1" begin="0" end="3600" period="90">
        <walk from="W1_J01" to="J31_E1"/>
    </personFlow>
    <personFlow id="walk_E1_J31_J01_W1" begin="0" end="3600" period="90">
        <walk from="E1_J31" to="J01_W1"/>
    </personFlow>
    <personFlow id="walk_W2_J02_J32_E2" begin="0" end="3600" period="90">
        <walk from="W2_J02" to="J32_E2"/>
    </personFlow>
    <personFlow id="walk_E2_J32_J02_W2" begin="0" end="3600" period="90">
        <walk from="E2_J32" to="J02_W2"/>
    </personFlow>
    <personFlow id="walk_W3_J03_J33_E3" begin="0" end="3600" period="90">
        <walk from="W3_J03" to="J33_E3"/>
    </personFlow>
    <personFlow id="walk_E3_J33_J03_W3" begin="0" end="3600" period="90">
        <walk from="E3_J33" to="J03_W3"/>
    </personFlow>
    <personFlow id="walk_S0_J00_J03_N0" begin="0" end="3600" period="90">
        <walk from="S0_J00" to="J03_N0"/>
    </personFlow>
    <personFlow id="walk_N0_J03_J00_S0" begin="0" end="3600" period="90">
        <walk from="N0_J03" to="J00_S0"/>
    </personFlow>
    <personFlow id="walk_S1_J10_J13_N1" begin="0" end="3600" period="90">
        <walk from="S1_J10" to="J13_N1"/>
    </personFlow>
    <personFlow id="walk_N1_J13_J10_S1" begin="0" end="3600" period="90">
        <walk from="N1_J13" to="J10_S1"/>
    </personFlow>
    <personFlow id="walk_S2_J20_J23_N2" begin="0" end="3600" period="90">
        <walk from="S2_J20" to="J23_N2"/>
    </personFlow>
    <personFlow id="walk_N2_J23_J20_S2" begin="0" end="3600" period="90">
        <walk from="N2_J23" to="J20_S2"/>
    </personFlow>
    <personFlow id="walk_S3_J30_J33_N3" begin="0" end="3600" period="90">
        <walk from="S3_J30" to="J33_N3"/>
    </personFlow>
    <personFlow id="walk_N3_J33_J30_S3" begin="0" end="3600" period="90">
        <walk from="N3_J33" to="J30_S3"/>
    </personFlow>
</routes>
