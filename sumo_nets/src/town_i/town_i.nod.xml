<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="J00" x="274.84" y="239.47" type="traffic_light"/>
    <node id="J01" x="232.41" y="389.54" type="allway_stop"/>
    <node id="J02" x="238.02" y="553.77" type="traffic_light"/>
    <node id="J03" x="238.40" y="704.42" type="traffic_light"/>
    <node id="J10" x="415.45" y="240.55" type="traffic_light"/>
    <node id="J11" x="427.63" y="386.56" type="allway_stop"/>
    <node id="J12" x="402.71" y="547.53" type="traffic_light"/>
    <node id="J13" x="426.29" y="718.47" type="priority"/>
    <node id="J20" x="618.64" y="265.15" type="allway_stop"/>
    <node id="J21" x="602.68" y="381.45" type="traffic_light"/>
    <node id="J22" x="618.36" y="575.19" type="allway_stop"/>
    <node id="J23" x="601.77" y="731.95" type="allway_stop"/>
    <node id="J30" x="758.55" y="270.74" type="priority"/>
    <node id="J31" x="785.29" y="416.08" type="traffic_light"/>
    <node id="J32" x="791.30" y="549.04" type="priority"/>
    <node id="J33" x="770.86" y="735.61" type="allway_stop"/>
    <node id="W0" x="154.84" y="239.47"/>
    <node id="E0" x="878.55" y="270.74"/>
    <node id="W1" x="112.41" y="389.54"/>
    <node id="E1" x="905.29" y="416.08"/>
    <node id="W2" x="118.02" y="553.77"/>
    <node id="E2" x="911.30" y="549.04"/>
    <node id="W3" x="118.40" y="704.42"/>
    <node id="E3" x="890.86" y="735.61"/>
    <node id="S0" x="274.84" y="119.47"/>
    <node id="N0" x="238.40" y="824.42"/>
    <node id="S1" x="415.45" y="120.55"/>
    <node id="N1" x="426.29" y="838.47"/>
    <node id="S2" x="618.64" y="145.15"/>
    <node id="N2" x="601.77" y="851.95"/>
    <node id="S3" x="758.55" y="150.74"/>
    <node id="N3" x="770.86" y="855.61"/>
</nodes>
