<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=2346f3f51875d6449fde5f1091a3465bbb7cf9e7520376fe6a5c45f3eb651f3d netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5 sidewalks.guess crossings.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="116.80,106.70,684.17,855.16" origBoundary="116.80,106.70,684.17,855.16" projParameter="!"/>

    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="684.17,229.90 684.17,231.90 684.17,221.50 684.17,223.50"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="669.82,390.36 669.82,392.36 669.82,381.96 669.82,383.96"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="659.17,574.61 659.17,576.61 659.17,559.81 659.17,561.81"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="671.80,702.35 671.80,704.35 671.80,693.95 671.80,695.95"/>
    </edge>
    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="7.18" length="6.03" shape="271.88,266.94 269.29,267.35 267.33,268.56 266.72,269.49"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.08" shape="271.88,266.94 256.80,266.99"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" disallow="pedestrian" speed="7.99" length="4.10" shape="271.88,266.94 268.01,266.41 267.84,266.31"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" disallow="pedestrian" speed="7.18" length="4.16" shape="266.72,269.49 266.01,270.56 265.33,273.35"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" disallow="pedestrian" speed="7.99" length="10.14" shape="267.84,266.31 265.24,264.77 263.58,262.02 263.03,258.15"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" disallow="pedestrian" speed="6.50" length="4.77" shape="266.23,258.15 266.58,260.61 267.64,262.36 267.85,262.49"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.24" shape="266.23,258.15 266.21,262.68 266.10,265.77 265.83,268.86 265.33,273.35"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" disallow="pedestrian" speed="8.14" length="4.03" shape="266.23,258.15 265.64,262.02 265.58,262.12"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="267.85,262.49 269.39,263.40 271.86,263.74"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" disallow="pedestrian" speed="8.14" length="10.71" shape="265.58,262.12 263.87,264.78 260.93,266.44 256.80,266.99"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" disallow="pedestrian" speed="6.68" length="5.24" shape="256.80,263.79 259.53,263.44 261.47,262.38 261.62,262.15"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.06" shape="256.80,263.79 271.86,263.74"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" disallow="pedestrian" speed="7.90" length="4.19" shape="256.80,263.79 260.94,264.39"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" disallow="pedestrian" speed="6.68" length="4.34" shape="261.62,262.15 262.64,260.62 263.03,258.15"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" disallow="pedestrian" speed="7.90" length="10.84" shape="260.94,264.39 263.74,266.18 265.21,269.17 265.33,273.35"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" disallow="pedestrian" speed="6.39" length="5.13" shape="262.15,272.99 262.07,270.36 261.15,268.49 260.80,268.26"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.88" shape="262.15,272.99 262.64,268.60 262.91,265.59 263.01,262.57 263.03,258.15"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" disallow="pedestrian" speed="8.57" length="4.38" shape="262.15,272.99 263.15,268.96 263.28,268.77"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="260.80,268.26 259.40,267.36 256.80,266.99"/>
    </edge>
    <edge id=":J00_19" function="internal">
        <lane id=":J00_19_0" index="0" disallow="pedestrian" speed="8.57" length="10.53" shape="263.28,268.77 265.10,266.08 268.00,264.34 271.86,263.74"/>
    </edge>
    <edge id=":J00_c0" function="crossing" crossingEdges="J00_J10 J10_J00">
        <lane id=":J00_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="269.84,262.15 269.89,268.55" outlineShape="271.84,262.14 271.89,268.54 271.89,268.64 271.89,268.54 270.53,268.69 269.38,269.11 268.45,269.80 267.90,270.53 267.89,268.57 267.84,262.17 268.17,260.05 268.28,260.38 268.83,261.16 269.61,261.71 270.62,262.04"/>
    </edge>
    <edge id=":J00_c1" function="crossing" crossingEdges="J00_S0 S0_J00">
        <lane id=":J00_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="261.43,260.15 267.83,260.15" outlineShape="261.43,258.15 267.83,258.15 267.94,259.38 268.28,260.38 268.83,261.16 269.61,261.71 269.94,261.81 267.83,262.15 261.43,262.15 259.32,261.76 260.27,261.18 260.92,260.40 261.30,259.39"/>
    </edge>
    <edge id=":J00_c2" function="crossing" crossingEdges="J00_W0 W0_J00">
        <lane id=":J00_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="258.80,268.59 258.80,262.19" outlineShape="256.80,268.59 256.80,262.19 258.21,262.08 259.37,261.74 260.27,261.18 260.80,260.54 260.80,262.19 260.80,268.59 260.40,270.68 260.36,270.46 259.86,269.64 259.10,269.06 258.08,268.71"/>
    </edge>
    <edge id=":J00_c3" function="crossing" crossingEdges="J00_J01 J01_J00">
        <lane id=":J00_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="267.14,271.55 260.79,270.82" outlineShape="266.92,273.53 260.56,272.80 260.46,272.79 260.56,272.80 260.59,271.52 260.36,270.46 259.86,269.64 259.10,269.06 258.90,268.99 261.01,268.83 267.37,269.56 268.58,269.70 268.45,269.80 267.72,270.77 267.21,272.02"/>
    </edge>
    <edge id=":J00_w0" function="walkingarea">
        <lane id=":J00_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.15" width="4.00" shape="266.92,273.53 268.90,273.76 271.90,270.54 271.89,268.54 270.53,268.69 269.38,269.11 268.45,269.80 267.72,270.77 267.21,272.02"/>
    </edge>
    <edge id=":J00_w1" function="walkingarea">
        <lane id=":J00_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="271.84,262.14 271.83,260.14 269.83,258.15 267.83,258.15 267.94,259.38 268.28,260.38 268.83,261.16 269.61,261.71 270.62,262.04"/>
    </edge>
    <edge id=":J00_w2" function="walkingarea">
        <lane id=":J00_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="261.43,258.15 259.43,258.15 256.80,260.19 256.80,262.19 258.21,262.08 259.37,261.74 260.27,261.18 260.92,260.40 261.30,259.39"/>
    </edge>
    <edge id=":J00_w3" function="walkingarea">
        <lane id=":J00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="256.80,268.59 256.80,270.59 258.57,272.58 260.56,272.80 260.59,271.52 260.36,270.46 259.86,269.64 259.10,269.06 258.08,268.71"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="7.97" length="7.53" shape="259.29,388.16 256.09,388.92 253.71,390.39 252.87,391.56"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.48" shape="259.29,388.16 254.43,388.71 251.09,389.00 247.74,389.12 242.85,389.14"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" disallow="pedestrian" speed="7.83" length="4.52" shape="259.29,388.16 254.78,388.03"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" disallow="pedestrian" speed="7.97" length="4.20" shape="252.87,391.56 252.15,392.56 251.41,395.43"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" disallow="pedestrian" speed="7.83" length="11.40" shape="254.78,388.03 251.72,386.44 250.13,383.38 250.00,378.87"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="6.30" length="5.56" shape="253.18,379.23 253.26,382.03 254.25,383.91 254.81,384.21"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.29" shape="253.18,379.23 251.41,395.43"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="8.82" length="4.60" shape="253.18,379.23 252.11,383.57 252.04,383.68"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" disallow="pedestrian" speed="6.30" length="4.28" shape="254.81,384.21 256.14,384.90 258.93,384.98"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" disallow="pedestrian" speed="8.82" length="11.34" shape="252.04,383.68 250.03,386.66 246.95,388.52 242.85,389.14"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="7.48" length="7.07" shape="242.85,385.94 245.68,385.50 247.81,384.17 248.74,382.75"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" disallow="pedestrian" speed="8.33" length="16.12" shape="242.85,385.94 247.64,385.92 250.91,385.80 254.17,385.52 258.93,384.98"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" disallow="pedestrian" speed="7.91" length="4.16" shape="242.85,385.94 246.97,386.53"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" disallow="pedestrian" speed="7.48" length="4.12" shape="248.74,382.75 249.25,381.96 250.00,378.87"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" disallow="pedestrian" speed="7.91" length="10.79" shape="246.97,386.53 249.76,388.31 251.24,391.28 251.41,395.43"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" disallow="pedestrian" speed="6.40" length="5.10" shape="248.23,395.10 248.12,392.49 247.19,390.63 246.85,390.41"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.33" shape="248.23,395.10 250.00,378.87"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" disallow="pedestrian" speed="9.25" length="4.29" shape="248.23,395.10 249.25,391.09 249.34,390.96"/>
    </edge>
    <edge id=":J01_18" function="internal">
        <lane id=":J01_18_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="246.85,390.41 245.44,389.51 242.85,389.14"/>
    </edge>
    <edge id=":J01_19" function="internal">
        <lane id=":J01_19_0" index="0" disallow="pedestrian" speed="9.25" length="11.81" shape="249.34,390.96 251.37,388.07 254.60,386.03 258.93,384.98"/>
    </edge>
    <edge id=":J01_c0" function="crossing" crossingEdges="J01_J11 J11_J01">
        <lane id=":J01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="256.76,383.62 257.49,389.98" outlineShape="258.75,383.39 259.47,389.75 259.48,389.85 259.47,389.75 257.64,390.10 256.12,390.70 255.60,391.06 255.50,390.20 254.77,383.84 254.97,381.76 255.51,382.65 256.31,383.18 257.39,383.42"/>
    </edge>
    <edge id=":J01_c1" function="crossing" crossingEdges="J01_J00 J00_J01">
        <lane id=":J01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="248.19,380.67 254.54,381.40" outlineShape="248.41,378.69 254.77,379.42 254.87,379.43 254.77,379.42 254.74,380.77 254.99,381.85 255.51,382.65 256.31,383.18 254.32,383.39 247.96,382.66 246.98,382.55 247.51,381.83 248.08,380.41"/>
    </edge>
    <edge id=":J01_c2" function="crossing" crossingEdges="J01_W1 W1_J01">
        <lane id=":J01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="244.85,390.74 244.85,384.34" outlineShape="242.85,390.74 242.85,384.34 244.37,384.18 245.65,383.71 246.70,382.93 246.85,382.72 246.85,384.34 246.85,390.74 246.46,392.83 246.41,392.60 245.91,391.79 245.15,391.21 244.13,390.86"/>
    </edge>
    <edge id=":J01_c3" function="crossing" crossingEdges="J01_J02 J02_J01">
        <lane id=":J01_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="253.21,393.61 246.84,392.95" outlineShape="253.00,395.60 246.64,394.94 246.65,393.65 246.41,392.60 245.91,391.79 245.15,391.21 244.93,391.13 247.05,390.96 253.41,391.62 254.72,391.75 253.96,392.65 253.33,394.00"/>
    </edge>
    <edge id=":J01_w0" function="walkingarea">
        <lane id=":J01_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.21" width="4.00" shape="253.00,395.60 254.99,395.80 259.70,391.74 259.47,389.75 257.64,390.10 256.12,390.70 254.89,391.55 253.96,392.65 253.33,394.00"/>
    </edge>
    <edge id=":J01_w1" function="walkingarea">
        <lane id=":J01_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="258.75,383.39 258.52,381.40 256.76,379.64 254.77,379.42 254.74,380.77 254.99,381.85 255.51,382.65 256.31,383.18 257.39,383.42"/>
    </edge>
    <edge id=":J01_w2" function="walkingarea">
        <lane id=":J01_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.72" width="4.00" shape="248.41,378.69 246.43,378.46 242.85,382.34 242.85,384.34 244.37,384.18 245.65,383.71 246.70,382.93 247.51,381.83 248.08,380.41"/>
    </edge>
    <edge id=":J01_w3" function="walkingarea">
        <lane id=":J01_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="242.85,390.74 242.85,392.74 244.65,394.73 246.64,394.94 246.65,393.65 246.41,392.60 245.91,391.79 245.15,391.21 244.13,390.86"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="7.40" length="7.05" shape="235.66,534.30 235.18,530.48 234.06,527.75 233.88,527.58"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.58" shape="235.66,534.30 235.46,527.80 235.43,522.51 235.66,517.22 236.23,510.75"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="8.47" length="6.08" shape="235.66,534.30 236.17,528.24"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" disallow="pedestrian" speed="7.40" length="4.64" shape="233.88,527.58 232.30,526.12 229.88,525.57"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" disallow="pedestrian" speed="8.47" length="15.07" shape="236.17,528.24 236.22,527.65 238.47,523.65 242.38,522.28 247.97,523.54"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="6.20" length="6.43" shape="245.58,529.48 242.54,528.72 240.41,529.25 239.80,530.16"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.99" shape="245.58,529.48 241.10,527.59 237.95,526.39 234.69,525.76 229.88,525.57"/>
        <lane id=":J02_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.99" shape="246.78,526.51 241.96,524.49 238.57,523.22 235.06,522.56 229.88,522.37"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" disallow="pedestrian" speed="10.68" length="5.90" shape="246.78,526.51 241.73,523.76 241.63,523.65"/>
    </edge>
    <edge id=":J02_16" function="internal">
        <lane id=":J02_16_0" index="0" disallow="pedestrian" speed="6.20" length="4.24" shape="239.80,530.16 239.18,531.08 238.85,534.19"/>
    </edge>
    <edge id=":J02_17" function="internal">
        <lane id=":J02_17_0" index="0" disallow="pedestrian" speed="10.68" length="14.63" shape="241.63,523.65 238.29,520.22 236.46,515.88 236.23,510.75"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" disallow="pedestrian" speed="9.04" length="10.47" shape="239.41,511.08 239.82,513.68 241.58,516.13 244.69,518.43 245.56,518.84"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" disallow="pedestrian" speed="13.89" length="23.14" shape="239.41,511.08 238.84,517.48 238.62,522.62 238.65,527.76 238.85,534.19"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" disallow="pedestrian" speed="8.90" length="5.23" shape="239.41,511.08 238.38,516.02 238.29,516.18"/>
    </edge>
    <edge id=":J02_18" function="internal">
        <lane id=":J02_18_0" index="0" disallow="pedestrian" speed="9.04" length="4.01" shape="245.56,518.84 249.17,520.58"/>
    </edge>
    <edge id=":J02_19" function="internal">
        <lane id=":J02_19_0" index="0" disallow="pedestrian" speed="8.90" length="11.18" shape="238.29,516.18 236.44,519.55 233.61,521.66 229.88,522.37"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" disallow="pedestrian" speed="6.80" length="4.75" shape="229.88,515.97 232.46,515.64 234.37,514.67"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" disallow="pedestrian" speed="13.89" length="19.44" shape="229.88,515.97 235.78,516.17 239.79,516.88 243.67,518.29 249.17,520.58"/>
        <lane id=":J02_11_1" index="1" disallow="pedestrian" speed="13.89" length="19.44" shape="229.88,519.17 235.42,519.36 239.18,520.05 242.81,521.39 247.97,523.54"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" disallow="pedestrian" speed="9.39" length="3.45" shape="229.88,519.17 233.23,520.01"/>
    </edge>
    <edge id=":J02_20" function="internal">
        <lane id=":J02_20_0" index="0" disallow="pedestrian" speed="6.80" length="4.42" shape="234.37,514.67 235.63,513.03 236.23,510.75"/>
    </edge>
    <edge id=":J02_21" function="internal">
        <lane id=":J02_21_0" index="0" disallow="pedestrian" speed="9.39" length="15.96" shape="233.23,520.01 233.62,520.11 236.36,522.93 238.10,527.62 238.85,534.19"/>
    </edge>
    <edge id=":J02_c0" function="crossing" crossingEdges="J02_J03 J03_J02">
        <lane id=":J02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="240.39,532.14 233.99,532.36" outlineShape="240.45,534.14 234.06,534.36 233.87,532.16 233.49,530.37 233.92,530.36 240.32,530.14 242.39,530.48 241.50,530.81 240.88,531.53 240.53,532.64"/>
    </edge>
    <edge id=":J02_c1" function="crossing" crossingEdges="J02_J12 J12_J02">
        <lane id=":J02_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="247.91,518.34 243.13,530.22" outlineShape="249.77,519.09 244.95,531.06 243.55,530.53 242.39,530.48 241.50,530.81 240.88,531.53 241.28,529.47 246.06,517.60 246.14,517.38 246.97,517.85"/>
    </edge>
    <edge id=":J02_c2" function="crossing" crossingEdges="J02_J01 J01_J02">
        <lane id=":J02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.43,512.58 240.80,513.24" outlineShape="234.64,510.59 241.00,511.25 241.13,512.62 241.79,513.96 242.98,515.28 243.28,515.50 231.25,514.26 232.35,513.95 233.25,513.42 233.94,512.69 234.40,511.74"/>
    </edge>
    <edge id=":J02_c3" function="crossing" crossingEdges="J02_W2 W2_J02">
        <lane id=":J02_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="231.88,527.17 231.88,514.37" outlineShape="229.88,527.17 229.88,514.37 231.23,514.26 232.35,513.95 233.25,513.42 233.88,512.75 233.88,514.37 233.88,527.17 233.12,529.49 232.89,528.97 232.09,527.97 231.09,527.37"/>
    </edge>
    <edge id=":J02_w0" function="walkingarea">
        <lane id=":J02_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.04" width="4.00" shape="229.88,527.17 229.88,529.17 232.06,534.42 234.06,534.36 233.87,532.16 233.49,530.36 232.89,528.97 232.09,527.97 231.09,527.37"/>
    </edge>
    <edge id=":J02_w1" function="walkingarea">
        <lane id=":J02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="240.45,534.14 242.45,534.07 244.24,532.82 244.99,530.96 243.55,530.53 242.39,530.48 241.50,530.81 240.88,531.53 240.53,532.64"/>
    </edge>
    <edge id=":J02_w2" function="walkingarea">
        <lane id=":J02_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.26" width="4.00" shape="249.77,519.09 250.51,517.24 242.99,511.45 241.00,511.25 241.13,512.62 241.79,513.96 242.98,515.28 244.71,516.57 246.97,517.85"/>
    </edge>
    <edge id=":J02_w3" function="walkingarea">
        <lane id=":J02_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.54" width="4.00" shape="234.64,510.59 232.65,510.38 229.88,512.37 229.88,514.37 231.23,514.26 232.35,513.95 233.25,513.42 233.94,512.69 234.40,511.74"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" disallow="pedestrian" speed="6.69" length="9.60" shape="241.95,728.40 241.59,725.72 240.51,723.81 238.70,722.66 236.17,722.28"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.04" shape="241.95,728.40 241.70,713.36"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" disallow="pedestrian" speed="7.92" length="14.88" shape="241.95,728.40 242.54,724.31 244.31,721.52 247.26,720.02 251.39,719.82"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" disallow="pedestrian" speed="6.41" length="9.36" shape="251.08,723.01 248.49,723.13 246.63,724.07 245.52,725.83 245.15,728.40"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.94" shape="251.08,723.01 246.67,722.59 243.64,722.38 240.61,722.29 236.17,722.28"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" disallow="pedestrian" speed="8.61" length="14.95" shape="251.08,723.01 247.09,722.08 244.20,720.16 242.40,717.25 241.70,713.36"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" disallow="pedestrian" speed="7.22" length="10.25" shape="244.90,713.25 245.38,715.90 246.62,717.88 248.62,719.19 251.39,719.82"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.15" shape="244.90,713.25 245.15,728.40"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" disallow="pedestrian" speed="7.97" length="14.43" shape="244.90,713.25 244.47,717.20 242.87,720.02 240.10,721.72 236.17,722.28"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" disallow="pedestrian" speed="6.47" length="9.14" shape="236.17,719.08 238.66,718.72 240.42,717.65 241.43,715.86 241.70,713.36"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.24" shape="236.17,719.08 240.70,719.09 243.79,719.18 246.88,719.40 251.39,719.82"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" disallow="pedestrian" speed="8.15" length="14.76" shape="236.17,719.08 240.10,719.66 242.91,721.41 244.59,724.32 245.15,728.40"/>
    </edge>
    <edge id=":J03_c0" function="crossing" crossingEdges="J03_N0 N0_J03">
        <lane id=":J03_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="246.75,726.40 240.35,726.40" outlineShape="246.85,728.40 240.25,728.40 240.23,727.02 239.89,725.89 239.31,725.01 238.52,724.40 240.35,724.40 246.75,724.40 248.84,724.79 248.61,724.84 247.80,725.35 247.21,726.11 246.87,727.13"/>
    </edge>
    <edge id=":J03_c1" function="crossing" crossingEdges="J03_J13 J13_J03">
        <lane id=":J03_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="249.55,718.04 248.94,724.41" outlineShape="251.54,718.23 250.93,724.60 249.65,724.59 248.61,724.84 247.80,725.35 247.21,726.11 247.14,726.34 246.95,724.22 247.56,717.85 247.68,716.53 247.84,716.74 248.81,717.46 250.04,717.96"/>
    </edge>
    <edge id=":J03_c2" function="crossing" crossingEdges="J03_J02 J02_J03">
        <lane id=":J03_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="240.17,715.41 246.57,715.20" outlineShape="240.10,713.41 246.50,713.20 246.68,714.61 247.13,715.79 247.84,716.74 248.37,717.14 246.63,717.20 240.24,717.41 238.12,717.13 238.42,717.03 239.19,716.46 239.73,715.67 240.03,714.66"/>
    </edge>
    <edge id=":J03_c3" function="crossing" crossingEdges="J03_W3 W3_J03">
        <lane id=":J03_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="238.17,723.88 238.17,717.48" outlineShape="236.17,723.88 236.17,717.48 237.41,717.37 238.42,717.03 239.19,716.46 239.73,715.67 239.82,715.37 240.17,717.48 240.17,723.88 239.91,725.96 239.31,725.01 238.49,724.38 237.45,724.01"/>
    </edge>
    <edge id=":J03_w0" function="walkingarea">
        <lane id=":J03_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="236.17,723.88 236.17,725.88 238.35,728.40 240.35,728.40 240.23,727.02 239.89,725.89 239.31,725.01 238.49,724.38 237.45,724.01"/>
    </edge>
    <edge id=":J03_w1" function="walkingarea">
        <lane id=":J03_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="246.75,728.40 248.75,728.40 250.74,726.59 250.93,724.60 249.65,724.59 248.61,724.84 247.80,725.35 247.21,726.11 246.87,727.13"/>
    </edge>
    <edge id=":J03_w2" function="walkingarea">
        <lane id=":J03_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.19" width="4.00" shape="251.54,718.23 251.73,716.24 248.50,713.13 246.50,713.20 246.68,714.61 247.13,715.79 247.84,716.74 248.81,717.46 250.04,717.96"/>
    </edge>
    <edge id=":J03_w3" function="walkingarea">
        <lane id=":J03_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="240.10,713.41 238.10,713.48 236.17,715.48 236.17,717.48 237.41,717.37 238.42,717.03 239.19,716.46 239.73,715.67 240.03,714.66"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="6.67" length="4.83" shape="360.57,271.65 360.05,269.31 358.86,267.65 358.52,267.47"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.24" shape="360.57,271.65 360.06,256.42"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" disallow="pedestrian" speed="8.55" length="4.10" shape="360.57,271.65 360.90,267.92 361.07,267.61"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" disallow="pedestrian" speed="6.67" length="4.23" shape="358.52,267.47 357.01,266.66 354.51,266.34"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" disallow="pedestrian" speed="8.55" length="10.86" shape="361.07,267.61 362.50,265.00 365.36,262.89 369.49,261.59"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="7.16" length="5.83" shape="370.08,264.74 367.17,265.63 365.14,267.04 364.98,267.31"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="8.33" length="15.69" shape="370.08,264.74 365.50,265.59 362.34,266.06 359.16,266.27 354.51,266.34"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="7.86" length="4.39" shape="370.08,264.74 365.70,264.92"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" disallow="pedestrian" speed="7.16" length="4.38" shape="364.98,267.31 364.01,268.97 363.77,271.41"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" disallow="pedestrian" speed="7.86" length="11.19" shape="365.70,264.92 362.56,263.60 360.69,260.77 360.06,256.42"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" disallow="pedestrian" speed="6.33" length="5.40" shape="363.26,256.42 363.65,259.12 364.82,260.89 365.33,261.10"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" shape="363.26,256.42 363.77,271.41"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" disallow="pedestrian" speed="8.24" length="4.35" shape="363.26,256.42 362.71,260.74"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="365.33,261.10 366.76,261.71 369.49,261.59"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" disallow="pedestrian" speed="8.24" length="10.69" shape="362.71,260.74 361.07,263.83 358.34,265.70 354.51,266.34"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" disallow="pedestrian" speed="6.80" length="5.77" shape="354.49,263.14 356.92,262.71 358.67,261.44 359.17,260.42"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.12" shape="354.49,263.14 358.97,263.07 362.04,262.87 365.08,262.41 369.49,261.59"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" disallow="pedestrian" speed="8.14" length="4.06" shape="354.49,263.14 358.31,263.64 358.49,263.73"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" disallow="pedestrian" speed="6.80" length="4.15" shape="359.17,260.42 359.71,259.35 360.06,256.42"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" disallow="pedestrian" speed="8.14" length="9.92" shape="358.49,263.73 361.14,265.18 362.95,267.77 363.77,271.41"/>
    </edge>
    <edge id=":J10_c0" function="crossing" crossingEdges="J10_J11 J11_J10">
        <lane id=":J10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="365.21,269.30 358.83,269.78" outlineShape="365.36,271.29 358.98,271.77 358.78,270.59 358.36,269.63 357.72,268.88 356.87,268.35 355.80,268.04 355.52,268.02 367.94,267.09 367.46,267.31 366.47,268.05 365.79,268.97 365.42,270.05"/>
    </edge>
    <edge id=":J10_c1" function="crossing" crossingEdges="J10_J20 J20_J10">
        <lane id=":J10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="367.23,260.39 368.41,266.68" outlineShape="369.19,260.02 370.37,266.31 368.76,266.73 367.46,267.31 366.61,267.95 366.44,267.05 365.26,260.76 365.30,258.65 365.34,258.78 365.94,259.53 366.79,259.98 367.87,260.15"/>
    </edge>
    <edge id=":J10_c2" function="crossing" crossingEdges="J10_S1 S1_J10">
        <lane id=":J10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="358.46,258.42 364.86,258.42" outlineShape="358.46,256.42 364.86,256.42 364.98,257.75 365.34,258.78 365.94,259.53 366.79,259.98 366.92,260.00 364.86,260.42 358.46,260.42 357.27,260.42 357.46,260.25 358.02,259.25 358.35,257.98"/>
    </edge>
    <edge id=":J10_c3" function="crossing" crossingEdges="J10_J00 J00_J10">
        <lane id=":J10_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="356.52,267.93 356.47,261.53" outlineShape="354.52,267.94 354.47,261.54 354.47,261.44 354.47,261.54 355.69,261.39 356.69,260.96 357.46,260.25 358.01,259.26 358.47,261.51 358.52,267.91 358.49,269.93 358.36,269.63 357.72,268.88 356.87,268.35 355.80,268.04"/>
    </edge>
    <edge id=":J10_w0" function="walkingarea">
        <lane id=":J10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.42" width="4.00" shape="354.52,267.94 354.54,269.94 356.98,271.92 358.98,271.77 358.78,270.59 358.36,269.63 357.72,268.88 356.87,268.35 355.80,268.04"/>
    </edge>
    <edge id=":J10_w1" function="walkingarea">
        <lane id=":J10_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.17" width="4.00" shape="365.36,271.29 367.36,271.15 370.74,268.28 370.37,266.31 368.76,266.73 367.46,267.31 366.47,268.05 365.79,268.97 365.42,270.05"/>
    </edge>
    <edge id=":J10_w2" function="walkingarea">
        <lane id=":J10_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="369.19,260.02 368.83,258.06 366.86,256.42 364.86,256.42 364.98,257.75 365.34,258.78 365.94,259.53 366.79,259.98 367.87,260.15"/>
    </edge>
    <edge id=":J10_w3" function="walkingarea">
        <lane id=":J10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="358.46,256.42 356.46,256.42 354.46,259.54 354.47,261.54 355.69,261.39 356.69,260.96 357.46,260.25 358.02,259.25 358.35,257.98"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="6.68" length="5.57" shape="377.01,376.05 374.50,376.28 372.67,377.36 372.19,378.16"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.13" shape="377.01,376.05 372.53,375.76 369.45,375.71 366.38,375.93 361.92,376.43"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="8.50" length="4.15" shape="377.01,376.05 373.17,375.25 372.97,375.13"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" disallow="pedestrian" speed="6.68" length="4.18" shape="372.19,378.16 371.51,379.30 371.02,382.11"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" disallow="pedestrian" speed="8.50" length="10.18" shape="372.97,375.13 370.33,373.49 368.51,370.75 367.69,367.06"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="7.10" length="9.70" shape="370.88,366.82 371.44,369.30 372.68,371.13 374.62,372.32 377.24,372.86"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.30" shape="370.88,366.82 371.20,371.35 371.30,374.46 371.23,377.57 371.02,382.11"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" disallow="pedestrian" speed="8.29" length="14.84" shape="370.88,366.82 370.56,370.61 368.96,373.48 366.08,375.42 361.92,376.43"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="6.85" length="5.44" shape="361.56,373.25 364.40,372.58 366.36,371.33 366.46,371.16"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.73" shape="361.56,373.25 366.20,372.73 369.39,372.51 372.59,372.56 377.24,372.86"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" disallow="pedestrian" speed="7.87" length="4.32" shape="361.56,373.25 365.88,373.38"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" disallow="pedestrian" speed="6.85" length="4.39" shape="366.46,371.16 367.46,369.49 367.69,367.06"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" disallow="pedestrian" speed="7.87" length="11.07" shape="365.88,373.38 368.89,374.90 370.61,377.81 371.02,382.11"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" disallow="pedestrian" speed="6.35" length="9.60" shape="367.82,381.95 367.56,379.27 366.50,377.46 364.62,376.51 361.92,376.43"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" disallow="pedestrian" speed="11.11" length="14.91" shape="367.82,381.95 368.03,377.53 368.10,374.50 368.00,371.47 367.69,367.06"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" disallow="pedestrian" speed="8.14" length="15.01" shape="367.82,381.95 368.59,377.73 370.41,374.81 373.30,373.18 377.24,372.86"/>
    </edge>
    <edge id=":J11_c0" function="crossing" crossingEdges="J11_J21 J21_J11">
        <lane id=":J11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="375.36,371.12 374.89,377.50" outlineShape="377.36,371.27 376.89,377.65 375.65,377.69 374.62,378.02 373.80,378.63 373.19,379.53 372.90,377.36 373.37,370.97 373.48,369.48 373.86,369.96 374.79,370.61 375.95,371.05"/>
    </edge>
    <edge id=":J11_c1" function="crossing" crossingEdges="J11_J10 J10_J11">
        <lane id=":J11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="366.25,369.17 372.63,368.70" outlineShape="366.10,367.18 372.48,366.70 372.70,368.00 373.16,369.09 373.86,369.96 374.70,370.55 362.41,371.46 362.90,371.38 364.13,370.91 365.06,370.26 365.70,369.41 366.05,368.39"/>
    </edge>
    <edge id=":J11_c2" function="crossing" crossingEdges="J11_J01 J01_J11">
        <lane id=":J11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="364.09,377.79 363.37,371.44" outlineShape="362.11,378.02 361.38,371.66 361.37,371.56 361.38,371.66 362.90,371.38 364.13,370.91 365.06,370.26 365.22,370.05 365.35,371.21 366.08,377.57 365.90,379.67 365.86,379.51 365.30,378.74 364.49,378.23 363.42,377.99"/>
    </edge>
    <edge id=":J11_c3" function="crossing" crossingEdges="J11_J12 J12_J11">
        <lane id=":J11_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="372.71,380.19 366.32,379.88" outlineShape="372.71,382.19 366.22,381.88 366.17,380.56 365.86,379.51 365.30,378.74 364.49,378.23 364.33,378.19 366.41,377.88 372.81,378.19 374.30,378.26 373.80,378.63 373.19,379.53 372.80,380.72"/>
    </edge>
    <edge id=":J11_w0" function="walkingarea">
        <lane id=":J11_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="372.61,382.18 374.61,382.28 376.74,379.64 376.89,377.65 375.65,377.69 374.62,378.02 373.80,378.63 373.19,379.53 372.80,380.72"/>
    </edge>
    <edge id=":J11_w1" function="walkingarea">
        <lane id=":J11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.90" width="4.00" shape="377.36,371.27 377.50,369.27 374.47,366.55 372.48,366.70 372.70,368.00 373.16,369.09 373.86,369.96 374.79,370.61 375.95,371.05"/>
    </edge>
    <edge id=":J11_w2" function="walkingarea">
        <lane id=":J11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="366.10,367.18 364.10,367.33 361.15,369.68 361.38,371.66 362.90,371.38 364.13,370.91 365.06,370.26 365.70,369.41 366.05,368.39"/>
    </edge>
    <edge id=":J11_w3" function="walkingarea">
        <lane id=":J11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="362.11,378.02 362.33,380.01 364.22,381.78 366.22,381.88 366.17,380.56 365.86,379.51 365.30,378.74 364.49,378.23 363.42,377.99"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="11.67" length="17.20" shape="361.14,582.16 359.84,578.94 357.36,576.02 353.69,573.39 348.85,571.05"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="11.11" length="24.59" shape="361.14,582.16 359.92,575.62 359.28,570.02 359.11,564.38 359.32,557.73"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="8.53" length="18.68" shape="361.14,582.16 360.60,576.36 361.77,572.19 364.66,569.66 369.25,568.78"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="6.32" length="5.43" shape="369.34,575.18 366.63,575.60 364.88,576.80 364.67,577.33"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="20.51" shape="369.34,575.18 363.09,575.14 358.81,574.63 354.67,573.36 348.85,571.05"/>
        <lane id=":J12_4_1" index="1" disallow="pedestrian" speed="13.89" length="20.51" shape="369.30,571.98 363.43,571.94 359.40,571.45 355.51,570.25 350.04,568.08"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="9.19" length="4.16" shape="369.30,571.98 365.21,571.23"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="6.32" length="4.29" shape="364.67,577.33 364.10,578.76 364.27,581.50"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="9.19" length="15.81" shape="365.21,571.23 364.67,571.14 361.47,568.48 359.69,564.01 359.32,557.73"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="7.19" length="11.79" shape="362.52,557.88 362.80,561.28 364.01,563.70 366.14,565.13 369.21,565.58"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="11.11" length="23.77" shape="362.52,557.88 362.30,564.41 362.44,569.77 363.06,575.09 364.27,581.50"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="8.48" length="20.16" shape="362.52,557.88 361.47,564.12 359.04,567.90 355.23,569.22 350.04,568.08"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="6.23" length="6.02" shape="352.43,562.14 355.32,562.86 357.43,562.36 357.97,561.67"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="13.89" length="17.97" shape="352.43,562.14 357.20,564.05 360.59,565.10 364.10,565.54 369.21,565.58"/>
        <lane id=":J12_11_1" index="1" disallow="pedestrian" speed="13.89" length="17.97" shape="351.24,565.11 356.36,567.15 360.00,568.28 363.76,568.74 369.25,568.78"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="12.50" length="5.41" shape="351.24,565.11 355.98,567.72"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" disallow="pedestrian" speed="6.23" length="4.27" shape="357.97,561.67 358.77,560.65 359.32,557.73"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" disallow="pedestrian" speed="12.50" length="16.43" shape="355.98,567.72 359.73,571.32 362.49,575.91 364.27,581.50"/>
    </edge>
    <edge id=":J12_c0" function="crossing" crossingEdges="J12_J13 J13_J12">
        <lane id=":J12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="365.43,579.21 359.16,580.54" outlineShape="365.84,581.17 359.58,582.50 359.48,582.52 358.92,580.58 357.78,578.79 358.75,578.58 365.01,577.26 367.11,577.25 366.99,577.29 366.26,577.90 365.82,578.75 365.68,579.84"/>
    </edge>
    <edge id=":J12_c1" function="crossing" crossingEdges="J12_J22 J22_J12">
        <lane id=":J12_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="367.19,564.00 367.36,576.80" outlineShape="369.19,563.98 369.36,576.78 369.36,576.88 369.36,576.78 368.03,576.91 366.99,577.29 366.26,577.90 365.82,578.75 365.81,578.88 365.36,576.83 365.19,564.03 365.17,562.39 365.24,562.51 366.24,563.34 367.56,563.83"/>
    </edge>
    <edge id=":J12_c2" function="crossing" crossingEdges="J12_J11 J11_J12">
        <lane id=":J12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="357.63,559.65 364.02,559.96" outlineShape="357.73,557.65 364.12,557.96 364.18,559.82 364.55,561.33 364.95,562.00 363.93,561.96 357.53,561.65 355.54,561.12 356.44,560.81 357.10,560.12 357.53,559.07"/>
    </edge>
    <edge id=":J12_c3" function="crossing" crossingEdges="J12_J02 J02_J12">
        <lane id=":J12_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="350.11,573.28 354.89,561.41" outlineShape="348.25,572.53 353.07,560.57 353.11,560.47 353.03,560.66 354.40,561.08 355.54,561.12 356.44,560.81 357.10,560.12 356.74,562.15 351.96,574.03 351.88,574.23 351.36,573.94"/>
    </edge>
    <edge id=":J12_w0" function="walkingarea">
        <lane id=":J12_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.37" width="4.00" shape="348.25,572.53 347.50,574.39 357.62,582.91 359.58,582.50 358.92,580.58 357.76,578.76 356.12,577.05 353.99,575.44 351.36,573.94"/>
    </edge>
    <edge id=":J12_w1" function="walkingarea">
        <lane id=":J12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="365.84,581.17 367.80,580.76 369.38,578.78 369.36,576.78 368.03,576.91 366.99,577.29 366.26,577.90 365.82,578.75 365.68,579.84"/>
    </edge>
    <edge id=":J12_w2" function="walkingarea">
        <lane id=":J12_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.72" width="4.00" shape="369.19,563.98 369.17,561.98 366.12,558.06 364.12,557.96 364.18,559.82 364.55,561.33 365.24,562.51 366.24,563.34 367.56,563.83"/>
    </edge>
    <edge id=":J12_w3" function="walkingarea">
        <lane id=":J12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="357.73,557.65 355.73,557.55 353.78,558.81 353.03,560.66 354.40,561.08 355.54,561.12 356.44,560.81 357.10,560.12 357.53,559.07"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" disallow="pedestrian" speed="7.28" length="10.73" shape="393.53,741.89 393.06,739.53 391.63,737.75 389.26,736.54 385.94,735.89"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.44" shape="393.53,741.89 393.47,737.31 393.21,734.19 392.65,731.09 391.69,726.61"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" disallow="pedestrian" speed="8.73" length="14.16" shape="393.53,741.89 394.05,738.27 395.62,735.41 398.23,733.31 401.88,731.97"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" disallow="pedestrian" speed="7.36" length="9.80" shape="402.60,735.09 400.03,736.02 398.20,737.46 397.10,739.42 396.73,741.89"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" disallow="pedestrian" speed="8.33" length="16.81" shape="402.60,735.09 397.73,736.11 394.33,736.49 390.90,736.36 385.94,735.89"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" disallow="pedestrian" speed="8.36" length="15.78" shape="402.60,735.09 398.65,735.31 395.52,733.97 393.20,731.07 391.69,726.61"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" disallow="pedestrian" speed="6.94" length="10.56" shape="394.82,725.95 395.84,729.06 397.35,731.10 399.37,732.07 401.88,731.97"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" disallow="pedestrian" speed="11.11" length="16.11" shape="394.82,725.95 395.82,730.62 396.40,733.85 396.66,737.11 396.73,741.89"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" disallow="pedestrian" speed="7.80" length="16.56" shape="394.82,725.95 395.14,730.70 393.76,733.94 390.70,735.67 385.94,735.89"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" disallow="pedestrian" speed="6.25" length="10.15" shape="386.24,732.70 389.16,732.57 391.04,731.51 391.88,729.52 391.69,726.61"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" disallow="pedestrian" speed="8.33" length="15.78" shape="386.24,732.70 390.90,733.15 394.12,733.27 397.31,732.93 401.88,731.97"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" disallow="pedestrian" speed="8.65" length="15.52" shape="386.24,732.70 390.83,733.65 394.11,735.50 396.07,738.24 396.73,741.89"/>
    </edge>
    <edge id=":J13_c0" function="crossing" crossingEdges="J13_N1 N1_J13">
        <lane id=":J13_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="398.33,739.89 391.93,739.89" outlineShape="398.33,741.89 391.93,741.89 391.76,740.70 391.25,739.70 390.39,738.88 389.20,738.23 388.06,737.89 400.17,737.89 399.49,738.49 398.84,739.45 398.46,740.58"/>
    </edge>
    <edge id=":J13_c1" function="crossing" crossingEdges="J13_J23 J23_J13">
        <lane id=":J13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="399.57,730.86 401.00,737.09" outlineShape="401.52,730.41 402.95,736.65 401.54,737.09 400.38,737.70 399.49,738.49 399.33,738.72 399.06,737.54 397.62,731.30 397.70,728.94 398.27,729.66 399.20,730.28 400.28,730.53"/>
    </edge>
    <edge id=":J13_c2" function="crossing" crossingEdges="J13_J12 J12_J13">
        <lane id=":J13_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="390.53,728.90 396.80,727.57" outlineShape="390.12,726.94 396.38,725.62 396.86,727.33 397.49,728.68 398.03,729.36 397.21,729.53 390.95,730.85 388.89,730.85 389.68,730.29 390.14,729.46 390.29,728.34"/>
    </edge>
    <edge id=":J13_c3" function="crossing" crossingEdges="J13_J03 J03_J13">
        <lane id=":J13_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="387.78,737.67 388.39,731.30" outlineShape="385.78,737.58 386.40,731.11 387.81,731.12 388.90,730.85 389.68,730.29 390.14,729.46 390.38,731.49 389.77,737.86 385.77,737.68 385.60,739.47 389.93,741.89 391.93,741.89 391.76,740.70 391.25,739.70 390.39,738.88 389.71,738.51"/>
    </edge>
    <edge id=":J13_w0" function="walkingarea">
        <lane id=":J13_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.51" width="4.00" shape="385.79,737.48 385.60,739.47 389.93,741.89 391.93,741.89 391.76,740.70 391.25,739.70 390.39,738.88 389.20,738.23 387.66,737.77"/>
    </edge>
    <edge id=":J13_w1" function="walkingarea">
        <lane id=":J13_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.09" width="4.00" shape="398.33,741.89 400.33,741.89 403.40,738.59 402.95,736.65 401.54,737.09 400.38,737.70 399.49,738.49 398.84,739.45 398.46,740.58"/>
    </edge>
    <edge id=":J13_w2" function="walkingarea">
        <lane id=":J13_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.19" width="4.00" shape="401.52,730.41 401.07,728.46 398.34,725.20 396.38,725.62 396.86,727.33 397.49,728.68 398.27,729.66 399.20,730.28 400.28,730.53"/>
    </edge>
    <edge id=":J13_w3" function="walkingarea">
        <lane id=":J13_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="390.12,726.94 388.16,727.35 386.59,729.12 386.40,731.11 387.81,731.12 388.90,730.85 389.68,730.29 390.14,729.46 390.29,728.34"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="7.62" length="11.91" shape="574.57,228.30 572.02,228.83 570.09,230.44 568.77,233.11 568.08,236.86"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="8.33" length="22.25" shape="574.57,228.30 568.28,228.39 563.46,228.72 558.67,229.40 552.48,230.52"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="8.67" length="16.85" shape="574.57,228.30 569.32,227.75 565.57,226.10 563.32,223.35 562.57,219.50"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="568.97,219.50 569.32,221.95 570.37,223.70 572.12,224.75 574.57,225.10"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="11.11" length="17.25" shape="568.97,219.50 568.94,224.66 568.82,228.19 568.55,231.72 568.08,236.86"/>
        <lane id=":J20_4_1" index="1" disallow="pedestrian" speed="11.11" length="17.25" shape="565.77,219.50 565.74,224.58 565.62,228.05 565.35,231.52 564.89,236.57"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="9.72" length="18.80" shape="565.77,219.50 564.94,223.39 562.45,226.52 558.30,228.90 552.48,230.52"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" disallow="pedestrian" speed="7.92" length="11.93" shape="551.89,227.38 555.16,226.36 557.50,224.71 558.90,222.42 559.37,219.50"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" disallow="pedestrian" speed="8.33" length="22.84" shape="551.89,227.38 558.18,226.24 563.17,225.55 568.19,225.20 574.57,225.10"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" disallow="pedestrian" speed="8.49" length="19.50" shape="551.89,227.38 557.98,226.96 562.17,228.36 564.48,231.56 564.89,236.57"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" disallow="pedestrian" speed="6.26" length="10.03" shape="558.52,236.00 558.37,233.14 557.31,231.27 555.35,230.40 552.48,230.52"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" disallow="pedestrian" speed="11.11" length="16.68" shape="558.52,236.00 558.96,231.11 559.22,227.76 559.34,224.41 559.37,219.50"/>
        <lane id=":J20_11_1" index="1" disallow="pedestrian" speed="11.11" length="16.68" shape="561.71,236.29 562.16,231.31 562.42,227.91 562.54,224.49 562.57,219.50"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" disallow="pedestrian" speed="9.51" length="19.08" shape="561.71,236.29 562.89,231.39 565.42,227.90 569.32,225.80 574.57,225.10"/>
    </edge>
    <edge id=":J20_c0" function="crossing" crossingEdges="J20_E0 E0_J20">
        <lane id=":J20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="572.57,223.50 572.57,229.90" outlineShape="574.57,223.40 574.57,230.00 573.25,230.10 572.13,230.69 571.22,231.68 570.57,232.92 570.57,219.50 570.68,220.72 571.01,221.72 571.57,222.50 572.35,223.06 573.35,223.39"/>
    </edge>
    <edge id=":J20_c1" function="crossing" crossingEdges="J20_S2 S2_J20">
        <lane id=":J20_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="557.77,221.50 570.57,221.50" outlineShape="557.77,219.50 570.57,219.50 574.57,223.50 574.57,221.50 572.57,219.50 570.57,219.50 574.57,223.50 556.34,223.50 557.08,222.49 557.60,221.10"/>
    </edge>
    <edge id=":J20_c2" function="crossing" crossingEdges="J20_J10 J10_J20">
        <lane id=":J20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="554.74,231.72 553.56,225.43" outlineShape="552.78,232.09 551.60,225.80 553.48,225.31 555.03,224.59 555.39,224.31 555.53,225.07 556.71,231.36 556.66,233.43 556.09,232.61 555.27,232.13 554.16,231.96"/>
    </edge>
    <edge id=":J20_c3" function="crossing" crossingEdges="J20_J21 J21_J20">
        <lane id=":J20_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="569.85,235.01 557.10,233.87" outlineShape="569.77,237.01 556.94,235.86 556.92,234.47 556.65,233.39 556.09,232.61 555.27,232.13 557.28,231.88 570.03,233.02 570.50,233.06 569.99,234.83"/>
    </edge>
    <edge id=":J20_w0" function="walkingarea">
        <lane id=":J20_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.21" width="4.00" shape="569.67,237.00 571.67,237.18 574.57,231.90 574.57,229.90 573.25,230.10 572.13,230.69 571.22,231.68 570.50,233.06 569.99,234.83"/>
    </edge>
    <edge id=":J20_w1" function="walkingarea">
        <lane id=":J20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="574.57,223.50 574.57,221.50 572.57,219.50 570.57,219.50 570.68,220.72 571.01,221.72 571.57,222.50 572.35,223.06 573.35,223.39"/>
    </edge>
    <edge id=":J20_w2" function="walkingarea">
        <lane id=":J20_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.28" width="4.00" shape="557.77,219.50 555.77,219.50 551.23,223.84 551.60,225.80 553.48,225.31 555.03,224.59 556.23,223.65 557.08,222.49 557.60,221.10"/>
    </edge>
    <edge id=":J20_w3" function="walkingarea">
        <lane id=":J20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="552.78,232.09 553.15,234.06 554.93,235.68 556.93,235.86 556.92,234.47 556.65,233.39 556.09,232.61 555.27,232.13 554.16,231.96"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="6.89" length="5.50" shape="560.72,388.76 557.99,389.12 556.00,390.20 555.72,390.59"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="8.33" length="21.33" shape="560.72,388.76 539.41,388.00"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="8.59" length="6.12" shape="560.72,388.76 555.24,388.15 554.69,387.89"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" disallow="pedestrian" speed="6.89" length="4.29" shape="555.72,390.59 554.73,391.99 554.20,394.51"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" disallow="pedestrian" speed="8.59" length="11.54" shape="554.69,387.89 551.45,386.34 549.35,383.31 548.94,379.08"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="6.41" length="5.05" shape="555.31,379.65 555.45,382.23 556.40,384.08 556.72,384.28"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.95" shape="555.31,379.65 554.20,394.51"/>
        <lane id=":J21_4_1" index="1" disallow="pedestrian" speed="11.11" length="14.95" shape="552.12,379.36 551.00,394.32"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="8.86" length="3.79" shape="552.12,379.36 551.13,383.02"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="556.72,384.28 558.15,385.19 560.72,385.56"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" disallow="pedestrian" speed="8.86" length="13.62" shape="551.13,383.02 551.01,383.47 548.52,386.28 544.65,387.79 539.41,388.00"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" disallow="pedestrian" speed="6.77" length="5.56" shape="539.64,384.81 542.10,384.58 543.93,383.51 544.45,382.69"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" disallow="pedestrian" speed="8.33" length="21.09" shape="539.64,384.81 560.72,385.56"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" disallow="pedestrian" speed="8.69" length="5.03" shape="539.64,384.81 544.59,385.69"/>
    </edge>
    <edge id=":J21_18" function="internal">
        <lane id=":J21_18_0" index="0" disallow="pedestrian" speed="6.77" length="4.17" shape="544.45,382.69 545.15,381.58 545.75,378.79"/>
    </edge>
    <edge id=":J21_19" function="internal">
        <lane id=":J21_19_0" index="0" disallow="pedestrian" speed="8.69" length="11.70" shape="544.59,385.69 544.80,385.73 548.42,387.62 550.48,390.48 551.00,394.32"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" disallow="pedestrian" speed="6.52" length="4.70" shape="544.61,393.94 544.41,391.49 543.47,389.69 543.30,389.57"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" disallow="pedestrian" speed="11.11" length="15.15" shape="544.61,393.94 545.75,378.79"/>
        <lane id=":J21_11_1" index="1" disallow="pedestrian" speed="11.11" length="15.15" shape="547.81,394.13 548.94,379.08"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" disallow="pedestrian" speed="8.97" length="3.73" shape="547.81,394.13 548.76,390.53"/>
    </edge>
    <edge id=":J21_20" function="internal">
        <lane id=":J21_20_0" index="0" disallow="pedestrian" speed="6.52" length="4.28" shape="543.30,389.57 541.81,388.52 539.41,388.00"/>
    </edge>
    <edge id=":J21_21" function="internal">
        <lane id=":J21_21_0" index="0" disallow="pedestrian" speed="8.97" length="13.58" shape="548.76,390.53 548.80,390.38 551.29,387.70 555.26,386.10 560.72,385.56"/>
    </edge>
    <edge id=":J21_c0" function="crossing" crossingEdges="J21_E1 E1_J21">
        <lane id=":J21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="558.72,383.96 558.72,390.36" outlineShape="560.72,383.96 560.72,390.36 559.28,390.48 558.09,390.83 557.15,391.42 556.72,391.93 556.72,390.36 556.72,383.96 557.10,381.87 557.16,382.11 557.67,382.92 558.43,383.50 559.45,383.84"/>
    </edge>
    <edge id=":J21_c1" function="crossing" crossingEdges="J21_J20 J20_J21">
        <lane id=":J21_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="543.98,380.64 556.73,381.78" outlineShape="544.16,378.65 556.90,379.79 556.91,381.06 557.16,382.11 557.67,382.92 558.43,383.50 558.67,383.58 556.55,383.77 543.80,382.63 542.44,382.51 542.84,382.22 543.47,381.31 543.91,380.12"/>
    </edge>
    <edge id=":J21_c2" function="crossing" crossingEdges="J21_J11 J11_J21">
        <lane id=":J21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="541.28,389.74 541.75,383.36" outlineShape="539.29,389.59 539.76,383.21 540.98,383.17 542.01,382.83 542.84,382.22 543.47,381.31 543.75,383.50 543.28,389.89 542.80,391.97 542.70,391.61 542.20,390.80 541.46,390.20 540.49,389.79"/>
    </edge>
    <edge id=":J21_c3" function="crossing" crossingEdges="J21_J22 J22_J21">
        <lane id=":J21_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="555.91,392.60 543.13,391.85" outlineShape="555.79,394.60 543.02,393.85 542.98,392.63 542.70,391.61 542.20,390.80 541.46,390.20 540.49,389.79 539.56,389.64 558.38,390.75 558.09,390.83 557.15,391.42 556.45,392.24 556.00,393.31"/>
    </edge>
    <edge id=":J21_w0" function="walkingarea">
        <lane id=":J21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.81" width="4.00" shape="555.79,394.60 557.79,394.72 560.72,392.36 560.72,390.36 559.28,390.48 558.09,390.83 557.15,391.42 556.45,392.24 556.00,393.31"/>
    </edge>
    <edge id=":J21_w1" function="walkingarea">
        <lane id=":J21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="560.72,383.96 560.72,381.96 558.90,379.97 556.90,379.79 556.91,381.06 557.16,382.11 557.67,382.92 558.43,383.50 559.45,383.84"/>
    </edge>
    <edge id=":J21_w2" function="walkingarea">
        <lane id=":J21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="544.16,378.65 542.16,378.47 539.90,381.22 539.76,383.21 540.98,383.17 542.01,382.83 542.84,382.22 543.47,381.31 543.91,380.12"/>
    </edge>
    <edge id=":J21_w3" function="walkingarea">
        <lane id=":J21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="539.29,389.59 539.14,391.59 541.02,393.73 543.02,393.85 542.98,392.63 542.70,391.61 542.20,390.80 541.46,390.20 540.49,389.79"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="7.06" length="5.72" shape="535.47,579.87 534.85,576.90 533.63,574.78 533.43,574.65"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.63" shape="535.47,579.87 534.84,573.11 534.58,568.47 534.65,563.82 535.02,557.04"/>
        <lane id=":J22_1_1" index="1" disallow="pedestrian" speed="11.11" length="22.63" shape="538.66,579.56 538.04,572.95 537.79,568.41 537.86,563.86 538.21,557.23"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="9.18" length="5.09" shape="538.66,579.56 538.90,574.47"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" disallow="pedestrian" speed="7.06" length="4.40" shape="533.43,574.65 531.82,573.53 529.41,573.13"/>
    </edge>
    <edge id=":J22_17" function="internal">
        <lane id=":J22_17_0" index="0" disallow="pedestrian" speed="9.18" length="15.33" shape="538.90,574.47 538.92,573.89 540.97,569.85 544.80,567.42 550.42,566.61"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="6.41" length="5.07" shape="550.42,573.01 547.85,573.38 546.09,574.49 545.91,574.84"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.03" shape="550.42,573.01 529.41,573.13"/>
        <lane id=":J22_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.03" shape="550.42,569.81 529.37,569.94"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="9.27" length="4.91" shape="550.42,569.81 545.56,569.13"/>
    </edge>
    <edge id=":J22_18" function="internal">
        <lane id=":J22_18_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="545.91,574.84 545.15,576.35 545.03,578.95"/>
    </edge>
    <edge id=":J22_19" function="internal">
        <lane id=":J22_19_0" index="0" disallow="pedestrian" speed="9.27" length="15.36" shape="545.56,569.13 544.80,569.02 540.89,566.66 538.70,562.73 538.21,557.23"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="6.53" length="5.27" shape="544.60,557.60 544.84,560.14 545.89,561.96 546.42,562.27"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="11.11" length="21.64" shape="544.60,557.60 544.26,563.94 544.20,568.29 544.44,572.63 545.03,578.95"/>
        <lane id=":J22_9_1" index="1" disallow="pedestrian" speed="11.11" length="21.64" shape="541.41,557.41 541.06,563.90 540.99,568.35 541.24,572.79 541.84,579.25"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="9.54" length="5.34" shape="541.41,557.41 540.42,562.66"/>
    </edge>
    <edge id=":J22_20" function="internal">
        <lane id=":J22_20_0" index="0" disallow="pedestrian" speed="6.53" length="4.24" shape="546.42,562.27 547.75,563.05 550.42,563.41"/>
    </edge>
    <edge id=":J22_21" function="internal">
        <lane id=":J22_21_0" index="0" disallow="pedestrian" speed="9.54" length="14.15" shape="540.42,562.66 540.38,562.84 538.03,566.73 534.36,569.10 529.37,569.94"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" disallow="pedestrian" speed="6.90" length="5.56" shape="529.29,563.54 531.65,563.10 533.40,561.88 533.90,560.98"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.11" shape="529.29,563.54 550.42,563.41"/>
        <lane id=":J22_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.11" shape="529.33,566.74 550.42,566.61"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" disallow="pedestrian" speed="9.66" length="4.75" shape="529.33,566.74 534.03,567.42"/>
    </edge>
    <edge id=":J22_22" function="internal">
        <lane id=":J22_22_0" index="0" disallow="pedestrian" speed="6.90" length="4.15" shape="533.90,560.98 534.52,559.86 535.02,557.04"/>
    </edge>
    <edge id=":J22_23" function="internal">
        <lane id=":J22_23_0" index="0" disallow="pedestrian" speed="9.66" length="15.07" shape="534.03,567.42 534.35,567.46 538.10,569.79 540.60,573.72 541.84,579.25"/>
    </edge>
    <edge id=":J22_c0" function="crossing" crossingEdges="J22_J23 J23_J22">
        <lane id=":J22_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="546.43,576.80 533.69,578.03" outlineShape="546.62,578.79 533.88,580.02 533.61,578.39 533.16,577.06 532.57,576.13 533.50,576.04 546.24,574.81 548.36,575.00 548.13,575.07 547.37,575.66 546.86,576.47 546.61,577.51"/>
    </edge>
    <edge id=":J22_c1" function="crossing" crossingEdges="J22_E2 E2_J22">
        <lane id=":J22_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="548.42,561.81 548.42,574.61" outlineShape="550.42,561.81 550.42,574.61 549.15,574.73 548.13,575.07 547.37,575.66 546.86,576.47 546.81,576.70 546.42,574.61 546.42,561.81 546.50,559.79 546.56,559.98 547.13,560.78 547.97,561.35 549.06,561.70"/>
    </edge>
    <edge id=":J22_c2" function="crossing" crossingEdges="J22_J21 J21_J22">
        <lane id=":J22_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="533.30,558.94 546.08,559.69" outlineShape="533.42,556.94 546.20,557.70 546.25,558.95 546.56,559.98 547.13,560.78 547.97,561.35 548.09,561.39 545.96,561.69 533.19,560.94 532.01,560.87 532.24,560.66 532.83,559.70 533.23,558.46"/>
    </edge>
    <edge id=":J22_c3" function="crossing" crossingEdges="J22_J12 J12_J22">
        <lane id=":J22_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="531.43,574.71 531.27,561.91" outlineShape="529.43,574.83 529.27,561.94 530.46,561.78 531.45,561.36 532.24,560.66 532.83,559.70 533.23,558.46 533.47,577.99 533.16,577.06 532.51,576.03 531.67,575.30 530.65,574.87"/>
    </edge>
    <edge id=":J22_w0" function="walkingarea">
        <lane id=":J22_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="529.43,574.73 529.46,576.73 531.89,580.21 533.88,580.02 533.61,578.39 533.16,577.06 532.51,576.03 531.67,575.30 530.65,574.87"/>
    </edge>
    <edge id=":J22_w1" function="walkingarea">
        <lane id=":J22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="546.62,578.79 548.61,578.60 550.42,576.61 550.42,574.61 549.15,574.73 548.13,575.07 547.37,575.66 546.86,576.47 546.61,577.51"/>
    </edge>
    <edge id=":J22_w2" function="walkingarea">
        <lane id=":J22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.46" width="4.00" shape="550.42,561.81 550.42,559.81 548.20,557.81 546.20,557.70 546.25,558.95 546.56,559.98 547.13,560.78 547.97,561.35 549.06,561.70"/>
    </edge>
    <edge id=":J22_w3" function="walkingarea">
        <lane id=":J22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.81" width="4.00" shape="533.42,556.94 531.43,556.83 529.24,559.94 529.27,561.94 530.46,561.78 531.45,561.36 532.24,560.66 532.83,559.70 533.23,558.46"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" disallow="pedestrian" speed="6.30" length="5.55" shape="547.00,708.42 546.60,705.65 545.41,703.89 544.82,703.66"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.37" shape="547.00,708.42 547.01,703.90 546.98,700.81 546.81,697.72 546.41,693.23"/>
        <lane id=":J23_1_1" index="1" disallow="pedestrian" speed="11.11" length="15.37" shape="550.20,708.42 550.21,703.81 550.17,700.65 550.00,697.51 549.59,692.92"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" disallow="pedestrian" speed="9.05" length="4.62" shape="550.20,708.42 550.92,703.86"/>
    </edge>
    <edge id=":J23_14" function="internal">
        <lane id=":J23_14_0" index="0" disallow="pedestrian" speed="6.30" length="4.28" shape="544.82,703.66 543.42,703.12 540.64,703.36"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" disallow="pedestrian" speed="9.05" length="13.83" shape="550.92,703.86 550.95,703.66 553.20,700.27 556.95,698.23 562.20,697.55"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" disallow="pedestrian" speed="7.04" length="6.67" shape="562.20,700.75 559.75,701.23 558.00,702.67 557.23,704.42"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" disallow="pedestrian" speed="8.33" length="21.79" shape="562.20,700.75 555.98,700.84 551.33,701.21 546.72,702.00 540.64,703.36"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" disallow="pedestrian" speed="8.88" length="5.52" shape="562.20,700.75 556.97,700.26 556.72,700.17"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" disallow="pedestrian" speed="7.04" length="4.08" shape="557.23,704.42 556.95,705.06 556.60,708.42"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" disallow="pedestrian" speed="8.88" length="10.91" shape="556.72,700.17 553.12,698.79 550.66,696.35 549.59,692.92"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" disallow="pedestrian" speed="6.76" length="4.90" shape="555.96,692.30 556.54,694.60 557.77,696.24 558.20,696.46"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" disallow="pedestrian" speed="11.11" length="15.98" shape="555.96,692.30 556.39,697.07 556.57,700.35 556.61,703.63 556.60,708.42"/>
        <lane id=":J23_8_1" index="1" disallow="pedestrian" speed="11.11" length="15.98" shape="552.78,692.61 553.19,697.29 553.37,700.50 553.41,703.72 553.40,708.42"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" disallow="pedestrian" speed="9.34" length="3.29" shape="552.78,692.61 552.34,695.88"/>
    </edge>
    <edge id=":J23_18" function="internal">
        <lane id=":J23_18_0" index="0" disallow="pedestrian" speed="6.76" length="4.21" shape="558.20,696.46 559.66,697.22 562.20,697.55"/>
    </edge>
    <edge id=":J23_19" function="internal">
        <lane id=":J23_19_0" index="0" disallow="pedestrian" speed="9.34" length="14.45" shape="552.34,695.88 552.30,696.20 550.12,699.19 546.23,701.57 540.64,703.36"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" disallow="pedestrian" speed="7.32" length="6.16" shape="539.93,700.24 542.96,699.20 545.05,697.68 545.23,697.36"/>
    </edge>
    <edge id=":J23_12" function="internal">
        <lane id=":J23_12_0" index="0" disallow="pedestrian" speed="8.33" length="22.51" shape="539.93,700.24 546.11,698.87 550.97,698.05 555.87,697.65 562.20,697.55"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" disallow="pedestrian" speed="8.51" length="5.93" shape="539.93,700.24 545.82,699.59"/>
    </edge>
    <edge id=":J23_20" function="internal">
        <lane id=":J23_20_0" index="0" disallow="pedestrian" speed="7.32" length="4.40" shape="545.23,697.36 546.20,695.69 546.41,693.23"/>
    </edge>
    <edge id=":J23_21" function="internal">
        <lane id=":J23_21_0" index="0" disallow="pedestrian" speed="8.51" length="13.06" shape="545.82,699.59 550.03,700.73 552.56,703.68 553.40,708.42"/>
    </edge>
    <edge id=":J23_c0" function="crossing" crossingEdges="J23_N2 N2_J23">
        <lane id=":J23_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="558.20,706.42 545.40,706.42" outlineShape="558.20,708.42 545.40,708.42 545.28,707.07 544.91,706.02 544.30,705.29 543.45,704.85 545.40,704.42 558.20,704.42 558.94,704.42 558.64,705.05 558.31,706.56"/>
    </edge>
    <edge id=":J23_c1" function="crossing" crossingEdges="J23_E3 E3_J23">
        <lane id=":J23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="560.20,695.95 560.20,702.35" outlineShape="562.20,695.95 562.20,702.35 560.98,702.52 559.98,703.02 559.20,703.87 558.83,704.65 558.20,702.35 558.20,695.95 558.20,694.19 558.90,695.00 559.78,695.53 560.88,695.84"/>
    </edge>
    <edge id=":J23_c2" function="crossing" crossingEdges="J23_J22 J22_J23">
        <lane id=":J23_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="545.01,695.37 557.75,694.14" outlineShape="544.81,693.38 557.55,692.15 557.79,693.31 558.23,694.26 558.90,695.00 559.78,695.53 560.88,695.84 542.41,697.63 542.65,697.51 543.70,696.71 544.40,695.75 544.78,694.64"/>
    </edge>
    <edge id=":J23_c3" function="crossing" crossingEdges="J23_J13 J13_J23">
        <lane id=":J23_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="542.95,704.47 541.52,698.23" outlineShape="541.03,705.01 539.57,698.68 541.28,698.17 542.65,697.51 543.29,697.02 543.47,697.78 544.90,704.02 544.94,706.11 544.30,705.29 543.45,704.85 542.35,704.73 541.00,704.92"/>
    </edge>
    <edge id=":J23_w0" function="walkingarea">
        <lane id=":J23_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="541.00,704.92 541.45,706.86 543.40,708.42 545.40,708.42 545.28,707.07 544.91,706.02 544.30,705.29 543.45,704.85 542.35,704.73"/>
    </edge>
    <edge id=":J23_w1" function="walkingarea">
        <lane id=":J23_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.35" width="4.00" shape="558.20,708.42 560.20,708.42 562.20,704.35 562.20,702.35 560.98,702.52 559.98,703.02 559.20,703.87 558.64,705.05 558.31,706.56"/>
    </edge>
    <edge id=":J23_w2" function="walkingarea">
        <lane id=":J23_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="562.20,695.95 562.20,693.95 559.55,691.96 557.55,692.15 557.79,693.31 558.23,694.26 558.90,695.00 559.78,695.53 560.88,695.84"/>
    </edge>
    <edge id=":J23_w3" function="walkingarea">
        <lane id=":J23_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.42" width="4.00" shape="544.81,693.38 542.82,693.57 539.12,696.73 539.57,698.68 541.28,698.17 542.65,697.51 543.70,696.71 544.40,695.75 544.78,694.64"/>
    </edge>
    <edge id=":N0_w0" function="walkingarea">
        <lane id=":N0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="240.35,840.68 238.35,840.68 248.75,840.68 246.75,840.68"/>
    </edge>
    <edge id=":N1_w0" function="walkingarea">
        <lane id=":N1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="391.93,855.16 389.93,855.16 400.33,855.16 398.33,855.16"/>
    </edge>
    <edge id=":N2_w0" function="walkingarea">
        <lane id=":N2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="545.40,819.15 543.40,819.15 560.20,819.15 558.20,819.15"/>
    </edge>
    <edge id=":S0_w0" function="walkingarea">
        <lane id=":S0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="267.83,145.39 269.83,145.39 259.43,145.39 261.43,145.39"/>
    </edge>
    <edge id=":S1_w0" function="walkingarea">
        <lane id=":S1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="364.86,144.69 366.86,144.69 356.46,144.69 358.46,144.69"/>
    </edge>
    <edge id=":S2_w0" function="walkingarea">
        <lane id=":S2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="570.57,106.70 572.57,106.70 555.77,106.70 557.77,106.70"/>
    </edge>
    <edge id=":W0_w0" function="walkingarea">
        <lane id=":W0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="144.63,262.19 144.63,260.19 144.63,270.59 144.63,268.59"/>
    </edge>
    <edge id=":W1_w0" function="walkingarea">
        <lane id=":W1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="130.62,384.34 130.62,382.34 130.62,392.74 130.62,390.74"/>
    </edge>
    <edge id=":W2_w0" function="walkingarea">
        <lane id=":W2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="116.80,514.37 116.80,512.37 116.80,529.17 116.80,527.17"/>
    </edge>
    <edge id=":W3_w0" function="walkingarea">
        <lane id=":W3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="123.55,717.48 123.55,715.48 123.55,725.88 123.55,723.88"/>
    </edge>

    <edge id="E0_J20" from="E0" to="J20" priority="1">
        <lane id="E0_J20_0" index="0" allow="pedestrian" speed="8.33" length="109.60" width="2.00" shape="684.17,230.90 574.57,230.90"/>
        <lane id="E0_J20_1" index="1" disallow="pedestrian" speed="8.33" length="109.60" shape="684.17,228.30 574.57,228.30"/>
    </edge>
    <edge id="E1_J21" from="E1" to="J21" priority="3">
        <lane id="E1_J21_0" index="0" allow="pedestrian" speed="8.33" length="109.10" width="2.00" shape="669.82,391.36 560.72,391.36"/>
        <lane id="E1_J21_1" index="1" disallow="pedestrian" speed="8.33" length="109.10" shape="669.82,388.76 560.72,388.76"/>
    </edge>
    <edge id="E2_J22" from="E2" to="J22" priority="3">
        <lane id="E2_J22_0" index="0" allow="pedestrian" speed="13.89" length="108.75" width="2.00" shape="659.17,575.61 550.42,575.61"/>
        <lane id="E2_J22_1" index="1" disallow="pedestrian" speed="13.89" length="108.75" shape="659.17,573.01 550.42,573.01"/>
        <lane id="E2_J22_2" index="2" disallow="pedestrian" speed="13.89" length="108.75" shape="659.17,569.81 550.42,569.81"/>
    </edge>
    <edge id="E3_J23" from="E3" to="J23" priority="3">
        <lane id="E3_J23_0" index="0" allow="pedestrian" speed="8.33" length="109.60" width="2.00" shape="671.80,703.35 562.20,703.35"/>
        <lane id="E3_J23_1" index="1" disallow="pedestrian" speed="8.33" length="109.60" shape="671.80,700.75 562.20,700.75"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2">
        <lane id="J00_J01_0" index="0" allow="pedestrian" speed="13.89" length="106.58" width="2.00" shape="267.91,273.65 255.77,379.53"/>
        <lane id="J00_J01_1" index="1" disallow="pedestrian" speed="13.89" length="106.58" shape="265.33,273.35 253.18,379.23"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="1">
        <lane id="J00_J10_0" index="0" allow="pedestrian" speed="8.33" length="82.63" width="2.00" shape="271.84,261.14 354.47,260.54"/>
        <lane id="J00_J10_1" index="1" disallow="pedestrian" speed="8.33" length="82.63" shape="271.86,263.74 354.49,263.14"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="2">
        <lane id="J00_S0_0" index="0" allow="pedestrian" speed="13.89" length="112.76" width="2.00" shape="260.43,258.15 260.43,145.39"/>
        <lane id="J00_S0_1" index="1" disallow="pedestrian" speed="13.89" length="112.76" shape="263.03,258.15 263.03,145.39"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="1">
        <lane id="J00_W0_0" index="0" allow="pedestrian" speed="8.33" length="112.17" width="2.00" shape="256.80,269.59 144.63,269.59"/>
        <lane id="J00_W0_1" index="1" disallow="pedestrian" speed="8.33" length="112.17" shape="256.80,266.99 144.63,266.99"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="2">
        <lane id="J01_J00_0" index="0" allow="pedestrian" speed="13.89" length="106.58" width="2.00" shape="247.42,378.57 259.57,272.69"/>
        <lane id="J01_J00_1" index="1" disallow="pedestrian" speed="13.89" length="106.58" shape="250.00,378.87 262.15,272.99"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2">
        <lane id="J01_J02_0" index="0" allow="pedestrian" speed="13.89" length="116.27" width="2.00" shape="254.00,395.70 242.00,511.35"/>
        <lane id="J01_J02_1" index="1" disallow="pedestrian" speed="13.89" length="116.27" shape="251.41,395.43 239.41,511.08"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" allow="pedestrian" speed="8.33" length="103.30" width="2.00" shape="258.63,382.40 361.27,370.67"/>
        <lane id="J01_J11_1" index="1" disallow="pedestrian" speed="8.33" length="103.30" shape="258.93,384.98 361.56,373.25"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="3">
        <lane id="J01_W1_0" index="0" allow="pedestrian" speed="8.33" length="112.23" width="2.00" shape="242.85,391.74 130.62,391.74"/>
        <lane id="J01_W1_1" index="1" disallow="pedestrian" speed="8.33" length="112.23" shape="242.85,389.14 130.62,389.14"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="2">
        <lane id="J02_J01_0" index="0" allow="pedestrian" speed="13.89" length="116.27" width="2.00" shape="233.64,510.48 245.64,394.83"/>
        <lane id="J02_J01_1" index="1" disallow="pedestrian" speed="13.89" length="116.27" shape="236.23,510.75 248.23,395.10"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2">
        <lane id="J02_J03_0" index="0" allow="pedestrian" speed="13.89" length="179.16" width="2.00" shape="241.45,534.11 247.50,713.16"/>
        <lane id="J02_J03_1" index="1" disallow="pedestrian" speed="13.89" length="179.16" shape="238.85,534.19 244.90,713.25"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" allow="pedestrian" speed="13.89" length="111.32" width="2.00" shape="250.14,518.16 353.40,559.73"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="111.32" shape="249.17,520.58 352.43,562.14"/>
        <lane id="J02_J12_2" index="2" disallow="pedestrian" speed="13.89" length="111.32" shape="247.97,523.54 351.24,565.11"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" allow="pedestrian" speed="13.89" length="113.08" width="2.00" shape="229.88,528.17 116.80,528.17"/>
        <lane id="J02_W2_1" index="1" disallow="pedestrian" speed="13.89" length="113.08" shape="229.88,525.57 116.80,525.57"/>
        <lane id="J02_W2_2" index="2" disallow="pedestrian" speed="13.89" length="113.08" shape="229.88,522.37 116.80,522.37"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="2">
        <lane id="J03_J02_0" index="0" allow="pedestrian" speed="13.89" length="179.16" width="2.00" shape="239.10,713.45 233.06,534.39"/>
        <lane id="J03_J02_1" index="1" disallow="pedestrian" speed="13.89" length="179.16" shape="241.70,713.36 235.66,534.30"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="3">
        <lane id="J03_J13_0" index="0" allow="pedestrian" speed="8.33" length="135.47" width="2.00" shape="251.63,717.23 386.49,730.12"/>
        <lane id="J03_J13_1" index="1" disallow="pedestrian" speed="8.33" length="135.47" shape="251.39,719.82 386.24,732.70"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="2">
        <lane id="J03_N0_0" index="0" allow="pedestrian" speed="13.89" length="112.28" width="2.00" shape="247.75,728.40 247.75,840.68"/>
        <lane id="J03_N0_1" index="1" disallow="pedestrian" speed="13.89" length="112.28" shape="245.15,728.40 245.15,840.68"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="3">
        <lane id="J03_W3_0" index="0" allow="pedestrian" speed="8.33" length="112.62" width="2.00" shape="236.17,724.88 123.55,724.88"/>
        <lane id="J03_W3_1" index="1" disallow="pedestrian" speed="8.33" length="112.62" shape="236.17,722.28 123.55,722.28"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="1">
        <lane id="J10_J00_0" index="0" allow="pedestrian" speed="8.33" length="82.63" width="2.00" shape="354.53,268.94 271.90,269.54"/>
        <lane id="J10_J00_1" index="1" disallow="pedestrian" speed="8.33" length="82.63" shape="354.51,266.34 271.88,266.94"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="1">
        <lane id="J10_J11_0" index="0" allow="pedestrian" speed="11.11" length="95.67" width="2.00" shape="366.36,271.22 373.48,366.63"/>
        <lane id="J10_J11_1" index="1" disallow="pedestrian" speed="11.11" length="95.67" shape="363.77,271.41 370.88,366.82"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="1">
        <lane id="J10_J20_0" index="0" allow="pedestrian" speed="8.33" length="185.58" width="2.00" shape="369.01,259.04 551.41,224.82"/>
        <lane id="J10_J20_1" index="1" disallow="pedestrian" speed="8.33" length="185.58" shape="369.49,261.59 551.89,227.38"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="1">
        <lane id="J10_S1_0" index="0" allow="pedestrian" speed="11.11" length="111.73" width="2.00" shape="357.46,256.42 357.46,144.69"/>
        <lane id="J10_S1_1" index="1" disallow="pedestrian" speed="11.11" length="111.73" shape="360.06,256.42 360.06,144.69"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="3">
        <lane id="J11_J01_0" index="0" allow="pedestrian" speed="8.33" length="103.30" width="2.00" shape="362.22,379.01 259.59,390.74"/>
        <lane id="J11_J01_1" index="1" disallow="pedestrian" speed="8.33" length="103.30" shape="361.92,376.43 259.29,388.16"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="1">
        <lane id="J11_J10_0" index="0" allow="pedestrian" speed="11.11" length="95.67" width="2.00" shape="365.10,367.25 357.98,271.84"/>
        <lane id="J11_J10_1" index="1" disallow="pedestrian" speed="11.11" length="95.67" shape="367.69,367.06 360.57,271.65"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="1">
        <lane id="J11_J12_0" index="0" allow="pedestrian" speed="11.11" length="175.98" width="2.00" shape="373.61,382.23 365.12,558.01"/>
        <lane id="J11_J12_1" index="1" disallow="pedestrian" speed="11.11" length="175.98" shape="371.02,382.11 362.52,557.88"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" allow="pedestrian" speed="8.33" length="162.84" width="2.00" shape="377.43,370.27 539.83,382.21"/>
        <lane id="J11_J21_1" index="1" disallow="pedestrian" speed="8.33" length="162.84" shape="377.24,372.86 539.64,384.81"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" allow="pedestrian" speed="13.89" length="111.32" width="2.00" shape="347.88,573.46 244.61,531.89"/>
        <lane id="J12_J02_1" index="1" disallow="pedestrian" speed="13.89" length="111.32" shape="348.85,571.05 245.58,529.48"/>
        <lane id="J12_J02_2" index="2" disallow="pedestrian" speed="13.89" length="111.32" shape="350.04,568.08 246.78,526.51"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="1">
        <lane id="J12_J11_0" index="0" allow="pedestrian" speed="11.11" length="175.98" width="2.00" shape="356.73,557.60 365.22,381.83"/>
        <lane id="J12_J11_1" index="1" disallow="pedestrian" speed="11.11" length="175.98" shape="359.32,557.73 367.82,381.95"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="1">
        <lane id="J12_J13_0" index="0" allow="pedestrian" speed="11.11" length="147.64" width="2.00" shape="366.82,580.96 397.36,725.41"/>
        <lane id="J12_J13_1" index="1" disallow="pedestrian" speed="11.11" length="147.64" shape="364.27,581.50 394.82,725.95"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" allow="pedestrian" speed="13.89" length="160.09" width="2.00" shape="369.18,562.98 529.26,560.94"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="160.09" shape="369.21,565.58 529.29,563.54"/>
        <lane id="J12_J22_2" index="2" disallow="pedestrian" speed="13.89" length="160.09" shape="369.25,568.78 529.33,566.74"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="3">
        <lane id="J13_J03_0" index="0" allow="pedestrian" speed="8.33" length="135.47" width="2.00" shape="385.69,738.48 250.84,725.60"/>
        <lane id="J13_J03_1" index="1" disallow="pedestrian" speed="8.33" length="135.47" shape="385.94,735.89 251.08,723.01"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="1">
        <lane id="J13_J12_0" index="0" allow="pedestrian" speed="11.11" length="147.64" width="2.00" shape="389.14,727.15 358.60,582.70"/>
        <lane id="J13_J12_1" index="1" disallow="pedestrian" speed="11.11" length="147.64" shape="391.69,726.61 361.14,582.16"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="3">
        <lane id="J13_J23_0" index="0" allow="pedestrian" speed="8.33" length="141.65" width="2.00" shape="401.30,729.43 539.35,697.70"/>
        <lane id="J13_J23_1" index="1" disallow="pedestrian" speed="8.33" length="141.65" shape="401.88,731.97 539.93,700.24"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="1">
        <lane id="J13_N1_0" index="0" allow="pedestrian" speed="11.11" length="113.27" width="2.00" shape="399.33,741.89 399.33,855.16"/>
        <lane id="J13_N1_1" index="1" disallow="pedestrian" speed="11.11" length="113.27" shape="396.73,741.89 396.73,855.16"/>
    </edge>
    <edge id="J20_E0" from="J20" to="E0" priority="1">
        <lane id="J20_E0_0" index="0" allow="pedestrian" speed="8.33" length="109.60" width="2.00" shape="574.57,222.50 684.17,222.50"/>
        <lane id="J20_E0_1" index="1" disallow="pedestrian" speed="8.33" length="109.60" shape="574.57,225.10 684.17,225.10"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="1">
        <lane id="J20_J10_0" index="0" allow="pedestrian" speed="8.33" length="185.58" width="2.00" shape="552.96,233.08 370.56,267.29"/>
        <lane id="J20_J10_1" index="1" disallow="pedestrian" speed="8.33" length="185.58" shape="552.48,230.52 370.08,264.74"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" allow="pedestrian" speed="11.11" length="143.36" width="2.00" shape="570.67,237.09 557.90,379.88"/>
        <lane id="J20_J21_1" index="1" disallow="pedestrian" speed="11.11" length="143.36" shape="568.08,236.86 555.31,379.65"/>
        <lane id="J20_J21_2" index="2" disallow="pedestrian" speed="11.11" length="143.36" shape="564.89,236.57 552.12,379.36"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" allow="pedestrian" speed="11.11" length="112.80" width="2.00" shape="556.77,219.50 556.77,106.70"/>
        <lane id="J20_S2_1" index="1" disallow="pedestrian" speed="11.11" length="112.80" shape="559.37,219.50 559.37,106.70"/>
        <lane id="J20_S2_2" index="2" disallow="pedestrian" speed="11.11" length="112.80" shape="562.57,219.50 562.57,106.70"/>
    </edge>
    <edge id="J21_E1" from="J21" to="E1" priority="3">
        <lane id="J21_E1_0" index="0" allow="pedestrian" speed="8.33" length="109.10" width="2.00" shape="560.72,382.96 669.82,382.96"/>
        <lane id="J21_E1_1" index="1" disallow="pedestrian" speed="8.33" length="109.10" shape="560.72,385.56 669.82,385.56"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="3">
        <lane id="J21_J11_0" index="0" allow="pedestrian" speed="8.33" length="162.84" width="2.00" shape="539.22,390.59 376.81,378.65"/>
        <lane id="J21_J11_1" index="1" disallow="pedestrian" speed="8.33" length="162.84" shape="539.41,388.00 377.01,376.05"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" allow="pedestrian" speed="11.11" length="143.36" width="2.00" shape="543.16,378.56 555.93,235.77"/>
        <lane id="J21_J20_1" index="1" disallow="pedestrian" speed="11.11" length="143.36" shape="545.75,378.79 558.52,236.00"/>
        <lane id="J21_J20_2" index="2" disallow="pedestrian" speed="11.11" length="143.36" shape="548.94,379.08 561.71,236.29"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" allow="pedestrian" speed="11.11" length="163.38" width="2.00" shape="556.79,394.66 547.20,557.75"/>
        <lane id="J21_J22_1" index="1" disallow="pedestrian" speed="11.11" length="163.38" shape="554.20,394.51 544.60,557.60"/>
        <lane id="J21_J22_2" index="2" disallow="pedestrian" speed="11.11" length="163.38" shape="551.00,394.32 541.41,557.41"/>
    </edge>
    <edge id="J22_E2" from="J22" to="E2" priority="3">
        <lane id="J22_E2_0" index="0" allow="pedestrian" speed="13.89" length="108.75" width="2.00" shape="550.42,560.81 659.17,560.81"/>
        <lane id="J22_E2_1" index="1" disallow="pedestrian" speed="13.89" length="108.75" shape="550.42,563.41 659.17,563.41"/>
        <lane id="J22_E2_2" index="2" disallow="pedestrian" speed="13.89" length="108.75" shape="550.42,566.61 659.17,566.61"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" allow="pedestrian" speed="13.89" length="160.09" width="2.00" shape="529.45,575.73 369.37,577.78"/>
        <lane id="J22_J12_1" index="1" disallow="pedestrian" speed="13.89" length="160.09" shape="529.41,573.13 369.34,575.18"/>
        <lane id="J22_J12_2" index="2" disallow="pedestrian" speed="13.89" length="160.09" shape="529.37,569.94 369.30,571.98"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" allow="pedestrian" speed="11.11" length="163.38" width="2.00" shape="532.42,556.89 542.02,393.79"/>
        <lane id="J22_J21_1" index="1" disallow="pedestrian" speed="11.11" length="163.38" shape="535.02,557.04 544.61,393.94"/>
        <lane id="J22_J21_2" index="2" disallow="pedestrian" speed="11.11" length="163.38" shape="538.21,557.23 547.81,394.13"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" allow="pedestrian" speed="11.11" length="113.88" width="2.00" shape="547.62,578.70 558.55,692.06"/>
        <lane id="J22_J23_1" index="1" disallow="pedestrian" speed="11.11" length="113.88" shape="545.03,578.95 555.96,692.30"/>
        <lane id="J22_J23_2" index="2" disallow="pedestrian" speed="11.11" length="113.88" shape="541.84,579.25 552.78,692.61"/>
    </edge>
    <edge id="J23_E3" from="J23" to="E3" priority="3">
        <lane id="J23_E3_0" index="0" allow="pedestrian" speed="8.33" length="109.60" width="2.00" shape="562.20,694.95 671.80,694.95"/>
        <lane id="J23_E3_1" index="1" disallow="pedestrian" speed="8.33" length="109.60" shape="562.20,697.55 671.80,697.55"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="3">
        <lane id="J23_J13_0" index="0" allow="pedestrian" speed="8.33" length="141.65" width="2.00" shape="541.23,705.89 403.18,737.62"/>
        <lane id="J23_J13_1" index="1" disallow="pedestrian" speed="8.33" length="141.65" shape="540.64,703.36 402.60,735.09"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="2">
        <lane id="J23_J22_0" index="0" allow="pedestrian" speed="11.11" length="113.88" width="2.00" shape="543.82,693.48 532.88,580.12"/>
        <lane id="J23_J22_1" index="1" disallow="pedestrian" speed="11.11" length="113.88" shape="546.41,693.23 535.47,579.87"/>
        <lane id="J23_J22_2" index="2" disallow="pedestrian" speed="11.11" length="113.88" shape="549.59,692.92 538.66,579.56"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" allow="pedestrian" speed="11.11" length="110.73" width="2.00" shape="559.20,708.42 559.20,819.15"/>
        <lane id="J23_N2_1" index="1" disallow="pedestrian" speed="11.11" length="110.73" shape="556.60,708.42 556.60,819.15"/>
        <lane id="J23_N2_2" index="2" disallow="pedestrian" speed="11.11" length="110.73" shape="553.40,708.42 553.40,819.15"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="2">
        <lane id="N0_J03_0" index="0" allow="pedestrian" speed="13.89" length="112.28" width="2.00" shape="239.35,840.68 239.35,728.40"/>
        <lane id="N0_J03_1" index="1" disallow="pedestrian" speed="13.89" length="112.28" shape="241.95,840.68 241.95,728.40"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="1">
        <lane id="N1_J13_0" index="0" allow="pedestrian" speed="11.11" length="113.27" width="2.00" shape="390.93,855.16 390.93,741.89"/>
        <lane id="N1_J13_1" index="1" disallow="pedestrian" speed="11.11" length="113.27" shape="393.53,855.16 393.53,741.89"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="2">
        <lane id="N2_J23_0" index="0" allow="pedestrian" speed="11.11" length="110.73" width="2.00" shape="544.40,819.15 544.40,708.42"/>
        <lane id="N2_J23_1" index="1" disallow="pedestrian" speed="11.11" length="110.73" shape="547.00,819.15 547.00,708.42"/>
        <lane id="N2_J23_2" index="2" disallow="pedestrian" speed="11.11" length="110.73" shape="550.20,819.15 550.20,708.42"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="2">
        <lane id="S0_J00_0" index="0" allow="pedestrian" speed="13.89" length="112.76" width="2.00" shape="268.83,145.39 268.83,258.15"/>
        <lane id="S0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="112.76" shape="266.23,145.39 266.23,258.15"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="1">
        <lane id="S1_J10_0" index="0" allow="pedestrian" speed="11.11" length="111.73" width="2.00" shape="365.86,144.69 365.86,256.42"/>
        <lane id="S1_J10_1" index="1" disallow="pedestrian" speed="11.11" length="111.73" shape="363.26,144.69 363.26,256.42"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" allow="pedestrian" speed="11.11" length="112.80" width="2.00" shape="571.57,106.70 571.57,219.50"/>
        <lane id="S2_J20_1" index="1" disallow="pedestrian" speed="11.11" length="112.80" shape="568.97,106.70 568.97,219.50"/>
        <lane id="S2_J20_2" index="2" disallow="pedestrian" speed="11.11" length="112.80" shape="565.77,106.70 565.77,219.50"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="1">
        <lane id="W0_J00_0" index="0" allow="pedestrian" speed="8.33" length="112.17" width="2.00" shape="144.63,261.19 256.80,261.19"/>
        <lane id="W0_J00_1" index="1" disallow="pedestrian" speed="8.33" length="112.17" shape="144.63,263.79 256.80,263.79"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" allow="pedestrian" speed="8.33" length="112.23" width="2.00" shape="130.62,383.34 242.85,383.34"/>
        <lane id="W1_J01_1" index="1" disallow="pedestrian" speed="8.33" length="112.23" shape="130.62,385.94 242.85,385.94"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" allow="pedestrian" speed="13.89" length="113.08" width="2.00" shape="116.80,513.37 229.88,513.37"/>
        <lane id="W2_J02_1" index="1" disallow="pedestrian" speed="13.89" length="113.08" shape="116.80,515.97 229.88,515.97"/>
        <lane id="W2_J02_2" index="2" disallow="pedestrian" speed="13.89" length="113.08" shape="116.80,519.17 229.88,519.17"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="3">
        <lane id="W3_J03_0" index="0" allow="pedestrian" speed="8.33" length="112.62" width="2.00" shape="123.55,716.48 236.17,716.48"/>
        <lane id="W3_J03_1" index="1" disallow="pedestrian" speed="8.33" length="112.62" shape="123.55,719.08 236.17,719.08"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J21" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="684.17" y="226.70" incLanes="J20_E0_0 J20_E0_1" intLanes="" shape="684.17,226.70 684.17,221.50 684.17,226.70"/>
    <junction id="E1" type="dead_end" x="669.82" y="387.16" incLanes="J21_E1_0 J21_E1_1" intLanes="" shape="669.82,387.16 669.82,381.96 669.82,387.16"/>
    <junction id="E2" type="dead_end" x="659.17" y="568.21" incLanes="J22_E2_0 J22_E2_1 J22_E2_2" intLanes="" shape="659.17,568.21 659.17,559.81 659.17,568.21"/>
    <junction id="E3" type="dead_end" x="671.80" y="699.15" incLanes="J23_E3_0 J23_E3_1" intLanes="" shape="671.80,699.15 671.80,693.95 671.80,699.15"/>
    <junction id="J00" type="traffic_light" x="264.63" y="265.39" incLanes="J10_J00_0 J10_J00_1 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1 J01_J00_0 J01_J00_1 :J00_w1_0 :J00_w2_0 :J00_w3_0 :J00_w0_0" intLanes=":J00_12_0 :J00_1_0 :J00_13_0 :J00_14_0 :J00_4_0 :J00_15_0 :J00_16_0 :J00_7_0 :J00_17_0 :J00_18_0 :J00_10_0 :J00_19_0 :J00_c0_0 :J00_c1_0 :J00_c2_0 :J00_c3_0" shape="271.90,270.54 271.83,260.14 270.72,259.92 270.33,259.65 270.05,259.26 269.89,258.76 269.83,258.15 259.43,258.15 259.14,259.28 258.77,259.68 258.26,259.96 257.60,260.13 256.80,260.19 256.80,270.59 257.89,270.81 258.24,271.09 258.48,271.47 258.59,271.97 258.57,272.58 268.90,273.76 269.40,271.98 269.84,271.35 270.40,270.90 271.09,270.63">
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
    <junction id="J01" type="traffic_light" x="250.62" y="387.54" incLanes="J11_J01_0 J11_J01_1 J00_J01_0 J00_J01_1 W1_J01_0 W1_J01_1 J02_J01_0 J02_J01_1 :J01_w1_0 :J01_w2_0 :J01_w3_0 :J01_w0_0" intLanes=":J01_12_0 :J01_1_0 :J01_13_0 :J01_14_0 :J01_4_0 :J01_15_0 :J01_16_0 :J01_7_0 :J01_17_0 :J01_18_0 :J01_10_0 :J01_19_0 :J01_c0_0 :J01_c1_0 :J01_c2_0 :J01_c3_0" shape="259.70,391.74 258.52,381.40 257.44,381.31 257.09,381.08 256.85,380.72 256.75,380.24 256.76,379.64 246.43,378.46 245.83,380.61 245.31,381.37 244.64,381.91 243.82,382.23 242.85,382.34 242.85,392.74 243.94,392.96 244.30,393.24 244.54,393.62 244.65,394.12 244.65,394.73 254.99,395.80 255.68,393.76 256.35,393.00 257.25,392.41 258.36,391.99">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J02" type="traffic_light" x="236.80" y="520.77" incLanes="J03_J02_0 J03_J02_1 J12_J02_0 J12_J02_1 J12_J02_2 J01_J02_0 J01_J02_1 W2_J02_0 W2_J02_1 W2_J02_2 :J02_w1_0 :J02_w2_0 :J02_w3_0 :J02_w0_0" intLanes=":J02_14_0 :J02_1_0 :J02_15_0 :J02_16_0 :J02_4_0 :J02_4_1 :J02_17_0 :J02_18_0 :J02_8_0 :J02_19_0 :J02_20_0 :J02_11_0 :J02_11_1 :J02_21_0 :J02_c0_0 :J02_c1_0 :J02_c2_0 :J02_c3_0" shape="232.06,534.42 242.45,534.07 242.62,533.04 242.87,532.76 243.22,532.63 243.67,532.65 244.24,532.82 250.51,517.24 248.14,516.20 246.21,515.20 244.74,514.22 243.71,513.27 243.13,512.35 242.99,511.45 232.65,510.38 232.25,511.49 231.85,511.87 231.33,512.15 230.67,512.31 229.88,512.37 229.88,529.17 231.01,529.75 231.43,530.48 231.74,531.50 231.95,532.82">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J03" type="allway_stop" x="243.55" y="720.68" incLanes="N0_J03_0 N0_J03_1 J13_J03_0 J13_J03_1 J02_J03_0 J02_J03_1 W3_J03_0 W3_J03_1 :J03_w1_0 :J03_w2_0 :J03_w3_0 :J03_w0_0" intLanes=":J03_0_0 :J03_1_0 :J03_2_0 :J03_3_0 :J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_8_0 :J03_9_0 :J03_10_0 :J03_11_0 :J03_c0_0 :J03_c1_0 :J03_c2_0 :J03_c3_0" shape="238.35,728.40 248.75,728.40 248.97,727.31 249.25,726.95 249.63,726.71 250.13,726.59 250.74,726.59 251.73,716.24 249.98,715.76 249.35,715.31 248.90,714.72 248.61,714.00 248.50,713.13 238.10,713.48 237.92,714.59 237.65,714.98 237.28,715.26 236.78,715.42 236.17,715.48 236.17,725.88 237.38,726.16 237.81,726.51 238.11,727.00 238.29,727.63">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110111" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J10" type="traffic_light" x="361.66" y="264.69" incLanes="J11_J10_0 J11_J10_1 J20_J10_0 J20_J10_1 S1_J10_0 S1_J10_1 J00_J10_0 J00_J10_1 :J10_w1_0 :J10_w2_0 :J10_w3_0 :J10_w0_0" intLanes=":J10_12_0 :J10_1_0 :J10_13_0 :J10_14_0 :J10_4_0 :J10_15_0 :J10_16_0 :J10_7_0 :J10_17_0 :J10_18_0 :J10_10_0 :J10_19_0 :J10_c0_0 :J10_c1_0 :J10_c2_0 :J10_c3_0" shape="356.98,271.92 367.36,271.15 367.66,269.85 368.12,269.33 368.79,268.89 369.66,268.54 370.74,268.28 368.83,258.06 367.73,258.04 367.35,257.83 367.08,257.49 366.91,257.02 366.86,256.42 356.46,256.42 356.24,258.15 355.96,258.76 355.57,259.19 355.07,259.45 354.46,259.54 354.54,269.94 355.83,270.15 356.30,270.43 356.65,270.81 356.88,271.31">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100111100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J11" type="priority" x="369.81" y="373.92" incLanes="J21_J11_0 J21_J11_1 J10_J11_0 J10_J11_1 J01_J11_0 J01_J11_1 J12_J11_0 J12_J11_1 :J11_w1_0 :J11_w2_0 :J11_w3_0 :J11_w0_0" intLanes=":J11_12_0 :J11_1_0 :J11_13_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_14_0 :J11_7_0 :J11_15_0 :J11_9_0 :J11_10_0 :J11_11_0 :J11_c0_0 :J11_c1_0 :J11_c2_0 :J11_c3_0" shape="376.74,379.64 377.50,369.27 375.90,368.88 375.33,368.49 374.89,367.97 374.61,367.33 374.47,366.55 364.10,367.33 363.84,368.47 363.44,368.91 362.86,369.26 362.10,369.51 361.15,369.68 362.33,380.01 363.43,380.10 363.80,380.34 364.06,380.69 364.20,381.17 364.22,381.78 374.61,382.28 374.91,380.75 375.21,380.23 375.62,379.87 376.13,379.68">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110011110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J12" type="priority_stop" x="360.31" y="570.49" incLanes="J13_J12_0 J13_J12_1 J22_J12_0 J22_J12_1 J22_J12_2 J11_J12_0 J11_J12_1 J02_J12_0 J02_J12_1 J02_J12_2 :J12_w1_0 :J12_w2_0 :J12_w3_0 :J12_w0_0" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_14_0 :J12_4_0 :J12_4_1 :J12_15_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_16_0 :J12_11_0 :J12_11_1 :J12_17_0 :J12_c0_0 :J12_c1_0 :J12_c2_0 :J12_c3_0" shape="357.62,582.91 367.80,580.76 367.79,579.67 367.99,579.28 368.32,579.01 368.78,578.84 369.38,578.78 369.17,561.98 367.39,561.56 366.78,561.02 366.37,560.25 366.15,559.27 366.12,558.06 355.73,557.55 355.47,558.58 355.19,558.87 354.82,559.00 354.35,558.98 353.78,558.81 347.50,574.39 350.31,575.64 352.67,576.96 354.58,578.35 356.04,579.80 357.05,581.32">
        <request index="0"  response="100000000000110000" foes="100100000000110000" cont="0"/>
        <request index="1"  response="000011110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001011100101110000" foes="001111100101110000" cont="0"/>
        <request index="3"  response="000100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="000000000000000000" foes="101010001100000111" cont="0"/>
        <request index="5"  response="000000000000000000" foes="101010001100000111" cont="0"/>
        <request index="6"  response="010001110000000000" foes="011001111100000110" cont="1"/>
        <request index="7"  response="001001100000000000" foes="011001100000000000" cont="0"/>
        <request index="8"  response="000011100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="100011100001110010" foes="110011100001110010" cont="0"/>
        <request index="10" response="010000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="000000000000000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="000000000000000000" foes="101000001111000110" cont="0"/>
        <request index="13" response="000100000000111000" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000100000111" foes="000010000100001111" cont="0"/>
        <request index="15" response="000001100001111000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000001110000010" foes="000000011111000010" cont="0"/>
        <request index="17" response="000011110000110000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J13" type="allway_stop" x="395.13" y="735.16" incLanes="N1_J13_0 N1_J13_1 J23_J13_0 J23_J13_1 J12_J13_0 J12_J13_1 J03_J13_0 J03_J13_1 :J13_w1_0 :J13_w2_0 :J13_w3_0 :J13_w0_0" intLanes=":J13_0_0 :J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_5_0 :J13_6_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_c0_0 :J13_c1_0 :J13_c2_0 :J13_c3_0" shape="389.93,741.89 400.33,741.89 400.67,740.37 401.10,739.77 401.70,739.27 402.46,738.88 403.40,738.59 401.07,728.46 399.90,728.30 399.41,727.87 398.99,727.21 398.63,726.32 398.34,725.20 388.16,727.35 388.17,728.42 387.98,728.77 387.65,729.01 387.18,729.12 386.59,729.12 385.60,739.47 388.00,739.93 388.85,740.28 389.45,740.73 389.81,741.26">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110111" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J20" type="allway_stop" x="564.17" y="226.70" incLanes="E0_J20_0 E0_J20_1 S2_J20_0 S2_J20_1 S2_J20_2 J10_J20_0 J10_J20_1 J21_J20_0 J21_J20_1 J21_J20_2 :J20_w1_0 :J20_w2_0 :J20_w3_0 :J20_w0_0" intLanes=":J20_0_0 :J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_6_0 :J20_7_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_11_0 :J20_11_1 :J20_13_0 :J20_c0_0 :J20_c1_0 :J20_c2_0 :J20_c3_0" shape="574.57,231.90 574.57,221.50 573.46,221.28 573.07,221.00 572.79,220.61 572.63,220.11 572.57,219.50 555.77,219.50 555.27,221.53 554.63,222.33 553.75,222.98 552.62,223.48 551.23,223.84 553.15,234.06 554.22,234.08 554.58,234.28 554.81,234.62 554.93,235.08 554.93,235.68 571.67,237.18 572.20,234.25 572.63,233.22 573.17,232.49 573.81,232.05">
        <request index="0"  response="100000000000110000" foes="100100000000110000" cont="0"/>
        <request index="1"  response="000011111001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001011100101110000" foes="001111100101110000" cont="0"/>
        <request index="3"  response="000110000100000000" foes="001110000100000000" cont="0"/>
        <request index="4"  response="000010001100000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="000010001100000111" foes="101010001100000111" cont="0"/>
        <request index="6"  response="010001111100000110" foes="011001111100000110" cont="0"/>
        <request index="7"  response="001001100000000000" foes="011001100000000000" cont="0"/>
        <request index="8"  response="000011100001111100" foes="010111100001111100" cont="0"/>
        <request index="9"  response="100011100001110010" foes="110011100001110010" cont="0"/>
        <request index="10" response="010000000001000010" foes="110000000001000010" cont="0"/>
        <request index="11" response="000000001111000110" foes="101000001111000110" cont="0"/>
        <request index="12" response="000000001111000110" foes="101000001111000110" cont="0"/>
        <request index="13" response="000100001100111110" foes="100100001100111110" cont="0"/>
        <request index="14" response="000000000100000111" foes="000010000100001111" cont="0"/>
        <request index="15" response="000001100001111000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000001110000010" foes="000000011111000010" cont="0"/>
        <request index="17" response="000011110000110000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J21" type="traffic_light" x="549.82" y="387.16" incLanes="E1_J21_0 E1_J21_1 J20_J21_0 J20_J21_1 J20_J21_2 J11_J21_0 J11_J21_1 J22_J21_0 J22_J21_1 J22_J21_2 :J21_w1_0 :J21_w2_0 :J21_w3_0 :J21_w0_0" intLanes=":J21_14_0 :J21_1_0 :J21_15_0 :J21_16_0 :J21_4_0 :J21_4_1 :J21_17_0 :J21_18_0 :J21_8_0 :J21_19_0 :J21_20_0 :J21_11_0 :J21_11_1 :J21_21_0 :J21_c0_0 :J21_c1_0 :J21_c2_0 :J21_c3_0" shape="560.72,392.36 560.72,381.96 559.63,381.74 559.26,381.46 559.02,381.07 558.90,380.58 558.90,379.97 542.16,378.47 541.80,380.06 541.47,380.60 541.04,380.98 540.52,381.18 539.90,381.22 539.14,391.59 540.24,391.89 540.61,392.20 540.86,392.61 541.00,393.12 541.02,393.73 557.79,394.72 558.18,393.41 558.59,392.95 559.15,392.62 559.86,392.43">
        <request index="0"  response="100100000000000000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010110010001000000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001110000101000000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000100000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000001100000111" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001100000111" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111100000110" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010110000001001000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110010000001000010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000010" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001110000110" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001110000110" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001100111110" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="539.17" y="568.21" incLanes="J23_J22_0 J23_J22_1 J23_J22_2 E2_J22_0 E2_J22_1 E2_J22_2 J21_J22_0 J21_J22_1 J21_J22_2 J12_J22_0 J12_J22_1 J12_J22_2 :J22_w1_0 :J22_w2_0 :J22_w3_0 :J22_w0_0" intLanes=":J22_16_0 :J22_1_0 :J22_1_1 :J22_17_0 :J22_18_0 :J22_5_0 :J22_5_1 :J22_19_0 :J22_20_0 :J22_9_0 :J22_9_1 :J22_21_0 :J22_22_0 :J22_13_0 :J22_13_1 :J22_23_0 :J22_c0_0 :J22_c1_0 :J22_c2_0 :J22_c3_0" shape="531.89,580.21 548.61,578.60 548.73,577.49 548.97,577.11 549.33,576.83 549.81,576.67 550.42,576.61 550.42,559.81 549.13,559.59 548.69,559.31 548.39,558.92 548.23,558.42 548.20,557.81 531.43,556.83 531.10,558.54 530.79,559.15 530.38,559.58 529.86,559.84 529.24,559.94 529.46,576.73 530.66,577.11 531.11,577.59 531.47,578.27 531.73,579.14">
        <request index="0"  response="10010000000001100000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111110011011100000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000000000001001" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000100000001000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110100000001000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100110000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01011110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001110000011100110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000100100000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000100000001000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000100001101000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J23" type="traffic_light" x="551.80" y="699.15" incLanes="N2_J23_0 N2_J23_1 N2_J23_2 E3_J23_0 E3_J23_1 J22_J23_0 J22_J23_1 J22_J23_2 J13_J23_0 J13_J23_1 :J23_w1_0 :J23_w2_0 :J23_w3_0 :J23_w0_0" intLanes=":J23_14_0 :J23_1_0 :J23_1_1 :J23_15_0 :J23_16_0 :J23_5_0 :J23_17_0 :J23_18_0 :J23_8_0 :J23_8_1 :J23_19_0 :J23_20_0 :J23_12_0 :J23_21_0 :J23_c0_0 :J23_c1_0 :J23_c2_0 :J23_c3_0" shape="543.40,708.42 560.20,708.42 560.42,706.16 560.70,705.37 561.09,704.80 561.59,704.46 562.20,704.35 562.20,693.95 560.81,693.73 560.31,693.45 559.93,693.07 559.67,692.57 559.55,691.96 542.82,693.57 542.51,694.93 542.01,695.49 541.27,695.98 540.31,696.39 539.12,696.73 541.45,706.86 542.53,706.84 542.91,707.03 543.18,707.35 543.35,707.82">
        <request index="0"  response="100100000000100000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010111100001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010111100001100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001111001111100000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100000000000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000010000001001" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001010000001000" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011001000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010111000001110000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010111000001110000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110011000001100111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000000" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000010010001000" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100010000101000" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="N0" type="dead_end" x="243.55" y="840.68" incLanes="J03_N0_0 J03_N0_1" intLanes="" shape="243.55,840.68 248.75,840.68 243.55,840.68"/>
    <junction id="N1" type="dead_end" x="395.13" y="855.16" incLanes="J13_N1_0 J13_N1_1" intLanes="" shape="395.13,855.16 400.33,855.16 395.13,855.16"/>
    <junction id="N2" type="dead_end" x="551.80" y="819.15" incLanes="J23_N2_0 J23_N2_1 J23_N2_2" intLanes="" shape="551.80,819.15 560.20,819.15 551.80,819.15"/>
    <junction id="S0" type="dead_end" x="264.63" y="145.39" incLanes="J00_S0_0 J00_S0_1" intLanes="" shape="264.63,145.39 259.43,145.39 264.63,145.39"/>
    <junction id="S1" type="dead_end" x="361.66" y="144.69" incLanes="J10_S1_0 J10_S1_1" intLanes="" shape="361.66,144.69 356.46,144.69 361.66,144.69"/>
    <junction id="S2" type="dead_end" x="564.17" y="106.70" incLanes="J20_S2_0 J20_S2_1 J20_S2_2" intLanes="" shape="564.17,106.70 555.77,106.70 564.17,106.70"/>
    <junction id="W0" type="dead_end" x="144.63" y="265.39" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="144.63,265.39 144.63,270.59 144.63,265.39"/>
    <junction id="W1" type="dead_end" x="130.62" y="387.54" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="130.62,387.54 130.62,392.74 130.62,387.54"/>
    <junction id="W2" type="dead_end" x="116.80" y="520.77" incLanes="J02_W2_0 J02_W2_1 J02_W2_2" intLanes="" shape="116.80,520.77 116.80,529.17 116.80,520.77"/>
    <junction id="W3" type="dead_end" x="123.55" y="720.68" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="123.55,720.68 123.55,725.88 123.55,720.68"/>

    <junction id=":J00_12_0" type="internal" x="266.72" y="269.49" incLanes=":J00_0_0" intLanes=":J00_4_0 :J00_8_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J00_13_0" type="internal" x="267.84" y="266.31" incLanes=":J00_2_0 W0_J00_1" intLanes=":J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_10_0 :J00_11_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_14_0" type="internal" x="267.85" y="262.49" incLanes=":J00_3_0" intLanes=":J00_7_0 :J00_11_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_15_0" type="internal" x="265.58" y="262.12" incLanes=":J00_5_0 J01_J00_1" intLanes=":J00_1_0 :J00_2_0 :J00_7_0 :J00_8_0 :J00_9_0 :J00_10_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_16_0" type="internal" x="261.62" y="262.15" incLanes=":J00_6_0" intLanes=":J00_2_0 :J00_10_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_17_0" type="internal" x="260.94" y="264.39" incLanes=":J00_8_0 J10_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_4_0 :J00_5_0 :J00_10_0 :J00_11_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_18_0" type="internal" x="260.80" y="268.26" incLanes=":J00_9_0" intLanes=":J00_1_0 :J00_5_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_19_0" type="internal" x="263.28" y="268.77" incLanes=":J00_11_0 S0_J00_1" intLanes=":J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_7_0 :J00_8_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J01_12_0" type="internal" x="252.87" y="391.56" incLanes=":J01_0_0" intLanes=":J01_4_0 :J01_8_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J01_13_0" type="internal" x="254.78" y="388.03" incLanes=":J01_2_0 W1_J01_1" intLanes=":J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_10_0 :J01_11_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_14_0" type="internal" x="254.81" y="384.21" incLanes=":J01_3_0" intLanes=":J01_7_0 :J01_11_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_15_0" type="internal" x="252.04" y="383.68" incLanes=":J01_5_0 J02_J01_1" intLanes=":J01_1_0 :J01_2_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_16_0" type="internal" x="248.74" y="382.75" incLanes=":J01_6_0" intLanes=":J01_2_0 :J01_10_0 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_17_0" type="internal" x="246.97" y="386.53" incLanes=":J01_8_0 J11_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_4_0 :J01_5_0 :J01_10_0 :J01_11_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_18_0" type="internal" x="246.85" y="390.41" incLanes=":J01_9_0" intLanes=":J01_1_0 :J01_5_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_19_0" type="internal" x="249.34" y="390.96" incLanes=":J01_11_0 J00_J01_1" intLanes=":J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_7_0 :J01_8_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J02_14_0" type="internal" x="233.88" y="527.58" incLanes=":J02_0_0" intLanes=":J02_4_0 :J02_4_1 :J02_9_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J02_15_0" type="internal" x="236.17" y="528.24" incLanes=":J02_2_0 J01_J02_1" intLanes=":J02_4_0 :J02_4_1 :J02_6_0 :J02_7_0 :J02_8_0 :J02_11_0 :J02_11_1 :J02_13_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_16_0" type="internal" x="239.80" y="530.16" incLanes=":J02_3_0" intLanes=":J02_8_0 :J02_13_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_17_0" type="internal" x="241.63" y="523.65" incLanes=":J02_6_0 W2_J02_1 W2_J02_2" intLanes=":J02_1_0 :J02_2_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_18_0" type="internal" x="245.56" y="518.84" incLanes=":J02_7_0" intLanes=":J02_2_0 :J02_11_0 :J02_11_1 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_19_0" type="internal" x="238.29" y="516.18" incLanes=":J02_9_0 J03_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_4_1 :J02_6_0 :J02_11_0 :J02_11_1 :J02_13_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_20_0" type="internal" x="234.37" y="514.67" incLanes=":J02_10_0" intLanes=":J02_1_0 :J02_6_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_21_0" type="internal" x="233.23" y="520.01" incLanes=":J02_13_0 J12_J02_1 J12_J02_2" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_8_0 :J02_9_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J10_12_0" type="internal" x="358.52" y="267.47" incLanes=":J10_0_0" intLanes=":J10_4_0 :J10_8_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J10_13_0" type="internal" x="361.07" y="267.61" incLanes=":J10_2_0 S1_J10_1" intLanes=":J10_4_0 :J10_5_0 :J10_6_0 :J10_7_0 :J10_10_0 :J10_11_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_14_0" type="internal" x="364.98" y="267.31" incLanes=":J10_3_0" intLanes=":J10_7_0 :J10_11_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_15_0" type="internal" x="365.70" y="264.92" incLanes=":J10_5_0 J00_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_16_0" type="internal" x="365.33" y="261.10" incLanes=":J10_6_0" intLanes=":J10_2_0 :J10_10_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_17_0" type="internal" x="362.71" y="260.74" incLanes=":J10_8_0 J11_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_5_0 :J10_10_0 :J10_11_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_18_0" type="internal" x="359.17" y="260.42" incLanes=":J10_9_0" intLanes=":J10_1_0 :J10_5_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_19_0" type="internal" x="358.49" y="263.73" incLanes=":J10_11_0 J20_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_7_0 :J10_8_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J11_12_0" type="internal" x="372.19" y="378.16" incLanes=":J11_0_0" intLanes=":J11_4_0 :J11_8_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J11_13_0" type="internal" x="372.97" y="375.13" incLanes=":J11_2_0 J01_J11_1" intLanes=":J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_10_0 :J11_11_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_14_0" type="internal" x="366.46" y="371.16" incLanes=":J11_6_0" intLanes=":J11_2_0 :J11_10_0 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_15_0" type="internal" x="365.88" y="373.38" incLanes=":J11_8_0 J21_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_5_0 :J11_10_0 :J11_11_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J12_14_0" type="internal" x="364.67" y="577.33" incLanes=":J12_3_0" intLanes=":J12_8_0 :J12_13_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_15_0" type="internal" x="365.21" y="571.23" incLanes=":J12_6_0 J02_J12_1 J02_J12_2" intLanes=":J12_1_0 :J12_2_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_16_0" type="internal" x="357.97" y="561.67" incLanes=":J12_10_0" intLanes=":J12_1_0 :J12_6_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_17_0" type="internal" x="355.98" y="567.72" incLanes=":J12_13_0 J22_J12_1 J22_J12_2" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_8_0 :J12_9_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J21_14_0" type="internal" x="555.72" y="390.59" incLanes=":J21_0_0" intLanes=":J21_4_0 :J21_4_1 :J21_9_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J21_15_0" type="internal" x="554.69" y="387.89" incLanes=":J21_2_0 J11_J21_1" intLanes=":J21_4_0 :J21_4_1 :J21_6_0 :J21_7_0 :J21_8_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_16_0" type="internal" x="556.72" y="384.28" incLanes=":J21_3_0" intLanes=":J21_8_0 :J21_13_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_17_0" type="internal" x="551.13" y="383.02" incLanes=":J21_6_0 J22_J21_1 J22_J21_2" intLanes=":J21_1_0 :J21_2_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_11_0 :J21_11_1 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_18_0" type="internal" x="544.45" y="382.69" incLanes=":J21_7_0" intLanes=":J21_2_0 :J21_11_0 :J21_11_1 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_19_0" type="internal" x="544.59" y="385.69" incLanes=":J21_9_0 E1_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_20_0" type="internal" x="543.30" y="389.57" incLanes=":J21_10_0" intLanes=":J21_1_0 :J21_6_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_21_0" type="internal" x="548.76" y="390.53" incLanes=":J21_13_0 J20_J21_1 J20_J21_2" intLanes=":J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_8_0 :J21_9_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J22_16_0" type="internal" x="533.43" y="574.65" incLanes=":J22_0_0" intLanes=":J22_5_0 :J22_5_1 :J22_11_0 :J22_c0_0 :J22_c3_0"/>
    <junction id=":J22_17_0" type="internal" x="538.90" y="574.47" incLanes=":J22_3_0 J21_J22_1 J21_J22_2" intLanes=":J22_5_0 :J22_5_1 :J22_7_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_13_0 :J22_13_1 :J22_15_0 :J22_c0_0 :J22_c1_0"/>
    <junction id=":J22_18_0" type="internal" x="545.91" y="574.84" incLanes=":J22_4_0" intLanes=":J22_9_0 :J22_9_1 :J22_15_0 :J22_c0_0 :J22_c1_0"/>
    <junction id=":J22_19_0" type="internal" x="545.56" y="569.13" incLanes=":J22_7_0 J12_J22_1 J12_J22_2" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_9_0 :J22_9_1 :J22_11_0 :J22_12_0 :J22_13_0 :J22_13_1 :J22_c1_0 :J22_c2_0"/>
    <junction id=":J22_20_0" type="internal" x="546.42" y="562.27" incLanes=":J22_8_0" intLanes=":J22_3_0 :J22_13_0 :J22_13_1 :J22_c1_0 :J22_c2_0"/>
    <junction id=":J22_21_0" type="internal" x="540.42" y="562.66" incLanes=":J22_11_0 J23_J22_1 J23_J22_2" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_5_0 :J22_5_1 :J22_7_0 :J22_13_0 :J22_13_1 :J22_15_0 :J22_c2_0 :J22_c3_0"/>
    <junction id=":J22_22_0" type="internal" x="533.90" y="560.98" incLanes=":J22_12_0" intLanes=":J22_1_0 :J22_1_1 :J22_7_0 :J22_c2_0 :J22_c3_0"/>
    <junction id=":J22_23_0" type="internal" x="534.03" y="567.42" incLanes=":J22_15_0 E2_J22_1 E2_J22_2" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_9_0 :J22_9_1 :J22_11_0 :J22_c0_0 :J22_c3_0"/>
    <junction id=":J23_14_0" type="internal" x="544.82" y="703.66" incLanes=":J23_0_0" intLanes=":J23_5_0 :J23_10_0 :J23_c0_0 :J23_c3_0"/>
    <junction id=":J23_15_0" type="internal" x="550.92" y="703.86" incLanes=":J23_3_0 J22_J23_1 J22_J23_2" intLanes=":J23_5_0 :J23_6_0 :J23_7_0 :J23_8_0 :J23_8_1 :J23_12_0 :J23_13_0 :J23_c0_0 :J23_c1_0"/>
    <junction id=":J23_16_0" type="internal" x="557.23" y="704.42" incLanes=":J23_4_0" intLanes=":J23_8_0 :J23_8_1 :J23_13_0 :J23_c0_0 :J23_c1_0"/>
    <junction id=":J23_17_0" type="internal" x="556.72" y="700.17" incLanes=":J23_6_0 J13_J23_1" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_8_0 :J23_8_1 :J23_10_0 :J23_11_0 :J23_12_0 :J23_c1_0 :J23_c2_0"/>
    <junction id=":J23_18_0" type="internal" x="558.20" y="696.46" incLanes=":J23_7_0" intLanes=":J23_3_0 :J23_12_0 :J23_c1_0 :J23_c2_0"/>
    <junction id=":J23_19_0" type="internal" x="552.34" y="695.88" incLanes=":J23_10_0 N2_J23_1 N2_J23_2" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_5_0 :J23_6_0 :J23_12_0 :J23_13_0 :J23_c2_0 :J23_c3_0"/>
    <junction id=":J23_20_0" type="internal" x="545.23" y="697.36" incLanes=":J23_11_0" intLanes=":J23_1_0 :J23_1_1 :J23_6_0 :J23_c2_0 :J23_c3_0"/>
    <junction id=":J23_21_0" type="internal" x="545.82" y="699.59" incLanes=":J23_13_0 E3_J23_1" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_4_0 :J23_5_0 :J23_8_0 :J23_8_1 :J23_10_0 :J23_c0_0 :J23_c3_0"/>

    <connection from="E0_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_0_0" dir="r" state="w"/>
    <connection from="E0_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_1_0" dir="s" state="w"/>
    <connection from="E0_J20" to="J20_S2" fromLane="1" toLane="2" via=":J20_2_0" dir="l" state="w"/>
    <connection from="E1_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_0_0" tl="J21" linkIndex="0" dir="r" state="o"/>
    <connection from="E1_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_1_0" tl="J21" linkIndex="1" dir="s" state="o"/>
    <connection from="E1_J21" to="J21_J20" fromLane="1" toLane="2" via=":J21_2_0" tl="J21" linkIndex="2" dir="l" state="o"/>
    <connection from="E2_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_4_0" tl="J22" linkIndex="4" dir="r" state="o"/>
    <connection from="E2_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_5_0" tl="J22" linkIndex="5" dir="s" state="o"/>
    <connection from="E2_J22" to="J22_J12" fromLane="2" toLane="2" via=":J22_5_1" tl="J22" linkIndex="6" dir="s" state="o"/>
    <connection from="E2_J22" to="J22_J21" fromLane="2" toLane="2" via=":J22_7_0" tl="J22" linkIndex="7" dir="l" state="o"/>
    <connection from="E3_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_4_0" tl="J23" linkIndex="4" dir="r" state="o"/>
    <connection from="E3_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_5_0" tl="J23" linkIndex="5" dir="s" state="o"/>
    <connection from="E3_J23" to="J23_J22" fromLane="1" toLane="2" via=":J23_6_0" tl="J23" linkIndex="6" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_3_0" tl="J01" linkIndex="3" dir="r" state="o"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_4_0" tl="J01" linkIndex="4" dir="s" state="o"/>
    <connection from="J00_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_5_0" tl="J01" linkIndex="5" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_9_0" tl="J10" linkIndex="9" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_10_0" tl="J10" linkIndex="10" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_9_0" tl="J00" linkIndex="9" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_10_0" tl="J00" linkIndex="10" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_11_0" tl="J00" linkIndex="11" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_7_0" tl="J02" linkIndex="7" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_8_0" tl="J02" linkIndex="8" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="1" toLane="2" via=":J02_9_0" tl="J02" linkIndex="9" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_6_0" dir="r" state="m"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_7_0" dir="s" state="M"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_8_0" dir="l" state="m"/>
    <connection from="J02_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_9_0" tl="J01" linkIndex="9" dir="r" state="o"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_10_0" tl="J01" linkIndex="10" dir="s" state="o"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_11_0" tl="J01" linkIndex="11" dir="l" state="o"/>
    <connection from="J02_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_6_0" dir="r" state="w"/>
    <connection from="J02_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_7_0" dir="s" state="w"/>
    <connection from="J02_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_8_0" dir="l" state="w"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_10_0" dir="r" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_11_0" dir="s" state="M"/>
    <connection from="J02_J12" to="J12_J22" fromLane="2" toLane="2" via=":J12_11_1" dir="s" state="M"/>
    <connection from="J02_J12" to="J12_J13" fromLane="2" toLane="1" via=":J12_13_0" dir="l" state="m"/>
    <connection from="J03_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_J12" fromLane="1" toLane="2" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_9_0" dir="r" state="w"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_10_0" dir="s" state="w"/>
    <connection from="J03_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_11_0" dir="l" state="w"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_2_0" tl="J00" linkIndex="2" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_3_0" dir="r" state="m"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_4_0" dir="s" state="m"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_5_0" dir="l" state="m"/>
    <connection from="J10_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_7_0" dir="r" state="w"/>
    <connection from="J10_J20" to="J20_E0" fromLane="1" toLane="1" via=":J20_8_0" dir="s" state="w"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="2" via=":J20_9_0" dir="l" state="w"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_2_0" tl="J01" linkIndex="2" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_2_0" tl="J10" linkIndex="2" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_7_0" dir="r" state="s"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_8_0" dir="s" state="s"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="2" via=":J12_9_0" dir="l" state="s"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_7_0" tl="J21" linkIndex="7" dir="r" state="o"/>
    <connection from="J11_J21" to="J21_E1" fromLane="1" toLane="1" via=":J21_8_0" tl="J21" linkIndex="8" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="2" via=":J21_9_0" tl="J21" linkIndex="9" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="2" toLane="2" via=":J02_4_1" tl="J02" linkIndex="5" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_J01" fromLane="2" toLane="1" via=":J02_6_0" tl="J02" linkIndex="6" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_9_0" dir="r" state="m"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_10_0" dir="s" state="m"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_11_0" dir="l" state="m"/>
    <connection from="J12_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_6_0" dir="r" state="w"/>
    <connection from="J12_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_7_0" dir="s" state="w"/>
    <connection from="J12_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_8_0" dir="l" state="w"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_12_0" tl="J22" linkIndex="12" dir="r" state="o"/>
    <connection from="J12_J22" to="J22_E2" fromLane="1" toLane="1" via=":J22_13_0" tl="J22" linkIndex="13" dir="s" state="o"/>
    <connection from="J12_J22" to="J22_E2" fromLane="2" toLane="2" via=":J22_13_1" tl="J22" linkIndex="14" dir="s" state="o"/>
    <connection from="J12_J22" to="J22_J23" fromLane="2" toLane="2" via=":J22_15_0" tl="J22" linkIndex="15" dir="l" state="o"/>
    <connection from="J13_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_3_0" dir="r" state="w"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_4_0" dir="s" state="w"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_5_0" dir="l" state="w"/>
    <connection from="J13_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_0_0" dir="r" state="s"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_1_0" dir="s" state="s"/>
    <connection from="J13_J12" to="J12_J22" fromLane="1" toLane="2" via=":J12_2_0" dir="l" state="s"/>
    <connection from="J13_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_11_0" tl="J23" linkIndex="11" dir="r" state="o"/>
    <connection from="J13_J23" to="J23_E3" fromLane="1" toLane="1" via=":J23_12_0" tl="J23" linkIndex="12" dir="s" state="o"/>
    <connection from="J13_J23" to="J23_N2" fromLane="1" toLane="2" via=":J23_13_0" tl="J23" linkIndex="13" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_3_0" tl="J10" linkIndex="3" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_4_0" tl="J10" linkIndex="4" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_5_0" tl="J10" linkIndex="5" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_E1" fromLane="1" toLane="1" via=":J21_3_0" tl="J21" linkIndex="3" dir="r" state="o"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_4_0" tl="J21" linkIndex="4" dir="s" state="o"/>
    <connection from="J20_J21" to="J21_J22" fromLane="2" toLane="2" via=":J21_4_1" tl="J21" linkIndex="5" dir="s" state="o"/>
    <connection from="J20_J21" to="J21_J11" fromLane="2" toLane="1" via=":J21_6_0" tl="J21" linkIndex="6" dir="l" state="o"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_0_0" dir="r" state="m"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_1_0" dir="s" state="M"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_2_0" dir="l" state="m"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_10_0" dir="r" state="w"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_11_0" dir="s" state="w"/>
    <connection from="J21_J20" to="J20_S2" fromLane="2" toLane="2" via=":J20_11_1" dir="s" state="w"/>
    <connection from="J21_J20" to="J20_E0" fromLane="2" toLane="1" via=":J20_13_0" dir="l" state="w"/>
    <connection from="J21_J22" to="J22_E2" fromLane="1" toLane="1" via=":J22_8_0" tl="J22" linkIndex="8" dir="r" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_9_0" tl="J22" linkIndex="9" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="2" toLane="2" via=":J22_9_1" tl="J22" linkIndex="10" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J12" fromLane="2" toLane="2" via=":J22_11_0" tl="J22" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_3_0" dir="r" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_4_0" dir="s" state="M"/>
    <connection from="J22_J12" to="J12_J02" fromLane="2" toLane="2" via=":J12_4_1" dir="s" state="M"/>
    <connection from="J22_J12" to="J12_J11" fromLane="2" toLane="1" via=":J12_6_0" dir="l" state="m"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_10_0" tl="J21" linkIndex="10" dir="r" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_11_0" tl="J21" linkIndex="11" dir="s" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="2" toLane="2" via=":J21_11_1" tl="J21" linkIndex="12" dir="s" state="o"/>
    <connection from="J22_J21" to="J21_E1" fromLane="2" toLane="1" via=":J21_13_0" tl="J21" linkIndex="13" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_E3" fromLane="1" toLane="1" via=":J23_7_0" tl="J23" linkIndex="7" dir="r" state="o"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_8_0" tl="J23" linkIndex="8" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_N2" fromLane="2" toLane="2" via=":J23_8_1" tl="J23" linkIndex="9" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_J13" fromLane="2" toLane="1" via=":J23_10_0" tl="J23" linkIndex="10" dir="l" state="o"/>
    <connection from="J23_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_3_0" dir="r" state="w"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_4_0" dir="s" state="w"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_5_0" dir="l" state="w"/>
    <connection from="J23_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="o"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="o"/>
    <connection from="J23_J22" to="J22_J21" fromLane="2" toLane="2" via=":J22_1_1" tl="J22" linkIndex="2" dir="s" state="o"/>
    <connection from="J23_J22" to="J22_E2" fromLane="2" toLane="2" via=":J22_3_0" tl="J22" linkIndex="3" dir="l" state="o"/>
    <connection from="N0_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_0_0" dir="r" state="w"/>
    <connection from="N0_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_1_0" dir="s" state="w"/>
    <connection from="N0_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_2_0" dir="l" state="w"/>
    <connection from="N1_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_0_0" dir="r" state="w"/>
    <connection from="N1_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_1_0" dir="s" state="w"/>
    <connection from="N1_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_2_0" dir="l" state="w"/>
    <connection from="N2_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J23" to="J23_J22" fromLane="2" toLane="2" via=":J23_1_1" tl="J23" linkIndex="2" dir="s" state="o"/>
    <connection from="N2_J23" to="J23_E3" fromLane="2" toLane="1" via=":J23_3_0" tl="J23" linkIndex="3" dir="l" state="o"/>
    <connection from="S0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_3_0" tl="J00" linkIndex="3" dir="r" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_4_0" tl="J00" linkIndex="4" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_6_0" tl="J10" linkIndex="6" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_7_0" tl="J10" linkIndex="7" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_8_0" tl="J10" linkIndex="8" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_E0" fromLane="1" toLane="1" via=":J20_3_0" dir="r" state="w"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_4_0" dir="s" state="w"/>
    <connection from="S2_J20" to="J20_J21" fromLane="2" toLane="2" via=":J20_4_1" dir="s" state="w"/>
    <connection from="S2_J20" to="J20_J10" fromLane="2" toLane="1" via=":J20_6_0" dir="l" state="w"/>
    <connection from="W0_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_6_0" tl="J00" linkIndex="6" dir="r" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_7_0" tl="J00" linkIndex="7" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_8_0" tl="J00" linkIndex="8" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_6_0" tl="J01" linkIndex="6" dir="r" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_7_0" tl="J01" linkIndex="7" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_8_0" tl="J01" linkIndex="8" dir="l" state="o"/>
    <connection from="W2_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_10_0" tl="J02" linkIndex="10" dir="r" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_11_0" tl="J02" linkIndex="11" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="2" toLane="2" via=":J02_11_1" tl="J02" linkIndex="12" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_J03" fromLane="2" toLane="1" via=":J02_13_0" tl="J02" linkIndex="13" dir="l" state="o"/>
    <connection from="W3_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_9_0" dir="r" state="w"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_10_0" dir="s" state="w"/>
    <connection from="W3_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_11_0" dir="l" state="w"/>

    <connection from=":J00_0" to="J00_J01" fromLane="0" toLane="1" via=":J00_12_0" dir="r" state="m"/>
    <connection from=":J00_12" to="J00_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_1" to="J00_W0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_S0" fromLane="0" toLane="1" via=":J00_13_0" dir="l" state="m"/>
    <connection from=":J00_13" to="J00_S0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_3" to="J00_J10" fromLane="0" toLane="1" via=":J00_14_0" dir="r" state="m"/>
    <connection from=":J00_14" to="J00_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_4" to="J00_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_W0" fromLane="0" toLane="1" via=":J00_15_0" dir="l" state="m"/>
    <connection from=":J00_15" to="J00_W0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_6" to="J00_S0" fromLane="0" toLane="1" via=":J00_16_0" dir="r" state="m"/>
    <connection from=":J00_16" to="J00_S0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_7" to="J00_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_J01" fromLane="0" toLane="1" via=":J00_17_0" dir="l" state="m"/>
    <connection from=":J00_17" to="J00_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_9" to="J00_W0" fromLane="0" toLane="1" via=":J00_18_0" dir="r" state="m"/>
    <connection from=":J00_18" to="J00_W0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_10" to="J00_S0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J10" fromLane="0" toLane="1" via=":J00_19_0" dir="l" state="m"/>
    <connection from=":J00_19" to="J00_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_0" to="J01_J02" fromLane="0" toLane="1" via=":J01_12_0" dir="r" state="m"/>
    <connection from=":J01_12" to="J01_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_1" to="J01_W1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="0" toLane="1" via=":J01_13_0" dir="l" state="m"/>
    <connection from=":J01_13" to="J01_J00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="1" via=":J01_14_0" dir="r" state="m"/>
    <connection from=":J01_14" to="J01_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="0" toLane="1" via=":J01_15_0" dir="l" state="m"/>
    <connection from=":J01_15" to="J01_W1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_6" to="J01_J00" fromLane="0" toLane="1" via=":J01_16_0" dir="r" state="m"/>
    <connection from=":J01_16" to="J01_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_7" to="J01_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J02" fromLane="0" toLane="1" via=":J01_17_0" dir="l" state="m"/>
    <connection from=":J01_17" to="J01_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_9" to="J01_W1" fromLane="0" toLane="1" via=":J01_18_0" dir="r" state="m"/>
    <connection from=":J01_18" to="J01_W1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_10" to="J01_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J11" fromLane="0" toLane="1" via=":J01_19_0" dir="l" state="m"/>
    <connection from=":J01_19" to="J01_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="1" via=":J02_14_0" dir="r" state="m"/>
    <connection from=":J02_14" to="J02_W2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="2" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J02_3" to="J02_J03" fromLane="0" toLane="1" via=":J02_16_0" dir="r" state="m"/>
    <connection from=":J02_16" to="J02_J03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_4" to="J02_W2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J02_6" to="J02_J01" fromLane="0" toLane="1" via=":J02_17_0" dir="l" state="m"/>
    <connection from=":J02_17" to="J02_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_7" to="J02_J12" fromLane="0" toLane="1" via=":J02_18_0" dir="r" state="m"/>
    <connection from=":J02_18" to="J02_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_8" to="J02_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_9" to="J02_W2" fromLane="0" toLane="2" via=":J02_19_0" dir="l" state="m"/>
    <connection from=":J02_19" to="J02_W2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J02_10" to="J02_J01" fromLane="0" toLane="1" via=":J02_20_0" dir="r" state="m"/>
    <connection from=":J02_20" to="J02_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_11" to="J02_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J02_13" to="J02_J03" fromLane="0" toLane="1" via=":J02_21_0" dir="l" state="m"/>
    <connection from=":J02_21" to="J02_J03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_6" to="J03_J13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_7" to="J03_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_8" to="J03_W3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_9" to="J03_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_10" to="J03_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_N0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="1" via=":J10_12_0" dir="r" state="m"/>
    <connection from=":J10_12" to="J10_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_J20" fromLane="0" toLane="1" via=":J10_13_0" dir="l" state="m"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_3" to="J10_J11" fromLane="0" toLane="1" via=":J10_14_0" dir="r" state="m"/>
    <connection from=":J10_14" to="J10_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_4" to="J10_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_S1" fromLane="0" toLane="1" via=":J10_15_0" dir="l" state="m"/>
    <connection from=":J10_15" to="J10_S1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_6" to="J10_J20" fromLane="0" toLane="1" via=":J10_16_0" dir="r" state="m"/>
    <connection from=":J10_16" to="J10_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_7" to="J10_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_8" to="J10_J00" fromLane="0" toLane="1" via=":J10_17_0" dir="l" state="m"/>
    <connection from=":J10_17" to="J10_J00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_9" to="J10_S1" fromLane="0" toLane="1" via=":J10_18_0" dir="r" state="m"/>
    <connection from=":J10_18" to="J10_S1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_10" to="J10_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J11" fromLane="0" toLane="1" via=":J10_19_0" dir="l" state="m"/>
    <connection from=":J10_19" to="J10_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_0" to="J11_J12" fromLane="0" toLane="1" via=":J11_12_0" dir="r" state="m"/>
    <connection from=":J11_12" to="J11_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="0" toLane="1" via=":J11_13_0" dir="l" state="m"/>
    <connection from=":J11_13" to="J11_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_6" to="J11_J10" fromLane="0" toLane="1" via=":J11_14_0" dir="r" state="m"/>
    <connection from=":J11_14" to="J11_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="1" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_9" to="J11_J01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_10" to="J11_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J13" fromLane="0" toLane="1" via=":J12_14_0" dir="r" state="m"/>
    <connection from=":J12_14" to="J12_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_4" to="J12_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_4" to="J12_J02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_J11" fromLane="0" toLane="1" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_9" to="J12_J02" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J12_10" to="J12_J11" fromLane="0" toLane="1" via=":J12_16_0" dir="r" state="m"/>
    <connection from=":J12_16" to="J12_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J13" fromLane="0" toLane="1" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_N1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_5" to="J13_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_6" to="J13_J23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_7" to="J13_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_8" to="J13_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_9" to="J13_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_10" to="J13_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_N1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_S2" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J20_3" to="J20_E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_9" to="J20_J21" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J20_10" to="J20_J10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_11" to="J20_S2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_S2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J22" fromLane="0" toLane="1" via=":J21_14_0" dir="r" state="m"/>
    <connection from=":J21_14" to="J21_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_1" to="J21_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J20" fromLane="0" toLane="2" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_J20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J21_3" to="J21_E1" fromLane="0" toLane="1" via=":J21_16_0" dir="r" state="m"/>
    <connection from=":J21_16" to="J21_E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_4" to="J21_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_4" to="J21_J22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J21_6" to="J21_J11" fromLane="0" toLane="1" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_7" to="J21_J20" fromLane="0" toLane="1" via=":J21_18_0" dir="r" state="m"/>
    <connection from=":J21_18" to="J21_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_8" to="J21_E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_9" to="J21_J22" fromLane="0" toLane="2" via=":J21_19_0" dir="l" state="m"/>
    <connection from=":J21_19" to="J21_J22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J21_10" to="J21_J11" fromLane="0" toLane="1" via=":J21_20_0" dir="r" state="m"/>
    <connection from=":J21_20" to="J21_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_11" to="J21_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_J20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_E1" fromLane="0" toLane="1" via=":J21_21_0" dir="l" state="m"/>
    <connection from=":J21_21" to="J21_E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="1" via=":J22_16_0" dir="r" state="m"/>
    <connection from=":J22_16" to="J22_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_1" to="J22_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_1" to="J22_J21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J22_3" to="J22_E2" fromLane="0" toLane="2" via=":J22_17_0" dir="l" state="m"/>
    <connection from=":J22_17" to="J22_E2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J22_4" to="J22_J23" fromLane="0" toLane="1" via=":J22_18_0" dir="r" state="m"/>
    <connection from=":J22_18" to="J22_J23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_5" to="J22_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J22_7" to="J22_J21" fromLane="0" toLane="2" via=":J22_19_0" dir="l" state="m"/>
    <connection from=":J22_19" to="J22_J21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J22_8" to="J22_E2" fromLane="0" toLane="1" via=":J22_20_0" dir="r" state="m"/>
    <connection from=":J22_20" to="J22_E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_9" to="J22_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_9" to="J22_J23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_J12" fromLane="0" toLane="2" via=":J22_21_0" dir="l" state="m"/>
    <connection from=":J22_21" to="J22_J12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J22_12" to="J22_J21" fromLane="0" toLane="1" via=":J22_22_0" dir="r" state="m"/>
    <connection from=":J22_22" to="J22_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_13" to="J22_E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_13" to="J22_E2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J22_15" to="J22_J23" fromLane="0" toLane="2" via=":J22_23_0" dir="l" state="m"/>
    <connection from=":J22_23" to="J22_J23" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="1" via=":J23_14_0" dir="r" state="m"/>
    <connection from=":J23_14" to="J23_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_1" to="J23_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_1" to="J23_J22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J23_3" to="J23_E3" fromLane="0" toLane="1" via=":J23_15_0" dir="l" state="m"/>
    <connection from=":J23_15" to="J23_E3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J23_4" to="J23_N2" fromLane="0" toLane="1" via=":J23_16_0" dir="r" state="m"/>
    <connection from=":J23_16" to="J23_N2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_5" to="J23_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_6" to="J23_J22" fromLane="0" toLane="2" via=":J23_17_0" dir="l" state="m"/>
    <connection from=":J23_17" to="J23_J22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J23_7" to="J23_E3" fromLane="0" toLane="1" via=":J23_18_0" dir="r" state="m"/>
    <connection from=":J23_18" to="J23_E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_8" to="J23_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_8" to="J23_N2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J23_10" to="J23_J13" fromLane="0" toLane="1" via=":J23_19_0" dir="l" state="m"/>
    <connection from=":J23_19" to="J23_J13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J23_11" to="J23_J22" fromLane="0" toLane="1" via=":J23_20_0" dir="r" state="m"/>
    <connection from=":J23_20" to="J23_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_12" to="J23_E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_13" to="J23_N2" fromLane="0" toLane="2" via=":J23_21_0" dir="l" state="m"/>
    <connection from=":J23_21" to="J23_N2" fromLane="0" toLane="2" dir="l" state="m"/>

    <connection from=":E0_w0" to="E0_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to="E2_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c0" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c1" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c2" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c3" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w0" to=":J00_c3" fromLane="0" toLane="0" tl="J00" linkIndex="15" dir="s" state="M"/>
    <connection from=":J00_w0" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J00" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w1" to=":J00_c0" fromLane="0" toLane="0" tl="J00" linkIndex="12" dir="s" state="M"/>
    <connection from=":J00_w1" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S0_J00" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w2" to=":J00_c1" fromLane="0" toLane="0" tl="J00" linkIndex="13" dir="s" state="M"/>
    <connection from=":J00_w2" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W0_J00" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w3" to=":J00_c2" fromLane="0" toLane="0" tl="J00" linkIndex="14" dir="s" state="M"/>
    <connection from=":J00_w3" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J00" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c0" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c1" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c2" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c3" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w0" to=":J01_c3" fromLane="0" toLane="0" tl="J01" linkIndex="15" dir="s" state="M"/>
    <connection from=":J01_w0" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J01" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w1" to=":J01_c0" fromLane="0" toLane="0" tl="J01" linkIndex="12" dir="s" state="M"/>
    <connection from=":J01_w1" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J01" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w2" to=":J01_c1" fromLane="0" toLane="0" tl="J01" linkIndex="13" dir="s" state="M"/>
    <connection from=":J01_w2" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W1_J01" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w3" to=":J01_c2" fromLane="0" toLane="0" tl="J01" linkIndex="14" dir="s" state="M"/>
    <connection from=":J01_w3" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J01" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c0" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c1" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c2" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c3" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w0" to=":J02_c3" fromLane="0" toLane="0" tl="J02" linkIndex="17" dir="s" state="M"/>
    <connection from=":J02_w0" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_J02" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w1" to=":J02_c0" fromLane="0" toLane="0" tl="J02" linkIndex="14" dir="s" state="M"/>
    <connection from=":J02_w1" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J02" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w2" to=":J02_c1" fromLane="0" toLane="0" tl="J02" linkIndex="15" dir="s" state="M"/>
    <connection from=":J02_w2" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J02" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w3" to=":J02_c2" fromLane="0" toLane="0" tl="J02" linkIndex="16" dir="s" state="M"/>
    <connection from=":J02_w3" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2_J02" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c0" to=":J03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c1" to=":J03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c2" to=":J03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c3" to=":J03_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w0" to=":J03_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J03_w0" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N0_J03" to=":J03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w1" to=":J03_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J03_w1" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J03" to=":J03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w2" to=":J03_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J03_w2" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J03" to=":J03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w3" to=":J03_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J03_w3" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W3_J03" to=":J03_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c0" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c1" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c2" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c3" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w0" to=":J10_c3" fromLane="0" toLane="0" tl="J10" linkIndex="15" dir="s" state="M"/>
    <connection from=":J10_w0" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J10" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w1" to=":J10_c0" fromLane="0" toLane="0" tl="J10" linkIndex="12" dir="s" state="M"/>
    <connection from=":J10_w1" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J10" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w2" to=":J10_c1" fromLane="0" toLane="0" tl="J10" linkIndex="13" dir="s" state="M"/>
    <connection from=":J10_w2" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S1_J10" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w3" to=":J10_c2" fromLane="0" toLane="0" tl="J10" linkIndex="14" dir="s" state="M"/>
    <connection from=":J10_w3" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J10" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c0" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c1" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c2" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c3" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w0" to=":J11_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w0" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J11" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w1" to=":J11_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w1" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J11" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w2" to=":J11_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w2" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J11" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w3" to=":J11_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J11_w3" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J11" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c0" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c1" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c2" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c3" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w0" to=":J12_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w0" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J12" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w1" to=":J12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w1" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J12" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w2" to=":J12_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w2" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J12" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w3" to=":J12_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w3" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J12" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c0" to=":J13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c1" to=":J13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c2" to=":J13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c3" to=":J13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w0" to=":J13_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J13_w0" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N1_J13" to=":J13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w1" to=":J13_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J13_w1" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_J13" to=":J13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w2" to=":J13_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J13_w2" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J13" to=":J13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w3" to=":J13_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J13_w3" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_J13" to=":J13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c0" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c1" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c2" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c3" to=":J20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w0" to=":J20_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J20_w0" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0_J20" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w1" to=":J20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J20_w1" to="J20_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2_J20" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w2" to=":J20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J20_w2" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J20" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w3" to=":J20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J20_w3" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J20" to=":J20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c0" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c1" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c2" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c3" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w0" to=":J21_c3" fromLane="0" toLane="0" tl="J21" linkIndex="17" dir="s" state="M"/>
    <connection from=":J21_w0" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1_J21" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w1" to=":J21_c0" fromLane="0" toLane="0" tl="J21" linkIndex="14" dir="s" state="M"/>
    <connection from=":J21_w1" to="J21_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J21" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w2" to=":J21_c1" fromLane="0" toLane="0" tl="J21" linkIndex="15" dir="s" state="M"/>
    <connection from=":J21_w2" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J21" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w3" to=":J21_c2" fromLane="0" toLane="0" tl="J21" linkIndex="16" dir="s" state="M"/>
    <connection from=":J21_w3" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J21" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c0" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c1" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c2" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c3" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w0" to=":J22_c3" fromLane="0" toLane="0" tl="J22" linkIndex="19" dir="s" state="M"/>
    <connection from=":J22_w0" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_J22" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w1" to=":J22_c0" fromLane="0" toLane="0" tl="J22" linkIndex="16" dir="s" state="M"/>
    <connection from=":J22_w1" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2_J22" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w2" to=":J22_c1" fromLane="0" toLane="0" tl="J22" linkIndex="17" dir="s" state="M"/>
    <connection from=":J22_w2" to="J22_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J22" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w3" to=":J22_c2" fromLane="0" toLane="0" tl="J22" linkIndex="18" dir="s" state="M"/>
    <connection from=":J22_w3" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J22" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c0" to=":J23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c1" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c2" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c3" to=":J23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w0" to=":J23_c3" fromLane="0" toLane="0" tl="J23" linkIndex="17" dir="s" state="M"/>
    <connection from=":J23_w0" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2_J23" to=":J23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w1" to=":J23_c0" fromLane="0" toLane="0" tl="J23" linkIndex="14" dir="s" state="M"/>
    <connection from=":J23_w1" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3_J23" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w2" to=":J23_c1" fromLane="0" toLane="0" tl="J23" linkIndex="15" dir="s" state="M"/>
    <connection from=":J23_w2" to="J23_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J23" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w3" to=":J23_c2" fromLane="0" toLane="0" tl="J23" linkIndex="16" dir="s" state="M"/>
    <connection from=":J23_w3" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J23" to=":J23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N0_w0" to="N0_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_N0" to=":N0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N1_w0" to="N1_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_N1" to=":N1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N2_w0" to="N2_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_N2" to=":N2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S0_w0" to="S0_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_S0" to=":S0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S1_w0" to="S1_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_S1" to=":S1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":S2_w0" to="S2_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_S2" to=":S2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W0_w0" to="W0_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_W0" to=":W0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W1_w0" to="W1_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_W1" to=":W1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W2_w0" to="W2_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_W2" to=":W2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":W3_w0" to="W3_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_W3" to=":W3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
