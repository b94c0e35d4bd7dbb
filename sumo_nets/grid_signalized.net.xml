<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=3c137af270bda000bb471ca8059b6265e284ab759c4658e17f37a90f0bbc4465 netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds tls.green.time 30 tls.allred.time 2
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="20.00,20.00,920.00,920.00" origBoundary="20.00,20.00,920.00,920.00" projParameter="!"/>

    <edge id=":J00_0" function="internal">
        <lane id=":J00_0_0" index="0" speed="6.51" length="9.03" shape="195.20,210.40 194.85,207.95 193.80,206.20 192.05,205.15 189.60,204.80"/>
    </edge>
    <edge id=":J00_1" function="internal">
        <lane id=":J00_1_0" index="0" speed="13.89" length="20.80" shape="195.20,210.40 195.20,189.60"/>
        <lane id=":J00_1_1" index="1" speed="13.89" length="20.80" shape="198.40,210.40 198.40,189.60"/>
    </edge>
    <edge id=":J00_3" function="internal">
        <lane id=":J00_3_0" index="0" speed="9.26" length="5.01" shape="198.40,210.40 199.11,205.44"/>
    </edge>
    <edge id=":J00_16" function="internal">
        <lane id=":J00_16_0" index="0" speed="9.26" length="14.34" shape="199.11,205.44 199.15,205.15 201.40,201.40 205.15,199.15 210.40,198.40"/>
    </edge>
    <edge id=":J00_4" function="internal">
        <lane id=":J00_4_0" index="0" speed="6.51" length="9.03" shape="210.40,204.80 207.95,205.15 206.20,206.20 205.15,207.95 204.80,210.40"/>
    </edge>
    <edge id=":J00_5" function="internal">
        <lane id=":J00_5_0" index="0" speed="13.89" length="20.80" shape="210.40,204.80 189.60,204.80"/>
        <lane id=":J00_5_1" index="1" speed="13.89" length="20.80" shape="210.40,201.60 189.60,201.60"/>
    </edge>
    <edge id=":J00_7" function="internal">
        <lane id=":J00_7_0" index="0" speed="9.26" length="5.01" shape="210.40,201.60 205.44,200.89"/>
    </edge>
    <edge id=":J00_17" function="internal">
        <lane id=":J00_17_0" index="0" speed="9.26" length="14.34" shape="205.44,200.89 205.15,200.85 201.40,198.60 199.15,194.85 198.40,189.60"/>
    </edge>
    <edge id=":J00_8" function="internal">
        <lane id=":J00_8_0" index="0" speed="6.51" length="9.03" shape="204.80,189.60 205.15,192.05 206.20,193.80 207.95,194.85 210.40,195.20"/>
    </edge>
    <edge id=":J00_9" function="internal">
        <lane id=":J00_9_0" index="0" speed="13.89" length="20.80" shape="204.80,189.60 204.80,210.40"/>
        <lane id=":J00_9_1" index="1" speed="13.89" length="20.80" shape="201.60,189.60 201.60,210.40"/>
    </edge>
    <edge id=":J00_11" function="internal">
        <lane id=":J00_11_0" index="0" speed="9.26" length="5.01" shape="201.60,189.60 200.89,194.56"/>
    </edge>
    <edge id=":J00_18" function="internal">
        <lane id=":J00_18_0" index="0" speed="9.26" length="14.34" shape="200.89,194.56 200.85,194.85 198.60,198.60 194.85,200.85 189.60,201.60"/>
    </edge>
    <edge id=":J00_12" function="internal">
        <lane id=":J00_12_0" index="0" speed="6.51" length="9.03" shape="189.60,195.20 192.05,194.85 193.80,193.80 194.85,192.05 195.20,189.60"/>
    </edge>
    <edge id=":J00_13" function="internal">
        <lane id=":J00_13_0" index="0" speed="13.89" length="20.80" shape="189.60,195.20 210.40,195.20"/>
        <lane id=":J00_13_1" index="1" speed="13.89" length="20.80" shape="189.60,198.40 210.40,198.40"/>
    </edge>
    <edge id=":J00_15" function="internal">
        <lane id=":J00_15_0" index="0" speed="9.26" length="5.01" shape="189.60,198.40 194.56,199.11"/>
    </edge>
    <edge id=":J00_19" function="internal">
        <lane id=":J00_19_0" index="0" speed="9.26" length="14.34" shape="194.56,199.11 194.85,199.15 198.60,201.40 200.85,205.15 201.60,210.40"/>
    </edge>
    <edge id=":J01_0" function="internal">
        <lane id=":J01_0_0" index="0" speed="6.51" length="9.03" shape="195.20,390.40 194.85,387.95 193.80,386.20 192.05,385.15 189.60,384.80"/>
    </edge>
    <edge id=":J01_1" function="internal">
        <lane id=":J01_1_0" index="0" speed="13.89" length="20.80" shape="195.20,390.40 195.20,369.60"/>
        <lane id=":J01_1_1" index="1" speed="13.89" length="20.80" shape="198.40,390.40 198.40,369.60"/>
    </edge>
    <edge id=":J01_3" function="internal">
        <lane id=":J01_3_0" index="0" speed="9.26" length="5.01" shape="198.40,390.40 199.11,385.44"/>
    </edge>
    <edge id=":J01_16" function="internal">
        <lane id=":J01_16_0" index="0" speed="9.26" length="14.34" shape="199.11,385.44 199.15,385.15 201.40,381.40 205.15,379.15 210.40,378.40"/>
    </edge>
    <edge id=":J01_4" function="internal">
        <lane id=":J01_4_0" index="0" speed="6.51" length="9.03" shape="210.40,384.80 207.95,385.15 206.20,386.20 205.15,387.95 204.80,390.40"/>
    </edge>
    <edge id=":J01_5" function="internal">
        <lane id=":J01_5_0" index="0" speed="13.89" length="20.80" shape="210.40,384.80 189.60,384.80"/>
        <lane id=":J01_5_1" index="1" speed="13.89" length="20.80" shape="210.40,381.60 189.60,381.60"/>
    </edge>
    <edge id=":J01_7" function="internal">
        <lane id=":J01_7_0" index="0" speed="9.26" length="5.01" shape="210.40,381.60 205.44,380.89"/>
    </edge>
    <edge id=":J01_17" function="internal">
        <lane id=":J01_17_0" index="0" speed="9.26" length="14.34" shape="205.44,380.89 205.15,380.85 201.40,378.60 199.15,374.85 198.40,369.60"/>
    </edge>
    <edge id=":J01_8" function="internal">
        <lane id=":J01_8_0" index="0" speed="6.51" length="9.03" shape="204.80,369.60 205.15,372.05 206.20,373.80 207.95,374.85 210.40,375.20"/>
    </edge>
    <edge id=":J01_9" function="internal">
        <lane id=":J01_9_0" index="0" speed="13.89" length="20.80" shape="204.80,369.60 204.80,390.40"/>
        <lane id=":J01_9_1" index="1" speed="13.89" length="20.80" shape="201.60,369.60 201.60,390.40"/>
    </edge>
    <edge id=":J01_11" function="internal">
        <lane id=":J01_11_0" index="0" speed="9.26" length="5.01" shape="201.60,369.60 200.89,374.56"/>
    </edge>
    <edge id=":J01_18" function="internal">
        <lane id=":J01_18_0" index="0" speed="9.26" length="14.34" shape="200.89,374.56 200.85,374.85 198.60,378.60 194.85,380.85 189.60,381.60"/>
    </edge>
    <edge id=":J01_12" function="internal">
        <lane id=":J01_12_0" index="0" speed="6.51" length="9.03" shape="189.60,375.20 192.05,374.85 193.80,373.80 194.85,372.05 195.20,369.60"/>
    </edge>
    <edge id=":J01_13" function="internal">
        <lane id=":J01_13_0" index="0" speed="13.89" length="20.80" shape="189.60,375.20 210.40,375.20"/>
        <lane id=":J01_13_1" index="1" speed="13.89" length="20.80" shape="189.60,378.40 210.40,378.40"/>
    </edge>
    <edge id=":J01_15" function="internal">
        <lane id=":J01_15_0" index="0" speed="9.26" length="5.01" shape="189.60,378.40 194.56,379.11"/>
    </edge>
    <edge id=":J01_19" function="internal">
        <lane id=":J01_19_0" index="0" speed="9.26" length="14.34" shape="194.56,379.11 194.85,379.15 198.60,381.40 200.85,385.15 201.60,390.40"/>
    </edge>
    <edge id=":J02_0" function="internal">
        <lane id=":J02_0_0" index="0" speed="6.51" length="9.03" shape="195.20,570.40 194.85,567.95 193.80,566.20 192.05,565.15 189.60,564.80"/>
    </edge>
    <edge id=":J02_1" function="internal">
        <lane id=":J02_1_0" index="0" speed="13.89" length="20.80" shape="195.20,570.40 195.20,549.60"/>
        <lane id=":J02_1_1" index="1" speed="13.89" length="20.80" shape="198.40,570.40 198.40,549.60"/>
    </edge>
    <edge id=":J02_3" function="internal">
        <lane id=":J02_3_0" index="0" speed="9.26" length="5.01" shape="198.40,570.40 199.11,565.44"/>
    </edge>
    <edge id=":J02_16" function="internal">
        <lane id=":J02_16_0" index="0" speed="9.26" length="14.34" shape="199.11,565.44 199.15,565.15 201.40,561.40 205.15,559.15 210.40,558.40"/>
    </edge>
    <edge id=":J02_4" function="internal">
        <lane id=":J02_4_0" index="0" speed="6.51" length="9.03" shape="210.40,564.80 207.95,565.15 206.20,566.20 205.15,567.95 204.80,570.40"/>
    </edge>
    <edge id=":J02_5" function="internal">
        <lane id=":J02_5_0" index="0" speed="13.89" length="20.80" shape="210.40,564.80 189.60,564.80"/>
        <lane id=":J02_5_1" index="1" speed="13.89" length="20.80" shape="210.40,561.60 189.60,561.60"/>
    </edge>
    <edge id=":J02_7" function="internal">
        <lane id=":J02_7_0" index="0" speed="9.26" length="5.01" shape="210.40,561.60 205.44,560.89"/>
    </edge>
    <edge id=":J02_17" function="internal">
        <lane id=":J02_17_0" index="0" speed="9.26" length="14.34" shape="205.44,560.89 205.15,560.85 201.40,558.60 199.15,554.85 198.40,549.60"/>
    </edge>
    <edge id=":J02_8" function="internal">
        <lane id=":J02_8_0" index="0" speed="6.51" length="9.03" shape="204.80,549.60 205.15,552.05 206.20,553.80 207.95,554.85 210.40,555.20"/>
    </edge>
    <edge id=":J02_9" function="internal">
        <lane id=":J02_9_0" index="0" speed="13.89" length="20.80" shape="204.80,549.60 204.80,570.40"/>
        <lane id=":J02_9_1" index="1" speed="13.89" length="20.80" shape="201.60,549.60 201.60,570.40"/>
    </edge>
    <edge id=":J02_11" function="internal">
        <lane id=":J02_11_0" index="0" speed="9.26" length="5.01" shape="201.60,549.60 200.89,554.56"/>
    </edge>
    <edge id=":J02_18" function="internal">
        <lane id=":J02_18_0" index="0" speed="9.26" length="14.34" shape="200.89,554.56 200.85,554.85 198.60,558.60 194.85,560.85 189.60,561.60"/>
    </edge>
    <edge id=":J02_12" function="internal">
        <lane id=":J02_12_0" index="0" speed="6.51" length="9.03" shape="189.60,555.20 192.05,554.85 193.80,553.80 194.85,552.05 195.20,549.60"/>
    </edge>
    <edge id=":J02_13" function="internal">
        <lane id=":J02_13_0" index="0" speed="13.89" length="20.80" shape="189.60,555.20 210.40,555.20"/>
        <lane id=":J02_13_1" index="1" speed="13.89" length="20.80" shape="189.60,558.40 210.40,558.40"/>
    </edge>
    <edge id=":J02_15" function="internal">
        <lane id=":J02_15_0" index="0" speed="9.26" length="5.01" shape="189.60,558.40 194.56,559.11"/>
    </edge>
    <edge id=":J02_19" function="internal">
        <lane id=":J02_19_0" index="0" speed="9.26" length="14.34" shape="194.56,559.11 194.85,559.15 198.60,561.40 200.85,565.15 201.60,570.40"/>
    </edge>
    <edge id=":J03_0" function="internal">
        <lane id=":J03_0_0" index="0" speed="6.51" length="9.03" shape="195.20,750.40 194.85,747.95 193.80,746.20 192.05,745.15 189.60,744.80"/>
    </edge>
    <edge id=":J03_1" function="internal">
        <lane id=":J03_1_0" index="0" speed="13.89" length="20.80" shape="195.20,750.40 195.20,729.60"/>
        <lane id=":J03_1_1" index="1" speed="13.89" length="20.80" shape="198.40,750.40 198.40,729.60"/>
    </edge>
    <edge id=":J03_3" function="internal">
        <lane id=":J03_3_0" index="0" speed="9.26" length="5.01" shape="198.40,750.40 199.11,745.44"/>
    </edge>
    <edge id=":J03_16" function="internal">
        <lane id=":J03_16_0" index="0" speed="9.26" length="14.34" shape="199.11,745.44 199.15,745.15 201.40,741.40 205.15,739.15 210.40,738.40"/>
    </edge>
    <edge id=":J03_4" function="internal">
        <lane id=":J03_4_0" index="0" speed="6.51" length="9.03" shape="210.40,744.80 207.95,745.15 206.20,746.20 205.15,747.95 204.80,750.40"/>
    </edge>
    <edge id=":J03_5" function="internal">
        <lane id=":J03_5_0" index="0" speed="13.89" length="20.80" shape="210.40,744.80 189.60,744.80"/>
        <lane id=":J03_5_1" index="1" speed="13.89" length="20.80" shape="210.40,741.60 189.60,741.60"/>
    </edge>
    <edge id=":J03_7" function="internal">
        <lane id=":J03_7_0" index="0" speed="9.26" length="5.01" shape="210.40,741.60 205.44,740.89"/>
    </edge>
    <edge id=":J03_17" function="internal">
        <lane id=":J03_17_0" index="0" speed="9.26" length="14.34" shape="205.44,740.89 205.15,740.85 201.40,738.60 199.15,734.85 198.40,729.60"/>
    </edge>
    <edge id=":J03_8" function="internal">
        <lane id=":J03_8_0" index="0" speed="6.51" length="9.03" shape="204.80,729.60 205.15,732.05 206.20,733.80 207.95,734.85 210.40,735.20"/>
    </edge>
    <edge id=":J03_9" function="internal">
        <lane id=":J03_9_0" index="0" speed="13.89" length="20.80" shape="204.80,729.60 204.80,750.40"/>
        <lane id=":J03_9_1" index="1" speed="13.89" length="20.80" shape="201.60,729.60 201.60,750.40"/>
    </edge>
    <edge id=":J03_11" function="internal">
        <lane id=":J03_11_0" index="0" speed="9.26" length="5.01" shape="201.60,729.60 200.89,734.56"/>
    </edge>
    <edge id=":J03_18" function="internal">
        <lane id=":J03_18_0" index="0" speed="9.26" length="14.34" shape="200.89,734.56 200.85,734.85 198.60,738.60 194.85,740.85 189.60,741.60"/>
    </edge>
    <edge id=":J03_12" function="internal">
        <lane id=":J03_12_0" index="0" speed="6.51" length="9.03" shape="189.60,735.20 192.05,734.85 193.80,733.80 194.85,732.05 195.20,729.60"/>
    </edge>
    <edge id=":J03_13" function="internal">
        <lane id=":J03_13_0" index="0" speed="13.89" length="20.80" shape="189.60,735.20 210.40,735.20"/>
        <lane id=":J03_13_1" index="1" speed="13.89" length="20.80" shape="189.60,738.40 210.40,738.40"/>
    </edge>
    <edge id=":J03_15" function="internal">
        <lane id=":J03_15_0" index="0" speed="9.26" length="5.01" shape="189.60,738.40 194.56,739.11"/>
    </edge>
    <edge id=":J03_19" function="internal">
        <lane id=":J03_19_0" index="0" speed="9.26" length="14.34" shape="194.56,739.11 194.85,739.15 198.60,741.40 200.85,745.15 201.60,750.40"/>
    </edge>
    <edge id=":J10_0" function="internal">
        <lane id=":J10_0_0" index="0" speed="6.51" length="9.03" shape="375.20,210.40 374.85,207.95 373.80,206.20 372.05,205.15 369.60,204.80"/>
    </edge>
    <edge id=":J10_1" function="internal">
        <lane id=":J10_1_0" index="0" speed="13.89" length="20.80" shape="375.20,210.40 375.20,189.60"/>
        <lane id=":J10_1_1" index="1" speed="13.89" length="20.80" shape="378.40,210.40 378.40,189.60"/>
    </edge>
    <edge id=":J10_3" function="internal">
        <lane id=":J10_3_0" index="0" speed="9.26" length="5.01" shape="378.40,210.40 379.11,205.44"/>
    </edge>
    <edge id=":J10_16" function="internal">
        <lane id=":J10_16_0" index="0" speed="9.26" length="14.34" shape="379.11,205.44 379.15,205.15 381.40,201.40 385.15,199.15 390.40,198.40"/>
    </edge>
    <edge id=":J10_4" function="internal">
        <lane id=":J10_4_0" index="0" speed="6.51" length="9.03" shape="390.40,204.80 387.95,205.15 386.20,206.20 385.15,207.95 384.80,210.40"/>
    </edge>
    <edge id=":J10_5" function="internal">
        <lane id=":J10_5_0" index="0" speed="13.89" length="20.80" shape="390.40,204.80 369.60,204.80"/>
        <lane id=":J10_5_1" index="1" speed="13.89" length="20.80" shape="390.40,201.60 369.60,201.60"/>
    </edge>
    <edge id=":J10_7" function="internal">
        <lane id=":J10_7_0" index="0" speed="9.26" length="5.01" shape="390.40,201.60 385.44,200.89"/>
    </edge>
    <edge id=":J10_17" function="internal">
        <lane id=":J10_17_0" index="0" speed="9.26" length="14.34" shape="385.44,200.89 385.15,200.85 381.40,198.60 379.15,194.85 378.40,189.60"/>
    </edge>
    <edge id=":J10_8" function="internal">
        <lane id=":J10_8_0" index="0" speed="6.51" length="9.03" shape="384.80,189.60 385.15,192.05 386.20,193.80 387.95,194.85 390.40,195.20"/>
    </edge>
    <edge id=":J10_9" function="internal">
        <lane id=":J10_9_0" index="0" speed="13.89" length="20.80" shape="384.80,189.60 384.80,210.40"/>
        <lane id=":J10_9_1" index="1" speed="13.89" length="20.80" shape="381.60,189.60 381.60,210.40"/>
    </edge>
    <edge id=":J10_11" function="internal">
        <lane id=":J10_11_0" index="0" speed="9.26" length="5.01" shape="381.60,189.60 380.89,194.56"/>
    </edge>
    <edge id=":J10_18" function="internal">
        <lane id=":J10_18_0" index="0" speed="9.26" length="14.34" shape="380.89,194.56 380.85,194.85 378.60,198.60 374.85,200.85 369.60,201.60"/>
    </edge>
    <edge id=":J10_12" function="internal">
        <lane id=":J10_12_0" index="0" speed="6.51" length="9.03" shape="369.60,195.20 372.05,194.85 373.80,193.80 374.85,192.05 375.20,189.60"/>
    </edge>
    <edge id=":J10_13" function="internal">
        <lane id=":J10_13_0" index="0" speed="13.89" length="20.80" shape="369.60,195.20 390.40,195.20"/>
        <lane id=":J10_13_1" index="1" speed="13.89" length="20.80" shape="369.60,198.40 390.40,198.40"/>
    </edge>
    <edge id=":J10_15" function="internal">
        <lane id=":J10_15_0" index="0" speed="9.26" length="5.01" shape="369.60,198.40 374.56,199.11"/>
    </edge>
    <edge id=":J10_19" function="internal">
        <lane id=":J10_19_0" index="0" speed="9.26" length="14.34" shape="374.56,199.11 374.85,199.15 378.60,201.40 380.85,205.15 381.60,210.40"/>
    </edge>
    <edge id=":J11_0" function="internal">
        <lane id=":J11_0_0" index="0" speed="6.51" length="9.03" shape="375.20,390.40 374.85,387.95 373.80,386.20 372.05,385.15 369.60,384.80"/>
    </edge>
    <edge id=":J11_1" function="internal">
        <lane id=":J11_1_0" index="0" speed="13.89" length="20.80" shape="375.20,390.40 375.20,369.60"/>
        <lane id=":J11_1_1" index="1" speed="13.89" length="20.80" shape="378.40,390.40 378.40,369.60"/>
    </edge>
    <edge id=":J11_3" function="internal">
        <lane id=":J11_3_0" index="0" speed="9.26" length="5.01" shape="378.40,390.40 379.11,385.44"/>
    </edge>
    <edge id=":J11_16" function="internal">
        <lane id=":J11_16_0" index="0" speed="9.26" length="14.34" shape="379.11,385.44 379.15,385.15 381.40,381.40 385.15,379.15 390.40,378.40"/>
    </edge>
    <edge id=":J11_4" function="internal">
        <lane id=":J11_4_0" index="0" speed="6.51" length="9.03" shape="390.40,384.80 387.95,385.15 386.20,386.20 385.15,387.95 384.80,390.40"/>
    </edge>
    <edge id=":J11_5" function="internal">
        <lane id=":J11_5_0" index="0" speed="13.89" length="20.80" shape="390.40,384.80 369.60,384.80"/>
        <lane id=":J11_5_1" index="1" speed="13.89" length="20.80" shape="390.40,381.60 369.60,381.60"/>
    </edge>
    <edge id=":J11_7" function="internal">
        <lane id=":J11_7_0" index="0" speed="9.26" length="5.01" shape="390.40,381.60 385.44,380.89"/>
    </edge>
    <edge id=":J11_17" function="internal">
        <lane id=":J11_17_0" index="0" speed="9.26" length="14.34" shape="385.44,380.89 385.15,380.85 381.40,378.60 379.15,374.85 378.40,369.60"/>
    </edge>
    <edge id=":J11_8" function="internal">
        <lane id=":J11_8_0" index="0" speed="6.51" length="9.03" shape="384.80,369.60 385.15,372.05 386.20,373.80 387.95,374.85 390.40,375.20"/>
    </edge>
    <edge id=":J11_9" function="internal">
        <lane id=":J11_9_0" index="0" speed="13.89" length="20.80" shape="384.80,369.60 384.80,390.40"/>
        <lane id=":J11_9_1" index="1" speed="13.89" length="20.80" shape="381.60,369.60 381.60,390.40"/>
    </edge>
    <edge id=":J11_11" function="internal">
        <lane id=":J11_11_0" index="0" speed="9.26" length="5.01" shape="381.60,369.60 380.89,374.56"/>
    </edge>
    <edge id=":J11_18" function="internal">
        <lane id=":J11_18_0" index="0" speed="9.26" length="14.34" shape="380.89,374.56 380.85,374.85 378.60,378.60 374.85,380.85 369.60,381.60"/>
    </edge>
    <edge id=":J11_12" function="internal">
        <lane id=":J11_12_0" index="0" speed="6.51" length="9.03" shape="369.60,375.20 372.05,374.85 373.80,373.80 374.85,372.05 375.20,369.60"/>
    </edge>
    <edge id=":J11_13" function="internal">
        <lane id=":J11_13_0" index="0" speed="13.89" length="20.80" shape="369.60,375.20 390.40,375.20"/>
        <lane id=":J11_13_1" index="1" speed="13.89" length="20.80" shape="369.60,378.40 390.40,378.40"/>
    </edge>
    <edge id=":J11_15" function="internal">
        <lane id=":J11_15_0" index="0" speed="9.26" length="5.01" shape="369.60,378.40 374.56,379.11"/>
    </edge>
    <edge id=":J11_19" function="internal">
        <lane id=":J11_19_0" index="0" speed="9.26" length="14.34" shape="374.56,379.11 374.85,379.15 378.60,381.40 380.85,385.15 381.60,390.40"/>
    </edge>
    <edge id=":J12_0" function="internal">
        <lane id=":J12_0_0" index="0" speed="6.51" length="9.03" shape="375.20,570.40 374.85,567.95 373.80,566.20 372.05,565.15 369.60,564.80"/>
    </edge>
    <edge id=":J12_1" function="internal">
        <lane id=":J12_1_0" index="0" speed="13.89" length="20.80" shape="375.20,570.40 375.20,549.60"/>
        <lane id=":J12_1_1" index="1" speed="13.89" length="20.80" shape="378.40,570.40 378.40,549.60"/>
    </edge>
    <edge id=":J12_3" function="internal">
        <lane id=":J12_3_0" index="0" speed="9.26" length="5.01" shape="378.40,570.40 379.11,565.44"/>
    </edge>
    <edge id=":J12_16" function="internal">
        <lane id=":J12_16_0" index="0" speed="9.26" length="14.34" shape="379.11,565.44 379.15,565.15 381.40,561.40 385.15,559.15 390.40,558.40"/>
    </edge>
    <edge id=":J12_4" function="internal">
        <lane id=":J12_4_0" index="0" speed="6.51" length="9.03" shape="390.40,564.80 387.95,565.15 386.20,566.20 385.15,567.95 384.80,570.40"/>
    </edge>
    <edge id=":J12_5" function="internal">
        <lane id=":J12_5_0" index="0" speed="13.89" length="20.80" shape="390.40,564.80 369.60,564.80"/>
        <lane id=":J12_5_1" index="1" speed="13.89" length="20.80" shape="390.40,561.60 369.60,561.60"/>
    </edge>
    <edge id=":J12_7" function="internal">
        <lane id=":J12_7_0" index="0" speed="9.26" length="5.01" shape="390.40,561.60 385.44,560.89"/>
    </edge>
    <edge id=":J12_17" function="internal">
        <lane id=":J12_17_0" index="0" speed="9.26" length="14.34" shape="385.44,560.89 385.15,560.85 381.40,558.60 379.15,554.85 378.40,549.60"/>
    </edge>
    <edge id=":J12_8" function="internal">
        <lane id=":J12_8_0" index="0" speed="6.51" length="9.03" shape="384.80,549.60 385.15,552.05 386.20,553.80 387.95,554.85 390.40,555.20"/>
    </edge>
    <edge id=":J12_9" function="internal">
        <lane id=":J12_9_0" index="0" speed="13.89" length="20.80" shape="384.80,549.60 384.80,570.40"/>
        <lane id=":J12_9_1" index="1" speed="13.89" length="20.80" shape="381.60,549.60 381.60,570.40"/>
    </edge>
    <edge id=":J12_11" function="internal">
        <lane id=":J12_11_0" index="0" speed="9.26" length="5.01" shape="381.60,549.60 380.89,554.56"/>
    </edge>
    <edge id=":J12_18" function="internal">
        <lane id=":J12_18_0" index="0" speed="9.26" length="14.34" shape="380.89,554.56 380.85,554.85 378.60,558.60 374.85,560.85 369.60,561.60"/>
    </edge>
    <edge id=":J12_12" function="internal">
        <lane id=":J12_12_0" index="0" speed="6.51" length="9.03" shape="369.60,555.20 372.05,554.85 373.80,553.80 374.85,552.05 375.20,549.60"/>
    </edge>
    <edge id=":J12_13" function="internal">
        <lane id=":J12_13_0" index="0" speed="13.89" length="20.80" shape="369.60,555.20 390.40,555.20"/>
        <lane id=":J12_13_1" index="1" speed="13.89" length="20.80" shape="369.60,558.40 390.40,558.40"/>
    </edge>
    <edge id=":J12_15" function="internal">
        <lane id=":J12_15_0" index="0" speed="9.26" length="5.01" shape="369.60,558.40 374.56,559.11"/>
    </edge>
    <edge id=":J12_19" function="internal">
        <lane id=":J12_19_0" index="0" speed="9.26" length="14.34" shape="374.56,559.11 374.85,559.15 378.60,561.40 380.85,565.15 381.60,570.40"/>
    </edge>
    <edge id=":J13_0" function="internal">
        <lane id=":J13_0_0" index="0" speed="6.51" length="9.03" shape="375.20,750.40 374.85,747.95 373.80,746.20 372.05,745.15 369.60,744.80"/>
    </edge>
    <edge id=":J13_1" function="internal">
        <lane id=":J13_1_0" index="0" speed="13.89" length="20.80" shape="375.20,750.40 375.20,729.60"/>
        <lane id=":J13_1_1" index="1" speed="13.89" length="20.80" shape="378.40,750.40 378.40,729.60"/>
    </edge>
    <edge id=":J13_3" function="internal">
        <lane id=":J13_3_0" index="0" speed="9.26" length="5.01" shape="378.40,750.40 379.11,745.44"/>
    </edge>
    <edge id=":J13_16" function="internal">
        <lane id=":J13_16_0" index="0" speed="9.26" length="14.34" shape="379.11,745.44 379.15,745.15 381.40,741.40 385.15,739.15 390.40,738.40"/>
    </edge>
    <edge id=":J13_4" function="internal">
        <lane id=":J13_4_0" index="0" speed="6.51" length="9.03" shape="390.40,744.80 387.95,745.15 386.20,746.20 385.15,747.95 384.80,750.40"/>
    </edge>
    <edge id=":J13_5" function="internal">
        <lane id=":J13_5_0" index="0" speed="13.89" length="20.80" shape="390.40,744.80 369.60,744.80"/>
        <lane id=":J13_5_1" index="1" speed="13.89" length="20.80" shape="390.40,741.60 369.60,741.60"/>
    </edge>
    <edge id=":J13_7" function="internal">
        <lane id=":J13_7_0" index="0" speed="9.26" length="5.01" shape="390.40,741.60 385.44,740.89"/>
    </edge>
    <edge id=":J13_17" function="internal">
        <lane id=":J13_17_0" index="0" speed="9.26" length="14.34" shape="385.44,740.89 385.15,740.85 381.40,738.60 379.15,734.85 378.40,729.60"/>
    </edge>
    <edge id=":J13_8" function="internal">
        <lane id=":J13_8_0" index="0" speed="6.51" length="9.03" shape="384.80,729.60 385.15,732.05 386.20,733.80 387.95,734.85 390.40,735.20"/>
    </edge>
    <edge id=":J13_9" function="internal">
        <lane id=":J13_9_0" index="0" speed="13.89" length="20.80" shape="384.80,729.60 384.80,750.40"/>
        <lane id=":J13_9_1" index="1" speed="13.89" length="20.80" shape="381.60,729.60 381.60,750.40"/>
    </edge>
    <edge id=":J13_11" function="internal">
        <lane id=":J13_11_0" index="0" speed="9.26" length="5.01" shape="381.60,729.60 380.89,734.56"/>
    </edge>
    <edge id=":J13_18" function="internal">
        <lane id=":J13_18_0" index="0" speed="9.26" length="14.34" shape="380.89,734.56 380.85,734.85 378.60,738.60 374.85,740.85 369.60,741.60"/>
    </edge>
    <edge id=":J13_12" function="internal">
        <lane id=":J13_12_0" index="0" speed="6.51" length="9.03" shape="369.60,735.20 372.05,734.85 373.80,733.80 374.85,732.05 375.20,729.60"/>
    </edge>
    <edge id=":J13_13" function="internal">
        <lane id=":J13_13_0" index="0" speed="13.89" length="20.80" shape="369.60,735.20 390.40,735.20"/>
        <lane id=":J13_13_1" index="1" speed="13.89" length="20.80" shape="369.60,738.40 390.40,738.40"/>
    </edge>
    <edge id=":J13_15" function="internal">
        <lane id=":J13_15_0" index="0" speed="9.26" length="5.01" shape="369.60,738.40 374.56,739.11"/>
    </edge>
    <edge id=":J13_19" function="internal">
        <lane id=":J13_19_0" index="0" speed="9.26" length="14.34" shape="374.56,739.11 374.85,739.15 378.60,741.40 380.85,745.15 381.60,750.40"/>
    </edge>
    <edge id=":J20_0" function="internal">
        <lane id=":J20_0_0" index="0" speed="6.51" length="9.03" shape="555.20,210.40 554.85,207.95 553.80,206.20 552.05,205.15 549.60,204.80"/>
    </edge>
    <edge id=":J20_1" function="internal">
        <lane id=":J20_1_0" index="0" speed="13.89" length="20.80" shape="555.20,210.40 555.20,189.60"/>
        <lane id=":J20_1_1" index="1" speed="13.89" length="20.80" shape="558.40,210.40 558.40,189.60"/>
    </edge>
    <edge id=":J20_3" function="internal">
        <lane id=":J20_3_0" index="0" speed="9.26" length="5.01" shape="558.40,210.40 559.11,205.44"/>
    </edge>
    <edge id=":J20_16" function="internal">
        <lane id=":J20_16_0" index="0" speed="9.26" length="14.34" shape="559.11,205.44 559.15,205.15 561.40,201.40 565.15,199.15 570.40,198.40"/>
    </edge>
    <edge id=":J20_4" function="internal">
        <lane id=":J20_4_0" index="0" speed="6.51" length="9.03" shape="570.40,204.80 567.95,205.15 566.20,206.20 565.15,207.95 564.80,210.40"/>
    </edge>
    <edge id=":J20_5" function="internal">
        <lane id=":J20_5_0" index="0" speed="13.89" length="20.80" shape="570.40,204.80 549.60,204.80"/>
        <lane id=":J20_5_1" index="1" speed="13.89" length="20.80" shape="570.40,201.60 549.60,201.60"/>
    </edge>
    <edge id=":J20_7" function="internal">
        <lane id=":J20_7_0" index="0" speed="9.26" length="5.01" shape="570.40,201.60 565.44,200.89"/>
    </edge>
    <edge id=":J20_17" function="internal">
        <lane id=":J20_17_0" index="0" speed="9.26" length="14.34" shape="565.44,200.89 565.15,200.85 561.40,198.60 559.15,194.85 558.40,189.60"/>
    </edge>
    <edge id=":J20_8" function="internal">
        <lane id=":J20_8_0" index="0" speed="6.51" length="9.03" shape="564.80,189.60 565.15,192.05 566.20,193.80 567.95,194.85 570.40,195.20"/>
    </edge>
    <edge id=":J20_9" function="internal">
        <lane id=":J20_9_0" index="0" speed="13.89" length="20.80" shape="564.80,189.60 564.80,210.40"/>
        <lane id=":J20_9_1" index="1" speed="13.89" length="20.80" shape="561.60,189.60 561.60,210.40"/>
    </edge>
    <edge id=":J20_11" function="internal">
        <lane id=":J20_11_0" index="0" speed="9.26" length="5.01" shape="561.60,189.60 560.89,194.56"/>
    </edge>
    <edge id=":J20_18" function="internal">
        <lane id=":J20_18_0" index="0" speed="9.26" length="14.34" shape="560.89,194.56 560.85,194.85 558.60,198.60 554.85,200.85 549.60,201.60"/>
    </edge>
    <edge id=":J20_12" function="internal">
        <lane id=":J20_12_0" index="0" speed="6.51" length="9.03" shape="549.60,195.20 552.05,194.85 553.80,193.80 554.85,192.05 555.20,189.60"/>
    </edge>
    <edge id=":J20_13" function="internal">
        <lane id=":J20_13_0" index="0" speed="13.89" length="20.80" shape="549.60,195.20 570.40,195.20"/>
        <lane id=":J20_13_1" index="1" speed="13.89" length="20.80" shape="549.60,198.40 570.40,198.40"/>
    </edge>
    <edge id=":J20_15" function="internal">
        <lane id=":J20_15_0" index="0" speed="9.26" length="5.01" shape="549.60,198.40 554.56,199.11"/>
    </edge>
    <edge id=":J20_19" function="internal">
        <lane id=":J20_19_0" index="0" speed="9.26" length="14.34" shape="554.56,199.11 554.85,199.15 558.60,201.40 560.85,205.15 561.60,210.40"/>
    </edge>
    <edge id=":J21_0" function="internal">
        <lane id=":J21_0_0" index="0" speed="6.51" length="9.03" shape="555.20,390.40 554.85,387.95 553.80,386.20 552.05,385.15 549.60,384.80"/>
    </edge>
    <edge id=":J21_1" function="internal">
        <lane id=":J21_1_0" index="0" speed="13.89" length="20.80" shape="555.20,390.40 555.20,369.60"/>
        <lane id=":J21_1_1" index="1" speed="13.89" length="20.80" shape="558.40,390.40 558.40,369.60"/>
    </edge>
    <edge id=":J21_3" function="internal">
        <lane id=":J21_3_0" index="0" speed="9.26" length="5.01" shape="558.40,390.40 559.11,385.44"/>
    </edge>
    <edge id=":J21_16" function="internal">
        <lane id=":J21_16_0" index="0" speed="9.26" length="14.34" shape="559.11,385.44 559.15,385.15 561.40,381.40 565.15,379.15 570.40,378.40"/>
    </edge>
    <edge id=":J21_4" function="internal">
        <lane id=":J21_4_0" index="0" speed="6.51" length="9.03" shape="570.40,384.80 567.95,385.15 566.20,386.20 565.15,387.95 564.80,390.40"/>
    </edge>
    <edge id=":J21_5" function="internal">
        <lane id=":J21_5_0" index="0" speed="13.89" length="20.80" shape="570.40,384.80 549.60,384.80"/>
        <lane id=":J21_5_1" index="1" speed="13.89" length="20.80" shape="570.40,381.60 549.60,381.60"/>
    </edge>
    <edge id=":J21_7" function="internal">
        <lane id=":J21_7_0" index="0" speed="9.26" length="5.01" shape="570.40,381.60 565.44,380.89"/>
    </edge>
    <edge id=":J21_17" function="internal">
        <lane id=":J21_17_0" index="0" speed="9.26" length="14.34" shape="565.44,380.89 565.15,380.85 561.40,378.60 559.15,374.85 558.40,369.60"/>
    </edge>
    <edge id=":J21_8" function="internal">
        <lane id=":J21_8_0" index="0" speed="6.51" length="9.03" shape="564.80,369.60 565.15,372.05 566.20,373.80 567.95,374.85 570.40,375.20"/>
    </edge>
    <edge id=":J21_9" function="internal">
        <lane id=":J21_9_0" index="0" speed="13.89" length="20.80" shape="564.80,369.60 564.80,390.40"/>
        <lane id=":J21_9_1" index="1" speed="13.89" length="20.80" shape="561.60,369.60 561.60,390.40"/>
    </edge>
    <edge id=":J21_11" function="internal">
        <lane id=":J21_11_0" index="0" speed="9.26" length="5.01" shape="561.60,369.60 560.89,374.56"/>
    </edge>
    <edge id=":J21_18" function="internal">
        <lane id=":J21_18_0" index="0" speed="9.26" length="14.34" shape="560.89,374.56 560.85,374.85 558.60,378.60 554.85,380.85 549.60,381.60"/>
    </edge>
    <edge id=":J21_12" function="internal">
        <lane id=":J21_12_0" index="0" speed="6.51" length="9.03" shape="549.60,375.20 552.05,374.85 553.80,373.80 554.85,372.05 555.20,369.60"/>
    </edge>
    <edge id=":J21_13" function="internal">
        <lane id=":J21_13_0" index="0" speed="13.89" length="20.80" shape="549.60,375.20 570.40,375.20"/>
        <lane id=":J21_13_1" index="1" speed="13.89" length="20.80" shape="549.60,378.40 570.40,378.40"/>
    </edge>
    <edge id=":J21_15" function="internal">
        <lane id=":J21_15_0" index="0" speed="9.26" length="5.01" shape="549.60,378.40 554.56,379.11"/>
    </edge>
    <edge id=":J21_19" function="internal">
        <lane id=":J21_19_0" index="0" speed="9.26" length="14.34" shape="554.56,379.11 554.85,379.15 558.60,381.40 560.85,385.15 561.60,390.40"/>
    </edge>
    <edge id=":J22_0" function="internal">
        <lane id=":J22_0_0" index="0" speed="6.51" length="9.03" shape="555.20,570.40 554.85,567.95 553.80,566.20 552.05,565.15 549.60,564.80"/>
    </edge>
    <edge id=":J22_1" function="internal">
        <lane id=":J22_1_0" index="0" speed="13.89" length="20.80" shape="555.20,570.40 555.20,549.60"/>
        <lane id=":J22_1_1" index="1" speed="13.89" length="20.80" shape="558.40,570.40 558.40,549.60"/>
    </edge>
    <edge id=":J22_3" function="internal">
        <lane id=":J22_3_0" index="0" speed="9.26" length="5.01" shape="558.40,570.40 559.11,565.44"/>
    </edge>
    <edge id=":J22_16" function="internal">
        <lane id=":J22_16_0" index="0" speed="9.26" length="14.34" shape="559.11,565.44 559.15,565.15 561.40,561.40 565.15,559.15 570.40,558.40"/>
    </edge>
    <edge id=":J22_4" function="internal">
        <lane id=":J22_4_0" index="0" speed="6.51" length="9.03" shape="570.40,564.80 567.95,565.15 566.20,566.20 565.15,567.95 564.80,570.40"/>
    </edge>
    <edge id=":J22_5" function="internal">
        <lane id=":J22_5_0" index="0" speed="13.89" length="20.80" shape="570.40,564.80 549.60,564.80"/>
        <lane id=":J22_5_1" index="1" speed="13.89" length="20.80" shape="570.40,561.60 549.60,561.60"/>
    </edge>
    <edge id=":J22_7" function="internal">
        <lane id=":J22_7_0" index="0" speed="9.26" length="5.01" shape="570.40,561.60 565.44,560.89"/>
    </edge>
    <edge id=":J22_17" function="internal">
        <lane id=":J22_17_0" index="0" speed="9.26" length="14.34" shape="565.44,560.89 565.15,560.85 561.40,558.60 559.15,554.85 558.40,549.60"/>
    </edge>
    <edge id=":J22_8" function="internal">
        <lane id=":J22_8_0" index="0" speed="6.51" length="9.03" shape="564.80,549.60 565.15,552.05 566.20,553.80 567.95,554.85 570.40,555.20"/>
    </edge>
    <edge id=":J22_9" function="internal">
        <lane id=":J22_9_0" index="0" speed="13.89" length="20.80" shape="564.80,549.60 564.80,570.40"/>
        <lane id=":J22_9_1" index="1" speed="13.89" length="20.80" shape="561.60,549.60 561.60,570.40"/>
    </edge>
    <edge id=":J22_11" function="internal">
        <lane id=":J22_11_0" index="0" speed="9.26" length="5.01" shape="561.60,549.60 560.89,554.56"/>
    </edge>
    <edge id=":J22_18" function="internal">
        <lane id=":J22_18_0" index="0" speed="9.26" length="14.34" shape="560.89,554.56 560.85,554.85 558.60,558.60 554.85,560.85 549.60,561.60"/>
    </edge>
    <edge id=":J22_12" function="internal">
        <lane id=":J22_12_0" index="0" speed="6.51" length="9.03" shape="549.60,555.20 552.05,554.85 553.80,553.80 554.85,552.05 555.20,549.60"/>
    </edge>
    <edge id=":J22_13" function="internal">
        <lane id=":J22_13_0" index="0" speed="13.89" length="20.80" shape="549.60,555.20 570.40,555.20"/>
        <lane id=":J22_13_1" index="1" speed="13.89" length="20.80" shape="549.60,558.40 570.40,558.40"/>
    </edge>
    <edge id=":J22_15" function="internal">
        <lane id=":J22_15_0" index="0" speed="9.26" length="5.01" shape="549.60,558.40 554.56,559.11"/>
    </edge>
    <edge id=":J22_19" function="internal">
        <lane id=":J22_19_0" index="0" speed="9.26" length="14.34" shape="554.56,559.11 554.85,559.15 558.60,561.40 560.85,565.15 561.60,570.40"/>
    </edge>
    <edge id=":J23_0" function="internal">
        <lane id=":J23_0_0" index="0" speed="6.51" length="9.03" shape="555.20,750.40 554.85,747.95 553.80,746.20 552.05,745.15 549.60,744.80"/>
    </edge>
    <edge id=":J23_1" function="internal">
        <lane id=":J23_1_0" index="0" speed="13.89" length="20.80" shape="555.20,750.40 555.20,729.60"/>
        <lane id=":J23_1_1" index="1" speed="13.89" length="20.80" shape="558.40,750.40 558.40,729.60"/>
    </edge>
    <edge id=":J23_3" function="internal">
        <lane id=":J23_3_0" index="0" speed="9.26" length="5.01" shape="558.40,750.40 559.11,745.44"/>
    </edge>
    <edge id=":J23_16" function="internal">
        <lane id=":J23_16_0" index="0" speed="9.26" length="14.34" shape="559.11,745.44 559.15,745.15 561.40,741.40 565.15,739.15 570.40,738.40"/>
    </edge>
    <edge id=":J23_4" function="internal">
        <lane id=":J23_4_0" index="0" speed="6.51" length="9.03" shape="570.40,744.80 567.95,745.15 566.20,746.20 565.15,747.95 564.80,750.40"/>
    </edge>
    <edge id=":J23_5" function="internal">
        <lane id=":J23_5_0" index="0" speed="13.89" length="20.80" shape="570.40,744.80 549.60,744.80"/>
        <lane id=":J23_5_1" index="1" speed="13.89" length="20.80" shape="570.40,741.60 549.60,741.60"/>
    </edge>
    <edge id=":J23_7" function="internal">
        <lane id=":J23_7_0" index="0" speed="9.26" length="5.01" shape="570.40,741.60 565.44,740.89"/>
    </edge>
    <edge id=":J23_17" function="internal">
        <lane id=":J23_17_0" index="0" speed="9.26" length="14.34" shape="565.44,740.89 565.15,740.85 561.40,738.60 559.15,734.85 558.40,729.60"/>
    </edge>
    <edge id=":J23_8" function="internal">
        <lane id=":J23_8_0" index="0" speed="6.51" length="9.03" shape="564.80,729.60 565.15,732.05 566.20,733.80 567.95,734.85 570.40,735.20"/>
    </edge>
    <edge id=":J23_9" function="internal">
        <lane id=":J23_9_0" index="0" speed="13.89" length="20.80" shape="564.80,729.60 564.80,750.40"/>
        <lane id=":J23_9_1" index="1" speed="13.89" length="20.80" shape="561.60,729.60 561.60,750.40"/>
    </edge>
    <edge id=":J23_11" function="internal">
        <lane id=":J23_11_0" index="0" speed="9.26" length="5.01" shape="561.60,729.60 560.89,734.56"/>
    </edge>
    <edge id=":J23_18" function="internal">
        <lane id=":J23_18_0" index="0" speed="9.26" length="14.34" shape="560.89,734.56 560.85,734.85 558.60,738.60 554.85,740.85 549.60,741.60"/>
    </edge>
    <edge id=":J23_12" function="internal">
        <lane id=":J23_12_0" index="0" speed="6.51" length="9.03" shape="549.60,735.20 552.05,734.85 553.80,733.80 554.85,732.05 555.20,729.60"/>
    </edge>
    <edge id=":J23_13" function="internal">
        <lane id=":J23_13_0" index="0" speed="13.89" length="20.80" shape="549.60,735.20 570.40,735.20"/>
        <lane id=":J23_13_1" index="1" speed="13.89" length="20.80" shape="549.60,738.40 570.40,738.40"/>
    </edge>
    <edge id=":J23_15" function="internal">
        <lane id=":J23_15_0" index="0" speed="9.26" length="5.01" shape="549.60,738.40 554.56,739.11"/>
    </edge>
    <edge id=":J23_19" function="internal">
        <lane id=":J23_19_0" index="0" speed="9.26" length="14.34" shape="554.56,739.11 554.85,739.15 558.60,741.40 560.85,745.15 561.60,750.40"/>
    </edge>
    <edge id=":J30_0" function="internal">
        <lane id=":J30_0_0" index="0" speed="6.51" length="9.03" shape="735.20,210.40 734.85,207.95 733.80,206.20 732.05,205.15 729.60,204.80"/>
    </edge>
    <edge id=":J30_1" function="internal">
        <lane id=":J30_1_0" index="0" speed="13.89" length="20.80" shape="735.20,210.40 735.20,189.60"/>
        <lane id=":J30_1_1" index="1" speed="13.89" length="20.80" shape="738.40,210.40 738.40,189.60"/>
    </edge>
    <edge id=":J30_3" function="internal">
        <lane id=":J30_3_0" index="0" speed="9.26" length="5.01" shape="738.40,210.40 739.11,205.44"/>
    </edge>
    <edge id=":J30_16" function="internal">
        <lane id=":J30_16_0" index="0" speed="9.26" length="14.34" shape="739.11,205.44 739.15,205.15 741.40,201.40 745.15,199.15 750.40,198.40"/>
    </edge>
    <edge id=":J30_4" function="internal">
        <lane id=":J30_4_0" index="0" speed="6.51" length="9.03" shape="750.40,204.80 747.95,205.15 746.20,206.20 745.15,207.95 744.80,210.40"/>
    </edge>
    <edge id=":J30_5" function="internal">
        <lane id=":J30_5_0" index="0" speed="13.89" length="20.80" shape="750.40,204.80 729.60,204.80"/>
        <lane id=":J30_5_1" index="1" speed="13.89" length="20.80" shape="750.40,201.60 729.60,201.60"/>
    </edge>
    <edge id=":J30_7" function="internal">
        <lane id=":J30_7_0" index="0" speed="9.26" length="5.01" shape="750.40,201.60 745.44,200.89"/>
    </edge>
    <edge id=":J30_17" function="internal">
        <lane id=":J30_17_0" index="0" speed="9.26" length="14.34" shape="745.44,200.89 745.15,200.85 741.40,198.60 739.15,194.85 738.40,189.60"/>
    </edge>
    <edge id=":J30_8" function="internal">
        <lane id=":J30_8_0" index="0" speed="6.51" length="9.03" shape="744.80,189.60 745.15,192.05 746.20,193.80 747.95,194.85 750.40,195.20"/>
    </edge>
    <edge id=":J30_9" function="internal">
        <lane id=":J30_9_0" index="0" speed="13.89" length="20.80" shape="744.80,189.60 744.80,210.40"/>
        <lane id=":J30_9_1" index="1" speed="13.89" length="20.80" shape="741.60,189.60 741.60,210.40"/>
    </edge>
    <edge id=":J30_11" function="internal">
        <lane id=":J30_11_0" index="0" speed="9.26" length="5.01" shape="741.60,189.60 740.89,194.56"/>
    </edge>
    <edge id=":J30_18" function="internal">
        <lane id=":J30_18_0" index="0" speed="9.26" length="14.34" shape="740.89,194.56 740.85,194.85 738.60,198.60 734.85,200.85 729.60,201.60"/>
    </edge>
    <edge id=":J30_12" function="internal">
        <lane id=":J30_12_0" index="0" speed="6.51" length="9.03" shape="729.60,195.20 732.05,194.85 733.80,193.80 734.85,192.05 735.20,189.60"/>
    </edge>
    <edge id=":J30_13" function="internal">
        <lane id=":J30_13_0" index="0" speed="13.89" length="20.80" shape="729.60,195.20 750.40,195.20"/>
        <lane id=":J30_13_1" index="1" speed="13.89" length="20.80" shape="729.60,198.40 750.40,198.40"/>
    </edge>
    <edge id=":J30_15" function="internal">
        <lane id=":J30_15_0" index="0" speed="9.26" length="5.01" shape="729.60,198.40 734.56,199.11"/>
    </edge>
    <edge id=":J30_19" function="internal">
        <lane id=":J30_19_0" index="0" speed="9.26" length="14.34" shape="734.56,199.11 734.85,199.15 738.60,201.40 740.85,205.15 741.60,210.40"/>
    </edge>
    <edge id=":J31_0" function="internal">
        <lane id=":J31_0_0" index="0" speed="6.51" length="9.03" shape="735.20,390.40 734.85,387.95 733.80,386.20 732.05,385.15 729.60,384.80"/>
    </edge>
    <edge id=":J31_1" function="internal">
        <lane id=":J31_1_0" index="0" speed="13.89" length="20.80" shape="735.20,390.40 735.20,369.60"/>
        <lane id=":J31_1_1" index="1" speed="13.89" length="20.80" shape="738.40,390.40 738.40,369.60"/>
    </edge>
    <edge id=":J31_3" function="internal">
        <lane id=":J31_3_0" index="0" speed="9.26" length="5.01" shape="738.40,390.40 739.11,385.44"/>
    </edge>
    <edge id=":J31_16" function="internal">
        <lane id=":J31_16_0" index="0" speed="9.26" length="14.34" shape="739.11,385.44 739.15,385.15 741.40,381.40 745.15,379.15 750.40,378.40"/>
    </edge>
    <edge id=":J31_4" function="internal">
        <lane id=":J31_4_0" index="0" speed="6.51" length="9.03" shape="750.40,384.80 747.95,385.15 746.20,386.20 745.15,387.95 744.80,390.40"/>
    </edge>
    <edge id=":J31_5" function="internal">
        <lane id=":J31_5_0" index="0" speed="13.89" length="20.80" shape="750.40,384.80 729.60,384.80"/>
        <lane id=":J31_5_1" index="1" speed="13.89" length="20.80" shape="750.40,381.60 729.60,381.60"/>
    </edge>
    <edge id=":J31_7" function="internal">
        <lane id=":J31_7_0" index="0" speed="9.26" length="5.01" shape="750.40,381.60 745.44,380.89"/>
    </edge>
    <edge id=":J31_17" function="internal">
        <lane id=":J31_17_0" index="0" speed="9.26" length="14.34" shape="745.44,380.89 745.15,380.85 741.40,378.60 739.15,374.85 738.40,369.60"/>
    </edge>
    <edge id=":J31_8" function="internal">
        <lane id=":J31_8_0" index="0" speed="6.51" length="9.03" shape="744.80,369.60 745.15,372.05 746.20,373.80 747.95,374.85 750.40,375.20"/>
    </edge>
    <edge id=":J31_9" function="internal">
        <lane id=":J31_9_0" index="0" speed="13.89" length="20.80" shape="744.80,369.60 744.80,390.40"/>
        <lane id=":J31_9_1" index="1" speed="13.89" length="20.80" shape="741.60,369.60 741.60,390.40"/>
    </edge>
    <edge id=":J31_11" function="internal">
        <lane id=":J31_11_0" index="0" speed="9.26" length="5.01" shape="741.60,369.60 740.89,374.56"/>
    </edge>
    <edge id=":J31_18" function="internal">
        <lane id=":J31_18_0" index="0" speed="9.26" length="14.34" shape="740.89,374.56 740.85,374.85 738.60,378.60 734.85,380.85 729.60,381.60"/>
    </edge>
    <edge id=":J31_12" function="internal">
        <lane id=":J31_12_0" index="0" speed="6.51" length="9.03" shape="729.60,375.20 732.05,374.85 733.80,373.80 734.85,372.05 735.20,369.60"/>
    </edge>
    <edge id=":J31_13" function="internal">
        <lane id=":J31_13_0" index="0" speed="13.89" length="20.80" shape="729.60,375.20 750.40,375.20"/>
        <lane id=":J31_13_1" index="1" speed="13.89" length="20.80" shape="729.60,378.40 750.40,378.40"/>
    </edge>
    <edge id=":J31_15" function="internal">
        <lane id=":J31_15_0" index="0" speed="9.26" length="5.01" shape="729.60,378.40 734.56,379.11"/>
    </edge>
    <edge id=":J31_19" function="internal">
        <lane id=":J31_19_0" index="0" speed="9.26" length="14.34" shape="734.56,379.11 734.85,379.15 738.60,381.40 740.85,385.15 741.60,390.40"/>
    </edge>
    <edge id=":J32_0" function="internal">
        <lane id=":J32_0_0" index="0" speed="6.51" length="9.03" shape="735.20,570.40 734.85,567.95 733.80,566.20 732.05,565.15 729.60,564.80"/>
    </edge>
    <edge id=":J32_1" function="internal">
        <lane id=":J32_1_0" index="0" speed="13.89" length="20.80" shape="735.20,570.40 735.20,549.60"/>
        <lane id=":J32_1_1" index="1" speed="13.89" length="20.80" shape="738.40,570.40 738.40,549.60"/>
    </edge>
    <edge id=":J32_3" function="internal">
        <lane id=":J32_3_0" index="0" speed="9.26" length="5.01" shape="738.40,570.40 739.11,565.44"/>
    </edge>
    <edge id=":J32_16" function="internal">
        <lane id=":J32_16_0" index="0" speed="9.26" length="14.34" shape="739.11,565.44 739.15,565.15 741.40,561.40 745.15,559.15 750.40,558.40"/>
    </edge>
    <edge id=":J32_4" function="internal">
        <lane id=":J32_4_0" index="0" speed="6.51" length="9.03" shape="750.40,564.80 747.95,565.15 746.20,566.20 745.15,567.95 744.80,570.40"/>
    </edge>
    <edge id=":J32_5" function="internal">
        <lane id=":J32_5_0" index="0" speed="13.89" length="20.80" shape="750.40,564.80 729.60,564.80"/>
        <lane id=":J32_5_1" index="1" speed="13.89" length="20.80" shape="750.40,561.60 729.60,561.60"/>
    </edge>
    <edge id=":J32_7" function="internal">
        <lane id=":J32_7_0" index="0" speed="9.26" length="5.01" shape="750.40,561.60 745.44,560.89"/>
    </edge>
    <edge id=":J32_17" function="internal">
        <lane id=":J32_17_0" index="0" speed="9.26" length="14.34" shape="745.44,560.89 745.15,560.85 741.40,558.60 739.15,554.85 738.40,549.60"/>
    </edge>
    <edge id=":J32_8" function="internal">
        <lane id=":J32_8_0" index="0" speed="6.51" length="9.03" shape="744.80,549.60 745.15,552.05 746.20,553.80 747.95,554.85 750.40,555.20"/>
    </edge>
    <edge id=":J32_9" function="internal">
        <lane id=":J32_9_0" index="0" speed="13.89" length="20.80" shape="744.80,549.60 744.80,570.40"/>
        <lane id=":J32_9_1" index="1" speed="13.89" length="20.80" shape="741.60,549.60 741.60,570.40"/>
    </edge>
    <edge id=":J32_11" function="internal">
        <lane id=":J32_11_0" index="0" speed="9.26" length="5.01" shape="741.60,549.60 740.89,554.56"/>
    </edge>
    <edge id=":J32_18" function="internal">
        <lane id=":J32_18_0" index="0" speed="9.26" length="14.34" shape="740.89,554.56 740.85,554.85 738.60,558.60 734.85,560.85 729.60,561.60"/>
    </edge>
    <edge id=":J32_12" function="internal">
        <lane id=":J32_12_0" index="0" speed="6.51" length="9.03" shape="729.60,555.20 732.05,554.85 733.80,553.80 734.85,552.05 735.20,549.60"/>
    </edge>
    <edge id=":J32_13" function="internal">
        <lane id=":J32_13_0" index="0" speed="13.89" length="20.80" shape="729.60,555.20 750.40,555.20"/>
        <lane id=":J32_13_1" index="1" speed="13.89" length="20.80" shape="729.60,558.40 750.40,558.40"/>
    </edge>
    <edge id=":J32_15" function="internal">
        <lane id=":J32_15_0" index="0" speed="9.26" length="5.01" shape="729.60,558.40 734.56,559.11"/>
    </edge>
    <edge id=":J32_19" function="internal">
        <lane id=":J32_19_0" index="0" speed="9.26" length="14.34" shape="734.56,559.11 734.85,559.15 738.60,561.40 740.85,565.15 741.60,570.40"/>
    </edge>
    <edge id=":J33_0" function="internal">
        <lane id=":J33_0_0" index="0" speed="6.51" length="9.03" shape="735.20,750.40 734.85,747.95 733.80,746.20 732.05,745.15 729.60,744.80"/>
    </edge>
    <edge id=":J33_1" function="internal">
        <lane id=":J33_1_0" index="0" speed="13.89" length="20.80" shape="735.20,750.40 735.20,729.60"/>
        <lane id=":J33_1_1" index="1" speed="13.89" length="20.80" shape="738.40,750.40 738.40,729.60"/>
    </edge>
    <edge id=":J33_3" function="internal">
        <lane id=":J33_3_0" index="0" speed="9.26" length="5.01" shape="738.40,750.40 739.11,745.44"/>
    </edge>
    <edge id=":J33_16" function="internal">
        <lane id=":J33_16_0" index="0" speed="9.26" length="14.34" shape="739.11,745.44 739.15,745.15 741.40,741.40 745.15,739.15 750.40,738.40"/>
    </edge>
    <edge id=":J33_4" function="internal">
        <lane id=":J33_4_0" index="0" speed="6.51" length="9.03" shape="750.40,744.80 747.95,745.15 746.20,746.20 745.15,747.95 744.80,750.40"/>
    </edge>
    <edge id=":J33_5" function="internal">
        <lane id=":J33_5_0" index="0" speed="13.89" length="20.80" shape="750.40,744.80 729.60,744.80"/>
        <lane id=":J33_5_1" index="1" speed="13.89" length="20.80" shape="750.40,741.60 729.60,741.60"/>
    </edge>
    <edge id=":J33_7" function="internal">
        <lane id=":J33_7_0" index="0" speed="9.26" length="5.01" shape="750.40,741.60 745.44,740.89"/>
    </edge>
    <edge id=":J33_17" function="internal">
        <lane id=":J33_17_0" index="0" speed="9.26" length="14.34" shape="745.44,740.89 745.15,740.85 741.40,738.60 739.15,734.85 738.40,729.60"/>
    </edge>
    <edge id=":J33_8" function="internal">
        <lane id=":J33_8_0" index="0" speed="6.51" length="9.03" shape="744.80,729.60 745.15,732.05 746.20,733.80 747.95,734.85 750.40,735.20"/>
    </edge>
    <edge id=":J33_9" function="internal">
        <lane id=":J33_9_0" index="0" speed="13.89" length="20.80" shape="744.80,729.60 744.80,750.40"/>
        <lane id=":J33_9_1" index="1" speed="13.89" length="20.80" shape="741.60,729.60 741.60,750.40"/>
    </edge>
    <edge id=":J33_11" function="internal">
        <lane id=":J33_11_0" index="0" speed="9.26" length="5.01" shape="741.60,729.60 740.89,734.56"/>
    </edge>
    <edge id=":J33_18" function="internal">
        <lane id=":J33_18_0" index="0" speed="9.26" length="14.34" shape="740.89,734.56 740.85,734.85 738.60,738.60 734.85,740.85 729.60,741.60"/>
    </edge>
    <edge id=":J33_12" function="internal">
        <lane id=":J33_12_0" index="0" speed="6.51" length="9.03" shape="729.60,735.20 732.05,734.85 733.80,733.80 734.85,732.05 735.20,729.60"/>
    </edge>
    <edge id=":J33_13" function="internal">
        <lane id=":J33_13_0" index="0" speed="13.89" length="20.80" shape="729.60,735.20 750.40,735.20"/>
        <lane id=":J33_13_1" index="1" speed="13.89" length="20.80" shape="729.60,738.40 750.40,738.40"/>
    </edge>
    <edge id=":J33_15" function="internal">
        <lane id=":J33_15_0" index="0" speed="9.26" length="5.01" shape="729.60,738.40 734.56,739.11"/>
    </edge>
    <edge id=":J33_19" function="internal">
        <lane id=":J33_19_0" index="0" speed="9.26" length="14.34" shape="734.56,739.11 734.85,739.15 738.60,741.40 740.85,745.15 741.60,750.40"/>
    </edge>

    <edge id="E0_J30" from="E0" to="J30" priority="-1">
        <lane id="E0_J30_0" index="0" speed="13.89" length="169.60" shape="920.00,204.80 750.40,204.80"/>
        <lane id="E0_J30_1" index="1" speed="13.89" length="169.60" shape="920.00,201.60 750.40,201.60"/>
    </edge>
    <edge id="E1_J31" from="E1" to="J31" priority="-1">
        <lane id="E1_J31_0" index="0" speed="13.89" length="169.60" shape="920.00,384.80 750.40,384.80"/>
        <lane id="E1_J31_1" index="1" speed="13.89" length="169.60" shape="920.00,381.60 750.40,381.60"/>
    </edge>
    <edge id="E2_J32" from="E2" to="J32" priority="-1">
        <lane id="E2_J32_0" index="0" speed="13.89" length="169.60" shape="920.00,564.80 750.40,564.80"/>
        <lane id="E2_J32_1" index="1" speed="13.89" length="169.60" shape="920.00,561.60 750.40,561.60"/>
    </edge>
    <edge id="E3_J33" from="E3" to="J33" priority="-1">
        <lane id="E3_J33_0" index="0" speed="13.89" length="169.60" shape="920.00,744.80 750.40,744.80"/>
        <lane id="E3_J33_1" index="1" speed="13.89" length="169.60" shape="920.00,741.60 750.40,741.60"/>
    </edge>
    <edge id="J00_J01" from="J00" to="J01" priority="-1">
        <lane id="J00_J01_0" index="0" speed="13.89" length="159.20" shape="204.80,210.40 204.80,369.60"/>
        <lane id="J00_J01_1" index="1" speed="13.89" length="159.20" shape="201.60,210.40 201.60,369.60"/>
    </edge>
    <edge id="J00_J10" from="J00" to="J10" priority="-1">
        <lane id="J00_J10_0" index="0" speed="13.89" length="159.20" shape="210.40,195.20 369.60,195.20"/>
        <lane id="J00_J10_1" index="1" speed="13.89" length="159.20" shape="210.40,198.40 369.60,198.40"/>
    </edge>
    <edge id="J00_S0" from="J00" to="S0" priority="-1">
        <lane id="J00_S0_0" index="0" speed="13.89" length="169.60" shape="195.20,189.60 195.20,20.00"/>
        <lane id="J00_S0_1" index="1" speed="13.89" length="169.60" shape="198.40,189.60 198.40,20.00"/>
    </edge>
    <edge id="J00_W0" from="J00" to="W0" priority="-1">
        <lane id="J00_W0_0" index="0" speed="13.89" length="169.60" shape="189.60,204.80 20.00,204.80"/>
        <lane id="J00_W0_1" index="1" speed="13.89" length="169.60" shape="189.60,201.60 20.00,201.60"/>
    </edge>
    <edge id="J01_J00" from="J01" to="J00" priority="-1">
        <lane id="J01_J00_0" index="0" speed="13.89" length="159.20" shape="195.20,369.60 195.20,210.40"/>
        <lane id="J01_J00_1" index="1" speed="13.89" length="159.20" shape="198.40,369.60 198.40,210.40"/>
    </edge>
    <edge id="J01_J02" from="J01" to="J02" priority="-1">
        <lane id="J01_J02_0" index="0" speed="13.89" length="159.20" shape="204.80,390.40 204.80,549.60"/>
        <lane id="J01_J02_1" index="1" speed="13.89" length="159.20" shape="201.60,390.40 201.60,549.60"/>
    </edge>
    <edge id="J01_J11" from="J01" to="J11" priority="-1">
        <lane id="J01_J11_0" index="0" speed="13.89" length="159.20" shape="210.40,375.20 369.60,375.20"/>
        <lane id="J01_J11_1" index="1" speed="13.89" length="159.20" shape="210.40,378.40 369.60,378.40"/>
    </edge>
    <edge id="J01_W1" from="J01" to="W1" priority="-1">
        <lane id="J01_W1_0" index="0" speed="13.89" length="169.60" shape="189.60,384.80 20.00,384.80"/>
        <lane id="J01_W1_1" index="1" speed="13.89" length="169.60" shape="189.60,381.60 20.00,381.60"/>
    </edge>
    <edge id="J02_J01" from="J02" to="J01" priority="-1">
        <lane id="J02_J01_0" index="0" speed="13.89" length="159.20" shape="195.20,549.60 195.20,390.40"/>
        <lane id="J02_J01_1" index="1" speed="13.89" length="159.20" shape="198.40,549.60 198.40,390.40"/>
    </edge>
    <edge id="J02_J03" from="J02" to="J03" priority="-1">
        <lane id="J02_J03_0" index="0" speed="13.89" length="159.20" shape="204.80,570.40 204.80,729.60"/>
        <lane id="J02_J03_1" index="1" speed="13.89" length="159.20" shape="201.60,570.40 201.60,729.60"/>
    </edge>
    <edge id="J02_J12" from="J02" to="J12" priority="-1">
        <lane id="J02_J12_0" index="0" speed="13.89" length="159.20" shape="210.40,555.20 369.60,555.20"/>
        <lane id="J02_J12_1" index="1" speed="13.89" length="159.20" shape="210.40,558.40 369.60,558.40"/>
    </edge>
    <edge id="J02_W2" from="J02" to="W2" priority="-1">
        <lane id="J02_W2_0" index="0" speed="13.89" length="169.60" shape="189.60,564.80 20.00,564.80"/>
        <lane id="J02_W2_1" index="1" speed="13.89" length="169.60" shape="189.60,561.60 20.00,561.60"/>
    </edge>
    <edge id="J03_J02" from="J03" to="J02" priority="-1">
        <lane id="J03_J02_0" index="0" speed="13.89" length="159.20" shape="195.20,729.60 195.20,570.40"/>
        <lane id="J03_J02_1" index="1" speed="13.89" length="159.20" shape="198.40,729.60 198.40,570.40"/>
    </edge>
    <edge id="J03_J13" from="J03" to="J13" priority="-1">
        <lane id="J03_J13_0" index="0" speed="13.89" length="159.20" shape="210.40,735.20 369.60,735.20"/>
        <lane id="J03_J13_1" index="1" speed="13.89" length="159.20" shape="210.40,738.40 369.60,738.40"/>
    </edge>
    <edge id="J03_N0" from="J03" to="N0" priority="-1">
        <lane id="J03_N0_0" index="0" speed="13.89" length="169.60" shape="204.80,750.40 204.80,920.00"/>
        <lane id="J03_N0_1" index="1" speed="13.89" length="169.60" shape="201.60,750.40 201.60,920.00"/>
    </edge>
    <edge id="J03_W3" from="J03" to="W3" priority="-1">
        <lane id="J03_W3_0" index="0" speed="13.89" length="169.60" shape="189.60,744.80 20.00,744.80"/>
        <lane id="J03_W3_1" index="1" speed="13.89" length="169.60" shape="189.60,741.60 20.00,741.60"/>
    </edge>
    <edge id="J10_J00" from="J10" to="J00" priority="-1">
        <lane id="J10_J00_0" index="0" speed="13.89" length="159.20" shape="369.60,204.80 210.40,204.80"/>
        <lane id="J10_J00_1" index="1" speed="13.89" length="159.20" shape="369.60,201.60 210.40,201.60"/>
    </edge>
    <edge id="J10_J11" from="J10" to="J11" priority="-1">
        <lane id="J10_J11_0" index="0" speed="13.89" length="159.20" shape="384.80,210.40 384.80,369.60"/>
        <lane id="J10_J11_1" index="1" speed="13.89" length="159.20" shape="381.60,210.40 381.60,369.60"/>
    </edge>
    <edge id="J10_J20" from="J10" to="J20" priority="-1">
        <lane id="J10_J20_0" index="0" speed="13.89" length="159.20" shape="390.40,195.20 549.60,195.20"/>
        <lane id="J10_J20_1" index="1" speed="13.89" length="159.20" shape="390.40,198.40 549.60,198.40"/>
    </edge>
    <edge id="J10_S1" from="J10" to="S1" priority="-1">
        <lane id="J10_S1_0" index="0" speed="13.89" length="169.60" shape="375.20,189.60 375.20,20.00"/>
        <lane id="J10_S1_1" index="1" speed="13.89" length="169.60" shape="378.40,189.60 378.40,20.00"/>
    </edge>
    <edge id="J11_J01" from="J11" to="J01" priority="-1">
        <lane id="J11_J01_0" index="0" speed="13.89" length="159.20" shape="369.60,384.80 210.40,384.80"/>
        <lane id="J11_J01_1" index="1" speed="13.89" length="159.20" shape="369.60,381.60 210.40,381.60"/>
    </edge>
    <edge id="J11_J10" from="J11" to="J10" priority="-1">
        <lane id="J11_J10_0" index="0" speed="13.89" length="159.20" shape="375.20,369.60 375.20,210.40"/>
        <lane id="J11_J10_1" index="1" speed="13.89" length="159.20" shape="378.40,369.60 378.40,210.40"/>
    </edge>
    <edge id="J11_J12" from="J11" to="J12" priority="-1">
        <lane id="J11_J12_0" index="0" speed="13.89" length="159.20" shape="384.80,390.40 384.80,549.60"/>
        <lane id="J11_J12_1" index="1" speed="13.89" length="159.20" shape="381.60,390.40 381.60,549.60"/>
    </edge>
    <edge id="J11_J21" from="J11" to="J21" priority="-1">
        <lane id="J11_J21_0" index="0" speed="13.89" length="159.20" shape="390.40,375.20 549.60,375.20"/>
        <lane id="J11_J21_1" index="1" speed="13.89" length="159.20" shape="390.40,378.40 549.60,378.40"/>
    </edge>
    <edge id="J12_J02" from="J12" to="J02" priority="-1">
        <lane id="J12_J02_0" index="0" speed="13.89" length="159.20" shape="369.60,564.80 210.40,564.80"/>
        <lane id="J12_J02_1" index="1" speed="13.89" length="159.20" shape="369.60,561.60 210.40,561.60"/>
    </edge>
    <edge id="J12_J11" from="J12" to="J11" priority="-1">
        <lane id="J12_J11_0" index="0" speed="13.89" length="159.20" shape="375.20,549.60 375.20,390.40"/>
        <lane id="J12_J11_1" index="1" speed="13.89" length="159.20" shape="378.40,549.60 378.40,390.40"/>
    </edge>
    <edge id="J12_J13" from="J12" to="J13" priority="-1">
        <lane id="J12_J13_0" index="0" speed="13.89" length="159.20" shape="384.80,570.40 384.80,729.60"/>
        <lane id="J12_J13_1" index="1" speed="13.89" length="159.20" shape="381.60,570.40 381.60,729.60"/>
    </edge>
    <edge id="J12_J22" from="J12" to="J22" priority="-1">
        <lane id="J12_J22_0" index="0" speed="13.89" length="159.20" shape="390.40,555.20 549.60,555.20"/>
        <lane id="J12_J22_1" index="1" speed="13.89" length="159.20" shape="390.40,558.40 549.60,558.40"/>
    </edge>
    <edge id="J13_J03" from="J13" to="J03" priority="-1">
        <lane id="J13_J03_0" index="0" speed="13.89" length="159.20" shape="369.60,744.80 210.40,744.80"/>
        <lane id="J13_J03_1" index="1" speed="13.89" length="159.20" shape="369.60,741.60 210.40,741.60"/>
    </edge>
    <edge id="J13_J12" from="J13" to="J12" priority="-1">
        <lane id="J13_J12_0" index="0" speed="13.89" length="159.20" shape="375.20,729.60 375.20,570.40"/>
        <lane id="J13_J12_1" index="1" speed="13.89" length="159.20" shape="378.40,729.60 378.40,570.40"/>
    </edge>
    <edge id="J13_J23" from="J13" to="J23" priority="-1">
        <lane id="J13_J23_0" index="0" speed="13.89" length="159.20" shape="390.40,735.20 549.60,735.20"/>
        <lane id="J13_J23_1" index="1" speed="13.89" length="159.20" shape="390.40,738.40 549.60,738.40"/>
    </edge>
    <edge id="J13_N1" from="J13" to="N1" priority="-1">
        <lane id="J13_N1_0" index="0" speed="13.89" length="169.60" shape="384.80,750.40 384.80,920.00"/>
        <lane id="J13_N1_1" index="1" speed="13.89" length="169.60" shape="381.60,750.40 381.60,920.00"/>
    </edge>
    <edge id="J20_J10" from="J20" to="J10" priority="-1">
        <lane id="J20_J10_0" index="0" speed="13.89" length="159.20" shape="549.60,204.80 390.40,204.80"/>
        <lane id="J20_J10_1" index="1" speed="13.89" length="159.20" shape="549.60,201.60 390.40,201.60"/>
    </edge>
    <edge id="J20_J21" from="J20" to="J21" priority="-1">
        <lane id="J20_J21_0" index="0" speed="13.89" length="159.20" shape="564.80,210.40 564.80,369.60"/>
        <lane id="J20_J21_1" index="1" speed="13.89" length="159.20" shape="561.60,210.40 561.60,369.60"/>
    </edge>
    <edge id="J20_J30" from="J20" to="J30" priority="-1">
        <lane id="J20_J30_0" index="0" speed="13.89" length="159.20" shape="570.40,195.20 729.60,195.20"/>
        <lane id="J20_J30_1" index="1" speed="13.89" length="159.20" shape="570.40,198.40 729.60,198.40"/>
    </edge>
    <edge id="J20_S2" from="J20" to="S2" priority="-1">
        <lane id="J20_S2_0" index="0" speed="13.89" length="169.60" shape="555.20,189.60 555.20,20.00"/>
        <lane id="J20_S2_1" index="1" speed="13.89" length="169.60" shape="558.40,189.60 558.40,20.00"/>
    </edge>
    <edge id="J21_J11" from="J21" to="J11" priority="-1">
        <lane id="J21_J11_0" index="0" speed="13.89" length="159.20" shape="549.60,384.80 390.40,384.80"/>
        <lane id="J21_J11_1" index="1" speed="13.89" length="159.20" shape="549.60,381.60 390.40,381.60"/>
    </edge>
    <edge id="J21_J20" from="J21" to="J20" priority="-1">
        <lane id="J21_J20_0" index="0" speed="13.89" length="159.20" shape="555.20,369.60 555.20,210.40"/>
        <lane id="J21_J20_1" index="1" speed="13.89" length="159.20" shape="558.40,369.60 558.40,210.40"/>
    </edge>
    <edge id="J21_J22" from="J21" to="J22" priority="-1">
        <lane id="J21_J22_0" index="0" speed="13.89" length="159.20" shape="564.80,390.40 564.80,549.60"/>
        <lane id="J21_J22_1" index="1" speed="13.89" length="159.20" shape="561.60,390.40 561.60,549.60"/>
    </edge>
    <edge id="J21_J31" from="J21" to="J31" priority="-1">
        <lane id="J21_J31_0" index="0" speed="13.89" length="159.20" shape="570.40,375.20 729.60,375.20"/>
        <lane id="J21_J31_1" index="1" speed="13.89" length="159.20" shape="570.40,378.40 729.60,378.40"/>
    </edge>
    <edge id="J22_J12" from="J22" to="J12" priority="-1">
        <lane id="J22_J12_0" index="0" speed="13.89" length="159.20" shape="549.60,564.80 390.40,564.80"/>
        <lane id="J22_J12_1" index="1" speed="13.89" length="159.20" shape="549.60,561.60 390.40,561.60"/>
    </edge>
    <edge id="J22_J21" from="J22" to="J21" priority="-1">
        <lane id="J22_J21_0" index="0" speed="13.89" length="159.20" shape="555.20,549.60 555.20,390.40"/>
        <lane id="J22_J21_1" index="1" speed="13.89" length="159.20" shape="558.40,549.60 558.40,390.40"/>
    </edge>
    <edge id="J22_J23" from="J22" to="J23" priority="-1">
        <lane id="J22_J23_0" index="0" speed="13.89" length="159.20" shape="564.80,570.40 564.80,729.60"/>
        <lane id="J22_J23_1" index="1" speed="13.89" length="159.20" shape="561.60,570.40 561.60,729.60"/>
    </edge>
    <edge id="J22_J32" from="J22" to="J32" priority="-1">
        <lane id="J22_J32_0" index="0" speed="13.89" length="159.20" shape="570.40,555.20 729.60,555.20"/>
        <lane id="J22_J32_1" index="1" speed="13.89" length="159.20" shape="570.40,558.40 729.60,558.40"/>
    </edge>
    <edge id="J23_J13" from="J23" to="J13" priority="-1">
        <lane id="J23_J13_0" index="0" speed="13.89" length="159.20" shape="549.60,744.80 390.40,744.80"/>
        <lane id="J23_J13_1" index="1" speed="13.89" length="159.20" shape="549.60,741.60 390.40,741.60"/>
    </edge>
    <edge id="J23_J22" from="J23" to="J22" priority="-1">
        <lane id="J23_J22_0" index="0" speed="13.89" length="159.20" shape="555.20,729.60 555.20,570.40"/>
        <lane id="J23_J22_1" index="1" speed="13.89" length="159.20" shape="558.40,729.60 558.40,570.40"/>
    </edge>
    <edge id="J23_J33" from="J23" to="J33" priority="-1">
        <lane id="J23_J33_0" index="0" speed="13.89" length="159.20" shape="570.40,735.20 729.60,735.20"/>
        <lane id="J23_J33_1" index="1" speed="13.89" length="159.20" shape="570.40,738.40 729.60,738.40"/>
    </edge>
    <edge id="J23_N2" from="J23" to="N2" priority="-1">
        <lane id="J23_N2_0" index="0" speed="13.89" length="169.60" shape="564.80,750.40 564.80,920.00"/>
        <lane id="J23_N2_1" index="1" speed="13.89" length="169.60" shape="561.60,750.40 561.60,920.00"/>
    </edge>
    <edge id="J30_E0" from="J30" to="E0" priority="-1">
        <lane id="J30_E0_0" index="0" speed="13.89" length="169.60" shape="750.40,195.20 920.00,195.20"/>
        <lane id="J30_E0_1" index="1" speed="13.89" length="169.60" shape="750.40,198.40 920.00,198.40"/>
    </edge>
    <edge id="J30_J20" from="J30" to="J20" priority="-1">
        <lane id="J30_J20_0" index="0" speed="13.89" length="159.20" shape="729.60,204.80 570.40,204.80"/>
        <lane id="J30_J20_1" index="1" speed="13.89" length="159.20" shape="729.60,201.60 570.40,201.60"/>
    </edge>
    <edge id="J30_J31" from="J30" to="J31" priority="-1">
        <lane id="J30_J31_0" index="0" speed="13.89" length="159.20" shape="744.80,210.40 744.80,369.60"/>
        <lane id="J30_J31_1" index="1" speed="13.89" length="159.20" shape="741.60,210.40 741.60,369.60"/>
    </edge>
    <edge id="J30_S3" from="J30" to="S3" priority="-1">
        <lane id="J30_S3_0" index="0" speed="13.89" length="169.60" shape="735.20,189.60 735.20,20.00"/>
        <lane id="J30_S3_1" index="1" speed="13.89" length="169.60" shape="738.40,189.60 738.40,20.00"/>
    </edge>
    <edge id="J31_E1" from="J31" to="E1" priority="-1">
        <lane id="J31_E1_0" index="0" speed="13.89" length="169.60" shape="750.40,375.20 920.00,375.20"/>
        <lane id="J31_E1_1" index="1" speed="13.89" length="169.60" shape="750.40,378.40 920.00,378.40"/>
    </edge>
    <edge id="J31_J21" from="J31" to="J21" priority="-1">
        <lane id="J31_J21_0" index="0" speed="13.89" length="159.20" shape="729.60,384.80 570.40,384.80"/>
        <lane id="J31_J21_1" index="1" speed="13.89" length="159.20" shape="729.60,381.60 570.40,381.60"/>
    </edge>
    <edge id="J31_J30" from="J31" to="J30" priority="-1">
        <lane id="J31_J30_0" index="0" speed="13.89" length="159.20" shape="735.20,369.60 735.20,210.40"/>
        <lane id="J31_J30_1" index="1" speed="13.89" length="159.20" shape="738.40,369.60 738.40,210.40"/>
    </edge>
    <edge id="J31_J32" from="J31" to="J32" priority="-1">
        <lane id="J31_J32_0" index="0" speed="13.89" length="159.20" shape="744.80,390.40 744.80,549.60"/>
        <lane id="J31_J32_1" index="1" speed="13.89" length="159.20" shape="741.60,390.40 741.60,549.60"/>
    </edge>
    <edge id="J32_E2" from="J32" to="E2" priority="-1">
        <lane id="J32_E2_0" index="0" speed="13.89" length="169.60" shape="750.40,555.20 920.00,555.20"/>
        <lane id="J32_E2_1" index="1" speed="13.89" length="169.60" shape="750.40,558.40 920.00,558.40"/>
    </edge>
    <edge id="J32_J22" from="J32" to="J22" priority="-1">
        <lane id="J32_J22_0" index="0" speed="13.89" length="159.20" shape="729.60,564.80 570.40,564.80"/>
        <lane id="J32_J22_1" index="1" speed="13.89" length="159.20" shape="729.60,561.60 570.40,561.60"/>
    </edge>
    <edge id="J32_J31" from="J32" to="J31" priority="-1">
        <lane id="J32_J31_0" index="0" speed="13.89" length="159.20" shape="735.20,549.60 735.20,390.40"/>
        <lane id="J32_J31_1" index="1" speed="13.89" length="159.20" shape="738.40,549.60 738.40,390.40"/>
    </edge>
    <edge id="J32_J33" from="J32" to="J33" priority="-1">
        <lane id="J32_J33_0" index="0" speed="13.89" length="159.20" shape="744.80,570.40 744.80,729.60"/>
        <lane id="J32_J33_1" index="1" speed="13.89" length="159.20" shape="741.60,570.40 741.60,729.60"/>
    </edge>
    <edge id="J33_E3" from="J33" to="E3" priority="-1">
        <lane id="J33_E3_0" index="0" speed="13.89" length="169.60" shape="750.40,735.20 920.00,735.20"/>
        <lane id="J33_E3_1" index="1" speed="13.89" length="169.60" shape="750.40,738.40 920.00,738.40"/>
    </edge>
    <edge id="J33_J23" from="J33" to="J23" priority="-1">
        <lane id="J33_J23_0" index="0" speed="13.89" length="159.20" shape="729.60,744.80 570.40,744.80"/>
        <lane id="J33_J23_1" index="1" speed="13.89" length="159.20" shape="729.60,741.60 570.40,741.60"/>
    </edge>
    <edge id="J33_J32" from="J33" to="J32" priority="-1">
        <lane id="J33_J32_0" index="0" speed="13.89" length="159.20" shape="735.20,729.60 735.20,570.40"/>
        <lane id="J33_J32_1" index="1" speed="13.89" length="159.20" shape="738.40,729.60 738.40,570.40"/>
    </edge>
    <edge id="J33_N3" from="J33" to="N3" priority="-1">
        <lane id="J33_N3_0" index="0" speed="13.89" length="169.60" shape="744.80,750.40 744.80,920.00"/>
        <lane id="J33_N3_1" index="1" speed="13.89" length="169.60" shape="741.60,750.40 741.60,920.00"/>
    </edge>
    <edge id="N0_J03" from="N0" to="J03" priority="-1">
        <lane id="N0_J03_0" index="0" speed="13.89" length="169.60" shape="195.20,920.00 195.20,750.40"/>
        <lane id="N0_J03_1" index="1" speed="13.89" length="169.60" shape="198.40,920.00 198.40,750.40"/>
    </edge>
    <edge id="N1_J13" from="N1" to="J13" priority="-1">
        <lane id="N1_J13_0" index="0" speed="13.89" length="169.60" shape="375.20,920.00 375.20,750.40"/>
        <lane id="N1_J13_1" index="1" speed="13.89" length="169.60" shape="378.40,920.00 378.40,750.40"/>
    </edge>
    <edge id="N2_J23" from="N2" to="J23" priority="-1">
        <lane id="N2_J23_0" index="0" speed="13.89" length="169.60" shape="555.20,920.00 555.20,750.40"/>
        <lane id="N2_J23_1" index="1" speed="13.89" length="169.60" shape="558.40,920.00 558.40,750.40"/>
    </edge>
    <edge id="N3_J33" from="N3" to="J33" priority="-1">
        <lane id="N3_J33_0" index="0" speed="13.89" length="169.60" shape="735.20,920.00 735.20,750.40"/>
        <lane id="N3_J33_1" index="1" speed="13.89" length="169.60" shape="738.40,920.00 738.40,750.40"/>
    </edge>
    <edge id="S0_J00" from="S0" to="J00" priority="-1">
        <lane id="S0_J00_0" index="0" speed="13.89" length="169.60" shape="204.80,20.00 204.80,189.60"/>
        <lane id="S0_J00_1" index="1" speed="13.89" length="169.60" shape="201.60,20.00 201.60,189.60"/>
    </edge>
    <edge id="S1_J10" from="S1" to="J10" priority="-1">
        <lane id="S1_J10_0" index="0" speed="13.89" length="169.60" shape="384.80,20.00 384.80,189.60"/>
        <lane id="S1_J10_1" index="1" speed="13.89" length="169.60" shape="381.60,20.00 381.60,189.60"/>
    </edge>
    <edge id="S2_J20" from="S2" to="J20" priority="-1">
        <lane id="S2_J20_0" index="0" speed="13.89" length="169.60" shape="564.80,20.00 564.80,189.60"/>
        <lane id="S2_J20_1" index="1" speed="13.89" length="169.60" shape="561.60,20.00 561.60,189.60"/>
    </edge>
    <edge id="S3_J30" from="S3" to="J30" priority="-1">
        <lane id="S3_J30_0" index="0" speed="13.89" length="169.60" shape="744.80,20.00 744.80,189.60"/>
        <lane id="S3_J30_1" index="1" speed="13.89" length="169.60" shape="741.60,20.00 741.60,189.60"/>
    </edge>
    <edge id="W0_J00" from="W0" to="J00" priority="-1">
        <lane id="W0_J00_0" index="0" speed="13.89" length="169.60" shape="20.00,195.20 189.60,195.20"/>
        <lane id="W0_J00_1" index="1" speed="13.89" length="169.60" shape="20.00,198.40 189.60,198.40"/>
    </edge>
    <edge id="W1_J01" from="W1" to="J01" priority="-1">
        <lane id="W1_J01_0" index="0" speed="13.89" length="169.60" shape="20.00,375.20 189.60,375.20"/>
        <lane id="W1_J01_1" index="1" speed="13.89" length="169.60" shape="20.00,378.40 189.60,378.40"/>
    </edge>
    <edge id="W2_J02" from="W2" to="J02" priority="-1">
        <lane id="W2_J02_0" index="0" speed="13.89" length="169.60" shape="20.00,555.20 189.60,555.20"/>
        <lane id="W2_J02_1" index="1" speed="13.89" length="169.60" shape="20.00,558.40 189.60,558.40"/>
    </edge>
    <edge id="W3_J03" from="W3" to="J03" priority="-1">
        <lane id="W3_J03_0" index="0" speed="13.89" length="169.60" shape="20.00,735.20 189.60,735.20"/>
        <lane id="W3_J03_1" index="1" speed="13.89" length="169.60" shape="20.00,738.40 189.60,738.40"/>
    </edge>

    <tlLogic id="J00" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J01" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J02" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J03" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J10" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J11" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J12" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J13" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J20" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J21" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J22" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J23" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J30" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J31" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J32" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="J33" type="static" programID="0" offset="0">
        <phase duration="30" state="GGGgrrrrGGGgrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrr"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
        <phase duration="30" state="rrrrGGGgrrrrGGGg"/>
        <phase duration="3"  state="rrrryyyyrrrryyyy"/>
        <phase duration="2"  state="rrrrrrrrrrrrrrrr"/>
    </tlLogic>

    <junction id="E0" type="dead_end" x="920.00" y="200.00" incLanes="J30_E0_0 J30_E0_1" intLanes="" shape="920.00,200.00 920.00,193.60 920.00,200.00"/>
    <junction id="E1" type="dead_end" x="920.00" y="380.00" incLanes="J31_E1_0 J31_E1_1" intLanes="" shape="920.00,380.00 920.00,373.60 920.00,380.00"/>
    <junction id="E2" type="dead_end" x="920.00" y="560.00" incLanes="J32_E2_0 J32_E2_1" intLanes="" shape="920.00,560.00 920.00,553.60 920.00,560.00"/>
    <junction id="E3" type="dead_end" x="920.00" y="740.00" incLanes="J33_E3_0 J33_E3_1" intLanes="" shape="920.00,740.00 920.00,733.60 920.00,740.00"/>
    <junction id="J00" type="traffic_light" x="200.00" y="200.00" incLanes="J01_J00_0 J01_J00_1 J10_J00_0 J10_J00_1 S0_J00_0 S0_J00_1 W0_J00_0 W0_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_16_0 :J00_4_0 :J00_5_0 :J00_5_1 :J00_17_0 :J00_8_0 :J00_9_0 :J00_9_1 :J00_18_0 :J00_12_0 :J00_13_0 :J00_13_1 :J00_19_0" shape="193.60,210.40 206.40,210.40 206.84,208.18 207.40,207.40 208.18,206.84 209.18,206.51 210.40,206.40 210.40,193.60 208.18,193.16 207.40,192.60 206.84,191.82 206.51,190.82 206.40,189.60 193.60,189.60 193.16,191.82 192.60,192.60 191.82,193.16 190.82,193.49 189.60,193.60 189.60,206.40 191.82,206.84 192.60,207.40 193.16,208.18 193.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J01" type="traffic_light" x="200.00" y="380.00" incLanes="J02_J01_0 J02_J01_1 J11_J01_0 J11_J01_1 J00_J01_0 J00_J01_1 W1_J01_0 W1_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_16_0 :J01_4_0 :J01_5_0 :J01_5_1 :J01_17_0 :J01_8_0 :J01_9_0 :J01_9_1 :J01_18_0 :J01_12_0 :J01_13_0 :J01_13_1 :J01_19_0" shape="193.60,390.40 206.40,390.40 206.84,388.18 207.40,387.40 208.18,386.84 209.18,386.51 210.40,386.40 210.40,373.60 208.18,373.16 207.40,372.60 206.84,371.82 206.51,370.82 206.40,369.60 193.60,369.60 193.16,371.82 192.60,372.60 191.82,373.16 190.82,373.49 189.60,373.60 189.60,386.40 191.82,386.84 192.60,387.40 193.16,388.18 193.49,389.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J02" type="traffic_light" x="200.00" y="560.00" incLanes="J03_J02_0 J03_J02_1 J12_J02_0 J12_J02_1 J01_J02_0 J01_J02_1 W2_J02_0 W2_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_1_1 :J02_16_0 :J02_4_0 :J02_5_0 :J02_5_1 :J02_17_0 :J02_8_0 :J02_9_0 :J02_9_1 :J02_18_0 :J02_12_0 :J02_13_0 :J02_13_1 :J02_19_0" shape="193.60,570.40 206.40,570.40 206.84,568.18 207.40,567.40 208.18,566.84 209.18,566.51 210.40,566.40 210.40,553.60 208.18,553.16 207.40,552.60 206.84,551.82 206.51,550.82 206.40,549.60 193.60,549.60 193.16,551.82 192.60,552.60 191.82,553.16 190.82,553.49 189.60,553.60 189.60,566.40 191.82,566.84 192.60,567.40 193.16,568.18 193.49,569.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J03" type="traffic_light" x="200.00" y="740.00" incLanes="N0_J03_0 N0_J03_1 J13_J03_0 J13_J03_1 J02_J03_0 J02_J03_1 W3_J03_0 W3_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_1_1 :J03_16_0 :J03_4_0 :J03_5_0 :J03_5_1 :J03_17_0 :J03_8_0 :J03_9_0 :J03_9_1 :J03_18_0 :J03_12_0 :J03_13_0 :J03_13_1 :J03_19_0" shape="193.60,750.40 206.40,750.40 206.84,748.18 207.40,747.40 208.18,746.84 209.18,746.51 210.40,746.40 210.40,733.60 208.18,733.16 207.40,732.60 206.84,731.82 206.51,730.82 206.40,729.60 193.60,729.60 193.16,731.82 192.60,732.60 191.82,733.16 190.82,733.49 189.60,733.60 189.60,746.40 191.82,746.84 192.60,747.40 193.16,748.18 193.49,749.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J10" type="traffic_light" x="380.00" y="200.00" incLanes="J11_J10_0 J11_J10_1 J20_J10_0 J20_J10_1 S1_J10_0 S1_J10_1 J00_J10_0 J00_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_1_1 :J10_16_0 :J10_4_0 :J10_5_0 :J10_5_1 :J10_17_0 :J10_8_0 :J10_9_0 :J10_9_1 :J10_18_0 :J10_12_0 :J10_13_0 :J10_13_1 :J10_19_0" shape="373.60,210.40 386.40,210.40 386.84,208.18 387.40,207.40 388.18,206.84 389.18,206.51 390.40,206.40 390.40,193.60 388.18,193.16 387.40,192.60 386.84,191.82 386.51,190.82 386.40,189.60 373.60,189.60 373.16,191.82 372.60,192.60 371.82,193.16 370.82,193.49 369.60,193.60 369.60,206.40 371.82,206.84 372.60,207.40 373.16,208.18 373.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J11" type="traffic_light" x="380.00" y="380.00" incLanes="J12_J11_0 J12_J11_1 J21_J11_0 J21_J11_1 J10_J11_0 J10_J11_1 J01_J11_0 J01_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_16_0 :J11_4_0 :J11_5_0 :J11_5_1 :J11_17_0 :J11_8_0 :J11_9_0 :J11_9_1 :J11_18_0 :J11_12_0 :J11_13_0 :J11_13_1 :J11_19_0" shape="373.60,390.40 386.40,390.40 386.84,388.18 387.40,387.40 388.18,386.84 389.18,386.51 390.40,386.40 390.40,373.60 388.18,373.16 387.40,372.60 386.84,371.82 386.51,370.82 386.40,369.60 373.60,369.60 373.16,371.82 372.60,372.60 371.82,373.16 370.82,373.49 369.60,373.60 369.60,386.40 371.82,386.84 372.60,387.40 373.16,388.18 373.49,389.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J12" type="traffic_light" x="380.00" y="560.00" incLanes="J13_J12_0 J13_J12_1 J22_J12_0 J22_J12_1 J11_J12_0 J11_J12_1 J02_J12_0 J02_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_1_1 :J12_16_0 :J12_4_0 :J12_5_0 :J12_5_1 :J12_17_0 :J12_8_0 :J12_9_0 :J12_9_1 :J12_18_0 :J12_12_0 :J12_13_0 :J12_13_1 :J12_19_0" shape="373.60,570.40 386.40,570.40 386.84,568.18 387.40,567.40 388.18,566.84 389.18,566.51 390.40,566.40 390.40,553.60 388.18,553.16 387.40,552.60 386.84,551.82 386.51,550.82 386.40,549.60 373.60,549.60 373.16,551.82 372.60,552.60 371.82,553.16 370.82,553.49 369.60,553.60 369.60,566.40 371.82,566.84 372.60,567.40 373.16,568.18 373.49,569.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J13" type="traffic_light" x="380.00" y="740.00" incLanes="N1_J13_0 N1_J13_1 J23_J13_0 J23_J13_1 J12_J13_0 J12_J13_1 J03_J13_0 J03_J13_1" intLanes=":J13_0_0 :J13_1_0 :J13_1_1 :J13_16_0 :J13_4_0 :J13_5_0 :J13_5_1 :J13_17_0 :J13_8_0 :J13_9_0 :J13_9_1 :J13_18_0 :J13_12_0 :J13_13_0 :J13_13_1 :J13_19_0" shape="373.60,750.40 386.40,750.40 386.84,748.18 387.40,747.40 388.18,746.84 389.18,746.51 390.40,746.40 390.40,733.60 388.18,733.16 387.40,732.60 386.84,731.82 386.51,730.82 386.40,729.60 373.60,729.60 373.16,731.82 372.60,732.60 371.82,733.16 370.82,733.49 369.60,733.60 369.60,746.40 371.82,746.84 372.60,747.40 373.16,748.18 373.49,749.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J20" type="traffic_light" x="560.00" y="200.00" incLanes="J21_J20_0 J21_J20_1 J30_J20_0 J30_J20_1 S2_J20_0 S2_J20_1 J10_J20_0 J10_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_16_0 :J20_4_0 :J20_5_0 :J20_5_1 :J20_17_0 :J20_8_0 :J20_9_0 :J20_9_1 :J20_18_0 :J20_12_0 :J20_13_0 :J20_13_1 :J20_19_0" shape="553.60,210.40 566.40,210.40 566.84,208.18 567.40,207.40 568.18,206.84 569.18,206.51 570.40,206.40 570.40,193.60 568.18,193.16 567.40,192.60 566.84,191.82 566.51,190.82 566.40,189.60 553.60,189.60 553.16,191.82 552.60,192.60 551.82,193.16 550.82,193.49 549.60,193.60 549.60,206.40 551.82,206.84 552.60,207.40 553.16,208.18 553.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J21" type="traffic_light" x="560.00" y="380.00" incLanes="J22_J21_0 J22_J21_1 J31_J21_0 J31_J21_1 J20_J21_0 J20_J21_1 J11_J21_0 J11_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_1_1 :J21_16_0 :J21_4_0 :J21_5_0 :J21_5_1 :J21_17_0 :J21_8_0 :J21_9_0 :J21_9_1 :J21_18_0 :J21_12_0 :J21_13_0 :J21_13_1 :J21_19_0" shape="553.60,390.40 566.40,390.40 566.84,388.18 567.40,387.40 568.18,386.84 569.18,386.51 570.40,386.40 570.40,373.60 568.18,373.16 567.40,372.60 566.84,371.82 566.51,370.82 566.40,369.60 553.60,369.60 553.16,371.82 552.60,372.60 551.82,373.16 550.82,373.49 549.60,373.60 549.60,386.40 551.82,386.84 552.60,387.40 553.16,388.18 553.49,389.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J22" type="traffic_light" x="560.00" y="560.00" incLanes="J23_J22_0 J23_J22_1 J32_J22_0 J32_J22_1 J21_J22_0 J21_J22_1 J12_J22_0 J12_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_16_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_17_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_18_0 :J22_12_0 :J22_13_0 :J22_13_1 :J22_19_0" shape="553.60,570.40 566.40,570.40 566.84,568.18 567.40,567.40 568.18,566.84 569.18,566.51 570.40,566.40 570.40,553.60 568.18,553.16 567.40,552.60 566.84,551.82 566.51,550.82 566.40,549.60 553.60,549.60 553.16,551.82 552.60,552.60 551.82,553.16 550.82,553.49 549.60,553.60 549.60,566.40 551.82,566.84 552.60,567.40 553.16,568.18 553.49,569.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J23" type="traffic_light" x="560.00" y="740.00" incLanes="N2_J23_0 N2_J23_1 J33_J23_0 J33_J23_1 J22_J23_0 J22_J23_1 J13_J23_0 J13_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_16_0 :J23_4_0 :J23_5_0 :J23_5_1 :J23_17_0 :J23_8_0 :J23_9_0 :J23_9_1 :J23_18_0 :J23_12_0 :J23_13_0 :J23_13_1 :J23_19_0" shape="553.60,750.40 566.40,750.40 566.84,748.18 567.40,747.40 568.18,746.84 569.18,746.51 570.40,746.40 570.40,733.60 568.18,733.16 567.40,732.60 566.84,731.82 566.51,730.82 566.40,729.60 553.60,729.60 553.16,731.82 552.60,732.60 551.82,733.16 550.82,733.49 549.60,733.60 549.60,746.40 551.82,746.84 552.60,747.40 553.16,748.18 553.49,749.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J30" type="traffic_light" x="740.00" y="200.00" incLanes="J31_J30_0 J31_J30_1 E0_J30_0 E0_J30_1 S3_J30_0 S3_J30_1 J20_J30_0 J20_J30_1" intLanes=":J30_0_0 :J30_1_0 :J30_1_1 :J30_16_0 :J30_4_0 :J30_5_0 :J30_5_1 :J30_17_0 :J30_8_0 :J30_9_0 :J30_9_1 :J30_18_0 :J30_12_0 :J30_13_0 :J30_13_1 :J30_19_0" shape="733.60,210.40 746.40,210.40 746.84,208.18 747.40,207.40 748.18,206.84 749.18,206.51 750.40,206.40 750.40,193.60 748.18,193.16 747.40,192.60 746.84,191.82 746.51,190.82 746.40,189.60 733.60,189.60 733.16,191.82 732.60,192.60 731.82,193.16 730.82,193.49 729.60,193.60 729.60,206.40 731.82,206.84 732.60,207.40 733.16,208.18 733.49,209.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J31" type="traffic_light" x="740.00" y="380.00" incLanes="J32_J31_0 J32_J31_1 E1_J31_0 E1_J31_1 J30_J31_0 J30_J31_1 J21_J31_0 J21_J31_1" intLanes=":J31_0_0 :J31_1_0 :J31_1_1 :J31_16_0 :J31_4_0 :J31_5_0 :J31_5_1 :J31_17_0 :J31_8_0 :J31_9_0 :J31_9_1 :J31_18_0 :J31_12_0 :J31_13_0 :J31_13_1 :J31_19_0" shape="733.60,390.40 746.40,390.40 746.84,388.18 747.40,387.40 748.18,386.84 749.18,386.51 750.40,386.40 750.40,373.60 748.18,373.16 747.40,372.60 746.84,371.82 746.51,370.82 746.40,369.60 733.60,369.60 733.16,371.82 732.60,372.60 731.82,373.16 730.82,373.49 729.60,373.60 729.60,386.40 731.82,386.84 732.60,387.40 733.16,388.18 733.49,389.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J32" type="traffic_light" x="740.00" y="560.00" incLanes="J33_J32_0 J33_J32_1 E2_J32_0 E2_J32_1 J31_J32_0 J31_J32_1 J22_J32_0 J22_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_16_0 :J32_4_0 :J32_5_0 :J32_5_1 :J32_17_0 :J32_8_0 :J32_9_0 :J32_9_1 :J32_18_0 :J32_12_0 :J32_13_0 :J32_13_1 :J32_19_0" shape="733.60,570.40 746.40,570.40 746.84,568.18 747.40,567.40 748.18,566.84 749.18,566.51 750.40,566.40 750.40,553.60 748.18,553.16 747.40,552.60 746.84,551.82 746.51,550.82 746.40,549.60 733.60,549.60 733.16,551.82 732.60,552.60 731.82,553.16 730.82,553.49 729.60,553.60 729.60,566.40 731.82,566.84 732.60,567.40 733.16,568.18 733.49,569.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="J33" type="traffic_light" x="740.00" y="740.00" incLanes="N3_J33_0 N3_J33_1 E3_J33_0 E3_J33_1 J32_J33_0 J32_J33_1 J23_J33_0 J23_J33_1" intLanes=":J33_0_0 :J33_1_0 :J33_1_1 :J33_16_0 :J33_4_0 :J33_5_0 :J33_5_1 :J33_17_0 :J33_8_0 :J33_9_0 :J33_9_1 :J33_18_0 :J33_12_0 :J33_13_0 :J33_13_1 :J33_19_0" shape="733.60,750.40 746.40,750.40 746.84,748.18 747.40,747.40 748.18,746.84 749.18,746.51 750.40,746.40 750.40,733.60 748.18,733.16 747.40,732.60 746.84,731.82 746.51,730.82 746.40,729.60 733.60,729.60 733.16,731.82 732.60,732.60 731.82,733.16 730.82,733.49 729.60,733.60 729.60,746.40 731.82,746.84 732.60,747.40 733.16,748.18 733.49,749.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="1000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="1000000010000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="1000011010000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="1"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000010000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="1000000010000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="1000000010000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="1"/>
    </junction>
    <junction id="N0" type="dead_end" x="200.00" y="920.00" incLanes="J03_N0_0 J03_N0_1" intLanes="" shape="200.00,920.00 206.40,920.00 200.00,920.00"/>
    <junction id="N1" type="dead_end" x="380.00" y="920.00" incLanes="J13_N1_0 J13_N1_1" intLanes="" shape="380.00,920.00 386.40,920.00 380.00,920.00"/>
    <junction id="N2" type="dead_end" x="560.00" y="920.00" incLanes="J23_N2_0 J23_N2_1" intLanes="" shape="560.00,920.00 566.40,920.00 560.00,920.00"/>
    <junction id="N3" type="dead_end" x="740.00" y="920.00" incLanes="J33_N3_0 J33_N3_1" intLanes="" shape="740.00,920.00 746.40,920.00 740.00,920.00"/>
    <junction id="S0" type="dead_end" x="200.00" y="20.00" incLanes="J00_S0_0 J00_S0_1" intLanes="" shape="200.00,20.00 193.60,20.00 200.00,20.00"/>
    <junction id="S1" type="dead_end" x="380.00" y="20.00" incLanes="J10_S1_0 J10_S1_1" intLanes="" shape="380.00,20.00 373.60,20.00 380.00,20.00"/>
    <junction id="S2" type="dead_end" x="560.00" y="20.00" incLanes="J20_S2_0 J20_S2_1" intLanes="" shape="560.00,20.00 553.60,20.00 560.00,20.00"/>
    <junction id="S3" type="dead_end" x="740.00" y="20.00" incLanes="J30_S3_0 J30_S3_1" intLanes="" shape="740.00,20.00 733.60,20.00 740.00,20.00"/>
    <junction id="W0" type="dead_end" x="20.00" y="200.00" incLanes="J00_W0_0 J00_W0_1" intLanes="" shape="20.00,200.00 20.00,206.40 20.00,200.00"/>
    <junction id="W1" type="dead_end" x="20.00" y="380.00" incLanes="J01_W1_0 J01_W1_1" intLanes="" shape="20.00,380.00 20.00,386.40 20.00,380.00"/>
    <junction id="W2" type="dead_end" x="20.00" y="560.00" incLanes="J02_W2_0 J02_W2_1" intLanes="" shape="20.00,560.00 20.00,566.40 20.00,560.00"/>
    <junction id="W3" type="dead_end" x="20.00" y="740.00" incLanes="J03_W3_0 J03_W3_1" intLanes="" shape="20.00,740.00 20.00,746.40 20.00,740.00"/>

    <junction id=":J00_16_0" type="internal" x="199.11" y="205.44" incLanes=":J00_3_0 S0_J00_0 S0_J00_1" intLanes=":J00_5_0 :J00_5_1 :J00_7_0 :J00_8_0 :J00_9_0 :J00_9_1 :J00_13_0 :J00_13_1 :J00_15_0"/>
    <junction id=":J00_17_0" type="internal" x="205.44" y="200.89" incLanes=":J00_7_0 W0_J00_0 W0_J00_1" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_9_0 :J00_9_1 :J00_11_0 :J00_12_0 :J00_13_0 :J00_13_1"/>
    <junction id=":J00_18_0" type="internal" x="200.89" y="194.56" incLanes=":J00_11_0 J01_J00_0 J01_J00_1" intLanes=":J00_0_0 :J00_1_0 :J00_1_1 :J00_5_0 :J00_5_1 :J00_7_0 :J00_13_0 :J00_13_1 :J00_15_0"/>
    <junction id=":J00_19_0" type="internal" x="194.56" y="199.11" incLanes=":J00_15_0 J10_J00_0 J10_J00_1" intLanes=":J00_1_0 :J00_1_1 :J00_3_0 :J00_4_0 :J00_5_0 :J00_5_1 :J00_9_0 :J00_9_1 :J00_11_0"/>
    <junction id=":J01_16_0" type="internal" x="199.11" y="385.44" incLanes=":J01_3_0 J00_J01_0 J00_J01_1" intLanes=":J01_5_0 :J01_5_1 :J01_7_0 :J01_8_0 :J01_9_0 :J01_9_1 :J01_13_0 :J01_13_1 :J01_15_0"/>
    <junction id=":J01_17_0" type="internal" x="205.44" y="380.89" incLanes=":J01_7_0 W1_J01_0 W1_J01_1" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_9_0 :J01_9_1 :J01_11_0 :J01_12_0 :J01_13_0 :J01_13_1"/>
    <junction id=":J01_18_0" type="internal" x="200.89" y="374.56" incLanes=":J01_11_0 J02_J01_0 J02_J01_1" intLanes=":J01_0_0 :J01_1_0 :J01_1_1 :J01_5_0 :J01_5_1 :J01_7_0 :J01_13_0 :J01_13_1 :J01_15_0"/>
    <junction id=":J01_19_0" type="internal" x="194.56" y="379.11" incLanes=":J01_15_0 J11_J01_0 J11_J01_1" intLanes=":J01_1_0 :J01_1_1 :J01_3_0 :J01_4_0 :J01_5_0 :J01_5_1 :J01_9_0 :J01_9_1 :J01_11_0"/>
    <junction id=":J02_16_0" type="internal" x="199.11" y="565.44" incLanes=":J02_3_0 J01_J02_0 J01_J02_1" intLanes=":J02_5_0 :J02_5_1 :J02_7_0 :J02_8_0 :J02_9_0 :J02_9_1 :J02_13_0 :J02_13_1 :J02_15_0"/>
    <junction id=":J02_17_0" type="internal" x="205.44" y="560.89" incLanes=":J02_7_0 W2_J02_0 W2_J02_1" intLanes=":J02_1_0 :J02_1_1 :J02_3_0 :J02_9_0 :J02_9_1 :J02_11_0 :J02_12_0 :J02_13_0 :J02_13_1"/>
    <junction id=":J02_18_0" type="internal" x="200.89" y="554.56" incLanes=":J02_11_0 J03_J02_0 J03_J02_1" intLanes=":J02_0_0 :J02_1_0 :J02_1_1 :J02_5_0 :J02_5_1 :J02_7_0 :J02_13_0 :J02_13_1 :J02_15_0"/>
    <junction id=":J02_19_0" type="internal" x="194.56" y="559.11" incLanes=":J02_15_0 J12_J02_0 J12_J02_1" intLanes=":J02_1_0 :J02_1_1 :J02_3_0 :J02_4_0 :J02_5_0 :J02_5_1 :J02_9_0 :J02_9_1 :J02_11_0"/>
    <junction id=":J03_16_0" type="internal" x="199.11" y="745.44" incLanes=":J03_3_0 J02_J03_0 J02_J03_1" intLanes=":J03_5_0 :J03_5_1 :J03_7_0 :J03_8_0 :J03_9_0 :J03_9_1 :J03_13_0 :J03_13_1 :J03_15_0"/>
    <junction id=":J03_17_0" type="internal" x="205.44" y="740.89" incLanes=":J03_7_0 W3_J03_0 W3_J03_1" intLanes=":J03_1_0 :J03_1_1 :J03_3_0 :J03_9_0 :J03_9_1 :J03_11_0 :J03_12_0 :J03_13_0 :J03_13_1"/>
    <junction id=":J03_18_0" type="internal" x="200.89" y="734.56" incLanes=":J03_11_0 N0_J03_0 N0_J03_1" intLanes=":J03_0_0 :J03_1_0 :J03_1_1 :J03_5_0 :J03_5_1 :J03_7_0 :J03_13_0 :J03_13_1 :J03_15_0"/>
    <junction id=":J03_19_0" type="internal" x="194.56" y="739.11" incLanes=":J03_15_0 J13_J03_0 J13_J03_1" intLanes=":J03_1_0 :J03_1_1 :J03_3_0 :J03_4_0 :J03_5_0 :J03_5_1 :J03_9_0 :J03_9_1 :J03_11_0"/>
    <junction id=":J10_16_0" type="internal" x="379.11" y="205.44" incLanes=":J10_3_0 S1_J10_0 S1_J10_1" intLanes=":J10_5_0 :J10_5_1 :J10_7_0 :J10_8_0 :J10_9_0 :J10_9_1 :J10_13_0 :J10_13_1 :J10_15_0"/>
    <junction id=":J10_17_0" type="internal" x="385.44" y="200.89" incLanes=":J10_7_0 J00_J10_0 J00_J10_1" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_9_0 :J10_9_1 :J10_11_0 :J10_12_0 :J10_13_0 :J10_13_1"/>
    <junction id=":J10_18_0" type="internal" x="380.89" y="194.56" incLanes=":J10_11_0 J11_J10_0 J11_J10_1" intLanes=":J10_0_0 :J10_1_0 :J10_1_1 :J10_5_0 :J10_5_1 :J10_7_0 :J10_13_0 :J10_13_1 :J10_15_0"/>
    <junction id=":J10_19_0" type="internal" x="374.56" y="199.11" incLanes=":J10_15_0 J20_J10_0 J20_J10_1" intLanes=":J10_1_0 :J10_1_1 :J10_3_0 :J10_4_0 :J10_5_0 :J10_5_1 :J10_9_0 :J10_9_1 :J10_11_0"/>
    <junction id=":J11_16_0" type="internal" x="379.11" y="385.44" incLanes=":J11_3_0 J10_J11_0 J10_J11_1" intLanes=":J11_5_0 :J11_5_1 :J11_7_0 :J11_8_0 :J11_9_0 :J11_9_1 :J11_13_0 :J11_13_1 :J11_15_0"/>
    <junction id=":J11_17_0" type="internal" x="385.44" y="380.89" incLanes=":J11_7_0 J01_J11_0 J01_J11_1" intLanes=":J11_1_0 :J11_1_1 :J11_3_0 :J11_9_0 :J11_9_1 :J11_11_0 :J11_12_0 :J11_13_0 :J11_13_1"/>
    <junction id=":J11_18_0" type="internal" x="380.89" y="374.56" incLanes=":J11_11_0 J12_J11_0 J12_J11_1" intLanes=":J11_0_0 :J11_1_0 :J11_1_1 :J11_5_0 :J11_5_1 :J11_7_0 :J11_13_0 :J11_13_1 :J11_15_0"/>
    <junction id=":J11_19_0" type="internal" x="374.56" y="379.11" incLanes=":J11_15_0 J21_J11_0 J21_J11_1" intLanes=":J11_1_0 :J11_1_1 :J11_3_0 :J11_4_0 :J11_5_0 :J11_5_1 :J11_9_0 :J11_9_1 :J11_11_0"/>
    <junction id=":J12_16_0" type="internal" x="379.11" y="565.44" incLanes=":J12_3_0 J11_J12_0 J11_J12_1" intLanes=":J12_5_0 :J12_5_1 :J12_7_0 :J12_8_0 :J12_9_0 :J12_9_1 :J12_13_0 :J12_13_1 :J12_15_0"/>
    <junction id=":J12_17_0" type="internal" x="385.44" y="560.89" incLanes=":J12_7_0 J02_J12_0 J02_J12_1" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_9_0 :J12_9_1 :J12_11_0 :J12_12_0 :J12_13_0 :J12_13_1"/>
    <junction id=":J12_18_0" type="internal" x="380.89" y="554.56" incLanes=":J12_11_0 J13_J12_0 J13_J12_1" intLanes=":J12_0_0 :J12_1_0 :J12_1_1 :J12_5_0 :J12_5_1 :J12_7_0 :J12_13_0 :J12_13_1 :J12_15_0"/>
    <junction id=":J12_19_0" type="internal" x="374.56" y="559.11" incLanes=":J12_15_0 J22_J12_0 J22_J12_1" intLanes=":J12_1_0 :J12_1_1 :J12_3_0 :J12_4_0 :J12_5_0 :J12_5_1 :J12_9_0 :J12_9_1 :J12_11_0"/>
    <junction id=":J13_16_0" type="internal" x="379.11" y="745.44" incLanes=":J13_3_0 J12_J13_0 J12_J13_1" intLanes=":J13_5_0 :J13_5_1 :J13_7_0 :J13_8_0 :J13_9_0 :J13_9_1 :J13_13_0 :J13_13_1 :J13_15_0"/>
    <junction id=":J13_17_0" type="internal" x="385.44" y="740.89" incLanes=":J13_7_0 J03_J13_0 J03_J13_1" intLanes=":J13_1_0 :J13_1_1 :J13_3_0 :J13_9_0 :J13_9_1 :J13_11_0 :J13_12_0 :J13_13_0 :J13_13_1"/>
    <junction id=":J13_18_0" type="internal" x="380.89" y="734.56" incLanes=":J13_11_0 N1_J13_0 N1_J13_1" intLanes=":J13_0_0 :J13_1_0 :J13_1_1 :J13_5_0 :J13_5_1 :J13_7_0 :J13_13_0 :J13_13_1 :J13_15_0"/>
    <junction id=":J13_19_0" type="internal" x="374.56" y="739.11" incLanes=":J13_15_0 J23_J13_0 J23_J13_1" intLanes=":J13_1_0 :J13_1_1 :J13_3_0 :J13_4_0 :J13_5_0 :J13_5_1 :J13_9_0 :J13_9_1 :J13_11_0"/>
    <junction id=":J20_16_0" type="internal" x="559.11" y="205.44" incLanes=":J20_3_0 S2_J20_0 S2_J20_1" intLanes=":J20_5_0 :J20_5_1 :J20_7_0 :J20_8_0 :J20_9_0 :J20_9_1 :J20_13_0 :J20_13_1 :J20_15_0"/>
    <junction id=":J20_17_0" type="internal" x="565.44" y="200.89" incLanes=":J20_7_0 J10_J20_0 J10_J20_1" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_9_0 :J20_9_1 :J20_11_0 :J20_12_0 :J20_13_0 :J20_13_1"/>
    <junction id=":J20_18_0" type="internal" x="560.89" y="194.56" incLanes=":J20_11_0 J21_J20_0 J21_J20_1" intLanes=":J20_0_0 :J20_1_0 :J20_1_1 :J20_5_0 :J20_5_1 :J20_7_0 :J20_13_0 :J20_13_1 :J20_15_0"/>
    <junction id=":J20_19_0" type="internal" x="554.56" y="199.11" incLanes=":J20_15_0 J30_J20_0 J30_J20_1" intLanes=":J20_1_0 :J20_1_1 :J20_3_0 :J20_4_0 :J20_5_0 :J20_5_1 :J20_9_0 :J20_9_1 :J20_11_0"/>
    <junction id=":J21_16_0" type="internal" x="559.11" y="385.44" incLanes=":J21_3_0 J20_J21_0 J20_J21_1" intLanes=":J21_5_0 :J21_5_1 :J21_7_0 :J21_8_0 :J21_9_0 :J21_9_1 :J21_13_0 :J21_13_1 :J21_15_0"/>
    <junction id=":J21_17_0" type="internal" x="565.44" y="380.89" incLanes=":J21_7_0 J11_J21_0 J11_J21_1" intLanes=":J21_1_0 :J21_1_1 :J21_3_0 :J21_9_0 :J21_9_1 :J21_11_0 :J21_12_0 :J21_13_0 :J21_13_1"/>
    <junction id=":J21_18_0" type="internal" x="560.89" y="374.56" incLanes=":J21_11_0 J22_J21_0 J22_J21_1" intLanes=":J21_0_0 :J21_1_0 :J21_1_1 :J21_5_0 :J21_5_1 :J21_7_0 :J21_13_0 :J21_13_1 :J21_15_0"/>
    <junction id=":J21_19_0" type="internal" x="554.56" y="379.11" incLanes=":J21_15_0 J31_J21_0 J31_J21_1" intLanes=":J21_1_0 :J21_1_1 :J21_3_0 :J21_4_0 :J21_5_0 :J21_5_1 :J21_9_0 :J21_9_1 :J21_11_0"/>
    <junction id=":J22_16_0" type="internal" x="559.11" y="565.44" incLanes=":J22_3_0 J21_J22_0 J21_J22_1" intLanes=":J22_5_0 :J22_5_1 :J22_7_0 :J22_8_0 :J22_9_0 :J22_9_1 :J22_13_0 :J22_13_1 :J22_15_0"/>
    <junction id=":J22_17_0" type="internal" x="565.44" y="560.89" incLanes=":J22_7_0 J12_J22_0 J12_J22_1" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_9_0 :J22_9_1 :J22_11_0 :J22_12_0 :J22_13_0 :J22_13_1"/>
    <junction id=":J22_18_0" type="internal" x="560.89" y="554.56" incLanes=":J22_11_0 J23_J22_0 J23_J22_1" intLanes=":J22_0_0 :J22_1_0 :J22_1_1 :J22_5_0 :J22_5_1 :J22_7_0 :J22_13_0 :J22_13_1 :J22_15_0"/>
    <junction id=":J22_19_0" type="internal" x="554.56" y="559.11" incLanes=":J22_15_0 J32_J22_0 J32_J22_1" intLanes=":J22_1_0 :J22_1_1 :J22_3_0 :J22_4_0 :J22_5_0 :J22_5_1 :J22_9_0 :J22_9_1 :J22_11_0"/>
    <junction id=":J23_16_0" type="internal" x="559.11" y="745.44" incLanes=":J23_3_0 J22_J23_0 J22_J23_1" intLanes=":J23_5_0 :J23_5_1 :J23_7_0 :J23_8_0 :J23_9_0 :J23_9_1 :J23_13_0 :J23_13_1 :J23_15_0"/>
    <junction id=":J23_17_0" type="internal" x="565.44" y="740.89" incLanes=":J23_7_0 J13_J23_0 J13_J23_1" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_9_0 :J23_9_1 :J23_11_0 :J23_12_0 :J23_13_0 :J23_13_1"/>
    <junction id=":J23_18_0" type="internal" x="560.89" y="734.56" incLanes=":J23_11_0 N2_J23_0 N2_J23_1" intLanes=":J23_0_0 :J23_1_0 :J23_1_1 :J23_5_0 :J23_5_1 :J23_7_0 :J23_13_0 :J23_13_1 :J23_15_0"/>
    <junction id=":J23_19_0" type="internal" x="554.56" y="739.11" incLanes=":J23_15_0 J33_J23_0 J33_J23_1" intLanes=":J23_1_0 :J23_1_1 :J23_3_0 :J23_4_0 :J23_5_0 :J23_5_1 :J23_9_0 :J23_9_1 :J23_11_0"/>
    <junction id=":J30_16_0" type="internal" x="739.11" y="205.44" incLanes=":J30_3_0 S3_J30_0 S3_J30_1" intLanes=":J30_5_0 :J30_5_1 :J30_7_0 :J30_8_0 :J30_9_0 :J30_9_1 :J30_13_0 :J30_13_1 :J30_15_0"/>
    <junction id=":J30_17_0" type="internal" x="745.44" y="200.89" incLanes=":J30_7_0 J20_J30_0 J20_J30_1" intLanes=":J30_1_0 :J30_1_1 :J30_3_0 :J30_9_0 :J30_9_1 :J30_11_0 :J30_12_0 :J30_13_0 :J30_13_1"/>
    <junction id=":J30_18_0" type="internal" x="740.89" y="194.56" incLanes=":J30_11_0 J31_J30_0 J31_J30_1" intLanes=":J30_0_0 :J30_1_0 :J30_1_1 :J30_5_0 :J30_5_1 :J30_7_0 :J30_13_0 :J30_13_1 :J30_15_0"/>
    <junction id=":J30_19_0" type="internal" x="734.56" y="199.11" incLanes=":J30_15_0 E0_J30_0 E0_J30_1" intLanes=":J30_1_0 :J30_1_1 :J30_3_0 :J30_4_0 :J30_5_0 :J30_5_1 :J30_9_0 :J30_9_1 :J30_11_0"/>
    <junction id=":J31_16_0" type="internal" x="739.11" y="385.44" incLanes=":J31_3_0 J30_J31_0 J30_J31_1" intLanes=":J31_5_0 :J31_5_1 :J31_7_0 :J31_8_0 :J31_9_0 :J31_9_1 :J31_13_0 :J31_13_1 :J31_15_0"/>
    <junction id=":J31_17_0" type="internal" x="745.44" y="380.89" incLanes=":J31_7_0 J21_J31_0 J21_J31_1" intLanes=":J31_1_0 :J31_1_1 :J31_3_0 :J31_9_0 :J31_9_1 :J31_11_0 :J31_12_0 :J31_13_0 :J31_13_1"/>
    <junction id=":J31_18_0" type="internal" x="740.89" y="374.56" incLanes=":J31_11_0 J32_J31_0 J32_J31_1" intLanes=":J31_0_0 :J31_1_0 :J31_1_1 :J31_5_0 :J31_5_1 :J31_7_0 :J31_13_0 :J31_13_1 :J31_15_0"/>
    <junction id=":J31_19_0" type="internal" x="734.56" y="379.11" incLanes=":J31_15_0 E1_J31_0 E1_J31_1" intLanes=":J31_1_0 :J31_1_1 :J31_3_0 :J31_4_0 :J31_5_0 :J31_5_1 :J31_9_0 :J31_9_1 :J31_11_0"/>
    <junction id=":J32_16_0" type="internal" x="739.11" y="565.44" incLanes=":J32_3_0 J31_J32_0 J31_J32_1" intLanes=":J32_5_0 :J32_5_1 :J32_7_0 :J32_8_0 :J32_9_0 :J32_9_1 :J32_13_0 :J32_13_1 :J32_15_0"/>
    <junction id=":J32_17_0" type="internal" x="745.44" y="560.89" incLanes=":J32_7_0 J22_J32_0 J22_J32_1" intLanes=":J32_1_0 :J32_1_1 :J32_3_0 :J32_9_0 :J32_9_1 :J32_11_0 :J32_12_0 :J32_13_0 :J32_13_1"/>
    <junction id=":J32_18_0" type="internal" x="740.89" y="554.56" incLanes=":J32_11_0 J33_J32_0 J33_J32_1" intLanes=":J32_0_0 :J32_1_0 :J32_1_1 :J32_5_0 :J32_5_1 :J32_7_0 :J32_13_0 :J32_13_1 :J32_15_0"/>
    <junction id=":J32_19_0" type="internal" x="734.56" y="559.11" incLanes=":J32_15_0 E2_J32_0 E2_J32_1" intLanes=":J32_1_0 :J32_1_1 :J32_3_0 :J32_4_0 :J32_5_0 :J32_5_1 :J32_9_0 :J32_9_1 :J32_11_0"/>
    <junction id=":J33_16_0" type="internal" x="739.11" y="745.44" incLanes=":J33_3_0 J32_J33_0 J32_J33_1" intLanes=":J33_5_0 :J33_5_1 :J33_7_0 :J33_8_0 :J33_9_0 :J33_9_1 :J33_13_0 :J33_13_1 :J33_15_0"/>
    <junction id=":J33_17_0" type="internal" x="745.44" y="740.89" incLanes=":J33_7_0 J23_J33_0 J23_J33_1" intLanes=":J33_1_0 :J33_1_1 :J33_3_0 :J33_9_0 :J33_9_1 :J33_11_0 :J33_12_0 :J33_13_0 :J33_13_1"/>
    <junction id=":J33_18_0" type="internal" x="740.89" y="734.56" incLanes=":J33_11_0 N3_J33_0 N3_J33_1" intLanes=":J33_0_0 :J33_1_0 :J33_1_1 :J33_5_0 :J33_5_1 :J33_7_0 :J33_13_0 :J33_13_1 :J33_15_0"/>
    <junction id=":J33_19_0" type="internal" x="734.56" y="739.11" incLanes=":J33_15_0 E3_J33_0 E3_J33_1" intLanes=":J33_1_0 :J33_1_1 :J33_3_0 :J33_4_0 :J33_5_0 :J33_5_1 :J33_9_0 :J33_9_1 :J33_11_0"/>

    <connection from="E0_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_4_0" tl="J30" linkIndex="4" dir="r" state="o"/>
    <connection from="E0_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_5_0" tl="J30" linkIndex="5" dir="s" state="o"/>
    <connection from="E0_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_5_1" tl="J30" linkIndex="6" dir="s" state="o"/>
    <connection from="E0_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_7_0" tl="J30" linkIndex="7" dir="l" state="o"/>
    <connection from="E1_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_4_0" tl="J31" linkIndex="4" dir="r" state="o"/>
    <connection from="E1_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_5_0" tl="J31" linkIndex="5" dir="s" state="o"/>
    <connection from="E1_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_5_1" tl="J31" linkIndex="6" dir="s" state="o"/>
    <connection from="E1_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_7_0" tl="J31" linkIndex="7" dir="l" state="o"/>
    <connection from="E2_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_4_0" tl="J32" linkIndex="4" dir="r" state="o"/>
    <connection from="E2_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_5_0" tl="J32" linkIndex="5" dir="s" state="o"/>
    <connection from="E2_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_5_1" tl="J32" linkIndex="6" dir="s" state="o"/>
    <connection from="E2_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_7_0" tl="J32" linkIndex="7" dir="l" state="o"/>
    <connection from="E3_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_4_0" tl="J33" linkIndex="4" dir="r" state="o"/>
    <connection from="E3_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_5_0" tl="J33" linkIndex="5" dir="s" state="o"/>
    <connection from="E3_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_5_1" tl="J33" linkIndex="6" dir="s" state="o"/>
    <connection from="E3_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_7_0" tl="J33" linkIndex="7" dir="l" state="o"/>
    <connection from="J00_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_8_0" tl="J01" linkIndex="8" dir="r" state="O"/>
    <connection from="J00_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_9_0" tl="J01" linkIndex="9" dir="s" state="O"/>
    <connection from="J00_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_9_1" tl="J01" linkIndex="10" dir="s" state="O"/>
    <connection from="J00_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_11_0" tl="J01" linkIndex="11" dir="l" state="o"/>
    <connection from="J00_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_12_0" tl="J10" linkIndex="12" dir="r" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_13_0" tl="J10" linkIndex="13" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_13_1" tl="J10" linkIndex="14" dir="s" state="o"/>
    <connection from="J00_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_15_0" tl="J10" linkIndex="15" dir="l" state="o"/>
    <connection from="J01_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_0_0" tl="J00" linkIndex="0" dir="r" state="O"/>
    <connection from="J01_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_1_0" tl="J00" linkIndex="1" dir="s" state="O"/>
    <connection from="J01_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_1_1" tl="J00" linkIndex="2" dir="s" state="O"/>
    <connection from="J01_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_3_0" tl="J00" linkIndex="3" dir="l" state="o"/>
    <connection from="J01_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_8_0" tl="J02" linkIndex="8" dir="r" state="O"/>
    <connection from="J01_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_9_0" tl="J02" linkIndex="9" dir="s" state="O"/>
    <connection from="J01_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_9_1" tl="J02" linkIndex="10" dir="s" state="O"/>
    <connection from="J01_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_11_0" tl="J02" linkIndex="11" dir="l" state="o"/>
    <connection from="J01_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_12_0" tl="J11" linkIndex="12" dir="r" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_13_0" tl="J11" linkIndex="13" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_13_1" tl="J11" linkIndex="14" dir="s" state="o"/>
    <connection from="J01_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_15_0" tl="J11" linkIndex="15" dir="l" state="o"/>
    <connection from="J02_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_0_0" tl="J01" linkIndex="0" dir="r" state="O"/>
    <connection from="J02_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_1_0" tl="J01" linkIndex="1" dir="s" state="O"/>
    <connection from="J02_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_1_1" tl="J01" linkIndex="2" dir="s" state="O"/>
    <connection from="J02_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_3_0" tl="J01" linkIndex="3" dir="l" state="o"/>
    <connection from="J02_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_8_0" tl="J03" linkIndex="8" dir="r" state="O"/>
    <connection from="J02_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_9_0" tl="J03" linkIndex="9" dir="s" state="O"/>
    <connection from="J02_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_9_1" tl="J03" linkIndex="10" dir="s" state="O"/>
    <connection from="J02_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_11_0" tl="J03" linkIndex="11" dir="l" state="o"/>
    <connection from="J02_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_12_0" tl="J12" linkIndex="12" dir="r" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_13_0" tl="J12" linkIndex="13" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_13_1" tl="J12" linkIndex="14" dir="s" state="o"/>
    <connection from="J02_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_15_0" tl="J12" linkIndex="15" dir="l" state="o"/>
    <connection from="J03_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_0_0" tl="J02" linkIndex="0" dir="r" state="O"/>
    <connection from="J03_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_1_0" tl="J02" linkIndex="1" dir="s" state="O"/>
    <connection from="J03_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_1_1" tl="J02" linkIndex="2" dir="s" state="O"/>
    <connection from="J03_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_3_0" tl="J02" linkIndex="3" dir="l" state="o"/>
    <connection from="J03_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_12_0" tl="J13" linkIndex="12" dir="r" state="o"/>
    <connection from="J03_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_13_0" tl="J13" linkIndex="13" dir="s" state="o"/>
    <connection from="J03_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_13_1" tl="J13" linkIndex="14" dir="s" state="o"/>
    <connection from="J03_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_15_0" tl="J13" linkIndex="15" dir="l" state="o"/>
    <connection from="J10_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_4_0" tl="J00" linkIndex="4" dir="r" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="0" toLane="0" via=":J00_5_0" tl="J00" linkIndex="5" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_5_1" tl="J00" linkIndex="6" dir="s" state="o"/>
    <connection from="J10_J00" to="J00_S0" fromLane="1" toLane="1" via=":J00_7_0" tl="J00" linkIndex="7" dir="l" state="o"/>
    <connection from="J10_J11" to="J11_J21" fromLane="0" toLane="0" via=":J11_8_0" tl="J11" linkIndex="8" dir="r" state="O"/>
    <connection from="J10_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_9_0" tl="J11" linkIndex="9" dir="s" state="O"/>
    <connection from="J10_J11" to="J11_J12" fromLane="1" toLane="1" via=":J11_9_1" tl="J11" linkIndex="10" dir="s" state="O"/>
    <connection from="J10_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_11_0" tl="J11" linkIndex="11" dir="l" state="o"/>
    <connection from="J10_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_12_0" tl="J20" linkIndex="12" dir="r" state="o"/>
    <connection from="J10_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_13_0" tl="J20" linkIndex="13" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_13_1" tl="J20" linkIndex="14" dir="s" state="o"/>
    <connection from="J10_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_15_0" tl="J20" linkIndex="15" dir="l" state="o"/>
    <connection from="J11_J01" to="J01_J02" fromLane="0" toLane="0" via=":J01_4_0" tl="J01" linkIndex="4" dir="r" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="0" toLane="0" via=":J01_5_0" tl="J01" linkIndex="5" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_W1" fromLane="1" toLane="1" via=":J01_5_1" tl="J01" linkIndex="6" dir="s" state="o"/>
    <connection from="J11_J01" to="J01_J00" fromLane="1" toLane="1" via=":J01_7_0" tl="J01" linkIndex="7" dir="l" state="o"/>
    <connection from="J11_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_0_0" tl="J10" linkIndex="0" dir="r" state="O"/>
    <connection from="J11_J10" to="J10_S1" fromLane="0" toLane="0" via=":J10_1_0" tl="J10" linkIndex="1" dir="s" state="O"/>
    <connection from="J11_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_1_1" tl="J10" linkIndex="2" dir="s" state="O"/>
    <connection from="J11_J10" to="J10_J20" fromLane="1" toLane="1" via=":J10_3_0" tl="J10" linkIndex="3" dir="l" state="o"/>
    <connection from="J11_J12" to="J12_J22" fromLane="0" toLane="0" via=":J12_8_0" tl="J12" linkIndex="8" dir="r" state="O"/>
    <connection from="J11_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_9_0" tl="J12" linkIndex="9" dir="s" state="O"/>
    <connection from="J11_J12" to="J12_J13" fromLane="1" toLane="1" via=":J12_9_1" tl="J12" linkIndex="10" dir="s" state="O"/>
    <connection from="J11_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_11_0" tl="J12" linkIndex="11" dir="l" state="o"/>
    <connection from="J11_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_12_0" tl="J21" linkIndex="12" dir="r" state="o"/>
    <connection from="J11_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_13_0" tl="J21" linkIndex="13" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_13_1" tl="J21" linkIndex="14" dir="s" state="o"/>
    <connection from="J11_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_15_0" tl="J21" linkIndex="15" dir="l" state="o"/>
    <connection from="J12_J02" to="J02_J03" fromLane="0" toLane="0" via=":J02_4_0" tl="J02" linkIndex="4" dir="r" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="0" toLane="0" via=":J02_5_0" tl="J02" linkIndex="5" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_W2" fromLane="1" toLane="1" via=":J02_5_1" tl="J02" linkIndex="6" dir="s" state="o"/>
    <connection from="J12_J02" to="J02_J01" fromLane="1" toLane="1" via=":J02_7_0" tl="J02" linkIndex="7" dir="l" state="o"/>
    <connection from="J12_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_0_0" tl="J11" linkIndex="0" dir="r" state="O"/>
    <connection from="J12_J11" to="J11_J10" fromLane="0" toLane="0" via=":J11_1_0" tl="J11" linkIndex="1" dir="s" state="O"/>
    <connection from="J12_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_1_1" tl="J11" linkIndex="2" dir="s" state="O"/>
    <connection from="J12_J11" to="J11_J21" fromLane="1" toLane="1" via=":J11_3_0" tl="J11" linkIndex="3" dir="l" state="o"/>
    <connection from="J12_J13" to="J13_J23" fromLane="0" toLane="0" via=":J13_8_0" tl="J13" linkIndex="8" dir="r" state="O"/>
    <connection from="J12_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_9_0" tl="J13" linkIndex="9" dir="s" state="O"/>
    <connection from="J12_J13" to="J13_N1" fromLane="1" toLane="1" via=":J13_9_1" tl="J13" linkIndex="10" dir="s" state="O"/>
    <connection from="J12_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_11_0" tl="J13" linkIndex="11" dir="l" state="o"/>
    <connection from="J12_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_12_0" tl="J22" linkIndex="12" dir="r" state="o"/>
    <connection from="J12_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_13_0" tl="J22" linkIndex="13" dir="s" state="o"/>
    <connection from="J12_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_13_1" tl="J22" linkIndex="14" dir="s" state="o"/>
    <connection from="J12_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_15_0" tl="J22" linkIndex="15" dir="l" state="o"/>
    <connection from="J13_J03" to="J03_N0" fromLane="0" toLane="0" via=":J03_4_0" tl="J03" linkIndex="4" dir="r" state="o"/>
    <connection from="J13_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_5_0" tl="J03" linkIndex="5" dir="s" state="o"/>
    <connection from="J13_J03" to="J03_W3" fromLane="1" toLane="1" via=":J03_5_1" tl="J03" linkIndex="6" dir="s" state="o"/>
    <connection from="J13_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_7_0" tl="J03" linkIndex="7" dir="l" state="o"/>
    <connection from="J13_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_0_0" tl="J12" linkIndex="0" dir="r" state="O"/>
    <connection from="J13_J12" to="J12_J11" fromLane="0" toLane="0" via=":J12_1_0" tl="J12" linkIndex="1" dir="s" state="O"/>
    <connection from="J13_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_1_1" tl="J12" linkIndex="2" dir="s" state="O"/>
    <connection from="J13_J12" to="J12_J22" fromLane="1" toLane="1" via=":J12_3_0" tl="J12" linkIndex="3" dir="l" state="o"/>
    <connection from="J13_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_12_0" tl="J23" linkIndex="12" dir="r" state="o"/>
    <connection from="J13_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_13_0" tl="J23" linkIndex="13" dir="s" state="o"/>
    <connection from="J13_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_13_1" tl="J23" linkIndex="14" dir="s" state="o"/>
    <connection from="J13_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_15_0" tl="J23" linkIndex="15" dir="l" state="o"/>
    <connection from="J20_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_4_0" tl="J10" linkIndex="4" dir="r" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="0" toLane="0" via=":J10_5_0" tl="J10" linkIndex="5" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_5_1" tl="J10" linkIndex="6" dir="s" state="o"/>
    <connection from="J20_J10" to="J10_S1" fromLane="1" toLane="1" via=":J10_7_0" tl="J10" linkIndex="7" dir="l" state="o"/>
    <connection from="J20_J21" to="J21_J31" fromLane="0" toLane="0" via=":J21_8_0" tl="J21" linkIndex="8" dir="r" state="O"/>
    <connection from="J20_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_9_0" tl="J21" linkIndex="9" dir="s" state="O"/>
    <connection from="J20_J21" to="J21_J22" fromLane="1" toLane="1" via=":J21_9_1" tl="J21" linkIndex="10" dir="s" state="O"/>
    <connection from="J20_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_11_0" tl="J21" linkIndex="11" dir="l" state="o"/>
    <connection from="J20_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_12_0" tl="J30" linkIndex="12" dir="r" state="o"/>
    <connection from="J20_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_13_0" tl="J30" linkIndex="13" dir="s" state="o"/>
    <connection from="J20_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_13_1" tl="J30" linkIndex="14" dir="s" state="o"/>
    <connection from="J20_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_15_0" tl="J30" linkIndex="15" dir="l" state="o"/>
    <connection from="J21_J11" to="J11_J12" fromLane="0" toLane="0" via=":J11_4_0" tl="J11" linkIndex="4" dir="r" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="0" toLane="0" via=":J11_5_0" tl="J11" linkIndex="5" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J01" fromLane="1" toLane="1" via=":J11_5_1" tl="J11" linkIndex="6" dir="s" state="o"/>
    <connection from="J21_J11" to="J11_J10" fromLane="1" toLane="1" via=":J11_7_0" tl="J11" linkIndex="7" dir="l" state="o"/>
    <connection from="J21_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_0_0" tl="J20" linkIndex="0" dir="r" state="O"/>
    <connection from="J21_J20" to="J20_S2" fromLane="0" toLane="0" via=":J20_1_0" tl="J20" linkIndex="1" dir="s" state="O"/>
    <connection from="J21_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_1_1" tl="J20" linkIndex="2" dir="s" state="O"/>
    <connection from="J21_J20" to="J20_J30" fromLane="1" toLane="1" via=":J20_3_0" tl="J20" linkIndex="3" dir="l" state="o"/>
    <connection from="J21_J22" to="J22_J32" fromLane="0" toLane="0" via=":J22_8_0" tl="J22" linkIndex="8" dir="r" state="O"/>
    <connection from="J21_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_9_0" tl="J22" linkIndex="9" dir="s" state="O"/>
    <connection from="J21_J22" to="J22_J23" fromLane="1" toLane="1" via=":J22_9_1" tl="J22" linkIndex="10" dir="s" state="O"/>
    <connection from="J21_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_11_0" tl="J22" linkIndex="11" dir="l" state="o"/>
    <connection from="J21_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_12_0" tl="J31" linkIndex="12" dir="r" state="o"/>
    <connection from="J21_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_13_0" tl="J31" linkIndex="13" dir="s" state="o"/>
    <connection from="J21_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_13_1" tl="J31" linkIndex="14" dir="s" state="o"/>
    <connection from="J21_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_15_0" tl="J31" linkIndex="15" dir="l" state="o"/>
    <connection from="J22_J12" to="J12_J13" fromLane="0" toLane="0" via=":J12_4_0" tl="J12" linkIndex="4" dir="r" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="0" toLane="0" via=":J12_5_0" tl="J12" linkIndex="5" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J02" fromLane="1" toLane="1" via=":J12_5_1" tl="J12" linkIndex="6" dir="s" state="o"/>
    <connection from="J22_J12" to="J12_J11" fromLane="1" toLane="1" via=":J12_7_0" tl="J12" linkIndex="7" dir="l" state="o"/>
    <connection from="J22_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_0_0" tl="J21" linkIndex="0" dir="r" state="O"/>
    <connection from="J22_J21" to="J21_J20" fromLane="0" toLane="0" via=":J21_1_0" tl="J21" linkIndex="1" dir="s" state="O"/>
    <connection from="J22_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_1_1" tl="J21" linkIndex="2" dir="s" state="O"/>
    <connection from="J22_J21" to="J21_J31" fromLane="1" toLane="1" via=":J21_3_0" tl="J21" linkIndex="3" dir="l" state="o"/>
    <connection from="J22_J23" to="J23_J33" fromLane="0" toLane="0" via=":J23_8_0" tl="J23" linkIndex="8" dir="r" state="O"/>
    <connection from="J22_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_9_0" tl="J23" linkIndex="9" dir="s" state="O"/>
    <connection from="J22_J23" to="J23_N2" fromLane="1" toLane="1" via=":J23_9_1" tl="J23" linkIndex="10" dir="s" state="O"/>
    <connection from="J22_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_11_0" tl="J23" linkIndex="11" dir="l" state="o"/>
    <connection from="J22_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_12_0" tl="J32" linkIndex="12" dir="r" state="o"/>
    <connection from="J22_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_13_0" tl="J32" linkIndex="13" dir="s" state="o"/>
    <connection from="J22_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_13_1" tl="J32" linkIndex="14" dir="s" state="o"/>
    <connection from="J22_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_15_0" tl="J32" linkIndex="15" dir="l" state="o"/>
    <connection from="J23_J13" to="J13_N1" fromLane="0" toLane="0" via=":J13_4_0" tl="J13" linkIndex="4" dir="r" state="o"/>
    <connection from="J23_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_5_0" tl="J13" linkIndex="5" dir="s" state="o"/>
    <connection from="J23_J13" to="J13_J03" fromLane="1" toLane="1" via=":J13_5_1" tl="J13" linkIndex="6" dir="s" state="o"/>
    <connection from="J23_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_7_0" tl="J13" linkIndex="7" dir="l" state="o"/>
    <connection from="J23_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_0_0" tl="J22" linkIndex="0" dir="r" state="O"/>
    <connection from="J23_J22" to="J22_J21" fromLane="0" toLane="0" via=":J22_1_0" tl="J22" linkIndex="1" dir="s" state="O"/>
    <connection from="J23_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_1_1" tl="J22" linkIndex="2" dir="s" state="O"/>
    <connection from="J23_J22" to="J22_J32" fromLane="1" toLane="1" via=":J22_3_0" tl="J22" linkIndex="3" dir="l" state="o"/>
    <connection from="J23_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_12_0" tl="J33" linkIndex="12" dir="r" state="o"/>
    <connection from="J23_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_13_0" tl="J33" linkIndex="13" dir="s" state="o"/>
    <connection from="J23_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_13_1" tl="J33" linkIndex="14" dir="s" state="o"/>
    <connection from="J23_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_15_0" tl="J33" linkIndex="15" dir="l" state="o"/>
    <connection from="J30_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_4_0" tl="J20" linkIndex="4" dir="r" state="o"/>
    <connection from="J30_J20" to="J20_J10" fromLane="0" toLane="0" via=":J20_5_0" tl="J20" linkIndex="5" dir="s" state="o"/>
    <connection from="J30_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_5_1" tl="J20" linkIndex="6" dir="s" state="o"/>
    <connection from="J30_J20" to="J20_S2" fromLane="1" toLane="1" via=":J20_7_0" tl="J20" linkIndex="7" dir="l" state="o"/>
    <connection from="J30_J31" to="J31_E1" fromLane="0" toLane="0" via=":J31_8_0" tl="J31" linkIndex="8" dir="r" state="O"/>
    <connection from="J30_J31" to="J31_J32" fromLane="0" toLane="0" via=":J31_9_0" tl="J31" linkIndex="9" dir="s" state="O"/>
    <connection from="J30_J31" to="J31_J32" fromLane="1" toLane="1" via=":J31_9_1" tl="J31" linkIndex="10" dir="s" state="O"/>
    <connection from="J30_J31" to="J31_J21" fromLane="1" toLane="1" via=":J31_11_0" tl="J31" linkIndex="11" dir="l" state="o"/>
    <connection from="J31_J21" to="J21_J22" fromLane="0" toLane="0" via=":J21_4_0" tl="J21" linkIndex="4" dir="r" state="o"/>
    <connection from="J31_J21" to="J21_J11" fromLane="0" toLane="0" via=":J21_5_0" tl="J21" linkIndex="5" dir="s" state="o"/>
    <connection from="J31_J21" to="J21_J11" fromLane="1" toLane="1" via=":J21_5_1" tl="J21" linkIndex="6" dir="s" state="o"/>
    <connection from="J31_J21" to="J21_J20" fromLane="1" toLane="1" via=":J21_7_0" tl="J21" linkIndex="7" dir="l" state="o"/>
    <connection from="J31_J30" to="J30_J20" fromLane="0" toLane="0" via=":J30_0_0" tl="J30" linkIndex="0" dir="r" state="O"/>
    <connection from="J31_J30" to="J30_S3" fromLane="0" toLane="0" via=":J30_1_0" tl="J30" linkIndex="1" dir="s" state="O"/>
    <connection from="J31_J30" to="J30_S3" fromLane="1" toLane="1" via=":J30_1_1" tl="J30" linkIndex="2" dir="s" state="O"/>
    <connection from="J31_J30" to="J30_E0" fromLane="1" toLane="1" via=":J30_3_0" tl="J30" linkIndex="3" dir="l" state="o"/>
    <connection from="J31_J32" to="J32_E2" fromLane="0" toLane="0" via=":J32_8_0" tl="J32" linkIndex="8" dir="r" state="O"/>
    <connection from="J31_J32" to="J32_J33" fromLane="0" toLane="0" via=":J32_9_0" tl="J32" linkIndex="9" dir="s" state="O"/>
    <connection from="J31_J32" to="J32_J33" fromLane="1" toLane="1" via=":J32_9_1" tl="J32" linkIndex="10" dir="s" state="O"/>
    <connection from="J31_J32" to="J32_J22" fromLane="1" toLane="1" via=":J32_11_0" tl="J32" linkIndex="11" dir="l" state="o"/>
    <connection from="J32_J22" to="J22_J23" fromLane="0" toLane="0" via=":J22_4_0" tl="J22" linkIndex="4" dir="r" state="o"/>
    <connection from="J32_J22" to="J22_J12" fromLane="0" toLane="0" via=":J22_5_0" tl="J22" linkIndex="5" dir="s" state="o"/>
    <connection from="J32_J22" to="J22_J12" fromLane="1" toLane="1" via=":J22_5_1" tl="J22" linkIndex="6" dir="s" state="o"/>
    <connection from="J32_J22" to="J22_J21" fromLane="1" toLane="1" via=":J22_7_0" tl="J22" linkIndex="7" dir="l" state="o"/>
    <connection from="J32_J31" to="J31_J21" fromLane="0" toLane="0" via=":J31_0_0" tl="J31" linkIndex="0" dir="r" state="O"/>
    <connection from="J32_J31" to="J31_J30" fromLane="0" toLane="0" via=":J31_1_0" tl="J31" linkIndex="1" dir="s" state="O"/>
    <connection from="J32_J31" to="J31_J30" fromLane="1" toLane="1" via=":J31_1_1" tl="J31" linkIndex="2" dir="s" state="O"/>
    <connection from="J32_J31" to="J31_E1" fromLane="1" toLane="1" via=":J31_3_0" tl="J31" linkIndex="3" dir="l" state="o"/>
    <connection from="J32_J33" to="J33_E3" fromLane="0" toLane="0" via=":J33_8_0" tl="J33" linkIndex="8" dir="r" state="O"/>
    <connection from="J32_J33" to="J33_N3" fromLane="0" toLane="0" via=":J33_9_0" tl="J33" linkIndex="9" dir="s" state="O"/>
    <connection from="J32_J33" to="J33_N3" fromLane="1" toLane="1" via=":J33_9_1" tl="J33" linkIndex="10" dir="s" state="O"/>
    <connection from="J32_J33" to="J33_J23" fromLane="1" toLane="1" via=":J33_11_0" tl="J33" linkIndex="11" dir="l" state="o"/>
    <connection from="J33_J23" to="J23_N2" fromLane="0" toLane="0" via=":J23_4_0" tl="J23" linkIndex="4" dir="r" state="o"/>
    <connection from="J33_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_5_0" tl="J23" linkIndex="5" dir="s" state="o"/>
    <connection from="J33_J23" to="J23_J13" fromLane="1" toLane="1" via=":J23_5_1" tl="J23" linkIndex="6" dir="s" state="o"/>
    <connection from="J33_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_7_0" tl="J23" linkIndex="7" dir="l" state="o"/>
    <connection from="J33_J32" to="J32_J22" fromLane="0" toLane="0" via=":J32_0_0" tl="J32" linkIndex="0" dir="r" state="O"/>
    <connection from="J33_J32" to="J32_J31" fromLane="0" toLane="0" via=":J32_1_0" tl="J32" linkIndex="1" dir="s" state="O"/>
    <connection from="J33_J32" to="J32_J31" fromLane="1" toLane="1" via=":J32_1_1" tl="J32" linkIndex="2" dir="s" state="O"/>
    <connection from="J33_J32" to="J32_E2" fromLane="1" toLane="1" via=":J32_3_0" tl="J32" linkIndex="3" dir="l" state="o"/>
    <connection from="N0_J03" to="J03_W3" fromLane="0" toLane="0" via=":J03_0_0" tl="J03" linkIndex="0" dir="r" state="O"/>
    <connection from="N0_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_1_0" tl="J03" linkIndex="1" dir="s" state="O"/>
    <connection from="N0_J03" to="J03_J02" fromLane="1" toLane="1" via=":J03_1_1" tl="J03" linkIndex="2" dir="s" state="O"/>
    <connection from="N0_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_3_0" tl="J03" linkIndex="3" dir="l" state="o"/>
    <connection from="N1_J13" to="J13_J03" fromLane="0" toLane="0" via=":J13_0_0" tl="J13" linkIndex="0" dir="r" state="O"/>
    <connection from="N1_J13" to="J13_J12" fromLane="0" toLane="0" via=":J13_1_0" tl="J13" linkIndex="1" dir="s" state="O"/>
    <connection from="N1_J13" to="J13_J12" fromLane="1" toLane="1" via=":J13_1_1" tl="J13" linkIndex="2" dir="s" state="O"/>
    <connection from="N1_J13" to="J13_J23" fromLane="1" toLane="1" via=":J13_3_0" tl="J13" linkIndex="3" dir="l" state="o"/>
    <connection from="N2_J23" to="J23_J13" fromLane="0" toLane="0" via=":J23_0_0" tl="J23" linkIndex="0" dir="r" state="O"/>
    <connection from="N2_J23" to="J23_J22" fromLane="0" toLane="0" via=":J23_1_0" tl="J23" linkIndex="1" dir="s" state="O"/>
    <connection from="N2_J23" to="J23_J22" fromLane="1" toLane="1" via=":J23_1_1" tl="J23" linkIndex="2" dir="s" state="O"/>
    <connection from="N2_J23" to="J23_J33" fromLane="1" toLane="1" via=":J23_3_0" tl="J23" linkIndex="3" dir="l" state="o"/>
    <connection from="N3_J33" to="J33_J23" fromLane="0" toLane="0" via=":J33_0_0" tl="J33" linkIndex="0" dir="r" state="O"/>
    <connection from="N3_J33" to="J33_J32" fromLane="0" toLane="0" via=":J33_1_0" tl="J33" linkIndex="1" dir="s" state="O"/>
    <connection from="N3_J33" to="J33_J32" fromLane="1" toLane="1" via=":J33_1_1" tl="J33" linkIndex="2" dir="s" state="O"/>
    <connection from="N3_J33" to="J33_E3" fromLane="1" toLane="1" via=":J33_3_0" tl="J33" linkIndex="3" dir="l" state="o"/>
    <connection from="S0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_8_0" tl="J00" linkIndex="8" dir="r" state="O"/>
    <connection from="S0_J00" to="J00_J01" fromLane="0" toLane="0" via=":J00_9_0" tl="J00" linkIndex="9" dir="s" state="O"/>
    <connection from="S0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_9_1" tl="J00" linkIndex="10" dir="s" state="O"/>
    <connection from="S0_J00" to="J00_W0" fromLane="1" toLane="1" via=":J00_11_0" tl="J00" linkIndex="11" dir="l" state="o"/>
    <connection from="S1_J10" to="J10_J20" fromLane="0" toLane="0" via=":J10_8_0" tl="J10" linkIndex="8" dir="r" state="O"/>
    <connection from="S1_J10" to="J10_J11" fromLane="0" toLane="0" via=":J10_9_0" tl="J10" linkIndex="9" dir="s" state="O"/>
    <connection from="S1_J10" to="J10_J11" fromLane="1" toLane="1" via=":J10_9_1" tl="J10" linkIndex="10" dir="s" state="O"/>
    <connection from="S1_J10" to="J10_J00" fromLane="1" toLane="1" via=":J10_11_0" tl="J10" linkIndex="11" dir="l" state="o"/>
    <connection from="S2_J20" to="J20_J30" fromLane="0" toLane="0" via=":J20_8_0" tl="J20" linkIndex="8" dir="r" state="O"/>
    <connection from="S2_J20" to="J20_J21" fromLane="0" toLane="0" via=":J20_9_0" tl="J20" linkIndex="9" dir="s" state="O"/>
    <connection from="S2_J20" to="J20_J21" fromLane="1" toLane="1" via=":J20_9_1" tl="J20" linkIndex="10" dir="s" state="O"/>
    <connection from="S2_J20" to="J20_J10" fromLane="1" toLane="1" via=":J20_11_0" tl="J20" linkIndex="11" dir="l" state="o"/>
    <connection from="S3_J30" to="J30_E0" fromLane="0" toLane="0" via=":J30_8_0" tl="J30" linkIndex="8" dir="r" state="O"/>
    <connection from="S3_J30" to="J30_J31" fromLane="0" toLane="0" via=":J30_9_0" tl="J30" linkIndex="9" dir="s" state="O"/>
    <connection from="S3_J30" to="J30_J31" fromLane="1" toLane="1" via=":J30_9_1" tl="J30" linkIndex="10" dir="s" state="O"/>
    <connection from="S3_J30" to="J30_J20" fromLane="1" toLane="1" via=":J30_11_0" tl="J30" linkIndex="11" dir="l" state="o"/>
    <connection from="W0_J00" to="J00_S0" fromLane="0" toLane="0" via=":J00_12_0" tl="J00" linkIndex="12" dir="r" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="0" toLane="0" via=":J00_13_0" tl="J00" linkIndex="13" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J10" fromLane="1" toLane="1" via=":J00_13_1" tl="J00" linkIndex="14" dir="s" state="o"/>
    <connection from="W0_J00" to="J00_J01" fromLane="1" toLane="1" via=":J00_15_0" tl="J00" linkIndex="15" dir="l" state="o"/>
    <connection from="W1_J01" to="J01_J00" fromLane="0" toLane="0" via=":J01_12_0" tl="J01" linkIndex="12" dir="r" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="0" toLane="0" via=":J01_13_0" tl="J01" linkIndex="13" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J11" fromLane="1" toLane="1" via=":J01_13_1" tl="J01" linkIndex="14" dir="s" state="o"/>
    <connection from="W1_J01" to="J01_J02" fromLane="1" toLane="1" via=":J01_15_0" tl="J01" linkIndex="15" dir="l" state="o"/>
    <connection from="W2_J02" to="J02_J01" fromLane="0" toLane="0" via=":J02_12_0" tl="J02" linkIndex="12" dir="r" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="0" toLane="0" via=":J02_13_0" tl="J02" linkIndex="13" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_J12" fromLane="1" toLane="1" via=":J02_13_1" tl="J02" linkIndex="14" dir="s" state="o"/>
    <connection from="W2_J02" to="J02_J03" fromLane="1" toLane="1" via=":J02_15_0" tl="J02" linkIndex="15" dir="l" state="o"/>
    <connection from="W3_J03" to="J03_J02" fromLane="0" toLane="0" via=":J03_12_0" tl="J03" linkIndex="12" dir="r" state="o"/>
    <connection from="W3_J03" to="J03_J13" fromLane="0" toLane="0" via=":J03_13_0" tl="J03" linkIndex="13" dir="s" state="o"/>
    <connection from="W3_J03" to="J03_J13" fromLane="1" toLane="1" via=":J03_13_1" tl="J03" linkIndex="14" dir="s" state="o"/>
    <connection from="W3_J03" to="J03_N0" fromLane="1" toLane="1" via=":J03_15_0" tl="J03" linkIndex="15" dir="l" state="o"/>

    <connection from=":J00_0" to="J00_W0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_1" to="J00_S0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_1" to="J00_S0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_3" to="J00_J10" fromLane="0" toLane="1" via=":J00_16_0" dir="l" state="m"/>
    <connection from=":J00_16" to="J00_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_4" to="J00_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_5" to="J00_W0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_5" to="J00_W0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_7" to="J00_S0" fromLane="0" toLane="1" via=":J00_17_0" dir="l" state="m"/>
    <connection from=":J00_17" to="J00_S0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_8" to="J00_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_9" to="J00_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_9" to="J00_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_11" to="J00_W0" fromLane="0" toLane="1" via=":J00_18_0" dir="l" state="m"/>
    <connection from=":J00_18" to="J00_W0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J00_12" to="J00_S0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J00_13" to="J00_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J00_13" to="J00_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J00_15" to="J00_J01" fromLane="0" toLane="1" via=":J00_19_0" dir="l" state="m"/>
    <connection from=":J00_19" to="J00_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_0" to="J01_W1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_1" to="J01_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_1" to="J01_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_3" to="J01_J11" fromLane="0" toLane="1" via=":J01_16_0" dir="l" state="m"/>
    <connection from=":J01_16" to="J01_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_4" to="J01_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_5" to="J01_W1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_7" to="J01_J00" fromLane="0" toLane="1" via=":J01_17_0" dir="l" state="m"/>
    <connection from=":J01_17" to="J01_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_8" to="J01_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_9" to="J01_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_9" to="J01_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_11" to="J01_W1" fromLane="0" toLane="1" via=":J01_18_0" dir="l" state="m"/>
    <connection from=":J01_18" to="J01_W1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J01_12" to="J01_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J01_13" to="J01_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J01_13" to="J01_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J01_15" to="J01_J02" fromLane="0" toLane="1" via=":J01_19_0" dir="l" state="m"/>
    <connection from=":J01_19" to="J01_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_0" to="J02_W2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_1" to="J02_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_3" to="J02_J12" fromLane="0" toLane="1" via=":J02_16_0" dir="l" state="m"/>
    <connection from=":J02_16" to="J02_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_4" to="J02_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_5" to="J02_W2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_5" to="J02_W2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_7" to="J02_J01" fromLane="0" toLane="1" via=":J02_17_0" dir="l" state="m"/>
    <connection from=":J02_17" to="J02_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_8" to="J02_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_9" to="J02_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_9" to="J02_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_11" to="J02_W2" fromLane="0" toLane="1" via=":J02_18_0" dir="l" state="m"/>
    <connection from=":J02_18" to="J02_W2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J02_12" to="J02_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J02_13" to="J02_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J02_13" to="J02_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J02_15" to="J02_J03" fromLane="0" toLane="1" via=":J02_19_0" dir="l" state="m"/>
    <connection from=":J02_19" to="J02_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_0" to="J03_W3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_1" to="J03_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_3" to="J03_J13" fromLane="0" toLane="1" via=":J03_16_0" dir="l" state="m"/>
    <connection from=":J03_16" to="J03_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_4" to="J03_N0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_5" to="J03_W3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_5" to="J03_W3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_7" to="J03_J02" fromLane="0" toLane="1" via=":J03_17_0" dir="l" state="m"/>
    <connection from=":J03_17" to="J03_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_8" to="J03_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_9" to="J03_N0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_9" to="J03_N0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_11" to="J03_W3" fromLane="0" toLane="1" via=":J03_18_0" dir="l" state="m"/>
    <connection from=":J03_18" to="J03_W3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J03_12" to="J03_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J03_13" to="J03_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J03_13" to="J03_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J03_15" to="J03_N0" fromLane="0" toLane="1" via=":J03_19_0" dir="l" state="m"/>
    <connection from=":J03_19" to="J03_N0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_0" to="J10_J00" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_1" to="J10_S1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_3" to="J10_J20" fromLane="0" toLane="1" via=":J10_16_0" dir="l" state="m"/>
    <connection from=":J10_16" to="J10_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_4" to="J10_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_5" to="J10_J00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_5" to="J10_J00" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_7" to="J10_S1" fromLane="0" toLane="1" via=":J10_17_0" dir="l" state="m"/>
    <connection from=":J10_17" to="J10_S1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_8" to="J10_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_9" to="J10_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_9" to="J10_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_11" to="J10_J00" fromLane="0" toLane="1" via=":J10_18_0" dir="l" state="m"/>
    <connection from=":J10_18" to="J10_J00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J10_12" to="J10_S1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J10_13" to="J10_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J10_15" to="J10_J11" fromLane="0" toLane="1" via=":J10_19_0" dir="l" state="m"/>
    <connection from=":J10_19" to="J10_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_0" to="J11_J01" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_1" to="J11_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_1" to="J11_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_3" to="J11_J21" fromLane="0" toLane="1" via=":J11_16_0" dir="l" state="m"/>
    <connection from=":J11_16" to="J11_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_4" to="J11_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_5" to="J11_J01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_5" to="J11_J01" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_7" to="J11_J10" fromLane="0" toLane="1" via=":J11_17_0" dir="l" state="m"/>
    <connection from=":J11_17" to="J11_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_8" to="J11_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_9" to="J11_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_9" to="J11_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_11" to="J11_J01" fromLane="0" toLane="1" via=":J11_18_0" dir="l" state="m"/>
    <connection from=":J11_18" to="J11_J01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J11_12" to="J11_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J11_13" to="J11_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J11_13" to="J11_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J11_15" to="J11_J12" fromLane="0" toLane="1" via=":J11_19_0" dir="l" state="m"/>
    <connection from=":J11_19" to="J11_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_0" to="J12_J02" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_1" to="J12_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_1" to="J12_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_3" to="J12_J22" fromLane="0" toLane="1" via=":J12_16_0" dir="l" state="m"/>
    <connection from=":J12_16" to="J12_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_4" to="J12_J13" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_5" to="J12_J02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_5" to="J12_J02" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_7" to="J12_J11" fromLane="0" toLane="1" via=":J12_17_0" dir="l" state="m"/>
    <connection from=":J12_17" to="J12_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_8" to="J12_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_9" to="J12_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_9" to="J12_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_11" to="J12_J02" fromLane="0" toLane="1" via=":J12_18_0" dir="l" state="m"/>
    <connection from=":J12_18" to="J12_J02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J12_12" to="J12_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J12_13" to="J12_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J12_13" to="J12_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J12_15" to="J12_J13" fromLane="0" toLane="1" via=":J12_19_0" dir="l" state="m"/>
    <connection from=":J12_19" to="J12_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_0" to="J13_J03" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_1" to="J13_J12" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_3" to="J13_J23" fromLane="0" toLane="1" via=":J13_16_0" dir="l" state="m"/>
    <connection from=":J13_16" to="J13_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_4" to="J13_N1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_5" to="J13_J03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_5" to="J13_J03" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_7" to="J13_J12" fromLane="0" toLane="1" via=":J13_17_0" dir="l" state="m"/>
    <connection from=":J13_17" to="J13_J12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_8" to="J13_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_9" to="J13_N1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_9" to="J13_N1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_11" to="J13_J03" fromLane="0" toLane="1" via=":J13_18_0" dir="l" state="m"/>
    <connection from=":J13_18" to="J13_J03" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J13_12" to="J13_J12" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J13_13" to="J13_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J13_13" to="J13_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J13_15" to="J13_N1" fromLane="0" toLane="1" via=":J13_19_0" dir="l" state="m"/>
    <connection from=":J13_19" to="J13_N1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_0" to="J20_J10" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_1" to="J20_S2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_1" to="J20_S2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_3" to="J20_J30" fromLane="0" toLane="1" via=":J20_16_0" dir="l" state="m"/>
    <connection from=":J20_16" to="J20_J30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_4" to="J20_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_5" to="J20_J10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_5" to="J20_J10" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_7" to="J20_S2" fromLane="0" toLane="1" via=":J20_17_0" dir="l" state="m"/>
    <connection from=":J20_17" to="J20_S2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_8" to="J20_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_9" to="J20_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_9" to="J20_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_11" to="J20_J10" fromLane="0" toLane="1" via=":J20_18_0" dir="l" state="m"/>
    <connection from=":J20_18" to="J20_J10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J20_12" to="J20_S2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J20_13" to="J20_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J20_13" to="J20_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J20_15" to="J20_J21" fromLane="0" toLane="1" via=":J20_19_0" dir="l" state="m"/>
    <connection from=":J20_19" to="J20_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_0" to="J21_J11" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_1" to="J21_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_1" to="J21_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_3" to="J21_J31" fromLane="0" toLane="1" via=":J21_16_0" dir="l" state="m"/>
    <connection from=":J21_16" to="J21_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_4" to="J21_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_5" to="J21_J11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_5" to="J21_J11" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_7" to="J21_J20" fromLane="0" toLane="1" via=":J21_17_0" dir="l" state="m"/>
    <connection from=":J21_17" to="J21_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_8" to="J21_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_9" to="J21_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_9" to="J21_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_11" to="J21_J11" fromLane="0" toLane="1" via=":J21_18_0" dir="l" state="m"/>
    <connection from=":J21_18" to="J21_J11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J21_12" to="J21_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J21_13" to="J21_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J21_13" to="J21_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J21_15" to="J21_J22" fromLane="0" toLane="1" via=":J21_19_0" dir="l" state="m"/>
    <connection from=":J21_19" to="J21_J22" fromLane="0" toLane="1" dir="l" state="M"/>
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
    <connection from=":J23_3" to="J23_J33" fromLane="0" toLane="1" via=":J23_16_0" dir="l" state="m"/>
    <connection from=":J23_16" to="J23_J33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_4" to="J23_N2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_5" to="J23_J13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_5" to="J23_J13" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_7" to="J23_J22" fromLane="0" toLane="1" via=":J23_17_0" dir="l" state="m"/>
    <connection from=":J23_17" to="J23_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_8" to="J23_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_9" to="J23_N2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_9" to="J23_N2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_11" to="J23_J13" fromLane="0" toLane="1" via=":J23_18_0" dir="l" state="m"/>
    <connection from=":J23_18" to="J23_J13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J23_12" to="J23_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J23_13" to="J23_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J23_13" to="J23_J33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J23_15" to="J23_N2" fromLane="0" toLane="1" via=":J23_19_0" dir="l" state="m"/>
    <connection from=":J23_19" to="J23_N2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_0" to="J30_J20" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_1" to="J30_S3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_1" to="J30_S3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_3" to="J30_E0" fromLane="0" toLane="1" via=":J30_16_0" dir="l" state="m"/>
    <connection from=":J30_16" to="J30_E0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_4" to="J30_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_5" to="J30_J20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_5" to="J30_J20" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_7" to="J30_S3" fromLane="0" toLane="1" via=":J30_17_0" dir="l" state="m"/>
    <connection from=":J30_17" to="J30_S3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_8" to="J30_E0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_9" to="J30_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_9" to="J30_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_11" to="J30_J20" fromLane="0" toLane="1" via=":J30_18_0" dir="l" state="m"/>
    <connection from=":J30_18" to="J30_J20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J30_12" to="J30_S3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J30_13" to="J30_E0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J30_13" to="J30_E0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J30_15" to="J30_J31" fromLane="0" toLane="1" via=":J30_19_0" dir="l" state="m"/>
    <connection from=":J30_19" to="J30_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_0" to="J31_J21" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_1" to="J31_J30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_1" to="J31_J30" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_3" to="J31_E1" fromLane="0" toLane="1" via=":J31_16_0" dir="l" state="m"/>
    <connection from=":J31_16" to="J31_E1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_4" to="J31_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_5" to="J31_J21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_5" to="J31_J21" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_7" to="J31_J30" fromLane="0" toLane="1" via=":J31_17_0" dir="l" state="m"/>
    <connection from=":J31_17" to="J31_J30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_8" to="J31_E1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_9" to="J31_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_9" to="J31_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_11" to="J31_J21" fromLane="0" toLane="1" via=":J31_18_0" dir="l" state="m"/>
    <connection from=":J31_18" to="J31_J21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J31_12" to="J31_J30" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J31_13" to="J31_E1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J31_13" to="J31_E1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J31_15" to="J31_J32" fromLane="0" toLane="1" via=":J31_19_0" dir="l" state="m"/>
    <connection from=":J31_19" to="J31_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_0" to="J32_J22" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_1" to="J32_J31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_1" to="J32_J31" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_3" to="J32_E2" fromLane="0" toLane="1" via=":J32_16_0" dir="l" state="m"/>
    <connection from=":J32_16" to="J32_E2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_4" to="J32_J33" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_5" to="J32_J22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_5" to="J32_J22" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_7" to="J32_J31" fromLane="0" toLane="1" via=":J32_17_0" dir="l" state="m"/>
    <connection from=":J32_17" to="J32_J31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_8" to="J32_E2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_9" to="J32_J33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_9" to="J32_J33" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_11" to="J32_J22" fromLane="0" toLane="1" via=":J32_18_0" dir="l" state="m"/>
    <connection from=":J32_18" to="J32_J22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J32_12" to="J32_J31" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J32_13" to="J32_E2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J32_13" to="J32_E2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J32_15" to="J32_J33" fromLane="0" toLane="1" via=":J32_19_0" dir="l" state="m"/>
    <connection from=":J32_19" to="J32_J33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_0" to="J33_J23" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_1" to="J33_J32" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_3" to="J33_E3" fromLane="0" toLane="1" via=":J33_16_0" dir="l" state="m"/>
    <connection from=":J33_16" to="J33_E3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_4" to="J33_N3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_5" to="J33_J23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_5" to="J33_J23" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_7" to="J33_J32" fromLane="0" toLane="1" via=":J33_17_0" dir="l" state="m"/>
    <connection from=":J33_17" to="J33_J32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_8" to="J33_E3" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_9" to="J33_N3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_9" to="J33_N3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_11" to="J33_J23" fromLane="0" toLane="1" via=":J33_18_0" dir="l" state="m"/>
    <connection from=":J33_18" to="J33_J23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":J33_12" to="J33_J32" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":J33_13" to="J33_E3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":J33_13" to="J33_E3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":J33_15" to="J33_N3" fromLane="0" toLane="1" via=":J33_19_0" dir="l" state="m"/>
    <connection from=":J33_19" to="J33_N3" fromLane="0" toLane="1" dir="l" state="M"/>

</net>
