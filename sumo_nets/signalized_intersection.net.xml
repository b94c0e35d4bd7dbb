<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=03eee0f267431e8db0e1e35a1e9c98d67d384b87517d51effc12f89f8111fccf netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds sidewalks.guess crossings.guess tls.green.time 30 tls.allred.time 2
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="50.00,50.00,450.00,450.00" origBoundary="50.00,50.00,450.00,450.00" projParameter="!"/>

    <edge id=":C_0" function="internal">
        <lane id=":C_0_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" shape="242.00,263.60 241.65,259.75 240.60,257.00 240.40,256.81"/>
    </edge>
    <edge id=":C_1" function="internal">
        <lane id=":C_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" shape="242.00,263.60 242.50,255.50 243.60,250.00 244.70,244.50 245.20,236.40"/>
        <lane id=":C_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" shape="245.20,263.60 245.70,255.50 246.80,250.00 247.90,244.50 248.40,236.40"/>
    </edge>
    <edge id=":C_3" function="internal">
        <lane id=":C_3_0" index="0" disallow="pedestrian" speed="10.36" length="6.91" shape="248.40,263.60 249.35,256.95 249.45,256.78"/>
    </edge>
    <edge id=":C_16" function="internal">
        <lane id=":C_16_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" shape="240.40,256.81 238.85,255.35 236.40,254.80"/>
    </edge>
    <edge id=":C_17" function="internal">
        <lane id=":C_17_0" index="0" disallow="pedestrian" speed="10.36" length="17.60" shape="249.45,256.78 252.20,252.20 256.95,249.35 263.60,248.40"/>
    </edge>
    <edge id=":C_4" function="internal">
        <lane id=":C_4_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" shape="263.60,258.00 259.75,258.35 257.00,259.40 256.81,259.60"/>
    </edge>
    <edge id=":C_5" function="internal">
        <lane id=":C_5_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" shape="263.60,258.00 255.50,257.50 250.00,256.40 244.50,255.30 236.40,254.80"/>
        <lane id=":C_5_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" shape="263.60,254.80 255.50,254.30 250.00,253.20 244.50,252.10 236.40,251.60"/>
    </edge>
    <edge id=":C_7" function="internal">
        <lane id=":C_7_0" index="0" disallow="pedestrian" speed="10.36" length="6.91" shape="263.60,251.60 256.95,250.65 256.78,250.55"/>
    </edge>
    <edge id=":C_18" function="internal">
        <lane id=":C_18_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" shape="256.81,259.60 255.35,261.15 254.80,263.60"/>
    </edge>
    <edge id=":C_19" function="internal">
        <lane id=":C_19_0" index="0" disallow="pedestrian" speed="10.36" length="17.60" shape="256.78,250.55 252.20,247.80 249.35,243.05 248.40,236.40"/>
    </edge>
    <edge id=":C_8" function="internal">
        <lane id=":C_8_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" shape="258.00,236.40 258.35,240.25 259.40,243.00 259.60,243.19"/>
    </edge>
    <edge id=":C_9" function="internal">
        <lane id=":C_9_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" shape="258.00,236.40 257.50,244.50 256.40,250.00 255.30,255.50 254.80,263.60"/>
        <lane id=":C_9_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" shape="254.80,236.40 254.30,244.50 253.20,250.00 252.10,255.50 251.60,263.60"/>
    </edge>
    <edge id=":C_11" function="internal">
        <lane id=":C_11_0" index="0" disallow="pedestrian" speed="10.36" length="6.91" shape="251.60,236.40 250.65,243.05 250.55,243.22"/>
    </edge>
    <edge id=":C_20" function="internal">
        <lane id=":C_20_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" shape="259.60,243.19 261.15,244.65 263.60,245.20"/>
    </edge>
    <edge id=":C_21" function="internal">
        <lane id=":C_21_0" index="0" disallow="pedestrian" speed="10.36" length="17.60" shape="250.55,243.22 247.80,247.80 243.05,250.65 236.40,251.60"/>
    </edge>
    <edge id=":C_12" function="internal">
        <lane id=":C_12_0" index="0" disallow="pedestrian" speed="7.33" length="7.08" shape="236.40,242.00 240.25,241.65 243.00,240.60 243.19,240.40"/>
    </edge>
    <edge id=":C_13" function="internal">
        <lane id=":C_13_0" index="0" disallow="pedestrian" speed="13.89" length="27.45" shape="236.40,242.00 244.50,242.50 250.00,243.60 255.50,244.70 263.60,245.20"/>
        <lane id=":C_13_1" index="1" disallow="pedestrian" speed="13.89" length="27.45" shape="236.40,245.20 244.50,245.70 250.00,246.80 255.50,247.90 263.60,248.40"/>
    </edge>
    <edge id=":C_15" function="internal">
        <lane id=":C_15_0" index="0" disallow="pedestrian" speed="10.36" length="6.91" shape="236.40,248.40 243.05,249.35 243.22,249.45"/>
    </edge>
    <edge id=":C_22" function="internal">
        <lane id=":C_22_0" index="0" disallow="pedestrian" speed="7.33" length="4.64" shape="243.19,240.40 244.65,238.85 245.20,236.40"/>
    </edge>
    <edge id=":C_23" function="internal">
        <lane id=":C_23_0" index="0" disallow="pedestrian" speed="10.36" length="17.60" shape="243.22,249.45 247.80,252.20 250.65,256.95 251.60,263.60"/>
    </edge>
    <edge id=":C_c0" function="crossing" crossingEdges="n_out n_in">
        <lane id=":C_c0_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="256.40,261.60 240.40,261.60" outlineShape="256.40,263.60 240.30,263.60 240.29,261.40 239.96,259.60 240.40,259.60 256.40,259.60 258.72,260.40 258.20,260.60 257.20,261.38 256.60,262.38"/>
    </edge>
    <edge id=":C_c1" function="crossing" crossingEdges="e_out e_in">
        <lane id=":C_c1_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="261.60,243.60 261.60,259.60" outlineShape="263.60,243.50 263.60,259.60 261.40,259.71 259.60,260.04 259.60,259.60 259.60,243.60 260.40,241.28 260.60,241.80 261.38,242.80 262.38,243.40"/>
    </edge>
    <edge id=":C_c2" function="crossing" crossingEdges="s_out s_in">
        <lane id=":C_c2_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="243.60,238.40 259.60,238.40" outlineShape="243.50,236.40 259.60,236.40 259.71,238.60 260.04,240.40 259.60,240.40 243.60,240.40 241.28,239.60 241.80,239.40 242.80,238.62 243.40,237.62"/>
    </edge>
    <edge id=":C_c3" function="crossing" crossingEdges="w_out w_in">
        <lane id=":C_c3_0" index="0" allow="pedestrian" speed="2.78" length="16.00" width="4.00" shape="238.40,256.40 238.40,240.40" outlineShape="236.40,256.40 236.40,240.30 238.60,240.29 240.40,239.96 240.40,240.40 240.40,256.40 239.60,258.72 239.40,258.20 238.62,257.20 237.62,256.60"/>
    </edge>
    <edge id=":C_w0" function="walkingarea">
        <lane id=":C_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="236.40,256.40 236.40,258.40 238.40,263.60 240.40,263.60 240.29,261.40 239.96,259.60 239.40,258.20 238.62,257.20 237.62,256.60"/>
    </edge>
    <edge id=":C_w1" function="walkingarea">
        <lane id=":C_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="256.40,263.60 258.40,263.60 263.60,261.60 263.60,259.60 261.40,259.71 259.60,260.04 258.20,260.60 257.20,261.38 256.60,262.38"/>
    </edge>
    <edge id=":C_w2" function="walkingarea">
        <lane id=":C_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="263.60,243.60 263.60,241.60 261.60,236.40 259.60,236.40 259.71,238.60 260.04,240.40 260.60,241.80 261.38,242.80 262.38,243.40"/>
    </edge>
    <edge id=":C_w3" function="walkingarea">
        <lane id=":C_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.00" width="4.00" shape="243.60,236.40 241.60,236.40 236.40,238.40 236.40,240.40 238.60,240.29 240.40,239.96 241.80,239.40 242.80,238.62 243.40,237.62"/>
    </edge>
    <edge id=":E_w0" function="walkingarea">
        <lane id=":E_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="450.00,259.60 450.00,261.60 450.00,241.60 450.00,243.60"/>
    </edge>
    <edge id=":N_w0" function="walkingarea">
        <lane id=":N_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="240.40,450.00 238.40,450.00 258.40,450.00 256.40,450.00"/>
    </edge>
    <edge id=":S_w0" function="walkingarea">
        <lane id=":S_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="259.60,50.00 261.60,50.00 241.60,50.00 243.60,50.00"/>
    </edge>
    <edge id=":W_w0" function="walkingarea">
        <lane id=":W_w0_0" index="0" allow="pedestrian" speed="2.78" length="18.00" width="2.00" shape="50.00,240.40 50.00,238.40 50.00,258.40 50.00,256.40"/>
    </edge>

    <edge id="e_in" from="E" to="C" priority="-1">
        <lane id="e_in_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="450.00,260.60 263.60,260.60"/>
        <lane id="e_in_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="450.00,258.00 263.60,258.00"/>
        <lane id="e_in_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="450.00,254.80 263.60,254.80"/>
        <lane id="e_in_3" index="3" disallow="pedestrian" speed="13.89" length="186.40" shape="450.00,251.60 263.60,251.60"/>
    </edge>
    <edge id="e_out" from="C" to="E" priority="-1">
        <lane id="e_out_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="263.60,242.60 450.00,242.60"/>
        <lane id="e_out_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="263.60,245.20 450.00,245.20"/>
        <lane id="e_out_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="263.60,248.40 450.00,248.40"/>
    </edge>
    <edge id="n_in" from="N" to="C" priority="-1">
        <lane id="n_in_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="239.40,450.00 239.40,263.60"/>
        <lane id="n_in_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="242.00,450.00 242.00,263.60"/>
        <lane id="n_in_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="245.20,450.00 245.20,263.60"/>
        <lane id="n_in_3" index="3" disallow="pedestrian" speed="13.89" length="186.40" shape="248.40,450.00 248.40,263.60"/>
    </edge>
    <edge id="n_out" from="C" to="N" priority="-1">
        <lane id="n_out_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="257.40,263.60 257.40,450.00"/>
        <lane id="n_out_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="254.80,263.60 254.80,450.00"/>
        <lane id="n_out_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="251.60,263.60 251.60,450.00"/>
    </edge>
    <edge id="s_in" from="S" to="C" priority="-1">
        <lane id="s_in_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="260.60,50.00 260.60,236.40"/>
        <lane id="s_in_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="258.00,50.00 258.00,236.40"/>
        <lane id="s_in_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="254.80,50.00 254.80,236.40"/>
        <lane id="s_in_3" index="3" disallow="pedestrian" speed="13.89" length="186.40" shape="251.60,50.00 251.60,236.40"/>
    </edge>
    <edge id="s_out" from="C" to="S" priority="-1">
        <lane id="s_out_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="242.60,236.40 242.60,50.00"/>
        <lane id="s_out_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="245.20,236.40 245.20,50.00"/>
        <lane id="s_out_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="248.40,236.40 248.40,50.00"/>
    </edge>
    <edge id="w_in" from="W" to="C" priority="-1">
        <lane id="w_in_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="50.00,239.40 236.40,239.40"/>
        <lane id="w_in_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="50.00,242.00 236.40,242.00"/>
        <lane id="w_in_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="50.00,245.20 236.40,245.20"/>
        <lane id="w_in_3" index="3" disallow="pedestrian" speed="13.89" length="186.40" shape="50.00,248.40 236.40,248.40"/>
    </edge>
    <edge id="w_out" from="C" to="W" priority="-1">
        <lane id="w_out_0" index="0" allow="pedestrian" speed="13.89" length="186.40" width="2.00" shape="236.40,257.40 50.00,257.40"/>
        <lane id="w_out_1" index="1" disallow="pedestrian" speed="13.89" length="186.40" shape="236.40,254.80 50.00,254.80"/>
        <lane id="w_out_2" index="2" disallow="pedestrian" speed="13.89" length="186.40" shape="236.40,251.60 50.00,251.60"/>
    </edge>

    <tlLogic id="C" type="static" programID="0" offset="0">
        <phase duration="25" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyygrrrryyygrrrrrrrr"/>
        <phase duration="6"  state="rrrGrrrrrrrGrrrrrrrr"/>
        <phase duration="3"  state="rrryrrrrrrryrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyygrrrryyygrrrr"/>
        <phase duration="6"  state="rrrrrrrGrrrrrrrGrrrr"/>
        <phase duration="3"  state="rrrrrrryrrrrrrryrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="C" type="traffic_light" x="250.00" y="250.00" incLanes="n_in_0 n_in_1 n_in_2 n_in_3 e_in_0 e_in_1 e_in_2 e_in_3 s_in_0 s_in_1 s_in_2 s_in_3 w_in_0 w_in_1 w_in_2 w_in_3 :C_w1_0 :C_w2_0 :C_w3_0 :C_w0_0" intLanes=":C_16_0 :C_1_0 :C_1_1 :C_17_0 :C_18_0 :C_5_0 :C_5_1 :C_19_0 :C_20_0 :C_9_0 :C_9_1 :C_21_0 :C_22_0 :C_13_0 :C_13_1 :C_23_0 :C_c0_0 :C_c1_0 :C_c2_0 :C_c3_0" shape="238.40,263.60 258.40,263.60 258.98,262.49 259.70,262.10 260.71,261.82 262.01,261.66 263.60,261.60 263.60,241.60 262.49,241.02 262.10,240.30 261.82,239.29 261.66,237.99 261.60,236.40 241.60,236.40 241.02,237.51 240.30,237.90 239.29,238.18 237.99,238.34 236.40,238.40 236.40,258.40 237.51,258.98 237.90,259.70 238.18,260.71 238.34,262.01">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="E" type="dead_end" x="450.00" y="250.00" incLanes="e_out_0 e_out_1 e_out_2" intLanes="" shape="450.00,250.00 450.00,241.60 450.00,250.00"/>
    <junction id="N" type="dead_end" x="250.00" y="450.00" incLanes="n_out_0 n_out_1 n_out_2" intLanes="" shape="250.00,450.00 258.40,450.00 250.00,450.00"/>
    <junction id="S" type="dead_end" x="250.00" y="50.00" incLanes="s_out_0 s_out_1 s_out_2" intLanes="" shape="250.00,50.00 241.60,50.00 250.00,50.00"/>
    <junction id="W" type="dead_end" x="50.00" y="250.00" incLanes="w_out_0 w_out_1 w_out_2" intLanes="" shape="50.00,250.00 50.00,258.40 50.00,250.00"/>

    <junction id=":C_16_0" type="internal" x="240.40" y="256.81" incLanes=":C_0_0" intLanes=":C_5_0 :C_5_1 :C_11_0 :C_c0_0 :C_c3_0"/>
    <junction id=":C_17_0" type="internal" x="249.45" y="256.78" incLanes=":C_3_0 s_in_1 s_in_2" intLanes=":C_5_0 :C_5_1 :C_7_0 :C_8_0 :C_9_0 :C_9_1 :C_13_0 :C_13_1 :C_15_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_18_0" type="internal" x="256.81" y="259.60" incLanes=":C_4_0" intLanes=":C_9_0 :C_9_1 :C_15_0 :C_c0_0 :C_c1_0"/>
    <junction id=":C_19_0" type="internal" x="256.78" y="250.55" incLanes=":C_7_0 w_in_1 w_in_2" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_9_0 :C_9_1 :C_11_0 :C_12_0 :C_13_0 :C_13_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_20_0" type="internal" x="259.60" y="243.19" incLanes=":C_8_0" intLanes=":C_3_0 :C_13_0 :C_13_1 :C_c1_0 :C_c2_0"/>
    <junction id=":C_21_0" type="internal" x="250.55" y="243.22" incLanes=":C_11_0 n_in_1 n_in_2" intLanes=":C_0_0 :C_1_0 :C_1_1 :C_5_0 :C_5_1 :C_7_0 :C_13_0 :C_13_1 :C_15_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_22_0" type="internal" x="243.19" y="240.40" incLanes=":C_12_0" intLanes=":C_1_0 :C_1_1 :C_7_0 :C_c2_0 :C_c3_0"/>
    <junction id=":C_23_0" type="internal" x="243.22" y="249.45" incLanes=":C_15_0 e_in_1 e_in_2" intLanes=":C_1_0 :C_1_1 :C_3_0 :C_4_0 :C_5_0 :C_5_1 :C_9_0 :C_9_1 :C_11_0 :C_c0_0 :C_c3_0"/>

    <connection from="e_in" to="n_out" fromLane="1" toLane="1" via=":C_4_0" tl="C" linkIndex="4" dir="r" state="o"/>
    <connection from="e_in" to="w_out" fromLane="1" toLane="1" via=":C_5_0" tl="C" linkIndex="5" dir="s" state="o"/>
    <connection from="e_in" to="w_out" fromLane="2" toLane="2" via=":C_5_1" tl="C" linkIndex="6" dir="s" state="o"/>
    <connection from="e_in" to="s_out" fromLane="3" toLane="2" via=":C_7_0" tl="C" linkIndex="7" dir="l" state="o"/>
    <connection from="n_in" to="w_out" fromLane="1" toLane="1" via=":C_0_0" tl="C" linkIndex="0" dir="r" state="o"/>
    <connection from="n_in" to="s_out" fromLane="1" toLane="1" via=":C_1_0" tl="C" linkIndex="1" dir="s" state="o"/>
    <connection from="n_in" to="s_out" fromLane="2" toLane="2" via=":C_1_1" tl="C" linkIndex="2" dir="s" state="o"/>
    <connection from="n_in" to="e_out" fromLane="3" toLane="2" via=":C_3_0" tl="C" linkIndex="3" dir="l" state="o"/>
    <connection from="s_in" to="e_out" fromLane="1" toLane="1" via=":C_8_0" tl="C" linkIndex="8" dir="r" state="o"/>
    <connection from="s_in" to="n_out" fromLane="1" toLane="1" via=":C_9_0" tl="C" linkIndex="9" dir="s" state="o"/>
    <connection from="s_in" to="n_out" fromLane="2" toLane="2" via=":C_9_1" tl="C" linkIndex="10" dir="s" state="o"/>
    <connection from="s_in" to="w_out" fromLane="3" toLane="2" via=":C_11_0" tl="C" linkIndex="11" dir="l" state="o"/>
    <connection from="w_in" to="s_out" fromLane="1" toLane="1" via=":C_12_0" tl="C" linkIndex="12" dir="r" state="o"/>
    <connection from="w_in" to="e_out" fromLane="1" toLane="1" via=":C_13_0" tl="C" linkIndex="13" dir="s" state="o"/>
    <connection from="w_in" to="e_out" fromLane="2" toLane="2" via=":C_13_1" tl="C" linkIndex="14" dir="s" state="o"/>
    <connection from="w_in" to="n_out" fromLane="3" toLane="2" via=":C_15_0" tl="C" linkIndex="15" dir="l" state="o"/>

    <connection from=":C_0" to="w_out" fromLane="0" toLane="1" via=":C_16_0" dir="r" state="m"/>
    <connection from=":C_16" to="w_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_1" to="s_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_1" to="s_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_3" to="e_out" fromLane="0" toLane="2" via=":C_17_0" dir="l" state="m"/>
    <connection from=":C_17" to="e_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_4" to="n_out" fromLane="0" toLane="1" via=":C_18_0" dir="r" state="m"/>
    <connection from=":C_18" to="n_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_5" to="w_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_5" to="w_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_7" to="s_out" fromLane="0" toLane="2" via=":C_19_0" dir="l" state="m"/>
    <connection from=":C_19" to="s_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_8" to="e_out" fromLane="0" toLane="1" via=":C_20_0" dir="r" state="m"/>
    <connection from=":C_20" to="e_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_9" to="n_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_9" to="n_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_11" to="w_out" fromLane="0" toLane="2" via=":C_21_0" dir="l" state="m"/>
    <connection from=":C_21" to="w_out" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":C_12" to="s_out" fromLane="0" toLane="1" via=":C_22_0" dir="r" state="m"/>
    <connection from=":C_22" to="s_out" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":C_13" to="e_out" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":C_13" to="e_out" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":C_15" to="n_out" fromLane="0" toLane="2" via=":C_23_0" dir="l" state="m"/>
    <connection from=":C_23" to="n_out" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":C_c0" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c1" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c2" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_c3" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w0" to=":C_c3" fromLane="0" toLane="0" tl="C" linkIndex="19" dir="s" state="M"/>
    <connection from=":C_w0" to="w_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_in" to=":C_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w1" to=":C_c0" fromLane="0" toLane="0" tl="C" linkIndex="16" dir="s" state="M"/>
    <connection from=":C_w1" to="n_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_in" to=":C_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w2" to=":C_c1" fromLane="0" toLane="0" tl="C" linkIndex="17" dir="s" state="M"/>
    <connection from=":C_w2" to="e_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_in" to=":C_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C_w3" to=":C_c2" fromLane="0" toLane="0" tl="C" linkIndex="18" dir="s" state="M"/>
    <connection from=":C_w3" to="s_out" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_in" to=":C_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E_w0" to="e_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="e_out" to=":E_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N_w0" to="n_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="n_out" to=":N_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S_w0" to="s_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="s_out" to=":S_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W_w0" to="w_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="w_out" to=":W_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
