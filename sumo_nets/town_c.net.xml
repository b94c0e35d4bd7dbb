<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=9e0b7545002dc92efda8601edd935097fbf14a22d32becbb52d405380fcbdf1e netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="111.51,112.36,873.02,883.51" origBoundary="111.51,112.36,873.02,883.51" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.08" length="9.07" shape="243.98,235.71 241.42,235.50 239.59,236.20 238.49,237.83 238.12,240.37"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="11.11" length="14.79" shape="243.98,235.71 240.34,234.96 236.70,234.42 233.04,234.08 229.32,233.96"/>
    </edge>
    <edge id=":J00_2" function="internal">
        <lane id=":J00_2_0" index="0" speed="9.02" length="4.21" shape="243.98,235.71 240.02,234.27"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" speed="9.02" length="10.96" shape="240.02,234.27 237.19,232.03 235.50,229.00 234.93,225.16"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="7.70" length="10.82" shape="238.13,225.16 238.54,227.85 239.77,229.98 241.82,231.56 244.69,232.59"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="13.89" length="15.21" shape="238.13,225.16 238.12,240.37"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="8.00" length="14.20" shape="238.13,225.16 237.58,229.01 235.93,231.76 233.18,233.41 229.32,233.96"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="6.51" length="9.04" shape="229.32,230.76 231.78,230.41 233.53,229.36 234.58,227.61 234.93,225.16"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="11.11" length="15.51" shape="229.32,230.76 233.15,230.89 237.06,231.26 240.94,231.83 244.69,232.59"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="8.17" length="4.20" shape="229.32,230.76 233.18,231.36 233.43,231.52"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="8.17" length="10.66" shape="233.43,231.52 235.93,233.16 237.57,236.17 238.12,240.37"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="6.71" length="9.69" shape="234.92,240.37 234.57,237.56 233.52,235.56 231.78,234.36 229.32,233.96"/>
    </edge>
    <edge id=":J00_10" function="internal">
        <lane id=":J00_10_0" index="0" speed="13.89" length="15.21" shape="234.92,240.37 234.93,225.16"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="7.66" length="15.12" shape="234.92,240.37 235.53,236.13 237.37,233.41 240.42,232.24 244.69,232.59"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="7.84" length="11.00" shape="244.42,396.36 241.53,397.39 239.44,398.99 238.15,401.15 237.66,403.89"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="15.58" shape="244.42,396.36 240.65,397.11 236.74,397.67 232.81,398.03 228.97,398.16"/>
    </edge>
    <edge id=":J01_2" function="internal">
        <lane id=":J01_2_0" index="0" speed="7.66" length="15.12" shape="244.42,396.36 240.15,396.70 237.10,395.51 235.28,392.79 234.67,388.55"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="6.08" length="9.07" shape="237.87,388.56 238.23,391.10 239.33,392.73 241.16,393.44 243.72,393.24"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="13.89" length="15.33" shape="237.87,388.56 237.66,403.89"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="8.20" length="14.92" shape="237.87,388.56 237.31,392.76 235.64,395.76 232.86,397.56 228.97,398.16"/>
    </edge>
    <edge id=":J01_6" function="internal">
        <lane id=":J01_6_0" index="0" speed="6.74" length="9.77" shape="228.97,394.96 231.46,394.56 233.24,393.36 234.31,391.35 234.67,388.55"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="11.11" length="14.88" shape="228.97,394.96 232.70,394.85 236.39,394.51 240.06,393.97 243.72,393.24"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="7.95" length="14.30" shape="228.97,394.96 232.87,395.52 235.61,397.19 237.21,399.98 237.66,403.89"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="6.45" length="9.03" shape="234.47,403.80 234.18,401.33 233.17,399.57 231.43,398.51 228.97,398.16"/>
    </edge>
    <edge id=":J01_10" function="internal">
        <lane id=":J01_10_0" index="0" speed="13.89" length="15.25" shape="234.47,403.80 234.67,388.55"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="9.14" length="15.28" shape="234.47,403.80 235.13,399.94 236.89,396.90 239.76,394.66 243.72,393.24"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.56" length="9.03" shape="230.18,584.73 229.77,582.30 228.68,580.56 226.91,579.52 224.47,579.17"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="13.89" length="21.38" shape="230.18,584.73 230.20,563.35"/>
    </edge>
    <edge id=":J02_2" function="internal">
        <lane id=":J02_2_0" index="0" speed="9.25" length="17.81" shape="230.18,584.73 230.64,579.51 232.35,575.60 235.30,573.00 239.48,571.72"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="7.27" length="10.63" shape="240.31,578.07 237.22,578.82 235.03,580.17 233.75,582.11 233.37,584.65"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="11.11" length="15.68" shape="240.31,578.07 235.63,578.67 232.41,579.00 229.19,579.14 224.47,579.17"/>
        <lane id=":J02_4_1" index="1" speed="11.11" length="15.68" shape="239.89,574.89 235.34,575.48 232.21,575.81 229.07,575.94 224.47,575.97"/>
    </edge>
    <edge id=":J02_6" function="internal">
        <lane id=":J02_6_0" index="0" speed="8.43" length="3.96" shape="239.89,574.89 235.94,574.68"/>
    </edge>
    <edge id=":J02_14" function="internal">
        <lane id=":J02_14_0" index="0" speed="8.43" length="13.81" shape="235.94,574.68 235.53,574.66 232.45,572.66 230.68,568.89 230.20,563.35"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="6.20" length="9.05" shape="233.40,563.44 233.70,565.96 234.74,567.65 236.53,568.51 239.07,568.55"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="13.89" length="21.21" shape="233.40,563.44 233.37,584.65"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="8.86" length="17.28" shape="233.40,563.44 232.72,568.92 231.00,572.84 228.25,575.19 224.47,575.97"/>
    </edge>
    <edge id=":J02_10" function="internal">
        <lane id=":J02_10_0" index="0" speed="6.74" length="9.58" shape="224.47,569.57 226.92,569.18 228.69,568.01 229.78,566.07 230.20,563.35"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="11.11" length="14.86" shape="224.47,569.57 228.82,569.54 231.79,569.41 234.76,569.10 239.07,568.55"/>
        <lane id=":J02_11_1" index="1" speed="11.11" length="14.86" shape="224.47,572.77 228.94,572.74 232.00,572.61 235.05,572.29 239.48,571.72"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="8.72" length="3.61" shape="224.47,572.77 228.02,573.47"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="8.72" length="13.10" shape="228.02,573.47 228.25,573.51 231.00,575.74 232.70,579.45 233.37,584.65"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.66" length="9.51" shape="234.10,744.97 233.74,742.30 232.68,740.39 230.90,739.24 228.42,738.86"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="13.89" length="14.95" shape="234.10,744.97 233.91,730.02"/>
    </edge>
    <edge id=":J03_2" function="internal">
        <lane id=":J03_2_0" index="0" speed="7.76" length="4.14" shape="234.10,744.97 234.69,740.87"/>
    </edge>
    <edge id=":J03_12" function="internal">
        <lane id=":J03_12_0" index="0" speed="7.76" length="10.64" shape="234.69,740.87 236.47,738.15 239.42,736.79 243.56,736.81"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="6.21" length="9.05" shape="243.09,739.97 240.56,739.96 238.75,740.79 237.66,742.46 237.30,744.97"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="13.89" length="14.73" shape="243.09,739.97 239.42,739.49 235.77,739.14 232.12,738.93 228.42,738.86"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" speed="8.75" length="14.92" shape="243.09,739.97 239.16,738.85 236.32,736.82 234.57,733.88 233.91,730.02"/>
    </edge>
    <edge id=":J03_6" function="internal">
        <lane id=":J03_6_0" index="0" speed="7.39" length="10.38" shape="237.11,729.94 237.57,732.59 238.80,734.62 240.80,736.03 243.56,736.81"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="13.89" length="15.03" shape="237.11,729.94 237.30,744.97"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="7.96" length="4.19" shape="237.11,729.94 236.65,733.84 236.53,734.06"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" speed="7.96" length="10.10" shape="236.53,734.06 235.05,736.63 232.31,738.30 228.42,738.86"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="6.45" length="9.03" shape="228.42,735.66 230.88,735.31 232.61,734.25 233.62,732.49 233.91,730.02"/>
    </edge>
    <edge id=":J03_10" function="internal">
        <lane id=":J03_10_0" index="0" speed="13.89" length="15.20" shape="228.42,735.66 232.20,735.74 236.01,735.96 239.81,736.32 243.56,736.81"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="8.13" length="14.67" shape="228.42,735.66 232.30,736.24 235.08,737.99 236.74,740.90 237.30,744.97"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="8.27" length="11.53" shape="386.41,274.50 385.73,271.64 384.29,269.38 382.09,267.72 379.13,266.65"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="8.33" length="15.66" shape="386.41,274.50 386.10,270.66 385.88,266.69 385.75,262.72 385.70,258.86"/>
    </edge>
    <edge id=":J10_2" function="internal">
        <lane id=":J10_2_0" index="0" speed="7.85" length="4.26" shape="386.41,274.50 386.61,270.47 386.71,270.28"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" speed="7.85" length="10.30" shape="386.71,270.28 388.07,267.58 390.80,265.85 394.80,265.26"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="6.32" length="9.04" shape="394.81,268.46 392.33,268.82 390.63,269.90 389.72,271.70 389.60,274.20"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="11.11" length="15.81" shape="394.81,268.46 390.94,268.34 386.92,267.98 382.93,267.41 379.13,266.65"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="8.23" length="4.36" shape="394.81,268.46 390.82,267.87 390.54,267.69"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="8.23" length="10.73" shape="390.54,267.69 387.98,266.07 386.27,263.07 385.70,258.86"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="6.78" length="9.92" shape="388.90,258.86 389.27,261.67 390.38,263.67 392.22,264.87 394.80,265.26"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="8.33" length="15.36" shape="388.90,258.86 388.94,262.67 389.07,266.54 389.29,270.41 389.60,274.20"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="7.66" length="4.29" shape="388.90,258.86 388.29,263.11"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="7.66" length="10.84" shape="388.29,263.11 386.46,265.82 383.40,267.00 379.13,266.65"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="6.07" length="9.07" shape="379.84,263.53 382.41,263.74 384.24,263.04 385.33,261.41 385.70,258.86"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="11.11" length="15.09" shape="379.84,263.53 383.53,264.27 387.28,264.82 391.04,265.15 394.80,265.26"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="9.53" length="4.21" shape="379.84,263.53 383.81,264.97"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="9.53" length="11.35" shape="383.81,264.97 386.75,267.22 388.68,270.30 389.60,274.20"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.31" length="9.51" shape="403.28,364.07 400.75,363.83 398.86,364.58 397.62,366.32 397.02,369.06"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="11.11" length="15.08" shape="403.28,364.07 399.59,363.37 395.82,363.14 392.04,363.35 388.33,363.98"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="9.43" length="14.79" shape="403.28,364.07 399.46,362.60 396.62,360.43 394.77,357.54 393.91,353.94"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="8.15" length="10.85" shape="397.09,353.64 397.73,356.23 399.11,358.31 401.22,359.89 404.08,360.97"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="8.33" length="15.43" shape="397.09,353.64 397.34,357.45 397.39,361.35 397.28,365.25 397.02,369.06"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="8.62" length="15.03" shape="397.09,353.64 396.83,357.36 395.29,360.32 392.45,362.53 388.33,363.98"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="7.25" length="10.34" shape="387.62,360.86 390.56,359.85 392.59,358.36 393.70,356.40 393.91,353.94"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="11.11" length="16.57" shape="387.62,360.86 391.57,360.24 395.86,360.03 400.15,360.27 404.08,360.97"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="7.56" length="15.52" shape="387.62,360.86 392.07,360.50 395.12,361.75 396.77,364.60 397.02,369.06"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="5.95" length="9.09" shape="393.83,368.78 393.69,366.17 392.72,364.50 390.93,363.77 388.33,363.98"/>
    </edge>
    <edge id=":J11_10" function="internal">
        <lane id=":J11_10_0" index="0" speed="8.33" length="14.86" shape="393.83,368.78 394.09,365.06 394.21,361.36 394.15,357.66 393.91,353.94"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="7.84" length="15.32" shape="393.83,368.78 394.80,364.46 396.83,361.72 399.92,360.55 404.08,360.97"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="6.72" length="9.59" shape="379.49,566.30 378.76,563.63 377.44,561.83 375.55,560.89 373.07,560.82"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="8.33" length="21.88" shape="379.49,566.30 379.03,561.49 378.73,555.38 378.64,549.27 378.82,544.45"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="8.41" length="17.85" shape="379.49,566.30 379.33,560.71 380.67,556.76 383.53,554.45 387.89,553.77"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="6.17" length="9.05" shape="387.72,560.17 385.19,560.46 383.51,561.51 382.66,563.30 382.66,565.84"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="11.11" length="14.94" shape="387.72,560.17 383.36,560.05 380.37,560.06 377.40,560.29 373.07,560.82"/>
        <lane id=":J12_4_1" index="1" speed="11.11" length="14.94" shape="387.81,556.97 383.30,556.85 380.21,556.86 377.13,557.10 372.66,557.64"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="8.71" length="17.75" shape="387.81,556.97 383.48,556.08 380.54,553.70 378.99,549.82 378.82,544.45"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="6.58" length="9.65" shape="382.01,544.72 382.20,547.21 383.26,549.02 385.19,550.14 387.98,550.57"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="8.33" length="21.16" shape="382.01,544.72 381.83,549.42 381.91,555.29 382.20,561.15 382.66,565.84"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="9.57" length="17.36" shape="382.01,544.72 381.04,549.97 379.16,553.87 376.37,556.43 372.66,557.64"/>
    </edge>
    <edge id=":J12_10" function="internal">
        <lane id=":J12_10_0" index="0" speed="7.63" length="10.70" shape="371.83,551.30 374.70,550.55 376.82,549.16 378.19,547.13 378.82,544.45"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="11.11" length="15.94" shape="371.83,551.30 376.60,550.71 379.88,550.46 383.18,550.44 387.98,550.57"/>
        <lane id=":J12_11_1" index="1" speed="11.11" length="15.94" shape="372.25,554.47 376.87,553.90 380.05,553.66 383.24,553.65 387.89,553.77"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="8.84" length="17.36" shape="372.25,554.47 376.13,554.76 379.16,556.75 381.34,560.45 382.66,565.84"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="7.34" length="10.46" shape="407.68,769.94 407.25,767.45 405.97,765.53 403.83,764.18 400.84,763.39"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="8.33" length="14.96" shape="407.68,769.94 407.60,766.20 407.37,762.47 407.00,758.75 406.52,755.04"/>
    </edge>
    <edge id=":J13_2" function="internal">
        <lane id=":J13_2_0" index="0" speed="8.22" length="3.75" shape="407.68,769.94 408.21,766.22"/>
    </edge>
    <edge id=":J13_12" function="internal">
        <lane id=":J13_12_0" index="0" speed="8.22" length="10.20" shape="408.21,766.22 409.80,763.46 412.44,761.64 416.15,760.77"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="6.76" length="9.13" shape="416.44,763.96 414.01,764.53 412.27,765.71 411.23,767.52 410.88,769.94"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="13.89" length="15.64" shape="416.44,763.96 412.60,764.17 408.63,764.12 404.67,763.85 400.84,763.39"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" speed="8.37" length="15.04" shape="416.44,763.96 412.62,763.70 409.70,762.13 407.66,759.24 406.52,755.04"/>
    </edge>
    <edge id=":J13_6" function="internal">
        <lane id=":J13_6_0" index="0" speed="6.95" length="10.07" shape="409.69,754.58 410.45,757.48 411.78,759.48 413.68,760.58 416.15,760.77"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="8.33" length="15.41" shape="409.69,754.58 410.17,758.37 410.55,762.24 410.79,766.12 410.88,769.94"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="7.58" length="4.54" shape="409.69,754.58 409.69,759.01 409.64,759.11"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="7.58" length="10.89" shape="409.64,759.11 408.22,761.95 405.27,763.41 400.84,763.39"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="5.97" length="9.09" shape="401.31,760.22 403.92,760.23 405.65,759.38 406.52,757.64 406.52,755.04"/>
    </edge>
    <edge id=":J13_10" function="internal">
        <lane id=":J13_10_0" index="0" speed="13.89" length="14.88" shape="401.31,760.22 405.02,760.68 408.72,760.95 412.42,760.99 416.15,760.77"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="8.71" length="15.08" shape="401.31,760.22 405.50,761.36 408.49,763.36 410.28,766.22 410.88,769.94"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="7.09" length="10.11" shape="591.59,267.11 588.97,267.69 587.08,269.00 585.91,271.03 585.48,273.78"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="11.11" length="21.25" shape="591.59,267.11 570.36,267.95"/>
    </edge>
    <edge id=":J20_2" function="internal">
        <lane id=":J20_2_0" index="0" speed="8.55" length="6.07" shape="591.59,267.11 586.19,266.93 585.57,266.69"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.55" length="11.22" shape="585.57,266.69 582.33,265.46 580.01,262.69 579.24,258.62"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="6.35" length="9.04" shape="585.64,258.62 586.00,261.10 587.07,262.81 588.85,263.75 591.35,263.92"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="13.89" length="15.12" shape="585.64,258.62 585.48,273.78"/>
        <lane id=":J20_4_1" index="1" speed="13.89" length="15.12" shape="582.44,258.62 582.28,273.71"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.79" length="3.98" shape="582.44,258.62 581.71,262.54"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.79" length="13.32" shape="581.71,262.54 581.69,262.69 579.42,265.60 575.65,267.35 570.36,267.95"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.67" length="9.52" shape="570.35,264.75 572.84,264.36 574.62,263.21 575.68,261.30 576.04,258.62"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="11.11" length="21.01" shape="570.35,264.75 591.35,263.92"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" speed="8.63" length="4.97" shape="570.35,264.75 575.30,265.26"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="8.63" length="12.02" shape="575.30,265.26 575.65,265.30 579.40,266.97 581.61,269.78 582.28,273.71"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="6.45" length="9.03" shape="575.88,273.57 575.58,271.11 574.56,269.35 572.82,268.30 570.36,267.95"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="13.89" length="14.98" shape="575.88,273.57 576.04,258.62"/>
        <lane id=":J20_11_1" index="1" speed="13.89" length="14.98" shape="579.08,273.64 579.24,258.62"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="9.13" length="3.60" shape="579.08,273.64 579.84,270.12"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="9.13" length="13.79" shape="579.84,270.12 579.92,269.73 582.24,266.81 586.05,264.87 591.35,263.92"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="7.87" length="10.89" shape="573.08,413.57 572.63,410.91 571.37,408.77 569.30,407.15 566.42,406.05"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="15.08" shape="573.08,413.57 573.17,398.43"/>
        <lane id=":J21_1_1" index="1" speed="13.89" length="15.08" shape="576.28,413.52 576.37,398.50"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="9.30" length="3.39" shape="576.28,413.52 576.97,410.20"/>
    </edge>
    <edge id=":J21_14" function="internal">
        <lane id=":J21_14_0" index="0" speed="9.30" length="13.68" shape="576.97,410.20 577.00,410.08 579.27,407.31 583.11,405.18 588.50,403.72"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="7.27" length="10.08" shape="589.08,406.87 586.25,407.72 584.24,409.10 583.05,411.00 582.68,413.41"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="11.11" length="22.76" shape="589.08,406.87 584.15,407.30 577.72,407.26 571.31,406.83 566.42,406.05"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="8.40" length="18.21" shape="589.08,406.87 583.43,407.24 579.43,405.97 577.08,403.05 576.37,398.50"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="6.16" length="9.21" shape="582.77,398.64 583.08,401.27 584.14,402.99 585.94,403.81 588.50,403.72"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="13.89" length="14.84" shape="582.77,398.64 582.68,413.41"/>
        <lane id=":J21_8_1" index="1" speed="13.89" length="14.84" shape="579.57,398.57 579.48,413.47"/>
    </edge>
    <edge id=":J21_10" function="internal">
        <lane id=":J21_10_0" index="0" speed="8.34" length="3.74" shape="579.57,398.57 578.83,402.24"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" speed="8.34" length="14.50" shape="578.83,402.24 578.66,403.09 576.16,405.84 572.08,406.83 566.42,406.05"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="6.07" length="9.07" shape="567.21,402.95 569.77,403.23 571.62,402.57 572.75,400.97 573.17,398.43"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" speed="11.11" length="21.39" shape="567.21,402.95 571.89,403.72 577.83,404.14 583.78,404.16 588.50,403.72"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="9.80" length="17.35" shape="567.21,402.95 572.53,404.78 576.35,407.14 578.67,410.04 579.48,413.47"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.87" length="9.87" shape="575.59,571.33 575.17,568.69 574.00,566.77 572.08,565.59 569.42,565.15"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="13.89" length="21.30" shape="575.59,571.33 575.26,550.03"/>
        <lane id=":J22_1_1" index="1" speed="13.89" length="21.30" shape="578.79,571.28 578.46,549.98"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="9.21" length="4.98" shape="578.79,571.28 579.42,566.34"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" speed="9.21" length="14.63" shape="579.42,566.34 579.48,565.93 581.72,562.13 585.52,559.90 590.87,559.23"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="6.44" length="9.03" shape="590.76,565.63 588.29,565.94 586.54,566.97 585.51,568.72 585.19,571.18"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="11.11" length="21.33" shape="590.76,565.63 569.42,565.15"/>
        <lane id=":J22_5_1" index="1" speed="11.11" length="21.33" shape="590.82,562.43 569.51,561.95"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="9.49" length="5.18" shape="590.82,562.43 585.71,561.61"/>
    </edge>
    <edge id=":J22_17" function="internal">
        <lane id=":J22_17_0" index="0" speed="9.49" length="14.68" shape="585.71,561.61 585.48,561.57 581.65,559.21 579.31,555.35 578.46,549.98"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="6.83" length="9.79" shape="584.86,549.88 585.27,552.53 586.43,554.44 588.31,555.61 590.93,556.03"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" speed="13.89" length="21.30" shape="584.86,549.88 585.19,571.18"/>
        <lane id=":J22_9_1" index="1" speed="13.89" length="21.30" shape="581.66,549.93 581.99,571.23"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="9.19" length="5.00" shape="581.66,549.93 581.03,554.90"/>
    </edge>
    <edge id=":J22_18" function="internal">
        <lane id=":J22_18_0" index="0" speed="9.19" length="14.68" shape="581.03,554.90 580.97,555.32 578.72,559.11 574.90,561.32 569.51,561.95"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="6.41" length="9.04" shape="569.68,555.55 572.16,555.26 573.91,554.25 574.95,552.51 575.26,550.03"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="11.11" length="21.27" shape="569.68,555.55 590.93,556.03"/>
        <lane id=":J22_13_1" index="1" speed="11.11" length="21.27" shape="569.59,558.75 590.87,559.23"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" speed="9.52" length="4.92" shape="569.59,558.75 574.44,559.57"/>
    </edge>
    <edge id=":J22_19" function="internal">
        <lane id=":J22_19_0" index="0" speed="9.52" length="14.96" shape="574.44,559.57 574.95,559.65 578.80,562.04 581.15,565.90 581.99,571.23"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="6.36" length="9.19" shape="578.24,754.86 577.88,752.30 576.81,750.54 575.02,749.59 572.51,749.46"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="13.89" length="14.66" shape="578.24,754.86 578.14,740.23"/>
        <lane id=":J23_1_1" index="1" speed="13.89" length="14.66" shape="581.44,754.86 581.34,740.18"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="8.48" length="3.76" shape="581.44,754.86 582.13,751.17"/>
    </edge>
    <edge id=":J23_14" function="internal">
        <lane id=":J23_14_0" index="0" speed="8.48" length="13.79" shape="582.13,751.17 582.22,750.67 584.58,747.89 588.50,746.53 593.99,746.58"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="6.26" length="9.04" shape="593.60,749.75 591.08,749.81 589.28,750.68 588.20,752.37 587.84,754.86"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" speed="13.89" length="21.12" shape="593.60,749.75 588.91,749.39 583.06,749.21 577.21,749.22 572.51,749.46"/>
    </edge>
    <edge id=":J23_6" function="internal">
        <lane id=":J23_6_0" index="0" speed="9.20" length="5.09" shape="593.60,749.75 588.62,748.68"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" speed="9.20" length="12.01" shape="588.62,748.68 588.28,748.61 584.47,746.63 582.15,743.82 581.34,740.18"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="7.16" length="9.99" shape="587.74,740.09 588.16,742.65 589.34,744.58 591.28,745.89 593.99,746.58"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="13.89" length="14.75" shape="587.74,740.09 587.84,754.86"/>
        <lane id=":J23_8_1" index="1" speed="13.89" length="14.75" shape="584.54,740.13 584.64,754.86"/>
    </edge>
    <edge id=":J23_10" function="internal">
        <lane id=":J23_10_0" index="0" speed="8.94" length="3.55" shape="584.54,740.13 583.87,743.62"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" speed="8.94" length="13.36" shape="583.87,743.62 583.83,743.79 581.59,746.56 577.82,748.45 572.51,749.46"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" speed="6.84" length="9.49" shape="572.21,746.27 574.84,745.68 576.70,744.48 577.80,742.66 578.14,740.23"/>
    </edge>
    <edge id=":J23_12" function="internal">
        <lane id=":J23_12_0" index="0" speed="13.89" length="21.79" shape="572.21,746.27 577.02,746.04 583.10,746.03 589.19,746.21 593.99,746.58"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" speed="8.55" length="6.27" shape="572.21,746.27 577.65,746.37 578.43,746.67"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" speed="8.55" length="11.25" shape="578.43,746.67 581.53,747.84 583.86,750.67 584.64,754.86"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="7.24" length="10.29" shape="760.22,254.81 757.63,255.21 755.66,256.43 754.31,258.45 753.58,261.29"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" speed="11.11" length="15.00" shape="760.22,254.81 745.23,255.41"/>
    </edge>
    <edge id=":J30_2" function="internal">
        <lane id=":J30_2_0" index="0" speed="8.00" length="3.78" shape="760.22,254.81 756.47,254.27"/>
    </edge>
    <edge id=":J30_12" function="internal">
        <lane id=":J30_12_0" index="0" speed="8.00" length="10.41" shape="756.47,254.27 756.37,254.26 753.62,252.61 751.97,249.86 751.42,246.01"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="6.51" length="9.03" shape="754.62,246.01 754.97,248.46 756.02,250.21 757.77,251.26 760.22,251.61"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="8.33" length="15.32" shape="754.62,246.01 754.55,249.81 754.34,253.66 754.02,257.51 753.58,261.29"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" speed="8.42" length="14.90" shape="754.62,246.01 754.03,249.85 752.27,252.70 749.34,254.55 745.23,255.41"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" speed="7.01" length="10.02" shape="744.99,252.22 747.80,251.65 749.81,250.42 751.02,248.54 751.42,246.01"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="11.11" length="15.25" shape="744.99,252.22 760.22,251.61"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="7.68" length="4.56" shape="744.99,252.22 749.23,252.50 749.50,252.66"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" speed="7.68" length="10.48" shape="749.50,252.66 752.07,254.11 753.52,257.04 753.58,261.29"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" speed="6.11" length="9.06" shape="750.41,260.87 750.37,258.31 749.50,256.55 747.78,255.58 745.23,255.41"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" speed="8.33" length="14.91" shape="750.41,260.87 750.84,257.16 751.16,253.46 751.35,249.74 751.42,246.01"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" speed="8.62" length="14.98" shape="750.41,260.87 751.47,256.82 753.46,253.93 756.38,252.19 760.22,251.61"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="6.15" length="9.06" shape="735.15,385.91 734.79,383.39 733.69,381.74 731.87,380.96 729.33,381.06"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="8.33" length="15.67" shape="735.15,385.91 735.22,382.06 735.41,378.08 735.72,374.11 736.15,370.28"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" speed="8.23" length="4.46" shape="735.15,385.91 735.73,381.78 735.87,381.53"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" speed="8.23" length="10.61" shape="735.87,381.53 737.46,378.83 740.35,377.06 744.39,376.47"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="6.78" length="9.91" shape="744.39,379.67 741.75,380.06 739.86,381.23 738.73,383.18 738.35,385.91"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="11.11" length="15.15" shape="744.39,379.67 740.62,379.76 736.83,380.03 733.05,380.46 729.33,381.06"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" speed="7.79" length="14.71" shape="744.39,379.67 740.33,379.08 737.60,377.32 736.21,374.39 736.15,370.28"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" speed="6.24" length="9.05" shape="739.32,370.70 739.36,373.22 740.22,375.03 741.89,376.11 744.39,376.47"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="8.33" length="15.26" shape="739.32,370.70 738.90,374.46 738.59,378.29 738.41,382.12 738.35,385.91"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" speed="9.49" length="4.17" shape="739.32,370.70 738.27,374.62 738.21,374.71"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" speed="9.49" length="11.35" shape="738.21,374.71 736.26,377.66 733.27,379.80 729.33,381.06"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" speed="8.22" length="11.46" shape="728.75,377.92 731.67,376.99 733.88,375.40 735.37,373.17 736.15,370.28"/>
    </edge>
    <edge id=":J31_10" function="internal">
        <lane id=":J31_10_0" index="0" speed="11.11" length="15.73" shape="728.75,377.92 732.56,377.31 736.54,376.85 740.53,376.57 744.39,376.47"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" speed="7.71" length="14.93" shape="728.75,377.92 732.95,377.75 735.95,379.03 737.75,381.75 738.35,385.91"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="6.94" length="9.79" shape="743.96,568.29 741.32,568.66 739.37,569.76 738.10,571.61 737.53,574.19"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="11.11" length="14.85" shape="743.96,568.29 729.09,568.15"/>
        <lane id=":J32_1_1" index="1" speed="11.11" length="14.85" shape="743.96,565.09 729.14,564.95"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="8.68" length="3.76" shape="743.96,565.09 740.27,564.37"/>
    </edge>
    <edge id=":J32_14" function="internal">
        <lane id=":J32_14_0" index="0" speed="8.68" length="13.14" shape="740.27,564.37 740.11,564.34 737.36,562.08 735.71,558.31 735.16,553.03"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="6.52" length="9.08" shape="738.36,553.03 738.71,555.51 739.76,557.28 741.51,558.34 743.96,558.69"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="8.33" length="21.17" shape="738.36,553.03 737.53,574.19"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" speed="8.69" length="17.16" shape="738.36,553.03 737.78,558.31 736.06,562.06 733.18,564.27 729.14,564.95"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" speed="6.54" length="9.25" shape="729.26,558.55 731.84,558.25 733.68,557.23 734.79,555.49 735.16,553.03"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" speed="11.11" length="14.73" shape="729.26,558.55 743.96,558.69"/>
        <lane id=":J32_8_1" index="1" speed="11.11" length="14.73" shape="729.20,561.75 743.96,561.89"/>
    </edge>
    <edge id=":J32_10" function="internal">
        <lane id=":J32_10_0" index="0" speed="8.57" length="3.65" shape="729.20,561.75 732.78,562.50"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" speed="8.57" length="13.54" shape="732.78,562.50 733.20,562.59 735.93,564.94 737.37,568.81 737.53,574.19"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" speed="6.38" length="9.04" shape="734.34,573.94 734.18,571.44 733.25,569.65 731.55,568.55 729.09,568.15"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" speed="8.33" length="20.92" shape="734.34,573.94 735.16,553.03"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" speed="9.01" length="17.18" shape="734.34,573.94 735.29,568.67 737.21,564.90 740.10,562.64 743.96,561.89"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" speed="7.03" length="9.74" shape="719.54,770.71 719.17,768.14 718.07,766.20 716.23,764.89 713.66,764.22"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" speed="8.33" length="14.77" shape="719.54,770.71 720.13,755.95"/>
    </edge>
    <edge id=":J33_2" function="internal">
        <lane id=":J33_2_0" index="0" speed="8.06" length="4.33" shape="719.54,770.71 720.11,766.86 720.34,766.48"/>
    </edge>
    <edge id=":J33_12" function="internal">
        <lane id=":J33_12_0" index="0" speed="8.06" length="10.07" shape="720.34,766.48 721.80,764.11 724.64,762.46 728.60,761.91"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" speed="6.58" length="9.24" shape="728.60,765.11 726.04,765.46 724.20,766.51 723.11,768.26 722.74,770.71"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" speed="13.89" length="14.97" shape="728.60,765.11 724.85,765.06 721.12,764.89 717.39,764.61 713.66,764.22"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" speed="7.87" length="14.50" shape="728.60,765.11 724.62,764.54 721.89,762.82 720.39,759.96 720.13,755.95"/>
    </edge>
    <edge id=":J33_6" function="internal">
        <lane id=":J33_6_0" index="0" speed="6.34" length="9.04" shape="723.32,756.20 723.48,758.70 724.41,760.48 726.12,761.55 728.60,761.91"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" speed="8.33" length="14.52" shape="723.32,756.20 722.74,770.71"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" speed="7.95" length="3.88" shape="723.32,756.20 722.47,759.99"/>
    </edge>
    <edge id=":J33_13" function="internal">
        <lane id=":J33_13_0" index="0" speed="7.95" length="10.57" shape="722.47,759.99 722.45,760.11 720.55,762.75 717.62,764.12 713.66,764.22"/>
    </edge>
    <edge id=":J33_9" function="internal">
        <lane id=":J33_9_0" index="0" speed="6.45" length="9.13" shape="714.05,761.04 716.54,760.98 718.38,760.11 719.58,758.43 720.13,755.95"/>
    </edge>
    <edge id=":J33_10" function="internal">
        <lane id=":J33_10_0" index="0" speed="13.89" length="14.59" shape="714.05,761.04 717.71,761.43 721.31,761.70 724.91,761.86 728.60,761.91"/>
    </edge>
    <edge id=":J33_11" function="internal">
        <lane id=":J33_11_0" index="0" speed="8.44" length="14.46" shape="714.05,761.04 717.85,762.04 720.57,763.98 722.20,766.87 722.74,770.71"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="3">
        <lane id="E0_J30_0" index="0" speed="11.11" length="112.80" shape="873.02,254.81 760.22,254.81"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="1">
        <lane id="E1_J31_0" index="0" speed="11.11" length="112.36" shape="856.75,379.67 744.39,379.67"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="3">
        <lane id="E2_J32_0" index="0" speed="11.11" length="112.80" shape="856.76,568.29 743.96,568.29"/>
        <lane id="E2_J32_1" index="1" speed="11.11" length="112.80" shape="856.76,565.09 743.96,565.09"/>
    </edge>
    <edge id="E3_J33" from="E3" to="J33" priority="1">
        <lane id="E3_J33_0" index="0" speed="13.89" length="112.54" shape="841.14,765.11 728.60,765.11"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="2">
        <lane id="J00_J01_0" index="0" speed="13.89" length="148.18" shape="238.12,240.37 237.87,388.56"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="3">
        <lane id="J00_J10_0" index="0" speed="11.11" length="138.65" shape="244.69,232.59 379.84,263.53"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="2">
        <lane id="J00_S0_0" index="0" speed="13.89" length="112.80" shape="234.93,225.16 234.93,112.36"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="3">
        <lane id="J00_W0_0" index="0" speed="11.11" length="112.79" shape="229.32,233.96 116.53,233.96"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="2">
        <lane id="J01_J00_0" index="0" speed="13.89" length="148.18" shape="234.67,388.55 234.92,240.37"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="2">
        <lane id="J01_J02_0" index="0" speed="13.89" length="159.61" shape="237.66,403.89 233.40,563.44"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="1">
        <lane id="J01_J11_0" index="0" speed="11.11" length="147.50" shape="243.72,393.24 387.62,360.86"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="1">
        <lane id="J01_W1_0" index="0" speed="11.11" length="112.71" shape="228.97,398.16 116.26,398.16"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="2">
        <lane id="J02_J01_0" index="0" speed="13.89" length="159.61" shape="230.20,563.35 234.47,403.80"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="2">
        <lane id="J02_J03_0" index="0" speed="13.89" length="145.34" shape="233.37,584.65 237.11,729.94"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="3">
        <lane id="J02_J12_0" index="0" speed="11.11" length="133.88" shape="239.07,568.55 371.83,551.30"/>
        <lane id="J02_J12_1" index="1" speed="11.11" length="133.88" shape="239.48,571.72 372.25,554.47"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="3">
        <lane id="J02_W2_0" index="0" speed="11.11" length="112.96" shape="224.47,579.17 111.51,579.17"/>
        <lane id="J02_W2_1" index="1" speed="11.11" length="112.96" shape="224.47,575.97 111.51,575.97"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="2">
        <lane id="J03_J02_0" index="0" speed="13.89" length="145.34" shape="233.91,730.02 230.18,584.73"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="1">
        <lane id="J03_J13_0" index="0" speed="13.89" length="159.48" shape="243.56,736.81 401.31,760.22"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="2">
        <lane id="J03_N0_0" index="0" speed="13.89" length="112.29" shape="237.30,744.97 237.30,857.26"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="1">
        <lane id="J03_W3_0" index="0" speed="13.89" length="112.72" shape="228.42,738.86 115.70,738.86"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="3">
        <lane id="J10_J00_0" index="0" speed="11.11" length="138.65" shape="379.13,266.65 243.98,235.71"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2">
        <lane id="J10_J11_0" index="0" speed="8.33" length="79.79" shape="389.60,274.20 397.09,353.64"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="3">
        <lane id="J10_J20_0" index="0" speed="11.11" length="175.55" shape="394.80,265.26 570.35,264.75"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="2">
        <lane id="J10_S1_0" index="0" speed="8.33" length="111.98" shape="385.70,258.86 385.70,146.88"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="1">
        <lane id="J11_J01_0" index="0" speed="11.11" length="147.50" shape="388.33,363.98 244.42,396.36"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="2">
        <lane id="J11_J10_0" index="0" speed="8.33" length="79.79" shape="393.91,353.94 386.41,274.50"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2">
        <lane id="J11_J12_0" index="0" speed="8.33" length="176.30" shape="397.02,369.06 382.01,544.72"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="1">
        <lane id="J11_J21_0" index="0" speed="11.11" length="168.45" shape="404.08,360.97 567.21,402.95"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="3">
        <lane id="J12_J02_0" index="0" speed="11.11" length="133.88" shape="373.07,560.82 240.31,578.07"/>
        <lane id="J12_J02_1" index="1" speed="11.11" length="133.88" shape="372.66,557.64 239.89,574.89"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="2">
        <lane id="J12_J11_0" index="0" speed="8.33" length="176.30" shape="378.82,544.45 393.83,368.78"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="2">
        <lane id="J12_J13_0" index="0" speed="8.33" length="190.67" shape="382.66,565.84 409.69,754.58"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="3">
        <lane id="J12_J22_0" index="0" speed="11.11" length="181.77" shape="387.98,550.57 569.68,555.55"/>
        <lane id="J12_J22_1" index="1" speed="11.11" length="181.77" shape="387.89,553.77 569.59,558.75"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="1">
        <lane id="J13_J03_0" index="0" speed="13.89" length="159.48" shape="400.84,763.39 243.09,739.97"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="2">
        <lane id="J13_J12_0" index="0" speed="8.33" length="190.67" shape="406.52,755.04 379.49,566.30"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="1">
        <lane id="J13_J23_0" index="0" speed="13.89" length="156.74" shape="416.15,760.77 572.21,746.27"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="2">
        <lane id="J13_N1_0" index="0" speed="8.33" length="113.08" shape="410.88,769.94 410.88,883.02"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="3">
        <lane id="J20_J10_0" index="0" speed="11.11" length="175.55" shape="570.36,267.95 394.81,268.46"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="2">
        <lane id="J20_J21_0" index="0" speed="13.89" length="124.89" shape="585.48,273.78 582.77,398.64"/>
        <lane id="J20_J21_1" index="1" speed="13.89" length="124.89" shape="582.28,273.71 579.57,398.57"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="3">
        <lane id="J20_J30_0" index="0" speed="11.11" length="154.08" shape="591.35,263.92 744.99,252.22"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="2">
        <lane id="J20_S2_0" index="0" speed="13.89" length="112.30" shape="576.04,258.62 576.04,146.32"/>
        <lane id="J20_S2_1" index="1" speed="13.89" length="112.30" shape="579.24,258.62 579.24,146.32"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="1">
        <lane id="J21_J11_0" index="0" speed="11.11" length="168.45" shape="566.42,406.05 403.28,364.07"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="2">
        <lane id="J21_J20_0" index="0" speed="13.89" length="124.89" shape="573.17,398.43 575.88,273.57"/>
        <lane id="J21_J20_1" index="1" speed="13.89" length="124.89" shape="576.37,398.50 579.08,273.64"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="2">
        <lane id="J21_J22_0" index="0" speed="13.89" length="136.48" shape="582.68,413.41 584.86,549.88"/>
        <lane id="J21_J22_1" index="1" speed="13.89" length="136.48" shape="579.48,413.47 581.66,549.93"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="1">
        <lane id="J21_J31_0" index="0" speed="11.11" length="142.60" shape="588.50,403.72 728.75,377.92"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="3">
        <lane id="J22_J12_0" index="0" speed="11.11" length="181.77" shape="569.42,565.15 387.72,560.17"/>
        <lane id="J22_J12_1" index="1" speed="11.11" length="181.77" shape="569.51,561.95 387.81,556.97"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="2">
        <lane id="J22_J21_0" index="0" speed="13.89" length="136.48" shape="575.26,550.03 573.08,413.57"/>
        <lane id="J22_J21_1" index="1" speed="13.89" length="136.48" shape="578.46,549.98 576.28,413.52"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="2">
        <lane id="J22_J23_0" index="0" speed="13.89" length="168.92" shape="585.19,571.18 587.74,740.09"/>
        <lane id="J22_J23_1" index="1" speed="13.89" length="168.92" shape="581.99,571.23 584.54,740.13"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="3">
        <lane id="J22_J32_0" index="0" speed="11.11" length="138.35" shape="590.93,556.03 729.26,558.55"/>
        <lane id="J22_J32_1" index="1" speed="11.11" length="138.35" shape="590.87,559.23 729.20,561.75"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="1">
        <lane id="J23_J13_0" index="0" speed="13.89" length="156.74" shape="572.51,749.46 416.44,763.96"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="2">
        <lane id="J23_J22_0" index="0" speed="13.89" length="168.92" shape="578.14,740.23 575.59,571.33"/>
        <lane id="J23_J22_1" index="1" speed="13.89" length="168.92" shape="581.34,740.18 578.79,571.28"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="1">
        <lane id="J23_J33_0" index="0" speed="13.89" length="120.93" shape="593.99,746.58 714.05,761.04"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="2">
        <lane id="J23_N2_0" index="0" speed="13.89" length="112.01" shape="587.84,754.86 587.84,866.87"/>
        <lane id="J23_N2_1" index="1" speed="13.89" length="112.01" shape="584.64,754.86 584.64,866.87"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="3">
        <lane id="J30_E0_0" index="0" speed="11.11" length="112.80" shape="760.22,251.61 873.02,251.61"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="3">
        <lane id="J30_J20_0" index="0" speed="11.11" length="154.08" shape="745.23,255.41 591.59,267.11"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="3">
        <lane id="J30_J31_0" index="0" speed="8.33" length="110.34" shape="753.58,261.29 739.32,370.70"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="3">
        <lane id="J30_S3_0" index="0" speed="8.33" length="112.80" shape="751.42,246.01 751.42,133.21"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="1">
        <lane id="J31_E1_0" index="0" speed="11.11" length="112.36" shape="744.39,376.47 856.75,376.47"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="1">
        <lane id="J31_J21_0" index="0" speed="11.11" length="142.60" shape="729.33,381.06 589.08,406.87"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="3">
        <lane id="J31_J30_0" index="0" speed="8.33" length="110.34" shape="736.15,370.28 750.41,260.87"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="3">
        <lane id="J31_J32_0" index="0" speed="8.33" length="167.12" shape="738.35,385.91 738.36,553.03"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="3">
        <lane id="J32_E2_0" index="0" speed="11.11" length="112.80" shape="743.96,558.69 856.76,558.69"/>
        <lane id="J32_E2_1" index="1" speed="11.11" length="112.80" shape="743.96,561.89 856.76,561.89"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="3">
        <lane id="J32_J22_0" index="0" speed="11.11" length="138.35" shape="729.09,568.15 590.76,565.63"/>
        <lane id="J32_J22_1" index="1" speed="11.11" length="138.35" shape="729.14,564.95 590.82,562.43"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="3">
        <lane id="J32_J31_0" index="0" speed="8.33" length="167.12" shape="735.16,553.03 735.15,385.91"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="3">
        <lane id="J32_J33_0" index="0" speed="8.33" length="182.57" shape="737.53,574.19 723.32,756.20"/>
    </edge>
    <edge id="J33_E3" from="J33" to="E3" priority="1">
        <lane id="J33_E3_0" index="0" speed="13.89" length="112.54" shape="728.60,761.91 841.14,761.91"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="1">
        <lane id="J33_J23_0" index="0" speed="13.89" length="120.93" shape="713.66,764.22 593.60,749.75"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="3">
        <lane id="J33_J32_0" index="0" speed="8.33" length="182.57" shape="720.13,755.95 734.34,573.94"/>
    </edge>
    <edge id="J33_N3" from="J33" to="N3" priority="3">
        <lane id="J33_N3_0" index="0" speed="8.33" length="112.80" shape="722.74,770.71 722.74,883.51"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="2">
        <lane id="N0_J03_0" index="0" speed="13.89" length="112.29" shape="234.10,857.26 234.10,744.97"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="2">
        <lane id="N1_J13_0" index="0" speed="8.33" length="113.08" shape="407.68,883.02 407.68,769.94"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="2">
        <lane id="N2_J23_0" index="0" speed="13.89" length="112.01" shape="578.24,866.87 578.24,754.86"/>
        <lane id="N2_J23_1" index="1" speed="13.89" length="112.01" shape="581.44,866.87 581.44,754.86"/>
    </edge>
    <edge id="N3_J33" from="N3" to="J33" priority="3">
        <lane id="N3_J33_0" index="0" speed="8.33" length="112.80" shape="719.54,883.51 719.54,770.71"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="2">
        <lane id="S0_J00_0" index="0" speed="13.89" length="112.80" shape="238.13,112.36 238.13,225.16"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="2">
        <lane id="S1_J10_0" index="0" speed="8.33" length="111.98" shape="388.90,146.88 388.90,258.86"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="2">
        <lane id="S2_J20_0" index="0" speed="13.89" length="112.30" shape="585.64,146.32 585.64,258.62"/>
        <lane id="S2_J20_1" index="1" speed="13.89" length="112.30" shape="582.44,146.32 582.44,258.62"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="3">
        <lane id="S3_J30_0" index="0" speed="8.33" length="112.80" shape="754.62,133.21 754.62,246.01"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="3">
        <lane id="W0_J00_0" index="0" speed="11.11" length="112.79" shape="116.53,230.76 229.32,230.76"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="1">
        <lane id="W1_J01_0" index="0" speed="11.11" length="112.71" shape="116.26,394.96 228.97,394.96"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="3">
        <lane id="W2_J02_0" index="0" speed="11.11" length="112.96" shape="111.51,569.57 224.47,569.57"/>
        <lane id="W2_J02_1" index="1" speed="11.11" length="112.96" shape="111.51,572.77 224.47,572.77"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="1">
        <lane id="W3_J03_0" index="0" speed="13.89" length="112.72" shape="115.70,735.66 228.42,735.66"/>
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

    <junction id="E0" type="dead_end" x="873.02" y="253.21" incLanes="J30_E0_0" intLanes="" shape="873.02,253.21 873.02,250.01 873.02,253.21"/>
    <junction id="E1" type="dead_end" x="856.75" y="378.07" incLanes="J31_E1_0" intLanes="" shape="856.75,378.07 856.75,374.87 856.75,378.07"/>
    <junction id="E2" type="dead_end" x="856.76" y="563.49" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="856.76,563.49 856.76,557.09 856.76,563.49"/>
    <junction id="E3" type="dead_end" x="841.14" y="763.51" incLanes="J33_E3_0" intLanes="" shape="841.14,763.51 841.14,760.31 841.14,763.51"/>
    <junction id="J00" type="priority_stop" x="236.53" y="232.36" incLanes="J10_J00_0 S0_J00_0 W0_J00_0 J01_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_12_0 :J00_3_0 :J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_13_0 :J00_9_0 :J00_10_0 :J00_11_0" shape="243.62,237.27 245.05,231.03 242.09,229.83 241.06,228.95 240.32,227.88 239.88,226.61 239.73,225.16 233.33,225.16 232.88,227.38 232.33,228.16 231.55,228.72 230.55,229.05 229.32,229.16 229.32,235.56 231.55,236.09 232.32,236.76 232.88,237.69 233.21,238.90 233.32,240.36 239.72,240.37 240.15,238.25 240.70,237.60 241.46,237.22 242.43,237.11">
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
    <junction id="J01" type="allway_stop" x="236.26" y="396.56" incLanes="J11_J01_0 J00_J01_0 W1_J01_0 J02_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_2_0 :J01_3_0 :J01_4_0 :J01_5_0 :J01_6_0 :J01_7_0 :J01_8_0 :J01_9_0 :J01_10_0 :J01_11_0" shape="244.77,397.92 243.37,391.68 241.20,391.72 240.44,391.34 239.90,390.68 239.58,389.76 239.47,388.56 233.07,388.55 232.61,391.22 232.04,392.16 231.25,392.83 230.22,393.23 228.97,393.36 228.97,399.76 231.18,400.20 231.95,400.76 232.48,401.54 232.79,402.54 232.87,403.76 239.26,403.93 239.93,401.13 240.71,400.03 241.77,399.13 243.13,398.43">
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
    <junction id="J02" type="priority" x="231.51" y="574.37" incLanes="J03_J02_0 J12_J02_0 J12_J02_1 J01_J02_0 W2_J02_0 W2_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_14_0 :J02_7_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1 :J02_15_0" shape="228.58,584.77 234.97,584.60 235.54,582.18 236.30,581.26 237.39,580.53 238.79,580.00 240.51,579.65 238.86,566.96 236.67,566.80 235.91,566.35 235.38,565.64 235.08,564.69 235.00,563.48 228.60,563.31 228.09,565.90 227.51,566.80 226.71,567.45 225.70,567.84 224.47,567.97 224.47,580.77 226.71,581.21 227.50,581.77 228.07,582.55 228.43,583.55">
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
    <junction id="J03" type="priority" x="235.70" y="737.26" incLanes="N0_J03_0 J13_J03_0 J02_J03_0 W3_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_12_0 :J03_3_0 :J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_13_0 :J03_9_0 :J03_10_0 :J03_11_0" shape="232.50,744.97 238.90,744.97 239.34,742.81 239.89,742.12 240.66,741.68 241.65,741.49 242.86,741.56 243.80,735.23 241.02,734.31 240.04,733.53 239.33,732.53 238.89,731.32 238.71,729.90 232.31,730.06 231.93,732.28 231.39,733.06 230.63,733.62 229.64,733.95 228.42,734.06 228.42,740.46 230.69,740.96 231.48,741.59 232.05,742.46 232.39,743.59">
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
    <junction id="J10" type="traffic_light" x="387.30" y="266.88" incLanes="J11_J10_0 J20_J10_0 S1_J10_0 J00_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_12_0 :J10_3_0 :J10_4_0 :J10_13_0 :J10_6_0 :J10_7_0 :J10_14_0 :J10_9_0 :J10_10_0 :J10_15_0" shape="384.82,274.65 391.19,274.05 391.43,271.84 391.91,271.06 392.63,270.51 393.60,270.17 394.82,270.06 394.80,263.66 392.41,263.13 391.57,262.47 390.98,261.53 390.62,260.33 390.50,258.86 384.10,258.86 383.67,260.99 383.13,261.64 382.37,262.02 381.39,262.13 380.20,261.97 378.77,268.21 381.91,269.49 383.06,270.46 383.93,271.64 384.52,273.04">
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
    <junction id="J11" type="allway_stop" x="396.14" y="360.58" incLanes="J21_J11_0 J10_J11_0 J01_J11_0 J12_J11_0" intLanes=":J11_0_0 :J11_1_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0 :J11_7_0 :J11_8_0 :J11_9_0 :J11_10_0 :J11_11_0" shape="402.88,365.62 404.47,359.42 401.45,358.15 400.35,357.25 399.52,356.17 398.97,354.92 398.69,353.49 392.31,354.09 391.92,356.44 391.24,357.39 390.24,358.18 388.92,358.81 387.27,359.30 388.68,365.54 390.81,365.49 391.52,365.88 391.99,366.53 392.23,367.45 392.24,368.65 398.62,369.19 399.26,366.76 399.88,366.01 400.68,365.57 401.69,365.44">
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
    <junction id="J12" type="allway_stop" x="379.51" y="555.14" incLanes="J13_J12_0 J22_J12_0 J22_J12_1 J11_J12_0 J02_J12_0 J02_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_4_1 :J12_6_0 :J12_7_0 :J12_8_0 :J12_9_0 :J12_10_0 :J12_11_0 :J12_11_1 :J12_13_0" shape="377.91,566.52 384.24,565.62 384.37,563.43 384.82,562.67 385.52,562.15 386.47,561.84 387.67,561.77 388.02,548.97 385.42,548.46 384.54,547.88 383.94,547.08 383.63,546.08 383.60,544.85 377.22,544.31 376.42,547.01 375.62,548.02 374.56,548.81 373.23,549.37 371.63,549.71 373.28,562.40 375.55,562.63 376.42,563.18 377.10,564.01 377.59,565.12">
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
    <junction id="J13" type="priority" x="409.28" y="763.02" incLanes="N1_J13_0 J23_J13_0 J12_J13_0 J03_J13_0" intLanes=":J13_0_0 :J13_1_0 :J13_12_0 :J13_3_0 :J13_4_0 :J13_5_0 :J13_6_0 :J13_7_0 :J13_13_0 :J13_9_0 :J13_10_0 :J13_11_0" shape="406.08,769.94 412.48,769.94 412.94,767.67 413.51,766.84 414.31,766.21 415.33,765.78 416.59,765.55 416.00,759.18 413.70,758.81 412.83,758.16 412.13,757.20 411.61,755.93 411.27,754.36 404.94,755.26 404.81,757.40 404.37,758.09 403.68,758.52 402.74,758.71 401.55,758.64 400.61,764.97 403.65,765.88 404.71,766.62 405.47,767.54 405.93,768.64">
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
    <junction id="J20" type="traffic_light" x="580.84" y="266.32" incLanes="J30_J20_0 S2_J20_0 S2_J20_1 J10_J20_0 J21_J20_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_14_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_15_0 :J20_7_0 :J20_8_0 :J20_16_0 :J20_10_0 :J20_11_0 :J20_11_1 :J20_17_0" shape="591.71,268.70 591.23,262.32 589.01,262.04 588.24,261.55 587.68,260.81 587.35,259.84 587.24,258.62 574.44,258.62 573.99,261.13 573.42,262.01 572.62,262.64 571.60,263.02 570.35,263.15 570.37,269.55 572.58,269.99 573.35,270.54 573.89,271.32 574.20,272.32 574.28,273.54 587.08,273.82 587.64,271.13 588.29,270.15 589.19,269.42 590.33,268.94">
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
    <junction id="J21" type="priority_stop" x="577.78" y="407.32" incLanes="J22_J21_0 J22_J21_1 J31_J21_0 J20_J21_0 J20_J21_1 J11_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_1_1 :J21_14_0 :J21_4_0 :J21_5_0 :J21_6_0 :J21_7_0 :J21_8_0 :J21_8_1 :J21_15_0 :J21_11_0 :J21_12_0 :J21_13_0" shape="571.48,413.59 584.28,413.39 584.82,411.06 585.52,410.15 586.51,409.41 587.80,408.84 589.37,408.44 588.21,402.15 586.04,402.08 585.28,401.64 584.76,400.93 584.45,399.94 584.37,398.67 571.57,398.40 571.09,400.51 570.54,401.15 569.77,401.51 568.80,401.59 567.61,401.40 566.02,407.60 569.02,408.88 570.08,409.79 570.84,410.88 571.31,412.15">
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
    <junction id="J22" type="traffic_light" x="580.23" y="560.64" incLanes="J23_J22_0 J23_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_16_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_17_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_18_0 :J22_12_0 :J22_13_0 :J22_13_1 :J22_19_0" shape="573.99,571.35 586.79,571.16 587.20,568.95 587.74,568.18 588.51,567.64 589.51,567.32 590.73,567.23 590.96,554.43 588.49,553.89 587.62,553.25 586.99,552.36 586.60,551.23 586.46,549.86 573.66,550.06 573.25,552.27 572.71,553.03 571.94,553.57 570.95,553.87 569.73,553.95 569.37,566.74 571.91,567.31 572.80,567.96 573.45,568.85 573.84,569.98">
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
    <junction id="J23" type="traffic_light" x="583.04" y="746.87" incLanes="N2_J23_0 N2_J23_1 J33_J23_0 J22_J23_0 J22_J23_1 J13_J23_0" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_14_0 :J23_4_0 :J23_5_0 :J23_15_0 :J23_7_0 :J23_8_0 :J23_8_1 :J23_16_0 :J23_11_0 :J23_12_0 :J23_17_0" shape="576.64,754.86 589.44,754.86 589.88,752.70 590.43,751.98 591.21,751.52 592.20,751.31 593.41,751.34 594.18,744.99 591.52,744.19 590.58,743.47 589.90,742.54 589.49,741.41 589.34,740.06 576.54,740.26 576.07,742.52 575.45,743.36 574.58,744.00 573.45,744.44 572.06,744.68 572.66,751.05 574.87,751.31 575.64,751.82 576.20,752.58 576.53,753.60">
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
    <junction id="J30" type="priority" x="753.02" y="253.21" incLanes="E0_J30_0 S3_J30_0 J20_J30_0 J31_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_12_0 :J30_3_0 :J30_4_0 :J30_5_0 :J30_6_0 :J30_7_0 :J30_13_0 :J30_9_0 :J30_10_0 :J30_11_0" shape="760.22,256.41 760.22,250.01 758.00,249.57 757.22,249.01 756.66,248.23 756.33,247.23 756.22,246.01 749.82,246.01 749.27,248.40 748.58,249.28 747.62,249.94 746.38,250.39 744.86,250.62 745.35,257.00 747.51,257.28 748.21,257.77 748.67,258.50 748.87,259.46 748.82,260.67 755.17,261.49 756.02,258.67 756.76,257.68 757.71,256.97 758.86,256.55">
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
    <junction id="J31" type="priority_stop" x="736.75" y="378.07" incLanes="J32_J31_0 E1_J31_0 J30_J31_0 J21_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_12_0 :J31_3_0 :J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_13_0 :J31_9_0 :J31_10_0 :J31_11_0" shape="733.55,385.91 739.95,385.91 740.44,383.33 741.06,382.43 741.93,381.79 743.04,381.40 744.39,381.27 744.39,374.87 742.23,374.43 741.52,373.88 741.07,373.11 740.86,372.12 740.91,370.90 734.56,370.08 733.58,373.11 732.69,374.28 731.55,375.20 730.13,375.89 728.46,376.34 729.62,382.64 731.80,382.68 732.57,383.09 733.11,383.77 733.44,384.71">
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
    <junction id="J32" type="priority_stop" x="736.76" y="563.49" incLanes="E2_J32_0 E2_J32_1 J31_J32_0 J22_J32_0 J22_J32_1 J33_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_14_0 :J32_4_0 :J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_15_0 :J32_11_0 :J32_12_0 :J32_13_0" shape="743.96,569.89 743.96,557.09 741.74,556.64 740.96,556.08 740.40,555.29 740.07,554.27 739.96,553.03 733.56,553.03 733.09,555.24 732.49,556.01 731.66,556.55 730.59,556.87 729.29,556.95 729.06,569.75 731.24,570.23 731.98,570.80 732.47,571.59 732.73,572.59 732.74,573.81 739.12,574.31 739.82,571.85 740.51,570.99 741.43,570.38 742.58,570.01">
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
    <junction id="J33" type="priority_stop" x="721.14" y="763.51" incLanes="N3_J33_0 E3_J33_0 J32_J33_0 J23_J33_0" intLanes=":J33_0_0 :J33_1_0 :J33_12_0 :J33_3_0 :J33_4_0 :J33_5_0 :J33_6_0 :J33_7_0 :J33_13_0 :J33_9_0 :J33_10_0 :J33_11_0" shape="717.94,770.71 724.34,770.71 724.81,768.49 725.40,767.71 726.23,767.15 727.30,766.82 728.60,766.71 728.60,760.31 726.41,759.87 725.68,759.31 725.18,758.54 724.93,757.54 724.91,756.32 718.53,755.82 717.91,758.05 717.30,758.79 716.48,759.26 715.46,759.49 714.24,759.46 713.47,765.81 715.95,766.59 716.82,767.30 717.44,768.23 717.82,769.36">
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
    <junction id="N0" type="dead_end" x="235.70" y="857.26" incLanes="J03_N0_0" intLanes="" shape="235.70,857.26 238.90,857.26 235.70,857.26"/>
    <junction id="N1" type="dead_end" x="409.28" y="883.02" incLanes="J13_N1_0" intLanes="" shape="409.28,883.02 412.48,883.02 409.28,883.02"/>
    <junction id="N2" type="dead_end" x="583.04" y="866.87" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="583.04,866.87 589.44,866.87 583.04,866.87"/>
    <junction id="N3" type="dead_end" x="721.14" y="883.51" incLanes="J33_N3_0" intLanes="" shape="721.14,883.51 724.34,883.51 721.14,883.51"/>
    <junction id="S0" type="dead_end" x="236.53" y="112.36" incLanes="J00_S0_0" intLanes="" shape="236.53,112.36 233.33,112.36 236.53,112.36"/>
    <junction id="S1" type="dead_end" x="387.30" y="146.88" incLanes="J10_S1_0" intLanes="" shape="387.30,146.88 384.10,146.88 387.30,146.88"/>
    <junction id="S2" type="dead_end" x="580.84" y="146.32" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="580.84,146.32 574.44,146.32 580.84,146.32"/>
    <junction id="S3" type="dead_end" x="753.02" y="133.21" incLanes="J30_S3_0" intLanes="" shape="753.02,133.21 749.82,133.21 753.02,133.21"/>
    <junction id="W0" type="dead_end" x="116.53" y="232.36" incLanes="J00_W0_0" intLanes="" shape="116.53,232.36 116.53,235.56 116.53,232.36"/>
    <junction id="W1" type="dead_end" x="116.26" y="396.56" incLanes="J01_W1_0" intLanes="" shape="116.26,396.56 116.26,399.76 116.26,396.56"/>
    <junction id="W2" type="dead_end" x="111.51" y="574.37" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="111.51,574.37 111.51,580.77 111.51,574.37"/>
    <junction id="W3" type="dead_end" x="115.70" y="737.26" incLanes="J03_W3_0" intLanes="" shape="115.70,737.26 115.70,740.46 115.70,737.26"/>

    <junction id=":J00_12_0" type="internal" x="240.02" y="234.27" incLanes=":J00_2_0 W0_J00_0" intLanes=":J00_4_0 :J00_5_0 :J00_6_0 :J00_7_0 :J00_10_0 :J00_11_0"/>
    <junction id=":J00_13_0" type="internal" x="233.43" y="231.52" incLanes=":J00_8_0 J10_J00_0" intLanes=":J00_0_0 :J00_1_0 :J00_4_0 :J00_5_0 :J00_10_0 :J00_11_0"/>
    <junction id=":J02_14_0" type="internal" x="235.94" y="574.68" incLanes=":J02_6_0 W2_J02_0 W2_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_8_0 :J02_9_0 :J02_10_0 :J02_11_0 :J02_11_1"/>
    <junction id=":J02_15_0" type="internal" x="228.02" y="573.47" incLanes=":J02_13_0 J12_J02_0 J12_J02_1" intLanes=":J02_1_0 :J02_2_0 :J02_3_0 :J02_4_0 :J02_4_1 :J02_8_0 :J02_9_0"/>
    <junction id=":J03_12_0" type="internal" x="234.69" y="740.87" incLanes=":J03_2_0 J02_J03_0" intLanes=":J03_4_0 :J03_5_0 :J03_6_0 :J03_7_0 :J03_10_0 :J03_11_0"/>
    <junction id=":J03_13_0" type="internal" x="236.53" y="734.06" incLanes=":J03_8_0 N0_J03_0" intLanes=":J03_0_0 :J03_1_0 :J03_4_0 :J03_5_0 :J03_10_0 :J03_11_0"/>
    <junction id=":J10_12_0" type="internal" x="386.71" y="270.28" incLanes=":J10_2_0 S1_J10_0" intLanes=":J10_4_0 :J10_5_0 :J10_6_0 :J10_7_0 :J10_10_0 :J10_11_0"/>
    <junction id=":J10_13_0" type="internal" x="390.54" y="267.69" incLanes=":J10_5_0 J00_J10_0" intLanes=":J10_1_0 :J10_2_0 :J10_7_0 :J10_8_0 :J10_9_0 :J10_10_0"/>
    <junction id=":J10_14_0" type="internal" x="388.29" y="263.11" incLanes=":J10_8_0 J11_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_4_0 :J10_5_0 :J10_10_0 :J10_11_0"/>
    <junction id=":J10_15_0" type="internal" x="383.81" y="264.97" incLanes=":J10_11_0 J20_J10_0" intLanes=":J10_1_0 :J10_2_0 :J10_3_0 :J10_4_0 :J10_7_0 :J10_8_0"/>
    <junction id=":J13_12_0" type="internal" x="408.21" y="766.22" incLanes=":J13_2_0 J12_J13_0" intLanes=":J13_4_0 :J13_5_0 :J13_6_0 :J13_7_0 :J13_10_0 :J13_11_0"/>
    <junction id=":J13_13_0" type="internal" x="409.64" y="759.11" incLanes=":J13_8_0 N1_J13_0" intLanes=":J13_0_0 :J13_1_0 :J13_4_0 :J13_5_0 :J13_10_0 :J13_11_0"/>
    <junction id=":J20_14_0" type="internal" x="585.57" y="266.69" incLanes=":J20_2_0 J10_J20_0" intLanes=":J20_4_0 :J20_4_1 :J20_6_0 :J20_7_0 :J20_8_0 :J20_11_0 :J20_11_1 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="581.71" y="262.54" incLanes=":J20_6_0 J21_J20_0 J21_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_8_0 :J20_9_0 :J20_10_0 :J20_11_0 :J20_11_1"/>
    <junction id=":J20_16_0" type="internal" x="575.30" y="265.26" incLanes=":J20_9_0 J30_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_4_0 :J20_4_1 :J20_6_0 :J20_11_0 :J20_11_1 :J20_13_0"/>
    <junction id=":J20_17_0" type="internal" x="579.84" y="270.12" incLanes=":J20_13_0 S2_J20_0 S2_J20_1" intLanes=":J20_1_0 :J20_2_0 :J20_3_0 :J20_4_0 :J20_4_1 :J20_8_0 :J20_9_0"/>
    <junction id=":J21_14_0" type="internal" x="576.97" y="410.20" incLanes=":J21_3_0 J20_J21_0 J20_J21_1" intLanes=":J21_5_0 :J21_6_0 :J21_7_0 :J21_8_0 :J21_8_1 :J21_12_0 :J21_13_0"/>
    <junction id=":J21_15_0" type="internal" x="578.83" y="402.24" incLanes=":J21_10_0 J22_J21_0 J22_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_1_1 :J21_5_0 :J21_6_0 :J21_12_0 :J21_13_0"/>
    <junction id=":J22_16_0" type="internal" x="579.42" y="566.34" incLanes=":J22_3_0 J21_J22_0 J21_J22_1" intLanes=":J22_5_0 :J22_5_1 :J22_7_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_13_0 :J22_13_1 :J22_15_0"/>
    <junction id=":J22_17_0" type="internal" x="585.71" y="561.61" incLanes=":J22_7_0 J12_J22_0 J12_J22_1" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_9_0 :J22_9_1 :J22_11_0 :J22_12_0 :J22_13_0 :J22_13_1"/>
    <junction id=":J22_18_0" type="internal" x="581.03" y="554.90" incLanes=":J22_11_0 J23_J22_0 J23_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_5_0 :J22_5_1 :J22_7_0 :J22_13_0 :J22_13_1 :J22_15_0"/>
    <junction id=":J22_19_0" type="internal" x="574.44" y="559.57" incLanes=":J22_15_0 J32_J22_0 J32_J22_1" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_9_0 :J22_9_1 :J22_11_0"/>
    <junction id=":J23_14_0" type="internal" x="582.13" y="751.17" incLanes=":J23_3_0 J22_J23_0 J22_J23_1" intLanes=":J23_5_0 :J23_6_0 :J23_7_0 :J23_8_0 :J23_8_1 :J23_12_0 :J23_13_0"/>
    <junction id=":J23_15_0" type="internal" x="588.62" y="748.68" incLanes=":J23_6_0 J13_J23_0" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_8_0 :J23_8_1 :J23_10_0 :J23_11_0 :J23_12_0"/>
    <junction id=":J23_16_0" type="internal" x="583.87" y="743.62" incLanes=":J23_10_0 N2_J23_0 N2_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_5_0 :J23_6_0 :J23_12_0 :J23_13_0"/>
    <junction id=":J23_17_0" type="internal" x="578.43" y="746.67" incLanes=":J23_13_0 J33_J23_0" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_4_0 :J23_5_0 :J23_8_0 :J23_8_1 :J23_10_0"/>
    <junction id=":J30_12_0" type="internal" x="756.47" y="254.27" incLanes=":J30_2_0 J20_J30_0" intLanes=":J30_4_0 :J30_5_0 :J30_6_0 :J30_7_0 :J30_10_0 :J30_11_0"/>
    <junction id=":J30_13_0" type="internal" x="749.50" y="252.66" incLanes=":J30_8_0 E0_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_4_0 :J30_5_0 :J30_10_0 :J30_11_0"/>
    <junction id=":J31_12_0" type="internal" x="735.87" y="381.53" incLanes=":J31_2_0 J30_J31_0" intLanes=":J31_4_0 :J31_5_0 :J31_6_0 :J31_7_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J31_13_0" type="internal" x="738.21" y="374.71" incLanes=":J31_8_0 J32_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_4_0 :J31_5_0 :J31_10_0 :J31_11_0"/>
    <junction id=":J32_14_0" type="internal" x="740.27" y="564.37" incLanes=":J32_3_0 J22_J32_0 J22_J32_1" intLanes=":J32_5_0 :J32_6_0 :J32_7_0 :J32_8_0 :J32_8_1 :J32_12_0 :J32_13_0"/>
    <junction id=":J32_15_0" type="internal" x="732.78" y="562.50" incLanes=":J32_10_0 E2_J32_0 E2_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_5_0 :J32_6_0 :J32_12_0 :J32_13_0"/>
    <junction id=":J33_12_0" type="internal" x="720.34" y="766.48" incLanes=":J33_2_0 J32_J33_0" intLanes=":J33_4_0 :J33_5_0 :J33_6_0 :J33_7_0 :J33_10_0 :J33_11_0"/>
    <junction id=":J33_13_0" type="internal" x="722.47" y="759.99" incLanes=":J33_8_0 N3_J33_0" intLanes=":J33_0_0 :J33_1_0 :J33_4_0 :J33_5_0 :J33_10_0 :J33_11_0"/>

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
