<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=7aa7b9a286d27848a3be8d0663857e3149f3fe57ff71812b61b0991645fe1d12 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="-26.26,-36.89,571.32,669.95" origBoundary="-26.26,-36.89,571.32,669.95" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="7.38" length="10.52" shape="93.80,99.64 93.00,96.95 91.52,95.04 89.36,93.88 86.54,93.50"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="13.89" length="21.53" shape="93.80,99.64 93.22,94.91 92.69,88.93 92.29,82.95 92.14,78.19"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="8.48" length="17.53" shape="93.80,99.64 93.57,94.16 94.81,90.20 97.50,87.75 101.66,86.82"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="6.27" length="9.04" shape="101.88,93.22 99.40,93.67 97.75,94.80 96.94,96.63 96.97,99.15"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="8.33" length="15.29" shape="101.88,93.22 86.54,93.50"/>
        <lane id=":J00_4_1" index="1" speed="8.33" length="15.29" shape="101.77,90.02 86.54,90.30"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="8.71" length="17.46" shape="101.77,90.02 97.56,89.41 94.55,87.23 92.74,83.49 92.14,78.19"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="6.57" length="9.48" shape="95.34,78.19 95.73,80.65 96.89,82.37 98.83,83.37 101.55,83.63"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="13.89" length="21.04" shape="95.34,78.19 95.49,82.88 95.87,88.69 96.39,94.50 96.97,99.15"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="8.70" length="16.95" shape="95.34,78.19 94.79,83.49 93.14,87.27 90.39,89.54 86.54,90.30"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="6.54" length="9.12" shape="86.54,83.90 88.99,83.54 90.74,82.47 91.79,80.69 92.14,78.19"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="8.33" length="15.07" shape="86.54,83.90 101.55,83.63"/>
        <lane id=":J00_11_1" index="1" speed="8.33" length="15.07" shape="86.54,87.10 101.66,86.82"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="9.36" length="17.52" shape="86.54,87.10 90.41,87.85 93.43,90.11 95.62,93.88 96.97,99.15"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="8.10" length="11.50" shape="123.75,233.69 120.65,234.67 118.36,236.25 116.89,238.42 116.22,241.19"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="16.26" shape="123.75,233.69 118.92,234.59 115.58,235.04 112.21,235.19 107.30,235.20"/>
        <lane id=":J01_1_1" index="1" speed="11.11" length="16.26" shape="123.14,230.55 118.49,231.42 115.27,231.84 112.03,231.99 107.30,232.00"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="8.69" length="3.80" shape="123.14,230.55 119.34,230.53"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" speed="8.69" length="13.64" shape="119.34,230.53 119.11,230.53 115.95,228.73 113.67,225.16 112.27,219.80"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="6.53" length="9.39" shape="115.44,219.32 116.19,221.89 117.52,223.57 119.43,224.36 121.92,224.27"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="13.89" length="21.91" shape="115.44,219.32 115.94,224.12 116.27,230.24 116.38,236.36 116.22,241.19"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="8.44" length="6.41" shape="115.44,219.32 115.66,224.87 115.40,225.68"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" speed="8.44" length="11.34" shape="115.40,225.68 114.38,228.83 111.59,231.21 107.30,232.00"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="6.20" length="9.05" shape="107.30,225.60 109.81,225.24 111.47,224.15 112.30,222.34 112.27,219.80"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="11.11" length="15.03" shape="107.30,225.60 111.67,225.59 114.66,225.46 117.63,225.07 121.92,224.27"/>
        <lane id=":J01_8_1" index="1" speed="11.11" length="15.03" shape="107.30,228.80 111.85,228.79 114.97,228.65 118.06,228.24 122.53,227.41"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="8.62" length="3.97" shape="107.30,228.80 111.20,229.50"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" speed="8.62" length="13.72" shape="111.20,229.50 111.59,229.57 114.51,231.90 116.05,235.77 116.22,241.19"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="6.45" length="9.42" shape="113.03,240.92 112.85,238.42 111.84,236.63 109.99,235.56 107.30,235.20"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="13.89" length="21.16" shape="113.03,240.92 113.20,236.21 113.09,230.35 112.77,224.49 112.27,219.80"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="9.96" length="4.80" shape="113.03,240.92 113.90,236.19"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" speed="9.96" length="13.03" shape="113.90,236.19 114.00,235.63 115.90,231.61 118.75,228.87 122.53,227.41"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.55" length="9.03" shape="103.67,365.56 103.28,363.12 102.20,361.38 100.44,360.34 98.00,359.99"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="13.89" length="21.78" shape="103.67,365.56 103.69,360.75 103.85,354.67 104.11,348.59 104.42,343.79"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="9.44" length="18.28" shape="103.67,365.56 104.20,360.33 106.02,356.38 109.12,353.73 113.51,352.37"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="7.51" length="11.23" shape="114.42,358.70 111.07,359.54 108.70,360.95 107.30,362.93 106.87,365.49"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="11.11" length="16.27" shape="114.42,358.70 109.57,359.39 106.24,359.78 102.89,359.95 98.00,359.99"/>
        <lane id=":J02_4_1" index="1" speed="11.11" length="16.27" shape="113.96,355.53 109.25,356.21 106.01,356.59 102.75,356.75 98.00,356.79"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="8.35" length="18.21" shape="113.96,355.53 109.37,355.37 106.25,353.36 104.60,349.50 104.42,343.79"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="6.07" length="9.07" shape="107.61,344.06 107.76,346.63 108.72,348.34 110.48,349.20 113.05,349.20"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="13.89" length="21.45" shape="107.61,344.06 107.30,348.81 107.05,354.77 106.89,360.74 106.87,365.49"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="9.16" length="17.70" shape="107.61,344.06 106.61,349.63 104.67,353.61 101.80,355.99 98.00,356.79"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="7.12" length="10.31" shape="98.00,350.39 100.60,349.98 102.54,348.74 103.81,346.68 104.42,343.79"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="11.11" length="15.36" shape="98.00,350.39 102.48,350.35 105.55,350.20 108.61,349.84 113.05,349.20"/>
        <lane id=":J02_11_1" index="1" speed="11.11" length="15.36" shape="98.00,353.59 102.62,353.55 105.78,353.39 108.93,353.02 113.51,352.37"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="8.71" length="16.74" shape="98.00,353.59 101.79,354.33 104.54,356.57 106.23,360.29 106.87,365.49"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.59" length="9.30" shape="106.47,518.45 106.11,515.91 105.04,514.10 103.25,513.01 100.74,512.65"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="13.89" length="21.04" shape="106.47,518.45 106.26,497.42"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="8.57" length="5.38" shape="106.47,518.45 107.05,513.11"/>
    </edge>
    <edge id=":J03_14" function="internal">
        <lane id=":J03_14_0" index="0" speed="8.57" length="11.81" shape="107.05,513.11 108.79,509.37 111.69,507.23 115.74,506.71"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="6.38" length="9.04" shape="115.36,513.10 112.87,513.30 111.09,514.27 110.03,515.98 109.67,518.45"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="11.11" length="14.72" shape="115.36,513.10 100.74,512.65"/>
        <lane id=":J03_4_1" index="1" speed="11.11" length="14.72" shape="115.55,509.90 100.74,509.45"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="9.06" length="3.41" shape="115.55,509.90 112.24,509.08"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" speed="9.06" length="13.95" shape="112.24,509.08 111.58,508.92 108.70,506.51 106.93,502.68 106.26,497.42"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="7.01" length="10.01" shape="109.46,497.36 109.91,499.91 111.14,501.78 113.15,502.99 115.94,503.52"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="13.89" length="21.10" shape="109.46,497.36 109.67,518.45"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="8.64" length="5.69" shape="109.46,497.36 109.01,502.65 108.86,503.00"/>
    </edge>
    <edge id=":J03_16" function="internal">
        <lane id=":J03_16_0" index="0" speed="8.64" length="11.27" shape="108.86,503.00 107.40,506.43 104.65,508.69 100.74,509.45"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" speed="6.46" length="9.03" shape="100.74,503.05 103.20,502.70 104.94,501.64 105.96,499.88 106.26,497.42"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="11.11" length="15.10" shape="100.74,503.05 115.94,503.52"/>
        <lane id=":J03_11_1" index="1" speed="11.11" length="15.10" shape="100.74,506.25 115.74,506.71"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" speed="8.74" length="3.98" shape="100.74,506.25 104.65,507.01"/>
    </edge>
    <edge id=":J03_17" function="internal">
        <lane id=":J03_17_0" index="0" speed="8.74" length="13.14" shape="104.65,507.01 107.44,509.30 109.11,513.11 109.67,518.45"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="7.77" length="11.66" shape="255.82,95.45 254.78,92.18 253.15,89.87 250.95,88.53 248.16,88.15"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="8.33" length="22.79" shape="255.82,95.45 255.02,90.55 254.23,84.17 253.61,77.77 253.37,72.82"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="8.20" length="6.52" shape="255.82,95.45 255.32,89.31 255.44,88.97"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="8.20" length="12.93" shape="255.44,88.97 256.73,85.28 260.03,83.35 265.22,83.52"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="5.82" length="9.14" shape="263.97,89.80 261.31,89.64 259.58,90.43 258.80,92.15 258.96,94.82"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="8.33" length="16.34" shape="263.97,89.80 259.33,88.85 256.12,88.29 252.89,88.07 248.16,88.15"/>
        <lane id=":J10_4_1" index="1" speed="8.33" length="16.34" shape="264.60,86.66 259.74,85.67 256.38,85.09 253.00,84.87 248.05,84.95"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="8.33" length="19.56" shape="264.60,86.66 259.69,84.96 256.18,82.08 254.07,78.03 253.37,72.82"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="8.28" length="12.99" shape="256.57,72.82 257.15,75.43 258.89,77.57 261.79,79.22 265.85,80.38"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="8.33" length="22.15" shape="256.57,72.82 256.80,77.68 257.39,83.86 258.17,90.02 258.96,94.82"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="8.33" length="4.68" shape="256.57,72.82 256.09,77.48"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="8.33" length="11.98" shape="256.09,77.48 256.04,78.01 254.44,81.77 251.78,84.08 248.05,84.95"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="6.59" length="9.03" shape="247.83,78.55 250.25,78.12 251.98,77.02 253.02,75.26 253.37,72.82"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="8.33" length="17.82" shape="247.83,78.55 253.21,78.46 256.90,78.69 260.56,79.31 265.85,80.38"/>
        <lane id=":J10_11_1" index="1" speed="8.33" length="17.82" shape="247.94,81.75 253.10,81.66 256.64,81.89 260.15,82.49 265.22,83.52"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="8.33" length="18.65" shape="247.94,81.75 251.75,82.46 254.86,84.88 257.26,89.00 258.96,94.82"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.84" length="9.85" shape="285.25,203.62 282.81,204.02 281.04,205.25 279.93,207.29 279.49,210.15"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="11.11" length="15.10" shape="285.25,203.62 280.87,203.66 277.87,203.87 274.90,204.35 270.59,205.19"/>
        <lane id=":J11_1_1" index="1" speed="11.11" length="15.10" shape="285.25,200.42 280.69,200.46 277.56,200.68 274.47,201.17 269.98,202.05"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="9.44" length="3.63" shape="285.25,200.42 281.68,199.73"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" speed="9.44" length="13.45" shape="281.68,199.73 281.48,199.69 278.45,197.54 276.17,193.94 274.63,188.91"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="7.46" length="10.35" shape="277.77,188.28 278.67,190.79 280.22,192.58 282.42,193.65 285.26,194.02"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="8.33" length="21.97" shape="277.77,188.28 278.48,193.06 279.06,199.18 279.43,205.32 279.49,210.15"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="8.93" length="18.04" shape="277.77,188.28 278.18,193.56 277.01,197.62 274.28,200.45 269.98,202.05"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="6.88" length="10.27" shape="268.76,195.76 271.75,194.83 273.72,193.37 274.68,191.40 274.63,188.91"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="11.11" length="16.33" shape="268.76,195.76 273.61,194.82 276.95,194.29 280.33,194.06 285.26,194.02"/>
        <lane id=":J11_8_1" index="1" speed="11.11" length="16.33" shape="269.37,198.91 274.04,198.00 277.26,197.49 280.51,197.26 285.26,197.22"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="8.35" length="4.03" shape="269.37,198.91 273.40,198.85"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" speed="8.35" length="14.17" shape="273.40,198.85 273.96,198.84 277.18,200.69 279.02,204.46 279.49,210.15"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="6.08" length="9.07" shape="276.29,210.05 276.01,207.49 274.96,205.83 273.16,205.06 270.59,205.19"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" speed="8.33" length="21.23" shape="276.29,210.05 276.24,205.33 275.89,199.44 275.33,193.58 274.63,188.91"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="8.94" length="17.53" shape="276.29,210.05 277.01,204.43 278.74,200.42 281.49,198.01 285.26,197.22"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="6.42" length="9.34" shape="281.04,336.72 278.53,336.79 276.71,337.72 275.57,339.50 275.12,342.14"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="11.11" length="15.26" shape="281.04,336.72 276.67,336.23 273.65,336.11 270.63,336.35 266.28,336.95"/>
        <lane id=":J12_1_1" index="1" speed="11.11" length="15.26" shape="281.42,333.54 276.81,333.02 273.62,332.89 270.43,333.15 265.82,333.78"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="9.06" length="17.24" shape="281.42,333.54 277.44,332.33 274.65,329.80 273.05,325.97 272.64,320.82"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="7.02" length="9.97" shape="275.84,320.93 276.17,323.37 277.34,325.22 279.35,326.50 282.20,327.19"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="8.33" length="21.22" shape="275.84,320.93 275.12,342.14"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="9.56" length="5.33" shape="275.84,320.93 275.07,326.03 275.00,326.18"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" speed="9.56" length="12.60" shape="275.00,326.18 273.15,329.88 270.06,332.46 265.82,333.78"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="7.65" length="11.16" shape="264.91,327.45 268.23,326.63 270.62,325.25 272.09,323.32 272.64,320.82"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="11.11" length="16.96" shape="264.91,327.45 270.02,326.74 273.55,326.47 277.08,326.61 282.20,327.19"/>
        <lane id=":J12_8_1" index="1" speed="11.11" length="16.96" shape="265.37,330.62 270.22,329.95 273.58,329.68 276.94,329.82 281.81,330.37"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="8.40" length="17.90" shape="265.37,330.62 269.81,330.79 272.91,332.77 274.68,336.55 275.12,342.14"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="6.16" length="9.05" shape="271.92,342.02 271.64,339.49 270.61,337.80 268.82,336.95 266.28,336.95"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="8.33" length="21.21" shape="271.92,342.02 272.64,320.82"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="8.60" length="5.73" shape="271.92,342.02 272.71,336.49 272.77,336.36"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" speed="8.60" length="11.93" shape="272.77,336.36 274.62,332.70 277.65,330.66 281.81,330.37"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="7.07" length="10.35" shape="265.71,528.73 265.33,525.83 264.20,523.71 262.32,522.36 259.68,521.79"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="8.33" length="21.83" shape="265.71,528.73 266.08,506.91"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="8.35" length="18.20" shape="265.71,528.73 266.36,523.06 268.33,519.36 271.60,517.61 276.19,517.82"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="6.08" length="9.07" shape="274.77,524.06 272.20,523.85 270.37,524.56 269.28,526.19 268.91,528.73"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="11.11" length="15.55" shape="274.77,524.06 270.34,523.06 267.29,522.46 264.20,522.10 259.68,521.79"/>
        <lane id=":J13_4_1" index="1" speed="11.11" length="15.55" shape="275.48,520.94 270.90,519.90 267.74,519.29 264.55,518.91 259.87,518.59"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="9.72" length="4.44" shape="275.48,520.94 271.35,519.28"/>
    </edge>
    <edge id=":J13_14" function="internal">
        <lane id=":J13_14_0" index="0" speed="9.72" length="14.09" shape="271.35,519.28 271.21,519.23 268.22,516.32 266.51,512.21 266.08,506.91"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="7.90" length="11.83" shape="269.28,507.02 269.68,509.71 271.08,511.89 273.49,513.55 276.90,514.70"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="8.33" length="21.71" shape="269.28,507.02 268.91,528.73"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="8.63" length="16.99" shape="269.28,507.02 268.53,512.29 266.71,515.97 263.82,518.07 259.87,518.59"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="6.45" length="9.03" shape="260.25,512.21 262.73,512.00 264.52,511.05 265.64,509.35 266.08,506.91"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="11.11" length="16.60" shape="260.25,512.21 265.24,512.55 268.65,512.94 272.02,513.59 276.90,514.70"/>
        <lane id=":J13_11_1" index="1" speed="11.11" length="16.60" shape="260.06,515.40 264.90,515.73 268.19,516.12 271.46,516.75 276.19,517.82"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="9.11" length="3.75" shape="260.06,515.40 263.68,516.37"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" speed="9.11" length="14.12" shape="263.68,516.37 263.93,516.43 266.70,519.00 268.36,523.10 268.91,528.73"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="7.73" length="10.83" shape="432.99,121.92 429.98,122.28 427.63,123.37 425.95,125.18 424.93,127.72"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="8.33" length="16.34" shape="432.99,121.92 428.05,121.87 424.68,121.65 421.33,121.12 416.48,120.16"/>
        <lane id=":J20_1_1" index="1" speed="8.33" length="16.34" shape="432.99,118.72 428.24,118.67 424.99,118.46 421.77,117.95 417.10,117.02"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="8.83" length="3.70" shape="432.99,118.72 429.37,117.97"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.83" length="13.80" shape="429.37,117.97 429.14,117.92 426.39,115.53 424.74,111.54 424.19,105.96"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.71" length="9.65" shape="427.39,105.96 427.74,108.74 428.79,110.73 430.54,111.92 432.99,112.32"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="11.11" length="21.93" shape="427.39,105.96 427.17,110.78 426.59,116.89 425.80,122.97 424.93,127.72"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.38" length="6.39" shape="427.39,105.96 426.75,111.57 426.41,112.22"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.38" length="11.64" shape="426.41,112.22 424.82,115.28 421.60,117.10 417.10,117.02"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.12" length="9.06" shape="418.35,110.75 420.91,110.88 422.73,110.13 423.83,108.49 424.19,105.96"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="8.33" length="15.08" shape="418.35,110.75 422.65,111.60 425.62,112.07 428.61,112.28 432.99,112.32"/>
        <lane id=":J20_8_1" index="1" speed="8.33" length="15.08" shape="417.73,113.88 422.21,114.77 425.30,115.26 428.43,115.48 432.99,115.52"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="8.81" length="4.19" shape="417.73,113.88 421.64,115.39"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="8.81" length="13.70" shape="421.64,115.39 421.93,115.50 424.53,118.34 425.53,122.41 424.93,127.72"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="6.71" length="9.94" shape="421.82,126.99 421.97,124.50 421.13,122.53 419.30,121.08 416.48,120.16"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" speed="11.11" length="21.19" shape="421.82,126.99 422.67,122.35 423.43,116.52 423.98,110.67 424.19,105.96"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="9.65" length="4.78" shape="421.82,126.99 423.36,122.47"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="9.65" length="12.61" shape="423.36,122.47 423.53,121.97 425.96,118.39 429.12,116.24 432.99,115.52"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="7.94" length="10.92" shape="408.20,210.49 406.99,207.53 405.34,205.40 403.24,204.13 400.70,203.71"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="11.11" length="23.10" shape="408.20,210.49 407.34,205.56 406.91,199.03 406.96,192.48 407.54,187.51"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="8.29" length="7.98" shape="408.20,210.49 407.23,204.73 407.69,202.64"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" speed="8.29" length="10.63" shape="407.69,202.64 408.15,200.61 410.97,198.13 415.69,197.31"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="5.98" length="9.08" shape="415.69,203.71 413.11,204.08 411.52,205.18 410.90,207.02 411.27,209.60"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="11.11" length="14.98" shape="415.69,203.71 400.70,203.71"/>
        <lane id=":J21_4_1" index="1" speed="11.11" length="14.98" shape="415.69,200.51 400.71,200.51"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.40" length="4.21" shape="415.69,200.51 411.54,199.80"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" speed="8.40" length="14.33" shape="411.54,199.80 410.97,199.70 408.04,197.26 406.89,193.20 407.54,187.51"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="6.15" length="9.37" shape="410.65,188.25 410.45,190.81 411.22,192.64 412.97,193.74 415.69,194.11"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="11.11" length="21.48" shape="410.65,188.25 410.07,192.96 410.01,198.95 410.42,204.92 411.27,209.60"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="9.54" length="3.64" shape="410.65,188.25 409.55,191.71"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" speed="9.54" length="13.36" shape="409.55,191.71 408.94,193.61 406.72,197.44 403.97,199.74 400.71,200.51"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="7.55" length="10.32" shape="400.71,194.11 403.11,193.70 405.05,192.46 406.52,190.40 407.54,187.51"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="11.11" length="14.98" shape="400.71,194.11 415.69,194.11"/>
        <lane id=":J21_11_1" index="1" speed="11.11" length="14.98" shape="400.71,197.31 415.69,197.31"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="9.87" length="3.16" shape="400.71,197.31 403.79,198.03"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" speed="9.87" length="14.15" shape="403.79,198.03 403.99,198.08 406.84,200.38 409.27,204.22 411.27,209.60"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="7.27" length="9.72" shape="457.25,357.52 454.85,357.89 452.96,359.02 451.58,360.89 450.70,363.51"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="11.11" length="16.54" shape="457.25,357.52 452.29,357.46 448.89,357.26 445.51,356.87 440.58,356.24"/>
        <lane id=":J22_1_1" index="1" speed="11.11" length="16.54" shape="457.25,354.32 452.40,354.26 449.09,354.06 445.79,353.68 440.97,353.07"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="10.08" length="3.23" shape="457.25,354.32 454.11,353.56"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" speed="10.08" length="14.88" shape="454.11,353.56 453.89,353.51 450.96,351.07 448.43,347.01 446.33,341.32"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="8.19" length="11.70" shape="449.40,340.43 450.71,343.71 452.46,346.05 454.64,347.45 457.25,347.92"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="11.11" length="23.22" shape="449.40,340.43 450.34,345.37 450.96,351.94 451.12,358.52 450.70,363.51"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="8.19" length="19.54" shape="449.40,340.43 450.43,346.53 449.36,350.67 446.21,352.85 440.97,353.07"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="5.81" length="9.14" shape="441.75,346.71 444.43,346.67 446.09,345.76 446.72,343.97 446.33,341.32"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="11.11" length="15.76" shape="441.75,346.71 446.33,347.30 449.48,347.67 452.64,347.86 457.25,347.92"/>
        <lane id=":J22_8_1" index="1" speed="11.11" length="15.76" shape="441.36,349.89 446.06,350.49 449.28,350.87 452.52,351.06 457.25,351.12"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" speed="8.96" length="4.96" shape="441.36,349.89 446.14,351.21"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" speed="8.96" length="14.26" shape="446.14,351.21 446.40,351.29 449.64,354.02 451.07,358.10 450.70,363.51"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="6.93" length="11.07" shape="447.57,362.86 447.57,360.34 446.41,358.40 444.08,357.03 440.58,356.24"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="11.11" length="21.68" shape="447.57,362.86 448.00,358.10 447.86,352.06 447.26,346.02 446.33,341.32"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="9.31" length="16.49" shape="447.57,362.86 449.09,357.72 451.21,354.05 453.93,351.85 457.25,351.12"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="7.68" length="10.78" shape="408.51,560.35 408.10,557.70 406.86,555.59 404.80,554.03 401.91,553.01"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="11.11" length="21.84" shape="408.51,560.35 408.73,555.54 409.29,549.46 410.04,543.40 410.84,538.65"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" speed="8.93" length="5.97" shape="408.51,560.35 409.15,555.10 409.46,554.49"/>
    </edge>
    <edge id=":J23_14" function="internal">
        <lane id=":J23_14_0" index="0" speed="8.93" length="11.95" shape="409.46,554.49 411.06,551.35 414.25,549.10 418.72,548.35"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="6.87" length="10.19" shape="418.72,554.75 415.65,555.10 413.46,556.15 412.15,557.90 411.71,560.35"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="11.11" length="16.60" shape="418.72,554.75 413.69,554.74 410.24,554.58 406.82,554.07 401.91,553.01"/>
        <lane id=":J23_4_1" index="1" speed="11.11" length="16.60" shape="418.72,551.55 413.90,551.54 410.59,551.39 407.33,550.90 402.62,549.89"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="8.37" length="4.04" shape="418.72,551.55 414.74,550.83"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" speed="8.37" length="14.04" shape="414.74,550.83 414.26,550.74 411.46,548.33 410.32,544.30 410.84,538.65"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="6.11" length="9.06" shape="413.97,539.31 413.81,541.86 414.54,543.69 416.18,544.78 418.72,545.15"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="11.11" length="21.18" shape="413.97,539.31 413.18,543.96 412.46,549.79 411.92,555.64 411.71,560.35"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" speed="8.79" length="5.02" shape="413.97,539.31 412.46,544.09"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" speed="8.79" length="12.57" shape="412.46,544.09 412.27,544.68 409.82,548.23 406.60,549.97 402.62,549.89"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" speed="6.66" length="9.64" shape="404.04,543.65 406.53,543.80 408.49,543.02 409.92,541.31 410.84,538.65"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" speed="11.11" length="15.17" shape="404.04,543.65 408.33,544.57 411.31,545.01 414.32,545.15 418.72,545.15"/>
        <lane id=":J23_11_1" index="1" speed="11.11" length="15.17" shape="403.33,546.77 407.83,547.74 410.95,548.20 414.11,548.34 418.72,548.35"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" speed="9.61" length="3.78" shape="403.33,546.77 406.81,548.25"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" speed="9.61" length="13.58" shape="406.81,548.25 407.00,548.33 409.62,551.12 411.19,555.12 411.71,560.35"/>
    </edge>

    <edge id="E0_J20" from="E0" to="J20" priority="2">
        <lane id="E0_J20_0" index="0" speed="8.33" length="112.80" shape="545.79,121.92 432.99,121.92"/>
        <lane id="E0_J20_1" index="1" speed="8.33" length="112.80" shape="545.79,118.72 432.99,118.72"/>
    </edge>
    <edge id="E1_J21" from="E1" to="J21" priority="3">
        <lane id="E1_J21_0" index="0" speed="11.11" length="110.80" shape="526.49,203.71 415.69,203.71"/>
        <lane id="E1_J21_1" index="1" speed="11.11" length="110.80" shape="526.49,200.51 415.69,200.51"/>
    </edge>
    <edge id="E2_J22" from="E2" to="J22" priority="2">
        <lane id="E2_J22_0" index="0" speed="11.11" length="114.07" shape="571.32,357.52 457.25,357.52"/>
        <lane id="E2_J22_1" index="1" speed="11.11" length="114.07" shape="571.32,354.32 457.25,354.32"/>
    </edge>
    <edge id="E3_J23" from="E3" to="J23" priority="3">
        <lane id="E3_J23_0" index="0" speed="11.11" length="111.39" shape="530.11,554.75 418.72,554.75"/>
        <lane id="E3_J23_1" index="1" speed="11.11" length="111.39" shape="530.11,551.55 418.72,551.55"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="3">
        <lane id="J00_J01_0" index="0" speed="13.89" length="121.57" shape="96.97,99.15 115.44,219.32"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2">
        <lane id="J00_J10_0" index="0" speed="8.33" length="146.37" shape="101.55,83.63 247.83,78.55"/>
        <lane id="J00_J10_1" index="1" speed="8.33" length="146.37" shape="101.66,86.82 247.94,81.75"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="3">
        <lane id="J00_S0_0" index="0" speed="13.89" length="109.49" shape="92.14,78.19 92.14,-31.30"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="2">
        <lane id="J00_W0_0" index="0" speed="8.33" length="112.80" shape="86.54,93.50 -26.26,93.50"/>
        <lane id="J00_W0_1" index="1" speed="8.33" length="112.80" shape="86.54,90.30 -26.26,90.30"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="3">
        <lane id="J01_J00_0" index="0" speed="13.89" length="121.57" shape="112.27,219.80 93.80,99.64"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="3">
        <lane id="J01_J02_0" index="0" speed="13.89" length="103.23" shape="116.22,241.19 107.61,344.06"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" speed="11.11" length="149.58" shape="121.92,224.27 268.76,195.76"/>
        <lane id="J01_J11_1" index="1" speed="11.11" length="149.58" shape="122.53,227.41 269.37,198.91"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="3">
        <lane id="J01_W1_0" index="0" speed="11.11" length="111.78" shape="107.30,235.20 -4.48,235.20"/>
        <lane id="J01_W1_1" index="1" speed="11.11" length="111.78" shape="107.30,232.00 -4.48,232.00"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="3">
        <lane id="J02_J01_0" index="0" speed="13.89" length="103.23" shape="104.42,343.79 113.03,240.92"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="3">
        <lane id="J02_J03_0" index="0" speed="13.89" length="131.89" shape="106.87,365.49 109.46,497.36"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="2">
        <lane id="J02_J12_0" index="0" speed="11.11" length="153.41" shape="113.05,349.20 264.91,327.45"/>
        <lane id="J02_J12_1" index="1" speed="11.11" length="153.41" shape="113.51,352.37 265.37,330.62"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="2">
        <lane id="J02_W2_0" index="0" speed="11.11" length="112.93" shape="98.00,359.99 -14.93,359.99"/>
        <lane id="J02_W2_1" index="1" speed="11.11" length="112.93" shape="98.00,356.79 -14.93,356.79"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="3">
        <lane id="J03_J02_0" index="0" speed="13.89" length="131.89" shape="106.26,497.42 103.67,365.56"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="3">
        <lane id="J03_J13_0" index="0" speed="11.11" length="144.58" shape="115.94,503.52 260.25,512.21"/>
        <lane id="J03_J13_1" index="1" speed="11.11" length="144.58" shape="115.74,506.71 260.06,515.40"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="3">
        <lane id="J03_N0_0" index="0" speed="13.89" length="109.40" shape="109.67,518.45 109.67,627.85"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="3">
        <lane id="J03_W3_0" index="0" speed="11.11" length="112.67" shape="100.74,512.65 -11.93,512.65"/>
        <lane id="J03_W3_1" index="1" speed="11.11" length="112.67" shape="100.74,509.45 -11.93,509.45"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="2">
        <lane id="J10_J00_0" index="0" speed="8.33" length="146.37" shape="248.16,88.15 101.88,93.22"/>
        <lane id="J10_J00_1" index="1" speed="8.33" length="146.37" shape="248.05,84.95 101.77,90.02"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="3">
        <lane id="J10_J11_0" index="0" speed="8.33" length="95.33" shape="258.96,94.82 277.77,188.28"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2">
        <lane id="J10_J20_0" index="0" speed="8.33" length="155.50" shape="265.85,80.38 418.35,110.75"/>
        <lane id="J10_J20_1" index="1" speed="8.33" length="155.50" shape="265.22,83.52 417.73,113.88"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="3">
        <lane id="J10_S1_0" index="0" speed="8.33" length="109.71" shape="253.37,72.82 253.37,-36.89"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="3">
        <lane id="J11_J01_0" index="0" speed="11.11" length="149.58" shape="270.59,205.19 123.75,233.69"/>
        <lane id="J11_J01_1" index="1" speed="11.11" length="149.58" shape="269.98,202.05 123.14,230.55"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="3">
        <lane id="J11_J10_0" index="0" speed="8.33" length="95.33" shape="274.63,188.91 255.82,95.45"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="3">
        <lane id="J11_J12_0" index="0" speed="8.33" length="110.84" shape="279.49,210.15 275.84,320.93"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" speed="11.11" length="115.45" shape="285.26,194.02 400.71,194.11"/>
        <lane id="J11_J21_1" index="1" speed="11.11" length="115.45" shape="285.26,197.22 400.71,197.31"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="2">
        <lane id="J12_J02_0" index="0" speed="11.11" length="153.41" shape="266.28,336.95 114.42,358.70"/>
        <lane id="J12_J02_1" index="1" speed="11.11" length="153.41" shape="265.82,333.78 113.96,355.53"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="3">
        <lane id="J12_J11_0" index="0" speed="8.33" length="110.84" shape="272.64,320.82 276.29,210.05"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="3">
        <lane id="J12_J13_0" index="0" speed="8.33" length="164.99" shape="275.12,342.14 269.28,507.02"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="2">
        <lane id="J12_J22_0" index="0" speed="11.11" length="160.74" shape="282.20,327.19 441.75,346.71"/>
        <lane id="J12_J22_1" index="1" speed="11.11" length="160.74" shape="281.81,330.37 441.36,349.89"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="3">
        <lane id="J13_J03_0" index="0" speed="11.11" length="144.58" shape="259.68,521.79 115.36,513.10"/>
        <lane id="J13_J03_1" index="1" speed="11.11" length="144.58" shape="259.87,518.59 115.55,509.90"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="3">
        <lane id="J13_J12_0" index="0" speed="8.33" length="164.99" shape="266.08,506.91 271.92,342.02"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="3">
        <lane id="J13_J23_0" index="0" speed="11.11" length="130.40" shape="276.90,514.70 404.04,543.65"/>
        <lane id="J13_J23_1" index="1" speed="11.11" length="130.40" shape="276.19,517.82 403.33,546.77"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="3">
        <lane id="J13_N1_0" index="0" speed="8.33" length="108.71" shape="268.91,528.73 268.91,637.44"/>
    </edge>
    <edge id="J20_E0" from="J20" to="E0" priority="2">
        <lane id="J20_E0_0" index="0" speed="8.33" length="112.80" shape="432.99,112.32 545.79,112.32"/>
        <lane id="J20_E0_1" index="1" speed="8.33" length="112.80" shape="432.99,115.52 545.79,115.52"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="2">
        <lane id="J20_J10_0" index="0" speed="8.33" length="155.50" shape="416.48,120.16 263.97,89.80"/>
        <lane id="J20_J10_1" index="1" speed="8.33" length="155.50" shape="417.10,117.02 264.60,86.66"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" speed="11.11" length="62.19" shape="424.93,127.72 410.65,188.25"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" speed="11.11" length="108.84" shape="424.19,105.96 424.19,-2.88"/>
    </edge>
    <edge id="J21_E1" from="J21" to="E1" priority="3">
        <lane id="J21_E1_0" index="0" speed="11.11" length="110.80" shape="415.69,194.11 526.49,194.11"/>
        <lane id="J21_E1_1" index="1" speed="11.11" length="110.80" shape="415.69,197.31 526.49,197.31"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="3">
        <lane id="J21_J11_0" index="0" speed="11.11" length="115.45" shape="400.70,203.71 285.25,203.62"/>
        <lane id="J21_J11_1" index="1" speed="11.11" length="115.45" shape="400.71,200.51 285.25,200.42"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" speed="11.11" length="62.19" shape="407.54,187.51 421.82,126.99"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" speed="11.11" length="136.27" shape="411.27,209.60 449.40,340.43"/>
    </edge>
    <edge id="J22_E2" from="J22" to="E2" priority="2">
        <lane id="J22_E2_0" index="0" speed="11.11" length="114.07" shape="457.25,347.92 571.32,347.92"/>
        <lane id="J22_E2_1" index="1" speed="11.11" length="114.07" shape="457.25,351.12 571.32,351.12"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="2">
        <lane id="J22_J12_0" index="0" speed="11.11" length="160.74" shape="440.58,356.24 281.04,336.72"/>
        <lane id="J22_J12_1" index="1" speed="11.11" length="160.74" shape="440.97,353.07 281.42,333.54"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" speed="11.11" length="136.27" shape="446.33,341.32 408.20,210.49"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" speed="11.11" length="179.59" shape="450.70,363.51 413.97,539.31"/>
    </edge>
    <edge id="J23_E3" from="J23" to="E3" priority="3">
        <lane id="J23_E3_0" index="0" speed="11.11" length="111.39" shape="418.72,545.15 530.11,545.15"/>
        <lane id="J23_E3_1" index="1" speed="11.11" length="111.39" shape="418.72,548.35 530.11,548.35"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="3">
        <lane id="J23_J13_0" index="0" speed="11.11" length="130.40" shape="401.91,553.01 274.77,524.06"/>
        <lane id="J23_J13_1" index="1" speed="11.11" length="130.40" shape="402.62,549.89 275.48,520.94"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="2">
        <lane id="J23_J22_0" index="0" speed="11.11" length="179.59" shape="410.84,538.65 447.57,362.86"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" speed="11.11" length="109.60" shape="411.71,560.35 411.71,669.95"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="3">
        <lane id="N0_J03_0" index="0" speed="13.89" length="109.40" shape="106.47,627.85 106.47,518.45"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="3">
        <lane id="N1_J13_0" index="0" speed="8.33" length="108.71" shape="265.71,637.44 265.71,528.73"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="2">
        <lane id="N2_J23_0" index="0" speed="11.11" length="109.60" shape="408.51,669.95 408.51,560.35"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="3">
        <lane id="S0_J00_0" index="0" speed="13.89" length="109.49" shape="95.34,-31.30 95.34,78.19"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="3">
        <lane id="S1_J10_0" index="0" speed="8.33" length="109.71" shape="256.57,-36.89 256.57,72.82"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" speed="11.11" length="108.84" shape="427.39,-2.88 427.39,105.96"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="2">
        <lane id="W0_J00_0" index="0" speed="8.33" length="112.80" shape="-26.26,83.90 86.54,83.90"/>
        <lane id="W0_J00_1" index="1" speed="8.33" length="112.80" shape="-26.26,87.10 86.54,87.10"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" speed="11.11" length="111.78" shape="-4.48,225.60 107.30,225.60"/>
        <lane id="W1_J01_1" index="1" speed="11.11" length="111.78" shape="-4.48,228.80 107.30,228.80"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="2">
        <lane id="W2_J02_0" index="0" speed="11.11" length="112.93" shape="-14.93,350.39 98.00,350.39"/>
        <lane id="W2_J02_1" index="1" speed="11.11" length="112.93" shape="-14.93,353.59 98.00,353.59"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="3">
        <lane id="W3_J03_0" index="0" speed="11.11" length="112.67" shape="-11.93,503.05 100.74,503.05"/>
        <lane id="W3_J03_1" index="1" speed="11.11" length="112.67" shape="-11.93,506.25 100.74,506.25"/>
    </edge>

    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J03" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J21" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="545.79" y="117.12" incLanes="J20_E0_0 J20_E0_1" intLanes="" shape="545.79,117.12 545.79,110.72 545.79,117.12"/>
    <junction id="E1" type="dead_end" x="526.49" y="198.91" incLanes="J21_E1_0 J21_E1_1" intLanes="" shape="526.49,198.91 526.49,192.51 526.49,198.91"/>
    <junction id="E2" type="dead_end" x="571.32" y="352.72" incLanes="J22_E2_0 J22_E2_1" intLanes="" shape="571.32,352.72 571.32,346.32 571.32,352.72"/>
    <junction id="E3" type="dead_end" x="530.11" y="549.95" incLanes="J23_E3_0 J23_E3_1" intLanes="" shape="530.11,549.95 530.11,543.55 530.11,549.95"/>
    <junction id="J00" type="allway_stop" x="93.74" y="88.70" incLanes="J01_J00_0 J10_J00_0 J10_J00_1 S0_J00_0 W0_J00_0 W0_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_4_1 :J00_6_0 :J00_7_0 :J00_8_0 :J00_9_0 :J00_10_0 :J00_11_0 :J00_11_1 :J00_13_0" shape="92.22,99.88 98.55,98.91 98.65,96.70 99.09,95.91 99.78,95.34 100.73,94.97 101.94,94.82 101.49,82.03 98.96,81.67 98.08,81.15 97.45,80.39 97.07,79.40 96.94,78.19 90.54,78.19 90.10,80.47 89.54,81.27 88.76,81.84 87.76,82.19 86.54,82.30 86.54,95.10 89.37,95.63 90.43,96.30 91.26,97.23 91.86,98.42">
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
    <junction id="J01" type="traffic_light" x="115.52" y="230.40" incLanes="J11_J01_0 J11_J01_1 J00_J01_0 W1_J01_0 W1_J01_1 J02_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_14_0 :J01_4_0 :J01_5_0 :J01_15_0 :J01_7_0 :J01_8_0 :J01_8_1 :J01_16_0 :J01_11_0 :J01_12_0 :J01_17_0" shape="124.06,235.26 121.62,222.70 119.36,222.63 118.50,222.17 117.83,221.43 117.33,220.39 117.02,219.07 110.69,220.05 110.58,222.24 110.15,223.01 109.45,223.56 108.50,223.89 107.30,224.00 107.30,236.80 109.75,237.24 110.57,237.80 111.13,238.57 111.42,239.57 111.44,240.79 117.82,241.32 118.69,238.46 119.58,237.34 120.77,236.44 122.26,235.74">
        <request index="0"  response="00000000100000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00010000001000" foes="10011100001111" cont="0"/>
        <request index="6"  response="01010000001000" foes="01011100001110" cont="1"/>
        <request index="7"  response="01000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00010000001000" foes="00011111001110" cont="0"/>
        <request index="13" response="00010000101000" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="J02" type="allway_stop" x="105.07" y="355.19" incLanes="J03_J02_0 J12_J02_0 J12_J02_1 J01_J02_0 W2_J02_0 W2_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_6_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1 :J02_13_0" shape="102.07,365.59 108.47,365.46 109.12,362.98 109.97,362.03 111.18,361.26 112.73,360.68 114.64,360.28 112.83,347.61 110.67,347.49 109.94,347.04 109.46,346.35 109.21,345.40 109.20,344.19 102.82,343.66 102.10,346.51 101.40,347.51 100.49,348.22 99.35,348.65 98.00,348.79 98.00,361.59 100.23,362.03 101.01,362.59 101.59,363.37 101.94,364.37">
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
    <junction id="J03" type="traffic_light" x="108.07" y="507.85" incLanes="N0_J03_0 J13_J03_0 J13_J03_1 J02_J03_0 W3_J03_0 W3_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_14_0 :J03_3_0 :J03_4_0 :J03_4_1 :J03_15_0 :J03_7_0 :J03_8_0 :J03_16_0 :J03_10_0 :J03_11_0 :J03_11_1 :J03_17_0" shape="104.87,518.45 111.27,518.45 111.71,516.26 112.27,515.51 113.04,515.01 114.04,514.73 115.26,514.69 116.03,501.92 113.31,501.28 112.35,500.62 111.65,499.75 111.23,498.65 111.06,497.33 104.67,497.45 104.26,499.67 103.72,500.45 102.96,501.01 101.96,501.34 100.74,501.45 100.74,514.25 103.04,514.72 103.84,515.30 104.41,516.12 104.76,517.17">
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
    <junction id="J10" type="priority" x="254.97" y="83.11" incLanes="J11_J10_0 J20_J10_0 J20_J10_1 S1_J10_0 J00_J10_0 J00_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_14_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_6_0 :J10_7_0 :J10_8_0 :J10_15_0 :J10_10_0 :J10_11_0 :J10_11_1 :J10_13_0" shape="254.25,95.77 260.53,94.51 260.53,92.41 260.92,91.76 261.57,91.37 262.49,91.24 263.66,91.37 266.16,78.81 263.72,78.20 261.72,77.44 260.17,76.52 259.06,75.44 258.39,74.21 258.17,72.82 251.77,72.82 251.33,75.05 250.77,75.85 249.99,76.43 248.99,76.80 247.77,76.96 248.22,89.75 251.02,90.34 252.12,91.17 253.03,92.35 253.74,93.88">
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
    <junction id="J11" type="priority_stop" x="278.26" y="198.81" incLanes="J21_J11_0 J21_J11_1 J10_J11_0 J01_J11_0 J01_J11_1 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_14_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_8_1 :J11_15_0 :J11_11_0 :J11_12_0 :J11_13_0" shape="285.25,205.22 285.26,192.42 282.37,191.92 281.27,191.30 280.40,190.43 279.75,189.32 279.34,187.96 273.07,189.22 272.90,191.52 272.31,192.43 271.37,193.18 270.08,193.76 268.46,194.19 270.90,206.76 273.06,206.78 273.81,207.19 274.33,207.86 274.62,208.79 274.69,209.99 281.09,210.21 281.62,207.43 282.21,206.46 283.01,205.77 284.02,205.35">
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
    <junction id="J12" type="priority" x="273.91" y="331.01" incLanes="J22_J12_0 J22_J12_1 J11_J12_0 J02_J12_0 J02_J12_1 J13_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_1_1 :J12_3_0 :J12_4_0 :J12_5_0 :J12_14_0 :J12_7_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_11_0 :J12_12_0 :J12_15_0" shape="280.84,338.31 282.40,325.60 279.59,324.81 278.61,324.13 277.93,323.27 277.54,322.22 277.44,320.98 271.05,320.77 270.28,323.20 269.39,324.15 268.16,324.90 266.59,325.48 264.69,325.87 266.50,338.54 268.69,338.67 269.44,339.11 269.96,339.81 270.25,340.76 270.32,341.97 276.72,342.19 277.24,339.82 277.82,339.03 278.62,338.52 279.62,338.28">
        <request index="0"  response="00000000100000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00000000000000" foes="10011100001111" cont="0"/>
        <request index="6"  response="01000000000000" foes="01011100001110" cont="1"/>
        <request index="7"  response="01000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00000000000000" foes="00011111001110" cont="0"/>
        <request index="13" response="00000000100000" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="J13" type="priority" x="267.31" y="517.44" incLanes="N1_J13_0 J23_J13_0 J23_J13_1 J12_J13_0 J03_J13_0 J03_J13_1" intLanes=":J13_0_0 :J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_14_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_11_1 :J13_15_0" shape="264.11,528.73 270.51,528.73 270.94,526.61 271.49,525.95 272.24,525.57 273.22,525.46 274.41,525.62 277.25,513.14 275.26,512.56 273.64,511.80 272.39,510.88 271.51,509.78 271.01,508.52 270.88,507.08 264.48,506.85 263.96,509.05 263.38,509.79 262.58,510.30 261.57,510.57 260.35,510.61 259.58,523.39 262.10,524.10 262.98,524.86 263.61,525.88 263.98,527.17">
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
    <junction id="J20" type="traffic_light" x="425.79" y="117.12" incLanes="E0_J20_0 E0_J20_1 S2_J20_0 J10_J20_0 J10_J20_1 J21_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_14_0 :J20_4_0 :J20_5_0 :J20_15_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_16_0 :J20_11_0 :J20_12_0 :J20_17_0" shape="432.99,123.52 432.99,110.72 430.77,110.19 429.99,109.53 429.43,108.60 429.10,107.41 428.99,105.96 422.59,105.96 422.15,108.09 421.61,108.76 420.85,109.17 419.87,109.30 418.67,109.18 416.17,121.73 418.85,122.72 419.70,123.45 420.21,124.35 420.40,125.40 420.26,126.62 426.49,128.09 427.69,125.55 428.65,124.66 429.86,124.03 431.30,123.65">
        <request index="0"  response="00000000100000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11100001100000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="1"/>
        <request index="4"  response="00000000000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="00010000001000" foes="10011100001111" cont="0"/>
        <request index="6"  response="01010000001000" foes="01011100001110" cont="1"/>
        <request index="7"  response="01000000000000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001110000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="1"/>
        <request index="11" response="00000000000000" foes="00000000000110" cont="0"/>
        <request index="12" response="00010000001000" foes="00011111001110" cont="0"/>
        <request index="13" response="00010000101000" foes="00011100101110" cont="1"/>
    </junction>
    <junction id="J21" type="traffic_light" x="406.49" y="198.91" incLanes="J22_J21_0 E1_J21_0 E1_J21_1 J20_J21_0 J11_J21_0 J11_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_14_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_15_0 :J21_7_0 :J21_8_0 :J21_16_0 :J21_10_0 :J21_11_0 :J21_11_1 :J21_17_0" shape="406.66,210.94 412.81,209.15 412.63,207.02 412.97,206.27 413.59,205.74 414.50,205.42 415.69,205.31 415.69,192.51 413.35,192.08 412.62,191.54 412.19,190.78 412.05,189.81 412.21,188.62 405.98,187.15 404.83,190.13 404.03,191.17 403.08,191.91 401.97,192.36 400.71,192.51 400.70,205.31 403.28,205.93 404.35,206.72 405.27,207.81 406.04,209.22">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="J22" type="priority" x="451.32" y="352.72" incLanes="E2_J22_0 E2_J22_1 J21_J22_0 J12_J22_0 J12_J22_1 J23_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_14_0 :J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_8_1 :J22_15_0 :J22_11_0 :J22_12_0 :J22_13_0" shape="457.25,359.12 457.25,346.32 454.57,345.62 453.44,344.73 452.46,343.50 451.63,341.92 450.94,339.98 444.80,341.77 444.98,343.85 444.64,344.53 444.03,344.97 443.13,345.17 441.94,345.12 440.39,357.83 443.87,358.70 445.01,359.40 445.74,360.27 446.07,361.31 446.00,362.53 452.27,363.84 453.26,361.22 454.01,360.30 454.92,359.64 456.00,359.25">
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
    <junction id="J23" type="traffic_light" x="410.11" y="549.95" incLanes="N2_J23_0 E3_J23_0 E3_J23_1 J22_J23_0 J13_J23_0 J13_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_14_0 :J23_3_0 :J23_4_0 :J23_4_1 :J23_15_0 :J23_7_0 :J23_8_0 :J23_16_0 :J23_10_0 :J23_11_0 :J23_11_1 :J23_17_0" shape="406.91,560.35 413.31,560.35 413.91,558.13 414.66,557.35 415.71,556.79 417.06,556.46 418.72,556.35 418.72,543.55 416.59,543.11 415.92,542.57 415.52,541.81 415.40,540.83 415.53,539.63 409.27,538.33 408.30,540.81 407.57,541.59 406.67,542.06 405.62,542.23 404.40,542.09 401.56,554.57 404.53,555.75 405.57,556.62 406.32,557.68 406.76,558.92">
        <request index="0"  response="00000000110000" foes="00000000110000" cont="0"/>
        <request index="1"  response="11110001110000" foes="11111001110000" cont="0"/>
        <request index="2"  response="11100101110000" foes="11100101110000" cont="1"/>
        <request index="3"  response="00000000000000" foes="10000100000000" cont="0"/>
        <request index="4"  response="00000000000100" foes="10001100000111" cont="0"/>
        <request index="5"  response="00001000000100" foes="10001100000111" cont="0"/>
        <request index="6"  response="01111000000100" foes="01111100000110" cont="1"/>
        <request index="7"  response="01100000000000" foes="01100000000000" cont="0"/>
        <request index="8"  response="11100001111000" foes="11100001111100" cont="0"/>
        <request index="9"  response="11100001110010" foes="11100001110010" cont="1"/>
        <request index="10" response="00000000000000" foes="00000001000010" cont="0"/>
        <request index="11" response="00001000000000" foes="00001111000110" cont="0"/>
        <request index="12" response="00001000000100" foes="00001111000110" cont="0"/>
        <request index="13" response="00001000111100" foes="00001100111110" cont="1"/>
    </junction>
    <junction id="N0" type="dead_end" x="108.07" y="627.85" incLanes="J03_N0_0" intLanes="" shape="108.07,627.85 111.27,627.85 108.07,627.85"/>
    <junction id="N1" type="dead_end" x="267.31" y="637.44" incLanes="J13_N1_0" intLanes="" shape="267.31,637.44 270.51,637.44 267.31,637.44"/>
    <junction id="N2" type="dead_end" x="410.11" y="669.95" incLanes="J23_N2_0" intLanes="" shape="410.11,669.95 413.31,669.95 410.11,669.95"/>
    <junction id="S0" type="dead_end" x="93.74" y="-31.30" incLanes="J00_S0_0" intLanes="" shape="93.74,-31.30 90.54,-31.30 93.74,-31.30"/>
    <junction id="S1" type="dead_end" x="254.97" y="-36.89" incLanes="J10_S1_0" intLanes="" shape="254.97,-36.89 251.77,-36.89 254.97,-36.89"/>
    <junction id="S2" type="dead_end" x="425.79" y="-2.88" incLanes="J20_S2_0" intLanes="" shape="425.79,-2.88 422.59,-2.88 425.79,-2.88"/>
    <junction id="W0" type="dead_end" x="-26.26" y="88.70" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="-26.26,88.70 -26.26,95.10 -26.26,88.70"/>
    <junction id="W1" type="dead_end" x="-4.48" y="230.40" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="-4.48,230.40 -4.48,236.80 -4.48,230.40"/>
    <junction id="W2" type="dead_end" x="-14.93" y="355.19" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="-14.93,355.19 -14.93,361.59 -14.93,355.19"/>
    <junction id="W3" type="dead_end" x="-11.93" y="507.85" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="-11.93,507.85 -11.93,514.25 -11.93,507.85"/>

    <junction id=":J01_14_0" type="internal" x="119.34" y="230.53" incLanes=":J01_3_0 W1_J01_0 W1_J01_1" intLanes=":J01_5_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_8_1 :J01_12_0 :J01_13_0"/>
    <junction id=":J01_15_0" type="internal" x="115.40" y="225.68" incLanes=":J01_6_0 J02_J01_0" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_8_0 :J01_8_1 :J01_10_0 :J01_11_0 :J01_12_0"/>
    <junction id=":J01_16_0" type="internal" x="111.20" y="229.50" incLanes=":J01_10_0 J11_J01_0 J11_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_5_0 :J01_6_0 :J01_12_0 :J01_13_0"/>
    <junction id=":J01_17_0" type="internal" x="113.90" y="236.19" incLanes=":J01_13_0 J00_J01_0" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_4_0 :J01_5_0 :J01_8_0 :J01_8_1 :J01_10_0"/>
    <junction id=":J03_14_0" type="internal" x="107.05" y="513.11" incLanes=":J03_2_0 J02_J03_0" intLanes=":J03_4_0 :J03_4_1 :J03_6_0 :J03_7_0 :J03_8_0 :J03_11_0 :J03_11_1 :J03_13_0"/>
    <junction id=":J03_15_0" type="internal" x="112.24" y="509.08" incLanes=":J03_6_0 W3_J03_0 W3_J03_1" intLanes=":J03_1_0 :J03_2_0 :J03_8_0 :J03_9_0 :J03_10_0 :J03_11_0 :J03_11_1"/>
    <junction id=":J03_16_0" type="internal" x="108.86" y="503.00" incLanes=":J03_9_0 N0_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_4_0 :J03_4_1 :J03_6_0 :J03_11_0 :J03_11_1 :J03_13_0"/>
    <junction id=":J03_17_0" type="internal" x="104.65" y="507.01" incLanes=":J03_13_0 J13_J03_0 J13_J03_1" intLanes=":J03_1_0 :J03_2_0 :J03_3_0 :J03_4_0 :J03_4_1 :J03_8_0 :J03_9_0"/>
    <junction id=":J10_14_0" type="internal" x="255.44" y="88.97" incLanes=":J10_2_0 S1_J10_0" intLanes=":J10_4_0 :J10_4_1 :J10_6_0 :J10_7_0 :J10_8_0 :J10_11_0 :J10_11_1 :J10_13_0"/>
    <junction id=":J10_15_0" type="internal" x="256.09" y="77.48" incLanes=":J10_9_0 J11_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_4_1 :J10_6_0 :J10_11_0 :J10_11_1 :J10_13_0"/>
    <junction id=":J11_14_0" type="internal" x="281.68" y="199.73" incLanes=":J11_3_0 J01_J11_0 J01_J11_1" intLanes=":J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_8_1 :J11_12_0 :J11_13_0"/>
    <junction id=":J11_15_0" type="internal" x="273.40" y="198.85" incLanes=":J11_10_0 J21_J11_0 J21_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_5_0 :J11_6_0 :J11_12_0 :J11_13_0"/>
    <junction id=":J12_14_0" type="internal" x="275.00" y="326.18" incLanes=":J12_6_0 J13_J12_0" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_11_0 :J12_12_0"/>
    <junction id=":J12_15_0" type="internal" x="272.77" y="336.36" incLanes=":J12_13_0 J11_J12_0" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_4_0 :J12_5_0 :J12_8_0 :J12_8_1 :J12_10_0"/>
    <junction id=":J13_14_0" type="internal" x="271.35" y="519.28" incLanes=":J13_6_0 J03_J13_0 J03_J13_1" intLanes=":J13_1_0 :J13_2_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_11_1"/>
    <junction id=":J13_15_0" type="internal" x="263.68" y="516.37" incLanes=":J13_13_0 J23_J13_0 J23_J13_1" intLanes=":J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_8_0 :J13_9_0"/>
    <junction id=":J20_14_0" type="internal" x="429.37" y="117.97" incLanes=":J20_3_0 J10_J20_0 J10_J20_1" intLanes=":J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="426.41" y="112.22" incLanes=":J20_6_0 J21_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_8_0 :J20_8_1 :J20_10_0 :J20_11_0 :J20_12_0"/>
    <junction id=":J20_16_0" type="internal" x="421.64" y="115.39" incLanes=":J20_10_0 E0_J20_0 E0_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_5_0 :J20_6_0 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_17_0" type="internal" x="423.36" y="122.47" incLanes=":J20_13_0 S2_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0 :J20_5_0 :J20_8_0 :J20_8_1 :J20_10_0"/>
    <junction id=":J21_14_0" type="internal" x="407.69" y="202.64" incLanes=":J21_2_0 J20_J21_0" intLanes=":J21_4_0 :J21_4_1 :J21_6_0 :J21_7_0 :J21_8_0 :J21_11_0 :J21_11_1 :J21_13_0"/>
    <junction id=":J21_15_0" type="internal" x="411.54" y="199.80" incLanes=":J21_6_0 J11_J21_0 J11_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_11_0 :J21_11_1"/>
    <junction id=":J21_16_0" type="internal" x="409.55" y="191.71" incLanes=":J21_9_0 J22_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_11_0 :J21_11_1 :J21_13_0"/>
    <junction id=":J21_17_0" type="internal" x="403.79" y="198.03" incLanes=":J21_13_0 E1_J21_0 E1_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_8_0 :J21_9_0"/>
    <junction id=":J22_14_0" type="internal" x="454.11" y="353.56" incLanes=":J22_3_0 J12_J22_0 J12_J22_1" intLanes=":J22_5_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_8_1 :J22_12_0 :J22_13_0"/>
    <junction id=":J22_15_0" type="internal" x="446.14" y="351.21" incLanes=":J22_10_0 E2_J22_0 E2_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_5_0 :J22_6_0 :J22_12_0 :J22_13_0"/>
    <junction id=":J23_14_0" type="internal" x="409.46" y="554.49" incLanes=":J23_2_0 J22_J23_0" intLanes=":J23_4_0 :J23_4_1 :J23_6_0 :J23_7_0 :J23_8_0 :J23_11_0 :J23_11_1 :J23_13_0"/>
    <junction id=":J23_15_0" type="internal" x="414.74" y="550.83" incLanes=":J23_6_0 J13_J23_0 J13_J23_1" intLanes=":J23_1_0 :J23_2_0 :J23_8_0 :J23_9_0 :J23_10_0 :J23_11_0 :J23_11_1"/>
    <junction id=":J23_16_0" type="internal" x="412.46" y="544.09" incLanes=":J23_9_0 N2_J23_0" intLanes=":J23_0_0 :J23_1_0 :J23_4_0 :J23_4_1 :J23_6_0 :J23_11_0 :J23_11_1 :J23_13_0"/>
    <junction id=":J23_17_0" type="internal" x="406.81" y="548.25" incLanes=":J23_13_0 E3_J23_0 E3_J23_1" intLanes=":J23_1_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_4_1 :J23_8_0 :J23_9_0"/>

    <connection from="E0_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="o"/>
    <connection from="E0_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="o"/>
    <connection from="E0_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_1_1" tl="J20" linkIndex="2" dir="s" state="o"/>
    <connection from="E0_J20" to="J20_S2" fromLane="1" toLane="0" via=":J20_3_0" tl="J20" linkIndex="3" dir="l" state="o"/>
    <connection from="E1_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_3_0" tl="J21" linkIndex="3" dir="r" state="O"/>
    <connection from="E1_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_4_0" tl="J21" linkIndex="4" dir="s" state="O"/>
    <connection from="E1_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_4_1" tl="J21" linkIndex="5" dir="s" state="O"/>
    <connection from="E1_J21" to="J21_J20" fromLane="1" toLane="0" via=":J21_6_0" tl="J21" linkIndex="6" dir="l" state="o"/>
    <connection from="E2_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_0_0" dir="r" state="M"/>
    <connection from="E2_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_1_0" dir="s" state="M"/>
    <connection from="E2_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_1_1" dir="s" state="M"/>
    <connection from="E2_J22" to="J22_J21" fromLane="1" toLane="0" via=":J22_3_0" dir="l" state="m"/>
    <connection from="E3_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_3_0" tl="J23" linkIndex="3" dir="r" state="O"/>
    <connection from="E3_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_4_0" tl="J23" linkIndex="4" dir="s" state="O"/>
    <connection from="E3_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_4_1" tl="J23" linkIndex="5" dir="s" state="O"/>
    <connection from="E3_J23" to="J23_J22" fromLane="1" toLane="0" via=":J23_6_0" tl="J23" linkIndex="6" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_4_0" tl="J01" linkIndex="4" dir="r" state="O"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_5_0" tl="J01" linkIndex="5" dir="s" state="O"/>
    <connection from="J00_J01" to="J01_W1" fromLane="0" toLane="1" via=":J01_6_0" tl="J01" linkIndex="6" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_10_0" dir="r" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_11_0" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_11_1" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="0" via=":J10_13_0" dir="l" state="m"/>
    <connection from="J01_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_0_0" dir="r" state="w"/>
    <connection from="J01_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_1_0" dir="s" state="w"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="1" via=":J00_2_0" dir="l" state="w"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_7_0" dir="r" state="w"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_8_0" dir="s" state="w"/>
    <connection from="J01_J02" to="J02_W2" fromLane="0" toLane="1" via=":J02_9_0" dir="l" state="w"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_7_0" dir="r" state="M"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_8_0" dir="s" state="M"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_8_1" dir="s" state="M"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="0" via=":J11_10_0" dir="l" state="m"/>
    <connection from="J02_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_11_0" tl="J01" linkIndex="11" dir="r" state="O"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_12_0" tl="J01" linkIndex="12" dir="s" state="O"/>
    <connection from="J02_J01" to="J01_J11" fromLane="0" toLane="1" via=":J01_13_0" tl="J01" linkIndex="13" dir="l" state="o"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_7_0" tl="J03" linkIndex="7" dir="r" state="O"/>
    <connection from="J02_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_8_0" tl="J03" linkIndex="8" dir="s" state="O"/>
    <connection from="J02_J03" to="J03_W3" fromLane="0" toLane="1" via=":J03_9_0" tl="J03" linkIndex="9" dir="l" state="o"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_7_0" dir="r" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_8_0" dir="s" state="m"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_8_1" dir="s" state="m"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="0" via=":J12_10_0" dir="l" state="m"/>
    <connection from="J03_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_0_0" dir="r" state="w"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_1_0" dir="s" state="w"/>
    <connection from="J03_J02" to="J02_J12" fromLane="0" toLane="1" via=":J02_2_0" dir="l" state="w"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_10_0" dir="r" state="M"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_11_0" dir="s" state="M"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_11_1" dir="s" state="M"/>
    <connection from="J03_J13" to="J13_N1" fromLane="1" toLane="0" via=":J13_13_0" dir="l" state="m"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_3_0" dir="r" state="w"/>
    <connection from="J10_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_4_0" dir="s" state="w"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_4_1" dir="s" state="w"/>
    <connection from="J10_J00" to="J00_S0" fromLane="1" toLane="0" via=":J00_6_0" dir="l" state="w"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_4_0" dir="r" state="s"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_5_0" dir="s" state="s"/>
    <connection from="J10_J11" to="J11_J01" fromLane="0" toLane="1" via=":J11_6_0" dir="l" state="s"/>
    <connection from="J10_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_7_0" tl="J20" linkIndex="7" dir="r" state="o"/>
    <connection from="J10_J20" to="J20_E0" fromLane="0" toLane="0" via=":J20_8_0" tl="J20" linkIndex="8" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_E0" fromLane="1" toLane="1" via=":J20_8_1" tl="J20" linkIndex="9" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="0" via=":J20_10_0" tl="J20" linkIndex="10" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_1_1" tl="J01" linkIndex="2" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="0" via=":J01_3_0" tl="J01" linkIndex="3" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_0_0" dir="r" state="M"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_1_0" dir="s" state="M"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="1" via=":J10_2_0" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_4_0" dir="r" state="M"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_5_0" dir="s" state="M"/>
    <connection from="J11_J12" to="J12_J02" fromLane="0" toLane="1" via=":J12_6_0" dir="l" state="m"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_10_0" tl="J21" linkIndex="10" dir="r" state="O"/>
    <connection from="J11_J21" to="J21_E1" fromLane="0" toLane="0" via=":J21_11_0" tl="J21" linkIndex="11" dir="s" state="O"/>
    <connection from="J11_J21" to="J21_E1" fromLane="1" toLane="1" via=":J21_11_1" tl="J21" linkIndex="12" dir="s" state="O"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="0" via=":J21_13_0" tl="J21" linkIndex="13" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_3_0" dir="r" state="w"/>
    <connection from="J12_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_4_0" dir="s" state="w"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_4_1" dir="s" state="w"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="0" via=":J02_6_0" dir="l" state="w"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_11_0" dir="r" state="s"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_12_0" dir="s" state="s"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="1" via=":J11_13_0" dir="l" state="s"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_7_0" dir="r" state="m"/>
    <connection from="J12_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_8_0" dir="s" state="m"/>
    <connection from="J12_J13" to="J13_J03" fromLane="0" toLane="1" via=":J13_9_0" dir="l" state="m"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_7_0" dir="r" state="M"/>
    <connection from="J12_J22" to="J22_E2" fromLane="0" toLane="0" via=":J22_8_0" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_E2" fromLane="1" toLane="1" via=":J22_8_1" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="0" via=":J22_10_0" dir="l" state="m"/>
    <connection from="J13_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_3_0" tl="J03" linkIndex="3" dir="r" state="o"/>
    <connection from="J13_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_4_0" tl="J03" linkIndex="4" dir="s" state="o"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_4_1" tl="J03" linkIndex="5" dir="s" state="o"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="0" via=":J03_6_0" tl="J03" linkIndex="6" dir="l" state="o"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_11_0" dir="r" state="M"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_12_0" dir="s" state="M"/>
    <connection from="J13_J12" to="J12_J22" fromLane="0" toLane="1" via=":J12_13_0" dir="l" state="m"/>
    <connection from="J13_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_10_0" tl="J23" linkIndex="10" dir="r" state="O"/>
    <connection from="J13_J23" to="J23_E3" fromLane="0" toLane="0" via=":J23_11_0" tl="J23" linkIndex="11" dir="s" state="O"/>
    <connection from="J13_J23" to="J23_E3" fromLane="1" toLane="1" via=":J23_11_1" tl="J23" linkIndex="12" dir="s" state="O"/>
    <connection from="J13_J23" to="J23_N2" fromLane="1" toLane="0" via=":J23_13_0" tl="J23" linkIndex="13" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_3_0" dir="r" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_4_0" dir="s" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_4_1" dir="s" state="m"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="0" via=":J10_6_0" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_E1" fromLane="0" toLane="0" via=":J21_7_0" tl="J21" linkIndex="7" dir="r" state="o"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_8_0" tl="J21" linkIndex="8" dir="s" state="o"/>
    <connection from="J20_J21" to="J21_J11" fromLane="0" toLane="1" via=":J21_9_0" tl="J21" linkIndex="9" dir="l" state="o"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_0_0" dir="r" state="M"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_1_0" dir="s" state="M"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_1_1" dir="s" state="M"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="0" via=":J11_3_0" dir="l" state="m"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_11_0" tl="J20" linkIndex="11" dir="r" state="O"/>
    <connection from="J21_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_12_0" tl="J20" linkIndex="12" dir="s" state="O"/>
    <connection from="J21_J20" to="J20_E0" fromLane="0" toLane="1" via=":J20_13_0" tl="J20" linkIndex="13" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_E2" fromLane="0" toLane="0" via=":J22_4_0" dir="r" state="m"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_5_0" dir="s" state="m"/>
    <connection from="J21_J22" to="J22_J12" fromLane="0" toLane="1" via=":J22_6_0" dir="l" state="m"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_0_0" dir="r" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_1_0" dir="s" state="m"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_1_1" dir="s" state="m"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="0" via=":J12_3_0" dir="l" state="m"/>
    <connection from="J22_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_0_0" tl="J21" linkIndex="0" dir="r" state="o"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_1_0" tl="J21" linkIndex="1" dir="s" state="o"/>
    <connection from="J22_J21" to="J21_E1" fromLane="0" toLane="1" via=":J21_2_0" tl="J21" linkIndex="2" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_E3" fromLane="0" toLane="0" via=":J23_7_0" tl="J23" linkIndex="7" dir="r" state="o"/>
    <connection from="J22_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_8_0" tl="J23" linkIndex="8" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_J13" fromLane="0" toLane="1" via=":J23_9_0" tl="J23" linkIndex="9" dir="l" state="o"/>
    <connection from="J23_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_3_0" dir="r" state="M"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_4_0" dir="s" state="M"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_4_1" dir="s" state="M"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="0" via=":J13_6_0" dir="l" state="m"/>
    <connection from="J23_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_11_0" dir="r" state="m"/>
    <connection from="J23_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_12_0" dir="s" state="m"/>
    <connection from="J23_J22" to="J22_E2" fromLane="0" toLane="1" via=":J22_13_0" dir="l" state="m"/>
    <connection from="N0_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_0_0" tl="J03" linkIndex="0" dir="r" state="O"/>
    <connection from="N0_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_1_0" tl="J03" linkIndex="1" dir="s" state="O"/>
    <connection from="N0_J03" to="J03_J13" fromLane="0" toLane="1" via=":J03_2_0" tl="J03" linkIndex="2" dir="l" state="o"/>
    <connection from="N1_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_0_0" dir="r" state="m"/>
    <connection from="N1_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_1_0" dir="s" state="m"/>
    <connection from="N1_J13" to="J13_J23" fromLane="0" toLane="1" via=":J13_2_0" dir="l" state="m"/>
    <connection from="N2_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="o"/>
    <connection from="N2_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="o"/>
    <connection from="N2_J23" to="J23_E3" fromLane="0" toLane="1" via=":J23_2_0" tl="J23" linkIndex="2" dir="l" state="o"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_7_0" dir="r" state="w"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_8_0" dir="s" state="w"/>
    <connection from="S0_J00" to="J00_W0" fromLane="0" toLane="1" via=":J00_9_0" dir="l" state="w"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_7_0" dir="r" state="M"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_8_0" dir="s" state="M"/>
    <connection from="S1_J10" to="J10_J00" fromLane="0" toLane="1" via=":J10_9_0" dir="l" state="m"/>
    <connection from="S2_J20" to="J20_E0" fromLane="0" toLane="0" via=":J20_4_0" tl="J20" linkIndex="4" dir="r" state="O"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_5_0" tl="J20" linkIndex="5" dir="s" state="O"/>
    <connection from="S2_J20" to="J20_J10" fromLane="0" toLane="1" via=":J20_6_0" tl="J20" linkIndex="6" dir="l" state="o"/>
    <connection from="W0_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_10_0" dir="r" state="w"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_11_0" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_11_1" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="0" via=":J00_13_0" dir="l" state="w"/>
    <connection from="W1_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_7_0" tl="J01" linkIndex="7" dir="r" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_8_0" tl="J01" linkIndex="8" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_8_1" tl="J01" linkIndex="9" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J02" fromLane="1" toLane="0" via=":J01_10_0" tl="J01" linkIndex="10" dir="l" state="o"/>
    <connection from="W2_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_10_0" dir="r" state="w"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_11_0" dir="s" state="w"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_11_1" dir="s" state="w"/>
    <connection from="W2_J02" to="J02_J03" fromLane="1" toLane="0" via=":J02_13_0" dir="l" state="w"/>
    <connection from="W3_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_10_0" tl="J03" linkIndex="10" dir="r" state="o"/>
    <connection from="W3_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_11_0" tl="J03" linkIndex="11" dir="s" state="o"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_11_1" tl="J03" linkIndex="12" dir="s" state="o"/>
    <connection from="W3_J03" to="J03_N0" fromLane="1" toLane="0" via=":J03_13_0" tl="J03" linkIndex="13" dir="l" state="o"/>

    <connection from=":J00_0" to="J00_W0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_3" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_4" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_4" to="J00_W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_6" to="J00_S0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_7" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_8" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_9" to="J00_W0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_10" to="J00_S0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_11" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_13" to="J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_3" to="J01_J00" fromLane="0" toLane="0" via=":J01_14_0" dir="l" state="m"/>
    <connection from=":J01_14" to="J01_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_4" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_5" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_6" to="J01_W1" fromLane="0" toLane="1" via=":J01_15_0" dir="l" state="m"/>
    <connection from=":J01_15" to="J01_W1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_7" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_8" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_10" to="J01_J02" fromLane="0" toLane="0" via=":J01_16_0" dir="l" state="m"/>
    <connection from=":J01_16" to="J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_11" to="J01_W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_12" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_13" to="J01_J11" fromLane="0" toLane="1" via=":J01_17_0" dir="l" state="m"/>
    <connection from=":J01_17" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_2" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_3" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_4" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_4" to="J02_W2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_6" to="J02_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J02_7" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_8" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_9" to="J02_W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_10" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_13" to="J02_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="1" via=":J03_14_0" dir="l" state="m"/>
    <connection from=":J03_14" to="J03_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_6" to="J03_J02" fromLane="0" toLane="0" via=":J03_15_0" dir="l" state="m"/>
    <connection from=":J03_15" to="J03_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_7" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_8" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_9" to="J03_W3" fromLane="0" toLane="1" via=":J03_16_0" dir="l" state="m"/>
    <connection from=":J03_16" to="J03_W3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_10" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_11" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_13" to="J03_N0" fromLane="0" toLane="0" via=":J03_17_0" dir="l" state="m"/>
    <connection from=":J03_17" to="J03_N0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_2" to="J10_J20" fromLane="0" toLane="1" via=":J10_14_0" dir="l" state="m"/>
    <connection from=":J10_14" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_3" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_4" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_4" to="J10_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_6" to="J10_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_7" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_8" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_9" to="J10_J00" fromLane="0" toLane="1" via=":J10_15_0" dir="l" state="m"/>
    <connection from=":J10_15" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_10" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_11" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_3" to="J11_J10" fromLane="0" toLane="0" via=":J11_14_0" dir="l" state="m"/>
    <connection from=":J11_14" to="J11_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_4" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_5" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_7" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_8" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_10" to="J11_J12" fromLane="0" toLane="0" via=":J11_15_0" dir="l" state="m"/>
    <connection from=":J11_15" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_11" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_12" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_1" to="J12_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_3" to="J12_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_4" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_5" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_J02" fromLane="0" toLane="1" via=":J12_14_0" dir="l" state="m"/>
    <connection from=":J12_14" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_7" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_8" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_10" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_11" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_12" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J22" fromLane="0" toLane="1" via=":J12_15_0" dir="l" state="m"/>
    <connection from=":J12_15" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_6" to="J13_J12" fromLane="0" toLane="0" via=":J13_14_0" dir="l" state="m"/>
    <connection from=":J13_14" to="J13_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_7" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_8" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_9" to="J13_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_10" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_11" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_N1" fromLane="0" toLane="0" via=":J13_15_0" dir="l" state="m"/>
    <connection from=":J13_15" to="J13_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_S2" fromLane="0" toLane="0" via=":J20_14_0" dir="l" state="m"/>
    <connection from=":J20_14" to="J20_S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_4" to="J20_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_5" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_J10" fromLane="0" toLane="1" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_8" to="J20_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_10" to="J20_J21" fromLane="0" toLane="0" via=":J20_16_0" dir="l" state="m"/>
    <connection from=":J20_16" to="J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_11" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_12" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_E0" fromLane="0" toLane="1" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_E1" fromLane="0" toLane="1" via=":J21_14_0" dir="l" state="m"/>
    <connection from=":J21_14" to="J21_E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_4" to="J21_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_6" to="J21_J20" fromLane="0" toLane="0" via=":J21_15_0" dir="l" state="m"/>
    <connection from=":J21_15" to="J21_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_7" to="J21_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_8" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_9" to="J21_J11" fromLane="0" toLane="1" via=":J21_16_0" dir="l" state="m"/>
    <connection from=":J21_16" to="J21_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_10" to="J21_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_11" to="J21_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_J22" fromLane="0" toLane="0" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_1" to="J22_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_3" to="J22_J21" fromLane="0" toLane="0" via=":J22_14_0" dir="l" state="m"/>
    <connection from=":J22_14" to="J22_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_4" to="J22_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_5" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_6" to="J22_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_7" to="J22_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_8" to="J22_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_8" to="J22_E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_10" to="J22_J23" fromLane="0" toLane="0" via=":J22_15_0" dir="l" state="m"/>
    <connection from=":J22_15" to="J22_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_11" to="J22_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_12" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_13" to="J22_E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_E3" fromLane="0" toLane="1" via=":J23_14_0" dir="l" state="m"/>
    <connection from=":J23_14" to="J23_E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_3" to="J23_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_4" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_4" to="J23_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_6" to="J23_J22" fromLane="0" toLane="0" via=":J23_15_0" dir="l" state="m"/>
    <connection from=":J23_15" to="J23_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_7" to="J23_E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_8" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_9" to="J23_J13" fromLane="0" toLane="1" via=":J23_16_0" dir="l" state="m"/>
    <connection from=":J23_16" to="J23_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_10" to="J23_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_11" to="J23_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_11" to="J23_E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_13" to="J23_N2" fromLane="0" toLane="0" via=":J23_17_0" dir="l" state="m"/>
    <connection from=":J23_17" to="J23_N2" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
