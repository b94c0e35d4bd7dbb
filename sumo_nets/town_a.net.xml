<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=48a8727d8b95189eee8c2c0c0a644d738abb52f18f9170bb89234c136f23fcd9 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-19.40,-40.47,733.11,561.99" origBoundary="-19.40,-40.47,733.11,561.99" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.84" length="9.67" shape="111.94,88.78 109.28,89.23 107.36,90.37 106.18,92.20 105.75,94.73"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="11.11" length="14.85" shape="111.94,88.78 97.04,89.03"/>
        <lane id=":J00_1_1" index="1" speed="11.11" length="14.85" shape="111.83,85.58 97.04,85.83"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="8.62" length="3.88" shape="111.83,85.58 108.00,84.98"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" speed="8.62" length="13.16" shape="108.00,84.98 107.87,84.95 105.04,82.77 103.34,79.02 102.77,73.72"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="6.44" length="9.03" shape="105.97,73.72 106.32,76.18 107.38,77.91 109.15,78.92 111.62,79.19"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="11.11" length="21.01" shape="105.97,73.72 105.75,94.73"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="8.72" length="5.73" shape="105.97,73.72 105.41,79.02 105.25,79.38"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" speed="8.72" length="11.32" shape="105.25,79.38 103.74,82.80 100.95,85.07 97.04,85.83"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="6.57" length="9.23" shape="97.04,79.43 99.55,79.07 101.34,78.00 102.41,76.22 102.77,73.72"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="11.11" length="14.64" shape="97.04,79.43 111.62,79.19"/>
        <lane id=":J00_8_1" index="1" speed="11.11" length="14.64" shape="97.04,82.63 111.73,82.39"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="8.64" length="3.48" shape="97.04,82.63 100.46,83.29"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" speed="8.64" length="13.48" shape="100.46,83.29 100.94,83.39 103.70,85.65 105.30,89.44 105.75,94.73"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="6.46" length="9.03" shape="102.55,94.66 102.25,92.20 101.23,90.44 99.49,89.38 97.04,89.03"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" speed="11.11" length="20.94" shape="102.55,94.66 102.77,73.72"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="8.93" length="5.43" shape="102.55,94.66 103.22,89.40 103.28,89.28"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" speed="8.93" length="11.75" shape="103.28,89.28 104.97,85.60 107.81,83.26 111.73,82.39"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="7.04" length="9.87" shape="99.83,274.88 99.18,272.18 97.90,270.26 96.00,269.10 93.47,268.72"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="15.02" shape="99.83,274.88 99.48,271.14 99.25,267.39 99.14,263.64 99.15,259.88"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="7.79" length="14.69" shape="99.83,274.88 99.97,270.78 101.43,267.88 104.19,266.17 108.26,265.66"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.25" length="9.05" shape="108.20,268.86 105.69,269.18 103.99,270.23 103.10,272.01 103.01,274.54"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.89" length="14.73" shape="108.20,268.86 93.47,268.72"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.09" length="4.19" shape="108.20,268.86 104.17,268.24 104.07,268.18"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="8.09" length="10.35" shape="104.07,268.18 101.32,266.53 99.65,263.75 99.15,259.88"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.61" length="9.38" shape="102.35,259.95 102.67,262.41 103.77,264.18 105.63,265.26 108.26,265.66"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="11.11" length="14.61" shape="102.35,259.95 102.33,263.64 102.44,267.25 102.66,270.86 103.01,274.54"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="8.06" length="14.17" shape="102.35,259.95 101.73,263.79 100.04,266.53 97.28,268.17 93.47,268.72"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.57" length="9.09" shape="93.47,265.52 95.91,265.17 97.67,264.11 98.75,262.35 99.15,259.88"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.89" length="14.79" shape="93.47,265.52 108.26,265.66"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="8.45" length="4.09" shape="93.47,265.52 97.28,266.08 97.48,266.20"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="8.45" length="10.55" shape="97.48,266.20 100.14,267.77 102.05,270.59 103.01,274.54"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.96" length="10.48" shape="113.05,406.20 112.68,403.14 111.56,400.94 109.70,399.63 107.09,399.19"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="11.11" length="15.99" shape="113.05,406.20 113.00,402.30 112.85,398.21 112.60,394.13 112.25,390.24"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="7.51" length="4.43" shape="113.05,406.20 113.67,401.82"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" speed="7.51" length="11.36" shape="113.67,401.82 113.69,401.67 115.61,398.97 118.80,398.12 123.28,399.11"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="5.87" length="9.11" shape="122.16,402.11 119.57,401.54 117.73,402.03 116.62,403.58 116.25,406.20"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="8.33" length="15.42" shape="122.16,402.11 118.53,400.91 114.74,399.99 110.89,399.40 107.09,399.19"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" speed="9.72" length="4.38" shape="122.16,402.11 118.78,400.14 118.44,399.82"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="9.72" length="11.62" shape="118.44,399.82 115.69,397.14 113.36,393.65 112.25,390.24"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="9.37" length="12.78" shape="115.43,389.90 116.19,392.93 117.75,395.47 120.11,397.53 123.28,399.11"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="11.11" length="16.33" shape="115.43,389.90 115.78,393.84 116.04,398.04 116.20,402.25 116.25,406.20"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="7.82" length="4.30" shape="115.43,389.90 115.28,393.96 115.18,394.17"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" speed="7.82" length="10.32" shape="115.18,394.17 113.85,396.87 111.11,398.61 107.09,399.19"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="6.29" length="9.04" shape="107.09,395.99 109.58,395.63 111.27,394.55 112.16,392.76 112.25,390.24"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="8.33" length="16.56" shape="107.09,395.99 111.07,396.23 115.30,396.89 119.48,397.88 123.28,399.11"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="8.37" length="4.50" shape="107.09,395.99 111.10,396.63 111.46,396.87"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="8.37" length="11.13" shape="111.46,396.87 113.96,398.54 115.68,401.74 116.25,406.20"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="7.24" length="10.56" shape="246.29,91.18 245.53,88.21 244.15,86.12 242.15,84.90 239.53,84.56"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="11.11" length="22.01" shape="246.29,91.18 245.78,86.37 245.28,80.22 244.91,74.07 244.76,69.23"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="8.30" length="18.54" shape="246.29,91.18 246.20,85.36 247.72,81.43 250.86,79.38 255.61,79.23"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="6.00" length="9.08" shape="254.71,85.57 252.11,85.57 250.37,86.44 249.49,88.17 249.46,90.76"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="11.11" length="15.53" shape="254.71,85.57 250.23,84.92 247.15,84.57 244.05,84.46 239.53,84.56"/>
        <lane id=":J10_4_1" index="1" speed="11.11" length="15.53" shape="255.16,82.40 250.52,81.73 247.32,81.37 244.11,81.26 239.43,81.36"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="9.59" length="4.61" shape="255.16,82.40 250.74,81.06"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="9.59" length="13.97" shape="250.74,81.06 250.61,81.02 247.36,78.37 245.41,74.44 244.76,69.23"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="7.70" length="11.66" shape="247.96,69.23 248.47,71.79 249.99,73.78 252.52,75.20 256.06,76.06"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="11.11" length="21.59" shape="247.96,69.23 248.10,74.01 248.47,80.01 248.95,86.01 249.46,90.76"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="8.73" length="16.67" shape="247.96,69.23 247.43,74.43 245.83,78.19 243.16,80.50 239.43,81.36"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="6.58" length="9.03" shape="239.22,74.96 241.64,74.54 243.37,73.44 244.41,71.67 244.76,69.23"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="11.11" length="16.64" shape="239.22,74.96 244.23,74.85 247.67,74.96 251.09,75.35 256.06,76.06"/>
        <lane id=":J10_11_1" index="1" speed="11.11" length="16.64" shape="239.32,78.16 244.17,78.05 247.50,78.16 250.80,78.54 255.61,79.23"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="9.26" length="3.61" shape="239.32,78.16 242.87,78.80"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="9.26" length="14.27" shape="242.87,78.80 243.12,78.84 246.07,81.17 248.19,85.15 249.46,90.76"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="8.60" length="11.62" shape="279.16,270.63 276.37,271.51 274.17,273.10 272.54,275.39 271.50,278.38"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.89" length="15.50" shape="279.16,270.63 275.38,271.18 271.47,271.54 267.55,271.74 263.72,271.75"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="8.01" length="14.66" shape="279.16,270.63 275.21,270.72 272.21,269.45 270.16,266.83 269.07,262.86"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="6.52" length="9.35" shape="272.24,262.43 272.94,265.00 274.23,266.70 276.13,267.52 278.62,267.48"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="11.11" length="16.03" shape="272.24,262.43 272.56,266.33 272.53,270.44 272.17,274.53 271.50,278.38"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="7.79" length="14.95" shape="272.24,262.43 272.18,266.58 270.74,269.51 267.92,271.24 263.72,271.75"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="6.25" length="9.20" shape="263.78,268.55 266.38,268.24 268.13,267.19 269.03,265.39 269.07,262.86"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="13.89" length="14.90" shape="263.78,268.55 267.52,268.54 271.23,268.37 274.92,268.02 278.62,267.48"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="7.69" length="15.02" shape="263.78,268.55 267.97,269.24 270.65,271.10 271.83,274.15 271.50,278.38"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="6.11" length="9.06" shape="268.38,277.68 268.58,275.13 267.87,273.29 266.25,272.16 263.72,271.75"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="11.11" length="14.91" shape="268.38,277.68 269.04,274.00 269.38,270.30 269.39,266.58 269.07,262.86"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="9.84" length="15.41" shape="268.38,277.68 269.76,273.75 271.92,270.74 274.88,268.65 278.62,267.48"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="8.17" length="10.78" shape="231.68,448.78 231.30,446.15 230.14,443.94 228.22,442.16 225.53,440.80"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="11.11" length="15.69" shape="231.68,448.78 231.83,444.92 232.23,440.96 232.84,437.02 233.60,433.23"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="8.71" length="3.99" shape="231.68,448.78 232.30,445.11 232.45,444.88"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="8.71" length="11.24" shape="232.45,444.88 234.16,442.30 237.26,440.33 241.59,439.22"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="7.36" length="10.58" shape="242.03,442.39 238.90,443.16 236.67,444.48 235.33,446.35 234.88,448.78"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="8.33" length="16.71" shape="242.03,442.39 238.02,442.68 233.68,442.51 229.39,441.88 225.53,440.80"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="7.51" length="5.17" shape="242.03,442.39 237.45,442.38 236.93,442.11"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="7.51" length="10.62" shape="236.93,442.11 234.52,440.85 233.23,437.80 233.60,433.23"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="5.87" length="9.11" shape="236.72,433.93 236.51,436.57 237.25,438.33 238.94,439.22 241.59,439.22"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="11.11" length="14.99" shape="236.72,433.93 235.97,437.61 235.39,441.31 235.01,445.03 234.88,448.78"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="7.95" length="4.40" shape="236.72,433.93 235.21,438.07"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" speed="7.95" length="11.07" shape="235.21,438.07 235.17,438.19 232.78,440.75 229.57,441.62 225.53,440.80"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="6.45" length="9.79" shape="226.65,437.80 229.14,438.28 231.12,437.68 232.61,436.00 233.60,433.23"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="8.33" length="15.15" shape="226.65,437.80 230.27,438.86 234.02,439.43 237.83,439.54 241.59,439.22"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="9.45" length="3.58" shape="226.65,437.80 229.84,439.43"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" speed="9.45" length="11.10" shape="229.84,439.43 230.25,439.64 232.82,442.08 234.37,445.13 234.88,448.78"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="8.28" length="11.97" shape="453.09,111.17 449.60,112.07 447.00,113.54 445.29,115.57 444.48,118.18"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="11.11" length="17.26" shape="453.09,111.17 447.89,111.94 444.29,112.21 440.68,112.00 435.47,111.30"/>
        <lane id=":J20_1_1" index="1" speed="11.11" length="17.26" shape="452.60,108.01 447.68,108.74 444.26,109.00 440.85,108.79 435.92,108.14"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="8.43" length="4.11" shape="452.60,108.01 448.49,107.90"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.43" length="13.65" shape="448.49,107.90 448.23,107.89 445.11,105.97 443.23,102.25 442.61,96.72"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.20" length="9.05" shape="445.81,96.72 446.17,99.23 447.26,100.90 449.07,101.72 451.61,101.69"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="13.89" length="21.50" shape="445.81,96.72 445.69,101.49 445.38,107.47 444.95,113.44 444.48,118.18"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.46" length="6.02" shape="445.81,96.72 445.19,102.24 444.99,102.66"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.46" length="11.71" shape="444.99,102.66 443.34,105.99 440.25,107.95 435.92,108.14"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.24" length="9.09" shape="436.82,101.80 439.36,101.79 441.16,100.94 442.25,99.25 442.61,96.72"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="11.11" length="15.36" shape="436.82,101.80 441.19,102.38 444.22,102.56 447.25,102.33 451.61,101.69"/>
        <lane id=":J20_8_1" index="1" speed="11.11" length="15.36" shape="436.37,104.97 441.02,105.59 444.24,105.78 447.46,105.54 452.10,104.85"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="8.89" length="3.95" shape="436.37,104.97 440.13,106.19"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="8.89" length="13.62" shape="440.13,106.19 440.49,106.31 443.21,108.96 444.54,112.91 444.48,118.18"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="6.81" length="9.88" shape="441.30,117.77 441.20,115.29 440.20,113.39 438.29,112.06 435.47,111.30"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" speed="13.89" length="21.09" shape="441.30,117.77 441.78,113.09 442.20,107.26 442.50,101.42 442.61,96.72"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="10.10" length="5.14" shape="441.30,117.77 442.50,112.77"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="10.10" length="13.06" shape="442.50,112.77 442.53,112.66 444.74,108.81 447.93,106.20 452.10,104.85"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="7.90" length="11.65" shape="434.58,244.82 431.67,245.36 429.42,246.77 427.83,249.04 426.89,252.18"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="16.06" shape="434.58,244.82 430.67,245.04 426.57,245.42 422.49,245.93 418.62,246.53"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="7.74" length="14.86" shape="434.58,244.82 430.43,244.37 427.64,242.68 426.22,239.76 426.15,235.59"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="6.18" length="9.05" shape="429.33,235.99 429.37,238.53 430.24,240.32 431.93,241.35 434.46,241.62"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="13.89" length="16.36" shape="429.33,235.99 426.89,252.18"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="9.63" length="16.22" shape="429.33,235.99 428.23,239.98 426.08,243.07 422.88,245.25 418.62,246.53"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.39" length="12.12" shape="418.07,243.38 421.29,242.42 423.71,240.80 425.33,238.52 426.15,235.59"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="13.89" length="16.49" shape="418.07,243.38 422.01,242.77 426.24,242.25 430.49,241.85 434.46,241.62"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="7.53" length="15.69" shape="418.07,243.38 422.61,243.24 425.60,244.66 427.02,247.64 426.89,252.18"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="5.90" length="9.11" shape="423.74,251.64 423.81,249.00 422.98,247.27 421.25,246.45 418.62,246.53"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="13.89" length="16.23" shape="423.74,251.64 426.15,235.59"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="9.19" length="16.08" shape="423.74,251.64 425.03,247.38 427.25,244.29 430.39,242.37 434.46,241.62"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.23" length="9.05" shape="395.12,426.97 394.76,424.47 393.67,422.80 391.87,421.95 389.34,421.94"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="13.89" length="15.78" shape="395.12,426.97 395.21,423.10 395.48,419.10 395.90,415.10 396.47,411.27"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" speed="8.31" length="15.15" shape="395.12,426.97 395.71,422.92 397.48,419.99 400.43,418.20 404.56,417.54"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="6.88" length="10.06" shape="404.62,420.74 401.87,421.18 399.90,422.36 398.71,424.30 398.32,426.97"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="8.33" length="15.34" shape="404.62,420.74 400.82,420.87 396.96,421.12 393.11,421.48 389.34,421.94"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="7.70" length="4.22" shape="404.62,420.74 400.44,420.22"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="7.70" length="10.75" shape="400.44,420.22 397.68,418.47 396.36,415.49 396.47,411.27"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="6.14" length="9.06" shape="399.62,411.81 399.56,414.36 400.36,416.17 402.02,417.23 404.56,417.54"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="13.89" length="15.24" shape="399.62,411.81 399.06,415.56 398.66,419.37 398.41,423.19 398.32,426.97"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="9.48" length="15.57" shape="399.62,411.81 398.41,415.79 396.29,418.80 393.27,420.85 389.34,421.94"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" speed="8.22" length="11.49" shape="388.90,418.77 391.79,417.97 394.01,416.45 395.57,414.22 396.47,411.27"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" speed="8.33" length="15.72" shape="388.90,418.77 392.73,418.30 396.71,417.94 400.70,417.68 404.56,417.54"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="7.77" length="4.33" shape="388.90,418.77 393.02,418.79 393.21,418.88"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="7.77" length="10.41" shape="393.21,418.88 395.96,420.17 397.73,422.90 398.32,426.97"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="6.31" length="9.04" shape="591.93,95.32 591.43,92.86 590.25,91.23 588.41,90.43 585.90,90.46"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" speed="8.33" length="21.22" shape="591.93,95.32 591.29,74.11"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" speed="8.60" length="17.30" shape="591.93,95.32 592.19,89.89 593.70,86.01 596.46,83.69 600.48,82.91"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="6.41" length="9.14" shape="600.48,89.31 598.01,89.67 596.29,90.76 595.33,92.58 595.13,95.13"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="11.11" length="14.90" shape="600.48,89.31 596.13,89.33 593.16,89.46 590.20,89.80 585.90,90.46"/>
        <lane id=":J30_4_1" index="1" speed="11.11" length="14.90" shape="600.48,86.11 595.98,86.13 592.91,86.27 589.85,86.62 585.41,87.30"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" speed="8.74" length="17.15" shape="600.48,86.11 596.46,85.36 593.59,83.11 591.86,79.36 591.29,74.11"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="6.61" length="9.35" shape="594.49,74.11 594.86,76.56 595.99,78.31 597.86,79.36 600.48,79.71"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="8.33" length="21.03" shape="594.49,74.11 595.13,95.13"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" speed="9.41" length="17.65" shape="594.49,74.11 593.92,79.35 592.22,83.29 589.38,85.94 585.41,87.30"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" speed="7.45" length="10.72" shape="584.42,80.97 587.43,80.14 589.57,78.72 590.86,76.71 591.29,74.11"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" speed="11.11" length="15.89" shape="584.42,80.97 589.15,80.25 592.41,79.88 595.69,79.73 600.48,79.71"/>
        <lane id=":J30_11_1" index="1" speed="11.11" length="15.89" shape="584.91,84.13 589.50,83.44 592.66,83.07 595.84,82.93 600.48,82.91"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" speed="8.52" length="17.40" shape="584.91,84.13 589.10,84.27 592.20,86.15 594.21,89.77 595.13,95.13"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="6.68" length="9.39" shape="600.87,244.62 600.36,242.08 599.17,240.30 597.32,239.27 594.80,238.99"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="8.33" length="14.69" shape="600.87,244.62 599.98,229.96"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" speed="7.89" length="14.43" shape="600.87,244.62 601.20,240.64 602.73,237.80 605.47,236.10 609.42,235.53"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="6.38" length="9.04" shape="609.42,238.73 606.94,239.09 605.23,240.15 604.27,241.93 604.07,244.42"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="13.89" length="14.62" shape="609.42,238.73 594.80,238.99"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" speed="8.26" length="3.97" shape="609.42,238.73 605.48,238.18"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" speed="8.26" length="10.53" shape="605.48,238.18 602.60,236.54 600.77,233.80 599.98,229.96"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" speed="6.82" length="9.56" shape="603.17,229.77 603.69,232.29 604.91,234.09 606.81,235.17 609.42,235.53"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="8.33" length="14.68" shape="603.17,229.77 604.07,244.42"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" speed="7.96" length="14.28" shape="603.17,229.77 602.85,233.68 601.35,236.53 598.66,238.30 594.80,238.99"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" speed="6.46" length="9.03" shape="594.68,235.80 597.12,235.35 598.82,234.23 599.77,232.44 599.98,229.96"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" speed="13.89" length="14.74" shape="594.68,235.80 609.42,235.53"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" speed="8.15" length="4.22" shape="594.68,235.80 598.58,236.21 598.84,236.36"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" speed="8.15" length="10.23" shape="598.84,236.36 601.44,237.79 603.27,240.53 604.07,244.42"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="6.48" length="9.09" shape="611.51,422.18 611.15,419.72 610.08,417.98 608.30,416.96 605.81,416.66"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="8.33" length="14.50" shape="611.51,422.18 611.06,407.69"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" speed="8.02" length="3.92" shape="611.51,422.18 612.06,418.30"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" speed="8.02" length="10.33" shape="612.06,418.30 613.71,415.53 616.46,413.86 620.31,413.31"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="6.52" length="9.08" shape="620.31,416.51 617.86,416.86 616.11,417.93 615.06,419.70 614.71,422.18"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="8.33" length="14.50" shape="620.31,416.51 605.81,416.66"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="8.24" length="3.99" shape="620.31,416.51 616.47,415.96 616.37,415.90"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" speed="8.24" length="10.40" shape="616.37,415.90 613.64,414.30 611.84,411.55 611.06,407.69"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" speed="6.79" length="9.46" shape="614.25,407.49 614.76,410.03 615.95,411.85 617.79,412.95 620.31,413.31"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" speed="8.33" length="14.70" shape="614.25,407.49 614.71,422.18"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" speed="7.93" length="4.34" shape="614.25,407.49 613.93,411.43 613.75,411.77"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" speed="7.93" length="10.01" shape="613.75,411.77 612.42,414.27 609.71,416.02 605.81,416.66"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" speed="6.42" length="9.04" shape="605.74,413.46 608.20,413.06 609.90,411.96 610.86,410.17 611.06,407.69"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" speed="8.33" length="14.57" shape="605.74,413.46 620.31,413.31"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" speed="7.98" length="4.19" shape="605.74,413.46 609.67,413.94 609.87,414.06"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" speed="7.98" length="10.13" shape="609.87,414.06 612.47,415.55 614.15,418.29 614.71,422.18"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="2">
        <lane id="E0_J30_0" index="0" speed="11.11" length="112.41" shape="712.89,89.31 600.48,89.31"/>
        <lane id="E0_J30_1" index="1" speed="11.11" length="112.41" shape="712.89,86.11 600.48,86.11"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="2">
        <lane id="E1_J31_0" index="0" speed="13.89" length="112.59" shape="722.01,238.73 609.42,238.73"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" speed="8.33" length="112.80" shape="733.11,416.51 620.31,416.51"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="1">
        <lane id="J00_J01_0" index="0" speed="11.11" length="165.26" shape="105.75,94.73 102.35,259.95"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2">
        <lane id="J00_J10_0" index="0" speed="11.11" length="127.66" shape="111.62,79.19 239.22,74.96"/>
        <lane id="J00_J10_1" index="1" speed="11.11" length="127.66" shape="111.73,82.39 239.32,78.16"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="1">
        <lane id="J00_S0_0" index="0" speed="11.11" length="109.49" shape="102.77,73.72 102.77,-35.77"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="2">
        <lane id="J00_W0_0" index="0" speed="11.11" length="112.67" shape="97.04,89.03 -15.63,89.03"/>
        <lane id="J00_W0_1" index="1" speed="11.11" length="112.67" shape="97.04,85.83 -15.63,85.83"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="1">
        <lane id="J01_J00_0" index="0" speed="11.11" length="165.26" shape="99.15,259.88 102.55,94.66"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="1">
        <lane id="J01_J02_0" index="0" speed="11.11" length="116.03" shape="103.01,274.54 115.43,389.90"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="2">
        <lane id="J01_J11_0" index="0" speed="13.89" length="155.55" shape="108.26,265.66 263.78,268.55"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="2">
        <lane id="J01_W1_0" index="0" speed="13.89" length="112.87" shape="93.47,268.72 -19.40,268.72"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="1">
        <lane id="J02_J01_0" index="0" speed="11.11" length="116.03" shape="112.25,390.24 99.83,274.88"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" speed="8.33" length="110.38" shape="123.28,399.11 226.65,437.80"/>
    </edge>
    <edge id="J02_N0" from="J02" to="N0" priority="1">
        <lane id="J02_N0_0" index="0" speed="11.11" length="111.39" shape="116.25,406.20 116.25,517.59"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" speed="8.33" length="112.44" shape="107.09,399.19 -5.35,399.19"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="2">
        <lane id="J10_J00_0" index="0" speed="11.11" length="127.66" shape="239.53,84.56 111.94,88.78"/>
        <lane id="J10_J00_1" index="1" speed="11.11" length="127.66" shape="239.43,81.36 111.83,85.58"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="1">
        <lane id="J10_J11_0" index="0" speed="11.11" length="173.18" shape="249.46,90.76 272.24,262.43"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2">
        <lane id="J10_J20_0" index="0" speed="11.11" length="182.58" shape="256.06,76.06 436.82,101.80"/>
        <lane id="J10_J20_1" index="1" speed="11.11" length="182.58" shape="255.61,79.23 436.37,104.97"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="1">
        <lane id="J10_S1_0" index="0" speed="11.11" length="109.70" shape="244.76,69.23 244.76,-40.47"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="2">
        <lane id="J11_J01_0" index="0" speed="13.89" length="155.55" shape="263.72,271.75 108.20,268.86"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="1">
        <lane id="J11_J10_0" index="0" speed="11.11" length="173.18" shape="269.07,262.86 246.29,91.18"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="1">
        <lane id="J11_J12_0" index="0" speed="11.11" length="159.40" shape="271.50,278.38 236.72,433.93"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="2">
        <lane id="J11_J21_0" index="0" speed="13.89" length="141.52" shape="278.62,267.48 418.07,243.38"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" speed="8.33" length="110.38" shape="225.53,440.80 122.16,402.11"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="1">
        <lane id="J12_J11_0" index="0" speed="11.11" length="159.40" shape="233.60,433.23 268.38,277.68"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" speed="8.33" length="148.72" shape="241.59,439.22 388.90,418.77"/>
    </edge>
    <edge id="J12_N1" from="J12" to="N1" priority="1">
        <lane id="J12_N1_0" index="0" speed="11.11" length="113.21" shape="234.88,448.78 234.88,561.99"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="2">
        <lane id="J20_J10_0" index="0" speed="11.11" length="182.58" shape="435.47,111.30 254.71,85.57"/>
        <lane id="J20_J10_1" index="1" speed="11.11" length="182.58" shape="435.92,108.14 255.16,82.40"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="1">
        <lane id="J20_J21_0" index="0" speed="13.89" length="118.79" shape="444.48,118.18 429.33,235.99"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="2">
        <lane id="J20_J30_0" index="0" speed="11.11" length="134.42" shape="451.61,101.69 584.42,80.97"/>
        <lane id="J20_J30_1" index="1" speed="11.11" length="134.42" shape="452.10,104.85 584.91,84.13"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="1">
        <lane id="J20_S2_0" index="0" speed="13.89" length="109.02" shape="442.61,96.72 442.61,-12.30"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="2">
        <lane id="J21_J11_0" index="0" speed="13.89" length="141.52" shape="418.62,246.53 279.16,270.63"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="1">
        <lane id="J21_J20_0" index="0" speed="13.89" length="118.79" shape="426.15,235.59 441.30,117.77"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="1">
        <lane id="J21_J22_0" index="0" speed="13.89" length="161.95" shape="426.89,252.18 399.62,411.81"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="2">
        <lane id="J21_J31_0" index="0" speed="13.89" length="160.33" shape="434.46,241.62 594.68,235.80"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" speed="8.33" length="148.72" shape="389.34,421.94 242.03,442.39"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="1">
        <lane id="J22_J21_0" index="0" speed="13.89" length="161.95" shape="396.47,411.27 423.74,251.64"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" speed="8.33" length="201.23" shape="404.56,417.54 605.74,413.46"/>
    </edge>
    <edge id="J22_N2" from="J22" to="N2" priority="1">
        <lane id="J22_N2_0" index="0" speed="13.89" length="112.33" shape="398.32,426.97 398.32,539.30"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="2">
        <lane id="J30_E0_0" index="0" speed="11.11" length="112.41" shape="600.48,79.71 712.89,79.71"/>
        <lane id="J30_E0_1" index="1" speed="11.11" length="112.41" shape="600.48,82.91 712.89,82.91"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="2">
        <lane id="J30_J20_0" index="0" speed="11.11" length="134.42" shape="585.90,90.46 453.09,111.17"/>
        <lane id="J30_J20_1" index="1" speed="11.11" length="134.42" shape="585.41,87.30 452.60,108.01"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="1">
        <lane id="J30_J31_0" index="0" speed="8.33" length="134.88" shape="595.13,95.13 603.17,229.77"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="1">
        <lane id="J30_S3_0" index="0" speed="8.33" length="109.60" shape="591.29,74.11 591.29,-35.49"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="2">
        <lane id="J31_E1_0" index="0" speed="13.89" length="112.59" shape="609.42,235.53 722.01,235.53"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="2">
        <lane id="J31_J21_0" index="0" speed="13.89" length="160.33" shape="594.80,238.99 434.58,244.82"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="1">
        <lane id="J31_J30_0" index="0" speed="8.33" length="134.88" shape="599.98,229.96 591.93,95.32"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="1">
        <lane id="J31_J32_0" index="0" speed="8.33" length="163.38" shape="604.07,244.42 614.25,407.49"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" speed="8.33" length="112.80" shape="620.31,413.31 733.11,413.31"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" speed="8.33" length="201.23" shape="605.81,416.66 404.62,420.74"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="1">
        <lane id="J32_J31_0" index="0" speed="8.33" length="163.38" shape="611.06,407.69 600.87,244.62"/>
    </edge>
    <edge id="J32_N3" from="J32" to="N3" priority="1">
        <lane id="J32_N3_0" index="0" speed="8.33" length="112.73" shape="614.71,422.18 614.71,534.91"/>
    </edge>
    <edge id="N0_J02" from="N0" to="J02" priority="1">
        <lane id="N0_J02_0" index="0" speed="11.11" length="111.39" shape="113.05,517.59 113.05,406.20"/>
    </edge>
    <edge id="N1_J12" from="N1" to="J12" priority="1">
        <lane id="N1_J12_0" index="0" speed="11.11" length="113.21" shape="231.68,561.99 231.68,448.78"/>
    </edge>
    <edge id="N2_J22" from="N2" to="J22" priority="1">
        <lane id="N2_J22_0" index="0" speed="13.89" length="112.33" shape="395.12,539.30 395.12,426.97"/>
    </edge>
    <edge id="N3_J32" from="N3" to="J32" priority="1">
        <lane id="N3_J32_0" index="0" speed="8.33" length="112.73" shape="611.51,534.91 611.51,422.18"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="1">
        <lane id="S0_J00_0" index="0" speed="11.11" length="109.49" shape="105.97,-35.77 105.97,73.72"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="1">
        <lane id="S1_J10_0" index="0" speed="11.11" length="109.70" shape="247.96,-40.47 247.96,69.23"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="1">
        <lane id="S2_J20_0" index="0" speed="13.89" length="109.02" shape="445.81,-12.30 445.81,96.72"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="1">
        <lane id="S3_J30_0" index="0" speed="8.33" length="109.60" shape="594.49,-35.49 594.49,74.11"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="2">
        <lane id="W0_J00_0" index="0" speed="11.11" length="112.67" shape="-15.63,79.43 97.04,79.43"/>
        <lane id="W0_J00_1" index="1" speed="11.11" length="112.67" shape="-15.63,82.63 97.04,82.63"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="2">
        <lane id="W1_J01_0" index="0" speed="13.89" length="112.87" shape="-19.40,265.52 93.47,265.52"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" speed="8.33" length="112.44" shape="-5.35,395.99 107.09,395.99"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="25" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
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
        <phase duration="25" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J32" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="712.89" y="84.51" incLanes="J30_E0_0 J30_E0_1" intLanes="" shape="712.89,84.51 712.89,78.11 712.89,84.51"/>
    <junction id="E1" type="dead_end" x="722.01" y="237.13" incLanes="J31_E1_0" intLanes="" shape="722.01,237.13 722.01,233.93 722.01,237.13"/>
    <junction id="E2" type="dead_end" x="733.11" y="414.91" incLanes="J32_E2_0" intLanes="" shape="733.11,414.91 733.11,411.71 733.11,414.91"/>
    <junction id="J00" type="traffic_light" x="104.37" y="84.23" incLanes="J10_J00_0 J10_J00_1 S0_J00_0 W0_J00_0 W0_J00_1 J01_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_14_0 :J00_4_0 :J00_5_0 :J00_15_0 :J00_7_0 :J00_8_0 :J00_8_1 :J00_16_0 :J00_11_0 :J00_12_0 :J00_17_0" shape="111.99,90.38 111.57,77.59 109.35,77.22 108.57,76.69 108.01,75.93 107.68,74.94 107.57,73.72 101.17,73.72 100.71,76.00 100.14,76.80 99.33,77.37 98.30,77.72 97.04,77.83 97.04,90.63 99.25,91.07 100.02,91.63 100.56,92.41 100.87,93.41 100.95,94.63 107.35,94.76 107.91,92.39 108.56,91.55 109.45,90.93 110.60,90.54">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="J01" type="priority" x="100.60" y="267.12" incLanes="J02_J01_0 J11_J01_0 J00_J01_0 W1_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_12_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_13_0" shape="98.24,275.05 104.60,274.36 104.81,272.16 105.28,271.40 106.00,270.86 106.96,270.55 108.17,270.46 108.29,264.06 105.84,263.57 104.99,263.00 104.39,262.21 104.05,261.21 103.95,259.98 97.55,259.85 97.06,262.11 96.49,262.90 95.70,263.47 94.69,263.81 93.47,263.92 93.47,270.32 95.89,270.85 96.79,271.50 97.48,272.42 97.96,273.60">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J02" type="traffic_light" x="114.65" y="397.59" incLanes="N0_J02_0 J12_J02_0 J01_J02_0 W2_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_12_0 :J02_3_0 :J02_4_0 :J02_13_0 :J02_6_0 :J02_7_0 :J02_14_0 :J02_9_0 :J02_10_0 :J02_15_0" shape="111.45,406.20 117.85,406.20 118.27,404.14 118.79,403.55 119.51,403.27 120.45,403.29 121.60,403.61 123.84,397.61 121.92,396.75 120.32,395.70 119.03,394.48 118.05,393.07 117.38,391.49 117.02,389.73 110.66,390.41 110.45,392.62 109.98,393.40 109.26,393.95 108.30,394.28 107.09,394.39 107.09,400.79 109.51,401.39 110.36,402.14 110.97,403.20 111.33,404.55">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="111100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100011100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J10" type="priority_stop" x="246.36" y="79.53" incLanes="J11_J10_0 J20_J10_0 J20_J10_1 S1_J10_0 J00_J10_0 J00_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_14_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_11_0 :J10_11_1 :J10_15_0" shape="244.71,91.39 251.05,90.55 251.20,88.41 251.65,87.72 252.34,87.28 253.29,87.09 254.48,87.15 256.29,74.48 254.23,74.07 252.55,73.47 251.24,72.69 250.31,71.72 249.75,70.57 249.56,69.23 243.16,69.23 242.72,71.47 242.16,72.27 241.38,72.85 240.38,73.21 239.16,73.36 239.59,86.16 242.11,86.67 243.07,87.39 243.82,88.42 244.37,89.75">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="0"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="5"  response="00000000000000" foes="10001100000111" cont="0"/>
        <request index="6"  response="01110000000000" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="0"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00001111000110" cont="0"/>
        <request index="13" response="00000000111000" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J11" type="allway_stop" x="271.67" y="270.30" incLanes="J21_J11_0 J10_J11_0 J01_J11_0 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0" shape="279.44,272.21 278.35,265.90 276.09,265.79 275.25,265.32 274.59,264.57 274.11,263.54 273.83,262.22 267.48,263.07 267.31,265.26 266.83,266.02 266.08,266.56 265.08,266.87 263.81,266.95 263.69,273.35 265.82,273.83 266.47,274.38 266.86,275.15 266.97,276.14 266.82,277.33 273.06,278.73 274.33,275.50 275.29,274.28 276.46,273.32 277.84,272.63">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J12" type="traffic_light" x="233.28" y="441.99" incLanes="N1_J12_0 J22_J12_0 J11_J12_0 J02_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_12_0 :J12_3_0 :J12_4_0 :J12_13_0 :J12_6_0 :J12_7_0 :J12_14_0 :J12_9_0 :J12_10_0 :J12_15_0" shape="230.08,448.78 236.48,448.78 237.12,446.47 237.92,445.58 239.05,444.86 240.49,444.33 242.25,443.98 241.37,437.64 239.27,437.51 238.62,437.07 238.24,436.39 238.13,435.46 238.28,434.28 232.04,432.89 231.02,435.41 230.29,436.15 229.41,436.55 228.39,436.60 227.21,436.30 224.97,442.30 227.81,443.87 228.80,444.87 229.51,446.03 229.94,447.33">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J20" type="traffic_light" x="444.21" y="107.70" incLanes="J30_J20_0 J30_J20_1 S2_J20_0 J10_J20_0 J10_J20_1 J21_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_14_0 :J20_4_0 :J20_5_0 :J20_15_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_16_0 :J20_11_0 :J20_12_0 :J20_17_0" shape="453.33,112.75 451.36,100.11 449.17,100.01 448.40,99.57 447.85,98.88 447.52,97.93 447.41,96.72 441.01,96.72 440.57,98.91 440.02,99.62 439.25,100.08 438.26,100.28 437.05,100.22 435.25,112.89 437.96,113.72 438.85,114.41 439.45,115.28 439.73,116.33 439.72,117.56 446.06,118.38 447.13,115.72 448.18,114.68 449.56,113.84 451.28,113.20">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="10000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="10000001000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="10001111000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000001000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="10000001000000" foes="11000001111000" cont="0"/>
        <request index="10" response="10000001000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="J21" type="allway_stop" x="426.75" y="243.50" incLanes="J31_J21_0 J20_J21_0 J11_J21_0 J22_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_11_0" shape="434.63,246.42 434.40,240.02 432.24,239.66 431.53,239.14 431.08,238.39 430.87,237.41 430.92,236.20 424.57,235.38 423.51,238.48 422.53,239.67 421.25,240.62 419.68,241.33 417.80,241.80 418.89,248.11 421.01,248.17 421.68,248.58 422.10,249.25 422.26,250.18 422.16,251.37 428.47,252.44 429.60,249.18 430.51,248.02 431.65,247.17 433.03,246.64">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110011110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110011" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J22" type="priority_stop" x="396.72" y="419.30" incLanes="N2_J22_0 J32_J22_0 J21_J22_0 J12_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_12_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_13_0" shape="393.52,426.97 399.92,426.97 400.45,424.44 401.10,423.55 402.02,422.90 403.21,422.50 404.66,422.34 404.53,415.94 402.38,415.55 401.69,415.02 401.27,414.26 401.11,413.28 401.20,412.08 394.89,411.00 393.79,414.11 392.87,415.27 391.72,416.17 390.32,416.81 388.68,417.19 389.56,423.52 391.76,423.66 392.53,424.11 393.08,424.81 393.41,425.77">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="011000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000111000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J30" type="allway_stop" x="592.89" y="84.51" incLanes="J31_J30_0 E0_J30_0 E0_J30_1 S3_J30_0 J20_J30_0 J20_J30_1" intLanes=":J30_0_0 :J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_4_1 :J30_6_0 :J30_7_0 :J30_8_0 :J30_9_0 :J30_10_0 :J30_11_0 :J30_11_1 :J30_13_0" shape="590.34,95.42 596.72,95.03 597.03,92.74 597.54,91.94 598.28,91.37 599.26,91.02 600.48,90.91 600.48,78.11 598.04,77.67 597.19,77.11 596.58,76.33 596.21,75.33 596.09,74.11 589.69,74.11 589.08,76.66 588.31,77.64 587.24,78.42 585.86,79.01 584.17,79.39 586.15,92.04 588.37,92.14 589.17,92.58 589.76,93.27 590.15,94.21">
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
    <junction id="J31" type="priority" x="602.01" y="237.13" incLanes="J32_J31_0 E1_J31_0 J30_J31_0 J21_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_12_0 :J31_6_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0 :J31_13_0" shape="599.28,244.72 605.67,244.32 605.97,242.10 606.48,241.33 607.22,240.77 608.20,240.44 609.42,240.33 609.42,233.93 606.95,233.46 606.06,232.87 605.40,232.04 604.97,230.98 604.77,229.68 598.38,230.06 598.07,232.29 597.56,233.09 596.82,233.67 595.84,234.04 594.62,234.20 594.86,240.59 597.19,240.98 598.04,241.55 598.67,242.36 599.08,243.42">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110011110000" foes="110111110000" cont="0"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000000000000" foes="100110000111" cont="0"/>
        <request index="5"  response="111000000000" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110111" foes="110000110111" cont="0"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000000000000" foes="000111100110" cont="0"/>
        <request index="11" response="000000011000" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J32" type="traffic_light" x="613.11" y="414.91" incLanes="N3_J32_0 E2_J32_0 J31_J32_0 J22_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_12_0 :J32_3_0 :J32_4_0 :J32_13_0 :J32_6_0 :J32_7_0 :J32_14_0 :J32_9_0 :J32_10_0 :J32_15_0" shape="609.91,422.18 616.31,422.18 616.75,419.92 617.31,419.13 618.09,418.56 619.09,418.22 620.31,418.11 620.31,411.71 617.95,411.23 617.10,410.63 616.46,409.79 616.05,408.71 615.85,407.39 609.46,407.79 609.15,410.01 608.65,410.80 607.90,411.37 606.92,411.72 605.71,411.86 605.84,418.26 608.10,418.66 608.89,419.20 609.46,419.96 609.80,420.96">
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
    <junction id="N0" type="dead_end" x="114.65" y="517.59" incLanes="J02_N0_0" intLanes="" shape="114.65,517.59 117.85,517.59 114.65,517.59"/>
    <junction id="N1" type="dead_end" x="233.28" y="561.99" incLanes="J12_N1_0" intLanes="" shape="233.28,561.99 236.48,561.99 233.28,561.99"/>
    <junction id="N2" type="dead_end" x="396.72" y="539.30" incLanes="J22_N2_0" intLanes="" shape="396.72,539.30 399.92,539.30 396.72,539.30"/>
    <junction id="N3" type="dead_end" x="613.11" y="534.91" incLanes="J32_N3_0" intLanes="" shape="613.11,534.91 616.31,534.91 613.11,534.91"/>
    <junction id="S0" type="dead_end" x="104.37" y="-35.77" incLanes="J00_S0_0" intLanes="" shape="104.37,-35.77 101.17,-35.77 104.37,-35.77"/>
    <junction id="S1" type="dead_end" x="246.36" y="-40.47" incLanes="J10_S1_0" intLanes="" shape="246.36,-40.47 243.16,-40.47 246.36,-40.47"/>
    <junction id="S2" type="dead_end" x="444.21" y="-12.30" incLanes="J20_S2_0" intLanes="" shape="444.21,-12.30 441.01,-12.30 444.21,-12.30"/>
    <junction id="S3" type="dead_end" x="592.89" y="-35.49" incLanes="J30_S3_0" intLanes="" shape="592.89,-35.49 589.69,-35.49 592.89,-35.49"/>
    <junction id="W0" type="dead_end" x="-15.63" y="84.23" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="-15.63,84.23 -15.63,90.63 -15.63,84.23"/>
    <junction id="W1" type="dead_end" x="-19.40" y="267.12" incLanes="J01_W1_0" intLanes="" shape="-19.40,267.12 -19.40,270.32 -19.40,267.12"/>
    <junction id="W2" type="dead_end" x="-5.35" y="397.59" incLanes="J02_W2_0" intLanes="" shape="-5.35,397.59 -5.35,400.79 -5.35,397.59"/>

    <junction id=":J00_14_0" type="internal" x="108.00" y="84.98" incLanes=":J00_3_0 W0_J00_0 W0_J00_1" intLanes=":J00_5_0 :J00_6_0 :J00_7_0 :J00_8_0 :J00_8_1 :J00_12_0 :J00_13_0"/>
    <junction id=":J00_15_0" type="internal" x="105.25" y="79.38" incLanes=":J00_6_0 J01_J00_0" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_11_0 :J00_12_0"/>
    <junction id=":J00_16_0" type="internal" x="100.46" y="83.29" incLanes=":J00_10_0 J10_J00_0 J10_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_5_0 :J00_6_0 :J00_12_0 :J00_13_0"/>
    <junction id=":J00_17_0" type="internal" x="103.28" y="89.28" incLanes=":J00_13_0 S0_J00_0" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_5_0 :J00_8_0 :J00_8_1 :J00_10_0"/>
    <junction id=":J01_12_0" type="internal" x="104.07" y="268.18" incLanes=":J01_5_0 W1_J01_0" intLanes=":J01_1_0 :J01_2_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0"/>
    <junction id=":J01_13_0" type="internal" x="97.48" y="266.20" incLanes=":J01_11_0 J11_J01_0" intLanes=":J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_7_0 :J01_8_0"/>
    <junction id=":J02_12_0" type="internal" x="113.67" y="401.82" incLanes=":J02_2_0 J01_J02_0" intLanes=":J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_13_0" type="internal" x="118.44" y="399.82" incLanes=":J02_5_0 W2_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0"/>
    <junction id=":J02_14_0" type="internal" x="115.18" y="394.17" incLanes=":J02_8_0 N0_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_5_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_15_0" type="internal" x="111.46" y="396.87" incLanes=":J02_11_0 J12_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0"/>
    <junction id=":J10_14_0" type="internal" x="250.74" y="81.06" incLanes=":J10_6_0 J00_J10_0 J00_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_11_0 :J10_11_1"/>
    <junction id=":J10_15_0" type="internal" x="242.87" y="78.80" incLanes=":J10_13_0 J20_J10_0 J20_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_8_0 :J10_9_0"/>
    <junction id=":J12_12_0" type="internal" x="232.45" y="444.88" incLanes=":J12_2_0 J11_J12_0" intLanes=":J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_13_0" type="internal" x="236.93" y="442.11" incLanes=":J12_5_0 J02_J12_0" intLanes=":J12_1_0 :J12_2_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0"/>
    <junction id=":J12_14_0" type="internal" x="235.21" y="438.07" incLanes=":J12_8_0 N1_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_5_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_15_0" type="internal" x="229.84" y="439.43" incLanes=":J12_11_0 J22_J12_0" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_7_0 :J12_8_0"/>
    <junction id=":J20_14_0" type="internal" x="448.49" y="107.90" incLanes=":J20_3_0 J10_J20_0 J10_J20_1" intLanes=":J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="444.99" y="102.66" incLanes=":J20_6_0 J21_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_8_0 :J20_8_1 :J20_10_0 :J20_11_0 :J20_12_0"/>
    <junction id=":J20_16_0" type="internal" x="440.13" y="106.19" incLanes=":J20_10_0 J30_J20_0 J30_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_5_0 :J20_6_0 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_17_0" type="internal" x="442.50" y="112.77" incLanes=":J20_13_0 S2_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0 :J20_5_0 :J20_8_0 :J20_8_1 :J20_10_0"/>
    <junction id=":J22_12_0" type="internal" x="400.44" y="420.22" incLanes=":J22_5_0 J12_J22_0" intLanes=":J22_1_0 :J22_2_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0"/>
    <junction id=":J22_13_0" type="internal" x="393.21" y="418.88" incLanes=":J22_11_0 J32_J22_0" intLanes=":J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_7_0 :J22_8_0"/>
    <junction id=":J31_12_0" type="internal" x="605.48" y="238.18" incLanes=":J31_5_0 J21_J31_0" intLanes=":J31_1_0 :J31_2_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0"/>
    <junction id=":J31_13_0" type="internal" x="598.84" y="236.36" incLanes=":J31_11_0 E1_J31_0" intLanes=":J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_7_0 :J31_8_0"/>
    <junction id=":J32_12_0" type="internal" x="612.06" y="418.30" incLanes=":J32_2_0 J31_J32_0" intLanes=":J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_10_0 :J32_11_0"/>
    <junction id=":J32_13_0" type="internal" x="616.37" y="415.90" incLanes=":J32_5_0 J22_J32_0" intLanes=":J32_1_0 :J32_2_0 :J32_7_0 :J32_8_0 :J32_9_0 :J32_10_0"/>
    <junction id=":J32_14_0" type="internal" x="613.75" y="411.77" incLanes=":J32_8_0 N3_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_4_0 :J32_5_0 :J32_10_0 :J32_11_0"/>
    <junction id=":J32_15_0" type="internal" x="609.87" y="414.06" incLanes=":J32_11_0 E2_J32_0" intLanes=":J32_1_0 :J32_2_0 :J32_3_0 :J32_4_0 :J32_7_0 :J32_8_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_3_0" dir="r" state="w"/>
    <connection from="E0_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_4_0" dir="s" state="w"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_4_1" dir="s" state="w"/>
    <connection from="E0_J30" to="J30_S3" fromLane="1" toLane="0" via=":J30_6_0" dir="l" state="w"/>
    <connection from="E1_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_3_0" dir="r" state="M"/>
    <connection from="E1_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_4_0" dir="s" state="M"/>
    <connection from="E1_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_5_0" dir="l" state="m"/>
    <connection from="E2_J32" to="J32_N3" fromLane="0" toLane="0" via=":J32_3_0" tl="J32" linkIndex="3" dir="r" state="O"/>
    <connection from="E2_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_4_0" tl="J32" linkIndex="4" dir="s" state="O"/>
    <connection from="E2_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_5_0" tl="J32" linkIndex="5" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_6_0" dir="r" state="m"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_7_0" dir="s" state="m"/>
    <connection from="J00_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_8_0" dir="l" state="m"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_10_0" dir="r" state="M"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_11_0" dir="s" state="M"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_11_1" dir="s" state="M"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="0" via=":J10_13_0" dir="l" state="m"/>
    <connection from="J01_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_11_0" tl="J00" linkIndex="11" dir="r" state="o"/>
    <connection from="J01_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_12_0" tl="J00" linkIndex="12" dir="s" state="o"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="1" via=":J00_13_0" tl="J00" linkIndex="13" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_6_0" tl="J02" linkIndex="6" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_N0" fromLane="0" toLane="0" via=":J02_7_0" tl="J02" linkIndex="7" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_8_0" tl="J02" linkIndex="8" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_6_0" dir="r" state="w"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_7_0" dir="s" state="w"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_8_0" dir="l" state="w"/>
    <connection from="J02_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_0_0" dir="r" state="m"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_1_0" dir="s" state="m"/>
    <connection from="J02_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_2_0" dir="l" state="m"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_9_0" tl="J12" linkIndex="9" dir="r" state="O"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_10_0" tl="J12" linkIndex="10" dir="s" state="O"/>
    <connection from="J02_J12" to="J12_N1" fromLane="0" toLane="0" via=":J12_11_0" tl="J12" linkIndex="11" dir="l" state="o"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="O"/>
    <connection from="J10_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="O"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_1_1" tl="J00" linkIndex="2" dir="s" state="O"/>
    <connection from="J10_J00" to="J00_S0" fromLane="1" toLane="0" via=":J00_3_0" tl="J00" linkIndex="3" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_3_0" dir="r" state="w"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_4_0" dir="s" state="w"/>
    <connection from="J10_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_5_0" dir="l" state="w"/>
    <connection from="J10_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_7_0" tl="J20" linkIndex="7" dir="r" state="O"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_8_0" tl="J20" linkIndex="8" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_8_1" tl="J20" linkIndex="9" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="0" via=":J20_10_0" tl="J20" linkIndex="10" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_3_0" dir="r" state="M"/>
    <connection from="J11_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_4_0" dir="s" state="M"/>
    <connection from="J11_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_5_0" dir="l" state="m"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_0_0" dir="r" state="s"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_1_0" dir="s" state="s"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="1" via=":J10_2_0" dir="l" state="s"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_6_0" tl="J12" linkIndex="6" dir="r" state="o"/>
    <connection from="J11_J12" to="J12_N1" fromLane="0" toLane="0" via=":J12_7_0" tl="J12" linkIndex="7" dir="s" state="o"/>
    <connection from="J11_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_8_0" tl="J12" linkIndex="8" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_6_0" dir="r" state="w"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_7_0" dir="s" state="w"/>
    <connection from="J11_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_8_0" dir="l" state="w"/>
    <connection from="J12_J02" to="J02_N0" fromLane="0" toLane="0" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="O"/>
    <connection from="J12_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="O"/>
    <connection from="J12_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_5_0" tl="J02" linkIndex="5" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_9_0" dir="r" state="w"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_10_0" dir="s" state="w"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_11_0" dir="l" state="w"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_9_0" dir="r" state="M"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_10_0" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_N2" fromLane="0" toLane="0" via=":J22_11_0" dir="l" state="m"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_3_0" dir="r" state="M"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_4_0" dir="s" state="M"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_4_1" dir="s" state="M"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="0" via=":J10_6_0" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_3_0" dir="r" state="w"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_4_0" dir="s" state="w"/>
    <connection from="J20_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_5_0" dir="l" state="w"/>
    <connection from="J20_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_10_0" dir="r" state="w"/>
    <connection from="J20_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_11_0" dir="s" state="w"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_11_1" dir="s" state="w"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="0" via=":J30_13_0" dir="l" state="w"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_0_0" dir="r" state="w"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_1_0" dir="s" state="w"/>
    <connection from="J21_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_2_0" dir="l" state="w"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_11_0" tl="J20" linkIndex="11" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_12_0" tl="J20" linkIndex="12" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_J30" fromLane="0" toLane="1" via=":J20_13_0" tl="J20" linkIndex="13" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_6_0" dir="r" state="s"/>
    <connection from="J21_J22" to="J22_N2" fromLane="0" toLane="0" via=":J22_7_0" dir="s" state="s"/>
    <connection from="J21_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_8_0" dir="l" state="s"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_9_0" dir="r" state="M"/>
    <connection from="J21_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_10_0" dir="s" state="M"/>
    <connection from="J21_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_11_0" dir="l" state="m"/>
    <connection from="J22_J12" to="J12_N1" fromLane="0" toLane="0" via=":J12_3_0" tl="J12" linkIndex="3" dir="r" state="O"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_4_0" tl="J12" linkIndex="4" dir="s" state="O"/>
    <connection from="J22_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_5_0" tl="J12" linkIndex="5" dir="l" state="o"/>
    <connection from="J22_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_9_0" dir="r" state="w"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_10_0" dir="s" state="w"/>
    <connection from="J22_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_11_0" dir="l" state="w"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_9_0" tl="J32" linkIndex="9" dir="r" state="O"/>
    <connection from="J22_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_10_0" tl="J32" linkIndex="10" dir="s" state="O"/>
    <connection from="J22_J32" to="J32_N3" fromLane="0" toLane="0" via=":J32_11_0" tl="J32" linkIndex="11" dir="l" state="o"/>
    <connection from="J30_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="O"/>
    <connection from="J30_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="O"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_1_1" tl="J20" linkIndex="2" dir="s" state="O"/>
    <connection from="J30_J20" to="J20_S2" fromLane="1" toLane="0" via=":J20_3_0" tl="J20" linkIndex="3" dir="l" state="o"/>
    <connection from="J30_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_6_0" dir="r" state="m"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_7_0" dir="s" state="m"/>
    <connection from="J30_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_8_0" dir="l" state="m"/>
    <connection from="J31_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_0_0" dir="r" state="w"/>
    <connection from="J31_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_1_0" dir="s" state="w"/>
    <connection from="J31_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_2_0" dir="l" state="w"/>
    <connection from="J31_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_0_0" dir="r" state="w"/>
    <connection from="J31_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_1_0" dir="s" state="w"/>
    <connection from="J31_J30" to="J30_E0" fromLane="0" toLane="1" via=":J30_2_0" dir="l" state="w"/>
    <connection from="J31_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_6_0" tl="J32" linkIndex="6" dir="r" state="o"/>
    <connection from="J31_J32" to="J32_N3" fromLane="0" toLane="0" via=":J32_7_0" tl="J32" linkIndex="7" dir="s" state="o"/>
    <connection from="J31_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_8_0" tl="J32" linkIndex="8" dir="l" state="o"/>
    <connection from="J32_J22" to="J22_N2" fromLane="0" toLane="0" via=":J22_3_0" dir="r" state="M"/>
    <connection from="J32_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_4_0" dir="s" state="M"/>
    <connection from="J32_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_5_0" dir="l" state="m"/>
    <connection from="J32_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_0_0" dir="r" state="m"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_1_0" dir="s" state="m"/>
    <connection from="J32_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_2_0" dir="l" state="m"/>
    <connection from="N0_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="o"/>
    <connection from="N0_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="o"/>
    <connection from="N0_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="N1_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="o"/>
    <connection from="N1_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="o"/>
    <connection from="N1_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_2_0" tl="J12" linkIndex="2" dir="l" state="o"/>
    <connection from="N2_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_0_0" dir="r" state="s"/>
    <connection from="N2_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_1_0" dir="s" state="s"/>
    <connection from="N2_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_2_0" dir="l" state="s"/>
    <connection from="N3_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_0_0" tl="J32" linkIndex="0" dir="r" state="o"/>
    <connection from="N3_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_1_0" tl="J32" linkIndex="1" dir="s" state="o"/>
    <connection from="N3_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_2_0" tl="J32" linkIndex="2" dir="l" state="o"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_4_0" tl="J00" linkIndex="4" dir="r" state="o"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_5_0" tl="J00" linkIndex="5" dir="s" state="o"/>
    <connection from="S0_J00" to="J00_W0" fromLane="0" toLane="1" via=":J00_6_0" tl="J00" linkIndex="6" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_7_0" dir="r" state="s"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_8_0" dir="s" state="s"/>
    <connection from="S1_J10" to="J10_J00" fromLane="0" toLane="1" via=":J10_9_0" dir="l" state="s"/>
    <connection from="S2_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_4_0" tl="J20" linkIndex="4" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_5_0" tl="J20" linkIndex="5" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J10" fromLane="0" toLane="1" via=":J20_6_0" tl="J20" linkIndex="6" dir="l" state="o"/>
    <connection from="S3_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_7_0" dir="r" state="w"/>
    <connection from="S3_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_8_0" dir="s" state="w"/>
    <connection from="S3_J30" to="J30_J20" fromLane="0" toLane="1" via=":J30_9_0" dir="l" state="w"/>
    <connection from="W0_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_7_0" tl="J00" linkIndex="7" dir="r" state="O"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_8_0" tl="J00" linkIndex="8" dir="s" state="O"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_8_1" tl="J00" linkIndex="9" dir="s" state="O"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="0" via=":J00_10_0" tl="J00" linkIndex="10" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_9_0" dir="r" state="M"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_10_0" dir="s" state="M"/>
    <connection from="W1_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_11_0" dir="l" state="m"/>
    <connection from="W2_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_9_0" tl="J02" linkIndex="9" dir="r" state="O"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_10_0" tl="J02" linkIndex="10" dir="s" state="O"/>
    <connection from="W2_J02" to="J02_N0" fromLane="0" toLane="0" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>

    <connection from=":J00_0" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_3" to="J00_S0" fromLane="0" toLane="0" via=":J00_14_0" dir="l" state="m"/>
    <connection from=":J00_14" to="J00_S0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_4" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_5" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_6" to="J00_W0" fromLane="0" toLane="1" via=":J00_15_0" dir="l" state="m"/>
    <connection from=":J00_15" to="J00_W0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_7" to="J00_S0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_8" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_10" to="J00_J01" fromLane="0" toLane="0" via=":J00_16_0" dir="l" state="m"/>
    <connection from=":J00_16" to="J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_11" to="J00_W0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_12" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_13" to="J00_J10" fromLane="0" toLane="1" via=":J00_17_0" dir="l" state="m"/>
    <connection from=":J00_17" to="J00_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_3" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_4" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_J00" fromLane="0" toLane="0" via=":J01_12_0" dir="l" state="m"/>
    <connection from=":J01_12" to="J01_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_6" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_7" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_W1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_9" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_10" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J02" fromLane="0" toLane="0" via=":J01_13_0" dir="l" state="m"/>
    <connection from=":J01_13" to="J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="0" via=":J02_12_0" dir="l" state="m"/>
    <connection from=":J02_12" to="J02_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_N0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_J01" fromLane="0" toLane="0" via=":J02_13_0" dir="l" state="m"/>
    <connection from=":J02_13" to="J02_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_6" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_7" to="J02_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_8" to="J02_W2" fromLane="0" toLane="0" via=":J02_14_0" dir="l" state="m"/>
    <connection from=":J02_14" to="J02_W2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_9" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_10" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_N0" fromLane="0" toLane="0" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_N0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_3" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_4" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_4" to="J10_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_6" to="J10_S1" fromLane="0" toLane="0" via=":J10_14_0" dir="l" state="m"/>
    <connection from=":J10_14" to="J10_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_7" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_8" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_9" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_10" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_11" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J11" fromLane="0" toLane="0" via=":J10_15_0" dir="l" state="m"/>
    <connection from=":J10_15" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_6" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_9" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_10" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="0" via=":J12_12_0" dir="l" state="m"/>
    <connection from=":J12_12" to="J12_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J11" fromLane="0" toLane="0" via=":J12_13_0" dir="l" state="m"/>
    <connection from=":J12_13" to="J12_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_6" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_7" to="J12_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J02" fromLane="0" toLane="0" via=":J12_14_0" dir="l" state="m"/>
    <connection from=":J12_14" to="J12_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_9" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_10" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_N1" fromLane="0" toLane="0" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_S2" fromLane="0" toLane="0" via=":J20_14_0" dir="l" state="m"/>
    <connection from=":J20_14" to="J20_S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_4" to="J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_5" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_J10" fromLane="0" toLane="1" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_10" to="J20_J21" fromLane="0" toLane="0" via=":J20_16_0" dir="l" state="m"/>
    <connection from=":J20_16" to="J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_11" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_12" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J30" fromLane="0" toLane="1" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_J30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_3" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_4" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_6" to="J21_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_7" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_9" to="J21_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_10" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_3" to="J22_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_4" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J21" fromLane="0" toLane="0" via=":J22_12_0" dir="l" state="m"/>
    <connection from=":J22_12" to="J22_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_6" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_7" to="J22_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_9" to="J22_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_10" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_N2" fromLane="0" toLane="0" via=":J22_13_0" dir="l" state="m"/>
    <connection from=":J22_13" to="J22_N2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_2" to="J30_E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_3" to="J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_4" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_4" to="J30_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_6" to="J30_S3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_7" to="J30_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_9" to="J30_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_10" to="J30_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_11" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_13" to="J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_0" to="J31_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_1" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_3" to="J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_4" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_5" to="J31_J30" fromLane="0" toLane="0" via=":J31_12_0" dir="l" state="m"/>
    <connection from=":J31_12" to="J31_J30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_6" to="J31_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_7" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_8" to="J31_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_9" to="J31_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_10" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J32" fromLane="0" toLane="0" via=":J31_13_0" dir="l" state="m"/>
    <connection from=":J31_13" to="J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_1" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_2" to="J32_E2" fromLane="0" toLane="0" via=":J32_12_0" dir="l" state="m"/>
    <connection from=":J32_12" to="J32_E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_3" to="J32_N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_4" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_5" to="J32_J31" fromLane="0" toLane="0" via=":J32_13_0" dir="l" state="m"/>
    <connection from=":J32_13" to="J32_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_6" to="J32_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_7" to="J32_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_J22" fromLane="0" toLane="0" via=":J32_14_0" dir="l" state="m"/>
    <connection from=":J32_14" to="J32_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_9" to="J32_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_10" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_11" to="J32_N3" fromLane="0" toLane="0" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="J32_N3" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
