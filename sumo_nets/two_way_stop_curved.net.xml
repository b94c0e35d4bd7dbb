<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=8909107a5aa1aae534dba8a45157e0994cad911b11f4a7e57cf9a37820dbf02b netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds opposites.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="10.00,62.24,585.31,237.76" origBoundary="10.00,62.24,585.31,237.76" projParameter="!"/>

    <edge id=":stop_allway_0" function="internal">
        <lane id=":stop_allway_0_0" index="0" speed="6.65" length="9.29" shape="207.51,154.75 205.12,153.92 203.01,154.05 201.20,155.12 199.68,157.16"/>
    </edge>
    <edge id=":stop_allway_1" function="internal">
        <lane id=":stop_allway_1_0" index="0" speed="11.11" length="14.56" shape="207.51,154.75 194.56,148.09">
            <neigh lane=":stop_allway_7_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_2" function="internal">
        <lane id=":stop_allway_2_0" index="0" speed="7.96" length="14.29" shape="207.51,154.75 204.31,152.48 202.63,149.74 202.48,146.52 203.86,142.84"/>
    </edge>
    <edge id=":stop_allway_3" function="internal">
        <lane id=":stop_allway_3_0" index="0" speed="6.45" length="9.03" shape="206.66,144.38 205.80,146.70 205.89,148.73 206.95,150.47 208.98,151.91"/>
    </edge>
    <edge id=":stop_allway_4" function="internal">
        <lane id=":stop_allway_4_0" index="0" speed="11.11" length="14.56" shape="206.66,144.38 199.68,157.16">
            <neigh lane=":stop_allway_10_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_5" function="internal">
        <lane id=":stop_allway_5_0" index="0" speed="8.12" length="14.36" shape="206.66,144.38 204.32,147.52 201.52,149.19 198.27,149.38 194.56,148.09"/>
    </edge>
    <edge id=":stop_allway_6" function="internal">
        <lane id=":stop_allway_6_0" index="0" speed="6.65" length="9.29" shape="196.03,145.25 198.42,146.08 200.53,145.95 202.34,144.88 203.86,142.84"/>
    </edge>
    <edge id=":stop_allway_7" function="internal">
        <lane id=":stop_allway_7_0" index="0" speed="11.11" length="14.56" shape="196.03,145.25 208.98,151.91">
            <neigh lane=":stop_allway_1_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_8" function="internal">
        <lane id=":stop_allway_8_0" index="0" speed="7.96" length="14.29" shape="196.03,145.25 199.23,147.52 200.91,150.26 201.06,153.48 199.68,157.16"/>
    </edge>
    <edge id=":stop_allway_9" function="internal">
        <lane id=":stop_allway_9_0" index="0" speed="6.45" length="9.03" shape="196.88,155.62 197.74,153.30 197.65,151.27 196.59,149.53 194.56,148.09"/>
    </edge>
    <edge id=":stop_allway_10" function="internal">
        <lane id=":stop_allway_10_0" index="0" speed="11.11" length="14.56" shape="196.88,155.62 203.86,142.84">
            <neigh lane=":stop_allway_4_0"/>
        </lane>
    </edge>
    <edge id=":stop_allway_11" function="internal">
        <lane id=":stop_allway_11_0" index="0" speed="8.12" length="14.36" shape="196.88,155.62 199.22,152.48 202.02,150.81 205.27,150.62 208.98,151.91"/>
    </edge>
    <edge id=":stop_prio_0" function="internal">
        <lane id=":stop_prio_0_0" index="0" speed="6.65" length="9.29" shape="395.63,157.16 394.11,155.12 392.30,154.05 390.19,153.92 387.80,154.75"/>
    </edge>
    <edge id=":stop_prio_1" function="internal">
        <lane id=":stop_prio_1_0" index="0" speed="11.11" length="14.56" shape="395.63,157.16 388.65,144.38">
            <neigh lane=":stop_prio_7_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_2" function="internal">
        <lane id=":stop_prio_2_0" index="0" speed="7.96" length="4.09" shape="395.63,157.16 394.25,153.48 394.26,153.32"/>
    </edge>
    <edge id=":stop_prio_12" function="internal">
        <lane id=":stop_prio_12_0" index="0" speed="7.96" length="10.20" shape="394.26,153.32 394.40,150.26 396.08,147.52 399.28,145.25"/>
    </edge>
    <edge id=":stop_prio_3" function="internal">
        <lane id=":stop_prio_3_0" index="0" speed="6.45" length="9.03" shape="400.75,148.09 398.72,149.53 397.66,151.27 397.57,153.30 398.43,155.62"/>
    </edge>
    <edge id=":stop_prio_4" function="internal">
        <lane id=":stop_prio_4_0" index="0" speed="11.11" length="14.56" shape="400.75,148.09 387.80,154.75">
            <neigh lane=":stop_prio_10_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_5" function="internal">
        <lane id=":stop_prio_5_0" index="0" speed="8.12" length="14.36" shape="400.75,148.09 397.04,149.38 393.79,149.19 390.99,147.52 388.65,144.38"/>
    </edge>
    <edge id=":stop_prio_6" function="internal">
        <lane id=":stop_prio_6_0" index="0" speed="6.65" length="9.29" shape="391.45,142.84 392.97,144.88 394.78,145.95 396.89,146.08 399.28,145.25"/>
    </edge>
    <edge id=":stop_prio_7" function="internal">
        <lane id=":stop_prio_7_0" index="0" speed="11.11" length="14.56" shape="391.45,142.84 398.43,155.62">
            <neigh lane=":stop_prio_1_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_8" function="internal">
        <lane id=":stop_prio_8_0" index="0" speed="7.96" length="4.09" shape="391.45,142.84 392.83,146.52 392.82,146.68"/>
    </edge>
    <edge id=":stop_prio_13" function="internal">
        <lane id=":stop_prio_13_0" index="0" speed="7.96" length="10.20" shape="392.82,146.68 392.68,149.74 391.00,152.48 387.80,154.75"/>
    </edge>
    <edge id=":stop_prio_9" function="internal">
        <lane id=":stop_prio_9_0" index="0" speed="6.45" length="9.03" shape="386.33,151.91 388.36,150.47 389.42,148.73 389.51,146.70 388.65,144.38"/>
    </edge>
    <edge id=":stop_prio_10" function="internal">
        <lane id=":stop_prio_10_0" index="0" speed="11.11" length="14.56" shape="386.33,151.91 399.28,145.25">
            <neigh lane=":stop_prio_4_0"/>
        </lane>
    </edge>
    <edge id=":stop_prio_11" function="internal">
        <lane id=":stop_prio_11_0" index="0" speed="8.12" length="14.36" shape="386.33,151.91 390.04,150.62 393.29,150.81 396.09,152.48 398.43,155.62"/>
    </edge>

    <edge id="-main0" from="stop_allway" to="west_end" priority="1" shape="201.77,150.00 192.88,145.43 183.77,141.30 174.46,137.64 164.99,134.45 155.37,131.73 145.62,129.50 135.77,127.76 125.85,126.52 115.88,125.77 105.89,125.52 95.89,125.77 85.92,126.52 76.00,127.76 66.15,129.50 56.40,131.73 46.78,134.45 37.31,137.64 28.00,141.30 18.89,145.43 10.00,150.00">
        <lane id="-main0_0" index="0" speed="11.11" length="192.70" shape="194.56,148.09 192.18,146.87 183.15,142.77 173.91,139.14 164.52,135.98 154.97,133.28 145.30,131.07 135.53,129.34 125.69,128.11 115.80,127.37 105.89,127.12 95.97,127.37 86.08,128.11 76.24,129.34 66.47,131.07 56.80,133.28 47.25,135.98 37.86,139.14 28.62,142.77 19.59,146.87 10.73,151.42">
            <neigh lane="main0_0"/>
        </lane>
    </edge>
    <edge id="-main1" from="stop_prio" to="stop_allway" priority="1" shape="393.54,150.00 384.65,154.57 375.54,158.70 366.23,162.36 356.76,165.55 347.14,168.27 337.39,170.50 327.54,172.24 317.62,173.48 307.65,174.23 297.66,174.48 287.66,174.23 277.69,173.48 267.77,172.24 257.92,170.50 248.17,168.27 238.55,165.55 229.08,162.36 219.77,158.70 210.66,154.57 201.77,150.00">
        <lane id="-main1_0" index="0" speed="11.11" length="185.42" shape="387.80,154.75 385.35,156.01 376.16,160.17 366.78,163.86 357.23,167.08 347.54,169.82 337.71,172.07 327.78,173.82 317.78,175.07 307.73,175.83 297.66,176.08 287.58,175.83 277.53,175.07 267.53,173.82 257.60,172.07 247.77,169.82 238.08,167.08 228.53,163.86 219.15,160.17 209.96,156.01 207.51,154.75">
            <neigh lane="main1_0"/>
        </lane>
    </edge>
    <edge id="-main2" from="east_end" to="stop_prio" priority="1" shape="585.31,150.00 576.42,145.43 567.31,141.30 558.01,137.64 548.53,134.45 538.91,131.73 529.16,129.50 519.31,127.76 509.39,126.52 499.42,125.77 489.43,125.52 479.43,125.77 469.46,126.52 459.54,127.76 449.69,129.50 439.94,131.73 430.32,134.45 420.85,137.64 411.54,141.30 402.43,145.43 393.54,150.00">
        <lane id="-main2_0" index="0" speed="11.11" length="192.70" shape="584.58,151.42 575.72,146.87 566.69,142.77 557.46,139.14 548.06,135.98 538.51,133.28 528.84,131.07 519.07,129.34 509.23,128.11 499.34,127.37 489.43,127.12 479.51,127.37 469.62,128.11 459.78,129.34 450.01,131.07 440.34,133.28 430.79,135.98 421.40,139.14 412.16,142.77 403.13,146.87 400.75,148.09">
            <neigh lane="main2_0"/>
        </lane>
    </edge>
    <edge id="-side_a0" from="stop_allway" to="a_south" priority="1">
        <lane id="-side_a0_0" index="0" speed="11.11" length="92.72" shape="203.86,142.84 248.31,61.47">
            <neigh lane="side_a0_0"/>
        </lane>
    </edge>
    <edge id="-side_a1" from="a_north" to="stop_allway" priority="1">
        <lane id="-side_a1_0" index="0" speed="11.11" length="92.72" shape="152.43,236.99 196.88,155.62">
            <neigh lane="side_a1_0"/>
        </lane>
    </edge>
    <edge id="-side_p0" from="stop_prio" to="p_south" priority="3">
        <lane id="-side_p0_0" index="0" speed="11.11" length="92.72" shape="388.65,144.38 344.20,63.01">
            <neigh lane="side_p0_0"/>
        </lane>
    </edge>
    <edge id="-side_p1" from="p_north" to="stop_prio" priority="3">
        <lane id="-side_p1_0" index="0" speed="11.11" length="92.72" shape="440.08,238.53 395.63,157.16">
            <neigh lane="side_p1_0"/>
        </lane>
    </edge>
    <edge id="main0" from="west_end" to="stop_allway" priority="1" shape="10.00,150.00 18.89,145.43 28.00,141.30 37.31,137.64 46.78,134.45 56.40,131.73 66.15,129.50 76.00,127.76 85.92,126.52 95.89,125.77 105.89,125.52 115.88,125.77 125.85,126.52 135.77,127.76 145.62,129.50 155.37,131.73 164.99,134.45 174.46,137.64 183.77,141.30 192.88,145.43 201.77,150.00">
        <lane id="main0_0" index="0" speed="11.11" length="192.70" shape="9.27,148.58 18.19,143.99 27.38,139.83 36.76,136.14 46.31,132.92 56.00,130.18 65.83,127.93 75.76,126.18 85.76,124.93 95.81,124.17 105.89,123.92 115.96,124.17 126.01,124.93 136.01,126.18 145.94,127.93 155.77,130.18 165.46,132.92 175.01,136.14 184.39,139.83 193.58,143.99 196.03,145.25">
            <neigh lane="-main0_0"/>
        </lane>
    </edge>
    <edge id="main1" from="stop_allway" to="stop_prio" priority="1" shape="201.77,150.00 210.66,154.57 219.77,158.70 229.08,162.36 238.55,165.55 248.17,168.27 257.92,170.50 267.77,172.24 277.69,173.48 287.66,174.23 297.66,174.48 307.65,174.23 317.62,173.48 327.54,172.24 337.39,170.50 347.14,168.27 356.76,165.55 366.23,162.36 375.54,158.70 384.65,154.57 393.54,150.00">
        <lane id="main1_0" index="0" speed="11.11" length="185.42" shape="208.98,151.91 211.36,153.13 220.39,157.23 229.63,160.86 239.02,164.02 248.57,166.72 258.24,168.93 268.01,170.66 277.85,171.89 287.74,172.63 297.66,172.88 307.57,172.63 317.46,171.89 327.30,170.66 337.07,168.93 346.74,166.72 356.29,164.02 365.68,160.86 374.92,157.23 383.95,153.13 386.33,151.91">
            <neigh lane="-main1_0"/>
        </lane>
    </edge>
    <edge id="main2" from="stop_prio" to="east_end" priority="1" shape="393.54,150.00 402.43,145.43 411.54,141.30 420.85,137.64 430.32,134.45 439.94,131.73 449.69,129.50 459.54,127.76 469.46,126.52 479.43,125.77 489.43,125.52 499.42,125.77 509.39,126.52 519.31,127.76 529.16,129.50 538.91,131.73 548.53,134.45 558.01,137.64 567.31,141.30 576.42,145.43 585.31,150.00">
        <lane id="main2_0" index="0" speed="11.11" length="192.70" shape="399.28,145.25 401.73,143.99 410.92,139.83 420.30,136.14 429.85,132.92 439.54,130.18 449.37,127.93 459.30,126.18 469.30,124.93 479.35,124.17 489.43,123.92 499.50,124.17 509.55,124.93 519.55,126.18 529.48,127.93 539.31,130.18 549.00,132.92 558.56,136.14 567.93,139.83 577.12,143.99 586.04,148.58">
            <neigh lane="-main2_0"/>
        </lane>
    </edge>
    <edge id="side_a0" from="a_south" to="stop_allway" priority="1">
        <lane id="side_a0_0" index="0" speed="11.11" length="92.72" shape="251.11,63.01 206.66,144.38">
            <neigh lane="-side_a0_0"/>
        </lane>
    </edge>
    <edge id="side_a1" from="stop_allway" to="a_north" priority="1">
        <lane id="side_a1_0" index="0" speed="11.11" length="92.72" shape="199.68,157.16 155.23,238.53">
            <neigh lane="-side_a1_0"/>
        </lane>
    </edge>
    <edge id="side_p0" from="p_south" to="stop_prio" priority="3">
        <lane id="side_p0_0" index="0" speed="11.11" length="92.72" shape="347.00,61.47 391.45,142.84">
            <neigh lane="-side_p0_0"/>
        </lane>
    </edge>
    <edge id="side_p1" from="stop_prio" to="p_north" priority="3">
        <lane id="side_p1_0" index="0" speed="11.11" length="92.72" shape="398.43,155.62 442.88,236.99">
            <neigh lane="-side_p1_0"/>
        </lane>
    </edge>

    <junction id="a_north" type="dead_end" x="153.83" y="237.76" incLanes="side_a1_0" intLanes="" shape="153.83,237.76 156.64,239.29 153.83,237.76"/>
    <junction id="a_south" type="dead_end" x="249.71" y="62.24" incLanes="-side_a0_0" intLanes="" shape="249.71,62.24 246.90,60.71 249.71,62.24"/>
    <junction id="east_end" type="dead_end" x="585.31" y="150.00" incLanes="main2_0" intLanes="" shape="585.31,150.00 586.77,147.15 585.31,150.00"/>
    <junction id="p_north" type="dead_end" x="441.48" y="237.76" incLanes="side_p1_0" intLanes="" shape="441.48,237.76 444.29,236.23 441.48,237.76"/>
    <junction id="p_south" type="dead_end" x="345.60" y="62.24" incLanes="-side_p0_0" intLanes="" shape="345.60,62.24 342.79,63.77 345.60,62.24"/>
    <junction id="stop_allway" type="allway_stop" x="201.77" y="150.00" incLanes="-main1_0 side_a0_0 main0_0 -side_a1_0" intLanes=":stop_allway_0_0 :stop_allway_1_0 :stop_allway_2_0 :stop_allway_3_0 :stop_allway_4_0 :stop_allway_5_0 :stop_allway_6_0 :stop_allway_7_0 :stop_allway_8_0 :stop_allway_9_0 :stop_allway_10_0 :stop_allway_11_0" shape="206.78,156.17 209.71,150.48 207.95,149.08 207.52,148.23 207.40,147.30 207.58,146.27 208.07,145.14 202.45,142.08 200.93,143.89 200.03,144.34 199.03,144.48 197.94,144.30 196.76,143.83 193.83,149.52 195.59,150.92 196.02,151.77 196.14,152.70 195.96,153.73 195.47,154.86 201.09,157.92 202.61,156.11 203.51,155.66 204.51,155.52 205.60,155.70">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="stop_prio" type="priority_stop" x="393.54" y="150.00" incLanes="-side_p1_0 -main2_0 side_p0_0 main1_0" intLanes=":stop_prio_0_0 :stop_prio_1_0 :stop_prio_12_0 :stop_prio_3_0 :stop_prio_4_0 :stop_prio_5_0 :stop_prio_6_0 :stop_prio_7_0 :stop_prio_13_0 :stop_prio_9_0 :stop_prio_10_0 :stop_prio_11_0" shape="394.22,157.92 399.84,154.86 399.17,152.70 399.29,151.77 399.72,150.92 400.45,150.17 401.48,149.52 398.55,143.83 396.28,144.48 395.28,144.34 394.38,143.89 393.57,143.14 392.86,142.08 387.24,145.14 387.91,147.30 387.79,148.23 387.36,149.08 386.63,149.83 385.60,150.48 388.53,156.17 390.80,155.52 391.80,155.66 392.70,156.11 393.51,156.86">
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
    <junction id="west_end" type="dead_end" x="10.00" y="150.00" incLanes="-main0_0" intLanes="" shape="10.00,150.00 11.46,152.85 10.00,150.00"/>

    <junction id=":stop_prio_12_0" type="internal" x="394.26" y="153.32" incLanes=":stop_prio_2_0 side_p0_0" intLanes=":stop_prio_4_0 :stop_prio_5_0 :stop_prio_6_0 :stop_prio_7_0 :stop_prio_10_0 :stop_prio_11_0"/>
    <junction id=":stop_prio_13_0" type="internal" x="392.82" y="146.68" incLanes=":stop_prio_8_0 -side_p1_0" intLanes=":stop_prio_0_0 :stop_prio_1_0 :stop_prio_4_0 :stop_prio_5_0 :stop_prio_10_0 :stop_prio_11_0"/>

    <connection from="-main1" to="side_a1" fromLane="0" toLane="0" via=":stop_allway_0_0" dir="r" state="w"/>
    <connection from="-main1" to="-main0" fromLane="0" toLane="0" via=":stop_allway_1_0" dir="s" state="w"/>
    <connection from="-main1" to="-side_a0" fromLane="0" toLane="0" via=":stop_allway_2_0" dir="l" state="w"/>
    <connection from="-main2" to="side_p1" fromLane="0" toLane="0" via=":stop_prio_3_0" dir="r" state="s"/>
    <connection from="-main2" to="-main1" fromLane="0" toLane="0" via=":stop_prio_4_0" dir="s" state="s"/>
    <connection from="-main2" to="-side_p0" fromLane="0" toLane="0" via=":stop_prio_5_0" dir="l" state="s"/>
    <connection from="-side_a1" to="-main0" fromLane="0" toLane="0" via=":stop_allway_9_0" dir="r" state="w"/>
    <connection from="-side_a1" to="-side_a0" fromLane="0" toLane="0" via=":stop_allway_10_0" dir="s" state="w"/>
    <connection from="-side_a1" to="main1" fromLane="0" toLane="0" via=":stop_allway_11_0" dir="l" state="w"/>
    <connection from="-side_p1" to="-main1" fromLane="0" toLane="0" via=":stop_prio_0_0" dir="r" state="M"/>
    <connection from="-side_p1" to="-side_p0" fromLane="0" toLane="0" via=":stop_prio_1_0" dir="s" state="M"/>
    <connection from="-side_p1" to="main2" fromLane="0" toLane="0" via=":stop_prio_2_0" dir="l" state="m"/>
    <connection from="main0" to="-side_a0" fromLane="0" toLane="0" via=":stop_allway_6_0" dir="r" state="w"/>
    <connection from="main0" to="main1" fromLane="0" toLane="0" via=":stop_allway_7_0" dir="s" state="w"/>
    <connection from="main0" to="side_a1" fromLane="0" toLane="0" via=":stop_allway_8_0" dir="l" state="w"/>
    <connection from="main1" to="-side_p0" fromLane="0" toLane="0" via=":stop_prio_9_0" dir="r" state="s"/>
    <connection from="main1" to="main2" fromLane="0" toLane="0" via=":stop_prio_10_0" dir="s" state="s"/>
    <connection from="main1" to="side_p1" fromLane="0" toLane="0" via=":stop_prio_11_0" dir="l" state="s"/>
    <connection from="side_a0" to="main1" fromLane="0" toLane="0" via=":stop_allway_3_0" dir="r" state="w"/>
    <connection from="side_a0" to="side_a1" fromLane="0" toLane="0" via=":stop_allway_4_0" dir="s" state="w"/>
    <connection from="side_a0" to="-main0" fromLane="0" toLane="0" via=":stop_allway_5_0" dir="l" state="w"/>
    <connection from="side_p0" to="main2" fromLane="0" toLane="0" via=":stop_prio_6_0" dir="r" state="M"/>
    <connection from="side_p0" to="side_p1" fromLane="0" toLane="0" via=":stop_prio_7_0" dir="s" state="M"/>
    <connection from="side_p0" to="-main1" fromLane="0" toLane="0" via=":stop_prio_8_0" dir="l" state="m"/>

    <connection from=":stop_allway_0" to="side_a1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_1" to="-main0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_2" to="-side_a0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_allway_3" to="main1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_4" to="side_a1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_5" to="-main0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_allway_6" to="-side_a0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_7" to="main1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_8" to="side_a1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":stop_allway_9" to="-main0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":stop_allway_10" to="-side_a0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":stop_allway_11" to="main1" fromLane="0" toLane="0" dir="l" state="M"/>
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
