<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=66f59968bbf65236b4b79df629ec743eface1c4645290aab5901db1bb5dc9837 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="112.10,117.94,853.14,846.37" origBoundary="112.10,117.94,853.14,846.37" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="7.49" length="10.36" width="3.50" shape="259.64,230.44 260.02,233.17 261.14,235.29 263.02,236.81 265.65,237.72"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="11.11" length="12.19" width="3.50" shape="259.64,230.44 259.60,242.63"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="6.62" length="9.27" width="3.50" shape="250.39,236.19 252.91,235.83 254.70,234.75 255.78,232.96 256.14,230.44"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="11.11" length="15.36" width="3.50" shape="250.39,236.19 254.19,236.29 258.06,236.58 261.90,237.06 265.65,237.72"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="7.61" length="12.72" width="3.50" shape="250.39,236.19 254.44,236.59 257.33,237.80 259.05,239.81 259.60,242.63"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="11.11" length="12.16" width="3.50" shape="256.10,242.60 256.14,230.44"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="7.16" length="12.67" width="3.50" shape="256.10,242.60 256.72,239.75 258.52,237.98 261.49,237.31 265.65,237.72"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="6.66" length="9.42" width="3.50" shape="264.05,380.31 261.52,380.50 259.63,381.46 258.39,383.22 257.78,385.76"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="15.12" width="3.00" shape="264.05,380.31 248.94,379.77"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="8.22" length="3.67" width="3.50" shape="264.05,380.31 260.46,379.57"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="8.22" length="10.65" width="3.50" shape="260.46,379.57 260.09,379.50 257.27,377.72 255.59,374.98 255.06,371.28"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.79" length="9.32" width="3.00" shape="258.56,371.31 258.90,373.78 259.96,375.61 261.75,376.79 264.27,377.32"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="11.11" length="14.47" width="3.50" shape="258.56,371.31 258.49,374.98 258.34,378.54 258.10,382.10 257.78,385.76"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.15" length="14.56" width="3.00" shape="258.56,371.31 257.93,375.01 256.12,377.66 253.12,379.24 248.94,379.77"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.61" length="9.34" width="3.50" shape="248.94,376.77 251.60,376.43 253.51,375.40 254.66,373.68 255.06,371.28"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="11.11" length="15.34" width="3.00" shape="248.94,376.77 264.27,377.32"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="7.85" length="4.49" width="3.50" shape="248.94,376.77 253.14,377.33 253.36,377.46"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="7.85" length="10.22" width="3.50" shape="253.36,377.46 256.01,379.02 257.56,381.83 257.78,385.76"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.35" length="9.09" width="3.00" shape="254.30,385.42 254.17,382.95 253.23,381.18 251.49,380.12 248.94,379.77"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="11.11" length="14.16" width="3.50" shape="254.30,385.42 254.62,381.81 254.84,378.36 254.99,374.90 255.06,371.28"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="8.19" length="14.58" width="3.00" shape="254.30,385.42 255.24,381.62 257.22,379.01 260.23,377.57 264.27,377.32"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.44" length="9.30" width="3.50" shape="247.62,553.02 245.04,553.05 243.16,553.91 241.97,555.61 241.49,558.15"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="11.11" length="15.22" width="3.50" shape="247.62,553.02 243.86,552.59 240.04,552.27 236.22,552.08 232.44,552.01"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="8.18" length="4.50" width="3.50" shape="247.62,553.02 244.36,551.79 243.59,551.12"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" speed="8.18" length="9.89" width="3.50" shape="243.59,551.12 241.53,549.33 239.60,546.14 239.07,542.75"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="6.81" length="9.62" width="3.50" shape="242.55,543.08 242.69,545.61 243.66,547.53 245.45,548.84 248.08,549.55"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="11.11" length="15.10" width="3.50" shape="242.55,543.08 241.49,558.15"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" speed="8.39" length="4.25" width="3.50" shape="242.55,543.08 241.42,546.36 240.92,546.96"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="8.39" length="10.21" width="3.50" shape="240.92,546.96 239.02,549.22 235.85,551.24 232.44,552.01"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="7.03" length="9.82" width="3.50" shape="232.44,548.51 235.13,548.15 237.13,547.07 238.45,545.27 239.07,542.75"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="11.11" length="15.68" width="3.50" shape="232.44,548.51 236.29,548.58 240.27,548.78 244.24,549.11 248.08,549.55"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="7.94" length="4.70" width="3.50" shape="232.44,548.51 235.74,549.40 236.75,550.18"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" speed="7.94" length="9.63" width="3.50" shape="236.75,550.18 238.69,551.68 240.78,554.78 241.49,558.15"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="6.56" length="9.40" width="3.50" shape="237.99,557.98 237.75,555.37 236.74,553.50 234.97,552.38 232.44,552.01"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="11.11" length="15.28" width="3.50" shape="237.99,557.98 239.07,542.75"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="7.82" length="4.79" width="3.50" shape="237.99,557.98 239.04,554.74 239.94,553.70"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="7.82" length="9.50" width="3.50" shape="239.94,553.70 241.48,551.91 244.70,550.01 248.08,549.55"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.55" length="9.07" width="3.00" shape="230.35,731.03 229.99,728.62 228.91,726.90 227.12,725.87 224.60,725.53"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="11.11" length="15.06" width="3.50" shape="230.35,731.03 230.72,715.98"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="9.00" length="15.33" width="3.00" shape="230.35,731.03 230.95,727.33 232.76,724.41 235.78,722.26 240.00,720.88"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="7.60" length="10.81" width="3.50" shape="240.60,723.82 237.65,724.79 235.54,726.32 234.27,728.39 233.85,731.03"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="8.33" length="16.11" width="3.00" shape="240.60,723.82 236.74,724.51 232.64,725.05 228.52,725.40 224.60,725.53"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" speed="7.65" length="15.38" width="3.50" shape="240.60,723.82 236.10,724.13 232.96,722.92 231.16,720.20 230.72,715.98"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="6.09" length="9.12" width="3.00" shape="234.22,716.14 234.47,718.68 235.52,720.32 237.37,721.05 240.00,720.88"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="11.11" length="14.89" width="3.50" shape="234.22,716.14 233.85,731.03"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="8.42" length="15.17" width="3.00" shape="234.22,716.14 233.45,720.25 231.60,723.18 228.64,724.94 224.60,725.53"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="6.94" length="10.11" width="3.50" shape="224.60,722.53 227.16,722.12 229.04,720.89 230.22,718.85 230.72,715.98"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" speed="8.33" length="15.51" width="3.00" shape="224.60,722.53 228.43,722.41 232.34,722.08 236.23,721.56 240.00,720.88"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="8.02" length="14.32" width="3.50" shape="224.60,722.53 228.65,723.06 231.54,724.65 233.27,727.31 233.85,731.03"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="13.89" length="13.38" width="3.50" shape="388.91,269.46 388.19,266.05 387.83,262.88 387.70,259.69 387.68,256.18"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="7.17" length="3.29" width="3.50" shape="388.91,269.46 388.77,266.53 388.95,266.23"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="7.17" length="9.50" width="3.50" shape="388.95,266.23 390.08,264.36 392.83,262.96 397.01,262.34"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="6.66" length="9.77" width="3.50" shape="391.18,256.18 391.54,258.98 392.64,260.94 394.46,262.06 397.01,262.34"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="13.89" length="12.50" width="3.50" shape="391.18,256.18 391.18,259.55 391.27,262.45 391.60,265.32 392.30,268.59"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="6.23" length="9.34" width="3.50" shape="381.66,261.11 384.30,261.26 386.18,260.48 387.30,258.79 387.68,256.18"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="11.11" length="15.43" width="3.50" shape="381.66,261.11 385.43,261.75 389.30,262.19 393.20,262.39 397.01,262.34"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="9.62" length="13.69" width="3.50" shape="381.66,261.11 385.77,262.27 388.92,263.91 391.09,266.01 392.30,268.59"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.56" length="9.07" width="3.50" shape="429.16,391.85 426.66,392.22 424.86,393.27 423.76,394.98 423.36,397.37"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="11.11" length="16.23" width="3.00" shape="429.16,391.85 412.94,391.30"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="9.07" length="4.42" width="3.50" shape="429.16,391.85 425.71,391.10 424.96,390.65"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" speed="9.07" length="10.79" width="3.50" shape="424.96,390.65 422.34,389.06 419.59,386.15 417.96,382.79"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="7.94" length="11.33" width="3.00" shape="421.35,381.92 422.51,384.98 424.19,387.16 426.40,388.45 429.13,388.85"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="13.89" length="15.62" width="3.50" shape="421.35,381.92 422.20,385.68 422.86,389.59 423.26,393.53 423.36,397.37"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="7.61" length="15.76" width="3.00" shape="421.35,381.92 421.81,386.33 420.56,389.36 417.60,391.01 412.94,391.30"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="5.91" length="9.15" width="3.50" shape="413.16,388.30 415.84,388.13 417.53,387.16 418.24,385.38 417.96,382.79"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="11.11" length="15.98" width="3.00" shape="413.16,388.30 429.13,388.85"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="8.26" length="4.01" width="3.50" shape="413.16,388.30 416.68,389.28 416.98,389.47"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="8.26" length="10.58" width="3.50" shape="416.98,389.47 419.99,391.41 422.44,394.25 423.36,397.37"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="7.07" length="10.29" width="3.00" shape="419.86,397.31 419.47,394.87 418.18,393.06 416.00,391.87 412.94,391.30"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="13.89" length="14.68" width="3.50" shape="419.86,397.31 419.78,393.61 419.41,389.99 418.80,386.40 417.96,382.79"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="8.11" length="14.21" width="3.00" shape="419.86,397.31 420.50,393.65 422.25,391.02 425.13,389.42 429.13,388.85"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="8.25" length="11.52" width="3.50" shape="427.18,573.85 424.09,574.87 421.81,576.48 420.31,578.65 419.61,581.40"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="11.11" length="16.74" width="3.50" shape="427.18,573.85 423.21,574.49 418.87,574.85 414.52,574.88 410.51,574.58"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="7.88" length="5.27" width="3.50" shape="427.18,573.85 422.65,574.15 421.97,573.87"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="7.88" length="10.71" width="3.50" shape="421.97,573.87 419.45,572.85 417.56,569.95 416.99,565.45"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="6.19" length="9.35" width="3.50" shape="420.49,565.51 420.83,568.14 421.93,569.84 423.80,570.60 426.45,570.42"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="13.89" length="15.91" width="3.50" shape="420.49,565.51 419.61,581.40"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="7.85" length="14.69" width="3.50" shape="420.49,565.51 419.53,568.91 417.14,571.95 413.94,574.04 410.51,574.58"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="6.50" length="9.68" width="3.50" shape="410.97,571.11 413.57,571.05 415.43,570.08 416.58,568.22 416.99,565.45"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="11.11" length="15.56" width="3.50" shape="410.97,571.11 414.79,571.42 418.74,571.40 422.67,571.06 426.45,570.42"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="8.39" length="4.26" width="3.50" shape="410.97,571.11 415.09,572.22"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="8.39" length="10.95" width="3.50" shape="415.09,572.22 417.90,574.31 419.41,577.37 419.61,581.40"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="6.83" length="9.71" width="3.50" shape="416.13,581.06 415.99,578.53 415.01,576.60 413.18,575.29 410.51,574.58"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="13.89" length="15.63" width="3.50" shape="416.13,581.06 416.99,565.45"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="9.50" length="15.54" width="3.50" shape="416.13,581.06 417.26,577.72 419.68,574.50 422.90,571.90 426.45,570.42"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="6.16" length="9.11" width="3.00" shape="405.54,696.01 405.17,693.51 404.05,691.90 402.18,691.17 399.57,691.34"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="13.89" length="14.94" width="3.50" shape="405.54,696.01 405.58,692.27 405.70,688.54 405.92,684.81 406.24,681.09"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="7.98" length="15.04" width="3.00" shape="405.54,696.01 406.14,691.93 407.96,689.15 410.98,687.67 415.21,687.49"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="6.40" length="9.42" width="3.50" shape="414.92,690.48 412.35,690.61 410.51,691.58 409.41,693.37 409.04,696.01"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="8.33" length="15.42" width="3.00" shape="414.92,690.48 411.11,690.27 407.21,690.35 403.34,690.71 399.57,691.34"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" speed="8.08" length="3.57" width="3.50" shape="414.92,690.48 411.44,689.69"/>
    </edge>
    <edge id=":J13_12" function="internal">
        <lane id=":J13_12_0" index="0" speed="8.08" length="11.01" width="3.50" shape="411.44,689.69 410.81,689.55 407.99,687.67 406.47,684.85 406.24,681.09"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="6.63" length="9.32" width="3.00" shape="409.72,681.43 409.86,683.86 410.82,685.68 412.60,686.89 415.21,687.49"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="13.89" length="14.60" width="3.50" shape="409.72,681.43 409.41,685.10 409.20,688.71 409.08,692.32 409.04,696.01"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="9.39" length="15.30" width="3.00" shape="409.72,681.43 408.79,685.05 406.79,687.91 403.71,690.00 399.57,691.34"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="8.05" length="11.13" width="3.50" shape="398.97,688.40 401.93,687.43 404.13,685.89 405.56,683.77 406.24,681.09"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="8.33" length="16.31" width="3.00" shape="398.97,688.40 402.87,687.77 407.06,687.39 411.26,687.29 415.21,687.49"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="7.70" length="4.69" width="3.50" shape="398.97,688.40 403.38,688.10 403.63,688.20"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="7.70" length="10.48" width="3.50" shape="403.63,688.20 406.52,689.27 408.41,691.91 409.04,696.01"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="6.64" length="9.29" width="3.50" shape="560.45,248.86 560.81,251.38 561.89,253.19 563.68,254.28 566.20,254.65"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="13.89" length="11.67" width="3.50" shape="560.45,248.86 560.20,260.63"/>
        <lane id=":J20_1_1" index="1" speed="13.89" length="11.67" width="3.50" shape="556.95,248.86 556.71,260.42"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="11.11" length="15.06" width="3.50" shape="551.14,254.79 566.20,254.65"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.38" length="9.27" width="3.50" shape="551.14,254.79 553.71,255.03 555.49,256.05 556.49,257.85 556.71,260.42"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="6.47" length="9.13" width="3.50" shape="558.27,390.69 555.72,390.98 553.89,391.99 552.81,393.70 552.45,396.12"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="11.11" length="15.11" width="3.00" shape="558.27,390.69 543.17,390.53"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="6.46" length="9.08" width="3.00" shape="552.85,382.01 553.07,384.45 554.05,386.21 555.81,387.29 558.33,387.69"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="13.89" length="14.22" width="3.50" shape="552.85,382.01 552.45,396.12"/>
        <lane id=":J21_3_1" index="1" speed="13.89" length="14.22" width="3.50" shape="549.36,381.80 548.95,396.13"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="7.59" length="11.88" width="3.00" shape="549.36,381.80 548.77,385.59 547.55,388.31 545.68,389.96 543.17,390.53"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="11.11" length="15.20" width="3.00" shape="543.13,387.53 558.33,387.69"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="7.29" length="11.73" width="3.50" shape="543.13,387.53 545.66,388.04 547.48,389.64 548.57,392.34 548.95,396.13"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="5.94" length="9.46" width="3.50" shape="560.09,551.34 557.34,551.04 555.52,551.75 554.62,553.50 554.65,556.27"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="11.11" length="16.29" width="3.50" shape="560.09,551.34 556.24,550.31 552.11,549.32 547.98,548.75 544.10,549.00"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" speed="8.56" length="13.12" width="3.50" shape="553.07,538.81 553.57,542.06 555.06,544.66 557.52,546.63 560.96,547.95"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="13.89" length="17.81" width="3.50" shape="553.07,538.81 553.15,544.02 553.38,547.58 553.86,551.12 554.65,556.27"/>
        <lane id=":J22_3_1" index="1" speed="13.89" length="17.81" width="3.50" shape="549.57,538.83 549.65,544.18 549.89,547.85 550.37,551.49 551.19,556.79"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="8.20" length="12.53" width="3.50" shape="549.57,538.83 549.24,542.84 548.22,545.87 546.51,547.92 544.10,549.00"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="11.11" length="17.87" width="3.50" shape="543.37,545.57 547.50,545.33 552.18,545.91 556.85,546.91 560.96,547.95"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="8.12" length="3.09" width="3.50" shape="543.37,545.57 546.08,545.80 546.36,546.04"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="8.12" length="12.13" width="3.50" shape="546.36,546.04 548.29,547.75 549.99,551.41 551.19,556.79"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="6.21" length="9.09" width="3.50" shape="582.92,707.35 580.33,707.35 578.48,708.16 577.37,709.81 577.00,712.28"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="8.33" length="16.19" width="3.00" shape="582.92,707.35 566.87,705.28"/>
    </edge>
    <edge id=":J23_2" function="internal">
        <lane id=":J23_2_0" index="0" speed="8.27" length="11.77" width="3.00" shape="575.88,696.45 576.74,699.58 578.28,701.94 580.48,703.55 583.34,704.38"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="13.89" length="15.63" width="3.50" shape="575.88,696.45 576.55,701.12 576.88,704.33 576.99,707.56 577.00,712.28"/>
        <lane id=":J23_3_1" index="1" speed="13.89" length="15.63" width="3.50" shape="572.42,696.97 573.07,701.49 573.39,704.59 573.49,707.72 573.50,712.28"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" speed="6.89" length="12.07" width="3.00" shape="572.42,696.97 572.58,700.86 571.71,703.54 569.81,705.01 566.87,705.28"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="8.33" length="16.32" width="3.00" shape="567.16,702.30 583.34,704.38"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="7.97" length="2.90" width="3.50" shape="567.16,702.30 569.93,703.15"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="7.97" length="10.20" width="3.50" shape="569.93,703.15 571.92,705.10 573.10,708.14 573.50,712.28"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="11.11" length="13.37" width="3.20" shape="703.16,263.21 702.44,259.22 702.13,256.46 702.06,253.68 702.07,249.62"/>
        <lane id=":J30_0_1" index="1" speed="11.11" length="13.37" width="3.20" shape="706.30,262.60 705.61,258.79 705.32,256.15 705.26,253.49 705.27,249.62"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" speed="7.80" length="15.38" width="3.50" shape="706.30,262.60 706.47,259.45 708.37,257.20 712.01,255.85 717.39,255.40"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="6.59" length="9.28" width="3.50" shape="711.67,249.62 712.03,252.15 713.10,253.95 714.89,255.04 717.39,255.40"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="11.11" length="12.14" width="3.20" shape="711.67,249.62 711.65,253.13 711.70,255.54 711.96,257.93 712.58,261.38"/>
        <lane id=":J30_4_1" index="1" speed="11.11" length="12.14" width="3.20" shape="708.47,249.62 708.46,253.31 708.51,255.85 708.79,258.36 709.44,261.99"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" speed="6.59" length="9.24" width="3.20" shape="696.35,255.34 698.85,255.00 700.64,253.93 701.71,252.13 702.07,249.62"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="11.11" length="21.04" width="3.50" shape="696.35,255.34 717.39,255.40"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="9.13" length="15.89" width="3.20" shape="696.35,255.34 701.60,255.78 705.53,257.04 708.14,259.11 709.44,261.99"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="7.95" length="11.56" width="3.20" shape="743.08,393.91 740.61,394.40 738.59,395.87 737.00,398.33 735.85,401.76"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="11.11" length="21.17" width="3.00" shape="743.08,393.91 721.91,393.70"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" speed="9.57" length="5.08" width="3.20" shape="743.08,393.91 738.03,393.32"/>
    </edge>
    <edge id=":J31_14" function="internal">
        <lane id=":J31_14_0" index="0" speed="9.57" length="12.67" width="3.20" shape="738.03,393.32 734.16,391.54 731.47,388.58 729.96,384.44"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="7.72" length="11.23" width="3.00" shape="736.24,383.22 737.23,386.58 738.70,388.99 740.65,390.43 743.08,390.91"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="11.11" length="18.12" width="3.20" shape="736.24,383.22 737.23,388.69 737.51,392.52 737.06,396.34 735.85,401.76"/>
        <lane id=":J31_4_1" index="1" speed="11.11" length="18.12" width="3.20" shape="733.10,383.83 734.02,388.90 734.28,392.45 733.86,395.99 732.73,401.02"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" speed="8.31" length="4.17" width="3.00" shape="733.10,383.83 733.14,388.00"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" speed="8.31" length="13.69" width="3.00" shape="733.14,388.00 733.14,388.24 731.29,391.36 727.54,393.18 721.91,393.70"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="6.05" length="8.99" width="3.20" shape="721.96,390.70 724.51,390.39 726.17,389.34 726.94,387.56 726.82,385.05"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" speed="11.11" length="21.12" width="3.00" shape="721.96,390.70 743.08,390.91"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" speed="8.28" length="5.04" width="3.20" shape="721.96,390.70 726.96,391.36"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" speed="8.28" length="12.84" width="3.20" shape="726.96,391.36 727.57,391.44 731.24,393.40 732.96,396.60 732.73,401.02"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" speed="6.06" length="8.97" width="3.00" shape="726.51,399.54 726.73,397.03 726.04,395.22 724.43,394.11 721.91,393.70"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" speed="11.11" length="15.38" width="3.20" shape="726.51,399.54 727.46,395.30 727.81,392.32 727.59,389.32 726.82,385.05"/>
        <lane id=":J31_11_1" index="1" speed="11.11" length="15.38" width="3.20" shape="729.62,400.28 730.66,395.65 731.05,392.38 730.80,389.11 729.96,384.44"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" speed="9.79" length="4.26" width="3.00" shape="729.62,400.28 731.23,396.34"/>
    </edge>
    <edge id=":J31_17" function="internal">
        <lane id=":J31_17_0" index="0" speed="9.79" length="13.61" width="3.00" shape="731.23,396.34 731.30,396.18 734.10,393.25 738.03,391.50 743.08,390.91"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="10.30" length="14.64" width="3.50" shape="685.76,592.51 684.24,588.16 682.33,584.84 680.04,582.56 677.35,581.31"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="11.11" length="19.88" width="3.20" shape="685.76,592.51 684.26,586.64 683.71,582.39 684.08,578.13 685.37,572.21"/>
        <lane id=":J32_1_1" index="1" speed="11.11" length="19.88" width="3.20" shape="688.85,591.67 687.45,586.22 686.93,582.34 687.27,578.45 688.48,572.95"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="8.39" length="18.92" width="3.50" shape="688.85,591.67 688.37,586.76 689.98,583.25 693.70,581.15 699.51,580.45"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="6.08" length="9.22" width="3.20" shape="699.51,583.95 696.93,584.33 695.32,585.46 694.69,587.34 695.02,589.98"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="11.11" length="22.34" width="3.50" shape="699.51,583.95 694.62,583.71 688.38,583.09 682.16,582.24 677.35,581.31"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" speed="8.48" length="18.82" width="3.20" shape="699.51,583.95 693.70,583.26 689.93,581.20 688.19,577.77 688.48,572.95"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" speed="6.14" length="9.35" width="3.50" shape="694.70,574.44 694.47,577.07 695.19,578.95 696.87,580.07 699.51,580.45"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" speed="11.11" length="16.65" width="3.20" shape="694.70,574.44 693.71,579.00 693.42,582.23 693.86,585.45 695.02,589.98"/>
        <lane id=":J32_8_1" index="1" speed="11.11" length="16.65" width="3.20" shape="691.59,573.70 690.49,578.73 690.17,582.29 690.65,585.83 691.94,590.82"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" speed="9.00" length="18.46" width="3.50" shape="691.59,573.70 689.75,578.15 686.77,580.90 682.64,581.95 677.35,581.31"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" speed="6.93" length="10.41" width="3.20" shape="678.22,577.92 680.71,578.08 682.73,577.19 684.28,575.23 685.37,572.21"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" speed="11.11" length="21.47" width="3.50" shape="678.22,577.92 682.89,578.83 688.81,579.65 694.76,580.23 699.51,580.45"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" speed="11.11" length="19.79" width="3.20" shape="678.22,577.92 683.19,579.77 687.13,582.54 690.04,586.23 691.94,590.82"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" speed="7.68" length="11.57" width="3.00" shape="722.55,733.37 722.08,730.60 720.66,728.48 718.30,726.98 714.99,726.13"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" speed="11.11" length="16.13" width="3.20" shape="722.55,733.37 722.45,728.73 722.08,725.56 721.33,722.44 720.07,717.96"/>
        <lane id=":J33_1_1" index="1" speed="11.11" length="16.13" width="3.20" shape="725.75,733.37 725.65,728.47 725.27,725.13 724.48,721.84 723.16,717.11"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" speed="8.62" length="16.63" width="3.00" shape="725.75,733.37 726.50,729.65 728.75,727.00 732.50,725.40 737.75,724.87"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" speed="6.46" length="8.95" width="3.20" shape="737.75,727.87 735.30,728.21 733.55,729.25 732.50,730.96 732.15,733.37"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" speed="8.33" length="22.83" width="3.00" shape="737.75,727.87 732.78,727.70 726.35,727.26 719.93,726.70 714.99,726.13"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" speed="9.72" length="19.67" width="3.20" shape="737.75,727.87 732.47,727.20 728.28,725.18 725.17,721.82 723.16,717.11"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" speed="8.73" length="13.59" width="3.00" shape="729.33,715.42 730.83,719.56 732.73,722.51 735.04,724.28 737.75,724.87"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" speed="11.11" length="17.84" width="3.20" shape="729.33,715.42 730.78,720.65 731.64,724.28 732.05,727.97 732.15,733.37"/>
        <lane id=":J33_8_1" index="1" speed="11.11" length="17.84" width="3.20" shape="726.25,716.27 727.63,721.25 728.45,724.70 728.85,728.22 728.95,733.37"/>
    </edge>
    <edge id=":J33_10" function="internal">
        <lane id=":J33_10_0" index="0" speed="8.13" length="19.25" width="3.00" shape="726.25,716.27 726.77,721.36 725.06,724.69 721.14,726.29 714.99,726.13"/>
    </edge>
    <edge id=":J33_11" function="internal">
        <lane id=":J33_11_0" index="0" speed="5.75" length="9.04" width="3.20" shape="715.41,723.16 718.08,723.17 719.74,722.31 720.41,720.57 720.07,717.96"/>
    </edge>
    <edge id=":J33_12" function="internal">
        <lane id=":J33_12_0" index="0" speed="8.33" length="22.41" width="3.00" shape="715.41,723.16 720.29,723.72 726.56,724.28 732.85,724.70 737.75,724.87"/>
    </edge>
    <edge id=":J33_13" function="internal">
        <lane id=":J33_13_0" index="0" speed="9.57" length="18.56" width="3.20" shape="715.41,723.16 721.34,724.52 725.57,726.67 728.10,729.62 728.95,733.37"/>
    </edge>

    <edge id="E1_J31" from="E1" to="J31" priority="3">
        <lane id="E1_J31_0" index="0" speed="11.11" length="110.06" width="3.00" shape="853.14,393.91 743.08,393.91"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" speed="11.11" length="108.41" width="3.50" shape="807.92,583.95 699.51,583.95"/>
    </edge>
    <edge id="E3_J33" from="E3" to="J33" priority="3">
        <lane id="E3_J33_0" index="0" speed="8.33" length="109.60" width="3.00" shape="847.35,727.87 737.75,727.87"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2">
        <lane id="J00_J01_0" index="0" speed="11.11" length="128.69" width="3.50" shape="259.60,242.63 258.56,371.31"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="3">
        <lane id="J00_J10_0" index="0" speed="11.11" length="118.35" width="3.50" shape="265.65,237.72 381.66,261.11"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="2">
        <lane id="J00_S0_0" index="0" speed="11.11" length="112.50" width="3.50" shape="256.14,230.44 256.14,117.94"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="2">
        <lane id="J01_J00_0" index="0" speed="11.11" length="128.69" width="3.50" shape="255.06,371.28 256.10,242.60"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2">
        <lane id="J01_J02_0" index="0" speed="11.11" length="158.06" width="3.50" shape="257.78,385.76 242.55,543.08"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" speed="11.11" length="149.29" width="3.00" shape="264.27,377.32 413.16,388.30"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="3">
        <lane id="J01_W1_0" index="0" speed="11.11" length="112.19" width="3.00" shape="248.94,379.77 136.75,379.77"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="2">
        <lane id="J02_J01_0" index="0" speed="11.11" length="158.06" width="3.50" shape="239.07,542.75 254.30,385.42"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2">
        <lane id="J02_J03_0" index="0" speed="11.11" length="158.16" width="3.50" shape="241.49,558.15 234.22,716.14"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" speed="11.11" length="164.32" width="3.50" shape="248.08,549.55 410.97,571.11"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" speed="11.11" length="112.34" width="3.50" shape="232.44,552.01 120.10,552.01"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="2">
        <lane id="J03_J02_0" index="0" speed="11.11" length="158.16" width="3.50" shape="230.72,715.98 237.99,557.98"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="3">
        <lane id="J03_J13_0" index="0" speed="8.33" length="162.26" width="3.00" shape="240.00,720.88 398.97,688.40"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="2">
        <lane id="J03_N0_0" index="0" speed="11.11" length="113.00" width="3.50" shape="233.85,731.03 233.85,844.03"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="3">
        <lane id="J03_W3_0" index="0" speed="8.33" length="112.50" width="3.00" shape="224.60,725.53 112.10,725.53"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="1">
        <lane id="J10_J11_0" index="0" speed="13.89" length="116.99" width="3.50" shape="392.30,268.59 421.35,381.92"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="3">
        <lane id="J10_J20_0" index="0" speed="11.11" length="154.31" width="3.50" shape="397.01,262.34 551.14,254.79"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="1">
        <lane id="J10_S1_0" index="0" speed="13.89" length="111.72" width="3.50" shape="387.68,256.18 387.68,144.46"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="3">
        <lane id="J11_J01_0" index="0" speed="11.11" length="149.29" width="3.00" shape="412.94,391.30 264.05,380.31"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="1">
        <lane id="J11_J10_0" index="0" speed="13.89" length="116.99" width="3.50" shape="417.96,382.79 388.91,269.46"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="1">
        <lane id="J11_J12_0" index="0" speed="13.89" length="168.17" width="3.50" shape="423.36,397.37 420.49,565.51"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" speed="11.11" length="114.01" width="3.00" shape="429.13,388.85 543.13,387.53"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" speed="11.11" length="164.32" width="3.50" shape="410.51,574.58 247.62,553.02"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="1">
        <lane id="J12_J11_0" index="0" speed="13.89" length="168.17" width="3.50" shape="416.99,565.45 419.86,397.31"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="1">
        <lane id="J12_J13_0" index="0" speed="13.89" length="100.52" width="3.50" shape="419.61,581.40 409.72,681.43"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" speed="11.11" length="119.53" width="3.50" shape="426.45,570.42 543.37,545.57"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="3">
        <lane id="J13_J03_0" index="0" speed="8.33" length="162.26" width="3.00" shape="399.57,691.34 240.60,723.82"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="1">
        <lane id="J13_J12_0" index="0" speed="13.89" length="100.52" width="3.50" shape="406.24,681.09 416.13,581.06"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="3">
        <lane id="J13_J23_0" index="0" speed="8.33" length="152.67" width="3.00" shape="415.21,687.49 567.16,702.30"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="1">
        <lane id="J13_N1_0" index="0" speed="13.89" length="112.22" width="3.50" shape="409.04,696.01 409.04,808.23"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" speed="13.89" length="121.61" width="3.50" shape="560.20,260.63 552.85,382.01"/>
        <lane id="J20_J21_1" index="1" speed="13.89" length="121.61" width="3.50" shape="556.71,260.42 549.36,381.80"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="3">
        <lane id="J20_J30_0" index="0" speed="11.11" length="130.16" width="3.50" shape="566.20,254.65 696.35,255.34"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="3">
        <lane id="J21_J11_0" index="0" speed="11.11" length="114.01" width="3.00" shape="543.17,390.53 429.16,391.85"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" speed="13.89" length="142.70" width="3.50" shape="552.45,396.12 553.07,538.81"/>
        <lane id="J21_J22_1" index="1" speed="13.89" length="142.70" width="3.50" shape="548.95,396.13 549.57,538.83"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="3">
        <lane id="J21_J31_0" index="0" speed="11.11" length="163.66" width="3.00" shape="558.33,387.69 721.96,390.70"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" speed="11.11" length="119.53" width="3.50" shape="544.10,549.00 427.18,573.85"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" speed="13.89" length="141.78" width="3.50" shape="554.65,556.27 575.88,696.45"/>
        <lane id="J22_J23_1" index="1" speed="13.89" length="141.78" width="3.50" shape="551.19,556.79 572.42,696.97"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" speed="11.11" length="121.03" width="3.50" shape="560.96,547.95 678.22,577.92"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="3">
        <lane id="J23_J13_0" index="0" speed="8.33" length="152.67" width="3.00" shape="566.87,705.28 414.92,690.48"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="3">
        <lane id="J23_J33_0" index="0" speed="8.33" length="133.40" width="3.00" shape="583.34,704.38 715.41,723.16"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" speed="13.89" length="111.97" width="3.50" shape="577.00,712.28 577.00,824.25"/>
        <lane id="J23_N2_1" index="1" speed="13.89" length="111.97" width="3.50" shape="573.50,712.28 573.50,824.25"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="3">
        <lane id="J30_E0_0" index="0" speed="11.11" length="109.48" width="3.50" shape="717.39,255.40 826.87,255.40"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="2">
        <lane id="J30_J31_0" index="0" speed="11.11" length="124.11" width="3.20" shape="712.58,261.38 736.24,383.22"/>
        <lane id="J30_J31_1" index="1" speed="11.11" length="124.11" width="3.20" shape="709.44,261.99 733.10,383.83"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="2">
        <lane id="J30_S3_0" index="0" speed="11.11" length="112.47" width="3.20" shape="702.07,249.62 702.07,137.15"/>
        <lane id="J30_S3_1" index="1" speed="11.11" length="112.47" width="3.20" shape="705.27,249.62 705.27,137.15"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="3">
        <lane id="J31_E1_0" index="0" speed="11.11" length="110.06" width="3.00" shape="743.08,390.91 853.14,390.91"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="3">
        <lane id="J31_J21_0" index="0" speed="11.11" length="163.66" width="3.00" shape="721.91,393.70 558.27,390.69"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="2">
        <lane id="J31_J30_0" index="0" speed="11.11" length="124.11" width="3.20" shape="726.82,385.05 703.16,263.21"/>
        <lane id="J31_J30_1" index="1" speed="11.11" length="124.11" width="3.20" shape="729.96,384.44 706.30,262.60"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="2">
        <lane id="J31_J32_0" index="0" speed="11.11" length="177.51" width="3.20" shape="735.85,401.76 694.70,574.44"/>
        <lane id="J31_J32_1" index="1" speed="11.11" length="177.51" width="3.20" shape="732.73,401.02 691.59,573.70"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" speed="11.11" length="108.41" width="3.50" shape="699.51,580.45 807.92,580.45"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" speed="11.11" length="121.03" width="3.50" shape="677.35,581.31 560.09,551.34"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="2">
        <lane id="J32_J31_0" index="0" speed="11.11" length="177.51" width="3.20" shape="685.37,572.21 726.51,399.54"/>
        <lane id="J32_J31_1" index="1" speed="11.11" length="177.51" width="3.20" shape="688.48,572.95 729.62,400.28"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="2">
        <lane id="J32_J33_0" index="0" speed="11.11" length="130.05" width="3.20" shape="695.02,589.98 729.33,715.42"/>
        <lane id="J32_J33_1" index="1" speed="11.11" length="130.05" width="3.20" shape="691.94,590.82 726.25,716.27"/>
    </edge>
    <edge id="J33_E3" from="J33" to="E3" priority="3">
        <lane id="J33_E3_0" index="0" speed="8.33" length="109.60" width="3.00" shape="737.75,724.87 847.35,724.87"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="3">
        <lane id="J33_J23_0" index="0" speed="8.33" length="133.40" width="3.00" shape="714.99,726.13 582.92,707.35"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="2">
        <lane id="J33_J32_0" index="0" speed="11.11" length="130.05" width="3.20" shape="720.07,717.96 685.76,592.51"/>
        <lane id="J33_J32_1" index="1" speed="11.11" length="130.05" width="3.20" shape="723.16,717.11 688.85,591.67"/>
    </edge>
    <edge id="J33_N3" from="J33" to="N3" priority="2">
        <lane id="J33_N3_0" index="0" speed="11.11" length="113.00" width="3.20" shape="732.15,733.37 732.15,846.37"/>
        <lane id="J33_N3_1" index="1" speed="11.11" length="113.00" width="3.20" shape="728.95,733.37 728.95,846.37"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="2">
        <lane id="N0_J03_0" index="0" speed="11.11" length="113.00" width="3.50" shape="230.35,844.03 230.35,731.03"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="1">
        <lane id="N1_J13_0" index="0" speed="13.89" length="112.22" width="3.50" shape="405.54,808.23 405.54,696.01"/>
    </edge>
    <edge id="N3_J33" from="N3" to="J33" priority="2">
        <lane id="N3_J33_0" index="0" speed="11.11" length="113.00" width="3.20" shape="722.55,846.37 722.55,733.37"/>
        <lane id="N3_J33_1" index="1" speed="11.11" length="113.00" width="3.20" shape="725.75,846.37 725.75,733.37"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="2">
        <lane id="S0_J00_0" index="0" speed="11.11" length="112.50" width="3.50" shape="259.64,117.94 259.64,230.44"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="1">
        <lane id="S1_J10_0" index="0" speed="13.89" length="111.72" width="3.50" shape="391.18,144.46 391.18,256.18"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" speed="13.89" length="112.52" width="3.50" shape="560.45,136.34 560.45,248.86"/>
        <lane id="S2_J20_1" index="1" speed="13.89" length="112.52" width="3.50" shape="556.95,136.34 556.95,248.86"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="2">
        <lane id="S3_J30_0" index="0" speed="11.11" length="112.47" width="3.20" shape="711.67,137.15 711.67,249.62"/>
        <lane id="S3_J30_1" index="1" speed="11.11" length="112.47" width="3.20" shape="708.47,137.15 708.47,249.62"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="3">
        <lane id="W0_J00_0" index="0" speed="11.11" length="112.50" width="3.50" shape="137.89,236.19 250.39,236.19"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" speed="11.11" length="112.19" width="3.00" shape="136.75,376.77 248.94,376.77"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" speed="11.11" length="112.34" width="3.50" shape="120.10,548.51 232.44,548.51"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="3">
        <lane id="W3_J03_0" index="0" speed="8.33" length="112.50" width="3.00" shape="112.10,722.53 224.60,722.53"/>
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
        <phase duration="25" state="GgGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="2"  state="rrrrrrr"/>
        <phase duration="25" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
        <phase duration="2"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrrrGg"/>
        <phase duration="3"  state="yyrrrryy"/>
        <phase duration="2"  state="rrrrrrrr"/>
        <phase duration="25" state="rrGGGGrr"/>
        <phase duration="3"  state="rryyyyrr"/>
        <phase duration="2"  state="rrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrrrGg"/>
        <phase duration="3"  state="yyrrrryy"/>
        <phase duration="2"  state="rrrrrrrr"/>
        <phase duration="25" state="rrGGGGrr"/>
        <phase duration="3"  state="rryyyyrr"/>
        <phase duration="2"  state="rrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J31" type="static" programID="0" offset="0">
        <phase duration="25" state="GGgrrrrGGgrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="rrrGGGgrrrGGGg"/>
        <phase duration="3"  state="rrryyyyrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="826.87" y="257.15" incLanes="J30_E0_0" intLanes="" shape="826.87,253.65 826.87,257.15"/>
    <junction id="E1" type="dead_end" x="853.14" y="392.41" incLanes="J31_E1_0" intLanes="" shape="853.14,392.41 853.14,389.41 853.14,392.41"/>
    <junction id="E2" type="dead_end" x="807.92" y="582.20" incLanes="J32_E2_0" intLanes="" shape="807.92,582.20 807.92,578.70 807.92,582.20"/>
    <junction id="E3" type="dead_end" x="847.35" y="726.37" incLanes="J33_E3_0" intLanes="" shape="847.35,726.37 847.35,723.37 847.35,726.37"/>
    <junction id="J00" type="priority" x="257.89" y="237.94" incLanes="S0_J00_0 W0_J00_0 J01_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_2_0 :J00_3_0 :J00_4_0 :J00_5_0 :J00_6_0" shape="265.31,239.44 266.00,236.00 263.44,234.97 262.54,234.15 261.90,233.12 261.52,231.88 261.39,230.44 254.39,230.44 253.95,232.66 253.39,233.44 252.61,234.00 251.61,234.33 250.39,234.44 250.39,237.94 252.61,238.46 253.38,239.10 253.93,240.01 254.25,241.17 254.35,242.59 261.35,242.64 261.81,240.51 262.36,239.84 263.12,239.44 264.11,239.30">
        <request index="0" response="0001000" foes="1001000" cont="0"/>
        <request index="1" response="0011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0100000" cont="0"/>
        <request index="3" response="0000000" foes="1100011" cont="0"/>
        <request index="4" response="0000000" foes="1100010" cont="0"/>
        <request index="5" response="0011100" foes="0011100" cont="0"/>
        <request index="6" response="0011011" foes="0011011" cont="0"/>
    </junction>
    <junction id="J01" type="priority_stop" x="256.75" y="378.27" incLanes="J11_J01_0 J00_J01_0 W1_J01_0 J02_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_12_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_13_0 :J01_9_0 :J01_10_0 :J01_11_0" shape="263.94,381.81 264.38,375.82 262.10,375.19 261.31,374.55 260.74,373.69 260.41,372.62 260.31,371.33 253.31,371.27 252.81,373.49 252.20,374.27 251.35,374.83 250.27,375.16 248.94,375.27 248.94,381.27 251.12,381.71 251.85,382.27 252.33,383.04 252.56,384.03 252.56,385.25 259.53,385.93 260.21,383.51 260.84,382.69 261.68,382.14 262.71,381.84">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000111000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J02" type="traffic_light" x="240.10" y="550.26" incLanes="J12_J02_0 J01_J02_0 W2_J02_0 J03_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_12_0 :J02_3_0 :J02_4_0 :J02_13_0 :J02_6_0 :J02_7_0 :J02_14_0 :J02_9_0 :J02_10_0 :J02_15_0" shape="247.39,554.75 248.30,547.82 245.91,547.05 245.10,546.38 244.57,545.53 244.30,544.48 244.29,543.25 237.33,542.58 236.60,544.90 235.90,545.71 234.97,546.30 233.82,546.64 232.44,546.76 232.44,553.76 234.64,554.22 235.39,554.80 235.91,555.60 236.19,556.64 236.24,557.90 243.24,558.23 243.78,556.06 244.37,555.36 245.16,554.91 246.17,554.71">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="100000100000" foes="111100110000" cont="0"/>
        <request index="2"  response="100011100000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="1"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="100000100000" foes="110000111100" cont="0"/>
        <request index="8"  response="100000100011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="1"/>
    </junction>
    <junction id="J03" type="allway_stop" x="232.10" y="724.03" incLanes="N0_J03_0 J13_J03_0 J02_J03_0 W3_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_2_0 :J03_3_0 :J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_8_0 :J03_9_0 :J03_10_0 :J03_11_0" shape="228.60,731.03 235.60,731.03 236.19,728.32 236.92,727.27 237.96,726.41 239.28,725.75 240.90,725.29 239.70,719.42 237.54,719.42 236.81,719.02 236.30,718.35 236.02,717.42 235.96,716.22 228.97,715.90 228.38,718.75 227.76,719.75 226.92,720.46 225.87,720.89 224.60,721.03 224.60,727.03 226.82,727.47 227.60,728.03 228.16,728.81 228.49,729.81">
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
    <junction id="J10" type="traffic_light" x="389.43" y="264.46" incLanes="J11_J10_0 S1_J10_0 J00_J10_0" intLanes=":J10_0_0 :J10_7_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_5_0 :J10_6_0" shape="387.21,269.90 393.99,268.16 393.90,265.98 394.27,265.20 394.93,264.63 395.87,264.25 397.10,264.08 396.93,260.59 394.71,260.19 393.93,259.59 393.37,258.72 393.04,257.58 392.93,256.18 385.93,256.18 385.49,258.32 384.95,258.99 384.19,259.39 383.21,259.52 382.01,259.39 381.32,262.82 383.88,264.00 384.94,265.03 385.85,266.35 386.61,267.98">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="1"/>
        <request index="2" response="0100000" foes="0100010" cont="0"/>
        <request index="3" response="1100000" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000001" cont="0"/>
        <request index="5" response="0000010" foes="0001111" cont="0"/>
        <request index="6" response="0000010" foes="0001011" cont="0"/>
    </junction>
    <junction id="J11" type="priority_stop" x="421.73" y="390.44" incLanes="J21_J11_0 J10_J11_0 J01_J11_0 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_12_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_13_0 :J11_9_0 :J11_10_0 :J11_11_0" shape="429.18,393.35 429.11,387.35 426.42,386.73 425.32,385.91 424.40,384.77 423.64,383.30 423.05,381.49 416.27,383.23 416.38,385.35 416.02,386.06 415.38,386.54 414.46,386.79 413.27,386.81 412.83,392.79 415.80,393.47 416.83,394.11 417.56,394.96 417.99,396.02 418.11,397.28 425.11,397.40 425.59,395.17 426.16,394.39 426.95,393.82 427.96,393.48">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110011110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="111110000110" foes="111110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000011" foes="110000110011" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110111110" cont="0"/>
    </junction>
    <junction id="J12" type="priority_stop" x="418.60" y="573.88" incLanes="J22_J12_0 J11_J12_0 J02_J12_0 J13_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_12_0 :J12_3_0 :J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_13_0 :J12_9_0 :J12_10_0 :J12_11_0" shape="427.54,575.56 426.09,568.71 423.92,568.73 423.17,568.33 422.64,567.67 422.33,566.74 422.24,565.54 415.24,565.42 414.76,567.85 414.20,568.65 413.41,569.17 412.42,569.41 411.20,569.37 410.28,576.31 412.74,577.08 413.56,577.75 414.11,578.61 414.39,579.65 414.39,580.89 421.36,581.58 422.25,578.77 423.14,577.67 424.32,576.77 425.78,576.06">
        <request index="0"  response="000000000000" foes="000100010000" cont="0"/>
        <request index="1"  response="000000000000" foes="111100110000" cont="0"/>
        <request index="2"  response="000011000000" foes="110111110000" cont="1"/>
        <request index="3"  response="000010000000" foes="100010000000" cont="0"/>
        <request index="4"  response="000110000111" foes="100110000111" cont="0"/>
        <request index="5"  response="011110000110" foes="011110000110" cont="0"/>
        <request index="6"  response="000000000000" foes="010000000100" cont="0"/>
        <request index="7"  response="000000000000" foes="110000111100" cont="0"/>
        <request index="8"  response="000000000111" foes="110000110111" cont="1"/>
        <request index="9"  response="000000000010" foes="000000100010" cont="0"/>
        <request index="10" response="000111000110" foes="000111100110" cont="0"/>
        <request index="11" response="000110011110" foes="000110011110" cont="0"/>
    </junction>
    <junction id="J13" type="priority_stop" x="407.29" y="688.23" incLanes="N1_J13_0 J23_J13_0 J12_J13_0 J03_J13_0" intLanes=":J13_0_0 :J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_12_0 :J13_6_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0 :J13_13_0" shape="403.79,696.01 410.79,696.01 411.23,693.59 411.79,692.79 412.56,692.25 413.55,691.98 414.77,691.97 415.35,686.00 413.02,685.33 412.24,684.69 411.72,683.86 411.46,682.83 411.46,681.60 404.50,680.91 403.63,683.77 402.80,684.88 401.69,685.78 400.31,686.46 398.67,686.93 399.87,692.81 402.05,692.81 402.81,693.21 403.35,693.87 403.68,694.81">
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
    <junction id="J20" type="allway_stop" x="555.20" y="256.34" incLanes="S2_J20_0 S2_J20_1 J10_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0" shape="566.19,256.40 566.21,252.90 563.98,252.44 563.20,251.88 562.65,251.09 562.31,250.09 562.20,248.86 555.20,248.86 554.74,251.09 554.16,251.89 553.36,252.48 552.32,252.87 551.05,253.04 551.23,256.53 553.41,256.87 554.15,257.38 554.65,258.13 554.92,259.10 554.96,260.31 561.95,260.73 562.54,258.32 563.14,257.47 563.95,256.87 564.97,256.51">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00110" foes="00110" cont="0"/>
    </junction>
    <junction id="J21" type="allway_stop" x="547.17" y="388.98" incLanes="J31_J21_0 J20_J21_0 J20_J21_1 J11_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_2_0 :J21_3_0 :J21_3_1 :J21_5_0 :J21_6_0 :J21_7_0" shape="547.20,396.14 554.20,396.11 554.64,393.90 555.20,393.13 555.99,392.59 557.00,392.27 558.25,392.18 558.36,386.19 556.16,385.70 555.42,385.13 554.91,384.35 554.64,383.34 554.60,382.12 547.61,381.70 547.00,384.08 546.36,384.92 545.50,385.52 544.42,385.89 543.11,386.03 543.18,392.03 545.41,392.46 546.19,393.03 546.75,393.83 547.08,394.87">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="10111000" foes="10111000" cont="0"/>
        <request index="2" response="01000000" foes="01000000" cont="0"/>
        <request index="3" response="11000011" foes="11000011" cont="0"/>
        <request index="4" response="11000011" foes="11000011" cont="0"/>
        <request index="5" response="11000010" foes="11000010" cont="0"/>
        <request index="6" response="00111100" foes="00111100" cont="0"/>
        <request index="7" response="00111010" foes="00111010" cont="0"/>
    </junction>
    <junction id="J22" type="traffic_light" x="547.85" y="546.41" incLanes="J32_J22_0 J21_J22_0 J21_J22_1 J12_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_3_1 :J22_5_0 :J22_6_0 :J22_8_0" shape="549.46,557.05 556.38,556.00 556.48,553.92 556.90,553.29 557.57,552.93 558.49,552.85 559.66,553.04 561.39,546.26 559.39,545.59 557.75,544.69 556.47,543.56 555.56,542.20 555.01,540.62 554.82,538.80 547.82,538.84 547.29,541.17 546.62,542.09 545.69,542.85 544.48,543.44 543.01,543.86 544.46,550.71 546.76,551.04 547.67,551.88 548.42,553.16 549.02,554.88">
        <request index="0" response="00000000" foes="00011000" cont="0"/>
        <request index="1" response="00000000" foes="10111000" cont="0"/>
        <request index="2" response="01000000" foes="01000000" cont="0"/>
        <request index="3" response="11000011" foes="11000011" cont="0"/>
        <request index="4" response="11000011" foes="11000011" cont="0"/>
        <request index="5" response="11000010" foes="11000010" cont="0"/>
        <request index="6" response="00000000" foes="00111100" cont="0"/>
        <request index="7" response="00000010" foes="00111010" cont="1"/>
    </junction>
    <junction id="J23" type="traffic_light" x="571.75" y="704.25" incLanes="J33_J23_0 J22_J23_0 J22_J23_1 J13_J23_0" intLanes=":J23_0_0 :J23_1_0 :J23_2_0 :J23_3_0 :J23_3_1 :J23_5_0 :J23_6_0 :J23_8_0" shape="571.75,712.28 578.75,712.28 579.19,710.12 579.74,709.42 580.51,708.97 581.50,708.78 582.71,708.84 583.55,702.90 580.65,701.83 579.55,700.86 578.67,699.60 578.03,698.04 577.61,696.19 570.69,697.24 570.58,699.39 570.14,700.10 569.45,700.58 568.51,700.81 567.31,700.80 566.72,706.77 569.52,707.60 570.49,708.39 571.19,709.44 571.61,710.73">
        <request index="0" response="00000000" foes="00011000" cont="0"/>
        <request index="1" response="00000000" foes="10111000" cont="0"/>
        <request index="2" response="01000000" foes="01000000" cont="0"/>
        <request index="3" response="11000011" foes="11000011" cont="0"/>
        <request index="4" response="11000011" foes="11000011" cont="0"/>
        <request index="5" response="11000010" foes="11000010" cont="0"/>
        <request index="6" response="00000000" foes="00111100" cont="0"/>
        <request index="7" response="00000010" foes="00111010" cont="1"/>
    </junction>
    <junction id="J30" type="allway_stop" x="706.87" y="257.15" incLanes="J31_J30_0 J31_J30_1 S3_J30_0 S3_J30_1 J20_J30_0" intLanes=":J30_0_0 :J30_0_1 :J30_2_0 :J30_3_0 :J30_4_0 :J30_4_1 :J30_6_0 :J30_7_0 :J30_8_0" shape="701.59,263.52 714.15,261.08 714.17,258.90 714.58,258.13 715.25,257.59 716.19,257.26 717.39,257.15 717.39,253.65 715.10,253.20 714.30,252.64 713.73,251.86 713.38,250.85 713.27,249.62 700.47,249.62 700.01,251.84 699.44,252.61 698.64,253.16 697.62,253.49 696.36,253.59 696.34,257.09 698.70,257.82 699.65,258.71 700.45,259.96 701.10,261.56">
        <request index="0" response="111000000" foes="111000000" cont="0"/>
        <request index="1" response="111000000" foes="111000000" cont="0"/>
        <request index="2" response="110111000" foes="110111000" cont="0"/>
        <request index="3" response="010000100" foes="010000100" cont="0"/>
        <request index="4" response="110000100" foes="110000100" cont="0"/>
        <request index="5" response="110000100" foes="110000100" cont="0"/>
        <request index="6" response="000000011" foes="000000011" cont="0"/>
        <request index="7" response="000111111" foes="000111111" cont="0"/>
        <request index="8" response="000110111" foes="000110111" cont="0"/>
    </junction>
    <junction id="J31" type="traffic_light" x="733.14" y="392.41" incLanes="E1_J31_0 J30_J31_0 J30_J31_1 J21_J31_0 J32_J31_0 J32_J31_1" intLanes=":J31_0_0 :J31_1_0 :J31_14_0 :J31_3_0 :J31_4_0 :J31_4_1 :J31_15_0 :J31_7_0 :J31_8_0 :J31_16_0 :J31_10_0 :J31_11_0 :J31_11_1 :J31_17_0" shape="743.08,395.41 743.08,389.41 740.71,388.69 739.76,387.79 738.96,386.52 738.31,384.90 737.81,382.91 725.25,385.35 725.23,387.52 724.82,388.28 724.14,388.81 723.20,389.12 721.99,389.20 721.88,395.20 724.00,395.68 724.65,396.23 725.02,397.00 725.12,397.98 724.95,399.17 737.40,402.13 738.00,400.08 738.74,398.40 739.62,397.09 740.64,396.16 741.79,395.60">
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
    <junction id="J32" type="allway_stop" x="687.92" y="582.20" incLanes="J33_J32_0 J33_J32_1 E2_J32_0 J31_J32_0 J31_J32_1 J22_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_3_0 :J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_10_0 :J32_11_0 :J32_12_0 :J32_13_0" shape="684.22,592.94 696.57,589.56 696.43,587.41 696.78,586.66 697.41,586.13 698.32,585.81 699.51,585.70 699.51,578.70 697.29,578.27 696.61,577.73 696.21,576.97 696.09,576.00 696.26,574.81 683.81,571.84 682.67,574.71 681.88,575.62 680.95,576.17 679.87,576.37 678.65,576.22 676.92,583.00 679.92,584.67 681.21,586.11 682.36,587.98 683.36,590.25">
        <request index="0"  response="00010000100000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11110001100000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11110001100000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="10011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="01000000001000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011111001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="J33" type="allway_stop" x="727.35" y="726.37" incLanes="N3_J33_0 N3_J33_1 E3_J33_0 J32_J33_0 J32_J33_1 J23_J33_0" intLanes=":J33_0_0 :J33_1_0 :J33_1_1 :J33_3_0 :J33_4_0 :J33_5_0 :J33_6_0 :J33_7_0 :J33_8_0 :J33_8_1 :J33_10_0 :J33_11_0 :J33_12_0 :J33_13_0" shape="720.95,733.37 733.75,733.37 734.19,731.15 734.75,730.37 735.53,729.81 736.53,729.48 737.75,729.37 737.75,723.37 734.95,722.44 733.74,721.28 732.66,719.65 731.70,717.56 730.88,715.00 718.53,718.38 718.68,720.46 718.33,721.13 717.71,721.56 716.80,721.74 715.62,721.67 714.78,727.61 718.21,728.64 719.41,729.49 720.26,730.56 720.78,731.85">
        <request index="0"  response="00010000100000" foes="00010000100000" cont="0"/>
        <request index="1"  response="11110001100000" foes="11110001100000" cont="0"/>
        <request index="2"  response="11110001100000" foes="11110001100000" cont="0"/>
        <request index="3"  response="11001111100000" foes="11001111100000" cont="0"/>
        <request index="4"  response="00001100000000" foes="00001100000000" cont="0"/>
        <request index="5"  response="10011100001111" foes="10011100001111" cont="0"/>
        <request index="6"  response="01011100001110" foes="01011100001110" cont="0"/>
        <request index="7"  response="01000000001000" foes="01000000001000" cont="0"/>
        <request index="8"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="9"  response="11000001111000" foes="11000001111000" cont="0"/>
        <request index="10" response="11000001100111" foes="11000001100111" cont="0"/>
        <request index="11" response="00000000000110" foes="00000000000110" cont="0"/>
        <request index="12" response="00011111001110" foes="00011111001110" cont="0"/>
        <request index="13" response="00011100101110" foes="00011100101110" cont="0"/>
    </junction>
    <junction id="N0" type="dead_end" x="232.10" y="844.03" incLanes="J03_N0_0" intLanes="" shape="232.10,844.03 235.60,844.03 232.10,844.03"/>
    <junction id="N1" type="dead_end" x="407.29" y="808.23" incLanes="J13_N1_0" intLanes="" shape="407.29,808.23 410.79,808.23 407.29,808.23"/>
    <junction id="N2" type="dead_end" x="571.75" y="824.25" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="578.75,824.25 571.75,824.25"/>
    <junction id="N3" type="dead_end" x="727.35" y="846.37" incLanes="J33_N3_0 J33_N3_1" intLanes="" shape="727.35,846.37 733.75,846.37 727.35,846.37"/>
    <junction id="S0" type="dead_end" x="257.89" y="117.94" incLanes="J00_S0_0" intLanes="" shape="257.89,117.94 254.39,117.94 257.89,117.94"/>
    <junction id="S1" type="dead_end" x="389.43" y="144.46" incLanes="J10_S1_0" intLanes="" shape="389.43,144.46 385.93,144.46 389.43,144.46"/>
    <junction id="S2" type="dead_end" x="555.20" y="136.34" incLanes="" intLanes="" shape="555.20,136.34 562.20,136.34"/>
    <junction id="S3" type="dead_end" x="706.87" y="137.15" incLanes="J30_S3_0 J30_S3_1" intLanes="" shape="706.87,137.15 700.47,137.15 706.87,137.15"/>
    <junction id="W0" type="dead_end" x="137.89" y="237.94" incLanes="" intLanes="" shape="137.89,237.94 137.89,234.44"/>
    <junction id="W1" type="dead_end" x="136.75" y="378.27" incLanes="J01_W1_0" intLanes="" shape="136.75,378.27 136.75,381.27 136.75,378.27"/>
    <junction id="W2" type="dead_end" x="120.10" y="550.26" incLanes="J02_W2_0" intLanes="" shape="120.10,550.26 120.10,553.76 120.10,550.26"/>
    <junction id="W3" type="dead_end" x="112.10" y="724.03" incLanes="J03_W3_0" intLanes="" shape="112.10,724.03 112.10,727.03 112.10,724.03"/>

    <junction id=":J01_12_0" type="internal" x="260.46" y="379.57" incLanes=":J01_2_0 W1_J01_0" intLanes=":J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_10_0 :J01_11_0"/>
    <junction id=":J01_13_0" type="internal" x="253.36" y="377.46" incLanes=":J01_8_0 J11_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_4_0 :J01_5_0 :J01_10_0 :J01_11_0"/>
    <junction id=":J02_12_0" type="internal" x="243.59" y="551.12" incLanes=":J02_2_0 W2_J02_0" intLanes=":J02_4_0 :J02_5_0 :J02_6_0 :J02_7_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_13_0" type="internal" x="240.92" y="546.96" incLanes=":J02_5_0 J03_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0"/>
    <junction id=":J02_14_0" type="internal" x="236.75" y="550.18" incLanes=":J02_8_0 J12_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_4_0 :J02_5_0 :J02_10_0 :J02_11_0"/>
    <junction id=":J02_15_0" type="internal" x="239.94" y="553.70" incLanes=":J02_11_0 J01_J02_0" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_7_0 :J02_8_0"/>
    <junction id=":J10_7_0" type="internal" x="388.95" y="266.23" incLanes=":J10_1_0 S1_J10_0" intLanes=":J10_2_0 :J10_3_0 :J10_5_0 :J10_6_0"/>
    <junction id=":J11_12_0" type="internal" x="424.96" y="390.65" incLanes=":J11_2_0 J01_J11_0" intLanes=":J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_10_0 :J11_11_0"/>
    <junction id=":J11_13_0" type="internal" x="416.98" y="389.47" incLanes=":J11_8_0 J21_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_4_0 :J11_5_0 :J11_10_0 :J11_11_0"/>
    <junction id=":J12_12_0" type="internal" x="421.97" y="573.87" incLanes=":J12_2_0 J02_J12_0" intLanes=":J12_4_0 :J12_5_0 :J12_6_0 :J12_7_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J12_13_0" type="internal" x="415.09" y="572.22" incLanes=":J12_8_0 J22_J12_0" intLanes=":J12_0_0 :J12_1_0 :J12_4_0 :J12_5_0 :J12_10_0 :J12_11_0"/>
    <junction id=":J13_12_0" type="internal" x="411.44" y="689.69" incLanes=":J13_5_0 J03_J13_0" intLanes=":J13_1_0 :J13_2_0 :J13_7_0 :J13_8_0 :J13_9_0 :J13_10_0"/>
    <junction id=":J13_13_0" type="internal" x="403.63" y="688.20" incLanes=":J13_11_0 J23_J13_0" intLanes=":J13_1_0 :J13_2_0 :J13_3_0 :J13_4_0 :J13_7_0 :J13_8_0"/>
    <junction id=":J22_8_0" type="internal" x="546.36" y="546.04" incLanes=":J22_7_0 J32_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_3_0 :J22_3_1 :J22_5_0"/>
    <junction id=":J23_8_0" type="internal" x="569.93" y="703.15" incLanes=":J23_7_0 J33_J23_0" intLanes=":J23_0_0 :J23_1_0 :J23_3_0 :J23_3_1 :J23_5_0"/>
    <junction id=":J31_14_0" type="internal" x="738.03" y="393.32" incLanes=":J31_2_0 J21_J31_0" intLanes=":J31_4_0 :J31_4_1 :J31_6_0 :J31_7_0 :J31_8_0 :J31_11_0 :J31_11_1 :J31_13_0"/>
    <junction id=":J31_15_0" type="internal" x="733.14" y="388.00" incLanes=":J31_6_0 J32_J31_0 J32_J31_1" intLanes=":J31_1_0 :J31_2_0 :J31_8_0 :J31_9_0 :J31_10_0 :J31_11_0 :J31_11_1"/>
    <junction id=":J31_16_0" type="internal" x="726.96" y="391.36" incLanes=":J31_9_0 E1_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_4_1 :J31_6_0 :J31_11_0 :J31_11_1 :J31_13_0"/>
    <junction id=":J31_17_0" type="internal" x="731.23" y="396.34" incLanes=":J31_13_0 J30_J31_0 J30_J31_1" intLanes=":J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_4_1 :J31_8_0 :J31_9_0"/>

    <connection from="E1_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_0_0" tl="J31" linkIndex="0" dir="r" state="O"/>
    <connection from="E1_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_1_0" tl="J31" linkIndex="1" dir="s" state="O"/>
    <connection from="E1_J31" to="J31_J30" fromLane="0" toLane="1" via=":J31_2_0" tl="J31" linkIndex="2" dir="l" state="o"/>
    <connection from="E2_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_4_0" dir="r" state="w"/>
    <connection from="E2_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_5_0" dir="s" state="w"/>
    <connection from="E2_J32" to="J32_J31" fromLane="0" toLane="1" via=":J32_6_0" dir="l" state="w"/>
    <connection from="E3_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_4_0" dir="r" state="w"/>
    <connection from="E3_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_5_0" dir="s" state="w"/>
    <connection from="E3_J33" to="J33_J32" fromLane="0" toLane="1" via=":J33_6_0" dir="l" state="w"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_3_0" dir="r" state="s"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_4_0" dir="s" state="s"/>
    <connection from="J00_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_5_0" dir="l" state="s"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_4_0" tl="J10" linkIndex="4" dir="r" state="O"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_5_0" tl="J10" linkIndex="5" dir="s" state="O"/>
    <connection from="J00_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_6_0" tl="J10" linkIndex="6" dir="l" state="O"/>
    <connection from="J01_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_5_0" dir="s" state="m"/>
    <connection from="J01_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_6_0" dir="l" state="m"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_3_0" tl="J02" linkIndex="3" dir="r" state="o"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_4_0" tl="J02" linkIndex="4" dir="s" state="o"/>
    <connection from="J01_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_5_0" tl="J02" linkIndex="5" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_6_0" dir="r" state="M"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_7_0" dir="s" state="M"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_8_0" dir="l" state="m"/>
    <connection from="J02_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_9_0" dir="r" state="s"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_10_0" dir="s" state="s"/>
    <connection from="J02_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_11_0" dir="l" state="s"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_6_0" dir="r" state="w"/>
    <connection from="J02_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_7_0" dir="s" state="w"/>
    <connection from="J02_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_8_0" dir="l" state="w"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_6_0" dir="r" state="M"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_7_0" dir="s" state="M"/>
    <connection from="J02_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_8_0" dir="l" state="m"/>
    <connection from="J03_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_9_0" tl="J02" linkIndex="9" dir="r" state="o"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_10_0" tl="J02" linkIndex="10" dir="s" state="o"/>
    <connection from="J03_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_9_0" dir="r" state="M"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_10_0" dir="s" state="M"/>
    <connection from="J03_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_11_0" dir="l" state="m"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_3_0" dir="r" state="s"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_4_0" dir="s" state="s"/>
    <connection from="J10_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_5_0" dir="l" state="s"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_3_0" dir="s" state="w"/>
    <connection from="J10_J20" to="J20_J21" fromLane="0" toLane="1" via=":J20_4_0" dir="l" state="w"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_0_0" dir="r" state="M"/>
    <connection from="J11_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_1_0" dir="s" state="M"/>
    <connection from="J11_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_2_0" dir="l" state="m"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_0_0" tl="J10" linkIndex="0" dir="s" state="o"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_1_0" tl="J10" linkIndex="1" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_3_0" dir="r" state="s"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_4_0" dir="s" state="s"/>
    <connection from="J11_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_5_0" dir="l" state="s"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_6_0" dir="s" state="w"/>
    <connection from="J11_J21" to="J21_J22" fromLane="0" toLane="1" via=":J21_7_0" dir="l" state="w"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="O"/>
    <connection from="J12_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="O"/>
    <connection from="J12_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_2_0" tl="J02" linkIndex="2" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_9_0" dir="r" state="s"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_10_0" dir="s" state="s"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_11_0" dir="l" state="s"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_6_0" dir="r" state="s"/>
    <connection from="J12_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_7_0" dir="s" state="s"/>
    <connection from="J12_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_8_0" dir="l" state="s"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_6_0" tl="J22" linkIndex="6" dir="s" state="O"/>
    <connection from="J12_J22" to="J22_J23" fromLane="0" toLane="1" via=":J22_7_0" tl="J22" linkIndex="7" dir="l" state="o"/>
    <connection from="J13_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_3_0" dir="r" state="w"/>
    <connection from="J13_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_4_0" dir="s" state="w"/>
    <connection from="J13_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_5_0" dir="l" state="w"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_9_0" dir="r" state="s"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_10_0" dir="s" state="s"/>
    <connection from="J13_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_11_0" dir="l" state="s"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_6_0" tl="J23" linkIndex="6" dir="s" state="O"/>
    <connection from="J13_J23" to="J23_N2" fromLane="0" toLane="1" via=":J23_7_0" tl="J23" linkIndex="7" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_2_0" dir="r" state="w"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_3_0" dir="s" state="w"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_3_1" dir="s" state="w"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="0" via=":J21_5_0" dir="l" state="w"/>
    <connection from="J20_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_6_0" dir="r" state="w"/>
    <connection from="J20_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_7_0" dir="s" state="w"/>
    <connection from="J20_J30" to="J30_J31" fromLane="0" toLane="1" via=":J30_8_0" dir="l" state="w"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_0_0" dir="r" state="M"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_1_0" dir="s" state="M"/>
    <connection from="J21_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_2_0" dir="l" state="m"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_2_0" tl="J22" linkIndex="2" dir="r" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_3_0" tl="J22" linkIndex="3" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_3_1" tl="J22" linkIndex="4" dir="s" state="o"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="0" via=":J22_5_0" tl="J22" linkIndex="5" dir="l" state="o"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_7_0" tl="J31" linkIndex="7" dir="r" state="O"/>
    <connection from="J21_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_8_0" tl="J31" linkIndex="8" dir="s" state="O"/>
    <connection from="J21_J31" to="J31_J32" fromLane="0" toLane="1" via=":J31_9_0" tl="J31" linkIndex="9" dir="l" state="o"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_0_0" dir="r" state="M"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_1_0" dir="s" state="M"/>
    <connection from="J22_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_2_0" dir="l" state="m"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_2_0" tl="J23" linkIndex="2" dir="r" state="o"/>
    <connection from="J22_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_3_0" tl="J23" linkIndex="3" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_3_1" tl="J23" linkIndex="4" dir="s" state="o"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="0" via=":J23_5_0" tl="J23" linkIndex="5" dir="l" state="o"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_11_0" dir="r" state="w"/>
    <connection from="J22_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_12_0" dir="s" state="w"/>
    <connection from="J22_J32" to="J32_J33" fromLane="0" toLane="1" via=":J32_13_0" dir="l" state="w"/>
    <connection from="J23_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_3_0" dir="r" state="M"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_4_0" dir="s" state="M"/>
    <connection from="J23_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_5_0" dir="l" state="m"/>
    <connection from="J23_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_11_0" dir="r" state="w"/>
    <connection from="J23_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_12_0" dir="s" state="w"/>
    <connection from="J23_J33" to="J33_N3" fromLane="0" toLane="1" via=":J33_13_0" dir="l" state="w"/>
    <connection from="J30_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_3_0" tl="J31" linkIndex="3" dir="r" state="o"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_4_0" tl="J31" linkIndex="4" dir="s" state="o"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_4_1" tl="J31" linkIndex="5" dir="s" state="o"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="0" via=":J31_6_0" tl="J31" linkIndex="6" dir="l" state="o"/>
    <connection from="J31_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_0_0" dir="r" state="w"/>
    <connection from="J31_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_1_0" dir="s" state="w"/>
    <connection from="J31_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_0_0" dir="s" state="w"/>
    <connection from="J31_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_0_1" dir="s" state="w"/>
    <connection from="J31_J30" to="J30_E0" fromLane="1" toLane="0" via=":J30_2_0" dir="l" state="w"/>
    <connection from="J31_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_7_0" dir="r" state="w"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_8_0" dir="s" state="w"/>
    <connection from="J31_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_8_1" dir="s" state="w"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="0" via=":J32_10_0" dir="l" state="w"/>
    <connection from="J32_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="O"/>
    <connection from="J32_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="O"/>
    <connection from="J32_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_10_0" tl="J31" linkIndex="10" dir="r" state="o"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_11_0" tl="J31" linkIndex="11" dir="s" state="o"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_11_1" tl="J31" linkIndex="12" dir="s" state="o"/>
    <connection from="J32_J31" to="J31_E1" fromLane="1" toLane="0" via=":J31_13_0" tl="J31" linkIndex="13" dir="l" state="o"/>
    <connection from="J32_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_7_0" dir="r" state="w"/>
    <connection from="J32_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_8_0" dir="s" state="w"/>
    <connection from="J32_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_8_1" dir="s" state="w"/>
    <connection from="J32_J33" to="J33_J23" fromLane="1" toLane="0" via=":J33_10_0" dir="l" state="w"/>
    <connection from="J33_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="O"/>
    <connection from="J33_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="O"/>
    <connection from="J33_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_0_0" dir="r" state="w"/>
    <connection from="J33_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_1_0" dir="s" state="w"/>
    <connection from="J33_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_1_1" dir="s" state="w"/>
    <connection from="J33_J32" to="J32_E2" fromLane="1" toLane="0" via=":J32_3_0" dir="l" state="w"/>
    <connection from="N0_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_0_0" dir="r" state="w"/>
    <connection from="N0_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_1_0" dir="s" state="w"/>
    <connection from="N0_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_2_0" dir="l" state="w"/>
    <connection from="N1_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_0_0" dir="r" state="s"/>
    <connection from="N1_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_1_0" dir="s" state="s"/>
    <connection from="N1_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_2_0" dir="l" state="s"/>
    <connection from="N3_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_0_0" dir="r" state="w"/>
    <connection from="N3_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_1_0" dir="s" state="w"/>
    <connection from="N3_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_1_1" dir="s" state="w"/>
    <connection from="N3_J33" to="J33_E3" fromLane="1" toLane="0" via=":J33_3_0" dir="l" state="w"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_0_0" dir="r" state="m"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_1_0" dir="s" state="m"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_2_0" tl="J10" linkIndex="2" dir="r" state="o"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_3_0" tl="J10" linkIndex="3" dir="s" state="o"/>
    <connection from="S2_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_0_0" dir="r" state="w"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_1_0" dir="s" state="w"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_1_1" dir="s" state="w"/>
    <connection from="S3_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_3_0" dir="r" state="w"/>
    <connection from="S3_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_4_0" dir="s" state="w"/>
    <connection from="S3_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_4_1" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_2_0" dir="r" state="M"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_3_0" dir="s" state="M"/>
    <connection from="W0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_4_0" dir="l" state="M"/>
    <connection from="W1_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_6_0" dir="r" state="M"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_7_0" dir="s" state="M"/>
    <connection from="W1_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_8_0" dir="l" state="m"/>
    <connection from="W2_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_6_0" tl="J02" linkIndex="6" dir="r" state="O"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_7_0" tl="J02" linkIndex="7" dir="s" state="O"/>
    <connection from="W2_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_8_0" tl="J02" linkIndex="8" dir="l" state="o"/>
    <connection from="W3_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_9_0" dir="r" state="w"/>
    <connection from="W3_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_10_0" dir="s" state="w"/>
    <connection from="W3_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_11_0" dir="l" state="w"/>

    <connection from=":J00_0" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_2" to="J00_S0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_3" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_4" to="J00_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J00_5" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_6" to="J00_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_2" to="J01_J00" fromLane="0" toLane="0" via=":J01_12_0" dir="l" state="m"/>
    <connection from=":J01_12" to="J01_J00" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_6" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_7" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_8" to="J01_J02" fromLane="0" toLane="0" via=":J01_13_0" dir="l" state="m"/>
    <connection from=":J01_13" to="J01_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J01_9" to="J01_W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_10" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_J11" fromLane="0" toLane="0" dir="l" state="M"/>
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
    <connection from=":J03_2" to="J03_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_3" to="J03_N0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_4" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_6" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_7" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_8" to="J03_W3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J03_9" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_10" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_N0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_1" to="J10_J20" fromLane="0" toLane="0" via=":J10_7_0" dir="l" state="m"/>
    <connection from=":J10_7" to="J10_J20" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_2" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_3" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_4" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_5" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_6" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_2" to="J11_J10" fromLane="0" toLane="0" via=":J11_12_0" dir="l" state="m"/>
    <connection from=":J11_12" to="J11_J10" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_4" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J01" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_6" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_8" to="J11_J12" fromLane="0" toLane="0" via=":J11_13_0" dir="l" state="m"/>
    <connection from=":J11_13" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_9" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_10" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_2" to="J12_J11" fromLane="0" toLane="0" via=":J12_12_0" dir="l" state="m"/>
    <connection from=":J12_12" to="J12_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_4" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J02" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_6" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_8" to="J12_J13" fromLane="0" toLane="0" via=":J12_13_0" dir="l" state="m"/>
    <connection from=":J12_13" to="J12_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_9" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_10" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_2" to="J13_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_3" to="J13_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_4" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_5" to="J13_J12" fromLane="0" toLane="0" via=":J13_12_0" dir="l" state="m"/>
    <connection from=":J13_12" to="J13_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_6" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_7" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_8" to="J13_J03" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J13_9" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_10" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_N1" fromLane="0" toLane="0" via=":J13_13_0" dir="l" state="m"/>
    <connection from=":J13_13" to="J13_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_1" to="J20_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_2" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_3" to="J21_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_6" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_7" to="J21_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_1" to="J22_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_3" to="J22_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_3" to="J22_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J22_5" to="J22_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_6" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_7" to="J22_J23" fromLane="0" toLane="1" via=":J22_8_0" dir="l" state="m"/>
    <connection from=":J22_8" to="J22_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_0" to="J23_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_1" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_2" to="J23_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_3" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_3" to="J23_N2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J13" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J23_6" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_7" to="J23_N2" fromLane="0" toLane="1" via=":J23_8_0" dir="l" state="m"/>
    <connection from=":J23_8" to="J23_N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_0" to="J30_S3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_2" to="J30_E0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_3" to="J30_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_4" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_4" to="J30_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_6" to="J30_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_7" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_8" to="J30_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_0" to="J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_1" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_J30" fromLane="0" toLane="1" via=":J31_14_0" dir="l" state="m"/>
    <connection from=":J31_14" to="J31_J30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_3" to="J31_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_4" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_4" to="J31_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_6" to="J31_J21" fromLane="0" toLane="0" via=":J31_15_0" dir="l" state="m"/>
    <connection from=":J31_15" to="J31_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_7" to="J31_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_8" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_9" to="J31_J32" fromLane="0" toLane="1" via=":J31_16_0" dir="l" state="m"/>
    <connection from=":J31_16" to="J31_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_10" to="J31_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_11" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_13" to="J31_E1" fromLane="0" toLane="0" via=":J31_17_0" dir="l" state="m"/>
    <connection from=":J31_17" to="J31_E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_1" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_1" to="J32_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_3" to="J32_E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_4" to="J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_5" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_6" to="J32_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_7" to="J32_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_8" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_8" to="J32_J33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_10" to="J32_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_11" to="J32_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_12" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_J33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_0" to="J33_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_3" to="J33_E3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_4" to="J33_N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_5" to="J33_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_6" to="J33_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_7" to="J33_E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_8" to="J33_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_8" to="J33_N3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_10" to="J33_J23" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J33_11" to="J33_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_12" to="J33_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_13" to="J33_N3" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
