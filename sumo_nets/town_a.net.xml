<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=ce8702adc3c6ec74cc4aafc43c168118649f0eb5d5f2e6e02270a321b8d4fa8c netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="130.60,109.53,883.11,711.99" origBoundary="130.60,109.53,883.11,711.99" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.84" length="9.67" shape="261.94,238.78 259.28,239.23 257.36,240.37 256.18,242.20 255.75,244.73"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="11.11" length="14.85" shape="261.94,238.78 247.04,239.03"/>
        <lane id=":J00_1_1" index="1" speed="11.11" length="14.85" shape="261.83,235.58 247.04,235.83"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="8.62" length="3.88" shape="261.83,235.58 258.00,234.98"/>
    </edge>
    <edge id=":J00_14" function="internal">
        <lane id=":J00_14_0" index="0" speed="8.62" length="13.16" shape="258.00,234.98 257.87,234.95 255.04,232.77 253.34,229.02 252.77,223.72"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="6.44" length="9.03" shape="255.97,223.72 256.32,226.18 257.38,227.91 259.15,228.92 261.62,229.19"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="11.11" length="21.01" shape="255.97,223.72 255.75,244.73"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="8.72" length="5.73" shape="255.97,223.72 255.41,229.02 255.25,229.38"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" speed="8.72" length="11.32" shape="255.25,229.38 253.74,232.80 250.95,235.07 247.04,235.83"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="6.57" length="9.23" shape="247.04,229.43 249.55,229.07 251.34,228.00 252.41,226.22 252.77,223.72"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="11.11" length="14.64" shape="247.04,229.43 261.62,229.19"/>
        <lane id=":J00_8_1" index="1" speed="11.11" length="14.64" shape="247.04,232.63 261.73,232.39"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="8.64" length="3.48" shape="247.04,232.63 250.46,233.29"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" speed="8.64" length="13.48" shape="250.46,233.29 250.94,233.39 253.70,235.65 255.30,239.44 255.75,244.73"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="6.46" length="9.03" shape="252.55,244.66 252.25,242.20 251.23,240.44 249.49,239.38 247.04,239.03"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" speed="11.11" length="20.94" shape="252.55,244.66 252.77,223.72"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="8.93" length="5.43" shape="252.55,244.66 253.22,239.40 253.28,239.28"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" speed="8.93" length="11.75" shape="253.28,239.28 254.97,235.60 257.81,233.26 261.73,232.39"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="7.04" length="9.87" shape="249.83,424.88 249.18,422.18 247.90,420.26 246.00,419.10 243.47,418.72"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="15.02" shape="249.83,424.88 249.48,421.14 249.25,417.39 249.14,413.64 249.15,409.88"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="7.79" length="14.69" shape="249.83,424.88 249.97,420.78 251.43,417.88 254.19,416.17 258.26,415.66"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.25" length="9.05" shape="258.20,418.86 255.69,419.18 253.99,420.23 253.10,422.01 253.01,424.54"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.89" length="14.73" shape="258.20,418.86 243.47,418.72"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.09" length="4.19" shape="258.20,418.86 254.17,418.24 254.07,418.18"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="8.09" length="10.35" shape="254.07,418.18 251.32,416.53 249.65,413.75 249.15,409.88"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.61" length="9.38" shape="252.35,409.95 252.67,412.41 253.77,414.18 255.63,415.26 258.26,415.66"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="11.11" length="14.61" shape="252.35,409.95 252.33,413.64 252.44,417.25 252.66,420.86 253.01,424.54"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="8.06" length="14.17" shape="252.35,409.95 251.73,413.79 250.04,416.53 247.28,418.17 243.47,418.72"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.57" length="9.09" shape="243.47,415.52 245.91,415.17 247.67,414.11 248.75,412.35 249.15,409.88"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.89" length="14.79" shape="243.47,415.52 258.26,415.66"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="8.45" length="4.09" shape="243.47,415.52 247.28,416.08 247.48,416.20"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="8.45" length="10.55" shape="247.48,416.20 250.14,417.77 252.05,420.59 253.01,424.54"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.96" length="10.48" shape="263.05,556.20 262.68,553.14 261.56,550.94 259.70,549.63 257.09,549.19"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="11.11" length="15.99" shape="263.05,556.20 263.00,552.30 262.85,548.21 262.60,544.13 262.25,540.24"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="7.51" length="4.43" shape="263.05,556.20 263.67,551.82"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" speed="7.51" length="11.36" shape="263.67,551.82 263.69,551.67 265.61,548.97 268.80,548.12 273.28,549.11"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="5.87" length="9.11" shape="272.16,552.11 269.57,551.54 267.73,552.03 266.62,553.58 266.25,556.20"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="8.33" length="15.42" shape="272.16,552.11 268.53,550.91 264.74,549.99 260.89,549.40 257.09,549.19"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" speed="9.72" length="4.38" shape="272.16,552.11 268.78,550.14 268.44,549.82"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="9.72" length="11.62" shape="268.44,549.82 265.69,547.14 263.36,543.65 262.25,540.24"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="9.37" length="12.78" shape="265.43,539.90 266.19,542.93 267.75,545.47 270.11,547.53 273.28,549.11"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="11.11" length="16.33" shape="265.43,539.90 265.78,543.84 266.04,548.04 266.20,552.25 266.25,556.20"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="7.82" length="4.30" shape="265.43,539.90 265.28,543.96 265.18,544.17"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" speed="7.82" length="10.32" shape="265.18,544.17 263.85,546.87 261.11,548.61 257.09,549.19"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="6.29" length="9.04" shape="257.09,545.99 259.58,545.63 261.27,544.55 262.16,542.76 262.25,540.24"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="8.33" length="16.56" shape="257.09,545.99 261.07,546.23 265.30,546.89 269.48,547.88 273.28,549.11"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="8.37" length="4.50" shape="257.09,545.99 261.10,546.63 261.46,546.87"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="8.37" length="11.13" shape="261.46,546.87 263.96,548.54 265.68,551.74 266.25,556.20"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="7.24" length="10.56" shape="396.29,241.18 395.53,238.21 394.15,236.12 392.15,234.90 389.53,234.56"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="11.11" length="22.01" shape="396.29,241.18 395.78,236.37 395.28,230.22 394.91,224.07 394.76,219.23"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="8.30" length="18.54" shape="396.29,241.18 396.20,235.36 397.72,231.43 400.86,229.38 405.61,229.23"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="6.00" length="9.08" shape="404.71,235.57 402.11,235.57 400.37,236.44 399.49,238.17 399.46,240.76"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="11.11" length="15.53" shape="404.71,235.57 400.23,234.92 397.15,234.57 394.05,234.46 389.53,234.56"/>
        <lane id=":J10_4_1" index="1" speed="11.11" length="15.53" shape="405.16,232.40 400.52,231.73 397.32,231.37 394.11,231.26 389.43,231.36"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="9.59" length="4.61" shape="405.16,232.40 400.74,231.06"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="9.59" length="13.97" shape="400.74,231.06 400.61,231.02 397.36,228.37 395.41,224.44 394.76,219.23"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="7.70" length="11.66" shape="397.96,219.23 398.47,221.79 399.99,223.78 402.52,225.20 406.06,226.06"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="11.11" length="21.59" shape="397.96,219.23 398.10,224.01 398.47,230.01 398.95,236.01 399.46,240.76"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="8.73" length="16.67" shape="397.96,219.23 397.43,224.43 395.83,228.19 393.16,230.50 389.43,231.36"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="6.58" length="9.03" shape="389.22,224.96 391.64,224.54 393.37,223.44 394.41,221.67 394.76,219.23"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="11.11" length="16.64" shape="389.22,224.96 394.23,224.85 397.67,224.96 401.09,225.35 406.06,226.06"/>
        <lane id=":J10_11_1" index="1" speed="11.11" length="16.64" shape="389.32,228.16 394.17,228.05 397.50,228.16 400.80,228.54 405.61,229.23"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="9.26" length="3.61" shape="389.32,228.16 392.87,228.80"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="9.26" length="14.27" shape="392.87,228.80 393.12,228.84 396.07,231.17 398.19,235.15 399.46,240.76"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="8.60" length="11.62" shape="429.16,420.63 426.37,421.51 424.17,423.10 422.54,425.39 421.50,428.38"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.89" length="15.50" shape="429.16,420.63 425.38,421.18 421.47,421.54 417.55,421.74 413.72,421.75"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="8.01" length="14.66" shape="429.16,420.63 425.21,420.72 422.21,419.45 420.16,416.83 419.07,412.86"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="6.52" length="9.35" shape="422.24,412.43 422.94,415.00 424.23,416.70 426.13,417.52 428.62,417.48"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="11.11" length="16.03" shape="422.24,412.43 422.56,416.33 422.53,420.44 422.17,424.53 421.50,428.38"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="7.79" length="14.95" shape="422.24,412.43 422.18,416.58 420.74,419.51 417.92,421.24 413.72,421.75"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="6.25" length="9.20" shape="413.78,418.55 416.38,418.24 418.13,417.19 419.03,415.39 419.07,412.86"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="13.89" length="14.90" shape="413.78,418.55 417.52,418.54 421.23,418.37 424.92,418.02 428.62,417.48"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="7.69" length="15.02" shape="413.78,418.55 417.97,419.24 420.65,421.10 421.83,424.15 421.50,428.38"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="6.11" length="9.06" shape="418.38,427.68 418.58,425.13 417.87,423.29 416.25,422.16 413.72,421.75"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="11.11" length="14.91" shape="418.38,427.68 419.04,424.00 419.38,420.30 419.39,416.58 419.07,412.86"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="9.84" length="15.41" shape="418.38,427.68 419.76,423.75 421.92,420.74 424.88,418.65 428.62,417.48"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="8.17" length="10.78" shape="381.68,598.78 381.30,596.15 380.14,593.94 378.22,592.16 375.53,590.80"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="11.11" length="15.69" shape="381.68,598.78 381.83,594.92 382.23,590.96 382.84,587.02 383.60,583.23"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="8.71" length="3.99" shape="381.68,598.78 382.30,595.11 382.45,594.88"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="8.71" length="11.24" shape="382.45,594.88 384.16,592.30 387.26,590.33 391.59,589.22"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="7.36" length="10.58" shape="392.03,592.39 388.90,593.16 386.67,594.48 385.33,596.35 384.88,598.78"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="8.33" length="16.71" shape="392.03,592.39 388.02,592.68 383.68,592.51 379.39,591.88 375.53,590.80"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="7.51" length="5.17" shape="392.03,592.39 387.45,592.38 386.93,592.11"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="7.51" length="10.62" shape="386.93,592.11 384.52,590.85 383.23,587.80 383.60,583.23"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="5.87" length="9.11" shape="386.72,583.93 386.51,586.57 387.25,588.33 388.94,589.22 391.59,589.22"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="11.11" length="14.99" shape="386.72,583.93 385.97,587.61 385.39,591.31 385.01,595.03 384.88,598.78"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="7.95" length="4.40" shape="386.72,583.93 385.21,588.07"/>
    </edge>
    <edge id=":J12_14" function="internal">
        <lane id=":J12_14_0" index="0" speed="7.95" length="11.07" shape="385.21,588.07 385.17,588.19 382.78,590.75 379.57,591.62 375.53,590.80"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="6.45" length="9.79" shape="376.65,587.80 379.14,588.28 381.12,587.68 382.61,586.00 383.60,583.23"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="8.33" length="15.15" shape="376.65,587.80 380.27,588.86 384.02,589.43 387.83,589.54 391.59,589.22"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="9.45" length="3.58" shape="376.65,587.80 379.84,589.43"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" speed="9.45" length="11.10" shape="379.84,589.43 380.25,589.64 382.82,592.08 384.37,595.13 384.88,598.78"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="8.28" length="11.97" shape="603.09,261.17 599.60,262.07 597.00,263.54 595.29,265.57 594.48,268.18"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="11.11" length="17.26" shape="603.09,261.17 597.89,261.94 594.29,262.21 590.68,262.00 585.47,261.30"/>
        <lane id=":J20_1_1" index="1" speed="11.11" length="17.26" shape="602.60,258.01 597.68,258.74 594.26,259.00 590.85,258.79 585.92,258.14"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="8.43" length="4.11" shape="602.60,258.01 598.49,257.90"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.43" length="13.65" shape="598.49,257.90 598.23,257.89 595.11,255.97 593.23,252.25 592.61,246.72"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.20" length="9.05" shape="595.81,246.72 596.17,249.23 597.26,250.90 599.07,251.72 601.61,251.69"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="13.89" length="21.50" shape="595.81,246.72 595.69,251.49 595.38,257.47 594.95,263.44 594.48,268.18"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.46" length="6.02" shape="595.81,246.72 595.19,252.24 594.99,252.66"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.46" length="11.71" shape="594.99,252.66 593.34,255.99 590.25,257.95 585.92,258.14"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.24" length="9.09" shape="586.82,251.80 589.36,251.79 591.16,250.94 592.25,249.25 592.61,246.72"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="11.11" length="15.36" shape="586.82,251.80 591.19,252.38 594.22,252.56 597.25,252.33 601.61,251.69"/>
        <lane id=":J20_8_1" index="1" speed="11.11" length="15.36" shape="586.37,254.97 591.02,255.59 594.24,255.78 597.46,255.54 602.10,254.85"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="8.89" length="3.95" shape="586.37,254.97 590.13,256.19"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="8.89" length="13.62" shape="590.13,256.19 590.49,256.31 593.21,258.96 594.54,262.91 594.48,268.18"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="6.81" length="9.88" shape="591.30,267.77 591.20,265.29 590.20,263.39 588.29,262.06 585.47,261.30"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" speed="13.89" length="21.09" shape="591.30,267.77 591.78,263.09 592.20,257.26 592.50,251.42 592.61,246.72"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="10.10" length="5.14" shape="591.30,267.77 592.50,262.77"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="10.10" length="13.06" shape="592.50,262.77 592.53,262.66 594.74,258.81 597.93,256.20 602.10,254.85"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="7.90" length="11.65" shape="584.58,394.82 581.67,395.36 579.42,396.77 577.83,399.04 576.89,402.18"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="16.06" shape="584.58,394.82 580.67,395.04 576.57,395.42 572.49,395.93 568.62,396.53"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="7.74" length="14.86" shape="584.58,394.82 580.43,394.37 577.64,392.68 576.22,389.76 576.15,385.59"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="6.18" length="9.05" shape="579.33,385.99 579.37,388.53 580.24,390.32 581.93,391.35 584.46,391.62"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="13.89" length="16.36" shape="579.33,385.99 576.89,402.18"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="9.63" length="16.22" shape="579.33,385.99 578.23,389.98 576.08,393.07 572.88,395.25 568.62,396.53"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.39" length="12.12" shape="568.07,393.38 571.29,392.42 573.71,390.80 575.33,388.52 576.15,385.59"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="13.89" length="16.49" shape="568.07,393.38 572.01,392.77 576.24,392.25 580.49,391.85 584.46,391.62"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="7.53" length="15.69" shape="568.07,393.38 572.61,393.24 575.60,394.66 577.02,397.64 576.89,402.18"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="5.90" length="9.11" shape="573.74,401.64 573.81,399.00 572.98,397.27 571.25,396.45 568.62,396.53"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="13.89" length="16.23" shape="573.74,401.64 576.15,385.59"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="9.19" length="16.08" shape="573.74,401.64 575.03,397.38 577.25,394.29 580.39,392.37 584.46,391.62"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.23" length="9.05" shape="545.12,576.97 544.76,574.47 543.67,572.80 541.87,571.95 539.34,571.94"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="13.89" length="15.78" shape="545.12,576.97 545.21,573.10 545.48,569.10 545.90,565.10 546.47,561.27"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" speed="8.31" length="15.15" shape="545.12,576.97 545.71,572.92 547.48,569.99 550.43,568.20 554.56,567.54"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="6.88" length="10.06" shape="554.62,570.74 551.87,571.18 549.90,572.36 548.71,574.30 548.32,576.97"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="8.33" length="15.34" shape="554.62,570.74 550.82,570.87 546.96,571.12 543.11,571.48 539.34,571.94"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="7.70" length="4.22" shape="554.62,570.74 550.44,570.22"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="7.70" length="10.75" shape="550.44,570.22 547.68,568.47 546.36,565.49 546.47,561.27"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="6.14" length="9.06" shape="549.62,561.81 549.56,564.36 550.36,566.17 552.02,567.23 554.56,567.54"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="13.89" length="15.24" shape="549.62,561.81 549.06,565.56 548.66,569.37 548.41,573.19 548.32,576.97"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="9.48" length="15.57" shape="549.62,561.81 548.41,565.79 546.29,568.80 543.27,570.85 539.34,571.94"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" speed="8.22" length="11.49" shape="538.90,568.77 541.79,567.97 544.01,566.45 545.57,564.22 546.47,561.27"/>
    </edge>
    <edge id=":J22_10" function="internal">
        <lane id=":J22_10_0" index="0" speed="8.33" length="15.72" shape="538.90,568.77 542.73,568.30 546.71,567.94 550.70,567.68 554.56,567.54"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="7.77" length="4.33" shape="538.90,568.77 543.02,568.79 543.21,568.88"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="7.77" length="10.41" shape="543.21,568.88 545.96,570.17 547.73,572.90 548.32,576.97"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="6.31" length="9.04" shape="741.93,245.32 741.43,242.86 740.25,241.23 738.41,240.43 735.90,240.46"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" speed="8.33" length="21.22" shape="741.93,245.32 741.29,224.11"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" speed="8.60" length="17.30" shape="741.93,245.32 742.19,239.89 743.70,236.01 746.46,233.69 750.48,232.91"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="6.41" length="9.14" shape="750.48,239.31 748.01,239.67 746.29,240.76 745.33,242.58 745.13,245.13"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="11.11" length="14.90" shape="750.48,239.31 746.13,239.33 743.16,239.46 740.20,239.80 735.90,240.46"/>
        <lane id=":J30_4_1" index="1" speed="11.11" length="14.90" shape="750.48,236.11 745.98,236.13 742.91,236.27 739.85,236.62 735.41,237.30"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" speed="8.74" length="17.15" shape="750.48,236.11 746.46,235.36 743.59,233.11 741.86,229.36 741.29,224.11"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="6.61" length="9.35" shape="744.49,224.11 744.86,226.56 745.99,228.31 747.86,229.36 750.48,229.71"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="8.33" length="21.03" shape="744.49,224.11 745.13,245.13"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" speed="9.41" length="17.65" shape="744.49,224.11 743.92,229.35 742.22,233.29 739.38,235.94 735.41,237.30"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" speed="7.45" length="10.72" shape="734.42,230.97 737.43,230.14 739.57,228.72 740.86,226.71 741.29,224.11"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" speed="11.11" length="15.89" shape="734.42,230.97 739.15,230.25 742.41,229.88 745.69,229.73 750.48,229.71"/>
        <lane id=":J30_11_1" index="1" speed="11.11" length="15.89" shape="734.91,234.13 739.50,233.44 742.66,233.07 745.84,232.93 750.48,232.91"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" speed="8.52" length="17.40" shape="734.91,234.13 739.10,234.27 742.20,236.15 744.21,239.77 745.13,245.13"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="6.68" length="9.39" shape="750.87,394.62 750.36,392.08 749.17,390.30 747.32,389.27 744.80,388.99"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="8.33" length="14.69" shape="750.87,394.62 749.98,379.96"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" speed="7.89" length="14.43" shape="750.87,394.62 751.20,390.64 752.73,387.80 755.47,386.10 759.42,385.53"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="6.38" length="9.04" shape="759.42,388.73 756.94,389.09 755.23,390.15 754.27,391.93 754.07,394.42"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="13.89" length="14.62" shape="759.42,388.73 744.80,388.99"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" speed="8.26" length="3.97" shape="759.42,388.73 755.48,388.18"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" speed="8.26" length="10.53" shape="755.48,388.18 752.60,386.54 750.77,383.80 749.98,379.96"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" speed="6.82" length="9.56" shape="753.17,379.77 753.69,382.29 754.91,384.09 756.81,385.17 759.42,385.53"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="8.33" length="14.68" shape="753.17,379.77 754.07,394.42"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" speed="7.96" length="14.28" shape="753.17,379.77 752.85,383.68 751.35,386.53 748.66,388.30 744.80,388.99"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" speed="6.46" length="9.03" shape="744.68,385.80 747.12,385.35 748.82,384.23 749.77,382.44 749.98,379.96"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" speed="13.89" length="14.74" shape="744.68,385.80 759.42,385.53"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" speed="8.15" length="4.22" shape="744.68,385.80 748.58,386.21 748.84,386.36"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" speed="8.15" length="10.23" shape="748.84,386.36 751.44,387.79 753.27,390.53 754.07,394.42"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="6.48" length="9.09" shape="761.51,572.18 761.15,569.72 760.08,567.98 758.30,566.96 755.81,566.66"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="8.33" length="14.50" shape="761.51,572.18 761.06,557.69"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" speed="8.02" length="3.92" shape="761.51,572.18 762.06,568.30"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" speed="8.02" length="10.33" shape="762.06,568.30 763.71,565.53 766.46,563.86 770.31,563.31"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="6.52" length="9.08" shape="770.31,566.51 767.86,566.86 766.11,567.93 765.06,569.70 764.71,572.18"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="8.33" length="14.50" shape="770.31,566.51 755.81,566.66"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="8.24" length="3.99" shape="770.31,566.51 766.47,565.96 766.37,565.90"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" speed="8.24" length="10.40" shape="766.37,565.90 763.64,564.30 761.84,561.55 761.06,557.69"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" speed="6.79" length="9.46" shape="764.25,557.49 764.76,560.03 765.95,561.85 767.79,562.95 770.31,563.31"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" speed="8.33" length="14.70" shape="764.25,557.49 764.71,572.18"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" speed="7.93" length="4.34" shape="764.25,557.49 763.93,561.43 763.75,561.77"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" speed="7.93" length="10.01" shape="763.75,561.77 762.42,564.27 759.71,566.02 755.81,566.66"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" speed="6.42" length="9.04" shape="755.74,563.46 758.20,563.06 759.90,561.96 760.86,560.17 761.06,557.69"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" speed="8.33" length="14.57" shape="755.74,563.46 770.31,563.31"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" speed="7.98" length="4.19" shape="755.74,563.46 759.67,563.94 759.87,564.06"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" speed="7.98" length="10.13" shape="759.87,564.06 762.47,565.55 764.15,568.29 764.71,572.18"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="2">
        <lane id="E0_J30_0" index="0" speed="11.11" length="112.41" shape="862.89,239.31 750.48,239.31"/>
        <lane id="E0_J30_1" index="1" speed="11.11" length="112.41" shape="862.89,236.11 750.48,236.11"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="2">
        <lane id="E1_J31_0" index="0" speed="13.89" length="112.59" shape="872.01,388.73 759.42,388.73"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" speed="8.33" length="112.80" shape="883.11,566.51 770.31,566.51"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="1">
        <lane id="J00_J01_0" index="0" speed="11.11" length="165.26" shape="255.75,244.73 252.35,409.95"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="2">
        <lane id="J00_J10_0" index="0" speed="11.11" length="127.66" shape="261.62,229.19 389.22,224.96"/>
        <lane id="J00_J10_1" index="1" speed="11.11" length="127.66" shape="261.73,232.39 389.32,228.16"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="1">
        <lane id="J00_S0_0" index="0" speed="11.11" length="109.49" shape="252.77,223.72 252.77,114.23"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="2">
        <lane id="J00_W0_0" index="0" speed="11.11" length="112.67" shape="247.04,239.03 134.37,239.03"/>
        <lane id="J00_W0_1" index="1" speed="11.11" length="112.67" shape="247.04,235.83 134.37,235.83"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="1">
        <lane id="J01_J00_0" index="0" speed="11.11" length="165.26" shape="249.15,409.88 252.55,244.66"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="1">
        <lane id="J01_J02_0" index="0" speed="11.11" length="116.03" shape="253.01,424.54 265.43,539.90"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="2">
        <lane id="J01_J11_0" index="0" speed="13.89" length="155.55" shape="258.26,415.66 413.78,418.55"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="2">
        <lane id="J01_W1_0" index="0" speed="13.89" length="112.87" shape="243.47,418.72 130.60,418.72"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="1">
        <lane id="J02_J01_0" index="0" speed="11.11" length="116.03" shape="262.25,540.24 249.83,424.88"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" speed="8.33" length="110.38" shape="273.28,549.11 376.65,587.80"/>
    </edge>
    <edge id="J02_N0" from="J02" to="N0" priority="1">
        <lane id="J02_N0_0" index="0" speed="11.11" length="111.39" shape="266.25,556.20 266.25,667.59"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" speed="8.33" length="112.44" shape="257.09,549.19 144.65,549.19"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="2">
        <lane id="J10_J00_0" index="0" speed="11.11" length="127.66" shape="389.53,234.56 261.94,238.78"/>
        <lane id="J10_J00_1" index="1" speed="11.11" length="127.66" shape="389.43,231.36 261.83,235.58"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="1">
        <lane id="J10_J11_0" index="0" speed="11.11" length="173.18" shape="399.46,240.76 422.24,412.43"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="2">
        <lane id="J10_J20_0" index="0" speed="11.11" length="182.58" shape="406.06,226.06 586.82,251.80"/>
        <lane id="J10_J20_1" index="1" speed="11.11" length="182.58" shape="405.61,229.23 586.37,254.97"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="1">
        <lane id="J10_S1_0" index="0" speed="11.11" length="109.70" shape="394.76,219.23 394.76,109.53"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="2">
        <lane id="J11_J01_0" index="0" speed="13.89" length="155.55" shape="413.72,421.75 258.20,418.86"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="1">
        <lane id="J11_J10_0" index="0" speed="11.11" length="173.18" shape="419.07,412.86 396.29,241.18"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="1">
        <lane id="J11_J12_0" index="0" speed="11.11" length="159.40" shape="421.50,428.38 386.72,583.93"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="2">
        <lane id="J11_J21_0" index="0" speed="13.89" length="141.52" shape="428.62,417.48 568.07,393.38"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" speed="8.33" length="110.38" shape="375.53,590.80 272.16,552.11"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="1">
        <lane id="J12_J11_0" index="0" speed="11.11" length="159.40" shape="383.60,583.23 418.38,427.68"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" speed="8.33" length="148.72" shape="391.59,589.22 538.90,568.77"/>
    </edge>
    <edge id="J12_N1" from="J12" to="N1" priority="1">
        <lane id="J12_N1_0" index="0" speed="11.11" length="113.21" shape="384.88,598.78 384.88,711.99"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="2">
        <lane id="J20_J10_0" index="0" speed="11.11" length="182.58" shape="585.47,261.30 404.71,235.57"/>
        <lane id="J20_J10_1" index="1" speed="11.11" length="182.58" shape="585.92,258.14 405.16,232.40"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="1">
        <lane id="J20_J21_0" index="0" speed="13.89" length="118.79" shape="594.48,268.18 579.33,385.99"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="2">
        <lane id="J20_J30_0" index="0" speed="11.11" length="134.42" shape="601.61,251.69 734.42,230.97"/>
        <lane id="J20_J30_1" index="1" speed="11.11" length="134.42" shape="602.10,254.85 734.91,234.13"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="1">
        <lane id="J20_S2_0" index="0" speed="13.89" length="109.02" shape="592.61,246.72 592.61,137.70"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="2">
        <lane id="J21_J11_0" index="0" speed="13.89" length="141.52" shape="568.62,396.53 429.16,420.63"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="1">
        <lane id="J21_J20_0" index="0" speed="13.89" length="118.79" shape="576.15,385.59 591.30,267.77"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="1">
        <lane id="J21_J22_0" index="0" speed="13.89" length="161.95" shape="576.89,402.18 549.62,561.81"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="2">
        <lane id="J21_J31_0" index="0" speed="13.89" length="160.33" shape="584.46,391.62 744.68,385.80"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" speed="8.33" length="148.72" shape="539.34,571.94 392.03,592.39"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="1">
        <lane id="J22_J21_0" index="0" speed="13.89" length="161.95" shape="546.47,561.27 573.74,401.64"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" speed="8.33" length="201.23" shape="554.56,567.54 755.74,563.46"/>
    </edge>
    <edge id="J22_N2" from="J22" to="N2" priority="1">
        <lane id="J22_N2_0" index="0" speed="13.89" length="112.33" shape="548.32,576.97 548.32,689.30"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="2">
        <lane id="J30_E0_0" index="0" speed="11.11" length="112.41" shape="750.48,229.71 862.89,229.71"/>
        <lane id="J30_E0_1" index="1" speed="11.11" length="112.41" shape="750.48,232.91 862.89,232.91"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="2">
        <lane id="J30_J20_0" index="0" speed="11.11" length="134.42" shape="735.90,240.46 603.09,261.17"/>
        <lane id="J30_J20_1" index="1" speed="11.11" length="134.42" shape="735.41,237.30 602.60,258.01"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="1">
        <lane id="J30_J31_0" index="0" speed="8.33" length="134.88" shape="745.13,245.13 753.17,379.77"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="1">
        <lane id="J30_S3_0" index="0" speed="8.33" length="109.60" shape="741.29,224.11 741.29,114.51"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="2">
        <lane id="J31_E1_0" index="0" speed="13.89" length="112.59" shape="759.42,385.53 872.01,385.53"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="2">
        <lane id="J31_J21_0" index="0" speed="13.89" length="160.33" shape="744.80,388.99 584.58,394.82"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="1">
        <lane id="J31_J30_0" index="0" speed="8.33" length="134.88" shape="749.98,379.96 741.93,245.32"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="1">
        <lane id="J31_J32_0" index="0" speed="8.33" length="163.38" shape="754.07,394.42 764.25,557.49"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" speed="8.33" length="112.80" shape="770.31,563.31 883.11,563.31"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" speed="8.33" length="201.23" shape="755.81,566.66 554.62,570.74"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="1">
        <lane id="J32_J31_0" index="0" speed="8.33" length="163.38" shape="761.06,557.69 750.87,394.62"/>
    </edge>
    <edge id="J32_N3" from="J32" to="N3" priority="1">
        <lane id="J32_N3_0" index="0" speed="8.33" length="112.73" shape="764.71,572.18 764.71,684.91"/>
    </edge>
    <edge id="N0_J02" from="N0" to="J02" priority="1">
        <lane id="N0_J02_0" index="0" speed="11.11" length="111.39" shape="263.05,667.59 263.05,556.20"/>
    </edge>
    <edge id="N1_J12" from="N1" to="J12" priority="1">
        <lane id="N1_J12_0" index="0" speed="11.11" length="113.21" shape="381.68,711.99 381.68,598.78"/>
    </edge>
    <edge id="N2_J22" from="N2" to="J22" priority="1">
        <lane id="N2_J22_0" index="0" speed="13.89" length="112.33" shape="545.12,689.30 545.12,576.97"/>
    </edge>
    <edge id="N3_J32" from="N3" to="J32" priority="1">
        <lane id="N3_J32_0" index="0" speed="8.33" length="112.73" shape="761.51,684.91 761.51,572.18"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="1">
        <lane id="S0_J00_0" index="0" speed="11.11" length="109.49" shape="255.97,114.23 255.97,223.72"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="1">
        <lane id="S1_J10_0" index="0" speed="11.11" length="109.70" shape="397.96,109.53 397.96,219.23"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="1">
        <lane id="S2_J20_0" index="0" speed="13.89" length="109.02" shape="595.81,137.70 595.81,246.72"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="1">
        <lane id="S3_J30_0" index="0" speed="8.33" length="109.60" shape="744.49,114.51 744.49,224.11"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="2">
        <lane id="W0_J00_0" index="0" speed="11.11" length="112.67" shape="134.37,229.43 247.04,229.43"/>
        <lane id="W0_J00_1" index="1" speed="11.11" length="112.67" shape="134.37,232.63 247.04,232.63"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="2">
        <lane id="W1_J01_0" index="0" speed="13.89" length="112.87" shape="130.60,415.52 243.47,415.52"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" speed="8.33" length="112.44" shape="144.65,545.99 257.09,545.99"/>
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

    <junction id="E0" type="dead_end" x="862.89" y="234.51" incLanes="J30_E0_0 J30_E0_1" intLanes="" shape="862.89,234.51 862.89,228.11 862.89,234.51"/>
    <junction id="E1" type="dead_end" x="872.01" y="387.13" incLanes="J31_E1_0" intLanes="" shape="872.01,387.13 872.01,383.93 872.01,387.13"/>
    <junction id="E2" type="dead_end" x="883.11" y="564.91" incLanes="J32_E2_0" intLanes="" shape="883.11,564.91 883.11,561.71 883.11,564.91"/>
    <junction id="J00" type="traffic_light" x="254.37" y="234.23" incLanes="J10_J00_0 J10_J00_1 S0_J00_0 W0_J00_0 W0_J00_1 J01_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_14_0 :J00_4_0 :J00_5_0 :J00_15_0 :J00_7_0 :J00_8_0 :J00_8_1 :J00_16_0 :J00_11_0 :J00_12_0 :J00_17_0" shape="261.99,240.38 261.57,227.59 259.35,227.22 258.57,226.69 258.01,225.93 257.68,224.94 257.57,223.72 251.17,223.72 250.71,226.00 250.14,226.80 249.33,227.37 248.30,227.72 247.04,227.83 247.04,240.63 249.25,241.07 250.02,241.63 250.56,242.41 250.87,243.41 250.95,244.63 257.35,244.76 257.91,242.39 258.56,241.55 259.45,240.93 260.60,240.54">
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
    <junction id="J01" type="priority" x="250.60" y="417.12" incLanes="J02_J01_0 J11_J01_0 J00_J01_0 W1_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_12_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_13_0" shape="248.24,425.05 254.60,424.36 254.81,422.16 255.28,421.40 256.00,420.86 256.96,420.55 258.17,420.46 258.29,414.06 255.84,413.57 254.99,413.00 254.39,412.21 254.05,411.21 253.95,409.98 247.55,409.85 247.06,412.11 246.49,412.90 245.70,413.47 244.69,413.81 243.47,413.92 243.47,420.32 245.89,420.85 246.79,421.50 247.48,422.42 247.96,423.60">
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
    <junction id="J02" type="traffic_light" x="264.65" y="547.59" incLanes="N0_J02_0 J12_J02_0 J01_J02_0 W2_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_12_0 :J02_3_0 :J02_4_0 :J02_13_0 :J02_6_0 :J02_7_0 :J02_14_0 :J02_9_0 :J02_10_0 :J02_15_0" shape="261.45,556.20 267.85,556.20 268.27,554.14 268.79,553.55 269.51,553.27 270.45,553.29 271.60,553.61 273.84,547.61 271.92,546.75 270.32,545.70 269.03,544.48 268.05,543.07 267.38,541.49 267.02,539.73 260.66,540.41 260.45,542.62 259.98,543.40 259.26,543.95 258.30,544.28 257.09,544.39 257.09,550.79 259.51,551.39 260.36,552.14 260.97,553.20 261.33,554.55">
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
    <junction id="J10" type="priority_stop" x="396.36" y="229.53" incLanes="J11_J10_0 J20_J10_0 J20_J10_1 S1_J10_0 J00_J10_0 J00_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_14_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_11_0 :J10_11_1 :J10_15_0" shape="394.71,241.39 401.05,240.55 401.20,238.41 401.65,237.72 402.34,237.28 403.29,237.09 404.48,237.15 406.29,224.48 404.23,224.07 402.55,223.47 401.24,222.69 400.31,221.72 399.75,220.57 399.56,219.23 393.16,219.23 392.72,221.47 392.16,222.27 391.38,222.85 390.38,223.21 389.16,223.36 389.59,236.16 392.11,236.67 393.07,237.39 393.82,238.42 394.37,239.75">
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
    <junction id="J11" type="allway_stop" x="421.67" y="420.30" incLanes="J21_J11_0 J10_J11_0 J01_J11_0 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0" shape="429.44,422.21 428.35,415.90 426.09,415.79 425.25,415.32 424.59,414.57 424.11,413.54 423.83,412.22 417.48,413.07 417.31,415.26 416.83,416.02 416.08,416.56 415.08,416.87 413.81,416.95 413.69,423.35 415.82,423.83 416.47,424.38 416.86,425.15 416.97,426.14 416.82,427.33 423.06,428.73 424.33,425.50 425.29,424.28 426.46,423.32 427.84,422.63">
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
    <junction id="J12" type="traffic_light" x="383.28" y="591.99" incLanes="N1_J12_0 J22_J12_0 J11_J12_0 J02_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_12_0 :J12_3_0 :J12_4_0 :J12_13_0 :J12_6_0 :J12_7_0 :J12_14_0 :J12_9_0 :J12_10_0 :J12_15_0" shape="380.08,598.78 386.48,598.78 387.12,596.47 387.92,595.58 389.05,594.86 390.49,594.33 392.25,593.98 391.37,587.64 389.27,587.51 388.62,587.07 388.24,586.39 388.13,585.46 388.28,584.28 382.04,582.89 381.02,585.41 380.29,586.15 379.41,586.55 378.39,586.60 377.21,586.30 374.97,592.30 377.81,593.87 378.80,594.87 379.51,596.03 379.94,597.33">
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
    <junction id="J20" type="traffic_light" x="594.21" y="257.70" incLanes="J30_J20_0 J30_J20_1 S2_J20_0 J10_J20_0 J10_J20_1 J21_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_14_0 :J20_4_0 :J20_5_0 :J20_15_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_16_0 :J20_11_0 :J20_12_0 :J20_17_0" shape="603.33,262.75 601.36,250.11 599.17,250.01 598.40,249.57 597.85,248.88 597.52,247.93 597.41,246.72 591.01,246.72 590.57,248.91 590.02,249.62 589.25,250.08 588.26,250.28 587.05,250.22 585.25,262.89 587.96,263.72 588.85,264.41 589.45,265.28 589.73,266.33 589.72,267.56 596.06,268.38 597.13,265.72 598.18,264.68 599.56,263.84 601.28,263.20">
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
    <junction id="J21" type="allway_stop" x="576.75" y="393.50" incLanes="J31_J21_0 J20_J21_0 J11_J21_0 J22_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_8_0 :J21_9_0 :J21_10_0 :J21_11_0" shape="584.63,396.42 584.40,390.02 582.24,389.66 581.53,389.14 581.08,388.39 580.87,387.41 580.92,386.20 574.57,385.38 573.51,388.48 572.53,389.67 571.25,390.62 569.68,391.33 567.80,391.80 568.89,398.11 571.01,398.17 571.68,398.58 572.10,399.25 572.26,400.18 572.16,401.37 578.47,402.44 579.60,399.18 580.51,398.02 581.65,397.17 583.03,396.64">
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
    <junction id="J22" type="priority_stop" x="546.72" y="569.30" incLanes="N2_J22_0 J32_J22_0 J21_J22_0 J12_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_12_0 :J22_6_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0 :J22_13_0" shape="543.52,576.97 549.92,576.97 550.45,574.44 551.10,573.55 552.02,572.90 553.21,572.50 554.66,572.34 554.53,565.94 552.38,565.55 551.69,565.02 551.27,564.26 551.11,563.28 551.20,562.08 544.89,561.00 543.79,564.11 542.87,565.27 541.72,566.17 540.32,566.81 538.68,567.19 539.56,573.52 541.76,573.66 542.53,574.11 543.08,574.81 543.41,575.77">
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
    <junction id="J30" type="allway_stop" x="742.89" y="234.51" incLanes="J31_J30_0 E0_J30_0 E0_J30_1 S3_J30_0 J20_J30_0 J20_J30_1" intLanes=":J30_0_0 :J30_1_0 :J30_2_0 :J30_3_0 :J30_4_0 :J30_4_1 :J30_6_0 :J30_7_0 :J30_8_0 :J30_9_0 :J30_10_0 :J30_11_0 :J30_11_1 :J30_13_0" shape="740.34,245.42 746.72,245.03 747.03,242.74 747.54,241.94 748.28,241.37 749.26,241.02 750.48,240.91 750.48,228.11 748.04,227.67 747.19,227.11 746.58,226.33 746.21,225.33 746.09,224.11 739.69,224.11 739.08,226.66 738.31,227.64 737.24,228.42 735.86,229.01 734.17,229.39 736.15,242.04 738.37,242.14 739.17,242.58 739.76,243.27 740.15,244.21">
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
    <junction id="J31" type="priority" x="752.01" y="387.13" incLanes="J32_J31_0 E1_J31_0 J30_J31_0 J21_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_12_0 :J31_6_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0 :J31_13_0" shape="749.28,394.72 755.67,394.32 755.97,392.10 756.48,391.33 757.22,390.77 758.20,390.44 759.42,390.33 759.42,383.93 756.95,383.46 756.06,382.87 755.40,382.04 754.97,380.98 754.77,379.68 748.38,380.06 748.07,382.29 747.56,383.09 746.82,383.67 745.84,384.04 744.62,384.20 744.86,390.59 747.19,390.98 748.04,391.55 748.67,392.36 749.08,393.42">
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
    <junction id="J32" type="traffic_light" x="763.11" y="564.91" incLanes="N3_J32_0 E2_J32_0 J31_J32_0 J22_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_12_0 :J32_3_0 :J32_4_0 :J32_13_0 :J32_6_0 :J32_7_0 :J32_14_0 :J32_9_0 :J32_10_0 :J32_15_0" shape="759.91,572.18 766.31,572.18 766.75,569.92 767.31,569.13 768.09,568.56 769.09,568.22 770.31,568.11 770.31,561.71 767.95,561.23 767.10,560.63 766.46,559.79 766.05,558.71 765.85,557.39 759.46,557.79 759.15,560.01 758.65,560.80 757.90,561.37 756.92,561.72 755.71,561.86 755.84,568.26 758.10,568.66 758.89,569.20 759.46,569.96 759.80,570.96">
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
    <junction id="N0" type="dead_end" x="264.65" y="667.59" incLanes="J02_N0_0" intLanes="" shape="264.65,667.59 267.85,667.59 264.65,667.59"/>
    <junction id="N1" type="dead_end" x="383.28" y="711.99" incLanes="J12_N1_0" intLanes="" shape="383.28,711.99 386.48,711.99 383.28,711.99"/>
    <junction id="N2" type="dead_end" x="546.72" y="689.30" incLanes="J22_N2_0" intLanes="" shape="546.72,689.30 549.92,689.30 546.72,689.30"/>
    <junction id="N3" type="dead_end" x="763.11" y="684.91" incLanes="J32_N3_0" intLanes="" shape="763.11,684.91 766.31,684.91 763.11,684.91"/>
    <junction id="S0" type="dead_end" x="254.37" y="114.23" incLanes="J00_S0_0" intLanes="" shape="254.37,114.23 251.17,114.23 254.37,114.23"/>
    <junction id="S1" type="dead_end" x="396.36" y="109.53" incLanes="J10_S1_0" intLanes="" shape="396.36,109.53 393.16,109.53 396.36,109.53"/>
    <junction id="S2" type="dead_end" x="594.21" y="137.70" incLanes="J20_S2_0" intLanes="" shape="594.21,137.70 591.01,137.70 594.21,137.70"/>
    <junction id="S3" type="dead_end" x="742.89" y="114.51" incLanes="J30_S3_0" intLanes="" shape="742.89,114.51 739.69,114.51 742.89,114.51"/>
    <junction id="W0" type="dead_end" x="134.37" y="234.23" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="134.37,234.23 134.37,240.63 134.37,234.23"/>
    <junction id="W1" type="dead_end" x="130.60" y="417.12" incLanes="J01_W1_0" intLanes="" shape="130.60,417.12 130.60,420.32 130.60,417.12"/>
    <junction id="W2" type="dead_end" x="144.65" y="547.59" incLanes="J02_W2_0" intLanes="" shape="144.65,547.59 144.65,550.79 144.65,547.59"/>

    <junction id=":J00_14_0" type="internal" x="258.00" y="234.98" incLanes=":J00_3_0 W0_J00_0 W0_J00_1" intLanes=":J00_5_0 :J00_6_0 :J00_7_0 :J00_8_0 :J00_8_1 :J00_12_0 :J00_13_0"/>
    <junction id=":J00_15_0" type="internal" x="255.25" y="229.38" incLanes=":J00_6_0 J01_J00_0" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_8_0 :J00_8_1 :J00_10_0 :J00_11_0 :J00_12_0"/>
    <junction id=":J00_16_0" type="internal" x="250.46" y="233.29" incLanes=":J00_10_0 J10_J00_0 J10_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_5_0 :J00_6_0 :J00_12_0 :J00_13_0"/>
    <junction id=":J00_17_0" type="internal" x="253.28" y="239.28" incLanes=":J00_13_0 S0_J00_0" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_5_0 :J00_8_0 :J00_8_1 :J00_10_0"/>
    <junction id=":J01_12_0" type="internal" x="254.07" y="418.18" incLanes=":J01_5_0 W1_J01_0" intLanes=":J01_1_0 :J01_2_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0"/>
    <junction id=":J01_13_0" type="internal" x="247.48" y="416.20" incLanes=":J01_11_0 J11_J01_0" intLanes=":J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_7_0 :J01_8_0"/>
    <junction id=":J02_12_0" type="internal" x="263.67" y="551.82" incLanes=":J02_2_0 J01_J02_0" intLanes=":J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_13_0" type="internal" x="268.44" y="549.82" incLanes=":J02_5_0 W2_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0"/>
    <junction id=":J02_14_0" type="internal" x="265.18" y="544.17" incLanes=":J02_8_0 N0_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_5_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_15_0" type="internal" x="261.46" y="546.87" incLanes=":J02_11_0 J12_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0"/>
    <junction id=":J10_14_0" type="internal" x="400.74" y="231.06" incLanes=":J10_6_0 J00_J10_0 J00_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_8_0 :J10_9_0 :J10_10_0 :J10_11_0 :J10_11_1"/>
    <junction id=":J10_15_0" type="internal" x="392.87" y="228.80" incLanes=":J10_13_0 J20_J10_0 J20_J10_1" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_4_1 :J10_8_0 :J10_9_0"/>
    <junction id=":J12_12_0" type="internal" x="382.45" y="594.88" incLanes=":J12_2_0 J11_J12_0" intLanes=":J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_13_0" type="internal" x="386.93" y="592.11" incLanes=":J12_5_0 J02_J12_0" intLanes=":J12_1_0 :J12_2_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0"/>
    <junction id=":J12_14_0" type="internal" x="385.21" y="588.07" incLanes=":J12_8_0 N1_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_5_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_15_0" type="internal" x="379.84" y="589.43" incLanes=":J12_11_0 J22_J12_0" intLanes=":J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_7_0 :J12_8_0"/>
    <junction id=":J20_14_0" type="internal" x="598.49" y="257.90" incLanes=":J20_3_0 J10_J20_0 J10_J20_1" intLanes=":J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="594.99" y="252.66" incLanes=":J20_6_0 J21_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_8_0 :J20_8_1 :J20_10_0 :J20_11_0 :J20_12_0"/>
    <junction id=":J20_16_0" type="internal" x="590.13" y="256.19" incLanes=":J20_10_0 J30_J20_0 J30_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_5_0 :J20_6_0 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_17_0" type="internal" x="592.50" y="262.77" incLanes=":J20_13_0 S2_J20_0" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0 :J20_5_0 :J20_8_0 :J20_8_1 :J20_10_0"/>
    <junction id=":J22_12_0" type="internal" x="550.44" y="570.22" incLanes=":J22_5_0 J12_J22_0" intLanes=":J22_1_0 :J22_2_0 :J22_7_0 :J22_8_0 :J22_9_0 :J22_10_0"/>
    <junction id=":J22_13_0" type="internal" x="543.21" y="568.88" incLanes=":J22_11_0 J32_J22_0" intLanes=":J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_7_0 :J22_8_0"/>
    <junction id=":J31_12_0" type="internal" x="755.48" y="388.18" incLanes=":J31_5_0 J21_J31_0" intLanes=":J31_1_0 :J31_2_0 :J31_7_0 :J31_8_0 :J31_9_0 :J31_10_0"/>
    <junction id=":J31_13_0" type="internal" x="748.84" y="386.36" incLanes=":J31_11_0 E1_J31_0" intLanes=":J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_7_0 :J31_8_0"/>
    <junction id=":J32_12_0" type="internal" x="762.06" y="568.30" incLanes=":J32_2_0 J31_J32_0" intLanes=":J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_10_0 :J32_11_0"/>
    <junction id=":J32_13_0" type="internal" x="766.37" y="565.90" incLanes=":J32_5_0 J22_J32_0" intLanes=":J32_1_0 :J32_2_0 :J32_7_0 :J32_8_0 :J32_9_0 :J32_10_0"/>
    <junction id=":J32_14_0" type="internal" x="763.75" y="561.77" incLanes=":J32_8_0 N3_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_4_0 :J32_5_0 :J32_10_0 :J32_11_0"/>
    <junction id=":J32_15_0" type="internal" x="759.87" y="564.06" incLanes=":J32_11_0 E2_J32_0" intLanes=":J32_1_0 :J32_2_0 :J32_3_0 :J32_4_0 :J32_7_0 :J32_8_0"/>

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
