<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=b44bb44566011608a66f23234a83a31d73abbbe4aa47156cd30519a67d21cedb netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5 sidewalks.guess crossings.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="112.41,119.47,911.30,855.61" origBoundary="112.41,119.47,911.30,855.61" projParameter="!"/>

    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="878.55,277.14 878.55,279.14 878.55,262.34 878.55,264.34"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="905.29,419.28 905.29,421.28 905.29,410.88 905.29,412.88"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="911.30,552.24 911.30,554.24 911.30,543.84 911.30,545.84"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="890.86,738.81 890.86,740.81 890.86,730.41 890.86,732.41"/>
    </edge>
    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="8.39" length="8.40" shape="281.94,244.32 278.84,244.76 276.32,246.13 274.77,247.97"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.89" shape="281.94,244.32 265.06,244.27"/>
        <lane id=":J00_1_1" index="1" disallow="pedestrian" speed="11.11" length="16.89" shape="281.96,241.12 265.06,241.07"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" disallow="pedestrian" speed="8.69" length="3.65" shape="281.96,241.12 278.39,240.40"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" disallow="pedestrian" speed="8.39" length="4.08" shape="274.77,247.97 274.40,248.42 273.06,251.64"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" disallow="pedestrian" speed="8.69" length="13.17" shape="278.39,240.40 278.15,240.35 275.42,238.08 273.79,234.32 273.24,229.07"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" disallow="pedestrian" speed="6.53" length="4.75" shape="276.44,229.07 276.79,231.53 277.83,233.29 278.02,233.41"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" disallow="pedestrian" speed="8.33" length="22.93" shape="276.44,229.07 276.29,235.46 275.77,240.50 274.74,245.46 273.06,251.64"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" disallow="pedestrian" speed="9.14" length="5.30" shape="276.44,229.07 275.73,234.32"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" disallow="pedestrian" speed="6.53" length="4.29" shape="278.02,233.41 279.57,234.36 282.01,234.72"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" disallow="pedestrian" speed="9.14" length="13.56" shape="275.73,234.32 273.60,238.07 270.04,240.32 265.06,241.07"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" disallow="pedestrian" speed="7.17" length="6.62" shape="265.06,234.67 268.64,234.32 271.20,233.27 271.37,233.07"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" disallow="pedestrian" speed="11.11" length="16.94" shape="265.06,234.67 282.01,234.72"/>
        <lane id=":J00_8_1" index="1" disallow="pedestrian" speed="11.11" length="16.94" shape="265.06,237.87 281.99,237.92"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" disallow="pedestrian" speed="8.49" length="4.25" shape="265.06,237.87 269.25,238.60"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" disallow="pedestrian" speed="7.17" length="4.56" shape="271.37,233.07 272.73,231.52 273.24,229.07"/>
    </edge>
    <edge id=":J00_19" function="internal">
        <lane id=":J00_19_0" index="0" disallow="pedestrian" speed="8.49" length="15.26" shape="269.25,238.60 270.02,238.73 273.01,241.31 274.02,245.62 273.06,251.64"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" disallow="pedestrian" speed="6.26" length="5.76" shape="269.98,250.77 270.36,247.93 269.67,245.90 269.06,245.48"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" disallow="pedestrian" speed="8.33" length="22.06" shape="269.98,250.77 271.64,244.73 272.63,240.06 273.11,235.33 273.24,229.07"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" disallow="pedestrian" speed="9.72" length="6.38" shape="269.98,250.77 272.10,245.13 272.29,244.84"/>
    </edge>
    <edge id=":J00_20" function="internal">
        <lane id=":J00_20_0" index="0" disallow="pedestrian" speed="6.26" length="4.28" shape="269.06,245.48 267.90,244.68 265.06,244.27"/>
    </edge>
    <edge id=":J00_21" function="internal">
        <lane id=":J00_21_0" index="0" disallow="pedestrian" speed="9.72" length="12.54" shape="272.29,244.84 274.81,241.11 278.10,238.70 281.99,237.92"/>
    </edge>
    <edge id=":J00_c0" function="crossing" crossingEdges="J00_J10 J10_J00">
        <lane id=":J00_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="280.02,233.11 279.93,245.91" outlineShape="282.02,233.12 281.93,245.92 280.17,246.08 278.64,246.59 277.92,247.05 278.05,229.23 278.15,230.30 278.48,231.31 279.04,232.10 279.81,232.66 280.81,233.00"/>
    </edge>
    <edge id=":J00_c1" function="crossing" crossingEdges="J00_S0 S0_J00">
        <lane id=":J00_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="271.64,231.07 278.04,231.07" outlineShape="271.64,229.07 278.04,229.07 278.15,230.30 278.48,231.31 279.04,232.10 279.81,232.66 280.14,232.77 278.04,233.07 271.64,233.07 269.33,232.36 270.00,232.07 270.91,231.29 271.46,230.29"/>
    </edge>
    <edge id=":J00_c2" function="crossing" crossingEdges="J00_W0 W0_J00">
        <lane id=":J00_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="267.06,245.87 267.06,233.07" outlineShape="265.06,245.97 265.06,232.97 267.07,232.96 268.72,232.63 269.06,232.48 269.06,233.07 269.06,245.87 268.63,247.90 268.23,246.99 267.50,246.37 266.45,245.99"/>
    </edge>
    <edge id=":J00_c3" function="crossing" crossingEdges="J00_J01 J01_J00">
        <lane id=":J00_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="275.14,250.16 268.99,248.41" outlineShape="274.60,252.08 268.44,250.34 268.70,248.97 268.63,247.86 268.23,246.99 267.50,246.37 269.53,246.49 275.69,248.23 276.39,248.43 276.19,248.64 275.29,250.19"/>
    </edge>
    <edge id=":J00_w0" function="walkingarea">
        <lane id=":J00_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.75" width="4.00" shape="274.60,252.08 276.52,252.62 281.91,247.92 281.93,245.92 280.17,246.08 278.64,246.59 277.31,247.44 276.19,248.64 275.29,250.19"/>
    </edge>
    <edge id=":J00_w1" function="walkingarea">
        <lane id=":J00_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="282.02,233.12 282.04,231.13 280.04,229.07 278.04,229.07 278.15,230.30 278.48,231.31 279.04,232.10 279.81,232.66 280.81,233.00"/>
    </edge>
    <edge id=":J00_w2" function="walkingarea">
        <lane id=":J00_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.64" width="4.00" shape="271.64,229.07 269.64,229.07 265.06,231.07 265.06,233.07 267.07,232.96 268.72,232.63 270.00,232.07 270.91,231.29 271.46,230.29"/>
    </edge>
    <edge id=":J00_w3" function="walkingarea">
        <lane id=":J00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="265.06,245.87 265.06,247.87 266.52,249.79 268.44,250.34 268.70,248.97 268.63,247.86 268.23,246.99 267.50,246.37 266.45,245.99"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.14" shape="231.06,396.89 230.63,394.37 229.54,392.58 227.79,391.50 225.38,391.14"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.71" shape="231.06,396.89 230.98,391.95 231.24,388.56 231.97,385.23 233.31,380.46"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" disallow="pedestrian" speed="8.33" length="15.70" shape="231.06,396.89 231.59,392.97 233.48,390.16 236.74,388.43 241.37,387.80"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="6.91" length="10.48" shape="241.42,391.00 238.21,391.41 235.95,392.50 234.63,394.29 234.26,396.78"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.03" shape="241.42,391.00 225.38,391.14"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="7.81" length="16.45" shape="241.42,391.00 236.74,390.41 233.83,388.45 232.69,385.14 233.31,380.46"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="6.25" length="10.10" shape="236.39,381.33 236.01,384.20 236.71,386.24 238.49,387.44 241.37,387.80"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.71" shape="236.39,381.33 235.13,385.81 234.43,388.95 234.18,392.13 234.26,396.78"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" disallow="pedestrian" speed="9.45" length="15.95" shape="236.39,381.33 234.67,385.62 232.25,388.69 229.16,390.53 225.38,391.14"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" disallow="pedestrian" speed="8.19" length="11.78" shape="225.38,387.94 228.06,387.47 230.27,386.07 232.03,383.73 233.31,380.46"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.98" shape="225.38,387.94 241.37,387.80"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" disallow="pedestrian" speed="8.10" length="14.18" shape="225.38,387.94 229.15,388.49 231.89,390.15 233.59,392.91 234.26,396.78"/>
    </edge>
    <edge id=":J01_c0" function="crossing" crossingEdges="J01_J02 J02_J01">
        <lane id=":J01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="235.79,394.73 229.39,394.95" outlineShape="235.86,396.73 229.46,396.94 229.31,395.66 228.94,394.61 228.37,393.79 227.59,393.21 227.29,393.10 229.32,392.95 235.72,392.73 238.02,393.23 237.18,393.68 236.42,394.47 235.97,395.49"/>
    </edge>
    <edge id=":J01_c1" function="crossing" crossingEdges="J01_J11 J11_J01">
        <lane id=":J01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="239.34,386.23 239.44,392.63" outlineShape="241.34,386.20 241.44,392.60 239.70,392.74 238.28,393.10 237.46,393.53 237.44,392.66 237.34,386.26 237.74,384.24 238.15,385.13 238.88,385.74 239.95,386.10"/>
    </edge>
    <edge id=":J01_c2" function="crossing" crossingEdges="J01_J00 J00_J01">
        <lane id=":J01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="231.23,381.95 237.39,383.69" outlineShape="231.78,380.02 237.93,381.77 237.67,383.14 237.75,384.26 238.15,385.13 238.88,385.74 236.85,385.61 230.69,383.87 230.13,383.71 230.27,383.53 231.10,381.95"/>
    </edge>
    <edge id=":J01_c3" function="crossing" crossingEdges="J01_W1 W1_J01">
        <lane id=":J01_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="227.38,392.74 227.38,386.34" outlineShape="225.38,392.74 225.38,386.34 226.84,386.16 228.14,385.64 229.28,384.76 229.38,384.64 229.38,396.30 229.31,395.66 228.94,394.61 228.37,393.79 227.59,393.21 226.59,392.86"/>
    </edge>
    <edge id=":J01_w0" function="walkingarea">
        <lane id=":J01_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="225.38,392.74 225.38,394.74 227.46,397.01 229.46,396.94 229.31,395.66 228.94,394.61 228.37,393.79 227.59,393.21 226.59,392.86"/>
    </edge>
    <edge id=":J01_w1" function="walkingarea">
        <lane id=":J01_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.14" width="4.00" shape="235.86,396.73 237.86,396.66 241.47,394.60 241.44,392.60 239.70,392.74 238.28,393.10 237.18,393.68 236.42,394.47 235.97,395.49"/>
    </edge>
    <edge id=":J01_w2" function="walkingarea">
        <lane id=":J01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="241.34,386.20 241.31,384.20 239.86,382.31 237.93,381.77 237.67,383.14 237.75,384.26 238.15,385.13 238.88,385.74 239.95,386.10"/>
    </edge>
    <edge id=":J01_w3" function="walkingarea">
        <lane id=":J01_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.38" width="4.00" shape="231.78,380.02 229.85,379.48 225.38,384.34 225.38,386.34 226.84,386.16 228.14,385.64 229.28,384.76 230.27,383.53 231.10,381.95"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="6.56" length="4.93" shape="236.44,560.96 236.07,558.51 234.98,556.77 234.64,556.57"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.52" shape="236.44,560.96 236.17,546.45"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="8.12" length="3.88" shape="236.44,560.96 236.98,557.12"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" disallow="pedestrian" speed="6.56" length="4.25" shape="234.64,556.57 233.17,555.72 230.64,555.37"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" disallow="pedestrian" speed="8.12" length="10.37" shape="236.98,557.12 238.61,554.33 241.34,552.59 245.17,551.90"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="6.65" length="4.94" shape="245.29,555.10 242.81,555.54 241.05,556.67 240.88,556.95"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="8.33" length="14.66" shape="245.29,555.10 230.64,555.37"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="8.03" length="4.19" shape="245.29,555.10 241.42,554.68 241.16,554.54"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" disallow="pedestrian" speed="6.65" length="4.27" shape="240.88,556.95 239.99,558.47 239.64,560.95"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" disallow="pedestrian" speed="8.03" length="10.16" shape="241.16,554.54 238.60,553.10 236.85,550.36 236.17,546.45"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" disallow="pedestrian" speed="6.55" length="4.88" shape="239.37,546.34 239.80,548.85 240.92,550.61 241.13,550.73"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.62" shape="239.37,546.34 239.64,560.95"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" disallow="pedestrian" speed="7.97" length="4.24" shape="239.37,546.34 238.94,550.29 238.81,550.52"/>
    </edge>
    <edge id=":J02_16" function="internal">
        <lane id=":J02_16_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" shape="241.13,550.73 242.71,551.63 245.17,551.90"/>
    </edge>
    <edge id=":J02_17" function="internal">
        <lane id=":J02_17_0" index="0" disallow="pedestrian" speed="7.97" length="10.20" shape="238.81,550.52 237.34,553.11 234.57,554.81 230.64,555.37"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" disallow="pedestrian" speed="6.47" length="4.86" shape="230.64,552.17 233.13,551.81 234.88,550.74 235.03,550.49"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" disallow="pedestrian" speed="8.33" length="14.54" shape="230.64,552.17 245.17,551.90"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" disallow="pedestrian" speed="8.05" length="3.97" shape="230.64,552.17 234.57,552.72"/>
    </edge>
    <edge id=":J02_18" function="internal">
        <lane id=":J02_18_0" index="0" disallow="pedestrian" speed="6.47" length="4.29" shape="235.03,550.49 235.90,548.95 236.17,546.45"/>
    </edge>
    <edge id=":J02_19" function="internal">
        <lane id=":J02_19_0" index="0" disallow="pedestrian" speed="8.05" length="10.36" shape="234.57,552.72 237.38,554.37 239.07,557.11 239.64,560.95"/>
    </edge>
    <edge id=":J02_c0" function="crossing" crossingEdges="J02_J03 J03_J02">
        <lane id=":J02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="241.23,558.95 234.83,558.96" outlineShape="241.24,560.95 234.74,560.97 234.72,559.74 234.37,558.75 233.78,557.97 232.97,557.41 232.71,557.33 234.83,556.96 241.23,556.95 243.30,557.15 243.06,557.24 242.26,557.84 241.69,558.65 241.35,559.69"/>
    </edge>
    <edge id=":J02_c1" function="crossing" crossingEdges="J02_J12 J12_J02">
        <lane id=":J02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="243.11,550.37 243.36,556.77" outlineShape="245.11,550.30 245.36,556.69 245.36,556.79 244.09,556.86 243.06,557.24 242.26,557.84 241.69,558.65 241.61,558.90 241.36,556.85 241.12,550.45 241.40,548.32 241.49,548.58 242.07,549.37 242.87,549.92 243.89,550.23"/>
    </edge>
    <edge id=":J02_c2" function="crossing" crossingEdges="J02_J01 J01_J02">
        <lane id=":J02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.64,548.50 241.03,548.28" outlineShape="234.57,546.50 240.97,546.28 241.12,547.55 241.49,548.58 242.07,549.37 242.87,549.92 243.16,550.01 241.10,550.28 234.71,550.50 232.59,550.22 232.88,550.12 233.66,549.55 234.19,548.76 234.50,547.75"/>
    </edge>
    <edge id=":J02_c3" function="crossing" crossingEdges="J02_W2 W2_J02">
        <lane id=":J02_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="232.64,556.97 232.64,550.57" outlineShape="230.64,556.97 230.64,550.57 231.88,550.46 232.88,550.12 233.66,549.55 234.19,548.76 234.28,548.46 234.64,550.57 234.64,556.97 234.47,559.03 234.37,558.75 233.78,557.97 232.97,557.41 231.92,557.08"/>
    </edge>
    <edge id=":J02_w0" function="walkingarea">
        <lane id=":J02_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="230.64,556.97 230.64,558.97 232.84,560.97 234.84,560.96 234.72,559.74 234.37,558.75 233.78,557.97 232.97,557.41 231.92,557.08"/>
    </edge>
    <edge id=":J02_w1" function="walkingarea">
        <lane id=":J02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.45" width="4.00" shape="241.24,560.95 243.24,560.94 245.43,558.69 245.36,556.69 244.09,556.86 243.06,557.24 242.26,557.84 241.69,558.65 241.35,559.69"/>
    </edge>
    <edge id=":J02_w2" function="walkingarea">
        <lane id=":J02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="245.11,550.30 245.04,548.30 242.96,546.22 240.97,546.28 241.12,547.55 241.49,548.58 242.07,549.37 242.87,549.92 243.89,550.23"/>
    </edge>
    <edge id=":J02_w3" function="walkingarea">
        <lane id=":J02_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="234.57,546.50 232.57,546.57 230.64,548.57 230.64,550.57 231.88,550.46 232.88,550.12 233.66,549.55 234.19,548.76 234.50,547.75"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.05" shape="236.80,712.02 236.45,709.40 235.40,707.52 235.19,707.39"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.81" shape="236.80,712.02 236.78,697.21"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" disallow="pedestrian" speed="7.93" length="4.08" shape="236.80,712.02 237.38,707.99"/>
    </edge>
    <edge id=":J03_12" function="internal">
        <lane id=":J03_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.32" shape="235.19,707.39 233.64,706.40 231.19,706.02"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" disallow="pedestrian" speed="7.93" length="10.65" shape="237.38,707.99 239.13,705.20 242.03,703.67 246.10,703.39"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" disallow="pedestrian" speed="6.43" length="5.00" shape="245.86,706.58 243.30,706.76 241.47,707.72 241.28,708.02"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.69" shape="245.86,706.58 231.19,706.02"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" disallow="pedestrian" speed="8.35" length="4.05" shape="245.86,706.58 241.90,705.74"/>
    </edge>
    <edge id=":J03_14" function="internal">
        <lane id=":J03_14_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" shape="241.28,708.02 240.37,709.48 240.00,712.02"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" disallow="pedestrian" speed="8.35" length="10.59" shape="241.90,705.74 239.06,703.90 237.36,701.06 236.78,697.21"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" disallow="pedestrian" speed="6.93" length="5.56" shape="239.98,697.20 240.37,699.74 241.52,701.62 242.19,702.04"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" disallow="pedestrian" speed="8.33" length="14.82" shape="239.98,697.20 240.00,712.02"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.08" shape="239.98,697.20 239.44,701.06 239.35,701.22"/>
    </edge>
    <edge id=":J03_16" function="internal">
        <lane id=":J03_16_0" index="0" disallow="pedestrian" speed="6.93" length="4.20" shape="242.19,702.04 243.43,702.83 246.10,703.39"/>
    </edge>
    <edge id=":J03_17" function="internal">
        <lane id=":J03_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.13" shape="239.35,701.22 237.79,703.82 235.04,705.47 231.19,706.02"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" disallow="pedestrian" speed="6.50" length="4.76" shape="231.19,702.82 233.64,702.47 235.39,701.42 235.51,701.21"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" disallow="pedestrian" speed="11.11" length="14.93" shape="231.19,702.82 246.10,703.39"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" disallow="pedestrian" speed="8.09" length="4.31" shape="231.19,702.82 235.04,703.40 235.39,703.61"/>
    </edge>
    <edge id=":J03_18" function="internal">
        <lane id=":J03_18_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="235.51,701.21 236.44,699.66 236.78,697.21"/>
    </edge>
    <edge id=":J03_19" function="internal">
        <lane id=":J03_19_0" index="0" disallow="pedestrian" speed="8.09" length="10.22" shape="235.39,703.61 237.80,705.12 239.45,708.00 240.00,712.02"/>
    </edge>
    <edge id=":J03_c0" function="crossing" crossingEdges="J03_N0 N0_J03">
        <lane id=":J03_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="241.60,710.02 235.20,710.02" outlineShape="241.70,712.02 235.10,712.02 235.09,710.68 234.75,709.58 234.20,708.72 233.42,708.11 233.20,708.03 235.20,708.02 241.60,708.02 243.70,708.40 243.44,708.47 242.64,708.98 242.06,709.75 241.72,710.76"/>
    </edge>
    <edge id=":J03_c1" function="crossing" crossingEdges="J03_J13 J13_J03">
        <lane id=":J03_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="244.23,701.65 243.75,708.03" outlineShape="246.23,701.70 245.74,708.28 244.48,708.20 243.44,708.47 242.64,708.98 242.06,709.75 241.97,710.00 241.75,707.88 242.23,701.50 242.35,699.93 242.75,700.47 243.65,701.13 244.81,701.57"/>
    </edge>
    <edge id=":J03_c2" function="crossing" crossingEdges="J03_J02 J02_J03">
        <lane id=":J03_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="235.19,699.21 241.59,699.20" outlineShape="235.18,697.21 241.68,697.20 241.71,698.51 242.10,699.60 242.75,700.47 243.64,701.13 241.59,701.20 235.19,701.21 233.08,700.89 233.41,700.77 234.19,700.22 234.74,699.44 235.07,698.44"/>
    </edge>
    <edge id=":J03_c3" function="crossing" crossingEdges="J03_W3 W3_J03">
        <lane id=":J03_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.19,707.62 233.19,701.22" outlineShape="231.19,707.62 231.19,701.22 232.41,701.11 233.41,700.77 234.19,700.22 234.74,699.44 234.85,699.11 235.19,701.22 235.19,707.62 234.80,709.74 234.75,709.58 234.20,708.72 233.42,708.11 232.41,707.74"/>
    </edge>
    <edge id=":J03_w0" function="walkingarea">
        <lane id=":J03_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.49" width="4.00" shape="231.19,707.62 231.19,709.62 233.20,712.02 235.20,712.02 235.09,710.68 234.75,709.58 234.20,708.72 233.42,708.11 232.41,707.74"/>
    </edge>
    <edge id=":J03_w1" function="walkingarea">
        <lane id=":J03_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="241.60,712.02 243.60,712.02 245.59,710.17 245.74,708.18 244.48,708.20 243.44,708.47 242.64,708.98 242.06,709.75 241.72,710.76"/>
    </edge>
    <edge id=":J03_w2" function="walkingarea">
        <lane id=":J03_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.83" width="4.00" shape="246.22,701.80 246.37,699.80 243.58,697.19 241.58,697.20 241.71,698.51 242.10,699.60 242.75,700.47 243.65,701.13 244.81,701.57"/>
    </edge>
    <edge id=":J03_w3" function="walkingarea">
        <lane id=":J03_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="235.18,697.21 233.18,697.22 231.19,699.22 231.19,701.22 232.41,701.11 233.41,700.77 234.19,700.22 234.74,699.44 235.07,698.44"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="7.54" length="7.26" shape="411.69,253.22 411.02,249.76 409.68,247.28 408.94,246.73"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.02" shape="411.69,253.22 410.65,230.09"/>
        <lane id=":J10_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.02" shape="414.88,252.95 413.85,230.09"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="9.12" length="6.13" shape="414.88,252.95 415.25,246.84"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" disallow="pedestrian" speed="7.54" length="4.35" shape="408.94,246.73 407.65,245.78 404.95,245.27"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" disallow="pedestrian" speed="9.12" length="15.56" shape="415.25,246.84 417.53,242.71 421.74,240.58 427.87,240.44"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="6.31" length="5.47" shape="427.10,246.80 424.34,246.86 422.45,247.82 422.16,248.33"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.40" shape="427.10,246.80 420.55,246.01 416.05,245.56 411.54,245.36 404.95,245.27"/>
        <lane id=":J10_5_1" index="1" disallow="pedestrian" speed="11.11" length="22.40" shape="427.48,243.62 420.83,242.82 416.26,242.37 411.67,242.16 404.97,242.07"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" disallow="pedestrian" speed="10.16" length="5.85" shape="427.48,243.62 421.80,242.22"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" disallow="pedestrian" speed="6.31" length="4.29" shape="422.16,248.33 421.42,249.67 421.26,252.42"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" disallow="pedestrian" speed="10.16" length="15.49" shape="421.80,242.22 421.52,242.15 417.26,239.41 414.70,235.39 413.85,230.09"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" disallow="pedestrian" speed="7.72" length="7.85" shape="420.25,230.09 420.75,232.86 422.25,234.99 424.35,236.22"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" disallow="pedestrian" speed="13.89" length="22.49" shape="420.25,230.09 421.26,252.42"/>
        <lane id=":J10_9_1" index="1" disallow="pedestrian" speed="13.89" length="22.49" shape="417.05,230.09 418.07,252.69"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" disallow="pedestrian" speed="9.25" length="3.83" shape="417.05,230.09 416.51,233.88"/>
    </edge>
    <edge id=":J10_20" function="internal">
        <lane id=":J10_20_0" index="0" disallow="pedestrian" speed="7.72" length="4.06" shape="424.35,236.22 424.75,236.45 428.25,237.26"/>
    </edge>
    <edge id=":J10_21" function="internal">
        <lane id=":J10_21_0" index="0" disallow="pedestrian" speed="9.25" length="15.60" shape="416.51,233.88 416.30,235.36 414.03,239.12 410.26,241.36 404.97,242.07"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" disallow="pedestrian" speed="6.50" length="4.77" shape="405.02,235.67 407.48,235.34 409.24,234.30 409.37,234.09"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" disallow="pedestrian" speed="11.11" length="23.12" shape="405.02,235.67 411.94,235.76 416.67,235.98 421.38,236.44 428.25,237.26"/>
        <lane id=":J10_13_1" index="1" disallow="pedestrian" speed="11.11" length="23.12" shape="405.00,238.87 411.81,238.96 416.46,239.17 421.10,239.63 427.87,240.44"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" disallow="pedestrian" speed="10.02" length="4.60" shape="405.00,238.87 409.53,239.64"/>
    </edge>
    <edge id=":J10_22" function="internal">
        <lane id=":J10_22_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="409.37,234.09 410.30,232.54 410.65,230.09"/>
    </edge>
    <edge id=":J10_23" function="internal">
        <lane id=":J10_23_0" index="0" disallow="pedestrian" speed="10.02" length="16.65" shape="409.53,239.64 410.29,239.77 414.23,242.37 416.82,246.68 418.07,252.69"/>
    </edge>
    <edge id=":J10_c0" function="crossing" crossingEdges="J10_J11 J11_J10">
        <lane id=":J10_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="422.69,250.29 409.93,251.36" outlineShape="422.85,252.29 410.10,253.35 410.00,253.36 409.80,251.38 409.28,249.77 409.08,249.42 409.76,249.37 422.52,248.30 424.60,248.55 424.49,248.58 423.68,249.09 423.14,249.88 422.86,250.95"/>
    </edge>
    <edge id=":J10_c1" function="crossing" crossingEdges="J10_J20 J20_J10">
        <lane id=":J10_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="426.46,235.44 424.92,248.14" outlineShape="428.44,235.68 426.90,248.38 426.89,248.48 425.56,248.34 424.49,248.58 423.68,249.09 423.14,249.88 423.11,250.00 422.93,247.90 424.47,235.20 424.55,234.55 424.78,234.70 426.43,235.30"/>
    </edge>
    <edge id=":J10_c2" function="crossing" crossingEdges="J10_S1 S1_J10">
        <lane id=":J10_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="409.05,232.09 421.85,232.09" outlineShape="409.05,230.09 421.85,230.09 422.03,231.57 422.58,232.84 423.50,233.88 423.82,234.09 421.85,234.09 409.05,234.09 406.94,233.75 407.27,233.64 408.05,233.09 408.60,232.31 408.94,231.31"/>
    </edge>
    <edge id=":J10_c3" function="crossing" crossingEdges="J10_J00 J00_J10">
        <lane id=":J10_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="406.94,246.88 407.03,234.09" outlineShape="404.94,246.87 405.03,234.07 406.26,233.97 407.27,233.64 408.05,233.09 408.60,232.31 408.71,231.99 409.03,234.10 408.94,246.90 408.81,248.97 408.54,248.51 407.56,247.61 406.36,247.06"/>
    </edge>
    <edge id=":J10_w0" function="walkingarea">
        <lane id=":J10_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.97" width="4.00" shape="404.94,246.87 404.92,248.87 408.10,253.52 410.10,253.35 409.80,251.38 409.28,249.77 408.54,248.51 407.56,247.61 406.36,247.06"/>
    </edge>
    <edge id=":J10_w1" function="walkingarea">
        <lane id=":J10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="422.85,252.29 424.84,252.12 426.66,250.37 426.90,248.38 425.56,248.34 424.49,248.58 423.68,249.09 423.14,249.88 422.86,250.95"/>
    </edge>
    <edge id=":J10_w2" function="walkingarea">
        <lane id=":J10_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.19" width="4.00" shape="428.44,235.68 428.68,233.69 423.85,230.09 421.85,230.09 422.03,231.57 422.58,232.84 423.50,233.88 424.78,234.70 426.43,235.30"/>
    </edge>
    <edge id=":J10_w3" function="walkingarea">
        <lane id=":J10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="409.05,230.09 407.05,230.09 405.05,232.07 405.03,234.07 406.26,233.97 407.27,233.64 408.05,233.09 408.60,232.31 408.94,231.31"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="7.78" length="11.48" shape="437.80,387.86 435.30,388.43 433.34,389.95 431.92,392.44 431.04,395.90"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.56" shape="437.80,387.86 416.25,388.33"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="8.93" length="17.18" shape="437.80,387.86 432.66,387.43 428.88,385.80 426.45,382.97 425.39,378.94"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="6.85" length="9.71" shape="431.77,378.40 432.34,381.20 433.52,383.18 435.31,384.33 437.71,384.67"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.21" shape="431.77,378.40 432.15,383.60 432.18,387.18 431.82,390.74 431.04,395.90"/>
        <lane id=":J11_4_1" index="1" disallow="pedestrian" speed="13.89" length="17.21" shape="428.58,378.67 428.94,383.64 428.97,387.07 428.63,390.48 427.88,395.41"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="8.73" length="17.99" shape="428.58,378.67 428.10,382.82 425.89,385.82 421.94,387.65 416.25,388.33"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" disallow="pedestrian" speed="6.59" length="9.77" shape="416.20,385.13 419.01,384.73 420.94,383.60 422.01,381.76 422.20,379.20"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.52" shape="416.20,385.13 437.71,384.67"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" disallow="pedestrian" speed="8.54" length="18.41" shape="416.20,385.13 421.92,385.70 425.77,387.60 427.76,390.84 427.88,395.41"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" disallow="pedestrian" speed="6.34" length="9.62" shape="421.55,394.43 421.58,391.73 420.71,389.81 418.93,388.68 416.25,388.33"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.69" shape="421.55,394.43 422.24,389.94 422.55,386.84 422.53,383.73 422.20,379.20"/>
        <lane id=":J11_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.69" shape="424.72,394.92 425.43,390.21 425.76,386.95 425.74,383.68 425.39,378.94"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" disallow="pedestrian" speed="9.66" length="18.19" shape="424.72,394.92 426.10,390.56 428.73,387.40 432.60,385.43 437.71,384.67"/>
    </edge>
    <edge id=":J11_c0" function="crossing" crossingEdges="J11_J21 J21_J11">
        <lane id=":J11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="435.66,383.12 435.85,389.52" outlineShape="437.66,383.07 437.85,389.56 436.53,389.68 435.40,390.26 434.44,391.19 433.92,392.04 433.56,379.54 433.59,379.77 434.02,380.99 434.64,381.92 435.45,382.58 436.46,382.96"/>
    </edge>
    <edge id=":J11_c1" function="crossing" crossingEdges="J11_J10 J10_J11">
        <lane id=":J11_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="420.77,381.33 433.53,380.26" outlineShape="420.61,379.34 433.36,378.27 433.46,378.26 433.59,379.77 434.02,380.99 434.64,381.92 434.93,382.15 433.69,382.26 420.94,383.32 418.79,383.04 419.67,382.45 420.27,381.64 420.58,380.60"/>
    </edge>
    <edge id=":J11_c2" function="crossing" crossingEdges="J11_J01 J01_J11">
        <lane id=":J11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="418.27,389.90 418.17,383.50" outlineShape="416.27,389.93 416.17,383.53 417.62,383.40 418.79,383.04 419.67,382.45 420.15,381.80 420.17,383.47 420.27,389.87 419.89,391.95 419.86,391.79 419.38,390.96 418.63,390.38 417.59,390.03"/>
    </edge>
    <edge id=":J11_c3" function="crossing" crossingEdges="J11_J12 J12_J11">
        <lane id=":J11_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="432.93,394.17 420.28,392.21" outlineShape="432.72,396.16 419.87,394.17 420.06,392.87 419.86,391.79 419.38,390.96 418.63,390.38 418.48,390.33 420.59,390.23 433.23,392.19 433.78,392.28 433.65,392.49 433.05,394.14"/>
    </edge>
    <edge id=":J11_w0" function="walkingarea">
        <lane id=":J11_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.08" width="4.00" shape="432.62,396.14 434.60,396.45 437.91,391.46 437.85,389.46 436.53,389.68 435.40,390.26 434.44,391.19 433.65,392.49 433.05,394.14"/>
    </edge>
    <edge id=":J11_w1" function="walkingarea">
        <lane id=":J11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.79" width="4.00" shape="437.66,383.07 437.60,381.07 435.35,378.10 433.36,378.27 433.59,379.77 434.02,380.99 434.64,381.92 435.45,382.58 436.46,382.96"/>
    </edge>
    <edge id=":J11_w2" function="walkingarea">
        <lane id=":J11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.60" width="4.00" shape="420.61,379.34 418.61,379.50 416.14,381.53 416.17,383.53 417.62,383.40 418.79,383.04 419.67,382.45 420.27,381.64 420.58,380.60"/>
    </edge>
    <edge id=":J11_w3" function="walkingarea">
        <lane id=":J11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="416.27,389.93 416.30,391.93 418.00,393.88 419.97,394.19 420.06,392.87 419.86,391.79 419.38,390.96 418.63,390.38 417.59,390.03"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="7.54" length="6.92" shape="399.28,557.76 398.44,554.07 397.09,551.47 396.93,551.34"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="13.89" length="17.95" shape="399.28,557.76 398.52,552.35 398.19,548.60 398.36,544.86 399.10,539.46"/>
        <lane id=":J12_1_1" index="1" disallow="pedestrian" speed="13.89" length="17.95" shape="402.45,557.32 401.73,552.19 401.41,548.63 401.56,545.08 402.26,539.95"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="8.50" length="4.11" shape="402.45,557.32 402.59,553.22"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="7.54" length="4.61" shape="396.93,551.34 395.23,549.95 392.85,549.50"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="8.50" length="15.28" shape="402.59,553.22 402.62,552.34 404.76,549.04 408.86,547.42 414.93,547.48"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="6.27" length="5.71" shape="414.52,550.66 411.67,550.70 409.76,551.68 409.44,552.32"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" disallow="pedestrian" speed="8.33" length="21.74" shape="414.52,550.66 408.36,549.89 403.71,549.46 399.06,549.35 392.85,549.50"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="8.96" length="6.23" shape="414.52,550.66 408.64,549.33 408.46,549.23"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="409.44,552.32 408.80,553.59 408.79,556.45"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" disallow="pedestrian" speed="8.96" length="12.19" shape="408.46,549.23 404.63,547.11 402.51,543.98 402.26,539.95"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="6.88" length="6.30" shape="408.59,540.93 408.66,543.45 409.74,545.38 411.06,546.23"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="13.89" length="16.09" shape="408.59,540.93 407.97,545.51 407.84,548.68 408.14,551.86 408.79,556.45"/>
        <lane id=":J12_8_1" index="1" disallow="pedestrian" speed="13.89" length="16.09" shape="405.43,540.44 404.77,545.29 404.63,548.66 404.94,552.02 405.62,556.88"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="9.38" length="3.78" shape="405.43,540.44 404.22,544.02"/>
    </edge>
    <edge id=":J12_18" function="internal">
        <lane id=":J12_18_0" index="0" disallow="pedestrian" speed="6.88" length="4.11" shape="411.06,546.23 411.83,546.73 414.93,547.48"/>
    </edge>
    <edge id=":J12_19" function="internal">
        <lane id=":J12_19_0" index="0" disallow="pedestrian" speed="9.38" length="13.20" shape="404.22,544.02 404.14,544.25 401.61,547.03 397.85,548.78 392.85,549.50"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="7.40" length="6.14" shape="392.73,546.31 395.13,545.80 397.00,544.49 397.74,543.30"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" disallow="pedestrian" speed="8.33" length="22.27" shape="392.73,546.31 399.02,546.15 403.86,546.28 408.68,546.71 414.93,547.48"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="9.44" length="5.09" shape="392.73,546.31 397.80,546.81"/>
    </edge>
    <edge id=":J12_20" function="internal">
        <lane id=":J12_20_0" index="0" disallow="pedestrian" speed="7.40" length="4.11" shape="397.74,543.30 398.32,542.38 399.10,539.46"/>
    </edge>
    <edge id=":J12_21" function="internal">
        <lane id=":J12_21_0" index="0" disallow="pedestrian" speed="9.44" length="13.53" shape="397.80,546.81 401.64,548.74 404.24,552.10 405.62,556.88"/>
    </edge>
    <edge id=":J12_c0" function="crossing" crossingEdges="J12_J13 J13_J12">
        <lane id=":J12_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="410.10,554.25 397.42,556.00" outlineShape="410.37,556.23 397.69,557.98 397.29,555.84 396.73,554.09 397.14,554.02 409.82,552.27 411.90,552.42 411.04,552.95 410.53,553.75 410.31,554.85"/>
    </edge>
    <edge id=":J12_c1" function="crossing" crossingEdges="J12_J22 J22_J12">
        <lane id=":J12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="413.15,545.64 412.33,551.99" outlineShape="415.13,545.90 414.32,552.24 414.30,552.34 414.32,552.24 412.94,552.19 411.84,552.43 411.04,552.95 410.53,553.75 410.35,551.74 411.16,545.39 411.28,544.48 412.10,545.05 413.44,545.57"/>
    </edge>
    <edge id=":J12_c2" function="crossing" crossingEdges="J12_J11 J11_J12">
        <lane id=":J12_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="397.21,541.19 409.86,543.15" outlineShape="397.42,539.20 410.27,541.19 410.14,542.42 410.45,543.48 411.10,544.36 411.90,544.91 409.56,545.13 396.91,543.17 396.05,543.04 396.61,542.20 397.16,540.85"/>
    </edge>
    <edge id=":J12_c3" function="crossing" crossingEdges="J12_J02 J02_J12">
        <lane id=":J12_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="394.91,551.03 394.67,544.63" outlineShape="392.91,551.10 392.67,544.71 393.92,544.51 395.00,544.03 395.90,543.26 396.44,542.45 396.67,544.56 396.91,550.95 396.31,553.31 396.01,552.75 395.14,551.80 394.10,551.25"/>
    </edge>
    <edge id=":J12_w0" function="walkingarea">
        <lane id=":J12_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.06" width="4.00" shape="392.91,551.10 392.99,553.10 395.71,558.25 397.69,557.98 397.29,555.84 396.73,554.09 396.01,552.75 395.14,551.80 394.10,551.25"/>
    </edge>
    <edge id=":J12_w1" function="walkingarea">
        <lane id=":J12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="410.37,556.23 412.35,555.96 414.06,554.23 414.32,552.24 412.94,552.19 411.84,552.43 411.04,552.95 410.53,553.75 410.31,554.85"/>
    </edge>
    <edge id=":J12_w2" function="walkingarea">
        <lane id=":J12_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="415.13,545.90 415.39,543.91 412.15,541.48 410.17,541.18 410.14,542.42 410.45,543.48 411.10,544.36 412.10,545.05 413.44,545.57"/>
    </edge>
    <edge id=":J12_w3" function="walkingarea">
        <lane id=":J12_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.32" width="4.00" shape="397.52,539.22 395.54,538.91 392.60,542.71 392.67,544.71 393.92,544.51 395.00,544.03 395.90,543.26 396.61,542.20 397.16,540.85"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" disallow="pedestrian" speed="7.37" length="7.07" shape="421.49,726.33 421.05,723.40 419.74,721.24 418.42,720.39"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" disallow="pedestrian" speed="13.89" length="16.53" shape="421.49,726.33 421.46,721.49 421.31,718.18 420.95,714.88 420.29,710.09"/>
        <lane id=":J13_1_1" index="1" disallow="pedestrian" speed="13.89" length="16.53" shape="424.69,726.33 424.66,721.36 424.50,717.96 424.13,714.58 423.46,709.65"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" disallow="pedestrian" speed="8.60" length="3.73" shape="424.69,726.33 425.38,722.66"/>
    </edge>
    <edge id=":J13_14" function="internal">
        <lane id=":J13_14_0" index="0" disallow="pedestrian" speed="7.37" length="4.15" shape="418.42,720.39 417.55,719.83 414.49,719.19"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" disallow="pedestrian" speed="8.60" length="13.81" shape="425.38,722.66 425.47,722.20 427.82,719.38 431.73,717.88 437.20,717.70"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" disallow="pedestrian" speed="6.42" length="9.29" shape="436.96,720.89 434.39,721.07 432.56,722.03 431.46,723.78 431.09,726.33"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" disallow="pedestrian" speed="11.11" length="22.53" shape="436.96,720.89 414.49,719.19"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" disallow="pedestrian" speed="10.04" length="19.21" shape="436.96,720.89 431.59,719.84 427.55,717.62 424.84,714.22 423.46,709.65"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" disallow="pedestrian" speed="8.24" length="8.35" shape="429.80,708.78 430.70,712.50 432.23,715.23 433.32,716.10"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" disallow="pedestrian" speed="13.89" length="17.41" shape="429.80,708.78 430.51,713.96 430.90,717.52 431.06,721.10 431.09,726.33"/>
        <lane id=":J13_8_1" index="1" disallow="pedestrian" speed="13.89" length="17.41" shape="426.63,709.21 427.32,714.27 427.70,717.74 427.86,721.23 427.89,726.33"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" disallow="pedestrian" speed="8.52" length="4.08" shape="426.63,709.21 426.47,713.29"/>
    </edge>
    <edge id=":J13_16" function="internal">
        <lane id=":J13_16_0" index="0" disallow="pedestrian" speed="8.24" length="4.29" shape="433.32,716.10 434.40,716.97 437.20,717.70"/>
    </edge>
    <edge id=":J13_17" function="internal">
        <lane id=":J13_17_0" index="0" disallow="pedestrian" speed="8.52" length="14.76" shape="426.47,713.29 426.44,713.96 424.35,717.21 420.37,718.95 414.49,719.19"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" disallow="pedestrian" speed="6.31" length="9.78" shape="414.73,716.00 417.49,715.81 419.34,714.76 420.27,712.86 420.29,710.09"/>
    </edge>
    <edge id=":J13_12" function="internal">
        <lane id=":J13_12_0" index="0" disallow="pedestrian" speed="11.11" length="22.54" shape="414.73,716.00 437.20,717.70"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" disallow="pedestrian" speed="9.35" length="18.64" shape="414.73,716.00 420.49,717.02 424.60,719.08 427.07,722.18 427.89,726.33"/>
    </edge>
    <edge id=":J13_c0" function="crossing" crossingEdges="J13_N1 N1_J13">
        <lane id=":J13_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="432.69,724.33 419.89,724.33" outlineShape="432.69,726.33 419.89,726.33 419.74,724.75 419.28,723.43 418.51,722.38 419.89,722.33 432.69,722.33 434.79,722.71 434.53,722.77 433.73,723.29 433.15,724.06 432.81,725.07"/>
    </edge>
    <edge id=":J13_c1" function="crossing" crossingEdges="J13_J23 J23_J13">
        <lane id=":J13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="435.33,715.96 434.84,722.34" outlineShape="437.33,716.11 436.84,722.49 436.83,722.59 436.84,722.49 435.57,722.51 434.53,722.77 433.73,723.29 433.15,724.06 433.07,724.30 432.85,722.18 433.34,715.80 433.47,714.13 434.46,715.10 435.79,715.79"/>
    </edge>
    <edge id=":J13_c2" function="crossing" crossingEdges="J13_J12 J12_J13">
        <lane id=":J13_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="418.98,712.29 431.66,710.54" outlineShape="418.70,710.31 431.38,708.56 431.82,710.76 432.43,712.45 431.93,712.52 419.25,714.27 417.16,714.13 417.26,714.10 418.05,713.55 418.55,712.73 418.77,711.65"/>
    </edge>
    <edge id=":J13_c3" function="crossing" crossingEdges="J13_J03 J03_J13">
        <lane id=":J13_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="416.37,720.94 416.85,714.55" outlineShape="414.37,720.79 414.85,714.41 416.20,714.38 417.26,714.10 418.05,713.55 418.55,712.73 418.57,712.62 418.84,714.70 418.36,721.09 418.28,722.21 417.44,721.59 416.06,721.06"/>
    </edge>
    <edge id=":J13_w0" function="walkingarea">
        <lane id=":J13_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.65" width="4.00" shape="414.37,720.79 414.23,722.78 417.89,726.33 419.89,726.33 419.74,724.75 419.28,723.43 418.51,722.38 417.44,721.59 416.06,721.06"/>
    </edge>
    <edge id=":J13_w1" function="walkingarea">
        <lane id=":J13_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="432.69,726.33 434.69,726.33 436.68,724.48 436.84,722.49 435.57,722.51 434.53,722.77 433.73,723.29 433.15,724.06 432.81,725.07"/>
    </edge>
    <edge id=":J13_w2" function="walkingarea">
        <lane id=":J13_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.81" width="4.00" shape="437.33,716.11 437.48,714.11 433.36,708.28 431.38,708.56 431.82,710.76 432.48,712.58 433.36,714.03 434.46,715.10 435.79,715.79"/>
    </edge>
    <edge id=":J13_w3" function="walkingarea">
        <lane id=":J13_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="418.70,710.31 416.72,710.58 415.00,712.41 414.85,714.41 416.20,714.38 417.26,714.10 418.05,713.55 418.55,712.73 418.77,711.65"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="6.91" length="9.55" shape="625.31,270.22 622.76,270.48 620.82,271.49 619.50,273.25 618.80,275.75"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.37" shape="625.31,270.22 609.87,268.92"/>
        <lane id=":J20_1_1" index="1" disallow="pedestrian" speed="11.11" length="15.37" shape="625.44,267.02 610.25,265.75"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="8.90" length="17.28" shape="625.44,267.02 621.76,266.09 619.14,263.61 617.56,259.60 617.04,254.06"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="6.79" length="9.64" shape="620.24,254.06 620.58,256.85 621.60,258.88 623.31,260.14 625.69,260.63"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" disallow="pedestrian" speed="11.11" length="21.77" shape="620.24,254.06 620.21,260.27 620.03,264.94 619.60,269.59 618.80,275.75"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="8.57" length="17.95" shape="620.24,254.06 619.62,259.63 617.74,263.43 614.62,265.47 610.25,265.75"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" disallow="pedestrian" speed="6.38" length="9.44" shape="611.02,259.39 613.65,259.33 615.54,258.42 616.66,256.67 617.04,254.06"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" disallow="pedestrian" speed="11.11" length="14.85" shape="611.02,259.39 625.69,260.63"/>
        <lane id=":J20_8_1" index="1" disallow="pedestrian" speed="11.11" length="14.85" shape="610.64,262.57 625.57,263.83"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" disallow="pedestrian" speed="8.82" length="17.69" shape="610.64,262.57 614.83,263.84 617.58,266.46 618.91,270.43 618.80,275.75"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" disallow="pedestrian" speed="6.73" length="9.83" shape="615.63,275.32 615.56,272.82 614.57,270.92 612.68,269.62 609.87,268.92"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" disallow="pedestrian" speed="11.11" length="21.33" shape="615.63,275.32 616.42,269.22 616.84,264.72 617.01,260.21 617.04,254.06"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" disallow="pedestrian" speed="8.99" length="16.85" shape="615.63,275.32 616.86,270.17 618.93,266.53 621.83,264.42 625.57,263.83"/>
    </edge>
    <edge id=":J20_c0" function="crossing" crossingEdges="J20_J30 J30_J20">
        <lane id=":J20_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="623.76,258.95 623.25,271.74" outlineShape="625.76,259.03 625.25,271.82 623.93,271.89 622.81,272.20 621.90,272.77 621.19,273.59 621.91,255.06 621.95,255.53 622.28,256.75 622.82,257.71 623.58,258.41 624.56,258.85"/>
    </edge>
    <edge id=":J20_c1" function="crossing" crossingEdges="J20_S2 S2_J20">
        <lane id=":J20_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="615.44,256.06 621.84,256.06" outlineShape="615.44,254.06 621.84,254.06 621.95,255.53 622.28,256.75 622.82,257.71 623.20,258.06 621.84,258.06 615.44,258.06 613.35,257.66 613.56,257.62 614.38,257.12 614.97,256.37 615.32,255.35"/>
    </edge>
    <edge id=":J20_c2" function="crossing" crossingEdges="J20_J10 J10_J20">
        <lane id=":J20_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="611.66,270.75 613.20,258.04" outlineShape="609.68,270.51 611.21,257.80 611.23,257.70 611.21,257.80 612.51,257.84 613.56,257.62 614.38,257.12 614.97,256.37 615.04,256.17 615.19,258.28 613.65,270.99 613.48,272.34 613.23,271.96 612.35,271.29 611.16,270.80"/>
    </edge>
    <edge id=":J20_c3" function="crossing" crossingEdges="J20_J21 J21_J20">
        <lane id=":J20_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="620.66,273.99 614.32,273.12" outlineShape="620.38,275.97 614.04,275.10 614.08,273.86 613.80,272.82 613.23,271.96 612.35,271.29 614.59,271.14 620.93,272.01 622.73,272.26 621.90,272.77 621.19,273.59 620.68,274.66"/>
    </edge>
    <edge id=":J20_w0" function="walkingarea">
        <lane id=":J20_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="620.38,275.97 622.37,276.24 625.17,273.82 625.25,271.82 623.93,271.89 622.81,272.20 621.90,272.77 621.19,273.59 620.68,274.66"/>
    </edge>
    <edge id=":J20_w1" function="walkingarea">
        <lane id=":J20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.72" width="4.00" shape="625.76,259.03 625.84,257.03 623.84,254.06 621.84,254.06 621.95,255.53 622.28,256.75 622.82,257.71 623.58,258.41 624.56,258.85"/>
    </edge>
    <edge id=":J20_w2" function="walkingarea">
        <lane id=":J20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="615.44,254.06 613.44,254.06 611.45,255.82 611.21,257.80 612.51,257.84 613.56,257.62 614.38,257.12 614.97,256.37 615.32,255.35"/>
    </edge>
    <edge id=":J20_w3" function="walkingarea">
        <lane id=":J20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="4.00" shape="609.68,270.51 609.44,272.50 612.06,274.83 614.04,275.10 614.08,273.86 613.80,272.82 613.23,271.96 612.35,271.29 611.16,270.80"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="7.08" length="5.98" shape="601.80,390.37 601.20,387.20 600.00,384.95 599.84,384.83"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.08" shape="601.80,390.37 601.41,385.62 601.27,382.35 601.45,379.08 602.04,374.36"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="7.82" length="4.64" shape="601.80,390.37 602.08,385.74"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" disallow="pedestrian" speed="7.08" length="4.47" shape="599.84,384.83 598.20,383.64 595.79,383.25"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" disallow="pedestrian" speed="7.82" length="11.61" shape="602.08,385.74 603.82,382.72 607.01,381.31 611.65,381.52"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="6.27" length="5.73" shape="611.05,384.67 608.19,384.54 606.23,385.40 605.87,386.03"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.38" shape="611.05,384.67 606.57,383.81 603.47,383.34 600.35,383.18 595.79,383.25"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" disallow="pedestrian" speed="8.47" length="4.89" shape="611.05,384.67 606.68,383.30 606.43,383.12"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="605.87,386.03 605.16,387.26 604.99,390.11"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" disallow="pedestrian" speed="8.47" length="10.51" shape="606.43,383.12 603.72,381.12 602.17,378.14 602.04,374.36"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="7.08" length="6.35" shape="605.21,374.79 605.33,377.23 606.45,379.16 607.84,380.11"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.38" shape="605.21,374.79 604.65,379.31 604.48,382.44 604.61,385.57 604.99,390.11"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" disallow="pedestrian" speed="8.46" length="3.95" shape="605.21,374.79 604.20,378.40 604.08,378.56"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" disallow="pedestrian" speed="7.08" length="4.09" shape="607.84,380.11 608.55,380.59 611.65,381.52"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" disallow="pedestrian" speed="8.46" length="10.02" shape="604.08,378.56 602.29,381.02 599.49,382.63 595.79,383.25"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" disallow="pedestrian" speed="7.05" length="5.18" shape="595.70,380.05 598.19,379.64 600.07,378.55 600.35,378.16"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.07" shape="595.70,380.05 600.46,379.97 603.72,380.14 606.96,380.63 611.65,381.52"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" disallow="pedestrian" speed="8.47" length="3.79" shape="595.70,380.05 599.45,380.59"/>
    </edge>
    <edge id=":J21_18" function="internal">
        <lane id=":J21_18_0" index="0" disallow="pedestrian" speed="7.05" length="4.23" shape="600.35,378.16 601.36,376.79 602.04,374.36"/>
    </edge>
    <edge id=":J21_19" function="internal">
        <lane id=":J21_19_0" index="0" disallow="pedestrian" speed="8.47" length="11.61" shape="599.45,380.59 602.25,382.44 604.09,385.62 604.99,390.11"/>
    </edge>
    <edge id=":J21_c0" function="crossing" crossingEdges="J21_J22 J22_J21">
        <lane id=":J21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="606.42,387.99 600.04,388.51" outlineShape="606.58,389.98 600.20,390.50 599.95,388.74 599.51,387.31 599.09,386.58 599.88,386.51 606.26,386.00 608.32,386.26 607.44,386.74 606.88,387.52 606.59,388.60"/>
    </edge>
    <edge id=":J21_c1" function="crossing" crossingEdges="J21_J31 J31_J21">
        <lane id=":J21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="609.98,379.58 608.79,385.86" outlineShape="611.94,379.95 610.75,386.24 609.37,386.10 608.27,386.27 607.44,386.74 606.88,387.52 606.82,385.49 608.01,379.20 608.16,378.43 608.85,378.92 610.22,379.51"/>
    </edge>
    <edge id=":J21_c2" function="crossing" crossingEdges="J21_J20 J20_J21">
        <lane id=":J21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="600.18,376.12 606.52,376.99" outlineShape="600.45,374.14 606.79,375.01 606.79,376.22 607.13,377.27 607.82,378.18 608.60,378.74 606.25,378.97 599.91,378.10 598.15,377.86 598.97,377.31 599.66,376.48 600.16,375.42"/>
    </edge>
    <edge id=":J21_c3" function="crossing" crossingEdges="J21_J11 J11_J21">
        <lane id=":J21_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="597.84,384.79 597.65,378.40" outlineShape="595.84,384.85 595.65,378.45 596.96,378.30 598.06,377.92 598.97,377.31 599.60,376.56 599.65,378.34 599.84,384.73 599.36,387.04 598.88,386.21 598.06,385.43 597.04,384.98"/>
    </edge>
    <edge id=":J21_w0" function="walkingarea">
        <lane id=":J21_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.25" width="4.00" shape="595.84,384.85 595.90,386.85 598.21,390.66 600.20,390.50 599.95,388.74 599.51,387.31 598.88,386.21 598.06,385.43 597.04,384.98"/>
    </edge>
    <edge id=":J21_w1" function="walkingarea">
        <lane id=":J21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="606.58,389.98 608.57,389.82 610.38,388.20 610.75,386.24 609.37,386.10 608.27,386.27 607.44,386.74 606.88,387.52 606.59,388.60"/>
    </edge>
    <edge id=":J21_w2" function="walkingarea">
        <lane id=":J21_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="4.00" shape="611.94,379.95 612.32,377.98 608.78,375.28 606.79,375.01 606.79,376.22 607.13,377.27 607.82,378.18 608.85,378.92 610.22,379.51"/>
    </edge>
    <edge id=":J21_w3" function="walkingarea">
        <lane id=":J21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.76" width="4.00" shape="600.45,374.14 598.47,373.87 595.59,376.45 595.65,378.45 596.96,378.30 598.06,377.92 598.97,377.31 599.66,376.48 600.16,375.42"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="7.69" length="10.49" shape="626.09,575.64 623.31,576.42 621.23,577.80 619.87,579.80 619.21,582.41"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="8.33" length="16.37" shape="626.09,575.64 621.28,576.31 617.96,576.52 614.63,576.30 609.81,575.71"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="8.11" length="15.36" shape="626.09,575.64 622.02,575.62 619.00,574.16 617.02,571.26 616.09,566.93"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="6.64" length="9.94" shape="619.28,566.67 619.87,569.54 621.13,571.46 623.04,572.44 625.61,572.48"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.77" shape="619.28,566.67 619.65,571.34 619.79,574.55 619.65,577.75 619.21,582.41"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" disallow="pedestrian" speed="7.84" length="15.76" shape="619.28,566.67 619.00,571.12 617.33,574.11 614.27,575.64 609.81,575.71"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="6.31" length="9.77" shape="610.22,572.53 612.98,572.49 614.88,571.54 615.91,569.69 616.09,566.93"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.48" shape="610.22,572.53 614.77,573.10 617.92,573.30 621.07,573.11 625.61,572.48"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="8.31" length="15.13" shape="610.22,572.53 614.49,573.63 617.41,575.64 618.99,578.56 619.21,582.41"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="6.88" length="10.06" shape="616.02,582.07 615.85,579.61 614.76,577.73 612.75,576.43 609.81,575.71"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.18" shape="616.02,582.07 616.45,577.59 616.58,574.51 616.45,571.42 616.09,566.93"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="9.02" length="14.74" shape="616.02,582.07 616.95,578.37 618.86,575.53 621.74,573.57 625.61,572.48"/>
    </edge>
    <edge id=":J22_c0" function="crossing" crossingEdges="J22_J32 J32_J22">
        <lane id=":J22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="623.39,571.19 624.35,577.52" outlineShape="625.37,570.89 626.33,577.22 624.77,577.58 623.47,578.16 622.53,578.86 622.37,577.82 621.41,571.49 621.55,569.24 622.20,570.12 623.05,570.69 624.11,570.94"/>
    </edge>
    <edge id=":J22_c1" function="crossing" crossingEdges="J22_J21 J21_J22">
        <lane id=":J22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="614.65,569.05 621.03,568.54" outlineShape="614.39,567.07 620.97,566.54 621.11,568.05 621.55,569.24 622.20,570.12 622.64,570.41 621.19,570.53 614.81,571.05 612.73,570.79 612.84,570.77 613.65,570.26 614.20,569.47 614.48,568.41"/>
    </edge>
    <edge id=":J22_c2" function="crossing" crossingEdges="J22_J12 J12_J22">
        <lane id=":J22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="611.59,577.55 612.41,571.20" outlineShape="609.61,577.29 610.42,570.95 610.43,570.85 610.42,570.95 611.77,571.00 612.84,570.77 613.65,570.26 614.20,569.47 614.23,569.36 614.39,571.45 613.57,577.80 613.45,578.80 612.47,578.10 611.20,577.61"/>
    </edge>
    <edge id=":J22_c3" function="crossing" crossingEdges="J22_J23 J23_J22">
        <lane id=":J22_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="621.01,580.58 614.64,579.91" outlineShape="620.80,582.57 614.43,581.90 614.41,580.68 614.08,579.64 613.43,578.78 612.55,578.16 614.85,577.92 621.22,578.60 622.68,578.75 622.42,578.94 621.63,579.94 621.08,581.15"/>
    </edge>
    <edge id=":J22_w0" function="walkingarea">
        <lane id=":J22_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.53" width="4.00" shape="620.80,582.57 622.79,582.78 626.63,579.20 626.33,577.22 624.77,577.58 623.47,578.16 622.42,578.94 621.63,579.94 621.08,581.15"/>
    </edge>
    <edge id=":J22_w1" function="walkingarea">
        <lane id=":J22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.70" width="4.00" shape="625.37,570.89 625.07,568.92 622.86,566.38 620.87,566.55 621.11,568.05 621.55,569.24 622.20,570.12 623.05,570.69 624.11,570.94"/>
    </edge>
    <edge id=":J22_w2" function="walkingarea">
        <lane id=":J22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="614.49,567.06 612.50,567.22 610.68,568.96 610.42,570.95 611.77,571.00 612.84,570.77 613.65,570.26 614.20,569.47 614.48,568.41"/>
    </edge>
    <edge id=":J22_w3" function="walkingarea">
        <lane id=":J22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.94" width="4.00" shape="609.61,577.29 609.35,579.28 612.44,581.69 614.43,581.90 614.41,580.68 614.08,579.64 613.43,578.78 612.47,578.10 611.20,577.61"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" disallow="pedestrian" speed="6.80" length="9.39" shape="600.17,739.26 599.82,736.69 598.78,734.78 597.05,733.56 594.62,733.01"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.13" shape="600.17,739.26 600.19,734.77 600.28,731.70 600.52,728.64 600.98,724.17"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" disallow="pedestrian" speed="8.05" length="14.62" shape="600.17,739.26 600.75,735.36 602.49,732.60 605.39,730.99 609.46,730.52"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" disallow="pedestrian" speed="6.57" length="9.38" shape="609.39,733.72 606.76,734.01 604.87,735.04 603.75,736.79 603.37,739.26"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.79" shape="609.39,733.72 594.62,733.01"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" disallow="pedestrian" speed="7.93" length="14.80" shape="609.39,733.72 605.34,733.04 602.59,731.23 601.14,728.27 600.98,724.17"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" disallow="pedestrian" speed="6.42" length="9.32" shape="604.17,724.51 604.26,727.09 605.18,728.95 606.91,730.09 609.46,730.52"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" disallow="pedestrian" speed="11.11" length="14.79" shape="604.17,724.51 603.71,728.87 603.48,731.87 603.39,734.87 603.37,739.26"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" disallow="pedestrian" speed="8.16" length="14.48" shape="604.17,724.51 603.21,728.47 601.29,731.21 598.43,732.72 594.62,733.01"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" disallow="pedestrian" speed="6.70" length="9.43" shape="594.86,729.81 597.30,729.62 599.13,728.61 600.36,726.80 600.98,724.17"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" disallow="pedestrian" speed="11.11" length="14.61" shape="594.86,729.81 609.46,730.52"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" disallow="pedestrian" speed="8.25" length="14.27" shape="594.86,729.81 598.58,730.65 601.24,732.50 602.84,735.37 603.37,739.26"/>
    </edge>
    <edge id=":J23_c0" function="crossing" crossingEdges="J23_N2 N2_J23">
        <lane id=":J23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="604.97,737.26 598.57,737.26" outlineShape="604.97,739.26 598.57,739.26 598.46,737.93 598.12,736.81 597.55,735.92 596.77,735.26 598.57,735.26 604.97,735.26 607.08,735.66 606.92,735.71 606.07,736.25 605.46,737.03 605.09,738.03"/>
    </edge>
    <edge id=":J23_c1" function="crossing" crossingEdges="J23_J33 J33_J23">
        <lane id=":J23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="607.49,728.87 607.35,735.27" outlineShape="609.49,728.82 609.35,735.31 608.01,735.40 606.92,735.71 606.07,736.25 605.46,737.03 605.38,737.25 605.35,735.23 605.49,728.83 605.92,726.74 605.98,726.99 606.47,727.81 607.22,728.40 608.23,728.77"/>
    </edge>
    <edge id=":J23_c2" function="crossing" crossingEdges="J23_J22 J22_J23">
        <lane id=":J23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="599.18,725.99 605.55,726.66" outlineShape="599.39,724.00 605.76,724.67 605.74,725.95 605.98,726.99 606.47,727.81 607.22,728.40 607.46,728.49 605.34,728.65 598.97,727.98 597.34,727.81 598.05,727.32 598.69,726.48 599.14,725.37"/>
    </edge>
    <edge id=":J23_c3" function="crossing" crossingEdges="J23_J13 J13_J23">
        <lane id=":J23_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="596.49,734.75 596.98,728.37" outlineShape="594.49,734.60 594.98,728.22 596.20,728.19 597.22,727.88 598.05,727.32 598.69,726.48 599.14,725.37 599.27,724.68 598.29,737.38 598.12,736.81 597.55,735.92 596.76,735.26 595.74,734.82"/>
    </edge>
    <edge id=":J23_w0" function="walkingarea">
        <lane id=":J23_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="594.49,734.60 594.34,736.59 596.57,739.26 598.57,739.26 598.46,737.93 598.12,736.81 597.55,735.92 596.76,735.26 595.74,734.82"/>
    </edge>
    <edge id=":J23_w1" function="walkingarea">
        <lane id=":J23_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.46" width="4.00" shape="604.97,739.26 606.97,739.26 609.31,737.31 609.35,735.31 608.01,735.40 606.92,735.71 606.07,736.25 605.46,737.03 605.09,738.03"/>
    </edge>
    <edge id=":J23_w2" function="walkingarea">
        <lane id=":J23_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="609.49,728.92 609.54,726.92 607.75,724.88 605.76,724.67 605.74,725.95 605.98,726.99 606.47,727.81 607.22,728.40 608.23,728.77"/>
    </edge>
    <edge id=":J23_w3" function="walkingarea">
        <lane id=":J23_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.57" width="4.00" shape="599.39,724.00 597.40,723.79 595.14,726.23 594.98,728.22 596.20,728.19 597.22,727.88 598.05,727.32 598.69,726.48 599.14,725.37"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" disallow="pedestrian" speed="8.03" length="11.88" shape="759.06,282.34 758.07,279.33 756.37,277.15 753.96,275.78 750.82,275.24"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" disallow="pedestrian" speed="11.11" length="22.36" shape="759.06,282.34 757.96,276.12 757.32,271.29 757.02,266.43 756.95,260.13"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" disallow="pedestrian" speed="8.53" length="18.54" shape="759.06,282.34 758.67,276.56 759.92,272.44 762.83,269.96 767.38,269.14"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" disallow="pedestrian" speed="6.33" length="5.38" shape="767.38,275.54 764.69,275.93 762.93,277.09 762.71,277.60"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" disallow="pedestrian" speed="11.11" length="16.50" shape="767.38,275.54 750.82,275.24"/>
        <lane id=":J30_4_1" index="1" disallow="pedestrian" speed="11.11" length="16.50" shape="767.38,272.34 750.95,272.04"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" disallow="pedestrian" speed="9.01" length="4.63" shape="767.38,272.34 762.82,271.58"/>
    </edge>
    <edge id=":J30_14" function="internal">
        <lane id=":J30_14_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="762.71,277.60 762.10,279.04 762.20,281.76"/>
    </edge>
    <edge id=":J30_15" function="internal">
        <lane id=":J30_15_0" index="0" disallow="pedestrian" speed="9.01" length="13.66" shape="762.82,271.58 759.56,269.29 757.60,265.47 756.95,260.13"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" disallow="pedestrian" speed="6.98" length="10.55" shape="760.15,260.13 760.60,262.67 761.96,264.49 764.22,265.58 767.38,265.94"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" disallow="pedestrian" speed="11.11" length="21.78" shape="760.15,260.13 760.22,266.34 760.50,271.00 761.12,275.64 762.20,281.76"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" disallow="pedestrian" speed="8.63" length="17.21" shape="760.15,260.13 759.58,265.47 757.85,269.24 754.98,271.43 750.95,272.04"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" disallow="pedestrian" speed="6.46" length="4.88" shape="751.21,265.64 753.72,265.38 755.51,264.38 755.67,264.13"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" disallow="pedestrian" speed="11.11" length="16.24" shape="751.21,265.64 767.38,265.94"/>
        <lane id=":J30_11_1" index="1" disallow="pedestrian" speed="11.11" length="16.24" shape="751.08,268.84 767.38,269.14"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" disallow="pedestrian" speed="9.90" length="3.41" shape="751.08,268.84 754.40,269.62"/>
    </edge>
    <edge id=":J30_16" function="internal">
        <lane id=":J30_16_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="755.67,264.13 756.59,262.63 756.95,260.13"/>
    </edge>
    <edge id=":J30_17" function="internal">
        <lane id=":J30_17_0" index="0" disallow="pedestrian" speed="9.90" length="15.11" shape="754.40,269.62 755.08,269.78 758.27,272.25 760.64,276.24 762.20,281.76"/>
    </edge>
    <edge id=":J30_c0" function="crossing" crossingEdges="J30_J31 J31_J30">
        <lane id=":J30_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="763.42,279.50 757.12,280.66" outlineShape="763.78,281.47 757.48,282.63 757.01,280.92 756.28,279.51 755.72,278.88 756.76,278.69 763.05,277.53 765.16,277.57 765.03,277.62 764.28,278.22 763.82,279.06 763.66,280.15"/>
    </edge>
    <edge id=":J30_c1" function="crossing" crossingEdges="J30_E0 E0_J30">
        <lane id=":J30_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="765.38,264.34 765.38,277.14" outlineShape="767.38,264.34 767.38,277.14 766.06,277.26 765.03,277.62 764.28,278.22 763.82,279.06 763.80,279.21 763.38,277.14 763.38,264.34 763.38,263.41 764.25,263.87 765.66,264.22"/>
    </edge>
    <edge id=":J30_c2" function="crossing" crossingEdges="J30_S3 S3_J30">
        <lane id=":J30_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="755.35,262.13 761.75,262.13" outlineShape="755.35,260.13 761.75,260.13 761.91,261.41 762.38,262.47 763.16,263.29 763.97,263.72 761.75,264.13 755.35,264.13 753.24,263.77 753.54,263.68 754.33,263.15 754.90,262.37 755.24,261.37"/>
    </edge>
    <edge id=":J30_c3" function="crossing" crossingEdges="J30_J20 J20_J30">
        <lane id=":J30_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="752.76,276.91 753.27,264.12" outlineShape="750.76,276.83 751.27,264.04 752.52,263.98 753.54,263.68 754.33,263.15 754.90,262.37 754.99,262.09 755.27,264.20 754.76,276.99 754.72,278.02 754.04,277.58 752.53,277.06"/>
    </edge>
    <edge id=":J30_w0" function="walkingarea">
        <lane id=":J30_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.30" width="4.00" shape="750.76,276.83 750.68,278.83 755.52,282.99 757.48,282.63 757.01,280.92 756.28,279.51 755.29,278.40 754.04,277.58 752.53,277.06"/>
    </edge>
    <edge id=":J30_w1" function="walkingarea">
        <lane id=":J30_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="763.78,281.47 765.74,281.11 767.38,279.14 767.38,277.14 766.06,277.26 765.03,277.62 764.28,278.22 763.82,279.06 763.66,280.15"/>
    </edge>
    <edge id=":J30_w2" function="walkingarea">
        <lane id=":J30_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="767.38,264.34 767.38,262.34 763.75,260.13 761.75,260.13 761.91,261.41 762.38,262.47 763.16,263.29 764.25,263.87 765.66,264.22"/>
    </edge>
    <edge id=":J30_w3" function="walkingarea">
        <lane id=":J30_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="755.35,260.13 753.35,260.13 751.35,262.05 751.27,264.04 752.52,263.98 753.54,263.68 754.33,263.15 754.90,262.37 755.24,261.37"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" disallow="pedestrian" speed="8.25" length="8.41" shape="784.03,423.59 783.39,420.79 781.77,418.57 779.41,417.08"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" disallow="pedestrian" speed="11.11" length="16.80" shape="784.03,423.59 783.76,418.61 783.43,415.21 782.89,411.84 781.98,406.94"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" disallow="pedestrian" speed="7.96" length="4.00" shape="784.03,423.59 784.42,419.60"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" disallow="pedestrian" speed="8.25" length="4.04" shape="779.41,417.08 779.17,416.93 775.57,415.87"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" disallow="pedestrian" speed="7.96" length="10.51" shape="784.42,419.60 786.00,416.76 788.77,415.05 792.73,414.48"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" disallow="pedestrian" speed="6.46" length="4.90" shape="792.73,417.68 790.22,418.04 788.47,419.12 788.32,419.39"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.30" shape="792.73,417.68 787.60,417.62 784.09,417.38 780.61,416.83 775.57,415.87"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" disallow="pedestrian" speed="9.26" length="4.02" shape="792.73,417.68 788.77,417.01"/>
    </edge>
    <edge id=":J31_14" function="internal">
        <lane id=":J31_14_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="788.32,419.39 787.47,420.92 787.22,423.44"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" disallow="pedestrian" speed="9.26" length="12.66" shape="788.77,417.01 785.66,414.99 783.39,411.64 781.98,406.94"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" disallow="pedestrian" speed="7.99" length="7.87" shape="785.13,406.36 786.16,409.91 787.78,412.45 788.73,413.11"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" disallow="pedestrian" speed="11.11" length="17.23" shape="785.13,406.36 786.06,411.39 786.61,414.85 786.95,418.34 787.22,423.44"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" disallow="pedestrian" speed="7.79" length="4.84" shape="785.13,406.36 785.33,411.20"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" disallow="pedestrian" speed="7.99" length="4.32" shape="788.73,413.11 789.96,413.97 792.73,414.48"/>
    </edge>
    <edge id=":J31_17" function="internal">
        <lane id=":J31_17_0" index="0" disallow="pedestrian" speed="7.79" length="12.32" shape="785.33,411.20 785.34,411.35 783.82,414.60 780.56,416.10 775.57,415.87"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" disallow="pedestrian" speed="6.21" length="6.19" shape="776.17,412.72 779.20,412.87 781.18,411.95 781.59,411.08"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" disallow="pedestrian" speed="13.89" length="16.70" shape="776.17,412.72 781.04,413.65 784.39,414.18 787.78,414.42 792.73,414.48"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" disallow="pedestrian" speed="9.49" length="5.27" shape="776.17,412.72 780.86,414.15 781.17,414.35"/>
    </edge>
    <edge id=":J31_18" function="internal">
        <lane id=":J31_18_0" index="0" disallow="pedestrian" speed="6.21" length="4.26" shape="781.59,411.08 782.11,409.98 781.98,406.94"/>
    </edge>
    <edge id=":J31_19" function="internal">
        <lane id=":J31_19_0" index="0" disallow="pedestrian" speed="9.49" length="11.49" shape="781.17,414.35 784.26,416.41 786.39,419.51 787.22,423.44"/>
    </edge>
    <edge id=":J31_c0" function="crossing" crossingEdges="J31_J32 J32_J31">
        <lane id=":J31_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="788.73,421.37 782.34,421.66" outlineShape="788.82,423.37 782.43,423.66 782.17,422.12 781.54,420.79 780.61,419.74 782.25,419.66 788.64,419.37 790.76,419.64 790.48,419.73 789.71,420.30 789.17,421.10 788.88,422.12"/>
    </edge>
    <edge id=":J31_c1" function="crossing" crossingEdges="J31_E1 E1_J31">
        <lane id=":J31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="790.73,412.88 790.73,419.28" outlineShape="792.73,412.88 792.73,419.28 791.49,419.39 790.48,419.73 789.71,420.30 789.17,421.10 789.09,421.38 788.73,419.28 788.73,412.88 788.73,411.02 788.84,411.18 789.94,412.12 791.24,412.69"/>
    </edge>
    <edge id=":J31_c2" function="crossing" crossingEdges="J31_J30 J30_J31">
        <lane id=":J31_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="780.77,409.20 787.06,408.04" outlineShape="780.41,407.23 786.70,406.07 787.22,408.15 787.93,409.85 787.43,410.00 781.13,411.16 779.05,411.12 779.87,410.63 780.37,409.81 780.55,408.68"/>
    </edge>
    <edge id=":J31_c3" function="crossing" crossingEdges="J31_J21 J21_J31">
        <lane id=":J31_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="777.24,417.81 778.43,411.52" outlineShape="775.27,417.44 776.47,411.15 777.92,411.30 779.05,411.12 779.87,410.63 780.37,409.81 780.39,411.89 779.20,418.18 779.11,418.69 777.40,417.98"/>
    </edge>
    <edge id=":J31_w0" function="walkingarea">
        <lane id=":J31_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.72" width="4.00" shape="775.27,417.44 774.90,419.40 780.43,423.75 782.43,423.66 782.17,422.12 781.54,420.79 780.53,419.65 779.15,418.71 777.40,417.98"/>
    </edge>
    <edge id=":J31_w1" function="walkingarea">
        <lane id=":J31_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="788.82,423.37 790.82,423.28 792.73,421.28 792.73,419.28 791.49,419.39 790.48,419.73 789.71,420.30 789.17,421.10 788.88,422.12"/>
    </edge>
    <edge id=":J31_w2" function="walkingarea">
        <lane id=":J31_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.48" width="4.00" shape="792.73,412.88 792.73,410.88 788.67,405.71 786.70,406.07 787.22,408.15 787.93,409.85 788.84,411.18 789.94,412.12 791.24,412.69"/>
    </edge>
    <edge id=":J31_w3" function="walkingarea">
        <lane id=":J31_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="780.41,407.23 778.44,407.59 776.84,409.18 776.47,411.15 777.92,411.30 779.05,411.12 779.87,410.63 780.37,409.81 780.55,408.68"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" disallow="pedestrian" speed="7.31" length="10.71" shape="798.27,550.64 795.80,551.10 793.92,552.46 792.63,554.74 791.94,557.92"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" disallow="pedestrian" speed="8.33" length="15.47" shape="798.27,550.64 793.68,550.68 790.54,550.85 787.42,551.24 782.88,551.93"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" disallow="pedestrian" speed="8.05" length="13.88" shape="798.27,550.64 794.53,550.11 791.80,548.52 790.09,545.86 789.39,542.15"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" disallow="pedestrian" speed="6.56" length="4.61" shape="792.58,542.00 793.03,544.38 794.13,546.08 794.27,546.16"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.96" shape="792.58,542.00 792.76,546.73 792.72,549.98 792.45,553.21 791.94,557.92"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" disallow="pedestrian" speed="8.66" length="3.80" shape="792.58,542.00 792.12,545.78"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" disallow="pedestrian" speed="6.56" length="4.28" shape="794.27,546.16 795.87,547.10 798.27,547.44"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" disallow="pedestrian" speed="8.66" length="11.66" shape="792.12,545.78 790.35,548.69 787.27,550.74 782.88,551.93"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" disallow="pedestrian" speed="7.30" length="10.69" shape="782.40,548.77 785.55,547.94 787.77,546.57 789.04,544.63 789.39,542.15"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" disallow="pedestrian" speed="8.33" length="15.95" shape="782.40,548.77 787.08,548.06 790.30,547.66 793.54,547.48 798.27,547.44"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" disallow="pedestrian" speed="7.82" length="16.18" shape="782.40,548.77 787.02,548.73 790.14,550.25 791.78,553.31 791.94,557.92"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" disallow="pedestrian" speed="6.27" length="5.69" shape="788.76,557.57 788.66,554.73 787.65,552.84 787.02,552.54"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.46" shape="788.76,557.57 789.26,553.01 789.52,549.87 789.55,546.73 789.39,542.15"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" disallow="pedestrian" speed="8.68" length="4.88" shape="788.76,557.57 789.77,553.14 789.94,552.86"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" disallow="pedestrian" speed="6.27" length="4.28" shape="787.02,552.54 785.72,551.91 782.88,551.93"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" disallow="pedestrian" speed="8.68" length="10.58" shape="789.94,552.86 791.69,549.97 794.52,548.07 798.27,547.44"/>
    </edge>
    <edge id=":J32_c0" function="crossing" crossingEdges="J32_E2 E2_J32">
        <lane id=":J32_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="796.27,545.84 796.27,552.24" outlineShape="798.27,545.84 798.27,552.24 797.00,552.40 795.92,552.89 795.03,553.70 794.34,554.84 794.27,555.04 794.27,542.58 794.34,543.13 794.71,544.10 795.29,544.86 796.08,545.41 797.07,545.73"/>
    </edge>
    <edge id=":J32_c1" function="crossing" crossingEdges="J32_J31 J31_J32">
        <lane id=":J32_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="787.88,544.22 794.27,543.93" outlineShape="787.79,542.22 794.18,541.93 794.28,541.93 794.34,543.13 794.71,544.10 795.29,544.86 796.08,545.41 797.07,545.73 797.62,545.78 785.10,546.35 785.37,546.24 786.47,545.51 787.25,544.59 787.68,543.49"/>
    </edge>
    <edge id=":J32_c2" function="crossing" crossingEdges="J32_J22 J22_J32">
        <lane id=":J32_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="785.10,553.21 784.14,546.89" outlineShape="783.12,553.51 782.16,547.19 783.93,546.80 785.37,546.24 786.00,545.82 786.12,546.59 787.07,552.92 786.95,554.99 786.40,554.14 785.59,553.64 784.49,553.43"/>
    </edge>
    <edge id=":J32_c3" function="crossing" crossingEdges="J32_J33 J33_J32">
        <lane id=":J32_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="793.74,556.11 787.38,555.41" outlineShape="793.53,558.09 787.17,557.40 787.19,556.02 786.94,554.93 786.40,554.14 785.59,553.64 787.60,553.42 793.96,554.12 794.73,554.20 794.34,554.84 793.84,556.31"/>
    </edge>
    <edge id=":J32_w0" function="walkingarea">
        <lane id=":J32_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.48" width="4.00" shape="793.53,558.09 795.52,558.31 798.27,554.24 798.27,552.24 797.00,552.40 795.92,552.89 795.03,553.70 794.34,554.84 793.84,556.31"/>
    </edge>
    <edge id=":J32_w1" function="walkingarea">
        <lane id=":J32_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.28" width="4.00" shape="798.27,545.84 798.27,543.84 796.18,541.84 794.18,541.93 794.34,543.13 794.71,544.10 795.29,544.86 796.08,545.41 797.07,545.73"/>
    </edge>
    <edge id=":J32_w2" function="walkingarea">
        <lane id=":J32_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.46" width="4.00" shape="787.79,542.22 785.79,542.31 781.86,545.21 782.16,547.19 783.93,546.80 785.37,546.24 786.47,545.51 787.25,544.59 787.68,543.49"/>
    </edge>
    <edge id=":J32_w3" function="walkingarea">
        <lane id=":J32_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="783.12,553.51 783.42,555.49 785.18,557.18 787.17,557.40 787.19,556.02 786.94,554.93 786.40,554.14 785.59,553.64 784.49,553.43"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" disallow="pedestrian" speed="6.56" length="9.05" shape="769.26,742.81 768.91,740.34 767.88,738.55 766.15,737.46 763.74,737.06"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.17" shape="769.26,742.81 769.28,738.31 769.38,735.23 769.64,732.16 770.12,727.68"/>
    </edge>
    <edge id=":J33_2" function="internal">
        <lane id=":J33_2_0" index="0" disallow="pedestrian" speed="8.13" length="14.68" shape="769.26,742.81 769.85,738.96 771.61,736.21 774.55,734.56 778.66,734.01"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" disallow="pedestrian" speed="6.66" length="9.52" shape="778.66,737.21 775.95,737.56 774.01,738.61 772.85,740.36 772.46,742.81"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" disallow="pedestrian" speed="11.11" length="14.92" shape="778.66,737.21 763.74,737.06"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" disallow="pedestrian" speed="7.91" length="14.98" shape="778.66,737.21 774.53,736.61 771.73,734.83 770.26,731.85 770.12,727.68"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" disallow="pedestrian" speed="6.39" length="9.40" shape="773.30,728.03 773.39,730.65 774.31,732.51 776.07,733.64 778.66,734.01"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" disallow="pedestrian" speed="11.11" length="14.82" shape="773.30,728.03 772.83,732.40 772.58,735.40 772.48,738.41 772.46,742.81"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" disallow="pedestrian" speed="8.41" length="14.72" shape="773.30,728.03 772.32,732.05 770.41,734.89 767.54,736.56 763.74,737.06"/>
    </edge>
    <edge id=":J33_9" function="internal">
        <lane id=":J33_9_0" index="0" disallow="pedestrian" speed="6.99" length="9.88" shape="763.81,733.86 766.31,733.52 768.20,732.37 769.47,730.43 770.12,727.68"/>
    </edge>
    <edge id=":J33_10" function="internal">
        <lane id=":J33_10_0" index="0" disallow="pedestrian" speed="11.11" length="14.85" shape="763.81,733.86 778.66,734.01"/>
    </edge>
    <edge id=":J33_11" function="internal">
        <lane id=":J33_11_0" index="0" disallow="pedestrian" speed="8.05" length="14.13" shape="763.81,733.86 767.59,734.49 770.30,736.19 771.92,738.96 772.46,742.81"/>
    </edge>
    <edge id=":J33_c0" function="crossing" crossingEdges="J33_N3 N3_J33">
        <lane id=":J33_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="774.06,740.81 767.66,740.81" outlineShape="774.06,742.81 767.66,742.81 767.55,741.56 767.22,740.54 766.67,739.74 765.90,739.16 765.58,739.04 767.66,738.81 774.06,738.81 776.18,739.23 775.21,739.81 774.57,740.59 774.19,741.59"/>
    </edge>
    <edge id=":J33_c1" function="crossing" crossingEdges="J33_E3 E3_J33">
        <lane id=":J33_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="776.66,732.41 776.66,738.81" outlineShape="778.66,732.41 778.66,738.81 777.26,738.92 776.10,739.25 775.21,739.81 774.66,740.48 774.66,738.81 774.66,732.41 775.06,730.32 775.10,730.54 775.60,731.36 776.36,731.94 777.38,732.29"/>
    </edge>
    <edge id=":J33_c2" function="crossing" crossingEdges="J33_J32 J32_J33">
        <lane id=":J33_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="768.31,729.50 774.67,730.19" outlineShape="768.53,727.51 774.89,728.20 774.87,729.49 775.10,730.54 775.60,731.36 776.36,731.94 776.57,732.02 774.45,732.18 768.09,731.48 766.79,731.34 767.09,731.11 767.77,730.19 768.25,728.98"/>
    </edge>
    <edge id=":J33_c3" function="crossing" crossingEdges="J33_J23 J23_J33">
        <lane id=":J33_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="765.70,738.70 765.84,732.30" outlineShape="763.70,738.76 763.84,732.26 765.13,732.15 766.21,731.77 767.09,731.11 767.77,730.19 767.89,729.88 767.62,742.40 767.55,741.56 767.22,740.54 766.67,739.74 765.90,739.16 764.91,738.80"/>
    </edge>
    <edge id=":J33_w0" function="walkingarea">
        <lane id=":J33_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="763.70,738.66 763.66,740.66 765.66,742.81 767.66,742.81 767.55,741.56 767.22,740.54 766.67,739.74 765.90,739.16 764.91,738.80"/>
    </edge>
    <edge id=":J33_w1" function="walkingarea">
        <lane id=":J33_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.58" width="4.00" shape="774.06,742.81 776.06,742.81 778.66,740.81 778.66,738.81 777.26,738.92 776.10,739.25 775.21,739.81 774.57,740.59 774.19,741.59"/>
    </edge>
    <edge id=":J33_w2" function="walkingarea">
        <lane id=":J33_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="778.66,732.41 778.66,730.41 776.88,728.42 774.89,728.20 774.87,729.49 775.10,730.54 775.60,731.36 776.36,731.94 777.38,732.29"/>
    </edge>
    <edge id=":J33_w3" function="walkingarea">
        <lane id=":J33_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.92" width="4.00" shape="768.53,727.51 766.54,727.29 763.89,730.26 763.84,732.26 765.13,732.15 766.21,731.77 767.09,731.11 767.77,730.19 768.25,728.98"/>
    </edge>
    <edge id=":N0_w0" function="walkingarea">
        <lane id=":N0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="235.20,824.42 233.20,824.42 243.60,824.42 241.60,824.42"/>
    </edge>
    <edge id=":N1_w0" function="walkingarea">
        <lane id=":N1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="419.89,838.47 417.89,838.47 434.69,838.47 432.69,838.47"/>
    </edge>
    <edge id=":N2_w0" function="walkingarea">
        <lane id=":N2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="598.57,851.95 596.57,851.95 606.97,851.95 604.97,851.95"/>
    </edge>
    <edge id=":N3_w0" function="walkingarea">
        <lane id=":N3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="767.66,855.61 765.66,855.61 776.06,855.61 774.06,855.61"/>
    </edge>
    <edge id=":S0_w0" function="walkingarea">
        <lane id=":S0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="278.04,119.47 280.04,119.47 269.64,119.47 271.64,119.47"/>
    </edge>
    <edge id=":S1_w0" function="walkingarea">
        <lane id=":S1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="421.85,120.55 423.85,120.55 407.05,120.55 409.05,120.55"/>
    </edge>
    <edge id=":S2_w0" function="walkingarea">
        <lane id=":S2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="621.84,145.15 623.84,145.15 613.44,145.15 615.44,145.15"/>
    </edge>
    <edge id=":S3_w0" function="walkingarea">
        <lane id=":S3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="761.75,150.74 763.75,150.74 753.35,150.74 755.35,150.74"/>
    </edge>
    <edge id=":W0_w0" function="walkingarea">
        <lane id=":W0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="154.84,233.07 154.84,231.07 154.84,247.87 154.84,245.87"/>
    </edge>
    <edge id=":W1_w0" function="walkingarea">
        <lane id=":W1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="112.41,386.34 112.41,384.34 112.41,394.74 112.41,392.74"/>
    </edge>
    <edge id=":W2_w0" function="walkingarea">
        <lane id=":W2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="118.02,550.57 118.02,548.57 118.02,558.97 118.02,556.97"/>
    </edge>
    <edge id=":W3_w0" function="walkingarea">
        <lane id=":W3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="118.40,701.22 118.40,699.22 118.40,709.62 118.40,707.62"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="2">
        <lane id="E0_J30_0" index="0" allow="pedestrian" speed="11.11" length="111.17" width="2.00" shape="878.55,278.14 767.38,278.14"/>
        <lane id="E0_J30_1" index="1" disallow="pedestrian" speed="11.11" length="111.17" shape="878.55,275.54 767.38,275.54"/>
        <lane id="E0_J30_2" index="2" disallow="pedestrian" speed="11.11" length="111.17" shape="878.55,272.34 767.38,272.34"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="1">
        <lane id="E1_J31_0" index="0" allow="pedestrian" speed="13.89" length="112.56" width="2.00" shape="905.29,420.28 792.73,420.28"/>
        <lane id="E1_J31_1" index="1" disallow="pedestrian" speed="13.89" length="112.56" shape="905.29,417.68 792.73,417.68"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="1">
        <lane id="E2_J32_0" index="0" allow="pedestrian" speed="8.33" length="113.03" width="2.00" shape="911.30,553.24 798.27,553.24"/>
        <lane id="E2_J32_1" index="1" disallow="pedestrian" speed="8.33" length="113.03" shape="911.30,550.64 798.27,550.64"/>
    </edge>
    <edge id="E3_J33" from="E3" to="J33" priority="2">
        <lane id="E3_J33_0" index="0" allow="pedestrian" speed="11.11" length="112.20" width="2.00" shape="890.86,739.81 778.66,739.81"/>
        <lane id="E3_J33_1" index="1" disallow="pedestrian" speed="11.11" length="112.20" shape="890.86,737.21 778.66,737.21"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="3">
        <lane id="J00_J01_0" index="0" allow="pedestrian" speed="8.33" length="134.77" width="2.00" shape="275.56,252.35 238.90,382.04"/>
        <lane id="J00_J01_1" index="1" disallow="pedestrian" speed="8.33" length="134.77" shape="273.06,251.64 236.39,381.33"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2">
        <lane id="J00_J10_0" index="0" allow="pedestrian" speed="11.11" length="123.01" width="2.00" shape="282.03,232.13 405.04,233.07"/>
        <lane id="J00_J10_1" index="1" disallow="pedestrian" speed="11.11" length="123.01" shape="282.01,234.72 405.02,235.67"/>
        <lane id="J00_J10_2" index="2" disallow="pedestrian" speed="11.11" length="123.01" shape="281.99,237.92 405.00,238.87"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="3">
        <lane id="J00_S0_0" index="0" allow="pedestrian" speed="8.33" length="109.60" width="2.00" shape="270.64,229.07 270.64,119.47"/>
        <lane id="J00_S0_1" index="1" disallow="pedestrian" speed="8.33" length="109.60" shape="273.24,229.07 273.24,119.47"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="2">
        <lane id="J00_W0_0" index="0" allow="pedestrian" speed="11.11" length="110.22" width="2.00" shape="265.06,246.87 154.84,246.87"/>
        <lane id="J00_W0_1" index="1" disallow="pedestrian" speed="11.11" length="110.22" shape="265.06,244.27 154.84,244.27"/>
        <lane id="J00_W0_2" index="2" disallow="pedestrian" speed="11.11" length="110.22" shape="265.06,241.07 154.84,241.07"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="3">
        <lane id="J01_J00_0" index="0" allow="pedestrian" speed="8.33" length="134.77" width="2.00" shape="230.81,379.75 267.48,250.07"/>
        <lane id="J01_J00_1" index="1" disallow="pedestrian" speed="8.33" length="134.77" shape="233.31,380.46 269.98,250.77"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="3">
        <lane id="J01_J02_0" index="0" allow="pedestrian" speed="8.33" length="149.65" width="2.00" shape="236.86,396.69 241.97,546.25"/>
        <lane id="J01_J02_1" index="1" disallow="pedestrian" speed="8.33" length="149.65" shape="234.26,396.78 239.37,546.34"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="1">
        <lane id="J01_J11_0" index="0" allow="pedestrian" speed="13.89" length="174.85" width="2.00" shape="241.33,385.20 416.16,382.53"/>
        <lane id="J01_J11_1" index="1" disallow="pedestrian" speed="13.89" length="174.85" shape="241.37,387.80 416.20,385.13"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="1">
        <lane id="J01_W1_0" index="0" allow="pedestrian" speed="13.89" length="112.97" width="2.00" shape="225.38,393.74 112.41,393.74"/>
        <lane id="J01_W1_1" index="1" disallow="pedestrian" speed="13.89" length="112.97" shape="225.38,391.14 112.41,391.14"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="3">
        <lane id="J02_J01_0" index="0" allow="pedestrian" speed="8.33" length="149.65" width="2.00" shape="233.57,546.54 228.46,396.98"/>
        <lane id="J02_J01_1" index="1" disallow="pedestrian" speed="8.33" length="149.65" shape="236.17,546.45 231.06,396.89"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="3">
        <lane id="J02_J03_0" index="0" allow="pedestrian" speed="8.33" length="136.25" width="2.00" shape="242.24,560.95 242.58,697.20"/>
        <lane id="J02_J03_1" index="1" disallow="pedestrian" speed="8.33" length="136.25" shape="239.64,560.95 239.98,697.20"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="1">
        <lane id="J02_J12_0" index="0" allow="pedestrian" speed="8.33" length="147.66" width="2.00" shape="245.08,549.30 392.63,543.71"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="8.33" length="147.66" shape="245.17,551.90 392.73,546.31"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="1">
        <lane id="J02_W2_0" index="0" allow="pedestrian" speed="8.33" length="112.62" width="2.00" shape="230.64,557.97 118.02,557.97"/>
        <lane id="J02_W2_1" index="1" disallow="pedestrian" speed="8.33" length="112.62" shape="230.64,555.37 118.02,555.37"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="3">
        <lane id="J03_J02_0" index="0" allow="pedestrian" speed="8.33" length="136.25" width="2.00" shape="234.18,697.22 233.84,560.97"/>
        <lane id="J03_J02_1" index="1" disallow="pedestrian" speed="8.33" length="136.25" shape="236.78,697.21 236.44,560.96"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="2">
        <lane id="J03_J13_0" index="0" allow="pedestrian" speed="11.11" length="169.10" width="2.00" shape="246.30,700.80 414.93,713.41"/>
        <lane id="J03_J13_1" index="1" disallow="pedestrian" speed="11.11" length="169.10" shape="246.10,703.39 414.73,716.00"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="3">
        <lane id="J03_N0_0" index="0" allow="pedestrian" speed="8.33" length="112.40" width="2.00" shape="242.60,712.02 242.60,824.42"/>
        <lane id="J03_N0_1" index="1" disallow="pedestrian" speed="8.33" length="112.40" shape="240.00,712.02 240.00,824.42"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="2">
        <lane id="J03_W3_0" index="0" allow="pedestrian" speed="11.11" length="112.79" width="2.00" shape="231.19,708.62 118.40,708.62"/>
        <lane id="J03_W3_1" index="1" disallow="pedestrian" speed="11.11" length="112.79" shape="231.19,706.02 118.40,706.02"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="2">
        <lane id="J10_J00_0" index="0" allow="pedestrian" speed="11.11" length="123.01" width="2.00" shape="404.93,247.87 281.92,246.92"/>
        <lane id="J10_J00_1" index="1" disallow="pedestrian" speed="11.11" length="123.01" shape="404.95,245.27 281.94,244.32"/>
        <lane id="J10_J00_2" index="2" disallow="pedestrian" speed="11.11" length="123.01" shape="404.97,242.07 281.96,241.12"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2">
        <lane id="J10_J11_0" index="0" allow="pedestrian" speed="13.89" length="126.42" width="2.00" shape="423.85,252.20 434.36,378.19"/>
        <lane id="J10_J11_1" index="1" disallow="pedestrian" speed="13.89" length="126.42" shape="421.26,252.42 431.77,378.40"/>
        <lane id="J10_J11_2" index="2" disallow="pedestrian" speed="13.89" length="126.42" shape="418.07,252.69 428.58,378.67"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2">
        <lane id="J10_J20_0" index="0" allow="pedestrian" speed="11.11" length="184.11" width="2.00" shape="428.56,234.68 611.33,256.81"/>
        <lane id="J10_J20_1" index="1" disallow="pedestrian" speed="11.11" length="184.11" shape="428.25,237.26 611.02,259.39"/>
        <lane id="J10_J20_2" index="2" disallow="pedestrian" speed="11.11" length="184.11" shape="427.87,240.44 610.64,262.57"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="2">
        <lane id="J10_S1_0" index="0" allow="pedestrian" speed="13.89" length="109.54" width="2.00" shape="408.05,230.09 408.05,120.55"/>
        <lane id="J10_S1_1" index="1" disallow="pedestrian" speed="13.89" length="109.54" shape="410.65,230.09 410.65,120.55"/>
        <lane id="J10_S1_2" index="2" disallow="pedestrian" speed="13.89" length="109.54" shape="413.85,230.09 413.85,120.55"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="1">
        <lane id="J11_J01_0" index="0" allow="pedestrian" speed="13.89" length="174.85" width="2.00" shape="416.29,390.93 241.46,393.60"/>
        <lane id="J11_J01_1" index="1" disallow="pedestrian" speed="13.89" length="174.85" shape="416.25,388.33 241.42,391.00"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="2">
        <lane id="J11_J10_0" index="0" allow="pedestrian" speed="13.89" length="126.42" width="2.00" shape="419.61,379.42 409.10,253.44"/>
        <lane id="J11_J10_1" index="1" disallow="pedestrian" speed="13.89" length="126.42" shape="422.20,379.20 411.69,253.22"/>
        <lane id="J11_J10_2" index="2" disallow="pedestrian" speed="13.89" length="126.42" shape="425.39,378.94 414.88,252.95"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2">
        <lane id="J11_J12_0" index="0" allow="pedestrian" speed="13.89" length="146.76" width="2.00" shape="433.61,396.30 411.16,541.33"/>
        <lane id="J11_J12_1" index="1" disallow="pedestrian" speed="13.89" length="146.76" shape="431.04,395.90 408.59,540.93"/>
        <lane id="J11_J12_2" index="2" disallow="pedestrian" speed="13.89" length="146.76" shape="427.88,395.41 405.43,540.44"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="1">
        <lane id="J11_J21_0" index="0" allow="pedestrian" speed="13.89" length="158.06" width="2.00" shape="437.63,382.07 595.62,377.45"/>
        <lane id="J11_J21_1" index="1" disallow="pedestrian" speed="13.89" length="158.06" shape="437.71,384.67 595.70,380.05"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="1">
        <lane id="J12_J02_0" index="0" allow="pedestrian" speed="8.33" length="147.66" width="2.00" shape="392.95,552.10 245.39,557.69"/>
        <lane id="J12_J02_1" index="1" disallow="pedestrian" speed="8.33" length="147.66" shape="392.85,549.50 245.29,555.10"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="2">
        <lane id="J12_J11_0" index="0" allow="pedestrian" speed="13.89" length="146.76" width="2.00" shape="396.53,539.06 418.99,394.03"/>
        <lane id="J12_J11_1" index="1" disallow="pedestrian" speed="13.89" length="146.76" shape="399.10,539.46 421.55,394.43"/>
        <lane id="J12_J11_2" index="2" disallow="pedestrian" speed="13.89" length="146.76" shape="402.26,539.95 424.72,394.92"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="2">
        <lane id="J12_J13_0" index="0" allow="pedestrian" speed="13.89" length="153.77" width="2.00" shape="411.36,556.09 432.37,708.42"/>
        <lane id="J12_J13_1" index="1" disallow="pedestrian" speed="13.89" length="153.77" shape="408.79,556.45 429.80,708.78"/>
        <lane id="J12_J13_2" index="2" disallow="pedestrian" speed="13.89" length="153.77" shape="405.62,556.88 426.63,709.21"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="1">
        <lane id="J12_J22_0" index="0" allow="pedestrian" speed="8.33" length="196.89" width="2.00" shape="415.26,544.91 610.55,569.95"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="8.33" length="196.89" shape="414.93,547.48 610.22,572.53"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="2">
        <lane id="J13_J03_0" index="0" allow="pedestrian" speed="11.11" length="169.10" width="2.00" shape="414.30,721.79 245.67,709.18"/>
        <lane id="J13_J03_1" index="1" disallow="pedestrian" speed="11.11" length="169.10" shape="414.49,719.19 245.86,706.58"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="2">
        <lane id="J13_J12_0" index="0" allow="pedestrian" speed="13.89" length="153.77" width="2.00" shape="417.71,710.44 396.70,558.11"/>
        <lane id="J13_J12_1" index="1" disallow="pedestrian" speed="13.89" length="153.77" shape="420.29,710.09 399.28,557.76"/>
        <lane id="J13_J12_2" index="2" disallow="pedestrian" speed="13.89" length="153.77" shape="423.46,709.65 402.45,557.32"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="2">
        <lane id="J13_J23_0" index="0" allow="pedestrian" speed="11.11" length="158.12" width="2.00" shape="437.40,715.11 595.06,727.22"/>
        <lane id="J13_J23_1" index="1" disallow="pedestrian" speed="11.11" length="158.12" shape="437.20,717.70 594.86,729.81"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="2">
        <lane id="J13_N1_0" index="0" allow="pedestrian" speed="13.89" length="112.14" width="2.00" shape="433.69,726.33 433.69,838.47"/>
        <lane id="J13_N1_1" index="1" disallow="pedestrian" speed="13.89" length="112.14" shape="431.09,726.33 431.09,838.47"/>
        <lane id="J13_N1_2" index="2" disallow="pedestrian" speed="13.89" length="112.14" shape="427.89,726.33 427.89,838.47"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="2">
        <lane id="J20_J10_0" index="0" allow="pedestrian" speed="11.11" length="184.11" width="2.00" shape="609.56,271.50 426.78,249.38"/>
        <lane id="J20_J10_1" index="1" disallow="pedestrian" speed="11.11" length="184.11" shape="609.87,268.92 427.10,246.80"/>
        <lane id="J20_J10_2" index="2" disallow="pedestrian" speed="11.11" length="184.11" shape="610.25,265.75 427.48,243.62"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" allow="pedestrian" speed="11.11" length="99.97" width="2.00" shape="621.38,276.11 607.78,375.14"/>
        <lane id="J20_J21_1" index="1" disallow="pedestrian" speed="11.11" length="99.97" shape="618.80,275.75 605.21,374.79"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="2">
        <lane id="J20_J30_0" index="0" allow="pedestrian" speed="11.11" length="125.61" width="2.00" shape="625.80,258.03 751.31,263.04"/>
        <lane id="J20_J30_1" index="1" disallow="pedestrian" speed="11.11" length="125.61" shape="625.69,260.63 751.21,265.64"/>
        <lane id="J20_J30_2" index="2" disallow="pedestrian" speed="11.11" length="125.61" shape="625.57,263.83 751.08,268.84"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" allow="pedestrian" speed="11.11" length="108.91" width="2.00" shape="614.44,254.06 614.44,145.15"/>
        <lane id="J20_S2_1" index="1" disallow="pedestrian" speed="11.11" length="108.91" shape="617.04,254.06 617.04,145.15"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="1">
        <lane id="J21_J11_0" index="0" allow="pedestrian" speed="13.89" length="158.06" width="2.00" shape="595.87,385.85 437.88,390.46"/>
        <lane id="J21_J11_1" index="1" disallow="pedestrian" speed="13.89" length="158.06" shape="595.79,383.25 437.80,387.86"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" allow="pedestrian" speed="11.11" length="99.97" width="2.00" shape="599.46,374.00 613.05,274.97"/>
        <lane id="J21_J20_1" index="1" disallow="pedestrian" speed="11.11" length="99.97" shape="602.04,374.36 615.63,275.32"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" allow="pedestrian" speed="11.11" length="177.14" width="2.00" shape="607.58,389.90 621.87,566.46"/>
        <lane id="J21_J22_1" index="1" disallow="pedestrian" speed="11.11" length="177.14" shape="604.99,390.11 619.28,566.67"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="1">
        <lane id="J21_J31_0" index="0" allow="pedestrian" speed="13.89" length="167.45" width="2.00" shape="612.13,378.97 776.65,410.17"/>
        <lane id="J21_J31_1" index="1" disallow="pedestrian" speed="13.89" length="167.45" shape="611.65,381.52 776.17,412.72"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="1">
        <lane id="J22_J12_0" index="0" allow="pedestrian" speed="8.33" length="196.89" width="2.00" shape="609.48,578.29 414.19,553.24"/>
        <lane id="J22_J12_1" index="1" disallow="pedestrian" speed="8.33" length="196.89" shape="609.81,575.71 414.52,550.66"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" allow="pedestrian" speed="11.11" length="177.14" width="2.00" shape="613.49,567.14 599.21,390.58"/>
        <lane id="J22_J21_1" index="1" disallow="pedestrian" speed="11.11" length="177.14" shape="616.09,566.93 601.80,390.37"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" allow="pedestrian" speed="11.11" length="142.89" width="2.00" shape="621.79,582.68 606.75,724.78"/>
        <lane id="J22_J23_1" index="1" disallow="pedestrian" speed="11.11" length="142.89" shape="619.21,582.41 604.17,724.51"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="1">
        <lane id="J22_J32_0" index="0" allow="pedestrian" speed="8.33" length="158.57" width="2.00" shape="625.22,569.90 782.01,546.20"/>
        <lane id="J22_J32_1" index="1" disallow="pedestrian" speed="8.33" length="158.57" shape="625.61,572.48 782.40,548.77"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="2">
        <lane id="J23_J13_0" index="0" allow="pedestrian" speed="11.11" length="158.12" width="2.00" shape="594.42,735.60 436.76,723.49"/>
        <lane id="J23_J13_1" index="1" disallow="pedestrian" speed="11.11" length="158.12" shape="594.62,733.01 436.96,720.89"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="2">
        <lane id="J23_J22_0" index="0" allow="pedestrian" speed="11.11" length="142.89" width="2.00" shape="598.40,723.90 613.44,581.79"/>
        <lane id="J23_J22_1" index="1" disallow="pedestrian" speed="11.11" length="142.89" shape="600.98,724.17 616.02,582.07"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="2">
        <lane id="J23_J33_0" index="0" allow="pedestrian" speed="11.11" length="154.39" width="2.00" shape="609.51,727.92 763.86,731.26"/>
        <lane id="J23_J33_1" index="1" disallow="pedestrian" speed="11.11" length="154.39" shape="609.46,730.52 763.81,733.86"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" allow="pedestrian" speed="11.11" length="112.69" width="2.00" shape="605.97,739.26 605.97,851.95"/>
        <lane id="J23_N2_1" index="1" disallow="pedestrian" speed="11.11" length="112.69" shape="603.37,739.26 603.37,851.95"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="2">
        <lane id="J30_E0_0" index="0" allow="pedestrian" speed="11.11" length="111.17" width="2.00" shape="767.38,263.34 878.55,263.34"/>
        <lane id="J30_E0_1" index="1" disallow="pedestrian" speed="11.11" length="111.17" shape="767.38,265.94 878.55,265.94"/>
        <lane id="J30_E0_2" index="2" disallow="pedestrian" speed="11.11" length="111.17" shape="767.38,269.14 878.55,269.14"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="2">
        <lane id="J30_J20_0" index="0" allow="pedestrian" speed="11.11" length="125.61" width="2.00" shape="750.72,277.83 625.21,272.82"/>
        <lane id="J30_J20_1" index="1" disallow="pedestrian" speed="11.11" length="125.61" shape="750.82,275.24 625.31,270.22"/>
        <lane id="J30_J20_2" index="2" disallow="pedestrian" speed="11.11" length="125.61" shape="750.95,272.04 625.44,267.02"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="2">
        <lane id="J30_J31_0" index="0" allow="pedestrian" speed="11.11" length="126.69" width="2.00" shape="764.76,281.29 787.69,405.89"/>
        <lane id="J30_J31_1" index="1" disallow="pedestrian" speed="11.11" length="126.69" shape="762.20,281.76 785.13,406.36"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="2">
        <lane id="J30_S3_0" index="0" allow="pedestrian" speed="11.11" length="109.39" width="2.00" shape="754.35,260.13 754.35,150.74"/>
        <lane id="J30_S3_1" index="1" disallow="pedestrian" speed="11.11" length="109.39" shape="756.95,260.13 756.95,150.74"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="1">
        <lane id="J31_E1_0" index="0" allow="pedestrian" speed="13.89" length="112.56" width="2.00" shape="792.73,411.88 905.29,411.88"/>
        <lane id="J31_E1_1" index="1" disallow="pedestrian" speed="13.89" length="112.56" shape="792.73,414.48 905.29,414.48"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="1">
        <lane id="J31_J21_0" index="0" allow="pedestrian" speed="13.89" length="167.45" width="2.00" shape="775.09,418.42 610.56,387.22"/>
        <lane id="J31_J21_1" index="1" disallow="pedestrian" speed="13.89" length="167.45" shape="775.57,415.87 611.05,384.67"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="2">
        <lane id="J31_J30_0" index="0" allow="pedestrian" speed="11.11" length="126.69" width="2.00" shape="779.42,407.41 756.50,282.81"/>
        <lane id="J31_J30_1" index="1" disallow="pedestrian" speed="11.11" length="126.69" shape="781.98,406.94 759.06,282.34"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="2">
        <lane id="J31_J32_0" index="0" allow="pedestrian" speed="11.11" length="118.69" width="2.00" shape="789.82,423.32 795.18,541.89"/>
        <lane id="J31_J32_1" index="1" disallow="pedestrian" speed="11.11" length="118.69" shape="787.22,423.44 792.58,542.00"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="1">
        <lane id="J32_E2_0" index="0" allow="pedestrian" speed="8.33" length="113.03" width="2.00" shape="798.27,544.84 911.30,544.84"/>
        <lane id="J32_E2_1" index="1" disallow="pedestrian" speed="8.33" length="113.03" shape="798.27,547.44 911.30,547.44"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="1">
        <lane id="J32_J22_0" index="0" allow="pedestrian" speed="8.33" length="158.57" width="2.00" shape="783.27,554.50 626.48,578.21"/>
        <lane id="J32_J22_1" index="1" disallow="pedestrian" speed="8.33" length="158.57" shape="782.88,551.93 626.09,575.64"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="2">
        <lane id="J32_J31_0" index="0" allow="pedestrian" speed="11.11" length="118.69" width="2.00" shape="786.79,542.27 781.43,423.70"/>
        <lane id="J32_J31_1" index="1" disallow="pedestrian" speed="11.11" length="118.69" shape="789.39,542.15 784.03,423.59"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="2">
        <lane id="J32_J33_0" index="0" allow="pedestrian" speed="11.11" length="171.13" width="2.00" shape="794.52,558.20 775.88,728.31"/>
        <lane id="J32_J33_1" index="1" disallow="pedestrian" speed="11.11" length="171.13" shape="791.94,557.92 773.30,728.03"/>
    </edge>
    <edge id="J33_E3" from="J33" to="E3" priority="2">
        <lane id="J33_E3_0" index="0" allow="pedestrian" speed="11.11" length="112.20" width="2.00" shape="778.66,731.41 890.86,731.41"/>
        <lane id="J33_E3_1" index="1" disallow="pedestrian" speed="11.11" length="112.20" shape="778.66,734.01 890.86,734.01"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="2">
        <lane id="J33_J23_0" index="0" allow="pedestrian" speed="11.11" length="154.39" width="2.00" shape="763.68,739.66 609.33,736.31"/>
        <lane id="J33_J23_1" index="1" disallow="pedestrian" speed="11.11" length="154.39" shape="763.74,737.06 609.39,733.72"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="2">
        <lane id="J33_J32_0" index="0" allow="pedestrian" speed="11.11" length="171.13" width="2.00" shape="767.53,727.40 786.17,557.29"/>
        <lane id="J33_J32_1" index="1" disallow="pedestrian" speed="11.11" length="171.13" shape="770.12,727.68 788.76,557.57"/>
    </edge>
    <edge id="J33_N3" from="J33" to="N3" priority="2">
        <lane id="J33_N3_0" index="0" allow="pedestrian" speed="11.11" length="112.80" width="2.00" shape="775.06,742.81 775.06,855.61"/>
        <lane id="J33_N3_1" index="1" disallow="pedestrian" speed="11.11" length="112.80" shape="772.46,742.81 772.46,855.61"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="3">
        <lane id="N0_J03_0" index="0" allow="pedestrian" speed="8.33" length="112.40" width="2.00" shape="234.20,824.42 234.20,712.02"/>
        <lane id="N0_J03_1" index="1" disallow="pedestrian" speed="8.33" length="112.40" shape="236.80,824.42 236.80,712.02"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="2">
        <lane id="N1_J13_0" index="0" allow="pedestrian" speed="13.89" length="112.14" width="2.00" shape="418.89,838.47 418.89,726.33"/>
        <lane id="N1_J13_1" index="1" disallow="pedestrian" speed="13.89" length="112.14" shape="421.49,838.47 421.49,726.33"/>
        <lane id="N1_J13_2" index="2" disallow="pedestrian" speed="13.89" length="112.14" shape="424.69,838.47 424.69,726.33"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="2">
        <lane id="N2_J23_0" index="0" allow="pedestrian" speed="11.11" length="112.69" width="2.00" shape="597.57,851.95 597.57,739.26"/>
        <lane id="N2_J23_1" index="1" disallow="pedestrian" speed="11.11" length="112.69" shape="600.17,851.95 600.17,739.26"/>
    </edge>
    <edge id="N3_J33" from="N3" to="J33" priority="2">
        <lane id="N3_J33_0" index="0" allow="pedestrian" speed="11.11" length="112.80" width="2.00" shape="766.66,855.61 766.66,742.81"/>
        <lane id="N3_J33_1" index="1" disallow="pedestrian" speed="11.11" length="112.80" shape="769.26,855.61 769.26,742.81"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="3">
        <lane id="S0_J00_0" index="0" allow="pedestrian" speed="8.33" length="109.60" width="2.00" shape="279.04,119.47 279.04,229.07"/>
        <lane id="S0_J00_1" index="1" disallow="pedestrian" speed="8.33" length="109.60" shape="276.44,119.47 276.44,229.07"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="2">
        <lane id="S1_J10_0" index="0" allow="pedestrian" speed="13.89" length="109.54" width="2.00" shape="422.85,120.55 422.85,230.09"/>
        <lane id="S1_J10_1" index="1" disallow="pedestrian" speed="13.89" length="109.54" shape="420.25,120.55 420.25,230.09"/>
        <lane id="S1_J10_2" index="2" disallow="pedestrian" speed="13.89" length="109.54" shape="417.05,120.55 417.05,230.09"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" allow="pedestrian" speed="11.11" length="108.91" width="2.00" shape="622.84,145.15 622.84,254.06"/>
        <lane id="S2_J20_1" index="1" disallow="pedestrian" speed="11.11" length="108.91" shape="620.24,145.15 620.24,254.06"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="2">
        <lane id="S3_J30_0" index="0" allow="pedestrian" speed="11.11" length="109.39" width="2.00" shape="762.75,150.74 762.75,260.13"/>
        <lane id="S3_J30_1" index="1" disallow="pedestrian" speed="11.11" length="109.39" shape="760.15,150.74 760.15,260.13"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="2">
        <lane id="W0_J00_0" index="0" allow="pedestrian" speed="11.11" length="110.22" width="2.00" shape="154.84,232.07 265.06,232.07"/>
        <lane id="W0_J00_1" index="1" disallow="pedestrian" speed="11.11" length="110.22" shape="154.84,234.67 265.06,234.67"/>
        <lane id="W0_J00_2" index="2" disallow="pedestrian" speed="11.11" length="110.22" shape="154.84,237.87 265.06,237.87"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="1">
        <lane id="W1_J01_0" index="0" allow="pedestrian" speed="13.89" length="112.97" width="2.00" shape="112.41,385.34 225.38,385.34"/>
        <lane id="W1_J01_1" index="1" disallow="pedestrian" speed="13.89" length="112.97" shape="112.41,387.94 225.38,387.94"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="1">
        <lane id="W2_J02_0" index="0" allow="pedestrian" speed="8.33" length="112.62" width="2.00" shape="118.02,549.57 230.64,549.57"/>
        <lane id="W2_J02_1" index="1" disallow="pedestrian" speed="8.33" length="112.62" shape="118.02,552.17 230.64,552.17"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="2">
        <lane id="W3_J03_0" index="0" allow="pedestrian" speed="11.11" length="112.79" width="2.00" shape="118.40,700.22 231.19,700.22"/>
        <lane id="W3_J03_1" index="1" disallow="pedestrian" speed="11.11" length="112.79" shape="118.40,702.82 231.19,702.82"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J03" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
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
    <tlLogic id="J31" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="878.55" y="270.74" incLanes="J30_E0_0 J30_E0_1 J30_E0_2" intLanes="" shape="878.55,270.74 878.55,262.34 878.55,270.74"/>
    <junction id="E1" type="dead_end" x="905.29" y="416.08" incLanes="J31_E1_0 J31_E1_1" intLanes="" shape="905.29,416.08 905.29,410.88 905.29,416.08"/>
    <junction id="E2" type="dead_end" x="911.30" y="549.04" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="911.30,549.04 911.30,543.84 911.30,549.04"/>
    <junction id="E3" type="dead_end" x="890.86" y="735.61" incLanes="J33_E3_0 J33_E3_1" intLanes="" shape="890.86,735.61 890.86,730.41 890.86,735.61"/>
    <junction id="J00" type="traffic_light" x="274.84" y="239.47" incLanes="J10_J00_0 J10_J00_1 J10_J00_2 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1 W0_J00_2 J01_J00_0 J01_J00_1 :J00_w1_0 :J00_w2_0 :J00_w3_0 :J00_w0_0" intLanes=":J00_14_0 :J00_1_0 :J00_1_1 :J00_15_0 :J00_16_0 :J00_5_0 :J00_17_0 :J00_18_0 :J00_8_0 :J00_8_1 :J00_19_0 :J00_20_0 :J00_12_0 :J00_21_0 :J00_c0_0 :J00_c1_0 :J00_c2_0 :J00_c3_0" shape="281.91,247.92 282.04,231.13 280.93,230.89 280.54,230.60 280.26,230.20 280.10,229.69 280.04,229.07 269.64,229.07 269.13,230.18 268.50,230.57 267.60,230.85 266.46,231.01 265.06,231.07 265.06,247.87 266.11,248.08 266.43,248.35 266.60,248.73 266.63,249.21 266.52,249.79 276.52,252.62 277.72,250.00 278.54,249.08 279.51,248.43 280.64,248.05">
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
    <junction id="J01" type="allway_stop" x="232.41" y="389.54" incLanes="J02_J01_0 J02_J01_1 J11_J01_0 J11_J01_1 J00_J01_0 J00_J01_1 W1_J01_0 W1_J01_1 :J01_w1_0 :J01_w2_0 :J01_w3_0 :J01_w0_0" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_11_0 :J01_c0_0 :J01_c1_0 :J01_c2_0 :J01_c3_0" shape="227.46,397.01 237.86,396.66 238.23,395.54 238.73,395.14 239.43,394.86 240.35,394.67 241.47,394.60 241.31,384.20 240.26,384.01 239.95,383.75 239.78,383.38 239.75,382.90 239.86,382.31 229.85,379.48 228.74,382.18 228.05,383.12 227.25,383.80 226.37,384.20 225.38,384.34 225.38,394.74 226.50,394.99 226.90,395.31 227.20,395.75 227.38,396.32">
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
    <junction id="J02" type="traffic_light" x="238.02" y="553.77" incLanes="J03_J02_0 J03_J02_1 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 W2_J02_0 W2_J02_1 :J02_w1_0 :J02_w2_0 :J02_w3_0 :J02_w0_0" intLanes=":J02_12_0 :J02_1_0 :J02_13_0 :J02_14_0 :J02_4_0 :J02_15_0 :J02_16_0 :J02_7_0 :J02_17_0 :J02_18_0 :J02_10_0 :J02_19_0 :J02_c0_0 :J02_c1_0 :J02_c2_0 :J02_c3_0" shape="232.84,560.97 243.24,560.94 243.48,559.73 243.78,559.30 244.21,558.98 244.76,558.78 245.43,558.69 245.04,548.30 243.92,548.10 243.52,547.82 243.23,547.41 243.04,546.87 242.96,546.22 232.57,546.57 232.39,547.68 232.12,548.07 231.74,548.35 231.25,548.51 230.64,548.57 230.64,558.97 231.86,559.19 232.29,559.47 232.59,559.86 232.78,560.36">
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
    <junction id="J03" type="traffic_light" x="238.40" y="704.42" incLanes="N0_J03_0 N0_J03_1 J13_J03_0 J13_J03_1 J02_J03_0 J02_J03_1 W3_J03_0 W3_J03_1 :J03_w1_0 :J03_w2_0 :J03_w3_0 :J03_w0_0" intLanes=":J03_12_0 :J03_1_0 :J03_13_0 :J03_14_0 :J03_4_0 :J03_15_0 :J03_16_0 :J03_7_0 :J03_17_0 :J03_18_0 :J03_10_0 :J03_19_0 :J03_c0_0 :J03_c1_0 :J03_c2_0 :J03_c3_0" shape="233.20,712.02 243.60,712.02 243.82,710.93 244.10,710.56 244.49,710.31 244.99,710.18 245.59,710.17 246.37,699.80 244.82,699.42 244.28,699.05 243.89,698.55 243.66,697.93 243.58,697.19 233.18,697.22 232.96,698.33 232.69,698.72 232.30,699.00 231.80,699.16 231.19,699.22 231.19,709.62 232.31,709.89 232.70,710.22 232.98,710.69 233.14,711.29">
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
    <junction id="J10" type="traffic_light" x="415.45" y="240.55" incLanes="J11_J10_0 J11_J10_1 J11_J10_2 J20_J10_0 J20_J10_1 J20_J10_2 S1_J10_0 S1_J10_1 S1_J10_2 J00_J10_0 J00_J10_1 J00_J10_2 :J10_w1_0 :J10_w2_0 :J10_w3_0 :J10_w0_0" intLanes=":J10_16_0 :J10_1_0 :J10_1_1 :J10_17_0 :J10_18_0 :J10_5_0 :J10_5_1 :J10_19_0 :J10_20_0 :J10_9_0 :J10_9_1 :J10_21_0 :J10_22_0 :J10_13_0 :J10_13_1 :J10_23_0 :J10_c0_0 :J10_c1_0 :J10_c2_0 :J10_c3_0" shape="408.10,253.52 424.84,252.12 424.97,251.04 425.22,250.69 425.58,250.46 426.06,250.35 426.66,250.37 428.68,233.69 426.00,233.03 425.06,232.50 424.39,231.83 423.98,231.02 423.85,230.09 407.05,230.09 406.83,231.19 406.55,231.58 406.16,231.86 405.66,232.02 405.05,232.07 404.92,248.87 406.52,249.40 407.11,250.04 407.58,250.95 407.91,252.10">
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
    <junction id="J11" type="allway_stop" x="427.63" y="386.56" incLanes="J21_J11_0 J21_J11_1 J10_J11_0 J10_J11_1 J10_J11_2 J01_J11_0 J01_J11_1 J12_J11_0 J12_J11_1 J12_J11_2 :J11_w1_0 :J11_w2_0 :J11_w3_0 :J11_w0_0" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_4_1 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0 :J11_11_1 :J11_13_0 :J11_c0_0 :J11_c1_0 :J11_c2_0 :J11_c3_0" shape="437.91,391.46 437.60,381.07 436.47,380.76 436.04,380.36 435.72,379.78 435.49,379.03 435.35,378.10 418.61,379.50 418.41,380.61 418.08,381.01 417.59,381.29 416.94,381.47 416.14,381.53 416.30,391.93 417.38,392.14 417.73,392.40 417.94,392.78 418.03,393.28 418.00,393.88 434.60,396.45 435.30,393.71 435.81,392.75 436.41,392.05 437.11,391.62">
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
    <junction id="J12" type="traffic_light" x="402.71" y="547.53" incLanes="J13_J12_0 J13_J12_1 J13_J12_2 J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J11_J12_2 J02_J12_0 J02_J12_1 :J12_w1_0 :J12_w2_0 :J12_w3_0 :J12_w0_0" intLanes=":J12_14_0 :J12_1_0 :J12_1_1 :J12_15_0 :J12_16_0 :J12_5_0 :J12_17_0 :J12_18_0 :J12_8_0 :J12_8_1 :J12_19_0 :J12_20_0 :J12_12_0 :J12_21_0 :J12_c0_0 :J12_c1_0 :J12_c2_0 :J12_c3_0" shape="395.71,558.25 412.35,555.96 412.42,554.88 412.64,554.53 412.99,554.31 413.46,554.21 414.06,554.23 415.39,543.91 413.45,543.44 412.80,543.08 412.37,542.63 412.15,542.10 412.15,541.48 395.54,538.91 394.96,540.98 394.52,541.72 393.98,542.25 393.34,542.58 392.60,542.71 392.99,553.10 394.18,553.64 394.67,554.35 395.09,555.36 395.43,556.66">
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
    <junction id="J13" type="priority" x="426.29" y="718.47" incLanes="N1_J13_0 N1_J13_1 N1_J13_2 J23_J13_0 J23_J13_1 J12_J13_0 J12_J13_1 J12_J13_2 J03_J13_0 J03_J13_1 :J13_w1_0 :J13_w2_0 :J13_w3_0 :J13_w0_0" intLanes=":J13_14_0 :J13_1_0 :J13_1_1 :J13_15_0 :J13_4_0 :J13_5_0 :J13_6_0 :J13_16_0 :J13_8_0 :J13_8_1 :J13_17_0 :J13_11_0 :J13_12_0 :J13_13_0 :J13_c0_0 :J13_c1_0 :J13_c2_0 :J13_c3_0" shape="417.89,726.33 434.69,726.33 434.91,725.24 435.19,724.87 435.58,724.62 436.07,724.49 436.68,724.48 437.48,714.11 435.54,713.35 434.78,712.53 434.16,711.41 433.69,709.99 433.36,708.28 416.72,710.58 416.65,711.66 416.43,712.03 416.08,712.27 415.60,712.40 415.00,712.41 414.23,722.78 416.26,723.30 416.97,723.81 417.48,724.48 417.79,725.32">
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
    <junction id="J20" type="allway_stop" x="618.64" y="265.15" incLanes="J30_J20_0 J30_J20_1 J30_J20_2 S2_J20_0 S2_J20_1 J10_J20_0 J10_J20_1 J10_J20_2 J21_J20_0 J21_J20_1 :J20_w1_0 :J20_w2_0 :J20_w3_0 :J20_w0_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0 :J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_10_0 :J20_11_0 :J20_12_0 :J20_13_0 :J20_c0_0 :J20_c1_0 :J20_c2_0 :J20_c3_0" shape="625.17,273.82 625.84,257.03 624.73,256.67 624.34,256.25 624.06,255.67 623.90,254.94 623.84,254.06 613.44,254.06 613.22,255.14 612.94,255.50 612.56,255.73 612.06,255.84 611.45,255.82 609.44,272.50 611.02,272.91 611.54,273.26 611.89,273.69 612.07,274.21 612.06,274.83 622.37,276.24 622.83,274.85 623.24,274.37 623.77,274.04 624.41,273.86">
        <request index="0"  response="100000010000100000" foes="100100010000100000" cont="0"/>
        <request index="1"  response="000011110001100000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="000011110001100000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001011001111100000" foes="001111001111100000" cont="0"/>
        <request index="4"  response="000100001100000000" foes="001100001100000000" cont="0"/>
        <request index="5"  response="000010011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="010001011100001110" foes="011001011100001110" cont="0"/>
        <request index="7"  response="001001000000001000" foes="011001000000001000" cont="0"/>
        <request index="8"  response="000011000001111000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="000011000001111000" foes="010111000001111000" cont="0"/>
        <request index="10" response="100011000001100111" foes="110011000001100111" cont="0"/>
        <request index="11" response="010000000000000110" foes="110000000000000110" cont="0"/>
        <request index="12" response="000000011111001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="000100011100101110" foes="100100011100101110" cont="0"/>
        <request index="14" response="000000001100001111" foes="000010001100011111" cont="0"/>
        <request index="15" response="000001000001110000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000011110000110" foes="000000111111000110" cont="0"/>
        <request index="17" response="000011100000100000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="J21" type="traffic_light" x="602.68" y="381.45" incLanes="J22_J21_0 J22_J21_1 J31_J21_0 J31_J21_1 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1 :J21_w1_0 :J21_w2_0 :J21_w3_0 :J21_w0_0" intLanes=":J21_12_0 :J21_1_0 :J21_13_0 :J21_14_0 :J21_4_0 :J21_15_0 :J21_16_0 :J21_7_0 :J21_17_0 :J21_18_0 :J21_10_0 :J21_19_0 :J21_c0_0 :J21_c1_0 :J21_c2_0 :J21_c3_0" shape="598.21,390.66 608.57,389.82 608.70,388.76 608.94,388.42 609.30,388.22 609.78,388.14 610.38,388.20 612.32,377.98 610.23,377.36 609.52,376.95 609.05,376.46 608.80,375.91 608.78,375.28 598.47,373.87 598.00,375.27 597.58,375.77 597.04,376.13 596.38,376.36 595.59,376.45 595.90,386.85 597.04,387.25 597.47,387.77 597.81,388.52 598.06,389.48">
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
    <junction id="J22" type="allway_stop" x="618.36" y="575.19" incLanes="J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1 J23_J22_0 J23_J22_1 :J22_w1_0 :J22_w2_0 :J22_w3_0 :J22_w0_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0 :J22_c2_0 :J22_c3_0" shape="626.63,579.20 625.07,568.92 623.95,568.77 623.53,568.43 623.21,567.92 622.99,567.24 622.86,566.38 612.50,567.22 612.37,568.30 612.12,568.65 611.76,568.88 611.28,568.98 610.68,568.96 609.35,579.28 611.16,579.73 611.78,580.09 612.19,580.54 612.42,581.07 612.44,581.69 622.79,582.78 623.36,581.03 623.91,580.36 624.64,579.83 625.54,579.45">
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
    <junction id="J23" type="allway_stop" x="601.77" y="731.95" incLanes="N2_J23_0 N2_J23_1 J33_J23_0 J33_J23_1 J22_J23_0 J22_J23_1 J13_J23_0 J13_J23_1 :J23_w1_0 :J23_w2_0 :J23_w3_0 :J23_w0_0" intLanes=":J23_0_0 :J23_1_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_5_0 :J23_6_0 :J23_7_0 :J23_8_0 :J23_9_0 :J23_10_0 :J23_11_0 :J23_c0_0 :J23_c1_0 :J23_c2_0 :J23_c3_0" shape="596.57,739.26 606.97,739.26 607.23,738.16 607.56,737.78 608.01,737.51 608.60,737.35 609.31,737.31 609.54,726.92 608.45,726.67 608.09,726.39 607.85,725.99 607.74,725.49 607.75,724.88 597.40,723.79 597.03,725.21 596.70,725.69 596.27,726.02 595.75,726.20 595.14,726.23 594.34,736.59 595.58,736.97 596.01,737.35 596.32,737.86 596.51,738.50">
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
    <junction id="J30" type="priority" x="758.55" y="270.74" incLanes="J31_J30_0 J31_J30_1 E0_J30_0 E0_J30_1 E0_J30_2 S3_J30_0 S3_J30_1 J20_J30_0 J20_J30_1 J20_J30_2 :J30_w1_0 :J30_w2_0 :J30_w3_0 :J30_w0_0" intLanes=":J30_0_0 :J30_1_0 :J30_2_0 :J30_14_0 :J30_4_0 :J30_4_1 :J30_15_0 :J30_7_0 :J30_8_0 :J30_9_0 :J30_16_0 :J30_11_0 :J30_11_1 :J30_17_0 :J30_c0_0 :J30_c1_0 :J30_c2_0 :J30_c3_0" shape="755.52,282.99 765.74,281.11 765.77,280.01 765.97,279.63 766.31,279.36 766.78,279.19 767.38,279.14 767.38,262.34 765.36,262.09 764.66,261.79 764.15,261.36 763.85,260.80 763.75,260.13 753.35,260.13 753.13,261.23 752.85,261.61 752.46,261.87 751.96,262.01 751.35,262.05 750.68,278.83 753.04,279.37 753.94,279.95 754.65,280.75 755.18,281.76">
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
    <junction id="J31" type="traffic_light" x="785.29" y="416.08" incLanes="J32_J31_0 J32_J31_1 E1_J31_0 E1_J31_1 J30_J31_0 J30_J31_1 J21_J31_0 J21_J31_1 :J31_w1_0 :J31_w2_0 :J31_w3_0 :J31_w0_0" intLanes=":J31_12_0 :J31_1_0 :J31_13_0 :J31_14_0 :J31_4_0 :J31_15_0 :J31_16_0 :J31_7_0 :J31_17_0 :J31_18_0 :J31_10_0 :J31_19_0 :J31_c0_0 :J31_c1_0 :J31_c2_0 :J31_c3_0" shape="780.43,423.75 790.82,423.28 790.99,422.17 791.25,421.78 791.63,421.50 792.12,421.34 792.73,421.28 792.73,410.88 790.90,410.31 790.16,409.59 789.54,408.58 789.05,407.29 788.67,405.71 778.44,407.59 778.42,408.64 778.22,408.97 777.89,409.17 777.43,409.24 776.84,409.18 774.90,419.40 777.91,420.34 778.97,421.00 779.75,421.79 780.24,422.70">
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
    <junction id="J32" type="priority" x="791.30" y="549.04" incLanes="E2_J32_0 E2_J32_1 J31_J32_0 J31_J32_1 J22_J32_0 J22_J32_1 J33_J32_0 J33_J32_1 :J32_w1_0 :J32_w2_0 :J32_w3_0 :J32_w0_0" intLanes=":J32_0_0 :J32_1_0 :J32_2_0 :J32_12_0 :J32_4_0 :J32_13_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_14_0 :J32_10_0 :J32_15_0 :J32_c0_0 :J32_c1_0 :J32_c2_0 :J32_c3_0" shape="798.27,554.24 798.27,543.84 797.15,543.62 796.75,543.34 796.45,542.95 796.26,542.45 796.18,541.84 785.79,542.31 785.40,543.65 784.86,544.18 784.09,544.62 783.09,544.96 781.86,545.21 783.42,555.49 784.49,555.55 784.85,555.76 785.08,556.11 785.19,556.58 785.18,557.18 795.52,558.31 796.02,556.05 796.43,555.26 796.94,554.69 797.55,554.35">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110111110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100111000000000" foes="0110111110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110111110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J33" type="allway_stop" x="770.86" y="735.61" incLanes="N3_J33_0 N3_J33_1 E3_J33_0 E3_J33_1 J32_J33_0 J32_J33_1 J23_J33_0 J23_J33_1 :J33_w1_0 :J33_w2_0 :J33_w3_0 :J33_w0_0" intLanes=":J33_0_0 :J33_1_0 :J33_2_0 :J33_3_0 :J33_4_0 :J33_5_0 :J33_6_0 :J33_7_0 :J33_8_0 :J33_9_0 :J33_10_0 :J33_11_0 :J33_c0_0 :J33_c1_0 :J33_c2_0 :J33_c3_0" shape="765.66,742.81 776.06,742.81 776.35,741.70 776.71,741.31 777.22,741.03 777.87,740.87 778.66,740.81 778.66,730.41 777.57,730.19 777.22,729.91 776.98,729.53 776.87,729.03 776.88,728.42 766.54,727.29 766.10,728.96 765.71,729.54 765.21,729.95 764.60,730.19 763.89,730.26 763.66,740.66 764.77,740.91 765.16,741.22 765.44,741.63 765.60,742.16">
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
    <junction id="N0" type="dead_end" x="238.40" y="824.42" incLanes="J03_N0_0 J03_N0_1" intLanes="" shape="238.40,824.42 243.60,824.42 238.40,824.42"/>
    <junction id="N1" type="dead_end" x="426.29" y="838.47" incLanes="J13_N1_0 J13_N1_1 J13_N1_2" intLanes="" shape="426.29,838.47 434.69,838.47 426.29,838.47"/>
    <junction id="N2" type="dead_end" x="601.77" y="851.95" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="601.77,851.95 606.97,851.95 601.77,851.95"/>
    <junction id="N3" type="dead_end" x="770.86" y="855.61" incLanes="J33_N3_0 J33_N3_1" intLanes="" shape="770.86,855.61 776.06,855.61 770.86,855.61"/>
    <junction id="S0" type="dead_end" x="274.84" y="119.47" incLanes="J00_S0_0 J00_S0_1" intLanes="" shape="274.84,119.47 269.64,119.47 274.84,119.47"/>
    <junction id="S1" type="dead_end" x="415.45" y="120.55" incLanes="J10_S1_0 J10_S1_1 J10_S1_2" intLanes="" shape="415.45,120.55 407.05,120.55 415.45,120.55"/>
    <junction id="S2" type="dead_end" x="618.64" y="145.15" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="618.64,145.15 613.44,145.15 618.64,145.15"/>
    <junction id="S3" type="dead_end" x="758.55" y="150.74" incLanes="J30_S3_0 J30_S3_1" intLanes="" shape="758.55,150.74 753.35,150.74 758.55,150.74"/>
    <junction id="W0" type="dead_end" x="154.84" y="239.47" incLanes="J00_W0_0 J00_W0_1 J00_W0_2" intLanes="" shape="154.84,239.47 154.84,247.87 154.84,239.47"/>
    <junction id="W1" type="dead_end" x="112.41" y="389.54" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="112.41,389.54 112.41,394.74 112.41,389.54"/>
    <junction id="W2" type="dead_end" x="118.02" y="553.77" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="118.02,553.77 118.02,558.97 118.02,553.77"/>
    <junction id="W3" type="dead_end" x="118.40" y="704.42" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="118.40,704.42 118.40,709.62 118.40,704.42"/>

    <junction id=":J00_14_0" type="internal" x="274.77" y="247.97" incLanes=":J00_0_0" intLanes=":J00_5_0 :J00_10_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J00_15_0" type="internal" x="278.39" y="240.40" incLanes=":J00_3_0 W0_J00_1 W0_J00_2" intLanes=":J00_5_0 :J00_6_0 :J00_7_0 :J00_8_0 :J00_8_1 :J00_12_0 :J00_13_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_16_0" type="internal" x="278.02" y="233.41" incLanes=":J00_4_0" intLanes=":J00_8_0 :J00_8_1 :J00_13_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_17_0" type="internal" x="275.73" y="234.32" incLanes=":J00_6_0 J01_J00_1" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_11_0 :J00_12_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_18_0" type="internal" x="271.37" y="233.07" incLanes=":J00_7_0" intLanes=":J00_3_0 :J00_12_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_19_0" type="internal" x="269.25" y="238.60" incLanes=":J00_10_0 J10_J00_1 J10_J00_2" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_5_0 :J00_6_0 :J00_12_0 :J00_13_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_20_0" type="internal" x="269.06" y="245.48" incLanes=":J00_11_0" intLanes=":J00_1_0 :J00_1_1 :J00_6_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_21_0" type="internal" x="272.29" y="244.84" incLanes=":J00_13_0 S0_J00_1" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_5_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J02_12_0" type="internal" x="234.64" y="556.57" incLanes=":J02_0_0" intLanes=":J02_4_0 :J02_8_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J02_13_0" type="internal" x="236.98" y="557.12" incLanes=":J02_2_0 J01_J02_1" intLanes=":J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_10_0 :J02_11_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_14_0" type="internal" x="240.88" y="556.95" incLanes=":J02_3_0" intLanes=":J02_7_0 :J02_11_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_15_0" type="internal" x="241.16" y="554.54" incLanes=":J02_5_0 W2_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_16_0" type="internal" x="241.13" y="550.73" incLanes=":J02_6_0" intLanes=":J02_2_0 :J02_10_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_17_0" type="internal" x="238.81" y="550.52" incLanes=":J02_8_0 J03_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_5_0 :J02_10_0 :J02_11_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_18_0" type="internal" x="235.03" y="550.49" incLanes=":J02_9_0" intLanes=":J02_1_0 :J02_5_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_19_0" type="internal" x="234.57" y="552.72" incLanes=":J02_11_0 J12_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J03_12_0" type="internal" x="235.19" y="707.39" incLanes=":J03_0_0" intLanes=":J03_4_0 :J03_8_0 :J03_c0_0 :J03_c3_0"/>
    <junction id=":J03_13_0" type="internal" x="237.38" y="707.99" incLanes=":J03_2_0 J02_J03_1" intLanes=":J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_10_0 :J03_11_0 :J03_c0_0 :J03_c1_0"/>
    <junction id=":J03_14_0" type="internal" x="241.28" y="708.02" incLanes=":J03_3_0" intLanes=":J03_7_0 :J03_11_0 :J03_c0_0 :J03_c1_0"/>
    <junction id=":J03_15_0" type="internal" x="241.90" y="705.74" incLanes=":J03_5_0 W3_J03_1" intLanes=":J03_1_0 :J03_2_0 :J03_7_0 :J03_8_0 :J03_9_0 :J03_10_0 :J03_c1_0 :J03_c2_0"/>
    <junction id=":J03_16_0" type="internal" x="242.19" y="702.04" incLanes=":J03_6_0" intLanes=":J03_2_0 :J03_10_0 :J03_c1_0 :J03_c2_0"/>
    <junction id=":J03_17_0" type="internal" x="239.35" y="701.22" incLanes=":J03_8_0 N0_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_4_0 :J03_5_0 :J03_10_0 :J03_11_0 :J03_c2_0 :J03_c3_0"/>
    <junction id=":J03_18_0" type="internal" x="235.51" y="701.21" incLanes=":J03_9_0" intLanes=":J03_1_0 :J03_5_0 :J03_c2_0 :J03_c3_0"/>
    <junction id=":J03_19_0" type="internal" x="235.39" y="703.61" incLanes=":J03_11_0 J13_J03_1" intLanes=":J03_1_0 :J03_2_0 :J03_3_0 :J03_4_0 :J03_7_0 :J03_8_0 :J03_c0_0 :J03_c3_0"/>
    <junction id=":J10_16_0" type="internal" x="408.94" y="246.73" incLanes=":J10_0_0" intLanes=":J10_5_0 :J10_5_1 :J10_11_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J10_17_0" type="internal" x="415.25" y="246.84" incLanes=":J10_3_0 S1_J10_1 S1_J10_2" intLanes=":J10_5_0 :J10_5_1 :J10_7_0 :J10_8_0 :J10_9_0 :J10_9_1 :J10_13_0 :J10_13_1 :J10_15_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_18_0" type="internal" x="422.16" y="248.33" incLanes=":J10_4_0" intLanes=":J10_9_0 :J10_9_1 :J10_15_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_19_0" type="internal" x="421.80" y="242.22" incLanes=":J10_7_0 J00_J10_1 J00_J10_2" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_9_0 :J10_9_1 :J10_11_0 :J10_12_0 :J10_13_0 :J10_13_1 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_20_0" type="internal" x="424.35" y="236.22" incLanes=":J10_8_0" intLanes=":J10_3_0 :J10_13_0 :J10_13_1 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_21_0" type="internal" x="416.51" y="233.88" incLanes=":J10_11_0 J11_J10_1 J11_J10_2" intLanes=":J10_0_0 :J10_1_0 :J10_1_1 :J10_5_0 :J10_5_1 :J10_7_0 :J10_13_0 :J10_13_1 :J10_15_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_22_0" type="internal" x="409.37" y="234.09" incLanes=":J10_12_0" intLanes=":J10_1_0 :J10_1_1 :J10_7_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_23_0" type="internal" x="409.53" y="239.64" incLanes=":J10_15_0 J20_J10_1 J20_J10_2" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_4_0 :J10_5_0 :J10_5_1 :J10_9_0 :J10_9_1 :J10_11_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J12_14_0" type="internal" x="396.93" y="551.34" incLanes=":J12_0_0" intLanes=":J12_5_0 :J12_10_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J12_15_0" type="internal" x="402.59" y="553.22" incLanes=":J12_3_0 J11_J12_1 J11_J12_2" intLanes=":J12_5_0 :J12_6_0 :J12_7_0 :J12_8_0 :J12_8_1 :J12_12_0 :J12_13_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_16_0" type="internal" x="409.44" y="552.32" incLanes=":J12_4_0" intLanes=":J12_8_0 :J12_8_1 :J12_13_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_17_0" type="internal" x="408.46" y="549.23" incLanes=":J12_6_0 J02_J12_1" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_11_0 :J12_12_0 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_18_0" type="internal" x="411.06" y="546.23" incLanes=":J12_7_0" intLanes=":J12_3_0 :J12_12_0 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_19_0" type="internal" x="404.22" y="544.02" incLanes=":J12_10_0 J13_J12_1 J13_J12_2" intLanes=":J12_0_0 :J12_1_0 :J12_1_1 :J12_5_0 :J12_6_0 :J12_12_0 :J12_13_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_20_0" type="internal" x="397.74" y="543.30" incLanes=":J12_11_0" intLanes=":J12_1_0 :J12_1_1 :J12_6_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_21_0" type="internal" x="397.80" y="546.81" incLanes=":J12_13_0 J22_J12_1" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_4_0 :J12_5_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J13_14_0" type="internal" x="418.42" y="720.39" incLanes=":J13_0_0" intLanes=":J13_5_0 :J13_10_0 :J13_c0_0 :J13_c3_0"/>
    <junction id=":J13_15_0" type="internal" x="425.38" y="722.66" incLanes=":J13_3_0 J12_J13_1 J12_J13_2" intLanes=":J13_5_0 :J13_6_0 :J13_7_0 :J13_8_0 :J13_8_1 :J13_12_0 :J13_13_0 :J13_c0_0 :J13_c1_0"/>
    <junction id=":J13_16_0" type="internal" x="433.32" y="716.10" incLanes=":J13_7_0" intLanes=":J13_3_0 :J13_12_0 :J13_c1_0 :J13_c2_0"/>
    <junction id=":J13_17_0" type="internal" x="426.47" y="713.29" incLanes=":J13_10_0 N1_J13_1 N1_J13_2" intLanes=":J13_0_0 :J13_1_0 :J13_1_1 :J13_5_0 :J13_6_0 :J13_12_0 :J13_13_0 :J13_c2_0 :J13_c3_0"/>
    <junction id=":J21_12_0" type="internal" x="599.84" y="384.83" incLanes=":J21_0_0" intLanes=":J21_4_0 :J21_8_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J21_13_0" type="internal" x="602.08" y="385.74" incLanes=":J21_2_0 J20_J21_1" intLanes=":J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_10_0 :J21_11_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_14_0" type="internal" x="605.87" y="386.03" incLanes=":J21_3_0" intLanes=":J21_7_0 :J21_11_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_15_0" type="internal" x="606.43" y="383.12" incLanes=":J21_5_0 J11_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_7_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_16_0" type="internal" x="607.84" y="380.11" incLanes=":J21_6_0" intLanes=":J21_2_0 :J21_10_0 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_17_0" type="internal" x="604.08" y="378.56" incLanes=":J21_8_0 J22_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_5_0 :J21_10_0 :J21_11_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_18_0" type="internal" x="600.35" y="378.16" incLanes=":J21_9_0" intLanes=":J21_1_0 :J21_5_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_19_0" type="internal" x="599.45" y="380.59" incLanes=":J21_11_0 J31_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_7_0 :J21_8_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J30_14_0" type="internal" x="762.71" y="277.60" incLanes=":J30_3_0" intLanes=":J30_8_0 :J30_13_0 :J30_c0_0 :J30_c1_0"/>
    <junction id=":J30_15_0" type="internal" x="762.82" y="271.58" incLanes=":J30_6_0 J20_J30_1 J20_J30_2" intLanes=":J30_1_0 :J30_2_0 :J30_8_0 :J30_9_0 :J30_10_0 :J30_11_0 :J30_11_1 :J30_c1_0 :J30_c2_0"/>
    <junction id=":J30_16_0" type="internal" x="755.67" y="264.13" incLanes=":J30_10_0" intLanes=":J30_1_0 :J30_6_0 :J30_c2_0 :J30_c3_0"/>
    <junction id=":J30_17_0" type="internal" x="754.40" y="269.62" incLanes=":J30_13_0 E0_J30_1 E0_J30_2" intLanes=":J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_4_1 :J30_8_0 :J30_9_0 :J30_c0_0 :J30_c3_0"/>
    <junction id=":J31_12_0" type="internal" x="779.41" y="417.08" incLanes=":J31_0_0" intLanes=":J31_4_0 :J31_8_0 :J31_c0_0 :J31_c3_0"/>
    <junction id=":J31_13_0" type="internal" x="784.42" y="419.60" incLanes=":J31_2_0 J30_J31_1" intLanes=":J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_10_0 :J31_11_0 :J31_c0_0 :J31_c1_0"/>
    <junction id=":J31_14_0" type="internal" x="788.32" y="419.39" incLanes=":J31_3_0" intLanes=":J31_7_0 :J31_11_0 :J31_c0_0 :J31_c1_0"/>
    <junction id=":J31_15_0" type="internal" x="788.77" y="417.01" incLanes=":J31_5_0 J21_J31_1" intLanes=":J31_1_0 :J31_2_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0 :J31_c1_0 :J31_c2_0"/>
    <junction id=":J31_16_0" type="internal" x="788.73" y="413.11" incLanes=":J31_6_0" intLanes=":J31_2_0 :J31_10_0 :J31_c1_0 :J31_c2_0"/>
    <junction id=":J31_17_0" type="internal" x="785.33" y="411.20" incLanes=":J31_8_0 J32_J31_1" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_5_0 :J31_10_0 :J31_11_0 :J31_c2_0 :J31_c3_0"/>
    <junction id=":J31_18_0" type="internal" x="781.59" y="411.08" incLanes=":J31_9_0" intLanes=":J31_1_0 :J31_5_0 :J31_c2_0 :J31_c3_0"/>
    <junction id=":J31_19_0" type="internal" x="781.17" y="414.35" incLanes=":J31_11_0 E1_J31_1" intLanes=":J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_7_0 :J31_8_0 :J31_c0_0 :J31_c3_0"/>
    <junction id=":J32_12_0" type="internal" x="794.27" y="546.16" incLanes=":J32_3_0" intLanes=":J32_7_0 :J32_11_0 :J32_c0_0 :J32_c1_0"/>
    <junction id=":J32_13_0" type="internal" x="792.12" y="545.78" incLanes=":J32_5_0 J33_J32_1" intLanes=":J32_1_0 :J32_2_0 :J32_7_0 :J32_8_0 :J32_9_0 :J32_10_0 :J32_c1_0 :J32_c2_0"/>
    <junction id=":J32_14_0" type="internal" x="787.02" y="552.54" incLanes=":J32_9_0" intLanes=":J32_1_0 :J32_5_0 :J32_c2_0 :J32_c3_0"/>
    <junction id=":J32_15_0" type="internal" x="789.94" y="552.86" incLanes=":J32_11_0 J31_J32_1" intLanes=":J32_1_0 :J32_2_0 :J32_3_0 :J32_4_0 :J32_7_0 :J32_8_0 :J32_c0_0 :J32_c3_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_3_0" dir="r" state="m"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_4_0" dir="s" state="M"/>
    <connection from="E0_J30" to="J30_J20" fromLane="2" toLane="2" via=":J30_4_1" dir="s" state="M"/>
    <connection from="E0_J30" to="J30_S3" fromLane="2" toLane="1" via=":J30_6_0" dir="l" state="m"/>
    <connection from="E1_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_3_0" tl="J31" linkIndex="3" dir="r" state="o"/>
    <connection from="E1_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_4_0" tl="J31" linkIndex="4" dir="s" state="o"/>
    <connection from="E1_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_5_0" tl="J31" linkIndex="5" dir="l" state="o"/>
    <connection from="E2_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_0_0" dir="r" state="m"/>
    <connection from="E2_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_1_0" dir="s" state="m"/>
    <connection from="E2_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_2_0" dir="l" state="m"/>
    <connection from="E3_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_3_0" dir="r" state="w"/>
    <connection from="E3_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_4_0" dir="s" state="w"/>
    <connection from="E3_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_5_0" dir="l" state="w"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_6_0" dir="r" state="w"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_7_0" dir="s" state="w"/>
    <connection from="J00_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_8_0" dir="l" state="w"/>
    <connection from="J00_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_12_0" tl="J10" linkIndex="12" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_13_0" tl="J10" linkIndex="13" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="2" toLane="2" via=":J10_13_1" tl="J10" linkIndex="14" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="2" toLane="2" via=":J10_15_0" tl="J10" linkIndex="15" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_11_0" tl="J00" linkIndex="11" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_12_0" tl="J00" linkIndex="12" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="2" via=":J00_13_0" tl="J00" linkIndex="13" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_6_0" tl="J02" linkIndex="6" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_7_0" tl="J02" linkIndex="7" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_8_0" tl="J02" linkIndex="8" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_7_0" dir="r" state="w"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_8_0" dir="s" state="w"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="2" via=":J11_9_0" dir="l" state="w"/>
    <connection from="J02_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_0_0" dir="r" state="w"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_1_0" dir="s" state="w"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_2_0" dir="l" state="w"/>
    <connection from="J02_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_6_0" tl="J03" linkIndex="6" dir="r" state="o"/>
    <connection from="J02_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_7_0" tl="J03" linkIndex="7" dir="s" state="o"/>
    <connection from="J02_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_8_0" tl="J03" linkIndex="8" dir="l" state="o"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_11_0" tl="J12" linkIndex="11" dir="r" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_12_0" tl="J12" linkIndex="12" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="2" via=":J12_13_0" tl="J12" linkIndex="13" dir="l" state="o"/>
    <connection from="J03_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_11_0" dir="r" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_12_0" dir="s" state="m"/>
    <connection from="J03_J13" to="J13_N1" fromLane="1" toLane="2" via=":J13_13_0" dir="l" state="m"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="2" toLane="2" via=":J00_1_1" tl="J00" linkIndex="2" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_S0" fromLane="2" toLane="1" via=":J00_3_0" tl="J00" linkIndex="3" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_3_0" dir="r" state="w"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_4_0" dir="s" state="w"/>
    <connection from="J10_J11" to="J11_J12" fromLane="2" toLane="2" via=":J11_4_1" dir="s" state="w"/>
    <connection from="J10_J11" to="J11_J01" fromLane="2" toLane="1" via=":J11_6_0" dir="l" state="w"/>
    <connection from="J10_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_7_0" dir="r" state="w"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_8_0" dir="s" state="w"/>
    <connection from="J10_J20" to="J20_J30" fromLane="2" toLane="2" via=":J20_8_1" dir="s" state="w"/>
    <connection from="J10_J20" to="J20_J21" fromLane="2" toLane="1" via=":J20_10_0" dir="l" state="w"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_3_0" dir="r" state="w"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_4_0" dir="s" state="w"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_5_0" dir="l" state="w"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="2" toLane="2" via=":J10_1_1" tl="J10" linkIndex="2" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="2" toLane="2" via=":J10_3_0" tl="J10" linkIndex="3" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_7_0" tl="J12" linkIndex="7" dir="r" state="o"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_8_0" tl="J12" linkIndex="8" dir="s" state="o"/>
    <connection from="J11_J12" to="J12_J13" fromLane="2" toLane="2" via=":J12_8_1" tl="J12" linkIndex="9" dir="s" state="o"/>
    <connection from="J11_J12" to="J12_J02" fromLane="2" toLane="1" via=":J12_10_0" tl="J12" linkIndex="10" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_9_0" tl="J21" linkIndex="9" dir="r" state="o"/>
    <connection from="J11_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_10_0" tl="J21" linkIndex="10" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_11_0" tl="J21" linkIndex="11" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_5_0" tl="J02" linkIndex="5" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_10_0" dir="r" state="w"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_11_0" dir="s" state="w"/>
    <connection from="J12_J11" to="J11_J10" fromLane="2" toLane="2" via=":J11_11_1" dir="s" state="w"/>
    <connection from="J12_J11" to="J11_J21" fromLane="2" toLane="1" via=":J11_13_0" dir="l" state="w"/>
    <connection from="J12_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_7_0" dir="r" state="m"/>
    <connection from="J12_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_8_0" dir="s" state="M"/>
    <connection from="J12_J13" to="J13_N1" fromLane="2" toLane="2" via=":J13_8_1" dir="s" state="M"/>
    <connection from="J12_J13" to="J13_J03" fromLane="2" toLane="1" via=":J13_10_0" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_6_0" dir="r" state="w"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_7_0" dir="s" state="w"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_8_0" dir="l" state="w"/>
    <connection from="J13_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_3_0" tl="J03" linkIndex="3" dir="r" state="o"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_4_0" tl="J03" linkIndex="4" dir="s" state="o"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_5_0" tl="J03" linkIndex="5" dir="l" state="o"/>
    <connection from="J13_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="J13_J12" to="J12_J11" fromLane="2" toLane="2" via=":J12_1_1" tl="J12" linkIndex="2" dir="s" state="o"/>
    <connection from="J13_J12" to="J12_J22" fromLane="2" toLane="1" via=":J12_3_0" tl="J12" linkIndex="3" dir="l" state="o"/>
    <connection from="J13_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_9_0" dir="r" state="w"/>
    <connection from="J13_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_10_0" dir="s" state="w"/>
    <connection from="J13_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_11_0" dir="l" state="w"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_4_0" tl="J10" linkIndex="4" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_5_0" tl="J10" linkIndex="5" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="2" toLane="2" via=":J10_5_1" tl="J10" linkIndex="6" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_S1" fromLane="2" toLane="2" via=":J10_7_0" tl="J10" linkIndex="7" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_6_0" tl="J21" linkIndex="6" dir="r" state="o"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_7_0" tl="J21" linkIndex="7" dir="s" state="o"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_8_0" tl="J21" linkIndex="8" dir="l" state="o"/>
    <connection from="J20_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_10_0" dir="r" state="m"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_11_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_E0" fromLane="2" toLane="2" via=":J30_11_1" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J31" fromLane="2" toLane="1" via=":J30_13_0" dir="l" state="m"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_0_0" dir="r" state="w"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_1_0" dir="s" state="w"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="2" via=":J11_2_0" dir="l" state="w"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_11_0" dir="r" state="w"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_12_0" dir="s" state="w"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="2" via=":J20_13_0" dir="l" state="w"/>
    <connection from="J21_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_3_0" dir="r" state="w"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_4_0" dir="s" state="w"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_5_0" dir="l" state="w"/>
    <connection from="J21_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_9_0" tl="J31" linkIndex="9" dir="r" state="o"/>
    <connection from="J21_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_10_0" tl="J31" linkIndex="10" dir="s" state="o"/>
    <connection from="J21_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_11_0" tl="J31" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_4_0" tl="J12" linkIndex="4" dir="r" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_5_0" tl="J12" linkIndex="5" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="2" via=":J12_6_0" tl="J12" linkIndex="6" dir="l" state="o"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_0_0" tl="J21" linkIndex="0" dir="r" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_1_0" tl="J21" linkIndex="1" dir="s" state="o"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_2_0" tl="J21" linkIndex="2" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_6_0" dir="r" state="w"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_7_0" dir="s" state="w"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_8_0" dir="l" state="w"/>
    <connection from="J22_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_6_0" dir="r" state="m"/>
    <connection from="J22_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_7_0" dir="s" state="m"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_8_0" dir="l" state="m"/>
    <connection from="J23_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_4_0" dir="r" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_5_0" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="2" via=":J13_6_0" dir="l" state="m"/>
    <connection from="J23_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_9_0" dir="r" state="w"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_10_0" dir="s" state="w"/>
    <connection from="J23_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_11_0" dir="l" state="w"/>
    <connection from="J23_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_9_0" dir="r" state="w"/>
    <connection from="J23_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_10_0" dir="s" state="w"/>
    <connection from="J23_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_11_0" dir="l" state="w"/>
    <connection from="J30_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_0_0" dir="r" state="w"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_1_0" dir="s" state="w"/>
    <connection from="J30_J20" to="J20_J10" fromLane="2" toLane="2" via=":J20_1_1" dir="s" state="w"/>
    <connection from="J30_J20" to="J20_S2" fromLane="2" toLane="1" via=":J20_3_0" dir="l" state="w"/>
    <connection from="J30_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_6_0" tl="J31" linkIndex="6" dir="r" state="o"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_7_0" tl="J31" linkIndex="7" dir="s" state="o"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_8_0" tl="J31" linkIndex="8" dir="l" state="o"/>
    <connection from="J31_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_3_0" tl="J21" linkIndex="3" dir="r" state="o"/>
    <connection from="J31_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_4_0" tl="J21" linkIndex="4" dir="s" state="o"/>
    <connection from="J31_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_5_0" tl="J21" linkIndex="5" dir="l" state="o"/>
    <connection from="J31_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_0_0" dir="r" state="m"/>
    <connection from="J31_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_1_0" dir="s" state="m"/>
    <connection from="J31_J30" to="J30_E0" fromLane="1" toLane="2" via=":J30_2_0" dir="l" state="m"/>
    <connection from="J31_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_3_0" dir="r" state="m"/>
    <connection from="J31_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_4_0" dir="s" state="M"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_5_0" dir="l" state="m"/>
    <connection from="J32_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_0_0" dir="r" state="w"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_1_0" dir="s" state="w"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_2_0" dir="l" state="w"/>
    <connection from="J32_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_0_0" tl="J31" linkIndex="0" dir="r" state="o"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_1_0" tl="J31" linkIndex="1" dir="s" state="o"/>
    <connection from="J32_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_2_0" tl="J31" linkIndex="2" dir="l" state="o"/>
    <connection from="J32_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_6_0" dir="r" state="w"/>
    <connection from="J32_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_7_0" dir="s" state="w"/>
    <connection from="J32_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_8_0" dir="l" state="w"/>
    <connection from="J33_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_3_0" dir="r" state="w"/>
    <connection from="J33_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_4_0" dir="s" state="w"/>
    <connection from="J33_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_5_0" dir="l" state="w"/>
    <connection from="J33_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_9_0" dir="r" state="m"/>
    <connection from="J33_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_10_0" dir="s" state="M"/>
    <connection from="J33_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_11_0" dir="l" state="m"/>
    <connection from="N0_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_0_0" tl="J03" linkIndex="0" dir="r" state="o"/>
    <connection from="N0_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_1_0" tl="J03" linkIndex="1" dir="s" state="o"/>
    <connection from="N0_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_2_0" tl="J03" linkIndex="2" dir="l" state="o"/>
    <connection from="N1_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_0_0" dir="r" state="m"/>
    <connection from="N1_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_1_0" dir="s" state="M"/>
    <connection from="N1_J13" to="J13_J12" fromLane="2" toLane="2" via=":J13_1_1" dir="s" state="M"/>
    <connection from="N1_J13" to="J13_J23" fromLane="2" toLane="1" via=":J13_3_0" dir="l" state="m"/>
    <connection from="N2_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_0_0" dir="r" state="w"/>
    <connection from="N2_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_1_0" dir="s" state="w"/>
    <connection from="N2_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_2_0" dir="l" state="w"/>
    <connection from="N3_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_0_0" dir="r" state="w"/>
    <connection from="N3_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_1_0" dir="s" state="w"/>
    <connection from="N3_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_2_0" dir="l" state="w"/>
    <connection from="S0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_4_0" tl="J00" linkIndex="4" dir="r" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="2" via=":J00_6_0" tl="J00" linkIndex="6" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_8_0" tl="J10" linkIndex="8" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_9_0" tl="J10" linkIndex="9" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="2" toLane="2" via=":J10_9_1" tl="J10" linkIndex="10" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J00" fromLane="2" toLane="2" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_4_0" dir="r" state="w"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_5_0" dir="s" state="w"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="2" via=":J20_6_0" dir="l" state="w"/>
    <connection from="S3_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_7_0" dir="r" state="m"/>
    <connection from="S3_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_8_0" dir="s" state="m"/>
    <connection from="S3_J30" to="J30_J20" fromLane="1" toLane="2" via=":J30_9_0" dir="l" state="m"/>
    <connection from="W0_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_7_0" tl="J00" linkIndex="7" dir="r" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_8_0" tl="J00" linkIndex="8" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="2" toLane="2" via=":J00_8_1" tl="J00" linkIndex="9" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J01" fromLane="2" toLane="1" via=":J00_10_0" tl="J00" linkIndex="10" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_9_0" dir="r" state="w"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_10_0" dir="s" state="w"/>
    <connection from="W1_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_11_0" dir="l" state="w"/>
    <connection from="W2_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_9_0" tl="J02" linkIndex="9" dir="r" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_10_0" tl="J02" linkIndex="10" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>
    <connection from="W3_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_9_0" tl="J03" linkIndex="9" dir="r" state="o"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_10_0" tl="J03" linkIndex="10" dir="s" state="o"/>
    <connection from="W3_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_11_0" tl="J03" linkIndex="11" dir="l" state="o"/>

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
    <connection from=":J01_0" to="J01_W1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_3" to="J01_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_4" to="J01_W1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_6" to="J01_J11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_7" to="J01_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_W1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_9" to="J01_J00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_10" to="J01_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="1" via=":J02_12_0" dir="r" state="m"/>
    <connection from=":J02_12" to="J02_W2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="1" via=":J02_13_0" dir="l" state="m"/>
    <connection from=":J02_13" to="J02_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_3" to="J02_J03" fromLane="0" toLane="1" via=":J02_14_0" dir="r" state="m"/>
    <connection from=":J02_14" to="J02_J03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_J01" fromLane="0" toLane="1" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_6" to="J02_J12" fromLane="0" toLane="1" via=":J02_16_0" dir="r" state="m"/>
    <connection from=":J02_16" to="J02_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_7" to="J02_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_W2" fromLane="0" toLane="1" via=":J02_17_0" dir="l" state="m"/>
    <connection from=":J02_17" to="J02_W2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_9" to="J02_J01" fromLane="0" toLane="1" via=":J02_18_0" dir="r" state="m"/>
    <connection from=":J02_18" to="J02_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_10" to="J02_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J03" fromLane="0" toLane="1" via=":J02_19_0" dir="l" state="m"/>
    <connection from=":J02_19" to="J02_J03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="1" via=":J03_12_0" dir="r" state="m"/>
    <connection from=":J03_12" to="J03_W3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="1" via=":J03_13_0" dir="l" state="m"/>
    <connection from=":J03_13" to="J03_J13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="1" via=":J03_14_0" dir="r" state="m"/>
    <connection from=":J03_14" to="J03_N0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J02" fromLane="0" toLane="1" via=":J03_15_0" dir="l" state="m"/>
    <connection from=":J03_15" to="J03_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_6" to="J03_J13" fromLane="0" toLane="1" via=":J03_16_0" dir="r" state="m"/>
    <connection from=":J03_16" to="J03_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_7" to="J03_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_8" to="J03_W3" fromLane="0" toLane="1" via=":J03_17_0" dir="l" state="m"/>
    <connection from=":J03_17" to="J03_W3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J03_9" to="J03_J02" fromLane="0" toLane="1" via=":J03_18_0" dir="r" state="m"/>
    <connection from=":J03_18" to="J03_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_10" to="J03_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_N0" fromLane="0" toLane="1" via=":J03_19_0" dir="l" state="m"/>
    <connection from=":J03_19" to="J03_N0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="1" via=":J10_16_0" dir="r" state="m"/>
    <connection from=":J10_16" to="J10_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_3" to="J10_J20" fromLane="0" toLane="2" via=":J10_17_0" dir="l" state="m"/>
    <connection from=":J10_17" to="J10_J20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J10_4" to="J10_J11" fromLane="0" toLane="1" via=":J10_18_0" dir="r" state="m"/>
    <connection from=":J10_18" to="J10_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_5" to="J10_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_7" to="J10_S1" fromLane="0" toLane="2" via=":J10_19_0" dir="l" state="m"/>
    <connection from=":J10_19" to="J10_S1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="1" via=":J10_20_0" dir="r" state="m"/>
    <connection from=":J10_20" to="J10_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_9" to="J10_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_9" to="J10_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J00" fromLane="0" toLane="2" via=":J10_21_0" dir="l" state="m"/>
    <connection from=":J10_21" to="J10_J00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J10_12" to="J10_S1" fromLane="0" toLane="1" via=":J10_22_0" dir="r" state="m"/>
    <connection from=":J10_22" to="J10_S1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_15" to="J10_J11" fromLane="0" toLane="2" via=":J10_23_0" dir="l" state="m"/>
    <connection from=":J10_23" to="J10_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_0" to="J11_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_4" to="J11_J12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_7" to="J11_J10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_8" to="J11_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_9" to="J11_J12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J11_10" to="J11_J01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J11_11" to="J11_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="1" via=":J12_14_0" dir="r" state="m"/>
    <connection from=":J12_14" to="J12_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_1" to="J12_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_1" to="J12_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="1" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_4" to="J12_J13" fromLane="0" toLane="1" via=":J12_16_0" dir="r" state="m"/>
    <connection from=":J12_16" to="J12_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_5" to="J12_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_J11" fromLane="0" toLane="2" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="1" via=":J12_18_0" dir="r" state="m"/>
    <connection from=":J12_18" to="J12_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J12_10" to="J12_J02" fromLane="0" toLane="1" via=":J12_19_0" dir="l" state="m"/>
    <connection from=":J12_19" to="J12_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_11" to="J12_J11" fromLane="0" toLane="1" via=":J12_20_0" dir="r" state="m"/>
    <connection from=":J12_20" to="J12_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_12" to="J12_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J13" fromLane="0" toLane="2" via=":J12_21_0" dir="l" state="m"/>
    <connection from=":J12_21" to="J12_J13" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="1" via=":J13_14_0" dir="r" state="m"/>
    <connection from=":J13_14" to="J13_J03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J13_3" to="J13_J23" fromLane="0" toLane="1" via=":J13_15_0" dir="l" state="m"/>
    <connection from=":J13_15" to="J13_J23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J13_4" to="J13_N1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_5" to="J13_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_6" to="J13_J12" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J13_7" to="J13_J23" fromLane="0" toLane="1" via=":J13_16_0" dir="r" state="m"/>
    <connection from=":J13_16" to="J13_J23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J13_8" to="J13_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_8" to="J13_N1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J13_10" to="J13_J03" fromLane="0" toLane="1" via=":J13_17_0" dir="l" state="m"/>
    <connection from=":J13_17" to="J13_J03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J13_11" to="J13_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_12" to="J13_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_N1" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_4" to="J20_J30" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_5" to="J20_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_J10" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_10" to="J20_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_11" to="J20_J10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J20_12" to="J20_S2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J30" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="1" via=":J21_12_0" dir="r" state="m"/>
    <connection from=":J21_12" to="J21_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_1" to="J21_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J31" fromLane="0" toLane="1" via=":J21_13_0" dir="l" state="m"/>
    <connection from=":J21_13" to="J21_J31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="1" via=":J21_14_0" dir="r" state="m"/>
    <connection from=":J21_14" to="J21_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_4" to="J21_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J20" fromLane="0" toLane="1" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_J20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_6" to="J21_J31" fromLane="0" toLane="1" via=":J21_16_0" dir="r" state="m"/>
    <connection from=":J21_16" to="J21_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_7" to="J21_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_8" to="J21_J11" fromLane="0" toLane="1" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_9" to="J21_J20" fromLane="0" toLane="1" via=":J21_18_0" dir="r" state="m"/>
    <connection from=":J21_18" to="J21_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_10" to="J21_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_J22" fromLane="0" toLane="1" via=":J21_19_0" dir="l" state="m"/>
    <connection from=":J21_19" to="J21_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_0" to="J22_J23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_3" to="J22_J32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_4" to="J22_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_6" to="J22_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_7" to="J22_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_9" to="J22_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_10" to="J22_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_J33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_3" to="J23_N2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_4" to="J23_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_6" to="J23_J33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_7" to="J23_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_8" to="J23_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_9" to="J23_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_10" to="J23_J33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_11" to="J23_N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_J20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_S3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_2" to="J30_E0" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J30_3" to="J30_J31" fromLane="0" toLane="1" via=":J30_14_0" dir="r" state="m"/>
    <connection from=":J30_14" to="J30_J31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_4" to="J30_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_4" to="J30_J20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J30_6" to="J30_S3" fromLane="0" toLane="1" via=":J30_15_0" dir="l" state="m"/>
    <connection from=":J30_15" to="J30_S3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J30_7" to="J30_E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_9" to="J30_J20" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J30_10" to="J30_S3" fromLane="0" toLane="1" via=":J30_16_0" dir="r" state="m"/>
    <connection from=":J30_16" to="J30_S3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J30_11" to="J30_E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J30_13" to="J30_J31" fromLane="0" toLane="1" via=":J30_17_0" dir="l" state="m"/>
    <connection from=":J30_17" to="J30_J31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_0" to="J31_J21" fromLane="0" toLane="1" via=":J31_12_0" dir="r" state="m"/>
    <connection from=":J31_12" to="J31_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_1" to="J31_J30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_E1" fromLane="0" toLane="1" via=":J31_13_0" dir="l" state="m"/>
    <connection from=":J31_13" to="J31_E1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_3" to="J31_J32" fromLane="0" toLane="1" via=":J31_14_0" dir="r" state="m"/>
    <connection from=":J31_14" to="J31_J32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_4" to="J31_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_5" to="J31_J30" fromLane="0" toLane="1" via=":J31_15_0" dir="l" state="m"/>
    <connection from=":J31_15" to="J31_J30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_6" to="J31_E1" fromLane="0" toLane="1" via=":J31_16_0" dir="r" state="m"/>
    <connection from=":J31_16" to="J31_E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_7" to="J31_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_8" to="J31_J21" fromLane="0" toLane="1" via=":J31_17_0" dir="l" state="m"/>
    <connection from=":J31_17" to="J31_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J31_9" to="J31_J30" fromLane="0" toLane="1" via=":J31_18_0" dir="r" state="m"/>
    <connection from=":J31_18" to="J31_J30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J31_10" to="J31_E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J32" fromLane="0" toLane="1" via=":J31_19_0" dir="l" state="m"/>
    <connection from=":J31_19" to="J31_J32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J32_0" to="J32_J33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J32_1" to="J32_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_2" to="J32_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_3" to="J32_E2" fromLane="0" toLane="1" via=":J32_12_0" dir="r" state="m"/>
    <connection from=":J32_12" to="J32_E2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_4" to="J32_J33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_5" to="J32_J22" fromLane="0" toLane="1" via=":J32_13_0" dir="l" state="m"/>
    <connection from=":J32_13" to="J32_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J32_6" to="J32_J31" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J32_7" to="J32_E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_J33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_9" to="J32_J22" fromLane="0" toLane="1" via=":J32_14_0" dir="r" state="m"/>
    <connection from=":J32_14" to="J32_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J32_10" to="J32_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J32_11" to="J32_E2" fromLane="0" toLane="1" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="J32_E2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J33_0" to="J33_J23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_2" to="J33_E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_3" to="J33_N3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J33_4" to="J33_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_5" to="J33_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_6" to="J33_E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J33_7" to="J33_N3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_8" to="J33_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_9" to="J33_J32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J33_10" to="J33_E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J33_11" to="J33_N3" fromLane="0" toLane="1" dir="l" state="M"/>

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
    <connection from=":J01_w0" to=":J01_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w0" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J01" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w1" to=":J01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w1" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J01" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w2" to=":J01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w2" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J01" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w3" to=":J01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J01_w3" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W1_J01" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c0" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c1" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c2" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_c3" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w0" to=":J02_c3" fromLane="0" toLane="0" tl="J02" linkIndex="15" dir="s" state="M"/>
    <connection from=":J02_w0" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J03_J02" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w1" to=":J02_c0" fromLane="0" toLane="0" tl="J02" linkIndex="12" dir="s" state="M"/>
    <connection from=":J02_w1" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J02" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w2" to=":J02_c1" fromLane="0" toLane="0" tl="J02" linkIndex="13" dir="s" state="M"/>
    <connection from=":J02_w2" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J02" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w3" to=":J02_c2" fromLane="0" toLane="0" tl="J02" linkIndex="14" dir="s" state="M"/>
    <connection from=":J02_w3" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2_J02" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c0" to=":J03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c1" to=":J03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c2" to=":J03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_c3" to=":J03_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w0" to=":J03_c3" fromLane="0" toLane="0" tl="J03" linkIndex="15" dir="s" state="M"/>
    <connection from=":J03_w0" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N0_J03" to=":J03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w1" to=":J03_c0" fromLane="0" toLane="0" tl="J03" linkIndex="12" dir="s" state="M"/>
    <connection from=":J03_w1" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J03" to=":J03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w2" to=":J03_c1" fromLane="0" toLane="0" tl="J03" linkIndex="13" dir="s" state="M"/>
    <connection from=":J03_w2" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J03" to=":J03_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_w3" to=":J03_c2" fromLane="0" toLane="0" tl="J03" linkIndex="14" dir="s" state="M"/>
    <connection from=":J03_w3" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W3_J03" to=":J03_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c0" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c1" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c2" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_c3" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w0" to=":J10_c3" fromLane="0" toLane="0" tl="J10" linkIndex="19" dir="s" state="M"/>
    <connection from=":J10_w0" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J10" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w1" to=":J10_c0" fromLane="0" toLane="0" tl="J10" linkIndex="16" dir="s" state="M"/>
    <connection from=":J10_w1" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J10" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w2" to=":J10_c1" fromLane="0" toLane="0" tl="J10" linkIndex="17" dir="s" state="M"/>
    <connection from=":J10_w2" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S1_J10" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w3" to=":J10_c2" fromLane="0" toLane="0" tl="J10" linkIndex="18" dir="s" state="M"/>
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
    <connection from=":J12_w0" to=":J12_c3" fromLane="0" toLane="0" tl="J12" linkIndex="17" dir="s" state="M"/>
    <connection from=":J12_w0" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J12" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w1" to=":J12_c0" fromLane="0" toLane="0" tl="J12" linkIndex="14" dir="s" state="M"/>
    <connection from=":J12_w1" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J12" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w2" to=":J12_c1" fromLane="0" toLane="0" tl="J12" linkIndex="15" dir="s" state="M"/>
    <connection from=":J12_w2" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J12" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w3" to=":J12_c2" fromLane="0" toLane="0" tl="J12" linkIndex="16" dir="s" state="M"/>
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
    <connection from="J30_J20" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w1" to=":J20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J20_w1" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J21_w0" to=":J21_c3" fromLane="0" toLane="0" tl="J21" linkIndex="15" dir="s" state="M"/>
    <connection from=":J21_w0" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J21" to=":J21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w1" to=":J21_c0" fromLane="0" toLane="0" tl="J21" linkIndex="12" dir="s" state="M"/>
    <connection from=":J21_w1" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J21" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w2" to=":J21_c1" fromLane="0" toLane="0" tl="J21" linkIndex="13" dir="s" state="M"/>
    <connection from=":J21_w2" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J21" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w3" to=":J21_c2" fromLane="0" toLane="0" tl="J21" linkIndex="14" dir="s" state="M"/>
    <connection from=":J21_w3" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J21" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c0" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c1" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c2" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c3" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w0" to=":J22_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w0" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J22" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w1" to=":J22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w1" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J22" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w2" to=":J22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w2" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J22" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w3" to=":J22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w3" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J23_J22" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c0" to=":J23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c1" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c2" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_c3" to=":J23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w0" to=":J23_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J23_w0" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N2_J23" to=":J23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w1" to=":J23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J23_w1" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J33_J23" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w2" to=":J23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J23_w2" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J23" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w3" to=":J23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J23_w3" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J23" to=":J23_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c0" to=":J30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c1" to=":J30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c2" to=":J30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_c3" to=":J30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w0" to=":J30_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w0" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J31_J30" to=":J30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w1" to=":J30_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w1" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0_J30" to=":J30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w2" to=":J30_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w2" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S3_J30" to=":J30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_w3" to=":J30_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J30_w3" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J30" to=":J30_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c0" to=":J31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c1" to=":J31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c2" to=":J31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_c3" to=":J31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w0" to=":J31_c3" fromLane="0" toLane="0" tl="J31" linkIndex="15" dir="s" state="M"/>
    <connection from=":J31_w0" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J31" to=":J31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w1" to=":J31_c0" fromLane="0" toLane="0" tl="J31" linkIndex="12" dir="s" state="M"/>
    <connection from=":J31_w1" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E1_J31" to=":J31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w2" to=":J31_c1" fromLane="0" toLane="0" tl="J31" linkIndex="13" dir="s" state="M"/>
    <connection from=":J31_w2" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J30_J31" to=":J31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_w3" to=":J31_c2" fromLane="0" toLane="0" tl="J31" linkIndex="14" dir="s" state="M"/>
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
