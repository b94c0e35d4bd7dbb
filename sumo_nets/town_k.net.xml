<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=9b524a7991dc6e564f91ca875708be638274df4073ec2efe3fcd46dead482d73 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5 sidewalks.guess crossings.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="105.44,110.83,1025.56,1291.08" origBoundary="105.44,110.83,1025.56,1291.08" projParameter="!"/>

    <edge id=":E0_w0" function="walkingarea">
        <lane id=":E0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="981.81,279.35 981.81,281.35 981.81,264.55 981.81,266.55"/>
    </edge>
    <edge id=":E1_w0" function="walkingarea">
        <lane id=":E1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="982.47,538.69 982.47,540.69 982.47,523.89 982.47,525.89"/>
    </edge>
    <edge id=":E2_w0" function="walkingarea">
        <lane id=":E2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="1025.56,774.24 1025.56,776.24 1025.56,765.84 1025.56,767.84"/>
    </edge>
    <edge id=":E3_w0" function="walkingarea">
        <lane id=":E3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="996.38,1177.48 996.38,1179.48 996.38,1162.68 996.38,1164.68"/>
    </edge>
    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" disallow="pedestrian" speed="6.42" length="5.03" shape="237.13,236.60 234.55,236.74 232.70,237.68 232.50,238.00"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.28" shape="237.13,236.60 230.87,236.05 226.59,235.76 222.29,235.65 216.02,235.63"/>
        <lane id=":J00_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.28" shape="237.41,233.41 231.07,232.86 226.73,232.56 222.38,232.45 216.02,232.43"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" disallow="pedestrian" speed="9.77" length="5.33" shape="237.41,233.41 232.21,232.24"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" disallow="pedestrian" speed="6.42" length="4.29" shape="232.50,238.00 231.59,239.43 231.21,241.99"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" disallow="pedestrian" speed="9.77" length="14.88" shape="232.21,232.24 231.91,232.18 227.99,229.61 225.63,225.69 224.85,220.43"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" disallow="pedestrian" speed="7.20" length="6.39" shape="231.25,220.43 231.67,223.10 232.93,225.08 234.07,225.79"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.56" shape="231.25,220.43 231.21,241.99"/>
        <lane id=":J00_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.56" shape="228.05,220.43 228.01,241.98"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" disallow="pedestrian" speed="9.26" length="5.07" shape="228.05,220.43 227.33,225.45"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" disallow="pedestrian" speed="7.20" length="4.15" shape="234.07,225.79 235.03,226.40 237.97,227.03"/>
    </edge>
    <edge id=":J00_19" function="internal">
        <lane id=":J00_19_0" index="0" disallow="pedestrian" speed="9.26" length="14.31" shape="227.33,225.45 227.30,225.68 225.04,229.43 221.28,231.68 216.02,232.43"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" disallow="pedestrian" speed="6.52" length="4.77" shape="216.02,226.03 218.48,225.68 220.24,224.63 220.36,224.43"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.85" shape="216.02,226.03 222.55,226.05 227.01,226.17 231.47,226.47 237.97,227.03"/>
        <lane id=":J00_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.85" shape="216.02,229.23 222.46,229.25 226.87,229.37 231.27,229.66 237.69,230.22"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" disallow="pedestrian" speed="9.38" length="4.84" shape="216.02,229.23 220.81,229.95"/>
    </edge>
    <edge id=":J00_20" function="internal">
        <lane id=":J00_20_0" index="0" disallow="pedestrian" speed="6.52" length="4.29" shape="220.36,224.43 221.30,222.88 221.65,220.43"/>
    </edge>
    <edge id=":J00_21" function="internal">
        <lane id=":J00_21_0" index="0" disallow="pedestrian" speed="9.38" length="15.13" shape="220.81,229.95 221.28,230.03 225.04,232.42 227.28,236.40 228.01,241.98"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" disallow="pedestrian" speed="6.69" length="5.27" shape="221.61,241.96 221.27,239.19 220.22,237.21 220.02,237.07"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.53" shape="221.61,241.96 221.65,220.43"/>
        <lane id=":J00_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.53" shape="224.81,241.97 224.85,220.43"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" disallow="pedestrian" speed="9.19" length="4.91" shape="224.81,241.97 225.53,237.11"/>
    </edge>
    <edge id=":J00_22" function="internal">
        <lane id=":J00_22_0" index="0" disallow="pedestrian" speed="6.69" length="4.35" shape="220.02,237.07 218.47,236.03 216.02,235.63"/>
    </edge>
    <edge id=":J00_23" function="internal">
        <lane id=":J00_23_0" index="0" disallow="pedestrian" speed="9.19" length="15.37" shape="225.53,237.11 225.63,236.40 228.05,232.59 232.07,230.53 237.69,230.22"/>
    </edge>
    <edge id=":J00_c0" function="crossing" crossingEdges="J00_J10 J10_J00">
        <lane id=":J00_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="236.12,225.26 234.99,238.01" outlineShape="238.12,225.44 236.99,238.19 235.71,238.19 234.67,238.45 233.86,238.96 233.28,239.72 233.20,239.96 233.00,237.84 234.13,225.09 234.23,224.00 235.19,224.68 236.51,225.17"/>
    </edge>
    <edge id=":J00_c1" function="crossing" crossingEdges="J00_S0 S0_J00">
        <lane id=":J00_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="220.05,222.43 232.85,222.43" outlineShape="219.95,220.43 232.95,220.43 233.00,221.83 233.44,223.01 234.17,223.95 234.84,224.43 232.85,224.43 220.05,224.43 217.94,224.09 218.26,223.99 219.04,223.43 219.60,222.65 219.94,221.65"/>
    </edge>
    <edge id=":J00_c2" function="crossing" crossingEdges="J00_W0 W0_J00">
        <lane id=":J00_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="218.02,237.23 218.02,224.43" outlineShape="216.02,237.33 216.02,224.33 217.25,224.32 218.26,223.99 219.04,223.43 219.60,222.65 219.71,222.33 220.02,224.43 220.02,237.23 219.58,239.35 219.02,238.41 218.24,237.75 217.24,237.36"/>
    </edge>
    <edge id=":J00_c3" function="crossing" crossingEdges="J00_J01 J01_J00">
        <lane id=":J00_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="232.82,240.00 220.02,239.95" outlineShape="232.81,242.00 220.01,241.95 219.90,240.51 219.57,239.33 219.02,238.41 218.47,237.95 220.02,237.95 232.82,238.00 234.92,238.39 234.67,238.45 233.86,238.96 233.28,239.72 232.93,240.73"/>
    </edge>
    <edge id=":J00_w0" function="walkingarea">
        <lane id=":J00_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="232.81,242.00 234.81,242.00 236.81,240.18 236.99,238.19 235.71,238.19 234.67,238.45 233.86,238.96 233.28,239.72 232.93,240.73"/>
    </edge>
    <edge id=":J00_w1" function="walkingarea">
        <lane id=":J00_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.30" width="4.00" shape="238.12,225.44 238.29,223.45 234.85,220.43 232.85,220.43 233.00,221.83 233.44,223.01 234.17,223.95 235.19,224.68 236.51,225.17"/>
    </edge>
    <edge id=":J00_w2" function="walkingarea">
        <lane id=":J00_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="220.05,220.43 218.05,220.43 216.02,222.43 216.02,224.43 217.25,224.32 218.26,223.99 219.04,223.43 219.60,222.65 219.94,221.65"/>
    </edge>
    <edge id=":J00_w3" function="walkingarea">
        <lane id=":J00_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.63" width="4.00" shape="216.02,237.23 216.02,239.23 218.01,241.94 220.01,241.95 219.90,240.51 219.57,239.33 219.02,238.41 218.24,237.75 217.24,237.36"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" disallow="pedestrian" speed="7.12" length="6.04" shape="221.55,520.21 220.94,517.34 219.66,515.30 219.07,514.93"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.79" shape="221.55,520.21 220.68,498.30"/>
        <lane id=":J01_1_1" index="1" disallow="pedestrian" speed="13.89" length="21.79" shape="224.74,519.95 223.88,498.31"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" disallow="pedestrian" speed="9.20" length="5.69" shape="224.74,519.95 225.08,514.40 225.14,514.28"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" disallow="pedestrian" speed="7.12" length="4.28" shape="219.07,514.93 217.70,514.07 215.07,513.66"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" disallow="pedestrian" speed="9.20" length="14.41" shape="225.14,514.28 227.14,510.41 230.92,507.98 236.41,507.12"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" disallow="pedestrian" speed="6.43" length="4.97" shape="236.50,513.52 233.96,513.92 232.22,515.03 232.07,515.34"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.41" shape="236.50,513.52 215.07,513.66"/>
        <lane id=":J01_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.41" shape="236.45,510.32 215.07,510.46"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" disallow="pedestrian" speed="9.33" length="5.39" shape="236.45,510.32 231.10,509.65"/>
    </edge>
    <edge id=":J01_18" function="internal">
        <lane id=":J01_18_0" index="0" disallow="pedestrian" speed="6.43" length="4.29" shape="232.07,515.34 231.27,516.87 231.12,519.43"/>
    </edge>
    <edge id=":J01_19" function="internal">
        <lane id=":J01_19_0" index="0" disallow="pedestrian" speed="9.33" length="14.51" shape="231.10,509.65 230.94,509.63 227.00,507.40 224.65,503.63 223.88,498.31"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" disallow="pedestrian" speed="6.60" length="5.24" shape="230.28,498.34 230.65,500.81 231.79,502.56 232.36,502.87"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.24" shape="230.28,498.34 231.12,519.43"/>
        <lane id=":J01_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.24" shape="227.08,498.33 227.93,519.69"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" disallow="pedestrian" speed="9.29" length="3.91" shape="227.08,498.33 226.52,502.19"/>
    </edge>
    <edge id=":J01_20" function="internal">
        <lane id=":J01_20_0" index="0" disallow="pedestrian" speed="6.60" length="4.22" shape="232.36,502.87 233.70,503.60 236.37,503.92"/>
    </edge>
    <edge id=":J01_21" function="internal">
        <lane id=":J01_21_0" index="0" disallow="pedestrian" speed="9.29" length="15.54" shape="226.52,502.19 226.31,503.63 224.05,507.43 220.31,509.70 215.07,510.46"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" disallow="pedestrian" speed="6.56" length="4.90" shape="215.07,504.06 217.52,503.70 219.27,502.62 219.45,502.30"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.32" shape="215.07,504.06 236.37,503.92"/>
        <lane id=":J01_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.32" shape="215.07,507.26 236.41,507.12"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" disallow="pedestrian" speed="9.70" length="4.64" shape="215.07,507.26 219.66,507.94"/>
    </edge>
    <edge id=":J01_22" function="internal">
        <lane id=":J01_22_0" index="0" disallow="pedestrian" speed="6.56" length="4.26" shape="219.45,502.30 220.32,500.82 220.68,498.30"/>
    </edge>
    <edge id=":J01_23" function="internal">
        <lane id=":J01_23_0" index="0" disallow="pedestrian" speed="9.70" length="15.40" shape="219.66,507.94 220.32,508.04 224.21,510.37 226.74,514.25 227.93,519.69"/>
    </edge>
    <edge id=":J01_c0" function="crossing" crossingEdges="J01_J02 J02_J01">
        <lane id=":J01_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="232.55,517.31 219.79,518.34" outlineShape="232.71,519.30 219.95,520.34 219.70,518.79 219.23,517.52 218.53,516.53 218.42,516.45 219.63,516.35 232.39,515.31 234.51,515.51 234.25,515.61 233.49,516.19 232.98,517.00 232.72,518.04"/>
    </edge>
    <edge id=":J01_c1" function="crossing" crossingEdges="J01_J11 J11_J01">
        <lane id=":J01_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="234.35,502.34 234.52,515.14" outlineShape="236.35,502.32 236.52,515.12 235.26,515.25 234.25,515.61 233.49,516.19 232.98,517.00 232.92,517.26 232.52,515.17 232.35,502.37 232.33,500.46 232.37,500.58 232.99,501.35 233.86,501.90 234.98,502.22"/>
    </edge>
    <edge id=":J01_c2" function="crossing" crossingEdges="J01_J00 J00_J01">
        <lane id=":J01_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="219.07,500.30 231.87,500.34" outlineShape="219.08,498.30 231.88,498.34 232.00,499.57 232.37,500.58 232.99,501.35 233.86,501.90 233.98,501.94 231.86,502.34 219.06,502.30 217.00,502.10 217.29,502.00 218.07,501.42 218.63,500.61 218.96,499.57"/>
    </edge>
    <edge id=":J01_c3" function="crossing" crossingEdges="J01_W1 W1_J01">
        <lane id=":J01_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="217.07,515.26 217.07,502.46" outlineShape="215.07,515.26 215.07,502.46 216.29,502.34 217.29,502.00 218.07,501.42 218.63,500.61 218.71,500.34 219.07,502.46 219.07,515.26 219.05,517.27 218.53,516.53 217.60,515.82 216.45,515.40"/>
    </edge>
    <edge id=":J01_w0" function="walkingarea">
        <lane id=":J01_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.16" width="4.00" shape="215.07,515.26 215.07,517.26 217.96,520.50 219.95,520.34 219.70,518.79 219.23,517.52 218.53,516.53 217.60,515.82 216.45,515.40"/>
    </edge>
    <edge id=":J01_w1" function="walkingarea">
        <lane id=":J01_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="232.71,519.30 234.71,519.14 236.54,517.12 236.52,515.12 235.26,515.25 234.25,515.61 233.49,516.19 232.98,517.00 232.72,518.04"/>
    </edge>
    <edge id=":J01_w2" function="walkingarea">
        <lane id=":J01_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="236.35,502.32 236.32,500.32 233.88,498.35 231.88,498.34 232.00,499.57 232.37,500.58 232.99,501.35 233.86,501.90 234.98,502.22"/>
    </edge>
    <edge id=":J01_w3" function="walkingarea">
        <lane id=":J01_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="219.08,498.30 217.08,498.29 215.07,500.46 215.07,502.46 216.29,502.34 217.29,502.00 218.07,501.42 218.63,500.61 218.96,499.57"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" disallow="pedestrian" speed="6.69" length="5.22" shape="246.07,825.88 245.63,823.47 244.44,821.75 243.84,821.42"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.70" shape="246.07,825.88 245.26,811.28"/>
        <lane id=":J02_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.70" shape="249.27,825.79 248.45,811.02"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" disallow="pedestrian" speed="8.72" length="3.25" shape="249.27,825.79 249.82,822.59"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" disallow="pedestrian" speed="6.69" length="4.20" shape="243.84,821.42 242.51,820.71 239.84,820.37"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" disallow="pedestrian" speed="8.72" length="13.40" shape="249.82,822.59 249.91,822.02 252.06,819.22 255.71,817.41 260.86,816.58"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" disallow="pedestrian" speed="6.57" length="4.73" shape="261.05,819.77 258.64,820.26 256.94,821.40 256.83,821.60"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.22" shape="261.05,819.77 239.84,820.37"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" disallow="pedestrian" speed="8.86" length="5.77" shape="261.05,819.77 255.82,819.48 255.32,819.28"/>
    </edge>
    <edge id=":J02_16" function="internal">
        <lane id=":J02_16_0" index="0" disallow="pedestrian" speed="6.57" length="4.27" shape="256.83,821.60 255.95,823.19 255.67,825.63"/>
    </edge>
    <edge id=":J02_17" function="internal">
        <lane id=":J02_17_0" index="0" disallow="pedestrian" speed="8.86" length="11.56" shape="255.32,819.28 251.99,817.93 249.53,815.11 248.45,811.02"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" disallow="pedestrian" speed="6.77" length="5.32" shape="254.83,810.50 255.40,813.28 256.60,815.22 256.78,815.33"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" disallow="pedestrian" speed="13.89" length="15.06" shape="254.83,810.50 255.67,825.63"/>
        <lane id=":J02_8_1" index="1" disallow="pedestrian" speed="13.89" length="15.06" shape="251.64,810.76 252.47,825.71"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" disallow="pedestrian" speed="8.60" length="4.11" shape="251.64,810.76 251.21,814.85"/>
    </edge>
    <edge id=":J02_18" function="internal">
        <lane id=":J02_18_0" index="0" disallow="pedestrian" speed="6.77" length="4.37" shape="256.78,815.33 258.42,816.32 260.86,816.58"/>
    </edge>
    <edge id=":J02_19" function="internal">
        <lane id=":J02_19_0" index="0" disallow="pedestrian" speed="8.60" length="13.47" shape="251.21,814.85 251.20,814.97 249.08,817.97 245.30,819.77 239.84,820.37"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" disallow="pedestrian" speed="6.42" length="5.02" shape="239.84,817.17 242.39,816.80 244.15,815.70 244.32,815.37"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.03" shape="239.84,817.17 260.86,816.58"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" disallow="pedestrian" speed="8.82" length="5.47" shape="239.84,817.17 245.28,817.70"/>
    </edge>
    <edge id=":J02_20" function="internal">
        <lane id=":J02_20_0" index="0" disallow="pedestrian" speed="6.42" length="4.29" shape="244.32,815.37 245.10,813.86 245.26,811.28"/>
    </edge>
    <edge id=":J02_21" function="internal">
        <lane id=":J02_21_0" index="0" disallow="pedestrian" speed="8.82" length="11.66" shape="245.28,817.70 249.20,819.31 251.60,821.97 252.47,825.71"/>
    </edge>
    <edge id=":J02_c0" function="crossing" crossingEdges="J02_J03 J03_J02">
        <lane id=":J02_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="257.22,823.59 244.42,823.92" outlineShape="257.27,825.59 244.47,825.92 244.32,824.71 243.91,823.72 243.26,822.96 242.37,822.41 241.23,822.08 240.47,822.02 260.21,821.51 259.93,821.55 258.94,821.94 258.18,822.54 257.65,823.35 257.35,824.36"/>
    </edge>
    <edge id=":J02_c1" function="crossing" crossingEdges="J02_J12 J12_J02">
        <lane id=":J02_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="258.77,815.10 259.14,821.49" outlineShape="260.77,814.98 261.14,821.37 259.93,821.55 258.94,821.94 258.18,822.54 257.65,823.35 257.55,823.69 257.14,821.60 256.77,815.21 257.08,813.04 257.71,813.94 258.53,814.57 259.55,814.92"/>
    </edge>
    <edge id=":J02_c2" function="crossing" crossingEdges="J02_J01 J01_J02">
        <lane id=":J02_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="243.83,813.41 256.59,812.37" outlineShape="243.67,811.41 256.43,810.37 256.66,811.85 257.08,813.04 257.71,813.94 258.11,814.25 256.75,814.36 243.99,815.40 241.87,815.19 242.12,815.11 242.88,814.53 243.39,813.72 243.66,812.68"/>
    </edge>
    <edge id=":J02_c3" function="crossing" crossingEdges="J02_W2 W2_J02">
        <lane id=":J02_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="241.84,821.97 241.84,815.57" outlineShape="239.84,821.97 239.84,815.57 241.10,815.45 242.12,815.11 242.88,814.53 243.39,813.72 243.46,813.47 243.84,815.57 243.84,821.97 243.84,823.64 243.26,822.96 242.37,822.41 241.23,822.08"/>
    </edge>
    <edge id=":J02_w0" function="walkingarea">
        <lane id=":J02_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.56" width="4.00" shape="239.84,821.97 239.84,823.97 242.47,825.97 244.47,825.92 244.32,824.71 243.91,823.72 243.26,822.96 242.37,822.41 241.23,822.08"/>
    </edge>
    <edge id=":J02_w1" function="walkingarea">
        <lane id=":J02_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="257.27,825.59 259.27,825.53 261.25,823.37 261.14,821.37 259.93,821.55 258.94,821.94 258.18,822.54 257.65,823.35 257.35,824.36"/>
    </edge>
    <edge id=":J02_w2" function="walkingarea">
        <lane id=":J02_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.72" width="4.00" shape="260.77,814.98 260.65,812.98 258.42,810.21 256.43,810.37 256.66,811.85 257.08,813.04 257.71,813.94 258.53,814.57 259.55,814.92"/>
    </edge>
    <edge id=":J02_w3" function="walkingarea">
        <lane id=":J02_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="243.67,811.41 241.68,811.58 239.84,813.57 239.84,815.57 241.10,815.45 242.12,815.11 242.88,814.53 243.39,813.72 243.66,812.68"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" disallow="pedestrian" speed="6.56" length="9.21" shape="254.88,1176.54 254.52,1174.09 253.42,1172.34 251.61,1171.29 249.06,1170.94"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" disallow="pedestrian" speed="13.89" length="20.97" shape="254.88,1176.54 254.61,1155.61"/>
        <lane id=":J03_1_1" index="1" disallow="pedestrian" speed="13.89" length="20.97" shape="258.08,1176.54 257.80,1155.53"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" disallow="pedestrian" speed="9.54" length="19.71" shape="258.08,1176.54 258.84,1171.29 261.12,1167.44 264.91,1164.99 270.23,1163.95"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" disallow="pedestrian" speed="6.89" length="5.54" shape="270.59,1170.34 267.91,1170.85 266.01,1172.06 265.72,1172.54"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.45" shape="270.59,1170.34 249.06,1170.94"/>
        <lane id=":J03_5_1" index="1" disallow="pedestrian" speed="13.89" length="21.45" shape="270.41,1167.14 249.06,1167.74"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" disallow="pedestrian" speed="9.23" length="5.41" shape="270.41,1167.14 265.01,1166.68"/>
    </edge>
    <edge id=":J03_16" function="internal">
        <lane id=":J03_16_0" index="0" disallow="pedestrian" speed="6.89" length="4.27" shape="265.72,1172.54 264.86,1173.95 264.48,1176.54"/>
    </edge>
    <edge id=":J03_17" function="internal">
        <lane id=":J03_17_0" index="0" disallow="pedestrian" speed="9.23" length="14.26" shape="265.01,1166.68 261.11,1164.58 258.71,1160.87 257.80,1155.53"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" disallow="pedestrian" speed="6.47" length="9.13" shape="264.20,1155.36 264.62,1157.84 265.74,1159.57 267.55,1160.54 270.05,1160.75"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" disallow="pedestrian" speed="13.89" length="21.14" shape="264.20,1155.36 264.48,1176.54"/>
        <lane id=":J03_9_1" index="1" disallow="pedestrian" speed="13.89" length="21.14" shape="261.00,1155.45 261.28,1176.54"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" disallow="pedestrian" speed="9.24" length="19.66" shape="261.00,1155.45 260.38,1160.83 258.18,1164.67 254.40,1166.97 249.06,1167.74"/>
    </edge>
    <edge id=":J03_12" function="internal">
        <lane id=":J03_12_0" index="0" disallow="pedestrian" speed="6.49" length="4.87" shape="249.06,1161.34 251.54,1160.98 253.29,1159.91 253.44,1159.64"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" disallow="pedestrian" speed="13.89" length="21.09" shape="249.06,1161.34 270.05,1160.75"/>
        <lane id=":J03_13_1" index="1" disallow="pedestrian" speed="13.89" length="21.09" shape="249.06,1164.54 270.23,1163.95"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" disallow="pedestrian" speed="9.30" length="4.27" shape="249.06,1164.54 253.29,1165.13"/>
    </edge>
    <edge id=":J03_18" function="internal">
        <lane id=":J03_18_0" index="0" disallow="pedestrian" speed="6.49" length="4.28" shape="253.44,1159.64 254.31,1158.12 254.61,1155.61"/>
    </edge>
    <edge id=":J03_19" function="internal">
        <lane id=":J03_19_0" index="0" disallow="pedestrian" speed="9.30" length="15.26" shape="253.29,1165.13 254.41,1165.29 258.22,1167.54 260.52,1171.29 261.28,1176.54"/>
    </edge>
    <edge id=":J03_c0" function="crossing" crossingEdges="J03_N0 N0_J03">
        <lane id=":J03_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="266.08,1174.54 253.28,1174.54" outlineShape="266.08,1176.54 253.18,1176.54 253.16,1175.32 252.81,1174.32 252.22,1173.54 251.40,1172.98 251.16,1172.91 253.28,1172.54 266.08,1172.54 268.11,1172.57 267.23,1173.22 266.59,1174.10 266.21,1175.20"/>
    </edge>
    <edge id=":J03_c1" function="crossing" crossingEdges="J03_J13 J13_J03">
        <lane id=":J03_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="267.96,1159.27 268.68,1172.05" outlineShape="269.96,1159.16 270.67,1171.94 270.68,1172.04 270.67,1171.94 269.27,1172.14 268.12,1172.56 267.23,1173.22 266.78,1173.84 266.68,1172.16 265.97,1159.38 266.20,1157.26 266.31,1157.55 266.89,1158.31 267.70,1158.83 268.72,1159.11"/>
    </edge>
    <edge id=":J03_c2" function="crossing" crossingEdges="J03_J02 J02_J03">
        <lane id=":J03_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="253.06,1157.65 265.85,1157.32" outlineShape="253.01,1155.65 265.80,1155.32 265.90,1155.32 265.95,1156.56 266.31,1157.55 266.89,1158.31 267.70,1158.83 268.00,1158.92 265.91,1159.32 253.11,1159.65 251.00,1159.39 251.30,1159.29 252.07,1158.72 252.61,1157.92 252.93,1156.90"/>
    </edge>
    <edge id=":J03_c3" function="crossing" crossingEdges="J03_W3 W3_J03">
        <lane id=":J03_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="251.06,1172.54 251.06,1159.74" outlineShape="249.06,1172.64 249.06,1159.64 250.30,1159.63 251.30,1159.29 252.07,1158.72 252.61,1157.92 252.70,1157.63 253.06,1159.74 253.06,1172.54 252.91,1174.59 252.81,1174.32 252.22,1173.54 251.40,1172.98 250.35,1172.65"/>
    </edge>
    <edge id=":J03_w0" function="walkingarea">
        <lane id=":J03_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="249.06,1172.54 249.06,1174.54 251.28,1176.54 253.28,1176.54 253.16,1175.32 252.81,1174.32 252.22,1173.54 251.40,1172.98 250.35,1172.65"/>
    </edge>
    <edge id=":J03_w1" function="walkingarea">
        <lane id=":J03_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.82" width="4.00" shape="266.08,1176.54 268.08,1176.54 270.79,1173.93 270.67,1171.94 269.27,1172.14 268.12,1172.56 267.23,1173.22 266.59,1174.10 266.21,1175.20"/>
    </edge>
    <edge id=":J03_w2" function="walkingarea">
        <lane id=":J03_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="269.96,1159.16 269.85,1157.16 267.80,1155.27 265.80,1155.32 265.95,1156.56 266.31,1157.55 266.89,1158.31 267.70,1158.83 268.72,1159.11"/>
    </edge>
    <edge id=":J03_w3" function="walkingarea">
        <lane id=":J03_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="253.01,1155.65 251.01,1155.71 249.06,1157.74 249.06,1159.74 250.30,1159.63 251.30,1159.29 252.07,1158.72 252.61,1157.92 252.93,1156.90"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" disallow="pedestrian" speed="6.48" length="4.84" shape="557.83,264.68 555.34,264.93 553.54,265.93 553.39,266.16"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.53" shape="557.83,264.68 542.26,263.65"/>
        <lane id=":J10_1_1" index="1" disallow="pedestrian" speed="13.89" length="15.53" shape="557.97,261.49 542.54,260.46"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" disallow="pedestrian" speed="8.98" length="3.92" shape="557.97,261.49 554.16,260.57"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" disallow="pedestrian" speed="6.48" length="4.28" shape="553.39,266.16 552.45,267.66 552.05,270.14"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" disallow="pedestrian" speed="8.98" length="13.62" shape="554.16,260.57 554.06,260.54 551.26,258.09 549.58,254.14 549.02,248.68"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" disallow="pedestrian" speed="6.90" length="5.70" shape="552.22,248.68 552.60,251.39 553.73,253.36 554.30,253.74"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" disallow="pedestrian" speed="13.89" length="21.46" shape="552.22,248.68 552.05,270.14"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" disallow="pedestrian" speed="8.59" length="5.73" shape="552.22,248.68 551.62,254.15 551.52,254.35"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" disallow="pedestrian" speed="6.90" length="4.25" shape="554.30,253.74 555.61,254.60 558.25,255.09"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" disallow="pedestrian" speed="8.59" length="11.92" shape="551.52,254.35 549.80,257.94 546.78,260.05 542.54,260.46"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" disallow="pedestrian" speed="6.41" length="5.04" shape="543.11,254.09 545.70,253.94 547.54,253.00 547.74,252.68"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" disallow="pedestrian" speed="13.89" length="15.24" shape="543.11,254.09 558.25,255.09"/>
        <lane id=":J10_8_1" index="1" disallow="pedestrian" speed="13.89" length="15.24" shape="542.83,257.27 558.11,258.29"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" disallow="pedestrian" speed="9.12" length="3.63" shape="542.83,257.27 546.33,258.22"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" disallow="pedestrian" speed="6.41" length="4.29" shape="547.74,252.68 548.65,251.24 549.02,248.68"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" disallow="pedestrian" speed="9.12" length="14.08" shape="546.33,258.22 546.93,258.39 549.84,260.91 551.55,264.82 552.05,270.14"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" disallow="pedestrian" speed="7.10" length="6.19" shape="548.85,270.09 548.47,267.49 547.25,265.55 546.17,264.88"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" disallow="pedestrian" speed="13.89" length="21.41" shape="548.85,270.09 549.02,248.68"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" disallow="pedestrian" speed="8.65" length="5.47" shape="548.85,270.09 549.50,264.78 549.56,264.67"/>
    </edge>
    <edge id=":J10_20" function="internal">
        <lane id=":J10_20_0" index="0" disallow="pedestrian" speed="7.10" length="4.15" shape="546.17,264.88 545.18,264.27 542.26,263.65"/>
    </edge>
    <edge id=":J10_21" function="internal">
        <lane id=":J10_21_0" index="0" disallow="pedestrian" speed="8.65" length="11.62" shape="549.56,264.67 551.26,261.04 554.13,258.88 558.11,258.29"/>
    </edge>
    <edge id=":J10_c0" function="crossing" crossingEdges="J10_J20 J20_J10">
        <lane id=":J10_c0_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="556.32,253.41 555.77,266.20" outlineShape="558.32,253.49 557.77,266.28 556.53,266.34 555.51,266.64 554.71,267.17 554.14,267.93 554.03,268.23 553.77,266.11 554.32,253.32 554.40,251.39 554.94,252.19 555.82,252.87 556.94,253.31"/>
    </edge>
    <edge id=":J10_c1" function="crossing" crossingEdges="J10_S1 S1_J10">
        <lane id=":J10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="547.42,250.68 553.82,250.68" outlineShape="547.42,248.68 553.82,248.68 553.94,250.09 554.32,251.27 554.94,252.19 555.56,252.68 553.82,252.68 547.42,252.68 545.33,252.29 545.57,252.23 546.38,251.72 546.96,250.96 547.30,249.94"/>
    </edge>
    <edge id=":J10_c2" function="crossing" crossingEdges="J10_J00 J00_J10">
        <lane id=":J10_c2_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="544.11,265.42 545.24,252.67" outlineShape="542.12,265.24 543.25,252.49 544.52,252.49 545.57,252.23 546.38,251.72 546.96,250.96 547.04,250.72 547.24,252.84 546.11,265.59 546.01,266.68 545.00,265.98 543.71,265.50"/>
    </edge>
    <edge id=":J10_c3" function="crossing" crossingEdges="J10_J11 J11_J10">
        <lane id=":J10_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="553.68,268.16 547.28,268.06" outlineShape="553.65,270.16 547.25,270.06 547.13,268.72 546.71,267.59 546.00,266.68 545.24,266.14 547.32,266.06 553.71,266.16 555.82,266.55 555.51,266.64 554.71,267.17 554.14,267.93 553.78,268.93"/>
    </edge>
    <edge id=":J10_w0" function="walkingarea">
        <lane id=":J10_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="553.65,270.16 555.65,270.20 557.68,268.28 557.77,266.28 556.53,266.34 555.51,266.64 554.71,267.17 554.14,267.93 553.78,268.93"/>
    </edge>
    <edge id=":J10_w1" function="walkingarea">
        <lane id=":J10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.87" width="4.00" shape="558.32,253.49 558.40,251.50 555.82,248.68 553.82,248.68 553.94,250.09 554.32,251.27 554.94,252.19 555.82,252.87 556.94,253.31"/>
    </edge>
    <edge id=":J10_w2" function="walkingarea">
        <lane id=":J10_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="547.42,248.68 545.42,248.68 543.43,250.50 543.25,252.49 544.52,252.49 545.57,252.23 546.38,251.72 546.96,250.96 547.30,249.94"/>
    </edge>
    <edge id=":J10_w3" function="walkingarea">
        <lane id=":J10_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.16" width="4.00" shape="542.12,265.24 541.94,267.23 545.25,270.03 547.25,270.06 547.13,268.72 546.71,267.59 546.00,266.68 545.00,265.98 543.71,265.50"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" disallow="pedestrian" speed="7.08" length="5.93" shape="546.07,516.24 545.46,513.30 544.20,511.22 543.79,510.95"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.85" shape="546.07,516.24 545.55,510.03 545.27,505.35 545.18,500.65 545.24,494.42"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" disallow="pedestrian" speed="8.54" length="5.76" shape="546.07,516.24 546.23,510.48"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" disallow="pedestrian" speed="7.08" length="4.34" shape="543.79,510.95 542.31,509.98 539.77,509.59"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" disallow="pedestrian" speed="8.54" length="12.70" shape="546.23,510.48 547.86,506.50 550.96,504.29 555.53,503.87"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" disallow="pedestrian" speed="6.34" length="5.35" shape="554.98,510.24 552.27,510.40 550.41,511.40 550.16,511.87"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.39" shape="554.98,510.24 550.47,509.85 547.39,509.63 544.29,509.56 539.77,509.59"/>
        <lane id=":J11_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.39" shape="555.26,507.06 550.66,506.65 547.51,506.43 544.35,506.36 539.73,506.39"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" disallow="pedestrian" speed="9.21" length="4.42" shape="555.26,507.06 550.97,505.97"/>
    </edge>
    <edge id=":J11_16" function="internal">
        <lane id=":J11_16_0" index="0" disallow="pedestrian" speed="6.34" length="4.29" shape="550.16,511.87 549.41,513.25 549.26,515.96"/>
    </edge>
    <edge id=":J11_17" function="internal">
        <lane id=":J11_17_0" index="0" disallow="pedestrian" speed="9.21" length="13.67" shape="550.97,505.97 550.80,505.93 547.65,503.45 545.79,499.62 545.24,494.42"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" disallow="pedestrian" speed="7.23" length="6.69" shape="548.43,494.47 548.86,496.95 550.23,498.80 551.88,499.69"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.52" shape="548.43,494.47 548.37,500.65 548.46,505.23 548.74,509.81 549.26,515.96"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" disallow="pedestrian" speed="8.70" length="5.46" shape="548.43,494.47 547.82,499.65 547.72,499.88"/>
    </edge>
    <edge id=":J11_18" function="internal">
        <lane id=":J11_18_0" index="0" disallow="pedestrian" speed="7.23" length="4.08" shape="551.88,499.69 552.55,500.05 555.81,500.68"/>
    </edge>
    <edge id=":J11_19" function="internal">
        <lane id=":J11_19_0" index="0" disallow="pedestrian" speed="8.70" length="11.14" shape="547.72,499.88 546.16,503.36 543.47,505.60 539.73,506.39"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" disallow="pedestrian" speed="6.54" length="4.66" shape="539.65,499.99 542.06,499.62 543.79,498.56 543.89,498.40"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" disallow="pedestrian" speed="13.89" length="16.03" shape="539.65,499.99 544.45,499.96 547.74,500.03 551.02,500.26 555.81,500.68"/>
        <lane id=":J11_11_1" index="1" disallow="pedestrian" speed="13.89" length="16.03" shape="539.69,503.19 544.40,503.16 547.62,503.23 550.84,503.46 555.53,503.87"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" disallow="pedestrian" speed="9.13" length="3.52" shape="539.69,503.19 543.14,503.88"/>
    </edge>
    <edge id=":J11_20" function="internal">
        <lane id=":J11_20_0" index="0" disallow="pedestrian" speed="6.54" length="4.28" shape="543.89,498.40 544.85,496.83 545.24,494.42"/>
    </edge>
    <edge id=":J11_21" function="internal">
        <lane id=":J11_21_0" index="0" disallow="pedestrian" speed="9.13" length="14.20" shape="543.14,503.88 543.46,503.95 546.30,506.33 548.24,510.33 549.26,515.96"/>
    </edge>
    <edge id=":J11_c0" function="crossing" crossingEdges="J11_J12 J12_J11">
        <lane id=":J11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="550.68,513.83 544.30,514.39" outlineShape="550.85,515.82 544.48,516.38 544.22,514.78 543.75,513.47 543.09,512.48 544.13,512.39 550.50,511.84 552.60,512.07 552.45,512.11 551.66,512.64 551.13,513.44 550.86,514.50"/>
    </edge>
    <edge id=":J11_c1" function="crossing" crossingEdges="J11_J21 J21_J11">
        <lane id=":J11_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="553.96,498.91 552.85,511.66" outlineShape="555.95,499.09 554.84,511.84 554.83,511.94 554.84,511.84 553.51,511.84 552.45,512.11 551.66,512.64 551.13,513.44 551.09,513.59 550.85,511.49 551.97,498.74 552.03,498.00 552.64,498.34 554.13,498.81"/>
    </edge>
    <edge id=":J11_c2" function="crossing" crossingEdges="J11_J10 J10_J11">
        <lane id=":J11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="543.60,496.40 550.00,496.50" outlineShape="543.64,494.40 550.03,494.50 550.18,495.76 550.66,496.82 551.48,497.68 552.64,498.34 553.30,498.55 540.11,498.34 540.84,498.27 541.83,497.92 542.60,497.37 543.16,496.59 543.51,495.60"/>
    </edge>
    <edge id=":J11_c3" function="crossing" crossingEdges="J11_J01 J01_J11">
        <lane id=":J11_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="541.80,511.16 541.63,498.36" outlineShape="539.80,511.19 539.63,498.39 540.84,498.27 541.83,497.92 542.60,497.37 543.16,496.59 543.51,495.60 543.58,494.88 543.83,513.68 543.75,513.47 543.08,512.46 542.19,511.74 541.10,511.32"/>
    </edge>
    <edge id=":J11_w0" function="walkingarea">
        <lane id=":J11_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.13" width="4.00" shape="539.80,511.19 539.82,513.19 542.48,516.55 544.48,516.38 544.22,514.78 543.75,513.47 543.08,512.46 542.19,511.74 541.10,511.32"/>
    </edge>
    <edge id=":J11_w1" function="walkingarea">
        <lane id=":J11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="550.85,515.82 552.84,515.65 554.66,513.83 554.84,511.84 553.51,511.84 552.45,512.11 551.66,512.64 551.13,513.44 550.86,514.50"/>
    </edge>
    <edge id=":J11_w2" function="walkingarea">
        <lane id=":J11_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.46" width="4.00" shape="555.95,499.09 556.13,497.09 552.03,494.53 550.03,494.50 550.18,495.76 550.66,496.82 551.48,497.68 552.64,498.34 554.13,498.81"/>
    </edge>
    <edge id=":J11_w3" function="walkingarea">
        <lane id=":J11_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="543.64,494.40 541.64,494.37 539.60,496.39 539.63,498.39 540.84,498.27 541.83,497.92 542.60,497.37 543.16,496.59 543.51,495.60"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" disallow="pedestrian" speed="7.57" length="6.63" shape="579.75,801.12 577.15,801.76 575.18,803.19 574.41,804.49"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" disallow="pedestrian" speed="13.89" length="15.36" shape="579.75,801.12 564.43,802.22"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" disallow="pedestrian" speed="8.03" length="4.16" shape="579.75,801.12 575.87,800.89 575.63,800.77"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.12" shape="574.41,804.49 573.87,805.40 573.19,808.39"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" disallow="pedestrian" speed="8.03" length="10.16" shape="575.63,800.77 572.98,799.46 571.10,796.82 570.21,792.96"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" disallow="pedestrian" speed="6.55" length="4.86" shape="573.39,792.68 573.96,795.16 575.16,796.86 575.37,796.97"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.75" shape="573.39,792.68 573.77,797.34 573.85,800.54 573.66,803.74 573.19,808.39"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" disallow="pedestrian" speed="8.13" length="3.97" shape="573.39,792.68 573.13,796.64"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" disallow="pedestrian" speed="6.55" length="4.30" shape="575.37,796.97 577.00,797.78 579.47,797.93"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" disallow="pedestrian" speed="8.13" length="11.05" shape="573.13,796.64 571.54,799.55 568.65,801.41 564.43,802.22"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" disallow="pedestrian" speed="6.67" length="5.38" shape="564.25,799.02 567.04,798.50 568.96,797.32 569.11,797.07"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.27" shape="564.25,799.02 579.47,797.93"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" disallow="pedestrian" speed="7.87" length="4.32" shape="564.25,799.02 568.55,799.39"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" disallow="pedestrian" speed="6.67" length="4.36" shape="569.11,797.07 570.02,795.47 570.21,792.96"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" disallow="pedestrian" speed="7.87" length="11.07" shape="568.55,799.39 571.47,801.07 573.02,804.07 573.19,808.39"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" disallow="pedestrian" speed="6.35" length="5.30" shape="570.01,808.06 569.90,805.37 568.94,803.50 568.50,803.24"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.14" shape="570.01,808.06 570.46,803.59 570.65,800.51 570.56,797.44 570.21,792.96"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" disallow="pedestrian" speed="8.90" length="4.55" shape="570.01,808.06 570.97,803.90 571.12,803.66"/>
    </edge>
    <edge id=":J12_18" function="internal">
        <lane id=":J12_18_0" index="0" disallow="pedestrian" speed="6.35" length="4.29" shape="568.50,803.24 567.11,802.45 564.43,802.22"/>
    </edge>
    <edge id=":J12_19" function="internal">
        <lane id=":J12_19_0" index="0" disallow="pedestrian" speed="8.90" length="10.67" shape="571.12,803.66 572.86,800.83 575.70,798.84 579.47,797.93"/>
    </edge>
    <edge id=":J12_c0" function="crossing" crossingEdges="J12_J22 J22_J12">
        <lane id=":J12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="577.34,796.51 577.90,802.89" outlineShape="579.33,796.34 579.89,802.71 578.49,802.98 577.31,803.54 576.34,804.37 576.06,804.80 575.91,803.06 575.35,796.68 575.52,794.55 575.63,794.81 576.26,795.56 577.08,796.07 578.11,796.33"/>
    </edge>
    <edge id=":J12_c1" function="crossing" crossingEdges="J12_J11 J11_J12">
        <lane id=":J12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="568.79,795.09 575.16,794.54" outlineShape="568.61,793.10 574.99,792.55 575.21,793.80 575.63,794.81 576.26,795.56 577.08,796.07 577.38,796.14 575.34,796.53 568.96,797.09 566.79,796.82 567.67,796.20 568.27,795.38 568.59,794.35"/>
    </edge>
    <edge id=":J12_c2" function="crossing" crossingEdges="J12_J02 J02_J12">
        <lane id=":J12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="566.52,803.70 566.15,797.31" outlineShape="564.52,803.81 564.15,797.42 564.15,797.32 564.15,797.42 565.61,797.23 566.79,796.82 567.67,796.20 568.06,795.68 568.15,797.19 568.52,803.58 568.22,805.68 568.18,805.51 567.67,804.71 566.89,804.15 565.84,803.86"/>
    </edge>
    <edge id=":J12_c3" function="crossing" crossingEdges="J12_J13 J13_J12">
        <lane id=":J12_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="574.99,806.56 568.62,805.90" outlineShape="574.78,808.55 568.42,807.89 568.43,806.58 568.18,805.51 567.67,804.71 566.89,804.15 566.73,804.11 568.83,803.91 575.20,804.57 576.14,804.67 575.60,805.48 575.08,806.88"/>
    </edge>
    <edge id=":J12_w0" function="walkingarea">
        <lane id=":J12_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.59" width="4.00" shape="574.78,808.55 576.77,808.76 580.07,804.70 579.89,802.71 578.49,802.98 577.31,803.54 576.34,804.37 575.60,805.48 575.08,806.88"/>
    </edge>
    <edge id=":J12_w1" function="walkingarea">
        <lane id=":J12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="579.33,796.34 579.16,794.34 576.98,792.37 574.99,792.55 575.21,793.80 575.63,794.81 576.26,795.56 577.08,796.07 578.11,796.33"/>
    </edge>
    <edge id=":J12_w2" function="walkingarea">
        <lane id=":J12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.66" width="4.00" shape="568.61,793.10 566.62,793.28 564.04,795.43 564.15,797.42 565.61,797.23 566.79,796.82 567.67,796.20 568.27,795.38 568.59,794.35"/>
    </edge>
    <edge id=":J12_w3" function="walkingarea">
        <lane id=":J12_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="564.52,803.81 564.64,805.81 566.43,807.68 568.42,807.89 568.43,806.58 568.18,805.51 567.67,804.71 566.89,804.15 565.84,803.86"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" disallow="pedestrian" speed="6.45" length="9.24" shape="534.37,1161.45 534.01,1158.92 532.92,1157.15 531.11,1156.16 528.57,1155.94"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.52" shape="534.37,1161.45 534.40,1155.27 534.54,1150.69 534.87,1146.12 535.48,1139.97"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" disallow="pedestrian" speed="8.62" length="17.38" shape="534.37,1161.45 534.96,1156.05 536.72,1152.27 539.65,1150.11 543.76,1149.58"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" disallow="pedestrian" speed="6.44" length="9.23" shape="543.38,1155.97 540.84,1156.18 539.02,1157.17 537.93,1158.92 537.57,1161.45"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.01" shape="543.38,1155.97 538.99,1155.72 535.98,1155.64 532.97,1155.71 528.57,1155.94"/>
        <lane id=":J13_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.01" shape="543.57,1152.78 539.07,1152.52 535.98,1152.43 532.90,1152.51 528.39,1152.75"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" disallow="pedestrian" speed="8.66" length="17.34" shape="543.57,1152.78 539.55,1151.77 536.87,1149.30 535.51,1145.37 535.48,1139.97"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" disallow="pedestrian" speed="6.49" length="9.29" shape="538.66,1140.31 538.77,1142.84 539.69,1144.69 541.42,1145.88 543.95,1146.39"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.18" shape="538.66,1140.31 538.05,1146.40 537.73,1150.86 537.60,1155.32 537.57,1161.45"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" disallow="pedestrian" speed="9.45" length="17.74" shape="538.66,1140.31 537.55,1145.56 535.47,1149.38 532.42,1151.78 528.39,1152.75"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" disallow="pedestrian" speed="7.49" length="10.82" shape="528.04,1146.36 531.06,1145.81 533.31,1144.57 534.78,1142.62 535.48,1139.97"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" disallow="pedestrian" speed="13.89" length="15.75" shape="528.04,1146.36 532.76,1146.11 536.00,1146.03 539.23,1146.12 543.95,1146.39"/>
        <lane id=":J13_11_1" index="1" disallow="pedestrian" speed="13.89" length="15.75" shape="528.22,1149.55 532.83,1149.31 535.99,1149.23 539.15,1149.32 543.76,1149.58"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" disallow="pedestrian" speed="8.63" length="17.37" shape="528.22,1149.55 532.31,1150.10 535.23,1152.26 536.99,1156.05 537.57,1161.45"/>
    </edge>
    <edge id=":J13_c0" function="crossing" crossingEdges="J13_N1 N1_J13">
        <lane id=":J13_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="539.17,1159.45 532.77,1159.45" outlineShape="539.17,1161.45 532.77,1161.45 532.66,1160.19 532.31,1159.17 531.74,1158.40 530.94,1157.87 530.67,1157.79 532.77,1157.45 539.17,1157.45 541.27,1157.82 541.00,1157.89 540.20,1158.42 539.63,1159.18 539.28,1160.19"/>
    </edge>
    <edge id=":J13_c1" function="crossing" crossingEdges="J13_J23 J23_J13">
        <lane id=":J13_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="542.05,1144.67 541.29,1157.45" outlineShape="544.05,1144.79 543.29,1157.57 542.03,1157.61 541.00,1157.89 540.20,1158.42 539.63,1159.18 539.54,1159.45 539.29,1157.33 540.06,1144.55 540.43,1142.50 540.49,1142.76 540.99,1143.59 541.75,1144.20 542.77,1144.60"/>
    </edge>
    <edge id=":J13_c2" function="crossing" crossingEdges="J13_J12 J12_J13">
        <lane id=":J13_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="533.68,1141.80 540.05,1142.46" outlineShape="533.89,1139.81 540.25,1140.47 540.24,1141.72 540.49,1142.76 540.99,1143.59 541.75,1144.20 541.97,1144.29 539.84,1144.45 533.47,1143.79 531.77,1143.61 532.16,1143.37 533.01,1142.42 533.59,1141.24"/>
    </edge>
    <edge id=":J13_c3" function="crossing" crossingEdges="J13_J03 J03_J13">
        <lane id=":J13_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="530.66,1157.43 529.95,1144.65" outlineShape="528.66,1157.54 527.95,1144.76 529.63,1144.54 531.03,1144.07 531.89,1143.54 531.94,1144.53 532.66,1157.31 532.40,1159.43 532.31,1159.17 531.74,1158.40 530.94,1157.87 529.92,1157.58"/>
    </edge>
    <edge id=":J13_w0" function="walkingarea">
        <lane id=":J13_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="528.66,1157.54 528.77,1159.53 530.77,1161.45 532.77,1161.45 532.66,1160.19 532.31,1159.17 531.74,1158.40 530.94,1157.87 529.92,1157.58"/>
    </edge>
    <edge id=":J13_w1" function="walkingarea">
        <lane id=":J13_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="539.17,1161.45 541.17,1161.45 543.17,1159.57 543.29,1157.57 542.03,1157.61 541.00,1157.89 540.20,1158.42 539.63,1159.18 539.28,1160.19"/>
    </edge>
    <edge id=":J13_w2" function="walkingarea">
        <lane id=":J13_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.37" width="4.00" shape="544.05,1144.79 544.17,1142.80 542.24,1140.68 540.25,1140.47 540.24,1141.72 540.49,1142.76 540.99,1143.59 541.75,1144.20 542.77,1144.60"/>
    </edge>
    <edge id=":J13_w3" function="walkingarea">
        <lane id=":J13_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.58" width="4.00" shape="533.89,1139.81 531.90,1139.60 527.84,1142.76 527.95,1144.76 529.63,1144.54 531.03,1144.07 532.16,1143.37 533.01,1142.42 533.59,1141.24"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" disallow="pedestrian" speed="6.82" length="5.49" shape="860.24,283.37 859.84,280.87 858.68,279.04 858.00,278.63"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.05" shape="860.24,283.37 860.21,262.32"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" disallow="pedestrian" speed="8.67" length="5.58" shape="860.24,283.37 860.77,278.11 860.89,277.84"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" disallow="pedestrian" speed="6.82" length="4.20" shape="858.00,278.63 856.75,277.89 854.04,277.42"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" disallow="pedestrian" speed="8.67" length="11.30" shape="860.89,277.84 862.42,274.35 865.17,272.10 869.03,271.35"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" disallow="pedestrian" speed="6.50" length="4.76" shape="869.03,277.75 866.58,278.10 864.83,279.15 864.71,279.36"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.92" shape="869.03,277.75 854.04,277.42"/>
        <lane id=":J20_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.92" shape="869.03,274.55 854.18,274.22"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" disallow="pedestrian" speed="8.72" length="3.82" shape="869.03,274.55 865.28,273.81"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" disallow="pedestrian" speed="6.50" length="4.28" shape="864.71,279.36 863.78,280.91 863.44,283.36"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" disallow="pedestrian" speed="8.72" length="13.24" shape="865.28,273.81 865.17,273.79 862.42,271.49 860.76,267.67 860.21,262.32"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" disallow="pedestrian" speed="6.57" length="4.93" shape="863.41,262.32 863.76,264.87 864.82,266.69 865.03,266.83"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.04" shape="863.41,262.32 863.44,283.36"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" disallow="pedestrian" speed="8.63" length="5.57" shape="863.41,262.32 862.83,267.68 862.76,267.84"/>
    </edge>
    <edge id=":J20_18" function="internal">
        <lane id=":J20_18_0" index="0" disallow="pedestrian" speed="6.57" length="4.30" shape="865.03,266.83 866.57,267.79 869.03,268.15"/>
    </edge>
    <edge id=":J20_19" function="internal">
        <lane id=":J20_19_0" index="0" disallow="pedestrian" speed="8.63" length="11.66" shape="862.76,267.84 861.10,271.45 858.22,273.63 854.18,274.22"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" disallow="pedestrian" speed="6.46" length="4.89" shape="854.46,267.83 856.97,267.58 858.77,266.58 858.93,266.32"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.65" shape="854.46,267.83 869.03,268.15"/>
        <lane id=":J20_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.65" shape="854.32,271.03 869.03,271.35"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" disallow="pedestrian" speed="8.91" length="3.53" shape="854.32,271.03 857.76,271.82"/>
    </edge>
    <edge id=":J20_20" function="internal">
        <lane id=":J20_20_0" index="0" disallow="pedestrian" speed="6.46" length="4.29" shape="858.93,266.32 859.85,264.82 860.21,262.32"/>
    </edge>
    <edge id=":J20_21" function="internal">
        <lane id=":J20_21_0" index="0" disallow="pedestrian" speed="8.91" length="13.70" shape="857.76,271.82 858.30,271.94 861.14,274.30 862.86,278.11 863.44,283.36"/>
    </edge>
    <edge id=":J20_c0" function="crossing" crossingEdges="J20_J21 J21_J20">
        <lane id=":J20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="865.03,281.36 858.63,281.37" outlineShape="865.04,283.36 858.64,283.37 858.50,282.10 858.11,281.04 857.47,280.21 856.56,279.59 858.63,279.37 865.03,279.36 867.14,279.68 866.81,279.80 866.03,280.35 865.48,281.13 865.14,282.13"/>
    </edge>
    <edge id=":J20_c1" function="crossing" crossingEdges="J20_E0 E0_J20">
        <lane id=":J20_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="867.03,266.55 867.03,279.35" outlineShape="869.03,266.55 869.03,279.35 867.81,279.46 866.81,279.80 866.03,280.35 865.48,281.13 865.37,281.46 865.03,279.35 865.03,266.55 865.38,264.44 865.46,264.67 866.02,265.49 866.80,266.08 867.80,266.43"/>
    </edge>
    <edge id=":J20_c2" function="crossing" crossingEdges="J20_S2 S2_J20">
        <lane id=":J20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="858.61,264.32 865.01,264.32" outlineShape="858.61,262.32 865.01,262.32 865.12,263.61 865.46,264.67 866.02,265.49 866.80,266.08 867.06,266.17 865.01,266.32 858.61,266.32 856.51,265.96 856.79,265.87 857.59,265.34 858.16,264.57 858.50,263.56"/>
    </edge>
    <edge id=":J20_c3" function="crossing" crossingEdges="J20_J10 J10_J20">
        <lane id=":J20_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="855.97,279.10 856.52,266.32" outlineShape="853.98,279.02 854.53,266.23 855.77,266.17 856.79,265.87 857.59,265.34 858.16,264.57 858.25,264.28 858.52,266.40 857.97,279.19 857.90,280.77 857.47,280.21 856.56,279.59 855.40,279.20"/>
    </edge>
    <edge id=":J20_w0" function="walkingarea">
        <lane id=":J20_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.74" width="4.00" shape="853.98,279.02 853.89,281.02 856.64,283.38 858.64,283.37 858.50,282.10 858.11,281.04 857.47,280.21 856.56,279.59 855.40,279.20"/>
    </edge>
    <edge id=":J20_w1" function="walkingarea">
        <lane id=":J20_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="865.04,283.36 867.04,283.35 869.03,281.35 869.03,279.35 867.81,279.46 866.81,279.80 866.03,280.35 865.48,281.13 865.14,282.13"/>
    </edge>
    <edge id=":J20_w2" function="walkingarea">
        <lane id=":J20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.41" width="4.00" shape="869.03,266.55 869.03,264.55 867.01,262.32 865.01,262.32 865.12,263.61 865.46,264.67 866.02,265.49 866.80,266.08 867.80,266.43"/>
    </edge>
    <edge id=":J20_w3" function="walkingarea">
        <lane id=":J20_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="858.61,262.32 856.61,262.32 854.61,264.23 854.53,266.23 855.77,266.17 856.79,265.87 857.59,265.34 858.16,264.57 858.50,263.56"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" disallow="pedestrian" speed="8.40" length="8.48" shape="862.93,543.87 861.92,540.84 860.11,538.58 858.03,537.39"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" disallow="pedestrian" speed="13.89" length="22.61" shape="862.93,543.87 861.86,537.61 861.23,532.69 860.93,527.74 860.84,521.39"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" disallow="pedestrian" speed="8.53" length="5.78" shape="862.93,543.87 862.56,538.10"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" disallow="pedestrian" speed="8.40" length="4.08" shape="858.03,537.39 857.51,537.09 854.11,536.38"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" disallow="pedestrian" speed="8.53" length="12.73" shape="862.56,538.10 863.83,533.98 866.73,531.51 871.27,530.69"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" disallow="pedestrian" speed="6.33" length="9.66" shape="871.27,537.09 868.58,537.48 866.82,538.64 865.99,540.58 866.08,543.30"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" disallow="pedestrian" speed="13.89" length="17.04" shape="871.27,537.09 854.11,536.38"/>
        <lane id=":J21_4_1" index="1" disallow="pedestrian" speed="13.89" length="17.04" shape="871.27,533.89 854.38,533.19"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" disallow="pedestrian" speed="9.07" length="18.50" shape="871.27,533.89 866.72,533.11 863.47,530.77 861.51,526.86 860.84,521.39"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" disallow="pedestrian" speed="7.05" length="6.64" shape="864.04,521.38 864.50,524.06 865.86,525.96 867.27,526.68"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" disallow="pedestrian" speed="13.89" length="22.05" shape="864.04,521.38 864.12,527.64 864.41,532.40 865.02,537.13 866.08,543.30"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" disallow="pedestrian" speed="8.59" length="5.51" shape="864.04,521.38 863.45,526.87"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" disallow="pedestrian" speed="7.05" length="4.13" shape="867.27,526.68 868.11,527.11 871.27,527.49"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" disallow="pedestrian" speed="8.59" length="12.15" shape="863.45,526.87 861.64,530.66 858.62,532.77 854.38,533.19"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" disallow="pedestrian" speed="6.41" length="9.34" shape="854.94,526.81 857.53,526.67 859.37,525.72 860.48,523.96 860.84,521.39"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" disallow="pedestrian" speed="13.89" length="16.48" shape="854.94,526.81 871.27,527.49"/>
        <lane id=":J21_11_1" index="1" disallow="pedestrian" speed="13.89" length="16.48" shape="854.66,530.00 871.27,530.69"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" disallow="pedestrian" speed="10.21" length="18.94" shape="854.66,530.00 858.81,531.13 862.10,533.73 864.52,537.78 866.08,543.30"/>
    </edge>
    <edge id=":J21_c0" function="crossing" crossingEdges="J21_J22 J22_J21">
        <lane id=":J21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="867.30,541.05 861.00,542.18" outlineShape="867.66,543.01 861.26,544.17 861.16,544.19 861.36,544.15 860.87,542.42 860.09,540.97 859.57,540.41 860.65,540.21 866.95,539.08 869.05,539.12 868.92,539.17 868.17,539.77 867.71,540.61 867.54,541.69"/>
    </edge>
    <edge id=":J21_c1" function="crossing" crossingEdges="J21_E1 E1_J21">
        <lane id=":J21_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="869.27,525.89 869.27,538.69" outlineShape="871.27,525.89 871.27,538.69 869.95,538.81 868.92,539.17 868.17,539.77 867.71,540.61 867.69,540.76 867.27,538.69 867.27,525.89 867.27,524.89 868.15,525.39 869.55,525.76"/>
    </edge>
    <edge id=":J21_c2" function="crossing" crossingEdges="J21_J20 J20_J21">
        <lane id=":J21_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="859.25,523.40 865.65,523.38" outlineShape="859.24,521.40 865.64,521.38 865.80,522.76 866.27,523.89 867.05,524.76 867.77,525.17 865.65,525.38 859.25,525.40 857.16,525.02 857.40,524.96 858.21,524.45 858.78,523.68 859.13,522.67"/>
    </edge>
    <edge id=":J21_c3" function="crossing" crossingEdges="J21_J11 J11_J21">
        <lane id=":J21_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="855.96,538.15 857.07,525.39" outlineShape="853.97,537.97 855.08,525.22 855.09,525.12 855.08,525.22 856.36,525.22 857.40,524.96 858.21,524.45 858.78,523.68 858.86,523.45 859.07,525.57 857.95,538.32 857.89,539.08 857.62,538.91 855.94,538.30"/>
    </edge>
    <edge id=":J21_w0" function="walkingarea">
        <lane id=":J21_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.79" width="4.00" shape="853.97,537.97 853.79,539.96 859.39,544.51 861.36,544.15 860.87,542.42 860.09,540.97 859.00,539.79 857.62,538.91 855.94,538.30"/>
    </edge>
    <edge id=":J21_w1" function="walkingarea">
        <lane id=":J21_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.34" width="4.00" shape="867.66,543.01 869.63,542.66 871.27,540.69 871.27,538.69 869.95,538.81 868.92,539.17 868.17,539.77 867.71,540.61 867.54,541.69"/>
    </edge>
    <edge id=":J21_w2" function="walkingarea">
        <lane id=":J21_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.29" width="4.00" shape="871.27,525.89 871.27,523.89 867.64,521.38 865.64,521.38 865.80,522.76 866.27,523.89 867.05,524.76 868.15,525.39 869.55,525.76"/>
    </edge>
    <edge id=":J21_w3" function="walkingarea">
        <lane id=":J21_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="859.24,521.40 857.24,521.40 855.25,523.23 855.08,525.22 856.36,525.22 857.40,524.96 858.21,524.45 858.78,523.68 859.13,522.67"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" disallow="pedestrian" speed="6.95" length="5.73" shape="912.39,772.64 910.03,773.05 908.26,774.29 907.69,775.31"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.79" shape="912.39,772.64 897.62,773.34"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" disallow="pedestrian" speed="8.67" length="3.58" shape="912.39,772.64 908.86,772.10"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" disallow="pedestrian" speed="6.95" length="4.13" shape="907.69,775.31 907.11,776.35 906.57,779.24"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" disallow="pedestrian" speed="8.67" length="10.96" shape="908.86,772.10 908.72,772.08 905.86,770.42 903.83,767.64 902.62,763.75"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" disallow="pedestrian" speed="7.29" length="10.03" shape="905.77,763.18 906.61,765.92 907.99,767.87 909.92,769.05 912.39,769.44"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" disallow="pedestrian" speed="13.89" length="16.16" shape="905.77,763.18 906.58,767.90 906.92,771.17 906.89,774.46 906.57,779.24"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" disallow="pedestrian" speed="8.00" length="15.17" shape="905.77,763.18 905.89,767.30 904.57,770.37 901.82,772.38 897.62,773.34"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" disallow="pedestrian" speed="6.51" length="5.34" shape="897.35,770.15 900.05,769.54 901.83,768.27 901.98,767.93"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" disallow="pedestrian" speed="13.89" length="15.07" shape="897.35,770.15 912.39,769.44"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" disallow="pedestrian" speed="7.87" length="4.65" shape="897.35,770.15 901.65,770.39 901.95,770.55"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" disallow="pedestrian" speed="6.51" length="4.33" shape="901.98,767.93 902.68,766.34 902.62,763.75"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" disallow="pedestrian" speed="7.87" length="10.72" shape="901.95,770.55 904.62,771.99 906.26,774.94 906.57,779.24"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" disallow="pedestrian" speed="6.35" length="9.59" shape="903.37,779.01 903.18,776.33 902.16,774.49 900.31,773.49 897.62,773.34"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" disallow="pedestrian" speed="13.89" length="15.35" shape="903.37,779.01 903.68,774.47 903.71,771.34 903.39,768.23 902.62,763.75"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" disallow="pedestrian" speed="8.37" length="14.75" shape="903.37,779.01 904.20,774.82 905.98,771.83 908.71,770.04 912.39,769.44"/>
    </edge>
    <edge id=":J22_c0" function="crossing" crossingEdges="J22_E2 E2_J22">
        <lane id=":J22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="910.39,767.84 910.39,774.24" outlineShape="912.39,767.84 912.39,774.24 911.20,774.38 910.21,774.81 909.41,775.52 908.80,776.51 908.39,777.76 908.39,765.76 909.05,766.60 909.98,767.29 911.10,767.70"/>
    </edge>
    <edge id=":J22_c1" function="crossing" crossingEdges="J22_J21 J21_J22">
        <lane id=":J22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="901.40,766.00 907.70,764.86" outlineShape="900.95,764.05 907.44,762.88 907.73,764.41 908.30,765.64 909.05,766.60 908.05,766.83 901.75,767.97 899.61,767.90 900.46,767.23 900.95,766.37 901.14,765.30"/>
    </edge>
    <edge id=":J22_c2" function="crossing" crossingEdges="J22_J12 J12_J22">
        <lane id=":J22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="899.76,774.76 899.20,768.38" outlineShape="897.77,775.03 897.20,768.46 898.59,768.32 899.67,767.88 900.46,767.23 900.95,766.37 900.98,766.21 901.19,768.21 901.75,774.59 901.52,776.69 901.47,776.52 900.93,775.73 900.13,775.21 899.08,774.94 897.76,774.93"/>
    </edge>
    <edge id=":J22_c3" function="crossing" crossingEdges="J22_J23 J23_J22">
        <lane id=":J22_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="908.31,777.36 901.92,776.90" outlineShape="908.16,779.36 901.78,778.89 901.68,778.88 901.78,778.89 901.76,777.58 901.47,776.52 900.93,775.73 900.13,775.21 899.97,775.16 902.07,774.90 908.45,775.37 909.49,775.44 909.41,775.52 908.80,776.51 908.38,777.79"/>
    </edge>
    <edge id=":J22_w0" function="walkingarea">
        <lane id=":J22_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.91" width="4.00" shape="908.16,779.36 910.16,779.50 912.39,776.24 912.39,774.24 911.20,774.38 910.21,774.81 909.41,775.52 908.80,776.51 908.38,777.79"/>
    </edge>
    <edge id=":J22_w1" function="walkingarea">
        <lane id=":J22_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.15" width="4.00" shape="912.39,767.84 912.39,765.84 909.31,762.54 907.34,762.90 907.73,764.41 908.30,765.64 909.05,766.60 909.98,767.29 911.10,767.70"/>
    </edge>
    <edge id=":J22_w2" function="walkingarea">
        <lane id=":J22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.50" width="4.00" shape="901.04,764.03 899.08,764.39 897.03,766.57 897.21,768.56 898.59,768.32 899.67,767.88 900.46,767.23 900.95,766.37 901.14,765.30"/>
    </edge>
    <edge id=":J22_w3" function="walkingarea">
        <lane id=":J22_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="897.76,774.93 897.94,776.93 899.78,778.75 901.78,778.89 901.76,777.58 901.47,776.52 900.93,775.73 900.13,775.21 899.08,774.94"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" disallow="pedestrian" speed="6.76" length="9.39" shape="874.78,1181.48 874.42,1178.97 873.34,1177.13 871.54,1175.95 869.02,1175.45"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" disallow="pedestrian" speed="13.89" length="21.30" shape="874.78,1181.48 875.57,1160.19"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" disallow="pedestrian" speed="8.79" length="17.33" shape="874.78,1181.48 875.37,1176.23 877.14,1172.48 880.08,1170.23 884.21,1169.48"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" disallow="pedestrian" speed="6.67" length="9.54" shape="884.21,1175.88 881.48,1176.23 879.54,1177.28 878.37,1179.03 877.98,1181.48"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" disallow="pedestrian" speed="13.89" length="15.10" shape="884.21,1175.88 869.02,1175.45"/>
        <lane id=":J23_4_1" index="1" disallow="pedestrian" speed="13.89" length="15.10" shape="884.21,1172.68 869.21,1172.25"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" disallow="pedestrian" speed="8.61" length="17.50" shape="884.21,1172.68 880.09,1171.90 877.27,1169.56 875.77,1165.65 875.57,1160.19"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" disallow="pedestrian" speed="6.43" length="9.28" shape="878.76,1160.42 878.94,1162.99 879.91,1164.82 881.66,1165.91 884.21,1166.28"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" disallow="pedestrian" speed="13.89" length="21.07" shape="878.76,1160.42 877.98,1181.48"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" disallow="pedestrian" speed="8.78" length="17.14" shape="878.76,1160.42 877.83,1165.79 875.92,1169.56 873.05,1171.71 869.21,1172.25"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" disallow="pedestrian" speed="6.65" length="9.37" shape="869.59,1165.87 872.04,1165.63 873.86,1164.61 875.03,1162.80 875.57,1160.19"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.72" shape="869.59,1165.87 884.21,1166.28"/>
        <lane id=":J23_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.72" shape="869.40,1169.06 884.21,1169.48"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" disallow="pedestrian" speed="8.87" length="16.88" shape="869.40,1169.06 873.15,1170.03 875.83,1172.42 877.44,1176.24 877.98,1181.48"/>
    </edge>
    <edge id=":J23_c0" function="crossing" crossingEdges="J23_N2 N2_J23">
        <lane id=":J23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="879.58,1179.48 873.18,1179.48" outlineShape="879.58,1181.48 873.18,1181.48 873.06,1180.20 872.71,1179.13 872.11,1178.28 871.29,1177.65 871.14,1177.59 873.18,1177.48 879.58,1177.48 881.70,1177.91 880.74,1178.48 880.09,1179.26 879.71,1180.26"/>
    </edge>
    <edge id=":J23_c1" function="crossing" crossingEdges="J23_E3 E3_J23">
        <lane id=":J23_c1_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="882.21,1164.68 882.21,1177.48" outlineShape="884.21,1164.58 884.21,1177.58 882.79,1177.59 881.64,1177.92 880.74,1178.48 880.21,1179.12 880.21,1177.48 880.21,1164.68 880.58,1162.58 880.65,1162.84 881.17,1163.64 881.93,1164.22 882.95,1164.56"/>
    </edge>
    <edge id=":J23_c2" function="crossing" crossingEdges="J23_J22 J22_J23">
        <lane id=":J23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="873.83,1162.07 880.21,1162.53" outlineShape="873.97,1160.07 880.36,1160.54 880.46,1160.55 880.36,1160.54 880.38,1161.80 880.65,1162.84 881.17,1163.64 881.93,1164.22 882.19,1164.31 880.07,1164.53 873.68,1164.06 871.85,1163.93 872.74,1163.34 873.35,1162.51 873.77,1161.42"/>
    </edge>
    <edge id=":J23_c3" function="crossing" crossingEdges="J23_J13 J13_J23">
        <lane id=":J23_c3_0" index="0" allow="pedestrian" speed="2.78" length="12.80" width="4.00" shape="870.92,1177.16 871.68,1164.39" outlineShape="868.92,1177.05 869.68,1164.27 870.91,1164.22 871.92,1163.91 872.74,1163.34 873.35,1162.51 873.41,1162.36 873.68,1164.51 872.91,1177.28 872.76,1179.29 872.71,1179.13 872.11,1178.28 871.29,1177.65 870.22,1177.24"/>
    </edge>
    <edge id=":J23_w0" function="walkingarea">
        <lane id=":J23_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.59" width="4.00" shape="868.92,1177.05 868.80,1179.04 871.18,1181.48 873.18,1181.48 873.06,1180.20 872.71,1179.13 872.11,1178.28 871.29,1177.65 870.22,1177.24"/>
    </edge>
    <edge id=":J23_w1" function="walkingarea">
        <lane id=":J23_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.59" width="4.00" shape="879.58,1181.48 881.58,1181.48 884.21,1179.48 884.21,1177.48 882.79,1177.59 881.64,1177.92 880.74,1178.48 880.09,1179.26 879.71,1180.26"/>
    </edge>
    <edge id=":J23_w2" function="walkingarea">
        <lane id=":J23_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="884.21,1164.68 884.21,1162.68 882.35,1160.69 880.36,1160.54 880.38,1161.80 880.65,1162.84 881.17,1163.64 881.93,1164.22 882.95,1164.56"/>
    </edge>
    <edge id=":J23_w3" function="walkingarea">
        <lane id=":J23_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.51" width="4.00" shape="873.97,1160.07 871.98,1159.93 869.80,1162.27 869.68,1164.27 870.91,1164.22 871.92,1163.91 872.74,1163.34 873.35,1162.51 873.77,1161.42"/>
    </edge>
    <edge id=":N0_w0" function="walkingarea">
        <lane id=":N0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="253.28,1286.14 251.28,1286.14 268.08,1286.14 266.08,1286.14"/>
    </edge>
    <edge id=":N1_w0" function="walkingarea">
        <lane id=":N1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="532.77,1270.72 530.77,1270.72 541.17,1270.72 539.17,1270.72"/>
    </edge>
    <edge id=":N2_w0" function="walkingarea">
        <lane id=":N2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="873.18,1291.08 871.18,1291.08 881.58,1291.08 879.58,1291.08"/>
    </edge>
    <edge id=":S0_w0" function="walkingarea">
        <lane id=":S0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="232.85,110.83 234.85,110.83 218.05,110.83 220.05,110.83"/>
    </edge>
    <edge id=":S1_w0" function="walkingarea">
        <lane id=":S1_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="553.82,139.57 555.82,139.57 545.42,139.57 547.42,139.57"/>
    </edge>
    <edge id=":S2_w0" function="walkingarea">
        <lane id=":S2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="865.01,152.95 867.01,152.95 856.61,152.95 858.61,152.95"/>
    </edge>
    <edge id=":W0_w0" function="walkingarea">
        <lane id=":W0_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="106.45,224.43 106.45,222.43 106.45,239.23 106.45,237.23"/>
    </edge>
    <edge id=":W1_w0" function="walkingarea">
        <lane id=":W1_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="105.44,502.46 105.44,500.46 105.44,517.26 105.44,515.26"/>
    </edge>
    <edge id=":W2_w0" function="walkingarea">
        <lane id=":W2_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.40" width="2.00" shape="130.69,815.57 130.69,813.57 130.69,823.97 130.69,821.97"/>
    </edge>
    <edge id=":W3_w0" function="walkingarea">
        <lane id=":W3_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.80" width="2.00" shape="139.68,1159.74 139.68,1157.74 139.68,1174.54 139.68,1172.54"/>
    </edge>

    <edge id="E0_J20" from="E0" to="J20" priority="3">
        <lane id="E0_J20_0" index="0" allow="pedestrian" speed="13.89" length="112.78" width="2.00" shape="981.81,280.35 869.03,280.35"/>
        <lane id="E0_J20_1" index="1" disallow="pedestrian" speed="13.89" length="112.78" shape="981.81,277.75 869.03,277.75"/>
        <lane id="E0_J20_2" index="2" disallow="pedestrian" speed="13.89" length="112.78" shape="981.81,274.55 869.03,274.55"/>
    </edge>
    <edge id="E1_J21" from="E1" to="J21" priority="1">
        <lane id="E1_J21_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="982.47,539.69 871.27,539.69"/>
        <lane id="E1_J21_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" shape="982.47,537.09 871.27,537.09"/>
        <lane id="E1_J21_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" shape="982.47,533.89 871.27,533.89"/>
    </edge>
    <edge id="E2_J22" from="E2" to="J22" priority="3">
        <lane id="E2_J22_0" index="0" allow="pedestrian" speed="13.89" length="113.17" width="2.00" shape="1025.56,775.24 912.39,775.24"/>
        <lane id="E2_J22_1" index="1" disallow="pedestrian" speed="13.89" length="113.17" shape="1025.56,772.64 912.39,772.64"/>
    </edge>
    <edge id="E3_J23" from="E3" to="J23" priority="3">
        <lane id="E3_J23_0" index="0" allow="pedestrian" speed="13.89" length="112.17" width="2.00" shape="996.38,1178.48 884.21,1178.48"/>
        <lane id="E3_J23_1" index="1" disallow="pedestrian" speed="13.89" length="112.17" shape="996.38,1175.88 884.21,1175.88"/>
        <lane id="E3_J23_2" index="2" disallow="pedestrian" speed="13.89" length="112.17" shape="996.38,1172.68 884.21,1172.68"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2">
        <lane id="J00_J01_0" index="0" allow="pedestrian" speed="13.89" length="256.35" width="2.00" shape="233.81,242.00 232.88,498.35"/>
        <lane id="J00_J01_1" index="1" disallow="pedestrian" speed="13.89" length="256.35" shape="231.21,241.99 230.28,498.34"/>
        <lane id="J00_J01_2" index="2" disallow="pedestrian" speed="13.89" length="256.35" shape="228.01,241.98 227.08,498.33"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="3">
        <lane id="J00_J10_0" index="0" allow="pedestrian" speed="13.89" length="306.33" width="2.00" shape="238.20,224.44 543.34,251.50"/>
        <lane id="J00_J10_1" index="1" disallow="pedestrian" speed="13.89" length="306.33" shape="237.97,227.03 543.11,254.09"/>
        <lane id="J00_J10_2" index="2" disallow="pedestrian" speed="13.89" length="306.33" shape="237.69,230.22 542.83,257.27"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="2">
        <lane id="J00_S0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="219.05,220.43 219.05,110.83"/>
        <lane id="J00_S0_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="221.65,220.43 221.65,110.83"/>
        <lane id="J00_S0_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="224.85,220.43 224.85,110.83"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="3">
        <lane id="J00_W0_0" index="0" allow="pedestrian" speed="13.89" length="109.57" width="2.00" shape="216.02,238.23 106.45,238.23"/>
        <lane id="J00_W0_1" index="1" disallow="pedestrian" speed="13.89" length="109.57" shape="216.02,235.63 106.45,235.63"/>
        <lane id="J00_W0_2" index="2" disallow="pedestrian" speed="13.89" length="109.57" shape="216.02,232.43 106.45,232.43"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="2">
        <lane id="J01_J00_0" index="0" allow="pedestrian" speed="13.89" length="256.35" width="2.00" shape="218.08,498.29 219.01,241.95"/>
        <lane id="J01_J00_1" index="1" disallow="pedestrian" speed="13.89" length="256.35" shape="220.68,498.30 221.61,241.96"/>
        <lane id="J01_J00_2" index="2" disallow="pedestrian" speed="13.89" length="256.35" shape="223.88,498.31 224.81,241.97"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2">
        <lane id="J01_J02_0" index="0" allow="pedestrian" speed="13.89" length="292.04" width="2.00" shape="233.71,519.22 257.42,810.29"/>
        <lane id="J01_J02_1" index="1" disallow="pedestrian" speed="13.89" length="292.04" shape="231.12,519.43 254.83,810.50"/>
        <lane id="J01_J02_2" index="2" disallow="pedestrian" speed="13.89" length="292.04" shape="227.93,519.69 251.64,810.76"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="1">
        <lane id="J01_J11_0" index="0" allow="pedestrian" speed="13.89" length="303.30" width="2.00" shape="236.34,501.32 539.62,497.39"/>
        <lane id="J01_J11_1" index="1" disallow="pedestrian" speed="13.89" length="303.30" shape="236.37,503.92 539.65,499.99"/>
        <lane id="J01_J11_2" index="2" disallow="pedestrian" speed="13.89" length="303.30" shape="236.41,507.12 539.69,503.19"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="1">
        <lane id="J01_W1_0" index="0" allow="pedestrian" speed="13.89" length="109.63" width="2.00" shape="215.07,516.26 105.44,516.26"/>
        <lane id="J01_W1_1" index="1" disallow="pedestrian" speed="13.89" length="109.63" shape="215.07,513.66 105.44,513.66"/>
        <lane id="J01_W1_2" index="2" disallow="pedestrian" speed="13.89" length="109.63" shape="215.07,510.46 105.44,510.46"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="2">
        <lane id="J02_J01_0" index="0" allow="pedestrian" speed="13.89" length="292.04" width="2.00" shape="242.67,811.50 218.96,520.42"/>
        <lane id="J02_J01_1" index="1" disallow="pedestrian" speed="13.89" length="292.04" shape="245.26,811.28 221.55,520.21"/>
        <lane id="J02_J01_2" index="2" disallow="pedestrian" speed="13.89" length="292.04" shape="248.45,811.02 224.74,519.95"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2">
        <lane id="J02_J03_0" index="0" allow="pedestrian" speed="13.89" length="329.85" width="2.00" shape="258.27,825.56 266.80,1155.30"/>
        <lane id="J02_J03_1" index="1" disallow="pedestrian" speed="13.89" length="329.85" shape="255.67,825.63 264.20,1155.36"/>
        <lane id="J02_J03_2" index="2" disallow="pedestrian" speed="13.89" length="329.85" shape="252.47,825.71 261.00,1155.45"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" allow="pedestrian" speed="13.89" length="303.89" width="2.00" shape="260.71,813.98 564.10,796.43"/>
        <lane id="J02_J12_1" index="1" disallow="pedestrian" speed="13.89" length="303.89" shape="260.86,816.58 564.25,799.02"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" allow="pedestrian" speed="13.89" length="109.15" width="2.00" shape="239.84,822.97 130.69,822.97"/>
        <lane id="J02_W2_1" index="1" disallow="pedestrian" speed="13.89" length="109.15" shape="239.84,820.37 130.69,820.37"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="2">
        <lane id="J03_J02_0" index="0" allow="pedestrian" speed="13.89" length="329.85" width="2.00" shape="252.01,1155.68 243.47,825.94"/>
        <lane id="J03_J02_1" index="1" disallow="pedestrian" speed="13.89" length="329.85" shape="254.61,1155.61 246.07,825.88"/>
        <lane id="J03_J02_2" index="2" disallow="pedestrian" speed="13.89" length="329.85" shape="257.80,1155.53 249.27,825.79"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="3">
        <lane id="J03_J13_0" index="0" allow="pedestrian" speed="13.89" length="258.39" width="2.00" shape="269.91,1158.16 527.89,1143.76"/>
        <lane id="J03_J13_1" index="1" disallow="pedestrian" speed="13.89" length="258.39" shape="270.05,1160.75 528.04,1146.36"/>
        <lane id="J03_J13_2" index="2" disallow="pedestrian" speed="13.89" length="258.39" shape="270.23,1163.95 528.22,1149.55"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="2">
        <lane id="J03_N0_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="267.08,1176.54 267.08,1286.14"/>
        <lane id="J03_N0_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="264.48,1176.54 264.48,1286.14"/>
        <lane id="J03_N0_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="261.28,1176.54 261.28,1286.14"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="3">
        <lane id="J03_W3_0" index="0" allow="pedestrian" speed="13.89" length="109.38" width="2.00" shape="249.06,1173.54 139.68,1173.54"/>
        <lane id="J03_W3_1" index="1" disallow="pedestrian" speed="13.89" length="109.38" shape="249.06,1170.94 139.68,1170.94"/>
        <lane id="J03_W3_2" index="2" disallow="pedestrian" speed="13.89" length="109.38" shape="249.06,1167.74 139.68,1167.74"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="3">
        <lane id="J10_J00_0" index="0" allow="pedestrian" speed="13.89" length="306.33" width="2.00" shape="542.03,266.24 236.90,239.19"/>
        <lane id="J10_J00_1" index="1" disallow="pedestrian" speed="13.89" length="306.33" shape="542.26,263.65 237.13,236.60"/>
        <lane id="J10_J00_2" index="2" disallow="pedestrian" speed="13.89" length="306.33" shape="542.54,260.46 237.41,233.41"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="1">
        <lane id="J10_J11_0" index="0" allow="pedestrian" speed="13.89" length="224.37" width="2.00" shape="554.65,270.18 551.03,494.52"/>
        <lane id="J10_J11_1" index="1" disallow="pedestrian" speed="13.89" length="224.37" shape="552.05,270.14 548.43,494.47"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="3">
        <lane id="J10_J20_0" index="0" allow="pedestrian" speed="13.89" length="296.48" width="2.00" shape="558.36,252.50 854.57,265.23"/>
        <lane id="J10_J20_1" index="1" disallow="pedestrian" speed="13.89" length="296.48" shape="558.25,255.09 854.46,267.83"/>
        <lane id="J10_J20_2" index="2" disallow="pedestrian" speed="13.89" length="296.48" shape="558.11,258.29 854.32,271.03"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="1">
        <lane id="J10_S1_0" index="0" allow="pedestrian" speed="13.89" length="109.11" width="2.00" shape="546.42,248.68 546.42,139.57"/>
        <lane id="J10_S1_1" index="1" disallow="pedestrian" speed="13.89" length="109.11" shape="549.02,248.68 549.02,139.57"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="1">
        <lane id="J11_J01_0" index="0" allow="pedestrian" speed="13.89" length="303.30" width="2.00" shape="539.81,512.19 236.53,516.12"/>
        <lane id="J11_J01_1" index="1" disallow="pedestrian" speed="13.89" length="303.30" shape="539.77,509.59 236.50,513.52"/>
        <lane id="J11_J01_2" index="2" disallow="pedestrian" speed="13.89" length="303.30" shape="539.73,506.39 236.45,510.32"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="1">
        <lane id="J11_J10_0" index="0" allow="pedestrian" speed="13.89" length="224.37" width="2.00" shape="542.64,494.38 546.25,270.04"/>
        <lane id="J11_J10_1" index="1" disallow="pedestrian" speed="13.89" length="224.37" shape="545.24,494.42 548.85,270.09"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="1">
        <lane id="J11_J12_0" index="0" allow="pedestrian" speed="13.89" length="277.77" width="2.00" shape="551.85,515.74 575.99,792.46"/>
        <lane id="J11_J12_1" index="1" disallow="pedestrian" speed="13.89" length="277.77" shape="549.26,515.96 573.39,792.68"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="1">
        <lane id="J11_J21_0" index="0" allow="pedestrian" speed="13.89" length="300.27" width="2.00" shape="556.04,498.09 855.17,524.22"/>
        <lane id="J11_J21_1" index="1" disallow="pedestrian" speed="13.89" length="300.27" shape="555.81,500.68 854.94,526.81"/>
        <lane id="J11_J21_2" index="2" disallow="pedestrian" speed="13.89" length="300.27" shape="555.53,503.87 854.66,530.00"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" allow="pedestrian" speed="13.89" length="303.89" width="2.00" shape="564.58,804.81 261.20,822.37"/>
        <lane id="J12_J02_1" index="1" disallow="pedestrian" speed="13.89" length="303.89" shape="564.43,802.22 261.05,819.77"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="1">
        <lane id="J12_J11_0" index="0" allow="pedestrian" speed="13.89" length="277.77" width="2.00" shape="567.62,793.19 543.48,516.47"/>
        <lane id="J12_J11_1" index="1" disallow="pedestrian" speed="13.89" length="277.77" shape="570.21,792.96 546.07,516.24"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="1">
        <lane id="J12_J13_0" index="0" allow="pedestrian" speed="13.89" length="333.71" width="2.00" shape="575.78,808.66 541.25,1140.58"/>
        <lane id="J12_J13_1" index="1" disallow="pedestrian" speed="13.89" length="333.71" shape="573.19,808.39 538.66,1140.31"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" allow="pedestrian" speed="13.89" length="319.08" width="2.00" shape="579.25,795.34 897.12,767.56"/>
        <lane id="J12_J22_1" index="1" disallow="pedestrian" speed="13.89" length="319.08" shape="579.47,797.93 897.35,770.15"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="3">
        <lane id="J13_J03_0" index="0" allow="pedestrian" speed="13.89" length="258.39" width="2.00" shape="528.72,1158.54 270.73,1172.93"/>
        <lane id="J13_J03_1" index="1" disallow="pedestrian" speed="13.89" length="258.39" shape="528.57,1155.94 270.59,1170.34"/>
        <lane id="J13_J03_2" index="2" disallow="pedestrian" speed="13.89" length="258.39" shape="528.39,1152.75 270.41,1167.14"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="1">
        <lane id="J13_J12_0" index="0" allow="pedestrian" speed="13.89" length="333.71" width="2.00" shape="532.89,1139.71 567.42,807.79"/>
        <lane id="J13_J12_1" index="1" disallow="pedestrian" speed="13.89" length="333.71" shape="535.48,1139.97 570.01,808.06"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="3">
        <lane id="J13_J23_0" index="0" allow="pedestrian" speed="13.89" length="326.22" width="2.00" shape="544.11,1143.79 869.74,1163.27"/>
        <lane id="J13_J23_1" index="1" disallow="pedestrian" speed="13.89" length="326.22" shape="543.95,1146.39 869.59,1165.87"/>
        <lane id="J13_J23_2" index="2" disallow="pedestrian" speed="13.89" length="326.22" shape="543.76,1149.58 869.40,1169.06"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="1">
        <lane id="J13_N1_0" index="0" allow="pedestrian" speed="13.89" length="109.27" width="2.00" shape="540.17,1161.45 540.17,1270.72"/>
        <lane id="J13_N1_1" index="1" disallow="pedestrian" speed="13.89" length="109.27" shape="537.57,1161.45 537.57,1270.72"/>
    </edge>
    <edge id="J20_E0" from="J20" to="E0" priority="3">
        <lane id="J20_E0_0" index="0" allow="pedestrian" speed="13.89" length="112.78" width="2.00" shape="869.03,265.55 981.81,265.55"/>
        <lane id="J20_E0_1" index="1" disallow="pedestrian" speed="13.89" length="112.78" shape="869.03,268.15 981.81,268.15"/>
        <lane id="J20_E0_2" index="2" disallow="pedestrian" speed="13.89" length="112.78" shape="869.03,271.35 981.81,271.35"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="3">
        <lane id="J20_J10_0" index="0" allow="pedestrian" speed="13.89" length="296.48" width="2.00" shape="853.93,280.02 557.72,267.28"/>
        <lane id="J20_J10_1" index="1" disallow="pedestrian" speed="13.89" length="296.48" shape="854.04,277.42 557.83,264.68"/>
        <lane id="J20_J10_2" index="2" disallow="pedestrian" speed="13.89" length="296.48" shape="854.18,274.22 557.97,261.49"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="3">
        <lane id="J20_J21_0" index="0" allow="pedestrian" speed="13.89" length="238.03" width="2.00" shape="866.04,283.35 866.64,521.38"/>
        <lane id="J20_J21_1" index="1" disallow="pedestrian" speed="13.89" length="238.03" shape="863.44,283.36 864.04,521.38"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="3">
        <lane id="J20_S2_0" index="0" allow="pedestrian" speed="13.89" length="109.37" width="2.00" shape="857.61,262.32 857.61,152.95"/>
        <lane id="J20_S2_1" index="1" disallow="pedestrian" speed="13.89" length="109.37" shape="860.21,262.32 860.21,152.95"/>
    </edge>
    <edge id="J21_E1" from="J21" to="E1" priority="1">
        <lane id="J21_E1_0" index="0" allow="pedestrian" speed="13.89" length="111.20" width="2.00" shape="871.27,524.89 982.47,524.89"/>
        <lane id="J21_E1_1" index="1" disallow="pedestrian" speed="13.89" length="111.20" shape="871.27,527.49 982.47,527.49"/>
        <lane id="J21_E1_2" index="2" disallow="pedestrian" speed="13.89" length="111.20" shape="871.27,530.69 982.47,530.69"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="1">
        <lane id="J21_J11_0" index="0" allow="pedestrian" speed="13.89" length="300.27" width="2.00" shape="853.88,538.97 554.75,512.83"/>
        <lane id="J21_J11_1" index="1" disallow="pedestrian" speed="13.89" length="300.27" shape="854.11,536.38 554.98,510.24"/>
        <lane id="J21_J11_2" index="2" disallow="pedestrian" speed="13.89" length="300.27" shape="854.38,533.19 555.26,507.06"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="3">
        <lane id="J21_J20_0" index="0" allow="pedestrian" speed="13.89" length="238.03" width="2.00" shape="858.24,521.40 857.64,283.37"/>
        <lane id="J21_J20_1" index="1" disallow="pedestrian" speed="13.89" length="238.03" shape="860.84,521.39 860.24,283.37"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="3">
        <lane id="J21_J22_0" index="0" allow="pedestrian" speed="13.89" length="223.43" width="2.00" shape="868.64,542.84 908.33,762.72"/>
        <lane id="J21_J22_1" index="1" disallow="pedestrian" speed="13.89" length="223.43" shape="866.08,543.30 905.77,763.18"/>
    </edge>
    <edge id="J22_E2" from="J22" to="E2" priority="3">
        <lane id="J22_E2_0" index="0" allow="pedestrian" speed="13.89" length="113.17" width="2.00" shape="912.39,766.84 1025.56,766.84"/>
        <lane id="J22_E2_1" index="1" disallow="pedestrian" speed="13.89" length="113.17" shape="912.39,769.44 1025.56,769.44"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" allow="pedestrian" speed="13.89" length="319.08" width="2.00" shape="897.85,775.93 579.98,803.71"/>
        <lane id="J22_J12_1" index="1" disallow="pedestrian" speed="13.89" length="319.08" shape="897.62,773.34 579.75,801.12"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="3">
        <lane id="J22_J21_0" index="0" allow="pedestrian" speed="13.89" length="223.43" width="2.00" shape="900.06,764.21 860.37,544.33"/>
        <lane id="J22_J21_1" index="1" disallow="pedestrian" speed="13.89" length="223.43" shape="902.62,763.75 862.93,543.87"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="3">
        <lane id="J22_J23_0" index="0" allow="pedestrian" speed="13.89" length="382.19" width="2.00" shape="909.16,779.43 881.35,1160.61"/>
        <lane id="J22_J23_1" index="1" disallow="pedestrian" speed="13.89" length="382.19" shape="906.57,779.24 878.76,1160.42"/>
    </edge>
    <edge id="J23_E3" from="J23" to="E3" priority="3">
        <lane id="J23_E3_0" index="0" allow="pedestrian" speed="13.89" length="112.17" width="2.00" shape="884.21,1163.68 996.38,1163.68"/>
        <lane id="J23_E3_1" index="1" disallow="pedestrian" speed="13.89" length="112.17" shape="884.21,1166.28 996.38,1166.28"/>
        <lane id="J23_E3_2" index="2" disallow="pedestrian" speed="13.89" length="112.17" shape="884.21,1169.48 996.38,1169.48"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="3">
        <lane id="J23_J13_0" index="0" allow="pedestrian" speed="13.89" length="326.22" width="2.00" shape="868.86,1178.04 543.23,1158.57"/>
        <lane id="J23_J13_1" index="1" disallow="pedestrian" speed="13.89" length="326.22" shape="869.02,1175.45 543.38,1155.97"/>
        <lane id="J23_J13_2" index="2" disallow="pedestrian" speed="13.89" length="326.22" shape="869.21,1172.25 543.57,1152.78"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="3">
        <lane id="J23_J22_0" index="0" allow="pedestrian" speed="13.89" length="382.19" width="2.00" shape="872.98,1160.00 900.78,778.82"/>
        <lane id="J23_J22_1" index="1" disallow="pedestrian" speed="13.89" length="382.19" shape="875.57,1160.19 903.37,779.01"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="3">
        <lane id="J23_N2_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="880.58,1181.48 880.58,1291.08"/>
        <lane id="J23_N2_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="877.98,1181.48 877.98,1291.08"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="2">
        <lane id="N0_J03_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="252.28,1286.14 252.28,1176.54"/>
        <lane id="N0_J03_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="254.88,1286.14 254.88,1176.54"/>
        <lane id="N0_J03_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="258.08,1286.14 258.08,1176.54"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="1">
        <lane id="N1_J13_0" index="0" allow="pedestrian" speed="13.89" length="109.27" width="2.00" shape="531.77,1270.72 531.77,1161.45"/>
        <lane id="N1_J13_1" index="1" disallow="pedestrian" speed="13.89" length="109.27" shape="534.37,1270.72 534.37,1161.45"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="3">
        <lane id="N2_J23_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="872.18,1291.08 872.18,1181.48"/>
        <lane id="N2_J23_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="874.78,1291.08 874.78,1181.48"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="2">
        <lane id="S0_J00_0" index="0" allow="pedestrian" speed="13.89" length="109.60" width="2.00" shape="233.85,110.83 233.85,220.43"/>
        <lane id="S0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="109.60" shape="231.25,110.83 231.25,220.43"/>
        <lane id="S0_J00_2" index="2" disallow="pedestrian" speed="13.89" length="109.60" shape="228.05,110.83 228.05,220.43"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="1">
        <lane id="S1_J10_0" index="0" allow="pedestrian" speed="13.89" length="109.11" width="2.00" shape="554.82,139.57 554.82,248.68"/>
        <lane id="S1_J10_1" index="1" disallow="pedestrian" speed="13.89" length="109.11" shape="552.22,139.57 552.22,248.68"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="3">
        <lane id="S2_J20_0" index="0" allow="pedestrian" speed="13.89" length="109.37" width="2.00" shape="866.01,152.95 866.01,262.32"/>
        <lane id="S2_J20_1" index="1" disallow="pedestrian" speed="13.89" length="109.37" shape="863.41,152.95 863.41,262.32"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="3">
        <lane id="W0_J00_0" index="0" allow="pedestrian" speed="13.89" length="109.57" width="2.00" shape="106.45,223.43 216.02,223.43"/>
        <lane id="W0_J00_1" index="1" disallow="pedestrian" speed="13.89" length="109.57" shape="106.45,226.03 216.02,226.03"/>
        <lane id="W0_J00_2" index="2" disallow="pedestrian" speed="13.89" length="109.57" shape="106.45,229.23 216.02,229.23"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="1">
        <lane id="W1_J01_0" index="0" allow="pedestrian" speed="13.89" length="109.63" width="2.00" shape="105.44,501.46 215.07,501.46"/>
        <lane id="W1_J01_1" index="1" disallow="pedestrian" speed="13.89" length="109.63" shape="105.44,504.06 215.07,504.06"/>
        <lane id="W1_J01_2" index="2" disallow="pedestrian" speed="13.89" length="109.63" shape="105.44,507.26 215.07,507.26"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" allow="pedestrian" speed="13.89" length="109.15" width="2.00" shape="130.69,814.57 239.84,814.57"/>
        <lane id="W2_J02_1" index="1" disallow="pedestrian" speed="13.89" length="109.15" shape="130.69,817.17 239.84,817.17"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="3">
        <lane id="W3_J03_0" index="0" allow="pedestrian" speed="13.89" length="109.38" width="2.00" shape="139.68,1158.74 249.06,1158.74"/>
        <lane id="W3_J03_1" index="1" disallow="pedestrian" speed="13.89" length="109.38" shape="139.68,1161.34 249.06,1161.34"/>
        <lane id="W3_J03_2" index="2" disallow="pedestrian" speed="13.89" length="109.38" shape="139.68,1164.54 249.06,1164.54"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="20" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="20" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="20" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="20" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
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

    <junction id="E0" type="dead_end" x="981.81" y="272.95" incLanes="J20_E0_0 J20_E0_1 J20_E0_2" intLanes="" shape="981.81,272.95 981.81,264.55 981.81,272.95"/>
    <junction id="E1" type="dead_end" x="982.47" y="532.29" incLanes="J21_E1_0 J21_E1_1 J21_E1_2" intLanes="" shape="982.47,532.29 982.47,523.89 982.47,532.29"/>
    <junction id="E2" type="dead_end" x="1025.56" y="771.04" incLanes="J22_E2_0 J22_E2_1" intLanes="" shape="1025.56,771.04 1025.56,765.84 1025.56,771.04"/>
    <junction id="E3" type="dead_end" x="996.38" y="1171.08" incLanes="J23_E3_0 J23_E3_1 J23_E3_2" intLanes="" shape="996.38,1171.08 996.38,1162.68 996.38,1171.08"/>
    <junction id="J00" type="traffic_light" x="226.45" y="230.83" incLanes="J10_J00_0 J10_J00_1 J10_J00_2 S0_J00_0 S0_J00_1 S0_J00_2 W0_J00_0 W0_J00_1 W0_J00_2 J01_J00_0 J01_J00_1 J01_J00_2 :J00_w1_0 :J00_w2_0 :J00_w3_0 :J00_w0_0" intLanes=":J00_16_0 :J00_1_0 :J00_1_1 :J00_17_0 :J00_18_0 :J00_5_0 :J00_5_1 :J00_19_0 :J00_20_0 :J00_9_0 :J00_9_1 :J00_21_0 :J00_22_0 :J00_13_0 :J00_13_1 :J00_23_0 :J00_c0_0 :J00_c1_0 :J00_c2_0 :J00_c3_0" shape="236.81,240.18 238.29,223.45 236.38,222.98 235.71,222.54 235.23,221.97 234.95,221.27 234.85,220.43 218.05,220.43 217.82,221.54 217.54,221.93 217.15,222.21 216.64,222.37 216.02,222.43 216.02,239.23 217.13,239.53 217.52,239.91 217.79,240.44 217.96,241.11 218.01,241.94 234.81,242.00 235.03,240.91 235.31,240.55 235.70,240.31 236.20,240.18">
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
    <junction id="J01" type="traffic_light" x="225.44" y="508.86" incLanes="J02_J01_0 J02_J01_1 J02_J01_2 J11_J01_0 J11_J01_1 J11_J01_2 J00_J01_0 J00_J01_1 J00_J01_2 W1_J01_0 W1_J01_1 W1_J01_2 :J01_w1_0 :J01_w2_0 :J01_w3_0 :J01_w0_0" intLanes=":J01_16_0 :J01_1_0 :J01_1_1 :J01_17_0 :J01_18_0 :J01_5_0 :J01_5_1 :J01_19_0 :J01_20_0 :J01_9_0 :J01_9_1 :J01_21_0 :J01_22_0 :J01_13_0 :J01_13_1 :J01_23_0 :J01_c0_0 :J01_c1_0 :J01_c2_0 :J01_c3_0" shape="217.96,520.50 234.71,519.14 234.84,518.03 235.08,517.63 235.45,517.35 235.94,517.18 236.54,517.12 236.32,500.32 234.96,500.11 234.49,499.84 234.15,499.46 233.94,498.96 233.88,498.35 217.08,498.29 216.85,499.50 216.57,499.92 216.18,500.22 215.68,500.40 215.07,500.46 215.07,517.26 216.56,517.62 217.11,518.07 217.52,518.70 217.81,519.51">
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
    <junction id="J02" type="traffic_light" x="250.69" y="818.77" incLanes="J03_J02_0 J03_J02_1 J03_J02_2 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 J01_J02_2 W2_J02_0 W2_J02_1 :J02_w1_0 :J02_w2_0 :J02_w3_0 :J02_w0_0" intLanes=":J02_14_0 :J02_1_0 :J02_1_1 :J02_15_0 :J02_16_0 :J02_5_0 :J02_17_0 :J02_18_0 :J02_8_0 :J02_8_1 :J02_19_0 :J02_20_0 :J02_12_0 :J02_21_0 :J02_c0_0 :J02_c1_0 :J02_c2_0 :J02_c3_0" shape="242.47,825.97 259.27,825.53 259.46,824.38 259.74,823.97 260.13,823.66 260.63,823.46 261.25,823.37 260.65,812.98 259.52,812.73 259.10,812.35 258.77,811.80 258.55,811.09 258.42,810.21 241.68,811.58 241.54,812.68 241.30,813.07 240.93,813.35 240.45,813.51 239.84,813.57 239.84,823.97 241.28,824.19 241.79,824.47 242.16,824.86 242.39,825.36">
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
    <junction id="J03" type="priority_stop" x="259.68" y="1166.14" incLanes="N0_J03_0 N0_J03_1 N0_J03_2 J13_J03_0 J13_J03_1 J13_J03_2 J02_J03_0 J02_J03_1 J02_J03_2 W3_J03_0 W3_J03_1 W3_J03_2 :J03_w1_0 :J03_w2_0 :J03_w3_0 :J03_w0_0" intLanes=":J03_0_0 :J03_1_0 :J03_1_1 :J03_3_0 :J03_16_0 :J03_5_0 :J03_5_1 :J03_17_0 :J03_8_0 :J03_9_0 :J03_9_1 :J03_11_0 :J03_18_0 :J03_13_0 :J03_13_1 :J03_19_0 :J03_c0_0 :J03_c1_0 :J03_c2_0 :J03_c3_0" shape="251.28,1176.54 268.08,1176.54 268.38,1175.16 268.76,1174.66 269.28,1174.29 269.96,1174.05 270.79,1173.93 269.85,1157.16 268.74,1157.00 268.34,1156.74 268.05,1156.37 267.87,1155.88 267.80,1155.27 251.01,1155.71 250.81,1156.84 250.55,1157.23 250.17,1157.51 249.67,1157.68 249.06,1157.74 249.06,1174.54 250.29,1174.76 250.72,1175.04 251.03,1175.43 251.22,1175.93">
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
    <junction id="J10" type="traffic_light" x="550.62" y="259.57" incLanes="J20_J10_0 J20_J10_1 J20_J10_2 S1_J10_0 S1_J10_1 J00_J10_0 J00_J10_1 J00_J10_2 J11_J10_0 J11_J10_1 :J10_w1_0 :J10_w2_0 :J10_w3_0 :J10_w0_0" intLanes=":J10_14_0 :J10_1_0 :J10_1_1 :J10_15_0 :J10_16_0 :J10_5_0 :J10_17_0 :J10_18_0 :J10_8_0 :J10_8_1 :J10_19_0 :J10_20_0 :J10_12_0 :J10_21_0 :J10_c0_0 :J10_c1_0 :J10_c2_0 :J10_c3_0" shape="557.68,268.28 558.40,251.50 556.97,251.13 556.47,250.74 556.11,250.19 555.89,249.51 555.82,248.68 545.42,248.68 545.20,249.77 544.92,250.13 544.53,250.38 544.04,250.50 543.43,250.50 541.94,267.23 543.80,267.68 544.44,268.08 544.90,268.61 545.17,269.26 545.25,270.03 555.65,270.20 555.89,269.09 556.17,268.72 556.57,268.46 557.07,268.31">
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
    <junction id="J11" type="traffic_light" x="546.67" y="504.70" incLanes="J12_J11_0 J12_J11_1 J21_J11_0 J21_J11_1 J21_J11_2 J10_J11_0 J10_J11_1 J01_J11_0 J01_J11_1 J01_J11_2 :J11_w1_0 :J11_w2_0 :J11_w3_0 :J11_w0_0" intLanes=":J11_14_0 :J11_1_0 :J11_15_0 :J11_16_0 :J11_4_0 :J11_4_1 :J11_17_0 :J11_18_0 :J11_8_0 :J11_19_0 :J11_20_0 :J11_11_0 :J11_11_1 :J11_21_0 :J11_c0_0 :J11_c1_0 :J11_c2_0 :J11_c3_0" shape="542.48,516.55 552.84,515.65 552.97,514.56 553.21,514.20 553.58,513.96 554.06,513.83 554.66,513.83 556.13,497.09 553.84,496.65 553.04,496.27 552.47,495.80 552.14,495.22 552.03,494.53 541.64,494.37 541.40,495.48 541.11,495.87 540.72,496.15 540.22,496.33 539.60,496.39 539.82,513.19 541.17,513.55 541.67,514.01 542.06,514.67 542.33,515.52">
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
    <junction id="J12" type="traffic_light" x="572.44" y="800.15" incLanes="J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J02_J12_0 J02_J12_1 J13_J12_0 J13_J12_1 :J12_w1_0 :J12_w2_0 :J12_w3_0 :J12_w0_0" intLanes=":J12_12_0 :J12_1_0 :J12_13_0 :J12_14_0 :J12_4_0 :J12_15_0 :J12_16_0 :J12_7_0 :J12_17_0 :J12_18_0 :J12_10_0 :J12_19_0 :J12_c0_0 :J12_c1_0 :J12_c2_0 :J12_c3_0" shape="580.07,804.70 579.16,794.34 578.03,794.20 577.62,793.94 577.31,793.54 577.09,793.02 576.98,792.37 566.62,793.28 566.41,794.40 566.06,794.81 565.55,795.12 564.88,795.32 564.04,795.43 564.64,805.81 565.72,805.97 566.08,806.22 566.32,806.59 566.44,807.08 566.43,807.68 576.77,808.76 577.31,806.62 577.79,805.84 578.41,805.27 579.17,804.89">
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
    <junction id="J13" type="allway_stop" x="535.97" y="1150.72" incLanes="N1_J13_0 N1_J13_1 J23_J13_0 J23_J13_1 J23_J13_2 J12_J13_0 J12_J13_1 J03_J13_0 J03_J13_1 J03_J13_2 :J13_w1_0 :J13_w2_0 :J13_w3_0 :J13_w0_0" intLanes=":J13_0_0 :J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_6_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_11_1 :J13_13_0 :J13_c0_0 :J13_c1_0 :J13_c2_0 :J13_c3_0" shape="530.77,1161.45 541.17,1161.45 541.39,1160.35 541.67,1159.98 542.06,1159.72 542.56,1159.58 543.17,1159.57 544.17,1142.80 543.01,1142.50 542.62,1142.20 542.36,1141.80 542.24,1141.29 542.24,1140.68 531.90,1139.60 531.31,1141.26 530.73,1141.87 529.96,1142.32 528.99,1142.61 527.84,1142.76 528.77,1159.53 529.88,1159.70 530.27,1159.96 530.55,1160.33 530.71,1160.83">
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
    <junction id="J20" type="traffic_light" x="861.81" y="272.95" incLanes="J21_J20_0 J21_J20_1 E0_J20_0 E0_J20_1 E0_J20_2 S2_J20_0 S2_J20_1 J10_J20_0 J10_J20_1 J10_J20_2 :J20_w1_0 :J20_w2_0 :J20_w3_0 :J20_w0_0" intLanes=":J20_14_0 :J20_1_0 :J20_15_0 :J20_16_0 :J20_4_0 :J20_4_1 :J20_17_0 :J20_18_0 :J20_8_0 :J20_19_0 :J20_20_0 :J20_11_0 :J20_11_1 :J20_21_0 :J20_c0_0 :J20_c1_0 :J20_c2_0 :J20_c3_0" shape="856.64,283.38 867.04,283.35 867.26,282.24 867.53,281.85 867.92,281.57 868.42,281.41 869.03,281.35 869.03,264.55 867.91,264.30 867.52,263.99 867.23,263.56 867.07,263.00 867.01,262.32 856.61,262.32 856.39,263.42 856.11,263.80 855.72,264.06 855.22,264.20 854.61,264.23 853.89,281.02 855.41,281.33 855.95,281.67 856.33,282.12 856.56,282.69">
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
    <junction id="J21" type="priority_stop" x="862.47" y="532.29" incLanes="J22_J21_0 J22_J21_1 E1_J21_0 E1_J21_1 E1_J21_2 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1 J11_J21_2 :J21_w1_0 :J21_w2_0 :J21_w3_0 :J21_w0_0" intLanes=":J21_14_0 :J21_1_0 :J21_15_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_16_0 :J21_8_0 :J21_17_0 :J21_10_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c0_0 :J21_c1_0 :J21_c2_0 :J21_c3_0" shape="859.39,544.51 869.63,542.66 869.65,541.56 869.86,541.18 870.20,540.91 870.67,540.74 871.27,540.69 871.27,523.89 869.26,523.61 868.55,523.26 868.05,522.77 867.74,522.14 867.64,521.38 857.24,521.40 857.02,522.49 856.75,522.86 856.36,523.10 855.86,523.23 855.25,523.23 853.79,539.96 856.57,540.66 857.62,541.31 858.44,542.17 859.03,543.24">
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
    <junction id="J22" type="priority_stop" x="905.56" y="771.04" incLanes="E2_J22_0 E2_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1 J23_J22_0 J23_J22_1 :J22_w1_0 :J22_w2_0 :J22_w3_0 :J22_w0_0" intLanes=":J22_12_0 :J22_1_0 :J22_13_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_14_0 :J22_7_0 :J22_15_0 :J22_9_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0 :J22_c2_0 :J22_c3_0" shape="912.39,776.24 912.39,765.84 910.95,765.47 910.38,765.02 909.92,764.37 909.56,763.55 909.31,762.54 899.08,764.39 899.01,765.50 898.74,765.92 898.32,766.23 897.75,766.45 897.03,766.57 897.94,776.93 899.03,777.05 899.40,777.29 899.64,777.66 899.77,778.14 899.78,778.75 910.16,779.50 910.51,777.69 910.84,777.06 911.26,776.60 911.78,776.33">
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
    <junction id="J23" type="allway_stop" x="876.38" y="1171.08" incLanes="N2_J23_0 N2_J23_1 E3_J23_0 E3_J23_1 E3_J23_2 J22_J23_0 J22_J23_1 J13_J23_0 J13_J23_1 J13_J23_2 :J23_w1_0 :J23_w2_0 :J23_w3_0 :J23_w0_0" intLanes=":J23_0_0 :J23_1_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_4_1 :J23_6_0 :J23_7_0 :J23_8_0 :J23_9_0 :J23_10_0 :J23_11_0 :J23_11_1 :J23_13_0 :J23_c0_0 :J23_c1_0 :J23_c2_0 :J23_c3_0" shape="871.18,1181.48 881.58,1181.48 881.87,1180.37 882.24,1179.98 882.75,1179.70 883.40,1179.54 884.21,1179.48 884.21,1162.68 883.11,1162.46 882.74,1162.18 882.49,1161.79 882.36,1161.29 882.35,1160.69 871.98,1159.93 871.66,1161.28 871.35,1161.75 870.93,1162.06 870.42,1162.24 869.80,1162.27 868.80,1179.04 870.12,1179.38 870.59,1179.72 870.92,1180.19 871.11,1180.77">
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
    <junction id="N0" type="dead_end" x="259.68" y="1286.14" incLanes="J03_N0_0 J03_N0_1 J03_N0_2" intLanes="" shape="259.68,1286.14 268.08,1286.14 259.68,1286.14"/>
    <junction id="N1" type="dead_end" x="535.97" y="1270.72" incLanes="J13_N1_0 J13_N1_1" intLanes="" shape="535.97,1270.72 541.17,1270.72 535.97,1270.72"/>
    <junction id="N2" type="dead_end" x="876.38" y="1291.08" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="876.38,1291.08 881.58,1291.08 876.38,1291.08"/>
    <junction id="S0" type="dead_end" x="226.45" y="110.83" incLanes="J00_S0_0 J00_S0_1 J00_S0_2" intLanes="" shape="226.45,110.83 218.05,110.83 226.45,110.83"/>
    <junction id="S1" type="dead_end" x="550.62" y="139.57" incLanes="J10_S1_0 J10_S1_1" intLanes="" shape="550.62,139.57 545.42,139.57 550.62,139.57"/>
    <junction id="S2" type="dead_end" x="861.81" y="152.95" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="861.81,152.95 856.61,152.95 861.81,152.95"/>
    <junction id="W0" type="dead_end" x="106.45" y="230.83" incLanes="J00_W0_0 J00_W0_1 J00_W0_2" intLanes="" shape="106.45,230.83 106.45,239.23 106.45,230.83"/>
    <junction id="W1" type="dead_end" x="105.44" y="508.86" incLanes="J01_W1_0 J01_W1_1 J01_W1_2" intLanes="" shape="105.44,508.86 105.44,517.26 105.44,508.86"/>
    <junction id="W2" type="dead_end" x="130.69" y="818.77" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="130.69,818.77 130.69,823.97 130.69,818.77"/>
    <junction id="W3" type="dead_end" x="139.68" y="1166.14" incLanes="J03_W3_0 J03_W3_1 J03_W3_2" intLanes="" shape="139.68,1166.14 139.68,1174.54 139.68,1166.14"/>

    <junction id=":J00_16_0" type="internal" x="232.50" y="238.00" incLanes=":J00_0_0" intLanes=":J00_5_0 :J00_5_1 :J00_11_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J00_17_0" type="internal" x="232.21" y="232.24" incLanes=":J00_3_0 W0_J00_1 W0_J00_2" intLanes=":J00_5_0 :J00_5_1 :J00_7_0 :J00_8_0 :J00_9_0 :J00_9_1 :J00_13_0 :J00_13_1 :J00_15_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_18_0" type="internal" x="234.07" y="225.79" incLanes=":J00_4_0" intLanes=":J00_9_0 :J00_9_1 :J00_15_0 :J00_c0_0 :J00_c1_0"/>
    <junction id=":J00_19_0" type="internal" x="227.33" y="225.45" incLanes=":J00_7_0 J01_J00_1 J01_J00_2" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_9_0 :J00_9_1 :J00_11_0 :J00_12_0 :J00_13_0 :J00_13_1 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_20_0" type="internal" x="220.36" y="224.43" incLanes=":J00_8_0" intLanes=":J00_3_0 :J00_13_0 :J00_13_1 :J00_c1_0 :J00_c2_0"/>
    <junction id=":J00_21_0" type="internal" x="220.81" y="229.95" incLanes=":J00_11_0 J10_J00_1 J10_J00_2" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_5_0 :J00_5_1 :J00_7_0 :J00_13_0 :J00_13_1 :J00_15_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_22_0" type="internal" x="220.02" y="237.07" incLanes=":J00_12_0" intLanes=":J00_1_0 :J00_1_1 :J00_7_0 :J00_c2_0 :J00_c3_0"/>
    <junction id=":J00_23_0" type="internal" x="225.53" y="237.11" incLanes=":J00_15_0 S0_J00_1 S0_J00_2" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_5_0 :J00_5_1 :J00_9_0 :J00_9_1 :J00_11_0 :J00_c0_0 :J00_c3_0"/>
    <junction id=":J01_16_0" type="internal" x="219.07" y="514.93" incLanes=":J01_0_0" intLanes=":J01_5_0 :J01_5_1 :J01_11_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J01_17_0" type="internal" x="225.14" y="514.28" incLanes=":J01_3_0 J00_J01_1 J00_J01_2" intLanes=":J01_5_0 :J01_5_1 :J01_7_0 :J01_8_0 :J01_9_0 :J01_9_1 :J01_13_0 :J01_13_1 :J01_15_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_18_0" type="internal" x="232.07" y="515.34" incLanes=":J01_4_0" intLanes=":J01_9_0 :J01_9_1 :J01_15_0 :J01_c0_0 :J01_c1_0"/>
    <junction id=":J01_19_0" type="internal" x="231.10" y="509.65" incLanes=":J01_7_0 W1_J01_1 W1_J01_2" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_9_0 :J01_9_1 :J01_11_0 :J01_12_0 :J01_13_0 :J01_13_1 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_20_0" type="internal" x="232.36" y="502.87" incLanes=":J01_8_0" intLanes=":J01_3_0 :J01_13_0 :J01_13_1 :J01_c1_0 :J01_c2_0"/>
    <junction id=":J01_21_0" type="internal" x="226.52" y="502.19" incLanes=":J01_11_0 J02_J01_1 J02_J01_2" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_5_0 :J01_5_1 :J01_7_0 :J01_13_0 :J01_13_1 :J01_15_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_22_0" type="internal" x="219.45" y="502.30" incLanes=":J01_12_0" intLanes=":J01_1_0 :J01_1_1 :J01_7_0 :J01_c2_0 :J01_c3_0"/>
    <junction id=":J01_23_0" type="internal" x="219.66" y="507.94" incLanes=":J01_15_0 J11_J01_1 J11_J01_2" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_4_0 :J01_5_0 :J01_5_1 :J01_9_0 :J01_9_1 :J01_11_0 :J01_c0_0 :J01_c3_0"/>
    <junction id=":J02_14_0" type="internal" x="243.84" y="821.42" incLanes=":J02_0_0" intLanes=":J02_5_0 :J02_10_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J02_15_0" type="internal" x="249.82" y="822.59" incLanes=":J02_3_0 J01_J02_1 J01_J02_2" intLanes=":J02_5_0 :J02_6_0 :J02_7_0 :J02_8_0 :J02_8_1 :J02_12_0 :J02_13_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_16_0" type="internal" x="256.83" y="821.60" incLanes=":J02_4_0" intLanes=":J02_8_0 :J02_8_1 :J02_13_0 :J02_c0_0 :J02_c1_0"/>
    <junction id=":J02_17_0" type="internal" x="255.32" y="819.28" incLanes=":J02_6_0 W2_J02_1" intLanes=":J02_1_0 :J02_1_1 :J02_3_0 :J02_8_0 :J02_8_1 :J02_10_0 :J02_11_0 :J02_12_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_18_0" type="internal" x="256.78" y="815.33" incLanes=":J02_7_0" intLanes=":J02_3_0 :J02_12_0 :J02_c1_0 :J02_c2_0"/>
    <junction id=":J02_19_0" type="internal" x="251.21" y="814.85" incLanes=":J02_10_0 J03_J02_1 J03_J02_2" intLanes=":J02_0_0 :J02_1_0 :J02_1_1 :J02_5_0 :J02_6_0 :J02_12_0 :J02_13_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_20_0" type="internal" x="244.32" y="815.37" incLanes=":J02_11_0" intLanes=":J02_1_0 :J02_1_1 :J02_6_0 :J02_c2_0 :J02_c3_0"/>
    <junction id=":J02_21_0" type="internal" x="245.28" y="817.70" incLanes=":J02_13_0 J12_J02_1" intLanes=":J02_1_0 :J02_1_1 :J02_3_0 :J02_4_0 :J02_5_0 :J02_8_0 :J02_8_1 :J02_10_0 :J02_c0_0 :J02_c3_0"/>
    <junction id=":J03_16_0" type="internal" x="265.72" y="1172.54" incLanes=":J03_4_0" intLanes=":J03_9_0 :J03_9_1 :J03_15_0 :J03_c0_0 :J03_c1_0"/>
    <junction id=":J03_17_0" type="internal" x="265.01" y="1166.68" incLanes=":J03_7_0 W3_J03_1 W3_J03_2" intLanes=":J03_1_0 :J03_1_1 :J03_3_0 :J03_9_0 :J03_9_1 :J03_11_0 :J03_12_0 :J03_13_0 :J03_13_1 :J03_c1_0 :J03_c2_0"/>
    <junction id=":J03_18_0" type="internal" x="253.44" y="1159.64" incLanes=":J03_12_0" intLanes=":J03_1_0 :J03_1_1 :J03_7_0 :J03_c2_0 :J03_c3_0"/>
    <junction id=":J03_19_0" type="internal" x="253.29" y="1165.13" incLanes=":J03_15_0 J13_J03_1 J13_J03_2" intLanes=":J03_1_0 :J03_1_1 :J03_3_0 :J03_4_0 :J03_5_0 :J03_5_1 :J03_9_0 :J03_9_1 :J03_11_0 :J03_c0_0 :J03_c3_0"/>
    <junction id=":J10_14_0" type="internal" x="553.39" y="266.16" incLanes=":J10_0_0" intLanes=":J10_5_0 :J10_10_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J10_15_0" type="internal" x="554.16" y="260.57" incLanes=":J10_3_0 J00_J10_1 J00_J10_2" intLanes=":J10_5_0 :J10_6_0 :J10_7_0 :J10_8_0 :J10_8_1 :J10_12_0 :J10_13_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_16_0" type="internal" x="554.30" y="253.74" incLanes=":J10_4_0" intLanes=":J10_8_0 :J10_8_1 :J10_13_0 :J10_c0_0 :J10_c1_0"/>
    <junction id=":J10_17_0" type="internal" x="551.52" y="254.35" incLanes=":J10_6_0 J11_J10_1" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_8_0 :J10_8_1 :J10_10_0 :J10_11_0 :J10_12_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_18_0" type="internal" x="547.74" y="252.68" incLanes=":J10_7_0" intLanes=":J10_3_0 :J10_12_0 :J10_c1_0 :J10_c2_0"/>
    <junction id=":J10_19_0" type="internal" x="546.33" y="258.22" incLanes=":J10_10_0 J20_J10_1 J20_J10_2" intLanes=":J10_0_0 :J10_1_0 :J10_1_1 :J10_5_0 :J10_6_0 :J10_12_0 :J10_13_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_20_0" type="internal" x="546.17" y="264.88" incLanes=":J10_11_0" intLanes=":J10_1_0 :J10_1_1 :J10_6_0 :J10_c2_0 :J10_c3_0"/>
    <junction id=":J10_21_0" type="internal" x="549.56" y="264.67" incLanes=":J10_13_0 S1_J10_1" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_4_0 :J10_5_0 :J10_8_0 :J10_8_1 :J10_10_0 :J10_c0_0 :J10_c3_0"/>
    <junction id=":J11_14_0" type="internal" x="543.79" y="510.95" incLanes=":J11_0_0" intLanes=":J11_4_0 :J11_4_1 :J11_9_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J11_15_0" type="internal" x="546.23" y="510.48" incLanes=":J11_2_0 J10_J11_1" intLanes=":J11_4_0 :J11_4_1 :J11_6_0 :J11_7_0 :J11_8_0 :J11_11_0 :J11_11_1 :J11_13_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_16_0" type="internal" x="550.16" y="511.87" incLanes=":J11_3_0" intLanes=":J11_8_0 :J11_13_0 :J11_c0_0 :J11_c1_0"/>
    <junction id=":J11_17_0" type="internal" x="550.97" y="505.97" incLanes=":J11_6_0 J01_J11_1 J01_J11_2" intLanes=":J11_1_0 :J11_2_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0 :J11_11_1 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_18_0" type="internal" x="551.88" y="499.69" incLanes=":J11_7_0" intLanes=":J11_2_0 :J11_11_0 :J11_11_1 :J11_c1_0 :J11_c2_0"/>
    <junction id=":J11_19_0" type="internal" x="547.72" y="499.88" incLanes=":J11_9_0 J12_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_4_1 :J11_6_0 :J11_11_0 :J11_11_1 :J11_13_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J11_20_0" type="internal" x="543.89" y="498.40" incLanes=":J11_10_0" intLanes=":J11_1_0 :J11_6_0 :J11_c2_0 :J11_c3_0"/>
    <junction id=":J11_21_0" type="internal" x="543.14" y="503.88" incLanes=":J11_13_0 J21_J11_1 J21_J11_2" intLanes=":J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_4_1 :J11_8_0 :J11_9_0 :J11_c0_0 :J11_c3_0"/>
    <junction id=":J12_12_0" type="internal" x="574.41" y="804.49" incLanes=":J12_0_0" intLanes=":J12_4_0 :J12_8_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J12_13_0" type="internal" x="575.63" y="800.77" incLanes=":J12_2_0 J02_J12_1" intLanes=":J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_10_0 :J12_11_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_14_0" type="internal" x="575.37" y="796.97" incLanes=":J12_3_0" intLanes=":J12_7_0 :J12_11_0 :J12_c0_0 :J12_c1_0"/>
    <junction id=":J12_15_0" type="internal" x="573.13" y="796.64" incLanes=":J12_5_0 J13_J12_1" intLanes=":J12_1_0 :J12_2_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_16_0" type="internal" x="569.11" y="797.07" incLanes=":J12_6_0" intLanes=":J12_2_0 :J12_10_0 :J12_c1_0 :J12_c2_0"/>
    <junction id=":J12_17_0" type="internal" x="568.55" y="799.39" incLanes=":J12_8_0 J22_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_5_0 :J12_10_0 :J12_11_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_18_0" type="internal" x="568.50" y="803.24" incLanes=":J12_9_0" intLanes=":J12_1_0 :J12_5_0 :J12_c2_0 :J12_c3_0"/>
    <junction id=":J12_19_0" type="internal" x="571.12" y="803.66" incLanes=":J12_11_0 J11_J12_1" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_7_0 :J12_8_0 :J12_c0_0 :J12_c3_0"/>
    <junction id=":J20_14_0" type="internal" x="858.00" y="278.63" incLanes=":J20_0_0" intLanes=":J20_4_0 :J20_4_1 :J20_9_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J20_15_0" type="internal" x="860.89" y="277.84" incLanes=":J20_2_0 S2_J20_1" intLanes=":J20_4_0 :J20_4_1 :J20_6_0 :J20_7_0 :J20_8_0 :J20_11_0 :J20_11_1 :J20_13_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_16_0" type="internal" x="864.71" y="279.36" incLanes=":J20_3_0" intLanes=":J20_8_0 :J20_13_0 :J20_c0_0 :J20_c1_0"/>
    <junction id=":J20_17_0" type="internal" x="865.28" y="273.81" incLanes=":J20_6_0 J10_J20_1 J10_J20_2" intLanes=":J20_1_0 :J20_2_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_11_0 :J20_11_1 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_18_0" type="internal" x="865.03" y="266.83" incLanes=":J20_7_0" intLanes=":J20_2_0 :J20_11_0 :J20_11_1 :J20_c1_0 :J20_c2_0"/>
    <junction id=":J20_19_0" type="internal" x="862.76" y="267.84" incLanes=":J20_9_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_4_0 :J20_4_1 :J20_6_0 :J20_11_0 :J20_11_1 :J20_13_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_20_0" type="internal" x="858.93" y="266.32" incLanes=":J20_10_0" intLanes=":J20_1_0 :J20_6_0 :J20_c2_0 :J20_c3_0"/>
    <junction id=":J20_21_0" type="internal" x="857.76" y="271.82" incLanes=":J20_13_0 E0_J20_1 E0_J20_2" intLanes=":J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_8_0 :J20_9_0 :J20_c0_0 :J20_c3_0"/>
    <junction id=":J21_14_0" type="internal" x="858.03" y="537.39" incLanes=":J21_0_0" intLanes=":J21_4_0 :J21_4_1 :J21_9_0 :J21_c0_0 :J21_c3_0"/>
    <junction id=":J21_15_0" type="internal" x="862.56" y="538.10" incLanes=":J21_2_0 J20_J21_1" intLanes=":J21_4_0 :J21_4_1 :J21_6_0 :J21_7_0 :J21_8_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c0_0 :J21_c1_0"/>
    <junction id=":J21_16_0" type="internal" x="867.27" y="526.68" incLanes=":J21_7_0" intLanes=":J21_2_0 :J21_11_0 :J21_11_1 :J21_c1_0 :J21_c2_0"/>
    <junction id=":J21_17_0" type="internal" x="863.45" y="526.87" incLanes=":J21_9_0 J22_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_11_0 :J21_11_1 :J21_13_0 :J21_c2_0 :J21_c3_0"/>
    <junction id=":J22_12_0" type="internal" x="907.69" y="775.31" incLanes=":J22_0_0" intLanes=":J22_4_0 :J22_8_0 :J22_c0_0 :J22_c3_0"/>
    <junction id=":J22_13_0" type="internal" x="908.86" y="772.10" incLanes=":J22_2_0 J12_J22_1" intLanes=":J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_10_0 :J22_11_0 :J22_c0_0 :J22_c1_0"/>
    <junction id=":J22_14_0" type="internal" x="901.98" y="767.93" incLanes=":J22_6_0" intLanes=":J22_2_0 :J22_10_0 :J22_c1_0 :J22_c2_0"/>
    <junction id=":J22_15_0" type="internal" x="901.95" y="770.55" incLanes=":J22_8_0 E2_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_4_0 :J22_5_0 :J22_10_0 :J22_11_0 :J22_c2_0 :J22_c3_0"/>

    <connection from="E0_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_3_0" tl="J20" linkIndex="3" dir="r" state="o"/>
    <connection from="E0_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_4_0" tl="J20" linkIndex="4" dir="s" state="o"/>
    <connection from="E0_J20" to="J20_J10" fromLane="2" toLane="2" via=":J20_4_1" tl="J20" linkIndex="5" dir="s" state="o"/>
    <connection from="E0_J20" to="J20_S2" fromLane="2" toLane="1" via=":J20_6_0" tl="J20" linkIndex="6" dir="l" state="o"/>
    <connection from="E1_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_3_0" dir="r" state="s"/>
    <connection from="E1_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_4_0" dir="s" state="s"/>
    <connection from="E1_J21" to="J21_J11" fromLane="2" toLane="2" via=":J21_4_1" dir="s" state="s"/>
    <connection from="E1_J21" to="J21_J20" fromLane="2" toLane="1" via=":J21_6_0" dir="l" state="s"/>
    <connection from="E2_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_0_0" dir="r" state="m"/>
    <connection from="E2_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_1_0" dir="s" state="M"/>
    <connection from="E2_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_2_0" dir="l" state="m"/>
    <connection from="E3_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_3_0" dir="r" state="w"/>
    <connection from="E3_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_4_0" dir="s" state="w"/>
    <connection from="E3_J23" to="J23_J13" fromLane="2" toLane="2" via=":J23_4_1" dir="s" state="w"/>
    <connection from="E3_J23" to="J23_J22" fromLane="2" toLane="1" via=":J23_6_0" dir="l" state="w"/>
    <connection from="J00_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_8_0" tl="J01" linkIndex="8" dir="r" state="o"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_9_0" tl="J01" linkIndex="9" dir="s" state="o"/>
    <connection from="J00_J01" to="J01_J02" fromLane="2" toLane="2" via=":J01_9_1" tl="J01" linkIndex="10" dir="s" state="o"/>
    <connection from="J00_J01" to="J01_W1" fromLane="2" toLane="2" via=":J01_11_0" tl="J01" linkIndex="11" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_7_0" tl="J10" linkIndex="7" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_8_0" tl="J10" linkIndex="8" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="2" toLane="2" via=":J10_8_1" tl="J10" linkIndex="9" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="2" toLane="1" via=":J10_10_0" tl="J10" linkIndex="10" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_12_0" tl="J00" linkIndex="12" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_13_0" tl="J00" linkIndex="13" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="2" toLane="2" via=":J00_13_1" tl="J00" linkIndex="14" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="2" toLane="2" via=":J00_15_0" tl="J00" linkIndex="15" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_7_0" tl="J02" linkIndex="7" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_8_0" tl="J02" linkIndex="8" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="2" toLane="2" via=":J02_8_1" tl="J02" linkIndex="9" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="2" toLane="1" via=":J02_10_0" tl="J02" linkIndex="10" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_10_0" tl="J11" linkIndex="10" dir="r" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_11_0" tl="J11" linkIndex="11" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="2" toLane="2" via=":J11_11_1" tl="J11" linkIndex="12" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J12" fromLane="2" toLane="1" via=":J11_13_0" tl="J11" linkIndex="13" dir="l" state="o"/>
    <connection from="J02_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="o"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="o"/>
    <connection from="J02_J01" to="J01_J00" fromLane="2" toLane="2" via=":J01_1_1" tl="J01" linkIndex="2" dir="s" state="o"/>
    <connection from="J02_J01" to="J01_J11" fromLane="2" toLane="2" via=":J01_3_0" tl="J01" linkIndex="3" dir="l" state="o"/>
    <connection from="J02_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_8_0" dir="r" state="s"/>
    <connection from="J02_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_9_0" dir="s" state="s"/>
    <connection from="J02_J03" to="J03_N0" fromLane="2" toLane="2" via=":J03_9_1" dir="s" state="s"/>
    <connection from="J02_J03" to="J03_W3" fromLane="2" toLane="2" via=":J03_11_0" dir="l" state="s"/>
    <connection from="J02_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_6_0" tl="J12" linkIndex="6" dir="r" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_7_0" tl="J12" linkIndex="7" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_8_0" tl="J12" linkIndex="8" dir="l" state="o"/>
    <connection from="J03_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="2" toLane="2" via=":J02_1_1" tl="J02" linkIndex="2" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_J12" fromLane="2" toLane="1" via=":J02_3_0" tl="J02" linkIndex="3" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_10_0" dir="r" state="w"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_11_0" dir="s" state="w"/>
    <connection from="J03_J13" to="J13_J23" fromLane="2" toLane="2" via=":J13_11_1" dir="s" state="w"/>
    <connection from="J03_J13" to="J13_N1" fromLane="2" toLane="1" via=":J13_13_0" dir="l" state="w"/>
    <connection from="J10_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="2" toLane="2" via=":J00_1_1" tl="J00" linkIndex="2" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_S0" fromLane="2" toLane="2" via=":J00_3_0" tl="J00" linkIndex="3" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_7_0" tl="J11" linkIndex="7" dir="r" state="o"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_8_0" tl="J11" linkIndex="8" dir="s" state="o"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="2" via=":J11_9_0" tl="J11" linkIndex="9" dir="l" state="o"/>
    <connection from="J10_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_10_0" tl="J20" linkIndex="10" dir="r" state="o"/>
    <connection from="J10_J20" to="J20_E0" fromLane="1" toLane="1" via=":J20_11_0" tl="J20" linkIndex="11" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_E0" fromLane="2" toLane="2" via=":J20_11_1" tl="J20" linkIndex="12" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="2" toLane="1" via=":J20_13_0" tl="J20" linkIndex="13" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_4_0" tl="J01" linkIndex="4" dir="r" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_5_0" tl="J01" linkIndex="5" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="2" toLane="2" via=":J01_5_1" tl="J01" linkIndex="6" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="2" toLane="2" via=":J01_7_0" tl="J01" linkIndex="7" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_11_0" tl="J10" linkIndex="11" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_12_0" tl="J10" linkIndex="12" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="2" via=":J10_13_0" tl="J10" linkIndex="13" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_3_0" tl="J12" linkIndex="3" dir="r" state="o"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_4_0" tl="J12" linkIndex="4" dir="s" state="o"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_5_0" tl="J12" linkIndex="5" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_10_0" dir="r" state="s"/>
    <connection from="J11_J21" to="J21_E1" fromLane="1" toLane="1" via=":J21_11_0" dir="s" state="s"/>
    <connection from="J11_J21" to="J21_E1" fromLane="2" toLane="2" via=":J21_11_1" dir="s" state="s"/>
    <connection from="J11_J21" to="J21_J22" fromLane="2" toLane="1" via=":J21_13_0" dir="l" state="s"/>
    <connection from="J12_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_4_0" tl="J02" linkIndex="4" dir="r" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_5_0" tl="J02" linkIndex="5" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="2" via=":J02_6_0" tl="J02" linkIndex="6" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="o"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="o"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="2" via=":J11_2_0" tl="J11" linkIndex="2" dir="l" state="o"/>
    <connection from="J12_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_7_0" dir="r" state="w"/>
    <connection from="J12_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_8_0" dir="s" state="w"/>
    <connection from="J12_J13" to="J13_J03" fromLane="1" toLane="2" via=":J13_9_0" dir="l" state="w"/>
    <connection from="J12_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_6_0" dir="r" state="m"/>
    <connection from="J12_J22" to="J22_E2" fromLane="1" toLane="1" via=":J22_7_0" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_8_0" dir="l" state="m"/>
    <connection from="J13_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_4_0" dir="r" state="m"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_5_0" dir="s" state="M"/>
    <connection from="J13_J03" to="J03_W3" fromLane="2" toLane="2" via=":J03_5_1" dir="s" state="M"/>
    <connection from="J13_J03" to="J03_J02" fromLane="2" toLane="2" via=":J03_7_0" dir="l" state="m"/>
    <connection from="J13_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_9_0" tl="J12" linkIndex="9" dir="r" state="o"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_10_0" tl="J12" linkIndex="10" dir="s" state="o"/>
    <connection from="J13_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_11_0" tl="J12" linkIndex="11" dir="l" state="o"/>
    <connection from="J13_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_10_0" dir="r" state="w"/>
    <connection from="J13_J23" to="J23_E3" fromLane="1" toLane="1" via=":J23_11_0" dir="s" state="w"/>
    <connection from="J13_J23" to="J23_E3" fromLane="2" toLane="2" via=":J23_11_1" dir="s" state="w"/>
    <connection from="J13_J23" to="J23_N2" fromLane="2" toLane="1" via=":J23_13_0" dir="l" state="w"/>
    <connection from="J20_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="2" toLane="2" via=":J10_1_1" tl="J10" linkIndex="2" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_S1" fromLane="2" toLane="1" via=":J10_3_0" tl="J10" linkIndex="3" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_E1" fromLane="1" toLane="1" via=":J21_7_0" dir="r" state="m"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_8_0" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="2" via=":J21_9_0" dir="l" state="m"/>
    <connection from="J21_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_3_0" tl="J11" linkIndex="3" dir="r" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_4_0" tl="J11" linkIndex="4" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="2" toLane="2" via=":J11_4_1" tl="J11" linkIndex="5" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J10" fromLane="2" toLane="1" via=":J11_6_0" tl="J11" linkIndex="6" dir="l" state="o"/>
    <connection from="J21_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_E0" fromLane="1" toLane="2" via=":J20_2_0" tl="J20" linkIndex="2" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_E2" fromLane="1" toLane="1" via=":J22_3_0" dir="r" state="s"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_4_0" dir="s" state="s"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_5_0" dir="l" state="s"/>
    <connection from="J22_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_2_0" tl="J12" linkIndex="2" dir="l" state="o"/>
    <connection from="J22_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_0_0" dir="r" state="m"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_1_0" dir="s" state="M"/>
    <connection from="J22_J21" to="J21_E1" fromLane="1" toLane="2" via=":J21_2_0" dir="l" state="m"/>
    <connection from="J22_J23" to="J23_E3" fromLane="1" toLane="1" via=":J23_7_0" dir="r" state="w"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_8_0" dir="s" state="w"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="2" via=":J23_9_0" dir="l" state="w"/>
    <connection from="J23_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_3_0" dir="r" state="w"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_4_0" dir="s" state="w"/>
    <connection from="J23_J13" to="J13_J03" fromLane="2" toLane="2" via=":J13_4_1" dir="s" state="w"/>
    <connection from="J23_J13" to="J13_J12" fromLane="2" toLane="1" via=":J13_6_0" dir="l" state="w"/>
    <connection from="J23_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_9_0" dir="r" state="s"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_10_0" dir="s" state="s"/>
    <connection from="J23_J22" to="J22_E2" fromLane="1" toLane="1" via=":J22_11_0" dir="l" state="s"/>
    <connection from="N0_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_0_0" dir="r" state="s"/>
    <connection from="N0_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_1_0" dir="s" state="s"/>
    <connection from="N0_J03" to="J03_J02" fromLane="2" toLane="2" via=":J03_1_1" dir="s" state="s"/>
    <connection from="N0_J03" to="J03_J13" fromLane="2" toLane="2" via=":J03_3_0" dir="l" state="s"/>
    <connection from="N1_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_0_0" dir="r" state="w"/>
    <connection from="N1_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_1_0" dir="s" state="w"/>
    <connection from="N1_J13" to="J13_J23" fromLane="1" toLane="2" via=":J13_2_0" dir="l" state="w"/>
    <connection from="N2_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_0_0" dir="r" state="w"/>
    <connection from="N2_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_1_0" dir="s" state="w"/>
    <connection from="N2_J23" to="J23_E3" fromLane="1" toLane="2" via=":J23_2_0" dir="l" state="w"/>
    <connection from="S0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_4_0" tl="J00" linkIndex="4" dir="r" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_5_0" tl="J00" linkIndex="5" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="2" toLane="2" via=":J00_5_1" tl="J00" linkIndex="6" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_W0" fromLane="2" toLane="2" via=":J00_7_0" tl="J00" linkIndex="7" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_4_0" tl="J10" linkIndex="4" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_5_0" tl="J10" linkIndex="5" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J00" fromLane="1" toLane="2" via=":J10_6_0" tl="J10" linkIndex="6" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_E0" fromLane="1" toLane="1" via=":J20_7_0" tl="J20" linkIndex="7" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_8_0" tl="J20" linkIndex="8" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="2" via=":J20_9_0" tl="J20" linkIndex="9" dir="l" state="o"/>
    <connection from="W0_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_8_0" tl="J00" linkIndex="8" dir="r" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_9_0" tl="J00" linkIndex="9" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="2" toLane="2" via=":J00_9_1" tl="J00" linkIndex="10" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J01" fromLane="2" toLane="2" via=":J00_11_0" tl="J00" linkIndex="11" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_12_0" tl="J01" linkIndex="12" dir="r" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_13_0" tl="J01" linkIndex="13" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="2" toLane="2" via=":J01_13_1" tl="J01" linkIndex="14" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J02" fromLane="2" toLane="2" via=":J01_15_0" tl="J01" linkIndex="15" dir="l" state="o"/>
    <connection from="W2_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_11_0" tl="J02" linkIndex="11" dir="r" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_12_0" tl="J02" linkIndex="12" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_J03" fromLane="1" toLane="2" via=":J02_13_0" tl="J02" linkIndex="13" dir="l" state="o"/>
    <connection from="W3_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_12_0" dir="r" state="m"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_13_0" dir="s" state="M"/>
    <connection from="W3_J03" to="J03_J13" fromLane="2" toLane="2" via=":J03_13_1" dir="s" state="M"/>
    <connection from="W3_J03" to="J03_N0" fromLane="2" toLane="2" via=":J03_15_0" dir="l" state="m"/>

    <connection from=":J00_0" to="J00_J01" fromLane="0" toLane="1" via=":J00_16_0" dir="r" state="m"/>
    <connection from=":J00_16" to="J00_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_1" to="J00_W0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J00_3" to="J00_S0" fromLane="0" toLane="2" via=":J00_17_0" dir="l" state="m"/>
    <connection from=":J00_17" to="J00_S0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J00_4" to="J00_J10" fromLane="0" toLane="1" via=":J00_18_0" dir="r" state="m"/>
    <connection from=":J00_18" to="J00_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_5" to="J00_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_J01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J00_7" to="J00_W0" fromLane="0" toLane="2" via=":J00_19_0" dir="l" state="m"/>
    <connection from=":J00_19" to="J00_W0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J00_8" to="J00_S0" fromLane="0" toLane="1" via=":J00_20_0" dir="r" state="m"/>
    <connection from=":J00_20" to="J00_S0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_9" to="J00_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_9" to="J00_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J01" fromLane="0" toLane="2" via=":J00_21_0" dir="l" state="m"/>
    <connection from=":J00_21" to="J00_J01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J00_12" to="J00_W0" fromLane="0" toLane="1" via=":J00_22_0" dir="r" state="m"/>
    <connection from=":J00_22" to="J00_W0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J00_13" to="J00_S0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J00_13" to="J00_S0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J00_15" to="J00_J10" fromLane="0" toLane="2" via=":J00_23_0" dir="l" state="m"/>
    <connection from=":J00_23" to="J00_J10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J01_0" to="J01_W1" fromLane="0" toLane="1" via=":J01_16_0" dir="r" state="m"/>
    <connection from=":J01_16" to="J01_W1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_1" to="J01_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_J00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="2" via=":J01_17_0" dir="l" state="m"/>
    <connection from=":J01_17" to="J01_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="1" via=":J01_18_0" dir="r" state="m"/>
    <connection from=":J01_18" to="J01_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_5" to="J01_W1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J01_7" to="J01_J00" fromLane="0" toLane="2" via=":J01_19_0" dir="l" state="m"/>
    <connection from=":J01_19" to="J01_J00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J01_8" to="J01_J11" fromLane="0" toLane="1" via=":J01_20_0" dir="r" state="m"/>
    <connection from=":J01_20" to="J01_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_9" to="J01_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_9" to="J01_J02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_W1" fromLane="0" toLane="2" via=":J01_21_0" dir="l" state="m"/>
    <connection from=":J01_21" to="J01_W1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J01_12" to="J01_J00" fromLane="0" toLane="1" via=":J01_22_0" dir="r" state="m"/>
    <connection from=":J01_22" to="J01_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J01_13" to="J01_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J01_13" to="J01_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J01_15" to="J01_J02" fromLane="0" toLane="2" via=":J01_23_0" dir="l" state="m"/>
    <connection from=":J01_23" to="J01_J02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="1" via=":J02_14_0" dir="r" state="m"/>
    <connection from=":J02_14" to="J02_W2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J02_3" to="J02_J12" fromLane="0" toLane="1" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_4" to="J02_J03" fromLane="0" toLane="1" via=":J02_16_0" dir="r" state="m"/>
    <connection from=":J02_16" to="J02_J03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_5" to="J02_W2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_6" to="J02_J01" fromLane="0" toLane="2" via=":J02_17_0" dir="l" state="m"/>
    <connection from=":J02_17" to="J02_J01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J02_7" to="J02_J12" fromLane="0" toLane="1" via=":J02_18_0" dir="r" state="m"/>
    <connection from=":J02_18" to="J02_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_8" to="J02_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_J03" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J02_10" to="J02_W2" fromLane="0" toLane="1" via=":J02_19_0" dir="l" state="m"/>
    <connection from=":J02_19" to="J02_W2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J02_11" to="J02_J01" fromLane="0" toLane="1" via=":J02_20_0" dir="r" state="m"/>
    <connection from=":J02_20" to="J02_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J02_12" to="J02_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J02_13" to="J02_J03" fromLane="0" toLane="2" via=":J02_21_0" dir="l" state="m"/>
    <connection from=":J02_21" to="J02_J03" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J03_3" to="J03_J13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J03_4" to="J03_N0" fromLane="0" toLane="1" via=":J03_16_0" dir="r" state="m"/>
    <connection from=":J03_16" to="J03_N0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_5" to="J03_W3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_W3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J03_7" to="J03_J02" fromLane="0" toLane="2" via=":J03_17_0" dir="l" state="m"/>
    <connection from=":J03_17" to="J03_J02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J03_8" to="J03_J13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J03_9" to="J03_N0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_9" to="J03_N0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_W3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J03_12" to="J03_J02" fromLane="0" toLane="1" via=":J03_18_0" dir="r" state="m"/>
    <connection from=":J03_18" to="J03_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J03_13" to="J03_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J03_13" to="J03_J13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J03_15" to="J03_N0" fromLane="0" toLane="2" via=":J03_19_0" dir="l" state="m"/>
    <connection from=":J03_19" to="J03_N0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J10_0" to="J10_J11" fromLane="0" toLane="1" via=":J10_14_0" dir="r" state="m"/>
    <connection from=":J10_14" to="J10_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_1" to="J10_J00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_1" to="J10_J00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_3" to="J10_S1" fromLane="0" toLane="1" via=":J10_15_0" dir="l" state="m"/>
    <connection from=":J10_15" to="J10_S1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_4" to="J10_J20" fromLane="0" toLane="1" via=":J10_16_0" dir="r" state="m"/>
    <connection from=":J10_16" to="J10_J20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_5" to="J10_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_6" to="J10_J00" fromLane="0" toLane="2" via=":J10_17_0" dir="l" state="m"/>
    <connection from=":J10_17" to="J10_J00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J10_7" to="J10_S1" fromLane="0" toLane="1" via=":J10_18_0" dir="r" state="m"/>
    <connection from=":J10_18" to="J10_S1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_8" to="J10_J20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J10_10" to="J10_J11" fromLane="0" toLane="1" via=":J10_19_0" dir="l" state="m"/>
    <connection from=":J10_19" to="J10_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J10_11" to="J10_J00" fromLane="0" toLane="1" via=":J10_20_0" dir="r" state="m"/>
    <connection from=":J10_20" to="J10_J00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J10_12" to="J10_S1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="2" via=":J10_21_0" dir="l" state="m"/>
    <connection from=":J10_21" to="J10_J20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_0" to="J11_J01" fromLane="0" toLane="1" via=":J11_14_0" dir="r" state="m"/>
    <connection from=":J11_14" to="J11_J01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_1" to="J11_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J21" fromLane="0" toLane="2" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11_J21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_3" to="J11_J12" fromLane="0" toLane="1" via=":J11_16_0" dir="r" state="m"/>
    <connection from=":J11_16" to="J11_J12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_4" to="J11_J01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_4" to="J11_J01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J10" fromLane="0" toLane="1" via=":J11_17_0" dir="l" state="m"/>
    <connection from=":J11_17" to="J11_J10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="1" via=":J11_18_0" dir="r" state="m"/>
    <connection from=":J11_18" to="J11_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_9" to="J11_J01" fromLane="0" toLane="2" via=":J11_19_0" dir="l" state="m"/>
    <connection from=":J11_19" to="J11_J01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J11_10" to="J11_J10" fromLane="0" toLane="1" via=":J11_20_0" dir="r" state="m"/>
    <connection from=":J11_20" to="J11_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J11_11" to="J11_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J12" fromLane="0" toLane="1" via=":J11_21_0" dir="l" state="m"/>
    <connection from=":J11_21" to="J11_J12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_0" to="J12_J13" fromLane="0" toLane="1" via=":J12_12_0" dir="r" state="m"/>
    <connection from=":J12_12" to="J12_J13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_1" to="J12_J02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="0" toLane="1" via=":J12_13_0" dir="l" state="m"/>
    <connection from=":J12_13" to="J12_J11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="1" via=":J12_14_0" dir="r" state="m"/>
    <connection from=":J12_14" to="J12_J22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_4" to="J12_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J02" fromLane="0" toLane="1" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_6" to="J12_J11" fromLane="0" toLane="1" via=":J12_16_0" dir="r" state="m"/>
    <connection from=":J12_16" to="J12_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="1" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J12_9" to="J12_J02" fromLane="0" toLane="1" via=":J12_18_0" dir="r" state="m"/>
    <connection from=":J12_18" to="J12_J02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J12_10" to="J12_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="1" via=":J12_19_0" dir="l" state="m"/>
    <connection from=":J12_19" to="J12_J22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_N1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J13_6" to="J13_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_7" to="J13_J23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_8" to="J13_N1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_9" to="J13_J03" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J13_10" to="J13_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J13_11" to="J13_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_J23" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_N1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J10" fromLane="0" toLane="1" via=":J20_14_0" dir="r" state="m"/>
    <connection from=":J20_14" to="J20_J10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_1" to="J20_S2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_E0" fromLane="0" toLane="2" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_E0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J20_3" to="J20_J21" fromLane="0" toLane="1" via=":J20_16_0" dir="r" state="m"/>
    <connection from=":J20_16" to="J20_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_4" to="J20_J10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_4" to="J20_J10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_S2" fromLane="0" toLane="1" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_S2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J20_7" to="J20_E0" fromLane="0" toLane="1" via=":J20_18_0" dir="r" state="m"/>
    <connection from=":J20_18" to="J20_E0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_8" to="J20_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_9" to="J20_J10" fromLane="0" toLane="2" via=":J20_19_0" dir="l" state="m"/>
    <connection from=":J20_19" to="J20_J10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J20_10" to="J20_S2" fromLane="0" toLane="1" via=":J20_20_0" dir="r" state="m"/>
    <connection from=":J20_20" to="J20_S2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J20_11" to="J20_E0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_E0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J21" fromLane="0" toLane="1" via=":J20_21_0" dir="l" state="m"/>
    <connection from=":J20_21" to="J20_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="1" via=":J21_14_0" dir="r" state="m"/>
    <connection from=":J21_14" to="J21_J11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_1" to="J21_J20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_E1" fromLane="0" toLane="2" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_E1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J21_6" to="J21_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_7" to="J21_E1" fromLane="0" toLane="1" via=":J21_16_0" dir="r" state="m"/>
    <connection from=":J21_16" to="J21_E1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_9" to="J21_J11" fromLane="0" toLane="2" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":J21_10" to="J21_J20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J21_11" to="J21_E1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_E1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J23" fromLane="0" toLane="1" via=":J22_12_0" dir="r" state="m"/>
    <connection from=":J22_12" to="J22_J23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_1" to="J22_J12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J21" fromLane="0" toLane="1" via=":J22_13_0" dir="l" state="m"/>
    <connection from=":J22_13" to="J22_J21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_3" to="J22_E2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_4" to="J22_J23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_6" to="J22_J21" fromLane="0" toLane="1" via=":J22_14_0" dir="r" state="m"/>
    <connection from=":J22_14" to="J22_J21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":J22_7" to="J22_E2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_J23" fromLane="0" toLane="1" via=":J22_15_0" dir="l" state="m"/>
    <connection from=":J22_15" to="J22_J23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":J22_9" to="J22_J12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J22_10" to="J22_J21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_E3" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J23_3" to="J23_N2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_4" to="J23_J13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_4" to="J23_J13" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J23_6" to="J23_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_7" to="J23_E3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_8" to="J23_N2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_9" to="J23_J13" fromLane="0" toLane="2" dir="l" state="M"/>
    <connection from=":J23_10" to="J23_J22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":J23_11" to="J23_E3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":J23_11" to="J23_E3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":J23_13" to="J23_N2" fromLane="0" toLane="1" dir="l" state="M"/>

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
    <connection from=":J00_w0" to=":J00_c3" fromLane="0" toLane="0" tl="J00" linkIndex="19" dir="s" state="M"/>
    <connection from=":J00_w0" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J10_J00" to=":J00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w1" to=":J00_c0" fromLane="0" toLane="0" tl="J00" linkIndex="16" dir="s" state="M"/>
    <connection from=":J00_w1" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S0_J00" to=":J00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w2" to=":J00_c1" fromLane="0" toLane="0" tl="J00" linkIndex="17" dir="s" state="M"/>
    <connection from=":J00_w2" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W0_J00" to=":J00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_w3" to=":J00_c2" fromLane="0" toLane="0" tl="J00" linkIndex="18" dir="s" state="M"/>
    <connection from=":J00_w3" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J01_J00" to=":J00_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c0" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c1" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c2" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_c3" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w0" to=":J01_c3" fromLane="0" toLane="0" tl="J01" linkIndex="19" dir="s" state="M"/>
    <connection from=":J01_w0" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J01" to=":J01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w1" to=":J01_c0" fromLane="0" toLane="0" tl="J01" linkIndex="16" dir="s" state="M"/>
    <connection from=":J01_w1" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J01" to=":J01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w2" to=":J01_c1" fromLane="0" toLane="0" tl="J01" linkIndex="17" dir="s" state="M"/>
    <connection from=":J01_w2" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J01" to=":J01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_w3" to=":J01_c2" fromLane="0" toLane="0" tl="J01" linkIndex="18" dir="s" state="M"/>
    <connection from=":J01_w3" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="W1_J01" to=":J01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J10_w0" to=":J10_c3" fromLane="0" toLane="0" tl="J10" linkIndex="17" dir="s" state="M"/>
    <connection from=":J10_w0" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J10" to=":J10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w1" to=":J10_c0" fromLane="0" toLane="0" tl="J10" linkIndex="14" dir="s" state="M"/>
    <connection from=":J10_w1" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S1_J10" to=":J10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w2" to=":J10_c1" fromLane="0" toLane="0" tl="J10" linkIndex="15" dir="s" state="M"/>
    <connection from=":J10_w2" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J00_J10" to=":J10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_w3" to=":J10_c2" fromLane="0" toLane="0" tl="J10" linkIndex="16" dir="s" state="M"/>
    <connection from=":J10_w3" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J10" to=":J10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J12_w0" to=":J12_c3" fromLane="0" toLane="0" tl="J12" linkIndex="15" dir="s" state="M"/>
    <connection from=":J12_w0" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J12" to=":J12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w1" to=":J12_c0" fromLane="0" toLane="0" tl="J12" linkIndex="12" dir="s" state="M"/>
    <connection from=":J12_w1" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J12" to=":J12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w2" to=":J12_c1" fromLane="0" toLane="0" tl="J12" linkIndex="13" dir="s" state="M"/>
    <connection from=":J12_w2" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J02_J12" to=":J12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_w3" to=":J12_c2" fromLane="0" toLane="0" tl="J12" linkIndex="14" dir="s" state="M"/>
    <connection from=":J12_w3" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J13_J12" to=":J12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":J20_w0" to=":J20_c3" fromLane="0" toLane="0" tl="J20" linkIndex="17" dir="s" state="M"/>
    <connection from=":J20_w0" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J21_J20" to=":J20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w1" to=":J20_c0" fromLane="0" toLane="0" tl="J20" linkIndex="14" dir="s" state="M"/>
    <connection from=":J20_w1" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E0_J20" to=":J20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w2" to=":J20_c1" fromLane="0" toLane="0" tl="J20" linkIndex="15" dir="s" state="M"/>
    <connection from=":J20_w2" to="J20_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="S2_J20" to=":J20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_w3" to=":J20_c2" fromLane="0" toLane="0" tl="J20" linkIndex="16" dir="s" state="M"/>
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
    <connection from="E1_J21" to=":J21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w2" to=":J21_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J21_w2" to="J21_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J20_J21" to=":J21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_w3" to=":J21_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J21_w3" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J11_J21" to=":J21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c0" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c1" to=":J22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c2" to=":J22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_c3" to=":J22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w0" to=":J22_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w0" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="E2_J22" to=":J22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_w1" to=":J22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J22_w1" to="J22_E2" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from="E3_J23" to=":J23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w2" to=":J23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":J23_w2" to="J23_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="J22_J23" to=":J23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_w3" to=":J23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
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
