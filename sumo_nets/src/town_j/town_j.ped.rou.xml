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
    <personFlow id="walk_S0_J00_J02_N0" begin="0" end="3600" period="90">
        <walk from="S0_J00" to="J02_N0"/>
    </personFlow>
    <personFlow id="walk_N0_J02_J00_S0" begin="0" end="3600" period="90">
        <walk from="N0_J02" to="J00_S0"/>
    </personFlow>
    <personFlow id="walk_S1_J10_J12_N1" begin="0" end="3600" period="90">
        <walk from="S1_J10" to="J12_N1"/>
    </personFlow>
    <personFlow id="walk_N1_J12_J10_S1" begin="0" end="3600" period="90">
        <walk from="N1_J12" to="J10_S1"/>
    </personFlow>
    <personFlow id="walk_S2_J20_J22_N2" begin="0" end="3600" period="90">
        <walk from="S2_J20" to="J22_N2"/>
    </personFlow>
    <personFlow id="walk_N2_J22_J20_S2" begin="0" end="3600" period="90">
        <walk from="N2_J22" to="J20_S2"/>
    </personFlow>
    <personFlow id="walk_S3_J30_J32_N3" begin="0" end="3600" period="90">
        <walk from="S3_J30" to="J32_N3"/>
    </personFlow>
    <personFlow id="walk_N3_J32_J30_S3" begin="0" end="3600" period="90">
        <walk from="N3_J32" to="J30_S3"/>
    </personFlow>
</routes>
