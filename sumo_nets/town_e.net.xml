<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=a39186015e60560652669c0fa41f51a35785f677b8f0831844b806c033cdd9c9 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="105.84,116.57,688.72,901.67" origBoundary="105.84,116.57,688.72,901.67" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="13.89" length="15.85" width="3.20" shape="224.94,273.25 224.48,269.40 224.28,265.36 224.23,261.31 224.24,257.43"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="7.57" length="12.80" width="3.50" shape="224.94,273.25 225.12,270.63 226.66,268.56 229.53,267.03 233.76,266.04"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="6.26" length="9.18" width="3.50" shape="227.44,257.43 227.80,260.00 228.89,261.72 230.71,262.58 233.25,262.58"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="13.89" length="15.32" width="3.20" shape="227.44,257.43 227.43,261.23 227.46,265.10 227.64,268.95 228.09,272.72"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="6.73" length="9.63" width="3.20" shape="218.60,263.72 221.06,263.33 222.83,262.15 223.89,260.18 224.24,257.43"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="11.11" length="14.98" width="3.50" shape="218.60,263.72 222.96,263.69 225.95,263.55 228.93,263.21 233.25,262.58"/>
        <lane id=":J00_5_1" index="1" speed="11.11" length="14.98" width="3.50" shape="218.60,267.22 223.11,267.19 226.21,267.04 229.28,266.69 233.76,266.04"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="7.91" length="12.00" width="3.20" shape="218.60,267.22 222.40,267.56 225.26,268.59 227.15,270.31 228.09,272.72"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="13.89" length="12.27" width="3.20" shape="258.18,471.46 256.20,459.36"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="7.04" length="12.03" width="3.20" shape="258.18,471.46 258.32,468.71 259.72,466.74 262.39,465.56 266.31,465.17"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="7.37" length="10.38" width="3.20" shape="259.36,458.83 260.19,461.60 261.63,463.59 263.67,464.77 266.31,465.17"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="13.89" length="12.30" width="3.20" shape="259.36,458.83 261.35,470.97"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="6.18" length="9.05" width="3.20" shape="251.29,465.17 253.80,464.81 255.46,463.72 256.26,461.90 256.20,459.36"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.33" length="15.02" width="3.20" shape="251.29,465.17 266.31,465.17"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="8.06" length="12.71" width="3.20" shape="251.29,465.17 255.35,465.53 258.38,466.62 260.38,468.43 261.35,470.97"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.71" length="9.54" width="3.20" shape="281.83,571.15 279.35,571.18 277.44,572.07 276.10,573.83 275.32,576.45"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="8.33" length="14.65" width="3.20" shape="281.83,571.15 278.16,570.68 274.55,570.37 270.92,570.19 267.22,570.13"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="9.28" length="3.95" width="3.20" shape="281.83,571.15 278.14,570.07 278.05,570.01"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" speed="9.28" length="11.04" width="3.20" shape="278.05,570.01 275.31,568.04 273.33,565.06 272.21,561.13"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="7.99" length="10.89" width="3.20" shape="275.37,560.64 276.19,563.53 277.61,565.71 279.65,567.20 282.29,567.98"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="13.89" length="15.87" width="3.20" shape="275.37,560.64 275.80,564.50 275.94,568.55 275.77,572.59 275.32,576.45"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" speed="7.75" length="4.59" width="3.20" shape="275.37,560.64 275.42,564.79 275.24,565.19"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="7.75" length="10.25" width="3.20" shape="275.24,565.19 274.08,567.76 271.35,569.54 267.22,570.13"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="6.20" length="9.07" width="3.20" shape="267.22,566.93 269.75,566.57 271.42,565.48 272.24,563.67 272.21,561.13"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="8.33" length="15.12" width="3.20" shape="267.22,566.93 270.99,566.99 274.78,567.18 278.55,567.51 282.29,567.98"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="7.74" length="4.37" width="3.20" shape="267.22,566.93 271.35,567.53 271.52,567.64"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" speed="7.74" length="10.48" width="3.20" shape="271.52,567.64 274.07,569.31 275.39,572.29 275.32,576.45"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="6.18" length="9.05" width="3.20" shape="272.16,575.94 272.21,573.40 271.40,571.58 269.74,570.49 267.22,570.13"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="13.89" length="14.86" width="3.20" shape="272.16,575.94 272.62,572.24 272.78,568.54 272.64,564.83 272.21,561.13"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="8.17" length="3.98" width="3.20" shape="272.16,575.94 273.31,572.13"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="8.17" length="10.65" width="3.20" shape="273.31,572.13 273.36,571.98 275.44,569.34 278.42,568.00 282.29,567.98"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.60" length="9.31" width="3.50" shape="240.30,782.03 239.95,779.43 238.90,777.58 237.15,776.46 234.70,776.09"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="13.89" length="22.77" width="3.20" shape="240.30,782.03 240.48,777.07 240.93,770.67 241.53,764.27 242.16,759.35"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="8.79" length="18.10" width="3.50" shape="240.30,782.03 240.90,776.36 242.71,772.39 245.73,770.12 249.95,769.54"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="6.55" length="9.45" width="3.20" shape="249.55,776.53 246.90,776.75 245.01,777.74 243.88,779.50 243.50,782.03"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="13.89" length="14.96" width="3.50" shape="249.55,776.53 234.70,776.09"/>
        <lane id=":J03_4_1" index="1" speed="13.89" length="14.96" width="3.50" shape="249.75,773.04 234.70,772.59"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="8.68" length="18.14" width="3.20" shape="249.75,773.04 245.62,771.97 242.98,769.34 241.83,765.13 242.16,759.35"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="6.33" length="9.17" width="3.50" shape="245.32,759.87 245.26,762.45 246.04,764.34 247.67,765.54 250.14,766.05"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="13.89" length="22.25" width="3.20" shape="245.32,759.87 244.69,764.71 244.11,770.93 243.67,777.15 243.50,782.03"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="9.56" length="18.14" width="3.50" shape="245.32,759.87 243.87,765.43 241.62,769.41 238.56,771.79 234.70,772.59"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" speed="7.50" length="10.73" width="3.20" shape="234.70,765.59 237.58,765.20 239.78,764.03 241.31,762.08 242.16,759.35"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="13.89" length="15.35" width="3.50" shape="234.70,765.59 250.14,766.05"/>
        <lane id=":J03_11_1" index="1" speed="13.89" length="15.35" width="3.50" shape="234.70,769.09 249.95,769.54"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" speed="8.89" length="17.66" width="3.20" shape="234.70,769.09 238.55,769.90 241.30,772.33 242.95,776.37 243.50,782.03"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="6.47" length="9.07" width="3.50" shape="437.75,227.13 438.10,229.65 439.13,231.44 440.86,232.50 443.27,232.83"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="13.89" length="15.53" width="3.00" shape="437.75,227.13 437.70,242.66"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="7.30" length="10.26" width="3.00" shape="428.53,233.99 431.25,233.22 433.19,231.82 434.36,229.79 434.75,227.13"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="11.11" length="14.58" width="3.50" shape="428.53,233.99 432.88,233.37 435.87,233.05 438.88,232.90 443.27,232.83"/>
        <lane id=":J10_3_1" index="1" speed="11.11" length="14.58" width="3.50" shape="429.03,237.46 433.25,236.86 436.15,236.54 439.06,236.40 443.31,236.33"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="7.03" length="11.87" width="3.00" shape="429.03,237.46 432.85,237.30 435.57,238.12 437.19,239.90 437.70,242.66"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="13.89" length="15.49" width="3.00" shape="434.70,242.63 434.75,227.13"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="7.45" length="2.77" width="3.50" shape="434.70,242.63 435.26,239.91"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="7.45" length="9.24" width="3.50" shape="435.26,239.91 436.89,237.96 439.57,236.77 443.31,236.33"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="13.89" length="12.36" width="3.00" shape="433.22,471.28 432.55,468.02 432.25,465.20 432.20,462.35 432.24,459.00"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="7.22" length="2.63" width="3.20" shape="433.22,471.28 433.16,468.65"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="7.22" length="9.49" width="3.20" shape="433.16,468.65 434.42,466.56 437.00,465.00 440.90,463.98"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="6.11" length="8.96" width="3.20" shape="435.24,459.04 435.57,461.55 436.62,463.22 438.40,464.02 440.90,463.98"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="13.89" length="11.60" width="3.00" shape="435.24,459.04 435.18,462.26 435.21,464.85 435.47,467.41 436.13,470.55"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="6.70" length="9.56" width="3.00" shape="426.56,465.20 429.02,464.81 430.78,463.65 431.86,461.71 432.24,459.00"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="8.33" length="14.41" width="3.20" shape="426.56,465.20 430.22,465.12 433.75,464.89 437.28,464.51 440.90,463.98"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="8.11" length="11.87" width="3.00" shape="426.56,465.20 430.25,465.53 433.07,466.54 435.03,468.21 436.13,470.55"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="7.82" length="10.23" width="3.00" shape="472.80,597.06 470.29,597.79 468.35,599.16 466.98,601.19 466.17,603.87"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="8.33" length="15.60" width="3.20" shape="472.80,597.06 468.98,597.42 465.03,597.46 461.07,597.23 457.25,596.78"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="8.55" length="3.93" width="3.00" shape="472.80,597.06 469.17,596.95 468.90,596.82"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="8.55" length="11.17" width="3.00" shape="468.90,596.82 466.22,595.46 463.96,592.60 462.39,588.36"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="7.20" length="10.46" width="3.20" shape="465.30,587.64 466.40,590.66 467.94,592.71 469.92,593.79 472.34,593.90"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="13.89" length="16.35" width="3.00" shape="465.30,587.64 466.07,591.53 466.51,595.72 466.57,599.94 466.17,603.87"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="7.40" length="4.86" width="3.20" shape="465.30,587.64 465.80,592.22 465.71,592.45"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="7.40" length="10.78" width="3.20" shape="465.71,592.45 464.63,595.27 461.78,596.79 457.25,596.78"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="5.80" length="9.03" width="3.00" shape="457.72,593.61 460.34,593.62 461.99,592.75 462.68,591.00 462.39,588.36"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="8.33" length="14.68" width="3.20" shape="457.72,593.61 461.39,594.06 465.03,594.29 468.67,594.25 472.34,593.90"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="8.19" length="4.33" width="3.00" shape="457.72,593.61 461.89,594.77"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" speed="8.19" length="10.91" width="3.00" shape="461.89,594.77 461.99,594.80 464.83,596.90 466.22,599.93 466.17,603.87"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="6.77" length="10.15" width="3.20" shape="463.21,603.35 463.20,600.85 462.21,598.93 460.23,597.57 457.25,596.78"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="13.89" length="15.11" width="3.00" shape="463.21,603.35 463.62,599.61 463.58,595.83 463.15,592.06 462.39,588.36"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="9.09" length="3.21" width="3.20" shape="463.21,603.35 464.14,600.28"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" speed="9.09" length="10.95" width="3.20" shape="464.14,600.28 464.33,599.63 466.23,596.81 468.90,594.90 472.34,593.90"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="6.63" length="9.07" width="3.50" shape="431.89,792.51 431.55,790.01 430.54,788.18 428.86,787.03 426.50,786.54"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="13.89" length="23.35" width="3.00" shape="431.89,792.51 432.11,787.46 432.64,780.86 433.34,774.28 434.05,769.27"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="9.74" length="5.94" width="3.50" shape="431.89,792.51 432.55,786.99 432.72,786.65"/>
    </edge>
    <edge id=":J13_14" function="internal">
        <lane id=":J13_14_0" index="0" speed="9.74" length="13.38" width="3.50" shape="432.72,786.65 434.54,782.84 437.84,780.06 442.47,778.64"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="7.85" length="12.10" width="3.00" shape="443.43,785.57 439.70,786.45 437.03,787.90 435.42,789.92 434.89,792.51"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="13.89" length="16.68" width="3.50" shape="443.43,785.57 438.43,786.29 434.99,786.67 431.53,786.75 426.50,786.54"/>
        <lane id=":J13_4_1" index="1" speed="13.89" length="16.68" width="3.50" shape="442.95,782.11 438.15,782.79 434.85,783.17 431.53,783.25 426.69,783.04"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="8.38" length="19.30" width="3.00" shape="442.95,782.11 438.10,781.90 435.00,779.69 433.65,775.48 434.05,769.27"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="5.93" length="9.15" width="3.50" shape="437.00,769.79 436.90,772.46 437.70,774.25 439.40,775.15 441.99,775.17"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="13.89" length="22.83" width="3.00" shape="437.00,769.79 436.31,774.72 435.62,781.12 435.10,787.54 434.89,792.51"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="9.43" length="5.24" width="3.50" shape="437.00,769.79 435.69,774.86"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" speed="9.43" length="13.14" width="3.50" shape="435.69,774.86 435.45,775.76 433.22,779.95 430.30,782.38 426.69,783.04"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="7.39" length="10.78" width="3.00" shape="427.09,776.06 429.66,775.75 431.68,774.52 433.14,772.36 434.05,769.27"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="13.89" length="15.31" width="3.50" shape="427.09,776.06 431.52,776.24 434.56,776.16 437.59,775.80 441.99,775.17"/>
        <lane id=":J13_11_1" index="1" speed="13.89" length="15.31" width="3.50" shape="426.89,779.55 431.52,779.74 434.70,779.66 437.87,779.30 442.47,778.64"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="8.90" length="16.95" width="3.00" shape="426.89,779.55 430.39,780.53 432.89,783.02 434.39,787.01 434.89,792.51"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="6.62" length="9.27" width="3.50" shape="570.47,225.57 570.83,228.09 571.91,229.88 573.70,230.96 576.22,231.32"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="8.33" length="15.02" width="3.50" shape="570.47,225.57 570.42,240.59"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" speed="11.11" length="11.54" width="3.50" shape="564.66,231.37 576.22,231.32"/>
        <lane id=":J20_2_1" index="1" speed="11.11" length="11.54" width="3.50" shape="564.70,234.87 576.22,234.82"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.56" length="9.28" width="3.50" shape="564.70,234.87 567.23,235.20 569.03,236.26 570.09,238.06 570.42,240.59"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="6.55" length="9.16" width="3.20" shape="567.78,437.67 568.10,440.13 569.16,441.89 570.95,442.95 573.47,443.30"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="8.33" length="11.45" width="3.50" shape="567.78,437.67 567.74,440.87 567.68,443.40 567.50,445.93 567.13,449.10"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="8.33" length="11.79" width="3.20" shape="561.72,443.97 564.94,443.52 567.57,443.33 570.22,443.29 573.47,443.30"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="6.00" length="9.24" width="3.50" shape="561.72,443.97 564.40,443.91 566.19,444.74 567.10,446.47 567.13,449.10"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.43" length="9.33" width="3.50" shape="555.06,586.38 552.43,586.74 550.61,587.81 549.61,589.60 549.43,592.10"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="8.33" length="11.93" width="3.20" shape="555.06,586.38 551.79,586.37 549.09,586.40 546.41,586.57 543.16,586.96"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" speed="6.31" length="9.18" width="3.20" shape="549.86,577.38 549.89,579.92 550.77,581.73 552.49,582.82 555.06,583.18"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="8.33" length="14.76" width="3.50" shape="549.86,577.38 549.46,581.07 549.25,584.73 549.24,588.40 549.43,592.10"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="8.33" length="12.56" width="3.20" shape="549.86,577.38 549.00,581.28 547.60,584.17 545.65,586.07 543.16,586.96"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="8.33" length="12.38" width="3.20" shape="542.71,583.79 546.02,583.40 548.87,583.22 551.72,583.18 555.06,583.18"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="7.30" length="2.79" width="3.50" shape="542.71,583.79 545.38,583.99 545.47,584.06"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="7.30" length="9.41" width="3.50" shape="545.47,584.06 547.39,585.44 548.74,588.15 549.43,592.10"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="6.63" length="9.33" width="3.50" shape="568.65,769.16 566.13,769.52 564.34,770.61 563.26,772.43 562.90,774.98"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="13.89" length="11.98" width="3.50" shape="568.65,769.16 565.17,769.15 562.78,769.17 560.40,769.36 556.95,769.79"/>
        <lane id=":J23_1_1" index="1" speed="13.89" length="11.98" width="3.50" shape="568.65,765.66 565.02,765.65 562.54,765.68 560.06,765.87 556.47,766.33"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="7.01" length="9.92" width="3.50" shape="562.03,752.79 562.62,755.36 563.92,757.19 565.93,758.29 568.65,758.66"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="8.33" length="22.20" width="3.50" shape="562.03,752.79 562.90,774.98"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" speed="8.70" length="16.09" width="3.50" shape="562.03,752.79 562.06,758.37 561.14,762.49 559.27,765.14 556.47,766.33"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="13.89" length="12.95" width="3.50" shape="555.50,759.39 559.38,758.90 562.05,758.69 564.73,758.65 568.65,758.66"/>
        <lane id=":J23_6_1" index="1" speed="13.89" length="12.95" width="3.50" shape="555.98,762.86 559.72,762.38 562.29,762.18 564.88,762.15 568.65,762.16"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="8.08" length="3.05" width="3.50" shape="555.98,762.86 559.01,763.26"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" speed="8.08" length="12.84" width="3.50" shape="559.01,763.26 561.17,765.41 562.47,769.32 562.90,774.98"/>
    </edge>

    <edge id="E2_J22" from="E2" to="J22" priority="2">
        <lane id="E2_J22_0" index="0" speed="8.33" length="112.04" width="3.20" shape="667.10,586.38 555.06,586.38"/>
    </edge>
    <edge id="E3_J23" from="E3" to="J23" priority="2">
        <lane id="E3_J23_0" index="0" speed="13.89" length="112.50" width="3.50" shape="681.15,769.16 568.65,769.16"/>
        <lane id="E3_J23_1" index="1" speed="13.89" length="112.50" width="3.50" shape="681.15,765.66 568.65,765.66"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="1">
        <lane id="J00_J01_0" index="0" speed="13.89" length="188.72" width="3.20" shape="228.09,272.72 259.36,458.83"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="1">
        <lane id="J00_J10_0" index="0" speed="11.11" length="197.36" width="3.50" shape="233.25,262.58 428.53,233.99"/>
        <lane id="J00_J10_1" index="1" speed="11.11" length="197.36" width="3.50" shape="233.76,266.04 429.03,237.46"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="1">
        <lane id="J00_S0_0" index="0" speed="13.89" length="108.46" width="3.20" shape="224.24,257.43 224.24,148.97"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="1">
        <lane id="J01_J00_0" index="0" speed="13.89" length="188.72" width="3.20" shape="256.20,459.36 224.94,273.25"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="1">
        <lane id="J01_J02_0" index="0" speed="13.89" length="90.76" width="3.20" shape="261.35,470.97 275.37,560.64"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="2">
        <lane id="J01_J11_0" index="0" speed="8.33" length="160.25" width="3.20" shape="266.31,465.17 426.56,465.20"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="1">
        <lane id="J02_J01_0" index="0" speed="13.89" length="90.76" width="3.20" shape="272.21,561.13 258.18,471.46"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="1">
        <lane id="J02_J03_0" index="0" speed="13.89" length="185.85" width="3.20" shape="275.32,576.45 245.32,759.87"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="2">
        <lane id="J02_J12_0" index="0" speed="8.33" length="177.29" width="3.20" shape="282.29,567.98 457.72,593.61"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="2">
        <lane id="J02_W2_0" index="0" speed="8.33" length="112.23" width="3.20" shape="267.22,570.13 154.99,570.13"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="1">
        <lane id="J03_J02_0" index="0" speed="13.89" length="185.85" width="3.20" shape="242.16,759.35 272.16,575.94"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="2">
        <lane id="J03_J13_0" index="0" speed="13.89" length="177.23" width="3.50" shape="250.14,766.05 427.09,776.06"/>
        <lane id="J03_J13_1" index="1" speed="13.89" length="177.23" width="3.50" shape="249.95,769.54 426.89,779.55"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="1">
        <lane id="J03_N0_0" index="0" speed="13.89" length="108.81" width="3.20" shape="243.50,782.03 243.50,890.84"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="2">
        <lane id="J03_W3_0" index="0" speed="13.89" length="112.80" width="3.50" shape="234.70,776.09 121.90,776.09"/>
        <lane id="J03_W3_1" index="1" speed="13.89" length="112.80" width="3.50" shape="234.70,772.59 121.90,772.59"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="3">
        <lane id="J10_J11_0" index="0" speed="13.89" length="216.39" width="3.00" shape="437.70,242.66 435.24,459.04"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="1">
        <lane id="J10_J20_0" index="0" speed="11.11" length="121.39" width="3.50" shape="443.27,232.83 564.66,231.37"/>
        <lane id="J10_J20_1" index="1" speed="11.11" length="121.39" width="3.50" shape="443.31,236.33 564.70,234.87"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="3">
        <lane id="J10_S1_0" index="0" speed="13.89" length="108.96" width="3.00" shape="434.75,227.13 434.75,118.17"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="3">
        <lane id="J11_J10_0" index="0" speed="13.89" length="216.39" width="3.00" shape="432.24,459.00 434.70,242.63"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="3">
        <lane id="J11_J12_0" index="0" speed="13.89" length="120.66" width="3.00" shape="436.13,470.55 465.30,587.64"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="2">
        <lane id="J11_J21_0" index="0" speed="8.33" length="122.47" width="3.20" shape="440.90,463.98 561.72,443.97"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="2">
        <lane id="J12_J02_0" index="0" speed="8.33" length="177.29" width="3.20" shape="457.25,596.78 281.83,571.15"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="3">
        <lane id="J12_J11_0" index="0" speed="13.89" length="120.66" width="3.00" shape="462.39,588.36 433.22,471.28"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="3">
        <lane id="J12_J13_0" index="0" speed="13.89" length="168.47" width="3.00" shape="466.17,603.87 437.00,769.79"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="2">
        <lane id="J12_J22_0" index="0" speed="8.33" length="71.09" width="3.20" shape="472.34,593.90 542.71,583.79"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="2">
        <lane id="J13_J03_0" index="0" speed="13.89" length="177.23" width="3.50" shape="426.50,786.54 249.55,776.53"/>
        <lane id="J13_J03_1" index="1" speed="13.89" length="177.23" width="3.50" shape="426.69,783.04 249.75,773.04"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="3">
        <lane id="J13_J12_0" index="0" speed="13.89" length="168.47" width="3.00" shape="434.05,769.27 463.21,603.35"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="2">
        <lane id="J13_J23_0" index="0" speed="13.89" length="114.60" width="3.50" shape="441.99,775.17 555.50,759.39"/>
        <lane id="J13_J23_1" index="1" speed="13.89" length="114.60" width="3.50" shape="442.47,778.64 555.98,762.86"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="3">
        <lane id="J13_N1_0" index="0" speed="13.89" length="109.16" width="3.00" shape="434.89,792.51 434.89,901.67"/>
    </edge>
    <edge id="J20_E0" from="J20" to="E0" priority="1">
        <lane id="J20_E0_0" index="0" speed="11.11" length="112.50" width="3.50" shape="576.22,231.32 688.72,231.32"/>
        <lane id="J20_E0_1" index="1" speed="11.11" length="112.50" width="3.50" shape="576.22,234.82 688.72,234.82"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="1">
        <lane id="J20_J21_0" index="0" speed="8.33" length="197.10" width="3.50" shape="570.42,240.59 567.78,437.67"/>
    </edge>
    <edge id="J21_E1" from="J21" to="E1" priority="2">
        <lane id="J21_E1_0" index="0" speed="8.33" length="112.46" width="3.20" shape="573.47,443.30 685.93,443.30"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="1">
        <lane id="J21_J22_0" index="0" speed="8.33" length="129.44" width="3.50" shape="567.13,449.10 549.86,577.38"/>
    </edge>
    <edge id="J22_E2" from="J22" to="E2" priority="2">
        <lane id="J22_E2_0" index="0" speed="8.33" length="112.04" width="3.20" shape="555.06,583.18 667.10,583.18"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="2">
        <lane id="J22_J12_0" index="0" speed="8.33" length="71.09" width="3.20" shape="543.16,586.96 472.80,597.06"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="1">
        <lane id="J22_J23_0" index="0" speed="8.33" length="161.18" width="3.50" shape="549.43,592.10 562.03,752.79"/>
    </edge>
    <edge id="J23_E3" from="J23" to="E3" priority="2">
        <lane id="J23_E3_0" index="0" speed="13.89" length="112.50" width="3.50" shape="568.65,758.66 681.15,758.66"/>
        <lane id="J23_E3_1" index="1" speed="13.89" length="112.50" width="3.50" shape="568.65,762.16 681.15,762.16"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="2">
        <lane id="J23_J13_0" index="0" speed="13.89" length="114.60" width="3.50" shape="556.95,769.79 443.43,785.57"/>
        <lane id="J23_J13_1" index="1" speed="13.89" length="114.60" width="3.50" shape="556.47,766.33 442.95,782.11"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="1">
        <lane id="J23_N2_0" index="0" speed="8.33" length="108.93" width="3.50" shape="562.90,774.98 562.90,883.91"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="1">
        <lane id="N0_J03_0" index="0" speed="13.89" length="108.81" width="3.20" shape="240.30,890.84 240.30,782.03"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="3">
        <lane id="N1_J13_0" index="0" speed="13.89" length="109.16" width="3.00" shape="431.89,901.67 431.89,792.51"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="1">
        <lane id="S0_J00_0" index="0" speed="13.89" length="108.46" width="3.20" shape="227.44,148.97 227.44,257.43"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="3">
        <lane id="S1_J10_0" index="0" speed="13.89" length="108.96" width="3.00" shape="437.75,118.17 437.75,227.13"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="1">
        <lane id="S2_J20_0" index="0" speed="8.33" length="109.00" width="3.50" shape="570.47,116.57 570.47,225.57"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="1">
        <lane id="W0_J00_0" index="0" speed="11.11" length="112.76" width="3.50" shape="105.84,263.72 218.60,263.72"/>
        <lane id="W0_J00_1" index="1" speed="11.11" length="112.76" width="3.50" shape="105.84,267.22 218.60,267.22"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="2">
        <lane id="W1_J01_0" index="0" speed="8.33" length="112.22" width="3.20" shape="139.07,465.17 251.29,465.17"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="2">
        <lane id="W2_J02_0" index="0" speed="8.33" length="112.23" width="3.20" shape="154.99,566.93 267.22,566.93"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="2">
        <lane id="W3_J03_0" index="0" speed="13.89" length="112.80" width="3.50" shape="121.90,765.59 234.70,765.59"/>
        <lane id="W3_J03_1" index="1" speed="13.89" length="112.80" width="3.50" shape="121.90,769.09 234.70,769.09"/>
    </edge>

    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrrrGg"/>
        <phase duration="3"  state="yyrrrryy"/>
        <phase duration="2"  state="rrrrrrrr"/>
        <phase duration="25" state="rrGGGGrr"/>
        <phase duration="3"  state="rryyyyrr"/>
        <phase duration="2"  state="rrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="25" state="GgGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="2"  state="rrrrrrr"/>
        <phase duration="25" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
        <phase duration="2"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrr"/>
        <phase duration="3"  state="yyrrr"/>
        <phase duration="2"  state="rrrrr"/>
        <phase duration="25" state="rrGGG"/>
        <phase duration="3"  state="rryyy"/>
        <phase duration="2"  state="rrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrrGg"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="2"  state="rrrrrrr"/>
        <phase duration="25" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
        <phase duration="2"  state="rrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="688.72" y="236.57" incLanes="J20_E0_0 J20_E0_1" intLanes="" shape="688.72,229.57 688.72,236.57"/>
    <junction id="E1" type="dead_end" x="685.93" y="444.90" incLanes="J21_E1_0" intLanes="" shape="685.93,441.70 685.93,444.90"/>
    <junction id="E2" type="dead_end" x="667.10" y="584.78" incLanes="J22_E2_0" intLanes="" shape="667.10,584.78 667.10,581.58 667.10,584.78"/>
    <junction id="E3" type="dead_end" x="681.15" y="763.91" incLanes="J23_E3_0 J23_E3_1" intLanes="" shape="681.15,763.91 681.15,756.91 681.15,763.91"/>
    <junction id="J00" type="allway_stop" x="225.84" y="268.97" incLanes="J01_J00_0 S0_J00_0 W0_J00_0 W0_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_5_0 :J00_5_1 :J00_7_0" shape="223.36,273.51 229.67,272.45 229.86,270.18 230.42,269.31 231.30,268.62 232.50,268.11 234.01,267.77 233.00,260.85 230.80,260.73 230.03,260.28 229.48,259.58 229.15,258.63 229.04,257.43 222.64,257.43 222.19,259.95 221.63,260.83 220.84,261.47 219.83,261.84 218.60,261.97 218.60,268.97 220.90,269.47 221.79,270.11 222.49,270.99 223.01,272.12">
        <request index="0" response="11110000" foes="11110000" cont="0"/>
        <request index="1" response="11101000" foes="11101000" cont="0"/>
        <request index="2" response="01100000" foes="01100000" cont="0"/>
        <request index="3" response="11100010" foes="11100010" cont="0"/>
        <request index="4" response="00000001" foes="00000001" cont="0"/>
        <request index="5" response="00001111" foes="00001111" cont="0"/>
        <request index="6" response="00001111" foes="00001111" cont="0"/>
        <request index="7" response="00001011" foes="00001011" cont="0"/>
    </junction>
    <junction id="J01" type="allway_stop" x="259.07" y="466.77" incLanes="J02_J01_0 J00_J01_0 W1_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_6_0" shape="256.60,471.71 262.93,470.72 263.03,468.53 263.46,467.76 264.16,467.21 265.10,466.88 266.31,466.77 266.31,463.57 263.70,463.01 262.70,462.32 261.91,461.35 261.32,460.09 260.94,458.56 254.62,459.63 254.55,461.82 254.12,462.58 253.44,463.13 252.49,463.46 251.29,463.57 251.29,466.77 253.90,467.32 254.89,468.01 255.67,468.97 256.24,470.20">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="0"/>
        <request index="2" response="0100010" foes="0100010" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000001" foes="0000001" cont="0"/>
        <request index="5" response="0001111" foes="0001111" cont="0"/>
        <request index="6" response="0001011" foes="0001011" cont="0"/>
    </junction>
    <junction id="J02" type="traffic_light" x="274.99" y="568.53" incLanes="J12_J02_0 J01_J02_0 W2_J02_0 J03_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_12_0 :J02_3_0 :J02_4_0 :J02_13_0 :J02_6_0 :J02_7_0 :J02_14_0 :J02_9_0 :J02_10_0 :J02_15_0" shape="281.60,572.73 282.52,566.40 279.80,565.42 278.76,564.55 277.94,563.42 277.34,562.03 276.96,560.39 270.63,561.38 270.53,563.57 270.09,564.34 269.39,564.89 268.44,565.22 267.22,565.33 267.22,571.73 269.37,572.17 270.06,572.72 270.49,573.48 270.66,574.47 270.58,575.68 276.89,576.71 277.75,574.24 278.44,573.44 279.32,572.91 280.37,572.68">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100111100000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J03" type="allway_stop" x="241.90" y="770.84" incLanes="N0_J03_0 J13_J03_0 J13_J03_1 J02_J03_0 W3_J03_0 W3_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_2_0 :J03_3_0 :J03_4_0 :J03_4_1 :J03_6_0 :J03_7_0 :J03_8_0 :J03_9_0 :J03_10_0 :J03_11_0 :J03_11_1 :J03_13_0" shape="238.70,782.03 245.10,782.03 245.58,779.84 246.19,779.09 247.03,778.59 248.12,778.31 249.45,778.28 250.24,764.30 248.10,763.74 247.41,763.14 246.98,762.35 246.81,761.34 246.89,760.13 240.58,759.09 239.58,761.73 238.72,762.65 237.62,763.31 236.28,763.71 234.70,763.84 234.70,777.84 236.92,778.31 237.70,778.89 238.26,779.70 238.59,780.75">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11111001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="10000100000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="10001100000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="10001100000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111100000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111100" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000001000010" foes="00000001000010" cont="0"/>
        <request index="11" response="00001111000110" foes="00001111000110" cont="0"/>
        <request index="12" response="00001111000110" foes="00001111000110" cont="0"/>
        <request index="13" response="00001100111110" foes="00001100111110" cont="0"/>
    </junction>
    <junction id="J10" type="traffic_light" x="436.25" y="238.17" incLanes="S1_J10_0 J00_J10_0 J00_J10_1 J11_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_3_1 :J10_5_0 :J10_6_0 :J10_8_0" shape="443.33,238.08 443.25,231.08 441.03,230.67 440.25,230.12 439.69,229.35 439.36,228.35 439.25,227.13 433.25,227.13 432.70,229.66 432.01,230.62 431.04,231.37 429.79,231.92 428.27,232.26 429.29,239.19 431.48,239.31 432.24,239.75 432.78,240.45 433.10,241.40 433.20,242.61 439.20,242.68 439.68,240.15 440.26,239.26 441.06,238.62 442.09,238.23">
        <request index="0" response="00000000" foes="00011000" cont="0"/>
        <request index="1" response="00000000" foes="10111000" cont="0"/>
        <request index="2" response="01000000" foes="01000000" cont="0"/>
        <request index="3" response="11000011" foes="11000011" cont="0"/>
        <request index="4" response="11000011" foes="11000011" cont="0"/>
        <request index="5" response="11000010" foes="11000010" cont="0"/>
        <request index="6" response="00000000" foes="00111100" cont="0"/>
        <request index="7" response="00000010" foes="00111010" cont="1"/>
    </junction>
    <junction id="J11" type="traffic_light" x="433.65" y="466.80" incLanes="J12_J11_0 J10_J11_0 J01_J11_0" intLanes=":J11_0_0 :J11_7_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0" shape="431.76,471.64 437.59,470.19 437.55,467.95 438.00,467.09 438.75,466.41 439.80,465.89 441.16,465.56 440.64,462.40 438.45,462.32 437.69,461.89 437.15,461.20 436.83,460.26 436.74,459.05 430.74,458.98 430.25,461.55 429.67,462.45 428.86,463.09 427.82,463.47 426.56,463.60 426.56,466.80 428.91,467.34 429.86,468.01 430.65,468.95 431.28,470.16">
        <request index="0" response="0000000" foes="1110000" cont="0"/>
        <request index="1" response="0001100" foes="1101100" cont="1"/>
        <request index="2" response="0000000" foes="0100010" cont="0"/>
        <request index="3" response="0000000" foes="1100010" cont="0"/>
        <request index="4" response="0000001" foes="0000001" cont="0"/>
        <request index="5" response="0001111" foes="0001111" cont="0"/>
        <request index="6" response="0001011" foes="0001011" cont="0"/>
    </junction>
    <junction id="J12" type="traffic_light" x="465.95" y="596.43" incLanes="J22_J12_0 J11_J12_0 J02_J12_0 J13_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_12_0 :J12_3_0 :J12_4_0 :J12_13_0 :J12_6_0 :J12_7_0 :J12_14_0 :J12_9_0 :J12_10_0 :J12_15_0" shape="473.03,598.65 472.12,592.31 469.76,592.00 468.80,591.34 467.98,590.33 467.30,588.97 466.76,587.27 460.94,588.72 461.04,590.82 460.67,591.49 460.04,591.92 459.13,592.10 457.95,592.03 457.02,598.36 459.95,599.24 460.90,599.94 461.52,600.81 461.80,601.86 461.73,603.09 467.64,604.13 468.62,601.37 469.41,600.34 470.41,599.55 471.62,598.98">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J13" type="priority" x="433.39" y="781.67" incLanes="N1_J13_0 J23_J13_0 J23_J13_1 J12_J13_0 J03_J13_0 J03_J13_1" intLanes=":J13_0_0 :J13_1_0 :J13_14_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_6_0 :J13_7_0 :J13_8_0 :J13_15_0 :J13_10_0 :J13_11_0 :J13_11_1 :J13_13_0" shape="430.39,792.51 436.39,792.51 437.20,790.07 438.21,789.11 439.63,788.34 441.45,787.73 443.68,787.31 441.75,773.44 439.62,773.31 438.95,772.87 438.53,772.18 438.38,771.24 438.48,770.05 432.57,769.01 431.54,772.07 430.74,773.11 429.74,773.83 428.56,774.23 427.19,774.31 426.40,788.29 428.62,788.86 429.39,789.46 429.95,790.26 430.28,791.28">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11111001110000" cont="0"/>
        <request index="2"  response="00000100000000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000100000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111100000110" foes="01111100000110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11100001111100" cont="0"/>
        <request index="9"  response="00000000000010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000010" foes="00000001000010" cont="0"/>
        <request index="11" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="12" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="13" response="00001100111110" foes="00001100111110" cont="0"/>
    </junction>
    <junction id="J20" type="traffic_light" x="568.72" y="236.57" incLanes="S2_J20_0 J10_J20_0 J10_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_2_0 :J20_2_1 :J20_4_0" shape="576.22,236.57 576.22,229.57 574.00,229.13 573.22,228.57 572.66,227.79 572.33,226.79 572.22,225.57 568.72,225.57 568.27,227.80 567.70,228.58 566.90,229.15 565.88,229.49 564.64,229.62 564.72,236.62 566.94,237.04 567.71,237.58 568.25,238.35 568.57,239.35 568.67,240.57 572.17,240.62 572.64,238.37 573.21,237.58 573.99,237.02 575.00,236.68">
        <request index="0" response="01100" foes="01100" cont="0"/>
        <request index="1" response="11100" foes="11100" cont="0"/>
        <request index="2" response="00000" foes="00011" cont="0"/>
        <request index="3" response="00000" foes="00011" cont="0"/>
        <request index="4" response="00000" foes="00010" cont="0"/>
    </junction>
    <junction id="J21" type="priority" x="565.93" y="444.90" incLanes="J20_J21_0 J11_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_2_0 :J21_3_0" shape="573.47,444.90 573.47,441.70 571.26,441.26 570.49,440.70 569.94,439.92 569.62,438.92 569.53,437.70 566.03,437.65 565.50,439.95 564.86,440.84 563.97,441.54 562.84,442.06 561.46,442.40 561.98,445.55 564.12,445.63 564.81,446.05 565.25,446.73 565.45,447.67 565.40,448.86 568.87,449.33 569.64,446.87 570.32,446.01 571.18,445.39 572.23,445.02">
        <request index="0" response="0100" foes="0100" cont="0"/>
        <request index="1" response="1100" foes="1100" cont="0"/>
        <request index="2" response="0000" foes="0011" cont="0"/>
        <request index="3" response="0000" foes="0010" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="547.10" y="584.78" incLanes="E2_J22_0 J21_J22_0 J12_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_7_0" shape="547.69,592.24 551.17,591.97 551.47,589.75 551.99,588.98 552.76,588.42 553.79,588.09 555.06,587.98 555.06,581.58 552.90,581.14 552.20,580.59 551.74,579.82 551.54,578.83 551.60,577.62 548.13,577.15 547.24,579.64 546.42,580.58 545.36,581.32 544.04,581.87 542.48,582.21 543.39,588.55 545.63,588.70 546.44,589.19 547.06,589.94 547.47,590.95">
        <request index="0" response="0000000" foes="1001000" cont="0"/>
        <request index="1" response="0000000" foes="1011000" cont="0"/>
        <request index="2" response="0100000" foes="0100000" cont="0"/>
        <request index="3" response="1100011" foes="1100011" cont="0"/>
        <request index="4" response="1100010" foes="1100010" cont="0"/>
        <request index="5" response="0000000" foes="0011100" cont="0"/>
        <request index="6" response="0000011" foes="0011011" cont="1"/>
    </junction>
    <junction id="J23" type="priority_stop" x="561.15" y="763.91" incLanes="E3_J23_0 E3_J23_1 J22_J23_0 J13_J23_0 J13_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_3_0 :J23_4_0 :J23_5_0 :J23_6_0 :J23_6_1 :J23_9_0" shape="561.15,774.98 564.65,774.98 565.09,772.72 565.65,771.93 566.43,771.36 567.43,771.02 568.65,770.91 568.65,756.91 566.09,756.44 565.16,755.85 564.47,755.02 564.01,753.96 563.78,752.66 560.29,752.93 559.87,755.23 559.19,756.11 558.19,756.81 556.88,757.32 555.26,757.66 557.19,771.53 559.39,771.67 560.16,772.11 560.71,772.82 561.04,773.77">
        <request index="0" response="000000000" foes="100010000" cont="0"/>
        <request index="1" response="000000000" foes="100110000" cont="0"/>
        <request index="2" response="000000000" foes="100110000" cont="0"/>
        <request index="3" response="011000000" foes="011000000" cont="0"/>
        <request index="4" response="111000111" foes="111000111" cont="0"/>
        <request index="5" response="111000110" foes="111000110" cont="0"/>
        <request index="6" response="000000000" foes="000111000" cont="0"/>
        <request index="7" response="000000000" foes="000111000" cont="0"/>
        <request index="8" response="000000111" foes="000110111" cont="1"/>
    </junction>
    <junction id="N0" type="dead_end" x="241.90" y="890.84" incLanes="J03_N0_0" intLanes="" shape="241.90,890.84 245.10,890.84 241.90,890.84"/>
    <junction id="N1" type="dead_end" x="433.39" y="901.67" incLanes="J13_N1_0" intLanes="" shape="433.39,901.67 436.39,901.67 433.39,901.67"/>
    <junction id="N2" type="dead_end" x="561.15" y="883.91" incLanes="J23_N2_0" intLanes="" shape="564.65,883.91 561.15,883.91"/>
    <junction id="S0" type="dead_end" x="225.84" y="148.97" incLanes="J00_S0_0" intLanes="" shape="225.84,148.97 222.64,148.97 225.84,148.97"/>
    <junction id="S1" type="dead_end" x="436.25" y="118.17" incLanes="J10_S1_0" intLanes="" shape="436.25,118.17 433.25,118.17 436.25,118.17"/>
    <junction id="S2" type="dead_end" x="568.72" y="116.57" incLanes="" intLanes="" shape="568.72,116.57 572.22,116.57"/>
    <junction id="W0" type="dead_end" x="105.84" y="268.97" incLanes="" intLanes="" shape="105.84,268.97 105.84,261.97"/>
    <junction id="W1" type="dead_end" x="139.07" y="466.77" incLanes="" intLanes="" shape="139.07,466.77 139.07,463.57"/>
    <junction id="W2" type="dead_end" x="154.99" y="568.53" incLanes="J02_W2_0" intLanes="" shape="154.99,568.53 154.99,571.73 154.99,568.53"/>
    <junction id="W3" type="dead_end" x="121.90" y="770.84" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="121.90,770.84 121.90,777.84 121.90,770.84"/>

    <junction id=":J02_12_0" type="internal" x="278.05" y="570.01" incLanes=":J02_2_0 W2_J02_0" intLanes=":J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_13_0" type="internal" x="275.24" y="565.19" incLanes=":J02_5_0 J03_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0"/>
    <junction id=":J02_14_0" type="internal" x="271.52" y="567.64" incLanes=":J02_8_0 J12_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_5_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_15_0" type="internal" x="273.31" y="572.13" incLanes=":J02_11_0 J01_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0"/>
    <junction id=":J10_8_0" type="internal" x="435.26" y="239.91" incLanes=":J10_7_0 S1_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_3_0 :J10_3_1 :J10_5_0"/>
    <junction id=":J11_7_0" type="internal" x="433.16" y="468.65" incLanes=":J11_1_0 J10_J11_0" intLanes=":J11_2_0 :J11_3_0 :J11_5_0 :J11_6_0"/>
    <junction id=":J12_12_0" type="internal" x="468.90" y="596.82" incLanes=":J12_2_0 J02_J12_0" intLanes=":J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_13_0" type="internal" x="465.71" y="592.45" incLanes=":J12_5_0 J13_J12_0" intLanes=":J12_1_0 :J12_2_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0"/>
    <junction id=":J12_14_0" type="internal" x="461.89" y="594.77" incLanes=":J12_8_0 J22_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_5_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_15_0" type="internal" x="464.14" y="600.28" incLanes=":J12_11_0 J11_J12_0" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_7_0 :J12_8_0"/>
    <junction id=":J13_14_0" type="internal" x="432.72" y="786.65" incLanes=":J13_2_0 J12_J13_0" intLanes=":J13_4_0 :J13_4_1 :J13_6_0 :J13_7_0 :J13_8_0 :J13_11_0 :J13_11_1 :J13_13_0"/>
    <junction id=":J13_15_0" type="internal" x="435.69" y="774.86" incLanes=":J13_9_0 N1_J13_0" intLanes=":J13_0_0 :J13_1_0 :J13_4_0 :J13_4_1 :J13_6_0 :J13_11_0 :J13_11_1 :J13_13_0"/>
    <junction id=":J22_7_0" type="internal" x="545.47" y="584.06" incLanes=":J22_6_0 E2_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_3_0 :J22_4_0"/>
    <junction id=":J23_9_0" type="internal" x="559.01" y="763.26" incLanes=":J23_8_0 E3_J23_0 E3_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_4_0 :J23_5_0"/>

    <connection from="E2_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="O"/>
    <connection from="E2_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="O"/>
    <connection from="E3_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_0_0" dir="r" state="M"/>
    <connection from="E3_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_1_0" dir="s" state="M"/>
    <connection from="E3_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_1_1" dir="s" state="M"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_2_0" dir="r" state="w"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_3_0" dir="s" state="w"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_2_0" tl="J10" linkIndex="2" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_3_0" tl="J10" linkIndex="3" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_3_1" tl="J10" linkIndex="4" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="0" via=":J10_5_0" tl="J10" linkIndex="5" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_0_0" dir="s" state="w"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="1" via=":J00_1_0" dir="l" state="w"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_5_0" tl="J02" linkIndex="5" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_4_0" tl="J11" linkIndex="4" dir="r" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_5_0" tl="J11" linkIndex="5" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_6_0" tl="J11" linkIndex="6" dir="l" state="o"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_0_0" dir="s" state="w"/>
    <connection from="J02_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_1_0" dir="l" state="w"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_7_0" dir="r" state="w"/>
    <connection from="J02_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_8_0" dir="s" state="w"/>
    <connection from="J02_J03" to="J03_W3" fromLane="0" toLane="1" via=":J03_9_0" dir="l" state="w"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_6_0" tl="J12" linkIndex="6" dir="r" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_7_0" tl="J12" linkIndex="7" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_8_0" tl="J12" linkIndex="8" dir="l" state="o"/>
    <connection from="J03_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_9_0" tl="J02" linkIndex="9" dir="r" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_10_0" tl="J02" linkIndex="10" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_10_0" dir="r" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_11_0" dir="s" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_11_1" dir="s" state="m"/>
    <connection from="J03_J13" to="J13_N1" fromLane="1" toLane="0" via=":J13_13_0" dir="l" state="m"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_2_0" tl="J11" linkIndex="2" dir="r" state="O"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_3_0" tl="J11" linkIndex="3" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_E0" fromLane="0" toLane="0" via=":J20_2_0" tl="J20" linkIndex="2" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_E0" fromLane="1" toLane="1" via=":J20_2_1" tl="J20" linkIndex="3" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="0" via=":J20_4_0" tl="J20" linkIndex="4" dir="l" state="O"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_6_0" tl="J10" linkIndex="6" dir="s" state="O"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="1" via=":J10_7_0" tl="J10" linkIndex="7" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_3_0" tl="J12" linkIndex="3" dir="r" state="O"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_4_0" tl="J12" linkIndex="4" dir="s" state="O"/>
    <connection from="J11_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_5_0" tl="J12" linkIndex="5" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_E1" fromLane="0" toLane="0" via=":J21_2_0" dir="s" state="M"/>
    <connection from="J11_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_3_0" dir="l" state="M"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="O"/>
    <connection from="J12_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="O"/>
    <connection from="J12_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_0_0" tl="J11" linkIndex="0" dir="s" state="O"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_1_0" tl="J11" linkIndex="1" dir="l" state="o"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_7_0" dir="r" state="M"/>
    <connection from="J12_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_8_0" dir="s" state="M"/>
    <connection from="J12_J13" to="J13_J03" fromLane="0" toLane="1" via=":J13_9_0" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_E2" fromLane="0" toLane="0" via=":J22_5_0" tl="J22" linkIndex="5" dir="s" state="O"/>
    <connection from="J12_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_6_0" tl="J22" linkIndex="6" dir="l" state="o"/>
    <connection from="J13_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_3_0" dir="r" state="w"/>
    <connection from="J13_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_4_0" dir="s" state="w"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_4_1" dir="s" state="w"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="0" via=":J03_6_0" dir="l" state="w"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_9_0" tl="J12" linkIndex="9" dir="r" state="O"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_10_0" tl="J12" linkIndex="10" dir="s" state="O"/>
    <connection from="J13_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_11_0" tl="J12" linkIndex="11" dir="l" state="o"/>
    <connection from="J13_J23" to="J23_E3" fromLane="0" toLane="0" via=":J23_6_0" dir="s" state="M"/>
    <connection from="J13_J23" to="J23_E3" fromLane="1" toLane="1" via=":J23_6_1" dir="s" state="M"/>
    <connection from="J13_J23" to="J23_N2" fromLane="1" toLane="0" via=":J23_8_0" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_E1" fromLane="0" toLane="0" via=":J21_0_0" dir="r" state="m"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_1_0" dir="s" state="m"/>
    <connection from="J21_J22" to="J22_E2" fromLane="0" toLane="0" via=":J22_2_0" tl="J22" linkIndex="2" dir="r" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_3_0" tl="J22" linkIndex="3" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_4_0" tl="J22" linkIndex="4" dir="l" state="o"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_2_0" tl="J12" linkIndex="2" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_E3" fromLane="0" toLane="0" via=":J23_3_0" dir="r" state="s"/>
    <connection from="J22_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_4_0" dir="s" state="s"/>
    <connection from="J22_J23" to="J23_J13" fromLane="0" toLane="1" via=":J23_5_0" dir="l" state="s"/>
    <connection from="J23_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_3_0" dir="r" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_4_0" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_4_1" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="0" via=":J13_6_0" dir="l" state="m"/>
    <connection from="N0_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_0_0" dir="r" state="w"/>
    <connection from="N0_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_1_0" dir="s" state="w"/>
    <connection from="N0_J03" to="J03_J13" fromLane="0" toLane="1" via=":J03_2_0" dir="l" state="w"/>
    <connection from="N1_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_0_0" dir="r" state="M"/>
    <connection from="N1_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_1_0" dir="s" state="M"/>
    <connection from="N1_J13" to="J13_J23" fromLane="0" toLane="1" via=":J13_2_0" dir="l" state="m"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_2_0" dir="r" state="w"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_3_0" dir="s" state="w"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="O"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="O"/>
    <connection from="S2_J20" to="J20_E0" fromLane="0" toLane="0" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_4_0" dir="r" state="w"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_5_0" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_5_1" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="0" via=":J00_7_0" dir="l" state="w"/>
    <connection from="W1_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_4_0" dir="r" state="w"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_5_0" dir="s" state="w"/>
    <connection from="W1_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_6_0" dir="l" state="w"/>
    <connection from="W2_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_6_0" tl="J02" linkIndex="6" dir="r" state="O"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_7_0" tl="J02" linkIndex="7" dir="s" state="O"/>
    <connection from="W2_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_8_0" tl="J02" linkIndex="8" dir="l" state="o"/>
    <connection from="W3_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_10_0" dir="r" state="w"/>
    <connection from="W3_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_11_0" dir="s" state="w"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_11_1" dir="s" state="w"/>
    <connection from="W3_J03" to="J03_N0" fromLane="1" toLane="0" via=":J03_13_0" dir="l" state="w"/>

    <connection from=":J00_0" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_1" to="J00_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_2" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_3" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_4" to="J00_S0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_5" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_7" to="J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_2" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_3" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_4" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_5" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_6" to="J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J01" fromLane="0" toLane="0" via=":J02_12_0" dir="l" state="m"/>
    <connection from=":J02_12" to="J02_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_4" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_W2" fromLane="0" toLane="0" via=":J02_13_0" dir="l" state="m"/>
    <connection from=":J02_13" to="J02_W2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_6" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_7" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_J03" fromLane="0" toLane="0" via=":J02_14_0" dir="l" state="m"/>
    <connection from=":J02_14" to="J02_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_9" to="J02_W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_10" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="0" toLane="0" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_6" to="J03_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_7" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_8" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_9" to="J03_W3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_10" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_11" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_13" to="J03_N0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_3" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_3" to="J10_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_6" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_7" to="J10_J20" fromLane="0" toLane="1" via=":J10_8_0" dir="l" state="m"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_1" to="J11_J21" fromLane="0" toLane="0" via=":J11_7_0" dir="l" state="m"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_2" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_3" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_4" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_5" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="0" toLane="0" via=":J12_12_0" dir="l" state="m"/>
    <connection from=":J12_12" to="J12_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J02" fromLane="0" toLane="0" via=":J12_13_0" dir="l" state="m"/>
    <connection from=":J12_13" to="J12_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_6" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="0" via=":J12_14_0" dir="l" state="m"/>
    <connection from=":J12_14" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_9" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_10" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="0" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="1" via=":J13_14_0" dir="l" state="m"/>
    <connection from=":J13_14" to="J13_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_6" to="J13_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_7" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_8" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_9" to="J13_J03" fromLane="0" toLane="1" via=":J13_15_0" dir="l" state="m"/>
    <connection from=":J13_15" to="J13_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_10" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_11" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_3" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_4" to="J22_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_5" to="J22_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_6" to="J22_J23" fromLane="0" toLane="0" via=":J22_7_0" dir="l" state="m"/>
    <connection from=":J22_7" to="J22_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_1" to="J23_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_3" to="J23_E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_4" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_6" to="J23_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_6" to="J23_E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_8" to="J23_N2" fromLane="0" toLane="0" via=":J23_9_0" dir="l" state="m"/>
    <connection from=":J23_9" to="J23_N2" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
