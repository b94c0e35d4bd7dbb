<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=e0ba9f459eefe82e8504e66981ab0ce4ff61963d5ca53ecf476498df57d3542a netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-38.49,-37.64,723.02,733.51" origBoundary="-38.49,-37.64,723.02,733.51" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.08" length="9.07" shape="93.98,85.71 91.42,85.50 89.59,86.20 88.49,87.83 88.12,90.37"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="11.11" length="14.79" shape="93.98,85.71 90.34,84.96 86.70,84.42 83.04,84.08 79.32,83.96"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="9.02" length="4.21" shape="93.98,85.71 90.02,84.27"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" speed="9.02" length="10.96" shape="90.02,84.27 87.19,82.03 85.50,79.00 84.93,75.16"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="7.70" length="10.82" shape="88.13,75.16 88.54,77.85 89.77,79.98 91.82,81.56 94.69,82.59"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="13.89" length="15.21" shape="88.13,75.16 88.12,90.37"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="8.00" length="14.20" shape="88.13,75.16 87.58,79.01 85.93,81.76 83.18,83.41 79.32,83.96"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="6.51" length="9.04" shape="79.32,80.76 81.78,80.41 83.53,79.36 84.58,77.61 84.93,75.16"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="11.11" length="15.51" shape="79.32,80.76 83.15,80.89 87.06,81.26 90.94,81.83 94.69,82.59"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="8.17" length="4.20" shape="79.32,80.76 83.18,81.36 83.43,81.52"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="8.17" length="10.66" shape="83.43,81.52 85.93,83.16 87.57,86.17 88.12,90.37"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="6.71" length="9.69" shape="84.92,90.37 84.57,87.56 83.52,85.56 81.78,84.36 79.32,83.96"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="13.89" length="15.21" shape="84.92,90.37 84.93,75.16"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="7.66" length="15.12" shape="84.92,90.37 85.53,86.13 87.37,83.41 90.42,82.24 94.69,82.59"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="7.84" length="11.00" shape="94.42,246.36 91.53,247.39 89.44,248.99 88.15,251.15 87.66,253.89"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="15.58" shape="94.42,246.36 90.65,247.11 86.74,247.67 82.81,248.03 78.97,248.16"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="7.66" length="15.12" shape="94.42,246.36 90.15,246.70 87.10,245.51 85.28,242.79 84.67,238.55"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.08" length="9.07" shape="87.87,238.56 88.23,241.10 89.33,242.73 91.16,243.44 93.72,243.24"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.89" length="15.33" shape="87.87,238.56 87.66,253.89"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.20" length="14.92" shape="87.87,238.56 87.31,242.76 85.64,245.76 82.86,247.56 78.97,248.16"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.74" length="9.77" shape="78.97,244.96 81.46,244.56 83.24,243.36 84.31,241.35 84.67,238.55"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="11.11" length="14.88" shape="78.97,244.96 82.70,244.85 86.39,244.51 90.06,243.97 93.72,243.24"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="7.95" length="14.30" shape="78.97,244.96 82.87,245.52 85.61,247.19 87.21,249.98 87.66,253.89"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.45" length="9.03" shape="84.47,253.80 84.18,251.33 83.17,249.57 81.43,248.51 78.97,248.16"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.89" length="15.25" shape="84.47,253.80 84.67,238.55"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="9.14" length="15.28" shape="84.47,253.80 85.13,249.94 86.89,246.90 89.76,244.66 93.72,243.24"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.56" length="9.03" shape="80.18,434.73 79.77,432.30 78.68,430.56 76.91,429.52 74.47,429.17"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="13.89" length="21.38" shape="80.18,434.73 80.20,413.35"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="9.25" length="17.81" shape="80.18,434.73 80.64,429.51 82.35,425.60 85.30,423.00 89.48,421.72"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="7.27" length="10.63" shape="90.31,428.07 87.22,428.82 85.03,430.17 83.75,432.11 83.37,434.65"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="11.11" length="15.68" shape="90.31,428.07 85.63,428.67 82.41,429.00 79.19,429.14 74.47,429.17"/>
        <lane id=":J02_4_1" index="1" speed="11.11" length="15.68" shape="89.89,424.89 85.34,425.48 82.21,425.81 79.07,425.94 74.47,425.97"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="8.43" length="3.96" shape="89.89,424.89 85.94,424.68"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" speed="8.43" length="13.81" shape="85.94,424.68 85.53,424.66 82.45,422.66 80.68,418.89 80.20,413.35"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="6.20" length="9.05" shape="83.40,413.44 83.70,415.96 84.74,417.65 86.53,418.51 89.07,418.55"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="13.89" length="21.21" shape="83.40,413.44 83.37,434.65"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="8.86" length="17.28" shape="83.40,413.44 82.72,418.92 81.00,422.84 78.25,425.19 74.47,425.97"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="6.74" length="9.58" shape="74.47,419.57 76.92,419.18 78.69,418.01 79.78,416.07 80.20,413.35"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="11.11" length="14.86" shape="74.47,419.57 78.82,419.54 81.79,419.41 84.76,419.10 89.07,418.55"/>
        <lane id=":J02_11_1" index="1" speed="11.11" length="14.86" shape="74.47,422.77 78.94,422.74 82.00,422.61 85.05,422.29 89.48,421.72"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="8.72" length="3.61" shape="74.47,422.77 78.02,423.47"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="8.72" length="13.10" shape="78.02,423.47 78.25,423.51 81.00,425.74 82.70,429.45 83.37,434.65"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.66" length="9.51" shape="84.10,594.97 83.74,592.30 82.68,590.39 80.90,589.24 78.42,588.86"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="13.89" length="14.95" shape="84.10,594.97 83.91,580.02"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="7.76" length="4.14" shape="84.10,594.97 84.69,590.87"/>
    </edge>
    <edge id=":J03_12" function="internal">
        <lane id=":J03_12_0" index="0" speed="7.76" length="10.64" shape="84.69,590.87 86.47,588.15 89.42,586.79 93.56,586.81"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="6.21" length="9.05" shape="93.09,589.97 90.56,589.96 88.75,590.79 87.66,592.46 87.30,594.97"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="13.89" length="14.73" shape="93.09,589.97 89.42,589.49 85.77,589.14 82.12,588.93 78.42,588.86"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" speed="8.75" length="14.92" shape="93.09,589.97 89.16,588.85 86.32,586.82 84.57,583.88 83.91,580.02"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="7.39" length="10.38" shape="87.11,579.94 87.57,582.59 88.80,584.62 90.80,586.03 93.56,586.81"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="13.89" length="15.03" shape="87.11,579.94 87.30,594.97"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="7.96" length="4.19" shape="87.11,579.94 86.65,583.84 86.53,584.06"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" speed="7.96" length="10.10" shape="86.53,584.06 85.05,586.63 82.31,588.30 78.42,588.86"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="6.45" length="9.03" shape="78.42,585.66 80.88,585.31 82.61,584.25 83.62,582.49 83.91,580.02"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" speed="13.89" length="15.20" shape="78.42,585.66 82.20,585.74 86.01,585.96 89.81,586.32 93.56,586.81"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="8.13" length="14.67" shape="78.42,585.66 82.30,586.24 85.08,587.99 86.74,590.90 87.30,594.97"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="8.27" length="11.53" shape="236.41,124.50 235.73,121.64 234.29,119.38 232.09,117.72 229.13,116.65"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="8.33" length="15.66" shape="236.41,124.50 236.10,120.66 235.88,116.69 235.75,112.72 235.70,108.86"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="7.85" length="4.26" shape="236.41,124.50 236.61,120.47 236.71,120.28"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" speed="7.85" length="10.30" shape="236.71,120.28 238.07,117.58 240.80,115.85 244.80,115.26"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="6.32" length="9.04" shape="244.81,118.46 242.33,118.82 240.63,119.90 239.72,121.70 239.60,124.20"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="11.11" length="15.81" shape="244.81,118.46 240.94,118.34 236.92,117.98 232.93,117.41 229.13,116.65"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="8.23" length="4.36" shape="244.81,118.46 240.82,117.87 240.54,117.69"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="8.23" length="10.73" shape="240.54,117.69 237.98,116.07 236.27,113.07 235.70,108.86"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="6.78" length="9.92" shape="238.90,108.86 239.27,111.67 240.38,113.67 242.22,114.87 244.80,115.26"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="8.33" length="15.36" shape="238.90,108.86 238.94,112.67 239.07,116.54 239.29,120.41 239.60,124.20"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="7.66" length="4.29" shape="238.90,108.86 238.29,113.11"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="7.66" length="10.84" shape="238.29,113.11 236.46,115.82 233.40,117.00 229.13,116.65"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="6.07" length="9.07" shape="229.84,113.53 232.41,113.74 234.24,113.04 235.33,111.41 235.70,108.86"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="11.11" length="15.09" shape="229.84,113.53 233.53,114.27 237.28,114.82 241.04,115.15 244.80,115.26"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="9.53" length="4.21" shape="229.84,113.53 233.81,114.97"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="9.53" length="11.35" shape="233.81,114.97 236.75,117.22 238.68,120.30 239.60,124.20"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.31" length="9.51" shape="253.28,214.07 250.75,213.83 248.86,214.58 247.62,216.32 247.02,219.06"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="11.11" length="15.08" shape="253.28,214.07 249.59,213.37 245.82,213.14 242.04,213.35 238.33,213.98"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="9.43" length="14.79" shape="253.28,214.07 249.46,212.60 246.62,210.43 244.77,207.54 243.91,203.94"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="8.15" length="10.85" shape="247.09,203.64 247.73,206.23 249.11,208.31 251.22,209.89 254.08,210.97"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="8.33" length="15.43" shape="247.09,203.64 247.34,207.45 247.39,211.35 247.28,215.25 247.02,219.06"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="8.62" length="15.03" shape="247.09,203.64 246.83,207.36 245.29,210.32 242.45,212.53 238.33,213.98"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="7.25" length="10.34" shape="237.62,210.86 240.56,209.85 242.59,208.36 243.70,206.40 243.91,203.94"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="11.11" length="16.57" shape="237.62,210.86 241.57,210.24 245.86,210.03 250.15,210.27 254.08,210.97"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="7.56" length="15.52" shape="237.62,210.86 242.07,210.50 245.12,211.75 246.77,214.60 247.02,219.06"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="5.95" length="9.09" shape="243.83,218.78 243.69,216.17 242.72,214.50 240.93,213.77 238.33,213.98"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="8.33" length="14.86" shape="243.83,218.78 244.09,215.06 244.21,211.36 244.15,207.66 243.91,203.94"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="7.84" length="15.32" shape="243.83,218.78 244.80,214.46 246.83,211.72 249.92,210.55 254.08,210.97"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="6.72" length="9.59" shape="229.49,416.30 228.76,413.63 227.44,411.83 225.55,410.89 223.07,410.82"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="8.33" length="21.88" shape="229.49,416.30 229.03,411.49 228.73,405.38 228.64,399.27 228.82,394.45"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="8.41" length="17.85" shape="229.49,416.30 229.33,410.71 230.67,406.76 233.53,404.45 237.89,403.77"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="6.17" length="9.05" shape="237.72,410.17 235.19,410.46 233.51,411.51 232.66,413.30 232.66,415.84"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="11.11" length="14.94" shape="237.72,410.17 233.36,410.05 230.37,410.06 227.40,410.29 223.07,410.82"/>
        <lane id=":J12_4_1" index="1" speed="11.11" length="14.94" shape="237.81,406.97 233.30,406.85 230.21,406.86 227.13,407.10 222.66,407.64"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="8.71" length="17.75" shape="237.81,406.97 233.48,406.08 230.54,403.70 228.99,399.82 228.82,394.45"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="6.58" length="9.65" shape="232.01,394.72 232.20,397.21 233.26,399.02 235.19,400.14 237.98,400.57"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="8.33" length="21.16" shape="232.01,394.72 231.83,399.42 231.91,405.29 232.20,411.15 232.66,415.84"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="9.57" length="17.36" shape="232.01,394.72 231.04,399.97 229.16,403.87 226.37,406.43 222.66,407.64"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="7.63" length="10.70" shape="221.83,401.30 224.70,400.55 226.82,399.16 228.19,397.13 228.82,394.45"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="11.11" length="15.94" shape="221.83,401.30 226.60,400.71 229.88,400.46 233.18,400.44 237.98,400.57"/>
        <lane id=":J12_11_1" index="1" speed="11.11" length="15.94" shape="222.25,404.47 226.87,403.90 230.05,403.66 233.24,403.65 237.89,403.77"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="8.84" length="17.36" shape="222.25,404.47 226.13,404.76 229.16,406.75 231.34,410.45 232.66,415.84"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="7.34" length="10.46" shape="257.68,619.94 257.25,617.45 255.97,615.53 253.83,614.18 250.84,613.39"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="8.33" length="14.96" shape="257.68,619.94 257.60,616.20 257.37,612.47 257.00,608.75 256.52,605.04"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="8.22" length="3.75" shape="257.68,619.94 258.21,616.22"/>
    </edge>
    <edge id=":J13_12" function="internal">
        <lane id=":J13_12_0" index="0" speed="8.22" length="10.20" shape="258.21,616.22 259.80,613.46 262.44,611.64 266.15,610.77"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="6.76" length="9.13" shape="266.44,613.96 264.01,614.53 262.27,615.71 261.23,617.52 260.88,619.94"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="13.89" length="15.64" shape="266.44,613.96 262.60,614.17 258.63,614.12 254.67,613.85 250.84,613.39"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" speed="8.37" length="15.04" shape="266.44,613.96 262.62,613.70 259.70,612.13 257.66,609.24 256.52,605.04"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="6.95" length="10.07" shape="259.69,604.58 260.45,607.48 261.78,609.48 263.68,610.58 266.15,610.77"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="8.33" length="15.41" shape="259.69,604.58 260.17,608.37 260.55,612.24 260.79,616.12 260.88,619.94"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="7.58" length="4.54" shape="259.69,604.58 259.69,609.01 259.64,609.11"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="7.58" length="10.89" shape="259.64,609.11 258.22,611.95 255.27,613.41 250.84,613.39"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="5.97" length="9.09" shape="251.31,610.22 253.92,610.23 255.65,609.38 256.52,607.64 256.52,605.04"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="13.89" length="14.88" shape="251.31,610.22 255.02,610.68 258.72,610.95 262.42,610.99 266.15,610.77"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="8.71" length="15.08" shape="251.31,610.22 255.50,611.36 258.49,613.36 260.28,616.22 260.88,619.94"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="7.09" length="10.11" shape="441.59,117.11 438.97,117.69 437.08,119.00 435.91,121.03 435.48,123.78"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="11.11" length="21.25" shape="441.59,117.11 420.36,117.95"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" speed="8.55" length="6.07" shape="441.59,117.11 436.19,116.93 435.57,116.69"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.55" length="11.22" shape="435.57,116.69 432.33,115.46 430.01,112.69 429.24,108.62"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="6.35" length="9.04" shape="435.64,108.62 436.00,111.10 437.07,112.81 438.85,113.75 441.35,113.92"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="13.89" length="15.12" shape="435.64,108.62 435.48,123.78"/>
        <lane id=":J20_4_1" index="1" speed="13.89" length="15.12" shape="432.44,108.62 432.28,123.71"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.79" length="3.98" shape="432.44,108.62 431.71,112.54"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.79" length="13.32" shape="431.71,112.54 431.69,112.69 429.42,115.60 425.65,117.35 420.36,117.95"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.67" length="9.52" shape="420.35,114.75 422.84,114.36 424.62,113.21 425.68,111.30 426.04,108.62"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="11.11" length="21.01" shape="420.35,114.75 441.35,113.92"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" speed="8.63" length="4.97" shape="420.35,114.75 425.30,115.26"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="8.63" length="12.02" shape="425.30,115.26 425.65,115.30 429.40,116.97 431.61,119.78 432.28,123.71"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="6.45" length="9.03" shape="425.88,123.57 425.58,121.11 424.56,119.35 422.82,118.30 420.36,117.95"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="13.89" length="14.98" shape="425.88,123.57 426.04,108.62"/>
        <lane id=":J20_11_1" index="1" speed="13.89" length="14.98" shape="429.08,123.64 429.24,108.62"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="9.13" length="3.60" shape="429.08,123.64 429.84,120.12"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="9.13" length="13.79" shape="429.84,120.12 429.92,119.73 432.24,116.81 436.05,114.87 441.35,113.92"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="7.87" length="10.89" shape="423.08,263.57 422.63,260.91 421.37,258.77 419.30,257.15 416.42,256.05"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="15.08" shape="423.08,263.57 423.17,248.43"/>
        <lane id=":J21_1_1" index="1" speed="13.89" length="15.08" shape="426.28,263.52 426.37,248.50"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="9.30" length="3.39" shape="426.28,263.52 426.97,260.20"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" speed="9.30" length="13.68" shape="426.97,260.20 427.00,260.08 429.27,257.31 433.11,255.18 438.50,253.72"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="7.27" length="10.08" shape="439.08,256.87 436.25,257.72 434.24,259.10 433.05,261.00 432.68,263.41"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="11.11" length="22.76" shape="439.08,256.87 434.15,257.30 427.72,257.26 421.31,256.83 416.42,256.05"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.40" length="18.21" shape="439.08,256.87 433.43,257.24 429.43,255.97 427.08,253.05 426.37,248.50"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="6.16" length="9.21" shape="432.77,248.64 433.08,251.27 434.14,252.99 435.94,253.81 438.50,253.72"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="13.89" length="14.84" shape="432.77,248.64 432.68,263.41"/>
        <lane id=":J21_8_1" index="1" speed="13.89" length="14.84" shape="429.57,248.57 429.48,263.47"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="8.34" length="3.74" shape="429.57,248.57 428.83,252.24"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" speed="8.34" length="14.50" shape="428.83,252.24 428.66,253.09 426.16,255.84 422.08,256.83 416.42,256.05"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="6.07" length="9.07" shape="417.21,252.95 419.77,253.23 421.62,252.57 422.75,250.97 423.17,248.43"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" speed="11.11" length="21.39" shape="417.21,252.95 421.89,253.72 427.83,254.14 433.78,254.16 438.50,253.72"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="9.80" length="17.35" shape="417.21,252.95 422.53,254.78 426.35,257.14 428.67,260.04 429.48,263.47"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.87" length="9.87" shape="425.59,421.33 425.17,418.69 424.00,416.77 422.08,415.59 419.42,415.15"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="13.89" length="21.30" shape="425.59,421.33 425.26,400.03"/>
        <lane id=":J22_1_1" index="1" speed="13.89" length="21.30" shape="428.79,421.28 428.46,399.98"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="9.21" length="4.98" shape="428.79,421.28 429.42,416.34"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" speed="9.21" length="14.63" shape="429.42,416.34 429.48,415.93 431.72,412.13 435.52,409.90 440.87,409.23"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="6.44" length="9.03" shape="440.76,415.63 438.29,415.94 436.54,416.97 435.51,418.72 435.19,421.18"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="11.11" length="21.33" shape="440.76,415.63 419.42,415.15"/>
        <lane id=":J22_5_1" index="1" speed="11.11" length="21.33" shape="440.82,412.43 419.51,411.95"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="9.49" length="5.18" shape="440.82,412.43 435.71,411.61"/>
    </edge>
    <edge id=":J22_17" function="internal">
        <lane id=":J22_17_0" index="0" speed="9.49" length="14.68" shape="435.71,411.61 435.48,411.57 431.65,409.21 429.31,405.35 428.46,399.98"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="6.83" length="9.79" shape="434.86,399.88 435.27,402.53 436.43,404.44 438.31,405.61 440.93,406.03"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" speed="13.89" length="21.30" shape="434.86,399.88 435.19,421.18"/>
        <lane id=":J22_9_1" index="1" speed="13.89" length="21.30" shape="431.66,399.93 431.99,421.23"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="9.19" length="5.00" shape="431.66,399.93 431.03,404.90"/>
    </edge>
    <edge id=":J22_18" function="internal">
        <lane id=":J22_18_0" index="0" speed="9.19" length="14.68" shape="431.03,404.90 430.97,405.32 428.72,409.11 424.90,411.32 419.51,411.95"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="6.41" length="9.04" shape="419.68,405.55 422.16,405.26 423.91,404.25 424.95,402.51 425.26,400.03"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="11.11" length="21.27" shape="419.68,405.55 440.93,406.03"/>
        <lane id=":J22_13_1" index="1" speed="11.11" length="21.27" shape="419.59,408.75 440.87,409.23"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" speed="9.52" length="4.92" shape="419.59,408.75 424.44,409.57"/>
    </edge>
    <edge id=":J22_19" function="internal">
        <lane id=":J22_19_0" index="0" speed="9.52" length="14.96" shape="424.44,409.57 424.95,409.65 428.80,412.04 431.15,415.90 431.99,421.23"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="6.36" length="9.19" shape="428.24,604.86 427.88,602.30 426.81,600.54 425.02,599.59 422.51,599.46"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="13.89" length="14.66" shape="428.24,604.86 428.14,590.23"/>
        <lane id=":J23_1_1" index="1" speed="13.89" length="14.66" shape="431.44,604.86 431.34,590.18"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="8.48" length="3.76" shape="431.44,604.86 432.13,601.17"/>
    </edge>
    <edge id=":J23_14" function="internal">
        <lane id=":J23_14_0" index="0" speed="8.48" length="13.79" shape="432.13,601.17 432.22,600.67 434.58,597.89 438.50,596.53 443.99,596.58"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="6.26" length="9.04" shape="443.60,599.75 441.08,599.81 439.28,600.68 438.20,602.37 437.84,604.86"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" speed="13.89" length="21.12" shape="443.60,599.75 438.91,599.39 433.06,599.21 427.21,599.22 422.51,599.46"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="9.20" length="5.09" shape="443.60,599.75 438.62,598.68"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" speed="9.20" length="12.01" shape="438.62,598.68 438.28,598.61 434.47,596.63 432.15,593.82 431.34,590.18"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="7.16" length="9.99" shape="437.74,590.09 438.16,592.65 439.34,594.58 441.28,595.89 443.99,596.58"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="13.89" length="14.75" shape="437.74,590.09 437.84,604.86"/>
        <lane id=":J23_8_1" index="1" speed="13.89" length="14.75" shape="434.54,590.13 434.64,604.86"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" speed="8.94" length="3.55" shape="434.54,590.13 433.87,593.62"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" speed="8.94" length="13.36" shape="433.87,593.62 433.83,593.79 431.59,596.56 427.82,598.45 422.51,599.46"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" speed="6.84" length="9.49" shape="422.21,596.27 424.84,595.68 426.70,594.48 427.80,592.66 428.14,590.23"/>
    </edge>
    <edge id=":J23_12" function="internal">
        <lane id=":J23_12_0" index="0" speed="13.89" length="21.79" shape="422.21,596.27 427.02,596.04 433.10,596.03 439.19,596.21 443.99,596.58"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" speed="8.55" length="6.27" shape="422.21,596.27 427.65,596.37 428.43,596.67"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" speed="8.55" length="11.25" shape="428.43,596.67 431.53,597.84 433.86,600.67 434.64,604.86"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="7.24" length="10.29" shape="610.22,104.81 607.63,105.21 605.66,106.43 604.31,108.45 603.58,111.29"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" speed="11.11" length="15.00" shape="610.22,104.81 595.23,105.41"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" speed="8.00" length="3.78" shape="610.22,104.81 606.47,104.27"/>
    </edge>
    <edge id=":J30_12" function="internal">
        <lane id=":J30_12_0" index="0" speed="8.00" length="10.41" shape="606.47,104.27 606.37,104.26 603.62,102.61 601.97,99.86 601.42,96.01"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="6.51" length="9.03" shape="604.62,96.01 604.97,98.46 606.02,100.21 607.77,101.26 610.22,101.61"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="8.33" length="15.32" shape="604.62,96.01 604.55,99.81 604.34,103.66 604.02,107.51 603.58,111.29"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" speed="8.42" length="14.90" shape="604.62,96.01 604.03,99.85 602.27,102.70 599.34,104.55 595.23,105.41"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" speed="7.01" length="10.02" shape="594.99,102.22 597.80,101.65 599.81,100.42 601.02,98.54 601.42,96.01"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="11.11" length="15.25" shape="594.99,102.22 610.22,101.61"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="7.68" length="4.56" shape="594.99,102.22 599.23,102.50 599.50,102.66"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" speed="7.68" length="10.48" shape="599.50,102.66 602.07,104.11 603.52,107.04 603.58,111.29"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" speed="6.11" length="9.06" shape="600.41,110.87 600.37,108.31 599.50,106.55 597.78,105.58 595.23,105.41"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" speed="8.33" length="14.91" shape="600.41,110.87 600.84,107.16 601.16,103.46 601.35,99.74 601.42,96.01"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" speed="8.62" length="14.98" shape="600.41,110.87 601.47,106.82 603.46,103.93 606.38,102.19 610.22,101.61"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="6.15" length="9.06" shape="585.15,235.91 584.79,233.39 583.69,231.74 581.87,230.96 579.33,231.06"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="8.33" length="15.67" shape="585.15,235.91 585.22,232.06 585.41,228.08 585.72,224.11 586.15,220.28"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" speed="8.23" length="4.46" shape="585.15,235.91 585.73,231.78 585.87,231.53"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" speed="8.23" length="10.61" shape="585.87,231.53 587.46,228.83 590.35,227.06 594.39,226.47"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="6.78" length="9.91" shape="594.39,229.67 591.75,230.06 589.86,231.23 588.73,233.18 588.35,235.91"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="11.11" length="15.15" shape="594.39,229.67 590.62,229.76 586.83,230.03 583.05,230.46 579.33,231.06"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" speed="7.79" length="14.71" shape="594.39,229.67 590.33,229.08 587.60,227.32 586.21,224.39 586.15,220.28"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" speed="6.24" length="9.05" shape="589.32,220.70 589.36,223.22 590.22,225.03 591.89,226.11 594.39,226.47"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="8.33" length="15.26" shape="589.32,220.70 588.90,224.46 588.59,228.29 588.41,232.12 588.35,235.91"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" speed="9.49" length="4.17" shape="589.32,220.70 588.27,224.62 588.21,224.71"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" speed="9.49" length="11.35" shape="588.21,224.71 586.26,227.66 583.27,229.80 579.33,231.06"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" speed="8.22" length="11.46" shape="578.75,227.92 581.67,226.99 583.88,225.40 585.37,223.17 586.15,220.28"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" speed="11.11" length="15.73" shape="578.75,227.92 582.56,227.31 586.54,226.85 590.53,226.57 594.39,226.47"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" speed="7.71" length="14.93" shape="578.75,227.92 582.95,227.75 585.95,229.03 587.75,231.75 588.35,235.91"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="6.94" length="9.79" shape="593.96,418.29 591.32,418.66 589.37,419.76 588.10,421.61 587.53,424.19"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="11.11" length="14.85" shape="593.96,418.29 579.09,418.15"/>
        <lane id=":J32_1_1" index="1" speed="11.11" length="14.85" shape="593.96,415.09 579.14,414.95"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="8.68" length="3.76" shape="593.96,415.09 590.27,414.37"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" speed="8.68" length="13.14" shape="590.27,414.37 590.11,414.34 587.36,412.08 585.71,408.31 585.16,403.03"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="6.52" length="9.08" shape="588.36,403.03 588.71,405.51 589.76,407.28 591.51,408.34 593.96,408.69"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="8.33" length="21.17" shape="588.36,403.03 587.53,424.19"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" speed="8.69" length="17.16" shape="588.36,403.03 587.78,408.31 586.06,412.06 583.18,414.27 579.14,414.95"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" speed="6.54" length="9.25" shape="579.26,408.55 581.84,408.25 583.68,407.23 584.79,405.49 585.16,403.03"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" speed="11.11" length="14.73" shape="579.26,408.55 593.96,408.69"/>
        <lane id=":J32_8_1" index="1" speed="11.11" length="14.73" shape="579.20,411.75 593.96,411.89"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" speed="8.57" length="3.65" shape="579.20,411.75 582.78,412.50"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" speed="8.57" length="13.54" shape="582.78,412.50 583.20,412.59 585.93,414.94 587.37,418.81 587.53,424.19"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" speed="6.38" length="9.04" shape="584.34,423.94 584.18,421.44 583.25,419.65 581.55,418.55 579.09,418.15"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" speed="8.33" length="20.92" shape="584.34,423.94 585.16,403.03"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" speed="9.01" length="17.18" shape="584.34,423.94 585.29,418.67 587.21,414.90 590.10,412.64 593.96,411.89"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" speed="7.03" length="9.74" shape="569.54,620.71 569.17,618.14 568.07,616.20 566.23,614.89 563.66,614.22"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" speed="8.33" length="14.77" shape="569.54,620.71 570.13,605.95"/>
    </edge>
    <edge id=":J33_2" function="internal">
        <lane id=":J33_2_0" index="0" speed="8.06" length="4.33" shape="569.54,620.71 570.11,616.86 570.34,616.48"/>
    </edge>
    <edge id=":J33_12" function="internal">
        <lane id=":J33_12_0" index="0" speed="8.06" length="10.07" shape="570.34,616.48 571.80,614.11 574.64,612.46 578.60,611.91"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" speed="6.58" length="9.24" shape="578.60,615.11 576.04,615.46 574.20,616.51 573.11,618.26 572.74,620.71"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" speed="13.89" length="14.97" shape="578.60,615.11 574.85,615.06 571.12,614.89 567.39,614.61 563.66,614.22"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" speed="7.87" length="14.50" shape="578.60,615.11 574.62,614.54 571.89,612.82 570.39,609.96 570.13,605.95"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" speed="6.34" length="9.04" shape="573.32,606.20 573.48,608.70 574.41,610.48 576.12,611.55 578.60,611.91"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" speed="8.33" length="14.52" shape="573.32,606.20 572.74,620.71"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" speed="7.95" length="3.88" shape="573.32,606.20 572.47,609.99"/>
    </edge>
    <edge id=":J33_13" function="internal">
        <lane id=":J33_13_0" index="0" speed="7.95" length="10.57" shape="572.47,609.99 572.45,610.11 570.55,612.75 567.62,614.12 563.66,614.22"/>
    </edge>
    <edge id=":J33_9" function="internal">
        <lane id=":J33_9_0" index="0" speed="6.45" length="9.13" shape="564.05,611.04 566.54,610.98 568.38,610.11 569.58,608.43 570.13,605.95"/>
    </edge>
    <edge id=":J33_10" function="internal">
        <lane id=":J33_10_0" index="0" speed="13.89" length="14.59" shape="564.05,611.04 567.71,611.43 571.31,611.70 574.91,611.86 578.60,611.91"/>
    </edge>
    <edge id=":J33_11" function="internal">
        <lane id=":J33_11_0" index="0" speed="8.44" length="14.46" shape="564.05,611.04 567.85,612.04 570.57,613.98 572.20,616.87 572.74,620.71"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="3">
        <lane id="E0_J30_0" index="0" speed="11.11" length="112.80" shape="723.02,104.81 610.22,104.81"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="1">
        <lane id="E1_J31_0" index="0" speed="11.11" length="112.36" shape="706.75,229.67 594.39,229.67"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" speed="11.11" length="112.80" shape="706.76,418.29 593.96,418.29"/>
        <lane id="E2_J32_1" index="1" speed="11.11" length="112.80" shape="706.76,415.09 593.96,415.09"/>
    </edge>
    <edge id="E3_J33" from="E3" to="J33" priority="1">
        <lane id="E3_J33_0" index="0" speed="13.89" length="112.54" shape="691.14,615.11 578.60,615.11"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2">
        <lane id="J00_J01_0" index="0" speed="13.89" length="148.18" shape="88.12,90.37 87.87,238.56"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="3">
        <lane id="J00_J10_0" index="0" speed="11.11" length="138.65" shape="94.69,82.59 229.84,113.53"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="2">
        <lane id="J00_S0_0" index="0" speed="13.89" length="112.80" shape="84.93,75.16 84.93,-37.64"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="3">
        <lane id="J00_W0_0" index="0" speed="11.11" length="112.79" shape="79.32,83.96 -33.47,83.96"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="2">
        <lane id="J01_J00_0" index="0" speed="13.89" length="148.18" shape="84.67,238.55 84.92,90.37"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2">
        <lane id="J01_J02_0" index="0" speed="13.89" length="159.61" shape="87.66,253.89 83.40,413.44"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="1">
        <lane id="J01_J11_0" index="0" speed="11.11" length="147.50" shape="93.72,243.24 237.62,210.86"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="1">
        <lane id="J01_W1_0" index="0" speed="11.11" length="112.71" shape="78.97,248.16 -33.74,248.16"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="2">
        <lane id="J02_J01_0" index="0" speed="13.89" length="159.61" shape="80.20,413.35 84.47,253.80"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2">
        <lane id="J02_J03_0" index="0" speed="13.89" length="145.34" shape="83.37,434.65 87.11,579.94"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" speed="11.11" length="133.88" shape="89.07,418.55 221.83,401.30"/>
        <lane id="J02_J12_1" index="1" speed="11.11" length="133.88" shape="89.48,421.72 222.25,404.47"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" speed="11.11" length="112.96" shape="74.47,429.17 -38.49,429.17"/>
        <lane id="J02_W2_1" index="1" speed="11.11" length="112.96" shape="74.47,425.97 -38.49,425.97"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="2">
        <lane id="J03_J02_0" index="0" speed="13.89" length="145.34" shape="83.91,580.02 80.18,434.73"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="1">
        <lane id="J03_J13_0" index="0" speed="13.89" length="159.48" shape="93.56,586.81 251.31,610.22"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="2">
        <lane id="J03_N0_0" index="0" speed="13.89" length="112.29" shape="87.30,594.97 87.30,707.26"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="1">
        <lane id="J03_W3_0" index="0" speed="13.89" length="112.72" shape="78.42,588.86 -34.30,588.86"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="3">
        <lane id="J10_J00_0" index="0" speed="11.11" length="138.65" shape="229.13,116.65 93.98,85.71"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2">
        <lane id="J10_J11_0" index="0" speed="8.33" length="79.79" shape="239.60,124.20 247.09,203.64"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="3">
        <lane id="J10_J20_0" index="0" speed="11.11" length="175.55" shape="244.80,115.26 420.35,114.75"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="2">
        <lane id="J10_S1_0" index="0" speed="8.33" length="111.98" shape="235.70,108.86 235.70,-3.12"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="1">
        <lane id="J11_J01_0" index="0" speed="11.11" length="147.50" shape="238.33,213.98 94.42,246.36"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="2">
        <lane id="J11_J10_0" index="0" speed="8.33" length="79.79" shape="243.91,203.94 236.41,124.50"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2">
        <lane id="J11_J12_0" index="0" speed="8.33" length="176.30" shape="247.02,219.06 232.01,394.72"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="1">
        <lane id="J11_J21_0" index="0" speed="11.11" length="168.45" shape="254.08,210.97 417.21,252.95"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" speed="11.11" length="133.88" shape="223.07,410.82 90.31,428.07"/>
        <lane id="J12_J02_1" index="1" speed="11.11" length="133.88" shape="222.66,407.64 89.89,424.89"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="2">
        <lane id="J12_J11_0" index="0" speed="8.33" length="176.30" shape="228.82,394.45 243.83,218.78"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="2">
        <lane id="J12_J13_0" index="0" speed="8.33" length="190.67" shape="232.66,415.84 259.69,604.58"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" speed="11.11" length="181.77" shape="237.98,400.57 419.68,405.55"/>
        <lane id="J12_J22_1" index="1" speed="11.11" length="181.77" shape="237.89,403.77 419.59,408.75"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="1">
        <lane id="J13_J03_0" index="0" speed="13.89" length="159.48" shape="250.84,613.39 93.09,589.97"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="2">
        <lane id="J13_J12_0" index="0" speed="8.33" length="190.67" shape="256.52,605.04 229.49,416.30"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="1">
        <lane id="J13_J23_0" index="0" speed="13.89" length="156.74" shape="266.15,610.77 422.21,596.27"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="2">
        <lane id="J13_N1_0" index="0" speed="8.33" length="113.08" shape="260.88,619.94 260.88,733.02"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="3">
        <lane id="J20_J10_0" index="0" speed="11.11" length="175.55" shape="420.36,117.95 244.81,118.46"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" speed="13.89" length="124.89" shape="435.48,123.78 432.77,248.64"/>
        <lane id="J20_J21_1" index="1" speed="13.89" length="124.89" shape="432.28,123.71 429.57,248.57"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="3">
        <lane id="J20_J30_0" index="0" speed="11.11" length="154.08" shape="441.35,113.92 594.99,102.22"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" speed="13.89" length="112.30" shape="426.04,108.62 426.04,-3.68"/>
        <lane id="J20_S2_1" index="1" speed="13.89" length="112.30" shape="429.24,108.62 429.24,-3.68"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="1">
        <lane id="J21_J11_0" index="0" speed="11.11" length="168.45" shape="416.42,256.05 253.28,214.07"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" speed="13.89" length="124.89" shape="423.17,248.43 425.88,123.57"/>
        <lane id="J21_J20_1" index="1" speed="13.89" length="124.89" shape="426.37,248.50 429.08,123.64"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" speed="13.89" length="136.48" shape="432.68,263.41 434.86,399.88"/>
        <lane id="J21_J22_1" index="1" speed="13.89" length="136.48" shape="429.48,263.47 431.66,399.93"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="1">
        <lane id="J21_J31_0" index="0" speed="11.11" length="142.60" shape="438.50,253.72 578.75,227.92"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" speed="11.11" length="181.77" shape="419.42,415.15 237.72,410.17"/>
        <lane id="J22_J12_1" index="1" speed="11.11" length="181.77" shape="419.51,411.95 237.81,406.97"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" speed="13.89" length="136.48" shape="425.26,400.03 423.08,263.57"/>
        <lane id="J22_J21_1" index="1" speed="13.89" length="136.48" shape="428.46,399.98 426.28,263.52"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" speed="13.89" length="168.92" shape="435.19,421.18 437.74,590.09"/>
        <lane id="J22_J23_1" index="1" speed="13.89" length="168.92" shape="431.99,421.23 434.54,590.13"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" speed="11.11" length="138.35" shape="440.93,406.03 579.26,408.55"/>
        <lane id="J22_J32_1" index="1" speed="11.11" length="138.35" shape="440.87,409.23 579.20,411.75"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="1">
        <lane id="J23_J13_0" index="0" speed="13.89" length="156.74" shape="422.51,599.46 266.44,613.96"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="2">
        <lane id="J23_J22_0" index="0" speed="13.89" length="168.92" shape="428.14,590.23 425.59,421.33"/>
        <lane id="J23_J22_1" index="1" speed="13.89" length="168.92" shape="431.34,590.18 428.79,421.28"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="1">
        <lane id="J23_J33_0" index="0" speed="13.89" length="120.93" shape="443.99,596.58 564.05,611.04"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" speed="13.89" length="112.01" shape="437.84,604.86 437.84,716.87"/>
        <lane id="J23_N2_1" index="1" speed="13.89" length="112.01" shape="434.64,604.86 434.64,716.87"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="3">
        <lane id="J30_E0_0" index="0" speed="11.11" length="112.80" shape="610.22,101.61 723.02,101.61"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="3">
        <lane id="J30_J20_0" index="0" speed="11.11" length="154.08" shape="595.23,105.41 441.59,117.11"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="3">
        <lane id="J30_J31_0" index="0" speed="8.33" length="110.34" shape="603.58,111.29 589.32,220.70"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="3">
        <lane id="J30_S3_0" index="0" speed="8.33" length="112.80" shape="601.42,96.01 601.42,-16.79"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="1">
        <lane id="J31_E1_0" index="0" speed="11.11" length="112.36" shape="594.39,226.47 706.75,226.47"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="1">
        <lane id="J31_J21_0" index="0" speed="11.11" length="142.60" shape="579.33,231.06 439.08,256.87"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="3">
        <lane id="J31_J30_0" index="0" speed="8.33" length="110.34" shape="586.15,220.28 600.41,110.87"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="3">
        <lane id="J31_J32_0" index="0" speed="8.33" length="167.12" shape="588.35,235.91 588.36,403.03"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" speed="11.11" length="112.80" shape="593.96,408.69 706.76,408.69"/>
        <lane id="J32_E2_1" index="1" speed="11.11" length="112.80" shape="593.96,411.89 706.76,411.89"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" speed="11.11" length="138.35" shape="579.09,418.15 440.76,415.63"/>
        <lane id="J32_J22_1" index="1" speed="11.11" length="138.35" shape="579.14,414.95 440.82,412.43"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="3">
        <lane id="J32_J31_0" index="0" speed="8.33" length="167.12" shape="585.16,403.03 585.15,235.91"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="3">
        <lane id="J32_J33_0" index="0" speed="8.33" length="182.57" shape="587.53,424.19 573.32,606.20"/>
    </edge>
    <edge id="J33_E3" from="J33" to="E3" priority="1">
        <lane id="J33_E3_0" index="0" speed="13.89" length="112.54" shape="578.60,611.91 691.14,611.91"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="1">
        <lane id="J33_J23_0" index="0" speed="13.89" length="120.93" shape="563.66,614.22 443.60,599.75"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="3">
        <lane id="J33_J32_0" index="0" speed="8.33" length="182.57" shape="570.13,605.95 584.34,423.94"/>
    </edge>
    <edge id="J33_N3" from="J33" to="N3" priority="3">
        <lane id="J33_N3_0" index="0" speed="8.33" length="112.80" shape="572.74,620.71 572.74,733.51"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="2">
        <lane id="N0_J03_0" index="0" speed="13.89" length="112.29" shape="84.10,707.26 84.10,594.97"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="2">
        <lane id="N1_J13_0" index="0" speed="8.33" length="113.08" shape="257.68,733.02 257.68,619.94"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="2">
        <lane id="N2_J23_0" index="0" speed="13.89" length="112.01" shape="428.24,716.87 428.24,604.86"/>
        <lane id="N2_J23_1" index="1" speed="13.89" length="112.01" shape="431.44,716.87 431.44,604.86"/>
    </edge>
    <edge id="N3_J33" from="N3" to="J33" priority="3">
        <lane id="N3_J33_0" index="0" speed="8.33" length="112.80" shape="569.54,733.51 569.54,620.71"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="2">
        <lane id="S0_J00_0" index="0" speed="13.89" length="112.80" shape="88.13,-37.64 88.13,75.16"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="2">
        <lane id="S1_J10_0" index="0" speed="8.33" length="111.98" shape="238.90,-3.12 238.90,108.86"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" speed="13.89" length="112.30" shape="435.64,-3.68 435.64,108.62"/>
        <lane id="S2_J20_1" index="1" speed="13.89" length="112.30" shape="432.44,-3.68 432.44,108.62"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="3">
        <lane id="S3_J30_0" index="0" speed="8.33" length="112.80" shape="604.62,-16.79 604.62,96.01"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="3">
        <lane id="W0_J00_0" index="0" speed="11.11" length="112.79" shape="-33.47,80.76 79.32,80.76"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="1">
        <lane id="W1_J01_0" index="0" speed="11.11" length="112.71" shape="-33.74,244.96 78.97,244.96"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" speed="11.11" length="112.96" shape="-38.49,419.57 74.47,419.57"/>
        <lane id="W2_J02_1" index="1" speed="11.11" length="112.96" shape="-38.49,422.77 74.47,422.77"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="1">
        <lane id="W3_J03_0" index="0" speed="13.89" length="112.72" shape="-34.30,585.66 78.42,585.66"/>
    </edge>

    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGgrrrGGg"/>
        <phase duration="3"  state="rrryyyrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
        <phase duration="25" state="GGgrrrGGgrrr"/>
        <phase duration="3"  state="yyyrrryyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="25" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="723.02" y="103.21" incLanes="J30_E0_0" intLanes="" shape="723.02,103.21 723.02,100.01 723.02,103.21"/>
    <junction id="E1" type="dead_end" x="706.75" y="228.07" incLanes="J31_E1_0" intLanes="" shape="706.75,228.07 706.75,224.87 706.75,228.07"/>
    <junction id="E2" type="dead_end" x="706.76" y="413.49" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="706.76,413.49 706.76,407.09 706.76,413.49"/>
    <junction id="E3" type="dead_end" x="691.14" y="613.51" incLanes="J33_E3_0" intLanes="" shape="691.14,613.51 691.14,610.31 691.14,613.51"/>
    <junction id="J00" type="priority_stop" x="86.53" y="82.36" incLanes="J10_J00_0 S0_J00_0 W0_J00_0 J01_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_12_0 :J00_3_0 :J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_13_0 :J00_9_0 :J00_10_0 :J00_11_0" shape="93.62,87.27 95.05,81.03 92.09,79.83 91.06,78.95 90.32,77.88 89.88,76.61 89.73,75.16 83.33,75.16 82.88,77.38 82.33,78.16 81.55,78.72 80.55,79.05 79.32,79.16 79.32,85.56 81.55,86.09 82.32,86.76 82.88,87.69 83.21,88.90 83.32,90.36 89.72,90.37 90.15,88.25 90.70,87.60 91.46,87.22 92.43,87.11">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J01" type="allway_stop" x="86.26" y="246.56" incLanes="J11_J01_0 J00_J01_0 W1_J01_0 J02_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_11_0" shape="94.77,247.92 93.37,241.68 91.20,241.72 90.44,241.34 89.90,240.68 89.58,239.76 89.47,238.56 83.07,238.55 82.61,241.22 82.04,242.16 81.25,242.83 80.22,243.23 78.97,243.36 78.97,249.76 81.18,250.20 81.95,250.76 82.48,251.54 82.79,252.54 82.87,253.76 89.26,253.93 89.93,251.13 90.71,250.03 91.77,249.13 93.13,248.43">
        <request index="0"  response="000100010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111100110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="0"/>
        <request index="3"  response="100010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="100110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="010000000100" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111100" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="0"/>
        <request index="9"  response="000000100010" foes="000000100010" cont="0"/>
        <request index="10" response="000111100110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J02" type="priority" x="81.51" y="424.37" incLanes="J03_J02_0 J12_J02_0 J12_J02_1 J01_J02_0 W2_J02_0 W2_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_14_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1 :J02_15_0" shape="78.58,434.77 84.97,434.60 85.54,432.18 86.30,431.26 87.39,430.53 88.79,430.00 90.51,429.65 88.86,416.96 86.67,416.80 85.91,416.35 85.38,415.64 85.08,414.69 85.00,413.48 78.60,413.31 78.09,415.90 77.51,416.80 76.71,417.45 75.70,417.84 74.47,417.97 74.47,430.77 76.71,431.21 77.50,431.77 78.07,432.55 78.43,433.55">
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
    <junction id="J03" type="priority" x="85.70" y="587.26" incLanes="N0_J03_0 J13_J03_0 J02_J03_0 W3_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_12_0 :J03_3_0 :J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_13_0 :J03_9_0 :J03_10_0 :J03_11_0" shape="82.50,594.97 88.90,594.97 89.34,592.81 89.89,592.12 90.66,591.68 91.65,591.49 92.86,591.56 93.80,585.23 91.02,584.31 90.04,583.53 89.33,582.53 88.89,581.32 88.71,579.90 82.31,580.06 81.93,582.28 81.39,583.06 80.63,583.62 79.64,583.95 78.42,584.06 78.42,590.46 80.69,590.96 81.48,591.59 82.05,592.46 82.39,593.59">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J10" type="traffic_light" x="237.30" y="116.88" incLanes="J11_J10_0 J20_J10_0 S1_J10_0 J00_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_12_0 :J10_3_0 :J10_4_0 :J10_13_0 :J10_6_0 :J10_7_0 :J10_14_0 :J10_9_0 :J10_10_0 :J10_15_0" shape="234.82,124.65 241.19,124.05 241.43,121.84 241.91,121.06 242.63,120.51 243.60,120.17 244.82,120.06 244.80,113.66 242.41,113.13 241.57,112.47 240.98,111.53 240.62,110.33 240.50,108.86 234.10,108.86 233.67,110.99 233.13,111.64 232.37,112.02 231.39,112.13 230.20,111.97 228.77,118.21 231.91,119.49 233.06,120.46 233.93,121.64 234.52,123.04">
        <request index="0"  response="000000010000" foes="000100010000" cont="0"/>
        <request index="1"  response="111000110000" foes="111100110000" cont="0"/>
        <request index="2"  response="110111110000" foes="110111110000" cont="1"/>
        <request index="3"  response="000000000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000100000100" foes="100110000111" cont="0"/>
        <request index="5"  response="011100000100" foes="111110000110" cont="1"/>
        <request index="6"  response="010000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="110000111000" foes="110000111100" cont="0"/>
        <request index="8"  response="110000110011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000000" foes="000000100010" cont="0"/>
        <request index="10" response="000100000100" foes="000111100110" cont="0"/>
        <request index="11" response="000100111100" foes="000110111110" cont="1"/>
    </junction>
    <junction id="J11" type="allway_stop" x="246.14" y="210.58" incLanes="J21_J11_0 J10_J11_0 J01_J11_0 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0" shape="252.88,215.62 254.47,209.42 251.45,208.15 250.35,207.25 249.52,206.17 248.97,204.92 248.69,203.49 242.31,204.09 241.92,206.44 241.24,207.39 240.24,208.18 238.92,208.81 237.27,209.30 238.68,215.54 240.81,215.49 241.52,215.88 241.99,216.53 242.23,217.45 242.24,218.65 248.62,219.19 249.26,216.76 249.88,216.01 250.68,215.57 251.69,215.44">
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
    <junction id="J12" type="allway_stop" x="229.51" y="405.14" incLanes="J13_J12_0 J22_J12_0 J22_J12_1 J11_J12_0 J02_J12_0 J02_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_6_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_13_0" shape="227.91,416.52 234.24,415.62 234.37,413.43 234.82,412.67 235.52,412.15 236.47,411.84 237.67,411.77 238.02,398.97 235.42,398.46 234.54,397.88 233.94,397.08 233.63,396.08 233.60,394.85 227.22,394.31 226.42,397.01 225.62,398.02 224.56,398.81 223.23,399.37 221.63,399.71 223.28,412.40 225.55,412.63 226.42,413.18 227.10,414.01 227.59,415.12">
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
    <junction id="J13" type="priority" x="259.28" y="613.02" incLanes="N1_J13_0 J23_J13_0 J12_J13_0 J03_J13_0" intLanes=":J13_0_0 :J13_1_0 :J13_12_0 :J13_3_0 :J13_4_0 :J13_5_0 :J13_6_0 :J13_7_0 :J13_13_0 :J13_9_0 :J13_10_0 :J13_11_0" shape="256.08,619.94 262.48,619.94 262.94,617.67 263.51,616.84 264.31,616.21 265.33,615.78 266.59,615.55 266.00,609.18 263.70,608.81 262.83,608.16 262.13,607.20 261.61,605.93 261.27,604.36 254.94,605.26 254.81,607.40 254.37,608.09 253.68,608.52 252.74,608.71 251.55,608.64 250.61,614.97 253.65,615.88 254.71,616.62 255.47,617.54 255.93,618.64">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J20" type="traffic_light" x="430.84" y="116.32" incLanes="J30_J20_0 S2_J20_0 S2_J20_1 J10_J20_0 J21_J20_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_14_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_15_0 :J20_7_0 :J20_8_0 :J20_16_0 :J20_10_0 :J20_11_0 :J20_11_1 :J20_17_0" shape="441.71,118.70 441.23,112.32 439.01,112.04 438.24,111.55 437.68,110.81 437.35,109.84 437.24,108.62 424.44,108.62 423.99,111.13 423.42,112.01 422.62,112.64 421.60,113.02 420.35,113.15 420.37,119.55 422.58,119.99 423.35,120.54 423.89,121.32 424.20,122.32 424.28,123.54 437.08,123.82 437.64,121.13 438.29,120.15 439.19,119.42 440.33,118.94">
        <request index="0"  response="00000000000000" foes="00000000110000" cont="0"/>
        <request index="1"  response="10000001000000" foes="11111001110000" cont="0"/>
        <request index="2"  response="10000101000000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000100000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001100000111" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111100000110" foes="01111100000110" cont="1"/>
        <request index="7"  response="00000000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="10000001000000" foes="11100001111100" cont="0"/>
        <request index="9"  response="10000001000010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000010" foes="00000001000010" cont="0"/>
        <request index="11" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="12" response="00001110000110" foes="00001111000110" cont="0"/>
        <request index="13" response="00001100111110" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J21" type="priority_stop" x="427.78" y="257.32" incLanes="J22_J21_0 J22_J21_1 J31_J21_0 J20_J21_0 J20_J21_1 J11_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_1_1 :J21_14_0 :J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_8_0 :J21_8_1 :J21_15_0 :J21_11_0 :J21_12_0 :J21_13_0" shape="421.48,263.59 434.28,263.39 434.82,261.06 435.52,260.15 436.51,259.41 437.80,258.84 439.37,258.44 438.21,252.15 436.04,252.08 435.28,251.64 434.76,250.93 434.45,249.94 434.37,248.67 421.57,248.40 421.09,250.51 420.54,251.15 419.77,251.51 418.80,251.59 417.61,251.40 416.02,257.60 419.02,258.88 420.08,259.79 420.84,260.88 421.31,262.15">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00001110000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000000000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="430.23" y="410.64" incLanes="J23_J22_0 J23_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_16_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_17_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_18_0 :J22_12_0 :J22_13_0 :J22_13_1 :J22_19_0" shape="423.99,421.35 436.79,421.16 437.20,418.95 437.74,418.18 438.51,417.64 439.51,417.32 440.73,417.23 440.96,404.43 438.49,403.89 437.62,403.25 436.99,402.36 436.60,401.23 436.46,399.86 423.66,400.06 423.25,402.27 422.71,403.03 421.94,403.57 420.95,403.87 419.73,403.95 419.37,416.74 421.91,417.31 422.80,417.96 423.45,418.85 423.84,419.98">
        <request index="0"  response="0000000001100000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1111000011100000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1110011011100000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000000000001000" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000100000001000" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110100000001000" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0110000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1110000011110000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1110000011100110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000100000000000" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000100000001000" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000100001101000" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J23" type="traffic_light" x="433.04" y="596.87" incLanes="N2_J23_0 N2_J23_1 J33_J23_0 J22_J23_0 J22_J23_1 J13_J23_0" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_14_0 :J23_4_0 :J23_5_0 :J23_15_0 :J23_7_0 :J23_8_0 :J23_8_1 :J23_16_0 :J23_11_0 :J23_12_0 :J23_17_0" shape="426.64,604.86 439.44,604.86 439.88,602.70 440.43,601.98 441.21,601.52 442.20,601.31 443.41,601.34 444.18,594.99 441.52,594.19 440.58,593.47 439.90,592.54 439.49,591.41 439.34,590.06 426.54,590.26 426.07,592.52 425.45,593.36 424.58,594.00 423.45,594.44 422.06,594.68 422.66,601.05 424.87,601.31 425.64,601.82 426.20,602.58 426.53,603.60">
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
    <junction id="J30" type="priority" x="603.02" y="103.21" incLanes="E0_J30_0 S3_J30_0 J20_J30_0 J31_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_12_0 :J30_3_0 :J30_4_0 :J30_5_0 :J30_6_0 :J30_7_0 :J30_13_0 :J30_9_0 :J30_10_0 :J30_11_0" shape="610.22,106.41 610.22,100.01 608.00,99.57 607.22,99.01 606.66,98.23 606.33,97.23 606.22,96.01 599.82,96.01 599.27,98.40 598.58,99.28 597.62,99.94 596.38,100.39 594.86,100.62 595.35,107.00 597.51,107.28 598.21,107.77 598.67,108.50 598.87,109.46 598.82,110.67 605.17,111.49 606.02,108.67 606.76,107.68 607.71,106.97 608.86,106.55">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110111110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J31" type="priority_stop" x="586.75" y="228.07" incLanes="J32_J31_0 E1_J31_0 J30_J31_0 J21_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_12_0 :J31_3_0 :J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_13_0 :J31_9_0 :J31_10_0 :J31_11_0" shape="583.55,235.91 589.95,235.91 590.44,233.33 591.06,232.43 591.93,231.79 593.04,231.40 594.39,231.27 594.39,224.87 592.23,224.43 591.52,223.88 591.07,223.11 590.86,222.12 590.91,220.90 584.56,220.08 583.58,223.11 582.69,224.28 581.55,225.20 580.13,225.89 578.46,226.34 579.62,232.64 581.80,232.68 582.57,233.09 583.11,233.77 583.44,234.71">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J32" type="priority_stop" x="586.76" y="413.49" incLanes="E2_J32_0 E2_J32_1 J31_J32_0 J22_J32_0 J22_J32_1 J33_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_14_0 :J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_15_0 :J32_11_0 :J32_12_0 :J32_13_0" shape="593.96,419.89 593.96,407.09 591.74,406.64 590.96,406.08 590.40,405.29 590.07,404.27 589.96,403.03 583.56,403.03 583.09,405.24 582.49,406.01 581.66,406.55 580.59,406.87 579.29,406.95 579.06,419.75 581.24,420.23 581.98,420.80 582.47,421.59 582.73,422.59 582.74,423.81 589.12,424.31 589.82,421.85 590.51,420.99 591.43,420.38 592.58,420.01">
        <request index="0"  response="00000000000000" foes="00010000100000" cont="0"/>
        <request index="1"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="2"  response="00000000000000" foes="11110001100000" cont="0"/>
        <request index="3"  response="00001110000000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="00000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="9"  response="00000000000000" foes="11000001111000" cont="0"/>
        <request index="10" response="00000000000111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011110001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="J33" type="priority_stop" x="571.14" y="613.51" incLanes="N3_J33_0 E3_J33_0 J32_J33_0 J23_J33_0" intLanes=":J33_0_0 :J33_1_0 :J33_12_0 :J33_3_0 :J33_4_0 :J33_5_0 :J33_6_0 :J33_7_0 :J33_13_0 :J33_9_0 :J33_10_0 :J33_11_0" shape="567.94,620.71 574.34,620.71 574.81,618.49 575.40,617.71 576.23,617.15 577.30,616.82 578.60,616.71 578.60,610.31 576.41,609.87 575.68,609.31 575.18,608.54 574.93,607.54 574.91,606.32 568.53,605.82 567.91,608.05 567.30,608.79 566.48,609.26 565.46,609.49 564.24,609.46 563.47,615.81 565.95,616.59 566.82,617.30 567.44,618.23 567.82,619.36">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="N0" type="dead_end" x="85.70" y="707.26" incLanes="J03_N0_0" intLanes="" shape="85.70,707.26 88.90,707.26 85.70,707.26"/>
    <junction id="N1" type="dead_end" x="259.28" y="733.02" incLanes="J13_N1_0" intLanes="" shape="259.28,733.02 262.48,733.02 259.28,733.02"/>
    <junction id="N2" type="dead_end" x="433.04" y="716.87" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="433.04,716.87 439.44,716.87 433.04,716.87"/>
    <junction id="N3" type="dead_end" x="571.14" y="733.51" incLanes="J33_N3_0" intLanes="" shape="571.14,733.51 574.34,733.51 571.14,733.51"/>
    <junction id="S0" type="dead_end" x="86.53" y="-37.64" incLanes="J00_S0_0" intLanes="" shape="86.53,-37.64 83.33,-37.64 86.53,-37.64"/>
    <junction id="S1" type="dead_end" x="237.30" y="-3.12" incLanes="J10_S1_0" intLanes="" shape="237.30,-3.12 234.10,-3.12 237.30,-3.12"/>
    <junction id="S2" type="dead_end" x="430.84" y="-3.68" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="430.84,-3.68 424.44,-3.68 430.84,-3.68"/>
    <junction id="S3" type="dead_end" x="603.02" y="-16.79" incLanes="J30_S3_0" intLanes="" shape="603.02,-16.79 599.82,-16.79 603.02,-16.79"/>
    <junction id="W0" type="dead_end" x="-33.47" y="82.36" incLanes="J00_W0_0" intLanes="" shape="-33.47,82.36 -33.47,85.56 -33.47,82.36"/>
    <junction id="W1" type="dead_end" x="-33.74" y="246.56" incLanes="J01_W1_0" intLanes="" shape="-33.74,246.56 -33.74,249.76 -33.74,246.56"/>
    <junction id="W2" type="dead_end" x="-38.49" y="424.37" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="-38.49,424.37 -38.49,430.77 -38.49,424.37"/>
    <junction id="W3" type="dead_end" x="-34.30" y="587.26" incLanes="J03_W3_0" intLanes="" shape="-34.30,587.26 -34.30,590.46 -34.30,587.26"/>

    <junction id=":J00_12_0" type="internal" x="90.02" y="84.27" incLanes=":J00_2_0 W0_J00_0" intLanes=":J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_10_0 :J00_11_0"/>
    <junction id=":J00_13_0" type="internal" x="83.43" y="81.52" incLanes=":J00_8_0 J10_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_4_0 :J00_5_0 :J00_10_0 :J00_11_0"/>
    <junction id=":J02_14_0" type="internal" x="85.94" y="424.68" incLanes=":J02_6_0 W2_J02_0 W2_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1"/>
    <junction id=":J02_15_0" type="internal" x="78.02" y="423.47" incLanes=":J02_13_0 J12_J02_0 J12_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_8_0 :J02_9_0"/>
    <junction id=":J03_12_0" type="internal" x="84.69" y="590.87" incLanes=":J03_2_0 J02_J03_0" intLanes=":J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_10_0 :J03_11_0"/>
    <junction id=":J03_13_0" type="internal" x="86.53" y="584.06" incLanes=":J03_8_0 N0_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_4_0 :J03_5_0 :J03_10_0 :J03_11_0"/>
    <junction id=":J10_12_0" type="internal" x="236.71" y="120.28" incLanes=":J10_2_0 S1_J10_0" intLanes=":J10_4_0 :J10_5_0 :J10_6_0 :J10_7_0 :J10_10_0 :J10_11_0"/>
    <junction id=":J10_13_0" type="internal" x="240.54" y="117.69" incLanes=":J10_5_0 J00_J10_0" intLanes=":J10_1_0 :J10_2_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0"/>
    <junction id=":J10_14_0" type="internal" x="238.29" y="113.11" incLanes=":J10_8_0 J11_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_5_0 :J10_10_0 :J10_11_0"/>
    <junction id=":J10_15_0" type="internal" x="233.81" y="114.97" incLanes=":J10_11_0 J20_J10_0" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_7_0 :J10_8_0"/>
    <junction id=":J13_12_0" type="internal" x="258.21" y="616.22" incLanes=":J13_2_0 J12_J13_0" intLanes=":J13_4_0 :J13_5_0 :J13_6_0 :J13_7_0 :J13_10_0 :J13_11_0"/>
    <junction id=":J13_13_0" type="internal" x="259.64" y="609.11" incLanes=":J13_8_0 N1_J13_0" intLanes=":J13_0_0 :J13_1_0 :J13_4_0 :J13_5_0 :J13_10_0 :J13_11_0"/>
    <junction id=":J20_14_0" type="internal" x="435.57" y="116.69" incLanes=":J20_2_0 J10_J20_0" intLanes=":J20_4_0 :J20_4_1 :J20_6_0 :J20_7_0 :J20_8_0 :J20_11_0 :J20_11_1 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="431.71" y="112.54" incLanes=":J20_6_0 J21_J20_0 J21_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_11_0 :J20_11_1"/>
    <junction id=":J20_16_0" type="internal" x="425.30" y="115.26" incLanes=":J20_9_0 J30_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_4_0 :J20_4_1 :J20_6_0 :J20_11_0 :J20_11_1 :J20_13_0"/>
    <junction id=":J20_17_0" type="internal" x="429.84" y="120.12" incLanes=":J20_13_0 S2_J20_0 S2_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_8_0 :J20_9_0"/>
    <junction id=":J21_14_0" type="internal" x="426.97" y="260.20" incLanes=":J21_3_0 J20_J21_0 J20_J21_1" intLanes=":J21_5_0 :J21_6_0 :J21_7_0 :J21_8_0 :J21_8_1 :J21_12_0 :J21_13_0"/>
    <junction id=":J21_15_0" type="internal" x="428.83" y="252.24" incLanes=":J21_10_0 J22_J21_0 J22_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_1_1 :J21_5_0 :J21_6_0 :J21_12_0 :J21_13_0"/>
    <junction id=":J22_16_0" type="internal" x="429.42" y="416.34" incLanes=":J22_3_0 J21_J22_0 J21_J22_1" intLanes=":J22_5_0 :J22_5_1 :J22_7_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_13_0 :J22_13_1 :J22_15_0"/>
    <junction id=":J22_17_0" type="internal" x="435.71" y="411.61" incLanes=":J22_7_0 J12_J22_0 J12_J22_1" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_9_0 :J22_9_1 :J22_11_0 :J22_12_0 :J22_13_0 :J22_13_1"/>
    <junction id=":J22_18_0" type="internal" x="431.03" y="404.90" incLanes=":J22_11_0 J23_J22_0 J23_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_5_0 :J22_5_1 :J22_7_0 :J22_13_0 :J22_13_1 :J22_15_0"/>
    <junction id=":J22_19_0" type="internal" x="424.44" y="409.57" incLanes=":J22_15_0 J32_J22_0 J32_J22_1" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_9_0 :J22_9_1 :J22_11_0"/>
    <junction id=":J23_14_0" type="internal" x="432.13" y="601.17" incLanes=":J23_3_0 J22_J23_0 J22_J23_1" intLanes=":J23_5_0 :J23_6_0 :J23_7_0 :J23_8_0 :J23_8_1 :J23_12_0 :J23_13_0"/>
    <junction id=":J23_15_0" type="internal" x="438.62" y="598.68" incLanes=":J23_6_0 J13_J23_0" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_8_0 :J23_8_1 :J23_10_0 :J23_11_0 :J23_12_0"/>
    <junction id=":J23_16_0" type="internal" x="433.87" y="593.62" incLanes=":J23_10_0 N2_J23_0 N2_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_5_0 :J23_6_0 :J23_12_0 :J23_13_0"/>
    <junction id=":J23_17_0" type="internal" x="428.43" y="596.67" incLanes=":J23_13_0 J33_J23_0" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_4_0 :J23_5_0 :J23_8_0 :J23_8_1 :J23_10_0"/>
    <junction id=":J30_12_0" type="internal" x="606.47" y="104.27" incLanes=":J30_2_0 J20_J30_0" intLanes=":J30_4_0 :J30_5_0 :J30_6_0 :J30_7_0 :J30_10_0 :J30_11_0"/>
    <junction id=":J30_13_0" type="internal" x="599.50" y="102.66" incLanes=":J30_8_0 E0_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_4_0 :J30_5_0 :J30_10_0 :J30_11_0"/>
    <junction id=":J31_12_0" type="internal" x="585.87" y="231.53" incLanes=":J31_2_0 J30_J31_0" intLanes=":J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J31_13_0" type="internal" x="588.21" y="224.71" incLanes=":J31_8_0 J32_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_5_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J32_14_0" type="internal" x="590.27" y="414.37" incLanes=":J32_3_0 J22_J32_0 J22_J32_1" intLanes=":J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_12_0 :J32_13_0"/>
    <junction id=":J32_15_0" type="internal" x="582.78" y="412.50" incLanes=":J32_10_0 E2_J32_0 E2_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_5_0 :J32_6_0 :J32_12_0 :J32_13_0"/>
    <junction id=":J33_12_0" type="internal" x="570.34" y="616.48" incLanes=":J33_2_0 J32_J33_0" intLanes=":J33_4_0 :J33_5_0 :J33_6_0 :J33_7_0 :J33_10_0 :J33_11_0"/>
    <junction id=":J33_13_0" type="internal" x="572.47" y="609.99" incLanes=":J33_8_0 N3_J33_0" intLanes=":J33_0_0 :J33_1_0 :J33_4_0 :J33_5_0 :J33_10_0 :J33_11_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_0_0" dir="r" state="M"/>
    <connection from="E0_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_1_0" dir="s" state="M"/>
    <connection from="E0_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_2_0" dir="l" state="m"/>
    <connection from="E1_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_3_0" dir="r" state="s"/>
    <connection from="E1_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_4_0" dir="s" state="s"/>
    <connection from="E1_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_5_0" dir="l" state="s"/>
    <connection from="E2_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_0_0" dir="r" state="M"/>
    <connection from="E2_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_1_0" dir="s" state="M"/>
    <connection from="E2_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_1_1" dir="s" state="M"/>
    <connection from="E2_J32" to="J32_J31" fromLane="1" toLane="0" via=":J32_3_0" dir="l" state="m"/>
    <connection from="E3_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_3_0" dir="r" state="s"/>
    <connection from="E3_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_4_0" dir="s" state="s"/>
    <connection from="E3_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_5_0" dir="l" state="s"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_3_0" dir="r" state="w"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_4_0" dir="s" state="w"/>
    <connection from="J00_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_5_0" dir="l" state="w"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_9_0" tl="J10" linkIndex="9" dir="r" state="O"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_10_0" tl="J10" linkIndex="10" dir="s" state="O"/>
    <connection from="J00_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_9_0" dir="r" state="s"/>
    <connection from="J01_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_10_0" dir="s" state="s"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_11_0" dir="l" state="s"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_7_0" dir="r" state="m"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_8_0" dir="s" state="m"/>
    <connection from="J01_J02" to="J02_W2" fromLane="0" toLane="1" via=":J02_9_0" dir="l" state="m"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_6_0" dir="r" state="w"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_7_0" dir="s" state="w"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_8_0" dir="l" state="w"/>
    <connection from="J02_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_9_0" dir="r" state="w"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_10_0" dir="s" state="w"/>
    <connection from="J02_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_11_0" dir="l" state="w"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_6_0" dir="r" state="M"/>
    <connection from="J02_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_7_0" dir="s" state="M"/>
    <connection from="J02_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_8_0" dir="l" state="m"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_10_0" dir="r" state="w"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_11_0" dir="s" state="w"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_11_1" dir="s" state="w"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="0" via=":J12_13_0" dir="l" state="w"/>
    <connection from="J03_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_0_0" dir="r" state="m"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_1_0" dir="s" state="m"/>
    <connection from="J03_J02" to="J02_J12" fromLane="0" toLane="1" via=":J02_2_0" dir="l" state="m"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_9_0" dir="r" state="m"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_10_0" dir="s" state="m"/>
    <connection from="J03_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_11_0" dir="l" state="m"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_0_0" dir="r" state="M"/>
    <connection from="J10_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_1_0" dir="s" state="M"/>
    <connection from="J10_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_2_0" dir="l" state="m"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_3_0" dir="r" state="w"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_4_0" dir="s" state="w"/>
    <connection from="J10_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_5_0" dir="l" state="w"/>
    <connection from="J10_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_7_0" tl="J20" linkIndex="7" dir="r" state="O"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_8_0" tl="J20" linkIndex="8" dir="s" state="O"/>
    <connection from="J10_J20" to="J20_J21" fromLane="0" toLane="1" via=":J20_9_0" tl="J20" linkIndex="9" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_0_0" dir="r" state="w"/>
    <connection from="J11_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_1_0" dir="s" state="w"/>
    <connection from="J11_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_2_0" dir="l" state="w"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_2_0" tl="J10" linkIndex="2" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_7_0" dir="r" state="w"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_8_0" dir="s" state="w"/>
    <connection from="J11_J12" to="J12_J02" fromLane="0" toLane="1" via=":J12_9_0" dir="l" state="w"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_11_0" dir="r" state="s"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_12_0" dir="s" state="s"/>
    <connection from="J11_J21" to="J21_J22" fromLane="0" toLane="1" via=":J21_13_0" dir="l" state="s"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_3_0" dir="r" state="M"/>
    <connection from="J12_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_4_0" dir="s" state="M"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_1" dir="s" state="M"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="0" via=":J02_6_0" dir="l" state="m"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_9_0" dir="r" state="w"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_10_0" dir="s" state="w"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_11_0" dir="l" state="w"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_6_0" dir="r" state="M"/>
    <connection from="J12_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_7_0" dir="s" state="M"/>
    <connection from="J12_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_8_0" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_12_0" tl="J22" linkIndex="12" dir="r" state="O"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_13_0" tl="J22" linkIndex="13" dir="s" state="O"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_13_1" tl="J22" linkIndex="14" dir="s" state="O"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_15_0" tl="J22" linkIndex="15" dir="l" state="o"/>
    <connection from="J13_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_3_0" dir="r" state="m"/>
    <connection from="J13_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_4_0" dir="s" state="m"/>
    <connection from="J13_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_5_0" dir="l" state="m"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_0_0" dir="r" state="w"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_1_0" dir="s" state="w"/>
    <connection from="J13_J12" to="J12_J22" fromLane="0" toLane="1" via=":J12_2_0" dir="l" state="w"/>
    <connection from="J13_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_11_0" tl="J23" linkIndex="11" dir="r" state="o"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_12_0" tl="J23" linkIndex="12" dir="s" state="o"/>
    <connection from="J13_J23" to="J23_N2" fromLane="0" toLane="1" via=":J23_13_0" tl="J23" linkIndex="13" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_3_0" tl="J10" linkIndex="3" dir="r" state="O"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_4_0" tl="J10" linkIndex="4" dir="s" state="O"/>
    <connection from="J20_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_5_0" tl="J10" linkIndex="5" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_7_0" dir="r" state="M"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_8_0" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_8_1" dir="s" state="M"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="0" via=":J21_10_0" dir="l" state="m"/>
    <connection from="J20_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_6_0" dir="r" state="M"/>
    <connection from="J20_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_7_0" dir="s" state="M"/>
    <connection from="J20_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_8_0" dir="l" state="m"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_0_0" dir="r" state="w"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_1_0" dir="s" state="w"/>
    <connection from="J21_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_2_0" dir="l" state="w"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_10_0" tl="J20" linkIndex="10" dir="r" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_11_0" tl="J20" linkIndex="11" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_11_1" tl="J20" linkIndex="12" dir="s" state="o"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="0" via=":J20_13_0" tl="J20" linkIndex="13" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_8_0" tl="J22" linkIndex="8" dir="r" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_9_0" tl="J22" linkIndex="9" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_9_1" tl="J22" linkIndex="10" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_11_0" tl="J22" linkIndex="11" dir="l" state="o"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_9_0" dir="r" state="s"/>
    <connection from="J21_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_10_0" dir="s" state="s"/>
    <connection from="J21_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_11_0" dir="l" state="s"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_3_0" dir="r" state="w"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_4_0" dir="s" state="w"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_4_1" dir="s" state="w"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="0" via=":J12_6_0" dir="l" state="w"/>
    <connection from="J22_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_0_0" dir="r" state="M"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_1_0" dir="s" state="M"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_1_1" dir="s" state="M"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="0" via=":J21_3_0" dir="l" state="m"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_7_0" tl="J23" linkIndex="7" dir="r" state="O"/>
    <connection from="J22_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_8_0" tl="J23" linkIndex="8" dir="s" state="O"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_8_1" tl="J23" linkIndex="9" dir="s" state="O"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="0" via=":J23_10_0" tl="J23" linkIndex="10" dir="l" state="o"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_7_0" dir="r" state="M"/>
    <connection from="J22_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_8_0" dir="s" state="M"/>
    <connection from="J22_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_8_1" dir="s" state="M"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="0" via=":J32_10_0" dir="l" state="m"/>
    <connection from="J23_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_3_0" dir="r" state="m"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_4_0" dir="s" state="m"/>
    <connection from="J23_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_5_0" dir="l" state="m"/>
    <connection from="J23_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="o"/>
    <connection from="J23_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="o"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_1_1" tl="J22" linkIndex="2" dir="s" state="o"/>
    <connection from="J23_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_3_0" tl="J22" linkIndex="3" dir="l" state="o"/>
    <connection from="J23_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_9_0" dir="r" state="s"/>
    <connection from="J23_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_10_0" dir="s" state="s"/>
    <connection from="J23_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_11_0" dir="l" state="s"/>
    <connection from="J30_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="O"/>
    <connection from="J30_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="O"/>
    <connection from="J30_J20" to="J20_S2" fromLane="0" toLane="1" via=":J20_2_0" tl="J20" linkIndex="2" dir="l" state="o"/>
    <connection from="J30_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_6_0" dir="r" state="M"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_7_0" dir="s" state="M"/>
    <connection from="J30_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_8_0" dir="l" state="m"/>
    <connection from="J31_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_4_0" dir="r" state="s"/>
    <connection from="J31_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_5_0" dir="s" state="s"/>
    <connection from="J31_J21" to="J21_J20" fromLane="0" toLane="1" via=":J21_6_0" dir="l" state="s"/>
    <connection from="J31_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_9_0" dir="r" state="m"/>
    <connection from="J31_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_10_0" dir="s" state="m"/>
    <connection from="J31_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_11_0" dir="l" state="m"/>
    <connection from="J31_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_4_0" dir="r" state="s"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_5_0" dir="s" state="s"/>
    <connection from="J31_J32" to="J32_J22" fromLane="0" toLane="1" via=":J32_6_0" dir="l" state="s"/>
    <connection from="J32_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_4_0" tl="J22" linkIndex="4" dir="r" state="O"/>
    <connection from="J32_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_5_0" tl="J22" linkIndex="5" dir="s" state="O"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_5_1" tl="J22" linkIndex="6" dir="s" state="O"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_7_0" tl="J22" linkIndex="7" dir="l" state="o"/>
    <connection from="J32_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_0_0" dir="r" state="M"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_1_0" dir="s" state="M"/>
    <connection from="J32_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_2_0" dir="l" state="m"/>
    <connection from="J32_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_6_0" dir="r" state="M"/>
    <connection from="J32_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_7_0" dir="s" state="M"/>
    <connection from="J32_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_8_0" dir="l" state="m"/>
    <connection from="J33_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_4_0" tl="J23" linkIndex="4" dir="r" state="o"/>
    <connection from="J33_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_5_0" tl="J23" linkIndex="5" dir="s" state="o"/>
    <connection from="J33_J23" to="J23_J22" fromLane="0" toLane="1" via=":J23_6_0" tl="J23" linkIndex="6" dir="l" state="o"/>
    <connection from="J33_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_11_0" dir="r" state="s"/>
    <connection from="J33_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_12_0" dir="s" state="s"/>
    <connection from="J33_J32" to="J32_E2" fromLane="0" toLane="1" via=":J32_13_0" dir="l" state="s"/>
    <connection from="N0_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_0_0" dir="r" state="M"/>
    <connection from="N0_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_1_0" dir="s" state="M"/>
    <connection from="N0_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_2_0" dir="l" state="m"/>
    <connection from="N1_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_0_0" dir="r" state="M"/>
    <connection from="N1_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_1_0" dir="s" state="M"/>
    <connection from="N1_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_2_0" dir="l" state="m"/>
    <connection from="N2_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="O"/>
    <connection from="N2_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="O"/>
    <connection from="N2_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_1_1" tl="J23" linkIndex="2" dir="s" state="O"/>
    <connection from="N2_J23" to="J23_J33" fromLane="1" toLane="0" via=":J23_3_0" tl="J23" linkIndex="3" dir="l" state="o"/>
    <connection from="N3_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_0_0" dir="r" state="M"/>
    <connection from="N3_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_1_0" dir="s" state="M"/>
    <connection from="N3_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_2_0" dir="l" state="m"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_3_0" dir="r" state="s"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_4_0" dir="s" state="s"/>
    <connection from="S0_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_5_0" dir="l" state="s"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_6_0" tl="J10" linkIndex="6" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_7_0" tl="J10" linkIndex="7" dir="s" state="o"/>
    <connection from="S1_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_8_0" tl="J10" linkIndex="8" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_3_0" tl="J20" linkIndex="3" dir="r" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_4_0" tl="J20" linkIndex="4" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_4_1" tl="J20" linkIndex="5" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="0" via=":J20_6_0" tl="J20" linkIndex="6" dir="l" state="o"/>
    <connection from="S3_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_3_0" dir="r" state="m"/>
    <connection from="S3_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_4_0" dir="s" state="m"/>
    <connection from="S3_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_5_0" dir="l" state="m"/>
    <connection from="W0_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_6_0" dir="r" state="M"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_7_0" dir="s" state="M"/>
    <connection from="W0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_8_0" dir="l" state="m"/>
    <connection from="W1_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_6_0" dir="r" state="w"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_7_0" dir="s" state="w"/>
    <connection from="W1_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_8_0" dir="l" state="w"/>
    <connection from="W2_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_10_0" dir="r" state="M"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_11_0" dir="s" state="M"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_11_1" dir="s" state="M"/>
    <connection from="W2_J02" to="J02_J03" fromLane="1" toLane="0" via=":J02_13_0" dir="l" state="m"/>
    <connection from="W3_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_9_0" dir="r" state="m"/>
    <connection from="W3_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_10_0" dir="s" state="m"/>
    <connection from="W3_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_11_0" dir="l" state="m"/>

    <connection from=":J00_0" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_S0" fromLane="0" toLane="0" via=":J00_12_0" dir="l" state="m"/>
    <connection from=":J00_12" to="J00_S0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_3" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_4" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_W0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_6" to="J00_S0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_7" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_8" to="J00_J01" fromLane="0" toLane="0" via=":J00_13_0" dir="l" state="m"/>
    <connection from=":J00_13" to="J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_9" to="J00_W0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_10" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_6" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_7" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_9" to="J01_W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_10" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_4" to="J02_W2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_6" to="J02_J01" fromLane="0" toLane="0" via=":J02_14_0" dir="l" state="m"/>
    <connection from=":J02_14" to="J02_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_7" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_8" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_9" to="J02_W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_10" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_13" to="J02_J03" fromLane="0" toLane="0" via=":J02_15_0" dir="l" state="m"/>
    <connection from=":J02_15" to="J02_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="0" via=":J03_12_0" dir="l" state="m"/>
    <connection from=":J03_12" to="J03_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_6" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_7" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_8" to="J03_W3" fromLane="0" toLane="0" via=":J03_13_0" dir="l" state="m"/>
    <connection from=":J03_13" to="J03_W3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_9" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_10" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_N0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_J20" fromLane="0" toLane="0" via=":J10_12_0" dir="l" state="m"/>
    <connection from=":J10_12" to="J10_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_3" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_4" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_S1" fromLane="0" toLane="0" via=":J10_13_0" dir="l" state="m"/>
    <connection from=":J10_13" to="J10_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_6" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_7" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_8" to="J10_J00" fromLane="0" toLane="0" via=":J10_14_0" dir="l" state="m"/>
    <connection from=":J10_14" to="J10_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_9" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_10" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J11" fromLane="0" toLane="0" via=":J10_15_0" dir="l" state="m"/>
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
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_4" to="J12_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_9" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_10" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="0" via=":J13_12_0" dir="l" state="m"/>
    <connection from=":J13_12" to="J13_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_5" to="J13_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_6" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_7" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_8" to="J13_J03" fromLane="0" toLane="0" via=":J13_13_0" dir="l" state="m"/>
    <connection from=":J13_13" to="J13_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_9" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_10" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_2" to="J20_S2" fromLane="0" toLane="1" via=":J20_14_0" dir="l" state="m"/>
    <connection from=":J20_14" to="J20_S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_3" to="J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_J10" fromLane="0" toLane="0" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_9" to="J20_J21" fromLane="0" toLane="1" via=":J20_16_0" dir="l" state="m"/>
    <connection from=":J20_16" to="J20_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_10" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_11" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J30" fromLane="0" toLane="0" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_J30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_1" to="J21_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_3" to="J21_J31" fromLane="0" toLane="0" via=":J21_14_0" dir="l" state="m"/>
    <connection from=":J21_14" to="J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_4" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_5" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_6" to="J21_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_7" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_10" to="J21_J11" fromLane="0" toLane="0" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_11" to="J21_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_12" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_1" to="J22_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_3" to="J22_J32" fromLane="0" toLane="1" via=":J22_16_0" dir="l" state="m"/>
    <connection from=":J22_16" to="J22_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_4" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_5" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_7" to="J22_J21" fromLane="0" toLane="1" via=":J22_17_0" dir="l" state="m"/>
    <connection from=":J22_17" to="J22_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_8" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_9" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_9" to="J22_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_11" to="J22_J12" fromLane="0" toLane="1" via=":J22_18_0" dir="l" state="m"/>
    <connection from=":J22_18" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_12" to="J22_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_13" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_13" to="J22_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_15" to="J22_J23" fromLane="0" toLane="1" via=":J22_19_0" dir="l" state="m"/>
    <connection from=":J22_19" to="J22_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_1" to="J23_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_3" to="J23_J33" fromLane="0" toLane="0" via=":J23_14_0" dir="l" state="m"/>
    <connection from=":J23_14" to="J23_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_4" to="J23_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_5" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_6" to="J23_J22" fromLane="0" toLane="1" via=":J23_15_0" dir="l" state="m"/>
    <connection from=":J23_15" to="J23_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_7" to="J23_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_8" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_8" to="J23_N2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_10" to="J23_J13" fromLane="0" toLane="0" via=":J23_16_0" dir="l" state="m"/>
    <connection from=":J23_16" to="J23_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_11" to="J23_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_12" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_13" to="J23_N2" fromLane="0" toLane="1" via=":J23_17_0" dir="l" state="m"/>
    <connection from=":J23_17" to="J23_N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_2" to="J30_S3" fromLane="0" toLane="0" via=":J30_12_0" dir="l" state="m"/>
    <connection from=":J30_12" to="J30_S3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_3" to="J30_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_4" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_5" to="J30_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_6" to="J30_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_7" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="0" toLane="0" via=":J30_13_0" dir="l" state="m"/>
    <connection from=":J30_13" to="J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_9" to="J30_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_10" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_0" to="J31_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_1" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_E1" fromLane="0" toLane="0" via=":J31_12_0" dir="l" state="m"/>
    <connection from=":J31_12" to="J31_E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_3" to="J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_4" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_5" to="J31_J30" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_6" to="J31_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_7" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_8" to="J31_J21" fromLane="0" toLane="0" via=":J31_13_0" dir="l" state="m"/>
    <connection from=":J31_13" to="J31_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_9" to="J31_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_10" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_1" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_1" to="J32_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_3" to="J32_J31" fromLane="0" toLane="0" via=":J32_14_0" dir="l" state="m"/>
    <connection from=":J32_14" to="J32_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_4" to="J32_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_5" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_6" to="J32_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_7" to="J32_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_8" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_10" to="J32_J33" fromLane="0" toLane="0" via=":J32_15_0" dir="l" state="m"/>
    <connection from=":J32_15" to="J32_J33" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_11" to="J32_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_12" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_0" to="J33_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_2" to="J33_E3" fromLane="0" toLane="0" via=":J33_12_0" dir="l" state="m"/>
    <connection from=":J33_12" to="J33_E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_3" to="J33_N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_4" to="J33_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_5" to="J33_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_6" to="J33_E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_7" to="J33_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_8" to="J33_J23" fromLane="0" toLane="0" via=":J33_13_0" dir="l" state="m"/>
    <connection from=":J33_13" to="J33_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_9" to="J33_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_10" to="J33_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_11" to="J33_N3" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
