<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=6586a59006ebf48b403f7b55bdc63a6a26682ac42e60d20bdc44c078d4f75645 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5 sidewalks.guess crossings.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="113.47,109.07,922.33,718.43" origBoundary="113.47,109.07,922.33,718.43" projParameter="!"/>

    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="918.28,232.27 918.28,234.27 918.28,223.87 918.28,225.87"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="922.33,373.94 922.33,375.94 922.33,359.14 922.33,361.14"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="898.40,570.87 898.40,572.87 898.40,562.47 898.40,564.47"/>
    </edge>
    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="6.76" length="4.92" shape="255.84,277.11 255.26,274.81 254.02,273.16 253.59,272.94"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.17" shape="255.84,277.11 255.43,272.62 255.24,269.55 255.19,266.47 255.19,261.97"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" disallow="pedestrian" speed="8.46" length="3.69" shape="255.84,277.11 256.09,273.42"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" disallow="pedestrian" speed="6.76" length="4.21" shape="253.59,272.94 252.13,272.18 249.59,271.85"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" disallow="pedestrian" speed="8.46" length="11.16" shape="256.09,273.42 257.65,270.53 260.49,268.43 264.63,267.13"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" disallow="pedestrian" speed="7.06" length="10.04" shape="265.23,270.27 262.32,271.16 260.32,272.54 259.22,274.42 259.02,276.80"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.76" shape="265.23,270.27 260.63,271.14 257.46,271.61 254.26,271.81 249.59,271.85"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" disallow="pedestrian" speed="7.85" length="15.60" shape="265.23,270.27 260.84,270.47 257.70,269.15 255.82,266.32 255.19,261.97"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" disallow="pedestrian" speed="6.33" length="5.41" shape="258.39,261.97 258.78,264.67 259.95,266.43 260.47,266.65"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.86" shape="258.39,261.97 258.39,266.38 258.44,269.40 258.63,272.41 259.02,276.80"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" disallow="pedestrian" speed="8.23" length="4.57" shape="258.39,261.97 257.84,266.29 257.74,266.48"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="260.47,266.65 261.90,267.25 264.63,267.13"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" disallow="pedestrian" speed="8.23" length="10.50" shape="257.74,266.48 256.19,269.38 253.44,271.23 249.59,271.85"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" disallow="pedestrian" speed="6.79" length="9.92" shape="249.59,268.65 252.04,268.23 253.79,266.98 254.84,264.89 255.19,261.97"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.16" shape="249.59,268.65 254.08,268.61 257.16,268.42 260.21,267.96 264.63,267.13"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" disallow="pedestrian" speed="8.22" length="13.94" shape="249.59,268.65 253.43,269.16 256.28,270.69 258.14,273.24 259.02,276.80"/>
    </edge>
    <edge id=":J00_c0" function="crossing" crossingEdges="J00_J01 J01_J00">
        <lane id=":J00_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="260.42,274.66 254.05,275.27" outlineShape="260.61,276.65 254.24,277.26 254.14,277.27 254.01,276.09 253.56,275.14 252.90,274.40 252.01,273.87 250.92,273.56 263.74,272.34 262.64,272.82 261.66,273.55 261.00,274.43 260.65,275.46"/>
    </edge>
    <edge id=":J00_c1" function="crossing" crossingEdges="J00_J10 J10_J00">
        <lane id=":J00_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="262.36,265.93 263.56,272.22" outlineShape="264.33,265.56 265.53,271.84 263.93,272.26 262.64,272.82 261.77,273.47 261.60,272.59 260.40,266.30 260.43,264.20 260.47,264.33 261.07,265.07 261.92,265.52 263.00,265.69"/>
    </edge>
    <edge id=":J00_c2" function="crossing" crossingEdges="J00_S0 S0_J00">
        <lane id=":J00_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="253.59,263.97 259.99,263.97" outlineShape="253.49,261.97 259.99,261.97 260.11,263.29 260.47,264.33 261.07,265.07 261.92,265.52 262.05,265.54 259.99,265.97 253.59,265.97 252.38,265.97 252.59,265.78 253.15,264.79 253.48,263.52"/>
    </edge>
    <edge id=":J00_c3" function="crossing" crossingEdges="J00_W0 W0_J00">
        <lane id=":J00_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="251.59,273.45 251.59,267.05" outlineShape="249.59,273.45 249.59,267.05 250.81,266.91 251.81,266.49 252.59,265.78 253.14,264.80 253.59,267.05 253.59,273.45 253.59,275.20 252.90,274.40 252.01,273.87 250.91,273.56"/>
    </edge>
    <edge id=":J00_w0" function="walkingarea">
        <lane id=":J00_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="249.59,273.45 249.59,275.45 252.25,277.45 254.24,277.26 254.01,276.09 253.56,275.14 252.90,274.40 252.01,273.87 250.91,273.56"/>
    </edge>
    <edge id=":J00_w1" function="walkingarea">
        <lane id=":J00_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.06" width="4.00" shape="260.61,276.65 262.60,276.46 265.90,273.81 265.53,271.84 263.93,272.26 262.64,272.82 261.66,273.55 261.00,274.43 260.65,275.46"/>
    </edge>
    <edge id=":J00_w2" function="walkingarea">
        <lane id=":J00_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="264.33,265.56 263.95,263.59 261.99,261.97 259.99,261.97 260.11,263.29 260.47,264.33 261.07,265.07 261.92,265.52 263.00,265.69"/>
    </edge>
    <edge id=":J00_w3" function="walkingarea">
        <lane id=":J00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.82" width="4.00" shape="253.59,261.97 251.59,261.97 249.59,265.05 249.59,267.05 250.81,266.91 251.81,266.49 252.59,265.78 253.15,264.79 253.48,263.52"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="7.01" length="10.06" shape="274.61,399.95 272.21,400.10 270.31,401.17 268.91,403.16 268.02,406.07"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.11" shape="274.61,399.95 270.21,399.48 267.18,399.27 264.15,399.22 259.71,399.23"/>
        <lane id=":J01_1_1" index="1" disallow="pedestrian" speed="11.11" length="15.11" shape="274.97,396.77 270.46,396.29 267.36,396.07 264.25,396.02 259.71,396.03"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="9.52" length="17.23" shape="274.97,396.77 271.47,395.62 268.81,393.05 266.98,389.08 265.98,383.70"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="7.54" length="6.28" shape="269.17,383.39 269.80,386.21 271.10,388.32 271.85,388.85"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.82" shape="269.17,383.39 269.65,389.76 269.65,394.78 269.12,399.78 268.02,406.07"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="8.74" length="5.69" shape="269.17,383.39 269.03,388.92 268.97,389.07"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" disallow="pedestrian" speed="7.54" length="4.21" shape="271.85,388.85 273.07,389.72 275.70,390.41"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" disallow="pedestrian" speed="8.74" length="12.67" shape="268.97,389.07 267.41,392.87 264.30,395.24 259.71,396.03"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" disallow="pedestrian" speed="6.62" length="10.05" shape="259.71,389.63 262.67,389.26 264.70,388.15 265.80,386.29 265.98,383.70"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" disallow="pedestrian" speed="11.11" length="15.84" shape="259.71,389.63 264.47,389.62 267.73,389.68 270.97,389.90 275.70,390.41"/>
        <lane id=":J01_8_1" index="1" disallow="pedestrian" speed="11.11" length="15.84" shape="259.71,392.83 264.36,392.82 267.54,392.88 270.72,393.10 275.34,393.59"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" disallow="pedestrian" speed="8.53" length="18.61" shape="259.71,392.83 264.29,393.66 267.21,396.14 268.45,400.28 268.02,406.07"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" disallow="pedestrian" speed="6.33" length="5.41" shape="264.88,405.47 265.00,402.74 264.18,400.79 263.71,400.48"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.92" shape="264.88,405.47 265.97,399.32 266.49,394.63 266.47,389.92 265.98,383.70"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" disallow="pedestrian" speed="9.08" length="6.01" shape="264.88,405.47 266.45,399.93 266.57,399.72"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="263.71,400.48 262.42,399.62 259.71,399.23"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" disallow="pedestrian" speed="9.08" length="11.52" shape="266.57,399.72 268.71,396.10 271.68,393.99 275.34,393.59"/>
    </edge>
    <edge id=":J01_c0" function="crossing" crossingEdges="J01_J11 J11_J01">
        <lane id=":J01_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="273.90,388.59 272.44,401.31" outlineShape="275.89,388.72 274.42,401.64 273.23,401.55 272.19,401.88 271.30,402.53 270.58,403.49 270.04,404.69 272.08,386.87 272.28,387.16 273.25,387.96 274.45,388.52"/>
    </edge>
    <edge id=":J01_c1" function="crossing" crossingEdges="J01_J00 J00_J01">
        <lane id=":J01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="264.58,385.84 270.95,385.23" outlineShape="264.39,383.85 270.76,383.24 270.86,383.23 271.04,384.80 271.54,386.11 272.25,387.12 271.14,387.23 264.77,387.83 262.49,387.56 263.42,386.98 264.05,386.17 264.37,385.13"/>
    </edge>
    <edge id=":J01_c2" function="crossing" crossingEdges="J01_W1 W1_J01">
        <lane id=":J01_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="261.71,400.83 261.71,388.03" outlineShape="259.71,400.83 259.71,388.03 261.25,387.91 262.49,387.57 263.42,386.98 263.71,386.60 263.71,388.03 263.71,400.83 263.29,402.89 263.27,402.76 262.82,401.91 262.08,401.31 261.04,400.95"/>
    </edge>
    <edge id=":J01_c3" function="crossing" crossingEdges="J01_J02 J02_J01">
        <lane id=":J01_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="269.97,404.40 263.68,403.20" outlineShape="269.59,406.37 263.30,405.17 263.43,403.84 263.27,402.76 262.82,401.91 262.08,401.31 261.95,401.27 264.05,401.24 270.34,402.44 271.24,402.61 270.58,403.49 270.00,404.77"/>
    </edge>
    <edge id=":J01_w0" function="walkingarea">
        <lane id=":J01_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.04" width="4.00" shape="269.59,406.37 271.56,406.74 274.20,403.52 274.43,401.54 273.23,401.55 272.19,401.88 271.30,402.53 270.58,403.49 270.00,404.77"/>
    </edge>
    <edge id=":J01_w1" function="walkingarea">
        <lane id=":J01_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.46" width="4.00" shape="275.88,388.82 276.11,386.83 272.75,383.05 270.76,383.24 271.04,384.80 271.54,386.11 272.28,387.16 273.25,387.96 274.45,388.52"/>
    </edge>
    <edge id=":J01_w2" function="walkingarea">
        <lane id=":J01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.72" width="4.00" shape="264.39,383.85 262.40,384.04 259.71,386.03 259.71,388.03 261.25,387.91 262.49,387.57 263.42,386.98 264.05,386.17 264.37,385.13"/>
    </edge>
    <edge id=":J01_w3" function="walkingarea">
        <lane id=":J01_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="259.71,400.83 259.71,402.83 261.34,404.79 263.30,405.17 263.43,403.84 263.27,402.76 262.82,401.91 262.08,401.31 261.04,400.95"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="231.87,585.93 231.52,583.48 230.47,581.73 228.72,580.68 226.27,580.33"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.08" shape="231.87,585.93 231.92,581.16 232.13,577.90 232.62,574.66 233.51,569.97"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="8.47" length="15.42" shape="231.87,585.93 232.50,582.08 234.40,579.26 237.56,577.47 241.99,576.71"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="7.07" length="6.07" shape="242.15,579.91 239.05,580.41 236.84,581.59 236.59,581.93"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.88" shape="242.15,579.91 226.27,580.33"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="7.83" length="4.68" shape="242.15,579.91 237.62,579.48 237.51,579.41"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" disallow="pedestrian" speed="7.07" length="4.39" shape="236.59,581.93 235.51,583.42 235.07,585.93"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" disallow="pedestrian" speed="7.83" length="11.32" shape="237.51,579.41 234.67,577.68 233.30,574.51 233.51,569.97"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" disallow="pedestrian" speed="6.29" length="9.88" shape="236.65,570.57 236.53,573.38 237.37,575.34 239.19,576.45 241.99,576.71"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.48" shape="236.65,570.57 235.80,575.09 235.32,578.20 235.11,581.34 235.07,585.93"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" disallow="pedestrian" speed="9.01" length="15.64" shape="236.65,570.57 235.31,574.84 233.13,577.89 230.12,579.72 226.27,580.33"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" disallow="pedestrian" speed="7.69" length="7.08" shape="226.27,577.13 228.93,576.68 231.02,575.34 232.09,573.77"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.73" shape="226.27,577.13 241.99,576.71"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" disallow="pedestrian" speed="8.00" length="3.89" shape="226.27,577.13 230.12,577.68"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" disallow="pedestrian" speed="7.69" length="4.09" shape="232.09,573.77 232.55,573.10 233.51,569.97"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.30" shape="230.12,577.68 232.87,579.33 234.52,582.08 235.07,585.93"/>
    </edge>
    <edge id=":J02_c0" function="crossing" crossingEdges="J02_N0 N0_J02">
        <lane id=":J02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="236.67,583.93 230.27,583.93" outlineShape="236.77,585.93 230.17,585.93 226.27,581.93 226.27,583.93 228.27,585.93 230.27,585.93 226.27,581.93 239.77,581.93 239.14,582.12 238.06,582.75 237.29,583.59 236.82,584.65"/>
    </edge>
    <edge id=":J02_c1" function="crossing" crossingEdges="J02_J12 J12_J02">
        <lane id=":J02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="239.91,575.21 240.23,581.60" outlineShape="241.91,575.11 242.23,581.50 240.53,581.70 239.14,582.12 238.28,582.62 238.23,581.70 237.92,575.31 238.25,573.25 238.72,574.16 239.49,574.74 240.55,575.06"/>
    </edge>
    <edge id=":J02_c2" function="crossing" crossingEdges="J02_J01 J01_J02">
        <lane id=":J02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="231.56,571.64 237.85,572.84" outlineShape="231.94,569.67 238.23,570.87 238.09,572.23 238.26,573.33 238.72,574.16 239.49,574.74 237.48,574.80 231.19,573.60 230.42,573.46 230.81,572.93 231.47,571.46"/>
    </edge>
    <edge id=":J02_c3" function="crossing" crossingEdges="J02_W2 W2_J02">
        <lane id=":J02_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="228.27,581.93 228.27,575.53" outlineShape="226.27,581.93 226.27,575.53 227.69,575.37 228.92,574.88 229.96,574.07 230.27,573.66 230.27,585.93 230.16,584.71 229.83,583.71 229.27,582.93 228.49,582.37 227.49,582.04"/>
    </edge>
    <edge id=":J02_w0" function="walkingarea">
        <lane id=":J02_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="226.27,581.93 226.27,583.93 228.27,585.93 230.27,585.93 230.16,584.71 229.83,583.71 229.27,582.93 228.49,582.37 227.49,582.04"/>
    </edge>
    <edge id=":J02_w1" function="walkingarea">
        <lane id=":J02_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.21" width="4.00" shape="236.67,585.93 238.67,585.93 242.32,583.50 242.23,581.50 240.53,581.70 239.14,582.12 238.06,582.75 237.29,583.59 236.82,584.65"/>
    </edge>
    <edge id=":J02_w2" function="walkingarea">
        <lane id=":J02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="241.91,575.11 241.81,573.11 240.19,571.25 238.23,570.87 238.09,572.23 238.26,573.33 238.72,574.16 239.49,574.74 240.55,575.06"/>
    </edge>
    <edge id=":J02_w3" function="walkingarea">
        <lane id=":J02_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.85" width="4.00" shape="231.94,569.67 229.97,569.30 226.27,573.53 226.27,575.53 227.69,575.37 228.92,574.88 229.96,574.07 230.81,572.93 231.47,571.46"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="6.85" length="6.79" shape="474.13,233.82 471.53,233.58 469.47,234.52 468.35,236.07"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.39" shape="474.13,233.82 469.45,232.63 466.13,232.28 462.78,232.63 458.01,233.53"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" disallow="pedestrian" speed="8.33" length="4.32" shape="474.13,233.82 470.37,232.28 470.17,232.11"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" disallow="pedestrian" speed="6.85" length="4.09" shape="468.35,236.07 467.95,236.62 466.97,239.89"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" disallow="pedestrian" speed="8.33" length="9.91" shape="470.17,232.11 467.69,230.10 466.08,227.30 465.54,223.86"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="7.62" length="5.96" shape="468.74,223.86 469.13,226.20 470.31,228.13 471.36,228.94"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.17" shape="468.74,223.86 468.67,228.65 468.41,231.92 467.87,235.17 466.97,239.89"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="8.33" length="3.53" shape="468.74,223.86 468.07,227.32"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" disallow="pedestrian" speed="7.62" length="4.10" shape="471.36,228.94 472.27,229.64 475.01,230.74"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" disallow="pedestrian" speed="8.33" length="12.25" shape="468.07,227.32 466.06,230.09 462.70,232.16 458.01,233.53"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" disallow="pedestrian" speed="7.74" length="6.76" shape="457.41,230.39 460.97,229.40 463.51,227.98 463.61,227.86"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" disallow="pedestrian" speed="8.33" length="17.89" shape="457.41,230.39 462.62,229.41 466.28,229.04 469.90,229.44 475.01,230.74"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" disallow="pedestrian" speed="7.79" length="4.87" shape="457.41,230.39 462.27,230.15"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" disallow="pedestrian" speed="7.74" length="4.57" shape="463.61,227.86 465.03,226.13 465.54,223.86"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" disallow="pedestrian" speed="7.79" length="12.31" shape="462.27,230.15 462.41,230.14 465.67,231.64 467.19,234.89 466.97,239.89"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" disallow="pedestrian" speed="6.21" length="6.19" shape="463.83,239.31 463.96,236.27 463.03,234.29 462.15,233.89"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.59" shape="463.83,239.31 464.69,234.76 465.21,231.63 465.47,228.48 465.54,223.86"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" disallow="pedestrian" speed="8.28" length="5.12" shape="463.83,239.31 465.30,234.58 465.40,234.45"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="462.15,233.89 461.05,233.38 458.01,233.53"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" disallow="pedestrian" speed="8.28" length="11.27" shape="465.40,234.45 467.65,231.58 470.89,230.30 475.01,230.74"/>
    </edge>
    <edge id=":J10_c0" function="crossing" crossingEdges="J10_J20 J20_J10">
        <lane id=":J10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="473.52,228.65 471.77,234.81" outlineShape="475.45,229.20 473.69,235.36 472.42,235.17 471.32,235.38 470.38,235.99 469.88,236.64 469.84,234.26 471.60,228.11 471.83,227.31 472.61,227.96 473.89,228.65"/>
    </edge>
    <edge id=":J10_c1" function="crossing" crossingEdges="J10_S1 S1_J10">
        <lane id=":J10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="463.94,225.86 470.34,225.86" outlineShape="463.94,223.86 470.34,223.86 470.48,225.09 470.91,226.18 471.62,227.14 472.48,227.86 460.44,227.86 460.91,227.68 462.23,226.92 463.18,226.03 463.75,225.01"/>
    </edge>
    <edge id=":J10_c2" function="crossing" crossingEdges="J10_J00 J00_J10">
        <lane id=":J10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="460.28,234.73 459.08,228.44" outlineShape="458.31,235.10 457.11,228.81 459.20,228.31 460.91,227.68 461.04,228.06 462.24,234.35 462.21,236.43 461.71,235.62 460.90,235.13 459.76,234.95"/>
    </edge>
    <edge id=":J10_c3" function="crossing" crossingEdges="J10_J11 J11_J10">
        <lane id=":J10_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="468.91,238.21 462.62,237.05" outlineShape="468.55,240.18 462.25,239.02 462.39,237.57 462.21,236.43 461.71,235.62 460.90,235.13 462.98,235.09 469.27,236.25 470.07,236.39 469.61,236.99 469.00,238.39"/>
    </edge>
    <edge id=":J10_w0" function="walkingarea">
        <lane id=":J10_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.23" width="4.00" shape="468.55,240.18 470.52,240.54 473.14,237.28 473.69,235.36 472.42,235.17 471.32,235.38 470.38,235.99 469.61,236.99 469.00,238.39"/>
    </edge>
    <edge id=":J10_w1" function="walkingarea">
        <lane id=":J10_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.34" width="4.00" shape="475.45,229.20 476.00,227.28 472.34,223.86 470.34,223.86 470.48,225.09 470.91,226.18 471.62,227.14 472.61,227.96 473.89,228.65"/>
    </edge>
    <edge id=":J10_w2" function="walkingarea">
        <lane id=":J10_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.08" width="4.00" shape="463.94,223.86 461.94,223.86 456.74,226.85 457.11,228.81 459.20,228.31 460.91,227.68 462.23,226.92 463.18,226.03 463.75,225.01"/>
    </edge>
    <edge id=":J10_w3" function="walkingarea">
        <lane id=":J10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="458.31,235.10 458.69,237.07 460.29,238.66 462.25,239.02 462.39,237.57 462.21,236.43 461.71,235.62 460.90,235.13 459.76,234.95"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="6.98" length="5.11" shape="432.23,423.24 431.77,420.89 430.63,419.12 430.12,418.79"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.84" shape="432.23,423.24 432.09,416.87 432.34,411.84 433.01,406.84 434.13,400.55"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="9.60" length="5.09" shape="432.23,423.24 432.75,418.18"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" disallow="pedestrian" speed="6.98" length="4.19" shape="430.12,418.79 428.79,417.92 426.27,417.30"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" disallow="pedestrian" speed="9.60" length="14.11" shape="432.75,418.18 434.79,414.32 438.35,411.65 443.43,410.18"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="7.75" length="12.19" shape="444.38,416.51 440.38,417.44 437.55,418.84 435.90,420.73 435.42,423.11"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="11.11" length="17.80" shape="444.38,416.51 439.03,417.34 435.34,417.79 431.64,417.80 426.27,417.30"/>
        <lane id=":J11_4_1" index="1" disallow="pedestrian" speed="11.11" length="17.80" shape="443.90,413.35 438.81,414.14 435.28,414.58 431.75,414.60 426.63,414.12"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="8.48" length="20.11" shape="443.90,413.35 438.62,413.24 435.22,411.08 433.73,406.84 434.13,400.55"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" disallow="pedestrian" speed="6.23" length="6.00" shape="437.28,401.13 437.15,404.09 438.06,406.06 438.83,406.45"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" disallow="pedestrian" speed="8.33" length="22.13" shape="437.28,401.13 436.16,407.31 435.51,412.06 435.28,416.84 435.42,423.11"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" disallow="pedestrian" speed="9.31" length="6.64" shape="437.28,401.13 435.65,407.16 435.46,407.50"/>
    </edge>
    <edge id=":J11_16" function="internal">
        <lane id=":J11_16_0" index="0" disallow="pedestrian" speed="6.23" length="4.27" shape="438.83,406.45 440.00,407.04 442.96,407.02"/>
    </edge>
    <edge id=":J11_17" function="internal">
        <lane id=":J11_17_0" index="0" disallow="pedestrian" speed="9.31" length="11.91" shape="435.46,407.50 433.33,411.34 430.33,413.66 426.63,414.12"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" disallow="pedestrian" speed="7.30" length="11.01" shape="427.36,407.77 429.78,407.54 431.72,406.27 433.17,403.94 434.13,400.55"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" disallow="pedestrian" speed="11.11" length="16.12" shape="427.36,407.77 431.99,408.19 435.17,408.16 438.36,407.74 442.96,407.02"/>
        <lane id=":J11_11_1" index="1" disallow="pedestrian" speed="11.11" length="16.12" shape="427.00,410.95 431.87,411.39 435.23,411.37 438.58,410.94 443.43,410.18"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" disallow="pedestrian" speed="9.05" length="16.26" shape="427.00,410.95 430.51,412.05 433.08,414.44 434.72,418.13 435.42,423.11"/>
    </edge>
    <edge id=":J11_c0" function="crossing" crossingEdges="J11_J12 J12_J11">
        <lane id=":J11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.94,421.04 430.54,421.31" outlineShape="437.02,423.04 430.63,423.31 430.53,423.31 430.63,423.31 430.46,422.10 430.05,421.08 429.41,420.25 428.54,419.61 428.40,419.55 430.46,419.31 436.85,419.05 439.23,419.71 438.84,419.91 437.79,420.81 437.19,421.85"/>
    </edge>
    <edge id=":J11_c1" function="crossing" crossingEdges="J11_J21 J21_J11">
        <lane id=":J11_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="440.75,405.73 442.63,418.39" outlineShape="442.73,405.43 444.61,418.09 444.63,418.19 444.61,418.09 442.25,418.55 440.71,419.04 440.65,418.68 438.77,406.02 438.89,403.96 439.38,404.78 440.19,405.30 441.30,405.52"/>
    </edge>
    <edge id=":J11_c2" function="crossing" crossingEdges="J11_J10 J10_J11">
        <lane id=":J11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="432.19,402.23 438.49,403.39" outlineShape="432.56,400.26 438.85,401.42 438.72,402.84 438.89,403.96 439.38,404.78 440.19,405.30 438.13,405.35 431.83,404.19 431.25,404.09 431.48,403.74 432.09,402.19"/>
    </edge>
    <edge id=":J11_c3" function="crossing" crossingEdges="J11_J01 J01_J11">
        <lane id=":J11_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="428.07,419.12 429.53,406.40" outlineShape="426.08,418.99 427.55,406.08 428.75,406.13 429.81,405.71 430.72,404.92 431.15,404.26 431.52,406.63 430.06,419.35 429.89,420.87 429.41,420.25 428.54,419.61 427.43,419.16"/>
    </edge>
    <edge id=":J11_w0" function="walkingarea">
        <lane id=":J11_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="426.09,418.89 425.86,420.88 428.63,423.39 430.63,423.31 430.46,422.10 430.05,421.08 429.41,420.25 428.54,419.61 427.43,419.16"/>
    </edge>
    <edge id=":J11_w1" function="walkingarea">
        <lane id=":J11_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.52" width="4.00" shape="437.02,423.04 439.02,422.96 444.90,420.07 444.61,418.09 442.25,418.55 440.32,419.16 438.84,419.91 437.79,420.81 437.19,421.85"/>
    </edge>
    <edge id=":J11_w2" function="walkingarea">
        <lane id=":J11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="442.73,405.43 442.43,403.46 440.82,401.78 438.85,401.42 438.72,402.84 438.89,403.96 439.38,404.78 440.19,405.30 441.30,405.52"/>
    </edge>
    <edge id=":J11_w3" function="walkingarea">
        <lane id=":J11_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.65" width="4.00" shape="432.56,400.26 430.59,399.90 427.77,404.19 427.54,406.18 428.75,406.13 429.81,405.71 430.72,404.92 431.48,403.74 432.09,402.19"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.37" shape="438.32,576.70 437.96,573.91 436.88,571.95 436.61,571.79"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.20" shape="438.32,576.70 438.02,561.50"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="7.87" length="4.19" shape="438.32,576.70 438.92,572.55"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.35" shape="436.61,571.79 435.07,570.83 432.55,570.55"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="7.87" length="11.19" shape="438.92,572.55 438.94,572.43 440.79,569.61 443.87,568.23 448.18,568.31"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="6.35" length="5.30" shape="447.67,571.47 444.98,571.42 443.06,572.28 442.78,572.70"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.20" shape="447.67,571.47 443.22,570.76 440.14,570.42 437.05,570.37 432.55,570.55"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" disallow="pedestrian" speed="8.94" length="4.55" shape="447.67,571.47 443.58,570.28 443.34,570.11"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="6.35" length="4.29" shape="442.78,572.70 441.90,574.04 441.52,576.70"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="8.94" length="10.65" shape="443.34,570.11 440.61,568.22 438.76,565.30 438.02,561.50"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="7.61" length="6.66" shape="441.22,561.37 441.75,564.00 443.08,566.03 444.36,566.89"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.34" shape="441.22,561.37 441.52,576.70"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="8.07" length="4.18" shape="441.22,561.37 440.81,565.22 440.66,565.49"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" disallow="pedestrian" speed="7.61" length="4.12" shape="444.36,566.89 445.23,567.47 448.18,568.31"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" disallow="pedestrian" speed="8.07" length="10.20" shape="440.66,565.49 439.23,568.04 436.48,569.81 432.55,570.55"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="6.59" length="4.94" shape="432.39,567.36 434.94,566.88 436.73,565.75 436.84,565.55"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.88" shape="432.39,567.36 437.09,567.16 440.32,567.21 443.53,567.57 448.18,568.31"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="8.09" length="4.02" shape="432.39,567.36 436.38,567.77"/>
    </edge>
    <edge id=":J12_18" function="internal">
        <lane id=":J12_18_0" index="0" disallow="pedestrian" speed="6.59" length="4.31" shape="436.84,565.55 437.76,563.96 438.02,561.50"/>
    </edge>
    <edge id=":J12_19" function="internal">
        <lane id=":J12_19_0" index="0" disallow="pedestrian" speed="8.09" length="11.05" shape="436.38,567.77 439.24,569.47 440.95,572.45 441.52,576.70"/>
    </edge>
    <edge id=":J12_c0" function="crossing" crossingEdges="J12_N1 N1_J12">
        <lane id=":J12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="443.12,574.70 436.72,574.70" outlineShape="443.12,576.70 436.72,576.70 436.61,575.26 436.26,574.09 435.70,573.19 435.07,572.70 436.72,572.70 443.12,572.70 445.19,573.12 445.03,573.14 444.19,573.61 443.60,574.36 443.24,575.39"/>
    </edge>
    <edge id=":J12_c1" function="crossing" crossingEdges="J12_J22 J22_J12">
        <lane id=":J12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="446.47,566.41 445.44,572.73" outlineShape="448.44,566.73 447.41,573.05 446.10,572.96 445.03,573.14 444.19,573.61 443.60,574.36 443.54,574.52 443.47,572.41 444.49,566.09 444.64,565.17 445.40,565.74 446.77,566.34"/>
    </edge>
    <edge id=":J12_c2" function="crossing" crossingEdges="J12_J11 J11_J12">
        <lane id=":J12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="436.51,563.57 442.90,563.30" outlineShape="436.42,561.57 442.82,561.30 442.92,561.30 442.82,561.30 443.03,562.71 443.53,563.93 444.32,564.93 444.71,565.22 442.98,565.30 436.59,565.56 434.46,565.28 434.67,565.20 435.48,564.61 436.04,563.80 436.35,562.79"/>
    </edge>
    <edge id=":J12_c3" function="crossing" crossingEdges="J12_J02 J02_J12">
        <lane id=":J12_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="434.62,572.05 434.31,565.66" outlineShape="432.62,572.15 432.31,565.76 433.61,565.59 434.67,565.20 435.48,564.61 436.04,563.80 436.12,563.54 436.31,565.56 436.62,571.96 436.27,574.09 435.70,573.19 434.90,572.57 433.88,572.22"/>
    </edge>
    <edge id=":J12_w0" function="walkingarea">
        <lane id=":J12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="432.62,572.15 432.72,574.15 434.72,576.70 436.72,576.70 436.61,575.26 436.26,574.09 435.70,573.19 434.90,572.57 433.88,572.22"/>
    </edge>
    <edge id=":J12_w1" function="walkingarea">
        <lane id=":J12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="443.12,576.70 445.12,576.70 447.09,575.02 447.41,573.05 446.10,572.96 445.03,573.14 444.19,573.61 443.60,574.36 443.24,575.39"/>
    </edge>
    <edge id=":J12_w2" function="walkingarea">
        <lane id=":J12_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.63" width="4.00" shape="448.44,566.73 448.76,564.76 444.82,561.22 442.82,561.30 443.03,562.71 443.53,563.93 444.32,564.93 445.40,565.74 446.77,566.34"/>
    </edge>
    <edge id=":J12_w3" function="walkingarea">
        <lane id=":J12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="436.42,561.57 434.42,561.65 432.21,563.76 432.31,565.76 433.61,565.59 434.67,565.20 435.48,564.61 436.04,563.80 436.35,562.79"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="8.00" length="7.04" shape="606.65,276.67 606.17,274.34 604.77,272.37 602.92,271.09"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.13" shape="606.65,276.67 606.60,261.54"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="8.82" length="3.58" shape="606.65,276.67 607.22,273.25 607.28,273.15"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" disallow="pedestrian" speed="8.00" length="4.04" shape="602.92,271.09 602.45,270.77 599.21,269.53"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" disallow="pedestrian" speed="8.82" length="11.15" shape="607.28,273.15 608.99,270.51 611.95,268.45 616.12,267.07"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="7.48" length="5.79" shape="616.80,270.20 613.74,271.17 611.57,272.57"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="8.33" length="17.93" shape="616.80,270.20 611.61,271.22 607.95,271.47 604.32,270.91 599.21,269.53"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" disallow="pedestrian" speed="7.92" length="4.47" shape="616.80,270.20 612.34,270.49"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" disallow="pedestrian" speed="7.48" length="4.53" shape="611.57,272.57 610.27,274.39 609.85,276.64"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" disallow="pedestrian" speed="7.92" length="11.67" shape="612.34,270.49 609.15,269.14 607.24,266.16 606.60,261.54"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="6.40" length="5.80" shape="609.80,261.54 610.19,264.47 611.38,266.37 611.93,266.61"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.10" shape="609.80,261.54 609.85,276.64"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" disallow="pedestrian" speed="7.81" length="4.57" shape="609.80,261.54 609.15,266.07"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" disallow="pedestrian" speed="6.40" length="4.33" shape="611.93,266.61 613.35,267.24 616.12,267.07"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" disallow="pedestrian" speed="7.81" length="11.77" shape="609.15,266.07 609.14,266.17 607.15,269.04 603.84,270.16 599.21,269.53"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" disallow="pedestrian" speed="6.26" length="5.77" shape="600.09,266.45 602.94,266.84 604.97,266.15 605.40,265.54"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" disallow="pedestrian" speed="8.33" length="16.34" shape="600.09,266.45 604.75,267.72 608.06,268.23 611.39,268.00 616.12,267.07"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" disallow="pedestrian" speed="9.28" length="5.04" shape="600.09,266.45 604.34,268.13 604.71,268.41"/>
    </edge>
    <edge id=":J20_18" function="internal">
        <lane id=":J20_18_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="605.40,265.54 606.19,264.38 606.60,261.54"/>
    </edge>
    <edge id=":J20_19" function="internal">
        <lane id=":J20_19_0" index="0" disallow="pedestrian" speed="9.28" length="10.18" shape="604.71,268.41 607.38,270.38 609.22,273.22 609.85,276.64"/>
    </edge>
    <edge id=":J20_c0" function="crossing" crossingEdges="J20_J21 J21_J20">
        <lane id=":J20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="611.43,274.63 605.03,274.68" outlineShape="611.45,276.63 605.05,276.68 604.95,276.68 605.05,276.68 604.87,275.46 604.34,274.35 603.46,273.36 602.55,272.70 614.55,272.60 613.97,272.85 612.86,273.60 612.07,274.48 611.60,275.49"/>
    </edge>
    <edge id=":J20_c1" function="crossing" crossingEdges="J20_J30 J30_J20">
        <lane id=":J20_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="613.83,265.93 615.19,272.18" outlineShape="615.76,265.41 617.16,271.86 615.39,272.24 613.97,272.85 613.37,273.25 613.23,272.61 611.87,266.36 611.89,264.17 612.49,264.99 613.35,265.49 614.44,265.66"/>
    </edge>
    <edge id=":J20_c2" function="crossing" crossingEdges="J20_S2 S2_J20">
        <lane id=":J20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.00,263.54 611.40,263.54" outlineShape="605.00,261.54 611.40,261.54 611.52,263.01 611.89,264.17 612.49,264.99 613.35,265.49 611.40,265.54 605.00,265.54 602.97,265.11 603.88,264.71 604.50,263.98 604.88,262.92"/>
    </edge>
    <edge id=":J20_c3" function="crossing" crossingEdges="J20_J10 J10_J20">
        <lane id=":J20_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="600.69,271.62 602.45,265.46" outlineShape="598.77,271.07 600.53,264.91 601.89,265.17 603.01,265.10 603.88,264.71 604.50,263.98 604.37,266.01 602.62,272.16 602.48,272.65 602.25,272.48 600.68,271.72"/>
    </edge>
    <edge id=":J20_w0" function="walkingarea">
        <lane id=":J20_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.03" width="4.00" shape="598.77,271.07 598.22,272.99 603.05,276.70 605.05,276.68 604.87,275.46 604.34,274.35 603.46,273.36 602.25,272.48 600.68,271.72"/>
    </edge>
    <edge id=":J20_w1" function="walkingarea">
        <lane id=":J20_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.44" width="4.00" shape="611.45,276.63 613.45,276.61 617.57,273.71 617.14,271.76 615.39,272.24 613.97,272.85 612.86,273.60 612.07,274.48 611.60,275.49"/>
    </edge>
    <edge id=":J20_w2" function="walkingarea">
        <lane id=":J20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="615.78,265.51 615.35,263.55 613.40,261.54 611.40,261.54 611.52,263.01 611.89,264.17 612.49,264.99 613.35,265.49 614.44,265.66"/>
    </edge>
    <edge id=":J20_w3" function="walkingarea">
        <lane id=":J20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="605.00,261.54 603.00,261.54 601.08,262.99 600.53,264.91 601.89,265.17 603.01,265.10 603.88,264.71 604.50,263.98 604.88,262.92"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="6.42" length="5.01" shape="608.28,398.07 607.74,395.55 606.52,393.88 606.19,393.73"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.85" shape="608.28,398.07 607.44,376.24"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="9.03" length="6.06" shape="608.28,398.07 608.50,392.60 608.71,392.06"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" disallow="pedestrian" speed="6.42" length="4.29" shape="606.19,393.73 604.62,393.05 602.04,393.06"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" disallow="pedestrian" speed="9.03" length="11.85" shape="608.71,392.06 610.02,388.56 612.83,385.94 616.94,384.75"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="6.98" length="10.29" shape="617.58,391.12 614.75,391.79 612.79,393.13 611.70,395.15 611.47,397.85"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.73" shape="617.58,391.12 602.04,393.06"/>
        <lane id=":J21_4_1" index="1" disallow="pedestrian" speed="11.11" length="15.73" shape="617.26,387.93 601.57,389.89"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="8.59" length="17.69" shape="617.26,387.93 613.00,387.57 609.95,385.50 608.09,381.73 607.44,376.24"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" disallow="pedestrian" speed="6.41" length="5.06" shape="610.64,376.22 611.03,378.78 612.16,380.53 612.50,380.70"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.65" shape="610.64,376.22 611.47,397.85"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" disallow="pedestrian" speed="9.47" length="5.25" shape="610.64,376.22 610.14,381.44"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="612.50,380.70 614.02,381.46 616.61,381.57"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" disallow="pedestrian" speed="9.47" length="12.86" shape="610.14,381.44 610.11,381.69 608.42,385.79 605.58,388.53 601.57,389.89"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" disallow="pedestrian" speed="7.52" length="11.08" shape="600.63,383.56 603.63,382.72 605.77,381.22 607.04,379.06 607.44,376.24"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" disallow="pedestrian" speed="11.11" length="16.03" shape="600.63,383.56 616.61,381.57"/>
        <lane id=":J21_11_1" index="1" disallow="pedestrian" speed="11.11" length="16.03" shape="601.10,386.73 616.94,384.75"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" disallow="pedestrian" speed="8.60" length="17.56" shape="601.10,386.73 605.31,386.89 608.45,388.80 610.50,392.45 611.47,397.85"/>
    </edge>
    <edge id=":J21_c0" function="crossing" crossingEdges="J21_J22 J22_J21">
        <lane id=":J21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="612.93,395.74 606.55,396.19" outlineShape="613.07,397.74 606.69,398.18 606.48,396.93 606.07,395.94 605.44,395.22 604.60,394.76 604.34,394.71 606.41,394.19 612.79,393.75 614.82,393.64 614.08,394.22 613.45,395.17 613.11,396.34"/>
    </edge>
    <edge id=":J21_c1" function="crossing" crossingEdges="J21_J31 J31_J21">
        <lane id=":J21_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="614.46,380.18 615.75,392.91" outlineShape="616.45,379.97 617.74,392.71 617.75,392.81 617.74,392.71 616.23,392.99 615.01,393.49 614.08,394.22 613.90,394.49 613.76,393.11 612.47,380.38 612.64,378.26 612.73,378.49 613.31,379.24 614.13,379.74 615.17,379.99"/>
    </edge>
    <edge id=":J21_c2" function="crossing" crossingEdges="J21_J20 J20_J21">
        <lane id=":J21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="605.86,378.25 612.26,378.20" outlineShape="605.84,376.25 612.24,376.20 612.34,376.20 612.24,376.20 612.37,377.47 612.73,378.49 613.31,379.24 614.13,379.74 614.36,379.80 612.27,380.20 605.87,380.25 604.34,380.27 604.50,380.14 605.26,379.07 605.70,377.78"/>
    </edge>
    <edge id=":J21_c3" function="crossing" crossingEdges="J21_J11 J11_J21">
        <lane id=":J21_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="604.26,394.35 602.37,381.68" outlineShape="602.28,394.64 600.40,381.98 602.07,381.59 603.44,380.98 604.20,380.38 604.35,381.39 606.24,394.05 606.17,396.18 606.07,395.94 605.44,395.22 604.60,394.76 603.55,394.57"/>
    </edge>
    <edge id=":J21_w0" function="walkingarea">
        <lane id=":J21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="602.28,394.64 602.57,396.62 604.69,398.32 606.69,398.18 606.48,396.93 606.07,395.94 605.44,395.22 604.60,394.76 603.55,394.57"/>
    </edge>
    <edge id=":J21_w1" function="walkingarea">
        <lane id=":J21_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.05" width="4.00" shape="613.07,397.74 615.07,397.60 617.95,394.70 617.74,392.71 616.23,392.99 615.01,393.49 614.08,394.22 613.45,395.17 613.11,396.34"/>
    </edge>
    <edge id=":J21_w2" function="walkingarea">
        <lane id=":J21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="616.45,379.97 616.25,377.98 614.24,376.19 612.24,376.20 612.37,377.47 612.73,378.49 613.31,379.24 614.13,379.74 615.17,379.99"/>
    </edge>
    <edge id=":J21_w3" function="walkingarea">
        <lane id=":J21_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.69" width="4.00" shape="605.84,376.25 603.84,376.27 600.10,380.00 600.40,381.98 602.07,381.59 603.44,380.98 604.50,380.14 605.26,379.07 605.70,377.78"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="7.35" length="6.29" shape="622.14,604.85 621.70,602.57 620.36,600.77 618.88,599.90"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.86" shape="622.14,604.85 621.55,590.00"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="8.69" length="3.54" shape="622.14,604.85 622.71,601.36"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" disallow="pedestrian" speed="7.35" length="4.07" shape="618.88,599.90 618.14,599.46 615.04,598.64"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" disallow="pedestrian" speed="8.69" length="10.86" shape="622.71,601.36 624.40,598.60 627.23,596.59 631.18,595.32"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="7.32" length="5.59" shape="631.81,598.46 628.98,599.34 626.96,600.70 626.85,600.85"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.94" shape="631.81,598.46 626.88,599.36 623.44,599.66 619.99,599.41 615.04,598.64"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" disallow="pedestrian" speed="8.02" length="4.22" shape="631.81,598.46 627.59,598.64"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" disallow="pedestrian" speed="7.32" length="4.37" shape="626.85,600.85 625.74,602.54 625.34,604.85"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" disallow="pedestrian" speed="8.02" length="11.41" shape="627.59,598.64 624.47,597.29 622.46,594.41 621.55,590.00"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="6.53" length="5.63" shape="624.75,589.78 625.32,592.65 626.59,594.53 626.98,594.71"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.08" shape="624.75,589.78 625.34,604.85"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="7.83" length="4.72" shape="624.75,589.78 624.41,594.29 624.31,594.46"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" disallow="pedestrian" speed="6.53" length="4.36" shape="626.98,594.71 628.54,595.42 631.18,595.32"/>
    </edge>
    <edge id=":J22_17" function="internal">
        <lane id=":J22_17_0" index="0" disallow="pedestrian" speed="7.83" length="11.21" shape="624.31,594.46 622.68,597.27 619.56,598.72 615.04,598.64"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="6.29" length="5.57" shape="615.55,595.48 618.35,595.53 620.28,594.63 620.60,594.08"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.79" shape="615.55,595.48 620.17,596.20 623.38,596.44 626.59,596.16 631.18,595.32"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="8.71" length="4.83" shape="615.55,595.48 619.83,596.66 620.16,596.87"/>
    </edge>
    <edge id=":J22_18" function="internal">
        <lane id=":J22_18_0" index="0" disallow="pedestrian" speed="6.29" length="4.28" shape="620.60,594.08 621.35,592.79 621.55,590.00"/>
    </edge>
    <edge id=":J22_19" function="internal">
        <lane id=":J22_19_0" index="0" disallow="pedestrian" speed="8.71" length="10.10" shape="620.16,596.87 622.89,598.62 624.73,601.35 625.34,604.85"/>
    </edge>
    <edge id=":J22_c0" function="crossing" crossingEdges="J22_N2 N2_J22">
        <lane id=":J22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="626.94,602.85 620.54,602.85" outlineShape="626.94,604.85 620.54,604.85 620.38,603.70 619.90,602.69 619.10,601.84 617.98,601.15 617.20,600.85 629.62,600.85 629.24,601.02 628.24,601.75 627.52,602.63 627.08,603.66"/>
    </edge>
    <edge id=":J22_c1" function="crossing" crossingEdges="J22_J32 J32_J22">
        <lane id=":J22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="628.91,594.14 630.16,600.42" outlineShape="630.87,593.75 632.12,600.03 630.54,600.45 629.24,601.02 628.37,601.65 628.20,600.81 626.95,594.53 627.00,592.31 627.64,593.15 628.51,593.67 629.58,593.87"/>
    </edge>
    <edge id=":J22_c2" function="crossing" crossingEdges="J22_J21 J21_J22">
        <lane id=":J22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="620.10,592.11 626.48,591.67" outlineShape="619.96,590.11 626.34,589.67 626.56,591.15 627.00,592.31 627.64,593.15 628.31,593.55 626.62,593.66 620.23,594.10 618.16,593.82 619.08,593.32 619.63,592.54 619.93,591.47"/>
    </edge>
    <edge id=":J22_c3" function="crossing" crossingEdges="J22_J12 J12_J22">
        <lane id=":J22_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="616.75,600.54 617.78,594.22" outlineShape="614.78,600.22 615.81,593.90 615.82,593.80 615.81,593.90 617.16,594.00 618.25,593.80 619.08,593.32 619.63,592.54 619.75,594.54 618.73,600.86 618.62,601.54 617.98,601.15 616.54,600.61"/>
    </edge>
    <edge id=":J22_w0" function="walkingarea">
        <lane id=":J22_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.39" width="4.00" shape="614.78,600.22 614.46,602.19 618.54,604.85 620.54,604.85 620.38,603.70 619.90,602.69 619.10,601.84 617.98,601.15 616.54,600.61"/>
    </edge>
    <edge id=":J22_w1" function="walkingarea">
        <lane id=":J22_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.16" width="4.00" shape="626.94,604.85 628.94,604.85 632.51,601.99 632.12,600.03 630.54,600.45 629.24,601.02 628.24,601.75 627.52,602.63 627.08,603.66"/>
    </edge>
    <edge id=":J22_w2" function="walkingarea">
        <lane id=":J22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="630.87,593.75 630.48,591.79 628.34,589.53 626.34,589.67 626.56,591.15 627.00,592.31 627.64,593.15 628.51,593.67 629.58,593.87"/>
    </edge>
    <edge id=":J22_w3" function="walkingarea">
        <lane id=":J22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="619.96,590.11 617.96,590.25 616.13,591.93 615.81,593.90 617.16,594.00 618.25,593.80 619.08,593.32 619.63,592.54 619.93,591.47"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" disallow="pedestrian" speed="6.33" length="5.39" shape="796.92,237.38 796.45,234.69 795.24,232.96 794.72,232.76"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.51" shape="796.92,237.38 796.68,221.87"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" disallow="pedestrian" speed="8.16" length="4.65" shape="796.92,237.38 797.36,233.04 797.50,232.78"/>
    </edge>
    <edge id=":J30_12" function="internal">
        <lane id=":J30_12_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="794.72,232.76 793.27,232.20 790.55,232.39"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" disallow="pedestrian" speed="8.16" length="10.48" shape="797.50,232.78 798.96,229.95 801.71,228.09 805.63,227.47"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" disallow="pedestrian" speed="6.70" length="5.70" shape="805.63,230.67 803.15,231.08 801.40,232.32 800.95,233.26"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.24" shape="805.63,230.67 801.12,230.71 798.02,230.92 794.97,231.44 790.55,232.39"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" disallow="pedestrian" speed="8.03" length="4.07" shape="805.63,230.67 801.72,230.12 801.62,230.06"/>
    </edge>
    <edge id=":J30_14" function="internal">
        <lane id=":J30_14_0" index="0" disallow="pedestrian" speed="6.70" length="4.17" shape="800.95,233.26 800.39,234.39 800.12,237.28"/>
    </edge>
    <edge id=":J30_15" function="internal">
        <lane id=":J30_15_0" index="0" disallow="pedestrian" speed="8.03" length="10.25" shape="801.62,230.06 798.92,228.47 797.24,225.72 796.68,221.87"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" disallow="pedestrian" speed="6.55" length="4.90" shape="799.88,221.87 800.24,224.32 801.32,226.07 801.63,226.25"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.42" shape="799.88,221.87 800.12,237.28"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" disallow="pedestrian" speed="8.33" length="3.89" shape="799.88,221.87 799.30,225.71"/>
    </edge>
    <edge id=":J30_16" function="internal">
        <lane id=":J30_16_0" index="0" disallow="pedestrian" speed="6.55" length="4.26" shape="801.63,226.25 803.12,227.12 805.63,227.47"/>
    </edge>
    <edge id=":J30_17" function="internal">
        <lane id=":J30_17_0" index="0" disallow="pedestrian" speed="8.33" length="11.50" shape="799.30,225.71 797.55,228.74 794.63,230.97 790.55,232.39"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" disallow="pedestrian" speed="7.72" length="6.74" shape="789.87,229.26 792.85,228.25 794.98,226.67 795.46,225.87"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.93" shape="789.87,229.26 794.48,228.27 797.68,227.73 800.91,227.51 805.63,227.47"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" disallow="pedestrian" speed="7.86" length="4.39" shape="789.87,229.26 794.24,228.95"/>
    </edge>
    <edge id=":J30_18" function="internal">
        <lane id=":J30_18_0" index="0" disallow="pedestrian" speed="7.72" length="4.25" shape="795.46,225.87 796.25,224.55 796.68,221.87"/>
    </edge>
    <edge id=":J30_19" function="internal">
        <lane id=":J30_19_0" index="0" disallow="pedestrian" speed="7.86" length="11.18" shape="794.24,228.95 797.41,230.19 799.37,232.96 800.12,237.28"/>
    </edge>
    <edge id=":J30_c0" function="crossing" crossingEdges="J30_J31 J31_J30">
        <lane id=":J30_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="801.66,235.24 795.26,235.42" outlineShape="801.72,237.24 795.32,237.42 795.16,236.10 794.77,235.08 794.15,234.35 793.29,233.92 793.16,233.91 795.21,233.43 801.60,233.24 802.98,233.20 802.63,233.51 802.09,234.48 801.79,235.72"/>
    </edge>
    <edge id=":J30_c1" function="crossing" crossingEdges="J30_E0 E0_J30">
        <lane id=":J30_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="803.63,225.87 803.63,232.27" outlineShape="805.63,225.77 805.63,232.37 804.40,232.41 803.40,232.82 802.63,233.51 802.09,234.48 801.63,232.27 801.63,225.87 801.84,223.80 801.94,224.09 802.52,224.87 803.33,225.43 804.36,225.76"/>
    </edge>
    <edge id=":J30_c2" function="crossing" crossingEdges="J30_S3 S3_J30">
        <lane id=":J30_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="795.08,223.87 801.48,223.87" outlineShape="795.08,221.87 801.48,221.87 801.60,223.09 801.94,224.09 802.52,224.87 803.33,225.43 803.59,225.51 801.48,225.87 795.08,225.87 793.41,225.87 793.69,225.64 794.46,224.57 794.93,223.32"/>
    </edge>
    <edge id=":J30_c3" function="crossing" crossingEdges="J30_J20 J20_J30">
        <lane id=":J30_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="792.84,233.53 791.48,227.27" outlineShape="790.89,233.95 789.53,227.70 789.50,227.60 791.22,227.20 792.61,226.52 793.25,226.00 793.43,226.85 794.79,233.10 794.82,235.21 794.77,235.08 794.15,234.35 793.29,233.92 792.21,233.79"/>
    </edge>
    <edge id=":J30_w0" function="walkingarea">
        <lane id=":J30_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="790.89,233.95 791.31,235.91 793.32,237.48 795.32,237.42 795.16,236.10 794.77,235.08 794.15,234.35 793.29,233.92 792.21,233.79"/>
    </edge>
    <edge id=":J30_w1" function="walkingarea">
        <lane id=":J30_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="801.72,237.24 803.72,237.18 805.63,234.27 805.63,232.27 804.40,232.41 803.40,232.82 802.63,233.51 802.09,234.48 801.79,235.72"/>
    </edge>
    <edge id=":J30_w2" function="walkingarea">
        <lane id=":J30_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="805.63,225.87 805.63,223.87 803.48,221.87 801.48,221.87 801.60,223.09 801.94,224.09 802.52,224.87 803.33,225.43 804.36,225.76"/>
    </edge>
    <edge id=":J30_w3" function="walkingarea">
        <lane id=":J30_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.78" width="4.00" shape="795.08,221.87 793.08,221.87 789.10,225.75 789.53,227.70 791.22,227.20 792.61,226.52 793.69,225.64 794.46,224.57 794.93,223.32"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" disallow="pedestrian" speed="7.39" length="6.77" shape="809.29,372.34 806.64,372.78 804.64,374.11 803.75,375.54"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.83" shape="809.29,372.34 804.64,372.37 801.45,372.50 798.28,372.77 793.65,373.25"/>
        <lane id=":J31_1_1" index="1" disallow="pedestrian" speed="11.11" length="15.83" shape="809.29,369.14 804.54,369.17 801.29,369.30 798.05,369.58 793.33,370.06"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" disallow="pedestrian" speed="8.70" length="3.60" shape="809.29,369.14 805.76,368.45"/>
    </edge>
    <edge id=":J31_14" function="internal">
        <lane id=":J31_14_0" index="0" disallow="pedestrian" speed="7.39" length="4.11" shape="803.75,375.54 803.26,376.32 802.52,379.42"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" disallow="pedestrian" speed="8.70" length="13.00" shape="805.76,368.45 805.54,368.40 802.82,366.19 801.11,362.50 800.43,357.34"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" disallow="pedestrian" speed="6.54" length="8.94" shape="803.63,357.25 804.04,359.65 805.12,361.37 806.87,362.40 809.29,362.74"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.23" shape="803.63,357.25 803.75,363.53 803.63,368.36 803.24,373.17 802.52,379.42"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" disallow="pedestrian" speed="9.30" length="18.45" shape="803.63,357.25 803.11,362.45 801.23,366.32 797.96,368.86 793.33,370.06"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" disallow="pedestrian" speed="7.35" length="6.68" shape="792.68,363.69 796.13,363.00 798.58,361.70 798.82,361.39"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" disallow="pedestrian" speed="11.11" length="16.48" shape="792.68,363.69 797.60,363.19 800.97,362.90 804.35,362.77 809.29,362.74"/>
        <lane id=":J31_8_1" index="1" disallow="pedestrian" speed="11.11" length="16.48" shape="793.01,366.88 797.83,366.38 801.13,366.10 804.44,365.97 809.29,365.94"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" disallow="pedestrian" speed="8.51" length="4.05" shape="793.01,366.88 797.04,367.18"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" disallow="pedestrian" speed="7.35" length="4.49" shape="798.82,361.39 800.01,359.82 800.43,357.34"/>
    </edge>
    <edge id=":J31_17" function="internal">
        <lane id=":J31_17_0" index="0" disallow="pedestrian" speed="8.51" length="14.88" shape="797.04,367.18 797.78,367.24 800.96,369.45 802.54,373.51 802.52,379.42"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" disallow="pedestrian" speed="6.30" length="9.82" shape="799.34,379.04 799.28,376.26 798.31,374.37 796.43,373.36 793.65,373.25"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" disallow="pedestrian" speed="8.33" length="21.76" shape="799.34,379.04 800.06,372.86 800.44,368.21 800.55,363.55 800.43,357.34"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" disallow="pedestrian" speed="9.38" length="18.10" shape="799.34,379.04 800.55,373.31 802.61,369.21 805.52,366.76 809.29,365.94"/>
    </edge>
    <edge id=":J31_c0" function="crossing" crossingEdges="J31_E1 E1_J31">
        <lane id=":J31_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="807.29,361.14 807.29,373.94" outlineShape="809.29,361.14 809.29,373.94 807.89,374.10 806.71,374.57 805.74,375.36 805.29,376.02 805.29,357.68 805.37,358.40 805.73,359.39 806.30,360.15 807.08,360.70 808.08,361.03"/>
    </edge>
    <edge id=":J31_c1" function="crossing" crossingEdges="J31_J30 J30_J31">
        <lane id=":J31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="798.89,359.39 805.29,359.20" outlineShape="798.83,357.39 805.23,357.20 805.37,358.40 805.73,359.39 806.30,360.15 807.08,360.70 808.08,361.03 808.81,361.10 795.45,361.49 796.08,361.29 797.31,360.60 798.18,359.72 798.69,358.65"/>
    </edge>
    <edge id=":J31_c2" function="crossing" crossingEdges="J31_J21 J21_J31">
        <lane id=":J31_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="795.80,374.64 794.51,361.90" outlineShape="793.81,374.84 792.52,362.10 792.51,362.00 792.52,362.10 794.48,361.79 796.08,361.29 796.44,361.09 796.50,361.70 797.79,374.43 797.58,376.52 797.55,376.42 797.04,375.61 796.24,375.08 795.17,374.82"/>
    </edge>
    <edge id=":J31_c3" function="crossing" crossingEdges="J31_J32 J32_J31">
        <lane id=":J31_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="804.35,377.62 797.99,376.86" outlineShape="804.11,379.61 797.76,378.85 797.79,377.50 797.55,376.42 797.04,375.61 796.24,375.08 796.14,375.06 798.23,374.88 804.58,375.64 805.48,375.74 804.99,376.46 804.44,377.88"/>
    </edge>
    <edge id=":J31_w0" function="walkingarea">
        <lane id=":J31_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.56" width="4.00" shape="804.11,379.61 806.10,379.85 809.29,375.94 809.29,373.94 807.89,374.10 806.71,374.57 805.74,375.36 804.99,376.46 804.44,377.88"/>
    </edge>
    <edge id=":J31_w1" function="walkingarea">
        <lane id=":J31_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="809.29,361.14 809.29,359.14 807.23,357.14 805.23,357.20 805.37,358.40 805.73,359.39 806.30,360.15 807.08,360.70 808.08,361.03"/>
    </edge>
    <edge id=":J31_w2" function="walkingarea">
        <lane id=":J31_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.72" width="4.00" shape="798.83,357.39 796.83,357.44 792.32,360.11 792.52,362.10 794.48,361.79 796.08,361.29 797.31,360.60 798.18,359.72 798.69,358.65"/>
    </edge>
    <edge id=":J31_w3" function="walkingarea">
        <lane id=":J31_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="793.81,374.84 794.02,376.83 795.77,378.61 797.76,378.85 797.79,377.50 797.55,376.42 797.04,375.61 796.24,375.08 795.17,374.82"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" disallow="pedestrian" speed="6.32" length="5.44" shape="776.80,576.01 776.41,573.29 775.23,571.53 774.70,571.31"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.37" shape="776.80,576.01 776.81,571.15 776.91,567.82 777.19,564.50 777.74,559.68"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" disallow="pedestrian" speed="8.37" length="4.52" shape="776.80,576.01 777.39,571.66 777.45,571.55"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" disallow="pedestrian" speed="6.32" length="4.29" shape="774.70,571.31 773.28,570.72 770.54,570.87"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" disallow="pedestrian" speed="8.37" length="11.13" shape="777.45,571.55 779.16,568.55 782.12,566.69 786.26,566.07"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" disallow="pedestrian" speed="6.96" length="6.30" shape="786.26,569.27 783.52,569.69 781.56,570.95 780.98,572.01"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.85" shape="786.26,569.27 781.56,569.30 778.34,569.49 775.15,569.97 770.54,570.87"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" disallow="pedestrian" speed="7.90" length="4.20" shape="786.26,569.27 782.10,568.67"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" disallow="pedestrian" speed="6.96" length="4.18" shape="780.98,572.01 780.39,573.06 780.00,576.01"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" disallow="pedestrian" speed="7.90" length="10.86" shape="782.10,568.67 779.30,566.87 777.85,563.87 777.74,559.68"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" disallow="pedestrian" speed="6.38" length="5.15" shape="780.92,560.06 780.99,562.69 781.90,564.57 782.26,564.80"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.99" shape="780.92,560.06 780.38,564.77 780.11,568.01 780.01,571.26 780.00,576.01"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" disallow="pedestrian" speed="9.68" length="4.35" shape="780.92,560.06 779.87,564.09 779.77,564.24"/>
    </edge>
    <edge id=":J32_16" function="internal">
        <lane id=":J32_16_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="782.26,564.80 783.65,565.69 786.26,566.07"/>
    </edge>
    <edge id=":J32_17" function="internal">
        <lane id=":J32_17_0" index="0" disallow="pedestrian" speed="9.68" length="11.80" shape="779.77,564.24 777.79,567.24 774.68,569.50 770.54,570.87"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" disallow="pedestrian" speed="8.45" length="7.96" shape="769.91,567.73 773.04,566.70 775.39,565.01 776.38,563.54"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.48" shape="769.91,567.73 774.71,566.79 778.03,566.30 781.37,566.10 786.26,566.07"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" disallow="pedestrian" speed="7.85" length="4.42" shape="769.91,567.73 774.33,567.49"/>
    </edge>
    <edge id=":J32_18" function="internal">
        <lane id=":J32_18_0" index="0" disallow="pedestrian" speed="8.45" length="4.14" shape="776.38,563.54 776.96,562.67 777.74,559.68"/>
    </edge>
    <edge id=":J32_19" function="internal">
        <lane id=":J32_19_0" index="0" disallow="pedestrian" speed="7.85" length="11.24" shape="774.33,567.49 777.48,568.79 779.37,571.63 780.00,576.01"/>
    </edge>
    <edge id=":J32_c0" function="crossing" crossingEdges="J32_N3 N3_J32">
        <lane id=":J32_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="781.60,574.01 775.20,574.01" outlineShape="781.60,576.01 775.20,576.01 775.08,574.67 774.72,573.64 774.11,572.89 773.27,572.45 773.14,572.43 775.20,572.01 781.60,572.01 782.95,572.01 782.76,572.15 782.12,573.15 781.73,574.44"/>
    </edge>
    <edge id=":J32_c1" function="crossing" crossingEdges="J32_E2 E2_J32">
        <lane id=":J32_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="784.26,564.47 784.26,570.87" outlineShape="786.26,564.47 786.26,570.87 784.84,571.01 783.67,571.44 782.76,572.15 782.29,572.89 782.26,570.87 782.26,564.47 782.66,562.38 782.70,562.59 783.20,563.41 783.95,564.00 784.97,564.35"/>
    </edge>
    <edge id=":J32_c2" function="crossing" crossingEdges="J32_J31 J31_J32">
        <lane id=":J32_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="775.92,561.47 782.27,562.23" outlineShape="776.16,559.49 782.51,560.25 782.47,561.54 782.70,562.59 783.20,563.41 783.95,564.00 784.15,564.07 782.04,564.22 775.68,563.46 774.63,563.33 775.14,562.67 775.79,561.20"/>
    </edge>
    <edge id=":J32_c3" function="crossing" crossingEdges="J32_J22 J22_J32">
        <lane id=":J32_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="772.81,572.04 771.56,565.77" outlineShape="770.85,572.43 769.60,566.16 771.42,565.65 772.95,564.89 773.36,564.57 773.52,565.38 774.77,571.65 774.76,573.76 774.72,573.64 774.11,572.89 773.27,572.45 772.18,572.29"/>
    </edge>
    <edge id=":J32_w0" function="walkingarea">
        <lane id=":J32_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="770.85,572.43 771.24,574.40 773.20,576.01 775.20,576.01 775.08,574.67 774.72,573.64 774.11,572.89 773.27,572.45 772.18,572.29"/>
    </edge>
    <edge id=":J32_w1" function="walkingarea">
        <lane id=":J32_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.10" width="4.00" shape="781.60,576.01 783.60,576.01 786.26,572.87 786.26,570.87 784.84,571.01 783.67,571.44 782.76,572.15 782.12,573.15 781.73,574.44"/>
    </edge>
    <edge id=":J32_w2" function="walkingarea">
        <lane id=":J32_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="786.26,564.47 786.26,562.47 784.50,560.48 782.51,560.25 782.47,561.54 782.70,562.59 783.20,563.41 783.95,564.00 784.97,564.35"/>
    </edge>
    <edge id=":J32_w3" function="walkingarea">
        <lane id=":J32_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.60" width="4.00" shape="776.16,559.49 774.17,559.25 769.21,564.20 769.60,566.16 771.42,565.65 772.95,564.89 774.19,563.90 775.14,562.67 775.79,561.20"/>
    </edge>
    <edge id=":N0_w0" function="walkingarea">
        <lane id=":N0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="230.27,698.73 228.27,698.73 238.67,698.73 236.67,698.73"/>
    </edge>
    <edge id=":N1_w0" function="walkingarea">
        <lane id=":N1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="436.72,688.59 434.72,688.59 445.12,688.59 443.12,688.59"/>
    </edge>
    <edge id=":N2_w0" function="walkingarea">
        <lane id=":N2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="620.54,718.43 618.54,718.43 628.94,718.43 626.94,718.43"/>
    </edge>
    <edge id=":N3_w0" function="walkingarea">
        <lane id=":N3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="775.20,687.67 773.20,687.67 783.60,687.67 781.60,687.67"/>
    </edge>
    <edge id=":S0_w0" function="walkingarea">
        <lane id=":S0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="259.99,150.25 261.99,150.25 251.59,150.25 253.59,150.25"/>
    </edge>
    <edge id=":S1_w0" function="walkingarea">
        <lane id=":S1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="470.34,110.16 472.34,110.16 461.94,110.16 463.94,110.16"/>
    </edge>
    <edge id=":S2_w0" function="walkingarea">
        <lane id=":S2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="611.40,150.43 613.40,150.43 603.00,150.43 605.00,150.43"/>
    </edge>
    <edge id=":S3_w0" function="walkingarea">
        <lane id=":S3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="801.48,109.07 803.48,109.07 793.08,109.07 795.08,109.07"/>
    </edge>
    <edge id=":W0_w0" function="walkingarea">
        <lane id=":W0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="136.79,267.05 136.79,265.05 136.79,275.45 136.79,273.45"/>
    </edge>
    <edge id=":W1_w0" function="walkingarea">
        <lane id=":W1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="148.61,388.03 148.61,386.03 148.61,402.83 148.61,400.83"/>
    </edge>
    <edge id=":W2_w0" function="walkingarea">
        <lane id=":W2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="113.47,575.53 113.47,573.53 113.47,583.93 113.47,581.93"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="3">
        <lane id="E0_J30_0" index="0" allow="pedestrian" speed="8.33" length="112.65" width="2.00" shape="918.28,233.27 805.63,233.27"/>
        <lane id="E0_J30_1" index="1" disallow="pedestrian" speed="8.33" length="112.65" shape="918.28,230.67 805.63,230.67"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="2">
        <lane id="E1_J31_0" index="0" allow="pedestrian" speed="11.11" length="113.04" width="2.00" shape="922.33,374.94 809.29,374.94"/>
        <lane id="E1_J31_1" index="1" disallow="pedestrian" speed="11.11" length="113.04" shape="922.33,372.34 809.29,372.34"/>
        <lane id="E1_J31_2" index="2" disallow="pedestrian" speed="11.11" length="113.04" shape="922.33,369.14 809.29,369.14"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" allow="pedestrian" speed="13.89" length="112.14" width="2.00" shape="898.40,571.87 786.26,571.87"/>
        <lane id="E2_J32_1" index="1" disallow="pedestrian" speed="13.89" length="112.14" shape="898.40,569.27 786.26,569.27"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="3">
        <lane id="J00_J01_0" index="0" allow="pedestrian" speed="13.89" length="107.07" width="2.00" shape="261.61,276.56 271.76,383.15"/>
        <lane id="J00_J01_1" index="1" disallow="pedestrian" speed="13.89" length="107.07" shape="259.02,276.80 269.17,383.39"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="3">
        <lane id="J00_J10_0" index="0" allow="pedestrian" speed="8.33" length="196.25" width="2.00" shape="264.14,264.57 456.93,227.83"/>
        <lane id="J00_J10_1" index="1" disallow="pedestrian" speed="8.33" length="196.25" shape="264.63,267.13 457.41,230.39"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="3">
        <lane id="J00_S0_0" index="0" allow="pedestrian" speed="13.89" length="111.72" width="2.00" shape="252.59,261.97 252.59,150.25"/>
        <lane id="J00_S0_1" index="1" disallow="pedestrian" speed="13.89" length="111.72" shape="255.19,261.97 255.19,150.25"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="3">
        <lane id="J00_W0_0" index="0" allow="pedestrian" speed="8.33" length="112.80" width="2.00" shape="249.59,274.45 136.79,274.45"/>
        <lane id="J00_W0_1" index="1" disallow="pedestrian" speed="8.33" length="112.80" shape="249.59,271.85 136.79,271.85"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="3">
        <lane id="J01_J00_0" index="0" allow="pedestrian" speed="13.89" length="107.07" width="2.00" shape="263.39,383.94 253.25,277.35"/>
        <lane id="J01_J00_1" index="1" disallow="pedestrian" speed="13.89" length="107.07" shape="265.98,383.70 255.84,277.11"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="3">
        <lane id="J01_J02_0" index="0" allow="pedestrian" speed="13.89" length="167.47" width="2.00" shape="270.57,406.56 239.21,571.06"/>
        <lane id="J01_J02_1" index="1" disallow="pedestrian" speed="13.89" length="167.47" shape="268.02,406.07 236.65,570.57"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="2">
        <lane id="J01_J11_0" index="0" allow="pedestrian" speed="11.11" length="152.65" width="2.00" shape="276.00,387.83 427.66,405.18"/>
        <lane id="J01_J11_1" index="1" disallow="pedestrian" speed="11.11" length="152.65" shape="275.70,390.41 427.36,407.77"/>
        <lane id="J01_J11_2" index="2" disallow="pedestrian" speed="11.11" length="152.65" shape="275.34,393.59 427.00,410.95"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="2">
        <lane id="J01_W1_0" index="0" allow="pedestrian" speed="11.11" length="111.10" width="2.00" shape="259.71,401.83 148.61,401.83"/>
        <lane id="J01_W1_1" index="1" disallow="pedestrian" speed="11.11" length="111.10" shape="259.71,399.23 148.61,399.23"/>
        <lane id="J01_W1_2" index="2" disallow="pedestrian" speed="11.11" length="111.10" shape="259.71,396.03 148.61,396.03"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="3">
        <lane id="J02_J01_0" index="0" allow="pedestrian" speed="13.89" length="167.47" width="2.00" shape="230.96,569.49 262.32,404.98"/>
        <lane id="J02_J01_1" index="1" disallow="pedestrian" speed="13.89" length="167.47" shape="233.51,569.97 264.88,405.47"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" allow="pedestrian" speed="13.89" length="190.63" width="2.00" shape="241.86,574.11 432.26,564.76"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="190.63" shape="241.99,576.71 432.39,567.36"/>
    </edge>
    <edge id="J02_N0" from="J02" to="N0" priority="3">
        <lane id="J02_N0_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="237.67,585.93 237.67,698.73"/>
        <lane id="J02_N0_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="235.07,585.93 235.07,698.73"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="226.27,582.93 113.47,582.93"/>
        <lane id="J02_W2_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="226.27,580.33 113.47,580.33"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="3">
        <lane id="J10_J00_0" index="0" allow="pedestrian" speed="8.33" length="196.25" width="2.00" shape="458.50,236.08 265.71,272.82"/>
        <lane id="J10_J00_1" index="1" disallow="pedestrian" speed="8.33" length="196.25" shape="458.01,233.53 265.23,270.27"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="3">
        <lane id="J10_J11_0" index="0" allow="pedestrian" speed="8.33" length="163.95" width="2.00" shape="469.53,240.36 439.83,401.60"/>
        <lane id="J10_J11_1" index="1" disallow="pedestrian" speed="8.33" length="163.95" shape="466.97,239.89 437.28,401.13"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="3">
        <lane id="J10_J20_0" index="0" allow="pedestrian" speed="8.33" length="130.08" width="2.00" shape="475.72,228.24 600.80,263.95"/>
        <lane id="J10_J20_1" index="1" disallow="pedestrian" speed="8.33" length="130.08" shape="475.01,230.74 600.09,266.45"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="3">
        <lane id="J10_S1_0" index="0" allow="pedestrian" speed="8.33" length="113.70" width="2.00" shape="462.94,223.86 462.94,110.16"/>
        <lane id="J10_S1_1" index="1" disallow="pedestrian" speed="8.33" length="113.70" shape="465.54,223.86 465.54,110.16"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="2">
        <lane id="J11_J01_0" index="0" allow="pedestrian" speed="11.11" length="152.65" width="2.00" shape="425.97,419.89 274.31,402.53"/>
        <lane id="J11_J01_1" index="1" disallow="pedestrian" speed="11.11" length="152.65" shape="426.27,417.30 274.61,399.95"/>
        <lane id="J11_J01_2" index="2" disallow="pedestrian" speed="11.11" length="152.65" shape="426.63,414.12 274.97,396.77"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="3">
        <lane id="J11_J10_0" index="0" allow="pedestrian" speed="8.33" length="163.95" width="2.00" shape="431.57,400.08 461.27,238.84"/>
        <lane id="J11_J10_1" index="1" disallow="pedestrian" speed="8.33" length="163.95" shape="434.13,400.55 463.83,239.31"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="3">
        <lane id="J11_J12_0" index="0" allow="pedestrian" speed="8.33" length="138.38" width="2.00" shape="438.02,423.00 443.82,561.26"/>
        <lane id="J11_J12_1" index="1" disallow="pedestrian" speed="8.33" length="138.38" shape="435.42,423.11 441.22,561.37"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="2">
        <lane id="J11_J21_0" index="0" allow="pedestrian" speed="11.11" length="159.40" width="2.00" shape="442.58,404.44 600.25,380.99"/>
        <lane id="J11_J21_1" index="1" disallow="pedestrian" speed="11.11" length="159.40" shape="442.96,407.02 600.63,383.56"/>
        <lane id="J11_J21_2" index="2" disallow="pedestrian" speed="11.11" length="159.40" shape="443.43,410.18 601.10,386.73"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" allow="pedestrian" speed="13.89" length="190.63" width="2.00" shape="432.67,573.15 242.27,582.50"/>
        <lane id="J12_J02_1" index="1" disallow="pedestrian" speed="13.89" length="190.63" shape="432.55,570.55 242.15,579.91"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="3">
        <lane id="J12_J11_0" index="0" allow="pedestrian" speed="8.33" length="138.38" width="2.00" shape="435.42,561.61 429.63,423.35"/>
        <lane id="J12_J11_1" index="1" disallow="pedestrian" speed="8.33" length="138.38" shape="438.02,561.50 432.23,423.24"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" allow="pedestrian" speed="13.89" length="169.56" width="2.00" shape="448.60,565.74 615.97,592.91"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="169.56" shape="448.18,568.31 615.55,595.48"/>
    </edge>
    <edge id="J12_N1" from="J12" to="N1" priority="3">
        <lane id="J12_N1_0" index="0" allow="pedestrian" speed="8.33" length="111.89" width="2.00" shape="444.12,576.70 444.12,688.59"/>
        <lane id="J12_N1_1" index="1" disallow="pedestrian" speed="8.33" length="111.89" shape="441.52,576.70 441.52,688.59"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="3">
        <lane id="J20_J10_0" index="0" allow="pedestrian" speed="8.33" length="130.08" width="2.00" shape="598.50,272.03 473.41,236.32"/>
        <lane id="J20_J10_1" index="1" disallow="pedestrian" speed="8.33" length="130.08" shape="599.21,269.53 474.13,233.82"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" allow="pedestrian" speed="13.89" length="99.58" width="2.00" shape="612.45,276.62 613.24,376.19"/>
        <lane id="J20_J21_1" index="1" disallow="pedestrian" speed="13.89" length="99.58" shape="609.85,276.64 610.64,376.22"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="3">
        <lane id="J20_J30_0" index="0" allow="pedestrian" speed="8.33" length="177.81" width="2.00" shape="615.57,264.53 789.31,226.72"/>
        <lane id="J20_J30_1" index="1" disallow="pedestrian" speed="8.33" length="177.81" shape="616.12,267.07 789.87,229.26"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" allow="pedestrian" speed="13.89" length="111.11" width="2.00" shape="604.00,261.54 604.00,150.43"/>
        <lane id="J20_S2_1" index="1" disallow="pedestrian" speed="13.89" length="111.11" shape="606.60,261.54 606.60,150.43"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="2">
        <lane id="J21_J11_0" index="0" allow="pedestrian" speed="11.11" length="159.40" width="2.00" shape="602.43,395.63 444.76,419.08"/>
        <lane id="J21_J11_1" index="1" disallow="pedestrian" speed="11.11" length="159.40" shape="602.04,393.06 444.38,416.51"/>
        <lane id="J21_J11_2" index="2" disallow="pedestrian" speed="11.11" length="159.40" shape="601.57,389.89 443.90,413.35"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" allow="pedestrian" speed="13.89" length="99.58" width="2.00" shape="604.84,376.26 604.05,276.69"/>
        <lane id="J21_J20_1" index="1" disallow="pedestrian" speed="13.89" length="99.58" shape="607.44,376.24 606.65,276.67"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" allow="pedestrian" speed="13.89" length="192.39" width="2.00" shape="614.07,397.67 627.34,589.60"/>
        <lane id="J21_J22_1" index="1" disallow="pedestrian" speed="13.89" length="192.39" shape="611.47,397.85 624.75,589.78"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="2">
        <lane id="J21_J31_0" index="0" allow="pedestrian" speed="11.11" length="176.98" width="2.00" shape="616.35,378.98 792.42,361.11"/>
        <lane id="J21_J31_1" index="1" disallow="pedestrian" speed="11.11" length="176.98" shape="616.61,381.57 792.68,363.69"/>
        <lane id="J21_J31_2" index="2" disallow="pedestrian" speed="11.11" length="176.98" shape="616.94,384.75 793.01,366.88"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" allow="pedestrian" speed="13.89" length="169.56" width="2.00" shape="614.62,601.20 447.25,574.04"/>
        <lane id="J22_J12_1" index="1" disallow="pedestrian" speed="13.89" length="169.56" shape="615.04,598.64 447.67,571.47"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" allow="pedestrian" speed="13.89" length="192.39" width="2.00" shape="618.96,590.18 605.69,398.25"/>
        <lane id="J22_J21_1" index="1" disallow="pedestrian" speed="13.89" length="192.39" shape="621.55,590.00 608.28,398.07"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" allow="pedestrian" speed="13.89" length="141.45" width="2.00" shape="630.68,592.77 769.40,565.18"/>
        <lane id="J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="141.45" shape="631.18,595.32 769.91,567.73"/>
    </edge>
    <edge id="J22_N2" from="J22" to="N2" priority="2">
        <lane id="J22_N2_0" index="0" allow="pedestrian" speed="13.89" length="113.58" width="2.00" shape="627.94,604.85 627.94,718.43"/>
        <lane id="J22_N2_1" index="1" disallow="pedestrian" speed="13.89" length="113.58" shape="625.34,604.85 625.34,718.43"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="3">
        <lane id="J30_E0_0" index="0" allow="pedestrian" speed="8.33" length="112.65" width="2.00" shape="805.63,224.87 918.28,224.87"/>
        <lane id="J30_E0_1" index="1" disallow="pedestrian" speed="8.33" length="112.65" shape="805.63,227.47 918.28,227.47"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="3">
        <lane id="J30_J20_0" index="0" allow="pedestrian" speed="8.33" length="177.81" width="2.00" shape="791.10,234.93 617.35,272.74"/>
        <lane id="J30_J20_1" index="1" disallow="pedestrian" speed="8.33" length="177.81" shape="790.55,232.39 616.80,270.20"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="2">
        <lane id="J30_J31_0" index="0" allow="pedestrian" speed="8.33" length="120.01" width="2.00" shape="802.72,237.21 806.23,357.17"/>
        <lane id="J30_J31_1" index="1" disallow="pedestrian" speed="8.33" length="120.01" shape="800.12,237.28 803.63,357.25"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="2">
        <lane id="J30_S3_0" index="0" allow="pedestrian" speed="8.33" length="112.80" width="2.00" shape="794.08,221.87 794.08,109.07"/>
        <lane id="J30_S3_1" index="1" disallow="pedestrian" speed="8.33" length="112.80" shape="796.68,221.87 796.68,109.07"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="2">
        <lane id="J31_E1_0" index="0" allow="pedestrian" speed="11.11" length="113.04" width="2.00" shape="809.29,360.14 922.33,360.14"/>
        <lane id="J31_E1_1" index="1" disallow="pedestrian" speed="11.11" length="113.04" shape="809.29,362.74 922.33,362.74"/>
        <lane id="J31_E1_2" index="2" disallow="pedestrian" speed="11.11" length="113.04" shape="809.29,365.94 922.33,365.94"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="2">
        <lane id="J31_J21_0" index="0" allow="pedestrian" speed="11.11" length="176.98" width="2.00" shape="793.92,375.83 617.84,393.70"/>
        <lane id="J31_J21_1" index="1" disallow="pedestrian" speed="11.11" length="176.98" shape="793.65,373.25 617.58,391.12"/>
        <lane id="J31_J21_2" index="2" disallow="pedestrian" speed="11.11" length="176.98" shape="793.33,370.06 617.26,387.93"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="2">
        <lane id="J31_J30_0" index="0" allow="pedestrian" speed="8.33" length="120.01" width="2.00" shape="797.83,357.42 794.32,237.45"/>
        <lane id="J31_J30_1" index="1" disallow="pedestrian" speed="8.33" length="120.01" shape="800.43,357.34 796.92,237.38"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="2">
        <lane id="J31_J32_0" index="0" allow="pedestrian" speed="8.33" length="181.93" width="2.00" shape="805.10,379.73 783.50,560.37"/>
        <lane id="J31_J32_1" index="1" disallow="pedestrian" speed="8.33" length="181.93" shape="802.52,379.42 780.92,560.06"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" allow="pedestrian" speed="13.89" length="112.14" width="2.00" shape="786.26,563.47 898.40,563.47"/>
        <lane id="J32_E2_1" index="1" disallow="pedestrian" speed="13.89" length="112.14" shape="786.26,566.07 898.40,566.07"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" allow="pedestrian" speed="13.89" length="141.45" width="2.00" shape="771.04,573.42 632.32,601.01"/>
        <lane id="J32_J22_1" index="1" disallow="pedestrian" speed="13.89" length="141.45" shape="770.54,570.87 631.81,598.46"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="2">
        <lane id="J32_J31_0" index="0" allow="pedestrian" speed="8.33" length="181.93" width="2.00" shape="775.16,559.37 796.76,378.73"/>
        <lane id="J32_J31_1" index="1" disallow="pedestrian" speed="8.33" length="181.93" shape="777.74,559.68 799.34,379.04"/>
    </edge>
    <edge id="J32_N3" from="J32" to="N3" priority="2">
        <lane id="J32_N3_0" index="0" allow="pedestrian" speed="8.33" length="111.66" width="2.00" shape="782.60,576.01 782.60,687.67"/>
        <lane id="J32_N3_1" index="1" disallow="pedestrian" speed="8.33" length="111.66" shape="780.00,576.01 780.00,687.67"/>
    </edge>
    <edge id="N0_J02" from="N0" to="J02" priority="3">
        <lane id="N0_J02_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="229.27,698.73 229.27,585.93"/>
        <lane id="N0_J02_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="231.87,698.73 231.87,585.93"/>
    </edge>
    <edge id="N1_J12" from="N1" to="J12" priority="3">
        <lane id="N1_J12_0" index="0" allow="pedestrian" speed="8.33" length="111.89" width="2.00" shape="435.72,688.59 435.72,576.70"/>
        <lane id="N1_J12_1" index="1" disallow="pedestrian" speed="8.33" length="111.89" shape="438.32,688.59 438.32,576.70"/>
    </edge>
    <edge id="N2_J22" from="N2" to="J22" priority="2">
        <lane id="N2_J22_0" index="0" allow="pedestrian" speed="13.89" length="113.58" width="2.00" shape="619.54,718.43 619.54,604.85"/>
        <lane id="N2_J22_1" index="1" disallow="pedestrian" speed="13.89" length="113.58" shape="622.14,718.43 622.14,604.85"/>
    </edge>
    <edge id="N3_J32" from="N3" to="J32" priority="2">
        <lane id="N3_J32_0" index="0" allow="pedestrian" speed="8.33" length="111.66" width="2.00" shape="774.20,687.67 774.20,576.01"/>
        <lane id="N3_J32_1" index="1" disallow="pedestrian" speed="8.33" length="111.66" shape="776.80,687.67 776.80,576.01"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="3">
        <lane id="S0_J00_0" index="0" allow="pedestrian" speed="13.89" length="111.72" width="2.00" shape="260.99,150.25 260.99,261.97"/>
        <lane id="S0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="111.72" shape="258.39,150.25 258.39,261.97"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="3">
        <lane id="S1_J10_0" index="0" allow="pedestrian" speed="8.33" length="113.70" width="2.00" shape="471.34,110.16 471.34,223.86"/>
        <lane id="S1_J10_1" index="1" disallow="pedestrian" speed="8.33" length="113.70" shape="468.74,110.16 468.74,223.86"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" allow="pedestrian" speed="13.89" length="111.11" width="2.00" shape="612.40,150.43 612.40,261.54"/>
        <lane id="S2_J20_1" index="1" disallow="pedestrian" speed="13.89" length="111.11" shape="609.80,150.43 609.80,261.54"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="2">
        <lane id="S3_J30_0" index="0" allow="pedestrian" speed="8.33" length="112.80" width="2.00" shape="802.48,109.07 802.48,221.87"/>
        <lane id="S3_J30_1" index="1" disallow="pedestrian" speed="8.33" length="112.80" shape="799.88,109.07 799.88,221.87"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="3">
        <lane id="W0_J00_0" index="0" allow="pedestrian" speed="8.33" length="112.80" width="2.00" shape="136.79,266.05 249.59,266.05"/>
        <lane id="W0_J00_1" index="1" disallow="pedestrian" speed="8.33" length="112.80" shape="136.79,268.65 249.59,268.65"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="2">
        <lane id="W1_J01_0" index="0" allow="pedestrian" speed="11.11" length="111.10" width="2.00" shape="148.61,387.03 259.71,387.03"/>
        <lane id="W1_J01_1" index="1" disallow="pedestrian" speed="11.11" length="111.10" shape="148.61,389.63 259.71,389.63"/>
        <lane id="W1_J01_2" index="2" disallow="pedestrian" speed="11.11" length="111.10" shape="148.61,392.83 259.71,392.83"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="113.47,574.53 226.27,574.53"/>
        <lane id="W2_J02_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="113.47,577.13 226.27,577.13"/>
    </edge>

    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J30" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J32" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="918.28" y="229.07" incLanes="J30_E0_0 J30_E0_1" intLanes="" shape="918.28,229.07 918.28,223.87 918.28,229.07"/>
    <junction id="E1" type="dead_end" x="922.33" y="367.54" incLanes="J31_E1_0 J31_E1_1 J31_E1_2" intLanes="" shape="922.33,367.54 922.33,359.14 922.33,367.54"/>
    <junction id="E2" type="dead_end" x="898.40" y="567.67" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="898.40,567.67 898.40,562.47 898.40,567.67"/>
    <junction id="J00" type="priority_stop" x="256.79" y="270.25" incLanes="J01_J00_0 J01_J00_1 J10_J00_0 J10_J00_1 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1 :J00_w1_0 :J00_w2_0 :J00_w3_0 :J00_w0_0" intLanes=":J00_12_0 :J00_1_0 :J00_13_0 :J00_3_0 :J00_4_0 :J00_5_0 :J00_14_0 :J00_7_0 :J00_15_0 :J00_9_0 :J00_10_0 :J00_11_0 :J00_c0_0 :J00_c1_0 :J00_c2_0 :J00_c3_0" shape="252.25,277.45 262.60,276.46 262.89,275.28 263.33,274.80 263.99,274.40 264.84,274.07 265.90,273.81 263.95,263.59 262.86,263.58 262.48,263.37 262.21,263.03 262.04,262.57 261.99,261.97 251.59,261.97 251.37,263.68 251.09,264.28 250.70,264.71 250.20,264.96 249.59,265.05 249.59,275.45 250.98,275.67 251.49,275.95 251.87,276.34 252.12,276.84">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000111000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J01" type="priority_stop" x="268.61" y="394.43" incLanes="J11_J01_0 J11_J01_1 J11_J01_2 J00_J01_0 J00_J01_1 W1_J01_0 W1_J01_1 W1_J01_2 J02_J01_0 J02_J01_1 :J01_w1_0 :J01_w2_0 :J01_w3_0 :J01_w0_0" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_3_0 :J01_14_0 :J01_5_0 :J01_15_0 :J01_7_0 :J01_8_0 :J01_8_1 :J01_10_0 :J01_16_0 :J01_12_0 :J01_17_0 :J01_c0_0 :J01_c1_0 :J01_c2_0 :J01_c3_0" shape="274.20,403.52 276.11,386.83 274.39,386.26 273.75,385.71 273.27,385.00 272.93,384.11 272.75,383.05 262.40,384.04 262.18,385.15 261.82,385.53 261.29,385.81 260.59,385.97 259.71,386.03 259.71,402.83 260.78,403.05 261.12,403.32 261.33,403.70 261.40,404.19 261.34,404.79 271.56,406.74 272.14,404.85 272.55,404.22 273.02,403.78 273.57,403.55">
        <request index="0"  response="100000000000100000" foes="100100010000100000" cont="0"/>
        <request index="1"  response="000011100001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000011100001100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001011001111100000" foes="001111001111100000" cont="0"/>
        <request index="4"  response="000100000000000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="000000000000000000" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001000000000000" foes="011001011100001110" cont="1"/>
        <request index="7"  response="001001000000000000" foes="011001000000001000" cont="0"/>
        <request index="8"  response="000011000001110000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000011000001110000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100011000001100111" foes="110011000001100111" cont="0"/>
        <request index="11" response="010000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="000000000000000000" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100000000100000" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J02" type="priority_stop" x="233.47" y="578.73" incLanes="N0_J02_0 N0_J02_1 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 W2_J02_0 W2_J02_1 :J02_w1_0 :J02_w2_0 :J02_w3_0 :J02_w0_0" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_12_0 :J02_4_0 :J02_13_0 :J02_6_0 :J02_7_0 :J02_8_0 :J02_14_0 :J02_10_0 :J02_15_0 :J02_c0_0 :J02_c1_0 :J02_c2_0 :J02_c3_0" shape="228.27,585.93 238.67,585.93 239.08,584.66 239.58,584.20 240.29,583.85 241.21,583.62 242.32,583.50 241.81,573.11 240.75,572.95 240.41,572.70 240.20,572.33 240.13,571.85 240.19,571.25 229.97,569.30 229.20,571.65 228.64,572.47 227.97,573.06 227.18,573.41 226.27,573.53 226.27,583.93 227.38,584.15 227.77,584.43 228.05,584.82 228.21,585.32">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111000000000" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110111" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J10" type="traffic_light" x="467.14" y="230.16" incLanes="J20_J10_0 J20_J10_1 S1_J10_0 S1_J10_1 J00_J10_0 J00_J10_1 J11_J10_0 J11_J10_1 :J10_w1_0 :J10_w2_0 :J10_w3_0 :J10_w0_0" intLanes=":J10_12_0 :J10_1_0 :J10_13_0 :J10_14_0 :J10_4_0 :J10_15_0 :J10_16_0 :J10_7_0 :J10_17_0 :J10_18_0 :J10_10_0 :J10_19_0 :J10_c0_0 :J10_c1_0 :J10_c2_0 :J10_c3_0" shape="473.14,237.28 476.00,227.28 473.96,226.44 473.25,225.90 472.75,225.30 472.44,224.61 472.34,223.86 461.94,223.86 461.36,225.08 460.64,225.61 459.63,226.08 458.33,226.49 456.74,226.85 458.69,237.07 459.74,237.08 460.07,237.28 460.27,237.61 460.34,238.07 460.29,238.66 470.52,240.54 471.12,238.49 471.52,237.82 471.99,237.40 472.53,237.22">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100111100" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J11" type="priority" x="433.41" y="413.29" incLanes="J12_J11_0 J12_J11_1 J21_J11_0 J21_J11_1 J21_J11_2 J10_J11_0 J10_J11_1 J01_J11_0 J01_J11_1 J01_J11_2 :J11_w1_0 :J11_w2_0 :J11_w3_0 :J11_w0_0" intLanes=":J11_14_0 :J11_1_0 :J11_15_0 :J11_3_0 :J11_4_0 :J11_4_1 :J11_6_0 :J11_16_0 :J11_8_0 :J11_17_0 :J11_10_0 :J11_11_0 :J11_11_1 :J11_13_0 :J11_c0_0 :J11_c1_0 :J11_c2_0 :J11_c3_0" shape="428.63,423.39 439.02,422.96 439.64,421.75 440.45,421.24 441.60,420.79 443.08,420.40 444.90,420.07 442.43,403.46 441.37,403.40 441.04,403.18 440.84,402.84 440.76,402.38 440.82,401.78 430.59,399.90 429.91,402.38 429.47,403.23 428.97,403.81 428.40,404.13 427.77,404.19 425.86,420.88 427.36,421.30 427.89,421.66 428.28,422.13 428.53,422.71">
        <request index="0"  response="100000000000000000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="000000000000000000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001000000100000000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="000100000100000000" foes="001110000100000000" cont="0"/>
        <request index="4"  response="000000001100000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="000000001100000111" foes="101010001100000111" cont="0"/>
        <request index="6"  response="010001111100000110" foes="011001111100000110" cont="0"/>
        <request index="7"  response="001000000000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="000000000000000000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="100000000000000010" foes="110011100001110010" cont="1"/>
        <request index="10" response="010000000000000010" foes="110000000001000010" cont="0"/>
        <request index="11" response="000000001110000110" foes="101000001111000110" cont="0"/>
        <request index="12" response="000000001110000110" foes="101000001111000110" cont="0"/>
        <request index="13" response="000100001100111110" foes="100100001100111110" cont="0"/>
        <request index="14" response="000000000100000111" foes="000010000100001111" cont="0"/>
        <request index="15" response="000001100001111000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000001110000010" foes="000000011111000010" cont="0"/>
        <request index="17" response="000011110000110000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J12" type="traffic_light" x="439.92" y="568.59" incLanes="N1_J12_0 N1_J12_1 J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J02_J12_0 J02_J12_1 :J12_w1_0 :J12_w2_0 :J12_w3_0 :J12_w0_0" intLanes=":J12_12_0 :J12_1_0 :J12_13_0 :J12_14_0 :J12_4_0 :J12_15_0 :J12_16_0 :J12_7_0 :J12_17_0 :J12_18_0 :J12_10_0 :J12_19_0 :J12_c0_0 :J12_c1_0 :J12_c2_0 :J12_c3_0" shape="434.72,576.70 445.12,576.70 445.34,575.63 445.61,575.28 446.00,575.07 446.49,574.98 447.09,575.02 448.76,564.76 446.62,564.09 445.86,563.56 445.31,562.91 444.96,562.13 444.82,561.22 434.42,561.65 434.22,562.77 433.91,563.18 433.48,563.48 432.91,563.67 432.21,563.76 432.72,574.15 433.83,574.39 434.22,574.74 434.50,575.24 434.66,575.90">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100111100" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J20" type="traffic_light" x="608.20" y="270.43" incLanes="J21_J20_0 J21_J20_1 J30_J20_0 J30_J20_1 S2_J20_0 S2_J20_1 J10_J20_0 J10_J20_1 :J20_w1_0 :J20_w2_0 :J20_w3_0 :J20_w0_0" intLanes=":J20_12_0 :J20_1_0 :J20_13_0 :J20_14_0 :J20_4_0 :J20_15_0 :J20_16_0 :J20_7_0 :J20_17_0 :J20_18_0 :J20_10_0 :J20_19_0 :J20_c0_0 :J20_c1_0 :J20_c2_0 :J20_c3_0" shape="603.05,276.70 613.45,276.61 613.90,275.40 614.47,274.89 615.27,274.44 616.30,274.04 617.57,273.71 615.35,263.55 614.27,263.52 613.89,263.26 613.62,262.85 613.45,262.27 613.40,261.54 603.00,261.54 602.79,262.59 602.52,262.90 602.15,263.07 601.66,263.10 601.08,262.99 598.22,272.99 600.90,274.01 601.83,274.60 602.51,275.25 602.91,275.94">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110111110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100111100" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J21" type="priority_stop" x="609.13" y="387.15" incLanes="J22_J21_0 J22_J21_1 J31_J21_0 J31_J21_1 J31_J21_2 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1 J11_J21_2 :J21_w1_0 :J21_w2_0 :J21_w3_0 :J21_w0_0" intLanes=":J21_14_0 :J21_1_0 :J21_15_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_16_0 :J21_8_0 :J21_17_0 :J21_10_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c0_0 :J21_c1_0 :J21_c2_0 :J21_c3_0" shape="604.69,398.32 615.07,397.60 615.31,396.13 615.70,395.58 616.27,395.16 617.02,394.87 617.95,394.70 616.25,377.98 615.14,377.87 614.75,377.64 614.47,377.27 614.30,376.79 614.24,376.19 603.84,376.27 603.44,378.09 602.92,378.79 602.19,379.34 601.25,379.74 600.10,380.00 602.57,396.62 603.69,396.68 604.09,396.90 604.39,397.24 604.59,397.72">
        <request index="0"  response="100000000000000000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="000000000000000000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001000000100000000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="000100000100000000" foes="001110000100000000" cont="0"/>
        <request index="4"  response="000000001100000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="000000001100000111" foes="101010001100000111" cont="0"/>
        <request index="6"  response="010001111100000110" foes="011001111100000110" cont="0"/>
        <request index="7"  response="001000000000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="000000000000000000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="100000000000000010" foes="110011100001110010" cont="1"/>
        <request index="10" response="010000000000000010" foes="110000000001000010" cont="0"/>
        <request index="11" response="000000001110000110" foes="101000001111000110" cont="0"/>
        <request index="12" response="000000001110000110" foes="101000001111000110" cont="0"/>
        <request index="13" response="000100001100111110" foes="100100001100111110" cont="0"/>
        <request index="14" response="000000000100000111" foes="000010000100001111" cont="0"/>
        <request index="15" response="000001100001111000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000001110000010" foes="000000011111000010" cont="0"/>
        <request index="17" response="000011110000110000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="623.74" y="598.43" incLanes="N2_J22_0 N2_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1 :J22_w1_0 :J22_w2_0 :J22_w3_0 :J22_w0_0" intLanes=":J22_12_0 :J22_1_0 :J22_13_0 :J22_14_0 :J22_4_0 :J22_15_0 :J22_16_0 :J22_7_0 :J22_17_0 :J22_18_0 :J22_10_0 :J22_19_0 :J22_c0_0 :J22_c1_0 :J22_c2_0 :J22_c3_0" shape="618.54,604.85 628.94,604.85 629.34,603.58 629.83,603.06 630.53,602.62 631.42,602.26 632.51,601.99 630.48,591.79 629.37,591.71 628.96,591.42 628.66,590.96 628.45,590.33 628.34,589.53 617.96,590.25 617.82,591.32 617.57,591.67 617.21,591.88 616.73,591.97 616.13,591.93 614.46,602.19 616.73,602.78 617.52,603.19 618.09,603.67 618.43,604.22">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100111100" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J30" type="traffic_light" x="798.28" y="229.07" incLanes="J31_J30_0 J31_J30_1 E0_J30_0 E0_J30_1 S3_J30_0 S3_J30_1 J20_J30_0 J20_J30_1 :J30_w1_0 :J30_w2_0 :J30_w3_0 :J30_w0_0" intLanes=":J30_12_0 :J30_1_0 :J30_13_0 :J30_14_0 :J30_4_0 :J30_15_0 :J30_16_0 :J30_7_0 :J30_17_0 :J30_18_0 :J30_10_0 :J30_19_0 :J30_c0_0 :J30_c1_0 :J30_c2_0 :J30_c3_0" shape="793.32,237.48 803.72,237.18 803.89,235.56 804.16,235.00 804.53,234.59 805.03,234.35 805.63,234.27 805.63,223.87 804.44,223.65 804.02,223.37 803.72,222.98 803.54,222.48 803.48,221.87 793.08,221.87 792.64,223.64 792.08,224.34 791.31,224.93 790.32,225.40 789.10,225.75 791.31,235.91 792.40,235.89 792.79,236.09 793.07,236.42 793.25,236.88">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110111110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111100000100" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J31" type="priority" x="802.33" y="367.54" incLanes="E1_J31_0 E1_J31_1 E1_J31_2 J30_J31_0 J30_J31_1 J21_J31_0 J21_J31_1 J21_J31_2 J32_J31_0 J32_J31_1 :J31_w1_0 :J31_w2_0 :J31_w3_0 :J31_w0_0" intLanes=":J31_14_0 :J31_1_0 :J31_1_1 :J31_15_0 :J31_4_0 :J31_5_0 :J31_6_0 :J31_16_0 :J31_8_0 :J31_8_1 :J31_17_0 :J31_11_0 :J31_12_0 :J31_13_0 :J31_c0_0 :J31_c1_0 :J31_c2_0 :J31_c3_0" shape="809.29,375.94 809.29,359.14 808.17,358.92 807.77,358.64 807.48,358.25 807.30,357.75 807.23,357.14 796.83,357.44 796.36,358.72 795.74,359.21 794.86,359.61 793.72,359.91 792.32,360.11 794.02,376.83 795.10,376.94 795.45,377.17 795.68,377.53 795.79,378.01 795.77,378.61 806.10,379.85 806.66,377.68 807.13,376.92 807.72,376.37 808.44,376.05">
        <request index="0"  response="100000000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000000000000000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001000001110000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="000100001100000000" foes="001100001100000000" cont="0"/>
        <request index="5"  response="000000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="001000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000000000000000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100000000000000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="010000000000000110" foes="110000000000000110" cont="0"/>
        <request index="12" response="000000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100011100101110" foes="100100011100101110" cont="0"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J32" type="traffic_light" x="778.40" y="567.67" incLanes="N3_J32_0 N3_J32_1 E2_J32_0 E2_J32_1 J31_J32_0 J31_J32_1 J22_J32_0 J22_J32_1 :J32_w1_0 :J32_w2_0 :J32_w3_0 :J32_w0_0" intLanes=":J32_12_0 :J32_1_0 :J32_13_0 :J32_14_0 :J32_4_0 :J32_15_0 :J32_16_0 :J32_7_0 :J32_17_0 :J32_18_0 :J32_10_0 :J32_19_0 :J32_c0_0 :J32_c1_0 :J32_c2_0 :J32_c3_0" shape="773.20,576.01 783.60,576.01 783.90,574.26 784.26,573.65 784.78,573.22 785.45,572.96 786.26,572.87 786.26,562.47 785.17,562.25 784.82,561.97 784.59,561.59 784.48,561.09 784.50,560.48 774.17,559.25 773.40,561.60 772.69,562.51 771.75,563.25 770.59,563.81 769.21,564.20 771.24,574.40 772.33,574.40 772.71,574.60 772.98,574.94 773.15,575.41">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011100000100" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="N0" type="dead_end" x="233.47" y="698.73" incLanes="J02_N0_0 J02_N0_1" intLanes="" shape="233.47,698.73 238.67,698.73 233.47,698.73"/>
    <junction id="N1" type="dead_end" x="439.92" y="688.59" incLanes="J12_N1_0 J12_N1_1" intLanes="" shape="439.92,688.59 445.12,688.59 439.92,688.59"/>
    <junction id="N2" type="dead_end" x="623.74" y="718.43" incLanes="J22_N2_0 J22_N2_1" intLanes="" shape="623.74,718.43 628.94,718.43 623.74,718.43"/>
    <junction id="N3" type="dead_end" x="778.40" y="687.67" incLanes="J32_N3_0 J32_N3_1" intLanes="" shape="778.40,687.67 783.60,687.67 778.40,687.67"/>
    <junction id="S0" type="dead_end" x="256.79" y="150.25" incLanes="J00_S0_0 J00_S0_1" intLanes="" shape="256.79,150.25 251.59,150.25 256.79,150.25"/>
    <junction id="S1" type="dead_end" x="467.14" y="110.16" incLanes="J10_S1_0 J10_S1_1" intLanes="" shape="467.14,110.16 461.94,110.16 467.14,110.16"/>
    <junction id="S2" type="dead_end" x="608.20" y="150.43" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="608.20,150.43 603.00,150.43 608.20,150.43"/>
    <junction id="S3" type="dead_end" x="798.28" y="109.07" incLanes="J30_S3_0 J30_S3_1" intLanes="" shape="798.28,109.07 793.08,109.07 798.28,109.07"/>
    <junction id="W0" type="dead_end" x="136.79" y="270.25" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="136.79,270.25 136.79,275.45 136.79,270.25"/>
    <junction id="W1" type="dead_end" x="148.61" y="394.43" incLanes="J01_W1_0 J01_W1_1 J01_W1_2" intLanes="" shape="148.61,394.43 148.61,402.83 148.61,394.43"/>
    <junction id="W2" type="dead_end" x="113.47" y="578.73" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="113.47,578.73 113.47,583.93 113.47,578.73"/>

    <junction id=":J00_12_0" type="internal" x="253.59" y="272.94" incLanes=":J00_0_0" intLanes=":J00_4_0 :J00_8_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J00_13_0" type="internal" x="256.09" y="273.42" incLanes=":J00_2_0 S0_J00_1" intLanes=":J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_10_0 :J00_11_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_14_0" type="internal" x="260.47" y="266.65" incLanes=":J00_6_0" intLanes=":J00_2_0 :J00_10_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_15_0" type="internal" x="257.74" y="266.48" incLanes=":J00_8_0 J01_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_4_0 :J00_5_0 :J00_10_0 :J00_11_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J01_14_0" type="internal" x="271.85" y="388.85" incLanes=":J01_4_0" intLanes=":J01_8_0 :J01_8_1 :J01_13_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_15_0" type="internal" x="268.97" y="389.07" incLanes=":J01_6_0 J02_J01_1" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_8_0 :J01_8_1 :J01_10_0 :J01_11_0 :J01_12_0 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_16_0" type="internal" x="263.71" y="400.48" incLanes=":J01_11_0" intLanes=":J01_1_0 :J01_1_1 :J01_6_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_17_0" type="internal" x="266.57" y="399.72" incLanes=":J01_13_0 J00_J01_1" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_4_0 :J01_5_0 :J01_8_0 :J01_8_1 :J01_10_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J02_12_0" type="internal" x="236.59" y="581.93" incLanes=":J02_3_0" intLanes=":J02_7_0 :J02_11_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_13_0" type="internal" x="237.51" y="579.41" incLanes=":J02_5_0 W2_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_14_0" type="internal" x="232.09" y="573.77" incLanes=":J02_9_0" intLanes=":J02_1_0 :J02_5_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_15_0" type="internal" x="230.12" y="577.68" incLanes=":J02_11_0 J12_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J10_12_0" type="internal" x="468.35" y="236.07" incLanes=":J10_0_0" intLanes=":J10_4_0 :J10_8_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J10_13_0" type="internal" x="470.17" y="232.11" incLanes=":J10_2_0 J00_J10_1" intLanes=":J10_4_0 :J10_5_0 :J10_6_0 :J10_7_0 :J10_10_0 :J10_11_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_14_0" type="internal" x="471.36" y="228.94" incLanes=":J10_3_0" intLanes=":J10_7_0 :J10_11_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_15_0" type="internal" x="468.07" y="227.32" incLanes=":J10_5_0 J11_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_16_0" type="internal" x="463.61" y="227.86" incLanes=":J10_6_0" intLanes=":J10_2_0 :J10_10_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_17_0" type="internal" x="462.27" y="230.15" incLanes=":J10_8_0 J20_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_5_0 :J10_10_0 :J10_11_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_18_0" type="internal" x="462.15" y="233.89" incLanes=":J10_9_0" intLanes=":J10_1_0 :J10_5_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_19_0" type="internal" x="465.40" y="234.45" incLanes=":J10_11_0 S1_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_7_0 :J10_8_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J11_14_0" type="internal" x="430.12" y="418.79" incLanes=":J11_0_0" intLanes=":J11_4_0 :J11_4_1 :J11_9_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J11_15_0" type="internal" x="432.75" y="418.18" incLanes=":J11_2_0 J10_J11_1" intLanes=":J11_4_0 :J11_4_1 :J11_6_0 :J11_7_0 :J11_8_0 :J11_11_0 :J11_11_1 :J11_13_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_16_0" type="internal" x="438.83" y="406.45" incLanes=":J11_7_0" intLanes=":J11_2_0 :J11_11_0 :J11_11_1 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_17_0" type="internal" x="435.46" y="407.50" incLanes=":J11_9_0 J12_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_4_1 :J11_6_0 :J11_11_0 :J11_11_1 :J11_13_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J12_12_0" type="internal" x="436.61" y="571.79" incLanes=":J12_0_0" intLanes=":J12_4_0 :J12_8_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J12_13_0" type="internal" x="438.92" y="572.55" incLanes=":J12_2_0 J11_J12_1" intLanes=":J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_10_0 :J12_11_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_14_0" type="internal" x="442.78" y="572.70" incLanes=":J12_3_0" intLanes=":J12_7_0 :J12_11_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_15_0" type="internal" x="443.34" y="570.11" incLanes=":J12_5_0 J02_J12_1" intLanes=":J12_1_0 :J12_2_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_16_0" type="internal" x="444.36" y="566.89" incLanes=":J12_6_0" intLanes=":J12_2_0 :J12_10_0 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_17_0" type="internal" x="440.66" y="565.49" incLanes=":J12_8_0 N1_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_5_0 :J12_10_0 :J12_11_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_18_0" type="internal" x="436.84" y="565.55" incLanes=":J12_9_0" intLanes=":J12_1_0 :J12_5_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_19_0" type="internal" x="436.38" y="567.77" incLanes=":J12_11_0 J22_J12_1" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_7_0 :J12_8_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J20_12_0" type="internal" x="602.92" y="271.09" incLanes=":J20_0_0" intLanes=":J20_4_0 :J20_8_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J20_13_0" type="internal" x="607.28" y="273.15" incLanes=":J20_2_0 S2_J20_1" intLanes=":J20_4_0 :J20_5_0 :J20_6_0 :J20_7_0 :J20_10_0 :J20_11_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_14_0" type="internal" x="611.57" y="272.57" incLanes=":J20_3_0" intLanes=":J20_7_0 :J20_11_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_15_0" type="internal" x="612.34" y="270.49" incLanes=":J20_5_0 J10_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_7_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_16_0" type="internal" x="611.93" y="266.61" incLanes=":J20_6_0" intLanes=":J20_2_0 :J20_10_0 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_17_0" type="internal" x="609.15" y="266.07" incLanes=":J20_8_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_4_0 :J20_5_0 :J20_10_0 :J20_11_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_18_0" type="internal" x="605.40" y="265.54" incLanes=":J20_9_0" intLanes=":J20_1_0 :J20_5_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_19_0" type="internal" x="604.71" y="268.41" incLanes=":J20_11_0 J30_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_7_0 :J20_8_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J21_14_0" type="internal" x="606.19" y="393.73" incLanes=":J21_0_0" intLanes=":J21_4_0 :J21_4_1 :J21_9_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J21_15_0" type="internal" x="608.71" y="392.06" incLanes=":J21_2_0 J20_J21_1" intLanes=":J21_4_0 :J21_4_1 :J21_6_0 :J21_7_0 :J21_8_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_16_0" type="internal" x="612.50" y="380.70" incLanes=":J21_7_0" intLanes=":J21_2_0 :J21_11_0 :J21_11_1 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_17_0" type="internal" x="610.14" y="381.44" incLanes=":J21_9_0 J22_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J22_12_0" type="internal" x="618.88" y="599.90" incLanes=":J22_0_0" intLanes=":J22_4_0 :J22_8_0 :J22_c0_0 :J22_c3_0"/>
    <junction id=":J22_13_0" type="internal" x="622.71" y="601.36" incLanes=":J22_2_0 J21_J22_1" intLanes=":J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0"/>
    <junction id=":J22_14_0" type="internal" x="626.85" y="600.85" incLanes=":J22_3_0" intLanes=":J22_7_0 :J22_11_0 :J22_c0_0 :J22_c1_0"/>
    <junction id=":J22_15_0" type="internal" x="627.59" y="598.64" incLanes=":J22_5_0 J12_J22_1" intLanes=":J22_1_0 :J22_2_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_c1_0 :J22_c2_0"/>
    <junction id=":J22_16_0" type="internal" x="626.98" y="594.71" incLanes=":J22_6_0" intLanes=":J22_2_0 :J22_10_0 :J22_c1_0 :J22_c2_0"/>
    <junction id=":J22_17_0" type="internal" x="624.31" y="594.46" incLanes=":J22_8_0 N2_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_4_0 :J22_5_0 :J22_10_0 :J22_11_0 :J22_c2_0 :J22_c3_0"/>
    <junction id=":J22_18_0" type="internal" x="620.60" y="594.08" incLanes=":J22_9_0" intLanes=":J22_1_0 :J22_5_0 :J22_c2_0 :J22_c3_0"/>
    <junction id=":J22_19_0" type="internal" x="620.16" y="596.87" incLanes=":J22_11_0 J32_J22_1" intLanes=":J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_7_0 :J22_8_0 :J22_c0_0 :J22_c3_0"/>
    <junction id=":J30_12_0" type="internal" x="794.72" y="232.76" incLanes=":J30_0_0" intLanes=":J30_4_0 :J30_8_0 :J30_c0_0 :J30_c3_0"/>
    <junction id=":J30_13_0" type="internal" x="797.50" y="232.78" incLanes=":J30_2_0 S3_J30_1" intLanes=":J30_4_0 :J30_5_0 :J30_6_0 :J30_7_0 :J30_10_0 :J30_11_0 :J30_c0_0 :J30_c1_0"/>
    <junction id=":J30_14_0" type="internal" x="800.95" y="233.26" incLanes=":J30_3_0" intLanes=":J30_7_0 :J30_11_0 :J30_c0_0 :J30_c1_0"/>
    <junction id=":J30_15_0" type="internal" x="801.62" y="230.06" incLanes=":J30_5_0 J20_J30_1" intLanes=":J30_1_0 :J30_2_0 :J30_7_0 :J30_8_0 :J30_9_0 :J30_10_0 :J30_c1_0 :J30_c2_0"/>
    <junction id=":J30_16_0" type="internal" x="801.63" y="226.25" incLanes=":J30_6_0" intLanes=":J30_2_0 :J30_10_0 :J30_c1_0 :J30_c2_0"/>
    <junction id=":J30_17_0" type="internal" x="799.30" y="225.71" incLanes=":J30_8_0 J31_J30_1" intLanes=":J30_0_0 :J30_1_0 :J30_4_0 :J30_5_0 :J30_10_0 :J30_11_0 :J30_c2_0 :J30_c3_0"/>
    <junction id=":J30_18_0" type="internal" x="795.46" y="225.87" incLanes=":J30_9_0" intLanes=":J30_1_0 :J30_5_0 :J30_c2_0 :J30_c3_0"/>
    <junction id=":J30_19_0" type="internal" x="794.24" y="228.95" incLanes=":J30_11_0 E0_J30_1" intLanes=":J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_7_0 :J30_8_0 :J30_c0_0 :J30_c3_0"/>
    <junction id=":J31_14_0" type="internal" x="803.75" y="375.54" incLanes=":J31_0_0" intLanes=":J31_5_0 :J31_10_0 :J31_c0_0 :J31_c3_0"/>
    <junction id=":J31_15_0" type="internal" x="805.76" y="368.45" incLanes=":J31_3_0 J21_J31_1 J21_J31_2" intLanes=":J31_5_0 :J31_6_0 :J31_7_0 :J31_8_0 :J31_8_1 :J31_12_0 :J31_13_0 :J31_c0_0 :J31_c1_0"/>
    <junction id=":J31_16_0" type="internal" x="798.82" y="361.39" incLanes=":J31_7_0" intLanes=":J31_3_0 :J31_12_0 :J31_c1_0 :J31_c2_0"/>
    <junction id=":J31_17_0" type="internal" x="797.04" y="367.18" incLanes=":J31_10_0 E1_J31_1 E1_J31_2" intLanes=":J31_0_0 :J31_1_0 :J31_1_1 :J31_5_0 :J31_6_0 :J31_12_0 :J31_13_0 :J31_c2_0 :J31_c3_0"/>
    <junction id=":J32_12_0" type="internal" x="774.70" y="571.31" incLanes=":J32_0_0" intLanes=":J32_4_0 :J32_8_0 :J32_c0_0 :J32_c3_0"/>
    <junction id=":J32_13_0" type="internal" x="777.45" y="571.55" incLanes=":J32_2_0 J31_J32_1" intLanes=":J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_10_0 :J32_11_0 :J32_c0_0 :J32_c1_0"/>
    <junction id=":J32_14_0" type="internal" x="780.98" y="572.01" incLanes=":J32_3_0" intLanes=":J32_7_0 :J32_11_0 :J32_c0_0 :J32_c1_0"/>
    <junction id=":J32_15_0" type="internal" x="782.10" y="568.67" incLanes=":J32_5_0 J22_J32_1" intLanes=":J32_1_0 :J32_2_0 :J32_7_0 :J32_8_0 :J32_9_0 :J32_10_0 :J32_c1_0 :J32_c2_0"/>
    <junction id=":J32_16_0" type="internal" x="782.26" y="564.80" incLanes=":J32_6_0" intLanes=":J32_2_0 :J32_10_0 :J32_c1_0 :J32_c2_0"/>
    <junction id=":J32_17_0" type="internal" x="779.77" y="564.24" incLanes=":J32_8_0 N3_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_4_0 :J32_5_0 :J32_10_0 :J32_11_0 :J32_c2_0 :J32_c3_0"/>
    <junction id=":J32_18_0" type="internal" x="776.38" y="563.54" incLanes=":J32_9_0" intLanes=":J32_1_0 :J32_5_0 :J32_c2_0 :J32_c3_0"/>
    <junction id=":J32_19_0" type="internal" x="774.33" y="567.49" incLanes=":J32_11_0 E2_J32_1" intLanes=":J32_1_0 :J32_2_0 :J32_3_0 :J32_4_0 :J32_7_0 :J32_8_0 :J32_c0_0 :J32_c3_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_3_0" tl="J30" linkIndex="3" dir="r" state="o"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_4_0" tl="J30" linkIndex="4" dir="s" state="o"/>
    <connection from="E0_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_5_0" tl="J30" linkIndex="5" dir="l" state="o"/>
    <connection from="E1_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_0_0" dir="r" state="m"/>
    <connection from="E1_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_1_0" dir="s" state="M"/>
    <connection from="E1_J31" to="J31_J21" fromLane="2" toLane="2" via=":J31_1_1" dir="s" state="M"/>
    <connection from="E1_J31" to="J31_J30" fromLane="2" toLane="1" via=":J31_3_0" dir="l" state="m"/>
    <connection from="E2_J32" to="J32_N3" fromLane="1" toLane="1" via=":J32_3_0" tl="J32" linkIndex="3" dir="r" state="o"/>
    <connection from="E2_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_4_0" tl="J32" linkIndex="4" dir="s" state="o"/>
    <connection from="E2_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_5_0" tl="J32" linkIndex="5" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_4_0" dir="r" state="m"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_5_0" dir="s" state="M"/>
    <connection from="J00_J01" to="J01_W1" fromLane="1" toLane="2" via=":J01_6_0" dir="l" state="m"/>
    <connection from="J00_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_6_0" tl="J10" linkIndex="6" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_7_0" tl="J10" linkIndex="7" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_8_0" tl="J10" linkIndex="8" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_0_0" dir="r" state="m"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_1_0" dir="s" state="M"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_2_0" dir="l" state="m"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_6_0" dir="r" state="s"/>
    <connection from="J01_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_7_0" dir="s" state="s"/>
    <connection from="J01_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_8_0" dir="l" state="s"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_10_0" dir="r" state="m"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_11_0" dir="s" state="m"/>
    <connection from="J01_J11" to="J11_J21" fromLane="2" toLane="2" via=":J11_11_1" dir="s" state="m"/>
    <connection from="J01_J11" to="J11_J12" fromLane="2" toLane="1" via=":J11_13_0" dir="l" state="m"/>
    <connection from="J02_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_11_0" dir="r" state="m"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_12_0" dir="s" state="M"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="2" via=":J01_13_0" dir="l" state="m"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_9_0" tl="J12" linkIndex="9" dir="r" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_10_0" tl="J12" linkIndex="10" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_N1" fromLane="1" toLane="1" via=":J12_11_0" tl="J12" linkIndex="11" dir="l" state="o"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_3_0" dir="r" state="s"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_4_0" dir="s" state="s"/>
    <connection from="J10_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_5_0" dir="l" state="s"/>
    <connection from="J10_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_7_0" dir="r" state="m"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_8_0" dir="s" state="M"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="2" via=":J11_9_0" dir="l" state="m"/>
    <connection from="J10_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_9_0" tl="J20" linkIndex="9" dir="r" state="o"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_10_0" tl="J20" linkIndex="10" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_11_0" tl="J20" linkIndex="11" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_0_0" dir="r" state="s"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_1_0" dir="s" state="s"/>
    <connection from="J11_J01" to="J01_W1" fromLane="2" toLane="2" via=":J01_1_1" dir="s" state="s"/>
    <connection from="J11_J01" to="J01_J00" fromLane="2" toLane="1" via=":J01_3_0" dir="l" state="s"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_9_0" tl="J10" linkIndex="9" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_10_0" tl="J10" linkIndex="10" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_6_0" tl="J12" linkIndex="6" dir="r" state="o"/>
    <connection from="J11_J12" to="J12_N1" fromLane="1" toLane="1" via=":J12_7_0" tl="J12" linkIndex="7" dir="s" state="o"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_8_0" tl="J12" linkIndex="8" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_10_0" dir="r" state="s"/>
    <connection from="J11_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_11_0" dir="s" state="s"/>
    <connection from="J11_J21" to="J21_J31" fromLane="2" toLane="2" via=":J21_11_1" dir="s" state="s"/>
    <connection from="J11_J21" to="J21_J22" fromLane="2" toLane="1" via=":J21_13_0" dir="l" state="s"/>
    <connection from="J12_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_3_0" dir="r" state="m"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_0" dir="s" state="M"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_5_0" dir="l" state="m"/>
    <connection from="J12_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_0_0" dir="r" state="m"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_1_0" dir="s" state="M"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="2" via=":J11_2_0" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_9_0" tl="J22" linkIndex="9" dir="r" state="o"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_10_0" tl="J22" linkIndex="10" dir="s" state="o"/>
    <connection from="J12_J22" to="J22_N2" fromLane="1" toLane="1" via=":J22_11_0" tl="J22" linkIndex="11" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_2_0" tl="J10" linkIndex="2" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_7_0" dir="r" state="m"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_8_0" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="2" via=":J21_9_0" dir="l" state="m"/>
    <connection from="J20_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_9_0" tl="J30" linkIndex="9" dir="r" state="o"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_10_0" tl="J30" linkIndex="10" dir="s" state="o"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_11_0" tl="J30" linkIndex="11" dir="l" state="o"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_3_0" dir="r" state="m"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_4_0" dir="s" state="m"/>
    <connection from="J21_J11" to="J11_J01" fromLane="2" toLane="2" via=":J11_4_1" dir="s" state="m"/>
    <connection from="J21_J11" to="J11_J10" fromLane="2" toLane="1" via=":J11_6_0" dir="l" state="m"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_2_0" tl="J20" linkIndex="2" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_6_0" tl="J22" linkIndex="6" dir="r" state="o"/>
    <connection from="J21_J22" to="J22_N2" fromLane="1" toLane="1" via=":J22_7_0" tl="J22" linkIndex="7" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_8_0" tl="J22" linkIndex="8" dir="l" state="o"/>
    <connection from="J21_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_7_0" dir="r" state="m"/>
    <connection from="J21_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_8_0" dir="s" state="M"/>
    <connection from="J21_J31" to="J31_E1" fromLane="2" toLane="2" via=":J31_8_1" dir="s" state="M"/>
    <connection from="J21_J31" to="J31_J32" fromLane="2" toLane="1" via=":J31_10_0" dir="l" state="m"/>
    <connection from="J22_J12" to="J12_N1" fromLane="1" toLane="1" via=":J12_3_0" tl="J12" linkIndex="3" dir="r" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_4_0" tl="J12" linkIndex="4" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_5_0" tl="J12" linkIndex="5" dir="l" state="o"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_0_0" dir="r" state="m"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_1_0" dir="s" state="M"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="2" via=":J21_2_0" dir="l" state="m"/>
    <connection from="J22_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_9_0" tl="J32" linkIndex="9" dir="r" state="o"/>
    <connection from="J22_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_10_0" tl="J32" linkIndex="10" dir="s" state="o"/>
    <connection from="J22_J32" to="J32_N3" fromLane="1" toLane="1" via=":J32_11_0" tl="J32" linkIndex="11" dir="l" state="o"/>
    <connection from="J30_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_3_0" tl="J20" linkIndex="3" dir="r" state="o"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_4_0" tl="J20" linkIndex="4" dir="s" state="o"/>
    <connection from="J30_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_5_0" tl="J20" linkIndex="5" dir="l" state="o"/>
    <connection from="J30_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_4_0" dir="r" state="m"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_5_0" dir="s" state="m"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="2" via=":J31_6_0" dir="l" state="m"/>
    <connection from="J31_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_3_0" dir="r" state="s"/>
    <connection from="J31_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_4_0" dir="s" state="s"/>
    <connection from="J31_J21" to="J21_J11" fromLane="2" toLane="2" via=":J21_4_1" dir="s" state="s"/>
    <connection from="J31_J21" to="J21_J20" fromLane="2" toLane="1" via=":J21_6_0" dir="l" state="s"/>
    <connection from="J31_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_0_0" tl="J30" linkIndex="0" dir="r" state="o"/>
    <connection from="J31_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_1_0" tl="J30" linkIndex="1" dir="s" state="o"/>
    <connection from="J31_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_2_0" tl="J30" linkIndex="2" dir="l" state="o"/>
    <connection from="J31_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_6_0" tl="J32" linkIndex="6" dir="r" state="o"/>
    <connection from="J31_J32" to="J32_N3" fromLane="1" toLane="1" via=":J32_7_0" tl="J32" linkIndex="7" dir="s" state="o"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_8_0" tl="J32" linkIndex="8" dir="l" state="o"/>
    <connection from="J32_J22" to="J22_N2" fromLane="1" toLane="1" via=":J22_3_0" tl="J22" linkIndex="3" dir="r" state="o"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_4_0" tl="J22" linkIndex="4" dir="s" state="o"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_5_0" tl="J22" linkIndex="5" dir="l" state="o"/>
    <connection from="J32_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_11_0" dir="r" state="m"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_12_0" dir="s" state="m"/>
    <connection from="J32_J31" to="J31_E1" fromLane="1" toLane="2" via=":J31_13_0" dir="l" state="m"/>
    <connection from="N0_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_0_0" dir="r" state="s"/>
    <connection from="N0_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_0" dir="s" state="s"/>
    <connection from="N0_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_2_0" dir="l" state="s"/>
    <connection from="N1_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_2_0" tl="J12" linkIndex="2" dir="l" state="o"/>
    <connection from="N2_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_2_0" tl="J22" linkIndex="2" dir="l" state="o"/>
    <connection from="N3_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_0_0" tl="J32" linkIndex="0" dir="r" state="o"/>
    <connection from="N3_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_1_0" tl="J32" linkIndex="1" dir="s" state="o"/>
    <connection from="N3_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_2_0" tl="J32" linkIndex="2" dir="l" state="o"/>
    <connection from="S0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_6_0" dir="r" state="m"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_7_0" dir="s" state="M"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_8_0" dir="l" state="m"/>
    <connection from="S1_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_3_0" tl="J10" linkIndex="3" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_4_0" tl="J10" linkIndex="4" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_5_0" tl="J10" linkIndex="5" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_6_0" tl="J20" linkIndex="6" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_7_0" tl="J20" linkIndex="7" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_8_0" tl="J20" linkIndex="8" dir="l" state="o"/>
    <connection from="S3_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_6_0" tl="J30" linkIndex="6" dir="r" state="o"/>
    <connection from="S3_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_7_0" tl="J30" linkIndex="7" dir="s" state="o"/>
    <connection from="S3_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_8_0" tl="J30" linkIndex="8" dir="l" state="o"/>
    <connection from="W0_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_9_0" dir="r" state="s"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_10_0" dir="s" state="s"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_11_0" dir="l" state="s"/>
    <connection from="W1_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_7_0" dir="r" state="s"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_8_0" dir="s" state="s"/>
    <connection from="W1_J01" to="J01_J11" fromLane="2" toLane="2" via=":J01_8_1" dir="s" state="s"/>
    <connection from="W1_J01" to="J01_J02" fromLane="2" toLane="1" via=":J01_10_0" dir="l" state="s"/>
    <connection from="W2_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_9_0" dir="r" state="m"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_10_0" dir="s" state="M"/>
    <connection from="W2_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_11_0" dir="l" state="m"/>

    <connection from=":J00_0" to="J00_W0" fromLane="0" toLane="1" via=":J00_12_0" dir="r" state="m"/>
    <connection from=":J00_12" to="J00_W0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_1" to="J00_S0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_J10" fromLane="0" toLane="1" via=":J00_13_0" dir="l" state="m"/>
    <connection from=":J00_13" to="J00_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_3" to="J00_J01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J00_4" to="J00_W0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_S0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_6" to="J00_J10" fromLane="0" toLane="1" via=":J00_14_0" dir="r" state="m"/>
    <connection from=":J00_14" to="J00_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_7" to="J00_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_W0" fromLane="0" toLane="1" via=":J00_15_0" dir="l" state="m"/>
    <connection from=":J00_15" to="J00_W0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_9" to="J00_S0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J00_10" to="J00_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_W1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_W1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J01_3" to="J01_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_4" to="J01_J11" fromLane="0" toLane="1" via=":J01_14_0" dir="r" state="m"/>
    <connection from=":J01_14" to="J01_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_5" to="J01_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_6" to="J01_W1" fromLane="0" toLane="2" via=":J01_15_0" dir="l" state="m"/>
    <connection from=":J01_15" to="J01_W1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J01_7" to="J01_J00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_8" to="J01_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J01_10" to="J01_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_11" to="J01_W1" fromLane="0" toLane="1" via=":J01_16_0" dir="r" state="m"/>
    <connection from=":J01_16" to="J01_W1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_12" to="J01_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_13" to="J01_J11" fromLane="0" toLane="2" via=":J01_17_0" dir="l" state="m"/>
    <connection from=":J01_17" to="J01_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_N0" fromLane="0" toLane="1" via=":J02_12_0" dir="r" state="m"/>
    <connection from=":J02_12" to="J02_N0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_J01" fromLane="0" toLane="1" via=":J02_13_0" dir="l" state="m"/>
    <connection from=":J02_13" to="J02_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_6" to="J02_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J02_7" to="J02_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_9" to="J02_J01" fromLane="0" toLane="1" via=":J02_14_0" dir="r" state="m"/>
    <connection from=":J02_14" to="J02_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_10" to="J02_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_N0" fromLane="0" toLane="1" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_N0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_0" to="J10_J11" fromLane="0" toLane="1" via=":J10_12_0" dir="r" state="m"/>
    <connection from=":J10_12" to="J10_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_1" to="J10_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_S1" fromLane="0" toLane="1" via=":J10_13_0" dir="l" state="m"/>
    <connection from=":J10_13" to="J10_S1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_3" to="J10_J20" fromLane="0" toLane="1" via=":J10_14_0" dir="r" state="m"/>
    <connection from=":J10_14" to="J10_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_4" to="J10_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J00" fromLane="0" toLane="1" via=":J10_15_0" dir="l" state="m"/>
    <connection from=":J10_15" to="J10_J00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_6" to="J10_S1" fromLane="0" toLane="1" via=":J10_16_0" dir="r" state="m"/>
    <connection from=":J10_16" to="J10_S1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_7" to="J10_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_8" to="J10_J11" fromLane="0" toLane="1" via=":J10_17_0" dir="l" state="m"/>
    <connection from=":J10_17" to="J10_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_9" to="J10_J00" fromLane="0" toLane="1" via=":J10_18_0" dir="r" state="m"/>
    <connection from=":J10_18" to="J10_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_10" to="J10_S1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J20" fromLane="0" toLane="1" via=":J10_19_0" dir="l" state="m"/>
    <connection from=":J10_19" to="J10_J20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_0" to="J11_J01" fromLane="0" toLane="1" via=":J11_14_0" dir="r" state="m"/>
    <connection from=":J11_14" to="J11_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_1" to="J11_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J21" fromLane="0" toLane="2" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11_J21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_3" to="J11_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_4" to="J11_J01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="1" via=":J11_16_0" dir="r" state="m"/>
    <connection from=":J11_16" to="J11_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_9" to="J11_J01" fromLane="0" toLane="2" via=":J11_17_0" dir="l" state="m"/>
    <connection from=":J11_17" to="J11_J01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_10" to="J11_J10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_11" to="J11_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="1" via=":J12_12_0" dir="r" state="m"/>
    <connection from=":J12_12" to="J12_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_1" to="J12_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="1" via=":J12_13_0" dir="l" state="m"/>
    <connection from=":J12_13" to="J12_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_3" to="J12_N1" fromLane="0" toLane="1" via=":J12_14_0" dir="r" state="m"/>
    <connection from=":J12_14" to="J12_N1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_4" to="J12_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J11" fromLane="0" toLane="1" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_6" to="J12_J22" fromLane="0" toLane="1" via=":J12_16_0" dir="r" state="m"/>
    <connection from=":J12_16" to="J12_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_7" to="J12_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J02" fromLane="0" toLane="1" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_9" to="J12_J11" fromLane="0" toLane="1" via=":J12_18_0" dir="r" state="m"/>
    <connection from=":J12_18" to="J12_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_10" to="J12_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_N1" fromLane="0" toLane="1" via=":J12_19_0" dir="l" state="m"/>
    <connection from=":J12_19" to="J12_N1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J20_0" to="J20_J10" fromLane="0" toLane="1" via=":J20_12_0" dir="r" state="m"/>
    <connection from=":J20_12" to="J20_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_1" to="J20_S2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_J30" fromLane="0" toLane="1" via=":J20_13_0" dir="l" state="m"/>
    <connection from=":J20_13" to="J20_J30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J20_3" to="J20_J21" fromLane="0" toLane="1" via=":J20_14_0" dir="r" state="m"/>
    <connection from=":J20_14" to="J20_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_4" to="J20_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_5" to="J20_S2" fromLane="0" toLane="1" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_S2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J20_6" to="J20_J30" fromLane="0" toLane="1" via=":J20_16_0" dir="r" state="m"/>
    <connection from=":J20_16" to="J20_J30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_7" to="J20_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_8" to="J20_J10" fromLane="0" toLane="1" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J20_9" to="J20_S2" fromLane="0" toLane="1" via=":J20_18_0" dir="r" state="m"/>
    <connection from=":J20_18" to="J20_S2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_10" to="J20_J30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_J21" fromLane="0" toLane="1" via=":J20_19_0" dir="l" state="m"/>
    <connection from=":J20_19" to="J20_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="1" via=":J21_14_0" dir="r" state="m"/>
    <connection from=":J21_14" to="J21_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_1" to="J21_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J31" fromLane="0" toLane="2" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_J31" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J21_6" to="J21_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_7" to="J21_J31" fromLane="0" toLane="1" via=":J21_16_0" dir="r" state="m"/>
    <connection from=":J21_16" to="J21_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_9" to="J21_J11" fromLane="0" toLane="2" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J21_10" to="J21_J20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J21_11" to="J21_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_J31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="1" via=":J22_12_0" dir="r" state="m"/>
    <connection from=":J22_12" to="J22_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_1" to="J22_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="1" via=":J22_13_0" dir="l" state="m"/>
    <connection from=":J22_13" to="J22_J32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_3" to="J22_N2" fromLane="0" toLane="1" via=":J22_14_0" dir="r" state="m"/>
    <connection from=":J22_14" to="J22_N2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_4" to="J22_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J21" fromLane="0" toLane="1" via=":J22_15_0" dir="l" state="m"/>
    <connection from=":J22_15" to="J22_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_6" to="J22_J32" fromLane="0" toLane="1" via=":J22_16_0" dir="r" state="m"/>
    <connection from=":J22_16" to="J22_J32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_7" to="J22_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_J12" fromLane="0" toLane="1" via=":J22_17_0" dir="l" state="m"/>
    <connection from=":J22_17" to="J22_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_9" to="J22_J21" fromLane="0" toLane="1" via=":J22_18_0" dir="r" state="m"/>
    <connection from=":J22_18" to="J22_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_10" to="J22_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_N2" fromLane="0" toLane="1" via=":J22_19_0" dir="l" state="m"/>
    <connection from=":J22_19" to="J22_N2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J30_0" to="J30_J20" fromLane="0" toLane="1" via=":J30_12_0" dir="r" state="m"/>
    <connection from=":J30_12" to="J30_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_1" to="J30_S3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_2" to="J30_E0" fromLane="0" toLane="1" via=":J30_13_0" dir="l" state="m"/>
    <connection from=":J30_13" to="J30_E0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J30_3" to="J30_J31" fromLane="0" toLane="1" via=":J30_14_0" dir="r" state="m"/>
    <connection from=":J30_14" to="J30_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_4" to="J30_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_5" to="J30_S3" fromLane="0" toLane="1" via=":J30_15_0" dir="l" state="m"/>
    <connection from=":J30_15" to="J30_S3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J30_6" to="J30_E0" fromLane="0" toLane="1" via=":J30_16_0" dir="r" state="m"/>
    <connection from=":J30_16" to="J30_E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_7" to="J30_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_8" to="J30_J20" fromLane="0" toLane="1" via=":J30_17_0" dir="l" state="m"/>
    <connection from=":J30_17" to="J30_J20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J30_9" to="J30_S3" fromLane="0" toLane="1" via=":J30_18_0" dir="r" state="m"/>
    <connection from=":J30_18" to="J30_S3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_10" to="J30_E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_J31" fromLane="0" toLane="1" via=":J30_19_0" dir="l" state="m"/>
    <connection from=":J30_19" to="J30_J31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_0" to="J31_J32" fromLane="0" toLane="1" via=":J31_14_0" dir="r" state="m"/>
    <connection from=":J31_14" to="J31_J32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_1" to="J31_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_1" to="J31_J21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J31_3" to="J31_J30" fromLane="0" toLane="1" via=":J31_15_0" dir="l" state="m"/>
    <connection from=":J31_15" to="J31_J30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_4" to="J31_E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J31_5" to="J31_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_6" to="J31_J21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J31_7" to="J31_J30" fromLane="0" toLane="1" via=":J31_16_0" dir="r" state="m"/>
    <connection from=":J31_16" to="J31_J30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_8" to="J31_E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_8" to="J31_E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J31_10" to="J31_J32" fromLane="0" toLane="1" via=":J31_17_0" dir="l" state="m"/>
    <connection from=":J31_17" to="J31_J32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_11" to="J31_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J31_12" to="J31_J30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_13" to="J31_E1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J22" fromLane="0" toLane="1" via=":J32_12_0" dir="r" state="m"/>
    <connection from=":J32_12" to="J32_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_1" to="J32_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_2" to="J32_E2" fromLane="0" toLane="1" via=":J32_13_0" dir="l" state="m"/>
    <connection from=":J32_13" to="J32_E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J32_3" to="J32_N3" fromLane="0" toLane="1" via=":J32_14_0" dir="r" state="m"/>
    <connection from=":J32_14" to="J32_N3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_4" to="J32_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_5" to="J32_J31" fromLane="0" toLane="1" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="J32_J31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J32_6" to="J32_E2" fromLane="0" toLane="1" via=":J32_16_0" dir="r" state="m"/>
    <connection from=":J32_16" to="J32_E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_7" to="J32_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_J22" fromLane="0" toLane="1" via=":J32_17_0" dir="l" state="m"/>
    <connection from=":J32_17" to="J32_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J32_9" to="J32_J31" fromLane="0" toLane="1" via=":J32_18_0" dir="r" state="m"/>
    <connection from=":J32_18" to="J32_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_10" to="J32_E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_11" to="J32_N3" fromLane="0" toLane="1" via=":J32_19_0" dir="l" state="m"/>
    <connection from=":J32_19" to="J32_N3" fromLane="0" toLane="1" dir="l" state="m"/>

    <connection from=":E0_w0" to="E0_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to="E2_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c0" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c1" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c2" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c3" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w0" to=":J00_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J00_w0" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J00" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w1" to=":J00_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J00_w1" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J00" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w2" to=":J00_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J00_w2" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S0_J00" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w3" to=":J00_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J00_w3" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W0_J00" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c0" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c1" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c2" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c3" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w0" to=":J01_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w0" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J01" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w1" to=":J01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w1" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J01" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w2" to=":J01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w2" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W1_J01" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w3" to=":J01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w3" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J01" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c0" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c1" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c2" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c3" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w0" to=":J02_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w0" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N0_J02" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w1" to=":J02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w1" to="J02_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J02" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w2" to=":J02_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w2" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J02" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w3" to=":J02_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w3" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2_J02" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c0" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c1" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c2" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c3" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w0" to=":J10_c3" fromLane="0" toLane="0" tl="J10" linkIndex="15" dir="s" state="M"/>
    <connection from=":J10_w0" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J10" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w1" to=":J10_c0" fromLane="0" toLane="0" tl="J10" linkIndex="12" dir="s" state="M"/>
    <connection from=":J10_w1" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S1_J10" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w2" to=":J10_c1" fromLane="0" toLane="0" tl="J10" linkIndex="13" dir="s" state="M"/>
    <connection from=":J10_w2" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J10" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w3" to=":J10_c2" fromLane="0" toLane="0" tl="J10" linkIndex="14" dir="s" state="M"/>
    <connection from=":J10_w3" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J10" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c0" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c1" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c2" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c3" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w0" to=":J11_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w0" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J11" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w1" to=":J11_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w1" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J11" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w2" to=":J11_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w2" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J11" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w3" to=":J11_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w3" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J11" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c0" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c1" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c2" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c3" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w0" to=":J12_c3" fromLane="0" toLane="0" tl="J12" linkIndex="15" dir="s" state="M"/>
    <connection from=":J12_w0" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N1_J12" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w1" to=":J12_c0" fromLane="0" toLane="0" tl="J12" linkIndex="12" dir="s" state="M"/>
    <connection from=":J12_w1" to="J12_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J12" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w2" to=":J12_c1" fromLane="0" toLane="0" tl="J12" linkIndex="13" dir="s" state="M"/>
    <connection from=":J12_w2" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J12" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w3" to=":J12_c2" fromLane="0" toLane="0" tl="J12" linkIndex="14" dir="s" state="M"/>
    <connection from=":J12_w3" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J12" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c0" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c1" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c2" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c3" to=":J20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w0" to=":J20_c3" fromLane="0" toLane="0" tl="J20" linkIndex="15" dir="s" state="M"/>
    <connection from=":J20_w0" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J20" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w1" to=":J20_c0" fromLane="0" toLane="0" tl="J20" linkIndex="12" dir="s" state="M"/>
    <connection from=":J20_w1" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_J20" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w2" to=":J20_c1" fromLane="0" toLane="0" tl="J20" linkIndex="13" dir="s" state="M"/>
    <connection from=":J20_w2" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2_J20" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w3" to=":J20_c2" fromLane="0" toLane="0" tl="J20" linkIndex="14" dir="s" state="M"/>
    <connection from=":J20_w3" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J20" to=":J20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c0" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c1" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c2" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c3" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w0" to=":J21_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J21_w0" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J21" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w1" to=":J21_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J21_w1" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J21" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w2" to=":J21_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J21_w2" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J21" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w3" to=":J21_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J21_w3" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J21" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c0" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c1" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c2" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c3" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w0" to=":J22_c3" fromLane="0" toLane="0" tl="J22" linkIndex="15" dir="s" state="M"/>
    <connection from=":J22_w0" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2_J22" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w1" to=":J22_c0" fromLane="0" toLane="0" tl="J22" linkIndex="12" dir="s" state="M"/>
    <connection from=":J22_w1" to="J22_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J22" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w2" to=":J22_c1" fromLane="0" toLane="0" tl="J22" linkIndex="13" dir="s" state="M"/>
    <connection from=":J22_w2" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J22" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w3" to=":J22_c2" fromLane="0" toLane="0" tl="J22" linkIndex="14" dir="s" state="M"/>
    <connection from=":J22_w3" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J22" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c0" to=":J30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c1" to=":J30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c2" to=":J30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c3" to=":J30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w0" to=":J30_c3" fromLane="0" toLane="0" tl="J30" linkIndex="15" dir="s" state="M"/>
    <connection from=":J30_w0" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J30" to=":J30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w1" to=":J30_c0" fromLane="0" toLane="0" tl="J30" linkIndex="12" dir="s" state="M"/>
    <connection from=":J30_w1" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0_J30" to=":J30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w2" to=":J30_c1" fromLane="0" toLane="0" tl="J30" linkIndex="13" dir="s" state="M"/>
    <connection from=":J30_w2" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S3_J30" to=":J30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w3" to=":J30_c2" fromLane="0" toLane="0" tl="J30" linkIndex="14" dir="s" state="M"/>
    <connection from=":J30_w3" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J30" to=":J30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c0" to=":J31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c1" to=":J31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c2" to=":J31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c3" to=":J31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w0" to=":J31_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w0" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1_J31" to=":J31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w1" to=":J31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w1" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_J31" to=":J31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w2" to=":J31_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w2" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J31" to=":J31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w3" to=":J31_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w3" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J31" to=":J31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c0" to=":J32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c1" to=":J32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c2" to=":J32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c3" to=":J32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w0" to=":J32_c3" fromLane="0" toLane="0" tl="J32" linkIndex="15" dir="s" state="M"/>
    <connection from=":J32_w0" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N3_J32" to=":J32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w1" to=":J32_c0" fromLane="0" toLane="0" tl="J32" linkIndex="12" dir="s" state="M"/>
    <connection from=":J32_w1" to="J32_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2_J32" to=":J32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w2" to=":J32_c1" fromLane="0" toLane="0" tl="J32" linkIndex="13" dir="s" state="M"/>
    <connection from=":J32_w2" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J32" to=":J32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w3" to=":J32_c2" fromLane="0" toLane="0" tl="J32" linkIndex="14" dir="s" state="M"/>
    <connection from=":J32_w3" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J32" to=":J32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N0_w0" to="N0_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_N0" to=":N0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N1_w0" to="N1_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_N1" to=":N1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N2_w0" to="N2_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_N2" to=":N2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N3_w0" to="N3_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_N3" to=":N3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S0_w0" to="S0_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_S0" to=":S0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S1_w0" to="S1_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_S1" to=":S1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_w0" to="S2_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_S2" to=":S2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S3_w0" to="S3_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_S3" to=":S3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W0_w0" to="W0_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_W0" to=":W0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W1_w0" to="W1_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_W1" to=":W1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W2_w0" to="W2_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_W2" to=":W2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
