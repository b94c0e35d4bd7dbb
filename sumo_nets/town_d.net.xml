<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=783869f162835d3a395aeaa29b56ad28cf8130ba1c8da73044572a9ad226f3e0 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 25 tls.allred.time 2 junctions.corner-detail 5
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="117.79,110.92,854.50,730.82" origBoundary="117.79,110.92,854.50,730.82" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="7.13" length="10.71" width="3.00" shape="250.10,264.60 247.09,265.58 245.08,267.13 244.07,269.23 244.06,271.90"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="13.89" length="16.19" width="3.50" shape="250.10,264.60 245.30,265.65 242.01,266.38 238.68,266.81 233.79,266.95"/>
        <lane id=":J00_1_1" index="1" speed="13.89" length="16.19" width="3.50" shape="249.42,261.17 244.82,262.18 241.66,262.89 238.48,263.31 233.79,263.45"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="6.11" length="9.11" width="3.50" shape="242.29,249.37 242.65,251.96 243.73,253.64 245.53,254.43 248.05,254.30"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="11.11" length="22.89" width="3.00" shape="242.29,249.37 242.33,255.72 242.56,260.69 243.09,265.63 244.06,271.90"/>
        <lane id=":J00_4_1" index="1" speed="11.11" length="22.89" width="3.00" shape="239.29,249.37 239.34,255.80 239.58,260.93 240.12,266.04 241.10,272.40"/>
    </edge>
    <edge id=":J00_6" function="internal">
        <lane id=":J00_6_0" index="0" speed="8.55" length="16.40" width="3.50" shape="239.29,249.37 238.95,255.53 237.91,259.93 236.20,262.57 233.79,263.45"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="13.89" length="14.82" width="3.50" shape="233.79,256.45 238.07,256.31 240.97,255.90 243.86,255.23 248.05,254.30"/>
        <lane id=":J00_7_1" index="1" speed="13.89" length="14.82" width="3.50" shape="233.79,259.95 238.27,259.81 241.32,259.40 244.34,258.70 248.74,257.74"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="8.89" length="15.43" width="3.00" shape="233.79,259.95 236.21,260.73 238.23,263.06 239.86,266.95 241.10,272.40"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="8.05" length="9.59" width="3.20" shape="261.40,375.39 262.12,378.11 263.26,380.23 264.82,381.75 266.81,382.67"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="11.11" length="10.52" width="3.00" shape="261.40,375.39 261.93,378.54 262.24,380.70 262.39,382.89 262.45,386.07"/>
        <lane id=":J01_1_1" index="1" speed="11.11" length="10.52" width="3.00" shape="258.44,375.89 258.95,378.89 259.25,380.96 259.40,383.05 259.45,386.09"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="11.11" length="12.26" width="3.20" shape="254.84,380.24 258.15,380.43 260.90,380.95 263.61,381.72 266.81,382.67"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="6.33" length="8.44" width="3.00" shape="254.84,380.24 256.84,380.61 258.28,381.70 259.15,383.53 259.45,386.09"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.38" length="9.08" width="3.50" shape="263.66,573.89 264.03,576.42 265.08,578.18 266.84,579.17 269.28,579.39"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="11.11" length="11.85" width="3.00" shape="263.66,573.89 263.71,585.75"/>
        <lane id=":J02_1_1" index="1" speed="11.11" length="11.85" width="3.00" shape="260.66,573.91 260.71,585.75"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="11.11" length="14.11" width="3.50" shape="255.19,580.00 269.28,579.39"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="6.56" length="9.09" width="3.00" shape="255.19,580.00 257.60,580.36 259.33,581.44 260.36,583.23 260.71,585.75"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="6.98" length="10.37" width="3.00" shape="398.54,237.11 396.09,237.22 394.19,238.32 392.83,240.43 392.00,243.54"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="13.89" length="15.40" width="3.50" shape="398.54,237.11 394.20,236.60 391.19,236.61 388.20,237.08 383.90,237.97"/>
        <lane id=":J10_1_1" index="1" speed="13.89" length="15.40" width="3.50" shape="399.04,233.64 394.35,233.09 391.10,233.09 387.86,233.59 383.21,234.54"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="9.27" length="17.18" width="3.00" shape="399.04,233.64 395.49,232.37 392.95,229.72 391.43,225.69 390.92,220.28"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="7.11" length="9.83" width="3.50" shape="393.92,220.28 394.30,222.76 395.45,224.67 397.36,225.98 400.04,226.72"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="8.33" length="23.35" width="3.00" shape="393.92,220.28 393.73,225.33 393.25,231.93 392.62,238.52 392.00,243.54"/>
    </edge>
    <edge id=":J10_6" function="internal">
        <lane id=":J10_6_0" index="0" speed="10.04" length="5.75" width="3.50" shape="393.92,220.28 393.25,225.72 393.13,225.96"/>
    </edge>
    <edge id=":J10_14" function="internal">
        <lane id=":J10_14_0" index="0" speed="10.04" length="13.81" width="3.50" shape="393.13,225.96 391.24,229.91 387.90,232.85 383.21,234.54"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="8.22" length="12.70" width="3.00" shape="381.85,227.67 385.82,226.53 388.65,224.92 390.35,222.84 390.92,220.28"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="13.89" length="17.78" width="3.50" shape="381.85,227.67 387.19,226.59 390.91,226.04 394.65,226.07 400.04,226.72"/>
        <lane id=":J10_8_1" index="1" speed="13.89" length="17.78" width="3.50" shape="382.53,231.10 387.53,230.09 391.01,229.56 394.50,229.58 399.54,230.18"/>
    </edge>
    <edge id=":J10_10" function="internal">
        <lane id=":J10_10_0" index="0" speed="8.35" length="19.59" width="3.00" shape="382.53,231.10 387.52,231.01 390.77,233.05 392.26,237.22 392.00,243.54"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="5.88" length="9.16" width="3.50" shape="389.04,243.09 389.08,240.39 388.24,238.64 386.51,237.83 383.90,237.97"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" speed="8.33" length="22.89" width="3.00" shape="389.04,243.09 389.65,238.14 390.26,231.71 390.73,225.26 390.92,220.28"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="9.10" length="5.29" width="3.50" shape="389.04,243.09 390.28,237.94"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="9.10" length="13.30" width="3.50" shape="390.28,237.94 390.51,236.99 392.74,232.80 395.76,230.54 399.54,230.18"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="8.33" length="12.17" width="3.00" shape="363.37,415.64 363.34,412.34 363.55,409.57 363.93,406.82 364.45,403.54"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="7.60" length="2.44" width="3.20" shape="363.37,415.64 363.85,413.25"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="7.60" length="9.74" width="3.20" shape="363.85,413.25 365.53,411.41 368.39,410.11 372.43,409.37"/>
    </edge>
    <edge id=":J11_2" function="internal">
        <lane id=":J11_2_0" index="0" speed="5.98" length="8.98" width="3.20" shape="367.42,404.00 367.39,406.57 368.21,408.33 369.90,409.26 372.43,409.37"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="8.33" length="11.59" width="3.00" shape="367.42,404.00 366.90,407.18 366.53,409.74 366.34,412.30 366.37,415.52"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="6.35" length="9.35" width="3.00" shape="358.00,408.22 360.47,408.50 362.36,407.82 363.69,406.17 364.45,403.54"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="11.11" length="14.56" width="3.20" shape="358.00,408.22 361.59,409.04 365.16,409.49 368.76,409.59 372.43,409.37"/>
    </edge>
    <edge id=":J11_6" function="internal">
        <lane id=":J11_6_0" index="0" speed="8.36" length="11.85" width="3.00" shape="358.00,408.22 361.59,409.53 364.17,411.19 365.77,413.18 366.37,415.52"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="8.33" length="11.44" width="3.00" shape="369.95,579.06 369.65,567.62"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="7.34" length="2.51" width="3.50" shape="369.95,579.06 370.45,576.60"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="7.34" length="9.11" width="3.50" shape="370.45,576.60 370.47,576.49 372.05,574.63 374.67,573.47 378.34,573.02"/>
    </edge>
    <edge id=":J12_2" function="internal">
        <lane id=":J12_2_0" index="0" speed="6.52" length="9.01" width="3.50" shape="372.64,567.50 373.09,569.96 374.18,571.71 375.94,572.72 378.34,573.02"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="8.33" length="11.56" width="3.00" shape="372.64,567.50 372.95,579.06"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="6.58" length="9.03" width="3.00" shape="364.42,573.61 366.79,573.11 368.46,571.95 369.41,570.12 369.65,567.62"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="11.11" length="13.94" width="3.50" shape="364.42,573.61 378.34,573.02"/>
    </edge>
    <edge id=":J12_6" function="internal">
        <lane id=":J12_6_0" index="0" speed="7.16" length="11.58" width="3.00" shape="364.42,573.61 368.15,573.76 370.82,574.72 372.42,576.48 372.95,579.06"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="9.10" length="13.07" width="2.80" shape="578.59,260.56 574.81,261.51 571.91,263.04 569.88,265.17 568.72,267.88"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="13.89" length="16.73" width="3.50" shape="578.59,260.56 573.54,261.30 570.03,261.56 566.52,261.34 561.46,260.65"/>
        <lane id=":J20_1_1" index="1" speed="13.89" length="16.73" width="3.50" shape="578.06,257.10 573.31,257.80 570.01,258.04 566.72,257.84 561.96,257.19"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="8.50" length="4.16" width="2.80" shape="578.06,257.10 573.91,256.90"/>
    </edge>
    <edge id=":J20_14" function="internal">
        <lane id=":J20_14_0" index="0" speed="8.50" length="13.79" width="2.80" shape="573.91,256.90 570.94,254.82 569.16,250.88 568.57,245.06"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.14" length="9.01" width="3.50" shape="571.37,245.06 571.72,247.63 572.78,249.34 574.53,250.19 576.99,250.18"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="8.33" length="22.99" width="2.80" shape="571.37,245.06 571.12,250.05 570.48,256.52 569.62,262.96 568.72,267.88"/>
    </edge>
    <edge id=":J20_6" function="internal">
        <lane id=":J20_6_0" index="0" speed="8.47" length="17.92" width="3.50" shape="571.37,245.06 570.78,250.88 569.02,254.84 566.08,256.94 561.96,257.19"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="6.25" length="9.04" width="2.80" shape="562.96,250.26 565.41,250.24 567.17,249.37 568.22,247.64 568.57,245.06"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="13.89" length="14.65" width="3.50" shape="562.96,250.26 567.11,250.82 569.98,251.00 572.85,250.79 576.99,250.18"/>
        <lane id=":J20_8_1" index="1" speed="13.89" length="14.65" width="3.50" shape="562.46,253.73 566.91,254.33 570.00,254.52 573.08,254.29 577.52,253.64"/>
    </edge>
    <edge id=":J20_10" function="internal">
        <lane id=":J20_10_0" index="0" speed="8.66" length="3.97" width="2.80" shape="562.46,253.73 566.20,255.06"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="8.66" length="13.88" width="2.80" shape="566.20,255.06 566.34,255.12 568.68,257.94 569.47,262.19 568.72,267.88"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="6.36" length="9.31" width="3.50" shape="566.00,267.23 566.23,264.67 565.54,262.73 563.96,261.39 561.46,260.65"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" speed="8.33" length="22.34" width="2.80" shape="566.00,267.23 566.89,262.42 567.72,256.20 568.33,249.95 568.57,245.06"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="10.81" length="18.94" width="3.50" shape="566.00,267.23 567.81,261.78 570.34,257.70 573.58,254.99 577.52,253.64"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="8.33" length="12.96" width="2.80" shape="536.44,398.47 536.19,395.07 536.43,392.05 537.03,389.04 537.84,385.69"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="7.45" length="12.45" width="3.20" shape="536.44,398.47 536.68,395.94 538.21,393.95 541.04,392.51 545.17,391.62"/>
    </edge>
    <edge id=":J21_2" function="internal">
        <lane id=":J21_2_0" index="0" speed="5.76" length="8.91" width="3.20" shape="540.56,386.33 540.31,388.94 540.99,390.69 542.61,391.59 545.17,391.62"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="8.33" length="11.91" width="2.80" shape="540.56,386.33 539.76,389.52 539.18,392.17 538.95,394.83 539.21,398.06"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="8.33" length="11.53" width="2.80" shape="530.31,393.35 532.97,392.65 535.12,391.14 536.74,388.82 537.84,385.69"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="11.11" length="14.96" width="3.20" shape="530.31,393.35 545.17,391.62"/>
    </edge>
    <edge id=":J21_6" function="internal">
        <lane id=":J21_6_0" index="0" speed="7.31" length="11.27" width="2.80" shape="530.31,393.35 533.90,393.34 536.58,394.12 538.35,395.69 539.21,398.06"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="8.33" length="12.41" width="2.80" shape="561.55,574.92 561.48,571.58 561.26,568.73 560.91,565.89 560.43,562.58"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="6.71" length="11.81" width="3.50" shape="561.55,574.92 562.08,572.02 563.68,570.28 566.34,569.71 570.07,570.29"/>
    </edge>
    <edge id=":J22_2" function="internal">
        <lane id=":J22_2_0" index="0" speed="8.55" length="11.31" width="3.50" shape="563.20,562.18 563.98,565.12 565.39,567.45 567.42,569.17 570.07,570.29"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="8.33" length="12.81" width="2.80" shape="563.20,562.18 563.68,565.55 564.05,568.53 564.27,571.52 564.35,574.92"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="6.28" length="9.00" width="2.80" shape="555.67,568.59 558.07,568.16 559.67,567.02 560.45,565.16 560.43,562.58"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="11.11" length="14.55" width="3.50" shape="555.67,568.59 559.35,568.62 562.93,568.90 566.49,569.45 570.07,570.29"/>
    </edge>
    <edge id=":J22_6" function="internal">
        <lane id=":J22_6_0" index="0" speed="7.44" length="12.25" width="2.80" shape="555.67,568.59 559.47,568.91 562.18,570.07 563.81,572.07 564.35,574.92"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="7.35" length="10.70" width="2.80" shape="741.30,236.40 738.63,236.83 736.62,238.11 735.26,240.25 734.55,243.25"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" speed="13.89" length="15.05" width="3.50" shape="741.30,236.40 736.92,236.44 733.92,236.62 730.94,237.01 726.60,237.68"/>
        <lane id=":J30_1_1" index="1" speed="13.89" length="15.05" width="3.50" shape="741.30,232.90 736.76,232.94 733.65,233.12 730.56,233.52 726.07,234.22"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="8.74" length="3.57" width="2.80" shape="741.30,232.90 737.81,232.13"/>
    </edge>
    <edge id=":J30_14" function="internal">
        <lane id=":J30_14_0" index="0" speed="8.74" length="13.48" width="2.80" shape="737.81,232.13 737.71,232.10 735.15,229.71 733.61,225.73 733.10,220.15"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="6.45" length="8.99" width="3.50" shape="735.90,220.15 736.24,222.67 737.25,224.46 738.94,225.54 741.30,225.90"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" speed="13.89" length="23.14" width="2.80" shape="735.90,220.15 735.77,225.17 735.43,231.71 734.99,238.24 734.55,243.25"/>
    </edge>
    <edge id=":J30_6" function="internal">
        <lane id=":J30_6_0" index="0" speed="9.69" length="5.62" width="3.50" shape="735.90,220.15 735.29,225.74"/>
    </edge>
    <edge id=":J30_15" function="internal">
        <lane id=":J30_15_0" index="0" speed="9.69" length="13.31" width="3.50" shape="735.29,225.74 733.44,229.95 730.37,232.77 726.07,234.22"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="7.84" length="11.89" width="2.80" shape="725.00,227.31 728.54,226.39 731.07,224.89 732.59,222.81 733.10,220.15"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="13.89" length="16.13" width="3.50" shape="725.00,227.31 729.80,226.56 733.11,226.13 736.44,225.94 741.30,225.90"/>
        <lane id=":J30_8_1" index="1" speed="13.89" length="16.13" width="3.50" shape="725.53,230.77 730.18,230.04 733.38,229.63 736.60,229.44 741.30,229.40"/>
    </edge>
    <edge id=":J30_10" function="internal">
        <lane id=":J30_10_0" index="0" speed="8.37" length="4.35" width="2.80" shape="725.53,230.77 729.88,230.92"/>
    </edge>
    <edge id=":J30_16" function="internal">
        <lane id=":J30_16_0" index="0" speed="8.37" length="14.33" width="2.80" shape="729.88,230.92 730.07,230.93 733.09,233.07 734.58,237.17 734.55,243.25"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" speed="5.95" length="9.03" width="3.50" shape="731.76,242.93 731.70,240.30 730.82,238.54 729.12,237.67 726.60,237.68"/>
    </edge>
    <edge id=":J30_12" function="internal">
        <lane id=":J30_12_0" index="0" speed="13.89" length="22.83" width="2.80" shape="731.76,242.93 732.21,237.98 732.64,231.55 732.97,225.12 733.10,220.15"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" speed="9.35" length="4.79" width="3.50" shape="731.76,242.93 732.69,238.23"/>
    </edge>
    <edge id=":J30_17" function="internal">
        <lane id=":J30_17_0" index="0" speed="9.35" length="13.38" width="3.50" shape="732.69,238.23 732.93,237.01 734.91,232.78 737.70,230.25 741.30,229.40"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="6.18" length="8.87" width="3.20" shape="721.00,363.52 721.07,366.03 721.92,367.82 723.54,368.89 725.95,369.25"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="13.89" length="11.85" width="2.80" shape="721.00,363.52 720.05,375.33"/>
    </edge>
    <edge id=":J31_2" function="internal">
        <lane id=":J31_2_0" index="0" speed="7.58" length="10.30" width="2.80" shape="711.79,370.14 714.34,369.43 716.26,368.03 717.56,365.96 718.22,363.21"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="11.11" length="14.20" width="3.20" shape="711.79,370.14 715.39,369.73 718.85,369.45 722.32,369.30 725.95,369.25"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="6.89" length="11.46" width="2.80" shape="711.79,370.14 715.47,370.05 718.07,370.89 719.60,372.65 720.05,375.33"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" speed="13.89" length="12.08" width="2.80" shape="717.25,375.25 718.22,363.21"/>
    </edge>
    <edge id=":J31_6" function="internal">
        <lane id=":J31_6_0" index="0" speed="7.41" length="2.69" width="3.20" shape="717.25,375.25 717.85,372.62"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="7.41" length="9.18" width="3.20" shape="717.85,372.62 719.51,370.75 722.20,369.62 725.95,369.25"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="13.89" length="12.32" width="2.80" shape="710.74,614.82 710.97,602.50"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="7.19" length="11.40" width="3.50" shape="710.74,614.82 711.26,612.30 712.81,610.51 715.41,609.43 719.04,609.07"/>
    </edge>
    <edge id=":J32_2" function="internal">
        <lane id=":J32_2_0" index="0" speed="6.58" length="9.57" width="3.50" shape="713.77,602.58 714.03,605.42 715.00,607.45 716.67,608.66 719.04,609.07"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="13.89" length="12.24" width="2.80" shape="713.77,602.58 713.54,614.82"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="6.07" length="9.02" width="2.80" shape="705.14,607.10 707.63,607.39 709.43,606.72 710.54,605.09 710.97,602.50"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="11.11" length="14.08" width="3.50" shape="705.14,607.10 708.64,607.96 712.02,608.58 715.44,608.95 719.04,609.07"/>
    </edge>
    <edge id=":J32_6" function="internal">
        <lane id=":J32_6_0" index="0" speed="8.34" length="12.28" width="2.80" shape="705.14,607.10 708.81,608.44 711.44,610.17 713.01,612.30 713.54,614.82"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="1">
        <lane id="E0_J30_0" index="0" speed="13.89" length="113.20" width="3.50" shape="854.50,236.40 741.30,236.40"/>
        <lane id="E0_J30_1" index="1" speed="13.89" length="113.20" width="3.50" shape="854.50,232.90 741.30,232.90"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="1">
        <lane id="J00_J01_0" index="0" speed="11.11" length="104.93" width="3.00" shape="244.06,271.90 261.40,375.39"/>
        <lane id="J00_J01_1" index="1" speed="11.11" length="104.93" width="3.00" shape="241.10,272.40 258.44,375.89"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="1">
        <lane id="J00_J10_0" index="0" speed="13.89" length="136.42" width="3.50" shape="248.05,254.30 381.85,227.67"/>
        <lane id="J00_J10_1" index="1" speed="13.89" length="136.42" width="3.50" shape="248.74,257.74 382.53,231.10"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="1">
        <lane id="J00_W0_0" index="0" speed="13.89" length="116.00" width="3.50" shape="233.79,266.95 117.79,266.95"/>
        <lane id="J00_W0_1" index="1" speed="13.89" length="116.00" width="3.50" shape="233.79,263.45 117.79,263.45"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="1">
        <lane id="J01_J02_0" index="0" speed="11.11" length="187.82" width="3.00" shape="262.45,386.07 263.66,573.89"/>
        <lane id="J01_J02_1" index="1" speed="11.11" length="187.82" width="3.00" shape="259.45,386.09 260.66,573.91"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="3">
        <lane id="J01_J11_0" index="0" speed="11.11" length="94.71" width="3.20" shape="266.81,382.67 358.00,408.22"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="2">
        <lane id="J02_J12_0" index="0" speed="11.11" length="95.31" width="3.50" shape="269.28,579.39 364.42,573.61"/>
    </edge>
    <edge id="J02_N0" from="J02" to="N0" priority="1">
        <lane id="J02_N0_0" index="0" speed="11.11" length="116.00" width="3.00" shape="263.71,585.75 263.71,701.75"/>
        <lane id="J02_N0_1" index="1" speed="11.11" length="116.00" width="3.00" shape="260.71,585.75 260.71,701.75"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="1">
        <lane id="J10_J00_0" index="0" speed="13.89" length="136.42" width="3.50" shape="383.90,237.97 250.10,264.60"/>
        <lane id="J10_J00_1" index="1" speed="13.89" length="136.42" width="3.50" shape="383.21,234.54 249.42,261.17"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="2">
        <lane id="J10_J11_0" index="0" speed="8.33" length="162.33" width="3.00" shape="392.00,243.54 367.42,404.00"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="1">
        <lane id="J10_J20_0" index="0" speed="13.89" length="164.61" width="3.50" shape="400.04,226.72 562.96,250.26"/>
        <lane id="J10_J20_1" index="1" speed="13.89" length="164.61" width="3.50" shape="399.54,230.18 562.46,253.73"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="2">
        <lane id="J10_S1_0" index="0" speed="8.33" length="109.36" width="3.00" shape="390.92,220.28 390.92,110.92"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="2">
        <lane id="J11_J10_0" index="0" speed="8.33" length="162.33" width="3.00" shape="364.45,403.54 389.04,243.09"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="2">
        <lane id="J11_J12_0" index="0" speed="8.33" length="152.11" width="3.00" shape="366.37,415.52 372.64,567.50"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="3">
        <lane id="J11_J21_0" index="0" speed="11.11" length="158.69" width="3.20" shape="372.43,409.37 530.31,393.35"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="2">
        <lane id="J12_J11_0" index="0" speed="8.33" length="152.11" width="3.00" shape="369.65,567.62 363.37,415.64"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="2">
        <lane id="J12_J22_0" index="0" speed="11.11" length="177.38" width="3.50" shape="378.34,573.02 555.67,568.59"/>
    </edge>
    <edge id="J12_N1" from="J12" to="N1" priority="2">
        <lane id="J12_N1_0" index="0" speed="8.33" length="115.88" width="3.00" shape="372.95,579.06 372.95,694.94"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="1">
        <lane id="J20_J10_0" index="0" speed="13.89" length="164.61" width="3.50" shape="561.46,260.65 398.54,237.11"/>
        <lane id="J20_J10_1" index="1" speed="13.89" length="164.61" width="3.50" shape="561.96,257.19 399.04,233.64"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="1">
        <lane id="J20_J21_0" index="0" speed="8.33" length="121.76" width="2.80" shape="568.72,267.88 540.56,386.33"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="1">
        <lane id="J20_J30_0" index="0" speed="13.89" length="149.76" width="3.50" shape="576.99,250.18 725.00,227.31"/>
        <lane id="J20_J30_1" index="1" speed="13.89" length="149.76" width="3.50" shape="577.52,253.64 725.53,230.77"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="1">
        <lane id="J20_S2_0" index="0" speed="8.33" length="108.48" width="2.80" shape="568.57,245.06 568.57,136.58"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="1">
        <lane id="J21_J20_0" index="0" speed="8.33" length="121.76" width="2.80" shape="537.84,385.69 566.00,267.23"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="1">
        <lane id="J21_J22_0" index="0" speed="8.33" length="165.86" width="2.80" shape="539.21,398.06 563.20,562.18"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="3">
        <lane id="J21_J31_0" index="0" speed="11.11" length="167.99" width="3.20" shape="545.17,391.62 711.79,370.14"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="1">
        <lane id="J22_J21_0" index="0" speed="8.33" length="165.86" width="2.80" shape="560.43,562.58 536.44,398.47"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="2">
        <lane id="J22_J32_0" index="0" speed="11.11" length="140.00" width="3.50" shape="570.07,570.29 705.14,607.10"/>
    </edge>
    <edge id="J22_N2" from="J22" to="N2" priority="1">
        <lane id="J22_N2_0" index="0" speed="8.33" length="115.24" width="2.80" shape="564.35,574.92 564.35,690.16"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="1">
        <lane id="J30_E0_0" index="0" speed="13.89" length="113.20" width="3.50" shape="741.30,225.90 854.50,225.90"/>
        <lane id="J30_E0_1" index="1" speed="13.89" length="113.20" width="3.50" shape="741.30,229.40 854.50,229.40"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="1">
        <lane id="J30_J20_0" index="0" speed="13.89" length="149.76" width="3.50" shape="726.60,237.68 578.59,260.56"/>
        <lane id="J30_J20_1" index="1" speed="13.89" length="149.76" width="3.50" shape="726.07,234.22 578.06,257.10"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="2">
        <lane id="J30_J31_0" index="0" speed="13.89" length="121.03" width="2.80" shape="734.55,243.25 721.00,363.52"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="2">
        <lane id="J30_S3_0" index="0" speed="13.89" length="109.00" width="2.80" shape="733.10,220.15 733.10,111.15"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="3">
        <lane id="J31_E1_0" index="0" speed="11.11" length="112.82" width="3.20" shape="725.95,369.25 838.77,369.25"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="2">
        <lane id="J31_J30_0" index="0" speed="13.89" length="121.03" width="2.80" shape="718.22,363.21 731.76,242.93"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="2">
        <lane id="J31_J32_0" index="0" speed="13.89" length="227.34" width="2.80" shape="720.05,375.33 713.77,602.58"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="2">
        <lane id="J32_E2_0" index="0" speed="11.11" length="113.10" width="3.50" shape="719.04,609.07 832.14,609.07"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="2">
        <lane id="J32_J31_0" index="0" speed="13.89" length="227.34" width="2.80" shape="710.97,602.50 717.25,375.25"/>
    </edge>
    <edge id="J32_N3" from="J32" to="N3" priority="2">
        <lane id="J32_N3_0" index="0" speed="13.89" length="116.00" width="2.80" shape="713.54,614.82 713.54,730.82"/>
    </edge>
    <edge id="N1_J12" from="N1" to="J12" priority="2">
        <lane id="N1_J12_0" index="0" speed="8.33" length="115.88" width="3.00" shape="369.95,694.94 369.95,579.06"/>
    </edge>
    <edge id="N2_J22" from="N2" to="J22" priority="1">
        <lane id="N2_J22_0" index="0" speed="8.33" length="115.24" width="2.80" shape="561.55,690.16 561.55,574.92"/>
    </edge>
    <edge id="N3_J32" from="N3" to="J32" priority="2">
        <lane id="N3_J32_0" index="0" speed="13.89" length="116.00" width="2.80" shape="710.74,730.82 710.74,614.82"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="1">
        <lane id="S0_J00_0" index="0" speed="11.11" length="107.67" width="3.00" shape="242.29,141.70 242.29,249.37"/>
        <lane id="S0_J00_1" index="1" speed="11.11" length="107.67" width="3.00" shape="239.29,141.70 239.29,249.37"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="2">
        <lane id="S1_J10_0" index="0" speed="8.33" length="109.36" width="3.00" shape="393.92,110.92 393.92,220.28"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="1">
        <lane id="S2_J20_0" index="0" speed="8.33" length="108.48" width="2.80" shape="571.37,136.58 571.37,245.06"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="2">
        <lane id="S3_J30_0" index="0" speed="13.89" length="109.00" width="2.80" shape="735.90,111.15 735.90,220.15"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="1">
        <lane id="W0_J00_0" index="0" speed="13.89" length="116.00" width="3.50" shape="117.79,256.45 233.79,256.45"/>
        <lane id="W0_J00_1" index="1" speed="13.89" length="116.00" width="3.50" shape="117.79,259.95 233.79,259.95"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="3">
        <lane id="W1_J01_0" index="0" speed="11.11" length="116.92" width="3.20" shape="137.92,380.24 254.84,380.24"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="2">
        <lane id="W2_J02_0" index="0" speed="11.11" length="115.98" width="3.50" shape="139.21,580.00 255.19,580.00"/>
    </edge>

    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="25" state="GgGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="2"  state="rrrrrrr"/>
        <phase duration="25" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
        <phase duration="2"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="25" state="GgGGrrr"/>
        <phase duration="3"  state="yyyyrrr"/>
        <phase duration="2"  state="rrrrrrr"/>
        <phase duration="25" state="rrrrGGG"/>
        <phase duration="3"  state="rrrryyy"/>
        <phase duration="2"  state="rrrrrrr"/>
    </tlLogic>
    <tlLogic id="J30" type="static" programID="0" offset="0">
        <phase duration="25" state="rrrrGGgrrrrGGg"/>
        <phase duration="3"  state="rrrryyyrrrryyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
        <phase duration="25" state="GGGgrrrGGGgrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J31" type="static" programID="0" offset="0">
        <phase duration="25" state="GGrrrGg"/>
        <phase duration="3"  state="yyrrryy"/>
        <phase duration="2"  state="rrrrrrr"/>
        <phase duration="25" state="rrGGGrr"/>
        <phase duration="3"  state="rryyyrr"/>
        <phase duration="2"  state="rrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="854.50" y="231.15" incLanes="J30_E0_0 J30_E0_1" intLanes="" shape="854.50,231.15 854.50,224.15 854.50,231.15"/>
    <junction id="E1" type="dead_end" x="838.77" y="370.85" incLanes="J31_E1_0" intLanes="" shape="838.77,367.65 838.77,370.85"/>
    <junction id="E2" type="dead_end" x="832.14" y="610.82" incLanes="J32_E2_0" intLanes="" shape="832.14,607.32 832.14,610.82"/>
    <junction id="J00" type="allway_stop" x="237.79" y="261.70" incLanes="J10_J00_0 J10_J00_1 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_4_1 :J00_6_0 :J00_7_0 :J00_7_1 :J00_9_0" shape="239.62,272.65 245.54,271.65 245.77,269.19 246.41,268.21 247.41,267.41 248.75,266.78 250.45,266.32 247.71,252.59 245.53,252.58 244.77,252.17 244.23,251.50 243.90,250.57 243.79,249.37 237.79,249.37 237.35,252.33 236.79,253.37 236.01,254.11 235.01,254.55 233.79,254.70 233.79,268.70 236.74,269.14 237.83,269.69 238.68,270.45 239.28,271.44">
        <request index="0" response="0000110000" foes="0000110000" cont="0"/>
        <request index="1" response="1001110000" foes="1001110000" cont="0"/>
        <request index="2" response="1001110000" foes="1001110000" cont="0"/>
        <request index="3" response="0110000000" foes="0110000000" cont="0"/>
        <request index="4" response="1110000111" foes="1110000111" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="0"/>
        <request index="6" response="1110000110" foes="1110000110" cont="0"/>
        <request index="7" response="0001111000" foes="0001111000" cont="0"/>
        <request index="8" response="0001111000" foes="0001111000" cont="0"/>
        <request index="9" response="0001110110" foes="0001110110" cont="0"/>
    </junction>
    <junction id="J01" type="priority" x="257.92" y="381.84" incLanes="J00_J01_0 J00_J01_1 W1_J01_0" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_3_0 :J01_4_0" shape="257.95,386.10 263.95,386.06 264.21,384.73 264.55,384.33 265.02,384.11 265.63,384.07 266.38,384.21 267.24,381.13 265.19,380.02 264.39,379.14 263.74,378.03 263.24,376.70 262.88,375.14 256.96,376.13 256.92,377.53 256.64,378.01 256.21,378.36 255.61,378.57 254.84,378.64 254.84,381.84 256.56,382.31 257.16,382.91 257.59,383.73 257.85,384.80">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="0"/>
        <request index="3" response="00000" foes="00111" cont="0"/>
        <request index="4" response="00000" foes="00110" cont="0"/>
    </junction>
    <junction id="J02" type="allway_stop" x="259.21" y="581.75" incLanes="J01_J02_0 J01_J02_1 W2_J02_0" intLanes=":J02_0_0 :J02_1_0 :J02_1_1 :J02_3_0 :J02_4_0" shape="259.21,585.75 265.21,585.75 265.67,583.30 266.25,582.41 267.07,581.76 268.11,581.33 269.39,581.13 269.18,577.64 266.96,577.33 266.18,576.82 265.62,576.08 265.28,575.10 265.16,573.88 259.16,573.92 258.73,576.33 258.18,577.17 257.41,577.77 256.41,578.13 255.19,578.25 255.19,581.75 257.42,582.19 258.20,582.75 258.76,583.53 259.10,584.53">
        <request index="0" response="01000" foes="01000" cont="0"/>
        <request index="1" response="11000" foes="11000" cont="0"/>
        <request index="2" response="11000" foes="11000" cont="0"/>
        <request index="3" response="00111" foes="00111" cont="0"/>
        <request index="4" response="00110" foes="00110" cont="0"/>
    </junction>
    <junction id="J10" type="priority" x="392.42" y="230.92" incLanes="J20_J10_0 J20_J10_1 S1_J10_0 J00_J10_0 J00_J10_1 J11_J10_0" intLanes=":J10_0_0 :J10_1_0 :J10_1_1 :J10_3_0 :J10_4_0 :J10_5_0 :J10_14_0 :J10_7_0 :J10_8_0 :J10_8_1 :J10_10_0 :J10_11_0 :J10_12_0 :J10_15_0" shape="398.29,238.84 400.29,224.98 397.58,224.15 396.64,223.46 395.96,222.58 395.56,221.52 395.42,220.28 389.42,220.28 388.54,222.73 387.44,223.75 385.90,224.62 383.92,225.36 381.51,225.96 384.24,239.69 386.35,239.69 387.03,240.09 387.46,240.75 387.63,241.67 387.56,242.86 393.49,243.77 394.39,240.78 395.11,239.79 395.99,239.13 397.05,238.82">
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
    <junction id="J11" type="traffic_light" x="364.71" y="411.76" incLanes="J12_J11_0 J10_J11_0 J01_J11_0" intLanes=":J11_0_0 :J11_7_0 :J11_2_0 :J11_3_0 :J11_4_0 :J11_5_0 :J11_6_0" shape="361.87,415.70 367.87,415.45 368.32,413.18 368.97,412.33 369.89,411.68 371.10,411.22 372.60,410.96 372.27,407.78 370.13,407.56 369.44,407.09 369.01,406.38 368.82,405.42 368.90,404.23 362.97,403.32 362.16,405.66 361.50,406.38 360.65,406.79 359.63,406.89 358.44,406.68 357.57,409.76 359.87,410.93 360.70,411.82 361.30,412.91 361.70,414.20">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="1"/>
        <request index="2" response="0100000" foes="0100010" cont="0"/>
        <request index="3" response="1100000" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000001" cont="0"/>
        <request index="5" response="0000010" foes="0001111" cont="0"/>
        <request index="6" response="0000010" foes="0001011" cont="0"/>
    </junction>
    <junction id="J12" type="traffic_light" x="371.45" y="574.94" incLanes="N1_J12_0 J11_J12_0 J02_J12_0" intLanes=":J12_0_0 :J12_7_0 :J12_2_0 :J12_3_0 :J12_4_0 :J12_5_0 :J12_6_0" shape="368.45,579.06 374.45,579.06 374.89,576.72 375.43,575.89 376.20,575.29 377.18,574.91 378.38,574.77 378.30,571.27 376.06,570.89 375.26,570.36 374.68,569.61 374.30,568.63 374.14,567.44 368.15,567.68 367.79,569.90 367.27,570.70 366.51,571.29 365.53,571.68 364.31,571.87 364.52,575.36 366.70,575.67 367.47,576.17 368.01,576.90 368.34,577.86">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="1"/>
        <request index="2" response="0100000" foes="0100010" cont="0"/>
        <request index="3" response="1100000" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000001" cont="0"/>
        <request index="5" response="0000010" foes="0001111" cont="0"/>
        <request index="6" response="0000010" foes="0001011" cont="0"/>
    </junction>
    <junction id="J20" type="priority" x="569.97" y="256.58" incLanes="J30_J20_0 J30_J20_1 S2_J20_0 J10_J20_0 J10_J20_1 J21_J20_0" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_14_0 :J20_4_0 :J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_15_0 :J20_11_0 :J20_12_0 :J20_13_0" shape="578.86,262.29 576.72,248.45 574.53,248.35 573.76,247.91 573.21,247.22 572.88,246.27 572.77,245.06 567.17,245.06 566.73,247.24 566.18,247.95 565.41,248.40 564.42,248.59 563.21,248.53 561.21,262.39 563.52,263.17 564.24,263.83 564.67,264.68 564.80,265.70 564.64,266.91 570.09,268.20 571.56,265.44 572.84,264.36 574.49,263.47 576.49,262.78">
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
    <junction id="J21" type="priority" x="537.24" y="394.26" incLanes="J22_J21_0 J20_J21_0 J11_J21_0" intLanes=":J21_0_0 :J21_1_0 :J21_2_0 :J21_3_0 :J21_4_0 :J21_5_0 :J21_6_0" shape="535.05,398.67 540.60,397.86 540.87,395.58 541.50,394.72 542.46,394.03 543.76,393.53 545.38,393.21 544.97,390.04 542.87,389.89 542.22,389.45 541.85,388.76 541.75,387.83 541.93,386.66 536.48,385.36 535.15,388.70 534.19,389.91 533.04,390.83 531.69,391.45 530.15,391.76 530.47,394.95 532.75,395.18 533.61,395.68 534.28,396.42 534.76,397.42">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="0"/>
        <request index="2" response="0100000" foes="0100010" cont="0"/>
        <request index="3" response="1100000" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000001" cont="0"/>
        <request index="5" response="0000000" foes="0001111" cont="0"/>
        <request index="6" response="0000000" foes="0001011" cont="0"/>
    </junction>
    <junction id="J22" type="priority_stop" x="562.95" y="570.16" incLanes="N2_J22_0 J21_J22_0 J12_J22_0" intLanes=":J22_0_0 :J22_1_0 :J22_2_0 :J22_3_0 :J22_4_0 :J22_5_0 :J22_6_0" shape="560.15,574.92 565.75,574.92 566.18,572.82 566.71,572.19 567.47,571.84 568.43,571.76 569.61,571.97 570.53,568.60 567.56,567.23 566.45,566.24 565.58,565.03 564.96,563.61 564.58,561.97 559.04,562.78 558.92,564.99 558.48,565.78 557.78,566.35 556.83,566.70 555.62,566.84 555.71,570.34 558.18,570.80 559.04,571.43 559.66,572.33 560.03,573.49">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="0"/>
        <request index="2" response="0100000" foes="0100010" cont="0"/>
        <request index="3" response="1100000" foes="1100010" cont="0"/>
        <request index="4" response="0000000" foes="0000001" cont="0"/>
        <request index="5" response="0000000" foes="0001111" cont="0"/>
        <request index="6" response="0000000" foes="0001011" cont="0"/>
    </junction>
    <junction id="J30" type="traffic_light" x="734.50" y="231.15" incLanes="E0_J30_0 E0_J30_1 S3_J30_0 J20_J30_0 J20_J30_1 J31_J30_0" intLanes=":J30_0_0 :J30_1_0 :J30_1_1 :J30_14_0 :J30_4_0 :J30_5_0 :J30_15_0 :J30_7_0 :J30_8_0 :J30_8_1 :J30_16_0 :J30_11_0 :J30_12_0 :J30_17_0" shape="741.30,238.15 741.30,224.15 739.08,223.71 738.30,223.15 737.74,222.37 737.41,221.37 737.30,220.15 731.70,220.15 730.93,222.69 729.96,223.68 728.60,224.50 726.86,225.13 724.73,225.58 726.87,239.41 729.01,239.51 729.72,239.95 730.18,240.64 730.40,241.58 730.37,242.78 735.94,243.40 736.80,240.48 737.57,239.46 738.58,238.73 739.83,238.30">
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
    <junction id="J31" type="traffic_light" x="718.77" y="370.85" incLanes="J30_J31_0 J21_J31_0 J32_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_2_0 :J31_3_0 :J31_4_0 :J31_5_0 :J31_7_0" shape="725.95,370.85 725.95,367.65 723.78,367.21 723.06,366.66 722.59,365.88 722.37,364.89 722.40,363.68 716.83,363.05 716.00,365.84 715.24,366.87 714.25,367.67 713.03,368.23 711.58,368.55 711.99,371.72 714.18,371.88 714.94,372.34 715.47,373.05 715.77,374.00 715.85,375.21 721.45,375.37 722.00,372.86 722.63,371.98 723.50,371.35 724.61,370.98">
        <request index="0" response="0001000" foes="1001000" cont="0"/>
        <request index="1" response="0011000" foes="1011000" cont="0"/>
        <request index="2" response="0000000" foes="0100000" cont="0"/>
        <request index="3" response="1000000" foes="1100011" cont="0"/>
        <request index="4" response="1000000" foes="1100010" cont="0"/>
        <request index="5" response="0011100" foes="0011100" cont="0"/>
        <request index="6" response="0011011" foes="0011011" cont="1"/>
    </junction>
    <junction id="J32" type="allway_stop" x="712.14" y="610.82" incLanes="N3_J32_0 J31_J32_0 J22_J32_0" intLanes=":J32_0_0 :J32_1_0 :J32_2_0 :J32_3_0 :J32_4_0 :J32_5_0 :J32_6_0" shape="709.34,614.82 714.94,614.82 715.40,612.60 715.96,611.82 716.76,611.26 717.79,610.93 719.04,610.82 719.04,607.32 716.83,606.80 716.07,606.14 715.54,605.23 715.24,604.05 715.17,602.62 709.57,602.46 709.08,604.57 708.52,605.20 707.76,605.55 706.78,605.62 705.60,605.41 704.68,608.79 707.27,610.02 708.17,610.93 708.82,612.03 709.21,613.33">
        <request index="0" response="1110000" foes="1110000" cont="0"/>
        <request index="1" response="1101100" foes="1101100" cont="0"/>
        <request index="2" response="0100010" foes="0100010" cont="0"/>
        <request index="3" response="1100010" foes="1100010" cont="0"/>
        <request index="4" response="0000001" foes="0000001" cont="0"/>
        <request index="5" response="0001111" foes="0001111" cont="0"/>
        <request index="6" response="0001011" foes="0001011" cont="0"/>
    </junction>
    <junction id="N0" type="dead_end" x="259.21" y="701.75" incLanes="J02_N0_0 J02_N0_1" intLanes="" shape="265.21,701.75 259.21,701.75"/>
    <junction id="N1" type="dead_end" x="371.45" y="694.94" incLanes="J12_N1_0" intLanes="" shape="371.45,694.94 374.45,694.94 371.45,694.94"/>
    <junction id="N2" type="dead_end" x="562.95" y="690.16" incLanes="J22_N2_0" intLanes="" shape="562.95,690.16 565.75,690.16 562.95,690.16"/>
    <junction id="N3" type="dead_end" x="712.14" y="730.82" incLanes="J32_N3_0" intLanes="" shape="712.14,730.82 714.94,730.82 712.14,730.82"/>
    <junction id="S0" type="dead_end" x="237.79" y="141.70" incLanes="" intLanes="" shape="237.79,141.70 243.79,141.70"/>
    <junction id="S1" type="dead_end" x="392.42" y="110.92" incLanes="J10_S1_0" intLanes="" shape="392.42,110.92 389.42,110.92 392.42,110.92"/>
    <junction id="S2" type="dead_end" x="569.97" y="136.58" incLanes="J20_S2_0" intLanes="" shape="569.97,136.58 567.17,136.58 569.97,136.58"/>
    <junction id="S3" type="dead_end" x="734.50" y="111.15" incLanes="J30_S3_0" intLanes="" shape="734.50,111.15 731.70,111.15 734.50,111.15"/>
    <junction id="W0" type="dead_end" x="117.79" y="261.70" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="117.79,261.70 117.79,268.70 117.79,261.70"/>
    <junction id="W1" type="dead_end" x="137.92" y="381.84" incLanes="" intLanes="" shape="137.92,381.84 137.92,378.64"/>
    <junction id="W2" type="dead_end" x="139.21" y="581.75" incLanes="" intLanes="" shape="139.21,581.75 139.21,578.25"/>

    <junction id=":J10_14_0" type="internal" x="393.13" y="225.96" incLanes=":J10_6_0 J11_J10_0" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_8_0 :J10_8_1 :J10_10_0 :J10_11_0 :J10_12_0"/>
    <junction id=":J10_15_0" type="internal" x="390.28" y="237.94" incLanes=":J10_13_0 S1_J10_0" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_4_0 :J10_5_0 :J10_8_0 :J10_8_1 :J10_10_0"/>
    <junction id=":J11_7_0" type="internal" x="363.85" y="413.25" incLanes=":J11_1_0 J10_J11_0" intLanes=":J11_2_0 :J11_3_0 :J11_5_0 :J11_6_0"/>
    <junction id=":J12_7_0" type="internal" x="370.45" y="576.60" incLanes=":J12_1_0 J11_J12_0" intLanes=":J12_2_0 :J12_3_0 :J12_5_0 :J12_6_0"/>
    <junction id=":J20_14_0" type="internal" x="573.91" y="256.90" incLanes=":J20_3_0 J10_J20_0 J10_J20_1" intLanes=":J20_5_0 :J20_6_0 :J20_7_0 :J20_8_0 :J20_8_1 :J20_12_0 :J20_13_0"/>
    <junction id=":J20_15_0" type="internal" x="566.20" y="255.06" incLanes=":J20_10_0 J30_J20_0 J30_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_5_0 :J20_6_0 :J20_12_0 :J20_13_0"/>
    <junction id=":J30_14_0" type="internal" x="737.81" y="232.13" incLanes=":J30_3_0 J20_J30_0 J20_J30_1" intLanes=":J30_5_0 :J30_6_0 :J30_7_0 :J30_8_0 :J30_8_1 :J30_12_0 :J30_13_0"/>
    <junction id=":J30_15_0" type="internal" x="735.29" y="225.74" incLanes=":J30_6_0 J31_J30_0" intLanes=":J30_1_0 :J30_1_1 :J30_3_0 :J30_8_0 :J30_8_1 :J30_10_0 :J30_11_0 :J30_12_0"/>
    <junction id=":J30_16_0" type="internal" x="729.88" y="230.92" incLanes=":J30_10_0 E0_J30_0 E0_J30_1" intLanes=":J30_0_0 :J30_1_0 :J30_1_1 :J30_5_0 :J30_6_0 :J30_12_0 :J30_13_0"/>
    <junction id=":J30_17_0" type="internal" x="732.69" y="238.23" incLanes=":J30_13_0 S3_J30_0" intLanes=":J30_1_0 :J30_1_1 :J30_3_0 :J30_4_0 :J30_5_0 :J30_8_0 :J30_8_1 :J30_10_0"/>
    <junction id=":J31_7_0" type="internal" x="717.85" y="372.62" incLanes=":J31_6_0 J30_J31_0" intLanes=":J31_0_0 :J31_1_0 :J31_3_0 :J31_4_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_0_0" tl="J30" linkIndex="0" dir="r" state="o"/>
    <connection from="E0_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_1_0" tl="J30" linkIndex="1" dir="s" state="o"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_1_1" tl="J30" linkIndex="2" dir="s" state="o"/>
    <connection from="E0_J30" to="J30_S3" fromLane="1" toLane="0" via=":J30_3_0" tl="J30" linkIndex="3" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_0_0" dir="r" state="m"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_1_0" dir="s" state="m"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_1_1" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_7_0" dir="r" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_8_0" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_8_1" dir="s" state="m"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="0" via=":J10_10_0" dir="l" state="m"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_0_0" dir="r" state="w"/>
    <connection from="J01_J02" to="J02_N0" fromLane="0" toLane="0" via=":J02_1_0" dir="s" state="w"/>
    <connection from="J01_J02" to="J02_N0" fromLane="1" toLane="1" via=":J02_1_1" dir="s" state="w"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_4_0" tl="J11" linkIndex="4" dir="r" state="O"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_5_0" tl="J11" linkIndex="5" dir="s" state="O"/>
    <connection from="J01_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_6_0" tl="J11" linkIndex="6" dir="l" state="O"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_4_0" tl="J12" linkIndex="4" dir="r" state="O"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_5_0" tl="J12" linkIndex="5" dir="s" state="O"/>
    <connection from="J02_J12" to="J12_N1" fromLane="0" toLane="0" via=":J12_6_0" tl="J12" linkIndex="6" dir="l" state="O"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_0_0" dir="r" state="w"/>
    <connection from="J10_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_1_0" dir="s" state="w"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_1_1" dir="s" state="w"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_2_0" tl="J11" linkIndex="2" dir="r" state="o"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_3_0" tl="J11" linkIndex="3" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_7_0" dir="r" state="M"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_8_0" dir="s" state="M"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_8_1" dir="s" state="M"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="0" via=":J20_10_0" dir="l" state="m"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_11_0" dir="r" state="M"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_12_0" dir="s" state="M"/>
    <connection from="J11_J10" to="J10_J20" fromLane="0" toLane="1" via=":J10_13_0" dir="l" state="m"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_2_0" tl="J12" linkIndex="2" dir="r" state="o"/>
    <connection from="J11_J12" to="J12_N1" fromLane="0" toLane="0" via=":J12_3_0" tl="J12" linkIndex="3" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_4_0" dir="r" state="M"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_5_0" dir="s" state="M"/>
    <connection from="J11_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_6_0" dir="l" state="M"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_0_0" tl="J11" linkIndex="0" dir="s" state="o"/>
    <connection from="J12_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_1_0" tl="J11" linkIndex="1" dir="l" state="o"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_4_0" dir="r" state="M"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_5_0" dir="s" state="M"/>
    <connection from="J12_J22" to="J22_N2" fromLane="0" toLane="0" via=":J22_6_0" dir="l" state="M"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_0_0" dir="r" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_1_0" dir="s" state="m"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_1_1" dir="s" state="m"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="0" via=":J10_3_0" dir="l" state="m"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_2_0" dir="r" state="m"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_3_0" dir="s" state="m"/>
    <connection from="J20_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_7_0" tl="J30" linkIndex="7" dir="r" state="o"/>
    <connection from="J20_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_8_0" tl="J30" linkIndex="8" dir="s" state="o"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_8_1" tl="J30" linkIndex="9" dir="s" state="o"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="0" via=":J30_10_0" tl="J30" linkIndex="10" dir="l" state="o"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_11_0" dir="r" state="m"/>
    <connection from="J21_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_12_0" dir="s" state="m"/>
    <connection from="J21_J20" to="J20_J30" fromLane="0" toLane="1" via=":J20_13_0" dir="l" state="m"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_2_0" dir="r" state="s"/>
    <connection from="J21_J22" to="J22_N2" fromLane="0" toLane="0" via=":J22_3_0" dir="s" state="s"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_2_0" tl="J31" linkIndex="2" dir="r" state="O"/>
    <connection from="J21_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_3_0" tl="J31" linkIndex="3" dir="s" state="O"/>
    <connection from="J21_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_4_0" tl="J31" linkIndex="4" dir="l" state="O"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_0_0" dir="s" state="m"/>
    <connection from="J22_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_1_0" dir="l" state="m"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_4_0" dir="r" state="w"/>
    <connection from="J22_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_5_0" dir="s" state="w"/>
    <connection from="J22_J32" to="J32_N3" fromLane="0" toLane="0" via=":J32_6_0" dir="l" state="w"/>
    <connection from="J30_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_0_0" dir="r" state="M"/>
    <connection from="J30_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_1_0" dir="s" state="M"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_1_1" dir="s" state="M"/>
    <connection from="J30_J20" to="J20_S2" fromLane="1" toLane="0" via=":J20_3_0" dir="l" state="m"/>
    <connection from="J30_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_0_0" tl="J31" linkIndex="0" dir="r" state="o"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_1_0" tl="J31" linkIndex="1" dir="s" state="o"/>
    <connection from="J31_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_11_0" tl="J30" linkIndex="11" dir="r" state="O"/>
    <connection from="J31_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_12_0" tl="J30" linkIndex="12" dir="s" state="O"/>
    <connection from="J31_J30" to="J30_E0" fromLane="0" toLane="1" via=":J30_13_0" tl="J30" linkIndex="13" dir="l" state="o"/>
    <connection from="J31_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_2_0" dir="r" state="w"/>
    <connection from="J31_J32" to="J32_N3" fromLane="0" toLane="0" via=":J32_3_0" dir="s" state="w"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_5_0" tl="J31" linkIndex="5" dir="s" state="o"/>
    <connection from="J32_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_6_0" tl="J31" linkIndex="6" dir="l" state="o"/>
    <connection from="N1_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_0_0" tl="J12" linkIndex="0" dir="s" state="o"/>
    <connection from="N1_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_1_0" tl="J12" linkIndex="1" dir="l" state="o"/>
    <connection from="N2_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_0_0" dir="s" state="s"/>
    <connection from="N2_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_1_0" dir="l" state="s"/>
    <connection from="N3_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_0_0" dir="s" state="w"/>
    <connection from="N3_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_1_0" dir="l" state="w"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_3_0" dir="r" state="w"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_4_0" dir="s" state="w"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_4_1" dir="s" state="w"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_6_0" dir="l" state="w"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_4_0" dir="r" state="M"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_5_0" dir="s" state="M"/>
    <connection from="S1_J10" to="J10_J00" fromLane="0" toLane="1" via=":J10_6_0" dir="l" state="m"/>
    <connection from="S2_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_4_0" dir="r" state="m"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_5_0" dir="s" state="m"/>
    <connection from="S2_J20" to="J20_J10" fromLane="0" toLane="1" via=":J20_6_0" dir="l" state="m"/>
    <connection from="S3_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_4_0" tl="J30" linkIndex="4" dir="r" state="O"/>
    <connection from="S3_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_5_0" tl="J30" linkIndex="5" dir="s" state="O"/>
    <connection from="S3_J30" to="J30_J20" fromLane="0" toLane="1" via=":J30_6_0" tl="J30" linkIndex="6" dir="l" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_7_0" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_7_1" dir="s" state="w"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_9_0" dir="l" state="w"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_3_0" dir="s" state="M"/>
    <connection from="W1_J01" to="J01_J02" fromLane="0" toLane="1" via=":J01_4_0" dir="l" state="M"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_3_0" dir="s" state="w"/>
    <connection from="W2_J02" to="J02_N0" fromLane="0" toLane="1" via=":J02_4_0" dir="l" state="w"/>

    <connection from=":J00_0" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_1" to="J00_W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_3" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_4" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_4" to="J00_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_6" to="J00_W0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_7" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_7" to="J00_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_9" to="J00_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_1" to="J02_N0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_3" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_4" to="J02_N0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_1" to="J10_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_3" to="J10_S1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_4" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_5" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_6" to="J10_J00" fromLane="0" toLane="1" via=":J10_14_0" dir="l" state="m"/>
    <connection from=":J10_14" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_7" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_8" to="J10_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_10" to="J10_J11" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J10_11" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_12" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="1" via=":J10_15_0" dir="l" state="m"/>
    <connection from=":J10_15" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_1" to="J11_J21" fromLane="0" toLane="0" via=":J11_7_0" dir="l" state="m"/>
    <connection from=":J11_7" to="J11_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J11_2" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_3" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_4" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_5" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_6" to="J11_J12" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_1" to="J12_J22" fromLane="0" toLane="0" via=":J12_7_0" dir="l" state="m"/>
    <connection from=":J12_7" to="J12_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J12_2" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_3" to="J12_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_4" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_5" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_6" to="J12_N1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_1" to="J20_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_S2" fromLane="0" toLane="0" via=":J20_14_0" dir="l" state="m"/>
    <connection from=":J20_14" to="J20_S2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_4" to="J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_5" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_6" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_10" to="J20_J21" fromLane="0" toLane="0" via=":J20_15_0" dir="l" state="m"/>
    <connection from=":J20_15" to="J20_J21" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J20_11" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_12" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_1" to="J21_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J21_2" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_3" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_4" to="J21_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_5" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_6" to="J21_J22" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_0" to="J22_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_1" to="J22_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J22_2" to="J22_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_3" to="J22_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_4" to="J22_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J22_5" to="J22_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J22_6" to="J22_N2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_1" to="J30_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_3" to="J30_S3" fromLane="0" toLane="0" via=":J30_14_0" dir="l" state="m"/>
    <connection from=":J30_14" to="J30_S3" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_4" to="J30_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_5" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_6" to="J30_J20" fromLane="0" toLane="1" via=":J30_15_0" dir="l" state="m"/>
    <connection from=":J30_15" to="J30_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_7" to="J30_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_8" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_8" to="J30_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_10" to="J30_J31" fromLane="0" toLane="0" via=":J30_16_0" dir="l" state="m"/>
    <connection from=":J30_16" to="J30_J31" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J30_11" to="J30_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_12" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_13" to="J30_E0" fromLane="0" toLane="1" via=":J30_17_0" dir="l" state="m"/>
    <connection from=":J30_17" to="J30_E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_0" to="J31_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_1" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_2" to="J31_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_3" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_4" to="J31_J32" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J31_5" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_6" to="J31_E1" fromLane="0" toLane="0" via=":J31_7_0" dir="l" state="m"/>
    <connection from=":J31_7" to="J31_E1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_1" to="J32_E2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":J32_2" to="J32_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_3" to="J32_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_4" to="J32_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_5" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_6" to="J32_N3" fromLane="0" toLane="0" dir="l" state="M"/>

</net>
