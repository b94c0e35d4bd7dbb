<?xml version="1.0" encoding="UTF-8"?>

<!-- cosim.netbuild sources_sha256=a93bb274765a9db6b78d8eabe5939734a694b7e28d13beee57a7dc21a0c1257d netconvert="Eclipse SUMO netconvert 1.28.0"
     netconvert flags (leading dashes dropped): offset.disable-normalization no-turnarounds opposites.guess
     Built file, do not edit: change the sources, then run python -m cosim.netbuild -->

<net version="1.20" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,50.00,438.40,438.40" origBoundary="0.00,50.00,438.40,438.40" projParameter="!"/>

    <edge id=":p1_0" function="internal">
        <lane id=":p1_0_0" index="0" speed="12.00" length="0.27" shape="150.09,51.60 149.87,51.60">
            <neigh lane=":p1_1_0"/>
        </lane>
    </edge>
    <edge id=":p1_1" function="internal">
        <lane id=":p1_1_0" index="0" speed="12.21" length="0.27" shape="149.87,48.40 150.18,48.40">
            <neigh lane=":p1_0_0"/>
        </lane>
    </edge>
    <edge id=":p2_0" function="internal">
        <lane id=":p2_0_0" index="0" speed="12.00" length="0.27" shape="176.80,78.53 176.80,78.31">
            <neigh lane=":p2_1_0"/>
        </lane>
    </edge>
    <edge id=":p2_1" function="internal">
        <lane id=":p2_1_0" index="0" speed="12.21" length="0.27" shape="180.00,78.22 180.00,78.53">
            <neigh lane=":p2_0_0"/>
        </lane>
    </edge>
    <edge id=":p3_0" function="internal">
        <lane id=":p3_0_0" index="0" speed="13.96" length="0.27" shape="176.80,158.57 176.80,158.27">
            <neigh lane=":p3_1_0"/>
        </lane>
    </edge>
    <edge id=":p3_1" function="internal">
        <lane id=":p3_1_0" index="0" speed="13.81" length="0.27" shape="180.00,158.27 180.00,158.49">
            <neigh lane=":p3_0_0"/>
        </lane>
    </edge>
    <edge id=":p4_0" function="internal">
        <lane id=":p4_0_0" index="0" speed="13.96" length="0.27" shape="240.13,221.60 239.83,221.60">
            <neigh lane=":p4_1_0"/>
        </lane>
    </edge>
    <edge id=":p4_1" function="internal">
        <lane id=":p4_1_0" index="0" speed="13.81" length="0.27" shape="239.91,218.40 240.13,218.40">
            <neigh lane=":p4_0_0"/>
        </lane>
    </edge>
    <edge id=":p5_0" function="internal">
        <lane id=":p5_0_0" index="0" speed="15.98" length="0.27" shape="320.09,221.60 319.87,221.60">
            <neigh lane=":p5_1_0"/>
        </lane>
    </edge>
    <edge id=":p5_1" function="internal">
        <lane id=":p5_1_0" index="0" speed="16.08" length="0.27" shape="319.87,218.40 320.17,218.40">
            <neigh lane=":p5_0_0"/>
        </lane>
    </edge>
    <edge id=":p6_0" function="internal">
        <lane id=":p6_0_0" index="0" speed="15.98" length="0.27" shape="436.80,338.53 436.80,338.31">
            <neigh lane=":p6_1_0"/>
        </lane>
    </edge>
    <edge id=":p6_1" function="internal">
        <lane id=":p6_1_0" index="0" speed="16.08" length="0.27" shape="440.00,338.23 440.00,338.53">
            <neigh lane=":p6_0_0"/>
        </lane>
    </edge>

    <edge id="-lead_in" from="p1" to="p0" priority="-1">
        <lane id="-lead_in_0" index="0" speed="16.67" length="149.87" shape="149.87,51.60 0.00,51.60">
            <neigh lane="lead_in_0"/>
        </lane>
    </edge>
    <edge id="-lead_out" from="p7" to="p6" priority="-1">
        <lane id="-lead_out_0" index="0" speed="16.67" length="99.87" shape="436.80,438.40 436.80,338.53">
            <neigh lane="lead_out_0"/>
        </lane>
    </edge>
    <edge id="-r120" from="p6" to="p5" priority="-1" shape="438.40,338.40 438.24,332.20 437.75,326.02 436.94,319.88 435.81,313.78 434.37,307.76 432.61,301.81 430.54,295.97 428.16,290.24 425.50,284.65 422.54,279.20 419.30,273.91 415.79,268.81 412.01,263.89 407.99,259.17 403.72,254.68 399.23,250.41 394.51,246.39 389.59,242.61 384.49,239.10 379.20,235.86 373.75,232.90 368.16,230.24 362.43,227.86 356.59,225.79 350.64,224.03 344.62,222.59 338.52,221.46 332.38,220.65 326.20,220.16 320.00,220.00">
        <lane id="-r120_0" index="0" speed="15.28" length="185.70" shape="436.80,338.31 436.64,332.28 436.16,326.19 435.36,320.13 434.24,314.11 432.82,308.17 431.09,302.30 429.05,296.54 426.70,290.89 424.07,285.38 421.15,280.00 417.96,274.78 414.50,269.75 410.77,264.90 406.80,260.24 402.59,255.81 398.16,251.60 393.50,247.63 388.65,243.90 383.62,240.44 378.40,237.25 373.02,234.33 367.51,231.70 361.86,229.35 356.10,227.31 350.23,225.58 344.29,224.16 338.27,223.04 332.21,222.24 326.12,221.76 320.09,221.60">
            <neigh lane="r120_0"/>
        </lane>
    </edge>
    <edge id="-r30" from="p2" to="p1" priority="-1" shape="178.40,78.40 178.36,76.91 178.24,75.43 178.05,73.96 177.78,72.50 177.43,71.05 177.01,69.62 176.51,68.22 175.94,66.85 175.30,65.51 174.60,64.20 173.82,62.93 172.98,61.71 172.07,60.53 171.11,59.40 170.08,58.32 169.00,57.29 167.87,56.33 166.69,55.42 165.47,54.58 164.20,53.80 162.89,53.10 161.55,52.46 160.18,51.89 158.78,51.39 157.35,50.97 155.90,50.62 154.44,50.35 152.97,50.16 151.49,50.04 150.00,50.00">
        <lane id="-r30_0" index="0" speed="7.32" length="44.33" shape="176.80,78.31 176.76,77.00 176.65,75.60 176.47,74.21 176.22,72.83 175.88,71.46 175.49,70.11 175.02,68.80 174.48,67.50 173.87,66.23 173.21,65.00 172.48,63.80 171.69,62.65 170.83,61.54 169.92,60.47 168.95,59.45 167.93,58.48 166.86,57.57 165.75,56.71 164.60,55.92 163.40,55.19 162.17,54.53 160.90,53.92 159.60,53.38 158.29,52.91 156.94,52.52 155.57,52.18 154.19,51.93 152.80,51.75 151.40,51.64 150.09,51.60">
            <neigh lane="r30_0"/>
        </lane>
    </edge>
    <edge id="-r60" from="p4" to="p3" priority="-1" shape="240.00,220.00 236.78,219.92 233.56,219.66 230.36,219.24 227.19,218.65 224.06,217.90 220.96,216.99 217.92,215.91 214.95,214.67 212.03,213.29 209.20,211.75 206.45,210.06 203.79,208.24 201.23,206.27 198.78,204.18 196.44,201.96 194.22,199.62 192.13,197.17 190.16,194.61 188.34,191.95 186.65,189.20 185.11,186.37 183.73,183.45 182.49,180.48 181.41,177.44 180.50,174.34 179.75,171.21 179.16,168.04 178.74,164.84 178.48,161.62 178.40,158.40">
        <lane id="-r60_0" index="0" speed="11.24" length="96.48" shape="239.83,221.60 236.70,221.52 233.39,221.25 230.11,220.82 226.86,220.22 223.65,219.45 220.47,218.51 217.34,217.40 214.30,216.13 211.31,214.72 208.40,213.14 205.58,211.40 202.85,209.54 200.22,207.51 197.71,205.37 195.31,203.09 193.03,200.69 190.89,198.18 188.86,195.55 187.00,192.82 185.26,190.00 183.68,187.09 182.27,184.10 181.00,181.06 179.89,177.93 178.95,174.75 178.18,171.54 177.58,168.29 177.15,165.01 176.88,161.70 176.80,158.57">
            <neigh lane="r60_0"/>
        </lane>
    </edge>
    <edge id="-s1" from="p3" to="p2" priority="-1">
        <lane id="-s1_0" index="0" speed="16.67" length="79.73" shape="176.80,158.27 176.80,78.53">
            <neigh lane="s1_0"/>
        </lane>
    </edge>
    <edge id="-s2" from="p5" to="p4" priority="-1">
        <lane id="-s2_0" index="0" speed="16.67" length="79.73" shape="319.87,221.60 240.13,221.60">
            <neigh lane="s2_0"/>
        </lane>
    </edge>
    <edge id="lead_in" from="p0" to="p1" priority="-1">
        <lane id="lead_in_0" index="0" speed="16.67" length="149.87" shape="0.00,48.40 149.87,48.40">
            <neigh lane="-lead_in_0"/>
        </lane>
    </edge>
    <edge id="lead_out" from="p6" to="p7" priority="-1">
        <lane id="lead_out_0" index="0" speed="16.67" length="99.87" shape="440.00,338.53 440.00,438.40">
            <neigh lane="-lead_out_0"/>
        </lane>
    </edge>
    <edge id="r120" from="p5" to="p6" priority="-1" shape="320.00,220.00 326.20,220.16 332.38,220.65 338.52,221.46 344.62,222.59 350.64,224.03 356.59,225.79 362.43,227.86 368.16,230.24 373.75,232.90 379.20,235.86 384.49,239.10 389.59,242.61 394.51,246.39 399.23,250.41 403.72,254.68 407.99,259.17 412.01,263.89 415.79,268.81 419.30,273.91 422.54,279.20 425.50,284.65 428.16,290.24 430.54,295.97 432.61,301.81 434.37,307.76 435.81,313.78 436.94,319.88 437.75,326.02 438.24,332.20 438.40,338.40">
        <lane id="r120_0" index="0" speed="15.49" length="185.70" shape="320.17,218.40 326.28,218.56 332.55,219.06 338.77,219.88 344.95,221.02 351.05,222.48 357.08,224.27 363.00,226.37 368.81,228.78 374.48,231.47 380.00,234.47 385.36,237.76 390.53,241.32 395.52,245.15 400.30,249.22 404.85,253.55 409.18,258.10 413.25,262.88 417.08,267.87 420.64,273.04 423.93,278.40 426.93,283.92 429.62,289.59 432.03,295.40 434.13,301.32 435.92,307.35 437.38,313.45 438.52,319.63 439.34,325.85 439.84,332.12 440.00,338.23">
            <neigh lane="-r120_0"/>
        </lane>
    </edge>
    <edge id="r30" from="p1" to="p2" priority="-1" shape="150.00,50.00 151.49,50.04 152.97,50.16 154.44,50.35 155.90,50.62 157.35,50.97 158.78,51.39 160.18,51.89 161.55,52.46 162.89,53.10 164.20,53.80 165.47,54.58 166.69,55.42 167.87,56.33 169.00,57.29 170.08,58.32 171.11,59.40 172.07,60.53 172.98,61.71 173.82,62.93 174.60,64.20 175.30,65.51 175.94,66.85 176.51,68.22 177.01,69.62 177.43,71.05 177.78,72.50 178.05,73.96 178.24,75.43 178.36,76.91 178.40,78.40">
        <lane id="r30_0" index="0" speed="7.74" length="44.33" shape="150.18,48.40 151.58,48.44 153.14,48.57 154.69,48.77 156.23,49.06 157.76,49.42 159.27,49.87 160.76,50.40 162.20,51.00 163.61,51.67 165.00,52.41 166.34,53.24 167.63,54.13 168.88,55.09 170.07,56.10 171.21,57.19 172.30,58.33 173.31,59.52 174.27,60.77 175.16,62.06 175.99,63.40 176.73,64.79 177.40,66.20 178.00,67.64 178.53,69.13 178.98,70.64 179.34,72.17 179.63,73.71 179.83,75.26 179.96,76.82 180.00,78.22">
            <neigh lane="-r30_0"/>
        </lane>
    </edge>
    <edge id="r60" from="p3" to="p4" priority="-1" shape="178.40,158.40 178.48,161.62 178.74,164.84 179.16,168.04 179.75,171.21 180.50,174.34 181.41,177.44 182.49,180.48 183.73,183.45 185.11,186.37 186.65,189.20 188.34,191.95 190.16,194.61 192.13,197.17 194.22,199.62 196.44,201.96 198.78,204.18 201.23,206.27 203.79,208.24 206.45,210.06 209.20,211.75 212.03,213.29 214.95,214.67 217.92,215.91 220.96,216.99 224.06,217.90 227.19,218.65 230.36,219.24 233.56,219.66 236.78,219.92 240.00,220.00">
        <lane id="r60_0" index="0" speed="10.95" length="96.48" shape="180.00,158.49 180.08,161.54 180.33,164.67 180.74,167.79 181.32,170.88 182.05,173.93 182.93,176.95 183.98,179.90 185.19,182.80 186.54,185.65 188.04,188.40 189.68,191.08 191.46,193.67 193.37,196.16 195.41,198.55 197.57,200.83 199.85,202.99 202.24,205.03 204.73,206.94 207.32,208.72 210.00,210.36 212.75,211.86 215.60,213.21 218.50,214.42 221.45,215.47 224.47,216.35 227.52,217.08 230.61,217.66 233.73,218.07 236.86,218.32 239.91,218.40">
            <neigh lane="-r60_0"/>
        </lane>
    </edge>
    <edge id="s1" from="p2" to="p3" priority="-1">
        <lane id="s1_0" index="0" speed="16.67" length="79.73" shape="180.00,78.53 180.00,158.27">
            <neigh lane="-s1_0"/>
        </lane>
    </edge>
    <edge id="s2" from="p4" to="p5" priority="-1">
        <lane id="s2_0" index="0" speed="16.67" length="79.73" shape="240.13,218.40 319.87,218.40">
            <neigh lane="-s2_0"/>
        </lane>
    </edge>

    <junction id="p0" type="dead_end" x="0.00" y="50.00" incLanes="-lead_in_0" intLanes="" shape="0.00,50.00 0.00,53.20 0.00,50.00"/>
    <junction id="p1" type="priority" x="150.00" y="50.00" incLanes="-r30_0 lead_in_0" intLanes=":p1_0_0 :p1_1_0" shape="150.05,53.20 150.23,46.81 149.87,46.80 149.87,53.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p2" type="priority" x="178.40" y="78.40" incLanes="-s1_0 r30_0" intLanes=":p2_0_0 :p2_1_0" shape="175.20,78.53 181.60,78.53 181.60,78.18 175.20,78.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p3" type="priority" x="178.40" y="158.40" incLanes="-r60_0 s1_0" intLanes=":p3_0_0 :p3_1_0" shape="175.20,158.61 181.60,158.46 181.60,158.27 175.20,158.27">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p4" type="priority" x="240.00" y="220.00" incLanes="-s2_0 r60_0" intLanes=":p4_0_0 :p4_1_0" shape="240.13,223.20 240.13,216.80 239.94,216.80 239.79,223.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p5" type="priority" x="320.00" y="220.00" incLanes="-r120_0 s2_0" intLanes=":p5_0_0 :p5_1_0" shape="320.05,223.20 320.22,216.80 319.87,216.80 319.87,223.20">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p6" type="priority" x="438.40" y="338.40" incLanes="-lead_out_0 r120_0" intLanes=":p6_0_0 :p6_1_0" shape="435.20,338.53 441.60,338.53 441.60,338.18 435.20,338.35">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="p7" type="dead_end" x="438.40" y="438.40" incLanes="lead_out_0" intLanes="" shape="438.40,438.40 441.60,438.40 438.40,438.40"/>

    <connection from="-lead_out" to="-r120" fromLane="0" toLane="0" via=":p6_0_0" dir="s" state="M"/>
    <connection from="-r120" to="-s2" fromLane="0" toLane="0" via=":p5_0_0" dir="s" state="M"/>
    <connection from="-r30" to="-lead_in" fromLane="0" toLane="0" via=":p1_0_0" dir="s" state="M"/>
    <connection from="-r60" to="-s1" fromLane="0" toLane="0" via=":p3_0_0" dir="s" state="M"/>
    <connection from="-s1" to="-r30" fromLane="0" toLane="0" via=":p2_0_0" dir="s" state="M"/>
    <connection from="-s2" to="-r60" fromLane="0" toLane="0" via=":p4_0_0" dir="s" state="M"/>
    <connection from="lead_in" to="r30" fromLane="0" toLane="0" via=":p1_1_0" dir="s" state="M"/>
    <connection from="r120" to="lead_out" fromLane="0" toLane="0" via=":p6_1_0" dir="s" state="M"/>
    <connection from="r30" to="s1" fromLane="0" toLane="0" via=":p2_1_0" dir="s" state="M"/>
    <connection from="r60" to="s2" fromLane="0" toLane="0" via=":p4_1_0" dir="s" state="M"/>
    <connection from="s1" to="r60" fromLane="0" toLane="0" via=":p3_1_0" dir="s" state="M"/>
    <connection from="s2" to="r120" fromLane="0" toLane="0" via=":p5_1_0" dir="s" state="M"/>

    <connection from=":p1_0" to="-lead_in" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p1_1" to="r30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p2_0" to="-r30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p2_1" to="s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p3_0" to="-s1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p3_1" to="r60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p4_0" to="-r60" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p4_1" to="s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p5_0" to="-s2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p5_1" to="r120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p6_0" to="-r120" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":p6_1" to="lead_out" fromLane="0" toLane="0" dir="s" state="M"/>

</net>
