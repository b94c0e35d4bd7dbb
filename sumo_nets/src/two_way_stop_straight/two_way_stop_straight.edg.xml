<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="main0" from="west_end" to="stop_allway" numLanes="1" speed="11.11" priority="1"/>
    <edge id="-main0" from="stop_allway" to="west_end" numLanes="1" speed="11.11" priority="1"/>
    <edge id="main1" from="stop_allway" to="stop_prio" numLanes="1" speed="11.11" priority="1"/>
    <edge id="-main1" from="stop_prio" to="stop_allway" numLanes="1" speed="11.11" priority="1"/>
    <edge id="main2" from="stop_prio" to="east_end" numLanes="1" speed="11.11" priority="1"/>
    <edge id="-main2" from="east_end" to="stop_prio" numLanes="1" speed="11.11" priority="1"/>
    <edge id="side_a0" from="a_south" to="stop_allway" numLanes="1" speed="11.11" priority="1"/>
    <edge id="-side_a0" from="stop_allway" to="a_south" numLanes="1" speed="11.11" priority="1"/>
    <edge id="side_a1" from="stop_allway" to="a_north" numLanes="1" speed="11.11" priority="1"/>
    <edge id="-side_a1" from="a_north" to="stop_allway" numLanes="1" speed="11.11" priority="1"/>
    <edge id="side_p0" from="p_south" to="stop_prio" numLanes="1" speed="11.11" priority="3"/>
    <edge id="-side_p0" from="stop_prio" to="p_south" numLanes="1" speed="11.11" priority="3"/>
    <edge id="side_p1" from="stop_prio" to="p_north" numLanes="1" speed="11.11" priority="3"/>
    <edge id="-side_p1" from="p_north" to="stop_prio" numLanes="1" speed="11.11" priority="3"/>
</edges>
