<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=4a5748c3d30ef4d2597e96c0c6fac1fab8fe77a6026cf9a39680d9a280498a20 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds opposites.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,50.00,1000.00,50.00" origBoundary="0.00,50.00,1000.00,50.00" projParameter="!"/>

    <edge id="-road" from="r1" to="r0" priority="-1">
        <lane id="-road_0" index="0" speed="13.89" length="1000.00" shape="1000.00,51.60 0.00,51.60">
            <neigh lane="road_0"/>
        </lane>
    </edge>
    <edge id="road" from="r0" to="r1" priority="-1">
        <lane id="road_0" index="0" speed="13.89" length="1000.00" shape="0.00,48.40 1000.00,48.40">
            <neigh lane="-road_0"/>
        </lane>
    </edge>

    <junction id="r0" type="dead_end" x="0.00" y="50.00" incLanes="-road_0" intLanes="" shape="0.00,50.00 0.00,53.20 0.00,50.00"/>
    <junction id="r1" type="dead_end" x="1000.00" y="50.00" incLanes="road_0" intLanes="" shape="1000.00,50.00 1000.00,46.80 1000.00,50.00"/>

</net>
