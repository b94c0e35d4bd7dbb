<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=77bc0b50413afddfe09333f28cadd710780d38989fda777759428176d2cb6403 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5 sidewalks.guess crossings.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="110.62,115.52,1195.56,1004.30" origBoundary="110.62,115.52,1195.56,1004.30" projParameter="!"/>

    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1195.56,238.72 1195.56,240.72 1195.56,230.32 1195.56,232.32"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1158.65,519.64 1158.65,521.64 1158.65,511.24 1158.65,513.24"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1175.17,887.50 1175.17,889.50 1175.17,879.10 1175.17,881.10"/>
    </edge>
    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="7.31" length="6.25" shape="230.06,245.00 229.32,242.02 227.97,239.89 227.42,239.53"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.66" shape="230.06,245.00 229.49,240.39 229.18,237.22 229.05,234.04 229.02,229.39"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" disallow="pedestrian" speed="7.86" length="4.39" shape="230.06,245.00 230.14,240.61"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" disallow="pedestrian" speed="7.31" length="4.31" shape="227.42,239.53 226.01,238.62 223.42,238.19"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" disallow="pedestrian" speed="7.86" length="11.19" shape="230.14,240.61 231.66,237.56 234.60,235.86 238.98,235.51"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" disallow="pedestrian" speed="6.33" length="5.40" shape="238.78,238.70 236.06,238.92 234.23,239.98 233.98,240.48"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.37" shape="238.78,238.70 223.42,238.19"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" disallow="pedestrian" speed="8.44" length="4.35" shape="238.78,238.70 234.51,237.89"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" disallow="pedestrian" speed="6.33" length="4.29" shape="233.98,240.48 233.29,241.87 233.23,244.60"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" disallow="pedestrian" speed="8.44" length="10.82" shape="234.51,237.89 231.46,236.07 229.63,233.24 229.02,229.39"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" disallow="pedestrian" speed="7.04" length="6.10" shape="232.22,229.39 232.64,231.91 233.91,233.77 235.04,234.41"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.26" shape="232.22,229.39 232.25,233.92 232.37,237.02 232.68,240.11 233.23,244.60"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" disallow="pedestrian" speed="8.00" length="4.03" shape="232.22,229.39 231.67,233.24 231.60,233.36"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" disallow="pedestrian" speed="7.04" length="4.14" shape="235.04,234.41 236.02,234.97 238.98,235.51"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" disallow="pedestrian" speed="8.00" length="10.17" shape="231.60,233.36 230.02,235.99 227.27,237.64 223.42,238.19"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="223.42,234.99 225.87,234.64 227.62,233.59 227.74,233.39"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.57" shape="223.42,234.99 238.98,235.51"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" disallow="pedestrian" speed="8.67" length="4.22" shape="223.42,234.99 227.26,235.59 227.54,235.76"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="227.74,233.39 228.67,231.84 229.02,229.39"/>
    </edge>
    <edge id=":J00_19" function="internal">
        <lane id=":J00_19_0" index="0" disallow="pedestrian" speed="8.67" length="11.04" shape="227.54,235.76 230.18,237.39 232.17,240.40 233.23,244.60"/>
    </edge>
    <edge id=":J00_c0" function="crossing" crossingEdges="J00_J01 J01_J00">
        <lane id=":J00_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.57,242.42 228.22,243.21" outlineShape="234.82,244.40 228.47,245.20 228.37,245.21 228.47,245.20 228.14,243.55 227.61,242.19 227.02,241.35 227.98,241.23 234.33,240.43 236.43,240.60 236.29,240.63 235.51,241.19 235.01,242.00 234.78,243.07"/>
    </edge>
    <edge id=":J00_c1" function="crossing" crossingEdges="J00_J10 J10_J00">
        <lane id=":J00_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="237.08,233.79 236.68,240.17" outlineShape="239.08,233.91 238.68,240.30 237.35,240.34 236.29,240.63 235.51,241.19 235.01,242.00 234.98,242.14 234.69,240.05 235.09,233.66 235.15,232.63 236.16,233.26 237.47,233.70"/>
    </edge>
    <edge id=":J00_c2" function="crossing" crossingEdges="J00_S0 S0_J00">
        <lane id=":J00_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="227.42,231.39 233.82,231.39" outlineShape="227.32,229.39 233.92,229.39 233.97,230.68 234.40,231.76 235.13,232.62 236.16,233.26 236.54,233.39 223.42,233.39 224.64,233.28 225.64,232.95 226.42,232.39 226.98,231.61 227.31,230.61"/>
    </edge>
    <edge id=":J00_c3" function="crossing" crossingEdges="J00_W0 W0_J00">
        <lane id=":J00_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="225.42,239.79 225.42,233.39" outlineShape="223.42,239.89 223.42,233.29 227.42,229.39 225.42,229.39 223.42,231.39 223.42,233.39 227.42,229.39 227.42,241.92 226.87,241.14 225.93,240.39 224.78,239.94"/>
    </edge>
    <edge id=":J00_w0" function="walkingarea">
        <lane id=":J00_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.38" width="4.00" shape="223.42,239.79 223.42,241.79 226.49,245.45 228.47,245.20 228.14,243.55 227.61,242.19 226.87,241.14 225.93,240.39 224.78,239.94"/>
    </edge>
    <edge id=":J00_w1" function="walkingarea">
        <lane id=":J00_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="234.82,244.40 236.81,244.16 238.55,242.30 238.68,240.30 237.35,240.34 236.29,240.63 235.51,241.19 235.01,242.00 234.78,243.07"/>
    </edge>
    <edge id=":J00_w2" function="walkingarea">
        <lane id=":J00_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.10" width="4.00" shape="239.08,233.91 239.20,231.92 235.82,229.39 233.82,229.39 233.97,230.68 234.40,231.76 235.13,232.62 236.16,233.26 237.47,233.70"/>
    </edge>
    <edge id=":J00_w3" function="walkingarea">
        <lane id=":J00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="227.42,229.39 225.42,229.39 223.42,231.39 223.42,233.39 224.64,233.28 225.64,232.95 226.42,232.39 226.98,231.61 227.31,230.61"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="6.45" length="4.93" shape="270.27,496.60 267.74,496.81 265.92,497.79 265.75,498.07"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.29" shape="270.27,496.60 254.99,496.16"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" disallow="pedestrian" speed="8.89" length="4.01" shape="270.27,496.60 266.35,495.80"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" disallow="pedestrian" speed="6.45" length="4.29" shape="265.75,498.07 264.83,499.54 264.46,502.06"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" disallow="pedestrian" speed="8.89" length="11.26" shape="266.35,495.80 263.38,493.92 261.36,490.96 260.31,486.93"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="7.55" length="10.77" shape="263.49,486.53 264.23,489.40 265.64,491.50 267.72,492.84 270.46,493.40"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.58" shape="263.49,486.53 264.05,491.12 264.34,494.28 264.45,497.44 264.46,502.06"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="7.90" length="15.10" shape="263.49,486.53 263.41,490.74 261.97,493.75 259.16,495.56 254.99,496.16"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" disallow="pedestrian" speed="6.38" length="5.17" shape="254.99,492.96 257.60,492.58 259.36,491.45 259.55,491.06"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.48" shape="254.99,492.96 270.46,493.40"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" disallow="pedestrian" speed="8.20" length="4.59" shape="254.99,492.96 259.14,493.53 259.49,493.73"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="259.55,491.06 260.26,489.57 260.31,486.93"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" disallow="pedestrian" speed="8.20" length="10.40" shape="259.49,493.73 262.10,495.24 263.88,498.08 264.46,502.06"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" disallow="pedestrian" speed="6.75" length="9.82" shape="261.26,502.06 260.88,499.48 259.70,497.63 257.74,496.53 254.99,496.16"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.18" shape="261.26,502.06 261.25,497.55 261.15,494.47 260.86,491.40 260.31,486.93"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" disallow="pedestrian" speed="7.95" length="14.59" shape="261.26,502.06 261.85,498.07 263.57,495.30 266.45,493.74 270.46,493.40"/>
    </edge>
    <edge id=":J01_c0" function="crossing" crossingEdges="J01_J11 J11_J01">
        <lane id=":J01_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="268.56,491.69 268.18,498.08" outlineShape="270.56,491.80 270.18,498.19 268.93,498.23 267.90,498.52 267.10,499.04 266.52,499.81 266.43,500.08 266.19,497.96 266.56,491.57 266.65,490.13 266.77,490.29 267.80,491.07 269.06,491.57"/>
    </edge>
    <edge id=":J01_c1" function="crossing" crossingEdges="J01_J00 J00_J01">
        <lane id=":J01_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="258.97,489.11 265.32,488.32" outlineShape="258.73,487.13 265.08,486.33 265.41,487.93 265.97,489.25 266.67,490.16 265.57,490.30 259.22,491.10 257.10,490.96 257.30,490.89 258.06,490.30 258.55,489.48 258.77,488.42"/>
    </edge>
    <edge id=":J01_c2" function="crossing" crossingEdges="J01_W1 W1_J01">
        <lane id=":J01_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="256.99,497.76 256.99,491.36" outlineShape="254.99,497.76 254.99,491.36 256.28,491.24 257.30,490.89 258.06,490.30 258.55,489.48 258.59,489.28 258.99,491.36 258.99,497.76 258.99,499.46 258.50,498.83 257.59,498.24 256.42,497.88"/>
    </edge>
    <edge id=":J01_c3" function="crossing" crossingEdges="J01_J02 J02_J01">
        <lane id=":J01_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="266.07,500.07 259.67,500.05" outlineShape="266.06,502.07 259.66,502.05 259.54,500.74 259.15,499.67 258.50,498.83 257.59,498.24 259.67,498.05 266.07,498.07 268.17,498.44 267.90,498.52 267.10,499.04 266.52,499.81 266.18,500.82"/>
    </edge>
    <edge id=":J01_w0" function="walkingarea">
        <lane id=":J01_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="266.06,502.07 268.06,502.07 270.06,500.19 270.18,498.19 268.93,498.23 267.90,498.52 267.10,499.04 266.52,499.81 266.18,500.82"/>
    </edge>
    <edge id=":J01_w1" function="walkingarea">
        <lane id=":J01_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.58" width="4.00" shape="270.56,491.80 270.67,489.81 267.06,486.08 265.08,486.33 265.41,487.93 265.97,489.25 266.77,490.29 267.80,491.07 269.06,491.57"/>
    </edge>
    <edge id=":J01_w2" function="walkingarea">
        <lane id=":J01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="258.73,487.13 256.74,487.38 254.99,489.36 254.99,491.36 256.28,491.24 257.30,490.89 258.06,490.30 258.55,489.48 258.77,488.42"/>
    </edge>
    <edge id=":J01_w3" function="walkingarea">
        <lane id=":J01_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.73" width="4.00" shape="254.99,497.76 254.99,499.76 257.66,502.05 259.66,502.05 259.54,500.74 259.15,499.67 258.50,498.83 257.59,498.24 256.42,497.88"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="260.43,876.92 260.08,874.47 259.03,872.72 258.83,872.60"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.03" shape="260.43,876.92 260.45,861.89"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" disallow="pedestrian" speed="8.52" length="4.03" shape="260.43,876.92 261.01,873.08 261.08,872.95"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="258.83,872.60 257.28,871.67 254.83,871.32"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" disallow="pedestrian" speed="8.52" length="10.83" shape="261.08,872.95 262.73,870.19 265.61,868.25 269.63,867.26"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="7.13" length="5.83" shape="269.99,870.44 267.21,871.11 265.22,872.42 264.91,872.92"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.20" shape="269.99,870.44 265.50,870.93 262.43,871.20 259.34,871.30 254.83,871.32"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="7.90" length="4.18" shape="269.99,870.44 265.80,870.31"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" disallow="pedestrian" speed="7.13" length="4.28" shape="264.91,872.92 264.03,874.35 263.63,876.92"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" disallow="pedestrian" speed="7.90" length="10.83" shape="265.80,870.31 262.82,868.84 261.04,866.03 260.45,861.89"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" disallow="pedestrian" speed="6.39" length="5.13" shape="263.65,861.90 264.02,864.49 265.14,866.25 265.51,866.44"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.02" shape="263.65,861.90 263.63,876.92"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" disallow="pedestrian" speed="8.14" length="4.35" shape="263.65,861.90 263.09,866.02 263.00,866.18"/>
    </edge>
    <edge id=":J02_16" function="internal">
        <lane id=":J02_16_0" index="0" disallow="pedestrian" speed="6.39" length="4.29" shape="265.51,866.44 267.01,867.18 269.63,867.26"/>
    </edge>
    <edge id=":J02_17" function="internal">
        <lane id=":J02_17_0" index="0" disallow="pedestrian" speed="8.14" length="10.35" shape="263.00,866.18 261.43,868.96 258.68,870.73 254.83,871.32"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" disallow="pedestrian" speed="6.68" length="5.36" shape="254.83,868.12 257.28,867.73 259.04,866.56 259.40,865.89"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.84" shape="254.83,868.12 259.23,868.10 262.25,868.00 265.25,867.74 269.63,867.26"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" disallow="pedestrian" speed="8.00" length="4.04" shape="254.83,868.12 258.68,868.67 258.81,868.75"/>
    </edge>
    <edge id=":J02_18" function="internal">
        <lane id=":J02_18_0" index="0" disallow="pedestrian" speed="6.68" length="4.20" shape="259.40,865.89 260.09,864.62 260.45,861.89"/>
    </edge>
    <edge id=":J02_19" function="internal">
        <lane id=":J02_19_0" index="0" disallow="pedestrian" speed="8.00" length="10.16" shape="258.81,868.75 261.43,870.32 263.08,873.07 263.63,876.92"/>
    </edge>
    <edge id=":J02_c0" function="crossing" crossingEdges="J02_N0 N0_J02">
        <lane id=":J02_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="265.23,874.92 258.83,874.92" outlineShape="265.23,876.92 258.83,876.92 254.83,872.92 254.83,874.92 256.83,876.92 258.83,876.92 254.83,872.92 267.29,872.92 266.46,873.53 265.78,874.45 265.37,875.58"/>
    </edge>
    <edge id=":J02_c1" function="crossing" crossingEdges="J02_J12 J12_J02">
        <lane id=":J02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="267.47,865.89 268.18,872.25" outlineShape="269.45,865.67 270.16,872.03 268.66,872.32 267.42,872.82 266.46,873.53 266.33,873.71 266.19,872.48 265.48,866.11 265.64,864.00 265.71,864.20 266.29,864.96 267.11,865.46 268.17,865.70"/>
    </edge>
    <edge id=":J02_c2" function="crossing" crossingEdges="J02_J01 J01_J02">
        <lane id=":J02_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="258.84,863.89 265.24,863.90" outlineShape="258.85,861.89 265.25,861.90 265.36,863.18 265.71,864.20 266.29,864.96 267.11,865.46 267.33,865.51 265.24,865.90 258.84,865.89 257.21,865.88 257.84,865.36 258.40,864.46 258.73,863.30"/>
    </edge>
    <edge id=":J02_c3" function="crossing" crossingEdges="J02_W2 W2_J02">
        <lane id=":J02_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="256.83,872.92 256.83,866.52" outlineShape="254.83,872.92 254.83,866.52 256.05,866.39 257.06,866.01 257.84,865.36 258.40,864.46 258.83,866.52 258.83,872.92 258.50,875.03 258.39,874.70 257.83,873.92 257.05,873.36 256.05,873.03"/>
    </edge>
    <edge id=":J02_w0" function="walkingarea">
        <lane id=":J02_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="254.83,872.92 254.83,874.92 256.83,876.92 258.83,876.92 258.72,875.70 258.39,874.70 257.83,873.92 257.05,873.36 256.05,873.03"/>
    </edge>
    <edge id=":J02_w1" function="walkingarea">
        <lane id=":J02_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="265.23,876.92 267.23,876.92 270.39,874.02 270.16,872.03 268.66,872.32 267.42,872.82 266.46,873.53 265.78,874.45 265.37,875.58"/>
    </edge>
    <edge id=":J02_w2" function="walkingarea">
        <lane id=":J02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="269.45,865.67 269.23,863.68 267.25,861.91 265.25,861.90 265.36,863.18 265.71,864.20 266.29,864.96 267.11,865.46 268.17,865.70"/>
    </edge>
    <edge id=":J02_w3" function="walkingarea">
        <lane id=":J02_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.60" width="4.00" shape="258.85,861.89 256.85,861.88 254.83,864.52 254.83,866.52 256.05,866.39 257.06,866.01 257.84,865.36 258.40,864.46 258.73,863.30"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="7.31" length="6.34" shape="472.68,259.85 472.12,256.96 470.85,254.83 470.09,254.32"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.61" shape="472.68,259.85 472.19,244.25"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" disallow="pedestrian" speed="7.88" length="4.53" shape="472.68,259.85 473.03,255.61 473.16,255.37"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" disallow="pedestrian" speed="7.31" length="4.24" shape="470.09,254.32 468.87,253.48 466.17,252.91"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" disallow="pedestrian" speed="7.88" length="10.70" shape="473.16,255.37 474.68,252.69 477.63,251.09 481.88,250.82"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="6.36" length="5.23" shape="481.62,254.01 478.97,254.18 477.12,255.18 476.89,255.59"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.49" shape="481.62,254.01 466.17,252.91"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="8.52" length="4.34" shape="481.62,254.01 477.50,253.12 477.40,253.06"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" disallow="pedestrian" speed="6.36" length="4.29" shape="476.89,255.59 476.09,257.00 475.87,259.66"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" disallow="pedestrian" speed="8.52" length="10.89" shape="477.40,253.06 474.55,251.19 472.78,248.23 472.19,244.25"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" disallow="pedestrian" speed="7.12" length="6.18" shape="475.39,244.25 475.80,246.93 477.01,248.92 477.97,249.53"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.42" shape="475.39,244.25 475.87,259.66"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" disallow="pedestrian" speed="7.94" length="3.94" shape="475.39,244.25 474.83,248.14"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" disallow="pedestrian" speed="7.12" length="4.17" shape="477.97,249.53 479.04,250.22 481.88,250.82"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" disallow="pedestrian" speed="7.94" length="10.70" shape="474.83,248.14 474.81,248.25 473.08,251.03 470.20,252.58 466.17,252.91"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" disallow="pedestrian" speed="6.44" length="4.95" shape="466.37,249.71 468.92,249.51 470.73,248.53 470.91,248.25"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.55" shape="466.37,249.71 481.88,250.82"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" disallow="pedestrian" speed="8.68" length="4.23" shape="466.37,249.71 470.31,250.54 470.48,250.66"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" disallow="pedestrian" speed="6.44" length="4.29" shape="470.91,248.25 471.83,246.77 472.19,244.25"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" disallow="pedestrian" speed="8.68" length="11.06" shape="470.48,250.66 473.21,252.48 475.06,255.52 475.87,259.66"/>
    </edge>
    <edge id=":J10_c0" function="crossing" crossingEdges="J10_J11 J11_J10">
        <lane id=":J10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="477.35,257.56 470.96,257.95" outlineShape="477.47,259.56 471.08,259.95 470.85,258.37 470.38,257.05 469.68,256.03 470.84,255.95 477.23,255.57 479.33,255.85 479.14,255.89 478.35,256.42 477.80,257.21 477.51,258.26"/>
    </edge>
    <edge id=":J10_c1" function="crossing" crossingEdges="J10_J20 J20_J10">
        <lane id=":J10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="480.01,249.07 479.50,255.45" outlineShape="482.01,249.23 481.50,255.61 480.19,255.62 479.14,255.89 478.35,256.42 477.80,257.21 477.75,257.39 477.51,255.29 478.02,248.91 478.12,247.62 478.24,247.78 479.22,248.50 480.47,248.98"/>
    </edge>
    <edge id=":J10_c2" function="crossing" crossingEdges="J10_S1 S1_J10">
        <lane id=":J10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="470.59,246.25 476.99,246.25" outlineShape="470.59,244.25 476.99,244.25 477.13,245.66 477.55,246.83 478.24,247.78 478.88,248.25 476.99,248.25 470.59,248.25 468.49,247.87 468.76,247.80 469.56,247.28 470.13,246.51 470.48,245.50"/>
    </edge>
    <edge id=":J10_c3" function="crossing" crossingEdges="J10_J00 J00_J10">
        <lane id=":J10_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="468.07,254.63 468.47,248.24" outlineShape="466.07,254.50 466.47,248.12 467.73,248.08 468.76,247.80 469.56,247.28 470.13,246.51 470.22,246.25 470.46,248.37 470.06,254.75 469.96,256.43 469.67,256.01 468.71,255.24 467.51,254.74"/>
    </edge>
    <edge id=":J10_w0" function="walkingarea">
        <lane id=":J10_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.37" width="4.00" shape="466.07,254.50 465.95,256.50 469.08,260.07 471.08,259.95 470.85,258.37 470.38,257.05 469.67,256.01 468.71,255.24 467.51,254.74"/>
    </edge>
    <edge id=":J10_w1" function="walkingarea">
        <lane id=":J10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="477.47,259.56 479.46,259.44 481.34,257.60 481.50,255.61 480.19,255.62 479.14,255.89 478.35,256.42 477.80,257.21 477.51,258.26"/>
    </edge>
    <edge id=":J10_w2" function="walkingarea">
        <lane id=":J10_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.17" width="4.00" shape="482.01,249.23 482.17,247.23 478.99,244.25 476.99,244.25 477.13,245.66 477.55,246.83 478.24,247.78 479.22,248.50 480.47,248.98"/>
    </edge>
    <edge id=":J10_w3" function="walkingarea">
        <lane id=":J10_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="470.59,244.25 468.59,244.25 466.59,246.12 466.47,248.12 467.73,248.08 468.76,247.80 469.56,247.28 470.13,246.51 470.48,245.50"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="7.32" length="6.30" shape="488.36,515.34 487.74,512.69 486.38,510.74 485.35,510.14"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.31" shape="488.36,515.34 487.28,500.07"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="7.96" length="4.21" shape="488.36,515.34 488.60,511.36 488.70,511.16"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" disallow="pedestrian" speed="7.32" length="4.16" shape="485.35,510.14 484.27,509.50 481.41,508.96"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" disallow="pedestrian" speed="7.96" length="10.27" shape="488.70,511.16 490.07,508.46 492.77,506.64 496.69,505.91"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="6.46" length="4.88" shape="496.82,509.11 494.34,509.57 492.63,510.72 492.50,510.99"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.43" shape="496.82,509.11 492.25,509.28 489.11,509.32 485.98,509.22 481.41,508.96"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" disallow="pedestrian" speed="8.25" length="4.10" shape="496.82,509.11 492.86,508.68 492.76,508.63"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="492.50,510.99 491.71,512.56 491.55,515.08"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" disallow="pedestrian" speed="8.25" length="10.82" shape="492.76,508.63 489.95,507.04 488.09,504.17 487.28,500.07"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="6.81" length="5.54" shape="490.47,499.88 491.00,502.61 492.22,504.53 492.64,504.77"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.24" shape="490.47,499.88 491.55,515.08"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" disallow="pedestrian" speed="7.90" length="4.20" shape="490.47,499.88 490.12,504.06"/>
    </edge>
    <edge id=":J11_16" function="internal">
        <lane id=":J11_16_0" index="0" disallow="pedestrian" speed="6.81" length="4.30" shape="492.64,504.77 494.11,505.63 496.69,505.91"/>
    </edge>
    <edge id=":J11_17" function="internal">
        <lane id=":J11_17_0" index="0" disallow="pedestrian" speed="7.90" length="10.86" shape="490.12,504.06 488.50,506.97 485.59,508.60 481.41,508.96"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" disallow="pedestrian" speed="6.38" length="5.15" shape="481.60,505.76 484.22,505.54 486.04,504.52 486.25,504.14"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.11" shape="481.60,505.76 486.07,506.02 489.14,506.12 492.21,506.08 496.69,505.91"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" disallow="pedestrian" speed="8.69" length="4.38" shape="481.60,505.76 485.68,506.55 485.87,506.66"/>
    </edge>
    <edge id=":J11_18" function="internal">
        <lane id=":J11_18_0" index="0" disallow="pedestrian" speed="6.38" length="4.29" shape="486.25,504.14 487.06,502.69 487.28,500.07"/>
    </edge>
    <edge id=":J11_19" function="internal">
        <lane id=":J11_19_0" index="0" disallow="pedestrian" speed="8.69" length="10.73" shape="485.87,506.66 488.70,508.36 490.66,511.21 491.55,515.08"/>
    </edge>
    <edge id=":J11_c0" function="crossing" crossingEdges="J11_J12 J12_J11">
        <lane id=":J11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="492.98,512.95 486.60,513.48" outlineShape="493.15,514.95 486.77,515.47 486.67,515.48 486.51,514.05 485.99,512.87 485.22,511.93 484.76,511.62 486.44,511.48 492.82,510.96 494.95,511.14 494.66,511.25 493.92,511.85 493.41,512.67 493.16,513.70"/>
    </edge>
    <edge id=":J11_c1" function="crossing" crossingEdges="J11_J21 J21_J11">
        <lane id=":J11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="494.63,504.40 494.89,510.79" outlineShape="496.62,504.31 496.90,510.81 495.65,510.87 494.66,511.25 493.92,511.85 493.41,512.67 493.34,512.96 492.89,510.87 492.63,504.48 492.70,502.38 493.35,503.27 494.22,503.89 495.31,504.24"/>
    </edge>
    <edge id=":J11_c2" function="crossing" crossingEdges="J11_J10 J10_J11">
        <lane id=":J11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="485.80,502.17 492.19,501.78" outlineShape="485.68,500.17 492.07,499.78 492.27,501.22 492.70,502.38 493.35,503.27 493.92,503.68 492.31,503.77 485.92,504.16 483.82,503.89 484.02,503.83 484.81,503.29 485.35,502.50 485.64,501.46"/>
    </edge>
    <edge id=":J11_c3" function="crossing" crossingEdges="J11_J01 J01_J11">
        <lane id=":J11_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="483.31,510.67 483.69,504.28" outlineShape="481.32,510.56 481.69,504.17 482.98,504.12 484.02,503.83 484.81,503.29 485.35,502.50 485.41,502.29 485.68,504.40 485.31,510.79 485.24,511.96 484.18,511.23 482.88,510.77"/>
    </edge>
    <edge id=":J11_w0" function="walkingarea">
        <lane id=":J11_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.33" width="4.00" shape="481.32,510.56 481.20,512.55 484.78,515.64 486.77,515.47 486.51,514.05 485.99,512.87 485.22,511.93 484.18,511.23 482.88,510.77"/>
    </edge>
    <edge id=":J11_w1" function="walkingarea">
        <lane id=":J11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="493.15,514.95 495.14,514.78 496.97,512.71 496.89,510.71 495.65,510.87 494.66,511.25 493.92,511.85 493.41,512.67 493.16,513.70"/>
    </edge>
    <edge id=":J11_w2" function="walkingarea">
        <lane id=":J11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.78" width="4.00" shape="496.62,504.31 496.54,502.31 494.06,499.66 492.07,499.78 492.27,501.22 492.70,502.38 493.35,503.27 494.22,503.89 495.31,504.24"/>
    </edge>
    <edge id=":J11_w3" function="walkingarea">
        <lane id=":J11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="485.68,500.17 483.68,500.29 481.81,502.17 481.69,504.17 482.98,504.12 484.02,503.83 484.81,503.29 485.35,502.50 485.64,501.46"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="6.39" length="9.41" shape="515.18,849.07 514.81,846.48 513.68,844.72 511.81,843.80 509.19,843.72"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.72" shape="515.18,849.07 514.61,834.36"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="8.00" length="14.85" shape="515.18,849.07 515.76,844.95 517.48,842.08 520.36,840.47 524.39,840.12"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.47" shape="524.19,843.31 521.65,843.54 519.83,844.58 518.74,846.42 518.38,849.07"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.04" shape="524.19,843.31 519.74,843.07 516.68,843.03 513.63,843.24 509.19,843.72"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" disallow="pedestrian" speed="8.54" length="14.53" shape="524.19,843.31 520.26,842.55 517.35,840.81 515.47,838.08 514.61,834.36"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="7.14" length="9.88" shape="517.80,834.10 518.38,836.59 519.68,838.43 521.68,839.60 524.39,840.12"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.98" shape="517.80,834.10 518.38,849.07"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="8.20" length="14.61" shape="517.80,834.10 517.52,837.92 516.00,840.79 513.22,842.73 509.19,843.72"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="6.75" length="9.56" shape="508.84,840.54 511.53,839.89 513.39,838.65 514.42,836.80 514.61,834.36"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.59" shape="508.84,840.54 513.44,840.04 516.60,839.83 519.77,839.86 524.39,840.12"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="7.91" length="15.00" shape="508.84,840.54 513.01,840.67 515.99,842.14 517.78,844.94 518.38,849.07"/>
    </edge>
    <edge id=":J12_c0" function="crossing" crossingEdges="J12_N1 N1_J12">
        <lane id=":J12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="519.98,847.07 513.58,847.07" outlineShape="519.98,849.07 513.58,849.07 513.46,847.79 513.11,846.77 512.53,846.01 511.71,845.52 511.49,845.47 513.58,845.07 519.98,845.07 522.02,845.20 521.81,845.26 521.01,845.83 520.44,846.65 520.09,847.73"/>
    </edge>
    <edge id=":J12_c1" function="crossing" crossingEdges="J12_J22 J22_J12">
        <lane id=":J12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="522.49,838.40 522.10,844.79" outlineShape="524.48,838.52 524.10,844.91 522.84,844.95 521.81,845.26 521.01,845.83 520.44,846.65 520.39,846.79 520.10,844.67 520.49,838.28 520.57,836.92 520.84,837.24 521.81,837.89 523.02,838.31"/>
    </edge>
    <edge id=":J12_c2" function="crossing" crossingEdges="J12_J11 J11_J12">
        <lane id=":J12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="513.18,836.49 519.56,835.96" outlineShape="513.01,834.50 519.39,833.97 519.49,833.96 519.63,835.28 520.11,836.37 520.84,837.24 521.67,837.80 509.35,838.81 510.08,838.68 511.22,838.22 512.09,837.57 512.67,836.74 512.98,835.71"/>
    </edge>
    <edge id=":J12_c3" function="crossing" crossingEdges="J12_J02 J02_J12">
        <lane id=":J12_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="511.36,845.09 510.65,838.73" outlineShape="509.37,845.31 508.66,838.95 508.65,838.85 510.08,838.68 511.22,838.22 512.09,837.57 512.47,837.03 512.64,838.50 513.35,844.86 513.18,846.98 513.11,846.77 512.53,846.01 511.71,845.52 510.66,845.28"/>
    </edge>
    <edge id=":J12_w0" function="walkingarea">
        <lane id=":J12_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="509.37,845.31 509.59,847.30 511.58,849.07 513.58,849.07 513.46,847.79 513.11,846.77 512.53,846.01 511.71,845.52 510.66,845.28"/>
    </edge>
    <edge id=":J12_w1" function="walkingarea">
        <lane id=":J12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="4.00" shape="519.98,849.07 521.98,849.07 523.98,846.90 524.10,844.91 522.84,844.95 521.81,845.26 521.01,845.83 520.44,846.65 520.09,847.73"/>
    </edge>
    <edge id=":J12_w2" function="walkingarea">
        <lane id=":J12_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.00" width="4.00" shape="524.48,838.52 524.60,836.52 521.38,833.81 519.39,833.97 519.63,835.28 520.11,836.37 520.84,837.24 521.81,837.89 523.02,838.31"/>
    </edge>
    <edge id=":J12_w3" function="walkingarea">
        <lane id=":J12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.65" width="4.00" shape="513.01,834.50 511.02,834.66 508.44,836.96 508.66,838.95 510.08,838.68 511.22,838.22 512.09,837.57 512.67,836.74 512.98,835.71"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="7.28" length="5.96" shape="724.98,279.20 724.37,276.67 723.05,274.78 722.14,274.24"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.99" shape="724.98,279.20 724.37,264.22"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="8.17" length="4.28" shape="724.98,279.20 725.24,275.36 725.43,274.98"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" disallow="pedestrian" speed="7.28" length="4.16" shape="722.14,274.24 721.00,273.55 718.23,272.98"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" disallow="pedestrian" speed="8.17" length="10.33" shape="725.43,274.98 726.75,272.48 729.51,270.56 733.53,269.59"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="6.71" length="5.17" shape="733.86,272.78 731.20,273.40 729.36,274.64 729.25,274.82"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.67" shape="733.86,272.78 729.24,273.24 726.06,273.41 722.87,273.32 718.23,272.98"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" disallow="pedestrian" speed="7.91" length="4.27" shape="733.86,272.78 729.71,272.61 729.61,272.56"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" disallow="pedestrian" speed="6.71" length="4.35" shape="729.25,274.82 728.35,276.48 728.17,278.93"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" disallow="pedestrian" speed="7.91" length="10.68" shape="729.61,272.56 726.74,271.13 724.96,268.33 724.37,264.22"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="6.40" length="5.10" shape="727.57,264.22 727.94,266.80 729.06,268.56 729.42,268.74"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" disallow="pedestrian" speed="13.89" length="14.72" shape="727.57,264.22 728.17,278.93"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" disallow="pedestrian" speed="7.96" length="3.95" shape="727.57,264.22 727.02,268.13"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" disallow="pedestrian" speed="6.40" length="4.29" shape="729.42,268.74 730.92,269.49 733.53,269.59"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" disallow="pedestrian" speed="7.96" length="10.93" shape="727.02,268.13 726.99,268.33 725.24,271.16 722.32,272.71 718.23,272.98"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" disallow="pedestrian" speed="6.45" length="5.14" shape="718.49,269.79 721.06,269.61 722.90,268.63 723.15,268.22"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.08" shape="718.49,269.79 722.95,270.12 726.02,270.21 729.08,270.04 733.53,269.59"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" disallow="pedestrian" speed="8.66" length="4.30" shape="718.49,269.79 722.45,270.63 722.67,270.76"/>
    </edge>
    <edge id=":J20_18" function="internal">
        <lane id=":J20_18_0" index="0" disallow="pedestrian" speed="6.45" length="4.27" shape="723.15,268.22 724.00,266.83 724.37,264.22"/>
    </edge>
    <edge id=":J20_19" function="internal">
        <lane id=":J20_19_0" index="0" disallow="pedestrian" speed="8.66" length="10.39" shape="722.67,270.76 725.39,272.43 727.29,275.20 728.17,278.93"/>
    </edge>
    <edge id=":J20_c0" function="crossing" crossingEdges="J20_J21 J21_J20">
        <lane id=":J20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="729.59,276.80 723.21,277.34" outlineShape="729.76,278.79 723.38,279.34 723.13,277.99 722.63,276.86 721.88,275.96 721.21,275.51 723.04,275.35 729.42,274.81 731.58,275.05 730.66,275.71 730.09,276.55 729.79,277.58"/>
    </edge>
    <edge id=":J20_c1" function="crossing" crossingEdges="J20_J30 J30_J20">
        <lane id=":J20_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="731.38,268.21 732.04,274.57" outlineShape="733.37,268.00 734.03,274.37 734.04,274.47 734.03,274.37 732.63,274.62 731.51,275.07 730.66,275.71 730.22,276.36 730.05,274.78 729.39,268.42 729.56,266.30 729.64,266.51 730.22,267.27 731.04,267.78 732.08,268.02"/>
    </edge>
    <edge id=":J20_c2" function="crossing" crossingEdges="J20_S2 S2_J20">
        <lane id=":J20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="722.77,266.22 729.17,266.22" outlineShape="722.77,264.22 729.17,264.22 729.29,265.50 729.64,266.51 730.22,267.27 731.04,267.78 731.26,267.83 729.17,268.22 722.77,268.22 720.70,267.96 720.92,267.90 721.73,267.36 722.31,266.57 722.65,265.53"/>
    </edge>
    <edge id=":J20_c3" function="crossing" crossingEdges="J20_J10 J10_J20">
        <lane id=":J20_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="720.10,274.73 720.61,268.35" outlineShape="718.11,274.57 718.62,268.19 719.89,268.17 720.92,267.90 721.73,267.36 722.31,266.57 722.37,266.39 722.60,268.51 722.09,274.89 722.00,276.10 721.88,275.96 720.87,275.27 719.61,274.81"/>
    </edge>
    <edge id=":J20_w0" function="walkingarea">
        <lane id=":J20_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.18" width="4.00" shape="718.11,274.57 717.95,276.56 721.39,279.51 723.38,279.34 723.13,277.99 722.63,276.86 721.88,275.96 720.87,275.27 719.61,274.81"/>
    </edge>
    <edge id=":J20_w1" function="walkingarea">
        <lane id=":J20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="729.76,278.79 731.75,278.63 734.24,276.36 734.03,274.37 732.63,274.62 731.51,275.07 730.66,275.71 730.09,276.55 729.79,277.58"/>
    </edge>
    <edge id=":J20_w2" function="walkingarea">
        <lane id=":J20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="733.37,268.00 733.16,266.01 731.17,264.22 729.17,264.22 729.29,265.50 729.64,266.51 730.22,267.27 731.04,267.78 732.08,268.02"/>
    </edge>
    <edge id=":J20_w3" function="walkingarea">
        <lane id=":J20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.38" width="4.00" shape="722.77,264.22 720.77,264.22 718.78,266.20 718.62,268.19 719.89,268.17 720.92,267.90 721.73,267.36 722.31,266.57 722.65,265.53"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="6.45" length="4.93" shape="752.48,499.21 749.94,499.40 748.12,500.37 747.94,500.65"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.79" shape="752.48,499.21 748.09,498.93 745.09,498.82 742.08,498.86 737.70,499.03"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="8.65" length="4.21" shape="752.48,499.21 748.56,498.41 748.38,498.30"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" disallow="pedestrian" speed="6.45" length="4.29" shape="747.94,500.65 747.01,502.12 746.62,504.63"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" disallow="pedestrian" speed="8.65" length="10.62" shape="748.38,498.30 745.65,496.58 743.76,493.73 742.88,489.85"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="7.27" length="6.02" shape="746.07,489.58 746.67,492.25 747.98,494.21 748.76,494.70"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.07" shape="746.07,489.58 746.43,494.04 746.61,497.10 746.66,500.16 746.62,504.63"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" disallow="pedestrian" speed="7.97" length="4.14" shape="746.07,489.58 745.83,493.57 745.77,493.70"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" disallow="pedestrian" speed="7.27" length="4.20" shape="748.76,494.70 749.98,495.46 752.69,496.02"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" disallow="pedestrian" speed="7.97" length="10.40" shape="745.77,493.70 744.36,496.48 741.65,498.30 737.70,499.03"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="6.47" length="4.92" shape="737.56,495.83 740.07,495.37 741.79,494.22 741.93,493.95"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.14" shape="737.56,495.83 742.05,495.66 745.13,495.62 748.20,495.73 752.69,496.02"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" disallow="pedestrian" speed="7.96" length="4.16" shape="737.56,495.83 741.56,496.24 741.69,496.31"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" disallow="pedestrian" speed="6.47" length="4.29" shape="741.93,493.95 742.73,492.38 742.88,489.85"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" disallow="pedestrian" speed="7.96" length="10.42" shape="741.69,496.31 744.40,497.84 746.09,500.64 746.62,504.63"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" disallow="pedestrian" speed="6.45" length="4.93" shape="743.42,504.60 743.09,502.07 742.02,500.30 741.75,500.15"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.77" shape="743.42,504.60 743.46,500.22 743.41,497.22 743.24,494.22 742.88,489.85"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" disallow="pedestrian" speed="7.95" length="4.13" shape="743.42,504.60 744.04,500.62 744.09,500.53"/>
    </edge>
    <edge id=":J21_18" function="internal">
        <lane id=":J21_18_0" index="0" disallow="pedestrian" speed="6.45" length="4.29" shape="741.75,500.15 740.22,499.29 737.70,499.03"/>
    </edge>
    <edge id=":J21_19" function="internal">
        <lane id=":J21_19_0" index="0" disallow="pedestrian" speed="7.95" length="10.46" shape="744.09,500.53 745.79,497.86 748.67,496.33 752.69,496.02"/>
    </edge>
    <edge id=":J21_c0" function="crossing" crossingEdges="J21_J31 J31_J21">
        <lane id=":J21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="750.80,494.29 750.38,500.67" outlineShape="752.79,494.42 752.37,500.81 751.12,500.84 750.09,501.11 749.28,501.63 748.70,502.39 748.61,502.66 748.38,500.54 748.80,494.16 748.90,492.70 749.14,493.02 750.12,493.73 751.33,494.19"/>
    </edge>
    <edge id=":J21_c1" function="crossing" crossingEdges="J21_J20 J20_J21">
        <lane id=":J21_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="741.45,491.98 747.83,491.44" outlineShape="741.28,489.99 747.66,489.45 747.91,490.88 748.41,492.07 749.14,493.02 749.53,493.30 748.00,493.43 741.62,493.97 739.49,493.79 739.75,493.69 740.51,493.09 741.02,492.27 741.27,491.24"/>
    </edge>
    <edge id=":J21_c2" function="crossing" crossingEdges="J21_J11 J11_J21">
        <lane id=":J21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="739.76,500.55 739.49,494.15" outlineShape="737.76,500.63 737.50,494.24 737.49,494.14 738.75,494.07 739.75,493.69 740.51,493.09 741.02,492.27 741.09,491.99 741.49,494.07 741.76,500.46 741.48,502.58 741.39,502.31 740.83,501.53 740.04,500.99 739.02,500.69"/>
    </edge>
    <edge id=":J21_c3" function="crossing" crossingEdges="J21_J22 J22_J21">
        <lane id=":J21_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="748.24,502.65 741.84,502.58" outlineShape="748.22,504.65 741.82,504.58 741.72,504.58 741.72,503.33 741.39,502.31 740.83,501.53 740.04,500.99 739.76,500.91 741.86,500.58 748.26,500.65 750.36,501.04 750.09,501.11 749.28,501.63 748.70,502.39 748.35,503.40"/>
    </edge>
    <edge id=":J21_w0" function="walkingarea">
        <lane id=":J21_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="748.22,504.65 750.22,504.67 752.24,502.80 752.37,500.81 751.12,500.84 750.09,501.11 749.28,501.63 748.70,502.39 748.35,503.40"/>
    </edge>
    <edge id=":J21_w1" function="walkingarea">
        <lane id=":J21_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.20" width="4.00" shape="752.79,494.42 752.92,492.42 749.65,489.28 747.66,489.45 747.91,490.88 748.41,492.07 749.14,493.02 750.12,493.73 751.33,494.19"/>
    </edge>
    <edge id=":J21_w2" function="walkingarea">
        <lane id=":J21_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="741.28,489.99 739.29,490.16 737.41,492.24 737.50,494.24 738.75,494.07 739.75,493.69 740.51,493.09 741.02,492.27 741.27,491.24"/>
    </edge>
    <edge id=":J21_w3" function="walkingarea">
        <lane id=":J21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="737.76,500.63 737.85,502.63 739.82,504.56 741.82,504.58 741.72,503.33 741.39,502.31 740.83,501.53 740.04,500.99 739.02,500.69"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="6.95" length="5.72" shape="739.86,862.56 739.49,859.82 738.37,857.82 737.83,857.44"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.20" shape="739.86,862.56 739.94,847.37"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="7.92" length="4.25" shape="739.86,862.56 740.45,858.47 740.51,858.37"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" disallow="pedestrian" speed="6.95" length="4.26" shape="737.83,857.44 736.51,856.54 733.91,856.00"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" disallow="pedestrian" speed="7.92" length="10.62" shape="740.51,858.37 742.22,855.68 745.16,854.18 749.29,853.98"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="6.41" length="9.35" shape="748.99,857.16 746.39,857.29 744.54,858.23 743.43,859.99 743.06,862.56"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.12" shape="748.99,857.16 733.91,856.00"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" disallow="pedestrian" speed="8.45" length="14.95" shape="748.99,857.16 744.99,856.23 742.15,854.29 740.47,851.33 739.94,847.37"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="7.05" length="5.89" shape="743.14,847.40 743.50,850.06 744.64,852.04 745.40,852.56"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.16" shape="743.14,847.40 743.06,862.56"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="7.95" length="4.02" shape="743.14,847.40 742.52,851.37"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" disallow="pedestrian" speed="7.05" length="4.20" shape="745.40,852.56 746.57,853.35 749.29,853.98"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" disallow="pedestrian" speed="7.95" length="10.54" shape="742.52,851.37 740.78,854.12 737.91,855.67 733.91,856.00"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="6.45" length="9.20" shape="734.10,852.80 736.63,852.59 738.45,851.62 739.55,849.88 739.94,847.37"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.23" shape="734.10,852.80 749.29,853.98"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="8.37" length="14.91" shape="734.10,852.80 738.02,853.62 740.82,855.51 742.50,858.49 743.06,862.56"/>
    </edge>
    <edge id=":J22_c0" function="crossing" crossingEdges="J22_N2 N2_J22">
        <lane id=":J22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="744.66,860.56 738.26,860.56" outlineShape="744.66,862.56 738.26,862.56 738.14,861.12 737.77,859.92 737.15,858.97 736.65,858.56 738.26,858.56 744.66,858.56 746.75,858.95 746.52,859.01 745.70,859.51 745.12,860.27 744.78,861.29"/>
    </edge>
    <edge id=":J22_c1" function="crossing" crossingEdges="J22_J32 J32_J22">
        <lane id=":J22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="747.45,852.20 746.85,858.57" outlineShape="749.44,852.38 748.84,858.76 748.83,858.86 748.84,858.76 747.56,858.75 746.52,859.01 745.70,859.51 745.12,860.27 745.05,860.50 744.86,858.38 745.45,852.01 745.60,850.50 745.89,850.92 746.80,851.63 747.99,852.12"/>
    </edge>
    <edge id=":J22_c2" function="crossing" crossingEdges="J22_J21 J21_J22">
        <lane id=":J22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="738.32,849.35 744.72,849.41" outlineShape="738.34,847.35 744.74,847.41 744.85,848.81 745.24,849.98 745.89,850.92 746.55,851.43 744.70,851.41 738.30,851.35 736.20,850.96 736.48,850.89 737.28,850.37 737.86,849.60 738.21,848.60"/>
    </edge>
    <edge id=":J22_c3" function="crossing" crossingEdges="J22_J12 J12_J22">
        <lane id=":J22_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="735.81,857.71 736.20,851.33" outlineShape="733.81,857.59 734.20,851.20 735.45,851.17 736.48,850.89 737.28,850.37 737.86,849.60 737.95,849.32 738.19,851.45 737.81,857.83 737.69,859.80 737.15,858.97 736.28,858.26 735.17,857.81"/>
    </edge>
    <edge id=":J22_w0" function="walkingarea">
        <lane id=":J22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.92" width="4.00" shape="733.81,857.59 733.69,859.59 736.26,862.56 738.26,862.56 738.14,861.12 737.77,859.92 737.15,858.97 736.28,858.26 735.17,857.81"/>
    </edge>
    <edge id=":J22_w1" function="walkingarea">
        <lane id=":J22_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="744.66,862.56 746.66,862.56 748.65,860.75 748.84,858.76 747.56,858.75 746.52,859.01 745.70,859.51 745.12,860.27 744.78,861.29"/>
    </edge>
    <edge id=":J22_w2" function="walkingarea">
        <lane id=":J22_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.02" width="4.00" shape="749.44,852.38 749.62,850.39 746.74,847.44 744.74,847.41 744.85,848.81 745.24,849.98 745.89,850.92 746.80,851.63 747.99,852.12"/>
    </edge>
    <edge id=":J22_w3" function="walkingarea">
        <lane id=":J22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="738.34,847.35 736.34,847.33 734.32,849.21 734.20,851.20 735.45,851.17 736.48,850.89 737.28,850.37 737.86,849.60 738.21,848.60"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" disallow="pedestrian" speed="7.42" length="10.86" shape="1082.76,237.12 1080.17,237.57 1078.18,238.90 1076.80,241.13 1076.03,244.24"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.61" shape="1082.76,237.12 1078.13,237.14 1074.96,237.26 1071.79,237.52 1067.18,238.00"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="1082.76,237.12 1078.91,236.57 1076.16,234.92 1074.51,232.17 1073.96,228.32"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="1077.16,228.32 1077.51,230.77 1078.56,232.52 1080.31,233.57 1082.76,233.92"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.99" shape="1077.16,228.32 1077.13,233.06 1076.98,236.31 1076.64,239.54 1076.03,244.24"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" disallow="pedestrian" speed="8.67" length="15.50" shape="1077.16,228.32 1076.54,232.17 1074.67,235.06 1071.55,237.01 1067.18,238.00"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" disallow="pedestrian" speed="7.30" length="10.72" shape="1066.85,234.82 1069.96,234.14 1072.18,232.82 1073.52,230.89 1073.96,228.32"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.95" shape="1066.85,234.82 1071.56,234.33 1074.79,234.06 1078.03,233.94 1082.76,233.92"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" disallow="pedestrian" speed="7.83" length="15.97" shape="1066.85,234.82 1071.38,235.00 1074.42,236.63 1075.97,239.71 1076.03,244.24"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" disallow="pedestrian" speed="6.29" length="9.87" shape="1072.85,243.83 1072.82,241.02 1071.86,239.12 1069.99,238.11 1067.18,238.00"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.57" shape="1072.85,243.83 1073.45,239.25 1073.79,236.10 1073.93,232.94 1073.96,228.32"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" disallow="pedestrian" speed="8.77" length="15.54" shape="1072.85,243.83 1073.96,239.49 1075.98,236.40 1078.91,234.54 1082.76,233.92"/>
    </edge>
    <edge id=":J30_c0" function="crossing" crossingEdges="J30_E0 E0_J30">
        <lane id=":J30_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1080.76,232.32 1080.76,238.72" outlineShape="1082.76,232.22 1082.76,238.82 1081.40,238.88 1080.24,239.36 1079.28,240.15 1078.76,240.91 1078.76,228.32 1078.87,229.54 1079.20,230.54 1079.76,231.32 1080.54,231.88 1081.54,232.21"/>
    </edge>
    <edge id=":J30_c1" function="crossing" crossingEdges="J30_S3 S3_J30">
        <lane id=":J30_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1072.36,230.32 1078.76,230.32" outlineShape="1072.26,228.32 1078.86,228.32 1078.87,229.54 1079.20,230.54 1079.76,231.32 1080.54,231.88 1080.87,231.99 1078.76,232.32 1072.36,232.32 1070.25,232.15 1070.94,231.71 1071.73,230.78 1072.20,229.66"/>
    </edge>
    <edge id=":J30_c2" function="crossing" crossingEdges="J30_J20 J20_J30">
        <lane id=":J30_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1069.34,239.39 1068.67,233.02" outlineShape="1067.36,239.69 1066.69,233.23 1068.42,232.93 1069.84,232.42 1070.57,231.94 1070.66,232.81 1071.33,239.18 1071.11,241.26 1070.58,240.36 1069.79,239.83 1068.71,239.58"/>
    </edge>
    <edge id=":J30_c3" function="crossing" crossingEdges="J30_J31 J31_J30">
        <lane id=":J30_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1077.87,242.47 1071.53,241.64" outlineShape="1077.61,244.45 1071.27,243.62 1071.32,242.26 1071.10,241.17 1070.58,240.36 1069.79,239.83 1071.79,239.65 1078.13,240.49 1078.98,240.60 1078.52,241.27 1077.97,242.70"/>
    </edge>
    <edge id=":J30_w0" function="walkingarea">
        <lane id=":J30_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.58" width="4.00" shape="1077.61,244.45 1079.60,244.71 1082.76,240.72 1082.76,238.72 1081.40,238.88 1080.24,239.36 1079.28,240.15 1078.52,241.27 1077.97,242.70"/>
    </edge>
    <edge id=":J30_w1" function="walkingarea">
        <lane id=":J30_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1082.76,232.32 1082.76,230.32 1080.76,228.32 1078.76,228.32 1078.87,229.54 1079.20,230.54 1079.76,231.32 1080.54,231.88 1081.54,232.21"/>
    </edge>
    <edge id=":J30_w2" function="walkingarea">
        <lane id=":J30_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.45" width="4.00" shape="1072.36,228.32 1070.36,228.32 1066.48,231.24 1066.69,233.23 1068.42,232.93 1069.84,232.42 1070.94,231.71 1071.73,230.78 1072.20,229.66"/>
    </edge>
    <edge id=":J30_w3" function="walkingarea">
        <lane id=":J30_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="1067.35,239.59 1067.56,241.58 1069.29,243.36 1071.27,243.62 1071.32,242.26 1071.10,241.17 1070.58,240.36 1069.79,239.83 1068.71,239.58"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" disallow="pedestrian" speed="6.93" length="5.21" shape="1037.39,523.94 1036.93,521.30 1035.83,519.35 1035.59,519.19"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.63" shape="1037.39,523.94 1037.21,519.31 1037.23,516.14 1037.51,512.97 1038.10,508.37"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" disallow="pedestrian" speed="8.06" length="4.11" shape="1037.39,523.94 1037.81,519.96 1037.86,519.87"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" disallow="pedestrian" speed="6.93" length="4.30" shape="1035.59,519.19 1034.08,518.12 1031.69,517.59"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" disallow="pedestrian" speed="8.06" length="10.79" shape="1037.86,519.87 1039.48,517.12 1042.40,515.41 1046.58,514.84"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" disallow="pedestrian" speed="6.58" length="5.24" shape="1046.58,518.04 1043.86,518.40 1041.95,519.48 1041.79,519.74"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.90" shape="1046.58,518.04 1031.69,517.59"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" disallow="pedestrian" speed="7.89" length="4.52" shape="1046.58,518.04 1042.39,517.44 1042.15,517.28"/>
    </edge>
    <edge id=":J31_14" function="internal">
        <lane id=":J31_14_0" index="0" disallow="pedestrian" speed="6.58" length="4.33" shape="1041.79,519.74 1040.86,521.28 1040.58,523.80"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" disallow="pedestrian" speed="7.89" length="10.63" shape="1042.15,517.28 1039.58,515.62 1038.15,512.60 1038.10,508.37"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" disallow="pedestrian" speed="6.37" length="5.19" shape="1041.27,508.79 1041.30,511.44 1042.20,513.33 1042.58,513.57"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.06" shape="1041.27,508.79 1040.70,513.22 1040.43,516.27 1040.41,519.33 1040.58,523.80"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" disallow="pedestrian" speed="8.31" length="4.45" shape="1041.27,508.79 1040.21,512.84 1040.06,513.05"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" disallow="pedestrian" speed="6.37" length="4.29" shape="1042.58,513.57 1043.96,514.46 1046.58,514.84"/>
    </edge>
    <edge id=":J31_17" function="internal">
        <lane id=":J31_17_0" index="0" disallow="pedestrian" speed="8.31" length="10.17" shape="1040.06,513.05 1038.26,515.66 1035.42,517.24 1031.69,517.59"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" disallow="pedestrian" speed="6.88" length="5.55" shape="1031.90,514.39 1034.30,514.15 1036.13,513.06 1036.68,512.22"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" disallow="pedestrian" speed="13.89" length="14.69" shape="1031.90,514.39 1046.58,514.84"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" disallow="pedestrian" speed="8.36" length="3.74" shape="1031.90,514.39 1035.55,515.18"/>
    </edge>
    <edge id=":J31_18" function="internal">
        <lane id=":J31_18_0" index="0" disallow="pedestrian" speed="6.88" length="4.15" shape="1036.68,512.22 1037.39,511.14 1038.10,508.37"/>
    </edge>
    <edge id=":J31_19" function="internal">
        <lane id=":J31_19_0" index="0" disallow="pedestrian" speed="8.36" length="10.53" shape="1035.55,515.18 1038.21,517.02 1039.89,519.89 1040.58,523.80"/>
    </edge>
    <edge id=":J31_c0" function="crossing" crossingEdges="J31_J32 J32_J31">
        <lane id=":J31_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1042.09,521.73 1035.70,522.02" outlineShape="1042.18,523.73 1035.79,524.01 1035.61,522.61 1035.23,521.45 1034.63,520.52 1034.12,520.09 1035.61,520.02 1042.00,519.73 1044.13,520.07 1043.19,520.66 1042.59,521.46 1042.25,522.48"/>
    </edge>
    <edge id=":J31_c1" function="crossing" crossingEdges="J31_E1 E1_J31">
        <lane id=":J31_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1044.58,513.24 1044.58,519.64" outlineShape="1046.58,513.24 1046.58,519.64 1045.18,519.75 1044.05,520.09 1043.19,520.66 1042.59,521.46 1042.58,519.64 1042.58,513.24 1042.98,511.16 1043.02,511.35 1043.51,512.18 1044.26,512.77 1045.29,513.12"/>
    </edge>
    <edge id=":J31_c2" function="crossing" crossingEdges="J31_J30 J30_J31">
        <lane id=":J31_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1036.25,510.15 1042.59,510.98" outlineShape="1036.51,508.16 1042.86,509.00 1042.80,510.29 1043.02,511.35 1043.51,512.18 1044.26,512.77 1044.45,512.83 1042.33,512.96 1035.99,512.13 1034.79,511.97 1035.06,511.76 1035.72,510.85 1036.21,509.65"/>
    </edge>
    <edge id=":J31_c3" function="crossing" crossingEdges="J31_J21 J21_J31">
        <lane id=":J31_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1033.58,519.31 1034.00,512.93" outlineShape="1031.58,519.18 1032.00,512.80 1033.20,512.74 1034.22,512.39 1035.06,511.76 1035.72,510.85 1036.21,509.65 1035.41,521.98 1035.23,521.45 1034.63,520.52 1033.83,519.84 1032.81,519.39"/>
    </edge>
    <edge id=":J31_w0" function="walkingarea">
        <lane id=":J31_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="4.00" shape="1031.58,519.18 1031.45,521.18 1033.79,524.10 1035.79,524.01 1035.61,522.61 1035.23,521.45 1034.63,520.52 1033.83,519.84 1032.81,519.39"/>
    </edge>
    <edge id=":J31_w1" function="walkingarea">
        <lane id=":J31_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="1042.18,523.73 1044.18,523.64 1046.58,521.64 1046.58,519.64 1045.18,519.75 1044.05,520.09 1043.19,520.66 1042.59,521.46 1042.25,522.48"/>
    </edge>
    <edge id=":J31_w2" function="walkingarea">
        <lane id=":J31_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="1046.58,513.24 1046.58,511.24 1044.84,509.26 1042.86,509.00 1042.80,510.29 1043.02,511.35 1043.51,512.18 1044.26,512.77 1045.29,513.12"/>
    </edge>
    <edge id=":J31_w3" function="walkingarea">
        <lane id=":J31_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.80" width="4.00" shape="1036.51,508.16 1034.53,507.90 1032.13,510.80 1032.00,512.80 1033.20,512.74 1034.22,512.39 1035.06,511.76 1035.72,510.85 1036.21,509.65"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" disallow="pedestrian" speed="7.09" length="5.99" shape="1053.57,891.50 1053.16,888.95 1051.95,887.04 1050.98,886.43"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.10" shape="1053.57,891.50 1053.21,876.40"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" disallow="pedestrian" speed="8.00" length="3.89" shape="1053.57,891.50 1054.12,887.65"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" disallow="pedestrian" speed="7.09" length="4.15" shape="1050.98,886.43 1049.92,885.77 1047.08,885.15"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" disallow="pedestrian" speed="8.00" length="10.30" shape="1054.12,887.65 1055.77,884.90 1058.52,883.25 1062.37,882.70"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" disallow="pedestrian" speed="6.51" length="4.75" shape="1062.37,885.90 1059.92,886.25 1058.17,887.30 1058.05,887.50"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.32" shape="1062.37,885.90 1057.82,885.88 1054.71,885.79 1051.61,885.57 1047.08,885.15"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" disallow="pedestrian" speed="8.32" length="4.00" shape="1062.37,885.90 1058.52,885.31 1058.43,885.25"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.28" shape="1058.05,887.50 1057.12,889.05 1056.77,891.50"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" disallow="pedestrian" speed="8.32" length="10.89" shape="1058.43,885.25 1055.72,883.53 1053.95,880.56 1053.21,876.40"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" disallow="pedestrian" speed="6.89" length="5.57" shape="1056.41,876.26 1056.89,879.08 1058.05,881.09 1058.37,881.31"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.24" shape="1056.41,876.26 1056.77,891.50"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" disallow="pedestrian" speed="7.89" length="4.46" shape="1056.41,876.26 1055.99,880.49 1055.89,880.67"/>
    </edge>
    <edge id=":J32_16" function="internal">
        <lane id=":J32_16_0" index="0" disallow="pedestrian" speed="6.89" length="4.33" shape="1058.37,881.31 1059.87,882.30 1062.37,882.70"/>
    </edge>
    <edge id=":J32_17" function="internal">
        <lane id=":J32_17_0" index="0" disallow="pedestrian" speed="7.89" length="10.75" shape="1055.89,880.67 1054.30,883.38 1051.33,884.94 1047.08,885.15"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" disallow="pedestrian" speed="6.37" length="5.22" shape="1047.38,881.96 1050.04,881.83 1051.89,880.86 1052.13,880.46"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.02" shape="1047.38,881.96 1051.82,882.37 1054.86,882.59 1057.91,882.68 1062.37,882.70"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" disallow="pedestrian" speed="8.49" length="4.45" shape="1047.38,881.96 1051.49,882.89 1051.69,883.02"/>
    </edge>
    <edge id=":J32_18" function="internal">
        <lane id=":J32_18_0" index="0" disallow="pedestrian" speed="6.37" length="4.29" shape="1052.13,880.46 1052.95,879.05 1053.21,876.40"/>
    </edge>
    <edge id=":J32_19" function="internal">
        <lane id=":J32_19_0" index="0" disallow="pedestrian" speed="8.49" length="10.51" shape="1051.69,883.02 1054.42,884.79 1056.18,887.66 1056.77,891.50"/>
    </edge>
    <edge id=":J32_c0" function="crossing" crossingEdges="J32_N3 N3_J32">
        <lane id=":J32_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1058.37,889.50 1051.97,889.50" outlineShape="1058.47,891.50 1051.87,891.50 1051.83,890.18 1051.41,889.07 1050.71,888.17 1049.90,887.60 1051.97,887.50 1058.37,887.50 1060.48,887.83 1060.15,887.94 1059.37,888.50 1058.81,889.28 1058.48,890.28"/>
    </edge>
    <edge id=":J32_c1" function="crossing" crossingEdges="J32_E2 E2_J32">
        <lane id=":J32_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1060.37,881.10 1060.37,887.50" outlineShape="1062.37,881.10 1062.37,887.50 1058.37,891.50 1060.37,891.50 1062.37,889.50 1062.37,887.50 1058.37,891.50 1058.37,878.24 1058.59,878.92 1059.21,879.87 1060.05,880.55 1061.10,880.96"/>
    </edge>
    <edge id=":J32_c2" function="crossing" crossingEdges="J32_J31 J31_J32">
        <lane id=":J32_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1051.71,878.47 1058.10,878.19" outlineShape="1051.62,876.48 1058.01,876.19 1058.19,877.69 1058.59,878.92 1059.21,879.87 1059.52,880.13 1058.19,880.19 1051.79,880.47 1049.70,880.16 1049.88,880.11 1050.69,879.60 1051.25,878.82 1051.56,877.78"/>
    </edge>
    <edge id=":J32_c3" function="crossing" crossingEdges="J32_J22 J22_J32">
        <lane id=":J32_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="1048.92,886.93 1049.52,880.56" outlineShape="1046.92,886.84 1047.53,880.37 1048.83,880.37 1049.88,880.11 1050.69,879.60 1051.25,878.82 1051.30,878.63 1051.51,880.74 1050.91,887.11 1050.80,888.29 1050.71,888.17 1049.73,887.48 1048.47,887.00"/>
    </edge>
    <edge id=":J32_w0" function="walkingarea">
        <lane id=":J32_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="1046.93,886.74 1046.74,888.73 1049.97,891.50 1051.97,891.50 1051.83,890.18 1051.41,889.07 1050.71,888.17 1049.73,887.48 1048.47,887.00"/>
    </edge>
    <edge id=":J32_w1" function="walkingarea">
        <lane id=":J32_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="1058.37,891.50 1060.37,891.50 1062.37,889.50 1062.37,887.50 1061.15,887.61 1060.15,887.94 1059.37,888.50 1058.81,889.28 1058.48,890.28"/>
    </edge>
    <edge id=":J32_w2" function="walkingarea">
        <lane id=":J32_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.86" width="4.00" shape="1062.37,881.10 1062.37,879.10 1060.01,876.10 1058.01,876.19 1058.19,877.69 1058.59,878.92 1059.21,879.87 1060.05,880.55 1061.10,880.96"/>
    </edge>
    <edge id=":J32_w3" function="walkingarea">
        <lane id=":J32_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="1051.62,876.48 1049.62,876.57 1047.72,878.38 1047.53,880.37 1048.83,880.37 1049.88,880.11 1050.69,879.60 1051.25,878.82 1051.56,877.78"/>
    </edge>
    <edge id=":N0_w0" function="walkingarea">
        <lane id=":N0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="258.83,989.72 256.83,989.72 267.23,989.72 265.23,989.72"/>
    </edge>
    <edge id=":N1_w0" function="walkingarea">
        <lane id=":N1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="513.58,961.26 511.58,961.26 521.98,961.26 519.98,961.26"/>
    </edge>
    <edge id=":N2_w0" function="walkingarea">
        <lane id=":N2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="738.26,974.85 736.26,974.85 746.66,974.85 744.66,974.85"/>
    </edge>
    <edge id=":N3_w0" function="walkingarea">
        <lane id=":N3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1051.97,1004.30 1049.97,1004.30 1060.37,1004.30 1058.37,1004.30"/>
    </edge>
    <edge id=":S0_w0" function="walkingarea">
        <lane id=":S0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="233.82,116.59 235.82,116.59 225.42,116.59 227.42,116.59"/>
    </edge>
    <edge id=":S1_w0" function="walkingarea">
        <lane id=":S1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="476.99,131.78 478.99,131.78 468.59,131.78 470.59,131.78"/>
    </edge>
    <edge id=":S2_w0" function="walkingarea">
        <lane id=":S2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="729.17,151.99 731.17,151.99 720.77,151.99 722.77,151.99"/>
    </edge>
    <edge id=":S3_w0" function="walkingarea">
        <lane id=":S3_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1078.76,115.52 1080.76,115.52 1070.36,115.52 1072.36,115.52"/>
    </edge>
    <edge id=":W0_w0" function="walkingarea">
        <lane id=":W0_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="110.62,233.39 110.62,231.39 110.62,241.79 110.62,239.79"/>
    </edge>
    <edge id=":W1_w0" function="walkingarea">
        <lane id=":W1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="142.88,491.36 142.88,489.36 142.88,499.76 142.88,497.76"/>
    </edge>
    <edge id=":W2_w0" function="walkingarea">
        <lane id=":W2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="142.03,866.52 142.03,864.52 142.03,874.92 142.03,872.92"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="2">
        <lane id="E0_J30_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1195.56,239.72 1082.76,239.72"/>
        <lane id="E0_J30_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1195.56,237.12 1082.76,237.12"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="3">
        <lane id="E1_J31_0" index="0" allow="pedestrian" speed="13.89" length="112.07" width="2.00" shape="1158.65,520.64 1046.58,520.64"/>
        <lane id="E1_J31_1" index="1" disallow="pedestrian" speed="13.89" length="112.07" shape="1158.65,518.04 1046.58,518.04"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="1">
        <lane id="E2_J32_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1175.17,888.50 1062.37,888.50"/>
        <lane id="E2_J32_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1175.17,885.90 1062.37,885.90"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2">
        <lane id="J00_J01_0" index="0" allow="pedestrian" speed="13.89" length="243.81" width="2.00" shape="235.81,244.28 266.07,486.21"/>
        <lane id="J00_J01_1" index="1" disallow="pedestrian" speed="13.89" length="243.81" shape="233.23,244.60 263.49,486.53"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2">
        <lane id="J00_J10_0" index="0" allow="pedestrian" speed="13.89" length="227.83" width="2.00" shape="239.14,232.91 466.53,247.12"/>
        <lane id="J00_J10_1" index="1" disallow="pedestrian" speed="13.89" length="227.83" shape="238.98,235.51 466.37,249.71"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="2">
        <lane id="J00_S0_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="226.42,229.39 226.42,116.59"/>
        <lane id="J00_S0_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="229.02,229.39 229.02,116.59"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="2">
        <lane id="J00_W0_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="223.42,240.79 110.62,240.79"/>
        <lane id="J00_W0_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="223.42,238.19 110.62,238.19"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="2">
        <lane id="J01_J00_0" index="0" allow="pedestrian" speed="13.89" length="243.81" width="2.00" shape="257.73,487.25 227.48,245.32"/>
        <lane id="J01_J00_1" index="1" disallow="pedestrian" speed="13.89" length="243.81" shape="260.31,486.93 230.06,245.00"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2">
        <lane id="J01_J02_0" index="0" allow="pedestrian" speed="13.89" length="359.83" width="2.00" shape="267.06,502.07 266.25,861.90"/>
        <lane id="J01_J02_1" index="1" disallow="pedestrian" speed="13.89" length="359.83" shape="264.46,502.06 263.65,861.90"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" allow="pedestrian" speed="13.89" length="211.50" width="2.00" shape="270.61,490.81 481.75,503.17"/>
        <lane id="J01_J11_1" index="1" disallow="pedestrian" speed="13.89" length="211.50" shape="270.46,493.40 481.60,505.76"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="3">
        <lane id="J01_W1_0" index="0" allow="pedestrian" speed="13.89" length="112.11" width="2.00" shape="254.99,498.76 142.88,498.76"/>
        <lane id="J01_W1_1" index="1" disallow="pedestrian" speed="13.89" length="112.11" shape="254.99,496.16 142.88,496.16"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="2">
        <lane id="J02_J01_0" index="0" allow="pedestrian" speed="13.89" length="359.83" width="2.00" shape="257.85,861.88 258.66,502.05"/>
        <lane id="J02_J01_1" index="1" disallow="pedestrian" speed="13.89" length="359.83" shape="260.45,861.89 261.26,502.06"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="1">
        <lane id="J02_J12_0" index="0" allow="pedestrian" speed="13.89" length="240.69" width="2.00" shape="269.34,864.68 508.55,837.95"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="240.69" shape="269.63,867.26 508.84,840.54"/>
    </edge>
    <edge id="J02_N0" from="J02" to="N0" priority="2">
        <lane id="J02_N0_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="266.23,876.92 266.23,989.72"/>
        <lane id="J02_N0_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="263.63,876.92 263.63,989.72"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="1">
        <lane id="J02_W2_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="254.83,873.92 142.03,873.92"/>
        <lane id="J02_W2_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="254.83,871.32 142.03,871.32"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="2">
        <lane id="J10_J00_0" index="0" allow="pedestrian" speed="13.89" length="227.83" width="2.00" shape="466.01,255.50 238.62,241.30"/>
        <lane id="J10_J00_1" index="1" disallow="pedestrian" speed="13.89" length="227.83" shape="466.17,252.91 238.78,238.70"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2">
        <lane id="J10_J11_0" index="0" allow="pedestrian" speed="13.89" length="240.66" width="2.00" shape="478.47,259.50 493.07,499.72"/>
        <lane id="J10_J11_1" index="1" disallow="pedestrian" speed="13.89" length="240.66" shape="475.87,259.66 490.47,499.88"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2">
        <lane id="J10_J20_0" index="0" allow="pedestrian" speed="13.89" length="237.37" width="2.00" shape="482.09,248.23 718.70,267.19"/>
        <lane id="J10_J20_1" index="1" disallow="pedestrian" speed="13.89" length="237.37" shape="481.88,250.82 718.49,269.79"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="2">
        <lane id="J10_S1_0" index="0" allow="pedestrian" speed="13.89" length="112.47" width="2.00" shape="469.59,244.25 469.59,131.78"/>
        <lane id="J10_S1_1" index="1" disallow="pedestrian" speed="13.89" length="112.47" shape="472.19,244.25 472.19,131.78"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="3">
        <lane id="J11_J01_0" index="0" allow="pedestrian" speed="13.89" length="211.50" width="2.00" shape="481.26,511.55 270.12,499.19"/>
        <lane id="J11_J01_1" index="1" disallow="pedestrian" speed="13.89" length="211.50" shape="481.41,508.96 270.27,496.60"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="2">
        <lane id="J11_J10_0" index="0" allow="pedestrian" speed="13.89" length="240.66" width="2.00" shape="484.68,500.23 470.08,260.01"/>
        <lane id="J11_J10_1" index="1" disallow="pedestrian" speed="13.89" length="240.66" shape="487.28,500.07 472.68,259.85"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2">
        <lane id="J11_J12_0" index="0" allow="pedestrian" speed="13.89" length="320.10" width="2.00" shape="494.14,514.86 520.39,833.89"/>
        <lane id="J11_J12_1" index="1" disallow="pedestrian" speed="13.89" length="320.10" shape="491.55,515.08 517.80,834.10"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" allow="pedestrian" speed="13.89" length="241.08" width="2.00" shape="496.58,503.31 737.45,493.24"/>
        <lane id="J11_J21_1" index="1" disallow="pedestrian" speed="13.89" length="241.08" shape="496.69,505.91 737.56,495.83"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="1">
        <lane id="J12_J02_0" index="0" allow="pedestrian" speed="13.89" length="240.69" width="2.00" shape="509.48,846.30 270.27,873.03"/>
        <lane id="J12_J02_1" index="1" disallow="pedestrian" speed="13.89" length="240.69" shape="509.19,843.72 269.99,870.44"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="2">
        <lane id="J12_J11_0" index="0" allow="pedestrian" speed="13.89" length="320.10" width="2.00" shape="512.02,834.58 485.77,515.55"/>
        <lane id="J12_J11_1" index="1" disallow="pedestrian" speed="13.89" length="320.10" shape="514.61,834.36 488.36,515.34"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="1">
        <lane id="J12_J22_0" index="0" allow="pedestrian" speed="13.89" length="210.10" width="2.00" shape="524.54,837.52 734.26,850.21"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="210.10" shape="524.39,840.12 734.10,852.80"/>
    </edge>
    <edge id="J12_N1" from="J12" to="N1" priority="2">
        <lane id="J12_N1_0" index="0" allow="pedestrian" speed="13.89" length="112.19" width="2.00" shape="520.98,849.07 520.98,961.26"/>
        <lane id="J12_N1_1" index="1" disallow="pedestrian" speed="13.89" length="112.19" shape="518.38,849.07 518.38,961.26"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="2">
        <lane id="J20_J10_0" index="0" allow="pedestrian" speed="13.89" length="237.37" width="2.00" shape="718.03,275.57 481.42,256.60"/>
        <lane id="J20_J10_1" index="1" disallow="pedestrian" speed="13.89" length="237.37" shape="718.23,272.98 481.62,254.01"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="3">
        <lane id="J20_J21_0" index="0" allow="pedestrian" speed="13.89" length="211.41" width="2.00" shape="730.76,278.71 748.66,489.36"/>
        <lane id="J20_J21_1" index="1" disallow="pedestrian" speed="13.89" length="211.41" shape="728.17,278.93 746.07,489.58"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="2">
        <lane id="J20_J30_0" index="0" allow="pedestrian" speed="13.89" length="335.13" width="2.00" shape="733.26,267.01 1066.58,232.23"/>
        <lane id="J20_J30_1" index="1" disallow="pedestrian" speed="13.89" length="335.13" shape="733.53,269.59 1066.85,234.82"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="3">
        <lane id="J20_S2_0" index="0" allow="pedestrian" speed="13.89" length="112.23" width="2.00" shape="721.77,264.22 721.77,151.99"/>
        <lane id="J20_S2_1" index="1" disallow="pedestrian" speed="13.89" length="112.23" shape="724.37,264.22 724.37,151.99"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="3">
        <lane id="J21_J11_0" index="0" allow="pedestrian" speed="13.89" length="241.08" width="2.00" shape="737.80,501.63 496.93,511.71"/>
        <lane id="J21_J11_1" index="1" disallow="pedestrian" speed="13.89" length="241.08" shape="737.70,499.03 496.82,509.11"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="3">
        <lane id="J21_J20_0" index="0" allow="pedestrian" speed="13.89" length="211.41" width="2.00" shape="740.29,490.07 722.39,279.42"/>
        <lane id="J21_J20_1" index="1" disallow="pedestrian" speed="13.89" length="211.41" shape="742.88,489.85 724.98,279.20"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="3">
        <lane id="J21_J22_0" index="0" allow="pedestrian" speed="13.89" length="342.78" width="2.00" shape="749.22,504.66 745.74,847.43"/>
        <lane id="J21_J22_1" index="1" disallow="pedestrian" speed="13.89" length="342.78" shape="746.62,504.63 743.14,847.40"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="3">
        <lane id="J21_J31_0" index="0" allow="pedestrian" speed="13.89" length="279.82" width="2.00" shape="752.86,493.42 1032.07,511.80"/>
        <lane id="J21_J31_1" index="1" disallow="pedestrian" speed="13.89" length="279.82" shape="752.69,496.02 1031.90,514.39"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="1">
        <lane id="J22_J12_0" index="0" allow="pedestrian" speed="13.89" length="210.10" width="2.00" shape="733.75,858.59 524.04,845.91"/>
        <lane id="J22_J12_1" index="1" disallow="pedestrian" speed="13.89" length="210.10" shape="733.91,856.00 524.19,843.31"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="3">
        <lane id="J22_J21_0" index="0" allow="pedestrian" speed="13.89" length="342.78" width="2.00" shape="737.34,847.34 740.82,504.57"/>
        <lane id="J22_J21_1" index="1" disallow="pedestrian" speed="13.89" length="342.78" shape="739.94,847.37 743.42,504.60"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="1">
        <lane id="J22_J32_0" index="0" allow="pedestrian" speed="13.89" length="299.40" width="2.00" shape="749.53,851.39 1047.62,879.37"/>
        <lane id="J22_J32_1" index="1" disallow="pedestrian" speed="13.89" length="299.40" shape="749.29,853.98 1047.38,881.96"/>
    </edge>
    <edge id="J22_N2" from="J22" to="N2" priority="3">
        <lane id="J22_N2_0" index="0" allow="pedestrian" speed="13.89" length="112.29" width="2.00" shape="745.66,862.56 745.66,974.85"/>
        <lane id="J22_N2_1" index="1" disallow="pedestrian" speed="13.89" length="112.29" shape="743.06,862.56 743.06,974.85"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="2">
        <lane id="J30_E0_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1082.76,231.32 1195.56,231.32"/>
        <lane id="J30_E0_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1082.76,233.92 1195.56,233.92"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="2">
        <lane id="J30_J20_0" index="0" allow="pedestrian" speed="13.89" length="335.13" width="2.00" shape="1067.45,240.59 734.13,275.36"/>
        <lane id="J30_J20_1" index="1" disallow="pedestrian" speed="13.89" length="335.13" shape="1067.18,238.00 733.86,272.78"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="3">
        <lane id="J30_J31_0" index="0" allow="pedestrian" speed="13.89" length="266.82" width="2.00" shape="1078.61,244.58 1043.85,509.13"/>
        <lane id="J30_J31_1" index="1" disallow="pedestrian" speed="13.89" length="266.82" shape="1076.03,244.24 1041.27,508.79"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="3">
        <lane id="J30_S3_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1071.36,228.32 1071.36,115.52"/>
        <lane id="J30_S3_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1073.96,228.32 1073.96,115.52"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="3">
        <lane id="J31_E1_0" index="0" allow="pedestrian" speed="13.89" length="112.07" width="2.00" shape="1046.58,512.24 1158.65,512.24"/>
        <lane id="J31_E1_1" index="1" disallow="pedestrian" speed="13.89" length="112.07" shape="1046.58,514.84 1158.65,514.84"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="3">
        <lane id="J31_J21_0" index="0" allow="pedestrian" speed="13.89" length="279.82" width="2.00" shape="1031.52,520.18 752.31,501.80"/>
        <lane id="J31_J21_1" index="1" disallow="pedestrian" speed="13.89" length="279.82" shape="1031.69,517.59 752.48,499.21"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="3">
        <lane id="J31_J30_0" index="0" allow="pedestrian" speed="13.89" length="266.82" width="2.00" shape="1035.52,508.03 1070.28,243.49"/>
        <lane id="J31_J30_1" index="1" disallow="pedestrian" speed="13.89" length="266.82" shape="1038.10,508.37 1072.85,243.83"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="3">
        <lane id="J31_J32_0" index="0" allow="pedestrian" speed="13.89" length="352.82" width="2.00" shape="1043.18,523.68 1059.01,876.14"/>
        <lane id="J31_J32_1" index="1" disallow="pedestrian" speed="13.89" length="352.82" shape="1040.58,523.80 1056.41,876.26"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="1">
        <lane id="J32_E2_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1062.37,880.10 1175.17,880.10"/>
        <lane id="J32_E2_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1062.37,882.70 1175.17,882.70"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="1">
        <lane id="J32_J22_0" index="0" allow="pedestrian" speed="13.89" length="299.40" width="2.00" shape="1046.84,887.74 748.74,859.75"/>
        <lane id="J32_J22_1" index="1" disallow="pedestrian" speed="13.89" length="299.40" shape="1047.08,885.15 748.99,857.16"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="3">
        <lane id="J32_J31_0" index="0" allow="pedestrian" speed="13.89" length="352.82" width="2.00" shape="1050.62,876.52 1034.79,524.06"/>
        <lane id="J32_J31_1" index="1" disallow="pedestrian" speed="13.89" length="352.82" shape="1053.21,876.40 1037.39,523.94"/>
    </edge>
    <edge id="J32_N3" from="J32" to="N3" priority="3">
        <lane id="J32_N3_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1059.37,891.50 1059.37,1004.30"/>
        <lane id="J32_N3_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1056.77,891.50 1056.77,1004.30"/>
    </edge>
    <edge id="N0_J02" from="N0" to="J02" priority="2">
        <lane id="N0_J02_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="257.83,989.72 257.83,876.92"/>
        <lane id="N0_J02_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="260.43,989.72 260.43,876.92"/>
    </edge>
    <edge id="N1_J12" from="N1" to="J12" priority="2">
        <lane id="N1_J12_0" index="0" allow="pedestrian" speed="13.89" length="112.19" width="2.00" shape="512.58,961.26 512.58,849.07"/>
        <lane id="N1_J12_1" index="1" disallow="pedestrian" speed="13.89" length="112.19" shape="515.18,961.26 515.18,849.07"/>
    </edge>
    <edge id="N2_J22" from="N2" to="J22" priority="3">
        <lane id="N2_J22_0" index="0" allow="pedestrian" speed="13.89" length="112.29" width="2.00" shape="737.26,974.85 737.26,862.56"/>
        <lane id="N2_J22_1" index="1" disallow="pedestrian" speed="13.89" length="112.29" shape="739.86,974.85 739.86,862.56"/>
    </edge>
    <edge id="N3_J32" from="N3" to="J32" priority="3">
        <lane id="N3_J32_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1050.97,1004.30 1050.97,891.50"/>
        <lane id="N3_J32_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1053.57,1004.30 1053.57,891.50"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="2">
        <lane id="S0_J00_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="234.82,116.59 234.82,229.39"/>
        <lane id="S0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="232.22,116.59 232.22,229.39"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="2">
        <lane id="S1_J10_0" index="0" allow="pedestrian" speed="13.89" length="112.47" width="2.00" shape="477.99,131.78 477.99,244.25"/>
        <lane id="S1_J10_1" index="1" disallow="pedestrian" speed="13.89" length="112.47" shape="475.39,131.78 475.39,244.25"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="3">
        <lane id="S2_J20_0" index="0" allow="pedestrian" speed="13.89" length="112.23" width="2.00" shape="730.17,151.99 730.17,264.22"/>
        <lane id="S2_J20_1" index="1" disallow="pedestrian" speed="13.89" length="112.23" shape="727.57,151.99 727.57,264.22"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="3">
        <lane id="S3_J30_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="1079.76,115.52 1079.76,228.32"/>
        <lane id="S3_J30_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="1077.16,115.52 1077.16,228.32"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="2">
        <lane id="W0_J00_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="110.62,232.39 223.42,232.39"/>
        <lane id="W0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="110.62,234.99 223.42,234.99"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" allow="pedestrian" speed="13.89" length="112.11" width="2.00" shape="142.88,490.36 254.99,490.36"/>
        <lane id="W1_J01_1" index="1" disallow="pedestrian" speed="13.89" length="112.11" shape="142.88,492.96 254.99,492.96"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="1">
        <lane id="W2_J02_0" index="0" allow="pedestrian" speed="13.89" length="112.80" width="2.00" shape="142.03,865.52 254.83,865.52"/>
        <lane id="W2_J02_1" index="1" disallow="pedestrian" speed="13.89" length="112.80" shape="142.03,868.12 254.83,868.12"/>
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
    <tlLogic id="J11" type="static" programID="0" offset="0">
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
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J31" type="static" programID="0" offset="0">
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
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="1195.56" y="235.52" incLanes="J30_E0_0 J30_E0_1" intLanes="" shape="1195.56,235.52 1195.56,230.32 1195.56,235.52"/>
    <junction id="E1" type="dead_end" x="1158.65" y="516.44" incLanes="J31_E1_0 J31_E1_1" intLanes="" shape="1158.65,516.44 1158.65,511.24 1158.65,516.44"/>
    <junction id="E2" type="dead_end" x="1175.17" y="884.30" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="1175.17,884.30 1175.17,879.10 1175.17,884.30"/>
    <junction id="J00" type="traffic_light" x="230.62" y="236.59" incLanes="J01_J00_0 J01_J00_1 J10_J00_0 J10_J00_1 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1 :J00_w1_0 :J00_w2_0 :J00_w3_0 :J00_w0_0" intLanes=":J00_12_0 :J00_1_0 :J00_13_0 :J00_14_0 :J00_4_0 :J00_15_0 :J00_16_0 :J00_7_0 :J00_17_0 :J00_18_0 :J00_10_0 :J00_19_0 :J00_c0_0 :J00_c1_0 :J00_c2_0 :J00_c3_0" shape="226.49,245.45 236.81,244.16 236.89,243.07 237.12,242.70 237.47,242.45 237.95,242.31 238.55,242.30 239.20,231.92 237.32,231.54 236.67,231.18 236.20,230.70 235.91,230.10 235.82,229.39 225.42,229.39 225.20,230.50 224.92,230.89 224.53,231.17 224.03,231.33 223.42,231.39 223.42,241.79 224.92,242.20 225.49,242.70 225.94,243.41 226.27,244.33">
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
    <junction id="J01" type="priority_stop" x="262.88" y="494.56" incLanes="J11_J01_0 J11_J01_1 J00_J01_0 J00_J01_1 W1_J01_0 W1_J01_1 J02_J01_0 J02_J01_1 :J01_w1_0 :J01_w2_0 :J01_w3_0 :J01_w0_0" intLanes=":J01_12_0 :J01_1_0 :J01_13_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_14_0 :J01_7_0 :J01_15_0 :J01_9_0 :J01_10_0 :J01_11_0 :J01_c0_0 :J01_c1_0 :J01_c2_0 :J01_c3_0" shape="270.06,500.19 270.67,489.81 268.86,489.31 268.18,488.78 267.66,488.07 267.28,487.17 267.06,486.08 256.74,487.38 256.66,488.48 256.43,488.86 256.07,489.14 255.59,489.30 254.99,489.36 254.99,499.76 256.48,500.01 257.00,500.33 257.37,500.78 257.59,501.35 257.66,502.05 268.06,502.07 268.29,500.97 268.57,500.60 268.95,500.35 269.45,500.21">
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
    <junction id="J02" type="traffic_light" x="262.03" y="869.72" incLanes="N0_J02_0 N0_J02_1 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 W2_J02_0 W2_J02_1 :J02_w1_0 :J02_w2_0 :J02_w3_0 :J02_w0_0" intLanes=":J02_12_0 :J02_1_0 :J02_13_0 :J02_14_0 :J02_4_0 :J02_15_0 :J02_16_0 :J02_7_0 :J02_17_0 :J02_18_0 :J02_10_0 :J02_19_0 :J02_c0_0 :J02_c1_0 :J02_c2_0 :J02_c3_0" shape="256.83,876.92 267.23,876.92 267.58,875.46 268.02,874.92 268.63,874.50 269.42,874.20 270.39,874.02 269.23,863.68 268.13,863.58 267.74,863.35 267.47,862.99 267.30,862.51 267.25,861.91 256.85,861.88 256.62,863.35 256.34,863.86 255.95,864.23 255.44,864.45 254.83,864.52 254.83,874.92 255.94,875.14 256.33,875.42 256.61,875.81 256.77,876.31">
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
    <junction id="J10" type="traffic_light" x="473.79" y="251.78" incLanes="J11_J10_0 J11_J10_1 J20_J10_0 J20_J10_1 S1_J10_0 S1_J10_1 J00_J10_0 J00_J10_1 :J10_w1_0 :J10_w2_0 :J10_w3_0 :J10_w0_0" intLanes=":J10_12_0 :J10_1_0 :J10_13_0 :J10_14_0 :J10_4_0 :J10_15_0 :J10_16_0 :J10_7_0 :J10_17_0 :J10_18_0 :J10_10_0 :J10_19_0 :J10_c0_0 :J10_c1_0 :J10_c2_0 :J10_c3_0" shape="469.08,260.07 479.46,259.44 479.62,258.35 479.87,257.98 480.24,257.73 480.73,257.61 481.34,257.60 482.17,247.23 480.40,246.79 479.78,246.36 479.34,245.79 479.08,245.09 478.99,244.25 468.59,244.25 468.37,245.34 468.09,245.71 467.70,245.97 467.20,246.10 466.59,246.12 465.95,256.50 467.60,256.98 468.20,257.48 468.64,258.17 468.94,259.03">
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
    <junction id="J11" type="traffic_light" x="489.35" y="507.82" incLanes="J12_J11_0 J12_J11_1 J21_J11_0 J21_J11_1 J10_J11_0 J10_J11_1 J01_J11_0 J01_J11_1 :J11_w1_0 :J11_w2_0 :J11_w3_0 :J11_w0_0" intLanes=":J11_12_0 :J11_1_0 :J11_13_0 :J11_14_0 :J11_4_0 :J11_15_0 :J11_16_0 :J11_7_0 :J11_17_0 :J11_18_0 :J11_10_0 :J11_19_0 :J11_c0_0 :J11_c1_0 :J11_c2_0 :J11_c3_0" shape="484.78,515.64 495.14,514.78 495.27,513.67 495.52,513.27 495.88,512.97 496.37,512.79 496.97,512.71 496.54,502.31 495.24,502.06 494.77,501.70 494.41,501.18 494.18,500.50 494.06,499.66 483.68,500.29 483.53,501.39 483.27,501.76 482.90,502.01 482.41,502.15 481.81,502.17 481.20,512.55 483.08,512.98 483.76,513.42 484.27,514.01 484.61,514.75">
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
    <junction id="J12" type="allway_stop" x="516.78" y="841.26" incLanes="N1_J12_0 N1_J12_1 J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J02_J12_0 J02_J12_1 :J12_w1_0 :J12_w2_0 :J12_w3_0 :J12_w0_0" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_c0_0 :J12_c1_0 :J12_c2_0 :J12_c3_0" shape="511.58,849.07 521.98,849.07 522.20,847.81 522.48,847.39 522.87,847.09 523.37,846.93 523.98,846.90 524.60,836.52 522.91,836.14 522.29,835.75 521.83,835.24 521.53,834.59 521.38,833.81 511.02,834.66 510.81,835.80 510.46,836.23 509.94,836.57 509.27,836.81 508.44,836.96 509.59,847.30 510.70,847.39 511.08,847.63 511.36,847.99 511.52,848.47">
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
    <junction id="J20" type="traffic_light" x="725.97" y="271.99" incLanes="J21_J20_0 J21_J20_1 J30_J20_0 J30_J20_1 S2_J20_0 S2_J20_1 J10_J20_0 J10_J20_1 :J20_w1_0 :J20_w2_0 :J20_w3_0 :J20_w0_0" intLanes=":J20_12_0 :J20_1_0 :J20_13_0 :J20_14_0 :J20_4_0 :J20_15_0 :J20_16_0 :J20_7_0 :J20_17_0 :J20_18_0 :J20_10_0 :J20_19_0 :J20_c0_0 :J20_c1_0 :J20_c2_0 :J20_c3_0" shape="721.39,279.51 731.75,278.63 731.95,277.49 732.29,277.06 732.78,276.73 733.43,276.50 734.24,276.36 733.16,266.01 732.05,265.90 731.67,265.67 731.39,265.31 731.23,264.82 731.17,264.22 720.77,264.22 720.55,265.39 720.27,265.78 719.88,266.05 719.39,266.19 718.78,266.20 717.95,276.56 719.76,277.01 720.41,277.43 720.91,277.99 721.23,278.68">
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
    <junction id="J21" type="traffic_light" x="745.10" y="497.12" incLanes="J31_J21_0 J31_J21_1 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1 J22_J21_0 J22_J21_1 :J21_w1_0 :J21_w2_0 :J21_w3_0 :J21_w0_0" intLanes=":J21_12_0 :J21_1_0 :J21_13_0 :J21_14_0 :J21_4_0 :J21_15_0 :J21_16_0 :J21_7_0 :J21_17_0 :J21_18_0 :J21_10_0 :J21_19_0 :J21_c0_0 :J21_c1_0 :J21_c2_0 :J21_c3_0" shape="752.24,502.80 752.92,492.42 751.22,491.99 750.60,491.54 750.13,490.94 749.81,490.18 749.65,489.28 739.29,490.16 739.16,491.28 738.90,491.67 738.53,491.97 738.03,492.16 737.41,492.24 737.85,502.63 738.95,502.81 739.34,503.07 739.61,503.45 739.77,503.95 739.82,504.56 750.22,504.67 750.46,503.57 750.74,503.20 751.13,502.95 751.63,502.82">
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
    <junction id="J22" type="priority" x="741.46" y="854.85" incLanes="N2_J22_0 N2_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1 :J22_w1_0 :J22_w2_0 :J22_w3_0 :J22_w0_0" intLanes=":J22_12_0 :J22_1_0 :J22_13_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_14_0 :J22_7_0 :J22_15_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0 :J22_c2_0 :J22_c3_0" shape="736.26,862.56 746.66,862.56 746.88,861.47 747.16,861.11 747.54,860.87 748.04,860.75 748.65,860.75 749.62,850.39 748.01,849.94 747.44,849.52 747.04,848.96 746.81,848.26 746.74,847.44 736.34,847.33 736.10,848.43 735.82,848.80 735.43,849.05 734.93,849.19 734.32,849.21 733.69,859.59 735.12,859.99 735.62,860.41 735.97,860.98 736.19,861.70">
        <request index="0"  response="1000000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0000000000000000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010000011000000" foes="0011110111110000" cont="1"/>
        <request index="3"  response="0001000010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0000000000000000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000000000000111" foes="1100110000110111" cont="1"/>
        <request index="9"  response="0100000000000010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J30" type="allway_stop" x="1075.56" y="235.52" incLanes="E0_J30_0 E0_J30_1 S3_J30_0 S3_J30_1 J20_J30_0 J20_J30_1 J31_J30_0 J31_J30_1 :J30_w1_0 :J30_w2_0 :J30_w3_0 :J30_w0_0" intLanes=":J30_0_0 :J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_5_0 :J30_6_0 :J30_7_0 :J30_8_0 :J30_9_0 :J30_10_0 :J30_11_0 :J30_c0_0 :J30_c1_0 :J30_c2_0 :J30_c3_0" shape="1082.76,240.72 1082.76,230.32 1081.65,230.10 1081.26,229.82 1080.98,229.43 1080.82,228.93 1080.76,228.32 1070.36,228.32 1069.93,229.76 1069.39,230.31 1068.63,230.73 1067.66,231.05 1066.48,231.24 1067.56,241.58 1068.63,241.69 1068.98,241.92 1069.21,242.28 1069.31,242.76 1069.29,243.36 1079.60,244.71 1080.18,242.49 1080.65,241.72 1081.24,241.16 1081.94,240.83">
        <request index="0"  response="1000000100010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111100110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110111110000" foes="0011110111110000" cont="0"/>
        <request index="3"  response="0001100010000000" foes="0011100010000000" cont="0"/>
        <request index="4"  response="0000100110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011110000110" foes="0110111110000110" cont="0"/>
        <request index="6"  response="0010010000000100" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111100" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110111" cont="0"/>
        <request index="9"  response="0100000000100010" foes="1100000000100010" cont="0"/>
        <request index="10" response="0000000111100110" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000110111110" foes="1001000110111110" cont="0"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="J31" type="traffic_light" x="1038.65" y="516.44" incLanes="J32_J31_0 J32_J31_1 E1_J31_0 E1_J31_1 J30_J31_0 J30_J31_1 J21_J31_0 J21_J31_1 :J31_w1_0 :J31_w2_0 :J31_w3_0 :J31_w0_0" intLanes=":J31_12_0 :J31_1_0 :J31_13_0 :J31_14_0 :J31_4_0 :J31_15_0 :J31_16_0 :J31_7_0 :J31_17_0 :J31_18_0 :J31_10_0 :J31_19_0 :J31_c0_0 :J31_c1_0 :J31_c2_0 :J31_c3_0" shape="1033.79,524.10 1044.18,523.64 1044.41,522.53 1044.73,522.14 1045.21,521.86 1045.82,521.70 1046.58,521.64 1046.58,511.24 1045.50,511.02 1045.14,510.74 1044.92,510.36 1044.81,509.86 1044.84,509.26 1034.53,507.90 1034.08,509.57 1033.73,510.14 1033.29,510.54 1032.75,510.76 1032.13,510.80 1031.45,521.18 1032.69,521.57 1033.14,521.98 1033.47,522.54 1033.69,523.25">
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
    <junction id="J32" type="traffic_light" x="1055.17" y="884.30" incLanes="N3_J32_0 N3_J32_1 E2_J32_0 E2_J32_1 J31_J32_0 J31_J32_1 J22_J32_0 J22_J32_1 :J32_w1_0 :J32_w2_0 :J32_w3_0 :J32_w0_0" intLanes=":J32_12_0 :J32_1_0 :J32_13_0 :J32_14_0 :J32_4_0 :J32_15_0 :J32_16_0 :J32_7_0 :J32_17_0 :J32_18_0 :J32_10_0 :J32_19_0 :J32_c0_0 :J32_c1_0 :J32_c2_0 :J32_c3_0" shape="1049.97,891.50 1060.37,891.50 1060.59,890.39 1060.87,890.00 1061.26,889.72 1061.76,889.56 1062.37,889.50 1062.37,879.10 1061.12,878.77 1060.67,878.35 1060.33,877.77 1060.11,877.02 1060.01,876.10 1049.62,876.57 1049.45,877.66 1049.19,878.02 1048.81,878.26 1048.32,878.38 1047.72,878.38 1046.74,888.73 1048.54,889.17 1049.16,889.58 1049.61,890.10 1049.88,890.74">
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
    <junction id="N0" type="dead_end" x="262.03" y="989.72" incLanes="J02_N0_0 J02_N0_1" intLanes="" shape="262.03,989.72 267.23,989.72 262.03,989.72"/>
    <junction id="N1" type="dead_end" x="516.78" y="961.26" incLanes="J12_N1_0 J12_N1_1" intLanes="" shape="516.78,961.26 521.98,961.26 516.78,961.26"/>
    <junction id="N2" type="dead_end" x="741.46" y="974.85" incLanes="J22_N2_0 J22_N2_1" intLanes="" shape="741.46,974.85 746.66,974.85 741.46,974.85"/>
    <junction id="N3" type="dead_end" x="1055.17" y="1004.30" incLanes="J32_N3_0 J32_N3_1" intLanes="" shape="1055.17,1004.30 1060.37,1004.30 1055.17,1004.30"/>
    <junction id="S0" type="dead_end" x="230.62" y="116.59" incLanes="J00_S0_0 J00_S0_1" intLanes="" shape="230.62,116.59 225.42,116.59 230.62,116.59"/>
    <junction id="S1" type="dead_end" x="473.79" y="131.78" incLanes="J10_S1_0 J10_S1_1" intLanes="" shape="473.79,131.78 468.59,131.78 473.79,131.78"/>
    <junction id="S2" type="dead_end" x="725.97" y="151.99" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="725.97,151.99 720.77,151.99 725.97,151.99"/>
    <junction id="S3" type="dead_end" x="1075.56" y="115.52" incLanes="J30_S3_0 J30_S3_1" intLanes="" shape="1075.56,115.52 1070.36,115.52 1075.56,115.52"/>
    <junction id="W0" type="dead_end" x="110.62" y="236.59" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="110.62,236.59 110.62,241.79 110.62,236.59"/>
    <junction id="W1" type="dead_end" x="142.88" y="494.56" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="142.88,494.56 142.88,499.76 142.88,494.56"/>
    <junction id="W2" type="dead_end" x="142.03" y="869.72" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="142.03,869.72 142.03,874.92 142.03,869.72"/>

    <junction id=":J00_12_0" type="internal" x="227.42" y="239.53" incLanes=":J00_0_0" intLanes=":J00_4_0 :J00_8_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J00_13_0" type="internal" x="230.14" y="240.61" incLanes=":J00_2_0 S0_J00_1" intLanes=":J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_10_0 :J00_11_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_14_0" type="internal" x="233.98" y="240.48" incLanes=":J00_3_0" intLanes=":J00_7_0 :J00_11_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_15_0" type="internal" x="234.51" y="237.89" incLanes=":J00_5_0 W0_J00_1" intLanes=":J00_1_0 :J00_2_0 :J00_7_0 :J00_8_0 :J00_9_0 :J00_10_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_16_0" type="internal" x="235.04" y="234.41" incLanes=":J00_6_0" intLanes=":J00_2_0 :J00_10_0 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_17_0" type="internal" x="231.60" y="233.36" incLanes=":J00_8_0 J01_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_4_0 :J00_5_0 :J00_10_0 :J00_11_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_18_0" type="internal" x="227.74" y="233.39" incLanes=":J00_9_0" intLanes=":J00_1_0 :J00_5_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_19_0" type="internal" x="227.54" y="235.76" incLanes=":J00_11_0 J10_J00_1" intLanes=":J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_7_0 :J00_8_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J01_12_0" type="internal" x="265.75" y="498.07" incLanes=":J01_0_0" intLanes=":J01_4_0 :J01_8_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J01_13_0" type="internal" x="266.35" y="495.80" incLanes=":J01_2_0 W1_J01_1" intLanes=":J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_10_0 :J01_11_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_14_0" type="internal" x="259.55" y="491.06" incLanes=":J01_6_0" intLanes=":J01_2_0 :J01_10_0 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_15_0" type="internal" x="259.49" y="493.73" incLanes=":J01_8_0 J11_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_4_0 :J01_5_0 :J01_10_0 :J01_11_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J02_12_0" type="internal" x="258.83" y="872.60" incLanes=":J02_0_0" intLanes=":J02_4_0 :J02_8_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J02_13_0" type="internal" x="261.08" y="872.95" incLanes=":J02_2_0 J01_J02_1" intLanes=":J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_10_0 :J02_11_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_14_0" type="internal" x="264.91" y="872.92" incLanes=":J02_3_0" intLanes=":J02_7_0 :J02_11_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_15_0" type="internal" x="265.80" y="870.31" incLanes=":J02_5_0 W2_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_16_0" type="internal" x="265.51" y="866.44" incLanes=":J02_6_0" intLanes=":J02_2_0 :J02_10_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_17_0" type="internal" x="263.00" y="866.18" incLanes=":J02_8_0 N0_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_5_0 :J02_10_0 :J02_11_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_18_0" type="internal" x="259.40" y="865.89" incLanes=":J02_9_0" intLanes=":J02_1_0 :J02_5_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_19_0" type="internal" x="258.81" y="868.75" incLanes=":J02_11_0 J12_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J10_12_0" type="internal" x="470.09" y="254.32" incLanes=":J10_0_0" intLanes=":J10_4_0 :J10_8_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J10_13_0" type="internal" x="473.16" y="255.37" incLanes=":J10_2_0 S1_J10_1" intLanes=":J10_4_0 :J10_5_0 :J10_6_0 :J10_7_0 :J10_10_0 :J10_11_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_14_0" type="internal" x="476.89" y="255.59" incLanes=":J10_3_0" intLanes=":J10_7_0 :J10_11_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_15_0" type="internal" x="477.40" y="253.06" incLanes=":J10_5_0 J00_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_16_0" type="internal" x="477.97" y="249.53" incLanes=":J10_6_0" intLanes=":J10_2_0 :J10_10_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_17_0" type="internal" x="474.83" y="248.14" incLanes=":J10_8_0 J11_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_5_0 :J10_10_0 :J10_11_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_18_0" type="internal" x="470.91" y="248.25" incLanes=":J10_9_0" intLanes=":J10_1_0 :J10_5_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_19_0" type="internal" x="470.48" y="250.66" incLanes=":J10_11_0 J20_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_7_0 :J10_8_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J11_12_0" type="internal" x="485.35" y="510.14" incLanes=":J11_0_0" intLanes=":J11_4_0 :J11_8_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J11_13_0" type="internal" x="488.70" y="511.16" incLanes=":J11_2_0 J10_J11_1" intLanes=":J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_10_0 :J11_11_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_14_0" type="internal" x="492.50" y="510.99" incLanes=":J11_3_0" intLanes=":J11_7_0 :J11_11_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_15_0" type="internal" x="492.76" y="508.63" incLanes=":J11_5_0 J01_J11_1" intLanes=":J11_1_0 :J11_2_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_16_0" type="internal" x="492.64" y="504.77" incLanes=":J11_6_0" intLanes=":J11_2_0 :J11_10_0 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_17_0" type="internal" x="490.12" y="504.06" incLanes=":J11_8_0 J12_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_5_0 :J11_10_0 :J11_11_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J11_18_0" type="internal" x="486.25" y="504.14" incLanes=":J11_9_0" intLanes=":J11_1_0 :J11_5_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J11_19_0" type="internal" x="485.87" y="506.66" incLanes=":J11_11_0 J21_J11_1" intLanes=":J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_7_0 :J11_8_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J20_12_0" type="internal" x="722.14" y="274.24" incLanes=":J20_0_0" intLanes=":J20_4_0 :J20_8_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J20_13_0" type="internal" x="725.43" y="274.98" incLanes=":J20_2_0 S2_J20_1" intLanes=":J20_4_0 :J20_5_0 :J20_6_0 :J20_7_0 :J20_10_0 :J20_11_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_14_0" type="internal" x="729.25" y="274.82" incLanes=":J20_3_0" intLanes=":J20_7_0 :J20_11_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_15_0" type="internal" x="729.61" y="272.56" incLanes=":J20_5_0 J10_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_7_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_16_0" type="internal" x="729.42" y="268.74" incLanes=":J20_6_0" intLanes=":J20_2_0 :J20_10_0 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_17_0" type="internal" x="727.02" y="268.13" incLanes=":J20_8_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_4_0 :J20_5_0 :J20_10_0 :J20_11_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_18_0" type="internal" x="723.15" y="268.22" incLanes=":J20_9_0" intLanes=":J20_1_0 :J20_5_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_19_0" type="internal" x="722.67" y="270.76" incLanes=":J20_11_0 J30_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_7_0 :J20_8_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J21_12_0" type="internal" x="747.94" y="500.65" incLanes=":J21_0_0" intLanes=":J21_4_0 :J21_8_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J21_13_0" type="internal" x="748.38" y="498.30" incLanes=":J21_2_0 J11_J21_1" intLanes=":J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_10_0 :J21_11_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_14_0" type="internal" x="748.76" y="494.70" incLanes=":J21_3_0" intLanes=":J21_7_0 :J21_11_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_15_0" type="internal" x="745.77" y="493.70" incLanes=":J21_5_0 J22_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_7_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_16_0" type="internal" x="741.93" y="493.95" incLanes=":J21_6_0" intLanes=":J21_2_0 :J21_10_0 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_17_0" type="internal" x="741.69" y="496.31" incLanes=":J21_8_0 J31_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_5_0 :J21_10_0 :J21_11_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_18_0" type="internal" x="741.75" y="500.15" incLanes=":J21_9_0" intLanes=":J21_1_0 :J21_5_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J21_19_0" type="internal" x="744.09" y="500.53" incLanes=":J21_11_0 J20_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_7_0 :J21_8_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J22_12_0" type="internal" x="737.83" y="857.44" incLanes=":J22_0_0" intLanes=":J22_4_0 :J22_8_0 :J22_c0_0 :J22_c3_0"/>
    <junction id=":J22_13_0" type="internal" x="740.51" y="858.37" incLanes=":J22_2_0 J21_J22_1" intLanes=":J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0"/>
    <junction id=":J22_14_0" type="internal" x="745.40" y="852.56" incLanes=":J22_6_0" intLanes=":J22_2_0 :J22_10_0 :J22_c1_0 :J22_c2_0"/>
    <junction id=":J22_15_0" type="internal" x="742.52" y="851.37" incLanes=":J22_8_0 N2_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_4_0 :J22_5_0 :J22_10_0 :J22_11_0 :J22_c2_0 :J22_c3_0"/>
    <junction id=":J31_12_0" type="internal" x="1035.59" y="519.19" incLanes=":J31_0_0" intLanes=":J31_4_0 :J31_8_0 :J31_c0_0 :J31_c3_0"/>
    <junction id=":J31_13_0" type="internal" x="1037.86" y="519.87" incLanes=":J31_2_0 J30_J31_1" intLanes=":J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_10_0 :J31_11_0 :J31_c0_0 :J31_c1_0"/>
    <junction id=":J31_14_0" type="internal" x="1041.79" y="519.74" incLanes=":J31_3_0" intLanes=":J31_7_0 :J31_11_0 :J31_c0_0 :J31_c1_0"/>
    <junction id=":J31_15_0" type="internal" x="1042.15" y="517.28" incLanes=":J31_5_0 J21_J31_1" intLanes=":J31_1_0 :J31_2_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0 :J31_c1_0 :J31_c2_0"/>
    <junction id=":J31_16_0" type="internal" x="1042.58" y="513.57" incLanes=":J31_6_0" intLanes=":J31_2_0 :J31_10_0 :J31_c1_0 :J31_c2_0"/>
    <junction id=":J31_17_0" type="internal" x="1040.06" y="513.05" incLanes=":J31_8_0 J32_J31_1" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_5_0 :J31_10_0 :J31_11_0 :J31_c2_0 :J31_c3_0"/>
    <junction id=":J31_18_0" type="internal" x="1036.68" y="512.22" incLanes=":J31_9_0" intLanes=":J31_1_0 :J31_5_0 :J31_c2_0 :J31_c3_0"/>
    <junction id=":J31_19_0" type="internal" x="1035.55" y="515.18" incLanes=":J31_11_0 E1_J31_1" intLanes=":J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_7_0 :J31_8_0 :J31_c0_0 :J31_c3_0"/>
    <junction id=":J32_12_0" type="internal" x="1050.98" y="886.43" incLanes=":J32_0_0" intLanes=":J32_4_0 :J32_8_0 :J32_c0_0 :J32_c3_0"/>
    <junction id=":J32_13_0" type="internal" x="1054.12" y="887.65" incLanes=":J32_2_0 J31_J32_1" intLanes=":J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_10_0 :J32_11_0 :J32_c0_0 :J32_c1_0"/>
    <junction id=":J32_14_0" type="internal" x="1058.05" y="887.50" incLanes=":J32_3_0" intLanes=":J32_7_0 :J32_11_0 :J32_c0_0 :J32_c1_0"/>
    <junction id=":J32_15_0" type="internal" x="1058.43" y="885.25" incLanes=":J32_5_0 J22_J32_1" intLanes=":J32_1_0 :J32_2_0 :J32_7_0 :J32_8_0 :J32_9_0 :J32_10_0 :J32_c1_0 :J32_c2_0"/>
    <junction id=":J32_16_0" type="internal" x="1058.37" y="881.31" incLanes=":J32_6_0" intLanes=":J32_2_0 :J32_10_0 :J32_c1_0 :J32_c2_0"/>
    <junction id=":J32_17_0" type="internal" x="1055.89" y="880.67" incLanes=":J32_8_0 N3_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_4_0 :J32_5_0 :J32_10_0 :J32_11_0 :J32_c2_0 :J32_c3_0"/>
    <junction id=":J32_18_0" type="internal" x="1052.13" y="880.46" incLanes=":J32_9_0" intLanes=":J32_1_0 :J32_5_0 :J32_c2_0 :J32_c3_0"/>
    <junction id=":J32_19_0" type="internal" x="1051.69" y="883.02" incLanes=":J32_11_0 E2_J32_1" intLanes=":J32_1_0 :J32_2_0 :J32_3_0 :J32_4_0 :J32_7_0 :J32_8_0 :J32_c0_0 :J32_c3_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_0_0" dir="r" state="w"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_1_0" dir="s" state="w"/>
    <connection from="E0_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_2_0" dir="l" state="w"/>
    <connection from="E1_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_3_0" tl="J31" linkIndex="3" dir="r" state="o"/>
    <connection from="E1_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_4_0" tl="J31" linkIndex="4" dir="s" state="o"/>
    <connection from="E1_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_5_0" tl="J31" linkIndex="5" dir="l" state="o"/>
    <connection from="E2_J32" to="J32_N3" fromLane="1" toLane="1" via=":J32_3_0" tl="J32" linkIndex="3" dir="r" state="o"/>
    <connection from="E2_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_4_0" tl="J32" linkIndex="4" dir="s" state="o"/>
    <connection from="E2_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_5_0" tl="J32" linkIndex="5" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_3_0" dir="r" state="s"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_4_0" dir="s" state="s"/>
    <connection from="J00_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_5_0" dir="l" state="s"/>
    <connection from="J00_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_9_0" tl="J10" linkIndex="9" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_10_0" tl="J10" linkIndex="10" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_2_0" tl="J00" linkIndex="2" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_6_0" tl="J02" linkIndex="6" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_7_0" tl="J02" linkIndex="7" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_8_0" tl="J02" linkIndex="8" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_9_0" tl="J11" linkIndex="9" dir="r" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_10_0" tl="J11" linkIndex="10" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_11_0" tl="J11" linkIndex="11" dir="l" state="o"/>
    <connection from="J02_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_9_0" dir="r" state="s"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_10_0" dir="s" state="s"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_11_0" dir="l" state="s"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_9_0" dir="r" state="w"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_10_0" dir="s" state="w"/>
    <connection from="J02_J12" to="J12_N1" fromLane="1" toLane="1" via=":J12_11_0" dir="l" state="w"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_3_0" tl="J00" linkIndex="3" dir="r" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_4_0" tl="J00" linkIndex="4" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_6_0" tl="J11" linkIndex="6" dir="r" state="o"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_7_0" tl="J11" linkIndex="7" dir="s" state="o"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_8_0" tl="J11" linkIndex="8" dir="l" state="o"/>
    <connection from="J10_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_9_0" tl="J20" linkIndex="9" dir="r" state="o"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_10_0" tl="J20" linkIndex="10" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_11_0" tl="J20" linkIndex="11" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_0_0" dir="r" state="m"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_1_0" dir="s" state="M"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_2_0" dir="l" state="m"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_2_0" tl="J10" linkIndex="2" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_6_0" dir="r" state="w"/>
    <connection from="J11_J12" to="J12_N1" fromLane="1" toLane="1" via=":J12_7_0" dir="s" state="w"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_8_0" dir="l" state="w"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_6_0" tl="J21" linkIndex="6" dir="r" state="o"/>
    <connection from="J11_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_7_0" tl="J21" linkIndex="7" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_8_0" tl="J21" linkIndex="8" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_5_0" tl="J02" linkIndex="5" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="o"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="o"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_2_0" tl="J11" linkIndex="2" dir="l" state="o"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_9_0" dir="r" state="m"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_10_0" dir="s" state="m"/>
    <connection from="J12_J22" to="J22_N2" fromLane="1" toLane="1" via=":J22_11_0" dir="l" state="m"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_3_0" tl="J10" linkIndex="3" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_4_0" tl="J10" linkIndex="4" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_5_0" tl="J10" linkIndex="5" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_3_0" tl="J21" linkIndex="3" dir="r" state="o"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_4_0" tl="J21" linkIndex="4" dir="s" state="o"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_5_0" tl="J21" linkIndex="5" dir="l" state="o"/>
    <connection from="J20_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_6_0" dir="r" state="w"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_7_0" dir="s" state="w"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_8_0" dir="l" state="w"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_3_0" tl="J11" linkIndex="3" dir="r" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_4_0" tl="J11" linkIndex="4" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_5_0" tl="J11" linkIndex="5" dir="l" state="o"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_2_0" tl="J20" linkIndex="2" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_6_0" dir="r" state="m"/>
    <connection from="J21_J22" to="J22_N2" fromLane="1" toLane="1" via=":J22_7_0" dir="s" state="M"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_8_0" dir="l" state="m"/>
    <connection from="J21_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_9_0" tl="J31" linkIndex="9" dir="r" state="o"/>
    <connection from="J21_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_10_0" tl="J31" linkIndex="10" dir="s" state="o"/>
    <connection from="J21_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_11_0" tl="J31" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J12" to="J12_N1" fromLane="1" toLane="1" via=":J12_3_0" dir="r" state="w"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_4_0" dir="s" state="w"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_5_0" dir="l" state="w"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_9_0" tl="J21" linkIndex="9" dir="r" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_10_0" tl="J21" linkIndex="10" dir="s" state="o"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_11_0" tl="J21" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_9_0" tl="J32" linkIndex="9" dir="r" state="o"/>
    <connection from="J22_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_10_0" tl="J32" linkIndex="10" dir="s" state="o"/>
    <connection from="J22_J32" to="J32_N3" fromLane="1" toLane="1" via=":J32_11_0" tl="J32" linkIndex="11" dir="l" state="o"/>
    <connection from="J30_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_3_0" tl="J20" linkIndex="3" dir="r" state="o"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_4_0" tl="J20" linkIndex="4" dir="s" state="o"/>
    <connection from="J30_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_5_0" tl="J20" linkIndex="5" dir="l" state="o"/>
    <connection from="J30_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_6_0" tl="J31" linkIndex="6" dir="r" state="o"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_7_0" tl="J31" linkIndex="7" dir="s" state="o"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_8_0" tl="J31" linkIndex="8" dir="l" state="o"/>
    <connection from="J31_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_0_0" tl="J21" linkIndex="0" dir="r" state="o"/>
    <connection from="J31_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_1_0" tl="J21" linkIndex="1" dir="s" state="o"/>
    <connection from="J31_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_2_0" tl="J21" linkIndex="2" dir="l" state="o"/>
    <connection from="J31_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_9_0" dir="r" state="w"/>
    <connection from="J31_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_10_0" dir="s" state="w"/>
    <connection from="J31_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_11_0" dir="l" state="w"/>
    <connection from="J31_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_6_0" tl="J32" linkIndex="6" dir="r" state="o"/>
    <connection from="J31_J32" to="J32_N3" fromLane="1" toLane="1" via=":J32_7_0" tl="J32" linkIndex="7" dir="s" state="o"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_8_0" tl="J32" linkIndex="8" dir="l" state="o"/>
    <connection from="J32_J22" to="J22_N2" fromLane="1" toLane="1" via=":J22_3_0" dir="r" state="m"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_4_0" dir="s" state="m"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_5_0" dir="l" state="m"/>
    <connection from="J32_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_0_0" tl="J31" linkIndex="0" dir="r" state="o"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_1_0" tl="J31" linkIndex="1" dir="s" state="o"/>
    <connection from="J32_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_2_0" tl="J31" linkIndex="2" dir="l" state="o"/>
    <connection from="N0_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="o"/>
    <connection from="N0_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="o"/>
    <connection from="N0_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="N1_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_0_0" dir="r" state="w"/>
    <connection from="N1_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_1_0" dir="s" state="w"/>
    <connection from="N1_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_2_0" dir="l" state="w"/>
    <connection from="N2_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_0_0" dir="r" state="m"/>
    <connection from="N2_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_1_0" dir="s" state="M"/>
    <connection from="N2_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_2_0" dir="l" state="m"/>
    <connection from="N3_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_0_0" tl="J32" linkIndex="0" dir="r" state="o"/>
    <connection from="N3_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_1_0" tl="J32" linkIndex="1" dir="s" state="o"/>
    <connection from="N3_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_2_0" tl="J32" linkIndex="2" dir="l" state="o"/>
    <connection from="S0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_6_0" tl="J00" linkIndex="6" dir="r" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_7_0" tl="J00" linkIndex="7" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_8_0" tl="J00" linkIndex="8" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_6_0" tl="J10" linkIndex="6" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_7_0" tl="J10" linkIndex="7" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_8_0" tl="J10" linkIndex="8" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_6_0" tl="J20" linkIndex="6" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_7_0" tl="J20" linkIndex="7" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_8_0" tl="J20" linkIndex="8" dir="l" state="o"/>
    <connection from="S3_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_3_0" dir="r" state="w"/>
    <connection from="S3_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_4_0" dir="s" state="w"/>
    <connection from="S3_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_5_0" dir="l" state="w"/>
    <connection from="W0_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_9_0" tl="J00" linkIndex="9" dir="r" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_10_0" tl="J00" linkIndex="10" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_11_0" tl="J00" linkIndex="11" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_6_0" dir="r" state="m"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_7_0" dir="s" state="M"/>
    <connection from="W1_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_8_0" dir="l" state="m"/>
    <connection from="W2_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_9_0" tl="J02" linkIndex="9" dir="r" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_10_0" tl="J02" linkIndex="10" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>

    <connection from=":J00_0" to="J00_W0" fromLane="0" toLane="1" via=":J00_12_0" dir="r" state="m"/>
    <connection from=":J00_12" to="J00_W0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_1" to="J00_S0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_J10" fromLane="0" toLane="1" via=":J00_13_0" dir="l" state="m"/>
    <connection from=":J00_13" to="J00_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_3" to="J00_J01" fromLane="0" toLane="1" via=":J00_14_0" dir="r" state="m"/>
    <connection from=":J00_14" to="J00_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_4" to="J00_W0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_S0" fromLane="0" toLane="1" via=":J00_15_0" dir="l" state="m"/>
    <connection from=":J00_15" to="J00_S0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_6" to="J00_J10" fromLane="0" toLane="1" via=":J00_16_0" dir="r" state="m"/>
    <connection from=":J00_16" to="J00_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_7" to="J00_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_W0" fromLane="0" toLane="1" via=":J00_17_0" dir="l" state="m"/>
    <connection from=":J00_17" to="J00_W0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J00_9" to="J00_S0" fromLane="0" toLane="1" via=":J00_18_0" dir="r" state="m"/>
    <connection from=":J00_18" to="J00_S0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_10" to="J00_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J01" fromLane="0" toLane="1" via=":J00_19_0" dir="l" state="m"/>
    <connection from=":J00_19" to="J00_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_0" to="J01_J02" fromLane="0" toLane="1" via=":J01_12_0" dir="r" state="m"/>
    <connection from=":J01_12" to="J01_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_1" to="J01_W1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="0" toLane="1" via=":J01_13_0" dir="l" state="m"/>
    <connection from=":J01_13" to="J01_J00" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_6" to="J01_J00" fromLane="0" toLane="1" via=":J01_14_0" dir="r" state="m"/>
    <connection from=":J01_14" to="J01_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_7" to="J01_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J02" fromLane="0" toLane="1" via=":J01_15_0" dir="l" state="m"/>
    <connection from=":J01_15" to="J01_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J01_9" to="J01_W1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J01_10" to="J01_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="1" via=":J02_12_0" dir="r" state="m"/>
    <connection from=":J02_12" to="J02_W2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="1" via=":J02_13_0" dir="l" state="m"/>
    <connection from=":J02_13" to="J02_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_3" to="J02_N0" fromLane="0" toLane="1" via=":J02_14_0" dir="r" state="m"/>
    <connection from=":J02_14" to="J02_N0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_J01" fromLane="0" toLane="1" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_6" to="J02_J12" fromLane="0" toLane="1" via=":J02_16_0" dir="r" state="m"/>
    <connection from=":J02_16" to="J02_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_7" to="J02_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_W2" fromLane="0" toLane="1" via=":J02_17_0" dir="l" state="m"/>
    <connection from=":J02_17" to="J02_W2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_9" to="J02_J01" fromLane="0" toLane="1" via=":J02_18_0" dir="r" state="m"/>
    <connection from=":J02_18" to="J02_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_10" to="J02_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_N0" fromLane="0" toLane="1" via=":J02_19_0" dir="l" state="m"/>
    <connection from=":J02_19" to="J02_N0" fromLane="0" toLane="1" dir="l" state="m"/>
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
    <connection from=":J11_0" to="J11_J01" fromLane="0" toLane="1" via=":J11_12_0" dir="r" state="m"/>
    <connection from=":J11_12" to="J11_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_1" to="J11_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J21" fromLane="0" toLane="1" via=":J11_13_0" dir="l" state="m"/>
    <connection from=":J11_13" to="J11_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_3" to="J11_J12" fromLane="0" toLane="1" via=":J11_14_0" dir="r" state="m"/>
    <connection from=":J11_14" to="J11_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_4" to="J11_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J10" fromLane="0" toLane="1" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_6" to="J11_J21" fromLane="0" toLane="1" via=":J11_16_0" dir="r" state="m"/>
    <connection from=":J11_16" to="J11_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_7" to="J11_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J01" fromLane="0" toLane="1" via=":J11_17_0" dir="l" state="m"/>
    <connection from=":J11_17" to="J11_J01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_9" to="J11_J10" fromLane="0" toLane="1" via=":J11_18_0" dir="r" state="m"/>
    <connection from=":J11_18" to="J11_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_10" to="J11_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J12" fromLane="0" toLane="1" via=":J11_19_0" dir="l" state="m"/>
    <connection from=":J11_19" to="J11_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_N1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_6" to="J12_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_7" to="J12_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_9" to="J12_J11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J12_10" to="J12_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_N1" fromLane="0" toLane="1" dir="l" state="M"/>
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
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="1" via=":J22_12_0" dir="r" state="m"/>
    <connection from=":J22_12" to="J22_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_1" to="J22_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="1" via=":J22_13_0" dir="l" state="m"/>
    <connection from=":J22_13" to="J22_J32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_3" to="J22_N2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_4" to="J22_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_6" to="J22_J32" fromLane="0" toLane="1" via=":J22_14_0" dir="r" state="m"/>
    <connection from=":J22_14" to="J22_J32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_7" to="J22_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_J12" fromLane="0" toLane="1" via=":J22_15_0" dir="l" state="m"/>
    <connection from=":J22_15" to="J22_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_9" to="J22_J21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_10" to="J22_J32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_J31" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_2" to="J30_S3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_3" to="J30_E0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_4" to="J30_J31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_5" to="J30_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_6" to="J30_S3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_7" to="J30_E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_9" to="J30_J20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J30_10" to="J30_S3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_E0" fromLane="0" toLane="1" dir="l" state="M"/>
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
    <connection from=":J00_w0" to=":J00_c3" fromLane="0" toLane="0" tl="J00" linkIndex="15" dir="s" state="M"/>
    <connection from=":J00_w0" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J00" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w1" to=":J00_c0" fromLane="0" toLane="0" tl="J00" linkIndex="12" dir="s" state="M"/>
    <connection from=":J00_w1" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J00" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w2" to=":J00_c1" fromLane="0" toLane="0" tl="J00" linkIndex="13" dir="s" state="M"/>
    <connection from=":J00_w2" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S0_J00" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w3" to=":J00_c2" fromLane="0" toLane="0" tl="J00" linkIndex="14" dir="s" state="M"/>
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
    <connection from=":J02_w0" to=":J02_c3" fromLane="0" toLane="0" tl="J02" linkIndex="15" dir="s" state="M"/>
    <connection from=":J02_w0" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N0_J02" to=":J02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w1" to=":J02_c0" fromLane="0" toLane="0" tl="J02" linkIndex="12" dir="s" state="M"/>
    <connection from=":J02_w1" to="J02_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J02" to=":J02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w2" to=":J02_c1" fromLane="0" toLane="0" tl="J02" linkIndex="13" dir="s" state="M"/>
    <connection from=":J02_w2" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J02" to=":J02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_w3" to=":J02_c2" fromLane="0" toLane="0" tl="J02" linkIndex="14" dir="s" state="M"/>
    <connection from=":J02_w3" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W2_J02" to=":J02_w3" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J11_w0" to=":J11_c3" fromLane="0" toLane="0" tl="J11" linkIndex="15" dir="s" state="M"/>
    <connection from=":J11_w0" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J11" to=":J11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w1" to=":J11_c0" fromLane="0" toLane="0" tl="J11" linkIndex="12" dir="s" state="M"/>
    <connection from=":J11_w1" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J11" to=":J11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w2" to=":J11_c1" fromLane="0" toLane="0" tl="J11" linkIndex="13" dir="s" state="M"/>
    <connection from=":J11_w2" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J11" to=":J11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_w3" to=":J11_c2" fromLane="0" toLane="0" tl="J11" linkIndex="14" dir="s" state="M"/>
    <connection from=":J11_w3" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J11" to=":J11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c0" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c1" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c2" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_c3" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w0" to=":J12_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w0" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="N1_J12" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w1" to=":J12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w1" to="J12_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J12" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w2" to=":J12_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J12_w2" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J12" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w3" to=":J12_c2" fromLane="0" toLane="0" dir="s" state="m"/>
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
    <connection from="N2_J22" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w1" to=":J22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w1" to="J22_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J32_J22" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w2" to=":J22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w2" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J22" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w3" to=":J22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w3" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J12_J22" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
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
