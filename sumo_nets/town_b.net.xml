<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=477a463dd99a57f5a43efd5d20dca94079bdfc8c77581b746950a4fb570a987c netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="123.74,113.11,721.32,819.95" origBoundary="123.74,113.11,721.32,819.95" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="7.38" length="10.52" shape="243.80,249.64 243.00,246.95 241.52,245.04 239.36,243.88 236.54,243.50"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="13.89" length="21.53" shape="243.80,249.64 243.22,244.91 242.69,238.93 242.29,232.95 242.14,228.19"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="8.48" length="17.53" shape="243.80,249.64 243.57,244.16 244.81,240.20 247.50,237.75 251.66,236.82"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="6.27" length="9.04" shape="251.88,243.22 249.40,243.67 247.75,244.80 246.94,246.63 246.97,249.15"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="8.33" length="15.29" shape="251.88,243.22 236.54,243.50"/>
        <lane id=":J00_4_1" index="1" speed="8.33" length="15.29" shape="251.77,240.02 236.54,240.30"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="8.71" length="17.46" shape="251.77,240.02 247.56,239.41 244.55,237.23 242.74,233.49 242.14,228.19"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="6.57" length="9.48" shape="245.34,228.19 245.73,230.65 246.89,232.37 248.83,233.37 251.55,233.63"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="13.89" length="21.04" shape="245.34,228.19 245.49,232.88 245.87,238.69 246.39,244.50 246.97,249.15"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="8.70" length="16.95" shape="245.34,228.19 244.79,233.49 243.14,237.27 240.39,239.54 236.54,240.30"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="6.54" length="9.12" shape="236.54,233.90 238.99,233.54 240.74,232.47 241.79,230.69 242.14,228.19"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="8.33" length="15.07" shape="236.54,233.90 251.55,233.63"/>
        <lane id=":J00_11_1" index="1" speed="8.33" length="15.07" shape="236.54,237.10 251.66,236.82"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="9.36" length="17.52" shape="236.54,237.10 240.41,237.85 243.43,240.11 245.62,243.88 246.97,249.15"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="8.10" length="11.50" shape="273.75,383.69 270.65,384.67 268.36,386.25 266.89,388.42 266.22,391.19"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="16.26" shape="273.75,383.69 268.92,384.59 265.58,385.04 262.21,385.19 257.30,385.20"/>
        <lane id=":J01_1_1" index="1" speed="11.11" length="16.26" shape="273.14,380.55 268.49,381.42 265.27,381.84 262.03,381.99 257.30,382.00"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="8.69" length="3.80" shape="273.14,380.55 269.34,380.53"/>
    </edge>
    <edge id=":J01_14" function="internal">
        <lane id=":J01_14_0" index="0" speed="8.69" length="13.64" shape="269.34,380.53 269.11,380.53 265.95,378.73 263.67,375.16 262.27,369.80"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="6.53" length="9.39" shape="265.44,369.32 266.19,371.89 267.52,373.57 269.43,374.36 271.92,374.27"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="13.89" length="21.91" shape="265.44,369.32 265.94,374.12 266.27,380.24 266.38,386.36 266.22,391.19"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="8.44" length="6.41" shape="265.44,369.32 265.66,374.87 265.40,375.68"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" speed="8.44" length="11.34" shape="265.40,375.68 264.38,378.83 261.59,381.21 257.30,382.00"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="6.20" length="9.05" shape="257.30,375.60 259.81,375.24 261.47,374.15 262.30,372.34 262.27,369.80"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="11.11" length="15.03" shape="257.30,375.60 261.67,375.59 264.66,375.46 267.63,375.07 271.92,374.27"/>
        <lane id=":J01_8_1" index="1" speed="11.11" length="15.03" shape="257.30,378.80 261.85,378.79 264.97,378.65 268.06,378.24 272.53,377.41"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="8.62" length="3.97" shape="257.30,378.80 261.20,379.50"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" speed="8.62" length="13.72" shape="261.20,379.50 261.59,379.57 264.51,381.90 266.05,385.77 266.22,391.19"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="6.45" length="9.42" shape="263.03,390.92 262.85,388.42 261.84,386.63 259.99,385.56 257.30,385.20"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="13.89" length="21.16" shape="263.03,390.92 263.20,386.21 263.09,380.35 262.77,374.49 262.27,369.80"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="9.96" length="4.80" shape="263.03,390.92 263.90,386.19"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" speed="9.96" length="13.03" shape="263.90,386.19 264.00,385.63 265.90,381.61 268.75,378.87 272.53,377.41"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.55" length="9.03" shape="253.67,515.56 253.28,513.12 252.20,511.38 250.44,510.34 248.00,509.99"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="13.89" length="21.78" shape="253.67,515.56 253.69,510.75 253.85,504.67 254.11,498.59 254.42,493.79"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="9.44" length="18.28" shape="253.67,515.56 254.20,510.33 256.02,506.38 259.12,503.73 263.51,502.37"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="7.51" length="11.23" shape="264.42,508.70 261.07,509.54 258.70,510.95 257.30,512.93 256.87,515.49"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="11.11" length="16.27" shape="264.42,508.70 259.57,509.39 256.24,509.78 252.89,509.95 248.00,509.99"/>
        <lane id=":J02_4_1" index="1" speed="11.11" length="16.27" shape="263.96,505.53 259.25,506.21 256.01,506.59 252.75,506.75 248.00,506.79"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="8.35" length="18.21" shape="263.96,505.53 259.37,505.37 256.25,503.36 254.60,499.50 254.42,493.79"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="6.07" length="9.07" shape="257.61,494.06 257.76,496.63 258.72,498.34 260.48,499.20 263.05,499.20"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="13.89" length="21.45" shape="257.61,494.06 257.30,498.81 257.05,504.77 256.89,510.74 256.87,515.49"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="9.16" length="17.70" shape="257.61,494.06 256.61,499.63 254.67,503.61 251.80,505.99 248.00,506.79"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="7.12" length="10.31" shape="248.00,500.39 250.60,499.98 252.54,498.74 253.81,496.68 254.42,493.79"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="11.11" length="15.36" shape="248.00,500.39 252.48,500.35 255.55,500.20 258.61,499.84 263.05,499.20"/>
        <lane id=":J02_11_1" index="1" speed="11.11" length="15.36" shape="248.00,503.59 252.62,503.55 255.78,503.39 258.93,503.02 263.51,502.37"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="8.71" length="16.74" shape="248.00,503.59 251.79,504.33 254.54,506.57 256.23,510.29 256.87,515.49"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.59" length="9.30" shape="256.47,668.45 256.11,665.91 255.04,664.10 253.25,663.01 250.74,662.65"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="13.89" length="21.04" shape="256.47,668.45 256.26,647.42"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="8.57" length="5.38" shape="256.47,668.45 257.05,663.11"/>
    </edge>
    <edge id=":J03_14" function="internal">
        <lane id=":J03_14_0" index="0" speed="8.57" length="11.81" shape="257.05,663.11 258.79,659.37 261.69,657.23 265.74,656.71"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="6.38" length="9.04" shape="265.36,663.10 262.87,663.30 261.09,664.27 260.03,665.98 259.67,668.45"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="11.11" length="14.72" shape="265.36,663.10 250.74,662.65"/>
        <lane id=":J03_4_1" index="1" speed="11.11" length="14.72" shape="265.55,659.90 250.74,659.45"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="9.06" length="3.41" shape="265.55,659.90 262.24,659.08"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" speed="9.06" length="13.95" shape="262.24,659.08 261.58,658.92 258.70,656.51 256.93,652.68 256.26,647.42"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="7.01" length="10.01" shape="259.46,647.36 259.91,649.91 261.14,651.78 263.15,652.99 265.94,653.52"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="13.89" length="21.10" shape="259.46,647.36 259.67,668.45"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="8.64" length="5.69" shape="259.46,647.36 259.01,652.65 258.86,653.00"/>
    </edge>
    <edge id=":J03_16" function="internal">
        <lane id=":J03_16_0" index="0" speed="8.64" length="11.27" shape="258.86,653.00 257.40,656.43 254.65,658.69 250.74,659.45"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" speed="6.46" length="9.03" shape="250.74,653.05 253.20,652.70 254.94,651.64 255.96,649.88 256.26,647.42"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="11.11" length="15.10" shape="250.74,653.05 265.94,653.52"/>
        <lane id=":J03_11_1" index="1" speed="11.11" length="15.10" shape="250.74,656.25 265.74,656.71"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" speed="8.74" length="3.98" shape="250.74,656.25 254.65,657.01"/>
    </edge>
    <edge id=":J03_17" function="internal">
        <lane id=":J03_17_0" index="0" speed="8.74" length="13.14" shape="254.65,657.01 257.44,659.30 259.11,663.11 259.67,668.45"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="7.77" length="11.66" shape="405.82,245.45 404.78,242.18 403.15,239.87 400.95,238.53 398.16,238.15"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="8.33" length="22.79" shape="405.82,245.45 405.02,240.55 404.23,234.17 403.61,227.77 403.37,222.82"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="8.20" length="6.52" shape="405.82,245.45 405.32,239.31 405.44,238.97"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="8.20" length="12.93" shape="405.44,238.97 406.73,235.28 410.03,233.35 415.22,233.52"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="5.82" length="9.14" shape="413.97,239.80 411.31,239.64 409.58,240.43 408.80,242.15 408.96,244.82"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="8.33" length="16.34" shape="413.97,239.80 409.33,238.85 406.12,238.29 402.89,238.07 398.16,238.15"/>
        <lane id=":J10_4_1" index="1" speed="8.33" length="16.34" shape="414.60,236.66 409.74,235.67 406.38,235.09 403.00,234.87 398.05,234.95"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="8.33" length="19.56" shape="414.60,236.66 409.69,234.96 406.18,232.08 404.07,228.03 403.37,222.82"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="8.28" length="12.99" shape="406.57,222.82 407.15,225.43 408.89,227.57 411.79,229.22 415.85,230.38"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="8.33" length="22.15" shape="406.57,222.82 406.80,227.68 407.39,233.86 408.17,240.02 408.96,244.82"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="8.33" length="4.68" shape="406.57,222.82 406.09,227.48"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="8.33" length="11.98" shape="406.09,227.48 406.04,228.01 404.44,231.77 401.78,234.08 398.05,234.95"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="6.59" length="9.03" shape="397.83,228.55 400.25,228.12 401.98,227.02 403.02,225.26 403.37,222.82"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="8.33" length="17.82" shape="397.83,228.55 403.21,228.46 406.90,228.69 410.56,229.31 415.85,230.38"/>
        <lane id=":J10_11_1" index="1" speed="8.33" length="17.82" shape="397.94,231.75 403.10,231.66 406.64,231.89 410.15,232.49 415.22,233.52"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="8.33" length="18.65" shape="397.94,231.75 401.75,232.46 404.86,234.88 407.26,239.00 408.96,244.82"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.84" length="9.85" shape="435.25,353.62 432.81,354.02 431.04,355.25 429.93,357.29 429.49,360.15"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="11.11" length="15.10" shape="435.25,353.62 430.87,353.66 427.87,353.87 424.90,354.35 420.59,355.19"/>
        <lane id=":J11_1_1" index="1" speed="11.11" length="15.10" shape="435.25,350.42 430.69,350.46 427.56,350.68 424.47,351.17 419.98,352.05"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="9.44" length="3.63" shape="435.25,350.42 431.68,349.73"/>
    </edge>
    <edge id=":J11_14" function="internal">
        <lane id=":J11_14_0" index="0" speed="9.44" length="13.45" shape="431.68,349.73 431.48,349.69 428.45,347.54 426.17,343.94 424.63,338.91"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="7.46" length="10.35" shape="427.77,338.28 428.67,340.79 430.22,342.58 432.42,343.65 435.26,344.02"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="8.33" length="21.97" shape="427.77,338.28 428.48,343.06 429.06,349.18 429.43,355.32 429.49,360.15"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="8.93" length="18.04" shape="427.77,338.28 428.18,343.56 427.01,347.62 424.28,350.45 419.98,352.05"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="6.88" length="10.27" shape="418.76,345.76 421.75,344.83 423.72,343.37 424.68,341.40 424.63,338.91"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="11.11" length="16.33" shape="418.76,345.76 423.61,344.82 426.95,344.29 430.33,344.06 435.26,344.02"/>
        <lane id=":J11_8_1" index="1" speed="11.11" length="16.33" shape="419.37,348.91 424.04,348.00 427.26,347.49 430.51,347.26 435.26,347.22"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="8.35" length="4.03" shape="419.37,348.91 423.40,348.85"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" speed="8.35" length="14.17" shape="423.40,348.85 423.96,348.84 427.18,350.69 429.02,354.46 429.49,360.15"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="6.08" length="9.07" shape="426.29,360.05 426.01,357.49 424.96,355.83 423.16,355.06 420.59,355.19"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" speed="8.33" length="21.23" shape="426.29,360.05 426.24,355.33 425.89,349.44 425.33,343.58 424.63,338.91"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="8.94" length="17.53" shape="426.29,360.05 427.01,354.43 428.74,350.42 431.49,348.01 435.26,347.22"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="6.42" length="9.34" shape="431.04,486.72 428.53,486.79 426.71,487.72 425.57,489.50 425.12,492.14"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="11.11" length="15.26" shape="431.04,486.72 426.67,486.23 423.65,486.11 420.63,486.35 416.28,486.95"/>
        <lane id=":J12_1_1" index="1" speed="11.11" length="15.26" shape="431.42,483.54 426.81,483.02 423.62,482.89 420.43,483.15 415.82,483.78"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="9.06" length="17.24" shape="431.42,483.54 427.44,482.33 424.65,479.80 423.05,475.97 422.64,470.82"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="7.02" length="9.97" shape="425.84,470.93 426.17,473.37 427.34,475.22 429.35,476.50 432.20,477.19"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="8.33" length="21.22" shape="425.84,470.93 425.12,492.14"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="9.56" length="5.33" shape="425.84,470.93 425.07,476.03 425.00,476.18"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" speed="9.56" length="12.60" shape="425.00,476.18 423.15,479.88 420.06,482.46 415.82,483.78"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="7.65" length="11.16" shape="414.91,477.45 418.23,476.63 420.62,475.25 422.09,473.32 422.64,470.82"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="11.11" length="16.96" shape="414.91,477.45 420.02,476.74 423.55,476.47 427.08,476.61 432.20,477.19"/>
        <lane id=":J12_8_1" index="1" speed="11.11" length="16.96" shape="415.37,480.62 420.22,479.95 423.58,479.68 426.94,479.82 431.81,480.37"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="8.40" length="17.90" shape="415.37,480.62 419.81,480.79 422.91,482.77 424.68,486.55 425.12,492.14"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="6.16" length="9.05" shape="421.92,492.02 421.64,489.49 420.61,487.80 418.82,486.95 416.28,486.95"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="8.33" length="21.21" shape="421.92,492.02 422.64,470.82"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="8.60" length="5.73" shape="421.92,492.02 422.71,486.49 422.77,486.36"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" speed="8.60" length="11.93" shape="422.77,486.36 424.62,482.70 427.65,480.66 431.81,480.37"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="7.07" length="10.35" shape="415.71,678.73 415.33,675.83 414.20,673.71 412.32,672.36 409.68,671.79"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="8.33" length="21.83" shape="415.71,678.73 416.08,656.91"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="8.35" length="18.20" shape="415.71,678.73 416.36,673.06 418.33,669.36 421.60,667.61 426.19,667.82"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="6.08" length="9.07" shape="424.77,674.06 422.20,673.85 420.37,674.56 419.28,676.19 418.91,678.73"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="11.11" length="15.55" shape="424.77,674.06 420.34,673.06 417.29,672.46 414.20,672.10 409.68,671.79"/>
        <lane id=":J13_4_1" index="1" speed="11.11" length="15.55" shape="425.48,670.94 420.90,669.90 417.74,669.29 414.55,668.91 409.87,668.59"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="9.72" length="4.44" shape="425.48,670.94 421.35,669.28"/>
    </edge>
    <edge id=":J13_14" function="internal">
        <lane id=":J13_14_0" index="0" speed="9.72" length="14.09" shape="421.35,669.28 421.21,669.23 418.22,666.32 416.51,662.21 416.08,656.91"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="7.90" length="11.83" shape="419.28,657.02 419.68,659.71 421.08,661.89 423.49,663.55 426.90,664.70"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="8.33" length="21.71" shape="419.28,657.02 418.91,678.73"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="8.63" length="16.99" shape="419.28,657.02 418.53,662.29 416.71,665.97 413.82,668.07 409.87,668.59"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="6.45" length="9.03" shape="410.25,662.21 412.73,662.00 414.52,661.05 415.64,659.35 416.08,656.91"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="11.11" length="16.60" shape="410.25,662.21 415.24,662.55 418.65,662.94 422.02,663.59 426.90,664.70"/>
        <lane id=":J13_11_1" index="1" speed="11.11" length="16.60" shape="410.06,665.40 414.90,665.73 418.19,666.12 421.46,666.75 426.19,667.82"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="9.11" length="3.75" shape="410.06,665.40 413.68,666.37"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" speed="9.11" length="14.12" shape="413.68,666.37 413.93,666.43 416.70,669.00 418.36,673.10 418.91,678.73"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="7.73" length="10.83" shape="582.99,271.92 579.98,272.28 577.63,273.37 575.95,275.18 574.93,277.72"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="8.33" length="16.34" shape="582.99,271.92 578.05,271.87 574.68,271.65 571.33,271.12 566.48,270.16"/>
        <lane id=":J20_1_1" index="1" speed="8.33" length="16.34" shape="582.99,268.72 578.24,268.67 574.99,268.46 571.77,267.95 567.10,267.02"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="8.83" length="3.70" shape="582.99,268.72 579.37,267.97"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.83" length="13.80" shape="579.37,267.97 579.14,267.92 576.39,265.53 574.74,261.54 574.19,255.96"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.71" length="9.65" shape="577.39,255.96 577.74,258.74 578.79,260.73 580.54,261.92 582.99,262.32"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="11.11" length="21.93" shape="577.39,255.96 577.17,260.78 576.59,266.89 575.80,272.97 574.93,277.72"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.38" length="6.39" shape="577.39,255.96 576.75,261.57 576.41,262.22"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.38" length="11.64" shape="576.41,262.22 574.82,265.28 571.60,267.10 567.10,267.02"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.12" length="9.06" shape="568.35,260.75 570.91,260.88 572.73,260.13 573.83,258.49 574.19,255.96"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="8.33" length="15.08" shape="568.35,260.75 572.65,261.60 575.62,262.07 578.61,262.28 582.99,262.32"/>
        <lane id=":J20_8_1" index="1" speed="8.33" length="15.08" shape="567.73,263.88 572.21,264.77 575.30,265.26 578.43,265.48 582.99,265.52"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="8.81" length="4.19" shape="567.73,263.88 571.64,265.39"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="8.81" length="13.70" shape="571.64,265.39 571.93,265.50 574.53,268.34 575.53,272.41 574.93,277.72"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="6.71" length="9.94" shape="571.82,276.99 571.97,274.50 571.13,272.53 569.30,271.08 566.48,270.16"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" speed="11.11" length="21.19" shape="571.82,276.99 572.67,272.35 573.43,266.52 573.98,260.67 574.19,255.96"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="9.65" length="4.78" shape="571.82,276.99 573.36,272.47"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="9.65" length="12.61" shape="573.36,272.47 573.53,271.97 575.96,268.39 579.12,266.24 582.99,265.52"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="7.94" length="10.92" shape="558.20,360.49 556.99,357.53 555.34,355.40 553.24,354.13 550.70,353.71"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="11.11" length="23.10" shape="558.20,360.49 557.34,355.56 556.91,349.03 556.96,342.48 557.54,337.51"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="8.29" length="7.98" shape="558.20,360.49 557.23,354.73 557.69,352.64"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" speed="8.29" length="10.63" shape="557.69,352.64 558.15,350.61 560.97,348.13 565.69,347.31"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="5.98" length="9.08" shape="565.69,353.71 563.11,354.08 561.52,355.18 560.90,357.02 561.27,359.60"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="11.11" length="14.98" shape="565.69,353.71 550.70,353.71"/>
        <lane id=":J21_4_1" index="1" speed="11.11" length="14.98" shape="565.69,350.51 550.71,350.51"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.40" length="4.21" shape="565.69,350.51 561.54,349.80"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" speed="8.40" length="14.33" shape="561.54,349.80 560.97,349.70 558.04,347.26 556.89,343.20 557.54,337.51"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="6.15" length="9.37" shape="560.65,338.25 560.45,340.81 561.22,342.64 562.97,343.74 565.69,344.11"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="11.11" length="21.48" shape="560.65,338.25 560.07,342.96 560.01,348.95 560.42,354.92 561.27,359.60"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="9.54" length="3.64" shape="560.65,338.25 559.55,341.71"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" speed="9.54" length="13.36" shape="559.55,341.71 558.94,343.61 556.72,347.44 553.97,349.74 550.71,350.51"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="7.55" length="10.32" shape="550.71,344.11 553.11,343.70 555.05,342.46 556.52,340.40 557.54,337.51"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="11.11" length="14.98" shape="550.71,344.11 565.69,344.11"/>
        <lane id=":J21_11_1" index="1" speed="11.11" length="14.98" shape="550.71,347.31 565.69,347.31"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="9.87" length="3.16" shape="550.71,347.31 553.79,348.03"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" speed="9.87" length="14.15" shape="553.79,348.03 553.99,348.08 556.84,350.38 559.27,354.22 561.27,359.60"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="7.27" length="9.72" shape="607.25,507.52 604.85,507.89 602.96,509.02 601.58,510.89 600.70,513.51"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="11.11" length="16.54" shape="607.25,507.52 602.29,507.46 598.89,507.26 595.51,506.87 590.58,506.24"/>
        <lane id=":J22_1_1" index="1" speed="11.11" length="16.54" shape="607.25,504.32 602.40,504.26 599.09,504.06 595.79,503.68 590.97,503.07"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="10.08" length="3.23" shape="607.25,504.32 604.11,503.56"/>
    </edge>
    <edge id=":J22_14" function="internal">
        <lane id=":J22_14_0" index="0" speed="10.08" length="14.88" shape="604.11,503.56 603.89,503.51 600.96,501.07 598.43,497.01 596.33,491.32"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="8.19" length="11.70" shape="599.40,490.43 600.71,493.71 602.46,496.05 604.64,497.45 607.25,497.92"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="11.11" length="23.22" shape="599.40,490.43 600.34,495.37 600.96,501.94 601.12,508.52 600.70,513.51"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="8.19" length="19.54" shape="599.40,490.43 600.43,496.53 599.36,500.67 596.21,502.85 590.97,503.07"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="5.81" length="9.14" shape="591.75,496.71 594.43,496.67 596.09,495.76 596.72,493.97 596.33,491.32"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="11.11" length="15.76" shape="591.75,496.71 596.33,497.30 599.48,497.67 602.64,497.86 607.25,497.92"/>
        <lane id=":J22_8_1" index="1" speed="11.11" length="15.76" shape="591.36,499.89 596.06,500.49 599.28,500.87 602.52,501.06 607.25,501.12"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" speed="8.96" length="4.96" shape="591.36,499.89 596.14,501.21"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" speed="8.96" length="14.26" shape="596.14,501.21 596.40,501.29 599.64,504.02 601.07,508.10 600.70,513.51"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="6.93" length="11.07" shape="597.57,512.86 597.57,510.34 596.41,508.40 594.08,507.03 590.58,506.24"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="11.11" length="21.68" shape="597.57,512.86 598.00,508.10 597.86,502.06 597.26,496.02 596.33,491.32"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="9.31" length="16.49" shape="597.57,512.86 599.09,507.72 601.21,504.05 603.93,501.85 607.25,501.12"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="7.68" length="10.78" shape="558.51,710.35 558.10,707.70 556.86,705.59 554.80,704.03 551.91,703.01"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="11.11" length="21.84" shape="558.51,710.35 558.73,705.54 559.29,699.46 560.04,693.40 560.84,688.65"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" speed="8.93" length="5.97" shape="558.51,710.35 559.15,705.10 559.46,704.49"/>
    </edge>
    <edge id=":J23_14" function="internal">
        <lane id=":J23_14_0" index="0" speed="8.93" length="11.95" shape="559.46,704.49 561.06,701.35 564.25,699.10 568.72,698.35"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="6.87" length="10.19" shape="568.72,704.75 565.65,705.10 563.46,706.15 562.15,707.90 561.71,710.35"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="11.11" length="16.60" shape="568.72,704.75 563.69,704.74 560.24,704.58 556.82,704.07 551.91,703.01"/>
        <lane id=":J23_4_1" index="1" speed="11.11" length="16.60" shape="568.72,701.55 563.90,701.54 560.59,701.39 557.33,700.90 552.62,699.89"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="8.37" length="4.04" shape="568.72,701.55 564.74,700.83"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" speed="8.37" length="14.04" shape="564.74,700.83 564.26,700.74 561.46,698.33 560.32,694.30 560.84,688.65"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="6.11" length="9.06" shape="563.97,689.31 563.81,691.86 564.54,693.69 566.18,694.78 568.72,695.15"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="11.11" length="21.18" shape="563.97,689.31 563.18,693.96 562.46,699.79 561.92,705.64 561.71,710.35"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" speed="8.79" length="5.02" shape="563.97,689.31 562.46,694.09"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" speed="8.79" length="12.57" shape="562.46,694.09 562.27,694.68 559.82,698.23 556.60,699.97 552.62,699.89"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" speed="6.66" length="9.64" shape="554.04,693.65 556.53,693.80 558.49,693.02 559.92,691.31 560.84,688.65"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" speed="11.11" length="15.17" shape="554.04,693.65 558.33,694.57 561.31,695.01 564.32,695.15 568.72,695.15"/>
        <lane id=":J23_11_1" index="1" speed="11.11" length="15.17" shape="553.33,696.77 557.83,697.74 560.95,698.20 564.11,698.34 568.72,698.35"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" speed="9.61" length="3.78" shape="553.33,696.77 556.81,698.25"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" speed="9.61" length="13.58" shape="556.81,698.25 557.00,698.33 559.62,701.12 561.19,705.12 561.71,710.35"/>
    </edge>

    <edge id="E0_J20" from="E0" to="J20" priority="2">
        <lane id="E0_J20_0" index="0" speed="8.33" length="112.80" shape="695.79,271.92 582.99,271.92"/>
        <lane id="E0_J20_1" index="1" speed="8.33" length="112.80" shape="695.79,268.72 582.99,268.72"/>
    </edge>
    <edge id="E1_J21" from="E1" to="J21" priority="3">
        <lane id="E1_J21_0" index="0" speed="11.11" length="110.80" shape="676.49,353.71 565.69,353.71"/>
        <lane id="E1_J21_1" index="1" speed="11.11" length="110.80" shape="676.49,350.51 565.69,350.51"/>
    </edge>
    <edge id="E2_J22" from="E2" to="J22" priority="2">
        <lane id="E2_J22_0" index="0" speed="11.11" length="114.07" shape="721.32,507.52 607.25,507.52"/>
        <lane id="E2_J22_1" index="1" speed="11.11" length="114.07" shape="721.32,504.32 607.25,504.32"/>
    </edge>
    <edge id="E3_J23" from="E3" to="J23" priority="3">
        <lane id="E3_J23_0" index="0" speed="11.11" length="111.39" shape="680.11,704.75 568.72,704.75"/>
        <lane id="E3_J23_1" index="1" speed="11.11" length="111.39" shape="680.11,701.55 568.72,701.55"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="3">
        <lane id="J00_J01_0" index="0" speed="13.89" length="121.57" shape="246.97,249.15 265.44,369.32"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2">
        <lane id="J00_J10_0" index="0" speed="8.33" length="146.37" shape="251.55,233.63 397.83,228.55"/>
        <lane id="J00_J10_1" index="1" speed="8.33" length="146.37" shape="251.66,236.82 397.94,231.75"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="3">
        <lane id="J00_S0_0" index="0" speed="13.89" length="109.49" shape="242.14,228.19 242.14,118.70"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="2">
        <lane id="J00_W0_0" index="0" speed="8.33" length="112.80" shape="236.54,243.50 123.74,243.50"/>
        <lane id="J00_W0_1" index="1" speed="8.33" length="112.80" shape="236.54,240.30 123.74,240.30"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="3">
        <lane id="J01_J00_0" index="0" speed="13.89" length="121.57" shape="262.27,369.80 243.80,249.64"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="3">
        <lane id="J01_J02_0" index="0" speed="13.89" length="103.23" shape="266.22,391.19 257.61,494.06"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" speed="11.11" length="149.58" shape="271.92,374.27 418.76,345.76"/>
        <lane id="J01_J11_1" index="1" speed="11.11" length="149.58" shape="272.53,377.41 419.37,348.91"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="3">
        <lane id="J01_W1_0" index="0" speed="11.11" length="111.78" shape="257.30,385.20 145.52,385.20"/>
        <lane id="J01_W1_1" index="1" speed="11.11" length="111.78" shape="257.30,382.00 145.52,382.00"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="3">
        <lane id="J02_J01_0" index="0" speed="13.89" length="103.23" shape="254.42,493.79 263.03,390.92"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="3">
        <lane id="J02_J03_0" index="0" speed="13.89" length="131.89" shape="256.87,515.49 259.46,647.36"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="2">
        <lane id="J02_J12_0" index="0" speed="11.11" length="153.41" shape="263.05,499.20 414.91,477.45"/>
        <lane id="J02_J12_1" index="1" speed="11.11" length="153.41" shape="263.51,502.37 415.37,480.62"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="2">
        <lane id="J02_W2_0" index="0" speed="11.11" length="112.93" shape="248.00,509.99 135.07,509.99"/>
        <lane id="J02_W2_1" index="1" speed="11.11" length="112.93" shape="248.00,506.79 135.07,506.79"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="3">
        <lane id="J03_J02_0" index="0" speed="13.89" length="131.89" shape="256.26,647.42 253.67,515.56"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="3">
        <lane id="J03_J13_0" index="0" speed="11.11" length="144.58" shape="265.94,653.52 410.25,662.21"/>
        <lane id="J03_J13_1" index="1" speed="11.11" length="144.58" shape="265.74,656.71 410.06,665.40"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="3">
        <lane id="J03_N0_0" index="0" speed="13.89" length="109.40" shape="259.67,668.45 259.67,777.85"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="3">
        <lane id="J03_W3_0" index="0" speed="11.11" length="112.67" shape="250.74,662.65 138.07,662.65"/>
        <lane id="J03_W3_1" index="1" speed="11.11" length="112.67" shape="250.74,659.45 138.07,659.45"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="2">
        <lane id="J10_J00_0" index="0" speed="8.33" length="146.37" shape="398.16,238.15 251.88,243.22"/>
        <lane id="J10_J00_1" index="1" speed="8.33" length="146.37" shape="398.05,234.95 251.77,240.02"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="3">
        <lane id="J10_J11_0" index="0" speed="8.33" length="95.33" shape="408.96,244.82 427.77,338.28"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2">
        <lane id="J10_J20_0" index="0" speed="8.33" length="155.50" shape="415.85,230.38 568.35,260.75"/>
        <lane id="J10_J20_1" index="1" speed="8.33" length="155.50" shape="415.22,233.52 567.73,263.88"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="3">
        <lane id="J10_S1_0" index="0" speed="8.33" length="109.71" shape="403.37,222.82 403.37,113.11"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="3">
        <lane id="J11_J01_0" index="0" speed="11.11" length="149.58" shape="420.59,355.19 273.75,383.69"/>
        <lane id="J11_J01_1" index="1" speed="11.11" length="149.58" shape="419.98,352.05 273.14,380.55"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="3">
        <lane id="J11_J10_0" index="0" speed="8.33" length="95.33" shape="424.63,338.91 405.82,245.45"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="3">
        <lane id="J11_J12_0" index="0" speed="8.33" length="110.84" shape="429.49,360.15 425.84,470.93"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" speed="11.11" length="115.45" shape="435.26,344.02 550.71,344.11"/>
        <lane id="J11_J21_1" index="1" speed="11.11" length="115.45" shape="435.26,347.22 550.71,347.31"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="2">
        <lane id="J12_J02_0" index="0" speed="11.11" length="153.41" shape="416.28,486.95 264.42,508.70"/>
        <lane id="J12_J02_1" index="1" speed="11.11" length="153.41" shape="415.82,483.78 263.96,505.53"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="3">
        <lane id="J12_J11_0" index="0" speed="8.33" length="110.84" shape="422.64,470.82 426.29,360.05"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="3">
        <lane id="J12_J13_0" index="0" speed="8.33" length="164.99" shape="425.12,492.14 419.28,657.02"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="2">
        <lane id="J12_J22_0" index="0" speed="11.11" length="160.74" shape="432.20,477.19 591.75,496.71"/>
        <lane id="J12_J22_1" index="1" speed="11.11" length="160.74" shape="431.81,480.37 591.36,499.89"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="3">
        <lane id="J13_J03_0" index="0" speed="11.11" length="144.58" shape="409.68,671.79 265.36,663.10"/>
        <lane id="J13_J03_1" index="1" speed="11.11" length="144.58" shape="409.87,668.59 265.55,659.90"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="3">
        <lane id="J13_J12_0" index="0" speed="8.33" length="164.99" shape="416.08,656.91 421.92,492.02"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="3">
        <lane id="J13_J23_0" index="0" speed="11.11" length="130.40" shape="426.90,664.70 554.04,693.65"/>
        <lane id="J13_J23_1" index="1" speed="11.11" length="130.40" shape="426.19,667.82 553.33,696.77"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="3">
        <lane id="J13_N1_0" index="0" speed="8.33" length="108.71" shape="418.91,678.73 418.91,787.44"/>
    </edge>
    <edge id="J20_E0" from="J20" to="E0" priority="2">
        <lane id="J20_E0_0" index="0" speed="8.33" length="112.80" shape="582.99,262.32 695.79,262.32"/>
        <lane id="J20_E0_1" index="1" speed="8.33" length="112.80" shape="582.99,265.52 695.79,265.52"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="2">
        <lane id="J20_J10_0" index="0" speed="8.33" length="155.50" shape="566.48,270.16 413.97,239.80"/>
        <lane id="J20_J10_1" index="1" speed="8.33" length="155.50" shape="567.10,267.02 414.60,236.66"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" speed="11.11" length="62.19" shape="574.93,277.72 560.65,338.25"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" speed="11.11" length="108.84" shape="574.19,255.96 574.19,147.12"/>
    </edge>
    <edge id="J21_E1" from="J21" to="E1" priority="3">
        <lane id="J21_E1_0" index="0" speed="11.11" length="110.80" shape="565.69,344.11 676.49,344.11"/>
        <lane id="J21_E1_1" index="1" speed="11.11" length="110.80" shape="565.69,347.31 676.49,347.31"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="3">
        <lane id="J21_J11_0" index="0" speed="11.11" length="115.45" shape="550.70,353.71 435.25,353.62"/>
        <lane id="J21_J11_1" index="1" speed="11.11" length="115.45" shape="550.71,350.51 435.25,350.42"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" speed="11.11" length="62.19" shape="557.54,337.51 571.82,276.99"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" speed="11.11" length="136.27" shape="561.27,359.60 599.40,490.43"/>
    </edge>
    <edge id="J22_E2" from="J22" to="E2" priority="2">
        <lane id="J22_E2_0" index="0" speed="11.11" length="114.07" shape="607.25,497.92 721.32,497.92"/>
        <lane id="J22_E2_1" index="1" speed="11.11" length="114.07" shape="607.25,501.12 721.32,501.12"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="2">
        <lane id="J22_J12_0" index="0" speed="11.11" length="160.74" shape="590.58,506.24 431.04,486.72"/>
        <lane id="J22_J12_1" index="1" speed="11.11" length="160.74" shape="590.97,503.07 431.42,483.54"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" speed="11.11" length="136.27" shape="596.33,491.32 558.20,360.49"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" speed="11.11" length="179.59" shape="600.70,513.51 563.97,689.31"/>
    </edge>
    <edge id="J23_E3" from="J23" to="E3" priority="3">
        <lane id="J23_E3_0" index="0" speed="11.11" length="111.39" shape="568.72,695.15 680.11,695.15"/>
        <lane id="J23_E3_1" index="1" speed="11.11" length="111.39" shape="568.72,698.35 680.11,698.35"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="3">
        <lane id="J23_J13_0" index="0" speed="11.11" length="130.40" shape="551.91,703.01 424.77,674.06"/>
        <lane id="J23_J13_1" index="1" speed="11.11" length="130.40" shape="552.62,699.89 425.48,670.94"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="2">
        <lane id="J23_J22_0" index="0" speed="11.11" length="179.59" shape="560.84,688.65 597.57,512.86"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" speed="11.11" length="109.60" shape="561.71,710.35 561.71,819.95"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="3">
        <lane id="N0_J03_0" index="0" speed="13.89" length="109.40" shape="256.47,777.85 256.47,668.45"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="3">
        <lane id="N1_J13_0" index="0" speed="8.33" length="108.71" shape="415.71,787.44 415.71,678.73"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="2">
        <lane id="N2_J23_0" index="0" speed="11.11" length="109.60" shape="558.51,819.95 558.51,710.35"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="3">
        <lane id="S0_J00_0" index="0" speed="13.89" length="109.49" shape="245.34,118.70 245.34,228.19"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="3">
        <lane id="S1_J10_0" index="0" speed="8.33" length="109.71" shape="406.57,113.11 406.57,222.82"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" speed="11.11" length="108.84" shape="577.39,147.12 577.39,255.96"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="2">
        <lane id="W0_J00_0" index="0" speed="8.33" length="112.80" shape="123.74,233.90 236.54,233.90"/>
        <lane id="W0_J00_1" index="1" speed="8.33" length="112.80" shape="123.74,237.10 236.54,237.10"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" speed="11.11" length="111.78" shape="145.52,375.60 257.30,375.60"/>
        <lane id="W1_J01_1" index="1" speed="11.11" length="111.78" shape="145.52,378.80 257.30,378.80"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="2">
        <lane id="W2_J02_0" index="0" speed="11.11" length="112.93" shape="135.07,500.39 248.00,500.39"/>
        <lane id="W2_J02_1" index="1" speed="11.11" length="112.93" shape="135.07,503.59 248.00,503.59"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="3">
        <lane id="W3_J03_0" index="0" speed="11.11" length="112.67" shape="138.07,653.05 250.74,653.05"/>
        <lane id="W3_J03_1" index="1" speed="11.11" length="112.67" shape="138.07,656.25 250.74,656.25"/>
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

    <junction id="E0" type="dead_end" x="695.79" y="267.12" incLanes="J20_E0_0 J20_E0_1" intLanes="" shape="695.79,267.12 695.79,260.72 695.79,267.12"/>
    <junction id="E1" type="dead_end" x="676.49" y="348.91" incLanes="J21_E1_0 J21_E1_1" intLanes="" shape="676.49,348.91 676.49,342.51 676.49,348.91"/>
    <junction id="E2" type="dead_end" x="721.32" y="502.72" incLanes="J22_E2_0 J22_E2_1" intLanes="" shape="721.32,502.72 721.32,496.32 721.32,502.72"/>
    <junction id="E3" type="dead_end" x="680.11" y="699.95" incLanes="J23_E3_0 J23_E3_1" intLanes="" shape="680.11,699.95 680.11,693.55 680.11,699.95"/>
    <junction id="J00" type="allway_stop" x="243.74" y="238.70" incLanes="J01_J00_0 J10_J00_0 J10_J00_1 S0_J00_0 W0_J00_0 W0_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_4_1 :J00_6_0 :J00_7_0 :J00_8_0 :J00_9_0 :J00_10_0 :J00_11_0 :J00_11_1 :J00_13_0" shape="242.22,249.88 248.55,248.91 248.65,246.70 249.09,245.91 249.78,245.34 250.73,244.97 251.94,244.82 251.49,232.03 248.96,231.67 248.08,231.15 247.45,230.39 247.07,229.40 246.94,228.19 240.54,228.19 240.10,230.47 239.54,231.27 238.76,231.84 237.76,232.19 236.54,232.30 236.54,245.10 239.37,245.63 240.43,246.30 241.26,247.23 241.86,248.42">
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
    <junction id="J01" type="traffic_light" x="265.52" y="380.40" incLanes="J11_J01_0 J11_J01_1 J00_J01_0 W1_J01_0 W1_J01_1 J02_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_14_0 :J01_4_0 :J01_5_0 :J01_15_0 :J01_7_0 :J01_8_0 :J01_8_1 :J01_16_0 :J01_11_0 :J01_12_0 :J01_17_0" shape="274.06,385.26 271.62,372.70 269.36,372.63 268.50,372.17 267.83,371.43 267.33,370.39 267.02,369.07 260.69,370.05 260.58,372.24 260.15,373.01 259.45,373.56 258.50,373.89 257.30,374.00 257.30,386.80 259.75,387.24 260.57,387.80 261.13,388.57 261.42,389.57 261.44,390.79 267.82,391.32 268.69,388.46 269.58,387.34 270.77,386.44 272.26,385.74">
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
    <junction id="J02" type="allway_stop" x="255.07" y="505.19" incLanes="J03_J02_0 J12_J02_0 J12_J02_1 J01_J02_0 W2_J02_0 W2_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_6_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1 :J02_13_0" shape="252.07,515.59 258.47,515.46 259.12,512.98 259.97,512.03 261.18,511.26 262.73,510.68 264.64,510.28 262.83,497.61 260.67,497.49 259.94,497.04 259.46,496.35 259.21,495.40 259.20,494.19 252.82,493.66 252.10,496.51 251.40,497.51 250.49,498.22 249.35,498.65 248.00,498.79 248.00,511.59 250.23,512.03 251.01,512.59 251.59,513.37 251.94,514.37">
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
    <junction id="J03" type="traffic_light" x="258.07" y="657.85" incLanes="N0_J03_0 J13_J03_0 J13_J03_1 J02_J03_0 W3_J03_0 W3_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_14_0 :J03_3_0 :J03_4_0 :J03_4_1 :J03_15_0 :J03_7_0 :J03_8_0 :J03_16_0 :J03_10_0 :J03_11_0 :J03_11_1 :J03_17_0" shape="254.87,668.45 261.27,668.45 261.71,666.26 262.27,665.51 263.04,665.01 264.04,664.73 265.26,664.69 266.03,651.92 263.31,651.28 262.35,650.62 261.65,649.75 261.23,648.65 261.06,647.33 254.67,647.45 254.26,649.67 253.72,650.45 252.96,651.01 251.96,651.34 250.74,651.45 250.74,664.25 253.04,664.72 253.84,665.30 254.41,666.12 254.76,667.17">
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
    <junction id="J10" type="priority" x="404.97" y="233.11" incLanes="J11_J10_0 J20_J10_0 J20_J10_1 S1_J10_0 J00_J10_0 J00_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_14_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_6_0 :J10_7_0 :J10_8_0 :J10_15_0 :J10_10_0 :J10_11_0 :J10_11_1 :J10_13_0" shape="404.25,245.77 410.53,244.51 410.53,242.41 410.92,241.76 411.57,241.37 412.49,241.24 413.66,241.37 416.16,228.81 413.72,228.20 411.72,227.44 410.17,226.52 409.06,225.44 408.39,224.21 408.17,222.82 401.77,222.82 401.33,225.05 400.77,225.85 399.99,226.43 398.99,226.80 397.77,226.96 398.22,239.75 401.02,240.34 402.12,241.17 403.03,242.35 403.74,243.88">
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
    <junction id="J11" type="priority_stop" x="428.26" y="348.81" incLanes="J21_J11_0 J21_J11_1 J10_J11_0 J01_J11_0 J01_J11_1 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_14_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_8_1 :J11_15_0 :J11_11_0 :J11_12_0 :J11_13_0" shape="435.25,355.22 435.26,342.42 432.37,341.92 431.27,341.30 430.40,340.43 429.75,339.32 429.34,337.96 423.07,339.22 422.90,341.52 422.31,342.43 421.37,343.18 420.08,343.76 418.46,344.19 420.90,356.76 423.06,356.78 423.81,357.19 424.33,357.86 424.62,358.79 424.69,359.99 431.09,360.21 431.62,357.43 432.21,356.46 433.01,355.77 434.02,355.35">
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
    <junction id="J12" type="priority" x="423.91" y="481.01" incLanes="J22_J12_0 J22_J12_1 J11_J12_0 J02_J12_0 J02_J12_1 J13_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_1_1 :J12_3_0 :J12_4_0 :J12_5_0 :J12_14_0 :J12_7_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_11_0 :J12_12_0 :J12_15_0" shape="430.84,488.31 432.40,475.60 429.59,474.81 428.61,474.13 427.93,473.27 427.54,472.22 427.44,470.98 421.05,470.77 420.28,473.20 419.39,474.15 418.16,474.90 416.59,475.48 414.69,475.87 416.50,488.54 418.69,488.67 419.44,489.11 419.96,489.81 420.25,490.76 420.32,491.97 426.72,492.19 427.24,489.82 427.82,489.03 428.62,488.52 429.62,488.28">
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
    <junction id="J13" type="priority" x="417.31" y="667.44" incLanes="N1_J13_0 J23_J13_0 J23_J13_1 J12_J13_0 J03_J13_0 J03_J13_1" intLanes=":J13_0_0 :J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_14_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_11_1 :J13_15_0" shape="414.11,678.73 420.51,678.73 420.94,676.61 421.49,675.95 422.24,675.57 423.22,675.46 424.41,675.62 427.25,663.14 425.26,662.56 423.64,661.80 422.39,660.88 421.51,659.78 421.01,658.52 420.88,657.08 414.48,656.85 413.96,659.05 413.38,659.79 412.58,660.30 411.57,660.57 410.35,660.61 409.58,673.39 412.10,674.10 412.98,674.86 413.61,675.88 413.98,677.17">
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
    <junction id="J20" type="traffic_light" x="575.79" y="267.12" incLanes="E0_J20_0 E0_J20_1 S2_J20_0 J10_J20_0 J10_J20_1 J21_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_14_0 :J20_4_0 :J20_5_0 :J20_15_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_16_0 :J20_11_0 :J20_12_0 :J20_17_0" shape="582.99,273.52 582.99,260.72 580.77,260.19 579.99,259.53 579.43,258.60 579.10,257.41 578.99,255.96 572.59,255.96 572.15,258.09 571.61,258.76 570.85,259.17 569.87,259.30 568.67,259.18 566.17,271.73 568.85,272.72 569.70,273.45 570.21,274.35 570.40,275.40 570.26,276.62 576.49,278.09 577.69,275.55 578.65,274.66 579.86,274.03 581.30,273.65">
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
    <junction id="J21" type="traffic_light" x="556.49" y="348.91" incLanes="J22_J21_0 E1_J21_0 E1_J21_1 J20_J21_0 J11_J21_0 J11_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_14_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_15_0 :J21_7_0 :J21_8_0 :J21_16_0 :J21_10_0 :J21_11_0 :J21_11_1 :J21_17_0" shape="556.66,360.94 562.81,359.15 562.63,357.02 562.97,356.27 563.59,355.74 564.50,355.42 565.69,355.31 565.69,342.51 563.35,342.08 562.62,341.54 562.19,340.78 562.05,339.81 562.21,338.62 555.98,337.15 554.83,340.13 554.03,341.17 553.08,341.91 551.97,342.36 550.71,342.51 550.70,355.31 553.28,355.93 554.35,356.72 555.27,357.81 556.04,359.22">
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
    <junction id="J22" type="priority" x="601.32" y="502.72" incLanes="E2_J22_0 E2_J22_1 J21_J22_0 J12_J22_0 J12_J22_1 J23_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_14_0 :J22_4_0 :J22_5_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_8_1 :J22_15_0 :J22_11_0 :J22_12_0 :J22_13_0" shape="607.25,509.12 607.25,496.32 604.57,495.62 603.44,494.73 602.46,493.50 601.63,491.92 600.94,489.98 594.80,491.77 594.98,493.85 594.64,494.53 594.03,494.97 593.13,495.17 591.94,495.12 590.39,507.83 593.87,508.70 595.01,509.40 595.74,510.27 596.07,511.31 596.00,512.53 602.27,513.84 603.26,511.22 604.01,510.30 604.92,509.64 606.00,509.25">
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
    <junction id="J23" type="traffic_light" x="560.11" y="699.95" incLanes="N2_J23_0 E3_J23_0 E3_J23_1 J22_J23_0 J13_J23_0 J13_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_14_0 :J23_3_0 :J23_4_0 :J23_4_1 :J23_15_0 :J23_7_0 :J23_8_0 :J23_16_0 :J23_10_0 :J23_11_0 :J23_11_1 :J23_17_0" shape="556.91,710.35 563.31,710.35 563.91,708.13 564.66,707.35 565.71,706.79 567.06,706.46 568.72,706.35 568.72,693.55 566.59,693.11 565.92,692.57 565.52,691.81 565.40,690.83 565.53,689.63 559.27,688.33 558.30,690.81 557.57,691.59 556.67,692.06 555.62,692.23 554.40,692.09 551.56,704.57 554.53,705.75 555.57,706.62 556.32,707.68 556.76,708.92">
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
    <junction id="N0" type="dead_end" x="258.07" y="777.85" incLanes="J03_N0_0" intLanes="" shape="258.07,777.85 261.27,777.85 258.07,777.85"/>
    <junction id="N1" type="dead_end" x="417.31" y="787.44" incLanes="J13_N1_0" intLanes="" shape="417.31,787.44 420.51,787.44 417.31,787.44"/>
    <junction id="N2" type="dead_end" x="560.11" y="819.95" incLanes="J23_N2_0" intLanes="" shape="560.11,819.95 563.31,819.95 560.11,819.95"/>
    <junction id="S0" type="dead_end" x="243.74" y="118.70" incLanes="J00_S0_0" intLanes="" shape="243.74,118.70 240.54,118.70 243.74,118.70"/>
    <junction id="S1" type="dead_end" x="404.97" y="113.11" incLanes="J10_S1_0" intLanes="" shape="404.97,113.11 401.77,113.11 404.97,113.11"/>
    <junction id="S2" type="dead_end" x="575.79" y="147.12" incLanes="J20_S2_0" intLanes="" shape="575.79,147.12 572.59,147.12 575.79,147.12"/>
    <junction id="W0" type="dead_end" x="123.74" y="238.70" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="123.74,238.70 123.74,245.10 123.74,238.70"/>
    <junction id="W1" type="dead_end" x="145.52" y="380.40" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="145.52,380.40 145.52,386.80 145.52,380.40"/>
    <junction id="W2" type="dead_end" x="135.07" y="505.19" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="135.07,505.19 135.07,511.59 135.07,505.19"/>
    <junction id="W3" type="dead_end" x="138.07" y="657.85" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="138.07,657.85 138.07,664.25 138.07,657.85"/>

    <junction id=":J01_14_0" type="internal" x="269.34" y="380.53" incLanes=":J01_3_0 W1_J01_0 W1_J01_1" intLanes=":J01_5_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_8_1 :J01_12_0 :J01_13_0"/>
    <junction id=":J01_15_0" type="internal" x="265.40" y="375.68" incLanes=":J01_6_0 J02_J01_0" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_8_0 :J01_8_1 :J01_10_0 :J01_11_0 :J01_12_0"/>
    <junction id=":J01_16_0" type="internal" x="261.20" y="379.50" incLanes=":J01_10_0 J11_J01_0 J11_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_5_0 :J01_6_0 :J01_12_0 :J01_13_0"/>
    <junction id=":J01_17_0" type="internal" x="263.90" y="386.19" incLanes=":J01_13_0 J00_J01_0" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_4_0 :J01_5_0 :J01_8_0 :J01_8_1 :J01_10_0"/>
    <junction id=":J03_14_0" type="internal" x="257.05" y="663.11" incLanes=":J03_2_0 J02_J03_0" intLanes=":J03_4_0 :J03_4_1 :J03_6_0 :J03_7_0 :J03_8_0 :J03_11_0 :J03_11_1 :J03_13_0"/>
    <junction id=":J03_15_0" type="internal" x="262.24" y="659.08" incLanes=":J03_6_0 W3_J03_0 W3_J03_1" intLanes=":J03_1_0 :J03_2_0 :J03_8_0 :J03_9_0 :J03_10_0 :J03_11_0 :J03_11_1"/>
    <junction id=":J03_16_0" type="internal" x="258.86" y="653.00" incLanes=":J03_9_0 N0_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_4_0 :J03_4_1 :J03_6_0 :J03_11_0 :J03_11_1 :J03_13_0"/>
    <junction id=":J03_17_0" type="internal" x="254.65" y="657.01" incLanes=":J03_13_0 J13_J03_0 J13_J03_1" intLanes=":J03_1_0 :J03_2_0 :J03_3_0 :J03_4_0 :J03_4_1 :J03_8_0 :J03_9_0"/>
    <junction id=":J10_14_0" type="internal" x="405.44" y="238.97" incLanes=":J10_2_0 S1_J10_0" intLanes=":J10_4_0 :J10_4_1 :J10_6_0 :J10_7_0 :J10_8_0 :J10_11_0 :J10_11_1 :J10_13_0"/>
    <junction id=":J10_15_0" type="internal" x="406.09" y="227.48" incLanes=":J10_9_0 J11_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_4_1 :J10_6_0 :J10_11_0 :J10_11_1 :J10_13_0"/>
    <junction id=":J11_14_0" type="internal" x="431.68" y="349.73" incLanes=":J11_3_0 J01_J11_0 J01_J11_1" intLanes=":J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_8_1 :J11_12_0 :J11_13_0"/>
    <junction id=":J11_15_0" type="internal" x="423.40" y="348.85" incLanes=":J11_10_0 J21_J11_0 J21_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_5_0 :J11_6_0 :J11_12_0 :J11_13_0"/>
    <junction id=":J12_14_0" type="internal" x="425.00" y="476.18" incLanes=":J12_6_0 J13_J12_0" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_8_0 :J12_8_1 :J12_10_0 :J12_11_0 :J12_12_0"/>
    <junction id=":J12_15_0" type="internal" x="422.77" y="486.36" incLanes=":J12_13_0 J11_J12_0" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_4_0 :J12_5_0 :J12_8_0 :J12_8_1 :J12_10_0"/>
    <junction id=":J13_14_0" type="internal" x="421.35" y="669.28" incLanes=":J13_6_0 J03_J13_0 J03_J13_1" intLanes=":J13_1_0 :J13_2_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_11_0 :J13_11_1"/>
    <junction id=":J13_15_0" type="internal" x="413.68" y="666.37" incLanes=":J13_13_0 J23_J13_0 J23_J13_1" intLanes=":J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_4_1 :J13_8_0 :J13_9_0"/>
    <junction id=":J20_14_0" type="internal" x="579.37" y="267.97" incLanes=":J20_3_0 J10_J20_0 J10_J20_1" intLanes=":J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="576.41" y="262.22" incLanes=":J20_6_0 J21_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_8_0 :J20_8_1 :J20_10_0 :J20_11_0 :J20_12_0"/>
    <junction id=":J20_16_0" type="internal" x="571.64" y="265.39" incLanes=":J20_10_0 E0_J20_0 E0_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_5_0 :J20_6_0 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_17_0" type="internal" x="573.36" y="272.47" incLanes=":J20_13_0 S2_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0 :J20_5_0 :J20_8_0 :J20_8_1 :J20_10_0"/>
    <junction id=":J21_14_0" type="internal" x="557.69" y="352.64" incLanes=":J21_2_0 J20_J21_0" intLanes=":J21_4_0 :J21_4_1 :J21_6_0 :J21_7_0 :J21_8_0 :J21_11_0 :J21_11_1 :J21_13_0"/>
    <junction id=":J21_15_0" type="internal" x="561.54" y="349.80" incLanes=":J21_6_0 J11_J21_0 J11_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_11_0 :J21_11_1"/>
    <junction id=":J21_16_0" type="internal" x="559.55" y="341.71" incLanes=":J21_9_0 J22_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_4_0 :J21_4_1 :J21_6_0 :J21_11_0 :J21_11_1 :J21_13_0"/>
    <junction id=":J21_17_0" type="internal" x="553.79" y="348.03" incLanes=":J21_13_0 E1_J21_0 E1_J21_1" intLanes=":J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_4_1 :J21_8_0 :J21_9_0"/>
    <junction id=":J22_14_0" type="internal" x="604.11" y="503.56" incLanes=":J22_3_0 J12_J22_0 J12_J22_1" intLanes=":J22_5_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_8_1 :J22_12_0 :J22_13_0"/>
    <junction id=":J22_15_0" type="internal" x="596.14" y="501.21" incLanes=":J22_10_0 E2_J22_0 E2_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_5_0 :J22_6_0 :J22_12_0 :J22_13_0"/>
    <junction id=":J23_14_0" type="internal" x="559.46" y="704.49" incLanes=":J23_2_0 J22_J23_0" intLanes=":J23_4_0 :J23_4_1 :J23_6_0 :J23_7_0 :J23_8_0 :J23_11_0 :J23_11_1 :J23_13_0"/>
    <junction id=":J23_15_0" type="internal" x="564.74" y="700.83" incLanes=":J23_6_0 J13_J23_0 J13_J23_1" intLanes=":J23_1_0 :J23_2_0 :J23_8_0 :J23_9_0 :J23_10_0 :J23_11_0 :J23_11_1"/>
    <junction id=":J23_16_0" type="internal" x="562.46" y="694.09" incLanes=":J23_9_0 N2_J23_0" intLanes=":J23_0_0 :J23_1_0 :J23_4_0 :J23_4_1 :J23_6_0 :J23_11_0 :J23_11_1 :J23_13_0"/>
    <junction id=":J23_17_0" type="internal" x="556.81" y="698.25" incLanes=":J23_13_0 E3_J23_0 E3_J23_1" intLanes=":J23_1_0 :J23_2_0 :J23_3_0 :J23_4_0 :J23_4_1 :J23_8_0 :J23_9_0"/>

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
