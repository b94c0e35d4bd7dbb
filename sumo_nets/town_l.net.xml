<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=afbbe37b937420e7b46c88b145749473be25f3ac0ba039d82926beb295fc1d1c netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5 sidewalks.guess crossings.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="111.52,120.72,1543.44,1355.04" origBoundary="111.52,120.72,1543.44,1355.04" projParameter="!"/>

    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="1540.57,247.12 1540.57,249.12 1540.57,232.32 1540.57,234.32"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1511.83,586.63 1511.83,588.63 1511.83,578.23 1511.83,580.23"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1543.44,845.82 1543.44,847.82 1543.44,837.42 1543.44,839.42"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1529.92,1231.20 1529.92,1233.20 1529.92,1222.80 1529.92,1224.80"/>
    </edge>
    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="6.63" length="5.03" shape="253.09,256.47 250.66,256.78 248.88,257.84 248.61,258.27"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.53" shape="253.09,256.47 238.60,256.30"/>
        <lane id=":J00_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.53" shape="253.17,253.27 238.60,253.10"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" disallow="pedestrian" speed="8.73" length="3.48" shape="253.17,253.27 249.77,252.51"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" disallow="pedestrian" speed="6.63" length="4.23" shape="248.61,258.27 247.76,259.65 247.30,262.21"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" disallow="pedestrian" speed="8.73" length="13.28" shape="249.77,252.51 249.41,252.43 246.73,250.12 245.13,246.35 244.59,241.10"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" disallow="pedestrian" speed="6.57" length="4.78" shape="247.79,241.10 248.14,243.57 249.17,245.36 249.35,245.48"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.12" shape="247.79,241.10 247.30,262.21"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" disallow="pedestrian" speed="8.74" length="5.80" shape="247.79,241.10 247.22,246.35 247.00,246.82"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" disallow="pedestrian" speed="6.57" length="4.29" shape="249.35,245.48 250.90,246.46 253.32,246.87"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" disallow="pedestrian" speed="8.74" length="11.35" shape="247.00,246.82 245.49,250.10 242.62,252.35 238.60,253.10"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" disallow="pedestrian" speed="6.61" length="5.03" shape="238.60,246.70 241.22,246.35 243.09,245.30 243.22,245.10"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.69" shape="238.60,246.70 253.32,246.87"/>
        <lane id=":J00_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.69" shape="238.60,249.90 253.24,250.07"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" disallow="pedestrian" speed="8.63" length="3.91" shape="238.60,249.90 242.44,250.64"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" disallow="pedestrian" speed="6.61" length="4.32" shape="243.22,245.10 244.22,243.55 244.59,241.10"/>
    </edge>
    <edge id=":J00_19" function="internal">
        <lane id=":J00_19_0" index="0" disallow="pedestrian" speed="8.63" length="13.35" shape="242.44,250.64 242.62,250.67 245.41,252.98 246.97,256.83 247.30,262.21"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" disallow="pedestrian" speed="6.46" length="4.90" shape="244.10,262.06 243.86,259.54 242.86,257.74 242.60,257.58"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.97" shape="244.10,262.06 244.59,241.10"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" disallow="pedestrian" speed="8.77" length="5.38" shape="244.10,262.06 244.88,256.74"/>
    </edge>
    <edge id=":J00_20" function="internal">
        <lane id=":J00_20_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="242.60,257.58 241.10,256.66 238.60,256.30"/>
    </edge>
    <edge id=":J00_21" function="internal">
        <lane id=":J00_21_0" index="0" disallow="pedestrian" speed="8.77" length="11.59" shape="244.88,256.74 246.67,252.96 249.46,250.74 253.24,250.07"/>
    </edge>
    <edge id=":J00_c0" function="crossing" crossingEdges="J00_J10 J10_J00">
        <lane id=":J00_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.36,245.22 251.05,258.02" outlineShape="253.36,245.27 253.05,258.07 251.84,258.16 250.83,258.49 250.03,259.07 249.45,259.90 249.07,260.97 248.96,261.80 249.45,241.73 249.50,242.35 249.83,243.37 250.38,244.18 251.15,244.77 252.15,245.13"/>
    </edge>
    <edge id=":J00_c1" function="crossing" crossingEdges="J00_S0 S0_J00">
        <lane id=":J00_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="242.99,243.10 249.39,243.10" outlineShape="242.89,241.10 249.49,241.10 249.50,242.35 249.83,243.37 250.38,244.18 251.15,244.77 251.47,244.88 249.39,245.10 242.99,245.10 240.87,244.71 241.04,244.66 241.89,244.10 242.50,243.32 242.87,242.32"/>
    </edge>
    <edge id=":J00_c2" function="crossing" crossingEdges="J00_W0 W0_J00">
        <lane id=":J00_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="240.60,257.90 240.60,245.10" outlineShape="238.60,257.90 238.60,245.00 239.94,244.99 241.04,244.66 241.89,244.10 242.50,243.32 242.58,243.10 242.60,245.10 242.60,257.90 242.23,260.00 242.15,259.72 241.62,258.92 240.85,258.35 239.84,258.01"/>
    </edge>
    <edge id=":J00_c3" function="crossing" crossingEdges="J00_J01 J01_J00">
        <lane id=":J00_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="248.99,260.29 242.59,259.99" outlineShape="248.90,262.29 242.50,261.99 242.40,261.99 242.45,260.74 242.15,259.72 241.62,258.92 240.85,258.35 240.57,258.26 242.69,257.99 249.08,258.29 251.09,258.41 250.83,258.49 250.03,259.07 249.45,259.90 249.07,260.97"/>
    </edge>
    <edge id=":J00_w0" function="walkingarea">
        <lane id=":J00_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.46" width="4.00" shape="248.90,262.29 250.89,262.38 253.00,260.07 253.05,258.07 251.84,258.16 250.83,258.49 250.03,259.07 249.45,259.90 249.07,260.97"/>
    </edge>
    <edge id=":J00_w1" function="walkingarea">
        <lane id=":J00_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="253.36,245.27 253.41,243.27 251.39,241.10 249.39,241.10 249.50,242.35 249.83,243.37 250.38,244.18 251.15,244.77 252.15,245.13"/>
    </edge>
    <edge id=":J00_w2" function="walkingarea">
        <lane id=":J00_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.48" width="4.00" shape="242.99,241.10 240.99,241.10 238.60,243.10 238.60,245.10 239.94,244.99 241.04,244.66 241.89,244.10 242.50,243.32 242.87,242.32"/>
    </edge>
    <edge id=":J00_w3" function="walkingarea">
        <lane id=":J00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="238.60,257.90 238.60,259.90 240.50,261.90 242.50,261.99 242.45,260.74 242.15,259.72 241.62,258.92 240.85,258.35 239.84,258.01"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="6.84" length="5.27" shape="230.40,577.16 229.89,574.43 228.75,572.48 228.55,572.35"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.15" shape="230.40,577.16 230.13,572.67 230.02,569.59 230.07,566.51 230.26,562.02"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" disallow="pedestrian" speed="7.91" length="4.15" shape="230.40,577.16 230.74,573.02"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" disallow="pedestrian" speed="6.84" length="4.34" shape="228.55,572.35 226.97,571.31 224.55,570.92"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" disallow="pedestrian" speed="7.91" length="10.78" shape="230.74,573.02 232.34,570.12 235.21,568.46 239.33,568.03"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="6.40" length="5.09" shape="239.21,571.23 236.61,571.50 234.81,572.54 234.62,572.89"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.65" shape="239.21,571.23 224.55,570.92"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="8.11" length="4.13" shape="239.21,571.23 235.14,570.51"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="234.62,572.89 233.81,574.36 233.59,576.96"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" disallow="pedestrian" speed="8.11" length="10.53" shape="235.14,570.51 232.29,568.74 230.66,565.91 230.26,562.02"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="6.64" length="5.27" shape="233.45,562.17 233.72,564.64 234.79,566.44 235.38,566.80"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.81" shape="233.45,562.17 233.27,566.56 233.22,569.57 233.33,572.58 233.59,576.96"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" disallow="pedestrian" speed="8.11" length="4.10" shape="233.45,562.17 232.74,566.00 232.63,566.17"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" disallow="pedestrian" speed="6.64" length="4.21" shape="235.38,566.80 236.66,567.57 239.33,568.03"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" disallow="pedestrian" speed="8.11" length="9.99" shape="232.63,566.17 231.03,568.73 228.30,570.37 224.55,570.92"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" disallow="pedestrian" speed="6.64" length="4.86" shape="224.55,567.72 226.95,567.36 228.70,566.30 228.90,565.96"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.78" shape="224.55,567.72 239.33,568.03"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" disallow="pedestrian" speed="8.28" length="4.05" shape="224.55,567.72 228.30,568.30 228.52,568.44"/>
    </edge>
    <edge id=":J01_18" function="internal">
        <lane id=":J01_18_0" index="0" disallow="pedestrian" speed="6.64" length="4.24" shape="228.90,565.96 229.80,564.51 230.26,562.02"/>
    </edge>
    <edge id=":J01_19" function="internal">
        <lane id=":J01_19_0" index="0" disallow="pedestrian" speed="8.28" length="10.49" shape="228.52,568.44 231.05,570.03 232.82,572.92 233.59,576.96"/>
    </edge>
    <edge id=":J01_c0" function="crossing" crossingEdges="J01_J02 J02_J01">
        <lane id=":J01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="235.07,574.87 228.68,575.26" outlineShape="235.19,576.86 228.80,577.26 228.60,575.81 228.20,574.63 227.60,573.70 227.16,573.35 228.56,573.27 234.95,572.87 237.06,573.13 236.83,573.20 236.05,573.75 235.51,574.55 235.23,575.58"/>
    </edge>
    <edge id=":J01_c1" function="crossing" crossingEdges="J01_J11 J11_J01">
        <lane id=":J01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="237.40,566.35 237.14,572.75" outlineShape="239.40,566.43 239.14,572.83 239.14,572.93 239.14,572.83 237.86,572.89 236.83,573.20 236.05,573.75 235.51,574.55 235.45,574.77 235.15,572.67 235.40,566.27 235.47,564.52 236.04,565.29 236.90,565.89 238.02,566.26"/>
    </edge>
    <edge id=":J01_c2" function="crossing" crossingEdges="J01_J00 J00_J01">
        <lane id=":J01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="228.56,563.95 234.96,564.24" outlineShape="228.66,561.95 235.05,562.24 235.15,562.25 235.05,562.24 235.12,563.47 235.45,564.49 236.04,565.29 236.90,565.89 237.00,565.92 234.87,566.24 228.47,565.94 226.44,565.76 226.75,565.66 227.53,565.08 228.12,564.27 228.49,563.22"/>
    </edge>
    <edge id=":J01_c3" function="crossing" crossingEdges="J01_W1 W1_J01">
        <lane id=":J01_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.55,572.52 226.55,566.12" outlineShape="224.55,572.52 224.55,566.12 225.75,566.00 226.75,565.66 227.53,565.08 228.12,564.27 228.49,563.22 228.55,562.73 228.55,575.66 228.20,574.63 227.60,573.70 226.79,573.05 225.77,572.65"/>
    </edge>
    <edge id=":J01_w0" function="walkingarea">
        <lane id=":J01_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="224.55,572.52 224.55,574.52 226.81,577.38 228.80,577.26 228.60,575.81 228.20,574.63 227.60,573.70 226.79,573.05 225.77,572.65"/>
    </edge>
    <edge id=":J01_w1" function="walkingarea">
        <lane id=":J01_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="235.19,576.86 237.19,576.74 239.06,574.82 239.14,572.83 237.86,572.89 236.83,573.20 236.05,573.75 235.51,574.55 235.23,575.58"/>
    </edge>
    <edge id=":J01_w2" function="walkingarea">
        <lane id=":J01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.54" width="4.00" shape="239.40,566.43 239.48,564.43 237.05,562.33 235.05,562.24 235.12,563.47 235.45,564.49 236.04,565.29 236.90,565.89 238.02,566.26"/>
    </edge>
    <edge id=":J01_w3" function="walkingarea">
        <lane id=":J01_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="228.66,561.95 226.66,561.86 224.55,564.12 224.55,566.12 225.75,566.00 226.75,565.66 227.53,565.08 228.12,564.27 228.49,563.22"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.38" shape="245.64,831.44 245.27,828.95 244.15,827.16 242.30,826.10 239.70,825.74"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.72" shape="245.64,831.44 245.17,816.72"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="7.98" length="14.32" shape="245.64,831.44 246.19,827.54 247.86,824.78 250.65,823.16 254.55,822.67"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="6.49" length="4.81" shape="254.50,825.86 252.02,826.18 250.25,827.21 250.12,827.43"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.80" shape="254.50,825.86 239.70,825.74"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="8.36" length="4.02" shape="254.50,825.86 250.63,825.24 250.54,825.18"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" disallow="pedestrian" speed="6.49" length="4.28" shape="250.12,827.43 249.19,828.96 248.84,831.44"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" disallow="pedestrian" speed="8.36" length="10.62" shape="250.54,825.18 247.78,823.50 245.96,820.67 245.17,816.72"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" disallow="pedestrian" speed="6.94" length="9.78" shape="248.36,816.53 248.89,819.17 250.10,821.08 251.99,822.24 254.55,822.67"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.92" shape="248.36,816.53 248.84,831.44"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" disallow="pedestrian" speed="7.94" length="14.63" shape="248.36,816.53 248.04,820.56 246.48,823.44 243.70,825.16 239.70,825.74"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" disallow="pedestrian" speed="6.44" length="4.95" shape="239.70,822.54 242.23,822.18 243.98,821.09 244.14,820.79"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.85" shape="239.70,822.54 254.55,822.67"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" disallow="pedestrian" speed="8.10" length="4.27" shape="239.70,822.54 243.69,823.10 243.90,823.22"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" disallow="pedestrian" speed="6.44" length="4.29" shape="244.14,820.79 244.96,819.27 245.17,816.72"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" disallow="pedestrian" speed="8.10" length="10.27" shape="243.90,823.22 246.55,824.76 248.26,827.54 248.84,831.44"/>
    </edge>
    <edge id=":J02_c0" function="crossing" crossingEdges="J02_J03 J03_J02">
        <lane id=":J02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="250.44,829.43 244.04,829.44" outlineShape="250.44,831.43 244.04,831.44 243.94,831.44 244.04,831.44 243.92,830.19 243.56,829.16 242.95,828.37 242.11,827.80 241.94,827.74 244.03,827.44 250.43,827.43 252.54,827.78 252.23,827.87 251.45,828.42 250.89,829.20 250.55,830.20"/>
    </edge>
    <edge id=":J02_c1" function="crossing" crossingEdges="J02_J12 J12_J02">
        <lane id=":J02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="252.58,821.03 252.47,827.43" outlineShape="254.58,821.07 254.47,827.46 253.24,827.56 252.23,827.87 251.45,828.42 250.89,829.20 250.78,829.51 250.47,827.40 250.58,821.00 250.62,819.00 251.26,819.87 252.14,820.52 253.25,820.92"/>
    </edge>
    <edge id=":J02_c2" function="crossing" crossingEdges="J02_J01 J01_J02">
        <lane id=":J02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="243.70,818.82 250.08,818.42" outlineShape="243.57,816.82 249.96,816.43 250.17,817.82 250.60,818.97 251.26,819.87 251.87,820.32 250.21,820.42 243.82,820.81 241.70,820.57 241.96,820.48 242.73,819.91 243.26,819.11 243.54,818.08"/>
    </edge>
    <edge id=":J02_c3" function="crossing" crossingEdges="J02_W2 W2_J02">
        <lane id=":J02_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="241.70,827.34 241.70,820.94" outlineShape="239.70,827.34 239.70,820.94 240.95,820.83 241.96,820.48 242.73,819.91 243.26,819.11 243.33,818.84 243.70,820.94 243.70,827.34 243.63,829.37 243.56,829.16 242.95,828.37 242.11,827.80 241.02,827.45"/>
    </edge>
    <edge id=":J02_w0" function="walkingarea">
        <lane id=":J02_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="239.70,827.34 239.70,829.34 242.04,831.44 244.04,831.44 243.92,830.19 243.56,829.16 242.95,828.37 242.11,827.80 241.02,827.45"/>
    </edge>
    <edge id=":J02_w1" function="walkingarea">
        <lane id=":J02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="250.44,831.43 252.44,831.43 254.44,829.46 254.47,827.46 253.24,827.56 252.23,827.87 251.45,828.42 250.89,829.20 250.55,830.20"/>
    </edge>
    <edge id=":J02_w2" function="walkingarea">
        <lane id=":J02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.84" width="4.00" shape="254.58,821.07 254.62,819.07 251.96,816.30 249.96,816.43 250.17,817.82 250.60,818.97 251.26,819.87 252.14,820.52 253.25,820.92"/>
    </edge>
    <edge id=":J02_w3" function="walkingarea">
        <lane id=":J02_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="243.57,816.82 241.58,816.94 239.70,818.94 239.70,820.94 240.95,820.83 241.96,820.48 242.73,819.91 243.26,819.11 243.54,818.08"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" disallow="pedestrian" speed="6.66" length="5.16" shape="246.15,1204.88 245.80,1202.19 244.75,1200.26 244.54,1200.13"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.97" shape="246.15,1204.88 246.14,1189.91"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" disallow="pedestrian" speed="7.91" length="4.15" shape="246.15,1204.88 246.74,1200.77"/>
    </edge>
    <edge id=":J03_12" function="internal">
        <lane id=":J03_12_0" index="0" disallow="pedestrian" speed="6.66" length="4.34" shape="244.54,1200.13 243.00,1199.11 240.54,1198.72"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" disallow="pedestrian" speed="7.91" length="10.78" shape="246.74,1200.77 248.52,1197.98 251.49,1196.49 255.64,1196.32"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" disallow="pedestrian" speed="6.40" length="9.38" shape="255.31,1199.51 252.70,1199.61 250.84,1200.54 249.72,1202.30 249.35,1204.88"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.80" shape="255.31,1199.51 250.94,1199.06 247.94,1198.83 244.93,1198.74 240.54,1198.72"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" disallow="pedestrian" speed="8.48" length="14.80" shape="255.31,1199.51 251.30,1198.55 248.44,1196.64 246.72,1193.76 246.14,1189.91"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" disallow="pedestrian" speed="7.08" length="5.85" shape="249.34,1189.91 249.74,1192.47 250.92,1194.40 251.76,1194.94"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.97" shape="249.34,1189.91 249.35,1204.88"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.07" shape="249.34,1189.91 248.79,1193.76 248.70,1193.92"/>
    </edge>
    <edge id=":J03_14" function="internal">
        <lane id=":J03_14_0" index="0" disallow="pedestrian" speed="7.08" length="4.17" shape="251.76,1194.94 252.88,1195.68 255.64,1196.32"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="248.70,1193.92 247.15,1196.52 244.40,1198.17 240.54,1198.72"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" disallow="pedestrian" speed="6.51" length="9.04" shape="240.54,1195.52 242.99,1195.17 244.74,1194.12 245.79,1192.37 246.14,1189.91"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.13" shape="240.54,1195.52 245.03,1195.54 248.10,1195.63 251.17,1195.87 255.64,1196.32"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" disallow="pedestrian" speed="8.12" length="14.65" shape="240.54,1195.52 244.40,1196.11 247.15,1197.86 248.80,1200.79 249.35,1204.88"/>
    </edge>
    <edge id=":J03_c0" function="crossing" crossingEdges="J03_N0 N0_J03">
        <lane id=":J03_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="250.95,1202.88 244.55,1202.88" outlineShape="251.05,1204.88 244.45,1204.88 244.44,1203.49 244.10,1202.35 243.55,1201.46 242.84,1200.88 244.55,1200.88 250.95,1200.88 253.04,1201.27 252.81,1201.33 252.00,1201.83 251.42,1202.59 251.07,1203.61"/>
    </edge>
    <edge id=":J03_c1" function="crossing" crossingEdges="J03_J13 J13_J03">
        <lane id=":J03_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="253.81,1194.53 253.15,1200.89" outlineShape="255.80,1194.73 255.14,1201.10 255.13,1201.20 253.86,1201.08 252.81,1201.33 252.00,1201.83 251.42,1202.59 251.34,1202.81 251.17,1200.69 251.82,1194.32 251.96,1193.01 252.16,1193.28 253.10,1193.97 254.32,1194.46"/>
    </edge>
    <edge id=":J03_c2" function="crossing" crossingEdges="J03_J02 J02_J03">
        <lane id=":J03_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="244.54,1191.92 250.94,1191.91" outlineShape="244.54,1189.92 250.94,1189.91 251.08,1191.24 251.48,1192.37 252.16,1193.28 252.97,1193.87 250.95,1193.91 244.55,1193.92 242.43,1193.59 242.77,1193.48 243.54,1192.92 244.10,1192.14 244.43,1191.14"/>
    </edge>
    <edge id=":J03_c3" function="crossing" crossingEdges="J03_W3 W3_J03">
        <lane id=":J03_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="242.54,1200.32 242.54,1193.92" outlineShape="240.54,1200.42 240.54,1193.82 241.77,1193.81 242.77,1193.48 243.54,1192.92 244.10,1192.14 244.21,1191.81 244.54,1193.92 244.54,1200.32 244.13,1202.44 243.55,1201.46 242.77,1200.83 241.77,1200.45"/>
    </edge>
    <edge id=":J03_w0" function="walkingarea">
        <lane id=":J03_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.56" width="4.00" shape="240.54,1200.32 240.54,1202.32 242.55,1204.88 244.55,1204.88 244.44,1203.49 244.10,1202.35 243.55,1201.46 242.77,1200.83 241.77,1200.45"/>
    </edge>
    <edge id=":J03_w1" function="walkingarea">
        <lane id=":J03_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="250.95,1204.88 252.95,1204.88 254.94,1203.09 255.14,1201.10 253.86,1201.08 252.81,1201.33 252.00,1201.83 251.42,1202.59 251.07,1203.61"/>
    </edge>
    <edge id=":J03_w2" function="walkingarea">
        <lane id=":J03_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.02" width="4.00" shape="255.80,1194.73 256.01,1192.74 252.94,1189.91 250.94,1189.91 251.08,1191.24 251.48,1192.37 252.16,1193.28 253.10,1193.97 254.32,1194.46"/>
    </edge>
    <edge id=":J03_w3" function="walkingarea">
        <lane id=":J03_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="244.54,1189.92 242.54,1189.92 240.54,1191.92 240.54,1193.92 241.77,1193.81 242.77,1193.48 243.54,1192.92 244.10,1192.14 244.43,1191.14"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="7.09" length="10.29" shape="613.03,271.52 612.50,268.74 611.25,266.74 609.26,265.50 606.55,265.04"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.55" shape="613.03,271.52 612.47,249.89"/>
        <lane id=":J10_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.55" shape="616.23,271.36 615.67,249.89"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="9.22" length="19.85" shape="616.23,271.36 616.73,265.91 618.86,262.00 622.64,259.64 628.05,258.83"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="6.46" length="4.90" shape="628.09,265.23 625.59,265.61 623.84,266.70 623.69,266.97"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.49" shape="628.09,265.23 606.55,265.04"/>
        <lane id=":J10_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.49" shape="628.07,262.03 606.63,261.84"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" disallow="pedestrian" speed="9.34" length="5.47" shape="628.07,262.03 622.64,261.30"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="623.69,266.97 622.85,268.51 622.62,271.03"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" disallow="pedestrian" speed="9.34" length="14.34" shape="622.64,261.30 618.77,259.04 616.44,255.23 615.67,249.89"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" disallow="pedestrian" speed="6.63" length="9.45" shape="622.07,249.89 622.44,252.42 623.56,254.22 625.42,255.29 628.03,255.63"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.22" shape="622.07,249.89 622.62,271.03"/>
        <lane id=":J10_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.22" shape="618.87,249.89 619.42,271.19"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" disallow="pedestrian" speed="9.24" length="19.62" shape="618.87,249.89 618.10,255.23 615.81,259.00 611.98,261.21 606.63,261.84"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" disallow="pedestrian" speed="6.48" length="4.83" shape="606.78,255.44 609.27,255.15 611.05,254.13 611.19,253.89"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.30" shape="606.78,255.44 628.03,255.63"/>
        <lane id=":J10_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.30" shape="606.71,258.64 628.05,258.83"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" disallow="pedestrian" speed="9.69" length="4.53" shape="606.71,258.64 611.18,259.39"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" disallow="pedestrian" speed="6.48" length="4.28" shape="611.19,253.89 612.11,252.37 612.47,249.89"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" disallow="pedestrian" speed="9.69" length="15.52" shape="611.18,259.39 612.03,259.54 615.93,261.93 618.39,265.81 619.42,271.19"/>
    </edge>
    <edge id=":J10_c0" function="crossing" crossingEdges="J10_J11 J11_J10">
        <lane id=":J10_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="624.11,268.95 611.33,269.61" outlineShape="624.22,270.95 611.43,271.61 611.23,270.12 610.78,268.90 610.08,267.94 609.74,267.69 611.23,267.61 624.01,266.95 626.13,267.20 625.85,267.30 625.08,267.87 624.56,268.67 624.27,269.70"/>
    </edge>
    <edge id=":J10_c1" function="crossing" crossingEdges="J10_J20 J20_J10">
        <lane id=":J10_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="626.02,254.05 626.10,266.85" outlineShape="628.02,254.03 628.10,266.83 628.10,266.93 628.10,266.83 626.85,266.95 625.85,267.30 625.08,267.87 624.56,268.67 624.47,268.96 624.10,266.86 624.02,254.06 624.09,252.03 624.15,252.21 624.76,253.01 625.60,253.59 626.69,253.93"/>
    </edge>
    <edge id=":J10_c2" function="crossing" crossingEdges="J10_S1 S1_J10">
        <lane id=":J10_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="610.87,251.89 623.67,251.89" outlineShape="610.87,249.89 623.67,249.89 623.79,251.17 624.15,252.21 624.76,253.01 625.60,253.59 625.75,253.63 623.67,253.89 610.87,253.89 608.76,253.54 609.07,253.45 609.86,252.91 610.42,252.13 610.76,251.13"/>
    </edge>
    <edge id=":J10_c3" function="crossing" crossingEdges="J10_J00 J00_J10">
        <lane id=":J10_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="608.51,266.69 608.82,253.89" outlineShape="606.51,266.64 606.82,253.84 606.82,253.74 608.06,253.76 609.07,253.45 609.86,252.91 610.42,252.13 610.52,251.83 610.82,253.94 610.51,266.74 610.47,268.47 610.08,267.94 609.14,267.24 607.95,266.81"/>
    </edge>
    <edge id=":J10_w0" function="walkingarea">
        <lane id=":J10_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.12" width="4.00" shape="606.51,266.64 606.46,268.64 609.44,271.71 611.43,271.61 611.23,270.12 610.78,268.90 610.08,267.94 609.14,267.24 607.95,266.81"/>
    </edge>
    <edge id=":J10_w1" function="walkingarea">
        <lane id=":J10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="624.22,270.95 626.22,270.84 628.11,268.83 628.10,266.83 626.85,266.95 625.85,267.30 625.08,267.87 624.56,268.67 624.27,269.70"/>
    </edge>
    <edge id=":J10_w2" function="walkingarea">
        <lane id=":J10_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.52" width="4.00" shape="628.02,254.03 628.01,252.03 625.67,249.89 623.67,249.89 623.79,251.17 624.15,252.21 624.76,253.01 625.60,253.59 626.69,253.93"/>
    </edge>
    <edge id=":J10_w3" function="walkingarea">
        <lane id=":J10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="610.87,249.89 608.87,249.89 606.87,251.85 606.82,253.84 608.06,253.76 609.07,253.45 609.86,252.91 610.42,252.13 610.76,251.13"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="7.42" length="6.85" shape="629.77,593.90 629.19,590.77 627.87,588.49 627.02,587.90"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.29" shape="629.77,593.90 628.83,577.63"/>
        <lane id=":J11_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.29" shape="632.97,593.70 632.03,577.46"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="8.57" length="4.04" shape="632.97,593.70 633.45,589.69"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" disallow="pedestrian" speed="7.42" length="4.26" shape="627.02,587.90 625.83,587.08 623.07,586.52"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" disallow="pedestrian" speed="8.57" length="13.91" shape="633.45,589.69 633.49,589.35 635.71,586.35 639.61,584.70 645.20,584.39"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="6.38" length="5.16" shape="645.02,587.59 642.40,587.82 640.58,588.84 640.37,589.22"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.97" shape="645.02,587.59 623.07,586.52"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="9.39" length="5.58" shape="645.02,587.59 639.52,586.69"/>
    </edge>
    <edge id=":J11_16" function="internal">
        <lane id=":J11_16_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="640.37,589.22 639.56,590.67 639.36,593.29"/>
    </edge>
    <edge id=":J11_17" function="internal">
        <lane id=":J11_17_0" index="0" disallow="pedestrian" speed="9.39" length="12.71" shape="639.52,586.69 635.52,584.70 633.02,581.62 632.03,577.46"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" disallow="pedestrian" speed="7.43" length="6.86" shape="638.42,577.13 638.98,580.17 640.30,582.40 641.27,583.06"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" disallow="pedestrian" speed="13.89" length="16.21" shape="638.42,577.13 639.36,593.29"/>
        <lane id=":J11_8_1" index="1" disallow="pedestrian" speed="13.89" length="16.21" shape="635.23,577.30 636.16,593.50"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" disallow="pedestrian" speed="8.59" length="3.75" shape="635.23,577.30 634.72,581.02"/>
    </edge>
    <edge id=":J11_18" function="internal">
        <lane id=":J11_18_0" index="0" disallow="pedestrian" speed="7.43" length="4.22" shape="641.27,583.06 642.37,583.80 645.20,584.39"/>
    </edge>
    <edge id=":J11_19" function="internal">
        <lane id=":J11_19_0" index="0" disallow="pedestrian" speed="8.59" length="13.92" shape="634.72,581.02 634.65,581.52 632.44,584.47 628.58,586.14 623.07,586.52"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" disallow="pedestrian" speed="6.41" length="5.05" shape="623.20,583.33 625.78,583.06 627.58,582.02 627.77,581.69"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" disallow="pedestrian" speed="13.89" length="22.03" shape="623.20,583.33 645.20,584.39"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" disallow="pedestrian" speed="9.38" length="5.77" shape="623.20,583.33 628.64,584.15 628.88,584.27"/>
    </edge>
    <edge id=":J11_20" function="internal">
        <lane id=":J11_20_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="627.77,581.69 628.60,580.21 628.83,577.63"/>
    </edge>
    <edge id=":J11_21" function="internal">
        <lane id=":J11_21_0" index="0" disallow="pedestrian" speed="9.38" length="12.56" shape="628.88,584.27 632.61,586.12 635.12,589.23 636.16,593.50"/>
    </edge>
    <edge id=":J11_c0" function="crossing" crossingEdges="J11_J12 J12_J11">
        <lane id=":J11_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="640.82,591.20 628.05,592.01" outlineShape="640.95,593.19 628.18,594.01 627.93,592.26 627.44,590.82 626.96,590.08 627.92,590.01 640.70,589.20 642.80,589.47 642.60,589.52 641.81,590.07 641.27,590.86 640.99,591.90"/>
    </edge>
    <edge id=":J11_c1" function="crossing" crossingEdges="J11_J21 J21_J11">
        <lane id=":J11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="643.30,582.68 642.93,589.07" outlineShape="645.30,582.80 644.93,589.19 643.64,589.23 642.60,589.52 641.81,590.07 641.27,590.86 641.22,591.06 640.94,588.96 641.30,582.57 641.39,581.08 641.48,581.22 642.49,582.03 643.76,582.56"/>
    </edge>
    <edge id=":J11_c2" function="crossing" crossingEdges="J11_J10 J10_J11">
        <lane id=":J11_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="627.34,579.71 640.12,579.05" outlineShape="627.24,577.71 640.02,577.05 640.24,578.73 640.73,580.12 641.32,580.99 640.23,581.04 627.44,581.70 625.33,581.43 625.57,581.36 626.35,580.81 626.89,580.02 627.19,578.98"/>
    </edge>
    <edge id=":J11_c3" function="crossing" crossingEdges="J11_J01 J01_J11">
        <lane id=":J11_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="625.01,588.20 625.26,581.81" outlineShape="623.01,588.12 623.26,581.73 623.27,581.63 623.26,581.73 624.54,581.66 625.57,581.36 626.35,580.81 626.89,580.02 626.96,579.78 627.26,581.89 627.01,588.28 626.94,590.05 626.70,589.69 625.72,588.86 624.49,588.34"/>
    </edge>
    <edge id=":J11_w0" function="walkingarea">
        <lane id=":J11_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.66" width="4.00" shape="623.01,588.12 622.93,590.12 626.18,594.13 628.18,594.01 627.93,592.26 627.44,590.82 626.70,589.69 625.72,588.86 624.49,588.34"/>
    </edge>
    <edge id=":J11_w1" function="walkingarea">
        <lane id=":J11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="640.95,593.19 642.95,593.06 644.82,591.18 644.93,589.19 643.64,589.23 642.60,589.52 641.81,590.07 641.27,590.86 640.99,591.90"/>
    </edge>
    <edge id=":J11_w2" function="walkingarea">
        <lane id=":J11_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.63" width="4.00" shape="645.30,582.80 645.41,580.80 642.02,576.95 640.02,577.05 640.24,578.73 640.73,580.12 641.48,581.22 642.49,582.03 643.76,582.56"/>
    </edge>
    <edge id=":J11_w3" function="walkingarea">
        <lane id=":J11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="627.24,577.71 625.24,577.81 623.34,579.73 623.26,581.73 624.54,581.66 625.57,581.36 626.35,580.81 626.89,580.02 627.19,578.98"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.43" shape="659.84,833.19 657.40,833.45 655.59,834.54 655.13,835.28"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.03" shape="659.84,833.19 638.82,832.45"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="9.23" length="5.21" shape="659.84,833.19 654.70,832.33"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.17" shape="655.13,835.28 654.40,836.45 653.82,839.18"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="9.23" length="12.29" shape="654.70,832.33 650.95,830.39 648.58,827.37 647.59,823.26"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="7.23" length="10.38" shape="653.98,822.85 654.52,825.86 655.70,828.06 657.53,829.43 660.01,829.99"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.12" shape="653.98,822.85 654.27,827.70 654.35,831.02 654.21,834.35 653.82,839.18"/>
        <lane id=":J12_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.12" shape="650.78,823.06 651.07,827.76 651.15,830.99 651.01,834.22 650.64,838.92"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="8.60" length="17.58" shape="650.78,823.06 650.27,827.25 648.10,830.21 644.28,831.95 638.82,832.45"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="6.42" length="5.02" shape="638.87,829.25 641.43,828.93 643.20,827.86 643.38,827.54"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.15" shape="638.87,829.25 660.01,829.99"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="8.63" length="5.88" shape="638.87,829.25 644.31,829.94 644.67,830.11"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" disallow="pedestrian" speed="6.42" length="4.29" shape="643.38,827.54 644.19,826.04 644.40,823.46"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" disallow="pedestrian" speed="8.63" length="11.63" shape="644.67,830.11 648.09,831.78 650.20,834.77 650.64,838.92"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="6.46" length="9.32" shape="644.26,838.38 644.10,835.83 643.14,833.99 641.38,832.86 638.82,832.45"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.18" shape="644.26,838.38 644.61,833.96 644.74,830.93 644.66,827.89 644.40,823.46"/>
        <lane id=":J12_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.18" shape="647.45,838.65 647.81,834.09 647.94,830.96 647.87,827.83 647.59,823.26"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="8.86" length="17.22" shape="647.45,838.65 648.52,834.62 650.98,831.84 654.81,830.30 660.01,829.99"/>
    </edge>
    <edge id=":J12_c0" function="crossing" crossingEdges="J12_J22 J22_J12">
        <lane id=":J12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="658.10,828.29 657.75,834.68" outlineShape="660.10,828.39 659.75,834.78 658.54,834.85 657.52,835.19 656.70,835.81 656.08,836.71 655.65,837.87 655.55,838.53 656.23,825.78 656.88,826.87 657.74,827.67 658.81,828.18"/>
    </edge>
    <edge id=":J12_c1" function="crossing" crossingEdges="J12_J11 J11_J12">
        <lane id=":J12_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="642.93,825.56 655.70,824.75" outlineShape="642.80,823.57 655.58,822.75 655.80,824.41 656.23,825.79 656.77,826.68 655.83,826.74 643.06,827.56 640.94,827.31 641.18,827.23 641.96,826.67 642.49,825.87 642.77,824.84"/>
    </edge>
    <edge id=":J12_c2" function="crossing" crossingEdges="J12_J02 J02_J12">
        <lane id=":J12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="640.79,834.09 640.90,827.69" outlineShape="638.79,834.05 638.90,827.65 640.16,827.56 641.18,827.23 641.96,826.67 642.49,825.87 642.55,825.62 642.90,827.72 642.79,834.12 642.45,836.20 642.39,835.95 641.87,835.14 641.09,834.55 640.07,834.19"/>
    </edge>
    <edge id=":J12_c3" function="crossing" crossingEdges="J12_J13 J13_J12">
        <lane id=":J12_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="655.59,837.32 642.83,836.26" outlineShape="655.42,839.32 642.66,838.25 642.56,838.24 642.65,836.99 642.39,835.95 641.87,835.14 641.09,834.55 640.87,834.47 643.00,834.26 655.75,835.33 657.18,835.45 656.70,835.81 656.08,836.71 655.65,837.87"/>
    </edge>
    <edge id=":J12_w0" function="walkingarea">
        <lane id=":J12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.68" width="4.00" shape="655.42,839.32 657.41,839.48 659.64,836.78 659.75,834.78 658.54,834.85 657.52,835.19 656.70,835.81 656.08,836.71 655.65,837.87"/>
    </edge>
    <edge id=":J12_w1" function="walkingarea">
        <lane id=":J12_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.27" width="4.00" shape="660.10,828.39 660.20,826.40 657.57,822.63 655.58,822.75 655.80,824.41 656.23,825.79 656.88,826.87 657.74,827.67 658.81,828.18"/>
    </edge>
    <edge id=":J12_w2" function="walkingarea">
        <lane id=":J12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="642.80,823.57 640.80,823.69 638.93,825.65 638.90,827.65 640.16,827.56 641.18,827.23 641.96,826.67 642.49,825.87 642.77,824.84"/>
    </edge>
    <edge id=":J12_w3" function="walkingarea">
        <lane id=":J12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="638.79,834.05 638.75,836.05 640.67,838.08 642.66,838.25 642.65,836.99 642.39,835.95 641.87,835.14 641.09,834.55 640.07,834.19"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" disallow="pedestrian" speed="6.97" length="5.47" shape="611.06,1242.02 610.70,1239.42 609.61,1237.47 609.11,1237.12"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.39" shape="611.06,1242.02 611.76,1226.51"/>
        <lane id=":J13_1_1" index="1" disallow="pedestrian" speed="13.89" length="15.39" shape="614.26,1242.02 614.95,1226.78"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" disallow="pedestrian" speed="8.86" length="3.84" shape="614.26,1242.02 615.05,1238.27"/>
    </edge>
    <edge id=":J13_14" function="internal">
        <lane id=":J13_14_0" index="0" disallow="pedestrian" speed="6.97" length="4.23" shape="609.11,1237.12 607.79,1236.18 605.25,1235.56"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" disallow="pedestrian" speed="8.86" length="13.44" shape="615.05,1238.27 617.40,1235.54 621.33,1233.83 626.84,1233.15"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" disallow="pedestrian" speed="6.74" length="5.21" shape="626.92,1236.35 624.18,1236.77 622.22,1237.85 622.11,1238.02"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.71" shape="626.92,1236.35 620.72,1236.48 616.07,1236.44 611.43,1236.15 605.25,1235.56"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" disallow="pedestrian" speed="8.58" length="5.71" shape="626.92,1236.35 621.37,1235.88 621.24,1235.82"/>
    </edge>
    <edge id=":J13_16" function="internal">
        <lane id=":J13_16_0" index="0" disallow="pedestrian" speed="6.74" length="4.35" shape="622.11,1238.02 621.05,1239.60 620.66,1242.02"/>
    </edge>
    <edge id=":J13_17" function="internal">
        <lane id=":J13_17_0" index="0" disallow="pedestrian" speed="8.58" length="12.13" shape="621.24,1235.82 617.52,1234.13 615.38,1231.09 614.95,1226.78"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" disallow="pedestrian" speed="6.39" length="5.12" shape="621.32,1227.31 621.48,1229.93 622.45,1231.77 622.81,1231.99"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.86" shape="621.32,1227.31 620.66,1242.02"/>
        <lane id=":J13_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.86" shape="618.13,1227.05 617.46,1242.02"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" disallow="pedestrian" speed="8.80" length="3.38" shape="618.13,1227.05 617.27,1230.31"/>
    </edge>
    <edge id=":J13_18" function="internal">
        <lane id=":J13_18_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="622.81,1231.99 624.24,1232.85 626.84,1233.15"/>
    </edge>
    <edge id=":J13_19" function="internal">
        <lane id=":J13_19_0" index="0" disallow="pedestrian" speed="8.80" length="14.25" shape="617.27,1230.31 617.02,1231.24 614.51,1234.05 610.58,1235.49 605.25,1235.56"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" disallow="pedestrian" speed="6.69" length="5.56" shape="605.58,1232.37 608.08,1232.22 609.94,1231.20 610.45,1230.42"/>
    </edge>
    <edge id=":J13_12" function="internal">
        <lane id=":J13_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.30" shape="605.58,1232.37 611.69,1232.96 616.19,1233.25 620.70,1233.29 626.84,1233.15"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" disallow="pedestrian" speed="9.04" length="5.59" shape="605.58,1232.37 610.78,1233.43 611.03,1233.57"/>
    </edge>
    <edge id=":J13_20" function="internal">
        <lane id=":J13_20_0" index="0" disallow="pedestrian" speed="6.69" length="4.18" shape="610.45,1230.42 611.17,1229.29 611.76,1226.51"/>
    </edge>
    <edge id=":J13_21" function="internal">
        <lane id=":J13_21_0" index="0" disallow="pedestrian" speed="9.04" length="11.38" shape="611.03,1233.57 614.49,1235.40 616.72,1238.26 617.46,1242.02"/>
    </edge>
    <edge id=":J13_c0" function="crossing" crossingEdges="J13_N1 N1_J13">
        <lane id=":J13_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="622.26,1240.02 609.46,1240.02" outlineShape="622.26,1242.02 609.46,1242.02 609.34,1240.66 608.97,1239.51 608.37,1238.59 607.68,1238.02 609.46,1238.02 622.26,1238.02 624.39,1238.45 623.44,1239.03 622.78,1239.82 622.39,1240.81"/>
    </edge>
    <edge id=":J13_c1" function="crossing" crossingEdges="J13_J23 J23_J13">
        <lane id=":J13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="624.80,1231.61 624.96,1238.01" outlineShape="626.80,1231.56 626.96,1237.95 625.52,1238.10 624.35,1238.46 623.44,1239.03 623.00,1239.55 622.96,1238.06 622.80,1231.66 623.14,1229.56 623.19,1229.78 623.71,1230.58 624.48,1231.15 625.51,1231.47"/>
    </edge>
    <edge id=":J13_c2" function="crossing" crossingEdges="J13_J12 J12_J13">
        <lane id=":J13_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="610.00,1228.37 622.75,1229.44" outlineShape="610.16,1226.38 622.92,1227.45 622.93,1228.73 623.19,1229.78 623.71,1230.58 624.48,1231.15 624.70,1231.22 622.58,1231.43 609.83,1230.37 608.35,1230.24 608.86,1229.89 609.49,1229.01 609.93,1227.84"/>
    </edge>
    <edge id=":J13_c3" function="crossing" crossingEdges="J13_J03 J03_J13">
        <lane id=":J13_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="607.08,1237.35 607.73,1230.99" outlineShape="605.08,1237.25 605.75,1230.68 605.76,1230.58 605.74,1230.78 606.98,1230.77 608.02,1230.48 608.86,1229.89 609.49,1229.01 609.72,1231.19 609.07,1237.56 608.88,1239.37 608.37,1238.59 607.52,1237.89 606.42,1237.41"/>
    </edge>
    <edge id=":J13_w0" function="walkingarea">
        <lane id=":J13_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="605.09,1237.15 604.88,1239.14 607.46,1242.02 609.46,1242.02 609.34,1240.66 608.97,1239.51 608.37,1238.59 607.52,1237.89 606.42,1237.41"/>
    </edge>
    <edge id=":J13_w1" function="walkingarea">
        <lane id=":J13_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.65" width="4.00" shape="622.26,1242.02 624.26,1242.02 627.01,1239.95 626.96,1237.95 625.52,1238.10 624.35,1238.46 623.44,1239.03 622.78,1239.82 622.39,1240.81"/>
    </edge>
    <edge id=":J13_w2" function="walkingarea">
        <lane id=":J13_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="626.80,1231.56 626.74,1229.56 624.91,1227.61 622.92,1227.45 622.93,1228.73 623.19,1229.78 623.71,1230.58 624.48,1231.15 625.51,1231.47"/>
    </edge>
    <edge id=":J13_w3" function="walkingarea">
        <lane id=":J13_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="610.16,1226.38 608.17,1226.21 605.95,1228.79 605.74,1230.78 606.98,1230.77 608.02,1230.48 608.86,1229.89 609.49,1229.01 609.93,1227.84"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="1032.66,268.32 1032.30,265.87 1031.24,264.12 1031.03,264.00"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.06" shape="1032.66,268.32 1032.61,247.26"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="8.89" length="5.54" shape="1032.66,268.32 1033.20,263.06 1033.31,262.83"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="1031.03,264.00 1029.48,263.08 1027.03,262.74"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" disallow="pedestrian" speed="8.89" length="11.69" shape="1033.31,262.83 1034.89,259.26 1037.73,256.89 1041.71,255.96"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="6.80" length="5.35" shape="1041.99,262.36 1039.30,262.83 1037.38,263.98 1037.18,264.30"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.91" shape="1041.99,262.36 1027.03,262.74"/>
        <lane id=":J20_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.91" shape="1041.85,259.16 1027.01,259.54"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="8.63" length="3.95" shape="1041.85,259.16 1037.95,258.59"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" disallow="pedestrian" speed="6.80" length="4.31" shape="1037.18,264.30 1036.23,265.80 1035.86,268.30"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" disallow="pedestrian" speed="8.63" length="13.30" shape="1037.95,258.59 1037.81,258.57 1034.92,256.39 1033.19,252.62 1032.61,247.26"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" disallow="pedestrian" speed="6.46" length="4.89" shape="1035.81,247.26 1036.17,249.77 1037.25,251.52 1037.52,251.67"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.04" shape="1035.81,247.26 1035.86,268.30"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" disallow="pedestrian" speed="8.75" length="5.64" shape="1035.81,247.26 1035.26,252.61 1035.16,252.85"/>
    </edge>
    <edge id=":J20_18" function="internal">
        <lane id=":J20_18_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="1037.52,251.67 1039.05,252.52 1041.57,252.77"/>
    </edge>
    <edge id=":J20_19" function="internal">
        <lane id=":J20_19_0" index="0" disallow="pedestrian" speed="8.75" length="11.44" shape="1035.16,252.85 1033.61,256.45 1030.86,258.76 1027.01,259.54"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" disallow="pedestrian" speed="6.60" length="5.04" shape="1026.97,253.15 1029.44,252.76 1031.20,251.66 1031.43,251.26"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.67" shape="1026.97,253.15 1041.57,252.77"/>
        <lane id=":J20_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.67" shape="1026.99,256.35 1041.71,255.96"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" disallow="pedestrian" speed="8.67" length="3.42" shape="1026.99,256.35 1030.35,256.98"/>
    </edge>
    <edge id=":J20_20" function="internal">
        <lane id=":J20_20_0" index="0" disallow="pedestrian" speed="6.60" length="4.25" shape="1031.43,251.26 1032.26,249.82 1032.61,247.26"/>
    </edge>
    <edge id=":J20_21" function="internal">
        <lane id=":J20_21_0" index="0" disallow="pedestrian" speed="8.67" length="13.44" shape="1030.35,256.98 1030.85,257.07 1033.61,259.31 1035.28,263.05 1035.86,268.30"/>
    </edge>
    <edge id=":J20_c0" function="crossing" crossingEdges="J20_J21 J21_J20">
        <lane id=":J20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1037.45,266.29 1031.05,266.32" outlineShape="1037.46,268.29 1031.06,268.32 1030.94,267.10 1030.60,266.10 1030.04,265.33 1029.26,264.78 1028.93,264.67 1031.04,264.32 1037.44,264.29 1039.52,264.52 1038.60,265.14 1037.96,265.98 1037.58,267.03"/>
    </edge>
    <edge id=":J20_c1" function="crossing" crossingEdges="J20_J30 J30_J20">
        <lane id=":J20_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1039.50,251.26 1040.07,264.05" outlineShape="1041.50,251.17 1042.07,263.96 1042.07,264.06 1042.07,263.96 1040.65,264.13 1039.50,264.53 1038.60,265.14 1038.14,265.74 1038.07,264.13 1037.50,251.35 1037.77,249.23 1037.86,249.51 1038.43,250.28 1039.23,250.82 1040.25,251.11"/>
    </edge>
    <edge id=":J20_c2" function="crossing" crossingEdges="J20_S2 S2_J20">
        <lane id=":J20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1031.01,249.26 1037.41,249.26" outlineShape="1030.91,247.26 1037.51,247.26 1037.52,248.51 1037.86,249.51 1038.43,250.28 1039.23,250.82 1039.51,250.90 1037.41,251.26 1031.01,251.26 1028.97,251.14 1029.21,251.06 1030.00,250.46 1030.56,249.63 1030.90,248.56"/>
    </edge>
    <edge id=":J20_c3" function="crossing" crossingEdges="J20_J10 J10_J20">
        <lane id=":J20_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1029.04,264.33 1028.96,251.53" outlineShape="1027.04,264.34 1026.96,251.55 1028.19,251.42 1029.21,251.06 1030.00,250.46 1030.56,249.63 1030.63,249.42 1030.96,251.52 1031.04,264.32 1030.71,266.43 1030.60,266.10 1030.04,265.33 1029.26,264.78 1028.26,264.45"/>
    </edge>
    <edge id=":J20_w0" function="walkingarea">
        <lane id=":J20_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1027.04,264.34 1027.05,266.34 1029.06,268.33 1031.06,268.32 1030.94,267.10 1030.60,266.10 1030.04,265.33 1029.26,264.78 1028.26,264.45"/>
    </edge>
    <edge id=":J20_w1" function="walkingarea">
        <lane id=":J20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.71" width="4.00" shape="1037.46,268.29 1039.46,268.29 1042.15,265.96 1042.07,263.96 1040.65,264.13 1039.50,264.53 1038.60,265.14 1037.96,265.98 1037.58,267.03"/>
    </edge>
    <edge id=":J20_w2" function="walkingarea">
        <lane id=":J20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1041.50,251.17 1041.41,249.17 1039.41,247.26 1037.41,247.26 1037.52,248.51 1037.86,249.51 1038.43,250.28 1039.23,250.82 1040.25,251.11"/>
    </edge>
    <edge id=":J20_w3" function="walkingarea">
        <lane id=":J20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="1031.01,247.26 1029.01,247.26 1026.94,249.55 1026.96,251.55 1028.19,251.42 1029.21,251.06 1030.00,250.46 1030.56,249.63 1030.90,248.56"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="7.10" length="5.66" shape="1043.44,609.33 1040.75,609.88 1038.78,611.09 1038.45,611.59"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.27" shape="1043.44,609.33 1038.92,609.63 1035.82,609.74 1032.72,609.67 1028.19,609.43"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="7.94" length="4.19" shape="1043.44,609.33 1039.40,609.03 1039.28,608.97"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" disallow="pedestrian" speed="7.10" length="4.26" shape="1038.45,611.59 1037.53,612.97 1037.02,615.51"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" disallow="pedestrian" speed="7.94" length="10.47" shape="1039.28,608.97 1036.51,607.50 1034.76,604.73 1034.17,600.72"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="6.44" length="4.96" shape="1037.37,600.70 1037.74,603.23 1038.84,604.98 1039.14,605.14"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.82" shape="1037.37,600.70 1037.02,615.51"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" disallow="pedestrian" speed="7.95" length="4.39" shape="1037.37,600.70 1036.81,604.72 1036.63,605.00"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" disallow="pedestrian" speed="6.44" length="4.29" shape="1039.14,605.14 1040.67,605.95 1043.22,606.14"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" disallow="pedestrian" speed="7.95" length="10.26" shape="1036.63,605.00 1035.09,607.51 1032.22,609.08 1028.19,609.43"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="6.45" length="4.97" shape="1028.37,606.23 1030.92,606.01 1032.73,605.02 1032.91,604.72"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.87" shape="1028.37,606.23 1032.78,606.47 1035.80,606.54 1038.82,606.43 1043.22,606.14"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" disallow="pedestrian" speed="8.08" length="4.20" shape="1028.37,606.23 1032.33,607.01 1032.47,607.10"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" disallow="pedestrian" speed="6.45" length="4.28" shape="1032.91,604.72 1033.81,603.26 1034.17,600.72"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" disallow="pedestrian" speed="8.08" length="10.25" shape="1032.47,607.10 1035.09,608.81 1036.65,611.65 1037.02,615.51"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" disallow="pedestrian" speed="6.60" length="5.07" shape="1033.82,615.35 1033.58,612.88 1032.56,611.08 1032.12,610.79"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.63" shape="1033.82,615.35 1034.17,600.72"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" disallow="pedestrian" speed="8.50" length="3.87" shape="1033.82,615.35 1034.58,611.55"/>
    </edge>
    <edge id=":J21_18" function="internal">
        <lane id=":J21_18_0" index="0" disallow="pedestrian" speed="6.60" length="4.23" shape="1032.12,610.79 1030.77,609.93 1028.19,609.43"/>
    </edge>
    <edge id=":J21_19" function="internal">
        <lane id=":J21_19_0" index="0" disallow="pedestrian" speed="8.50" length="10.76" shape="1034.58,611.55 1036.40,608.75 1039.28,606.95 1043.22,606.14"/>
    </edge>
    <edge id=":J21_c0" function="crossing" crossingEdges="J21_J31 J31_J21">
        <lane id=":J21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1041.11,604.68 1041.56,611.07" outlineShape="1043.11,604.54 1043.55,610.93 1042.11,611.15 1040.91,611.59 1039.96,612.26 1039.66,612.64 1039.56,611.21 1039.12,604.82 1039.34,602.70 1039.43,602.96 1040.01,603.72 1040.82,604.24 1041.85,604.52"/>
    </edge>
    <edge id=":J21_c1" function="crossing" crossingEdges="J21_J20 J20_J21">
        <lane id=":J21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1032.57,602.72 1038.97,602.70" outlineShape="1032.57,600.72 1038.97,600.70 1039.09,601.95 1039.43,602.96 1040.01,603.72 1040.82,604.24 1041.08,604.31 1038.98,604.70 1032.58,604.72 1030.49,604.38 1030.75,604.31 1031.55,603.78 1032.12,603.00 1032.46,601.99"/>
    </edge>
    <edge id=":J21_c2" function="crossing" crossingEdges="J21_J11 J11_J21">
        <lane id=":J21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1030.10,611.14 1030.46,604.75" outlineShape="1028.10,611.03 1028.46,604.64 1029.72,604.59 1030.75,604.31 1031.55,603.78 1032.12,603.00 1032.20,602.75 1032.46,604.86 1032.09,611.25 1028.10,611.03 1027.99,613.02 1030.23,615.15 1032.22,615.26 1032.17,614.04 1031.93,613.26"/>
    </edge>
    <edge id=":J21_c3" function="crossing" crossingEdges="J21_J22 J22_J21">
        <lane id=":J21_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1038.72,613.60 1032.33,613.26" outlineShape="1038.61,615.60 1032.22,615.26 1032.17,614.04 1031.86,613.02 1031.30,612.21 1030.49,611.61 1030.30,611.54 1032.44,611.27 1038.83,611.61 1040.75,611.71 1039.96,612.26 1039.27,613.15 1038.82,614.26"/>
    </edge>
    <edge id=":J21_w0" function="walkingarea">
        <lane id=":J21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.99" width="4.00" shape="1038.61,615.60 1040.61,615.71 1043.69,612.92 1043.55,610.93 1042.11,611.15 1040.91,611.59 1039.96,612.26 1039.27,613.15 1038.82,614.26"/>
    </edge>
    <edge id=":J21_w1" function="walkingarea">
        <lane id=":J21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="1043.11,604.54 1042.97,602.55 1040.97,600.69 1038.97,600.70 1039.09,601.95 1039.43,602.96 1040.01,603.72 1040.82,604.24 1041.85,604.52"/>
    </edge>
    <edge id=":J21_w2" function="walkingarea">
        <lane id=":J21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="1032.57,600.72 1030.57,600.73 1028.58,602.64 1028.46,604.64 1029.72,604.59 1030.75,604.31 1031.55,603.78 1032.12,603.00 1032.46,601.99"/>
    </edge>
    <edge id=":J21_w3" function="walkingarea">
        <lane id=":J21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.46" width="4.00" shape="1028.10,611.03 1027.99,613.02 1030.23,615.15 1032.22,615.26 1032.17,614.04 1031.86,613.02 1031.30,612.21 1030.49,611.61 1029.42,611.21"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="6.70" length="9.22" shape="1021.30,858.18 1020.94,855.72 1019.87,853.92 1018.10,852.77 1015.61,852.29"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.78" shape="1021.30,858.18 1021.70,843.40"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="8.13" length="14.46" shape="1021.30,858.18 1021.87,854.37 1023.58,851.63 1026.45,849.95 1030.46,849.32"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="6.67" length="9.38" shape="1030.52,852.52 1027.88,852.92 1026.00,854.00 1024.87,855.75 1024.50,858.17"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.91" shape="1030.52,852.52 1015.61,852.29"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" disallow="pedestrian" speed="7.93" length="14.73" shape="1030.52,852.52 1026.48,852.02 1023.66,850.34 1022.06,847.47 1021.70,843.40"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="6.43" length="9.28" shape="1024.89,843.57 1025.12,846.13 1026.13,847.95 1027.90,849.01 1030.46,849.32"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.60" shape="1024.89,843.57 1024.50,858.17"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="8.09" length="14.52" shape="1024.89,843.57 1024.13,847.57 1022.33,850.35 1019.49,851.92 1015.61,852.29"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="6.61" length="9.36" shape="1015.78,849.10 1018.25,848.85 1020.06,847.82 1021.21,846.01 1021.70,843.40"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.67" shape="1015.78,849.10 1030.46,849.32"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="8.16" length="14.18" shape="1015.78,849.10 1019.59,849.84 1022.31,851.60 1023.95,854.38 1024.50,858.17"/>
    </edge>
    <edge id=":J22_c0" function="crossing" crossingEdges="J22_J23 J23_J22">
        <lane id=":J22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1026.09,856.17 1019.69,856.18" outlineShape="1026.20,858.17 1019.70,858.18 1019.58,856.93 1019.23,855.89 1018.65,855.07 1017.84,854.47 1017.09,854.18 1030.09,854.17 1029.19,854.26 1028.08,854.61 1027.21,855.18 1026.59,855.96 1026.22,856.96"/>
    </edge>
    <edge id=":J22_c1" function="crossing" crossingEdges="J22_J32 J32_J22">
        <lane id=":J22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1028.42,847.76 1028.56,854.16" outlineShape="1030.42,847.62 1030.56,854.12 1029.19,854.26 1028.08,854.61 1027.21,855.18 1026.59,855.96 1026.56,854.20 1026.42,847.80 1026.76,845.70 1026.83,845.95 1027.36,846.75 1028.14,847.31 1029.16,847.63"/>
    </edge>
    <edge id=":J22_c2" function="crossing" crossingEdges="J22_J21 J21_J22">
        <lane id=":J22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1019.99,845.32 1026.38,845.66" outlineShape="1020.10,843.32 1026.49,843.66 1026.54,844.92 1026.83,845.95 1027.36,846.75 1028.14,847.31 1028.39,847.39 1026.28,847.65 1019.89,847.31 1017.89,847.20 1018.11,847.13 1018.92,846.56 1019.52,845.74 1019.92,844.66"/>
    </edge>
    <edge id=":J22_c3" function="crossing" crossingEdges="J22_J12 J12_J22">
        <lane id=":J22_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1017.52,854.00 1017.87,847.61" outlineShape="1015.53,853.89 1015.87,847.50 1017.10,847.44 1018.11,847.13 1018.92,846.56 1019.52,845.74 1019.58,845.58 1019.86,847.71 1019.52,854.10 1019.31,856.13 1019.23,855.89 1018.65,855.07 1017.84,854.47 1016.80,854.07"/>
    </edge>
    <edge id=":J22_w0" function="walkingarea">
        <lane id=":J22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="1015.53,853.89 1015.42,855.89 1017.70,858.18 1019.70,858.18 1019.58,856.93 1019.23,855.89 1018.65,855.07 1017.84,854.47 1016.80,854.07"/>
    </edge>
    <edge id=":J22_w1" function="walkingarea">
        <lane id=":J22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="1026.10,858.17 1028.10,858.17 1030.60,856.12 1030.56,854.12 1029.19,854.26 1028.08,854.61 1027.21,855.18 1026.59,855.96 1026.22,856.96"/>
    </edge>
    <edge id=":J22_w2" function="walkingarea">
        <lane id=":J22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="1030.42,847.72 1030.38,845.72 1028.49,843.77 1026.49,843.66 1026.54,844.92 1026.83,845.95 1027.36,846.75 1028.14,847.31 1029.16,847.63"/>
    </edge>
    <edge id=":J22_w3" function="walkingarea">
        <lane id=":J22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.48" width="4.00" shape="1020.10,843.32 1018.10,843.21 1015.98,845.50 1015.87,847.50 1017.10,847.44 1018.11,847.13 1018.92,846.56 1019.52,845.74 1019.92,844.66"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" disallow="pedestrian" speed="6.48" length="4.83" shape="1021.59,1231.82 1021.23,1229.33 1020.17,1227.58 1019.93,1227.45"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.48" shape="1021.59,1231.82 1021.58,1217.33"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" disallow="pedestrian" speed="8.01" length="4.12" shape="1021.59,1231.82 1022.14,1227.91 1022.23,1227.76"/>
    </edge>
    <edge id=":J23_12" function="internal">
        <lane id=":J23_12_0" index="0" disallow="pedestrian" speed="6.48" length="4.28" shape="1019.93,1227.45 1018.39,1226.56 1015.90,1226.27"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" disallow="pedestrian" speed="8.01" length="10.21" shape="1022.23,1227.76 1023.81,1225.12 1026.57,1223.47 1030.45,1222.95"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" disallow="pedestrian" speed="6.52" length="4.86" shape="1030.42,1226.15 1027.96,1226.48 1026.20,1227.54 1026.03,1227.82"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.53" shape="1030.42,1226.15 1015.90,1226.27"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" disallow="pedestrian" speed="8.03" length="3.91" shape="1030.42,1226.15 1026.56,1225.56"/>
    </edge>
    <edge id=":J23_14" function="internal">
        <lane id=":J23_14_0" index="0" disallow="pedestrian" speed="6.52" length="4.27" shape="1026.03,1227.82 1025.14,1229.32 1024.79,1231.82"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" disallow="pedestrian" speed="8.03" length="10.29" shape="1026.56,1225.56 1023.80,1223.90 1022.14,1221.16 1021.58,1217.33"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" disallow="pedestrian" speed="6.54" length="4.81" shape="1024.78,1217.33 1025.14,1219.77 1026.20,1221.52 1026.46,1221.67"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.49" shape="1024.78,1217.33 1024.79,1231.82"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" disallow="pedestrian" speed="8.10" length="4.03" shape="1024.78,1217.33 1024.23,1221.15 1024.14,1221.30"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" disallow="pedestrian" speed="6.54" length="4.27" shape="1026.46,1221.67 1027.97,1222.58 1030.45,1222.95"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" disallow="pedestrian" speed="8.10" length="10.26" shape="1024.14,1221.30 1022.57,1223.92 1019.79,1225.62 1015.90,1226.27"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" disallow="pedestrian" speed="6.63" length="4.94" shape="1015.81,1223.07 1018.34,1222.66 1020.14,1221.56 1020.28,1221.33"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.64" shape="1015.81,1223.07 1030.45,1222.95"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" disallow="pedestrian" speed="7.98" length="4.24" shape="1015.81,1223.07 1019.74,1223.53 1019.99,1223.67"/>
    </edge>
    <edge id=":J23_18" function="internal">
        <lane id=":J23_18_0" index="0" disallow="pedestrian" speed="6.63" length="4.29" shape="1020.28,1221.33 1021.23,1219.79 1021.58,1217.33"/>
    </edge>
    <edge id=":J23_19" function="internal">
        <lane id=":J23_19_0" index="0" disallow="pedestrian" speed="7.98" length="10.14" shape="1019.99,1223.67 1022.55,1225.14 1024.23,1227.90 1024.79,1231.82"/>
    </edge>
    <edge id=":J23_c0" function="crossing" crossingEdges="J23_N2 N2_J23">
        <lane id=":J23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1026.39,1229.82 1019.99,1229.82" outlineShape="1026.49,1231.82 1019.99,1231.82 1019.88,1230.58 1019.54,1229.58 1018.98,1228.80 1018.19,1228.26 1017.88,1228.17 1019.99,1227.82 1026.39,1227.82 1028.48,1228.08 1028.18,1228.18 1027.39,1228.75 1026.84,1229.54 1026.50,1230.56"/>
    </edge>
    <edge id=":J23_c1" function="crossing" crossingEdges="J23_J33 J33_J23">
        <lane id=":J23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1028.47,1221.33 1028.41,1227.73" outlineShape="1030.47,1221.35 1030.41,1227.75 1030.41,1227.85 1029.18,1227.85 1028.18,1228.18 1027.39,1228.75 1026.84,1229.54 1026.74,1229.82 1026.41,1227.71 1026.47,1221.31 1026.73,1219.23 1026.84,1219.54 1027.41,1220.32 1028.20,1220.88 1029.22,1221.22"/>
    </edge>
    <edge id=":J23_c2" function="crossing" crossingEdges="J23_J22 J22_J23">
        <lane id=":J23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1019.99,1219.33 1026.39,1219.33" outlineShape="1019.98,1217.33 1026.38,1217.33 1026.50,1218.55 1026.84,1219.54 1027.41,1220.32 1028.20,1220.88 1029.22,1221.22 1030.26,1221.33 1016.97,1221.34 1018.11,1220.96 1018.93,1220.38 1019.52,1219.58 1019.87,1218.57"/>
    </edge>
    <edge id=":J23_c3" function="crossing" crossingEdges="J23_J13 J13_J23">
        <lane id=":J23_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1017.94,1227.82 1017.77,1221.42" outlineShape="1015.94,1227.87 1015.77,1221.47 1017.06,1221.33 1018.11,1220.96 1018.93,1220.38 1019.52,1219.58 1019.61,1219.33 1019.77,1221.37 1019.94,1227.77 1019.64,1229.88 1019.54,1229.58 1018.98,1228.80 1018.19,1228.26 1017.18,1227.95"/>
    </edge>
    <edge id=":J23_w0" function="walkingarea">
        <lane id=":J23_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1015.94,1227.87 1015.99,1229.87 1017.99,1231.82 1019.99,1231.82 1019.88,1230.58 1019.54,1229.58 1018.98,1228.80 1018.19,1228.26 1017.18,1227.95"/>
    </edge>
    <edge id=":J23_w1" function="walkingarea">
        <lane id=":J23_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="1026.39,1231.82 1028.39,1231.82 1030.39,1229.75 1030.41,1227.75 1029.18,1227.85 1028.18,1228.18 1027.39,1228.75 1026.84,1229.54 1026.50,1230.56"/>
    </edge>
    <edge id=":J23_w2" function="walkingarea">
        <lane id=":J23_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="1030.47,1221.35 1030.48,1219.35 1028.38,1217.33 1026.38,1217.33 1026.50,1218.55 1026.84,1219.54 1027.41,1220.32 1028.20,1220.88 1029.22,1221.22"/>
    </edge>
    <edge id=":J23_w3" function="walkingarea">
        <lane id=":J23_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="1019.98,1217.33 1017.98,1217.34 1015.72,1219.47 1015.77,1221.47 1017.06,1221.33 1018.11,1220.96 1018.93,1220.38 1019.52,1219.58 1019.87,1218.57"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" disallow="pedestrian" speed="7.28" length="6.72" shape="1430.97,245.52 1428.31,245.96 1426.33,247.30 1425.50,248.71"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.80" shape="1430.97,245.52 1409.24,246.03"/>
        <lane id=":J30_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.80" shape="1430.97,242.32 1409.10,242.83"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" disallow="pedestrian" speed="9.26" length="4.32" shape="1430.97,242.32 1426.69,241.71"/>
    </edge>
    <edge id=":J30_16" function="internal">
        <lane id=":J30_16_0" index="0" disallow="pedestrian" speed="7.28" length="4.11" shape="1425.50,248.71 1425.02,249.52 1424.39,252.63"/>
    </edge>
    <edge id=":J30_17" function="internal">
        <lane id=":J30_17_0" index="0" disallow="pedestrian" speed="9.26" length="15.03" shape="1426.69,241.71 1425.72,241.57 1421.97,239.32 1419.72,235.57 1418.97,230.32"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="1425.37,230.32 1425.72,232.77 1426.77,234.52 1428.52,235.57 1430.97,235.92"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" disallow="pedestrian" speed="13.89" length="22.20" shape="1425.37,230.32 1424.39,252.63"/>
        <lane id=":J30_5_1" index="1" disallow="pedestrian" speed="13.89" length="22.20" shape="1422.17,230.32 1421.20,252.36"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" disallow="pedestrian" speed="9.66" length="20.42" shape="1422.17,230.32 1421.35,235.58 1418.90,239.41 1414.82,241.83 1409.10,242.83"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" disallow="pedestrian" speed="7.06" length="6.09" shape="1408.82,236.44 1411.86,235.94 1414.03,234.75 1414.33,234.32"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.09" shape="1408.82,236.44 1430.97,235.92"/>
        <lane id=":J30_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.09" shape="1408.96,239.63 1430.97,239.12"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" disallow="pedestrian" speed="9.16" length="5.65" shape="1408.96,239.63 1414.58,240.19"/>
    </edge>
    <edge id=":J30_18" function="internal">
        <lane id=":J30_18_0" index="0" disallow="pedestrian" speed="7.06" length="4.35" shape="1414.33,234.32 1415.34,232.88 1415.77,230.32"/>
    </edge>
    <edge id=":J30_19" function="internal">
        <lane id=":J30_19_0" index="0" disallow="pedestrian" speed="9.16" length="15.14" shape="1414.58,240.19 1414.73,240.21 1418.70,242.52 1420.85,246.57 1421.20,252.36"/>
    </edge>
    <edge id=":J30_12" function="internal">
        <lane id=":J30_12_0" index="0" disallow="pedestrian" speed="6.38" length="9.47" shape="1414.82,251.83 1414.66,249.19 1413.68,247.34 1411.87,246.29 1409.24,246.03"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.66" shape="1414.82,251.83 1415.77,230.32"/>
        <lane id=":J30_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.66" shape="1418.01,252.10 1418.97,230.32"/>
    </edge>
    <edge id=":J30_15" function="internal">
        <lane id=":J30_15_0" index="0" disallow="pedestrian" speed="9.83" length="20.54" shape="1418.01,252.10 1419.23,246.42 1421.79,242.36 1425.71,239.93 1430.97,239.12"/>
    </edge>
    <edge id=":J30_c0" function="crossing" crossingEdges="J30_E0 E0_J30">
        <lane id=":J30_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1428.97,234.32 1428.97,247.12" outlineShape="1430.97,234.22 1430.97,247.22 1429.58,247.28 1428.41,247.75 1427.47,248.53 1426.97,249.29 1426.97,230.32 1427.08,231.54 1427.41,232.54 1427.97,233.32 1428.75,233.88 1429.75,234.21"/>
    </edge>
    <edge id=":J30_c1" function="crossing" crossingEdges="J30_S3 S3_J30">
        <lane id=":J30_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1414.17,232.32 1426.97,232.32" outlineShape="1414.07,230.32 1427.07,230.32 1427.08,231.54 1427.41,232.54 1427.97,233.32 1428.75,233.88 1429.08,233.99 1426.97,234.32 1414.17,234.32 1412.02,234.07 1412.81,233.59 1413.57,232.72 1414.02,231.63"/>
    </edge>
    <edge id=":J30_c2" function="crossing" crossingEdges="J30_J20 J20_J30">
        <lane id=":J30_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1411.31,247.54 1410.74,234.75" outlineShape="1409.31,247.63 1408.75,234.84 1410.40,234.65 1411.76,234.23 1412.70,233.66 1412.74,234.66 1413.31,247.45 1413.00,249.55 1412.95,249.35 1412.43,248.55 1411.65,247.99 1410.61,247.69"/>
    </edge>
    <edge id=":J30_c3" function="crossing" crossingEdges="J30_J31 J31_J30">
        <lane id=":J30_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1426.15,250.77 1413.39,249.70" outlineShape="1425.98,252.77 1413.23,251.70 1413.22,250.40 1412.95,249.35 1412.43,248.55 1411.65,247.99 1411.45,247.94 1413.56,247.71 1426.32,248.78 1427.25,248.86 1426.75,249.63 1426.25,251.04"/>
    </edge>
    <edge id=":J30_w0" function="walkingarea">
        <lane id=":J30_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.47" width="4.00" shape="1425.98,252.77 1427.98,252.93 1430.97,249.12 1430.97,247.12 1429.58,247.28 1428.41,247.75 1427.47,248.53 1426.75,249.63 1426.25,251.04"/>
    </edge>
    <edge id=":J30_w1" function="walkingarea">
        <lane id=":J30_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1430.97,234.32 1430.97,232.32 1428.97,230.32 1426.97,230.32 1427.08,231.54 1427.41,232.54 1427.97,233.32 1428.75,233.88 1429.75,234.21"/>
    </edge>
    <edge id=":J30_w2" function="walkingarea">
        <lane id=":J30_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="1414.17,230.32 1412.17,230.32 1408.66,232.84 1408.75,234.84 1410.40,234.65 1411.76,234.23 1412.81,233.59 1413.57,232.72 1414.02,231.63"/>
    </edge>
    <edge id=":J30_w3" function="walkingarea">
        <lane id=":J30_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="1409.31,247.63 1409.40,249.62 1411.23,251.53 1413.23,251.70 1413.22,250.40 1412.95,249.35 1412.43,248.55 1411.65,247.99 1410.61,247.69"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" disallow="pedestrian" speed="6.97" length="10.11" shape="1388.07,592.21 1387.36,589.24 1386.09,587.16 1384.24,586.00 1381.82,585.73"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.81" shape="1388.07,592.21 1387.47,587.16 1387.23,583.69 1387.32,580.20 1387.71,575.13"/>
        <lane id=":J31_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.81" shape="1391.24,591.83 1390.67,586.97 1390.44,583.63 1390.52,580.27 1390.90,575.40"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" disallow="pedestrian" speed="8.57" length="17.96" shape="1391.24,591.83 1391.52,587.45 1393.55,584.33 1397.36,582.45 1402.93,581.83"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" disallow="pedestrian" speed="6.38" length="5.16" shape="1402.93,585.03 1400.32,585.41 1398.56,586.54 1398.37,586.93"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.11" shape="1402.93,585.03 1381.82,585.73"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" disallow="pedestrian" speed="8.64" length="5.03" shape="1402.93,585.03 1397.92,584.49"/>
    </edge>
    <edge id=":J31_14" function="internal">
        <lane id=":J31_14_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="1398.37,586.93 1397.65,588.42 1397.60,591.05"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" disallow="pedestrian" speed="8.64" length="12.76" shape="1397.92,584.49 1397.36,584.43 1393.50,582.62 1391.35,579.61 1390.90,575.40"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" disallow="pedestrian" speed="6.47" length="9.50" shape="1397.28,575.94 1397.44,578.51 1398.44,580.36 1400.27,581.46 1402.93,581.83"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" disallow="pedestrian" speed="13.89" length="15.50" shape="1397.28,575.94 1396.93,580.42 1396.86,583.50 1397.07,586.58 1397.60,591.05"/>
        <lane id=":J31_8_1" index="1" disallow="pedestrian" speed="13.89" length="15.50" shape="1394.09,575.67 1393.73,580.35 1393.65,583.57 1393.87,586.78 1394.42,591.44"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" disallow="pedestrian" speed="9.36" length="17.50" shape="1394.09,575.67 1393.03,579.77 1390.63,582.82 1386.90,584.80 1381.82,585.73"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" disallow="pedestrian" speed="7.40" length="6.49" shape="1381.60,582.54 1384.05,581.93 1385.89,580.50 1386.66,579.06"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.34" shape="1381.60,582.54 1402.93,581.83"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" disallow="pedestrian" speed="9.01" length="5.73" shape="1381.60,582.54 1386.76,582.79 1387.28,583.00"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" disallow="pedestrian" speed="7.40" length="4.10" shape="1386.66,579.06 1387.11,578.23 1387.71,575.13"/>
    </edge>
    <edge id=":J31_17" function="internal">
        <lane id=":J31_17_0" index="0" disallow="pedestrian" speed="9.01" length="11.83" shape="1387.28,583.00 1390.62,584.36 1393.17,587.24 1394.42,591.44"/>
    </edge>
    <edge id=":J31_c0" function="crossing" crossingEdges="J31_J32 J32_J31">
        <lane id=":J31_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1398.94,588.87 1386.24,590.42" outlineShape="1399.18,590.86 1386.48,592.41 1386.17,590.78 1385.68,589.46 1385.07,588.55 1385.99,588.44 1398.70,586.89 1400.82,587.03 1400.62,587.10 1399.86,587.69 1399.37,588.51 1399.14,589.57"/>
    </edge>
    <edge id=":J31_c1" function="crossing" crossingEdges="J31_E1 E1_J31">
        <lane id=":J31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1400.93,580.23 1400.93,586.63" outlineShape="1402.93,580.23 1402.93,586.63 1401.64,586.75 1400.62,587.10 1399.86,587.69 1399.37,588.51 1399.33,588.72 1398.93,586.63 1398.93,580.23 1399.11,578.18 1399.17,578.38 1399.71,579.19 1400.52,579.77 1401.59,580.11"/>
    </edge>
    <edge id=":J31_c2" function="crossing" crossingEdges="J31_J30 J30_J31">
        <lane id=":J31_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1385.95,576.99 1398.70,578.06" outlineShape="1386.11,575.00 1398.87,576.07 1398.89,577.34 1399.17,578.38 1399.71,579.19 1400.52,579.77 1400.66,579.81 1398.54,580.06 1385.78,578.99 1384.95,578.92 1385.39,578.17 1385.85,576.74"/>
    </edge>
    <edge id=":J31_c3" function="crossing" crossingEdges="J31_J21 J21_J31">
        <lane id=":J31_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1383.93,587.19 1383.49,580.80" outlineShape="1381.94,587.33 1381.49,580.94 1382.77,580.70 1383.85,580.15 1384.72,579.31 1385.32,578.30 1386.19,590.91 1386.17,590.78 1385.68,589.46 1385.02,588.46 1384.17,587.77 1383.14,587.39"/>
    </edge>
    <edge id=":J31_w0" function="walkingarea">
        <lane id=":J31_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.03" width="4.00" shape="1381.94,587.33 1382.07,589.32 1384.49,592.65 1386.48,592.41 1386.17,590.78 1385.68,589.46 1385.02,588.46 1384.17,587.77 1383.14,587.39"/>
    </edge>
    <edge id=":J31_w1" function="walkingarea">
        <lane id=":J31_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="1399.18,590.86 1401.17,590.62 1402.93,588.63 1402.93,586.63 1401.64,586.75 1400.62,587.10 1399.86,587.69 1399.37,588.51 1399.14,589.57"/>
    </edge>
    <edge id=":J31_w2" function="walkingarea">
        <lane id=":J31_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.42" width="4.00" shape="1402.93,580.23 1402.93,578.23 1400.86,576.24 1398.87,576.07 1398.89,577.34 1399.17,578.38 1399.71,579.19 1400.52,579.77 1401.59,580.11"/>
    </edge>
    <edge id=":J31_w3" function="walkingarea">
        <lane id=":J31_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.46" width="4.00" shape="1386.11,575.00 1384.12,574.83 1381.35,578.95 1381.49,580.94 1382.77,580.70 1383.85,580.15 1384.72,579.31 1385.39,578.17 1385.85,576.74"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" disallow="pedestrian" speed="6.76" length="5.37" shape="1433.66,844.22 1431.25,844.61 1429.50,845.78 1429.10,846.50"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.15" shape="1433.66,844.22 1412.51,844.45"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" disallow="pedestrian" speed="9.27" length="5.20" shape="1433.66,844.22 1428.50,843.63"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" disallow="pedestrian" speed="6.76" length="4.18" shape="1429.10,846.50 1428.41,847.73 1427.97,850.46"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" disallow="pedestrian" speed="9.27" length="12.43" shape="1428.50,843.63 1424.65,841.87 1422.10,838.92 1420.87,834.80"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" disallow="pedestrian" speed="7.29" length="10.54" shape="1427.23,834.03 1427.95,837.09 1429.26,839.27 1431.17,840.58 1433.66,841.02"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.23" shape="1427.23,834.03 1427.80,838.88 1428.08,842.22 1428.11,845.58 1427.97,850.46"/>
        <lane id=":J32_4_1" index="1" disallow="pedestrian" speed="13.89" length="16.23" shape="1424.05,834.41 1424.61,839.12 1424.88,842.36 1424.91,845.61 1424.77,850.35"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" disallow="pedestrian" speed="8.59" length="17.76" shape="1424.05,834.41 1423.78,838.70 1421.76,841.81 1418.01,843.72 1412.51,844.45"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" disallow="pedestrian" speed="6.40" length="5.08" shape="1412.44,841.25 1415.01,840.83 1416.75,839.67 1416.92,839.31"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.22" shape="1412.44,841.25 1433.66,841.02"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" disallow="pedestrian" speed="8.67" length="5.86" shape="1412.44,841.25 1417.96,841.72 1418.25,841.85"/>
    </edge>
    <edge id=":J32_16" function="internal">
        <lane id=":J32_16_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="1416.92,839.31 1417.64,837.79 1417.70,835.19"/>
    </edge>
    <edge id=":J32_17" function="internal">
        <lane id=":J32_17_0" index="0" disallow="pedestrian" speed="8.67" length="11.71" shape="1418.25,841.85 1421.85,843.39 1424.12,846.27 1424.77,850.35"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" disallow="pedestrian" speed="6.51" length="9.43" shape="1418.37,850.13 1418.08,847.60 1417.01,845.81 1415.15,844.76 1412.51,844.45"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.23" shape="1418.37,850.13 1418.51,845.68 1418.47,842.64 1418.22,839.60 1417.70,835.19"/>
        <lane id=":J32_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.23" shape="1421.57,850.24 1421.71,845.65 1421.68,842.50 1421.42,839.36 1420.87,834.80"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" disallow="pedestrian" speed="8.85" length="17.14" shape="1421.57,850.24 1422.45,846.21 1424.76,843.32 1428.49,841.60 1433.66,841.02"/>
    </edge>
    <edge id=":J32_c0" function="crossing" crossingEdges="J32_E2 E2_J32">
        <lane id=":J32_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1431.66,839.42 1431.66,845.82" outlineShape="1433.66,839.42 1433.66,845.82 1432.46,845.95 1431.46,846.34 1430.67,847.00 1430.10,847.91 1429.73,849.08 1429.66,849.66 1429.66,836.95 1430.37,838.02 1431.27,838.80 1432.37,839.26"/>
    </edge>
    <edge id=":J32_c1" function="crossing" crossingEdges="J32_J31 J31_J32">
        <lane id=":J32_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1416.35,837.37 1429.06,835.82" outlineShape="1416.11,835.38 1428.82,833.83 1429.14,835.54 1429.66,836.94 1430.16,837.70 1429.30,837.80 1416.59,839.35 1414.47,839.22 1414.69,839.14 1415.44,838.54 1415.93,837.72 1416.15,836.66"/>
    </edge>
    <edge id=":J32_c2" function="crossing" crossingEdges="J32_J22 J22_J32">
        <lane id=":J32_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1414.54,846.01 1414.41,839.61" outlineShape="1412.55,846.15 1412.41,839.65 1413.68,839.51 1414.69,839.14 1415.44,838.54 1415.93,837.72 1415.97,837.49 1416.41,839.57 1416.54,845.97 1416.44,848.01 1416.37,847.80 1415.79,847.01 1414.96,846.46 1413.88,846.14"/>
    </edge>
    <edge id=":J32_c3" function="crossing" crossingEdges="J32_J33 J33_J32">
        <lane id=":J32_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1429.64,848.52 1416.84,848.07" outlineShape="1429.57,850.52 1416.77,850.07 1416.70,848.82 1416.37,847.80 1415.79,847.01 1414.96,846.46 1414.80,846.41 1416.91,846.07 1429.71,846.52 1431.18,846.57 1430.67,847.00 1430.10,847.91 1429.73,849.08"/>
    </edge>
    <edge id=":J32_w0" function="walkingarea">
        <lane id=":J32_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.66" width="4.00" shape="1429.57,850.52 1431.57,850.59 1433.66,847.82 1433.66,845.82 1432.46,845.95 1431.46,846.34 1430.67,847.00 1430.10,847.91 1429.73,849.08"/>
    </edge>
    <edge id=":J32_w1" function="walkingarea">
        <lane id=":J32_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.38" width="4.00" shape="1433.66,839.42 1433.66,837.42 1430.80,833.59 1428.82,833.83 1429.14,835.54 1429.66,836.94 1430.37,838.02 1431.27,838.80 1432.37,839.26"/>
    </edge>
    <edge id=":J32_w2" function="walkingarea">
        <lane id=":J32_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="1416.11,835.38 1414.12,835.63 1412.37,837.65 1412.41,839.65 1413.68,839.51 1414.69,839.14 1415.44,838.54 1415.93,837.72 1416.15,836.66"/>
    </edge>
    <edge id=":J32_w3" function="walkingarea">
        <lane id=":J32_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.43" width="4.00" shape="1412.54,846.05 1412.59,848.05 1414.78,850.00 1416.77,850.07 1416.70,848.82 1416.37,847.80 1415.79,847.01 1414.96,846.46 1413.88,846.14"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" disallow="pedestrian" speed="6.54" length="4.77" shape="1405.12,1235.20 1404.77,1232.73 1403.73,1230.95 1403.54,1230.84"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.81" shape="1405.12,1235.20 1405.39,1220.34"/>
        <lane id=":J33_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.81" shape="1408.32,1235.20 1408.58,1220.45"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" disallow="pedestrian" speed="8.71" length="3.79" shape="1408.32,1235.20 1409.06,1231.48"/>
    </edge>
    <edge id=":J33_14" function="internal">
        <lane id=":J33_14_0" index="0" disallow="pedestrian" speed="6.54" length="4.29" shape="1403.54,1230.84 1401.99,1229.88 1399.55,1229.51"/>
    </edge>
    <edge id=":J33_15" function="internal">
        <lane id=":J33_15_0" index="0" disallow="pedestrian" speed="8.71" length="13.22" shape="1409.06,1231.48 1409.08,1231.35 1411.37,1228.60 1415.18,1226.95 1420.51,1226.40"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" disallow="pedestrian" speed="6.56" length="9.18" shape="1420.51,1229.60 1417.98,1229.95 1416.17,1231.00 1415.08,1232.75 1414.72,1235.20"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" disallow="pedestrian" speed="13.89" length="20.95" shape="1420.51,1229.60 1399.55,1229.51"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" disallow="pedestrian" speed="8.64" length="17.16" shape="1420.51,1229.60 1415.17,1229.03 1411.40,1227.31 1409.21,1224.45 1408.58,1220.45"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" disallow="pedestrian" speed="6.47" length="4.86" shape="1414.98,1220.68 1415.25,1223.18 1416.26,1224.97 1416.51,1225.12"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.58" shape="1414.98,1220.68 1414.72,1235.20"/>
        <lane id=":J33_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.58" shape="1411.78,1220.56 1411.52,1235.20"/>
    </edge>
    <edge id=":J33_10" function="internal">
        <lane id=":J33_10_0" index="0" disallow="pedestrian" speed="8.81" length="3.58" shape="1411.78,1220.56 1411.00,1224.06"/>
    </edge>
    <edge id=":J33_16" function="internal">
        <lane id=":J33_16_0" index="0" disallow="pedestrian" speed="6.47" length="4.29" shape="1416.51,1225.12 1418.01,1226.04 1420.51,1226.40"/>
    </edge>
    <edge id=":J33_17" function="internal">
        <lane id=":J33_17_0" index="0" disallow="pedestrian" speed="8.81" length="13.51" shape="1411.00,1224.06 1410.90,1224.52 1408.57,1227.32 1404.78,1228.99 1399.55,1229.51"/>
    </edge>
    <edge id=":J33_11" function="internal">
        <lane id=":J33_11_0" index="0" disallow="pedestrian" speed="6.70" length="9.44" shape="1399.58,1226.31 1402.04,1225.95 1403.83,1224.84 1404.94,1222.97 1405.39,1220.34"/>
    </edge>
    <edge id=":J33_12" function="internal">
        <lane id=":J33_12_0" index="0" disallow="pedestrian" speed="13.89" length="20.93" shape="1399.58,1226.31 1420.51,1226.40"/>
    </edge>
    <edge id=":J33_13" function="internal">
        <lane id=":J33_13_0" index="0" disallow="pedestrian" speed="8.70" length="16.83" shape="1399.58,1226.31 1404.80,1226.90 1408.54,1228.58 1410.77,1231.35 1411.52,1235.20"/>
    </edge>
    <edge id=":J33_c0" function="crossing" crossingEdges="J33_N3 N3_J33">
        <lane id=":J33_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1416.32,1233.20 1403.52,1233.20" outlineShape="1416.42,1235.20 1403.42,1235.20 1403.41,1233.96 1403.08,1232.94 1402.52,1232.15 1401.75,1231.58 1401.43,1231.46 1403.52,1231.20 1416.32,1231.20 1418.44,1231.56 1418.18,1231.64 1417.37,1232.20 1416.79,1232.98 1416.44,1233.98"/>
    </edge>
    <edge id=":J33_c1" function="crossing" crossingEdges="J33_E3 E3_J33">
        <lane id=":J33_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1418.51,1224.80 1418.51,1231.20" outlineShape="1420.51,1224.70 1420.51,1231.30 1419.23,1231.31 1418.18,1231.64 1417.37,1232.20 1416.79,1232.98 1416.69,1233.26 1416.51,1231.20 1416.51,1224.80 1416.86,1222.69 1416.95,1222.99 1417.49,1223.78 1418.26,1224.35 1419.27,1224.69"/>
    </edge>
    <edge id=":J33_c2" function="crossing" crossingEdges="J33_J32 J32_J33">
        <lane id=":J33_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="1403.72,1222.28 1416.51,1222.73" outlineShape="1403.79,1220.28 1416.58,1220.73 1416.65,1221.97 1416.95,1222.99 1417.49,1223.78 1418.26,1224.35 1418.56,1224.45 1416.44,1224.73 1403.65,1224.28 1401.87,1224.22 1402.66,1223.62 1403.25,1222.76 1403.63,1221.64"/>
    </edge>
    <edge id=":J33_c3" function="crossing" crossingEdges="J33_J23 J23_J33">
        <lane id=":J33_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1401.54,1231.12 1401.60,1224.72" outlineShape="1399.54,1231.11 1399.60,1224.71 1399.60,1224.61 1400.83,1224.59 1401.85,1224.23 1402.66,1223.62 1403.25,1222.76 1403.62,1221.65 1403.50,1235.01 1403.41,1233.96 1403.08,1232.94 1402.52,1232.15 1401.75,1231.58 1400.75,1231.23"/>
    </edge>
    <edge id=":J33_w0" function="walkingarea">
        <lane id=":J33_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="1399.54,1231.11 1399.52,1233.11 1401.52,1235.20 1403.52,1235.20 1403.41,1233.96 1403.08,1232.94 1402.52,1232.15 1401.75,1231.58 1400.75,1231.23"/>
    </edge>
    <edge id=":J33_w1" function="walkingarea">
        <lane id=":J33_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="1416.32,1235.20 1418.32,1235.20 1420.51,1233.20 1420.51,1231.20 1419.23,1231.31 1418.18,1231.64 1417.37,1232.20 1416.79,1232.98 1416.44,1233.98"/>
    </edge>
    <edge id=":J33_w2" function="walkingarea">
        <lane id=":J33_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="1420.51,1224.80 1420.51,1222.80 1418.58,1220.80 1416.58,1220.73 1416.65,1221.97 1416.95,1222.99 1417.49,1223.78 1418.26,1224.35 1419.27,1224.69"/>
    </edge>
    <edge id=":J33_w3" function="walkingarea">
        <lane id=":J33_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.57" width="4.00" shape="1403.79,1220.28 1401.79,1220.21 1399.61,1222.71 1399.60,1224.71 1400.83,1224.59 1401.85,1224.23 1402.66,1223.62 1403.25,1222.76 1403.63,1221.64"/>
    </edge>
    <edge id=":N0_w0" function="walkingarea">
        <lane id=":N0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="244.55,1317.12 242.55,1317.12 252.95,1317.12 250.95,1317.12"/>
    </edge>
    <edge id=":N1_w0" function="walkingarea">
        <lane id=":N1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="609.46,1355.04 607.46,1355.04 624.26,1355.04 622.26,1355.04"/>
    </edge>
    <edge id=":N2_w0" function="walkingarea">
        <lane id=":N2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1019.99,1344.48 1017.99,1344.48 1028.39,1344.48 1026.39,1344.48"/>
    </edge>
    <edge id=":N3_w0" function="walkingarea">
        <lane id=":N3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="1403.52,1348.00 1401.52,1348.00 1418.32,1348.00 1416.32,1348.00"/>
    </edge>
    <edge id=":S0_w0" function="walkingarea">
        <lane id=":S0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="249.39,131.50 251.39,131.50 240.99,131.50 242.99,131.50"/>
    </edge>
    <edge id=":S1_w0" function="walkingarea">
        <lane id=":S1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="623.67,140.50 625.67,140.50 608.87,140.50 610.87,140.50"/>
    </edge>
    <edge id=":S2_w0" function="walkingarea">
        <lane id=":S2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1037.41,137.90 1039.41,137.90 1029.01,137.90 1031.01,137.90"/>
    </edge>
    <edge id=":S3_w0" function="walkingarea">
        <lane id=":S3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="1426.97,120.72 1428.97,120.72 1412.17,120.72 1414.17,120.72"/>
    </edge>
    <edge id=":W0_w0" function="walkingarea">
        <lane id=":W0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="126.19,245.10 126.19,243.10 126.19,259.90 126.19,257.90"/>
    </edge>
    <edge id=":W1_w0" function="walkingarea">
        <lane id=":W1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="111.52,566.12 111.52,564.12 111.52,574.52 111.52,572.52"/>
    </edge>
    <edge id=":W2_w0" function="walkingarea">
        <lane id=":W2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="127.23,820.94 127.23,818.94 127.23,829.34 127.23,827.34"/>
    </edge>
    <edge id=":W3_w0" function="walkingarea">
        <lane id=":W3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="127.75,1193.92 127.75,1191.92 127.75,1202.32 127.75,1200.32"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="1">
        <lane id="E0_J30_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="1540.57,248.12 1430.97,248.12"/>
        <lane id="E0_J30_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="1540.57,245.52 1430.97,245.52"/>
        <lane id="E0_J30_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="1540.57,242.32 1430.97,242.32"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="3">
        <lane id="E1_J31_0" index="0" allow="pedestrian" speed="13.89" length="108.90" width="2.00" shape="1511.83,587.63 1402.93,587.63"/>
        <lane id="E1_J31_1" index="1" disallow="pedestrian" speed="13.89" length="108.90" shape="1511.83,585.03 1402.93,585.03"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" allow="pedestrian" speed="13.89" length="109.78" width="2.00" shape="1543.44,846.82 1433.66,846.82"/>
        <lane id="E2_J32_1" index="1" disallow="pedestrian" speed="13.89" length="109.78" shape="1543.44,844.22 1433.66,844.22"/>
    </edge>
    <edge id="E3_J33" from="E3" to="J33" priority="1">
        <lane id="E3_J33_0" index="0" allow="pedestrian" speed="13.89" length="109.41" width="2.00" shape="1529.92,1232.20 1420.51,1232.20"/>
        <lane id="E3_J33_1" index="1" disallow="pedestrian" speed="13.89" length="109.41" shape="1529.92,1229.60 1420.51,1229.60"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="1">
        <lane id="J00_J01_0" index="0" allow="pedestrian" speed="13.89" length="300.28" width="2.00" shape="249.89,262.33 236.05,562.29"/>
        <lane id="J00_J01_1" index="1" disallow="pedestrian" speed="13.89" length="300.28" shape="247.30,262.21 233.45,562.17"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="1">
        <lane id="J00_J10_0" index="0" allow="pedestrian" speed="13.89" length="353.57" width="2.00" shape="253.38,244.27 606.85,252.85"/>
        <lane id="J00_J10_1" index="1" disallow="pedestrian" speed="13.89" length="353.57" shape="253.32,246.87 606.78,255.44"/>
        <lane id="J00_J10_2" index="2" disallow="pedestrian" speed="13.89" length="353.57" shape="253.24,250.07 606.71,258.64"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="1">
        <lane id="J00_S0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="241.99,241.10 241.99,131.50"/>
        <lane id="J00_S0_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="244.59,241.10 244.59,131.50"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="1">
        <lane id="J00_W0_0" index="0" allow="pedestrian" speed="13.89" length="112.41" width="2.00" shape="238.60,258.90 126.19,258.90"/>
        <lane id="J00_W0_1" index="1" disallow="pedestrian" speed="13.89" length="112.41" shape="238.60,256.30 126.19,256.30"/>
        <lane id="J00_W0_2" index="2" disallow="pedestrian" speed="13.89" length="112.41" shape="238.60,253.10 126.19,253.10"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="1">
        <lane id="J01_J00_0" index="0" allow="pedestrian" speed="13.89" length="300.28" width="2.00" shape="227.66,561.90 241.50,261.94"/>
        <lane id="J01_J00_1" index="1" disallow="pedestrian" speed="13.89" length="300.28" shape="230.26,562.02 244.10,262.06"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="1">
        <lane id="J01_J02_0" index="0" allow="pedestrian" speed="13.89" length="240.02" width="2.00" shape="236.19,576.80 250.96,816.37"/>
        <lane id="J01_J02_1" index="1" disallow="pedestrian" speed="13.89" length="240.02" shape="233.59,576.96 248.36,816.53"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" allow="pedestrian" speed="13.89" length="384.17" width="2.00" shape="239.44,565.43 623.30,580.73"/>
        <lane id="J01_J11_1" index="1" disallow="pedestrian" speed="13.89" length="384.17" shape="239.33,568.03 623.20,583.33"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="3">
        <lane id="J01_W1_0" index="0" allow="pedestrian" speed="13.89" length="113.03" width="2.00" shape="224.55,573.52 111.52,573.52"/>
        <lane id="J01_W1_1" index="1" disallow="pedestrian" speed="13.89" length="113.03" shape="224.55,570.92 111.52,570.92"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="1">
        <lane id="J02_J01_0" index="0" allow="pedestrian" speed="13.89" length="240.02" width="2.00" shape="242.57,816.88 227.81,577.32"/>
        <lane id="J02_J01_1" index="1" disallow="pedestrian" speed="13.89" length="240.02" shape="245.17,816.72 230.40,577.16"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="1">
        <lane id="J02_J03_0" index="0" allow="pedestrian" speed="13.89" length="358.48" width="2.00" shape="251.44,831.43 251.94,1189.91"/>
        <lane id="J02_J03_1" index="1" disallow="pedestrian" speed="13.89" length="358.48" shape="248.84,831.44 249.34,1189.91"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" allow="pedestrian" speed="13.89" length="384.37" width="2.00" shape="254.60,820.07 638.92,826.65"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="384.37" shape="254.55,822.67 638.87,829.25"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" allow="pedestrian" speed="13.89" length="112.47" width="2.00" shape="239.70,828.34 127.23,828.34"/>
        <lane id="J02_W2_1" index="1" disallow="pedestrian" speed="13.89" length="112.47" shape="239.70,825.74 127.23,825.74"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="1">
        <lane id="J03_J02_0" index="0" allow="pedestrian" speed="13.89" length="358.48" width="2.00" shape="243.54,1189.92 243.04,831.44"/>
        <lane id="J03_J02_1" index="1" disallow="pedestrian" speed="13.89" length="358.48" shape="246.14,1189.91 245.64,831.44"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="1">
        <lane id="J03_J13_0" index="0" allow="pedestrian" speed="13.89" length="351.79" width="2.00" shape="255.90,1193.74 605.84,1229.79"/>
        <lane id="J03_J13_1" index="1" disallow="pedestrian" speed="13.89" length="351.79" shape="255.64,1196.32 605.58,1232.37"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="1">
        <lane id="J03_N0_0" index="0" allow="pedestrian" speed="13.89" length="112.24" width="2.00" shape="251.95,1204.88 251.95,1317.12"/>
        <lane id="J03_N0_1" index="1" disallow="pedestrian" speed="13.89" length="112.24" shape="249.35,1204.88 249.35,1317.12"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="1">
        <lane id="J03_W3_0" index="0" allow="pedestrian" speed="13.89" length="112.79" width="2.00" shape="240.54,1201.32 127.75,1201.32"/>
        <lane id="J03_W3_1" index="1" disallow="pedestrian" speed="13.89" length="112.79" shape="240.54,1198.72 127.75,1198.72"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="1">
        <lane id="J10_J00_0" index="0" allow="pedestrian" speed="13.89" length="353.57" width="2.00" shape="606.49,267.64 253.03,259.07"/>
        <lane id="J10_J00_1" index="1" disallow="pedestrian" speed="13.89" length="353.57" shape="606.55,265.04 253.09,256.47"/>
        <lane id="J10_J00_2" index="2" disallow="pedestrian" speed="13.89" length="353.57" shape="606.63,261.84 253.17,253.27"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="1">
        <lane id="J10_J11_0" index="0" allow="pedestrian" speed="13.89" length="306.51" width="2.00" shape="625.22,270.89 641.02,577.00"/>
        <lane id="J10_J11_1" index="1" disallow="pedestrian" speed="13.89" length="306.51" shape="622.62,271.03 638.42,577.13"/>
        <lane id="J10_J11_2" index="2" disallow="pedestrian" speed="13.89" length="306.51" shape="619.42,271.19 635.23,577.30"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="1">
        <lane id="J10_J20_0" index="0" allow="pedestrian" speed="13.89" length="398.94" width="2.00" shape="628.01,253.03 1026.95,250.55"/>
        <lane id="J10_J20_1" index="1" disallow="pedestrian" speed="13.89" length="398.94" shape="628.03,255.63 1026.97,253.15"/>
        <lane id="J10_J20_2" index="2" disallow="pedestrian" speed="13.89" length="398.94" shape="628.05,258.83 1026.99,256.35"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="1">
        <lane id="J10_S1_0" index="0" allow="pedestrian" speed="13.89" length="109.39" width="2.00" shape="609.87,249.89 609.87,140.50"/>
        <lane id="J10_S1_1" index="1" disallow="pedestrian" speed="13.89" length="109.39" shape="612.47,249.89 612.47,140.50"/>
        <lane id="J10_S1_2" index="2" disallow="pedestrian" speed="13.89" length="109.39" shape="615.67,249.89 615.67,140.50"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="3">
        <lane id="J11_J01_0" index="0" allow="pedestrian" speed="13.89" length="384.17" width="2.00" shape="622.97,589.12 239.10,573.83"/>
        <lane id="J11_J01_1" index="1" disallow="pedestrian" speed="13.89" length="384.17" shape="623.07,586.52 239.21,571.23"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="1">
        <lane id="J11_J10_0" index="0" allow="pedestrian" speed="13.89" length="306.51" width="2.00" shape="626.24,577.76 610.44,271.66"/>
        <lane id="J11_J10_1" index="1" disallow="pedestrian" speed="13.89" length="306.51" shape="628.83,577.63 613.03,271.52"/>
        <lane id="J11_J10_2" index="2" disallow="pedestrian" speed="13.89" length="306.51" shape="632.03,577.46 616.23,271.36"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="1">
        <lane id="J11_J12_0" index="0" allow="pedestrian" speed="13.89" length="230.03" width="2.00" shape="641.95,593.13 656.57,822.69"/>
        <lane id="J11_J12_1" index="1" disallow="pedestrian" speed="13.89" length="230.03" shape="639.36,593.29 653.98,822.85"/>
        <lane id="J11_J12_2" index="2" disallow="pedestrian" speed="13.89" length="230.03" shape="636.16,593.50 650.78,823.06"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" allow="pedestrian" speed="13.89" length="383.79" width="2.00" shape="645.35,581.80 1028.52,603.64"/>
        <lane id="J11_J21_1" index="1" disallow="pedestrian" speed="13.89" length="383.79" shape="645.20,584.39 1028.37,606.23"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" allow="pedestrian" speed="13.89" length="384.37" width="2.00" shape="638.77,835.05 254.45,828.46"/>
        <lane id="J12_J02_1" index="1" disallow="pedestrian" speed="13.89" length="384.37" shape="638.82,832.45 254.50,825.86"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="1">
        <lane id="J12_J11_0" index="0" allow="pedestrian" speed="13.89" length="230.03" width="2.00" shape="641.80,823.63 627.18,594.07"/>
        <lane id="J12_J11_1" index="1" disallow="pedestrian" speed="13.89" length="230.03" shape="644.40,823.46 629.77,593.90"/>
        <lane id="J12_J11_2" index="2" disallow="pedestrian" speed="13.89" length="230.03" shape="647.59,823.26 632.97,593.70"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="1">
        <lane id="J12_J13_0" index="0" allow="pedestrian" speed="13.89" length="389.49" width="2.00" shape="656.42,839.40 623.91,1227.53"/>
        <lane id="J12_J13_1" index="1" disallow="pedestrian" speed="13.89" length="389.49" shape="653.82,839.18 621.32,1227.31"/>
        <lane id="J12_J13_2" index="2" disallow="pedestrian" speed="13.89" length="389.49" shape="650.64,838.92 618.13,1227.05"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" allow="pedestrian" speed="13.89" length="356.29" width="2.00" shape="660.15,827.40 1015.92,846.50"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="356.29" shape="660.01,829.99 1015.78,849.10"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="1">
        <lane id="J13_J03_0" index="0" allow="pedestrian" speed="13.89" length="351.79" width="2.00" shape="604.98,1238.14 255.04,1202.09"/>
        <lane id="J13_J03_1" index="1" disallow="pedestrian" speed="13.89" length="351.79" shape="605.25,1235.56 255.31,1199.51"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="1">
        <lane id="J13_J12_0" index="0" allow="pedestrian" speed="13.89" length="389.49" width="2.00" shape="609.17,1226.30 641.67,838.17"/>
        <lane id="J13_J12_1" index="1" disallow="pedestrian" speed="13.89" length="389.49" shape="611.76,1226.51 644.26,838.38"/>
        <lane id="J13_J12_2" index="2" disallow="pedestrian" speed="13.89" length="389.49" shape="614.95,1226.78 647.45,838.65"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="1">
        <lane id="J13_J23_0" index="0" allow="pedestrian" speed="13.89" length="389.11" width="2.00" shape="626.77,1230.56 1015.75,1220.47"/>
        <lane id="J13_J23_1" index="1" disallow="pedestrian" speed="13.89" length="389.11" shape="626.84,1233.15 1015.81,1223.07"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="1">
        <lane id="J13_N1_0" index="0" allow="pedestrian" speed="13.89" length="113.02" width="2.00" shape="623.26,1242.02 623.26,1355.04"/>
        <lane id="J13_N1_1" index="1" disallow="pedestrian" speed="13.89" length="113.02" shape="620.66,1242.02 620.66,1355.04"/>
        <lane id="J13_N1_2" index="2" disallow="pedestrian" speed="13.89" length="113.02" shape="617.46,1242.02 617.46,1355.04"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="1">
        <lane id="J20_J10_0" index="0" allow="pedestrian" speed="13.89" length="398.94" width="2.00" shape="1027.04,265.34 628.11,267.83"/>
        <lane id="J20_J10_1" index="1" disallow="pedestrian" speed="13.89" length="398.94" shape="1027.03,262.74 628.09,265.23"/>
        <lane id="J20_J10_2" index="2" disallow="pedestrian" speed="13.89" length="398.94" shape="1027.01,259.54 628.07,262.03"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="1">
        <lane id="J20_J21_0" index="0" allow="pedestrian" speed="13.89" length="332.40" width="2.00" shape="1038.46,268.29 1039.97,600.69"/>
        <lane id="J20_J21_1" index="1" disallow="pedestrian" speed="13.89" length="332.40" shape="1035.86,268.30 1037.37,600.70"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="1">
        <lane id="J20_J30_0" index="0" allow="pedestrian" speed="13.89" length="367.61" width="2.00" shape="1041.45,250.17 1408.70,233.84"/>
        <lane id="J20_J30_1" index="1" disallow="pedestrian" speed="13.89" length="367.61" shape="1041.57,252.77 1408.82,236.44"/>
        <lane id="J20_J30_2" index="2" disallow="pedestrian" speed="13.89" length="367.61" shape="1041.71,255.96 1408.96,239.63"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="1">
        <lane id="J20_S2_0" index="0" allow="pedestrian" speed="13.89" length="109.36" width="2.00" shape="1030.01,247.26 1030.01,137.90"/>
        <lane id="J20_S2_1" index="1" disallow="pedestrian" speed="13.89" length="109.36" shape="1032.61,247.26 1032.61,137.90"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="3">
        <lane id="J21_J11_0" index="0" allow="pedestrian" speed="13.89" length="383.79" width="2.00" shape="1028.04,612.02 644.87,590.18"/>
        <lane id="J21_J11_1" index="1" disallow="pedestrian" speed="13.89" length="383.79" shape="1028.19,609.43 645.02,587.59"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="1">
        <lane id="J21_J20_0" index="0" allow="pedestrian" speed="13.89" length="332.40" width="2.00" shape="1031.57,600.73 1030.06,268.33"/>
        <lane id="J21_J20_1" index="1" disallow="pedestrian" speed="13.89" length="332.40" shape="1034.17,600.72 1032.66,268.32"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="1">
        <lane id="J21_J22_0" index="0" allow="pedestrian" speed="13.89" length="228.38" width="2.00" shape="1039.61,615.65 1027.49,843.71"/>
        <lane id="J21_J22_1" index="1" disallow="pedestrian" speed="13.89" length="228.38" shape="1037.02,615.51 1024.89,843.57"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="3">
        <lane id="J21_J31_0" index="0" allow="pedestrian" speed="13.89" length="339.20" width="2.00" shape="1043.04,603.54 1381.42,579.95"/>
        <lane id="J21_J31_1" index="1" disallow="pedestrian" speed="13.89" length="339.20" shape="1043.22,606.14 1381.60,582.54"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" allow="pedestrian" speed="13.89" length="356.29" width="2.00" shape="1015.47,854.89 659.70,835.78"/>
        <lane id="J22_J12_1" index="1" disallow="pedestrian" speed="13.89" length="356.29" shape="1015.61,852.29 659.84,833.19"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="1">
        <lane id="J22_J21_0" index="0" allow="pedestrian" speed="13.89" length="228.38" width="2.00" shape="1019.10,843.27 1031.22,615.21"/>
        <lane id="J22_J21_1" index="1" disallow="pedestrian" speed="13.89" length="228.38" shape="1021.70,843.40 1033.82,615.35"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="1">
        <lane id="J22_J23_0" index="0" allow="pedestrian" speed="13.89" length="359.16" width="2.00" shape="1027.10,858.17 1027.38,1217.33"/>
        <lane id="J22_J23_1" index="1" disallow="pedestrian" speed="13.89" length="359.16" shape="1024.50,858.17 1024.78,1217.33"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" allow="pedestrian" speed="13.89" length="382.07" width="2.00" shape="1030.40,846.72 1412.39,838.65"/>
        <lane id="J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="382.07" shape="1030.46,849.32 1412.44,841.25"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="1">
        <lane id="J23_J13_0" index="0" allow="pedestrian" speed="13.89" length="389.11" width="2.00" shape="1015.96,1228.87 626.99,1238.95"/>
        <lane id="J23_J13_1" index="1" disallow="pedestrian" speed="13.89" length="389.11" shape="1015.90,1226.27 626.92,1236.35"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="1">
        <lane id="J23_J22_0" index="0" allow="pedestrian" speed="13.89" length="359.16" width="2.00" shape="1018.98,1217.33 1018.70,858.18"/>
        <lane id="J23_J22_1" index="1" disallow="pedestrian" speed="13.89" length="359.16" shape="1021.58,1217.33 1021.30,858.18"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="1">
        <lane id="J23_J33_0" index="0" allow="pedestrian" speed="13.89" length="369.15" width="2.00" shape="1030.48,1220.35 1399.61,1223.71"/>
        <lane id="J23_J33_1" index="1" disallow="pedestrian" speed="13.89" length="369.15" shape="1030.45,1222.95 1399.58,1226.31"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="1">
        <lane id="J23_N2_0" index="0" allow="pedestrian" speed="13.89" length="112.66" width="2.00" shape="1027.39,1231.82 1027.39,1344.48"/>
        <lane id="J23_N2_1" index="1" disallow="pedestrian" speed="13.89" length="112.66" shape="1024.79,1231.82 1024.79,1344.48"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="1">
        <lane id="J30_E0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="1430.97,233.32 1540.57,233.32"/>
        <lane id="J30_E0_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="1430.97,235.92 1540.57,235.92"/>
        <lane id="J30_E0_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="1430.97,239.12 1540.57,239.12"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="1">
        <lane id="J30_J20_0" index="0" allow="pedestrian" speed="13.89" length="367.61" width="2.00" shape="1409.36,248.63 1042.11,264.96"/>
        <lane id="J30_J20_1" index="1" disallow="pedestrian" speed="13.89" length="367.61" shape="1409.24,246.03 1041.99,262.36"/>
        <lane id="J30_J20_2" index="2" disallow="pedestrian" speed="13.89" length="367.61" shape="1409.10,242.83 1041.85,259.16"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="1">
        <lane id="J30_J31_0" index="0" allow="pedestrian" speed="13.89" length="324.44" width="2.00" shape="1426.98,252.85 1399.87,576.15"/>
        <lane id="J30_J31_1" index="1" disallow="pedestrian" speed="13.89" length="324.44" shape="1424.39,252.63 1397.28,575.94"/>
        <lane id="J30_J31_2" index="2" disallow="pedestrian" speed="13.89" length="324.44" shape="1421.20,252.36 1394.09,575.67"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="1">
        <lane id="J30_S3_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="1413.17,230.32 1413.17,120.72"/>
        <lane id="J30_S3_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="1415.77,230.32 1415.77,120.72"/>
        <lane id="J30_S3_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="1418.97,230.32 1418.97,120.72"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="3">
        <lane id="J31_E1_0" index="0" allow="pedestrian" speed="13.89" length="108.90" width="2.00" shape="1402.93,579.23 1511.83,579.23"/>
        <lane id="J31_E1_1" index="1" disallow="pedestrian" speed="13.89" length="108.90" shape="1402.93,581.83 1511.83,581.83"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="3">
        <lane id="J31_J21_0" index="0" allow="pedestrian" speed="13.89" length="339.20" width="2.00" shape="1382.00,588.33 1043.62,611.92"/>
        <lane id="J31_J21_1" index="1" disallow="pedestrian" speed="13.89" length="339.20" shape="1381.82,585.73 1043.44,609.33"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="1">
        <lane id="J31_J30_0" index="0" allow="pedestrian" speed="13.89" length="324.44" width="2.00" shape="1385.12,574.92 1412.23,251.61"/>
        <lane id="J31_J30_1" index="1" disallow="pedestrian" speed="13.89" length="324.44" shape="1387.71,575.13 1414.82,251.83"/>
        <lane id="J31_J30_2" index="2" disallow="pedestrian" speed="13.89" length="324.44" shape="1390.90,575.40 1418.01,252.10"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="1">
        <lane id="J31_J32_0" index="0" allow="pedestrian" speed="13.89" length="244.78" width="2.00" shape="1400.18,590.74 1429.81,833.71"/>
        <lane id="J31_J32_1" index="1" disallow="pedestrian" speed="13.89" length="244.78" shape="1397.60,591.05 1427.23,834.03"/>
        <lane id="J31_J32_2" index="2" disallow="pedestrian" speed="13.89" length="244.78" shape="1394.42,591.44 1424.05,834.41"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" allow="pedestrian" speed="13.89" length="109.78" width="2.00" shape="1433.66,838.42 1543.44,838.42"/>
        <lane id="J32_E2_1" index="1" disallow="pedestrian" speed="13.89" length="109.78" shape="1433.66,841.02 1543.44,841.02"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" allow="pedestrian" speed="13.89" length="382.07" width="2.00" shape="1412.57,847.05 1030.58,855.12"/>
        <lane id="J32_J22_1" index="1" disallow="pedestrian" speed="13.89" length="382.07" shape="1412.51,844.45 1030.52,852.52"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="1">
        <lane id="J32_J31_0" index="0" allow="pedestrian" speed="13.89" length="244.78" width="2.00" shape="1415.12,835.50 1385.48,592.53"/>
        <lane id="J32_J31_1" index="1" disallow="pedestrian" speed="13.89" length="244.78" shape="1417.70,835.19 1388.07,592.21"/>
        <lane id="J32_J31_2" index="2" disallow="pedestrian" speed="13.89" length="244.78" shape="1420.87,834.80 1391.24,591.83"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="1">
        <lane id="J32_J33_0" index="0" allow="pedestrian" speed="13.89" length="370.44" width="2.00" shape="1430.57,850.56 1417.58,1220.77"/>
        <lane id="J32_J33_1" index="1" disallow="pedestrian" speed="13.89" length="370.44" shape="1427.97,850.46 1414.98,1220.68"/>
        <lane id="J32_J33_2" index="2" disallow="pedestrian" speed="13.89" length="370.44" shape="1424.77,850.35 1411.78,1220.56"/>
    </edge>
    <edge id="J33_E3" from="J33" to="E3" priority="1">
        <lane id="J33_E3_0" index="0" allow="pedestrian" speed="13.89" length="109.41" width="2.00" shape="1420.51,1223.80 1529.92,1223.80"/>
        <lane id="J33_E3_1" index="1" disallow="pedestrian" speed="13.89" length="109.41" shape="1420.51,1226.40 1529.92,1226.40"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="1">
        <lane id="J33_J23_0" index="0" allow="pedestrian" speed="13.89" length="369.15" width="2.00" shape="1399.53,1232.11 1030.40,1228.75"/>
        <lane id="J33_J23_1" index="1" disallow="pedestrian" speed="13.89" length="369.15" shape="1399.55,1229.51 1030.42,1226.15"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="1">
        <lane id="J33_J32_0" index="0" allow="pedestrian" speed="13.89" length="370.44" width="2.00" shape="1402.79,1220.25 1415.78,850.04"/>
        <lane id="J33_J32_1" index="1" disallow="pedestrian" speed="13.89" length="370.44" shape="1405.39,1220.34 1418.37,850.13"/>
        <lane id="J33_J32_2" index="2" disallow="pedestrian" speed="13.89" length="370.44" shape="1408.58,1220.45 1421.57,850.24"/>
    </edge>
    <edge id="J33_N3" from="J33" to="N3" priority="1">
        <lane id="J33_N3_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1417.32,1235.20 1417.32,1348.00"/>
        <lane id="J33_N3_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1414.72,1235.20 1414.72,1348.00"/>
        <lane id="J33_N3_2" index="2" disallow="pedestrian" speed="13.89" length="112.80" shape="1411.52,1235.20 1411.52,1348.00"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="1">
        <lane id="N0_J03_0" index="0" allow="pedestrian" speed="13.89" length="112.24" width="2.00" shape="243.55,1317.12 243.55,1204.88"/>
        <lane id="N0_J03_1" index="1" disallow="pedestrian" speed="13.89" length="112.24" shape="246.15,1317.12 246.15,1204.88"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="1">
        <lane id="N1_J13_0" index="0" allow="pedestrian" speed="13.89" length="113.02" width="2.00" shape="608.46,1355.04 608.46,1242.02"/>
        <lane id="N1_J13_1" index="1" disallow="pedestrian" speed="13.89" length="113.02" shape="611.06,1355.04 611.06,1242.02"/>
        <lane id="N1_J13_2" index="2" disallow="pedestrian" speed="13.89" length="113.02" shape="614.26,1355.04 614.26,1242.02"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="1">
        <lane id="N2_J23_0" index="0" allow="pedestrian" speed="13.89" length="112.66" width="2.00" shape="1018.99,1344.48 1018.99,1231.82"/>
        <lane id="N2_J23_1" index="1" disallow="pedestrian" speed="13.89" length="112.66" shape="1021.59,1344.48 1021.59,1231.82"/>
    </edge>
    <edge id="N3_J33" from="N3" to="J33" priority="1">
        <lane id="N3_J33_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1402.52,1348.00 1402.52,1235.20"/>
        <lane id="N3_J33_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1405.12,1348.00 1405.12,1235.20"/>
        <lane id="N3_J33_2" index="2" disallow="pedestrian" speed="13.89" length="112.80" shape="1408.32,1348.00 1408.32,1235.20"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="1">
        <lane id="S0_J00_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="250.39,131.50 250.39,241.10"/>
        <lane id="S0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="247.79,131.50 247.79,241.10"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="1">
        <lane id="S1_J10_0" index="0" allow="pedestrian" speed="13.89" length="109.39" width="2.00" shape="624.67,140.50 624.67,249.89"/>
        <lane id="S1_J10_1" index="1" disallow="pedestrian" speed="13.89" length="109.39" shape="622.07,140.50 622.07,249.89"/>
        <lane id="S1_J10_2" index="2" disallow="pedestrian" speed="13.89" length="109.39" shape="618.87,140.50 618.87,249.89"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="1">
        <lane id="S2_J20_0" index="0" allow="pedestrian" speed="13.89" length="109.36" width="2.00" shape="1038.41,137.90 1038.41,247.26"/>
        <lane id="S2_J20_1" index="1" disallow="pedestrian" speed="13.89" length="109.36" shape="1035.81,137.90 1035.81,247.26"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="1">
        <lane id="S3_J30_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="1427.97,120.72 1427.97,230.32"/>
        <lane id="S3_J30_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="1425.37,120.72 1425.37,230.32"/>
        <lane id="S3_J30_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="1422.17,120.72 1422.17,230.32"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="1">
        <lane id="W0_J00_0" index="0" allow="pedestrian" speed="13.89" length="112.41" width="2.00" shape="126.19,244.10 238.60,244.10"/>
        <lane id="W0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="112.41" shape="126.19,246.70 238.60,246.70"/>
        <lane id="W0_J00_2" index="2" disallow="pedestrian" speed="13.89" length="112.41" shape="126.19,249.90 238.60,249.90"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" allow="pedestrian" speed="13.89" length="113.03" width="2.00" shape="111.52,565.12 224.55,565.12"/>
        <lane id="W1_J01_1" index="1" disallow="pedestrian" speed="13.89" length="113.03" shape="111.52,567.72 224.55,567.72"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" allow="pedestrian" speed="13.89" length="112.47" width="2.00" shape="127.23,819.94 239.70,819.94"/>
        <lane id="W2_J02_1" index="1" disallow="pedestrian" speed="13.89" length="112.47" shape="127.23,822.54 239.70,822.54"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="1">
        <lane id="W3_J03_0" index="0" allow="pedestrian" speed="13.89" length="112.79" width="2.00" shape="127.75,1192.92 240.54,1192.92"/>
        <lane id="W3_J03_1" index="1" disallow="pedestrian" speed="13.89" length="112.79" shape="127.75,1195.52 240.54,1195.52"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J13" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J21" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="1540.57" y="240.72" incLanes="J30_E0_0 J30_E0_1 J30_E0_2" intLanes="" shape="1540.57,240.72 1540.57,232.32 1540.57,240.72"/>
    <junction id="E1" type="dead_end" x="1511.83" y="583.43" incLanes="J31_E1_0 J31_E1_1" intLanes="" shape="1511.83,583.43 1511.83,578.23 1511.83,583.43"/>
    <junction id="E2" type="dead_end" x="1543.44" y="842.62" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="1543.44,842.62 1543.44,837.42 1543.44,842.62"/>
    <junction id="E3" type="dead_end" x="1529.92" y="1228.00" incLanes="J33_E3_0 J33_E3_1" intLanes="" shape="1529.92,1228.00 1529.92,1222.80 1529.92,1228.00"/>
    <junction id="J00" type="traffic_light" x="246.19" y="251.50" incLanes="J10_J00_0 J10_J00_1 J10_J00_2 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1 W0_J00_2 J01_J00_0 J01_J00_1 :J00_w1_0 :J00_w2_0 :J00_w3_0 :J00_w0_0" intLanes=":J00_14_0 :J00_1_0 :J00_1_1 :J00_15_0 :J00_16_0 :J00_5_0 :J00_17_0 :J00_18_0 :J00_8_0 :J00_8_1 :J00_19_0 :J00_20_0 :J00_12_0 :J00_21_0 :J00_c0_0 :J00_c1_0 :J00_c2_0 :J00_c3_0" shape="253.00,260.07 253.41,243.27 252.29,243.01 251.89,242.70 251.61,242.29 251.45,241.75 251.39,241.10 240.99,241.10 240.72,242.21 240.39,242.60 239.93,242.88 239.33,243.04 238.60,243.10 238.60,259.90 239.70,260.12 240.07,260.40 240.33,260.79 240.48,261.29 240.50,261.90 250.89,262.38 251.18,261.07 251.47,260.62 251.88,260.30 252.39,260.12">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J01" type="traffic_light" x="231.52" y="569.32" incLanes="J02_J01_0 J02_J01_1 J11_J01_0 J11_J01_1 J00_J01_0 J00_J01_1 W1_J01_0 W1_J01_1 :J01_w1_0 :J01_w2_0 :J01_w3_0 :J01_w0_0" intLanes=":J01_12_0 :J01_1_0 :J01_13_0 :J01_14_0 :J01_4_0 :J01_15_0 :J01_16_0 :J01_7_0 :J01_17_0 :J01_18_0 :J01_10_0 :J01_19_0 :J01_c0_0 :J01_c1_0 :J01_c2_0 :J01_c3_0" shape="226.81,577.38 237.19,576.74 237.34,575.64 237.59,575.26 237.97,575.00 238.46,574.86 239.06,574.82 239.48,564.43 238.09,564.16 237.61,563.86 237.28,563.46 237.09,562.95 237.05,562.33 226.66,561.86 226.38,563.11 226.08,563.55 225.68,563.87 225.17,564.06 224.55,564.12 224.55,574.52 225.73,574.84 226.16,575.24 226.48,575.79 226.70,576.51">
        <request index="0"  response="1001000000010000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011110011110000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000100000101" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111100000100" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110010000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100110000110111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000101000100" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000100011100" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J02" type="priority" x="247.23" y="824.14" incLanes="J03_J02_0 J03_J02_1 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 W2_J02_0 W2_J02_1 :J02_w1_0 :J02_w2_0 :J02_w3_0 :J02_w0_0" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_12_0 :J02_4_0 :J02_13_0 :J02_6_0 :J02_7_0 :J02_8_0 :J02_14_0 :J02_10_0 :J02_15_0 :J02_c0_0 :J02_c1_0 :J02_c2_0 :J02_c3_0" shape="242.04,831.44 252.44,831.43 252.66,830.32 252.94,829.94 253.33,829.67 253.83,829.51 254.44,829.46 254.62,819.07 253.21,818.74 252.71,818.35 252.33,817.82 252.08,817.14 251.96,816.30 241.58,816.94 241.42,818.05 241.17,818.44 240.80,818.72 240.31,818.88 239.70,818.94 239.70,829.34 241.00,829.57 241.45,829.87 241.78,830.28 241.97,830.80">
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
    <junction id="J03" type="priority_stop" x="247.75" y="1197.12" incLanes="N0_J03_0 N0_J03_1 J13_J03_0 J13_J03_1 J02_J03_0 J02_J03_1 W3_J03_0 W3_J03_1 :J03_w1_0 :J03_w2_0 :J03_w3_0 :J03_w0_0" intLanes=":J03_12_0 :J03_1_0 :J03_13_0 :J03_3_0 :J03_4_0 :J03_5_0 :J03_14_0 :J03_7_0 :J03_15_0 :J03_9_0 :J03_10_0 :J03_11_0 :J03_c0_0 :J03_c1_0 :J03_c2_0 :J03_c3_0" shape="242.55,1204.88 252.95,1204.88 253.17,1203.79 253.45,1203.43 253.83,1203.20 254.33,1203.08 254.94,1203.09 256.01,1192.74 254.30,1192.29 253.71,1191.88 253.28,1191.34 253.03,1190.68 252.94,1189.91 242.54,1189.92 242.32,1191.03 242.04,1191.42 241.65,1191.70 241.15,1191.86 240.54,1191.92 240.54,1202.32 241.66,1202.60 242.05,1202.96 242.33,1203.46 242.49,1204.10">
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
    <junction id="J10" type="priority" x="617.27" y="260.50" incLanes="J11_J10_0 J11_J10_1 J11_J10_2 J20_J10_0 J20_J10_1 J20_J10_2 S1_J10_0 S1_J10_1 S1_J10_2 J00_J10_0 J00_J10_1 J00_J10_2 :J10_w1_0 :J10_w2_0 :J10_w3_0 :J10_w0_0" intLanes=":J10_0_0 :J10_1_0 :J10_1_1 :J10_3_0 :J10_16_0 :J10_5_0 :J10_5_1 :J10_17_0 :J10_8_0 :J10_9_0 :J10_9_1 :J10_11_0 :J10_18_0 :J10_13_0 :J10_13_1 :J10_19_0 :J10_c0_0 :J10_c1_0 :J10_c2_0 :J10_c3_0" shape="609.44,271.71 626.22,270.84 626.38,269.73 626.64,269.34 627.01,269.06 627.50,268.89 628.11,268.83 628.01,252.03 626.71,251.80 626.25,251.51 625.93,251.09 625.73,250.55 625.67,249.89 608.87,249.89 608.65,251.00 608.37,251.38 607.98,251.65 607.48,251.80 606.87,251.85 606.46,268.64 608.05,269.01 608.62,269.44 609.04,270.03 609.31,270.79">
        <request index="0"  response="10000000000001100000" foes="10010000000001100000" cont="0"/>
        <request index="1"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00001111000011100000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00101110011011100000" foes="00111110011011100000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000000000000000" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110000000000000" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="00100110000000000000" foes="01100110000000000000" cont="0"/>
        <request index="9"  response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00001110000011110000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10001110000011100110" foes="11001110000011100110" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000000000000110" cont="1"/>
        <request index="13" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000000000000000" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000000001100000" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J11" type="traffic_light" x="634.04" y="585.36" incLanes="J12_J11_0 J12_J11_1 J12_J11_2 J21_J11_0 J21_J11_1 J10_J11_0 J10_J11_1 J10_J11_2 J01_J11_0 J01_J11_1 :J11_w1_0 :J11_w2_0 :J11_w3_0 :J11_w0_0" intLanes=":J11_14_0 :J11_1_0 :J11_1_1 :J11_15_0 :J11_16_0 :J11_5_0 :J11_17_0 :J11_18_0 :J11_8_0 :J11_8_1 :J11_19_0 :J11_20_0 :J11_12_0 :J11_21_0 :J11_c0_0 :J11_c1_0 :J11_c2_0 :J11_c3_0" shape="626.18,594.13 642.95,593.06 643.10,591.97 643.35,591.60 643.72,591.34 644.21,591.20 644.82,591.18 645.41,580.80 643.61,580.29 642.96,579.74 642.48,579.01 642.16,578.07 642.02,576.95 625.24,577.81 625.07,578.91 624.82,579.29 624.44,579.55 623.95,579.70 623.34,579.73 622.93,590.12 624.63,590.62 625.24,591.18 625.71,591.96 626.02,592.94">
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
    <junction id="J12" type="priority" x="649.69" y="831.04" incLanes="J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J11_J12_2 J02_J12_0 J02_J12_1 J13_J12_0 J13_J12_1 J13_J12_2 :J12_w1_0 :J12_w2_0 :J12_w3_0 :J12_w0_0" intLanes=":J12_14_0 :J12_1_0 :J12_15_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_6_0 :J12_16_0 :J12_8_0 :J12_17_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_13_0 :J12_c0_0 :J12_c1_0 :J12_c2_0 :J12_c3_0" shape="659.64,836.78 660.20,826.40 658.84,825.92 658.34,825.39 657.97,824.66 657.71,823.74 657.57,822.63 640.80,823.69 640.65,824.80 640.40,825.18 640.03,825.45 639.54,825.61 638.93,825.65 638.75,836.05 639.89,836.29 640.28,836.58 640.53,836.97 640.66,837.47 640.67,838.08 657.41,839.48 657.76,837.94 658.09,837.40 658.51,837.03 659.03,836.83">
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
    <junction id="J13" type="traffic_light" x="615.86" y="1235.04" incLanes="N1_J13_0 N1_J13_1 N1_J13_2 J23_J13_0 J23_J13_1 J12_J13_0 J12_J13_1 J12_J13_2 J03_J13_0 J03_J13_1 :J13_w1_0 :J13_w2_0 :J13_w3_0 :J13_w0_0" intLanes=":J13_14_0 :J13_1_0 :J13_1_1 :J13_15_0 :J13_16_0 :J13_5_0 :J13_17_0 :J13_18_0 :J13_8_0 :J13_8_1 :J13_19_0 :J13_20_0 :J13_12_0 :J13_21_0 :J13_c0_0 :J13_c1_0 :J13_c2_0 :J13_c3_0" shape="607.46,1242.02 624.26,1242.02 624.57,1240.90 624.95,1240.51 625.48,1240.21 626.17,1240.03 627.01,1239.95 626.74,1229.56 625.65,1229.36 625.29,1229.10 625.04,1228.72 624.92,1228.22 624.91,1227.61 608.17,1226.21 607.82,1227.74 607.50,1228.25 607.08,1228.60 606.56,1228.78 605.95,1228.79 604.88,1239.14 606.31,1239.58 606.82,1239.99 607.17,1240.54 607.39,1241.22">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J20" type="traffic_light" x="1034.21" y="257.90" incLanes="J21_J20_0 J21_J20_1 J30_J20_0 J30_J20_1 J30_J20_2 S2_J20_0 S2_J20_1 J10_J20_0 J10_J20_1 J10_J20_2 :J20_w1_0 :J20_w2_0 :J20_w3_0 :J20_w0_0" intLanes=":J20_14_0 :J20_1_0 :J20_15_0 :J20_16_0 :J20_4_0 :J20_4_1 :J20_17_0 :J20_18_0 :J20_8_0 :J20_19_0 :J20_20_0 :J20_11_0 :J20_11_1 :J20_21_0 :J20_c0_0 :J20_c1_0 :J20_c2_0 :J20_c3_0" shape="1029.06,268.33 1039.46,268.29 1039.75,267.04 1040.13,266.60 1040.65,266.27 1041.33,266.05 1042.15,265.96 1041.41,249.17 1040.30,249.00 1039.91,248.74 1039.63,248.36 1039.47,247.87 1039.41,247.26 1029.01,247.26 1028.78,248.52 1028.49,248.97 1028.09,249.29 1027.57,249.48 1026.94,249.55 1027.05,266.34 1028.16,266.56 1028.55,266.84 1028.83,267.22 1029.00,267.72">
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
    <junction id="J21" type="traffic_light" x="1035.80" y="608.26" incLanes="J31_J21_0 J31_J21_1 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1 J22_J21_0 J22_J21_1 :J21_w1_0 :J21_w2_0 :J21_w3_0 :J21_w0_0" intLanes=":J21_12_0 :J21_1_0 :J21_13_0 :J21_14_0 :J21_4_0 :J21_15_0 :J21_16_0 :J21_7_0 :J21_17_0 :J21_18_0 :J21_10_0 :J21_19_0 :J21_c0_0 :J21_c1_0 :J21_c2_0 :J21_c3_0" shape="1043.69,612.92 1042.97,602.55 1041.86,602.40 1041.47,602.15 1041.19,601.78 1041.02,601.29 1040.97,600.69 1030.57,600.73 1030.35,601.84 1030.07,602.22 1029.69,602.48 1029.19,602.62 1028.58,602.64 1027.99,613.02 1029.28,613.32 1029.72,613.62 1030.02,614.03 1030.19,614.54 1030.23,615.15 1040.61,615.71 1041.01,614.25 1041.45,613.72 1042.04,613.32 1042.79,613.06">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110111110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J22" type="allway_stop" x="1022.89" y="851.08" incLanes="J23_J22_0 J23_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1 :J22_w1_0 :J22_w2_0 :J22_w3_0 :J22_w0_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0 :J22_c2_0 :J22_c3_0" shape="1017.70,858.18 1028.10,858.17 1028.37,857.05 1028.72,856.66 1029.21,856.37 1029.83,856.19 1030.60,856.12 1030.38,845.72 1029.28,845.52 1028.91,845.25 1028.65,844.87 1028.51,844.37 1028.49,843.77 1018.10,843.21 1017.81,844.53 1017.51,844.98 1017.10,845.29 1016.59,845.47 1015.98,845.50 1015.42,855.89 1016.68,856.20 1017.13,856.52 1017.44,856.96 1017.63,857.51">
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
    <junction id="J23" type="traffic_light" x="1023.19" y="1224.48" incLanes="N2_J23_0 N2_J23_1 J33_J23_0 J33_J23_1 J22_J23_0 J22_J23_1 J13_J23_0 J13_J23_1 :J23_w1_0 :J23_w2_0 :J23_w3_0 :J23_w0_0" intLanes=":J23_12_0 :J23_1_0 :J23_13_0 :J23_14_0 :J23_4_0 :J23_15_0 :J23_16_0 :J23_7_0 :J23_17_0 :J23_18_0 :J23_10_0 :J23_19_0 :J23_c0_0 :J23_c1_0 :J23_c2_0 :J23_c3_0" shape="1017.99,1231.82 1028.39,1231.82 1028.61,1230.66 1028.89,1230.25 1029.28,1229.97 1029.78,1229.80 1030.39,1229.75 1030.48,1219.35 1029.32,1219.11 1028.91,1218.83 1028.62,1218.44 1028.44,1217.94 1028.38,1217.33 1017.98,1217.34 1017.73,1218.50 1017.42,1218.91 1016.98,1219.21 1016.41,1219.40 1015.72,1219.47 1015.99,1229.87 1017.10,1230.06 1017.49,1230.33 1017.77,1230.71 1017.93,1231.21">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110111110" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J30" type="priority" x="1420.57" y="240.72" incLanes="E0_J30_0 E0_J30_1 E0_J30_2 S3_J30_0 S3_J30_1 S3_J30_2 J20_J30_0 J20_J30_1 J20_J30_2 J31_J30_0 J31_J30_1 J31_J30_2 :J30_w1_0 :J30_w2_0 :J30_w3_0 :J30_w0_0" intLanes=":J30_16_0 :J30_1_0 :J30_1_1 :J30_17_0 :J30_4_0 :J30_5_0 :J30_5_1 :J30_7_0 :J30_18_0 :J30_9_0 :J30_9_1 :J30_19_0 :J30_12_0 :J30_13_0 :J30_13_1 :J30_15_0 :J30_c0_0 :J30_c1_0 :J30_c2_0 :J30_c3_0" shape="1430.97,249.12 1430.97,232.32 1429.86,232.10 1429.47,231.82 1429.19,231.43 1429.03,230.93 1428.97,230.32 1412.17,230.32 1411.78,231.65 1411.29,232.13 1410.61,232.49 1409.73,232.73 1408.66,232.84 1409.40,249.62 1410.49,249.80 1410.86,250.06 1411.10,250.43 1411.23,250.92 1411.23,251.53 1427.98,252.93 1428.45,250.81 1428.88,250.07 1429.45,249.54 1430.14,249.23">
        <request index="0"  response="10000000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="00000000000000000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00100000011000000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00010000011000000000" foes="00110000011000000000" cont="0"/>
        <request index="5"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="00000000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01000110111000001110" foes="01100110111000001110" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="00000000000000000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="10000000000000000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="01000000000000000110" foes="11000000000000000110" cont="0"/>
        <request index="13" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="00000000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="00010000111001101110" foes="10010000111001101110" cont="0"/>
        <request index="16" response="00000000011000001111" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000110000011110000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000111100000110" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00001111000001100000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="J31" type="priority_stop" x="1391.83" y="583.43" incLanes="J32_J31_0 J32_J31_1 J32_J31_2 E1_J31_0 E1_J31_1 J30_J31_0 J30_J31_1 J30_J31_2 J21_J31_0 J21_J31_1 :J31_w1_0 :J31_w2_0 :J31_w3_0 :J31_w0_0" intLanes=":J31_0_0 :J31_1_0 :J31_1_1 :J31_3_0 :J31_14_0 :J31_5_0 :J31_15_0 :J31_7_0 :J31_8_0 :J31_8_1 :J31_10_0 :J31_16_0 :J31_12_0 :J31_17_0 :J31_c0_0 :J31_c1_0 :J31_c2_0 :J31_c3_0" shape="1384.49,592.65 1401.17,590.62 1401.26,589.51 1401.49,589.13 1401.84,588.85 1402.32,588.69 1402.93,588.63 1402.93,578.23 1401.71,578.01 1401.30,577.73 1401.02,577.34 1400.87,576.85 1400.86,576.24 1384.12,574.83 1383.67,577.04 1383.26,577.83 1382.74,578.42 1382.11,578.79 1381.35,578.95 1382.07,589.32 1383.23,589.63 1383.68,590.08 1384.04,590.74 1384.31,591.59">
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
    <junction id="J32" type="priority" x="1423.44" y="842.62" incLanes="E2_J32_0 E2_J32_1 J31_J32_0 J31_J32_1 J31_J32_2 J22_J32_0 J22_J32_1 J33_J32_0 J33_J32_1 J33_J32_2 :J32_w1_0 :J32_w2_0 :J32_w3_0 :J32_w0_0" intLanes=":J32_14_0 :J32_1_0 :J32_15_0 :J32_3_0 :J32_4_0 :J32_4_1 :J32_6_0 :J32_16_0 :J32_8_0 :J32_17_0 :J32_10_0 :J32_11_0 :J32_11_1 :J32_13_0 :J32_c0_0 :J32_c1_0 :J32_c2_0 :J32_c3_0" shape="1433.66,847.82 1433.66,837.42 1432.28,836.99 1431.75,836.46 1431.33,835.72 1431.01,834.76 1430.80,833.59 1414.12,835.63 1414.04,836.73 1413.81,837.12 1413.45,837.41 1412.97,837.58 1412.37,837.65 1412.59,848.05 1413.83,848.25 1414.26,848.51 1414.56,848.90 1414.73,849.39 1414.78,850.00 1431.57,850.59 1431.84,849.05 1432.14,848.51 1432.54,848.13 1433.05,847.90">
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
    <junction id="J33" type="priority_stop" x="1409.92" y="1228.00" incLanes="N3_J33_0 N3_J33_1 N3_J33_2 E3_J33_0 E3_J33_1 J32_J33_0 J32_J33_1 J32_J33_2 J23_J33_0 J23_J33_1 :J33_w1_0 :J33_w2_0 :J33_w3_0 :J33_w0_0" intLanes=":J33_14_0 :J33_1_0 :J33_1_1 :J33_15_0 :J33_4_0 :J33_5_0 :J33_6_0 :J33_16_0 :J33_8_0 :J33_8_1 :J33_17_0 :J33_11_0 :J33_12_0 :J33_13_0 :J33_c0_0 :J33_c1_0 :J33_c2_0 :J33_c3_0" shape="1401.52,1235.20 1418.32,1235.20 1418.56,1234.09 1418.87,1233.70 1419.29,1233.42 1419.84,1233.26 1420.51,1233.20 1420.51,1222.80 1419.40,1222.58 1419.03,1222.30 1418.76,1221.91 1418.61,1221.41 1418.58,1220.80 1401.79,1220.21 1401.51,1221.61 1401.20,1222.09 1400.78,1222.44 1400.25,1222.64 1399.61,1222.71 1399.52,1233.11 1400.63,1233.35 1401.02,1233.64 1401.30,1234.04 1401.46,1234.57">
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
    <junction id="N0" type="dead_end" x="247.75" y="1317.12" incLanes="J03_N0_0 J03_N0_1" intLanes="" shape="247.75,1317.12 252.95,1317.12 247.75,1317.12"/>
    <junction id="N1" type="dead_end" x="615.86" y="1355.04" incLanes="J13_N1_0 J13_N1_1 J13_N1_2" intLanes="" shape="615.86,1355.04 624.26,1355.04 615.86,1355.04"/>
    <junction id="N2" type="dead_end" x="1023.19" y="1344.48" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="1023.19,1344.48 1028.39,1344.48 1023.19,1344.48"/>
    <junction id="N3" type="dead_end" x="1409.92" y="1348.00" incLanes="J33_N3_0 J33_N3_1 J33_N3_2" intLanes="" shape="1409.92,1348.00 1418.32,1348.00 1409.92,1348.00"/>
    <junction id="S0" type="dead_end" x="246.19" y="131.50" incLanes="J00_S0_0 J00_S0_1" intLanes="" shape="246.19,131.50 240.99,131.50 246.19,131.50"/>
    <junction id="S1" type="dead_end" x="617.27" y="140.50" incLanes="J10_S1_0 J10_S1_1 J10_S1_2" intLanes="" shape="617.27,140.50 608.87,140.50 617.27,140.50"/>
    <junction id="S2" type="dead_end" x="1034.21" y="137.90" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="1034.21,137.90 1029.01,137.90 1034.21,137.90"/>
    <junction id="S3" type="dead_end" x="1420.57" y="120.72" incLanes="J30_S3_0 J30_S3_1 J30_S3_2" intLanes="" shape="1420.57,120.72 1412.17,120.72 1420.57,120.72"/>
    <junction id="W0" type="dead_end" x="126.19" y="251.50" incLanes="J00_W0_0 J00_W0_1 J00_W0_2" intLanes="" shape="126.19,251.50 126.19,259.90 126.19,251.50"/>
    <junction id="W1" type="dead_end" x="111.52" y="569.32" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="111.52,569.32 111.52,574.52 111.52,569.32"/>
    <junction id="W2" type="dead_end" x="127.23" y="824.14" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="127.23,824.14 127.23,829.34 127.23,824.14"/>
    <junction id="W3" type="dead_end" x="127.75" y="1197.12" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="127.75,1197.12 127.75,1202.32 127.75,1197.12"/>

    <junction id=":J00_14_0" type="internal" x="248.61" y="258.27" incLanes=":J00_0_0" intLanes=":J00_5_0 :J00_10_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J00_15_0" type="internal" x="249.77" y="252.51" incLanes=":J00_3_0 W0_J00_1 W0_J00_2" intLanes=":J00_5_0 :J00_6_0 :J00_7_0 :J00_8_0 :J00_8_1 :J00_12_0 :J00_13_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_16_0" type="internal" x="249.35" y="245.48" incLanes=":J00_4_0" intLanes=":J00_8_0 :J00_8_1 :J00_13_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_17_0" type="internal" x="247.00" y="246.82" incLanes=":J00_6_0 J01_J00_1" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_11_0 :J00_12_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_18_0" type="internal" x="243.22" y="245.10" incLanes=":J00_7_0" intLanes=":J00_3_0 :J00_12_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_19_0" type="internal" x="242.44" y="250.64" incLanes=":J00_10_0 J10_J00_1 J10_J00_2" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_5_0 :J00_6_0 :J00_12_0 :J00_13_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_20_0" type="internal" x="242.60" y="257.58" incLanes=":J00_11_0" intLanes=":J00_1_0 :J00_1_1 :J00_6_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_21_0" type="internal" x="244.88" y="256.74" incLanes=":J00_13_0 S0_J00_1" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_5_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J01_12_0" type="internal" x="228.55" y="572.35" incLanes=":J01_0_0" intLanes=":J01_4_0 :J01_8_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J01_13_0" type="internal" x="230.74" y="573.02" incLanes=":J01_2_0 J00_J01_1" intLanes=":J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_10_0 :J01_11_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_14_0" type="internal" x="234.62" y="572.89" incLanes=":J01_3_0" intLanes=":J01_7_0 :J01_11_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_15_0" type="internal" x="235.14" y="570.51" incLanes=":J01_5_0 W1_J01_1" intLanes=":J01_1_0 :J01_2_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_16_0" type="internal" x="235.38" y="566.80" incLanes=":J01_6_0" intLanes=":J01_2_0 :J01_10_0 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_17_0" type="internal" x="232.63" y="566.17" incLanes=":J01_8_0 J02_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_4_0 :J01_5_0 :J01_10_0 :J01_11_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_18_0" type="internal" x="228.90" y="565.96" incLanes=":J01_9_0" intLanes=":J01_1_0 :J01_5_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_19_0" type="internal" x="228.52" y="568.44" incLanes=":J01_11_0 J11_J01_1" intLanes=":J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_7_0 :J01_8_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J02_12_0" type="internal" x="250.12" y="827.43" incLanes=":J02_3_0" intLanes=":J02_7_0 :J02_11_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_13_0" type="internal" x="250.54" y="825.18" incLanes=":J02_5_0 W2_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_14_0" type="internal" x="244.14" y="820.79" incLanes=":J02_9_0" intLanes=":J02_1_0 :J02_5_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_15_0" type="internal" x="243.90" y="823.22" incLanes=":J02_11_0 J12_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J03_12_0" type="internal" x="244.54" y="1200.13" incLanes=":J03_0_0" intLanes=":J03_4_0 :J03_8_0 :J03_c0_0 :J03_c3_0"/>
    <junction id=":J03_13_0" type="internal" x="246.74" y="1200.77" incLanes=":J03_2_0 J02_J03_1" intLanes=":J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_10_0 :J03_11_0 :J03_c0_0 :J03_c1_0"/>
    <junction id=":J03_14_0" type="internal" x="251.76" y="1194.94" incLanes=":J03_6_0" intLanes=":J03_2_0 :J03_10_0 :J03_c1_0 :J03_c2_0"/>
    <junction id=":J03_15_0" type="internal" x="248.70" y="1193.92" incLanes=":J03_8_0 N0_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_4_0 :J03_5_0 :J03_10_0 :J03_11_0 :J03_c2_0 :J03_c3_0"/>
    <junction id=":J10_16_0" type="internal" x="623.69" y="266.97" incLanes=":J10_4_0" intLanes=":J10_9_0 :J10_9_1 :J10_15_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_17_0" type="internal" x="622.64" y="261.30" incLanes=":J10_7_0 J00_J10_1 J00_J10_2" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_9_0 :J10_9_1 :J10_11_0 :J10_12_0 :J10_13_0 :J10_13_1 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_18_0" type="internal" x="611.19" y="253.89" incLanes=":J10_12_0" intLanes=":J10_1_0 :J10_1_1 :J10_7_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_19_0" type="internal" x="611.18" y="259.39" incLanes=":J10_15_0 J20_J10_1 J20_J10_2" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_4_0 :J10_5_0 :J10_5_1 :J10_9_0 :J10_9_1 :J10_11_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J11_14_0" type="internal" x="627.02" y="587.90" incLanes=":J11_0_0" intLanes=":J11_5_0 :J11_10_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J11_15_0" type="internal" x="633.45" y="589.69" incLanes=":J11_3_0 J10_J11_1 J10_J11_2" intLanes=":J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_8_1 :J11_12_0 :J11_13_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_16_0" type="internal" x="640.37" y="589.22" incLanes=":J11_4_0" intLanes=":J11_8_0 :J11_8_1 :J11_13_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_17_0" type="internal" x="639.52" y="586.69" incLanes=":J11_6_0 J01_J11_1" intLanes=":J11_1_0 :J11_1_1 :J11_3_0 :J11_8_0 :J11_8_1 :J11_10_0 :J11_11_0 :J11_12_0 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_18_0" type="internal" x="641.27" y="583.06" incLanes=":J11_7_0" intLanes=":J11_3_0 :J11_12_0 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_19_0" type="internal" x="634.72" y="581.02" incLanes=":J11_10_0 J12_J11_1 J12_J11_2" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_5_0 :J11_6_0 :J11_12_0 :J11_13_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J11_20_0" type="internal" x="627.77" y="581.69" incLanes=":J11_11_0" intLanes=":J11_1_0 :J11_1_1 :J11_6_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J11_21_0" type="internal" x="628.88" y="584.27" incLanes=":J11_13_0 J21_J11_1" intLanes=":J11_1_0 :J11_1_1 :J11_3_0 :J11_4_0 :J11_5_0 :J11_8_0 :J11_8_1 :J11_10_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J12_14_0" type="internal" x="655.13" y="835.28" incLanes=":J12_0_0" intLanes=":J12_4_0 :J12_4_1 :J12_9_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J12_15_0" type="internal" x="654.70" y="832.33" incLanes=":J12_2_0 J02_J12_1" intLanes=":J12_4_0 :J12_4_1 :J12_6_0 :J12_7_0 :J12_8_0 :J12_11_0 :J12_11_1 :J12_13_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_16_0" type="internal" x="643.38" y="827.54" incLanes=":J12_7_0" intLanes=":J12_2_0 :J12_11_0 :J12_11_1 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_17_0" type="internal" x="644.67" y="830.11" incLanes=":J12_9_0 J22_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_4_1 :J12_6_0 :J12_11_0 :J12_11_1 :J12_13_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J13_14_0" type="internal" x="609.11" y="1237.12" incLanes=":J13_0_0" intLanes=":J13_5_0 :J13_10_0 :J13_c0_0 :J13_c3_0"/>
    <junction id=":J13_15_0" type="internal" x="615.05" y="1238.27" incLanes=":J13_3_0 J12_J13_1 J12_J13_2" intLanes=":J13_5_0 :J13_6_0 :J13_7_0 :J13_8_0 :J13_8_1 :J13_12_0 :J13_13_0 :J13_c0_0 :J13_c1_0"/>
    <junction id=":J13_16_0" type="internal" x="622.11" y="1238.02" incLanes=":J13_4_0" intLanes=":J13_8_0 :J13_8_1 :J13_13_0 :J13_c0_0 :J13_c1_0"/>
    <junction id=":J13_17_0" type="internal" x="621.24" y="1235.82" incLanes=":J13_6_0 J03_J13_1" intLanes=":J13_1_0 :J13_1_1 :J13_3_0 :J13_8_0 :J13_8_1 :J13_10_0 :J13_11_0 :J13_12_0 :J13_c1_0 :J13_c2_0"/>
    <junction id=":J13_18_0" type="internal" x="622.81" y="1231.99" incLanes=":J13_7_0" intLanes=":J13_3_0 :J13_12_0 :J13_c1_0 :J13_c2_0"/>
    <junction id=":J13_19_0" type="internal" x="617.27" y="1230.31" incLanes=":J13_10_0 N1_J13_1 N1_J13_2" intLanes=":J13_0_0 :J13_1_0 :J13_1_1 :J13_5_0 :J13_6_0 :J13_12_0 :J13_13_0 :J13_c2_0 :J13_c3_0"/>
    <junction id=":J13_20_0" type="internal" x="610.45" y="1230.42" incLanes=":J13_11_0" intLanes=":J13_1_0 :J13_1_1 :J13_6_0 :J13_c2_0 :J13_c3_0"/>
    <junction id=":J13_21_0" type="internal" x="611.03" y="1233.57" incLanes=":J13_13_0 J23_J13_1" intLanes=":J13_1_0 :J13_1_1 :J13_3_0 :J13_4_0 :J13_5_0 :J13_8_0 :J13_8_1 :J13_10_0 :J13_c0_0 :J13_c3_0"/>
    <junction id=":J20_14_0" type="internal" x="1031.03" y="264.00" incLanes=":J20_0_0" intLanes=":J20_4_0 :J20_4_1 :J20_9_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J20_15_0" type="internal" x="1033.31" y="262.83" incLanes=":J20_2_0 S2_J20_1" intLanes=":J20_4_0 :J20_4_1 :J20_6_0 :J20_7_0 :J20_8_0 :J20_11_0 :J20_11_1 :J20_13_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_16_0" type="internal" x="1037.18" y="264.30" incLanes=":J20_3_0" intLanes=":J20_8_0 :J20_13_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_17_0" type="internal" x="1037.95" y="258.59" incLanes=":J20_6_0 J10_J20_1 J10_J20_2" intLanes=":J20_1_0 :J20_2_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_11_0 :J20_11_1 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_18_0" type="internal" x="1037.52" y="251.67" incLanes=":J20_7_0" intLanes=":J20_2_0 :J20_11_0 :J20_11_1 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_19_0" type="internal" x="1035.16" y="252.85" incLanes=":J20_9_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_4_0 :J20_4_1 :J20_6_0 :J20_11_0 :J20_11_1 :J20_13_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_20_0" type="internal" x="1031.43" y="251.26" incLanes=":J20_10_0" intLanes=":J20_1_0 :J20_6_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_21_0" type="internal" x="1030.35" y="256.98" incLanes=":J20_13_0 J30_J20_1 J30_J20_2" intLanes=":J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_8_0 :J20_9_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J21_12_0" type="internal" x="1038.45" y="611.59" incLanes=":J21_0_0" intLanes=":J21_4_0 :J21_8_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J21_13_0" type="internal" x="1039.28" y="608.97" incLanes=":J21_2_0 J11_J21_1" intLanes=":J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_10_0 :J21_11_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_14_0" type="internal" x="1039.14" y="605.14" incLanes=":J21_3_0" intLanes=":J21_7_0 :J21_11_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_15_0" type="internal" x="1036.63" y="605.00" incLanes=":J21_5_0 J22_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_7_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_16_0" type="internal" x="1032.91" y="604.72" incLanes=":J21_6_0" intLanes=":J21_2_0 :J21_10_0 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_17_0" type="internal" x="1032.47" y="607.10" incLanes=":J21_8_0 J31_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_5_0 :J21_10_0 :J21_11_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_18_0" type="internal" x="1032.12" y="610.79" incLanes=":J21_9_0" intLanes=":J21_1_0 :J21_5_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_19_0" type="internal" x="1034.58" y="611.55" incLanes=":J21_11_0 J20_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_7_0 :J21_8_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J23_12_0" type="internal" x="1019.93" y="1227.45" incLanes=":J23_0_0" intLanes=":J23_4_0 :J23_8_0 :J23_c0_0 :J23_c3_0"/>
    <junction id=":J23_13_0" type="internal" x="1022.23" y="1227.76" incLanes=":J23_2_0 J22_J23_1" intLanes=":J23_4_0 :J23_5_0 :J23_6_0 :J23_7_0 :J23_10_0 :J23_11_0 :J23_c0_0 :J23_c1_0"/>
    <junction id=":J23_14_0" type="internal" x="1026.03" y="1227.82" incLanes=":J23_3_0" intLanes=":J23_7_0 :J23_11_0 :J23_c0_0 :J23_c1_0"/>
    <junction id=":J23_15_0" type="internal" x="1026.56" y="1225.56" incLanes=":J23_5_0 J13_J23_1" intLanes=":J23_1_0 :J23_2_0 :J23_7_0 :J23_8_0 :J23_9_0 :J23_10_0 :J23_c1_0 :J23_c2_0"/>
    <junction id=":J23_16_0" type="internal" x="1026.46" y="1221.67" incLanes=":J23_6_0" intLanes=":J23_2_0 :J23_10_0 :J23_c1_0 :J23_c2_0"/>
    <junction id=":J23_17_0" type="internal" x="1024.14" y="1221.30" incLanes=":J23_8_0 N2_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_4_0 :J23_5_0 :J23_10_0 :J23_11_0 :J23_c2_0 :J23_c3_0"/>
    <junction id=":J23_18_0" type="internal" x="1020.28" y="1221.33" incLanes=":J23_9_0" intLanes=":J23_1_0 :J23_5_0 :J23_c2_0 :J23_c3_0"/>
    <junction id=":J23_19_0" type="internal" x="1019.99" y="1223.67" incLanes=":J23_11_0 J33_J23_1" intLanes=":J23_1_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_7_0 :J23_8_0 :J23_c0_0 :J23_c3_0"/>
    <junction id=":J30_16_0" type="internal" x="1425.50" y="248.71" incLanes=":J30_0_0" intLanes=":J30_5_0 :J30_5_1 :J30_11_0 :J30_c0_0 :J30_c3_0"/>
    <junction id=":J30_17_0" type="internal" x="1426.69" y="241.71" incLanes=":J30_3_0 J20_J30_1 J20_J30_2" intLanes=":J30_5_0 :J30_5_1 :J30_7_0 :J30_8_0 :J30_9_0 :J30_9_1 :J30_13_0 :J30_13_1 :J30_15_0 :J30_c0_0 :J30_c1_0"/>
    <junction id=":J30_18_0" type="internal" x="1414.33" y="234.32" incLanes=":J30_8_0" intLanes=":J30_3_0 :J30_13_0 :J30_13_1 :J30_c1_0 :J30_c2_0"/>
    <junction id=":J30_19_0" type="internal" x="1414.58" y="240.19" incLanes=":J30_11_0 E0_J30_1 E0_J30_2" intLanes=":J30_0_0 :J30_1_0 :J30_1_1 :J30_5_0 :J30_5_1 :J30_7_0 :J30_13_0 :J30_13_1 :J30_15_0 :J30_c2_0 :J30_c3_0"/>
    <junction id=":J31_14_0" type="internal" x="1398.37" y="586.93" incLanes=":J31_4_0" intLanes=":J31_8_0 :J31_8_1 :J31_13_0 :J31_c0_0 :J31_c1_0"/>
    <junction id=":J31_15_0" type="internal" x="1397.92" y="584.49" incLanes=":J31_6_0 J21_J31_1" intLanes=":J31_1_0 :J31_1_1 :J31_3_0 :J31_8_0 :J31_8_1 :J31_10_0 :J31_11_0 :J31_12_0 :J31_c1_0 :J31_c2_0"/>
    <junction id=":J31_16_0" type="internal" x="1386.66" y="579.06" incLanes=":J31_11_0" intLanes=":J31_1_0 :J31_1_1 :J31_6_0 :J31_c2_0 :J31_c3_0"/>
    <junction id=":J31_17_0" type="internal" x="1387.28" y="583.00" incLanes=":J31_13_0 E1_J31_1" intLanes=":J31_1_0 :J31_1_1 :J31_3_0 :J31_4_0 :J31_5_0 :J31_8_0 :J31_8_1 :J31_10_0 :J31_c0_0 :J31_c3_0"/>
    <junction id=":J32_14_0" type="internal" x="1429.10" y="846.50" incLanes=":J32_0_0" intLanes=":J32_4_0 :J32_4_1 :J32_9_0 :J32_c0_0 :J32_c3_0"/>
    <junction id=":J32_15_0" type="internal" x="1428.50" y="843.63" incLanes=":J32_2_0 J22_J32_1" intLanes=":J32_4_0 :J32_4_1 :J32_6_0 :J32_7_0 :J32_8_0 :J32_11_0 :J32_11_1 :J32_13_0 :J32_c0_0 :J32_c1_0"/>
    <junction id=":J32_16_0" type="internal" x="1416.92" y="839.31" incLanes=":J32_7_0" intLanes=":J32_2_0 :J32_11_0 :J32_11_1 :J32_c1_0 :J32_c2_0"/>
    <junction id=":J32_17_0" type="internal" x="1418.25" y="841.85" incLanes=":J32_9_0 E2_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_4_0 :J32_4_1 :J32_6_0 :J32_11_0 :J32_11_1 :J32_13_0 :J32_c2_0 :J32_c3_0"/>
    <junction id=":J33_14_0" type="internal" x="1403.54" y="1230.84" incLanes=":J33_0_0" intLanes=":J33_5_0 :J33_10_0 :J33_c0_0 :J33_c3_0"/>
    <junction id=":J33_15_0" type="internal" x="1409.06" y="1231.48" incLanes=":J33_3_0 J32_J33_1 J32_J33_2" intLanes=":J33_5_0 :J33_6_0 :J33_7_0 :J33_8_0 :J33_8_1 :J33_12_0 :J33_13_0 :J33_c0_0 :J33_c1_0"/>
    <junction id=":J33_16_0" type="internal" x="1416.51" y="1225.12" incLanes=":J33_7_0" intLanes=":J33_3_0 :J33_12_0 :J33_c1_0 :J33_c2_0"/>
    <junction id=":J33_17_0" type="internal" x="1411.00" y="1224.06" incLanes=":J33_10_0 N3_J33_1 N3_J33_2" intLanes=":J33_0_0 :J33_1_0 :J33_1_1 :J33_5_0 :J33_6_0 :J33_12_0 :J33_13_0 :J33_c2_0 :J33_c3_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_0_0" dir="r" state="m"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_1_0" dir="s" state="M"/>
    <connection from="E0_J30" to="J30_J20" fromLane="2" toLane="2" via=":J30_1_1" dir="s" state="M"/>
    <connection from="E0_J30" to="J30_S3" fromLane="2" toLane="2" via=":J30_3_0" dir="l" state="m"/>
    <connection from="E1_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_4_0" dir="r" state="m"/>
    <connection from="E1_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_5_0" dir="s" state="M"/>
    <connection from="E1_J31" to="J31_J30" fromLane="1" toLane="2" via=":J31_6_0" dir="l" state="m"/>
    <connection from="E2_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_0_0" dir="r" state="m"/>
    <connection from="E2_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_1_0" dir="s" state="M"/>
    <connection from="E2_J32" to="J32_J31" fromLane="1" toLane="2" via=":J32_2_0" dir="l" state="m"/>
    <connection from="E3_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_4_0" dir="r" state="s"/>
    <connection from="E3_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_5_0" dir="s" state="s"/>
    <connection from="E3_J33" to="J33_J32" fromLane="1" toLane="2" via=":J33_6_0" dir="l" state="s"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_6_0" tl="J01" linkIndex="6" dir="r" state="o"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_7_0" tl="J01" linkIndex="7" dir="s" state="o"/>
    <connection from="J00_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_8_0" tl="J01" linkIndex="8" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_12_0" dir="r" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_13_0" dir="s" state="M"/>
    <connection from="J00_J10" to="J10_J20" fromLane="2" toLane="2" via=":J10_13_1" dir="s" state="M"/>
    <connection from="J00_J10" to="J10_J11" fromLane="2" toLane="2" via=":J10_15_0" dir="l" state="m"/>
    <connection from="J01_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_11_0" tl="J00" linkIndex="11" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_12_0" tl="J00" linkIndex="12" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="2" via=":J00_13_0" tl="J00" linkIndex="13" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_6_0" dir="r" state="m"/>
    <connection from="J01_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_7_0" dir="s" state="m"/>
    <connection from="J01_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_8_0" dir="l" state="m"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_11_0" tl="J11" linkIndex="11" dir="r" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_12_0" tl="J11" linkIndex="12" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="2" via=":J11_13_0" tl="J11" linkIndex="13" dir="l" state="o"/>
    <connection from="J02_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="o"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="o"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_2_0" tl="J01" linkIndex="2" dir="l" state="o"/>
    <connection from="J02_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_6_0" dir="r" state="m"/>
    <connection from="J02_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_7_0" dir="s" state="M"/>
    <connection from="J02_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_8_0" dir="l" state="m"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_7_0" dir="r" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_8_0" dir="s" state="M"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="2" via=":J12_9_0" dir="l" state="m"/>
    <connection from="J03_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_0_0" dir="r" state="m"/>
    <connection from="J03_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_0" dir="s" state="m"/>
    <connection from="J03_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_2_0" dir="l" state="m"/>
    <connection from="J03_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_11_0" tl="J13" linkIndex="11" dir="r" state="o"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_12_0" tl="J13" linkIndex="12" dir="s" state="o"/>
    <connection from="J03_J13" to="J13_N1" fromLane="1" toLane="2" via=":J13_13_0" tl="J13" linkIndex="13" dir="l" state="o"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="2" toLane="2" via=":J00_1_1" tl="J00" linkIndex="2" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_S0" fromLane="2" toLane="1" via=":J00_3_0" tl="J00" linkIndex="3" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_7_0" tl="J11" linkIndex="7" dir="r" state="o"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_8_0" tl="J11" linkIndex="8" dir="s" state="o"/>
    <connection from="J10_J11" to="J11_J12" fromLane="2" toLane="2" via=":J11_8_1" tl="J11" linkIndex="9" dir="s" state="o"/>
    <connection from="J10_J11" to="J11_J01" fromLane="2" toLane="1" via=":J11_10_0" tl="J11" linkIndex="10" dir="l" state="o"/>
    <connection from="J10_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_10_0" tl="J20" linkIndex="10" dir="r" state="o"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_11_0" tl="J20" linkIndex="11" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J30" fromLane="2" toLane="2" via=":J20_11_1" tl="J20" linkIndex="12" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="2" toLane="1" via=":J20_13_0" tl="J20" linkIndex="13" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_3_0" tl="J01" linkIndex="3" dir="r" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_4_0" tl="J01" linkIndex="4" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_5_0" tl="J01" linkIndex="5" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_0_0" dir="r" state="m"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_1_0" dir="s" state="m"/>
    <connection from="J11_J10" to="J10_S1" fromLane="2" toLane="2" via=":J10_1_1" dir="s" state="m"/>
    <connection from="J11_J10" to="J10_J20" fromLane="2" toLane="2" via=":J10_3_0" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_3_0" dir="r" state="m"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_4_0" dir="s" state="m"/>
    <connection from="J11_J12" to="J12_J13" fromLane="2" toLane="2" via=":J12_4_1" dir="s" state="m"/>
    <connection from="J11_J12" to="J12_J02" fromLane="2" toLane="1" via=":J12_6_0" dir="l" state="m"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_6_0" tl="J21" linkIndex="6" dir="r" state="o"/>
    <connection from="J11_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_7_0" tl="J21" linkIndex="7" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_8_0" tl="J21" linkIndex="8" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_3_0" dir="r" state="m"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_0" dir="s" state="M"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_5_0" dir="l" state="m"/>
    <connection from="J12_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="o"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="o"/>
    <connection from="J12_J11" to="J11_J10" fromLane="2" toLane="2" via=":J11_1_1" tl="J11" linkIndex="2" dir="s" state="o"/>
    <connection from="J12_J11" to="J11_J21" fromLane="2" toLane="1" via=":J11_3_0" tl="J11" linkIndex="3" dir="l" state="o"/>
    <connection from="J12_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_7_0" tl="J13" linkIndex="7" dir="r" state="o"/>
    <connection from="J12_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_8_0" tl="J13" linkIndex="8" dir="s" state="o"/>
    <connection from="J12_J13" to="J13_N1" fromLane="2" toLane="2" via=":J13_8_1" tl="J13" linkIndex="9" dir="s" state="o"/>
    <connection from="J12_J13" to="J13_J03" fromLane="2" toLane="1" via=":J13_10_0" tl="J13" linkIndex="10" dir="l" state="o"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_9_0" dir="r" state="w"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_10_0" dir="s" state="w"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_11_0" dir="l" state="w"/>
    <connection from="J13_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_3_0" dir="r" state="s"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_4_0" dir="s" state="s"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_5_0" dir="l" state="s"/>
    <connection from="J13_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_10_0" dir="r" state="m"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_11_0" dir="s" state="m"/>
    <connection from="J13_J12" to="J12_J11" fromLane="2" toLane="2" via=":J12_11_1" dir="s" state="m"/>
    <connection from="J13_J12" to="J12_J22" fromLane="2" toLane="1" via=":J12_13_0" dir="l" state="m"/>
    <connection from="J13_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_9_0" tl="J23" linkIndex="9" dir="r" state="o"/>
    <connection from="J13_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_10_0" tl="J23" linkIndex="10" dir="s" state="o"/>
    <connection from="J13_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_11_0" tl="J23" linkIndex="11" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_4_0" dir="r" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_5_0" dir="s" state="M"/>
    <connection from="J20_J10" to="J10_J00" fromLane="2" toLane="2" via=":J10_5_1" dir="s" state="M"/>
    <connection from="J20_J10" to="J10_S1" fromLane="2" toLane="2" via=":J10_7_0" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_3_0" tl="J21" linkIndex="3" dir="r" state="o"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_4_0" tl="J21" linkIndex="4" dir="s" state="o"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_5_0" tl="J21" linkIndex="5" dir="l" state="o"/>
    <connection from="J20_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_8_0" dir="r" state="m"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_9_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_E0" fromLane="2" toLane="2" via=":J30_9_1" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J31" fromLane="2" toLane="2" via=":J30_11_0" dir="l" state="m"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_4_0" tl="J11" linkIndex="4" dir="r" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_5_0" tl="J11" linkIndex="5" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="2" via=":J11_6_0" tl="J11" linkIndex="6" dir="l" state="o"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="2" via=":J20_2_0" tl="J20" linkIndex="2" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_6_0" dir="r" state="w"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_7_0" dir="s" state="w"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_8_0" dir="l" state="w"/>
    <connection from="J21_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_11_0" dir="r" state="m"/>
    <connection from="J21_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_12_0" dir="s" state="M"/>
    <connection from="J21_J31" to="J31_J32" fromLane="1" toLane="2" via=":J31_13_0" dir="l" state="m"/>
    <connection from="J22_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_0_0" dir="r" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_1_0" dir="s" state="M"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="2" via=":J12_2_0" dir="l" state="m"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_9_0" tl="J21" linkIndex="9" dir="r" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_10_0" tl="J21" linkIndex="10" dir="s" state="o"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_11_0" tl="J21" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_6_0" tl="J23" linkIndex="6" dir="r" state="o"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_7_0" tl="J23" linkIndex="7" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_8_0" tl="J23" linkIndex="8" dir="l" state="o"/>
    <connection from="J22_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_7_0" dir="r" state="m"/>
    <connection from="J22_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_8_0" dir="s" state="M"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="2" via=":J32_9_0" dir="l" state="m"/>
    <connection from="J23_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_4_0" tl="J13" linkIndex="4" dir="r" state="o"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_5_0" tl="J13" linkIndex="5" dir="s" state="o"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="2" via=":J13_6_0" tl="J13" linkIndex="6" dir="l" state="o"/>
    <connection from="J23_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_0_0" dir="r" state="w"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_1_0" dir="s" state="w"/>
    <connection from="J23_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_2_0" dir="l" state="w"/>
    <connection from="J23_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_11_0" dir="r" state="s"/>
    <connection from="J23_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_12_0" dir="s" state="s"/>
    <connection from="J23_J33" to="J33_N3" fromLane="1" toLane="2" via=":J33_13_0" dir="l" state="s"/>
    <connection from="J30_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_3_0" tl="J20" linkIndex="3" dir="r" state="o"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_4_0" tl="J20" linkIndex="4" dir="s" state="o"/>
    <connection from="J30_J20" to="J20_J10" fromLane="2" toLane="2" via=":J20_4_1" tl="J20" linkIndex="5" dir="s" state="o"/>
    <connection from="J30_J20" to="J20_S2" fromLane="2" toLane="1" via=":J20_6_0" tl="J20" linkIndex="6" dir="l" state="o"/>
    <connection from="J30_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_7_0" dir="r" state="s"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_8_0" dir="s" state="s"/>
    <connection from="J30_J31" to="J31_J32" fromLane="2" toLane="2" via=":J31_8_1" dir="s" state="s"/>
    <connection from="J30_J31" to="J31_J21" fromLane="2" toLane="1" via=":J31_10_0" dir="l" state="s"/>
    <connection from="J31_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_0_0" tl="J21" linkIndex="0" dir="r" state="o"/>
    <connection from="J31_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_1_0" tl="J21" linkIndex="1" dir="s" state="o"/>
    <connection from="J31_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_2_0" tl="J21" linkIndex="2" dir="l" state="o"/>
    <connection from="J31_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_12_0" dir="r" state="m"/>
    <connection from="J31_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_13_0" dir="s" state="m"/>
    <connection from="J31_J30" to="J30_S3" fromLane="2" toLane="2" via=":J30_13_1" dir="s" state="m"/>
    <connection from="J31_J30" to="J30_E0" fromLane="2" toLane="2" via=":J30_15_0" dir="l" state="m"/>
    <connection from="J31_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_3_0" dir="r" state="m"/>
    <connection from="J31_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_4_0" dir="s" state="m"/>
    <connection from="J31_J32" to="J32_J33" fromLane="2" toLane="2" via=":J32_4_1" dir="s" state="m"/>
    <connection from="J31_J32" to="J32_J22" fromLane="2" toLane="1" via=":J32_6_0" dir="l" state="m"/>
    <connection from="J32_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_3_0" dir="r" state="w"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_4_0" dir="s" state="w"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_5_0" dir="l" state="w"/>
    <connection from="J32_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_0_0" dir="r" state="s"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_1_0" dir="s" state="s"/>
    <connection from="J32_J31" to="J31_J30" fromLane="2" toLane="2" via=":J31_1_1" dir="s" state="s"/>
    <connection from="J32_J31" to="J31_E1" fromLane="2" toLane="1" via=":J31_3_0" dir="l" state="s"/>
    <connection from="J32_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_7_0" dir="r" state="m"/>
    <connection from="J32_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_8_0" dir="s" state="M"/>
    <connection from="J32_J33" to="J33_N3" fromLane="2" toLane="2" via=":J33_8_1" dir="s" state="M"/>
    <connection from="J32_J33" to="J33_J23" fromLane="2" toLane="1" via=":J33_10_0" dir="l" state="m"/>
    <connection from="J33_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_3_0" tl="J23" linkIndex="3" dir="r" state="o"/>
    <connection from="J33_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_4_0" tl="J23" linkIndex="4" dir="s" state="o"/>
    <connection from="J33_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_5_0" tl="J23" linkIndex="5" dir="l" state="o"/>
    <connection from="J33_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_10_0" dir="r" state="m"/>
    <connection from="J33_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_11_0" dir="s" state="m"/>
    <connection from="J33_J32" to="J32_J31" fromLane="2" toLane="2" via=":J32_11_1" dir="s" state="m"/>
    <connection from="J33_J32" to="J32_E2" fromLane="2" toLane="1" via=":J32_13_0" dir="l" state="m"/>
    <connection from="N0_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_0_0" dir="r" state="m"/>
    <connection from="N0_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_1_0" dir="s" state="M"/>
    <connection from="N0_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_2_0" dir="l" state="m"/>
    <connection from="N1_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_0_0" tl="J13" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_1_0" tl="J13" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J13" to="J13_J12" fromLane="2" toLane="2" via=":J13_1_1" tl="J13" linkIndex="2" dir="s" state="o"/>
    <connection from="N1_J13" to="J13_J23" fromLane="2" toLane="1" via=":J13_3_0" tl="J13" linkIndex="3" dir="l" state="o"/>
    <connection from="N2_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_2_0" tl="J23" linkIndex="2" dir="l" state="o"/>
    <connection from="N3_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_0_0" dir="r" state="m"/>
    <connection from="N3_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_1_0" dir="s" state="M"/>
    <connection from="N3_J33" to="J33_J32" fromLane="2" toLane="2" via=":J33_1_1" dir="s" state="M"/>
    <connection from="N3_J33" to="J33_E3" fromLane="2" toLane="1" via=":J33_3_0" dir="l" state="m"/>
    <connection from="S0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_4_0" tl="J00" linkIndex="4" dir="r" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="2" via=":J00_6_0" tl="J00" linkIndex="6" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_8_0" dir="r" state="m"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_9_0" dir="s" state="m"/>
    <connection from="S1_J10" to="J10_J11" fromLane="2" toLane="2" via=":J10_9_1" dir="s" state="m"/>
    <connection from="S1_J10" to="J10_J00" fromLane="2" toLane="2" via=":J10_11_0" dir="l" state="m"/>
    <connection from="S2_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_7_0" tl="J20" linkIndex="7" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_8_0" tl="J20" linkIndex="8" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="2" via=":J20_9_0" tl="J20" linkIndex="9" dir="l" state="o"/>
    <connection from="S3_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_4_0" dir="r" state="m"/>
    <connection from="S3_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_5_0" dir="s" state="m"/>
    <connection from="S3_J30" to="J30_J31" fromLane="2" toLane="2" via=":J30_5_1" dir="s" state="m"/>
    <connection from="S3_J30" to="J30_J20" fromLane="2" toLane="2" via=":J30_7_0" dir="l" state="m"/>
    <connection from="W0_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_7_0" tl="J00" linkIndex="7" dir="r" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_8_0" tl="J00" linkIndex="8" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="2" toLane="2" via=":J00_8_1" tl="J00" linkIndex="9" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J01" fromLane="2" toLane="1" via=":J00_10_0" tl="J00" linkIndex="10" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_9_0" tl="J01" linkIndex="9" dir="r" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_10_0" tl="J01" linkIndex="10" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_11_0" tl="J01" linkIndex="11" dir="l" state="o"/>
    <connection from="W2_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_9_0" dir="r" state="m"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_10_0" dir="s" state="M"/>
    <connection from="W2_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_11_0" dir="l" state="m"/>
    <connection from="W3_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_9_0" dir="r" state="s"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_10_0" dir="s" state="s"/>
    <connection from="W3_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_11_0" dir="l" state="s"/>

    <connection from=":J00_0" to="J00_J01" fromLane="0" toLane="1" via=":J00_14_0" dir="r" state="m"/>
    <connection from=":J00_14" to="J00_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_1" to="J00_W0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J00_3" to="J00_S0" fromLane="0" toLane="1" via=":J00_15_0" dir="l" state="m"/>
    <connection from=":J00_15" to="J00_S0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_4" to="J00_J10" fromLane="0" toLane="1" via=":J00_16_0" dir="r" state="m"/>
    <connection from=":J00_16" to="J00_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_5" to="J00_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_6" to="J00_W0" fromLane="0" toLane="2" via=":J00_17_0" dir="l" state="m"/>
    <connection from=":J00_17" to="J00_W0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J00_7" to="J00_S0" fromLane="0" toLane="1" via=":J00_18_0" dir="r" state="m"/>
    <connection from=":J00_18" to="J00_S0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_8" to="J00_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J00_10" to="J00_J01" fromLane="0" toLane="1" via=":J00_19_0" dir="l" state="m"/>
    <connection from=":J00_19" to="J00_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_11" to="J00_W0" fromLane="0" toLane="1" via=":J00_20_0" dir="r" state="m"/>
    <connection from=":J00_20" to="J00_W0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_12" to="J00_S0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_13" to="J00_J10" fromLane="0" toLane="2" via=":J00_21_0" dir="l" state="m"/>
    <connection from=":J00_21" to="J00_J10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J01_0" to="J01_W1" fromLane="0" toLane="1" via=":J01_12_0" dir="r" state="m"/>
    <connection from=":J01_12" to="J01_W1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_1" to="J01_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J11" fromLane="0" toLane="1" via=":J01_13_0" dir="l" state="m"/>
    <connection from=":J01_13" to="J01_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_3" to="J01_J02" fromLane="0" toLane="1" via=":J01_14_0" dir="r" state="m"/>
    <connection from=":J01_14" to="J01_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_4" to="J01_W1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_J00" fromLane="0" toLane="1" via=":J01_15_0" dir="l" state="m"/>
    <connection from=":J01_15" to="J01_J00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_6" to="J01_J11" fromLane="0" toLane="1" via=":J01_16_0" dir="r" state="m"/>
    <connection from=":J01_16" to="J01_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_7" to="J01_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_W1" fromLane="0" toLane="1" via=":J01_17_0" dir="l" state="m"/>
    <connection from=":J01_17" to="J01_W1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_9" to="J01_J00" fromLane="0" toLane="1" via=":J01_18_0" dir="r" state="m"/>
    <connection from=":J01_18" to="J01_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_10" to="J01_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J02" fromLane="0" toLane="1" via=":J01_19_0" dir="l" state="m"/>
    <connection from=":J01_19" to="J01_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_J03" fromLane="0" toLane="1" via=":J02_12_0" dir="r" state="m"/>
    <connection from=":J02_12" to="J02_J03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_J01" fromLane="0" toLane="1" via=":J02_13_0" dir="l" state="m"/>
    <connection from=":J02_13" to="J02_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_6" to="J02_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J02_7" to="J02_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_9" to="J02_J01" fromLane="0" toLane="1" via=":J02_14_0" dir="r" state="m"/>
    <connection from=":J02_14" to="J02_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_10" to="J02_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J03" fromLane="0" toLane="1" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="1" via=":J03_12_0" dir="r" state="m"/>
    <connection from=":J03_12" to="J03_W3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="1" via=":J03_13_0" dir="l" state="m"/>
    <connection from=":J03_13" to="J03_J13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_6" to="J03_J13" fromLane="0" toLane="1" via=":J03_14_0" dir="r" state="m"/>
    <connection from=":J03_14" to="J03_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_7" to="J03_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_8" to="J03_W3" fromLane="0" toLane="1" via=":J03_15_0" dir="l" state="m"/>
    <connection from=":J03_15" to="J03_W3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_9" to="J03_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_10" to="J03_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_N0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_3" to="J10_J20" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J10_4" to="J10_J11" fromLane="0" toLane="1" via=":J10_16_0" dir="r" state="m"/>
    <connection from=":J10_16" to="J10_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_5" to="J10_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_7" to="J10_S1" fromLane="0" toLane="2" via=":J10_17_0" dir="l" state="m"/>
    <connection from=":J10_17" to="J10_S1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J10_9" to="J10_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_9" to="J10_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J00" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J10_12" to="J10_S1" fromLane="0" toLane="1" via=":J10_18_0" dir="r" state="m"/>
    <connection from=":J10_18" to="J10_S1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_15" to="J10_J11" fromLane="0" toLane="2" via=":J10_19_0" dir="l" state="m"/>
    <connection from=":J10_19" to="J10_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_0" to="J11_J01" fromLane="0" toLane="1" via=":J11_14_0" dir="r" state="m"/>
    <connection from=":J11_14" to="J11_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_1" to="J11_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_1" to="J11_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="1" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_4" to="J11_J12" fromLane="0" toLane="1" via=":J11_16_0" dir="r" state="m"/>
    <connection from=":J11_16" to="J11_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_5" to="J11_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J10" fromLane="0" toLane="2" via=":J11_17_0" dir="l" state="m"/>
    <connection from=":J11_17" to="J11_J10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="1" via=":J11_18_0" dir="r" state="m"/>
    <connection from=":J11_18" to="J11_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_10" to="J11_J01" fromLane="0" toLane="1" via=":J11_19_0" dir="l" state="m"/>
    <connection from=":J11_19" to="J11_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_11" to="J11_J10" fromLane="0" toLane="1" via=":J11_20_0" dir="r" state="m"/>
    <connection from=":J11_20" to="J11_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_12" to="J11_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J12" fromLane="0" toLane="2" via=":J11_21_0" dir="l" state="m"/>
    <connection from=":J11_21" to="J11_J12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J12_0" to="J12_J13" fromLane="0" toLane="1" via=":J12_14_0" dir="r" state="m"/>
    <connection from=":J12_14" to="J12_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_1" to="J12_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="0" toLane="2" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_4" to="J12_J13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J11" fromLane="0" toLane="1" via=":J12_16_0" dir="r" state="m"/>
    <connection from=":J12_16" to="J12_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_8" to="J12_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_9" to="J12_J13" fromLane="0" toLane="2" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J13" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J12_10" to="J12_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_11" to="J12_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="1" via=":J13_14_0" dir="r" state="m"/>
    <connection from=":J13_14" to="J13_J03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J13_3" to="J13_J23" fromLane="0" toLane="1" via=":J13_15_0" dir="l" state="m"/>
    <connection from=":J13_15" to="J13_J23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J13_4" to="J13_N1" fromLane="0" toLane="1" via=":J13_16_0" dir="r" state="m"/>
    <connection from=":J13_16" to="J13_N1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J13_5" to="J13_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_6" to="J13_J12" fromLane="0" toLane="2" via=":J13_17_0" dir="l" state="m"/>
    <connection from=":J13_17" to="J13_J12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J13_7" to="J13_J23" fromLane="0" toLane="1" via=":J13_18_0" dir="r" state="m"/>
    <connection from=":J13_18" to="J13_J23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J13_8" to="J13_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_8" to="J13_N1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J13_10" to="J13_J03" fromLane="0" toLane="1" via=":J13_19_0" dir="l" state="m"/>
    <connection from=":J13_19" to="J13_J03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J13_11" to="J13_J12" fromLane="0" toLane="1" via=":J13_20_0" dir="r" state="m"/>
    <connection from=":J13_20" to="J13_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J13_12" to="J13_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_N1" fromLane="0" toLane="2" via=":J13_21_0" dir="l" state="m"/>
    <connection from=":J13_21" to="J13_N1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J20_0" to="J20_J10" fromLane="0" toLane="1" via=":J20_14_0" dir="r" state="m"/>
    <connection from=":J20_14" to="J20_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_1" to="J20_S2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_J30" fromLane="0" toLane="2" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_J30" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J20_3" to="J20_J21" fromLane="0" toLane="1" via=":J20_16_0" dir="r" state="m"/>
    <connection from=":J20_16" to="J20_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_4" to="J20_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_4" to="J20_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_S2" fromLane="0" toLane="1" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_S2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J20_7" to="J20_J30" fromLane="0" toLane="1" via=":J20_18_0" dir="r" state="m"/>
    <connection from=":J20_18" to="J20_J30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_8" to="J20_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_9" to="J20_J10" fromLane="0" toLane="2" via=":J20_19_0" dir="l" state="m"/>
    <connection from=":J20_19" to="J20_J10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J20_10" to="J20_S2" fromLane="0" toLane="1" via=":J20_20_0" dir="r" state="m"/>
    <connection from=":J20_20" to="J20_S2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_11" to="J20_J30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_J30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J21" fromLane="0" toLane="1" via=":J20_21_0" dir="l" state="m"/>
    <connection from=":J20_21" to="J20_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_0" to="J21_J22" fromLane="0" toLane="1" via=":J21_12_0" dir="r" state="m"/>
    <connection from=":J21_12" to="J21_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_1" to="J21_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J20" fromLane="0" toLane="1" via=":J21_13_0" dir="l" state="m"/>
    <connection from=":J21_13" to="J21_J20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_3" to="J21_J31" fromLane="0" toLane="1" via=":J21_14_0" dir="r" state="m"/>
    <connection from=":J21_14" to="J21_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_4" to="J21_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J11" fromLane="0" toLane="1" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_6" to="J21_J20" fromLane="0" toLane="1" via=":J21_16_0" dir="r" state="m"/>
    <connection from=":J21_16" to="J21_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_7" to="J21_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="1" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_9" to="J21_J11" fromLane="0" toLane="1" via=":J21_18_0" dir="r" state="m"/>
    <connection from=":J21_18" to="J21_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_10" to="J21_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_J31" fromLane="0" toLane="1" via=":J21_19_0" dir="l" state="m"/>
    <connection from=":J21_19" to="J21_J31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_3" to="J22_J23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_4" to="J22_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_6" to="J22_J32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_7" to="J22_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_9" to="J22_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_10" to="J22_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="1" via=":J23_12_0" dir="r" state="m"/>
    <connection from=":J23_12" to="J23_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_1" to="J23_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_J33" fromLane="0" toLane="1" via=":J23_13_0" dir="l" state="m"/>
    <connection from=":J23_13" to="J23_J33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J23_3" to="J23_N2" fromLane="0" toLane="1" via=":J23_14_0" dir="r" state="m"/>
    <connection from=":J23_14" to="J23_N2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_4" to="J23_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J22" fromLane="0" toLane="1" via=":J23_15_0" dir="l" state="m"/>
    <connection from=":J23_15" to="J23_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J23_6" to="J23_J33" fromLane="0" toLane="1" via=":J23_16_0" dir="r" state="m"/>
    <connection from=":J23_16" to="J23_J33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_7" to="J23_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_8" to="J23_J13" fromLane="0" toLane="1" via=":J23_17_0" dir="l" state="m"/>
    <connection from=":J23_17" to="J23_J13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J23_9" to="J23_J22" fromLane="0" toLane="1" via=":J23_18_0" dir="r" state="m"/>
    <connection from=":J23_18" to="J23_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J23_10" to="J23_J33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_11" to="J23_N2" fromLane="0" toLane="1" via=":J23_19_0" dir="l" state="m"/>
    <connection from=":J23_19" to="J23_N2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J30_0" to="J30_J31" fromLane="0" toLane="1" via=":J30_16_0" dir="r" state="m"/>
    <connection from=":J30_16" to="J30_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_1" to="J30_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_1" to="J30_J20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J30_3" to="J30_S3" fromLane="0" toLane="2" via=":J30_17_0" dir="l" state="m"/>
    <connection from=":J30_17" to="J30_S3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J30_4" to="J30_E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_5" to="J30_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_5" to="J30_J31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J30_7" to="J30_J20" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J30_8" to="J30_S3" fromLane="0" toLane="1" via=":J30_18_0" dir="r" state="m"/>
    <connection from=":J30_18" to="J30_S3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_9" to="J30_E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_9" to="J30_E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_J31" fromLane="0" toLane="2" via=":J30_19_0" dir="l" state="m"/>
    <connection from=":J30_19" to="J30_J31" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J30_12" to="J30_J20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_13" to="J30_S3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_13" to="J30_S3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J30_15" to="J30_E0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J31_0" to="J31_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J31_1" to="J31_J30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_1" to="J31_J30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J31_3" to="J31_E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_4" to="J31_J32" fromLane="0" toLane="1" via=":J31_14_0" dir="r" state="m"/>
    <connection from=":J31_14" to="J31_J32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_5" to="J31_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_6" to="J31_J30" fromLane="0" toLane="2" via=":J31_15_0" dir="l" state="m"/>
    <connection from=":J31_15" to="J31_J30" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J31_7" to="J31_E1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J31_8" to="J31_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_8" to="J31_J32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J31_10" to="J31_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_11" to="J31_J30" fromLane="0" toLane="1" via=":J31_16_0" dir="r" state="m"/>
    <connection from=":J31_16" to="J31_J30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_12" to="J31_E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_13" to="J31_J32" fromLane="0" toLane="2" via=":J31_17_0" dir="l" state="m"/>
    <connection from=":J31_17" to="J31_J32" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J32_0" to="J32_J33" fromLane="0" toLane="1" via=":J32_14_0" dir="r" state="m"/>
    <connection from=":J32_14" to="J32_J33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_1" to="J32_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_2" to="J32_J31" fromLane="0" toLane="2" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="J32_J31" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J32_3" to="J32_E2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J32_4" to="J32_J33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_4" to="J32_J33" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J32_6" to="J32_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_7" to="J32_J31" fromLane="0" toLane="1" via=":J32_16_0" dir="r" state="m"/>
    <connection from=":J32_16" to="J32_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_8" to="J32_E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_9" to="J32_J33" fromLane="0" toLane="2" via=":J32_17_0" dir="l" state="m"/>
    <connection from=":J32_17" to="J32_J33" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J32_10" to="J32_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J32_11" to="J32_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_11" to="J32_J31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_0" to="J33_J23" fromLane="0" toLane="1" via=":J33_14_0" dir="r" state="m"/>
    <connection from=":J33_14" to="J33_J23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J33_1" to="J33_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J33_3" to="J33_E3" fromLane="0" toLane="1" via=":J33_15_0" dir="l" state="m"/>
    <connection from=":J33_15" to="J33_E3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J33_4" to="J33_N3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J33_5" to="J33_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_6" to="J33_J32" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J33_7" to="J33_E3" fromLane="0" toLane="1" via=":J33_16_0" dir="r" state="m"/>
    <connection from=":J33_16" to="J33_E3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J33_8" to="J33_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_8" to="J33_N3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J33_10" to="J33_J23" fromLane="0" toLane="1" via=":J33_17_0" dir="l" state="m"/>
    <connection from=":J33_17" to="J33_J23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J33_11" to="J33_J32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J33_12" to="J33_E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_13" to="J33_N3" fromLane="0" toLane="2" dir="l" state="M"/>

    <connection from=":E0_w0" to="E0_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_E0" to=":E0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E1_w0" to="E1_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_E1" to=":E1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E2_w0" to="E2_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_E2" to=":E2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":E3_w0" to="E3_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J33_E3" to=":E3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c0" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c1" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c2" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_c3" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w0" to=":J00_c3" fromLane="0" toLane="0" tl="J00" linkIndex="17" dir="s" state="M"/>
    <connection from=":J00_w0" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J00" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w1" to=":J00_c0" fromLane="0" toLane="0" tl="J00" linkIndex="14" dir="s" state="M"/>
    <connection from=":J00_w1" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S0_J00" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w2" to=":J00_c1" fromLane="0" toLane="0" tl="J00" linkIndex="15" dir="s" state="M"/>
    <connection from=":J00_w2" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W0_J00" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w3" to=":J00_c2" fromLane="0" toLane="0" tl="J00" linkIndex="16" dir="s" state="M"/>
    <connection from=":J00_w3" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J00" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c0" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c1" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c2" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c3" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w0" to=":J01_c3" fromLane="0" toLane="0" tl="J01" linkIndex="15" dir="s" state="M"/>
    <connection from=":J01_w0" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J01" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w1" to=":J01_c0" fromLane="0" toLane="0" tl="J01" linkIndex="12" dir="s" state="M"/>
    <connection from=":J01_w1" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J01" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w2" to=":J01_c1" fromLane="0" toLane="0" tl="J01" linkIndex="13" dir="s" state="M"/>
    <connection from=":J01_w2" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J01" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w3" to=":J01_c2" fromLane="0" toLane="0" tl="J01" linkIndex="14" dir="s" state="M"/>
    <connection from=":J01_w3" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W1_J01" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c0" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c1" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c2" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c3" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w0" to=":J02_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w0" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_J02" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w1" to=":J02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w1" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J02" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w2" to=":J02_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J02_w2" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J02" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w3" to=":J02_c2" fromLane="0" toLane="0" dir="s" state="m"/>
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
    <connection from=":J10_w0" to=":J10_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J10_w0" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J10" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w1" to=":J10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J10_w1" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J10" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w2" to=":J10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J10_w2" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S1_J10" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w3" to=":J10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J10_w3" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J10" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c0" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c1" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c2" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_c3" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w0" to=":J11_c3" fromLane="0" toLane="0" tl="J11" linkIndex="17" dir="s" state="M"/>
    <connection from=":J11_w0" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J11" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w1" to=":J11_c0" fromLane="0" toLane="0" tl="J11" linkIndex="14" dir="s" state="M"/>
    <connection from=":J11_w1" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J11" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w2" to=":J11_c1" fromLane="0" toLane="0" tl="J11" linkIndex="15" dir="s" state="M"/>
    <connection from=":J11_w2" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J11" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w3" to=":J11_c2" fromLane="0" toLane="0" tl="J11" linkIndex="16" dir="s" state="M"/>
    <connection from=":J11_w3" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J11" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c0" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c1" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c2" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c3" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w0" to=":J12_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w0" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J12" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w1" to=":J12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w1" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J12" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w2" to=":J12_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w2" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J12" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w3" to=":J12_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w3" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J12" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c0" to=":J13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c1" to=":J13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c2" to=":J13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_c3" to=":J13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w0" to=":J13_c3" fromLane="0" toLane="0" tl="J13" linkIndex="17" dir="s" state="M"/>
    <connection from=":J13_w0" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N1_J13" to=":J13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w1" to=":J13_c0" fromLane="0" toLane="0" tl="J13" linkIndex="14" dir="s" state="M"/>
    <connection from=":J13_w1" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_J13" to=":J13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w2" to=":J13_c1" fromLane="0" toLane="0" tl="J13" linkIndex="15" dir="s" state="M"/>
    <connection from=":J13_w2" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J13" to=":J13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_w3" to=":J13_c2" fromLane="0" toLane="0" tl="J13" linkIndex="16" dir="s" state="M"/>
    <connection from=":J13_w3" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_J13" to=":J13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c0" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c1" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c2" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_c3" to=":J20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w0" to=":J20_c3" fromLane="0" toLane="0" tl="J20" linkIndex="17" dir="s" state="M"/>
    <connection from=":J20_w0" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J20" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w1" to=":J20_c0" fromLane="0" toLane="0" tl="J20" linkIndex="14" dir="s" state="M"/>
    <connection from=":J20_w1" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_J20" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w2" to=":J20_c1" fromLane="0" toLane="0" tl="J20" linkIndex="15" dir="s" state="M"/>
    <connection from=":J20_w2" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2_J20" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w3" to=":J20_c2" fromLane="0" toLane="0" tl="J20" linkIndex="16" dir="s" state="M"/>
    <connection from=":J20_w3" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J20" to=":J20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c0" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c1" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c2" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_c3" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w0" to=":J21_c3" fromLane="0" toLane="0" tl="J21" linkIndex="15" dir="s" state="M"/>
    <connection from=":J21_w0" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J21" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w1" to=":J21_c0" fromLane="0" toLane="0" tl="J21" linkIndex="12" dir="s" state="M"/>
    <connection from=":J21_w1" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J21" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w2" to=":J21_c1" fromLane="0" toLane="0" tl="J21" linkIndex="13" dir="s" state="M"/>
    <connection from=":J21_w2" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J21" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w3" to=":J21_c2" fromLane="0" toLane="0" tl="J21" linkIndex="14" dir="s" state="M"/>
    <connection from=":J21_w3" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J21" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c0" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c1" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c2" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c3" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w0" to=":J22_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w0" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_J22" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w1" to=":J22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w1" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J22" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w2" to=":J22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w2" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J22" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w3" to=":J22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w3" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J22" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c0" to=":J23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c1" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c2" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c3" to=":J23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w0" to=":J23_c3" fromLane="0" toLane="0" tl="J23" linkIndex="15" dir="s" state="M"/>
    <connection from=":J23_w0" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2_J23" to=":J23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w1" to=":J23_c0" fromLane="0" toLane="0" tl="J23" linkIndex="12" dir="s" state="M"/>
    <connection from=":J23_w1" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J33_J23" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w2" to=":J23_c1" fromLane="0" toLane="0" tl="J23" linkIndex="13" dir="s" state="M"/>
    <connection from=":J23_w2" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J23" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w3" to=":J23_c2" fromLane="0" toLane="0" tl="J23" linkIndex="14" dir="s" state="M"/>
    <connection from=":J23_w3" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J23" to=":J23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c0" to=":J30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c1" to=":J30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c2" to=":J30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c3" to=":J30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w0" to=":J30_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w0" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0_J30" to=":J30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w1" to=":J30_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w1" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S3_J30" to=":J30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w2" to=":J30_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w2" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J30" to=":J30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w3" to=":J30_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w3" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J30" to=":J30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c0" to=":J31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c1" to=":J31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c2" to=":J31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c3" to=":J31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w0" to=":J31_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w0" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J31" to=":J31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w1" to=":J31_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w1" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1_J31" to=":J31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w2" to=":J31_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w2" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_J31" to=":J31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w3" to=":J31_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J31_w3" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J31" to=":J31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c0" to=":J32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c1" to=":J32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c2" to=":J32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_c3" to=":J32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w0" to=":J32_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J32_w0" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2_J32" to=":J32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w1" to=":J32_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J32_w1" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J32" to=":J32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w2" to=":J32_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J32_w2" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J32" to=":J32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_w3" to=":J32_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J32_w3" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J33_J32" to=":J32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_c0" to=":J33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_c1" to=":J33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_c2" to=":J33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_c3" to=":J33_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_w0" to=":J33_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J33_w0" to="J33_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N3_J33" to=":J33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_w1" to=":J33_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J33_w1" to="J33_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E3_J33" to=":J33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_w2" to=":J33_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J33_w2" to="J33_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J33" to=":J33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_w3" to=":J33_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J33_w3" to="J33_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_J33" to=":J33_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N0_w0" to="N0_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_N0" to=":N0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N1_w0" to="N1_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_N1" to=":N1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N2_w0" to="N2_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_N2" to=":N2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":N3_w0" to="N3_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J33_N3" to=":N3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":W3_w0" to="W3_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_W3" to=":W3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
