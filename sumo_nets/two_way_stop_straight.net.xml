<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=38e2d0ef83bffafd2a1b5ff5b3db06b2dd0c64f1fbabff1d570cbdd4f87fd736 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds opposites.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,50.00,600.00,250.00" origBoundary="0.00,50.00,600.00,250.00" projParameter="!"/>

    <edge id=":stop_allway_0" function="internal">
        <lane id=":stop_allway_0_0" index="0" speed="6.51" length="9.03" shape="198.40,157.20 198.05,154.75 197.00,153.00 195.25,151.95 192.80,151.60"/>
    </edge>
    <edge id=":stop_allway_1" function="internal">
        <lane id=":stop_allway_1_0" index="0" speed="11.11" length="14.40" shape="198.40,157.20 198.40,142.80">
            <neigh lane=":stop_allway_7_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_2" function="internal">
        <lane id=":stop_allway_2_0" index="0" speed="8.00" length="14.19" shape="198.40,157.20 198.95,153.35 200.60,150.60 203.35,148.95 207.20,148.40"/>
    </edge>
    <edge id=":stop_allway_3" function="internal">
        <lane id=":stop_allway_3_0" index="0" speed="6.51" length="9.03" shape="207.20,151.60 204.75,151.95 203.00,153.00 201.95,154.75 201.60,157.20"/>
    </edge>
    <edge id=":stop_allway_4" function="internal">
        <lane id=":stop_allway_4_0" index="0" speed="11.11" length="14.40" shape="207.20,151.60 192.80,151.60">
            <neigh lane=":stop_allway_10_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_5" function="internal">
        <lane id=":stop_allway_5_0" index="0" speed="8.00" length="14.19" shape="207.20,151.60 203.35,151.05 200.60,149.40 198.95,146.65 198.40,142.80"/>
    </edge>
    <edge id=":stop_allway_6" function="internal">
        <lane id=":stop_allway_6_0" index="0" speed="6.51" length="9.03" shape="201.60,142.80 201.95,145.25 203.00,147.00 204.75,148.05 207.20,148.40"/>
    </edge>
    <edge id=":stop_allway_7" function="internal">
        <lane id=":stop_allway_7_0" index="0" speed="11.11" length="14.40" shape="201.60,142.80 201.60,157.20">
            <neigh lane=":stop_allway_1_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_8" function="internal">
        <lane id=":stop_allway_8_0" index="0" speed="8.00" length="14.19" shape="201.60,142.80 201.05,146.65 199.40,149.40 196.65,151.05 192.80,151.60"/>
    </edge>
    <edge id=":stop_allway_9" function="internal">
        <lane id=":stop_allway_9_0" index="0" speed="6.51" length="9.03" shape="192.80,148.40 195.25,148.05 197.00,147.00 198.05,145.25 198.40,142.80"/>
    </edge>
    <edge id=":stop_allway_10" function="internal">
        <lane id=":stop_allway_10_0" index="0" speed="11.11" length="14.40" shape="192.80,148.40 207.20,148.40">
            <neigh lane=":stop_allway_4_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_11" function="internal">
        <lane id=":stop_allway_11_0" index="0" speed="8.00" length="14.19" shape="192.80,148.40 196.65,148.95 199.40,150.60 201.05,153.35 201.60,157.20"/>
    </edge>
    <edge id=":stop_prio_0" function="internal">
        <lane id=":stop_prio_0_0" index="0" speed="6.51" length="9.03" shape="398.40,157.20 398.05,154.75 397.00,153.00 395.25,151.95 392.80,151.60"/>
    </edge>
    <edge id=":stop_prio_1" function="internal">
        <lane id=":stop_prio_1_0" index="0" speed="11.11" length="14.40" shape="398.40,157.20 398.40,142.80">
            <neigh lane=":stop_prio_7_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_2" function="internal">
        <lane id=":stop_prio_2_0" index="0" speed="8.00" length="4.07" shape="398.40,157.20 398.95,153.35 399.04,153.20"/>
    </edge>
    <edge id=":stop_prio_12" function="internal">
        <lane id=":stop_prio_12_0" index="0" speed="8.00" length="10.13" shape="399.04,153.20 400.60,150.60 403.35,148.95 407.20,148.40"/>
    </edge>
    <edge id=":stop_prio_3" function="internal">
        <lane id=":stop_prio_3_0" index="0" speed="6.51" length="9.03" shape="407.20,151.60 404.75,151.95 403.00,153.00 401.95,154.75 401.60,157.20"/>
    </edge>
    <edge id=":stop_prio_4" function="internal">
        <lane id=":stop_prio_4_0" index="0" speed="11.11" length="14.40" shape="407.20,151.60 392.80,151.60">
            <neigh lane=":stop_prio_10_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_5" function="internal">
        <lane id=":stop_prio_5_0" index="0" speed="8.00" length="14.19" shape="407.20,151.60 403.35,151.05 400.60,149.40 398.95,146.65 398.40,142.80"/>
    </edge>
    <edge id=":stop_prio_6" function="internal">
        <lane id=":stop_prio_6_0" index="0" speed="6.51" length="9.03" shape="401.60,142.80 401.95,145.25 403.00,147.00 404.75,148.05 407.20,148.40"/>
    </edge>
    <edge id=":stop_prio_7" function="internal">
        <lane id=":stop_prio_7_0" index="0" speed="11.11" length="14.40" shape="401.60,142.80 401.60,157.20">
            <neigh lane=":stop_prio_1_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_8" function="internal">
        <lane id=":stop_prio_8_0" index="0" speed="8.00" length="4.07" shape="401.60,142.80 401.05,146.65 400.96,146.80"/>
    </edge>
    <edge id=":stop_prio_13" function="internal">
        <lane id=":stop_prio_13_0" index="0" speed="8.00" length="10.13" shape="400.96,146.80 399.40,149.40 396.65,151.05 392.80,151.60"/>
    </edge>
    <edge id=":stop_prio_9" function="internal">
        <lane id=":stop_prio_9_0" index="0" speed="6.51" length="9.03" shape="392.80,148.40 395.25,148.05 397.00,147.00 398.05,145.25 398.40,142.80"/>
    </edge>
    <edge id=":stop_prio_10" function="internal">
        <lane id=":stop_prio_10_0" index="0" speed="11.11" length="14.40" shape="392.80,148.40 407.20,148.40">
            <neigh lane=":stop_prio_4_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_11" function="internal">
        <lane id=":stop_prio_11_0" index="0" speed="8.00" length="14.19" shape="392.80,148.40 396.65,148.95 399.40,150.60 401.05,153.35 401.60,157.20"/>
    </edge>

    <edge id="-main0" from="stop_allway" to="west_end" priority="1">
        <lane id="-main0_0" index="0" speed="11.11" length="192.80" shape="192.80,151.60 0.00,151.60">
            <neigh lane="main0_0"/>
        </lane>
    </edge>
    <edge id="-main1" from="stop_prio" to="stop_allway" priority="1">
        <lane id="-main1_0" index="0" speed="11.11" length="185.60" shape="392.80,151.60 207.20,151.60">
            <neigh lane="main1_0"/>
        </lane>
    </edge>
    <edge id="-main2" from="east_end" to="stop_prio" priority="1">
        <lane id="-main2_0" index="0" speed="11.11" length="192.80" shape="600.00,151.60 407.20,151.60">
            <neigh lane="main2_0"/>
        </lane>
    </edge>
    <edge id="-side_a0" from="stop_allway" to="a_south" priority="1">
        <lane id="-side_a0_0" index="0" speed="11.11" length="92.80" shape="198.40,142.80 198.40,50.00">
            <neigh lane="side_a0_0"/>
        </lane>
    </edge>
    <edge id="-side_a1" from="a_north" to="stop_allway" priority="1">
        <lane id="-side_a1_0" index="0" speed="11.11" length="92.80" shape="198.40,250.00 198.40,157.20">
            <neigh lane="side_a1_0"/>
        </lane>
    </edge>
    <edge id="-side_p0" from="stop_prio" to="p_south" priority="3">
        <lane id="-side_p0_0" index="0" speed="11.11" length="92.80" shape="398.40,142.80 398.40,50.00">
            <neigh lane="side_p0_0"/>
        </lane>
    </edge>
    <edge id="-side_p1" from="p_north" to="stop_prio" priority="3">
        <lane id="-side_p1_0" index="0" speed="11.11" length="92.80" shape="398.40,250.00 398.40,157.20">
            <neigh lane="side_p1_0"/>
        </lane>
    </edge>
    <edge id="main0" from="west_end" to="stop_allway" priority="1">
        <lane id="main0_0" index="0" speed="11.11" length="192.80" shape="0.00,148.40 192.80,148.40">
            <neigh lane="-main0_0"/>
        </lane>
    </edge>
    <edge id="main1" from="stop_allway" to="stop_prio" priority="1">
        <lane id="main1_0" index="0" speed="11.11" length="185.60" shape="207.20,148.40 392.80,148.40">
            <neigh lane="-main1_0"/>
        </lane>
    </edge>
    <edge id="main2" from="stop_prio" to="east_end" priority="1">
        <lane id="main2_0" index="0" speed="11.11" length="192.80" shape="407.20,148.40 600.00,148.40">
            <neigh lane="-main2_0"/>
        </lane>
    </edge>
    <edge id="side_a0" from="a_south" to="stop_allway" priority="1">
        <lane id="side_a0_0" index="0" speed="11.11" length="92.80" shape="201.60,50.00 201.60,142.80">
            <neigh lane="-side_a0_0"/>
        </lane>
    </edge>
    <edge id="side_a1" from="stop_allway" to="a_north" priority="1">
        <lane id="side_a1_0" index="0" speed="11.11" length="92.80" shape="201.60,157.20 201.60,250.00">
            <neigh lane="-side_a1_0"/>
        </lane>
    </edge>
    <edge id="side_p0" from="p_south" to="stop_prio" priority="3">
        <lane id="side_p0_0" index="0" speed="11.11" length="92.80" shape="401.60,50.00 401.60,142.80">
            <neigh lane="-side_p0_0"/>
        </lane>
    </edge>
    <edge id="side_p1" from="stop_prio" to="p_north" priority="3">
        <lane id="side_p1_0" index="0" speed="11.11" length="92.80" shape="401.60,157.20 401.60,250.00">
            <neigh lane="-side_p1_0"/>
        </lane>
    </edge>

    <junction id="a_north" type="dead_end" x="200.00" y="250.00" incLanes="side_a1_0" intLanes="" shape="200.00,250.00 203.20,250.00 200.00,250.00"/>
    <junction id="a_south" type="dead_end" x="200.00" y="50.00" incLanes="-side_a0_0" intLanes="" shape="200.00,50.00 196.80,50.00 200.00,50.00"/>
    <junction id="east_end" type="dead_end" x="600.00" y="150.00" incLanes="main2_0" intLanes="" shape="600.00,150.00 600.00,146.80 600.00,150.00"/>
    <junction id="p_north" type="dead_end" x="400.00" y="250.00" incLanes="side_p1_0" intLanes="" shape="400.00,250.00 403.20,250.00 400.00,250.00"/>
    <junction id="p_south" type="dead_end" x="400.00" y="50.00" incLanes="-side_p0_0" intLanes="" shape="400.00,50.00 396.80,50.00 400.00,50.00"/>
    <junction id="stop_allway" type="allway_stop" x="200.00" y="150.00" incLanes="-side_a1_0 -main1_0 side_a0_0 main0_0" intLanes=":stop_allway_0_0 :stop_allway_1_0 :stop_allway_2_0 :stop_allway_3_0 :stop_allway_4_0 :stop_allway_5_0 :stop_allway_6_0 :stop_allway_7_0 :stop_allway_8_0 :stop_allway_9_0 :stop_allway_10_0 :stop_allway_11_0" shape="196.80,157.20 203.20,157.20 203.64,154.98 204.20,154.20 204.98,153.64 205.98,153.31 207.20,153.20 207.20,146.80 204.98,146.36 204.20,145.80 203.64,145.02 203.31,144.02 203.20,142.80 196.80,142.80 196.36,145.02 195.80,145.80 195.02,146.36 194.02,146.69 192.80,146.80 192.80,153.20 195.02,153.64 195.80,154.20 196.36,154.98 196.69,155.98">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="stop_prio" type="priority_stop" x="400.00" y="150.00" incLanes="-side_p1_0 -main2_0 side_p0_0 main1_0" intLanes=":stop_prio_0_0 :stop_prio_1_0 :stop_prio_12_0 :stop_prio_3_0 :stop_prio_4_0 :stop_prio_5_0 :stop_prio_6_0 :stop_prio_7_0 :stop_prio_13_0 :stop_prio_9_0 :stop_prio_10_0 :stop_prio_11_0" shape="396.80,157.20 403.20,157.20 403.64,154.98 404.20,154.20 404.98,153.64 405.98,153.31 407.20,153.20 407.20,146.80 404.98,146.36 404.20,145.80 403.64,145.02 403.31,144.02 403.20,142.80 396.80,142.80 396.36,145.02 395.80,145.80 395.02,146.36 394.02,146.69 392.80,146.80 392.80,153.20 395.02,153.64 395.80,154.20 396.36,154.98 396.69,155.98">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="west_end" type="dead_end" x="0.00" y="150.00" incLanes="-main0_0" intLanes="" shape="0.00,150.00 0.00,153.20 0.00,150.00"/>

    <junction id=":stop_prio_12_0" type="internal" x="399.04" y="153.20" incLanes=":stop_prio_2_0 side_p0_0" intLanes=":stop_prio_4_0 :stop_prio_5_0 :stop_prio_6_0 :stop_prio_7_0 :stop_prio_10_0 :stop_prio_11_0"/>
    <junction id=":stop_prio_13_0" type="internal" x="400.96" y="146.80" incLanes=":stop_prio_8_0 -side_p1_0" intLanes=":stop_prio_0_0 :stop_prio_1_0 :stop_prio_4_0 :stop_prio_5_0 :stop_prio_10_0 :stop_prio_11_0"/>

    <connection from="-main1" to="side_a1" fromLane="0" toLane="0" via=":stop_allway_3_0" dir="r" state="w"/>
    <connection from="-main1" to="-main0" fromLane="0" toLane="0" via=":stop_allway_4_0" dir="s" state="w"/>
    <connection from="-main1" to="-side_a0" fromLane="0" toLane="0" via=":stop_allway_5_0" dir="l" state="w"/>
    <connection from="-main2" to="side_p1" fromLane="0" toLane="0" via=":stop_prio_3_0" dir="r" state="s"/>
    <connection from="-main2" to="-main1" fromLane="0" toLane="0" via=":stop_prio_4_0" dir="s" state="s"/>
    <connection from="-main2" to="-side_p0" fromLane="0" toLane="0" via=":stop_prio_5_0" dir="l" state="s"/>
    <connection from="-side_a1" to="-main0" fromLane="0" toLane="0" via=":stop_allway_0_0" dir="r" state="w"/>
    <connection from="-side_a1" to="-side_a0" fromLane="0" toLane="0" via=":stop_allway_1_0" dir="s" state="w"/>
    <connection from="-side_a1" to="main1" fromLane="0" toLane="0" via=":stop_allway_2_0" dir="l" state="w"/>
    <connection from="-side_p1" to="-main1" fromLane="0" toLane="0" via=":stop_prio_0_0" dir="r" state="M"/>
    <connection from="-side_p1" to="-side_p0" fromLane="0" toLane="0" via=":stop_prio_1_0" dir="s" state="M"/>
    <connection from="-side_p1" to="main2" fromLane="0" toLane="0" via=":stop_prio_2_0" dir="l" state="m"/>
    <connection from="main0" to="-side_a0" fromLane="0" toLane="0" via=":stop_allway_9_0" dir="r" state="w"/>
    <connection from="main0" to="main1" fromLane="0" toLane="0" via=":stop_allway_10_0" dir="s" state="w"/>
    <connection from="main0" to="side_a1" fromLane="0" toLane="0" via=":stop_allway_11_0" dir="l" state="w"/>
    <connection from="main1" to="-side_p0" fromLane="0" toLane="0" via=":stop_prio_9_0" dir="r" state="s"/>
    <connection from="main1" to="main2" fromLane="0" toLane="0" via=":stop_prio_10_0" dir="s" state="s"/>
    <connection from="main1" to="side_p1" fromLane="0" toLane="0" via=":stop_prio_11_0" dir="l" state="s"/>
    <connection from="side_a0" to="main1" fromLane="0" toLane="0" via=":stop_allway_6_0" dir="r" state="w"/>
    <connection from="side_a0" to="side_a1" fromLane="0" toLane="0" via=":stop_allway_7_0" dir="s" state="w"/>
    <connection from="side_a0" to="-main0" fromLane="0" toLane="0" via=":stop_allway_8_0" dir="l" state="w"/>
    <connection from="side_p0" to="main2" fromLane="0" toLane="0" via=":stop_prio_6_0" dir="r" state="M"/>
    <connection from="side_p0" to="side_p1" fromLane="0" toLane="0" via=":stop_prio_7_0" dir="s" state="M"/>
    <connection from="side_p0" to="-main1" fromLane="0" toLane="0" via=":stop_prio_8_0" dir="l" state="m"/>

    <connection from=":stop_allway_0" to="-main0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_1" to="-side_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_2" to="main1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_allway_3" to="side_a1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_4" to="-main0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_5" to="-side_a0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_allway_6" to="main1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_7" to="side_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_8" to="-main0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_allway_9" to="-side_a0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_10" to="main1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_11" to="side_a1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_prio_0" to="-main1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_prio_1" to="-side_p0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_prio_2" to="main2" fromLane="0" toLane="0" via=":stop_prio_12_0" dir="l" state="m"/>
    <connection from=":stop_prio_12" to="main2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_prio_3" to="side_p1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_prio_4" to="-main1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_prio_5" to="-side_p0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_prio_6" to="main2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_prio_7" to="side_p1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_prio_8" to="-main1" fromLane="0" toLane="0" via=":stop_prio_13_0" dir="l" state="m"/>
    <connection from=":stop_prio_13" to="-main1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_prio_9" to="-side_p0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_prio_10" to="main2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_prio_11" to="side_p1" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
